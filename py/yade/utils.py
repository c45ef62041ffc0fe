"""Heap of functions that don't (yet) fit anywhere else: body construction, time steps, helpers."""
import functools
import math
import operator
import os
import random
import threading
import warnings

from yade.minieigenHP import Matrix3, Matrix6, Quaternion, Vector2, Vector3
from yade.wrapper import (Aabb, Body, Box, Collider, ElastMat, Facet, FrictMat, FrictPhys, Material, NormShearPhys, ScGeom,
                          Sphere, TriaxialStressController, Wall)

from yade import O as _O
from yade import _utils as _cxx

from yade.tables import TableParamReader

from yade._utils import (PWaveTimeStep, calm, createInteraction, flipCell, getSpheresMass, getSpheresVolume, kineticEnergy, momentum,
                         scalarOnColorScale, unbalancedForce)

# the names a script finds (the documented yade.utils and yade._utils functions)
__all__ = ['aabbDim', 'aabbExtrema', 'aabbExtrema2d', 'aabbWalls', 'angularMomentum', 'approxSectionArea',
           'avgNumInteractions', 'bodyNumInteractionsHistogram', 'bodyStressTensors', 'box', 'calm', 'cart2spher',
           'clumpTemplate', 'coordsAndDisplacements', 'createInteraction', 'defaultMaterial', 'distApproxRose',
           'distApproxSE', 'distIniClump', 'distIniSE', 'encodeVideoFromFrames', 'fabricTensor', 'facet', 'facetBox',
           'facetCylinder', 'flipCell', 'forcesOnCoordPlane', 'forcesOnPlane', 'fractionalBox', 'getBodyIdsContacts',
           'getCapillaryStress', 'getDepthProfiles', 'getDepthProfiles_center', 'getDynamicStress', 'getSpheresMass',
           'getSpheresVolume', 'getSpheresVolume2D', 'getStress', 'getStressAndTangent', 'getStressProfile',
           'getStressProfile_contact', 'getTotalDynamicStress', 'getViscoelasticFromSpheresInteraction', 'growParticle',
           'growParticles', 'highlightNone', 'initMPI', 'inscribedCircleCenter', 'insideClump',
           'interactionAnglesHistogram', 'intrsOfEachBody', 'kineticEnergy', 'levelSetBody', 'loadVars',
           'lsSimpleShape', 'makeVideo', 'maxOverlapRatio', 'momentum', 'negPosExtremeIds', 'nGP',
           'NormalRestitution2DampingRate', 'normalShearStressTensors', 'numIntrsOfEachBody', 'perpendicularArea',
           'phiIniCppPy', 'phiIniPy', 'plotDirections', 'plotNumInteractionsHistogram', 'pointInsidePolygon',
           'polyhedron', 'porosity', 'psd', 'ptInAABB', 'PWaveTimeStep', 'randomColor', 'randomizeColors',
           'randomOrientation', 'RayleighWaveTimeStep', 'readParamsFromTable', 'replaceCollider', 'runningInBatch',
           'saveVars', 'scalarOnColorScale', 'setBodyAngularVelocity', 'setBodyColor', 'setBodyOrientation',
           'setBodyPosition', 'setBodyVelocity', 'setContactFriction', 'setNewVerticesOfFacet', 'setRefSe3',
           'shiftBodies', 'spher2cart', 'sphere', 'SpherePWaveTimeStep', 'spiralProject', 'stressTensorOfPeriodicCell',
           'sumFacetNormalForces', 'sumForces', 'sumTorques', 'TableParamReader', 'tetra',
           'TetrahedronCentralInertiaTensor', 'TetrahedronInertiaTensor', 'TetrahedronSignedVolume',
           'TetrahedronVolume', 'TetrahedronWithLocalAxesPrincipal', 'tetraPoly', 'totalForceInVolume',
           'trackPerfomance', 'typedEngine', 'unbalancedForce', 'uniaxialTestFeatures', 'vmData', 'voidratio2D',
           'voxelPorosity', 'voxelPorosityTriaxial', 'waitIfBatch', 'wall', 'wireAll', 'wireNone', 'wireNoSpheres',
           'xMirror']


def defaultMaterial():
    """Return default material, when creating bodies with :func:`sphere` and friends, material is unspecified and
    there is no shared material defined yet. By default, this function returns::

        FrictMat(density=1e3,young=1e7,poisson=.3,frictionAngle=.5,label='defaultMat')
    """
    return FrictMat(density=1e3, young=1e7, poisson=.3, frictionAngle=.5, label='defaultMat')


def randomColor(seed=None):
    """Return random Vector3 with each component in interval 0…1 (uniform distribution)."""
    if seed is not None:
        random.seed(seed)
    return Vector3(random.random(), random.random(), random.random())


def _resolveMaterial(material):
    mats = _O.materials
    if isinstance(material, Material):
        return material
    if isinstance(material, bool):
        raise TypeError('material must be an int, a label (str), a Material or a callable, not bool.')
    if isinstance(material, int):
        if material == -1 and len(mats) == 0:
            mats.append(defaultMaterial())
        return mats[material]
    if isinstance(material, str):
        return mats[material]
    if callable(material):
        m = material()
        if not isinstance(m, Material):
            raise TypeError('The material factory returned %r, not a Material.' % (m,))
        return m
    raise TypeError('material must be an int, a label (str), a Material or a callable, not %s.' % type(material).__name__)


def _commonBodySetup(b, volume, geomInertia, material, pos, noBound=False, resetState=True, dynamic=None, fixed=False):
    """Assign common body parameters."""
    b.mat = _resolveMaterial(material)
    if resetState:
        b.state = b.mat.newAssocState()
    mass = volume * b.mat.density
    b.state.mass = mass
    b.state.inertia = geomInertia * b.mat.density
    b.state.pos = b.state.refPos = pos
    b.bounded = not noBound  # (the bound itself is made by the collider: None until then, as in the original)
    if dynamic is not None:
        warnings.warn('dynamic=%s is deprecated, use fixed=%s instead' % (dynamic, not dynamic), DeprecationWarning, stacklevel=3)
        fixed = not dynamic
    b.dynamic = not fixed


def sphere(center, radius, dynamic=None, fixed=False, wire=False, color=None, highlight=False, material=-1, mask=1):
    """Create sphere with given parameters; mass and inertia computed automatically.

    Last assigned material is used by default (*material* = -1), and utils.defaultMaterial() will be used if no
    material is defined at all. *material* may be an int (index in O.materials), a label, a Material instance or a
    callable returning a Material. *color* None means a random color. Returns a Body instance.
    """
    if not radius > 0:
        raise ValueError('sphere: radius must be positive (got %r).' % (radius,))
    b = Body()
    b.shape = Sphere(radius=radius, color=color if color is not None else randomColor(), wire=wire, highlight=highlight)
    V = (4. / 3) * math.pi * radius ** 3
    geomInert = (2. / 5.) * V * radius ** 2
    _commonBodySetup(b, V, Vector3(geomInert, geomInert, geomInert), material, pos=center, dynamic=dynamic, fixed=fixed)
    b.aspherical = False
    b.mask = mask
    return b


def box(center, extents, orientation=Quaternion((1, 0, 0), 0), dynamic=None, fixed=False, wire=False, color=None, highlight=False,
        material=-1, mask=1):
    """Create box (cuboid) with given parameters. *extents* are half-sizes along x,y,z; *orientation* is assigned to
    the body's orientation, which corresponds to rotating the extents axes."""
    extents = Vector3(extents)
    if not min(extents) >= 0:  # (a flat box, one extent zero, is a common wall in the original's scripts)
        raise ValueError('box: extents must not be negative (got %r).' % (extents,))
    b = Body()
    b.shape = Box(extents=extents, color=color if color is not None else randomColor(), wire=wire, highlight=highlight)
    V = 8 * extents[0] * extents[1] * extents[2]
    geomInert = Vector3(4 * (extents[1] ** 2 + extents[2] ** 2), 4 * (extents[0] ** 2 + extents[2] ** 2),
                        4 * (extents[0] ** 2 + extents[1] ** 2))
    _commonBodySetup(b, V, geomInert * (V / 12.), material, pos=center, dynamic=dynamic, fixed=fixed)
    b.state.ori = b.state.refOri = orientation
    b.aspherical = True
    b.mask = mask
    return b


def wall(position, axis, sense=0, color=None, material=-1, mask=1):
    """Return ready-made wall body.

    :param float-or-Vector3 position: center of the wall. If float, it is the position along given axis, the other 2
        components being zero
    :param ∈{0,1,2} axis: orientation of the wall normal (0,1,2) for x,y,z (sc. planes yz, xz, xy)
    :param ∈{-1,0,1} sense: sense in which to interact (0: both, -1: negative, +1: positive)
    """
    if axis not in (0, 1, 2):
        raise ValueError('wall: axis must be 0, 1 or 2 (got %r).' % (axis,))
    if sense not in (-1, 0, 1):
        raise ValueError('wall: sense must be -1, 0 or 1 (got %r).' % (sense,))
    b = Body()
    b.shape = Wall(sense=sense, axis=axis, color=color if color is not None else randomColor())
    if isinstance(position, (int, float)):
        pos2 = Vector3(0, 0, 0)
        pos2[axis] = position
    else:
        pos2 = position
    _commonBodySetup(b, 0, Vector3(0, 0, 0), material, pos=pos2, fixed=True)
    b.aspherical = False
    b.mask = mask
    return b


def inscribedCircleCenter(v1, v2, v3):
    """Return center of inscribed circle for triangle given by its vertices v1, v2, v3."""
    v1, v2, v3 = Vector3(v1), Vector3(v2), Vector3(v3)
    a, b, c = (v2 - v3).norm(), (v1 - v3).norm(), (v1 - v2).norm()
    p = a + b + c
    if p == 0:
        return v1
    return (v1 * a + v2 * b + v3 * c) / p


def facet(vertices, dynamic=None, fixed=True, wire=True, color=None, highlight=False, noBound=False, material=-1, mask=1, chain=-1):
    """Create facet with given parameters.

    :param [Vector3,Vector3,Vector3] vertices: coordinates of vertices in the global coordinate system.
    :param bool wire: if True, facets are shown as skeleton; otherwise facets are filled
    :param bool noBound: set :yref:`Body.bounded`
    :param Vector3-or-None color: color of the facet; random color will be assigned if None.
    """
    if len(vertices) != 3:
        raise ValueError('facet: exactly 3 vertices are needed (got %d).' % len(vertices))
    vs = [Vector3(v) for v in vertices]
    if (vs[1] - vs[0]).cross(vs[2] - vs[0]).norm() == 0:
        raise ValueError('facet: the vertices are collinear (zero area).')
    b = Body()
    center = inscribedCircleCenter(vs[0], vs[1], vs[2])
    b.shape = Facet(color=color if color is not None else randomColor(), wire=wire, highlight=highlight)
    b.shape.vertices = [v - center for v in vs]
    _commonBodySetup(b, 0, Vector3(0, 0, 0), material, noBound=noBound, pos=center, dynamic=dynamic, fixed=fixed)
    b.aspherical = False
    b.mask = mask
    b.chain = chain
    return b


def SpherePWaveTimeStep(radius, density, young):
    r"""Compute P-wave critical timestep for a single (presumably representative) sphere, using formula for P-Wave
    propagation speed :math:`\Delta t_c = \frac{r}{\sqrt{E/\rho}}`."""
    return radius / math.sqrt(young / density)


def NormalRestitution2DampingRate(en):
    r"""Compute the normal damping rate as a function of the normal coefficient of restitution :math:`e_n`:
    :math:`-\frac{\log e_n}{\sqrt{e_n^2 + \pi^2}}`."""
    if en == 0:
        return 0.999999999
    if en == 1:
        return 0.0
    return -math.log(en) / math.sqrt(en ** 2 + math.pi ** 2)


