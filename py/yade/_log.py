"""The registry of log levels (the documentation's ``yade._log``): one filter level per named logger (a class name
such as ``"NewtonIntegrator"``, or a file name such as ``"utils.py"``) and the ``Default`` level used by loggers
without one, with the output streams of the messages.

There is no C++ logging yet: this module is the one place that decides whether a message is printed, so that C++
code (through the GIL, or a copy of the table it is told about on every change) and Python code consult the same
levels. Python code logs through :func:`logger` (``logger('pack.py').warn('...')``); the package's ``warnings.warn``
calls are routed through the logger of the file that issued them (see :func:`_routeWarnings`). A message of level L
from logger C is printed when L <= the level of C (or the ``Default`` level when C has none), or when L is
``NOFILTER``. The format is ``<severity level> ClassName:LineNumber FunctionName: Log Message``.
"""
import os
import sys
import time
import warnings

NOFILTER, FATAL, ERROR, WARN, INFO, DEBUG, TRACE = range(7)
_NAMES = {NOFILTER: 'NOFILTER', FATAL: 'FATAL', ERROR: 'ERROR', WARN: 'WARN', INFO: 'INFO', DEBUG: 'DEBUG', TRACE: 'TRACE'}
_COLORS = {FATAL: '\033[1;31m', ERROR: '\033[31m', WARN: '\033[33m', INFO: '\033[32m', DEBUG: '\033[36m', TRACE: '\033[37m'}
_MAX_LOG_LEVEL = TRACE  # nothing is compiled out: every level can be printed
_DEFAULT = 'Default'
_OWN = '_log.cpp'  # the name of this module's own logger (the original's CREATE_CPP_LOCAL_LOGGER("_log.cpp"))

__all__ = ['NOFILTER', 'FATAL', 'ERROR', 'WARN', 'INFO', 'DEBUG', 'TRACE', 'defaultConfigFileName', 'getAllLevels',
           'getDefaultLogLevel', 'getMaxLevel', 'getUsedLevels', 'readConfigFile', 'resetOutputStream', 'saveConfigFile',
           'setDefaultLogLevel', 'setLevel', 'setOutputStream', 'setUseColors', 'testAllLevels', 'testOnceLevels',
           'testTimedLevels', 'unsetLevel']


class _State:
    levels = {}  # logger name -> level set for it (absent: the Default level applies)
    known = set()  # loggers that exist (registered by logger(); the classes are added by getAllLevels)
    default = None  # the Default level once set here; before that yade.logLevel (yade -f N), else fileDefault
    fileDefault = None  # the Default level of the configuration file read at start-up (-f overrides it), else WARN
    streams = ['clog']  # 'cout', 'cerr', 'clog' or file names
    files = {}  # file name -> open file
    colors = True
    once = set()  # the LOG_ONCE sites that printed already


def _checkLevel(level, what):
    if isinstance(level, bool) or not isinstance(level, int):
        raise TypeError('yade.log.%s: the level must be an int from 0 (NOFILTER) to 6 (TRACE), not %r' % (what, level))
    if not NOFILTER <= level <= TRACE:
        raise ValueError('yade.log.%s: the level must be from 0 (NOFILTER) to 6 (TRACE), not %d' % (what, level))
    return level


def _checkName(name, what):
    if not isinstance(name, str) or not name:
        raise TypeError('yade.log.%s: the logger name must be a non-empty str, not %r' % (what, name))
    return name


def getDefaultLogLevel():
    """Returns the current ``Default`` filter log level."""
    if _State.default is not None:
        return _State.default
    fallback = WARN if _State.fileDefault is None else _State.fileDefault
    try:
        import yade
        return _checkLevel(int(getattr(yade, 'logLevel', fallback)), 'getDefaultLogLevel')
    except (ImportError, ValueError, TypeError):
        return fallback


def setDefaultLogLevel(level):
    """Sets the ``Default`` filter log level, same as calling ``log.setLevel("Default",level)``."""
    setLevel(_DEFAULT, level)


def setLevel(className, level):
    """Set filter level (constants ``TRACE`` (6), ``DEBUG`` (5), ``INFO`` (4), ``WARN`` (3), ``ERROR`` (2), ``FATAL``
    (1), ``NOFILTER`` (0)) for the logger *className* (a class name, or a file name such as ``"utils.py"``); the
    name ``Default`` changes the default filter level."""
    _checkName(className, 'setLevel')
    _checkLevel(level, 'setLevel')
    if className == _DEFAULT:
        _State.default = level
    else:
        _State.levels[className] = level


def unsetLevel(className):
    """Unset the filter level of *className*, so that ``Default`` is used for it. Unsetting ``Default`` changes it to
    the max level (everything is printed)."""
    _checkName(className, 'unsetLevel')
    if className == _DEFAULT:
        _State.default = _MAX_LOG_LEVEL
    else:
        _State.levels.pop(className, None)


def _classNames():
    try:
        from yade import wrapper
    except ImportError:
        return []
    return [n for n in dir(wrapper) if isinstance(getattr(wrapper, n), type) and issubclass(getattr(wrapper, n), wrapper.Serializable)]


