"""Python against the running loop: a stress harness.

A user keeps the prompt while the simulation runs in the background: they look at ``O.interactions``, add and erase
bodies, swap engines, save, pause and resume. This module does that at random, many times, and checks that nothing
crashes or hangs, that every operation either took effect or was refused with a documented error, and that every view
of the scene taken on the way is consistent (doc/DESIGN.md, "Python against the loop").

Operations are registered by name with :func:`operation`; each gets the :class:`Harness` and a ``random.Random``,
does one thing, checks that it took effect and returns, or raises one of the exceptions it declares as documented
(a refusal, counted apart); any other exception, or a failed check (:class:`StressFailure`), fails the run. Features
that come later register their own operations in the same way (clumps, factories, the 3D view reading the running
scene). The scene is periodic along x and y (a cell of 1 x 1 x 3 over the floor wall), and the periodic cell has its
operations: velGrad (whole and per component of nextVelGrad), hSize, utils.flipCell, from the prompt and from the loop. Operations run from inside the loop by a ``PyRunner`` (``iterPeriod=1``) are registered
with ``inLoop=True``.

Run it with ``yade -n -x -jN examples/stress/prompt-safety.py --ops 100000`` (the soak), or from a test with
:func:`main`; it prints one line per kind and a closing ``stress: ...`` summary.
"""
import math
import os
import random
import sys
import tempfile
import time

from yade import O
from yade.minieigenHP import Matrix3, Quaternion, Vector3, Vector3i
from yade.utils import box, sphere, wall
from yade import wrapper
from yade.wrapper import (ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, Bo1_Box_Aabb, InteractionLoop,
                          Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, Ig2_Box_Sphere_ScGeom, Ip2_FrictMat_FrictMat_FrictPhys,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator, PyRunner, BoxFactory, DomainLimiter)


class StressFailure(AssertionError):
    """An operation did not take effect, or a view of the scene was inconsistent."""


# name -> (function(harness, rng), documented exceptions, weight, inLoop)
operations = {}


def operation(name, errors=(), weight=1, inLoop=False):
    """Register an operation (decorator). *errors*: the documented exceptions that count as a refusal."""
    def deco(f):
        operations[name] = (f, tuple(errors), weight, inLoop)
        return f
    return deco


def bodyAt(i):
    """O.bodies[i], or None past the last body (trailing erased slots are dropped)."""
    return O.bodies[i] if 0 <= i < len(O.bodies) else None


def check(cond, what):
    if not cond:
        raise StressFailure(what)


