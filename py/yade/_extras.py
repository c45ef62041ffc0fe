"""Python-level additions to the classes of :mod:`yade.wrapper`: the special constructors the documentation gives
(positional arguments of InteractionLoop, colliders, dispatchers, PyRunner)."""
from . import wrapper

_Serializable_init = wrapper.Serializable.__init__


def _noPositional(cls, args, n):
    if len(args) > n:
        raise TypeError('%s takes at most %d positional argument%s (%d given).' % (cls.__name__, n, '' if n == 1 else 's', len(args)))


def _interactionLoopInit(self, *args, **kw):
    """InteractionLoop([Ig2...], [Ip2...], [Law2...], **attrs)."""
    _noPositional(type(self), args, 3)
    _Serializable_init(self, **kw)
    for disp, lst in zip((self.geomDispatcher, self.physDispatcher, self.lawDispatcher), args):
        disp.functors = list(lst)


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


wrapper.InteractionLoop.__init__ = _interactionLoopInit
wrapper.Collider.__init__ = _colliderInit
for _d in ('BoundDispatcher', 'IGeomDispatcher', 'IPhysDispatcher', 'LawDispatcher'):
    getattr(wrapper, _d).__init__ = _dispatcherInit
wrapper.PyRunner.__init__ = _pyRunnerInit
del _d

# the package's Python warnings go through the per-class log levels (yade.log) from the start, so that `yade -f N`
# and yade.log.setLevel govern them
from . import _log  # noqa: E402,F401
