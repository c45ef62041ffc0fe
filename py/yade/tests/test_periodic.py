"""Contacts across the periodic cell's boundary: the collider's cellDist, ScGeom's shift of the second body and the
velocity of its image, the same forces as the same pair inside the cell; bodies too large for the cell; utils.flipCell;
the fast path serving contacts across the cell with the generic path's numbers to the bit."""
import itertools
import math
import unittest

from yade import O, pack, utils
from yade.minieigenHP import Matrix3, Vector3, Vector3i
from yade.wrapper import *  # noqa: F401,F403
from yade import wrapper
from yade.tests._fastpath import Counting

# (tolerance: the pair across the boundary differs from the pair inside only by the rounding of positions shifted by a
# cell (1e-16 of the cell size, relative to overlaps of 1e-3 of it): forces within 1e-8 relative. A missing or wrong
# shift velocity would be off by velGrad·hSize·cellDist, of the order of the velocities themselves)


def close(a, b, tol):
    return (a - b).norm() <= tol * max(a.norm(), b.norm(), 1e-300)


def engines(fast=True, threads=1, ig2=None, allowBig=False):
    return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()], allowBiggerThanPeriod=allowBig),
            InteractionLoop(ig2 or [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                            [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()], sphereFastPath=fast, ompThreads=threads),
            NewtonIntegrator(damping=0)]


def pair(x1, d, hSize=Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 1), v2=Vector3(.3, -.2, .1), w=Vector3(2, -1, 3), velGrad=None, steps=4, fast=True):
    """Two spheres of radius .1, the second at x1 + d (with its velocity and spin), in a periodic cell; after a few
    steps: the interaction's cellDist, its forces and the forces and torques on the bodies."""
    O.reset()
    O.periodic = True
    O.cell.hSize = hSize
    O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
    a = O.bodies.append(utils.sphere(x1, .1))
    b = O.bodies.append(utils.sphere(x1 + d, .1))
    O.bodies[b].state.vel, O.bodies[b].state.angVel = v2, w
    O.engines = engines(fast)
    O.dt = 1e-5
    if velGrad is not None:
        O.cell.velGrad = velGrad  # (the bodies' velocities follow it from the first step on)
    O.run(steps, True)
    i = O.interactions[a, b]
    return (i.cellDist, Vector3(i.phys.normalForce), Vector3(i.phys.shearForce), O.forces.f(a), O.forces.t(a), O.forces.f(b), O.forces.t(b))


