"""O.save / O.load: the whole scene kept, sharing preserved, restarts to the bit, bad files rejected cleanly."""
import os
import random
import time
import shutil
import tempfile
import unittest

from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import *  # noqa: F401,F403
from yade.tests import yadeExecutable


def frictionScene(nSpheres=60, seed=5):
    """Spheres thrown into a facet box with spin: friction, rotation and sliding contacts."""
    O.reset()
    from yade import geom
    O.materials.append(FrictMat(young=1e6, poisson=.3, density=2000, frictionAngle=.6, label='grains'))
    O.bodies.append(geom.facetBox((.5, .5, .5), (.5, .5, .5), wallMask=31))
    rnd = random.Random(seed)
    for i in range(nSpheres):
        b = utils.sphere((.1 + .8 * rnd.random(), .1 + .8 * rnd.random(), .05 + .25 * rnd.random()), .04 + .02 * rnd.random())
        b.state.vel = (rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 0))
        b.state.angVel = (rnd.uniform(-20, 20), rnd.uniform(-20, 20), rnd.uniform(-20, 20))
        O.bodies.append(b)
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()], label='collider'),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                 [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.2, label='newton')]
    O.dt = .3 * utils.PWaveTimeStep()
    # permanent push on one sphere, resting on others
    O.forces.setPermF(len(O.bodies) - 1, (0.1, 0, 0))


def stateOf():
    return [(tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel), tuple(b.state.ori[i] for i in range(4))) for b in O.bodies]


