"""The status page of ``yade-batch`` (the documentation's "HTTP overview", Fig. 18), served on the loopback address.

Pages: ``/`` (the summary, refreshed every ``--refresh`` seconds), ``/status.json`` (the same as data),
``/jobs/N/`` (one job: parameters, progress, plot and the end of its log), ``/jobs/N/log`` (the whole log),
``/jobs/N/plot.svg`` (the job's plot.plots drawn from its reported plot.data), ``/table`` and ``/script``.
A job is stopped from its page (a POST to ``/jobs/N/stop``).
"""
import html
import json
import math
import os
import signal
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

PORT_FIRST, PORT_LAST = 9080, 11000

_COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f', '#bcbd22']


def hms(seconds):
    seconds = int(max(0, seconds or 0))
    return '%02d:%02d:%02d' % (seconds // 3600, (seconds // 60) % 60, seconds % 60)


def exitText(rc):
    """'1', or '-9 = killed by SIGKILL' for a process ended by a signal."""
    if rc is not None and rc < 0:
        try:
            return '%d = killed by %s' % (rc, signal.Signals(-rc).name)
        except ValueError:
            return '%d = killed by signal %d' % (rc, -rc)
    return str(rc)


def infoText(p, percent=True):
    """``96.33% done step 9180/9530 avg 14.9596/sec 10267 bodies 65506 intrs`` from a progress report (without the
    percentage when percent is False)."""
    if not p or p.get('iter') is None:
        return '(no info)'
    it, stop = p.get('iter') or 0, p.get('stopAtIter') or 0
    s = ''
    if stop > 0 and percent:
        s += '%.2f%% done ' % (100. * it / stop)
    s += 'step %d' % it
    if stop > 0:
        s += '/%d' % stop
    if p.get('speed') is not None:
        s += ' avg %g/sec' % p['speed']
    if p.get('bodies') is not None:
        s += ' %d bodies' % p['bodies']
    if p.get('interactions') is not None:
        s += ' %d intrs' % p['interactions']
    return s


def _clock(t, now):
    lt, ln = time.localtime(t), time.localtime(now)
    return time.strftime('%H:%M:%S' if lt[:3] == ln[:3] else '%a %d %b %H:%M:%S', lt)


def finishEstimate(p, now=None):
    """(finish time in seconds since the epoch or None, text) of a running job from its last progress report: the
    steps left to O.stopAtIter (or to O.stopAtTime, at the current O.dt) at the reported O.speed. 'finish: no
    estimate (…)' says why there is none: no report yet, no stop iteration or time set, the simulation not running,
    no speed measured yet."""
    now = time.time() if now is None else now
    if not p or p.get('iter') is None:
        return None, 'finish: no estimate (no progress report yet)'
    it, stop, speed = p.get('iter') or 0, p.get('stopAtIter') or 0, p.get('speed') or 0
    t, stopT, dt = p.get('time'), p.get('stopAtTime') or 0, p.get('dt') or 0
    left = []
    if stop > it:
        left.append(stop - it)
    if stopT > 0 and t is not None and dt > 0 and stopT > t:
        left.append(int(math.ceil((stopT - t) / dt)))
    if not left:
        if (stop > 0 and it >= stop) or (stopT > 0 and t is not None and t >= stopT):
            return None, 'finish: no estimate (the simulation reached its stop; the script goes on)'
        return None, 'finish: no estimate (no stop iteration or time is set: the script decides when to stop)'
    if not p.get('running'):
        return None, 'finish: no estimate (the simulation is not running)'
    if speed <= 0:
        return None, 'finish: no estimate (no speed measured yet)'
    eta = (p.get('wall') or now) + min(left) / float(speed)
    return eta, 'finish in %s (about %s), %d steps to go' % (hms(eta - now), _clock(eta, now), min(left))


def jobInfo(status, p, reason=None, exitStatus=None, now=None):
    """(info, detail) of a job for the status page: the documented progress text (with the percentage only while
    it runs) and, below it, the finish estimate of a running job; a failed job says so first, with its reason."""
    if status == 'running':
        return infoText(p), finishEstimate(p, now)[1]
    if status == 'failed':
        why = reason or ('exit status %s' % exitText(exitStatus) if exitStatus is not None else 'no exit status')
        return 'FAILED: %s' % why, ('last report: %s' % infoText(p, False) if p and p.get('iter') is not None
                                    else 'no progress report')
    if status == 'cancelled':
        return reason or '(cancelled)', None
    return infoText(p, False), None


# ------------------------------------------------------------------------------------------------------------------
# plots, drawn as SVG from the data the job reported
# ------------------------------------------------------------------------------------------------------------------
def _niceTicks(lo, hi, n=5):
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return []
    if hi == lo:
        return [lo]
    raw = (hi - lo) / float(n)
    mag = 10 ** math.floor(math.log10(raw))
    step = min((m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw), default=raw)
    t = math.ceil(lo / step) * step
    out = []
    while t <= hi + 1e-9 * step and len(out) < 20:
        out.append(0. if abs(t) < 1e-12 * step else t)
        t += step
    return out


def _fmt(v):
    return '%.4g' % v


def _panels(snap):
    """[(x, [(y, side, points)])] of a plot snapshot: what svgPlot draws."""
    if not snap or not snap.get('data'):
        return []
    data, spec = snap['data'], snap.get('plots') or {}
    if not spec:  # no plot.plots: every column against the row number
        spec = {None: {'left': sorted(data), 'right': []}}
    panels = []
    for x, sides in spec.items():
        xs = data.get(x) if x is not None else list(range(max(len(c) for c in data.values())))
        if not xs:
            continue
        lines = []
        for side in ('left', 'right'):
            for y in sides.get(side, []):
                ys = data.get(y)
                if ys:
                    pts = [(a, b) for a, b in zip(xs, ys) if isinstance(a, (int, float)) and isinstance(b, (int, float))]
                    if pts:
                        lines.append((y, side, pts))
        if lines:
            panels.append((x, lines))
    return panels


def hasPlot(snap):
    """Whether svgPlot has something to draw."""
    return bool(_panels(snap))


def svgPlot(snap, title='', width=460, height=260):
    """SVG of every (x, ys) of the plot specification in snap ({'data': {col: [..]}, 'plots': {x: {'left','right'}}}),
    one panel under the other; None if there is nothing to draw."""
    panels = _panels(snap)
    if not panels:
        return None
    ml, mr, mt, mb = 62, 62, 26, 40
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" font-family="sans-serif" '
           'font-size="11">' % (width, height * len(panels), width, height * len(panels))]
    if title:
        out.append('<title>%s</title>' % html.escape(title))
    for k, (x, lines) in enumerate(panels):
        oy = k * height
        pw, ph = width - ml - mr, height - mt - mb
        allx = [p[0] for _, _, pts in lines for p in pts]
        x0, x1 = min(allx), max(allx)
        if x1 == x0:
            x0, x1 = x0 - .5, x1 + .5
        rng = {}
        for side in ('left', 'right'):
            v = [p[1] for _, s, pts in lines if s == side for p in pts]
            if v:
                lo, hi = min(v), max(v)
                if hi == lo:
                    lo, hi = lo - .5, hi + .5
                rng[side] = (lo, hi)

        def X(v):
            return ml + (v - x0) / (x1 - x0) * pw

        def Y(v, side):
            lo, hi = rng[side]
            return oy + mt + ph - (v - lo) / (hi - lo) * ph
        out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="white" stroke="#444"/>' % (ml, oy + mt, pw, ph))
        for t in _niceTicks(x0, x1):
            out.append('<line x1="%.1f" x2="%.1f" y1="%d" y2="%d" stroke="#ddd"/>' % (X(t), X(t), oy + mt, oy + mt + ph))
            out.append('<text x="%.1f" y="%d" text-anchor="middle">%s</text>' % (X(t), oy + mt + ph + 14, _fmt(t)))
        for side in rng:
            lo, hi = rng[side]
            for t in _niceTicks(lo, hi):
                if side == 'left':
                    out.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#ddd"/>' % (ml, ml + pw, Y(t, side), Y(t, side)))
                    out.append('<text x="%d" y="%.1f" text-anchor="end">%s</text>' % (ml - 4, Y(t, side) + 4, _fmt(t)))
                else:
                    out.append('<text x="%d" y="%.1f">%s</text>' % (ml + pw + 4, Y(t, side) + 4, _fmt(t)))
        out.append('<text x="%d" y="%d" text-anchor="middle">%s</text>' % (ml + pw / 2, oy + height - 8,
                                                                           html.escape(str(x if x is not None else 'row'))))
        legend = []
        for i, (y, side, pts) in enumerate(lines):
            c = _COLORS[i % len(_COLORS)]
            path = ' '.join('%.1f,%.1f' % (X(a), Y(b, side)) for a, b in pts)
            out.append('<polyline fill="none" stroke="%s" stroke-width="1.5" points="%s"/>' % (c, path))
            legend.append('<tspan fill="%s">%s %s</tspan>' % (c, '\u2190' if side == 'left' else '\u2192', html.escape(y)))
        out.append('<text x="%d" y="%d">%s</text>' % (ml, oy + mt - 8, ' '.join(legend)))
    out.append('</svg>')
    return '\n'.join(out)


