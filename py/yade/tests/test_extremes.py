"""Tests at the extremes (issue 20, point 6), each against a closed form: radii from 1e-6 m to 1e3 m, a stiffness
ratio of 1e6 between two materials, a polydispersity of 100, the time step at 0.95 of the critical one (and 1.05,
where the integrator must diverge). They run in every precision built (CI runs the suite in double and long double)."""
import math
import unittest

from yade import O, utils
from yade.wrapper import *  # noqa: F401,F403


def engines(ig2s=None, damping=0., gravity=(0, 0, 0)):
    return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
            InteractionLoop(ig2s or [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                            [Law2_ScGeom_FrictPhys_CundallStrack()]),
            NewtonIntegrator(damping=damping, gravity=gravity)]


def headOn(r, E1=1e9, E2=1e9, rho=2600., v0=1., dtFraction=.02):
    """Two spheres of radius r (Young's moduli E1, E2) meeting head-on at v0 each way, undamped and frictionless: the
    contact's steps, its time, the relative speed after, and the linear spring's closed forms: kn = 2 E1 r E2 r/(E1 r +
    E2 r) (Ip2_FrictMat_FrictMat_FrictPhys), contact time pi sqrt(m*/kn) with m* = m/2, relative speed 2 v0 given back."""
    O.reset()
    m1, m2 = FrictMat(young=E1, poisson=.3, density=rho, frictionAngle=0), FrictMat(young=E2, poisson=.3, density=rho, frictionAngle=0)
    O.materials.append([m1, m2])
    gap = 1e-3 * r
    O.bodies.append([utils.sphere((-r - gap, 0, 0), r, material=m1), utils.sphere((r + gap, 0, 0), r, material=m2)])
    O.bodies[0].state.vel, O.bodies[1].state.vel = (v0, 0, 0), (-v0, 0, 0)
    O.engines = engines()
    O.dt = dtFraction * utils.PWaveTimeStep()
    steps, started = 0, False
    for i in range(10 ** 6):
        O.step()
        I = O.interactions[0, 1] if O.interactions.has(0, 1) else None
        if I is not None and I.isReal and I.geom.penetrationDepth > 0:
            started, steps = True, steps + 1
        elif started:
            break
    mass = O.bodies[0].state.mass
    kn = 2 * E1 * r * E2 * r / (E1 * r + E2 * r)
    return steps, steps * O.dt, O.bodies[1].state.vel[0] - O.bodies[0].state.vel[0], math.pi * math.sqrt(mass / 2 / kn), 2 * v0


