"""Miscellaneous functions, which are useful for handling bodies (the documentation's ``yade.bodiesHandling``).

The bodies are given as a list of ids or of bodies; an empty list means every body of the kind (spheres or facets)
in ``O.bodies``. A body passes *mask* when ``mask < 0`` (the default -1: every body) or ``body.mask & mask != 0``.
"""
import math

from yade import O, utils
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import Body, Facet, Sphere

__all__ = ['facetsDimensions', 'sphereDuplicate', 'spheresModify', 'spheresPackDimensions']


def _passes(b, mask):
    return mask < 0 or (b.mask & mask) != 0


def _bodies(ids, shapeClass, mask, what):
    """The bodies of *shapeClass* among *ids* (ids or bodies; all of O.bodies if empty) that pass *mask*."""
    if isinstance(mask, bool) or not isinstance(mask, int):
        raise TypeError('yade.bodiesHandling.%s: mask must be an int, not %r' % (what, mask))
    if ids is None or (not isinstance(ids, (list, tuple)) and not hasattr(ids, '__iter__')):
        raise TypeError('yade.bodiesHandling.%s: expected a list of body ids or bodies, not %r' % (what, ids))
    ids = list(ids)
    if not ids:
        candidates = [b for b in O.bodies if b is not None]
    else:
        candidates = []
        candidates = [_body(i, what) for i in ids]
    return [b for b in candidates if isinstance(b.shape, shapeClass) and _passes(b, mask)]


def _body(i, what):
    """The body *i* (a body or the id of one)."""
    if isinstance(i, Body):
        return i
    b = None
    if isinstance(i, int) and not isinstance(i, bool):
        try:
            b = O.bodies[i]
        except IndexError:
            pass
    if b is None:
        raise IndexError('yade.bodiesHandling.%s: %r is neither a body nor the id of an existing one' % (what, i))
    return b


def _extent(points, what):
    """min, max, minId, maxId, center and extends of [(id, lower corner, upper corner)]."""
    if not points:
        raise ValueError('yade.bodiesHandling.%s: no body to measure (none given of the right shape passing the mask)' % what)
    mn, mx = Vector3(points[0][1]), Vector3(points[0][2])
    mnId, mxId = Vector3([points[0][0]] * 3), Vector3([points[0][0]] * 3)
    for i, lo, hi in points[1:]:
        for k in range(3):
            if lo[k] < mn[k]:
                mn[k], mnId[k] = lo[k], i
            if hi[k] > mx[k]:
                mx[k], mxId[k] = hi[k], i
    return {'min': mn, 'max': mx, 'minId': mnId, 'maxId': mxId, 'center': (mn + mx) / 2., 'extends': mx - mn}


def spheresPackDimensions(idSpheres=[], mask=-1):
    """The function accepts the list of spheres id's or list of bodies and calculates max and min dimensions,
    geometrical center.

    :param list idSpheres: list of spheres
    :param int mask: :yref:`Body.mask` for the checked bodies
    :return: dictionary with keys ``min`` (minimal dimension, Vector3), ``max`` (maximal dimension, Vector3),
        ``minId`` (minimal dimension sphere Id, Vector3), ``maxId`` (maximal dimension sphere Id, Vector3), ``center``
        (central point of bounding box, Vector3), ``extends`` (sizes of bounding box, Vector3), ``volume`` (volume of
        spheres, Real), ``mass`` (mass of spheres, Real), ``number`` (number of spheres, int)
    """
    spheres = _bodies(idSpheres, Sphere, mask, 'spheresPackDimensions')
    pts = []
    for b in spheres:
        r = b.shape.radius
        pts.append((b.id, b.state.pos - Vector3(r, r, r), b.state.pos + Vector3(r, r, r)))
    d = _extent(pts, 'spheresPackDimensions')
    d['volume'] = sum(4. / 3. * math.pi * b.shape.radius ** 3 for b in spheres)
    d['mass'] = sum(b.state.mass for b in spheres)
    d['number'] = len(spheres)
    return d


def facetsDimensions(idFacets=[], mask=-1):
    """The function accepts the list of facet id's or list of facets and calculates max and min dimensions,
    geometrical center.

    :param list idFacets: list of facets
    :param int mask: :yref:`Body.mask` for the checked bodies
    :return: dictionary with keys ``min`` (minimal dimension, Vector3), ``max`` (maximal dimension, Vector3),
        ``minId`` (minimal dimension facet Id, Vector3), ``maxId`` (maximal dimension facet Id, Vector3), ``center``
        (central point of bounding box, Vector3), ``extends`` (sizes of bounding box, Vector3), ``number`` (number of
        facets, int)
    """
    facets = _bodies(idFacets, Facet, mask, 'facetsDimensions')
    pts = []
    for b in facets:
        vs = [b.state.pos + b.state.ori * v for v in b.shape.vertices]
        pts.append((b.id, Vector3([min(v[k] for v in vs) for k in range(3)]), Vector3([max(v[k] for v in vs) for k in range(3)])))
    d = _extent(pts, 'facetsDimensions')
    d['number'] = len(facets)
    return d


def sphereDuplicate(idSphere):
    """The functions makes a copy of sphere (an id or a body): a new body, not yet in O.bodies, with the same
    material, radius, position, orientation, velocities, mask and appearance."""
    b = _body(idSphere, 'sphereDuplicate')
    if not isinstance(b.shape, Sphere):
        raise ValueError('yade.bodiesHandling.sphereDuplicate: %r is not a sphere (or the id of one)' % (idSphere,))
    s = utils.sphere(b.state.pos, b.shape.radius, material=b.material, wire=b.shape.wire, color=b.shape.color,
                     highlight=b.shape.highlight, mask=b.mask)
    s.dynamic = b.dynamic
    for attr in ('ori', 'vel', 'angVel', 'blockedDOFs', 'mass', 'inertia'):
        setattr(s.state, attr, getattr(b.state, attr))
    return s


def spheresModify(idSpheres=[], mask=-1, shift=Vector3(0, 0, 0), scale=1.0, orientation=Quaternion((1, 0, 0), 0), copy=False):
    """The function accepts the list of spheres id's or list of bodies and modifies them: rotating (by *orientation*,
    about the center of their bounding box), scaling (positions from that center, radii; masses by scale**3,
    inertias by scale**5), shifting (by *shift*), in this order. If copy=True copies bodies (appended to O.bodies)
    and modifies the copies. If idSpheres not empty, the function affects only bodies, where the mask passes. If
    idSpheres is empty, the function search for bodies, where the mask passes.

    :param Vector3 shift: Vector3(X,Y,Z) parameter moves spheres.
    :param float scale: factor scales given spheres.
    :param Quaternion orientation: orientation of spheres
    :param int mask: :yref:`Body.mask` for the checked bodies
    :return: list of bodies if copy=True, and Boolean value if copy=False
    """
    if not scale > 0:
        raise ValueError('yade.bodiesHandling.spheresModify: scale must be positive, not %r' % (scale,))
    shift, orientation = Vector3(shift), Quaternion(orientation)
    spheres = _bodies(idSpheres, Sphere, mask, 'spheresModify')
    center = spheresPackDimensions(spheres)['center']
    if copy:
        spheres = [sphereDuplicate(b) for b in spheres]
        O.bodies.append(spheres)
    for b in spheres:
        b.state.pos = orientation * ((b.state.pos - center) * scale) + center + shift
        b.state.ori = orientation * b.state.ori
        b.shape.radius *= scale
        b.state.mass *= scale ** 3
        b.state.inertia *= scale ** 5
        b.state.refPos = b.state.pos
    return spheres if copy else True
