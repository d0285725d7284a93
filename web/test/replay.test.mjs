// The replay page in a real browser (Debian's chromium, headless, from file://): no console
// error; the arm moves between t = 0 and T/2 and when the slider moves; an empty or truncated
// series shows a message. Writes the screenshots (docs/replay.png is the README's).
//   node web/test/replay.test.mjs PAGE.html EMPTY.html OUTDIR   (TRUNCATED: PAGE cut in its data)
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';

const [page, empty, outdir] = process.argv.slice(2);
const fail = (m) => { console.error(`FAIL: ${m}`); process.exit(1); };
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

async function open(file) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const p = await ctx.newPage();
  const errors = [];
  p.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  p.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await p.goto('file://' + path.resolve(file));
  await p.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: 30000 });
  return { p, errors, ms: Date.now() - t0 };
}

// The arm's region: the first scene canvas, its pixels read back in the page (the renderer
// keeps its drawing buffer), and a screenshot of it.
async function scene(p, name) {
  const el = await p.$('.scene canvas');
  await el.screenshot({ path: path.join(outdir, name) });
  const data = await p.evaluate(() => {
    const c = document.querySelector('.scene canvas');
    const o = document.createElement('canvas');
    o.width = c.width; o.height = c.height;
    const g = o.getContext('2d');
    g.drawImage(c, 0, 0);
    return Array.from(g.getImageData(0, 0, o.width, o.height).data);
  });
  return { data };
}

function differs(a, b) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 30) n++;
  }
  return n;
}

function nonBlank(img) {
  const seen = new Set();
  for (let i = 0; i < img.data.length; i += 4 * 97) seen.add((img.data[i] >> 4) * 256 + (img.data[i + 1] >> 4) * 16 + (img.data[i + 2] >> 4));
  return seen.size;
}

fs.mkdirSync(outdir, { recursive: true });
// A page cut off halfway through its data, as a download or a full disk leaves it.
const bytes = fs.readFileSync(page);
const at = bytes.indexOf('id="replay-data"');
const truncated = path.join(outdir, 'truncated.html');
fs.writeFileSync(truncated, bytes.subarray(0, at + Math.floor((bytes.length - at) / 2)));
const { p, errors, ms } = await open(page);
if ((await p.evaluate(() => document.body.dataset.state)) !== 'ready') fail(`page not ready: ${await p.textContent('#message')}`);
const T = await p.evaluate(() => window.replay.duration);
const a = await scene(p, 'replay_t0.png');
await p.evaluate((t) => window.replay.show(t), T / 2);
const b = await scene(p, 'replay_half.png');
if (nonBlank(a) < 8 || nonBlank(b) < 8) fail('a blank scene');
const moved = differs(a, b);
if (moved < 200) fail(`the arm did not move between t = 0 and T/2 (${moved} pixels changed)`);
// The slider, as a user drags it.
const slider = await p.$('#slider');
const box = await slider.boundingBox();
await p.mouse.click(box.x + box.width * 0.9, box.y + box.height / 2);
const t = await p.evaluate(() => Number(document.body.dataset.t));
if (!(t > 0.8 * T)) fail(`the slider did not move the time (t = ${t})`);
const c = await scene(p, 'replay_slider.png');
if (differs(b, c) < 200) fail('moving the slider did not change the pose');
await p.screenshot({ path: path.join(outdir, 'replay.png') });
if (errors.length) fail(`console errors: ${errors.join(' | ')}`);
console.log(`replay: loaded in ${ms} ms, ${fs.statSync(page).size} bytes, T = ${T.toFixed(2)} s, ${moved} pixels moved`);
for (const [file, words] of [[empty, 'empty'], [truncated, 'truncated']]) {
  const o = await open(file);
  const msg = await o.p.textContent('#message');
  const shown = await o.p.isVisible('#message');
  if (!shown || !msg.includes(words)) fail(`${file}: no clear message (${msg})`);
  if (o.errors.length) fail(`${file}: console errors: ${o.errors.join(' | ')}`);
  console.log(`${path.basename(file)}: "${msg}"`);
}
await browser.close();
