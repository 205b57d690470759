// The page of two builds side by side, alternating (this machine is shared and noisy): frames/s
// at 1280x720 and the main thread's milliseconds per frame (the requestAnimationFrame callbacks
// timed), which shows headroom where both pages reach the display's 60 Hz cap.
//   node bench/web_page_ab.mjs SITE_A SITE_B [ROUNDS]   (SITE: a built page folder, e.g. build/web/site
//   and the same of another revision built by web/build.sh in a worktree)
import { launch, serve } from '../tests/web/harness.mjs';

const sites = process.argv.slice(2, 4), rounds = Number(process.argv[4] || 3);
if (sites.length !== 2) {
  console.error('usage: node bench/web_page_ab.mjs SITE_A SITE_B [ROUNDS]');
  process.exit(2);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const res = sites.map(() => ({ fps: [], ms: [] }));
const browser = await launch();
for (let r = 0; r < rounds; ++r) for (let s = 0; s < sites.length; ++s) {
  const { server, url } = await serve(sites[s]);
  const page = await browser.newPage();
  await page.setViewport({ width: 1720, height: 900 });
  await page.evaluateOnNewDocument(() => {
    window.__work = 0; window.__calls = 0;
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) => raf((t) => { const t0 = performance.now(); cb(t); window.__work += performance.now() - t0; ++window.__calls; });
  });
  await page.goto(url);
  await page.waitForFunction(() => window.vibropiston && window.vibropiston.ready, { timeout: 60000 });
  await sleep(25000);  // past the default scene's transient at 50 per second (as after 25 s)
  const a = await page.evaluate(() => [vibropiston.frames, window.__work, window.__calls]); const t0 = Date.now();
  await sleep(10000);
  const b = await page.evaluate(() => [vibropiston.frames, window.__work, window.__calls]);
  res[s].fps.push((b[0] - a[0]) / ((Date.now() - t0) / 1000));
  res[s].ms.push((b[1] - a[1]) / (b[2] - a[2]));
  console.log(`round ${r + 1} ${sites[s]}: ${res[s].fps.at(-1).toFixed(1)} frames/s, ${res[s].ms.at(-1).toFixed(2)} ms per frame`);
  await page.close(); server.close();
}
await browser.close();
sites.forEach((s, k) => console.log(`${s}: median ${median(res[k].fps).toFixed(1)} frames/s, ${median(res[k].ms).toFixed(2)} ms of main thread per frame`));
