"""The renderer's settings as data (§2.3.14 Rendering) and yade.qt without a view (§2.4.15)."""
import math
import os
import subprocess
import tempfile
import unittest

import yade
from yade import wrapper
from yade.minieigenHP import Quaternion, Vector3
from yade.tests import yadeExecutable

# the documented static attributes and defaults, §2.3.14
STATIC = {
    'Gl1_Cylinder': {'wire': False, 'glutNormalize': True, 'glutSlices': 8, 'glutStacks': 4},
    'Gl1_GridConnection': {'wire': False, 'glutNormalize': True, 'glutSlices': 8, 'glutStacks': 4},
    'Gl1_Facet': {'normals': False},
    'Gl1_PFacet': {'wire': False},
    'Gl1_Sphere': {'quality': 1.0, 'wire': False, 'stripes': False, 'localSpecView': True, 'glutSlices': 12, 'glutStacks': 6,
                   'circleView': False, 'circleRelThickness': 0.2, 'circleAllowedRotationAxis': 'z'},
    'Gl1_Tetra': {'wire': True},
    'Gl1_Wall': {'div': 20},
    'Gl1_L3Geom': {'axesLabels': False, 'axesScale': 1.0, 'axesWd': 1.0, 'uPhiWd': 2.0, 'uScale': 1.0},
    'Gl1_L6Geom': {'phiScale': 1.0},
    'Gl1_CpmPhys': {'contactLine': True, 'dmgLabel': True, 'dmgPlane': False, 'epsT': False, 'epsTAxes': False, 'normal': False,
                    'colorStrainRatio': -1.0, 'epsNLabel': False},
    'Gl1_NormPhys': {'maxFn': 0.0, 'signFilter': 0, 'refRadius': float('inf'), 'maxRadius': -1.0, 'slices': 6, 'stacks': 1,
                     'maxWeakFn': float('nan'), 'weakFilter': 0, 'weakScale': 1.0},
}
# class: (base, accepted type)
FUNCTORS = {
    'Gl1_Box': ('GlShapeFunctor', 'Box'), 'Gl1_Cylinder': ('GlShapeFunctor', 'Cylinder'),
    'Gl1_ChainedCylinder': ('Gl1_Cylinder', 'ChainedCylinder'), 'Gl1_Facet': ('GlShapeFunctor', 'Facet'),
    'Gl1_GridConnection': ('GlShapeFunctor', 'GridConnection'), 'Gl1_PFacet': ('GlShapeFunctor', 'PFacet'),
    'Gl1_Sphere': ('GlShapeFunctor', 'Sphere'), 'Gl1_Tetra': ('GlShapeFunctor', 'Tetra'), 'Gl1_Wall': ('GlShapeFunctor', 'Wall'),
    'Gl1_Aabb': ('GlBoundFunctor', 'Aabb'), 'Gl1_L3Geom': ('GlIGeomFunctor', 'L3Geom'), 'Gl1_L6Geom': ('Gl1_L3Geom', 'L6Geom'),
    'Gl1_CpmPhys': ('GlIPhysFunctor', 'CpmPhys'), 'Gl1_NormPhys': ('GlIPhysFunctor', 'NormPhys'),
}
# the values at start-up (before the tests below set any): the defaults, whatever tearDown writes later
INITIAL = {cls: {k: getattr(getattr(wrapper, cls), k) for k in attrs} for cls, attrs in STATIC.items()}
RENDERER = {
    'bgColor': Vector3(.2, .2, .2), 'blinkHighlight': 1, 'bound': False, 'cellColor': Vector3(1, 1, 0),
    'clipPlaneActive': [False, False, False], 'dispScale': Vector3(1, 1, 1), 'dof': False, 'extraDrawers': [], 'ghosts': True,
    'id': False, 'intrAllWire': False, 'intrGeom': False, 'intrPhys': False, 'intrWire': False, 'light1': True, 'light2': True,
    'light2Color': Vector3(0.5, 0.5, 0.1), 'light2Pos': Vector3(-130, 75, 30), 'lightColor': Vector3(0.6, 0.6, 0.6),
    'lightPos': Vector3(75, 130, 0), 'mask': ~0, 'rotScale': 1.0, 'selId': -1, 'shape': True, 'wire': False,
}