class Harness:
    """A deposition of ~*spheres* spheres on a wall in a periodic cell with the usual engines, and the bookkeeping of a
    run."""

    def __init__(self, seed=1, spheres=900):
        self.seed = seed
        self.spheres = spheres
        self.rng = random.Random(seed)            # the prompt's operations
        self.loopRng = random.Random(seed + 7919)  # the PyRunner's
        self.done = {}      # kind -> operations that took effect
        self.refused = {}   # kind -> operations refused with a documented error
        self.views = 0      # consistent views checked
        self.tmpDir = tempfile.mkdtemp(prefix='yade-stress-')
        self.loopError = None
        self.build()

    # ---- the scene ----
    def engines(self):
        return [ForceResetter(),
                InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Box_Aabb()], allowBiggerThanPeriod=True, label='collider'),
                InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                [Law2_ScGeom_FrictPhys_CundallStrack()]),
                NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4, label='newton'),
                PyRunner(iterPeriod=1, command='import yade.stress; yade.stress._inLoop()', label='stressRunner'),
                # bodies added and erased by engines inside the step: a factory above the pile (armed by the operations
                # factoryArm and loopFactory) and a domain limiter (moved by the operation limiter)
                BoxFactory(center=(.5, .5, 2.5), extents=(.45, .45, .2), rMin=.015, rMax=.03, massFlowRate=3000, maxParticles=0,
                           normal=(0, 0, -1), vMin=.1, vMax=.5, vAngle=.5, silent=True, stopIfFailed=False, label='factory'),
                DomainLimiter(lo=(-1, -1, -1), hi=(2, 2, 3), iterPeriod=1, label='limiter')]

    def newSphere(self, rng):
        return sphere((rng.uniform(.05, .95), rng.uniform(.05, .95), rng.uniform(.1, 2)), rng.uniform(.015, .03))

    def build(self):
        O.reset()
        O.periodic = True
        O.cell.setBox(1, 1, 3)
        O.bodies.append(wall((0, 0, 0), axis=2))
        # the bodies the kinematic and force engines drive (operation 'kinematic'): never erased, so that an engine's ids
        # stay valid; a non-dynamic sphere (kept in the contact loop's arrays) and a box, above the heap and in it
        self.home = [((.5, .5, 2.2), Quaternion.Identity), ((.3, .6, .3), Quaternion((0, 0, 1), .3))]
        self.kinematicIds = O.bodies.append([sphere(self.home[0][0], .06, fixed=True),
                                             box(self.home[1][0], (.15, .15, .03), orientation=self.home[1][1], fixed=True)])
        rng = random.Random(self.seed + 1)
        O.bodies.append([self.newSphere(rng) for i in range(self.spheres)])
        O.engines = self.engines()
        O.dt = .3 * 1e-4
        O.stopAtIter = 0

    def sphereIds(self):
        """The bodies operations may erase or change: all but the wall, the driven bodies and the clumps."""
        keep = set([0] + list(self.kinematicIds))
        return [b.id for b in O.bodies if b is not None and b.id not in keep and not b.isClump]

    def clumpIds(self):
        return [b.id for b in O.bodies if b is not None and b.isClump]

    def newClump(self, rng, n=None):
        """Spheres for appendClumped: *n* (2 to 4 by default) overlapping spheres around a random place."""
        n = n or rng.randint(2, 4)
        x, y, z = rng.uniform(.1, .9), rng.uniform(.1, .9), rng.uniform(.3, 2)
        r = rng.uniform(.015, .025)
        return [sphere((x + rng.uniform(-r, r), y + rng.uniform(-r, r), z + k * r), r) for k in range(n)]

    def randomSphere(self, rng):
        """A sphere of the scene (None if there is none), picked in one consistent view."""
        with O.hold():
            ids = self.sphereIds()
            return O.bodies[rng.choice(ids)] if ids else None

    def count(self, table, kind):
        table[kind] = table.get(kind, 0) + 1

    # ---- views ----
    def checkScene(self, where):
        """The scene as one state: run inside O.hold() (or with the loop stopped)."""
        n = len(O.bodies)
        seen = 0
        for i in range(n):
            b = O.bodies[i]
            if b is None:
                continue
            seen += 1
            check(b.id == i, '%s: O.bodies[%d].id is %d' % (where, i, b.id))
        check(n == 0 or O.bodies[n - 1] is not None, '%s: len(O.bodies)=%d but the last slot is empty' % (where, n))
        check(len([b for b in O.bodies]) == seen, '%s: iterating O.bodies gives another count than indexing' % where)
        pairs = set()
        for I in O.interactions:
            key = (I.id1, I.id2)
            check(key not in pairs, '%s: interaction %s yielded twice' % (where, key))
            pairs.add(key)
            check(I.isReal, '%s: iteration yielded %s, which is not real' % (where, key))
            check(O.bodies[I.id1] is not None and O.bodies[I.id2] is not None,
                  '%s: interaction %s of an erased body' % (where, key))
            check(O.interactions.has(I.id1, I.id2), '%s: interaction %s not found by its ids' % (where, key))
            b1, b2 = O.bodies[I.id1], O.bodies[I.id2]
            check(not (b1.isClumpMember and b2.isClumpMember and b1.clumpId == b2.clumpId),
                  '%s: interaction %s between members of clump #%d' % (where, key, b1.clumpId))
        self.checkClumps(where)
        for i in range(n):
            if O.bodies[i] is not None:
                f = O.forces.f(i)  # the force container covers every body (else IndexError)
                check(all(math.isfinite(x) for x in f), '%s: force on #%d is %s' % (where, i, f))
        self.views += 1

    def checkClumps(self, where):
        """Every clump's members are there and name it; every member's clump is there and lists it."""
        n = len(O.bodies)
        for b in O.bodies:
            if b.isClump:
                ids = b.shape.ids
                check(ids and list(b.shape.members.keys()) == ids, '%s: clump #%d lists members %s / %s' % (where, b.id, ids, list(b.shape.members.keys())))
                for i in ids:
                    m = O.bodies[i] if i < n else None
                    check(m is not None and m.clumpId == b.id and m.isClumpMember, '%s: member #%d of clump #%d is %s' % (where, i, b.id, m and m.clumpId))
                check(b.state.mass > 0 and all(math.isfinite(x) for x in b.state.pos), '%s: clump #%d mass %s at %s, members %s' % (where, b.id, b.state.mass, b.state.pos, [(i, O.bodies[i].state.mass, O.bodies[i].dynamic, O.bodies[i].shape) for i in ids]))
            elif b.isClumpMember:
                c = O.bodies[b.clumpId] if b.clumpId < n else None
                check(c is not None and c.isClump and b.id in c.shape.ids, '%s: #%d is a member of #%d, which does not list it' % (where, b.id, b.clumpId))

    # ---- a run ----
    def run(self, ops, timeLimit=None):
        """*ops* random operations from the prompt while the loop runs (and the PyRunner does its own)."""
        global _current
        _current = self
        prompt = [(k, v) for k, v in sorted(operations.items()) if not v[3]]
        weights = [v[2] for k, v in prompt]
        t0 = time.time()
        O.run()
        for k in range(ops):
            if timeLimit and time.time() - t0 > timeLimit:
                raise StressFailure('not finished after %g s (%d operations of %d): the loop or the prompt hangs' % (timeLimit, k, ops))
            name, (f, errors, w, inLoop) = self.rng.choices(prompt, weights)[0]
            try:
                f(self, self.rng)
                self.count(self.done, name)
            except errors:
                self.count(self.refused, name)
            except StressFailure as e:
                raise StressFailure('operation %d (%s): %s' % (k, name, e))
            if self.loopError:
                raise StressFailure('inside the loop: %s' % self.loopError)
            if not O.running:
                O.stopAtIter = 0
                O.run()  # an operation may have stopped it (load, a loop error is reported above)
        O.pause()
        if self.loopError:
            raise StressFailure('inside the loop: %s' % self.loopError)
        self.checkScene('at the end')
        it = O.iter
        O.stopAtIter = 0
        O.run(20, True)
        check(O.iter == it + 20, 'the scene does not run on at the end (iter %d, expected %d)' % (O.iter, it + 20))
        for b in O.bodies:
            if b is not None:
                check(all(math.isfinite(x) for x in b.state.pos), 'body #%d at %s' % (b.id, b.state.pos))
        self.checkScene('after running on')
        self.elapsed = time.time() - t0
        _current = None
        return self

    def report(self, out=sys.stdout):
        kinds = sorted(set(self.done) | set(self.refused) | set(operations))
        for kind in kinds:
            print('  %-22s done %6d   refused %6d' % (kind, self.done.get(kind, 0), self.refused.get(kind, 0)), file=out)
        def ops(inLoop):
            return sum(v for t in (self.done, self.refused) for k, v in t.items() if operations[k][3] == inLoop)
        print('stress: %d operations from the prompt, %d steps run (each with an operation of the PyRunner), %d consistent views, '
              '%d threads, %.1f s, %d parks' % (ops(False), ops(True), self.views, O.numThreads, self.elapsed, O._parks), file=out)

    def missing(self):
        """Kinds that never took effect (a run that refuses everything, or never runs the loop, does not pass)."""
        return [k for k in operations if self.done.get(k, 0) == 0]


