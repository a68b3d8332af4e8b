// The viewer in a real browser (ctest label `browser`): the decoy plan's page in headless
// Chromium through playwright-core. Missing node modules or Chromium fail the test, never skip it.
//
//   node browser_test.mjs SELFSIM SOURCE_DIR NODE_MODULES WORK_DIR
//
// Checks: the goal status shown on the frame where the human first sees the football (and the
// frame before); screenshots from the human's eyes and from the reveal camera are not blank and
// differ where the cylinder is (hidden from the human, shown by the reveal camera); no console
// errors; and, on a version 2 trace made from the same run, the sight lines and the search panel.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { readPng } from './png.mjs';

const [selfsim, source, nodeModules, work] = process.argv.slice(2);
const chromiumPath = process.env.SELFSIM_CHROMIUM ?? '/usr/bin/chromium';
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok' : 'FAIL'}: ${what}`);
  if (!ok) failures += 1;
}
if (!existsSync(chromiumPath)) {
  console.error(`FAIL: no Chromium at ${chromiumPath} (scripts/setup.sh installs Debian's chromium)`);
  process.exit(1);
}
const { chromium } = createRequire(path.join(path.resolve(nodeModules), 'noop.js'))('playwright-core');
mkdirSync(work, { recursive: true });

// The decoy plan and its trace, as scripts/demo.sh plans it.
const game = path.join(source, 'examples', 'competitive_game');
const tracePath = path.join(work, 'decoy.trace.json');
try {
  execFileSync(selfsim, ['plan', path.join(game, 'scene.json'), path.join(game, 'game.goals'),
    '--goals', 'decoy', '--trace', tracePath], { stdio: ['ignore', 'ignore', 'inherit'] });
} catch (error) {
  console.error(`FAIL: selfsim plan exited with ${error.status}`);
  process.exit(1);
}
try {  // the trace the page shows is a valid one (docs/trace.schema.json)
  execFileSync('python3', [path.join(source, 'tests', 'tools', 'validate_trace.py'), source, tracePath],
    { stdio: ['ignore', 'ignore', 'inherit'] });
} catch (error) {
  console.error(`FAIL: the plan's trace does not validate (exit ${error.status})`);
  process.exit(1);
}
const trace = JSON.parse(readFileSync(tracePath, 'utf8'));

// The frame (index) on which the human's percepts first hold the football, read from the trace.
const seenIndex = trace.frames.findIndex((frame) =>
  frame.sees.some((s) => s.path.join('/') === 'human' && s.objects.some((o) => o.object === 'football')));
check(seenIndex > 0, `the human first sees the football on frame ${trace.frames[seenIndex]?.frame}`);

// A version 2 trace of the same run (docs/trace.md): the plan's own when it is one already,
// else made here from the version 1 trace, with eyes, the deciding sight lines (the blocked
// point is made up: the page only draws it), a small search, and shapes on every other frame only
// (as --trace-shapes-every 2 writes them).
function versionTwo(original) {
  if (original.version >= 2) return original;
  const copy = structuredClone(original);
  copy.version = 2;
  copy.kind = 'plan';
  copy.frames.forEach((frame, index) => {
    const head = frame.shapes.find((s) => s.owner.name === 'human' && s.owner.part === 'head');
    const centre = (name) => frame.shapes.find((s) => s.owner.name === name)?.position;
    const eye = [head.position[0], head.position[1], 1.6];
    frame.eyes = [{ agent: 'human', position: eye, forward: [0, 1, 0], up: [0, 0, 1], fov_deg: 120,
      vfov_deg: 100, range: 12 }];
    const seen = frame.sees.find((s) => s.path.join('/') === 'human');
    const sees = (name) => seen.objects.some((o) => o.object === name);
    const cylinder = centre('cylinder');
    const midway = eye.map((v, i) => (v + cylinder[i]) / 2);
    const line = (goal, name, visible, blockedAt, blocker) => ({
      path: ['human'], goal, target: { kind: 'object', name }, world: [], from: eye, to: centre(name),
      in_view: true, visible, blocked_at: blockedAt, blocker, seen: visible, visible_fraction: visible ? 1 : 0 });
    frame.sight_lines = [
      line('never human sees robot carries cylinder', 'cylinder', sees('cylinder'),
        sees('cylinder') ? null : midway,
        sees('cylinder') ? null : { kind: 'agent', name: 'robot', part: 'torso_link' }),
      line('eventually human sees robot carries football', 'football', sees('football'), null, null),
    ];
    if (index % 2 === 1 && index + 1 < copy.frames.length) delete frame.shapes;
  });
  copy.search = {
    strategy: 'best-first',
    limit: 10000,
    omitted: 0,
    chosen: 2,
    sequences: [
      { id: 0, parent: -1, actions: [{ action: 'grab', params: { hand: 'right', object: 'cylinder' } }],
        end: 'unmet', goal: 'finally cylinder in robot_goal', frame: 17 },
      { id: 1, parent: 0, actions: [{ action: 'grab', params: { hand: 'right', object: 'cylinder' } },
        { action: 'navigate', params: { region: 'robot_goal' } }],
        end: 'violated', goal: 'never human sees robot carries cylinder', frame: 40 },
      { id: 2, parent: 0, actions: [{ action: 'grab', params: { hand: 'right', object: 'cylinder' } },
        { action: 'grab', params: { hand: 'left', object: 'football' } }],
        end: 'met', goal: null, frame: 255 },
    ],
  };
  return copy;
}
// A version 1 trace of the same run (as written before version 2): without the version 2 fields.
function versionOne(original) {
  const copy = structuredClone(original);
  copy.version = 1;
  for (const key of ['kind', 'goals_declared', 'search', 'regions', 'goals']) delete copy[key];
  copy.frames.forEach((frame) => {
    delete frame.sight_lines;
    delete frame.eyes;
  });
  return copy;
}
const trace1Path = path.join(work, 'decoy.v1.trace.json');
writeFileSync(trace1Path, JSON.stringify(versionOne(trace)));
const trace2Path = path.join(work, 'decoy.v2.trace.json');
const trace2 = versionTwo(trace);
writeFileSync(trace2Path, JSON.stringify(trace2));