def getAllLevels():
    """Returns a dict of all known loggers (the classes, the package's Python loggers, names a level was set for)
    with their levels; those without a level have -1 (the ``Default`` filter level is used for them)."""
    d = {n: -1 for n in list(_classNames()) + sorted(_State.known)}
    d.update(_State.levels)
    d[_DEFAULT] = getDefaultLogLevel()
    return d


def getUsedLevels():
    """Returns a dict of the loggers that have a level set (and ``Default``); those without one are omitted."""
    d = dict(_State.levels)
    d[_DEFAULT] = getDefaultLogLevel()
    return d


def getMaxLevel():
    """Returns the MAX_LOG_LEVEL of this build (6: no level is removed at compilation)."""
    return _MAX_LOG_LEVEL


def isEnabled(name, level):
    """Whether a message of *level* from logger *name* passes the filter (what the LOG_* macros test)."""
    lvl = _State.levels.get(name)
    return level <= (getDefaultLogLevel() if lvl is None else lvl)  # NOFILTER (0) always passes


def _stream(name):
    if name == 'cout':
        return sys.stdout
    if name in ('cerr', 'clog'):
        return sys.stderr
    f = _State.files.get(name)
    if f is None:
        f = _State.files[name] = open(name, 'a')
    return f


def message(level, name, text, line=0, function=''):
    """Print *text* at *level* from logger *name* if the filter lets it pass; returns whether it was printed."""
    if not isEnabled(name, level):
        return False
    head = _NAMES[level] if level == NOFILTER else '%-5s %s:%d %s' % (_NAMES[level], name, line, function)
    for s in _State.streams:
        out = _stream(s)
        color = _State.colors and level in _COLORS and hasattr(out, 'isatty') and out.isatty()
        out.write('%s%s: %s%s\n' % (_COLORS[level] if color else '', head.rstrip(), text, '\033[0m' if color else ''))
        out.flush()
    return True


class Logger:
    """A named logger of Python code: ``logger('pack.py').warn('text')`` (like the LOG_* macros of C++)."""
    __slots__ = ('name',)

    def __init__(self, name):
        self.name = _checkName(name, 'logger')
        _State.known.add(name)

    def _log(self, level, text):
        f = sys._getframe(2)
        return message(level, self.name, text, f.f_lineno, f.f_code.co_name)

    def trace(self, text):
        return self._log(TRACE, text)

    def debug(self, text):
        return self._log(DEBUG, text)

    def info(self, text):
        return self._log(INFO, text)

    def warn(self, text):
        return self._log(WARN, text)

    def error(self, text):
        return self._log(ERROR, text)

    def fatal(self, text):
        return self._log(FATAL, text)

    def nofilter(self, text):
        return self._log(NOFILTER, text)

    def isEnabled(self, level):
        return isEnabled(self.name, level)


def logger(name):
    """The logger *name* (registered, so that getAllLevels lists it)."""
    return Logger(name)


def resetOutputStream():
    """Resets log output stream to default state: all logs are printed on the ``std::clog`` channel (stderr)."""
    setOutputStream('clog', True)


def setOutputStream(streamName, reset):
    """Sets the output stream: ``cout``, ``cerr``, ``clog`` are stdout, stderr, stderr (``clog`` is the default);
    every other name is a file the log is appended to. With *reset* True the previous streams are removed, with
    False the new one is added to them."""
    _checkName(streamName, 'setOutputStream')
    if not isinstance(reset, bool):
        raise TypeError('yade.log.setOutputStream: reset must be a bool, not %r' % (reset,))
    if streamName not in ('cout', 'cerr', 'clog'):
        try:
            _stream(streamName)
        except OSError as e:
            raise IOError('yade.log.setOutputStream: cannot open %r for the log: %s' % (streamName, e.strerror))
    if reset:
        for n, f in list(_State.files.items()):
            if n != streamName:
                f.close()
                del _State.files[n]
        _State.streams = []
    if streamName not in _State.streams:
        _State.streams.append(streamName)


def setUseColors(use):
    """Turn on/off colors in log messages (on by default; colors are written only to a terminal)."""
    if not isinstance(use, bool):
        raise TypeError('yade.log.setUseColors: expected a bool, not %r' % (use,))
    _State.colors = use


def defaultConfigFileName():
    """Returns the default log config file, which is loaded at startup, if it exists."""
    from yade import config
    return os.path.join(os.path.expanduser(config.confDir), 'logging.conf')


