"""Engines that drive a test (documentation §2.3.4 partial engines, field appliers of §2.3.3): prescribed motions checked
against their closed forms, forces against their formulas, a servo reaching its target, friction carrying a sphere as
Coulomb's law says, and bad input raising clear errors."""
import math
import unittest

from yade import O, utils
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests._fastpath import Counting


def contactEngines(extra=(), damping=0., gravity=(0, 0, 0)):
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                        [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    ] + list(extra) + [NewtonIntegrator(gravity=gravity, damping=damping, label='newton')]


def rotated(axis, angle, v):
    """v turned by angle about the unit vector axis (Rodrigues' formula, written out: independent of the quaternions)."""
    a = Vector3(axis).normalized()
    v = Vector3(v)
    c, s = math.cos(angle), math.sin(angle)
    return v * c + a.cross(v) * s + a * (a.dot(v)) * (1 - c)


class TestTranslation(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def testMovesVelocityDtPerStep(self):
        # a non-dynamic sphere and a facet move by velocity*dt*axis/|axis| in every step (to rounding: 1e-13 over 200 steps)
        O.bodies.append([utils.sphere((1, 2, 3), .1, fixed=True), utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)])])
        p0 = [Vector3(b.state.pos) for b in O.bodies]
        te = TranslationEngine(ids=[0, 1], translationAxis=(1, 2, 2), velocity=3.)
        self.assertAlmostEqual((te.translationAxis - Vector3(1, 2, 2) / 3).norm(), 0, delta=1e-15)  # normalized automatically
        O.engines = [ForceResetter(), te, NewtonIntegrator(gravity=(0, 0, -10))]
        d = Vector3(1, 2, 2) / 3 * 3. * O.dt
        prev = [Vector3(b.state.pos) for b in O.bodies]
        for n in range(1, 201):
            O.step()
            for b, p in zip(O.bodies, prev):
                self.assertLess((b.state.pos - p - d).norm(), 1e-15 * 10)  # each step's displacement, to rounding
            prev = [Vector3(b.state.pos) for b in O.bodies]
        for b, p in zip(O.bodies, p0):
            self.assertLess((b.state.pos - (p + 200 * d)).norm(), 1e-13)
            self.assertEqual(b.state.ori, Quaternion.Identity)

    def testDeadEngineDoesNothing(self):
        O.bodies.append(utils.sphere((0, 0, 0), .1, fixed=True))
        O.engines = [ForceResetter(), TranslationEngine(ids=[0], translationAxis=(1, 0, 0), velocity=1, dead=True), NewtonIntegrator()]
        O.run(10, True)
        self.assertEqual(O.bodies[0].state.pos, Vector3(0, 0, 0))
        O.engines[1].dead = False
        O.run(10, True)
        self.assertAlmostEqual(O.bodies[0].state.pos[0], 10 * O.dt, delta=1e-15)


