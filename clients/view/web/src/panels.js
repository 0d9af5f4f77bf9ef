// The panels beside the view: the rig's health (what is wrong must stand out), the fleet picker, the
// operator's commands with the rig's own reply, the anomaly list. They only render what they are given;
// main.js decides what arrives where.

const BAD_LIO = new Set(['degenerate', 'diverged']);
const BAD_SENSOR = new Set(['stalled', 'lost', 'error']);
const WAITING_SENSOR = new Set(['searching', 'connecting', 'connected', 'not_configured']);

function formatBytes(n) {
  if (!Number.isFinite(n)) return '–';
  const units = ['B', 'kB', 'MB', 'GB', 'TB'];
  let v = n;
  let u = 0;
  while (v >= 1000 && u < units.length - 1) {
    v /= 1000;
    u += 1;
  }
  return `${v.toFixed(v < 10 && u > 0 ? 1 : 0)} ${units[u]}`;
}

function cell(row, text, className) {
  const td = row.insertCell();
  td.textContent = text;
  if (className) td.className = className;
  return td;
}

export function renderHealth(element, rig) {
  element.replaceChildren();
  if (!rig) {
    element.textContent = 'no rig heard yet';
    element.className = 'muted';
    return;
  }
  element.className = '';
  const summary = document.createElement('div');
  const lio = rig.lio_status ?? 'unknown';
  const lioSpan = document.createElement('span');
  lioSpan.textContent = `LIO ${lio}`;
  if (BAD_LIO.has(lio)) lioSpan.className = 'bad';
  summary.append(
    `${rig.device_id} · ${rig.alive === false ? 'not heard for ' + Math.round(rig.last_heard_s ?? 0) + ' s' : rig.state ?? ''} · `,
    lioSpan,
    ` · CPU ${Number.isFinite(rig.cpu_percent) ? rig.cpu_percent.toFixed(0) : '–'} % · disk free ${formatBytes(rig.disk_free_bytes)}`,
  );
  if (rig.alive === false) summary.classList.add('bad');
  element.append(summary);

  const sensors = document.createElement('table');
  const head = sensors.createTHead().insertRow();
  for (const h of ['sensor', 'state', 'rate', 'drops']) head.append(Object.assign(document.createElement('th'), { textContent: h }));
  for (const s of rig.sensors ?? []) {
    const row = sensors.insertRow();
    row.title = s.detail ?? '';
    cell(row, s.name);
    cell(row, s.state, BAD_SENSOR.has(s.state) ? 'bad' : WAITING_SENSOR.has(s.state) ? 'warn' : '');
    cell(row, Number.isFinite(s.rate_hz) ? `${s.rate_hz.toFixed(1)} Hz` : '–');
    cell(row, `${s.dropped ?? 0}${s.malformed ? ` (+${s.malformed} bad)` : ''}`, s.dropped || s.malformed ? 'warn' : '');
  }
  element.append(sensors);

  const queues = (rig.queues ?? []).filter((q) => q.dropped > 0 || q.depth >= q.capacity * 0.8);
  const queueLine = document.createElement('div');
  const dropped = (rig.queues ?? []).reduce((n, q) => n + (q.dropped ?? 0), 0);
  queueLine.textContent = queues.length === 0 ? `queues fine (${dropped} dropped)`
    : queues.map((q) => `${q.name} ${q.depth}/${q.capacity}, ${q.dropped} dropped`).join(' · ');
  if (queues.length) queueLine.className = 'warn';
  element.append(queueLine);
}

// The fleet picker shows only when there is a choice.
export function renderFleet(select, rigs, current) {
  const ids = rigs.map((r) => r.device_id);
  select.hidden = ids.length < 2 && (ids.length === 0 || ids[0] === current);
  const existing = [...select.options].map((o) => o.value);
  if (existing.join('\n') !== ids.join('\n')) {
    select.replaceChildren(...rigs.map((r) => new Option(`${r.device_id}${r.alive === false ? ' (silent)' : ''}`, r.device_id)));
  }
  if (current) select.value = current;
}

export function renderRigStatus(element, rig) {
  const lio = rig?.lio_status ?? '';
  element.textContent = rig ? `${rig.state ?? ''} · ${lio}` : '';
  element.className = `rig-status ${BAD_LIO.has(lio) ? lio : ''}`;
}

export function renderCommandReply(element, reply) {
  if (!reply) {
    element.textContent = '';
    return;
  }
  element.className = reply.ok ? '' : 'bad';
  element.textContent = reply.ok ? `${reply.verb}: ${reply.message}` : `${reply.verb} refused: ${reply.message}`;
}

export function renderAnomalies(list, anomalies, onSelect) {
  list.replaceChildren();
  if (anomalies.length === 0) {
    list.append(Object.assign(document.createElement('li'), { className: 'muted', textContent: 'none' }));
    return;
  }
  for (const a of [...anomalies].sort((x, y) => Math.abs(y.delta_temperature_c) - Math.abs(x.delta_temperature_c))) {
    const li = document.createElement('li');
    const sign = a.delta_temperature_c >= 0 ? '+' : '';
    li.textContent = `${a.kind}: ΔT ${sign}${a.delta_temperature_c.toFixed(1)} °C, ${a.area_m2.toFixed(2)} m², ` +
      `confidence ${(a.confidence * 100).toFixed(0)} %`;
    li.addEventListener('click', () => onSelect(a));
    list.append(li);
  }
}
