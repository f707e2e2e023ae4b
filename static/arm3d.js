// The arm on the page: the IRB 120 drawing a revision's trajectory.json in 3-D, on one clock with the 2-D
// pen-path playback of the drawing pane.
//
// - The arm is built from the joint chain GET /api/robot serves (the URDF as app/motion/robot.py reads it):
//   forward kinematics here multiplies the same joint origins (xyz, rpy = Rz Ry Rx) and axis rotations, and
//   simple shapes (cylinders) join consecutive joint origins; the marker runs from tool0 along its z axis for
//   the trajectory's tool length, so its point is the TCP.
// - Frames: the URDF base frame, metres, z up; the table top and the paper lie on z = paper origin z; drawing x
//   runs along base +x and drawing y (down the page) along base -y (trajectory.json's paper.x_axis / y_axis).
// - One clock: `clock.t` (s of the trajectory) drives the arm (joint angles interpolated between waypoints),
//   the ink on the 3-D paper (pen-down segments from the TCP positions) and the dashes of the drawing pane's SVG
//   paths (the k-th pen-down run of the trajectory is the k-th path of drawing.svg, both in drawing order).
// - Time parts (pen down, lifts and lowerings, pen-up travel): trajectory.json has none, so they are computed
//   here from its pen states and TCP heights, with the rule of app/motion/timing.py's segment_kinds.
import * as THREE from "./vendor/three/three.module.min.js";

const $ = (id) => document.getElementById(id);
const SPEEDS = [1, 2, 5, 10];
const DEFAULT_SPEED = 5;
const INK_PX_PER_MM = 4;  // resolution of the paper's ink texture
const INK_WIDTH_MM = 1.2;  // a felt marker's line (and a line still seen when the paper is small on screen)
const KIND_DOWN = 0, KIND_LIFT = 1, KIND_TRAVEL = 2;
const KIND_NAMES = ["pen down", "lifting / lowering", "pen-up travel"];

// --------------------------------------------------------------------------------------------- kinematics
function jointOrigin(j) {
  // URDF <origin>: R = Rz(yaw) Ry(pitch) Rx(roll) (three's Euler order "ZYX" is that product), then xyz
  const m = new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(j.rpy[0], j.rpy[1], j.rpy[2], "ZYX"));
  m.setPosition(j.xyz[0], j.xyz[1], j.xyz[2]);
  return m;
}

/** The frames of a chain at joint angles qDeg: one world matrix per joint (after its rotation), the last tool0. */
export function chainFrames(chain, qDeg) {
  const frames = [];
  const t = new THREE.Matrix4();
  const rot = new THREE.Matrix4();
  const axis = new THREE.Vector3();
  let k = 0;
  for (const j of chain) {
    t.multiply(j.origin || jointOrigin(j));
    if (j.type === "revolute" || j.type === "continuous") {
      axis.set(j.axis[0], j.axis[1], j.axis[2]).normalize();
      t.multiply(rot.makeRotationAxis(axis, THREE.MathUtils.degToRad(qDeg[k++])));
    }
    frames.push(t.clone());
  }
  return frames;
}

/** Pen tip (mm, base frame) for joint angles (deg): tool0 origin + tool length along tool0 z. */
export function tcpOf(chain, qDeg, toolLengthMm) {
  const tool0 = chainFrames(chain, qDeg).at(-1);
  const e = tool0.elements;  // column-major: z axis is elements 8..10, origin 12..14
  const L = toolLengthMm / 1000;
  return [(e[12] + L * e[8]) * 1000, (e[13] + L * e[9]) * 1000, (e[14] + L * e[10]) * 1000];
}

