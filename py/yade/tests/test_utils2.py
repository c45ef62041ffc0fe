"""The measurement, manipulation and helper functions of yade.utils (§2.4.17), each on a small scene whose answer is
computed by hand from the documented definition; bad input raises a clear exception."""
import math
import os
import random
import tempfile
import threading
import unittest

import matplotlib
matplotlib.use('Agg')

from yade import O, utils
from yade.minieigenHP import Matrix3, Quaternion, Vector2, Vector3
from yade.wrapper import (Bo1_Box_Aabb, Box, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, FrictMat, Ig2_Box_Sphere_ScGeom,
                          Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack,
                          NewtonIntegrator, PyRunner)


def contactEngines():
    """Engines whose functors createInteraction uses (no step is run unless a test says so)."""
    return [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Box_Aabb()]),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                            [Law2_ScGeom_FrictPhys_CundallStrack()]),
            NewtonIntegrator()]


def matrix(rows, scale=1.):
    return Matrix3(*[scale * x for r in rows for x in r])


class Case(unittest.TestCase):
    def assertVec(self, a, b, tol=1e-12):
        self.assertEqual(len(a), len(b))
        for k in range(len(b)):
            self.assertAlmostEqual(a[k], b[k], delta=tol, msg='%r != %r (component %d)' % (a, b, k))

    def assertMat(self, a, b, tol=1e-12):
        for r in range(3):
            for c in range(3):
                self.assertAlmostEqual(a[r, c], b[r, c], delta=tol, msg='%r != %r at (%d,%d)' % (a, b, r, c))


class TestPureGeometry(Case):
    """Functions of coordinates only."""

    def testSpher2cartKnownValues(self):
        # x = r sinθ cosφ, y = r sinθ sinφ, z = r cosθ (θ from +z, φ from +x)
        self.assertVec(utils.spher2cart((1, 0, 0)), (0, 0, 1))
        self.assertVec(utils.spher2cart((2, math.pi / 2, math.pi / 2)), (0, 2, 0))
        self.assertVec(utils.spher2cart((2, math.pi / 3, math.pi / 4)), (math.sqrt(6) / 2, math.sqrt(6) / 2, 1))

    def testCart2spherKnownValuesAndRoundTrip(self):
        self.assertVec(utils.cart2spher((1, 1, math.sqrt(2))), (2, math.pi / 4, math.pi / 4))
        self.assertVec(utils.cart2spher((0, -3, 0)), (3, math.pi / 2, -math.pi / 2))
        self.assertVec(utils.cart2spher((0, 0, -1)), (1, math.pi, 0))
        self.assertVec(utils.cart2spher((0, 0, 0)), (0, 0, 0))
        for p in [(1, 2, 3), (-1, .5, -2), (-4, -1, .1), (0, 1e-3, 5)]:
            self.assertVec(utils.spher2cart(utils.cart2spher(p)), p, 1e-12)
        with self.assertRaises(TypeError):
            utils.cart2spher((1, 2))
        with self.assertRaises(TypeError):
            utils.spher2cart('abc')

    def testPtInAABB(self):
        self.assertTrue(utils.ptInAABB((0, 0, 0), (-1, -1, -1), (1, 1, 1)))
        self.assertTrue(utils.ptInAABB((1, -1, 0), (-1, -1, -1), (1, 1, 1)))
        self.assertFalse(utils.ptInAABB((0, 0, 1.01), (-1, -1, -1), (1, 1, 1)))
        self.assertFalse(utils.ptInAABB((-2, 0, 0), (-1, -1, -1), (1, 1, 1)))
        with self.assertRaises(TypeError):
            utils.ptInAABB(0, (-1, -1, -1), (1, 1, 1))

    def testPointInsidePolygon(self):
        # an L: the unit square's notch (1..2,1..2) of a 2×2 square is outside
        L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
        self.assertTrue(utils.pointInsidePolygon((.5, .5), L))
        self.assertTrue(utils.pointInsidePolygon((.5, 1.5), L))
        self.assertTrue(utils.pointInsidePolygon((1.5, .5), L))
        self.assertFalse(utils.pointInsidePolygon((1.5, 1.5), L))
        self.assertFalse(utils.pointInsidePolygon((3, .5), L))
        self.assertFalse(utils.pointInsidePolygon((-.1, .5), L))
        T = [(0, 0), (4, 0), (0, 4)]
        self.assertTrue(utils.pointInsidePolygon((1, 2.5), T))
        self.assertTrue(utils.pointInsidePolygon((3.4, .5), T))
        self.assertFalse(utils.pointInsidePolygon((2, 2.5), T))
        self.assertFalse(utils.pointInsidePolygon((3.6, .5), T))
        with self.assertRaises(ValueError):
            utils.pointInsidePolygon((0, 0), [(0, 0), (1, 1)])
        with self.assertRaises(TypeError):
            utils.pointInsidePolygon(5, L)

    def testAabbExtrema2dAndXMirror(self):
        lo, hi = utils.aabbExtrema2d([(1, 2), (-3, 5), (0, -1)])
        self.assertIsInstance(lo, Vector2)
        self.assertVec(lo, (-3, -1))
        self.assertVec(hi, (1, 5))
        with self.assertRaises(ValueError):
            utils.aabbExtrema2d([])
        # y changes sign, points come back in reverse order; a last point on the x axis is not doubled
        self.assertEqual(utils.xMirror([(0, 2), (1, 1), (3, 0)]), [(0, 2), (1, 1), (3, 0), (1, -1), (0, -2)])
        self.assertEqual(utils.xMirror([(0, 2), (1, 1)]), [(0, 2), (1, 1), (1, -1), (0, -2)])

    def testTetrahedron(self):
        unit = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
        self.assertAlmostEqual(utils.TetrahedronSignedVolume(unit), 1 / 6., delta=1e-15)
        swapped = [unit[0], unit[2], unit[1], unit[3]]
        self.assertAlmostEqual(utils.TetrahedronSignedVolume(swapped), -1 / 6., delta=1e-15)
        self.assertAlmostEqual(utils.TetrahedronVolume(swapped), 1 / 6., delta=1e-15)
        # ∫x² dV = ∫₀¹ x²(1−x)²/2 dx = 1/60, ∫xy dV = 1/120: Ixx = 2/60, Ixy = −1/120
        I = utils.TetrahedronInertiaTensor(unit)
        self.assertMat(I, matrix([[1 / 30., -1 / 120., -1 / 120.], [-1 / 120., 1 / 30., -1 / 120.], [-1 / 120., -1 / 120., 1 / 30.]]),
                       1e-15)
        self.assertMat(utils.TetrahedronInertiaTensor(swapped), I, 1e-15)
        # parallel axes to the centroid c=(¼,¼,¼): Ixx − V(|c|²−c²ₓ) = 1/30 − 1/48 = 1/80, Ixy + V cₓc_y = 1/480
        Ic = utils.TetrahedronCentralInertiaTensor(unit)
        self.assertMat(Ic, matrix([[1 / 80., 1 / 480., 1 / 480.], [1 / 480., 1 / 80., 1 / 480.], [1 / 480., 1 / 480., 1 / 80.]]), 1e-15)
        shifted = [Vector3(v) + Vector3(5, -2, 7) for v in unit]
        self.assertMat(utils.TetrahedronCentralInertiaTensor(shifted), Ic, 1e-13)
        with self.assertRaises(ValueError):
            utils.TetrahedronVolume(unit[:3])
        with self.assertRaises(TypeError):
            utils.TetrahedronVolume(5)

    def testRandomOrientationIsUniformUnit(self):
        random.seed(3)
        qs = [utils.randomOrientation() for _ in range(4000)]
        random.seed(3)
        self.assertEqual(utils.randomOrientation(), qs[0])
        for q in qs[:50]:
            self.assertAlmostEqual(q.norm(), 1, delta=1e-14)
        # uniform on the unit 3-sphere: each component squared averages ¼
        for comp in ('w', 'x', 'y', 'z'):
            mean = sum(getattr(q, comp) ** 2 for q in qs) / len(qs)
            self.assertAlmostEqual(mean, .25, delta=.02, msg=comp)

    def testFractionalBox(self):
        lo, hi = utils.fractionalBox(.5, ((0, 0, 0), (4, 2, 8)))
        self.assertVec(lo, (1, .5, 2))
        self.assertVec(hi, (3, 1.5, 6))