# ----------------------------------------------------------------------------------------------------------------
# clumps
# ----------------------------------------------------------------------------------------------------------------
class clumpTemplate(object):
    """Create a clump template by a list of relative radii and a list of relative positions. Both lists must have the
    same length.

    :param [float,float,..] relRadii: list of relative radii (minimum length = 2)
    :param [Vector3,Vector3,..] relPositions: list of relative positions (minimum length = 2)

    Used by :yref:`O.bodies.replaceByClumps<BodyContainer.replaceByClumps>`: the positions are relative to the centre
    of the sphere replaced, and the template is scaled so that the clump has the sphere's volume.
    """

    def __init__(self, relRadii=[], relPositions=[[], []]):
        fn = 'clumpTemplate'
        if isinstance(relRadii, (str, bytes)) or isinstance(relPositions, (str, bytes)):
            raise TypeError('%s: relRadii and relPositions must be lists.' % fn)
        relRadii, relPositions = list(relRadii), list(relPositions)
        if len(relRadii) != len(relPositions):
            raise ValueError('%s: relRadii (%d) and relPositions (%d) must have the same length.' % (fn, len(relRadii), len(relPositions)))
        if len(relRadii) < 2:
            raise ValueError('%s: a template needs at least 2 spheres (got %d).' % (fn, len(relRadii)))
        radii = []
        for r in relRadii:
            try:
                r = float(r)
            except (TypeError, ValueError):
                raise TypeError('%s: relRadii must be numbers, not %s.' % (fn, type(r).__name__)) from None
            if not r > 0:
                raise ValueError('%s: relRadii must be positive (got %r).' % (fn, r))
            radii.append(r)
        self.relRadii = radii
        self.relPositions = [_vec3(p, 'relPositions[%d]' % k, fn) for k, p in enumerate(relPositions)]
        self.numCM = len(radii)

    def __repr__(self):
        return 'clumpTemplate(relRadii=%r, relPositions=%r)' % (self.relRadii, self.relPositions)


def insideClump(point, clump):
    """Whether *point* lies inside one of the spheres of *clump* (a clump :yref:`Body`, or its id)."""
    fn = 'insideClump'
    p = _vec3(point, 'point', fn)
    with _O.hold():
        b = clump if isinstance(clump, Body) else _body(clump, fn)
        if not b.isClump:
            raise ValueError('%s: body #%d is not a clump.' % (fn, b.id))
        for i in b.shape.members:
            m = _O.bodies[i]
            if m is not None and isinstance(m.shape, Sphere) and (p - m.state.pos).squaredNorm() <= m.shape.radius ** 2:
                return True
        return False


# ----------------------------------------------------------------------------------------------------------------
# helpers: one consistent view of the scene, checked arguments
# ----------------------------------------------------------------------------------------------------------------
def _held(f):
    """Make *f* one access to the scene (``with O.hold()``): it sees one state between two steps, also while the
    simulation runs in the background, and its many reads of bodies and interactions take no turns with the loop."""
    @functools.wraps(f)
    def held(*args, **kw):
        with _O.hold():
            return f(*args, **kw)
    return held


def _index(value, what, fn):
    """*value* as an int (numpy integers accepted); TypeError naming *what* otherwise."""
    if isinstance(value, bool):
        raise TypeError('%s: %s must be an int, not bool.' % (fn, what))
    try:
        return operator.index(value)
    except TypeError:
        raise TypeError('%s: %s must be an int, not %s.' % (fn, what, type(value).__name__)) from None


def _body(bodyId, fn):
    """The body with this id; TypeError for a non-integer id, IndexError for an id with no body."""
    i = _index(bodyId, 'the body id', fn)
    b = _O.bodies[i] if 0 <= i < len(_O.bodies) else None
    if b is None:
        raise IndexError('%s: there is no body #%d.' % (fn, i))
    return b


def _ids(ids, fn):
    """A list of checked body ids from an iterable of ids."""
    if isinstance(ids, (str, bytes)):
        raise TypeError('%s: ids must be a sequence of body ids, not %s.' % (fn, type(ids).__name__))
    try:
        seq = list(ids)
    except TypeError:
        raise TypeError('%s: ids must be a sequence of body ids, not %s.' % (fn, type(ids).__name__)) from None
    return [_body(i, fn).id for i in seq]


def _vec3(v, what, fn):
    if isinstance(v, Vector3):
        return Vector3(v)
    try:
        if len(v) != 3:
            raise ValueError
        return Vector3(*[float(x) for x in v])
    except (TypeError, ValueError):
        raise TypeError('%s: %s must be a Vector3 (3 numbers), not %r.' % (fn, what, v)) from None


def _axis(axis, fn):
    a = _index(axis, 'axis', fn)
    if a not in (0, 1, 2):
        raise ValueError('%s: axis must be 0, 1 or 2 (got %d).' % (fn, a))
    return a


def _finite(x, what, fn):
    try:
        x = float(x)
    except (TypeError, ValueError):
        raise TypeError('%s: %s must be a number, not %r.' % (fn, what, x)) from None
    if not math.isfinite(x):
        raise ValueError('%s: %s must be finite (got %r).' % (fn, what, x))
    return x


def _spheres(bodies, mask=-1):
    return [b for b in bodies if b is not None and isinstance(b.shape, Sphere) and (mask == -1 or b.mask & mask)]


def _sphereExtrema(spheres, centers=False):
    inf = float('inf')
    lo, hi = [inf] * 3, [-inf] * 3
    for b in spheres:
        p, r = b.state.pos, (0 if centers else b.shape.radius)
        for k in range(3):
            lo[k] = min(lo[k], p[k] - r)
            hi[k] = max(hi[k], p[k] + r)
    return Vector3(*lo), Vector3(*hi)


def _phys(i):
    """The NormShearPhys of a real interaction, or None."""
    return i.phys if isinstance(i.phys, NormShearPhys) else None


def _aabbVolume(fn):
    """The volume deduced from aabbDim() (aperiodic scenes), checked."""
    d = aabbDim()
    v = d[0] * d[1] * d[2]
    if not (math.isfinite(v) and v > 0):
        raise ValueError('%s: no volume given and none can be deduced from utils.aabbDim() (there are no spheres, or they '
                         'span no volume); pass volume=... .' % fn)
    return v


def _bodyVolume(b):
    """Volume of a sphere or a box body (0 for other shapes)."""
    if isinstance(b.shape, Sphere):
        return 4. / 3. * math.pi * b.shape.radius ** 3
    if isinstance(b.shape, Box):
        e = b.shape.extents
        return 8 * e[0] * e[1] * e[2]
    return 0.


def _matrix(rows):
    return Matrix3(*[float(x) for row in rows for x in row])


def _outerAdd(acc, a, b, w=1.):
    """acc (3×3 list of lists) += w·a bᵀ."""
    for r in range(3):
        ar = w * a[r]
        row = acc[r]
        for c in range(3):
            row[c] += ar * b[c]


def _zeros33():
    return [[0.] * 3 for _ in range(3)]


def _isDiagonal(m):
    return all(m[r, c] == 0 for r in range(3) for c in range(3) if r != c)


def _shiftFn():
    """A function giving the shift of an interaction's second body (hSize·cellDist; None when aperiodic)."""
    if not _O.periodic:
        return None
    H = _O.cell.hSize
    cols = [H.col(k) for k in range(3)]

    def shift(i):
        c = i.cellDist
        if c[0] == 0 and c[1] == 0 and c[2] == 0:
            return None
        return cols[0] * c[0] + cols[1] * c[1] + cols[2] * c[2]
    return shift


def _branch(i, bodies, shift):
    """x₁ − (x₂ + hSize·cellDist): the branch vector from the second body's (image's) centre to the first one's."""
    l = bodies[i.id1].state.pos - bodies[i.id2].state.pos
    if shift is not None:
        s = shift(i)
        if s is not None:
            l = l - s
    return l


def _cellVolume(fn):
    V = _O.cell.volume
    if not (math.isfinite(V) and V > 0):
        raise ValueError('%s: the periodic cell has no positive volume (%r).' % (fn, V))
    return V


def _sceneVolume(volume, fn):
    """A positive *volume* as given; otherwise the cell's volume (periodic) or the one of utils.aabbDim()."""
    volume = _finite(volume, 'volume', fn)
    if volume > 0:
        return volume
    return _cellVolume(fn) if _O.periodic else _aabbVolume(fn)


# ----------------------------------------------------------------------------------------------------------------
# bounding boxes and geometry
# ----------------------------------------------------------------------------------------------------------------
@_held
def aabbExtrema(cutoff=0.0, centers=False):
    """Return coordinates of box enclosing all spherical bodies

    :param bool centers: do not take sphere radii in account, only their centroids
    :param float∈〈0…1〉 cutoff: relative dimension by which the box will be cut away at its boundaries.
    :return: [lower corner, upper corner] as [Vector3,Vector3]; with no spheres, (inf,inf,inf) and (-inf,-inf,-inf).
    """
    cutoff = _finite(cutoff, 'cutoff', 'aabbExtrema')
    if cutoff < 0 or cutoff > 1:
        raise ValueError('aabbExtrema: cutoff must be in 0…1 (got %r).' % cutoff)
    lo, hi = _sphereExtrema(_spheres(list(_O.bodies)), centers)
    if cutoff == 0:
        return [lo, hi]
    dim = hi - lo
    return [lo + cutoff * dim, hi - cutoff * dim]


def aabbDim(cutoff=0., centers=False):
    """Return dimensions of the axis-aligned bounding box, optionally with relative part *cutoff* cut away."""
    a = aabbExtrema(cutoff, centers)
    return a[1] - a[0]


def aabbWalls(extrema=None, thickness=0, oversizeFactor=1.5, **kw):
    """Return 6 boxes that will wrap existing packing as walls from all sides; extrema are extremal points of the
    Aabb of the packing (will be calculated if not specified); thickness is wall thickness (will be 1/10 of the X-dimension
    if not specified); walls will be enlarged in their plane by oversizeFactor. The boxes come in the order minX, maxX,
    minY, maxY, minZ, maxZ. `**kw` go to :func:`box`."""
    walls = []
    if not extrema:
        extrema = aabbExtrema()
    mn, mx = Vector3(extrema[0]), Vector3(extrema[1])
    if not thickness:
        thickness = (mx[0] - mn[0]) / 10.
    center = (mn + mx) * .5
    ext = (mx - mn) * .5 * oversizeFactor
    for axis in range(3):
        for i, sgn in enumerate((-1, 1)):
            c = Vector3(center)
            c[axis] = (mn if sgn < 0 else mx)[axis] + sgn * thickness * .5
            e = Vector3(ext)
            e[axis] = thickness * .5
            walls.append(box(c, e, **kw))
    return walls


def aabbExtrema2d(pts):
    """Return 2d bounding box for a sequence of 2-tuples."""
    try:
        pts = [(float(p[0]), float(p[1])) for p in pts]
    except (TypeError, ValueError, IndexError):
        raise TypeError('aabbExtrema2d: pts must be a sequence of 2-tuples of numbers.') from None
    if not pts:
        raise ValueError('aabbExtrema2d: pts is empty.')
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    return Vector2(min(xs), min(ys)), Vector2(max(xs), max(ys))


def fractionalBox(fraction=1.0, minMax=None):
    """Return (min,max) that is the original minMax box (or aabb of the whole simulation if not specified) linearly
    scaled around its center to the fraction factor"""
    fraction = _finite(fraction, 'fraction', 'fractionalBox')
    if minMax is None:
        minMax = aabbExtrema()
    mn, mx = _vec3(minMax[0], 'minMax[0]', 'fractionalBox'), _vec3(minMax[1], 'minMax[1]', 'fractionalBox')
    center, half = .5 * (mn + mx), (.5 * fraction) * (mx - mn)
    return (center - half, center + half)


@_held
def perpendicularArea(axis, consider=lambda b: True):
    """Return area perpendicular to given axis (0=x,1=y,2=z) generated by bodies for which the function consider
    returns True (defaults to returning True always) and which is of the type :yref:`Sphere`: the area of the
    rectangle enclosing the spheres (radii included) in the plane perpendicular to *axis*."""
    axis = _axis(axis, 'perpendicularArea')
    lo, hi = _sphereExtrema([b for b in _spheres(list(_O.bodies)) if consider(b)])
    d = hi - lo
    if not math.isfinite(d[0]):
        return 0.
    return d[(axis + 1) % 3] * d[(axis + 2) % 3]


def ptInAABB(p, minPt, maxPt):
    """Return True/False whether the point p is within box given by its min and max corners"""
    fn = 'ptInAABB'
    p, lo, hi = _vec3(p, 'the point', fn), _vec3(minPt, 'the min corner', fn), _vec3(maxPt, 'the max corner', fn)
    return all(lo[k] <= p[k] <= hi[k] for k in range(3))