# ------------------------------------------------------------------------------------------------------------------
# pages
# ------------------------------------------------------------------------------------------------------------------
_STYLE = '''<style>
body { font-family: sans-serif; margin: 1em 2em; }
table { border-collapse: collapse; } td, th { border: 1px solid #999; padding: 2px 6px; vertical-align: top; }
th { background: #eee; } td.cmd { font-family: monospace; font-size: 85%; }
td.pending { background: #ccc; } td.running { background: yellow; } td.done { background: lime; }
td.failed { background: red; color: white; } td.cancelled { background: #aaa; }
.failedbatch { color: red; } pre { background: #f6f6f6; padding: .5em; overflow-x: auto; }
</style>'''


def _page(title, body, refresh=None):
    meta = '<meta http-equiv="refresh" content="%d">' % refresh if refresh else ''
    return ('<!DOCTYPE html>\n<html><head><meta charset="utf-8">%s<title>%s</title>%s</head>\n<body>\n%s\n</body></html>\n'
            % (meta, html.escape(title), _STYLE, body))


def _statusCell(j, now):
    st = j.status
    if st == 'pending':
        txt = '(pending)'
    elif st == 'running':
        txt = hms(now - j.startedAt)
    elif st == 'cancelled':
        txt = '(cancelled)'
    else:
        txt = hms(j.duration)
    extra = ''
    if st == 'failed':
        extra = '<br><small>failed (exit status %s)</small>' % (exitText(j.exitStatus) if j.exitStatus is not None else 'unknown')
    elif st in ('running', 'done'):
        extra = '<br><small>%s</small>' % st
    return '<td class="status %s" data-status="%s">%s%s</td>' % (st, st, txt, extra)


