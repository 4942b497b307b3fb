import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Vector3 } from 'three';
import { ldrawPointToPlate, plateMatrixOfPose } from '../../src/frames.js';
import { filledGoals, partTable, planStates, planSummary } from '../../src/plan_state.js';
import { multiGraspView } from '../fixtures/multi_grasp_view.js';

const load = (name) => JSON.parse(readFileSync(new URL(`../fixtures/${name}`, import.meta.url)));

test('an LDraw point maps to 0.0004 * (x, z, -y) in the plate frame', () => {
  const close = (a, b) => a.forEach((v, k) => assert.ok(Math.abs(v - b[k]) < 1e-12, `${a} vs ${b}`));
  close(ldrawPointToPlate([100, -48, 250]), [0.04, 0.1, 0.0192]);
  const pose = { position: [100, -48, 250], matrix: [0, 0, 1, 0, 1, 0, -1, 0, 0] };
  const m = plateMatrixOfPose(pose);
  const origin = new Vector3(0, 0, 0).applyMatrix4(m).toArray();
  close(origin, [0.04, 0.1, 0.0192]);
  // A point 10 LDU along the part's local X: turned onto LDraw -Z, i.e. plate -y.
  const p = new Vector3(10, 0, 0).applyMatrix4(m).toArray();
  close(p, [0.04, 0.1 - 0.004, 0.0192]);
  // LDraw "up" (-Y) is the plate's +z.
  const up = new Vector3(0, -10, 0).applyMatrix4(m).toArray();
  assert.ok(Math.abs(up[2] - (0.0192 + 0.004)) < 1e-12);
});

test('the states of a real plan: picks hold, places land in the plan pose, the goal ends filled', () => {
  const view = load('diamond-view.json');
  const parts = partTable(view);
  const states = planStates(view);
  assert.equal(states.length, view.plan.steps.length + 1);
  view.plan.steps.forEach((step, k) => {
    for (const id of step.parts) {
      const s = states[k + 1].get(id);
      if (step.action === 'pick') {
        assert.equal(s.held, true, `step ${step.index}`);
        assert.deepEqual(s.pose, states[k].get(id).pose);
      } else {
        assert.equal(s.held, false);
        assert.deepEqual(s.pose.position, step.poses[id].position);
      }
    }
  });
  assert.equal(filledGoals(view, states[0], parts).size, 0);
  assert.equal(filledGoals(view, states.at(-1), parts).size, view.goal.length);
  assert.deepEqual(planSummary(view), { steps: 8, picks: 4, places: 4, multi: 0, feeder: 0 });
});

test('feeder parts are absent until their pick', () => {
  const view = load('diamond-feeders-view.json');
  const states = planStates(view);
  const first = view.plan.steps[0];
  assert.ok(first.feeder);
  const id = first.parts[0];
  assert.equal(states[0].get(id), null);
  assert.equal(states[1].get(id).held, true);
  assert.equal(partTable(view).get(id).feeder, first.feeder);
  assert.equal(states.at(-1).get(id).held, false);
  assert.equal(filledGoals(view, states.at(-1), partTable(view)).size, view.goal.length);
});

test('a multi-grasp pick holds every part that comes up', () => {
  const view = multiGraspView();
  const states = planStates(view);
  assert.equal(states[1].get('2').held, true);
  assert.equal(states[1].get('3').held, true);
  assert.deepEqual(states[2].get('3').pose.position, [200, -96, -20]);
  // The 2x2 landed turned: a square part's turn does not matter for the goal, the position does.
  const view2 = multiGraspView();
  view2.goal[1].matrix = [0, 0, 1, 0, 1, 0, -1, 0, 0];
  assert.equal(filledGoals(view2, states[2], partTable(view2)).size, 2);
  assert.equal(planSummary(view).multi, 1);
});

test('a place without a pose for a part it holds is an error', () => {
  const view = multiGraspView();
  delete view.plan.steps[1].poses['3'];
  assert.throws(() => planStates(view), /step 2: no pose for part 3/);
});