def saveConfigFile(fname):
    """Saves log config (the levels set, the Default level, the streams and colors) to the file *fname*."""
    _checkName(fname, 'saveConfigFile')
    lines = ['# yade log configuration: "name level" lines (level 0..6), read by yade.log.readConfigFile',
             '%s %d' % (_DEFAULT, getDefaultLogLevel())] + ['%s %d' % kv for kv in sorted(_State.levels.items())]
    lines += ['#streams ' + ' '.join(_State.streams), '#colors %d' % _State.colors]
    with open(fname, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def readConfigFile(fname):
    """Loads the configuration file *fname* (written by saveConfigFile)."""
    _readConfig(fname, False)


def _readConfig(fname, startup):
    _checkName(fname, 'readConfigFile')
    if not os.path.exists(fname):
        raise IOError('yade.log.readConfigFile: no such file: %r' % fname)
    levels, streams, colors = {}, None, None
    with open(fname) as f:
        for n, line in enumerate(f, 1):
            words = line.split()
            if words[:1] == ['#streams']:
                streams = words[1:]
            elif words[:1] == ['#colors'] and len(words) == 2 and words[1] in ('0', '1'):
                colors = words[1] == '1'
            elif words and not words[0].startswith('#'):
                if len(words) != 2 or not words[1].isdigit() or int(words[1]) > TRACE:
                    raise ValueError('yade.log.readConfigFile: %s:%d: expected "name level" with level 0..6, not %r'
                                     % (fname, n, line.strip()))
                levels[words[0]] = int(words[1])
    if startup and _DEFAULT in levels:  # the level of yade -f N, when given, overrides it
        _State.fileDefault = levels.pop(_DEFAULT)
    for name, level in levels.items():  # all checked: apply
        setLevel(name, level)
    if streams:
        for i, s in enumerate(streams):
            setOutputStream(s, i == 0)
    if colors is not None:
        _State.colors = colors


def _testMessages(kind):
    for level in (TRACE, DEBUG, INFO, WARN, ERROR, FATAL, NOFILTER):
        message(level, _OWN, 'Test %s message, level %d (%s).' % (kind, level, _NAMES[level]), 0, 'test%sLevels' % kind.title())


def testAllLevels():
    """This function prints test messages on all log levels. Can be used to see how filtering works and to what
    streams the logs are written."""
    _testMessages('all')


def testOnceLevels():
    """This function prints test messages on all log levels, each only once (the LOG_ONCE_* macros): later calls
    print only the levels that were filtered out before."""
    for level in (TRACE, DEBUG, INFO, WARN, ERROR, FATAL, NOFILTER):
        if level not in _State.once and message(level, _OWN, 'Test once message, level %d (%s).' % (level, _NAMES[level]), 0, 'testOnceLevels'):
            _State.once.add(level)


_now, _sleep = time.monotonic, time.sleep


def testTimedLevels():
    """This function prints timed test messages on all log levels: the levels [0...2] every 2 seconds, [3,4] every 1
    second and [5,6] every 0.5 seconds, in a loop that lasts for 2.1 seconds."""
    periods = {0: 2., 1: 2., 2: 2., 3: 1., 4: 1., 5: .5, 6: .5}
    start = _now()
    last = {lvl: None for lvl in periods}
    n = 0
    while True:
        t = _now()
        if t - start > 2.1:
            break
        for level, period in periods.items():
            if last[level] is None or t - last[level] >= period:
                last[level] = t
                message(level, _OWN, 'Test timed message, level %d (%s), every %gs: count %d.' % (level, _NAMES[level], period, n),
                        0, 'testTimedLevels')
        n += 1
        _sleep(0.01)


# ------------------------------------------------------------------ Python warnings of the package

_showwarning = warnings.showwarning
_PACKAGE = os.path.dirname(os.path.abspath(__file__))


def _warningOrigin():
    """The frame that called warnings.warn (the first one outside the warnings machinery and this module)."""
    f = sys._getframe(2)
    while f is not None and (f.f_code.co_filename in (warnings.__file__, __file__) or f.f_code.co_filename.startswith('<frozen')):
        f = f.f_back
    return f


def _showYadeWarning(msg, category, filename, lineno, file=None, line=None):
    """warnings.showwarning: a warning issued by a module of the yade package goes to the logger of that file
    (e.g. "utils.py") at level WARN; the others are shown as Python shows them."""
    origin = _warningOrigin()
    path = os.path.abspath(origin.f_code.co_filename) if origin is not None else ''
    if file is not None or os.path.dirname(path) != _PACKAGE:
        return _showwarning(msg, category, filename, lineno, file, line)
    name = os.path.basename(path)
    _State.known.add(name)
    message(WARN, name, '%s: %s' % (category.__name__, msg), origin.f_lineno, origin.f_code.co_name)


def _routeWarnings():
    """Make the package's warnings go through the log levels (done once, when yade.log is imported)."""
    if warnings.showwarning is not _showYadeWarning:
        warnings.showwarning = _showYadeWarning


def _loadDefaultConfig():
    try:
        fname = defaultConfigFileName()
    except ImportError:
        return
    if os.path.exists(fname):
        try:
            _readConfig(fname, True)
        except (IOError, ValueError) as e:
            message(ERROR, _OWN, 'the log configuration %s was not loaded: %s' % (fname, e))


for _n in (_OWN,) + tuple(n for n in os.listdir(_PACKAGE) if n.endswith('.py')):
    _State.known.add(_n)
del _n
_routeWarnings()
_loadDefaultConfig()
