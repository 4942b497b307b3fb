// Frames and units: LDraw poses (LDU, y down) to the plate frame (metres, z up),
// as docs/timeline-format.md defines it: an LDraw point (x, y, z) is the
// plate-frame point 0.0004 * (x, z, -y).
import { Matrix4 } from 'three';

export const METRES_PER_LDU = 0.0004;

// Plate frame <- LDraw frame: the axis swap with the unit change.
export function ldrawToPlate() {
  const s = METRES_PER_LDU;
  return new Matrix4().set(s, 0, 0, 0, 0, 0, s, 0, 0, -s, 0, 0, 0, 0, 0, 1);
}

// A 4x4 from 16 numbers written row by row (the timeline's frames).
export function matrixFromRows(rows) {
  if (!Array.isArray(rows) || rows.length !== 16) throw new Error('a frame needs 16 numbers');
  return new Matrix4().set(...rows);
}

// An LDraw pose {position: [x, y, z], matrix: [a..i]} as a 4x4 in the LDraw frame (LDU).
export function ldrawPoseMatrix(pose) {
  const [a, b, c, d, e, f, g, h, i] = pose.matrix;
  const [x, y, z] = pose.position;
  return new Matrix4().set(a, b, c, x, d, e, f, y, g, h, i, z, 0, 0, 0, 1);
}

// The pose of a part in the plate frame (metres, z up); its local geometry is in LDU, LDraw axes.
export function plateMatrixOfPose(pose) {
  return ldrawToPlate().multiply(ldrawPoseMatrix(pose));
}

// An LDraw point in the plate frame, [x, y, z] in metres.
export function ldrawPointToPlate([x, y, z]) {
  const s = METRES_PER_LDU;
  return [s * x, s * z, -s * y];
}
