// Plan checks and the geometry behind the overlays, without a browser.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  checkPlan,
  contactName,
  convexHull,
  insideConvex,
  maxForce,
  parsePlan,
  parseStepList,
  PlanError,
  supportPolygon,
} from '../src/plan.js';

const identity = { position: [0, 0, 0], quaternion: [0, 0, 0, 1] };

function tinyPlan() {
  return {
    version: 2,
    scenario: 'tiny',
    status: 'solved',
    robots: [
      { name: 'ground', kind: 'environment', urdf_text: '<robot name="g"/>', base_placement: identity },
      { name: 'bot', kind: 'free_base', urdf_text: '<robot name="b"/>' },
    ],
    surfaces: [
      { robot: 'ground', name: 'top', body: 'g', frame: identity, polygon: [[1, 1], [-1, 1], [-1, -1]] },
    ],
    steps: [
      {
        change: 'start',
        contacts: [
          {
            robot1: 'bot', surface1: 'foot', robot2: 'ground', surface2: 'top', type: 'unilateral',
            points: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
          },
        ],
        configuration: { bot: { j: 0.5 } },
        base: { bot: identity },
        com: { bot: [0.5, 0.5, 0.8] },
        forces: [{ points: [{ point: [0, 0, 0], force: [0, 0, 30] }, { point: [1, 0, 0], force: [3, 0, 40] }] }],
      },
      { change: 'x', contacts: [], forces: [{ wrench: { force: [0, 50, 0], torque: [0, 0, 0], origin: [0, 0, 1] } }] },
    ],
  };
}

test('a good plan passes', () => {
  const p = parsePlan(JSON.stringify(tinyPlan()), 'tiny.json');
  assert.equal(p.steps.length, 2);
});

test('bad plans are named by what is wrong', () => {
  const bad = (mutate, pattern) => {
    const p = tinyPlan();
    mutate(p);
    assert.throws(() => checkPlan(p, 'p.json'), (e) => e instanceof PlanError && pattern.test(e.message));
  };
  assert.throws(() => parsePlan('{', 'p.json'), /p\.json: not valid JSON/);
  assert.throws(() => parsePlan('  ', 'p.json'), /empty/);
  assert.throws(() => parsePlan('[1]', 'p.json'), /not a plan/);
  bad((p) => delete p.robots, /no "robots"/);
  bad((p) => (p.steps = []), /no steps/);
  bad((p) => (p.robots[1].kind = 'spaceship'), /unknown kind 'spaceship'/);
  bad((p) => (p.robots[1].urdf_text = null), /no URDF text/);
  bad((p) => p.robots.push({ ...p.robots[1] }), /listed twice/);
  bad((p) => (p.surfaces[0].polygon = [[0, 0]]), /polygon/);
  bad((p) => (p.steps[0].configuration.bot.j = 'x'), /configuration\.bot\.j: not a number/);
  bad((p) => (p.steps[0].base.ghost = identity), /unknown robot 'ghost'/);
  bad((p) => (p.steps[0].base.bot = { position: [0, 0] }), /base\.bot/);
  bad((p) => (p.steps[0].contacts[0].points = [[0, 0]]), /points/);
  bad((p) => (p.steps[1].forces = [{}]), /neither points nor wrench/);
});

test('contact names and force scale', () => {
  const p = tinyPlan();
  assert.equal(contactName(p.steps[0].contacts[0]), 'bot/foot - ground/top');
  assert.equal(maxForce(p), 50);
});

test('convex hull and inclusion', () => {
  const hull = convexHull([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 0]]);
  assert.deepEqual(hull, [[0, 0], [2, 0], [2, 2], [0, 2]]);
  assert.ok(insideConvex(hull, [1, 1]));
  assert.ok(insideConvex(hull, [2, 1]));
  assert.ok(!insideConvex(hull, [2.1, 1]));
  assert.deepEqual(convexHull([[0, 0], [1, 1]]), [[0, 0], [1, 1]]);
});

test('support polygon from environment contacts only', () => {
  const p = tinyPlan();
  const s = supportPolygon(p, p.steps[0], 'bot');
  assert.equal(s.hull.length, 4);
  assert.equal(s.z, 0);
  assert.equal(supportPolygon(p, p.steps[1], 'bot'), null);
  p.robots[0].kind = 'rigid_object'; // a box is no support
  assert.equal(supportPolygon(p, p.steps[0], 'bot'), null);
});

test('step lists', () => {
  assert.deepEqual(parseStepList('all', 3), [0, 1, 2]);
  assert.deepEqual(parseStepList(undefined, 2), [0, 1]);
  assert.deepEqual(parseStepList('2, 0', 3), [2, 0]);
  assert.throws(() => parseStepList('3', 3), /past the plan's last step 2/);
  assert.throws(() => parseStepList('a', 3), /not a step number/);
  assert.throws(() => parseStepList('-1', 3), /not a step number/);
});