class TestExtremes(unittest.TestCase):
    def tearDown(self):
        O.reset()

    def testImpactAtExtremeRadii(self):
        # the same impact at r = 1e-6, 1 and 1e3 m, at 0.02 of the P-wave step: contact time within 1 % of
        # pi sqrt(m*/kn) (about 230 steps: one step is 0.44 %), the relative speed given back within 1e-3; and the
        # dimensionless motion is the same at every scale: the same number of steps (no absolute tolerance anywhere)
        counts = []
        for r in (1e-6, 1., 1e3):
            steps, t, vAfter, tc, vBefore = headOn(r)
            self.assertLess(abs(t / tc - 1), .01, (r, t, tc))
            self.assertLess(abs(vAfter / vBefore - 1), 1e-3, (r, vAfter, vBefore))
            counts.append(steps)
        self.assertEqual(len(set(counts)), 1, counts)

    def testStiffnessRatioOfAMillion(self):
        # E1/E2 = 1e6: kn = 2 E2 r E1/(E1 + E2), the soft material's; the time step follows the stiff one (0.1 of its
        # P-wave step: the contact then lasts about 32,000 steps), contact time within 0.1 %, speed back within 1e-3
        steps, t, vAfter, tc, vBefore = headOn(.01, E1=1e11, E2=1e5, dtFraction=.1)
        self.assertGreater(steps, 10000)
        self.assertLess(abs(t / tc - 1), 1e-3, (t, tc))
        self.assertLess(abs(vAfter / vBefore - 1), 1e-3, (vAfter, vBefore))

    def testPolydispersityOfAHundred(self):
        # a sphere of radius 1 (fixed) carrying 24 spheres of radius 0.01 around its equator and one on top, under
        # gravity along -z, damped to rest: the collider finds exactly the 25 pairs (big-small; the small ones do not
        # touch each other), and the top one rests at the static overlap m g / kn, kn = 2 E R r/(R + r)
        O.reset()
        E, R, r = 1e8, 1., .01
        O.materials.append(FrictMat(young=E, poisson=.3, density=2600, frictionAngle=.5))
        O.bodies.append(utils.sphere((0, 0, 0), R, fixed=True))
        for k in range(24):
            a = 2 * math.pi * k / 24
            O.bodies.append(utils.sphere(((R + r * .999) * math.cos(a), (R + r * .999) * math.sin(a), 0), r, fixed=True))
        top = O.bodies.append(utils.sphere((0, 0, R + r), r))
        O.engines = engines(damping=.3, gravity=(0, 0, -10))
        O.dt = .2 * utils.PWaveTimeStep()
        O.run(20000, True)
        pairs = sorted((i.id1, i.id2) for i in O.interactions if i.isReal)
        self.assertEqual(pairs, [(0, k) for k in range(1, 26)])
        m = O.bodies[top].state.mass
        kn = 2 * E * R * r / (R + r)
        overlap = O.interactions[0, top].geom.penetrationDepth
        # (at rest: the damped oscillation has decayed far below 1e-4 of the overlap)
        self.assertLess(abs(overlap / (m * 10 / kn) - 1), 1e-4, (overlap, m * 10 / kn))
        self.assertLess(abs(O.bodies[top].state.pos[0]) + abs(O.bodies[top].state.pos[1]), 1e-12)

    def oscillate(self, fraction, steps):
        """A sphere pressed onto a wall by gravity, started 10 % of the static overlap below its rest position, at
        rest, undamped, with dt = fraction * 2/w (w = sqrt(kn/m), the leap-frog's stability limit 2/w): the largest
        departure from the static overlap over the run, relative to the initial departure (inf when the contact
        broke)."""
        O.reset()
        r, g = .1, 10.
        O.bodies.append(utils.wall((0, 0, 0), axis=2))
        s = O.bodies.append(utils.sphere((0, 0, r), r))
        O.engines = engines(ig2s=[Ig2_Wall_Sphere_ScGeom()], gravity=(0, 0, -g))
        O.dt = 1e-9
        O.step()  # (the contact and its stiffness)
        kn, m = O.interactions[0, s].phys.kn, O.bodies[s].state.mass
        static = m * g / kn
        O.bodies[s].state.pos = (0, 0, r - 1.1 * static)
        O.bodies[s].state.vel = (0, 0, 0)
        O.dt = fraction * 2 / math.sqrt(kn / m)
        worst = 0
        for i in range(steps):
            O.step()
            if not (O.interactions.has(0, s) and O.interactions[0, s].isReal):
                return float('inf')
            worst = max(worst, abs(O.interactions[0, s].geom.penetrationDepth - static) / (.1 * static))
            if not math.isfinite(worst) or worst > 1e6:
                return float('inf')
        return worst

    def testTimeStepAtTheCriticalOne(self):
        # at 0.95 of 2/w the leap-frog is stable: the discrete oscillation x_n = A cos(n theta + phi), cos theta =
        # 1 - (w dt)^2/2, has an amplitude of at most x0/sqrt(1 - (w dt/2)^2) = 3.2 x0 (x0 the initial departure, at
        # rest): bounded over 5000 steps; at 1.05 it grows without bound (the contact breaks within 500 steps)
        stable = self.oscillate(.95, 5000)
        self.assertLess(stable, 1.01 / math.sqrt(1 - .95 ** 2))
        self.assertGreater(stable, 1.5)  # (the amplification is there)
        self.assertEqual(self.oscillate(1.05, 500), float('inf'))
