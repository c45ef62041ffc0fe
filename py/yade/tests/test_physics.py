"""Physics checked against analytic results, with stated tolerances (documentation §2.1)."""
import math
import time
import unittest

from yade import O, pack, utils
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests._fastpath import Counting, avx2


def standardEngines(damping=0., gravity=(0, 0, -9.81), extraIg2=(), label=None):
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                        [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
        NewtonIntegrator(gravity=gravity, damping=damping),
    ]


class TestFreeFall(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testLeapfrogMatchesAnalytic(self):
        # x(t) = x0 + v0 t + g t²/2. The leapfrog (velocity at half steps, v(-dt/2)=v0) gives exactly
        # x_n = x0 + v0 n dt + g dt² n(n+1)/2, i.e. the analytic value shifted by g t dt/2.
        b = utils.sphere((0, 0, 10), .1)
        b.state.vel = (1, 0, 2)
        O.bodies.append(b)
        O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, 0, -9.81), damping=0)]
        O.dt = 1e-3
        n = 1000
        O.run(n, True)
        t = n * O.dt
        p = O.bodies[0].state.pos
        discrete = 10 + 2 * t - 9.81 * O.dt ** 2 * n * (n + 1) / 2
        self.assertAlmostEqual(p[2], discrete, delta=1e-9)
        self.assertAlmostEqual(p[2], 10 + 2 * t - 9.81 * t * t / 2, delta=9.81 * t * O.dt / 2 * 1.0001)
        self.assertAlmostEqual(p[0], 1 * t, delta=1e-12)
        self.assertAlmostEqual(O.bodies[0].state.vel[2], 2 - 9.81 * t, delta=1e-9)

    def testFixedBodyDoesNotMove(self):
        O.bodies.append([utils.sphere((0, 0, 0), 1, fixed=True), utils.sphere((5, 0, 0), 1)])
        O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, 0, -10))]
        O.dt = 1e-3
        O.run(100, True)
        self.assertEqual(O.bodies[0].state.pos, Vector3(0, 0, 0))
        self.assertLess(O.bodies[1].state.pos[2], 0)

    def testBlockedDOFs(self):
        b = utils.sphere((0, 0, 0), 1)
        b.state.blockedDOFs = 'z'
        b.state.vel = (0, 0, 1)  # a blocked DOF keeps its (prescribed) velocity
        O.bodies.append(b)
        O.engines = [ForceResetter(), NewtonIntegrator(gravity=(1, 0, -10), damping=0)]
        O.dt = 1e-2
        O.run(100, True)
        self.assertAlmostEqual(O.bodies[0].state.vel[2], 1, delta=1e-12)
        self.assertAlmostEqual(O.bodies[0].state.vel[0], 1, delta=1e-9)

    def testPermanentForceAndMask(self):
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((5, 0, 0), 1, mask=2)])
        O.forces.setPermF(0, (0, 0, O.bodies[0].state.mass))  # 1 m/s²
        O.engines = [ForceResetter(), NewtonIntegrator(damping=0, mask=1)]
        O.dt = 1e-2
        O.run(100, True)
        self.assertAlmostEqual(O.bodies[0].state.vel[2], 1, delta=1e-9)
        self.assertEqual(O.bodies[1].state.pos, Vector3(5, 0, 0))  # mask: not moved


    def testCommonCaseGivesTheGeneralNumbers(self):
        # NewtonIntegrator integrates free damped spheres in a loop of its own (four at a time where the processor has
        # AVX2); with a group mask every body takes the general code: trajectories and energies identical to the bit,
        # damped, with and without dampGravity, with and without energy tracking, alongside bodies the general code
        # handles (blocked DOFs, not damped), with spheres not rotating and spinning so fast that the rotation takes
        # sine and cosine instead of their series, and a box (moved like a sphere, but not kept in the spheres' arrays)
        def run(general, energy, dampGravity):
            O.reset()
            from yade import pack
            O.bodies.append(utils.wall(0, axis=2, sense=1))
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (.6, .6, .6), rMean=.05, rRelFuzz=.3, seed=3)
            sp.toSimulation()
            O.bodies[3].state.blockedDOFs = 'xZ'
            O.bodies[4].state.isDamped = False
            O.bodies.append(utils.box((.3, .3, .8), (.04, .05, .06)))  # (free, of the common case, not in the spheres' arrays)
            O.bodies[-1].aspherical = False
            self.assertTrue(O.bodies[-1].dynamic)
            for b in O.bodies:
                b.state.angVel = (b.id % 3, -1, .5)
            O.dt = .5 * utils.PWaveTimeStep()
            for i in (6, 9, 10):
                O.bodies[i].state.angVel = (0, 0, 0)
                O.bodies[i].state.ori = Quaternion(.6, .9, .3, .1 * i)  # (not rotating: not normalised either)
            for i in (7, 13, 14, 15, 16):
                O.bodies[i].state.angVel = (0, .03 / O.dt, 0)  # (a half-angle of 0.015 per step, beyond the series' 0.01)
            O.engines = standardEngines(damping=.4, gravity=(1, 0, -300))
            O.engines[-1].dampGravity = dampGravity
            if general:
                self.assertTrue(all(b.groupMask & 1 for b in O.bodies))
                O.engines[-1].mask = 1  # (every body moves, by the general code)
            O.trackEnergy = energy
            O.run(400, True)
            self.assertGreater(O.interactions.countReal(), 10)
            if energy: self.assertGreater(O.energy['nonviscDamp'], 0)
            return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel), tuple(b.state.ori)) for b in O.bodies], sorted(O.energy.items())
        for energy in (False, True):
            for dampGravity in (True, False):
                self.assertEqual(run(False, energy, dampGravity), run(True, energy, dampGravity))

