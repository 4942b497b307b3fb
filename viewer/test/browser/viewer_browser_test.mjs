// The viewer page in a real browser (Debian's Chromium, headless): pages made
// by the built fabplan open from a file URL with the network off, show the
// plan's bricks and steps, step through the whole plan without a JavaScript
// error, and their screenshots at the first and last step show the expected
// brick colours where the page says the bricks are.
// Usage: node viewer_browser_test.mjs FABPLAN_EXE OUT_DIR
// Exit 0 = passed, 1 = failed, 77 = skipped (no Chromium).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { syntheticTimeline } from '../fixtures/synthetic_timeline.js';

const [exe, outArg] = process.argv.slice(2);
const out = resolve(outArg || 'viewer-test-out');
const chromiumPath = process.env.FABPLAN_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromiumPath)) {
  console.log(`SKIP: no Chromium at ${chromiumPath} (scripts/setup.sh installs Debian's chromium; it could not be installed here)`);
  process.exit(77);
}
const { chromium } = await import('playwright-core');
mkdirSync(out, { recursive: true });

let failures = 0;
let checks = 0;
function check(ok, what) {
  ++checks;
  if (!ok) {
    ++failures;
    console.log(`FAIL: ${what}`);
  }
}

function fabplan(...args) {
  return execFileSync(exe, args, { encoding: 'utf8' });
}

// Pages to test: the README's main command, a timeline page, feeders on an empty plate.
const source = resolve('..');
const housePlan = join(out, 'house-plan.json');
const houseHtml = join(out, 'house.html');
const printed = fabplan('plan', '-q', '--json', housePlan, '--view', houseHtml);
check(printed.trim().split('\n').at(-1) === `Viewer page: ${houseHtml}`, 'fabplan plan --view ends with the page path');
const timelineFile = join(out, 'house-timeline.json');
writeFileSync(timelineFile, JSON.stringify(syntheticTimeline(JSON.parse(readFileSync(housePlan, 'utf8')))));
const timelineHtml = join(out, 'house-timeline.html');
fabplan('view', housePlan, '--timeline', timelineFile, '-o', timelineHtml);
const feederPlan = join(out, 'diamond-feeders-plan.json');
const feederHtml = join(out, 'diamond-feeders.html');
fabplan('plan', '@diamond.ldr', '-q', '--feeders', 'auto', '--json', feederPlan);
fabplan('view', feederPlan, '-o', feederHtml);
// The house as fabplan simulate executes it in the default cell (exit 1 only
// reports collisions the simulation found; the timeline is written either way).
const simulatedFile = join(out, 'house-simulated.json');
try {
  fabplan('simulate', housePlan, '--json', simulatedFile);
} catch (e) {
  check(e.status === 1, 'fabplan simulate exits 0 or 1 (issues found)');
}
const simulatedHtml = join(out, 'house-simulated.html');
fabplan('view', housePlan, '--timeline', simulatedFile, '-o', simulatedHtml);
// Multi grasp: the diamond built on its yellow brick where it lies, then moved whole.
const multiHtml = join(out, 'diamond-multi.html');
fabplan('plan', '@diamond.ldr', '-q', '--grasp', 'multi', '--config', 'paper', '--no-bottom-up', '--view', multiHtml);
// LEGO System: bricks and plates mixed on a 32x32 plate, and an APEX-MR task on its start layout.
const systemHtml = join(out, 'system-steps.html');
fabplan('plan', join(source, 'tests/data/view/system_steps.ldr'), '-q', '--view', systemHtml);
const bridgeHtml = join(out, 'apex-mr-bridge.html');
fabplan('plan', join(source, 'tests/data/apex-mr/assembly_tasks/bridge.json'), '-q', '--view', bridgeHtml);
// The top tool (insert_twist) of a System cell: the ring as fabplan simulate runs it, and without a
// timeline a 1x4 placed over a 2x2 at its high end (taken and pressed by a strip over the 2x2).
const topToolCell = join(source, 'examples/cells/system-one-robot.json');
const ringPlan = join(out, 'ring-plan.json');
fabplan('plan', join(source, 'examples/system/ring.ldr'), '-q', '--feeders', 'auto', '--cell', topToolCell, '--json', ringPlan);
const ringTimeline = join(out, 'ring-timeline.json');
fabplan('simulate', ringPlan, '--json', ringTimeline);
const ringHtml = join(out, 'ring-top-tool.html');
fabplan('view', ringPlan, '--timeline', ringTimeline, '-o', ringHtml);
const overhangHtml = join(out, 'overhang-top-tool.html');
fabplan('plan', join(source, 'tests/data/view/top_tool_overhang.ldr'), '-q', '--feeders', 'auto', '--cell', topToolCell, '--view', overhangHtml);

