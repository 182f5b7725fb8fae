// The browser test (ctest web_in_chromium, through tests/web/web_test.sh; docs/web.md): the page
// of make web, served on 127.0.0.1 and opened in Debian's headless Chromium, driven with real
// DevTools input events by playwright-core, against asst4-headless replaying the same events.
//
// Where to click is not written down here: it is found with the headless runner, which clicks a
// grid over the window (p, then a click, at every 4th pixel) and prints what each click picks.
// Each of robot1's parts is then clicked at the grid point deepest inside its region, so the test
// follows the robot when its shape changes. Both programs first zoom the sky camera out (a middle
// drag) until every part of robot1 is in view.
//
// What it proves, each against asst4-headless for the same events:
//  1. every part of robot1 and the sky, picked in the page, print the same `picked:` lines;
//  2. v cycles the eye as there (`eye:` lines);
//  3. an elbow drag leaves the same state (asst4-compare's default tolerances) and undo/redo too;
//  4. the canvas's screenshot, and the PNG that s downloads, match asst4-headless's frame
//     (asst4-compare, with the tolerance below), and so does the ID view (c) after a passive
//     motion, whose pick draws into the back buffer the canvas shows;
//  5. on a HiDPI canvas (devicePixelRatio 2, a 1024x1024 framebuffer under 512x512 CSS pixels)
//     the same clicks pick the same parts;
//  6. a bad page parameter is a clear error on the page, not a crash.
// Exit status: 0 passed, 1 failed, 77 Chromium cannot start here (ctest: skipped).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

const SKIP = 77;
const args = Object.fromEntries(
  process.argv.slice(2).map((a) => {
    const m = /^--([a-z-]+)=(.*)$/.exec(a);
    if (!m) die(`bad argument '${a}' (expected --name=value)`);
    return [m[1], m[2]];
  }),
);
for (const need of ['web', 'headless', 'compare', 'out', 'chromium'])
  if (!args[need]) die(`missing --${need}=...`);
const SIZE = 512;
const GRID = 4;  // pixels between the headless runner's grid clicks
// The canvas against asst4-headless's frame: Chromium draws with SwiftShader, the runner with
// llvmpipe. Both rasterise by GL's rules, but the two renderers can differ by a few codes in a
// lit colour and on an edge pixel; a pixel differs when a channel differs by more than 8 (the
// runner's own threshold). Measured here: 0.154% of the pixels (405: one column along two
// vertical edges that fall on pixel centres, and the ends of the arcball's lines), so 0.3% leaves
// room for a rounding flip and none for a missing part, pose or arcball (each is over 1%).
const IMAGE_MAX_FRACTION = '0.003';

