// The plan's quasi-static motion as the page plays it (plan JSON "motion", checked by plan.js):
// a timeline over every transition, and the system's state at any time of it. No browser API
// here: the node tests and mcsp-view use it too.
import { contactName } from './plan.js';

// A failed transition has no samples, and the planner's clock may not advance across it (the
// first transition, or two equal postures): the page holds its step this long at least, so that
// playback shows the failure instead of skipping it. Later times move on by as much.
export const FAILED_HOLD_S = 1;

export function hasMotion(plan) {
  return Array.isArray(plan.motion) && plan.motion.length > 0;
}

// One entry per transition of the plan (k joins steps k and k+1), with its time interval on the
// page's clock, which is the samples' own unless a failure is held (FAILED_HOLD_S):
//   { from_step, to_step, status, message, solved, start, end, samples: [{ time, sample }] }
// and stepTimes[i], when step i's posture is shown, and duration. A transition the motion does
// not list counts as failed ("not computed").
export function motionTimeline(plan, hold = FAILED_HOLD_S) {
  const n = plan.steps.length;
  const byFrom = new Map((plan.motion ?? []).map((m) => [m.from_step, m]));
  const raw = [];
  for (let k = 0; k + 1 < n; ++k) {
    const m = byFrom.get(k) ?? { status: 'not computed', message: 'the motion does not list this transition' };
    const samples = m.samples ?? [];
    const solved = m.status === 'solved' && samples.length >= 2;
    raw.push({ m, samples, solved, a: solved ? samples[0].time : null, b: solved ? samples.at(-1).time : null });
  }
  // The planner's clock runs on across a failed transition, from the posture before it to the
  // one after: it spans the gap between its neighbours.
  raw.forEach((r, k) => {
    if (r.solved) return;
    r.a = k > 0 ? raw[k - 1].b : 0;
    const next = raw.slice(k + 1).find((x) => x.solved);
    r.b = Math.max(r.a, next ? next.a : r.a);
  });
  let shift = 0;
  const transitions = raw.map((r, k) => {
    const start = r.a + shift;
    if (!r.solved) shift += Math.max(0, hold - (r.b - r.a));
    return {
      from_step: k,
      to_step: k + 1,
      status: r.m.status,
      message: r.m.message ?? '',
      solved: r.solved,
      start,
      end: r.b + shift,
      samples: r.samples.map((sample) => ({ time: sample.time + (start - r.a), sample })),
    };
  });
  const stepTimes = plan.steps.map((_, i) => (i < transitions.length ? transitions[i].start : transitions.at(-1)?.end ?? 0));
  return { transitions, stepTimes, duration: stepTimes.at(-1) };
}

const lerp = (a, b, t) => a + (b - a) * t;
const lerp3 = (a, b, t) => [0, 1, 2].map((i) => lerp(a[i], b[i], t));

// Quaternions [x, y, z, w]: normalised linear interpolation on the shorter arc; samples are
// close together, where it and slerp differ by far less than a pixel.
function nlerpQuaternion(a, b, t) {
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = dot < 0 ? -1 : 1;
  const q = [0, 1, 2, 3].map((i) => lerp(a[i], s * b[i], t));
  const len = Math.hypot(...q);
  return q.map((x) => x / len);
}

// The posture between two samples: joints, base positions and centres of mass linearly, base
// orientations along the arc between them. Whatever one sample lacks is the other's.
export function interpolatePosture(s0, s1, t) {
  const configuration = {};
  for (const [robot, joints] of Object.entries(s0.configuration ?? {})) {
    const other = s1.configuration?.[robot] ?? {};
    configuration[robot] = {};
    for (const [joint, v] of Object.entries(joints)) {
      configuration[robot][joint] = joint in other ? lerp(v, other[joint], t) : v;
    }
  }
  const base = {};
  for (const [robot, p] of Object.entries(s0.base ?? {})) {
    const q = s1.base?.[robot];
    base[robot] = q
      ? { position: lerp3(p.position, q.position, t), quaternion: nlerpQuaternion(p.quaternion, q.quaternion, t) }
      : p;
  }
  const com = {};
  for (const [robot, c] of Object.entries(s0.com ?? {})) {
    const d = s1.com?.[robot];
    com[robot] = d ? lerp3(c, d, t) : c;
  }
  return { configuration, base, com };
}

// Forces between two samples: interpolated when both have the same contacts with the same
// vertices (the usual case within a phase), else the nearer sample's.
export function interpolateForces(f0 = [], f1 = [], t) {
  const alike =
    f0.length === f1.length &&
    f0.every((a, k) => {
      const b = f1[k];
      if (contactName(a) !== contactName(b)) return false;
      if (a.points) return !!b.points && a.points.length === b.points.length;
      return !!a.wrench && !!b.wrench;
    });
  if (!alike) return t < 0.5 ? f0 : f1;
  return f0.map((a, k) => {
    const b = f1[k];
    if (a.points) {
      const points = a.points.map((p, i) => ({
        point: lerp3(p.point, b.points[i].point, t),
        force: lerp3(p.force, b.points[i].force, t),
      }));
      return { ...a, points };
    }
    const wrench = { ...a.wrench, force: lerp3(a.wrench.force, b.wrench.force, t) };
    if (a.wrench.torque && b.wrench.torque) wrench.torque = lerp3(a.wrench.torque, b.wrench.torque, t);
    if (a.wrench.origin && b.wrench.origin) wrench.origin = lerp3(a.wrench.origin, b.wrench.origin, t);
    return { ...a, wrench };
  });
}

