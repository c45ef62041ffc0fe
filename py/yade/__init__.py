"""Yade: an extensible open-source framework for discrete numerical models (DEM), driven from Python.

Importing this package starts the C++ core (module ``_yade``), which provides :mod:`yade.wrapper` (all the
classes and ``Omega``) and :mod:`yade.minieigenHP` (the math types, also importable as ``minieigen``).
"""
import builtins
import sys

import _yade  # noqa: F401  (creates yade.wrapper and yade.minieigenHP)

from . import minieigenHP, wrapper  # noqa: E402
from . import config  # noqa: E402

sys.modules.setdefault('minieigen', minieigenHP)

from . import _extras  # noqa: E402,F401  (Python-level additions to the wrapped classes)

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
