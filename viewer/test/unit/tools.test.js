import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Vector3 } from 'three';
import { gridOf } from '../../src/grid.js';
import { Playback } from '../../src/motion.js';
import { checkTimeline } from '../../src/timeline.js';
import { JAWS, TOP_TOOL, planGrippers, planTopToolBody, stepTool, stripOffset, timelineGripper } from '../../src/tools.js';
import { syntheticTimeline } from '../fixtures/synthetic_timeline.js';

const load = (name) => JSON.parse(readFileSync(new URL(`../fixtures/${name}`, import.meta.url)));
// A 1x4 placed over a 2x2 at its high end: taken and pressed by the strip of its two studs over the 2x2.
const overhang = () => load('top-tool-overhang-view.json');
const topToolEntry = (tool) => ({ name: 'tool1', type: TOP_TOOL, max_width_mm: 110, tool });
const goodTool = { band_studs: 2, length_m: 0.065, body_m: [0.016, 0.016, 0.065] };

test('a timeline top tool is read with its band, length and body; other grippers are jaws', () => {
  assert.deepEqual(timelineGripper(topToolEntry(goodTool), 'robots[0].gripper'), {
    type: TOP_TOOL,
    top: { bandStuds: 2, length: 0.065, body: [0.016, 0.016, 0.065] },
  });
  assert.deepEqual(timelineGripper({ name: 'g', type: JAWS, max_width_mm: 110 }, 'g'), { type: JAWS, top: null });
  assert.deepEqual(timelineGripper(undefined, 'g'), { type: JAWS, top: null });
});

test('a timeline top tool without its size, or with a bad one, names the field', () => {
  const where = 'robots[0].gripper';
  assert.throws(() => timelineGripper(topToolEntry(undefined), where), /robots\[0\]\.gripper\.tool: an insert_twist gripper needs/);
  for (const band of [0, 1.5, '2']) {
    assert.throws(() => timelineGripper(topToolEntry({ ...goodTool, band_studs: band }), where), /\.tool\.band_studs/);
  }
  assert.throws(() => timelineGripper(topToolEntry({ ...goodTool, length_m: 0 }), where), /\.tool\.length_m/);
  assert.throws(() => timelineGripper(topToolEntry({ ...goodTool, body_m: [0.016, 0.016] }), where), /\.tool\.body_m/);
  assert.throws(() => timelineGripper(topToolEntry({ ...goodTool, body_m: [0.016, -1, 0.065] }), where), /\.tool\.body_m/);
});

test('checkTimeline hands each robot its gripper', () => {
  const view = overhang();
  const tl = syntheticTimeline(view.plan);
  assert.equal(checkTimeline(tl).robots[0].gripper.top, null);
  tl.robots[0].gripper = topToolEntry(goodTool);
  assert.deepEqual(checkTimeline(tl).robots[0].gripper.top.body, [0.016, 0.016, 0.065]);
  const pb = new Playback(view, checkTimeline(tl));
  assert.equal(pb.robots(1)[0].gripper.type, TOP_TOOL);
  delete tl.robots[0].gripper.tool;
  assert.throws(() => checkTimeline(tl), /timeline: robots\[0\]\.gripper\.tool/);
});

test("a plan step's tool is the gripper it names in the plan's manipulators", () => {
  const view = overhang();
  const grippers = planGrippers(view.plan);
  assert.deepEqual([...grippers.keys()], ['tool1']);
  assert.deepEqual(stepTool(grippers, view.plan.steps[0]), { type: TOP_TOOL, bandStuds: 2 });
  assert.deepEqual(stepTool(grippers, { manipulators: [] }), { type: TOP_TOOL, bandStuds: 2 }, 'else the first gripper');
  const duplo = load('diamond-view.json');
  assert.equal(stepTool(planGrippers(duplo.plan), duplo.plan.steps[0]).type, JAWS);
  assert.equal(stepTool(new Map(), {}).type, JAWS);
});

