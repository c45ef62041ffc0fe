"""The versions of the libraries yade uses (the documentation's ``yade.libVersions``).

Example::

    from yade.libVersions import *
    if getVersion('eigen') > (3, 3, 0):
        ...

Two sources, as in the original: :func:`getAllVersionsCpp` are the versions the C++ core was compiled with (from
their headers, ``yade.wrapper._compiledVersions()``), :func:`getAllVersionsCmake` those of the tools and Python
modules found around it (here read at run time: the build cannot be asked again). Libraries the original can use but
this build does not (Qt, CGAL, VTK, ...) are listed by getAllVersionsCpp with an empty list; getVersion gives None
for them.
"""
import os
import platform
import re
import sys

from yade import config

__all__ = ['getAllVersions', 'getAllVersionsCmake', 'getAllVersionsCpp', 'getArchitecture', 'getLinuxVersion', 'getVersion',
           'printAllVersions']

# libraries of the original's prerequisites that this build does not use (absent: [])
_ABSENT = ('qt', 'gl', 'qglviewer', 'vtk', 'cgal', 'suitesparse', 'openblas', 'metis', 'mpi', 'clp', 'coinutils', 'mpfr', 'mpc')
# Python modules whose version is reported (name in the table, module to import)
_MODULES = (('ipython', 'IPython'), ('sphinx', 'sphinx'), ('mpi4py', 'mpi4py'), ('mpmath', 'mpmath'), ('numpy', 'numpy'),
            ('matplotlib', 'matplotlib'))


def _tuple(text):
    """(major, minor, patchlevel) from the first number of *text* ('gcc 12.2.0' -> (12, 2, 0); '107400' -> (107400, 0, 0))."""
    m = re.search(r'\d+(?:\.\d+)*', text)
    if not m:
        return (0, 0, 0)
    nums = [int(n) for n in m.group(0).split('.')][:3]
    return tuple(nums + [0] * (3 - len(nums)))


def _entry(text):
    return [_tuple(text), text]


def getAllVersionsCpp():
    """This function returns library versions as discovered by C++ during compilation from all the ``#include``
    headers. Returns a dict ``{ "libName" : [ (major, minor, patch) , "versionString" ] }``; libraries this build
    does not use have an empty list."""
    try:
        from yade import wrapper
        v = wrapper._compiledVersions()
    except (ImportError, AttributeError):  # a plain Python without the core (yade-batch)
        v = {}
    d = {}
    for name in ('compiler', 'boost', 'python', 'eigen', 'sqlite'):
        if name in v:
            d[name] = _entry(v[name])
    if 'openmp' in v:
        d['openmp'] = [_tuple(v['openmp']), v['openmp']]
    for name in _ABSENT:
        d[name] = []
    return d


def _moduleVersion(module):
    try:
        mod = __import__(module)
    except Exception:  # not installed (or broken): absent
        return None
    return str(getattr(mod, '__version__', '') or '') or None


def getAllVersionsCmake():
    """This function returns library versions as provided by the build around the C++ core: the compiler, Boost (as
    its BOOST_VERSION number), Python, Eigen, and the Python modules yade uses (read when called). Returns a dict
    ``{ "libName" : [ (major, minor, patchlevel) , "versionString" ] }`` of those found."""
    cpp = getAllVersionsCpp()
    d = {}
    if cpp.get('compiler'):
        d['compiler'] = cpp['compiler']
    if cpp.get('boost'):
        major, minor, patch = cpp['boost'][0]
        d['boost'] = [(major, minor, patch), '%d%03d%02d' % (major, minor, patch)]
    d['python'] = _entry('%d.%d.%d' % sys.version_info[:3])
    if cpp.get('eigen'):
        d['eigen'] = cpp['eigen']
    for name, module in _MODULES:
        ver = _moduleVersion(module)
        if ver:
            d[name] = _entry(ver)
    return d


def getVersion(libName):
    """This function returns the tuple (``major, minor, patchlevel``) with library version number, from C++ or, if C++
    did not detect the library, from getAllVersionsCmake. Returns None if the library *libName* is not used."""
    if not isinstance(libName, str):
        raise TypeError('yade.libVersions.getVersion: libName must be a str, not %r' % (libName,))
    name = libName.lower()
    cpp = getAllVersionsCpp().get(name)
    if cpp:
        return cpp[0]
    cmake = getAllVersionsCmake().get(name)
    return cmake[0] if cmake else None


def getArchitecture():
    """Returns the processor architecture name, as reported by ``uname -m``."""
    return platform.machine() or os.uname().machine


def getLinuxVersion():
    """Returns the linux release and version: the value of ``PRETTY_NAME`` from /etc/os-release, or else the
    kernel's name and release."""
    try:
        with open('/etc/os-release') as f:
            for line in f:
                if line.startswith('PRETTY_NAME='):
                    return line.split('=', 1)[1].strip().strip('"\'')
    except OSError:
        pass
    return '%s %s' % (platform.system(), platform.release())


def _table(rows, rstFormat):
    widths = [max(len(r[i]) for r in rows) + 1 for i in range(3)]
    cells = ['| ' + ' | '.join(c.ljust(w) for c, w in zip(r, widths)) + ' |' for r in rows]
    if rstFormat:
        line = '+' + '+'.join('-' * (w + 2) for w in widths) + '+'
        head = '+' + '+'.join('=' * (w + 2) for w in widths) + '+'
        return [line, cells[0], head] + [c for r in cells[1:] for c in (r, line)]
    return [cells[0], '| ' + ' | '.join('-' * w for w in widths) + ' |'] + cells[1:]


def getAllVersions(rstFormat=False):
    """Returns the result of *printAllVersions(rstFormat)* in a string."""
    cpp, cmake = getAllVersionsCpp(), getAllVersionsCmake()
    digits = '%d bits, %d decimal places, %s mpmath, %s' % (config.highPrecisionBits, config.highPrecisionDecimalPlaces,
                                                          'with' if config.highPrecisionMpmath else 'without', config.highPrecisionName)
    out = ['```', 'Yade version   :  %s' % config.version, 'Yade features  :  %s' % ' '.join(config.features),
           'Yade config dir:  %s' % config.confDir, 'Yade precision :  %s' % digits, '```', '', 'Libraries used :', '']
    rows = [('library', 'cmake', 'C++')]
    for name in sorted(set(cpp) | set(cmake)):
        if cpp.get(name) or cmake.get(name):
            rows.append((name, cmake[name][1] if cmake.get(name) else '', cpp[name][1] if cpp.get(name) else ''))
    out += _table(rows, rstFormat)
    out += ['', '```', 'Linux version  :  %s' % getLinuxVersion(), 'Architecture   :  %s' % getArchitecture(),
            'Little endian  :  %s' % (sys.byteorder == 'little'), '```']
    return '\n'.join(out) + '\n'


def printAllVersions(rstFormat=False):
    """This function prints a nicely formatted table with library versions.

    :param bool rstFormat: whether to print table using the reStructuredText formatting. Defaults to False and prints
        using Gitlab markdown rules so that it is easy to paste into gitlab discussions."""
    print(getAllVersions(rstFormat), end='')
