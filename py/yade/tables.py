"""Parameter tables for parameter studies: the reader shared by :func:`yade.utils.readParamsFromTable` (inside a
job) and by ``yade-batch`` (which schedules one job per table line).

This module is pure Python (standard library only), so that ``yade-batch`` can use it in a plain interpreter.

The format (the documentation's "Batch queuing and execution (yade-batch)" and ``utils.TableParamReader``):

* plain text, one parameter set per line; values are separated by blanks (spaces or tabulators, any number);
* ``#`` starts a comment running to the end of the line (outside quotes); empty lines are ignored but counted, so a
  parameter set is known by its line number as a text editor shows it;
* the first non-empty line holds the column names; every other non-empty line must have as many values;
* values are Python expressions, evaluated with the names of the :mod:`math` module available (``1e6``, ``.05``,
  ``pi/4``); strings are quoted with ``"..."`` or ``'...'`` (a quoted value may contain blanks and ``#``);
* ``=`` repeats the value of the previous parameter set in that column (recursively, so a run of ``=`` repeats the
  last real value); ``*`` leaves the parameter at the script's default;
* the column ``description`` names the parameter set; without it the description is made as
  ``name1=val1,name2=val2`` from the columns whose names end in ``!`` (the ``!`` is not part of the parameter's
  name), or from all parameter columns if none does; quotes are removed; a description that repeats an earlier
  one gets ``__line=N__`` appended;
* columns whose names start with ``!`` are not parameters: ``!NAME`` sets the environment variable ``NAME`` of the
  job (``!OMP_NUM_THREADS`` or ``!THREADS`` also give the job's number of threads, ``!EXEC`` its executable,
  ``!SCRIPT`` its script, ``!COUNT`` the repetitions with ``--timing``).

Every error names the file, the line and the column: :class:`TableError`.
"""
import math
import os
import re

__all__ = ['TableParamReader', 'TableError', 'TableNameError', 'evalValue', 'unquote', 'parseTableFileLine']

_BLANK = ' \t\r\f\v\n'
_NAME = re.compile(r'[A-Za-z_][A-Za-z0-9_]*$')
# columns starting with ! that the batch reads itself (every other !NAME is just an environment variable)
BATCH_COLUMNS = ('!OMP_NUM_THREADS', '!THREADS', '!EXEC', '!SCRIPT', '!COUNT')


class TableError(ValueError):
    """A malformed parameter table or a bad value in it. The message starts with ``file:line:`` and names the column
    (number, counting from 1, and name) when the error is in one; the same facts are in the attributes ``file``,
    ``line``, ``column`` (1-based or None), ``columnName`` (or None), ``char`` (1-based position in the line, or None)
    and ``reason``."""

    def __init__(self, file, line, reason, column=None, columnName=None, char=None):
        self.file, self.line, self.reason = file, line, reason
        self.column, self.columnName, self.char = column, columnName, char
        where = '%s:%s:' % (file, line)
        if char is not None:
            where = '%s:%s:%s:' % (file, line, char)
        col = ''
        if column is not None:
            col = ' column %d' % column + (" ('%s')" % columnName if columnName else '') + ':'
        ValueError.__init__(self, '%s%s %s' % (where, col, reason))


class TableNameError(TableError, NameError):
    """A table column that the script does not know (no default value given to readParamsFromTable)."""


def unquote(raw):
    """The text of a value without its quotes (``"abc"`` → ``abc``); other values are returned as they are."""
    if len(raw) >= 2 and raw[0] == raw[-1] and raw[0] in '"\'':
        return raw[1:-1]
    return raw


def evalValue(raw, file='<table>', line=0, column=None, columnName=None):
    """Evaluate a table value as Python, with the :mod:`math` names (and, inside yade, the built-in classes) at hand;
    raise :class:`TableError` naming the place if it cannot be evaluated."""
    ns = dict(math.__dict__)
    try:
        return eval(raw, ns)
    except Exception as e:
        hint = ' (strings must be quoted, "like this")' if isinstance(e, NameError) else ''
        raise TableError(file, line, 'cannot evaluate value %s: %s: %s%s' % (raw, type(e).__name__, e, hint),
                         column, columnName) from None


