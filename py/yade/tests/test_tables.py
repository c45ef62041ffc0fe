"""Parameter tables (yade.tables.TableParamReader) and readParamsFromTable, saveVars/loadVars, runningInBatch,
waitIfBatch: every bullet of the documented table format, and errors that name the file, the line and the column."""
import math
import os
import shutil
import subprocess
import tempfile
import textwrap
import unittest

import yade
from yade import O, tables, utils
from yade.tables import TableError, TableNameError, TableParamReader
from yade.tests import yadeExecutable

# the documentation's example table (user's manual, "Batch queuing and execution")
DOC_TABLE = '''description density initialVelocity # first non-empty line are column headings
reference    2400    10
hi_v         =       20                  # = to use value from previous line
lo_v         =        5
# comments are allowed
hi_rho       5000    10
# blank lines as well:

hi_rho_v     =       20
hi_rh0_lo_v  =        5
'''


class _TmpDir(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='yade-test-tables-')

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def table(self, text, name='t.table'):
        p = os.path.join(self.dir, name)
        with open(p, 'w') as f:
            f.write(textwrap.dedent(text))
        return p

    def assertTableError(self, text, line, column=None, columnName=None, char=None, words=(), cls=TableError):
        p = self.table(text)
        with self.assertRaises(cls) as cm:
            TableParamReader(p)
        e = cm.exception
        self.assertEqual((e.file, e.line), (p, line), str(e))
        msg = str(e)
        self.assertTrue(msg.startswith('%s:%d:' % (p, line)), msg)
        if column is not None:
            self.assertEqual(e.column, column, msg)
            self.assertIn('column %d' % column, msg)
        if columnName is not None:
            self.assertEqual(e.columnName, columnName, msg)
            self.assertIn("'%s'" % columnName, msg)
        if char is not None:
            self.assertEqual(e.char, char, msg)
            self.assertTrue(msg.startswith('%s:%d:%d:' % (p, line, char)), msg)
        for w in words:
            self.assertIn(w, msg)
        return e


