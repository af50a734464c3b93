// mcsp-view --gif/--mp4 (MCSP_VIEW=build/bin/mcsp-view, MCSP_PLAN=a plan JSON with motion): a
// GIF of one frame per speed/fps seconds of motion at the asked size, an H.264 MP4, the frames'
// temporary directory gone afterwards, and clear refusals: no motion, no ffmpeg, bad numbers.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { delimiter, join } from 'node:path';
import { after, test } from 'node:test';

import { frameTimes, motionTimeline } from '../src/motion.js';
import { tempDir } from './helpers.mjs';

const view = process.env.MCSP_VIEW;
const planPath = process.env.MCSP_PLAN;
if (!view || !planPath) throw new Error('set MCSP_VIEW and MCSP_PLAN (a plan JSON with motion)');
const plan = JSON.parse(readFileSync(planPath, 'utf8'));
const tmp = tempDir('mcsp-view-motion-test-');
after(() => tmp.remove());
// mcsp-view's own temporary files go here, to be seen removed.
const scratch = join(tmp.path, 'scratch');
mkdirSync(scratch);

const ffmpeg = (process.env.PATH || '').split(delimiter).some((d) => d && existsSync(join(d, 'ffmpeg')));
const noFfmpeg = !ffmpeg && "ffmpeg is not installed (Debian's ffmpeg: scripts/setup.sh or apt-get install ffmpeg)";

// mcsp-view's frame directories left in scratch (Chromium's own temporary files are its own).
const leftFrames = () => readdirSync(scratch).filter((f) => f.startsWith('mcsp-view-frames-'));

function run(args, env = {}) {
  const r = spawnSync(view, args, {
    encoding: 'utf8',
    timeout: 240000,
    env: { ...process.env, TMPDIR: scratch, ...env },
  });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

// Frames of a GIF, by walking its blocks (header, screen, colour tables, extensions, images).
function gifFrames(buf) {
  let i = 13;
  const skipTable = (flags) => (flags & 0x80 ? 3 * 2 ** ((flags & 7) + 1) : 0);
  i += skipTable(buf[10]);
  const skipSubBlocks = () => {
    while (buf[i] !== 0) i += buf[i] + 1;
    i += 1;
  };
  let frames = 0;
  while (i < buf.length) {
    const b = buf[i];
    if (b === 0x3b) return frames;
    if (b === 0x21) {
      i += 2;
      skipSubBlocks();
    } else if (b === 0x2c) {
      ++frames;
      i += 10 + skipTable(buf[i + 9]);
      i += 1; // LZW minimum code size
      skipSubBlocks();
    } else {
      throw new Error(`GIF: unknown block 0x${b.toString(16)} at byte ${i}`);
    }
  }
  throw new Error('GIF: no trailer');
}

test('--gif: an animated GIF of the motion, one frame per speed/fps seconds', { skip: noFfmpeg }, () => {
  const out = join(tmp.path, 'videos', 'motion.gif');
  const r = run([planPath, '--gif', out, '--fps', '2', '--speed', '4', '--size', '160x120']);
  assert.equal(r.code, 0, r.err);
  const gif = readFileSync(out);
  assert.equal(gif.subarray(0, 6).toString('latin1'), 'GIF89a');
  assert.deepEqual([gif.readUInt16LE(6), gif.readUInt16LE(8)], [160, 120]);
  const want = frameTimes(motionTimeline(plan).duration, 2, 4).length;
  assert.equal(gifFrames(gif), want);
  assert.match(r.out, new RegExp(`wrote .*motion\\.gif +\\(${want} frames`));
  assert.deepEqual(leftFrames(), [], 'the frames are left behind');
});

test('--mp4: H.264 in an MP4, odd sizes cropped even', { skip: noFfmpeg }, () => {
  const out = join(tmp.path, 'motion.mp4');
  const r = run([planPath, '--mp4', out, '--fps', '2', '--speed', '4', '--size', '161x121']);
  assert.equal(r.code, 0, r.err);
  const mp4 = readFileSync(out);
  assert.equal(mp4.subarray(4, 8).toString('latin1'), 'ftyp');
  assert.ok(mp4.includes(Buffer.from('avc1')), 'no H.264 (avc1) track');
  assert.deepEqual(leftFrames(), [], 'the frames are left behind');
});

test('refusals: no motion, no ffmpeg, bad numbers', () => {
  const still = join(tmp.path, 'still.json');
  const noMotion = { ...plan };
  delete noMotion.motion;
  writeFileSync(still, JSON.stringify(noMotion));
  const gif = join(tmp.path, 'none', 'x.gif');
  const cases = [
    { args: [still, '--gif', gif], code: 2, msg: /still\.json has no motion to animate: .*mcsp-plan SCENARIO --motion/ },
    { args: [planPath, '--gif', gif, '--ffmpeg', '/nonexistent/ffmpeg'], code: 3, msg: /no ffmpeg at \/nonexistent\/ffmpeg/ },
    { args: [planPath, '--mp4', gif], env: { PATH: '/nonexistent' }, code: 3, msg: /no ffmpeg on PATH: install Debian's ffmpeg/ },
    { args: [planPath, '--gif', gif, '--fps', '0'], code: 2, msg: /--fps wants a number > 0/ },
    { args: [planPath, '--gif', gif, '--fps', '61'], code: 2, msg: /--fps wants a number > 0 and <= 60, got '61'/ },
    { args: [planPath, '--gif', gif, '--speed', 'fast'], code: 2, msg: /--speed wants a number/ },
    { args: [planPath, '--gif', gif, '--fps', '60', '--speed', '0.01'], code: 2, msg: /frames for .* s of motion .*more than 3000/ },
    { args: [planPath, '--fps', '5'], code: 2, msg: /go with --gif or --mp4/ },
    { args: [planPath, '--gif', gif, '--png', join(tmp.path, 'none')], code: 2, msg: /no --png, --serve or --open/ },
  ];
  for (const c of cases) {
    const r = run(c.args, c.env);
    assert.equal(r.code, c.code, `${c.args.join(' ')}: exit ${r.code}, stderr ${r.err}`);
    assert.match(r.err, c.msg, c.args.join(' '));
  }
  assert.ok(!existsSync(join(tmp.path, 'none')), 'nothing is written on bad input');
});
