"""Export (not only) geometry to various formats.

Numbers are written with all their digits (Python's shortest repr that reads back to the same value), so that
:func:`yade.ymport.text` of a file written by :func:`text` gives the very same spheres back.
"""
import math
import sys

from yade import O
from yade.minieigenHP import Vector3
from yade.wrapper import Sphere
from yade.ymport import _fileError, _missing, _number, _textLines

__all__ = ['text', 'textExt', 'textClumps', 'textPolyhedra', 'gmshGeo', 'text2vtk', 'text2vtkSection', 'VTKExporter', 'VTKWriter']

_FORMATS = ('x_y_z_r', 'x_y_z_r_matId', 'x_y_z_r_attrs')


def _num(x):
    """A number as text, to its last digit."""
    return repr(x) if isinstance(x, float) else str(x)


def _flatten(value):
    """A scalar, a vector or a matrix (by rows) as a flat list of numbers."""
    try:
        return [float(value)]
    except TypeError:
        return [x for i in range(len(value)) for x in _flatten(value[i])]


def _spheres(mask):
    """The bodies with a Sphere shape, those matching *mask* only (all for a negative mask)."""
    return [b for b in O.bodies if b is not None and isinstance(b.shape, Sphere) and (mask < 0 or b.mask & mask)]


def _commentLines(comment, prefix='#'):
    """Each line of *comment* as '<prefix> line' (the '#' that the user starts the next lines with, writing '\\n#'
    as documented, is not doubled); nothing for an empty comment."""
    if not comment:
        return ''
    return ''.join(prefix + ' ' + line.lstrip('#').lstrip() + '\n' for line in comment.split('\n'))


def text(filename, mask=-1):
    """Save sphere coordinates into a text file; the format of the line is: x y z r. Non-spherical bodies are
    silently skipped. Example added to examples/regular-sphere-pack/regular-sphere-pack.py

    :param string filename: the name of the file, where sphere coordinates will be exported.
    :param int mask: export only spheres with the corresponding mask
    :returns: number of spheres which were written.
    :rtype: int
    """
    return textExt(filename, 'x_y_z_r', mask=mask)


def textExt(filename, format='x_y_z_r', comment='', mask=-1, attrs=[]):
    """Save sphere coordinates and other parameters into a text file in specific format. Non-spherical bodies are
    silently skipped. The first file row will contain the format name (``#format x_y_z_r``), then the comment.

    :param string filename: the name of the file, where sphere coordinates will be exported.
    :param string format: the name of output format. Supported 'x_y_z_r'(default), 'x_y_z_r_matId', 'x_y_z_r_attrs'
        (use proper comment)
    :param string comment: the text, which will be added as a comment at the top of file. If you want to create
        several lines of text, please use '\\n#' for next lines. With 'x_y_z_r_attrs' format, the last (or only) line
        should consist of column headers of quantities passed as attrs (1 comment word for scalars, 3 comment words
        for vectors and 9 comment words for matrices)
    :param int mask: export only spheres with the corresponding mask
    :param [str] attrs: attributes to be exported with 'x_y_z_r_attrs' format. Each str in the list is evaluated for
        every body exported with body=b (i.e. 'b.state.pos.norm()' would stand for distance of body from coordinate
        system origin)
    :returns: number of spheres which were written.
    :rtype: int
    """
    if format not in _FORMATS:
        raise ValueError('export.textExt: unknown format %r (supported: %s).' % (format, ', '.join(map(repr, _FORMATS))))
    ns = sys.modules['__main__'].__dict__
    rows = []
    for b in _spheres(mask):
        row = list(b.state.pos) + [b.shape.radius]
        if format == 'x_y_z_r_matId':
            row.append(b.mat.id)
        elif format == 'x_y_z_r_attrs':
            for a in attrs:
                try:
                    row += _flatten(eval(a, ns, {'b': b}))
                except Exception as e:
                    raise ValueError('export.textExt: attrs %r of body #%d: %s: %s' % (a, b.id, type(e).__name__, e)) from None
        rows.append(' '.join(_num(x) for x in row) + '\n')
    with open(filename, 'w') as out:
        out.write('#format %s\n' % format)
        out.write(_commentLines(comment))
        out.writelines(rows)
    return len(rows)