def summaryPage(b):
    now = time.time()
    jobs = list(b.jobs)
    counts = {s: sum(1 for j in jobs if j.status == s) for s in ('pending', 'running', 'done', 'failed', 'cancelled')}
    used = sum(j.threads for j in jobs if j.status == 'running')
    h = ['<h1>Yade batch: %s</h1>' % html.escape(b.title)]
    if b.finishedAt:
        h.append('<p>Finished after %s, started %s.</p>' % (hms(b.finishedAt - b.startedAt), time.ctime(b.startedAt)))
    else:
        h.append('<p>Running for %s, since %s.</p>' % (hms(now - b.startedAt), time.ctime(b.startedAt)))
    h.append('<p>Pid %d</p>' % os.getpid())
    h.append('<p>%d slots available, %d used, %d free.</p>' % (b.slots, used, max(0, b.slots - used)))
    h.append('<p>Results database: <code>%s</code> (batch %s). <a href="/table">table</a> <a href="/script">script</a> '
             '<a href="/status.json">status.json</a></p>' % (html.escape(b.dbPath or ''), b.batchId))
    h.append('<h2>Jobs</h2>')
    line = '<p><b>%d</b> total, <b>%d</b> running, <b>%d</b> done' % (len(jobs), counts['running'], counts['done'])
    if counts['failed']:
        line += ', <b class="failedbatch">%d failed</b>' % counts['failed']
    if counts['pending']:
        line += ', <b>%d</b> pending' % counts['pending']
    if counts['cancelled']:
        line += ', <b>%d</b> cancelled' % counts['cancelled']
    h.append(line + '</p>')
    h.append('<table id="jobs"><tr><th>id</th><th>status</th><th>info</th><th>slots</th><th>plot</th><th>command</th></tr>')
    for j in jobs:
        snap = b.plotOf(j)
        if hasPlot(snap):
            plot = '<a href="/jobs/%d/"><img src="/jobs/%d/plot.svg" width="230" alt="plot of #%d"></a>' % (j.num, j.num, j.num)
        else:
            plot = '<small class="noplot">%s</small>' % _noPlot(j, short=True) if j.status != 'pending' else ''
        h.append('<tr id="job%d"><td><a href="/jobs/%d/">#%d %s</a><br><small><a href="/jobs/%d/log">log</a></small></td>%s'
                 '<td class="info">%s</td><td>%d</td><td>%s</td><td class="cmd">%s</td></tr>'
                 % (j.num, j.num, j.num, html.escape(j.description), j.num, _statusCell(j, now),
                    _infoCell(b, j, now), j.threads, plot, html.escape(j.command)))
    h.append('</table>')
    return _page('Yade batch: %s' % b.title, '\n'.join(h), b.refresh)