// What to show at time t (clamped to the motion):
//   { kind: 'step', step, time, transition? , failed? }  a step's own posture (the plan's step
//     display), also held through a failed transition (failed: true, transition: its index);
//   { kind: 'motion', step, time, transition, sampleIndex, alpha, phase, posture, forces,
//     moving?, gap? }  between sample sampleIndex and the next, alpha of the way.
// At a time shared by two transitions (a step), the later one is current.
export function motionStateAt(timeline, t) {
  const { transitions, duration } = timeline;
  const time = Math.min(Math.max(Number(t) || 0, 0), duration);
  let k = -1;
  for (let i = 0; i < transitions.length; ++i) if (transitions[i].start <= time) k = i;
  if (k < 0) return { kind: 'step', step: 0, time };
  const tr = transitions[k];
  if (time >= tr.end && k === transitions.length - 1) return { kind: 'step', step: tr.to_step, time };
  if (!tr.solved) return { kind: 'step', step: tr.from_step, time, transition: k, failed: true };
  if (time <= tr.start) return { kind: 'step', step: tr.from_step, time, transition: k };
  const samples = tr.samples;
  let j = 0;
  while (j + 2 < samples.length && samples[j + 1].time <= time) ++j;
  const a = samples[j];
  const b = samples[j + 1];
  const span = b.time - a.time;
  const alpha = span > 0 ? Math.min(1, (time - a.time) / span) : 1;
  if (alpha >= 1 && b.sample.phase === 'step') return { kind: 'step', step: tr.to_step, time, transition: k };
  // A sample is in its own phase, and so is the stretch up to it (from the step's posture to the
  // first lift-off sample is lifting off); the last stretch, to the final step, is the one before's.
  const phase = alpha === 0 || b.sample.phase === 'step' ? a.sample.phase : b.sample.phase;
  const state = {
    kind: 'motion',
    step: tr.from_step,
    time,
    transition: k,
    sampleIndex: j,
    alpha,
    phase,
    posture: interpolatePosture(a.sample, b.sample, alpha),
    forces: interpolateForces(a.sample.forces, b.sample.forces, alpha),
  };
  const ca = a.sample.clearance;
  const cb = b.sample.clearance;
  const moving = ca ?? cb;
  if (moving) {
    state.moving = { surface1: moving.surface1, surface2: moving.surface2 };
    // The gap is known where both ends of the stretch hold the same pair off, or at a sample.
    const same = ca && cb && ca.surface1 === cb.surface1 && ca.surface2 === cb.surface2;
    if (same) state.gap = lerp(ca.gap, cb.gap, alpha);
    else if (alpha === 0 && ca) state.gap = ca.gap;
    else if (alpha === 1 && cb) state.gap = cb.gap;
  }
  return state;
}

// The contacts to draw during transition k with these (sample) forces: closed, the contacts
// bearing them (their patches are the steps', as held contacts do not slide); target, the
// contacts of step k+1 not yet closed, where the moving contact is going.
export function transitionContacts(plan, k, forces = []) {
  const known = new Map();
  for (const st of [plan.steps[k + 1], plan.steps[k]]) {
    for (const c of [...(st?.released ?? []), ...(st?.contacts ?? [])]) known.set(contactName(c), c);
  }
  const closedNames = new Set(forces.map(contactName));
  const closed = [...closedNames].map((name) => known.get(name)).filter(Boolean);
  const target = (plan.steps[k + 1]?.contacts ?? []).filter((c) => !closedNames.has(contactName(c)));
  return { closed, target };
}

const PHASE_LABELS = { lift_off: 'lift-off', transfer: 'transfer', approach: 'approach', step: 'step' };

// One line on what a motion state (motionStateAt) shows, for the page's panel; short, for the
// caption over the view (pictures and videos may be small), without surface names and
// failure messages.
export function describeState(plan, timeline, state, short = false) {
  const n = plan.steps.length;
  if (state.kind === 'step' && !state.failed) {
    return `step ${state.step}/${n - 1}: ${plan.steps[state.step].change || ''}`;
  }
  const k = state.transition;
  const pair = `σ${k} → σ${k + 1}`;
  if (state.failed) {
    const { status, message } = timeline.transitions[k];
    return `${pair}: no motion: ${status}${message && !short ? `: ${message}` : ''}`;
  }
  let text = `${pair}: ${PHASE_LABELS[state.phase] ?? state.phase}`;
  if (short) return state.gap !== undefined ? `${text}, gap ${(1000 * state.gap).toFixed(1)} mm` : text;
  if (state.moving) {
    const { surface1, surface2 } = state.moving;
    text += ` of ${surface1} ${state.phase === 'approach' ? 'to' : 'from'} ${surface2}`;
    if (state.gap !== undefined) text += ` (gap ${(1000 * state.gap).toFixed(1)} mm)`;
  }
  return text;
}

// Frame times for a video of the whole motion: fps pictures per second of video, speed seconds of
// motion per second of video; the last frame is the motion's end.
export function frameTimes(duration, fps, speed) {
  const step = speed / fps;
  const count = Math.ceil(duration / step - 1e-9) + 1;
  return [...Array(count).keys()].map((f) => Math.min(duration, f * step));
}
