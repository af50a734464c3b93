// Shared by the viewer tests: where things are, a server + browser around a test, and pixel
// statistics of PNG screenshots (decoded with pngjs, so the checks do not trust the browser).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';

import { launchChromium, openViewer } from '../bin/browser.mjs';
import { startServer } from '../bin/serve.mjs';

export const VIEWER_DIR = join(dirname(fileURLToPath(import.meta.url)), '..');
export const DIST = join(VIEWER_DIR, 'dist');
// The page's clear colour (COLOURS.background in src/scene.js).
export const BACKGROUND = [0xee, 0xf0, 0xf3];

export function tempDir(prefix) {
  const d = mkdtempSync(join(tmpdir(), prefix));
  return { path: d, remove: () => rmSync(d, { recursive: true, force: true }) };
}

// Serves dist/ with planPath as /plan.json, opens the viewer in headless Chromium and waits
// until it is ready or has failed. close() ends both.
export async function openPlan(browser, planPath, opts = {}) {
  const { server, url } = await startServer({ distDir: DIST, planPath });
  const query = opts.query ?? '';
  const view = await openViewer(browser, `${url}?plan=plan.json${query}`, opts);
  return {
    ...view,
    url,
    close: async () => {
      await view.page.close();
      await new Promise((r) => server.close(r));
    },
  };
}

export { launchChromium };

export function decodePng(buffer) {
  return PNG.sync.read(buffer);
}

// Fraction of pixels that differ from colour by more than tol in some channel.
export function fractionNot(png, colour, tol = 24) {
  const d = png.data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - colour[0]) > tol || Math.abs(d[i + 1] - colour[1]) > tol || Math.abs(d[i + 2] - colour[2]) > tol) ++n;
  }
  return n / (png.width * png.height);
}

// Fraction of pixels where two same-size images differ by more than tol in some channel.
export function fractionDiffering(a, b, tol = 24) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images of different sizes');
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    for (let k = 0; k < 3; ++k) {
      if (Math.abs(a.data[i + k] - b.data[i + k]) > tol) {
        ++n;
        break;
      }
    }
  }
  return n / (a.width * a.height);
}

// Standard deviation of luminance: 0 for a blank picture.
export function luminanceStd(png) {
  const d = png.data;
  let s = 0;
  let s2 = 0;
  const n = png.width * png.height;
  for (let i = 0; i < d.length; i += 4) {
    const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
    s += y;
    s2 += y * y;
  }
  return Math.sqrt(Math.max(0, s2 / n - (s / n) ** 2));
}
