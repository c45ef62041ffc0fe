"""Module containing utility functions for plotting inside yade. See examples/simple-scene/simple-scene-plot.py or
examples/concrete/uniax.py for example of usage.

History of values is kept in :data:`data` (added with :func:`addData`); :data:`plots` says what to plot against what,
and :func:`plot` draws it with matplotlib (reachable as ``yade.plot.matplotlib``).

Choices made where the documentation leaves things open
-------------------------------------------------------

* Without a display (no ``DISPLAY``/``WAYLAND_DISPLAY``, e.g. ``yade -n``) matplotlib is switched to the Agg backend
  when this module is imported; ``plot()`` then builds the figures but shows nothing and returns None.
  With a display, ``plot()`` opens the figures in interactive mode and a matplotlib timer (running in the GUI event
  loop, i.e. while the prompt waits for input) refreshes them every :data:`liveInterval` seconds when new data were
  added and :data:`live` is True; :data:`autozoom` rescales the axes at each refresh. ``setLiveForceAlwaysUpdate``
  only records the flag (the refresh never runs concurrently with the simulation's Python code here).
* ``plot(noShow=True)`` returns a single Figure when there is one (always the case with ``subPlots=True``, where all
  plots are subplots of one figure in a grid of ``round(sqrt(n))`` rows), a list of Figures otherwise.
* y-specs are evaluated at plot time: names, ``(name, fmt)``, ``None`` (switch to the right axis), callables (called,
  their result lists names) and dict-likes (their keys). A ``'name=expression'`` spec plots the column ``name``.
  Columns missing from :data:`data` give empty lines. Plotting an x key of ``None`` y-specs shows the last image
  of ``imgData[key]`` (a list of image file names).
* ``addData`` expands Vector2/Vector3 (``_x``, ``_y``, ``_z``), Vector2i/Vector3i likewise and Matrix3 (``_xx`` …
  ``_zz``, row by row) into float columns; other values are stored as given.
* ``saveDataTxt``: with ``vars=None`` all columns of :data:`data` are saved, sorted by name. Each ``headers`` item
  gives a line ``# key=\\tvalue`` first; then the column line is ``'# '`` followed by the names separated by two tabs
  (``'\\t\\t'``: still tab-separated, and what the original wrote), then one line per row with the values (``str()``,
  so missing values are ``nan``) separated by one tab. Names ending in ``.bz2``/``.gz`` are compressed.
* ``saveGnuplot`` writes ``baseName.data.bz2`` (all columns) and ``baseName.gnuplot``; the data file is referred to
  by its name without directory (``plot "< bzcat name.data.bz2" ...``), so gnuplot is run from that directory. The
  title of each line is ``'← y(x)'`` (left axis) or ``'→ y(x)'`` (right axis, ``axes x1y2``). The default terminal is
  ``wxt`` (the signature) rather than ``x11`` (the text). ``timestamp`` appends ``_YYYYMMDD_HH:MM``.
* ``savePlotSequence`` writes ``fileBase-NNNNN.png`` frames (one per ``stride`` rows, the data up to that row), plus
  ``fileBase-title.png`` repeated ``titleFrames`` times when ``title`` is given, and repeats the last frame
  ``lastFrames`` times; it returns the list of file names (with the repetitions).
"""
import math
import os
import sys
import warnings

import matplotlib


def _hasDisplay():
    return bool(os.environ.get('DISPLAY') or os.environ.get('WAYLAND_DISPLAY'))


if not _hasDisplay():
    try:
        matplotlib.use('Agg', force=True)
    except Exception:  # pragma: no cover
        pass

_nan = float('nan')

data = {}
"""Global dictionary containing all data values, common for all plots, in the form {'name':[value,...],...}. Data
should be added using plot.addData function. All [value,...] columns have the same length, they are padded with
NaN if unspecified."""
plots = {}
"""dictionary x-name -> (yspec,...), where yspec is either y-name or (y-name,'line-specification'). If (yspec,...) is
None, then the plot has meaning of image, which will be taken from respective field of plot.imgData."""
labels = {}
"""Dictionary converting names in data to human-readable names (TeX names, for instance); if a variable is not
specified, it is left untranslated."""
imgData = {}
"""Image data: name -> list of image file names (the last existing one is shown)."""
live = True
"""Enable/disable live plot updating."""
liveInterval = 1
"""Interval for the live plot updating, in seconds."""
autozoom = True
"""Enable/disable automatic plot rezooming after data update."""
scientific = True
"""Use scientific notation for the axes' tick labels when the numbers are large or small."""

