// The page's speed against the native program's, side by side (bench/web_speed.sh):
//   node bench/web_speed.mjs SITE_DIR NATIVE_RATE_BINARY [ROUNDS]   (SITE_DIR: the test build, site-test)
// Engine: the default scene's collisions/s, native and in headless Chromium, alternately;
// page: frames/s of the running page (1280x720 canvas, software WebGL), after the transient.
import { execFileSync } from 'node:child_process';
import { launch, serve } from '../tests/web/harness.mjs';

const [site, nativeRate, roundsText] = process.argv.slice(2);
const rounds = Number(roundsText || 5);
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const { server, url } = await serve(site);
const browser = await launch();
const page = await browser.newPage();
await page.setViewport({ width: 1720, height: 900 });
await page.goto(url);
await page.waitForFunction(() => window.vibropiston && window.vibropiston.ready, { timeout: 60000 });

const native = [], web = [];
for (let r = 0; r < rounds; ++r) {
  native.push(Number(execFileSync(nativeRate, ['2e6']).toString()));
  web.push(await page.evaluate(() => new vibropiston.module.TestHooks(vibropiston.demo).engine_rate(2e6)));
  console.log(`round ${r + 1}: native ${native[r].toFixed(0)}, browser ${web[r].toFixed(0)} collisions/s`);
}
await page.waitForFunction(() => vibropiston.last && !vibropiston.last.settling, { timeout: 120000 });
const fps = [];
for (let r = 0; r < 3; ++r) {
  const f0 = await page.evaluate(() => vibropiston.frames), t0 = Date.now();
  await sleep(5000);
  fps.push(((await page.evaluate(() => vibropiston.frames)) - f0) / ((Date.now() - t0) / 1000));
}
const shown = await page.evaluate(() => document.getElementById('rates').textContent);
await browser.close();
server.close();
const ratio = median(web) / median(native);
console.log(`engine, default scene: native ${median(native).toFixed(0)}, browser ${median(web).toFixed(0)} collisions/s (medians of ${rounds}): ratio ${ratio.toFixed(2)}`);
console.log(`page at 1280x720: ${fps.map((f) => f.toFixed(1)).join(', ')} frames/s (median ${median(fps).toFixed(1)}); the page reports "${shown}"`);
console.log(`csv,${median(native).toFixed(0)},${median(web).toFixed(0)},${ratio.toFixed(3)},${median(fps).toFixed(1)}`);
