// What each gripper is, for drawing it: parallel jaws ("wsg50") or a top tool
// ("insert_twist", a narrow body whose tip engages a strip of studs along an
// edge of the part's top). A timeline names each robot's gripper and a top
// tool's size (docs/timeline-format.md, robots[].gripper.tool); a plan names
// each gripper's tool and band (its cell.manipulators) and each grip's strip
// ("press": {"edge": "low" | "high", "offset": studs from the part's low end}).
import { METRES_PER_LDU } from './frames.js';

export const JAWS = 'wsg50';
export const TOP_TOOL = 'insert_twist';

// The cell file's default top tool (src/fabplan/cell/cell_file.hpp TopToolSpec): 65 mm from flange to tip.
// A plan does not carry the tool's size, so without a timeline it is drawn this long, and
// band_studs pitches square (the default's 16 mm on the System grid).
const DEFAULT_TOP_TOOL_LENGTH_M = 0.065;

function fail(reason) {
  throw new Error(`timeline: ${reason}`);
}

const positive = (v) => typeof v === 'number' && v > 0;

// A timeline robot's gripper as the viewer draws it: { type, top: null | { bandStuds, length, body } }
// (metres; body is [along the strip, across, up] in the TCP frame, x along the grip axis). A gripper
// without a type is jaws.
export function timelineGripper(gripper, where) {
  const type = gripper && typeof gripper.type === 'string' ? gripper.type : JAWS;
  if (type !== TOP_TOOL) return { type, top: null };
  const tool = gripper.tool;
  if (!tool || typeof tool !== 'object') fail(`${where}.tool: an insert_twist gripper needs band_studs, length_m and body_m`);
  if (!Number.isInteger(tool.band_studs) || tool.band_studs < 1) fail(`${where}.tool.band_studs: needs a whole number of stud rows, at least 1`);
  if (!positive(tool.length_m)) fail(`${where}.tool.length_m: needs a length in metres above 0`);
  if (!Array.isArray(tool.body_m) || tool.body_m.length !== 3 || !tool.body_m.every(positive)) {
    fail(`${where}.tool.body_m: needs 3 sizes in metres above 0 (along, across, up)`);
  }
  return { type, top: { bandStuds: tool.band_studs, length: tool.length_m, body: [...tool.body_m] } };
}

// The plan's grippers by name: { type, bandStuds } from cell.manipulators.
export function planGrippers(plan) {
  const out = new Map();
  const manipulators = (plan.cell && plan.cell.manipulators) || [];
  for (const m of manipulators) {
    if (m.kind !== 'gripper') continue;
    out.set(m.name, { type: m.tool || JAWS, bandStuds: m.band_studs || 0 });
  }
  return out;
}

// The tool a plan step works with: the gripper it names, else the plan's first gripper, else jaws.
export function stepTool(grippers, step) {
  for (const name of step.manipulators || []) if (grippers.has(name)) return grippers.get(name);
  const first = grippers.values().next();
  return first.done ? { type: JAWS, bandStuds: 0 } : first.value;
}

// Where the top tool's tip sits from the part's top centre, in LDU, along the grip axis and
// across it: the centre of the strip of `bandStuds` studs `press` names on a part `studs` long
// along the axis and `across` wide (as src/fabplan/studgrid/tool_poses.cpp places the TCP); negative
// towards the low end and the low edge.
export function stripOffset(grid, studs, across, bandStuds, press) {
  const n = Math.min(bandStuds, studs);
  const offset = Math.min((press && press.offset) || 0, studs - n);
  const edge = press && press.edge === 'high' ? 1 : -1;
  return { along: (2 * offset + n - studs) * grid.half, across: edge * (across - 1) * grid.half };
}

// The top tool's body drawn without a timeline, in LDU (along the grip axis, across, up): over its
// strip, band_studs pitches along and one across (the cell file's default), the default length.
export function planTopToolBody(grid, bandStuds) {
  return [bandStuds * grid.pitch, grid.pitch, DEFAULT_TOP_TOOL_LENGTH_M / METRES_PER_LDU];
}
