"""Import geometry from various formats ('import' is python keyword, hence the name 'ymport').

Every function returns a list of bodies (made with :func:`yade.utils.sphere` or :func:`yade.utils.facet`, which get
the unused keyword arguments) ready for ``O.bodies.append``. Coordinates read from a file become
``orientation*(p*scale)+shift`` (the functions without *orientation*: ``p*scale+shift``); radii are multiplied by
*scale*. A missing file raises the usual ``FileNotFoundError`` naming it; a malformed file raises ``ValueError``
starting with ``file:line:``.
"""
import math
import struct
import warnings

from yade import utils
from yade.minieigenHP import Quaternion, Vector3

__all__ = ['text', 'textExt', 'textClumps', 'textFacets', 'textPolyhedra', 'stl', 'gts', 'gmsh', 'gengeoFile', 'gengeo',
           'unv', 'iges', 'ele']

# default of the 'attrs' arguments; never filled (a caller who wants the attributes passes his own list)
_NOATTRS = []


def _missing(function, feature, are=True, hint=''):
    """The error of a function whose feature (plural if *are*) this version does not have yet."""
    return NotImplementedError('yade.%s needs %s, which %s not available in this version yet.%s'
                               % (function, feature, 'are' if are else 'is', hint and ' ' + hint))


# --- reading helpers (shared with yade.export) ---

def _textLines(fileName):
    """(line number, text) of each line of a text file; bytes that are not UTF-8 text are an error naming the line."""
    with open(fileName, 'rb') as f:
        for n, raw in enumerate(f, 1):
            try:
                yield n, raw.decode('utf-8')
            except UnicodeDecodeError:
                raise _fileError(fileName, n, 'not a text file (bytes that are not UTF-8 text).') from None


def _dataLines(fileName, comment='#'):
    """(line number, tokens) of every line that is neither blank nor a comment (text after *comment* is dropped)."""
    for n, line in _textLines(fileName):
        if comment:
            line = line.split(comment, 1)[0]
        tokens = line.split()
        if tokens:
            yield n, tokens


def _fileError(fileName, lineNo, message):
    return ValueError('%s:%d: %s' % (fileName, lineNo, message))


def _number(fileName, lineNo, token, kind=float):
    """*token* as a finite float (Fortran's 1.0D+00 accepted) or an int, else a ValueError naming the file and line."""
    try:
        value = kind(token.replace('D', 'E').replace('d', 'e')) if kind is float else kind(token)
    except ValueError:
        value = None
    if value is None or not math.isfinite(value):
        what = 'a (finite) number' if kind is float else 'an integer'
        raise _fileError(fileName, lineNo, 'expected %s, got %r.' % (what, token))
    return value


def _numbers(fileName, lineNo, tokens, count, what, kind=float):
    """The first *count* tokens as numbers; fewer tokens are an error describing the expected *what*."""
    if len(tokens) < count:
        raise _fileError(fileName, lineNo, 'expected %d columns (%s), got %d.' % (count, what, len(tokens)))
    return [_number(fileName, lineNo, t, kind) for t in tokens[:count]]


def _transform(shift, scale, orientation=None):
    """The map of a point read from a file to the simulation: orientation*(p*scale)+shift."""
    shift = Vector3(shift)
    if orientation is None:
        return lambda p: Vector3(p) * scale + shift
    orientation = Quaternion(orientation)
    return lambda p: orientation * (Vector3(p) * scale) + shift


def _facets(fileName, triangles, **kw):
    """utils.facet of each triangle (3 vertices); a triangle of zero area is skipped with a warning, and a file
    without triangles gives a warning too (e.g. a volume mesh without its surface)."""
    if not triangles:
        warnings.warn('%s: no triangles in the file; no facets created.' % fileName, stacklevel=3)
    ret = []
    for i, tri in enumerate(triangles):
        a, b, c = tri
        if (b - a).cross(c - a).norm() == 0:
            warnings.warn('%s: triangle #%d has zero area (collinear vertices); skipped.' % (fileName, i + 1), stacklevel=3)
            continue
        ret.append(utils.facet(tri, **kw))
    return ret


# --- spheres from text files ---

_SPHERE_FORMATS = ('x_y_z_r', 'x_y_z_r_matId', 'x_y_z_r_attrs')


