"""Clumps (rigid aggregates, documentation §2.1 "Clumps (rigid aggregates)", the user's manual "Clumping particles
together", the body container's methods): mass, centroid and inertia against closed forms, the torque-free motion of
an asymmetric clump against Euler's equations, a clump at rest, energies, bad input, the container's operations,
packings and files, save/load."""
import math
import os
import tempfile
import unittest
import warnings

from yade import O, export, pack, utils, ymport
from yade.minieigenHP import Matrix3, Quaternion, Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests._fastpath import Counting

RHO = 1000.  # utils.defaultMaterial()'s density (the tests' spheres use it)


def sphereMass(r, rho=RHO):
    return rho * 4. / 3 * math.pi * r ** 3


def lens(r1, r2, d):
    """Volume of the intersection of two spheres (the closed form of two caps)."""
    if d >= r1 + r2:
        return 0.
    if d <= abs(r1 - r2):
        return 4. / 3 * math.pi * min(r1, r2) ** 3
    return math.pi * (r1 + r2 - d) ** 2 * (d * d + 2 * d * (r1 + r2) - 3 * (r1 - r2) ** 2) / (12 * d)


def engines(damping=0., gravity=(0, 0, -9.81)):
    return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()]),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                            [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
            NewtonIntegrator(damping=damping, gravity=gravity)]


def tensor(rows):
    return [[rows[i][j] for j in range(3)] for i in range(3)]


def sumInertia(parts, c):
    """Σ (I_i + m_i (|d|² E - d dᵀ)) about c for spheres (m, r, x): the documented parallel-axes sum."""
    I = [[0.] * 3 for i in range(3)]
    for m, r, x in parts:
        d = [x[k] - c[k] for k in range(3)]
        d2 = sum(v * v for v in d)
        for i in range(3):
            for j in range(3):
                I[i][j] += m * ((d2 if i == j else 0) - d[i] * d[j]) + (.4 * m * r * r if i == j else 0)
    return I


def eigen(I):
    import numpy
    return sorted(numpy.linalg.eigvalsh(numpy.array(I)))


def globalInertia(s):
    """The clump's inertia tensor in global axes, R diag(I) Rᵀ."""
    R = s.ori.toRotationMatrix()
    D = Matrix3(s.inertia[0], 0, 0, 0, s.inertia[1], 0, 0, 0, s.inertia[2])
    return R * D * R.transpose()


