"""yade.ymport and yade.export: each format read from a file written by another program (meshio) or by hand from the
format's published specification, the documented shift/scale/orientation and keyword arguments, round trips, bad
input, and the functions whose feature is not there yet."""
import contextlib
import io
import math
import os
import random
import shutil
import struct
import subprocess
import tempfile
import textwrap
import unittest
import warnings

from yade import O, config, export, utils, ymport
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import Facet, FrictMat, Sphere

try:
    import meshio
    import numpy
except ImportError:
    meshio = None
try:
    import gengeo
except ImportError:
    gengeo = None


def globalVertices(b):
    """A facet's vertices in the global frame."""
    return [b.state.pos + b.state.ori * v for v in b.shape.vertices]


# in a build whose Real is wider than double, the files' decimal numbers and the arithmetic of shift and scale are
# rounded at that precision, the expected values (Python floats) at double's: equal to a few double ulps then
from yade import wrapper as _wrapper
_EXACT = _wrapper._realType() == 'double'


class _FilesTest(unittest.TestCase):
    """A temporary directory for the files of a test, and comparisons of vectors."""

    def assertSpheres(self, bs, expected):
        """The bodies' (position, radius) are the expected ones: exactly in a double build."""
        got = [(b.state.pos, b.shape.radius) for b in bs]
        if _EXACT:
            return self.assertEqual(got, expected)
        self.assertEqual(len(got), len(expected))
        for (p, r), (q, s) in zip(got, expected):
            q = Vector3(q)
            self.assertLessEqual((p - q).norm(), 1e-15 * max(1., q.norm()), (p, q))
            self.assertLessEqual(abs(r - s), 1e-15 * max(1., abs(s)), (r, s))

    def setUp(self):
        O.reset()
        self.dir = tempfile.mkdtemp(prefix='yade-test-ymport-')

    def tearDown(self):
        shutil.rmtree(self.dir)

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, content, mode='w'):
        p = self.path(name)
        with open(p, mode, encoding=None if 'b' in mode else 'utf-8') as f:
            f.write(content)
        return p

    def assertVec(self, a, b, places=12):
        self.assertEqual(len(a), len(b))
        for x, y in zip(a, b):
            self.assertAlmostEqual(x, y, places=places, msg='%s != %s' % (tuple(a), tuple(b)))

    def assertFacet(self, b, vertices, places=12):
        self.assertIsInstance(b.shape, Facet)
        for v, w in zip(globalVertices(b), vertices):
            self.assertVec(v, Vector3(w), places)

    def assertFileError(self, fileName, line, call, *args, **kw):
        """call(*args, **kw) raises ValueError starting with 'fileName:line:'."""
        with self.assertRaises(ValueError) as cm:
            call(*args, **kw)
        self.assertTrue(str(cm.exception).startswith('%s:%d:' % (fileName, line)), str(cm.exception))
        return cm.exception


