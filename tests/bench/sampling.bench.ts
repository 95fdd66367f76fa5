/**
 * Sampling throughput: Spline Lab's core vs three.js and bezier-js. Run with `npm run bench`
 * (tests/bench/run.mjs bundles this file and runs it with node). See tests/bench/README.md.
 *
 * Without arguments this is the orchestrator: it runs every curve group in a fresh child
 * process (`--group <name>`), so each library's hot call sites see one curve class only and
 * no group inherits another's JIT state or garbage, then prints one table.
 */
import { spawnSync } from 'node:child_process';
import { arch, availableParallelism, cpus, platform } from 'node:os';
import { cubicCoefficients, samplePiecewise, sampleCubic } from '../../src/core/index';
import { CatmullRomCurve3, CubicBezierCurve, CubicBezierCurve3, SplineCurve, Vector2, Vector3 } from 'three';
// @ts-ignore -- bezier-js ships no type declarations; the shape it is used with is typed below.
import { Bezier as UntypedBezier } from 'bezier-js';

interface BezierJsPoint { x: number; y: number; z?: number; t?: number }
interface BezierJs { _lut: BezierJsPoint[]; getLUT(steps: number): BezierJsPoint[] }
const Bezier = UntypedBezier as new (points: BezierJsPoint[]) => BezierJs;

// ---------------------------------------------------------------------------------------
// Settings. 50 cases × (WARMUP_MS + ROUNDS × ROUND_MS) ≈ 20 s on a 2-core machine.

const COUNTS = [10, 100, 1_000, 10_000, 100_000];
const WARMUP_MS = 100;
const ROUNDS = 11;
const ROUND_MS = 25;
const TARGET = 3; // the goal: ours ≥ 3× the faster peer …
const TARGET_FROM = 1_000; // … from 1 000 samples up
const RESULT_TAG = 'BENCH_RESULT ';

type Family = 'bezier' | 'catmull-rom';
type Lib = 'ours' | 'three' | 'bezier-js';
const LIBS: readonly Lib[] = ['ours', 'three', 'bezier-js'];

interface Group { name: string; family: Family; dim: 2 | 3 }
const GROUPS: readonly Group[] = [
  { name: 'bezier-2d', family: 'bezier', dim: 2 },
  { name: 'bezier-3d', family: 'bezier', dim: 3 },
  { name: 'catmull-rom-2d', family: 'catmull-rom', dim: 2 },
  { name: 'catmull-rom-3d', family: 'catmull-rom', dim: 3 },
];

// ---------------------------------------------------------------------------------------
// Input curves (fixed, non-degenerate, not axis-aligned).

const BEZIER_POINTS: number[][] = [
  [12.5, -3.25, 4.0],
  [47.75, 88.5, -21.125],
  [131.0, 97.25, 36.5],
  [163.5, 8.75, -7.75],
];

/** 8 control points of an open Catmull-Rom curve. */
const SPLINE_POINTS: number[][] = Array.from({ length: 8 }, (_, i) => [
  i * 23.5 + 7 * Math.sin(1.7 * i),
  40 * Math.cos(1.3 * i) + 3 * i,
  25 * Math.sin(0.7 * i + 0.4),
]);

/**
 * How the missing neighbours p₋₁ and pₙ of an open curve are made, to match each peer:
 * three's SplineCurve (2D) repeats the end point; CatmullRomCurve3 (3D) extrapolates it,
 * p₋₁ = 2p₀ − p₁ ("extrapolate first point" in its getPoint). Either way the cost is the same.
 */
type Ends = 'duplicate' | 'reflect';

// ---------------------------------------------------------------------------------------
// The measured operations. Each returns one number read from its result (a "sink") so no
// work can be dropped as dead code; inputs are built once, outputs as each API allows.

type Op = () => number;