class TestDocumentedExamples(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testAppendClumped(self):
        # the user's manual, "Clumping particles together" (Yade [13]-[16])
        self.assertEqual(O.bodies.appendClumped([utils.sphere([0, 0, 0], 1), utils.sphere([0, 0, 2], 1)]), (2, [0, 1]))
        self.assertEqual(len(O.bodies), 3)
        self.assertEqual((O.bodies[1].isClumpMember, O.bodies[2].clumpId), (True, 2))
        self.assertEqual((O.bodies[2].isClump, O.bodies[2].clumpId), (True, 2))
        self.assertFalse(O.bodies[2].isStandalone or O.bodies[0].isStandalone or O.bodies[0].isClump)
        self.assertIsInstance(O.bodies[2].shape, Clump)
        self.assertEqual(O.bodies[2].shape.ids, [0, 1])
        self.assertEqual(sorted(O.bodies[2].shape.members.keys()), [0, 1])
        self.assertFalse(O.bodies[2].bounded)
        self.assertTrue(O.bodies[2].aspherical)

    def testClumpAndRoundness(self):
        # Yade [17]-[20]: clump() returns the clump's id
        ids = [O.bodies.append(utils.sphere([ii, 0, 1], .5)) for ii in range(0, 5)]
        self.assertEqual(ids, [0, 1, 2, 3, 4])
        self.assertEqual(O.bodies.clump(ids), 5)
        # Yade [21]-[25]: four spheres r=.5 at (i,i,i) clumped: RC = 0.25619141423166986. Closed form: R1 = (3V/4π)^(1/3)
        # of the members' volume (no overlaps: centres √3 apart), R2 = the farthest member surface from the centroid,
        # 1.5√3 + .5; RC = R1/R2 (the ratio below 1 that the text describes). Tolerance: 1e-15 relative (rounding).
        O.reset()
        bodyList = [O.bodies.append(utils.sphere([ii, ii, ii], .5)) for ii in range(1, 5)]
        self.assertEqual(O.bodies.clump(bodyList), 4)
        RC = O.bodies.getRoundness()
        expected = (4 * .5 ** 3) ** (1. / 3) / (1.5 * math.sqrt(3) + .5)
        self.assertAlmostEqual(RC, expected, delta=1e-15 * expected)
        self.assertAlmostEqual(RC, 0.25619141423166986, delta=1e-15)
        # spheres only: RC = 1; a clump excluded leaves nothing to measure
        self.assertRaises(ValueError, O.bodies.getRoundness, [4])
        O.bodies.append(utils.sphere((9, 9, 9), 1))
        self.assertEqual(O.bodies.getRoundness([4]), 1.)
        self.assertAlmostEqual(O.bodies.getRoundness(), (RC + 1) / 2, delta=1e-15)


class TestMassProperties(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testTwoSpheresApartSum(self):
        # two unequal spheres 3 apart (no overlap): m = Σ m_i, centroid the mass-weighted mean, inertia the parallel-axes
        # sum; principal axes: the line of centres and any two across it. Tolerance 1e-12 relative (rounding).
        r1, r2, d = 1., .5, 3.
        m1, m2 = sphereMass(r1), sphereMass(r2)
        cid, ids = O.bodies.appendClumped([utils.sphere((1, 2, 3), r1), utils.sphere((1 + d, 2, 3), r2)])
        s = O.bodies[cid].state
        self.assertAlmostEqual(s.mass, m1 + m2, delta=1e-12 * (m1 + m2))
        cx = 1 + d * m2 / (m1 + m2)
        self.assertLess((s.pos - Vector3(cx, 2, 3)).norm(), 1e-12)
        Iax = .4 * (m1 * r1 ** 2 + m2 * r2 ** 2)
        Iperp = Iax + m1 * (cx - 1) ** 2 + m2 * (1 + d - cx) ** 2
        self.assertEqual(len(s.inertia), 3)
        for got, want in zip(sorted(s.inertia), sorted([Iax, Iperp, Iperp])):
            self.assertAlmostEqual(got, want, delta=1e-12 * Iperp)
        # the axial moment's local axis is the line of centres, in global axes
        k = min(range(3), key=lambda i: s.inertia[i])
        axis = s.ori * Vector3([1 if i == k else 0 for i in range(3)])
        self.assertAlmostEqual(abs(axis[0]), 1, delta=1e-12)
        # the members keep their places: centroid + ori*relPos
        for i, (relPos, relOri) in O.bodies[cid].shape.members.items():
            self.assertLess((s.pos + s.ori * relPos - O.bodies[i].state.pos).norm(), 1e-14)

    def testThreeSpheresTensor(self):
        # three unequal spheres, not overlapping, off any symmetry: the principal moments are the eigenvalues of the
        # parallel-axes sum (numpy), and R diag(I) Rᵀ gives back the whole tensor. Tolerance 1e-10 relative.
        parts = [(sphereMass(.3), .3, (0, 0, 0)), (sphereMass(.2), .2, (.7, .1, 0)), (sphereMass(.15), .15, (.1, .6, .3))]
        cid, ids = O.bodies.appendClumped([utils.sphere(x, r) for m, r, x in parts])
        s = O.bodies[cid].state
        M = sum(p[0] for p in parts)
        c = [sum(p[0] * p[2][k] for p in parts) / M for k in range(3)]
        I = sumInertia(parts, c)
        ev = eigen(I)
        self.assertGreater(ev[1] - ev[0], .05 * ev[2])  # (three distinct moments: the test below means something)
        self.assertGreater(ev[2] - ev[1], .05 * ev[2])
        for got, want in zip(sorted(s.inertia), ev):
            self.assertAlmostEqual(got, want, delta=1e-10 * ev[2])
        G = globalInertia(s)
        for i in range(3):
            for j in range(3):
                self.assertAlmostEqual(G[i, j], I[i][j], delta=1e-10 * ev[2])
        self.assertAlmostEqual(abs(s.ori.norm()), 1, delta=1e-14)

    def testGridWithoutOverlapConvergesToTheSum(self):
        # discretization > 0 integrates over cells of size L_min/discretization: for spheres apart it converges to the
        # sum. Bound: the cells wrong are within half a cell diagonal of a surface, |ΔV| <= √3 A h (A the surfaces'
        # area); the observed error must be below it and shrink from 8 to 32.
        r, d = .5, 2.
        errs = []
        for disc in (8, 16, 32):
            O.reset()
            cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, 0), r), utils.sphere((d, 0, 0), r)], discretization=disc)
            m = O.bodies[cid].state.mass
            want = 2 * sphereMass(r)
            h = 2 * r / disc
            A = 2 * 4 * math.pi * r ** 2
            self.assertLess(abs(m - want), math.sqrt(3) * A * h * RHO, disc)
            errs.append(abs(m - want) / want)
            self.assertLess((O.bodies[cid].state.pos - Vector3(d / 2, 0, 0)).norm(), h)
        self.assertLess(errs[2], errs[0])

    def lensUnion(self, R, d):
        """Mass, axial and transverse inertia (about the centroid) of two equal spheres R whose centres are d apart on
        z, density RHO: integrals of polynomials over the profile ρ(z)² = R² - (z ∓ d/2)², exact (numpy's polynomial
        antiderivatives). By symmetry the lower sphere's part up to z=0, doubled; u = z + d/2 in [-R, d/2]."""
        from numpy.polynomial import Polynomial as P
        u = P([0, 1])
        rho2 = R * R - u ** 2
        z = u - d / 2
        a, b = -R, d / 2
        V = 2 * math.pi * (rho2.integ()(b) - rho2.integ()(a))
        Iax = 2 * (math.pi / 2) * ((rho2 ** 2).integ()(b) - (rho2 ** 2).integ()(a))
        tr = math.pi / 4 * rho2 ** 2 + math.pi * rho2 * z ** 2
        Iperp = 2 * (tr.integ()(b) - tr.integ()(a))
        return RHO * V, RHO * Iax, RHO * Iperp

    def testOverlapLens(self):
        # two equal spheres R=1 with centres 1 apart: the union's mass is ρ(2V - V_lens) (the lens' closed form), its
        # moments the exact integrals above. The grid's error at discretization n is bounded by the boundary layer,
        # |ΔV| <= √3 A h, |ΔI| <= √3 A h ρ (R + d/2)², h = L_min/n = 2R/n; it converges (error at 40 < at 10).
        # discretization 0 sums the members (overlap counted twice, as documented).
        R, d = 1., 1.
        mass, Iax, Iperp = self.lensUnion(R, d)
        self.assertAlmostEqual(mass / RHO, 2 * 4. / 3 * math.pi - lens(R, R, d), delta=1e-12)  # (the test's own check)
        A = 2 * 4 * math.pi * R ** 2
        errs = []
        for disc in (10, 20, 40):
            O.reset()
            cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, -d / 2), R), utils.sphere((0, 0, d / 2), R)], discretization=disc)
            s = O.bodies[cid].state
            h = 2 * R / disc
            self.assertLess(abs(s.mass - mass), math.sqrt(3) * A * h * RHO, disc)
            In = sorted(s.inertia)
            bound = math.sqrt(3) * A * h * RHO * (R + d / 2) ** 2
            self.assertLess(abs(In[0] - Iax), bound, disc)
            self.assertLess(abs(In[1] - Iperp), bound, disc)
            self.assertLess(abs(In[2] - Iperp), bound, disc)
            self.assertLess(s.pos.norm(), h)  # the centroid at the middle (by symmetry)
            errs.append(max(abs(s.mass - mass) / mass, abs(In[0] - Iax) / Iax, abs(In[2] - Iperp) / Iperp))
        self.assertLess(errs[2], errs[0])
        self.assertLess(errs[2], .02)
        O.reset()
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, -d / 2), R), utils.sphere((0, 0, d / 2), R)])
        self.assertAlmostEqual(O.bodies[cid].state.mass, 2 * sphereMass(R), delta=1e-9)

    def testMembersKeepTheirMassesAndPlaces(self):
        bs = [utils.sphere((0, 0, 0), .5), utils.sphere((.6, 0, 0), .4)]
        before = [(Vector3(b.state.pos), b.state.mass) for b in bs]
        cid, ids = O.bodies.appendClumped(bs, discretization=10)
        for i, (p, m) in zip(ids, before):
            self.assertEqual(O.bodies[i].state.pos, p)
            self.assertEqual(O.bodies[i].state.mass, m)