def text(fileName, shift=Vector3(0, 0, 0), scale=1.0, **kw):
    """Load sphere coordinates from file, returns a list of corresponding bodies; that may be inserted to the
    simulation with O.bodies.append().

    :param string filename: file which has 4 colums [x, y, z, radius].
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.sphere`
    :returns: list of spheres.

    Lines starting with # are skipped
    """
    return textExt(fileName, 'x_y_z_r', shift, scale, **kw)


def textExt(fileName, format='x_y_z_r', shift=Vector3(0, 0, 0), scale=1.0, attrs=_NOATTRS, **kw):
    """Load sphere coordinates from file in a format selected by the ``format`` argument, returns a list of
    corresponding bodies; that may be inserted to the simulation with O.bodies.append().

    :param str filename: file name
    :param str format: selected input format. Supported ``'x_y_z_r'`` (default), ``'x_y_z_r_matId'``,
        ``'x_y_z_r_attrs'``
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param list attrs: attrs read from file if export.textExt(format='x_y_z_r_attrs') were used ('passed by
        reference' style): one list of the numbers after x y z r is appended for each sphere
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.sphere`
    :returns: list of spheres.

    Lines starting with # are skipped; columns past the ones of the format are ignored.
    """
    if format not in _SPHERE_FORMATS:
        raise ValueError("ymport.textExt: unknown format %r (supported: %s)." % (format, ', '.join(map(repr, _SPHERE_FORMATS))))
    xf = _transform(shift, scale)
    ret = []
    for n, tok in _dataLines(fileName):
        matId = format == 'x_y_z_r_matId'
        x, y, z, r = _numbers(fileName, n, tok, 5 if matId else 4, 'x y z r matId' if matId else 'x y z r')[:4]
        bodyKw = dict(kw, material=_number(fileName, n, tok[4], int)) if matId else kw
        if not r > 0:
            raise _fileError(fileName, n, 'the radius must be positive, got %r.' % tok[3])
        ret.append(utils.sphere(xf((x, y, z)), r * scale, **bodyKw))
        if format == 'x_y_z_r_attrs' and attrs is not _NOATTRS:
            attrs.append([_number(fileName, n, t) for t in tok[4:]])
    return ret


def textClumps(fileName, shift=Vector3(0, 0, 0), discretization=0, orientation=Quaternion((1, 0, 0), 0), scale=1.0, **kw):
    """Load clumps-members from file, insert them to the simulation.

    :param str filename: file name
    :param str format: the format is that of the file's lines (there is no argument): ``'x_y_z_r'`` (4 columns:
        all spheres of the file are one clump) or ``'x_y_z_r_clumpId'`` (5 columns, as :func:`yade.export.textClumps`
        writes: the spheres of one clumpId are one clump, the clumps in the order their ids first appear)
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param int discretization: passed to :yref:`O.bodies.appendClumped<BodyContainer.appendClumped>`
    :param Quaternion orientation: rotation of the data (about the origin, before the shift)
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.sphere`
    :returns: list of the clumps inserted, as ``[(clumpId,[memberId1,...]),...]`` (what appendClumped returns).

    Lines starting with # are skipped. The file is read whole before anything is inserted: a bad line changes nothing.
    """
    from yade import O
    xf = _transform(shift, scale, orientation)
    groups, order, columns = {}, [], None
    for n, tok in _dataLines(fileName):
        cols = 5 if len(tok) >= 5 else 4
        if columns is None:
            columns = cols
        elif cols != columns:
            raise _fileError(fileName, n, 'expected %d columns (%s) as on the first line, got %d.'
                             % (columns, 'x y z r clumpId' if columns == 5 else 'x y z r', len(tok)))
        x, y, z, r = _numbers(fileName, n, tok, 4, 'x y z r [clumpId]')
        if not r > 0:
            raise _fileError(fileName, n, 'the radius must be positive, got %r.' % tok[3])
        cid = _number(fileName, n, tok[4], int) if cols == 5 else 0
        if cid not in groups:
            groups[cid] = []
            order.append(cid)
        groups[cid].append(utils.sphere(xf((x, y, z)), r * scale, **kw))
    if not order:
        warnings.warn('%s: no spheres in the file; no clumps inserted.' % fileName, stacklevel=2)
    return [O.bodies.appendClumped(groups[c], discretization=discretization) for c in order]