def parseTableFileLine(spec):
    """Split ``'file.table:4'`` into ``('file.table', 4)``; the file name may itself contain ``:``."""
    if ':' not in spec:
        raise ValueError("table and line must be given as 'file:line', not %r" % spec)
    f, l = spec.rsplit(':', 1)
    try:
        l = int(l)
    except ValueError:
        raise ValueError("table and line must be given as 'file:line' with a line number, not %r" % spec) from None
    return f, l


def _tokenize(text, file, lineNo):
    """Split one line into (value, charPosition) pairs; quotes and comments handled; bad quotes raise TableError."""
    toks = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in _BLANK:
            i += 1
            continue
        if c == '#':
            break
        start = i
        if c in '"\'':
            j = text.find(c, i + 1)
            if j < 0:
                raise TableError(file, lineNo, 'unterminated quote: %s starts a string that does not end on this line'
                                 % c, len(toks) + 1, None, start + 1)
            j += 1
            if j < n and text[j] not in _BLANK and text[j] != '#':
                raise TableError(file, lineNo, 'unexpected %r right after the closing quote (values are separated by '
                                 'blanks)' % text[j], len(toks) + 1, None, j + 1)
        else:
            j = i
            while j < n and text[j] not in _BLANK and text[j] != '#':
                if text[j] in '"\'':
                    raise TableError(file, lineNo, 'stray quote %s inside an unquoted value (quote the whole value)'
                                     % text[j], len(toks) + 1, None, j + 1)
                j += 1
        toks.append((text[start:j], start + 1))
        i = j
    return toks


