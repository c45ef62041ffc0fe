"""yade.plot: data padding and expansion, addAutoData, text/gnuplot output and figures (without a display)."""
import bz2
import contextlib
import gzip
import io
import math
import os
import shutil
import tempfile
import unittest

from yade import O, plot
from yade.minieigenHP import Matrix3, Vector3


def _same(a, b):
    """Lists equal, nan == nan."""
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
            continue
        if x != y:
            return False
    return True


class _PlotTestCase(unittest.TestCase):
    def setUp(self):
        O.reset()
        plot.reset()
        self.dir = tempfile.mkdtemp(prefix='yade-test-plot-')

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)
        plot.reset()


class TestAddData(_PlotTestCase):
    def testNanPaddingDocExample(self):
        plot.resetData()
        plot.addData(a=1)
        plot.addData(b=2)
        plot.addData(a=3, b=4)
        self.assertEqual(sorted(plot.data.keys()), ['a', 'b'])
        self.assertTrue(_same(plot.data['a'], [1, float('nan'), 3]))
        self.assertTrue(_same(plot.data['b'], [float('nan'), 2, 4]))
        self.assertEqual(repr(plot.data['a']), '[1, nan, 3]')

    def testVectorAndMatrixExpansion(self):
        plot.addData(c=Vector3(5, 6, 7), d=Matrix3(8, 9, 10, 11, 12, 13, 14, 15, 16))
        expected = {'c_x': [5.0], 'c_y': [6.0], 'c_z': [7.0], 'd_xx': [8.0], 'd_xy': [9.0], 'd_xz': [10.0],
                    'd_yx': [11.0], 'd_yy': [12.0], 'd_yz': [13.0], 'd_zx': [14.0], 'd_zy': [15.0], 'd_zz': [16.0]}
        self.assertEqual(plot.data, expected)
        self.assertIsInstance(plot.data['c_x'][0], float)

    def testNoArgumentAddsNanRowAndSplit(self):
        plot.addData(a=1, b=2)
        plot.addData()
        plot.splitData()
        self.assertEqual(len(plot.data['a']), 3)
        self.assertTrue(math.isnan(plot.data['a'][1]) and math.isnan(plot.data['b'][2]))

    def testDictFormAndFunnyNames(self):
        plot.addData({'x': 1}, **{'my funny column': 1e3})
        self.assertEqual(plot.data, {'x': [1], 'my funny column': [1e3]})

    def testResetReverse(self):
        plot.plots = {'a': ('b',)}
        plot.labels = {'a': 'A'}
        plot.addData(a=1, b=2)
        plot.addData(a=3, b=4)
        plot.reverseData()
        self.assertEqual(plot.data, {'a': [3, 1], 'b': [4, 2]})
        plot.resetData()
        self.assertEqual(plot.data, {})
        self.assertEqual(plot.plots, {'a': ('b',)})
        plot.reset()
        self.assertEqual((plot.data, plot.plots, plot.labels), ({}, {}, {}))

    def testModuleState(self):
        self.assertTrue(plot.live)
        self.assertEqual(plot.liveInterval, 1)
        self.assertTrue(plot.autozoom)
        self.assertIsInstance(plot.imgData, dict)
        self.assertTrue(hasattr(plot.matplotlib, 'rc'))
        self.assertTrue(plot.setLiveForceAlwaysUpdate(True))
        self.assertFalse(plot.setLiveForceAlwaysUpdate(False))


class TestAddAutoData(_PlotTestCase):
    def testDocExampleWithoutEngines(self):
        plot.plots = {'O.iter': ('O.time', None, 'numParticles=len(O.bodies)')}
        plot.addAutoData()
        self.assertEqual(plot.data, {'O.iter': [0], 'O.time': [0.0], 'numParticles': [0]})

    def testDictLikeAndNamedExpressions(self):
        counts = {'e1': 1.5, 'e2': 2.5}
        plot.plots = {'i=3*4': (counts, None, 'twice=2*counts_total'), ' i': ('bogus_name_xyz',)}
        counts_total = 4  # noqa: F841  (found through the caller's namespace)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            plot.addAutoData()  # the unknown name only prints a warning
        self.assertIn('bogus_name_xyz', out.getvalue())
        self.assertEqual(plot.data['i'], [12])
        self.assertEqual(plot.data['e1'], [1.5])
        self.assertEqual(plot.data['twice'], [8])
        self.assertNotIn('bogus_name_xyz', plot.data)


    def testEnergyDocExample(self):
        from yade import utils, wrapper
        needed = ('ForceResetter', 'GravityEngine', 'NewtonIntegrator', 'PyRunner')
        if not all(hasattr(wrapper, n) for n in needed):
            self.skipTest('engines of the doctest are not available')
        plot.plots = {'i=O.iter': (O.energy, None, 'total energy=O.energy.total()')}
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        O.dt = utils.PWaveTimeStep()
        O.engines = [wrapper.ForceResetter(), wrapper.GravityEngine(gravity=(0, 0, -10), warnOnce=False),
                     wrapper.NewtonIntegrator(damping=.4, kinSplit=True),
                     wrapper.PyRunner(command='yade.plot.addAutoData()', iterPeriod=1, initRun=True)]
        O.trackEnergy = True
        O.run(2, True)
        d = plot.data
        self.assertEqual(sorted(d), ['gravWork', 'i', 'kinRot', 'kinTrans', 'nonviscDamp', 'total energy'])
        self.assertEqual(d['i'], [0, 1])
        self.assertEqual(d['kinRot'], [0.0, 0.0])
        self.assertAlmostEqual(d['gravWork'][1], -25.13274, delta=1e-5)
        self.assertAlmostEqual(d['kinTrans'][1], 7.5398, delta=1e-4)
        self.assertAlmostEqual(d['nonviscDamp'][1], 10.0530, delta=1e-4)
        self.assertAlmostEqual(d['total energy'][1], -7.5398, delta=1e-4)