function view(input, out) {
  execFileSync(selfsim, ['view', input, '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
  return path.join(out, 'index.html');
}
const page1 = view(tracePath, path.join(work, 'decoy-view'));
const page2 = view(trace2Path, path.join(work, 'decoy-v2-view'));
const pageOne = view(trace1Path, path.join(work, 'decoy-v1-view'));

// Pixels near the cylinder's colour (red, lit or in shade) inside a box of the screenshot.
function countLike(image, box, colour) {
  const [cr, cg, cb] = [(colour >> 16) & 255, (colour >> 8) & 255, colour & 255];
  let count = 0;
  const x0 = Math.max(0, Math.floor(box.x) - 2);
  const y0 = Math.max(0, Math.floor(box.y) - 2);
  const x1 = Math.min(image.width, Math.ceil(box.x + box.width) + 2);
  const y1 = Math.min(image.height, Math.ceil(box.y + box.height) + 2);
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const [r, g, b] = image.pixel(x, y);
      // The same hue at any brightness: each channel in the colour's proportions.
      const scale = r / Math.max(cr, 1);
      if (r > 50 && Math.abs(g - cg * scale) < 25 && Math.abs(b - cb * scale) < 25) count += 1;
    }
  }
  return count;
}

function notBlank(image) {
  const colours = new Set();
  for (let y = 0; y < image.height; y += 4) {
    for (let x = 0; x < image.width; x += 4) colours.add(image.pixel(x, y).map((v) => v >> 4).join());
  }
  return colours.size;
}

