// `npm run bench:ui`: how the production build feels in a browser. Builds the site, serves it
// gzipped the way a static host does, and drives Debian's Chromium with Playwright: per lesson
// (and the lone Bézier curve embed) the page's own main-thread work per pointer move while a
// handle is dragged, dropped frames during that drag, the time until the lesson is interactive,
// and the bytes and requests of the first load. Prints a table with PASS/FAIL against the
// budgets and ratios to the "Primer on Bézier Curves" reference. A report, not a test: it exits
// 0 unless something crashed, and `npm test` never runs it. Method: tests/bench/README.md.
//
// Env: DIST (build folder; default a temporary one, removed afterwards), PORT (default: any
// free port), ROUNDS (measured drags per page, default 3), LOADS (cold loads per page, default 7),
// ONLY (comma-separated page names), PRIMER_DIR (a local rebuild of the Primer's cubic sketch, see
// README.md: measured as a reference row, and the embed's budget becomes its figure), TURNS (fresh
// loads each of the Primer and the embed, measured in turns, default 3).
import { chromium } from '@playwright/test';
import { spawnSync } from 'node:child_process';
import { createServer } from 'node:http';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, platform, release, tmpdir, totalmem } from 'node:os';
import { dirname, extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '../..');
const ownDist = !process.env.DIST;
const dist = resolve(process.env.DIST ?? mkdtempSync(join(tmpdir(), 'spline-lab-ui-bench-')));
const rounds = Math.max(1, Number(process.env.ROUNDS ?? 3));
const turns = Math.max(1, Number(process.env.TURNS ?? 3));
const only = process.env.ONLY?.split(',').filter(Boolean);
/** The report's lines, for RESULTS.md. */
const report = [];

const MOVES = 200;
const WARMUP_MOVES = 40;
// Cold loads vary by ±100 ms from one to the next on this machine, and the median of 3 moved by
// ±50 ms from run to run (the same build's Catmull-Rom at 1920×1080: 289 and 330 ms): 7 by default.
const LOADS = Math.max(1, Number(process.env.LOADS ?? 7));
const DROPPED_FRAME_MS = 20;

/** The reference: the Primer's cubic Bézier sketch, measured the same way (the issue's figures). */
const PRIMER = { msPerMove: 0.45, kb: 284, requests: 42, loadMs: 1000 };
/** A local rebuild of that sketch (README.md, "The Primer on this machine"): its folder and page. */
const primerDir = process.env.PRIMER_DIR ? resolve(process.env.PRIMER_DIR) : null;
const PRIMER_PAGE = process.env.PRIMER_PAGE ?? 'cubic.html';
const BUDGET = { lessonMsPerMove: 1.5, embedMsPerMove: 0.5, kb: 250, requests: 10, interactiveMs: 300 };
/** The lessons where the curve, matrices, coefficients and blending plot all follow the drag. */
const HEAVIEST = ['hermite', 'catmull-rom', 'bezier'];

const LESSONS = ['drawing', 'representations', 'degree', 'lagrange', 'hermite', 'continuity', 'catmull-rom', 'bezier', 'bspline', 'compare'];
/**
 * A laptop, and a classroom projector. Maths out of sight waits during a drag, so at 1280×800
 * part of a lesson's maths costs nothing; at 1920×1080 more of it is in sight and follows the
 * drag. The heaviest lessons are measured at both, and each size has to meet the budget.
 */
const LAPTOP = { width: 1280, height: 800 };
const PROJECTOR = { width: 1920, height: 1080 };
const pages = [
  ...LESSONS.map((id) => ({ name: id, lesson: id, path: `index.html#/${id}`, kind: 'lesson', viewport: LAPTOP })),
  ...HEAVIEST.map((id) => ({ name: `${id} @1920`, lesson: id, path: `index.html#/${id}`, kind: 'lesson', viewport: PROJECTOR })),
  { name: 'embed bezier curve', lesson: 'bezier', path: 'embed.html#/bezier?views=curve', kind: 'embed', viewport: LAPTOP },
].filter((p) => !only || only.includes(p.name) || only.includes(p.lesson));

const chromiumArgs = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