class TwoContacts(Case):
    """Spheres A (0,0,0) r=1, B (0,0,1.8) r=1, C (1.3,0,0) r=.5; interactions A–B (normal +z, overlap .2, contact point
    (0,0,.9)) and A–C (normal +x, overlap .2, contact point (.9,0,0)) with forces on the second body set by hand:
    A–B normal (0,0,3) shear (1,0,0), kn=3 ks=3; A–C normal (2,0,0) shear (0,−.5,0), kn=6 ks=0."""
    # the bounding box of the spheres: x −1…1.8, y −1…1, z −1…2.8
    V = 2.8 * 2 * 3.8

    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((0, 0, 1.8), 1), utils.sphere((1.3, 0, 0), .5)])
        O.engines = contactEngines()
        for (a, b), fn, fs, kn, ks in (((0, 1), (0, 0, 3), (1, 0, 0), 3, 3), ((0, 2), (2, 0, 0), (0, -.5, 0), 6, 0)):
            i = utils.createInteraction(a, b)
            i.phys.normalForce, i.phys.shearForce, i.phys.kn, i.phys.ks = fn, fs, kn, ks

    def testGeometryIsAsAssumed(self):
        i = O.interactions[0, 1]
        self.assertVec(i.geom.normal, (0, 0, 1))
        self.assertVec(i.geom.contactPoint, (0, 0, .9))
        self.assertVec(O.interactions[0, 2].geom.contactPoint, (.9, 0, 0))

    def testAabbExtremaAndDim(self):
        lo, hi = utils.aabbExtrema()
        self.assertVec(lo, (-1, -1, -1))
        self.assertVec(hi, (1.8, 1, 2.8))
        lo, hi = utils.aabbExtrema(centers=True)
        self.assertVec(lo, (0, 0, 0))
        self.assertVec(hi, (1.3, 0, 1.8))
        lo, hi = utils.aabbExtrema(cutoff=.25)
        self.assertVec(lo, (-1 + .7, -.5, -1 + .95))
        self.assertVec(hi, (1.8 - .7, .5, 2.8 - .95))
        self.assertVec(utils.aabbDim(), (2.8, 2, 3.8))
        with self.assertRaises(ValueError):
            utils.aabbExtrema(cutoff=1.5)
        # fractionalBox defaults to the spheres' box
        lo, hi = utils.fractionalBox(.5)
        self.assertVec(lo, (-.3, -.5, -.05))
        self.assertVec(hi, (1.1, .5, 1.85))
        self.assertAlmostEqual(utils.perpendicularArea(2), 2.8 * 2, delta=1e-12)
        self.assertAlmostEqual(utils.perpendicularArea(0), 2 * 3.8, delta=1e-12)
        self.assertAlmostEqual(utils.perpendicularArea(1, lambda b: b.id != 1), 2.8 * 2, delta=1e-12)

    def testAabbWalls(self):
        # thickness 1/10 of the x dimension (.28), outside the box, enlarged 1.5× in their plane
        walls = utils.aabbWalls()
        self.assertEqual(len(walls), 6)
        self.assertTrue(all(isinstance(w.shape, Box) for w in walls))
        self.assertVec(walls[0].state.pos, (-1.14, 0, .9))
        self.assertVec(walls[0].shape.extents, (.14, 1.5, 2.85))
        self.assertVec(walls[1].state.pos, (1.94, 0, .9))
        self.assertVec(walls[3].state.pos, (.4, 1.14, .9))
        self.assertVec(walls[3].shape.extents, (2.1, .14, 2.85))
        self.assertVec(walls[4].state.pos, (.4, 0, -1.14))
        self.assertVec(walls[5].shape.extents, (2.1, 1.5, .14))
        walls = utils.aabbWalls(((0, 0, 0), (1, 2, 3)), thickness=.2, oversizeFactor=1, fixed=True)
        self.assertVec(walls[2].state.pos, (.5, -.1, 1.5))
        self.assertVec(walls[2].shape.extents, (.5, .1, 1.5))
        self.assertFalse(walls[2].dynamic)

    def testGetStressIsLoveWeber(self):
        # σ = 1/V Σ f⊗(x₁−x₂): A–B f=(1,0,3), l=(0,0,−1.8); A–C f=(2,−.5,0), l=(−1.3,0,0)
        sV = [[-2.6, 0, -1.8], [.65, 0, 0], [0, 0, -5.4]]
        self.assertMat(utils.getStress(10), matrix(sV, .1))
        self.assertMat(utils.getStress(), matrix(sV, 1 / self.V))
        self.assertLess(utils.getStress().trace(), 0)  # compression is negative

    def testNormalShearStressTensors(self):
        # 2/V Σ R N n⊗n, 2/V Σ R n⊗Fs with R half the distance, compression negative
        N, T = utils.normalShearStressTensors()
        self.assertMat(N, matrix([[-2.6, 0, 0], [0, 0, 0], [0, 0, -5.4]], 1 / self.V))
        self.assertMat(T, matrix([[0, .65, 0], [0, 0, 0], [-1.8, 0, 0]], 1 / self.V))
        self.assertMat(sum(utils.normalShearStressTensors(), Matrix3.Zero), utils.getStress().transpose())
        Np, Tp = utils.normalShearStressTensors(compressionPositive=True)
        self.assertMat(Np, -N)
        self.assertMat(Tp, -T)
        # signed N: A–B −3, A–C −2; the default threshold is their mean −2.5; strong = more compressive
        strong, weak, T2 = utils.normalShearStressTensors(splitNormalTensor=True)
        self.assertMat(strong, matrix([[0, 0, 0], [0, 0, 0], [0, 0, -5.4]], 1 / self.V))
        self.assertMat(weak, matrix([[-2.6, 0, 0], [0, 0, 0], [0, 0, 0]], 1 / self.V))
        self.assertMat(T2, T)
        strong, weak, _ = utils.normalShearStressTensors(splitNormalTensor=True, thresholdForce=-10)
        self.assertMat(strong, Matrix3.Zero)
        self.assertMat(weak, N)
        strong, weak, _ = utils.normalShearStressTensors(compressionPositive=True, splitNormalTensor=True, thresholdForce=2.5)
        self.assertMat(strong, matrix([[0, 0, 0], [0, 0, 0], [0, 0, 5.4]], 1 / self.V))

    def testFabricTensor(self):
        (F,) = utils.fabricTensor()
        self.assertMat(F, matrix([[.5, 0, 0], [0, 0, 0], [0, 0, .5]]))
        strong, weak = utils.fabricTensor(splitTensor=True)
        self.assertMat(strong, matrix([[0, 0, 0], [0, 0, 0], [0, 0, 1]]))
        self.assertMat(weak, matrix([[1, 0, 0], [0, 0, 0], [0, 0, 0]]))
        strong, weak = utils.fabricTensor(splitTensor=True, thresholdForce=-1)
        self.assertMat(strong, F)
        self.assertMat(weak, Matrix3.Zero)
        # inner box (1−.6)·(2.8,2,3.8) around (.4,0,.9): x −.16….96, z .14…1.66: (0,0,.9) in, (.9,0,0) out
        (F,) = utils.fabricTensor(cutoff=.6)
        self.assertMat(F, matrix([[0, 0, 0], [0, 0, 0], [0, 0, 1]]))
        with self.assertRaises(ValueError):
            utils.fabricTensor(cutoff=-.1)

    def testBodyStressTensors(self):
        # σᵢⱼ = 1/V Σ (c−x)ᵢ fⱼ with the force on the body
        VA, VC = 4 / 3. * math.pi, 4 / 3. * math.pi * .125
        s = utils.bodyStressTensors()
        self.assertEqual(len(s), 3)
        self.assertMat(s[0], matrix([[-1.8, .45, 0], [0, 0, 0], [-.9, 0, -2.7]], 1 / VA))
        self.assertMat(s[1], matrix([[0, 0, 0], [0, 0, 0], [-.9, 0, -2.7]], 1 / VA))
        self.assertMat(s[2], matrix([[-.8, .2, 0], [0, 0, 0], [0, 0, 0]], 1 / VC))

    def testForcesOnPlane(self):
        # the force the negative side exerts on the positive side through the interactions crossing the plane
        self.assertVec(utils.forcesOnPlane((0, 0, .9), (0, 0, 1)), (1, 0, 3))
        self.assertVec(utils.forcesOnPlane((0, 0, .9), (0, 0, -5)), (-1, 0, -3))
        self.assertVec(utils.forcesOnPlane((1, 7, 7), (1, 0, 0)), (2, -.5, 0))
        self.assertVec(utils.forcesOnPlane((0, 0, 5), (0, 0, 1)), (0, 0, 0))
        self.assertVec(utils.forcesOnCoordPlane(1, 0), (2, -.5, 0))
        self.assertVec(utils.forcesOnCoordPlane(1, 2), (1, 0, 3))
        with self.assertRaises(ValueError):
            utils.forcesOnPlane((0, 0, 0), (0, 0, 0))
        with self.assertRaises(ValueError):
            utils.forcesOnCoordPlane(1, 3)

    def testTotalForceInVolume(self):
        f, k = utils.totalForceInVolume()
        self.assertVec(f, (3, .5, 3))
        self.assertAlmostEqual(k, ((3 + 6) / 3. + 6 / 3.) / 2, delta=1e-12)

    def testCountsAndContacts(self):
        self.assertEqual(utils.numIntrsOfEachBody(), [2, 1, 1])
        each = utils.intrsOfEachBody()
        self.assertEqual([sorted((i.id1, i.id2) for i in l) for l in each], [[(0, 1), (0, 2)], [(0, 1)], [(0, 2)]])
        self.assertEqual(sorted(utils.getBodyIdsContacts(0)), [1, 2])
        self.assertEqual(utils.getBodyIdsContacts(2), [0])
        self.assertEqual(utils.getBodyIdsContacts(), [1, 2])
        with self.assertRaises(IndexError):
            utils.getBodyIdsContacts(99)
        with self.assertRaises(TypeError):
            utils.getBodyIdsContacts('a')
        with self.assertRaises(TypeError):
            utils.getBodyIdsContacts(1.5)
        # Z = 2C/N = 4/3; skipFree: (2C−N₁)/(N−N₀−N₁) = (4−2)/(3−0−2)
        self.assertAlmostEqual(utils.avgNumInteractions(), 4 / 3., delta=1e-15)
        self.assertAlmostEqual(utils.avgNumInteractions(skipFree=True), 2., delta=1e-15)

    def testMaxOverlapRatio(self):
        # uN(r₁+r₂)/(2r₁r₂): A–B .2·2/2 = .2, A–C .2·1.5/1 = .3
        self.assertAlmostEqual(utils.maxOverlapRatio(), .3, delta=1e-12)

    def testPorosity(self):
        Vs = 4 / 3. * math.pi * (1 + 1 + .125)
        self.assertAlmostEqual(utils.porosity(), (self.V - Vs) / self.V, delta=1e-12)
        self.assertAlmostEqual(utils.porosity(20), (20 - Vs) / 20, delta=1e-12)
        with self.assertRaises(TypeError):
            utils.porosity('x')

    def testNegPosExtremeIds(self):
        # along z the lowest surface is A's bottom (−1), the highest B's top (2.8); C's bottom is at −.5
        self.assertEqual(utils.negPosExtremeIds(2, 1), ([0], [1]))
        # 2.2 r: C reaches 0−2.2·.5 = −1.1 ≤ −1
        self.assertEqual(utils.negPosExtremeIds(2, 2.2), ([0, 2], [1]))
        self.assertEqual(utils.negPosExtremeIds(0, 1), ([0, 1], [2]))
        with self.assertRaises(ValueError):
            utils.negPosExtremeIds(5, 1)

    def testSetContactFriction(self):
        m2 = FrictMat(frictionAngle=.2)
        O.bodies[2].mat = m2
        O.bodies[2].dynamic = False
        utils.setContactFriction(.4)
        self.assertEqual(O.bodies[0].mat.frictionAngle, .4)
        self.assertEqual(m2.frictionAngle, .2)
        self.assertAlmostEqual(O.interactions[0, 1].phys.tangensOfFrictionAngle, math.tan(.4), delta=1e-15)
        self.assertAlmostEqual(O.interactions[0, 2].phys.tangensOfFrictionAngle, math.tan(.2), delta=1e-15)


