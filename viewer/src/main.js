// The viewer page: reads the data the fabplan program put in the page, builds
// the scene and runs the playback. window.fabplanViewer is the test hook.
import {
  AmbientLight,
  Box3,
  Color,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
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
  spanBox,
} from './meshes.js';
import { Playback } from './motion.js';
import { filledGoals } from './plan_state.js';
import { checkTimeline } from './timeline.js';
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

  // Robots: a box per link, a cylinder per joint, two fingers.
  const robotParts = playback.chains.map((chain) => {
    const links = chain.joints.map(() => linkMesh());
    links.push(linkMesh());
    const joints = chain.joints.map(() => jointMesh());
    const fingers = [fingerMesh(), fingerMesh()];
    for (const m of [...links, ...joints, ...fingers]) {
      scene.add(m);
      pickable.push(m);
    }
    return { links, joints, fingers };
  });

  // Without a timeline, a gripper (two jaws and a wrist) appears at the gripped part.
  const gripper = gripperMesh();
  gripper.visible = false;
  scene.add(gripper);
  pickable.push(...gripper.children);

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

  const axisY = new Vector3();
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
    gripper.visible = !!grip;
    if (grip) {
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
        j.matrix.copy(r.joints[i]);
        j.matrixWorldNeedsUpdate = true;
      });
      const half = (r.opening ?? 0.05) / 2 + 0.006;
      parts.fingers.forEach((f, i) => {
        axisY.set(0, i === 0 ? half : -half, 0);
        f.matrix.copy(r.tcp).multiply(new (r.tcp.constructor)().makeTranslation(axisY.x, axisY.y, axisY.z));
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
