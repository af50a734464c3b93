// Reading a plan JSON (written by mcsp-plan --json, io/plan_io.cc PlanToJson) and checking it
// before anything is drawn, so that a broken file is reported by what is wrong with it instead
// of failing somewhere inside three.js. No browser API here: mcsp-view and the node tests use
// the same checks.

export class PlanError extends Error {}

const KINDS = ['free_base', 'fixed_base', 'rigid_object', 'environment'];

function isVec(v, n) {
  return Array.isArray(v) && v.length === n && v.every((x) => typeof x === 'number' && isFinite(x));
}

function isPose(p) {
  return p && typeof p === 'object' && isVec(p.position, 3) && isVec(p.quaternion, 4);
}

// Parses and checks plan text; name is the file or address, used in every message. Returns the
// plan object; throws PlanError with a message meant for the person looking at the page.
export function parsePlan(text, name = 'plan') {
  if (typeof text !== 'string' || text.trim() === '') {
    throw new PlanError(`${name}: the plan file is empty`);
  }
  let plan;
  try {
    plan = JSON.parse(text);
  } catch (e) {
    throw new PlanError(`${name}: not valid JSON (${e.message})`);
  }
  checkPlan(plan, name);
  return plan;
}

export function checkPlan(plan, name = 'plan') {
  const bad = (what) => {
    throw new PlanError(`${name}: ${what}`);
  };
  if (!plan || typeof plan !== 'object' || Array.isArray(plan)) bad('not a plan (no JSON object)');
  if (!Array.isArray(plan.steps)) bad('not a plan: "steps" is missing');
  if (!Array.isArray(plan.robots)) {
    bad(
      'the plan has no "robots" (written by an mcsp-plan older than plan JSON version 2): ' +
        'plan the scenario again with mcsp-plan --json',
    );
  }
  if (plan.steps.length === 0) bad(`the plan has no steps (status: ${plan.status ?? 'unknown'})`);
  const robots = new Map();
  plan.robots.forEach((r, i) => {
    const where = `robots[${i}]`;
    if (!r || typeof r.name !== 'string' || r.name === '') bad(`${where}: robot without a name`);
    if (robots.has(r.name)) bad(`${where}: robot '${r.name}' is listed twice`);
    if (!KINDS.includes(r.kind)) bad(`${where}: robot '${r.name}' has unknown kind '${r.kind}'`);
    if (typeof r.urdf_text !== 'string' || r.urdf_text.trim() === '') {
      bad(`${where}: robot '${r.name}' has no URDF text (urdf_text)`);
    }
    if (r.base_placement !== undefined && !isPose(r.base_placement)) {
      bad(`${where}: robot '${r.name}': base_placement is not {position, quaternion}`);
    }
    robots.set(r.name, r);
  });
  const surfaces = new Set();
  (plan.surfaces ?? []).forEach((s, i) => {
    const where = `surfaces[${i}]`;
    if (!s || !robots.has(s.robot)) bad(`${where}: unknown robot '${s && s.robot}'`);
    if (typeof s.name !== 'string' || typeof s.body !== 'string') bad(`${where}: needs name and body`);
    if (!isPose(s.frame)) bad(`${where}: frame is not {position, quaternion}`);
    if (!Array.isArray(s.polygon) || s.polygon.length < 3 || !s.polygon.every((p) => isVec(p, 2))) {
      bad(`${where}: polygon needs at least 3 [x, y] points`);
    }
    surfaces.add(`${s.robot}/${s.name}`);
  });
  plan.steps.forEach((st, i) => {
    const where = `steps[${i}]`;
    if (!st || typeof st !== 'object') bad(`${where}: not an object`);
    if (!Array.isArray(st.contacts)) bad(`${where}: "contacts" is missing`);
    checkPosture(st, where, robots, bad);
    for (const [k, c] of [...st.contacts, ...(st.released ?? [])].entries()) {
      const cw = `${where}.contacts[${k}]`;
      if (!robots.has(c.robot1) || !robots.has(c.robot2)) bad(`${cw}: unknown robot`);
      if (c.points !== undefined && !(Array.isArray(c.points) && c.points.every((p) => isVec(p, 3)))) {
        bad(`${cw}: points are not [x, y, z] triples`);
      }
    }
    checkForces(st.forces, where, bad);
  });
  if (plan.motion !== undefined) checkMotion(plan, robots, bad);
  return plan;
}