// --------------------------------------------------------------------------------------------- trajectory
function prepare(doc) {
  const w = doc.waypoints;
  const n = w.length;
  const t = new Float64Array(n), q = new Float64Array(n * 6), tcp = new Float64Array(n * 3);
  const down = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    t[i] = w[i].t;
    for (let k = 0; k < 6; k++) q[i * 6 + k] = w[i].q[k];
    for (let k = 0; k < 3; k++) tcp[i * 3 + k] = w[i].tcp[k];
    down[i] = w[i].pen === "down" ? 1 : 0;
  }
  // kind of each move i -> i+1, as app/motion/timing.py's segment_kinds decides it
  const kind = new Uint8Array(Math.max(0, n - 1));
  const parts = [0, 0, 0];
  for (let i = 0; i + 1 < n; i++) {
    const both = down[i] && down[i + 1];
    const vertical = down[i] !== down[i + 1] || (Math.abs(tcp[i * 3 + 5] - tcp[i * 3 + 2]) > 1e-6 && !both);
    kind[i] = both ? KIND_DOWN : vertical ? KIND_LIFT : KIND_TRAVEL;
    parts[kind[i]] += t[i + 1] - t[i];
  }
  // pen-down runs (one per stroke, in drawing order) with their cumulative length, for the SVG's dashes
  const runs = [];
  for (let i = 0; i < n; i++) {
    if (!down[i] || (i > 0 && down[i - 1])) continue;
    let j = i;
    while (j + 1 < n && down[j + 1]) j++;
    const cum = [0];
    for (let m = i; m < j; m++) {
      cum.push(cum.at(-1) + Math.hypot(tcp[m * 3 + 3] - tcp[m * 3], tcp[m * 3 + 4] - tcp[m * 3 + 1]));
    }
    runs.push({ start: i, end: j, cum, length: cum.at(-1) });
  }
  return { doc, n, t, q, tcp, down, kind, parts, runs, duration: n ? t[n - 1] : 0,
           toolLength: doc.tool.length_mm, paper: doc.paper };
}

function indexAt(traj, time) {
  // the last waypoint at or before `time` (binary search; times are non-decreasing)
  let lo = 0, hi = traj.n - 1;
  if (time >= traj.t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (traj.t[mid] <= time) lo = mid; else hi = mid;
  }
  return lo;
}

function sampleAt(traj, time) {
  const i = indexAt(traj, time);
  const j = Math.min(i + 1, traj.n - 1);
  const span = traj.t[j] - traj.t[i];
  const a = span > 0 ? Math.min(1, Math.max(0, (time - traj.t[i]) / span)) : 0;
  const q = [], tcp = [];
  for (let k = 0; k < 6; k++) q.push(traj.q[i * 6 + k] + a * (traj.q[j * 6 + k] - traj.q[i * 6 + k]));
  for (let k = 0; k < 3; k++) tcp.push(traj.tcp[i * 3 + k] + a * (traj.tcp[j * 3 + k] - traj.tcp[i * 3 + k]));
  const kind = i < traj.n - 1 ? traj.kind[i] : traj.kind[traj.n - 2];
  return { i, a, q, tcp, kind, down: kind === KIND_DOWN };
}