function die(message) {
  console.error(`web_test: ${message}`);
  process.exit(1);
}
const failures = [];
function check(ok, what, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${!ok && detail ? `\n     ${detail}` : ''}`);
  if (!ok) failures.push(what);
}

fs.mkdirSync(args.out, { recursive: true });
const out = (name) => path.join(args.out, name);

// ---- asst4-headless: runs a script (a list of lines), returns its stdout lines.
function headless(name, lines, extra = []) {
  const script = out(`${name}.txt`);
  fs.writeFileSync(script, lines.join('\n') + '\n');
  const run = spawnSync(args.headless, ['--script', script, '--size', `${SIZE}x${SIZE}`, ...extra], {
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  if (run.status !== 0) die(`asst4-headless ${name} exited ${run.status}: ${run.stderr}`);
  return run.stdout.split('\n').filter((l) => l !== '');
}

// The app's own messages, in the order printed: what both programs must agree on.
const MESSAGE = /^(picking|picked|eye|mode|undo|redo|nothing to|reset|pose|screenshot:)/;
const messages = (lines) => lines.filter((l) => MESSAGE.test(l));

// ---- 1. Where robot1's parts are, from the headless runner's picks.
const state0Path = out('start.json');
headless('start', [], ['--state-out', state0Path]);
const state0 = JSON.parse(fs.readFileSync(state0Path, 'utf8'));
const parentOf = Object.fromEntries(state0.nodes.map((n) => [n.name, n.parent]));
const under = (name, root) => {
  for (let n = name; n; n = parentOf[n]) if (n === root) return true;
  return false;
};
// Every node of robot1 that a click can activate: the parents of its shapes.
const parts = [...new Set(state0.shapes.map((s) => s.parent).filter((p) => under(p, 'robot1')))].sort();
if (parts.length < 2) die(`the scene's robot1 has ${parts.length} part(s): ${parts}`);

// A grid of picks after `prefix`; returns label[row][col] (the picked name, or 'none').
function pickGrid(prefix) {
  const lines = [...prefix];
  const n = SIZE / GRID;
  for (let r = 0; r < n; ++r)
    for (let c = 0; c < n; ++c) lines.push('key p', `click left ${c * GRID + GRID / 2} ${r * GRID + GRID / 2}`);
  const picked = headless('grid', lines).filter((l) => l.startsWith('picked: '));
  if (picked.length !== n * n) die(`the grid printed ${picked.length} picks for ${n * n} clicks`);
  const labels = picked.map((l) => (l.startsWith('picked: none') ? 'none' : l.slice('picked: '.length)));
  return Array.from({ length: n }, (_, r) => labels.slice(r * n, (r + 1) * n));
}

// For each label, the grid point farthest (in grid steps, Chebyshev) from any other label or the
// window's edge: the most robust place to click it.
function deepestPoints(labels) {
  const n = labels.length;
  const best = {};
  for (let r = 0; r < n; ++r)
    for (let c = 0; c < n; ++c) {
      const label = labels[r][c];
      let depth = 0;
      grow: for (let d = 1; d < n; ++d) {
        for (let i = -d; i <= d; ++i)
          for (const [rr, cc] of [[r - d, c + i], [r + d, c + i], [r + i, c - d], [r + i, c + d]])
            if (rr < 0 || cc < 0 || rr >= n || cc >= n || labels[rr][cc] !== label) break grow;
        depth = d;
      }
      if (!best[label] || depth > best[label].depth)
        best[label] = { depth, x: c * GRID + GRID / 2, y: r * GRID + GRID / 2 };
    }
  return best;
}

let prefix = null;
let points = null;
for (const zoom of [0, 150, 200, 250, 300, 400]) {
  const candidate = zoom ? [`drag middle 256 ${256 + zoom / 2} 256 ${256 - zoom / 2}`] : [];
  const best = deepestPoints(pickGrid(candidate));
  if (parts.every((p) => best[p] && best[p].depth >= 1) && best.none && best.none.depth >= 1) {
    prefix = candidate;
    points = best;
    break;
  }
}
if (!prefix) die(`no zoom of the sky camera shows every part of robot1 (${parts.join(', ')}) two grid steps wide`);
console.log(`web_test: robot1's parts ${parts.join(', ')}; zoom ${JSON.stringify(prefix)}; clicks at ` +
  [...parts, 'none'].map((p) => `${p} (${points[p].x},${points[p].y})`).join(', '));

// ---- The events both programs get: the script for asst4-headless, the actions for the page.
// Each step: [script lines, async (page) => the same events].
const box = { x: 0, y: 0 };  // the canvas's top-left corner in the page, in CSS pixels
const steps = [];
const key = (k, scriptName = k) => steps.push([[`key ${scriptName}`], (page) => page.keyboard.press(k)]);
const click = (x, y) =>
  steps.push([[`move ${x} ${y}`, `click left ${x} ${y}`], (page) => page.mouse.click(box.x + x, box.y + y)]);
const drag = (button, from, to, n) => {
  const at = (k) => [Math.round(from[0] + ((to[0] - from[0]) * k) / n), Math.round(from[1] + ((to[1] - from[1]) * k) / n)];
  const lines = [`move ${from[0]} ${from[1]}`, `down ${button} ${from[0]} ${from[1]}`];
  for (let k = 1; k <= n; ++k) lines.push(`move ${at(k)[0]} ${at(k)[1]}`);
  lines.push(`up ${button} ${to[0]} ${to[1]}`);
  steps.push([lines, async (page) => {
    await page.mouse.move(box.x + from[0], box.y + from[1]);
    await page.mouse.down({ button });
    for (let k = 1; k <= n; ++k) await page.mouse.move(box.x + at(k)[0], box.y + at(k)[1]);
    await page.mouse.up({ button });
  }]);
};
const stateMark = (name) => steps.push([[`state ${out(`headless-${name}.json`)}`], async (page) => {
  fs.writeFileSync(out(`page-${name}.json`), await page.evaluate(() => Module.UTF8ToString(Module._asst4_state_json())));
}]);

for (const line of prefix) {
  const [, , x0, y0, x1, y1] = line.split(' ').map(Number);
  drag('middle', [x0, y0], [x1, y1], 8);
}
for (const p of [...parts, 'none']) {
  key('p');
  click(points[p].x, points[p].y);
}
key('v'); key('v'); key('v');
const elbow = parts.find((p) => /right-elbow$/.test(p)) || parts[parts.length - 1];
key('p');
click(points[elbow].x, points[elbow].y);
drag('left', [points[elbow].x, points[elbow].y], [points[elbow].x + 40, points[elbow].y - 30], 6);
stateMark('dragged');
key('Control+z', 'ctrl-z');
stateMark('undone');
key('Control+y', 'ctrl-y');
stateMark('redone');

const scriptLines = steps.flatMap(([lines]) => lines);
const headlessLines = headless('events', scriptLines, ['--screenshot', out('headless.png')]);
const headlessMessages = messages(headlessLines);

// ---- The page: a static server for the build folder, and Chromium.
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.data': 'application/octet-stream' };
const server = http.createServer((req, res) => {
  const name = path.basename(decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname));
  const file = path.join(args.web, name);
  if (!types[path.extname(name)] || !fs.existsSync(file)) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(name)], 'Cache-Control': 'no-store' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  die(`cannot load playwright-core (tests/web/web_test.sh installs it): ${e.message}`);
}
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'asst4-chromium-'));
let context;
try {
  // A persistent context is the one way to give Chromium its own fresh --user-data-dir.
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: args.chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
    viewport: { width: 1100, height: 800 },
    deviceScaleFactor: 1,
    acceptDownloads: true,
    timeout: 60000,
  });
} catch (e) {
  console.error(`web_test: SKIP: Chromium (${args.chromium}) cannot start here: ${e.message.split('\n')[0]}`);
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
  process.exit(SKIP);
}