_current = None


def _inLoop():
    """The PyRunner's command: one random in-loop operation per step."""
    h = _current
    if h is None:
        return
    inLoop = [(k, v) for k, v in sorted(operations.items()) if v[3]]
    name, (f, errors, w, il) = h.loopRng.choices(inLoop, [v[2] for k, v in inLoop])[0]
    try:
        f(h, h.loopRng)
        h.count(h.done, name)
    except errors:
        h.count(h.refused, name)
    except Exception as e:
        if h.loopError is None:
            h.loopError = '%s (%s): %s' % (name, type(e).__name__, e)


# ---------------- the operations from the prompt ----------------
@operation('append', weight=3)
def _append(h, rng):
    b = h.newSphere(rng)
    i = O.bodies.append(b)
    check(b.id == i, 'appended body has id %d, append returned %d' % (b.id, i))
    with O.hold():
        # (unless the PyRunner erased it since: then its id is -1, and the slot may hold a newer body)
        check(bodyAt(i) == b if b.id == i else b.id == -1, 'appended body #%d: O.bodies[%d] is another body, its id %d' % (i, i, b.id))


@operation('erase', weight=3)
def _erase(h, rng):
    b = h.randomSphere(rng)
    if b is None:
        return
    i = b.id
    erased = O.bodies.erase(i)  # (False when the PyRunner erased it first: documented)
    with O.hold():
        check(bodyAt(i) != b and b.id == -1, 'erased body #%d still there (erase returned %s)' % (i, erased))
        check(not O.interactions.withBodyAll(i) or bodyAt(i) is not None, 'interactions of erased body #%d left' % i)


@operation('engines', weight=2)
def _engines(h, rng):
    import builtins
    O.engines = h.engines()  # (the PyRunner may replace one of them right after)
    with O.hold():
        es = h.engines()
        O.engines = es
        check([e == f for e, f in zip(O.engines, es)] == [True] * len(es), 'O.engines is not the list assigned')
        check(builtins.newton == es[3], 'label newton does not name the new NewtonIntegrator')


@operation('interactions', errors=(IndexError,), weight=3)
def _interactions(h, rng):
    view = [(i.id1, i.id2) for i in O.interactions]
    check(len(set(view)) == len(view), 'an interaction yielded twice in one view')
    h.views += 1
    for a, b in view[:5]:
        O.interactions.erase(a, b)  # IndexError if the loop ended it meanwhile: documented


@operation('interactionsHeld', weight=2)
def _interactionsHeld(h, rng):
    with O.hold():
        view = list(O.interactions)
        for I in view[:5]:
            O.interactions.erase(I.id1, I.id2)
            check(not O.interactions.has(I.id1, I.id2), 'interaction %d-%d still there after erase' % (I.id1, I.id2))


@operation('lookup', errors=(IndexError,), weight=2)
def _lookup(h, rng):
    view = O.interactions.all()
    if not view:
        return
    I = rng.choice(view)
    J = O.interactions[I.id1, I.id2]  # IndexError when it ended meanwhile: documented
    check((J.id1, J.id2) == (I.id1, I.id2), 'O.interactions[%d,%d] gave %d-%d' % (I.id1, I.id2, J.id1, J.id2))
    if J.geom is not None:
        J.geom.penetrationDepth, J.geom.normal
    if J.phys is not None:
        J.phys.normalForce, J.phys.shearForce


@operation('clearInteractions', weight=.2)
def _clearInteractions(h, rng):
    with O.hold():
        O.interactions.clear()
        check(len(O.interactions) == 0, 'O.interactions.clear() left %d' % len(O.interactions))


