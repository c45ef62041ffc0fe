"""Creation of compound and complicated solids made of facets (documentation: yade.geom module)."""
import math

from yade import utils
from yade.minieigenHP import Quaternion, Vector3

__all__ = ['facetBox', 'facetParallelepiped', 'facetCylinder']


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


def facetCylinder(center, radius, height, orientation=Quaternion((1, 0, 0), 0), segmentsNumber=10, wallMask=7, angleRange=None,
                  closeGap=False, radiusTopInner=-1, radiusBottomInner=-1, **kw):
    """Create arbitrarily-aligned cylinder composed of facets, with given center, radius, height and orientation.
    wallMask: 1 top cap, 2 bottom cap, 4 side. The cylinder axis is z in its local coordinates."""
    if segmentsNumber < 3:
        raise ValueError('segmentsNumber must be at least 3.')
    a0, a1 = (0, 2 * math.pi) if angleRange is None else angleRange
    center = Vector3(center)
    pts = []
    for i in range(segmentsNumber + 1):
        a = a0 + (a1 - a0) * i / segmentsNumber
        pts.append((math.cos(a) * radius, math.sin(a) * radius))
    h = height / 2.
    ret = []

    def g(x, y, z):
        return center + orientation * Vector3(x, y, z)
    for i in range(segmentsNumber):
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        if wallMask & 4:
            ret.append(utils.facet((g(x0, y0, -h), g(x1, y1, -h), g(x1, y1, h)), **kw))
            ret.append(utils.facet((g(x0, y0, -h), g(x1, y1, h), g(x0, y0, h)), **kw))
        if wallMask & 1:
            ret.append(utils.facet((g(0, 0, h), g(x0, y0, h), g(x1, y1, h)), **kw))
        if wallMask & 2:
            ret.append(utils.facet((g(0, 0, -h), g(x1, y1, -h), g(x0, y0, -h)), **kw))
    return ret
