// The time each replay page takes to open in headless Chromium (from file://, until it is
// ready, its meshes drawn) and its console errors:
//   node web/test/page_load.mjs PAGE.html ...   → one line per page: file, bytes, ms, errors
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let bad = 0;
for (const file of process.argv.slice(2)) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const p = await ctx.newPage();
  const errors = [];
  p.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  p.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await p.goto('file://' + path.resolve(file));
  await p.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: 60000 });
  const ms = Date.now() - t0;
  const state = await p.evaluate(() => document.body.dataset.state);
  if (state !== 'ready' || errors.length) bad++;
  await (await p.$('.scene canvas')).screenshot({ path: file.replace(/\.html$/, '.png') });
  console.log(`${file}\t${fs.statSync(file).size}\t${ms}\t${state}\t${errors.join(' | ')}`);
  await ctx.close();
}
await browser.close();
process.exit(bad ? 1 : 0);
