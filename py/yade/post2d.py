"""Module for 2d postprocessing (the documentation's ``yade.post2d``): flatteners project points from 3d to 2d,
extractors return the scalar or vector value of a body or interaction, :func:`data` gathers them (raw points, or
smoothed on a grid with a gaussian weight function) and :func:`plot` draws them with matplotlib (imported only
there).

Example (see the documentation)::

    from yade import post2d
    flattener = post2d.AxisFlatten(useRef=False, axis=1)   # project to the xz plane
    d = post2d.data(lambda b: b.state.vel, flattener)      # a vector: flattener.planar is called on it
    post2d.plot(d)
"""
import math

import numpy

from yade import O
from yade.minieigenHP import Vector3
from yade.wrapper import Sphere

__all__ = ['Flatten', 'AxisFlatten', 'CylinderFlatten', 'HelixFlatten', 'data', 'plot']


def _checkAxis(axis, cls):
    if axis not in (0, 1, 2) or isinstance(axis, bool):
        raise ValueError('yade.post2d.%s: axis must be 0, 1 or 2, not %r' % (cls, axis))
    return axis


class Flatten(object):
    """Abstract class for converting 3d point into 2d. Used by post2d.data2d.

    A flattener is called with a body (or an interaction) and returns its 2d coordinates, or None to skip it."""

    def __init__(self, useRef=False, axis=2):
        self.useRef, self.axis = bool(useRef), _checkAxis(axis, type(self).__name__)

    def _pos(self, obj):
        """The 3d position of a body (its reference position with useRef), of an interaction (its contact point), or
        *obj* itself if it is a point."""
        if hasattr(obj, 'state'):
            return Vector3(obj.state.refPos if self.useRef else obj.state.pos)
        if hasattr(obj, 'geom'):
            if obj.geom is None or not hasattr(obj.geom, 'contactPoint'):
                return None
            return Vector3(obj.geom.contactPoint)
        return Vector3(obj)

    def _unit(self):
        u = Vector3(0, 0, 0)
        u[self.axis] = 1
        return u

    def __call__(self, b):
        raise NotImplementedError('yade.post2d.Flatten is abstract: use AxisFlatten, CylinderFlatten or HelixFlatten')

    def planar(self, pos, vec):
        """Given position and vector value, project the vector value to the flat plane and return its 2 in-plane
        components."""
        raise NotImplementedError('yade.post2d.Flatten is abstract')

    def normal(self, pos, vec):
        """Given position and vector value, return lenght of the vector normal to the flat plane."""
        raise NotImplementedError('yade.post2d.Flatten is abstract')


class AxisFlatten(Flatten):
    """Projection to the plane normal to *axis*: the position with that component dropped."""

    def __init__(self, useRef=False, axis=2):
        """:param bool useRef: use reference positions rather than actual positions (only meaningful when operating
            on Bodies)
        :param {0,1,2} axis: axis normal to the plane; the return value will be simply position with this component
            dropped."""
        Flatten.__init__(self, useRef, axis)

    def _drop(self, v):
        return tuple(v[i] for i in range(3) if i != self.axis)

    def __call__(self, b):
        p = self._pos(b)
        return None if p is None else self._drop(p)

    def planar(self, pos, vec):
        """Given position and vector value, project the vector value to the flat plane and return its 2 in-plane
        components."""
        return self._drop(Vector3(vec))

    def normal(self, pos, vec):
        """Given position and vector value, return lenght of the vector normal to the flat plane."""
        return Vector3(vec)[self.axis]


class _Radial(Flatten):
    """The cylindrical frame about *axis* shared by CylinderFlatten and HelixFlatten."""

    def _frame(self, obj):
        """(radial unit vector, circumferential unit vector) at the position of *obj*."""
        p = self._pos(obj)
        ax = self._unit()
        radial = p - ax * p[self.axis]
        if radial.norm() == 0:
            raise ValueError('yade.post2d.%s: the point %s is on the axis, where the directions are undefined' % (type(self).__name__, p))
        radial = radial / radial.norm()
        return radial, ax.cross(radial)

    def planar(self, pos, vec):
        """Given position and vector value, project the vector value to the flat plane and return its 2 in-plane
        components (radial, axial)."""
        radial, _ = self._frame(pos)
        vec = Vector3(vec)
        return (radial.dot(vec), vec[self.axis])

    def normal(self, pos, vec):
        """Given position and vector value, return lenght of the vector normal to the flat plane (its
        circumferential component)."""
        _, circum = self._frame(pos)
        return circum.dot(Vector3(vec))