_forceLiveUpdate = False
_dataVersion = 0       # incremented whenever data change
_live = None           # the live figures: dict(figs=[...], subplots=[...], timer=..., version=...)


# ----------------------------------------------------------------------------------------------------------------
# data
# ----------------------------------------------------------------------------------------------------------------
def _touch():
    global _dataVersion
    _dataVersion += 1


def reset():
    """Reset all plot-related variables (data, plots, labels)"""
    global data, plots, labels, imgData
    data, plots, labels, imgData = {}, {}, {}, {}
    _touch()


def resetData():
    """Reset all plot data; keep plots and labels intact."""
    global data
    data = {}
    _touch()


def _numRows():
    return max([len(v) for v in data.values()] + [0])


def _pad():
    """Pad all columns with nan to the same length."""
    n = _numRows()
    for v in data.values():
        if len(v) < n:
            v.extend([_nan] * (n - len(v)))
    return n


def splitData():
    """Make all plots discontinuous at this point (adds nan's to all data fields)"""
    addData({})


def reverseData():
    """Reverse yade.plot.data order.

    Useful for tension-compression test, where the initial (zero) state is loaded and, to make data continuous, last
    part must *end* in the zero state.
    """
    for k in data:
        data[k].reverse()
    _touch()


def _expand(name, val):
    """Split vector/matrix values into component columns."""
    try:
        from yade.minieigenHP import Matrix3, Vector2, Vector2i, Vector3, Vector3i
    except ImportError:  # pragma: no cover
        return [(name, val)]
    if isinstance(val, Matrix3):
        return [(name + '_' + 'xyz'[i] + 'xyz'[j], float(val[i, j])) for i in range(3) for j in range(3)]
    if isinstance(val, (Vector3, Vector2)):
        return [(name + '_' + 'xyz'[i], float(val[i])) for i in range(len(val))]
    if isinstance(val, (Vector3i, Vector2i)):
        return [(name + '_' + 'xyz'[i], int(val[i])) for i in range(len(val))]
    return [(name, val)]


def addData(*d_in, **kw):
    """Add data from arguments name1=value1,name2=value2 to yade.plot.data. (the old {'name1':value1,'name2':value2}
    is deprecated, but still supported)

    New data will be padded with nan's, unspecified data will be nan (nan's don't appear in graphs). This way, equal
    length of all data is assured so that they can be plotted one against any other.

    >>> from yade import plot
    >>> from pprint import pprint
    >>> plot.resetData()
    >>> plot.addData(a=1)
    >>> plot.addData(b=2)
    >>> plot.addData(a=3,b=4)
    >>> pprint(plot.data)
    {'a': [1, nan, 3], 'b': [nan, 2, 4]}

    Some sequence types can be given to addData; they will be saved in synthesized columns for individual components.

    >>> plot.resetData()
    >>> plot.addData(c=Vector3(5,6,7),d=Matrix3(8,9,10, 11,12,13, 14,15,16))
    >>> pprint(plot.data)
    {'c_x': [5.0],
     'c_y': [6.0],
     'c_z': [7.0],
     'd_xx': [8.0],
     'd_xy': [9.0],
     'd_xz': [10.0],
     'd_yx': [11.0],
     'd_yy': [12.0],
     'd_yz': [13.0],
     'd_zx': [14.0],
     'd_zy': [15.0],
     'd_zz': [16.0]}
    """
    d = {}
    for dd in d_in:
        if dd is None:
            continue
        d.update(dict(dd))
    d.update(kw)
    row = {}
    for name, val in d.items():
        for n, v in _expand(str(name), val):
            row[n] = v
    n = _pad()
    for name in row:
        if name not in data:
            data[name] = [_nan] * n
    for name, col in data.items():
        col.append(row.get(name, _nan))
    _touch()


