// Playback: where every part and every robot joint is at time t. With a
// timeline the robots drive the held parts; without one, each step takes one
// second and held parts move along a lifted path (up, across, down).
import { Matrix4, Quaternion, Vector3 } from 'three';
import { ldrawPoseMatrix, ldrawToPlate, matrixFromRows } from './frames.js';
import { gridOf } from './grid.js';
import { feederPose, partTable, planStates } from './plan_state.js';
import { forward, makeChain } from './kinematics.js';
import { duration, sampleTrack, trackAt } from './timeline.js';
import { TOP_TOOL, planGrippers, planTopToolBody, stepTool, stripOffset } from './tools.js';

const smooth = (u) => u * u * (3 - 2 * u);

function lifted(pose, dy) {
  return { position: [pose.position[0], pose.position[1] + dy, pose.position[2]], matrix: pose.matrix };
}

// Interpolates two LDraw-frame rigid matrices: position linearly, rotation by slerp.
export function blend(a, b, u) {
  const pa = new Vector3();
  const pb = new Vector3();
  const qa = new Quaternion();
  const qb = new Quaternion();
  const s = new Vector3();
  a.decompose(pa, qa, s);
  b.decompose(pb, qb, s);
  return new Matrix4().compose(pa.lerp(pb, u), qa.slerp(qb, u), new Vector3(1, 1, 1));
}

export class Playback {
  // timeline: as checkTimeline returns it, or null.
  constructor(view, timeline = null) {
    this.view = view;
    this.grid = gridOf(view);
    this.timeline = timeline;
    this.parts = partTable(view);
    this.states = planStates(view);
    this.steps = view.plan.steps || [];
    this.plateFrame = timeline ? matrixFromRows(timeline.plate.frame) : new Matrix4();
    this.toCell = this.plateFrame.clone().multiply(ldrawToPlate());
    this.chains = timeline ? timeline.robots.map(makeChain) : [];
    this.grippers = timeline ? timeline.robots.map((r) => r.gripper) : [];
    this.planGrippers = planGrippers(view.plan);
    this.travelY = this.#travelHeight();
    this.times = this.#stepTimes();
    this.duration = timeline ? duration(timeline) : this.steps.length;
    if (timeline) this.events = this.#events();
  }

