"""HydroForceEngine (documentation §2.3.4 and the user's manual §4.5): the fluid's force on the particles against the
documented drag, lift and buoyancy formulas, the solid depth profiles against exact sphere-slice volumes, the 1D fluid
resolution against the laminar closed forms and the momentum balance, the fluctuation model's statistics."""
import math
import random
import unittest

from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import *  # noqa: F401,F403


def dragForce(U, v, r, rho, eta, phi=0., expo=3.1):
    """The documented drag: 1/2 Cd A rho |U-v| (U-v), Cd = (0.44 + 24/Re)(1-phi)^-expo, Re = |U-v| d rho/eta."""
    dv = Vector3(U) - Vector3(v)
    n = dv.norm()
    Re = n * 2 * r * rho / eta
    Cd = (0.44 + 24 / Re) * (1 - phi) ** -expo
    return dv * (.5 * Cd * math.pi * r * r * rho * n)


class TestFluidForce(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.dt = 1e-4

    def _engine(self, ids, U=.5, n=10, dz=.01, **kw):
        e = HydroForceEngine(ids=ids, nCell=n, deltaZ=dz, zRef=0., **kw)
        e.initialization()
        e.vxFluid = [U] * (n + 1)
        return e

    def _forceAfterStep(self, e):
        O.engines = [ForceResetter(), e]
        O.step()
        return [O.forces.f(i) for i in range(len(O.bodies))]

    def testDragAndBuoyancy(self):
        # a sphere in a uniform stream: the documented drag (1e-12 relative) plus the buoyancy -rho V g (steadyFlow=False)
        # or only its wall-normal part (steadyFlow=True); the particle's own velocity enters the relative velocity
        r = .002
        O.bodies.append([utils.sphere((0, 0, .05), r), utils.sphere((1, 0, .03), r)])
        O.bodies[1].state.vel = (.1, .02, -.03)
        V = 4 / 3. * math.pi * r ** 3
        for steady in (False, True):
            e = self._engine([0, 1], U=.5, gravity=(.3, 0, -9.81), steadyFlow=steady)
            F = self._forceAfterStep(e)
            for i in (0, 1):
                b = -1000 * V * (Vector3(0, 0, -9.81) if steady else Vector3(.3, 0, -9.81))
                want = dragForce((.5, 0, 0), O.bodies[i].state.vel, r, 1000, 1e-3) + b
                self.assertLess((F[i] - want).norm(), 1e-12 * want.norm(), (steady, i, F[i], want))

    def testHindrance(self):
        # Richardson-Zaki: the drag times (1-phi)^-expoRZ of the particle's cell (cell 5 here: 0.05..0.06)
        r = .002
        O.bodies.append(utils.sphere((0, 0, .055), r))
        e = self._engine([0], U=.3, gravity=(0, 0, 0), expoRZ=2.5)
        e.phiPart = [0] * 5 + [.4] + [0] * 4
        F = self._forceAfterStep(e)
        want = dragForce((.3, 0, 0), (0, 0, 0), r, 1000, 1e-3, phi=.4, expo=2.5)
        self.assertLess((F[0] - want).norm(), 1e-12 * want.norm())

    def testFluidVelocityInterpolated(self):
        # vxFluid at the nodes zRef + i deltaZ, linear in between: a particle at 0.0325 sees 3.25 of the profile u = 100 z
        O.bodies.append(utils.sphere((0, 0, .0325), .001))
        e = self._engine([0], gravity=(0, 0, 0))
        e.vxFluid = [100 * .01 * i for i in range(11)]
        F = self._forceAfterStep(e)
        want = dragForce((3.25, 0, 0), (0, 0, 0), .001, 1000, 1e-3)
        self.assertLess((F[0] - want).norm(), 1e-12 * want.norm())

    def testLift(self):
        # Wiberg's lift along z: 1/2 Cl A rho ((u(z+r) - v)² - (u(z-r) - v)²) with u = G z (1e-12 relative)
        r, G, v = .004, 50., .1
        O.bodies.append(utils.sphere((0, 0, .05), r))
        O.bodies[0].state.vel = (v, 0, 0)
        e = self._engine([0], gravity=(0, 0, 0), lift=True, Cl=.3)
        e.vxFluid = [G * .01 * i for i in range(11)]
        F = self._forceAfterStep(e)
        z = .05
        lift = .5 * .3 * math.pi * r * r * 1000 * ((G * (z + r) - v) ** 2 - (G * (z - r) - v) ** 2)
        want = dragForce((G * z, 0, 0), (v, 0, 0), r, 1000, 1e-3) + Vector3(0, 0, lift)
        self.assertLess((F[0] - want).norm(), 1e-12 * want.norm())

    def testOutsideFluidAndNonSpheres(self):
        # above the fluid (zRef + nCell deltaZ = 0.1) or below zRef: no fluid force; a facet of ids gets none
        O.bodies.append([utils.sphere((0, 0, .2), .01), utils.sphere((0, 0, -.05), .01), utils.facet([(0, 0, .05), (1, 0, .05), (0, 1, .05)])])
        F = self._forceAfterStep(self._engine([0, 1, 2]))
        for f in F:
            self.assertEqual(f, Vector3(0, 0, 0))

    def testLubrication(self):
        # two approaching spheres of ids, a gap delta apart: -6 pi eta R*² v_n / (delta + roughness) along the normal,
        # opposite on the two (1e-12 relative); outside the fluid, so that only lubrication acts
        r1, r2, gap = .01, .02, .001
        O.bodies.append([utils.sphere((0, 0, 1), r1), utils.sphere((r1 + r2 + gap, 0, 1), r2)])
        O.bodies[1].state.vel = (-.2, 0, 0)
        e = self._engine([0, 1], lubrication=True, roughnessPartScale=1e-4)
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=1.5)]), e]
        O.step()
        R = r1 * r2 / (r1 + r2)
        F = -6 * math.pi * 1e-3 * R * R * (-.2) / (gap + 1e-4)
        self.assertAlmostEqual(O.forces.f(1)[0], F, delta=1e-12 * abs(F))
        self.assertAlmostEqual(O.forces.f(0)[0], -F, delta=1e-12 * abs(F))

    def testBadInput(self):
        O.bodies.append(utils.sphere((0, 0, .05), .002))
        e = HydroForceEngine(ids=[0], nCell=10, deltaZ=.01)
        O.engines = [ForceResetter(), e]
        with self.assertRaises(ValueError) as cm:
            O.step()  # (vxFluid not set)
        self.assertIn('vxFluid', str(cm.exception))
        e.vxFluid = [0] * 11
        e.phiPart = [0] * 3
        with self.assertRaises(ValueError) as cm:
            O.step()
        self.assertIn('phiPart', str(cm.exception))
        with self.assertRaises(ValueError):
            HydroForceEngine(nCell=5).initialization()  # (no deltaZ)
        with self.assertRaises(IndexError):
            e.ids = [3]
            e.phiPart = []
            O.step()


