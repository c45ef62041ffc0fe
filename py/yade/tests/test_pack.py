"""yade.pack: SpherePack clouds (sizes, periodicity, 2D, seeds), I/O, transfer to the simulation, predicates and the
regular packings."""
import math
import os
import shutil
import tempfile
import time
import unittest

import numpy

from yade import O, pack
from yade.minieigenHP import Matrix3, Quaternion, Vector3


def _arrays(sp):
    c = numpy.array([[x[0], x[1], x[2]] for x, r in sp])
    r = numpy.array([r for x, r in sp])
    return c, r


def _overlaps(sp, period=None):
    """Number of overlapping pairs, all pairs checked (periodic: minimum image, period components 0 = aperiodic);
    spheres of the same clump may overlap."""
    c, r = _arrays(sp)
    cid = numpy.arange(len(r)) + len(r)
    for k, members in enumerate(sp.getClumps()[1]):
        cid[members] = k
    d = c[:, None, :] - c[None, :, :]
    if period is not None:
        L = numpy.array([float(p) for p in period])
        for k in range(3):
            if L[k] > 0:
                d[:, :, k] -= L[k] * numpy.round(d[:, :, k] / L[k])
    dist = numpy.sqrt((d ** 2).sum(-1))
    numpy.fill_diagonal(dist, numpy.inf)
    dist[cid[:, None] == cid[None, :]] = numpy.inf
    return int((dist < (r[:, None] + r[None, :]) * (1 - 1e-12)).sum()) // 2


class TestSpherePackBasics(unittest.TestCase):
    def setUp(self):
        O.reset()
        self.dir = tempfile.mkdtemp(prefix='yade-test-pack-')

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def testConstructIterateIndex(self):
        sp = pack.SpherePack([((0, 0, 0), 1), ((2, 0, 0), .5)])
        self.assertEqual(len(sp), 2)
        c, r = sp[1]
        self.assertIsInstance(c, Vector3)
        self.assertEqual((c, r), (Vector3(2, 0, 0), .5))
        self.assertEqual(sp[-1], sp[1])
        with self.assertRaises(IndexError):
            sp[2]
        self.assertEqual([r for c, r in sp], [1, .5])
        sp.add((0, 3, 0), .25)
        self.assertEqual(len(sp), 3)
        self.assertEqual(sp.toList()[2], (Vector3(0, 3, 0), .25))
        sp2 = pack.SpherePack()
        sp2.fromList([(0, 0, 0), (1, 1, 1)], [.1, .2])
        self.assertEqual(sp2.toList(), [(Vector3(0, 0, 0), .1), (Vector3(1, 1, 1), .2)])
        sp2.fromList(sp.toList())
        self.assertEqual(len(sp2), 3)
        self.assertFalse(sp.isPeriodic)
        self.assertEqual(sp.cellSize, Vector3(0, 0, 0))

    def testGeometry(self):
        sp = pack.SpherePack([((0, 0, 0), 1), ((4, 0, 0), 1)])
        mn, mx = sp.aabb()
        self.assertEqual((mn, mx), (Vector3(-1, -1, -1), Vector3(5, 1, 1)))
        self.assertEqual(sp.center(), Vector3(2, 0, 0))
        self.assertEqual(sp.dim(), Vector3(6, 2, 2))
        self.assertAlmostEqual(sp.relDensity(), 2 * 4 / 3. * math.pi / 24.)
        sp.translate((1, 2, 3))
        self.assertEqual(sp[0][0], Vector3(1, 2, 3))
        sp.scale(2)
        self.assertEqual(sp.center(), Vector3(3, 2, 3))
        self.assertEqual(sp[0], (Vector3(-1, 2, 3), 2))
        sp.rotate((0, 0, 1), math.pi / 2)
        self.assertAlmostEqual((sp[0][0] - Vector3(3, -2, 3)).norm(), 0, places=12)
        self.assertAlmostEqual((sp[1][0] - Vector3(3, 6, 3)).norm(), 0, places=12)

    def testPsd(self):
        sp = pack.SpherePack([((i, 0, 0), r) for i, r in enumerate([1, 1, 1, 2])])
        cumm, edges = sp.psd(bins=2, mass=False)
        self.assertEqual(len(cumm), 3)
        self.assertEqual(edges, [2., 3., 4.])
        self.assertEqual(cumm, [0., .75, 1.])
        cumm, edges = sp.psd(bins=2, mass=True)
        self.assertAlmostEqual(cumm[1], 3 / 11.)

    def testSaveLoadRoundTrip(self):
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.1, rRelFuzz=.3, seed=3)
        fn = os.path.join(self.dir, 'sp.txt')
        sp.save(fn)
        with open(fn) as f:
            first = f.readline().split()
        self.assertEqual(len(first), 4)
        sp2 = pack.SpherePack()
        sp2.add((9, 9, 9), 9)
        sp2.load(fn)
        self.assertEqual(sp2.toList(), sp.toList())
        self.assertFalse(sp2.isPeriodic)
        # periodic: the ##PERIODIC:: line
        spp = pack.SpherePack()
        spp.makeCloud((0, 0, 0), (2, 3, 4), rMean=.2, periodic=True, seed=1)
        spp.save(fn)
        with open(fn) as f:
            self.assertEqual(f.readline(), '##PERIODIC:: 2 3 4\n')
        sp3 = pack.SpherePack()
        sp3.load(fn)
        self.assertTrue(sp3.isPeriodic)
        self.assertEqual(sp3.cellSize, Vector3(2, 3, 4))
        self.assertEqual(sp3.toList(), spp.toList())
        # a hand-written file with comments
        with open(fn, 'w') as f:
            f.write('# a comment\n0 0 0 1\n\n1.5 2 3 .5\n')
        sp3.load(fn)
        self.assertEqual(sp3.toList(), [(Vector3(0, 0, 0), 1.), (Vector3(1.5, 2, 3), .5)])
        self.assertFalse(sp3.isPeriodic)

    def testCellRepeat(self):
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.1, periodic=True, seed=5)
        sp.cellRepeat((2, 1, 3))
        self.assertEqual(len(sp), 6 * n)
        self.assertEqual(sp.cellSize, Vector3(2, 1, 3))
        self.assertEqual(_overlaps(sp, sp.cellSize), 0)
        with self.assertRaises(RuntimeError):
            pack.SpherePack([((0, 0, 0), 1)]).cellRepeat((2, 2, 2))


