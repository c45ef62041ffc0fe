"""O.bodies, O.materials, O.interactions, O.forces, with their documented errors."""
import unittest

from yade import O
from yade import utils
from yade.minieigenHP import Vector3
from yade.wrapper import Body, ElastMat, FrictMat, Interaction, Sphere


class TestBodies(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testAppendOneAndMany(self):
        self.assertEqual(O.bodies.append(utils.sphere((0, 0, 0), 1)), 0)
        ids = O.bodies.append([utils.sphere((0, 0, i), 1) for i in range(1, 4)])
        self.assertEqual(ids, [1, 2, 3])
        self.assertEqual(len(O.bodies), 4)
        self.assertEqual(O.bodies[2].id, 2)
        self.assertEqual(O.bodies[2].state.pos, Vector3(0, 0, 2))

    def testAppendTwiceRaises(self):
        b = utils.sphere((0, 0, 0), 1)
        O.bodies.append(b)
        with self.assertRaises(IndexError) as cm:
            O.bodies.append(b)
        self.assertEqual(str(cm.exception), 'Body already has id 0 set; appending such body (for the second time) is not allowed.')
        # a bad list changes nothing
        with self.assertRaises(IndexError):
            O.bodies.append([utils.sphere((1, 1, 1), 1), b])
        self.assertEqual(len(O.bodies), 1)
        with self.assertRaises(TypeError):
            O.bodies.append(3)
        with self.assertRaises(TypeError):
            O.bodies.append([Body(), 'x'])

    def testIndexing(self):
        O.bodies.append([utils.sphere((0, 0, i), 1) for i in range(3)])
        self.assertEqual(O.bodies[-1].id, 2)
        self.assertEqual(O.bodies[-3].id, 0)
        with self.assertRaises(IndexError) as cm:
            O.bodies[100]
        self.assertEqual(str(cm.exception), 'Body id out of range.')
        with self.assertRaises(IndexError):
            O.bodies[-4]

    def testEraseLeavesNoneAndIterationSkips(self):
        O.bodies.append([utils.sphere((0, 0, i), 1) for i in range(4)])
        self.assertTrue(O.bodies.erase(1))
        self.assertFalse(O.bodies.erase(1))
        self.assertIsNone(O.bodies[1])
        self.assertEqual(len(O.bodies), 4)
        self.assertEqual([b.id for b in O.bodies], [0, 2, 3])

    def testClearAndReplace(self):
        bs = [utils.sphere((0, 0, i), 1) for i in range(3)]
        O.bodies.append(bs)
        O.bodies.clear()
        self.assertEqual(len(O.bodies), 0)
        self.assertEqual(O.bodies.append(bs[0]), 0)  # cleared bodies may be appended again
        O.bodies.replace([utils.sphere((0, 0, 0), 2), utils.sphere((0, 0, 5), 2)])
        self.assertEqual(len(O.bodies), 2)
        self.assertEqual(O.bodies[1].shape.radius, 2)

    def testIterBornAndInsertAtId(self):
        b = utils.sphere((0, 0, 0), 1)
        self.assertEqual(O.bodies.insertAtId(b, 5), 5)
        self.assertEqual(len(O.bodies), 6)
        self.assertIsNone(O.bodies[0])
        with self.assertRaises(IndexError):
            O.bodies.insertAtId(utils.sphere((0, 0, 0), 1), 5)
        O.engines = []
        O.dt = .25
        O.run(7, True)  # (iterBorn and timeBorn are the iteration and time at which a body was appended)
        self.assertEqual(O.bodies.append(utils.sphere((0, 0, 0), 1)), 6)
        self.assertEqual((O.bodies[6].iterBorn, O.bodies[6].timeBorn), (7, 1.75))
        self.assertEqual((O.bodies[5].iterBorn, O.bodies[5].timeBorn), (0, 0))


class TestMaterials(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testAppendLookupShare(self):
        self.assertEqual(len(O.materials), 0)
        i = O.materials.append(FrictMat(young=10e9, poisson=.11, label='myMaterial'))
        self.assertEqual(i, 0)
        self.assertEqual(O.materials.append([ElastMat(label='a'), ElastMat(label='b')]), [1, 2])
        self.assertEqual(O.materials['myMaterial'].poisson, .11)
        self.assertEqual(O.materials[-1].label, 'b')
        self.assertEqual(O.materials.index('a'), 1)
        self.assertEqual(O.materials[1].id, 1)
        self.assertEqual([m.label for m in O.materials], ['myMaterial', 'a', 'b'])
        with self.assertRaises(KeyError):
            O.materials['nonexistent']
        with self.assertRaises(IndexError):
            O.materials[3]
        with self.assertRaises(IndexError):
            O.materials.append(O.materials[0])

    def testOneMaterialManyBodies(self):
        m = FrictMat(density=2000)
        O.materials.append(m)
        bs = [utils.sphere((0, 0, i), 1) for i in range(3)]
        O.bodies.append(bs)
        for b in O.bodies:
            self.assertEqual(b.mat, O.materials[0])
        O.materials[0].density = 1
        self.assertEqual(O.bodies[2].mat.density, 1)


class TestInteractions(unittest.TestCase):
    def setUp(self):
        O.reset()

    def testEmpty(self):
        self.assertEqual(len(O.interactions), 0)
        self.assertEqual(O.interactions.countReal(), 0)
        self.assertEqual(list(O.interactions), [])
        self.assertEqual(O.interactions.all(), [])
        with self.assertRaises(IndexError) as cm:
            O.interactions[100, 10111]
        self.assertEqual(str(cm.exception), 'No such interaction')
        self.assertFalse(O.interactions.has(0, 1))
        with self.assertRaises(TypeError):
            O.interactions[3]
        with self.assertRaises(IndexError):
            O.interactions.nth(0)
        with self.assertRaises(IndexError):
            O.interactions.erase(0, 1)


class TestInteractionsWithContent(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((0, 0, i), 1) for i in range(5)])
        from yade.wrapper import IGeom, IPhys, _insertInteraction
        self.real = [(0, 1), (1, 2), (3, 1)]
        for a, b in self.real:
            _insertInteraction(a, b, IGeom(), IPhys())
        _insertInteraction(2, 4)  # potential only

    def testAccess(self):
        i = O.interactions[1, 0]
        self.assertEqual((i.id1, i.id2), (0, 1))
        self.assertEqual(O.interactions[0, 1], i)
        self.assertTrue(i.isReal)
        self.assertEqual(i.iterMadeReal, 0)
        self.assertFalse(O.interactions[4, 2].isReal)
        self.assertEqual(len(O.interactions), 4)
        self.assertEqual(O.interactions.countReal(), 3)
        self.assertEqual(sorted((i.id1, i.id2) for i in O.interactions), sorted(self.real))
        self.assertEqual(len(O.interactions.all()), 4)
        self.assertEqual(len(O.interactions.all(onlyReal=True)), 3)
        self.assertEqual(sorted(i.id1 + i.id2 for i in O.interactions.withBody(1)), [1, 3, 4])
        self.assertEqual(len(O.interactions.withBody(2)), 1)
        self.assertEqual(len(O.interactions.withBodyAll(2)), 2)
        self.assertEqual(len(O.bodies[1].intrs()), 3)
        self.assertTrue(O.interactions.nth(2).isReal)
        with self.assertRaises(IndexError):
            O.interactions.nth(3)
        self.assertTrue(O.interactions.has(2, 4))
        self.assertFalse(O.interactions.has(2, 4, onlyReal=True))

    def testErase(self):
        O.interactions.erase(1, 0)
        self.assertFalse(O.interactions.has(0, 1))
        with self.assertRaises(IndexError):
            O.interactions[0, 1]
        O.interactions.eraseNonReal()
        self.assertEqual(len(O.interactions), 2)
        O.bodies.erase(1)  # takes its interactions along
        self.assertEqual(len(O.interactions), 0)
        _insertInteraction = __import__('yade.wrapper', fromlist=['_insertInteraction'])._insertInteraction
        _insertInteraction(2, 3)
        O.interactions.clear()
        self.assertEqual(len(O.interactions), 0)


class TestForces(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((0, 0, i), 1) for i in range(2)])

    def testAddAndRead(self):
        self.assertEqual(O.forces.f(0), Vector3(0, 0, 0))
        O.forces.addF(0, Vector3(1, 2, 3))
        self.assertEqual(O.forces.f(0), Vector3(1, 2, 3))
        O.forces.addF(0, (1, 0, 0))
        self.assertEqual(O.forces.f(0), Vector3(2, 2, 3))
        O.forces.addT(1, (0, 0, 1))
        self.assertEqual(O.forces.t(1), Vector3(0, 0, 1))
        self.assertEqual(O.forces.m(1), Vector3(0, 0, 1))
        with self.assertRaises(IndexError):
            O.forces.f(2)
        with self.assertRaises(IndexError):
            O.forces.addF(-1, (1, 0, 0))

    def testPermanent(self):
        self.assertFalse(O.forces.getPermForceUsed())
        O.forces.setPermF(1, (0, 0, -5))
        O.forces.setPermT(1, (1, 0, 0))
        self.assertTrue(O.forces.getPermForceUsed())
        self.assertEqual(O.forces.permF(1), Vector3(0, 0, -5))
        self.assertEqual(O.forces.permT(1), Vector3(1, 0, 0))
        O.forces.addF(1, (0, 0, 1))
        self.assertEqual(O.forces.f(1), Vector3(0, 0, -4))
        O.forces.reset(resetAll=False)
        self.assertEqual(O.forces.f(1), Vector3(0, 0, -5))
        O.forces.reset()
        self.assertEqual(O.forces.f(1), Vector3(0, 0, 0))
        self.assertEqual(O.forces.permF(1), Vector3(0, 0, 0))
        O.forces.addF(0, (0, 0, 2), permanent=True)  # deprecated form
        self.assertEqual(O.forces.permF(0), Vector3(0, 0, 2))
