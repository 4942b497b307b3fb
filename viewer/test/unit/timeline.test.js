import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { checkTimeline, duration, sampleTrack, trackAt } from '../../src/timeline.js';
import { syntheticTimeline } from '../fixtures/synthetic_timeline.js';

const view = JSON.parse(readFileSync(new URL('../fixtures/diamond-view.json', import.meta.url)));

test('joint values are linear between samples and held outside them', () => {
  const track = { robot: 'r', t: [0, 1, 3], q: [[0, 10], [1, 20], [5, 0]], opening: [0.1, 0.05, 0.05] };
  assert.deepEqual(sampleTrack(track, 0.5).q, [0.5, 15]);
  assert.deepEqual(sampleTrack(track, 2).q, [3, 10]);
  assert.ok(Math.abs(sampleTrack(track, 0.5).opening - 0.075) < 1e-15);
  assert.deepEqual(sampleTrack(track, -1).q, [0, 10]);
  assert.deepEqual(sampleTrack(track, 99).q, [5, 0]);
  assert.deepEqual(sampleTrack(track, 1).q, [1, 20]);
});

test('sampling finds the right interval among many samples', () => {
  const t = Array.from({ length: 1001 }, (_, k) => k * 0.04);
  const track = { robot: 'r', t, q: t.map((x) => [x * x]) };
  for (const time of [0.01, 7.77, 20.02, 39.99]) {
    const k = Math.floor(time / 0.04);
    const u = (time - t[k]) / 0.04;
    const expected = t[k] ** 2 + u * (t[k + 1] ** 2 - t[k] ** 2);
    assert.ok(Math.abs(sampleTrack(track, time).q[0] - expected) < 1e-9, `at ${time}`);
  }
});

test('a robot with split tracks uses the one that has started', () => {
  const a = { robot: 'r', t: [0, 1], q: [[0], [1]] };
  const b = { robot: 'r', t: [5, 6], q: [[7], [8]] };
  const tl = { tracks: [b, a] };
  assert.equal(trackAt(tl, 'r', 0.5), a);
  assert.equal(trackAt(tl, 'r', 5.5), b);
  assert.equal(trackAt(tl, 'r', -1), a);
  assert.equal(trackAt(tl, 'other', 1), null);
});

test('the synthetic timeline of a real plan keeps the contract', () => {
  const raw = syntheticTimeline(view.plan);
  const tl = checkTimeline(raw);
  assert.equal(tl.steps.length, view.plan.steps.length);
  assert.equal(duration(tl), 2 * view.plan.steps.length);
  assert.equal(tl.tracks.length, 1);
  assert.ok(tl.tracks[0].t.length >= 20 * duration(tl));
  assert.deepEqual(tl.steps[0], { index: 1, robot: 'robot1', start: 0, grip: 1, end: 2 });
  assert.equal(tl.tracks[0].opening[0], 0.06);
  assert.equal(tl.cycleTime, 16);
});

test('samples of several robots become one track each; a step without grip_s grips at its middle', () => {
  const raw = syntheticTimeline(view.plan);
  raw.robots.push({ ...raw.robots[0], name: 'robot2' });
  raw.samples = raw.samples.flatMap((s) => [s, { ...s, robot: 'robot2', q: s.q.map((v) => v + 1) }]);
  delete raw.steps[2].grip_s;
  const tl = checkTimeline(raw);
  assert.deepEqual(tl.tracks.map((t) => t.robot), ['robot1', 'robot2']);
  assert.equal(tl.tracks[1].t.length, tl.tracks[0].t.length);
  assert.ok(Math.abs(sampleTrack(tl.tracks[1], 0.5).q[0] - sampleTrack(tl.tracks[0], 0.5).q[0] - 1) < 1e-12);
  assert.equal(tl.steps[2].grip, (raw.steps[2].start_s + raw.steps[2].end_s) / 2);
});

test('a broken timeline is named with its field', () => {
  const good = () => syntheticTimeline(view.plan);
  const cases = [
    [(tl) => (tl.schema = 'x'), /schema/],
    [(tl) => (tl.plate.frame = [1, 2]), /plate.frame/],
    [(tl) => (tl.robots = []), /robots/],
    [(tl) => tl.robots[0].chain[2].axis.pop(), /robots\[0\].chain\[2\].axis/],
    [(tl) => tl.robots[0].joints.pop(), /robots\[0\].joints/],
    [(tl) => (tl.samples[3].q = [1, 2]), /samples\[3\].q/],
    [(tl) => (tl.samples[2].t = -1), /samples\[2\].t/],
    [(tl) => (tl.samples[0].robot = 'nobody'), /unknown robot/],
    [(tl) => delete tl.steps[1].end_s, /steps\[1\].end_s/],
    [(tl) => (tl.steps[1].grip_s = tl.steps[1].end_s + 1), /steps\[1\]/],
  ];
  for (const [spoil, message] of cases) {
    const tl = good();
    spoil(tl);
    assert.throws(() => checkTimeline(tl), message);
  }
});