class TestContact(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testNormalForceAndStiffness(self):
        m1 = FrictMat(young=1e7, poisson=.3, density=1000)
        m2 = FrictMat(young=3e7, poisson=.2, density=1000, frictionAngle=.3)
        r1, r2 = .5, .3
        O.bodies.append([utils.sphere((0, 0, 0), r1, material=m1, fixed=True), utils.sphere((0, 0, .79), r2, material=m2, fixed=True)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-6
        O.step()
        i = O.interactions[0, 1]
        self.assertTrue(i.isReal)
        E1R1, E2R2 = 1e7 * r1, 3e7 * r2
        kn = 2 * E1R1 * E2R2 / (E1R1 + E2R2)
        ks = 2 * E1R1 * .3 * E2R2 * .2 / (E1R1 * .3 + E2R2 * .2)
        self.assertAlmostEqual(i.phys.kn / kn, 1, delta=1e-12)
        self.assertAlmostEqual(i.phys.ks / ks, 1, delta=1e-12)
        self.assertAlmostEqual(i.phys.tangensOfFrictionAngle, math.tan(.3), delta=1e-14)
        overlap = r1 + r2 - .79
        self.assertAlmostEqual(i.geom.penetrationDepth, overlap, delta=1e-14)
        self.assertAlmostEqual((i.geom.normal - Vector3(0, 0, 1)).norm(), 0, delta=1e-14)
        self.assertAlmostEqual(i.phys.normalForce[2] / (kn * overlap), 1, delta=1e-12)
        self.assertAlmostEqual(O.forces.f(1)[2] / (kn * overlap), 1, delta=1e-12)
        self.assertAlmostEqual(O.forces.f(0)[2] / (-kn * overlap), 1, delta=1e-12)
        # contact point in the middle of the overlap
        self.assertAlmostEqual(i.geom.contactPoint[2], r1 - overlap / 2, delta=1e-14)

    def testSeparationErasesContact(self):
        O.bodies.append([utils.sphere((0, 0, 0), .5, fixed=True), utils.sphere((0, 0, .99), .5, fixed=True)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-6
        O.step()
        self.assertEqual(O.interactions.countReal(), 1)
        O.bodies[1].state.pos = (0, 0, 1.01)
        O.step()
        self.assertEqual(O.interactions.countReal(), 0)

    def testBounceConservesEnergyWithoutDamping(self):
        # elastic contact, no damping: the sphere returns to its drop height; total energy is conserved
        O.bodies.append([utils.sphere((0, 0, 0), .5, fixed=True), utils.sphere((0, 0, 1.5), .5)])
        O.engines = standardEngines(damping=0, gravity=(0, 0, -9.81))
        O.dt = .02 * utils.PWaveTimeStep()
        m = O.bodies[1].state.mass
        E0 = m * 9.81 * 1.5
        maxDev = 0
        zmax_after = 0
        bounced = False
        while O.time < 1.0:
            O.run(200, True)
            b = O.bodies[1]
            elastic = sum(.5 * i.phys.normalForce.squaredNorm() / i.phys.kn for i in O.interactions)
            E = .5 * m * b.state.vel.squaredNorm() + m * 9.81 * b.state.pos[2] + elastic
            maxDev = max(maxDev, abs(E - E0) / E0)
            if b.state.vel[2] > 0:
                bounced = True
            if bounced:
                zmax_after = max(zmax_after, b.state.pos[2])
        self.assertTrue(bounced)
        self.assertLess(maxDev, 5e-3)  # energy within 0.5 % (half-step velocity, contact resolution)
        self.assertAlmostEqual(zmax_after, 1.5, delta=1.5 * 5e-3)

    def testCoulombLimitInSliding(self):
        # a sphere resting on a wall, pushed sideways hard: the tangential force is capped at tan(φ)|Fn|
        mat = FrictMat(young=1e7, poisson=.5, density=2000, frictionAngle=.4)
        s = utils.sphere((0, 0, 0), .1, material=mat)
        s.state.pos = (0, 0, .1 - s.state.mass * 9.81 / (1e7 * .1))  # resting at the equilibrium overlap (kn = E r on a wall)
        s.state.blockedDOFs = 'XYZ'  # no rolling: pushed at its centre a free ball would roll (friction 2/7 of the push)
        O.bodies.append([utils.wall(0, axis=2, material=mat), s])
        O.engines = standardEngines(damping=0, gravity=(0, 0, -9.81)) + [PyRunner(command='O.forces.addF(1,(50,0,0))', iterPeriod=1)]
        # the push must come before Newton: put the PyRunner between InteractionLoop and Newton
        O.engines = O.engines[:3] + [O.engines[4], O.engines[3]]
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(2000, True)
        i = O.interactions[0, 1]
        fn = i.phys.normalForce.norm()
        fs = i.phys.shearForce.norm()
        self.assertGreater(fn, 0)
        self.assertAlmostEqual(fs / fn, math.tan(.4), delta=1e-9)
        self.assertGreater(O.bodies[1].state.vel[0], 0)  # it slides

    def _rollingFinalSpeed(self, support, knPerEr):
        # a ball thrown sliding on a plane with friction: slip stops at v = 5/7 v0 (rigid-body theory),
        # then it rolls on at that speed (no rolling resistance)
        mat = FrictMat(young=1e8, poisson=.5, density=2000, frictionAngle=.5)
        O.materials.append(mat)
        O.bodies.append(support)
        b = utils.sphere((0, 0, 0), .1)
        b.state.pos = (0, 0, .1 - b.state.mass * 9.81 / (knPerEr * 1e8 * .1))  # equilibrium overlap
        b.state.vel = (2, 0, 0)
        O.bodies.append(b)
        O.engines = standardEngines(damping=0, gravity=(0, 0, -9.81))
        O.dt = .2 * utils.PWaveTimeStep()
        mu, v0 = math.tan(.5), 2.
        tSlip = 2 * v0 / (7 * mu * 9.81)
        O.run(int(2 * tSlip / O.dt), True)
        v = O.bodies[-1].state.vel
        w = O.bodies[-1].state.angVel
        return v, w

    def testRollingOnWall(self):
        v, w = self._rollingFinalSpeed(utils.wall(0, axis=2), 1.)
        self.assertAlmostEqual(v[0], 5. / 7 * 2, delta=2 * .01)  # 1 % of v0
        self.assertAlmostEqual(w[1] * .1, v[0], delta=2 * .01)  # rolling: ω r = v

    def testRollingOnFacet(self):
        v, w = self._rollingFinalSpeed(utils.facet([(-10, -10, 0), (10, -10, 0), (0, 10, 0)]), 4. / 3)
        self.assertAlmostEqual(v[0], 5. / 7 * 2, delta=2 * .01)
        self.assertAlmostEqual(w[1] * .1, v[0], delta=2 * .01)


class TestShearRotation(unittest.TestCase):
    """ScGeom's shear rotation and the torque convention (issue 23; doc/decisions.md)."""

    def setUp(self):
        O.reset()

    def _pair(self):
        O.bodies.append([utils.sphere((-.5, 0, 0), .51), utils.sphere((.5, 0, 0), .51)])
        for b in O.bodies:
            b.state.blockedDOFs = 'xyzXYZ'  # (their motion is prescribed)
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-5
        # build a shear force: #2 slides along +y for a while, then stops
        O.bodies[1].state.vel = (0, .1, 0)
        O.run(50, True)
        O.bodies[1].state.vel = (0, 0, 0)
        O.run(2, True)
        return O.interactions[0, 1]

    def testShearForceTurnsWithARigidlyRotatingPair(self):
        # the pair turned rigidly about z (positions, velocities and spins of a rigid rotation) by .3 rad: no
        # deformation, so the shear force keeps its size and turns with the pair (and the normal force stays)
        I = self._pair()
        fs0, fn0 = Vector3(I.phys.shearForce), Vector3(I.phys.normalForce)
        self.assertGreater(fs0.norm(), 0)
        c = (O.bodies[0].state.pos + O.bodies[1].state.pos) / 2
        w, total = 3., .3
        n = int(round(total / w / O.dt))
        import __main__
        __main__.rigidSpin = lambda: [setattr(b.state, 'vel', Vector3(0, 0, w).cross(b.state.pos - c)) for b in O.bodies]
        for b in O.bodies:
            b.state.angVel = (0, 0, w)
        __main__.rigidSpin()
        O.engines = O.engines[:-1] + [PyRunner(iterPeriod=1, command='rigidSpin()'), O.engines[-1]]
        O.run(n, True)
        angle = math.atan2((O.bodies[1].state.pos - O.bodies[0].state.pos)[1], (O.bodies[1].state.pos - O.bodies[0].state.pos)[0])
        self.assertAlmostEqual(angle, total, delta=1e-3)
        q = Quaternion(Vector3(0, 0, 1), angle)
        fs, fn = I.phys.shearForce, I.phys.normalForce
        self.assertAlmostEqual(fs.norm() / fs0.norm(), 1, delta=2e-3)
        self.assertLess((fs - q * fs0).norm() / fs0.norm(), 5e-3)
        self.assertAlmostEqual(fn.norm() / fn0.norm(), 1, delta=2e-3)
        self.assertLess((fn - q * fn0).norm() / fn0.norm(), 5e-3)

    def testTorqueConvention(self):
        # doc/decisions.md: #1 gets -(F_N+F_T), #2 gets +(F_N+F_T); the torque on each is (C - x_i) x F_i
        I = self._pair()
        O.engines = O.engines[:-1]  # (no NewtonIntegrator: the forces of one step stay to be read)
        O.step()
        F = I.phys.normalForce + I.phys.shearForce
        C = I.geom.contactPoint
        for i, sign in ((0, -1), (1, 1)):
            x = O.bodies[i].state.pos
            self.assertLess((O.forces.f(i) - sign * F).norm(), 1e-12 * F.norm())
            self.assertLess((O.forces.t(i) - (C - x).cross(sign * F)).norm(), 1e-12 * F.norm())
        self.assertGreater(O.forces.t(0).norm(), 0)


class TestAspherical(unittest.TestCase):
    """A free asymmetric box against Euler's torque-free equations (issue 23)."""

    def setUp(self):
        O.reset()

    @staticmethod
    def euler(I, w, q, T, n):
        """Body-frame angular velocity and orientation (w, x, y, z) after T of Euler's equations I w' = (I w) x w and
        q' = q (0, w) / 2, by RK4 in n steps (the reference)."""
        def f(y):
            w, q = y[:3], y[3:]
            dw = [(I[1] - I[2]) * w[1] * w[2] / I[0], (I[2] - I[0]) * w[2] * w[0] / I[1], (I[0] - I[1]) * w[0] * w[1] / I[2]]
            qw, qx, qy, qz = q
            dq = [.5 * (-qx * w[0] - qy * w[1] - qz * w[2]), .5 * (qw * w[0] + qy * w[2] - qz * w[1]), .5 * (qw * w[1] + qz * w[0] - qx * w[2]),
                  .5 * (qw * w[2] + qx * w[1] - qy * w[0])]
            return dw + dq
        y, h = list(w) + list(q), T / n
        for k in range(n):
            k1 = f(y)
            k2 = f([y[i] + h / 2 * k1[i] for i in range(7)])
            k3 = f([y[i] + h / 2 * k2[i] for i in range(7)])
            k4 = f([y[i] + h * k3[i] for i in range(7)])
            y = [y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(7)]
        return y[:3], y[3:]

    def tumble(self, dt, T=1.):
        """A box of extents (1, .6, .3) spinning mostly about its intermediate axis for T: the errors of its body-frame
        spin and orientation against the reference, L's drift, the rotational energy's drift, the spin's change."""
        O.reset()
        b = utils.box((0, 0, 0), (1, .6, .3))
        O.bodies.append(b)
        O.engines = [ForceResetter(), NewtonIntegrator(damping=0, gravity=(0, 0, 0))]
        O.dt = dt
        q0 = Quaternion(Vector3(1, 2, 3).normalized(), .7)
        b.state.ori = q0
        w0 = Vector3(.3, 2., .5)
        b.state.angVel = q0 * w0  # (angVel is in global coordinates; angMom follows it)
        L0, I = Vector3(b.state.angMom), b.state.inertia
        self.assertLess((L0 - q0 * Vector3(I[0] * w0[0], I[1] * w0[1], I[2] * w0[2])).norm(), 1e-9 * L0.norm())
        O.run(int(round(T / dt)), True)
        wBody = b.state.ori.conjugate() * b.state.angVel
        ref, qRef = self.euler(I, list(w0), [q0.w, q0.x, q0.y, q0.z], T, 2000)
        q = b.state.ori
        dot = abs(q.w * qRef[0] + q.x * qRef[1] + q.y * qRef[2] + q.z * qRef[3]) / math.sqrt(sum(c * c for c in qRef))
        e = lambda w: .5 * sum(I[i] * w[i] ** 2 for i in range(3))
        return ((wBody - Vector3(*ref)).norm() / w0.norm(), 2 * math.acos(min(1., dot)), (b.state.angMom - L0).norm() / L0.norm(),
                abs(e(wBody) / e(w0) - 1), abs(wBody[0] - w0[0]))

    def testTorqueFreeBoxFollowsEuler(self):
        # the errors against Euler's equations (RK4 reference) converge with the time step; measured here 6.7e-5 (spin)
        # and 4.3e-5 rad (orientation) at dt=1e-4, halving with dt: the rotation converges at first order (the
        # integrator's angMom is staggered by half a step from the angVel it is given; doc/performance.md)
        w1, q1, dL, dE, turned = self.tumble(1e-4)
        self.assertLess(w1, 2e-4)
        self.assertLess(q1, 1e-4)
        self.assertLess(dL, 1e-12)  # no torque: L constant to rounding
        self.assertLess(dE, 1e-4)
        self.assertGreater(turned, .1)  # (it did tumble)
        w2, q2, dL, dE, turned = self.tumble(5e-5)
        self.assertTrue(1.6 < w1 / w2 < 4.5 and 1.6 < q1 / q2 < 4.5, 'no convergence: %g %g, then %g %g' % (w1, q1, w2, q2))

    def testAsphericalDampingFormula(self):
        # doc/decisions.md, "aspherical damping": the torque on an aspherical body is damped component by component,
        # M_k (1 - lambda sgn(M_k w_k)), before the rotation step. A box spinning about a principal axis (along z) under
        # a permanent torque about that axis: L_z grows by dt M (1 - lambda) per step when M and w agree in sign, by
        # dt M (1 + lambda) when they oppose, by dt M when w is zero (sgn 0 = 0); the other components stay zero.
        lam, dt, n, M = .3, 1e-4, 50, 2.
        for w0, torque, factor in ((1., M, 1 - lam), (1., -M, 1 + lam), (-1., -M, 1 - lam)):
            O.reset()
            b = utils.box((0, 0, 0), (1, .6, .3))
            O.bodies.append(b)
            self.assertTrue(b.aspherical)
            O.engines = [ForceResetter(), NewtonIntegrator(damping=lam, gravity=(0, 0, 0))]
            O.dt = dt
            b.state.angVel = (0, 0, w0)
            I = b.state.inertia[2]
            O.forces.setPermT(0, (0, 0, torque))
            O.run(n, True)  # (|torque| n dt / I is small: w keeps its sign)
            L = b.state.angMom
            expected = I * w0 + n * dt * torque * factor
            # (sums of n terms: rounding only)
            self.assertLess(abs(L[2] - expected), 1e-12 * abs(expected), (w0, torque, L[2], expected))
            self.assertEqual((L[0], L[1]), (0, 0))
            self.assertLess(abs(b.state.angVel[2] - L[2] / I), 1e-12 * abs(L[2] / I))
        # w = 0: no damping in the first step, then w takes the torque's sign (damped by 1 - lambda)
        O.reset()
        b = utils.box((0, 0, 0), (1, .6, .3))
        O.bodies.append(b)
        O.engines = [ForceResetter(), NewtonIntegrator(damping=lam, gravity=(0, 0, 0))]
        O.dt = dt
        O.forces.setPermT(0, (0, 0, M))
        O.run(n, True)
        expected = dt * M + (n - 1) * dt * M * (1 - lam)
        self.assertLess(abs(b.state.angMom[2] - expected), 1e-12 * expected)


class TestFacetContacts(unittest.TestCase):
    """Ig2_Facet_Sphere_ScGeom at a face, an edge and a vertex of the facet (0,0,0) (1,0,0) (0,1,0), and shrinkFactor;
    Ig2_Box_Sphere_ScGeom's refR1 (issue 23). Overlaps of .01 for spheres of radius .1."""

    def setUp(self):
        O.reset()

    def contact(self, center, shrinkFactor=0, support=None):
        O.reset()
        O.bodies.append(support or utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)]))
        O.bodies.append(utils.sphere(center, .1, fixed=True))
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.engines[2].geomDispatcher.functors[1].shrinkFactor = shrinkFactor
        O.dt = 1e-6
        O.step()
        return O.interactions[0, 1] if O.interactions.has(0, 1) and O.interactions[0, 1].isReal else None

    def assertGeom(self, I, n, pen, center):
        self.assertIsNotNone(I)
        g = I.geom
        self.assertLess((g.normal - Vector3(n)).norm(), 1e-12)
        self.assertAlmostEqual(g.penetrationDepth, pen, delta=1e-12)
        # the contact point in the middle of the overlap: from the sphere's centre back along the normal by r - pen/2
        self.assertLess((g.contactPoint - (Vector3(center) - (.1 - pen / 2) * Vector3(n))).norm(), 1e-12)

    def testFaceEdgeVertex(self):
        self.assertGeom(self.contact((.25, .25, .09)), (0, 0, 1), .01, (.25, .25, .09))          # face
        self.assertGeom(self.contact((.25, .25, -.09)), (0, 0, -1), .01, (.25, .25, -.09))       # the other side
        self.assertGeom(self.contact((.5, -.09, 0)), (0, -1, 0), .01, (.5, -.09, 0))             # edge y=0
        e = Vector3(1, 1, 0) / math.sqrt(2)
        self.assertGeom(self.contact(Vector3(.5, .5, 0) + .09 * e), tuple(e), .01, Vector3(.5, .5, 0) + .09 * e)  # hypotenuse
        self.assertGeom(self.contact((-.054, -.072, 0)), (-.6, -.8, 0), .01, (-.054, -.072, 0))  # vertex (0,0,0)
        self.assertIsNone(self.contact((.5, -.11, 0)))    # beyond the edge by more than the radius
        self.assertIsNone(self.contact((-.07, -.08, 0)))  # a vertex .106 away

    def testShrinkFactor(self):
        # shrinkFactor 1: the triangle shrunk towards its inscribed circle's centre until that circle's radius is
        # smaller by r (here (2-sqrt 2)/2 - .1): the edge contact is gone, the face contact keeps its geometry
        icr = (2 - math.sqrt(2)) / 2
        self.assertIsNone(self.contact((.5, -.09, 0), shrinkFactor=1))
        k = (icr - .1) / icr
        edge = icr - k * icr  # where the shrunk edge y=0 is now
        self.assertAlmostEqual(edge, .1, delta=1e-12)
        self.assertGeom(self.contact((.5, edge - .09, 0), shrinkFactor=1), (0, -1, 0), .01, (.5, edge - .09, 0))
        self.assertGeom(self.contact((.3, .3, .09), shrinkFactor=1), (0, 0, 1), .01, (.3, .3, .09))

    def testBoxRefR1(self):
        # doc/decisions.md: Ig2_Box_Sphere_ScGeom gives refR1 = refR2 = the sphere's radius
        I = self.contact((0, 0, .59), support=utils.box((0, 0, 0), (.5, .5, .5), fixed=True))
        self.assertGeom(I, (0, 0, 1), .01, (0, 0, .59))
        self.assertEqual((I.geom.refR1, I.geom.refR2), (.1, .1))


class TestBoxAndWallSupport(unittest.TestCase):
    def setUp(self):
        O.reset()

    def _restingOverlap(self, makeSupport, knPerEr):
        mat = FrictMat(young=1e6, poisson=.3, density=1000, frictionAngle=.5)
        O.materials.append(mat)
        O.bodies.append(makeSupport())
        O.bodies.append(utils.sphere((0, 0, .1 + .001), .1))
        O.engines = standardEngines(damping=.5, gravity=(0, 0, -9.81))
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(20000, True)
        b = O.bodies[-1]
        expected = b.state.mass * 9.81 / (knPerEr * 1e6 * .1)  # static equilibrium: kn·overlap = m g
        return .1 - b.state.pos[2], expected, b.state.vel.norm()

    def testSphereRestsOnBox(self):
        got, expected, v = self._restingOverlap(lambda: utils.box((0, 0, -.5), (1, 1, .5), fixed=True), 1.)
        self.assertAlmostEqual(got / expected, 1, delta=1e-3)
        self.assertLess(v, 1e-4)

    def testSphereRestsOnWall(self):
        got, expected, v = self._restingOverlap(lambda: utils.wall(0, axis=2), 1.)
        self.assertAlmostEqual(got / expected, 1, delta=1e-3)


class TestEnergies(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testSlidingBlockDissipatesMuNTimesTheSlip(self):
        # issue 23: a sphere that cannot turn (a block) slides on a wall under gravity, thrown at v0 along x: the
        # frictional dissipation is mu N times the slip (N = m g; the slip is the distance it slides, since it does not
        # turn), and it stops after v0^2/(2 mu g). Tolerance 1e-3: the elastic shear displacement (F_s/k_s) is part of
        # the distance but not of the slip
        mu, g, v0 = .4, 9.81, .5
        O.materials.append(FrictMat(young=1e8, poisson=.3, density=2000, frictionAngle=math.atan(mu)))
        O.bodies.append(utils.wall(0, axis=2))
        b = utils.sphere((0, 0, .05), .05)
        b.state.blockedDOFs = 'XYZ'
        O.bodies.append(b)
        O.engines = standardEngines(damping=0, gravity=(0, 0, -g))
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(3000, True)  # (settled: the contact's normal force equals the weight)
        b.state.vel = (v0, 0, 0)
        x0 = b.state.pos[0]
        O.trackEnergy = True
        O.energy.clear()
        tStop = v0 / (mu * g)
        O.run(int(1.3 * tStop / O.dt), True)
        N = b.state.mass * g
        d = b.state.pos[0] - x0
        self.assertLess(abs(b.state.vel[0]), 1e-2 * v0)  # (stopped; it rocks on its elastic shear spring, undamped)
        self.assertAlmostEqual(d, v0 ** 2 / (2 * mu * g), delta=1e-3 * d)
        self.assertAlmostEqual(O.energy['plastDissip'], mu * N * d, delta=1e-3 * mu * N * d)
        self.assertAlmostEqual(O.energy['plastDissip'], .5 * b.state.mass * v0 ** 2, delta=2e-3 * .5 * b.state.mass * v0 ** 2)

    def testElasticPotentialOfAStaticOverlap(self):
        # issue 23: two spheres held with an overlap delta: the elastic potential is kn delta^2 / 2 (no shear)
        O.bodies.append([utils.sphere((0, 0, 0), .5, fixed=True), utils.sphere((.99, 0, 0), .5, fixed=True)])
        O.engines = standardEngines(damping=0, gravity=(0, 0, 0))
        O.dt = 1e-5
        O.trackEnergy = True
        O.run(3, True)
        kn = O.interactions[0, 1].phys.kn
        delta = 1 - .99
        self.assertAlmostEqual(O.interactions[0, 1].geom.penetrationDepth, delta, delta=1e-14)
        self.assertAlmostEqual(O.energy['elastPotential'], .5 * kn * delta ** 2, delta=1e-12 * kn * delta ** 2)

    def testCommonCaseOnThreeThreadsGivesTheGeneralNumbers(self):
        # more than 2000 bodies: NewtonIntegrator's threads take chunks of its common case (four bodies at a time with
        # AVX2); with a group mask the general code moves them all: the same trajectories, to the bit
        def run(mask):
            O.reset()
            O.bodies.append(utils.wall(0, axis=2, sense=1))
            from yade import pack
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.025, rRelFuzz=.3, seed=4)
            sp.toSimulation()
            for b in O.bodies:
                b.state.angVel = (b.id % 5, -2, 1)
            O.engines = standardEngines(damping=.3, gravity=(0, 0, -300))
            O.engines[-1].ompThreads, O.engines[-1].mask = 3, mask
            O.dt = .5 * utils.PWaveTimeStep()
            O.run(300, True)
            self.assertGreater(len(O.bodies), 2000)
            self.assertGreater(O.interactions.countReal(), 100)
            return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel), tuple(b.state.ori)) for b in O.bodies]
        self.assertEqual(run(0), run(1))

    def testEnergiesRepeatOnThreeThreads(self):
        # NewtonIntegrator on several threads (more than 2000 bodies) sums the energies per chunk of bodies, whichever
        # thread took it, then in the order of the chunks: a run repeated gives the same energies to the bit (the
        # threads' sums in the order they finished did not), with the common case and with the general code (mask)
        def run(mask):
            O.reset()
            O.trackEnergy = True
            O.bodies.append(utils.wall(0, axis=2, sense=1))
            from yade import pack
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.025, rRelFuzz=.3, seed=4)
            sp.toSimulation()
            O.engines = standardEngines(damping=.3, gravity=(0, 0, -30))
            O.engines[-1].ompThreads, O.engines[-1].mask = 3, mask
            O.dt = .5 * utils.PWaveTimeStep()
            O.run(200, True)
            self.assertGreater(len(O.bodies), 2000)
            return sorted(O.energy.items())
        for mask in (0, 1):
            first = run(mask)
            self.assertGreater(dict(first)['kinetic'], 0)
            for k in range(2):
                self.assertEqual(run(mask), first)

    def testDocumentedEnergyValues(self):
        # the documentation's addAutoData example: a ball r=1, GravityEngine (g=10), damping .4, two steps
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        O.dt = utils.PWaveTimeStep()
        O.engines = [ForceResetter(), GravityEngine(gravity=(0, 0, -10), warnOnce=False), NewtonIntegrator(damping=.4, kinSplit=True),
                     PyRunner(command='rows.append(dict(O.energy.items()))', iterPeriod=1, initRun=True)]
        import __main__
        __main__.rows = []
        O.trackEnergy = True
        O.run(2, True)
        rows = __main__.rows
        self.assertEqual(len(rows), 2)
        # the documented values (-25.1327..., 7.5398..., 10.0530...) are these formulas: the mass m = 4/3 pi rho r^3,
        # dt = r/sqrt(E/rho) (PWaveTimeStep), the first step's velocity v = (1-lambda) g dt (damped gravity), and the
        # energies booked with the previous step's mid-step velocity (doc/decisions.md): gravity's work -m g v dt, the
        # kinetic energy m v^2/2, the damping's work lambda m g v dt
        mat = O.bodies[0].mat
        m = 4 / 3. * math.pi * mat.density * 1 ** 3
        dt = 1 / math.sqrt(mat.young / mat.density)
        g, lam = 10., .4
        v = (1 - lam) * g * dt
        self.assertEqual(rows[0]['gravWork'], 0)
        self.assertAlmostEqual(rows[1]['gravWork'], -m * g * v * dt, delta=1e-12 * m)
        self.assertAlmostEqual(rows[1]['kinTrans'], .5 * m * v * v, delta=1e-12 * m)
        self.assertAlmostEqual(rows[1]['nonviscDamp'], lam * m * g * v * dt, delta=1e-12 * m)
        self.assertAlmostEqual(rows[1]['gravWork'], -25.132741228718345, delta=1e-9)  # (the documentation's figures)
        self.assertAlmostEqual(rows[1]['kinTrans'], 7.5398223686155035, delta=1e-9)
        self.assertAlmostEqual(rows[1]['nonviscDamp'], 10.053096491487338, delta=1e-9)
        self.assertEqual(rows[1]['kinRot'], 0)
        self.assertAlmostEqual(O.energy.total(), sum(O.energy[k] for k in O.energy.keys()), delta=1e-9)