// --------------------------------------------------------------------------------------------- the 3-D view
class ArmView {
  constructor(host, robot) {
    this.host = host;
    this.chain = robot.chain.map((j) => ({ ...j, origin: jointOrigin(j) }));
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xf3f1ea);
    host.appendChild(this.renderer.domElement);
    this.renderer.domElement.setAttribute("role", "img");
    this.renderer.domElement.setAttribute("aria-label", "The IRB 120 arm drawing on the paper, in 3-D");
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 4 / 3, 0.05, 20);
    this.camera.up.set(0, 0, 1);
    this.orbit = { azimuth: -1.3, elevation: 0.72, distance: 1.4, target: new THREE.Vector3(0.26, 0, 0.2) };
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8270, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.6, -1.2, 2.0);
    this.scene.add(sun);
    this.buildArm();
    this.resize();
    this.bindOrbit();
    new ResizeObserver(() => { this.resize(); this.render(); }).observe(host);
  }

  buildArm() {
    const white = new THREE.MeshLambertMaterial({ color: 0xecebe6 });
    const joint = new THREE.MeshLambertMaterial({ color: 0xbfbdb5 });
    const dark = new THREE.MeshLambertMaterial({ color: 0x3d3f44 });
    const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 28);  // along y, height 1: scaled per use
    this.unitCylinder = unitCylinder;
    // the fixed base: a drum around axis 1 up to the first joint's housing
    const base = new THREE.Mesh(unitCylinder, dark);
    base.scale.set(0.09, 0.1, 0.09);
    base.rotation.x = Math.PI / 2;
    base.position.set(0, 0, 0.05);
    this.scene.add(base);
    // one link between consecutive joint origins that are apart; radii shrink towards the wrist
    this.links = [];
    const radii = [0.07, 0.055, 0.05, 0.04, 0.032, 0.028, 0.028];
    for (let k = 0; k + 1 < this.chain.length; k++) {
      const mesh = new THREE.Mesh(unitCylinder, white);
      mesh.matrixAutoUpdate = false;
      this.scene.add(mesh);
      this.links.push({ mesh, radius: radii[Math.min(k, radii.length - 1)] });
    }
    // a housing at each revolute joint, along its axis
    this.knuckles = [];
    let r = 0;
    for (const [k, j] of this.chain.entries()) {
      if (j.type !== "revolute" && j.type !== "continuous") continue;
      const radius = [0.075, 0.065, 0.055, 0.042, 0.036, 0.03][r++] || 0.03;
      const mesh = new THREE.Mesh(unitCylinder, joint);
      mesh.matrixAutoUpdate = false;
      this.scene.add(mesh);
      this.knuckles.push({ mesh, index: k, radius, axis: new THREE.Vector3(...j.axis).normalize() });
    }
    // the marker on the flange: a blue body and a black felt tip; lengths set when a trajectory gives the tool
    this.penBody = new THREE.Mesh(unitCylinder, new THREE.MeshLambertMaterial({ color: 0x2754c5 }));
    this.penTip = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 20), new THREE.MeshLambertMaterial({ color: 0x111111 }));
    for (const m of [this.penBody, this.penTip]) { m.matrixAutoUpdate = false; this.scene.add(m); }
    this.tcpDot = new THREE.Mesh(new THREE.SphereGeometry(0.003, 12, 8), new THREE.MeshBasicMaterial({ color: 0xd0342c }));
    this.scene.add(this.tcpDot);
  }

  setWorkcell(traj) {
    // the table under the arm and the paper, and a fresh ink texture for the paper
    for (const o of this.workcell || []) { this.scene.remove(o); o.geometry.dispose(); o.material.dispose(); }
    if (this.inkTexture) this.inkTexture.dispose();
    const [ox, oy, oz] = traj.paper.origin.map((v) => v / 1000);
    const [pw, ph] = traj.paper.size.map((v) => v / 1000);
    const table = new THREE.Mesh(new THREE.BoxGeometry(0.82, 0.62, 0.04),
      new THREE.MeshLambertMaterial({ color: 0xb9a58a }));
    table.position.set(0.2, 0, oz - 0.02 - 0.0008);
    const canvas = document.createElement("canvas");
    canvas.width = Math.round(traj.paper.size[0] * INK_PX_PER_MM);
    canvas.height = Math.round(traj.paper.size[1] * INK_PX_PER_MM);
    this.ink = { canvas, ctx: canvas.getContext("2d"), upTo: 0, lastT: 0 };
    this.inkTexture = new THREE.CanvasTexture(canvas);
    this.inkTexture.colorSpace = THREE.SRGBColorSpace;
    this.inkTexture.anisotropy = Math.min(8, this.renderer.capabilities.getMaxAnisotropy());
    const paper = new THREE.Mesh(new THREE.PlaneGeometry(pw, ph),
      new THREE.MeshBasicMaterial({ map: this.inkTexture }));  // unlit: white paper, black ink
    // drawing x along base +x, drawing y along base -y: the page's top edge is at base y = oy
    paper.position.set(ox + pw / 2, oy - ph / 2, oz + 0.0004);
    // the ink also as lines just above the paper: a 1-pixel line stays dark where the paper is small on screen
    // (the texture's mipmaps grey a thin line out), the texture gives the line its width close up
    const inkZ = oz + 0.0009;
    const downSegments = [];
    this.inkBefore = new Uint32Array(traj.n);  // pen-down moves before waypoint i
    for (let i = 0; i + 1 < traj.n; i++) {
      this.inkBefore[i + 1] = this.inkBefore[i] + (traj.kind[i] === KIND_DOWN ? 1 : 0);
      if (traj.kind[i] === KIND_DOWN) downSegments.push(i);
    }
    const pos = new Float32Array(downSegments.length * 6);
    downSegments.forEach((i, k) => {
      pos.set([traj.tcp[i * 3] / 1000, traj.tcp[i * 3 + 1] / 1000, inkZ,
        traj.tcp[i * 3 + 3] / 1000, traj.tcp[i * 3 + 4] / 1000, inkZ], k * 6);
    });
    const inkMaterial = new THREE.LineBasicMaterial({ color: 0x15151a });
    const lines = new THREE.LineSegments(new THREE.BufferGeometry(), inkMaterial);
    lines.geometry.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    lines.geometry.setDrawRange(0, 0);
    lines.frustumCulled = false;
    const tail = new THREE.LineSegments(new THREE.BufferGeometry(), inkMaterial.clone());
    tail.geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(6), 3));
    tail.frustumCulled = false;
    tail.visible = false;
    this.inkLines = { lines, tail, z: inkZ };
    this.workcell = [table, paper, lines, tail];
    for (const o of this.workcell) this.scene.add(o);
    this.traj = traj;
    this.clearInk();
    // look between the arm's shoulder and the middle of the paper
    this.orbit.target.set((ox + pw / 2) * 0.72, oy - ph / 2, oz + 0.2);
  }

  clearInk() {
    const { ctx, canvas } = this.ink;
    ctx.fillStyle = "#fffefb";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.strokeStyle = "#ccc8bd";
    ctx.lineWidth = 2;
    ctx.strokeRect(1, 1, canvas.width - 2, canvas.height - 2);
    this.ink.upTo = 0;
    this.ink.lastT = 0;
    this.inkTexture.needsUpdate = true;
  }

  inkTo(s, time) {
    // ink every pen-down move up to the sample s (from the TCP positions); going back in time starts afresh
    const traj = this.traj;
    const target = s.i;
    if (time < this.ink.lastT) this.clearInk();
    this.ink.lastT = time;
    const { ctx } = this.ink;
    const [ox, oy] = traj.paper.origin;
    const px = (k) => [(traj.tcp[k * 3] - ox) * INK_PX_PER_MM, (oy - traj.tcp[k * 3 + 1]) * INK_PX_PER_MM];
    ctx.strokeStyle = "#15151a";
    ctx.lineWidth = INK_WIDTH_MM * INK_PX_PER_MM;
    ctx.lineCap = "round";
    ctx.lineJoin = "round";
    ctx.beginPath();
    let drew = false;
    for (let i = this.ink.upTo; i < target; i++) {
      if (traj.kind[i] !== KIND_DOWN) continue;
      const [x0, y0] = px(i), [x1, y1] = px(i + 1);
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); drew = true;
    }
    this.ink.upTo = Math.max(this.ink.upTo, target);
    // the move under way: inked to where the pen is now (drawn over, longer, at the next frame)
    if (s.down && s.a > 0) {
      const [x0, y0] = px(s.i);
      ctx.moveTo(x0, y0);
      ctx.lineTo((s.tcp[0] - ox) * INK_PX_PER_MM, (oy - s.tcp[1]) * INK_PX_PER_MM);
      drew = true;
    }
    if (drew) { ctx.stroke(); this.inkTexture.needsUpdate = true; }
    const { lines, tail, z } = this.inkLines;
    lines.geometry.setDrawRange(0, 2 * this.inkBefore[s.i]);
    tail.visible = s.down && s.a > 0;
    if (tail.visible) {
      const p = tail.geometry.attributes.position;
      p.setXYZ(0, traj.tcp[s.i * 3] / 1000, traj.tcp[s.i * 3 + 1] / 1000, z);
      p.setXYZ(1, s.tcp[0] / 1000, s.tcp[1] / 1000, z);
      p.needsUpdate = true;
    }
  }

  pose(qDeg) {
    const frames = chainFrames(this.chain, qDeg);
    const p = frames.map((f) => new THREE.Vector3().setFromMatrixPosition(f));
    const up = new THREE.Vector3(0, 1, 0);
    const place = (mesh, a, b, radius) => {
      const d = new THREE.Vector3().subVectors(b, a);
      const len = d.length();
      mesh.visible = len > 1e-6;
      if (!mesh.visible) return;
      const qn = new THREE.Quaternion().setFromUnitVectors(up, d.clone().divideScalar(len));
      mesh.matrix.compose(a.clone().add(b).multiplyScalar(0.5), qn, new THREE.Vector3(radius, len, radius));
    };
    this.links.forEach((l, k) => place(l.mesh, p[k], p[k + 1], l.radius));
    for (const kn of this.knuckles) {
      const axis = kn.axis.clone().transformDirection(frames[kn.index]);
      const half = axis.multiplyScalar(kn.radius * 1.15);
      place(kn.mesh, p[kn.index].clone().sub(half), p[kn.index].clone().add(half), kn.radius);
    }
    const tool0 = frames.at(-1);
    const origin = p.at(-1);
    const z = new THREE.Vector3().setFromMatrixColumn(tool0, 2).normalize();
    const L = (this.traj ? this.traj.toolLength : 150) / 1000;
    const tipLen = Math.min(0.018, L * 0.2);
    const bodyEnd = origin.clone().addScaledVector(z, L - tipLen);
    place(this.penBody, origin, bodyEnd, 0.011);
    // the cone (apex along +y) turned to point along tool0 z, its apex at the TCP
    const cone = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), z);
    this.penTip.matrix.compose(bodyEnd.clone().addScaledVector(z, tipLen / 2), cone,
      new THREE.Vector3(0.011, tipLen, 0.011));
    this.tcpDot.position.copy(origin.clone().addScaledVector(z, L));
    return frames;
  }

  resize() {
    const w = Math.max(1, this.host.clientWidth), h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    // a view narrower than 4:3 steps back so the arm and the paper stay in the picture's width
    this.fit = Math.max(1, (4 / 3) / (w / h));
    this.camera.updateProjectionMatrix();
  }

  render() {
    const o = this.orbit;
    const d = o.distance * (this.fit || 1);
    this.camera.position.set(o.target.x + d * Math.cos(o.elevation) * Math.cos(o.azimuth),
      o.target.y + d * Math.cos(o.elevation) * Math.sin(o.azimuth), o.target.z + d * Math.sin(o.elevation));
    this.camera.lookAt(o.target);
    this.renderer.render(this.scene, this.camera);
  }

  bindOrbit() {
    // drag to turn the view about the paper, wheel (or the keys) to come closer; no addon needed
    const el = this.renderer.domElement;
    el.tabIndex = 0;
    let drag = null;
    el.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY }; el.setPointerCapture(e.pointerId); });
    el.addEventListener("pointerup", () => { drag = null; });
    el.addEventListener("pointercancel", () => { drag = null; });  // a phone took the swipe to scroll the page
    el.addEventListener("pointermove", (e) => {
      if (!drag) return;
      this.orbit.azimuth -= (e.clientX - drag.x) * 0.008;
      this.orbit.elevation = Math.min(1.5, Math.max(0.05, this.orbit.elevation + (e.clientY - drag.y) * 0.008));
      drag = { x: e.clientX, y: e.clientY };
      this.render();
    });
    el.addEventListener("wheel", (e) => {
      if (document.activeElement !== el) return;  // the wheel scrolls the page until the view is clicked
      e.preventDefault();
      this.orbit.distance = Math.min(4, Math.max(0.5, this.orbit.distance * Math.exp(e.deltaY * 0.001)));
      this.render();
    }, { passive: false });
    el.addEventListener("keydown", (e) => {
      const step = { ArrowLeft: [0.1, 0], ArrowRight: [-0.1, 0], ArrowUp: [0, 0.08], ArrowDown: [0, -0.08] }[e.key];
      if (!step) return;
      e.preventDefault();
      this.orbit.azimuth += step[0];
      this.orbit.elevation = Math.min(1.5, Math.max(0.05, this.orbit.elevation + step[1]));
      this.render();
    });
  }
}

