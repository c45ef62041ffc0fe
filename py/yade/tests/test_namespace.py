"""The names a script finds defined (the specification's script-namespace.md, copied in _namespace_spec.py): in
`yade -x script.py`, at the prompt, and the old class names of yade.system."""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import textwrap
import unittest
import warnings

from yade.tests import yadeExecutable
from yade.tests._namespace_spec import TEXT as SPEC

# ---- the specification, parsed ----


def parseSpec(text):
    """(sections, modules, oldNames): sections: [(title, count, [names])]; modules: {name: module};
    oldNames: [(old, new)] from the table."""
    sections, modules, old = [], {}, []
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = re.match(r'^## (.*) \((\d+)\)$', line)
        if m:
            body = lines[i + 1]
            entries = re.findall(r'`([^`]*)`', body)
            names = []
            for e in entries:
                if ' = ' in e:
                    n, mod = e.split(' = ')
                    modules[n] = mod
                    names.append(n)
                else:
                    names.append(e)
            sections.append((m.group(1), int(m.group(2)), names))
        m = re.match(r'^\| `(\w+)` \| `(\w+)` \|$', line)
        if m:
            old.append((m.group(1), m.group(2)))
    return sections, modules, old


SECTIONS, MODULES, OLD_NAMES = parseSpec(SPEC)
ALL_NAMES = [n for _, _, names in SECTIONS for n in names]


def specPath():
    """The shared specification's copy of the list, if it is there (beside the clone in CI, or /work/shared)."""
    from yade import config
    cands = [os.path.join(os.path.dirname(config.sourceDir), 'shared', 'spec', 'script-namespace.md'),
             '/work/shared/spec/script-namespace.md']
    for p in cands:
        if os.path.exists(p):
            return p
    return None


def decisionsText():
    from yade import config
    p = os.path.join(config.sourceDir, 'doc', 'decisions.md')
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return f.read()


def decisionsRow(text, topicStart):
    """The backticked names of the row of doc/decisions.md whose topic starts with topicStart."""
    for line in text.splitlines():
        if line.startswith('| ' + topicStart):
            cells = line.split(' | ')
            return set(n for n in re.findall(r'`(\w+)`', ' | '.join(cells[2:])) if not n.endswith('Error'))
    return None


# ---- the namespace of a script run by `yade -x`, dumped as JSON ----

DUMP = r'''
import json, sys, types as _t
from yade import _namespace as _ns
_names = json.loads(sys.argv[1])
_g = globals()
_out = {}
for _n in _names:
    if _n not in _g:
        _out[_n] = None
        continue
    _v = _g[_n]
    _out[_n] = {'type': type(_v).__name__, 'notYet': _ns.isNotYet(_v),
                'module': getattr(_v, '__name__', None) if isinstance(_v, _t.ModuleType) or _n == 'standard_library' else None,
                'vmodule': getattr(_v, '__module__', None)}
print('DUMP' + json.dumps(_out))
'''


def runYade(args, script, stdin=None, timeout=120):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, 'script.py')
        with open(p, 'w') as f:
            f.write(textwrap.dedent(script))
        cmd = [yadeExecutable()] + [a if a != '@script' else p for a in args]
        env = dict(os.environ)
        env.pop('PYTHONPATH', None)
        r = subprocess.run(cmd, cwd=d, input=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                           env=env, universal_newlines=True)
        return r.returncode, r.stdout, r.stderr


_dumped = None


def scriptNamespace():
    global _dumped
    if _dumped is None:
        rc, out, err = runYade(['-n', '-x', '@script', json.dumps(ALL_NAMES)], DUMP)
        assert rc == 0, err
        line = [l for l in out.splitlines() if l.startswith('DUMP')][0]
        _dumped = json.loads(line[4:])
    return _dumped


class TestSpecList(unittest.TestCase):
    def testCopyIsTheSpecification(self):
        p = specPath()
        if p is None:
            self.skipTest('the shared specification (shared/spec/script-namespace.md) is not there; using the copy')
        with open(p) as f:
            self.assertEqual(f.read(), SPEC, 'yade/tests/_namespace_spec.py differs from %s: copy it again' % p)

    def testParsedAsManyAsTheHeadingsSay(self):
        self.assertGreater(len(SECTIONS), 20)
        for title, n, names in SECTIONS:
            self.assertEqual(len(names), n, title)
        self.assertEqual(len(OLD_NAMES), 52)
        self.assertEqual(len(MODULES), 21)


