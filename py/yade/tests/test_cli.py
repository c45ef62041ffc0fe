"""The yade command line, as a user meets it: run in a separate process."""
import os
import subprocess
import tempfile
import textwrap
import unittest

from yade.tests import yadeExecutable


def runYade(args, script=None, timeout=120, env=None):
    """Run yade with args ('@script' standing for the script's path) in a temporary directory; env: variables to add."""
    with tempfile.TemporaryDirectory() as d:
        cmd = [yadeExecutable()] + list(args)
        if script is not None:
            p = os.path.join(d, 'script.py')
            with open(p, 'w') as f:
                f.write(textwrap.dedent(script))
            cmd = [c if c != '@script' else p for c in cmd]
        e = dict(os.environ, **(env or {}))
        e.pop('PYTHONPATH', None)
        r = subprocess.run(cmd, cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                           env=e, universal_newlines=True)
        return r.returncode, r.stdout, r.stderr


class TestCommandLine(unittest.TestCase):
    def testVersion(self):
        rc, out, err = runYade(['-v'])
        self.assertEqual(rc, 0)
        self.assertTrue(out.startswith('Yade version: '), out)

    def testHelpListsTheOptions(self):
        rc, out, err = runYade(['-h'])
        self.assertEqual(rc, 0)
        for opt in ('--threads', '--cores', '--update', '--nice', '-x', '-f', '-n', '--test', '--check', '--performance',
                    '--stdperformance', '--quickperformance', '--no-gdb', '--version'):
            self.assertIn(opt, out)

    def testScriptWithArgumentsAndNamespace(self):
        rc, out, err = runYade(['-x', '@script', 'a1', '--b2'], script='''
            import sys
            print('ARGS', sys.argv[1:])
            s = sphere((0,0,0), 1)
            print('MASS %.9f' % s.state.mass)
            print('NAMES', all(n in globals() for n in ('O','Sphere','FrictMat','Vector3','Quaternion','facet','wall','box','PWaveTimeStep','utils','pi','sin')))
            import yade.wrapper, yade.utils, yade.config, yade.minieigenHP, minieigen
            print('MINIEIGEN', minieigen.Vector3 is Vector3)
            O.bodies.append(s)
            print('LEN', len(O.bodies))
        ''')
        self.assertEqual(rc, 0, err)
        self.assertIn("ARGS ['a1', '--b2']", out)
        self.assertIn('MASS 4188.790204786', out)
        self.assertIn('NAMES True', out)
        self.assertIn('MINIEIGEN True', out)
        self.assertIn('LEN 1', out)

    def testExceptionGivesTracebackAndStatus(self):
        rc, out, err = runYade(['-x', '@script'], script='''
            O.bodies[100]
        ''')
        self.assertNotEqual(rc, 0)
        self.assertIn('Traceback', err)
        self.assertIn('IndexError: Body id out of range.', err)

    def testSysExit(self):
        rc, out, err = runYade(['-x', '@script'], script='import sys\nsys.exit(3)\n')
        self.assertEqual(rc, 3)

    def testStaysAtPromptWithoutX(self):
        # without -x the prompt follows the script; with stdin at end of file it leaves normally
        rc, out, err = runYade(['@script'], script='print("SCRIPT RAN")\n')
        self.assertEqual(rc, 0, err)
        self.assertIn('SCRIPT RAN', out)
        self.assertIn('Yade: normal exit.', out)

    def testUnavailableOptionsSaySoAndFail(self):
        for opt in (['--performance'], ['--stdperformance'], ['--quickperformance']):
            rc, out, err = runYade(opt)
            self.assertEqual(rc, 2, opt)
            self.assertIn('not available in this version yet', err, opt)

    def testBadOptionFails(self):
        rc, out, err = runYade(['--no-such-option'])
        self.assertEqual(rc, 2)
        rc, out, err = runYade(['-x', 'missing-script.py'])
        self.assertNotEqual(rc, 0)
        self.assertIn('no such script', err)

    def testThreads(self):
        rc, out, err = runYade(['-j', '2', '-x', '@script'], script='print("THREADS", O.numThreads)\n')
        self.assertEqual(rc, 0, err)
        self.assertIn('THREADS 2', out)
        script = 'import os\nprint("THREADS", O.numThreads, "AFFINITY", sorted(os.sched_getaffinity(0)))\n'
        rc, out, err = runYade(['--cores', '0', '-x', '@script'], script=script)
        self.assertEqual(rc, 0, err)
        self.assertIn('THREADS 1 AFFINITY [0]', out)
        if len(os.sched_getaffinity(0)) >= 2:
            cores = sorted(os.sched_getaffinity(0))[:2]
            rc, out, err = runYade(['--cores', '%d,%d' % tuple(cores), '-x', '@script'], script=script)
            self.assertEqual(rc, 0, err)
            self.assertIn('THREADS 2 AFFINITY %s' % cores, out)
        rc, out, err = runYade(['-j', '0', '-x', '@script'], script='pass\n')
        self.assertNotEqual(rc, 0)

    def testRunsFromAnyDirectory(self):
        # started from a directory that has nothing of yade in it, by a relative script path: the package is found
        # beside the executable, not in the working directory
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, 'run.py'), 'w') as f:
                f.write('import os, yade\nprint("CWD", os.getcwd())\nprint("PKG", os.path.realpath(os.path.dirname(yade.__file__)))\n')
            e = dict(os.environ)
            e.pop('PYTHONPATH', None)
            r = subprocess.run([yadeExecutable(), '-n', '-x', 'run.py'], cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=120, env=e, universal_newlines=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('CWD %s' % os.path.realpath(d), r.stdout.replace(d, os.path.realpath(d)))
        pkg = os.path.realpath(os.path.join(os.path.dirname(yadeExecutable()), '..', 'lib', 'yade', 'py', 'yade'))
        self.assertIn('PKG %s' % pkg, r.stdout)

    def testPythonExceptionInLoopReported(self):
        # an exception raised inside the loop (a PyRunner) stops it; its traceback is printed, O.run(n, True) re-raises
        # it, and the script fails there unless it catches it
        script = '''
            def failing():
                raise ZeroDivisionError('raised inside the loop at %d' % O.iter)
            O.engines = [PyRunner(iterPeriod=1, initRun=True, command='if O.iter == 7: failing()')]
            @BODY
            print('ITER', O.iter)
        '''
        rc, out, err = runYade(['-x', '@script'], script=script.replace('@BODY', '''try:
                O.run(10, True)
            except RuntimeError as e:
                print('RERAISED', 'ZeroDivisionError' in str(e), 'raised inside the loop at 7' in str(e))'''))
        self.assertEqual(rc, 0, out + err)  # (caught by the script)
        self.assertIn('RERAISED True True', out)
        self.assertIn('ITER 7', out)
        self.assertIn('the simulation loop stopped on an exception at iteration 7', err)
        self.assertIn("failing()", err)  # the traceback
        rc, out, err = runYade(['-x', '@script'], script=script.replace('@BODY', 'O.run(10, True)'))
        self.assertEqual(rc, 1, out + err)  # not caught: the script fails there
        self.assertNotIn('ITER', out)
        self.assertIn('ZeroDivisionError: raised inside the loop at 7', err)

    def testLoopErrorNobodyCollectedFailsTheRun(self):
        # a script that leaves a run in the background, whose loop then stops on an exception, ends with status 1
        # (the error printed when it happened); one that collected it with O.wait() decides for itself
        script = '''
            import time
            O.engines = [PyRunner(iterPeriod=1, initRun=True, command='raise ValueError("loop failed on purpose")')]
            O.run()
            while O.running:
                time.sleep(.01)
            %s
            print('SCRIPT ENDED')
        '''
        rc, out, err = runYade(['-n', '-x', '@script'], script=script % 'pass')
        self.assertEqual(rc, 1, out + err)
        self.assertIn('SCRIPT ENDED', out)
        self.assertIn('loop failed on purpose', err)
        rc, out, err = runYade(['-n', '-x', '@script'], script=script % '''
            try:
                O.wait()
            except RuntimeError as e:
                print('COLLECTED', 'loop failed on purpose' in str(e))''')
        self.assertEqual(rc, 0, out + err)
        self.assertIn('COLLECTED True', out)


class TestThreads(unittest.TestCase):
    def testResultsDoNotDependOnThreadCount(self):
        # the same deposition on 1 and 2 threads: only the order of force summation differs (round-off). Collisions
        # amplify round-off chaotically (measured: 0 at 1000 steps, 3e-14 m at 2000, 1e-3 m at 3000), so compare
        # at 1500 steps, where any real dependence on threads (a race, a lost force) would show far above 1e-9 m.
        script = '''
            from yade import pack
            O.bodies.append(geom.facetBox((.5,.5,.5),(.5,.5,.5),wallMask=31))
            sp = pack.SpherePack(); sp.makeCloud((0,0,0),(1,1,1),rMean=.04,rRelFuzz=.3,seed=7); sp.toSimulation()
            O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(),Bo1_Facet_Aabb()]),
                InteractionLoop([Ig2_Sphere_Sphere_ScGeom(),Ig2_Facet_Sphere_ScGeom()],[Ip2_FrictMat_FrictMat_FrictPhys()],[Law2_ScGeom_FrictPhys_CundallStrack()]),
                NewtonIntegrator(gravity=(0,0,-9.81),damping=0.4)]
            O.dt = .5*PWaveTimeStep()
            O.run(1500, True)
            print('THREADS', O.numThreads, 'CONTACTS', O.interactions.countReal(), 'ALL', len(O.interactions))
            for b in O.bodies: print('P %d %.17g %.17g %.17g' % (b.id, b.state.pos[0], b.state.pos[1], b.state.pos[2]))
        '''
        res = {}
        for j in ('1', '2'):
            rc, out, err = runYade(['-j', j, '-x', '@script'], script=script, timeout=300)
            self.assertEqual(rc, 0, err)
            self.assertIn('THREADS ' + j, out)
            self.assertGreater(int(out.split('ALL ')[1].split()[0]), 1000)  # large enough for the parallel loop
            res[j] = {int(l.split()[1]): [float(x) for x in l.split()[2:]] for l in out.splitlines() if l.startswith('P ')}
        self.assertEqual(res['1'].keys(), res['2'].keys())
        worst = max(max(abs(a - b) for a, b in zip(res['1'][k], res['2'][k])) for k in res['1'])
        self.assertLess(worst, 1e-9)  # metres; the spheres fell ~0.1 m by then


class TestInterrupt(unittest.TestCase):
    def testCtrlCPausesAWaitingRun(self):
        rc, out, err = runYade(['-x', '@script'], script='''
            import os, signal, threading
            O.engines = [PyRunner(command='import time; time.sleep(0.001)', iterPeriod=1)]
            threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
            try:
                O.run(10**9, True)
            except KeyboardInterrupt:
                print('INTERRUPTED', O.running)
        ''', timeout=60)
        self.assertEqual(rc, 0, err)
        self.assertIn('INTERRUPTED False', out)
