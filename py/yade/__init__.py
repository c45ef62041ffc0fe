"""Yade: an extensible open-source framework for discrete numerical models (DEM), driven from Python.

Importing this package starts the C++ core (module ``_yade``), which provides :mod:`yade.wrapper` (all the
classes and ``Omega``) and :mod:`yade.minieigenHP` (the math types, also importable as ``minieigen``).
"""
import builtins
import sys

try:
    import _yade  # noqa: F401  (creates yade.wrapper and yade.minieigenHP)
except ImportError:
    if '_yade' in sys.builtin_module_names:  # inside the executable: a real failure of the core
        raise
    # a plain Python interpreter (e.g. yade-batch): only the pure-Python modules (yade.tables, yade.config, the
    # batch tools) can be used; the core exists only inside the yade executable
    _yade = None

from . import config  # noqa: E402

if _yade is None:
    __version__ = config.version
    __all__ = ['config']
else:
    from . import minieigenHP, wrapper  # noqa: E402

    sys.modules.setdefault('minieigen', minieigenHP)
    sys.modules.setdefault('yade._minieigenHP', minieigenHP)  # (the reference's name of the module)

    from . import _extras  # noqa: E402,F401  (Python-level additions to the wrapped classes)
    from . import _rendering  # noqa: E402,F401  (OpenGLRenderer.clipPlaneSe3)
    from . import _preprocessors  # noqa: E402,F401  (FileGenerator.generate and load)

    O = wrapper.Omega()
    """The Omega singleton: the current simulation."""

    # The documentation's scripts use every class and math type without a prefix, as the original did.
    for _mod in (wrapper, minieigenHP):
        for _name in dir(_mod):
            if not _name.startswith('_'):
                setattr(builtins, _name, getattr(_mod, _name))
    builtins.O = O
    del _mod, _name

    __version__ = config.version
    __all__ = ['O', 'wrapper', 'minieigenHP', 'config']