class TestBoxStress(Case):
    def testBodyStressOfABox(self):
        O.reset()
        O.bodies.append([utils.box((0, 0, 0), (1, 2, .5)), utils.sphere((0, 0, 1.4), 1)])
        O.engines = contactEngines()
        i = utils.createInteraction(0, 1)
        i.phys.normalForce, i.phys.shearForce = (0, 0, 4), (0, 0, 0)
        c = i.geom.contactPoint
        # the box's volume is 8·1·2·.5; its force −(0,0,4) at c
        self.assertMat(utils.bodyStressTensors()[0], matrix([[0, 0, -4 * c[0]], [0, 0, -4 * c[1]], [0, 0, -4 * c[2]]], 1 / 8.))
        self.assertGreater(c[2], 0)


class TestForcesOnBodies(Case):
    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((1, 0, 0), .5), utils.sphere((0, 2, 0), .5),
                         utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)]), utils.facet([(0, 0, 0), (0, 1, 0), (0, 0, 1)])])
        O.forces.addF(0, (1, 2, 3))
        O.forces.addF(1, (-4, 0, 1))
        O.forces.addT(1, (0, 0, 7))
        O.forces.addF(2, (1, 2, -3))
        O.forces.addF(3, (-5, 1, 1))

    def testSumForces(self):
        self.assertAlmostEqual(utils.sumForces([0, 1], (0, 0, 1)), 4, delta=1e-15)
        self.assertAlmostEqual(utils.sumForces([0, 1], (1, 1, 0)), -1, delta=1e-15)
        self.assertAlmostEqual(utils.sumForces([], (1, 0, 0)), 0, delta=1e-15)
        with self.assertRaises(IndexError):
            utils.sumForces([0, 99], (0, 0, 1))
        with self.assertRaises(TypeError):
            utils.sumForces(5, (0, 0, 1))
        O.bodies.erase(1)
        with self.assertRaises(IndexError):
            utils.sumForces([0, 1], (0, 0, 1))
        with self.assertRaises(TypeError):
            utils.sumForces([0], 'z')

    def testSumTorques(self):
        # axis z through (0,0,0): body 0 arm (1,0,0)×(1,2,3) → z 2; body 1 t=7 plus arm (0,2,0)×(−4,0,1) → z 8
        self.assertAlmostEqual(utils.sumTorques([0, 1], (0, 0, 1), (0, 0, 0)), 2 + 7 + 8, delta=1e-14)
        # axis z through (1,0,0): body 0 no arm; body 1 arm (−1,2,0)×(−4,0,1) → z 8
        self.assertAlmostEqual(utils.sumTorques([0, 1], (0, 0, 1), (1, 0, 0)), 0 + 7 + 8, delta=1e-14)
        # axis x through the origin: body 0 arm (1,0,0)×(1,2,3) = (0,−3,2) → 0; body 1 (0,2,0)×(−4,0,1) = (2,0,8) → 2
        self.assertAlmostEqual(utils.sumTorques([0, 1], (1, 0, 0), (0, 0, 0)), 2, delta=1e-14)

    def testSumFacetNormalForces(self):
        # facet 2 lies in z=0 (normal ±z): |−3|; facet 3 in x=0 (normal ±x): |−5|
        self.assertAlmostEqual(utils.sumFacetNormalForces([2, 3]), 8, delta=1e-12)
        self.assertAlmostEqual(utils.sumFacetNormalForces([2, 3], axis=1), 3, delta=1e-12)
        # a turned facet: its normal turns with the body's orientation
        O.bodies[2].state.ori = Quaternion((1, 0, 0), math.pi / 2)
        self.assertAlmostEqual(utils.sumFacetNormalForces([2]), 2, delta=1e-12)
        with self.assertRaises(TypeError):
            utils.sumFacetNormalForces([0])
        with self.assertRaises(ValueError):
            utils.sumFacetNormalForces([2], axis=3)


