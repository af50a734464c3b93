#!/usr/bin/env node
// mcsp-view PLAN.json: shows a plan written by `mcsp-plan --json` in the web viewer, renders
// its steps to PNG files with headless Chromium, or its motion to a GIF or MP4 (with ffmpeg).
// See usage() below.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

import { frameTimes, hasMotion, motionTimeline } from '../src/motion.js';
import { parsePlan, parseStepList, PlanError } from '../src/plan.js';
import { BrowserMissing, chromiumPath, launchChromium, openViewer } from './browser.mjs';
import { startServer } from './serve.mjs';
import { FfmpegMissing, ffmpegArgs, ffmpegPath, runFfmpeg } from './video.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const DIST = process.env.MCSP_VIEWER_DIST || join(here, '..', 'dist');
const DEFAULT_PORT = 8765;
// A video is at most this many frames: beyond, a typo in --fps or --speed would keep the
// browser busy for hours and fill the disk with pictures.
const MAX_FRAMES = 3000;

// Exit codes, as mcsp-plan's where they overlap: 2 is always the user's input.
const EXIT_RENDER = 1;
const EXIT_INPUT = 2;
const EXIT_BROWSER = 3;

// The viewer's version is its package's (viewer/package.json), which CMake holds equal to the
// project's, so that `mcsp-view --version` says what every other program says.
function version() {
  return JSON.parse(readFileSync(join(here, '..', 'package.json'), 'utf8')).version;
}

function usage() {
  return `usage: mcsp-view PLAN.json [--open] [--serve PORT]
       mcsp-view PLAN.json --png DIR [--steps all|N,M,...] [--size WxH] [--strip FILE]
                 [--strip-cols N] [--chromium PATH]
       mcsp-view PLAN.json --gif OUT.gif|--mp4 OUT.mp4 [--fps N] [--speed S] [--size WxH]
                 [--ffmpeg PATH] [--chromium PATH]
  Shows a plan written by mcsp-plan --json.
  (default)        serve the viewer and the plan on http://127.0.0.1:${DEFAULT_PORT}/ until Ctrl-C
  --serve PORT     serve on this port instead (0: any free port); the address is printed
  --open           also open the address in the desktop's browser (xdg-open)
  --png DIR        render steps to DIR/step_NNN.png with headless Chromium, then exit
  --steps LIST     steps to render, 0-based: all (default) or a list such as 0,2,5
  --size WxH       picture size in pixels (default 960x720)
  --strip FILE     also tile the rendered steps into one PNG, left to right, row by row
  --strip-cols N   tiles per row of the strip (default: up to 5, rows balanced)
  --gif FILE       render the plan's motion (mcsp-plan --motion) to an animated GIF, then exit
  --mp4 FILE       the same as an H.264 MP4 (both may be given: the frames are shot once)
  --fps N          video frames per second (default 10, at most 60)
  --speed S        seconds of motion per second of video (default 1)
  --ffmpeg PATH    ffmpeg to put the frames together with (default: ffmpeg on PATH)
  --chromium PATH  browser to render with (default $MCSP_CHROMIUM or /usr/bin/chromium)
  -h, --help       this text;  --version  the program's version
  Exit 0: done; 1: the page could not render the plan (or ffmpeg failed); 2: bad input
  (arguments, missing or broken plan file, no motion for a video); 3: no usable Chromium or
  no ffmpeg.`;
}

class InputError extends Error {}