class TestAverageProfile(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testSliceVolumes(self):
        # a sphere centred on the plane between cells 2 and 3 puts half its volume in each; one centred at 1/4 of cell 7
        # (r = dz/2: it spans 6.75..7.75) puts the cap of height dz/4 in cell 6: pi h² (3r - h)/3 (1e-12 relative)
        dz, r1, r2 = .01, .004, .005
        O.bodies.append([utils.sphere((0, 0, .03), r1), utils.sphere((0, 0, .0725), r2)])
        O.bodies[0].state.vel = (1, 2, 3)
        O.bodies[1].state.vel = (-1, 0, 0)
        e = HydroForceEngine(ids=[0, 1], nCell=10, deltaZ=dz, vCell=1e-4 * dz)
        e.averageProfile()
        V1, V2 = 4 / 3. * math.pi * r1 ** 3, 4 / 3. * math.pi * r2 ** 3
        h = r2 - .0025
        cap = math.pi * h * h * (3 * r2 - h) / 3
        for i, want in ((2, V1 / 2), (3, V1 / 2), (6, cap), (7, V2 - cap), (0, 0)):
            self.assertAlmostEqual(e.phiPart[i], want / e.vCell, delta=1e-12 * max(want, V1) / e.vCell)
        self.assertAlmostEqual(e.vxPart[2], 1, delta=1e-12)
        self.assertEqual(tuple(e.vPart[3]), (1, 2, 3))
        self.assertAlmostEqual(e.vxPart[6], -1, delta=1e-12)
        self.assertEqual(e.vxPart[0], 0)
        # point particles: the whole volume in the cell of the centre (the first sphere moved off the plane between
        # cells 2 and 3: exactly on it, the cell is a matter of rounding, 3 in double and 2 in long double)
        O.bodies[0].state.pos = (0, 0, .0345)
        e.pointParticleAverage = True
        e.averageProfile()
        self.assertAlmostEqual(e.phiPart[3], V1 / e.vCell, delta=1e-12 * V1 / e.vCell)
        self.assertEqual(e.phiPart[2], 0)
        self.assertAlmostEqual(e.phiPart[7], V2 / e.vCell, delta=1e-12 * V2 / e.vCell)

    def testDragProfileAndSizes(self):
        # averageDrag: the volume-weighted mean of the particles' drag; taufsi: the drag per unit volume over
        # rho (u_f - v_x); twoSize and the size classes split the same sums (1e-12 relative)
        rng = random.Random(3)
        dz, n = .01, 4
        for i in range(60):
            O.bodies.append(utils.sphere((rng.uniform(0, .1), rng.uniform(0, .1), rng.uniform(.0, .04)), rng.choice([.001, .002])))
        ids = [b.id for b in O.bodies]
        e = HydroForceEngine(ids=ids, nCell=n, deltaZ=dz, gravity=(0, 0, 0), twoSize=True, radiusPart1=.001, radiusPart2=.002, enableMultiClassAverage=True)
        e.initialization()
        self.assertGreater(e.vCell, 0)
        e.vxFluid = [.3] * (n + 1)
        e.averageProfile()
        self.assertEqual(list(e.radiusParts), [.001, .002])
        for i in range(n):
            self.assertAlmostEqual(e.phiPart1[i] + e.phiPart2[i], e.phiPart[i], delta=1e-12)
            self.assertAlmostEqual(e.multiPhiPart[i] + e.multiPhiPart[n + i], e.phiPart[i], delta=1e-12)
        # drag of a cell from the particles themselves
        num = den = dens = 0
        for b in O.bodies:
            r, z = b.shape.radius, b.state.pos[2]
            lo, hi = max(0., z - r), min(.01, z + r)
            if hi <= lo: continue
            w = math.pi * ((r * r * (hi - z) - (hi - z) ** 3 / 3) - (r * r * (lo - z) - (lo - z) ** 3 / 3))
            fx = dragForce((.3, 0, 0), (0, 0, 0), r, 1000, 1e-3, phi=e.phiPart[int(z / dz)] if z < .04 else 0)[0]
            num += w * fx
            den += w
            dens += w / (4 / 3. * math.pi * r ** 3) * fx / e.vCell
        # (the drag of this evaluation used the phiPart of the one before: none, so phi = 0)
        fx0 = [dragForce((.3, 0, 0), (0, 0, 0), b.shape.radius, 1000, 1e-3)[0] for b in O.bodies]
        self.assertGreater(min(fx0), 0)
        e.averageProfile()  # (now with phiPart from the first evaluation, as the reference computation above)
        self.assertAlmostEqual(e.averageDrag[0], num / den, delta=1e-10 * num / den)
        self.assertAlmostEqual(e.taufsi[0], dens / (1000 * .3), delta=1e-10 * dens / 300)

    def testTimeAverage(self):
        # nbAverageT = 2: the mean of the last two evaluations
        O.bodies.append(utils.sphere((0, 0, .005), .002))
        e = HydroForceEngine(ids=[0], nCell=2, deltaZ=.01, vCell=1e-6, nbAverageT=2)
        O.bodies[0].state.vel = (1, 0, 0)
        e.averageProfile()
        O.bodies[0].state.vel = (3, 0, 0)
        e.averageProfile()
        self.assertAlmostEqual(e.vxPart[0], 2, delta=1e-12)
        O.bodies[0].state.vel = (5, 0, 0)
        e.averageProfile()
        self.assertAlmostEqual(e.vxPart[0], 4, delta=1e-12)

    def testNeedsCellVolume(self):
        O.bodies.append(utils.sphere((0, 0, .005), .002))
        with self.assertRaises(ValueError) as cm:
            HydroForceEngine(ids=[0], nCell=2, deltaZ=.01).averageProfile()
        self.assertIn('vCell', str(cm.exception))


class TestFluidResolution(unittest.TestCase):
    def setUp(self):
        O.reset()

    def _laminar(self, iusl, uTop=0.):
        n, dz, gx, eta, rho = 20, .001, .5, 1e-2, 1000.
        e = HydroForceEngine(nCell=n, deltaZ=dz, gravity=(gx, 0, -9.81), viscoDyn=eta, densFluid=rho, iturbu=0, iusl=iusl, uTop=uTop)
        e.initialization()
        h = n * dz
        # diffusion time h² rho/eta = 40 s: run 15 of them, implicit steps of 0.5 s (the error decays as exp(-pi²/4 t eta/(rho h²)))
        e.fluidResolution(600., .5)
        return e, n, dz, gx, eta, rho, h

    def testFreeSurfaceFlow(self):
        # gravity-driven film, free surface (du/dz = 0 at h): u = rho g_x/eta (h z - z²/2), exact at the nodes of the
        # finite volumes for a quadratic (1e-9 relative, the rest of the transient)
        e, n, dz, gx, eta, rho, h = self._laminar(1)
        for i in range(n + 1):
            z = i * dz
            want = rho * gx / eta * (h * z - z * z / 2)
            self.assertAlmostEqual(e.vxFluid[i], want, delta=1e-9 * rho * gx / eta * h * h)

    def testCouettePoiseuille(self):
        # u = uTop at h (iusl=0): u = uTop z/h + rho g_x/(2 eta) z (h - z)
        e, n, dz, gx, eta, rho, h = self._laminar(0, uTop=.3)
        for i in range(n + 1):
            z = i * dz
            want = .3 * z / h + rho * gx / (2 * eta) * z * (h - z)
            self.assertAlmostEqual(e.vxFluid[i], want, delta=1e-9 * rho * gx / eta * h * h)

    def testTurbulentMomentumBalance(self):
        # turbulent (Prandtl's and the particle-damped mixing length): at steady state the viscous plus turbulent shear
        # stress at every cell balances the weight of the fluid above, rho g_x (h - z) (1e-6 relative); the Reynolds
        # stress is rho l² |du/dz| du/dz, consistent with turbulentViscosity
        for ilm in (0, 1, 2):
            n, dz, gx, eta, rho = 30, .002, .02, 1e-3, 1000.
            e = HydroForceEngine(nCell=n, deltaZ=dz, gravity=(gx, 0, -9.81), viscoDyn=eta, densFluid=rho, iturbu=1, ilm=ilm)
            e.initialization()
            if ilm == 2: e.phiPart = [.6] * 5 + [0] * (n - 5)  # (a bed at the bottom: no mixing there; no drag, taufsi = 0)
            e.fluidResolution(300., .05)
            h = n * dz
            for c in range(n):
                du = (e.vxFluid[c + 1] - e.vxFluid[c]) / dz
                eps = 1 - (e.phiPart[c] if ilm == 2 else 0)
                tau = eps * (eta + e.turbulentViscosity[c]) * du
                # (the weight above the face: eps at the nodes above, a half cell at the top)
                want = rho * gx * (h - (c + .5) * dz) if ilm != 2 else None
                if want is not None:
                    self.assertAlmostEqual(tau, want, delta=1e-6 * rho * gx * h, msg=(ilm, c))
                self.assertAlmostEqual(e.ReynoldStresses[c], e.turbulentViscosity[c] * du, delta=1e-9 * rho * gx * h)
            self.assertGreater(max(e.turbulentViscosity), 10 * eta)  # (turbulent indeed)
            self.assertGreater(e.vxFluid[-1], e.vxFluid[n // 2])

    def testDragCoupling(self):
        # particles at rest (vxPart 0) with a drag coefficient taufsi in the lower half: a laminar film over a porous bed,
        # checked by its momentum balance: the viscous stress at the top of the bed cell equals the weight above minus
        # nothing (no drag above), and the velocity in the bed is smaller than without the drag
        n, dz = 20, .001
        e = HydroForceEngine(nCell=n, deltaZ=dz, gravity=(.5, 0, -9.81), viscoDyn=1e-2, iturbu=0)
        e.initialization()
        e.taufsi = [20.] * 10 + [0.] * 10
        e.fluidResolution(600., .5)
        free = HydroForceEngine(nCell=n, deltaZ=dz, gravity=(.5, 0, -9.81), viscoDyn=1e-2, iturbu=0)
        free.initialization()
        free.fluidResolution(600., .5)
        self.assertLess(e.vxFluid[5], .5 * free.vxFluid[5])
        c = 12
        tau = 1e-2 * (e.vxFluid[c + 1] - e.vxFluid[c]) / dz
        self.assertAlmostEqual(tau, 1000 * .5 * (n - c - .5) * dz, delta=1e-6 * 1000 * .5 * n * dz)

    def testBadInput(self):
        e = HydroForceEngine(nCell=5, deltaZ=.01)
        for args, word in (((1., 0.), 'time step'), ((-1., .1), 'duration')):
            with self.assertRaises(ValueError) as cm:
                e.fluidResolution(*args)
            self.assertIn(word, str(cm.exception))
        e.ilm = 5
        with self.assertRaises(ValueError):
            e.fluidResolution(1., .1)
        e.ilm, e.fluidWallFriction = 2, True
        with self.assertRaises(RuntimeError):
            e.fluidResolution(1., .1)


class TestFluctuations(unittest.TestCase):
    def testStatistics(self):
        # many particles in one layer with Reynolds stress R: the fluctuations have <w'²> = <u'²> = |R|/rho and, correlated,
        # <u'w'> = -R/rho (uncorrelated: 0); 4 standard errors of the sample mean (N = 4000)
        O.reset()
        rng = random.Random(1)
        O.bodies.append([utils.sphere((rng.uniform(0, 1), rng.uniform(0, 1), .015), .001) for i in range(4000)])
        ids = [b.id for b in O.bodies]
        R = 2.
        for unc in (False, True):
            e = HydroForceEngine(ids=ids, nCell=3, deltaZ=.01, dtFluct=1e-3, unCorrelatedFluctuations=unc)
            e.initialization()
            e.ReynoldStresses = [0, R, 0]
            e.turbulentViscosity = [0, .01, 0]
            e.turbulentFluctuation()
            s2 = R / 1000.
            uw = sum(e.vFluctX[i] * e.vFluctZ[i] for i in ids) / len(ids)
            ww = sum(e.vFluctZ[i] ** 2 for i in ids) / len(ids)
            uu = sum(e.vFluctX[i] ** 2 for i in ids) / len(ids)
            se = 4 * s2 * math.sqrt(2. / len(ids))
            self.assertAlmostEqual(ww, s2, delta=se)
            self.assertAlmostEqual(uu, s2, delta=se)
            self.assertAlmostEqual(uw, 0 if unc else -s2, delta=se)
            # they live one turnover time eta_t/R = 5 ms, i.e. five calls of dtFluct
            self.assertAlmostEqual(e.fluctTime[0], .01 / R, delta=1e-15)
            x0 = list(e.vFluctX)
            for k in range(4):
                e.turbulentFluctuation()
            self.assertEqual(list(e.vFluctX), x0)
            e.turbulentFluctuation()
            self.assertNotEqual(list(e.vFluctX), x0)

    def testBelowBedNone(self):
        O.reset()
        O.bodies.append(utils.sphere((0, 0, .015), .001))
        e = HydroForceEngine(ids=[0], nCell=3, deltaZ=.01, dtFluct=1e-3, bedElevation=.02)
        e.initialization()
        e.ReynoldStresses = [1, 1, 1]
        e.turbulentFluctuation()
        self.assertEqual((e.vFluctX[0], e.vFluctZ[0]), (0, 0))


if __name__ == '__main__':
    unittest.main()
