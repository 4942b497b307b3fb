// Reading a fabplan.timeline/1 file (docs/timeline-format.md): checks it, turns
// its samples into one track per robot, and samples a track at any time.
import { timelineGripper } from './tools.js';

function fail(reason) {
  throw new Error(`timeline: ${reason}`);
}

// Checks a timeline against docs/timeline-format.md (throws an Error naming the
// first field that breaks it) and returns it in the form the viewer plays:
// { plate, robots: [{name, base, joints: chain, flange, tcp, gripper (tools.js timelineGripper)}], tracks: per robot
// {robot, t[], q[], opening[] (metres)}, steps: {index, robot, start, grip, end},
// cycleTime, sequentialTime }.
export function checkTimeline(tl) {
  if (!tl || typeof tl !== 'object') fail('not an object');
  if (tl.schema !== 'fabplan.timeline/1') fail(`schema is ${JSON.stringify(tl.schema)}, not "fabplan.timeline/1"`);
  const frame = (v, where) => {
    if (!Array.isArray(v) || v.length !== 16 || v.some((x) => typeof x !== 'number')) fail(`${where}: needs 16 numbers`);
  };
  frame(tl.plate && tl.plate.frame, 'plate.frame');
  if (!Array.isArray(tl.robots) || tl.robots.length === 0) fail('robots: needs at least one robot');
  const joints = new Map();
  const robots = tl.robots.map((r, k) => {
    if (typeof r.name !== 'string') fail(`robots[${k}].name: needs a string`);
    frame(r.base, `robots[${k}].base`);
    frame(r.flange, `robots[${k}].flange`);
    frame(r.tcp, `robots[${k}].tcp`);
    if (!Array.isArray(r.chain) || r.chain.length === 0) fail(`robots[${k}].chain: needs a list of joints`);
    if (Array.isArray(r.joints) && r.joints.length !== r.chain.length) {
      fail(`robots[${k}].joints: ${r.joints.length} names for ${r.chain.length} joints in chain`);
    }
    r.chain.forEach((j, i) => {
      for (const key of ['origin_xyz', 'axis']) {
        if (!Array.isArray(j[key]) || j[key].length !== 3) fail(`robots[${k}].chain[${i}].${key}: needs 3 numbers`);
      }
    });
    joints.set(r.name, r.chain.length);
    const gripper = timelineGripper(r.gripper, `robots[${k}].gripper`);
    return { name: r.name, base: r.base, joints: r.chain, flange: r.flange, tcp: r.tcp, gripper };
  });
  if (!Array.isArray(tl.samples)) fail('samples: needs a list');
  const tracks = new Map();
  tl.samples.forEach((s, k) => {
    if (!s || !joints.has(s.robot)) fail(`samples[${k}].robot: unknown robot ${JSON.stringify(s && s.robot)}`);
    if (typeof s.t !== 'number') fail(`samples[${k}].t: needs a number`);
    if (!Array.isArray(s.q) || s.q.length !== joints.get(s.robot) || s.q.some((x) => typeof x !== 'number')) {
      fail(`samples[${k}].q: needs ${joints.get(s.robot)} joint values`);
    }
    if (!tracks.has(s.robot)) tracks.set(s.robot, { robot: s.robot, t: [], q: [], opening: [] });
    const tr = tracks.get(s.robot);
    if (tr.t.length && !(s.t >= tr.t[tr.t.length - 1])) fail(`samples[${k}].t: times of robot ${s.robot} must increase`);
    tr.t.push(s.t);
    tr.q.push(s.q);
    tr.opening.push(typeof s.gripper_width_mm === 'number' ? s.gripper_width_mm / 1000 : 0.05);
  });
  if (!Array.isArray(tl.steps)) fail('steps: needs a list');
  const steps = tl.steps.map((s, k) => {
    for (const key of ['start_s', 'end_s']) if (typeof s[key] !== 'number') fail(`steps[${k}].${key}: needs a number`);
    if (!joints.has(s.robot)) fail(`steps[${k}].robot: unknown robot ${JSON.stringify(s.robot)}`);
    const grip = typeof s.grip_s === 'number' ? s.grip_s : (s.start_s + s.end_s) / 2;
    if (!(s.start_s <= grip && grip <= s.end_s)) fail(`steps[${k}]: needs start_s <= grip_s <= end_s`);
    return { index: s.index, robot: s.robot, start: s.start_s, grip, end: s.end_s };
  });
  return {
    plate: tl.plate,
    robots,
    tracks: [...tracks.values()],
    steps,
    cycleTime: typeof tl.cycle_time_s === 'number' ? tl.cycle_time_s : null,
    sequentialTime: typeof tl.sequential_time_s === 'number' ? tl.sequential_time_s : null,
  };
}

// Index of the last sample at or before t (clamped), by bisection.
function lastAtOrBefore(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

// Joint values and jaw opening at time t: linear between samples, held before the first and after the last.
export function sampleTrack(track, t) {
  const i = lastAtOrBefore(track.t, t);
  const j = Math.min(i + 1, track.t.length - 1);
  const span = track.t[j] - track.t[i];
  const u = span > 0 ? Math.min(1, Math.max(0, (t - track.t[i]) / span)) : 0;
  const q = track.q[i].map((v, k) => v + u * (track.q[j][k] - v));
  const open = track.opening ? track.opening[i] + u * (track.opening[j] - track.opening[i]) : null;
  return { q, opening: open };
}

// The track that covers t for a robot (tracks may be split); null when it has none.
export function trackAt(tl, robot, t) {
  let best = null;
  let first = null;
  for (const tr of tl.tracks) {
    if (tr.robot !== robot) continue;
    if (!first || tr.t[0] < first.t[0]) first = tr;
    if (tr.t[0] <= t && (!best || tr.t[0] > best.t[0])) best = tr;
  }
  return best || first;
}

export function duration(tl) {
  let end = 0;
  for (const tr of tl.tracks) end = Math.max(end, tr.t[tr.t.length - 1]);
  for (const s of tl.steps) end = Math.max(end, s.end);
  return end;
}