class TestSphereText(_FilesTest):
    def testTextColumnsCommentsShiftScale(self):
        p = self.write('s.txt', '# x y z r\n0 0 0 1\n\n  1.5 -2 3e-1 0.25   \n# the end\n')
        bs = ymport.text(p)
        self.assertSpheres(bs, [(Vector3(0, 0, 0), 1), (Vector3(1.5, -2, .3), .25)])
        self.assertTrue(all(isinstance(b.shape, Sphere) for b in bs))
        # p*scale+shift, radius*scale
        bs = ymport.text(p, shift=(10, 20, 30), scale=2)
        self.assertSpheres(bs, [(Vector3(10, 20, 30), 2), (Vector3(13, 16, 30.6), .5)])

    def testKeywordsGoToUtilsSphere(self):
        p = self.write('s.txt', '0 0 0 1\n1 1 1 .5\n')
        O.materials.append(FrictMat(density=2000, label='granite'))
        O.materials.append(FrictMat(density=5000, label='other'))
        bs = ymport.text(p, material='granite', color=(1, 0, 0), fixed=True, wire=True, mask=6)
        for b in bs:
            self.assertEqual(b.mat.label, 'granite')
            self.assertEqual(b.shape.color, Vector3(1, 0, 0))
            self.assertTrue(b.shape.wire)
            self.assertFalse(b.dynamic)
            self.assertEqual(b.mask, 6)
        self.assertAlmostEqual(bs[1].state.mass, 2000 * 4 / 3. * math.pi * .5 ** 3, places=9)

    def testExportThenImportGivesTheSameSpheres(self):
        random.seed(3)
        O.bodies.append([utils.sphere((random.uniform(-1, 1), random.uniform(-1, 1), random.random() * 1e-7),
                                      random.uniform(.01, .1), mask=1 + i % 3) for i in range(20)])
        O.bodies.append(utils.facet([(0, 0, 0), (1, 0, 0), (0, 1, 0)]))  # not a sphere: skipped
        O.bodies.append(utils.sphere((5, 5, 5), 1, mask=2))
        O.bodies.erase(3)
        p = self.path('out.txt')
        spheres = [b for b in O.bodies if b is not None and isinstance(b.shape, Sphere)]
        self.assertEqual(export.text(p), len(spheres))
        with open(p) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], '#format x_y_z_r')
        self.assertEqual(len(lines), 1 + len(spheres))
        back = ymport.text(p)
        self.assertEqual([(b.state.pos, b.shape.radius) for b in back], [(b.state.pos, b.shape.radius) for b in spheres])
        # mask: only the spheres with a common bit
        self.assertEqual(export.text(p, mask=2), len([b for b in spheres if b.mask & 2]))
        self.assertEqual([b.state.pos for b in ymport.text(p)], [b.state.pos for b in spheres if b.mask & 2])

    def testTextExtMatId(self):
        O.materials.append(FrictMat(density=1000, label='a'))
        O.materials.append(FrictMat(density=3000, label='b'))
        O.bodies.append([utils.sphere((0, 0, 0), 1, material='b'), utils.sphere((0, 0, 3), 1, material='a')])
        p = self.path('m.txt')
        self.assertEqual(export.textExt(p, 'x_y_z_r_matId', comment='two spheres\n#second line'), 2)
        with open(p) as f:
            self.assertEqual(f.read().splitlines(), ['#format x_y_z_r_matId', '# two spheres', '# second line',
                                                     '0.0 0.0 0.0 1.0 1', '0.0 0.0 3.0 1.0 0'])
        back = ymport.textExt(p, 'x_y_z_r_matId')
        self.assertEqual([b.mat.label for b in back], ['b', 'a'])
        # the plain format reads the same file's first 4 columns
        self.assertEqual([b.state.pos for b in ymport.textExt(p)], [Vector3(0, 0, 0), Vector3(0, 0, 3)])

    def testTextExtAttrs(self):
        O.bodies.append([utils.sphere((3, 4, 0), .5), utils.sphere((0, 0, 1), .25)])
        O.bodies[0].state.vel = (1, 2, 3)
        p = self.path('a.txt')
        attrs = ['b.state.pos.norm()', 'b.state.vel', 'Matrix3(1,2,3,4,5,6,7,8,9)*(b.id+1)']
        n = export.textExt(p, 'x_y_z_r_attrs', comment='dist v_x v_y v_z ' + ' '.join('m%d' % i for i in range(9)), attrs=attrs)
        self.assertEqual(n, 2)
        with open(p) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], '#format x_y_z_r_attrs')
        self.assertEqual(lines[1].split(), ['#', 'dist', 'v_x', 'v_y', 'v_z'] + ['m%d' % i for i in range(9)])
        self.assertEqual([float(x) for x in lines[2].split()], [3, 4, 0, .5, 5, 1, 2, 3] + list(range(1, 10)))
        self.assertEqual([float(x) for x in lines[3].split()][4:], [1, 0, 0, 0] + [2 * i for i in range(1, 10)])
        read = []
        back = ymport.textExt(p, 'x_y_z_r_attrs', attrs=read)
        self.assertEqual(len(back), 2)
        self.assertEqual(read, [[5, 1, 2, 3] + list(range(1, 10)), [1, 0, 0, 0] + [2 * i for i in range(1, 10)]])
        # an attribute that cannot be evaluated names itself and the body; nothing is written
        q = self.path('bad.txt')
        with self.assertRaisesRegex(ValueError, r"'b\.state\.nonsense' of body #0"):
            export.textExt(q, 'x_y_z_r_attrs', attrs=['b.state.nonsense'])
        self.assertFalse(os.path.exists(q))

    def testTextFacetsFormats(self):
        O.materials.append(FrictMat(label='m0'))
        O.materials.append(FrictMat(label='m1'))
        tri = '0 0 0 1 0 0 0 1 0'
        p = self.write('f.txt', '# facets\n%s\n' % tri)
        (b,) = ymport.textFacets(p, shift=(1, 1, 1), scale=2, color=(0, 0, 1))
        self.assertFacet(b, [(1, 1, 1), (3, 1, 1), (1, 3, 1)])
        self.assertEqual(b.shape.color, Vector3(0, 0, 1))
        self.assertFalse(b.dynamic)  # utils.facet's default fixed=True
        p = self.write('f2.txt', '%s 1\n' % tri)
        self.assertEqual(ymport.textFacets(p, 'x1_y1_z1_x2_y2_z2_x3_y3_z3_matId')[0].mat.label, 'm1')
        p = self.write('f3.txt', '7 %s 0\n' % tri)
        (b,) = ymport.textFacets(p, 'id_x1_y1_z1_x2_y2_z2_x3_y3_z3_matId')
        self.assertFacet(b, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
        self.assertEqual(b.mat.label, 'm0')
        p = self.write('f4.txt', '%s 4.5 -1\n' % tri)
        attrs = []
        ymport.textFacets(p, 'x1_y1_z1_x2_y2_z2_x3_y3_z3_attrs', attrs=attrs)
        self.assertEqual(attrs, [[4.5, -1]])


class TestMeshes(_FilesTest):
    tetra = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1.5)]
    tris = [(0, 1, 2), (0, 1, 3)]

    def _meshio(self, name, **kw):
        if meshio is None:
            self.skipTest('meshio is not installed')
        m = meshio.Mesh(numpy.array(self.tetra, dtype=float), [('triangle', numpy.array(self.tris))])
        p = self.path(name)
        meshio.write(p, m, **kw)
        return p

    def _expected(self, xf=lambda v: Vector3(v)):
        return [[xf(self.tetra[i]) for i in t] for t in self.tris]

    def testStlAsciiAndBinaryFromMeshio(self):
        for binary in (False, True):
            p = self._meshio('m.stl', file_format='stl', binary=binary)
            bs = ymport.stl(p, scale=2, shift=(0, 0, 1))
            self.assertEqual(len(bs), 2)
            for b, vs in zip(bs, self._expected(lambda v: Vector3(v) * 2 + Vector3(0, 0, 1))):
                self.assertFacet(b, vs, places=6)  # binary STL holds 32-bit floats

    def testStlBinaryWithSolidHeaderAndOptions(self):
        # the binary layout: 80 bytes of header, uint32 count, then per triangle 12 float32 (normal, 3 vertices) and
        # a uint16; many writers begin the header with 'solid', which must not make it read as text
        vs = [(0.5, 0.25, 0), (1.5, 0.25, 0), (0.5, 2.25, 0)]
        data = b'solid made by hand'.ljust(80, b' ') + struct.pack('<I', 1)
        data += struct.pack('<12fH', 0, 0, 1, *[c for v in vs for c in v], 0)
        p = self.write('h.stl', data, 'wb')
        O.materials.append(FrictMat(label='steel'))
        (b,) = ymport.stl(p, color=(0, 1, 0), wire=False, highlight=True, noBound=True, material='steel')
        self.assertFacet(b, vs)
        self.assertEqual(b.shape.color, Vector3(0, 1, 0))
        self.assertEqual((b.shape.wire, b.shape.highlight, b.bounded, b.dynamic, b.mat.label),
                         (False, True, False, False, 'steel'))
        (b,) = ymport.stl(p, fixed=False)
        self.assertTrue(b.dynamic)

    def testStlAsciiByHandSkipsZeroAreaTriangles(self):
        p = self.write('a.stl', 'solid pièce\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n'
                       '      vertex 0 1 0\n    endloop\n  endfacet\n  facet normal 0 0 0\n    outer loop\n'
                       '      vertex 0 0 0\n      vertex 1 0 0\n      vertex 2 0 0\n    endloop\n  endfacet\nendsolid part\n')
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter('always')
            bs = ymport.stl(p)
        self.assertEqual(len(bs), 1)
        self.assertFacet(bs[0], [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
        self.assertEqual(len(w), 1)
        self.assertIn('#2 has zero area', str(w[0].message))

    # a GTS surface (vertices 'x y z', edges 'v1 v2', faces 'e1 e2 e3', numbers from 1): the 4 faces of a tetrahedron,
    # whose edges meet in each of the 4 ways; the GTS library orders a face's corners as: the other end of e1, the
    # vertex shared by e1 and e2, the other end of e2
    gtsText = ('# a tetrahedron\n4 6 4 GtsSurface GtsFace GtsEdge GtsVertex\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
               '1 2\n2 3\n3 1\n1 4\n2 4\n3 4\n1 2 3\n4 5 1\n3 6 4\n6 2 5\n')
    gtsCorners = [(1, 2, 3), (1, 4, 2), (1, 3, 4), (4, 3, 2)]

    @staticmethod
    def corners(facets, places=9):
        """The facets' global vertices, rounded, each triangle starting at its smallest vertex (same orientation)."""
        ret = []
        for b in facets:
            v = [tuple(round(x, places) + 0. for x in p) for p in globalVertices(b)]
            k = v.index(min(v))
            ret.append(tuple(v[k:] + v[:k]))
        return sorted(ret)

    def testGtsByHand(self):
        p = self.write('t.gts', self.gtsText)
        vs = [Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)]
        bs = ymport.gts(p, shift=(0, 0, 1), scale=2, color=(1, 0, 0))
        self.assertEqual(len(bs), 4)
        for b, c in zip(bs, self.gtsCorners):
            self.assertFacet(b, [vs[i - 1] * 2 + Vector3(0, 0, 1) for i in c])
            self.assertEqual(b.shape.color, Vector3(1, 0, 0))
        if shutil.which('gts2stl'):  # the GTS library's own reading of the file, through its converter to STL
            q = self.path('t.stl')
            with open(p) as src, open(q, 'w') as dst:
                subprocess.run(['gts2stl'], stdin=src, stdout=dst, check=True, timeout=60)
            self.assertEqual(self.corners(ymport.stl(q)), self.corners(ymport.gts(p)))

    @unittest.skipUnless(shutil.which('stl2gts') and meshio, 'needs stl2gts (libgts-bin) and meshio')
    def testGtsFromTheGtsLibrary(self):
        stl, p = self._meshio('m.stl', file_format='stl', binary=False), self.path('m.gts')
        with open(stl) as src, open(p, 'w') as dst:
            subprocess.run(['stl2gts'], stdin=src, stdout=dst, check=True, timeout=60)
        self.assertEqual(self.corners(ymport.gts(p)), self.corners(ymport.stl(stl)))

    def testGtsBadInput(self):
        lines = self.gtsText.splitlines(True)
        p = self.write('v.gts', ''.join(lines[:6] + ['1 9\n'] + lines[7:]))
        self.assertFileError(p, 7, ymport.gts, p)
        p = self.write('f.gts', ''.join(lines[:12] + ['1 2 4\n'] + lines[13:]))
        e = self.assertFileError(p, 13, ymport.gts, p)
        self.assertIn('do not form a triangle', str(e))
        p = self.write('short.gts', ''.join(lines[:13]))
        with self.assertRaisesRegex(ValueError, '4 faces announced, the file ends after 1'):
            ymport.gts(p)

    def testGmshMeshFromMeshio(self):
        p = self._meshio('m.mesh', file_format='medit')
        rot = Quaternion((0, 0, 1), math.pi / 2)
        bs = ymport.gmsh(p, shift=(1, 2, 3), scale=3, orientation=rot, color=(1, 1, 0))
        self.assertEqual(len(bs), 2)
        # orientation*(p*scale)+shift: the x axis goes to y
        for b, vs in zip(bs, self._expected(lambda v: Vector3(-3 * v[1] + 1, 3 * v[0] + 2, 3 * v[2] + 3))):
            self.assertFacet(b, vs)
            self.assertEqual(b.shape.color, Vector3(1, 1, 0))

    def testGmshMeshByHand(self):
        # INRIA/Medit ASCII: keyword, count (on its line or the next), entries with a reference number; 1-based
        p = self.write('h.mesh', 'MeshVersionFormatted 1\n# comment\nDimension\n3\nVertices\n5\n0 0 0 0\n1 0 0 0\n1 1 0 0\n'
                       '0 1 0 0\n0 0 1 0\nEdges 1\n1 2 0\nTriangles\n1\n1 2 5 7\nQuadrilaterals\n1\n1 2 3 4 0\n'
                       'Tetrahedra\n1\n1 2 3 5 0\nEnd\n')
        bs = ymport.gmsh(p)
        self.assertEqual(len(bs), 3)
        self.assertFacet(bs[0], [(0, 0, 0), (1, 0, 0), (0, 0, 1)])
        self.assertFacet(bs[1], [(0, 0, 0), (1, 0, 0), (1, 1, 0)])
        self.assertFacet(bs[2], [(0, 0, 0), (1, 1, 0), (0, 1, 0)])
        p = self.write('2d.mesh', 'MeshVersionFormatted 1\nDimension 2\nVertices\n3\n0 0 1\n2 0 1\n0 2 1\n'
                       'Triangles\n1\n1 2 3 0\nEnd\n')
        self.assertFacet(ymport.gmsh(p)[0], [(0, 0, 0), (2, 0, 0), (0, 2, 0)])
        p = self.write('bad.mesh', 'MeshVersionFormatted 1\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles\n1\n'
                       '1 2 4 0\nEnd\n')
        self.assertFileError(p, 10, ymport.gmsh, p)
        p = self.write('volume.mesh', 'MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n'
                       '0 0 1 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n')
        with self.assertWarnsRegex(UserWarning, 'volume.mesh: no triangles in the file'):
            self.assertEqual(ymport.gmsh(p), [])
        # GMSH's own format (MSH 2.2: $MeshFormat, version, type, data size) is not the .mesh format
        p = self.write('m.msh', '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n0\n$EndNodes\n')
        with self.assertRaisesRegex(ValueError, r'm\.msh:1: this is GMSH.s own \.msh format'):
            ymport.gmsh(p)
        p = self.write('short.mesh', 'MeshVersionFormatted 1\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n')
        with self.assertRaisesRegex(ValueError, 'ends inside the Vertices section'):
            ymport.gmsh(p)

    unvText = '''    -1
   164
         1  SI: Meter (newton)         2
  1.0000000000000000E+0  1.0000000000000000E+0  1.0000000000000000E+0
  2.7314999999999998E+2
    -1
    -1
  2411
        10         1         1        11
   0.0000000000000000D+00   0.0000000000000000D+00   0.0000000000000000D+00
        20         1         1        11
   1.0000000000000000D+00   0.0000000000000000D+00   0.0000000000000000D+00
        30         1         1        11
   0.0000000000000000E+00   1.0000000000000000E+00   0.0000000000000000E+00
        40         1         1        11
   1.0000000000000000E+00   1.0000000000000000E+00   5.0000000000000000E-01
    -1
    -1
  2412
         1        11         2         1         7         2
         0         1         1
        10        20
         2        91         2         1         7         3
        10        20        30
         3        21         2         1         7         2
         0         1         1
        30        40
         4        94         2         1         7         4
        10        20        40        30
         5        91         2         1         7         3
        20        40        30
         6        24         2         1         7         3
         0         1         1
        10        30        40
    -1
'''

    def testUnvByHand(self):
        # I-DEAS universal file: dataset 2411 (node label, coordinate systems, color / x y z in D25.16) and 2412
        # (label, FE descriptor, property tables, color, number of nodes / [beams: orientation record] / node labels)
        p = self.write('m.unv', self.unvText)
        bs = ymport.unv(p, shift=(0, 0, 1), scale=2, color=(1, 0, 1))
        self.assertEqual(len(bs), 2)
        self.assertFacet(bs[0], [(0, 0, 1), (2, 0, 1), (0, 2, 1)])
        self.assertFacet(bs[1], [(2, 0, 1), (2, 2, 2), (0, 2, 1)])
        self.assertEqual(bs[1].shape.color, Vector3(1, 0, 1))
        facets, nodes, elements = ymport.unv(p, returnConnectivityTable=True)
        self.assertEqual(len(facets), 2)
        self.assertEqual(nodes, [Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, .5)])
        self.assertEqual(elements, [(0, 1, 2), (1, 3, 2)])

    def testUnvBadInput(self):
        p = self.write('open.unv', self.unvText.rstrip().rsplit('\n', 1)[0] + '\n')
        with self.assertRaisesRegex(ValueError, 'dataset 2412 .* no closing "-1"'):
            ymport.unv(p)
        p = self.write('missing-node.unv', self.unvText.replace('    20        40        30\n', '    20        50        30\n'))
        self.assertFileError(p, 31, ymport.unv, p)
        p = self.write('bad-number.unv', self.unvText.replace('5.0000000000000000E-01', '5.0000000000000000X-01'))
        self.assertFileError(p, 16, ymport.unv, p)

    @staticmethod
    def igesFile(nodes, elements, pd=',', rd=';', cid=',0'):
        """A fixed-format IGES file (80 columns: data, section letter S/G/D/P/T in column 73, sequence number) of Node
        (134: X, Y, Z[, coordinate system]) and Finite Element (136: topology, N, N node pointers, name) entities; the
        parameter data of an entity (columns 1-64, its directory entry pointer in 66-72) may span several lines; the
        global section's first two parameters give the parameter (pd) and record (rd) delimiters."""
        def line(data, letter, seq):
            return '%-72s%s%7d\n' % (data.replace(',', pd).replace(';', rd), letter, seq)
        params = ['134,%s,%s,%s%s;' % (v + (cid,)) for v in nodes]
        params += ['136,%d,%d,%s,%s;' % (top, len(ids), ','.join(str(2 * i + 1) for i in ids), name)
                   for top, ids, name in elements]
        out = [line('Hand-written test mesh', 'S', 1)]
        out += [line(g, 'G', i + 1) for i, g in enumerate(['1H,,1H;,4Htest,8Htest.igs,4Hyade,4Hyade,32,38,6,308,15,4Htest,1.,',
                                                           '6,1HM,1,1.,15H20260101.000000,1.E-06,10.,4Hyade,4Hyade,11,0;'])]
        d, p = [], []
        for k, prm in enumerate(params):
            chunks = [prm[i:i + 40] for i in range(0, len(prm), 40)]
            de = 2 * k + 1
            d.append(line('%8d%8d%8d%8d%8d%8d%8d%8d%8s' % (int(prm[:3]), len(p) + 1, 0, 0, 0, 0, 0, 0, '00000000'), 'D', de))
            d.append(line('%8d%8d%8d%8d%8d%8s%8s%8s%8d' % (int(prm[:3]), 0, 0, len(chunks), 0, '', '', '', 0), 'D', de + 1))
            p += ['%-64s %7d%s%7d\n' % (c.replace(',', pd).replace(';', rd), de, 'P', len(p) + j + 1) for j, c in enumerate(chunks)]
        out += d + p
        out.append(line('S%7dG%7dD%7dP%7d' % (1, 2, len(d), len(p)), 'T', 1))
        return ''.join(out)

    def testIgesByHand(self):
        nodes = [('0.', '0.', '0.'), ('1.0D0', '0.', '0.'), ('0.', '1.', '0.'), ('1.000000000000000000000000', '1.0', '0.5')]
        elements = [(2, (0, 1, 2), '4HTRI3'), (5, (0, 1, 3, 2), '5HQU,D4'), (2, (1, 3, 2), '6HT,R;I3')]
        p = self.write('m.igs', self.igesFile(nodes, elements))
        bs = ymport.iges(p, shift=(1, 0, 0), scale=.5, color=(0, 1, 1))
        self.assertEqual(len(bs), 2)
        self.assertFacet(bs[0], [(1, 0, 0), (1.5, 0, 0), (1, .5, 0)])
        self.assertFacet(bs[1], [(1.5, 0, 0), (1.5, .5, .25), (1, .5, 0)])
        self.assertEqual(bs[0].shape.color, Vector3(0, 1, 1))
        facets, points, table = ymport.iges(p, returnConnectivityTable=True)
        self.assertEqual(len(facets), 2)
        self.assertEqual(points, [Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, .5)])
        self.assertEqual(table, [(0, 1, 2), (1, 3, 2)])
        p = self.write('bad.igs', self.igesFile(nodes, [(2, (0, 1, 7), '4HTRI3')]))
        with self.assertRaisesRegex(ValueError, 'node 15, which is not in the file'):
            ymport.iges(p)
        # other delimiters, nodes without their coordinate system
        p = self.write('delim.igs', self.igesFile(nodes, elements, pd='/', rd='!', cid=''))
        self.assertEqual(ymport.iges(p, returnConnectivityTable=True)[1:], (points, table))
        p = self.write('short.igs', 'not an iges file\n')
        self.assertFileError(p, 1, ymport.iges, p)

    def testTetgenFilesReadThenPolyhedraMissing(self):
        # TetGen: .node '<points> <dim> <attrs> <markers>' then '<i> x y z ...'; .ele '<tets> <nodes per tet> <attr>'
        node = self.write('m.node', '# comment\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0  # a comment\n4 0 0 1\n')
        ele = self.write('m.ele', '1 4 0\n1 1 2 3 4\n')
        with self.assertRaisesRegex(NotImplementedError, r'yade\.ymport\.ele needs polyhedra'):
            ymport.ele(node, ele)
        bad = self.write('bad.ele', '2 4 0\n1 1 2 3 4\n2 1 2 3 5\n')
        self.assertFileError(bad, 3, ymport.ele, node, bad)
        bad = self.write('bad.node', '4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 one 0\n4 0 0 1\n')
        self.assertFileError(bad, 4, ymport.ele, bad, ele)
        short = self.write('short.node', '4 3 0 0\n1 0 0 0\n')
        with self.assertRaisesRegex(ValueError, '4 points announced, 1 found'):
            ymport.ele(short, ele)


