"""The periodic cell (Cell, O.periodic, O.cell) and the motion of bodies in a deforming cell (Cell.velGrad deferred
through nextVelGrad, NewtonIntegrator's homothetic correction for each homoDeform, the fluctuating velocity): against
the class reference's formulas and the closed forms they give."""
import math
import os
import pickle
import tempfile
import unittest

from yade import O, utils
from yade.minieigenHP import Matrix3, Vector3, Vector3i
from yade.wrapper import *  # noqa: F401,F403

# (tolerances: "exact" results of a few roundings are compared within 1e-12 relative, closed forms of many steps within
# 1e-10 relative; both fail at once if a formula's term is missing, wrong in sign or in index)


def close(a, b, tol=1e-12):
    """Matrices or vectors (or numbers) equal within tol relative to the larger norm (at least 1)."""
    if isinstance(a, (int, float)):
        return abs(a - b) <= tol * max(1, abs(a), abs(b))
    return (a - b).norm() <= tol * max(1, a.norm(), b.norm())


def matPow(m, n):
    r = Matrix3.Identity
    for i in range(n):
        r = r * m
    return r


def freeSphere(pos=(.3, .4, .5), homoDeform=2, damping=0, box=(1, 1, 1)):
    """One sphere alone in a periodic cell (no contacts, no gravity): it moves only as the cell makes it."""
    O.reset()
    O.periodic = True
    O.cell.setBox(box)
    O.cell.homoDeform = homoDeform
    O.materials.append(FrictMat(young=1e7, poisson=.3, density=1000, frictionAngle=.5))
    O.bodies.append(utils.sphere(pos, .05))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator(damping=damping, label='newton')]
    O.dt = 1e-3
    return O.bodies[0]


L = Matrix3(.1, .2, 0, 0, -.1, .05, .03, 0, .02)  # (a velocity gradient with every kind of term: stretch, shear, spin)


