"""Stress and control in a periodic cell (issue 17 items 4, 5): the stress tools against the closed form of a simple
cubic packing, PeriTriaxController and PeriIsoCompressor reaching their goals, randomPeriPack and the periodic route of
randomDensePack with their memoization database."""
import math
import os
import tempfile
import unittest

from yade import O, pack, utils
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import *  # noqa: F401,F403


def cubicScene(n=4, a=1.0, r=0.52, young=1e6, poisson=.3, shear=0.):
    """n³ equal spheres of radius r on a simple cubic lattice of spacing a filling a periodic cell (optionally sheared:
    hSize's [0,2] = shear·n·a, the lattice sheared with it); one step with no motion gives every lattice contact its
    force kn·(2r−a)."""
    O.reset()
    O.periodic = True
    L = n * a
    O.cell.hSize = Matrix3(L, 0, shear * L, 0, L, 0, 0, 0, L)
    O.materials.append(FrictMat(young=young, poisson=poisson, density=1000, frictionAngle=0))
    for i in range(n):
        for j in range(n):
            for k in range(n):
                z = (k + .5) * a
                O.bodies.append(utils.sphere(((i + .5) * a + shear * z, (j + .5) * a, z), r))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator(damping=0)]
    O.dt = 1e-6
    O.step()
    real = [i for i in O.interactions if i.isReal]
    return real