_FACET_FORMATS = {  # format: (leading id column, trailing matId column)
    'x1_y1_z1_x2_y2_z2_x3_y3_z3': (False, False),
    'x1_y1_z1_x2_y2_z2_x3_y3_z3_matId': (False, True),
    'id_x1_y1_z1_x2_y2_z2_x3_y3_z3_matId': (True, True),
    'x1_y1_z1_x2_y2_z2_x3_y3_z3_attrs': (False, False),
}


def textFacets(fileName, format='x1_y1_z1_x2_y2_z2_x3_y3_z3', shift=Vector3(0, 0, 0), scale=1.0, attrs=_NOATTRS, **kw):
    """Load facet coordinates from file in a format selected by the ``format`` argument, returns a list of
    corresponding bodies; that may be inserted to the simulation with O.bodies.append().

    :param str filename: file name
    :param str format: selected input format. Supported ``'x1_y1_z1_x2_y2_z2_x3_y3_z3'`` (default),
        ``'x1_y1_z1_x2_y2_z2_x3_y3_z3_matId'``, ``'id_x1_y1_z1_x2_y2_z2_x3_y3_z3_matId'`` (the id is not used: bodies
        get their ids when appended) or ``'x1_y1_z1_x2_y2_z2_x3_y3_z3_attrs'``
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param list attrs: attrs read from file ('passed by reference' style): one list of the numbers after the 9
        coordinates is appended for each facet
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.facet`
    :returns: list of facets.

    Lines starting with # are skipped
    """
    if format not in _FACET_FORMATS:
        raise ValueError("ymport.textFacets: unknown format %r (supported: %s)." % (format, ', '.join(map(repr, _FACET_FORMATS))))
    hasId, hasMat = _FACET_FORMATS[format]
    what = format.replace('_', ' ')
    xf = _transform(shift, scale)
    ret = []
    for n, tok in _dataLines(fileName):
        need = 9 + hasId + hasMat
        if len(tok) < need:
            raise _fileError(fileName, n, 'expected %d columns (%s), got %d.' % (need, what, len(tok)))
        c = _numbers(fileName, n, tok[hasId:], 9, what)
        bodyKw = dict(kw, material=_number(fileName, n, tok[9 + hasId], int)) if hasMat else kw
        vertices = [xf(c[3 * i:3 * i + 3]) for i in range(3)]
        if (vertices[1] - vertices[0]).cross(vertices[2] - vertices[0]).norm() == 0:
            raise _fileError(fileName, n, 'the facet has zero area (collinear vertices).')
        ret.append(utils.facet(vertices, **bodyKw))
        if format.endswith('_attrs') and attrs is not _NOATTRS:
            attrs.append([_number(fileName, n, t) for t in tok[9:]])
    return ret


def textPolyhedra(fileName, material, shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw):
    """Load polyhedra from a text file (the format of export.textPolyhedra). Needs polyhedra, which are not
    available in this version yet: raises NotImplementedError."""
    raise _missing('ymport.textPolyhedra', 'polyhedra')


# --- triangulated surfaces ---

def _stlTriangles(fileName, data):
    """Vertices (3 tuples per triangle) of a binary or an ASCII STL file's content *data* (bytes)."""
    if len(data) >= 84:
        count = struct.unpack_from('<I', data, 80)[0]
        if len(data) == 84 + 50 * count:  # binary, even when the header starts with 'solid' (many writers do so)
            tris = []
            for i in range(count):
                v = struct.unpack_from('<12f', data, 84 + 50 * i)
                tris.append((v[3:6], v[6:9], v[9:12]))
            return tris
    if not data.lstrip().startswith(b'solid'):
        raise ValueError('%s: not an STL file (neither "solid ..." text nor binary with %s triangles).'
                         % (fileName, 'a matching number of' if len(data) >= 84 else 'a header and'))
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError:
        raise ValueError('%s: starts with "solid" but is neither text (ASCII STL) nor binary STL of the right size.'
                         % fileName) from None
    tris, current = [], None
    for n, line in enumerate(text.splitlines(), 1):
        tok = line.split()
        if not tok:
            continue
        key = tok[0].lower()
        if key == 'facet':
            if current is not None:
                raise _fileError(fileName, n, '"facet" before the "endfacet" of the previous one.')
            current = []
        elif key == 'vertex':
            if current is None:
                raise _fileError(fileName, n, '"vertex" outside of a facet.')
            current.append(tuple(_numbers(fileName, n, tok[1:], 3, 'vertex x y z')))
        elif key == 'endfacet':
            if current is None or len(current) != 3:
                raise _fileError(fileName, n, 'a facet needs 3 vertices, got %d.' % len(current or []))
            tris.append(tuple(current))
            current = None
        elif key not in ('solid', 'endsolid', 'outer', 'endloop'):
            raise _fileError(fileName, n, 'unexpected %r in ASCII STL.' % tok[0])
    if current is not None:
        raise ValueError('%s: the file ends inside a facet.' % fileName)
    return tris


