import { readFile } from 'node:fs/promises';
import { expect, openLesson, test } from './fixtures';

test('the curve exports as a standalone SVG and a 2x PNG; the state saves to JSON and loads back', async ({ page, errors }) => {
  void errors;
  await openLesson(page, 'hermite');
  const svgDownload = page.waitForEvent('download');
  await page.locator('[data-role="export-svg"]').click();
  const svg = await readFile((await (await svgDownload).path())!, 'utf8');
  expect(svg).toMatch(/^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  expect(svg).toContain('data-shape="curve"');
  expect(svg).not.toMatch(/var\(--|NaN/);

  const pngDownload = page.waitForEvent('download');
  await page.locator('[data-role="export-png"]').click();
  const png = await readFile((await (await pngDownload).path())!);
  expect(png.subarray(1, 4).toString()).toBe('PNG');
  expect(png.readUInt32BE(16)).toBe(1280); // 640-unit view box at 2x

  const field = page.getByRole('textbox', { name: 'P(0) x' });
  await field.fill('5/2');
  await field.press('Enter');
  const jsonDownload = page.waitForEvent('download');
  await page.locator('[data-role="save-state"]').click();
  const path = (await (await jsonDownload).path())!;
  const saved = JSON.parse(await readFile(path, 'utf8'));
  expect(saved).toMatchObject({ app: 'spline-lab', version: 1, lesson: 'hermite' });
  expect(saved.state.points[0]).toEqual([2.5, 2]);
  await page.locator('[data-role="reset"]').click();
  await expect(field).toHaveValue('3');
  await page.locator('[data-role="load-state"]').setInputFiles(path);
  await expect(field).toHaveValue('2.5');
  await page.locator('[data-role="load-state"]').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"app":"other"}') });
  await expect(page.locator('[data-role="status"]')).toContainText('not a Spline Lab state file');
  await expect(field).toHaveValue('2.5');
  // A Hermite file whose point is not finite numbers: the message says which.
  const broken = { ...saved, state: { ...saved.state, points: [saved.state.points[0], ['1e999', 1], ...saved.state.points.slice(2)] } };
  await page.locator('[data-role="load-state"]').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(broken)) });
  await expect(page.locator('[data-role="status"]')).toContainText('The state in this file does not fit this lesson. Point 2 is not 2 finite numbers within ±1e9.');
  await expect(field).toHaveValue('2.5');
});
