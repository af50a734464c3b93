// The page on a plan with motion (MCSP_PLAN=a plan JSON from mcsp-plan --motion): its clock
// covers the samples, a time poses the robots as that sample has them (the moving sole its gap
// off the ground, the bearing soles on the planner's points), time between samples is
// interpolated, the step controls jump to the steps' times, playback, speed and scrubbing move
// the clock, and a failed transition holds its step with the failure on the panel.
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { FAILED_HOLD_S } from '../src/motion.js';
import { launchChromium, openPlan, tempDir } from './helpers.mjs';

const planPath = process.env.MCSP_PLAN;
if (!planPath) throw new Error('set MCSP_PLAN to a plan JSON file with motion (mcsp-plan --motion)');
// Read independently of the page, as the expected values.
const plan = JSON.parse(readFileSync(planPath, 'utf8'));
if (!Array.isArray(plan.motion) || plan.motion.length === 0) throw new Error(`${planPath} has no motion`);
const samples = plan.motion.flatMap((m) => m.samples);
const solvedAll = plan.motion.every((m) => m.status === 'solved');
const free = plan.robots.find((r) => r.kind === 'free_base').name;

let browser;
let view;
let tmp;
before(async () => {
  browser = await launchChromium();
  tmp = tempDir('mcsp-viewer-motion-');
  view = await openPlan(browser, planPath, { width: 1000, height: 700 });
});
after(async () => {
  await view?.close();
  await browser?.close();
  tmp?.remove();
});

const api = (page, f, arg) => page.evaluate(f, arg);
const dist = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);

// The worst distance between the planner's bearer vertices (forces' points, or contacts'
// points) and the page's own posing of those surfaces.
async function bearerMismatch(page, entries) {
  let worst = 0;
  for (const c of entries) {
    const points = c.points.map((p) => p.point ?? p);
    const mine = await api(page, (b) => window.mcspViewer.surfaceWorldPoints(b), c.bearer);
    assert.ok(mine, `no surface ${c.bearer} in the page`);
    for (const p of points) worst = Math.max(worst, Math.min(...mine.map((q) => dist(p, q))));
  }
  return worst;
}

test('the page has the motion: its clock, the steps on it, every sample', async () => {
  assert.equal(view.state, 'ready', `page error: ${view.error}`);
  assert.deepEqual(view.consoleErrors, []);
  const info = await api(view.page, () => ({
    has: window.mcspViewer.hasMotion,
    duration: window.mcspViewer.duration,
    stepTimes: window.mcspViewer.stepTimes,
    samples: window.mcspViewer.motionSamples,
    warnings: window.mcspViewer.warnings,
  }));
  assert.ok(info.has);
  assert.deepEqual(info.warnings, []);
  assert.equal(info.samples.length, samples.length);
  assert.ok(await view.page.locator('#motion').isVisible(), 'no motion controls');
  if (solvedAll) {
    // With nothing held for a failure, the page's clock is the samples' own.
    assert.equal(info.duration, samples.at(-1).time);
    assert.deepEqual(info.samples.map((s) => s.time), samples.map((s) => s.time));
    for (const m of plan.motion) assert.equal(info.stepTimes[m.from_step], m.samples[0].time);
  }
  assert.deepEqual(info.samples.map((s) => s.phase), samples.map((s) => s.phase));
  const d = info.duration.toFixed(2);
  assert.equal(await view.page.locator('#time-label').textContent(), `t = 0.00 s / ${d} s`);
});