class TestSettingBodies(Case):
    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((1, 2, 3), 1), utils.sphere((5, 5, 5), .5, fixed=True), utils.wall(0, axis=2),
                         utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)])])

    def testSetters(self):
        utils.setBodyPosition(0, (7, 8, 9), 'xz')
        self.assertVec(O.bodies[0].state.pos, (7, 2, 9))
        utils.setBodyPosition(0, Vector3(0, 0, 0))
        self.assertVec(O.bodies[0].state.pos, (0, 0, 0))
        utils.setBodyVelocity(0, (1, 2, 3), axis='y')
        self.assertVec(O.bodies[0].state.vel, (0, 2, 0))
        utils.setBodyAngularVelocity(0, (4, 5, 6))
        self.assertVec(O.bodies[0].state.angVel, (4, 5, 6))
        q = Quaternion((0, 1, 0), .3)
        utils.setBodyOrientation(0, q)
        self.assertTrue(O.bodies[0].state.ori.isApprox(q))
        utils.setBodyColor(0, (.1, .2, .3))
        self.assertVec(O.bodies[0].shape.color, (.1, .2, .3))
        for bad, exc in ((99, IndexError), (-1, IndexError), ('0', TypeError), (0.5, TypeError)):
            with self.assertRaises(exc):
                utils.setBodyPosition(bad, (0, 0, 0))
        O.bodies.erase(1)
        with self.assertRaises(IndexError):
            utils.setBodyVelocity(1, (0, 0, 0))
        with self.assertRaises(ValueError):
            utils.setBodyPosition(0, (0, 0, 0), axis='xw')
        with self.assertRaises(TypeError):
            utils.setBodyPosition(0, 'abc')
        with self.assertRaises(TypeError):
            utils.setBodyOrientation(0, (1, 0, 0, 0))

    def testShiftBodiesAndSetRefSe3(self):
        O.bodies[0].state.vel = (1, 1, 1)
        utils.shiftBodies([0, 1], (1, -1, .5))
        self.assertVec(O.bodies[0].state.pos, (2, 1, 3.5))
        self.assertVec(O.bodies[1].state.pos, (6, 4, 5.5))
        self.assertVec(O.bodies[0].state.vel, (1, 1, 1))
        self.assertVec(O.bodies[0].state.refPos, (1, 2, 3))
        O.bodies[0].state.ori = Quaternion((0, 0, 1), 1)
        utils.setRefSe3()
        self.assertVec(O.bodies[0].state.refPos, (2, 1, 3.5))
        self.assertTrue(O.bodies[0].state.refOri.isApprox(Quaternion((0, 0, 1), 1)))
        with self.assertRaises(IndexError):
            utils.shiftBodies([7], (1, 0, 0))

    def testCoordsAndDisplacements(self):
        O.bodies[0].state.pos = (1.5, 2, 2)  # refPos (1,2,3)
        coords, disps = utils.coordsAndDisplacements(2)
        self.assertEqual(len(coords), 4)
        self.assertVec(coords[:2], (2, 5))
        self.assertVec(disps[:2], (-1, 0))
        coords, disps = utils.coordsAndDisplacements(0, ((.5, 0, 0), (2, 3, 3)))
        self.assertEqual((coords, disps), ([1.5], [.5]))
        with self.assertRaises(ValueError):
            utils.coordsAndDisplacements(0, ((0, 0, 0),))

    def testGrowParticles(self):
        m, I = O.bodies[0].state.mass, O.bodies[0].state.inertia[0]
        utils.growParticle(0, 2)
        self.assertEqual(O.bodies[0].shape.radius, 2)
        self.assertAlmostEqual(O.bodies[0].state.mass, 8 * m, delta=1e-9 * m)
        self.assertAlmostEqual(O.bodies[0].state.inertia[0], 32 * I, delta=1e-9 * I)
        utils.growParticle(0, .5, updateMass=False)
        self.assertEqual(O.bodies[0].shape.radius, 1)
        self.assertAlmostEqual(O.bodies[0].state.mass, 8 * m, delta=1e-9 * m)
        utils.growParticles(3)
        self.assertEqual(O.bodies[0].shape.radius, 3)
        self.assertEqual(O.bodies[1].shape.radius, .5)  # fixed
        utils.growParticles(2, dynamicOnly=False)
        self.assertEqual((O.bodies[0].shape.radius, O.bodies[1].shape.radius), (6, 1))
        with self.assertRaises(ValueError):
            utils.growParticle(0, -1)
        with self.assertRaises(TypeError):
            utils.growParticle(3, 2)
        with self.assertRaises(IndexError):
            utils.growParticle(9, 2)

    def testGrownSpheresTouch(self):
        # two fixed spheres 3 apart: grown by 2.5 they overlap by 2 and the next steps find the contact
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1, fixed=True), utils.sphere((3, 0, 0), 1, fixed=True)])
        O.engines = contactEngines()
        O.dt = 1e-5
        O.run(3, True)
        self.assertEqual(len(list(O.interactions)), 0)
        utils.growParticles(2.5, dynamicOnly=False)
        O.run(3, True)
        self.assertEqual(utils.numIntrsOfEachBody(), [1, 1])
        self.assertAlmostEqual(O.interactions[0, 1].geom.penetrationDepth, 2, delta=1e-12)

    def testWireHighlightAndColors(self):
        utils.wireAll()
        self.assertEqual([b.shape.wire for b in O.bodies], [True] * 4)
        utils.wireNone()
        self.assertEqual([b.shape.wire for b in O.bodies], [False] * 4)
        utils.wireNoSpheres()
        self.assertEqual([b.shape.wire for b in O.bodies], [False, False, True, True])
        for b in O.bodies:
            b.shape.highlight = True
        utils.highlightNone()
        self.assertEqual([b.shape.highlight for b in O.bodies], [False] * 4)
        for b in O.bodies:
            b.shape.color = (5, 5, 5)
        utils.randomizeColors(onlyDynamic=True)
        colors = [b.shape.color for b in O.bodies]
        self.assertTrue(all(0 <= c < 1 for c in colors[0]))
        self.assertEqual(colors[1:], [Vector3(5, 5, 5)] * 3)
        utils.randomizeColors()
        self.assertTrue(all(0 <= c < 1 for b in O.bodies for c in b.shape.color))

    def testSetNewVerticesOfFacet(self):
        f = O.bodies[3]
        vs = [Vector3(0, 0, 2), Vector3(3, 0, 2), Vector3(0, 4, 2)]
        utils.setNewVerticesOfFacet(f, *vs)
        # the 3-4-5 triangle: inscribed circle radius 1, centre (1,1)
        self.assertVec(f.state.pos, (1, 1, 2))
        for v, local in zip(vs, f.shape.vertices):
            self.assertVec(f.state.pos + f.state.ori * local, v, 1e-14)
        self.assertAlmostEqual(f.shape.area, 6, delta=1e-12)
        self.assertVec(utils.inscribedCircleCenter(*vs), (1, 1, 2))
        with self.assertRaises(TypeError):
            utils.setNewVerticesOfFacet(O.bodies[0], *vs)


