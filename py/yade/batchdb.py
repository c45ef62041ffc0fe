"""The results database of ``yade-batch``: one SQLite file (embedded, no server) that every batch appends to.

The schema (also in doc/batch.md) is :data:`SCHEMA`. Each change is one transaction, so whatever happens to the
batch or to a job (Ctrl-C, ``kill -9``, a crash) the file holds a consistent state: a job row is ``pending``,
``running`` or finished (``done``/``failed``/``cancelled``) with all its data, never half-written.

Only the batch's main thread writes; the file can be read (``sqlite3 study.batch.sqlite``, or Python's
:mod:`sqlite3`) while a batch runs.

A batch row also says who runs it (host, pid, boot id, pid namespace and the process's start time), so that the next
``yade-batch`` on the file can tell a batch whose runner was killed (``kill -9``, a crash, a reboot) from one still
running: :func:`runnerState`, :meth:`ResultsDB.runningBatches` and :meth:`ResultsDB.recoverBatch`.

Version 1 of the schema (the first release) lacked the columns of :data:`ADDED_COLUMNS`; opening such a file adds
them (``ALTER TABLE ... ADD COLUMN``), its rows are kept as they are.
"""
import contextlib
import json
import math
import os
import socket
import sqlite3

SCHEMA_VERSION = 2


class DatabaseError(Exception):
    """The file cannot be used as a results database (not ours, or written by a newer yade-batch)."""

SCHEMA = '''
CREATE TABLE IF NOT EXISTS batches (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    started       TEXT NOT NULL,   -- ISO 8601 local time with UTC offset
    finished      TEXT,            -- NULL while running (or if the batch itself was killed)
    status        TEXT NOT NULL CHECK (status IN ('running', 'finished', 'interrupted')),
    host          TEXT,
    pid           INTEGER,         -- of yade-batch
    cwd           TEXT,            -- directory the jobs ran in (relative names below are relative to it)
    command_line  TEXT,            -- how yade-batch was called
    table_file    TEXT,            -- NULL for stand-alone scripts
    script        TEXT,
    executable    TEXT,
    slots         INTEGER,         -- cores the batch could use (-j)
    jobs_total    INTEGER,
    jobs_done     INTEGER,
    jobs_failed   INTEGER,
    boot_id       TEXT,            -- the runner's identity, to tell a killed runner from a live one: the kernel's
    pid_ns        TEXT,            --   boot id, the pid namespace, and the start time of process `pid` in clock
    pid_start     INTEGER,         --   ticks after boot (/proc/PID/stat field 22)
    report_dir    TEXT,            -- directory of the jobs' progress reports (removed at the end)
    reason        TEXT             -- why the batch is 'interrupted': 'SIGINT', 'runner killed (pid N no longer running)'
);
CREATE TABLE IF NOT EXISTS jobs (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    batch_id         INTEGER NOT NULL REFERENCES batches(id),
    job_no           INTEGER NOT NULL,  -- the #N of the console and of the status page
    table_line       INTEGER,           -- line of the parameter table; NULL for a stand-alone script
    repetition       INTEGER NOT NULL DEFAULT 0,  -- 0, 1, ... when --timing runs a line several times
    description      TEXT NOT NULL,
    params           TEXT NOT NULL,     -- JSON object {name: value as written in the table}
    environment      TEXT NOT NULL,     -- JSON object {NAME: value} of the !NAME columns
    script           TEXT,
    executable       TEXT,
    command          TEXT NOT NULL,     -- as shown in the job summary
    threads          INTEGER NOT NULL,
    status           TEXT NOT NULL CHECK (status IN ('pending', 'running', 'done', 'failed', 'cancelled')),
    started          TEXT,              -- ISO 8601 local time with UTC offset
    finished         TEXT,
    started_unix     REAL,              -- the same as seconds since the epoch
    finished_unix    REAL,
    duration         REAL,              -- seconds
    exit_status      INTEGER,           -- exit status; -N when killed by signal N
    interrupted      INTEGER NOT NULL DEFAULT 0,  -- 1 when the batch stopped the job (Ctrl-C, SIGTERM)
    pid              INTEGER,
    log_file         TEXT NOT NULL,
    sim_id           TEXT,              -- O.tags['id'] of the job's simulation
    iter             INTEGER,           -- last known O.iter, O.speed, len(O.bodies), len(O.interactions), O.time
    speed            REAL,
    bodies           INTEGER,
    interactions     INTEGER,
    sim_time         REAL,
    plot_data        TEXT,              -- JSON {column: [values]} of the job's final yade.plot.data (NaN -> null)
    plot_data_source TEXT CHECK (plot_data_source IN ('exit', 'snapshot')),  -- complete at exit, or last report
    plots            TEXT,              -- JSON {x: {"left": [y...], "right": [y...]}} of yade.plot.plots
    results          TEXT,              -- JSON object of yade.batch.report(...) values
    tags             TEXT,              -- JSON object of the job's O.tags at exit
    gnuplot          TEXT,              -- gnuplot file named by the job's "gnuplot FILE" line, if any
    reason           TEXT               -- why it failed or was cancelled: 'exit status 1: RuntimeError: ...',
                                        -- 'killed by SIGKILL before its first report', 'runner killed (...)'
);
CREATE INDEX IF NOT EXISTS jobs_batch ON jobs(batch_id);
CREATE TABLE IF NOT EXISTS job_params (      -- the parameters again, one row each, for joins and WHERE clauses
    job_id  INTEGER NOT NULL REFERENCES jobs(id),
    name    TEXT NOT NULL,
    value   TEXT NOT NULL,                   -- as written in the table
    num     REAL,                            -- its numeric value, when it is a number
    PRIMARY KEY (job_id, name)
);
CREATE TABLE IF NOT EXISTS job_data (        -- plot_data in long form: one row per job, data row and column
    job_id  INTEGER NOT NULL REFERENCES jobs(id),
    row     INTEGER NOT NULL,                -- 0-based row of yade.plot.data
    name    TEXT NOT NULL,
    value                                    -- number (REAL/INTEGER), text, or NULL for NaN / missing
);
CREATE INDEX IF NOT EXISTS job_data_job ON job_data(job_id, name, row);
CREATE TABLE IF NOT EXISTS job_results (     -- results in long form
    job_id  INTEGER NOT NULL REFERENCES jobs(id),
    name    TEXT NOT NULL,
    value,                                   -- number or text; lists and dicts as JSON text
    PRIMARY KEY (job_id, name)
);
'''


