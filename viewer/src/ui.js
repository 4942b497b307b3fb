// The page around the 3D scene: layout, statistics, the step list and the controls.
import { planSummary } from './plan_state.js';

const CSS = `
html, body { margin: 0; height: 100%; font: 13px/1.35 system-ui, sans-serif; color: #1d2430; background: #f4f6f9; }
#fp-app { display: grid; grid-template-columns: 1fr 330px; grid-template-rows: 1fr auto; height: 100vh; }
#fp-stage { position: relative; min-width: 0; min-height: 0; }
#fp-stage canvas { display: block; width: 100%; height: 100%; }
#fp-side { grid-row: 1 / 3; grid-column: 2; overflow: hidden; display: flex; flex-direction: column; border-left: 1px solid #d5dae2; background: #fff; }
#fp-side h1 { font-size: 15px; margin: 10px 12px 4px; }
#fp-stats { margin: 0 12px 8px; border-collapse: collapse; }
#fp-stats td { padding: 1px 8px 1px 0; vertical-align: top; }
#fp-stats td:first-child { color: #5a6473; }
#fp-steps { flex: 1; overflow-y: auto; margin: 0; padding: 4px 0; list-style: none; border-top: 1px solid #e3e7ee; }
#fp-steps li { padding: 2px 12px; cursor: pointer; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }
#fp-steps li:hover { background: #eef2f8; }
#fp-steps li.done { color: #7b8494; }
#fp-steps li.current { background: #ffe08a; color: #1d2430; font-weight: 600; }
#fp-steps .sw { display: inline-block; width: 10px; height: 10px; border: 1px solid #0005; margin-right: 6px; vertical-align: -1px; }
#fp-controls { grid-column: 1; display: flex; gap: 8px; align-items: center; padding: 6px 10px; border-top: 1px solid #d5dae2; background: #fff; }
#fp-controls button { font-size: 13px; min-width: 64px; padding: 3px 8px; }
#fp-scrub { flex: 1; }
#fp-clock { min-width: 200px; font-variant-numeric: tabular-nums; }
#fp-error { position: absolute; left: 10px; top: 10px; right: 10px; color: #a00; background: #fff0f0; padding: 6px 10px; display: none; white-space: pre-wrap; }
#fp-help { position: absolute; left: 10px; bottom: 8px; color: #5a6473; font-size: 11px; }
`;

function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

export function stepLabel(view, step) {
  const grip = step.grip ? step.grip.part : (step.parts || [])[0];
  const part = view.partTable.get(grip);
  const colour = part ? (view.colours[part.color] || { name: `colour ${part.color}` }).name : '';
  const shape = part && view.shapes[part.part] ? view.shapes[part.part].label : part ? part.part : '';
  let text = `${step.index}  ${step.action}  ${colour} ${shape} [${grip}]`;
  const n = (step.parts || []).length;
  if (n > 1) text += ` with ${n - 1} more`;
  if (step.feeder) text += ` from ${step.feeder}`;
  if (step.action === 'place' && step.target === 'intermediate') text += ' (set aside)';
  return { text, rgb: part && view.colours[part.color] ? view.colours[part.color].rgb : '#888' };
}

function fmt(v, digits = 2) {
  if (v === null || v === undefined) return '–';
  if (typeof v === 'number' && !Number.isInteger(v)) return v.toFixed(digits);
  return String(v);
}

