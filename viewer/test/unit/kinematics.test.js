import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Matrix4, Vector3 } from 'three';
import { forward, makeChain, originMatrix } from '../../src/kinematics.js';
import { KR6_FLANGE, KR6_R900_JOINTS } from '../fixtures/synthetic_timeline.js';

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const kr6 = makeChain({ name: 'r', base: I, joints: KR6_R900_JOINTS, flange: KR6_FLANGE, tcp: I });

function near(actual, expected, tol, what) {
  for (let k = 0; k < expected.length; ++k) {
    assert.ok(Math.abs(actual[k] - expected[k]) < tol, `${what}[${k}]: ${actual[k]} vs ${expected[k]}`);
  }
}
const position = (m) => new Vector3().setFromMatrixPosition(m).toArray();
const rows = (m) => {
  const e = m.elements; // column-major
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
};

// Test vectors of robot-cell.md §1.5 (KDL built from the same URDF).
test('KR 6 R900 sixx at q = 0: tool0 stretched forward', () => {
  near(position(forward(kr6, [0, 0, 0, 0, 0, 0]).flange), [0.98, 0, 0.435], 1e-9, 'p');
});

test('KR 6 R900 sixx at q = 0.2 on all axes', () => {
  const f = forward(kr6, [0.2, 0.2, 0.2, 0.2, 0.2, 0.2]).flange;
  near(position(f), [0.9182398, -0.1893582, 0.1334073], 1e-6, 'p');
  near(rows(f), [-0.5965793, 0.0003712, 0.8025541, -0.2724459, 0.9405218, -0.2029579, -0.754895, -0.3397331, -0.5609947], 1e-6, 'R');
});

test('KR 6 R900 sixx at (0, -90, 90, 0, 90, 0) degrees: tool pointing down', () => {
  const d = Math.PI / 180;
  const f = forward(kr6, [0, -90 * d, 90 * d, 0, 90 * d, 0]).flange;
  near(position(f), [0.445, 0, 0.81], 1e-9, 'p');
  near(new Vector3(0, 0, 1).transformDirection(f).toArray(), [0, 0, -1], 1e-9, 'tool z');
});

test('the base, the TCP and the joint origins compose in URDF order', () => {
  const base = new Matrix4().makeTranslation(1, 2, 3);
  const chain = makeChain({
    name: 'r',
    base: [1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1],
    joints: [{ origin_xyz: [0.5, 0, 0], origin_rpy: [0, 0, Math.PI / 2], axis: [0, 0, 1] }],
    flange: I,
    tcp: [1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
  });
  const fk = forward(chain, [Math.PI / 2]);
  // origin yaw 90 then joint 90 about z: the TCP's x offset points along -x.
  near(position(fk.tcp), [1.5 - 0.1, 2, 3], 1e-9, 'tcp');
  near(position(fk.base), position(base), 1e-12, 'base');
  assert.throws(() => forward(chain, [0, 0]), /2 joint values for 1 joints/);
});

test('rpy is fixed-axis roll, pitch, yaw (Rz * Ry * Rx)', () => {
  const m = originMatrix([0, 0, 0], [Math.PI / 2, 0, Math.PI / 2]);
  // Rx(90) takes y to z; Rz(90) keeps z.
  near(new Vector3(0, 1, 0).applyMatrix4(m).toArray(), [0, 0, 1], 1e-12, 'y');
  // x stays under Rx and goes to y under Rz.
  near(new Vector3(1, 0, 0).applyMatrix4(m).toArray(), [0, 1, 0], 1e-12, 'x');
});