// --------------------------------------------------------------------------------------------- the 2-D pane
class PenPathView {
  // The drawing pane's SVG paths shown as far as the clock has drawn them (stroke dashes, as playPenPath did).
  constructor(traj) {
    this.traj = traj;
    this.attach();
  }

  attach() {
    const svg = $("drawing-frame").querySelector("svg");
    this.svg = svg;
    this.paths = svg ? [...svg.querySelectorAll("path, polyline")] : [];
    this.shown = new Array(this.paths.length).fill(null);
    this.measure();
  }

  measure() {
    // non-scaling strokes are dashed in screen units: the path lengths scaled to the screen
    const ctm = this.svg ? this.svg.getScreenCTM() : null;
    const scale = ctm ? Math.hypot(ctm.a, ctm.b) : 1;
    this.lengths = this.paths.map((p) => p.getTotalLength() * scale + 2);
    this.shown.fill(null);
  }

  show(time) {
    const runs = this.traj.runs;
    const s = sampleAt(this.traj, time);
    for (let k = 0; k < this.paths.length; k++) {
      const run = runs[k];
      let frac = 1;
      if (run) {
        if (s.i < run.start) frac = 0;
        else if (s.i >= run.end) frac = 1;
        else frac = (run.cum[s.i - run.start] + s.a * (run.cum[s.i - run.start + 1] - run.cum[s.i - run.start]))
          / Math.max(run.length, 1e-9);
      }
      // not begun: hidden (a dash scaled a little short would leave a round cap's dot); done: plain; under way:
      // a dash as long as the part drawn
      const value = frac <= 0 ? -1 : frac >= 1 ? 0 : Math.round((1 - frac) * this.lengths[k] * 10) / 10;
      if (this.shown[k] === value) continue;
      const p = this.paths[k];
      p.style.transition = "none";
      p.style.visibility = value < 0 ? "hidden" : "";
      p.style.strokeDasharray = value > 0 ? `${this.lengths[k]}` : "";
      p.style.strokeDashoffset = value > 0 ? `${value}` : "";
      this.shown[k] = value;
    }
  }