# columns that version 1 of the schema did not have: added to such a file when it is opened
ADDED_COLUMNS = {
    'batches': [('boot_id', 'TEXT'), ('pid_ns', 'TEXT'), ('pid_start', 'INTEGER'), ('report_dir', 'TEXT'),
                ('reason', 'TEXT')],
    'jobs': [('reason', 'TEXT')],
}


def _num(text):
    try:
        v = float(eval(text, dict(math.__dict__)))
        return v if math.isfinite(v) else None
    except Exception:
        return None


def _scalar(v):
    if v is None or isinstance(v, (int, float, str)):
        if isinstance(v, float) and not math.isfinite(v):
            return None
        return v
    if isinstance(v, bool):
        return int(v)
    return json.dumps(v)


# ---------------------------------------------------------------------------------------------------------------------
# who runs a batch, and whether it still does
# ---------------------------------------------------------------------------------------------------------------------
def _readFirstLine(path):
    try:
        with open(path) as f:
            return f.readline().strip() or None
    except OSError:
        return None


def _procStat(pid):
    """(state, start time in clock ticks after boot) of process pid from /proc/PID/stat, or None."""
    try:
        with open('/proc/%d/stat' % pid) as f:
            s = f.read()
    except (OSError, ValueError):
        return None
    # "pid (comm) state ppid ... starttime(22) ...": comm may hold blanks and parentheses, so split at the last ')'
    try:
        fields = s[s.rindex(')') + 2:].split()
        return fields[0], int(fields[19])
    except (ValueError, IndexError):
        return None


def processStartUnix(pid):
    """When process pid started, in seconds since the epoch (from /proc: boot time + start ticks), or None."""
    st = _procStat(pid)
    if st is None:
        return None
    try:
        with open('/proc/stat') as f:
            btime = next(int(l.split()[1]) for l in f if l.startswith('btime '))
        return btime + st[1] / float(os.sysconf('SC_CLK_TCK'))
    except (OSError, ValueError, StopIteration):
        return None


def _cmdline(pid):
    try:
        with open('/proc/%d/cmdline' % pid, 'rb') as f:
            return f.read().replace(b'\0', b' ').decode('utf-8', 'replace')
    except OSError:
        return None


def runnerIdentity(pid=None):
    """What a batch row records about the process that runs it (this process by default): host, pid, boot_id,
    pid_ns, pid_start. The last three are None where /proc does not tell (not Linux)."""
    pid = os.getpid() if pid is None else pid
    try:
        ns = os.readlink('/proc/%d/ns/pid' % pid)
    except OSError:
        ns = None
    st = _procStat(pid)
    return {'host': socket.gethostname(), 'pid': pid, 'boot_id': _readFirstLine('/proc/sys/kernel/random/boot_id'),
            'pid_ns': ns, 'pid_start': st[1] if st else None}


