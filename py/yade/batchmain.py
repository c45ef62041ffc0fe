"""``yade-batch``: run one simulation script over the parameter sets of a table, a few jobs at a time.

The command is a small launcher (batch/yade-batch.in) that calls :func:`main`. This module uses the standard
library only and runs in a plain Python interpreter; the jobs are ``yade`` processes. See doc/batch.md.
"""
import argparse
import json
import os
import random
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from yade import tables
from yade import batchdb
from yade.batchdb import ResultsDB
from yade import batchweb

HTTP_IDLE = 30.  # --http-wait: serve until no request came for this long


class BatchError(Exception):
    pass


class Interrupted(Exception):
    pass


def _isoNow(t=None):
    import datetime
    return datetime.datetime.fromtimestamp(time.time() if t is None else t).astimezone().isoformat(timespec='seconds')


def availableCores():
    """The documented default of -j: the cores of this machine (the ones this process may use), capped by
    OMP_NUM_THREADS when it is set."""
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        n = os.cpu_count() or 1
    omp = os.environ.get('OMP_NUM_THREADS')
    if omp:
        try:
            n = min(n, max(1, int(omp)))
        except ValueError:
            pass
    return max(1, n)


def parseLines(spec):
    """'2,3-5,8' -> [2, 3, 4, 5, 8]."""
    out = []
    for part in spec.split(','):
        part = part.strip()
        if not part:
            continue
        m = re.match(r'^(\d+)(?:-(\d+))?$', part)
        if not m:
            raise BatchError("--lines: %r is not a line number or a range like 3-5" % part)
        a = int(m.group(1))
        b = int(m.group(2)) if m.group(2) else a
        if b < a:
            raise BatchError('--lines: the range %s runs backwards' % part)
        out.extend(range(a, b + 1))
    return out


def _safeName(s):
    s = re.sub(r'[/\\\s\'"`$*?<>|:;&]+', '_', s)
    return s or '_'


def logName(pattern, script, line, description, rep=None, nReps=1):
    stem = os.path.basename(script)
    if stem.endswith('.py'):
        stem = stem[:-3]
    d = _safeName(description)
    name = pattern.replace('$', stem).replace('%', str(line if line is not None else 0)).replace('@', d)
    if len(os.path.basename(name)) > 230:
        name = name.replace(d, d[:200] + '_%s' % line)
    if nReps > 1:
        name = name[:-4] + '.%d.log' % rep if name.endswith('.log') else name + '.%d' % rep
    return name


class Job(object):
    def __init__(self, num, **kw):
        self.num = num
        self.line = kw['line']
        self.rep = kw.get('rep', 0)
        self.description = kw['description']
        self.params = kw['params']          # {name: raw}
        self.env = kw['env']                # {NAME: value} of !NAME columns
        self.threads = kw['threads']
        self.script = kw['script']
        self.executable = kw['executable']
        self.log = kw['log']
        self.paramTable = kw['paramTable']  # 'file:line' or ''
        self.nice = kw['nice']
        self.cores = None
        self.status = 'pending'
        self.proc = None
        self.startedAt = self.finishedAt = None
        self.duration = None
        self.exitStatus = None
        self.interrupted = False
        self.dbId = None
        self.report = None                  # path prefix of the job's reports
        self.finalPlot = None               # the plot snapshot kept for the page once the job has ended
        self.finalProgress = None
        self.reason = None                  # why it failed or was cancelled (jobs.reason)
        self.gnuplot = None
        self.stopAsked = False

    def label(self):
        return '#%d (%s%s)' % (self.num, self.description, '/%d' % self.threads if self.threads != 1 else '')

    def argv(self, affinity=False):
        a = [self.executable]
        if affinity and self.cores:
            a.append('--cores=' + ','.join(str(c) for c in self.cores))
        else:
            a.append('--threads=%d' % self.threads)
        a += ['--nice=%d' % self.nice, '-x', self.script]
        return a

    def commandLine(self, affinity=False):
        env = ' '.join('%s=%s' % (k, shlex.quote(v)) for k, v in self.env.items())
        return 'PARAM_TABLE=%s DISPLAY= %s %s > %s 2>&1' % (self.paramTable, env, ' '.join(shlex.quote(x) for x in self.argv(affinity)),
                                                           shlex.quote(self.log))

    @property
    def command(self):
        return self._command

    def envFor(self, base):
        e = dict(base)
        e.pop('WAYLAND_DISPLAY', None)
        e['DISPLAY'] = ''
        e['PARAM_TABLE'] = self.paramTable
        e['YADE_BATCH'] = self.paramTable
        e['OMP_NUM_THREADS'] = str(self.threads)
        e['PYTHONUNBUFFERED'] = '1'  # the log (and the status page's view of it) follows the job as it runs
        e.update(self.env)
        return e


