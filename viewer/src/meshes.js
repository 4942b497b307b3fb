// Brick meshes on the model's grid (grid.js): bodies with studs on top, in the
// part's LDraw frame (LDU, y down, origin at the top centre of the body), and
// simple robot shapes.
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

// The plate's slab below its top face, a quarter pitch (DUPLO 10 LDU): drawn, not measured.
const plateThickness = (grid) => grid.pitch / 4;

// Studs of the grid's size, one per cell of a footprint of sx x sz cells centred on the origin.
function studs(grid, sx, sz, skip = () => false) {
  const parts = [];
  const { half, pitch, studRadius: r, studHeight: h } = grid;
  for (let i = 0; i < sx; ++i) {
    for (let j = 0; j < sz; ++j) {
      if (skip(i, j)) continue;
      const c = new CylinderGeometry(r, r, h, 16);
      c.translate(-half * sx + half + pitch * i, -h / 2, -half * sz + half + pitch * j);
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
// Body plus studs of a brick of sx x sz studs and h levels on the grid, as one geometry; also its
// edges. The body is a hair smaller than its cells, so that neighbours' edges show.
export function brickGeometry(shape, grid) {
  const key = `${shape.studs_x}x${shape.studs_z}x${shape.height_levels}@${grid.pitch}/${grid.level}`;
  if (cache.has(key)) return cache.get(key);
  const sx = shape.studs_x;
  const sz = shape.studs_z;
  const h = grid.level * shape.height_levels;
  const gap = grid.scale;
  const body = new BoxGeometry(grid.pitch * sx - gap, h - gap / 2, grid.pitch * sz - gap);
  body.translate(0, h / 2, 0);
  const geometry = mergeGeometries([body, ...studs(grid, sx, sz)].map(clean));
  const edges = new EdgesGeometry(body);
  const entry = { geometry, edges, body };
  cache.set(key, entry);
  return entry;
}

export function plateGeometry(plate, grid) {
  const thickness = plateThickness(grid);
  const body = new BoxGeometry(grid.pitch * plate.nx, thickness, grid.pitch * plate.nz);
  body.translate(0, thickness / 2, 0);
  const corner = (i, j) => plate.studless_corners && (i === 0 || i === plate.nx - 1) && (j === 0 || j === plate.nz - 1);
  return mergeGeometries([body, ...studs(grid, plate.nx, plate.nz, corner)].map(clean));
}

const materials = new Map();
export function brickMaterial(rgb) {
  if (!materials.has(rgb)) materials.set(rgb, new MeshLambertMaterial({ color: new Color(rgb) }));
  return materials.get(rgb);
}
const edgeMaterial = new LineBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.35 });

// A brick: a group whose matrix the caller sets (matrixAutoUpdate off).
export function brickMesh(shape, grid, rgb, id) {
  const { geometry, edges } = brickGeometry(shape, grid);
  const group = new Group();
  const mesh = new Mesh(geometry, brickMaterial(rgb));
  mesh.userData.partId = id;
  group.add(mesh);
  group.add(new LineSegments(edges, edgeMaterial));
  group.matrixAutoUpdate = false;
  group.userData.partId = id;
  return group;
}

export function ghostMesh(shape, grid, rgb) {
  const { body, edges } = brickGeometry(shape, grid);
  const mesh = new Mesh(body, new MeshBasicMaterial({ color: new Color(rgb), transparent: true, opacity: 0.22, depthWrite: false }));
  const group = new Group();
  group.add(mesh);
  group.add(new LineSegments(edges, new LineBasicMaterial({ color: new Color(rgb), transparent: true, opacity: 0.6 })));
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
// A joint: a cylinder along its local z (the caller turns z onto the joint's axis).
export function jointMesh() {
  const g = new CylinderGeometry(0.045, 0.045, 0.09, 20);
  g.rotateX(Math.PI / 2);
  const m = new Mesh(g, jointMaterial);
  m.matrixAutoUpdate = false;
  return m;
}
// The wrist's last joint: a slimmer cylinder behind the flange (its local z out of the flange),
// ending at the flange, so that what is mounted there shows.
export function wristMesh() {
  const g = new CylinderGeometry(0.032, 0.032, 0.06, 20);
  g.rotateX(Math.PI / 2);
  g.translate(0, 0, -0.03);
  const m = new Mesh(g, jointMaterial);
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

// The top tool (insert_twist): a narrow body standing on its tip, in the frame of its tip (the
// TCP: x along the grip axis, z down into the part), with its engaging end darker. Its parts are
// unit boxes that setTopTool sizes, in the units of the matrix the caller gives the group.
export function topToolMesh() {
  const group = new Group();
  const body = new Mesh(new BoxGeometry(1, 1, 1), new MeshLambertMaterial({ color: 0xb4bac4 }));
  const tip = new Mesh(new BoxGeometry(1, 1, 1), new MeshLambertMaterial({ color: 0x30353d }));
  for (const m of [body, tip]) {
    m.userData.tool = true;
    group.add(m);
  }
  group.add(new LineSegments(new EdgesGeometry(new BoxGeometry(1, 1, 1)), edgeMaterial));
  group.matrixAutoUpdate = false;
  return group;
}

// The tip's share of the tool's height drawn dark: the end that meets the studs.
const TIP_SHARE = 0.15;

// Sizes the top tool: body [along the grip axis (x), across, up] from the tip (z = 0) up to z = -up.
export function setTopTool(group, [along, across, up]) {
  const [body, tip, edges] = group.children;
  const tipHeight = TIP_SHARE * up;
  body.scale.set(along, across, up - tipHeight);
  body.position.set(0, 0, -tipHeight - (up - tipHeight) / 2);
  tip.scale.set(along, across, tipHeight);
  tip.position.set(0, 0, -tipHeight / 2);
  edges.scale.set(along, across, up);
  edges.position.set(0, 0, -up / 2);
}

// A parallel gripper in LDU (LDraw axes, y down), origin at the gripped part's
// top centre: two jaws beside the part, a bridge above it and a wrist; sized for
// DUPLO and scaled with the grid's pitch (setGripper).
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

// Lays the jaws out for a grip: along LDraw x or z, just outside the part's faces
// (grip.half and grip.height in LDU), at the grid's scale.
export function setGripper(group, grip, grid) {
  const [jawA, jawB, bridge, wrist] = group.children;
  const s = grid.scale;
  const t = 8 * s;
  const span = grip.half + t;
  const depth = 36 * s;
  const above = 30 * s; // how far the jaws reach above the part's top
  const jawHeight = grip.height * 0.8 + above;
  for (const [jaw, sign] of [[jawA, 1], [jawB, -1]]) {
    if (grip.axis === 'x') {
      jaw.scale.set(t, jawHeight, depth);
      jaw.position.set(sign * (span - t / 2 + t), jawHeight / 2 - above, 0);
    } else {
      jaw.scale.set(depth, jawHeight, t);
      jaw.position.set(0, jawHeight / 2 - above, sign * (span - t / 2 + t));
    }
  }
  const width = 2 * (span + t);
  if (grip.axis === 'x') bridge.scale.set(width, 16 * s, depth);
  else bridge.scale.set(depth, 16 * s, width);
  bridge.position.set(0, -38 * s, 0);
  wrist.scale.set(s, s, s);
  wrist.position.set(0, (-46 - 80) * s, 0);
}