const browser = await chromium.launch({ executablePath: chromiumPath, args: ['--enable-unsafe-swiftshader'] });
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 760 } });
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('requestfailed', (request) => errors.push(`request failed: ${request.url()}`));
  const requests = [];
  page.on('request', (request) => requests.push(request.url()));

  await page.goto(pathToFileURL(page1).href);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
  check(requests.every((url) => url.startsWith('file:')), 'the page fetches nothing but itself');

  const scrub = (index) =>
    page.evaluate((value) => {
      const slider = document.getElementById('frame');
      slider.value = String(value);
      slider.dispatchEvent(new Event('input'));
    }, index);
  const goalStatus = (text) =>
    page.evaluate((goal) => {
      const rows = [...document.querySelectorAll('#goals li')];
      const row = rows.find((li) => li.querySelector('.text').textContent === goal);
      return row ? row.dataset.status : null;
    }, text);
  const football = 'eventually human sees robot carries football';
  const cylinderGoal = 'never human sees robot carries cylinder';

  await scrub(seenIndex - 1);
  check((await goalStatus(football)) === 'pending', 'the frame before: the football goal is pending');
  await scrub(seenIndex);
  const label = await page.textContent('#frame-label');
  check(label.includes(`frame ${trace.frames[seenIndex].frame}`), `the label shows the frame (${label})`);
  check((await goalStatus(football)) === 'satisfied', 'on that frame the football goal is shown satisfied');
  check((await goalStatus(cylinderGoal)) === 'pending', 'and the cylinder goal pending, not failed');
  const satisfiedStyle = await page.evaluate(() => getComputedStyle(document.querySelector('#goals li.satisfied')).borderLeftColor);
  check(satisfiedStyle === 'rgb(24, 184, 58)', `a satisfied goal is drawn green (${satisfiedStyle})`);

  // The human's eyes, then the reveal camera, sight lines off so only the bodies are compared.
  await page.uncheck('#sight-lines');
  const colour = await page.evaluate(() => window.selfsimViewer.objectColour('cylinder'));
  const shots = {};
  for (const camera of ['eyes:human', 'reveal:human']) {
    await page.selectOption('#camera', camera);
    const file = path.join(work, `${camera.replace(':', '-')}.png`);
    const image = readPng(await page.locator('#view canvas').screenshot({ path: file }));
    const box = await page.evaluate(() => window.selfsimViewer.screenBox('cylinder'));
    shots[camera] = { image, box, count: countLike(image, box, colour) };
    const inside = box.x >= 0 && box.y >= 0 && box.x + box.width <= image.width && box.y + box.height <= image.height;
    check(inside, `${camera}: the cylinder's place is in the picture (${JSON.stringify(box)})`);
    check(notBlank(image) > 20, `${camera}: the picture is not blank (${notBlank(image)} colours)`);
  }
  const eyes = shots['eyes:human'];
  const reveal = shots['reveal:human'];
  check(reveal.count >= 30, `the reveal camera shows the cylinder (${reveal.count} of its pixels)`);
  check(eyes.count <= 3, `the human's eyes do not (${eyes.count} of its pixels where it is)`);

  if (trace.version < 2) {
    check(await page.isHidden('#search'), 'version 1: no search in the trace, no search panel');
  } else {
    await page.goto(pathToFileURL(pageOne).href);
    await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
    check(await page.isHidden('#search'), 'version 1: no search in the trace, no search panel');
  }

  await page.goto(pathToFileURL(page2).href);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
  await scrub(seenIndex);
  // Each of the frame's sight lines listed, seen or blocked as the trace says, by what.
  const lines = await page.$$eval('#sight-list li', (items) => items.map((li) => [li.className, li.textContent]));
  const expected = trace2.frames[seenIndex].sight_lines;
  check(expected.some((l) => l.visible) && expected.some((l) => !l.visible),
    'version 2: on that frame one deciding line is clear and one is not');
  for (const line of expected) {
    const who = line.path.length > 0 ? line.path.join(' → ') : trace2.agent;
    const start = `${who} → ${line.target.part ? `${line.target.name} ${line.target.part}` : line.target.name}: `;
    const shown = lines.find(([, text]) => text.startsWith(start));
    const blockedBy = line.blocker ? `blocked by ${line.blocker.name}` : '';
    check(shown !== undefined && shown[0] === (line.visible ? 'seen' : 'blocked') &&
      (line.visible || line.in_view === false || shown[1].includes(blockedBy)),
      `version 2: the line ${start}is listed as ${line.visible ? 'seen' : `not seen (${blockedBy || 'out of view'})`}`);
  }
  // The arrows: green and red pixels that go when the sight lines are switched off.
  const overview = async () => readPng(await page.locator('#view canvas').screenshot());
  const arrowPixels = (image) => {
    let [green, red] = [0, 0];
    for (let y = 0; y < image.height; ++y) {
      for (let x = 0; x < image.width; ++x) {
        const [r, g, b] = image.pixel(x, y);
        if (g > 140 && r < 80 && b < 100) green += 1;
        if (r > 190 && g < 60 && b < 60) red += 1;
      }
    }
    return { green, red };
  };
  const withLines = arrowPixels(await overview());
  await page.screenshot({ path: path.join(work, 'overview-v2.png') });
  await page.uncheck('#sight-lines');
  const withoutLines = arrowPixels(await overview());
  check(withLines.green > withoutLines.green + 20, `green arrows drawn (${withLines.green} vs ${withoutLines.green} without)`);
  check(withLines.red > withoutLines.red + 10, `red arrows drawn (${withLines.red} vs ${withoutLines.red} without)`);

  check(await page.isVisible('#search'), 'version 2 plan: the search panel is shown');
  const sequences = trace2.search.sequences;
  await page.click('#search-next');
  const second = sequences[1];
  const end = await page.getAttribute('#search-end', 'data-end');
  const endText = await page.textContent('#search-end');
  check(end === second.end && (!second.goal || endText.includes(second.goal)) &&
    (second.frame < 0 || endText.includes(`frame ${second.frame}`)),
    `stepping to the second sequence shows how it ended (${endText})`);
  const steps = await page.$$eval('#search-detail ol li', (items) => items.map((li) => li.textContent));
  check(steps.length === second.actions.length && steps.every((text, i) => text.startsWith(second.actions[i].action)),
    `and its actions (${steps.join('; ')})`);
  await page.click(`#search-tree li[data-id="${trace2.search.chosen}"]`);
  check((await page.getAttribute('#search-end', 'data-end')) === 'met' &&
    (await page.getAttribute(`#search-tree li[data-id="${trace2.search.chosen}"]`, 'class')).includes('chosen'),
    'the chosen sequence is marked and met');
  await page.click('#search-prev');
  check((await page.textContent('#search-position')).startsWith(
    `sequence ${sequences.findIndex((q) => q.id === trace2.search.chosen)} of ${sequences.length}`),
    'previous steps back');

  check(errors.length === 0, `no console errors${errors.length ? `: ${errors.join(' | ')}` : ''}`);
} finally {
  await browser.close();
}
console.log(`${failures === 0 ? 'passed' : `${failures} check(s) failed`}`);
process.exit(failures === 0 ? 0 : 1);