// ---- build: the project's own "build" script, each `vite build` pointed at our folder --------
const buildScript = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')).scripts.build;
// Vite empties only folders inside the project, so start from an empty one: no stale files served.
rmSync(dist, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });
const built = spawnSync('sh', ['-c', buildScript.replace(/\bvite build\b/g, `vite build --logLevel warn --outDir '${dist}'`)], {
  cwd: root,
  stdio: 'inherit',
  env: { ...process.env, PATH: `${join(root, 'node_modules', '.bin')}:${process.env.PATH}` },
});
if (built.status !== 0) throw new Error(`the build failed (${buildScript})`);

// ---- a static host: gzip for text, as GitHub Pages or nginx with `gzip on` send it ----------
const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml', '.json': 'application/json', '.png': 'image/png',
  '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf',
};
const COMPRESSIBLE = new Set(['.html', '.js', '.css', '.svg', '.json', '.ttf']);
const gzipCache = new Map();
/** The hand-written SVG page of the floor row (svg-floor.html), served from this folder. */
const FLOOR_FILES = new Set(['/svg-floor.html', '/svg-floor.js']);
/** What the browser asked for since the last reset: [path, bytes of body sent]. */
let served = [];
const server = createServer((req, res) => {
  const url = new URL(req.url ?? '/', 'http://x');
  let rel = decodeURIComponent(url.pathname);
  if (rel.endsWith('/')) rel += 'index.html';
  if (FLOOR_FILES.has(rel)) {
    res.writeHead(200, { 'content-type': TYPES[extname(rel)], 'cache-control': 'no-store' });
    res.end(readFileSync(join(here, rel.slice(1))));
    return;
  }
  if (primerDir && rel.startsWith('/primer/')) {
    const file = normalize(join(primerDir, rel.slice('/primer/'.length)));
    if (!file.startsWith(primerDir) || !statSync(file, { throwIfNoEntry: false })?.isFile()) return res.writeHead(404).end();
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
    res.end(readFileSync(file));
    return;
  }
  if (rel === '/blank.html') {
    res.writeHead(200, { 'content-type': TYPES['.html'], 'cache-control': 'no-store' });
    res.end('<!doctype html><title>blank</title><body style="height:100vh;margin:0"></body>');
    return;
  }
  const file = normalize(join(dist, rel));
  if (!file.startsWith(dist) || !statSync(file, { throwIfNoEntry: false })?.isFile()) {
    res.writeHead(404).end();
    return;
  }
  const ext = extname(file);
  let body = readFileSync(file);
  const headers = { 'content-type': TYPES[ext] ?? 'application/octet-stream', 'cache-control': 'no-store' };
  if (COMPRESSIBLE.has(ext) && /\bgzip\b/.test(String(req.headers['accept-encoding']))) {
    if (!gzipCache.has(file)) gzipCache.set(file, gzipSync(body, { level: 9 }));
    body = gzipCache.get(file);
    headers['content-encoding'] = 'gzip';
    headers.vary = 'accept-encoding';
  }
  headers['content-length'] = String(body.length);
  served.push([rel, body.length]);
  res.writeHead(200, headers).end(body);
});
await new Promise((ok) => server.listen(Number(process.env.PORT ?? 0), '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}/`;

// ---- the browser -------------------------------------------------------------------------
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });

/**
 * Injected before any page script. "Interactive" is the first animation frame after the curve
 * view's first handle exists. The shell typesets every view of the first screen in that same
 * task (the store's first flush); the bench checks that every panel in the viewport has content
 * at that moment, and that every formula block on the screen is typeset. Panels below the
 * first screen (and formulas below it in a panel reaching past it) carry aria-busy and are typeset in the next
 * tasks, one view each: "complete" is when the last one is, and "longest task" is the longest
 * main-thread task between interactive and complete (a drag started then waits at most that).
 */