class TestAcrossTheBoundary(unittest.TestCase):
    def _compare(self, hSize, velGrad=None, tol=1e-8):
        # for each face, edge and corner n of the cell: the pair with its first sphere near the face(s) opposite to n and
        # its second one beyond them (fractional offset delta), put back by a cell (it is its image that touches), against
        # the same pair in the middle of the cell
        seen = 0
        for n in itertools.product((-1, 0, 1), repeat=3):
            if n == (0, 0, 0): continue
            delta = Vector3(*[a * (-1 if k < 0 else 1) for a, k in zip((.1, .07, .06), n)])
            d = hSize * delta
            ref = pair(hSize * Vector3(.5, .5, .5), d, hSize, velGrad=velGrad)
            self.assertEqual(ref[0], Vector3i(0, 0, 0))
            self.assertGreater(ref[1].norm(), 1)
            x1 = hSize * Vector3(*[(.97 if k > 0 else .03 if k < 0 else .5) for k in n])
            shift = hSize * Vector3(*[float(k) for k in n])
            r = pair(x1, d - shift, hSize, velGrad=velGrad)
            self.assertEqual(r[0], Vector3i(*n), 'the collider gave cellDist %s, not %s' % (r[0], n))
            for j in range(1, 7):
                self.assertTrue(close(r[j], ref[j], tol), '%s: %s != %s (entry %d)' % (n, r[j], ref[j], j))
            seen += 1
        self.assertEqual(seen, 26)

    def testFacesEdgesCorners(self):
        self._compare(Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 1))

    def testSheared(self):
        # a sheared and stretched cell: the shift is hSize·cellDist
        self._compare(Matrix3(1.2, .3, 0, 0, 1, .25, -.1, 0, 1.1))

    def testDeformingCell(self):
        # bodies following a velocity gradient: the image's velocity includes the field's velocity of the shift
        # (without it, the pair across the boundary would see a relative velocity of velGrad·hSize·cellDist more)
        self._compare(Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 1), velGrad=Matrix3(-.5, .8, 0, 0, .3, 0, .4, 0, -.2))

    def testGenericPath(self):
        a = pair(Vector3(.03, .5, .5), Vector3(.17, .06, -.05) - Vector3(1, 0, 0), fast=True)
        b = pair(Vector3(.03, .5, .5), Vector3(.17, .06, -.05) - Vector3(1, 0, 0), fast=False)
        self.assertEqual(a, b)

    def testWallAndBoxFloorAcrossCell(self):
        # a floor (wall, box) bigger than the cell with allowBiggerThanPeriod: a sphere resting on it anywhere, also
        # away from the cell's first period, and by an image across a side face, gets the same force
        forces = []
        for floor in ('wall', 'box'):
            for x in (Vector3(.5, .5, .09), Vector3(3.5, -2.5, .09), Vector3(.5, .5, 1.09)):
                O.reset()
                O.periodic = True
                O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
                O.bodies.append(utils.wall(0, axis=2) if floor == 'wall' else utils.box((.5, .5, -.1), (2, 2, .1), fixed=True))
                O.bodies.append(utils.sphere(x, .1))
                O.engines = engines(allowBig=True)
                O.dt = 1e-5
                O.run(3, True)
                i = O.interactions[0, 1]
                forces.append(Vector3(i.phys.normalForce))
                # (the wall is infinite along x and y: the sphere itself; the box, 4 wide, with the image nearest its
                # centre)
                fl = [-math.floor(x[k]) for k in range(3)]
                self.assertEqual(i.cellDist, Vector3i(0, 0, fl[2]) if floor == 'wall' else Vector3i(*fl))
        for f in forces:
            self.assertTrue(close(f, forces[0], 1e-8) and f[2] > 0, forces)

    def testFacetAcrossCell(self):
        # a facet inside the cell near a face, a sphere across that face: the contact with the sphere's image
        def run(shift):
            O.reset()
            O.periodic = True
            O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
            O.bodies.append(utils.facet([(.9, .4, .4), (.9, .6, .4), (.9, .5, .6)], fixed=True))
            O.bodies.append(utils.sphere(Vector3(.98, .5, .47) + shift, .1))
            O.engines = engines()
            O.dt = 1e-5
            O.run(3, True)
            i = O.interactions[0, 1]
            return i.cellDist, Vector3(i.phys.normalForce)
        c0, f0 = run(Vector3(0, 0, 0))
        c1, f1 = run(Vector3(-1, 0, 0))
        self.assertEqual((c0, c1), (Vector3i(0, 0, 0), Vector3i(1, 0, 0)))
        self.assertTrue(close(f1, f0, 1e-8) and f0.norm() > 1)


