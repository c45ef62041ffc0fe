"""Attribute reflection as seen from Python: properties, keyword constructors, dict, repr, flags."""
import pickle
import re
import unittest

import yade
from yade import wrapper
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import Aabb, Body, Box, ElastMat, Engine, Facet, FrictMat, Material, Serializable, Shape, Sphere, State, Wall


class TestObjectModel(unittest.TestCase):
    def testKeywordConstructorAndDefaults(self):
        s = Sphere(radius=2)
        self.assertEqual(s.radius, 2.0)
        self.assertTrue(Sphere().radius != Sphere().radius)  # NaN: no default in the documentation
        self.assertEqual(Sphere().color, Vector3(1, 1, 1))
        self.assertEqual(Sphere().wire, False)
        m = FrictMat()
        self.assertEqual((m.density, m.young, m.poisson, m.frictionAngle, m.id, m.label), (1000, 1e9, .25, .5, -1, ''))
        self.assertEqual(Wall().axis, 0)
        self.assertEqual(Wall().sense, 0)
        st = State()
        self.assertEqual(st.pos, Vector3(0, 0, 0))
        self.assertEqual(st.mass, 0)
        self.assertEqual(st.blockedDOFs, '')
        self.assertEqual(st.isDamped, True)
        self.assertEqual(st.densityScaling, -1)
        b = Body()
        self.assertEqual(b.id, -1)
        self.assertEqual(b.groupMask, 1)
        self.assertEqual(b.mask, 1)
        self.assertIsNone(b.shape)
        self.assertIsNone(b.bound)
        self.assertIsInstance(b.state, State)
        self.assertTrue(b.dynamic)
        self.assertTrue(b.bounded)
        self.assertFalse(b.aspherical)
        self.assertTrue(b.isStandalone)
        self.assertEqual(b.iterBorn, -1)

    def testUnknownAttributeRaises(self):
        with self.assertRaises(AttributeError):
            Sphere(radiuss=3)
        s = Sphere()
        with self.assertRaises(AttributeError):
            s.foo = 1
        with self.assertRaises(AttributeError):
            s.foo

    def testTypeChecks(self):
        s = Sphere()
        with self.assertRaisesRegex(TypeError, 'radius'):
            s.radius = 'big'
        with self.assertRaises(TypeError):
            Body().shape = FrictMat()
        with self.assertRaises(TypeError):
            Wall().axis = 1.5
        s.radius = 3  # an int is a fine float
        self.assertEqual(s.radius, 3.0)
        s.color = (0, 1, 0)  # sequences convert to Vector3
        self.assertEqual(s.color, Vector3(0, 1, 0))

    def testReadonly(self):
        b = Body()
        with self.assertRaisesRegex(AttributeError, 'read-only'):
            b.id = 3
        with self.assertRaises(AttributeError):
            FrictMat().id = 2

    def testReprAndName(self):
        s = Sphere()
        self.assertTrue(re.match(r'<Sphere instance at 0x[0-9a-f]+>', repr(s)), repr(s))
        self.assertEqual(s.name, 'Sphere')
        self.assertEqual(Sphere.__module__, 'yade.wrapper')

    def testDictAndUpdateAttrs(self):
        s = Sphere(radius=2, wire=True)
        d = s.dict()
        self.assertEqual(d['radius'], 2)
        self.assertEqual(d['wire'], True)
        self.assertIn('color', d)
        s2 = Sphere()
        s2.updateAttrs(d)
        self.assertEqual(s2.radius, 2)
        self.assertEqual(s2.wire, True)
        with self.assertRaises(AttributeError):
            s2.updateAttrs({'nonsense': 1})
        s2.updateExistingAttrs({'nonsense': 1, 'radius': 5})
        self.assertEqual(s2.radius, 5)

    def testHierarchy(self):
        self.assertTrue(issubclass(Sphere, Shape))
        self.assertTrue(issubclass(FrictMat, ElastMat))
        self.assertTrue(issubclass(ElastMat, Material))
        self.assertTrue(issubclass(Material, Serializable))
        self.assertIsInstance(Aabb(), wrapper.Bound)
        self.assertIn('Sphere', yade.O.childClassesNonrecursive('Shape'))
        self.assertTrue(yade.O.isChildClassOf('FrictMat', 'Material'))
        self.assertFalse(yade.O.isChildClassOf('Material', 'FrictMat'))
        with self.assertRaises(TypeError):
            Shape()  # abstract

    def testDispatchIndex(self):
        self.assertNotEqual(Sphere().dispIndex, Facet().dispIndex)
        self.assertEqual(Sphere().dispHierarchy(), ['Sphere', 'Shape'])
        self.assertEqual(FrictMat().dispHierarchy(), ['FrictMat', 'ElastMat', 'Material'])

    def testSharedObjectIdentity(self):
        b = Body()
        m = FrictMat()
        b.mat = m
        self.assertEqual(b.material, m)
        self.assertEqual(b.mat, b.material)
        b.mat.density = 5
        self.assertEqual(m.density, 5)
        self.assertNotEqual(FrictMat(), FrictMat())

    def testBlockedDOFs(self):
        b = Body()
        b.state.vel = (1, 2, 3)
        b.state.blockedDOFs = 'xZ'
        self.assertEqual(b.state.blockedDOFs, 'xZ')
        self.assertEqual(b.state.vel, Vector3(1, 2, 3))  # blocking leaves velocity alone
        with self.assertRaises(ValueError):
            b.state.blockedDOFs = 'xq'
        b.dynamic = False
        self.assertEqual(b.state.blockedDOFs, 'xyzXYZ')
        self.assertEqual(b.state.vel, Vector3(0, 0, 0))  # making non-dynamic zeroes velocity
        b.dynamic = True
        self.assertEqual(b.state.blockedDOFs, '')

    def testStateDisplAndRot(self):
        st = State(pos=(1, 2, 3), refPos=(1, 0, 0))
        self.assertEqual(st.displ(), Vector3(0, 2, 3))
        st.ori = Quaternion((0, 0, 1), .5)
        r = st.rot()
        self.assertAlmostEqual(r[2], .5, places=12)
        self.assertAlmostEqual(r.norm(), .5, places=12)

    def testFacetTriggerPostLoad(self):
        f = Facet(vertices=[(0, 0, 0), (2, 0, 0), (0, 2, 0)])
        self.assertAlmostEqual(f.area, 2.0)
        self.assertAlmostEqual((f.normal - Vector3(0, 0, 1)).norm(), 0)
        f.setVertices((0, 0, 0), (0, 1, 0), (0, 0, 1))
        self.assertAlmostEqual(f.area, .5)
        with self.assertRaises(AttributeError):
            f.area = 3  # derived, read-only

    def testTabCompletionSeesAttributes(self):
        d = dir(Body())
        for n in ('state', 'shape', 'material', 'mat', 'bound', 'mask', 'dynamic', 'intrs', 'dict', 'updateAttrs'):
            self.assertIn(n, d)

    def testHiddenNotExposed(self):
        self.assertFalse(hasattr(wrapper.Interaction(), 'linIx'))

    def testCloneAndPickle(self):
        s = Sphere(radius=4, color=(1, 0, 0))
        c = s.clone()
        self.assertNotEqual(c, s)
        self.assertEqual(c.radius, 4)
        p = pickle.loads(pickle.dumps(s))
        self.assertEqual(p.radius, 4)
        self.assertEqual(p.color, Vector3(1, 0, 0))
        b = Body(shape=Box(extents=(1, 2, 3)), material=FrictMat(young=3))
        b2 = pickle.loads(pickle.dumps(b))
        self.assertEqual(b2.shape.extents, Vector3(1, 2, 3))
        self.assertEqual(b2.mat.young, 3)

    def testPositionalArgumentsRejected(self):
        with self.assertRaises(TypeError):
            Sphere(3)

    def testDocStrings(self):
        self.assertIn('Radius', Sphere.radius.__doc__)
        self.assertIn('spherical', Sphere.__doc__)

    def testEngineBase(self):
        e = Engine()
        self.assertEqual((e.dead, e.label, e.ompThreads, e.execCount, e.execTime), (False, '', -1, 0, 0))
