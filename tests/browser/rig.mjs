// A simulated rig and the gateway on loopback for a browser test, started as demo.sh and the integration
// tests start them: thermolio-sim --live (Livox + GigE Vision emulators), thermolio-daemon on them, and
// thermolio-view, in a DDS domain of their own. The domain is claimed with the same flock files as
// tests/integration/lib.sh, so a browser test and a shell test never share one. The emulated devices' ports
// (GigE Vision 3956, Livox 55000/65000) are fixed: ctest keeps such tests apart with the gige_loopback lock.
import { spawn } from 'node:child_process';
import { mkdtempSync, openSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export class LoopbackRig {
  // bin: folder of the thermolio-* programs; source: the source tree (deploy/ configs); webRoot: built app.
  constructor({ name, bin, source, webRoot, deviceAddress = '127.0.0.1' }) {
    this.name = name;
    this.deviceAddress = deviceAddress;
    this.bin = bin;
    this.source = source;
    this.webRoot = webRoot;
    this.work = mkdtempSync(join(tmpdir(), `thermolio-${name}.`));
    this.processes = new Map();
    this.failed = false;
  }

  log(message) {
    console.log(`[${this.name}] ${message}`);
  }

  // Holds /tmp/thermolio-dds-domain-N.lock through a child `flock` for as long as the test runs.
  async claimDomain() {
    for (let attempt = 0; attempt < 200; attempt++) {
      const candidate = 1 + ((process.pid + Math.floor(Math.random() * 1000) + attempt) % 200);
      const holder = spawn('flock', ['-n', '-E', '99', `/tmp/thermolio-dds-domain-${candidate}.lock`, '-c',
        'echo locked; exec sleep 86400'], { stdio: ['ignore', 'pipe', 'ignore'], detached: true });
      const locked = await new Promise((resolve) => {
        holder.stdout.once('data', () => resolve(true));
        holder.once('exit', () => resolve(false));
      });
      if (locked) {
        this.domain = candidate;
        this.processes.set('domain-lock', holder);
        this.env = {
          ...process.env,
          CYCLONEDDS_URI: `file://${this.source}/deploy/cyclonedds/loopback.xml,<Domain Id="${candidate}"/>`,
        };
        this.log(`work dir ${this.work}, DDS domain ${candidate}`);
        return candidate;
      }
    }
    throw new Error('no free DDS domain (all 200 locks under /tmp held)');
  }

  start(name, program, args) {
    const logFile = join(this.work, `${name}.log`);
    const fd = openSync(logFile, 'a');
    const child = spawn(join(this.bin, program), args, { env: this.env, stdio: ['ignore', fd, fd] });
    child.logFile = logFile;
    child.exited = null;
    child.once('exit', (code, signal) => (child.exited = { code, signal }));
    child.once('error', (e) => (child.exited = { error: `${program}: ${e.message}` }));
    this.processes.set(name, child);
    return child;
  }

  logOf(name) {
    const child = this.processes.get(name);
    return child && existsSync(child.logFile) ? readFileSync(child.logFile, 'utf8') : '';
  }

  alive(name) {
    const child = this.processes.get(name);
    if (!child || child.exited) throw new Error(`${name} exited (${JSON.stringify(child?.exited)}); its log:\n${this.logOf(name).slice(-3000)}`);
  }

  async waitFor(what, check, timeoutMs) {
    const deadline = Date.now() + timeoutMs;
    for (;;) {
      const value = await check();
      if (value) return value;
      if (Date.now() > deadline) throw new Error(`timed out after ${timeoutMs / 1000} s waiting for: ${what}`);
      await sleep(200);
    }
  }

  // The simulated walk under the overpass and the daemon on it (deploy/config/sim.yaml without the raw
  // topics, its 127.0.0.1 the device address; extra daemon keys as KEY=VALUE).
  async startRig(daemonSettings = []) {
    const truth = join(this.work, 'truth');
    this.start('sim', 'thermolio-sim', ['--scene', 'overpass', '--trajectory', 'walk', '--live', '--duration', '0', '--truth', truth,
      '--interface', this.deviceAddress, '--broadcast-address', this.deviceAddress]);
    await this.waitFor('the simulator to write truth/rig.yaml', () => {
      this.alive('sim');
      return existsSync(join(truth, 'rig.yaml')) && readFileSync(join(truth, 'rig.yaml'), 'utf8').length > 0;
    }, 20000);
    const config = readFileSync(join(this.source, 'deploy/config/sim.yaml'), 'utf8')
      .replace(/^  publish: true .*$/m, '  publish: false')
      .replaceAll('"127.0.0.1"', `"${this.deviceAddress}"`);
    writeFileSync(join(this.work, 'daemon.yaml'), `${config}\noutput:\n  directory: "${join(this.work, 'rig')}"\n`);
    this.start('daemon', 'thermolio-daemon', ['--config', join(this.work, 'daemon.yaml'), '--rig', join(truth, 'rig.yaml'),
      ...daemonSettings.flatMap((s) => ['--set', s])]);
  }

  // A daemon with no sensors configured (deploy/config defaults): a rig that is heard, answers commands and
  // has no model; several of them make a fleet without the simulator's fixed ports.
  startSensorlessDaemon(deviceId) {
    writeFileSync(join(this.work, 'sensorless.yaml'), `output:\n  directory: "${join(this.work, 'rigs')}"\n`);
    this.start(deviceId, 'thermolio-daemon', ['-c', join(this.work, 'sensorless.yaml'), '--device-id', deviceId]);
  }

  // thermolio-view on 127.0.0.1 (a free port unless given); resolves to its base URL.
  // name: a restarted gateway gets a new name (and log), so its URL is read from its own output.
  async startGateway({ name = 'view', port = 0, token = null } = {}) {
    const args = ['--bind', '127.0.0.1', '--port', String(port), '--web-root', this.webRoot];
    if (token) {
      writeFileSync(join(this.work, 'token'), `${token}\n`);
      args.push('--operator-token-file', join(this.work, 'token'));
    }
    this.start(name, 'thermolio-view', args);
    const url = await this.waitFor(`${name} to print its URL`, () => {
      this.alive(name);
      return /open (http:\/\/127\.0\.0\.1:\d+\/)/.exec(this.logOf(name))?.[1];
    }, 20000);
    this.log(`${name}: ${url}`);
    this.url = url;
    return url;
  }

  async api(path, options) {
    const response = await fetch(new URL(path, this.url), options);
    if (!response.ok) throw new Error(`${options?.method ?? 'GET'} ${path}: HTTP ${response.status}: ${await response.text()}`);
    return response;
  }

  // SIGINT, then SIGKILL after 10 s. The domain lock is flock and the sleep it runs, in a process group of their
  // own: both go at once (a sleep left behind would hold the lock, and this process's pipe, for a day).
  async stop(name) {
    const child = this.processes.get(name);
    if (!child) return;
    if (name === 'domain-lock') {
      child.stdout?.destroy();
      try {
        process.kill(-child.pid, 'SIGKILL');
      } catch {
        // already gone
      }
      this.processes.delete(name);
      return;
    }
    if (!child.exited) {
      child.kill('SIGINT');
      const deadline = Date.now() + 10000;
      while (!child.exited && Date.now() < deadline) await sleep(50);
      if (!child.exited) child.kill('SIGKILL');
      while (!child.exited) await sleep(50);
    }
    this.processes.delete(name);
  }

  async stopAll({ keepWork = false } = {}) {
    const views = [...this.processes.keys()].filter((n) => n.startsWith('view'));
    for (const name of [...views, ...this.processes.keys()]) await this.stop(name);
    if (keepWork || this.failed) this.log(`logs kept in ${this.work}`);
    else rmSync(this.work, { recursive: true, force: true });
  }
}
