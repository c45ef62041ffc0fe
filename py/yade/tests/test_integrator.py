"""RungeKuttaCashKarp54Integrator and its slaves (documentation §2.3.3) against free fall and a harmonic oscillator,
within its tolerances; the contact loop's callbacks (§2.3.12, SumIntrForcesCb)."""
import math
import unittest

from yade import O, utils
from yade.wrapper import *  # noqa: F401,F403


def contactSlaves():
    return [ForceResetter(), GeneralIntegratorInsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
            InteractionLoop([Ig2_Wall_Sphere_ScGeom(), Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
            GravityEngine(gravity=(0, 0, -9.81), warnOnce=False)]


class TestRungeKutta(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testFreeFall(self):
        # x(t) = x0 + v0 t + g t²/2: a fifth-order method is exact for it, so only rounding remains (1e-12 m over 1 s);
        # the substeps grow from stepsize until one covers O.dt (fewer than 2 per step on average)
        O.bodies.append(utils.sphere((0, 0, 10), .1))
        O.bodies[0].state.vel = (1, 0, 2)
        integ = RungeKuttaCashKarp54Integrator([ForceResetter(), GravityEngine(gravity=(0, 0, -9.81), warnOnce=False)])
        O.engines = [integ]
        O.dt = 1e-2
        O.run(100, True)
        t = O.time
        p, v = O.bodies[0].state.pos, O.bodies[0].state.vel
        self.assertAlmostEqual(p[2], 10 + 2 * t - 9.81 * t * t / 2, delta=1e-12)
        self.assertAlmostEqual(p[0], t, delta=1e-12)
        self.assertAlmostEqual(v[2], 2 - 9.81 * t, delta=1e-12)
        self.assertLess(integ.integrationsteps, 200)
        self.assertAlmostEqual(integ.maxVelocitySq, v.squaredNorm(), delta=1e-12)

    def _oscillator(self, absErr, relErr, periods=3):
        # a sphere on a wall under gravity, released from 1.5 times its equilibrium overlap: while it stays in contact the
        # normal force kn u is linear, so u(t) = u_eq + (u0 - u_eq) cos(w t), w = sqrt(kn/m) (no tangential motion)
        mat = O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000))
        r, kn = .1, 1e7 * .1  # (Ip2_FrictMat_FrictMat_FrictPhys: kn = E r for a sphere against a wall)
        s = utils.sphere((0, 0, r), r, material=mat)
        m = s.state.mass
        ueq = m * 9.81 / kn
        u0 = 1.5 * ueq
        s.state.pos = (0, 0, r - u0)
        O.bodies.append([utils.wall(0, axis=2, material=mat), s])
        integ = RungeKuttaCashKarp54Integrator(contactSlaves(), abs_err=absErr, rel_err=relErr)
        O.engines = [integ]
        w = math.sqrt(kn / m)
        O.dt = 2 * math.pi / w / 5  # (larger than the substeps the tolerances allow: they decide)
        err = 0
        for k in range(5 * periods):
            O.step()
            if k == 0: self.assertEqual(O.interactions[0, 1].phys.kn, kn)
            u = r - O.bodies[1].state.pos[2]
            err = max(err, abs(u - (ueq + (u0 - ueq) * math.cos(w * O.time))))
        return err, integ.integrationsteps, ueq

    def testHarmonicOscillatorWithinTolerance(self):
        # every accepted substep keeps its local error below abs_err + rel_err (|x| + h |x'|) per component; the
        # oscillation neither grows nor decays the errors, so the global error stays below their sum over the substeps
        # (|x| <= 0.1 m, h |x'| small): the bound, checked for two tolerances; the tighter one takes more substeps
        for absErr, relErr in ((1e-10, 1e-8), (1e-13, 1e-11)):
            O.reset()
            err, steps, ueq = self._oscillator(absErr, relErr)
            bound = steps * (absErr + relErr * .11)
            self.assertLess(err, bound, (absErr, relErr, err, steps))
            if absErr == 1e-10: loose = (err, steps)
        self.assertGreater(steps, loose[1])
        self.assertLess(err, 1e-6 * ueq)

    def testSlaves(self):
        a, b, c = ForceResetter(), GravityEngine(warnOnce=False), PyRunner(command='pass')
        integ = RungeKuttaCashKarp54Integrator([a, [b, c]])
        self.assertEqual(integ.slaves, [[a], [b, c]])
        integ.slaves = [c]
        self.assertEqual(integ.slaves, [[c]])
        self.assertEqual(RungeKuttaCashKarp54Integrator(slaves=[a, b]).slaves, [[a], [b]])
        with self.assertRaises(TypeError):
            integ.slaves = [1]
        with self.assertRaises(TypeError):
            RungeKuttaCashKarp54Integrator([a], [b])

    def testSavedAndLoaded(self):
        # the slaves are saved with the integrator; a run after loading equals the run without (to the bit)
        O.bodies.append(utils.sphere((0, 0, 10), .1))
        O.engines = [RungeKuttaCashKarp54Integrator([ForceResetter(), GravityEngine(gravity=(0, 0, -9.81), warnOnce=False)], label='rk')]
        O.dt = 1e-2
        O.saveTmp('rk')
        O.run(10, True)
        p = O.bodies[0].state.pos
        O.loadTmp('rk')
        self.assertEqual([type(e[0]).__name__ for e in O.engines[0].slaves], ['ForceResetter', 'GravityEngine'])
        O.run(10, True)
        self.assertEqual(O.bodies[0].state.pos, p)

    def testBadInput(self):
        O.bodies.append(utils.sphere((0, 0, 10), .1))
        integ = RungeKuttaCashKarp54Integrator([ForceResetter()], abs_err=0, rel_err=0)
        O.engines = [integ]
        with self.assertRaises(ValueError):
            O.step()
        integ.abs_err = -1
        with self.assertRaises(ValueError) as cm:
            O.step()
        self.assertIn('abs_err', str(cm.exception))
        # a force that is not finite: the substep shrinks and the integrator gives up with a clear error, the state is
        # the last accepted one (finite)
        integ.abs_err = 1e-6
        integ.slaves = [ForceResetter(), ForceEngine(ids=[0], force=(float('nan'), 0, 0))]
        with self.assertRaises(RuntimeError) as cm:
            O.step()
        self.assertIn('substep', str(cm.exception))
        self.assertTrue(all(math.isfinite(x) for x in O.bodies[0].state.pos))


class TestCallbacks(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testSumIntrForces(self):
        # the callback sums |Fn + Fs| over the real interactions of each step: as summed from Python (1e-12 relative);
        # the 4th positional argument of InteractionLoop is the list of callbacks
        O.bodies.append([utils.sphere((0, 0, 0), 1, fixed=True), utils.sphere((0, 0, 1.9), 1), utils.sphere((0, 1.95, .1), 1), utils.sphere((5, 5, 5), 1)])
        cb = SumIntrForcesCb()
        loop = InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()], [cb])
        self.assertEqual(loop.callbacks, [cb])
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]), loop, NewtonIntegrator(gravity=(0, 0, -10))]
        O.dt = 1e-5
        for k in range(20):
            O.step()
            real = [i for i in O.interactions if i.isReal]
            want = sum((i.phys.normalForce + i.phys.shearForce).norm() for i in real)
            self.assertEqual(cb.numIntr, len(real))
            self.assertAlmostEqual(cb.force, want, delta=1e-12 * want)
        self.assertEqual(cb.numIntr, 2)
        with self.assertRaises(TypeError):
            loop.callbacks = [ForceResetter()]


if __name__ == '__main__':
    unittest.main()