def textClumps(filename, format='x_y_z_r_clumpId', comment='', mask=-1):
    """Save clumps-members into a text file. Non-clumps members are bodies are silently skipped.

    :param string filename: the name of the file, where sphere coordinates will be exported.
    :param string format: the only format is 'x_y_z_r_clumpId' (the first row is ``#format x_y_z_r_clumpId``)
    :param string comment: the text, which will be added as a comment at the top of file. If you want to create
        several lines of text, please use '\\n#' for next lines.
    :param int mask: export only spheres with the corresponding mask
    :returns: number of clumps, number of spheres which were written (a tuple).
    """
    if format != 'x_y_z_r_clumpId':
        raise ValueError("export.textClumps: unknown format %r (supported: 'x_y_z_r_clumpId')." % (format,))
    rows, clumps = [], set()
    with O.hold():
        for b in _spheres(mask):
            if not b.isClumpMember:
                continue
            rows.append(' '.join(_num(x) for x in list(b.state.pos) + [b.shape.radius, b.clumpId]) + '\n')
            clumps.add(b.clumpId)
    with open(filename, 'w') as out:
        out.write('#format %s\n' % format)
        out.write(_commentLines(comment))
        out.writelines(rows)
    return len(clumps), len(rows)


def textPolyhedra(fileName, comment='', mask=-1, explanationComment=True, attrs=[]):
    """Save polyhedra into a text file. Needs polyhedra, which are not available in this version yet: raises
    NotImplementedError."""
    raise _missing('export.textPolyhedra', 'polyhedra')


class VTKExporter(object):
    """Class for exporting data to VTK Simple Legacy File. VTK output is not available in this version yet:
    creating one raises NotImplementedError."""

    def __init__(self, baseName, startSnap=0):
        raise _missing('export.VTKExporter', 'VTK output', are=False)


class VTKWriter(object):
    """USAGE: create object vtk_writer = VTKWriter('base_file_name'), add to engines PyRunner with
    command='vtk_writer.snapshot()'. VTK output is not available in this version yet: creating one raises
    NotImplementedError."""

    def __init__(self, baseName='snapshot', startSnap=0):
        raise _missing('export.VTKWriter', 'VTK output', are=False)


# --- GMSH ---

# the 6 poles of a sphere (after its centre, point 0) as unit offsets, then its 12 quarter circles (start, end) and
# its 8 octants (signed arcs, counter-clockwise seen from outside), numbered as in the geo file from 1
_POLES = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1))
_ARCS = ((1, 2), (2, 4), (4, 5), (5, 1), (1, 3), (3, 4), (4, 6), (6, 1), (2, 3), (3, 5), (5, 6), (6, 2))
_OCTANTS = ((1, 9, -5), (2, -6, -9), (3, -10, 6), (4, 5, 10), (-1, -8, 12), (-2, -12, -7), (-3, 7, -11), (-4, 11, 8))


def gmshGeo(filename, comment='', mask=-1, accuracy=-1):
    """Save spheres in geo-file for the following using in GMSH (http://www.geuz.org/gmsh/doc/texinfo/) program. The
    spheres can be there meshed.

    Each sphere is a ``Volume`` bounded by 8 ``Ruled Surface`` octants of 12 ``Circle`` arcs through its centre and 6
    poles (``Point`` entries, whose last value is the accuracy).

    :param string filename: the name of the file, where sphere coordinates will be exported.
    :param int mask: export only spheres with the corresponding mask
    :param float accuracy: the accuracy parameter, which will be set for the poinst in geo-file. By default: 1./10.
        of the minimal sphere diameter.
    :returns: number of spheres which were exported.
    :rtype: int
    """
    spheres = _spheres(mask)
    if accuracy < 0:
        accuracy = 0.1 * min(2 * b.shape.radius for b in spheres) if spheres else 1.0
    lines = [_commentLines(comment, '//')]
    for k, b in enumerate(spheres):
        p0, c0, s0 = 7 * k, 12 * k, 8 * k  # numbers used by the previous spheres (points, arcs, octants)
        c, r = b.state.pos, b.shape.radius
        pts = [c] + [c + Vector3(*d) * r for d in _POLES]
        lines += ['Point(%d) = {%s, %s};\n' % (p0 + i + 1, ', '.join(_num(x) for x in p), _num(accuracy))
                  for i, p in enumerate(pts)]
        lines += ['Circle(%d) = {%d, %d, %d};\n' % (c0 + i + 1, p0 + s + 1, p0 + 1, p0 + e + 1) for i, (s, e) in enumerate(_ARCS)]
        for i, loop in enumerate(_OCTANTS):
            arcs = ', '.join(str(a + c0 if a > 0 else a - c0) for a in loop)
            lines.append('Line Loop(%d) = {%s};\nRuled Surface(%d) = {%d};\n' % (s0 + i + 1, arcs, s0 + i + 1, s0 + i + 1))
        lines.append('Surface Loop(%d) = {%s};\nVolume(%d) = {%d};\n'
                     % (k + 1, ', '.join(str(s0 + i + 1) for i in range(8)), k + 1, k + 1))
    with open(filename, 'w') as out:
        out.writelines(lines)
    return len(spheres)


# --- text files of export.textExt to legacy VTK ---