def _splitNameExpr(s):
    """'name=expr' -> (name, expr); a plain expression is its own name. '==', '<=', '>=', '!=' are not assignments."""
    s = s.strip()
    i = 0
    while True:
        i = s.find('=', i)
        if i < 0:
            return s, s
        prev = s[i - 1] if i > 0 else ''
        nxt = s[i + 1] if i + 1 < len(s) else ''
        if nxt == '=':
            i += 2
            continue
        if prev in '<>!=':
            i += 1
            continue
        name = s[:i].strip()
        if name:
            return name, s[i + 1:].strip()
        return s, s


def _isDictLike(o):
    return not isinstance(o, (str, bytes)) and hasattr(o, 'keys') and hasattr(o, '__getitem__')


def _callerNamespace(depth=2):
    try:
        f = sys._getframe(depth)
        g, l = dict(f.f_globals), dict(f.f_locals)
    except Exception:
        g, l = {}, {}
    main = sys.modules.get('__main__')
    ns = {}
    import math as _math
    ns.update({k: getattr(_math, k) for k in dir(_math) if not k.startswith('_')})
    if main is not None:
        ns.update(main.__dict__)
    ns.update(g)
    ns.update(l)
    try:
        import yade
        ns.setdefault('yade', yade)
        ns.setdefault('O', yade.O)
    except Exception:  # pragma: no cover
        pass
    return ns


def addAutoData():
    """Add data by evaluating contents of plot.plots. Expressions rasing exceptions will be handled gracefully, but
    warning is printed for each.

    >>> from yade import plot
    >>> from pprint import pprint
    >>> O.reset()
    >>> plot.resetData()
    >>> plot.plots={'O.iter':('O.time',None,'numParticles=len(O.bodies)')}
    >>> plot.addAutoData()
    >>> pprint(plot.data)
    {'O.iter': [0], 'O.time': [0.0], 'numParticles': [0]}

    Note that each item in plot.plots can be

    - an expression to be evaluated (using the eval builtin);
    - name=expression string, where name will appear as label in plots, and expression will be evaluated each time;
    - a dictionary-like object – current keys are labels of plots and current values are added to plot.data. The
      contents of the dictionary can change over time, in which case new lines will be created as necessary.
    """
    ns = _callerNamespace()
    d = {}

    def evalStr(s):
        name, expr = _splitNameExpr(s)
        if name in d:  # e.g. the x column shared by 'i' and ' i' keys
            return
        try:
            d[name] = eval(expr, ns)
        except Exception as e:
            print('WARN: plot.addAutoData: error evaluating %r: %s: %s' % (expr, type(e).__name__, e))

    def evalSpec(s):
        if s is None:
            return
        if isinstance(s, str):
            evalStr(s)
        elif _isDictLike(s):
            for k in list(s.keys()):
                d[k] = s[k]
        elif callable(s):
            owner = getattr(s, '__self__', None)
            try:
                names = list(s())
            except Exception as e:
                print('WARN: plot.addAutoData: error calling %r: %s' % (s, e))
                return
            for k in names:
                if owner is not None and _isDictLike(owner):
                    d[k] = owner[k]
                else:
                    evalStr(k)
        elif isinstance(s, (tuple, list)) and len(s) >= 1:
            evalSpec(s[0])
    for x, ys in list(plots.items()):
        evalStr(x)
        if ys is None:
            continue
        for y in ys:
            evalSpec(y)
    addData(d)


# ----------------------------------------------------------------------------------------------------------------
# text output
# ----------------------------------------------------------------------------------------------------------------
def _openW(fileName):
    if fileName.endswith('.bz2'):
        import bz2
        return bz2.open(fileName, 'wt')
    if fileName.endswith('.gz'):
        import gzip
        return gzip.open(fileName, 'wt')
    return open(fileName, 'w')