@operation('bodiesView', weight=2)
def _bodiesView(h, rng):
    view = list(O.bodies)  # (one consistent view; its bodies may be erased by the PyRunner right after)
    check(len(set(view)) == len(view), 'a body yielded twice in one view')
    check(None not in view, 'iteration yielded None')
    with O.hold():
        view = list(O.bodies)
        ids = [b.id for b in view]
        check(all(i >= 0 for i in ids), 'iteration yielded an erased body (id %s)' % min(ids))
        check(len(set(ids)) == len(ids), 'two bodies of one view have the same id')
    h.views += 2


@operation('checkScene', weight=1)
def _checkScene(h, rng):
    with O.hold():
        h.checkScene('during the run')


@operation('saveTmp', weight=1)
def _saveTmp(h, rng):
    O.saveTmp('stress')
    check('stress' in O.lsTmp(), 'O.saveTmp did not save')


@operation('save', weight=.3)
def _save(h, rng):
    f = os.path.join(h.tmpDir, 'stress.yade.gz')
    O.save(f)
    check(os.path.getsize(f) > 0, 'O.save wrote nothing')


@operation('loadTmp', errors=(RuntimeError,), weight=.3)
def _loadTmp(h, rng):
    if 'stress' not in O.lsTmp():
        raise RuntimeError('nothing saved yet')
    O.loadTmp('stress')  # stops the loop and replaces the scene; run() starts it again
    check(not O.running, 'the loop still runs after O.loadTmp')
    h.checkScene('after loadTmp')


@operation('pauseRun', weight=2)
def _pauseRun(h, rng):
    O.pause()
    check(not O.running, 'O.pause() returned with the loop running')
    O.stopAtIter = 0
    O.run()
    check(O.running, 'O.run() did not start the loop')


@operation('pauseRunForce', weight=2)
def _pauseRunForce(h, rng):
    O.run()
    O.pause()
    O.run()
    O.forces.addF(0, (0, 0, 1))
    O.pause()
    check(not O.running, 'O.pause() returned with the loop running')
    O.run()


@operation('vel', weight=3)
def _vel(h, rng):
    b = h.randomSphere(rng)
    if b is None:
        return
    v = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
    b.state.vel = v  # between two steps
    with O.hold():
        b.state.vel = v
        check(tuple(b.state.vel) == v, 'state.vel set to %s reads %s' % (v, b.state.vel))


@operation('addF', weight=3)
def _addF(h, rng):
    with O.hold():
        ids = h.sphereIds()
        if not ids:
            return
        i = rng.choice(ids)
        f0 = O.forces.f(i)
        O.forces.addF(i, (0, 0, 1))
        check(abs(O.forces.f(i)[2] - f0[2] - 1) < 1e-9 * max(1, abs(f0[2])), 'addF did not add (%s then %s)' % (f0, O.forces.f(i)))
    O.forces.addF(0, (0, 0, 1))  # between two steps
    O.forces.addT(0, (0, 0, 1))
    O.forces.f(0), O.forces.t(0)


@operation('permF', weight=1)
def _permF(h, rng):
    with O.hold():
        ids = h.sphereIds()
        if not ids:
            return
        i = rng.choice(ids)
        O.forces.setPermF(i, (0, 0, -1e-6))
        check(O.forces.permF(i) == (0, 0, -1e-6), 'setPermF did not set')
        O.forces.setPermF(i, (0, 0, 0))


@operation('attributes', weight=2)
def _attributes(h, rng):
    b = h.randomSphere(rng)
    if b is None:
        return
    d = b.state.dict()
    b.shape.radius, b.material.young, b.bound, b.intrs()
    check('pos' in d, 'State.dict() has no pos')
    O.iter, O.time, O.dt, O.speed, len(O.bodies), len(O.interactions), O.interactions.countReal()


def _engine(label):
    for e in O.engines:
        if e.label == label:
            return e
    return None


@operation('factoryArm', weight=2)
def _factoryArm(h, rng):
    with O.hold():
        f = _engine('factory')
        n = f.numParticles + rng.randint(1, 3)
        f.maxParticles = n
        check(f.maxParticles == n, 'factory.maxParticles set to %d reads %d' % (n, f.maxParticles))
        check(len(f.ids) == f.numParticles, 'factory: %d ids for %d particles' % (len(f.ids), f.numParticles))


@operation('factoryView', weight=2)
def _factoryView(h, rng):
    with O.hold():
        f = _engine('factory')
        ids = f.ids
        check(len(ids) == f.numParticles, 'factory: %d ids for %d particles' % (len(ids), f.numParticles))
        check(f.numParticles <= max(0, f.maxParticles), 'factory made %d particles, maxParticles is %d' % (f.numParticles, f.maxParticles))
        check(math.isfinite(f.totalMass) and f.totalMass >= 0, 'factory.totalMass is %s' % f.totalMass)
        for i in ids[-3:]:
            b = bodyAt(i)  # (erased since, or its slot reused: any body or None)
            check(b is None or b.id == i, 'factory body #%d reads id %s' % (i, b.id if b else None))
        h.views += 1


