// Open a URL in headless Chromium (Debian's, not a downloaded one) and save a screenshot.
// Usage: node screenshot.mjs URL OUT.png [WAIT_MS] [MAX_WAIT_MS]
//
// The viewer needs real seconds after load before the recording shows, and more while it is
// still taking the recording in (on a busy machine, a plot's axes fitted to half of it): after
// WAIT_MS the page is shot every STEP_MS until two shots in a row are the same picture, or
// MAX_WAIT_MS have passed (then the last shot is kept, with a warning).
import { writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';

const [, , url, out, waitMs = '15000', maxWaitMs = '90000'] = process.argv;
const STEP_MS = 2000;
// the viewer's own server and the recording's: anything else is off this machine
const LOCAL = /^(https?:\/\/(127\.0\.0\.1|localhost)(:\d+)?\/|data:|blob:)/;
// a screenshot waits for the page's fonts and a frame; on a loaded machine that can take
// longer than Playwright's default 30 s, and MAX_WAIT_MS bounds the whole wait anyway
const SHOT = { timeout: Math.max(Number(maxWaitMs), 30000) };
if (!url || !out) {
  console.error('usage: node screenshot.mjs URL OUT.png [WAIT_MS] [MAX_WAIT_MS]');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  headless: true,
  // no GPU here: the viewer falls back to WebGL on Chromium's software renderer
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  // the first line of each error (offline, the viewer's font and analytics fetches fail)
  page.on('console', (m) => { if (m.type() === 'error') console.error('[page]', m.text().split('\n')[0]); });
  // offline, a request to another host (the viewer's fonts, analytics) fails at once here,
  // rather than on a DNS lookup that a busy machine makes slow enough to stall a screenshot
  await page.route((u) => !LOCAL.test(u.href), (route) => route.abort());
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  await page.waitForTimeout(Number(waitMs));
  const end = Date.now() + Math.max(Number(maxWaitMs) - Number(waitMs), 0);
  let shot = await page.screenshot(SHOT);
  for (;;) {
    await page.waitForTimeout(STEP_MS);
    const next = await page.screenshot(SHOT);
    if (next.equals(shot)) break;
    shot = next;
    if (Date.now() > end) {
      console.error(`screenshot.mjs: the page still changed after ${maxWaitMs} ms; keeping the last shot`);
      break;
    }
  }
  writeFileSync(out, shot);
} finally {
  await browser.close();
}