def _infoCell(b, j, now):
    info, detail = jobInfo(j.status, b.progressOf(j), j.reason, j.exitStatus, now)
    return html.escape(info) + ('<br><small class="detail">%s</small>' % html.escape(detail) if detail else '')


def _noPlot(j, short=False):
    """What the page says in place of a plot."""
    if j.status == 'pending':
        return '(pending)' if short else 'No plot data: the job has not started.'
    if j.status == 'running':
        return '(no plot data yet)' if short else ('No plot data yet: the job has not sent any rows of yade.plot.data '
                                                   '(it sends them every --plot-update seconds once it has some).')
    if short:
        return '(no plot data)'
    if j.status == 'failed' and not j.finalProgress:
        return 'No plot data: the job ended before its first report (%s).' % (j.reason or 'failed')
    return 'No plot data: the job left none (its yade.plot.data was empty, or had nothing to draw).'


def jobPage(b, j):
    now = time.time()
    h = ['<h1>#%d %s</h1>' % (j.num, html.escape(j.description)), '<p><a href="/">back to the batch</a></p>',
         '<table>%s<tr><th>info</th><td class="info">%s</td></tr><tr><th>slots</th><td>%d</td></tr>'
         '<tr><th>command</th><td class="cmd">%s</td></tr><tr><th>log</th><td><a href="/jobs/%d/log">%s</a></td></tr>'
         % (_statusCell(j, now).replace('<td', '<tr><th>status</th><td', 1).replace('</td>', '</td></tr>', 1),
            _infoCell(b, j, now), j.threads, html.escape(j.command), j.num, html.escape(j.log))]
    for k, v in j.params.items():
        h.append('<tr><th>%s</th><td>%s</td></tr>' % (html.escape(k), html.escape(v)))
    h.append('</table>')
    if j.status == 'running':
        h.append('<form method="post" action="/jobs/%d/stop"><button type="submit">Stop this job</button></form>' % j.num)
    if hasPlot(b.plotOf(j)):
        h.append('<h2>Plot</h2><img src="/jobs/%d/plot.svg" alt="plot of #%d">' % (j.num, j.num))
    else:
        h.append('<h2>Plot</h2><p class="noplot">%s</p>' % html.escape(_noPlot(j)))
    h.append('<h2>End of the log</h2><pre>%s</pre>' % html.escape(b.logTail(j, 40)))
    return _page('#%d %s' % (j.num, j.description), '\n'.join(h), b.refresh if j.status in ('pending', 'running') else None)