@operation('limiter', weight=1)
def _limiter(h, rng):
    with O.hold():
        lim = _engine('limiter')
        z = rng.choice((3, 3, 1.8))  # (1.8: the spheres above are erased inside the next step)
        lim.hi = (2, 2, z)
        check(lim.hi[2] == z, 'limiter.hi set to z=%g reads %s' % (z, lim.hi))
        check(lim.nDeleted >= 0 and lim.mDeleted >= 0 and lim.vDeleted >= 0 and (lim.nDeleted == 0) == (lim.mDeleted == 0),
              'limiter: %d deleted, mass %g, volume %g' % (lim.nDeleted, lim.mDeleted, lim.vDeleted))


@operation('loopFactory', weight=1, inLoop=True)
def _loopFactory(h, rng):
    f = _engine('factory')
    if f is None:
        return
    f.maxParticles = f.numParticles + 1  # (the factory runs after this PyRunner, in the same step)
    check(f.maxParticles == f.numParticles + 1, 'factory.maxParticles set from the loop does not read back')


@operation('utils', weight=1)
def _utils(h, rng):
    from yade import utils
    utils.unbalancedForce(), utils.kineticEnergy(), utils.momentum(), utils.getSpheresVolume()


# ---------------- clumps from the prompt ----------------
@operation('clumpAppend', weight=2)
def _clumpAppend(h, rng):
    bs = h.newClump(rng)
    cid, ids = O.bodies.appendClumped(bs)
    # (a body's id is -1 when the PyRunner erased it since)
    check(len(ids) == len(bs) and all(b.id in (i, -1) for b, i in zip(bs, ids)), 'appendClumped returned %s for bodies %s' % (ids, [b.id for b in bs]))
    with O.hold():
        c = bodyAt(cid)
        if c is not None and c.isClump and c.shape.ids == ids:  # (unless the PyRunner erased it or one of its members)
            check(all(O.bodies[i].clumpId == cid for i in ids), 'members of the new clump #%d do not name it' % cid)


@operation('clumpMany', weight=.3)
def _clumpMany(h, rng):
    bs = h.newClump(rng, rng.randint(10, 30))  # (a clump with many members)
    cid, ids = O.bodies.appendClumped(bs, discretization=rng.choice([0, 0, 3]))
    check(len(ids) == len(bs), 'appendClumped of %d gave %d members' % (len(bs), len(ids)))


@operation('clumpExisting', errors=(ValueError, IndexError), weight=1)
def _clumpExisting(h, rng):
    with O.hold():
        ids = [i for i in h.sphereIds() if O.bodies[i].isStandalone]
    if len(ids) < 2:
        return
    pick = rng.sample(ids, 2)
    cid = O.bodies.clump(pick)  # (refused if the PyRunner erased or clumped one meanwhile: documented)
    with O.hold():
        c = bodyAt(cid)
        if c is not None and c.isClump and c.shape.ids == pick:
            check(all(O.bodies[i].clumpId == cid for i in pick), 'clump() of %s: members do not name #%d' % (pick, cid))


@operation('clumpErase', weight=2)
def _clumpErase(h, rng):
    with O.hold():
        ids = h.clumpIds()
        if not ids:
            return
        cid = rng.choice(ids)
        members = O.bodies[cid].shape.ids
        withMembers = rng.random() < .5
        check(O.bodies.erase(cid, withMembers), 'erase of clump #%d returned False' % cid)
        check(bodyAt(cid) is None or not bodyAt(cid).isClump, 'clump #%d still there' % cid)
        for i in members:
            m = bodyAt(i)
            check((m is None) if withMembers else (m is not None and m.isStandalone),
                  'member #%d of erased clump #%d: %s' % (i, cid, 'still there' if withMembers else 'not standalone'))
    O.bodies.erase(rng.choice(ids), rng.random() < .5)  # (between two steps; False if erased meanwhile)


@operation('clumpEdit', errors=(ValueError, IndexError), weight=1)
def _clumpEdit(h, rng):
    with O.hold():
        clumps = h.clumpIds()
        free = [i for i in h.sphereIds() if O.bodies[i].isStandalone]
        if not clumps:
            return
        cid = rng.choice(clumps)
        members = O.bodies[cid].shape.ids
        if free and rng.random() < .5:
            b = rng.choice(free)
            O.bodies.addToClump(b, cid)
            check(O.bodies[b].clumpId == cid and b in O.bodies[cid].shape.ids, 'addToClump: #%d not in clump #%d' % (b, cid))
        elif len(members) > 2:
            b = rng.choice(members)
            O.bodies.releaseFromClump(b, cid)
            check(O.bodies[b].isStandalone and b not in O.bodies[cid].shape.ids, 'releaseFromClump: #%d still in clump #%d' % (b, cid))
        else:
            b = rng.choice(members)
            O.bodies.erase(b)  # a member erased: the clump goes on without it (or goes, with its last one)
            c = bodyAt(cid)
            check(bodyAt(b) is None and (c is None or not c.isClump or b not in c.shape.ids), 'erased member #%d still in clump #%d' % (b, cid))
        h.checkClumps('after a clump edit')
    if free:
        O.bodies.addToClump(rng.choice(free), rng.choice(clumps))  # (outside a hold: refused when stale, documented)