class CylinderFlatten(_Radial):
    """Class for converting 3d point to 2d based on projection onto plane from circle. The y-axis in the projection
    corresponds to the rotation axis; the x-axis is distance form the axis."""

    def __init__(self, useRef, axis=2):
        """:param bool useRef: use reference positions rather than actual positions
        :param {0,1,2} axis: axis of the cylinder"""
        Flatten.__init__(self, useRef, axis)

    def __call__(self, b):
        p = self._pos(b)
        if p is None:
            return None
        return ((p - self._unit() * p[self.axis]).norm(), p[self.axis])


class HelixFlatten(_Radial):
    """Class converting 3d point to 2d based on projection from helix. The y-axis in the projection corresponds to
    the rotation axis: a point at angle θ (about *axis*, from the next axis) and height h maps to (its distance from
    the axis, h - h_helix), where h_helix = periodStart + dH_dTheta·θ' is the height of the turn of the helix
    nearest to it, θ' = θ + 2πk its unwrapped angle; points with θ' outside *thetaRange* are discarded."""

    def __init__(self, useRef, thetaRange, dH_dTheta, axis=2, periodStart=0):
        """:param bool useRef: use reference positions rather than actual positions
        :param (ϑmin,ϑmax) thetaRange: bodies outside this range will be discarded
        :param float dH_dTheta: inclination of the spiral (per radian)
        :param {0,1,2} axis: axis of rotation of the spiral
        :param float periodStart: height of the spiral for zero angle"""
        Flatten.__init__(self, useRef, axis)
        if len(thetaRange) != 2 or not thetaRange[0] <= thetaRange[1]:
            raise ValueError('yade.post2d.HelixFlatten: thetaRange must be (thetaMin, thetaMax) with thetaMin <= thetaMax, not %r' % (thetaRange,))
        if dH_dTheta == 0:
            raise ValueError('yade.post2d.HelixFlatten: dH_dTheta must not be zero')
        self.thetaRange, self.dH_dTheta, self.periodStart = tuple(thetaRange), float(dH_dTheta), float(periodStart)

    def project(self, pos):
        """((r, h - h_helix), θ') of the point *pos* (see the class)."""
        p = Vector3(pos)
        a1, a2 = (self.axis + 1) % 3, (self.axis + 2) % 3
        theta = math.atan2(p[a2], p[a1]) % (2 * math.pi)
        turn = 2 * math.pi * self.dH_dTheta
        k = math.floor((p[self.axis] - self.periodStart - self.dH_dTheta * theta) / turn + 0.5)
        theta += 2 * math.pi * k
        return (math.hypot(p[a1], p[a2]), p[self.axis] - self.periodStart - self.dH_dTheta * theta), theta

    def __call__(self, b):
        p = self._pos(b)
        if p is None:
            return None
        xy, theta = self.project(p)
        return xy if self.thetaRange[0] <= theta <= self.thetaRange[1] else None


# ------------------------------------------------------------------ data

def _gather(extractor, flattener, intr, onlyDynamic, radius):
    """[(x, y, value, radius)] of the bodies/interactions kept; value is a float or a pair."""
    if not callable(extractor) or not callable(flattener):
        raise TypeError('yade.post2d.data: extractor and flattener must be callable')
    objs = [i for i in O.interactions] if intr else [b for b in O.bodies if b is not None]
    out = []
    for o in objs:
        if not intr and onlyDynamic and not o.dynamic:
            continue
        xy = flattener(o)
        if xy is None:
            continue
        val = extractor(o)
        if val is None:
            continue
        if isinstance(val, (int, float)):
            val = float(val)
        else:
            val = tuple(val)
            if len(val) == 3:
                val = tuple(flattener.planar(o, Vector3(val)))
            if len(val) != 2:
                raise ValueError('yade.post2d.data: the extractor must return a scalar, a 2- or 3-vector or None, not %r' % (val,))
            val = (float(val[0]), float(val[1]))
        if not intr and isinstance(o.shape, Sphere):
            r = o.shape.radius
        else:
            r = radius(o) if callable(radius) else radius
        out.append((float(xy[0]), float(xy[1]), val, float(r)))
    return out