def stl(file, dynamic=None, fixed=True, wire=True, color=None, highlight=False, noBound=False, material=-1, scale=1.0,
        shift=Vector3(0, 0, 0)):
    """Import a .stl geometry (ASCII or binary) in the form of a set of :yref:`Facet`-shaped bodies.

    :param string file: the .stl file serving as geometry input
    :param bool dynamic: controls :yref:`Body.dynamic`
    :param bool fixed: controls :yref:`Body.dynamic` (with fixed = True imposing Body.dynamic = False) if *dynamic*
        attribute is not given
    :param bool wire: rendering option, passed to :yref:`Facet.wire`
    :param color: rendering option, passed to :yref:`Facet.color`
    :param bool highlight: rendering option, passed to :yref:`Facet.highlight`
    :param bool noBound: sets :yref:`Body.bounded` to False if True, preventing collision detection
    :param material: defines material properties, see *Defining materials* for usage
    :param float scale: scaling factor to e.g. dilate the geometry if > 1
    :param Vector3 shift: for translating the geometry
    :returns: a corresponding list of :yref:`Facet`-shaped bodies (triangles of zero area are skipped with a warning)
    """
    with open(file, 'rb') as f:
        data = f.read()
    xf = _transform(shift, scale)
    tris = [tuple(xf(v) for v in t) for t in _stlTriangles(file, data)]
    return _facets(file, tris, dynamic=dynamic, fixed=fixed, wire=wire, color=color, highlight=highlight, noBound=noBound,
                   material=material)


def _gtsTriangles(fileName):
    """Vertices (3 tuples per face) of a GTS surface file: a line 'nv ne nf [class names]', then nv vertices
    'x y z', ne edges 'v1 v2' and nf faces 'e1 e2 e3' (1-based numbers of vertices and edges); text after # is a
    comment. A face's corners are ordered as the GTS library does: the other end of e1, the vertex e1 shares with e2,
    the other end of e2."""
    lines = _dataLines(fileName)
    first = next(lines, None)
    if first is None:
        raise ValueError('%s: empty file; a GTS file starts with "vertices edges faces".' % fileName)
    n, tok = first
    counts = _numbers(fileName, n, tok, 3, 'numbers of vertices, edges and faces', int)
    sections = []
    for count, name, what, width, kind in zip(counts, ('vertices', 'edges', 'faces'), ('x y z', 'v1 v2', 'e1 e2 e3'), (3, 2, 3),
                                              (float, int, int)):
        entries = []
        for _ in range(count):
            entry = next(lines, None)
            if entry is None:
                raise ValueError('%s: %d %s announced, the file ends after %d.' % (fileName, count, name, len(entries)))
            entries.append((entry[0], _numbers(fileName, entry[0], entry[1], width, what, kind)))
        sections.append(entries)
    vertices, edges, faces = sections

    def item(table, i, n, what):
        if not 1 <= i <= len(table):
            raise _fileError(fileName, n, '%s number %d out of range 1..%d.' % (what, i, len(table)))
        return table[i - 1][1]

    for n, ends in edges:
        for i in ends:
            item(vertices, i, n, 'vertex')
    tris = []
    for n, (e1, e2, e3) in faces:
        (a, b), (c, d), (e, f) = item(edges, e1, n, 'edge'), item(edges, e2, n, 'edge'), item(edges, e3, n, 'edge')
        shared = {a, b} & {c, d}
        if len(shared) != 1 or {a, b} | {c, d} != {e, f} | shared or len({a, b, c, d}) != 3:
            raise _fileError(fileName, n, 'edges %d %d %d do not form a triangle.' % (e1, e2, e3))
        v = shared.pop()
        corners = (a if b == v else b, v, c if d == v else d)
        tris.append(tuple(vertices[i - 1][1] for i in corners))
    return tris