class TestPeriodicStress(unittest.TestCase):
    n, a, r = 4, 1.0, 0.52

    def setUp(self):
        self.real = cubicScene(self.n, self.a, self.r)
        self.kn = self.real[0].phys.kn
        self.ks = self.real[0].phys.ks
        self.F = self.kn * (2 * self.r - self.a)

    def tearDown(self):
        O.reset()

    def testLattice(self):
        # each sphere touches its 6 neighbours, 3 interactions per sphere, a quarter of them across the cell
        self.assertEqual(len(self.real), 3 * self.n ** 3)
        self.assertTrue(any(i.cellDist != Vector3i(0, 0, 0) for i in self.real))
        self.assertAlmostEqual(self.kn, 1e6 * self.r, delta=1e-9 * self.kn)  # kn = E1D1·E2D2/(E1D1+E2D2) = E r

    def testGetStress(self):
        # σ = 1/V Σ f lᵀ: n³ contacts per axis, f = −F along it, l = a: σ_kk = −n³ F a / (n a)³ = −F/a², no shear
        # (tolerance 1e-12 relative: a sum of 192 equal terms)
        S = utils.getStress()
        for r in range(3):
            for c in range(3):
                self.assertAlmostEqual(S[r, c], -self.F / self.a ** 2 if r == c else 0., delta=1e-12 * self.F)
        self.assertEqual(utils.stressTensorOfPeriodicCell(), S)
        # a given volume replaces the cell's
        self.assertAlmostEqual(utils.getStress(volume=2 * O.cell.volume)[0, 0], .5 * S[0, 0], delta=1e-12 * self.F)

    def testNormalShear(self):
        # the normal part is the whole stress (no shear forces), R = a/2: 2/V Σ R N n n = the same −F/a² (1e-12)
        N, T = utils.normalShearStressTensors()
        for k in range(3):
            self.assertAlmostEqual(N[k, k], -self.F / self.a ** 2, delta=1e-12 * self.F)
            self.assertAlmostEqual(T[k, k], 0, delta=1e-12 * self.F)
        Np, _ = utils.normalShearStressTensors(compressionPositive=True)
        self.assertAlmostEqual(Np[1, 1], self.F / self.a ** 2, delta=1e-12 * self.F)

    def testTangent(self):
        # S_ijkl = 1/V Σ (kn n_i l_j n_k l_l + kt t_i l_j t_k l_l): S_1111 = n³ kn a² / V = kn/a; S_1122 = 0; the shear
        # term S_1212 = kt/a (contacts along y), symmetrised over ij and kl: kt/(2a) (Voigt row and column 12 = 5)
        sig, T = utils.getStressAndTangent()
        self.assertAlmostEqual(sig[2, 2], -self.F / self.a ** 2, delta=1e-12 * self.F)
        self.assertAlmostEqual(T[0, 0], self.kn / self.a, delta=1e-12 * self.kn)
        self.assertAlmostEqual(T[0, 1], 0, delta=1e-12 * self.kn)
        self.assertAlmostEqual(T[5, 5], self.ks / (2 * self.a), delta=1e-12 * self.kn)
        _, Tn = utils.getStressAndTangent(symmetry=False)
        self.assertAlmostEqual(Tn[5, 5], self.ks / self.a, delta=1e-12 * self.kn)

    def testBodyStress(self):
        # each sphere: 1/Vs Σ x f over 2 contacts per axis at ±a/2 with −F inwards: σ_kk = −F a / Vs, also for the
        # spheres whose contacts cross the cell (1e-9 relative)
        Vs = 4. / 3 * math.pi * self.r ** 3
        for s in utils.bodyStressTensors():
            for k in range(3):
                self.assertAlmostEqual(s[k, k], -self.F * self.a / Vs, delta=1e-9 * self.F / Vs)

    def testPorosity(self):
        # the cell's volume: 1 − n³ Vs / (n a)³ (exact up to rounding); voxels see the overlaps (each of the 3
        # lenses per sphere, two caps of height h = r − a/2) and the spheres' images across the cell: within 0.004
        # at 100 voxels per side
        Vs = 4. / 3 * math.pi * self.r ** 3
        self.assertAlmostEqual(utils.porosity(), 1 - Vs / self.a ** 3, delta=1e-12)
        h = self.r - self.a / 2
        lens = 2 * math.pi * h * h * (3 * self.r - h) / 3
        exact = 1 - (Vs - 3 * lens) / self.a ** 3
        self.assertAlmostEqual(utils.voxelPorosity(100), exact, delta=4e-3)

    def testShearedCell(self):
        # the same lattice in a cell sheared by 0.2 along x with z: the contacts keep their forces, so the stress
        # has the closed form of the lattice whose branch vectors are a·(1,0,0), a·(0,1,0), a·(0.2,0,1) with the
        # x-contacts' and y-contacts' forces unchanged (the z-neighbours are now at a·√1.04: the overlap changes)
        real = cubicScene(self.n, self.a, self.r, shear=.2)
        lz = self.a * math.sqrt(1.04)
        Fz = self.kn * (2 * self.r - lz)
        S = utils.getStress()
        V = O.cell.volume
        n3 = self.n ** 3
        self.assertEqual(len(real), 3 * n3)
        # σ_xx = (−F a − Fz·(0.2a/lz)·0.2a)·n³/V; σ_zz = −Fz (a/lz) a n³ / V; σ_xz = −Fz (0.2a/lz) a n³/V
        self.assertAlmostEqual(S[0, 0], -(self.F * self.a + Fz * .04 * self.a ** 2 / lz) * n3 / V, delta=1e-9 * self.F)
        self.assertAlmostEqual(S[2, 2], -Fz * self.a ** 2 / lz * n3 / V, delta=1e-9 * self.F)
        self.assertAlmostEqual(S[0, 2], -Fz * .2 * self.a ** 2 / lz * n3 / V, delta=1e-9 * self.F)
        self.assertRaises(ValueError, utils.voxelPorosity, 10)  # a sheared cell needs start and end

    def testAperiodic(self):
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((1.5, 0, 0), 1)])
        self.assertRaises(RuntimeError, utils.stressTensorOfPeriodicCell)


def cloudScene(rMean=.05, size=.6, seed=1):
    O.reset()
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (size, size, size), rMean=rMean, periodic=True, seed=seed)
    sp.toSimulation()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=.05 * rMean),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator(damping=.6)]
    O.dt = .5 * utils.PWaveTimeStep()