function oursBezier(points: readonly number[][], dim: number, count: number): Op {
  // Our API writes into a caller-owned buffer, which a drag handler reuses every frame.
  const out = new Float64Array(count * dim);
  const mid = (count >> 1) * dim;
  const [p0, p1, p2, p3] = points as [number[], number[], number[], number[]];
  return () => {
    // Coefficients are part of every timed iteration (the control points may have moved).
    const coefficients: number[][] = [];
    for (let k = 0; k < dim; k++) {
      coefficients.push(cubicCoefficients('bezier', [p0[k]!, p1[k]!, p2[k]!, p3[k]!]));
    }
    const r = sampleCubic(coefficients, count, out);
    return r[mid]! + r[count * dim - 1]!;
  };
}

function catmullRomSegments(points: readonly number[][], dim: number, ends: Ends): number[][][] {
  const n = points.length;
  const segments: number[][][] = [];
  for (let i = 0; i + 1 < n; i++) {
    const segment: number[][] = [];
    for (let k = 0; k < dim; k++) {
      const first = points[0]![k]!, last = points[n - 1]![k]!;
      const before = i > 0 ? points[i - 1]![k]! : ends === 'duplicate' ? first : 2 * first - points[1]![k]!;
      const after = i + 2 < n ? points[i + 2]![k]! : ends === 'duplicate' ? last : 2 * last - points[n - 2]![k]!;
      segment.push(cubicCoefficients('catmull-rom', [before, points[i]![k]!, points[i + 1]![k]!, after]));
    }
    segments.push(segment);
  }
  return segments;
}

function oursCatmullRom(points: readonly number[][], dim: number, count: number, ends: Ends): Op {
  const out = new Float64Array(count * dim);
  const mid = (count >> 1) * dim;
  return () => {
    // Segment coefficients are rebuilt in every timed iteration, like three does per point.
    const r = samplePiecewise(catmullRomSegments(points, dim, ends), count, out);
    return r[mid]! + r[count * dim - 1]!;
  };
}

const vec2 = (p: readonly number[]) => new Vector2(p[0], p[1]);
const vec3 = (p: readonly number[]) => new Vector3(p[0], p[1], p[2]);

function threeCurve(family: Family, dim: 2 | 3) {
  if (family === 'bezier') {
    const [a, b, c, d] = BEZIER_POINTS as [number[], number[], number[], number[]];
    return dim === 2
      ? new CubicBezierCurve(vec2(a), vec2(b), vec2(c), vec2(d))
      : new CubicBezierCurve3(vec3(a), vec3(b), vec3(c), vec3(d));
  }
  // three's 2D Catmull-Rom is SplineCurve (uniform, tension ½, ends repeated); the 3D one
  // is CatmullRomCurve3 with the uniform 'catmullrom' type and tension ½ (not the default
  // 'centripetal', which is a different, costlier curve).
  return dim === 2
    ? new SplineCurve(SPLINE_POINTS.map(vec2))
    : new CatmullRomCurve3(SPLINE_POINTS.map(vec3), false, 'catmullrom', 0.5);
}

function threeOp(family: Family, dim: 2 | 3, count: number): Op {
  const curve = threeCurve(family, dim);
  const mid = count >> 1;
  // getPoints(divisions) returns divisions + 1 points, each a new Vector2/Vector3.
  return () => {
    const pts = curve.getPoints(count - 1);
    return pts[mid]!.x + pts[count - 1]!.y;
  };
}

function bezierJsOp(dim: 2 | 3, count: number): Op {
  const curve = new Bezier(
    BEZIER_POINTS.map((p) => (dim === 2 ? { x: p[0]!, y: p[1]! } : { x: p[0]!, y: p[1]!, z: p[2]! })),
  );
  const mid = count >> 1;
  return () => {
    // Cache: getLUT(steps) returns this._lut untouched when it already holds steps + 1 points
    // (node_modules/bezier-js/src/bezier.js, getLUT). We empty `_lut` before each call, which
    // is exactly the state getLUT itself puts it in on a miss (`this._lut = []`), so every
    // call really evaluates all points, and the constructor (align, derive, …) stays out of
    // the timing, as it does for three. verify()'s coordinate digest still runs: it is part
    // of every getLUT call. getLUT(steps) yields steps + 1 points, so steps = count − 1.
    curve._lut = [];
    const lut = curve.getLUT(count - 1);
    return lut[mid]!.x + lut[count - 1]!.y;
  };
}