function watchInteractive() {
  const tasks = [];
  new PerformanceObserver((list) => tasks.push(...list.getEntries())).observe({ type: 'longtask', buffered: true });
  // The frame that first shows the first screen holds the first render's task, so it is a long
  // animation frame (over 50 ms), and its entry says when its rendering ended: "painted".
  // Observed, it has Blink time every frame's scripts: it stops once found, before the drag.
  const frames = [];
  const findPainted = () => {
    const ms = window.__interactive?.ms;
    const shown = ms === undefined ? undefined : frames.find((f) => f.renderStart <= ms && ms <= f.startTime + f.duration);
    if (!shown) return;
    window.__painted = shown.startTime + shown.duration;
    frameObserver.disconnect();
  };
  const frameObserver = new PerformanceObserver((list) => {
    frames.push(...list.getEntries());
    findPainted();
  });
  frameObserver.observe({ type: 'long-animation-frame', buffered: true });
  const check = () => {
    const handle = document.querySelector('[data-view="curve"] .handle');
    if (!handle) return false;
    observer.disconnect();
    const inView = (p) => { const r = p.getBoundingClientRect(); return r.bottom > 0 && r.top < innerHeight; };
    const panels = [...document.querySelectorAll('[data-view]')].filter((p) => !p.hidden && inView(p));
    const empty = panels.filter((p) => p.childElementCount <= 1 || (p.textContent ?? '').trim().length === 0 && !p.querySelector('svg path[d]')).map((p) => p.dataset.view);
    // A panel reaching below the screen typesets only the formulas on it: each of those must be there.
    for (const p of panels) for (const f of p.querySelectorAll('.tex')) if (inView(f) && !f.querySelector('.katex')) empty.push(`a formula of ${p.dataset.view}`);
    requestAnimationFrame(() => {
      const ms = performance.now();
      window.__interactive = { ms, empty };
      findPainted();
      const done = () => {
        if (document.querySelector('[data-view][aria-busy]')) return setTimeout(done, 5);
        const completeMs = performance.now();
        // Long tasks (≥ 50 ms) are reported after they end: give the observer a frame.
        requestAnimationFrame(() => {
          const during = tasks.filter((t) => t.startTime + t.duration > ms && t.startTime < completeMs);
          window.__complete = { completeMs, longestTaskMs: Math.max(0, ...during.map((t) => t.duration)) };
          // Not found a second later (no long frame): printed as "–" rather than waited for.
          setTimeout(() => {
            window.__painted ??= NaN;
            frameObserver.disconnect();
          }, 1000);
        });
      };
      done();
    });
    return true;
  };
  const observer = new MutationObserver(check);
  observer.observe(document, { childList: true, subtree: true });
  document.fonts.ready.then(() => (window.__fontsMs = performance.now()));
}

