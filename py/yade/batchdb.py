"""The results database of ``yade-batch``: one SQLite file (embedded, no server) that every batch appends to.

The schema (also in doc/batch.md) is :data:`SCHEMA`. Each change is one transaction, so whatever happens to the
batch or to a job (Ctrl-C, ``kill -9``, a crash) the file holds a consistent state: a job row is ``pending``,
``running`` or finished (``done``/``failed``/``cancelled``) with all its data, never half-written.

Only the batch's main thread writes; the file can be read (``sqlite3 study.batch.sqlite``, or Python's
:mod:`sqlite3`) while a batch runs.
"""
import json
import math
import sqlite3

SCHEMA_VERSION = 1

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
    jobs_failed   INTEGER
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
    gnuplot          TEXT               -- gnuplot file named by the job's "gnuplot FILE" line, if any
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


class ResultsDB(object):
    """The database of one batch run (appending to the file)."""

    def __init__(self, path):
        self.path = path
        self.conn = sqlite3.connect(path, timeout=60)
        self.conn.execute('PRAGMA foreign_keys = ON')
        with self.conn:
            self.conn.executescript(SCHEMA)
            self.conn.execute('PRAGMA user_version = %d' % SCHEMA_VERSION)
        self.batchId = None

    def startBatch(self, **kw):
        cols = sorted(kw)
        with self.conn:
            cur = self.conn.execute('INSERT INTO batches (status, %s) VALUES (?, %s)' % (
                ', '.join(cols), ', '.join('?' * len(cols))), ['running'] + [kw[c] for c in cols])
        self.batchId = cur.lastrowid
        return self.batchId

    def finishBatch(self, status, **kw):
        kw['status'] = status
        with self.conn:
            self._update('batches', self.batchId, kw)

    def addJob(self, **kw):
        kw = dict(kw)
        params = kw.pop('params')
        kw['params'] = json.dumps(params)
        kw['environment'] = json.dumps(kw.get('environment') or {})
        kw['batch_id'] = self.batchId
        kw.setdefault('status', 'pending')
        cols = sorted(kw)
        with self.conn:
            cur = self.conn.execute('INSERT INTO jobs (%s) VALUES (%s)' % (', '.join(cols), ', '.join('?' * len(cols))),
                                    [kw[c] for c in cols])
            jid = cur.lastrowid
            self.conn.executemany('INSERT INTO job_params (job_id, name, value, num) VALUES (?, ?, ?, ?)',
                                  [(jid, k, v, _num(v)) for k, v in params.items()])
        return jid

    def _update(self, table, rowid, kw, conn=None):
        cols = sorted(kw)
        (conn or self.conn).execute('UPDATE %s SET %s WHERE id = ?' % (table, ', '.join('%s = ?' % c for c in cols)),
                                    [kw[c] for c in cols] + [rowid])

    def updateJob(self, jid, **kw):
        with self.conn:
            self._update('jobs', jid, kw)

    def finishJob(self, jid, plotData=None, results=None, **kw):
        """Everything a finished job leaves, in one transaction."""
        kw = dict(kw)
        if plotData is not None:
            kw['plot_data'] = json.dumps(plotData, allow_nan=False)
        if results is not None:
            kw['results'] = json.dumps(results, allow_nan=False)
        for k in ('plots', 'tags'):
            if k in kw and kw[k] is not None and not isinstance(kw[k], str):
                kw[k] = json.dumps(kw[k], allow_nan=False)
        with self.conn:
            self._update('jobs', jid, kw)
            self.conn.execute('DELETE FROM job_data WHERE job_id = ?', (jid,))
            self.conn.execute('DELETE FROM job_results WHERE job_id = ?', (jid,))
            if plotData:
                rows = []
                for name, col in plotData.items():
                    for i, v in enumerate(col):
                        rows.append((jid, i, name, _scalar(v)))
                self.conn.executemany('INSERT INTO job_data (job_id, row, name, value) VALUES (?, ?, ?, ?)', rows)
            if results:
                self.conn.executemany('INSERT INTO job_results (job_id, name, value) VALUES (?, ?, ?)',
                                      [(jid, k, _scalar(v)) for k, v in results.items()])

    def close(self):
        try:
            self.conn.close()
        except Exception:
            pass
