import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Matrix4, Vector3 } from 'three';
import { plateMatrixOfPose } from '../../src/frames.js';
import { Playback } from '../../src/motion.js';
import { multiGraspView } from '../fixtures/multi_grasp_view.js';
import { syntheticTimeline } from '../fixtures/synthetic_timeline.js';
import { checkTimeline } from '../../src/timeline.js';

const load = (name) => JSON.parse(readFileSync(new URL(`../fixtures/${name}`, import.meta.url)));
const pos = (m) => new Vector3().setFromMatrixPosition(m);
function sameMatrix(a, b, tol = 1e-9) {
  return a.elements.every((v, k) => Math.abs(v - b.elements[k]) < tol);
}

test('without a timeline a step takes one second and ends in the plan pose', () => {
  const view = load('diamond-view.json');
  const pb = new Playback(view);
  assert.equal(pb.duration, view.plan.steps.length);
  const place = view.plan.steps[1];
  assert.equal(place.action, 'place');
  const id = place.parts[0];
  const atEnd = pb.partMatrices(2).get(id);
  assert.ok(sameMatrix(atEnd, plateMatrixOfPose(place.poses[id])));
  assert.equal(pb.completed(2), 2);
  assert.equal(pb.current(2), 1);
  assert.equal(pb.current(0), -1);
  assert.equal(pb.timeAfter(3), 3);
});

test('a picked brick rises straight up, then travels above everything, then comes down', () => {
  const view = load('diamond-view.json');
  const pb = new Playback(view);
  const id = view.plan.steps[0].parts[0];
  const start = pos(pb.partMatrices(0).get(id));
  const mid = pos(pb.partMatrices(0.5).get(id));
  const top = pos(pb.partMatrices(1).get(id));
  assert.ok(Math.abs(mid.x - start.x) < 1e-12 && Math.abs(mid.y - start.y) < 1e-12);
  assert.ok(start.z < mid.z && mid.z < top.z);
  // Travel height: above every brick of the scene and the goal.
  const highest = Math.max(...[...view.scene, ...view.goal].map((p) => pos(plateMatrixOfPose(p)).z));
  assert.ok(top.z > highest + 0.02);
  const across = pos(pb.partMatrices(1.5).get(id));
  assert.ok(Math.abs(across.z - top.z) < 1e-9, 'flies level');
  const down = pos(pb.partMatrices(1.9).get(id));
  assert.ok(down.z < top.z);
});

test('parts lifted together move rigidly', () => {
  const view = multiGraspView();
  const pb = new Playback(view);
  const rel = (t) => {
    const m = pb.partMatrices(t);
    return m.get('2').clone().invert().multiply(m.get('3'));
  };
  const r0 = rel(0);
  for (const t of [0.3, 1, 1.2, 1.5, 1.69, 1.8, 2]) assert.ok(sameMatrix(rel(t), r0, 1e-9), `at ${t}`);
  // and the 2x4 does turn on the way (a quarter turn in the plan).
  const half = pb.partMatrices(1.35).get('2');
  assert.ok(!sameMatrix(half, pb.partMatrices(1).get('2'), 1e-3));
});

test('with a timeline held parts ride with the TCP and land in the plan pose', () => {
  const view = load('diamond-view.json');
  const tl = checkTimeline(syntheticTimeline(view.plan));
  const pb = new Playback(view, tl);
  assert.equal(pb.duration, 2 * view.plan.steps.length);
  const [pick, place] = [view.plan.steps[0], view.plan.steps[1]];
  const id = pick.parts[0];
  const grip = tl.steps[0].grip;
  const release = tl.steps[1].grip;
  const before = pb.partMatrices(grip - 0.1).get(id);
  assert.ok(sameMatrix(before, pb.partMatrices(0).get(id)), 'rests until the grip');
  const offset = (t) => pb.tcpAt('robot1', t).clone().invert().multiply(pb.partMatrices(t).get(id));
  const o = offset(grip + 0.01);
  for (const t of [grip + 0.3, grip + 1.1, release - 0.01]) assert.ok(sameMatrix(offset(t), o, 1e-9), `at ${t}`);
  assert.ok(sameMatrix(pb.partMatrices(release + 0.01).get(id), plateMatrixOfPose(place.poses[id])));
  // The robots' forward kinematics at a sample time.
  const r = pb.robots(0.2)[0];
  assert.equal(r.joints.length, 6);
  assert.ok(r.opening > 0);
  assert.ok(new Matrix4().copy(r.tcp).determinant() > 0.99);
});

test('with a timeline a feeder part appears at its grip and lands in its plan pose', () => {
  const view = load('diamond-feeders-view.json');
  const tl = checkTimeline(syntheticTimeline(view.plan));
  const pb = new Playback(view, tl);
  const id = view.plan.steps[0].parts[0];
  assert.equal(pb.partMatrices(tl.steps[0].grip - 0.01).get(id), null);
  assert.ok(pb.partMatrices(tl.steps[0].grip + 0.01).get(id));
  const landed = pb.partMatrices(tl.steps[1].grip - 1e-6).get(id);
  assert.ok(sameMatrix(landed, plateMatrixOfPose(view.plan.steps[1].poses[id]), 1e-6), 'no jump at release');
});

test('a timeline without a step of the plan is refused', () => {
  const view = load('diamond-view.json');
  const tl = checkTimeline(syntheticTimeline(view.plan));
  tl.steps.pop();
  assert.throws(() => new Playback(view, tl), /no step for plan step 8/);
});

test('without a timeline the gripper is at the gripped part from the pick to the place', () => {
  const view = load('diamond-view.json');
  const pb = new Playback(view);
  const [pick, place] = view.plan.steps;
  assert.equal(pb.gripAt(0), null, 'nothing before the first step');
  const during = pb.gripAt(0.5);
  assert.equal(during.id, pick.grip.part);
  assert.equal(during.axis, pick.grip.axis);
  assert.ok(sameMatrix(during.matrix, pb.partMatrices(0.5).get(pick.grip.part)));
  assert.equal(pb.gripAt(1).id, pick.grip.part, 'still holding after the pick');
  assert.equal(pb.gripAt(1.5).id, place.grip.part);
  assert.equal(pb.gripAt(2), null, 'let go after the place');
  const shape = view.shapes[view.plan.parts.find((p) => p.id === pick.grip.part).part];
  assert.equal(during.half, 20 * (pick.grip.axis === 'x' ? shape.studs_x : shape.studs_z));
  assert.equal(new Playback(view, checkTimeline(syntheticTimeline(view.plan))).gripAt(0.5), null);
});