def same(a, b):
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b and type(a) == type(b) or (isinstance(a, Vector3) and a == b)


class _RestoreStatics(unittest.TestCase):
    """Puts the static attributes back to their documented defaults after each test (they are process-wide)."""

    def tearDown(self):
        for cls, attrs in STATIC.items():
            for k, v in attrs.items():
                setattr(getattr(wrapper, cls), k, v)
        yade.O.miscParams = []


class TestClasses(_RestoreStatics):
    def testFunctorsExistWithTheirBases(self):
        for name, (base, arg) in FUNCTORS.items():
            cls = getattr(wrapper, name)
            self.assertIs(cls.__bases__[0], getattr(wrapper, base), name)
            self.assertEqual(cls().bases, [arg], name)
        for fam in ('GlShapeFunctor', 'GlStateFunctor', 'GlBoundFunctor', 'GlIGeomFunctor', 'GlIPhysFunctor'):
            self.assertIs(getattr(wrapper, fam).__bases__[0], wrapper.Functor)
            with self.assertRaisesRegex(TypeError, 'abstract'):
                getattr(wrapper, fam)()

    def testStaticDefaults(self):
        for cls, attrs in STATIC.items():
            for k, v in attrs.items():
                self.assertTrue(same(INITIAL[cls][k], v), '%s.%s at start-up: %r, documented %r' % (cls, k, INITIAL[cls][k], v))
                self.assertTrue(same(getattr(getattr(wrapper, cls), k), v), '%s.%s on the class' % (cls, k))
                self.assertTrue(same(getattr(getattr(wrapper, cls)(), k), v), '%s().%s' % (cls, k))

    def testInheritedStatics(self):
        # documented for Gl1_ChainedCylinder and Gl1_L6Geom: the base's settings
        self.assertEqual(Gl1_ChainedCylinder.glutSlices, 8)
        Gl1_Cylinder.glutSlices = 16
        self.assertEqual(Gl1_ChainedCylinder().glutSlices, 16)
        Gl1_L6Geom.axesScale = 3.
        self.assertEqual(Gl1_L3Geom.axesScale, 3.)
        self.assertEqual(sorted(Gl1_L6Geom().dict()), sorted(list(STATIC['Gl1_L3Geom']) + ['label', 'phiScale', 'timingDeltas']))

    def testSetOnTheClassSeenByEveryInstance(self):
        a = Gl1_Sphere()
        Gl1_Sphere.stripes = True
        self.assertIs(Gl1_Sphere.stripes, True)
        self.assertIs(a.stripes, True)
        self.assertIs(Gl1_Sphere().stripes, True)
        self.assertIsInstance(Gl1_Sphere.__dict__['stripes'], type(Gl1_Sphere.__dict__['wire']))  # still the descriptor

    def testSetOnAnInstanceOrInTheConstructor(self):
        a = Gl1_Sphere()
        Gl1_Sphere(quality=2.5)
        self.assertEqual(Gl1_Sphere.quality, 2.5)
        self.assertEqual(a.quality, 2.5)
        a.glutSlices = 20
        self.assertEqual(Gl1_Sphere.glutSlices, 20)
        Gl1_NormPhys(maxFn=7, slices=3)
        self.assertEqual((Gl1_NormPhys.maxFn, Gl1_NormPhys.slices), (7.0, 3))

    def testBadValueIsATypeError(self):
        with self.assertRaises(TypeError):
            Gl1_Sphere.quality = 'fine'
        with self.assertRaises(TypeError):
            Gl1_Sphere(glutSlices=1.5)
        with self.assertRaises(TypeError):
            del Gl1_Sphere.wire
        self.assertEqual(Gl1_Sphere.quality, 1.0)
        self.assertEqual(Gl1_Sphere.glutSlices, 12)
        with self.assertRaises(AttributeError):
            Gl1_Sphere(noSuchSetting=1)

    def testNonStaticAttributesUnchanged(self):
        """The metaclass changes nothing for the other attributes: on the class they are descriptors."""
        self.assertTrue(hasattr(wrapper.Sphere.__dict__['radius'], '__get__'))
        self.assertTrue(hasattr(wrapper.Sphere.radius, '__get__'))
        self.assertTrue(hasattr(OpenGLRenderer.wire, '__get__'))
        s1, s2 = wrapper.Sphere(radius=1), wrapper.Sphere(radius=2)
        self.assertEqual((s1.radius, s2.radius), (1, 2))
        wrapper.Sphere.someNewClassAttribute = 5  # ordinary class attributes still work
        self.assertEqual(s1.someNewClassAttribute, 5)
        del wrapper.Sphere.someNewClassAttribute

    def testMiscParamsSavedWithTheScene(self):
        for ext in ('.yade', '.xml'):
            yade.O.reset()
            Gl1_Sphere.stripes = True
            yade.O.miscParams = [Gl1_Sphere(quality=3), Gl1_NormPhys(maxRadius=0.25)]
            with tempfile.TemporaryDirectory() as d:
                p = os.path.join(d, 'scene' + ext)
                yade.O.save(p)
                Gl1_Sphere.stripes, Gl1_Sphere.quality, Gl1_NormPhys.maxRadius = False, 1.0, -1.0
                yade.O.load(p)
            self.assertEqual([type(m).__name__ for m in yade.O.miscParams], ['Gl1_Sphere', 'Gl1_NormPhys'])
            self.assertIs(Gl1_Sphere.stripes, True, ext)
            self.assertEqual(Gl1_Sphere.quality, 3.0, ext)
            self.assertEqual(Gl1_NormPhys.maxRadius, 0.25, ext)
        yade.O.reset()

    def testRendererDefaults(self):
        r = OpenGLRenderer()
        for k, v in RENDERER.items():
            self.assertEqual(getattr(r, k), v, k)
        self.assertEqual(r.clipPlaneSe3, [(Vector3(0, 0, 0), Quaternion.Identity)] * 3)
        self.assertNotIn('clipPlaneSe3Data', r.dict())
        for k in RENDERER:
            self.assertIn(k, r.dict())

    def testRendererSettings(self):
        r = OpenGLRenderer(shape=False, intrPhys=True, bgColor=(1, 1, 1))
        self.assertEqual((r.shape, r.intrPhys, r.bgColor), (False, True, Vector3(1, 1, 1)))
        q = Quaternion((0, 0, 1), .5)
        r.clipPlaneSe3 = [((1, 2, 3), q), (Vector3.Zero, Quaternion.Identity), (Vector3.Zero, Quaternion.Identity)]
        self.assertEqual(r.clipPlaneSe3[0][0], Vector3(1, 2, 3))
        self.assertTrue(r.clipPlaneSe3[0][1].toAxisAngle()[1] - .5 < 1e-12)
        with self.assertRaises(ValueError):
            r.clipPlaneSe3 = [(Vector3.Zero, Quaternion.Identity)]
        with self.assertRaises(TypeError):
            r.clipPlaneSe3 = [1, 2, 3]
        r.extraDrawers = [GlExtraDrawer(dead=True)]
        self.assertTrue(r.extraDrawers[0].dead)
        with self.assertRaises(TypeError):
            r.extraDrawers = [Gl1_Sphere()]
        with self.assertRaisesRegex(RuntimeError, 'not available'):
            r.render()
        r.hideBody(3)
        r.showBody(3)
        r.showBody(5)
        with self.assertRaises(IndexError):
            r.hideBody(-2)

    def testSetRefSe3(self):
        yade.O.reset()
        b = yade.utils.sphere((1, 2, 3), .5)
        yade.O.bodies.append(b)
        b.state.ori = Quaternion((1, 0, 0), .3)
        OpenGLRenderer().setRefSe3()
        self.assertEqual(b.state.refPos, Vector3(1, 2, 3))
        self.assertEqual(b.state.refOri, b.state.ori)
        yade.O.reset()

    def testDispatchers(self):
        d = GlShapeDispatcher(functors=[Gl1_Sphere(), Gl1_Facet(), Gl1_Cylinder()])
        self.assertIsInstance(d, wrapper.Dispatcher)
        self.assertIs(type(d.dispFunctor(wrapper.Sphere())), Gl1_Sphere)
        self.assertIs(type(d.dispFunctor(wrapper.Facet())), Gl1_Facet)
        self.assertIsNone(d.dispFunctor(wrapper.Box()))
        self.assertEqual(d.dispMatrix(), {'Sphere': 'Gl1_Sphere', 'Facet': 'Gl1_Facet'})
        with self.assertRaises(TypeError):
            GlShapeDispatcher(functors=[Gl1_Aabb()])
        b = GlBoundDispatcher(functors=[Gl1_Aabb()])
        self.assertIs(type(b.dispFunctor(wrapper.Aabb())), Gl1_Aabb)
        i = GlIPhysDispatcher(functors=[Gl1_NormPhys()])
        self.assertIs(type(i.dispFunctor(wrapper.FrictPhys())), Gl1_NormPhys)  # FrictPhys is a NormPhys
        for name in ('GlStateDispatcher', 'GlIGeomDispatcher'):
            self.assertEqual(getattr(wrapper, name)().functors, [])

    def testOldNames(self):
        import warnings
        from yade import system
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter('always')
            self.assertIs(type(system.OpenGLRenderingEngine()), OpenGLRenderer)
            self.assertIs(type(system.GLDrawCpmPhys()), Gl1_CpmPhys)
        self.assertEqual(len([x for x in w if issubclass(x.category, DeprecationWarning)]), 2)