class TestSaveDataTxt(_PlotTestCase):
    def _fill(self):
        plot.addData(a=1, b=11, c=21, d=31)
        plot.addData(a=2, b=12, c=22, d=32)
        plot.addData(b=13.5)

    def _roundTrip(self, name, opener):
        import numpy
        self._fill()
        fn = os.path.join(self.dir, name)
        plot.saveDataTxt(fn, vars=('a', 'b', 'c'))
        with opener(fn, 'rt') as f:
            lines = f.read().split('\n')
        self.assertEqual(lines[0], '# a\t\tb\t\tc')
        self.assertEqual(lines[1], '1\t11\t21')
        self.assertEqual(lines[3], 'nan\t13.5\tnan')
        d = numpy.genfromtxt(fn, dtype=None, names=True)
        self.assertEqual(list(d.dtype.names), ['a', 'b', 'c'])
        self.assertEqual(list(d['b']), [11, 12, 13.5])
        self.assertEqual(list(d['a'][:2]), [1, 2])
        self.assertTrue(math.isnan(d['a'][2]))

    def testPlain(self):
        self._roundTrip('data.txt', open)

    def testGzip(self):
        self._roundTrip('data.txt.gz', gzip.open)
        with open(os.path.join(self.dir, 'data.txt.gz'), 'rb') as f:
            self.assertEqual(f.read(2), b'\x1f\x8b')

    def testBzip2(self):
        self._roundTrip('bbb.txt.bz2', bz2.open)
        with open(os.path.join(self.dir, 'bbb.txt.bz2'), 'rb') as f:
            self.assertEqual(f.read(3), b'BZh')

    def testDocTarGzName(self):
        import numpy
        plot.addData(a=1, b=11, c=21, d=31)
        plot.addData(a=2, b=12, c=22, d=32)
        fn = os.path.join(self.dir, 'dataFile.txt.tar.gz')
        plot.saveDataTxt(fn, vars=('a', 'b', 'c'))
        d = numpy.genfromtxt(fn, dtype=None, names=True)
        self.assertEqual(repr(d['a']), 'array([1, 2])')
        self.assertEqual(repr(d['b']), 'array([11, 12])')

    def testAllVarsSortedAndHeaders(self):
        plot.addData(zeta=1, alpha=2, mid=3)
        fn = os.path.join(self.dir, 'h.txt')
        plot.saveDataTxt(fn, headers={'rMean': .05})
        with open(fn) as f:
            lines = f.read().split('\n')
        self.assertEqual(lines[0], '# rMean=\t0.05')
        self.assertEqual(lines[1], '# alpha\t\tmid\t\tzeta')
        self.assertEqual(lines[2], '2\t3\t1')


class TestSaveGnuplot(_PlotTestCase):
    def testFiles(self):
        for i in range(5):
            plot.addData(i=i, a=i * i, b=-i, c=2 * i)
        plot.plots = {'i': ('a', None, 'b'), 'a ': ('c',)}
        base = os.path.join(self.dir, 'job')
        ret = plot.saveGnuplot(base, comment='two\nlines')
        self.assertEqual(ret, base + '.gnuplot')
        self.assertTrue(os.path.exists(base + '.data.bz2'))
        with bz2.open(base + '.data.bz2', 'rt') as f:
            self.assertEqual(f.readline(), '# a\t\tb\t\tc\t\ti\n')
        with open(ret) as f:
            g = f.read()
        self.assertIn('"< bzcat job.data.bz2"', g)
        self.assertIn('set term wxt 0 persist', g)
        self.assertIn('set term wxt 1 persist', g)
        self.assertIn("set datafile missing 'nan'", g)
        self.assertIn('using 4:1', g)  # i (column 4) against a (column 1)
        self.assertIn('axes x1y2', g)
        self.assertIn('# two\n# lines\n', g)
        ret2 = plot.saveGnuplot(base + '2', term='png', varData=True)
        with open(ret2) as f:
            g2 = f.read()
        self.assertIn("set term png; set output 'job2.0.png'", g2)
        self.assertIn('dataFile="< bzcat job2.data.bz2"', g2)