def gts(meshfile, shift=Vector3(0, 0, 0), scale=1.0, **kw):
    """Read given meshfile in gts format (the text file of the GNU Triangulated Surface library; the library itself
    is not needed).

    :param string meshfile: name of the input file.
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.facet`
    :returns: list of facets.
    """
    xf = _transform(shift, scale)
    return _facets(meshfile, [tuple(xf(v) for v in t) for t in _gtsTriangles(meshfile)], **kw)


# entity counts of the sections of a .mesh file that are read; every other section's entries are skipped
_MESH_CELLS = {'Triangles': 3, 'Quadrilaterals': 4}


def _meshSections(fileName):
    """Dimension, vertices and cells ({keyword: [(line, node numbers)]}) of an INRIA/Medit .mesh file (ASCII)."""
    dim, vertices, cells = 3, [], {k: [] for k in _MESH_CELLS}
    lines = _dataLines(fileName)
    ended = False
    for n, tok in lines:
        key = tok[0]
        if key == 'End':
            ended = True
            break
        if key == '$MeshFormat':
            raise _fileError(fileName, n, "this is GMSH's own .msh format; ymport.gmsh reads the .mesh format "
                             '(INRIA/Medit), which GMSH also writes (File > Export, *.mesh).')
        if not key[0].isalpha():
            raise _fileError(fileName, n, 'expected a keyword (Vertices, Triangles, ...), got %r.' % key)
        args = tok[1:]
        if not args:  # the value or count is on the next line
            nxt = next(lines, None)
            if nxt is None:
                raise ValueError('%s: the file ends after %r.' % (fileName, key))
            n, args = nxt
        if key == 'MeshVersionFormatted':
            continue
        if key == 'Dimension':
            dim = _number(fileName, n, args[0], int)
            if dim not in (2, 3):
                raise _fileError(fileName, n, 'Dimension must be 2 or 3, got %d.' % dim)
            continue
        count = _number(fileName, n, args[0], int)
        for _ in range(count):
            entry = next(lines, None)
            if entry is None:
                raise ValueError('%s: the file ends inside the %s section (%d entries announced).' % (fileName, key, count))
            n, tok = entry
            if key == 'Vertices':
                c = _numbers(fileName, n, tok, dim, 'vertex coordinates')
                vertices.append((c + [0.0])[:3])
            elif key in _MESH_CELLS:
                cells[key].append((n, _numbers(fileName, n, tok, _MESH_CELLS[key], key[:-1].lower() + ' vertices', int)))
    if not ended:
        warnings.warn('%s: no "End" keyword; the file may be truncated.' % fileName, stacklevel=3)
    return vertices, cells


def gmsh(meshfile='file.mesh', shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw):
    """Imports geometry from .mesh file (the INRIA/Medit ASCII format, written e.g. by GMSH) and creates facets.

    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param quaternion orientation: orientation of the imported mesh
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.facet`
    :returns: list of facets forming the specimen.

    Each of the ``Triangles`` gives a facet, each of the ``Quadrilaterals`` two (split along its diagonal 1-3);
    the other sections (edges, volume elements, normals, ...) are skipped.
    """
    vertices, cells = _meshSections(meshfile)
    xf = _transform(shift, scale, orientation)
    points = [xf(v) for v in vertices]

    def corner(n, i):
        if not 1 <= i <= len(points):
            raise _fileError(meshfile, n, 'vertex number %d out of range 1..%d.' % (i, len(points)))
        return points[i - 1]

    tris = []
    for n, (a, b, c) in cells['Triangles']:
        tris.append((corner(n, a), corner(n, b), corner(n, c)))
    for n, (a, b, c, d) in cells['Quadrilaterals']:
        tris += [(corner(n, a), corner(n, b), corner(n, c)), (corner(n, a), corner(n, c), corner(n, d))]
    return _facets(meshfile, tris, **kw)


# I-DEAS element types (FE descriptor ids) of beams, which have an extra record before their nodes
_UNV_BEAMS = (11, 21, 22, 23, 24)


