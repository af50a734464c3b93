// The viewer page: loads the plan named by ?plan= (default plan.json, what mcsp-view serves),
// shows one step at a time with the stance beside it, or plays the plan's motion in time when
// it has one, and exposes window.mcspViewer for mcsp-view --png/--gif and the browser tests.
//
// Query parameters: plan=URL, step=N (0-based, start step), time=T (seconds into the motion),
// mode=render (canvas and caption only, for pictures).
import { describeState, hasMotion, motionStateAt, motionTimeline } from './motion.js';
import { contactName, norm3, parsePlan, PlanError } from './plan.js';
import { COLOURS, PlanScene } from './scene.js';

const api = window.mcspViewer; // created by index.html before this bundle, with its error hook
const $ = (id) => document.getElementById(id);
const hex = (c) => `#${c.toString(16).padStart(6, '0')}`;

function showError(message) {
  api.fail(message);
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'style') e.style.cssText = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function fmt(x, d = 3) {
  return Number(x).toFixed(d);
}

async function fetchPlan(url) {
  let res;
  try {
    res = await fetch(url, { cache: 'no-store' });
  } catch (e) {
    throw new PlanError(`${url}: cannot load the plan file (${e.message})`);
  }
  if (!res.ok) {
    throw new PlanError(`${url}: cannot load the plan file (HTTP ${res.status} ${res.statusText})`);
  }
  return parsePlan(await res.text(), url);
}

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}

class Viewer {
  constructor(plan, source, params) {
    this.plan = plan;
    this.source = source;
    this.current = 0;
    this.playing = false;
    this.timer = null;
    this.periodMs = 1200;
    // With a motion, the page plays it in time (seconds of motion per second: speed); the step
    // controls jump to the steps' times.
    this.motion = hasMotion(plan) ? motionTimeline(plan) : null;
    this.time = 0;
    this.speed = 1;
    this.state = null;
    this.renderMode = params.get('mode') === 'render';
    document.body.classList.toggle('render', this.renderMode);
    this.scene = new PlanScene($('canvas'), plan);
    this.fitToView();
    this.scene.frameCamera();
    this.buildPanel();
    new ResizeObserver(() => {
      this.fitToView();
      this.scene.requestRender();
    }).observe($('view'));
    const start = Number(params.get('step') ?? 0);
    this.setStep(Number.isInteger(start) && start >= 0 && start < plan.steps.length ? start : 0);
    const time = Number(params.get('time'));
    if (this.motion && params.has('time') && isFinite(time)) this.setTime(time);
    this.bindKeys();
  }

  fitToView() {
    const v = $('view');
    this.scene.resize(v.clientWidth, v.clientHeight);
  }

  buildPanel() {
    const p = this.plan;
    $('title').textContent = p.scenario || '(unnamed scenario)';
    const st = p.stats ?? {};
    $('summary').textContent =
      `${p.status ?? 'unknown'} · ${p.planner ?? ''} planner · ` +
      `${p.steps.length} stance${p.steps.length === 1 ? '' : 's'}, ${p.steps.length - 1} step${p.steps.length === 2 ? '' : 's'}` +
      (st.wall_time_s !== undefined ? ` · planned in ${fmt(st.wall_time_s, 1)} s` : '') +
      (this.motion ? ` · motion ${fmt(this.motion.duration, 2)} s` : '');
    if (p.message) $('summary').append(el('div', { class: 'message' }, p.message));
    const slider = $('slider');
    slider.max = String(p.steps.length - 1);
    slider.addEventListener('input', () => this.setStep(Number(slider.value)));
    $('first').addEventListener('click', () => this.setStep(0));
    $('prev').addEventListener('click', () => this.previous());
    $('next').addEventListener('click', () => this.setStep(this.current + 1));
    $('last').addEventListener('click', () => this.setStep(p.steps.length - 1));
    $('play').addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    $('reset-camera').addEventListener('click', () => {
      this.scene.frameCamera(); // poses every step to find the plan's extent
      this.refresh();
    });
    if (this.motion) this.buildMotionControls();
    const list = $('steps');
    p.steps.forEach((s, i) => {
      const li = el('li', { 'data-step': String(i) }, el('span', { class: 'num' }, String(i)), ' ', s.change || '');
      li.addEventListener('click', () => this.setStep(i));
      list.append(li);
    });
    const legend = $('legend');
    const item = (colour, label) =>
      el('div', { class: 'item' }, el('span', { class: 'swatch', style: `background:${hex(colour)}` }), label);
    legend.append(
      item(COLOURS.unilateral, 'unilateral contact'),
      item(COLOURS.bilateral, 'bilateral contact (grasp)'),
      item(COLOURS.released, 'contact being released'),
      item(COLOURS.force, 'contact force on the bearer'),
      item(COLOURS.wrench, 'grasp force (bilateral wrench)'),
      item(COLOURS.com, 'centre of mass'),
      item(COLOURS.support, 'support polygon'),
    );
    if (this.motion) {
      legend.append(
        el(
          'div',
          { class: 'item' },
          el('span', { class: 'swatch', style: `background:${hex(COLOURS.unilateral)};opacity:0.3` }),
          'where the moving contact lands',
        ),
      );
    }
    if (this.scene.forceScale > 0) {
      const newtons = 0.1 / this.scene.forceScale;
      legend.append(el('div', { class: 'item scale' }, `force arrows: 0.1 m = ${fmt(newtons, 1)} N`));
    }
    this.showWarnings();
  }

