#!/usr/bin/env node
// A screenshot of the live viewer as a tablet would show it (deploy/demo.sh leaves it as out/viewer.png):
// Debian's chromium opens URL, waits until a rig's whole model sequence is drawn and decoding has caught up,
// lets the view settle on the model, and writes OUT.png.
//   node tests/browser/screenshot.mjs http://127.0.0.1:8080/ out/viewer.png [--width 1280 --height 800]
import { launchBrowser, openPage, waitForView } from './browser.mjs';

const [url, out, ...rest] = process.argv.slice(2);
if (!url || !out) {
  console.error('usage: screenshot.mjs URL OUT.png [--width W] [--height H] [--timeout-s S]');
  process.exit(2);
}
const option = (name, fallback) => {
  const i = rest.indexOf(name);
  return i >= 0 ? Number(rest[i + 1]) : fallback;
};
const width = option('--width', 1280), height = option('--height', 800), timeoutMs = option('--timeout-s', 90) * 1000;

const browser = await launchBrowser();
try {
  const page = await openPage(browser, url, { width, height });
  const rig = await waitForView(page, 'a rig whose model is drawn',
    (v) => Object.keys(v.rigs).find((id) => v.rigs[id].modelComplete && v.decodeQueue === 0), { timeoutMs });
  await page.click('#reset-view');
  await page.waitForTimeout(1500);  // the auto range and the first scans settle
  await page.screenshot({ path: out });
  const state = await page.evaluate((id) => window.thermolioView.rigs[id], rig);
  console.log(`viewer.png: ${rig}, ${state.voxelsInScene ?? '?'} voxels drawn, ${width} x ${height} -> ${out}`);
} finally {
  await browser.close();
}
