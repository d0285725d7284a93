// The replay page in a real browser (Debian's chromium, headless, from file://): no console
// error; the arm moves between t = 0 and T/2 and when the slider moves; an empty or truncated
// series shows a message. Writes the screenshots (docs/replay.png is the README's).
//   node web/test/replay.test.mjs PAGE.html EMPTY.html OUTDIR [INDEX.html | REPORT.md | MESHED.html ...]
// (TRUNCATED: PAGE cut in its data.) Each MESHED.html (`run --html` of an arm with mesh files):
// ready, its meshes drawn, no console error (meshed.png). Each INDEX.html (of `study --html`, `reproduce --html`):
// every page it links opens ready, with no console error, its script shared beside it; each
// REPORT.md: every replay it links exists and opens so.
import fs from 'node:fs';
import path from 'node:path';
import { launch, open as openIn } from './browser.mjs';

const [page, empty, outdir, ...more] = process.argv.slice(2);
const fail = (m) => { console.error(`FAIL: ${m}`); process.exit(1); };
const browser = await launch();
const open = (file) => openIn(browser, file);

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
// The pages of a study or a reproduction, from their index or from the report: two at a time
// (the machine's two cores).
async function linked(file, hrefs) {
  const dir = path.dirname(file);
  if (!hrefs.length) fail(`${file}: links no replay`);
  let slowest = 0;
  const queue = hrefs.filter((href) => {
    const target = path.join(dir, href);
    if (!fs.existsSync(target)) fail(`${file}: links ${href}, which does not exist`);
    return !href.endsWith('index.html');
  });
  async function worker() {
    while (queue.length) {
      const target = path.join(dir, queue.shift());
      const o = await open(target);
      const state = await o.p.evaluate(() => document.body.dataset.state);
      if (state !== 'ready') fail(`${target}: not ready (${state}): ${await o.p.evaluate(() => document.getElementById('message')?.textContent)}`);
      if (o.errors.length) fail(`${target}: console errors: ${o.errors.join(' | ')}`);
      slowest = Math.max(slowest, o.ms);
      await o.p.context().close();
    }
  }
  await Promise.all([worker(), worker()]);
  console.log(`${file}: ${hrefs.length} linked replays open, the slowest in ${slowest} ms`);
}
for (const file of more) {
  // A page of an arm with meshes (run --html): they load, are drawn, and nothing complains.
  if (file.endsWith('.html') && !file.endsWith('index.html')) {
    const o = await open(file);
    const state = await o.p.evaluate(() => document.body.dataset.state);
    if (state !== 'ready') fail(`${file}: not ready (${state}): ${await o.p.textContent('#message')}`);
    const meshes = await o.p.evaluate(() => {
      const d = JSON.parse(document.getElementById('replay-data').textContent);
      return d.traces[0].shapes.filter((k) => k.kind === 'mesh').length;
    });
    if (!meshes) fail(`${file}: draws no mesh`);
    const img = await scene(o.p, 'meshed.png');
    if (nonBlank(img) < 8) fail(`${file}: a blank scene`);
    if (o.errors.length) fail(`${file}: console errors: ${o.errors.join(' | ')}`);
    console.log(`${file}: ${meshes} meshes drawn, loaded in ${o.ms} ms, ${fs.statSync(file).size} bytes`);
    await o.p.context().close();
    continue;
  }
  if (file.endsWith('.md')) {
    const text = fs.readFileSync(file, 'utf8');
    const hrefs = [...new Set([...text.matchAll(/\]\((replays\/[^)]+\.html)\)/g)].map((m) => m[1]))];
    await linked(file, hrefs);
    continue;
  }
  const o = await open(file);
  const hrefs = await o.p.$$eval('a[href]', (as) => as.map((a) => a.getAttribute('href')));
  if (o.errors.length) fail(`${file}: console errors: ${o.errors.join(' | ')}`);
  await o.p.screenshot({ path: path.join(outdir, path.basename(path.dirname(path.dirname(file))) + '-index.png') });
  // A click, as a user opens one.
  await o.p.click('a[href]');
  await o.p.waitForFunction(() => document.body && document.body.dataset.state && document.body.dataset.state !== 'loading', null, { timeout: 30000 });
  if ((await o.p.evaluate(() => document.body.dataset.state)) !== 'ready') fail(`${file}: the first link's page is not ready`);
  await o.p.screenshot({ path: path.join(outdir, path.basename(path.dirname(path.dirname(file))) + '-first.png') });
  await o.p.context().close();
  await linked(file, hrefs);
}
// A page of a directory whose shared script is missing says so.
if (more.some((f) => f.endsWith('index.html'))) {
  const lone = path.join(outdir, 'lone');
  fs.mkdirSync(lone, { recursive: true });
  const first = more.find((f) => f.endsWith('index.html'));
  const o0 = await open(first);
  const href = await o0.p.getAttribute('a[href]', 'href');
  await o0.p.context().close();
  fs.copyFileSync(path.join(path.dirname(first), href), path.join(lone, 'page.html'));
  const o = await open(path.join(lone, 'page.html'));
  const msg = await o.p.textContent('#message');
  if (!(await o.p.isVisible('#message')) || !msg.includes('missing')) fail(`a page without its script shows no clear message (${msg})`);
  console.log(`a page without replay.js: "${msg}"`);
}
await browser.close();