class TestDispatch(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testMissingIp2RaisesAndMissingIg2IsSilent(self):
        O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((0, 0, .9), .5)])
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]), InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [], []),
                     NewtonIntegrator()]
        O.dt = 1e-5
        with self.assertRaisesRegex(RuntimeError, 'IPhysFunctor'):
            O.run(1, True)
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     InteractionLoop([], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]), NewtonIntegrator()]
        O.run(3, True)  # no Ig2: the spheres pass through each other
        self.assertEqual(O.interactions.countReal(), 0)

    def testMissingLawRaises(self):
        O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((0, 0, .9), .5)])
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], []), NewtonIntegrator()]
        O.dt = 1e-5
        with self.assertRaisesRegex(RuntimeError, 'LawFunctor'):
            O.run(1, True)

    def testDispMatrixAndSwap(self):
        il = InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()])
        gd = il.geomDispatcher
        m = gd.dispMatrix()
        self.assertEqual(m[('Sphere', 'Sphere')], 'Ig2_Sphere_Sphere_ScGeom')
        self.assertEqual(m[('Facet', 'Sphere')], 'Ig2_Facet_Sphere_ScGeom')
        self.assertEqual(gd.dispFunctor(Facet(), Sphere()).name, 'Ig2_Facet_Sphere_ScGeom')
        self.assertEqual(gd.dispFunctor(Sphere(), Facet()).name, 'Ig2_Facet_Sphere_ScGeom')  # reverse pair
        self.assertIsNone(gd.dispFunctor(Facet(), Facet()))
        self.assertEqual(il.lawDispatcher.dispFunctor(ScGeom(), FrictPhys()).name, 'Law2_ScGeom_FrictPhys_CundallStrack')
        self.assertEqual(Ig2_Facet_Sphere_ScGeom().bases, ['Facet', 'Sphere'])
        # a sphere (id 0) on a facet (id 1): the interaction gets the facet as id1
        O.bodies.append([utils.sphere((0, 0, .09), .1), utils.facet([(-1, -1, 0), (1, -1, 0), (0, 1, 0)])])
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]), il, NewtonIntegrator()]
        O.dt = 1e-5
        O.step()
        i = O.interactions[0, 1]
        self.assertEqual((i.id1, i.id2), (1, 0))
        self.assertGreater(O.forces.f(0)[2], 0)

    def testFunctorLabelsAndConstructors(self):
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(label='bo1s')], verletDist=.1, label='collider'),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom(label='ig2ss')], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                     [Law2_ScGeom_FrictPhys_CundallStrack()]), NewtonIntegrator(label='newton')]
        import builtins
        self.assertEqual(builtins.ig2ss, O.engines[2].geomDispatcher.functors[0])
        self.assertEqual(builtins.bo1s, O.engines[1].boundDispatcher.functors[0])
        self.assertEqual(builtins.collider.verletDist, .1)
        self.assertEqual(utils.typedEngine('NewtonIntegrator'), O.engines[3])
        with self.assertRaises(TypeError):
            InteractionLoop([1], [], [])
        p = PyRunner('pass', iterPeriod=5)
        self.assertEqual((p.command, p.iterPeriod), ('pass', 5))
        k = Ip2_FrictMat_FrictMat_FrictPhys(frictAngle=.1)  # a number is a constant MatchMaker
        self.assertEqual(k.frictAngle.algo, 'val')
        self.assertEqual(k.frictAngle(0, 1), .1)

    def testCreateInteraction(self):
        # spheres of radii 1 and 2, 1000 apart: a real interaction by force, with the documented geometry (the contact
        # point in the middle of the empty space between the spheres, line 3178; penetration depth r1+r2-distance) and
        # the Ip2's stiffnesses (kn = k1 k2/(k1+k2) with k_i = E_i D_i; ks likewise with poisson*k_i)
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((1000, 0, 0), 2)])
        O.engines = standardEngines()
        i = utils.createInteraction(0, 1)
        self.assertTrue(i.isReal)
        self.assertIsInstance(i.geom, ScGeom)
        self.assertIsInstance(i.phys, FrictPhys)
        g, p = i.geom, i.phys
        self.assertAlmostEqual(g.penetrationDepth, 3 - 1000, delta=1e-12)
        self.assertAlmostEqual((g.normal - Vector3(1, 0, 0)).norm(), 0, delta=1e-15)
        self.assertAlmostEqual((g.contactPoint - Vector3((1 + 998) / 2., 0, 0)).norm(), 0, delta=1e-12)
        self.assertEqual((g.refR1, g.refR2), (1, 2))
        E, nu = O.bodies[0].mat.young, O.bodies[0].mat.poisson
        k1, k2 = E * 2, E * 4
        self.assertAlmostEqual(p.kn, k1 * k2 / (k1 + k2), delta=1e-6 * p.kn)
        self.assertAlmostEqual(p.ks, nu * k1 * nu * k2 / (nu * k1 + nu * k2), delta=1e-6 * p.ks)
        self.assertAlmostEqual(p.tangensOfFrictionAngle, math.tan(O.bodies[0].mat.frictionAngle), delta=1e-15)
        with self.assertRaisesRegex(RuntimeError, 'already exists'):
            utils.createInteraction(0, 1)
        v = utils.createInteraction(1, 2, virtualI=True) if len(O.bodies) > 2 else None
        self.assertIsNone(v)