def pointInsidePolygon(pt, vertices):
    """Return True/False whether the 2d point *pt* (a 2-tuple) is inside the polygon given by the sequence of its 2d
    *vertices* (even-odd rule: a ray from the point crosses the border an odd number of times)."""
    try:
        x, y = float(pt[0]), float(pt[1])
        poly = [(float(v[0]), float(v[1])) for v in vertices]
    except (TypeError, ValueError, IndexError):
        raise TypeError('pointInsidePolygon: the point must be a 2-tuple and the polygon a sequence of 2-tuples.') from None
    if len(poly) < 3:
        raise ValueError('pointInsidePolygon: a polygon needs at least 3 vertices (got %d).' % len(poly))
    inside = False
    for k in range(len(poly)):
        (x1, y1), (x2, y2) = poly[k - 1], poly[k]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def spher2cart(spher):
    """Return the cartesian coordinates (x,y,z) of the point given by its spherical coordinates (r,θ,φ) as a Vector3:
    r the distance from the origin, θ the polar angle from the +z axis, φ the azimuth from the +x axis in the xy plane
    (x = r sinθ cosφ, y = r sinθ sinφ, z = r cosθ)."""
    r, theta, phi = _vec3(spher, '(r,theta,phi)', 'spher2cart')
    return Vector3(r * math.sin(theta) * math.cos(phi), r * math.sin(theta) * math.sin(phi), r * math.cos(theta))


def cart2spher(cart):
    """Return the spherical coordinates (r,θ,φ) of the cartesian point (x,y,z), as a Vector3 (see :func:`spher2cart`):
    r ≥ 0, θ ∈ [0,π], φ ∈ (−π,π]; the origin gives (0,0,0)."""
    x, y, z = _vec3(cart, '(x,y,z)', 'cart2spher')
    r = math.sqrt(x * x + y * y + z * z)
    if r == 0:
        return Vector3(0, 0, 0)
    return Vector3(r, math.acos(max(-1., min(1., z / r))), math.atan2(y, x))


def xMirror(half):
    """Mirror a sequence of 2d points around the x axis (changing sign on the y coord). The sequence should start up
    and then it will wrap from y downwards (or vice versa). A last point lying on the x axis (its own mirror image) is
    not duplicated."""
    try:
        pts = [(float(p[0]), float(p[1])) for p in half]
    except (TypeError, ValueError, IndexError):
        raise TypeError('xMirror: half must be a sequence of 2d points.') from None
    mirrored = pts[:-1] if pts and pts[-1][1] == 0 else pts
    return pts + [(x, -y) for x, y in reversed(mirrored)]


def _tetraVertices(vertices, fn):
    try:
        vs = [_vec3(v, 'a vertex', fn) for v in vertices]
    except TypeError:
        raise TypeError('%s: the argument must be a sequence of 4 Vector3.' % fn) from None
    if len(vs) != 4:
        raise ValueError('%s: a tetrahedron has 4 vertices (got %d).' % (fn, len(vs)))
    return vs


def TetrahedronSignedVolume(vertices):
    """Signed volume of the tetrahedron given by its 4 vertices: (v₁−v₀)·((v₂−v₀)×(v₃−v₀))/6, positive when v₁, v₂,
    v₃ turn counterclockwise seen from the side opposite to v₀."""
    v = _tetraVertices(vertices, 'TetrahedronSignedVolume')
    return (v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0])) / 6.


def TetrahedronVolume(vertices):
    """Volume of the tetrahedron given by its 4 vertices (absolute value of :func:`TetrahedronSignedVolume`)."""
    return abs(TetrahedronSignedVolume(vertices))


def TetrahedronInertiaTensor(vertices):
    """Inertia tensor (unit density) of the tetrahedron given by its 4 vertices, with respect to the origin of the
    coordinates: I = tr(C)·1 − C with the second moment C = ∫ x xᵀ dV = V/20 (Σᵢ vᵢvᵢᵀ + (Σᵢ vᵢ)(Σᵢ vᵢ)ᵀ)."""
    v = _tetraVertices(vertices, 'TetrahedronInertiaTensor')
    vol = TetrahedronVolume(v)
    s = v[0] + v[1] + v[2] + v[3]
    C = _zeros33()
    for p in v:
        _outerAdd(C, p, p, vol / 20.)
    _outerAdd(C, s, s, vol / 20.)
    tr = C[0][0] + C[1][1] + C[2][2]
    return _matrix([[(tr if r == c else 0.) - C[r][c] for c in range(3)] for r in range(3)])


def TetrahedronCentralInertiaTensor(vertices):
    """Inertia tensor (unit density) of the tetrahedron given by its 4 vertices, with respect to its centroid."""
    v = _tetraVertices(vertices, 'TetrahedronCentralInertiaTensor')
    c = (v[0] + v[1] + v[2] + v[3]) / 4.
    return TetrahedronInertiaTensor([p - c for p in v])


# ----------------------------------------------------------------------------------------------------------------
# colours, display flags, random orientation
# ----------------------------------------------------------------------------------------------------------------
def randomOrientation():
    """Returns (uniformly distributed) random orientation. Taken from Eigen::Quaternion::UnitRandom() source code.
    Uses standard Python random.random() function(s), you can random.seed() it"""
    u1, u2, u3 = random.random(), 2 * math.pi * random.random(), 2 * math.pi * random.random()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    return Quaternion(a * math.sin(u2), a * math.cos(u2), b * math.sin(u3), b * math.cos(u3))


@_held
def randomizeColors(onlyDynamic=False):
    """Assign random colors to :yref:`Shape::color`.

    If onlyDynamic is true, only dynamic bodies will have the color changed."""
    for b in list(_O.bodies):
        if b is not None and b.shape is not None and (b.dynamic or not onlyDynamic):
            b.shape.color = randomColor()


def _setShapeFlag(attr, value, which):
    with _O.hold():
        for b in list(_O.bodies):
            if b is not None and b.shape is not None and which(b):
                setattr(b.shape, attr, value)


def wireAll():
    """Set :yref:`Shape::wire` on all bodies to True, rendering them with wireframe only."""
    _setShapeFlag('wire', True, lambda b: True)


def wireNone():
    """Set :yref:`Shape::wire` on all bodies to False, rendering them as solids."""
    _setShapeFlag('wire', False, lambda b: True)


def wireNoSpheres():
    """Set :yref:`Shape::wire` to True on non-spherical bodies (:yref:`Facets<Facet>`, :yref:`Walls<Wall>`)."""
    _setShapeFlag('wire', True, lambda b: not isinstance(b.shape, Sphere))


def highlightNone():
    """Reset :yref:`highlight<Shape::highlight>` on all bodies."""
    _setShapeFlag('highlight', False, lambda b: True)


# ----------------------------------------------------------------------------------------------------------------
# engines, process
# ----------------------------------------------------------------------------------------------------------------
def typedEngine(name):
    """Return first engine from current O.engines, identified by its type (as string)."""
    for e in _O.engines:
        if e.__class__.__name__ == name:
            return e
    return None


def replaceCollider(colliderEngine):
    """Replaces collider (:yref:`Collider`) engine with the engine supplied. Raises error if no collider is in
    engines."""
    if not isinstance(colliderEngine, Collider):
        raise TypeError('replaceCollider: the new engine must be a Collider, not %s.' % type(colliderEngine).__name__)
    with _O.hold():
        engines = _O.engines
        for k, e in enumerate(engines):
            if isinstance(e, Collider):
                engines[k] = colliderEngine
                _O.engines = engines
                return
    raise RuntimeError('replaceCollider: there is no Collider in O.engines to replace.')


def vmData():
    """Return memory usage data from Linux's /proc/[pid]/status, line VmData (in kB, as an int)."""
    with open('/proc/%d/status' % os.getpid()) as f:
        for line in f:
            if line.startswith('VmData:'):
                return int(line.split()[1])
    raise RuntimeError('vmData: /proc/%d/status has no VmData line.' % os.getpid())


# ----------------------------------------------------------------------------------------------------------------
# interactions of bodies
# ----------------------------------------------------------------------------------------------------------------
@_held
def avgNumInteractions(cutoff=0., skipFree=False, considerClumps=False):
    r"""Return average numer of interactions per particle, also known as *coordination number* $Z$. This number is
    defined as $Z=2C/N$, where $C$ is number of contacts and $N$ is number of particles. With *skipFree*, particles not
    contributing to stable state of the packing are skipped, following equation (8) given in [Thornton2000]_:
    $Z_m=\frac{2C-N_1}{N-N_0-N_1}$

    :param cutoff: cut some relative part of the sample's bounding box away.
    :param skipFree: see above.
    :param considerClumps: also consider clumps if cutoff=0 and skipFree=False.
    """
    bodies = list(_O.bodies)
    intrs = list(_O.interactions)
    if cutoff == 0 and not skipFree and not considerClumps:
        n = len([b for b in bodies if b is not None])
        return 2. * len(intrs) / n if n else 0.
    lo, hi = aabbExtrema(cutoff)
    byId = {b.id: b for b in bodies if b is not None}

    def key(i):
        b = byId[i]
        return b.clumpId if considerClumps and b.isClumpMember else i
    nums = {}
    for b in byId.values():
        if not b.dynamic or (not considerClumps and b.isClump) or (considerClumps and b.isClumpMember):
            continue
        if all(lo[k] <= b.state.pos[k] <= hi[k] for k in range(3)):
            nums[b.id] = 0
    C = 0
    for i in intrs:
        a, b = key(i.id1), key(i.id2)
        for k in (a, b):
            if k in nums:
                nums[k] += 1
        if a in nums or b in nums:
            C += 1
    N = len(nums)
    if not skipFree:
        return 2. * C / N if N else 0.
    N0 = len([k for k, v in nums.items() if v == 0])
    N1 = len([k for k, v in nums.items() if v == 1])
    return (2. * C - N1) / (N - N0 - N1) if N - N0 - N1 else 0.


@_held
def numIntrsOfEachBody():
    """returns list of number of interactions of each body (indexed by body id; real interactions only)"""
    counts = [0] * len(_O.bodies)
    for i in list(_O.interactions):
        counts[i.id1] += 1
        counts[i.id2] += 1
    return counts


@_held
def intrsOfEachBody():
    """returns list of lists of interactions of each body (indexed by body id; real interactions only)"""
    lists = [[] for _ in range(len(_O.bodies))]
    for i in list(_O.interactions):
        lists[i.id1].append(i)
        lists[i.id2].append(i)
    return lists


@_held
def getBodyIdsContacts(bodyID=0):
    """Get a list of body-ids, which contacts the given body."""
    b = _body(bodyID, 'getBodyIdsContacts')
    return [i.id2 if i.id1 == b.id else i.id1 for i in list(_O.interactions) if b.id in (i.id1, i.id2)]


@_held
def maxOverlapRatio():
    r"""Return maximum overlap ration in interactions (with :yref:`ScGeom`) of two :yref:`spheres<Sphere>`. The ratio
    is computed as $\frac{u_N}{2(r_1 r_2)/(r_1+r_2)}$, where $u_N$ is the current overlap distance and $r_1$, $r_2$ are
    radii of the two spheres in contact (0 when there is no such contact)."""
    bodies = list(_O.bodies)
    ret = 0.
    for i in list(_O.interactions):
        s1, s2 = bodies[i.id1].shape, bodies[i.id2].shape
        if not (isinstance(i.geom, ScGeom) and isinstance(s1, Sphere) and isinstance(s2, Sphere)):
            continue
        r1, r2 = s1.radius, s2.radius
        ret = max(ret, i.geom.penetrationDepth * (r1 + r2) / (2 * r1 * r2))
    return ret


@_held
def negPosExtremeIds(axis, distFactor):
    """Return list of ids for spheres (only) that are on extremal ends of the specimen along given axis; distFactor
    multiplies their radius so that sphere that do not touch the boundary coordinate can also be returned.

    :return: ([ids at the negative end], [ids at the positive end]): a sphere is at the negative end when
        pos−distFactor·r ≤ the lowest sphere surface along *axis*, at the positive end when pos+distFactor·r ≥ the
        highest one.
    """
    axis = _axis(axis, 'negPosExtremeIds')
    distFactor = _finite(distFactor, 'distFactor', 'negPosExtremeIds')
    spheres = _spheres(list(_O.bodies))
    lo, hi = _sphereExtrema(spheres)
    neg = [b.id for b in spheres if b.state.pos[axis] - distFactor * b.shape.radius <= lo[axis]]
    pos = [b.id for b in spheres if b.state.pos[axis] + distFactor * b.shape.radius >= hi[axis]]
    return neg, pos