@operation('clumpReplace', weight=.2)
def _clumpReplace(h, rng):
    from yade.utils import clumpTemplate
    ret = O.bodies.replaceByClumps([clumpTemplate([1, .8], [(-.4, 0, 0), (.5, 0, 0)])], [.005])
    with O.hold():
        for cid, ids in ret:
            c = bodyAt(cid)
            if c is not None and c.isClump and c.shape.ids == ids:
                check(all(O.bodies[i].clumpId == cid for i in ids), 'replaceByClumps: members of #%d do not name it' % cid)


@operation('clumpProperties', weight=.2)
def _clumpProperties(h, rng):
    O.bodies.updateClumpProperties(discretization=rng.choice([0, 2]))
    O.bodies.getRoundness()


# the periodic cell: a velocity gradient of small shear and stretch (its trace not positive: the cell does not grow
# without bounds), a cell near the unit box
def randomVelGrad(rng):
    m = Matrix3(*[rng.uniform(-.05, .05) for k in range(9)])
    t = m.trace()
    if t > 0:
        for k in range(3):
            m[k, k] -= t / 3
    return m


def randomHSize(rng):
    """Near the unit box, or sheared enough for utils.flipCell to flip it."""
    if rng.random() < .3:
        return Matrix3(1, rng.choice((-.8, .8)), rng.choice((-.7, .7)), 0, 1, rng.choice((-.6, .6)), 0, 0, 3)
    return Matrix3(rng.uniform(.95, 1.05), rng.uniform(-.1, .1), rng.uniform(-.1, .1), 0, rng.uniform(.95, 1.05), rng.uniform(-.1, .1), 0, 0, 3)


def images():
    """Where each interaction puts the second body's image relative to the first (x2 + hSize·cellDist - x1)."""
    H = O.cell.hSize
    return {(I.id1, I.id2): O.bodies[I.id2].state.pos + H * Vector3(*[float(c) for c in I.cellDist]) - O.bodies[I.id1].state.pos for I in O.interactions}


def flipChecked(where):
    """utils.flipCell, checked: hSize becomes hSize (I + flip), and every interaction keeps its image."""
    from yade import utils
    H, before = Matrix3(O.cell.hSize), images()
    f = utils.flipCell()
    check((O.cell.hSize - H * (Matrix3.Identity + f)).norm() < 1e-12, '%s: flipCell: hSize %s is not %s (I + %s)' % (where, O.cell.hSize, H, f))
    after = images()
    check(set(after) == set(before), '%s: flipCell changed the interactions' % where)
    for k, d in before.items():
        check((after[k] - d).norm() < 1e-9, '%s: flipCell moved the image of interaction %s from %s to %s' % (where, k, d, after[k]))
    return f


@operation('velGrad', weight=2)
def _velGrad(h, rng):
    m = randomVelGrad(rng)
    O.cell.velGrad = m  # (deferred: nextVelGrad, applied by NewtonIntegrator)
    with O.hold():
        O.cell.velGrad = m
        check(O.cell.nextVelGrad == m and O.cell.velGradChanged, 'velGrad set to %s: nextVelGrad %s' % (m, O.cell.nextVelGrad))
        O.cell.nextVelGrad[0, 1] = .01  # (per component: takes effect)
        check(O.cell.nextVelGrad[0, 1] == .01, 'nextVelGrad[0,1] set to .01 reads %s' % O.cell.nextVelGrad[0, 1])
    if rng.random() < .3:
        O.cell.velGrad = Matrix3.Zero


@operation('hSize', errors=(ValueError,), weight=1)
def _hSize(h, rng):
    m = randomHSize(rng)
    with O.hold():
        O.cell.hSize = m
        check(O.cell.hSize == m and O.cell.refHSize == m, 'hSize set to %s reads %s' % (m, O.cell.hSize))
        before = O.cell.dict()
        try:
            O.cell.hSize = Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 0)  # (degenerate: refused, nothing changed)
        except ValueError:
            check(O.cell.dict() == before, 'a refused hSize changed the cell')
        else:
            raise StressFailure('a degenerate hSize was accepted')
    O.cell.hSize = randomHSize(rng)  # between two steps


@operation('flipCell', weight=1)
def _flipCell(h, rng):
    from yade import utils
    with O.hold():
        flipChecked('flipCell')
        h.checkScene('after flipCell')
    utils.flipCell()  # between two steps (often nothing to flip)


@operation('cellViews', weight=1)
def _cellViews(h, rng):
    c = O.cell
    c.size, c.volume, c.trsf, c.hSize0, c.getDefGrad(), c.getSmallStrain(), c.getPolarDecOfDefGrad(), c.getSpin(), c.wrap(Vector3(3.3, -2, 7))
    with O.hold():
        check(abs(O.cell.volume - O.cell.hSize.determinant()) < 1e-9, 'Cell.volume %s, det(hSize) %s' % (O.cell.volume, O.cell.hSize.determinant()))
        check(all(abs(c) < 1000 for I in O.interactions for c in I.cellDist), 'an interaction with a cellDist out of any range')
        h.views += 1