class TestFigures(_PlotTestCase):
    def _fill(self):
        for i in range(10):
            plot.addData(i=i, a=i * i, b=-i, c=2 * i, d=i + 1, e=3)

    def testDocNoShowSavefig(self):
        plot.plots = {'foo': ('bar',)}
        fn = os.path.join(self.dir, 'someFile.pdf')
        plot.plot(noShow=True).savefig(fn)
        self.assertTrue(os.path.exists(fn))

    def testLinesAxesAndCallable(self):
        from matplotlib.figure import Figure
        self._fill()
        names = ['d', 'e']
        plot.plots = {'i': ('a', ('b', 'r--'), None, 'c'), 'i ': (lambda: names,)}
        fig = plot.plot(noShow=True)
        self.assertIsInstance(fig, Figure)
        # the first plot has a left and a right axes, the second one only a left one
        self.assertEqual(len(fig.axes), 3)
        self.assertEqual(sorted(len(a.lines) for a in fig.axes), [1, 2, 2])
        left = fig.axes[0]
        self.assertEqual([l.get_label() for l in left.lines], ['a', 'b'])
        self.assertEqual(left.lines[1].get_linestyle(), '--')
        self.assertEqual(list(left.lines[0].get_ydata()), [float(i * i) for i in range(10)])
        self.assertEqual(left.get_xlabel(), 'i')
        second = [a for a in fig.axes if [l.get_label() for l in a.lines] == ['d', 'e']]
        self.assertEqual(len(second), 1)
        fn = os.path.join(self.dir, 'fig.png')
        fig.savefig(fn)
        with open(fn, 'rb') as f:
            self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n')

    def testEnergyLikeSpecs(self):
        self._fill()
        energy = {'kin': 1., 'grav': 2.}
        plot.plots = {'i': ('a', None, energy.keys), ' i ': (energy,)}
        plot.labels = {'a': '$a_{sq}$'}
        figs = plot.plot(noShow=True, subPlots=False)
        self.assertEqual(len(figs), 2)
        self.assertEqual([len(a.lines) for a in figs[0].axes], [1, 2])
        self.assertEqual(figs[0].axes[0].lines[0].get_label(), '$a_{sq}$')
        self.assertEqual(len(figs[1].axes[0].lines), 2)
        # single figure is returned as such (documented backwards compatibility)
        plot.plots = {'i': ('a',)}
        self.assertFalse(isinstance(plot.plot(noShow=True, subPlots=False), list))

    def testPlotWithoutDisplayDoesNotRaise(self):
        self._fill()
        plot.plots = {'i': ('a',)}
        saved = os.environ.pop('DISPLAY', None)
        try:
            self.assertIsNone(plot.plot())
        finally:
            if saved is not None:
                os.environ['DISPLAY'] = saved

    def testLiveRefresh(self):
        # the live figures are refreshed by a GUI timer calling plot._liveTick(); drive it by hand here
        from matplotlib.figure import Figure
        self._fill()
        names = ['d']
        plot.plots = {'i': ('a', None, lambda: names)}
        figs, subs = plot._buildFigures(True, Figure)
        plot._live = dict(figs=figs, subplots=subs, timer=None, version=plot._dataVersion)
        try:
            line = subs[0].lines[0][0]
            self.assertEqual(len(line.get_xdata()), 10)
            plot.addData(i=10, a=100, d=11)
            plot._liveTick()
            self.assertEqual(len(line.get_xdata()), 11)
            self.assertEqual(line.get_ydata()[-1], 100)
            names.append('e')  # a callable spec giving a new name: the plot is redrawn with the new line
            plot.addData(i=11, a=121, d=12, e=3)
            plot._liveTick()
            self.assertEqual([n for l, n in subs[0].lines], ['a', 'd', 'e'])
            plot.live = False
            plot.addData(i=12, a=144)
            plot._liveTick()
            self.assertEqual(len(subs[0].lines[0][0].get_xdata()), 12)  # not refreshed
        finally:
            plot.live = True
            plot._live = None

    def testSavePlotSequence(self):
        self._fill()
        plot.plots = {'i': ('a', None, 'b')}
        files = plot.savePlotSequence(os.path.join(self.dir, 'seq'), stride=4, title='Title\n\nsub', titleFrames=2,
                                      lastFrames=3)
        self.assertEqual(len(files), 2 + 3 + 3)  # title x2, frames at rows 4, 8, 10, last frame x3
        for f in set(files):
            self.assertTrue(os.path.exists(f))
