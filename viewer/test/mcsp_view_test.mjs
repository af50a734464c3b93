// mcsp-view as users meet it (MCSP_VIEW=build/bin/mcsp-view, MCSP_PLAN=a plan JSON): --png writes
// one non-blank picture per requested step and a strip, --serve serves the page and the plan,
// and bad input ends in a clear message with a non-zero exit.
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, test } from 'node:test';

import { BACKGROUND, decodePng, fractionNot, luminanceStd, tempDir } from './helpers.mjs';

const view = process.env.MCSP_VIEW;
const planPath = process.env.MCSP_PLAN;
if (!view || !planPath) throw new Error('set MCSP_VIEW and MCSP_PLAN');
const plan = JSON.parse(readFileSync(planPath, 'utf8'));
const n = plan.steps.length;
const tmp = tempDir('mcsp-view-test-');
after(() => tmp.remove());

function run(args, env = {}) {
  const r = spawnSync(view, args, { encoding: 'utf8', timeout: 180000, env: { ...process.env, ...env } });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

function checkPicture(file, width, height) {
  const png = decodePng(readFileSync(file));
  assert.equal(png.width, width, file);
  assert.equal(png.height, height, file);
  const drawn = fractionNot(png, BACKGROUND);
  const std = luminanceStd(png);
  console.log(`# ${file}: ${(100 * drawn).toFixed(1)} % drawn, luminance std ${std.toFixed(1)}`);
  assert.ok(drawn > 0.02, `${file} is blank`);
  assert.ok(std > 8, `${file} has no contrast`);
  return png;
}

test('--png writes one picture per requested step, and the strip', () => {
  const dir = join(tmp.path, 'some');
  const last = n - 1;
  const r = run([planPath, '--png', dir, '--steps', `0,${last}`, '--size', '320x240', '--strip', join(dir, 'strip.png')]);
  assert.equal(r.code, 0, r.err);
  const want = [...new Set([0, last])].map((i) => `step_${String(i).padStart(3, '0')}.png`);
  assert.deepEqual(readdirSync(dir).filter((f) => f.startsWith('step_')).sort(), want);
  const pictures = want.map((f) => checkPicture(join(dir, f), 320, 240));
  if (want.length === 2) {
    // Different steps, different pictures.
    let differ = 0;
    for (let i = 0; i < pictures[0].data.length; i += 4) if (pictures[0].data[i] !== pictures[1].data[i]) ++differ;
    assert.ok(differ > 100, 'first and last step look the same');
  }
  const strip = decodePng(readFileSync(join(dir, 'strip.png')));
  assert.equal(strip.width, want.length * 320 + (want.length + 1) * 4);
  assert.equal(strip.height, 240 + 2 * 4);
  assert.match(r.out, /wrote .*strip\.png/);
});

test('--steps all renders every step', () => {
  const dir = join(tmp.path, 'all');
  const r = run([planPath, '--png', dir, '--size', '200x150']);
  assert.equal(r.code, 0, r.err);
  const files = readdirSync(dir).sort();
  assert.equal(files.length, n);
  for (const f of files) checkPicture(join(dir, f), 200, 150);
});

test('--serve prints its address and serves the page and the plan', async () => {
  const child = spawn(view, [planPath, '--serve', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  try {
    const url = await new Promise((resolve, reject) => {
      let out = '';
      const timer = setTimeout(() => reject(new Error(`no address printed: ${out}`)), 20000);
      child.stdout.on('data', (d) => {
        out += d;
        const m = /serving .* at (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
        if (m) {
          clearTimeout(timer);
          resolve(m[1]);
        }
      });
      child.on('exit', (code) => reject(new Error(`mcsp-view exited ${code}: ${out}`)));
    });
    const page = await fetch(url);
    assert.equal(page.status, 200);
    assert.match(await page.text(), /mcsp plan viewer/);
    const served = await fetch(`${url}plan.json`);
    assert.equal(served.status, 200);
    assert.equal((await served.json()).steps.length, n);
    assert.equal((await fetch(`${url}viewer.js`)).status, 200);
    assert.equal((await fetch(`${url}nothing.here`)).status, 404);
    assert.equal((await fetch(`${url}..%2f..%2fpackage.json`)).status, 403);
  } finally {
    child.kill('SIGTERM');
  }
});

test('bad input: clear message, non-zero exit', () => {
  const broken = join(tmp.path, 'broken.json');
  writeFileSync(broken, '{"steps": [');
  const png = join(tmp.path, 'none');
  const cases = [
    { args: [join(tmp.path, 'absent.json'), '--png', png], code: 2, msg: /absent\.json: no such file/ },
    { args: [broken, '--png', png], code: 2, msg: /broken\.json: not valid JSON/ },
    { args: [broken], code: 2, msg: /not valid JSON/ },
    { args: [planPath, '--png', png, '--steps', String(n)], code: 2, msg: /past the plan's last step/ },
    { args: [planPath, '--png', png, '--size', 'big'], code: 2, msg: /--size wants WxH/ },
    { args: [planPath, '--steps', '0'], code: 2, msg: /go with --png/ },
    { args: [planPath, '--frobnicate'], code: 2, msg: /unknown option --frobnicate/ },
    { args: [], code: 2, msg: /no plan file given/ },
    { args: [planPath, '--png', png, '--chromium', '/nonexistent/chromium'], code: 3, msg: /no Chromium at \/nonexistent\/chromium/ },
    { args: [planPath, '--png', png], env: { MCSP_CHROMIUM: '/nonexistent/chrome' }, code: 3, msg: /no Chromium at \/nonexistent\/chrome.*install Debian's chromium/ },
  ];
  for (const c of cases) {
    const r = run(c.args, c.env);
    assert.equal(r.code, c.code, `${c.args.join(' ')}: exit ${r.code}, stderr ${r.err}`);
    assert.match(r.err, c.msg, c.args.join(' '));
  }
  assert.ok(!existsSync(png), 'nothing is written on bad input');
});