def saveDataTxt(fileName, vars=None, headers=None):
    """Save plot data into a (optionally compressed) text file. The first line contains a comment (starting with #)
    giving variable name for each of the columns. This format is suitable for being loaded for further processing
    (outside yade) with numpy.genfromtxt function, which recognizes those variable names (creating numpy array with
    named entries) and handles decompression transparently.

    >>> from yade import plot
    >>> from pprint import pprint
    >>> plot.reset()
    >>> plot.addData(a=1,b=11,c=21,d=31)    # add some data here
    >>> plot.addData(a=2,b=12,c=22,d=32)
    >>> pprint(plot.data)
    {'a': [1, 2], 'b': [11, 12], 'c': [21, 22], 'd': [31, 32]}
    >>> plot.saveDataTxt('/tmp/dataFile.txt.tar.gz',vars=('a','b','c'))
    >>> import numpy
    >>> d=numpy.genfromtxt('/tmp/dataFile.txt.tar.gz',dtype=None,names=True)
    >>> d['a']
    array([1, 2])
    >>> d['b']
    array([11, 12])
    >>> import os # cleanup
    >>> os.remove('/tmp/dataFile.txt.tar.gz')

    :param fileName: file to save data to; if it ends with .bz2 / .gz, the file will be compressed using bzip2 / gzip.
    :param vars: Sequence (tuple/list/set) of variable names to be saved. If None (default), all variables in
        plot.data are saved (sorted by name).
    :param headers: Set of parameters to write on header (a dict; one '# key=<tab>value' line each)
    """
    if vars is None:
        vars = sorted(data.keys())
    vars = list(vars)
    for v in vars:
        if v not in data:
            raise KeyError('saveDataTxt: no such variable in plot.data: %r' % (v,))
    n = max([len(data[v]) for v in vars] + [0])
    with _openW(fileName) as f:
        if headers:
            items = headers.items() if hasattr(headers, 'items') else headers
            for k, v in items:
                f.write('# %s=\t%s\n' % (k, v))
        f.write('# ' + '\t\t'.join(vars) + '\n')
        for i in range(n):
            f.write('\t'.join(str(data[v][i]) if i < len(data[v]) else 'nan' for v in vars) + '\n')


def _specNames(ys):
    """Expand y-specs: return (left, right) lists of (name, fmt), or None for an image plot."""
    if ys is None:
        return None
    if isinstance(ys, (str, dict)) or callable(ys) or _isDictLike(ys):
        ys = (ys,)
    left, right = [], []
    side = left
    for y in ys:
        if y is None:
            side = right
        elif isinstance(y, str):
            side.append((_splitNameExpr(y)[0], ''))
        elif _isDictLike(y):
            side.extend((str(k), '') for k in list(y.keys()))
        elif callable(y):
            try:
                names = list(y())
            except Exception as e:
                warnings.warn('plot: error calling y-spec %r: %s' % (y, e))
                names = []
            side.extend((_splitNameExpr(str(k))[0], '') for k in names)
        elif isinstance(y, (tuple, list)) and len(y) == 2 and isinstance(y[0], str) and isinstance(y[1], str):
            side.append((_splitNameExpr(y[0])[0], y[1]))
        elif isinstance(y, (tuple, list)) and len(y) == 1:
            sub = _specNames(y)
            left_ = sub[0] if sub else []
            side.extend(left_)
        else:
            raise ValueError('plot: invalid y-specification %r' % (y,))
    return left, right


def _xName(x):
    return _splitNameExpr(x)[0]


