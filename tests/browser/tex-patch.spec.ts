import { expect, openLesson, test } from './fixtures';

/**
 * Formulas whose numbers change are patched in place (src/app/tex.ts) rather than typeset
 * again. A patch must leave exactly what a fresh typeset of the new TeX gives: the reload
 * below typesets the same state afresh, and the two outputs are compared node for node.
 */
test.describe('patched formulas', () => {
  test('new digits and a flipped binary sign read exactly as a fresh typeset', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    const block = page.locator('[data-view="equations"] .tex').filter({ hasText: 'x(t)=' }).filter({ hasText: 'y(t)' });
    await expect(block).toHaveAttribute('data-tex', /z\(t\) &= \\frac\{3\}\{2\}t\^\{2\} - \\frac\{5\}\{2\}t \+ 2 /);
    await block.locator('.katex-html').evaluate((node) => ((node as HTMLElement & { kept?: boolean }).kept = true));
    // z₁ = 2.4 makes z(t) = ⅒t² + ³⁄₁₀t + 2: new digits, and the − before the t term turns +.
    const field = page.locator('[data-view="curve"] .coords input[data-row="1"][data-axis="2"]');
    await field.fill('2.4');
    await field.press('Enter');
    await expect(block).toHaveAttribute('data-tex', /z\(t\) &= \\frac\{1\}\{10\}t\^\{2\} \+ \\frac\{3\}\{10\}t \+ 2 /);
    const patched = await block.locator('.katex-html').evaluate((node) => ({ kept: Boolean((node as HTMLElement & { kept?: boolean }).kept), html: node.innerHTML }));
    expect(patched.kept, 'the formula was patched in place, not typeset again').toBe(true);
    // The state is saved a moment after the change; the reload typesets it from scratch.
    await expect.poll(() => page.evaluate(() => localStorage.getItem('spline-lab:v1:lesson:lagrange') ?? '')).toContain('2.4');
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    const fresh = await block.locator('.katex-html').evaluate((node) => ({ kept: Boolean((node as HTMLElement & { kept?: boolean }).kept), html: node.innerHTML }));
    expect(fresh.kept).toBe(false);
    expect(patched.html).toBe(fresh.html);
  });
});
