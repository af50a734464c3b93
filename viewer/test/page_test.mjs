// The viewer page in headless Chromium on one plan (MCSP_PLAN=path/to/plan.json): it reports the
// plan's number of steps, steps through it by its controls, poses robots where the planner's own
// kinematics put them, and draws robots (pixels on the screenshot, not just a filled canvas).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';

import { BACKGROUND, decodePng, fractionDiffering, fractionNot, launchChromium, openPlan } from './helpers.mjs';

const planPath = process.env.MCSP_PLAN;
if (!planPath) throw new Error('set MCSP_PLAN to a plan JSON file');
// Read independently of the page, as the expected values.
const plan = JSON.parse(readFileSync(planPath, 'utf8'));
const n = plan.steps.length;

let browser;
let view;
before(async () => {
  browser = await launchChromium();
  view = await openPlan(browser, planPath, { width: 1000, height: 700 });
});
after(async () => {
  await view?.close();
  await browser?.close();
});

test('the page is ready and reports the plan', async () => {
  assert.equal(view.error, null, `page error: ${view.error}`);
  assert.equal(view.state, 'ready');
  assert.equal(view.steps, n);
  const api = await view.page.evaluate(() => ({
    current: window.mcspViewer.currentStep,
    changes: window.mcspViewer.changes,
    warnings: window.mcspViewer.warnings,
  }));
  assert.equal(api.current, 0);
  assert.deepEqual(api.changes, plan.steps.map((s) => s.change));
  assert.deepEqual(api.warnings, [], 'the viewer found every surface link and joint');
  assert.equal(await view.page.locator('#steps li').count(), n);
  assert.match(await view.page.locator('#title').textContent(), new RegExp(plan.scenario));
  assert.deepEqual(view.consoleErrors, []);
});

test('controls step through the plan', async () => {
  const page = view.page;
  const current = () => page.evaluate(() => window.mcspViewer.currentStep);
  for (let i = 1; i < n; ++i) {
    await page.click('#next');
    assert.equal(await current(), i);
    assert.equal(await page.locator('#step-label').textContent(), `step ${i} / ${n - 1}`);
    assert.match(await page.locator('#stance').textContent(), new RegExp(`Stance σ${i} \\(${plan.steps[i].contacts.length} contact`));
  }
  await page.click('#next'); // stays on the last step
  assert.equal(await current(), n - 1);
  await page.click('#first');
  assert.equal(await current(), 0);
  await page.click('#prev'); // stays on the first
  assert.equal(await current(), 0);
  await page.locator('#slider').fill(String(n - 1));
  assert.equal(await current(), n - 1);
  await page.click('#last');
  await page.keyboard.press('Home');
  assert.equal(await current(), 0);
  if (n > 1) {
    await page.keyboard.press('ArrowRight');
    assert.equal(await current(), 1);
    await page.locator('#steps li').nth(0).click();
    assert.equal(await current(), 0);
    // Play advances by itself, pause stops it.
    await page.click('#play');
    await page.waitForFunction(() => window.mcspViewer.currentStep > 0, null, { timeout: 10000 });
    await page.click('#play');
    assert.equal(await page.evaluate(() => window.mcspViewer.playing), false);
  }
});

test('robots are posed where the planner put them', async () => {
  // The planner's kinematics wrote each contact's bearer vertices in world; the viewer's own
  // posing (urdf-loader, base pose, joint values) must put the bearer surface on them.
  let worst = 0;
  let checked = 0;
  for (let i = 0; i < n; ++i) {
    await view.page.evaluate((k) => window.mcspViewer.setStep(k), i);
    for (const c of [...plan.steps[i].contacts, ...(plan.steps[i].released ?? [])]) {
      const mine = await view.page.evaluate((b) => window.mcspViewer.surfaceWorldPoints(b), c.bearer);
      assert.ok(mine, `no surface ${c.bearer} in the page`);
      assert.equal(mine.length, c.points.length);
      for (const p of c.points) {
        const d = Math.min(...mine.map((q) => Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2])));
        worst = Math.max(worst, d);
        ++checked;
      }
    }
  }
  console.log(`# ${checked} contact points compared, worst distance ${worst.toExponential(2)} m`);
  assert.ok(checked > 0);
  assert.ok(worst < 1e-6, `viewer and planner disagree by ${worst} m`);
});

test('the canvas shows the robots', async () => {
  const page = view.page;
  for (const i of new Set([0, n - 1])) {
    await page.evaluate((k) => window.mcspViewer.setStep(k), i);
    const shown = decodePng(await page.locator('#canvas').screenshot());
    await page.evaluate(() => window.mcspViewer.setRobotsVisible(false));
    const hidden = decodePng(await page.locator('#canvas').screenshot());
    await page.evaluate(() => window.mcspViewer.setRobotsVisible(true));
    const drawn = fractionNot(shown, BACKGROUND);
    const robots = fractionDiffering(shown, hidden);
    console.log(`# step ${i}: ${(100 * drawn).toFixed(1)} % drawn, ${(100 * robots).toFixed(2)} % robot pixels`);
    assert.ok(drawn > 0.02, `step ${i}: the canvas is blank (${drawn})`);
    assert.ok(robots > 0.005, `step ${i}: no robot pixels (${robots})`);
  }
  // Each robot and object on its own: several humanoids, the table, the ball, every finger.
  const movers = plan.robots.filter((r) => r.kind !== 'environment').map((r) => r.name);
  if (movers.length > 1) {
    await page.evaluate(() => window.mcspViewer.setStep(0));
    const all = decodePng(await page.locator('#canvas').screenshot());
    for (const name of movers) {
      await page.evaluate((r) => window.mcspViewer.setRobotsVisible(false, [r]), name);
      const without = decodePng(await page.locator('#canvas').screenshot());
      await page.evaluate((r) => window.mcspViewer.setRobotsVisible(true, [r]), name);
      const own = fractionDiffering(all, without);
      console.log(`# ${name}: ${(100 * own).toFixed(2)} % of the pixels`);
      assert.ok(own > 0.0005, `robot ${name} is not drawn (${own})`);
    }
  }
});