function makeOps(group: Group, count: number): Partial<Record<Lib, Op>> {
  const { family, dim } = group;
  if (family === 'bezier') {
    return {
      ours: oursBezier(BEZIER_POINTS, dim, count),
      three: threeOp(family, dim, count),
      'bezier-js': bezierJsOp(dim, count),
    };
  }
  return {
    ours: oursCatmullRom(SPLINE_POINTS, dim, count, dim === 2 ? 'duplicate' : 'reflect'),
    three: threeOp(family, dim, count),
  };
}

// ---------------------------------------------------------------------------------------
// Agreement check: the libraries must compute the same points, or the race means nothing.

function interleaved(family: Family, group: Group, lib: Lib, count: number): number[] {
  const { dim } = group;
  if (lib === 'ours') {
    const r =
      family === 'bezier'
        ? sampleCubic(
            Array.from({ length: dim }, (_, k) =>
              cubicCoefficients('bezier', BEZIER_POINTS.map((p) => p[k]!)),
            ),
            count,
          )
        : samplePiecewise(catmullRomSegments(SPLINE_POINTS, dim, dim === 2 ? 'duplicate' : 'reflect'), count);
    return Array.from(r);
  }
  const pts: { x: number; y: number; z?: number }[] =
    lib === 'three'
      ? threeCurve(family, dim).getPoints(count - 1)
      : (() => {
          const c = new Bezier(BEZIER_POINTS.map((p) => (dim === 2 ? { x: p[0]!, y: p[1]! } : { x: p[0]!, y: p[1]!, z: p[2]! })));
          return c.getLUT(count - 1);
        })();
  return pts.flatMap((p) => (dim === 2 ? [p.x, p.y] : [p.x, p.y, p.z ?? NaN]));
}

function maxDifference(group: Group, peer: Lib): number {
  let worst = 0;
  for (const count of [10, 1_001]) {
    const a = interleaved(group.family, group, 'ours', count);
    const b = interleaved(group.family, group, peer, count);
    if (a.length !== b.length) return Infinity;
    for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  }
  return worst;
}

// ---------------------------------------------------------------------------------------
// Timing.

const now = () => Number(process.hrtime.bigint());
const gc = (globalThis as { gc?: () => void }).gc;
let sink = 0;

/** Runs op `iterations` times; returns nanoseconds per iteration. */
function timeIterations(op: Op, iterations: number): number {
  let acc = 0;
  const start = now();
  for (let i = 0; i < iterations; i++) acc += op();
  const elapsed = now() - start;
  sink += acc;
  return elapsed / iterations;
}

/** Runs op for about `ms`; returns the number of iterations done. */
function runFor(op: Op, ms: number): number {
  const end = now() + ms * 1e6;
  let iterations = 0;
  let acc = 0;
  do {
    for (let i = 0; i < 8; i++) acc += op();
    iterations += 8;
  } while (now() < end);
  sink += acc;
  return iterations;
}

function quantile(sorted: readonly number[], q: number): number {
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos), hi = Math.ceil(pos);
  return sorted[lo]! + (sorted[hi]! - sorted[lo]!) * (pos - lo);
}

interface Measurement { lib: Lib; count: number; pointsPerSecond: number; spread: number; iterations: number }

