// `npm run bench`: bundles tests/bench/sampling.bench.ts (our TypeScript core, three.js and
// bezier-js, all through the same Vite/Rolldown pipeline the app ships with) into one plain
// ES module in a temporary directory, then runs it with node. The bundle starts one child
// process per curve group (see sampling.bench.ts), prints the table and always exits 0 unless
// something crashed.
//
// Nothing is written inside the repository; the temporary directory is removed afterwards.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '../..');
const outDir = mkdtempSync(join(tmpdir(), 'spline-lab-bench-'));
const entryName = 'sampling.bench.mjs';

let status = 1;
try {
  await build({
    configFile: false, // not the app's vite.config.ts: this is a node bundle, not the site
    root,
    logLevel: 'warn',
    build: {
      ssr: join(here, 'sampling.bench.ts'),
      outDir,
      emptyOutDir: true,
      target: 'node20',
      minify: false,
      sourcemap: false,
      rolldownOptions: { output: { entryFileNames: entryName } },
    },
    // Bundle the peers too, so the output can run from the temp dir and every library goes
    // through the same bundler (the way a Vite app ships them).
    ssr: { noExternal: true },
  });
  const run = spawnSync(process.execPath, [join(outDir, entryName), ...process.argv.slice(2)], {
    stdio: 'inherit',
  });
  status = run.status ?? 1;
} finally {
  rmSync(outDir, { recursive: true, force: true });
}
process.exit(status);
