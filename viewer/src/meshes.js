// DUPLO-looking meshes: bodies with studs on top, in the part's LDraw frame
// (LDU, y down, origin at the top centre of the body), and simple robot shapes.
import {
  BoxGeometry,
  Color,
  CylinderGeometry,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Quaternion,
  Vector3,
} from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

export const STUD_RADIUS = 11.7; // LDU (about 4.7 mm)
export const STUD_HEIGHT = 11; // LDU (about 4.4 mm)
const PLATE_THICKNESS = 10; // LDU below the plate's top face

function studs(sx, sz, skip = () => false) {
  const parts = [];
  for (let i = 0; i < sx; ++i) {
    for (let j = 0; j < sz; ++j) {
      if (skip(i, j)) continue;
      const c = new CylinderGeometry(STUD_RADIUS, STUD_RADIUS, STUD_HEIGHT, 16);
      c.translate(-20 * sx + 20 + 40 * i, -STUD_HEIGHT / 2, -20 * sz + 20 + 40 * j);
      parts.push(c);
    }
  }
  return parts;
}

function clean(g) {
  // Merging needs the same attributes everywhere.
  const out = g.index ? g.toNonIndexed() : g;
  for (const name of Object.keys(out.attributes)) if (name !== 'position' && name !== 'normal') out.deleteAttribute(name);
  return out;
}

const cache = new Map();
// Body plus studs of a brick of sx x sz studs and h levels, as one geometry; also its edges.
export function brickGeometry(shape) {
  const key = `${shape.studs_x}x${shape.studs_z}x${shape.height_levels}`;
  if (cache.has(key)) return cache.get(key);
  const sx = shape.studs_x;
  const sz = shape.studs_z;
  const h = 24 * shape.height_levels;
  const body = new BoxGeometry(40 * sx - 1, h - 0.5, 40 * sz - 1);
  body.translate(0, h / 2, 0);
  const geometry = mergeGeometries([body, ...studs(sx, sz)].map(clean));
  const edges = new EdgesGeometry(body);
  const entry = { geometry, edges, body };
  cache.set(key, entry);
  return entry;
}

export function plateGeometry(plate) {
  const body = new BoxGeometry(40 * plate.nx, PLATE_THICKNESS, 40 * plate.nz);
  body.translate(0, PLATE_THICKNESS / 2, 0);
  const corner = (i, j) => plate.studless_corners && (i === 0 || i === plate.nx - 1) && (j === 0 || j === plate.nz - 1);
  return mergeGeometries([body, ...studs(plate.nx, plate.nz, corner)].map(clean));
}

const materials = new Map();
export function brickMaterial(rgb) {
  if (!materials.has(rgb)) materials.set(rgb, new MeshLambertMaterial({ color: new Color(rgb) }));
  return materials.get(rgb);
}
const edgeMaterial = new LineBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.35 });

// A brick: a group whose matrix the caller sets (matrixAutoUpdate off).
export function brickMesh(shape, rgb, id) {
  const { geometry, edges } = brickGeometry(shape);
  const group = new Group();
  const mesh = new Mesh(geometry, brickMaterial(rgb));
  mesh.userData.partId = id;
  group.add(mesh);
  group.add(new LineSegments(edges, edgeMaterial));
  group.matrixAutoUpdate = false;
  group.userData.partId = id;
  return group;
}

export function ghostMesh(shape, rgb) {
  const { body } = brickGeometry(shape);
  const mesh = new Mesh(body, new MeshBasicMaterial({ color: new Color(rgb), transparent: true, opacity: 0.22, depthWrite: false }));
  const group = new Group();
  group.add(mesh);
  group.add(new LineSegments(brickGeometry(shape).edges, new LineBasicMaterial({ color: new Color(rgb), transparent: true, opacity: 0.6 })));
  group.matrixAutoUpdate = false;
  return group;
}

// A link drawn as a box from one joint origin to the next (metres, cell frame).
const robotMaterial = new MeshLambertMaterial({ color: 0xf07800 });
const jointMaterial = new MeshLambertMaterial({ color: 0x333333 });
const fingerMaterial = new MeshLambertMaterial({ color: 0x8a8f99 });

export function linkMesh() {
  const m = new Mesh(new BoxGeometry(1, 1, 1), robotMaterial);
  m.matrixAutoUpdate = false;
  return m;
}
export function jointMesh() {
  const m = new Mesh(new CylinderGeometry(0.045, 0.045, 0.09, 20), jointMaterial);
  m.matrixAutoUpdate = false;
  return m;
}
export function fingerMesh() {
  const m = new Mesh(new BoxGeometry(0.012, 0.02, 0.05), fingerMaterial);
  m.matrixAutoUpdate = false;
  return m;
}

// Sets a unit box's matrix so it spans from a to b with the given thickness.
export function spanBox(mesh, a, b, thickness) {
  const d = new Vector3().subVectors(b, a);
  const len = Math.max(d.length(), 1e-4);
  const mid = new Vector3().addVectors(a, b).multiplyScalar(0.5);
  const up = new Vector3(0, 1, 0);
  const dir = d.clone().normalize();
  const quat = new Quaternion().setFromUnitVectors(up, dir);
  mesh.matrix.compose(mid, quat, new Vector3(thickness, len, thickness));
}

// A parallel gripper in LDU (LDraw axes, y down), origin at the gripped part's
// top centre: two jaws beside the part, a bridge above it and a wrist.
export function gripperMesh() {
  const group = new Group();
  const grey = new MeshLambertMaterial({ color: 0x8a8f99 });
  const dark = new MeshLambertMaterial({ color: 0x454b55 });
  for (let k = 0; k < 2; ++k) group.add(new Mesh(new BoxGeometry(1, 1, 1), grey));
  group.add(new Mesh(new BoxGeometry(1, 1, 1), dark));
  const wrist = new Mesh(new CylinderGeometry(18, 18, 160, 20), dark);
  group.add(wrist);
  group.matrixAutoUpdate = false;
  return group;
}

// Lays the jaws out for a grip: along LDraw x or z, just outside the part's faces.
export function setGripper(group, grip) {
  const [jawA, jawB, bridge, wrist] = group.children;
  const t = 8;
  const span = grip.half + t;
  const depth = 36;
  const jawHeight = grip.height * 0.8 + 30;
  for (const [jaw, sign] of [[jawA, 1], [jawB, -1]]) {
    if (grip.axis === 'x') {
      jaw.scale.set(t, jawHeight, depth);
      jaw.position.set(sign * (span - t / 2 + t), jawHeight / 2 - 30, 0);
    } else {
      jaw.scale.set(depth, jawHeight, t);
      jaw.position.set(0, jawHeight / 2 - 30, sign * (span - t / 2 + t));
    }
  }
  const width = 2 * (span + t);
  if (grip.axis === 'x') bridge.scale.set(width, 16, depth);
  else bridge.scale.set(depth, 16, width);
  bridge.position.set(0, -38, 0);
  wrist.position.set(0, -46 - 80, 0);
}