class TestColliderInCell(unittest.TestCase):
    def testTooBigBody(self):
        # a sphere spanning half the cell: a clear error naming it, the step not made, the cell and the interactions
        # as they were
        O.reset()
        O.periodic = True
        O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
        O.cell.setBox(2, 2, 2)
        O.bodies.append([utils.sphere((.3, .3, .3), .1), utils.sphere((.6, .3, .3), .1), utils.sphere((.5, .7, .5), .26)])
        O.engines = engines()
        O.dt = 1e-5
        O.cell.velGrad = Matrix3(-.1, 0, 0, 0, 0, 0, 0, 0, 0)
        O.step()
        O.cell.setBox(1, 1, 1)  # (now the third sphere, with its sweep, spans .62)
        cell, it, n = O.cell.dict(), O.iter, len(O.interactions)
        with self.assertRaisesRegex(RuntimeError, 'body #2 spans .* half of the cell.*allowBiggerThanPeriod'):
            O.step()
        self.assertEqual((O.cell.dict(), O.iter, len(O.interactions)), (cell, it, n))
        # the cell made larger: it runs
        O.cell.setBox(2, 2, 2)
        O.step()
        self.assertEqual(O.iter, it + 1)

    def testEveryTouchingPairFound(self):
        # in a sheared cell, against all pairs and all neighbouring images: every pair of spheres whose images touch has
        # its interaction, with that image's cellDist (the positions spread over several periods: they are never
        # wrapped)
        import random
        rnd = random.Random(3)
        O.reset()
        O.periodic = True
        O.cell.hSize = Matrix3(1, .35, -.2, 0, 1.1, .3, 0, 0, .9)
        H = O.cell.hSize
        O.bodies.append([utils.sphere(H * Vector3(rnd.uniform(-1, 2), rnd.uniform(0, 1), rnd.uniform(-2, 1)), rnd.uniform(.05, .08)) for k in range(200)])
        O.engines = [InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0)]
        O.step()
        found = {(i.id1, i.id2): i.cellDist for i in O.interactions.all()}
        bs = list(O.bodies)
        touching = 0
        for a in range(len(bs)):
            for b in range(a + 1, len(bs)):
                x1, x2, r = bs[a].state.pos, bs[b].state.pos, bs[a].shape.radius + bs[b].shape.radius
                n = H.inverse() * (x1 - x2)  # (the image of #2 near #1: about n cells away)
                base = Vector3i(*[int(math.floor(n[k] + .5)) for k in range(3)])
                for c in itertools.product((-1, 0, 1), repeat=3):
                    cd = base + Vector3i(*c)
                    if (x2 + H * Vector3(*[float(k) for k in cd]) - x1).norm() < r:
                        touching += 1
                        self.assertEqual(found.get((a, b)), cd, 'pair %d+%d touching with cellDist %s' % (a, b, cd))
        self.assertGreater(touching, 30)

    def testCellDistOfTheNearestImage(self):
        # bodies far outside the cell (positions are never wrapped): the interaction is with the image near the first
        # body, cellDist = the difference of their cells
        x1 = Vector3(.5, .5, .5) + Vector3(3, -2, 1)
        x2 = Vector3(.5, .5, .5) + Vector3(.15, 0, 0) + Vector3(-1, 4, 0)
        O.reset()
        O.periodic = True
        O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
        O.bodies.append([utils.sphere(x1, .1), utils.sphere(x2, .1)])
        O.engines = engines()
        O.dt = 1e-5
        O.step()
        i = O.interactions[0, 1]
        self.assertEqual(i.cellDist, Vector3i(4, -6, 1))
        self.assertAlmostEqual(i.geom.penetrationDepth, .05, delta=1e-12)

    def testCellCompressionBringsImagesTogether(self):
        # two spheres that do not move (homoDeform=0), apart across the boundary; the cell shrinks until their images
        # touch: the collider runs again as the cell changes and the contact appears when the distance says so
        O.reset()
        O.periodic = True
        O.cell.homoDeform = 0
        O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
        O.bodies.append([utils.sphere((.15, .5, .5), .1), utils.sphere((.8, .5, .5), .1)])
        for b in O.bodies:
            b.state.blockedDOFs = 'xyzXYZ'
        O.engines = engines()
        O.dt = 1e-3
        O.cell.velGrad = Matrix3(-.5, 0, 0, 0, 0, 0, 0, 0, 0)
        O.step()
        touching = []
        for k in range(400):
            O.step()
            gap = O.cell.hSize[0, 0] - .65 - .2  # (the image of #2 at .8 - Lx; #1 at .15)
            i = O.interactions[0, 1] if O.interactions.has(0, 1) else None
            touching.append((gap < 0, i is not None and i.isReal))
        # (the contact is made in the step its overlap is positive, with the cell of that step)
        first = next(k for k, (g, r) in enumerate(touching) if r)
        self.assertTrue(any(g for g, r in touching))
        self.assertLessEqual(abs(first - next(k for k, (g, r) in enumerate(touching) if g)), 1)
        self.assertEqual(O.interactions[0, 1].cellDist, Vector3i(-1, 0, 0))