class TestMakeCloud(unittest.TestCase):
    def testDocExample(self):
        sp = pack.SpherePack()
        n = sp.makeCloud((1, 1, 1), (2, 2, 2), rMean=.2)
        self.assertGreater(n, 0)
        self.assertEqual(n, len(sp))
        self.assertTrue(all(r == .2 for c, r in sp))
        self.assertEqual(_overlaps(sp), 0)

    def testTutorialCloudInsideBoxNoOverlap(self):
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.05, rRelFuzz=.5, seed=1)
        self.assertGreater(n, 100)
        c, r = _arrays(sp)
        self.assertTrue((r >= .025 - 1e-15).all() and (r <= .075 + 1e-15).all())
        self.assertTrue(((c - r[:, None]) >= -1e-12).all() and ((c + r[:, None]) <= 1 + 1e-12).all())
        self.assertEqual(_overlaps(sp), 0)
        self.assertGreater(r.std(), 0)  # stochastic sizes

    def testSeeds(self):
        a, b, c = pack.SpherePack(), pack.SpherePack(), pack.SpherePack()
        a.makeCloud((0, 0, 0), (1, 1, 1), rMean=.08, rRelFuzz=.2, seed=42)
        b.makeCloud((0, 0, 0), (1, 1, 1), rMean=.08, rRelFuzz=.2, seed=42)
        c.makeCloud((0, 0, 0), (1, 1, 1), rMean=.08, rRelFuzz=.2, seed=43)
        self.assertEqual(a.toList(), b.toList())
        self.assertNotEqual(a.toList(), c.toList())
        d, e = pack.SpherePack(), pack.SpherePack()
        d.makeCloud((0, 0, 0), (1, 1, 1), rMean=.08, rRelFuzz=.2)
        e.makeCloud((0, 0, 0), (1, 1, 1), rMean=.08, rRelFuzz=.2)
        self.assertNotEqual(d.toList(), e.toList())

    def testNumGiven(self):
        # rMean, rRelFuzz and num: deterministic sizes, exactly num when they fit
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (5, 5, 5), rMean=.5, rRelFuzz=.5, periodic=True, num=20), 20)
        self.assertEqual(len(sp), 20)
        r = sorted(r for c, r in sp)
        self.assertAlmostEqual(min(r), .5 * (1 - .5 * 19 / 20.))
        self.assertAlmostEqual(max(r), .5 * (1 + .5 * 19 / 20.))
        # too many: fewer are generated
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.2, num=1000, seed=1)
        self.assertLess(n, 1000)
        self.assertEqual(_overlaps(sp), 0)
        # num and porosity (rMean<0): rMean computed from the documented formula
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (1, 1, 1), rRelFuzz=.3, num=300, seed=1), 300)
        rm = (1 * (1 - .65) / (4 / 3. * math.pi * (1 + .3 ** 2) * 300)) ** (1 / 3.)
        c, r = _arrays(sp)
        self.assertLessEqual(r.mean(), rm * (1 + 1e-9))
        self.assertGreater(r.mean(), .5 * rm)
        self.assertEqual(_overlaps(sp), 0)

    def testPeriodicNoOverlapAcrossBoundaries(self):
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (2, 2, 2), rMean=.1, rRelFuzz=.6, periodic=True, seed=7)
        self.assertGreater(n, 100)
        self.assertTrue(sp.isPeriodic)
        self.assertEqual(sp.cellSize, Vector3(2, 2, 2))
        c, r = _arrays(sp)
        self.assertTrue((c >= 0).all() and (c < 2).all())
        self.assertTrue(((c - r[:, None]) < 0).any())  # spheres do cross the boundaries
        self.assertEqual(_overlaps(sp, sp.cellSize), 0)

    def testGeneralCell(self):
        H = Matrix3(2, .8, .3, 0, 2, .5, 0, 0, 1.5)
        sp = pack.SpherePack()
        n = sp.makeCloud(rMean=.12, hSize=H, seed=2)
        self.assertGreater(n, 20)
        self.assertTrue(sp.isPeriodic)
        # minimum distance over all lattice images
        c, r = _arrays(sp)
        Hm = numpy.array([[H[i, j] for j in range(3)] for i in range(3)])
        s = (c[:, None, :] - c[None, :, :]) @ numpy.linalg.inv(Hm).T
        s -= numpy.round(s)
        best = numpy.full(s.shape[:2], numpy.inf)
        for a in (-1, 0, 1):
            for b in (-1, 0, 1):
                for k in (-1, 0, 1):
                    d = (s + numpy.array([a, b, k])) @ Hm.T
                    best = numpy.minimum(best, numpy.sqrt((d ** 2).sum(-1)))
        numpy.fill_diagonal(best, numpy.inf)
        self.assertFalse((best < (r[:, None] + r[None, :]) * (1 - 1e-12)).any())

    def test2D(self):
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, .5), (1, 1, .5), rMean=.03, rRelFuzz=.2, seed=2)
        self.assertGreater(n, 50)
        c, r = _arrays(sp)
        self.assertTrue((c[:, 2] == .5).all())
        self.assertEqual(_overlaps(sp), 0)
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (1, 0, 1), num=200, rRelFuzz=.2, seed=2), 200)
        self.assertTrue(all(c[1] == 0 for c, r in sp))
        self.assertEqual(_overlaps(sp), 0)

    def testPsd(self):
        sizes, cumm = [.02, .04, .08], [0, .5, 1]
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), psdSizes=sizes, psdCumm=cumm, num=500, seed=1)
        self.assertEqual(n, 500)
        self.assertEqual(sp.appliedPsdScaling, 1.)
        c, d = _arrays(sp)
        d = 2 * d
        self.assertTrue((d >= .02 - 1e-12).all() and (d <= .08 + 1e-12).all())
        self.assertAlmostEqual((d <= .04).mean(), .5, delta=.01)  # count-based
        self.assertEqual(_overlaps(sp), 0)
        # mass-based
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, 1), psdSizes=sizes, psdCumm=cumm, num=500, distributeMass=True, seed=1)
        pc, pe = sp.psd(bins=2, mass=True)  # edges 0.02, 0.05, 0.08
        self.assertAlmostEqual(pc[1], .625, delta=.05)
        # as many as possible from the PSD
        sp = pack.SpherePack()
        n = sp.makeCloud((0, 0, 0), (.5, .5, .5), psdSizes=sizes, psdCumm=cumm, seed=1)
        self.assertGreater(n, 50)
        self.assertEqual(_overlaps(sp), 0)
        # psd with num too high: uniformly scaled down
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (.3, .3, .3), psdSizes=sizes, psdCumm=cumm, num=300, seed=1), 300)
        self.assertLess(sp.appliedPsdScaling, 1)
        self.assertEqual(_overlaps(sp), 0)

    def testKeepsExistingSpheres(self):
        sp = pack.SpherePack([((.5, .5, .5), .3)])
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.05, seed=1)
        self.assertEqual(len(sp), n + 1)
        self.assertEqual(_overlaps(sp), 0)

    def testErrors(self):
        sp = pack.SpherePack()
        with self.assertRaises(ValueError):
            sp.makeCloud((0, 0, 0), (1, 1, 1))  # no size given
        with self.assertRaises(ValueError):
            sp.makeCloud((0, 0, 0), (1, 0, 0), rMean=.1)  # two flat directions
        with self.assertRaises(ValueError):
            sp.makeCloud((0, 0, 0), (1, 1, 1), psdSizes=[.1, .2], psdCumm=[1])

    def testClumpCloud(self):
        c1 = pack.SpherePack([((0, 0, 0), .03333), ((.03, 0, 0), .017), ((0, .03, 0), .017)])
        sp = pack.SpherePack()
        self.assertEqual(sp.makeClumpCloud((0, 0, 0), (1, 1, 1), [c1], periodic=True, num=100, seed=1), 100)
        self.assertEqual(len(sp), 300)
        self.assertTrue(sp.hasClumps())
        standalone, clumps = sp.getClumps()
        self.assertEqual((len(standalone), len(clumps)), (0, 100))
        self.assertEqual(_overlaps(sp, sp.cellSize), 0)
        for members in clumps:  # the clump's shape is kept
            (a, ra), (b, rb) = sp[members[0]], sp[members[1]]
            self.assertEqual((ra, rb), (.03333, .017))
            d = b - a
            d = Vector3(*[d[k] - round(d[k]) for k in range(3)])  # unit periodic cell
            self.assertAlmostEqual((d - Vector3(.03, 0, 0)).norm(), 0, places=12)

    def testTenThousandSpheresTiming(self):
        sp = pack.SpherePack()
        t0 = time.time()
        n = sp.makeCloud((0, 0, 0), (1, 1, 1), rRelFuzz=.3, num=10000, seed=1)
        t1 = time.time()
        self.assertEqual(n, 10000)
        print('\n    makeCloud of 10000 spheres (num=10000, porosity=0.65): %.2f s' % (t1 - t0), end=' ')
        # overlap check with a coarse grid (sort by x, compare neighbours within the largest diameter)
        c, r = _arrays(sp)
        order = numpy.argsort(c[:, 0])
        c, r = c[order], r[order]
        dmax = 2 * r.max()
        bad = 0
        for i in range(len(r)):
            j = numpy.searchsorted(c[:, 0], c[i, 0] + dmax, side='right')
            if j > i + 1:
                d = numpy.sqrt(((c[i + 1:j] - c[i]) ** 2).sum(-1))
                bad += int((d < (r[i + 1:j] + r[i]) * (1 - 1e-12)).sum())
        self.assertEqual(bad, 0)