class TestLoop(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testPyRunnerPeriodsAndPause(self):
        import __main__
        __main__.calls = []
        O.engines = [PyRunner(command='calls.append(O.iter)', iterPeriod=10), PyRunner(command='O.pause()' , iterPeriod=55, initRun=False)]
        O.dt = 1
        O.run()
        O.wait()
        self.assertEqual(__main__.calls, [10, 20, 30, 40, 50])
        self.assertEqual(O.iter, 56)  # paused after the step that called O.pause()
        __main__.calls = []
        O.engines = [PyRunner(command='calls.append(O.iter)', iterPeriod=100, initRun=True, nDo=2)]
        O.run(500, True)
        self.assertEqual(__main__.calls, [56, 156])
        __main__.calls = []
        O.engines = [PyRunner(command='calls.append(O.time)', virtPeriod=2.5)]
        t0 = O.time
        O.run(10, True)
        # (dt=1: the first call starts counting at t0, then it runs once 2.5 s of virtual time have passed, each time)
        self.assertEqual(__main__.calls, [t0 + 3, t0 + 6, t0 + 9])

    def testExceptionInPyRunnerStopsTheRun(self):
        O.engines = [PyRunner(command='if O.iter==7: raise ValueError("boom at seven")', iterPeriod=1)]
        O.dt = 1
        with self.assertRaisesRegex(RuntimeError, 'boom at seven'):
            O.run(100, True)
        self.assertEqual(O.iter, 7)
        self.assertFalse(O.running)

    def testEnginesReplacedFromInsideTheLoop(self):
        import __main__
        __main__.calls = []
        O.engines = [PyRunner(command='O.engines=[PyRunner(command="calls.append(O.iter)",iterPeriod=1)]', iterPeriod=1, initRun=True)]
        O.run(5, True)
        # the new engines start at the next step (iter 1); without initRun their first call only starts counting
        self.assertEqual(__main__.calls, [2, 3, 4])

    def testAppendWhileRunning(self):
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                     NewtonIntegrator(gravity=(0, 0, -10), damping=0)]
        O.dt = 1e-4
        O.run()
        added, iters = [], []
        for i in range(50):
            b = utils.sphere((0, 0, 3 * i), 1)
            added.append(O.bodies.append(b))
            iters.append(O.iter)
            time.sleep(.0005)  # (a moment for the loop: a burst of appends would be served between two steps)
        O.pause()
        self.assertEqual(added, list(range(50)))
        self.assertEqual(len(O.bodies), 50)
        self.assertGreater(len(set(iters)), 1, 'the loop did not run while the bodies were appended')
        # each body falls from the iteration it was added at (free fall: the spheres are 3 apart, no contact yet)
        it = O.iter
        O.run(10, True)
        for b, born in zip(O.bodies, iters):
            self.assertEqual(b.iterBorn, born)
            n = O.iter - born  # steps it has fallen (semi-implicit Euler: z drop = g dt^2 n(n+1)/2)
            self.assertAlmostEqual(b.state.pos[2], 3 * b.id - 10 * 1e-8 * n * (n + 1) / 2, delta=1e-12)

    def testTiming(self):
        O.engines = [ForceResetter(), NewtonIntegrator()]
        O.timingEnabled = True
        try:
            O.run(20, True)
            self.assertEqual(O.engines[1].execCount, 20)
            self.assertGreater(O.engines[1].execTime, 0)
            from yade import timing
            timing.stats()
            timing.reset()
            self.assertEqual(O.engines[1].execCount, 0)
            # per functor
            O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((0, 0, .99), .5)])
            O.engines = standardEngines()
            O.run(5, True)
            law = O.engines[2].lawDispatcher.functors[0]
            ig2 = O.engines[2].geomDispatcher.functors[0]
            self.assertEqual(law.timingDeltas.data[0][0], 'go')
            self.assertEqual(law.timingDeltas.data[0][2], 5)
            self.assertEqual(ig2.timingDeltas.data[0][2], 5)
            timing.stats()
            timing.reset()
            self.assertEqual(law.timingDeltas.data, [])
        finally:
            O.timingEnabled = False

    def testSaveTmpLoadTmp(self):
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, 0, -10), label='newt')]
        O.dt = 1e-3
        O.saveTmp()
        O.run(100, True)
        z = O.bodies[0].state.pos[2]
        O.loadTmp()
        self.assertEqual(O.iter, 0)
        self.assertEqual(O.bodies[0].state.pos[2], 0)
        O.run(100, True)
        self.assertEqual(O.bodies[0].state.pos[2], z)
        self.assertIn('', O.lsTmp())
        with self.assertRaises(RuntimeError):
            O.loadTmp('nonexistent')