def eulerRK4(I, w, T, n):
    """Torque-free Euler's equations I_i ẇ_i = (I_j - I_k) w_j w_k, RK4 with n steps."""
    def f(w):
        return [(I[1] - I[2]) * w[1] * w[2] / I[0], (I[2] - I[0]) * w[2] * w[0] / I[1], (I[0] - I[1]) * w[0] * w[1] / I[2]]
    h = T / n
    w = list(w)
    for k in range(n):
        k1 = f(w)
        k2 = f([w[i] + h / 2 * k1[i] for i in range(3)])
        k3 = f([w[i] + h / 2 * k2[i] for i in range(3)])
        k4 = f([w[i] + h * k3[i] for i in range(3)])
        w = [w[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(3)]
    return w


class TestDynamics(unittest.TestCase):
    def setUp(self):
        O.reset()

    def spinning(self, dt, steps):
        """An asymmetric clump (three unequal spheres, three distinct moments) spinning freely from ω0."""
        O.reset()
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, 0), .3), utils.sphere((.7, .1, 0), .2), utils.sphere((.1, .6, .3), .15)])
        c = O.bodies[cid]
        c.state.angVel = (.3, 1., .2)  # (near the middle axis' neighbourhood: a non-trivial tumbling)
        O.engines = [ForceResetter(), NewtonIntegrator(damping=0)]
        O.dt = dt
        I = list(c.state.inertia)
        w0 = c.state.ori.conjugate() * c.state.angVel
        L0 = Vector3(c.state.angMom)
        E0 = .5 * sum(I[i] * w0[i] ** 2 for i in range(3))
        rel0 = [O.bodies[i].state.pos - c.state.pos for i in ids]
        O.run(steps, True)
        wb = c.state.ori.conjugate() * c.state.angVel  # the body-frame angular velocity
        return c, ids, I, w0, L0, E0, wb, rel0

    def testTorqueFreeEuler(self):
        # The clump's body-frame ω against RK4 of Euler's equations (1e5 substeps: exact to ~1e-12 here). The scheme as
        # §2.1.5 writes it (the mid-step body-frame ω taken with the on-step orientation A) is first order in the
        # orientation: the error must shrink at least in proportion to dt (ratio > 1.8 when dt is halved) and stay
        # below |ω| T dt / 2 (2.2e-3 relative at dt=1e-3 over 4 s: the orientation error that a first-order step
        # accumulates, ~|ω|dt per unit angle turned; doc/decisions.md gives the observed values). The clump's angular
        # momentum in space (angMom, the scheme's own variable) is conserved to rounding (1e-12 relative); rebuilt
        # from ori and angVel (R I Rᵀ ω) it stays within 2|ω| dt of it. Kinetic energy ½ ω·Iω drifts by less than the
        # same |ω| T dt / 2. The members stay where the clump puts them (1e-12).
        T = 4.
        errs = []
        for dt in (2e-3, 1e-3):
            c, ids, I, w0, L0, E0, wb, rel0 = self.spinning(dt, int(round(T / dt)))
            ref = eulerRK4(I, w0, T, 100000)
            wn = math.sqrt(sum(x * x for x in ref))
            errs.append(math.sqrt(sum((wb[i] - ref[i]) ** 2 for i in range(3))) / wn)
            self.assertLess((c.state.angMom - L0).norm(), 1e-12 * L0.norm())
            Lr = globalInertia(c.state) * c.state.angVel
            self.assertLess((Lr - L0).norm(), 2 * wn * dt * L0.norm())
            E = .5 * sum(I[i] * wb[i] ** 2 for i in range(3))
            self.assertLess(abs(E - E0) / E0, wn * T * dt / 2)
            self.assertLess(errs[-1], wn * T * dt / 2)
            for i, r0 in zip(ids, rel0):
                self.assertAlmostEqual((O.bodies[i].state.pos - c.state.pos).norm(), r0.norm(), delta=1e-12)
                self.assertLess((O.bodies[i].state.angVel - c.state.angVel).norm(), 1e-15)
        self.assertGreater(errs[0] / errs[1], 1.8)

    def testMembersNeverInteract(self):
        # overlapping members of one clump have no interaction at all (not even a potential one); with a sphere of
        # its own the same overlap makes a contact. The clump rests on a wall: at rest its weight is carried by the
        # wall (Σ wall forces = M g, 1e-6 relative after settling), its members' relative placement kept to the bit
        # (Clump.members unchanged; the members at pos + ori*relPos to 1e-15 relative of the size).
        O.bodies.append(utils.wall((0, 0, 0), axis=2))
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, .3), .1), utils.sphere((.12, 0, .33), .1), utils.sphere((0, .11, .36), .08)])
        loose = O.bodies.append([utils.sphere((1, 0, .3), .1), utils.sphere((1.12, 0, .3), .1)])
        members0 = O.bodies[cid].shape.members
        O.engines = engines(damping=.5)
        O.dt = 1e-4
        O.step()
        self.assertTrue(O.interactions.has(loose[0], loose[1]))
        O.bodies.erase(loose[0]), O.bodies.erase(loose[1])
        with Counting(self, True):  # (the members' contacts are served by the fast path)
            O.run(20000, True)
        for I in O.interactions.all():
            self.assertFalse(I.id1 in ids and I.id2 in ids, (I.id1, I.id2))
        c = O.bodies[cid]
        self.assertEqual(c.shape.members, members0)
        for i, (relPos, relOri) in members0.items():
            self.assertLess((c.state.pos + c.state.ori * relPos - O.bodies[i].state.pos).norm(), 1e-15)
        self.assertLess(c.state.vel.norm(), 1e-6)
        wall = sum((I.phys.normalForce + I.phys.shearForce for I in O.interactions if I.id1 == 0 and I.id2 in ids), Vector3(0, 0, 0))
        self.assertAlmostEqual(abs(wall[2]), c.state.mass * 9.81, delta=1e-6 * c.state.mass * 9.81)
        # the clump's force entry holds the members' summed force (gravity excluded): the wall's reaction
        self.assertAlmostEqual(O.forces.f(cid)[2], c.state.mass * 9.81, delta=1e-6 * c.state.mass * 9.81)

    def testFastAndGenericPathsAgree(self):
        # clumps falling into a box of walls: the members' contacts on the fast path give the generic path's numbers
        # to the bit
        def run(fast):
            O.reset()
            O.bodies.append([utils.wall((0, 0, 0), axis=2), utils.wall((-.5, 0, 0), axis=0), utils.wall((.5, 0, 0), axis=0)])
            sp = pack.SpherePack()
            sp.makeClumpCloud((-.4, -.4, .05), (.4, .4, .8), [pack.SpherePack([((0, 0, 0), .04), ((.05, 0, 0), .03)])], num=60, seed=3)
            sp.toSimulation()
            O.engines = engines(damping=.2)
            O.engines[2].sphereFastPath = fast
            O.dt = 2e-4
            with Counting(self, fast):
                O.run(3000, True)
            return [tuple(b.state.pos) + tuple(b.state.vel) for b in O.bodies]
        self.assertEqual(run(True), run(False))

    def testEnergyCountsAClumpOnce(self):
        # kinetic energy of a clump in free flight: ½ M v² + ½ ω_l·I ω_l of the clump alone (the members would double
        # it); NewtonIntegrator's 'kinetic' (with the previous step's velocities), utils.kineticEnergy and
        # utils.momentum the same. Tolerance 1e-12 relative.
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, 0), .3), utils.sphere((.7, .1, 0), .2)])
        c = O.bodies[cid]
        c.state.vel = (1, 2, 0)
        c.state.angVel = (0, 0, 3)
        O.engines = [ForceResetter(), NewtonIntegrator(damping=0)]
        O.trackEnergy = True
        O.dt = 1e-4
        O.step()
        wl = c.state.ori.conjugate() * c.state.angVel
        E = .5 * c.state.mass * c.state.vel.squaredNorm() + .5 * sum(c.state.inertia[i] * wl[i] ** 2 for i in range(3))
        self.assertAlmostEqual(utils.kineticEnergy(), E, delta=1e-12 * E)
        O.step()
        self.assertAlmostEqual(O.energy['kinetic'], E, delta=1e-12 * E)
        self.assertLess((utils.momentum() - c.state.mass * c.state.vel).norm(), 1e-12 * c.state.mass)
        # a member's velocity is the rigid motion's at its place
        for i in ids:
            s = O.bodies[i].state
            self.assertLess((s.vel - (c.state.vel + c.state.angVel.cross(s.pos - c.state.pos))).norm(), 1e-12)

    def testEnergyBalanceOfBouncingClumps(self):
        # clumps bouncing on a wall without damping: kinetic + elastic + gravity work stays constant (1 % of the
        # potential energy released; the leapfrog's contact error); with damping the damping work closes it too
        for damping in (0., .3):
            O.reset()
            O.bodies.append(utils.wall((0, 0, 0), axis=2))
            for k in range(3):
                O.bodies.appendClumped([utils.sphere((k, 0, .5), .1), utils.sphere((k + .15, 0, .55), .08), utils.sphere((k, .12, .6), .06)])
            O.engines = engines(damping=damping)
            O.dt = 5e-5
            O.trackEnergy = True
            M = sum(b.state.mass for b in O.bodies if b.isClump)
            O.run(20000, True)
            drop = M * 9.81 * .4
            self.assertGreater(O.energy['kinetic'], 0)
            self.assertLess(abs(O.energy.total()), .01 * drop, dict(O.energy.items()))


