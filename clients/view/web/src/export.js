// What an engineer takes away from the page: the view as a PNG, the model as the daemon's own PLY.
import { modelPlyUrl } from './api.js';

function stampForName(date = new Date()) {
  return date.toISOString().replace(/[:]/g, '').replace(/\..*$/, 'Z');
}

export async function downloadScreenshot(scene, deviceId) {
  const blob = await scene.screenshot();
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = `${deviceId ?? 'thermolio'}-view-${stampForName()}.png`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// The link is a plain GET the browser downloads itself: the model can be hundreds of MB.
export function pointPlyLink(anchor, deviceId) {
  if (!deviceId) {
    anchor.removeAttribute('href');
    return;
  }
  anchor.href = modelPlyUrl(deviceId);
  anchor.download = `${deviceId}-model.ply`;
}
