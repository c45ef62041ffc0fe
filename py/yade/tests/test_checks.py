"""yade --check / --checkall (the documentation's check tests, 3.1.4): scripts raising YadeCheckError, checksPath,
a summary and the exit status."""
import io
import os
import shutil
import tempfile
import unittest
from contextlib import redirect_stdout

from yade import checks
from yade.tests import yadeExecutable
import subprocess


class TestChecks(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as f:
            f.write(text)
        return path

    def testRunnerStatus(self):
        # 0 passed, 1 YadeCheckError (the check failed), 2 another exception (the script failed)
        runner = os.path.join(checks.checksPath, '_runner.py')
        cases = (('ok.py', 'x = O.iter\n', 0), ('bad.py', 'raise YadeCheckError("value 3, expected 4")\n', 1),
                 ('broken.py', 'undefinedName\n', 2), ('path.py', 'open(checksPath + "/data/100spheres").read()\n', 0))
        for name, text, status in cases:
            p = subprocess.run([yadeExecutable(), '-n', '-x', runner, self.write(name, text)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            self.assertEqual(p.returncode, status, (name, p.stdout))
            if status == 1:
                self.assertIn('value 3, expected 4', p.stdout)

    def testSummaryAndExitStatus(self):
        # runAll over a folder: the quick checks with --check, those under long/ too with --checkall
        shutil.copy(os.path.join(checks.checksPath, '_runner.py'), self.dir)
        self.write('checkA.py', 'pass\n')
        self.write('checkB.py', 'raise YadeCheckError("B is wrong")\n')
        self.write('long/checkC.py', 'pass\n')
        self.write('_helper.py', 'raise RuntimeError("not a check")\n')
        saved = checks.checksPath
        checks.checksPath = self.dir
        try:
            for everything, total in ((False, 2), (True, 3)):
                out = io.StringIO()
                with redirect_stdout(out):
                    status = checks.runAll(everything=everything)
                text = out.getvalue()
                self.assertEqual(status, 1, text)
                self.assertIn('%d checks: %d passed, 1 failed: checkB.py' % (total, total - 1), text)
                self.assertIn('B is wrong', text)
                self.assertEqual('long/checkC.py' in text, everything, text)
            os.remove(os.path.join(self.dir, 'checkB.py'))
            with redirect_stdout(io.StringIO()):
                self.assertEqual(checks.runAll(everything=True), 0)
        finally:
            checks.checksPath = saved

    def testShippedQuickChecksPass(self):
        # the shipped checks (Hertz impact, energy balance of a closed box, ...) through the command line
        p = subprocess.run([yadeExecutable(), '-n', '--check'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stdout)
        n = len(checks.scripts(False))
        self.assertGreaterEqual(n, 3)
        self.assertIn('%d checks: %d passed, 0 failed' % (n, n), p.stdout)