class TestBadInput(unittest.TestCase):
    def setUp(self):
        O.reset()
        self.cid, self.ids = O.bodies.appendClumped([utils.sphere((0, 0, 0), .5), utils.sphere((1, 0, 0), .5)])
        self.s = O.bodies.append(utils.sphere((5, 0, 0), .5))

    def state(self):
        return [(b.id, b.clumpId, b.state.mass, tuple(b.state.pos)) for b in O.bodies], len(O.bodies)

    def assertRefused(self, exc, f, *args, **kw):
        before = self.state()
        with self.assertRaises(exc) as cm:
            f(*args, **kw)
        self.assertEqual(self.state(), before, 'changed by a refused call')
        return str(cm.exception)

    def testRefusedClearly(self):
        self.assertIn('already a member of clump #2', self.assertRefused(ValueError, O.bodies.clump, [self.ids[0], self.s]))
        self.assertIn('empty', self.assertRefused(ValueError, O.bodies.clump, []))
        self.assertIn('empty', self.assertRefused(ValueError, O.bodies.appendClumped, []))
        self.assertIn('no body #99', self.assertRefused(IndexError, O.bodies.clump, [self.s, 99]))
        self.assertIn('#2 is a clump', self.assertRefused(ValueError, O.bodies.clump, [self.cid, self.s]))
        self.assertIn('twice', self.assertRefused(ValueError, O.bodies.clump, [self.s, self.s]))
        self.assertIn('integers', self.assertRefused(TypeError, O.bodies.clump, ['a']))
        self.assertIn('not a clump', self.assertRefused(ValueError, O.bodies.addToClump, self.s, self.ids[0]))
        self.assertIn('not a clump', self.assertRefused(ValueError, O.bodies.addToClump, self.s, self.s))
        self.assertIn('already a member', self.assertRefused(ValueError, O.bodies.addToClump, self.ids[1], self.cid))
        self.assertIn('no body #77', self.assertRefused(IndexError, O.bodies.addToClump, 77, self.cid))
        self.assertIn('not a member', self.assertRefused(ValueError, O.bodies.releaseFromClump, self.s, self.cid))
        self.assertIn('not a clump', self.assertRefused(ValueError, O.bodies.releaseFromClump, self.ids[0], self.ids[1]))
        self.assertIn('already has id', self.assertRefused(IndexError, O.bodies.appendClumped, [O.bodies[self.s]]))
        self.assertIn('not a Body', self.assertRefused(TypeError, O.bodies.appendClumped, [utils.sphere((0, 0, 0), 1), 3]))
        self.assertIn('not a member', self.assertRefused(ValueError, O.bodies.deleteClumpMember, O.bodies[self.cid], O.bodies[self.s]))
        self.assertIn('not a clump', self.assertRefused(ValueError, O.bodies.deleteClumpBody, O.bodies[self.s]))
        self.assertIn('between 0 and 1', self.assertRefused(ValueError, O.bodies.replaceByClumps, [utils.clumpTemplate([1, 1], [(0, 0, 0), (1, 0, 0)])], [1.5]))
        self.assertIn('amounts', self.assertRefused(ValueError, O.bodies.replaceByClumps, [utils.clumpTemplate([1, 1], [(0, 0, 0), (1, 0, 0)])], [.5, .5]))
        self.assertIn('not a clump template', self.assertRefused(TypeError, O.bodies.replaceByClumps, [3], [.5]))
        O.engines = engines()
        self.assertIn('members of one clump', self.assertRefused(ValueError, utils.createInteraction, self.ids[0], self.ids[1]))
        self.assertIn('is a clump', self.assertRefused(ValueError, utils.createInteraction, self.cid, self.s))
        self.assertIn('grid cells', self.assertRefused(ValueError, O.bodies.appendClumped, [utils.sphere((0, 0, 0), 1), utils.sphere((1, 0, 0), 1)],
                                                       discretization=100000))
        self.assertIn('grid cells', self.assertRefused(ValueError, O.bodies.updateClumpProperties, discretization=100000))
        self.assertIn('grid cells', self.assertRefused(ValueError, O.bodies.addToClump, self.s, self.cid, discretization=100000))
        # the clump's members stay clump members: no attribute makes them standalone; a clump keeps its Clump shape
        with self.assertRaises(AttributeError):
            O.bodies[self.ids[0]].clumpId = -1
        self.assertIn('must stay a Clump', self.assertRefused(ValueError, setattr, O.bodies[self.cid], 'shape', Sphere(radius=1)))
        self.assertIsInstance(O.bodies[self.cid].shape, Clump)

    def testTemplates(self):
        self.assertRaises(ValueError, utils.clumpTemplate, [1], [(0, 0, 0)])      # minimum length = 2
        self.assertRaises(ValueError, utils.clumpTemplate, [1, 1], [(0, 0, 0)])   # the same length
        self.assertRaises(ValueError, utils.clumpTemplate, [1, -1], [(0, 0, 0), (1, 0, 0)])
        # (the documentation's example line writes [.5,.5] for the positions: numbers, not Vector3s, refused clearly)
        with self.assertRaises(TypeError) as cm:
            utils.clumpTemplate([1, 1], [.5, .5])
        self.assertIn('Vector3', str(cm.exception))
        t = utils.clumpTemplate(relRadii=[1, .5], relPositions=[(0, 0, 0), (1, 0, 0)])
        self.assertEqual((t.relRadii, t.relPositions), ([1., .5], [Vector3(0, 0, 0), Vector3(1, 0, 0)]))

    def testInsideClump(self):
        self.assertTrue(utils.insideClump((.2, 0, 0), self.cid))
        self.assertTrue(utils.insideClump((1.4, 0, 0), O.bodies[self.cid]))
        self.assertFalse(utils.insideClump((.5, .45, 0), self.cid))
        self.assertRaises(ValueError, utils.insideClump, (0, 0, 0), self.s)
        self.assertRaises(IndexError, utils.insideClump, (0, 0, 0), 50)


