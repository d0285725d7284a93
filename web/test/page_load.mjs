// The time each replay page takes to open in headless Chromium (from file://, until it is
// ready, its meshes drawn) and its console errors:
//   node web/test/page_load.mjs PAGE.html ...   → one line per page: file, bytes, ms, errors
import fs from 'node:fs';
import { launch, open } from './browser.mjs';

const browser = await launch();
let bad = 0;
for (const file of process.argv.slice(2)) {
  const { p, errors, ms } = await open(browser, file, 60000);
  const state = await p.evaluate(() => document.body.dataset.state);
  if (state !== 'ready' || errors.length) bad++;
  await (await p.$('.scene canvas')).screenshot({ path: file.replace(/\.html$/, '.png') });
  console.log(`${file}\t${fs.statSync(file).size}\t${ms}\t${state}\t${errors.join(' | ')}`);
  await p.context().close();
}
await browser.close();
process.exit(bad ? 1 : 0);