class TestMomentumAndTimeSteps(Case):
    def setUp(self):
        O.reset()

    def testAngularMomentum(self):
        a = utils.sphere((0, 0, 0), 1)
        b = utils.sphere((0, 0, 1.8), 1)
        O.bodies.append([a, b])
        a.state.angVel = (0, 0, 2)
        b.state.vel = (1, 0, 0)
        m, I = b.state.mass, a.state.inertia[2]
        # (0,0,1.8)×(m,0,0) = (0,1.8m,0); A: Iω
        self.assertVec(utils.angularMomentum(), (0, 1.8 * m, 2 * I), 1e-9)
        self.assertVec(utils.angularMomentum((0, 0, 1.8)), (0, 0, 2 * I), 1e-9)
        # a box turned by 90° about z spinning about global x spins about its local y: L = (I_yy,0,0)
        O.reset()
        bx = utils.box((0, 0, 0), (1, 2, 3), orientation=Quaternion((0, 0, 1), math.pi / 2))
        O.bodies.append(bx)
        bx.state.angVel = (1, 0, 0)
        self.assertNotAlmostEqual(bx.state.inertia[0], bx.state.inertia[1])
        self.assertVec(utils.angularMomentum(), (bx.state.inertia[1], 0, 0), 1e-9)
        bx.dynamic = False
        bx.state.angVel = (1, 0, 0)
        self.assertVec(utils.angularMomentum(), (0, 0, 0))  # dynamic bodies only

    def testRayleighWaveTimeStep(self):
        self.assertEqual(utils.RayleighWaveTimeStep(), float('inf'))
        mat = FrictMat(young=1e7, poisson=.3, density=1000)
        O.bodies.append([utils.sphere((1, 0, 0), .1, material=mat), utils.sphere((0, 0, 0), .2, material=mat)])
        # r sqrt(ρ/G)/(.1631ν+.876605), G = E/2.6: .1·sqrt(2.6e-4)/.925535
        self.assertAlmostEqual(utils.RayleighWaveTimeStep(), .1 * math.sqrt(2.6e-4) / .925535, delta=1e-15)
        self.assertAlmostEqual(utils.RayleighWaveTimeStep(), 0.00174218, delta=1e-8)
        O.materials.append(FrictMat(young=0, density=1000, label='jelly'))
        O.bodies.append(utils.sphere((5, 0, 0), 1, material='jelly'))
        with self.assertRaisesRegex(ValueError, "'jelly'.*young=0"):
            utils.RayleighWaveTimeStep()


