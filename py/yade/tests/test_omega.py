"""Omega: step counters, time, tags, engines and labels, scenes, the loop thread."""
import builtins
import re
import time
import unittest

from yade import O
from yade.wrapper import Engine, GlobalEngine, PartialEngine, PyRunner


class TestOmega(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testTimeAndIter(self):
        O.engines = []
        self.assertEqual(O.iter, 0)
        self.assertEqual(O.time, 0)
        self.assertEqual(O.dt, 1e-8)
        O.dt = 1e-4
        self.assertFalse(O.dynDt)
        self.assertFalse(O.dynDtAvailable)
        O.step()
        self.assertEqual(O.iter, 1)
        self.assertAlmostEqual(O.time, 1e-4, delta=1e-18)
        with self.assertRaises(ValueError):
            O.dt = -1
        with self.assertRaises(RuntimeError):
            O.dynDt = True
        O.resetTime()
        self.assertEqual((O.iter, O.time), (0, 0))

    def testRunInBackground(self):
        O.engines = [GlobalEngine()]
        O.run(200, True)
        self.assertEqual(O.iter, 200)
        self.assertFalse(O.running)
        O.stopAtIter = 500
        O.run()
        O.wait()
        self.assertEqual(O.iter, 500)
        O.run()  # (the limit the user set is reached already: one step, then it stops)
        O.wait()
        self.assertEqual(O.iter, 501)
        O.stopAtIter = 0
        O.run()
        self.assertTrue(O.running)
        t0 = time.time()
        while O.iter < 600 and time.time() - t0 < 60:
            time.sleep(.002)
        self.assertTrue(O.running)
        O.pause()
        self.assertFalse(O.running)
        it = O.iter
        time.sleep(.05)
        self.assertEqual(O.iter, it)
        self.assertGreater(O.realtime, 0)

    def testLoopPromises(self):
        # doc/decisions.md: O.dt positive and finite; O.dynDt=True names the missing TimeStepper; O.step() while
        # running raises; an exception in the loop stops it and is re-raised (once) by O.wait()
        for bad in (0, -1e-3, float('nan'), float('inf')):
            with self.assertRaisesRegex(ValueError, 'positive finite'):
                O.dt = bad
        O.engines = []
        with self.assertRaisesRegex(RuntimeError, 'TimeStepper'):
            O.dynDt = True
        O.engines = [PyRunner(iterPeriod=1, initRun=True, command='if O.iter == 3: raise KeyError("wrong key at 3")')]
        O.run()
        with self.assertRaisesRegex(RuntimeError, 'wrong key at 3'):
            O.wait()
        self.assertEqual(O.iter, 3)
        self.assertFalse(O.running)
        O.wait()  # (collected: not raised twice)
        O.engines = [PyRunner(iterPeriod=1, command='import time; time.sleep(.001)')]
        O.run()
        with self.assertRaisesRegex(RuntimeError, 'pause'):
            O.step()
        O.pause()

    def testRunAfterRunN(self):
        # O.run() after an O.run(N) that finished runs on until paused; O.run(M) runs M more steps; a stopAtIter the
        # user set is honoured (documentation lines 291-306)
        O.engines = [GlobalEngine()]
        O.run(100, True)
        self.assertEqual(O.iter, 100)
        O.run()
        t0 = time.time()
        while O.iter < 300 and time.time() - t0 < 60:
            time.sleep(.002)
        self.assertTrue(O.running, 'O.run() after O.run(100) stopped at %d' % O.iter)
        O.pause()
        it = O.iter
        self.assertGreaterEqual(it, 300)
        O.run(50, True)
        self.assertEqual(O.iter, it + 50)
        O.stopAtIter = it + 80
        O.run()
        O.wait()
        self.assertEqual(O.iter, it + 80)
        self.assertEqual(O.stopAtIter, it + 80)
        O.pause()

    def testDefaultEngines(self):
        # at start-up and after O.reset(): the original's default list, its labels as globals, O.dynDt on
        names = [e.name for e in O.engines]
        self.assertEqual(names, ['ForceResetter', 'InsertionSortCollider', 'InteractionLoop', 'GlobalStiffnessTimeStepper', 'NewtonIntegrator'])
        coll, loop, ts, newton = O.engines[1:]
        self.assertEqual([f.name for f in coll.boundDispatcher.functors], ['Bo1_Sphere_Aabb', 'Bo1_Facet_Aabb', 'Bo1_Box_Aabb'])
        self.assertEqual([f.name for f in loop.geomDispatcher.functors], ['Ig2_Sphere_Sphere_ScGeom', 'Ig2_Facet_Sphere_ScGeom', 'Ig2_Box_Sphere_ScGeom'])
        self.assertEqual([f.name for f in loop.physDispatcher.functors], ['Ip2_FrictMat_FrictMat_FrictPhys'])
        self.assertEqual([f.name for f in loop.lawDispatcher.functors], ['Law2_ScGeom_FrictPhys_CundallStrack'])
        self.assertEqual(ts.timeStepUpdateInterval, 10)
        self.assertTrue(O.dynDt)
        for label, e in (('collider', coll), ('interactionLoop', loop), ('timeStepper', ts), ('newton', newton)):
            self.assertEqual(e.label, label)
            self.assertEqual(getattr(builtins, label), e)
        self.assertEqual(newton.gravity, (0, 0, 0))
        O.engines = []
        O.resetThisScene()
        self.assertEqual(len(O.engines), 5)
        self.assertNotEqual(builtins.newton, newton)  # the new scene's engine
        self.assertEqual(builtins.newton, O.engines[-1])

    def testEnginesAndLabels(self):
        O.engines = []
        self.assertEqual(O.engines, [])
        e = GlobalEngine(label='myEngineLabel')
        O.engines = [Engine(), e]
        self.assertEqual(len(O.engines), 2)
        self.assertEqual(O.engines[-1], e)
        self.assertEqual(builtins.myEngineLabel, e)
        self.assertEqual(O.labeledEngine('myEngineLabel'), e)
        O.engines = O.engines + [PartialEngine(ids=[1, 2])]
        self.assertEqual(O.engines[2].ids, [1, 2])
        with self.assertRaises(TypeError):
            O.engines = [3]
        with self.assertRaises(KeyError):
            O.labeledEngine('noSuchLabel')

    def testTags(self):
        t = O.tags
        self.assertTrue(re.match(r'^\d{8}T\d{6}p\d+$', t['id']), t['id'])
        self.assertTrue(re.match(r'^\d{8}T\d{6}$', t['isoTime']))
        self.assertEqual(t['d.id'], t['id'])
        self.assertEqual(t['id.d'], t['id'])
        self.assertIn('author', t.keys())
        self.assertIn('user', t.keys())
        # ids sort chronologically: date and time, then the process id
        self.assertTrue(t['id'].startswith(t['isoTime']))
        t['user'] = 'someone'
        self.assertEqual(O.tags['user'], 'someone')
        self.assertIn('user', O.tags)
        self.assertEqual(dict(O.tags.items())['user'], 'someone')
        with self.assertRaises(KeyError):
            O.tags['nonexistent']
        with self.assertRaises(ValueError):
            O.tags['a=b'] = 'c'

    def testScenes(self):
        from yade import utils
        O.bodies.append(utils.sphere((0, 0, 0), 1))
        self.assertEqual(O.thisScene, 0)
        n = O.addScene()
        self.assertEqual(n, 1)
        O.switchToScene(1)
        self.assertEqual(len(O.bodies), 0)
        O.switchScene()
        self.assertEqual(O.thisScene, 0)
        self.assertEqual(len(O.bodies), 1)
        O.switchWorld()
        self.assertEqual(O.thisScene, 1)
        O.switchToScene(0)
        with self.assertRaises(IndexError):
            O.switchToScene(7)
        O.resetThisScene()
        self.assertEqual(len(O.bodies), 0)

    def testEnergyMapping(self):
        self.assertEqual(O.energy.keys(), [])
        O.energy['kinetic'] = 3.0
        O.energy['gravWork'] = -1.0
        self.assertEqual(O.energy.keys(), ['kinetic', 'gravWork'])
        self.assertEqual(O.energy.total(), 2.0)
        self.assertEqual(dict(**O.energy), {'kinetic': 3.0, 'gravWork': -1.0})
        with self.assertRaises(KeyError):
            O.energy['nope']
        O.energy.clear()
        self.assertEqual(len(O.energy), 0)

    def testPluginsAndThreads(self):
        self.assertIn('Sphere', O.plugins())
        self.assertGreaterEqual(O.numThreads, 1)
        self.assertFalse(O.periodic)
        with self.assertRaisesRegex(RuntimeError, 'not periodic'):  # (doc/decisions.md: not None, a clear error)
            O.cell
        self.assertIsNone(O.filename)
