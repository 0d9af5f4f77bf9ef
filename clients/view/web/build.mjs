// Bundles the web app at build time, so the gateway serves plain files: nothing is fetched from a CDN, and a
// tablet on a site without internet gets exactly the page that was built and tested.
// Usage: node build.mjs --out DIR
import { copyFile, mkdir, readFile, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const outIndex = args.indexOf('--out');
if (outIndex < 0 || !args[outIndex + 1] || args.length !== 2) {
  console.error('usage: node build.mjs --out DIR');
  process.exit(2);
}
const out = args[outIndex + 1];
await mkdir(out, { recursive: true });

const common = {
  bundle: true,
  minify: true,
  sourcemap: false,
  target: ['es2020', 'chrome90', 'safari15', 'firefox90'],
  logLevel: 'warning',
  legalComments: 'none',
};

try {
  await build({ ...common, entryPoints: [join(here, 'src/main.js')], outfile: join(out, 'app.js'), format: 'esm' });
  // A classic worker (module workers came late to some tablet browsers). Draco's Emscripten glue reaches for
  // node's fs/path only when it runs under node; in a worker those branches are dead.
  await build({
    ...common,
    entryPoints: [join(here, 'src/decode-worker.js')],
    outfile: join(out, 'decode-worker.js'),
    format: 'iife',
    external: ['fs', 'path'],
  });
} catch (e) {
  console.error(`build.mjs: bundling failed: ${e.message}`);
  process.exit(1);
}

await copyFile(join(here, 'node_modules/draco3d/draco_decoder.wasm'), join(out, 'draco_decoder.wasm'));
await copyFile(join(here, 'src/style.css'), join(out, 'style.css'));
// The versions go into the page so a screenshot of a problem says what was running.
const lock = JSON.parse(await readFile(join(here, 'package-lock.json'), 'utf8'));
const version = (name) => lock.packages[`node_modules/${name}`]?.version ?? '?';
const html = (await readFile(join(here, 'src/index.html'), 'utf8'))
  .replace('@BUILT_WITH@', `three ${version('three')}, draco3d ${version('draco3d')}`);
await writeFile(join(out, 'index.html'), html);
console.log(`build.mjs: web app in ${out}`);