def data(extractor, flattener, intr=False, onlyDynamic=True, stDev=None, relThreshold=3., perArea=0, div=(50, 50), margin=(0, 0), radius=1):
    """Filter all bodies/interactions, project them to 2d and extract required scalar value; return either discrete
    array of positions and values, or smoothed data, depending on whether the stDev value is specified.

    :param callable extractor: receives Body (or Interaction, if intr is True) instance, should return scalar, a
        2-tuple (vector fields) or None (to skip that body/interaction); a 3-vector is projected by flattener.planar
    :param callable flattener: post2d.Flatten instance, receiving body/interaction, returns its 2d coordinates or
        None (to skip that body/interaction)
    :param bool intr: operate on interactions rather than bodies
    :param bool onlyDynamic: skip all non-dynamic bodies
    :param float/None stDev: standard deviation for averaging, enables smoothing; None (default) means raw mode,
        where discrete points are returned
    :param float relThreshold: threshold for the gaussian weight function relative to stDev (smooth mode only)
    :param int perArea: if 1, compute weightedSum/weightedArea rather than weighted average
        (weightedSum/sumWeights); if 2, compute averages on subdivision elements (the sum of the values in a cell
        divided by its area), not using weight function
    :param (int,int) div: number of cells for the gaussian grid (smooth mode only)
    :param (float,float) margin: x,y margins around bounding box for data (smooth mode only)
    :param float/callable radius: Fallback value for radius (for raw plotting) for non-spherical bodies or
        interactions; if a callable, receives body/interaction and returns radius
    :return: dictionary with 'type' ('rawScalar', 'rawVector', 'smoothScalar' or 'smoothVector'), 'x', 'y',
        'bbox' ((xmin, ymin), (xmax, ymax)); raw data also 'radii'; scalar fields 'val', vector fields 'valX' and
        'valY'. Smooth data are on the grid: 'x' and 'y' the cell centers, the values arrays of shape (div[1], div[0]).
    """
    if perArea not in (0, 1, 2):
        raise ValueError('yade.post2d.data: perArea must be 0, 1 or 2, not %r' % (perArea,))
    pts = _gather(extractor, flattener, intr, onlyDynamic, radius)
    if not pts:
        raise ValueError('yade.post2d.data: no %s left after filtering (flattener and extractor returned None for all, '
                         'or none is dynamic)' % ('interaction' if intr else 'body'))
    vector = isinstance(pts[0][2], tuple)
    if any(isinstance(p[2], tuple) != vector for p in pts):
        raise ValueError('yade.post2d.data: the extractor returned both scalars and vectors')
    x = numpy.array([p[0] for p in pts])
    y = numpy.array([p[1] for p in pts])
    vals = numpy.array([p[2] for p in pts], dtype=float)
    bbox = ((float(x.min()), float(y.min())), (float(x.max()), float(y.max())))
    if stDev is None:
        d = {'type': 'rawVector' if vector else 'rawScalar', 'x': x, 'y': y, 'bbox': bbox,
             'radii': numpy.array([p[3] for p in pts])}
    else:
        if not stDev > 0 or not relThreshold > 0:
            raise ValueError('yade.post2d.data: stDev and relThreshold must be positive, not %r and %r' % (stDev, relThreshold))
        nx, ny = int(div[0]), int(div[1])
        if nx < 1 or ny < 1:
            raise ValueError('yade.post2d.data: div must be two positive numbers of cells, not %r' % (div,))
        lo = (bbox[0][0] - margin[0], bbox[0][1] - margin[1])
        hi = (bbox[1][0] + margin[0], bbox[1][1] + margin[1])
        bbox = (lo, hi)
        dx, dy = (hi[0] - lo[0]) / nx, (hi[1] - lo[1]) / ny
        gx, gy = lo[0] + dx * (numpy.arange(nx) + .5), lo[1] + dy * (numpy.arange(ny) + .5)
        cols = [_smooth(vals[:, k] if vector else vals, x, y, gx, gy, lo, (dx, dy), float(stDev), float(relThreshold), perArea)
                for k in ((0, 1) if vector else (None,))]
        d = {'type': 'smoothVector' if vector else 'smoothScalar', 'x': gx, 'y': gy, 'bbox': bbox}
        if perArea == 2:
            d['perArea'] = 2
    if vector:
        d['valX'], d['valY'] = (vals[:, 0], vals[:, 1]) if stDev is None else cols
    else:
        d['val'] = vals if stDev is None else cols[0]
    return d


