// Headless Chromium through playwright-core, with Debian's chromium (playwright-core never
// downloads a browser of its own). The flags keep it off the network: this machine has none,
// and without them Chromium retries its background connections at every start.
import { accessSync, constants } from 'node:fs';

export const DEFAULT_CHROMIUM = '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--no-sandbox', // root in a container: Chromium's sandbox cannot start
  '--disable-gpu', // no GPU here: WebGL runs on SwiftShader (next two flags)
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-default-apps',
  '--disable-extensions',
  '--metrics-recording-only',
  '--no-default-browser-check',
];

export class BrowserMissing extends Error {}

// The browser to use: an explicit path, else $MCSP_CHROMIUM, else Debian's. Throws
// BrowserMissing naming what to install when it is not there.
export function chromiumPath(explicit) {
  const path = explicit || process.env.MCSP_CHROMIUM || DEFAULT_CHROMIUM;
  try {
    accessSync(path, constants.X_OK);
  } catch {
    throw new BrowserMissing(
      `no Chromium at ${path}: install Debian's chromium (scripts/setup.sh, or ` +
        'apt-get install chromium), or name one with --chromium PATH or MCSP_CHROMIUM',
    );
  }
  return path;
}

export async function launchChromium(explicitPath) {
  const executablePath = chromiumPath(explicitPath);
  const { chromium } = await import('playwright-core');
  try {
    return await chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS, timeout: 60000 });
  } catch (e) {
    throw new BrowserMissing(`Chromium at ${executablePath} did not start: ${e.message.split('\n')[0]}`);
  }
}

// Opens the viewer at url and waits until it has drawn the plan or given up with an error
// message; resolves to { page, state, error, steps }.
export async function openViewer(browser, url, { width = 1280, height = 720, timeoutMs = 60000 } = {}) {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  const consoleErrors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(m.text());
  });
  page.on('pageerror', (e) => consoleErrors.push(e.message));
  await page.goto(url, { waitUntil: 'load', timeout: timeoutMs });
  await page.waitForFunction(
    () => window.mcspViewer && (window.mcspViewer.state === 'ready' || window.mcspViewer.state === 'error'),
    null,
    { timeout: timeoutMs },
  );
  const info = await page.evaluate(() => ({
    state: window.mcspViewer.state,
    error: window.mcspViewer.error,
    steps: window.mcspViewer.steps,
  }));
  return { page, consoleErrors, ...info };
}
