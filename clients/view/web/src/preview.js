// The thermal camera's live preview beside the 3D view, in the same palette and range as the model, so a
// hot spot looks the same in both. The gateway's image is 8-bit grey: level 0 is min_temperature_c, 255 is
// max_temperature_c (PROTOCOL.md); each pixel is mapped back to °C and through the palette.
import { colourAt, LUT_SIZE } from './palette.js';

export class ThermalPreview {
  constructor({ canvas, info, palette }) {
    this.canvas = canvas;
    this.info = info;
    this.palette = palette;
    this.busy = false;
    this.latest = null;
    this.lastImage = null;
    palette.onChange(() => this.redraw());
  }

  // Keeps only the newest image while one is being decoded: previews are for now, not for history.
  push(header, payload) {
    this.latest = { header, payload };
    if (!this.busy) this.next();
  }

  async next() {
    const item = this.latest;
    this.latest = null;
    if (!item) return;
    this.busy = true;
    try {
      const type = item.header.encoding === 'jpeg' ? 'image/jpeg' : 'image/png';
      const bitmap = await createImageBitmap(new Blob([item.payload], { type }));
      this.lastImage = { header: item.header, bitmap };
      this.redraw();
    } catch (e) {
      this.info.textContent = `preview ${item.header.frame_number}: cannot decode ${item.header.encoding}: ${e.message}`;
    } finally {
      this.busy = false;
      if (this.latest) this.next();
    }
  }

  redraw() {
    if (!this.lastImage) return;
    const { header, bitmap } = this.lastImage;
    if (this.canvas.width !== bitmap.width || this.canvas.height !== bitmap.height) {
      this.canvas.width = bitmap.width;
      this.canvas.height = bitmap.height;
    }
    const context = this.canvas.getContext('2d', { willReadFrequently: true });
    context.drawImage(bitmap, 0, 0);
    const image = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const lut = this.levelColours(header.min_temperature_c, header.max_temperature_c);
    const data = image.data;
    for (let i = 0; i < data.length; i += 4) {
      const level = data[i];
      data[i] = lut[level * 3];
      data[i + 1] = lut[level * 3 + 1];
      data[i + 2] = lut[level * 3 + 2];
    }
    context.putImageData(image, 0, 0);
    this.info.textContent = `frame ${header.frame_number} · ${header.min_temperature_c.toFixed(1)} … ` +
      `${header.max_temperature_c.toFixed(1)} °C in the image`;
  }

  // Colour of each grey level 0..255 under the current palette and range.
  levelColours(minC, maxC) {
    const lut = new Uint8Array(256 * 3);
    const span = Math.max(this.palette.max - this.palette.min, 1e-6);
    for (let level = 0; level < 256; level++) {
      const t = minC + (level / 255) * (maxC - minC);
      const f = Math.round(((t - this.palette.min) / span) * (LUT_SIZE - 1)) / (LUT_SIZE - 1);
      lut.set(colourAt(this.palette.name, f), level * 3);
    }
    return lut;
  }
}