class TestRotation(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def _check(self, eng, bodies, axis, point, omega, n, aroundZero, extraShift=lambda n: Vector3(0, 0, 0)):
        p0 = [Vector3(b.state.pos) for b in bodies]
        q0 = [Quaternion(b.state.ori) for b in bodies]
        O.bodies.append(bodies)
        O.engines = [ForceResetter(), eng, NewtonIntegrator()]
        for k in range(1, n + 1):
            O.step()
            if k % 50 and k != n: continue
            angle = omega * k * O.dt
            for b, p, q in zip(O.bodies, p0, q0):
                want = (rotated(axis, angle, p - point) + point) if aroundZero else p
                want = want + extraShift(k)
                # position and orientation both: 1e-12 over 1000 steps (rounding only)
                self.assertLess((b.state.pos - want).norm(), 1e-12, (k, b.state.pos, want))
                turn = Quaternion(Vector3(axis).normalized(), angle) * q
                self.assertLess(abs(abs(turn.dot(b.state.ori)) - 1), 1e-12)
                # a body's own axis turned as a rigid rotation would turn it
                ex = b.state.ori * Vector3(1, 0, 0)
                self.assertLess((ex - rotated(axis, angle, q * Vector3(1, 0, 0))).norm(), 1e-12)

    def testAboutAxisThroughPoint(self):
        # turns by omega*dt per step about the axis through zeroPoint: position and orientation against Rodrigues' rotation
        axis, point, omega = Vector3(1, 1, 2), Vector3(1, -1, .5), 2.5
        bodies = [utils.box((2, 1, 0), (.1, .2, .3), fixed=True), utils.sphere((0, 0, 3), .2, fixed=True)]
        bodies[0].state.ori = Quaternion((0, 1, 0), .3)
        eng = RotationEngine(ids=[0, 1], rotationAxis=axis, angularVelocity=omega, rotateAroundZero=True, zeroPoint=point)
        self._check(eng, bodies, axis, point, omega, 1000, True)
        self.assertAlmostEqual((O.engines[1].rotationAxis - axis.normalized()).norm(), 0, delta=1e-15)

    def testAboutOwnCentre(self):
        # without rotateAroundZero the bodies spin in place
        bodies = [utils.box((2, 1, 0), (.1, .2, .3), fixed=True)]
        self._check(RotationEngine(ids=[0], rotationAxis=(0, 0, -3), angularVelocity=1.), bodies, Vector3(0, 0, -1), Vector3(0, 0, 0), 1., 400, False)

    def testHelix(self):
        # rotation about the axis through zeroPoint plus translation along it: a helix; angleTurned counts the turn
        axis, point, omega, v = Vector3(0, 1, 0), Vector3(.5, 0, 0), -1.5, .7
        bodies = [utils.facet([(1, 0, 0), (1.5, 0, 0), (1, .5, .5)])]
        eng = HelixEngine(ids=[0], rotationAxis=axis, angularVelocity=omega, linearVelocity=v, zeroPoint=point)
        self._check(eng, bodies, axis, point, omega, 600, True, extraShift=lambda k: axis * v * k * O.dt)
        self.assertAlmostEqual(O.engines[1].angleTurned, omega * 600 * O.dt, delta=1e-12)

    def testInterpolatingHelix(self):
        # omega(t) interpolated linearly in (0, 0), (1, 2): omega(t) = 2t; each step turns by omega(t_k) dt (t_k = k dt, the
        # time when the step begins): after n steps the angle is sum 2 k dt dt = n (n-1) dt²; the axial shift is slope times it
        O.bodies.append(utils.sphere((1, 0, 0), .1, fixed=True))
        O.dt = 1e-3
        eng = InterpolatingHelixEngine(ids=[0], rotationAxis=(0, 0, 1), times=[0, 1], angularVelocities=[0, 2], slope=.2)
        O.engines = [ForceResetter(), eng, NewtonIntegrator()]
        n = 500
        O.run(n, True)
        angle = n * (n - 1) * O.dt ** 2
        want = rotated((0, 0, 1), angle, (1, 0, 0)) + Vector3(0, 0, .2 * angle)
        self.assertLess((O.bodies[0].state.pos - want).norm(), 1e-12)
        self.assertAlmostEqual(eng.angleTurned, angle, delta=1e-12)
        # past the last time: the last value (2 rad/s)
        O.run(1000, True)
        self.assertAlmostEqual(eng.angularVelocity, 2, delta=1e-12)
        # wrapped: t = 1.75 is 0.75 in the table of period 1: omega 1.5
        eng.wrap = True
        O.dt = .25
        O.run(int(round((1.75 - O.time) / O.dt)), True)  # (O.time is 1.5 now)
        O.step()
        self.assertAlmostEqual(eng.angularVelocity, 1.5, delta=1e-12)

    def testHarmonicRotation(self):
        # angle A cos(2 pi f t + fi) - A cos(fi): the orientation after each step follows it
        O.bodies.append(utils.box((0, 0, 0), (1, .1, .1), fixed=True))
        A, f, fi = .3, 2., .4
        O.engines = [ForceResetter(), HarmonicRotationEngine(ids=[0], rotationAxis=(0, 0, 1), A=A, f=f, fi=fi), NewtonIntegrator()]
        for k in range(1, 301):
            O.step()
            angle = A * math.cos(2 * math.pi * f * k * O.dt + fi) - A * math.cos(fi)
            self.assertLess(abs(abs(O.bodies[0].state.ori.dot(Quaternion((0, 0, 1), angle))) - 1), 1e-13)


class TestHarmonicMotion(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def testFollowsFormula(self):
        # x(t) = x0 + A cos(w t + fi) - A cos(fi) per component, w = 2 pi f (doc/decisions.md), at every step: 1e-13
        O.bodies.append(utils.sphere((1, 2, 3), .1, fixed=True))
        A, f, fi = Vector3(.1, .2, 0), Vector3(3, 1.5, 7), Vector3(.2, math.pi / 2, 1)
        O.engines = [ForceResetter(), HarmonicMotionEngine(ids=[0], A=A, f=f, fi=fi), NewtonIntegrator()]
        for k in range(1, 801):
            O.step()
            t = k * O.dt
            want = Vector3(*[(1, 2, 3)[i] + A[i] * (math.cos(2 * math.pi * f[i] * t + fi[i]) - math.cos(fi[i])) for i in range(3)])
            self.assertLess((O.bodies[0].state.pos - want).norm(), 1e-13)

    def testDefaultPhaseOscillatesAroundInitialPosition(self):
        # fi = pi/2 by default: the displacement is -A sin(w t), whose mean over a period is zero (the initial position);
        # 1e-12 (rounding, the period sampled exactly: 1/f = 500 steps)
        O.bodies.append(utils.sphere((0, 0, 0), .1, fixed=True))
        e = HarmonicMotionEngine(ids=[0], A=(0, 0, .5), f=(0, 0, 2.))
        self.assertAlmostEqual(e.fi[2], math.pi / 2, delta=1e-15)
        O.engines = [ForceResetter(), e, NewtonIntegrator()]
        zs = []
        for k in range(500):
            O.step()
            zs.append(O.bodies[0].state.pos[2])
        self.assertAlmostEqual(sum(zs) / len(zs), 0, delta=1e-12)
        self.assertAlmostEqual(max(zs), .5, delta=1e-4)  # (sampled every 1/500 period: cos of pi/250 from the crest)
        self.assertAlmostEqual(min(zs), -.5, delta=1e-4)


class TestCombined(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def testSumOfEngines(self):
        # translation + rotation about an axis through a point: the velocities add; ids are those of the first engine
        O.bodies.append([utils.sphere((1, 0, 0), .1, fixed=True), utils.sphere((5, 5, 5), .1, fixed=True)])
        t = TranslationEngine(ids=[0], translationAxis=(0, 0, 1), velocity=2.)
        r = RotationEngine(ids=[1], rotationAxis=(0, 0, 1), angularVelocity=1., rotateAroundZero=True)
        c = t + r
        self.assertIsInstance(c, CombinedKinematicEngine)
        self.assertEqual(list(c.ids), [0])
        self.assertEqual(c.comb, [t, r])
        O.engines = [ForceResetter(), c, NewtonIntegrator()]
        n = 300
        O.run(n, True)
        want = rotated((0, 0, 1), n * O.dt, (1, 0, 0)) + Vector3(0, 0, 2 * n * O.dt)
        self.assertLess((O.bodies[0].state.pos - want).norm(), 1e-12)
        self.assertEqual(O.bodies[1].state.pos, Vector3(5, 5, 5))  # (not in the first engine's ids)
        # a dead member is skipped
        r.dead = True
        p = Vector3(O.bodies[0].state.pos)
        O.run(10, True)
        self.assertLess((O.bodies[0].state.pos - p - Vector3(0, 0, 2 * 10 * O.dt)).norm(), 1e-13)

    def testChainsAndOperands(self):
        a, b, c = TranslationEngine(ids=[1, 2]), RotationEngine(ids=[3]), HelixEngine()
        ab = a + b
        abc = ab + c
        self.assertEqual(abc.comb, [a, b, c])
        self.assertEqual(ab.comb, [a, b])  # (the operands are not changed)
        self.assertEqual(list(abc.ids), [1, 2])
        self.assertEqual((a + (b + c)).comb, [a, b, c])
        with self.assertRaises(TypeError):
            a + ForceEngine()
        with self.assertRaises(TypeError):
            a + 1

    def testSavedAndLoaded(self):
        O.bodies.append(utils.sphere((0, 0, 0), .1, fixed=True))
        O.engines = [ForceResetter(), TranslationEngine(ids=[0], translationAxis=(1, 0, 0), velocity=1) + RotationEngine(rotationAxis=(0, 1, 0), angularVelocity=3), NewtonIntegrator()]
        O.saveTmp('kin')
        O.run(20, True)
        p, q = Vector3(O.bodies[0].state.pos), Quaternion(O.bodies[0].state.ori)
        O.loadTmp('kin')
        self.assertEqual([e.__class__.__name__ for e in O.engines[1].comb], ['TranslationEngine', 'RotationEngine'])
        O.run(20, True)
        self.assertEqual(O.bodies[0].state.pos, p)
        self.assertEqual(O.bodies[0].state.ori, q)


class TestStepDisplacer(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def testBothModes(self):
        # mov and rot per step, by moving the bodies (setVelocities=False) or through the velocities NewtonIntegrator
        # integrates (True): the same motion, 1e-12 after 100 steps
        rot = Quaternion((1, 2, 0), .01)
        for setVel in (False, True):
            O.reset()
            O.dt = 1e-3
            O.bodies.append(utils.sphere((0, 0, 0), .1, fixed=True))
            O.engines = [ForceResetter(), StepDisplacer(ids=[0], mov=(.01, 0, -.02), rot=rot, setVelocities=setVel), NewtonIntegrator()]
            O.run(100, True)
            s = O.bodies[0].state
            self.assertLess((s.pos - Vector3(1, 0, -2)).norm(), 1e-12)
            self.assertLess(abs(abs(s.ori.dot(Quaternion((1, 2, 0), 1.))) - 1), 1e-12)


class TestServo(unittest.TestCase):
    def setUp(self):
        O.reset()

    def _scene(self, **kw):
        mat = O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
        O.bodies.append([utils.sphere((0, 0, 0), .1, fixed=True, material=mat), utils.sphere((0, 0, .1999), .1, fixed=True, material=mat)])
        servo = ServoPIDController(ids=[1], axis=(0, 0, -1), label='servo', **kw)
        O.engines = contactEngines([servo])
        O.dt = 1e-5
        O.step()
        return servo, O.interactions[0, 1].phys.kn

    def testReachesTargetForce(self):
        # a sphere pushed by the servo along -z onto a fixed one: the contact force it receives reaches the target (100 N,
        # 1e-6 relative: the P-controller's error decays by (1 - kP kn dt) per step, 0.9 here, over 400 steps)
        servo, kn = self._scene(target=100., iterPeriod=1)
        servo.kP = .1 / (kn * O.dt)
        O.run(400, True)
        self.assertAlmostEqual(O.forces.f(1)[2], 100., delta=1e-4)
        self.assertAlmostEqual(servo.current[2], 100., delta=1e-4)
        self.assertAlmostEqual(servo.errorCur, 0, delta=1e-4)
        self.assertAlmostEqual(O.bodies[0].state.pos[2], 0, delta=0)
        self.assertLess(abs(servo.curVel), 1e-3)

    def testIntegralAndLimit(self):
        # PI with a velocity limit: |curVel| never exceeds maxVelocity; the target is still reached (1e-3 relative)
        servo, kn = self._scene(target=50., iterPeriod=1, maxVelocity=.05)
        servo.kP = .05 / (kn * O.dt)
        servo.kI = .002 / (kn * O.dt)
        top = 0
        for k in range(100):
            O.run(10, True)
            top = max(top, abs(servo.curVel))
        self.assertLessEqual(top, .05)
        self.assertAlmostEqual(servo.current[2], 50., delta=.05)

    def testPeriod(self):
        # the velocity changes only every iterPeriod steps (the first step, iteration 0, set it; then 10, 20)
        servo, kn = self._scene(target=150., iterPeriod=10, kP=1e-5)
        vels = {}
        for k in range(30):
            vels[O.iter] = servo.curVel
            O.step()
        self.assertEqual(len(set(vels[i] for i in range(1, 11))), 1)
        self.assertNotEqual(vels[10], vels[11])
        self.assertEqual(len(set(vels[i] for i in range(11, 21))), 1)
        self.assertEqual(servo.iterPrevStart, 30)


class TestFrictionCarries(unittest.TestCase):
    """A sphere resting on a plate that starts moving at V: Coulomb friction (mu = tan(frictionAngle)) accelerates it at
    mu g while it slides. With its rotation blocked it slides until its velocity is V; free to roll, friction also spins it
    (angular acceleration 5 mu g / (2 r)) and rolling without slip starts when v + (5/2) v = V: at v = 2V/7."""
    mu, g, V = .5, 9.81, 1.

    def _run(self, plate, blockRotation):
        O.reset()
        mat = O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=math.atan(self.mu)))
        if plate == 'wall': p = utils.wall(0, axis=2, material=mat)
        else: p = utils.box((0, 0, -.05), (20, 20, .05), fixed=True, material=mat)
        s = utils.sphere((0, 0, .0999), .1, material=mat)
        if blockRotation: s.state.blockedDOFs = 'XYZ'
        O.bodies.append([p, s])
        carrier = TranslationEngine(ids=[0], translationAxis=(1, 0, 0), velocity=0.)
        O.engines = contactEngines([carrier], damping=.8, gravity=(0, 0, -self.g))
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(4000, True)  # at rest on the plate (damped)
        self.assertLess(O.bodies[1].state.vel.norm(), 1e-6)
        self.assertAlmostEqual(O.forces.f(1)[2], O.bodies[1].state.mass * self.g, delta=1e-3 * O.bodies[1].state.mass * self.g)
        O.engines[-1].damping = 0
        carrier.velocity = self.V
        t0 = O.time
        hist = []
        while O.time - t0 < .4:
            O.step()
            hist.append((O.time - t0, O.bodies[1].state.vel[0]))
        return hist

    def _checkSliding(self, hist, tEnd):
        # during the sliding phase (after the shear spring has loaded, a few dt) v = mu g t: 2 % (the normal force
        # oscillates a little as the contact takes the shear)
        for t, v in hist:
            if .2 * tEnd < t < .8 * tEnd:
                self.assertAlmostEqual(v, self.mu * self.g * t, delta=.02 * self.mu * self.g * t)

    def _checkFinal(self, hist, vFinal):
        # after it: the mean velocity over the last 0.1 s (many periods of the elastic shear oscillation) is vFinal, 1 %
        tail = [v for t, v in hist if t > .3]
        self.assertAlmostEqual(sum(tail) / len(tail), vFinal, delta=.01 * vFinal)

    def testSlidingOnWall(self):
        # (the wall-sphere contact on the fast path: the wall's velocity comes from its State)
        with Counting(self, True, 'Ig2_Wall_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'):
            hist = self._run('wall', True)
        self._checkSliding(hist, self.V / (self.mu * self.g))
        self._checkFinal(hist, self.V)

    def testRollingOnWall(self):
        hist = self._run('wall', False)
        self._checkSliding(hist, 2 * self.V / (7 * self.mu * self.g))
        self._checkFinal(hist, 2 * self.V / 7)

    def testSlidingOnBox(self):
        hist = self._run('box', True)
        self._checkSliding(hist, self.V / (self.mu * self.g))
        self._checkFinal(hist, self.V)


class TestContactSeesMotion(unittest.TestCase):
    def testRotatingFacet(self):
        # a sphere at rest on a facet turned about the vertical axis through zeroPoint: the contact's incident velocity
        # (the sphere's against the facet's at the contact point) is -w x (c - zeroPoint), the rigid rotation's velocity
        # there, up to the facet's velocity being the chord of its step (the tangent's at mid-step: w dt/2 = 5e-5 relative;
        # tolerance 1e-4, while a facet whose motion the contact did not see would be off by 100 %)
        O.reset()
        O.bodies.append([utils.facet([(-3, -3, 0), (3, -3, 0), (0, 4, 0)]), utils.sphere((.5, .2, .0999), .1, fixed=True)])
        w, z = 1.5, Vector3(2, -1, 0)
        O.engines = contactEngines([RotationEngine(ids=[0], rotationAxis=(0, 0, 1), angularVelocity=w, rotateAroundZero=True, zeroPoint=z)])
        O.dt = 1e-4 / w
        O.step()
        O.step()
        i = O.interactions[0, 1]
        c = i.geom.contactPoint
        want = -Vector3(0, 0, w).cross(c - z)
        got = i.geom.incidentVel(i, avoidGranularRatcheting=False)
        n = i.geom.normal
        tang = lambda v: v - n * n.dot(v)
        self.assertLess((tang(got) - tang(want)).norm(), 1e-4 * want.norm(), (got, want))


class TestFastPath(unittest.TestCase):
    def _push(self, fast):
        # a non-dynamic sphere under a TranslationEngine pushes a row of spheres: the contact loop's arrays see its
        # velocity (kept by the engine) exactly as the objects do; the fast and the generic path agree to the bit
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), .1, fixed=True)] + [utils.sphere((.2 * i - .001 * i, 0, 0), .1) for i in range(1, 6)])
        eng = contactEngines([TranslationEngine(ids=[0], translationAxis=(1, 0, 0), velocity=.5) + RotationEngine(rotationAxis=(0, 0, 1), angularVelocity=3.)], damping=.1)
        eng[2].sphereFastPath = fast
        O.engines = eng
        O.dt = .3 * utils.PWaveTimeStep()
        with Counting(self, fast, 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'):
            O.run(2000, True)
        return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies]

    def testFastEqualsGeneric(self):
        fast, generic = self._push(True), self._push(False)
        self.assertEqual(fast, generic)
        self.assertGreater(fast[5][0][0], 1.)  # (the row was pushed)


