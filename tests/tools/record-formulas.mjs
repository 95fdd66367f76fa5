// Writes src/app/lessons/first-screen-formulas.json: the formulas each lesson typesets for its
// first screen (before its first frame), at common screen sizes, as tex.ts hands them to KaTeX.
// The build puts KaTeX's HTML of each into the lessons' page (vite.config.ts,
// prerenderedFormulas), so a first screen is typeset without KaTeX. Run by `npm run formulas`;
// the browser test "every lesson's first screen is typeset before KaTeX is loaded" says when.
import { chromium } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { preview } from 'vite';

const OUT = 'src/app/lessons/first-screen-formulas.json';
// Laptops, projectors, a large monitor, a tablet and a phone.
const SIZES = [[1280, 800], [1366, 768], [1440, 900], [1920, 1080], [2560, 1440], [768, 1024], [390, 844]];
const katexSource = readFileSync(createRequire(import.meta.url).resolve('katex/dist/katex.min.js'), 'utf8');

const server = await preview({ preview: { host: '127.0.0.1', port: 0 }, build: { outDir: 'dist' }, logLevel: 'error' });
const base = server.resolvedUrls.local[0];
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

const contents = await browser.newPage();
await contents.goto(`${base}#/`);
const lessons = await contents.locator('main a[href^="#/"]').evaluateAll((links) => [...new Set(links.map((a) => a.getAttribute('href').slice(2)))]);
await contents.close();

const firstScreens = {};
for (const lesson of lessons) {
  const seen = new Map();
  for (const [width, height] of SIZES) {
    const page = await browser.newPage({ viewport: { width, height } });
    // KaTeX is there from the start and the page's blocks are taken out once it is parsed (before
    // its scripts run): every formula goes through KaTeX's render, and those before the first
    // frame are the first screen's.
    await page.addInitScript({ content: katexSource });
    await page.addInitScript(() => {
      const render = window.katex.render;
      const typeset = [];
      window.katex.render = (tex, el, options) => {
        if (options?.output === 'html') typeset.push([tex, Boolean(options.displayMode)]);
        return render(tex, el, options);
      };
      document.addEventListener('readystatechange', () => {
        for (const block of document.querySelectorAll('script[data-formulas-of]')) block.remove();
      });
      const observer = new MutationObserver(() => {
        if (!document.querySelector('[data-view="curve"] .handle')) return;
        observer.disconnect();
        requestAnimationFrame(() => (window.firstScreen = [...typeset]));
      });
      observer.observe(document, { childList: true, subtree: true });
    });
    await page.goto(`${base}#/${lesson}`);
    for (const [tex, display] of await (await page.waitForFunction(() => window.firstScreen)).jsonValue()) seen.set(`${display}:${tex}`, [tex, display]);
    await page.close();
  }
  if (seen.size) firstScreens[lesson] = [...seen.values()];
  console.log(`${lesson}: ${seen.size} formulas`);
}
await browser.close();
await server.close();

// One formula per line, so a change to a lesson shows as lines in a diff.
const lines = Object.entries(firstScreens).map(([lesson, formulas]) => `  ${JSON.stringify(lesson)}: [\n${formulas.map((f) => `    ${JSON.stringify(f)}`).join(',\n')}\n  ]`);
writeFileSync(OUT, `{\n${lines.join(',\n')}\n}\n`);
console.log(`wrote ${OUT}`);