  full() {
    for (const p of this.paths) {
      p.style.strokeDasharray = ""; p.style.strokeDashoffset = ""; p.style.transition = ""; p.style.visibility = "";
    }
    this.shown.fill(null);
  }
}

// --------------------------------------------------------------------------------------------- the clock
const clock = { t: 0, rate: DEFAULT_SPEED, playing: false, started: false, last: 0, raf: 0 };
let robot = null;      // GET /api/robot
let traj = null;       // the prepared trajectory of the revision shown
let view = null;       // ArmView, or null without WebGL
let pen2d = null;      // PenPathView
let loading = 0;       // which load is the newest (a newer scene replaces an older one still loading)

function fmt(s) { return `${s.toFixed(1)} s`; }

function showTime() {
  if (!traj) return;
  const s = sampleAt(traj, clock.t);
  $("arm-clock").textContent = `${fmt(clock.t)} / ${fmt(traj.duration)} · ${KIND_NAMES[s.kind]}`;
  $("arm-scrub").value = String(clock.t);
  $("arm-scrub").setAttribute("aria-valuetext", `${fmt(clock.t)} of ${fmt(traj.duration)}`);
}

function update() {
  if (!traj) return;
  const s = sampleAt(traj, clock.t);
  if (view) { view.pose(s.q); view.inkTo(s, clock.t); view.render(); }
  if (pen2d && clock.started) pen2d.show(clock.t);
  showTime();
}