  buildMotionControls() {
    $('motion').hidden = false;
    $('play').title = 'play the motion (space)';
    const slider = $('time-slider');
    slider.max = String(this.motion.duration);
    // Scrubbing takes over from playback.
    slider.addEventListener('input', () => {
      this.pause();
      this.setTime(Number(slider.value));
    });
    $('speed').addEventListener('change', () => (this.speed = Number($('speed').value)));
    const failed = this.motion.transitions.filter((t) => !t.solved);
    if (failed.length > 0) {
      const list = failed.map((t) => `${t.from_step}→${t.to_step}`).join(', ');
      $('motion-failures').textContent = `no motion for transition${failed.length === 1 ? '' : 's'} ${list}`;
    }
  }

  showWarnings() {
    const w = $('warnings');
    w.replaceChildren(...this.scene.warnings.map((t) => el('li', {}, t)));
    w.hidden = this.scene.warnings.length === 0;
  }

  setStep(i) {
    const n = this.plan.steps.length;
    const step = Math.max(0, Math.min(n - 1, Math.trunc(i)));
    if (!this.motion) {
      this.show({ kind: 'step', step });
      if (this.playing && step === n - 1) this.pause();
      return step;
    }
    // At a step's time; a transition of no duration after it would otherwise be current there.
    const state = motionStateAt(this.motion, this.motion.stepTimes[step]);
    this.show(state.kind === 'step' && state.step === step ? state : { kind: 'step', step, time: state.time });
    return step;
  }

  // Motion only: the state at time t (seconds on the motion's clock, clamped to it).
  setTime(t) {
    this.show(motionStateAt(this.motion, t));
    return this.time;
  }

  // The step before: with a motion, the start of the transition under way, if past it.
  previous() {
    if (this.motion && this.time > this.motion.stepTimes[this.current] + 1e-9) return this.setStep(this.current);
    return this.setStep(this.current - 1);
  }

  refresh() {
    if (this.state) this.show(this.state);
  }

  // Shows a state: a step (state.kind 'step') or a point between motion samples ('motion').
  show(state) {
    const n = this.plan.steps.length;
    const step = state.step;
    const changed = this.state === null || this.state.step !== step;
    this.state = state;
    this.current = step;
    if (state.kind === 'motion') this.scene.showMotion(state);
    else this.scene.showStep(step);
    $('slider').value = String(step);
    $('step-label').textContent = `step ${step} / ${n - 1}`;
    const s = this.plan.steps[step];
    if (this.motion) {
      this.time = state.time;
      const readout = `t = ${fmt(state.time, 2)} s / ${fmt(this.motion.duration, 2)} s`;
      const what = describeState(this.plan, this.motion, state);
      $('time-label').textContent = readout;
      $('time-slider').value = String(state.time);
      $('motion-state').textContent = what;
      $('motion-state').classList.toggle('failed', !!state.failed);
      const brief = describeState(this.plan, this.motion, state, true);
      $('caption').textContent = `${this.plan.scenario ?? ''} · t = ${fmt(state.time, 2)} s · ${brief}`;
      api.currentTime = state.time;
    } else {
      $('caption').textContent = `${this.plan.scenario ?? ''}  step ${step}/${n - 1}: ${s.change || ''}`;
    }
    // The step list and stance change with the step, not with every frame of the motion.
    if (changed) {
      for (const li of $('steps').children) li.classList.toggle('current', Number(li.dataset.step) === step);
      $('steps').children[step]?.scrollIntoView?.({ block: 'nearest' });
      this.showStance(s, step);
      this.showWarnings();
    }
    api.currentStep = step;
  }

  showStance(s, i) {
    const box = $('stance');
    const forceOf = new Map();
    for (const f of s.forces ?? []) {
      let total = [0, 0, 0];
      if (f.points) for (const p of f.points) total = total.map((t, k) => t + p.force[k]);
      else if (f.wrench) total = f.wrench.force;
      forceOf.set(contactName(f), norm3(total));
    }
    const prev = i > 0 ? new Set(this.plan.steps[i - 1].contacts.map(contactName)) : null;
    const row = (c, extra) => {
      const name = contactName(c);
      const f = forceOf.get(name);
      return el(
        'li',
        { class: `contact ${extra}` },
        el('span', { class: `badge ${c.type ?? 'unilateral'}` }, c.type ?? 'unilateral'),
        ' ',
        el('span', { class: 'pair' }, name),
        el(
          'div',
          { class: 'detail' },
          `x ${fmt(c.x)} m, y ${fmt(c.y)} m, θ ${fmt(c.theta)} rad` +
            (f !== undefined ? ` · force ${fmt(f, 1)} N` : ' · carries no force at this step'),
        ),
      );
    };
    const items = s.contacts.map((c) => row(c, prev && !prev.has(contactName(c)) ? 'added' : ''));
    for (const c of s.released ?? []) items.push(row(c, 'released'));
    box.replaceChildren(
      el('h3', {}, `Stance σ${i} (${s.contacts.length} contact${s.contacts.length === 1 ? '' : 's'})`),
      el('div', { class: 'change' }, s.change || ''),
      el('ul', {}, ...items),
    );
  }