@_held
def coordsAndDisplacements(axis, Aabb=()):
    """Return tuple of 2 same-length lists for coordinates and displacements (coordinate minus reference coordinate)
    along given axis (1st arg); if the Aabb=((x_min,y_min,z_min),(x_max,y_max,z_max)) box is given, only bodies within
    this box will be considered."""
    axis = _axis(axis, 'coordsAndDisplacements')
    box = _aabbArg(Aabb, 'coordsAndDisplacements')
    coords, disps = [], []
    for b in list(_O.bodies):
        if b is None or (box and not _inBox(b.state.pos, box)):
            continue
        coords.append(b.state.pos[axis])
        disps.append(b.state.pos[axis] - b.state.refPos[axis])
    return coords, disps


def _aabbArg(aabb, fn):
    """() or a checked (min, max) pair."""
    if aabb is None or len(aabb) == 0:
        return None
    if len(aabb) != 2:
        raise ValueError('%s: the box must be given as (min corner, max corner), or () for no box.' % fn)
    return _vec3(aabb[0], 'the min corner', fn), _vec3(aabb[1], 'the max corner', fn)


def _inBox(p, box):
    return all(box[0][k] <= p[k] <= box[1][k] for k in range(3))


# ----------------------------------------------------------------------------------------------------------------
# forces
# ----------------------------------------------------------------------------------------------------------------
@_held
def sumForces(ids, direction):
    """Return summary force on bodies with given *ids*, projected on the *direction* vector (the dot product with
    *direction* as given)."""
    d = _vec3(direction, 'direction', 'sumForces')
    forces = _O.forces
    return sum((forces.f(i).dot(d) for i in _ids(ids, 'sumForces')), 0.)


@_held
def sumTorques(ids, axis, axisPt):
    """Sum forces and torques on bodies given in *ids* with respect to axis specified by a point *axisPt* and its
    direction *axis*: Σ (tᵢ + (xᵢ−axisPt)×fᵢ)·axis, *axis* as given."""
    fn = 'sumTorques'
    ax, pt = _vec3(axis, 'axis', fn), _vec3(axisPt, 'axisPt', fn)
    forces, ret = _O.forces, 0.
    for i in _ids(ids, fn):
        arm = _O.bodies[i].state.pos - pt
        ret += (forces.t(i) + arm.cross(forces.f(i))).dot(ax)
    return ret


@_held
def sumFacetNormalForces(ids, axis=-1):
    """Sum force magnitudes on given bodies (must have :yref:`shape<Body.shape>` of the :yref:`Facet` type),
    considering only part of forces perpendicular to each :yref:`facet's<Facet>` face; if *axis* has positive value,
    then the specified axis (0=x, 1=y, 2=z) will be used instead of facet's normals: Σ |fᵢ·nᵢ| (nᵢ the facet's normal
    in global coordinates), or Σ |fᵢ[axis]|."""
    fn = 'sumFacetNormalForces'
    axis = _index(axis, 'axis', fn)
    if axis > 2:
        raise ValueError('%s: axis must be -1 (the facets\' normals), 0, 1 or 2 (got %d).' % (fn, axis))
    forces, ret = _O.forces, 0.
    for i in _ids(ids, fn):
        b = _O.bodies[i]
        if not isinstance(b.shape, Facet):
            raise TypeError('%s: body #%d is not a Facet (its shape is %s).' % (fn, i, type(b.shape).__name__))
        f = forces.f(i)
        ret += abs(f[axis] if axis >= 0 else f.dot(b.state.ori * b.shape.normal))
    return ret


@_held
def forcesOnPlane(planePt, normal):
    """Find all interactions deriving from :yref:`NormShearPhys` that cross given plane and sum forces (both normal and
    shear) on them.

    :param Vector3 planePt: a point on the plane
    :param Vector3 normal: plane normal (will be normalized).
    :return: the sum of the forces that the bodies on the negative side of the plane (a body whose centre is on the
        plane counts as on the negative side) exert on those on the positive side, through the interactions crossing it.
    """
    pt, n = _vec3(planePt, 'planePt', 'forcesOnPlane'), _vec3(normal, 'normal', 'forcesOnPlane')
    if n.norm() == 0:
        raise ValueError('forcesOnPlane: the normal is a zero vector.')
    n = n.normalized()
    bodies = list(_O.bodies)
    ret = Vector3(0, 0, 0)
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is None:
            continue
        s1, s2 = (bodies[i.id1].state.pos - pt).dot(n), (bodies[i.id2].state.pos - pt).dot(n)
        if (s1 > 0) == (s2 > 0):
            continue
        # NormShearPhys forces are those on body #2
        f = ph.normalForce + ph.shearForce
        ret += f if s2 > 0 else -f
    return ret


def forcesOnCoordPlane(coord, axis):
    """Same as :func:`forcesOnPlane` for the plane perpendicular to *axis* (0, 1, 2) at the coordinate *coord*, with
    the normal pointing to +axis."""
    axis = _axis(axis, 'forcesOnCoordPlane')
    pt, n = Vector3(0, 0, 0), Vector3(0, 0, 0)
    pt[axis], n[axis] = _finite(coord, 'coord', 'forcesOnCoordPlane'), 1
    return forcesOnPlane(pt, n)


@_held
def totalForceInVolume():
    """Return summed forces on all interactions and average isotropic stiffness, as tuple (Vector3,float): the force is
    Σ over the :yref:`NormShearPhys` interactions of the absolute values of the components of their force
    (normal+shear), the stiffness the mean of (kn+2ks)/3 (0 with no interactions)."""
    force, stiff, n = [0.] * 3, 0., 0
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is None:
            continue
        f = ph.normalForce + ph.shearForce
        for k in range(3):
            force[k] += abs(f[k])
        stiff += (ph.kn + 2 * ph.ks) / 3.
        n += 1
    return Vector3(*force), (stiff / n if n else 0.)


# ----------------------------------------------------------------------------------------------------------------
# stress, fabric, porosity
# ----------------------------------------------------------------------------------------------------------------
def _volumeArg(volume, fn):
    return _sceneVolume(volume, fn)


@_held
def getStress(volume=0):
    r"""Compute and return Love-Weber stress tensor:

    $\sigma_{ij}=\frac{1}{V}\sum_b f_i^b l_j^b$, where the sum is over all interactions, with $f$ the contact force and
    $l$ the branch vector (joining centers of the bodies). Stress is negativ for repulsive contact forces, i.e.
    compression. $V$ can be passed to the function. If it is not, it will be equal to the volume of the cell in
    periodic cases, or to the one deduced from utils.aabbDim() in non-periodic cases.

    $f$ is the force on the interaction's second body (:yref:`NormShearPhys.normalForce` + shearForce), $l$ goes from
    the second body's centre to the first one's; interactions without a NormShearPhys are skipped.
    """
    V = _volumeArg(volume, 'getStress')
    bodies, shift = list(_O.bodies), _shiftFn()
    S = _zeros33()
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is not None:
            _outerAdd(S, ph.normalForce + ph.shearForce, _branch(i, bodies, shift))
    return _matrix(S) / V


@_held
def getStressAndTangent(volume=0, symmetry=True):
    r"""Compute overall stress of periodic cell using the same equation as function getStress. In addition, the
    tangent operator is calculated using the equation published in [Kruyt and Rothenburg1998]_:

    .. math:: S_{ijkl}=\frac{1}{V}\sum_c (k_n n_i l_j n_k l_l + k_t t_i l_j t_k l_l)

    :param float volume: same as in function getStress
    :param bool symmetry: make the tensors symmetric.
    :return: macroscopic stress tensor and tangent operator as py::tuple

    The tangent's shear part sums over the two tangential directions ($t_i t_k$ is $\delta_{ik}-n_i n_k$); $k_n$, $k_t$
    are the interaction's :yref:`NormShearPhys.kn` and ks, $l$ the branch vector of getStress. The tangent operator is
    a Matrix6 in Voigt notation (rows and columns 11, 22, 33, 23, 13, 12: $S_{ijkl}$ at row $ij$, column $kl$); with
    *symmetry*, the stress is $(\sigma+\sigma^T)/2$ and $S_{ijkl}$ is averaged over $ij\leftrightarrow ji$ and
    $kl\leftrightarrow lk$ (without it, the Voigt matrix takes the $ij$, $kl$ of the upper triangle).
    """
    fn = 'getStressAndTangent'
    V = _volumeArg(volume, fn)
    bodies, shift = list(_O.bodies), _shiftFn()
    S = _zeros33()
    C = [[[[0.] * 3 for _ in range(3)] for _ in range(3)] for _ in range(3)]
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is None or not hasattr(i.geom, 'normal'):
            continue
        l = _branch(i, bodies, shift)
        _outerAdd(S, ph.normalForce + ph.shearForce, l)
        n = i.geom.normal
        kn, kt = float(getattr(ph, 'kn', 0.)), float(getattr(ph, 'ks', 0.))
        for a in range(3):
            for k in range(3):
                w = (kn - kt) * n[a] * n[k] + (kt if a == k else 0.)
                if w == 0.:
                    continue
                for j in range(3):
                    wl = w * l[j]
                    for ll in range(3):
                        C[a][j][k][ll] += wl * l[ll]
    sig = _matrix(S) / V
    if symmetry:
        sig = .5 * (sig + sig.transpose())
    voigt = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))

    def comp(p, q):
        (a, b), (c, d) = voigt[p], voigt[q]
        if symmetry:
            return .25 * (C[a][b][c][d] + C[b][a][c][d] + C[a][b][d][c] + C[b][a][d][c]) / V
        return C[a][b][c][d] / V
    T = Matrix6(*[comp(p, q) for p in range(6) for q in range(6)])
    return sig, T


@_held
def stressTensorOfPeriodicCell(smallStrains=True):
    r"""Stress tensor of the periodic cell: the Love-Weber stress of :func:`getStress`, with the cell's volume
    ($\sigma_{ij}=\frac{1}{V}\sum_c f_i l_j$, compression negative). *smallStrains* (accepted for compatibility) has
    no effect: the current volume and branch vectors are used. Raises RuntimeError for an aperiodic scene."""
    if not _O.periodic:
        raise RuntimeError('utils.stressTensorOfPeriodicCell: the scene is not periodic (set O.periodic=True and O.cell, '
                           'or use utils.getStress).')
    return getStress()


def _splitThreshold(values, thresholdForce):
    """The documented default of the strong/weak split: the mean of the values."""
    if thresholdForce is None or math.isnan(thresholdForce):
        return sum(values) / len(values) if values else 0.
    return thresholdForce


@_held
def normalShearStressTensors(compressionPositive=False, splitNormalTensor=False, thresholdForce=float('nan')):
    r"""Compute overall stress tensor decomposed in 2 parts, one contributed by normal forces, the other by shear
    forces. The formulation can be found in [Thornton2000]_, eq. (3):

    .. math:: \sigma_{ij}=\frac{2}{V}\sum R N \vec{n}_i \vec{n}_j+\frac{2}{V}\sum R T \vec{n}_i\vec{t}_j

    where $V$ is the volume (the cell's in periodic simulations; aperiodic, the one deduced from
    utils.aabbDim()), $R$ is "contact radius" (half the current distance between particle centroids, #2's periodic
    image in a periodic cell), $\vec{n}$ is the
    normal vector, $\vec{t}$ is a vector perpendicular to $\vec{n}$, $N$ and $T$ are norms of normal and shear forces
    (compression negative, unless *compressionPositive*); the two parts add up to the (transposed) :func:`getStress`.

    :param bool splitNormalTensor: if true the function returns normal stress tensor split into two parts according
        to the two subnetworks of strong an weak forces: (strong normal, weak normal, shear).
    :param Real thresholdForce: threshold value according to which the normal stress tensor can be split (e.g. a zero
        value would make distinction between tensile and compressive forces); by default the mean of N. A contact is
        strong when its N is more compressive than the threshold.
    """
    fn = 'normalShearStressTensors'
    V = _sceneVolume(0, fn)
    sign = 1. if compressionPositive else -1.
    bodies, shift = list(_O.bodies), _shiftFn()
    contacts = []
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is None or not hasattr(i.geom, 'normal'):
            continue
        n = i.geom.normal
        R = .5 * _branch(i, bodies, shift).norm()
        contacts.append((n, R, sign * ph.normalForce.dot(n), sign * ph.shearForce))
    sigT, strong, weak = _zeros33(), _zeros33(), _zeros33()
    threshold = _splitThreshold([c[2] for c in contacts], thresholdForce) if splitNormalTensor else 0.
    for n, R, N, Fs in contacts:
        isStrong = (N > threshold) if compressionPositive else (N < threshold)
        _outerAdd(strong if (isStrong or not splitNormalTensor) else weak, n, n, 2 * R * N / V)
        _outerAdd(sigT, n, Fs, 2 * R / V)
    if splitNormalTensor:
        return _matrix(strong), _matrix(weak), _matrix(sigT)
    return _matrix(strong), _matrix(sigT)