class TestContainerOperations(unittest.TestCase):
    def setUp(self):
        O.reset()

    def three(self, x=0):
        return O.bodies.appendClumped([utils.sphere((x, 0, 0), .5), utils.sphere((x + 1, 0, 0), .5), utils.sphere((x + 2, 0, 0), .5)])

    def testEraseClumpAloneOrWithMembers(self):
        cid, ids = self.three()
        O.bodies[cid].state.vel = (1, 0, 0)
        O.bodies[cid].state.angVel = (0, 0, 2)
        O.engines = [ForceResetter(), NewtonIntegrator(damping=0)]
        O.step()
        v = [Vector3(O.bodies[i].state.vel) for i in ids]
        self.assertTrue(O.bodies.erase(cid))
        self.assertIsNone(O.bodies[cid] if cid < len(O.bodies) else None)
        for i, vi in zip(ids, v):  # members become standalone, moving as they did
            self.assertTrue(O.bodies[i].isStandalone)
            self.assertEqual(O.bodies[i].state.vel, vi)
        self.assertFalse(O.bodies.erase(cid))
        cid, ids = O.bodies.clump(ids), ids
        self.assertTrue(O.bodies.erase(cid, True))
        self.assertEqual(len([b for b in O.bodies]), 0)

    def testEraseMemberUpdatesTheClump(self):
        # a member erased: the clump's mass is the others' (no overlap, sum: 1e-12 relative), its centroid theirs
        cid, ids = self.three()
        O.bodies.append(utils.sphere((1, 1, 0), .5))  # touching member ids[1]
        O.engines = engines()
        O.dt = 1e-5
        O.step()
        self.assertTrue(O.interactions.has(ids[1], 4))
        self.assertTrue(O.bodies.erase(ids[1]))
        self.assertFalse(O.interactions.has(ids[1], 4))
        c = O.bodies[cid]
        self.assertEqual(c.shape.ids, [ids[0], ids[2]])
        self.assertAlmostEqual(c.state.mass, 2 * sphereMass(.5), delta=1e-12 * c.state.mass)
        self.assertLess((c.state.pos - Vector3(1, 0, 0)).norm(), 1e-9)
        O.bodies.erase(ids[0]), O.bodies.erase(ids[2])  # the last member gone: the clump too
        self.assertTrue(cid >= len(O.bodies) or O.bodies[cid] is None)

    def testReleaseAndAdd(self):
        cid, ids = self.three()
        O.bodies.releaseFromClump(ids[2], cid)
        self.assertTrue(O.bodies[ids[2]].isStandalone)
        self.assertEqual(O.bodies[cid].shape.ids, ids[:2])
        self.assertAlmostEqual(O.bodies[cid].state.mass, 2 * sphereMass(.5), delta=1e-9)
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter('always')
            O.bodies.releaseFromClump(ids[1], cid)  # only two members: not released, a warning
        self.assertTrue(any('only 2 members' in str(x.message) for x in w))
        self.assertEqual(O.bodies[cid].shape.ids, ids[:2])
        O.bodies.addToClump(ids[2], cid)
        self.assertEqual(O.bodies[cid].shape.ids, ids)
        self.assertAlmostEqual(O.bodies[cid].state.mass, 3 * sphereMass(.5), delta=1e-9)
        # another clump given by itself or by a member: all its members join, it is deleted
        d, dids = self.three(10)
        e, eids = self.three(20)
        O.bodies.addToClump([d, eids[1]], cid)
        self.assertEqual(sorted(O.bodies[cid].shape.ids), sorted(ids + dids + eids))
        self.assertTrue(O.bodies[d] is None and (e >= len(O.bodies) or O.bodies[e] is None))
        self.assertAlmostEqual(O.bodies[cid].state.mass, 9 * sphereMass(.5), delta=1e-9)
        for i in ids + dids + eids:
            self.assertEqual(O.bodies[i].clumpId, cid)

    def testDeleteMemberAndBody(self):
        cid, ids = self.three()
        O.bodies.deleteClumpMember(O.bodies[cid], O.bodies[ids[0]])
        self.assertEqual(O.bodies[cid].shape.ids, ids[1:])
        O.bodies.deleteClumpBody(O.bodies[cid])
        self.assertTrue(O.bodies[ids[1]].isStandalone and O.bodies[ids[2]].isStandalone)

    def testClumpingTouchingSpheresRemovesTheirContacts(self):
        ids = O.bodies.append([utils.sphere((0, 0, 0), .5), utils.sphere((.9, 0, 0), .5)])
        O.engines = engines(gravity=(0, 0, 0))
        O.dt = 1e-5
        O.step()
        self.assertTrue(O.interactions.has(0, 1))
        O.bodies.clump(ids)
        self.assertFalse(O.interactions.has(0, 1))
        O.run(10, True)
        self.assertFalse(O.interactions.has(0, 1))
        O.bodies.erase(2)  # members standalone again: the collider finds them
        O.step()
        self.assertTrue(O.interactions.has(0, 1))

    def testReplaceByClumps(self):
        # 90 % of 20 standalone spheres replaced by dyads; each clump has its sphere's volume: Σ V_i - V_lens = 4/3πR³
        # (1e-12 relative), and with discretization 0 its mass ρV (pair overlaps subtracted, as documented; 1e-12),
        # its centroid the sphere's centre (a symmetric template)
        O.bodies.append(utils.wall((0, 0, -1), axis=2))
        spheres = O.bodies.append([utils.sphere((i, 0, 0), .3 + .01 * i) for i in range(20)])
        where = {i: (Vector3(O.bodies[i].state.pos), O.bodies[i].shape.radius) for i in spheres}
        t = utils.clumpTemplate([1, 1], [(-.5, 0, 0), (.5, 0, 0)])
        ret = O.bodies.replaceByClumps([t], [.9])
        self.assertEqual(len(ret), 18)
        self.assertEqual(len([i for i in spheres if i < len(O.bodies) and O.bodies[i] is not None]), 2)
        used = set()
        for cid, ids in ret:
            c = O.bodies[cid]
            self.assertTrue(c.isClump)
            self.assertEqual(len(ids), 2)
            r = O.bodies[ids[0]].shape.radius
            d = (O.bodies[ids[0]].state.pos - O.bodies[ids[1]].state.pos).norm()
            V = 2 * 4. / 3 * math.pi * r ** 3 - lens(r, r, d)
            # which sphere it replaced: the one at its centroid
            k = min(where, key=lambda i: (where[i][0] - c.state.pos).norm())
            self.assertNotIn(k, used)
            used.add(k)
            self.assertLess((where[k][0] - c.state.pos).norm(), 1e-12)
            R = where[k][1]
            self.assertAlmostEqual(V, 4. / 3 * math.pi * R ** 3, delta=1e-12 * V)
            self.assertAlmostEqual(c.state.mass, RHO * 4. / 3 * math.pi * R ** 3, delta=1e-12 * c.state.mass)
        # with a grid: the mass within the grid's error
        O.reset()
        O.bodies.append([utils.sphere((i, 0, 0), .3) for i in range(4)])
        for cid, ids in O.bodies.replaceByClumps([t], [1.], discretization=20):
            self.assertAlmostEqual(O.bodies[cid].state.mass, sphereMass(.3), delta=.03 * sphereMass(.3))

    def testGrowParticles(self):
        # growParticles: a clump grows about its centroid (members' radii and distances ×m), its mass ×m³ and
        # inertia ×m⁵ (the same as building it at that size: 1e-12 relative); a standalone sphere as before
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, 0), .3), utils.sphere((.7, .1, 0), .2), utils.sphere((.1, .6, .3), .15)])
        s = O.bodies.append(utils.sphere((5, 5, 5), .2))
        c0 = O.bodies[cid].state
        mass, inertia, pos = c0.mass, Vector3(c0.inertia), Vector3(c0.pos)
        utils.growParticles(2)
        c = O.bodies[cid]
        self.assertAlmostEqual(c.state.mass, 8 * mass, delta=1e-12 * mass)
        self.assertLess((c.state.inertia - 32 * inertia).norm(), 1e-12 * inertia.norm() * 32)
        self.assertEqual([O.bodies[i].shape.radius for i in ids], [.6, .4, .3])
        self.assertLess((O.bodies[ids[1]].state.pos - (pos + 2 * (Vector3(.7, .1, 0) - pos))).norm(), 1e-14)
        self.assertEqual(O.bodies[s].shape.radius, .4)
        O.reset()
        cid2, ids2 = O.bodies.appendClumped([utils.sphere((0, 0, 0), .6), utils.sphere((1.4, .2, 0), .4), utils.sphere((.2, 1.2, .6), .3)])
        self.assertAlmostEqual(O.bodies[cid2].state.mass, 8 * mass, delta=1e-12 * mass)
        for a, b in zip(sorted(O.bodies[cid2].state.inertia), sorted(32 * inertia)):
            self.assertAlmostEqual(a, b, delta=1e-12 * b)
        utils.growParticle(cid2, .5)
        self.assertAlmostEqual(O.bodies[cid2].state.mass, mass, delta=1e-12 * mass)
        self.assertRaises(ValueError, utils.growParticle, ids2[0], 2)

    def testUpdateClumpProperties(self):
        cid, ids = O.bodies.appendClumped([utils.sphere((0, 0, -.5), 1), utils.sphere((0, 0, .5), 1)])
        self.assertAlmostEqual(O.bodies[cid].state.mass, 2 * sphereMass(1), delta=1e-9)  # (the sum: overlap twice)
        O.bodies.updateClumpProperties(excludeList=[cid])
        self.assertAlmostEqual(O.bodies[cid].state.mass, 2 * sphereMass(1), delta=1e-9)
        O.bodies.updateClumpProperties(discretization=20)
        want = RHO * (2 * 4. / 3 * math.pi - lens(1, 1, 1))
        self.assertAlmostEqual(O.bodies[cid].state.mass, want, delta=.02 * want)


