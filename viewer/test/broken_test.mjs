// A plan that cannot be shown ends in a message on the page, never a blank screen: a broken
// JSON file, a missing file, JSON that is not a plan, a robot whose URDF cannot be read, and an
// old plan JSON without robots.
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { PNG } from 'pngjs';

import { BACKGROUND, decodePng, fractionNot, launchChromium, luminanceStd, openPlan, tempDir } from './helpers.mjs';

const good = process.env.MCSP_PLAN ? JSON.parse(readFileSync(process.env.MCSP_PLAN, 'utf8')) : null;
let browser;
let tmp;
before(async () => {
  browser = await launchChromium();
  tmp = tempDir('mcsp-viewer-broken-');
});
after(async () => {
  await browser?.close();
  tmp?.remove();
});

async function expectError(name, text, pattern) {
  const file = join(tmp.path, name);
  if (text !== null) writeFileSync(file, text);
  const view = await openPlan(browser, file, { width: 800, height: 500 });
  try {
    assert.equal(view.state, 'error', `${name}: the page did not report an error`);
    assert.match(view.error, pattern);
    assert.ok(await view.page.locator('#error').isVisible(), `${name}: the error box is hidden`);
    const shown = await view.page.locator('#error-text').textContent();
    assert.match(shown, pattern);
    // Not blank: the error box and its text are drawn.
    const png = decodePng(await view.page.screenshot());
    if (process.env.MCSP_KEEP_SCREENSHOTS) writeFileSync(`${process.env.MCSP_KEEP_SCREENSHOTS}/${name}.png`, PNG.sync.write(png));
    assert.ok(fractionNot(png, BACKGROUND, 8) > 0.5, `${name}: no error box on the page`);
    assert.ok(luminanceStd(png) > 5, `${name}: the page looks blank`);
  } finally {
    await view.close();
  }
}

test('broken JSON', () => expectError('broken.json', '{"steps": [', /not valid JSON/));
test('missing file', () => expectError('absent.json', null, /cannot load the plan file \(HTTP 404/));
test('empty file', () => expectError('empty.json', '', /empty/));
test('JSON that is not a plan', () => expectError('other.json', '{"hello": 1}', /"steps" is missing/));
test('plan without robots (plan JSON version 1)', () =>
  expectError('v1.json', JSON.stringify({ status: 'solved', steps: [{ contacts: [] }] }), /no "robots"/));
test('a URDF that cannot be read', { skip: !good && 'needs MCSP_PLAN' }, () => {
  const bad = structuredClone(good);
  bad.robots[bad.robots.length - 1].urdf_text = '<robot name="x"><link name=';
  return expectError('bad_urdf.json', JSON.stringify(bad), /cannot read its URDF/);
});
