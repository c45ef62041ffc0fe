"""The `yade` command: options, script execution, the interactive prompt and the test suite."""
import argparse
import os
import sys
import traceback

_SCENE_EXTENSIONS = ('.xml', '.xml.bz2', '.xml.gz', '.yade', '.yade.gz', '.yade.bz2', '.bin', '.bin.gz', '.bin.bz2')
_NOT_YET = {
    'performance': 'the productivity test (--performance)',
    'stdperformance': 'the standard benchmark (--stdperformance)',
    'quickperformance': 'the quick benchmark (--quickperformance)',
}


def _parser():
    from yade import config
    p = argparse.ArgumentParser(
        prog='yade',
        usage='%(prog)s [options] [ simulation.xml[.bz2] | script.py [script options]]',
        description='Yade: open-source platform for dynamic compuations. It uses python as scripting language; '
                    'the simulation runs in a background thread while the prompt stays usable.',
        epilog='Documentation: the Yade documentation; this is the C++ reimplementation, version %s.' % config.version)
    p.add_argument('-v', '--version', action='store_true', help='Print version and exit.')
    p.add_argument('-j', '--threads', type=int, default=None, metavar='THREADS',
                   help='Number of OpenMP threads to run; defaults to 1. Equivalent to setting OMP_NUM_THREADS environment variable.')
    p.add_argument('--cores', default=None, metavar='CORES',
                   help='Set number of OpenMP threads (as --threads) and in addition set affinity of threads to the cores given (comma-separated list).')
    p.add_argument('--update', nargs='+', default=None, metavar='FILE',
                   help='Update deprecated class names in given script(s) using text search & replace.')
    p.add_argument('--nice', type=int, default=None, metavar='NICE', help='Increase nice level (i.e. decrease priority) by given number.')
    p.add_argument('-x', dest='exitAfter', action='store_true', help='Exit when the script finishes')
    p.add_argument('-f', dest='logLevel', type=int, default=3, metavar='N',
                   help='Set logger verbosity, default is -f3 (yade.log.WARN) for all classes')
    p.add_argument('-n', dest='nogui', action='store_true', help='Run without graphical interface (equivalent to unsetting the DISPLAY environment variable)')
    p.add_argument('--test', action='store_true', help='Run regression test suite and exit; the exists status is 0 if all tests pass, 1 if a test fails and 2 for an unspecified exception.')
    p.add_argument('--check', action='store_true', help='Run a series of user-defined check tests as described in scripts/checks-and-tests/checks/README and http://yade-dem.org/doc/prog.html#regression-tests')
    p.add_argument('--checkall', action='store_true', help='Run all user-defined check tests, also those over 30 s (the --check scripts and those under checks/long/; doc/checks.md).')
    p.add_argument('--performance', action='store_true', help='Starts a test to measure the productivity.')
    p.add_argument('--stdperformance', action='store_true', help='Starts a standarded test to measure the productivity, which will keep retrying to run the benchmark until standard deviation of the performance is below 1%%. A common type of simulation is done: the spheres fall down in a box and are given enough time to settle in there. Note: better to use this with argument -j THREADS (explained above).')
    p.add_argument('--quickperformance', action='store_true', help='Starts a quick test to measure the productivity. Same as above, but only two short runs are performed, without the attempts to find the computer performance with small error.')
    p.add_argument('--no-gdb', dest='noGdb', action='store_true', help='Do not show backtrace when yade crashes (only effective with --debug).')
    p.add_argument('script', nargs='?', default=None, help='Script to run (or saved simulation to load).')
    p.add_argument('args', nargs=argparse.REMAINDER, help='Options passed to the script (in sys.argv).')
    return p


def _setThreads(opts):
    import _yade  # noqa: F401
    from yade import wrapper
    n = 1
    if opts.cores is not None:
        try:
            cores = [int(c) for c in opts.cores.split(',') if c.strip() != '']
        except ValueError:
            raise SystemExit('yade: --cores takes a comma-separated list of core numbers, not %r' % opts.cores)
        if not cores:
            raise SystemExit('yade: --cores needs at least one core number')
        if opts.threads is not None:
            print('yade: --threads is ignored, since --cores was given', file=sys.stderr)
        try:
            os.sched_setaffinity(0, cores)
        except OSError as e:
            raise SystemExit('yade: cannot pin to cores %s: %s' % (opts.cores, e))
        n = len(cores)
    elif opts.threads is not None:
        if opts.threads < 1:
            raise SystemExit('yade: -j/--threads must be at least 1')
        n = opts.threads
    elif 'OMP_NUM_THREADS' in os.environ:
        try:
            n = max(1, int(os.environ['OMP_NUM_THREADS']))
        except ValueError:
            n = 1
    os.environ['OMP_NUM_THREADS'] = str(n)
    wrapper._setNumThreads(n)


