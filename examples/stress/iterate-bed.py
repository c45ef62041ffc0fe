# O.interactions iterated from the prompt while the benchmark bed (examples/bench/deposition.py) runs in the
# background: every view is checked (each interaction once, real, its bodies existing; half of the views in O.hold()
# so that the bodies are checked in the same state), and the loop's progress meanwhile is printed.
#   yade -n -x -j2 examples/stress/iterate-bed.py --cache F [--views 1000]
import os
import sys
import time

views = 1000
if '--views' in sys.argv:
    i = sys.argv.index('--views')
    views = int(sys.argv[i + 1])
    del sys.argv[i:i + 2]
sys.argv = [sys.argv[0], '--steps', '1', '--no-timing'] + sys.argv[1:]
exec(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'bench', 'deposition.py')).read())

O.stopAtIter = 0
O.run()
it0, t0, bad, n = O.iter, time.time(), 0, 0
for k in range(views):
    if k % 2:
        with O.hold():
            v = list(O.interactions)
            ok = all(I.isReal and O.bodies[I.id1] is not None and O.bodies[I.id2] is not None for I in v)
    else:
        v = list(O.interactions)
        ok = True
    ids = [(I.id1, I.id2) for I in v]
    ok = ok and len(set(ids)) == len(ids)
    bad += not ok
    n += len(v)
dt = time.time() - t0
print('views: %d, inconsistent: %d, interactions seen: %d, steps meanwhile: %d in %.1f s (%.0f steps/s)' %
      (views, bad, n, O.iter - it0, dt, (O.iter - it0) / dt))
O.pause()
sys.exit(1 if bad else 0)