def _readTextExt(fileName):
    """Format, column names (after x y z r) and rows of numbers of a file written by :func:`textExt`."""
    fmt, header, rows = 'x_y_z_r', [], []
    for n, line in _textLines(fileName):
        tok = line.split()
        if not tok:
            continue
        if tok[0].startswith('#'):
            if n == 1 and tok[0] == '#format' and len(tok) == 2:
                fmt = tok[1]
                if fmt not in _FORMATS:
                    raise _fileError(fileName, n, 'unknown format %r (supported: %s).'
                                     % (fmt, ', '.join(map(repr, _FORMATS))))
            else:
                header = ' '.join(tok)[1:].split()  # the last comment line names the attrs columns
            continue
        row = [_number(fileName, n, t) for t in tok]
        if rows and len(row) != len(rows[0]):
            raise _fileError(fileName, n, 'expected %d columns (as the first row), got %d.' % (len(rows[0]), len(row)))
        least = 5 if fmt == 'x_y_z_r_matId' else 4
        if len(row) < least:
            raise _fileError(fileName, n, 'expected at least %d columns (%s), got %d.'
                             % (least, fmt.replace('_', ' '), len(row)))
        rows.append(row)
    width = len(rows[0]) if rows else 4
    extra = width - 4
    if fmt == 'x_y_z_r':
        names = []
    elif fmt == 'x_y_z_r_matId':
        names = ['matId']
    elif len(header) == extra:
        names = header
    else:
        raise ValueError('%s: the last comment line must name the %d attrs columns (one word each), it has %d words.'
                         % (fileName, extra, len(header)))
    return fmt, names[:extra], rows


def _writeVtkPoints(outFileName, comment, points, scalars):
    """A legacy VTK file (ASCII UNSTRUCTURED_GRID): one VTK_VERTEX cell for each point, and the point data *scalars*
    [(name, values)]."""
    n = len(points)
    out = ['# vtk DataFile Version 3.0\n', (' '.join(str(comment).split()) or 'comment')[:255] + '\n', 'ASCII\n',
           'DATASET UNSTRUCTURED_GRID\n', 'POINTS %d double\n' % n]
    out += ['%s %s %s\n' % tuple(_num(x) for x in p) for p in points]
    out.append('CELLS %d %d\n' % (n, 2 * n))
    out += ['1 %d\n' % i for i in range(n)]
    out.append('CELL_TYPES %d\n' % n)
    out += ['1\n'] * n  # VTK_VERTEX
    out.append('POINT_DATA %d\n' % n)
    for name, values in scalars:
        kind = 'int' if name == 'matId' else 'double'
        out.append('SCALARS %s %s 1\nLOOKUP_TABLE default\n' % (name, kind))
        out += ['%s\n' % (_num(int(v)) if kind == 'int' else _num(v)) for v in values]
    with open(outFileName, 'w') as f:
        f.writelines(out)


def _extraScalars(names, rows):
    return [(name, [row[4 + i] for row in rows]) for i, name in enumerate(names)]


def text2vtk(inFileName, outFileName, comment='comment'):
    """Converts text file (created by :func:`textExt` function) into vtk file (legacy ASCII UNSTRUCTURED_GRID: one vertex
    cell per sphere centre, the radius and each other column as point data named by the file's last comment line).
    See examples/test/paraview-spheres-solid-section/export_text.py example

    :param str inFileName: name of input text file
    :param str outFileName: name of output vtk file
    :param str comment: optional comment in vtk file
    """
    fmt, names, rows = _readTextExt(inFileName)
    _writeVtkPoints(outFileName, comment, [row[:3] for row in rows],
                    [('radius', [row[3] for row in rows])] + _extraScalars(names, rows))


def text2vtkSection(inFileName, outFileName, point, normal=(1, 0, 0)):
    """Converts section through spheres from text file (created by :func:`textExt` function) into vtk file: one
    vertex at the centre of each circle where the plane cuts a sphere, with its radius and the sphere's other columns
    as point data. See examples/test/paraview-spheres-solid-section/export_text.py example

    :param str inFileName: name of input text file
    :param str outFileName: name of output vtk file
    :param Vector3/(float,float,float) point: coordinates of a point lying on the section plane
    :param Vector3/(float,float,float) normal: normal vector of the section plane
    """
    point, normal = Vector3(point), Vector3(normal)
    if not normal.norm() > 0:
        raise ValueError('export.text2vtkSection: the normal of the section plane must not be zero.')
    normal = normal / normal.norm()
    fmt, names, rows = _readTextExt(inFileName)
    centres, cut = [], []
    for row in rows:
        c, r = Vector3(*row[:3]), row[3]
        d = (c - point).dot(normal)
        if abs(d) < r:
            centres.append(c - normal * d)
            cut.append(row[:3] + [math.sqrt(r * r - d * d)] + row[4:])
    _writeVtkPoints(outFileName, 'section of %s through %s, normal %s' % (inFileName, tuple(point), tuple(normal)),
                    centres, [('radius', [row[3] for row in cut])] + _extraScalars(names, cut))