class TestFlipCell(unittest.TestCase):
    def _scene(self):
        O.reset()
        O.periodic = True
        O.cell.hSize = Matrix3(1, 0, .7, 0, 1, 0, 0, 0, 1)  # (sheared: col z leans by .7 along x)
        O.materials.append(FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5))
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.1, rRelFuzz=.2, periodic=True, num=50, seed=4)
        for c, r in sp:
            O.bodies.append(utils.sphere(O.cell.hSize * c, r * 1.2))
        O.engines = engines()
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(5, True)

    def testFlipKeepsForces(self):
        # flipping a sheared cell: hSize's column z minus column x (the nearest to the axes), every interaction keeps
        # its image (cellDist adjusted), the next steps give the same forces as without the flip
        self._scene()
        O.run(5, True)
        ref = {(i.id1, i.id2): Vector3(i.phys.normalForce) for i in O.interactions}
        self._scene()
        H = Matrix3(O.cell.hSize)
        cells = {(i.id1, i.id2): Vector3i(i.cellDist) for i in O.interactions}
        flip = utils.flipCell()
        self.assertEqual(flip, Matrix3(0, 0, -1, 0, 0, 0, 0, 0, 0))
        self.assertEqual(O.cell.hSize, Matrix3(1, 0, .7 - 1, 0, 1, 0, 0, 0, 1))
        M = Matrix3.Identity + flip
        for i in O.interactions:
            c = cells[(i.id1, i.id2)]
            self.assertTrue(close(O.cell.hSize * Vector3(*[float(k) for k in i.cellDist]), H * Vector3(*[float(k) for k in c]), 1e-15) or c == Vector3i(0, 0, 0))
        self.assertEqual(utils.flipCell(), Matrix3.Zero)  # (nothing more to flip)
        O.run(5, True)
        now = {(i.id1, i.id2): Vector3(i.phys.normalForce) for i in O.interactions}
        self.assertEqual(set(now), set(ref))
        crossing = 0
        for k in ref:
            self.assertTrue(close(now[k], ref[k], 1e-8), (k, now[k], ref[k]))
        self.assertGreater(sum(1 for i in O.interactions if i.cellDist != Vector3i(0, 0, 0)), 5)

    def testGivenFlipAndErrors(self):
        self._scene()
        H = Matrix3(O.cell.hSize)
        before = O.cell.dict()
        for bad, msg in ((Matrix3(0, 1, 0, 1, 0, 0, 0, 0, 0), 'determinant'), (Matrix3(0, .5, 0, 0, 0, 0, 0, 0, 0), 'integers'),
                         (Matrix3(1, 0, 0, 0, 0, 0, 0, 0, 0), 'diagonal')):
            with self.assertRaisesRegex(ValueError, msg):
                utils.flipCell(bad)
            self.assertEqual(O.cell.dict(), before)
        f = Matrix3(0, 0, -1, 0, 0, 0, 0, 0, 0)
        self.assertEqual(utils.flipCell(f), f)
        self.assertEqual(O.cell.hSize, H * (Matrix3.Identity + f))
        O.periodic = False
        with self.assertRaisesRegex(RuntimeError, 'not periodic'):
            utils.flipCell()