class TestGengeoFile(_FilesTest):
    geo = ('LSMGeometry 1.2\nBoundingBox -1 -1 -1 1 1 1\nPeriodicBoundaries 0 0 0\nDimension 3D\nBeginParticles\nSimple\n2\n'
           '0.5 0 0 0.25 0 1\n0 0.5 0 0.125 1 1\nEndParticles\nBeginConnect\n1\n0 1 0\nEndConnect\n')

    def testColumnsOrientationShiftScale(self):
        p = self.write('p.geo', self.geo)
        bs = ymport.gengeoFile(p, shift=(0, 0, 1), scale=2, orientation=Quaternion((0, 0, 1), math.pi / 2), color=(1, 0, 0))
        self.assertEqual(len(bs), 2)
        self.assertVec(bs[0].state.pos, (0, 1, 1))
        self.assertVec(bs[1].state.pos, (-1, 0, 1))
        self.assertEqual([b.shape.radius for b in bs], [.5, .25])
        self.assertEqual(bs[0].shape.color, Vector3(1, 0, 0))
        self.assertEqual([b.state.pos for b in ymport.gengeoFile(p)], [Vector3(.5, 0, 0), Vector3(0, .5, 0)])

    @unittest.skipUnless(gengeo, 'needs the GenGeo library (python3-gengeo)')
    def testFromTheGengeoLibraryAndItsFile(self):
        mn, mx = gengeo.Vector3(0, 0, 0), gengeo.Vector3(2, 2, 2)
        stdout = os.dup(1)  # the library prints its progress on the process's stdout
        try:
            with open(os.devnull, 'w') as null:
                os.dup2(null.fileno(), 1)
                table = gengeo.MNTable3D(mn, mx, 1.25, 1)
                gengeo.InsertGenerator3D(.2, .5, 1000, 100, 1e-6).generatePacking(gengeo.BoxWithPlanes3D(mn, mx), table, 0, 1)
        finally:
            os.dup2(stdout, 1)
            os.close(stdout)
        ref = [((s.Centre().X(), s.Centre().Y(), s.Centre().Z()), s.Radius()) for s in table.getSphereListFromGroup(0)]
        self.assertGreater(len(ref), 3)
        bs = ymport.gengeo(table, shift=(1, 0, 0), scale=2, color=(0, 1, 0))
        self.assertSpheres(bs,
                         [(Vector3(2 * x + 1, 2 * y, 2 * z), 2 * r) for (x, y, z), r in ref])
        self.assertEqual(bs[0].shape.color, Vector3(0, 1, 0))
        # the library's own .geo file (10 significant digits)
        p = self.path('table.geo')
        table.write(p, 1)
        bs = ymport.gengeoFile(p)
        self.assertEqual(len(bs), len(ref))
        for b, (c, r) in zip(bs, ref):
            self.assertVec(b.state.pos, c, places=8)
            self.assertAlmostEqual(b.shape.radius, r, places=8)
        with self.assertRaisesRegex(TypeError, 'MNTable3D'):
            ymport.gengeo(object())

    def testBadInput(self):
        p = self.write('few.geo', self.geo.replace('Simple\n2\n', 'Simple\n3\n'))
        with self.assertRaisesRegex(ValueError, '3 particles announced, 2 found'):
            ymport.gengeoFile(p)
        p = self.write('nohdr.geo', '0 0 0 1\n')
        with self.assertRaisesRegex(ValueError, 'no "BeginParticles"'):
            ymport.gengeoFile(p)
        p = self.write('bad.geo', self.geo.replace('0 0.5 0 0.125', '0 0.5 0 r'))
        self.assertFileError(p, 9, ymport.gengeoFile, p)