test('a lift-off time poses the robot as its sample has it', async () => {
  const page = view.page;
  // The lift-off sample with the widest gap, so that no neighbour has the same.
  let best = null;
  for (const [k, m] of plan.motion.entries()) {
    for (const [i, s] of m.samples.entries()) {
      if (s.phase === 'lift_off' && s.clearance && (!best || s.clearance.gap > best.s.clearance.gap)) best = { k, i, s };
    }
  }
  assert.ok(best, 'the motion has no lift-off sample with a clearance');
  const { s } = best;
  const state = await api(page, (t) => window.mcspViewer.setTime(t), s.time);
  assert.equal(state.kind, 'motion');
  assert.equal(state.phase, 'lift_off');
  assert.equal(state.transition, best.k);
  assert.equal(state.sampleIndex, best.i);
  assert.equal(state.alpha, 0);
  assert.match(await page.locator('#motion-state').textContent(), new RegExp(`lift-off of ${s.clearance.surface1}`));

  const pose = await api(page, (r) => window.mcspViewer.robotPose(r), free);
  assert.ok(dist(pose.position, s.base[free].position) < 1e-9, `base at ${pose.position}, sample ${s.base[free].position}`);
  const q = s.base[free].quaternion;
  const dot = Math.abs(pose.quaternion.reduce((a, x, i) => a + x * q[i], 0));
  assert.ok(dot > 1 - 1e-9, `base orientation differs (|q·q'| = ${dot})`);

  // The bearing soles on the planner's vertices at this sample.
  const bearing = s.forces.filter((f) => f.points);
  assert.ok(bearing.length > 0);
  const worst = await bearerMismatch(page, bearing);
  console.log(`# bearer vertices at the lift-off sample: worst ${worst.toExponential(2)} m`);
  assert.ok(worst < 1e-6, `bearer surfaces off by ${worst} m`);

  // The moving sole held parallel to its surface, the sample's gap off it along the normal.
  const ground = await api(page, (n) => window.mcspViewer.surfaceWorldPoints(n), s.clearance.surface2);
  const sole = await api(page, (n) => window.mcspViewer.surfaceWorldPoints(n), s.clearance.surface1);
  const u = ground[1].map((x, i) => x - ground[0][i]);
  const v = ground[2].map((x, i) => x - ground[0][i]);
  const nrm = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const len = Math.hypot(...nrm);
  const gaps = sole.map((p) => Math.abs(nrm.reduce((a, x, i) => a + (x / len) * (p[i] - ground[0][i]), 0)));
  console.log(`# ${s.clearance.surface1} gaps ${gaps.map((g) => g.toExponential(9)).join(' ')} m, sample ${s.clearance.gap} m`);
  for (const g of gaps) assert.ok(Math.abs(g - s.clearance.gap) < 1e-6, `${s.clearance.surface1} is ${g} m off, not ${s.clearance.gap}`);
});

test('between two samples the posture is interpolated', async () => {
  const m = plan.motion.find((t) => t.samples.length > 3);
  const [a, b] = [m.samples[1], m.samples[2]];
  assert.ok(b.time > a.time);
  const state = await api(view.page, (t) => window.mcspViewer.setTime(t), (a.time + b.time) / 2);
  assert.equal(state.kind, 'motion');
  assert.ok(Math.abs(state.alpha - 0.5) < 1e-9);
  const pose = await api(view.page, (r) => window.mcspViewer.robotPose(r), free);
  const want = a.base[free].position.map((x, i) => (x + b.base[free].position[i]) / 2);
  assert.ok(dist(pose.position, want) < 1e-9, `base at ${pose.position}, halfway ${want}`);
});

test('step controls jump to the steps’ times', async () => {
  const page = view.page;
  const now = () => api(page, () => ({ t: window.mcspViewer.currentTime, step: window.mcspViewer.currentStep }));
  const times = await api(page, () => window.mcspViewer.stepTimes);
  const i = Math.min(2, plan.steps.length - 1);
  await page.locator('#steps li').nth(i).click();
  assert.deepEqual(await now(), { t: times[i], step: i });
  assert.match(await page.locator('#stance').textContent(), new RegExp(`Stance σ${i} `));
  // The step's own posture: its contacts' bearers on the planner's points.
  const worst = await bearerMismatch(page, [...plan.steps[i].contacts, ...(plan.steps[i].released ?? [])]);
  assert.ok(worst < 1e-6, `step ${i}: bearer surfaces off by ${worst} m`);
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await now(), { t: times[i + 1], step: i + 1 });
  // From inside a transition, back is to its start.
  await api(page, (t) => window.mcspViewer.setTime(t), (times[i] + times[i + 1]) / 2);
  await page.keyboard.press('ArrowLeft');
  assert.deepEqual(await now(), { t: times[i], step: i });
  await page.keyboard.press('End');
  assert.deepEqual(await now(), { t: times.at(-1), step: plan.steps.length - 1 });
  await page.keyboard.press('Home');
  assert.deepEqual(await now(), { t: 0, step: 0 });
});

