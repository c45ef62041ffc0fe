"""Creation of compound and complicated solids made of facets (documentation: yade.geom module)."""
import math

from yade import utils
from yade.minieigenHP import Quaternion, Vector3

__all__ = ['facetBox', 'facetParallelepiped', 'facetCylinder', 'facetCone', 'facetCylinderConeGenerator', 'facetBunker', 'facetPolygon',
           'facetHelix', 'facetPolygonHelixGenerator', 'facetSphere']


def facetBox(center, extents, orientation=Quaternion((1, 0, 0), 0), wallMask=63, **kw):
    """Create arbitrarily-aligned box composed of facets, with given center, extents and orientation.
    If any of the box dimensions is zero, corresponding facets will not be created. The facets are oriented outwards
    from the box.

    :param Vector3 center: center of the box
    :param Vector3 extents: lengths of the box sides (half-lengths)
    :param Quaternion orientation: orientation of the box
    :param bitmask wallMask: determines which walls will be created, in the order -x (1), +x (2), -y (4), +y (8), -z (16), +z (32). The numbers are ANDed; the default 63 means to create all walls
    :param `**kw`: (unused keyword arguments) passed to :yref:`yade.utils.facet`
    :returns: list of facets forming the box
    """
    return facetParallelepiped(center=center, extents=extents, height=extents[2], orientation=orientation, wallMask=wallMask, **kw)


def facetParallelepiped(center, extents, height, orientation=Quaternion((1, 0, 0), 0), wallMask=63, **kw):
    """Create arbitrarily-aligned parallelepiped composed of facets, with given center, extents, height and
    orientation. (Here with the height equal to extents[2], a box.)"""
    if not (isinstance(wallMask, int) and 0 <= wallMask <= 63):
        raise ValueError('wallMask must be an integer in 0…63 (got %r).' % (wallMask,))
    center, extents = Vector3(center), Vector3(extents)
    ex, ey, ez = extents[0], extents[1], height

    def p(sx, sy, sz):
        return center + orientation * Vector3(sx * ex, sy * ey, sz * ez)
    # corners: A..D bottom (z-), E..H top (z+), counter-clockwise seen from above
    A, B, C, D = p(-1, -1, -1), p(1, -1, -1), p(1, 1, -1), p(-1, 1, -1)
    E, F, G, H = p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1)
    faces = [
        (1, ex, ey > 0 and ez > 0, [(A, E, H), (A, H, D)]),  # -x
        (2, ex, ey > 0 and ez > 0, [(B, C, G), (B, G, F)]),  # +x
        (4, ey, ex > 0 and ez > 0, [(A, B, F), (A, F, E)]),  # -y
        (8, ey, ex > 0 and ez > 0, [(D, H, G), (D, G, C)]),  # +y
        (16, ez, ex > 0 and ey > 0, [(A, D, C), (A, C, B)]),  # -z
        (32, ez, ex > 0 and ey > 0, [(E, F, G), (E, G, H)]),  # +z
    ]
    ret = []
    for bit, _, nonDegenerate, tris in faces:
        if not (wallMask & bit) or not nonDegenerate:
            continue
        for t in tris:
            ret.append(utils.facet(t, **kw))
    return ret


def _angles(segmentsNumber, angleRange, least=3):
    """The segmentsNumber+1 angles of the segments' edges over angleRange (None: the whole circle)."""
    if not (isinstance(segmentsNumber, int) and segmentsNumber >= least):
        raise ValueError('segmentsNumber must be an integer of at least %d (got %r).' % (least, segmentsNumber))
    a0, a1 = (0., 2 * math.pi) if angleRange is None else (float(angleRange[0]), float(angleRange[1]))
    if not a1 > a0:
        raise ValueError('angleRange must be (min, max) with max > min (got %r).' % (angleRange,))
    return [a0 + (a1 - a0) * i / segmentsNumber for i in range(segmentsNumber + 1)], (a1 - a0) < 2 * math.pi - 1e-12


def _placer(center, orientation):
    """Local (axis along z) to global coordinates."""
    center = Vector3(center)
    return lambda x, y, z: center + orientation * Vector3(x, y, z)


def _quad(g, p0, p1, p2, p3, kw):
    """Two facets of the quadrilateral p0 p1 p2 p3 (counter-clockwise seen from where the normal points); a side of
    zero length (a point, e.g. a cone's apex or a zero inner radius) gives one facet or none."""
    out = []
    for t in ((p0, p1, p2), (p0, p2, p3)):
        v = [Vector3(*q) for q in t]
        if (v[1] - v[0]).cross(v[2] - v[0]).norm() > 1e-14 * max(1., max(x.norm() for x in v)) ** 2:
            out.append(utils.facet([g(*q) for q in t], **kw))
    return out