# ---------------- the operations from inside the loop (a PyRunner, iterPeriod=1) ----------------
@operation('loopNothing', weight=6, inLoop=True)
def _loopNothing(h, rng):
    O.iter


@operation('loopAppend', weight=1, inLoop=True)
def _loopAppend(h, rng):
    b = h.newSphere(rng)
    i = O.bodies.append(b)
    check(O.bodies[i] == b, 'appended from the loop: O.bodies[%d] is another body' % i)


@operation('loopErase', weight=1, inLoop=True)
def _loopErase(h, rng):
    ids = h.sphereIds()
    if not ids:
        return
    i = rng.choice(ids)
    check(O.bodies.erase(i), 'erase of existing #%d from the loop returned False' % i)
    check(bodyAt(i) is None, 'erased from the loop: #%d still there' % i)


@operation('loopClump', weight=.5, inLoop=True)
def _loopClump(h, rng):
    cid, ids = O.bodies.appendClumped(h.newClump(rng))
    check(O.bodies[cid].isClump and O.bodies[cid].shape.ids == ids, 'appendClumped from the loop: #%d is not that clump' % cid)


@operation('loopClumpErase', weight=.5, inLoop=True)
def _loopClumpErase(h, rng):
    ids = h.clumpIds()
    if not ids:
        return
    cid = rng.choice(ids)
    members = O.bodies[cid].shape.ids
    check(O.bodies.erase(rng.choice(members) if rng.random() < .3 else cid, rng.random() < .5), 'erase from the loop returned False')
    h.checkClumps('after erasing from the loop')


@operation('loopEngine', weight=.5, inLoop=True)
def _loopEngine(h, rng):
    es = list(O.engines)
    k = [i for i, e in enumerate(es) if isinstance(e, NewtonIntegrator)][0]  # (a kinematic engine may stand before it)
    es[k] = NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4, label='newton')
    O.engines = es  # from inside a step: takes effect at the next one
    check(O.engines[k] == es[k], 'O.engines assigned from the loop does not read back')


# ---------------- kinematic and force engines (driving the bodies of Harness.kinematicIds) ----------------
def _randomAxis(rng):
    return (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1) + 2)  # (never zero)


def _randomDriver(h, rng):
    """A random engine driving the kinematic bodies: bounded motions (harmonic, rotations, short-lived translations)."""
    ids = list(h.kinematicIds)
    w = wrapper
    ax = _randomAxis(rng)
    centre = h.home[0][0]
    choices = [
        lambda: w.TranslationEngine(ids=ids, translationAxis=ax, velocity=rng.uniform(-.2, .2)),
        lambda: w.RotationEngine(ids=ids, rotationAxis=ax, angularVelocity=rng.uniform(-3, 3), rotateAroundZero=rng.random() < .5, zeroPoint=centre),
        lambda: w.HelixEngine(ids=ids, rotationAxis=(0, 0, 1), angularVelocity=rng.uniform(-3, 3), linearVelocity=rng.uniform(-.1, .1), zeroPoint=centre),
        lambda: w.InterpolatingHelixEngine(ids=ids, rotationAxis=ax, times=[0, .01, .02], angularVelocities=[0, 2, -2], wrap=True, slope=.01, zeroPoint=centre),
        lambda: w.HarmonicMotionEngine(ids=ids, A=(.05, 0, .02), f=(5, 0, 3)),
        lambda: w.HarmonicRotationEngine(ids=ids, rotationAxis=ax, A=.5, f=4.),
        lambda: w.TranslationEngine(ids=ids, translationAxis=(0, 0, 1), velocity=.1) + w.RotationEngine(rotationAxis=ax, angularVelocity=2.)
                + w.HarmonicMotionEngine(A=(.02, .02, 0), f=(3, 3, 0)),
        lambda: w.StepDisplacer(ids=ids, mov=(0, 0, rng.uniform(-1e-5, 1e-5)), rot=Quaternion(ax, 1e-4), setVelocities=rng.random() < .5),
        lambda: w.ServoPIDController(ids=ids, axis=(0, 0, -1), target=1., kP=1e-4, maxVelocity=.1, iterPeriod=rng.choice([1, 10])),
        lambda: w.ForceEngine(ids=ids, force=(0, 0, rng.uniform(-1, 1))),
        lambda: w.TorqueEngine(ids=ids, moment=ax),
        lambda: w.DragEngine(ids=ids), lambda: w.LinearDragEngine(ids=ids),
        lambda: w.RadialForceEngine(ids=ids, axisPt=centre, axisDir=ax, fNorm=1.),
        lambda: w.InterpolatingDirectedForceEngine(ids=ids, times=[0, 1], magnitudes=[0, 1], direction=ax),
        lambda: w.HarmonicForceEngine(ids=ids, A=(1, 1, 1), f=(2, 2, 2)),
        lambda: w.AxialGravityEngine(axisPoint=centre, axisDirection=(0, 0, 1), acceleration=.1),
        lambda: w.CentralConstantAccelerationEngine(centralBody=ids[0], accel=.1, mask=0),
    ]
    return rng.choice(choices)()