  play() {
    this.playing = true;
    api.playing = true;
    $('play').textContent = 'pause';
    $('play').title = this.motion ? 'pause the motion (space)' : 'pause (space)';
    if (!this.motion) {
      if (this.current >= this.plan.steps.length - 1) this.setStep(0);
      this.timer = setInterval(() => this.setStep(this.current + 1), this.periodMs);
      return;
    }
    if (this.time >= this.motion.duration) this.setTime(0);
    // Display-rate playback: each frame moves the clock by the real time since the last one.
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      const t = this.setTime(this.time + ((now - last) / 1000) * this.speed);
      last = now;
      if (t >= this.motion.duration) this.pause();
      else this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    api.playing = false;
    clearInterval(this.timer);
    cancelAnimationFrame(this.frame);
    $('play').textContent = 'play';
    $('play').title = this.motion ? 'play the motion (space)' : 'play (space)';
  }

  bindKeys() {
    window.addEventListener('keydown', (e) => {
      // A focused slider moves itself with the arrow keys; stepping here too would skip a step.
      if (e.target instanceof HTMLInputElement) return;
      if (e.key === ' ') {
        e.preventDefault();
        this.playing ? this.pause() : this.play();
      } else if (e.key === 'ArrowRight') {
        this.setStep(this.current + 1);
      } else if (e.key === 'ArrowLeft') {
        this.previous();
      } else if (e.key === 'Home') {
        this.setStep(0);
      } else if (e.key === 'End') {
        this.setStep(this.plan.steps.length - 1);
      }
    });
  }
}

// Resolves after the browser has drawn a frame with the scene's current state.
function afterPaint(viewer) {
  viewer.scene.render();
  return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())));
}

async function main() {
  const params = new URLSearchParams(location.search);
  const source = params.get('plan') || 'plan.json';
  $('source').textContent = source;
  if (!webglAvailable()) throw new PlanError('this browser offers no WebGL: the 3-D view needs it');
  const plan = await fetchPlan(source);
  let viewer;
  try {
    viewer = new Viewer(plan, source, params);
  } catch (e) {
    if (e instanceof PlanError) throw new PlanError(`${source}: ${e.message}`);
    throw e;
  }
  // Meshes arrive after the robots exist: frame the camera again on what they cover, and show
  // what could not be drawn.
  await viewer.scene.meshesLoaded();
  viewer.scene.frameCamera();
  viewer.refresh();
  viewer.showWarnings();
  Object.assign(api, {
    emptyRobots: viewer.scene.emptyRobots(),
    steps: plan.steps.length,
    changes: plan.steps.map((s) => s.change),
    scenario: plan.scenario,
    status: plan.status,
    plan,
    warnings: viewer.scene.warnings,
    // setStep resolves once the step is on screen (for screenshots).
    setStep: async (i) => {
      const s = viewer.setStep(i);
      await afterPaint(viewer);
      return s;
    },
    next: () => viewer.setStep(viewer.current + 1),
    prev: () => viewer.setStep(viewer.current - 1),
    play: () => viewer.play(),
    pause: () => viewer.pause(),
    setRobotsVisible: async (v, names = null) => {
      viewer.scene.setRobotsVisible(v, names);
      await afterPaint(viewer);
    },
    surfaceWorldPoints: (name) => viewer.scene.surfaceWorldPoints(name),
    robotPose: (name) => viewer.scene.robotPose(name),
    // The motion (none: hasMotion false, duration 0): its length on the page's clock, when each
    // step is shown, and every sample's time and phase by transition.
    hasMotion: viewer.motion !== null,
    duration: viewer.motion?.duration ?? 0,
    stepTimes: viewer.motion?.stepTimes ?? [],
    motionSamples: (viewer.motion?.transitions ?? []).flatMap((t, k) =>
      t.samples.map((s, index) => ({ transition: k, index, time: s.time, phase: s.sample.phase })),
    ),
    // setTime resolves once the state at time t is on screen, to what is shown.
    setTime: async (t) => {
      if (!viewer.motion) throw new Error('the plan has no motion');
      viewer.setTime(t);
      await afterPaint(viewer);
      return api.motionState();
    },
    motionState: () => {
      const { kind, step, time, transition, failed, phase, sampleIndex, alpha, gap } = viewer.state;
      return { kind, step, time, transition, failed: !!failed, phase, sampleIndex, alpha, gap };
    },
  });
  await afterPaint(viewer);
  api.state = 'ready';
  api.ready = true;
  document.body.classList.add('ready');
}

main().catch((e) => showError(e instanceof PlanError ? e.message : `viewer failed: ${e.message}`));
