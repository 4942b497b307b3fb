// The viewer page: reads the data the fabplan program put in the page, builds
// the scene and runs the playback. window.fabplanViewer is the test hook.
import {
  AmbientLight,
  Box3,
  Color,
  DirectionalLight,
  Matrix4,
  HemisphereLight,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Quaternion,
  Raycaster,
  Scene,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { METRES_PER_LDU, ldrawPoseMatrix } from './frames.js';
import { gridOf } from './grid.js';
import {
  brickMesh,
  fingerMesh,
  ghostMesh,
  gripperMesh,
  jointMesh,
  linkMesh,
  plateGeometry,
  setGripper,
  setTopTool,
  spanBox,
  topToolMesh,
  wristMesh,
} from './meshes.js';
import { Playback } from './motion.js';
import { filledGoals } from './plan_state.js';
import { checkTimeline } from './timeline.js';
import { TOP_TOOL } from './tools.js';
import { buildPage } from './ui.js';

const errors = [];
window.addEventListener('error', (e) => errors.push(String(e.message || e)));
window.addEventListener('unhandledrejection', (e) => errors.push(String(e.reason)));

function boot() {
  const view = JSON.parse(document.getElementById('fabplan-data').textContent);
  const grid = gridOf(view);
  const timeline = view.timeline ? checkTimeline(view.timeline) : null;
  const playback = new Playback(view, timeline);
  view.partTable = playback.parts;
  const filled = playback.states.map((s) => filledGoals(view, s, playback.parts));

  let t = 0;
  let playing = false;
  let speed = 1;
  const handlers = {
    duration: playback.duration,
    goToStep: (k) => setTime(playback.timeAfter(Math.max(0, Math.min(k, playback.steps.length)))),
    stepForward: () => handlers.goToStep(playback.completed(t) + 1),
    stepBack: () => {
      const done = playback.completed(t);
      handlers.goToStep(t > playback.timeAfter(done) + 1e-9 ? done : done - 1);
    },
    togglePlay: () => {
      if (!playing && t >= playback.duration) t = 0;
      playing = !playing;
    },
    setTime: (v) => setTime(v),
    setSpeed: (v) => {
      speed = v;
    },
  };
  const page = buildPage(view, timeline, handlers);

  const renderer = new WebGLRenderer({ canvas: page.canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new Scene();
  scene.background = new Color('#e8ecf1');
  scene.add(new HemisphereLight(0xffffff, 0x8a8f99, 1.3));
  scene.add(new AmbientLight(0xffffff, 0.35));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(0.4, -0.6, 1.0);
  scene.add(sun);

  // The plate: each base plate in its own pose when the scene has several (view.plate.pieces).
  const plateRgb = (view.colours[view.plate.color] || { rgb: '#237841' }).rgb;
  const plateMaterial = new MeshLambertMaterial({ color: new Color(plateRgb) });
  const plates = (view.plate.pieces || [view.plate]).map((piece) => {
    const mesh = new Mesh(plateGeometry(piece, grid), plateMaterial);
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(playback.toCell.clone().multiply(ldrawPoseMatrix(piece)));
    mesh.matrixWorldNeedsUpdate = true;
    scene.add(mesh);
    mesh.updateMatrixWorld(true);
    return mesh;
  });

  // Bricks, one group per part; ghosts of the goal.
  const bricks = new Map();
  const pickable = [...plates];
  for (const [id, p] of playback.parts) {
    const shape = view.shapes[p.part];
    if (!shape) throw new Error(`part ${id}: unknown shape ${p.part}`);
    const g = brickMesh(shape, grid, (view.colours[p.color] || { rgb: '#808080' }).rgb, id);
    scene.add(g);
    bricks.set(id, g);
    pickable.push(g.children[0]);
  }
  const ghosts = view.goal.map((goal) => {
    const g = ghostMesh(view.shapes[goal.part], grid, (view.colours[goal.color] || { rgb: '#808080' }).rgb);
    g.matrix.copy(playback.toCell.clone().multiply(ldrawPoseMatrix(goal)));
    g.renderOrder = 1;
    g.matrixWorldNeedsUpdate = true;
    g.children[0].userData.ghost = true;
    pickable.push(g.children[0]);
    scene.add(g);
    return g;
  });

  // Robots: a box per link, a cylinder per joint, and their gripper: two fingers, or the top tool
  // at its size (metres, in the TCP frame) with no jaws.
  const robotParts = playback.chains.map((chain, k) => {
    const links = chain.joints.map(() => linkMesh());
    links.push(linkMesh());
    const joints = chain.joints.map((_, i) => (i === chain.joints.length - 1 ? wristMesh() : jointMesh()));
    // Each joint's cylinder turned from its z onto the joint's axis.
    const zToAxis = chain.joints.map((j) => new Matrix4().makeRotationFromQuaternion(new Quaternion().setFromUnitVectors(new Vector3(0, 0, 1), j.axis)));
    const top = playback.grippers[k].top;
    const fingers = top ? [] : [fingerMesh(), fingerMesh()];
    const tool = top ? topToolMesh() : null;
    if (tool) setTopTool(tool, top.body);
    for (const m of [...links, ...joints, ...fingers, ...(tool ? [tool] : [])]) {
      scene.add(m);
      pickable.push(...(m === tool ? tool.children.slice(0, 2) : [m]));
    }
    return { links, joints, zToAxis, fingers, tool };
  });

  // Without a timeline, the step's gripper appears at the gripped part: two jaws and a wrist, or
  // the top tool on the strip of studs it engages.
  const gripper = gripperMesh();
  gripper.visible = false;
  scene.add(gripper);
  pickable.push(...gripper.children);
  const planTool = topToolMesh();
  planTool.visible = false;
  scene.add(planTool);
  pickable.push(...planTool.children.slice(0, 2));

  // Camera framing the plate (and the robots' bases).
  // With robots, look from the side so that they stand beside the plate, not in front of it.
  const box = new Box3();
  for (const mesh of plates) box.expandByObject(mesh);
  const plateCentre = box.getCenter(new Vector3());
  let direction = new Vector3(0.42, -0.85, 0.95);
  let distance = 0.92;
  const robotsAtStart = playback.robots(0);
  if (robotsAtStart.length) {
    const away = new Vector3();
    for (const r of robotsAtStart) {
      box.expandByPoint(new Vector3().setFromMatrixPosition(r.base));
      for (const m of [...r.joints, r.flange]) box.expandByPoint(new Vector3().setFromMatrixPosition(m));
      away.add(new Vector3().setFromMatrixPosition(r.base).sub(plateCentre));
    }
    away.z = 0;
    distance = 1.0;
    if (away.lengthSq() > 1e-9) {
      away.normalize();
      direction = new Vector3(away.y, -away.x, 0).multiplyScalar(0.9).addScaledVector(away, -0.45);
      direction.z = 0.95;
    }
  }
  const centre = box.getCenter(new Vector3());
  const size = box.getSize(new Vector3()).length();
  const camera = new PerspectiveCamera(38, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  camera.position.copy(centre).add(direction.normalize().multiplyScalar(size * 1.6 * distance));
  const controls = new OrbitControls(camera, page.canvas);
  controls.target.copy(centre);
  controls.update();
  let dirty = true;
  controls.addEventListener('change', () => {
    dirty = true;
  });

  function resize() {
    const w = page.stage.clientWidth;
    const h = page.stage.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    dirty = true;
  }
  window.addEventListener('resize', resize);
  resize();

  const fingerOffset = new Matrix4();
  function pose(time) {
    const mats = playback.partMatrices(time);
    for (const [id, g] of bricks) {
      const m = mats.get(id);
      g.visible = !!m;
      if (m) {
        g.matrix.copy(m);
        g.matrixWorldNeedsUpdate = true;
      }
    }
    const grip = playback.gripAt(time);
    gripper.visible = !!grip && !grip.topTool;
    planTool.visible = !!grip && !!grip.topTool;
    if (planTool.visible) {
      planTool.matrix.copy(grip.topTool.tip);
      setTopTool(planTool, grip.topTool.body);
      planTool.matrixWorldNeedsUpdate = true;
    } else if (grip) {
      // The part's matrix without its turn (the jaws close along a scene axis), then the jaws' layout.
      const at = new Vector3().setFromMatrixPosition(grip.matrix);
      gripper.matrix.copy(playback.toCell).setPosition(at);
      setGripper(gripper, grip, grid);
      gripper.matrixWorldNeedsUpdate = true;
    }
    const done = filled[playback.completed(time)];
    ghosts.forEach((g, k) => {
      g.visible = !done.has(k);
    });
    playback.robots(time).forEach((r, k) => {
      const parts = robotParts[k];
      const points = [r.base, ...r.joints, r.flange].map((m) => new Vector3().setFromMatrixPosition(m));
      parts.links.forEach((link, i) => {
        spanBox(link, points[i], points[i + 1], i === 0 ? 0.12 : 0.07);
        link.matrixWorldNeedsUpdate = true;
      });
      parts.joints.forEach((j, i) => {
        if (i === parts.joints.length - 1) j.matrix.copy(r.flange);
        else j.matrix.copy(r.joints[i]).multiply(parts.zToAxis[i]);
        j.matrixWorldNeedsUpdate = true;
      });
      if (parts.tool) {
        parts.tool.matrix.copy(r.tcp);
        parts.tool.matrixWorldNeedsUpdate = true;
      }
      const half = (r.opening ?? 0.05) / 2 + 0.006;
      parts.fingers.forEach((f, i) => {
        // The jaws close along the TCP's x axis (docs/timeline-format.md, src/fabplan/exec/collision_boxes.cpp).
        fingerOffset.makeTranslation(i === 0 ? half : -half, 0, 0);
        f.matrix.copy(r.tcp).multiply(fingerOffset);
        f.matrixWorldNeedsUpdate = true;
      });
    });
  }

  function setTime(v) {
    t = Math.max(0, Math.min(playback.duration, v));
    draw();
  }
  function draw() {
    dirty = false;
    pose(t);
    const current = playback.current(t);
    page.update(t, playback.duration, current, playback.completed(t), playing);
    renderer.render(scene, camera);
  }

  let last = performance.now();
  let wasPlaying = false;
  function frame(now) {
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (playing) {
      t += dt * speed;
      if (t >= playback.duration) {
        t = playback.duration;
        playing = false;
      }
      dirty = true;
    }
    controls.update();
    if (dirty || wasPlaying !== playing) draw();
    wasPlaying = playing;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
  draw();

  const raycaster = new Raycaster();
  // The first thing the camera sees along a ray: three.js also hits hidden objects, so skip them.
  const shown = (o) => {
    for (let x = o; x; x = x.parent) if (!x.visible) return false;
    return true;
  };
  const firstHit = () => raycaster.intersectObjects(pickable, false).find((h) => shown(h.object));

  // A drawn tool as the test hook reports it: where its tip is (cell frame, metres), which way its
  // x axis points, and its body's drawn size in metres (across, along, up).
  const toolReport = (group) => {
    group.updateMatrixWorld(true);
    const envelope = group.children[2];
    const position = new Vector3();
    const scale = new Vector3();
    envelope.matrixWorld.decompose(position, new Quaternion(), scale);
    const tip = new Vector3().setFromMatrixPosition(group.matrixWorld);
    const axis = new Vector3().setFromMatrixColumn(group.matrixWorld, 0).normalize();
    return { visible: shown(group), tip: tip.toArray(), axis: axis.toArray(), body_m: scale.toArray() };
  };
  // Every gripper drawn at the current time: each robot's (with a timeline), else the plan's.
  const drawnTools = () => {
    draw();
    if (!timeline) {
      if (planTool.visible) return [{ robot: null, type: TOP_TOOL, fingers: 0, ...toolReport(planTool) }];
      return [{ robot: null, type: 'wsg50', visible: gripper.visible, fingers: gripper.visible ? 2 : 0 }];
    }
    const robots = playback.robots(t);
    return robotParts.map((p, k) => {
      const base = { robot: playback.chains[k].name, type: playback.grippers[k].type, fingers: p.fingers.filter(shown).length };
      if (p.tool) return { ...base, ...toolReport(p.tool) };
      return { ...base, visible: base.fingers > 0, tip: new Vector3().setFromMatrixPosition(robots[k].tcp).toArray() };
    });
  };
  const toolGroups = () => (timeline ? robotParts.map((p) => p.tool) : [planTool]);
  window.fabplanViewer = {
    state: () => ({
      bricks: bricks.size,
      visibleBricks: [...bricks.values()].filter((g) => g.visible).length,
      ghosts: ghosts.filter((g) => g.visible).length,
      steps: playback.steps.length,
      currentStep: playback.current(t) + 1,
      completed: playback.completed(t),
      time: t,
      duration: playback.duration,
      robots: playback.chains.length,
      timeline: !!timeline,
      errors: errors.slice(),
    }),
    goToStep: (k) => {
      playing = false;
      handlers.goToStep(k);
      return window.fabplanViewer.state();
    },
    stepForward: () => {
      playing = false;
      handlers.stepForward();
      return window.fabplanViewer.state();
    },
    stepBack: () => {
      playing = false;
      handlers.stepBack();
      return window.fabplanViewer.state();
    },
    setTime: (v) => {
      playing = false;
      setTime(v);
      return window.fabplanViewer.state();
    },
    play: () => {
      playing = true;
    },
    // Where the centre of a part's top face is on the page (CSS pixels) and whether
    // it is the first thing the camera sees there.
    probe: (id) => {
      const g = bricks.get(id);
      if (!g || !g.visible) return { id, visible: false };
      draw();
      const part = playback.parts.get(id);
      const shape = view.shapes[part.part];
      const hx = grid.half * shape.studs_x + 0.3;
      const hz = grid.half * shape.studs_z + 0.3;
      const mid = (grid.level * shape.height_levels) / 2;
      // The top face's centre (between the studs), then the middles of the four sides.
      const candidates = [[0, -0.3, 0], [hx, mid, 0], [-hx, mid, 0], [0, mid, hz], [0, mid, -hz]];
      const rect = page.canvas.getBoundingClientRect();
      for (const c of candidates) {
        const ndc = new Vector3(...c).applyMatrix4(g.matrix).project(camera);
        if (Math.abs(ndc.x) > 0.98 || Math.abs(ndc.y) > 0.98 || ndc.z > 1) continue;
        raycaster.setFromCamera(new Vector2(ndc.x, ndc.y), camera);
        const hit = firstHit();
        if (!hit || hit.object.userData.partId !== id) continue;
        // Keep clear of edges: the neighbouring pixels must show the same brick too.
        const px = 2 / rect.width;
        const py = 2 / rect.height;
        let clear = true;
        for (const [dx, dy] of [[px, 0], [-px, 0], [0, py], [0, -py]]) {
          raycaster.setFromCamera(new Vector2(ndc.x + dx, ndc.y + dy), camera);
          const h = firstHit();
          if (!h || h.object.userData.partId !== id) clear = false;
        }
        if (!clear) continue;
        return {
          id,
          x: rect.left + ((ndc.x + 1) / 2) * rect.width,
          y: rect.top + ((1 - ndc.y) / 2) * rect.height,
          visible: true,
          face: c === candidates[0] ? 'top' : 'side',
          rgb: (view.colours[part.color] || { rgb: '#808080' }).rgb,
          color: part.color,
        };
      }
      return { id, visible: false };
    },
    // The drawn size of a part (studs included) along the scene's axes, in LDU; null when hidden.
    size: (id) => {
      const g = bricks.get(id);
      if (!g || !g.visible) return null;
      g.updateMatrixWorld(true);
      const s = new Box3().setFromObject(g.children[0]).getSize(new Vector3()).divideScalar(METRES_PER_LDU);
      return { x: s.x, y: s.y, z: s.z };
    },
    // The grippers drawn now (drawnTools), and where the k-th top tool's body shows on the page:
    // its middle's pixel when the camera sees the tool there first.
    tools: () => drawnTools(),
    probeTool: (k) => {
      const group = toolGroups()[k];
      if (!group || !shown(group)) return { visible: false };
      draw();
      const body = group.children[0];
      const ndc = new Vector3().setFromMatrixPosition(body.matrixWorld).project(camera);
      raycaster.setFromCamera(new Vector2(ndc.x, ndc.y), camera);
      const hit = firstHit();
      const rect = page.canvas.getBoundingClientRect();
      return {
        visible: !!hit && hit.object.parent === group && Math.abs(ndc.x) < 1 && Math.abs(ndc.y) < 1,
        x: rect.left + ((ndc.x + 1) / 2) * rect.width,
        y: rect.top + ((1 - ndc.y) / 2) * rect.height,
      };
    },
    // Points the camera at a cell-frame point (metres) from `distance` away, from the direction
    // `from` (cell frame; default: the direction it looks from now).
    look: (target, distance, from = null) => {
      const away = from ? new Vector3(...from).normalize() : camera.position.clone().sub(controls.target).normalize();
      controls.target.set(...target);
      camera.position.copy(controls.target).addScaledVector(away, distance);
      controls.update();
      draw();
    },
    parts: () => [...bricks.keys()],
    colours: () => view.colours,
  };
}

try {
  boot();
} catch (e) {
  errors.push(String(e && e.message ? e.message : e));
  const box = document.createElement('pre');
  box.id = 'fp-fatal';
  box.textContent = `fabplan viewer: ${e && e.message ? e.message : e}`;
  document.body.append(box);
  window.fabplanViewer = { state: () => ({ bricks: 0, steps: 0, errors: errors.slice() }) };
}
