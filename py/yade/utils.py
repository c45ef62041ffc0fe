"""Heap of functions that don't (yet) fit anywhere else: body construction, time steps, helpers."""
import math
import random
import warnings

from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import Aabb, Body, Box, ElastMat, Facet, FrictMat, Material, Sphere, Wall

from yade import O as _O

from yade.tables import TableParamReader

from yade._utils import (PWaveTimeStep, calm, createInteraction, getSpheresMass, getSpheresVolume, kineticEnergy, momentum,
                         scalarOnColorScale, unbalancedForce)

__all__ = ['sphere', 'facet', 'wall', 'box', 'defaultMaterial', 'randomColor', 'PWaveTimeStep', 'SpherePWaveTimeStep',
           'NormalRestitution2DampingRate', 'typedEngine', 'aabbExtrema', 'aabbDim', 'aabbWalls', 'inscribedCircleCenter',
           'unbalancedForce', 'kineticEnergy', 'avgNumInteractions', 'createInteraction', 'getSpheresVolume', 'getSpheresMass',
           'momentum', 'calm', 'scalarOnColorScale', 'facetBox', 'runningInBatch', 'waitIfBatch', 'readParamsFromTable',
           'TableParamReader', 'saveVars', 'loadVars']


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


def typedEngine(name):
    """Return first engine from current O.engines, identified by its type (as string)."""
    for e in _O.engines:
        if e.__class__.__name__ == name:
            return e
    return None


def aabbExtrema(cutoff=0.0, centers=False):
    """Return coordinates of box enclosing all spherical bodies.

    :param bool centers: do not take sphere radii in account, only their centroids
    :param float∈〈0…1〉 cutoff: relative dimension by which the box will be cut away at its boundaries.
    """
    if cutoff < 0 or cutoff > 1:
        raise ValueError('cutoff must be in 0…1.')
    inf = float('inf')
    lo, hi = Vector3(inf, inf, inf), Vector3(-inf, -inf, -inf)
    for b in _O.bodies:
        if not isinstance(b.shape, Sphere):
            continue
        r = 0 if centers else b.shape.radius
        for i in range(3):
            lo[i] = min(lo[i], b.state.pos[i] - r)
            hi[i] = max(hi[i], b.state.pos[i] + r)
    dim = hi - lo
    return [lo + cutoff * dim, hi - cutoff * dim]


def aabbDim(cutoff=0., centers=False):
    """Return dimensions of the axis-aligned box containing all spheres (see :func:`aabbExtrema`)."""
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


def avgNumInteractions(cutoff=0., skipFree=False, considerClumps=False):
    r"""Return average numer of interactions per particle, also known as *coordination number* $Z$. This number is
    defined as $Z=2C/N$, where $C$ is number of contacts and $N$ is number of particles. With *skipFree*, particles not
    contributing to stable state of the packing are skipped, following equation (8) given in [Thornton2000]_:
    $Z_m=\frac{2C-N_1}{N-N_0-N_1}$

    :param cutoff: cut some relative part of the sample's bounding box away.
    :param skipFree: see above.
    :param considerClumps: also consider clumps if True (clumps are counted as one particle).
    """
    if cutoff == 0 and not skipFree and not considerClumps:
        n = len([b for b in _O.bodies])
        return 2 * _O.interactions.countReal() * 1. / n if n else 0.
    lo, hi = aabbExtrema(cutoff)

    def inside(p):
        return all(lo[i] <= p[i] <= hi[i] for i in range(3))
    nums = {}
    for b in _O.bodies:
        if not b.dynamic or (not considerClumps and b.isClump) or (considerClumps and b.isClumpMember):
            continue
        if not inside(b.state.pos):
            continue
        nums[b.id] = 0
    key = (lambda i: _O.bodies[i].clumpId if considerClumps and _O.bodies[i].isClumpMember else i)
    C = 0
    for i in _O.interactions:
        a, b = key(i.id1), key(i.id2)
        if a in nums:
            nums[a] += 1
        if b in nums:
            nums[b] += 1
        if a in nums or b in nums:
            C += 1
    N = len(nums)
    if not skipFree:
        return 2. * C / N if N else 0.
    N0 = len([k for k, v in nums.items() if v == 0])
    N1 = len([k for k, v in nums.items() if v == 1])
    return (2. * C - N1) / (N - N0 - N1) if N - N0 - N1 else 0.


def facetBox(*args, **kw):
    """Same as :func:`yade.geom.facetBox` (the name the tutorial prose uses)."""
    from yade import geom
    return geom.facetBox(*args, **kw)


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
