"""InsertionSortCollider against brute force (issue 23): every pair of bodies whose bounds overlap (and whose masks
allow it) is an interaction after the collider ran, and no other pair; on polydisperse clouds with size ratios up to
10, bodies more than four times the median size, walls, facets and boxes, after motion too."""
import random
import unittest

from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Facet_Aabb, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, InsertionSortCollider)


def bruteForcePairs():
    """Every pair tested (the bounds read once)."""
    bs = [(b.id, b.groupMask, tuple(b.bound.min), tuple(b.bound.max)) for b in O.bodies if b is not None and b.bound is not None]
    pairs = set()
    for i, (ia, ma, amin, amax) in enumerate(bs):
        for ib, mb, bmin, bmax in bs[i + 1:]:
            if (ma & mb) and all(amin[k] <= bmax[k] and bmin[k] <= amax[k] for k in range(3)):
                pairs.add((min(ia, ib), max(ia, ib)))
    return pairs


def colliderPairs():
    return set((min(i.id1, i.id2), max(i.id1, i.id2)) for i in O.interactions.all())


class TestColliderAgainstBruteForce(unittest.TestCase):
    def setUp(self):
        O.reset()

    def scene(self, seed, n=1200):
        rnd = random.Random(seed)
        O.bodies.append([utils.wall(0, axis=2), utils.wall(10, axis=0)])
        O.bodies.append(utils.box((5, 5, 1), (4, 3, .2), fixed=True))          # far larger than the median
        O.bodies.append(utils.facet([(0, 0, 3), (9, 0, 3), (0, 9, 3)]))         # likewise
        O.bodies.append(utils.facet([(2, 2, 5), (2.3, 2, 5), (2, 2.3, 5.2)]))   # a small one
        for k in range(n):
            r = .05 * 10 ** rnd.random()  # radii .05 … .5: a ratio of 10
            b = utils.sphere((rnd.uniform(0, 6), rnd.uniform(0, 6), rnd.uniform(0, 4)), r)  # (dense: the grid keeps its cells)
            if rnd.random() < .1:
                b.groupMask = 2  # does not meet mask-1 bodies
            O.bodies.append(b)
        for k in range(5):
            O.bodies.append(utils.sphere((rnd.uniform(0, 10), rnd.uniform(0, 10), rnd.uniform(0, 6)), rnd.uniform(1, 2)))  # > 4x median
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()],
                                                            verletDist=.02, label='collider')]
        O.dt = 1e-3
        return rnd

    def check(self, where):
        got, want = colliderPairs(), bruteForcePairs()
        self.assertGreater(len(want), 100)
        self.assertEqual(sorted(want - got)[:10], [], '%s: overlapping bounds without an interaction' % where)
        self.assertEqual(sorted(got - want)[:10], [], '%s: interactions of bounds that do not overlap' % where)

    def testClouds(self):
        for seed in (1, 2):
            O.reset()
            rnd = self.scene(seed)
            O.step()
            self.check('seed %d' % seed)
            # move the spheres by more than the Verlet distance, some far, and run the collider again
            for b in O.bodies:
                if b is not None and b.shape.name == 'Sphere':
                    b.state.pos += Vector3(rnd.uniform(-.3, .3), rnd.uniform(-.3, .3), rnd.uniform(-.3, .3))
            O.bodies[10].state.pos = O.bodies[11].state.pos  # (two spheres at one place)
            O.step()
            self.check('seed %d, moved' % seed)