class TestPorosityAndDistributions(Case):
    def setUp(self):
        O.reset()

    def testVoxelPorosityCountsVoxelCentres(self):
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        # resolution 2: the 8 centres (±.5,±.5,±.5) are at √.75 < 1: all inside
        self.assertEqual(utils.voxelPorosity(2, (-1, -1, -1), (1, 1, 1)), 0.)
        # resolution 4: per octant, of the centres from {.25,.75}³ only (.25,.25,.25) and the 3 with one .75 are inside
        self.assertEqual(utils.voxelPorosity(4, (-1, -1, -1), (1, 1, 1)), .5)
        self.assertEqual(utils.voxelPorosity(4), .5)  # start == end: the spheres' box
        self.assertAlmostEqual(utils.voxelPorosity(60, (-1, -1, -1), (1, 1, 1)), 1 - math.pi / 6, delta=.01)
        self.assertAlmostEqual(utils.voxelPorosity(60, (-1, -1, -1), (3, 1, 1)), 1 - math.pi / 12, delta=.01)
        with self.assertRaises(ValueError):
            utils.voxelPorosity(0)
        with self.assertRaises(TypeError):
            utils.voxelPorosity(2.5)

    def testVoxelPorosityAgainstCountingEveryVoxel(self):
        spheres = [((.13, -.21, .37), .55), ((-.6, .52, -.4), .47)]  # off the grid, the second partly outside the box
        for c, r in spheres:
            O.bodies.append(utils.sphere(c, r))
        lo, hi, res = Vector3(-1, -1, -1), Vector3(1, 1, 1.5), 10
        h = (hi - lo) / res
        inside = 0
        for i in range(res):
            for j in range(res):
                for k in range(res):
                    p = Vector3(lo[0] + (i + .5) * h[0], lo[1] + (j + .5) * h[1], lo[2] + (k + .5) * h[2])
                    inside += any((p - Vector3(c)).norm() <= r for c, r in spheres)
        self.assertGreater(inside, 50)
        self.assertEqual(utils.voxelPorosity(res, lo, hi), 1 - inside / res ** 3)

    def testPsd(self):
        for r in (.5, .5, 1, 1.5):
            O.bodies.append(utils.sphere((10 * r, 0, 0), r))
        # diameters 1,1,2,3 in 2 bins [1,2),[2,3]
        sizes, proc, cum = utils.psd(bins=2, mass=False)
        self.assertVec(sizes, (1, 2, 3))
        self.assertVec(cum, (0, 2, 4))
        self.assertVec(proc, (0, .5, 1))
        sizes, proc, cum = utils.psd(bins=2)
        unit = O.bodies[0].state.mass  # mass ∝ d³: 1,1,8,27
        self.assertVec(cum, (0, 2 * unit, 37 * unit), 1e-9)
        self.assertVec(proc, (0, 2 / 37., 1))
        O.bodies[3].mask = 2
        O.bodies[0].mask = 3
        self.assertVec(utils.psd(bins=1, mass=False, mask=2)[0], (1, 3))
        self.assertIsNot(utils.psd(mask=1), False)  # diameters 1, 1, 2 (not #3)
        O.bodies[2].mask = 2
        self.assertIs(utils.psd(mask=1), False)  # only the two d=1 spheres: monodisperse

    def testHistograms(self):
        c = utils.sphere((0, 0, 0), 1)
        O.bodies.append(c)
        for deg in (30, 120, 135, -60):
            a = math.radians(deg)
            O.bodies.append(utils.sphere((1.9 * math.cos(a), 1.9 * math.sin(a), 0), 1))
        O.engines = contactEngines()
        for k in range(1, 5):
            utils.createInteraction(0, k)
        O.bodies[4].dynamic = False
        # angles about z from x: bins (−π,−π/2], (−π/2,0], (0,π/2], (π/2,π]
        centres, counts = utils.interactionAnglesHistogram(2, bins=4)
        self.assertVec(centres, (-3 * math.pi / 4, -math.pi / 4, math.pi / 4, 3 * math.pi / 4))
        self.assertEqual(counts, [0, 1, 1, 2])
        # about x the normals project to (n_y, n_z) = (sin a, 0): angle 0 for sin a > 0, π for sin a < 0
        # about x the normals project to (sin a, 0): angle 0 (three) and π (one), ends of the bins (−π/2,0], (π/2,π]
        self.assertEqual(utils.interactionAnglesHistogram(0, bins=4)[1], [0, 3, 0, 1])
        # projections of length .5, .866, .707, .866
        self.assertEqual(sum(utils.interactionAnglesHistogram(0, minProjLen=.9)[1]), 0)
        self.assertEqual(sum(utils.interactionAnglesHistogram(0, minProjLen=.8)[1]), 2)
        O.bodies[2].mask = 4
        self.assertEqual(sum(utils.interactionAnglesHistogram(2, mask=4, bins=4)[1]), 0)  # the centre has mask 1
        self.assertEqual(utils.interactionAnglesHistogram(2, mask=1, bins=4)[1], [0, 1, 1, 1])
        # only the neighbour at 30° has its centre in the box with the centre
        self.assertEqual(utils.interactionAnglesHistogram(2, aabb=((-.5, 0, -1), (2, 2, 1)), bins=4)[1], [0, 0, 1, 0])
        self.assertEqual(utils.bodyNumInteractionsHistogram(()), ([0, 1, 2, 3, 4], [0, 3, 0, 0, 1]))  # dynamic bodies
        self.assertEqual(utils.bodyNumInteractionsHistogram(((-.5, -.5, -.5), (.5, .5, .5))), ([0, 1, 2, 3, 4], [0, 0, 0, 0, 1]))
        self.assertAlmostEqual(utils.avgNumInteractions(), 8 / 5., delta=1e-15)
        fig = utils.plotDirections(noShow=True)
        self.assertEqual(len(fig.axes), 4)
        self.assertEqual([p.get_height() for p in fig.axes[2].patches], utils.interactionAnglesHistogram(2)[1])
        self.assertEqual(sum(p.get_height() for p in fig.axes[2].patches), 4)
        self.assertEqual(len(utils.plotDirections(noShow=True, numHist=False).axes), 3)
        self.assertIsNone(utils.plotDirections())
        fig = utils.plotNumInteractionsHistogram()
        self.assertEqual([p.get_height() for p in fig.axes[0].patches], [0, 3, 0, 0, 1])


