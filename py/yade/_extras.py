"""Python-level additions to the classes of :mod:`yade.wrapper`: the special constructors the documentation gives
(positional arguments of InteractionLoop, colliders, dispatchers, PyRunner), and the ``+`` of kinematic engines."""
from . import wrapper

_Serializable_init = wrapper.Serializable.__init__


def _noPositional(cls, args, n):
    if len(args) > n:
        raise TypeError('%s takes at most %d positional argument%s (%d given).' % (cls.__name__, n, '' if n == 1 else 's', len(args)))


def _interactionLoopInit(self, *args, **kw):
    """InteractionLoop([Ig2...], [Ip2...], [Law2...], [callbacks...], **attrs)."""
    _noPositional(type(self), args, 4)
    _Serializable_init(self, **kw)
    for disp, lst in zip((self.geomDispatcher, self.physDispatcher, self.lawDispatcher), args):
        disp.functors = list(lst)
    if len(args) > 3:
        self.callbacks = list(args[3])


def _colliderInit(self, *args, **kw):
    """Collider([Bo1...], **attrs): the bound functors go to the collider's boundDispatcher."""
    _noPositional(type(self), args, 1)
    _Serializable_init(self, **kw)
    if args:
        self.boundDispatcher.functors = list(args[0])


def _dispatcherInit(self, *args, **kw):
    """Dispatcher([functors...], **attrs)."""
    _noPositional(type(self), args, 1)
    _Serializable_init(self, **kw)
    if args:
        self.functors = list(args[0])


def _integratorInit(self, *args, **kw):
    """Integrator([slaves...], **attrs): construct from (possibly nested) list of slaves."""
    _noPositional(type(self), args, 1)
    _Serializable_init(self, **kw)
    if args:
        self.slaves = list(args[0])


def _pyRunnerInit(self, *args, **kw):
    """PyRunner('command', iterPeriod=...) or PyRunner(iterPeriod, 'command') as in the original's tutorials."""
    _noPositional(type(self), args, 2)
    _Serializable_init(self, **kw)
    for a in args:
        if isinstance(a, str):
            self.command = a
        elif isinstance(a, int) and not isinstance(a, bool):
            self.iterPeriod = a
        else:
            raise TypeError('PyRunner positional arguments are the command (str) and the iterPeriod (int), not %r.' % (a,))


def _kinematicAdd(self, other):
    """``e1 + e2`` of kinematic engines: a :yref:`CombinedKinematicEngine` running them in that order on the ids of
    the first (copied when combined). A combination plus an engine (or another combination) gives a new combination
    with the engines of both, in order; the operands are not changed."""
    def engines(e):
        if isinstance(e, wrapper.CombinedKinematicEngine):
            return list(e.comb)
        if isinstance(e, wrapper.KinematicEngine):
            return [e]
        return None
    a, b = engines(self), engines(other)
    if a is None or b is None:
        return NotImplemented
    return wrapper.CombinedKinematicEngine(comb=a + b, ids=list(self.ids))


wrapper.InteractionLoop.__init__ = _interactionLoopInit
wrapper.KinematicEngine.__add__ = _kinematicAdd
wrapper.CombinedKinematicEngine.__add__ = _kinematicAdd
wrapper.Collider.__init__ = _colliderInit
for _d in ('BoundDispatcher', 'IGeomDispatcher', 'IPhysDispatcher', 'LawDispatcher'):
    getattr(wrapper, _d).__init__ = _dispatcherInit
wrapper.PyRunner.__init__ = _pyRunnerInit
wrapper.Integrator.__init__ = _integratorInit
del _d

# Cell.nextVelGrad: per-component writes take effect (O.cell.nextVelGrad[0,1]=.1, as the documentation of Cell.velGrad
# says), through a Matrix3 that writes itself back to the cell; velGrad's own getter gives a copy (writing a component
# of it has no effect, as documented)
_nextVelGradDescr = wrapper.Cell.__dict__['nextVelGrad']


def _cellMatrixClass():
    from .minieigenHP import Matrix3

    class CellNextVelGrad(Matrix3):
        """Cell.nextVelGrad as a Matrix3 whose item assignments write it back to the cell."""

        def __init__(self, cell, m):
            Matrix3.__init__(self, m)
            self._cell = cell

        def __setitem__(self, ij, v):
            Matrix3.__setitem__(self, ij, v)
            _nextVelGradDescr.__set__(self._cell, Matrix3(self))

        def __repr__(self):
            return repr(Matrix3(self))

        __str__ = __repr__

        def __reduce__(self):
            return Matrix3(self).__reduce__()

    return CellNextVelGrad


_CellNextVelGrad = _cellMatrixClass()
wrapper.Cell.nextVelGrad = property(lambda self: _CellNextVelGrad(self, _nextVelGradDescr.__get__(self)),
                                    lambda self, m: _nextVelGradDescr.__set__(self, m), None, _nextVelGradDescr.__doc__)

# the package's Python warnings go through the per-class log levels (yade.log) from the start, so that `yade -f N`
# and yade.log.setLevel govern them
from . import _log  # noqa: E402,F401