def saveGnuplot(baseName, term='wxt', extension=None, timestamp=False, comment=None, title=None, varData=False):
    """Save data added with plot.addData into (compressed) file and create .gnuplot file that attempts to mimick
    plots specified with plot.plots.

    :param baseName: used for creating baseName.gnuplot (command file for gnuplot), associated baseName.data.bz2
        (data) and output files (if applicable) in the form baseName.[plot number].extension
    :param term: specify the gnuplot terminal; defaults to wxt, in which case gnuplot will draw persistent windows to
        screen and terminate; other useful terminals are png, cairopdf and so on
    :param extension: extension for baseName defaults to terminal name; fine for png for example; if you use
        cairopdf, you should also say extension='pdf' however
    :param bool timestamp: append numeric time to the basename
    :param bool varData: whether file to plot will be declared as variable or be in-place in the plot expression
    :param comment: a user comment (may be multiline) that will be embedded in the control file
    :param title: title of the plots
    :returns: name of the gnuplot file created.
    """
    import time
    if timestamp:
        baseName += time.strftime('_%Y%m%d_%H:%M')
    baseNameNoPath = os.path.basename(baseName)
    vars = sorted(data.keys())
    saveDataTxt(baseName + '.data.bz2', vars=vars)
    if not extension:
        extension = term
    dataRef = '"< bzcat %s.data.bz2"' % baseNameNoPath
    with open(baseName + '.gnuplot', 'w') as f:
        f.write('#!/usr/bin/env gnuplot\n#\n')
        try:
            import yade
            sid = yade.O.tags['id']
        except Exception:
            sid = ''
        f.write('# created %s (%s)\n#\n' % (time.asctime(), sid))
        if comment:
            for line in str(comment).split('\n'):
                f.write('# ' + line + '\n')
            f.write('#\n')
        if varData:
            f.write('dataFile=%s\n' % dataRef)
            dataRef = 'dataFile'
        i = 0
        for x, ys in plots.items():
            spec = _specNames(ys)
            if spec is None:
                continue  # images are not exported
            xn = _xName(x)
            if xn not in vars:
                warnings.warn('saveGnuplot: x variable %r is not in plot.data, plot skipped.' % xn)
                continue
            left, right = spec
            if term in ('wxt', 'x11', 'qt', 'aqua'):
                f.write('set term %s %d persist\n' % (term, i))
            else:
                f.write("set term %s; set output '%s.%d.%s'\n" % (term, baseNameNoPath, i, extension))
            xl = labels.get(xn, xn)
            f.write("set xlabel '%s'\n" % xl)
            f.write('set grid\n')
            f.write("set datafile missing 'nan'\n")
            if title:
                f.write("set title '%s'\n" % title)
            f.write("set ylabel '%s'\n" % ','.join(labels.get(n, n) for n, _ in left))
            if right:
                f.write("set y2label '%s'\n" % ','.join(labels.get(n, n) for n, _ in right))
                f.write('set y2tics\n')
            items = []
            for lst, arrow, axes in ((left, '←', ''), (right, '→', ' axes x1y2')):
                for n, _fmt in lst:
                    if n not in vars:
                        warnings.warn('saveGnuplot: y variable %r is not in plot.data, line skipped.' % n)
                        continue
                    items.append('%s using %d:%d title \'%s %s(%s)\' with lines%s' % (
                        dataRef, vars.index(xn) + 1, vars.index(n) + 1, arrow, labels.get(n, n), xl, axes))
            if items:
                f.write('plot ' + ',\\\n\t'.join(items) + '\n')
            i += 1
    return baseName + '.gnuplot'


# ----------------------------------------------------------------------------------------------------------------
# figures
# ----------------------------------------------------------------------------------------------------------------
def _column(name, upto=None):
    col = data.get(name)
    if col is None:
        return []
    return col if upto is None else col[:upto]


def _numeric(seq):
    out = []
    for v in seq:
        try:
            out.append(float(v))
        except (TypeError, ValueError):
            out.append(_nan)
    return out


