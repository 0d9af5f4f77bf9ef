// What every browser test shares: Debian's chromium (no downloaded browser: the machine may be offline),
// headless with WebGL on SwiftShader, and a page whose errors fail the test instead of scrolling past.
// Tests wait on window.thermolioView (clients/view/web/src/main.js), never on sleeps or pixels alone.
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.THERMOLIO_CHROMIUM ?? '/usr/bin/chromium';
const FLAGS = ['--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--no-sandbox'];

export async function launchBrowser() {
  if (!existsSync(CHROMIUM)) {
    throw new Error(`no chromium at ${CHROMIUM}: run deploy/install-deps.sh (it installs Debian's chromium)`);
  }
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: FLAGS });
}

// Opens url in a fresh context; every page error, console error and failed request is collected in
// page.problems, and assertNoProblems(page) throws with all of them.
export async function openPage(browser, url, { width = 1280, height = 800, touch = false } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, hasTouch: touch, acceptDownloads: true });
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') page.problems.push(`console error: ${m.text()}`);
  });
  page.on('requestfailed', (r) => {
    // A dropped WebSocket is a test's own doing; anything else the page asked for should have arrived.
    if (r.resourceType() !== 'websocket') page.problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
  });
  await page.goto(url, { waitUntil: 'load' });
  return page;
}

export function assertNoProblems(page, allowed = []) {
  const left = page.problems.filter((p) => !allowed.some((a) => (a instanceof RegExp ? a.test(p) : p.includes(a))));
  if (left.length) throw new Error(`the page reported problems:\n  ${left.join('\n  ')}`);
}

// Waits until fn(window.thermolioView, arg) is truthy in the page and returns its value; on timeout the
// error names what was awaited and the page's state at that moment.
export async function waitForView(page, what, fn, { timeoutMs = 60000, arg } = {}) {
  const source = `(${fn.toString()})`;
  try {
    const handle = await page.waitForFunction(
      ({ source, arg }) => window.thermolioView && (0, eval)(source)(window.thermolioView, arg),
      { source, arg },
      { timeout: timeoutMs, polling: 200 },
    );
    return await handle.jsonValue();
  } catch (e) {
    const snapshot = await viewState(page).catch(() => null);
    throw new Error(`timed out after ${timeoutMs / 1000} s waiting for: ${what}\nview state: ${JSON.stringify(snapshot)}\n${e.message.split('\n')[0]}`);
  }
}

export async function viewState(page) {
  return page.evaluate(() => {
    const v = window.thermolioView;
    if (!v) return null;
    return {
      connection: v.connection, opens: v.opens, currentRig: v.currentRig, rigs: v.rigs, palette: v.palette,
      lastCommandReply: v.lastCommandReply, errors: v.errors, framesRendered: v.framesRendered,
    };
  });
}

// Waits for the next frames to be drawn (a change is on the canvas, not only in the state).
export async function waitForFrames(page, count = 2) {
  const start = await page.evaluate(() => window.thermolioView.framesRendered);
  await waitForView(page, `${count} more frames drawn`, (v, target) => v.framesRendered >= target, {
    arg: start + count, timeoutMs: 30000,
  });
}

// The canvas as RGBA pixels, from a screenshot (what was composited, as an eye would see it).
export async function canvasPixels(page, selector = '#canvas') {
  const element = await page.$(selector);
  const box = await element.boundingBox();
  const png = await element.screenshot({ type: 'png' });
  const rgba = await page.evaluate(async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    return { width: bitmap.width, height: bitmap.height, data: Array.from(context.getImageData(0, 0, bitmap.width, bitmap.height).data) };
  }, png.toString('base64'));
  return { ...rgba, data: Uint8ClampedArray.from(rgba.data), box, png };
}

// Counts pixels whose colour is within `tolerance` (per channel) of any of `colours` ([r, g, b]).
export function countPixelsNear(pixels, colours, tolerance = 12) {
  let n = 0;
  const d = pixels.data;
  for (let i = 0; i < d.length; i += 4) {
    for (const [r, g, b] of colours) {
      if (Math.abs(d[i] - r) <= tolerance && Math.abs(d[i + 1] - g) <= tolerance && Math.abs(d[i + 2] - b) <= tolerance) {
        n += 1;
        break;
      }
    }
  }
  return n;
}
