// Headless Chromium (Debian's, or $CHROMIUM) for the page tests, started as this machine's
// closed network needs, and a page opened from file:// until it is no longer loading.
import { chromium } from 'playwright-core';
import path from 'node:path';

export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

// The page, its console errors and the milliseconds it took to leave the "loading" state.
export async function open(browser, file, timeout = 30000) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const p = await ctx.newPage();
  const errors = [];
  p.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  p.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await p.goto('file://' + path.resolve(file));
  await p.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout });
  return { p, errors, ms: Date.now() - t0 };
}
