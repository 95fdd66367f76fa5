// The floor page's drawing (svg-floor.html): a cubic Bézier whose first point follows the pointer.
const $ = (id) => document.getElementById(id);
const plot = $('plot');
const fixed = [[300, 200], [600, 150], [800, 600]];
// The three fixed points as the paths write them, once: the page makes only the DOM changes.
const [c1, c2, c3] = fixed.map((q) => q.join(' '));
const SNAP = 154 / 20; // screen pixels per snap: the embed's plot shows about 154 px per unit
let last = '';
const f = (v) => v.toFixed(2);
const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
plot.addEventListener('pointerdown', (e) => plot.setPointerCapture(e.pointerId));
plot.addEventListener('pointermove', (e) => {
  if (!e.buttons) return;
  const m = plot.getScreenCTM().inverse();
  const p0 = [Math.round((m.a * e.clientX + m.e) / SNAP) * SNAP, Math.round((m.d * e.clientY + m.f) / SNAP) * SNAP];
  const key = p0.join();
  if (key === last) return;
  last = key;
  const [p1, p2, p3] = fixed;
  const t = 0.4;
  const a = [lerp(p0, p1, t), lerp(p1, p2, t), lerp(p2, p3, t)];
  const b = [lerp(a[0], a[1], t), lerp(a[1], a[2], t)];
  const at = lerp(b[0], b[1], t);
  $('handle').setAttribute('transform', `translate(${f(p0[0])} ${f(p0[1])})`);
  $('curve').setAttribute('d', `M${f(p0[0])} ${f(p0[1])}C${c1} ${c2} ${c3}`);
  $('control').setAttribute('d', `M${f(p0[0])} ${f(p0[1])}L${c1}L${c2}L${c3}`);
  $('hull').setAttribute('d', `M${f(p0[0])} ${f(p0[1])}L${c1}L${c2}L${c3}Z`);
  $('build1').setAttribute('d', `M${a.map((q) => q.map(f).join(' ')).join('L')}`);
  $('build2').setAttribute('d', `M${b.map((q) => q.map(f).join(' ')).join('L')}`);
  $('tangent').setAttribute('x1', f(at[0]));
  $('tangent').setAttribute('y1', f(at[1]));
  $('tangent').setAttribute('x2', f(at[0] + (b[1][0] - b[0][0])));
  $('tangent').setAttribute('y2', f(at[1] + (b[1][1] - b[0][1])));
  $('marker').setAttribute('cx', f(at[0]));
  $('marker').setAttribute('cy', f(at[1]));
  $('readout').firstChild.data = `t = 0.4 · B(t) = (${f(at[0] / 154)}, ${f(at[1] / 154)})`;
});