class Batch(object):
    """The state of one batch run, shared (read-only) with the status page."""

    def __init__(self, opts, selfDir):
        self.opts = opts
        self.selfDir = selfDir
        self.jobs = []
        self.startedAt = time.time()
        self.finishedAt = None
        self.lastRequest = 0.
        self.tableFile = None
        self.scriptFile = None
        self.dbPath = None
        self.batchId = None
        self.db = None
        self.title = ''
        self.refresh = opts.refresh
        self._progressCache = {}
        self.freeCores = []
        self.reportDir = None

    # -------------------------------------------------------------------------------------------- reading reports
    def progressOf(self, j):
        if j.status != 'running':
            return j.finalProgress
        if not j.report:
            return None
        now = time.time()
        c = self._progressCache.get(j.num)
        if c and now - c[0] < .5:
            return c[1]
        p = _readJSON(j.report + '.progress.json')
        self._progressCache[j.num] = (now, p)
        return p

    def plotOf(self, j):
        if j.status != 'running':
            return j.finalPlot
        return _readJSON(j.report + '.plot.json') if j.report else None

    def logTail(self, j, n):
        try:
            with open(j.log, 'rb') as f:
                try:
                    f.seek(-20000, 2)
                except OSError:
                    f.seek(0)
                lines = f.read().decode('utf-8', 'replace').split('\n')
            return '\n'.join(lines[-n:])
        except OSError:
            return '(no log yet)'

    def statusDict(self):
        now = time.time()
        jobs = []
        for j in list(self.jobs):
            p = self.progressOf(j)
            eta, etaText = batchweb.finishEstimate(p, now) if j.status == 'running' else (None, None)
            jobs.append({'num': j.num, 'line': j.line, 'description': j.description, 'status': j.status,
                         'threads': j.threads, 'command': j.command, 'log': j.log, 'exitStatus': j.exitStatus,
                         'reason': j.reason, 'elapsed': (now - j.startedAt) if j.status == 'running' else j.duration,
                         'progress': p, 'info': batchweb.jobInfo(j.status, p, j.reason, j.exitStatus)[0],
                         'finishEstimate': eta, 'finishText': etaText, 'hasPlot': batchweb.hasPlot(self.plotOf(j)),
                         'params': j.params})
        used = sum(j.threads for j in self.jobs if j.status == 'running')
        return {'pid': os.getpid(), 'started': self.startedAt, 'finished': self.finishedAt, 'slots': self.opts.jobs,
                'used': used, 'free': max(0, self.opts.jobs - used), 'database': self.dbPath, 'batch': self.batchId,
                'jobs': jobs}

    @property
    def slots(self):
        return self.opts.jobs

    def requestStop(self, j):
        """Stop one running job (from the status page)."""
        if j.status == 'running' and j.proc is not None:
            j.stopAsked = True
            _touch(j.report + '.stop')