class TestTimeStepper(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testGlobalStiffnessTimeStepper(self):
        # one free sphere resting on a fixed one: K_zz = kn, K_xx = K_yy = ks, rotational ks r² (branch = radius);
        # Δt = safety · √2 · min √(m/K) over DOFs (2.12), here set by rotation: √(I/(ks r²)) with I = 2/5 m r²
        O.bodies.append([utils.sphere((0, 0, 0), .5, fixed=True), utils.sphere((0, 0, .999), .5)])
        O.engines = standardEngines(gravity=(0, 0, 0)) + [GlobalStiffnessTimeStepper(timestepSafetyCoefficient=.8, label='gsts')]
        O.dt = 1e-6
        self.assertTrue(O.dynDtAvailable)
        self.assertTrue(O.dynDt)
        O.step()
        i = O.interactions[0, 1]
        m = O.bodies[1].state.mass
        I = O.bodies[1].state.inertia[0]
        kn, ks = i.phys.kn, i.phys.ks
        expected = .8 * math.sqrt(2) * min(math.sqrt(m / kn), math.sqrt(m / ks), math.sqrt(I / (ks * .5 ** 2)))
        self.assertAlmostEqual(O.dt / expected, 1, delta=1e-12)
        O.dynDt = False
        self.assertFalse(O.dynDt)
        O.dt = 1e-7
        O.step()
        self.assertEqual(O.dt, 1e-7)

    def testDefaultDtWithoutContacts(self):
        O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((0, 0, 5), .5)])
        O.engines = standardEngines(gravity=(0, 0, 0)) + [GlobalStiffnessTimeStepper()]
        O.step()
        self.assertAlmostEqual(O.dt / (.8 * utils.PWaveTimeStep()), 1, delta=1e-12)