def facetCylinderConeGenerator(center, radiusTop, height, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, wallMask=7, angleRange=None,
                               closeGap=False, radiusBottom=-1, radiusTopInner=-1, radiusBottomInner=-1, **kw):
    """The base function of :func:`facetCylinder` and :func:`facetCone` (the documentation asks not to call it
    directly): a surface of revolution about the local z axis between z=-height/2 (radius *radiusBottom*, equal to
    *radiusTop* when negative) and z=+height/2 (radius *radiusTop*). wallMask: top cap 1, bottom cap 2, side 4; a cap
    with a positive inner radius is a ring. The facets face outwards."""
    if not (isinstance(wallMask, int) and 0 <= wallMask <= 7):
        raise ValueError('wallMask must be an integer in 0…7 (got %r).' % (wallMask,))
    rT = float(radiusTop)
    rB = rT if radiusBottom < 0 else float(radiusBottom)
    if not (rT >= 0 and rB >= 0 and max(rT, rB) > 0 and height >= 0):
        raise ValueError('radii and height must not be negative, and one radius must be positive.')
    angles, partial = _angles(segmentsNumber, angleRange)
    g = _placer(center, orientation)
    h = height / 2.
    rTi, rBi = max(0., float(radiusTopInner)), max(0., float(radiusBottomInner))

    def ring(r, a, z):
        return (r * math.cos(a), r * math.sin(a), z)
    ret = []
    for a, b in zip(angles[:-1], angles[1:]):
        if wallMask & 4 and height > 0:
            ret += _quad(g, ring(rB, a, -h), ring(rB, b, -h), ring(rT, b, h), ring(rT, a, h), kw)
        if wallMask & 1:  # normal +z: counter-clockwise seen from above
            ret += _quad(g, ring(rTi, a, h), ring(rT, a, h), ring(rT, b, h), ring(rTi, b, h), kw)
        if wallMask & 2:  # normal -z
            ret += _quad(g, ring(rBi, a, -h), ring(rBi, b, -h), ring(rB, b, -h), ring(rB, a, -h), kw)
    if closeGap and partial and height > 0:
        # the two radial walls where the angle range ends (from the axis, or the inner radii, to the side)
        a0, a1 = angles[0], angles[-1]
        ret += _quad(g, ring(rBi, a0, -h), ring(rB, a0, -h), ring(rT, a0, h), ring(rTi, a0, h), kw)
        ret += _quad(g, ring(rBi, a1, -h), ring(rTi, a1, h), ring(rT, a1, h), ring(rB, a1, -h), kw)
    return ret


def facetCylinder(center, radius, height, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, wallMask=7, angleRange=None,
                  closeGap=False, radiusTopInner=-1, radiusBottomInner=-1, **kw):
    """Create arbitrarily-aligned cylinder composed of facets, with given center, radius, height and orientation.
    wallMask: up 1, down 2, side 4. Its axis is z for the reference orientation (doc/decisions.md)."""
    return facetCylinderConeGenerator(center, radius, height, orientation, segmentsNumber, wallMask, angleRange, closeGap, -1, radiusTopInner,
                                      radiusBottomInner, **kw)


def facetCone(center, radiusTop, radiusBottom, height, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, wallMask=7, angleRange=None,
              closeGap=False, radiusTopInner=-1, radiusBottomInner=-1, **kw):
    """Create arbitrarily-aligned cone composed of facets, with given center, radii, height and orientation.
    wallMask: up 1, down 2, side 4."""
    return facetCylinderConeGenerator(center, radiusTop, height, orientation, segmentsNumber, wallMask, angleRange, closeGap, radiusBottom,
                                      radiusTopInner, radiusBottomInner, **kw)


def facetBunker(center, dBunker, dOutput, hBunker, hOutput, hPipe=0.0, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, wallMask=4,
                angleRange=None, closeGap=False, **kw):
    """Create arbitrarily-aligned bunker composed of facets: from the top down, a cylinder of diameter *dBunker* and
    height *hBunker*, a cone narrowing to *dOutput* over *hOutput*, and a pipe of diameter *dOutput* and height *hPipe*;
    *center* is the centre of the bunker's top (doc/decisions.md). wallMask: up 1 (the top of the cylinder), down 2 (the
    bottom of the pipe, or of the cone without a pipe), side 4."""
    if not (dBunker > 0 and dOutput > 0 and hBunker >= 0 and hOutput >= 0 and hPipe >= 0):
        raise ValueError('facetBunker: diameters must be positive and heights not negative.')
    c = Vector3(center)
    axis = orientation * Vector3(0, 0, 1)
    parts = [(dBunker, dBunker, hBunker, 1), (dBunker, dOutput, hOutput, 0), (dOutput, dOutput, hPipe, 0)]
    parts = [p for p in parts if p[2] > 0]
    ret, z = [], 0.
    for k, (dTop, dBottom, h, up) in enumerate(parts):
        mask = (wallMask & 4) | (1 if up and wallMask & 1 else 0) | (2 if k == len(parts) - 1 and wallMask & 2 else 0)
        ret += facetCylinderConeGenerator(c - axis * (z + h / 2.), dTop / 2., h, orientation, segmentsNumber, mask, angleRange, closeGap,
                                          dBottom / 2., **kw)
        z += h
    return ret