// Colours in sRGB 0..255; shading scales a colour, so compare the direction (chromaticity), and
// between colours of the same direction (white and grey) the brightness; on a side face, whose
// shade depends on the light, `alike` gives all the colours of that direction.
const hex = (h) => [1, 3, 5].map((k) => parseInt(h.slice(k, k + 2), 16));
function alikeColours(pixel, palette) {
  const norm = (c) => {
    const n = Math.hypot(...c) || 1;
    return c.map((v) => v / n);
  };
  const p = norm(pixel);
  const candidates = Object.entries(palette).map(([code, entry]) => {
    const rgb = hex(entry.rgb);
    const q = norm(rgb);
    return { code: Number(code), d: Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), brightness: Math.hypot(...rgb) };
  });
  const closest = Math.min(...candidates.map((c) => c.d));
  return candidates.filter((c) => c.d <= closest + 0.02);
}
function nearestColour(pixel, palette) {
  const seen = Math.hypot(...pixel);
  return alikeColours(pixel, palette).reduce((a, b) => (Math.abs(b.brightness - seen) < Math.abs(a.brightness - seen) ? b : a));
}

const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--no-sandbox'],
});

// Every brick shown (at the end of the plan) is drawn at its family's size: studs times the pitch across (in
// either turn), levels times the level plus a stud high, within the hair the page leaves between
// neighbours.
async function checkSizes(page, data, name) {
  const grid = data.grid;
  const ids = await page.evaluate(() => window.fabplanViewer.parts());
  const parts = new Map([...data.scene.map((s) => [s.id, s.part]), ...(data.plan.parts || []).map((p) => [p.id, p.part])]);
  let measured = 0;
  for (const id of ids) {
    const size = await page.evaluate((i) => window.fabplanViewer.size(i), id);
    if (!size) continue;
    const shape = data.shapes[parts.get(id)];
    const across = [shape.studs_x, shape.studs_z].map((n) => n * grid.pitch_ldu);
    const high = shape.height_levels * grid.level_ldu + grid.stud_height_ldu;
    const close = (a, b) => Math.abs(a - b) <= grid.pitch_ldu / 40 + 1e-3;
    const fits = (close(size.x, across[0]) && close(size.y, across[1])) || (close(size.x, across[1]) && close(size.y, across[0]));
    if (!fits || !close(size.z, high)) {
      check(false, `${name}: brick ${id} (${parts.get(id)}) is drawn ${size.x.toFixed(1)} x ${size.y.toFixed(1)} x ${size.z.toFixed(1)} LDU, expected ${across.join(' x ')} x ${high}`);
    }
    ++measured;
  }
  check(measured > 0, `${name}: some brick's size is measured`);
  console.log(`${name}: ${measured} bricks drawn at ${grid.family} size (pitch ${grid.pitch_ldu}, level ${grid.level_ldu} LDU)`);
}

// Where the plan puts the top tool's tip at a step (cell frame, metres): on the placed part's top
// face, at the centre of the strip of band_studs studs the grip's press names.
function plannedTip(data, step, frame) {
  const gripper = data.plan.cell.manipulators.find((m) => m.kind === 'gripper' && step.manipulators.includes(m.name));
  const pose = step.poses[step.grip.part];
  const part = [...data.scene, ...(data.plan.parts || [])].find((p) => p.id === step.grip.part).part;
  const shape = data.shapes[part];
  const alongX = step.grip.axis !== 'z';
  const turned = Math.abs(pose.matrix[0]) < 0.5;
  const studs = alongX !== turned ? shape.studs_x : shape.studs_z;
  const across = alongX !== turned ? shape.studs_z : shape.studs_x;
  const n = Math.min(gripper.band_studs, studs);
  const along = ((2 * step.grip.press.offset + n - studs) * data.grid.pitch_ldu) / 2;
  const side = ((step.grip.press.edge === 'high' ? 1 : -1) * (across - 1) * data.grid.pitch_ldu) / 2;
  const [dx, dz] = alongX ? [along, side] : [side, along];
  const [x, y, z] = [pose.position[0] + dx, pose.position[1], pose.position[2] + dz];
  const p = [0.0004 * x, 0.0004 * z, -0.0004 * y, 1];
  return [0, 1, 2].map((r) => [0, 1, 2, 3].reduce((sum, c) => sum + frame[4 * r + c] * p[c], 0));
}