class _SubPlot(object):
    """One plot (an x key of plots): its axes, lines and the specs to re-expand."""

    def __init__(self, fig, ax, x, ys):
        self.fig, self.ax, self.x, self.ys = fig, ax, x, ys
        self.ax2 = None
        self.lines = []  # (line, name)
        self.names = None
        self.image = None

    def draw(self, upto=None):
        ax = self.ax
        xn = _xName(self.x)
        spec = _specNames(self.ys)
        if spec is None:
            self.names = None
            ax.clear()
            files = [f for f in imgData.get(xn, []) if os.path.exists(f)]
            if files:
                from matplotlib import image as mpimg
                ax.imshow(mpimg.imread(files[-1]))
            ax.set_axis_off()
            ax.set_title(labels.get(xn, xn))
            return
        left, right = spec
        self.names = (tuple(left), tuple(right))
        ax.clear()
        if self.ax2 is not None:
            self.ax2.clear()
        self.lines = []
        colors = [c.get('color') for c in matplotlib.rcParams['axes.prop_cycle']] or [None]
        xs = _numeric(_column(xn, upto))
        ci = 0
        for side, lst in ((0, left), (1, right)):
            if not lst:
                continue
            if side == 1 and self.ax2 is None:
                self.ax2 = ax.twinx()
            a = ax if side == 0 else self.ax2
            for n, fmt in lst:
                ys = _numeric(_column(n, upto))
                m = min(len(xs), len(ys))
                kw = {'label': labels.get(n, n)}
                if not fmt or not any(ch in fmt for ch in 'bgrcmykw') and 'C' not in fmt:
                    kw['color'] = colors[ci % len(colors)]
                    ci += 1
                line, = (a.plot(xs[:m], ys[:m], fmt, **kw) if fmt else a.plot(xs[:m], ys[:m], **kw))
                self.lines.append((line, n))
            a.set_ylabel(', '.join(labels.get(n, n) for n, _ in lst))
            a.legend(loc='upper left' if side == 0 else 'upper right', fontsize='small')
            a.grid(side == 0)
            if scientific:
                try:
                    a.ticklabel_format(style='sci', scilimits=(-3, 4), axis='both')
                except Exception:
                    pass
        ax.set_xlabel(labels.get(xn, xn))

    def refresh(self):
        """Update the line data; redraw completely if the expanded names changed."""
        spec = _specNames(self.ys)
        if spec is None or self.names is None or (tuple(spec[0]), tuple(spec[1])) != self.names:
            self.draw()
            return
        xs = _numeric(_column(_xName(self.x)))
        for line, n in self.lines:
            ys = _numeric(_column(n))
            m = min(len(xs), len(ys))
            line.set_data(xs[:m], ys[:m])
        if autozoom:
            for a in (self.ax, self.ax2):
                if a is not None:
                    a.relim()
                    a.autoscale_view()


def _layout(n):
    rows = max(1, int(round(math.sqrt(n))))
    cols = int(math.ceil(n / float(rows)))
    return rows, cols


def _buildFigures(subPlots, newFigure, upto=None):
    """Create the figures for plots; return (figs, subplots)."""
    keys = list(plots.keys())
    figs, subs = [], []
    if not keys:
        fig = newFigure()
        figs.append(fig)
        return figs, subs
    if subPlots:
        fig = newFigure()
        rows, cols = _layout(len(keys))
        for i, x in enumerate(keys):
            ax = fig.add_subplot(rows, cols, i + 1)
            subs.append(_SubPlot(fig, ax, x, plots[x]))
        figs.append(fig)
    else:
        for x in keys:
            fig = newFigure()
            ax = fig.add_subplot(1, 1, 1)
            subs.append(_SubPlot(fig, ax, x, plots[x]))
            figs.append(fig)
    for s in subs:
        s.draw(upto)
    for f in figs:
        try:
            f.tight_layout()
        except Exception:
            pass
    return figs, subs


def _liveTick():
    global _live
    lv = _live
    if lv is None:
        return
    try:
        if lv['timer'] is not None:
            lv['timer'].interval = max(10, int(1000 * liveInterval))
    except Exception:
        pass
    if not (live or _forceLiveUpdate) or lv['version'] == _dataVersion:
        return
    lv['version'] = _dataVersion
    for s in lv['subplots']:
        try:
            s.refresh()
        except Exception as e:  # never let a refresh error kill the timer
            warnings.warn('plot: live update failed: %s' % e)
    for f in lv['figs']:
        try:
            f.canvas.draw_idle()
        except Exception:
            pass


def _closeLive():
    global _live
    if _live is None:
        return
    import matplotlib.pyplot as plt
    try:
        if _live['timer'] is not None:
            _live['timer'].stop()
    except Exception:
        pass
    for f in _live['figs']:
        try:
            plt.close(f)
        except Exception:
            pass
    _live = None