class TestScriptNamespace(unittest.TestCase):
    def testEveryNameIsDefined(self):
        ns = scriptNamespace()
        missing = [n for n in ALL_NAMES if ns[n] is None]
        self.assertEqual(missing, [], 'names of the original script namespace not defined in `yade -x`')

    def testNotYetNamesAreListedInDecisions(self):
        from yade import _namespace
        text = decisionsText()
        if text is None:
            self.skipTest('doc/decisions.md not found beside the build')
        row = decisionsRow(text, 'script namespace: names not yet there')
        self.assertIsNotNone(row, 'doc/decisions.md has no row "script namespace: names not yet there"')
        self.assertEqual(sorted(set(_namespace.NOT_YET) - row), [], 'in NOT_YET but not in doc/decisions.md')
        self.assertEqual(sorted(row - set(_namespace.NOT_YET)), [], 'in doc/decisions.md but not in NOT_YET')

    def testEveryStubIsNotYetAndNoRealOneIs(self):
        """A name is a stand-in exactly when it is listed as not yet there: a module that gets the function later
        makes this fail until the name leaves NOT_YET and doc/decisions.md."""
        from yade import _namespace
        ns = scriptNamespace()
        stubs = sorted(n for n in ALL_NAMES if ns[n] and ns[n]['notYet'])
        self.assertEqual([n for n in stubs if n not in _namespace.NOT_YET], [])
        nowReal = sorted(n for n in _namespace.NOT_YET if n in ns and ns[n] and not ns[n]['notYet'])
        self.assertEqual(nowReal, [], 'these are implemented now: remove them from yade._namespace.NOT_YET and doc/decisions.md')
        self.assertEqual([n for n in _namespace.NOT_YET if n not in ALL_NAMES], [], 'NOT_YET names not in the list')

    def testNotYetRaisesNamingTheFeature(self):
        from yade import _namespace
        ns = _namespace.fill({})
        for name, feature in _namespace.NOT_YET.items():
            with self.assertRaises(NotImplementedError, msg=name) as cm:
                ns[name](1, x=2)
            self.assertIn(name, str(cm.exception))
            self.assertIn(feature, str(cm.exception))
            self.assertIn('not available in this version', str(cm.exception))
        with self.assertRaisesRegex(NotImplementedError, 'GTS'):
            ns['gts'].read  # a module: reading from it names the missing feature too

    def testAModuleFunctionReplacesTheStandIn(self):
        """What another module gets later (yade._utils, yade.libVersions) is taken from it, not stubbed."""
        import types
        from yade import _namespace, _utils
        marker = lambda: 'real'  # noqa: E731
        had = sys.modules.get('yade.libVersions')
        name = [n for n in sorted(_namespace.NOT_YET) if _namespace.isNotYet(_namespace.fill({})[n])][0]
        try:
            setattr(_utils, name, marker)
            if had is None:
                lv = types.ModuleType('yade.libVersions')
                lv.printAllVersions = marker
                sys.modules['yade.libVersions'] = lv
            ns = _namespace.fill({})
            self.assertIs(ns[name], marker)
            if had is None:
                self.assertIs(ns['printAllVersions'], marker)
            self.assertTrue(all(_namespace.isNotYet(ns[n]) for n in _namespace.NOT_YET if n != name))
        finally:
            delattr(_utils, name)
            if had is None:
                del sys.modules['yade.libVersions']

    def testTypesAreTheSpecifications(self):
        ns = scriptNamespace()
        for title, n, names in SECTIONS:
            if title.startswith('from ') or title.startswith('modules') or title == 'Old class names':
                continue
            for name in names:
                if ns[name]['notYet']:
                    continue
                self.assertEqual(ns[name]['type'], title, name)

    def testModulesAreTheModules(self):
        ns = scriptNamespace()
        for name, mod in MODULES.items():
            if ns[name]['notYet']:
                continue
            self.assertEqual(ns[name]['module'], mod, name)

    def testFunctionsComeFromTheirModule(self):
        """`from yade.utils` etc.: the object is the module's own (when the module has it)."""
        import importlib
        ns = scriptNamespace()
        for title, n, names in SECTIONS:
            if not title.startswith('from ') or title in ('from builtins', 'from __main__', 'from past.builtins.misc'):
                continue
            modName = title[5:]
            try:
                mod = importlib.import_module(modName)
            except ImportError:
                continue
            for name in names:
                if hasattr(mod, name):
                    self.assertFalse(ns[name]['notYet'], '%s is in %s but the namespace has a stand-in' % (name, modName))

    def testValues(self):
        rc, out, err = runYade(['-n', '-x', '@script', 'one', '--two'], '''
            import math as _m
            assert (e, pi, tau) == (_m.e, _m.pi, _m.tau) and inf == _m.inf and nan != nan, 'constants'
            from yade import config as _c
            assert version == _c.version and prefix == _c.prefix and suffix == _c.suffix, 'version'
            assert gui is None
            assert features == _c.features and features is not _c.features
            assert args == sys.argv and args[1:] == ['one', '--two'], args
            assert opts.exitAfter and opts.nogui and opts.args == ['one', '--two'], opts
            assert par.prog == 'yade'
            assert prog == 'yade'
            assert os.path.isdir(os.path.join(libDir, 'py', 'yade')), libDir
            assert remote is yade and utils is yade.utils and pack is yade.pack and geom is yade.geom
            assert O is yade.O
            standard_library.install_aliases()
            assert v == sys.version_info
            assert vectorize is False
            assert list(arange(3)) == [0, 1, 2]
            assert sqrt(4) == 2 and floor(2.5) == 2
            assert SpherePack is yade.pack.SpherePack and inSphere is yade.pack.inSphere
            assert sphere is yade.utils.sphere
            print('VALUES OK')
        ''')
        self.assertEqual(rc, 0, err)
        self.assertIn('VALUES OK', out)

    def testDefaultEngines(self):
        rc, out, err = runYade(['-n', '-x', '@script'], '''
            d = defaultEngines
            assert [type(x).__name__ for x in d] == ['ForceResetter', 'InsertionSortCollider', 'InteractionLoop',
                                                    'GlobalStiffnessTimeStepper', 'NewtonIntegrator'], d
            assert [x.label for x in d] == ['', 'collider', 'interactionLoop', 'timeStepper', 'newton']
            assert [type(f).__name__ for f in d[1].boundDispatcher.functors] == ['Bo1_Sphere_Aabb', 'Bo1_Facet_Aabb', 'Bo1_Box_Aabb']
            il = d[2]
            assert [type(f).__name__ for f in il.geomDispatcher.functors] == ['Ig2_Sphere_Sphere_ScGeom', 'Ig2_Facet_Sphere_ScGeom', 'Ig2_Box_Sphere_ScGeom']
            assert [type(f).__name__ for f in il.physDispatcher.functors] == ['Ip2_FrictMat_FrictMat_FrictPhys']
            assert [type(f).__name__ for f in il.lawDispatcher.functors] == ['Law2_ScGeom_FrictPhys_CundallStrack']
            assert d[3].timeStepUpdateInterval == 10
            # the documented use: a scene runs with them
            O.engines = defaultEngines
            O.bodies.append([sphere((0, 0, 0), .5), sphere((0, 0, 0.99), .5)])
            O.dt = 1e-5
            O.run(3, True)
            assert len(O.interactions) == 1 and O.bodies[1].state.pos[2] > 0.99 and O.bodies[0].state.pos[2] < 0, 'the contact pushes them apart'
            assert newton is O.engines[-1] or newton == O.engines[-1]
            print('ENGINES OK')
        ''')
        self.assertEqual(rc, 0, err)
        self.assertIn('ENGINES OK', out)

    def testExecfile(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, 'inc.py')
            with open(p, 'w') as f:
                f.write('x = base * 2\r\ndef twice(a):\n    return 2 * a\ndef getBase():\n    return base\n')
            rc, out, err = runYade(['-n', '-x', '@script', p], '''
                base = 21
                execfile(sys.argv[1])
                assert x == 42 and twice(3) == 6
                assert getBase() == 21, "the file runs in the caller's globals"
                g = {'base': 1}
                execfile(sys.argv[1], g)
                assert g['x'] == 2 and x == 42
                def f():
                    execfile(sys.argv[1], {'base': 5})
                f()
                try:
                    execfile(sys.argv[1] + '.missing')
                except (IOError, OSError):
                    pass
                else:
                    raise AssertionError('a missing file must raise')
                print('EXECFILE OK')
            ''')
        self.assertEqual(rc, 0, err)
        self.assertIn('EXECFILE OK', out)

    def testPromptHasTheNamespace(self):
        rc, out, err = runYade(['-n'], '', stdin='print("P", type(execfile).__name__, defaultEngines[1].label, GranularMat.newName, type(hexaNet).__name__, pi)\n')
        self.assertEqual(rc, 0, err)
        self.assertIn('P function collider FrictMat NotYet %r' % math.pi, out)

    def testBatchJob(self):
        batch = os.path.join(os.path.dirname(yadeExecutable()), 'yade-batch')
        if not os.path.exists(batch):
            self.skipTest('no yade-batch next to %s' % yadeExecutable())
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, 'ns.table'), 'w') as f:
                f.write('x\n1\n')
            with open(os.path.join(d, 'ns.py'), 'w') as f:
                f.write(textwrap.dedent('''
                    readParamsFromTable(x=0)
                    from yade.params import table
                    assert table.x == 1
                    assert [e.label for e in defaultEngines][1:] == ['collider', 'interactionLoop', 'timeStepper', 'newton']
                    assert type(GranularMat()).__name__ == 'FrictMat' and callable(execfile) and opts.exitAfter
                    assert pi == math.pi and numpy and itertools and version
                    print('NS' + ' OK')
                '''))
            env = dict(os.environ)
            for k in ('PYTHONPATH', 'PARAM_TABLE', 'YADE_BATCH', 'YADE_BATCH_REPORT', 'OMP_NUM_THREADS'):
                env.pop(k, None)
            r = subprocess.run([batch, '--disable-http', 'ns.table', 'ns.py'], cwd=d, env=env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
            logs = [n for n in os.listdir(d) if n.endswith('.log')]
            text = ''.join(open(os.path.join(d, n)).read() for n in logs)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr + text)
        self.assertIn('NS OK', text)

    def testScriptRunAsFileArgument(self):
        rc, out, err = runYade(['-n', '@script'], 'print("S", type(defaultEngines).__name__, InteractionDispatchers.newName)\n', stdin='')
        self.assertEqual(rc, 0, err)
        self.assertIn('S list InteractionLoop', out)


