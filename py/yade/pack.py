"""Creating packings and filling volumes defined by boundary representation or constructive solid geometry.

This module holds :class:`SpherePack` (geometry-only sets of spheres: random loose clouds, file I/O, transfer to the
simulation), the volume *predicates* (:class:`inAlignedBox`, :class:`inSphere`, :class:`inCylinder`, ... with their
boolean combinations ``&``, ``|``, ``-``, ``^``) and the regular packing generators :func:`regularOrtho` and
:func:`regularHexa`, plus :func:`filterSpherePack`. Everything is pure Python (numpy is used for batch work); the
original kept ``SpherePack`` in ``yade._packSpheres`` and the predicates in ``yade._packPredicates``: both names are
registered as aliases of this module.

Choices made where the documentation leaves things open
-------------------------------------------------------

* ``makeCloud`` places spheres by random sequential insertion: each sphere gets random positions until one does not
  overlap any sphere already in the packing; a sphere is given up after ``SpherePack.maxTry`` = **1000** failed
  attempts (the documentation only says "a fixed number of tries"). Overlap tests use a uniform spatial grid with
  cells of at least the largest diameter, so a cloud costs O(N) and 10,000 spheres take a few seconds.
* Spheres of a non-periodic cloud lie entirely inside the box (centres in ``[min+r, max-r]``); in a periodic cloud the
  centres fill ``[min, max)`` and spheres do not overlap across the periodic boundaries either (minimum image).
  A flat box (one zero extent) gives a 2D cloud in that plane; the flat direction is never periodic.
* ``makeCloud`` keeps spheres already in the packing (they are avoided, so two calls give a bimodal cloud) and returns
  the number of spheres created by this call.
* Sizes: (1) ``rMean``/``rRelFuzz`` without ``num``: radii uniform in ``rMean*(1±rRelFuzz)``, placed until one fails;
  with ``num`` the radii are the deterministic quantiles of that distribution (largest first), and placement stops at
  the first sphere that cannot be placed (fewer than ``num`` may result). (2) ``num`` and ``rRelFuzz`` with
  ``rMean<0``: ``rMean`` is computed from ``porosity`` with the documented formula (in 2D with the area:
  ``rMean=sqrt(A(1-ρ)/(π(1+z²/3)N))``); when the ``num`` spheres do not fit, the generation is restarted with
  ``1-ρ`` multiplied by 0.9 (i.e. a higher porosity). (3) ``psdSizes``/``psdCumm`` without ``num``: random sizes drawn
  from the piecewise linear PSD, as many as possible. (4) ``psdSizes``/``psdCumm`` with ``num``: deterministic
  quantiles (largest first), first scaled down so that the solid volume does not exceed ``V(1-porosity)``, then by
  a further factor 0.95 at every failed attempt until all ``num`` fit; the product is ``appliedPsdScaling``.
  ``psdCumm`` is normalised by its last value. With ``distributeMass=True`` the PSD is read as mass fractions; within
  each PSD segment the mass is taken as uniformly distributed over diameter, which is converted exactly to numbers.
  ``distributeMass`` has no effect on the ``rMean`` modes.
* **porosity**: the signature's default 0.65 is used (the text's "The default is ρ=0.5" contradicts it).
* ``hSize`` (periodic only; giving it implies ``periodic=True``) fills the parallelepiped whose base vectors are the
  columns of ``hSize``, with its origin at ``minCorner``; ``cellSize`` then holds the column norms and
  ``toSimulation`` uses the full matrix.
* ``seed>=0`` gives a reproducible cloud (Python's Mersenne twister seeded with it); ``seed<0`` seeds from the OS.
* ``aabb()`` returns two ``Vector3``; ``relDensity()`` divides by the cell volume for a periodic packing (by the
  aabb volume otherwise, as documented). ``psd()`` returns lists; ``cumm[0]`` is 0 and ``cumm[-1]`` is 1 (for a
  monodisperse packing all edges are equal and ``cumm`` is ``[0,...,0,1]``).
* ``save`` writes ``x y z r`` (plus a ``clumpId`` column when there are clumps) with 17 significant digits, after a
  ``##PERIODIC:: sx sy sz`` line for a periodic packing. ``load`` skips other lines starting with ``#``.
* ``makeClumpCloud`` places copies of the given clumps (chosen at random) without rotating them; a clump's
  reference point is its spheres' mean centre. One-sphere clumps become standalone spheres. In a periodic cloud the
  reference points are in the cell and a clump's spheres stay together (they may reach out of the cell).
* Predicates are called as ``pred(point, pad=0)``; ``A - B`` tests ``B`` with the padding negated (the point must be
  at least ``pad`` away from ``B``). ``inEllipsoid`` and ``inHyperboloid`` pad approximately (by shrinking the
  semi-axes / radii). ``regularOrtho``/``regularHexa`` accept spheres that touch the predicate boundary within a
  relative tolerance of 1e-9 (so a box of exactly 10 diameters holds 10 spheres despite rounding); ``regularHexa``
  builds a hexagonal close packing (ABAB layers along z) starting at ``min+radius``.
* ``filterSpherePack`` does not modify the given packing: the spheres are shifted so that the packing's centre
  matches the predicate's (when the predicate is bounded), and a warning is issued when the predicate is larger
  than the packing.
"""
import math
import random
import sys
import types
import warnings

from yade.minieigenHP import Matrix3, Quaternion, Vector3

__all__ = ['SpherePack', 'SpherePack_toSimulation', 'Predicate', 'PredicateBoolean', 'PredicateUnion', 'PredicateIntersection',
           'PredicateDifference', 'PredicateSymmetricDifference', 'inAlignedBox', 'inSphere', 'inCylinder', 'inEllipsoid',
           'inHyperboloid', 'inParallelepiped', 'notInNotch', 'inSpace', 'inHalfSpace', 'inConvexPolyhedron', 'regularOrtho', 'regularHexa',
           'filterSpherePack', 'SpherePackIterator', 'revolutionSurfaceMeridians', 'randomDensePack', 'randomPeriPack']

_inf = float('inf')


def _vec(v):
    return Vector3(float(v[0]), float(v[1]), float(v[2]))


def _isZeroMatrix(m):
    return all(m[i, j] == 0 for i in range(3) for j in range(3))


def _O():
    from yade import O
    return O