class TestFastPath(unittest.TestCase):
    def testSphereFastPathGivesIdenticalResults(self):
        # established sphere-sphere contacts are processed from contiguous arrays; the numbers must not change, with
        # energy tracking too (the energies included)
        for energy in (False, True):
            self._identicalFastSlow(energy)

    def testSettingsChangedWhileRunning(self):
        # the loop picks the kernel for each step's settings (law and Ig2 attributes, energy tracking): changed between
        # steps, the fast path still gives the generic path's numbers
        def run(fast):
            loop = self._fallingCloud(sphereFastPath=fast)
            law, ig2 = loop.lawDispatcher.functors[0], loop.geomDispatcher.functors[0]
            with Counting(self, fast):
                O.run(3000, True)
            real = []
            for change in ('energy', 'neverErase', 'ratchet', 'back', 'traceEnergy', 'off'):
                if change == 'energy': O.trackEnergy = True
                elif change == 'neverErase': law.neverErase = True
                elif change == 'ratchet': law.neverErase, ig2.avoidGranularRatcheting = False, False
                elif change == 'back': ig2.avoidGranularRatcheting = True
                elif change == 'traceEnergy': law.traceEnergy = True
                else: law.traceEnergy, O.trackEnergy = False, False
                O.run(60, True)
                self.assertGreater(O.interactions.countReal(), 200)
                real.append(O.interactions.countReal())  # (neverErase keeps separated contacts real)
            return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies], sorted(O.energy.items()), real
        self.assertEqual(run(True), run(False))

    def _identicalFastSlow(self, energy):
        def run(fast):
            O.reset()
            O.trackEnergy = energy
            from yade import pack, geom
            O.bodies.append(geom.facetBox((.5, .5, .5), (.5, .5, .5), wallMask=31))
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (1, 1, .5), rMean=.05, rRelFuzz=.3, seed=11)
            sp.toSimulation()
            O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
                         InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                         [Law2_ScGeom_FrictPhys_CundallStrack()], sphereFastPath=fast),
                         NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.3)]
            O.dt = .5 * utils.PWaveTimeStep()
            with Counting(self, fast, 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'):
                O.run(1500, True)
            self.assertGreater(O.interactions.countReal(), 20)
            if energy: self.assertGreater(O.energy['plastDissip'], 0)
            return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies], sorted(O.energy.items())
        self.assertEqual(run(True), run(False))


    @unittest.skipUnless(avx2(), 'the processor has no AVX2 (or YADE_NO_AVX2 is set): the four-at-a-time kernels do not run here; '
                         'the one-at-a-time kernels are tested against the generic path all the same')
    def testBatchesServeMostContacts(self):
        # where AVX2 runs, the established contacts of spheres go through the kernel four at a time, most of them in
        # a dense packing (a falling cloud's sparse contacts, which share bodies with their neighbours in the table,
        # are run one at a time mostly)
        O.bodies.append([utils.wall(0, axis=2, sense=1), utils.wall(0, axis=0, sense=1), utils.wall(1, axis=0, sense=-1)])
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, .6), rMean=.025, rRelFuzz=.3, seed=3)
        for c, r in sp:
            O.bodies.append(utils.sphere(c, r * 1.15))
        O.engines = standardEngines(damping=.1, gravity=(0, 0, -30))
        O.dt = .3 * utils.PWaveTimeStep()
        O.run(2, True)
        row = 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack'
        with Counting(self, True, row, four=True) as four, Counting(self, True, row, four=False) as one:
            O.run(20, True)
        self.assertGreater(four.count, 2 * one.count)

    def testContactsEndingInBatches(self):
        # established sphere contacts go through the kernel four at a time where the processor has AVX2 (a queue in the
        # walk, run before any entry that may add forces to the same bodies, before any with energy tracking): a
        # packing squeezed together, then let go, sheds its contacts a few at a time, inside batches, next to wall
        # contacts and contacts forming; the numbers are those of the generic path, on one and two threads, with and
        # without energies
        def setup(threads, energy):
            def make():
                O.trackEnergy = energy
                O.bodies.append([utils.wall(0, axis=2, sense=1), utils.wall(0, axis=0, sense=1), utils.wall(1, axis=0, sense=-1)])
                from yade import pack
                sp = pack.SpherePack()
                sp.makeCloud((0, 0, 0), (1, 1, .6), rMean=.025, rRelFuzz=.3, seed=3)
                for c, r in sp:
                    O.bodies.append(utils.sphere(c, r * 1.15))  # (overlapping: they push apart)
                O.engines = standardEngines(damping=.1, gravity=(0, 0, -30))
                O.engines[2].ompThreads = threads
                O.dt = .3 * utils.PWaveTimeStep()
            return make
        for threads, energy in ((1, True), (2, True), (1, False), (2, False)):
            if avx2():
                with Counting(self, True, 'Ig2_Sphere_Sphere_ScGeom+Law2_ScGeom_FrictPhys_CundallStrack', four=True):  # (batches ran)
                    self._fastSlow(setup(threads, energy), 300)
            else:
                self._fastSlow(setup(threads, energy), 300)
            O.reset()
            setup(threads, energy)()
            O.run(1, True)
            first = O.interactions.countReal()
            O.run(300, True)
            self.assertGreater(first, 1000)  # (more than 1000 entries: two threads split the table)
            self.assertLess(O.interactions.countReal(), first * .8)  # (many contacts ended)

    def _fallingCloud(self, **loopAttrs):
        # ~900 spheres falling into a box of facets: more than 1000 interactions, so that the loop splits the table
        O.reset()
        from yade import pack, geom
        O.bodies.append(geom.facetBox((.5, .5, .5), (.5, .5, .5), wallMask=31))
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.04, rRelFuzz=.3, seed=7)
        sp.toSimulation()
        loop = InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                               [Law2_ScGeom_FrictPhys_CundallStrack()], **loopAttrs)
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]), loop,
                     NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4)]
        O.dt = .5 * utils.PWaveTimeStep()
        return loop

    def testThreadsChangedWhileRunning(self):
        # the loop's lanes (a range of the pair table per thread, with its own sleeping pairs) are made again when its
        # number of threads changes: the run goes on as with one thread, to the summation order of the forces
        def run(threads):
            loop = self._fallingCloud()
            for j in threads:
                loop.ompThreads = j
                O.run(500, True)
            self.assertGreater(len(O.interactions), 1000)  # (the loop splits larger tables only)
            return O.interactions.countReal(), [tuple(b.state.pos) for b in O.bodies]
        one, more = run([1, 1, 1, 1]), run([2, 1, 3, 2])
        self.assertGreater(one[0], 100)
        self.assertEqual(one[0], more[0])
        worst = max(abs(a - b) for p, q in zip(one[1], more[1]) for a, b in zip(p, q))
        self.assertLess(worst, 1e-9)  # metres; the spheres fell ~0.2 m

    def testEnergiesOnTwoThreads(self):
        # with two threads the laws' energies are summed per thread and added after the loop: the same energies as on
        # one thread, to the summation order
        def run(threads):
            self._fallingCloud(ompThreads=threads)
            O.trackEnergy = True
            O.run(2000, True)
            self.assertGreater(O.interactions.countReal(), 100)
            return dict(O.energy.items())
        one, two = run(1), run(2)
        self.assertEqual(sorted(one), sorted(two))
        for k in ('elastPotential', 'plastDissip', 'kinetic', 'gravWork', 'nonviscDamp'):
            self.assertGreater(abs(one[k]), 0, k)
            self.assertAlmostEqual(one[k], two[k], delta=1e-9 * abs(one[k]), msg=k)

    def testFastPathIdenticalOnTwoThreads(self):
        # the threads split the table by index whatever the entries hold: the fast path and the generic one sum each
        # body's forces in the same order, to the bit
        def run(fast):
            self._fallingCloud(ompThreads=2, sphereFastPath=fast)
            with Counting(self, fast):
                O.run(2000, True)
            self.assertGreater(O.interactions.countReal(), 100)
            return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies]
        self.assertEqual(run(True), run(False))

    def _fastSlow(self, setup, steps):
        # the same scene with and without the fast path: positions, velocities and contact forces identical
        def run(fast):
            O.reset()
            setup()
            for e in O.engines:
                if isinstance(e, InteractionLoop):
                    e.sphereFastPath = fast
            with Counting(self, fast):
                for k in range(steps):
                    O.step()
            return ([(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies],
                    sorted((i.id1, i.id2, tuple(i.phys.normalForce), tuple(i.phys.shearForce)) for i in O.interactions), sorted(O.energy.items()))
        fast, slow = run(True), run(False)
        self.assertGreater(len(fast[1]), 0)
        self.assertEqual(fast, slow)

    def _shearedPair(self, engines):
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((1.99, 0, 0), 1)])
        O.bodies[1].state.vel = (0, .3, 0)
        O.bodies[1].state.angVel = (0, 0, .2)
        O.engines = engines
        O.dt = 1e-4

    def testPythonEditsBetweenNewtonAndLoop(self):
        # NewtonIntegrator keeps the spheres' arrays for the next step's loop; a PyRunner after it that changes
        # velocities and positions (through attributes), and utils.calm, make the loop read the bodies again
        def setup():
            self._shearedPair(standardEngines(gravity=(0, 0, 0)) + [
                PyRunner(iterPeriod=3, command='O.bodies[1].state.vel = O.bodies[1].state.vel + Vector3(0, 0, .1)'),
                PyRunner(iterPeriod=5, command='O.bodies[0].state.pos = O.bodies[0].state.pos + Vector3(0, 1e-4, 0)'),
                PyRunner(iterPeriod=7, command='import yade.utils; yade.utils.calm()'),
                PyRunner(iterPeriod=4, command='O.bodies[0].state.se3 = (O.bodies[0].state.pos + Vector3(0, 0, 1e-4), O.bodies[0].state.ori)'),
                PyRunner(iterPeriod=11, command='O.bodies[1].dynamic = False')])
        self._fastSlow(setup, 30)

    def testNewtonBeforeLoop(self):
        # an unusual order: the loop of a step uses the arrays NewtonIntegrator wrote in the same step
        def setup():
            e = standardEngines(gravity=(0, 0, 0))
            self._shearedPair([e[0], e[1], e[3], e[2]])
        self._fastSlow(setup, 30)

    def _apart(self, bodies):
        # bodies out of each other's reach (or unbounded), 20 steps without motion: the collider's per-step check,
        # made on the arrays, finds nothing to do until a body is changed
        O.reset()
        O.bodies.append(bodies)
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-5
        O.run(20, True)

    def testColliderOrdersInteractionsInSpace(self):
        # the collider keeps the interactions in space order (grid cells, z slowest), so that each thread of the loop
        # takes a part of space: the ids of a cloud are random in space, the table's order must not be
        O.reset()
        sp = pack.SpherePack()
        sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.03, rRelFuzz=.2, num=3000, seed=5)
        sp.toSimulation()
        O.bodies.append(utils.wall(0, axis=2))
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                     [Law2_ScGeom_FrictPhys_CundallStrack()]), NewtonIntegrator()]
        O.dt = 1e-5

        def zs():
            # per interaction, the lower z of its spheres (the wall has none)
            return [min(O.bodies[i].state.pos[2] for i in (I.id1, I.id2) if isinstance(O.bodies[i].shape, Sphere)) for I in O.interactions.all()]

        def quarters(z):
            n = len(z)
            return [sum(z[n * k // 4:n * (k + 1) // 4]) / (n * (k + 1) // 4 - n * k // 4) for k in range(4)]

        O.step()
        z = zs()
        self.assertGreater(len(z), 1000)
        self.assertTrue(any(isinstance(O.bodies[I.id1].shape, Wall) for I in O.interactions.all()))
        q = quarters(z)
        self.assertTrue(all(q[k] + .15 < q[k + 1] for k in range(3)), q)
        # the cell of a pair's sphere never decreases by more than two grid planes along the table
        top, late = -1, 0
        for x in z:
            late += x < top - .25
            top = max(top, x)
        self.assertEqual(late, 0)
        # spheres appended low, with new pairs: the collider sorts them into place
        for k in range(100):
            O.bodies.append(utils.sphere((.01 * k, .5, 0.04), .02))
        O.step()
        q = quarters(zs())
        self.assertTrue(all(q[k] + .1 < q[k + 1] for k in range(3)), q)
        # and every lookup still finds its interaction
        for I in O.interactions.all():
            self.assertEqual((O.interactions[I.id2, I.id1].id1, O.interactions[I.id1, I.id2].id2), (I.id1, I.id2))

    def testColliderRunsWhenABodyLeavesItsSweep(self):
        # the per-step check skips the spheres while their summed largest motion is below the shortest sweep length:
        # a sphere, or a wall, moving by 1e-4 per step out of a sweep of 0.01 still makes the collider run about every
        # 100 steps, and the static spheres alone never
        for moving in ('sphere', 'wall', None):
            O.reset()
            O.bodies.append([utils.sphere((x * .1, y * .1, 0), .02) for x in range(20) for y in range(20)])
            O.bodies.append(utils.wall(-1, axis=2))
            O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=.01),
                         InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                         [Law2_ScGeom_FrictPhys_CundallStrack()]), NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
            O.dt = 1e-4
            if moving == 'sphere':
                O.bodies[7].state.vel = (1, 0, 0)
            elif moving == 'wall':
                O.bodies[-1].state.vel = (0, 0, 1)
            O.run(1000, True)
            runs = O.engines[1].numAction
            if moving is None:
                self.assertEqual(runs, 1)
            else:
                self.assertTrue(9 <= runs <= 11, (moving, runs))

    def testColliderShortcutSeesMotionOutsideNewton(self):
        # a sphere moved by a PyRunner between the collider and the loop in the collider's own step, and a collider
        # shared by two scenes: the skipped checks must still notice a sphere out of its sweep (found in review: the
        # run's baseline missed both)
        def engines(extra=()):
            return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=.1)] + list(extra) + [
                InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), .05), utils.sphere((5, 0, 0), .05), utils.sphere((.305, 0, 0), .05)])
        O.bodies[2].state.vel = (-1, 0, 0)
        O.engines = engines([PyRunner(iterPeriod=1, initRun=True, nDo=1,
                                      command='O.bodies[0].state.pos=(.09,0,0); O.bodies[0].state.vel=(1,0,0)')])
        O.dt = 1e-3
        O.run(70, True)
        # they meet at about step 60: they must bounce off each other, not pass through
        self.assertLess(O.bodies[0].state.vel[0], 0)
        self.assertGreater(O.bodies[2].state.vel[0], 0)

        def moverRunsAt(shared):
            O.reset()
            E = engines()
            def bodies(v):
                O.bodies.append([utils.sphere((0, 0, 0), .05), utils.sphere((5, 0, 0), .05), utils.sphere((0, 5, 0), .05)])
                O.bodies[0].state.vel = (v, 0, 0)
            bodies(9.9)
            O.engines, O.dt = E, 1e-3
            if shared: O.run(33, True)
            O.switchScene()
            O.resetThisScene()
            bodies(1.)
            O.engines, O.dt = E, 1e-3
            O.run(330, True)
            if shared:
                O.switchScene()
                O.step()
                O.switchScene()
            ref = O.bodies[0].bound.refPos[0]
            for k in range(150):
                n = E[1].numAction
                O.step()
                if E[1].numAction != n: return O.bodies[0].state.pos[0] - ref
        a, b = moverRunsAt(False), moverRunsAt(True)
        self.assertLess(a, .1025)  # (0.101 or 0.102: when exactly 0.1 counts as inside depends on the rounding of Real)
        self.assertAlmostEqual(a, b, delta=1e-12)
        O.switchScene()
        O.resetThisScene()
        O.switchScene()

    def testColliderSeesBodyMovedByPython(self):
        # a body moved from Python far into another one's reach must make the collider run again
        self._apart([utils.sphere((0, 0, 0), 1), utils.sphere((10, 0, 0), 1)])
        self.assertFalse(O.interactions.has(0, 1))
        O.bodies[1].state.pos = (1.9, 0, 0)
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)

    def testWallKernelGivesIdenticalResults(self):
        # sphere-wall contacts through the fused wall kernel: the numbers of the generic path, a moving and spinning
        # wall included, with energy tracking, Hertzian reference radii, and ratcheting allowed (the Eigen kernel)
        for variant in ('plain', 'energy', 'hertzian', 'ratchet'):
            def setup():
                O.bodies.append([utils.wall((0, 0, 0), axis=2, sense=0), utils.wall((-.05, 0, 0), axis=0, sense=1)])
                O.bodies[1].state.vel = (.02, 0, 0)
                O.bodies[0].state.angVel = (0, 0, .3)
                for k in range(6):
                    O.bodies.append(utils.sphere((.9 + 2.1 * k, .1 * k, .97 - .01 * k), 1))
                    O.bodies[-1].state.vel = (0, .05 * k, 0)
                    O.bodies[-1].state.angVel = (.1 * k, 0, .2)
                O.bodies.append(utils.sphere((13.5, 0, 1.3), 1))  # a potential pair with the floor first, falling onto it
                O.engines = standardEngines(damping=.2)
                O.dt = .5 * utils.PWaveTimeStep()
                O.trackEnergy = variant == 'energy'
                wall = [f for f in O.engines[2].geomDispatcher.functors if isinstance(f, Ig2_Wall_Sphere_ScGeom)][0]
                wall.hertzian, wall.noRatch = variant == 'hertzian', variant != 'ratchet'
            self._fastSlow(setup, 200)

    def testWallErasedOrReshaped(self):
        # a wall in contact erased, another given a sphere's shape: no stale use of what the loop knew of it
        O.reset()
        O.bodies.append([utils.wall((0, 0, 0), axis=2), utils.wall((0, 0, 3), axis=2), utils.sphere((0, 0, .95), 1),
                         utils.sphere((5, 0, 2.05), 1)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-5
        O.run(5, True)
        self.assertTrue(O.interactions[0, 2].isReal and O.interactions[1, 3].isReal)
        O.bodies.erase(0)
        O.run(5, True)
        self.assertFalse(O.interactions.has(0, 2))
        self.assertEqual(O.forces.f(2).norm(), 0)
        self.assertGreater(O.forces.f(3).norm(), 0)  # (still on its wall)
        O.bodies[1].shape = Sphere(radius=.1)  # (apart from any other change: the shape alone must be seen)
        O.run(5, True)
        # the reshaped one, now a sphere of radius .1 at (0,0,3), is 5.09 away from sphere 3: their contact ended (a
        # wall kernel left in use would still push sphere 3 down by the plane z=3 it overlaps by .05)
        self.assertFalse(O.interactions.has(1, 3) and O.interactions[1, 3].isReal)
        self.assertEqual(O.forces.f(3).norm(), 0)
        v = O.bodies[3].state.vel
        self.assertTrue(all(math.isfinite(x) for x in v))
        O.run(5, True)
        self.assertEqual(O.bodies[3].state.vel, v)  # no force: the velocity stays

    def testColliderSeesShapesChange(self):
        # a shape grown or replaced without moving (a radius, a facet's vertices, a new shape): the bound is stale,
        # the collider runs at the next step and the contact forms there (a helper found facets missed before)
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), .1), utils.sphere((1, 0, 0), .1),
                         utils.facet([(3, -.1, 0), (3.1, -.1, 0), (3, .1, 0)]), utils.sphere((3.8, 0, .05), .1)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-6
        O.run(3, True)
        self.assertEqual(O.interactions.countReal(), 0)
        O.bodies[0].shape.radius = .95
        O.step()
        self.assertTrue(O.interactions.has(0, 1) and O.interactions[0, 1].isReal, 'grown sphere: no contact')
        O.bodies[2].shape.setVertices(Vector3(-2, -1, 0), Vector3(2, -1, 0), Vector3(0, 2, 0))  # (relative to the centre)
        O.step()
        self.assertTrue(O.interactions.has(2, 3) and O.interactions[2, 3].isReal, 'grown facet: no contact')
        O.bodies[1].shape = Sphere(radius=.2)  # (smaller: 0+.95 and 1-.2 still overlap)
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)

    def testColliderSeesSe3AndBounded(self):
        # the other setters that change a body outside its attributes: State.se3, Body.bounded
        unbounded = utils.sphere((0, 0, 1.95), 1)
        unbounded.bounded = False
        self._apart([utils.sphere((0, 0, 0), 1), utils.sphere((10, 0, 0), 1), unbounded])
        self.assertFalse(O.interactions.has(0, 1) or O.interactions.has(0, 2))
        # (one at a time: each marks the arrays stale by itself)
        O.bodies[1].state.se3 = (Vector3(1.9, 0, 0), Quaternion.Identity)
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)
        O.step()  # (the collider's copy of the bounds is made again in this step)
        O.bodies[2].bounded = True
        O.step()
        self.assertTrue(O.interactions[0, 2].isReal)

    def _twoInContact(self):
        # two spheres overlapping by 0.01, kept apart only by their contact: a real contact the fused kernel handles
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((1.99, 0, 0), 1)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.dt = 1e-6
        O.run(5, True)
        self.assertTrue(O.interactions[0, 1].isReal)

    def testDeactivatedContactIsSkipped(self):
        self._twoInContact()
        O.interactions[0, 1].isActive = False
        O.step()
        self.assertEqual(O.forces.f(0).norm(), 0)
        O.interactions[0, 1].isActive = True
        O.step()
        self.assertGreater(O.forces.f(0).norm(), 0)

    def testReplacedPhysIsUsed(self):
        # a new FrictPhys set from Python replaces what the loop knew (no stale pointer), and its kn is used
        self._twoInContact()
        i = O.interactions[0, 1]
        kn = i.phys.kn
        i.phys = FrictPhys(kn=2 * kn, ks=0, tangensOfFrictionAngle=.5)
        O.step()
        self.assertAlmostEqual(O.interactions[0, 1].phys.kn, 2 * kn, delta=1e-6 * kn)
        pen = O.interactions[0, 1].geom.penetrationDepth
        self.assertAlmostEqual(O.forces.f(0)[0], -2 * kn * pen, delta=1e-9 * kn * pen)

    def testErasedBodyDropsItsContacts(self):
        self._twoInContact()
        O.bodies.erase(1)
        O.step()
        self.assertEqual(len(O.interactions.all()), 0)
        self.assertEqual(O.forces.f(0).norm(), 0)

    def testOneLoopOnTwoScenes(self):
        # the same engines run on two scenes in turn: what the loop learnt of one scene's pairs is not used on the
        # other. Scene 0 has much motion (a fast sphere far away), so its pair is skipped until a large sum of
        # motions; scene 1 has none; back in scene 0 a small move must still close the pair's gap.
        self._pairAtGap()
        fast = O.bodies.append(utils.sphere((100, 0, 0), 1))
        O.bodies[fast].state.vel = (25000, 0, 0)
        O.run(20, True)
        O.bodies[fast].state.vel = (0, 0, 0)
        engines = O.engines
        O.switchScene()
        O.resetThisScene()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((2.2, 0, 0), 1), utils.sphere((105, 0, 0), 1)])  # where the fast one stopped
        O.engines = engines
        O.dt = 1e-5
        O.run(20, True)
        O.switchScene()
        O.bodies[1].state.pos = (1.95, 0, 0)
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)
        O.reset()

    def testContactsAfterReloadAndClear(self):
        self._twoInContact()
        O.saveTmp('fastpath')
        O.step()
        f = O.forces.f(0)[0]
        O.loadTmp('fastpath')
        O.step()
        self.assertEqual(O.forces.f(0)[0], f)
        O.interactions.clear()
        O.step()  # the collider makes the pair again (potential), the loop makes it real in the same step
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)

    def _pairAtGap(self):
        # two spheres 0.2 apart, within each other's Verlet distance (a potential pair), with no motion: the loop
        # then stops looking at the pair until motion could have closed the gap
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((2.2, 0, 0), 1)])
        O.engines = standardEngines(gravity=(0, 0, 0))
        O.engines[1].verletDist = .5
        O.dt = 1e-5
        O.run(20, True)
        self.assertTrue(O.interactions.has(0, 1))
        self.assertFalse(O.interactions[0, 1].isReal)

    def testSkippedPairSeesBodyMovedByPython(self):
        self._pairAtGap()
        O.bodies[1].state.pos = (1.95, 0, 0)  # within the Verlet distance: the collider does not run again
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)
        self.assertAlmostEqual(O.interactions[0, 1].geom.penetrationDepth, .05, delta=1e-9)
        self.assertGreater(O.forces.f(0).norm(), 0)

    def testSkippedPairSeesRadiusGrown(self):
        self._pairAtGap()
        O.bodies[0].shape.radius = 1.3
        O.step()
        self.assertTrue(O.interactions[0, 1].isReal)
        self.assertAlmostEqual(O.interactions[0, 1].geom.penetrationDepth, .1, delta=1e-9)

    def testSkippedPairSeesFastBody(self):
        # a sphere moving 0.01 per step towards the other: contact exactly when the gap closes, as without the skip
        # (the loop of step k sees the positions after k-1 moves: 0.01 (k-1) > 0.2 first for k = 22)
        def run(fast):
            self._pairAtGap()
            O.engines[2].sphereFastPath = fast
            O.bodies[1].state.vel = (-.01 / O.dt, 0, 0)
            steps = 0
            while not O.interactions[0, 1].isReal:
                O.step()
                steps += 1
                self.assertLess(steps, 100)
            return steps, O.interactions[0, 1].geom.penetrationDepth
        fast, slow = run(True), run(False)
        self.assertEqual(fast, slow)
        self.assertEqual(fast[0], 22)

    def testAvx2CopiesGiveTheBaselineNumbers(self):
        # the sphere kernel and NewtonIntegrator's common case also exist compiled for AVX2 (used where the processor
        # has it; YADE_NO_AVX2 selects the baseline code): a deposition run gives the same numbers, to the bit, either way
        import textwrap
        from yade.tests.test_cli import runYade
        script = textwrap.dedent('''
            from yade import pack, utils
            from yade.wrapper import *
            O.bodies.append([utils.wall(0, axis=2, sense=1), utils.wall(0, axis=0, sense=1), utils.wall(1, axis=0, sense=-1)])
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.04, rRelFuzz=.3, seed=5)
            sp.toSimulation(material=FrictMat(young=1e7, frictionAngle=.5))
            O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
                         InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                         [Law2_ScGeom_FrictPhys_CundallStrack()]),
                         NewtonIntegrator(gravity=(0, 0, -200), damping=.4)]
            O.dt = .5 * utils.PWaveTimeStep()
            O.run(1500, True)
            print('CONTACTS', O.interactions.countReal())
            for b in O.bodies:
                print(repr((tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel), tuple(b.state.ori))))
        ''')
        outs = []
        for off in ('', '1'):
            rc, out, err = runYade(['-n', '-x', '-j1', '@script'], script=script, timeout=300, env={'YADE_NO_AVX2': off})
            self.assertEqual(rc, 0, err)
            outs.append(out)
        self.assertGreater(int(outs[0].split('CONTACTS ')[1].split()[0]), 100)
        self.assertEqual(outs[0], outs[1])


