// The three.js side of the viewer: robots from their URDF text (urdf-loader), posed step by
// step from the plan or sample by sample from its motion, the contact surfaces on their bodies,
// and overlays (contact patches, force arrows, centres of mass over support polygons).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import URDFLoader from 'urdf-loader';

import {
  contactName,
  insideConvex,
  maxForce,
  norm3,
  PlanError,
  stepForceVectors,
  supportPolygon,
} from './plan.js';
import { transitionContacts } from './motion.js';

// Colours by meaning; the legend in the page uses the same ones (see COLOURS in main.js).
export const COLOURS = {
  background: 0xeef0f3,
  unilateral: 0x1f9e4a,
  bilateral: 0xe07400,
  released: 0xf2c200,
  force: 0xc0182a,
  wrench: 0x7b2cbf,
  com: 0xd81b60,
  support: 0x1565c0,
  comInside: 0x1f9e4a,
  comOutside: 0xe07400,
  envSurface: 0x4fb0c6,
  robotSurface: 0x303848,
};

const Z_UP = new THREE.Vector3(0, 0, 1);
const Y_AXIS = new THREE.Vector3(0, 1, 0);

// Overlays are drawn over the robots (no depth test): a sole patch under a foot or a force at
// a hidden vertex would be invisible otherwise, and they are what the picture is about.
function overlayMaterial(color, opacity = 1) {
  return new THREE.MeshBasicMaterial({
    color,
    transparent: opacity < 1,
    opacity,
    depthTest: false,
    depthWrite: false,
    side: THREE.DoubleSide,
  });
}

function lineMaterial(color, opts = {}) {
  return new THREE.LineBasicMaterial({ color, depthTest: opts.depthTest ?? false, transparent: true });
}

function poseObject(obj, pose) {
  obj.position.set(...pose.position);
  const [x, y, z, w] = pose.quaternion;
  obj.quaternion.set(x, y, z, w).normalize();
}

// A filled convex polygon through world points (a contact patch), and its outline.
function polygonMesh(points, color, opacity) {
  const group = new THREE.Group();
  const pos = [];
  for (let i = 1; i + 1 < points.length; ++i) pos.push(...points[0], ...points[i], ...points[i + 1]);
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  group.add(new THREE.Mesh(geo, overlayMaterial(color, opacity)));
  const outline = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(...p)));
  group.add(new THREE.LineLoop(outline, lineMaterial(color)));
  return group;
}

// A mesh file served by mcsp-view (GET mesh?robot=R&uri=U, the URI as the URDF writes it), as
// an object to hang under the URDF element. COLLADA's unit is applied and its up axis is not,
// as the planner reads the file (io/mesh_file.h).
async function loadMeshObject(url, uri, material) {
  const ext = (/\.([a-z0-9]+)$/i.exec(uri.split('?')[0]) || [])[1]?.toLowerCase();
  if (ext === 'stl') {
    const geometry = await new STLLoader().loadAsync(url);
    geometry.computeVertexNormals();
    return new THREE.Mesh(geometry, material || new THREE.MeshStandardMaterial());
  }
  if (ext === 'dae') {
    const dae = await new ColladaLoader().loadAsync(url);
    dae.scene.rotation.set(0, 0, 0);
    return dae.scene;
  }
  if (ext === 'obj') {
    const group = await new OBJLoader().loadAsync(url);
    if (material) group.traverse((o) => o.isMesh && (o.material = material));
    return group;
  }
  throw new Error(`no loader for '.${ext ?? ''}' files`);
}

// Triangles a robot has to show (0: the picture would have no robot in it).
function countTriangles(object) {
  let n = 0;
  object.traverse((o) => {
    if (!o.isMesh || !o.geometry || !o.visible) return;
    const g = o.geometry;
    n += g.index ? g.index.count / 3 : (g.attributes.position?.count ?? 0) / 3;
  });
  return n;
}

