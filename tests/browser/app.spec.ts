import { expect, test } from './fixtures';

test('the built app renders its table of contents with no console error', async ({ page, errors }) => {
  void errors;
  await page.goto('./');
  await expect(page.getByRole('navigation', { name: 'Lessons' }).first()).toBeVisible();
  await expect(page.locator('h1')).toHaveText('Parametric cubic curves, live');
});

test('an unknown lesson says so and offers the list', async ({ page, errors }) => {
  void errors;
  await page.goto('./#/no-such-lesson');
  await expect(page.locator('main')).toContainText('There is no lesson called');
});
