// Open a URL in headless Chromium (Debian's, not a downloaded one) and save a screenshot.
// Usage: node screenshot.mjs URL OUT.png [WAIT_MS]
import { chromium } from 'playwright-core';

const [, , url, out, waitMs = '15000'] = process.argv;
if (!url || !out) {
  console.error('usage: node screenshot.mjs URL OUT.png [WAIT_MS]');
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
  page.on('console', (m) => { if (m.type() === 'error') console.error('[page]', m.text()); });
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  // the viewer needs real seconds after load before the recording shows
  await page.waitForTimeout(Number(waitMs));
  await page.screenshot({ path: out });
} finally {
  await browser.close();
}