def _unvDatasets(fileName):
    """(dataset number, [(line number, tokens)]) of each dataset (between two lines '-1') of a universal file."""
    lines = [(n, line.split()) for n, line in _textLines(fileName)]
    i = 0
    while i < len(lines):
        n, tok = lines[i]
        i += 1
        if not tok:
            continue
        if tok != ['-1']:
            raise _fileError(fileName, n, 'expected "-1" (the start of a dataset), got %r.' % ' '.join(tok))
        while i < len(lines) and not lines[i][1]:
            i += 1
        if i == len(lines):
            raise ValueError('%s: the file ends after a dataset start "-1".' % fileName)
        number = _number(fileName, lines[i][0], lines[i][1][0], int)
        i += 1
        records = []
        while i < len(lines) and lines[i][1] != ['-1']:
            if lines[i][1]:
                records.append(lines[i])
            i += 1
        if i == len(lines):
            raise ValueError('%s: dataset %d (from line %d) has no closing "-1".' % (fileName, number, n))
        i += 1
        yield number, records


def _unvMesh(fileName):
    """Nodes ({label: (x,y,z)}, in file order) and triangles ([(line of the node labels, 3 labels)]) of a universal file."""
    nodes, tris = {}, []
    for number, recs in _unvDatasets(fileName):
        if number == 2411:
            if len(recs) % 2:
                raise _fileError(fileName, recs[-1][0], 'dataset 2411: a node needs 2 records (label ..., x y z).')
            for (n1, t1), (n2, t2) in zip(recs[0::2], recs[1::2]):
                nodes[_numbers(fileName, n1, t1, 4, 'node label, coordinate systems, color', int)[0]] = \
                    tuple(_numbers(fileName, n2, t2, 3, 'node x y z'))
        elif number == 2412:
            i = 0
            while i < len(recs):
                n, tok = recs[i]
                label, fe, _, _, _, count = _numbers(fileName, n, tok, 6, 'element label, FE descriptor, physical and '
                                                     'material property, color, number of nodes', int)
                i += 2 if fe in _UNV_BEAMS else 1
                ids, first = [], recs[i][0] if i < len(recs) else n
                while len(ids) < count:
                    if i == len(recs):
                        raise _fileError(fileName, n, 'dataset 2412: element %d lists fewer than its %d nodes.' % (label, count))
                    ids += [_number(fileName, recs[i][0], t, int) for t in recs[i][1]]
                    i += 1
                if count == 3 and fe not in _UNV_BEAMS:
                    tris.append((first, ids[0], ids[1], ids[2]))
    return nodes, tris


def _connectivity(fileName, nodes, elements, shift, scale, returnConnectivityTable, **kw):
    """Facets of *elements* ([(line, node key, key, key)]) over *nodes* ({key: (x,y,z)}), and optionally the table:
    the list of transformed node coordinates and the elements as 0-based indices in it."""
    xf = _transform(shift, scale)
    index = {k: i for i, k in enumerate(nodes)}
    points = [xf(p) for p in nodes.values()]
    table = []
    for n, *keys in elements:
        for k in keys:
            if k not in index:
                raise _fileError(fileName, n, 'the element refers to node %d, which is not in the file.' % k)
        table.append(tuple(index[k] for k in keys))
    facets = _facets(fileName, [tuple(points[i] for i in e) for e in table], **kw)
    return (facets, points, table) if returnConnectivityTable else facets


def unv(fileName, shift=(0, 0, 0), scale=1.0, returnConnectivityTable=False, **kw):
    """Import geometry from unv file, return list of created facets.

    :param string fileName: name of unv file
    :param (float,float,float)|Vector3 shift: (X,Y,Z) parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.facet`
    :param bool returnConnectivityTable: if True, apart from facets returns also list of (x,y,z) nodes coordinates
        and elements (list of (id1,id2,id3) element nodes ids, 0-based indices in the list of nodes). If False
        (default), returns only facets

    The nodes are read from dataset 2411, the elements from dataset 2412: every element of 3 nodes (the linear
    triangles) becomes a facet; beams, quadrilaterals, volumes and the other datasets are skipped.
    """
    nodes, tris = _unvMesh(fileName)
    return _connectivity(fileName, nodes, tris, shift, scale, returnConnectivityTable, **kw)