@_held
def fabricTensor(cutoff=0.0, splitTensor=False, thresholdForce=float('nan')):
    r"""Computes the fabric tensor $F_{ij}=\frac{1}{n_c}\sum_c n_i n_j$ [Satake1982]_, for all interactions $c$.

    :param Real cutoff: intended to disregard boundary effects: to define in [0;1] to focus on the interactions
        located in the centered inner (1-cutoff)^3*$V$ part of the spherical packing $V$ (an interaction is located at
        its contact point; $V$ the box of utils.aabbExtrema()).
    :param bool splitTensor: split the fabric tensor into two parts related to the strong (greatest compressive normal
        forces) and weak contact forces respectively.
    :param Real thresholdForce: if the fabric tensor is split into two parts, a threshold value can be specified
        otherwise the mean contact force is considered by default. Use negative signed values for compressive states.
    :return: (F,) or, with *splitTensor*, (F strong, F weak), each normalised by its own number of contacts (a zero
        matrix for none).
    """
    fn = 'fabricTensor'
    cutoff = _finite(cutoff, 'cutoff', fn)
    if not 0 <= cutoff <= 1:
        raise ValueError('%s: cutoff must be in [0;1] (got %r).' % (fn, cutoff))
    box = None
    if cutoff > 0:
        lo, hi = aabbExtrema()
        c, half = .5 * (lo + hi), (.5 * (1 - cutoff)) * (hi - lo)
        box = (c - half, c + half)
    contacts = []
    for i in list(_O.interactions):
        g = i.geom
        if not hasattr(g, 'normal') or (box and not _inBox(g.contactPoint, box)):
            continue
        ph = _phys(i)
        fN = -ph.normalForce.dot(g.normal) if ph is not None else 0.
        contacts.append((g.normal, fN))
    groups = [contacts]
    if splitTensor:
        t = _splitThreshold([c[1] for c in contacts], thresholdForce)
        groups = [[c for c in contacts if c[1] < t], [c for c in contacts if c[1] >= t]]
    ret = []
    for g in groups:
        F = _zeros33()
        for n, _ in g:
            _outerAdd(F, n, n, 1. / len(g))
        ret.append(_matrix(F))
    return tuple(ret)


@_held
def bodyStressTensors():
    r"""Compute and return a table with per-particle stress tensors. Each tensor represents the average stress in one
    particle, obtained from the contour integral of applied load:
    $\sigma_{ij}=\frac{1}{V}\sum_b x_i^b f_j^b$ over the contacts $b$ of the particle, $x^b$ the contact point
    (:yref:`ScGeom.contactPoint`) relative to the particle's centre and $f^b$ the contact force on the particle.
    The list is indexed by body id; bodies with no volume (not a :yref:`Sphere` or a :yref:`Box`) get a zero matrix.
    """
    bodies, shift = list(_O.bodies), _shiftFn()
    S = [_zeros33() for _ in bodies]
    for i in list(_O.interactions):
        ph = _phys(i)
        if ph is None or not hasattr(i.geom, 'contactPoint'):
            continue
        f2 = ph.normalForce + ph.shearForce
        c = i.geom.contactPoint
        x2 = bodies[i.id2].state.pos
        s2 = shift(i) if shift is not None else None
        if s2 is not None:  # in a periodic cell the contact point is at #2's image: x₂ + hSize·cellDist
            x2 = x2 + s2
        _outerAdd(S[i.id1], c - bodies[i.id1].state.pos, f2, -1.)
        _outerAdd(S[i.id2], c - x2, f2, 1.)
    ret = []
    for b, s in zip(bodies, S):
        v = _bodyVolume(b) if b is not None else 0.
        ret.append(_matrix(s) / v if v > 0 else Matrix3.Zero)
    return ret


@_held
def porosity(volume=-1):
    r"""Compute packing porosity $\frac{V-V_s}{V}$ where $V$ is overall volume and $V_s$ is volume of spheres.

    :param float volume: overall volume $V$. For periodic simulations, current volume of the :yref:`Cell` is used. For
        aperiodic simulations, the value deduced from utils.aabbDim() is used. For compatibility reasons, positive values
        passed by the user are also accepted in this case.
    """
    V = _volumeArg(volume, 'porosity')
    return (V - getSpheresVolume()) / V


