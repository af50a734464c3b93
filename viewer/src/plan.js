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
    for (const [robot, joints] of Object.entries(st.configuration ?? {})) {
      if (!robots.has(robot)) bad(`${where}.configuration: unknown robot '${robot}'`);
      for (const [joint, v] of Object.entries(joints)) {
        if (typeof v !== 'number' || !isFinite(v)) {
          bad(`${where}.configuration.${robot}.${joint}: not a number`);
        }
      }
    }
    for (const [robot, base] of Object.entries(st.base ?? {})) {
      if (!robots.has(robot)) bad(`${where}.base: unknown robot '${robot}'`);
      if (!isPose(base)) bad(`${where}.base.${robot}: not {position, quaternion}`);
    }
    for (const [k, c] of [...st.contacts, ...(st.released ?? [])].entries()) {
      const cw = `${where}.contacts[${k}]`;
      if (!robots.has(c.robot1) || !robots.has(c.robot2)) bad(`${cw}: unknown robot`);
      if (c.points !== undefined && !(Array.isArray(c.points) && c.points.every((p) => isVec(p, 3)))) {
        bad(`${cw}: points are not [x, y, z] triples`);
      }
    }
    for (const [k, f] of (st.forces ?? []).entries()) {
      const fw = `${where}.forces[${k}]`;
      if (f.points !== undefined) {
        if (!Array.isArray(f.points) || !f.points.every((p) => isVec(p.point, 3) && isVec(p.force, 3))) {
          bad(`${fw}: points need point and force triples`);
        }
      } else if (f.wrench !== undefined) {
        if (!isVec(f.wrench.force, 3)) bad(`${fw}: wrench.force is not a triple`);
      } else {
        bad(`${fw}: neither points nor wrench`);
      }
    }
  });
  return plan;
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

// The largest single force arrow over the whole plan, so that every step draws forces to the
// same scale and steps can be compared by eye.
export function maxForce(plan) {
  let m = 0;
  for (const st of plan.steps) for (const f of stepForceVectors(st)) m = Math.max(m, norm3(f.force));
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