function measureCount(group: Group, count: number): Measurement[] {
  const ops = makeOps(group, count);
  const libs = LIBS.filter((lib) => ops[lib]);
  const iterations = new Map<Lib, number>();
  for (const lib of libs) {
    const done = runFor(ops[lib]!, WARMUP_MS); // warm-up, also the calibration
    iterations.set(lib, Math.max(1, Math.round((done * ROUND_MS) / WARMUP_MS)));
  }
  const samples = new Map<Lib, number[]>(libs.map((lib) => [lib, []]));
  for (let round = 0; round < ROUNDS; round++) {
    // Rotate the order each round so drift, turbo and GC debt spread evenly over the libraries.
    for (let j = 0; j < libs.length; j++) {
      const lib = libs[(round + j) % libs.length]!;
      gc?.(); // start each round with an empty heap: nobody pays for another's garbage
      samples.get(lib)!.push(timeIterations(ops[lib]!, iterations.get(lib)!));
    }
  }
  return libs.map((lib) => {
    const ns = samples.get(lib)!.sort((a, b) => a - b);
    const median = quantile(ns, 0.5);
    return {
      lib,
      count,
      pointsPerSecond: (count * 1e9) / median,
      spread: (quantile(ns, 0.75) - quantile(ns, 0.25)) / 2 / median,
      iterations: iterations.get(lib)!,
    };
  });
}

interface GroupResult {
  group: string;
  agreement: Partial<Record<Lib, number>>;
  rows: Measurement[];
  sink: number;
  /** Whether the child could collect garbage between rounds (node --expose-gc). */
  isolatedRounds: boolean;
}

function runGroup(group: Group): GroupResult {
  const peers: Lib[] = group.family === 'bezier' ? ['three', 'bezier-js'] : ['three'];
  const agreement: Partial<Record<Lib, number>> = {};
  for (const peer of peers) agreement[peer] = maxDifference(group, peer);
  const rows = COUNTS.flatMap((count) => measureCount(group, count));
  return { group: group.name, agreement, rows, sink, isolatedRounds: !!gc };
}

// ---------------------------------------------------------------------------------------
// Report.

const CURVE_LABEL: Record<Family, string> = { bezier: 'Bézier', 'catmull-rom': 'Catmull-Rom' };

function mpts(m: Measurement | undefined): string {
  if (!m) return '—';
  const v = m.pointsPerSecond / 1e6;
  const digits = v >= 100 ? 0 : v >= 10 ? 1 : 2;
  return `${v.toFixed(digits)} ±${(m.spread * 100).toFixed(0)}%`;
}

function pad(text: string, width: number, right = false): string {
  return right ? text.padStart(width) : text.padEnd(width);
}

