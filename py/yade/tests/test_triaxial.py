"""Engines that drive a test (issue 19): the boundary controllers of a box of six walls (TriaxialStressController and its
deprecated state machines), TriaxialTest (the FileGenerator contract), pack.randomDensePack's triaxial route,
UniaxialStrainer, the simple shear box engines, the recorders and DomainLimiter. Checked against the documented
definitions (logarithmic strain, stress = wall force / face area, porosity from the box and the spheres, the Love-Weber
stress of utils.getStress in equilibrium) and closed forms, with stated tolerances."""
import math
import os
import shutil
import tempfile
import unittest

from yade import O, pack, utils
from yade.minieigenHP import Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests._fastpath import Counting


def boxEngines(controller, damping=.2, extra=()):
    return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                            [Law2_ScGeom_FrictPhys_CundallStrack()]),
            GlobalStiffnessTimeStepper(timeStepUpdateInterval=50, timestepSafetyCoefficient=.8), controller] + list(extra) + [
            NewtonIntegrator(damping=damping)]


def innerSizes(triax):
    """The box's sizes from the walls' positions and their thickness (the documented width, height, depth)."""
    ids = [triax.wall_left_id, triax.wall_right_id, triax.wall_bottom_id, triax.wall_top_id, triax.wall_back_id, triax.wall_front_id]
    L = []
    for k in range(3):
        lo, hi = O.bodies[ids[2 * k]], O.bodies[ids[2 * k + 1]]
        hl = triax.thickness / 2 if triax.thickness >= 0 else lo.shape.extents[k]
        hh = triax.thickness / 2 if triax.thickness >= 0 else hi.shape.extents[k]
        L.append((hi.state.pos[k] - hh) - (lo.state.pos[k] + hl))
    return L


class InTmpDir(unittest.TestCase):
    """Tests whose engines may write files (recorders, TriaxialTest's WallStresses) run in a temporary directory."""

    def setUp(self):
        O.reset()
        self.cwd = os.getcwd()
        self.tmp = tempfile.mkdtemp(prefix='yade-triax-')
        os.chdir(self.tmp)

    def tearDown(self):
        O.pause()
        os.chdir(self.cwd)
        shutil.rmtree(self.tmp, ignore_errors=True)
        O.reset()