export class PlanScene {
  constructor(canvas, plan) {
    this.plan = plan;
    this.warnings = [];
    this.meshLoads = []; // promises of the meshes being fetched
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(COLOURS.background, 1);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 200);
    // mcsp (like URDF) is z-up; three.js defaults to y-up.
    this.camera.up.copy(Z_UP);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x808890, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    const fill = new THREE.DirectionalLight(0xffffff, 0.6);
    fill.position.set(-3, 2, 2);
    this.scene.add(fill);

    this.robots = new Map(); // name -> URDFRobot
    this.surfaceFrames = new Map(); // "robot/surface" -> Object3D at the surface frame
    this.loadRobots();
    this.drawSurfaces();
    this.overlay = new THREE.Group();
    this.scene.add(this.overlay);
    this.forceScale = 0;
    this.pendingRender = false;
  }

  loadRobots() {
    for (const r of this.plan.robots) {
      const loader = new URDFLoader();
      loader.parseVisual = true;
      loader.parseCollision = false;
      // Mesh URIs reach loadMeshCb as the URDF writes them; the plan JSON says which file
      // each one is on the planner's host, and mcsp-view serves exactly those files.
      loader.packages = (name) => `package://${name}`;
      loader.loadMeshCb = (path, manager, material, done) => {
        if (!(r.mesh_files ?? {})[path]) {
          this.warnings.push(`robot '${r.name}': mesh '${path}' was not found by the planner; not drawn`);
          done(new THREE.Group());
          return;
        }
        const url = `mesh?robot=${encodeURIComponent(r.name)}&uri=${encodeURIComponent(path)}`;
        this.meshLoads.push(
          loadMeshObject(url, path, material).then(
            (object) => done(object),
            (e) => {
              this.warnings.push(`robot '${r.name}': mesh '${path}' could not be drawn (${e.message || e})`);
              done(new THREE.Group());
            },
          ),
        );
      };
      // Browsers do not throw on malformed XML: they return a document with a <parsererror>,
      // which urdf-loader would read as a robot with links missing.
      const doc = new DOMParser().parseFromString(r.urdf_text, 'text/xml');
      const parseError = doc.querySelector('parsererror');
      if (parseError) {
        // Chromium wraps the message in boilerplate; its first <div> holds the message itself.
        const text = (parseError.querySelector('div') ?? parseError).textContent || 'malformed XML';
        const why = text.replace(/\s+/g, ' ').trim();
        throw new PlanError(`robot '${r.name}': cannot read its URDF (${r.urdf ?? 'inline text'}: ${why})`);
      }
      if (!doc.querySelector('robot')) {
        throw new PlanError(`robot '${r.name}': cannot read its URDF (no <robot> element)`);
      }
      // A URDF without <visual> (collision shapes only, as many environment files are) is
      // drawn from its collision shapes, so that it still shows.
      if (!doc.querySelector('visual')) {
        loader.parseVisual = false;
        loader.parseCollision = true;
      }
      let robot;
      try {
        robot = loader.parse(doc);
      } catch (e) {
        throw new PlanError(`robot '${r.name}': cannot read its URDF (${e.message})`);
      }
      if (!robot || !robot.links) throw new PlanError(`robot '${r.name}': cannot read its URDF`);
      robot.name = r.name;
      if (r.root_body && robot.urdfName !== r.root_body) {
        this.warnings.push(
          `robot '${r.name}': URDF root link '${robot.urdfName}' is not the planner's root '${r.root_body}'`,
        );
      }
      if (r.base_placement) poseObject(robot, r.base_placement);
      this.robots.set(r.name, robot);
      this.scene.add(robot);
    }
    // Without an environment there is no floor in the picture; a grid keeps the sense of up.
    if (!this.plan.robots.some((r) => r.kind === 'environment')) {
      const grid = new THREE.GridHelper(2, 20, 0xb0b4bc, 0xd0d4da);
      grid.rotation.x = Math.PI / 2;
      this.scene.add(grid);
    }
  }

  // Every surface of the scenario on its body: environment surfaces filled (where contacts may
  // land), robot and object surfaces outlined (what may touch). They move with their links.
  drawSurfaces() {
    for (const s of this.plan.surfaces ?? []) {
      const robot = this.robots.get(s.robot);
      const link = robot && robot.links[s.body];
      if (!link) {
        this.warnings.push(`surface '${s.robot}/${s.name}': no link '${s.body}' in the robot's URDF`);
        continue;
      }
      const frame = new THREE.Group();
      poseObject(frame, s.frame);
      frame.name = `${s.robot}/${s.name}`;
      link.add(frame);
      this.surfaceFrames.set(frame.name, frame);
      // The frame's z points into the body: lift the drawing 1.5 mm outwards, off the body face.
      const shape = new THREE.Shape(s.polygon.map(([x, y]) => new THREE.Vector2(x, y)));
      const env = this.plan.robots.find((r) => r.name === s.robot).kind === 'environment';
      const pts = s.polygon.map(([x, y]) => new THREE.Vector3(x, y, -0.0015));
      const outline = new THREE.LineLoop(
        new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineBasicMaterial({ color: env ? COLOURS.envSurface : COLOURS.robotSurface }),
      );
      frame.add(outline);
      if (env) {
        const fill = new THREE.Mesh(
          new THREE.ShapeGeometry(shape),
          new THREE.MeshBasicMaterial({
            color: COLOURS.envSurface,
            transparent: true,
            opacity: 0.12,
            side: THREE.DoubleSide,
            depthWrite: false,
            polygonOffset: true,
            polygonOffsetFactor: -2,
            polygonOffsetUnits: -2,
          }),
        );
        fill.position.z = -0.0015;
        frame.add(fill);
      }
    }
  }

  // Poses every robot as a step (or motion sample) has it: free-flyer bases from its base,
  // joints from its configuration (joints it does not list keep their value, as in the plan file).
  poseRobots(step) {
    for (const [name, robot] of this.robots) {
      const base = step.base?.[name];
      if (base) poseObject(robot, base);
      for (const [joint, value] of Object.entries(step.configuration?.[name] ?? {})) {
        if (!robot.joints[joint]) {
          const w = `robot '${name}': the plan sets joint '${joint}', which its URDF lacks`;
          if (!this.warnings.includes(w)) this.warnings.push(w);
          continue;
        }
        robot.setJointValue(joint, value);
      }
      robot.updateMatrixWorld(true);
    }
  }

  // Resolves when every mesh fetch has ended (drawn or warned about).
  async meshesLoaded() {
    await Promise.all(this.meshLoads);
    for (const robot of this.robots.values()) robot.updateMatrixWorld(true);
  }

  // Robots with nothing to draw: no triangle in any of their links.
  emptyRobots() {
    return [...this.robots.entries()].filter(([, robot]) => countTriangles(robot) === 0).map(([name]) => name);
  }

  // The region the camera frames: robots and objects at every step (the environment is large
  // and would shrink them to dots), and every contact patch.
  planBounds() {
    const box = new THREE.Box3();
    const movers = this.plan.robots.filter((r) => r.kind !== 'environment').map((r) => r.name);
    for (const step of this.plan.steps) {
      this.poseRobots(step);
      for (const name of movers) box.expandByObject(this.robots.get(name));
      for (const c of step.contacts) for (const p of c.points ?? []) box.expandByPoint(new THREE.Vector3(...p));
    }
    if (box.isEmpty()) for (const robot of this.robots.values()) box.expandByObject(robot);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    return box;
  }

  // Looks at the plan's region from the front-right and above: a walk along +x then runs left
  // to right across the picture, like the paper's figures.
  frameCamera() {
    const box = this.planBounds();
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 0.15);
    this.sceneSize = r;
    const dir = new THREE.Vector3(0.35, -1, 0.42).normalize();
    const aspect = this.camera.aspect || 1;
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * aspect);
    // The bounding sphere is a loose fit for a long walk; shrink the distance until the box's
    // corners, as projected, fill 90 % of the view.
    let dist = (r * 1.02) / Math.sin(Math.min(vfov, hfov) / 2);
    const corners = [];
    for (const x of [box.min.x, box.max.x])
      for (const y of [box.min.y, box.max.y])
        for (const z of [box.min.z, box.max.z]) corners.push(new THREE.Vector3(x, y, z));
    this.controls.target.copy(sphere.center);
    for (let iter = 0; iter < 6; ++iter) {
      this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
      this.camera.near = Math.max(dist / 200, 0.005);
      this.camera.far = dist * 50;
      this.camera.lookAt(sphere.center);
      this.camera.updateProjectionMatrix();
      this.camera.updateMatrixWorld(true);
      let extent = 0;
      for (const c of corners) {
        const p = c.clone().project(this.camera);
        extent = Math.max(extent, Math.abs(p.x), Math.abs(p.y));
      }
      if (!(extent > 0) || Math.abs(extent - 0.9) < 0.01) break;
      // Never inside the bounding sphere: every corner stays in front of the camera.
      dist = Math.max(dist * Math.min(Math.max(extent / 0.9, 0.5), 2), 1.1 * r);
    }
    this.controls.update();
    const fmax = maxForce(this.plan);
    // The longest force arrow of the plan is 40 % of the framed radius.
    this.forceScale = fmax > 0 ? (0.4 * r) / fmax : 0;
  }

  resize(width, height) {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
  }

  arrow(origin, force, color) {
    const len = norm3(force) * this.forceScale;
    if (!(len > 1e-6)) return null;
    const dir = new THREE.Vector3(...force).normalize();
    const width = Math.min(0.012 * this.sceneSize, len * 0.25) + 0.002;
    const head = Math.min(len * 0.35, 6 * width);
    const g = new THREE.Group();
    const mat = overlayMaterial(color);
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(width / 2, width / 2, len - head, 8), mat);
    shaft.position.y = (len - head) / 2;
    const cone = new THREE.Mesh(new THREE.ConeGeometry(width * 1.4, head, 12), mat);
    cone.position.y = len - head / 2;
    g.add(shaft, cone);
    g.position.set(...origin);
    g.quaternion.setFromUnitVectors(Y_AXIS, dir);
    g.renderOrder = 30;
    g.traverse((o) => (o.renderOrder = 30));
    return g;
  }

  clearOverlay() {
    for (const child of [...this.overlay.children]) {
      this.overlay.remove(child);
      child.traverse((o) => {
        o.geometry?.dispose();
        o.material?.dispose();
      });
    }
  }

  // Poses the system at step i and draws its overlays.
  showStep(i) {
    const step = this.plan.steps[i];
    this.poseRobots(step);
    this.clearOverlay();
    const prev = i > 0 ? new Set(this.plan.steps[i - 1].contacts.map(contactName)) : null;
    for (const c of step.contacts) {
      if (!c.points || c.points.length < 3) continue;
      const kind = c.type === 'bilateral' ? 'bilateral' : 'unilateral';
      const isNew = prev !== null && !prev.has(contactName(c));
      const patch = polygonMesh(c.points, COLOURS[kind], isNew ? 0.9 : 0.6);
      patch.traverse((o) => (o.renderOrder = 20));
      this.overlay.add(patch);
    }
    for (const c of step.released ?? []) {
      if (!c.points || c.points.length < 3) continue;
      const patch = polygonMesh(c.points, COLOURS.released, 0.45);
      patch.traverse((o) => (o.renderOrder = 19));
      this.overlay.add(patch);
    }
    for (const f of stepForceVectors(step)) {
      if (!f.point) continue;
      const a = this.arrow(f.point, f.force, f.contact.wrench ? COLOURS.wrench : COLOURS.force);
      if (a) this.overlay.add(a);
    }
    this.drawCentresOfMass(step);
    this.requestRender();
  }

  // Poses the system between two samples of transition state.transition (motionStateAt in
  // motion.js) and draws its overlays: the patches of the contacts bearing the forces, faintly
  // the ones the moving contact is going to, the forces, and the centres of mass over the
  // support the closed contacts give.
  showMotion(state) {
    this.poseRobots(state.posture);
    this.clearOverlay();
    const { closed, target } = transitionContacts(this.plan, state.transition, state.forces);
    const patches = [
      ...closed.map((c) => [c, 0.6, 20]),
      ...target.map((c) => [c, 0.2, 17]),
    ];
    for (const [c, opacity, order] of patches) {
      if (!c.points || c.points.length < 3) continue;
      const patch = polygonMesh(c.points, COLOURS[c.type === 'bilateral' ? 'bilateral' : 'unilateral'], opacity);
      patch.traverse((o) => (o.renderOrder = order));
      this.overlay.add(patch);
    }
    for (const f of stepForceVectors({ forces: state.forces })) {
      if (!f.point) continue;
      const a = this.arrow(f.point, f.force, f.contact.wrench ? COLOURS.wrench : COLOURS.force);
      if (a) this.overlay.add(a);
    }
    this.drawCentresOfMass({ com: state.posture.com, contacts: closed });
    this.requestRender();
  }

  drawCentresOfMass(step) {
    const size = 0.02 * this.sceneSize + 0.004;
    for (const r of this.plan.robots) {
      const com = step.com?.[r.name];
      if (!com || r.kind !== 'free_base') continue;
      const ball = new THREE.Mesh(new THREE.SphereGeometry(size, 16, 12), overlayMaterial(COLOURS.com));
      ball.position.set(...com);
      ball.renderOrder = 40;
      this.overlay.add(ball);
      const support = supportPolygon(this.plan, step, r.name);
      if (!support) continue;
      const z = support.z + 0.002;
      const hull = support.hull.map(([x, y]) => [x, y, z]);
      const poly = polygonMesh(hull, COLOURS.support, 0.18);
      poly.traverse((o) => (o.renderOrder = 18));
      this.overlay.add(poly);
      const inside = insideConvex(support.hull, [com[0], com[1]]);
      const drop = new THREE.Line(
        new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...com), new THREE.Vector3(com[0], com[1], z)]),
        lineMaterial(COLOURS.com),
      );
      drop.renderOrder = 40;
      this.overlay.add(drop);
      const mark = new THREE.Mesh(
        new THREE.RingGeometry(size * 0.6, size * 1.3, 24),
        overlayMaterial(inside ? COLOURS.comInside : COLOURS.comOutside),
      );
      mark.position.set(com[0], com[1], z);
      mark.renderOrder = 41;
      this.overlay.add(mark);
    }
  }

  // Shows or hides robots and objects (not the environment): with the tests' screenshots, the
  // pixels that change are the robots' own.
  // names: only these robots (default: every robot and object).
  setRobotsVisible(visible, names = null) {
    for (const r of this.plan.robots) {
      if (r.kind === 'environment' || (names && !names.includes(r.name))) continue;
      this.robots.get(r.name).visible = visible;
    }
    this.requestRender();
  }

  // World positions of a surface's polygon vertices as the viewer has posed them: the tests
  // compare them with the planner's own kinematics (contact points in the plan JSON).
  surfaceWorldPoints(qualifiedName) {
    const frame = this.surfaceFrames.get(qualifiedName);
    if (!frame) return null;
    frame.updateMatrixWorld(true);
    const s = this.plan.surfaces.find((x) => `${x.robot}/${x.name}` === qualifiedName);
    return s.polygon.map(([x, y]) => new THREE.Vector3(x, y, 0).applyMatrix4(frame.matrixWorld).toArray());
  }

  // A robot's root pose as the viewer has placed it, for the tests.
  robotPose(name) {
    const robot = this.robots.get(name);
    if (!robot) return null;
    return { position: robot.position.toArray(), quaternion: robot.quaternion.toArray() };
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  requestRender() {
    if (this.pendingRender) return;
    this.pendingRender = true;
    requestAnimationFrame(() => {
      this.pendingRender = false;
      this.render();
    });
  }
}