class TestTableFormat(_TmpDir):
    def testDocumentedExample(self):
        r = TableParamReader(self.table(DOC_TABLE))
        self.assertEqual(r.lines(), [2, 3, 4, 6, 9, 10])  # real line numbers: comments and blank lines are counted
        d = r.paramDict()
        self.assertEqual(d[2], {'description': 'reference', 'density': '2400', 'initialVelocity': '10'})
        self.assertEqual(d[3], {'description': 'hi_v', 'density': '2400', 'initialVelocity': '20'})  # '=' repeats
        self.assertEqual(d[4]['density'], '2400')  # '=' after '=' repeats the value further up
        self.assertEqual(d[9], {'description': 'hi_rho_v', 'density': '5000', 'initialVelocity': '20'})
        self.assertEqual(d[10]['density'], '5000')
        self.assertEqual(r.evaluated(6), {'density': 5000, 'initialVelocity': 10})

    def testHeaderIsFirstNonEmptyLineAndCommentsAnywhere(self):
        r = TableParamReader(self.table('''
            # a comment before the header

            a b   # the header
            1 2 # trailing comment
               # indented comment
            3 4#comment right after a value
        '''))
        self.assertEqual(r.headerLine, 4)
        self.assertEqual(r.columns, ['a', 'b'])
        self.assertEqual(r.lines(), [5, 7])
        self.assertEqual(r.paramDict()[7], {'a': '3', 'b': '4', 'description': 'a=3,b=4'})

    def testTabsAndBlanksSeparate(self):
        r = TableParamReader(self.table('a\t\tb \t c\n1\t2   3\n\t4 \t 5\t6\t\n'))
        self.assertEqual(r.evaluated(2), {'a': 1, 'b': 2, 'c': 3})
        self.assertEqual(r.evaluated(3), {'a': 4, 'b': 5, 'c': 6})

    def testValuesArePythonWithMath(self):
        r = TableParamReader(self.table('a b c d\n.05 1e6 pi/4 [1,2]\n'))
        self.assertEqual(r.evaluated(2), {'a': .05, 'b': 1e6, 'c': math.pi / 4, 'd': [1, 2]})

    def testQuotedStrings(self):
        r = TableParamReader(self.table('''
            name other  third
            "a b"  'x'  "with # hash"
            =      "y"  =
        '''))
        self.assertEqual(r.evaluated(3), {'name': 'a b', 'other': 'x', 'third': 'with # hash'})
        self.assertEqual(r.evaluated(4), {'name': 'a b', 'other': 'y', 'third': 'with # hash'})
        self.assertEqual(r.paramDict()[3]['name'], '"a b"')  # the raw text keeps its quotes
        self.assertEqual(r.descriptions[3], 'name=a b,other=x,third=with # hash')  # the description has none

    def testDescriptionColumnSynthesisAndRepeats(self):
        r = TableParamReader(self.table('''
            a b
            1 2
            1 3
            1 2
        '''))
        self.assertEqual([r.descriptions[l] for l in r.lines()], ['a=1,b=2', 'a=1,b=3', 'a=1,b=2__line=5__'])
        # only the columns whose names end in ! make the description; the ! is not part of the name
        r = TableParamReader(self.table('''
            a! b c!
            1  2 'z'
        '''))
        self.assertEqual(r.descriptions[3], 'a=1,c=z')
        self.assertEqual(r.evaluated(3), {'a': 1, 'b': 2, 'c': 'z'})
        self.assertEqual(r.paramDict()[3], {'a': '1', 'b': '2', 'c': "'z'", 'description': 'a=1,c=z'})
        # an explicit description column wins, and is no parameter
        r = TableParamReader(self.table('description a\n"my run" 1\n'))
        self.assertEqual(r.descriptions[2], 'my run')
        self.assertEqual(r.evaluated(2), {'a': 1})

    def testEnvironmentColumns(self):
        r = TableParamReader(self.table('''
            !OMP_NUM_THREADS  a   !MYVAR
            2                 1   "hello"
            =                 2   =
        '''))
        self.assertEqual(r.environment(3), {'OMP_NUM_THREADS': '2', 'MYVAR': 'hello'})
        self.assertEqual(r.environment(4), {'OMP_NUM_THREADS': '2', 'MYVAR': 'hello'})
        self.assertEqual(r.evaluated(3), {'a': 1})  # not parameters
        self.assertEqual(r.descriptions[3], 'a=1')  # and not in the description
        self.assertEqual(r.paramDict()[3]['!OMP_NUM_THREADS'], '2')

    def testStarLeavesTheDefault(self):
        r = TableParamReader(self.table('a b\n1 *\n'))
        self.assertEqual(r.evaluated(2), {'a': 1})

    # ---- errors: file, line and column named ----
    def testMissingValue(self):
        self.assertTableError('a b c\n1 2 3\n4 5 # c is missing\n', 3, 3, 'c', words=['missing value', 'header (line 1) has 3'])

    def testExtraValue(self):
        self.assertTableError('a b\n1 2 3\n', 2, 3, char=5, words=['extra value 3'])

    def testUnterminatedQuote(self):
        self.assertTableError('a b\n1 "abc\n', 2, 2, char=3, words=['unterminated quote'])
        self.assertTableError("a b\n'x' 'abc\n", 2, 2, char=5, words=['unterminated quote'])

    def testStrayQuotes(self):
        self.assertTableError('a b\n1 ab"c\n', 2, 2, char=5, words=['stray quote'])
        self.assertTableError('a b\n1 "ab"c\n', 2, 2, char=7, words=['after the closing quote'])

    def testEqualsOnTheFirstSet(self):
        self.assertTableError('# c\na b\n\n1 =\n', 4, 2, 'b', char=3, words=["'='"])

    def testBadHeader(self):
        self.assertTableError('a 1b\n1 2\n', 1, 2, char=3, words=['invalid column name'])
        self.assertTableError('a "b"\n1 2\n', 1, 2, words=['without quotes'])
        self.assertTableError('a b a\n1 2 3\n', 1, 3, 'a', words=['repeats column 1'])
        self.assertTableError('a a!\n1 2\n', 1, 2, 'a!', words=['repeats column 1'])

    def testEmptyAndMissingFile(self):
        self.assertTableError('# nothing\n\n', 0, words=['empty'])
        with self.assertRaises(TableError) as cm:
            TableParamReader(os.path.join(self.dir, 'nope.table'))
        self.assertIn('nope.table', str(cm.exception))
        self.assertIn('cannot read', str(cm.exception))

    def testValueThatCannotBeEvaluated(self):
        p = self.table('a   b\n1   foo\n')
        r = TableParamReader(p)
        with self.assertRaises(TableError) as cm:
            r.evaluated(2)
        msg = str(cm.exception)
        self.assertTrue(msg.startswith(p + ':2:'), msg)
        self.assertIn("column 2 ('b')", msg)
        self.assertIn('must be quoted', msg)

    def testErrorsAreValueErrors(self):
        self.assertTrue(issubclass(TableError, ValueError))
        self.assertTrue(issubclass(TableNameError, NameError))

    def testParseTableFileLine(self):
        self.assertEqual(tables.parseTableFileLine('a.table:4'), ('a.table', 4))
        self.assertEqual(tables.parseTableFileLine('dir:x/a.table:12'), ('dir:x/a.table', 12))
        for bad in ('a.table', 'a.table:x'):
            with self.assertRaises(ValueError):
                tables.parseTableFileLine(bad)


