// The page's picture for the README: the served folder in headless Chromium at 1280x720 (the
// page at its default state after a while), saved as a PNG.
//   node bench/web_screenshot.mjs SITE_DIR OUT.png [SECONDS [WIDTHxHEIGHT [QUERY]]]   (default 1280x900)
// A width under 600 is a phone (touch, the whole page's length in the picture).
import { launch, serve } from '../tests/web/harness.mjs';

const [site, out, seconds = '25', size = '1280x900', query = ''] = process.argv.slice(2);
const [width, height] = size.split('x').map(Number);
if (!site || !out) {
  console.error('usage: node bench/web_screenshot.mjs SITE_DIR OUT.png [SECONDS]');
  process.exit(2);
}
const { server, url } = await serve(site);
const browser = await launch();
try {
  const page = await browser.newPage();
  await page.setViewport({ width, height, isMobile: width < 600, hasTouch: width < 600 });
  await page.goto(url + query);
  await page.waitForFunction(() => window.vibropiston && vibropiston.ready === true, { timeout: 60000 });
  await new Promise((r) => setTimeout(r, Number(seconds) * 1000));
  await page.screenshot({ path: out, fullPage: width < 600 });
} finally {
  await browser.close();
  server.close();
}
