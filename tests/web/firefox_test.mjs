// The single-file page in Firefox: copied alone into an empty folder and opened as a file://
// URL in Debian's Firefox ESR, driven by puppeteer-core over WebDriver BiDi (it never downloads
// a browser). Firefox runs windowed, in the X display the caller gives it (tests/web/run_firefox.sh
// starts its own Xvfb): headless Firefox offers no WebGL without a GPU, windowed it draws through
// Mesa's software GL, as on a desktop. The same checks as the Chromium suite's single-file part:
//   node tests/web/firefox_test.mjs SINGLE_FILE
// Each check prints "ok" or "FAIL: why"; the exit status is 1 if any failed.
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { checkSingleFile, puppeteer } from './harness.mjs';

const [single] = process.argv.slice(2);
if (!single) {
  console.error('usage: node firefox_test.mjs SINGLE_FILE');
  process.exit(2);
}
const firefoxPath = process.env.FIREFOX || '/usr/bin/firefox-esr';
let failures = 0;
function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
  if (!ok) ++failures;
}

const alone = mkdtempSync(path.join(tmpdir(), 'vibropiston-firefox-'));
copyFileSync(single, path.join(alone, 'vibropiston.html'));
const p = await puppeteer();
const browser = await p.launch({
  browser: 'firefox', executablePath: firefoxPath, headless: false,
  // no telemetry, updates or first-run pages: the test needs no network
  extraPrefsFirefox: { 'app.update.enabled': false, 'browser.shell.checkDefaultBrowser': false, 'datareporting.policy.dataSubmissionEnabled': false },
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  await checkSingleFile(page, `file://${alone}/vibropiston.html`, check, 'Firefox: ');
  // it draws: the canvas holds more than its background (the disks, the piston, the charts)
  const colours = await page.$eval('#scene', (c) => {
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let k = 0; k < px.length; k += 4 * 97) seen.add((px[k] << 16) | (px[k + 1] << 8) | px[k + 2]);
    return seen.size;
  });
  check('Firefox: the canvas draws (many colours, not a blank frame)', colours > 8, `${colours} colours sampled`);
  await page.close();
} catch (e) {
  check('the test ran to its end', false, e.stack || String(e));
} finally {
  await browser.close();
  rmSync(alone, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