export function buildPage(view, timeline, handlers) {
  document.head.appendChild(el('style', {}, CSS));
  const app = el('div', { id: 'fp-app' });
  const stage = el('div', { id: 'fp-stage' });
  const canvas = el('canvas', { id: 'fp-canvas' });
  stage.append(canvas, el('div', { id: 'fp-error' }), el('div', { id: 'fp-help' }, 'drag: orbit · right drag: pan · wheel: zoom · space: play/pause · ←/→: step'));
  const side = el('aside', { id: 'fp-side' });
  const plan = view.plan;
  side.append(el('h1', {}, `${plan.goal_file || 'plan'}`));
  const stats = el('table', { id: 'fp-stats' });
  const sum = planSummary(view);
  const st = plan.stats || {};
  const rows = [
    ['status', plan.status + (plan.reason ? `: ${plan.reason}` : '')],
    ['scene', plan.scene_file || (plan.scene_ldraw ? 'generated (scene_ldraw)' : '–')],
    ['configuration', plan.config || '–'],
    ['steps', `${sum.steps} (${sum.picks} picks, ${sum.places} places)`],
    ['parts moved', (plan.parts || []).length],
    ['feeder picks', sum.feeder],
    ['multi-grasp picks', sum.multi],
    ['bricks in scene', view.scene.length],
    ['goal bricks', view.goal.length],
    ['manipulators', ((plan.cell && plan.cell.manipulators) || []).map((m) => m.name).join(', ')],
    ['situations expanded', fmt(st.expanded)],
    ['generated', fmt(st.generated)],
    ['search time', st.search_ms !== undefined ? `${fmt(st.search_ms, 3)} ms` : '–'],
    ['total time', st.total_ms !== undefined ? `${fmt(st.total_ms, 3)} ms` : '–'],
  ];
  if (timeline) {
    rows.push(['timeline', `${timeline.robots.length} robot(s)`]);
    // The timeline file's words: the cycle time is the end of the last motion (with several
    // robots the makespan), the sequential time all steps one after the other.
    if (timeline.cycleTime !== null) rows.push(['cycle time (end of the last motion)', `${fmt(timeline.cycleTime, 1)} s`]);
    if (timeline.sequentialTime !== null) {
      rows.push(['sequential time (steps one after the other)', `${fmt(timeline.sequentialTime, 1)} s`]);
    }
  } else {
    rows.push(['timeline', 'none (one second per step)']);
  }
  for (const [k, v] of rows) {
    const tr = el('tr');
    tr.append(el('td', {}, k), el('td', {}, String(v)));
    stats.append(tr);
  }
  side.append(stats);
  const list = el('ol', { id: 'fp-steps' });
  const items = (plan.steps || []).map((step, k) => {
    const { text, rgb } = stepLabel(view, step);
    const li = el('li', { 'data-step': String(k + 1) });
    const sw = el('span', { class: 'sw' });
    sw.style.background = rgb;
    li.append(sw, document.createTextNode(text));
    li.addEventListener('click', () => handlers.goToStep(k + 1));
    list.append(li);
    return li;
  });
  side.append(list);
  const controls = el('div', { id: 'fp-controls' });
  const back = el('button', { id: 'fp-back', title: 'step back (←)' }, '◀ step');
  const play = el('button', { id: 'fp-play', title: 'play / pause (space)' }, 'Play');
  const fwd = el('button', { id: 'fp-forward', title: 'step forward (→)' }, 'step ▶');
  const scrub = el('input', { id: 'fp-scrub', type: 'range', min: '0', max: String(handlers.duration), step: 'any', value: '0' });
  const speed = el('select', { id: 'fp-speed', title: 'speed' });
  for (const s of [0.25, 0.5, 1, 2, 4, 8]) {
    const o = el('option', { value: String(s) }, `${s}x`);
    if (s === 1) o.selected = true;
    speed.append(o);
  }
  const clock = el('span', { id: 'fp-clock' });
  controls.append(back, play, fwd, scrub, speed, clock);
  back.addEventListener('click', handlers.stepBack);
  fwd.addEventListener('click', handlers.stepForward);
  play.addEventListener('click', handlers.togglePlay);
  scrub.addEventListener('input', () => handlers.setTime(Number(scrub.value)));
  speed.addEventListener('change', () => handlers.setSpeed(Number(speed.value)));
  window.addEventListener('keydown', (e) => {
    if (e.key === ' ') handlers.togglePlay();
    else if (e.key === 'ArrowRight') handlers.stepForward();
    else if (e.key === 'ArrowLeft') handlers.stepBack();
    else return;
    e.preventDefault();
  });
  app.append(stage, side, controls);
  document.body.append(app);
  let shown = -2;
  return {
    canvas,
    stage,
    showError(text) {
      const box = stage.querySelector('#fp-error');
      box.textContent = text;
      box.style.display = 'block';
    },
    update(t, duration, current, completed, playing) {
      scrub.value = String(t);
      play.textContent = playing ? 'Pause' : 'Play';
      clock.textContent = `${t.toFixed(1)} s / ${duration.toFixed(1)} s · step ${current + 1 > 0 ? current + 1 : 0} of ${items.length}`;
      if (current === shown) return;
      items.forEach((li, k) => {
        li.classList.toggle('current', k === current);
        li.classList.toggle('done', k < completed && k !== current);
      });
      if (current >= 0) items[current].scrollIntoView({ block: 'center' });
      shown = current;
    },
  };
}