def _handler(batch):
    class Handler(BaseHTTPRequestHandler):
        server_version = 'yade-batch'

        def log_message(self, *a):  # no request log on the console
            pass

        def _send(self, code, body, ctype='text/html; charset=utf-8'):
            data = body.encode('utf-8') if isinstance(body, str) else body
            self.send_response(code)
            self.send_header('Content-Type', ctype)
            self.send_header('Content-Length', str(len(data)))
            self.send_header('Cache-Control', 'no-store')
            self.end_headers()
            if self.command != 'HEAD':
                self.wfile.write(data)

        def _job(self, parts):
            try:
                n = int(parts[1])
                return batch.jobs[n] if 0 <= n < len(batch.jobs) else None
            except (ValueError, IndexError):
                return None

        def do_HEAD(self):
            self.do_GET()

        def do_GET(self):
            batch.lastRequest = time.time()
            path = self.path.split('?', 1)[0]
            parts = [p for p in path.split('/') if p]
            try:
                if not parts:
                    return self._send(200, summaryPage(batch))
                if parts == ['status.json']:
                    return self._send(200, json.dumps(batch.statusDict(), indent=1), 'application/json')
                if parts == ['table'] and batch.tableFile:
                    return self._send(200, _readText(batch.tableFile), 'text/plain; charset=utf-8')
                if parts == ['script'] and batch.scriptFile:
                    return self._send(200, _readText(batch.scriptFile), 'text/plain; charset=utf-8')
                if parts[0] == 'jobs' and len(parts) >= 2:
                    j = self._job(parts)
                    if j is None:
                        return self._send(404, _page('Not found', '<p>No such job.</p>'))
                    what = parts[2] if len(parts) > 2 else ''
                    if what == '':
                        return self._send(200, jobPage(batch, j))
                    if what == 'log':
                        return self._send(200, _readText(j.log), 'text/plain; charset=utf-8')
                    if what == 'plot.svg':
                        svg = svgPlot(batch.plotOf(j), j.description)
                        if svg is None:
                            return self._send(404, _page('No plot', '<p>%s</p>' % html.escape(_noPlot(j))))
                        return self._send(200, svg, 'image/svg+xml')
                    if what == 'stop':
                        return self._send(200, _page('Stop #%d' % j.num, '<form method="post"><p>Stop job #%d (%s)? '
                                                     '<button type="submit">Stop</button></p></form>'
                                                     % (j.num, html.escape(j.description))))
                self._send(404, _page('Not found', '<p>No such page. <a href="/">The batch</a>.</p>'))
            except (BrokenPipeError, ConnectionResetError):
                pass

        def do_POST(self):
            batch.lastRequest = time.time()
            parts = [p for p in self.path.split('?', 1)[0].split('/') if p]
            j = self._job(parts) if len(parts) == 3 and parts[0] == 'jobs' and parts[2] == 'stop' else None
            if j is None:
                return self._send(404, _page('Not found', '<p>No such job.</p>'))
            batch.requestStop(j)
            self.send_response(303)
            self.send_header('Location', '/jobs/%d/' % j.num)
            self.send_header('Content-Length', '0')
            self.end_headers()
    return Handler


def _readText(path):
    try:
        with open(path, 'rb') as f:
            return f.read().decode('utf-8', 'replace')
    except OSError as e:
        return '(cannot read %s: %s)' % (path, e)


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    # on Linux SO_REUSEADDR still refuses a port another server listens on, and lets a new batch take 9080 again
    # while connections of the previous one linger in TIME_WAIT
    allow_reuse_address = True


def startServer(batch, first=PORT_FIRST, last=PORT_LAST):
    """Serve the batch's pages on 127.0.0.1 at the first free port in [first, last); returns (server, port) or
    (None, None) when every port is taken."""
    handler = _handler(batch)
    for port in range(first, last):
        try:
            srv = _Server(('127.0.0.1', port), handler)
        except OSError:
            continue
        t = threading.Thread(target=srv.serve_forever, kwargs={'poll_interval': 0.2}, name='yade-batch-http', daemon=True)
        t.start()
        return srv, port
    return None, None