async function openPage(query, scale) {
  const page = scale === 1 ? context.pages()[0] || (await context.newPage()) : await context.newPage();
  if (scale !== 1) {
    const session = await context.newCDPSession(page);
    await session.send('Emulation.setDeviceMetricsOverride', { width: 1100, height: 800, deviceScaleFactor: scale, mobile: false });
  }
  const log = [];
  page.on('console', (m) => log.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => log.push({ type: 'pageerror', text: e.message }));
  await page.goto(`${origin}/asst4.html${query}`);
  return { page, log };
}

async function ready(page) {
  await page.waitForFunction(() => window.Module && (Module.asst4FirstFrameMs || Module.asst4Ended), null, { timeout: 60000 });
  const b = await page.locator('#canvas').boundingBox();
  box.x = b.x;
  box.y = b.y;
  return b;
}

// Waits until the page has printed `count` of the app's messages (console messages arrive after
// the events that caused them), then returns them.
async function pageMessages(page, log, count) {
  for (let i = 0; i < 100 && messages(log.map((m) => m.text)).length < count; ++i) await page.waitForTimeout(50);
  return messages(log.map((m) => m.text));
}
const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

function compare(kind, expected, seen, extra = []) {
  const run = spawnSync(args.compare, [...extra, expected, seen], { encoding: 'utf8' });
  return { ok: run.status === 0, text: (run.stdout + run.stderr).trim() };
}

