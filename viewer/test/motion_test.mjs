// The plan's motion without a browser: its checks (each broken field named), the page's timeline
// and the state it shows at a time, the contacts of a transition, and video frame times.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  describeState,
  FAILED_HOLD_S,
  frameTimes,
  hasMotion,
  interpolatePosture,
  motionStateAt,
  motionTimeline,
  transitionContacts,
} from '../src/motion.js';
import { checkPlan, maxForce, parsePlan, PlanError } from '../src/plan.js';

const identity = { position: [0, 0, 0], quaternion: [0, 0, 0, 1] };
const patch = (x) => [[x, 0, 0], [x + 0.1, 0, 0], [x + 0.1, 0.1, 0], [x, 0.1, 0]];
const contact = (surface, x) => ({
  robot1: 'bot', surface1: surface, robot2: 'ground', surface2: 'top', type: 'unilateral', points: patch(x),
});
const forceOn = (surface, x, fz) => ({
  robot1: 'bot', surface1: surface, robot2: 'ground', surface2: 'top', bearer: `bot/${surface}`,
  points: patch(x).map((p) => ({ point: p, force: [0, 0, fz] })),
});
const posture = (j, x) => ({
  configuration: { bot: { knee: j } },
  base: { bot: { position: [x, 0, 1], quaternion: [0, 0, 0, 1] } },
  com: { bot: [x, 0, 0.8] },
});
const sample = (time, phase, j, x, forces, clearance) => ({
  time, phase, ...posture(j, x), forces, ...(clearance ? { clearance } : {}),
});

// Three stances: both feet; the left released; the left set down again further on. Transition 0
// shifts the weight, transition 1 lifts the left foot, carries it and sets it down.
function walkPlan() {
  const both = [forceOn('right', 0, 200), forceOn('left', 0.3, 200)];
  const right = [forceOn('right', 0, 400)];
  const gap = (g) => ({ surface1: 'bot/left', surface2: 'ground/top', gap: g });
  return {
    version: 2,
    scenario: 'walk',
    status: 'solved',
    robots: [
      { name: 'ground', kind: 'environment', urdf_text: '<robot name="g"/>', base_placement: identity },
      { name: 'bot', kind: 'free_base', urdf_text: '<robot name="b"/>' },
    ],
    surfaces: [],
    steps: [
      { change: 'start', contacts: [contact('right', 0), contact('left', 0.3)], ...posture(0, 0), forces: both },
      { change: 'remove left', contacts: [contact('right', 0)], released: [contact('left', 0.3)], ...posture(0.2, 0.1), forces: right },
      { change: 'add left', contacts: [contact('right', 0), contact('left', 0.6)], ...posture(0.4, 0.3), forces: right },
    ],
    motion: [
      {
        from_step: 0, to_step: 1, status: 'solved', solves: 1,
        samples: [
          sample(0, 'step', 0, 0, both),
          sample(0.5, 'transfer', 0.1, 0.05, [forceOn('right', 0, 300), forceOn('left', 0.3, 100)]),
          sample(1, 'step', 0.2, 0.1, right),
        ],
      },
      {
        from_step: 1, to_step: 2, status: 'solved', solves: 4,
        samples: [
          sample(1, 'step', 0.2, 0.1, right),
          sample(1.2, 'lift_off', 0.22, 0.1, right, gap(0.02)),
          sample(2, 'transfer', 0.38, 0.3, right),
          sample(2.2, 'approach', 0.4, 0.3, right, gap(0.02)),
          sample(2.5, 'step', 0.4, 0.3, right),
        ],
      },
    ],
  };
}

test('a plan with motion passes; one without works as before', () => {
  const p = parsePlan(JSON.stringify(walkPlan()), 'walk.json');
  assert.ok(hasMotion(p));
  const still = walkPlan();
  delete still.motion;
  checkPlan(still);
  assert.ok(!hasMotion(still));
  assert.ok(!hasMotion({ ...still, motion: [] }), 'an empty motion is none');
});

