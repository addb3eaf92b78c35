// What a widget's Save button gives: the downloaded file, after checking its name; and whether a
// saved chart draws what the page draws.
import { expect } from '@playwright/test';
import { readFileSync } from 'node:fs';

/** Clicks `button` (a locator) and returns the saved file's bytes; its name must be `name` (or match it). */
export async function savedBytes(page, button, name) {
  const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
  if (typeof name === 'string') expect(download.suggestedFilename()).toBe(name);
  else expect(download.suggestedFilename()).toMatch(name);
  return readFileSync(await download.path());
}

/** The same, as text. */
export async function savedFile(page, button, name) {
  return (await savedBytes(page, button, name)).toString('utf8');
}

/**
 * Runs `compare(images, extra)` in a blank page of `page`'s browser (no CSP, nothing loaded),
 * with the PNG files `pngs` (Buffers) decoded to ImageData.
 */
async function withPixels(page, pngs, compare, extra) {
  const blank = await page.context().newPage();
  try {
    return await blank.evaluate(async ([pngs, compare, extra]) => {
      const images = await Promise.all(pngs.map(async (b64) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        [c.width, c.height] = [img.naturalWidth, img.naturalHeight];
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        return g.getImageData(0, 0, c.width, c.height);
      }));
      return new Function('images', 'extra', `return (${compare})(images, extra)`)(images, extra);
    }, [pngs.map((b) => b.toString('base64')), compare.toString(), extra]);
  } finally {
    await blank.close();
  }
}

/**
 * How a saved SVG file draws on its own, as an image (no stylesheet, no script: the way a slide
 * or a report shows it), against `chart`, the locator of the `<svg>` it was saved from:
 * `{ page, file }` sizes in pixels, and `differ`, the larger share, in either picture, of pixels
 * whose colour the other has nowhere within a pixel (to `step` in each channel: anti-aliased
 * edges and glyphs move a little); `shot` and `drawn`, the two pictures as PNG.
 */
export async function compareDrawing(page, chart, file, step = 48) {
  const shot = await chart.screenshot();
  const alone = await page.context().newPage();
  let drawn;
  try {
    await alone.setContent(`<body style="margin:0"><img id="file" src="data:image/svg+xml;base64,${Buffer.from(file).toString('base64')}"></body>`);
    await alone.locator('#file').evaluate((img) => img.decode());
    drawn = await alone.locator('#file').screenshot();
  } finally {
    await alone.close();
  }
  return withPixels(page, [shot, drawn], ([p, q], step) => {
    // A pixel of one picture matches if the other has a pixel of its colour (within `step` in
    // each channel) at most one pixel away: the chart may sit half a pixel off the page's grid.
    const missing = (a, b) => {
      let n = 0;
      for (let y = 0; y < a.height; y++) {
        for (let x = 0; x < a.width; x++) {
          const i = 4 * (y * a.width + x);
          let found = false;
          for (let dy = -1; dy <= 1 && !found; dy++) {
            for (let dx = -1; dx <= 1 && !found; dx++) {
              const [u, v] = [x + dx, y + dy];
              if (u < 0 || v < 0 || u >= b.width || v >= b.height) continue;
              const j = 4 * (v * b.width + u);
              found = [0, 1, 2].every((k) => Math.abs(a.data[i + k] - b.data[j + k]) <= step);
            }
          }
          n += !found;
        }
      }
      return n / (a.width * a.height);
    };
    return { page: [p.width, p.height], file: [q.width, q.height], differ: Math.max(missing(p, q), missing(q, p)) };
  }, step).then((got) => ({ ...got, shot, drawn }));
}

/**
 * The saved PNG `bytes` against `canvas` (an element handle in the page) as it is now: both
 * sizes, and how many of the canvas's channels the file gives otherwise.
 */
export async function compareCanvas(page, canvas, bytes) {
  const shown = await canvas.evaluate((c) => {
    const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let text = '';
    for (let i = 0; i < data.length; i += 0x8000) text += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, raw: btoa(text) };
  });
  return withPixels(page, [bytes], ([file], shown) => {
    const raw = atob(shown.raw);
    let differ = 0;
    if (file.data.length === raw.length) for (let i = 0; i < raw.length; i++) differ += file.data[i] !== raw.charCodeAt(i);
    return { canvas: [shown.width, shown.height], file: [file.width, file.height], differ, of: raw.length };
  }, shown);
}