@operation('kinematic', weight=2)
def _kinematic(h, rng):
    """Put a random driving engine before NewtonIntegrator (replacing the previous one), the driven bodies back home."""
    eng = _randomDriver(h, rng)
    eng.label = 'stressDriver'
    with O.hold():
        for i, (pos, ori) in zip(h.kinematicIds, h.home):
            b = O.bodies[i]
            b.state.pos, b.state.ori, b.state.vel, b.state.angVel = pos, ori, (0, 0, 0), (0, 0, 0)
        es = [e for e in O.engines if e.label != 'stressDriver']
        k = [i for i, e in enumerate(es) if isinstance(e, NewtonIntegrator)][0]
        es.insert(k, eng)
        O.engines = es
        check(O.engines[k] == eng, 'the driving engine is not where it was put')


@operation('kinematicAttrs', weight=1)
def _kinematicAttrs(h, rng):
    """Change the driving engine while it runs: dead, its speeds; read its outputs."""
    with O.hold():
        es = [e for e in O.engines if e.label == 'stressDriver']
        if not es:
            return
        e = es[0]
        e.dead = rng.random() < .2
        for a in ('velocity', 'angularVelocity', 'linearVelocity'):
            if hasattr(e, a):
                v = rng.uniform(-.2, .2)
                setattr(e, a, v)
                check(getattr(e, a) == v, '%s.%s set to %s reads %s' % (e.name, a, v, getattr(e, a)))
        for a in ('angleTurned', 'current', 'curVel', 'comb', 'ids'):
            if hasattr(e, a): getattr(e, a)
        for i in h.kinematicIds:
            s = O.bodies[i].state
            check(all(math.isfinite(x) for x in tuple(s.pos) + tuple(s.vel)), 'driven body #%d at %s, velocity %s' % (i, s.pos, s.vel))


@operation('kinematicBad', weight=1)
def _kinematicBad(h, rng):
    """Bad input to the engines from the prompt: clear errors, the scene untouched."""
    w = wrapper
    try:
        w.RotationEngine(rotationAxis=(0, 0, 0))
        raise StressFailure('a zero rotationAxis was accepted')
    except ValueError:
        pass
    n = len(O.bodies)
    for e in (w.TranslationEngine(ids=[n + 5], translationAxis=(1, 0, 0)), w.ForceEngine(ids=[-3])):
        try:
            O.runEngine(e)  # (between two steps)
            raise StressFailure('%s with ids %s ran' % (e.name, list(e.ids)))
        except IndexError:
            pass


@operation('callbacks', weight=1)
def _callbacks(h, rng):
    """A SumIntrForcesCb put into (or taken out of) the running InteractionLoop; its sums read while it runs."""
    with O.hold():
        loops = [e for e in O.engines if isinstance(e, InteractionLoop)]
        if not loops:
            return
        loop = loops[0]
        if loop.callbacks and rng.random() < .3:
            loop.callbacks = []
            check(loop.callbacks == [], 'InteractionLoop.callbacks cleared reads %s' % loop.callbacks)
            return
        if not loop.callbacks:
            loop.callbacks = [wrapper.SumIntrForcesCb()]
        cb = loop.callbacks[0]
        check(math.isfinite(cb.force) and cb.force >= 0 and cb.numIntr >= 0, 'SumIntrForcesCb reads force %s, numIntr %s' % (cb.force, cb.numIntr))


@operation('loopKinematic', weight=.5, inLoop=True)
def _loopKinematic(h, rng):
    es = [e for e in O.engines if e.label == 'stressDriver']
    if es:
        es[0].dead = rng.random() < .3


@operation('loopVelGrad', weight=.5, inLoop=True)
def _loopVelGrad(h, rng):
    m = randomVelGrad(rng)
    O.cell.velGrad = m  # (from inside a step: NewtonIntegrator of this step or the next applies it)
    check(O.cell.nextVelGrad == m, 'velGrad set from the loop: nextVelGrad %s' % O.cell.nextVelGrad)


@operation('loopFlip', weight=.5, inLoop=True)
def _loopFlip(h, rng):
    flipChecked('flipCell from the loop')


def main(argv=None):
    """Command line of the harness: --ops N --seed S --spheres N --time-limit SECONDS."""
    import argparse
    ap = argparse.ArgumentParser(prog='prompt-safety')
    ap.add_argument('--ops', type=int, default=3000)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--spheres', type=int, default=900)
    ap.add_argument('--time-limit', type=float, default=None, help='fail if the operations take longer (a hang)')
    a = ap.parse_args(argv)
    import faulthandler
    if a.time_limit:
        faulthandler.dump_traceback_later(a.time_limit * 1.5 + 30, exit=True)  # a real hang: stacks, then exit
    h = Harness(seed=a.seed, spheres=a.spheres)
    try:
        h.run(a.ops, timeLimit=a.time_limit)
    except StressFailure as e:
        O.pause()
        print('stress: FAILED: %s' % e)
        return 1
    h.report()
    miss = h.missing()
    if miss:
        print('stress: FAILED: kinds that never took effect: %s' % ', '.join(miss))
        return 1
    print('stress: passed')
    return 0
