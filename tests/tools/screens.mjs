// Screenshots of every lesson at projector and phone sizes, for looking at (not a test).
// Usage: node tests/tools/screens.mjs [lesson ...]  (needs `npx vite preview --port 4173`)
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';

const base = process.env.BASE ?? 'http://127.0.0.1:4173/';
const lessons = process.argv.slice(2);
const sizes = [['desktop', 1280, 800], ['phone', 390, 844]];
mkdirSync('tests/screens', { recursive: true });
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
for (const id of lessons) {
  for (const [name, width, height] of sizes) {
    const page = await browser.newPage({ viewport: { width, height }, colorScheme: process.env.DARK ? 'dark' : 'light' });
    page.on('console', (m) => m.type() === 'error' && console.log(`[${id} ${name}] console error: ${m.text()}`));
    page.on('pageerror', (e) => console.log(`[${id} ${name}] page error: ${e.message}`));
    await page.goto(`${base}#/${id}`);
    await page.waitForTimeout(400);
    await page.screenshot({ path: `tests/screens/${id}-${name}${process.env.DARK ? '-dark' : ''}.png`, fullPage: process.env.FULL === '1' });
    await page.close();
  }
}
await browser.close();
