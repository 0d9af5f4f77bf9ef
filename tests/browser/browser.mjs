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

// Opens url in a fresh context; every page error, console error, HTTP error and failed request is collected in
// page.problems, and assertNoProblems(page) throws with all of them.
export async function openPage(browser, url, { width = 1280, height = 800, touch = false } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, hasTouch: touch, acceptDownloads: true });
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    // Chromium logs every HTTP error status as a console error without the URL; 'response' below names it.
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) page.problems.push(`console error: ${m.text()}`);
  });
  page.on('response', (r) => {
    if (r.status() >= 400) page.problems.push(`HTTP ${r.status()}: ${r.request().method()} ${r.url()}`);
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

// Runs action() and waits until the page has drawn a frame after it (the page draws only on change, so a
// frame counter read before the action is the only safe reference).
export async function drawnAfter(page, action) {
  const before = await page.evaluate(() => window.thermolioView.framesRendered);
  await action();
  await waitForView(page, 'a frame drawn after the action', (v, b) => v.framesRendered > b, { arg: before, timeoutMs: 30000 });
}

// What is on screen as RGBA pixels (a screenshot of the whole viewport, as an eye would see it, indexed by
// page coordinates: pixel (x, y) at ((y * width) + x) * 4), and the canvas's box in page coordinates.
export async function screenPixels(page, selector = '#canvas') {
  const box = await (await page.$(selector)).boundingBox();
  const png = await page.screenshot({ type: 'png' });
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

export function pixelAt(pixels, pageX, pageY) {
  const k = (Math.floor(pageY) * pixels.width + Math.floor(pageX)) * 4;
  return [pixels.data[k], pixels.data[k + 1], pixels.data[k + 2]];
}