function report(results: GroupResult[]): void {
  const cpu = cpus()[0]?.model.trim() ?? 'unknown CPU';
  console.log('Spline Lab sampling throughput');
  console.log(`node ${process.version}, ${platform()} ${arch()}, ${availableParallelism()} CPUs (${cpu})`);
  console.log(
    `Each case: ${WARMUP_MS} ms warm-up, then the median of ${ROUNDS} rounds of ~${ROUND_MS} ms; ` +
      `one child process per curve group${results.every((r) => r.isolatedRounds) ? ', GC before every round' : ' (no --expose-gc: rounds not isolated)'}.`,
  );
  console.log('Figures are million points per second (higher is better); ± is half the interquartile range of the rounds.');
  console.log(`Ratio = ours / fastest peer. Target: ≥ ${TARGET}× from ${TARGET_FROM.toLocaleString('en-US')} samples.\n`);

  const header = [
    pad('curve', 12), pad('dim', 3), pad('samples', 8, true), pad('ours', 13, true), pad('three.js', 13, true),
    pad('bezier-js', 13, true), pad('ratio', 7, true), pad('vs', 10), 'target',
  ].join('  ');
  console.log(header);
  console.log('-'.repeat(header.length));

  const failures: string[] = [];
  let passes = 0;
  for (const result of results) {
    const group = GROUPS.find((g) => g.name === result.group)!;
    for (const count of COUNTS) {
      const at = (lib: Lib) => result.rows.find((r) => r.lib === lib && r.count === count);
      const ours = at('ours')!;
      const peers = (['three', 'bezier-js'] as const).map(at).filter((m): m is Measurement => !!m);
      const fastest = peers.reduce((a, b) => (b.pointsPerSecond > a.pointsPerSecond ? b : a));
      const ratio = ours.pointsPerSecond / fastest.pointsPerSecond;
      let verdict = '—';
      if (count >= TARGET_FROM) {
        if (ratio >= TARGET) {
          verdict = 'PASS';
          passes++;
        } else {
          verdict = `FAIL (< ${TARGET}×)`;
          failures.push(`${CURVE_LABEL[group.family]} ${group.dim}D × ${count.toLocaleString('en-US')}: ${ratio.toFixed(2)}×`);
        }
      }
      console.log(
        [
          pad(CURVE_LABEL[group.family], 12), pad(`${group.dim}D`, 3), pad(count.toLocaleString('en-US'), 8, true),
          pad(mpts(ours), 13, true), pad(mpts(at('three')), 13, true), pad(mpts(at('bezier-js')), 13, true),
          pad(`${ratio.toFixed(2)}×`, 7, true), pad(fastest.lib, 10), verdict,
        ].join('  '),
      );
    }
  }

  console.log('\nAgreement (max |ours − peer| over all coordinates at 10 and 1 001 samples):');
  let mismatch = false;
  for (const result of results) {
    const parts = Object.entries(result.agreement).map(([peer, d]) => {
      const ok = d <= 1e-9;
      mismatch ||= !ok;
      return `${peer} ${d.toExponential(1)}${ok ? '' : '  MISMATCH'}`;
    });
    console.log(`  ${pad(result.group, 15)} ${parts.join(', ')}`);
  }
  const checksum = results.reduce((acc, r) => acc + r.sink, 0);
  console.log(`  (checksum of consumed results: ${checksum.toExponential(6)})`);

  const rows = passes + failures.length;
  console.log('');
  if (mismatch) console.log('WARNING: some library computed different points; its row compares different work.');
  if (failures.length === 0) {
    console.log(`SUMMARY: PASS — ours ≥ ${TARGET}× the fastest peer in all ${rows} rows with ≥ ${TARGET_FROM.toLocaleString('en-US')} samples.`);
  } else {
    console.log(`SUMMARY: FAIL — ${failures.length} of ${rows} rows with ≥ ${TARGET_FROM.toLocaleString('en-US')} samples are below ${TARGET}×:`);
    for (const f of failures) console.log(`  FAIL ${f}`);
  }
}

// ---------------------------------------------------------------------------------------
// Entry.

function main(): void {
  const argv = process.argv.slice(2);
  const flag = argv.indexOf('--group');
  if (flag >= 0) {
    const group = GROUPS.find((g) => g.name === argv[flag + 1]);
    if (!group) throw new Error(`Unknown group ${argv[flag + 1]}; use one of ${GROUPS.map((g) => g.name).join(', ')}.`);
    console.log(RESULT_TAG + JSON.stringify(runGroup(group)));
    return;
  }
  const only = argv.filter((a) => !a.startsWith('-'));
  const results: GroupResult[] = [];
  for (const group of GROUPS.filter((g) => only.length === 0 || only.includes(g.name))) {
    process.stderr.write(`bench: ${group.name} …\n`);
    // Sequential on purpose: parallel children would fight over the cores.
    const child = spawnSync(process.execPath, ['--expose-gc', process.argv[1]!, '--group', group.name], {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'inherit'],
      maxBuffer: 16 * 1024 * 1024,
    });
    const line = child.stdout.split('\n').find((l) => l.startsWith(RESULT_TAG));
    if (child.status !== 0 || !line) {
      process.stdout.write(child.stdout);
      throw new Error(`The ${group.name} benchmark process failed (exit ${child.status}).`);
    }
    results.push(JSON.parse(line.slice(RESULT_TAG.length)) as GroupResult);
  }
  report(results);
}

main();
