// The model's grid: bricks, studs, the plate, feeder slots, the gripper and the travel height are
// drawn at the family's size (DUPLO: pitch 40 LDU, level 24; LEGO System: pitch 20, level 8).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Box3, Vector3 } from 'three';
import { gridOf } from '../../src/grid.js';
import { brickGeometry, plateGeometry } from '../../src/meshes.js';
import { Playback } from '../../src/motion.js';
import { feederPose } from '../../src/plan_state.js';

const load = (name) => JSON.parse(readFileSync(new URL(`../fixtures/${name}`, import.meta.url)));
const duplo = gridOf(load('diamond-view.json'));
const system = gridOf(load('system-steps-view.json'));
const near = (a, b, what, tol = 1e-9) => assert.ok(Math.abs(a - b) < tol, `${what}: ${a} vs ${b}`);

test('the grid comes from the view model and is checked', () => {
  assert.deepEqual([duplo.family, duplo.pitch, duplo.level, duplo.brick], ['duplo', 40, 24, 48]);
  assert.deepEqual([system.family, system.pitch, system.level, system.brick], ['system', 20, 8, 24]);
  assert.deepEqual([system.studRadius, system.studHeight, system.scale], [6, 4, 0.5]);
  assert.throws(() => gridOf({}), /grid\.pitch_ldu/);
  assert.throws(() => gridOf({ grid: { ...load('diamond-view.json').grid, level_ldu: 0 } }), /grid\.level_ldu/);
});

// The body's box, and the studs' tops: vertices above the body (LDraw y < 0).
function measured(geometry) {
  const body = new Box3();
  const studTops = [];
  const p = geometry.attributes.position;
  const v = new Vector3();
  for (let k = 0; k < p.count; ++k) {
    v.fromBufferAttribute(p, k);
    if (v.y < -1e-9) studTops.push(v.clone());
    else body.expandByPoint(v);
  }
  return { body: body.getSize(new Vector3()), studTops };
}

test('a 2x4 brick is 160 x 48 x 80 LDU in DUPLO and 80 x 24 x 40 in System, with studs of its family', () => {
  const shape = { studs_x: 4, studs_z: 2 };
  for (const [grid, levels, size, studTop, studRadius] of [
    [duplo, 2, [160, 48, 80], -11, 11.7],
    [system, 3, [80, 24, 40], -4, 6],
  ]) {
    const { body, studTops } = measured(brickGeometry({ ...shape, height_levels: levels }, grid).geometry);
    // A hair under the cells (so neighbours' edges show), a hair that scales with the pitch.
    near(body.x, size[0], `${grid.family} length`, grid.scale + 1e-9);
    near(body.y, size[1], `${grid.family} height`, grid.scale);
    near(body.z, size[2], `${grid.family} width`, grid.scale + 1e-9);
    assert.ok(studTops.length > 0);
    near(Math.min(...studTops.map((q) => q.y)), studTop, `${grid.family} stud height`);
    // Eight studs: every top vertex lies on a circle of the stud radius around a cell's centre.
    const centres = new Set();
    for (const q of studTops) {
      const i = Math.floor((q.x + 2 * grid.pitch) / grid.pitch);
      const j = Math.floor((q.z + grid.pitch) / grid.pitch);
      const cx = -2 * grid.pitch + (i + 0.5) * grid.pitch;
      const cz = -grid.pitch + (j + 0.5) * grid.pitch;
      assert.ok(Math.hypot(q.x - cx, q.z - cz) <= studRadius + 1e-4, `${grid.family} stud vertex ${q.x},${q.z}`);
      centres.add(`${i},${j}`);
    }
    assert.equal(centres.size, 8, `${grid.family}: a stud on each of the eight cells`);
  }
});

test('the base plate spans its studs at the pitch of its family', () => {
  const plate = load('system-steps-view.json').plate;
  const size = new Box3().setFromBufferAttribute(plateGeometry(plate, system).attributes.position).getSize(new Vector3());
  near(size.x, plate.nx * 20, 'plate x');
  near(size.z, plate.nz * 20, 'plate z');
});

test('on the System grid feeder slots, the grip and the travel height are in System sizes', () => {
  const view = load('system-steps-view.json');
  view.plan.cell.feeders = [{ name: 'f1', part: '3001.dat' }, { name: 'f2', part: '3022.dat' }];
  const [a, b] = ['f1', 'f2'].map((f) => feederPose(view, f));
  near(a.position[0], view.plate.position[0] + view.plate.nx * 10 + 50, 'beside the plate, 2.5 pitches out');
  near(b.position[2] - a.position[2], 70, 'slots 3.5 pitches apart');
  near(a.position[1], view.plate.position[1] - 24, 'a brick rests 3 levels of 8 up');
  near(b.position[1], view.plate.position[1] - 8, 'a plate one level');
  delete view.plan.cell.feeders;
  const pb = new Playback(view);
  const top = Math.min(...[...view.scene, ...view.goal].map((p) => p.position[1]));
  near(pb.travelY, top - 3 * 24, 'travels three System bricks above the highest part');
  // The first pick grips a brick: its half width along the jaws is half its studs times 10 LDU.
  const grip = pb.gripAt(0.5);
  const shape = view.shapes[pb.parts.get(grip.id).part];
  assert.ok([shape.studs_x * 10, shape.studs_z * 10].includes(grip.half), `half width ${grip.half}`);
  near(grip.height, shape.height_levels * 8, 'grip height');
});