// Joint values and free-flyer poses, as a step and a motion sample have them, and centres of
// mass when withCom (not for steps: plans written before the motion was drawn went unchecked).
function checkPosture(st, where, robots, bad, withCom = false) {
  for (const [robot, joints] of Object.entries(st.configuration ?? {})) {
    if (!robots.has(robot)) bad(`${where}.configuration: unknown robot '${robot}'`);
    for (const [joint, v] of Object.entries(joints ?? {})) {
      if (typeof v !== 'number' || !isFinite(v)) {
        bad(`${where}.configuration.${robot}.${joint}: not a number`);
      }
    }
  }
  for (const [robot, base] of Object.entries(st.base ?? {})) {
    if (!robots.has(robot)) bad(`${where}.base: unknown robot '${robot}'`);
    if (!isPose(base)) bad(`${where}.base.${robot}: not {position, quaternion}`);
  }
  if (!withCom) return;
  for (const [robot, com] of Object.entries(st.com ?? {})) {
    if (!robots.has(robot)) bad(`${where}.com: unknown robot '${robot}'`);
    if (!isVec(com, 3)) bad(`${where}.com.${robot}: not an [x, y, z] triple`);
  }
}

function checkForces(forces, where, bad) {
  if (forces === undefined) return;
  if (!Array.isArray(forces)) bad(`${where}.forces: not a list`);
  for (const [k, f] of forces.entries()) {
    const fw = `${where}.forces[${k}]`;
    if (!f || typeof f !== 'object') bad(`${fw}: not an object`);
    if (f.points !== undefined) {
      if (!Array.isArray(f.points) || !f.points.every((p) => p && isVec(p.point, 3) && isVec(p.force, 3))) {
        bad(`${fw}: points need point and force triples`);
      }
    } else if (f.wrench !== undefined) {
      if (!f.wrench || !isVec(f.wrench.force, 3)) bad(`${fw}: wrench.force is not a triple`);
    } else {
      bad(`${fw}: neither points nor wrench`);
    }
  }
}

// The phases of a motion sample (core/quasi_static_motion.h): the steps' own postures at both
// ends, the moving contact rising off its surface, the transfer, and its setting down.
export const PHASES = ['step', 'lift_off', 'transfer', 'approach'];

// The quasi-static motion between steps (mcsp-plan --motion, mcsp-motion): transitions in step
// order, each joining a step to the next; sample times run on over the whole plan.
function checkMotion(plan, robots, bad) {
  if (!Array.isArray(plan.motion)) bad('"motion" is not a list of transitions');
  const n = plan.steps.length;
  let lastFrom = -1;
  let lastTime = null;
  plan.motion.forEach((m, i) => {
    const where = `motion[${i}]`;
    if (!m || typeof m !== 'object' || Array.isArray(m)) bad(`${where}: not an object`);
    if (!Number.isInteger(m.from_step) || m.from_step < 0 || m.from_step >= n - 1) {
      bad(`${where}.from_step: ${JSON.stringify(m.from_step)} is not a step followed by another (steps 0-${n - 1})`);
    }
    if (m.to_step !== m.from_step + 1) {
      bad(`${where}.to_step: ${JSON.stringify(m.to_step)} is not the step after from_step ${m.from_step}`);
    }
    if (m.from_step <= lastFrom) {
      bad(`${where}: transition ${m.from_step}-${m.to_step} after ${lastFrom}-${lastFrom + 1} (one each, in step order)`);
    }
    lastFrom = m.from_step;
    if (typeof m.status !== 'string' || m.status === '') bad(`${where}.status: missing`);
    if (m.message !== undefined && typeof m.message !== 'string') bad(`${where}.message: not a string`);
    const samples = m.samples ?? [];
    if (!Array.isArray(samples)) bad(`${where}.samples: not a list`);
    // A solved transition begins and ends at the steps' own postures: two samples at least.
    if (m.status === 'solved' && samples.length < 2) bad(`${where}: solved but with ${samples.length} samples`);
    samples.forEach((s, k) => {
      const sw = `${where}.samples[${k}]`;
      if (!s || typeof s !== 'object') bad(`${sw}: not an object`);
      if (typeof s.time !== 'number' || !isFinite(s.time)) bad(`${sw}.time: not a number`);
      if (lastTime === null && s.time < 0) bad(`${sw}.time: ${s.time} s, before the plan's start`);
      if (lastTime !== null && s.time < lastTime) {
        bad(`${sw}.time: ${s.time} s is before ${lastTime} s, an earlier sample's (times never decrease)`);
      }
      lastTime = s.time;
      if (!PHASES.includes(s.phase)) bad(`${sw}.phase: unknown phase '${s.phase}' (${PHASES.join(', ')})`);
      checkPosture(s, sw, robots, bad, true);
      checkForces(s.forces, sw, bad);
      const c = s.clearance;
      if (c !== undefined) {
        if (!c || typeof c.surface1 !== 'string' || typeof c.surface2 !== 'string') {
          bad(`${sw}.clearance: needs surface1 and surface2`);
        }
        if (typeof c.gap !== 'number' || !isFinite(c.gap)) bad(`${sw}.clearance.gap: not a number`);
      }
    });
  });
}