try {
  // ---- 1-4: DPR 1.
  const { page, log } = await openPage('', 1);
  const b = await ready(page);
  check(b.width === SIZE && b.height === SIZE, `the canvas is ${SIZE}x${SIZE} CSS pixels`, JSON.stringify(b));
  const errors = log.filter((m) => m.type === 'error' || m.type === 'pageerror');
  check(errors.length === 0, 'the page starts without errors', errors.map((m) => m.text).join(' | '));
  for (const [, act] of steps) {
    await act(page);
  }
  const seen = await pageMessages(page, log, headlessMessages.length);
  const pickLines = (lines) => lines.filter((l) => l.startsWith('picked:'));
  const expectedPicks = [...parts, 'none'].map((p) => (p === 'none' ? 'picked: none (eye: sky)' : `picked: ${p}`));
  check(JSON.stringify(pickLines(headlessMessages).slice(0, expectedPicks.length)) === JSON.stringify(expectedPicks),
    `asst4-headless picks each of robot1's parts and the sky at the chosen points`, pickLines(headlessMessages).join(' | '));
  check(JSON.stringify(seen) === JSON.stringify(headlessMessages),
    `the page prints what asst4-headless prints for the same events (${headlessMessages.length} lines: picks, eyes, undo, redo)`,
    `page: ${seen.join(' | ')}\n     headless: ${headlessMessages.join(' | ')}`);
  for (const name of ['dragged', 'undone', 'redone']) {
    const r = compare('state', out(`headless-${name}.json`), out(`page-${name}.json`));
    check(r.ok, `the state after the elbow drag${name === 'dragged' ? '' : ' and ' + (name === 'undone' ? 'Ctrl-Z' : 'Ctrl-Z, Ctrl-Y')} matches asst4-headless's (asst4-compare's default tolerances)`, r.text);
  }
  const dragged = JSON.parse(fs.readFileSync(out('page-dragged.json'), 'utf8'));
  const start = state0.nodes.find((n) => n.name === elbow);
  const moved = dragged.nodes.find((n) => n.name === elbow);
  check(JSON.stringify(start.rbt.q) !== JSON.stringify(moved.rbt.q), `the drag turned ${elbow}`);

  await nextFrame(page);
  await page.locator('#canvas').screenshot({ path: out('page.png') });
  let r = compare('image', out('headless.png'), out('page.png'), ['--max-fraction', IMAGE_MAX_FRACTION, '--diff', out('page-diff.png')]);
  check(r.ok, `the canvas's screenshot matches asst4-headless's frame (asst4-compare --max-fraction ${IMAGE_MAX_FRACTION})`, r.text);
  console.log(`web_test: canvas vs headless: ${r.text}`);
  const download = page.waitForEvent('download', { timeout: 15000 });
  await page.keyboard.press('s');
  const file = await download;
  check(/^screenshot-\d+\.png$/.test(file.suggestedFilename()), `s downloads a screenshot (${file.suggestedFilename()})`);
  await file.saveAs(out('page-download.png'));
  r = compare('image', out('headless.png'), out('page-download.png'), ['--max-fraction', IMAGE_MAX_FRACTION]);
  check(r.ok, `the PNG s downloads matches asst4-headless's frame`, r.text);

  // The ID view (c) under a passive motion, which runs a pick into the back buffer: the canvas
  // still shows the ID frame the runner draws for the same events.
  await page.keyboard.press('c');
  await page.mouse.move(box.x + points[elbow].x, box.y + points[elbow].y);
  await nextFrame(page);
  await page.locator('#canvas').screenshot({ path: out('page-idview.png') });
  headless('idview', [...scriptLines, 'key c', `move ${points[elbow].x} ${points[elbow].y}`], ['--screenshot', out('headless-idview.png')]);
  r = compare('image', out('headless-idview.png'), out('page-idview.png'), ['--max-fraction', IMAGE_MAX_FRACTION]);
  check(r.ok, `the ID view (c) under a passive motion, whose pick draws into the back buffer, shows the runner's ID frame`, r.text);

  // ---- 5: HiDPI.
  const hi = await openPage('', 2);
  const hb = await ready(hi.page);
  const fb = await hi.page.evaluate(() => [Module.canvas.width, Module.canvas.height]);
  check(hb.width === SIZE && fb[0] === 2 * SIZE && fb[1] === 2 * SIZE,
    `with devicePixelRatio 2 the canvas is ${SIZE}x${SIZE} CSS pixels over a ${2 * SIZE}x${2 * SIZE} framebuffer`, `${JSON.stringify(hb)} ${fb}`);
  const pickSteps = steps.slice(0, prefix.length + 2 * (parts.length + 1));
  for (const [, act] of pickSteps) await act(hi.page);
  const expectedHi = headlessMessages.slice(0, 2 * (parts.length + 1));  // "picking: ..." and "picked: ..." per click
  const seenHi = await pageMessages(hi.page, hi.log, expectedHi.length);
  check(JSON.stringify(seenHi.slice(0, expectedHi.length)) === JSON.stringify(expectedHi),
    'on the HiDPI canvas the same clicks pick the same parts', `page: ${seenHi.join(' | ')}`);
  await hi.page.close();

  // ---- 6: bad input.
  const bad = await context.newPage();
  await bad.goto(`${origin}/asst4.html?crowd=lots`);
  await bad.waitForFunction(() => document.getElementById('status').textContent !== 'Loading...', null, { timeout: 60000 });
  const status = await bad.locator('#status').textContent();
  check(/crowd must be a number of robots, 1\.\.5000, got 'lots'/.test(status), 'a bad page parameter is a clear error on the page', status);
  await bad.close();
} finally {
  await context.close();
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}

console.log(`web_test: ${failures.length === 0 ? 'passed' : `${failures.length} check(s) failed: ${failures.join('; ')}`}`);
process.exit(failures.length === 0 ? 0 : 1);