class TestUniaxial(Case):
    def setUp(self):
        O.reset()
        # 4 layers of 4 spheres r=.5 along z; layer 2 has its centres on a square of side 1, the others of side 2
        for z in range(4):
            h = .5 if z == 2 else 1
            for x, y in ((-h, -h), (h, -h), (h, h), (-h, h)):
                O.bodies.append(utils.sphere((x, y, z), .5))

    def testApproxSectionArea(self):
        self.assertAlmostEqual(utils.approxSectionArea(0, 2), 4, delta=1e-12)
        self.assertAlmostEqual(utils.approxSectionArea(2.2, 2), 1, delta=1e-12)
        self.assertAlmostEqual(utils.approxSectionArea(9, 2), 0, delta=1e-12)

    def testUniaxialTestFeatures(self):
        # longest dimension z (4 against 3); 4 sections at z = 0, 1, 2, 3: areas 4, 4, 1, 4
        d = utils.uniaxialTestFeatures(areaSections=4)
        self.assertEqual(d['axis'], 2)
        self.assertAlmostEqual(d['area'], 1, delta=1e-12)
        self.assertEqual(sorted(d['negIds']), [0, 1, 2, 3])
        self.assertEqual(sorted(d['posIds']), [12, 13, 14, 15])
        d = utils.uniaxialTestFeatures(axis=0, areaSections=3)
        self.assertEqual(d['axis'], 0)
        with self.assertRaises(ValueError):
            utils.uniaxialTestFeatures(axis=4)

    def testUniaxialTestFeaturesFromFile(self):
        O.reset()
        with tempfile.TemporaryDirectory() as tmp:
            name = os.path.join(tmp, 'spheres.txt')
            with open(name, 'w') as f:
                f.write('# x y z r\n0 0 0 .5\n0 0 3 .5\n\n2 0 1.5 .5\n')
            d = utils.uniaxialTestFeatures(name, areaSections=2, color=(1, 0, 0))
        self.assertEqual(len(O.bodies), 3)
        self.assertEqual(O.bodies[2].shape.color, Vector3(1, 0, 0))
        self.assertEqual((d['axis'], d['negIds'], d['posIds']), (2, [0], [1]))


