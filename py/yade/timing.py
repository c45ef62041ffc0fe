"""Functions for accessing timing information stored in engines and functors (see :yref:`O.timingEnabled`)."""
from yade import O
from yade import _utils

__all__ = ['stats', 'reset', 'runtime']


def _name(e):
    return '"%s"' % e.label if e.label else e.__class__.__name__


def _functorsOf(e):
    out = []
    for d in ('geomDispatcher', 'physDispatcher', 'lawDispatcher', 'boundDispatcher'):
        if hasattr(e, d):
            out += list(getattr(e, d).functors)
    return out


def stats():
    """Print summary table of timing information from engines and functors. Absolute times as well as percentages are
    given. Sum of times of all engines is summarized."""
    rows = _utils._timingEngines()
    total = sum(t for _, t, _ in rows)
    print('Name' + ' ' * 44 + 'Count' + ' ' * 16 + 'Time' + ' ' * 12 + 'Rel. time')
    print('-' * 104)
    for e, t, c in rows:
        pct = (100. * t / total) if total else 0.
        print('%-48s%9d%19dus%15.2f%%' % (_name(e), c, t // 1000, pct))
        for f in _functorsOf(e):
            data = f.timingDeltas.data
            fns, fn = sum(ns for _, ns, _ in data), sum(n for _, _, n in data)
            print('  %-46s%9d%19dus%15.2f%%' % (_name(f), fn, fns // 1000, (100. * fns / t) if t else 0.))
            if len(data) > 1:  # the checkpoints of a functor, relative to its time, and their total
                for label, ns, n in data + [('TOTAL', fns, fn)]:
                    print('    %-44s%9d%19dus%15.2f%%' % (label, n, ns // 1000, (100. * ns / fns) if fns else 0.))
    print('%-48s%9s%19dus%15.2f%%' % ('TOTAL', '', total // 1000, 100.))
    if not O.timingEnabled:
        print('(timing is off: set O.timingEnabled=True to collect it)')


def runtime():
    """Return total running time (same as last line in the output of stats()) in nanoseconds."""
    return sum(t for _, t, _ in _utils._timingEngines())


def reset():
    """Zero all timing data."""
    for e in O.engines:
        e.execTime, e.execCount = 0, 0
        for f in _functorsOf(e):
            f.timingDeltas.reset()