class TestCloudBestFitOBB(unittest.TestCase):
    def testRotatedBox(self):
        import random
        from yade._packObb import cloudBestFitOBB
        from yade.minieigenHP import Quaternion, Vector3
        rnd = random.Random(7)
        q0 = Quaternion(Vector3(1, 2, 3).normalized(), .7)
        c0, h0 = Vector3(1, -2, 3), Vector3(3, 1, .5)
        local = [Vector3(sx * h0[0], sy * h0[1], sz * h0[2]) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        local += [Vector3(rnd.uniform(-1, 1) * h0[0], rnd.uniform(-1, 1) * h0[1], rnd.uniform(-1, 1) * h0[2]) for i in range(50)]
        pts = tuple(c0 + q0 * l for l in local)
        center, half, q = cloudBestFitOBB(pts)
        self.assertLess((center - c0).norm(), 1e-3)
        self.assertEqual(len(sorted(half)), 3)
        for a, b in zip(sorted(half), sorted(h0)):
            self.assertAlmostEqual(a, b, delta=1e-3 * b)
        for p in pts:  # every point inside
            l = q.conjugate() * (p - center)
            for i in range(3):
                self.assertLessEqual(abs(l[i]), half[i] + 1e-9)

    def testBadInput(self):
        from yade._packObb import cloudBestFitOBB
        with self.assertRaises(ValueError):
            cloudBestFitOBB(())
        with self.assertRaises(TypeError):
            cloudBestFitOBB(('a', 'b'))
        with self.assertRaises(TypeError):
            cloudBestFitOBB(5)
        c, h, q = cloudBestFitOBB(((1, 2, 3),))
        self.assertEqual((tuple(c), tuple(h)), ((1, 2, 3), (0, 0, 0)))


class TestOldClassNames(unittest.TestCase):
    def testTableIsTheSpecifications(self):
        from yade import system
        spec = dict(OLD_NAMES)
        self.assertEqual(sorted(spec), sorted(system._deprecated))
        for old, new in spec.items():
            if old == 'SimpleElasticRelationshipsWater':  # the specification's typo (doc/decisions.md)
                self.assertEqual(new, 'Ip2_Frictmat_FrictMat_CapillaryLawPhys')
                self.assertEqual(system._deprecated[old], 'Ip2_FrictMat_FrictMat_CapillaryLawPhys')
            else:
                self.assertEqual(system._deprecated[old], new, old)

    def testInTheScriptNamespace(self):
        ns = scriptNamespace()
        for old, new in OLD_NAMES:
            self.assertEqual(ns[old]['type'], 'DeprecatedClassName', old)

    def testEachBuildsItsCurrentClassWithAWarning(self):
        from yade import system, wrapper
        built, missing = [], []
        for old, _ in OLD_NAMES:
            current = system.currentName(old)
            self.assertNotIn(current, system._deprecated)
            cls = getattr(wrapper, current, None)
            if cls is None:
                missing.append(old)
                with warnings.catch_warnings(record=True) as w:
                    warnings.simplefilter('always')
                    with self.assertRaisesRegex(NotImplementedError, current):
                        getattr(system, old)()
                continue
            try:
                cls()
                abstract = False
            except TypeError:
                abstract = True
            with warnings.catch_warnings(record=True) as w:
                warnings.simplefilter('always')
                if abstract:
                    with self.assertRaisesRegex(TypeError, 'abstract'):
                        getattr(system, old)()
                else:
                    obj = getattr(system, old)()
                    self.assertIs(type(obj), cls, old)
                    self.assertTrue(isinstance(obj, getattr(system, old)))
            dep = [x for x in w if issubclass(x.category, DeprecationWarning)]
            self.assertEqual(len(dep), 1, old)
            self.assertIn(old, str(dep[0].message))
            self.assertIn(current, str(dep[0].message))
            built.append(old)
        self.assertIn('InteractionDispatchers', built)
        self.assertIn('SimpleElasticRelationships', built)  # a rename of a rename
        text = decisionsText()
        if text is not None:
            row = decisionsRow(text, 'old class names whose current class is not yet there')
            self.assertIsNotNone(row)
            self.assertEqual(sorted(missing), sorted(row), 'doc/decisions.md: old names whose current class is not there')

    def testArgumentsPassThrough(self):
        from yade import system
        with warnings.catch_warnings():
            warnings.simplefilter('ignore')
            m = system.GranularMat(density=1234, frictionAngle=.3)
            self.assertEqual((m.density, m.frictionAngle), (1234, .3))
            il = system.InteractionDispatchers([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                               [Law2_ScGeom_FrictPhys_CundallStrack()], label='il')
            self.assertEqual(il.label, 'il')
            self.assertEqual(len(il.geomDispatcher.functors), 1)
            with self.assertRaises(AttributeError):
                system.GranularMat(noSuchAttribute=1)

    def testWarningShownInAScript(self):
        rc, out, err = runYade(['-n', '-x', '@script'], 'm = GranularMat()\nprint("T", type(m).__name__)\n')
        self.assertEqual(rc, 0, err)
        self.assertIn('T FrictMat', out)
        self.assertIn("DeprecationWarning: Class `GranularMat' was renamed to (or replaced by) `FrictMat', update your code!", err)

    def testUpdateScripts(self):
        """yade --update: old names replaced (whole words) by their current names, the old file kept with ~."""
        with tempfile.TemporaryDirectory() as d:
            a, b, c = (os.path.join(d, n) for n in ('a.py', 'b.py', 'c.py'))
            src = 'O.engines=[InteractionDispatchers([],[SimpleElasticRelationships()],[])]\nm=GranularMat()  # GranularMaterial, myGranularMat\n'
            with open(a, 'w') as f:
                f.write(src)
            with open(b, 'w') as f:
                f.write('print(1)\n')
            r = subprocess.run([yadeExecutable(), '--update', a, b, c], cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
            with open(a) as f:
                self.assertEqual(f.read(), 'O.engines=[InteractionLoop([],[Ip2_FrictMat_FrictMat_FrictPhys()],[])]\n'
                                           'm=FrictMat()  # GranularMaterial, myGranularMat\n')
            with open(a + '~') as f:
                self.assertEqual(f.read(), src)
            self.assertFalse(os.path.exists(b + '~'))
            self.assertIn('Updated %s (3 replacements' % a, r.stdout)
            self.assertIn('cannot read %s' % c, r.stdout)
            self.assertEqual(r.returncode, 1)  # (c.py is missing)
            r = subprocess.run([yadeExecutable(), '--update', b], cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn('Running', r.stderr)


if __name__ == '__main__':
    unittest.main()