class TestQt(unittest.TestCase):
    def testWithoutADisplay(self):
        env = dict(os.environ)
        env.pop('DISPLAY', None)
        env.pop('PYTHONPATH', None)
        script = '''
from yade import qt
r = qt.Renderer()
assert type(r).__name__ == 'OpenGLRenderer' and qt.Renderer() == r
r.shape = False
assert qt.Renderer().shape is False
v = qt.View()
v.eyePosition = Vector3(1, 2, 3)
v.ortho = True
assert qt.views() == [v] and qt.views()[0].eyePosition == Vector3(1, 2, 3)
qt.View()
qt.Controller()
qt.center()
v.center()
assert qt.centerValues()['suggestedRadius'] == 0
try:
    qt.GLViewer()
except RuntimeError as e:
    assert 'cannot be instantiated' in str(e)
else:
    raise AssertionError('GLViewer()')
try:
    v.saveSnapshot('/tmp/x.png')
except RuntimeError as e:
    assert 'not available' in str(e)
else:
    raise AssertionError('saveSnapshot')
try:
    qt.SnapshotEngine(fileBase='3d-', iterPeriod=200)
except NotImplementedError as e:
    assert 'not available' in str(e)
else:
    raise AssertionError('SnapshotEngine')
qt.close()
assert qt.views() == []
from yade.qt._GLViewer import Renderer as R2, View as V2
assert R2() == r and V2 is qt.View
print('QT OK')
'''
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, 's.py')
            with open(p, 'w') as f:
                f.write(script)
            r = subprocess.run([yadeExecutable(), '-x', p], cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('QT OK', r.stdout)
        lines = [l for l in r.stderr.splitlines() if l.startswith('yade.qt.')]
        self.assertEqual(lines, ['yade.qt.View: the 3D view is not available in this version; nothing is shown.',
                                 'yade.qt.Controller: the 3D view is not available in this version; nothing is shown.',
                                 'yade.qt.center: the 3D view is not available in this version; nothing is shown.',
                                 'yade.qt.GLViewer.center: the 3D view is not available in this version; nothing is shown.'])


if __name__ == '__main__':
    unittest.main()