@_held
def voxelPorosity(resolution=200, start=Vector3(0, 0, 0), end=Vector3(0, 0, 0)):
    r"""Compute packing porosity $\frac{V-V_v}{V}$ where $V$ is a specified volume (from start to end) and $V_v$ is
    volume of voxels that fall inside any sphere. The calculation method is to divide whole volume into a dense grid
    of voxels (at given resolution: *resolution* voxels along each axis), and count the voxels (their centres) that
    fall inside any of the spheres. This method allows one to calculate porosity in any given sub-volume of a whole
    sample. It is properly excluding part of a sphere that does not fall inside a specified volume. When start and end
    are equal (the default), the box of utils.aabbExtrema() is used (in a periodic scene: the cell, from the origin to
    its size, with every sphere's periodic images; a sheared cell needs start and end).

    :param int resolution: voxel grid resolution (one byte per voxel: resolution=800 uses 500MB of RAM).
    :param Vector3 start: start corner of the volume.
    :param Vector3 end: end corner of the volume.
    """
    import numpy
    fn = 'voxelPorosity'
    res = _index(resolution, 'resolution', fn)
    if res < 1:
        raise ValueError('%s: resolution must be positive (got %d).' % (fn, res))
    lo, hi = _vec3(start, 'start', fn), _vec3(end, 'end', fn)
    peri = _O.periodic
    if lo == hi:
        if peri:
            if not _isDiagonal(_O.cell.hSize):
                raise ValueError('%s: the periodic cell is sheared or rotated; give start and end (a box).' % fn)
            lo, hi = Vector3(0, 0, 0), Vector3(_O.cell.size)
        else:
            lo, hi = aabbExtrema()
    lo, hi = lo.cwiseMin(hi), lo.cwiseMax(hi)
    size = hi - lo
    if not (all(math.isfinite(size[k]) for k in range(3)) and min(size) > 0):
        raise ValueError('%s: the volume from start to end is empty.' % fn)
    h = [size[k] / res for k in range(3)]
    axes = [lo[k] + (numpy.arange(res) + .5) * h[k] for k in range(3)]
    full = numpy.zeros((res, res, res), dtype=bool)
    spheres = [(b.state.pos, b.shape.radius) for b in _spheres(list(_O.bodies))]
    if peri:  # every image of each sphere (wrapped into the cell, then its 26 neighbours)
        H = _O.cell.hSize
        cols = [H.col(k) for k in range(3)]
        shifts = [cols[0] * a + cols[1] * b + cols[2] * c for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
        spheres = [(_O.cell.wrap(p) + d, r) for p, r in spheres for d in shifts]
    for p, r in spheres:
        rng = []
        for k in range(3):
            a = max(0, int(math.floor((p[k] - r - lo[k]) / h[k])))
            z = min(res, int(math.ceil((p[k] + r - lo[k]) / h[k])) + 1)
            rng.append((a, z))
        if any(a >= z for a, z in rng):
            continue
        dx, dy, dz = [(axes[k][rng[k][0]:rng[k][1]] - p[k]) ** 2 for k in range(3)]
        inside = dx[:, None, None] + dy[None, :, None] + dz[None, None, :] <= r * r
        full[rng[0][0]:rng[0][1], rng[1][0]:rng[1][1], rng[2][0]:rng[2][1]] |= inside
    return 1. - float(full.sum()) / res ** 3


def voxelPorosityTriaxial(triax, resolution=200, offset=0):
    """Calculate the porosity of a sample, given the TriaxialCompressionEngine.

    A function :func:`voxelPorosity` is invoked, with the volume of a box enclosed by TriaxialCompressionEngine walls.
    The additional parameter offset allows using a smaller volume inside the box, where each side of the volume is at
    offset distance from the walls. By this way it is possible to find a more precise porosity of the sample, since at
    walls' contact the porosity is usually reduced.

    :param triax: the TriaxialCompressionEngine handle (any :yref:`TriaxialStressController`)
    :param resolution: voxel grid resolution
    :param offset: offset distance
    :return: the porosity of the sample inside given volume
    """
    fn = 'voxelPorosityTriaxial'
    if not isinstance(triax, TriaxialStressController):
        raise TypeError('%s: triax must be a TriaxialStressController (e.g. a TriaxialCompressionEngine), not %s.' % (fn, type(triax).__name__))
    offset = _finite(offset, 'offset', fn)
    with _O.hold():
        ids = [triax.wall_left_id, triax.wall_right_id, triax.wall_bottom_id, triax.wall_top_id, triax.wall_back_id, triax.wall_front_id]
        walls = [_body(i, fn) for i in ids]
        lo, hi = Vector3(0, 0, 0), Vector3(0, 0, 0)
        for k in range(3):
            for side, w in enumerate(walls[2 * k:2 * k + 2]):
                if triax.thickness >= 0:
                    h = triax.thickness / 2.
                elif isinstance(w.shape, Box):
                    R = w.state.ori.toRotationMatrix()
                    h = sum(abs(R[k, j]) * w.shape.extents[j] for j in range(3))
                else:
                    h = 0.
                if side == 0:
                    lo[k] = w.state.pos[k] + h + offset
                else:
                    hi[k] = w.state.pos[k] - h - offset
    if not all(hi[k] > lo[k] for k in range(3)):
        raise ValueError('%s: the walls (less the offset %g) enclose no volume (%s...%s).' % (fn, offset, lo, hi))
    return voxelPorosity(resolution, lo, hi)


# ----------------------------------------------------------------------------------------------------------------
# momentum, time steps
# ----------------------------------------------------------------------------------------------------------------
@_held
def angularMomentum(origin=Vector3(0, 0, 0)):
    """Total angular momentum of the dynamic bodies with respect to *origin*:
    Σ (xᵢ−origin)×mᵢvᵢ + Iᵢωᵢ, the inertia tensor Iᵢ in global coordinates (rotated by the body's orientation)."""
    o = _vec3(origin, 'origin', 'angularMomentum')
    ret = Vector3(0, 0, 0)
    for b in list(_O.bodies):
        if b is None or not b.dynamic:
            continue
        s = b.state
        local = s.ori.conjugate() * s.angVel
        ret += (s.pos - o).cross(s.mass * s.vel) + s.ori * local.cwiseProduct(s.inertia)
    return ret


@_held
def RayleighWaveTimeStep():
    r"""Determination of time step according to Rayleigh wave speed of force propagation: the smallest, over the
    spheres with an :yref:`ElastMat`, of the time the Rayleigh wave takes to cross the radius,
    $r\sqrt{\rho/G}/(0.1631\nu+0.876605)$ with $G=E/(2(1+\nu))$ (inf with no such sphere, as :func:`PWaveTimeStep`)."""
    dt = float('inf')
    for b in _spheres(list(_O.bodies)):
        m = b.mat
        if not isinstance(m, ElastMat):
            continue
        if not (m.young > 0 and m.poisson > -1 and m.density > 0):
            raise ValueError('RayleighWaveTimeStep: material %r of body #%d has young=%g, poisson=%g, density=%g (a wave speed '
                             'needs young>0, poisson>-1, density>0).' % (m.label, b.id, m.young, m.poisson, m.density))
        G = m.young / (2 * (1 + m.poisson))
        dt = min(dt, b.shape.radius * math.sqrt(m.density / G) / (.1631 * m.poisson + .876605))
    return dt


# ----------------------------------------------------------------------------------------------------------------
# changing bodies
# ----------------------------------------------------------------------------------------------------------------
def _axesArg(axis, fn):
    if not isinstance(axis, str) or not axis or any(c not in 'xyz' for c in axis):
        raise ValueError("%s: axis must be a string of the letters x, y, z (e.g. 'xyz', 'xy'), not %r." % (fn, axis))
    return ['xyz'.index(c) for c in axis]


def _setVectorComponents(bodyId, value, axis, attr, fn):
    with _O.hold():
        b = _body(bodyId, fn)
        v = _vec3(value, attr, fn)
        cur = getattr(b.state, attr)
        for k in _axesArg(axis, fn):
            cur[k] = v[k]
        setattr(b.state, attr, cur)


def setBodyPosition(id, pos, axis='xyz'):
    """Set a body position from its id and a new vector3r.

    :param int id: the body id.
    :param Vector3 pos: the desired updated position.
    :param str axis: the axis along which the position has to be updated (ex: if axis=="xy" and
        pos==Vector3r(r0,r1,r2), r2 will be ignored and the position along z will not be updated).
    """
    _setVectorComponents(id, pos, axis, 'pos', 'setBodyPosition')


def setBodyVelocity(id, vel, axis='xyz'):
    """Set a body velocity from its id and a new vector3r.

    :param int id: the body id.
    :param Vector3 vel: the desired updated velocity.
    :param str axis: the axis along which the velocity has to be updated (ex: if axis=="xy" and
        vel==Vector3r(r0,r1,r2), r2 will be ignored and the velocity along z will not be updated).
    """
    _setVectorComponents(id, vel, axis, 'vel', 'setBodyVelocity')


def setBodyAngularVelocity(id, angVel):
    """Set a body angular velocity from its id and a new Vector3r.

    :param int id: the body id.
    :param Vector3 angVel: the desired updated angular velocity.
    """
    _setVectorComponents(id, angVel, 'xyz', 'angVel', 'setBodyAngularVelocity')


def setBodyOrientation(id, ori):
    """Set a body orientation from its id and a new Quaternionr.

    :param int id: the body id.
    :param Quaternion ori: the desired updated orientation.
    """
    if not isinstance(ori, Quaternion):
        raise TypeError('setBodyOrientation: ori must be a Quaternion, not %s.' % type(ori).__name__)
    with _O.hold():
        _body(id, 'setBodyOrientation').state.ori = ori


def setBodyColor(id, color):
    """Set a body color from its id and a new Vector3r.

    :param int id: the body id.
    :param Vector3 color: the desired updated color.
    """
    c = _vec3(color, 'color', 'setBodyColor')
    with _O.hold():
        b = _body(id, 'setBodyColor')
        if b.shape is None:
            raise ValueError('setBodyColor: body #%d has no shape to color.' % b.id)
        b.shape.color = c


@_held
def shiftBodies(ids, shift):
    """Shifts bodies listed in ids without updating their velocities (returns 1.0)."""
    s = _vec3(shift, 'shift', 'shiftBodies')
    for i in _ids(ids, 'shiftBodies'):
        st = _O.bodies[i].state
        st.pos = st.pos + s
    return 1.


@_held
def setRefSe3():
    """Set reference :yref:`positions<State::refPos>` and :yref:`orientations<State::refOri>` of all :yref:`bodies<Body>`
    equal to their current :yref:`positions<State::pos>` and :yref:`orientations<State::ori>`."""
    for b in list(_O.bodies):
        if b is not None:
            b.state.refPos, b.state.refOri = b.state.pos, b.state.ori
    if _O.periodic:
        _O.cell.refHSize = _O.cell.hSize


@_held
def setContactFriction(angleRad):
    """Modify the friction angle (in radians) inside the material classes and existing contacts. The friction for
    non-dynamic bodies is not modified: the materials of the dynamic bodies get *angleRad*, and every existing
    :yref:`FrictPhys` contact tan(min(φ₁,φ₂)) of its bodies' materials' friction angles (as
    :yref:`Ip2_FrictMat_FrictMat_FrictPhys` does)."""
    angle = _finite(angleRad, 'angleRad', 'setContactFriction')
    bodies = list(_O.bodies)
    for b in bodies:
        if b is not None and b.dynamic and isinstance(b.mat, FrictMat):
            b.mat.frictionAngle = angle
    for i in list(_O.interactions):
        m1, m2 = bodies[i.id1].mat, bodies[i.id2].mat
        if isinstance(i.phys, FrictPhys) and isinstance(m1, FrictMat) and isinstance(m2, FrictMat):
            i.phys.tangensOfFrictionAngle = math.tan(min(m1.frictionAngle, m2.frictionAngle))


def _multiplierArg(multiplier, fn):
    m = _finite(multiplier, 'multiplier', fn)
    if m <= 0:
        raise ValueError('%s: multiplier must be positive (got %r).' % (fn, m))
    return m


def _grow(b, m, updateMass):
    b.shape.radius = b.shape.radius * m
    if updateMass:
        b.state.mass = b.state.mass * m ** 3
        b.state.inertia = b.state.inertia * m ** 5


def growParticle(bodyID, multiplier, updateMass=True):
    """Change the size of a single sphere (to be implemented: single clump). If updateMass=True, then the mass is
    updated (mass·multiplier³, inertia·multiplier⁵). A clump's id grows the clump: its members' sizes and places about
    its centroid."""
    m = _multiplierArg(multiplier, 'growParticle')
    with _O.hold():
        b = _body(bodyID, 'growParticle')
        if b.isClump:
            _O.bodies._growClump(b.id, m, updateMass)
            return
        if b.isClumpMember:
            raise ValueError('growParticle: body #%d is a member of clump #%d (grow the clump).' % (b.id, b.clumpId))
        if not isinstance(b.shape, Sphere):
            raise TypeError('growParticle: body #%d is not a Sphere (its shape is %s).' % (b.id, type(b.shape).__name__))
        _grow(b, m, updateMass)


@_held
def growParticles(multiplier, updateMass=True, dynamicOnly=True):
    """Change the size of spheres and clumps of spheres by the multiplier. If updateMass=True, then the mass and
    inertia are updated. dynamicOnly=True will select dynamic bodies."""
    m = _multiplierArg(multiplier, 'growParticles')
    bodies = list(_O.bodies)
    for b in _spheres(bodies):
        if (b.dynamic or not dynamicOnly) and not b.isClumpMember:
            _grow(b, m, updateMass)
    for b in bodies:  # a clump: its members' sizes and places about its centroid
        if b.isClump and (b.dynamic or not dynamicOnly):
            _O.bodies._growClump(b.id, m, updateMass)


def setNewVerticesOfFacet(b, v1, v2, v3):
    """Sets new vertices (in global coordinates) to given facet: its position becomes the centre of the inscribed
    circle, as in :func:`facet`."""
    fn = 'setNewVerticesOfFacet'
    if not isinstance(b, Body) or not isinstance(b.shape, Facet):
        raise TypeError('%s: b must be a Body with a Facet shape.' % fn)
    vs = [_vec3(v, 'a vertex', fn) for v in (v1, v2, v3)]
    if (vs[1] - vs[0]).cross(vs[2] - vs[0]).norm() == 0:
        raise ValueError('%s: the vertices are collinear (zero area).' % fn)
    c = inscribedCircleCenter(*vs)
    with _O.hold():
        q = b.state.ori.conjugate()
        b.state.pos = c
        b.shape.setVertices(*[q * (v - c) for v in vs])


def facetBox(*args, **kw):
    """Same as :func:`yade.geom.facetBox` (the name the tutorial prose uses)."""
    from yade import geom
    return geom.facetBox(*args, **kw)


def facetCylinder(*args, **kw):
    """Same as :func:`yade.geom.facetCylinder`."""
    from yade import geom
    return geom.facetCylinder(*args, **kw)


def runningInBatch():
    """Tell whether we are running inside the batch or separately."""
    import os
    return 'PARAM_TABLE' in os.environ or 'YADE_BATCH' in os.environ


def waitIfBatch():
    """Block the simulation if running inside a batch. Typically used at the end of script so that it does not finish
    prematurely in batch mode (the execution would be ended in such a case)."""
    if runningInBatch():
        _O.wait()


# ----------------------------------------------------------------------------------------------------------------
# saved variables (yade.params.<mark>) and parameter tables
# ----------------------------------------------------------------------------------------------------------------
_VARS_TAG = 'pyVars:'


def _decodeVars(text):
    import base64
    import pickle
    return pickle.loads(base64.b64decode(text.encode('ascii')))


def saveVars(mark='', loadNow=True, **kw):
    """Save passed variables into the simulation so that it can be recovered when the simulation is loaded again.

    For example, variables *a*, *b* and *c* are defined. To save them, use::

        >>> saveVars('something',a=1,b=2,c=3)
        >>> from yade.params.something import *
        >>> a,b,c
        (1, 2, 3)

    those variables will be save in the .xml file, when the simulation itself is saved. To recover those variables
    once the .xml is loaded again, use ``loadVars('something')`` and they will be defined in the yade.params.*mark*
    module. The *loadNow* parameter calls *utils.loadVars* after saving automatically. If 'something' already exists,
    given variables will be inserted.

    The variables are pickled into ``O.tags['pyVars:'+mark]`` (base64), so only picklable values can be saved.
    """
    import base64
    import pickle
    key = _VARS_TAG + mark
    old = {}
    if key in _O.tags:
        try:
            old = _decodeVars(_O.tags[key])
        except Exception:
            old = {}
    old.update(kw)
    try:
        data = pickle.dumps(old, protocol=2)
    except Exception as e:
        raise TypeError('saveVars: only values that can be pickled can be saved (%s)' % e) from None
    _O.tags[key] = base64.b64encode(data).decode('ascii')
    if loadNow:
        loadVars(mark)


def loadVars(mark=None):
    """Load variables from *utils.saveVars*, which are saved inside the simulation. If ``mark==None``, all save
    variables are loaded. Otherwise only those with the mark passed."""
    import sys
    import types
    import yade.params
    marks = [k[len(_VARS_TAG):] for k in _O.tags.keys() if k.startswith(_VARS_TAG)] if mark is None else [mark]
    for m in marks:
        key = _VARS_TAG + m
        if key not in _O.tags:
            raise KeyError('loadVars: no variables saved with the mark %r' % m)
        d = _decodeVars(_O.tags[key])
        if m == '':
            for k, v in d.items():
                setattr(yade.params, k, v)
            continue
        modName = 'yade.params.' + m
        mod = sys.modules.get(modName)
        if mod is None:
            mod = types.ModuleType(modName, 'Variables saved with saveVars(%r, ...).' % m)
            sys.modules[modName] = mod
            setattr(yade.params, m, mod)
        for k, v in d.items():
            setattr(mod, k, v)


def readParamsFromTable(tableFileLine=None, noTableOk=True, unknownOk=False, **kw):
    """Read parameters from a file and assign them to the caller's namespace and to ``yade.params.table``.

    The format of the file is as follows (commens starting with # and empty lines allowed)::

        # commented lines allowed anywhere
        name1 name2 … # first non-blank line are column headings
                              # empty line is OK, with or without comment
        val1    val2    … # 1st parameter set
        val2    val2    … # 2nd
        …

    Assigned tags (the ``description`` column is synthesized if absent, see *utils.TableParamReader*)::

        O.tags['description']=…      # assigns the description column; might be synthesized
        O.tags['params']="name1=val1,name2=val2,…"       # all explicitly assigned parameters
        O.tags['defaultParams']="unassignedName1=defaultValue1,…"  # parameters that were left at their defaults
        O.tags['d.id']=O.tags['description']+'.'+O.tags['id']
        O.tags['id.d']=O.tags['id']+'.'+O.tags['description']

    All parameters (default as well as settable) are saved using *utils.saveVars*(``'table'``).

    :param tableFileLine: which line number (as seen in a text editor) from which text file to get the values from,
        e.g. ``'file.table:4'``; by default the ``PARAM_TABLE`` environment variable (set by yade-batch) says it
        (``YADE_BATCH`` is accepted as well)
    :param bool noTableOk: if False, raise exception if there is no table to read; use default values otherwise
    :param bool unknownOk: do not raise exception if unknown column name is found in the file, and assign it as well
    :param kw: the parameters and their default values
    :returns: number of assigned parameters (those taken from the table)

    A malformed table, a value that cannot be evaluated or a column without a default raise
    :class:`yade.tables.TableError` (a ``ValueError``; the unknown column a :class:`yade.tables.TableNameError`, also a
    ``NameError``), whose message starts with ``file:line:`` and names the column.
    """
    import inspect
    import os
    from yade import tables
    if tableFileLine is None:
        tableFileLine = tables.tableFromEnvironment()
    values = dict(kw)
    assigned = []
    description = None
    if not tableFileLine:
        if not noTableOk:
            raise EnvironmentError('readParamsFromTable: no parameter table (PARAM_TABLE is not set and no tableFileLine '
                                   'given), and noTableOk is False')
    else:
        fileName, line = tables.parseTableFileLine(tableFileLine)
        reader = tables.TableParamReader(fileName)
        if line not in reader.values:
            raise tables.TableError(fileName, line, 'no parameter set on this line (parameter sets are on lines %s)'
                                    % ', '.join(str(l) for l in reader.lines()))
        for name, raw, col in reader.parameters(line):
            if name not in kw and not unknownOk:
                raise reader.error(line, col, "parameter `%s' has no default value assigned in readParamsFromTable() "
                                   "(give one, or pass unknownOk=True)" % name, tables.TableNameError)
            if raw == '*':
                continue
            c, ch = reader.where(line, col)
            values[name] = tables.evalValue(raw, fileName, line, c, col)
            assigned.append((name, raw))
        for k, v in reader.environment(line).items():
            os.environ.setdefault(k, v)
        description = reader.descriptions[line]
    assignedNames = set(n for n, _ in assigned)
    tags = _O.tags
    tags['params'] = ','.join('%s=%s' % (n, r) for n, r in assigned)
    tags['defaultParams'] = ','.join('%s=%r' % (k, kw[k]) for k in sorted(kw) if k not in assignedNames)
    if description is not None:
        tags['description'] = description
        tags['d.id'] = description + '.' + tags['id']
        tags['id.d'] = tags['id'] + '.' + description
    else:
        tags['description'] = ''
        tags['d.id'] = tags['id.d'] = tags['id']
    saveVars('table', loadNow=True, **values)
    # the caller's namespace (a script's __main__) gets the variables directly as well
    frame = inspect.currentframe().f_back
    try:
        if frame is not None:
            frame.f_globals.update(values)
    finally:
        del frame
    return len(assigned)


# ----------------------------------------------------------------------------------------------------------------
# distributions, histograms, plots
# ----------------------------------------------------------------------------------------------------------------
@_held
def psd(bins=5, mass=True, mask=-1):
    """Calculates particle size distribution (of the spheres' diameters).

    :param int bins: number of bins
    :param bool mass: if true, the mass-PSD will be calculated (else the number of particles is counted)
    :param int mask: :yref:`Body.mask` for the body
    :return: binsSizes, binsProc, binsSumCum (numpy arrays of bins+1 values): binsSizes the bins' boundaries, from the
        smallest to the largest diameter; binsSumCum[k] how much material (in units) is in the bins below binsSizes[k],
        cumulative (0 at the smallest diameter, all the material at the largest); binsProc the same as a share of all
        the material (1 = 100 %). False when all the spheres have the same size (no distribution to bin).
    """
    import numpy
    fn = 'psd'
    bins = _index(bins, 'bins', fn)
    if bins < 1:
        raise ValueError('%s: bins must be positive (got %d).' % (fn, bins))
    mask = _index(mask, 'mask', fn)
    spheres = _spheres(list(_O.bodies), mask)
    if not spheres:
        raise ValueError('%s: there are no spheres (matching mask=%d).' % (fn, mask))
    diam = [2 * b.shape.radius for b in spheres]
    dMin, dMax = min(diam), max(diam)
    if dMin == dMax:
        return False
    amount = numpy.zeros(bins)
    width = (dMax - dMin) / bins
    for b, d in zip(spheres, diam):
        amount[min(bins - 1, int((d - dMin) / width))] += b.state.mass if mass else 1
    binsSizes = numpy.linspace(dMin, dMax, bins + 1)
    binsSumCum = numpy.concatenate(([0.], numpy.cumsum(amount)))
    return binsSizes, binsSumCum / binsSumCum[-1], binsSumCum


def bodyNumInteractionsHistogram(aabb):
    """Histogram of the number of (real) interactions of the dynamic bodies whose centre is inside *aabb*
    ((min corner, max corner), or () for all).

    :return: ([0,1,…,maximum number of interactions], [number of bodies having that many]).
    """
    box = _aabbArg(aabb, 'bodyNumInteractionsHistogram')
    with _O.hold():
        bodies, counts = list(_O.bodies), numIntrsOfEachBody()
    nums = [counts[b.id] for b in bodies if b is not None and b.dynamic and (box is None or _inBox(b.state.pos, box))]
    hist = [0] * (max(nums) + 1 if nums else 0)
    for n in nums:
        hist[n] += 1
    return list(range(len(hist))), hist


@_held
def interactionAnglesHistogram(axis, mask=0, bins=20, aabb=(), sphSph=0, minProjLen=1e-6):
    """Histogram of the directions of the interactions' normals (from the first body to the second) projected on the
    plane perpendicular to *axis*: the angle from the next axis ((axis+1)%3) towards the one after, in (−π,π].

    :param int mask: if non-zero, only interactions whose both bodies' :yref:`Body.mask` share a bit with it
    :param int bins: number of equal bins over (−π,π]
    :param aabb: (min corner, max corner): only interactions whose both bodies' centres are inside; () for all
    :param bool sphSph: only sphere-sphere interactions
    :param float minProjLen: skip normals whose projection on the plane is shorter than this
    :return: ([centres of the bins], [number of interactions in each])
    """
    fn = 'interactionAnglesHistogram'
    axis, mask, bins = _axis(axis, fn), _index(mask, 'mask', fn), _index(bins, 'bins', fn)
    if bins < 1:
        raise ValueError('%s: bins must be positive (got %d).' % (fn, bins))
    box = _aabbArg(aabb, fn)
    a1, a2 = (axis + 1) % 3, (axis + 2) % 3
    bodies = list(_O.bodies)
    width = 2 * math.pi / bins
    counts = [0] * bins
    for i in list(_O.interactions):
        b1, b2 = bodies[i.id1], bodies[i.id2]
        if mask and not (b1.mask & mask and b2.mask & mask):
            continue
        if sphSph and not (isinstance(b1.shape, Sphere) and isinstance(b2.shape, Sphere)):
            continue
        if box and not (_inBox(b1.state.pos, box) and _inBox(b2.state.pos, box)):
            continue
        n = getattr(i.geom, 'normal', None)
        if n is None or math.hypot(n[a1], n[a2]) < minProjLen:
            continue
        angle = math.atan2(n[a2], n[a1])
        if angle <= -math.pi:  # atan2(-0., x<0): the direction of π
            angle = math.pi
        k = int(math.ceil((angle + math.pi) / width)) - 1
        counts[min(bins - 1, max(0, k))] += 1
    return [-math.pi + (k + .5) * width for k in range(bins)], counts


def _pyplot():
    import matplotlib
    from matplotlib import pyplot
    return matplotlib, pyplot


def _showIfInteractive(fig):
    matplotlib, pyplot = _pyplot()
    if matplotlib.get_backend().lower() not in ('agg', 'pdf', 'ps', 'svg', 'cairo', 'template'):
        pyplot.show(block=False)


def plotNumInteractionsHistogram(cutoff=0.0):
    """Plot histogram with number of interactions per body, optionally cutting away *cutoff* relative axis-aligned
    box from specimen margin. Returns the figure."""
    nums, counts = bodyNumInteractionsHistogram(aabbExtrema(cutoff))
    matplotlib, pyplot = _pyplot()
    fig = pyplot.figure()
    ax = fig.add_subplot(111)
    ax.bar(nums, counts)
    ax.set_xlabel('Number of interactions')
    ax.set_ylabel('Body count')
    _showIfInteractive(fig)
    return fig


def plotDirections(aabb=(), mask=0, bins=20, numHist=True, noShow=False, sphSph=False):
    """Plot 3 histograms for distribution of interaction directions, in yz,xz and xy planes and (optional but default)
    histogram of number of interactions per body. If sphSph only sphere-sphere interactions are considered for the 3
    directions histograms.

    :return: If *noShow* is False, displays the figure and returns nothing. If *noShow*, the figure object is returned
        without being displayed (works the same way as :yref:`yade.plot.plot`).
    """
    matplotlib, pyplot = _pyplot()
    fig = pyplot.figure()
    n = 4 if numHist else 3
    for axis, title in enumerate(('yz', 'xz', 'xy')):
        angles, counts = interactionAnglesHistogram(axis, mask=mask, bins=bins, aabb=aabb, sphSph=sphSph)
        ax = fig.add_subplot(1, n, axis + 1, projection='polar')
        ax.bar(angles, counts, width=2 * math.pi / bins)
        ax.set_title(title)
    if numHist:
        nums, counts = bodyNumInteractionsHistogram(aabb if aabb else aabbExtrema())
        ax = fig.add_subplot(1, n, 4)
        ax.bar(nums, counts)
        ax.set_title('Number of interactions')
    if noShow:
        return fig
    _showIfInteractive(fig)
    return None


# ----------------------------------------------------------------------------------------------------------------
# uniaxial tests
# ----------------------------------------------------------------------------------------------------------------
def _hullArea(pts):
    """Area of the convex hull of 2d points (monotone chain)."""
    pts = sorted(set(pts))
    if len(pts) < 3:
        return 0.

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(seq):
        h = []
        for p in seq:
            while len(h) >= 2 and cross(h[-2], h[-1], p) <= 0:
                h.pop()
            h.append(p)
        return h[:-1]
    hull = half(pts) + half(reversed(pts))
    return .5 * abs(sum(hull[k - 1][0] * hull[k][1] - hull[k][0] * hull[k - 1][1] for k in range(len(hull))))


@_held
def approxSectionArea(coord, axis):
    """Compute area of convex hull when when taking (swept) spheres crossing the plane at coord, perpendicular to axis:
    the convex hull of the centres, projected on the plane, of the spheres that the plane crosses."""
    axis = _axis(axis, 'approxSectionArea')
    coord = _finite(coord, 'coord', 'approxSectionArea')
    a1, a2 = (axis + 1) % 3, (axis + 2) % 3
    return _hullArea([(b.state.pos[a1], b.state.pos[a2]) for b in _spheres(list(_O.bodies))
                      if abs(b.state.pos[axis] - coord) <= b.shape.radius])


def _loadSpheresText(filename, **kw):
    """Append the spheres of an ASCII file (x y z r per line, # comments) to the simulation; returns their ids."""
    ids = []
    with open(filename) as f:
        for n, line in enumerate(f, 1):
            line = line.split('#', 1)[0].split()
            if not line:
                continue
            try:
                x, y, z, r = [float(v) for v in line[:4]]
            except ValueError:
                raise ValueError('%s:%d: expected "x y z radius", got %r.' % (filename, n, ' '.join(line))) from None
            ids.append(_O.bodies.append(sphere((x, y, z), r, **kw)))
    return ids


def uniaxialTestFeatures(filename=None, areaSections=10, axis=-1, distFactor=2.2, **kw):
    """Get some data about the current packing useful for uniaxial test:

    #. Find the dimensions that is the longest (uniaxial loading axis)

    #. Find the minimum cross-section area of the specimen by examining several (areaSections) sections perpendicular
       to axis, computing area of the convex hull for each one. This will work also for non-prismatic specimen.

    #. Find the bodies that are on the negative/positive boundary, to which the straining condition should be applied.

    :param filename: if given, spheres will be loaded from this file (ASCII format: x y z r per line; *kw* go to
        :func:`sphere`); if not, current simulation will be used.
    :param float areaSection: number of section that will be used to estimate cross-section (evenly spaced inside
        the specimen: at the middles of areaSections equal slices)
    :param ∈{0,1,2} axis: if given, force strained axis, rather than computing it from predominant length
    :return: dictionary with keys ``negIds``, ``posIds``, ``axis``, ``area``.
    """
    fn = 'uniaxialTestFeatures'
    if filename is not None:
        _loadSpheresText(filename, **kw)
    n = _index(areaSections, 'areaSections', fn)
    if n < 1:
        raise ValueError('%s: areaSections must be positive (got %d).' % (fn, n))
    with _O.hold():
        lo, hi = aabbExtrema()
        if not math.isfinite(lo[0]):
            raise ValueError('%s: there are no spheres.' % fn)
        dim = hi - lo
        axis = _index(axis, 'axis', fn)
        if axis < 0:
            axis = max(range(3), key=lambda k: dim[k])
        axis = _axis(axis, fn)
        area = min(approxSectionArea(lo[axis] + (k + .5) * dim[axis] / n, axis) for k in range(n))
        negIds, posIds = negPosExtremeIds(axis, distFactor)
    return {'negIds': negIds, 'posIds': posIds, 'axis': axis, 'area': area}


# ----------------------------------------------------------------------------------------------------------------
# performance tracking
# ----------------------------------------------------------------------------------------------------------------
class _PerformanceTracker(threading.Thread):
    """The thread of :func:`trackPerfomance`: every *updateTime* seconds, a sample (real time [s], O.iter, steps per
    second since the previous sample, number of interactions, :func:`vmData` [kB]) goes to ``samples``, and the
    matplotlib figure ``figure`` (steps per second and memory against real time; not shown, e.g. ``savefig`` it) is
    drawn again. ``stop()`` ends it."""

    def __init__(self, updateTime):
        threading.Thread.__init__(self, name='trackPerfomance', daemon=True)
        self.updateTime, self.samples, self.figure = updateTime, [], None
        self._halt = threading.Event()

    def stop(self):
        self._halt.set()

    def sample(self):
        import time
        t, it = time.time(), _O.iter
        prev = self.samples[-1] if self.samples else None
        speed = (it - prev[1]) / (t - prev[0]) if prev and t > prev[0] else 0.
        self.samples.append((t, it, speed, len(_O.interactions), vmData()))

    def redraw(self):
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure
        except ImportError:
            return
        if self.figure is None:
            # not pyplot: this thread is not the one of a GUI
            self.figure = Figure()
            FigureCanvasAgg(self.figure)
            self.figure.add_subplot(211)
            self.figure.add_subplot(212)
        t0 = self.samples[0][0]
        axes = self.figure.axes
        for ax, col, label in ((axes[0], 2, 'steps per second'), (axes[1], 4, 'VmData [kB]')):
            ax.clear()
            ax.plot([s[0] - t0 for s in self.samples], [s[col] for s in self.samples])
            ax.set_ylabel(label)
        axes[1].set_xlabel('real time [s]')
        self.figure.canvas.draw()

    def run(self):
        while not self._halt.is_set():
            self.sample()
            self.redraw()
            self._halt.wait(self.updateTime)


def trackPerfomance(updateTime=5):
    """Track perfomance of a simulation. (Experimental) Will create new thread to produce some plots. Useful for track
    perfomance of long run simulations (in bath mode for example). Returns the thread (its ``samples``, its
    ``figure``, ``stop()``)."""
    updateTime = _finite(updateTime, 'updateTime', 'trackPerfomance')
    if updateTime <= 0:
        raise ValueError('trackPerfomance: updateTime must be positive (got %r).' % updateTime)
    t = _PerformanceTracker(updateTime)
    t.start()
    return t


# ----------------------------------------------------------------------------------------------------------------
# functions whose feature does not exist in this version yet
# ----------------------------------------------------------------------------------------------------------------
def _missing(name, feature):
    def missing(*args, **kw):
        raise NotImplementedError('utils.%s needs %s, which is not available in this version yet.' % (name, feature))
    missing.__name__ = missing.__qualname__ = name
    missing.__doc__ = 'Not available in this version yet: needs %s.' % feature
    return missing


_PERIODIC = 'the dynamic stress (velocity fluctuations) of the periodic cell'
_POLYHEDRA = 'polyhedra (Polyhedra)'
_TETRA = 'tetrahedral bodies (Tetra)'
_LEVELSET = 'level-set bodies (LevelSet)'
_2D = '2D simulations (discs)'
_PROFILES = 'depth profiles (the fluid coupling)'
_VIDEO = 'video encoding (snapshots and an encoder)'
getDynamicStress = _missing('getDynamicStress', _PERIODIC)
getTotalDynamicStress = _missing('getTotalDynamicStress', _PERIODIC)
distIniClump = _missing('distIniClump', _LEVELSET)
polyhedron = _missing('polyhedron', _POLYHEDRA)
tetraPoly = _missing('tetraPoly', _POLYHEDRA)
tetra = _missing('tetra', _TETRA)
TetrahedronWithLocalAxesPrincipal = _missing('TetrahedronWithLocalAxesPrincipal', _TETRA)
levelSetBody = _missing('levelSetBody', _LEVELSET)
lsSimpleShape = _missing('lsSimpleShape', _LEVELSET)
nGP = _missing('nGP', _LEVELSET)
phiIniCppPy = _missing('phiIniCppPy', _LEVELSET)
phiIniPy = _missing('phiIniPy', _LEVELSET)
distApproxRose = _missing('distApproxRose', _LEVELSET)
distApproxSE = _missing('distApproxSE', _LEVELSET)
distIniSE = _missing('distIniSE', _LEVELSET)
initMPI = _missing('initMPI', 'MPI (the fluid coupling)')
getCapillaryStress = _missing('getCapillaryStress', 'capillary physics (CapillaryPhys)')
voidratio2D = _missing('voidratio2D', _2D)
getSpheresVolume2D = _missing('getSpheresVolume2D', _2D)
getDepthProfiles = _missing('getDepthProfiles', _PROFILES)
getDepthProfiles_center = _missing('getDepthProfiles_center', _PROFILES)
getStressProfile = _missing('getStressProfile', _PROFILES)
getStressProfile_contact = _missing('getStressProfile_contact', _PROFILES)
spiralProject = _missing('spiralProject', 'a definition of its result (the reference gives only its signature)')
makeVideo = _missing('makeVideo', _VIDEO)
encodeVideoFromFrames = _missing('encodeVideoFromFrames', _VIDEO)


def getViscoelasticFromSpheresInteraction(*args, **kw):
    r"""Attention! The function is deprecated! Compute viscoelastic interaction parameters from analytical solution of a
    pair spheres collision problem:

    $$k_n=\frac{m}{t_c^2}\left(\pi^2+(\ln e_n)^2\right)$$
    $$c_n=-\frac{2m}{t_c}\ln e_n$$
    $$k_t=\frac{2}{7}\frac{m}{t_c^2}\left(\pi^2+(\ln e_t)^2\right)$$
    $$c_t=-\frac{2}{7}\frac{m}{t_c}\ln e_t$$

    where $k_n$, $c_n$ are normal elastic and viscous coefficients and $k_t$, $c_t$ shear elastic and viscous
    coefficients. For details see [Pournin2001]_.

    Called as documented, ``getViscoelasticFromSpheresInteraction(tc, en, es)``, it gives the coefficients per unit mass
    (m=1, the signature has no mass); the mass is the keyword ``m`` (or the first of four positional arguments, in the
    order of the documented parameters: ``m, tc, en, es``).

    :param float m: sphere mass $m$
    :param float tc: collision time $t_c$
    :param float en: normal restitution coefficient $e_n$
    :param float es: tangential restitution coefficient $e_s$
    :return: dictionary with keys ``kn`` (the value of $k_n$), ``cn`` ($c_n$), ``kt`` ($k_t$), ``ct`` ($c_t$).

    (The formulas are the documentation's, $c_t$ included; :yref:`Ip2_ViscElMat_ViscElMat_ViscElPhys` uses
    $c_t=-\frac{4}{7}\frac{m}{t_c}\ln e_t$, the value that restores $e_t$ of the tangential velocity: doc/laws-viscel.md.)
    """
    names = ('m', 'tc', 'en', 'es') if len(args) == 4 else ('tc', 'en', 'es')
    if len(args) > 4:
        raise TypeError('getViscoelasticFromSpheresInteraction takes tc, en, es (and m), not %d arguments' % len(args))
    vals = dict(zip(names, args))
    for k, v in kw.items():
        if k not in ('m', 'tc', 'en', 'es'):
            raise TypeError("getViscoelasticFromSpheresInteraction got an unexpected keyword argument '%s'" % k)
        if k in vals:
            raise TypeError("getViscoelasticFromSpheresInteraction got multiple values for argument '%s'" % k)
        vals[k] = v
    vals.setdefault('m', 1.)
    missing = [k for k in ('tc', 'en', 'es') if k not in vals]
    if missing:
        raise TypeError('getViscoelasticFromSpheresInteraction: missing argument(s) %s' % ', '.join(missing))
    m, tc, en, es = (float(vals[k]) for k in ('m', 'tc', 'en', 'es'))
    warnings.warn('utils.getViscoelasticFromSpheresInteraction is deprecated (set ViscElMat.tc, en and et instead)', DeprecationWarning, stacklevel=2)
    if not tc > 0:
        raise ValueError('getViscoelasticFromSpheresInteraction: the collision time tc must be > 0, not %r' % tc)
    if not m > 0:
        raise ValueError('getViscoelasticFromSpheresInteraction: the mass m must be > 0, not %r' % m)
    for k, e in (('en', en), ('es', es)):
        if not 0 < e <= 1:
            raise ValueError('getViscoelasticFromSpheresInteraction: the restitution coefficient %s must be in (0, 1], not %r' % (k, e))
    ln, ls = math.log(en), math.log(es)
    return {'kn': m / tc ** 2 * (math.pi ** 2 + ln ** 2), 'cn': -2. * m / tc * ln,
            'kt': 2. / 7. * m / tc ** 2 * (math.pi ** 2 + ls ** 2), 'ct': -2. / 7. * m / tc * ls}


# the reference documents these under yade._utils (the C++ module): there too, for `from yade._utils import ...`
_CXX_MODULE_NAMES = ('PWaveTimeStep', 'RayleighWaveTimeStep', 'TetrahedronCentralInertiaTensor',
                     'TetrahedronInertiaTensor', 'TetrahedronSignedVolume', 'TetrahedronVolume',
                     'TetrahedronWithLocalAxesPrincipal', 'aabbExtrema', 'angularMomentum', 'approxSectionArea',
                     'bodyNumInteractionsHistogram', 'bodyStressTensors', 'calm', 'cart2spher',
                     'coordsAndDisplacements', 'createInteraction', 'distApproxRose', 'distApproxSE', 'distIniClump',
                     'distIniSE', 'fabricTensor', 'flipCell', 'forcesOnCoordPlane', 'forcesOnPlane',
                     'getBodyIdsContacts', 'getCapillaryStress', 'getDepthProfiles', 'getDepthProfiles_center',
                     'getDynamicStress', 'getSpheresMass', 'getSpheresVolume', 'getSpheresVolume2D', 'getStress',
                     'getStressAndTangent', 'getStressProfile', 'getStressProfile_contact', 'getTotalDynamicStress',
                     'getViscoelasticFromSpheresInteraction', 'growParticle', 'growParticles', 'highlightNone',
                     'initMPI', 'inscribedCircleCenter', 'insideClump', 'interactionAnglesHistogram', 'intrsOfEachBody',
                     'kineticEnergy', 'lsSimpleShape', 'maxOverlapRatio', 'momentum', 'nGP', 'negPosExtremeIds',
                     'normalShearStressTensors', 'numIntrsOfEachBody', 'phiIniCppPy', 'pointInsidePolygon', 'porosity',
                     'ptInAABB', 'scalarOnColorScale', 'setBodyAngularVelocity', 'setBodyColor', 'setBodyOrientation',
                     'setBodyPosition', 'setBodyVelocity', 'setContactFriction', 'setNewVerticesOfFacet', 'setRefSe3',
                     'shiftBodies', 'spher2cart', 'spiralProject', 'stressTensorOfPeriodicCell', 'sumFacetNormalForces',
                     'sumForces', 'sumTorques', 'totalForceInVolume', 'unbalancedForce', 'voidratio2D', 'voxelPorosity',
                     'wireAll', 'wireNoSpheres', 'wireNone')
for _name in _CXX_MODULE_NAMES:
    if not hasattr(_cxx, _name):
        setattr(_cxx, _name, globals()[_name])
del _name


def __getattr__(name):
    """``yade.utils.defaultEngines`` (the documentation assigns ``O.engines=yade.utils.defaultEngines``): a new list of
    the default engines at each use, as a new scene has them."""
    if name == 'defaultEngines':
        from yade._namespace import makeDefaultEngines
        return makeDefaultEngines()
    raise AttributeError("module 'yade.utils' has no attribute '%s'" % name)
