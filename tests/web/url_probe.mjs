// One page load, its readouts and message (a probe for trying URL keys by hand):
//   node tests/web/url_probe.mjs SITE '?n=200'
import { launch, serve } from './harness.mjs';

const [site, query] = process.argv.slice(2);
const { server, url } = await serve(site);
const browser = await launch();
const page = await browser.newPage();
await page.goto(url + (query || ''));
await page.waitForFunction(() => window.vibropiston && (window.vibropiston.ready || window.vibropiston.fatal), { timeout: 60000 });
const r = await page.evaluate(() => JSON.parse(vibropiston.demo.readouts()));
const message = await page.$eval('#message', (e) => (e.hidden ? '' : e.textContent));
console.log(JSON.stringify({ scene: r.scene, message }));
await browser.close();
server.close();
