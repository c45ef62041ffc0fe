"""The names a script finds defined without importing anything (the original's list: doc/script-namespace.md of the
specification, copied in yade/tests/_namespace_spec.py).

:func:`fill` puts them into a namespace (``__main__``'s: the script, the prompt and PyRunner commands share it). Names
of the modules are taken from the module that has them when it has them (``getattr``), so that a function added to
``yade.utils``, ``yade._utils``, ``yade.pack`` or ``yade.libVersions`` appears here without a change to this file. A
name whose feature is not in this version is listed in :data:`NOT_YET` (and in doc/decisions.md): it is defined, and
calling it raises NotImplementedError naming the missing feature.
"""
import sys

# ---- names whose feature is not in this version: name -> the feature, as the error message names it ----
# (only names that no module has: a module's own stand-in, such as utils.polyhedron raising for the missing polyhedra,
# is the module's, and is taken from it)
_GRIDS = 'grids (GridNode/GridConnection, PFacet)'
_GTS = 'GTS surfaces (the gts module)'
_HP = 'the high-precision and complex minieigen types'

NOT_YET = {
    'hexaNet': _GRIDS,
    'gts': _GTS, 'gtsSurface2Facets': _GTS, 'gtsSurfaceBestFitOBB': _GTS, 'inGtsSurface': _GTS, 'inGtsSurface_py': _GTS,
    'sweptPolylines2gtsSurface': _GTS,
    'HP1': _HP, 'HP2': _HP, 'Matrix3c': _HP, 'Matrix6c': _HP, 'MatrixX': _HP, 'MatrixXc': _HP, 'Vector2c': _HP,
    'Vector3c': _HP, 'Vector6c': _HP, 'VectorX': _HP, 'VectorXc': _HP,
}


def notYetMessage(name):
    return '%s: %s is not available in this version yet.' % (name, NOT_YET[name])


class NotYet(object):
    """Stands for a name whose feature is not in this version: calling it (or reading an attribute of it, for a
    module or a class) raises NotImplementedError naming the missing feature."""
    __slots__ = ('_name',)

    def __init__(self, name):
        object.__setattr__(self, '_name', name)

    def __call__(self, *args, **kw):
        raise NotImplementedError(notYetMessage(self._name))

    def __getattr__(self, attr):
        if attr.startswith('__'):
            raise AttributeError(attr)
        raise NotImplementedError(notYetMessage(self._name))

    def __repr__(self):
        return '<%s: not available in this version yet (%s)>' % (self._name, NOT_YET[self._name])


def isNotYet(obj):
    return isinstance(obj, NotYet)


# ---- the functions and values the original's start-up script defines ----
def execfile(filename, myglobals=None, mylocals=None):
    """Python 2's ``execfile``: read and execute the file `filename` in the given globals and locals (by default the
    caller's)."""
    if myglobals is None:
        frame = sys._getframe(1)
        myglobals = frame.f_globals
        if mylocals is None:
            mylocals = frame.f_locals
        del frame
    elif mylocals is None:
        mylocals = myglobals
    if not isinstance(myglobals, dict):
        raise TypeError('execfile: globals must be a dict, not %s' % type(myglobals).__name__)
    if not isinstance(filename, (str, bytes)) and not hasattr(filename, '__fspath__'):
        raise TypeError('execfile: the file name must be a string, not %s' % type(filename).__name__)
    with open(filename, 'rb') as f:
        source = f.read()
    exec(compile(source.replace(b'\r\n', b'\n'), filename, 'exec'), myglobals, mylocals)


def makeDefaultEngines():
    """A new list of the original's default engines (what O.engines is at start-up; made by the core, which gives
    every new scene the same list)."""
    from yade import wrapper
    return wrapper._defaultEngines()


def checkVersions():
    """The original's start-up check of the versions of the libraries it runs with. Here: raises RuntimeError if this
    Python is older than the one the build needs (3.7); returns None otherwise."""
    if sys.version_info < (3, 7):
        raise RuntimeError('yade needs Python 3.7 or newer, this is %d.%d' % sys.version_info[:2])


