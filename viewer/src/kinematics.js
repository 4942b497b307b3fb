// The robots' kinematic tree in URDF form (docs/timeline-format.md): each joint's
// frame is its parent's times the origin (translation, then fixed-axis roll-pitch-yaw),
// then a rotation by the joint value about the joint's axis.
import { Euler, Matrix4, Vector3 } from 'three';
import { matrixFromRows } from './frames.js';

// URDF rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll).
export function originMatrix(xyz, rpy) {
  const m = new Matrix4().makeRotationFromEuler(new Euler(rpy[0], rpy[1], rpy[2], 'ZYX'));
  m.setPosition(xyz[0], xyz[1], xyz[2]);
  return m;
}

// Precomputes the fixed parts of a robot's chain.
export function makeChain(robot) {
  return {
    name: robot.name,
    base: matrixFromRows(robot.base),
    joints: robot.joints.map((j) => ({
      name: j.name,
      origin: originMatrix(j.origin_xyz, j.origin_rpy || [0, 0, 0]),
      axis: new Vector3(...j.axis).normalize(),
    })),
    flange: matrixFromRows(robot.flange),
    tcp: matrixFromRows(robot.tcp),
  };
}

// Forward kinematics: the cell-frame matrices of the base, every joint, the flange and the TCP.
export function forward(chain, q) {
  if (q.length !== chain.joints.length) {
    throw new Error(`robot ${chain.name}: ${q.length} joint values for ${chain.joints.length} joints`);
  }
  const frames = [];
  let t = chain.base.clone();
  chain.joints.forEach((j, k) => {
    t = t.clone().multiply(j.origin).multiply(new Matrix4().makeRotationAxis(j.axis, q[k]));
    frames.push(t);
  });
  const flange = t.clone().multiply(chain.flange);
  const tcp = flange.clone().multiply(chain.tcp);
  return { base: chain.base.clone(), joints: frames, flange, tcp };
}