class TestCellObject(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testPeriodicSwitch(self):
        # aperiodic by default; O.cell then raises; O.periodic=True makes the default cell; False removes it
        self.assertFalse(O.periodic)
        with self.assertRaisesRegex(RuntimeError, 'not periodic.*O.periodic=True'):
            O.cell
        O.periodic = True
        c = O.cell
        self.assertEqual((c.hSize, c.trsf, c.refHSize, c.prevHSize), (Matrix3.Identity,) * 4)
        self.assertEqual((c.velGrad, c.nextVelGrad, c.prevVelGrad), (Matrix3.Zero,) * 3)
        self.assertEqual((c.size, c.refSize, c.volume, c.homoDeform, c.velGradChanged), (Vector3(1, 1, 1), Vector3(1, 1, 1), 1, 2, False))
        c.setBox(2, 3, 4)
        O.periodic = True  # (already periodic: the same cell)
        self.assertEqual(O.cell.size, Vector3(2, 3, 4))
        O.periodic = False
        with self.assertRaises(RuntimeError):
            O.cell
        O.periodic = True  # (a new default cell)
        self.assertEqual(O.cell.size, Vector3(1, 1, 1))

    def testSetBoxHSizeTrsf(self):
        # setBox is a diagonal hSize; assigning hSize updates refHSize (refSize: its column norms); hSize0 = trsf^-1 hSize
        O.periodic = True
        c = O.cell
        c.setBox(2, 3, 4)
        self.assertEqual(c.hSize, Matrix3(2, 0, 0, 0, 3, 0, 0, 0, 4))
        self.assertEqual((c.size, c.refSize, c.volume, c.hSize0), (Vector3(2, 3, 4), Vector3(2, 3, 4), 24, c.hSize))
        c.setBox(Vector3(1, 2, 3))
        self.assertEqual(c.hSize, Matrix3(1, 0, 0, 0, 2, 0, 0, 0, 3))
        H = Matrix3(2, .5, 0, 0, 2, 0, .2, 0, 1)
        c.hSize = H
        self.assertEqual((c.refHSize, c.prevHSize), (H, H))
        self.assertTrue(close(c.refSize, Vector3(H.col(0).norm(), H.col(1).norm(), H.col(2).norm())))
        self.assertTrue(close(c.size, c.refSize))
        self.assertTrue(close(c.volume, H.determinant()))
        F = Matrix3(1, .3, 0, 0, 1.1, 0, 0, 0, .9)
        c.trsf = F
        self.assertEqual(c.hSize, H)  # ("It will have no effect on H")
        self.assertTrue(close(c.hSize0, F.inverse() * H))
        # shearTrsf: hSize with unit columns; unshearTrsf its inverse; shearPt/unshearPt apply them
        S = Matrix3(*[H[i, j] / c.size[j] for i in range(3) for j in range(3)])
        self.assertTrue(close(c.shearTrsf, S))
        self.assertTrue(close(c.unshearTrsf, S.inverse()))
        p = Vector3(.3, -.7, 2.1)
        self.assertTrue(close(c.shearPt(p), S * p) and close(c.unshearPt(c.shearPt(p)), p))
        # the deprecated refSize assignment is setBox
        c.refSize = Vector3(5, 6, 7)
        self.assertEqual(c.hSize, Matrix3(5, 0, 0, 0, 6, 0, 0, 0, 7))

    def testWrap(self):
        O.periodic = True
        c = O.cell
        c.setBox(2, 2, 2)
        self.assertEqual(c.wrapPt(Vector3(2.5, -.5, 7)), Vector3(.5, 1.5, 1))
        self.assertEqual(c.wrap(Vector3(2.5, -.5, 7)), Vector3(.5, 1.5, 1))
        # a sheared cell: wrap gives the image inside the cell (unsheared coordinates in [0, size)), which differs from
        # the point by hSize times integers
        c.hSize = Matrix3(2, 0, 1, 0, 2, 0, 0, 0, 2)
        for p in (Vector3(2.5, -.5, 7), Vector3(-3.1, 4.2, -.3)):
            w = c.wrap(p)
            u = c.unshearPt(w)
            for k in range(3):
                self.assertTrue(-1e-12 <= u[k] < c.size[k] + 1e-12)
            n = c.hSize.inverse() * (p - w)
            for k in range(3):
                self.assertAlmostEqual(n[k], round(n[k]), delta=1e-12)

    def testDeformationTensors(self):
        # simple shear F = I + g e1 (x) e2: the finite-strain tensors as defined, and the polar decomposition F = R U
        # in closed form: R the rotation about z by -atan(g/2), U = R^T F
        O.periodic = True
        c = O.cell
        g = .6
        F = Matrix3(1, g, 0, 0, 1, 0, 0, 0, 1)
        c.trsf = F
        I = Matrix3.Identity
        self.assertEqual(c.getDefGrad(), F)
        self.assertTrue(close(c.getSmallStrain(), .5 * (F + F.transpose()) - I))
        self.assertTrue(close(c.getLCauchyGreenDef(), F * F.transpose()))
        self.assertTrue(close(c.getRCauchyGreenDef(), F.transpose() * F))
        self.assertTrue(close(c.getLagrangianStrain(), .5 * (F.transpose() * F - I)))
        self.assertTrue(close(c.getEulerianAlmansiStrain(), .5 * (I - (F * F.transpose()).inverse())))
        k = 1 / math.sqrt(4 + g * g)
        R = Matrix3(2 * k, g * k, 0, -g * k, 2 * k, 0, 0, 0, 1)
        U = R.transpose() * F
        R2, U2 = c.getPolarDecOfDefGrad()
        self.assertTrue(close(R2, R) and close(U2, U) and close(R2 * U2, F))
        self.assertTrue(close(U2, U2.transpose()))
        self.assertTrue(close(c.getRotation(), R))
        self.assertTrue(close(c.getLeftStretch(), U))  # (the documentation's naming: U of F = RU)
        self.assertTrue(close(c.getRightStretch(), F * R.transpose()))  # (V = F R^T)
        self.assertTrue(close(c.getLagrangianStrain(), .5 * (U * U - I)))

    def testSpin(self):
        # the spin of the skew-symmetric part W of velGrad: W x = spin x x
        b = freeSphere()
        O.cell.velGrad = L
        O.step()  # (velGrad takes effect in NewtonIntegrator)
        W = .5 * (L - L.transpose())
        s = O.cell.getSpin()
        for x in (Vector3(1, 0, 0), Vector3(.2, -.5, .7)):
            self.assertTrue(close(W * x, s.cross(x)))

    def testDeferredVelGrad(self):
        # assigning velGrad goes to nextVelGrad (velGradChanged); a component of velGrad cannot be assigned (no error, no
        # effect), one of nextVelGrad can; NewtonIntegrator applies it (prevVelGrad: the previous one)
        b = freeSphere()
        c = O.cell
        c.velGrad = L
        self.assertEqual((c.velGrad, c.nextVelGrad, c.velGradChanged), (Matrix3.Zero, L, True))
        c.velGrad[0, 1] = 5
        self.assertEqual((c.velGrad, c.nextVelGrad), (Matrix3.Zero, L))
        c.nextVelGrad[2, 2] = .07
        L2 = Matrix3(L)
        L2[2, 2] = .07
        self.assertEqual(c.nextVelGrad, L2)
        m = c.nextVelGrad
        m[1, 0] += .01  # (in place, through the matrix read from the cell)
        L2[1, 0] += .01
        self.assertEqual(c.nextVelGrad, L2)
        O.step()
        self.assertEqual((c.velGrad, c.prevVelGrad, c.velGradChanged, O.engines[-1].prevVelGrad), (L2, Matrix3.Zero, False, L2))
        c.nextVelGrad = Matrix3.Zero  # (a whole assignment: the same effect as velGrad, deferred)
        self.assertEqual(c.velGrad, L2)
        O.step()
        self.assertEqual((c.velGrad, c.prevVelGrad), (Matrix3.Zero, L2))

    def testBadInputNothingChanged(self):
        O.periodic = True
        c = O.cell
        c.setBox(2, 2, 2)
        before = c.dict()
        for bad in (Matrix3(1, 0, 0, 0, 0, 0, 0, 0, 1), Matrix3(-1, 0, 0, 0, 1, 0, 0, 0, 1), Matrix3(float('nan'), 0, 0, 0, 1, 0, 0, 0, 1)):
            with self.assertRaisesRegex(ValueError, 'Cell.hSize'):
                c.hSize = bad
            with self.assertRaisesRegex(ValueError, 'Cell.trsf'):
                c.trsf = bad
        for args in ((0, 1, 1), (1, -1, 1), (Vector3(1, 1, float('inf')),)):
            with self.assertRaisesRegex(ValueError, 'setBox'):
                c.setBox(*args)
        with self.assertRaisesRegex(ValueError, 'homoDeform'):
            c.homoDeform = 3
        with self.assertRaisesRegex(ValueError, 'velGrad'):
            c.velGrad = Matrix3(float('nan'), 0, 0, 0, 0, 0, 0, 0, 0)
        with self.assertRaisesRegex(ValueError, 'nextVelGrad'):
            c.nextVelGrad[0, 0] = float('inf')
        with self.assertRaises(ValueError):
            Cell(hSize=Matrix3.Zero)
        self.assertEqual(c.dict(), before)
        self.assertEqual(c.size, Vector3(2, 2, 2))

    def testDegenerateDuringRun(self):
        # a velocity gradient that would turn the cell inside out in one step: RuntimeError, the step not done, the cell
        # as it was
        b = freeSphere()
        O.cell.velGrad = Matrix3(-2000, 0, 0, 0, 0, 0, 0, 0, 0)  # (I + L dt has a negative entry: -1)
        O.step()  # (applied by NewtonIntegrator: the cell moves from the next step on)
        before, it, pos = O.cell.dict(), O.iter, Vector3(b.state.pos)
        with self.assertRaisesRegex(RuntimeError, 'degenerate'):
            O.step()
        self.assertEqual((O.cell.dict(), O.iter, b.state.pos), (before, it, pos))

    def testSaveLoadPickle(self):
        O.periodic = True
        O.cell.hSize = Matrix3(2, .5, 0, 0, 2, 0, .2, 0, 1)
        O.cell.trsf = Matrix3(1, .1, 0, 0, 1, 0, 0, 0, 1)
        O.cell.velGrad = L
        O.cell.homoDeform = 1
        d = O.cell.dict()
        tmp = tempfile.mkdtemp()
        for f in ('a.yade', 'a.xml', 'a.yade.gz'):
            O.save(os.path.join(tmp, f))
            O.reset()
            O.load(os.path.join(tmp, f))
            self.assertTrue(O.periodic)
            self.assertEqual(O.cell.dict(), d)
            self.assertEqual(O.cell.hSize0, O.cell.trsf.inverse() * O.cell.hSize)
        c2 = pickle.loads(pickle.dumps(O.cell))
        self.assertEqual(c2.dict(), d)
        O.reset()
        O.save(os.path.join(tmp, 'b.yade'))
        O.load(os.path.join(tmp, 'b.yade'))
        self.assertFalse(O.periodic)


class TestMotionInDeformingCell(unittest.TestCase):
    def testHomoDeform2ClosedForm(self):
        # homoDeform=2 (Δv = Δ∇v x + ∇v v dt): a free sphere follows the mean field exactly, x_n = (I + L dt)^n x_0
        # and v = L x_(n-1); the cell, whose velGrad takes effect after the contact laws of the first step, integrates
        # F+ = (I + L dt) F from the second step on: trsf = hSize/hSize_0 = (I + L dt)^(n-1)
        b = freeSphere()
        x0 = Vector3(b.state.pos)
        O.cell.velGrad = L
        n = 200
        O.run(n, True)
        A = Matrix3.Identity + L * O.dt
        self.assertTrue(close(b.state.pos, matPow(A, n) * x0, 1e-10))
        self.assertTrue(close(b.state.vel, L * (matPow(A, n - 1) * x0), 1e-10))
        self.assertTrue(close(O.cell.trsf, matPow(A, n - 1), 1e-10))
        self.assertTrue(close(O.cell.hSize, matPow(A, n - 1), 1e-10))
        self.assertTrue(close(O.cell.prevHSize, matPow(A, n - 2), 1e-10))
        # utils.kineticEnergy counts its fluctuating velocity v - ∇v x0 (x0 = x - v dt, where its last motion started):
        # none, but for rounding
        v, x = b.state.vel, b.state.pos
        m = b.state.mass
        self.assertLess(utils.kineticEnergy(), 1e-24 * .5 * m * v.squaredNorm())
        d = Vector3(0, 0, .01)
        b.state.vel = v + d  # (a fluctuation d on top: v + d - L (x - (v + d) dt) = d + L d dt)
        self.assertTrue(close(utils.kineticEnergy(), .5 * m * (d + L * d * O.dt).squaredNorm(), 1e-9))

    def testHomoDeform1ClosedForm(self):
        # homoDeform=1: only Δv = Δ∇v x, when velGrad changes; the velocity stays L x_0, x_n = x_0 + n L x_0 dt
        b = freeSphere(homoDeform=1)
        x0 = Vector3(b.state.pos)
        O.cell.velGrad = L
        n = 200
        O.run(n, True)
        self.assertTrue(close(b.state.vel, L * x0))
        self.assertTrue(close(b.state.pos, x0 + n * O.dt * (L * x0), 1e-10))
        self.assertTrue(close(O.cell.trsf, matPow(Matrix3.Identity + L * O.dt, n - 1), 1e-10))

    def testHomoDeform0(self):
        # homoDeform=0: the bodies are not moved by the cell, which deforms all the same; their velocity is all
        # fluctuation
        b = freeSphere(homoDeform=0)
        x0 = Vector3(b.state.pos)
        b.state.vel = (.1, 0, 0)
        O.cell.velGrad = L
        O.run(50, True)
        self.assertEqual(b.state.vel, Vector3(.1, 0, 0))
        self.assertTrue(close(b.state.pos, x0 + 50 * O.dt * Vector3(.1, 0, 0)))
        self.assertTrue(close(O.cell.trsf, matPow(Matrix3.Identity + L * O.dt, 49), 1e-10))
        self.assertTrue(close(utils.kineticEnergy(), .5 * b.state.mass * .01))

    def testVelocityKickOnChange(self):
        # changing velGrad from L to L2 during a run changes the velocity by (L2 - L) x (+ the convective L v dt) in the
        # step NewtonIntegrator applies it, at the position where that step starts
        b = freeSphere()
        O.cell.velGrad = L
        O.run(10, True)
        L2 = Matrix3(0, .3, 0, -.1, 0, 0, 0, 0, -.2)
        O.cell.velGrad = L2
        x, v = Vector3(b.state.pos), Vector3(b.state.vel)
        O.step()
        self.assertTrue(close(b.state.vel, v + (L2 - L) * x + L * v * O.dt))
        self.assertTrue(close(b.state.pos, x + b.state.vel * O.dt))
        self.assertEqual(O.cell.prevVelGrad, L)

    def testSubStepping(self):
        # with O.subStepping the cell is integrated at subStep -1 (the prologue): the same state after the same steps
        states = []
        for sub in (False, True):
            b = freeSphere()
            O.cell.velGrad = L
            O.subStepping = sub
            while O.iter < 5:
                O.step()
            states.append((O.cell.dict(), tuple(b.state.pos), tuple(b.state.vel)))
        self.assertEqual(states[0], states[1])

    def testBlockedBodyKeepsItsVelocity(self):
        # a fixed body's velocity is imposed: the cell does not change it
        b = freeSphere()
        b.state.blockedDOFs = 'xyzXYZ'
        O.cell.velGrad = L
        O.run(5, True)
        self.assertEqual(b.state.vel, Vector3.Zero)

    def testDampingOnFluctuatingVelocity(self):
        # Cundall's damping sees the fluctuating velocity: a sphere moving with the mean field (v = L x0, here towards -x)
        # pushed by +F has a fluctuating velocity of zero, so its acceleration a is damped to a(1 - λ) (sgn(a (0 + a
        # dt/2)) = +1), not to a(1 + λ) as its total velocity -0.25 would give
        lam = .4
        b = freeSphere(pos=(.5, .5, .5), damping=lam)
        Lc = Matrix3(-.5, 0, 0, 0, 0, 0, 0, 0, 0)
        O.cell.velGrad = Lc
        O.step()
        F = 1e-3
        O.forces.setPermF(0, (F, 0, 0))
        x, v = Vector3(b.state.pos), Vector3(b.state.vel)
        self.assertTrue(close(v, Lc * (x - v * O.dt)))  # (the previous step's field)
        O.step()
        a = F / b.state.mass
        expected = v + O.dt * Vector3(a * (1 - lam), 0, 0) + Lc * v * O.dt
        self.assertTrue(close(b.state.vel, expected))

    def testNewtonCommonCaseInDeformingCell(self):
        # NewtonIntegrator's common-case code with the homothetic terms gives its general code's numbers to the bit
        # (mask=1 takes the general code for every body), energies included (one thread), for homoDeform 1 and 2, on 1 and 2
        # threads
        from yade import pack
        for homo in (1, 2):
            for threads in (1, 2):
                runs = []
                for mask in (-1, 1):
                    O.reset()
                    O.periodic = True
                    O.cell.homoDeform = homo
                    O.trackEnergy = True
                    O.materials.append(FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5))
                    sp = pack.SpherePack()
                    sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.03, rRelFuzz=.2, periodic=True, num=2500, seed=5)
                    O.bodies.append([utils.sphere(c, r * 1.2) for c, r in sp])
                    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                                 NewtonIntegrator(damping=.3, mask=mask, gravity=(0, 0, -1), ompThreads=threads)]
                    O.dt = .3 * utils.PWaveTimeStep()
                    O.cell.velGrad = L
                    O.run(30, True)
                    runs.append(([(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies], sorted(O.energy.items())))
                self.assertEqual(runs[0][0], runs[1][0], 'homoDeform %d, %d threads' % (homo, threads))
                if threads == 1:  # (on more threads the two codes sum the energies in different groups: chunks, threads)
                    self.assertEqual(runs[0][1], runs[1][1], 'homoDeform %d, %d threads' % (homo, threads))

    def testBitExactRestart(self):
        # a periodic run of 2N steps equals N steps, save, load, N steps, to the bit: a sheared, deforming cell, contacts
        # across its faces, velGrad changed half-way through each half
        tmp = tempfile.mkdtemp()

        def scene():
            from yade import pack
            O.reset()
            O.periodic = True
            O.cell.hSize = Matrix3(1, .2, 0, 0, 1, 0, 0, 0, 1)
            O.materials.append(FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.5))
            sp = pack.SpherePack()
            sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.1, rRelFuzz=.2, periodic=True, num=60, seed=3)
            for c, r in sp:
                O.bodies.append(utils.sphere(c, r * 1.25))
            O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                         InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                         NewtonIntegrator(damping=.2), PyRunner(iterPeriod=15, command='O.cell.velGrad=Matrix3(0,.5,0, 0,-.2*(O.iter%2),0, .1,0,0)')]
            O.dt = .3 * utils.PWaveTimeStep()
            O.cell.velGrad = Matrix3(-.1, 0, .3, 0, -.1, 0, 0, 0, -.1)

        def state():
            return ([(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel)) for b in O.bodies], O.cell.dict(),
                    sorted((i.id1, i.id2, tuple(i.cellDist), tuple(i.phys.normalForce)) for i in O.interactions))

        scene()
        O.run(40, True)
        crossing = sum(1 for i in O.interactions if i.cellDist != Vector3i(0, 0, 0))
        self.assertGreater(crossing, 10)
        O.run(40, True)
        ref = state()
        scene()
        O.run(40, True)
        f = os.path.join(tmp, 'half.yade')
        O.save(f)
        O.load(f)
        O.run(40, True)
        self.assertEqual(state(), ref)


if __name__ == '__main__':
    unittest.main()
