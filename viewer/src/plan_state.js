// What the plan says about every part at every step boundary: state 0 is the
// scene, state k the situation after step k. Pure data, no drawing.
import { gridOf } from './grid.js';

// A part's resting pose: {position, matrix}; held parts keep the pose they had
// before the pick (or null for a part that came from a feeder).

function samePose(a, b) {
  for (let k = 0; k < 3; ++k) if (Math.abs(a.position[k] - b.position[k]) > 0.5) return false;
  for (let k = 0; k < 9; ++k) if (Math.abs(a.matrix[k] - b.matrix[k]) > 1e-6) return false;
  return true;
}

// Where a feeder presents its parts: beside the plate's +X edge, one slot per feeder, spaced in
// stud pitches of the model's grid.
export function feederPose(view, feederName) {
  const feeders = (view.plan.cell && view.plan.cell.feeders) || [];
  const k = Math.max(0, feeders.findIndex((f) => f.name === feederName));
  const plate = view.plate;
  const grid = gridOf(view);
  const shapeName = feeders[k] ? feeders[k].part : null;
  const levels = shapeName && view.shapes[shapeName] ? view.shapes[shapeName].height_levels : grid.brick / grid.level;
  return {
    position: [
      plate.position[0] + plate.nx * grid.half + 2.5 * grid.pitch,
      plate.position[1] - grid.level * levels,
      plate.position[2] - plate.nz * grid.half + 1.5 * grid.pitch + k * 3.5 * grid.pitch,
    ],
    matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  };
}

// The parts the page shows: every scene brick and every part the plan brings in.
export function partTable(view) {
  const parts = new Map();
  for (const s of view.scene) parts.set(s.id, { id: s.id, part: s.part, color: s.color, feeder: null });
  const feederOf = new Map();
  for (const step of view.plan.steps || []) {
    if (step.action === 'pick' && step.feeder) for (const id of step.parts || []) feederOf.set(id, step.feeder);
  }
  for (const p of view.plan.parts || []) {
    if (!parts.has(p.id)) parts.set(p.id, { id: p.id, part: p.part, color: p.color, feeder: feederOf.get(p.id) ?? null });
  }
  return parts;
}

// states[k]: Map id -> {pose, held, gripper} | null (absent: a feeder part not yet taken).
export function planStates(view) {
  const parts = partTable(view);
  const first = new Map();
  for (const id of parts.keys()) first.set(id, null);
  for (const s of view.scene) {
    first.set(s.id, { pose: { position: s.position, matrix: s.matrix }, held: false, gripper: null });
  }
  const states = [first];
  for (const step of view.plan.steps || []) {
    const prev = states[states.length - 1];
    const next = new Map(prev);
    const gripper = (step.manipulators || []).find((m) => m !== step.manipulators[0]) ?? null;
    if (step.action === 'pick') {
      for (const id of step.parts || []) {
        const before = prev.get(id);
        const pose = before ? before.pose : feederPose(view, step.feeder);
        next.set(id, { pose, held: true, gripper });
      }
    } else if (step.action === 'place') {
      for (const id of step.parts || []) {
        const pose = step.poses && step.poses[id];
        if (!pose) throw new Error(`step ${step.index}: no pose for part ${id}`);
        next.set(id, { pose: { position: pose.position, matrix: pose.matrix }, held: false, gripper: null });
      }
    }
    states.push(next);
  }
  return states;
}

// Which goal bricks (indices into view.goal) a state fills: a resting part of the
// same shape and colour in the goal pose.
export function filledGoals(view, state, parts) {
  const filled = new Set();
  view.goal.forEach((g, k) => {
    for (const [id, s] of state) {
      if (!s || s.held) continue;
      const p = parts.get(id);
      if (p && p.part === g.part && p.color === g.color && samePose(s.pose, g)) {
        filled.add(k);
        return;
      }
    }
  });
  return filled;
}

// Counts for the statistics panel.
export function planSummary(view) {
  const steps = view.plan.steps || [];
  const picks = steps.filter((s) => s.action === 'pick').length;
  const places = steps.filter((s) => s.action === 'place').length;
  const multi = steps.filter((s) => s.action === 'pick' && (s.parts || []).length > 1).length;
  const feeder = steps.filter((s) => s.action === 'pick' && s.feeder).length;
  return { steps: steps.length, picks, places, multi, feeder };
}
