// What the page's tests share: a static server on 127.0.0.1 for the built folder, and Debian's
// Chromium, headless with its software WebGL (SwiftShader), driven by puppeteer-core from
// web/node_modules (which never downloads a browser).
import { createRequire } from 'node:module';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const here = path.dirname(new URL(import.meta.url).pathname);
const root = path.resolve(here, '../..');

// axe-core's browser script (the accessibility rules), from web/node_modules.
export async function axeSource() {
  const require = createRequire(path.join(root, 'web/package.json'));
  return readFile(require.resolve('axe-core/axe.min.js'), 'utf8');
}

export async function puppeteer() {
  const require = createRequire(path.join(root, 'web/package.json'));
  return (await import(require.resolve('puppeteer-core'))).default;
}

const types = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json',
};

// Serves `dir` (no listing, nothing outside it); resolves to { server, url }.
export function serve(folder, extra = {}) {
  const dir = path.resolve(folder);
  const server = createServer(async (req, res) => {
    const name = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (extra[name] !== undefined) {
      res.writeHead(200, { 'content-type': types[path.extname(name)] || 'application/octet-stream' });
      res.end(extra[name]);
      return;
    }
    const file = path.join(dir, name === '/' ? 'index.html' : name);
    if (!file.startsWith(dir)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({ server, url: `http://127.0.0.1:${server.address().port}/` })));
}

export const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

export async function launch() {
  const p = await puppeteer();
  return p.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-gpu-sandbox', '--no-first-run', '--disable-background-timer-throttling',
      '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows', '--disable-extensions',
      '--disable-component-extensions-with-background-pages', '--mute-audio', '--disable-default-apps',
      '--disable-features=Translate,MediaRouter,OptimizationHints'],
  });
}

// The single file's checks in a fresh page of any browser: opened from disk as `fileUrl`, it
// shows its readouts, they update, no console error, no message. `label` prefixes each check.
export async function checkSingleFile(page, fileUrl, check, label) {
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(fileUrl);
  const tau = () => page.$eval('#readouts', (t) => parseFloat((t.innerText.match(/collisions per particle\)\s+([0-9.e+]+)/) || [])[1]));
  await page.waitForFunction(() => /L\*/.test(document.getElementById('readouts').innerText), { timeout: 120000 });
  const first = await tau();
  await new Promise((r) => setTimeout(r, 3000));
  const later = await tau();
  check(`${label}the single file opens from disk, alone: it runs and its readouts update`, later > first, `tau ${first} -> ${later}`);
  check(`${label}the single file: no console error`, errors.length === 0, errors.join(' | '));
  check(`${label}the single file: no message shown`, await page.$eval('#message', (m) => m.hidden));
}

// The page at `url` in a new tab of `browser`, ready (its module loaded, or its fatal message
// shown), at `width` x `height`, its browser's languages `languages` if given; with the console
// errors it logs.
export async function openReady(browser, url, { width = 1720, height = 900, languages = null } = {}) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  if (languages)
    await page.evaluateOnNewDocument((l) => {
      Object.defineProperty(navigator, 'languages', { get: () => l });
      Object.defineProperty(navigator, 'language', { get: () => l[0] });
    }, languages);
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.vibropiston && (window.vibropiston.ready || window.vibropiston.fatal), { timeout: 60000 });
  return { page, errors };
}

// A test's checks: `check(what, ok, detail)` prints one line each; `finish()` prints the
// count and exits with it.
export function checks() {
  let failures = 0;
  return {
    check(what, ok, detail = '') {
      console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
      if (!ok) ++failures;
    },
    finish() {
      console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
      process.exit(failures ? 1 : 0);
    },
  };
}