class TestEnginesAndProcess(Case):
    def setUp(self):
        O.reset()

    def testReplaceCollider(self):
        O.engines = contactEngines()
        new = InsertionSortCollider(label='newCollider')
        utils.replaceCollider(new)
        self.assertEqual(O.engines[1], new)
        self.assertEqual(len(O.engines), 4)
        with self.assertRaises(TypeError):
            utils.replaceCollider(NewtonIntegrator())
        O.engines = [NewtonIntegrator()]
        with self.assertRaises(RuntimeError):
            utils.replaceCollider(new)

    def testVmDataFollowsAllocations(self):
        before = utils.vmData()
        self.assertIsInstance(before, int)
        self.assertGreater(before, 0)
        block = bytearray(64 * 1024 * 1024)
        self.assertGreater(utils.vmData() - before, 60 * 1024)
        del block

    def testTrackPerfomance(self):
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        t = utils.trackPerfomance(.01)
        try:
            ev = threading.Event()
            for _ in range(3000):
                if len(t.samples) >= 2 or not t.is_alive():
                    break
                ev.wait(.01)
        finally:
            t.stop()
            t.join(10)
        self.assertFalse(t.is_alive())
        self.assertGreaterEqual(len(t.samples), 2)
        tm, it, speed, nIntrs, vm = t.samples[-1]
        self.assertEqual((it, nIntrs), (0, 0))
        self.assertGreater(vm, 0)
        self.assertEqual(len(t.figure.axes), 2)
        with self.assertRaises(ValueError):
            utils.trackPerfomance(0)


class TestNamesAndMissingFeatures(unittest.TestCase):
    def testEveryExportedNameExists(self):
        for name in utils.__all__:
            self.assertTrue(callable(getattr(utils, name, None)), name)

    def testTheCxxModuleNamesToo(self):
        from yade._utils import flipCell, getStress, porosity, unbalancedForce
        self.assertIs(getStress, utils.getStress)
        self.assertIs(porosity, utils.porosity)
        self.assertIs(flipCell, utils.flipCell)
        self.assertIs(unbalancedForce, utils.unbalancedForce)

    def testMissingFeaturesRaiseNamingTheFeature(self):
        cases = {'getDynamicStress': 'periodic cell', 'getTotalDynamicStress': 'periodic cell',
                 'distIniClump': 'LevelSet', 'polyhedron': 'polyhedra',
                 'tetra': 'Tetra', 'tetraPoly': 'polyhedra', 'levelSetBody': 'LevelSet', 'initMPI': 'MPI',
                 'getCapillaryStress': 'capillary',
                 'voidratio2D': '2D', 'makeVideo': 'video'}
        for name, feature in cases.items():
            with self.assertRaises(NotImplementedError) as cm:
                getattr(utils, name)()
            self.assertIn('utils.' + name, str(cm.exception))
            self.assertIn(feature, str(cm.exception))
            self.assertIn('not available in this version yet', str(cm.exception))


class TestViewWhileRunning(Case):
    """Measurements taken while the simulation runs in the background: each is one state between two steps, and
    ``O.hold()`` makes several of them one."""

    def testMeasuresWhileRunning(self):
        O.reset()
        # resting near its equilibrium overlap m g / kn = 4189·10/1e7: the contact stays
        O.bodies.append([utils.sphere((0, 0, 0), 1, fixed=True), utils.sphere((0, 0, 2 - .0042), 1)])
        O.engines = contactEngines()[:-1] + [NewtonIntegrator(damping=.4, gravity=(0, 0, -10))]
        O.dt = 1e-4
        O.run()
        try:
            start, n = O.iter, 0
            # measure until the loop has taken 20 steps meanwhile (each measure waits for the end of a step)
            while O.iter < start + 20:
                n += 1
                self.assertLess(n, 10 ** 6)
                with O.hold():
                    s, parts = utils.getStress(), utils.normalShearStressTensors()
                    self.assertTrue(O.running)
                self.assertMat(sum(parts, Matrix3.Zero), s.transpose(), 1e-9 * (1 + abs(s[2, 2])))
                self.assertLessEqual(s[2, 2], 0)
                self.assertEqual(len(utils.numIntrsOfEachBody()), 2)
        finally:
            O.pause()
            O.wait()
        self.assertLess(utils.getStress()[2, 2], 0)

    def testMeasuresFromAPyRunner(self):
        # inside the loop (its own thread) the functions' O.hold() must not wait for the loop itself
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1, fixed=True), utils.sphere((0, 0, 1.9), 1)])
        # (yade --test runs without the script's namespace: the command imports what it uses)
        u = 'yade.utils.'
        O.engines = contactEngines() + [PyRunner(command='import yade.utils; %s_testRecord.append((%sgetStress(1.), %sporosity(), '
                                                         '%snumIntrsOfEachBody()))' % (u, u, u, u), iterPeriod=1, initRun=True)]
        utils._testRecord = []
        try:
            O.dt = 1e-6
            O.run(3, True)
            rec = utils._testRecord
        finally:
            del utils._testRecord
        self.assertEqual(len(rec), 3)
        # kn = 1e7 for the default material (E·2r₁r₂/(r₁+r₂)), overlap .1: f₂ = 1e6 along +z, l = −1.9 z
        self.assertAlmostEqual(rec[0][0][2, 2], -1.9e6, delta=1e-3 * 1.9e6)
        self.assertEqual(rec[-1][2], [1, 1])


if __name__ == '__main__':
    unittest.main()