// The top tool is drawn as what it is at every place: a narrow body of its size (the timeline's
// body_m, or band_studs pitches along, a pitch across and 65 mm without one) with its tip where the plan presses,
// no fingers, and the camera sees it; a close screenshot over the brick for the eye.
async function checkTopTool(page, data, name) {
  const timeline = data.timeline;
  const gripper = data.plan.cell.manipulators.find((m) => m.kind === 'gripper');
  const body = timeline
    ? timeline.robots[0].gripper.tool.body_m
    : [gripper.band_studs * data.grid.pitch_ldu * 0.0004, data.grid.pitch_ldu * 0.0004, 0.065];
  const frame = timeline ? timeline.plate.frame : [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  let places = 0;
  let highs = 0;
  for (const [k, step] of data.plan.steps.entries()) {
    if (step.action !== 'place') continue;
    const t = timeline ? timeline.steps.find((s) => s.index === step.index).grip_s : k + 0.9999;
    await page.evaluate((v) => window.fabplanViewer.setTime(v), t);
    const [tool] = await page.evaluate(() => window.fabplanViewer.tools());
    const where = `${name} step ${step.index}`;
    check(tool.type === 'insert_twist' && tool.visible && tool.fingers === 0, `${where}: the top tool is drawn without fingers (${JSON.stringify(tool)})`);
    if (!tool.tip) continue;
    const expected = plannedTip(data, step, frame);
    const miss = Math.hypot(...tool.tip.map((v, i) => v - expected[i]));
    check(miss < 5e-4, `${where}: the tool's tip is ${(1000 * miss).toFixed(2)} mm from the band the plan presses (press ${JSON.stringify(step.grip.press)})`);
    const size = Math.max(...tool.body_m.map((v, i) => Math.abs(v - body[i])));
    check(size < 1e-6, `${where}: the tool is drawn ${tool.body_m.map((v) => (1000 * v).toFixed(1)).join(' x ')} mm, expected ${body.map((v) => 1000 * v).join(' x ')}`);
    ++places;
    if (step.grip.press.offset > 0 || step.grip.press.edge === 'high') ++highs;
  }
  check(places > 0, `${name}: the top tool is checked at some place`);
  // At a place halfway through the plan, close up over the brick: the camera sees the tool.
  const place = data.plan.steps.filter((s) => s.action === 'place')[Math.floor(places / 2)];
  const k = data.plan.steps.indexOf(place);
  await page.evaluate((v) => window.fabplanViewer.setTime(v), timeline ? timeline.steps.find((s) => s.index === place.index).grip_s : k + 0.9999);
  const [tool] = await page.evaluate(() => window.fabplanViewer.tools());
  await page.evaluate((tip) => window.fabplanViewer.look(tip, 0.14, [0.3, -1, 0.35]), tool.tip);
  const seen = await page.evaluate(() => window.fabplanViewer.probeTool(0));
  check(seen.visible, `${name} step ${place.index}: the camera sees the top tool close up`);
  const shot = join(out, `${name}-top-tool.png`);
  await page.screenshot({ path: shot });
  console.log(`${name}: the top tool checked at ${places} places (${highs} by a strip off the low corner); close-up in ${shot}`);
}

async function testPage(file, name, expect) {
  const started = Date.now();
  const context = await browser.newContext({ offline: true, viewport: { width: 1280, height: 800 } });
  const network = [];
  await context.route(/^(https?|wss?|ftp):/, (route) => {
    network.push(route.request().url());
    return route.abort();
  });
  const page = await context.newPage();
  const jsErrors = [];
  page.on('pageerror', (e) => jsErrors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') jsErrors.push(m.text());
  });
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.fabplanViewer && window.fabplanViewer.state, null, { timeout: 30000 });
  const data = JSON.parse(readFileSync(file, 'utf8').match(/<script type="application\/json" id="fabplan-data">(.*?)<\/script>/s)[1]);
  const state = await page.evaluate(() => window.fabplanViewer.state());
  const steps = data.plan.steps.length;
  check(state.bricks === expect.bricks, `${name}: shows ${state.bricks} bricks, expected ${expect.bricks}`);
  check(state.steps === steps && steps === expect.steps, `${name}: shows ${state.steps} steps, expected ${expect.steps}`);
  check(state.timeline === expect.timeline, `${name}: timeline ${state.timeline}`);
  check(state.visibleBricks === expect.visibleAtStart, `${name}: ${state.visibleBricks} bricks visible at the start, expected ${expect.visibleAtStart}`);
  check((await page.locator('#fp-steps li').count()) === steps, `${name}: the step list has every step`);

  // Step through the whole plan, then back one.
  for (let k = 1; k <= steps; ++k) {
    const s = await page.evaluate(() => window.fabplanViewer.stepForward());
    if (s.currentStep !== k || s.completed !== k) check(false, `${name}: after ${k} steps forward the page shows step ${s.currentStep} (${s.completed} done)`);
    const highlighted = await page.locator('#fp-steps li.current').getAttribute('data-step');
    if (highlighted !== String(k)) check(false, `${name}: step ${k} is not the highlighted one (${highlighted})`);
  }
  const end = await page.evaluate(() => window.fabplanViewer.state());
  check(end.completed === steps && end.ghosts === 0, `${name}: at the end every goal brick is filled (${end.ghosts} ghosts left)`);
  await checkSizes(page, data, name);
  const back = await page.evaluate(() => window.fabplanViewer.stepBack());
  check(back.currentStep === steps - 1, `${name}: a step back shows step ${back.currentStep}`);
  // Play a little at 8x through the UI controls.
  await page.selectOption('#fp-speed', '8');
  await page.click('#fp-play');
  await page.waitForTimeout(300);
  await page.click('#fp-play');

  // Screenshots at the first and the last step, with the bricks' colours at their pixels.
  const palette = await page.evaluate(() => window.fabplanViewer.colours());
  for (const [label, k] of [['first', 1], ['last', steps]]) {
    await page.evaluate((n) => window.fabplanViewer.goToStep(n), k);
    const probes = await page.evaluate(() => window.fabplanViewer.parts().map((id) => window.fabplanViewer.probe(id)));
    const shot = join(out, `${name}-${label}.png`);
    const png = await page.screenshot({ path: shot });
    const seen = probes.filter((p) => p.visible);
    const pixels = await page.evaluate(
      async ({ url, points }) => {
        const img = new Image();
        img.src = url;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        return points.map((p) => Array.from(g.getImageData(Math.round(p.x), Math.round(p.y), 1, 1).data.slice(0, 3)));
      },
      { url: `data:image/png;base64,${png.toString('base64')}`, points: seen },
    );
    const least = label === 'first' ? expect.minVisible : expect.minVisibleEnd;
    check(seen.length >= least, `${name} ${label} step: ${seen.length} bricks in view, expected at least ${least}`);
    seen.forEach((p, i) => {
      const nearest = nearestColour(pixels[i], palette);
      const alike = p.face === 'side' && alikeColours(pixels[i], palette).some((c) => c.code === p.color);
      check(nearest.code === p.color || alike, `${name} ${label} step: brick ${p.id} at (${p.x.toFixed(0)}, ${p.y.toFixed(0)}) is rgb(${pixels[i]}), nearest colour ${nearest.code}, expected ${p.color} ${p.rgb}`);
    });
    console.log(`${name}: ${label} step ${k}: ${seen.length} bricks checked by colour in ${shot}`);
  }
  if (expect.topTool) await checkTopTool(page, data, name);
  check(jsErrors.length === 0, `${name}: JavaScript errors: ${jsErrors.join(' | ')}`);
  const finalState = await page.evaluate(() => window.fabplanViewer.state());
  check(finalState.errors.length === 0, `${name}: the page reports errors: ${finalState.errors.join(' | ')}`);
  check(network.length === 0, `${name}: the page asked the network for ${network.join(', ')}`);
  await context.close();
  console.log(`${name}: ${steps} steps, ${state.bricks} bricks, ${(readFileSync(file).length / 1024).toFixed(0)} KiB, ${((Date.now() - started) / 1000).toFixed(1)} s`);
}

