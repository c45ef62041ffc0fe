"""yade.geom (§2.4.3): the facet solids against the formulas of the polyhedra they are: areas, enclosed volumes
(divergence theorem, so every facet must face outwards), radii and counts."""
import math
import unittest

from yade import O, geom
from yade.minieigenHP import Quaternion, Vector3


def triangles(facets):
    """Global vertices of each facet."""
    out = []
    for f in facets:
        p, q = f.state.pos, f.state.ori
        out.append([p + q * v for v in f.shape.vertices])
    return out


def area(tris):
    return sum(.5 * (b - a).cross(c - a).norm() for a, b, c in tris)


def volume(tris):
    """Signed volume enclosed (positive when every facet faces outwards)."""
    return sum(a.dot(b.cross(c)) for a, b, c in tris) / 6.


class TestGeom(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testBoxVolume(self):
        t = triangles(geom.facetBox((1, 2, 3), (.5, 1, 1.5)))
        self.assertEqual(len(t), 12)
        self.assertAlmostEqual(volume(t), 1 * 2 * 3, delta=1e-12)
        self.assertAlmostEqual(area(t), 2 * (1 * 2 + 2 * 3 + 1 * 3), delta=1e-12)

    def testCylinderIsAClosedPrism(self):
        n, r, h = 12, .5, 2.
        t = triangles(geom.facetCylinder((0, 0, 1), r, h, segmentsNumber=n))
        self.assertEqual(len(t), 4 * n)
        prism = n / 2. * r * r * math.sin(2 * math.pi / n)  # area of the n-gon
        self.assertAlmostEqual(volume(t), prism * h, delta=1e-12)
        self.assertAlmostEqual(area(t), 2 * prism + n * 2 * r * math.sin(math.pi / n) * h, delta=1e-12)
        for tri in t:
            for v in tri:
                self.assertAlmostEqual(abs(v[2] - 1), 1, delta=1e-12) if math.hypot(v[0], v[1]) < 1e-12 else \
                    self.assertAlmostEqual(math.hypot(v[0], v[1]), r, delta=1e-12)
        # only the side; oriented along x
        q = Quaternion((0, 1, 0), math.pi / 2)
        t = triangles(geom.facetCylinder((0, 0, 0), r, h, orientation=q, segmentsNumber=n, wallMask=4))
        self.assertEqual(len(t), 2 * n)
        self.assertAlmostEqual(max(abs(v[0]) for tri in t for v in tri), h / 2, delta=1e-12)

    def testConeAndRings(self):
        n, rT, rB, h = 16, .2, .6, 1.
        t = triangles(geom.facetCone((0, 0, 0), rT, rB, h, segmentsNumber=n))
        k = n / 2. * math.sin(2 * math.pi / n)  # the n-gon's area per r^2
        # frustum of the n-gonal pyramid: h/3 (A1 + A2 + sqrt(A1 A2))
        self.assertAlmostEqual(volume(t), h / 3. * k * (rT ** 2 + rB ** 2 + rT * rB), delta=1e-12)
        # a closed tube: caps as rings between the inner and the outer radius, the inner wall is not made
        t = triangles(geom.facetCylinder((0, 0, 0), 1., 1., segmentsNumber=n, wallMask=1, radiusTopInner=.5))
        self.assertAlmostEqual(area(t), k * (1 - .25), delta=1e-12)

    def testPartialCylinderClosed(self):
        n, r, h = 10, 1., 1.
        # a quarter of a 4n-gonal prism, closed by the two radial walls (away from the origin, so that a wall facing
        # inwards changes the enclosed volume)
        t = triangles(geom.facetCylinder((3, 4, 5), r, h, segmentsNumber=n, angleRange=(0, math.pi / 2), closeGap=True))
        self.assertEqual(len(t), 4 * n + 4)
        self.assertAlmostEqual(volume(t), n / 2. * r * r * math.sin(math.pi / 2 / n) * h, delta=1e-12)
        self.assertEqual(len(triangles(geom.facetCylinder((0, 0, 0), r, h, segmentsNumber=n, angleRange=(0, math.pi)))), 4 * n)

    def testBunker(self):
        n = 12
        k = n / 2. * math.sin(2 * math.pi / n)
        t = triangles(geom.facetBunker((0, 0, 0), dBunker=2., dOutput=.5, hBunker=1., hOutput=.6, hPipe=.3, segmentsNumber=n, wallMask=7))
        v = k * 1 * 1. + .6 / 3 * k * (1 + .25 ** 2 + .25) + k * .25 ** 2 * .3
        self.assertAlmostEqual(volume(t), v, delta=1e-12)
        zs = [v[2] for tri in t for v in tri]
        self.assertAlmostEqual(max(zs), 0, delta=1e-12)  # the centre is the top's
        self.assertAlmostEqual(min(zs), -1.9, delta=1e-12)
        self.assertEqual(len(geom.facetBunker((0, 0, 0), 2., .5, 1., .6, segmentsNumber=n)), 2 * n + 2 * n)  # sides only

    def testPolygonAndHelix(self):
        n = 8
        t = triangles(geom.facetPolygon((0, 0, 0), 1., segmentsNumber=n))
        self.assertEqual(len(t), n)
        self.assertAlmostEqual(area(t), n / 2. * math.sin(2 * math.pi / n), delta=1e-12)
        for a, b, c in t:
            self.assertGreater((b - a).cross(c - a)[2], 0)  # facing +z
        t = triangles(geom.facetPolygon((0, 0, 0), 1., segmentsNumber=n, radiusInner=.5))
        self.assertEqual(len(t), 2 * n)
        self.assertAlmostEqual(area(t), n / 2. * math.sin(2 * math.pi / n) * .75, delta=1e-12)
        t = triangles(geom.facetHelix((0, 0, 0), 1., pitch=2., segmentsNumber=n, radiusInner=.2))
        zs = [v[2] for tri in t for v in tri]
        self.assertAlmostEqual(min(zs), 0, delta=1e-12)
        self.assertAlmostEqual(max(zs), 2., delta=1e-12)  # one turn rises by the pitch

    def testSphere(self):
        fs, nodes, elems = geom.facetSphere((1, 1, 1), 2., thetaResolution=8, phiResolution=6, returnElementMap=True)
        self.assertEqual(len(nodes), 2 + 8 * 4)
        self.assertEqual(len(elems), len(fs))
        self.assertEqual(len(fs), 2 * 8 + 2 * 8 * 3)
        for p in nodes:
            self.assertAlmostEqual((Vector3(p) - Vector3(1, 1, 1)).norm(), 2, delta=1e-12)
        t = triangles(fs)
        v = volume([[a - Vector3(1, 1, 1), b - Vector3(1, 1, 1), c - Vector3(1, 1, 1)] for a, b, c in t])
        self.assertGreater(v, 0)  # outwards
        self.assertLess(v, 4 / 3. * math.pi * 8)  # inscribed
        fine = triangles(geom.facetSphere((0, 0, 0), 1., thetaResolution=64, phiResolution=33))
        self.assertAlmostEqual(area(fine), 4 * math.pi, delta=4 * math.pi * .01)
        self.assertAlmostEqual(volume(fine), 4 / 3. * math.pi, delta=4 / 3. * math.pi * .01)

    def testKeywordsReachTheFacets(self):
        fs = geom.facetCylinder((0, 0, 0), 1, 1, segmentsNumber=5, color=(1, 0, 0), wire=False, mask=4)
        self.assertTrue(all(f.shape.color == (1, 0, 0) and not f.shape.wire and f.mask == 4 for f in fs))

    def testBadInput(self):
        with self.assertRaises(ValueError):
            geom.facetCylinder((0, 0, 0), 1, 1, segmentsNumber=2)
        with self.assertRaises(ValueError):
            geom.facetCylinder((0, 0, 0), 1, 1, wallMask=9)
        with self.assertRaises(ValueError):
            geom.facetCylinder((0, 0, 0), -1, 1)
        with self.assertRaises(ValueError):
            geom.facetPolygon((0, 0, 0), 1, radiusInner=2)
        with self.assertRaises(ValueError):
            geom.facetSphere((0, 0, 0), 1, thetaResolution=2)
        with self.assertRaises(ValueError):
            geom.facetCone((0, 0, 0), 1, 1, 1, angleRange=(1, 0))


class TestModulesOfLaterFeatures(unittest.TestCase):
    def testImportErrorNamesTheFeature(self):
        for mod, feature in (('gridpfacet', 'grids'), ('polyhedra_utils', 'polyhedra'), ('mpy', 'MPI')):
            with self.assertRaisesRegex(ImportError, 'yade.%s needs %s' % (mod, feature)):
                __import__('yade.' + mod)