class TestSaveLoad(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)
        O.reset()

    def path(self, name):
        return os.path.join(self.dir, name)

    def testEverythingIsKept(self):
        frictionScene()
        O.run(300, True)
        O.tags['user'] = 'tester'
        O.trackEnergy = True
        O.step()
        nReal = O.interactions.countReal()
        self.assertGreater(nReal, 5)
        i0 = [i for i in O.interactions][0]
        key, shear = (i0.id1, i0.id2), Vector3(i0.phys.shearForce)
        snapshot = stateOf()
        tags, energy = dict(O.tags.items()), dict(O.energy.items())
        for name in ('s.yade', 's.xml', 's.yade.gz', 's.xml.bz2', 's.bin.bz2'):
            O.save(self.path(name))
            self.assertEqual(O.filename, self.path(name))
            O.reset()
            O.load(self.path(name))
            self.assertEqual(stateOf(), snapshot, name)
            self.assertEqual(O.interactions.countReal(), nReal)
            self.assertEqual(O.interactions[key].phys.shearForce, shear)
            self.assertEqual(dict(O.tags.items()), tags)
            self.assertEqual(dict(O.energy.items()), energy)
            self.assertEqual(O.iter, 301)
            self.assertTrue(O.trackEnergy)
            self.assertEqual(O.forces.permF(len(O.bodies) - 1), Vector3(.1, 0, 0))
            # one material shared by all grains is still one object
            grains = [b for b in O.bodies if isinstance(b.shape, Sphere)]
            self.assertTrue(all(b.mat == O.materials['grains'] for b in grains))
            O.materials['grains'].density = 1234
            self.assertEqual(grains[3].mat.density, 1234)
            O.materials['grains'].density = 2000
            # engines with their functors and labels
            import builtins
            self.assertEqual(builtins.newton, O.engines[3])
            self.assertEqual(builtins.newton.damping, .2)
            self.assertEqual(len(O.engines[2].geomDispatcher.functors), 2)
            # derived data is rebuilt (Facet.normal is not saved)
            f = O.bodies[0].shape
            self.assertAlmostEqual(f.normal.norm(), 1, delta=1e-12)
        self.assertEqual([n for n in os.listdir(self.dir) if 'tmp' in n], [])  # no temporary files left

    def testSerializeSortedOrdersTheFileByIds(self):
        # InteractionContainer.serializeSorted: "Sort interactions by ids before saving (makes files comparable)".
        # A chain of spheres whose ids run against space: the collider keeps the table in space order, so the
        # table's order is not the ids' order; the file follows the table unless serializeSorted, then the ids.
        import re
        O.reset()
        n = 12
        for i in range(n):
            O.bodies.append(utils.sphere(((n - 1 - i) * .19, 0, 0), .1))
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], doSort=True),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                     NewtonIntegrator(gravity=(0, 0, 0))]
        O.dt = 1e-5
        O.step()
        table = [(i.id1, i.id2) for i in O.interactions]
        self.assertEqual(sorted(table), [(i, i + 1) for i in range(n - 1)])
        self.assertNotEqual(table, sorted(table))  # (else this test could not tell the orders apart)

        def written(sortedIds):
            O.interactions.serializeSorted = sortedIds
            O.save(self.path('s.xml'))
            text = open(self.path('s.xml')).read()
            return [(int(a), int(b)) for a, b in re.findall(r'<id1>(\d+)</id1>\s*<id2>(\d+)</id2>', text)]
        self.assertEqual(written(False), table)
        self.assertEqual(written(True), sorted(table))
        self.assertEqual([(i.id1, i.id2) for i in O.interactions], table)  # (the table itself is left as it was)
        # binary files too; the loaded scene has the same contacts with the same forces, and the flag
        O.save(self.path('s.bin'))
        forces = {(i.id1, i.id2): tuple(i.phys.normalForce) for i in O.interactions}
        O.load(self.path('s.bin'))
        self.assertTrue(O.interactions.serializeSorted)
        self.assertEqual([(i.id1, i.id2) for i in O.interactions], sorted(table))
        self.assertEqual({(i.id1, i.id2): tuple(i.phys.normalForce) for i in O.interactions}, forces)
        O.step()

    def testNoSaveAttributesAreNotWritten(self):
        frictionScene(5)
        O.timingEnabled = True
        try:
            O.run(10, True)
        finally:
            O.timingEnabled = False
        self.assertGreater(O.engines[3].execCount, 0)
        O.save(self.path('t.xml'))
        with open(self.path('t.xml')) as f:
            xml = f.read()
        self.assertNotIn('execCount', xml)
        self.assertIn('<damping>0.2', xml)
        O.load(self.path('t.xml'))
        self.assertEqual(O.engines[3].execCount, 0)

    def testRestartIsBitIdentical(self):
        N = 600
        for name in ('r.yade', 'r.xml.gz'):
            frictionScene()
            O.run(N, True)
            reference = stateOf()
            frictionScene()
            O.run(N // 2, True)
            O.save(self.path(name))
            O.reset()
            O.load(self.path(name))
            O.run(N // 2, True)
            self.assertEqual(O.iter, N)
            self.assertEqual(stateOf(), reference, name)
        # and in a new process
        frictionScene()
        O.run(N // 2, True)
        O.save(self.path('half.yade'))
        O.run(N // 2, True)
        reference = stateOf()
        script = os.path.join(self.dir, 'cont.py')
        with open(script, 'w') as f:
            f.write("O.load(%r)\nO.run(%d,True)\nimport pickle\n"
                    "pickle.dump([(tuple(b.state.pos),tuple(b.state.vel),tuple(b.state.angVel),tuple(b.state.ori[i] for i in range(4))) for b in O.bodies],"
                    "open(%r,'wb'))\n" % (self.path('half.yade'), N // 2, self.path('out.pkl')))
        import subprocess
        r = subprocess.run([yadeExecutable(), '-n', '-x', script], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        import pickle
        with open(self.path('out.pkl'), 'rb') as f:
            self.assertEqual(pickle.load(f), reference)

    def testBadFilesAreRejectedAndTheSceneKept(self):
        frictionScene(10)
        O.run(20, True)
        O.save(self.path('good.yade'))
        with open(self.path('good.yade'), 'rb') as f:
            good = f.read()
        O.bodies.append(utils.sphere((5, 5, 5), .1))
        n = len(O.bodies)

        def check(data, name='bad.yade'):
            with open(self.path(name), 'wb') as f:
                f.write(data)
            with self.assertRaises(OSError) as cm:
                O.load(self.path(name))
            self.assertIn(name, str(cm.exception))
            self.assertEqual(len(O.bodies), n)  # untouched
        rnd = random.Random(1)
        for cut in sorted(set([0, 1, 7, 8, 12, 20, 30, len(good) - 1] + [rnd.randrange(len(good)) for _ in range(40)])):
            check(good[:cut])
        for _ in range(60):
            b = bytearray(good)
            k = rnd.randrange(len(b))
            b[k] ^= 1 << rnd.randrange(8)
            check(bytes(b))
        check(b'not a yade file at all')
        # a newer format version
        b = bytearray(good)
        b[8] = 99
        with open(self.path('new.yade'), 'wb') as f:
            f.write(bytes(b))
        with self.assertRaisesRegex(OSError, 'newer format'):
            O.load(self.path('new.yade'))
        with self.assertRaisesRegex(OSError, 'missing.yade'):
            O.load(self.path('missing.yade'))
        # XML: broken text, unknown class or attribute
        O.save(self.path('good.xml'))
        with open(self.path('good.xml')) as f:
            xml = f.read()
        check(xml[:len(xml) // 2].encode(), 'half.xml')
        check(xml.replace('class="FrictMat"', 'class="NoSuchMat"', 1).encode(), 'cls.xml')
        check(xml.replace('<damping>', '<dampingg>', 1).replace('</damping>', '</dampingg>', 1).encode(), 'attr.xml')
        check(xml.replace('<damping>0.2', '<damping>abc', 1).encode(), 'val.xml')
        # compressed garbage
        check(b'\x1f\x8b\x08\x00garbage', 'bad.yade.gz')
        self.assertTrue(O.bodies[n - 1] is not None)

    def testStringsAndCommandLine(self):
        frictionScene(5)
        O.saveTmp('a')
        xml = O.tmpToString('a')
        self.assertIn('<yade', xml)
        O.tmpToFile(self.path('tmp.xml'), 'a')
        s = O.sceneToString()
        O.reset()
        O.stringToScene(s)
        self.assertEqual(len(O.bodies), 15)
        O.save(self.path('cli.xml.bz2'))
        import subprocess
        r = subprocess.run([yadeExecutable(), '-n', self.path('cli.xml.bz2')], input='print("N", len(O.bodies))\n', stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('N 15', r.stdout)
        O.reset()
        with self.assertRaises(RuntimeError):
            O.reload()
        O.load(self.path('tmp.xml'))
        O.bodies.append(utils.sphere((9, 9, 9), .1))
        O.reload()
        self.assertEqual(len(O.bodies), 15)

    def testRestartsAtManyIterations(self):
        # a restart is bit-exact wherever it is made: saved at iteration k, loaded, run on to 700, the same as the run
        # without a restart (a load that forced the collider to run, by counting itself as a shape change, broke this
        # at 206 and 226 only: the new interactions came in another order)
        frictionScene()
        O.run(700, True)
        straight = stateOf()
        for k in (150, 206, 219, 226, 250, 400):
            frictionScene()
            O.run(k, True)
            O.save(self.path('k.yade'))
            O.load(self.path('k.yade'))
            O.run(700 - k, True)
            self.assertEqual(stateOf(), straight, 'restart at iteration %d' % k)

    def testSaveWhileRunningIsConsistent(self):
        # saves taken while the loop runs are states between two steps: each, loaded and run on to the same iteration,
        # gives to the bit what the run itself gave there (restarts are bit-exact; a save taken in the middle of a step
        # would mix two steps' values and continue differently)
        frictionScene()
        O.run()
        try:
            for k in range(5):
                O.save(self.path('run%d.yade' % k))
                time.sleep(.01)
        finally:
            O.pause()
        end = O.iter + 20
        O.run(end - O.iter, True)
        reference = stateOf()
        seen = set()
        for k in range(5):
            O.load(self.path('run%d.yade' % k))
            seen.add(O.iter)
            self.assertEqual(len(O.bodies), 70)
            self.assertEqual(O.subStep, -1)
            O.run(end - O.iter, True)
            self.assertEqual(stateOf(), reference, 'the save at iteration %d continues differently' % O.iter)
        self.assertGreater(len(seen), 1, 'all saves at the same iteration: the loop did not run meanwhile')

    def testKilledSaveKeepsThePreviousFile(self):
        import signal
        import subprocess
        import time
        target = self.path('kept.yade')
        script = self.path('saver.py')
        with open(script, 'w') as f:
            f.write("from yade import pack\nsp=pack.SpherePack(); sp.makeCloud((0,0,0),(1,1,1),rMean=.01,num=4000,seed=1); sp.toSimulation()\n"
                    "O.save(%r)\nprint('SAVED', flush=True)\nwhile True: O.save(%r)\n" % (target, target))
        p = subprocess.Popen([yadeExecutable(), '-n', '-x', script], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             universal_newlines=True)
        try:
            self.assertEqual(p.stdout.readline().strip(), 'SAVED')
            time.sleep(.3)
        finally:
            p.send_signal(signal.SIGKILL)
            p.wait()
        O.load(target)  # complete, whatever moment the writer was killed at
        self.assertEqual(len(O.bodies), 4000)


class TestOldFiles(unittest.TestCase):
    """Files written by other builds (issue 23): py/yade/tests/data/ holds a scene saved by two earlier versions of this
    program (commits d1c2db2 and 93c1ed4, XML and binary) and a binary file of a long-double build, each made by
    data/make-fixture.py, whose values the checks below restate."""
    data = os.path.join(os.path.dirname(__file__), 'data')

    def tearDown(self):
        O.reset()

    def checkFixture(self):
        # the values make-fixture.py set (exact binary fractions: equal to the bit in any precision)
        self.assertEqual(len(O.bodies), 4)
        self.assertIsInstance(O.bodies[0].shape, Wall)
        for i in range(3):
            s = O.bodies[i + 1].state
            self.assertEqual(tuple(s.pos), (.25 * i, .5, .125))
            self.assertEqual(tuple(s.vel), (1, -2, .5 * i))
            self.assertEqual(O.bodies[i + 1].shape.radius, .125)
            self.assertEqual(repr(O.bodies[i + 1].material), repr(O.bodies[1].material))  # (one material, shared: the same address)
        m = O.bodies[1].material
        self.assertEqual((m.young, m.poisson, m.density, m.frictionAngle, m.label), (1.25e6, .25, 2500, .5, 'grains'))
        self.assertEqual([e.__class__.__name__ for e in O.engines], ['ForceResetter', 'InsertionSortCollider', 'InteractionLoop', 'NewtonIntegrator'])
        self.assertEqual((tuple(O.engines[3].gravity), O.engines[3].damping, O.engines[3].label), ((0, 0, -10), .25, 'newton'))
        self.assertEqual(O.dt, 1e-4)
        self.assertEqual(O.tags['fixture'], 'yes')

    def testEarlierVersionsLoadWithDefaultsForWhatTheyLack(self):
        # d1c2db2: binary format version 1 in its first encoding (class name and attribute names with every object),
        # before InteractionLoop had sphereFastPath; 93c1ed4: version 1 in its second encoding (each class described
        # once); both with XML beside
        import xml.etree.ElementTree as ET
        from yade import config
        lacking = set()
        for version in ('d1c2db2', '93c1ed4'):
            # the attributes that version wrote, per class (from its XML file)
            written = {}
            for el in ET.parse(os.path.join(self.data, 'v%s.xml' % version)).iter():
                if 'class' in el.attrib:
                    written.setdefault(el.attrib['class'], set()).update(c.tag for c in el)
            for f in ('v%s.xml' % version, 'v%s.yade' % version):
                O.reset()
                if f.endswith('.yade') and config.realType != 'double':  # (binary files of a double build)
                    with self.assertRaisesRegex(OSError, 'written with Real=double'):
                        O.load(os.path.join(self.data, f))
                    continue
                O.load(os.path.join(self.data, f))
                self.checkFixture()
                # every attribute the file lacks is at its default (a fresh object's value)
                objs = [O.bodies[1].shape, O.bodies[1].state, O.bodies[1].material, O.bodies[0].shape] + list(O.engines)
                for o in objs:
                    fresh, have = type(o)(), written[type(o).__name__]
                    for name in o.dict():
                        v = getattr(o, name)
                        if name in have or ' instance at 0x' in repr(v):  # (objects, e.g. the noSave timingDeltas)
                            continue
                        lacking.add('%s.%s' % (type(o).__name__, name))
                        self.assertEqual(repr(v), repr(getattr(fresh, name)), '%s: %s.%s' % (f, type(o).__name__, name))
                O.run(20, True)  # (and it runs: the spheres fall onto the wall)
                self.assertLess(O.bodies[1].state.vel[2], 0)
        # (the earlier version lacked an attribute: else the defaults above were not tested)
        self.assertIn('InteractionLoop.sphereFastPath', lacking)

    def testOtherPrecisionIsRefusedOrLoaded(self):
        from yade import config
        f = os.path.join(self.data, 'longdouble.yade')
        if config.realType == 'long double':
            O.load(f)
            self.checkFixture()
            return
        O.reset()
        O.bodies.append(utils.sphere((1, 2, 3), .5))
        with self.assertRaisesRegex(OSError, 'written with Real=long double, this build uses %s' % config.realType):
            O.load(f)
        self.assertEqual((len(O.bodies), tuple(O.bodies[0].state.pos)), (1, (1, 2, 3)))  # (the scene kept)
