import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { partTable } from '../../src/plan_state.js';
import { stepLabel } from '../../src/ui.js';
import { multiGraspView } from '../fixtures/multi_grasp_view.js';

test('step labels name the action, the colour, the shape and the part', () => {
  const view = JSON.parse(readFileSync(new URL('../fixtures/diamond-feeders-view.json', import.meta.url)));
  view.partTable = partTable(view);
  const first = view.plan.steps[0];
  const label = stepLabel(view, first);
  assert.match(label.text, new RegExp(`^1  pick  \\w+ 2x2 brick \\[${first.grip.part.replace('/', '\\/')}\\] from ${first.feeder}$`));
  assert.match(label.rgb, /^#[0-9A-F]{6}$/);
  const multi = multiGraspView();
  multi.partTable = partTable(multi);
  assert.equal(stepLabel(multi, multi.plan.steps[0]).text, '1  pick  red 2x4 brick [2] with 1 more');
  multi.plan.steps[1].target = 'intermediate';
  assert.equal(stepLabel(multi, multi.plan.steps[1]).text, '2  place  red 2x4 brick [2] with 1 more (set aside)');
});