def facetPolygonHelixGenerator(center, radiusOuter, pitch=0, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, angleRange=None,
                               radiusInner=0, **kw):
    """The base function of :func:`facetPolygon` and :func:`facetHelix` (the documentation asks not to call it
    directly): the ring between *radiusInner* and *radiusOuter* about the local z axis over *angleRange*, rising by
    *pitch* per turn (0: a flat polygon, facing +z)."""
    if not (radiusOuter > 0 and 0 <= radiusInner < radiusOuter):
        raise ValueError('radiusOuter must be positive and radiusInner in [0, radiusOuter).')
    angles, partial = _angles(segmentsNumber, angleRange)
    g = _placer(center, orientation)

    def pt(r, a):
        return (r * math.cos(a), r * math.sin(a), pitch * a / (2 * math.pi))
    ret = []
    for a, b in zip(angles[:-1], angles[1:]):
        ret += _quad(g, pt(radiusInner, a), pt(radiusOuter, a), pt(radiusOuter, b), pt(radiusInner, b), kw)
    return ret


def facetPolygon(center, radiusOuter, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, angleRange=None, radiusInner=0, **kw):
    """Create arbitrarily-aligned polygon composed of facets, with given center, radius (outer and inner) and
    orientation; it lies in the local xy plane and faces +z."""
    return facetPolygonHelixGenerator(center, radiusOuter, 0, orientation, segmentsNumber, angleRange, radiusInner, **kw)


def facetHelix(center, radiusOuter, pitch, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, angleRange=None, radiusInner=0, **kw):
    """Create arbitrarily-aligned helix composed of facets, with given center, radius (outer and inner), pitch and
    orientation; it turns about the local z axis, rising by *pitch* per turn from the centre's plane."""
    return facetPolygonHelixGenerator(center, radiusOuter, pitch, orientation, segmentsNumber, angleRange, radiusInner, **kw)


def facetSphere(center, radius, thetaResolution=8, phiResolution=8, returnElementMap=False, **kw):
    """Create a sphere composed of facets (as ParaView's sphere glyph): *thetaResolution* nodes around each parallel,
    *phiResolution* parallels from pole to pole counting the poles; the facets face outwards. With *returnElementMap*,
    also the nodes ((x,y,z),...) and the elements ((i,j,k),...) of the mesh."""
    if not (isinstance(thetaResolution, int) and thetaResolution >= 3 and isinstance(phiResolution, int) and phiResolution >= 3):
        raise ValueError('thetaResolution and phiResolution must be integers of at least 3.')
    if not radius > 0:
        raise ValueError('facetSphere: radius must be positive (got %r).' % (radius,))
    c = Vector3(center)
    nodes = [c + Vector3(0, 0, radius)]
    for i in range(1, phiResolution - 1):
        phi = math.pi * i / (phiResolution - 1)
        for j in range(thetaResolution):
            th = 2 * math.pi * j / thetaResolution
            nodes.append(c + radius * Vector3(math.sin(phi) * math.cos(th), math.sin(phi) * math.sin(th), math.cos(phi)))
    nodes.append(c + Vector3(0, 0, -radius))
    south, n = len(nodes) - 1, thetaResolution

    def ring(i, j):  # node of parallel i (1 … phiResolution-2), meridian j
        return 1 + (i - 1) * n + j % n
    elements = [(0, ring(1, j), ring(1, j + 1)) for j in range(n)]
    for i in range(1, phiResolution - 2):
        for j in range(n):
            elements += [(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)), (ring(i, j), ring(i + 1, j + 1), ring(i, j + 1))]
    elements += [(south, ring(phiResolution - 2, j + 1), ring(phiResolution - 2, j)) for j in range(n)]
    facets = [utils.facet([nodes[a], nodes[b], nodes[d]], **kw) for a, b, d in elements]
    if returnElementMap:
        return facets, tuple(tuple(x) for x in nodes), tuple(elements)
    return facets
