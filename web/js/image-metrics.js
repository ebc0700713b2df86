// Error metrics between two 8-bit RGBA images, as idiff reports them: over
// the R, G and B channels, in 8-bit levels. A pixel is "off by more than k"
// when any of its channels differs by more than k levels.

export const kThresholds = [1, 2, 8];

/** @param a, b {data: Uint8ClampedArray, width, height} of the same size */
export function compareImages(a, b) {
  if (a.width !== b.width || a.height !== b.height)
    return { sameSize: false, sizes: [[a.width, a.height], [b.width, b.height]] };
  const pixels = a.width * a.height;
  let max = 0, sum = 0, sumSquares = 0, worst = -1;
  const over = kThresholds.map(() => 0);
  for (let p = 0; p < pixels; p++) {
    let pixelMax = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[4 * p + c] - b.data[4 * p + c]);
      sum += d;
      sumSquares += d * d;
      if (d > pixelMax) pixelMax = d;
    }
    if (pixelMax > max) { max = pixelMax; worst = p; }
    for (let t = 0; t < kThresholds.length; t++) if (pixelMax > kThresholds[t]) over[t]++;
  }
  const samples = pixels * 3;
  const rmse = Math.sqrt(sumSquares / samples);
  return {
    sameSize: true,
    width: a.width,
    height: a.height,
    maxAbs: max,
    meanAbs: sum / samples,
    rmse,
    psnr: rmse === 0 ? Infinity : 20 * Math.log10(255 / rmse),
    percentOver: Object.fromEntries(kThresholds.map((t, i) => [t, (100 * over[i]) / pixels])),
    worstPixel: worst < 0 ? null : { x: worst % a.width, y: Math.floor(worst / a.width) },
  };
}

/**
 * The difference image: |a − b| per channel times `gain`, or (mode "threshold")
 * pixels off by more than `threshold` levels in magenta over a dimmed copy of a.
 */
export function differenceImage(a, b, { mode = 'abs', gain = 1, threshold = 1 } = {}) {
  const out = new ImageData(a.width, a.height);
  for (let i = 0; i < a.data.length; i += 4) {
    const dr = Math.abs(a.data[i] - b.data[i]);
    const dg = Math.abs(a.data[i + 1] - b.data[i + 1]);
    const db = Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (mode === 'threshold') {
      const off = Math.max(dr, dg, db) > threshold;
      const gray = (a.data[i] + a.data[i + 1] + a.data[i + 2]) / 12;
      out.data[i] = off ? 255 : gray;
      out.data[i + 1] = off ? 0 : gray;
      out.data[i + 2] = off ? 255 : gray;
    } else {
      out.data[i] = dr * gain;
      out.data[i + 1] = dg * gain;
      out.data[i + 2] = db * gain;
    }
    out.data[i + 3] = 255;
  }
  return out;
}

/** A PNG (Blob) → {data, width, height}, decoded without colour management. */
export async function decodePng(blob) {
  const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const g = canvas.getContext('2d', { willReadFrequently: true });
  g.drawImage(bitmap, 0, 0);
  bitmap.close();
  return g.getImageData(0, 0, canvas.width, canvas.height);
}