function frame(now) {
  clock.raf = 0;
  if (!clock.playing) return;
  clock.t = Math.min(traj.duration, clock.t + ((now - clock.last) / 1000) * clock.rate);
  clock.last = now;
  update();
  if (clock.t >= traj.duration) { finish(); return; }
  clock.raf = requestAnimationFrame(frame);
}

function play() {
  if (!traj) return;
  if (clock.t >= traj.duration) seek(0);
  if (!clock.started) { pen2d.measure(); clock.started = true; }
  clock.playing = true;
  clock.last = performance.now();
  $("play-status").textContent = "drawing…";
  $("play").disabled = true;
  $("arm-pause").disabled = false;
  update();
  if (!clock.raf) clock.raf = requestAnimationFrame(frame);
}

function pause() {
  if (!clock.playing) return;
  clock.playing = false;
  if (clock.raf) cancelAnimationFrame(clock.raf);
  clock.raf = 0;
  $("play-status").textContent = "paused";
  $("play").disabled = false;
  $("play").textContent = "Resume";
  $("arm-pause").disabled = true;
  update();
}

function finish() {
  clock.playing = false;
  clock.started = false;
  pen2d.full();
  $("play-status").textContent = "done";
  $("play").disabled = false;
  $("play").textContent = "Play again";
  $("arm-pause").disabled = true;
  showTime();
}