test('broken motion is named by the field', () => {
  const bad = (mutate, pattern) => {
    const p = walkPlan();
    mutate(p);
    assert.throws(
      () => checkPlan(p, 'w.json'),
      (e) => e instanceof PlanError && pattern.test(e.message),
      `expected ${pattern}`,
    );
  };
  bad((p) => (p.motion = {}), /w\.json: "motion" is not a list/);
  bad((p) => (p.motion[1].samples[4].time = 'late'), /w\.json: motion\[1\]\.samples\[4\]\.time: not a number/);
  bad((p) => (p.motion[1].samples[2].time = 0.9), /motion\[1\]\.samples\[2\]\.time: 0\.9 s is before 1\.2 s/);
  bad((p) => (p.motion[1].samples[0].time = 0.99), /motion\[1\]\.samples\[0\]\.time: 0\.99 s is before 1 s/);
  bad((p) => (p.motion[0].samples[0].time = -1), /motion\[0\]\.samples\[0\]\.time: -1 s, before the plan's start/);
  bad((p) => (p.motion[0].samples[1].phase = 'dance'), /motion\[0\]\.samples\[1\]\.phase: unknown phase 'dance'/);
  bad((p) => (p.motion[1].from_step = 2), /motion\[1\]\.from_step: 2 is not a step followed by another/);
  bad((p) => (p.motion[1].to_step = 3), /motion\[1\]\.to_step: 3 is not the step after from_step 1/);
  bad((p) => (p.motion[1] = { ...p.motion[0] }), /motion\[1\]: transition 0-1 after 0-1/);
  bad((p) => delete p.motion[0].status, /motion\[0\]\.status: missing/);
  bad((p) => (p.motion[0].samples = [p.motion[0].samples[0]]), /motion\[0\]: solved but with 1 samples/);
  bad((p) => (p.motion[0].samples[1].configuration.bot.knee = null), /samples\[1\]\.configuration\.bot\.knee: not a number/);
  bad((p) => (p.motion[0].samples[1].base.bot = { position: [0, 0] }), /samples\[1\]\.base\.bot/);
  bad((p) => (p.motion[0].samples[1].com.bot = [0, 0]), /samples\[1\]\.com\.bot: not an \[x, y, z\]/);
  bad((p) => (p.motion[0].samples[1].forces = [{}]), /samples\[1\]\.forces\[0\]: neither points nor wrench/);
  bad((p) => (p.motion[1].samples[1].clearance.gap = 'x'), /samples\[1\]\.clearance\.gap: not a number/);
  bad((p) => delete p.motion[1].samples[1].clearance.surface2, /samples\[1\]\.clearance: needs surface1 and surface2/);
});

test('the timeline follows the samples; the force scale covers them', () => {
  const p = walkPlan();
  const tl = motionTimeline(p);
  assert.equal(tl.duration, 2.5);
  assert.deepEqual(tl.stepTimes, [0, 1, 2.5]);
  assert.deepEqual(tl.transitions.map((t) => [t.start, t.end, t.solved]), [[0, 1, true], [1, 2.5, true]]);
  assert.equal(maxForce(p), 400);
  p.motion[0].samples[1].forces[0].points[0].force = [0, 0, 900];
  assert.equal(maxForce(p), 900);
});

test('the state at a time: steps at their times, interpolation between samples', () => {
  const tl = motionTimeline(walkPlan());
  assert.deepEqual(motionStateAt(tl, 0), { kind: 'step', step: 0, time: 0, transition: 0 });
  // Step 1 ends transition 0 and begins transition 1: the later is current.
  assert.deepEqual(motionStateAt(tl, 1), { kind: 'step', step: 1, time: 1, transition: 1 });
  assert.deepEqual(motionStateAt(tl, 2.5), { kind: 'step', step: 2, time: 2.5 });
  assert.equal(motionStateAt(tl, 99).step, 2, 'clamped to the end');
  assert.equal(motionStateAt(tl, -3).time, 0, 'clamped to the start');

  const mid = motionStateAt(tl, 0.25); // halfway from the start to the transfer sample
  assert.equal(mid.kind, 'motion');
  assert.equal(mid.transition, 0);
  assert.equal(mid.sampleIndex, 0);
  assert.equal(mid.alpha, 0.5);
  assert.equal(mid.phase, 'transfer');
  assert.equal(mid.posture.configuration.bot.knee, 0.05);
  assert.deepEqual(mid.posture.base.bot.position, [0.025, 0, 1]);
  assert.deepEqual(mid.posture.com.bot, [0.025, 0, 0.8]);
  // Same contacts at both ends: forces interpolated, 200 N to 300 N on the right foot.
  assert.equal(mid.forces[0].points[0].force[2], 250);

  const lift = motionStateAt(tl, 1.2);
  assert.equal(lift.phase, 'lift_off');
  assert.equal(lift.sampleIndex, 1);
  assert.equal(lift.alpha, 0);
  assert.equal(lift.gap, 0.02);
  assert.deepEqual(lift.moving, { surface1: 'bot/left', surface2: 'ground/top' });
  assert.equal(lift.posture.configuration.bot.knee, 0.22);
  // From the step's posture to the first lift-off sample is lifting off, the last stretch before
  // the final step is still the approach.
  assert.equal(motionStateAt(tl, 1.1).phase, 'lift_off');
  assert.equal(motionStateAt(tl, 2.4).phase, 'approach');
  assert.equal(motionStateAt(tl, 1.6).phase, 'transfer');
  assert.equal(motionStateAt(tl, 1.6).gap, undefined, 'no gap between a held and a free sample');
});

test('base orientations are interpolated along the arc, on the shorter side', () => {
  const half = Math.SQRT1_2;
  const a = { base: { r: { position: [0, 0, 0], quaternion: [0, 0, 0, 1] } } };
  // A quarter turn about z, written with the sign flipped: the same rotation.
  const b = { base: { r: { position: [2, 0, 0], quaternion: [0, 0, -half, -half] } } };
  const q = interpolatePosture(a, b, 0.5).base.r.quaternion;
  const eighth = [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)];
  q.forEach((x, i) => assert.ok(Math.abs(x - eighth[i]) < 1e-12, `${q} is not an eighth turn`));
  assert.deepEqual(interpolatePosture(a, b, 0.5).base.r.position, [1, 0, 0]);
});