def _smooth(v, x, y, gx, gy, lo, cell, stDev, relThreshold, perArea):
    """The values *v* at (x, y) on the grid of cell centers gx × gy: an array of shape (len(gy), len(gx))."""
    if perArea == 2:  # sum of the values in each cell over its area
        ix = numpy.clip(((x - lo[0]) / cell[0]).astype(int) if cell[0] > 0 else 0 * x.astype(int), 0, len(gx) - 1)
        iy = numpy.clip(((y - lo[1]) / cell[1]).astype(int) if cell[1] > 0 else 0 * y.astype(int), 0, len(gy) - 1)
        out = numpy.zeros((len(gy), len(gx)))
        numpy.add.at(out, (iy, ix), v)
        area = (cell[0] or 1.) * (cell[1] or 1.)
        return out / area
    # normalised 2d gaussian, cut off at relThreshold*stDev: each point adds to the cells within the cut-off only
    cut = relThreshold * stDev
    s, sw = numpy.zeros((len(gy), len(gx))), numpy.zeros((len(gy), len(gx)))
    for px, py, pv in zip(x, y, v):
        i0, i1 = numpy.searchsorted(gx, px - cut), numpy.searchsorted(gx, px + cut, side='right')
        j0, j1 = numpy.searchsorted(gy, py - cut), numpy.searchsorted(gy, py + cut, side='right')
        if i0 >= i1 or j0 >= j1:
            continue
        d2 = (gx[None, i0:i1] - px) ** 2 + (gy[j0:j1, None] - py) ** 2
        w = numpy.where(d2 <= cut ** 2, numpy.exp(-d2 / (2 * stDev ** 2)) / (2 * math.pi * stDev ** 2), 0.)
        s[j0:j1, i0:i1] += w * pv
        sw[j0:j1, i0:i1] += w
    if perArea == 1:  # the weighted sum over the integral of the weight function (a value per unit area)
        return s / (1 - math.exp(-relThreshold ** 2 / 2))
    with numpy.errstate(invalid='ignore', divide='ignore'):
        return numpy.where(sw > 0, s / numpy.where(sw > 0, sw, 1), numpy.nan)


# ------------------------------------------------------------------ plot

def plot(data, axes=None, alpha=.5, clabel=True, cbar=False, aspect='equal', **kw):
    """Given output from post2d.data, plot the scalar as discrete or smooth plot.

    For raw discrete data, plot filled circles with radii of particles, colored by the scalar value. For smooth
    discrete data, plot image with optional contours and contour labels. For vector data (raw or smooth), plot
    quiver (vector field), with arrows colored by the magnitude.

    :param axes: matplotlib.axes instance where the figure will be plotted; if None, will be created from scratch.
    :param data: value returned by post2d.data
    :param bool clabel: show contour labels (smooth mode only), or annotate cells with numbers inside (with perArea==2)
    :param bool cbar: show colorbar (equivalent to calling pylab.colorbar(mappable) on the returned mappable)
    :return: tuple of (axes, mappable); mappable can be used in further calls to pylab.colorbar.
    """
    if not isinstance(data, dict) or data.get('type') not in ('rawScalar', 'rawVector', 'smoothScalar', 'smoothVector'):
        raise ValueError('yade.post2d.plot: data must be the dictionary returned by post2d.data')
    import matplotlib.pyplot as pyplot
    if axes is None:
        axes = pyplot.gca()
    t = data['type']
    if t == 'rawScalar':
        from matplotlib.collections import PatchCollection
        from matplotlib.patches import Circle
        coll = PatchCollection([Circle((x, y), r) for x, y, r in zip(data['x'], data['y'], data['radii'])], alpha=alpha, **kw)
        coll.set_array(numpy.asarray(data['val']))
        axes.add_collection(coll)
        (x0, y0), (x1, y1) = data['bbox']
        rmax = float(numpy.max(data['radii']))
        axes.set_xlim(x0 - rmax, x1 + rmax)
        axes.set_ylim(y0 - rmax, y1 + rmax)
        mappable = coll
    elif t in ('rawVector', 'smoothVector'):
        x, y = (data['x'], data['y']) if t == 'rawVector' else numpy.meshgrid(data['x'], data['y'])
        mappable = axes.quiver(x, y, data['valX'], data['valY'], numpy.hypot(data['valX'], data['valY']), **kw)
    else:
        (x0, y0), (x1, y1) = data['bbox']
        mappable = axes.imshow(data['val'], extent=(x0, x1, y0, y1), origin='lower', aspect=aspect, **kw)
        if clabel and data.get('perArea') == 2:
            for j, yy in enumerate(data['y']):
                for i, xx in enumerate(data['x']):
                    axes.text(xx, yy, '%g' % data['val'][j][i], ha='center', va='center')
        elif clabel and numpy.isfinite(data['val']).any():
            ct = axes.contour(data['x'], data['y'], data['val'], colors='k', linewidths=.5)
            axes.clabel(ct)
    axes.set_aspect(aspect)
    if cbar:
        pyplot.colorbar(mappable, ax=axes)
    return axes, mappable