class TestForces(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3

    def _force(self, engines, bodies, n=1):
        O.bodies.append(bodies)
        O.engines = [ForceResetter()] + engines
        O.run(n, True)
        return [O.forces.f(i) for i in range(len(O.bodies))], [O.forces.t(i) for i in range(len(O.bodies))]

    def testForceAndTorqueEngines(self):
        # constant force F on a free sphere: leapfrog x_n = F/m dt² n(n+1)/2 (1e-12); torque M: w = M/I t (1e-12)
        b = utils.sphere((0, 0, 0), .1)
        O.bodies.append(b)
        F, M = Vector3(1, -2, .5), Vector3(0, .01, 0)
        O.engines = [ForceResetter(), ForceEngine(ids=[0], force=F), TorqueEngine(ids=[0], moment=M), NewtonIntegrator(damping=0)]
        n = 100
        O.run(n, True)
        s = O.bodies[0].state
        self.assertLess((s.pos - F / s.mass * O.dt ** 2 * n * (n + 1) / 2).norm(), 1e-12)
        self.assertLess((s.angVel - M / s.inertia[1] * n * O.dt).norm(), 1e-12)

    def testInterpolatingDirectedForce(self):
        # magnitude interpolated in (0, 0), (1, 10) at t = 0.5: 5, along the normalized direction; beyond: the last value
        # (the engine reads O.time at the start of the step: with dt = 0.25, the n-th step sees (n-1)/4)
        O.dt = .25
        f, _ = self._force([InterpolatingDirectedForceEngine(ids=[0], times=[0, 1], magnitudes=[0, 10], direction=(0, 3, 4))], [utils.sphere((0, 0, 0), .1)], n=3)
        self.assertLess((f[0] - Vector3(0, 3, 4)).norm(), 1e-12)
        O.run(10, True)  # t = 3 in the last step
        self.assertLess((O.forces.f(0) - Vector3(0, 6, 8)).norm(), 1e-12)
        O.engines[1].wrap = True  # t = 3.25 wraps to 0.25 (three periods of length 1): magnitude 2.5
        O.step()
        self.assertLess((O.forces.f(0) - Vector3(0, 1.5, 2)).norm(), 1e-12)

    def testHarmonicForce(self):
        A, f, fi = Vector3(1, 2, 3), Vector3(1, 2, .5), Vector3(0, .3, 1)
        O.dt = .05
        F, _ = self._force([HarmonicForceEngine(ids=[0], A=A, f=f, fi=fi)], [utils.sphere((0, 0, 0), .1)], n=3)  # (t = 0.1 in the last)
        want = Vector3(*[A[i] * math.sin(2 * math.pi * f[i] * .1 + fi[i]) for i in range(3)])
        self.assertLess((F[0] - want).norm(), 1e-14)

    def testRadialForce(self):
        # fNorm away from the axis through (1,1,0) along z; none on the axis
        F, _ = self._force([RadialForceEngine(ids=[0, 1], axisPt=(1, 1, 0), axisDir=(0, 0, 2), fNorm=3.)],
                           [utils.sphere((1, 3, 7), .1), utils.sphere((1, 1, 5), .1)])
        self.assertLess((F[0] - Vector3(0, 3, 0)).norm(), 1e-14)
        self.assertEqual(F[1], Vector3(0, 0, 0))

    def testDrag(self):
        # quadratic drag -v/|v| rho |v|² Cd pi r² / 2 and linear drag -6 pi nu r v, on spheres only (a facet gets none)
        s1, s2 = utils.sphere((0, 0, 0), .2), utils.sphere((1, 0, 0), .3)
        s1.state.vel, s2.state.vel = (3, 0, 4), (0, -2, 0)
        fa = utils.facet([(5, 0, 0), (6, 0, 0), (5, 1, 0)])
        fa.state.vel = (1, 1, 1)
        F, _ = self._force([DragEngine(ids=[0, 2], Rho=1.2, Cd=.5), LinearDragEngine(ids=[1, 2], nu=.01)], [s1, s2, fa])
        self.assertLess((F[0] - Vector3(3, 0, 4) / -5 * (.5 * 1.2 * 25 * .5 * math.pi * .04)).norm(), 1e-13)
        self.assertLess((F[1] - (-6 * math.pi * .01 * .3) * Vector3(0, -2, 0)).norm(), 1e-14)
        self.assertEqual(F[2], Vector3(0, 0, 0))

    def testAxialGravity(self):
        # acceleration towards the axis through (0,0,1) along x, times the mass, whatever the distance; masks honoured
        a = utils.sphere((5, 0, 4), .1)
        b = utils.sphere((0, 2, 1), .1, mask=2)
        F, _ = self._force([AxialGravityEngine(axisPoint=(0, 0, 1), axisDirection=(3, 0, 0), acceleration=2., mask=1)], [a, b])
        self.assertLess((F[0] - Vector3(0, 0, -2 * a.state.mass)).norm(), 1e-12)
        self.assertEqual(F[1], Vector3(0, 0, 0))

    def testCentralAcceleration(self):
        # every other body accelerated towards the central one at accel; with reciprocal, the central body gets the
        # opposite of their sum
        c, a, b = utils.sphere((0, 0, 0), .1), utils.sphere((3, 4, 0), .1), utils.sphere((0, 0, -2), .2)
        F, _ = self._force([CentralConstantAccelerationEngine(centralBody=0, accel=5., reciprocal=True)], [c, a, b])
        fa = Vector3(-3, -4, 0) / 5 * 5 * a.state.mass
        fb = Vector3(0, 0, 1) * 5 * b.state.mass
        self.assertLess((F[1] - fa).norm(), 1e-12)
        self.assertLess((F[2] - fb).norm(), 1e-12)
        self.assertLess((F[0] + fa + fb).norm(), 1e-12)


class TestBadInput(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-3
        O.bodies.append([utils.sphere((0, 0, 0), .1, fixed=True), utils.sphere((1, 0, 0), .1, fixed=True)])

    def _raises(self, exc, engine, words):
        O.engines = [ForceResetter(), engine, NewtonIntegrator()]
        with self.assertRaises(exc) as cm:
            O.step()
        for w in words:
            self.assertIn(w, str(cm.exception))
        # nothing became NaN, and the loop can run once the input is corrected
        for b in O.bodies:
            if b: self.assertTrue(all(math.isfinite(x) for x in b.state.pos))

    def testIdsThatDoNotExist(self):
        for cls in (TranslationEngine, RotationEngine, HelixEngine, HarmonicMotionEngine, ServoPIDController, StepDisplacer, ForceEngine,
                    TorqueEngine, DragEngine, LinearDragEngine, RadialForceEngine, HarmonicForceEngine):
            e = cls(ids=[0, 7])
            for a, v in (('translationAxis', (1, 0, 0)), ('axis', (0, 0, 1))):
                if hasattr(e, a): setattr(e, a, v)
            self._raises(IndexError, e, [cls.__name__, '7'])
        self._raises(IndexError, TranslationEngine(ids=[-1], translationAxis=(1, 0, 0)), ['-1'])
        O.bodies.erase(0)
        self._raises(IndexError, TranslationEngine(ids=[0], translationAxis=(1, 0, 0), label='mover'), ['mover', 'erased'])
        self._raises(IndexError, TranslationEngine(ids=[4], translationAxis=(1, 0, 0)) + RotationEngine(ids=[0]), ['CombinedKinematicEngine', '4'])

    def testZeroAxis(self):
        for cls, attr in ((TranslationEngine, 'translationAxis'), (RotationEngine, 'rotationAxis'), (HelixEngine, 'rotationAxis')):
            with self.assertRaises(ValueError) as cm:
                cls(**{attr: (0, 0, 0)})
            self.assertIn(attr, str(cm.exception))
            e = cls(ids=[0])
            with self.assertRaises(ValueError):
                setattr(e, attr, (0, float('nan'), 0))
        # unset (the default zero axis) or zero when run
        self._raises(ValueError, TranslationEngine(ids=[0], velocity=1), ['translationAxis'])
        self._raises(ValueError, ServoPIDController(ids=[0]), ['axis'])
        self._raises(ValueError, RadialForceEngine(ids=[0], axisDir=(0, 0, 0)), ['axisDir'])
        self._raises(ValueError, InterpolatingDirectedForceEngine(ids=[0], times=[0], magnitudes=[1], direction=(0, 0, 0)), ['direction'])
        self._raises(ValueError, AxialGravityEngine(axisDirection=(0, 0, 0)), ['axisDirection'])
        self._raises(ValueError, StepDisplacer(ids=[0], rot=Quaternion(0, 0, 0, 0)), ['rot'])

    def testTables(self):
        self._raises(ValueError, InterpolatingHelixEngine(ids=[0], times=[0, 1], angularVelocities=[1]), ['same length'])
        self._raises(ValueError, InterpolatingHelixEngine(ids=[0], times=[], angularVelocities=[]), ['empty'])
        self._raises(ValueError, InterpolatingDirectedForceEngine(ids=[0], times=[1, 0], magnitudes=[1, 2]), ['increasing'])

    def testCentralBody(self):
        self._raises(IndexError, CentralConstantAccelerationEngine(accel=1), ['centralBody'])
        self._raises(IndexError, CentralConstantAccelerationEngine(accel=1, centralBody=5), ['centralBody'])

    def testErrorStopsRun(self):
        # in the background loop: the run stops and O.wait() raises the same error
        O.engines = [ForceResetter(), TranslationEngine(ids=[9], translationAxis=(1, 0, 0)), NewtonIntegrator()]
        O.run()
        with self.assertRaises(Exception) as cm:
            O.wait()
        self.assertIn('9', str(cm.exception))


if __name__ == '__main__':
    unittest.main()