def plot(noShow=False, subPlots=True):
    """Do the actual plot, which is either shown on screen (and nothing is returned: if noShow is False) or, if
    noShow is True, returned as matplotlib's Figure object or list of them.

    You can use

    >>> from yade import plot
    >>> plot.resetData()
    >>> plot.plots={'foo':('bar',)}
    >>> plot.plot(noShow=True).savefig('someFile.pdf')
    >>> import os
    >>> os.path.exists('someFile.pdf')
    True
    >>> os.remove('someFile.pdf')

    to save the figure to file automatically.

    Note: For backwards compatibility reasons, noShow option will return list of figures for multiple figures but a
    single figure (rather than list with 1 element) if there is only 1 figure.
    """
    global _live
    if noShow:
        from matplotlib.figure import Figure
        figs, _subs = _buildFigures(subPlots, lambda: Figure())
        return figs[0] if len(figs) == 1 else figs
    import matplotlib.pyplot as plt
    _closeLive()
    interactive = _hasDisplay() and matplotlib.get_backend().lower() not in ('agg', 'pdf', 'ps', 'svg', 'cairo', 'template')
    if not interactive:
        # nowhere to show the figures: build them (so that errors in plots show up) and let them go
        from matplotlib.figure import Figure
        _buildFigures(subPlots, lambda: Figure())
        return None
    try:
        plt.ion()
        figs, subs = _buildFigures(subPlots, lambda: plt.figure())
        timer = figs[0].canvas.new_timer(interval=max(10, int(1000 * liveInterval)))
        timer.add_callback(_liveTick)
        _live = dict(figs=figs, subplots=subs, timer=timer, version=_dataVersion)
        timer.start()
        for f in figs:
            f.show()
        plt.pause(0.001)
    except Exception as e:
        warnings.warn('plot: cannot show the figures (%s: %s)' % (type(e).__name__, e))
    return None


def setLiveForceAlwaysUpdate(forceLiveUpdate):
    """The plot.liveInterval and plot.live control live refreshing of the plot during calculations. Use
    yade.plot.setLiveForceAlwaysUpdate(True) if you want calculations to PAUSE during the plot updates. This function
    returns current bool value of forced updates if the call was a success, otherwise it returns a str with
    explanation why it failed."""
    global _forceLiveUpdate
    _forceLiveUpdate = bool(forceLiveUpdate)
    return _forceLiveUpdate


def savePlotSequence(fileBase, stride=1, imgRatio=(5, 7), title=None, titleFrames=20, lastFrames=30):
    """Save sequence of plots, each plot corresponding to one line in history. It is especially meant to be used for
    utils.makeVideo.

    :param stride: only consider every stride-th line of history (default creates one frame per each line)
    :param title: Create title frame, where lines of title are separated with newlines (\\n) and optional subtitle
        is separated from title by double newline.
    :param int titleFrames: Create this number of frames with title (by repeating its filename), determines how long
        the title will stand in the movie.
    :param int lastFrames: Repeat the last frame this number of times, so that the movie does not end abruptly.
    :returns: List of filenames with consecutive frames.
    """
    from matplotlib.figure import Figure
    stride = max(1, int(stride))
    ret = []
    size = (imgRatio[1], imgRatio[0]) if imgRatio else None
    if title:
        fig = Figure(figsize=size)
        parts = title.split('\n\n', 1)
        fig.text(.5, .6, parts[0], ha='center', va='center', fontsize=20)
        if len(parts) > 1:
            fig.text(.5, .35, parts[1], ha='center', va='center', fontsize=14)
        fn = fileBase + '-title.png'
        fig.savefig(fn)
        ret += [fn] * int(titleFrames)
    n = _pad()
    frame = 0
    last = None
    for i in range(stride, n + stride, stride):
        upto = min(i, n)
        figs, _subs = _buildFigures(True, lambda: Figure(figsize=size), upto=upto)
        fn = '%s-%05d.png' % (fileBase, frame)
        figs[0].savefig(fn)
        ret.append(fn)
        last = fn
        frame += 1
        if upto == n:
            break
    if last is not None:
        ret += [last] * int(lastFrames)
    return ret