test('play, speed and the time slider move the clock', async () => {
  const page = view.page;
  const duration = await api(page, () => window.mcspViewer.duration);
  await page.selectOption('#speed', '4');
  await api(page, (t) => window.mcspViewer.setTime(t), 0);
  await page.click('#play');
  // Clock against wall time over a second of playback, measured in the page (a click here can
  // take long enough to blur it); paused there too, before the clock reaches the end.
  const run = await api(page, async () => {
    const v = window.mcspViewer;
    const t0 = v.currentTime;
    const w0 = performance.now();
    await new Promise((r) => setTimeout(r, 1000));
    const t1 = v.currentTime;
    const w1 = performance.now();
    v.pause();
    return { motion: t1 - t0, wall: (w1 - w0) / 1000, end: t1 };
  });
  assert.equal(await api(page, () => window.mcspViewer.playing), false);
  console.log(`# 4x: ${run.motion.toFixed(2)} s of motion in ${run.wall.toFixed(2)} s`);
  // At 1x the clock could not pass the wall time; at 4x it runs well ahead of it.
  assert.ok(run.motion > 2 * run.wall || run.end >= duration, `the clock moved ${run.motion} s in ${run.wall} s at 4x`);
  const after = await api(page, () => window.mcspViewer.currentTime);
  await page.waitForTimeout(300);
  assert.equal(await api(page, () => window.mcspViewer.currentTime), after, 'the clock runs on after pause');
  // As the browser writes a range's value (no trailing zeros), which fill() insists on.
  const mid = String(Number((duration / 2).toFixed(3)));
  await page.locator('#time-slider').fill(mid);
  assert.ok(Math.abs((await api(page, () => window.mcspViewer.currentTime)) - Number(mid)) < 1e-6);
  assert.match(await page.locator('#time-label').textContent(), new RegExp(`^t = ${Number(mid).toFixed(2)} s /`));
});

test('a failed transition holds its step and says why; time= starts there', async () => {
  const k = Math.min(2, plan.motion.length - 1);
  const bad = structuredClone(plan);
  Object.assign(bad.motion[k], { status: 'iteration limit', message: 'test: no way through', samples: [] });
  const file = join(tmp.path, 'failed.json');
  writeFileSync(file, JSON.stringify(bad));
  const from = plan.motion[k].from_step;
  const start = plan.motion[k].samples[0].time;
  // Inside the failure however long it is held (the clock's span, or the page's hold at least).
  const mid = start + 0.4 * Math.min(plan.motion[k].samples.at(-1).time - start, FAILED_HOLD_S);
  const other = await openPlan(browser, file, { width: 800, height: 600, query: `&time=${mid}` });
  try {
    assert.equal(other.state, 'ready', `page error: ${other.error}`);
    const state = await api(other.page, () => window.mcspViewer.motionState());
    assert.equal(state.failed, true);
    assert.equal(state.step, from);
    assert.ok(Math.abs(state.time - mid) < 1e-9, `time= gave ${state.time}, not ${mid}`);
    assert.equal(
      await other.page.locator('#motion-state').textContent(),
      `σ${from} → σ${from + 1}: no motion: iteration limit: test: no way through`,
    );
    assert.match(await other.page.locator('#motion-failures').textContent(), new RegExp(`transition ${from}→${from + 1}`));
    const worst = await bearerMismatch(other.page, plan.steps[from].contacts);
    assert.ok(worst < 1e-6, `not held at step ${from}: bearer surfaces off by ${worst} m`);
  } finally {
    await other.close();
  }
});