function seek(time) {
  if (!traj) return;
  clock.t = Math.min(traj.duration, Math.max(0, time));
  if (!clock.started) { pen2d.measure(); clock.started = true; }
  clock.last = performance.now();
  if (!clock.playing) {
    $("play-status").textContent = clock.t >= traj.duration ? "done" : "paused";
    $("play").textContent = clock.t >= traj.duration ? "Play again" : "Resume";
  }
  update();
}

function stop() {
  clock.playing = false;
  clock.started = false;
  if (clock.raf) cancelAnimationFrame(clock.raf);
  clock.raf = 0;
  clock.t = 0;
}

function showParts() {
  const [down, lift, travel] = traj.parts;
  const total = traj.duration;
  const pct = (v) => (total > 0 ? ` (${Math.round((100 * v) / total)} %)` : "");
  const lifts = Math.max(0, traj.runs.length - 1);
  const rows = [
    ["Drawing time", fmt(total), "the planned trajectory's last time stamp"],
    ["Pen down", fmt(down) + pct(down), `${traj.runs.length} strokes`],
    ["Lifts and lowerings", fmt(lift) + pct(lift), `${lifts} lifts between strokes, plus the first and last`],
    ["Pen-up travel", fmt(travel) + pct(travel), "between strokes, with the pen up"],
  ];
  const body = $("arm-parts");
  body.textContent = "";
  for (const [name, value, note] of rows) {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = name;
    const td = document.createElement("td");
    td.textContent = value;
    const tn = document.createElement("td");
    tn.className = "muted";
    tn.textContent = note;
    tr.append(th, td, tn);
    body.appendChild(tr);
  }
}

async function getJSON(url) {
  const resp = await fetch(url);
  if (!resp.ok) throw new Error(`${url}: HTTP ${resp.status}`);
  return resp.json();
}

