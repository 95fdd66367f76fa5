import { cubicCoefficientsExact } from '../../src/core';
import { READING_PACE_MS } from '../../src/app/pointer';
import { expect, pressHandle, test } from './fixtures';

// The app is served at 127.0.0.1; the course page at localhost: a different origin.
const appOrigin = (baseURL: string) => new URL(baseURL).origin;
const hostOrigin = (baseURL: string) => appOrigin(baseURL).replace('127.0.0.1', 'localhost');

type Event = { origin: string; data: { type: string; lesson?: string; height?: number; message?: string; derived?: { coefficients?: Record<string, string[]> } } };

test.describe('embedding in a course page', () => {
  test('a host on another origin gets ready, resizes, sets and reads state', async ({ page, baseURL, errors }) => {
    void errors;
    const requests: string[] = [];
    page.on('request', (r) => requests.push(r.url()));
    await page.goto(`${hostOrigin(baseURL!)}/examples/host.html?embed=${encodeURIComponent(`${appOrigin(baseURL!)}/embed.html`)}`);
    await expect.poll(() => page.evaluate(() => (window as unknown as { splineLabEvents: Event[] }).splineLabEvents.filter((e) => e.data.type === 'spline-lab:ready').map((e) => e.data.lesson).sort())).toEqual(['bezier', 'hermite']);
    const events = () => page.evaluate(() => (window as unknown as { splineLabEvents: Event[] }).splineLabEvents);
    expect((await events()).every((e) => e.origin === appOrigin(baseURL!))).toBe(true);
    // The host script resized the iframe to the height the embed asked for.
    await expect.poll(async () => {
      const asked = (await events()).filter((e) => e.data.type === 'spline-lab:resize').map((e) => e.data.height);
      const height = await page.locator('#hermite').evaluate((f) => parseFloat((f as HTMLIFrameElement).style.height));
      return asked.includes(height) && height > 300;
    }).toBe(true);
    // Tall enough for all of it: the embed does not scroll inside its frame.
    await expect.poll(() => page.frames().find((f) => f.url().includes('hermite'))!.evaluate(() => document.documentElement.scrollHeight - innerHeight)).toBeLessThanOrEqual(0);
    // Only the named views are there, and no chrome.
    const frame = page.frameLocator('#hermite');
    await expect(frame.locator('[data-view="curve"]')).toBeVisible();
    await expect(frame.locator('[data-view="coefficients"]')).toBeVisible();
    await expect(frame.locator('[data-view="basis-matrix"]')).toHaveCount(0);
    await expect(frame.locator('.topbar')).toHaveCount(0);
    // The host sizes the frame, and said so: the plot takes its panel's whole width, not the frame's height.
    await expect(frame.locator('body')).toHaveClass(/\bsized-by-host\b/);
    const [plot, figure] = await Promise.all(['.curve-svg', '.curve-figure'].map((q) => frame.locator(q).boundingBox()));
    expect(plot!.width).toBeCloseTo(figure!.width, 0);

    // set-state, then get-state: the derived coefficients are the core's.
    const state = { points: [[0, 0], [4, 1], [2, -1], [1, 3]], t: 0.5, options: {} };
    await page.evaluate((s) => (document.getElementById('hermite') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'spline-lab:set-state', state: s }, '*'), state);
    await expect(frame.locator('td[data-axis="x"][data-coef="a"]')).toHaveAttribute('data-value', cubicCoefficientsExact('hermite', [0, 4, 2, 1])[0]!.toString());
    const reply = (await page.evaluate(() => (window as unknown as { askState: (f: string, id: string) => Promise<Event['data']> }).askState('hermite', 'q1'))) as Event['data'];
    expect(reply.derived!.coefficients).toEqual({
      x: cubicCoefficientsExact('hermite', [0, 4, 2, 1]).map(String),
      y: cubicCoefficientsExact('hermite', [0, 1, -1, 3]).map(String),
    });
    // A change event followed the committed change.
    await expect.poll(async () => (await events()).some((e) => e.data.type === 'spline-lab:change' && e.data.derived?.coefficients?.x?.[0] === cubicCoefficientsExact('hermite', [0, 4, 2, 1])[0]!.toString())).toBe(true);
    // No request left the two origins.
    expect(requests.filter((u) => !u.startsWith(appOrigin(baseURL!)) && !u.startsWith(hostOrigin(baseURL!)) && !u.startsWith('data:') && !u.startsWith('about:'))).toEqual([]);
  });

  test('in a frame of fixed height with no host script, the whole plot fits in the frame', async ({ page, baseURL, errors }) => {
    void errors;
    await page.setViewportSize({ width: 900, height: 700 });
    await page.setContent(`<iframe id="short" title="short" src="${appOrigin(baseURL!)}/embed.html#/bezier?views=curve" style="width:600px;height:400px;border:0"></iframe>`);
    const frame = page.frameLocator('#short');
    const plot = frame.locator('.curve-svg');
    await expect(plot).toBeVisible();
    const box = (await plot.evaluate((svg) => {
      const r = svg.getBoundingClientRect();
      return { width: r.width, height: r.height, panel: svg.closest('.panel')!.getBoundingClientRect().width, frameHeight: innerHeight };
    }))!;
    expect(box.frameHeight).toBe(400);
    // Shorter than the frame, still the plot's own shape, and no longer as wide as its panel.
    expect(box.height).toBeLessThanOrEqual(box.frameHeight - 64);
    expect(box.height).toBeGreaterThanOrEqual(240);
    expect(box.width / box.height).toBeCloseTo(640 / 480, 1);
    expect(box.width).toBeLessThan(box.panel - 40);
    // Scrolled to, the whole plot is in the frame: a point dragged to its bottom edge lands there.
    await plot.scrollIntoViewIfNeeded();
    const shown = (await plot.boundingBox())!;
    const frameBox = (await page.locator('#short').boundingBox())!;
    expect(shown.y).toBeGreaterThanOrEqual(frameBox.y - 1);
    expect(shown.y + shown.height).toBeLessThanOrEqual(frameBox.y + frameBox.height + 1);
    const dot = frame.locator('[data-view="curve"] .handle[data-id="p3"] .handle-dot');
    const before = Number(await frame.locator('input[data-row="3"][data-axis="1"]').inputValue());
    const start = (await dot.boundingBox())!;
    const target = shown.y + shown.height - 12;
    await page.mouse.move(start.x + start.width / 2, start.y + start.height / 2);
    await page.mouse.down();
    await page.mouse.move(start.x + start.width / 2, target, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => Number(await frame.locator('input[data-row="3"][data-axis="1"]').inputValue())).toBeLessThan(before);
    const moved = (await dot.boundingBox())!;
    expect(Math.abs(moved.y + moved.height / 2 - target)).toBeLessThan(8);
  });

  test('an embed shows only the controls that change its views', async ({ page, errors }) => {
    void errors;
    await page.goto('./embed.html#/lagrange?views=curve');
    await expect(page.locator('[data-view="curve"]')).toBeVisible();
    // "Build x(t)" steps through the equations, which are not here; the projection moves the curve.
    await expect(page.locator('select[data-option="axis"]')).toHaveCount(0);
    await page.locator('select[data-option="projection"]').selectOption('xz');
    await expect(page.locator('[data-view="curve"] .handle').first()).toHaveAttribute('aria-valuetext', /showing xz/);
    // A new hash is a new embed only when loaded afresh (an embed does not route).
    await page.goto('about:blank');
    await page.goto('./embed.html#/lagrange?views=equations');
    await expect(page.locator('select[data-option="axis"]')).toHaveCount(1);
    await expect(page.locator('select[data-option="projection"]')).toHaveCount(0);
    // Adding a point changes every view: it stays.
    await expect(page.getByRole('button', { name: 'Add a point' })).toBeVisible();
    // The lesson page itself keeps them all.
    await page.goto('./#/lagrange');
    await expect(page.locator('select[data-option="axis"], select[data-option="projection"]')).toHaveCount(2);
  });

  test('hostile and malformed messages are ignored; the embed keeps working', async ({ page, baseURL, errors }) => {
    void errors;
    await page.goto(`${hostOrigin(baseURL!)}/examples/host.html?embed=${encodeURIComponent(`${appOrigin(baseURL!)}/embed.html`)}`);
    const frame = page.frameLocator('#hermite');
    await expect(frame.locator('td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
    await page.evaluate(() => {
      const w = (document.getElementById('hermite') as HTMLIFrameElement).contentWindow!;
      const junk: unknown[] = [null, 42, 'spline-lab:set-state', { type: 'spline-lab:set-state' }, { type: 'spline-lab:set-state', state: { points: '<img src=x onerror=alert(1)>' } },
        { type: 'spline-lab:set-state', state: { points: [[NaN, 1], [1, 1], [1, 1], [1, 1]], t: 0, options: {} } }, { type: 'spline-lab:get-state' }, { type: 'spline-lab:get-state', id: { toString: null } }, { type: '__proto__' }];
      for (const m of junk) {
        try { w.postMessage(m, '*'); } catch { /* uncloneable: the browser refuses, fine */ }
      }
    });
    await page.waitForTimeout(300);
    await expect(frame.locator('td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
    await expect(frame.locator('img')).toHaveCount(0);
    // Each refused set-state tells the host what did not fit.
    const refused = 'set-state was ignored: the state does not fit this lesson.';
    const notAState = `${refused} It is not a lesson state: it needs points, a finite t and options.`;
    await expect.poll(() => page.evaluate(() => (window as unknown as { splineLabEvents: Event[] }).splineLabEvents.filter((e) => e.data.type === 'spline-lab:error').map((e) => e.data.message)))
      .toEqual([notAState, notAState, `${refused} Point 1 is not 2 finite numbers within ±1e9.`]);
  });

  test('the custom element renders inside a shadow root, untouched by hostile host CSS', async ({ page, errors }) => {
    void errors;
    await page.goto('./examples/element.html');
    const element = page.locator('spline-lab');
    await expect(element.locator('[data-view="curve"]')).toBeVisible();
    await expect(element.locator('td[data-axis="x"][data-coef="a"]')).toHaveAttribute('data-value', '3');
    const curveStroke = await element.locator('[data-shape="curve"]').evaluate((p) => getComputedStyle(p).stroke);
    expect(curveStroke).not.toBe('rgb(255, 0, 0)');
    const display = await element.locator('.handle').first().evaluate((h) => getComputedStyle(h).display);
    expect(display).not.toBe('none');
  });

  test('the Embed button gives an iframe snippet with title, lazy loading and fullscreen', async ({ page, errors }) => {
    void errors;
    await page.goto('./#/hermite');
    await page.locator('[data-role="embed"]').click();
    await page.locator('[data-embed-view="blending"]').uncheck();
    const code = await page.locator('[data-role="embed-code"]').inputValue();
    expect(code).toMatch(/^<iframe src="[^"]*embed\.html#\/hermite\?views=curve%2Cequations%2Cconstraint-matrix%2Cbasis-matrix%2Ccoefficients%2Cper-axis&amp;s=v1\.[^"]+" title="Spline Lab: Hermite curves" loading="lazy" allow="fullscreen"/);
    const src = /src="([^"]+)"/.exec(code)![1]!.replace(/&amp;/g, '&');
    await page.goto(src);
    await expect(page.locator('[data-view="blending"]')).toHaveCount(0);
    await expect(page.locator('[data-view="per-axis"]')).toBeVisible();
  });

  // A plot's geometry written as style properties (a path's d, a transform, a circle's centre)
  // made the browser restyle the page in every drag frame: 0.15–0.2 ms of each move.
  for (const path of ['embed.html#/bezier?views=curve', '#/bezier']) {
    test(`a drag restyles the page only when its text is written, not in every frame (${path})`, async ({ page, errors }) => {
      void errors;
      await page.goto(path);
      const curve = page.locator('[data-view="curve"] [data-shape="curve"]');
      const drawn = await curve.getAttribute('points');
      expect(drawn).toMatch(/^-?\d/);
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Performance.enable');
      const styleRecalcs = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'RecalcStyleCount')!.value;
      const [x, y] = await pressHandle(page, 'p1');
      await page.mouse.move(x + 3, y + 2);
      const before = await styleRecalcs();
      const started = Date.now();
      const moves = 60;
      for (let i = 1; i <= moves; i++) await page.mouse.move(x + 60 * Math.sin(i / 6), y + 30 * Math.cos(i / 5) - 30);
      const recalcs = (await styleRecalcs()) - before;
      const paced = Math.ceil((Date.now() - started) / READING_PACE_MS);
      await page.mouse.up();
      await expect.poll(() => curve.getAttribute('points')).not.toBe(drawn);
      // The readouts' paced writes may restyle; the frames in between must not.
      expect(recalcs, `${recalcs} style recalculations in ${moves} moves, ${paced} paced writes at most`).toBeLessThanOrEqual(paced + 2);
      expect(recalcs).toBeLessThan(moves / 3);
    });
  }
});