class TestPackingsAndFiles(unittest.TestCase):
    def setUp(self):
        O.reset()
        self.dir = tempfile.mkdtemp(prefix='yade-clumps-')

    def testClumpCloudToSimulation(self):
        # the documentation's makeClumpCloud example: 10 identical dyads, appended by toSimulation as clumps whose
        # members keep the template's shape (distance 1e-2, 1e-15)
        clp = pack.SpherePack([((0, 0, 0), 1e-2), ((1e-2, 0, 0), 1e-2)])
        sp = pack.SpherePack()
        self.assertEqual(sp.makeClumpCloud((0, 0, 0), (1, 1, 1), [clp], num=10, seed=42), 10)
        sp.toSimulation()
        clumps = [b for b in O.bodies if b.isClump]
        self.assertEqual(len(clumps), 10)
        self.assertEqual(len(O.bodies), 30)
        for c in clumps:
            m = [O.bodies[i] for i in c.shape.ids]
            self.assertEqual([b.clumpId for b in m], [c.id, c.id])
            self.assertAlmostEqual((m[0].state.pos - m[1].state.pos).norm(), 1e-2, delta=1e-15)
            self.assertLess((c.state.pos - (m[0].state.pos + m[1].state.pos) / 2).norm(), 1e-15)
        back = pack.SpherePack()
        back.fromSimulation()
        self.assertEqual(len(back.getClumps()[1]), 10)

    def testPeriodicClumpCloudKeepsClumpsTogether(self):
        # tutorial 06's cloud (its clump template, periodic): each clump's spheres at the template's offsets from
        # their mean centre (1e-15; none wrapped to the other side of the cell), the mean centre in the cell
        c1 = pack.SpherePack([((0, 0, 0), .03333), ((.03, 0, 0), .017), ((0, .03, 0), .017)])
        sp = pack.SpherePack()
        self.assertEqual(sp.makeClumpCloud((0, 0, 0), (2, 2, 2), [c1], periodic=True, num=500), 500)
        ref = [Vector3(0, 0, 0), Vector3(.03, 0, 0), Vector3(0, .03, 0)]
        mean = sum(ref, Vector3(0, 0, 0)) / 3
        for members in sp.getClumps()[1]:
            pts = [sp[i][0] for i in members]
            m = sum(pts, Vector3(0, 0, 0)) / 3
            self.assertTrue(all(0 <= m[k] < 2 for k in range(3)), m)
            for p, q in zip(pts, ref):
                self.assertLess(((p - m) - (q - mean)).norm(), 1e-15)

    def testTextClumpsRoundTrip(self):
        # export.textClumps, then ymport.textClumps into a new scene: the same members (positions, radii: all digits),
        # the same clumps (mass, centroid); standalone spheres not written. Returns (clumps, spheres) and the list of
        # (clumpId, [memberIds]).
        O.bodies.append(utils.sphere((5, 5, 5), .1))
        self.assertIsNotNone(O.bodies.appendClumped([utils.sphere((0, 0, 0), .1), utils.sphere((.15, 0, 0), .08)]))
        O.bodies.appendClumped([utils.sphere((1, 0, 0), .1), utils.sphere((1, .15, 0), .08), utils.sphere((1, 0, .15), .05)])
        before = sorted((tuple(b.state.pos), b.shape.radius) for b in O.bodies if b.isClumpMember)
        masses = sorted(b.state.mass for b in O.bodies if b.isClump)
        f = os.path.join(self.dir, 'c.txt')
        self.assertEqual(export.textClumps(f, comment='two clumps'), (2, 5))
        self.assertTrue(open(f).read().startswith('#format x_y_z_r_clumpId\n# two clumps\n'))
        O.reset()
        ret = ymport.textClumps(f)
        self.assertEqual([len(ids) for cid, ids in ret], [2, 3])
        self.assertEqual(sorted((tuple(b.state.pos), b.shape.radius) for b in O.bodies if b.isClumpMember), before)
        for got, want in zip(sorted(b.state.mass for b in O.bodies if b.isClump), masses):
            self.assertAlmostEqual(got, want, delta=1e-12 * want)
        # shift, scale and orientation; a 4-column file is one clump
        O.reset()
        g = os.path.join(self.dir, 'd.txt')
        with open(g, 'w') as out:
            out.write('# one clump\n0 0 0 1\n1 0 0 .5\n')
        (cid, ids), = ymport.textClumps(g, shift=(0, 0, 10), scale=2, orientation=Quaternion((0, 0, 1), math.pi / 2))
        self.assertLess((O.bodies[ids[1]].state.pos - Vector3(0, 2, 10)).norm(), 1e-15)
        self.assertEqual(O.bodies[ids[1]].shape.radius, 1.)
        # a bad line: nothing inserted
        with open(g, 'w') as out:
            out.write('0 0 0 1 0\n1 0 0 0.5 x\n')
        n = len(O.bodies)
        with self.assertRaises(ValueError) as cm:
            ymport.textClumps(g)
        self.assertIn(':2:', str(cm.exception))
        self.assertEqual(len(O.bodies), n)