async function load(scene) {
  const mine = ++loading;
  stop();
  traj = null;
  const section = $("arm3d");
  const note = $("arm-note");
  section.hidden = false;
  note.textContent = "Loading the trajectory…";
  for (const id of ["play", "arm-pause", "arm-scrub", "arm-speed"]) $(id).disabled = true;
  try {
    const [model, doc] = await Promise.all([robot || getJSON("/api/robot"), getJSON(scene.links["trajectory.json"])]);
    if (mine !== loading) return;
    robot = model;
    if (doc.schema !== "sketchbot.trajectory/1" || !doc.waypoints || doc.waypoints.length < 2) {
      throw new Error(`trajectory.json is not a sketchbot.trajectory/1 with waypoints (schema ${doc.schema})`);
    }
    traj = prepare(doc);
    pen2d = new PenPathView(traj);
    if (!view) {
      try { view = new ArmView($("arm-view"), robot); } catch (err) {
        view = null;
        $("arm-view").classList.add("no-webgl");
        $("arm-view").textContent = "This browser cannot show the 3-D view (no WebGL); the drawing pane above "
          + "still follows the controls.";
      }
    }
    if (view) view.setWorkcell(traj);
    $("arm-scrub").max = String(traj.duration);
    $("arm-scrub").step = String(Math.max(0.01, traj.duration / 2000));
    showParts();
    // the drawing pane's caption: the planned time, not the scene record's estimate
    $("drawing-stats").textContent = `(${traj.runs.length} strokes, ${Math.max(0, traj.runs.length - 1)} pen lifts, `
      + `${traj.duration.toFixed(1)} s to draw)`;
    note.textContent = "";
    $("play").textContent = "Play";
    $("play-status").textContent = "";
    for (const id of ["play", "arm-scrub", "arm-speed"]) $(id).disabled = false;
    update();
  } catch (err) {
    if (mine !== loading) return;
    traj = null;
    note.textContent = `The arm cannot be shown: ${err.message}`;
    $("play").disabled = false;  // the page's own pen-path playback (app.js) still works
  }
}

function setup() {
  const speed = $("arm-speed");
  for (const v of SPEEDS) {
    const o = document.createElement("option");
    o.value = String(v);
    o.textContent = `${v}×`;
    if (v === DEFAULT_SPEED) o.selected = true;
    speed.appendChild(o);
  }
  speed.addEventListener("change", () => { clock.rate = Number(speed.value); clock.last = performance.now(); });
  $("play").addEventListener("click", () => { if (traj) play(); });
  $("arm-pause").addEventListener("click", pause);
  $("arm-scrub").addEventListener("input", () => seek(Number($("arm-scrub").value)));
  window.addEventListener("resize", () => { if (pen2d && clock.started) { pen2d.measure(); pen2d.show(clock.t); } });
  document.addEventListener("sketchbot:scene", (e) => load(e.detail));
  if (window.sketchbotScene) load(window.sketchbotScene);
}

// For the browser test and the curious: the clock, and the page's own forward kinematics.
window.sketchbotArm = {
  get ready() { return traj !== null; },
  get webgl() { return view !== null; },
  state: () => (traj ? { t: clock.t, duration: traj.duration, waypoints: traj.n, playing: clock.playing, rate: clock.rate,
    parts: { pen_down: traj.parts[0], lift: traj.parts[1], travel: traj.parts[2] }, strokes: traj.runs.length,
    inkedUpTo: view ? view.ink.upTo : null } : null),
  fk: (qDeg, toolLengthMm) => tcpOf(robot.chain, qDeg, toolLengthMm ?? traj.toolLength),
  /** The largest distance (mm) between the page's FK of trajectory.json's joint angles and its TCP positions. */
  tcpError(indices) {
    let worst = 0;
    for (const i of indices) {
      const w = traj.doc.waypoints[i];
      const p = tcpOf(robot.chain, w.q, traj.toolLength);
      worst = Math.max(worst, Math.hypot(p[0] - w.tcp[0], p[1] - w.tcp[1], p[2] - w.tcp[2]));
    }
    return worst;
  },
  /** Pen tip drawn in the 3-D view now (mm, from the marker's point), to compare with the clock's sample. */
  shownTip: () => (view ? view.tcpDot.position.toArray().map((v) => v * 1000) : null),
  sample: (time) => { const s = sampleAt(traj, time); return { i: s.i, q: s.q, tcp: s.tcp, kind: KIND_NAMES[s.kind] }; },
  seek, play, pause,
};

setup();
