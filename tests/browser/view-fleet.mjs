#!/usr/bin/env node
// The fleet picker (issue 12 §2): with two rigs in the domain the page offers both; choosing one reconnects
// the socket with ?rig= (PROTOCOL.md), after which the page hears only that rig; the health panel names it
// and shows its sensors' states as the rig reports them, the failing and the waiting ones marked;
// a read-only gateway (no token file) refuses a command and the page shows the gateway's words. Two
// sensorless daemons make the fleet: no simulator, no fixed ports.
//
// Environment as view-live.mjs: THERMOLIO_BIN, THERMOLIO_SOURCE_DIR, THERMOLIO_BUILD_DIR (or THERMOLIO_WEB_ROOT).
import { join } from 'node:path';
import { assertNoProblems, launchBrowser, openPage, waitForView } from './browser.mjs';
import { LoopbackRig } from './rig.mjs';

const env = (name) => {
  if (!process.env[name]) {
    console.error(`view-fleet: ${name} is not set (run through ctest, or set it by hand)`);
    process.exit(2);
  }
  return process.env[name];
};
const rig = new LoopbackRig({
  name: 'view-fleet', bin: env('THERMOLIO_BIN'), source: env('THERMOLIO_SOURCE_DIR'),
  webRoot: process.env.THERMOLIO_WEB_ROOT ?? join(env('THERMOLIO_BUILD_DIR'), 'share/thermolio/web'),
});
const check = (ok, message) => {
  if (!ok) throw new Error(message);
};
let browser = null;
let page = null;

async function main() {
  await rig.claimDomain();
  rig.startSensorlessDaemon('rig-a');
  rig.startSensorlessDaemon('rig-b');
  const url = await rig.startGateway();
  await rig.waitFor('the gateway to hear rig-a and rig-b', async () => {
    rig.alive('rig-a');
    rig.alive('rig-b');
    const rigs = await (await rig.api('api/rigs')).json();
    return ['rig-a', 'rig-b'].every((id) => rigs.some((r) => r.device_id === id && r.alive));
  }, 30000);

  browser = await launchBrowser();
  page = await openPage(browser, url);
  // With several rigs the page picks one (the first alive) and asks for its stream only.
  const first = await waitForView(page, 'a rig chosen and its stream open',
    (v) => v.connection === 'open' && v.hello?.rig && v.hello.rig === v.currentRig && v.currentRig, { timeoutMs: 30000 });
  await page.waitForSelector('#rig-picker:not([hidden])', { timeout: 10000 });
  const options = await page.$$eval('#rig-picker option', (os) => os.map((o) => o.value));
  check(options.includes('rig-a') && options.includes('rig-b'), `picker offers ${options}`);
  const other = first === 'rig-a' ? 'rig-b' : 'rig-a';
  rig.log(`page chose ${first}; picker offers ${options.join(', ')}; switching to ${other}`);

  await page.selectOption('#rig-picker', other);
  await waitForView(page, `the socket reopened for ${other}`,
    (v, id) => v.connection === 'open' && v.currentRig === id && v.hello?.rig === id && v.opens >= 2, { arg: other, timeoutMs: 30000 });
  await rig.waitFor(`the health panel to name ${other}`, async () => (await page.textContent('#health')).includes(other), 15000);
  // The health panel shows every sensor the rig reports (GET /api/rigs, from the rig's Health) with its state,
  // and what is wrong stands out: a failed sensor in red, one still searching in amber.
  const expectedClass = (state) => (['stalled', 'lost', 'error'].includes(state) ? 'bad'
    : ['searching', 'connecting', 'connected', 'not_configured'].includes(state) ? 'warn' : '');
  const reported = await rig.waitFor(`${other}'s sensors in the panel as in /api/rigs`, async () => {
    const api = (await (await rig.api('api/rigs')).json()).find((r) => r.device_id === other);
    const shown = await page.$$eval('#health table tr', (rows) => rows.slice(1).map((tr) =>
      ({ name: tr.cells[0].textContent, state: tr.cells[1].textContent, className: tr.cells[1].className })));
    const same = api?.sensors?.length > 0 && api.sensors.length === shown.length &&
      api.sensors.every((s) => shown.some((r) => r.name === s.name && r.state === s.state && r.className === expectedClass(s.state)));
    return same ? shown : null;
  }, 15000);
  rig.log(`health panel: ${reported.map((r) => `${r.name} ${r.state}${r.className ? ` (${r.className})` : ''}`).join(', ')}`);
  const heard = await page.evaluate(() => Object.keys(window.thermolioView.rigs));
  rig.log(`switched: hello.rig ${other}; rigs heard on the sockets ${heard.join(', ')}`);

  // Read-only: the command buttons are disabled and a command sent anyway is refused with the gateway's words.
  check(await page.isDisabled('#command-panel button[data-verb=start]'), 'start is enabled on a read-only gateway');
  const answer = await page.evaluate(async (id) => {
    const r = await fetch(`api/rigs/${id}/command`, { method: 'POST', body: JSON.stringify({ verb: 'status' }) });
    return { status: r.status, body: await r.json() };
  }, other);
  check(answer.status === 403 && typeof answer.body.error === 'string', `read-only command: ${JSON.stringify(answer)}`);
  rig.log(`read-only gateway: ${answer.status} "${answer.body.error}"`);

  assertNoProblems(page, [/HTTP 403: POST .*\/command/]);
}

try {
  await main();
  rig.log('PASS');
} catch (e) {
  rig.failed = true;
  console.error(`FAIL [view-fleet]: ${e.message}`);
  for (const name of rig.processes.keys()) if (name !== 'domain-lock') console.error(`--- ${name} log (tail)\n${rig.logOf(name).slice(-1500)}`);
  if (page && !page.isClosed()) {
    await page.screenshot({ path: join(rig.work, 'page.png') }).catch(() => {});
    if (page.problems.length) console.error(`--- page problems\n  ${page.problems.join('\n  ')}`);
  }
  process.exitCode = 1;
} finally {
  await browser?.close();
  await rig.stopAll();
}
