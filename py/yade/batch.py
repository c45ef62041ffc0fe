"""The job's side of ``yade-batch``: progress reports to the batch and the results it stores.

When ``yade`` runs as a job of ``yade-batch``, the environment variable ``YADE_BATCH_REPORT`` holds a path prefix
in a directory owned by the batch. :mod:`yade.runtime` then starts a daemon thread (:func:`_startReporter`) which

* every second writes ``<prefix>.progress.json``: iteration, speed, numbers of bodies and interactions, …
* every ``YADE_BATCH_PLOT_UPDATE`` seconds (default 5), if :data:`yade.plot.data` grew, writes ``<prefix>.plot.json``
  (the data, thinned to at most 2000 rows, and the :data:`yade.plot.plots` specification) for the status page and as
  the job's last known data should it be killed;
* at exit (:func:`_finalReport`, called by the executable before the interpreter goes away) writes
  ``<prefix>.result.json``: the whole final :data:`yade.plot.data`, :data:`results`, the last progress and ``O.tags``.

Files are written to a temporary name and renamed, so the batch never reads half a file. Nothing here may make
the job fail: every error is swallowed (a batch that has gone away simply gets no reports).

A script can hand extra results to the batch's database::

    from yade import batch
    batch.report(porosity=0.38, peakForce=1.2e6)    # or batch.results['porosity'] = 0.38

The values must be numbers, strings, lists or dicts of those (other objects are stored as their ``str``).
"""
import json
import math
import os
import sys
import threading
import time

results = {}
"""Values a script reports to the batch (stored in the database's ``jobs.results`` and ``job_results``)."""

_prefix = None
_thread = None
_final = False
_lastPlotRows = -1
MAX_PLOT_ROWS = 2000


def report(**kw):
    """Add values to :data:`results`; they are saved in the batch's database when the job ends."""
    results.update(kw)


def inBatch():
    """Whether this process is a job of yade-batch that reports to it."""
    return bool(os.environ.get('YADE_BATCH_REPORT'))


def _clean(v):
    """A JSON-safe version of v: non-finite floats become None, unknown objects their float or str."""
    if v is None or isinstance(v, (bool, str)):
        return v
    if isinstance(v, int):
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {str(k): _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    try:
        f = float(v)
        return f if math.isfinite(f) else None
    except Exception:
        pass
    try:
        return [_clean(x) for x in v]
    except Exception:
        return str(v)


def _write(suffix, obj):
    path = _prefix + suffix
    tmp = path + '.tmp%d' % os.getpid()
    with open(tmp, 'w') as f:
        json.dump(obj, f, allow_nan=False, separators=(',', ':'))
    os.replace(tmp, path)


def _progress():
    from yade import O
    d = {'pid': os.getpid(), 'wall': time.time()}
    for k, get in (('iter', lambda: O.iter), ('stopAtIter', lambda: O.stopAtIter), ('stopAtTime', lambda: O.stopAtTime),
                   ('speed', lambda: O.speed),
                   ('time', lambda: O.time), ('dt', lambda: O.dt), ('realtime', lambda: O.realtime),
                   ('running', lambda: O.running), ('bodies', lambda: len(O.bodies)),
                   ('interactions', lambda: len(O.interactions))):
        try:
            d[k] = _clean(get())
        except Exception:
            d[k] = None
    # O.speed drops to 0 once the simulation stops: keep the last real speed
    global _lastSpeed
    if d.get('speed'):
        _lastSpeed = d['speed']
    elif _lastSpeed is not None:
        d['speed'] = _lastSpeed
    return d


_lastSpeed = None


def _plotSnapshot(maxRows=None):
    """(rows, {'data': …, 'plots': …}) of yade.plot, or (0, None) when the script does not use it."""
    plot = sys.modules.get('yade.plot')
    if plot is None:
        return 0, None
    data = dict(plot.data)  # a shallow copy; the columns are lists the script may be appending to
    rows = max((len(c) for c in data.values()), default=0)
    if rows == 0:
        return 0, None
    step = 1
    if maxRows and rows > maxRows:
        step = int(math.ceil(rows / float(maxRows)))
    cols = {}
    for k, col in data.items():
        col = list(col)
        sel = col[::step]
        if step > 1 and col and (len(col) - 1) % step:
            sel.append(col[-1])
        cols[str(k)] = _clean(sel)
    spec = {}
    try:
        for x, ys in list(plot.plots.items()):
            if x is None:
                continue
            s = plot._specNames(ys)
            if s is None:
                continue
            left, right = s
            spec[str(plot._xName(x))] = {'left': [n for n, _ in left], 'right': [n for n, _ in right]}
    except Exception:
        pass
    return rows, {'data': cols, 'plots': spec, 'rows': rows, 'step': step}


def _tick(plotEvery, state):
    global _lastPlotRows
    _write('.progress.json', _progress())
    now = time.time()
    if now - state['plot'] >= plotEvery:
        state['plot'] = now
        try:
            rows, snap = _plotSnapshot(MAX_PLOT_ROWS)
        except RuntimeError:  # the script changed plot.data while we copied it: next time
            rows, snap = _lastPlotRows, None
        if snap is not None and rows != _lastPlotRows:
            _write('.plot.json', snap)
            _lastPlotRows = rows


def _loop(period, plotEvery):
    state = {'plot': 0.}
    stopFile = _prefix + '.stop'
    while not _final:
        try:
            _tick(plotEvery, state)
        except Exception:
            pass
        # the batch asks a job to stop (Ctrl-C of the batch) by creating <prefix>.stop
        t0 = time.time()
        while time.time() - t0 < period and not _final:
            if os.path.exists(stopFile):
                _stopRequested()
                return
            time.sleep(0.1)


def _stopRequested():
    """The batch is stopping: save what there is and end the process (the batch reports it as interrupted)."""
    try:
        _finalReport(interrupted=True)  # waits if the main thread is writing it already
    except Exception:
        pass
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except Exception:
        pass
    os._exit(130)


def _startReporter():
    """Start the reporting thread (runtime.main does it when YADE_BATCH_REPORT is set)."""
    global _prefix, _thread
    _prefix = os.environ.get('YADE_BATCH_REPORT')
    if not _prefix or _thread is not None:
        return
    try:
        period = float(os.environ.get('YADE_BATCH_PERIOD', '1'))
        plotEvery = float(os.environ.get('YADE_BATCH_PLOT_UPDATE', '5'))
    except ValueError:
        period, plotEvery = 1., 5.
    import atexit
    atexit.register(_finalReport)
    _thread = threading.Thread(target=_loop, args=(max(period, .1), max(plotEvery, 0.)), name='yade-batch-reporter',
                               daemon=True)
    _thread.start()


def _finalReport(interrupted=False):
    """Write <prefix>.result.json once: final plot data, reported results, last progress and O.tags."""
    global _final
    with _reportLock:
        if _prefix is None or _final:
            return
        _final = True
        _writeFinal(interrupted)


_reportLock = threading.Lock()


def _writeFinal(interrupted):
    try:
        out = {'progress': _progress(), 'results': _clean(results), 'interrupted': interrupted}
        try:
            snap = _plotSnapshot(None)[1]
        except Exception:
            snap = None
        out['plot'] = snap
        try:
            from yade import O
            out['tags'] = {k: O.tags[k] for k in O.tags.keys() if not k.startswith('pyVars:')}
        except Exception:
            out['tags'] = {}
        _write('.result.json', out)
    except Exception:
        pass
