"""Sphere factories (issue 19): SpheresFactory's mass flow rate, size distributions (uniform radii, PSD by number or by
mass, exact diameters or classes), goalMass, maxParticles, maxMass, stopIfFailed, the regions of BoxFactory and
CircularFactory, the velocities; the bodies they add while the simulation runs are seen by the collider and the
contact loop. Checked against the documented definitions, with stated tolerances."""
import math
import unittest

from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests._fastpath import Counting


def engines(factory, gravity=(0, 0, -9.81), before=True):
    loop = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()]),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                            [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()])]
    newton = NewtonIntegrator(gravity=gravity, damping=.3)
    return loop + ([factory, newton] if before else [newton, factory])


class FactoryCase(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.materials.append(FrictMat(density=2000, young=1e7, label='mat'))
        O.dt = 1e-4

    def tearDown(self):
        O.pause()
        O.reset()

    def created(self, f):
        return [O.bodies[i] for i in f.ids if O.bodies[i] is not None]

    def assertNoOverlap(self, bodies, tol=1e-12):
        for i, a in enumerate(bodies):
            for b in bodies[:i]:
                d = (a.state.pos - b.state.pos).norm()
                self.assertGreaterEqual(d, a.shape.radius + b.shape.radius - tol, 'spheres #%d and #%d overlap' % (a.id, b.id))


class TestMassFlow(FactoryCase):
    def testMassFlowRateAndRegion(self):
        # goalMass grows by massFlowRate·dt per step; the factory makes spheres while its mass is below it, so
        # totalMass lies within one sphere's mass above goalMass; the bodies' masses add up to totalMass; every
        # sphere lies inside the box (the region less its radius) without overlapping another or the floor
        O.bodies.append(utils.wall((0, 0, .41), axis=2))
        f = BoxFactory(center=(0, 0, .5), extents=(.3, .3, .1), rMin=.01, rMax=.02, massFlowRate=100, maxParticles=-1, materialId=0)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(300, True)
        mMax = 2000 * 4. / 3 * math.pi * .02 ** 3
        self.assertAlmostEqual(f.goalMass, 100 * 300 * 1e-4, delta=1e-12)
        self.assertGreaterEqual(f.totalMass, f.goalMass - 1e-12)
        self.assertLess(f.totalMass, f.goalMass + mMax)
        bs = self.created(f)
        self.assertGreater(len(bs), 50)
        self.assertEqual(len(bs), f.numParticles)
        self.assertEqual(len(f.ids), f.numParticles)
        self.assertAlmostEqual(sum(b.state.mass for b in bs), f.totalMass, delta=1e-12)
        self.assertAlmostEqual(sum(4. / 3 * math.pi * b.shape.radius ** 3 for b in bs), f.totalVolume, delta=1e-12)
        for b in bs:
            r = b.shape.radius
            self.assertTrue(.01 <= r <= .02)
            self.assertAlmostEqual(b.state.mass, 2000 * 4. / 3 * math.pi * r ** 3, delta=1e-12)
            self.assertAlmostEqual(b.state.inertia[0], .4 * b.state.mass * r * r, delta=1e-15)
            self.assertEqual(b.mat.label, 'mat')
            self.assertEqual(b.state.vel, Vector3(0, 0, 0))  # (no velocity given)
            for k, (c, e) in enumerate(zip((0, 0, .5), (.3, .3, .1))):
                self.assertLessEqual(abs(b.state.pos[k] - c), e - r + 1e-12)
            self.assertGreaterEqual(b.state.pos[2] - .41, r)  # (not into the wall, which cuts the region)
        self.assertNoOverlap(bs)
        self.assertEqual(O.interactions.countReal(), 0)

    def testVelocities(self):
        # norm uniform in [vMin, vMax], direction within vAngle of normalVel (or normal): checked on the spheres of the
        # first step, before anything touched them
        f = BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), rMin=.01, rMax=.01, massFlowRate=1e5, maxParticles=-1, normal=(0, 0, 1),
                       normalVel=(1, 0, 0), vMin=.5, vMax=1, vAngle=.4)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.step()
        bs = self.created(f)
        self.assertGreater(len(bs), 50)
        for b in bs:
            v = b.state.vel
            self.assertTrue(.5 - 1e-12 <= v.norm() <= 1 + 1e-12, v)
            self.assertLessEqual(math.acos(max(-1, min(1, v[0] / v.norm()))), .4 + 1e-9)
        # (the cone is filled: some deviate by more than half the angle)
        self.assertTrue(any(math.acos(b.state.vel[0] / b.state.vel.norm()) > .2 for b in bs))

    def testMaxParticlesAndMaxMass(self):
        f = BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), rMin=.02, rMax=.02, massFlowRate=1e4, maxParticles=7)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(20, True)
        self.assertEqual(f.numParticles, 7)
        self.assertEqual(len(O.bodies), 7)
        self.assertGreater(f.goalMass, f.totalMass)  # (the goal grows on; the count stops the factory)
        O.reset()
        O.materials.append(FrictMat(density=2000))
        m1 = 2000 * 4. / 3 * math.pi * .02 ** 3
        f = BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), rMin=.02, rMax=.02, massFlowRate=1e4, maxParticles=-1, maxMass=10.5 * m1)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.dt = 1e-4
        O.run(20, True)
        # stops at the first sphere that reaches maxMass: 11 spheres
        self.assertEqual(f.numParticles, 11)
        self.assertAlmostEqual(f.totalMass, 11 * m1, delta=1e-12)

    def testStopIfFailed(self):
        # a region that holds one sphere: the second finds no place in maxAttempt tries; stopIfFailed (or silent, which
        # disables the factory without a word) sets massFlowRate to 0, otherwise the factory tries again at the next step
        for stop, silent in ((True, True), (True, False), (False, True), (False, False)):
            O.reset()
            O.materials.append(FrictMat(density=2000))
            f = BoxFactory(center=(0, 0, 0), extents=(.011, .011, .011), rMin=.01, rMax=.01, massFlowRate=10, maxParticles=-1, maxAttempt=100,
                           stopIfFailed=stop, silent=silent)
            O.engines = engines(f, gravity=(0, 0, 0))
            O.dt = 1e-3
            O.run(2, True)
            self.assertEqual(f.numParticles, 1)
            self.assertEqual(f.massFlowRate == 0, stop or silent)

    def testBodiesJoinTheSimulation(self):
        # spheres poured on a floor (the factory before or after NewtonIntegrator): the collider and the contact loop
        # see them; they come to rest on the floor (centre at z = r within the overlap)
        for before in (True, False):
            O.reset()
            O.materials.append(FrictMat(density=2000, young=1e7))
            O.bodies.append(utils.wall((0, 0, 0), axis=2))
            f = BoxFactory(center=(0, 0, .1), extents=(.4, .4, 0), rMin=.02, rMax=.02, massFlowRate=100, maxParticles=10)
            O.engines = engines(f, before=before)
            O.dt = 1e-4
            O.run(6000, True)
            self.assertEqual(f.numParticles, 10)
            for b in self.created(f):
                # at rest on the floor or on a sphere on it; in contact (the contact loop saw the new body)
                self.assertLess(b.state.pos[2], 3 * .02)
                self.assertLess(b.state.vel.norm(), 1e-2)
                self.assertTrue(O.interactions.withBody(b.id))
            self.assertGreater(sum(O.interactions.has(0, b.id, True) for b in self.created(f)), 5)

    def testFastPathSeesNewBodies(self):
        # spheres made while the simulation runs join the contact loop's arrays and fused kernels: the fast path gives
        # the generic path's numbers to the bit (the factory's random numbers fixed by a saved state)
        O.bodies.append(utils.wall((0, 0, 0), axis=2))
        f = BoxFactory(center=(0, 0, .1), extents=(.06, .06, .02), rMin=.008, rMax=.012, massFlowRate=2, maxParticles=80)
        O.engines = engines(f)
        O.step()
        O.saveTmp('start')
        out = []
        for fast in (True, False):
            O.loadTmp('start')
            O.engines[2].sphereFastPath = fast
            with Counting(self, fast, 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'):
                O.run(5000, True)
            out.append([tuple(b.state.pos) for b in O.bodies])
        self.assertEqual(len(out[0]), 81)
        self.assertEqual(out[0], out[1])

    def testSaveLoadContinues(self):
        # the random numbers are saved with the factory: a run of N steps equals N/2, save, load, N/2
        f = BoxFactory(center=(0, 0, 0), extents=(.5, .5, .5), rMin=.01, rMax=.03, massFlowRate=200, maxParticles=-1, vMax=1,
                       normal=(1, 0, 0), vAngle=1)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(20, True)
        O.saveTmp('half')
        O.run(20, True)
        a = [(b.state.pos, b.shape.radius) for b in O.bodies]
        O.loadTmp('half')
        O.run(20, True)
        self.assertEqual([(b.state.pos, b.shape.radius) for b in O.bodies], a)


class TestPSD(FactoryCase):
    def shares(self, f, key):
        got = {}
        for b in self.created(f):
            d = round(2 * b.shape.radius, 9)
            got[d] = got.get(d, 0) + key(b)
        return got

    def testByMassExactDiameters(self):
        # PSDcum (cumulative, normalised by its last value) gives each diameter its share of the mass: the class most
        # behind its share is made next, so each share is met within one particle of that class
        sizes, cum = [.02, .04, .06], [20, 50, 100]
        f = BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), PSDsizes=sizes, PSDcum=cum, massFlowRate=1000, maxParticles=-1)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(100, True)
        got = self.shares(f, lambda b: b.state.mass)
        self.assertEqual(sorted(got), sizes)
        # (a class falls behind by its share of the largest particle when one is made, and is within one of its own
        # particles of its share when it is made itself)
        mMax = 2000 * math.pi / 6 * .06 ** 3
        for d, share in zip(sizes, (.2, .3, .5)):
            m1 = 2000 * math.pi / 6 * d ** 3
            self.assertLess(abs(got[d] - share * f.totalMass), (m1 + share * mMax) * 1.0001, 'diameter %g' % d)

    def testByNumberInClasses(self):
        # PSDcalculateMass=False: shares of the number; exactDiam=False: diameters uniform within the classes
        sizes, cum = [.02, .03, .05], [.25, 1]
        f = CircularFactory(center=(0, 0, 0), radius=1, length=1, normal=(0, 1, 0), PSDsizes=sizes, PSDcum=cum, PSDcalculateMass=False,
                            exactDiam=False, massFlowRate=2000, maxParticles=200)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(200, True)
        self.assertEqual(f.numParticles, 200)
        small = [b for b in self.created(f) if 2 * b.shape.radius < .03]
        self.assertEqual(len(small), 50)  # (a quarter of 200: the class furthest behind is made next)
        for b in self.created(f):
            self.assertTrue(.02 <= 2 * b.shape.radius <= .05)

    def testErrors(self):
        for kw, err, msg in [
                (dict(center=(0, 0, 0), extents=(1, 1, 1), PSDsizes=[.1, .2], PSDcum=[1]), ValueError, 'PSDsizes has 2 diameters'),
                (dict(center=(0, 0, 0), extents=(1, 1, 1), PSDsizes=[.1, .2], PSDcum=[.6, .5]), ValueError, 'must be cumulative'),
                (dict(center=(0, 0, 0), extents=(1, 1, 1)), ValueError, 'radii rMin'),
                (dict(extents=(1, 1, 1), rMin=.1), ValueError, 'center must be given'),
                (dict(center=(0, 0, 0), extents=(1, 1, 1), rMin=.1, materialId=5), IndexError, 'materialId=5'),
                (dict(center=(0, 0, 0), extents=(1, 1, 1), rMin=.1, vMax=1), ValueError, 'needs a direction')]:
            O.engines = [BoxFactory(massFlowRate=1, **kw)]
            with self.assertRaisesRegex(err, msg):
                O.step()
        O.engines = [BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), rMin=.1)]
        with self.assertRaisesRegex(ValueError, 'massFlowRate must be given'):
            O.step()
        O.engines = [CircularFactory(center=(0, 0, 0), radius=1, rMin=.1, massFlowRate=1)]
        with self.assertRaisesRegex(ValueError, 'normal must be given'):
            O.step()
        O.reset()
        O.engines = [BoxFactory(center=(0, 0, 0), extents=(1, 1, 1), rMin=.1, massFlowRate=1)]
        with self.assertRaisesRegex(ValueError, 'O.materials is empty'):
            O.step()


class TestCircularFactory(FactoryCase):
    def testRegion(self):
        # a cylinder of radius R and length L about its axis through the centre: each sphere within R - r of the axis
        # and L/2 - r of the centre along it; none overlaps another or the facets around
        n = Vector3(1, 1, 0).normalized()
        c = Vector3(.5, .2, -.1)
        O.bodies.append(utils.facet([c + Vector3(0, 0, .06), c + Vector3(1, -1, .06), c + Vector3(-1, 1, .06) + n]))
        f = CircularFactory(center=c, radius=.2, length=.3, normal=n, rMin=.01, rMax=.02, massFlowRate=500, maxParticles=60)
        O.engines = engines(f, gravity=(0, 0, 0))
        O.run(100, True)
        bs = self.created(f)
        self.assertEqual(len(bs), 60)
        for b in bs:
            d = b.state.pos - c
            h = d.dot(n)
            self.assertLessEqual((d - h * n).norm(), .2 - b.shape.radius + 1e-12)
            self.assertLessEqual(abs(h), .15 - b.shape.radius + 1e-12)
        self.assertNoOverlap(bs)
        self.assertEqual([i for i in O.interactions], [])  # (nothing touches: no contact, the facet's neither)


if __name__ == '__main__':
    unittest.main()
