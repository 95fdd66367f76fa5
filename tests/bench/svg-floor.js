// The floor page's drawing (svg-floor.html): a cubic Bézier whose first point follows the pointer.
const $ = (id) => document.getElementById(id);
const plot = $('plot');
const fixed = [[300, 200], [600, 150], [800, 600]];
// The three fixed points as the polylines write them, once: the page makes only the DOM changes.
const [c1, c2, c3] = fixed.map((q) => q.join(' '));
const SNAP = 118 / 20; // screen pixels per snap: the embed's plot at 1280×800 shows about 118 px per unit
/** Chords of the curve's polyline, as many as the embed draws this curve with. */
const CHORDS = 49;
let last = '';
const f = (v) => v.toFixed(2);
const xy = (q) => `${f(q[0])} ${f(q[1])}`;
const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
const bezier = (p, t) => {
  const s = 1 - t;
  return [0, 1].map((k) => s * s * s * p[0][k] + 3 * s * s * t * p[1][k] + 3 * s * t * t * p[2][k] + t * t * t * p[3][k]);
};
const circle = (c, r, sides) => Array.from({ length: sides }, (_, i) => xy([c[0] + r * Math.cos((2 * Math.PI * i) / sides), c[1] + r * Math.sin((2 * Math.PI * i) / sides)])).join(' ');
plot.addEventListener('pointerdown', (e) => plot.setPointerCapture(e.pointerId));
/** The embed's DOM changes for a first point at p0, in view-box units. */
function draw(p0) {
  const [p1, p2, p3] = fixed;
  const t = 0.4;
  const a = [lerp(p0, p1, t), lerp(p1, p2, t), lerp(p2, p3, t)];
  const b = [lerp(a[0], a[1], t), lerp(a[1], a[2], t)];
  const at = lerp(b[0], b[1], t);
  const start = xy(p0);
  $('hit').setAttribute('points', circle(p0, 16, 29));
  $('dot').setAttribute('points', circle(p0, 8, 20));
  $('anchor').setAttribute('points', `${start} ${start}`);
  $('curve').setAttribute('points', Array.from({ length: CHORDS + 1 }, (_, i) => xy(bezier([p0, p1, p2, p3], i / CHORDS))).join(' '));
  $('control').setAttribute('points', `${start} ${c1} ${c2} ${c3}`);
  $('hull').setAttribute('points', `${start} ${c1} ${c2} ${c3}`);
  $('build1').setAttribute('points', a.map(xy).join(' '));
  $('build2').setAttribute('points', b.map(xy).join(' '));
  $('tangent').setAttribute('points', `${xy(at)} ${xy([at[0] + (b[1][0] - b[0][0]), at[1] + (b[1][1] - b[0][1])])}`);
  $('marker').setAttribute('points', circle(at, 7, 19));
  $('readout').firstChild.data = `t = 0.4 · B(t) = (${f(at[0] / 154)}, ${f(at[1] / 154)})`;
}
draw([200, 600]);
plot.addEventListener('pointermove', (e) => {
  if (!e.buttons) return;
  const m = plot.getScreenCTM().inverse();
  const p0 = [Math.round((m.a * e.clientX + m.e) / SNAP) * SNAP, Math.round((m.d * e.clientY + m.f) / SNAP) * SNAP];
  const key = p0.join();
  if (key === last) return;
  last = key;
  draw(p0);
});