def shearedBox(fast, threads=1, energy=False, law='cs', stopAt=None):
    """Spheres overlapping in a sheared periodic cell that shears further and compresses (until step stopAt: then the
    cell stays as it is): contacts across every face, forming and ending."""
    O.reset()
    O.periodic = True
    O.trackEnergy = energy
    O.cell.hSize = Matrix3(1, 0, .2, 0, 1, 0, 0, 0, 1)
    if law == 'cs':
        mat, ip2, law2 = FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5), Ip2_FrictMat_FrictMat_FrictPhys(), Law2_ScGeom_FrictPhys_CundallStrack()
    elif law == 'mindlin':
        mat, ip2, law2 = FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5), Ip2_FrictMat_FrictMat_MindlinPhys(en=.5), Law2_ScGeom_MindlinPhys_Mindlin(includeMoment=True)
    elif law == 'viscel':
        mat, ip2, law2 = ViscElMat(tc=2e-3, en=.5, et=.6, young=1e6, density=2000, frictionAngle=.5), Ip2_ViscElMat_ViscElMat_ViscElPhys(), Law2_ScGeom_ViscElPhys_Basic()
    elif law == 'cohfrict':
        mat = CohFrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5, isCohesive=True, normalCohesion=1e4, shearCohesion=1e4, momentRotationLaw=True,
                          etaRoll=.1)
        ip2, law2 = Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionOnNewContacts=True), Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True)
    O.materials.append(mat)
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.05, rRelFuzz=.3, periodic=True, num=500, seed=2)
    for k, (c, r) in enumerate(sp):
        b = utils.sphere(O.cell.hSize * c, r * 1.15)
        b.state.vel = (.1 * ((k * 7) % 5 - 2), .1 * ((k * 3) % 5 - 2), 0)
        b.state.angVel = (((k * 11) % 7 - 3), 0, ((k * 5) % 7 - 3))
        O.bodies.append(b)
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D() if law == 'cohfrict' else Ig2_Sphere_Sphere_ScGeom()], [ip2], [law2], sphereFastPath=fast,
                                 ompThreads=threads), NewtonIntegrator(damping=.1)]
    if stopAt: O.engines += [PyRunner(iterPeriod=stopAt, nDo=2, command='O.cell.velGrad=Matrix3.Zero')]
    O.dt = 2e-3 / 40 if law == 'viscel' else .3 * utils.PWaveTimeStep()
    O.cell.velGrad = Matrix3(-.5, 0, 2, 0, -.5, 0, 0, 0, -.5)


class TestPeriodicFastPath(unittest.TestCase):
    def _compare(self, law, row, steps=120, stopAt=None, cases=((1, False), (1, True), (2, False), (2, True))):
        for threads, energy in cases:
            runs = []
            for fast in (True, False):
                shearedBox(fast, threads, energy, law, stopAt)
                before = wrapper._fusedKernelsShifted()[row]
                with Counting(self, fast, row):
                    O.run(steps, True)
                shifted = wrapper._fusedKernelsShifted()[row] - before
                if fast and law != 'cohfrict': self.assertGreater(shifted, 1000, 'the fast path did not serve contacts across the cell')
                else: self.assertEqual(shifted, 0)  # (CohFrict's contacts across the cell take the generic path: its rare cases read the bodies)
                self.assertGreater(sum(1 for i in O.interactions if i.cellDist != Vector3i(0, 0, 0)), 20)
                runs.append(([(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies],
                             sorted((i.id1, i.id2, tuple(i.cellDist), tuple(i.phys.normalForce), tuple(i.phys.shearForce)) for i in O.interactions),
                             sorted(O.energy.items())))
            self.assertEqual(runs[0], runs[1], '%s: the fast path differs from the generic one in a periodic cell (%d threads, energies %s)' % (law, threads, energy))

    def testCundallStrack(self):
        self._compare('cs', 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack')

    def testMindlin(self):
        self._compare('mindlin', 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_MindlinPhys_Mindlin', cases=((1, False), (2, True)))

    def testViscEl(self):
        self._compare('viscel', 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_ViscElPhys_Basic', cases=((1, False), (2, True)))

    def testCohFrict(self):
        # the fused kernel for the contacts inside the cell, the generic path for those across it, in one walk
        self._compare('cohfrict', 'Ig2_Sphere_Sphere_ScGeom6D+Law2_ScGeom6D_CohFrictPhys_CohesionMoment', cases=((1, False), (2, True)))

    def testCellStopping(self):
        # the cell deforms, then stays: pairs across it sleep as the others once it does not move
        self._compare('cs', 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack', steps=200, stopAt=50, cases=((1, False), (2, True)))


if __name__ == '__main__':
    unittest.main()