function parseArgs(argv) {
  const a = {
    plan: null, open: false, port: null, png: null, steps: undefined, size: '960x720', strip: null,
    gif: null, mp4: null, fps: 10, speed: 1,
  };
  // A positive number no larger than max, for --fps and --speed.
  const positive = (s, v, max) => {
    const x = Number(v);
    if (!/^\d*\.?\d+$/.test(v) || !(x > 0) || x > max) throw new InputError(`${s} wants a number > 0 and <= ${max}, got '${v}'`);
    return x;
  };
  for (let i = 0; i < argv.length; ++i) {
    const s = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new InputError(`${s} needs a value`);
      return argv[++i];
    };
    if (s === '-h' || s === '--help') {
      console.log(usage());
      process.exit(0);
    } else if (s === '--version') {
      console.log(`mcsp-view ${version()}`);
      process.exit(0);
    } else if (s === '--open') a.open = true;
    else if (s === '--serve') {
      const v = value();
      if (!/^\d+$/.test(v) || Number(v) > 65535) throw new InputError(`--serve wants a port 0-65535, got '${v}'`);
      a.port = Number(v);
    } else if (s === '--png') a.png = value();
    else if (s === '--steps') a.steps = value();
    else if (s === '--size') a.size = value();
    else if (s === '--strip') a.strip = value();
    else if (s === '--strip-cols') {
      const v = value();
      if (!/^[1-9]\d*$/.test(v)) throw new InputError(`--strip-cols wants a count > 0, got '${v}'`);
      a.stripCols = Number(v);
    } else if (s === '--gif') a.gif = value();
    else if (s === '--mp4') a.mp4 = value();
    else if (s === '--fps') a.fps = positive(s, value(), 60);
    else if (s === '--speed') a.speed = positive(s, value(), 100);
    else if (s === '--ffmpeg') a.ffmpeg = value();
    else if (s === '--chromium') a.chromium = value();
    else if (s.startsWith('-')) throw new InputError(`unknown option ${s}`);
    else if (a.plan === null) a.plan = s;
    else throw new InputError('one plan at a time');
  }
  if (a.plan === null) throw new InputError('no plan file given');
  const m = /^(\d+)x(\d+)$/.exec(a.size);
  if (!m || +m[1] < 64 || +m[2] < 64 || +m[1] > 4096 || +m[2] > 4096) {
    throw new InputError(`--size wants WxH with sides 64-4096, got '${a.size}'`);
  }
  a.width = +m[1];
  a.height = +m[2];
  if (!a.png && (a.steps !== undefined || a.strip || a.stripCols)) {
    throw new InputError('--steps, --strip and --strip-cols go with --png DIR');
  }
  if (a.png && (a.port !== null || a.open)) throw new InputError('--png renders and exits: no --serve or --open with it');
  a.video = a.gif !== null || a.mp4 !== null;
  const videoOnly = argv.some((x) => ['--fps', '--speed', '--ffmpeg'].includes(x));
  if (!a.video && videoOnly) throw new InputError('--fps, --speed and --ffmpeg go with --gif or --mp4');
  if (a.video && (a.png || a.port !== null || a.open)) {
    throw new InputError('--gif and --mp4 render and exit: no --png, --serve or --open with them');
  }
  return a;
}

// Reads and checks the plan before any server or browser starts, so that a missing or broken
// file is reported here, with its name, rather than as a page that cannot load.
function loadPlan(path) {
  if (!existsSync(path)) throw new InputError(`${path}: no such file`);
  if (!statSync(path).isFile()) throw new InputError(`${path}: not a file`);
  try {
    return parsePlan(readFileSync(path, 'utf8'), path);
  } catch (e) {
    if (e instanceof PlanError) throw new InputError(e.message);
    throw e;
  }
}

function checkDist() {
  if (!existsSync(join(DIST, 'index.html')) || !existsSync(join(DIST, 'viewer.js'))) {
    throw new InputError(`the viewer is not built (${DIST} has no index.html/viewer.js): run scripts/setup.sh`);
  }
}