class _Env(object):
    """Temporarily set (or unset, with None) environment variables."""

    def __init__(self, **kw):
        self.kw, self.old = kw, {}

    def __enter__(self):
        for k, v in self.kw.items():
            self.old[k] = os.environ.get(k)
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v

    def __exit__(self, *a):
        for k, v in self.old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _call(src):
    """Run src in a fresh namespace (as a script's __main__ would be) and return the namespace."""
    ns = {'readParamsFromTable': utils.readParamsFromTable}
    exec(textwrap.dedent(src), ns)
    return ns


class TestReadParamsFromTable(_TmpDir):
    def setUp(self):
        _TmpDir.setUp(self)
        O.reset()
        self.env = _Env(PARAM_TABLE=None, YADE_BATCH=None)
        self.env.__enter__()

    def tearDown(self):
        self.env.__exit__()
        O.reset()
        _TmpDir.tearDown(self)

    def testFromTableFileLine(self):
        p = self.table(DOC_TABLE)
        ns = _call('n = readParamsFromTable(%r, gravity=-9.81, density=2400, initialVelocity=20)' % (p + ':4'))
        self.assertEqual(ns['n'], 2)  # assigned from the table
        self.assertEqual((ns['gravity'], ns['density'], ns['initialVelocity']), (-9.81, 2400, 5))  # caller's namespace
        from yade.params import table
        self.assertEqual((table.gravity, table.density, table.initialVelocity), (-9.81, 2400, 5))
        ns2 = {}
        exec('from yade.params.table import *', ns2)
        self.assertEqual(ns2['initialVelocity'], 5)
        import yade.params.table
        self.assertIs(yade.params.table, table)
        self.assertEqual(O.tags['description'], 'lo_v')
        self.assertEqual(O.tags['params'], 'density=2400,initialVelocity=5')
        self.assertEqual(O.tags['defaultParams'], 'gravity=-9.81')
        self.assertEqual(O.tags['d.id'], 'lo_v.' + O.tags['id'])
        self.assertEqual(O.tags['id.d'], O.tags['id'] + '.lo_v')

    def testFromPARAM_TABLE(self):
        p = self.table('rMean rRelFuzz maxLoad\n.05 .1 1e6\n.05 .2 1e6\n.05 .3 1e6\n')
        with _Env(PARAM_TABLE=p + ':3'):
            self.assertTrue(utils.runningInBatch())
            ns = _call('readParamsFromTable(rMean=.01, rRelFuzz=0, maxLoad=1, minLoad=1e4)')
            utils.waitIfBatch()  # nothing runs: returns at once
        self.assertEqual((ns['rMean'], ns['rRelFuzz'], ns['maxLoad'], ns['minLoad']), (.05, .2, 1e6, 1e4))
        self.assertEqual(O.tags['description'], 'rMean=.05,rRelFuzz=.2,maxLoad=1e6')
        with _Env(PARAM_TABLE=None, YADE_BATCH=p + ':4'):  # the newer name works as well
            ns = _call('readParamsFromTable(rMean=.01, rRelFuzz=0, maxLoad=1, minLoad=1e4)')
        self.assertEqual(ns['rRelFuzz'], .3)

    def testOutsideABatchTheDefaultsAreUsed(self):
        self.assertFalse(utils.runningInBatch())
        utils.waitIfBatch()
        ns = _call('n = readParamsFromTable(noTableOk=True, damping=.2, name="x")')
        self.assertEqual((ns['n'], ns['damping'], ns['name']), (0, .2, 'x'))
        from yade.params import table
        self.assertEqual(table.damping, .2)
        self.assertEqual(O.tags['params'], '')
        self.assertEqual(O.tags['defaultParams'], "damping=0.2,name='x'")
        self.assertEqual(O.tags['d.id'], O.tags['id'])
        with self.assertRaises(EnvironmentError):
            _call('readParamsFromTable(noTableOk=False, damping=.2)')

    def testUnknownColumn(self):
        p = self.table('a   b   c\n1   2   3\n')
        with self.assertRaises(TableNameError) as cm:
            _call('readParamsFromTable(%r, a=0, c=0)' % (p + ':2'))
        msg = str(cm.exception)
        self.assertTrue(isinstance(cm.exception, NameError))
        self.assertTrue(msg.startswith('%s:2:5:' % p), msg)
        self.assertIn("column 2 ('b')", msg)
        self.assertIn('no default value', msg)
        ns = _call('readParamsFromTable(%r, unknownOk=True, a=0)' % (p + ':2'))
        self.assertEqual((ns['a'], ns['b'], ns['c']), (1, 2, 3))

    def testBadLineAndBadValue(self):
        p = self.table('a\n1\nfoo\n')
        with self.assertRaises(TableError) as cm:
            _call('readParamsFromTable(%r, a=0)' % (p + ':7'))
        self.assertIn('%s:7:' % p, str(cm.exception))
        self.assertIn('lines 2, 3', str(cm.exception))
        with self.assertRaises(TableError) as cm:
            _call('readParamsFromTable(%r, a=0)' % (p + ':3'))
        self.assertIn("%s:3: column 1 ('a')" % p, str(cm.exception))

    def testEnvironmentColumnsOutsideTheBatch(self):
        p = self.table('!YADE_TEST_TABLE_VAR a\n"v1" 1\n')
        with _Env(YADE_TEST_TABLE_VAR=None):
            ns = _call('readParamsFromTable(%r, a=0)' % (p + ':2'))
            self.assertEqual(os.environ.get('YADE_TEST_TABLE_VAR'), 'v1')
        self.assertNotIn('YADE_TEST_TABLE_VAR', ns)

    def testSaveVarsLoadVars(self):
        # the documentation's example
        a = 45
        b = math.pi / 3
        utils.saveVars('ab', a=a, b=b)
        O.saveTmp('tables-test')
        O.reset()
        O.loadTmp('tables-test')
        utils.loadVars('ab')
        self.assertEqual(yade.params.ab.a, 45)
        from yade.params import ab
        self.assertEqual((ab.a, ab.b), (45, 1.0471975511965976))
        ns = {}
        exec('from yade.params import *', ns)
        self.assertEqual(ns['ab'].b, b)
        utils.saveVars('ab', loadNow=True, c=3)  # inserted next to the others
        self.assertEqual((ab.a, ab.c), (45, 3))
        with self.assertRaises(KeyError):
            utils.loadVars('no-such-mark')

    def testInAJobStartedWithPARAM_TABLE(self):
        # a yade process as the batch starts it: PARAM_TABLE in its environment
        p = self.table('description rMean\n"small" .04\n"large" .08\n')
        script = os.path.join(self.dir, 's.py')
        with open(script, 'w') as f:
            f.write('readParamsFromTable(rMean=.01, minLoad=3)\nfrom yade.params.table import *\n'
                    'from yade.params import table\n'
                    'print("VALUES", rMean, minLoad, table.rMean, O.tags["description"], runningInBatch())\n')
        env = dict(os.environ, PARAM_TABLE=p + ':3')
        env.pop('PYTHONPATH', None)
        r = subprocess.run([yadeExecutable(), '-n', '-x', script], cwd=self.dir, env=env, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('VALUES 0.08 3 0.08 large True', r.stdout)
        env.pop('PARAM_TABLE')
        r = subprocess.run([yadeExecutable(), '-n', '-x', script], cwd=self.dir, env=env, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('VALUES 0.01 3 0.01  False', r.stdout)

    def testScriptsSeeTheFunctionsWithoutPrefix(self):
        # runtime.startupNamespace puts every name of utils.__all__ into the scripts' namespace
        for n in ('readParamsFromTable', 'TableParamReader', 'saveVars', 'loadVars', 'runningInBatch', 'waitIfBatch'):
            self.assertIn(n, utils.__all__)
        self.assertIs(utils.TableParamReader, TableParamReader)