class TestToSimulation(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testIdsRadiiPositions(self):
        from yade import utils
        O.bodies.append(utils.sphere((10, 10, 10), 1))
        sp = pack.SpherePack()
        sp.makeCloud((1, 1, 1), (2, 2, 2), rMean=.2, seed=4)
        ids = sp.toSimulation(color=(0, 0, 1))
        self.assertEqual(ids, list(range(1, len(sp) + 1)))
        for i, (c, r) in zip(ids, sp):
            b = O.bodies[i]
            self.assertEqual(b.shape.radius, r)
            self.assertEqual(b.state.pos, c)
            self.assertEqual(b.shape.color, Vector3(0, 0, 1))
        # rotation about the origin
        O.reset()
        sp2 = pack.SpherePack([((1, 0, 0), .1)])
        ids = sp2.toSimulation(rot=Quaternion((0, 0, 1), math.pi / 2))
        self.assertAlmostEqual((O.bodies[ids[0]].state.pos - Vector3(0, 1, 0)).norm(), 0, places=12)
        # back from the simulation
        sp3 = pack.SpherePack()
        sp3.fromSimulation()
        self.assertEqual(len(sp3), 1)
        self.assertEqual(sp3[0][1], .1)

    def testPeriodicCloudAndDefaultCell(self):
        # the cloud's periodic placement; a scene made periodic by hand gets the default cell (unit cube, undeformed)
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (5, 5, 5), rMean=.5, rRelFuzz=.5, periodic=True, num=20), 20)
        self.assertEqual(sp.cellSize, Vector3(5, 5, 5))
        O.reset()
        O.periodic = True
        self.assertTrue(O.periodic)
        self.assertEqual(O.cell.hSize, Matrix3.Identity)
        self.assertEqual(O.cell.trsf, Matrix3.Identity)

    def testPeriodicDocExample(self):
        sp = pack.SpherePack()
        self.assertEqual(sp.makeCloud((0, 0, 0), (5, 5, 5), rMean=.5, rRelFuzz=.5, periodic=True, num=20), 20)
        O.reset()
        self.assertFalse(O.periodic)
        ids = sp.toSimulation(rot=Quaternion((0, 0, 1), math.pi / 4), color=(0, 0, 1))
        self.assertEqual(ids, list(range(20)))
        self.assertTrue(O.periodic)
        self.assertEqual(O.cell.refSize, Vector3(5, 5, 5))
        self.assertEqual(O.cell.trsf, Matrix3.Identity)
        self.assertAlmostEqual(O.cell.hSize[0, 1], -5 * math.sqrt(.5), places=9)