def _readJSON(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _touch(path):
    try:
        with open(path, 'w'):
            pass
    except OSError:
        pass


def _parser():
    p = argparse.ArgumentParser(
        prog='yade-batch',
        usage='%(prog)s [options] [ TABLE [SIMULATION.py] | SIMULATION.py[/nCores] [...] ]',
        description='Run one simulation script for every parameter set (line) of a parameter table, several jobs at a '
                    'time; the results go to an SQLite database and the progress is shown on a web page. '
                    'The script reads its parameters with readParamsFromTable(); each job gets PARAM_TABLE=table:line.',
        epilog='See doc/batch.md for the table format, the database schema and the status page.')
    p.add_argument('-j', '--jobs', type=int, default=None, metavar='NUM',
                   help='Maximum number of cores (slots) used at once; default: the cores of this machine (%d), capped '
                        'by OMP_NUM_THREADS when set.' % availableCores())
    p.add_argument('-v', '--version', action='store_true', help='Print version and exit.')
    p.add_argument('--job-threads', type=int, default=1, metavar='NUM', dest='jobThreads',
                   help='Default number of threads (cores) of each job; a table column !OMP_NUM_THREADS (or !THREADS) '
                        'sets it per job. Default: 1.')
    p.add_argument('--log', default='$.@.log', metavar='FORMAT',
                   help="Name of the jobs' log files: $ is replaced by the script's name (without .py), %% by the table "
                        "line number and @ by the job description. Default: $.@.log.")
    p.add_argument('--global-log', default=None, metavar='FILE', dest='globalLog',
                   help="Write yade-batch's own output to FILE instead of the terminal.")
    p.add_argument('-l', '--lines', default=None, metavar='LIST',
                   help='Lines of the table to use, e.g. 2,3-5,8,11-13; default: all of them.')
    p.add_argument('--nice', type=int, default=10, metavar='NICE', help='Nice value of the jobs. Default: 10.')
    p.add_argument('--cpu-affinity', action='store_true', dest='affinity',
                   help='Pin each job to its own cores (--cores= instead of --threads=).')
    p.add_argument('--executable', default=None, metavar='FILE',
                   help='The yade to run the jobs with (a table column !EXEC sets it per job). Default: the yade '
                        'next to this yade-batch.')
    p.add_argument('--gnuplot', default=None, metavar='FILE',
                   help='Merge the gnuplot files of the jobs (named by a line "gnuplot FILE" in their logs) into FILE.')
    p.add_argument('--dry-run', action='store_true', dest='dryRun',
                   help='Only show what would be run (and merge gnuplot files from existing logs with --gnuplot).')
    p.add_argument('--http-wait', action='store_true', dest='httpWait',
                   help='When the jobs have finished, keep serving the status page while it is being requested '
                        '(until no request came for %d s).' % HTTP_IDLE)
    p.add_argument('--disable-http', action='store_true', dest='disableHttp', help='Do not serve the status page.')
    p.add_argument('--refresh', type=float, default=5, metavar='TIME',
                   help='Refresh interval of the status page, in seconds. Default: 5.')
    p.add_argument('--plot-update', type=float, default=5, metavar='TIME', dest='plotUpdate',
                   help='How often (seconds) a running job sends its plot data for the status page. Default: 5.')
    p.add_argument('--timing', type=int, default=0, metavar='COUNT',
                   help='Run each job COUNT times and print a table of the durations (a column !COUNT sets it per line).')
    p.add_argument('--timing-output', default=None, metavar='FILE', dest='timingOutput',
                   help='Write the --timing table to FILE instead of the standard output.')
    p.add_argument('--randomize', action='store_true', help='Run the jobs in random order.')
    p.add_argument('--db', default='$.batch.sqlite', metavar='FILE',
                   help='SQLite results database the batch appends to ($ is replaced by the script name without .py). '
                        'Default: $.batch.sqlite.')
    p.add_argument('args', nargs='*', metavar='TABLE SIMULATION.py', help=argparse.SUPPRESS)
    return p


class _Out(object):
    """yade-batch's console (or --global-log) output, flushed at every line."""

    def __init__(self, stream):
        self.s = stream

    def __call__(self, *a):
        if self.s is None:
            return
        try:
            self.s.write(' '.join(str(x) for x in a) + '\n')
            self.s.flush()
        except (OSError, ValueError):  # the terminal or pipe went away: the batch carries on silently
            self.s = None


def _buildJobs(opts, selfDir, out, warn):
    exe = opts.executable or os.path.join(selfDir, 'yade')
    files = list(opts.args)
    jobs = []
    tableFile = scriptFile = None
    nReps = max(1, opts.timing)
    spec = []  # (line, description, params, env, threads, script, exe, paramTable, count)
    if files and not files[0].endswith('.py') and not re.search(r'\.py/\d+$', files[0]):
        tableFile = files[0]
        if len(files) > 2:
            raise BatchError('give one table and one script (got %s)' % ' '.join(files))
        scriptFile = files[1] if len(files) == 2 else None
        reader = tables.TableParamReader(tableFile)
        avail = reader.lines()
        use = avail
        if opts.lines:
            wanted = parseLines(opts.lines)
            for l in wanted:
                if l not in reader.values:
                    warn('WARN: Skipping line %d, which is not a parameter set of %s (those are on lines %s).'
                         % (l, tableFile, ', '.join(map(str, avail))))
            use = [l for l in avail if l in set(wanted)]
        for l in use:
            env = reader.environment(l)
            threads = opts.jobThreads
            for k in ('OMP_NUM_THREADS', 'THREADS'):
                if k in env:
                    try:
                        threads = int(env[k])
                    except ValueError:
                        raise reader.error(l, '!' + k, 'the number of threads must be an integer, not %r' % env[k])
            jobEnv = {k: v for k, v in env.items() if '!' + k not in tables.BATCH_COLUMNS or k == 'OMP_NUM_THREADS'}
            jobEnv.pop('OMP_NUM_THREADS', None)  # set from threads
            script = env.get('SCRIPT', scriptFile)
            if not script:
                raise BatchError('no simulation script: give one after the table, or a !SCRIPT column')
            count = nReps
            if 'COUNT' in env:
                try:
                    count = int(env['COUNT'])
                except ValueError:
                    raise reader.error(l, '!COUNT', 'the count must be an integer, not %r' % env['COUNT'])
            params = {n: raw for n, raw, _ in reader.parameters(l)}
            spec.append((l, reader.descriptions[l], params, jobEnv, threads, script, env.get('EXEC', exe),
                         '%s:%d' % (tableFile, l), count))
        info = {'table': tableFile, 'available': avail, 'use': [(l, reader.descriptions[l]) for l in use]}
    else:
        if not files:
            raise BatchError('nothing to run: give a parameter table and a script (yade-batch -h for help)')
        for f in files:
            m = re.match(r'^(.*\.py)/(\d+)$', f)
            script, threads = (m.group(1), int(m.group(2))) if m else (f, opts.jobThreads)
            stem = os.path.basename(script)[:-3] if script.endswith('.py') else os.path.basename(script)
            spec.append((None, 'default' if len(files) == 1 else stem, {}, {}, threads, script, exe, '', nReps))
        scriptFile = spec[0][5]
        info = {'table': None}
    for (l, desc, params, env, threads, script, jexe, pt, count) in spec:
        if threads < 1:
            raise BatchError('line %s: a job needs at least one thread' % l)
        if threads > opts.jobs:
            warn('WARN: job on line %s asks for %d cores, but only %d are available; it gets %d.' % (l, threads, opts.jobs, opts.jobs))
            threads = opts.jobs
        for rep in range(count):
            j = Job(len(jobs), line=l, rep=rep, description=desc, params=params, env=env, threads=threads, script=script,
                    executable=jexe, log=logName(opts.log, script, l, desc, rep, count), paramTable=pt, nice=opts.nice)
            jobs.append(j)
    for j in jobs:
        j._command = j.commandLine()
    if opts.randomize:
        random.shuffle(jobs)
        for i, j in enumerate(jobs):
            j.num = i
            j._command = j.commandLine()
    return jobs, tableFile, scriptFile, info


# ---------------------------------------------------------------------------------------------------------------------
# gnuplot merging
# ---------------------------------------------------------------------------------------------------------------------
_GNUPLOT_LINE = re.compile(r'^gnuplot\s+(\S.*?)\s*$')


def gnuplotFromLog(log):
    """The file named by the last 'gnuplot FILE' line of a log, or None."""
    found = None
    try:
        with open(log, 'r', errors='replace') as f:
            for line in f:
                m = _GNUPLOT_LINE.match(line)
                if m:
                    found = m.group(1)
    except OSError:
        return None
    return found


def _splitTopLevel(s):
    """Split at commas outside quotes and parentheses."""
    out, cur, depth, q = [], '', 0, None
    for c in s:
        if q:
            cur += c
            if c == q:
                q = None
            continue
        if c in '"\'':
            q = c
        elif c in '([{':
            depth += 1
        elif c in ')]}':
            depth -= 1
        elif c == ',' and depth == 0:
            out.append(cur)
            cur = ''
            continue
        cur += c
    if cur.strip():
        out.append(cur)
    return [x.strip() for x in out]


def _firstPlot(path):
    """(preamble lines, [plot items]) of the first 'plot' command of a gnuplot file."""
    with open(path) as f:
        lines = f.read().split('\n')
    pre, i = [], 0
    while i < len(lines) and not re.match(r'^\s*plot\s', lines[i]):
        pre.append(lines[i])
        i += 1
    if i == len(lines):
        return pre, []
    cmd = ''
    while i < len(lines):
        l = lines[i].rstrip()
        if l.endswith('\\'):
            cmd += l[:-1] + ' '
            i += 1
            continue
        cmd += l
        break
    cmd = re.sub(r'^\s*plot\s+', '', cmd)
    return pre, _splitTopLevel(cmd)


def _prefixTitle(item, prefix):
    m = re.search(r"\btitle\s+(['\"])(.*?)\1", item)
    if m:
        return item[:m.start()] + 'title %s%s: %s%s' % (m.group(1), prefix, m.group(2), m.group(1)) + item[m.end():]
    return item + " title '%s'" % prefix.replace("'", '')


def mergeGnuplot(sources, target):
    """sources: [(label, gnuplotFile)]; writes target with the first file's preamble and all the first plots, titles
    prefixed by the job label; returns the number of merged files."""
    pre, items, n = None, [], 0
    tdir = os.path.dirname(os.path.abspath(target))
    for label, path in sources:
        try:
            p, its = _firstPlot(path)
        except OSError:
            continue
        if not its:
            continue
        n += 1
        if pre is None:
            pre = [l for l in p if not l.startswith('set output')]
        # data files are named relative to the job's directory: make them relative to the merged file
        sdir = os.path.dirname(os.path.abspath(path))
        if sdir != tdir:
            rel = os.path.relpath(sdir, tdir)
            its = [re.sub(r'("< ?bzcat )([^"/][^"]*")', lambda m: m.group(1) + rel + '/' + m.group(2), it) for it in its]
        items += [_prefixTitle(it, label) for it in its]
    if not n:
        return 0
    with open(target, 'w') as f:
        f.write('\n'.join(pre).rstrip('\n') + '\n')
        f.write('# merged by yade-batch from %d files\n' % n)
        f.write('plot ' + ',\\\n\t'.join(items) + '\n')
    return n


# ---------------------------------------------------------------------------------------------------------------------
# running
# ---------------------------------------------------------------------------------------------------------------------
def _trailer(j, started, finished):
    return ('\n=================== JOB SUMMARY ================\n'
            'id      : %s\nstatus  : %s (%s)\n%sduration: %s\ncommand : %s\nstarted : %s\nfinished: %s\n'
            % (j.description, j.exitStatus, 'OK' if j.status == 'done' else ('INTERRUPTED' if j.interrupted else 'FAILED'),
               'reason  : %s\n' % j.reason if j.reason else '', batchweb.hms(j.duration), j.command,
               time.asctime(time.localtime(started)), time.asctime(time.localtime(finished))))


_exitText = batchweb.exitText


def exceptionFromLog(log, maxChars=300):
    """The exception line ('RuntimeError: this job fails on purpose') of the last Python traceback in a log, or
    None. Reads the last 64 kB."""
    try:
        with open(log, 'rb') as f:
            try:
                f.seek(-65536, 2)
            except OSError:
                f.seek(0)
            text = f.read().decode('utf-8', 'replace')
    except OSError:
        return None
    i = text.rfind('Traceback (most recent call last):')
    if i < 0:
        return None
    for line in text[i:].split('\n')[1:]:
        if line.strip() and not line[0].isspace():
            line = line.strip()
            return line if len(line) <= maxChars else line[:maxChars - 1] + '\u2026'
    return None


def collectReports(prefix):
    """What a job left in its report files (prefix: <report dir>/jobN): a dict with result (the exit report or None),
    snap (plot data and plots), source ('exit', 'snapshot' or None), progress (the last progress report or None)."""
    res = _readJSON(prefix + '.result.json') if prefix else None
    snap = source = None
    if res and res.get('plot'):
        snap, source = res['plot'], 'exit'
    elif prefix:
        snap = _readJSON(prefix + '.plot.json')
        source = 'snapshot' if snap else None
    progress = (res or {}).get('progress') or (_readJSON(prefix + '.progress.json') if prefix else None)
    return {'result': res, 'snap': snap, 'source': source, 'progress': progress}


def reportColumns(c):
    """The jobs columns (finishJob's keywords) of collectReports' dict c."""
    res, snap, p = c['result'] or {}, c['snap'] or {}, c['progress'] or {}
    tags = res.get('tags') or {}
    return dict(plotData=snap.get('data'), results=res.get('results'), sim_id=tags.get('id'), iter=p.get('iter'),
                speed=p.get('speed'), bodies=p.get('bodies'), interactions=p.get('interactions'), sim_time=p.get('time'),
                plot_data_source=c['source'], plots=snap.get('plots'), tags=tags or None)


def failureReason(rc, collected, log, interrupted=None, startFailed=None):
    """Why a job failed, for jobs.reason and the status page: 'exit status 1: RuntimeError: …', 'killed by SIGKILL
    before its first report', 'stopped from the status page', 'could not be started: …'; None if it did not."""
    if startFailed:
        return 'could not be started: %s' % startFailed
    if interrupted:
        return interrupted
    if rc == 0:
        return None
    r = 'killed by %s' % _exitText(rc).split(' = killed by ', 1)[1] if rc is not None and rc < 0 else 'exit status %s' % rc
    if not collected['progress'] and not collected['snap']:
        r += ' before its first report'
    elif rc is not None and rc < 0 and not collected['snap']:
        r += ' before sending any plot data'
    exc = exceptionFromLog(log)
    if exc:
        r += ': ' + exc
    return r


class Runner(object):
    def __init__(self, batch, out):
        self.b = batch
        self.out = out
        self.opts = batch.opts
        self.free = list(range(self.opts.jobs))
        self.interruptedBy = None  # 'SIGINT' … once the batch is stopping

    def start(self, j):
        b = self.b
        j.cores = sorted(self.free[:j.threads])
        self.free = self.free[j.threads:]
        j.report = os.path.join(b.reportDir, 'job%d' % j.num)
        if self.opts.affinity:
            j._command = j.commandLine(True)
        env = j.envFor(os.environ)
        env['YADE_BATCH_REPORT'] = j.report
        env['YADE_BATCH_PLOT_UPDATE'] = str(self.opts.plotUpdate)
        j.startedAt = time.time()
        j.status = 'running'
        try:
            d = os.path.dirname(j.log)
            if d:
                os.makedirs(d, exist_ok=True)
            logf = open(j.log, 'wb')
        except OSError as e:
            self.out('#%d cannot open its log %s: %s' % (j.num, j.log, e))
            self._finish(j, 127, startFailed='cannot open the log: %s' % e)
            return
        try:
            j.proc = subprocess.Popen(j.argv(self.opts.affinity), stdin=subprocess.DEVNULL, stdout=logf,
                                      stderr=subprocess.STDOUT, env=env, start_new_session=True)
        except OSError as e:
            logf.write(('yade-batch: cannot start %s: %s\n' % (j.executable, e)).encode())
            logf.close()
            self._finish(j, 127, startFailed=str(e))
            return
        logf.close()
        b.db.updateJob(j.dbId, status='running', started=_isoNow(j.startedAt), started_unix=j.startedAt, pid=j.proc.pid,
                       command=j.command)
        self.out('%s started on %s' % (j.label(), time.asctime(time.localtime(j.startedAt))))

    def _finish(self, j, rc, interrupted=False, startFailed=None):
        b = self.b
        j.finishedAt = time.time()
        j.duration = j.finishedAt - j.startedAt
        j.exitStatus = rc
        j.interrupted = interrupted
        j.status = 'done' if (rc == 0 and not interrupted) else 'failed'
        self.free = sorted(self.free + (j.cores or []))
        collected = collectReports(j.report)
        j.finalProgress = collected['progress']
        if collected['snap']:
            j.finalPlot = _thin(collected['snap'])
        if interrupted:
            interrupted = 'stopped from the status page' if j.stopAsked and not self.interruptedBy else \
                'stopped by the batch (%s)' % (self.interruptedBy or 'interrupted')
        j.reason = failureReason(rc, collected, j.log, interrupted, startFailed) if j.status == 'failed' else None
        try:
            with open(j.log, 'a') as f:
                if startFailed:
                    f.write('yade-batch: the job could not be started: %s\n' % startFailed)
                f.write(_trailer(j, j.startedAt, j.finishedAt))
        except OSError:
            pass
        j.gnuplot = gnuplotFromLog(j.log)
        b.db.finishJob(j.dbId, status=j.status, finished=_isoNow(j.finishedAt), finished_unix=j.finishedAt,
                       duration=j.duration, exit_status=rc, interrupted=int(bool(interrupted)), gnuplot=j.gnuplot,
                       reason=j.reason, **reportColumns(collected))
        if j.report:
            for suf in ('.progress.json', '.plot.json', '.result.json', '.stop'):
                try:
                    os.remove(j.report + suf)
                except OSError:
                    pass
        word = 'done   ' if j.status == 'done' else ('INTERRUPTED' if interrupted else 'FAILED ')
        self.out('%s %s (exit status %s), duration %s, log %s' % (j.label(), word, _exitText(rc), batchweb.hms(j.duration), j.log))

    def poll(self):
        for j in self.b.jobs:
            if j.status == 'running' and j.proc is not None:
                rc = j.proc.poll()
                if rc is not None:
                    self._finish(j, rc, interrupted=j.stopAsked)

    def startReady(self):
        for j in self.b.jobs:
            if j.status == 'pending' and j.threads <= len(self.free):
                self.start(j)

    def run(self, interrupted):
        while True:
            if interrupted[0] is not None:
                raise Interrupted()
            self.poll()
            self.startReady()
            if not any(j.status in ('pending', 'running') for j in self.b.jobs):
                return
            time.sleep(.2)

    def stopAll(self, hurry):
        """Stop the running jobs: ask them (they save their data and exit), then SIGTERM, then SIGKILL."""
        running = [j for j in self.b.jobs if j.status == 'running' and j.proc is not None]
        for j in running:
            _touch(j.report + '.stop')
        for sig, wait in ((None, 3.), (signal.SIGTERM, 3.), (signal.SIGKILL, 5.)):
            alive = [j for j in running if j.proc.poll() is None]
            if not alive:
                break
            if sig is not None:
                for j in alive:
                    try:
                        os.killpg(j.proc.pid, sig)
                    except OSError:
                        pass
            t0 = time.time()
            while time.time() - t0 < (0.3 if hurry[0] and sig != signal.SIGKILL else wait):
                if all(j.proc.poll() is not None for j in alive):
                    break
                time.sleep(.05)
        for j in running:
            rc = j.proc.poll()
            if rc is None:
                rc = j.proc.wait()
            self._finish(j, rc, interrupted=True)
        for j in self.b.jobs:
            if j.status == 'pending':
                j.status = 'cancelled'
                j.reason = 'not started: the batch was interrupted (%s)' % (self.interruptedBy or 'interrupted')
                self.b.db.updateJob(j.dbId, status='cancelled', reason=j.reason)


def _jobProcessAlive(pid, startedUnix):
    """Whether the process of a job (started at startedUnix) still runs; False when the pid is now another process."""
    if not pid or batchdb.processGone(pid):
        return False
    t = batchdb.processStartUnix(pid)
    return t is None or startedUnix is None or startedUnix - 5 <= t <= startedUnix + 120


def recoverStale(db, out):
    """Close the batches of the database that are marked running but whose runner is gone (yade-batch killed with
    SIGKILL, a crash, a reboot): their running jobs become failed, with what their report files still hold, their
    pending ones cancelled, both with the reason 'runner killed (pid N no longer running)'. Batches of a runner that
    is alive, or whose liveness cannot be told from here (another host), are left alone. Returns the closed ids."""
    me = batchdb.runnerIdentity()
    closed = []
    for row in db.runningBatches():
        alive, why = batchdb.runnerState(row, me)
        if alive:
            continue
        if alive is None:
            out('Results database: batch %d is marked running, but %s: not checked from here.' % (row['id'], why))
            continue
        reason = 'runner killed (%s)' % why
        finished = {}
        rdir = row.get('report_dir')
        orphans = []
        for j in row['jobs']:
            if j['status'] != 'running':
                continue
            kw = reportColumns(collectReports(os.path.join(rdir, 'job%d' % j['job_no']) if rdir else None))
            kw['reason'] = reason
            if _jobProcessAlive(j['pid'], j['started_unix']):
                kw['reason'] += '; the job\'s process %d was still running, unsupervised' % j['pid']
                orphans.append(j['pid'])
            finished[j['id']] = kw
        n = db.recoverBatch(row['id'], reason, finished)
        if n is None:  # another yade-batch closed it meanwhile
            continue
        closed.append(row['id'])
        out('Results database: batch %d (pid %s, started %s) was left running: %s; %d running job%s marked failed, '
            '%d pending cancelled.' % (row['id'], row['pid'], row['started'], reason, n[0], '' if n[0] == 1 else 's', n[1]))
        if orphans:
            out('    the process%s %s of its jobs still run%s, unsupervised (kill them, or let them end).'
                % ('es' if len(orphans) > 1 else '', ', '.join(map(str, orphans)), '' if len(orphans) > 1 else 's'))
        if rdir and os.path.basename(rdir.rstrip('/')).startswith('yade-batch-'):
            shutil.rmtree(rdir, ignore_errors=True)
    return closed


def _thin(snap, maxRows=2000):
    data = snap.get('data') or {}
    rows = max((len(c) for c in data.values()), default=0)
    if rows <= maxRows:
        return snap
    step = -(-rows // maxRows)
    return dict(snap, data={k: c[::step] for k, c in data.items()})


def _timingTable(jobs):
    import math
    by = {}
    for j in jobs:
        if j.status == 'done':
            by.setdefault((j.line, j.description), []).append(j.duration)
    lines = ['## line count avg dev relDev min max | params']
    for (l, d), ts in sorted(by.items(), key=lambda x: (x[0][0] or 0)):
        n = len(ts)
        avg = sum(ts) / n
        dev = math.sqrt(sum((t - avg) ** 2 for t in ts) / n) if n > 1 else 0.
        lines.append('%s %d %.3f %.3f %.2f%% %.3f %.3f | %s' % (l, n, avg, dev, 100 * dev / avg if avg else 0, min(ts), max(ts), d))
    return '\n'.join(lines) + '\n'


def main(argv=None, selfPath=None):
    argv = sys.argv[1:] if argv is None else argv
    selfDir = os.path.dirname(os.path.abspath(selfPath or sys.argv[0]))
    parser = _parser()
    opts = parser.parse_args(argv)
    if opts.version:
        from yade import config
        print('Yade version: %s, features: %s' % (config.version, ','.join(config.features)))
        return 0
    stream = sys.stdout
    if opts.globalLog:
        stream = open(opts.globalLog, 'w')
    out = _Out(stream)

    def warn(msg):
        out(msg)
    if opts.jobs is None:
        opts.jobs = availableCores()
    if opts.jobs < 1:
        parser.error('-j/--jobs must be at least 1')
    if opts.jobThreads < 1:
        parser.error('--job-threads must be at least 1')
    try:
        jobs, tableFile, scriptFile, info = _buildJobs(opts, selfDir, out, warn)
    except (tables.TableError, BatchError) as e:
        print('yade-batch: %s' % e, file=sys.stderr)
        return 2
    b = Batch(opts, selfDir)
    b.jobs, b.tableFile, b.scriptFile = jobs, tableFile, scriptFile
    b.title = ' '.join(x for x in (tableFile, scriptFile) if x)
    exes = sorted(set(j.executable for j in jobs))
    maxAtOnce = max(1, opts.jobs // max(1, opts.jobThreads))
    out("Will run `%s' on `%s' with nice value %d, output redirected to `%s', %d jobs at a time (%d slots)."
        % (', '.join(exes), scriptFile or ', '.join(sorted(set(j.script for j in jobs))), opts.nice, opts.log, maxAtOnce, opts.jobs))
    if tableFile:
        out("Will use table `%s', with available lines %s." % (tableFile, ', '.join(map(str, info['available']))))
        out('Will use lines  %s.' % ', '.join('%d (%s)' % x for x in info['use']))
    out('Master process pid %d' % os.getpid())
    if not jobs:
        out('No jobs to run.')
        out('Bye.')
        return 0
    if opts.dryRun:
        out('Job summary:')
        for j in jobs:
            out('    %s: %s' % (j.label(), j.command))
        if opts.gnuplot:
            _merge(b, out, allJobs=True)
        out('Dry run, nothing was started.')
        out('Bye.')
        return 0
    for j in jobs:
        if not os.path.exists(j.script):
            print('yade-batch: no such script: %s' % j.script, file=sys.stderr)
            return 2
    stem = os.path.basename(scriptFile or 'batch')
    stem = stem[:-3] if stem.endswith('.py') else stem
    b.dbPath = opts.db.replace('$', stem)
    try:
        b.db = ResultsDB(b.dbPath)
    except Exception as e:
        print('yade-batch: cannot open the results database %s: %s' % (b.dbPath, e), file=sys.stderr)
        return 2
    try:
        recoverStale(b.db, out)
    except Exception as e:
        print('yade-batch: cannot close the batches left running in %s: %s' % (b.dbPath, e), file=sys.stderr)
        return 2
    b.reportDir = tempfile.mkdtemp(prefix='yade-batch-%d-' % os.getpid())
    me = batchdb.runnerIdentity()
    b.batchId = b.db.startBatch(started=_isoNow(b.startedAt), host=me['host'], pid=me['pid'], boot_id=me['boot_id'],
                                pid_ns=me['pid_ns'], pid_start=me['pid_start'], report_dir=os.path.abspath(b.reportDir),
                                cwd=os.getcwd(), command_line=' '.join(shlex.quote(a) for a in ['yade-batch'] + list(argv)),
                                table_file=tableFile, script=scriptFile, executable=', '.join(exes), slots=opts.jobs,
                                jobs_total=len(jobs), jobs_done=0, jobs_failed=0)
    for j in jobs:
        j.dbId = b.db.addJob(job_no=j.num, table_line=j.line, repetition=j.rep, description=j.description, params=j.params,
                             environment=j.env, script=j.script, executable=j.executable, command=j.command,
                             threads=j.threads, log_file=j.log)
    server = None
    if not opts.disableHttp:
        server, port = batchweb.startServer(b)
        if server is None:
            out('WARN: No free port in range %d-%d, not starting HTTP stats server!' % (batchweb.PORT_FIRST, batchweb.PORT_LAST))
        else:
            out('http://localhost:%d shows batch summary' % port)
    out('Results database: %s (batch %d)' % (b.dbPath, b.batchId))
    out('Job summary:')
    for j in jobs:
        out('    %s: %s' % (j.label(), j.command))
    runner = Runner(b, out)
    hurry = [False]
    interrupted = [None]

    def onSignal(sig, frame):
        # only flags: the loop notices within 0.2 s, never in the middle of recording a job
        if interrupted[0] is None:
            interrupted[0] = sig
        else:
            hurry[0] = True  # a second Ctrl-C: stop the jobs without waiting for them
    oldInt = signal.signal(signal.SIGINT, onSignal)
    oldTerm = signal.signal(signal.SIGTERM, onSignal)
    if signal.getsignal(signal.SIGHUP) != signal.SIG_IGN:  # the terminal closed (not under nohup): stop cleanly too
        signal.signal(signal.SIGHUP, onSignal)
    try:
        try:
            runner.run(interrupted)
        except (Interrupted, KeyboardInterrupt):
            if interrupted[0] is None:
                interrupted[0] = signal.SIGINT
            runner.interruptedBy = signal.Signals(interrupted[0]).name
            nRun = sum(1 for j in jobs if j.status == 'running')
            nPend = sum(1 for j in jobs if j.status == 'pending')
            out('Interrupted (%s): stopping %d running job%s, %d not started.' % (
                signal.Signals(interrupted[0]).name, nRun, '' if nRun == 1 else 's', nPend))
            runner.stopAll(hurry)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        b.finishedAt = time.time()
        done = [j for j in jobs if j.status == 'done']
        failed = [j for j in jobs if j.status == 'failed']
        b.db.finishBatch('interrupted' if interrupted[0] else 'finished', finished=_isoNow(b.finishedAt),
                         jobs_done=len(done), jobs_failed=len(failed),
                         reason='interrupted by %s' % runner.interruptedBy if interrupted[0] else None)
        shutil.rmtree(b.reportDir, ignore_errors=True)
    if interrupted[0]:
        out('Batch interrupted, total time  %s' % batchweb.hms(b.finishedAt - b.startedAt))
    else:
        out('All jobs finished, total time  %s' % batchweb.hms(b.finishedAt - b.startedAt))
    out('%d done, %d failed%s.' % (len(done), len(failed), (', %d cancelled' % sum(1 for j in jobs if j.status == 'cancelled'))
                                   if interrupted[0] else ''))
    for j in failed:
        out('    %s %s (exit status %s), log %s' % ('INTERRUPTED' if j.interrupted else 'FAILED', j.label(),
                                                  _exitText(j.exitStatus), j.log))
    if opts.timing:
        t = _timingTable(jobs)
        if opts.timingOutput:
            with open(opts.timingOutput, 'w') as f:
                f.write(t)
        else:
            out(t.rstrip('\n'))
    plots = [j.gnuplot for j in jobs if j.gnuplot]
    if plots:
        out('Plot files:')
        out(' '.join(plots))
    out('Log files:')
    out(' '.join(j.log for j in jobs if j.status != 'cancelled'))
    out('Results database: %s (batch %d)' % (b.dbPath, b.batchId))
    if opts.gnuplot:
        _merge(b, out)
    if server is not None and opts.httpWait and not interrupted[0]:
        out('Serving the status page until it is not requested for %d s (--http-wait).' % HTTP_IDLE)
        b.lastRequest = max(b.lastRequest, time.time())
        try:
            signal.signal(signal.SIGINT, signal.default_int_handler)
            while time.time() - b.lastRequest < HTTP_IDLE:
                time.sleep(.5)
        except KeyboardInterrupt:
            pass
    if server is not None:
        server.shutdown()
        server.server_close()
    b.db.close()
    out('Bye.')
    signal.signal(signal.SIGINT, oldInt)
    signal.signal(signal.SIGTERM, oldTerm)
    if interrupted[0]:
        return 128 + int(interrupted[0])
    return 0 if len(done) == len(jobs) else 1


def _merge(b, out, allJobs=False):
    sources = []
    for j in b.jobs:
        if not allJobs and j.status != 'done':
            continue
        g = j.gnuplot if not allJobs else gnuplotFromLog(j.log)
        if g and os.path.exists(g):
            sources.append((j.description, g))
    out('Assembling gnuplot files…')
    n = mergeGnuplot(sources, b.opts.gnuplot)
    if n:
        out('gnuplot %s' % b.opts.gnuplot)
        out('Plot written (%d jobs).' % n)
    else:
        out('No gnuplot files to merge (jobs print "gnuplot FILE", e.g. print("gnuplot", plot.saveGnuplot(O.tags["id"]))).')