def startupNamespace(opts=None, parser=None, args=None, prog='yade'):
    """The globals a script and the prompt see (the original's list, yade._namespace): O, every class, the old class
    names, the functions of utils and pack, math, modules, constants, opts/args."""
    from yade import _namespace
    # the script, the prompt and PyRunner commands share __main__'s namespace
    ns = sys.modules['__main__'].__dict__
    return _namespace.fill(ns, opts=opts, parser=parser, args=args, prog=prog)


def runScript(path, ns):
    with open(path, 'rb') as f:
        src = f.read()
    ns['__file__'] = path
    code = compile(src, path, 'exec')
    exec(code, ns)


def _prompt(ns):
    from yade import config
    print('Welcome to Yade %s' % config.version)
    interactive = sys.stdin is not None and sys.stdin.isatty()
    try:
        if not interactive:
            raise ImportError('stdin is not a terminal')
        from IPython.terminal.embed import InteractiveShellEmbed
        from IPython.terminal.prompts import Prompts, Token

        class YadePrompts(Prompts):
            def in_prompt_tokens(self):
                return [(Token.Prompt, 'Yade ['), (Token.PromptNum, str(self.shell.execution_count)), (Token.Prompt, ']: ')]

            def out_prompt_tokens(self):
                return [(Token.OutPrompt, '  -> ['), (Token.OutPromptNum, str(self.shell.execution_count)), (Token.OutPrompt, ']: ')]

        shell = InteractiveShellEmbed(banner1='', exit_msg='', user_ns=ns)
        shell.prompts = YadePrompts(shell)
        shell.confirm_exit = True
        if 'matplotlib.pyplot' in sys.modules:
            try:  # keep live plots (yade.plot) updating while the prompt waits for input
                shell.enable_matplotlib()
            except Exception:
                pass
        shell()
    except ImportError:
        import code
        ns.setdefault('quit', sys.exit)
        ns.setdefault('exit', sys.exit)
        try:
            code.interact(banner='', local=ns, exitmsg='')
        except SystemExit:
            pass


def _runTests():
    import yade.tests
    return yade.tests.runAll()


def main(argv):
    parser = _parser()
    opts = parser.parse_args(argv[1:])
    from yade import config
    if opts.version:
        print('Yade version: %s' % config.version)
        return 0
    if opts.update is not None:
        from yade import system
        return system.updateScripts(opts.update)
    for k, what in _NOT_YET.items():
        if getattr(opts, k):
            print('yade: %s is not available in this version yet.' % what, file=sys.stderr)
            return 2
    if opts.nice is not None:
        os.nice(opts.nice)
    if opts.nogui:
        os.environ.pop('DISPLAY', None)
    _setThreads(opts)
    import yade
    yade.logLevel = opts.logLevel
    if os.environ.get('YADE_BATCH_REPORT') and not opts.test:
        _startBatchReporter()
    if opts.test:
        return _runTests()
    if opts.check or opts.checkall:
        from yade import checks
        return checks.runAll(everything=opts.checkall)
    sys.argv = ([opts.script] + opts.args) if opts.script else ['']
    ns = startupNamespace(opts=opts, parser=parser, args=sys.argv, prog=os.path.basename(argv[0]) if argv else 'yade')
    status = 0
    if opts.script:
        if not os.path.exists(opts.script):
            print('yade: no such script: %s' % opts.script, file=sys.stderr)
            return 2
        try:
            if opts.script.endswith(_SCENE_EXTENSIONS):
                print('Loading ' + opts.script, file=sys.stderr)
                import yade
                yade.O.load(opts.script)
            else:
                print('Running script ' + opts.script, file=sys.stderr)
                runScript(opts.script, ns)
        except SystemExit as e:
            return e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except BaseException:
            traceback.print_exc()
            status = 1
            if opts.exitAfter:
                return status
    if opts.exitAfter:
        return status or _loopFailed()
    _prompt(ns)
    print('Yade: normal exit.')
    return status


def _loopFailed():
    """1 if the simulation loop stopped on an exception that no O.wait() re-raised (it was printed when it happened):
    `yade -x script.py` that started a run in the background and ended then fails, as a batch job shows."""
    from yade import wrapper
    return 1 if wrapper._uncollectedLoopError() else 0


def _startBatchReporter():
    """A job of yade-batch reports its progress and final data to the batch (see yade.batch); never fatal."""
    try:
        from yade import batch
        batch._startReporter()
    except Exception:
        pass


def _finish():
    """Called by the executable before the interpreter goes away: stop a simulation still running."""
    try:
        import yade
        if yade.O.running:
            yade.O.pause()
    except Exception:
        pass
    if 'yade.batch' in sys.modules:
        try:
            sys.modules['yade.batch']._finalReport()
        except Exception:
            pass
    for f in (sys.stdout, sys.stderr):
        try:
            f.flush()
        except Exception:
            pass