class TestPeriTriaxController(unittest.TestCase):
    def tearDown(self):
        O.reset()

    def reach(self, ctrl, maxIter=60000):
        import __main__
        __main__._periDone = []
        ctrl.doneHook = '_periDone.append(O.iter); O.pause()'
        O.engines = O.engines + [ctrl]
        while not __main__._periDone and O.iter < maxIter:
            O.run(2000, True)
        return __main__._periDone

    def testMixedGoalDynCell(self):
        # the documentation's example: σx = σy = −1e6, εz = −0.1 (stressMask 0b011), dynCell
        cloudScene()
        t = PeriTriaxController(goal=(-1e6, -1e6, -.1), stressMask=0b011, maxUnbalanced=.2, maxStrainRate=(.1, .1, .1), dynCell=True)
        done = self.reach(t)
        self.assertTrue(done, 'doneHook not called')
        S = utils.getStress()
        for k in (0, 1):  # within absStressTol (1e3) of the goal, measured independently of the controller
            self.assertAlmostEqual(S[k, k], -1e6, delta=1e3)
        self.assertAlmostEqual(math.log(O.cell.trsf[2, 2]), -.1, delta=1e-6)  # strain(i) = log(Fii)
        self.assertLess(utils.unbalancedForce(), .2)
        self.assertEqual(t.stress[0], t.stressTensor[0, 0])

    def testStressByStiffness(self):
        # all three stresses at −2e4, controlled by the packing's stiffness (dynCell False)
        cloudScene(seed=2)
        t = PeriTriaxController(goal=(-2e4, -2e4, -2e4), stressMask=7, maxUnbalanced=.05, maxStrainRate=(.5, .5, .5))
        done = self.reach(t)
        self.assertTrue(done, 'doneHook not called')
        S = utils.getStress()
        for k in range(3):
            self.assertAlmostEqual(S[k, k], -2e4, delta=1e3)  # absStressTol

    def testBadInput(self):
        cloudScene()
        O.engines = O.engines + [PeriTriaxController(stressMask=9)]
        self.assertRaises(ValueError, O.step)
        O.reset()
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        O.engines = [PeriTriaxController()]
        self.assertRaises(RuntimeError, O.step)
        O.engines = [PeriIsoCompressor(stresses=[-1e3])]
        self.assertRaises(RuntimeError, O.step)
        O.periodic = True
        O.engines = [PeriIsoCompressor()]
        self.assertRaises(ValueError, O.step)  # no stresses


class TestPeriIsoCompressor(unittest.TestCase):
    def tearDown(self):
        O.reset()

    def testSeries(self):
        # two mean stresses one after the other; the doneHook after the last; the cell keeps its proportions
        cloudScene(seed=4)
        import __main__
        __main__._isoDone = []
        c = PeriIsoCompressor(charLen=.1, stresses=[-1e5, -1e4], maxUnbalanced=1e-2, doneHook='_isoDone.append(O.iter)')
        O.engines = O.engines[:3] + [c] + O.engines[3:]
        while c.state < 2 and O.iter < 60000:
            O.run(1000, True)
        self.assertEqual(c.state, 2)
        self.assertEqual(len(__main__._isoDone), 1)
        # its sigma is the mean of the last computed stress: the stress of the interactions within 0.1 % (+ what
        # the last steps changed: 2 %)
        self.assertAlmostEqual(utils.getStress().trace() / 3, -1e4, delta=200)
        s = O.cell.size
        self.assertAlmostEqual(s[0], s[1], delta=1e-12)
        self.assertAlmostEqual(s[0], s[2], delta=1e-12)