class TestBadInput(_FilesTest):
    def testMissingFileNamesIt(self):
        p = self.path('nonexistent.file')
        for call in (ymport.text, ymport.textExt, ymport.textFacets, ymport.stl, ymport.gmsh, ymport.gts, ymport.unv, ymport.iges,
                     ymport.gengeoFile, lambda f: ymport.ele(f, f), lambda f: export.text2vtk(f, self.path('o.vtk'))):
            with self.assertRaises(FileNotFoundError) as cm:
                call(p)
            self.assertIn(p, str(cm.exception))

    def testMalformedLineNamesFileAndLine(self):
        p = self.write('s.txt', '# header\n0 0 0 1\n1 2 x 4\n')
        e = self.assertFileError(p, 3, ymport.text, p)
        self.assertIn("'x'", str(e))
        p = self.write('s.txt', '0 0 0 1\n\n1 2 3\n')
        self.assertFileError(p, 3, ymport.text, p)
        p = self.write('s.txt', '0 0 0 -1\n')
        self.assertFileError(p, 1, ymport.text, p)
        p = self.write('s.txt', '0 0 0 1\n0 inf 0 1\n0 0 0 nan\n')
        self.assertFileError(p, 2, ymport.text, p)
        p = self.write('b.txt', b'0 0 0 1\n\x89PNG\xff\xfe\n', 'wb')
        e = self.assertFileError(p, 2, ymport.text, p)
        self.assertIn('not a text file', str(e))
        self.assertFileError(p, 2, ymport.unv, p)
        p = self.write('m.txt', '0 0 0 1 1.5\n')
        self.assertFileError(p, 1, ymport.textExt, p, 'x_y_z_r_matId')
        p = self.write('f.txt', '0 0 0 1 0 0 2 0 0\n')
        self.assertFileError(p, 1, ymport.textFacets, p)
        p = self.write('t.stl', 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n'
                       'endsolid\n')
        self.assertFileError(p, 7, ymport.stl, p)
        p = self.write('u.stl', 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n')
        with self.assertRaisesRegex(ValueError, 'ends inside a facet'):
            ymport.stl(p)
        p = self.write('g.stl', b'\x00\x01' * 100, 'wb')
        with self.assertRaisesRegex(ValueError, 'not an STL file'):
            ymport.stl(p)
        p = self.write('s.stl', b'solid x\n\xff\xfe' * 20, 'wb')
        with self.assertRaisesRegex(ValueError, 'neither text .* nor binary STL of the right size'):
            ymport.stl(p)

    def testUnknownFormat(self):
        p = self.write('s.txt', '0 0 0 1\n')
        for call in (ymport.textExt, ymport.textFacets, export.textExt):
            with self.assertRaisesRegex(ValueError, "unknown format 'x_y_z'"):
                call(p if call is not export.textExt else self.path('new.txt'), format='x_y_z')
        self.assertFalse(os.path.exists(self.path('new.txt')))
        p = self.write('e.txt', '#format x_y_z_r_colour\n0 0 0 1 2\n')
        self.assertFileError(p, 1, export.text2vtk, p, self.path('o.vtk'))

    def testMissingFeaturesSaySo(self):
        for call, name, feature in ((lambda: ymport.textPolyhedra('f', 0), 'ymport.textPolyhedra', 'polyhedra'),
                                    (lambda: export.textPolyhedra('f'), 'export.textPolyhedra', 'polyhedra'),
                                    (lambda: export.VTKExporter('f'), 'export.VTKExporter', 'VTK output'),
                                    (lambda: export.VTKWriter('f'), 'export.VTKWriter', 'VTK output')):
            with self.assertRaises(NotImplementedError) as cm:
                call()
            self.assertRegex(str(cm.exception), r'^yade\.%s needs .*%s.*, which (is|are) not available in this version yet\.'
                             % (name, feature))
            self.assertEqual(' are ' in str(cm.exception), feature == 'polyhedra', str(cm.exception))


class TestVtkAndGmsh(_FilesTest):
    def _spheres(self):
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((.5, .25, 0), .25), utils.sphere((3, 0, 0), 1),
                         utils.sphere((-3, 0, 0), 1)])
        p = self.path('s.txt')
        export.textExt(p, 'x_y_z_r_attrs', comment='a few\n#id x2', attrs=['b.id', 'b.state.pos[0]*2'])
        return p

    def testText2vtkLegacyFormat(self):
        p, out = self._spheres(), self.path('s.vtk')
        export.text2vtk(p, out, comment='my spheres')
        with open(out) as f:
            lines = f.read().splitlines()
        # legacy VTK: version line, title, ASCII, dataset, then the points and their cells
        self.assertEqual(lines[:6], ['# vtk DataFile Version 3.0', 'my spheres', 'ASCII', 'DATASET UNSTRUCTURED_GRID',
                                     'POINTS 4 double', '0.0 0.0 0.0'])
        self.assertEqual(lines[9:20], ['CELLS 4 8', '1 0', '1 1', '1 2', '1 3', 'CELL_TYPES 4', '1', '1', '1', '1', 'POINT_DATA 4'])
        self.assertEqual(lines[20:22], ['SCALARS radius double 1', 'LOOKUP_TABLE default'])
        if meshio is None:
            self.skipTest('meshio is not installed')
        m = meshio.read(out)
        self.assertEqual(m.points.tolist(), [[0, 0, 0], [.5, .25, 0], [3, 0, 0], [-3, 0, 0]])
        self.assertEqual(m.cells[0].type, 'vertex')
        self.assertEqual(sorted(m.point_data), ['id', 'radius', 'x2'])
        self.assertEqual(m.point_data['radius'].ravel().tolist(), [1, .25, 1, 1])
        self.assertEqual(m.point_data['x2'].ravel().tolist(), [0, 1, 6, -6])

    def testText2vtkSection(self):
        p, out = self._spheres(), self.path('c.vtk')
        # the plane x=0.5 (normal given unnormalised) cuts sphere 0 at distance .5 and sphere 1 through its centre,
        # not spheres 2 and 3 (at distances 2.5 and -3.5)
        export.text2vtkSection(p, out, point=(.5, 7, 7), normal=(2, 0, 0))
        with open(out) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[4:7], ['POINTS 2 double', '0.5 0.0 0.0', '0.5 0.25 0.0'])
        i = lines.index('SCALARS radius double 1')
        self.assertAlmostEqual(float(lines[i + 2]), math.sqrt(1 - .25), places=15)
        self.assertEqual(float(lines[i + 3]), .25)
        i = lines.index('SCALARS id double 1')
        self.assertEqual(lines[i + 2:i + 4], ['0.0', '1.0'])
        # an oblique plane, normal (1,1,0)/sqrt(2): signed distances -.85/sqrt(2), -.1/sqrt(2) and 2.15/sqrt(2)
        export.text2vtkSection(p, out, point=(.5, .35, 0), normal=(1, 1, 0))
        with open(out) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[4], 'POINTS 2 double')
        self.assertVec([float(x) for x in lines[5].split()], (.425, .425, 0))
        self.assertVec([float(x) for x in lines[6].split()], (.55, .3, 0))
        i = lines.index('SCALARS radius double 1')
        self.assertAlmostEqual(float(lines[i + 2]), math.sqrt(1 - .85 ** 2 / 2), places=14)
        self.assertAlmostEqual(float(lines[i + 3]), math.sqrt(.25 ** 2 - .1 ** 2 / 2), places=14)
        with self.assertRaisesRegex(ValueError, 'normal'):
            export.text2vtkSection(p, out, (0, 0, 0), (0, 0, 0))

    def testGmshGeoIsClosedSpheres(self):
        O.bodies.append([utils.sphere((1, 2, 3), .5, mask=1), utils.sphere((0, 0, 0), .2, mask=2),
                         utils.sphere((5, 0, 0), 1, mask=1)])
        p = self.path('s.geo')
        self.assertEqual(export.gmshGeo(p, comment='test', mask=1), 2)
        with open(p) as f:
            text = f.read()
        self.assertTrue(text.startswith('// test\n'))
        ent = {}
        for line in text.splitlines():
            if line.startswith('//'):
                continue
            head, _, body = line.partition(' = {')
            kind, _, num = head.rpartition('(')
            ent.setdefault(kind, {})[int(num.rstrip(')'))] = [float(x) for x in body.rstrip('};').split(',')]
        self.assertEqual([len(ent[k]) for k in ('Point', 'Circle', 'Line Loop', 'Ruled Surface', 'Surface Loop', 'Volume')],
                         [14, 24, 16, 16, 2, 2])
        # accuracy: 1/10 of the smallest diameter exported
        self.assertTrue(all(v[3] == .1 for v in ent['Point'].values()))
        centres = {1: (Vector3(1, 2, 3), .5), 2: (Vector3(5, 0, 0), 1)}
        point = {k: Vector3(*v[:3]) for k, v in ent['Point'].items()}
        for k, (c, r) in centres.items():
            self.assertEqual(point[7 * (k - 1) + 1], c)
        arcs = {}
        for k, (a, m, b) in ent['Circle'].items():  # quarter circles about a sphere centre
            c, r = centres[(k - 1) // 12 + 1]
            self.assertEqual(point[m], c)
            self.assertAlmostEqual((point[a] - c).norm(), r, places=14)
            self.assertAlmostEqual((point[b] - c).norm(), r, places=14)
            self.assertAlmostEqual((point[a] - point[b]).norm(), r * math.sqrt(2), places=14)
            arcs[k] = (int(a), int(b))
        used = {}
        for k, loop in ent['Line Loop'].items():  # closed loops, each arc once each way over the sphere
            ends = [arcs[int(a)] if a > 0 else arcs[-int(a)][::-1] for a in loop]
            self.assertEqual([e[1] for e in ends], [e[0] for e in ends[1:] + ends[:1]], 'loop %d not closed' % k)
            for a in loop:
                used.setdefault(abs(int(a)), []).append(a > 0)
            c = centres[(k - 1) // 8 + 1][0]
            n = (point[ends[1][0]] - point[ends[0][0]]).cross(point[ends[2][0]] - point[ends[1][0]])
            self.assertGreater(n.dot(point[ends[0][0]] - c), 0, 'loop %d does not face outwards' % k)
        self.assertEqual(sorted(used), list(range(1, 25)))
        self.assertTrue(all(sorted(v) == [False, True] for v in used.values()))
        self.assertEqual(ent['Surface Loop'], {1: list(range(1, 9)), 2: list(range(9, 17))})
        self.assertEqual(ent['Volume'], {1: [1], 2: [2]})
        export.gmshGeo(p, accuracy=.05)
        with open(p) as f:
            self.assertIn('Point(1) = {1.0, 2.0, 3.0, 0.05};', f.read())

    @unittest.skipUnless(shutil.which('gmsh') and meshio, 'needs gmsh and meshio')
    def testGmshMeshesTheGeoFile(self):
        # GMSH itself reads the file and fills each sphere with tetrahedra
        O.bodies.append([utils.sphere((1, 2, 3), .5), utils.sphere((0, 0, 0), .25)])
        p, out = self.path('s.geo'), self.path('s.msh')
        export.gmshGeo(p, accuracy=.1)
        r = subprocess.run(['gmsh', '-3', p, '-o', out, '-format', 'msh22'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertNotIn('Error', r.stdout)
        with contextlib.redirect_stdout(io.StringIO()):  # meshio 5's msh reader prints an empty line
            m = meshio.read(out)
        tets = numpy.concatenate([c.data for c in m.cells if c.type == 'tetra'])
        a, b, c, d = (m.points[tets[:, i]] for i in range(4))
        volume = abs(numpy.einsum('ij,ij->i', numpy.cross(b - a, c - a), d - a)).sum() / 6
        self.assertAlmostEqual(volume / (4 / 3. * math.pi * (.5 ** 3 + .25 ** 3)), 1, delta=.03)
        near = [min(numpy.linalg.norm(p - numpy.array(cen)) - rad for cen, rad in (((1, 2, 3), .5), ((0, 0, 0), .25)))
                for p in m.points[numpy.unique(tets)]]
        self.assertLess(max(near), 1e-9)  # every node in one of the spheres


class TestSignatures(unittest.TestCase):
    # copied from the documentation (sections 2.4.2 and 2.4.18)
    documented = {
        ymport.ele: '(nodeFileName, eleFileName, shift=(0, 0, 0), scale=1.0, **kw)',
        ymport.gengeo: '(mntable, shift=Vector3(0, 0, 0), scale=1.0, **kw)',
        ymport.gengeoFile: "(fileName='file.geo', shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw)",
        ymport.gmsh: "(meshfile='file.mesh', shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw)",
        ymport.gts: '(meshfile, shift=Vector3(0, 0, 0), scale=1.0, **kw)',
        ymport.iges: '(fileName, shift=(0, 0, 0), scale=1.0, returnConnectivityTable=False, **kw)',
        ymport.stl: '(file, dynamic=None, fixed=True, wire=True, color=None, highlight=False, noBound=False, material=-1, '
                    'scale=1.0, shift=Vector3(0, 0, 0))',
        ymport.text: '(fileName, shift=Vector3(0, 0, 0), scale=1.0, **kw)',
        ymport.textClumps: '(fileName, shift=Vector3(0, 0, 0), discretization=0, orientation=Quaternion((1, 0, 0), 0), '
                           'scale=1.0, **kw)',
        ymport.textExt: "(fileName, format='x_y_z_r', shift=Vector3(0, 0, 0), scale=1.0, attrs=[], **kw)",
        ymport.textFacets: "(fileName, format='x1_y1_z1_x2_y2_z2_x3_y3_z3', shift=Vector3(0, 0, 0), scale=1.0, attrs=[], **kw)",
        ymport.textPolyhedra: '(fileName, material, shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw)',
        ymport.unv: '(fileName, shift=(0, 0, 0), scale=1.0, returnConnectivityTable=False, **kw)',
        export.gmshGeo: "(filename, comment='', mask=-1, accuracy=-1)",
        export.text: '(filename, mask=-1)',
        export.text2vtk: "(inFileName, outFileName, comment='comment')",
        export.text2vtkSection: '(inFileName, outFileName, point, normal=(1, 0, 0))',
        export.textClumps: "(filename, format='x_y_z_r_clumpId', comment='', mask=-1)",
        export.textExt: "(filename, format='x_y_z_r', comment='', mask=-1, attrs=[])",
        export.textPolyhedra: "(fileName, comment='', mask=-1, explanationComment=True, attrs=[])",
    }

    def testAsDocumented(self):
        import inspect
        for f, sig in self.documented.items():
            self.assertEqual(str(inspect.signature(f)).replace(' ', ''), sig.replace(' ', ''), f.__qualname__)
        self.assertEqual(sorted(ymport.__all__), sorted(f.__name__ for f in self.documented if f.__module__ == 'yade.ymport'))


class TestModulesInScripts(unittest.TestCase):
    def testImportFromAScript(self):
        from yade.tests.test_cli import runYade
        rc, out, err = runYade(['-n', '-x', '@script'], script='''
            from yade import export, ymport
            import yade
            O.bodies.append(sphere((1, 2, 3), .5))
            export.text('spheres.txt')
            b = ymport.text('spheres.txt')[0]
            print('OK', b.state.pos, b.shape.radius, [n for m in (export, ymport) for n in m.__all__ if not hasattr(m, n)])
        ''')
        self.assertEqual(rc, 0, err)
        self.assertIn("OK Vector3(1,2,3) 0.5 []", out)


examples = os.path.join(getattr(config, 'sourceDir', ''), 'examples', 'test')


def runExample(path, more):
    """Run the example (its own __file__) followed by the code *more*; the lines 'CHECK name value' it prints."""
    from yade.tests.test_cli import runYade
    path = os.path.join(examples, path)
    rc, out, err = runYade(['-n', '-x', '@script'], script='__file__ = %r\nexec(compile(open(__file__).read(), __file__, "exec"))\n'
                           % path + textwrap.dedent(more))
    if rc:
        raise AssertionError('%s failed (status %d):\n%s' % (path, rc, err))
    return dict(line[6:].split(' ', 1) for line in out.splitlines() if line.startswith('CHECK '))


@unittest.skipUnless(os.path.isdir(examples), 'the examples are not next to this build')
class TestExamples(unittest.TestCase):
    def testUnvRead(self):
        # the facets of the unv plate (4 triangles of a 2 x 2 square at z=0) hold the spheres falling on them
        got = runExample('unv-read/unvRead.py', """
            O.run(6000, True)
            print('CHECK bodies', [type(b.shape).__name__ for b in O.bodies])
            print('CHECK spheres', ' '.join('%.6f %.6f %.6f' % tuple(b.state.pos) for b in O.bodies if isinstance(b.shape, Sphere)))
        """)
        self.assertEqual(got['bodies'], str(['Facet'] * 4 + ['Sphere'] * 3))
        pos = [float(x) for x in got['spheres'].split()]
        for i, x in enumerate((-.5, 0, .5)):
            self.assertAlmostEqual(pos[3 * i], x, places=6)
            self.assertAlmostEqual(pos[3 * i + 1], x / 2, places=6)
            self.assertAlmostEqual(pos[3 * i + 2], .1, delta=1e-3)  # resting on the plate: the radius above it

    def testExportTextExample(self):
        # the example the documentation names for text2vtk and text2vtkSection runs, and writes what it says
        got = runExample('paraview-spheres-solid-section/export_text.py', """
            print('CHECK spheres', len(O.bodies))
            print('CHECK rows', len([l for l in open('spheres.txt') if not l.startswith('#')]))
            print('CHECK cut', len([b for b in O.bodies if abs(b.state.pos[2]) < b.shape.radius]))
            print('CHECK vtk', open('spheres.vtk').read().splitlines()[4])
            print('CHECK section', open('section.vtk').read().splitlines()[4])
        """)
        n = int(got['spheres'])
        self.assertGreater(n, 100)
        self.assertEqual(int(got['rows']), n)
        self.assertEqual(got['vtk'], 'POINTS %d double' % n)
        self.assertEqual(got['section'], 'POINTS %s double' % got['cut'])
        self.assertLess(int(got['cut']), n)


if __name__ == '__main__':
    unittest.main()