test('the strip lies on the edge and from the stud the press names, as many studs as the tool engages', () => {
  const grid = gridOf(overhang());
  assert.equal(grid.half, 10);
  assert.deepEqual(stripOffset(grid, 4, 2, 2, { edge: 'low', offset: 0 }), { along: -20, across: -10 });
  assert.deepEqual(stripOffset(grid, 4, 2, 2, { edge: 'high', offset: 2 }), { along: 20, across: 10 });
  assert.deepEqual(stripOffset(grid, 4, 2, 2, { edge: 'low', offset: 1 }), { along: 0, across: -10 });
  assert.deepEqual(stripOffset(grid, 4, 1, 3, { edge: 'high', offset: 1 }), { along: 10, across: 0 }, 'one stud across: its only edge');
  assert.equal(stripOffset(grid, 2, 2, 2, { edge: 'low', offset: 0 }).along, 0, 'a 2-long part: the strip is all of it');
  assert.equal(stripOffset(grid, 1, 1, 2, { edge: 'high', offset: 0 }).along, 0, 'a strip longer than the part');
  assert.deepEqual(planTopToolBody(grid, 2), [40, 20, 162.5]);
});

// The tip's cell-frame point (no timeline: the plate frame), in LDU of the scene's LDraw frame.
function tipLdu(grip) {
  const p = new Vector3().setFromMatrixPosition(grip.topTool.tip).divideScalar(0.0004);
  return [p.x, -p.z, p.y];
}

test('without a timeline the top tool stands on the band the step presses', () => {
  const view = overhang();
  const pb = new Playback(view);
  // Step 4 places the 1x4 (centre x 0, top at y -48) pressing studs 3-4: x from 0 to 40.
  const place = pb.gripAt(3.9999);
  assert.equal(place.tool.type, TOP_TOOL);
  assert.equal(place.id, 'white-1x4/1');
  const [x, y, z] = tipLdu(place);
  assert.ok(Math.abs(x - 20) < 0.05 && Math.abs(y + 48) < 0.05 && Math.abs(z + 10) < 0.05, `tip at ${[x, y, z]}`);
  assert.deepEqual(place.topTool.body, [40, 20, 162.5]);
  // Its tip frame: x along the grip axis, z down (LDraw +y is down: the plate frame's -z).
  const e = place.topTool.tip.elements;
  assert.ok(Math.abs(e[0] - 0.0004) < 1e-12 && Math.abs(e[10] + 0.0004) < 1e-12, 'x along scene x, z down');
  // Step 3 picks it by the same strip, at the feeder: the tip 20 LDU past its centre's x.
  const pick = pb.gripAt(2.5);
  const centre = new Vector3().setFromMatrixPosition(pick.matrix).divideScalar(0.0004);
  const tip = tipLdu(pick);
  assert.ok(Math.abs(tip[0] - (centre.x + 20)) < 1e-6 && Math.abs(tip[2] - centre.y) < 1e-6, `pick tip ${tip}`);
});

test('without a timeline the strip of a turned part runs along scene z', () => {
  // The same 1x4 placed a quarter turn round, its long side along z (-50..30): studs 3-4 are z -10..30.
  const view = overhang();
  const place = view.plan.steps[3];
  place.grip.axis = 'z';
  place.poses[place.grip.part].matrix = [0, 0, 1, 0, 1, 0, -1, 0, 0];
  const grip = new Playback(view).gripAt(3.9999);
  const [x, y, z] = tipLdu(grip);
  assert.ok(Math.abs(x) < 0.05 && Math.abs(y + 48) < 0.05 && Math.abs(z - 10) < 0.05, `tip at ${[x, y, z]}`);
  const e = grip.topTool.tip.elements;
  assert.ok(Math.abs(e[1] - 0.0004) < 1e-12, 'its x along the plate y (scene z)');
  place.grip.press = { edge: 'low', offset: 0 };
  assert.ok(Math.abs(tipLdu(new Playback(view).gripAt(3.9999))[2] + 30) < 0.05, 'studs 1-2 at z -50..-10');
});

test('without a timeline a jaw plan draws jaws, not the top tool', () => {
  const pb = new Playback(load('diamond-view.json'));
  const grip = pb.gripAt(0.5);
  assert.equal(grip.tool.type, JAWS);
  assert.equal(grip.topTool, undefined);
});
