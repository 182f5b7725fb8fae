// The browser build's size and speed (bench/README.md, "The browser build"), in one run: the
// page's bytes, the time from navigation to its first frame in headless Chromium, and a frame's
// cost at N robots against the desktop build's (asst4-headless --crowd N --frames F), measured in
// turn, page and desktop, so both see the same machine load. Run by bench/web_bench.sh, which
// gives it playwright-core; it prints, and asserts nothing.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(process.argv.slice(2).map((a) => a.replace(/^--/, '').split('=')));
const web = args.web, crowd = Number(args.crowd || 1000), frames = Number(args.frames || 20);
const runs = Number(args.runs || 5), rounds = Number(args.rounds || 3);

// ---- Bytes.
let total = 0, totalGzip = 0;
for (const name of ['asst4.wasm', 'asst4.js', 'asst4.data', 'asst4.html']) {
  const bytes = fs.readFileSync(path.join(web, name));
  const gz = zlib.gzipSync(bytes, { level: 9 }).length;
  if (name !== 'asst4.html') { total += bytes.length; totalGzip += gz; }
  console.log(`bytes: ${name.padEnd(11)} ${String(bytes.length).padStart(8)} (gzip -9: ${gz})`);
}
console.log(`bytes: wasm + js + data ${total} (${(total / 1048576).toFixed(2)} MiB; gzip -9: ${totalGzip})`);

// ---- The page, served on 127.0.0.1.
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.data': 'application/octet-stream' };
const server = http.createServer((req, res) => {
  const name = path.basename(new URL(req.url, 'http://127.0.0.1').pathname);
  const file = path.join(web, name);
  if (!types[path.extname(name)] || !fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'Content-Type': types[path.extname(name)], 'Cache-Control': 'no-store' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;
// launch() gives Chromium a new empty --user-data-dir of its own; each run a new context (no cache).
const browser = await chromium.launch({
  executablePath: args.chromium || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync'],
});
async function load(query, until) {
  const context = await browser.newContext({ viewport: { width: 1100, height: 800 } });
  const page = await context.newPage();
  await page.goto(`${origin}/asst4.html${query}`);
  await page.waitForFunction(until, null, { timeout: 600000 });
  const result = await page.evaluate(() => ({ first: Module.asst4FirstFrameMs, frames: Module.asst4Frames }));
  await context.close();
  return result;
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const firsts = [];
for (let i = 0; i < runs; ++i) firsts.push((await load('', () => window.Module && Module.asst4FirstFrameMs)).first);
console.log(`first frame (default scene, 512x512): median ${median(firsts).toFixed(0)} ms after navigation ` +
  `(${runs} loads: ${firsts.map((t) => t.toFixed(0)).join(', ')} ms)`);

// ---- A frame at `crowd` robots: page and desktop in turn.
const ratios = [];
for (let round = 1; round <= rounds; ++round) {
  const page = (await load(`?crowd=${crowd}&frames=${frames}`, () => window.Module && Module.asst4Frames)).frames.meanMs;
  const run = spawnSync(args.headless, ['--crowd', String(crowd), '--frames', String(frames)], { encoding: 'utf8' });
  const m = /mean ([0-9.]+) ms\/frame \((.*)\)\s*$/m.exec(run.stderr);
  if (!m) throw new Error(`asst4-headless printed no frame time: ${run.stderr}`);
  const desktop = Number(m[1]);
  ratios.push(page / desktop);
  console.log(`round ${round}: ${crowd} robots, ${frames} frames: page ${page.toFixed(1)} ms/frame (SwiftShader), ` +
    `desktop ${desktop.toFixed(1)} ms/frame (${m[2]}), page/desktop ${(page / desktop).toFixed(2)}`);
}
console.log(`frame cost at ${crowd} robots, page/desktop: median ${median(ratios).toFixed(2)} of ${rounds} rounds`);
await browser.close();
server.close();