try {
  await testPage(houseHtml, 'house', { bricks: 26, steps: 52, timeline: false, visibleAtStart: 26, minVisible: 10, minVisibleEnd: 8 });
  await testPage(timelineHtml, 'house-timeline', { bricks: 26, steps: 52, timeline: true, visibleAtStart: 26, minVisible: 10, minVisibleEnd: 8 });
  await testPage(simulatedHtml, 'house-simulated', { bricks: 26, steps: 52, timeline: true, visibleAtStart: 26, minVisible: 10, minVisibleEnd: 8 });
  await testPage(feederHtml, 'diamond-feeders', { bricks: 4, steps: 8, timeline: false, visibleAtStart: 0, minVisible: 1, minVisibleEnd: 3 });
  await testPage(multiHtml, 'diamond-multi', { bricks: 4, steps: 8, timeline: false, visibleAtStart: 4, minVisible: 1, minVisibleEnd: 3 });
  await testPage(systemHtml, 'system-steps', { bricks: 6, steps: 12, timeline: false, visibleAtStart: 6, minVisible: 1, minVisibleEnd: 1 });
  await testPage(bridgeHtml, 'apex-mr-bridge', { bricks: 38, steps: 76, timeline: false, visibleAtStart: 38, minVisible: 1, minVisibleEnd: 1 });
  // After the first step the only brick shown is the 1x2 under the tool, which hides it from above.
  await testPage(ringHtml, 'ring-top-tool', { bricks: 14, steps: 28, timeline: true, visibleAtStart: 0, minVisible: 0, minVisibleEnd: 1, topTool: true });
  await testPage(overhangHtml, 'overhang-top-tool', { bricks: 2, steps: 4, timeline: false, visibleAtStart: 0, minVisible: 1, minVisibleEnd: 1, topTool: true });
} finally {
  await browser.close();
}
console.log(`viewer browser test: ${checks - failures} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