class TestThreads(unittest.TestCase):
    def testNewtonOnSeveralThreadsMovesClumpsAlike(self):
        # more than 2000 bodies (NewtonIntegrator's threads share them out): 1, 2 and 3 threads move the clumps and
        # their members to the same bits (a body's motion does not depend on the thread that moves it), on the common
        # path and the general one (a group mask)
        def run(threads, mask):
            O.reset()
            O.bodies.append(utils.wall((0, 0, 0), axis=2))
            sp = pack.SpherePack()
            sp.makeClumpCloud((0, 0, .03), (2, 2, .6), [pack.SpherePack([((0, 0, 0), .02), ((.025, 0, 0), .015), ((0, .025, 0), .015)])],
                              num=700, seed=7)
            sp.toSimulation()
            self.assertGreater(len(O.bodies), 2000)
            O.engines = engines(damping=.2)
            O.engines[2].ompThreads = 1
            O.engines[-1].ompThreads = threads
            O.engines[-1].mask = mask
            O.dt = 1e-4
            O.run(400, True)
            return [tuple(b.state.pos) + tuple(b.state.vel) for b in O.bodies]
        for mask in (-1, 1):
            ref = run(1, mask)
            self.assertEqual(run(2, mask), ref)
            self.assertEqual(run(3, mask), ref)


