"""utils.sphere, facet, wall, box, defaultMaterial and the time-step helpers, against their documented values."""
import math
import unittest

from yade import O, utils
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import Aabb, Box, ElastMat, Facet, FrictMat, Sphere, Wall


class TestBodyConstructors(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testSphereDocumentedMassAndDefaultMaterial(self):
        self.assertEqual(len(O.materials), 0)
        s = utils.sphere((0, 0, 0), 1)
        self.assertEqual(len(O.materials), 1)
        self.assertIsInstance(s.mat, FrictMat)
        self.assertEqual(s.mat.label, 'defaultMat')
        self.assertEqual((s.mat.density, s.mat.young, s.mat.poisson, s.mat.frictionAngle), (1e3, 1e7, .3, .5))
        self.assertAlmostEqual(s.state.mass, 4188.790204786391, delta=1e-9)
        self.assertAlmostEqual(s.state.inertia[0], 1675.516081914556253, delta=1e-9)
        self.assertEqual(s.state.inertia[0], s.state.inertia[2])
        self.assertIsInstance(s.shape, Sphere)
        self.assertIsNone(s.bound)  # (made by the collider, as in the original)
        self.assertTrue(s.dynamic)
        self.assertFalse(s.aspherical)
        self.assertEqual(s.state.pos, Vector3(0, 0, 0))
        self.assertEqual(s.state.refPos, Vector3(0, 0, 0))
        # the default material is shared by the next spheres
        s2 = utils.sphere((3, 0, 0), 1)
        self.assertEqual(s2.mat, s.mat)

    def testSphereMaterialForms(self):
        s1 = utils.sphere([0, 0, 0], 1, wire=False, color=(0, 1, 0), material=ElastMat(young=30e9, density=2e3))
        self.assertEqual(s1.shape.wire, False)
        self.assertEqual(s1.shape.color, Vector3(0, 1, 0))
        self.assertEqual(s1.mat.density, 2000.0)
        self.assertAlmostEqual(s1.state.mass, 2000 * 4 / 3. * math.pi, places=9)
        O.materials.append(FrictMat(young=10e9, poisson=.11, label='myMaterial'))
        s2 = utils.sphere([0, 0, 2], 1, material='myMaterial')
        self.assertEqual(s2.mat.label, 'myMaterial')
        self.assertEqual(s2.mat.poisson, 0.11)
        s3 = utils.sphere([0, 0, 2], 1, material=0)
        self.assertEqual(s3.mat, O.materials[0])
        s4 = utils.sphere([0, 2, 0], 1, material=lambda: ElastMat(young=5))
        self.assertEqual(s4.mat.young, 5)
        self.assertEqual(s4.mat.id, -1)  # not shared
        s5 = utils.sphere([0, 2, 0], 1)
        self.assertEqual(s5.mat.label, 'myMaterial')  # the last appended one
        with self.assertRaises(KeyError):
            utils.sphere([0, 0, 0], 1, material='nonexistent')
        with self.assertRaises(ValueError):
            utils.sphere([0, 0, 0], -1)

    def testFixedAndMask(self):
        s = utils.sphere((0, 0, 0), 1, fixed=True, mask=5)
        self.assertFalse(s.dynamic)
        self.assertEqual(s.state.blockedDOFs, 'xyzXYZ')
        self.assertEqual(s.mask, 5)
        self.assertEqual(s.groupMask, 5)

    def testRandomColor(self):
        c = utils.sphere((0, 0, 0), 1).shape.color
        self.assertTrue(all(0 <= c[i] <= 1 for i in range(3)))
        self.assertEqual(utils.randomColor(seed=3), utils.randomColor(seed=3))

    def testFacet(self):
        f = utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
        self.assertIsInstance(f.shape, Facet)
        self.assertFalse(f.dynamic)  # fixed by default
        self.assertTrue(f.shape.wire)
        self.assertAlmostEqual(f.shape.area, .5)
        # vertices are local: relative to the body's position
        glob = [f.state.pos + v for v in f.shape.vertices]
        self.assertAlmostEqual((glob[1] - Vector3(1, 0, 0)).norm(), 0, places=14)
        self.assertEqual(f.state.mass, 0)
        with self.assertRaises(ValueError):
            utils.facet([(0, 0, 0), (1, 0, 0), (2, 0, 0)])
        with self.assertRaises(ValueError):
            utils.facet([(0, 0, 0), (1, 0, 0)])

    def testWall(self):
        w = utils.wall(2, axis=1, sense=-1)
        self.assertIsInstance(w.shape, Wall)
        self.assertEqual(w.state.pos, Vector3(0, 2, 0))
        self.assertEqual((w.shape.axis, w.shape.sense), (1, -1))
        self.assertFalse(w.dynamic)
        w2 = utils.wall((1, 2, 3), 2)
        self.assertEqual(w2.state.pos, Vector3(1, 2, 3))
        with self.assertRaises(ValueError):
            utils.wall(0, axis=3)

    def testBox(self):
        b = utils.box((0, 0, 0), (1, 2, 3))
        self.assertIsInstance(b.shape, Box)
        self.assertEqual(b.shape.extents, Vector3(1, 2, 3))
        m = 1000 * 8 * 6
        self.assertAlmostEqual(b.state.mass, m)
        self.assertAlmostEqual(b.state.inertia[0], m / 12. * (4 * 4 + 6 * 6))
        self.assertAlmostEqual(b.state.inertia[2], m / 12. * (2 * 2 + 4 * 4))
        self.assertTrue(b.aspherical)
        q = Quaternion((0, 0, 1), .3)
        self.assertEqual(utils.box((0, 0, 0), (1, 1, 1), orientation=q).state.ori, q)


class TestWhatANewUserRanInto(unittest.TestCase):
    """Issue 15, point 5: each found by running the original's scripts unchanged."""

    def setUp(self):
        O.reset()

    def testBoundComesFromTheCollider(self):
        s = utils.sphere((0, 0, 0), 1)
        self.assertIsNone(s.bound)
        O.bodies.append(s)
        O.dt = 1e-6
        O.step()  # (the default engines: the collider makes the bound)
        self.assertIsInstance(s.bound, Aabb)
        for k in range(3):
            self.assertLessEqual(s.bound.min[k], -1)
            self.assertGreaterEqual(s.bound.max[k], 1)
        self.assertIsNone(utils.sphere((0, 0, 0), 1, fixed=True).bound)

    def testFlatBox(self):
        b = utils.box((0, 0, 0), (30, 0, 30), fixed=True)
        self.assertEqual(b.shape.extents, Vector3(30, 0, 30))
        self.assertEqual(b.state.mass, 0)
        with self.assertRaisesRegex(ValueError, 'negative'):
            utils.box((0, 0, 0), (1, -1, 1))

    def testSphereRadiusCheckedAlike(self):
        for bad in (-1, 0, float('nan')):
            with self.assertRaisesRegex(ValueError, 'radius must be positive'):
                Sphere(radius=bad)
            with self.assertRaisesRegex(ValueError, 'radius must be positive'):
                utils.sphere((0, 0, 0), bad)
        s = Sphere(radius=1)
        with self.assertRaises(ValueError):
            s.radius = -2
        self.assertEqual(s.radius, 1)  # a refused value leaves the previous one
        self.assertTrue(math.isnan(Sphere().radius))  # (the documented default)

    def testDefaultEnginesOfUtils(self):
        # documentation line 35742: O.engines=yade.utils.defaultEngines (a new list each time)
        O.engines = utils.defaultEngines
        self.assertEqual([e.name for e in O.engines], ['ForceResetter', 'InsertionSortCollider', 'InteractionLoop', 'GlobalStiffnessTimeStepper',
                                                       'NewtonIntegrator'])
        self.assertIsNot(utils.defaultEngines[0], utils.defaultEngines[0])
        with self.assertRaises(AttributeError):
            utils.noSuchThing

    def testPWaveTimeStepNamesTheMaterial(self):
        O.materials.append(FrictMat(young=0, density=1000, label='jelly'))
        O.bodies.append(utils.sphere((0, 0, 0), 1, material='jelly'))
        with self.assertRaisesRegex(ValueError, "'jelly'.*young=0"):
            utils.PWaveTimeStep()


class TestTimeSteps(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testSpherePWave(self):
        self.assertAlmostEqual(utils.SpherePWaveTimeStep(1e-3, 2400, 30e9), 2.8284271247461903e-07, delta=1e-22)

    def testPWaveTimeStepIsTheSmallestSphere(self):
        O.materials.append(FrictMat(young=1e7, density=2600))
        O.bodies.append([utils.sphere((0, 0, 0), .01), utils.sphere((1, 0, 0), .02), utils.wall(0, 2)])
        self.assertAlmostEqual(utils.PWaveTimeStep(), .01 / math.sqrt(1e7 / 2600), delta=1e-15)

    def testRestitution(self):
        self.assertEqual(utils.NormalRestitution2DampingRate(1), 0.)
        en = .5
        self.assertAlmostEqual(utils.NormalRestitution2DampingRate(en), -math.log(en) / math.sqrt(en ** 2 + math.pi ** 2))

    def testTypedEngine(self):
        from yade.wrapper import GlobalEngine, PartialEngine
        O.engines = [GlobalEngine(), PartialEngine()]
        self.assertEqual(utils.typedEngine('PartialEngine'), O.engines[1])
        self.assertIsNone(utils.typedEngine('NoSuchEngine'))