class TableParamReader(object):
    """Class for reading simulation parameters from text file.

    Each parameter is represented by one column, each parameter set by one line. Columns are separated by blanks.
    The first non-empty line contains column titles (without quotes); see the module documentation for the whole
    format (comments, ``=``, quotes, ``description``, ``name!`` and ``!NAME`` columns).

    :ivar file: the file name as given
    :ivar columns: the column names as written in the header (``rMean``, ``rMean!``, ``!OMP_NUM_THREADS`` …)
    :ivar headerLine: line number of the header
    :ivar values: ``{lineNumber: {columnName: rawText}}`` with ``=`` already resolved (names as in ``columns``)
    """

    def __init__(self, file):
        """Setup the reader class, read data into memory."""
        self.file = file
        try:
            with open(file, 'r', encoding='utf-8') as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise TableError(file, 0, 'cannot read the parameter table: %s' % e) from None
        self._parse(text.split('\n'))

    def _parse(self, lines):
        file = self.file
        self.columns, self.headerLine, self.values, self.rawLines = None, None, {}, {}
        self._chars = {}
        prev = None
        for idx, text in enumerate(lines):
            lineNo = idx + 1
            toks = _tokenize(text, file, lineNo)
            if not toks:
                continue
            if self.columns is None:
                self._header(toks, lineNo)
                continue
            nc = len(self.columns)
            if len(toks) < nc:
                k = len(toks)
                raise TableError(file, lineNo, 'missing value: the line has %d value%s but the header (line %d) has %d '
                                 'columns' % (k, '' if k == 1 else 's', self.headerLine, nc), k + 1, self.columns[k])
            if len(toks) > nc:
                raise TableError(file, lineNo, 'extra value %s: the header (line %d) has only %d columns'
                                 % (toks[nc][0], self.headerLine, nc), nc + 1, None, toks[nc][1])
            row = {}
            for c, ((val, ch), name) in enumerate(zip(toks, self.columns)):
                if val == '=':
                    if prev is None:
                        raise TableError(file, lineNo, "'=' repeats the value above, but this is the first parameter set",
                                         c + 1, name, ch)
                    val = prev[name]
                row[name] = val
            self.values[lineNo] = row
            self.rawLines[lineNo] = text
            self._chars[lineNo] = [ch for _, ch in toks]
            prev = row
        if self.columns is None:
            raise TableError(file, 0, 'the parameter table is empty (the first non-empty line must hold the column names)')
        self._describe()

    def _header(self, toks, lineNo):
        seen = {}
        for c, (name, ch) in enumerate(toks):
            if name[0] in '"\'':
                raise TableError(self.file, lineNo, 'column names are written without quotes: %s' % name, c + 1, None, ch)
            if name.startswith('!'):
                ok = _NAME.match(name[1:])
            else:
                ok = _NAME.match(name[:-1] if name.endswith('!') else name)
            if not ok or name in ('=', '*'):
                raise TableError(self.file, lineNo, "invalid column name %r (a Python name, optionally ending in '!', or "
                                 "'!' and an environment variable name)" % name, c + 1, None, ch)
            key = self.paramName(name)
            if key in seen:
                raise TableError(self.file, lineNo, 'column %r repeats column %d' % (name, seen[key] + 1), c + 1, name, ch)
            seen[key] = c
        self.columns = [t for t, _ in toks]
        self.headerLine = lineNo

    @staticmethod
    def paramName(column):
        """The Python name a column assigns (``rMean!`` → ``rMean``); ``!NAME`` columns are returned unchanged."""
        if column.endswith('!') and not column.startswith('!'):
            return column[:-1]
        return column

    def isParameter(self, column):
        """Whether the column gives a Python parameter (not ``description``, not ``!NAME``)."""
        return column != 'description' and not column.startswith('!')

    def _describe(self):
        self.descriptions = {}
        marked = [c for c in self.columns if self.isParameter(c) and c.endswith('!')]
        used = {}
        for l in sorted(self.values):
            row = self.values[l]
            if 'description' in row:
                d = unquote(row['description'])
            else:
                cols = marked or [c for c in self.columns if self.isParameter(c)]
                d = ','.join('%s=%s' % (self.paramName(c), unquote(row[c])) for c in cols)
            if d in used:
                d += '__line=%d__' % l
            used[d] = l
            self.descriptions[l] = d

    def lines(self):
        """Line numbers of the parameter sets, in order."""
        return sorted(self.values)

    def where(self, line, column):
        """(column number, character position) of a column name on a line, for error messages."""
        c = self.columns.index(column)
        chars = self._chars.get(line)
        return c + 1, (chars[c] if chars else None)

    def error(self, line, column, reason, cls=TableError):
        """A :class:`TableError` (or ``cls``) pointing at a value of the table."""
        c, ch = self.where(line, column)
        return cls(self.file, line, reason, c, column, ch)

    def paramDict(self):
        """Return dictionary ``{lineNumber: {name: rawValue, ..., 'description': description}}`` for every parameter
        set; names of ``name!`` columns lose the ``!``, ``!NAME`` columns keep theirs; values are the text as
        written (``=`` resolved, quotes kept), the description has no quotes."""
        ret = {}
        for l, row in self.values.items():
            d = {self.paramName(c): v for c, v in row.items() if c != 'description'}
            d['description'] = self.descriptions[l]
            ret[l] = d
        return ret

    def parameters(self, line):
        """``[(name, rawValue, column)]`` of the Python parameters of one line (no description, no ``!NAME``)."""
        row = self.values[line]
        return [(self.paramName(c), row[c], c) for c in self.columns if self.isParameter(c)]

    def environment(self, line):
        """``{NAME: value}`` of the ``!NAME`` columns of one line (quotes removed)."""
        row = self.values[line]
        return {c[1:]: unquote(row[c]) for c in self.columns if c.startswith('!')}

    def evaluated(self, line, skipDefaults=True):
        """``{name: value}`` of one line's parameters, evaluated (``*`` values are left out when skipDefaults)."""
        out = {}
        for name, raw, col in self.parameters(line):
            if raw == '*' and skipDefaults:
                continue
            c, ch = self.where(line, col)
            out[name] = evalValue(raw, self.file, line, c, col)
        return out


def readTable(file):
    """Shorthand: ``TableParamReader(file)``."""
    return TableParamReader(file)


def tableFromEnvironment():
    """The ``'file:line'`` a job was started with (``PARAM_TABLE``, or ``YADE_BATCH`` as newer versions name it),
    or None; an empty value (a stand-alone script run by the batch) also gives None."""
    for k in ('PARAM_TABLE', 'YADE_BATCH'):
        v = os.environ.get(k)
        if v:
            return v
    return None