/** The path of a realistic drag: two slow back-and-forth sweeps with a little vertical wobble. */
function dragPath(x0, y0, moves) {
  return Array.from({ length: moves }, (_, i) => {
    const phase = (2 * Math.PI * (i + 1)) / (moves / 2);
    return [x0 + 70 * Math.sin(phase), y0 + 25 * Math.sin(2 * phase) - 10 * (1 - Math.cos(phase))];
  });
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
/** The medians of drags' figures (measureDrag), one per kind of work. */
const medians = (runs) => Object.fromEntries(['work', 'script', 'style', 'layout', 'task', 'cpu'].map((k) => [k, median(runs.map((r) => r[k]))]));

async function measureLoad(page) {
  const context = await browser.newContext({ viewport: page.viewport });
  const tab = await context.newPage();
  const errors = [];
  tab.on('pageerror', (e) => errors.push(e.message));
  tab.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await tab.addInitScript(watchInteractive);
  served = [];
  await tab.goto(base + page.path, { waitUntil: 'networkidle' });
  await tab.waitForFunction(() => window.__interactive && window.__painted !== undefined && window.__complete && window.__fontsMs !== undefined);
  const info = await tab.evaluate(() => ({ ...window.__interactive, ...window.__complete, paintedMs: window.__painted, fontsMs: window.__fontsMs }));
  const requests = served.length;
  const bytes = served.reduce((s, [, b]) => s + b, 0);
  const files = served.map(([f, b]) => `${f} ${(b / 1024).toFixed(1)}`);
  return { context, tab, info, requests, bytes, files, errors };
}

/**
 * Page work of `moves` awaited pointer moves along the path, from CDP's cumulative metrics; with
 * `logFrames`, the frame intervals too, from a requestAnimationFrame logger. The logger's own
 * script (about 0.08 ms per move on the svg floor page) is the bench's, not the page's: rounds
 * that measure work run without it.
 */
async function measureDrag(tab, cdp, path, logFrames = false) {
  const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  if (logFrames) {
    await tab.evaluate(() => {
      window.__frames = [];
      const log = (now) => {
        window.__frames.push(now);
        window.__rafLogger = requestAnimationFrame(log);
      };
      window.__rafLogger = requestAnimationFrame(log);
    });
  }
  const before = await metrics();
  for (const [x, y] of path) await tab.mouse.move(x, y);
  // Let the frame that renders the last move happen before reading the counters.
  await tab.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  const after = await metrics();
  const d = (name) => ((after[name] - before[name]) * 1000) / path.length;
  const work = {
    script: d('ScriptDuration'),
    style: d('RecalcStyleDuration'),
    layout: d('LayoutDuration'),
    task: d('TaskDuration'),
    cpu: d('ThreadTime'),
    work: d('ScriptDuration') + d('RecalcStyleDuration') + d('LayoutDuration'),
  };
  if (!logFrames) return work;
  const frames = await tab.evaluate(() => {
    cancelAnimationFrame(window.__rafLogger);
    return window.__frames;
  });
  const intervals = frames.slice(1).map((t, i) => t - frames[i]);
  return { ...work, frames: frames.length, dropped: intervals.filter((x) => x > DROPPED_FRAME_MS).length, worstFrameMs: Math.max(0, ...intervals) };
}

/** `rounds` drags along the path for the page's work, then one more for its frames (see measureDrag). */
async function measureRounds(tab, cdp, path) {
  const runs = [];
  for (let r = 0; r < rounds; r++) runs.push(await measureDrag(tab, cdp, path));
  const framed = await measureDrag(tab, cdp, path, true);
  return { runs, framed };
}

async function measureBlank() {
  const tab = await browser.newPage({ viewport: LAPTOP });
  await tab.goto(`${base}blank.html`);
  const cdp = await tab.context().newCDPSession(tab);
  await cdp.send('Performance.enable');
  await tab.mouse.move(600, 400);
  await tab.mouse.down();
  const measured = await measureRounds(tab, cdp, dragPath(600, 400, MOVES));
  await tab.mouse.up();
  await tab.close();
  return measured;
}

/**
 * Measured drags from (x0, y0) (measureRounds), after a warm-up drag; `beforeLift` runs with
 * the pointer still down, after the measured rounds.
 */
async function dragFrom(tab, x0, y0, beforeLift = async () => {}) {
  const cdp = await tab.context().newCDPSession(tab);
  await cdp.send('Performance.enable');
  await tab.mouse.move(x0, y0);
  await tab.mouse.down();
  // A short warm-up drag, so the measured rounds see compiled code as a student's second move does.
  for (const [x, y] of dragPath(x0, y0, WARMUP_MOVES)) await tab.mouse.move(x, y);
  const measured = await measureRounds(tab, cdp, dragPath(x0, y0, MOVES));
  await beforeLift();
  await tab.mouse.up();
  return measured;
}

/** Measured drags of the curve view's first handle (dragFrom). */
async function dragFirstHandle(tab) {
  const dot = tab.locator('[data-view="curve"] .handle .handle-dot').first();
  await dot.scrollIntoViewIfNeeded();
  const box = await dot.boundingBox();
  return dragFrom(tab, box.x + box.width / 2, box.y + box.height / 2);
}

/**
 * The same drag on the hand-written SVG page: what the embed's DOM changes cost with no app
 * around them. Its cold loads, measured as a lesson's are, are the browser's own cost of
 * opening a page on this machine (a new renderer, the navigation, the first frame).
 */
async function measureFloor() {
  const loads = [];
  for (let i = 0; i < LOADS; i++) {
    const load = await measureLoad({ path: 'svg-floor.html', viewport: LAPTOP });
    loads.push(load.info.ms);
    await load.context.close();
  }
  const tab = await browser.newPage({ viewport: LAPTOP });
  await tab.goto(`${base}svg-floor.html`);
  const measured = await dragFirstHandle(tab);
  await tab.close();
  return { ...measured, interactiveMs: median(loads) };
}

/**
 * The Primer's cubic sketch, rebuilt locally (PRIMER_DIR), dragged as the embed is: its first
 * control point, which its own API places on the canvas. Null without a rebuild. The drag must
 * move the point, or the figure would be of a page that did nothing.
 */
async function measurePrimer() {
  if (!primerDir) return null;
  const tab = await browser.newPage({ viewport: LAPTOP });
  await tab.goto(`${base}primer/${PRIMER_PAGE}`);
  await tab.waitForFunction(() => document.querySelector('graphics-element')?.apiInstance?.movable?.length > 0);
  await tab.waitForTimeout(300);
  const point = () => tab.evaluate(() => {
    const sketch = document.querySelector('graphics-element');
    const canvas = sketch.shadowRoot.querySelector('canvas');
    const p = sketch.apiInstance.movable[0];
    return [canvas.offsetLeft + p.x - scrollX, canvas.offsetTop + p.y - scrollY];
  });
  const [x0, y0] = await point();
  let followed = [0, 0];
  const measured = await dragFrom(tab, x0, y0, async () => {
    await tab.mouse.move(x0 + 40, y0 + 15);
    await tab.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    const [x1, y1] = await point();
    followed = [x1 - x0, y1 - y0];
  });
  await tab.close();
  if (Math.hypot(followed[0] - 40, followed[1] - 15) > 2) throw new Error(`the Primer's point did not follow the drag (${followed.join(', ')} for 40, 15)`);
  return measured;
}

async function measurePage(page) {
  const loads = [];
  for (let i = 0; i < LOADS; i++) {
    const load = await measureLoad(page);
    loads.push(load);
    if (i < LOADS - 1) await load.context.close();
  }
  const { context, tab, errors } = loads[loads.length - 1];
  const id = await tab.locator('[data-view="curve"] .handle').first().getAttribute('data-id');
  const { runs, framed } = await dragFirstHandle(tab);
  const moved = await tab.evaluate(() => document.querySelector('[data-view="curve"] .handle')?.getAttribute('aria-valuetext'));
  await context.close();
  return {
    ...page,
    handle: id,
    moved,
    runs,
    ...medians(runs),
    dropped: framed.dropped,
    worstFrameMs: framed.worstFrameMs,
    frames: framed.frames,
    interactiveMs: median(loads.map((l) => l.info.ms)),
    paintedMs: median(loads.map((l) => l.info.paintedMs).filter(Number.isFinite)) ?? null,
    fontsMs: median(loads.map((l) => l.info.fontsMs)),
    completeMs: median(loads.map((l) => l.info.completeMs)),
    longestTaskMs: median(loads.map((l) => l.info.longestTaskMs)),
    empty: loads[0].info.empty,
    kb: loads[0].bytes / 1024,
    requests: loads[0].requests,
    files: loads[0].files,
    errors,
  };
}

/** One fresh load of a page and the drag of its first handle (as measurePage's last load is dragged). */
async function dragFreshLoad(page) {
  const { context, tab } = await measureLoad(page);
  const measured = await dragFirstHandle(tab);
  await context.close();
  return measured;
}

/**
 * The embed and the Primer in turns: `turns` fresh loads of each, one after the other, so the
 * two are measured on the same machine at the same moment. Measured minutes apart (the Primer
 * first, the embed last), their ratio went from 0.84 to 1.33 between runs of one build, with
 * the load on the machine. The embed's figure is the median of its turns' drags and its first
 * load's (measurePage), the Primer's that of its turns.
 */
async function measureInTurns(embed) {
  const primerRuns = [];
  const embedRuns = [...embed.runs];
  let primerFramed = null;
  for (let i = 0; i < turns; i++) {
    const primer = await measurePrimer();
    primerRuns.push(...primer.runs);
    primerFramed ??= primer.framed;
    if (i > 0) embedRuns.push(...(await dragFreshLoad(embed)).runs);
  }
  return { primer: { runs: primerRuns, framed: primerFramed }, embed: { ...embed, runs: embedRuns, ...medians(embedRuns) } };
}

// ---- run and report ------------------------------------------------------------------------
const pad = (s, n) => String(s).padEnd(n);
const padL = (s, n) => String(s).padStart(n);
const fmt = (x, d = 2) => x.toFixed(d);
const verdict = (ok) => (ok ? 'PASS' : 'FAIL');

try {
  const version = browser.version();
  // Everything printed from here on is the report, and a full run records it in RESULTS.md.
  const print = console.log;
  console.log = (...args) => {
    report.push(args.join(' '));
    print(...args);
  };
  console.log(`Spline Lab UI bench — Chromium ${version}, ${MOVES} awaited pointer moves × ${rounds} rounds per page for the work (median) and 1 more for the frames, ${LOADS} cold loads (median)${primerDir ? `; the embed and the Primer in ${turns} turns of a fresh load each` : ''}`);
  console.log(`${cpus().length} × ${cpus()[0]?.model ?? 'unknown CPU'}, load average ${loadavg().map((x) => x.toFixed(1)).join(' ')} at the start\n`);
  const blank = await measureBlank();
  const floor = await measureFloor();
  let primer = null;
  const results = [];
  for (const page of pages) {
    process.stdout.write(`  ${page.name} …`);
    let r = await measurePage(page);
    if (page.kind === 'embed' && primerDir) ({ primer, embed: r } = await measureInTurns(r));
    results.push(r);
    process.stdout.write(` ${fmt(r.work)} ms/move\n`);
  }
  // Without the embed in the run, the Primer is measured once, for the ratios.
  if (primerDir && !primer) primer = await measurePrimer();

  const head = ['page', 'work ms/move', 'script', 'style', 'layout', 'task', 'cpu', 'work@cpu', 'frames', 'dropped', 'worst ms', 'interactive ms', 'painted', 'complete ms', 'long task ms', 'fonts ms', 'KB gz', 'requests'];
  const widths = [20, 12, 7, 6, 7, 6, 6, 9, 7, 8, 9, 15, 8, 12, 13, 9, 7, 9];
  // Wall-clock durations stretch when other programs hold the CPU; ThreadTime does not. Scaling
  // the page's work by cpu/task estimates what it would be on an idle machine.
  const atCpu = (r) => (r.task > 0 ? (r.work * r.cpu) / r.task : r.work);
  /** A load whose first frame was not found (no long frame) has no painted figure. */
  const paintedText = (r) => (r.paintedMs === null ? '–' : fmt(r.paintedMs, 0));
  const row = (cells) => cells.map((c, i) => (i === 0 ? pad(c, widths[i]) : padL(c, widths[i]))).join(' ');
  console.log(`\n${row(head)}`);
  /** A reference page's row: the medians of its drags, and no load figures. */
  const referenceRow = (label, { runs, framed, interactiveMs }) => {
    const m = medians(runs);
    console.log(row([label, fmt(m.work), fmt(m.script), fmt(m.style), fmt(m.layout), fmt(m.task), fmt(m.cpu), fmt(atCpu(m)), framed.frames, framed.dropped, fmt(framed.worstFrameMs, 1), interactiveMs === undefined ? '' : fmt(interactiveMs, 0), '', '', '', '', '', '']));
    return m;
  };
  const empty = referenceRow('(empty page)', blank);
  const floorRow = referenceRow('(svg floor)', floor);
  const primerRow = primer && referenceRow('(Primer, local)', primer);
  /** The Primer's work per move for the ratios: as measured here when it was, else the issue's figure. */
  const primerMs = primerRow?.work ?? PRIMER.msPerMove;
  /** The embed's budget: "no more than the reference", the Primer as measured here when it was. */
  const embedBudget = primerRow ? { ms: primerRow.work, of: `the Primer measured here, in ${turns} turns with the embed` } : { ms: BUDGET.embedMsPerMove, of: `the issue's figure; Primer ${PRIMER.msPerMove}` };
  for (const r of results) {
    console.log(row([r.name, fmt(r.work), fmt(r.script), fmt(r.style), fmt(r.layout), fmt(r.task), fmt(r.cpu), fmt(atCpu(r)), r.frames, r.dropped, fmt(r.worstFrameMs, 1), fmt(r.interactiveMs, 0), paintedText(r), fmt(r.completeMs, 0), fmt(r.longestTaskMs, 0), fmt(r.fontsMs, 0), fmt(r.kb, 1), r.requests]));
  }

  const heavy = results.filter((r) => r.kind === 'lesson' && HEAVIEST.includes(r.lesson)).sort((a, b) => b.work - a.work)[0];
  if (heavy) console.log(`\nHeaviest of ${HEAVIEST.join(', ')} at either size: ${heavy.name}, ${fmt(heavy.work)} ms/move (${fmt(atCpu(heavy))} at cpu).`);
  console.log(`The empty page is the floor: the browser's own cost of a pointer move (task ${fmt(empty.task)} ms), reported, not budgeted.`);
  console.log(`The svg floor is the embed's DOM changes made by hand on a bare page (svg-floor.html): ${fmt(floorRow.work)} ms/move, ${fmt(floorRow.work / primerMs)}× the Primer${primerRow ? ' measured here' : ''}, which draws on a canvas.`);
  console.log(`That bare page is interactive at ${fmt(floor.interactiveMs, 0)} ms: opening any page costs that here, and a lesson's interactive time above it is the lesson's.`);

  console.log('\nBudgets');
  const failures = [];
  const check = (label, ok, detail) => {
    console.log(`  ${verdict(ok)}  ${label}: ${detail}`);
    if (!ok) failures.push(label);
  };
  for (const r of results) {
    if (r.kind === 'embed') {
      check(`${r.name} page work`, r.work <= embedBudget.ms, `${fmt(r.work)} ms/move ≤ ${fmt(embedBudget.ms)} (${embedBudget.of}): ratio ${fmt(r.work / embedBudget.ms)}×`);
    } else {
      const tag = HEAVIEST.includes(r.lesson) ? ' (heaviest)' : '';
      check(`${r.name}${tag} page work`, r.work <= BUDGET.lessonMsPerMove, `${fmt(r.work)} ms/move ≤ ${BUDGET.lessonMsPerMove} (ratio to Primer ${fmt(r.work / primerMs)}×${primerRow ? ', measured here' : ''})`);
    }
    check(`${r.name} dropped frames`, r.dropped === 0, `${r.dropped} frame intervals > ${DROPPED_FRAME_MS} ms (worst ${fmt(r.worstFrameMs, 1)} ms)`);
    check(`${r.name} first load`, r.kb <= BUDGET.kb && r.requests <= BUDGET.requests, `${fmt(r.kb, 1)} KB gzip in ${r.requests} requests ≤ ${BUDGET.kb} KB in ${BUDGET.requests} (Primer ${PRIMER.kb} KB / ${PRIMER.requests}: ratio ${fmt(r.kb / PRIMER.kb)}× bytes, ${fmt(r.requests / PRIMER.requests)}× requests)`);
    check(`${r.name} interactive`, r.interactiveMs <= BUDGET.interactiveMs, `${fmt(r.interactiveMs, 0)} ms ≤ ${BUDGET.interactiveMs} (Primer ~${PRIMER.loadMs} ms: ratio ${fmt(r.interactiveMs / PRIMER.loadMs)}×), that first screen painted at ${paintedText(r)} ms; every panel typeset at ${fmt(r.completeMs, 0)} ms, longest task meanwhile ${fmt(r.longestTaskMs, 0)} ms`);
  }
  const problems = results.filter((r) => r.errors.length || r.empty.length || !r.moved);
  for (const r of problems) {
    const notes = [...r.errors.map((e) => `error: ${e}`), ...(r.empty.length ? [`panels empty when interactive: ${r.empty.join(', ')}`] : []), ...(r.moved ? [] : ['the dragged handle was gone afterwards'])];
    console.log(`  NOTE ${r.name}: ${notes.join('; ')}`);
  }
  if (process.env.VERBOSE) for (const r of results) console.log(`\n${r.name} (dragged ${r.handle}, now ${r.moved}):\n  ${r.files.join('\n  ')}`);
  console.log(`\nLoad average at the end: ${loadavg().map((x) => x.toFixed(1)).join(' ')} (other work on the machine inflates every figure).`);
  console.log(`\nSUMMARY ${failures.length ? `${failures.length} budget(s) failed: ${failures.join('; ')}` : 'every budget passes'}`);
  if (only) console.log(`\n(ONLY=${only.join(',')}: a partial run, so RESULTS.md keeps the last full run.)`);
  else {
    const when = new Date().toISOString().replace('T', ' ').slice(0, 16);
    const machine = `${cpus().length} × ${cpus()[0]?.model ?? 'unknown CPU'}, ${Math.round(totalmem() / 2 ** 30)} GiB, ${platform()} ${release()}, Node ${process.version}`;
    writeFileSync(join(here, 'RESULTS.md'), `# UI benchmark: the latest full run\n\nWritten by \`npm run bench:ui\` on ${when} UTC, on ${machine}. How to read it: README.md in this folder.\n\n\`\`\`\n${report.join('\n')}\n\`\`\`\n`);
  }
} finally {
  await browser.close();
  server.close();
  if (ownDist) rmSync(dist, { recursive: true, force: true });
}