class TestPredicates(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testHalfSpaceAndConvexPolyhedron(self):
        h = pack.inHalfSpace((0, 0, 1), (0, 0, 2))
        self.assertTrue(h((5, -3, 1.5)))
        self.assertFalse(h((0, 0, .5)))
        self.assertFalse(h((0, 0, 1.5), .6))  # (pad: .5 from the plane is not enough)
        self.assertEqual(h.aabb()[0][2], 1)
        self.assertEqual(h.aabb()[1][2], float('inf'))
        # the unit cube as six planes (point, outward normal)
        planes = [((0, 0, 0), (-1, 0, 0)), ((1, 0, 0), (1, 0, 0)), ((0, 0, 0), (0, -1, 0)), ((0, 1, 0), (0, 1, 0)), ((0, 0, 0), (0, 0, -1)),
                  ((0, 0, 1), (0, 0, 1))]
        c = pack.inConvexPolyhedron(planes)
        self.assertTrue(c((.5, .5, .5), .4))
        self.assertFalse(c((.5, .5, .5), .6))
        self.assertFalse(c((1.1, .5, .5)))
        self.assertEqual(c.aabb(), (Vector3(0, 0, 0), Vector3(1, 1, 1)))
        self.assertEqual(c.center(), Vector3(.5, .5, .5))
        # a tetrahedron: its box from its vertices
        t = pack.inConvexPolyhedron([((0, 0, 0), (-1, 0, 0)), ((0, 0, 0), (0, -1, 0)), ((0, 0, 0), (0, 0, -1)), ((1, 0, 0), (1, 1, 1))])
        self.assertEqual(t.aabb(), (Vector3(0, 0, 0), Vector3(1, 1, 1)))
        self.assertTrue(t((.2, .2, .2)))
        self.assertFalse(t((.5, .5, .5)))
        sp = pack.regularOrtho(c, radius=.1, gap=0)
        self.assertEqual(len(sp), 125)  # 5 x 5 x 5 spheres of diameter .2 in the unit cube
        with self.assertRaises(ValueError):
            pack.inConvexPolyhedron(planes[:3])

    def testRevolutionSurfaceMeridians(self):
        # the documentation's use (line 3976): 2d sections (u, v) turned about z by their angles
        m = pack.revolutionSurfaceMeridians([[(1, 0), (2, 1)], [(1, 0), (2, 1)]], [0, math.pi / 2], origin=(0, 0, 5))
        self.assertEqual(len(m), 2)
        self.assertLess((m[0][1] - Vector3(2, 0, 6)).norm(), 1e-15)
        self.assertLess((m[1][1] - Vector3(0, 2, 6)).norm(), 1e-15)
        with self.assertRaises(ValueError):
            pack.revolutionSurfaceMeridians([[(1, 0)]], [0, 1])

    def testSpherePackIterator(self):
        sp = pack.SpherePack([((0, 0, 0), 1), ((1, 2, 3), .5)])
        it = iter(sp)
        self.assertIsInstance(it, pack.SpherePackIterator)
        self.assertEqual(it.next(), (Vector3(0, 0, 0), 1))
        self.assertEqual(next(it), (Vector3(1, 2, 3), .5))
        with self.assertRaises(StopIteration):
            next(it)
        self.assertEqual([r for c, r in sp], [1, .5])

    def testPrimitives(self):
        box = pack.inAlignedBox((0, 0, 0), (2, 2, 2))
        self.assertTrue(box((1, 1, 1), .9))
        self.assertFalse(box((1, 1, 1), 1.1))
        self.assertFalse(box((3, 1, 1), 0))
        self.assertEqual(box.aabb(), (Vector3(0, 0, 0), Vector3(2, 2, 2)))
        self.assertEqual(box.center(), Vector3(1, 1, 1))
        self.assertEqual(box.dim(), Vector3(2, 2, 2))
        sph = pack.inSphere((0, 0, 0), 1)
        self.assertTrue(sph((.5, 0, 0), .4))
        self.assertFalse(sph((.5, 0, 0), .6))
        self.assertEqual(sph.aabb(), (Vector3(-1, -1, -1), Vector3(1, 1, 1)))
        cyl = pack.inCylinder((0, -2, 0), (0, 2, 0), 1)
        self.assertTrue(cyl((0, 1.5, .5), .4))
        self.assertFalse(cyl((0, 1.5, .5), .6))
        self.assertFalse(cyl((0, 2.5, 0), 0))
        self.assertEqual(cyl.aabb(), (Vector3(-1, -2, -1), Vector3(1, 2, 1)))
        ell = pack.inEllipsoid((0, 0, 0), (1, 2, 3))
        self.assertTrue(ell((0, 1.9, 0)))
        self.assertFalse(ell((1.1, 0, 0)))
        hyp = pack.inHyperboloid(centerBottom=(0, 0, -.1), centerTop=(0, 0, .1), radius=.05, skirt=.03)
        self.assertTrue(hyp((.045, 0, .09)))
        self.assertFalse(hyp((.04, 0, 0)))
        par = pack.inParallelepiped((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 0, 1))
        self.assertTrue(par((1, .5, .5), .1))
        self.assertFalse(par((.2, .5, .5), .1))
        notch = pack.notInNotch((0, 0, 0), (0, 1, 0), (0, 0, 1), .2)
        self.assertFalse(notch((1, 0, 0)))   # inside the notch (the side edge x normal = +x)
        self.assertTrue(notch((-1, 0, 0)))
        self.assertTrue(notch((1, 0, .5)))
        self.assertTrue(pack.inSpace()((1e9, 0, 0), 1))

    def testBooleans(self):
        box = pack.inAlignedBox((-2, -2, -2), (2, 2, 2))
        cyl = pack.inCylinder((0, -2, 0), (0, 2, 0), 1)
        diff = box - cyl
        self.assertIsInstance(diff, pack.PredicateDifference)
        self.assertIs(diff.A, box)
        self.assertFalse(diff((0, 0, 0), 0))
        self.assertTrue(diff((1.5, 0, 0), .4))
        self.assertFalse(diff((1.5, 0, 0), .6))  # too close to the cylinder (and to the box)
        self.assertEqual(diff.aabb(), box.aabb())
        far = pack.inSphere((10, 0, 0), 1)
        uni = box | far
        self.assertTrue(uni((10, 0, 0), 0) and uni((0, 0, 0), 0))
        self.assertEqual(uni.aabb(), (Vector3(-2, -2, -2), Vector3(11, 2, 2)))
        inter = box & pack.inSphere((2, 0, 0), 1)
        self.assertEqual(inter.aabb(), (Vector3(1, -1, -1), Vector3(2, 1, 1)))
        self.assertTrue(inter((1.5, 0, 0), 0))
        self.assertFalse(inter((2.5, 0, 0), 0))
        sym = box ^ pack.inSphere((2, 0, 0), 1)
        self.assertFalse(sym((1.5, 0, 0), 0))
        self.assertTrue(sym((2.5, 0, 0), 0) and sym((-1, 0, 0), 0))

    def testRegularOrtho(self):
        sph = pack.regularOrtho(pack.inAlignedBox((0, 0, 0), (1, 1, 1)), radius=.1, gap=0)
        self.assertEqual(len(sph), 125)
        self.assertEqual(sph[0].state.pos, Vector3(.1, .1, .1))
        self.assertEqual(len(pack.regularOrtho(pack.inAlignedBox((0, 0, 0), (1, 1, 1)), radius=.1, gap=.05)), 64)
        with self.assertRaises(ValueError):
            pack.regularOrtho(pack.inSpace(), radius=.1, gap=0)

    def testRegularHexa(self):
        r = .1
        sph = pack.regularHexa(pack.inAlignedBox((0, 0, 0), (2, 2, 2)), radius=r, gap=0, color=(0, 0, 1))
        c = numpy.array([[b.state.pos[k] for k in range(3)] for b in sph])
        self.assertTrue(((c >= r - 1e-9) & (c <= 2 - r + 1e-9)).all())
        d = numpy.sqrt(((c[:, None, :] - c[None, :, :]) ** 2).sum(-1))
        numpy.fill_diagonal(d, numpy.inf)
        self.assertAlmostEqual(d.min(), 2 * r, places=9)  # touching, no overlaps
        # close packing: interior spheres have 12 touching neighbours
        inner = ((c > .5) & (c < 1.5)).all(axis=1)
        coord = (numpy.abs(d - 2 * r) < 1e-9).sum(axis=1)
        self.assertTrue((coord[inner] == 12).all())
        # hexagonal close packing density is ~0.74; the box boundaries lower it
        self.assertGreater(len(sph) * 4 / 3. * math.pi * r ** 3 / 8., .6)
        self.assertEqual(sph[0].shape.color, Vector3(0, 0, 1))
        # gap separates spheres
        sph = pack.regularHexa(pack.inSphere((0, 0, 0), 1), radius=.1, gap=.02)
        c = numpy.array([[b.state.pos[k] for k in range(3)] for b in sph])
        d = numpy.sqrt(((c[:, None, :] - c[None, :, :]) ** 2).sum(-1))
        numpy.fill_diagonal(d, numpy.inf)
        self.assertAlmostEqual(d.min(), .22, places=9)
        self.assertTrue((numpy.sqrt((c ** 2).sum(-1)) <= .9 + 1e-9).all())

    def testFilterSpherePack(self):
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (4, 4, 4), rMean=.2, seed=3)
        pred = pack.inSphere((10, 10, 10), 1.5)
        ret = pack.filterSpherePack(pred, sp, returnSpherePack=True)
        self.assertIsInstance(ret, pack.SpherePack)
        self.assertGreater(len(ret), 0)
        for c, r in ret:
            self.assertLessEqual((c - Vector3(10, 10, 10)).norm() + r, 1.5 + 1e-9)
        bodies = pack.filterSpherePack(pred, sp, color=(1, 0, 0))
        self.assertEqual(len(bodies), len(ret))
        self.assertEqual(bodies[0].shape.color, Vector3(1, 0, 0))
        import warnings
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter('always')
            pack.filterSpherePack(pack.inSphere((0, 0, 0), 10), sp, returnSpherePack=True)
            self.assertTrue(any('predicate' in str(x.message) for x in w))