  // The LDraw Y (negative is up) at which held parts travel: three standard bricks above everything.
  #travelHeight() {
    let top = this.view.plate.position[1];
    const see = (p) => {
      top = Math.min(top, p.position[1]);
    };
    this.view.scene.forEach(see);
    this.view.goal.forEach(see);
    for (const s of this.steps) for (const p of Object.values(s.poses || {})) see(p);
    return top - 3 * this.grid.brick;
  }

  #stepTimes() {
    if (!this.timeline) return this.steps.map((s, k) => ({ start: k, grip: k + 0.5, end: k + 1, robot: null }));
    const byIndex = new Map(this.timeline.steps.map((s) => [s.index, s]));
    return this.steps.map((s) => {
      const t = byIndex.get(s.index);
      if (!t) throw new Error(`timeline: no step for plan step ${s.index}`);
      return { start: t.start, grip: t.grip, end: t.end, robot: t.robot };
    });
  }

  // Per part, its picks and places in time order (timeline mode).
  #events() {
    const events = new Map();
    this.steps.forEach((s, k) => {
      for (const id of s.parts || []) {
        if (!events.has(id)) events.set(id, []);
        events.get(id).push({ t: this.times[k].grip, k, action: s.action });
      }
    });
    for (const list of events.values()) list.sort((a, b) => a.t - b.t || a.k - b.k);
    return events;
  }

  world(pose) {
    return this.toCell.clone().multiply(ldrawPoseMatrix(pose));
  }

  // Number of steps finished at t, and the step running at t (index into plan steps, -1 before the
  // first; a step that has just ended stays current until the next one starts).
  completed(t) {
    let n = 0;
    for (const s of this.times) if (s.end <= t + 1e-9) ++n;
    return n;
  }
  current(t) {
    let best = -1;
    this.times.forEach((s, k) => {
      if (s.start < t - 1e-9 && (best < 0 || s.start >= this.times[best].start)) best = k;
    });
    return best;
  }
  // The time at which the first k steps (in order of their ends) are done; 0 for k = 0.
  timeAfter(k) {
    if (k <= 0) return 0;
    const ends = this.times.map((s) => s.end).sort((a, b) => a - b);
    return ends[Math.min(k, ends.length) - 1];
  }

  // Without a timeline: the gripper at t, drawn at the gripped part (null when it holds nothing
  // and no pick or place is running). Returns the part, the scene axis the jaws close along, the
  // part's half width along it in LDU and the step's tool (tools.js stepTool); for a top tool
  // also its tip frame (topTool).
  gripAt(t) {
    if (this.timeline) return null;
    const n = this.steps.length;
    const k = Math.min(n, Math.max(0, Math.floor(t)));
    let step = null;
    if (k < n && t > k) step = this.steps[k];
    else if (k > 0 && this.steps[k - 1].action === 'pick') step = this.steps[k - 1];
    if (!step || !step.grip) return null;
    const id = step.grip.part;
    const part = this.parts.get(id);
    const shape = part && this.view.shapes[part.part];
    const matrix = this.partMatrices(t).get(id);
    if (!shape || !matrix) return null;
    const state = this.states[Math.min(k + 1, n)].get(id) || this.states[k].get(id);
    const turned = state && Math.abs(state.pose.matrix[0]) < 0.5;
    const alongX = step.grip.axis !== 'z';
    const studs = alongX !== turned ? shape.studs_x : shape.studs_z;
    const half = this.grid.half * studs;
    const tool = stepTool(this.planGrippers, step);
    const grip = { id, axis: alongX ? 'x' : 'z', half, height: this.grid.level * shape.height_levels, matrix, tool };
    const across = alongX !== turned ? shape.studs_z : shape.studs_x;
    if (tool.type === TOP_TOOL) grip.topTool = this.#topToolAt(grip, studs, across, step.grip.press);
    return grip;
  }

  // The top tool on a gripped part (no timeline): its tip frame in the cell frame, in LDU scaled to
  // metres as the parts' matrices are (x along the grip axis, z down into the part, origin on the
  // part's top face over the strip it engages), and its body in LDU (along, across, up).
  #topToolAt(grip, studs, across, press) {
    const toScene = this.toCell.clone().invert();
    const top = new Vector3().setFromMatrixPosition(grip.matrix).applyMatrix4(toScene);
    const x = grip.axis === 'x' ? new Vector3(1, 0, 0) : new Vector3(0, 0, 1);
    const z = new Vector3(0, 1, 0); // LDraw y points down
    const y = new Vector3().crossVectors(z, x);
    const acrossAxis = grip.axis === 'x' ? new Vector3(0, 0, 1) : new Vector3(1, 0, 0);
    const off = stripOffset(this.grid, studs, across, grip.tool.bandStuds, press);
    const tip = top.addScaledVector(x, off.along).addScaledVector(acrossAxis, off.across);
    const frame = new Matrix4().makeBasis(x, y, z).setPosition(tip);
    return { tip: this.toCell.clone().multiply(frame), body: planTopToolBody(this.grid, grip.tool.bandStuds) };
  }

  // Robots at t: per chain, the forward kinematics, the jaw opening and the gripper it carries.
  robots(t) {
    return this.chains.map((chain, k) => {
      const track = trackAt(this.timeline, chain.name, t);
      const { q, opening } = track ? sampleTrack(track, t) : { q: chain.joints.map(() => 0), opening: null };
      return { name: chain.name, q, opening, gripper: this.grippers[k], ...forward(chain, q) };
    });
  }

  tcpAt(robot, t) {
    const chain = this.chains.find((c) => c.name === robot);
    if (!chain) throw new Error(`timeline: step names unknown robot ${robot}`);
    const track = trackAt(this.timeline, robot, t);
    return forward(chain, sampleTrack(track, t).q).tcp;
  }

  // Cell-frame matrices of every part at time t; null for a part not (yet) there.
  partMatrices(t) {
    return this.timeline ? this.#timelineParts(t) : this.#simpleParts(t);
  }

  #simpleParts(t) {
    const n = this.steps.length;
    const k = Math.min(n, Math.max(0, Math.floor(t)));
    const u = Math.min(1, Math.max(0, t - k));
    const base = this.states[Math.min(k, n)];
    const out = new Map();
    for (const [id, s] of base) out.set(id, s ? this.world(s.held ? lifted(s.pose, this.#liftOf(id, k)) : s.pose) : null);
    if (k >= n || u === 0) return out;
    const step = this.steps[k];
    const before = this.states[k];
    const after = this.states[k + 1];
    const grip = step.grip && step.grip.part;
    if (step.action === 'pick') {
      const src = before.get(grip) || after.get(grip);
      const dy = this.travelY - src.pose.position[1];
      for (const id of step.parts || []) {
        const s = after.get(id);
        out.set(id, this.world(lifted(s.pose, dy * smooth(u))));
      }
    } else if (step.action === 'place') {
      const held = before.get(grip);
      const target = step.poses[grip];
      if (!held || !target) return out;
      const g0 = ldrawPoseMatrix(lifted(held.pose, this.#liftOf(grip, k)));
      const g1 = ldrawPoseMatrix(lifted(target, this.travelY - target.position[1]));
      const g2 = ldrawPoseMatrix(target);
      const g = u < 0.7 ? blend(g0, g1, smooth(u / 0.7)) : blend(g1, g2, smooth((u - 0.7) / 0.3));
      const inv = g0.clone().invert();
      for (const id of step.parts || []) {
        const h = before.get(id);
        if (!h) continue;
        const rel = inv.clone().multiply(ldrawPoseMatrix(lifted(h.pose, this.#liftOf(grip, k))));
        out.set(id, this.toCell.clone().multiply(g.clone().multiply(rel)));
      }
    }
    return out;
  }

  // How far the set that holds `id` was lifted at its pick (before step k).
  #liftOf(id, k) {
    for (let j = k - 1; j >= 0; --j) {
      const s = this.steps[j];
      if (s.action === 'pick' && (s.parts || []).includes(id)) {
        const grip = s.grip.part;
        const src = this.states[j + 1].get(grip);
        return this.travelY - src.pose.position[1];
      }
    }
    return 0;
  }

  #timelineParts(t) {
    const out = new Map();
    const tcpCache = new Map();
    const tcp = (robot, time) => {
      const key = `${robot}@${time}`;
      if (!tcpCache.has(key)) tcpCache.set(key, this.tcpAt(robot, time));
      return tcpCache.get(key);
    };
    for (const [id, s0] of this.states[0]) {
      const list = this.events.get(id) || [];
      let last = -1;
      for (let e = 0; e < list.length; ++e) if (list[e].t <= t) last = e;
      if (last < 0) {
        out.set(id, s0 ? this.world(s0.pose) : null);
        continue;
      }
      const ev = list[last];
      const step = this.steps[ev.k];
      if (ev.action === 'place') {
        out.set(id, this.world(step.poses[id]));
        continue;
      }
      const robot = this.times[ev.k].robot;
      let offset;
      const rest = this.states[ev.k].get(id);
      const next = list[last + 1];
      if (rest) {
        offset = tcp(robot, ev.t).clone().invert().multiply(this.world(rest.pose));
      } else if (next && next.action === 'place') {
        offset = tcp(robot, next.t).clone().invert().multiply(this.world(this.steps[next.k].poses[id]));
      } else {
        offset = tcp(robot, ev.t).clone().invert().multiply(this.world(feederPose(this.view, step.feeder)));
      }
      out.set(id, tcp(robot, t).clone().multiply(offset));
    }
    return out;
  }
}
