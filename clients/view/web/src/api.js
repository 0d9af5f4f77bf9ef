// The gateway's small JSON API (PROTOCOL.md, HTTP). Errors come back as thrown Errors carrying the
// gateway's own words, so the page can show them as they are.

async function readJson(response, what) {
  const text = await response.text();
  let body = null;
  try {
    body = text ? JSON.parse(text) : null;
  } catch {
    throw new Error(`${what}: HTTP ${response.status}, not JSON: ${text.slice(0, 200)}`);
  }
  if (!response.ok) {
    const error = new Error(body?.error ?? `${what}: HTTP ${response.status}`);
    error.status = response.status;
    error.body = body;
    throw error;
  }
  return body;
}

export async function getSession() {
  return readJson(await fetch('api/session', { cache: 'no-store' }), 'GET /api/session');
}

export async function getRigs() {
  return readJson(await fetch('api/rigs', { cache: 'no-store' }), 'GET /api/rigs');
}

// verb: start | stop | save | lio-reset | status; argumentsObject e.g. {name} for save.
export async function sendCommand(deviceId, verb, argumentsObject, token) {
  const headers = { 'Content-Type': 'application/json' };
  if (token) headers.Authorization = `Bearer ${token}`;
  const response = await fetch(`api/rigs/${encodeURIComponent(deviceId)}/command`, {
    method: 'POST',
    headers,
    body: JSON.stringify({ verb, arguments: argumentsObject ?? {} }),
  });
  return readJson(response, `POST /api/rigs/${deviceId}/command`);
}

export function modelPlyUrl(deviceId) {
  return `api/rigs/${encodeURIComponent(deviceId)}/model.ply`;
}