hopper = os.path.join(getattr(__import__('yade.config').config, 'sourceDir', ''), 'examples', 'clumps', 'hopper.py')


@unittest.skipUnless(os.path.isfile(hopper), 'the examples are not next to this build')
class TestHopperExample(unittest.TestCase):
    def testRunsAndRestartsToTheBit(self):
        # examples/clumps/hopper.py with 60 clumps for 4000 steps: the script checks O.bodies' counts, ids and flags
        # at every stage (a PyRunner) and compares the run loaded from the middle with the straight one (to the bit)
        from yade.tests.test_cli import runYade
        rc, out, err = runYade(['-n', '-x', hopper, '60', '4000'], timeout=300)
        self.assertEqual(rc, 0, out + err)
        self.assertIn('hopper: 60 clumps', out)
        self.assertIn('ends the same to the bit', out)
        n = int(out.split('end: ')[1].split(' clumps of ')[0].split(', ')[-1])
        self.assertGreater(n, 0)  # (some have left the hopper)


class TestSaveLoad(unittest.TestCase):
    def scene(self):
        O.reset()
        O.bodies.append([utils.wall((0, 0, 0), axis=2), utils.wall((-.3, 0, 0), axis=0), utils.wall((.3, 0, 0), axis=0)])
        sp = pack.SpherePack()
        sp.makeClumpCloud((-.25, -.25, .02), (.25, .25, .5), [pack.SpherePack([((0, 0, 0), .03), ((.04, 0, 0), .025), ((0, .035, 0), .02)])],
                          num=40, seed=5)
        sp.toSimulation()
        O.engines = engines(damping=.4)
        O.dt = 1e-4

    def final(self):
        return [(b.id, b.clumpId) + tuple(b.state.pos) + tuple(b.state.vel) + tuple(b.state.angVel) + tuple(b.state.ori) for b in O.bodies]

    def testBitExactRestart(self):
        # N steps = N/2, save, load, N/2 (file and saveTmp), with the clumps in contact at the save
        self.scene()
        O.run(6000, True)
        # (in contact: with the floor, and clump with clump)
        self.assertGreater(O.interactions.countReal(), 8)
        self.assertTrue(any(I.id1 > 2 and O.bodies[I.id1].clumpId != O.bodies[I.id2].clumpId for I in O.interactions))
        f = os.path.join(tempfile.mkdtemp(prefix='yade-clumps-'), 's.yade.gz')
        O.save(f)
        O.saveTmp('clumps')
        O.run(1500, True)
        ref = self.final()
        O.load(f)
        self.assertEqual(O.iter, 6000)
        c = [b for b in O.bodies if b.isClump][0]
        self.assertEqual(list(c.shape.members.keys()), c.shape.ids)  # (ids is not saved: made again at loading)
        self.assertEqual(len(c.shape.ids), 3)
        O.run(1500, True)
        self.assertEqual(self.final(), ref)
        O.loadTmp('clumps')
        O.run(1500, True)
        self.assertEqual(self.final(), ref)

    def testErasedWhileRunning(self):
        # clumps erased from the prompt while the loop runs, each between two steps; the rest runs on
        self.scene()
        O.run()
        clumps = [b.id for b in O.bodies if b.isClump]
        for k, cid in enumerate(clumps[:10]):
            O.bodies.erase(cid, k % 2 == 0)
        O.pause()
        with O.hold():
            for b in O.bodies:
                if b.isClumpMember:
                    self.assertTrue(O.bodies[b.clumpId].isClump)
            self.assertEqual(len([b for b in O.bodies if b.isClump]), 30)
        O.run(100, True)


if __name__ == '__main__':
    unittest.main()