# ------------------------------------------------------------------------------------------------------------------
# spatial grids for the cloud generation
# ------------------------------------------------------------------------------------------------------------------
class _GridBox:
    """Uniform grid over an axis-aligned box, periodic (minimum image) or not along each axis."""

    def __init__(self, lo, size, peri, h):
        self.lo = [float(lo[k]) for k in range(3)]
        self.L = [float(size[k]) for k in range(3)]
        self.peri = [bool(peri[k]) and size[k] > 0 for k in range(3)]
        h = max(h, 1e-300)
        self.n = [max(1, int(self.L[k] / h)) if self.L[k] > 0 else 1 for k in range(3)]
        # cap the number of cells (a huge box with tiny spheres): the grid stays correct with bigger cells
        while self.n[0] * self.n[1] * self.n[2] > 4000000:
            self.n = [max(1, m // 2) for m in self.n]
        self.w = [self.L[k] / self.n[k] if self.L[k] > 0 else 1.0 for k in range(3)]
        self.half = [self.L[k] / 2. if self.peri[k] else _inf for k in range(3)]
        self.nbr = []
        for k in range(3):
            n = self.n[k]
            if self.peri[k]:
                self.nbr.append([sorted(set((c + d) % n for d in (-1, 0, 1))) for c in range(n)])
            else:
                self.nbr.append([[c + d for d in (-1, 0, 1) if 0 <= c + d < n] for c in range(n)])
        self.cells = {}

    def _wrap(self, x, k):
        if self.peri[k]:
            return self.lo[k] + (x - self.lo[k]) % self.L[k]
        return x

    def _index(self, x, k):
        i = int((x - self.lo[k]) / self.w[k])
        n = self.n[k]
        if self.peri[k]:
            return i % n
        return 0 if i < 0 else (n - 1 if i >= n else i)

    def insert(self, x, y, z, r, tag):
        x, y, z = self._wrap(x, 0), self._wrap(y, 1), self._wrap(z, 2)
        key = (self._index(x, 0) * self.n[1] + self._index(y, 1)) * self.n[2] + self._index(z, 2)
        self.cells.setdefault(key, []).append((x, y, z, r, tag))

    def remove(self, tag):
        for lst in self.cells.values():
            lst[:] = [q for q in lst if q[4] != tag]

    def fits(self, x, y, z, r):
        """No overlap with any stored sphere; (x,y,z) must already be inside the box (wrapped)."""
        lo, w, n = self.lo, self.w, self.n
        ix = int((x - lo[0]) / w[0])
        iy = int((y - lo[1]) / w[1])
        iz = int((z - lo[2]) / w[2])
        ix = 0 if ix < 0 else (n[0] - 1 if ix >= n[0] else ix)
        iy = 0 if iy < 0 else (n[1] - 1 if iy >= n[1] else iy)
        iz = 0 if iz < 0 else (n[2] - 1 if iz >= n[2] else iz)
        cells = self.cells
        ny, nz = n[1], n[2]
        hx, hy, hz = self.half
        Lx, Ly, Lz = self.L
        nbz = self.nbr[2][iz]
        for jx in self.nbr[0][ix]:
            bx = jx * ny
            for jy in self.nbr[1][iy]:
                bxy = (bx + jy) * nz
                for jz in nbz:
                    lst = cells.get(bxy + jz)
                    if lst is None:
                        continue
                    for (qx, qy, qz, qr, _t) in lst:
                        dx = x - qx
                        if dx > hx:
                            dx -= Lx
                        elif dx < -hx:
                            dx += Lx
                        dy = y - qy
                        if dy > hy:
                            dy -= Ly
                        elif dy < -hy:
                            dy += Ly
                        dz = z - qz
                        if dz > hz:
                            dz -= Lz
                        elif dz < -hz:
                            dz += Lz
                        rr = r + qr
                        if dx * dx + dy * dy + dz * dz < rr * rr:
                            return False
        return True


class _GridSkew:
    """Uniform grid in reduced coordinates of a periodic parallelepiped (base vectors = columns of H)."""

    def __init__(self, origin, H, h, flatAxis=-1):
        self.o = [float(origin[k]) for k in range(3)]
        self.H = [[float(H[i, j]) for j in range(3)] for i in range(3)]
        Hm = Matrix3(*[self.H[i][j] for i in range(3) for j in range(3)])
        Hi = Hm.inverse()
        self.Hi = [[float(Hi[i, j]) for j in range(3)] for i in range(3)]
        det = abs(Hm.determinant())
        cols = [Vector3(self.H[0][k], self.H[1][k], self.H[2][k]) for k in range(3)]
        # distances between opposite faces
        self.faceDist = [det / cols[(k + 1) % 3].cross(cols[(k + 2) % 3]).norm() for k in range(3)]
        h = max(h, 1e-300)
        self.n = [max(1, int(self.faceDist[k] / h)) for k in range(3)]
        while self.n[0] * self.n[1] * self.n[2] > 4000000:
            self.n = [max(1, m // 2) for m in self.n]
        self.nbr = [[sorted(set((c + d) % n for d in (-1, 0, 1))) for c in range(n)] for n in self.n]
        # along axes with a single cell, the images at +-1 period must be tested too
        self.shifts = [(0,) if self.n[k] >= 2 else (-1, 0, 1) for k in range(3)]
        self.cells = {}

    def reduced(self, x, y, z):
        d = (x - self.o[0], y - self.o[1], z - self.o[2])
        Hi = self.Hi
        return [(Hi[i][0] * d[0] + Hi[i][1] * d[1] + Hi[i][2] * d[2]) % 1.0 for i in range(3)]

    def cartesian(self, s):
        H = self.H
        return [self.o[i] + H[i][0] * s[0] + H[i][1] * s[1] + H[i][2] * s[2] for i in range(3)]

    def _key(self, s):
        return [min(self.n[k] - 1, int(s[k] * self.n[k])) for k in range(3)]

    def insert(self, x, y, z, r, tag):
        self.insertReduced(self.reduced(x, y, z), r, tag)

    def insertReduced(self, s, r, tag):
        i = self._key(s)
        self.cells.setdefault((i[0] * self.n[1] + i[1]) * self.n[2] + i[2], []).append((s[0], s[1], s[2], r, tag))

    def remove(self, tag):
        for lst in self.cells.values():
            lst[:] = [q for q in lst if q[4] != tag]

    def fitsReduced(self, s, r):
        i = self._key(s)
        H = self.H
        H0, H1, H2 = H
        ny, nz = self.n[1], self.n[2]
        shx, shy, shz = self.shifts
        for jx in self.nbr[0][i[0]]:
            for jy in self.nbr[1][i[1]]:
                for jz in self.nbr[2][i[2]]:
                    lst = self.cells.get((jx * ny + jy) * nz + jz)
                    if not lst:
                        continue
                    for (qx, qy, qz, qr, _t) in lst:
                        a = s[0] - qx
                        a -= round(a)
                        b = s[1] - qy
                        b -= round(b)
                        c = s[2] - qz
                        c -= round(c)
                        rr = (r + qr) ** 2
                        for ea in shx:
                            for eb in shy:
                                for ec in shz:
                                    u, v, t = a + ea, b + eb, c + ec
                                    dx = H0[0] * u + H0[1] * v + H0[2] * t
                                    dy = H1[0] * u + H1[1] * v + H1[2] * t
                                    dz = H2[0] * u + H2[1] * v + H2[2] * t
                                    if dx * dx + dy * dy + dz * dz < rr:
                                        return False
        return True


# ------------------------------------------------------------------------------------------------------------------
# particle size distributions
# ------------------------------------------------------------------------------------------------------------------
class _PSD:
    """Inverse cumulative distribution (by number) of diameters given by a piecewise linear PSD."""

    def __init__(self, sizes, cumm, distributeMass):
        sizes = [float(s) for s in sizes]
        cumm = [float(c) for c in cumm]
        if len(sizes) != len(cumm):
            raise ValueError('makeCloud: psdSizes and psdCumm must have the same length (%d != %d).' % (len(sizes), len(cumm)))
        if len(sizes) < 1:
            raise ValueError('makeCloud: empty PSD.')
        if any(s <= 0 for s in sizes):
            raise ValueError('makeCloud: psdSizes must be positive.')
        if any(sizes[i + 1] < sizes[i] for i in range(len(sizes) - 1)):
            raise ValueError('makeCloud: psdSizes must be non-decreasing.')
        if any(cumm[i + 1] < cumm[i] for i in range(len(cumm) - 1)) or cumm[0] < 0:
            raise ValueError('makeCloud: psdCumm must be non-negative and non-decreasing.')
        if cumm[-1] <= 0:
            raise ValueError('makeCloud: the last value of psdCumm must be positive.')
        cumm = [c / cumm[-1] for c in cumm]
        self.sizes = sizes
        self.mass = distributeMass
        # segments: (weight, d0, d1); the initial cumm[0] is a point mass at sizes[0]
        segs = []
        if cumm[0] > 0:
            segs.append((cumm[0], sizes[0], sizes[0]))
        for i in range(len(sizes) - 1):
            dm = cumm[i + 1] - cumm[i]
            if dm > 0:
                segs.append((dm, sizes[i], sizes[i + 1]))
        if distributeMass:
            conv = []
            for (dm, d0, d1) in segs:
                if d1 > d0:  # mass uniform in diameter: number density ~ d^-3
                    w = dm / (d1 - d0) * 0.5 * (1. / d0 ** 2 - 1. / d1 ** 2)
                else:
                    w = dm / d0 ** 3
                conv.append((w, d0, d1))
            tot = sum(c[0] for c in conv)
            segs = [(w / tot, d0, d1) for (w, d0, d1) in conv]
        self.segs = segs
        acc, self.bounds = 0., []
        for s in segs:
            acc += s[0]
            self.bounds.append(acc)
        self.dMax = max(s[2] for s in segs)

    def diameter(self, u):
        """Diameter for a cumulative number fraction u in [0,1]."""
        prev = 0.
        for (w, d0, d1), b in zip(self.segs, self.bounds):
            if u <= b or b == self.bounds[-1]:
                t = 0. if w <= 0 else min(1., max(0., (u - prev) / w))
                if d1 == d0:
                    return d0
                if self.mass:
                    inv = 1. / d0 ** 2 - t * (1. / d0 ** 2 - 1. / d1 ** 2)
                    return 1. / math.sqrt(inv)
                return d0 + t * (d1 - d0)
            prev = b
        return self.segs[-1][2]


# ------------------------------------------------------------------------------------------------------------------
# SpherePack
# ------------------------------------------------------------------------------------------------------------------
class SpherePackIterator(object):
    """Iterator over a :class:`SpherePack`: each item is ``(center, radius)`` (documentation: yade._packSpheres)."""

    def __init__(self, sp):
        if isinstance(sp, SpherePackIterator):  # (the documented constructor takes another iterator)
            self._sp, self._i = sp._sp, sp._i
        else:
            self._sp, self._i = sp, 0

    def __iter__(self):
        return self

    def __next__(self):
        if self._i >= len(self._sp):
            raise StopIteration
        item = self._sp[self._i]
        self._i += 1
        return item

    next = __next__


class SpherePack(object):
    """Set of spheres represented as centers and radii. This class is returned by :func:`pack.randomDensePack`,
    :func:`pack.randomPeriPack` and others. The object supports iteration over spheres, as in

        >>> sp=SpherePack()
        >>> for center,radius in sp: print(center,radius)
        >>> for sphere in sp: print(sphere[0],sphere[1])   ## same, but without unpacking the tuple automatically
        >>> for i in range(0,len(sp)): print(sp[i][0], sp[i][1])   ## same, but accessing spheres by index

    Construct from list of ``[(c1,r1),(c2,r2),…]``. To convert two same-length lists of ``centers`` and ``radii``,
    construct with ``zip(centers,radii)``.
    """
    maxTry = 1000
    """Number of failed random insertion attempts after which makeCloud gives a sphere up."""

    def __init__(self, list=None):
        self._c = []   # [x,y,z] lists
        self._r = []   # radii
        self._id = []  # clump ids (-1 = standalone)
        self._cell = Vector3(0, 0, 0)
        self._hSize = None  # Matrix3 of a non-rectangular periodic cell
        self.appliedPsdScaling = 1.0
        """A factor between 0 and 1, uniformly applied on all sizes of the PSD."""
        if list is not None:
            self.fromList(list)

    # --- container protocol
    def __len__(self):
        return len(self._r)

    def __getitem__(self, i):
        n = len(self._r)
        if not isinstance(i, int):
            raise TypeError('SpherePack indices must be integers.')
        if i < 0:
            i += n
        if i < 0 or i >= n:
            raise IndexError('SpherePack index out of range.')
        return (Vector3(*self._c[i]), self._r[i])

    def __iter__(self):
        return SpherePackIterator(self)

    def __repr__(self):
        return '<SpherePack: %d spheres%s>' % (len(self), ', periodic %s' % (self.cellSize,) if self.isPeriodic else '')

    # --- properties
    @property
    def cellSize(self):
        """Size of periodic cell; is Vector3(0,0,0) if not periodic. (Change this property only if you know what
        you're doing)."""
        return Vector3(self._cell)

    @cellSize.setter
    def cellSize(self, v):
        self._cell = _vec(v)
        self._hSize = None

    @property
    def isPeriodic(self):
        """was the packing generated in periodic boundaries?"""
        return self._cell != Vector3(0, 0, 0)

    def _cellMatrix(self):
        if self._hSize is not None:
            return Matrix3(self._hSize)
        s = self._cell
        return Matrix3(s[0], 0, 0, 0, s[1], 0, 0, 0, s[2])

    # --- building
    def add(self, center, radius, clumpId=-1):
        """Add single sphere to packing, given center as 3-tuple and radius."""
        self._c.append([float(center[0]), float(center[1]), float(center[2])])
        self._r.append(float(radius))
        self._id.append(int(clumpId))

    def clear(self):
        """Remove all spheres (keeps the periodic cell)."""
        self._c, self._r, self._id = [], [], []

    def fromList(self, *args):
        """fromList(list): make packing from given list [((cx,cy,cz),r),…], same format as for constructor.
        fromList(centers, radii): the same from two same-length sequences. Discards current data."""
        if len(args) == 2:
            centers, radii = list(args[0]), list(args[1])
            if len(centers) != len(radii):
                raise ValueError('fromList: centers and radii must have the same length.')
            items = zip(centers, radii)
        elif len(args) == 1:
            items = args[0]
        else:
            raise TypeError('fromList takes a list, or centers and radii.')
        self.clear()
        for it in items:
            if len(it) == 3:
                self.add(it[0], it[1], it[2])
            else:
                self.add(it[0], it[1])

    def toList(self):
        """Return packing data as python list [(center,radius),…]."""
        return list(self)

    def fromSimulation(self):
        """Make packing corresponding to the current simulation (its spherical particles). Discards current data."""
        from yade.wrapper import Sphere
        O = _O()
        self.clear()
        self._hSize = None
        self._cell = Vector3(0, 0, 0)
        for b in O.bodies:
            if b is None or not isinstance(b.shape, Sphere):
                continue
            self.add(b.state.pos, b.shape.radius, b.clumpId if b.isClumpMember else -1)
        if O.periodic:
            self._cell = Vector3(O.cell.size)
            hs = O.cell.hSize
            if any(hs[i, j] != 0 for i in range(3) for j in range(3) if i != j):
                self._hSize = Matrix3(hs)

    # --- clumps
    def hasClumps(self):
        """Whether this object contains clumps."""
        return any(i >= 0 for i in self._id)

    def getClumps(self):
        """Return lists of sphere ids sorted by clumps they belong to. The return value is
        (standalones,[clump1,clump2,...]), where each item is list of id's of spheres."""
        standalone, clumps = [], {}
        for i, cid in enumerate(self._id):
            if cid < 0:
                standalone.append(i)
            else:
                clumps.setdefault(cid, []).append(i)
        return (standalone, [clumps[k] for k in sorted(clumps)])

    # --- geometry
    def aabb(self):
        """Get axis-aligned bounding box coordinates, as 2 3-tuples (Vector3)."""
        if not self._r:
            return (Vector3(_inf, _inf, _inf), Vector3(-_inf, -_inf, -_inf))
        mn = [min(c[k] - r for c, r in zip(self._c, self._r)) for k in range(3)]
        mx = [max(c[k] + r for c, r in zip(self._c, self._r)) for k in range(3)]
        return (Vector3(*mn), Vector3(*mx))

    def center(self):
        """Return coordinates of the bounding box center."""
        mn, mx = self.aabb()
        return .5 * (mn + mx)

    def dim(self):
        """Return dimensions of the packing in terms of aabb(), as a 3-tuple."""
        mn, mx = self.aabb()
        return mx - mn

    def relDensity(self):
        """Relative packing density, measured as sum of spheres' volumes / aabb volume (cell volume for a periodic
        packing). (Sphere overlaps are ignored.)"""
        vs = sum(4. / 3. * math.pi * r ** 3 for r in self._r)
        if self.isPeriodic:
            V = abs(self._cellMatrix().determinant())
        else:
            d = self.dim()
            V = d[0] * d[1] * d[2]
        return vs / V if V > 0 else float('nan')

    def psd(self, bins=50, mass=True):
        """Return particle size distribution of the packing.

        :param int bins: number of bins between minimum and maximum diameter
        :param mass: Compute relative mass rather than relative particle count for each bin. Corresponds to
            distributeMass parameter for makeCloud.
        :returns: tuple of (cumm,edges), where cumm are cummulative fractions for respective diameters and edges
            are those diameter values. Dimension of both arrays is equal to bins+1.
        """
        import numpy
        bins = int(bins)
        if bins < 1:
            raise ValueError('psd: bins must be positive.')
        if not self._r:
            return ([0.] * (bins + 1), [0.] * (bins + 1))
        d = 2 * numpy.array(self._r)
        w = d ** 3 if mass else numpy.ones_like(d)
        lo, hi = float(d.min()), float(d.max())
        if lo == hi:
            return ([0.] * bins + [1.], [lo] * (bins + 1))
        edges = numpy.linspace(lo, hi, bins + 1)
        h, _ = numpy.histogram(d, bins=edges, weights=w)
        cumm = numpy.concatenate([[0.], numpy.cumsum(h)]) / w.sum()
        cumm[-1] = 1.
        return ([float(c) for c in cumm], [float(e) for e in edges])

    def translate(self, shift):
        """Translate all spheres by given vector."""
        s = [float(shift[0]), float(shift[1]), float(shift[2])]
        for c in self._c:
            c[0] += s[0]
            c[1] += s[1]
            c[2] += s[2]

    def rotate(self, axis, angle):
        """Rotate all spheres around packing center (in terms of aabb()), given axis and angle of the rotation."""
        if self.isPeriodic:
            warnings.warn('rotating a periodic SpherePack: the periodicity is not rotated.', stacklevel=2)
        R = Quaternion(_vec(axis).normalized(), float(angle)).toRotationMatrix()
        ctr = self.center()
        for c in self._c:
            p = ctr + R * (Vector3(*c) - ctr)
            c[0], c[1], c[2] = p[0], p[1], p[2]

    def scale(self, factor):
        """Scale the packing around its center (in terms of aabb()) by given factor (may be negative)."""
        factor = float(factor)
        ctr = self.center()
        for c in self._c:
            for k in range(3):
                c[k] = ctr[k] + factor * (c[k] - ctr[k])
        self._r = [abs(factor) * r for r in self._r]
        if self.isPeriodic:
            self._cell = abs(factor) * self._cell
            if self._hSize is not None:
                self._hSize = abs(factor) * self._hSize

    def cellRepeat(self, count):
        """Repeat the packing given number of times in each dimension. Periodicity is retained, cellSize changes.
        Raises exception for non-periodic packing."""
        if not self.isPeriodic:
            raise RuntimeError('cellRepeat: the packing is not periodic.')
        n = [int(count[0]), int(count[1]), int(count[2])]
        if min(n) < 1:
            raise ValueError('cellRepeat: counts must be >= 1.')
        H = self._cellMatrix()
        cols = [H.col(k) for k in range(3)]
        c0, r0, id0 = list(self._c), list(self._r), list(self._id)
        maxId = max([i for i in id0] + [-1]) + 1
        self.clear()
        rep = 0
        for i in range(n[0]):
            for j in range(n[1]):
                for k in range(n[2]):
                    sh = i * cols[0] + j * cols[1] + k * cols[2]
                    for c, r, cid in zip(c0, r0, id0):
                        self.add((c[0] + sh[0], c[1] + sh[1], c[2] + sh[2]), r, cid + rep * maxId if cid >= 0 else -1)
                    rep += 1
        if self._hSize is not None:
            self._hSize = Matrix3(*[H[a, b] * n[b] for a in range(3) for b in range(3)])
        self._cell = Vector3(self._cell[0] * n[0], self._cell[1] * n[1], self._cell[2] * n[2])

    def cellFill(self, size):
        """Repeat the packing (if periodic) so that the results has dim() >= given size. The packing retains
        periodicity, but changes cellSize. Raises exception for non-periodic packing."""
        if not self.isPeriodic:
            raise RuntimeError('cellFill: the packing is not periodic.')
        cs = self._cell
        self.cellRepeat([max(1, int(math.ceil(float(size[k]) / cs[k]))) if cs[k] > 0 else 1 for k in range(3)])

    # --- file I/O
    def save(self, fileName):
        """Save packing to external text file (will be overwritten)."""
        clumps = self.hasClumps()
        with open(fileName, 'w') as f:
            if self.isPeriodic:
                f.write('##PERIODIC:: %s %s %s\n' % tuple('%.17g' % self._cell[k] for k in range(3)))
            for c, r, cid in zip(self._c, self._r, self._id):
                line = '%.17g %.17g %.17g %.17g' % (c[0], c[1], c[2], r)
                if clumps:
                    line += ' %d' % cid
                f.write(line + '\n')

    def load(self, fileName):
        """Load packing from external text file (current data will be discarded)."""
        with open(fileName) as f:
            lines = f.readlines()
        self.clear()
        self._cell = Vector3(0, 0, 0)
        self._hSize = None
        for n, line in enumerate(lines):
            s = line.strip()
            if not s:
                continue
            if s.startswith('##PERIODIC::'):
                v = s[len('##PERIODIC::'):].split()
                if len(v) != 3:
                    raise ValueError('%s:%d: ##PERIODIC:: needs 3 numbers.' % (fileName, n + 1))
                self._cell = Vector3(float(v[0]), float(v[1]), float(v[2]))
                continue
            if s.startswith('#'):
                continue
            v = s.split()
            if len(v) not in (4, 5):
                raise ValueError('%s:%d: expected 4 or 5 columns (x y z r [clumpId]), got %d.' % (fileName, n + 1, len(v)))
            self.add((float(v[0]), float(v[1]), float(v[2])), float(v[3]), int(float(v[4])) if len(v) == 5 else -1)

    # --- random clouds
    def _setupRegion(self, minCorner, maxCorner, periodic, hSize):
        """Return a dict describing the generation region."""
        mn, mx = _vec(minCorner), _vec(maxCorner)
        hSize = Matrix3(hSize)
        if not _isZeroMatrix(hSize):
            if abs(hSize.determinant()) <= 0:
                raise ValueError('makeCloud: hSize must be a regular matrix.')
            H = hSize
            cols = [H.col(k) for k in range(3)]
            diagonal = all(H[i, j] == 0 for i in range(3) for j in range(3) if i != j) and min(H[k, k] for k in range(3)) > 0
            if diagonal:
                return dict(kind='box', lo=mn, size=Vector3(H[0, 0], H[1, 1], H[2, 2]), peri=[True] * 3, flat=-1,
                            V=abs(H.determinant()), hSize=None)
            return dict(kind='skew', lo=mn, H=H, flat=-1, V=abs(H.determinant()), hSize=H,
                        size=Vector3(*[cols[k].norm() for k in range(3)]))
        size = mx - mn
        if min(size) < 0:
            raise ValueError('makeCloud: maxCorner must not be smaller than minCorner (%s, %s).' % (mn, mx))
        flats = [k for k in range(3) if size[k] == 0]
        if len(flats) > 1:
            raise ValueError('makeCloud: the box must have at most one zero extent (got %s).' % (size,))
        flat = flats[0] if flats else -1
        V = 1.
        for k in range(3):
            if k != flat:
                V *= size[k]
        return dict(kind='box', lo=mn, size=size, peri=[periodic and k != flat for k in range(3)], flat=flat, V=V, hSize=None)

    def _makeGrid(self, reg, rMaxNew):
        rMax = max([rMaxNew] + self._r)
        if reg['kind'] == 'box':
            g = _GridBox(reg['lo'], reg['size'], reg['peri'], 2 * rMax)
        else:
            g = _GridSkew(reg['lo'], reg['H'], 2 * rMax)
        for c, r in zip(self._c, self._r):
            g.insert(c[0], c[1], c[2], r, -1)
        return g

    def _placer(self, reg, grid, rng):
        """Return a function place(r, tag) -> bool trying up to maxTry random positions for a sphere of radius r."""
        maxTry = self.maxTry
        rnd = rng.random
        if reg['kind'] == 'skew':
            minFace = min(grid.faceDist)
            H = grid.H
            o = grid.o

            def place(r, tag):
                if 2 * r >= minFace:
                    return False
                for _ in range(maxTry):
                    s = [rnd(), rnd(), rnd()]
                    if grid.fitsReduced(s, r):
                        grid.insertReduced(s, r, tag)
                        p = [o[i] + H[i][0] * s[0] + H[i][1] * s[1] + H[i][2] * s[2] for i in range(3)]
                        self._c.append(p)
                        self._r.append(r)
                        self._id.append(-1)
                        return True
                return False
            return place
        lo, size, peri = reg['lo'], reg['size'], reg['peri']
        flat = reg['flat']
        lx, ly, lz = lo
        Lx, Ly, Lz = size
        px, py, pz = peri
        fits, insert = grid.fits, grid.insert
        c_append, r_append, id_append = self._c.append, self._r.append, self._id.append

        def place(r, tag):
            # allowed ranges of the centre along each axis: (start, span)
            rng3 = []
            for k, (l, L, p) in enumerate(((lx, Lx, px), (ly, Ly, py), (lz, Lz, pz))):
                if k == flat:
                    rng3.append((l, 0.))
                elif p:
                    if 2 * r >= L:
                        return False
                    rng3.append((l, L))
                else:
                    if 2 * r > L:
                        return False
                    rng3.append((l + r, L - 2 * r))
            (ax, sx), (ay, sy), (az, sz) = rng3
            for _ in range(maxTry):
                x = ax + sx * rnd()
                y = ay + sy * rnd()
                z = az + sz * rnd()
                if fits(x, y, z, r):
                    insert(x, y, z, r, tag)
                    c_append([x, y, z])
                    r_append(r)
                    id_append(-1)
                    return True
            return False
        return place

    def _truncate(self, n):
        del self._c[n:]
        del self._r[n:]
        del self._id[n:]

    def makeCloud(self, minCorner=Vector3(0, 0, 0), maxCorner=Vector3(0, 0, 0), rMean=-1, rRelFuzz=0, num=-1, periodic=False,
                  porosity=0.65, psdSizes=[], psdCumm=[], distributeMass=False, seed=-1, hSize=Matrix3.Zero):
        """Create a random cloud of particles enclosed in a parallelepiped. The resulting packing is a gas-like state
        with no contacts between particles initially. Usually used as a first step before reaching a dense packing.

        :param Vector3 minCorner: lower corner of an axis-aligned box
        :param Vector3 maxCorner: upper corner of an axis-aligned box
        :param Matrix3 hSize: base vectors of a generalized box (arbitrary parallelepiped, typically Cell::hSize),
            superseeds minCorner and maxCorner if defined. For periodic boundaries only.
        :param float rMean: mean radius or spheres
        :param float rRelFuzz: dispersion of radius relative to rMean
        :param int num: number of spheres to be generated. If negative (default), generate as many as possible with
            stochastic sizes, ending after a fixed number of tries to place the sphere in space, else generate exactly
            num spheres with deterministic size distribution.
        :param bool periodic: whether the packing to be generated should be periodic
        :param float porosity: initial guess for the iterative generation procedure (if num>1).
        :param psdSizes: sieve sizes (particle diameters) when particle size distribution (PSD) is specified.
        :param psdCumm: cummulative fractions of particle sizes given by psdSizes; must be the same length as
            psdSizes and should be non-decreasing.
        :param bool distributeMass: if True, given distribution will be used to distribute sphere's mass rather than
            radius of them.
        :param seed: number used to initialize the random number generator.
        :returns: number of created spheres, which can be lower than num depending on the method used.

        See the module documentation for the details of the algorithm.
        """
        rMean, rRelFuzz, num, porosity = float(rMean), float(rRelFuzz), int(num), float(porosity)
        if not 0 <= rRelFuzz < 1:
            raise ValueError('makeCloud: rRelFuzz must be in [0,1) (got %g).' % rRelFuzz)
        if not _isZeroMatrix(Matrix3(hSize)):
            periodic = True
        reg = self._setupRegion(minCorner, maxCorner, periodic, hSize)
        is2D = reg['flat'] >= 0
        V = reg['V']
        if V <= 0:
            raise ValueError('makeCloud: the box has no volume.')
        rng = random.Random(seed) if seed >= 0 else random.Random()
        if periodic:
            self._cell = Vector3(reg['size'])
            if is2D:
                # the flat direction is not periodic
                self._cell[reg['flat']] = 0.
            self._hSize = reg['hSize']
        n0 = len(self._r)
        usePsd = len(psdSizes) > 0
        if usePsd:
            psd = _PSD(psdSizes, psdCumm, bool(distributeMass))
        elif rMean <= 0 and num <= 0:
            raise ValueError('makeCloud: give rMean (with or without num), num, or psdSizes and psdCumm.')

        def solid(r):
            return math.pi * r * r if is2D else 4. / 3. * math.pi * r ** 3

        def runSequence(radii):
            """Place the radii in order; stop at the first failure. Return the number placed."""
            grid = self._makeGrid(reg, max(radii) if radii else 0.)
            place = self._placer(reg, grid, rng)
            for i, r in enumerate(radii):
                if not place(r, 0):
                    return i
            return len(radii)

        def runStochastic(radiusFunc, rMaxNew):
            grid = self._makeGrid(reg, rMaxNew)
            place = self._placer(reg, grid, rng)
            n = 0
            while place(radiusFunc(), 0):
                n += 1
            return n

        if not usePsd:
            if rMean > 0 and num <= 0:  # 1. stochastic sizes, as many as possible
                return runStochastic(lambda: rMean * (1 + rRelFuzz * (2 * rng.random() - 1)), rMean * (1 + rRelFuzz))

            def radiiFor(rm):
                return [rm * (1 + rRelFuzz * (1 - 2 * (i + .5) / num)) for i in range(num)]
            if rMean > 0:  # 1. with num: deterministic sizes, fewer if they do not fit
                return runSequence(radiiFor(rMean))
            # 2. rMean from porosity, retried with higher porosity
            poro = min(max(porosity, 0.), 1. - 1e-12)
            for _attempt in range(200):
                if is2D:
                    rm = math.sqrt(V * (1 - poro) / (math.pi * (1 + rRelFuzz ** 2 / 3.) * num))
                else:
                    rm = (V * (1 - poro) / (4. / 3. * math.pi * (1 + rRelFuzz ** 2) * num)) ** (1. / 3.)
                placed = runSequence(radiiFor(rm))
                if placed == num:
                    return num
                self._truncate(n0)
                poro = 1 - (1 - poro) * .9
            return runSequence(radiiFor(rm))
        # PSD
        if num <= 0:  # 3. stochastic sizes from the PSD, as many as possible
            self.appliedPsdScaling = 1.0
            return runStochastic(lambda: .5 * psd.diameter(rng.random()), .5 * psd.dMax)
        # 4. deterministic sizes, scaled down until num fit
        radii = [.5 * psd.diameter((i + .5) / num) for i in range(num)]
        radii.sort(reverse=True)
        vol = sum(solid(r) for r in radii)
        poro = min(max(porosity, 0.), 1.)
        scale = 1.0
        if vol > V * (1 - poro):
            scale = ((V * (1 - poro)) / vol) ** (.5 if is2D else 1. / 3.)
        for _attempt in range(300):
            placed = runSequence([scale * r for r in radii])
            if placed == num:
                self.appliedPsdScaling = scale
                return num
            self._truncate(n0)
            scale *= .95
        self.appliedPsdScaling = scale
        return runSequence([scale * r for r in radii])

    def makeClumpCloud(self, minCorner, maxCorner, clumps, periodic=False, num=-1, seed=-1):
        """Create a random loose packing of clumps the same way makeCloud does with spheres. The parameters
        minCorner, maxCorner, periodic, num and seed are the same as in makeCloud. The parameter clumps is a list
        containing all the different clumps to be appended as SpherePack objects."""
        clumps = list(clumps)
        if not clumps or any(len(c) == 0 for c in clumps):
            raise ValueError('makeClumpCloud: clumps must be a non-empty list of non-empty SpherePacks.')
        reg = self._setupRegion(minCorner, maxCorner, periodic, Matrix3.Zero)
        if reg['V'] <= 0:
            raise ValueError('makeClumpCloud: the box has no volume.')
        rng = random.Random(seed) if seed >= 0 else random.Random()
        if periodic:
            self._cell = Vector3(reg['size'])
            if reg['flat'] >= 0:
                self._cell[reg['flat']] = 0.
            self._hSize = None
        # clump members relative to the reference point (mean centre)
        shapes = []
        for c in clumps:
            pts = [(Vector3(ctr), r) for ctr, r in c]
            ref = sum((p for p, r in pts), Vector3(0, 0, 0)) / len(pts)
            shapes.append([((p - ref)[0], (p - ref)[1], (p - ref)[2], r) for p, r in pts])
        rMax = max(r for s in shapes for (_x, _y, _z, r) in s)
        grid = self._makeGrid(reg, rMax)
        lo, size, peri, flat = reg['lo'], reg['size'], reg['peri'], reg['flat']
        nextId = max(self._id + [-1]) + 1
        count = 0
        while num < 0 or count < num:
            shape = shapes[rng.randrange(len(shapes))]
            # reference-point range so that every member lies inside (aperiodic axes)
            ranges = []
            ok = True
            for k in range(3):
                if k == flat:
                    ranges.append((lo[k], 0.))
                    continue
                if peri[k]:
                    if max(2 * m[3] for m in shape) >= size[k]:
                        ok = False
                    ranges.append((lo[k], size[k]))
                    continue
                a = lo[k] - min(m[k] - m[3] for m in shape)
                b = lo[k] + size[k] - max(m[k] + m[3] for m in shape)
                if b < a:
                    ok = False
                ranges.append((a, b - a))
            placed = False
            if ok:
                for _ in range(self.maxTry):
                    ref = [a + s * rng.random() for (a, s) in ranges]
                    # (the members stay together, the reference point in the cell: only the checks wrap them)
                    members, wrapped = [], []
                    for (dx, dy, dz, r) in shape:
                        p = [ref[0] + dx, ref[1] + dy, ref[2] + dz]
                        members.append((p, r))
                        wrapped.append(([lo[k] + (p[k] - lo[k]) % size[k] if peri[k] else p[k] for k in range(3)], r))
                    if all(grid.fits(p[0], p[1], p[2], r) for p, r in wrapped):
                        cid = nextId if len(members) > 1 else -1
                        if len(members) > 1:
                            nextId += 1
                        for (p, r), (w, _r) in zip(members, wrapped):
                            grid.insert(w[0], w[1], w[2], r, 0)
                            self.add(p, r, cid)
                        placed = True
                        break
            if not placed:
                break
            count += 1
        return count



def SpherePack_toSimulation(self, rot=Matrix3.Identity, **kw):
    """Append spheres directly to the simulation. In addition calling O.bodies.append, this method also
    appropriately sets periodic cell information of the simulation.

    >>> from yade import pack; from math import *
    >>> sp=pack.SpherePack()

    Create random periodic packing with 20 spheres:

    >>> sp.makeCloud((0,0,0),(5,5,5),rMean=.5,rRelFuzz=.5,periodic=True,num=20)
    20

    Virgin simulation is aperiodic:

    >>> O.reset()
    >>> O.periodic
    False

    Add generated packing to the simulation, rotated by 45° along +z

    >>> sp.toSimulation(rot=Quaternion((0,0,1),pi/4),color=(0,0,1))
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]

    Periodic properties are transferred to the simulation correctly, including rotation (this could be avoided by
    explicitly passing "hSize=O.cell.hSize" as an argument):

    >>> O.periodic
    True
    >>> O.cell.refSize
    Vector3(5,5,5)

    The current state (even if rotated) is taken as mechanically undeformed, i.e. with identity transformation:

    >>> O.cell.trsf
    Matrix3(1,0,0, 0,1,0, 0,0,1)

    :param Quaternion/Matrix3 rot: rotation of the packing, which will be applied on spheres and will be used to set
        Cell.trsf as well.
    :param \\*\\*kw: passed to utils.sphere
    :returns: list of body ids added (like O.bodies.append)
    """
    from yade import utils
    O = _O()
    if isinstance(rot, Quaternion):
        rot = rot.toRotationMatrix()
    rot = Matrix3(rot)
    hSize = kw.pop('hSize', None)
    if self.isPeriodic:
        O.periodic = True
        O.cell.hSize = Matrix3(hSize) if hSize is not None else rot * self._cellMatrix()
        O.cell.trsf = Matrix3.Identity
    standalone, clumps = self.getClumps()
    if not clumps:
        return O.bodies.append([utils.sphere(rot * Vector3(*c), r, **kw) for c, r in zip(self._c, self._r)])
    ids = [None] * len(self)
    sids = O.bodies.append([utils.sphere(rot * Vector3(*self._c[i]), self._r[i], **kw) for i in standalone])
    for i, bid in zip(standalone, sids):
        ids[i] = bid
    for members in clumps:
        res = O.bodies.appendClumped([utils.sphere(rot * Vector3(*self._c[i]), self._r[i], **kw) for i in members])
        mids = res[1] if isinstance(res, tuple) else res
        for i, bid in zip(members, mids):
            ids[i] = bid
    return ids


SpherePack.toSimulation = SpherePack_toSimulation


# ------------------------------------------------------------------------------------------------------------------
# periodic dense packings (PeriIsoCompressor in a scene of its own)
# ------------------------------------------------------------------------------------------------------------------
class _PeriScratchScene(object):
    """A with-block run in a scene of its own (O.addScene/O.switchToScene), emptied at the end; the current scene
    is untouched."""

    def __enter__(self):
        O = _O()
        self.orig = O.thisScene
        self.idx = O.addScene()
        O.switchToScene(self.idx)
        O.resetThisScene()
        return O

    def __exit__(self, *exc):
        O = _O()
        O.resetThisScene()
        O.switchToScene(self.orig)
        return False


# the compression of randomPeriPack (and randomDensePack's periodic route), relative to the material's young: first
# to σ = -young/100 (dense, overlaps of about 1 % of the radius), then unloaded to -young/1e4 (overlaps of about 1e-4)
_PERI_YOUNG = 1e7
_PERI_STRESSES = (-1e-2 * _PERI_YOUNG, -1e-4 * _PERI_YOUNG)


def _checkRadius(fn, radius, rRelFuzz):
    radius, rRelFuzz = float(radius), float(rRelFuzz)
    if not (radius > 0 and math.isfinite(radius)):
        raise ValueError('%s: radius must be positive (got %r).' % (fn, radius))
    if not 0 <= rRelFuzz < 1:
        raise ValueError('%s: rRelFuzz must be in [0,1) (got %r).' % (fn, rRelFuzz))
    return radius, rRelFuzz


def _periCompress(fn, initSize, radius, rRelFuzz, num, seed, noPrint, maxIter=300000):
    """The spheres of a periodic cloud in a cell of initSize (num of them, or as many as fit), compressed by
    PeriIsoCompressor to the stresses of _PERI_STRESSES: a periodic SpherePack (centres wrapped into the cell)."""
    from yade import wrapper, utils
    with _PeriScratchScene() as O:
        sp = SpherePack()
        n = sp.makeCloud(Vector3(0, 0, 0), initSize, rMean=radius, rRelFuzz=rRelFuzz, num=num, periodic=True, seed=seed)
        if n < 2:
            raise ValueError('%s: a cell of %s holds %d sphere(s) of radius %g; make it larger.' % (fn, tuple(initSize), n, radius))
        O.materials.append(wrapper.FrictMat(young=_PERI_YOUNG, poisson=.5, frictionAngle=0, density=2400))
        sp.toSimulation()
        O.engines = [wrapper.ForceResetter(), wrapper.InsertionSortCollider([wrapper.Bo1_Sphere_Aabb()], verletDist=.05 * radius),
                     wrapper.InteractionLoop([wrapper.Ig2_Sphere_Sphere_ScGeom()], [wrapper.Ip2_FrictMat_FrictMat_FrictPhys()],
                                             [wrapper.Law2_ScGeom_FrictPhys_CundallStrack()]),
                     wrapper.PeriIsoCompressor(charLen=2 * radius, stresses=list(_PERI_STRESSES), maxUnbalanced=1e-2,
                                               globalUpdateInt=20, keepProportions=True),
                     wrapper.NewtonIntegrator(damping=.6)]
        O.dt = .5 * utils.PWaveTimeStep()
        comp = O.engines[3]
        while comp.state < len(_PERI_STRESSES):
            if O.iter >= maxIter:
                raise RuntimeError('%s: the compression of %d spheres did not reach its stresses in %d steps (at %g, unbalanced %g).'
                                   % (fn, n, maxIter, comp.sigma, comp.currUnbalanced))
            O.run(1000, True)
        ret = SpherePack()
        for b in O.bodies:
            ret.add(O.cell.wrap(b.state.pos), b.shape.radius)
        ret.cellSize = Vector3(O.cell.size)
        if not noPrint:
            print('%s: %d spheres, cell %s, porosity %.4f, %d steps' % (fn, n, tuple(O.cell.size), utils.porosity(), O.iter))
    return ret


def _periMemoLoad(db, radius, rRelFuzz, accept, memoDbg=False):
    """The periodic packing of the database with the same rRelFuzz that *accept(scaledCellSize, N)* takes, the one
    with the fewest spheres, scaled to *radius* (None if there is none)."""
    best = _memoBest(db, radius, rRelFuzz, True, lambda scale, d, N: accept(Vector3(*d) * scale, N), memoDbg, 'memoizeDb', 'cell')
    if best is None:
        return None
    N, scale, spheres, d = best
    sp = SpherePack()
    for x, y, z, rr in spheres:
        sp.add(Vector3(x, y, z) * scale, rr * scale)
    sp.cellSize = Vector3(*d) * scale
    return sp


def randomPeriPack(radius, initSize, rRelFuzz=0.0, memoizeDb=None, noPrint=False, seed=-1):
    """Generate periodic dense packing.

    A cell of initSize is stuffed with as many spheres as possible, then we run periodic compression with
    PeriIsoCompressor, just like with randomDensePack.

    :param radius: mean sphere radius
    :param rRelFuzz: relative fuzz of sphere radius (equal distribution); see the same param for randomDensePack.
    :param initSize: initial size of the periodic cell.
    :param memoizeDb: name of sqlite database (existent or nonexistent) to find an already generated packing or to
        store the packing that will be generated, if not found (a periodic packing of the same rRelFuzz whose cell,
        scaled to *radius*, is between half of initSize and initSize along each axis: the compressed cell of such an
        initial one).
    :param noPrint: do not print the packing's statistics.
    :param seed: seed of the random cloud (-1: a random one).
    :return: SpherePack object, which also contains periodicity information.

    The compression runs in a scene of its own (the current one is not touched): frictionless spheres of the given
    radii (young 1e7) to a mean stress of young/100, then unloaded to young/10⁴ until the unbalanced force is below 0.01.
    """
    fn = 'randomPeriPack'
    radius, rRelFuzz = _checkRadius(fn, radius, rRelFuzz)
    initSize = _vec(initSize)
    if not all(math.isfinite(initSize[k]) and initSize[k] > 4 * radius for k in range(3)):
        raise ValueError('%s: initSize must be finite and larger than 4 radii along each axis (got %s).' % (fn, tuple(initSize)))

    def accept(dims, N):
        if any(not (.5 * initSize[k] <= dims[k] <= initSize[k]) for k in range(3)):
            return 'its cell, scaled, is not between initSize/2 and initSize'
        return None
    sp = _periMemoLoad(memoizeDb, radius, rRelFuzz, accept)
    if sp is not None:
        return sp
    sp = _periCompress(fn, initSize, radius, rRelFuzz, -1, seed, noPrint)
    if memoizeDb:
        _memoSave(memoizeDb, radius, rRelFuzz, sp, periodic=True)
    return sp


def _randomDensePackPeriodic(predicate, radius, spheresInCell, rRelFuzz=0.0, dim=None, memoizeDb=None, memoDbg=False,
                             seed=-1, **filterKw):
    """randomDensePack's periodic route (spheresInCell given): a periodic packing of about spheresInCell spheres
    (from memoizeDb: a periodic one of the same rRelFuzz with at least spheresInCell spheres, the fewest; or made by
    PeriIsoCompressor from a cloud in a cube that holds them loosely), repeated (cellFill) over the predicate's box
    (or *dim* from the box's lower corner) and filtered by the predicate."""
    fn = 'randomDensePack'
    radius, rRelFuzz = _checkRadius(fn, radius, rRelFuzz)
    spheresInCell = int(spheresInCell)
    if spheresInCell < 2:
        raise ValueError('%s: spheresInCell must be at least 2 (got %d).' % (fn, spheresInCell))
    lo, hi = predicate.aabb()
    if dim is not None:
        fullDim = _vec(dim)
        if not all(math.isfinite(lo[k]) for k in range(3)):
            lo = predicate.center() - .5 * fullDim
    else:
        fullDim = hi - lo
    if not all(math.isfinite(fullDim[k]) and fullDim[k] > 0 and math.isfinite(lo[k]) for k in range(3)):
        raise ValueError('%s: the packing\'s box %s..%s is not finite and positive; an unbounded predicate needs dim=(x,y,z).'
                         % (fn, tuple(lo), tuple(lo + fullDim)))

    def accept(dims, N):
        return None if N >= spheresInCell else 'fewer than %d spheres' % spheresInCell
    sp = _periMemoLoad(memoizeDb, radius, rRelFuzz, accept, memoDbg)
    if sp is None:
        # a cube holding spheresInCell spheres at a solid fraction of 0.25 (a cloud places them easily)
        vol = spheresInCell * 4. / 3 * math.pi * radius ** 3 * (1 + rRelFuzz ** 2)
        side = max((vol / .25) ** (1. / 3), 4.5 * radius * (1 + rRelFuzz))
        sp = _periCompress(fn, Vector3(side, side, side), radius, rRelFuzz, spheresInCell, seed, True)
        if memoizeDb:
            _memoSave(memoizeDb, radius, rRelFuzz, sp, periodic=True)
    sp.cellFill(fullDim)
    sp.translate(lo)
    return filterSpherePack(predicate, sp, **filterKw)


# ------------------------------------------------------------------------------------------------------------------
# predicates
# ------------------------------------------------------------------------------------------------------------------
class Predicate(object):
    """Volume predicate: ``pred(point, pad)`` tells whether ``point`` is inside the volume with at least ``pad``
    distance from its boundary. Predicates combine with ``&``, ``|``, ``-`` and ``^``."""

    def __call__(self, pt, pad=0.):
        raise NotImplementedError

    def aabb(self):
        """Axis-aligned bounding box, as (min, max) Vector3's."""
        return (Vector3(-_inf, -_inf, -_inf), Vector3(_inf, _inf, _inf))

    def center(self):
        mn, mx = self.aabb()
        return Vector3(*[(mn[k] + mx[k]) / 2. if math.isfinite(mn[k]) and math.isfinite(mx[k]) else 0. for k in range(3)])

    def dim(self):
        mn, mx = self.aabb()
        return mx - mn

    def __and__(self, other):
        return PredicateIntersection(self, other)

    def __or__(self, other):
        return PredicateUnion(self, other)

    def __sub__(self, other):
        return PredicateDifference(self, other)

    def __xor__(self, other):
        return PredicateSymmetricDifference(self, other)


class PredicateBoolean(Predicate):
    """Boolean operation on 2 predicates (abstract class)."""

    def __init__(self, A, B):
        if type(self) is PredicateBoolean:
            raise RuntimeError('This class cannot be instantiated from Python')
        self.A, self.B = A, B


def _boxUnion(a, b):
    return (Vector3(*[min(a[0][k], b[0][k]) for k in range(3)]), Vector3(*[max(a[1][k], b[1][k]) for k in range(3)]))


class PredicateUnion(PredicateBoolean):
    """Union (non-exclusive disjunction) of 2 predicates. A point has to be inside any of the two predicates to be
    inside. Can be constructed using the | operator on predicates: pred1 | pred2."""

    def __call__(self, pt, pad=0.):
        return self.A(pt, pad) or self.B(pt, pad)

    def aabb(self):
        return _boxUnion(self.A.aabb(), self.B.aabb())


class PredicateIntersection(PredicateBoolean):
    """Intersection (conjunction) of 2 predicates. A point has to be inside both predicates. Can be constructed
    using the & operator on predicates: pred1 & pred2."""

    def __call__(self, pt, pad=0.):
        return self.A(pt, pad) and self.B(pt, pad)

    def aabb(self):
        a, b = self.A.aabb(), self.B.aabb()
        return (Vector3(*[max(a[0][k], b[0][k]) for k in range(3)]), Vector3(*[min(a[1][k], b[1][k]) for k in range(3)]))


class PredicateDifference(PredicateBoolean):
    """Difference (conjunction with negative predicate) of 2 predicates. A point has to be inside the first and
    outside the second predicate. Can be constructed using the - operator on predicates: pred1 - pred2."""

    def __call__(self, pt, pad=0.):
        return self.A(pt, pad) and not self.B(pt, -pad)

    def aabb(self):
        return self.A.aabb()


class PredicateSymmetricDifference(PredicateBoolean):
    """SymmetricDifference (exclusive disjunction) of 2 predicates. A point has to be in exactly one predicate of
    the two. Can be constructed using the ^ operator on predicates: pred1 ^ pred2."""

    def __call__(self, pt, pad=0.):
        return (self.A(pt, pad) and not self.B(pt, -pad)) or (self.B(pt, pad) and not self.A(pt, -pad))

    def aabb(self):
        return _boxUnion(self.A.aabb(), self.B.aabb())


class inAlignedBox(Predicate):
    """Axis-aligned box predicate"""

    def __init__(self, minAABB, maxAABB):
        """Ctor taking minumum and maximum points of the box (as 3-tuples)."""
        self.mn, self.mx = _vec(minAABB), _vec(maxAABB)

    def __call__(self, pt, pad=0.):
        mn, mx = self.mn, self.mx
        return all(mn[k] + pad <= pt[k] <= mx[k] - pad for k in range(3))

    def aabb(self):
        return (Vector3(self.mn), Vector3(self.mx))


class inSphere(Predicate):
    """Sphere predicate."""

    def __init__(self, center, radius):
        """Ctor taking center (as a 3-tuple) and radius"""
        self.c, self.r = _vec(center), float(radius)

    def __call__(self, pt, pad=0.):
        return (_vec(pt) - self.c).norm() <= self.r - pad

    def aabb(self):
        d = Vector3(self.r, self.r, self.r)
        return (self.c - d, self.c + d)


class inCylinder(Predicate):
    """Cylinder predicate"""

    def __init__(self, centerBottom, centerTop, radius):
        """Ctor taking centers of the lateral walls (as 3-tuples) and radius."""
        self.c1, self.c2, self.r = _vec(centerBottom), _vec(centerTop), float(radius)
        self.ax = self.c2 - self.c1
        self.ht = self.ax.norm()
        if self.ht <= 0:
            raise ValueError('inCylinder: the bottom and top centers must differ.')
        self.n = self.ax / self.ht

    def __call__(self, pt, pad=0.):
        d = _vec(pt) - self.c1
        t = d.dot(self.n)
        if t < pad or t > self.ht - pad:
            return False
        return (d - t * self.n).norm() <= self.r - pad

    def aabb(self):
        ext = Vector3(*[self.r * math.sqrt(max(0., 1 - self.n[k] ** 2)) for k in range(3)])
        return (Vector3(*[min(self.c1[k], self.c2[k]) - ext[k] for k in range(3)]),
                Vector3(*[max(self.c1[k], self.c2[k]) + ext[k] for k in range(3)]))


class inEllipsoid(Predicate):
    """Ellipsoid predicate (axis-aligned)"""

    def __init__(self, centerPoint, abc):
        """Ctor taking center of the ellipsoid (3-tuple) and its 3 radii (3-tuple)."""
        self.c, self.abc = _vec(centerPoint), _vec(abc)

    def __call__(self, pt, pad=0.):
        s = 0.
        for k in range(3):
            a = self.abc[k] - pad
            if a <= 0:
                return False
            s += ((pt[k] - self.c[k]) / a) ** 2
        return s <= 1.

    def aabb(self):
        return (self.c - self.abc, self.c + self.abc)


class inHyperboloid(Predicate):
    """Hyperboloid predicate"""

    def __init__(self, centerBottom, centerTop, radius, skirt):
        """Ctor taking centers of the lateral walls (as 3-tuples), radius at bases and skirt (middle radius)."""
        self.c1, self.c2, self.r, self.skirt = _vec(centerBottom), _vec(centerTop), float(radius), float(skirt)
        ax = self.c2 - self.c1
        self.ht = ax.norm()
        if self.ht <= 0:
            raise ValueError('inHyperboloid: the bottom and top centers must differ.')
        self.n = ax / self.ht

    def __call__(self, pt, pad=0.):
        d = _vec(pt) - self.c1
        t = d.dot(self.n)
        if t < pad or t > self.ht - pad:
            return False
        u = (t - self.ht / 2.) / (self.ht / 2.)
        rr = math.sqrt(self.skirt ** 2 + (self.r ** 2 - self.skirt ** 2) * u * u)
        return (d - t * self.n).norm() <= rr - pad

    def aabb(self):
        return inCylinder(self.c1, self.c2, max(self.r, self.skirt)).aabb()


class inParallelepiped(Predicate):
    """Parallelepiped predicate"""

    def __init__(self, o, a, b, c):
        """Ctor taking four points: o (for origin) and then a, b, c which define endpoints of 3 respective edges
        from o."""
        self.o = _vec(o)
        self.e = [_vec(a) - self.o, _vec(b) - self.o, _vec(c) - self.o]
        vol = self.e[0].dot(self.e[1].cross(self.e[2]))
        if vol == 0:
            raise ValueError('inParallelepiped: degenerate parallelepiped.')
        # unit normals of the face pairs, oriented inwards from the faces through o
        self.nrm = []
        for k in range(3):
            nk = self.e[(k + 1) % 3].cross(self.e[(k + 2) % 3]).normalized()
            if nk.dot(self.e[k]) < 0:
                nk = -nk
            self.nrm.append((nk, nk.dot(self.e[k])))

    def __call__(self, pt, pad=0.):
        d = _vec(pt) - self.o
        for nk, h in self.nrm:
            s = d.dot(nk)
            if s < pad or s > h - pad:
                return False
        return True

    def aabb(self):
        pts = [self.o + i * self.e[0] + j * self.e[1] + k * self.e[2] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
        return (Vector3(*[min(p[k] for p in pts) for k in range(3)]), Vector3(*[max(p[k] for p in pts) for k in range(3)]))


class notInNotch(Predicate):
    """Outside of infinite, rectangle-shaped notch predicate"""

    def __init__(self, centerPoint, edge, normal, aperture):
        """Ctor taking point in the symmetry plane, vector pointing along the edge, plane normal and aperture size.
        The side inside the notch is edge×normal. Normal is made perpendicular to the edge. All vectors are
        normalized at construction time."""
        self.c = _vec(centerPoint)
        self.edge = _vec(edge).normalized()
        n = _vec(normal)
        n = n - n.dot(self.edge) * self.edge
        self.normal = n.normalized()
        self.inside = self.edge.cross(self.normal)
        self.aperture = float(aperture)

    def __call__(self, pt, pad=0.):
        d = _vec(pt) - self.c
        inNotch = d.dot(self.inside) > -pad and abs(d.dot(self.normal)) < self.aperture / 2. + pad
        return not inNotch


class inSpace(Predicate):
    """Predicate returning True for any points, with infinite bounding box."""

    def __init__(self, _center=Vector3(0, 0, 0)):
        self._c = _vec(_center)

    def __call__(self, pt, pad=0.):
        return True

    def center(self):
        return Vector3(self._c)


class inHalfSpace(Predicate):
    """The half-space of the points x with (x - center)·dir >= 0, that is on the side *dir* points to (the
    documentation names it only; doc/decisions.md); its bounding box is infinite (unless *dir* is along an axis: then
    bounded on that axis' one side)."""

    def __init__(self, center, dir):
        self._c, self._d = _vec(center), _vec(dir)
        if not self._d.norm() > 0:
            raise ValueError('inHalfSpace: dir must not be zero.')
        self._d = self._d / self._d.norm()

    def __call__(self, pt, pad=0.):
        return (_vec(pt) - self._c).dot(self._d) >= pad

    def aabb(self):
        mn, mx = Vector3(-_inf, -_inf, -_inf), Vector3(_inf, _inf, _inf)
        axes = [k for k in range(3) if self._d[k] != 0]
        if len(axes) == 1:
            k = axes[0]
            (mn if self._d[k] > 0 else mx)[k] = self._c[k]
        return (mn, mx)

    def center(self):
        return Vector3(self._c)


class inConvexPolyhedron(Predicate):
    """The intersection of half-spaces given as *planes*, a sequence of (point, outward normal): x is inside when
    (x - point)·normal <= -pad for every plane (the documentation names it only; doc/decisions.md). Its bounding box is
    that of the polyhedron's vertices (infinite if it is unbounded)."""

    def __init__(self, planes):
        self._planes = []
        for p, n in planes:
            n = _vec(n)
            if not n.norm() > 0:
                raise ValueError('inConvexPolyhedron: a normal is zero.')
            self._planes.append((_vec(p), n / n.norm()))
        if len(self._planes) < 4:
            raise ValueError('inConvexPolyhedron: a bounded polyhedron needs at least 4 planes (got %d).' % len(self._planes))
        self._box = self._vertexBox()

    def __call__(self, pt, pad=0.):
        x = _vec(pt)
        return all((x - p).dot(n) <= -pad for p, n in self._planes)

    def _vertexBox(self):
        import itertools
        vs = []
        for (p1, n1), (p2, n2), (p3, n3) in itertools.combinations(self._planes, 3):
            det = n1.dot(n2.cross(n3))
            if abs(det) < 1e-12:
                continue
            v = (n2.cross(n3) * n1.dot(p1) + n3.cross(n1) * n2.dot(p2) + n1.cross(n2) * n3.dot(p3)) / det
            if all((v - p).dot(n) <= 1e-9 * max(1., v.norm()) for p, n in self._planes):
                vs.append(v)
        if not vs:
            raise ValueError('inConvexPolyhedron: the planes enclose no volume.')
        mn = Vector3(*[min(v[k] for v in vs) for k in range(3)])
        mx = Vector3(*[max(v[k] for v in vs) for k in range(3)])
        # unbounded: a direction along which no plane faces
        for d in (Vector3(1, 0, 0), Vector3(-1, 0, 0), Vector3(0, 1, 0), Vector3(0, -1, 0), Vector3(0, 0, 1), Vector3(0, 0, -1)):
            if all(n.dot(d) <= 0 for p, n in self._planes):
                k = [i for i in range(3) if d[i] != 0][0]
                (mx if d[k] > 0 else mn)[k] = _inf if d[k] > 0 else -_inf
        return (mn, mx)

    def aabb(self):
        return (Vector3(self._box[0]), Vector3(self._box[1]))


def revolutionSurfaceMeridians(sects, angles, origin=Vector3(0, 0, 0), orientation=Quaternion((1, 0, 0), 0)):
    """Revolution surface given sequences of 2d points and sequence of corresponding angles, returning sequences of 3d
    points representing meridian sections of the revolution surface. The 2d sections are turned around z-axis, but
    they can be transformed using the origin and orientation arguments to give arbitrary orientation. (A 2d point
    (u, v) at angle a becomes (u cos a, u sin a, v).)"""
    sects, angles = list(sects), list(angles)
    if len(sects) != len(angles):
        raise ValueError('revolutionSurfaceMeridians: %d sections but %d angles.' % (len(sects), len(angles)))
    origin = _vec(origin)
    return [[origin + orientation * Vector3(u * math.cos(a), u * math.sin(a), v) for u, v in sect] for sect, a in zip(sects, angles)]


# ------------------------------------------------------------------------------------------------------------------
# regular packings, filtering
# ------------------------------------------------------------------------------------------------------------------
def _finiteAabb(predicate, what):
    mn, mx = predicate.aabb()
    if not all(math.isfinite(mn[k]) and math.isfinite(mx[k]) for k in range(3)):
        raise ValueError("%s: Aabb of the predicate must not be infinite (didn't you use union | instead of "
                         "intersection & for unbounded predicate such as notInNotch?)" % what)
    return mn, mx


def _regularSetup(predicate, radius, gap, what):
    """Checks of the regular packings' arguments; returns the predicate's box, the lattice spacing and the padding."""
    if not radius > 0:
        raise ValueError('%s: radius must be positive.' % what)
    mn, mx = _finiteAabb(predicate, what)
    a = 2 * radius + gap
    if not a > 0:
        raise ValueError('%s: 2*radius+gap must be positive.' % what)
    return mn, mx, a, radius - 1e-9 * a


def regularOrtho(predicate, radius, gap, **kw):
    """Return set of spheres in regular orthogonal grid, clipped inside solid given by predicate. Created spheres will
    have given radius and will be separated by gap space."""
    from yade import utils
    mn, mx, a, pad = _regularSetup(predicate, radius, gap, 'regularOrtho')
    n = [max(0, int(math.floor((mx[k] - mn[k] - 2 * radius) / a + 1e-9)) + 1) for k in range(3)]
    ret = []
    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                p = Vector3(mn[0] + radius + i * a, mn[1] + radius + j * a, mn[2] + radius + k * a)
                if predicate(p, pad):
                    ret.append(utils.sphere(p, radius=radius, **kw))
    return ret


def _hexaPoints(mn, mx, radius, gap):
    """Centres of a hexagonal close packing (ABAB layers along z) covering the box mn..mx, starting at mn+radius."""
    a = 2 * radius + gap
    hy, hz = a * math.sqrt(3) / 2., a * math.sqrt(6) / 3.
    dims = [mx[k] - mn[k] for k in range(3)]
    ni, nj, nk = int(dims[0] / a) + 2, int(dims[1] / hy) + 2, int(dims[2] / hz) + 2
    pts = []
    for k in range(nk):
        z = mn[2] + radius + k * hz
        layerB = k % 2
        for j in range(nj):
            y = mn[1] + radius + j * hy + (hy / 3. if layerB else 0.)
            xoff = (j % 2) * a / 2. + (a / 2. if layerB else 0.)
            for i in range(-1, ni):
                pts.append((mn[0] + radius + xoff + i * a, y, z))
    return pts


def regularHexa(predicate, radius, gap, **kw):
    """Return set of spheres in regular hexagonal grid, clipped inside solid given by predicate. Created spheres will
    have given radius and will be separated by gap space."""
    from yade import utils
    mn, mx, a, pad = _regularSetup(predicate, radius, gap, 'regularHexa')
    ret = []
    for p in _hexaPoints(mn, mx, radius, gap):
        if predicate(p, pad):
            ret.append(utils.sphere(Vector3(*p), radius=radius, **kw))
    return ret


def filterSpherePack(predicate, spherePack, returnSpherePack=None, **kw):
    """Using given SpherePack instance, return spheres that satisfy predicate. It returns either a
    :class:`SpherePack` (if returnSpherePack) or a list of bodies (\\*\\*kw are passed to utils.sphere). The packing
    will be recentered to match the predicate and warning is given if the predicate is larger than the packing."""
    mn, mx = predicate.aabb()
    shift = Vector3(0, 0, 0)
    if len(spherePack) > 0 and all(math.isfinite(mn[k]) and math.isfinite(mx[k]) for k in range(3)):
        pd, sd = predicate.dim(), spherePack.dim()
        if any(pd[k] > sd[k] for k in range(3)):
            warnings.warn('Packing\'s dimension (%s) doesn\'t fully contain dimension of the predicate (%s).' % (sd, pd),
                          stacklevel=2)
        shift = predicate.center() - spherePack.center()
    sel = []
    for c, r in spherePack:
        p = c + shift
        if predicate(p, r):
            sel.append((p, r))
    if returnSpherePack:
        ret = SpherePack()
        for p, r in sel:
            ret.add(p, r)
        return ret
    from yade import utils
    return [utils.sphere(p, r, **kw) for p, r in sel]


_DENSE_POROSITY = 0.33  # (the porosity assumed for the compacted packing: a little below what it reaches, so that it ends larger)


def randomDensePack(predicate, radius, material=-1, dim=None, cropLayers=0, rRelFuzz=0.0, spheresInCell=0, memoizeDb=None,
                    useOBB=False, memoDbg=False, color=None, returnSpherePack=None, seed=-1):
    """Generator of random dense packing with given geometry properties, using TriaxialTest (aperiodic) or
    PeriIsoCompressor (periodic). The periodicity depens on whether the spheresInCell parameter is given.

    *O.switchScene()* magic is used to have clean simulation for TriaxialTest without deleting the original
    simulation. This function therefore should never run in parallel with some code accessing your simulation.

    :param predicate: solid-defining predicate for which we generate packing
    :param spheresInCell: if given, the packing will be periodic, with given number of spheres in the periodic cell.
    :param radius: mean radius of spheres
    :param rRelFuzz: relative fuzz of the radius -- e.g. radius=10, rRelFuzz=.2, then spheres will have radii
        10 ± (10*.2)), with an uniform distribution. 0 by default, meaning all spheres will have exactly the same radius.
    :param cropLayers: (aperiodic only) how many layers of spheres will be added to the computed dimension of the box
        so that there no (or not so much, at least) boundary effects at the boundaries of the predicate.
    :param dim: dimension of the packing, to override dimensions of the predicate (if it is infinite, for instance)
    :param memoizeDb: name of sqlite database (existent or nonexistent) to find an already generated packing or to
        store the packing that will be generated, if not found. Fuzzy matching is used to select suitable candidate --
        packing will be scaled, rRelFuzz and dimensions compared. Packing that are too small are dictarded. From the
        remaining candidate, the one with the least number spheres will be loaded and returned.
    :param useOBB: effective only if a inGtsSurface predicate is given (GTS surfaces are not in this version: ignored)
    :param memoDbg: show packings that are considered and reasons why they are rejected/accepted
    :param returnSpherePack: see the corresponding argument in :func:`filterSpherePack`
    :return: SpherePack object with spheres, filtered by the predicate (or bodies, see :func:`filterSpherePack`).

    The aperiodic route: a box of the predicate's dimensions (or *dim*), grown by *cropLayers* sphere diameters at
    each side, is filled by :yref:`TriaxialTest` (a loose cloud of as many spheres of *radius* as the box holds
    densely, compacted isotropically between its walls until it is stable) in a scene of its own; the spheres are
    then filtered by the predicate.
    """
    if spheresInCell:
        return _randomDensePackPeriodic(predicate, radius, spheresInCell, rRelFuzz=rRelFuzz, dim=dim, memoizeDb=memoizeDb, memoDbg=memoDbg,
                                        seed=seed, returnSpherePack=returnSpherePack, material=material, color=color)
    radius, rRelFuzz, cropLayers = float(radius), float(rRelFuzz), int(cropLayers)
    if not radius > 0 or not math.isfinite(radius):
        raise ValueError('randomDensePack: radius must be positive (got %r).' % radius)
    if not 0 <= rRelFuzz < 1:
        raise ValueError('randomDensePack: rRelFuzz must be in [0,1) (got %r).' % rRelFuzz)
    if cropLayers < 0:
        raise ValueError('randomDensePack: cropLayers must not be negative (got %d).' % cropLayers)
    if dim is not None:
        fullDim = Vector3(*[float(x) for x in dim])
    else:
        fullDim = Vector3(predicate.dim())
    if not all(math.isfinite(fullDim[k]) and fullDim[k] > 0 for k in range(3)):
        raise ValueError('randomDensePack: the packing\'s dimensions %s are not finite and positive; an unbounded '
                         'predicate needs dim=(x,y,z).' % (fullDim,))
    fullDim = fullDim + Vector3(1, 1, 1) * (2 * cropLayers * 2 * radius)
    sp = _memoLoad(memoizeDb, radius, rRelFuzz, fullDim, memoDbg) if memoizeDb else None
    if sp is None:
        sp = _triaxialDensePack(fullDim, radius, rRelFuzz, seed)
        if memoizeDb:
            _memoSave(memoizeDb, radius, rRelFuzz, sp)
    return filterSpherePack(predicate, sp, returnSpherePack=returnSpherePack, material=material, color=color)


def _triaxialDensePack(fullDim, radius, rRelFuzz, seed, maxIter=200000):
    """A dense packing of about the box fullDim, made by TriaxialTest in a scene of its own."""
    from yade import _preprocessors, wrapper
    s = rRelFuzz
    n = int(math.ceil(fullDim[0] * fullDim[1] * fullDim[2] * (1 - _DENSE_POROSITY) / (4. / 3 * math.pi * radius ** 3 * (1 + s * s))))
    tt = wrapper.TriaxialTest(numberOfGrains=max(n, 1), radiusMean=radius, radiusStdDev=rRelFuzz, lowerCorner=(0, 0, 0),
                              upperCorner=fullDim, internalCompaction=False, autoCompressionActivation=False, autoUnload=False,
                              autoStopSimulation=True, noFiles=True, compactionFrictionDeg=0,
                              seed=seed if seed >= 0 else random.randrange(1 << 30))
    with _preprocessors._InScratchScene() as O:
        _preprocessors._triaxialTest(tt, O)
        triax = O.engines[4]
        while triax.currentState != 5:  # (until STATE_LIMBO: compacted, stable, stopped)
            if O.iter >= maxIter:
                raise RuntimeError('randomDensePack: the compaction of %d spheres was not stable after %d steps.' % (n, O.iter))
            O.run(1000, True)
        ret = SpherePack()
        for b in O.bodies:
            if b is not None and b.dynamic and isinstance(b.shape, wrapper.Sphere):
                ret.add(b.state.pos, b.shape.radius)
    return ret


def _memoConnect(db):
    import sqlite3
    con = sqlite3.connect(db)
    con.execute('create table if not exists packings (radius real, rRelFuzz real, dimx real, dimy real, dimz real, N integer, '
                'periodic integer, pack blob)')
    return con


def _memoBest(db, radius, rRelFuzz, periodic, reject, memoDbg, who, dimsName):
    """The memoized packing (periodic or not) of the same rRelFuzz with the fewest spheres that *reject(scale, dims,
    N)* does not refuse (it returns None or the reason): (N, scale to *radius*, its spheres (x, y, z, r) unscaled,
    its dims unscaled); None if there is none. memoDbg prints each row's verdict, as *who*."""
    import os
    import zlib
    if not db or not os.path.exists(db):
        return None
    con = _memoConnect(db)
    best = None
    for r, fuzz, dx, dy, dz, N, peri, blob in con.execute('select * from packings'):
        scale = radius / r
        why = None
        if bool(peri) != periodic:
            why = 'periodic' if peri else 'not periodic'
        elif abs(fuzz - rRelFuzz) > 1e-6 * max(1, rRelFuzz):
            why = 'rRelFuzz %g differs' % fuzz
        else:
            why = reject(scale, (dx, dy, dz), N)
        if memoDbg:
            print('%s: packing of %d spheres (radius %g, rRelFuzz %g, %s %s): %s' % (who, N, r, fuzz, dimsName, (dx, dy, dz), why or 'suitable'))
        if why is None and (best is None or N < best[0]):
            best = (N, scale, blob, (dx, dy, dz))
    con.close()
    if best is None:
        return None
    spheres = [tuple(float(v) for v in line.split()) for line in zlib.decompress(best[2]).decode().splitlines()]
    return best[0], best[1], spheres, best[3]


def _memoLoad(db, radius, rRelFuzz, fullDim, memoDbg):
    """The smallest memoized packing that, scaled to *radius*, covers fullDim with the same rRelFuzz (or None)."""
    def reject(scale, d, N):
        if any(x * scale < fullDim[k] for k, x in enumerate(d)):
            return 'too small: %s scaled by %g' % (d, scale)
    best = _memoBest(db, radius, rRelFuzz, False, reject, memoDbg, 'randomDensePack', 'dims')
    if best is None:
        return None
    sp = SpherePack()
    for x, y, z, rr in best[2]:
        sp.add(Vector3(x, y, z), rr)
    sp.scale(best[1])
    return sp


def _memoSave(db, radius, rRelFuzz, sp, periodic=False):
    """Stores a packing: its dimensions (a periodic one's cell size, periodic=1), the spheres as zlib'ed text."""
    import zlib
    d = sp.cellSize if periodic else sp.dim()
    data = zlib.compress('\n'.join('%.17g %.17g %.17g %.17g' % (c[0], c[1], c[2], r) for c, r in sp).encode())
    con = _memoConnect(db)
    con.execute('insert into packings values (?,?,?,?,?,?,?,?)', (radius, rRelFuzz, d[0], d[1], d[2], len(sp), 1 if periodic else 0, data))
    con.commit()
    con.close()


# the original's C++ submodules, for scripts importing them
for _alias in ('_packSpheres', '_packPredicates'):
    _m = types.ModuleType('yade.' + _alias)
    _m.__doc__ = 'Alias of yade.pack (this implementation keeps everything in pure Python).'
    for _n in __all__:
        setattr(_m, _n, globals()[_n])
    sys.modules.setdefault('yade.' + _alias, _m)
del _alias, _m, _n
