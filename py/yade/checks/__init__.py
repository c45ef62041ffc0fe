"""The check tests, run by ``yade --check`` (the quick ones) and ``yade --checkall`` (also those under ``long/``,
which take more than 30 s): regular yade scripts, each run in a process of its own, that raise ``YadeCheckError``
when a result is not what it should be. A script finds its data files through ``checksPath`` (this folder: e.g.
``checksPath + '/data/100spheres'``). Exit status 0 when all passed, 1 when one failed. doc/checks.md says more."""
import glob
import os
import subprocess
import sys
import time

checksPath = os.path.dirname(os.path.abspath(__file__))


class YadeCheckError(Exception):
    """Raised by a check script whose result is not what it should be."""


def scripts(everything):
    """The check scripts, in name order: the quick ones, then (everything) those under long/."""
    found = sorted(glob.glob(os.path.join(checksPath, '*.py')))
    if everything:
        found += sorted(glob.glob(os.path.join(checksPath, 'long', '*.py')))
    return [f for f in found if not os.path.basename(f).startswith('_')]


def runAll(everything=False, timeout=900):
    from yade.tests import yadeExecutable
    runner = os.path.join(checksPath, '_runner.py')
    passed, failed = [], []
    threads = os.environ.get('OMP_NUM_THREADS', '1')
    for f in scripts(everything):
        name = os.path.relpath(f, checksPath)
        print('yade --check: %s ...' % name, flush=True)
        t0 = time.time()
        try:
            p = subprocess.run([yadeExecutable(), '-n', '-x', '-j', threads, runner, f], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=timeout, text=True)
            out, status = p.stdout, p.returncode
        except subprocess.TimeoutExpired as e:
            out, status = (e.stdout or b'').decode() if isinstance(e.stdout, bytes) else (e.stdout or ''), None
        took = time.time() - t0
        if status == 0:
            passed.append(name)
            print('  passed (%.1f s)' % took, flush=True)
            continue
        failed.append(name)
        lines = [l for l in out.splitlines() if l.strip()]
        if status is None:
            why = 'did not finish within %d s' % timeout
        elif status == 1:
            why = 'check failed'
        else:
            why = '%s failure' % name
        print('  FAILED (%.1f s): %s' % (took, why), flush=True)
        for l in lines[-15:]:
            print('    ' + l)
    total = len(passed) + len(failed)
    print('%d checks: %d passed, %d failed%s' % (total, len(passed), len(failed), (': ' + ', '.join(failed)) if failed else ''))
    if not everything:
        print('(checks under long/, over 30 s each, run with --checkall)')
    return 1 if failed else 0