def userSession(qt4=False, qapp=None):
    """Start the interactive prompt in the script namespace (what ``yade`` does after a script without ``-x``)."""
    from yade import runtime
    runtime._prompt(sys.modules['__main__'].__dict__)


class _StandardLibrary(object):
    """``future.standard_library`` for Python 3: ``install_aliases()`` has nothing to do."""
    __name__ = 'future.standard_library'

    @staticmethod
    def install_aliases():
        pass

    def __repr__(self):
        return "<module 'future.standard_library' (Python 3: nothing to install)>"


def _starNames(mod):
    names = getattr(mod, '__all__', None)
    if names is None:
        names = [k for k in dir(mod) if not k.startswith('_')]
    return names


def _importOrNone(name):
    import importlib
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


def fill(ns, opts=None, parser=None, args=None, prog='yade'):
    """Put every name of the original's script namespace into the dict `ns` (and return it)."""
    import __future__
    import argparse
    import builtins
    import doctest
    import inspect
    import io
    import itertools
    import math
    import os
    import random
    import time
    import types
    import warnings
    import yade
    from yade import config, system, utils

    for k in _starNames(math):
        ns[k] = getattr(math, k)
    modules = {'_io': io, 'argparse': argparse, 'doctest': doctest, 'inspect': inspect, 'itertools': itertools,
               'math': math, 'os': os, 'random': random, 'sys': sys, 'time': time, 'types': types,
               'warnings': warnings, 'yade': yade, 'remote': yade, 'utils': utils}
    ns.update(modules)
    for name in ('numpy', 'mpmath'):
        m = _importOrNone(name)
        if m is not None:
            ns[name] = m
    if 'numpy' in ns:
        ns['arange'] = ns['numpy'].arange
    fut = _importOrNone('future.standard_library')
    ns['standard_library'] = fut if fut is not None else _StandardLibrary()
    for name in ('geom', 'pack', 'plot', 'timing'):
        m = _importOrNone('yade.' + name)
        if m is not None:
            ns[name] = m

    # the classes, the math types, the old class names
    for mod in (yade.wrapper, yade.minieigenHP, system):
        for k in _starNames(mod):
            ns[k] = getattr(mod, k)
    ns['vectorize'] = getattr(yade.minieigenHP, 'vectorize', False)
    # the functions of the modules (whatever they have: functions added to them later appear here)
    for modName in ('yade._utils', 'yade.utils', 'yade._packSpheres', 'yade._packPredicates', 'yade._packObb', 'yade.pack'):
        m = _importOrNone(modName)
        if m is not None:
            for k in _starNames(m):
                ns[k] = getattr(m, k)
    if 'facetCylinder' not in ns and 'geom' in ns:  # (utils.facetCylinder is geom.facetCylinder in the original)
        ns['facetCylinder'] = ns['geom'].facetCylinder
    lv = _importOrNone('yade.libVersions')
    if lv is not None and hasattr(lv, 'printAllVersions'):
        ns['printAllVersions'] = lv.printAllVersions

    # values of the start-up script
    ns['print_function'] = __future__.print_function
    ns['map'], ns['object'], ns['range'] = builtins.map, builtins.object, builtins.range
    ns['execfile'] = execfile
    ns['checkVersions'] = checkVersions
    ns['userSession'] = userSession
    ns['O'] = yade.O
    ns['defaultEngines'] = makeDefaultEngines()
    ns['version'] = config.version
    ns['prefix'] = config.prefix
    ns['suffix'] = config.suffix
    ns['debugbuild'] = ' (debug build)' if getattr(config, 'debug', False) else ''
    ns['libDir'] = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(yade.__file__))))
    ns['libPATH'] = os.path.basename(os.path.dirname(ns['libDir']))
    ns['prog'] = prog
    ns['features'] = list(config.features)
    ns['gui'] = None
    ns['v'] = sys.version_info
    if parser is None:
        from yade import runtime
        parser = runtime._parser()
    if opts is None:
        opts = parser.parse_args([])
    ns['par'] = parser
    ns['opts'] = opts
    ns['args'] = list(args) if args is not None else list(sys.argv)

    # what is not in this version: a clear error when used
    for k in NOT_YET:
        if k not in ns:
            ns[k] = NotYet(k)
    return ns