test('a failed transition holds its step, with the planner clock moving on after it', () => {
  const p = walkPlan();
  // The planner's clock: the failed transition 0 takes no time, transition 1 starts at 0.
  p.motion[0] = { from_step: 0, to_step: 1, status: 'iteration limit', message: 'no lift-off', solves: 7, samples: [] };
  for (const s of p.motion[1].samples) s.time -= 1;
  checkPlan(p);
  const tl = motionTimeline(p);
  assert.equal(tl.transitions[0].solved, false);
  assert.deepEqual([tl.transitions[0].start, tl.transitions[0].end], [0, FAILED_HOLD_S]);
  assert.deepEqual(tl.stepTimes, [0, FAILED_HOLD_S, FAILED_HOLD_S + 1.5]);
  assert.equal(tl.duration, FAILED_HOLD_S + 1.5);
  const held = motionStateAt(tl, FAILED_HOLD_S / 2);
  assert.deepEqual(held, { kind: 'step', step: 0, time: FAILED_HOLD_S / 2, transition: 0, failed: true });
  const lift = motionStateAt(tl, FAILED_HOLD_S + 0.2);
  assert.equal(lift.phase, 'lift_off');
  assert.equal(lift.alpha, 0);
  // A failure the clock already spans (2 s here) is not held longer.
  const q = walkPlan();
  q.motion[0] = { ...q.motion[0], status: 'iteration limit', samples: [] };
  for (const s of q.motion[1].samples) s.time += 1;
  assert.deepEqual(motionTimeline(q).stepTimes, [0, 2, 3.5]);
  // A transition the motion leaves out counts as failed.
  const r = walkPlan();
  r.motion.pop();
  checkPlan(r);
  const tr = motionTimeline(r).transitions[1];
  assert.equal(tr.status, 'not computed');
  assert.equal(motionStateAt(motionTimeline(r), 1.5).failed, true);
});

test('what the panel and caption say', () => {
  const p = walkPlan();
  const tl = motionTimeline(p);
  assert.equal(describeState(p, tl, motionStateAt(tl, 1)), 'step 1/2: remove left');
  assert.equal(describeState(p, tl, motionStateAt(tl, 1.2)), 'σ1 → σ2: lift-off of bot/left from ground/top (gap 20.0 mm)');
  assert.equal(describeState(p, tl, motionStateAt(tl, 1.2), true), 'σ1 → σ2: lift-off, gap 20.0 mm');
  assert.equal(describeState(p, tl, motionStateAt(tl, 2.4)), 'σ1 → σ2: approach of bot/left to ground/top');
  assert.equal(describeState(p, tl, motionStateAt(tl, 0.5)), 'σ0 → σ1: transfer');
  p.motion[1] = { from_step: 1, to_step: 2, status: 'iteration limit', message: 'stuck at the knee', samples: [] };
  const failed = motionTimeline(p);
  const held = motionStateAt(failed, 1.5);
  assert.equal(describeState(p, failed, held), 'σ1 → σ2: no motion: iteration limit: stuck at the knee');
  assert.equal(describeState(p, failed, held, true), 'σ1 → σ2: no motion: iteration limit');
});

test('a transition draws the contacts bearing its forces and where the moving one lands', () => {
  const p = walkPlan();
  const names = (cs) => cs.map((c) => `${c.surface1}@${c.points[0][0]}`);
  const shift = transitionContacts(p, 0, p.motion[0].samples[1].forces);
  assert.deepEqual(names(shift.closed), ['right@0', 'left@0.3']);
  assert.deepEqual(names(shift.target), []);
  const swing = transitionContacts(p, 1, p.motion[1].samples[2].forces);
  assert.deepEqual(names(swing.closed), ['right@0']);
  assert.deepEqual(names(swing.target), ['left@0.6']);
});

test('video frame times', () => {
  assert.deepEqual(frameTimes(1, 2, 1), [0, 0.5, 1]);
  assert.deepEqual(frameTimes(1, 2, 4), [0, 1]);
  const t = frameTimes(7.106, 10, 1);
  assert.equal(t.length, 73);
  assert.equal(t.at(-1), 7.106);
  assert.ok(Math.abs(t.at(-2) - 7.1) < 1e-12);
  assert.deepEqual(frameTimes(0, 10, 1), [0]);
  assert.equal(frameTimes(7.1, 10, 1).length, 72, 'no extra frame from rounding');
});