// "hrp2/r_sole - ground/top", the way mcsp names a contact in messages.
export function contactName(c) {
  return `${c.robot1}/${c.surface1} - ${c.robot2}/${c.surface2}`;
}

// The (force-arrow) magnitudes of one step: every vertex force, or the force of a wrench.
export function stepForceVectors(step) {
  const out = [];
  for (const f of step.forces ?? []) {
    if (f.points) {
      for (const p of f.points) out.push({ point: p.point, force: p.force, contact: f });
    } else if (f.wrench) {
      out.push({ point: f.wrench.origin ?? null, force: f.wrench.force, contact: f });
    }
  }
  return out;
}

export function norm3(v) {
  return Math.hypot(v[0], v[1], v[2]);
}

// The largest single force arrow over the whole plan and its motion, so that every step and
// sample draws forces to the same scale and they can be compared by eye.
export function maxForce(plan) {
  let m = 0;
  const all = [...plan.steps];
  for (const t of plan.motion ?? []) all.push(...(t.samples ?? []));
  for (const st of all) for (const f of stepForceVectors(st)) m = Math.max(m, norm3(f.force));
  return m;
}

// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise, no repeated point.
export function convexHull(points) {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 1e-12) {
      lower.pop();
    }
    lower.push(q);
  }
  const upper = [];
  for (let i = p.length - 1; i >= 0; --i) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 1e-12) {
      upper.pop();
    }
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

// Whether a 2-D point lies inside (or on) a counter-clockwise convex polygon.
export function insideConvex(polygon, q, tol = 1e-9) {
  if (polygon.length < 3) return false;
  for (let i = 0; i < polygon.length; ++i) {
    const a = polygon[i];
    const b = polygon[(i + 1) % polygon.length];
    if ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) < -tol) return false;
  }
  return true;
}

// Support polygon of a free-base robot at one step: the convex hull, seen from above, of the
// patch points of its contacts with the environment, at their mean height. Null when the robot
// touches no environment surface (hanging from a table, held by others), where it means nothing.
export function supportPolygon(plan, step, robotName) {
  const env = new Set(plan.robots.filter((r) => r.kind === 'environment').map((r) => r.name));
  const pts = [];
  for (const c of step.contacts) {
    const touches = c.robot1 === robotName || c.robot2 === robotName;
    const withEnv = env.has(c.robot1) || env.has(c.robot2);
    if (touches && withEnv && c.points) pts.push(...c.points);
  }
  if (pts.length < 3) return null;
  const hull = convexHull(pts.map((p) => [p[0], p[1]]));
  if (hull.length < 3) return null;
  const z = pts.reduce((s, p) => s + p[2], 0) / pts.length;
  return { hull, z };
}

// Steps to render, from "all" or "0,2,5": indices into plan.steps. Throws PlanError on a bad list.
export function parseStepList(spec, count) {
  if (spec === undefined || spec === 'all') return [...Array(count).keys()];
  const out = [];
  for (const part of String(spec).split(',')) {
    const t = part.trim();
    if (!/^\d+$/.test(t)) throw new PlanError(`--steps: '${t}' is not a step number (0-based)`);
    const n = Number(t);
    if (n >= count) {
      throw new PlanError(`--steps: step ${n} is past the plan's last step ${count - 1}`);
    }
    out.push(n);
  }
  if (out.length === 0) throw new PlanError('--steps: no step given');
  return out;
}