def _igesRecords(fileName):
    """Global-section delimiters and the parameter data of each entity: {DE pointer: (first line, text)}."""
    sections = {'S': [], 'G': [], 'D': [], 'P': [], 'T': []}
    for n, line in _textLines(fileName):
        line = line.rstrip('\r\n')
        if not line.strip():
            continue
        if len(line) < 73 or line[72] not in sections:
            if len(line) >= 73 and line[72] == 'C':
                raise ValueError('%s: compressed IGES files are not supported.' % fileName)
            raise _fileError(fileName, n, 'not an IGES line (80 columns, section letter S/G/D/P/T in column 73).')
        sections[line[72]].append((n, line))
    g = ''.join(line[:72] for _, line in sections['G'])
    delims = [',', ';']
    for k in range(2):  # the first two global parameters: the parameter and record delimiters, as 1Hx
        if g.startswith('1H') and len(g) > 3:
            delims[k], g = g[2], g[4:]
        else:
            g = g[1:] if g[:1] in (',', delims[0]) else g
    records = {}
    for n, line in sections['P']:
        de = _number(fileName, n, line[64:72].strip(), int)
        first, txt = records.get(de, (n, ''))
        records[de] = (first, txt + line[:64])
    return delims[0], delims[1], records


def _igesFields(text, pd, rd):
    """Parameters of an entity's record, up to the record delimiter. (Strings, nHxxx, come last in the entities
    read here, so a delimiter inside one never shifts the numbers.)"""
    return [f.strip() for f in text.split(rd, 1)[0].split(pd)]


def iges(fileName, shift=(0, 0, 0), scale=1.0, returnConnectivityTable=False, **kw):
    """Import triangular mesh from .igs file, return list of created facets.

    :param string fileName: name of iges file
    :param (float,float,float)|Vector3 shift: (X,Y,Z) parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.facet`
    :param bool returnConnectivityTable: if True, apart from facets returns also nodes (list of (x,y,z) nodes
        coordinates) and elements (list of (id1,id2,id3) element nodes ids, 0-based indices in the list of nodes). If
        False (default), returns only facets

    The mesh is read from the finite-element entities of the file (fixed ASCII IGES): the Node entities (type 134)
    and the Finite Element entities (type 136) of 3 nodes (the linear triangles) give the facets; other entities are
    skipped.
    """
    pd, rd, records = _igesRecords(fileName)
    nodes, tris = {}, []
    for de in sorted(records):
        n, txt = records[de]
        f = _igesFields(txt, pd, rd)
        kind = _number(fileName, n, f[0], int)
        if kind == 134:
            nodes[de] = tuple(_numbers(fileName, n, f[1:], 3, 'node X Y Z'))
        elif kind == 136:
            _, count = _numbers(fileName, n, f[1:], 2, 'topology type, number of nodes', int)
            if count == 3:
                tris.append([n] + _numbers(fileName, n, f[3:], 3, 'node pointers', int))
    return _connectivity(fileName, nodes, tris, shift, scale, returnConnectivityTable, **kw)


def _tetgen(nodeFileName, eleFileName):
    """Nodes ({number: (x,y,z)}) and tetrahedra ([(line, 4 node numbers)]) of TetGen's .node and .ele files."""
    def header(fileName, what, kind):
        """The file's data lines and the two numbers of its first line."""
        lines = _dataLines(fileName)
        first = next(lines, None)
        if first is None:
            raise ValueError('%s: empty %s file.' % (fileName, kind))
        n, tok = first
        return lines, n, _numbers(fileName, n, tok, 2, what, int)
    nodeLines, n, (count, dim) = header(nodeFileName, 'number of points, dimension', '.node')
    if dim != 3:
        raise _fileError(nodeFileName, n, 'the dimension must be 3, got %d.' % dim)
    nodes = {}
    for _ in range(count):
        entry = next(nodeLines, None)
        if entry is None:
            raise ValueError('%s: %d points announced, %d found.' % (nodeFileName, count, len(nodes)))
        n, tok = entry
        label = _number(nodeFileName, n, tok[0], int)
        nodes[label] = tuple(_numbers(nodeFileName, n, tok[1:], 3, 'point x y z'))
    eleLines, n, (count, perTet) = header(eleFileName, 'number of tetrahedra, nodes per tetrahedron', '.ele')
    if perTet not in (4, 10):
        raise _fileError(eleFileName, n, 'nodes per tetrahedron must be 4 or 10, got %d.' % perTet)
    tets = []
    for _ in range(count):
        entry = next(eleLines, None)
        if entry is None:
            raise ValueError('%s: %d tetrahedra announced, %d found.' % (eleFileName, count, len(tets)))
        n, tok = entry
        ids = _numbers(eleFileName, n, tok[1:], perTet, 'tetrahedron node numbers', int)[:4]
        for i in ids:
            if i not in nodes:
                raise _fileError(eleFileName, n, 'node %d is not in %s.' % (i, nodeFileName))
        tets.append((n, ids))
    return nodes, tets


