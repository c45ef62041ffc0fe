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
from yade.minieigenHP import Matrix3, Vector3, Vector3i
from yade.utils import sphere, wall
from yade.wrapper import (ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, InteractionLoop,
                          Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, Ip2_FrictMat_FrictMat_FrictPhys,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator, PyRunner)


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
                InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], allowBiggerThanPeriod=True, label='collider'),
                InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                [Law2_ScGeom_FrictPhys_CundallStrack()]),
                NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4, label='newton'),
                PyRunner(iterPeriod=1, command='import yade.stress; yade.stress._inLoop()', label='stressRunner')]

    def newSphere(self, rng):
        return sphere((rng.uniform(.05, .95), rng.uniform(.05, .95), rng.uniform(.1, 2)), rng.uniform(.015, .03))

    def build(self):
        O.reset()
        O.periodic = True
        O.cell.setBox(1, 1, 3)
        O.bodies.append(wall((0, 0, 0), axis=2))
        rng = random.Random(self.seed + 1)
        O.bodies.append([self.newSphere(rng) for i in range(self.spheres)])
        O.engines = self.engines()
        O.dt = .3 * 1e-4
        O.stopAtIter = 0

    def sphereIds(self):
        return [b.id for b in O.bodies if b is not None and b.id != 0]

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
        for i in range(n):
            if O.bodies[i] is not None:
                f = O.forces.f(i)  # the force container covers every body (else IndexError)
                check(all(math.isfinite(x) for x in f), '%s: force on #%d is %s' % (where, i, f))
        self.views += 1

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


@operation('utils', weight=1)
def _utils(h, rng):
    from yade import utils
    utils.unbalancedForce(), utils.kineticEnergy(), utils.momentum(), utils.getSpheresVolume()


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


@operation('loopEngine', weight=.5, inLoop=True)
def _loopEngine(h, rng):
    es = list(O.engines)
    es[3] = NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4, label='newton')
    O.engines = es  # from inside a step: takes effect at the next one
    check(O.engines[3] == es[3], 'O.engines assigned from the loop does not read back')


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