class TestColliderMasks(unittest.TestCase):
    def testGroupMaskAndSelfInteractionMask(self):
        # bounds overlapping pairwise: only pairs whose masks share a bit, and not two bodies of the same mask when
        # that mask has a bit of avoidSelfInteractionMask, become interactions
        def pairs(selfMask):
            O.reset()
            O.bodies.append([utils.sphere((0, 0, 0), 1, mask=1), utils.sphere((1, 0, 0), 1, mask=2), utils.sphere((0, 1, 0), 1, mask=3),
                             utils.sphere((1, 1, 0), 1, mask=12), utils.sphere((.5, .5, 1), 1, mask=12)])
            O.engines = standardEngines(gravity=(0, 0, 0))
            O.engines[1].avoidSelfInteractionMask = selfMask
            O.dt = 1e-6
            O.step()
            return sorted((i.id1, i.id2) for i in O.interactions)
        # (all bounds overlap; masks 1 and 2 share no bit, nor 12 with 1, 2 or 3)
        self.assertEqual(pairs(4), [(0, 2), (1, 2)])
        self.assertEqual(pairs(0), [(0, 2), (1, 2), (3, 4)])
        self.assertEqual(pairs(1), [(0, 2), (1, 2), (3, 4)])  # (12 has no bit of 1)