def ele(nodeFileName, eleFileName, shift=(0, 0, 0), scale=1.0, **kw):
    """Import tetrahedral mesh from .ele file, return list of created tetrahedrons.

    :param string nodeFileName: name of .node file
    :param string eleFileName: name of .ele file
    :param (float,float,float)|Vector3 shift: (X,Y,Z) parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to utils.polyhedron

    The tetrahedra are polyhedra, which are not available in this version yet: the files are read and checked
    (a malformed file raises ValueError naming it and the line), then NotImplementedError is raised.
    """
    _tetgen(nodeFileName, eleFileName)
    raise _missing('ymport.ele', 'polyhedra (the tetrahedra are utils.polyhedron bodies)')


# --- sphere packings of GenGeo ---

def gengeoFile(fileName='file.geo', shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), **kw):
    """Imports geometry from LSMGenGeo .geo file and creates spheres.

    :param string filename: the .geo file (ESyS-Particle geometry: a header, then ``BeginParticles``, the particle
        type, their number and one line ``x y z radius [id tag]`` for each)
    :param Vector3 shift: Vector3(X,Y,Z) parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param quaternion orientation: orientation of the imported geometry
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.sphere`
    :returns: list of spheres.
    """
    lines = _dataLines(fileName)
    for n, tok in lines:
        if tok[0] == 'BeginParticles':
            break
    else:
        raise ValueError('%s: no "BeginParticles" line; not a GenGeo .geo file.' % fileName)
    header = next(lines, None)  # the particle type (Simple, ...), then the number of particles
    if header is not None and header[1][0][0].isalpha():
        header = next(lines, None)
    if header is None:
        raise ValueError('%s: the file ends after "BeginParticles".' % fileName)
    n, tok = header
    count = _number(fileName, n, tok[0], int)
    xf = _transform(shift, scale, orientation)
    ret = []
    for _ in range(count):
        entry = next(lines, None)
        if entry is None or entry[1][0] == 'EndParticles':
            raise ValueError('%s: %d particles announced, %d found.' % (fileName, count, len(ret)))
        n, tok = entry
        x, y, z, r = _numbers(fileName, n, tok, 4, 'x y z radius')
        if not r > 0:
            raise _fileError(fileName, n, 'the radius must be positive, got %r.' % tok[3])
        ret.append(utils.sphere(xf((x, y, z)), r * scale, **kw))
    return ret


def gengeo(mntable, shift=Vector3(0, 0, 0), scale=1.0, **kw):
    """Imports geometry from LSMGenGeo library and creates spheres. Since 2012 the package is available in
    Debian/Ubuntu (now as python3-gengeo).

    :param mntable: **mntable** object, which creates by LSMGenGeo library (e.g. ``gengeo.MNTable3D``); its spheres
        of group 0 (the library's default group) are imported
    :param [float,float,float] shift: [X,Y,Z] parameter moves the specimen.
    :param float scale: factor scales the given data.
    :param \\*\\*kw: (unused keyword arguments) is passed to :func:`yade.utils.sphere`
    :returns: list of spheres.

    LSMGenGeo library allows one to create pack of spheres with given [Rmin:Rmax] with null stress inside the
    specimen. Can be useful for Mining Rock simulation.
    """
    try:
        spheres = mntable.getSphereListFromGroup(0)
    except AttributeError:
        raise TypeError('ymport.gengeo: mntable must be a GenGeo neighbour table (gengeo.MNTable3D, ...), not %s.'
                        % type(mntable).__name__) from None
    xf = _transform(shift, scale)
    ret = []
    for s in spheres:
        c = s.Centre()
        ret.append(utils.sphere(xf((c.X(), c.Y(), c.Z())), s.Radius() * scale, **kw))
    return ret
