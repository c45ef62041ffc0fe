"""The tutorial scripts of the documentation run unmodified, headless (yade -n -x)."""
import os
import unittest

from yade import config
from yade.tests.test_cli import runYade

tutorials = os.path.join(getattr(config, 'sourceDir', ''), 'examples', 'tutorial')


@unittest.skipUnless(os.path.isdir(tutorials), 'the examples are not next to this build')
class TestTutorials(unittest.TestCase):
    def script(self, name):
        with open(os.path.join(tutorials, name)) as f:
            return f.read()

    def testBouncingSphere(self):
        rc, out, err = runYade(['-n', '-x', os.path.join(tutorials, '01-bouncing-sphere.py')])
        self.assertEqual(rc, 0, err)
        # and it bounces: run it for a while after the script
        rc, out, err = runYade(['-n', '-x', '@script'], script=self.script('01-bouncing-sphere.py') + '''
O.dt = 50 * O.dt
zmin, t = 9, 0
while O.time < 1.0:
    O.run(200, True)
    zmin = min(zmin, O.bodies[1].state.pos[2])
print('ZMIN %.4f VZ %.4f LOADED %s' % (zmin, O.bodies[1].state.vel[2], O.lsTmp()))
''')
        self.assertEqual(rc, 0, err)
        zmin = float(out.split('ZMIN ')[1].split()[0])
        self.assertLess(zmin, 1.0)  # it reached the support (centres 1 apart when touching)
        self.assertGreater(zmin, .9)  # and did not pass through it

    def testGravityDeposition(self):
        rc, out, err = runYade(['-n', '-x', os.path.join(tutorials, '02-gravity-deposition.py')])
        self.assertEqual(rc, 0, err)
        rc, out, err = runYade(['-n', '-x', '@script'], script=self.script('02-gravity-deposition.py') + '''
O.run(); O.wait()
import os
print('UNB %.4f FILE %s ROWS %d KEYS %s' % (unbalancedForce(), os.path.exists('bbb.txt.bz2'), len(plot.data['i']), sorted(O.energy.keys())))
''', timeout=300)
        self.assertEqual(rc, 0, err)
        self.assertLess(float(out.split('UNB ')[1].split()[0]), .05)
        self.assertIn('FILE True', out)
        for k in ('gravWork', 'kinetic', 'nonviscDamp', 'elastPotential'):
            self.assertIn(k, out)

    def testPeriodicSimpleShear(self):
        # tutorial 04: the cell is compressed until the mean stress passes limitMeanStress (-5e5), then sheared
        # (velGrad[0,2]) until the distorsion trsf[0,2] exceeds 0.5, when checkDistorsion saves the data and pauses
        name = '04-periodic-simple-shear.py'
        rc, out, err = runYade(['-n', '-x', os.path.join(tutorials, name)])
        self.assertEqual(rc, 0, err)
        rc, out, err = runYade(['-n', '-x', '@script'], script=self.script(name) + """
O.run(); O.wait()
import os
d = plot.data
print('END exz %.4f vg %.4f file %s checker %s' % (O.cell.trsf[0, 2], O.cell.velGrad[0, 2], os.path.exists(O.tags['id'] + '.txt'), checker.command))
print('ROWS %d PLOTS %s' % (len(d['i']), sorted(plot.plots.keys())))
print('LAST tanPhi %.4f szz %.4g' % (d['tanPhi'][-1], d['szz'][-1]))
print('MAXEXZ %.4f' % max(d['exz']))
os.remove(O.tags['id'] + '.txt')
""", timeout=400)
        self.assertEqual(rc, 0, err)
        stresses = [float(l.split()[-1]) for l in out.splitlines() if l.startswith('mean stress')]
        self.assertTrue(stresses and stresses[-1] < -5e5, out)  # the compression reached the mean stress
        self.assertTrue(all(s >= -5e5 for s in stresses[:-1]), out)  # and shearing began then
        end = out.split('END ')[1].split()
        self.assertGreater(abs(float(end[1])), .5)  # the documented distorsion
        self.assertLess(abs(float(end[1])), .6)  # (checked every second of real time: not far beyond)
        self.assertAlmostEqual(float(end[3]), .1, delta=1e-12)  # sheared at the tutorial's rate
        self.assertIn('file True', out)  # plot.saveDataTxt's file
        self.assertIn('checker checkDistorsion()', out)
        self.assertIn("PLOTS ['exz', 'i', 'i ']", out)
        last = out.split('LAST ')[1].split()
        # friction angle .5 rad on the contacts: the macroscopic |sxz/szz| of a sheared dense packing, between 0.1
        # and 1 (tan .5 = 0.55); szz compressive
        self.assertGreater(abs(float(last[1])), .1)
        self.assertLess(abs(float(last[1])), 1.)
        self.assertLess(float(last[3]), 0)

    def testPeriodicTriaxial(self):
        # tutorial 06: a cloud of 500 three-sphere clumps in a periodic cell, compacted isotropically by
        # PeriTriaxController to sigmaIso = -1e5 in every direction (relStressTol 1e-3, unbalanced force below 0.1:
        # then compactionFinished), then compressed to 20 % along z at constant lateral stress until triaxFinished
        # prints 'Finished' and pauses
        name = '06-periodic-triaxial-test.py'
        rc, out, err = runYade(['-n', '-x', os.path.join(tutorials, name)])
        self.assertEqual(rc, 0, err)
        rc, out, err = runYade(['-n', '-x', '@script'], script=self.script(name) + """
_tutorialCompactionFinished = compactionFinished
def compactionFinished():
    s = triax.stress
    print('COMPACTED %.6g %.6g %.6g unb %.4g' % (s[0], s[1], s[2], unbalancedForce()))
    _tutorialCompactionFinished()
O.run(); O.wait()
s, e = triax.stress, triax.strain
print('END %.6g %.6g %.6g strain %.9f %.6g %.6g bodies %d clumps %d rows %d' % (s[0], s[1], s[2], e[2], e[0], e[1], len(O.bodies),
      sum(1 for b in O.bodies if b.isClump), len(plot.data['i'])))
""", timeout=600)
        self.assertEqual(rc, 0, err)
        self.assertIn('Finished', out)
        c = out.split('COMPACTED ')[1].split()
        for k in range(3):
            # sigmaIso on every axis within the controller's tolerance, max(absStressTol, relStressTol |goal|): the
            # default absStressTol of 1e3 Pa rules here (1e-3 |goal| = 100 Pa)
            self.assertLessEqual(abs(float(c[k]) + 1e5), 1e3, out)
        # (the unbalanced force at that moment is not checked: the controller runs before NewtonIntegrator, when a
        # clump's force entry does not hold its members' forces yet; doc/decisions.md, clumps)
        end = out.split('END ')[1].split()
        self.assertLess(abs(float(end[4]) + .2), 1e-9)  # the goal strain along z, reached
        for k in range(2):
            self.assertLess(abs(float(end[k]) / -1e5 - 1), .02, out)  # the lateral stress kept (2 %)
        self.assertLess(float(end[2]), -1.5e5)  # the axial stress above the lateral one (a granular packing's strength)
        self.assertEqual((int(end[8]), int(end[10])), (2000, 500))  # 500 clumps of 3 members
        self.assertGreater(int(end[12]), 10)  # plot data collected


originalStyle = os.path.join(getattr(config, 'sourceDir', ''), 'examples', 'original-style', 'gravity-deposition.py')


@unittest.skipUnless(os.path.isfile(originalStyle), 'the examples are not next to this build')
class TestOriginalStyleScript(unittest.TestCase):
    def testRunsUnchanged(self):
        # issue 15: no imports; math.pi, time.strftime, SpherePack(), Gl1_Sphere.stripes, the default engines with
        # newton.gravity set; the spheres settle in the box (the unbalanced force falls, contacts form)
        rc, out, err = runYade(['-n', '-x', originalStyle], timeout=300)
        self.assertEqual(rc, 0, out + err)
        n = int(out.split(' spheres, ')[0].split()[-1])
        self.assertGreater(n, 100)
        after = out.split('after ')[1]
        self.assertTrue(after.startswith('4000 steps'), after)
        self.assertLess(float(after.split('unbalanced force ')[1].split(',')[0]), .5)
        self.assertGreater(int(after.split(', ')[1].split()[0]), n)  # resting spheres touch the floor and each other
        self.assertNotIn('Traceback', err)