def processGone(pid):
    """True if no process pid exists (or only a zombie), False if one does (even of another user)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        pass
    except (OSError, OverflowError, ValueError):
        return True
    st = _procStat(pid)
    return bool(st and st[0] in ('Z', 'X'))


def runnerState(row, me=None):
    """Whether the runner recorded in a batch row (a mapping with host, pid, boot_id, pid_ns, pid_start) is alive,
    as (alive, why): alive is True, False, or None when it cannot be told from here (another host or pid namespace,
    no pid); why says how it was decided ('pid 123 no longer running')."""
    me = me or runnerIdentity()
    host, pid = row['host'], row['pid']
    if host != me['host']:
        return None, 'it runs on host %s' % host
    if row['pid_ns'] and me['pid_ns'] and row['pid_ns'] != me['pid_ns']:
        return None, 'it runs in another pid namespace (%s)' % row['pid_ns']
    if row['boot_id'] and me['boot_id'] and row['boot_id'] != me['boot_id']:
        return False, 'the machine has restarted since it started'
    if pid is None:
        return None, 'its pid is not recorded'
    if pid == me['pid'] or processGone(pid):
        return False, 'pid %d no longer running' % pid
    if row['pid_start'] is not None:
        st = _procStat(pid)
        if st is not None and st[1] != row['pid_start']:
            return False, 'pid %d no longer running (the pid is now another process)' % pid
        return True, 'pid %d is running' % pid
    # a row of schema version 1 (no start time): a live pid counts only if it is a yade-batch
    cmd = _cmdline(pid)
    if cmd is not None and 'yade-batch' not in cmd and 'batchmain' not in cmd:
        return False, 'pid %d no longer running (the pid is now another process: %s)' % (pid, cmd.strip()[:60])
    return True, 'pid %d is running' % pid


class ResultsDB(object):
    """The database of one batch run (appending to the file)."""

    def __init__(self, path):
        self.path = path
        # transactions are explicit (BEGIN IMMEDIATE … COMMIT in _tx): one per change
        self.conn = sqlite3.connect(path, timeout=60, isolation_level=None)
        self.conn.row_factory = sqlite3.Row
        self.conn.execute('PRAGMA foreign_keys = ON')
        try:
            self._open()
        except BaseException:
            self.conn.close()
            raise
        self.batchId = None

    def _open(self):
        with self._tx() as c:
            version = c.execute('PRAGMA user_version').fetchone()[0]
            tables = {r[0] for r in c.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            if version > SCHEMA_VERSION:
                raise DatabaseError('%s was written by a newer yade-batch (schema version %d; this one knows up to %d)'
                                    % (self.path, version, SCHEMA_VERSION))
            if version == 0 and tables & {'batches', 'jobs', 'job_params', 'job_data', 'job_results'}:
                raise DatabaseError('%s is an SQLite database, but not one of yade-batch (it has tables %s and no '
                                    'schema version)' % (self.path, ', '.join(sorted(tables))))
            for stmt in _statements(SCHEMA):
                c.execute(stmt)
            for table, cols in ADDED_COLUMNS.items():  # a file of an older version: add what it lacks
                have = {r[1] for r in c.execute('PRAGMA table_info(%s)' % table)}
                for name, decl in cols:
                    if name not in have:
                        c.execute('ALTER TABLE %s ADD COLUMN %s %s' % (table, name, decl))
            c.execute('PRAGMA user_version = %d' % SCHEMA_VERSION)

    @contextlib.contextmanager
    def _tx(self):
        """One transaction; BEGIN IMMEDIATE takes the write lock at once, so that two batches opening the same file
        do not both decide on the same rows."""
        self.conn.execute('BEGIN IMMEDIATE')
        try:
            yield self.conn
        except BaseException:
            self.conn.execute('ROLLBACK')
            raise
        self.conn.execute('COMMIT')

    def startBatch(self, **kw):
        cols = sorted(kw)
        with self._tx() as c:
            cur = c.execute('INSERT INTO batches (status, %s) VALUES (?, %s)' % (
                ', '.join(cols), ', '.join('?' * len(cols))), ['running'] + [kw[c] for c in cols])
        self.batchId = cur.lastrowid
        return self.batchId

    def finishBatch(self, status, **kw):
        kw['status'] = status
        with self._tx() as c:
            self._update(c, 'batches', self.batchId, kw)

    def addJob(self, **kw):
        kw = dict(kw)
        params = kw.pop('params')
        kw['params'] = json.dumps(params)
        kw['environment'] = json.dumps(kw.get('environment') or {})
        kw['batch_id'] = self.batchId
        kw.setdefault('status', 'pending')
        cols = sorted(kw)
        with self._tx() as c:
            cur = c.execute('INSERT INTO jobs (%s) VALUES (%s)' % (', '.join(cols), ', '.join('?' * len(cols))),
                            [kw[c] for c in cols])
            jid = cur.lastrowid
            c.executemany('INSERT INTO job_params (job_id, name, value, num) VALUES (?, ?, ?, ?)',
                          [(jid, k, v, _num(v)) for k, v in params.items()])
        return jid

    @staticmethod
    def _update(conn, table, rowid, kw, where=''):
        cols = sorted(kw)
        return conn.execute('UPDATE %s SET %s WHERE id = ?%s' % (table, ', '.join('%s = ?' % c for c in cols), where),
                            [kw[c] for c in cols] + [rowid]).rowcount

    def updateJob(self, jid, **kw):
        with self._tx() as c:
            self._update(c, 'jobs', jid, kw)

    def finishJob(self, jid, plotData=None, results=None, **kw):
        """Everything a finished job leaves, in one transaction."""
        with self._tx() as c:
            self._finishJob(c, jid, plotData, results, kw)

    def _finishJob(self, c, jid, plotData, results, kw, where=''):
        kw = dict(kw)
        if plotData is not None:
            kw['plot_data'] = json.dumps(plotData, allow_nan=False)
        if results is not None:
            kw['results'] = json.dumps(results, allow_nan=False)
        for k in ('plots', 'tags'):
            if k in kw and kw[k] is not None and not isinstance(kw[k], str):
                kw[k] = json.dumps(kw[k], allow_nan=False)
        if not self._update(c, 'jobs', jid, kw, where):
            return False
        c.execute('DELETE FROM job_data WHERE job_id = ?', (jid,))
        c.execute('DELETE FROM job_results WHERE job_id = ?', (jid,))
        if plotData:
            rows = []
            for name, col in plotData.items():
                for i, v in enumerate(col):
                    rows.append((jid, i, name, _scalar(v)))
            c.executemany('INSERT INTO job_data (job_id, row, name, value) VALUES (?, ?, ?, ?)', rows)
        if results:
            c.executemany('INSERT INTO job_results (job_id, name, value) VALUES (?, ?, ?)',
                          [(jid, k, _scalar(v)) for k, v in results.items()])
        return True

    # ------------------------------------------------------------------------------------------ stale batches
    def runningBatches(self):
        """The rows (dicts) of the other batches still marked 'running', with their unfinished jobs under 'jobs'."""
        out = []
        for r in self.conn.execute("SELECT * FROM batches WHERE status = 'running' AND id IS NOT ? ORDER BY id",
                                   (self.batchId,)):
            b = dict(r)
            b['jobs'] = [dict(j) for j in self.conn.execute(
                "SELECT * FROM jobs WHERE batch_id = ? AND status IN ('pending', 'running') ORDER BY job_no", (b['id'],))]
            out.append(b)
        return out

    def recoverBatch(self, batchId, reason, finished=None):
        """Close a batch whose runner is gone, in one transaction: its 'running' jobs become 'failed' and its
        'pending' ones 'cancelled', all with the reason; finished maps a running job's id to what is known of it
        (finishJob's arguments: plotData, results, iter, …). The batch becomes 'interrupted' with the reason.
        Returns (failed, cancelled) job counts, or None if another process closed the batch first."""
        finished = finished or {}
        with self._tx() as c:
            if not self._update(c, 'batches', batchId, {'status': 'interrupted', 'reason': reason},
                                " AND status = 'running'"):
                return None
            nFailed = nCancelled = 0
            for j in [dict(r) for r in c.execute("SELECT id, status FROM jobs WHERE batch_id = ? AND "
                                                 "status IN ('pending', 'running')", (batchId,))]:
                if j['status'] == 'running':
                    kw = dict(finished.get(j['id']) or {})
                    kw.setdefault('reason', reason)
                    plotData, results = kw.pop('plotData', None), kw.pop('results', None)
                    kw['status'] = 'failed'
                    nFailed += self._finishJob(c, j['id'], plotData, results, kw, " AND status = 'running'")
                else:
                    nCancelled += self._update(c, 'jobs', j['id'], {'status': 'cancelled', 'reason': 'not started: ' + reason},
                                               " AND status = 'pending'")
            done, failed = c.execute("SELECT sum(status = 'done'), sum(status = 'failed') FROM jobs WHERE batch_id = ?",
                                     (batchId,)).fetchone()
            self._update(c, 'batches', batchId, {'jobs_done': done or 0, 'jobs_failed': failed or 0})
        return nFailed, nCancelled

    def close(self):
        try:
            self.conn.close()
        except Exception:
            pass


def _statements(script):
    """The SQL statements of a script (comments may hold ';')."""
    out, cur = [], ''
    for line in script.splitlines(True):
        cur += line
        if sqlite3.complete_statement(cur):
            out.append(cur.strip())
            cur = ''
    if cur.strip():
        out.append(cur.strip())
    return [s for s in out if s]
