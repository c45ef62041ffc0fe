"""Python against the running loop (doc/DESIGN.md, "Python against the loop"): every access from Python waits for the
end of the current step, O.hold() keeps the loop between two steps for a block, and the stress harness (yade.stress)
finds no crash, hang or inconsistent view on 1, 2 and 3 threads."""
import builtins
import re
import threading
import time
import unittest

from yade import O
from yade.tests.test_cli import runYade
from yade.utils import sphere, wall
from yade.wrapper import GlobalEngine, PyRunner


def slowStepEngines():
    """A PyRunner whose step lasts ~5 ms with the GIL released (time.sleep), marking builtins.inStep meanwhile."""
    builtins.inStep = False
    return [GlobalEngine(), PyRunner(iterPeriod=1, command='import builtins, time\nbuiltins.inStep = True\ntime.sleep(.005)\nbuiltins.inStep = False')]


class TestAccessWaitsForStep(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.bodies.append([sphere((0, 0, i), .5) for i in range(3)])

    def tearDown(self):
        O.pause()

    def testAccessesNeverMeetAStep(self):
        # each step moves body 0 to x=1 at its start and back to 0 at its end, sleeping between (GIL released): an
        # access reads it at 0 only if it never overlaps a step. (Each read below is one access; what comes after it in
        # Python is not, and may well meet a step.)
        builtins.inStep = False
        O.engines = [GlobalEngine(), PyRunner(iterPeriod=1, command='import time\nO.bodies[0].state.pos = (1, 0, 0)\ntime.sleep(.005)\nO.bodies[0].state.pos = (0, 0, 0)')]
        O.bodies[0].state.pos = (0, 0, 0)
        st = O.bodies[0].state
        O.run()
        seen = []
        t0 = time.time()
        while time.time() - t0 < .3:
            seen.append(st.pos[0])                # an attribute
            seen.append(O.bodies[0].state.pos[0] if len(O.bodies) else 0)
            seen.append(st.dict()['pos'][0])      # dict()
        it = O.iter
        O.pause()
        self.assertGreater(it, 5)                 # the loop ran meanwhile
        self.assertGreater(len(seen), 30)
        self.assertEqual(len([x for x in seen if x != 0]), 0, 'an access from Python ran while a step was in progress')
        self.assertGreater(O._parks, 0)

    def testHoldKeepsTheLoopBetweenSteps(self):
        O.engines = slowStepEngines()
        O.run()
        time.sleep(.02)
        with O.hold():
            it = O.iter
            self.assertFalse(builtins.inStep)
            time.sleep(.05)  # (the GIL released: the loop would have run ten steps)
            self.assertEqual(O.iter, it)
            self.assertFalse(builtins.inStep)
        t0 = time.time()
        while O.iter == it and time.time() - t0 < 30:
            time.sleep(.005)
        self.assertGreater(O.iter, it, 'the loop did not continue after the hold')

    def testRunInsideHoldWaitsForTheBlock(self):
        O.engines = slowStepEngines()
        with O.hold():
            O.run()
            time.sleep(.05)
            self.assertTrue(O.running)
            self.assertEqual(O.iter, 0)
            with self.assertRaisesRegex(RuntimeError, 'inside O.hold'):
                O.wait()
            with self.assertRaisesRegex(RuntimeError, 'inside O.hold'):
                O.run(5, True)
        t0 = time.time()
        while O.iter == 0 and time.time() - t0 < 30:
            time.sleep(.005)
        self.assertGreater(O.iter, 0)

    def testPauseInsideHoldStopsWithoutAStep(self):
        O.engines = slowStepEngines()
        O.run()
        time.sleep(.02)
        with O.hold():
            it = O.iter
            O.pause()
            self.assertFalse(O.running)
            self.assertEqual(O.iter, it)
        self.assertEqual(O.iter, it)

    def testStepWaitsForAnotherThreadsHold(self):
        builtins.holdState = 0
        O.engines = [PyRunner(iterPeriod=1, initRun=True, command='import builtins\nbuiltins.seenInStep = builtins.holdState')]
        entered = threading.Event()

        def holder():
            with O.hold():
                builtins.holdState = 1
                entered.set()
                time.sleep(.1)
                builtins.holdState = 2
        t = threading.Thread(target=holder)
        t.start()
        self.assertTrue(entered.wait(30))
        O.step()
        t.join()
        self.assertEqual(builtins.seenInStep, 2, 'O.step() ran while another thread held the scene')
        with O.hold():
            O.step()  # (the caller's own hold is no reason to wait)
        self.assertEqual(O.iter, 2)

    def testStepWhileRunningRaises(self):
        O.engines = slowStepEngines()
        O.run()
        with self.assertRaisesRegex(RuntimeError, 'pause'):
            O.step()

    def testAccessOutsideTheRuleIsRefused(self):
        # the binding's scene() refuses to be reached outside an access while the loop runs: a function that lacks
        # its wrapper is an error in the tests, not a race at the prompt
        from yade import wrapper
        self.assertEqual(wrapper._unguardedBodyCount(), 3)  # nothing runs: allowed
        O.engines = slowStepEngines()
        O.run()
        with self.assertRaisesRegex(RuntimeError, 'outside an access'):
            wrapper._unguardedBodyCount()
        with O.hold():
            self.assertEqual(wrapper._unguardedBodyCount(), 3)

    def testHoldTwiceRaises(self):
        h = O.hold()
        with h:
            with self.assertRaises(RuntimeError):
                h.__enter__()

    def testBatchOfAccessesIsServedInFewParks(self):
        # a burst of accesses from the prompt is served in one park (the loop lingers while they come), not one step
        # per access
        O.bodies.append([sphere((0, 0, i), .5) for i in range(3, 300)])
        O.engines = [GlobalEngine()]
        O.run()
        time.sleep(.01)
        p0 = O._parks
        for k in range(5):
            [b.state.pos for b in O.bodies]
        parks = O._parks - p0
        O.pause()
        self.assertGreater(parks, 0)
        self.assertLess(parks, 5 * 300 * 2 / 10, 'accesses of one burst each waited for a step of their own')


class TestStress(unittest.TestCase):
    """The harness of yade.stress: 3,000 random operations on 1, 2 and 3 threads (the soak runs 100,000:
    examples/stress/prompt-safety.py)."""

    def runStress(self, threads, seed):
        rc, out, err = runYade(['-n', '-x', '-j', str(threads), '@script'], timeout=600, script='''
            import sys
            from yade import stress
            sys.exit(stress.main(['--ops', '3000', '--seed', '%d', '--time-limit', '300']))
        ''' % seed)
        self.assertEqual(rc, 0, out[-3000:] + err[-3000:])
        self.assertIn('stress: passed', out)
        m = re.search(r'stress: (\d+) operations from the prompt, (\d+) steps run', out)
        self.assertTrue(m, out)
        self.assertEqual(int(m.group(1)), 3000)
        self.assertGreater(int(m.group(2)), 50, 'the loop hardly ran: ' + m.group(0))
        for line in out.splitlines():
            k = re.match(r'\s+(\w+)\s+done\s+(\d+)', line)
            if k:
                self.assertGreater(int(k.group(2)), 0, line)

    def testOneThread(self):
        self.runStress(1, 11)

    def testTwoThreads(self):
        self.runStress(2, 12)

    def testThreeThreads(self):
        self.runStress(3, 13)