class TestTriaxialTest(InTmpDir):
    def testGuidedTour(self):
        # the guided tour: TriaxialTest(numberOfGrains=200).load() gives 206 bodies (200 spheres and 6 walls); the
        # timing example lists its engines in this order; O.dt set by hand advances time by it
        TriaxialTest(numberOfGrains=200).load()
        self.assertEqual(len(O.bodies), 206)
        self.assertEqual([type(e).__name__ for e in O.engines],
                         ['ForceResetter', 'InsertionSortCollider', 'InteractionLoop', 'GlobalStiffnessTimeStepper',
                          'TriaxialCompressionEngine', 'TriaxialStateRecorder', 'NewtonIntegrator'])
        self.assertEqual(sum(isinstance(b.shape, Sphere) for b in O.bodies), 200)
        self.assertEqual([type(O.bodies[i].shape).__name__ for i in range(6)], ['Box'] * 6)
        self.assertEqual(O.iter, 0)
        O.dt = 1e-4
        O.dynDt = False
        O.step()
        self.assertEqual(O.iter, 1)
        self.assertAlmostEqual(O.time, 1e-4, delta=1e-15)
        # the recorder writes its file (WallStresses, with the variables' names in its first line)
        O.run(40, True)
        with open('WallStresses') as f:
            head = f.readline().split()
        self.assertEqual(head[:7], ['iteration', 's11', 's22', 's33', 'e11', 'e22', 'e33'])

    def testGenerateThenLoad(self):
        # the user's manual: tt.generate("test.yade"); O.load("test.yade"); the current scene is not touched by
        # generate (a body appended before stays alone)
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        TriaxialTest(numberOfGrains=50, noFiles=True).generate('test.yade')
        self.assertEqual(len(O.bodies), 1)
        O.load('test.yade')
        self.assertEqual(len(O.bodies), 56)
        self.assertIsInstance(O.engines[4], TriaxialCompressionEngine)
        O.run(10, True)

    def testCompactionReachesConfiningStress(self):
        # isotropic compaction between the walls to sigmaIsoCompaction, until stable (then limbo and a stop: no
        # triaxial loading); the documented outputs checked against their definitions and utils
        TriaxialTest(numberOfGrains=150, noFiles=True, autoCompressionActivation=False, autoStopSimulation=True, seed=1).load()
        triax = O.engines[4]
        L0 = innerSizes(triax)
        for i in range(40):
            O.run(500, True)
            if triax.currentState == 5:
                break
        self.assertEqual(triax.currentState, 5, 'the compaction did not end (stable at the confining stress)')
        self.assertFalse(O.running)
        sigma = -50000.
        # the mean stress is the goal within 1 % (the transition's criterion), each wall's stress within 5 %
        self.assertLess(abs(triax.meanStress - sigma), .01 * abs(sigma))
        for i in range(6):
            self.assertLess(abs(triax.stress(i)[i // 2] - sigma), .05 * abs(sigma), 'wall %d: %s' % (i, triax.stress(i)))
        # the unbalanced force: what utils computes from the same forces (the step's, still in the container), to
        # rounding; below StabilityCriterion
        self.assertAlmostEqual(triax.UnbalancedForce, utils.unbalancedForce(), delta=1e-12)
        self.assertLessEqual(triax.UnbalancedForce, 0.01)
        # sizes, volume, strain, porosity by their definitions (to rounding): one more step, in limbo the walls stand
        # still, so that the engine's measure and the positions after the step are of the same walls
        O.step()
        L = innerSizes(triax)
        for k, name in enumerate(('width', 'height', 'depth')):
            self.assertAlmostEqual(getattr(triax, name), L[k], delta=1e-12)
            self.assertAlmostEqual(triax.strain[k], math.log(L[k] / L0[k]), delta=1e-12)
        self.assertAlmostEqual(triax.boxVolume, L[0] * L[1] * L[2], delta=1e-12)
        self.assertAlmostEqual(triax.porosity, utils.porosity(triax.boxVolume), delta=1e-12)
        self.assertAlmostEqual(triax.spheresVolume, utils.getSpheresVolume(), delta=1e-12)
        self.assertAlmostEqual(triax.volumetricStrain, sum(triax.strain), delta=1e-12)
        self.assertTrue(.3 < triax.porosity < .5, triax.porosity)  # (a packing, not a cloud; its value is the physics')
        # the boundary stress and the Love-Weber stress of the contacts inside agree in equilibrium (within 3 %: the
        # unbalanced force is below 1 %, the overlaps and the walls' thickness add a fraction of a percent)
        s = utils.getStress(triax.boxVolume)
        for k in range(3):
            wall = .5 * (triax.stress(2 * k)[k] + triax.stress(2 * k + 1)[k])
            self.assertLess(abs(s[k, k] - wall), .03 * abs(wall), 'axis %d: getStress %g, walls %g' % (k, s[k, k], wall))
        # utils.voxelPorosityTriaxial: the voxels of the box between the walls (overlaps counted once, voxels of 1/100
        # of the box: within 0.01 of the porosity); an offset takes a smaller box, whose porosity is lower (the
        # packing is looser at the walls)
        v0 = utils.voxelPorosityTriaxial(triax, 100, 0)
        self.assertLess(abs(v0 - triax.porosity), .01)
        self.assertLess(utils.voxelPorosityTriaxial(triax, 100, .05), v0)
        with self.assertRaises(TypeError):
            utils.voxelPorosityTriaxial(O.engines[0])
        # the walls did not go through the spheres: every sphere is inside the box
        for b in O.bodies:
            if isinstance(b.shape, Sphere):
                for k in range(3):
                    self.assertTrue(O.bodies[2 * k].state.pos[k] < b.state.pos[k] < O.bodies[2 * k + 1].state.pos[k])

    def testTriaxialLoading(self):
        # compaction, then the deviatoric loading: the axial (y) strain rate reaches strainRate (>0 compresses), the
        # lateral walls keep sigmaLateralConfinement, the loading stops at epsilonMax (state 5, autoStopSimulation)
        TriaxialTest(numberOfGrains=120, noFiles=True, strainRate=.2, autoStopSimulation=True, seed=2).load()
        triax = O.engines[4]
        triax.epsilonMax = .03
        hLoad = None
        for i in range(80):
            O.run(250, True)
            if triax.currentState == 3 and hLoad is None:
                hLoad = triax.height0
            if triax.currentState == 5:
                break
        self.assertIsNotNone(hLoad, 'the loading never started')
        self.assertEqual(triax.currentState, 5)
        # the strain of the loading counts from its start; it stops at epsilonMax within one step's increment
        self.assertAlmostEqual(triax.uniaxialEpsilonCurr, triax.strain[1], delta=1e-12)
        self.assertAlmostEqual(triax.strain[1], math.log(triax.height / hLoad), delta=1e-12)
        self.assertLess(triax.strain[1], -.03 + 1e-12)
        self.assertGreater(triax.strain[1], -.03 - triax.strainRate * O.dt * 1.01)
        # the rate approaches the target as c_n = r - (r - c_(n-1))·strainDamping; the measured rate of the last step is
        # the one imposed in the step before, -c_(n-1) (ln(1+ε̇dt)/dt: within 1e-3 relative)
        # (TriaxialCompressionEngine.strainRate is its target; the controller's measured strainRate is the base's property)
        prev = .2 - (.2 - triax.currentStrainRate) / .99
        measured = TriaxialStressController.strainRate.__get__(triax)
        self.assertAlmostEqual(measured[1], -prev, delta=1e-3 * prev)
        self.assertTrue(.1 < triax.currentStrainRate <= .2)
        self.assertGreater(triax.maxStress, 50000)  # (the deviatoric loading increases the axial stress)
        for i in (0, 1, 4, 5):
            self.assertLess(abs(triax.stress(i)[i // 2] + 50000), .1 * 50000, 'lateral wall %d: %s' % (i, triax.stress(i)))


class TestStressController(unittest.TestCase):
    def setUp(self):
        O.reset()

    def tearDown(self):
        O.pause()
        O.reset()

    def buildCloud(self, n=120, young=5e6, walls=True, seed=1):
        O.materials.append(FrictMat(young=young, poisson=.5, frictionAngle=math.radians(30), density=2600, label='spheres'))
        O.materials.append(FrictMat(young=young, poisson=.5, frictionAngle=0, density=0, label='walls'))
        mn, mx = Vector3(0, 0, 0), Vector3(1, 1, 1)
        if walls:
            O.bodies.append(utils.aabbWalls([mn, mx], thickness=0, material='walls'))  # (not fixed: the controller fixes them)
        sp = pack.SpherePack()
        sp.makeCloud(mn, mx, -1, .3, n, False, .9, seed=seed)
        sp.toSimulation(material='spheres')

    def testInternalCompactionTutorial(self):
        # the tutorial's route: walls from utils.aabbWalls appended before the spheres (the default ids), particles
        # growing to the mean stress; the walls stay where they are
        young = 5e6
        self.buildCloud(young=young)
        r0 = {b.id: b.shape.radius for b in O.bodies if isinstance(b.shape, Sphere)}
        m0 = {i: O.bodies[i].state.mass for i in r0}
        wall0 = [Vector3(O.bodies[i].state.pos) for i in range(6)]
        triax = TriaxialStressController(maxMultiplier=1. + 2e4 / young, finalMaxMultiplier=1. + 2e3 / young, thickness=0, stressMask=7,
                                         internalCompaction=True, label='triax')
        O.engines = boxEngines(triax)
        triax.goal1 = triax.goal2 = triax.goal3 = -10000
        for i in range(30):
            O.run(500, True)
            if utils.unbalancedForce() < .001 and abs(-10000 - triax.meanStress) / 10000 < .001:
                break
        self.assertLess(abs(triax.meanStress + 10000), 10)  # (the tutorial's criterion: 0.1 %)
        self.assertEqual([Vector3(O.bodies[i].state.pos) for i in range(6)], wall0)
        self.assertEqual([O.bodies[i].dynamic for i in range(6)], [False] * 6)  # (boundaries: moved by the controller)
        # one growth factor for all, mass ∝ r³ (to rounding)
        f = [O.bodies[i].shape.radius / r0[i] for i in r0]
        self.assertGreater(f[0], 1.05)
        self.assertLess(max(f) - min(f), 1e-12 * f[0])
        for i in r0:
            self.assertAlmostEqual(O.bodies[i].state.mass / m0[i], f[0] ** 3, delta=1e-9 * f[0] ** 3)
        self.assertAlmostEqual(triax.porosity, utils.porosity(triax.boxVolume), delta=1e-12)
        self.assertAlmostEqual(triax.boxVolume, 1.1 ** 3, delta=1e-12)  # (thickness=0: between the walls' centres)
        # then a strain rate on axis 2 (stressMask 5, the tutorial's deviatoric phase): the measured rate reaches it
        triax.internalCompaction = False
        triax.stressMask = 5
        triax.goal2 = -.02
        triax.goal1 = triax.goal3 = -10000
        O.run(3000, True)
        # (the imposed rate approaches the goal as 0.99ⁿ: 1e-13 after 3000 steps; ln(1+ε̇dt)/dt differs by ε̇²dt/2)
        self.assertAlmostEqual(triax.strainRate[1], -.02, delta=1e-6)
        self.assertLess(abs(triax.stress(0)[0] + 10000), 500)  # (the lateral stress held within 5 %)
        self.assertLess(abs(triax.stress(5)[2] + 10000), 500)

    def testDeactivatedWallStays(self):
        # wall_top_activated=False: the top does not move, the bottom alone gives the axis its strain rate
        self.buildCloud(n=30)
        triax = TriaxialStressController(thickness=0, stressMask=0, internalCompaction=False, wall_top_activated=False, strainDamping=0,
                                         goal1=0, goal2=-.1, goal3=0)
        O.engines = boxEngines(triax)
        O.dt = 1e-4
        O.dynDt = False
        top0 = Vector3(O.bodies[3].state.pos)
        O.run(100, True)
        self.assertEqual(O.bodies[3].state.pos, top0)
        # strain rate -0.1 on axis 1: L(t) = L0 (1 - 0.1 dt)ⁿ in the discrete scheme (the bottom moves by 0.1·L·dt)
        # (the walls of utils.aabbWalls(thickness=0) are 0.1 thick; the controller's thickness=0 measures between their
        # centres: 1.1; the last measure saw 99 steps' motion)
        self.assertAlmostEqual(triax.height, 1.1 * (1 - .1e-4) ** 99, delta=1e-9)
        self.assertAlmostEqual(triax.width, 1.1, delta=1e-12)

    def testThreeDTriaxialStrainControl(self):
        # strain control on the three axes: strainRate_i > 0 compresses; with strainDamping 0 the rate is imposed at once
        self.buildCloud(n=20)
        e = ThreeDTriaxialEngine(thickness=0, stressControl_1=False, stressControl_2=False, stressControl_3=False, strainDamping=0,
                                 strainRate1=.1, strainRate2=.2, strainRate3=.3, internalCompaction=False)
        O.engines = boxEngines(e)
        O.dt = 1e-4
        O.dynDt = False
        O.run(200, True)
        for k, rate in enumerate((.1, .2, .3)):
            # ln L after n steps of dL = -rate·L·dt: n ln(1 - rate dt)
            self.assertAlmostEqual(e.strain[k], 199 * math.log(1 - rate * 1e-4), delta=1e-9)
            self.assertAlmostEqual(e.strainRate[k], math.log(1 - rate * 1e-4) / 1e-4, delta=1e-9)
        self.assertAlmostEqual(e.currentStrainRate2, .2, delta=1e-12)

    def testErrorsNotNaN(self):
        # no walls at all, walls that are spheres, the same wall twice, crossed walls: clear errors
        O.engines = [ForceResetter(), TriaxialStressController(), NewtonIntegrator()]
        with self.assertRaisesRegex(IndexError, 'wall_left_id=0: there is no such body'):
            O.step()
        self.buildCloud(n=10, walls=False)
        with self.assertRaisesRegex(ValueError, 'body #0 is a Sphere, not a wall'):
            O.step()
        O.reset()
        O.bodies.append(utils.aabbWalls([(0, 0, 0), (1, 1, 1)], thickness=.1))
        O.engines = [ForceResetter(), TriaxialStressController(wall_top_id=0), NewtonIntegrator()]
        with self.assertRaisesRegex(ValueError, 'wall_top_id and wall_left_id are both 0'):
            O.step()
        O.engines = [ForceResetter(), TriaxialStressController(wall_left_id=1, wall_right_id=0), NewtonIntegrator()]
        with self.assertRaisesRegex(RuntimeError, 'leave no room between them'):
            O.step()
        with self.assertRaisesRegex(IndexError, 'numbered 0...5'):
            TriaxialStressController().stress(6)
        # six walls and no sphere: finite outputs (no stress, porosity 1), no NaN
        t = TriaxialStressController(internalCompaction=False, goal1=-1, goal2=-1, goal3=-1)
        O.engines = [ForceResetter(), t, NewtonIntegrator()]
        O.dt = 1e-3
        O.run(5, True)
        self.assertEqual(t.porosity, 1)
        self.assertEqual(t.meanStress, 0)
        self.assertTrue(all(math.isfinite(x) for i in range(6) for x in O.bodies[i].state.pos))
        # the walls close in at the axis' maximal velocity when no contact resists (max_vel1 = max_vel·width/height)
        self.assertAlmostEqual(O.bodies[0].state.vel[0], t.max_vel1, delta=1e-12)
        O.engines = [ForceResetter(), TriaxialStateRecorder(file='x', iterPeriod=1, initRun=True)]
        with self.assertRaisesRegex(RuntimeError, 'needs a TriaxialStressController'):
            O.step()
        O.engines = [ForceResetter(), TriaxialCompressionEngine(currentState=9, previousState=9)]
        with self.assertRaisesRegex(ValueError, 'currentState=9'):
            O.step()


class TestFastPath(unittest.TestCase):
    """The controllers move the walls and grow the spheres between the contact loop's steps: the fast path (the spheres'
    arrays, the fused kernels) sees it, and gives the generic path's numbers to the bit."""

    def tearDown(self):
        O.reset()

    def run2(self, internal):
        out = []
        for fast in (True, False):
            TriaxialTest(numberOfGrains=80, noFiles=True, internalCompaction=internal, seed=4).load()
            r0, w0 = O.bodies[10].shape.radius, tuple(O.bodies[0].state.pos)
            O.engines[2].sphereFastPath = fast
            with Counting(self, fast, 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'):
                O.run(400, True)
            out.append([(tuple(b.state.pos), b.shape.radius if isinstance(b.shape, Sphere) else 0) for b in O.bodies])
        return out, r0, w0

    def testWallsAndGrowth(self):
        for internal in (False, True):
            (fast, generic), r0, w0 = self.run2(internal)
            self.assertEqual(fast, generic, 'internalCompaction=%s' % internal)
            # (the spheres grew and the walls stood still, or the walls moved)
            self.assertEqual(fast[10][1] != r0, internal)
            self.assertEqual(fast[0][0] != w0, not internal)


class TestRandomDensePack(unittest.TestCase):
    def tearDown(self):
        O.reset()

    def testFillsItsPredicate(self):
        # the triaxial route: a dense packing, filtered by the predicate (each sphere entirely inside it); the
        # user's scene is left as it was
        O.reset()
        O.bodies.append(utils.sphere((5, 5, 5), 1))
        r, a = .05, .6
        pred = pack.inAlignedBox((0, 0, 0), (a, a, a))
        sp = pack.randomDensePack(pred, radius=r, rRelFuzz=.2, cropLayers=1, returnSpherePack=True, seed=3)
        self.assertEqual(len(O.bodies), 1)
        self.assertEqual(O.thisScene, 0)
        self.assertGreater(len(sp), 100)
        for c, rr in sp:
            self.assertTrue(pred(c, rr), 'sphere %s, %g not inside the predicate' % (c, rr))
            self.assertTrue(r * .8 * (1 - 1e-9) <= rr <= r * 1.2 * (1 + 1e-9))  # (radius ± rRelFuzz)
        # dense: away from the predicate's boundary the spheres cover 55 % of the volume at least (a random dense
        # packing covers 0.6-0.66; the voxels' own error at 100³ is below 1 %)
        O.reset()
        sp.toSimulation()
        inner = 1 - utils.voxelPorosity(100, (2 * r, 2 * r, 2 * r), (a - 2 * r, a - 2 * r, a - 2 * r))
        self.assertGreater(inner, .55)
        self.assertLess(inner, .7)
        # it fills the predicate: the outermost spheres touch its faces within a diameter
        lo, hi = sp.aabb()
        for k in range(3):
            self.assertLess(lo[k], 2 * r)
            self.assertGreater(hi[k], a - 2 * r)
        # bodies by default (filterSpherePack's **kw: material, color)
        O.reset()
        bodies = pack.randomDensePack(pack.inSphere((0, 0, 0), .2), radius=.05, memoizeDb=os.path.join(tempfile.mkdtemp(), 'memo.sqlite'),
                                      color=(1, 0, 0), seed=1)
        self.assertTrue(all(isinstance(b, Body) and b.shape.color == Vector3(1, 0, 0) for b in bodies))
        self.assertTrue(all(b.state.pos.norm() + b.shape.radius <= .2 + 1e-12 for b in bodies))

    def testErrors(self):
        # (spheresInCell takes the periodic route now: test_peristress)
        with self.assertRaisesRegex(ValueError, 'dim='):
            pack.randomDensePack(pack.inHalfSpace((0, 0, 0), (0, 0, 1)), .1)
        with self.assertRaisesRegex(ValueError, 'radius must be positive'):
            pack.randomDensePack(pack.inAlignedBox((0, 0, 0), (1, 1, 1)), 0)


class TestUniaxialStrainer(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testStrainAndStress(self):
        # two overlapping spheres pulled apart: strain = (L - L0)/L0 grows at the rate (setSpeeds: at once); the stress
        # is the contact force over the section (negative: the overlap pushes)
        O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((0, 0, .99), .5)])
        s = UniaxialStrainer(negIds=[0], posIds=[1], axis=2, strainRate=.01, setSpeeds=True, crossSectionArea=.25, stressUpdateInterval=1)
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                     s, NewtonIntegrator(damping=0)]
        O.dt = 1e-3
        O.step()
        self.assertAlmostEqual(s.originalLength, .99, delta=1e-15)
        fn = O.interactions[0, 1].phys.normalForce.norm()
        self.assertAlmostEqual(s.avgStress, -fn / .25, delta=1e-9 * fn)
        O.run(99, True)
        # each end moves by rate·L0/2 per time unit: L = L0 (1 + rate t) exactly, t = 100 dt (the step's motion counted
        # by the next measure: 99 steps)
        self.assertAlmostEqual(s.strain, .01 * 99 * 1e-3, delta=1e-12)
        self.assertAlmostEqual(O.bodies[1].state.pos[2] - O.bodies[0].state.pos[2], .99 * (1 + .01 * .1), delta=1e-12)
        self.assertEqual(O.bodies[0].state.blockedDOFs, 'z')

    def testRampAndStop(self):
        # strain rate ramped over initAccelTime (linear), then stopStrain pauses the simulation
        O.bodies.append([utils.sphere((0, 0, 0), .1), utils.sphere((0, 0, 1), .1)])
        s = UniaxialStrainer(negIds=[0], posIds=[1], axis=2, strainRate=.1, initAccelTime=.01, stopStrain=.002, crossSectionArea=1)
        O.engines = [ForceResetter(), s, NewtonIntegrator(damping=0)]
        O.dt = 1e-4
        O.run(100, True)  # (t = 0.01: the end of the ramp)
        self.assertAlmostEqual(s.currentStrainRate, .1 * 99 / 100, delta=1e-12)
        # the strain of a linear ramp: rate·Σ(k/n)·dt over the steps, rate t²/(2T) for t = T
        self.assertAlmostEqual(s.strain, .1 * 1e-4 * sum(k / 100. for k in range(99)), delta=1e-12)
        O.run()
        O.wait()
        self.assertGreaterEqual(s.strain, .002)
        self.assertLess(s.strain, .002 + .1 * 1e-4 * 1.01)
        self.assertFalse(s.active)


class TestSimpleShear(InTmpDir):
    def makeBox(self, sphere=False):
        # the six plates of SimpleShear (ids as the engines' defaults), empty, or with one sphere pressed between the
        # lower and upper plate
        SimpleShear().generate('ss.yade')
        O.load('ss.yade')
        if not sphere:
            for b in list(O.bodies):
                if isinstance(b.shape, Sphere):
                    O.bodies.erase(b.id)
        else:
            for b in list(O.bodies)[7:]:
                O.bodies.erase(b.id)
            b = O.bodies[6]
            b.state.pos = (.05, .0099, .02)  # (radius 0.002 around: overlaps the lower plate by 1e-4)
            b.shape.radius = .01
            b.state.blockedDOFs = 'xyzXYZ'

    def testGenerated(self):
        SimpleShear().load()
        # the lower plate lowest, the upper highest, left/right along x, back/front along z (the engines' defaults)
        p = [O.bodies[i].state.pos for i in range(6)]
        self.assertTrue(p[1][1] < 0 < .02 < p[3][1] and p[0][0] < 0 < .1 < p[2][0] and p[4][2] < 0 < .04 < p[5][2])
        self.assertTrue(any(isinstance(e, KinemCTDEngine) and e.targetSigma == 2000 for e in O.engines))
        self.assertGreater(len(O.bodies), 100)

    def testCNDKinematics(self):
        # constant normal displacement: the upper plate moves by shearSpeed·dt per step until gammalim; the lateral
        # plates turn to alpha = atan2(height, gamma), from the lower plate's corners
        self.makeBox()
        e = KinemCNDEngine(shearSpeed=.1, gammalim=.001955)
        O.engines = [ForceResetter(), e, NewtonIntegrator(damping=0)]
        O.dt = 1e-4
        top0 = Vector3(O.bodies[3].state.pos)
        O.run(100, True)
        self.assertAlmostEqual(e.gamma, .1 * 1e-4 * 100, delta=1e-15)
        self.assertAlmostEqual(O.bodies[3].state.pos[0] - top0[0], e.gamma, delta=1e-13)
        self.assertEqual(O.bodies[3].state.pos[1], top0[1])
        H = top0[1] - .0005 - 0  # (the upper plate's lower face; the lower plate's upper face at y=0)
        alpha = math.atan2(H, e.gamma)
        left = O.bodies[0].state
        axis, angle = left.ori.toAxisAngle()
        self.assertAlmostEqual(angle * axis[2], alpha - math.pi / 2, delta=1e-12)
        # the left plate's inner face joins the pivot (0, 0) and the upper plate's corner (gamma, H)
        d = Vector3(math.cos(alpha), math.sin(alpha), 0)
        nOut = Vector3(-math.sin(alpha), math.cos(alpha), 0)
        face = left.pos - .0005 * nOut  # (a point of the inner face: the centre less half the thickness)
        self.assertAlmostEqual((face - Vector3(0, 0, face[2])).cross(d).norm(), 0, delta=1e-12)
        O.run(200, True)
        self.assertAlmostEqual(e.gamma, .00196, delta=1e-12)  # (stopped at the first step past gammalim)
        self.assertEqual(O.bodies[3].state.vel, Vector3(0, 0, 0))

    def testCTDAndCNL(self):
        # compression at compSpeed until targetSigma (the sphere's contact force over the plate's area), then CNL
        # keeps the initial force f0 when the plate is displaced
        self.makeBox(sphere=True)
        e = KinemCTDEngine(compSpeed=.01, targetSigma=1000)
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
                     InteractionLoop([Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                     e, NewtonIntegrator(damping=0)]
        O.dt = 1e-5
        y0 = O.bodies[3].state.pos[1]
        O.run(10, True)
        self.assertAlmostEqual(O.bodies[3].state.pos[1], y0 - .01 * 1e-5 * 10, delta=1e-15)
        for i in range(100):
            O.run(100, True)
            if e.compSpeed == 0:
                break
        self.assertEqual(e.compSpeed, 0)
        area = .1 * .04
        sigma = O.forces.f(3)[1] / area / 1000
        self.assertGreaterEqual(sigma, 1000 * (1 - 1e-9))
        kn = O.interactions[3, 6].phys.kn
        self.assertLess(sigma, 1000 + kn * .01 * 1e-5 / area / 1000 * 1.01)  # (within one step's increment)
        self.assertTrue(os.path.exists('_sigma1000.yade.gz'))  # (the save at targetSigma)
        f0 = O.forces.f(3)[1]
        cnl = KinemCNLEngine(shearSpeed=1e-3, gammalim=1, wallDamping=.5)
        O.engines = O.engines[:3] + [cnl, NewtonIntegrator(damping=0)]
        O.step()
        self.assertAlmostEqual(cnl.f0, f0, delta=1e-9 * f0)
        O.bodies[3].state.pos = O.bodies[3].state.pos - Vector3(0, 2e-5, 0)  # (pushed down: more force)
        O.run(60, True)
        self.assertAlmostEqual(O.forces.f(3)[1], f0, delta=1e-3 * f0)  # (brought back: (1-wallDamping)ⁿ of the error)


class TestRecorders(InTmpDir):
    def testForceAndTorque(self):
        # a force added each step to body 1 at (1,2,3): ForceRecorder sums it, TorqueRecorder gives ((x-z0)×F)·axis
        O.bodies.append([utils.sphere((0, 0, 0), .1), utils.sphere((1, 2, 3), .1)])
        fr = ForceRecorder(ids=[0, 1], file='forces.txt', iterPeriod=1, initRun=True)
        tr = TorqueRecorder(ids=[1], file='torque.txt', rotationAxis=(0, 0, 2), zeroPoint=(1, 0, 0), iterPeriod=1, initRun=True)
        O.engines = [ForceResetter(), PyRunner(command='O.forces.addF(1,(4,5,6))', iterPeriod=1), fr, tr]
        O.run(3, True)
        self.assertEqual(fr.totalForce, Vector3(4, 5, 6))
        self.assertAlmostEqual(tr.totalTorque, Vector3(0, 2, 3).cross(Vector3(4, 5, 6))[2], delta=1e-12)
        with open('forces.txt') as f:
            rows = [[float(x) for x in l.split()] for l in f]
        self.assertEqual(len(rows), 3)
        for got, want in zip(rows[-1], [2, 4, 5, 6, math.sqrt(16 + 25 + 36)]):
            self.assertAlmostEqual(got, want, delta=1e-9)  # (12 digits written)
        with open('torque.txt') as f:
            self.assertAlmostEqual(float(f.readlines()[-1].split()[1]), -8, delta=1e-9)  # ((0,2,3)×(4,5,6))·z
        # errors: an empty file name, an id without a body
        O.engines = [ForceResetter(), ForceRecorder(ids=[0], iterPeriod=1, initRun=True)]
        with self.assertRaisesRegex(RuntimeError, 'file is empty'):
            O.step()
        O.engines = [ForceResetter(), ForceRecorder(ids=[7], file='f', iterPeriod=1, initRun=True)]
        with self.assertRaisesRegex(IndexError, 'body #7 does not exist'):
            O.step()

    def testTriaxialStateRecorder(self):
        TriaxialTest(numberOfGrains=40, noFiles=True).load()
        O.engines = O.engines[:5] + [TriaxialStateRecorder(file='state.txt', iterPeriod=5, truncate=True)] + O.engines[5:]
        O.run(21, True)
        with open('state.txt') as f:
            lines = f.readlines()
        self.assertEqual(lines[0].split(), ['iteration', 's11', 's22', 's33', 'e11', 'e22', 'e33', 'unb_force', 'porosity', 'kineticE'])
        self.assertEqual(len(lines), 1 + 4)
        last = [float(x) for x in lines[-1].split()]
        triax = O.engines[4]
        self.assertEqual(last[0], 20)
        self.assertAlmostEqual(last[8], O.engines[5].porosity, delta=1e-9)

    def testDomainLimiter(self):
        # dynamic bodies outside [lo, hi] are erased (mass and volume counted), fixed ones and masked-out ones stay
        O.bodies.append([utils.wall((0, 0, -5), axis=2), utils.sphere((0, 0, 0), .1), utils.sphere((0, 0, 3), .2),
                         utils.sphere((0, 0, 3.5), .1, mask=2), utils.sphere((5, 0, 0), .1, fixed=True)])
        m = O.bodies[2].state.mass
        d = DomainLimiter(lo=(-1, -1, -1), hi=(1, 1, 1), mask=1, iterPeriod=1, initRun=True)
        O.engines = [ForceResetter(), d]
        O.step()
        self.assertEqual([O.bodies[i] is not None for i in range(len(O.bodies))], [True, True, False, True, True])
        self.assertEqual(d.nDeleted, 1)
        self.assertAlmostEqual(d.mDeleted, m, delta=1e-12)
        self.assertAlmostEqual(d.vDeleted, 4. / 3 * math.pi * .2 ** 3, delta=1e-15)


if __name__ == '__main__':
    unittest.main()
