"""The regression suite, run by ``yade --test``. Exit status: 0 all passed, 1 a test failed, 2 an unexpected error."""
import os
import sys
import unittest

# modules of the suite, in the order they run
# (one per line: branches that add modules then merge without conflicts)
allTests = [
    'test_minieigen',
    'test_objectmodel',
    'test_containers',
    'test_omega',
    'test_prompt',
    'test_utils',
    'test_utils2',
    'test_geom',
    'test_collider',
    'test_physics',
    'test_cohfrict',
    'test_viscel',
    'test_hertzmindlin',
    'test_clumps',
    'test_plot',
    'test_pack',
    'test_save',
    'test_ymport',
    'test_tutorials',
    'test_cli',
    'test_tables',
    'test_batch',
    'test_modules',
    'test_namespace',
    'test_rendering',
    'test_fastpaths',
    'test_checks',
    'test_extremes',
    'test_triaxial',
    'test_factories',
    'test_kinematic',
    'test_hydroforce',
    'test_integrator',
    'test_cell',
    'test_periodic',
    'test_peristress',
]


def suite():
    loader = unittest.TestLoader()
    s = unittest.TestSuite()
    for name in allTests:
        mod = __import__('yade.tests.' + name, fromlist=[name])
        s.addTests(loader.loadTestsFromModule(mod))
    return s


def runAll():
    try:
        import yade
        yade.O.reset()
        result = unittest.TextTestRunner(stream=sys.stdout, verbosity=2).run(suite())
    except Exception:
        import traceback
        traceback.print_exc()
        return 2
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses)
    # (an expected failure, a test of a feature not built yet, counts as skipped: it passed nothing)
    skipped = len(result.skipped) + len(result.expectedFailures)
    passed = result.testsRun - failed - skipped
    print('%d passed, %d failed, %d skipped' % (passed, failed, skipped))
    if failed:
        print('*** SOME TESTS FAILED ***')
        return 1
    print('*** ALL TESTS PASSED ***')
    return 0


def yadeExecutable():
    """Path of the running yade executable (for tests that start another process)."""
    return os.readlink('/proc/self/exe')