class TestPeriodicPackings(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        O.reset()

    def testRandomPeriPack(self):
        # a random dense packing of equal frictionless spheres: porosity near random close packing (about 0.36;
        # accepted 0.33-0.42); periodic, the cell smaller than initSize; the current scene untouched
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        db = os.path.join(self.dir, 'peri.sqlite')
        sp = pack.randomPeriPack(.05, (.6, .6, .6), memoizeDb=db, noPrint=True, seed=3)
        self.assertTrue(sp.isPeriodic)
        self.assertGreater(len(sp), 80)
        por = 1 - sp.relDensity()
        self.assertGreater(por, .33)
        self.assertLess(por, .42)
        self.assertTrue(all(sp.cellSize[k] < .6 for k in range(3)))
        self.assertEqual(len(O.bodies), 1)
        # the memoization finds it again (the same spheres, at once), also scaled to another radius
        sp2 = pack.randomPeriPack(.05, (.6, .6, .6), memoizeDb=db, noPrint=True, seed=5)
        self.assertEqual(sp2.toList(), sp.toList())
        sp3 = pack.randomPeriPack(.1, (1.2, 1.2, 1.2), memoizeDb=db, noPrint=True)
        self.assertEqual(len(sp3), len(sp))
        self.assertAlmostEqual(sp3.cellSize[0], 2 * sp.cellSize[0], delta=1e-12)
        # toSimulation of it: a periodic scene of its cell
        O.reset()
        sp.toSimulation()
        self.assertTrue(O.periodic)
        self.assertAlmostEqual(O.cell.size[0], sp.cellSize[0], delta=1e-15)
        self.assertAlmostEqual(utils.porosity(), por, delta=1e-12)
        self.assertRaises(ValueError, pack.randomPeriPack, -1, (1, 1, 1))
        self.assertRaises(ValueError, pack.randomPeriPack, .05, (.1, 1, 1))
        self.assertRaises(ValueError, pack.randomPeriPack, .05, (1, 1, 1), rRelFuzz=1.5)

    def testRandomDensePackPeriodic(self):
        # spheresInCell: a periodic packing of that many spheres repeated over the predicate and filtered; a box of
        # 0.8³ filled at the packing's solid fraction, less the spheres cut off at the faces; the memoization finds it
        # the next time
        db = os.path.join(self.dir, 'dense.sqlite')
        dense = getattr(pack, 'randomDensePack', None)

        def make(**kw):
            if dense is not None:
                return dense(pack.inAlignedBox((0, 0, 0), (.8, .8, .8)), radius=.05, spheresInCell=100, memoizeDb=db,
                             returnSpherePack=True, **kw)
            return pack._randomDensePackPeriodic(pack.inAlignedBox((0, 0, 0), (.8, .8, .8)), .05, 100, memoizeDb=db,
                                                 returnSpherePack=True, **kw)
        sp = make(seed=1)
        vol = sum(4. / 3 * math.pi * r ** 3 for c, r in sp)
        # the spheres entirely inside: about those whose centres lie in the inner box of side L − 2r, at the packing's
        # solid fraction φ ≈ 0.64 (0.6-0.68 accepted): φ·((L − 2r)/L)³, ±0.05
        self.assertAlmostEqual(vol / .8 ** 3, .64 * (.7 / .8) ** 3, delta=.05)
        inner = sum(4. / 3 * math.pi * r ** 3 for c, r in sp if all(.2 <= c[k] < .6 for k in range(3))) / .4 ** 3
        self.assertGreater(inner, .58)  # inside, the dense packing itself (about 0.64; centres counted: ±0.06)
        self.assertLess(inner, .72)
        for c, r in sp:
            self.assertTrue(all(r - 1e-9 <= c[k] <= .8 - r + 1e-9 for k in range(3)))
        import sqlite3
        con = sqlite3.connect(db)
        self.assertEqual(con.execute('select count(*) from packings where periodic=1').fetchone()[0], 1)
        con.close()
        sp2 = make(seed=2)
        self.assertEqual(sp2.toList(), sp.toList())
        con = sqlite3.connect(db)
        self.assertEqual(con.execute('select count(*) from packings').fetchone()[0], 1)  # nothing new generated
        con.close()
        self.assertRaises(ValueError, pack._randomDensePackPeriodic, pack.inSpace(), .05, 100)  # unbounded, no dim


if __name__ == '__main__':
    unittest.main()