async function serve(a) {
  const port = a.port ?? DEFAULT_PORT;
  let started;
  try {
    started = await startServer({ distDir: DIST, planPath: resolve(a.plan), port });
  } catch (e) {
    if (e.code === 'EADDRINUSE') {
      throw new InputError(`port ${port} is in use: pick another with --serve PORT (0 = any free port)`);
    }
    throw e;
  }
  console.log(`mcsp-view: serving ${a.plan} at ${started.url}  (Ctrl-C to stop)`);
  if (a.open) {
    const opener = ['xdg-open', 'sensible-browser'].find((c) =>
      (process.env.PATH || '').split(':').some((d) => d && existsSync(join(d, c))),
    );
    if (opener) spawn(opener, [started.url], { stdio: 'ignore', detached: true }).unref();
    else console.log('mcsp-view: no xdg-open here: open the address above in a browser');
  }
  const stop = () => started.server.close(() => process.exit(0));
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

// Tiles PNGs (all the same size) into one picture on a canvas of a blank page: the browser
// decodes and encodes, so no image library is needed.
async function tile(browser, pngs, cols, width, height) {
  const page = await browser.newPage();
  await page.setContent('<!doctype html><canvas id="c"></canvas>');
  const b64 = await page.evaluate(
    async ({ images, cols, width, height }) => {
      const gap = 4;
      const rows = Math.ceil(images.length / cols);
      // Tiles are scaled down when the strip would exceed 2400 px in width.
      const scale = Math.min(1, (2400 - gap * (cols + 1)) / (cols * width));
      const tw = Math.round(width * scale);
      const th = Math.round(height * scale);
      const c = document.getElementById('c');
      c.width = cols * tw + (cols + 1) * gap;
      c.height = rows * th + (rows + 1) * gap;
      const g = c.getContext('2d');
      g.fillStyle = '#ffffff';
      g.fillRect(0, 0, c.width, c.height);
      g.imageSmoothingQuality = 'high';
      for (let k = 0; k < images.length; ++k) {
        const blob = await (await fetch(`data:image/png;base64,${images[k]}`)).blob();
        const bmp = await createImageBitmap(blob);
        const x = gap + (k % cols) * (tw + gap);
        const y = gap + Math.floor(k / cols) * (th + gap);
        g.drawImage(bmp, x, y, tw, th);
      }
      return c.toDataURL('image/png').split(',')[1];
    },
    { images: pngs.map((p) => p.toString('base64')), cols, width, height },
  );
  await page.close();
  return Buffer.from(b64, 'base64');
}

// Opens the page as pictures show it (view and caption only, at --size), after it has drawn the
// plan; a plan it cannot show or a robot with nothing to draw ends the command.
async function openForPictures(a, browser, url) {
  const view = await openViewer(browser, `${url}?plan=plan.json&mode=render`, { width: a.width, height: a.height });
  if (view.state !== 'ready') {
    const e = new Error(`the viewer could not show ${a.plan}: ${view.error}`);
    e.exitCode = EXIT_RENDER;
    throw e;
  }
  const { warnings, emptyRobots } = await view.page.evaluate(() => ({
    warnings: window.mcspViewer.warnings,
    emptyRobots: window.mcspViewer.emptyRobots,
  }));
  for (const w of warnings) console.error(`mcsp-view: warning: ${w}`);
  if (emptyRobots.length > 0) {
    const e = new Error(`nothing to draw of robot ${emptyRobots.map((n) => `'${n}'`).join(', ')}`);
    e.exitCode = EXIT_RENDER;
    throw e;
  }
  return view;
}

async function renderPngs(a, plan) {
  let steps;
  try {
    steps = parseStepList(a.steps, plan.steps.length);
  } catch (e) {
    throw new InputError(e.message);
  }
  chromiumPath(a.chromium); // a missing browser is reported before anything starts
  const { server, url } = await startServer({ distDir: DIST, planPath: resolve(a.plan) });
  let browser;
  try {
    browser = await launchChromium(a.chromium);
    mkdirSync(a.png, { recursive: true });
    const view = await openForPictures(a, browser, url);
    const pngs = [];
    for (const i of steps) {
      await view.page.evaluate((n) => window.mcspViewer.setStep(n), i);
      const png = await view.page.screenshot({ type: 'png' });
      const file = join(a.png, `step_${String(i).padStart(3, '0')}.png`);
      writeFileSync(file, png);
      pngs.push(png);
      console.log(`mcsp-view: wrote ${file}  (step ${i}: ${plan.steps[i].change || ''})`);
    }
    if (a.strip) {
      const n = pngs.length;
      const cols = Math.min(n, a.stripCols ?? Math.ceil(n / Math.ceil(n / 5)));
      const strip = await tile(browser, pngs, cols, a.width, a.height);
      mkdirSync(dirname(resolve(a.strip)), { recursive: true });
      writeFileSync(a.strip, strip);
      console.log(`mcsp-view: wrote ${a.strip}  (${n} steps, ${cols} per row)`);
    }
  } finally {
    if (browser) await browser.close();
    server.close();
  }
}

// The motion to a GIF and/or MP4: one frame every speed/fps seconds of motion, shot by the page
// into a temporary directory, which ffmpeg then reads.
async function renderVideo(a, plan) {
  if (!hasMotion(plan)) {
    throw new InputError(
      `${a.plan} has no motion to animate: write one with mcsp-plan SCENARIO --motion --json PLAN.json ` +
        '(or mcsp-motion SCENARIO PLAN.pb --json PLAN.json)',
    );
  }
  const { duration } = motionTimeline(plan);
  const times = frameTimes(duration, a.fps, a.speed);
  if (times.length > MAX_FRAMES) {
    throw new InputError(
      `${times.length} frames for ${duration.toFixed(2)} s of motion at --fps ${a.fps} --speed ${a.speed}: ` +
        `more than ${MAX_FRAMES}; lower --fps or raise --speed`,
    );
  }
  // What is missing is reported before anything starts.
  const ffmpeg = ffmpegPath(a.ffmpeg);
  chromiumPath(a.chromium);
  const frames = mkdtempSync(join(tmpdir(), 'mcsp-view-frames-'));
  const { server, url } = await startServer({ distDir: DIST, planPath: resolve(a.plan) });
  let browser;
  try {
    browser = await launchChromium(a.chromium);
    const view = await openForPictures(a, browser, url);
    console.log(
      `mcsp-view: ${times.length} frames of ${duration.toFixed(2)} s of motion at ${a.speed}x, ${a.fps} frames/s`,
    );
    for (const [f, t] of times.entries()) {
      await view.page.evaluate((x) => window.mcspViewer.setTime(x), t);
      const png = await view.page.screenshot({ type: 'png' });
      writeFileSync(join(frames, `frame_${String(f).padStart(5, '0')}.png`), png);
    }
    for (const [kind, out] of [['gif', a.gif], ['mp4', a.mp4]]) {
      if (!out) continue;
      mkdirSync(dirname(resolve(out)), { recursive: true });
      await runFfmpeg(ffmpeg, ffmpegArgs(frames, a.fps, kind, out));
      const kb = (statSync(out).size / 1024).toFixed(0);
      console.log(`mcsp-view: wrote ${out}  (${times.length} frames, ${(times.length / a.fps).toFixed(1)} s, ${kb} KiB)`);
    }
  } finally {
    if (browser) await browser.close();
    server.close();
    rmSync(frames, { recursive: true, force: true });
  }
}

async function main() {
  let a;
  try {
    a = parseArgs(process.argv.slice(2));
    const plan = loadPlan(a.plan);
    checkDist();
    if (a.png) await renderPngs(a, plan);
    else if (a.video) await renderVideo(a, plan);
    else await serve(a);
  } catch (e) {
    if (e instanceof InputError) {
      console.error(`mcsp-view: ${e.message}`);
      if (!a) console.error("Try 'mcsp-view --help' for more information.");
      process.exit(EXIT_INPUT);
    }
    if (e instanceof BrowserMissing || e instanceof FfmpegMissing) {
      console.error(`mcsp-view: ${e.message}`);
      process.exit(EXIT_BROWSER);
    }
    console.error(`mcsp-view: ${e.message}`);
    process.exit(e.exitCode ?? EXIT_RENDER);
  }
}

main();
