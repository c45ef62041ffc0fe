# Runs one check script (sys.argv[1]) in the namespace of a yade script, with checksPath and YadeCheckError defined.
# Exit status: 0 passed, 1 YadeCheckError (the check failed), 2 any other exception (the script failed).
import sys
import traceback
from yade import checks

path = sys.argv[1]
ns = dict(globals())
ns.update(checksPath=checks.checksPath, YadeCheckError=checks.YadeCheckError, __file__=path, __name__='__main__')
sys.argv = [path]
try:
    with open(path) as f:
        exec(compile(f.read(), path, 'exec'), ns)
    if O.running:
        O.pause()
except checks.YadeCheckError as e:
    print('YadeCheckError: %s' % e)
    sys.exit(1)
except SystemExit:
    raise
except BaseException:
    traceback.print_exc()
    sys.exit(2)
