// The browser demo in Debian's Chromium (headless, software WebGL), served from 127.0.0.1:
//   node tests/web/page_test.mjs SITE_DIR STATE_TOOL
// Each check prints "ok" or "FAIL: why"; the exit status is 1 if any failed.
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { axeSource, checkSingleFile, launch, serve } from './harness.mjs';

const [site, stateTool, renderTool] = process.argv.slice(2);  // (renderTool: only with the native renderer)
if (!site || !stateTool) {
  console.error('usage: node page_test.mjs SITE_DIR STATE_TOOL');
  process.exit(2);
}

// ---- the native state for the bit-for-bit check -------------------------------------------
const scratch = mkdtempSync(path.join(tmpdir(), 'vibropiston-web-'));
const stateFile = path.join(scratch, 'state.json');
const EVENTS = 100000;
execFileSync(stateTool, ['write', stateFile, '50000']);
const nativeHash = execFileSync(stateTool, ['hash', stateFile, String(EVENTS)]).toString().trim();
// ... and from a seed alone: the random start (a Maxwellian) and the thermal wall's draws come
// from the engine's own sampler (+ - * / sqrt), so a seed means the same trajectory in both
const SEED_EVENTS = 1000000;
const seedScenes = { 'default scene, seed 3': ['seed=3'], 'thermal wall, seed 5': ['seed=5', 'wall=thermal', 'alpha=0.9'] };
const seedHashes = Object.fromEntries(Object.entries(seedScenes).map(([name, keys]) =>
  [name, execFileSync(stateTool, ['seed', '-', String(SEED_EVENTS), ...keys]).toString().trim()]));

// the same state drawn natively by the movie's renderer, as the page must draw it
const STILL = { width: 640, height: 360, events: 2000 };
const stills = {};
const extra = { '/test-state.json': readFileSync(stateFile, 'utf8') };
if (renderTool) {
  for (const mode of ['stretched', 'both']) {
    const png = path.join(scratch, `${mode}.png`);
    execFileSync(renderTool, [stateFile, String(STILL.events), String(STILL.width), String(STILL.height), mode, png]);
    extra[`/still-${mode}.png`] = readFileSync(png);
    stills[mode] = `still-${mode}.png`;
  }
}
const { server, url } = await serve(site, extra);
const browser = await launch();
let failures = 0;
function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
  if (!ok) ++failures;
}

// A page at `query`, ready; with the console errors it logs.
async function open(query = '') {
  const page = await browser.newPage();
  await page.setViewport({ width: 1720, height: 900 });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url + query);
  await page.waitForFunction(() => window.vibropiston && (window.vibropiston.ready || window.vibropiston.fatal), { timeout: 60000 });
  return { page, errors };
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const readouts = (page) => page.evaluate(() => JSON.parse(vibropiston.demo.readouts()));
// (from the engine itself: the page's last readouts may predate a change)
const untilSettled = (page, timeout = 60000) =>
  page.waitForFunction(() => {
    const r = JSON.parse(vibropiston.demo.readouts());
    return !r.settling && r.L_star !== null && r.tp_over_tl !== null;
  }, { timeout, polling: 100 });
// The canvas's pixels as an array of RGBA bytes (the drawing buffer is preserved).
const canvasPixels = (page) =>
  page.evaluate(() => {
    const scene = document.getElementById('scene');
    const c = document.createElement('canvas');
    c.width = scene.width;
    c.height = scene.height;
    const g = c.getContext('2d');
    g.drawImage(scene, 0, 0);
    return { width: c.width, height: c.height, data: Array.from(g.getImageData(0, 0, c.width, c.height).data) };
  });
// The layout of a fresh drawing of the (paused) state.
async function drawnLayout(page) {
  await page.evaluate(() => {
    vibropiston.dirty = true;
  });
  await sleep(300);
  return page.evaluate(() => JSON.parse(vibropiston.demo.layout()));
}

// The piston bright at its row and dark below it; every disk centre well inside the view lit.
async function checkPixels(page, layout, view, name, dots) {
  const img = await canvasPixels(page);
  const px = (x, y) => img.data.slice(4 * (y * img.width + x), 4 * (y * img.width + x) + 3);
  const bright = (p) => p[0] + p[1] + p[2];
  const v = view;
  const toX = (x) => Math.floor(v.x + ((x - v.x0) / (v.x1 - v.x0)) * v.w);
  const toY = (z) => v.y + v.h - Math.floor(((z - v.z0) / (v.z1 - v.z0)) * v.h);
  const pistonRow = toY(layout.piston_z);
  const probeX = Math.floor(v.x + 0.97 * v.w);  // (right of the stretched view's profile bars)
  const above = bright(px(probeX, pistonRow - 3)), below = bright(px(probeX, Math.min(v.y + v.h - 2, pistonRow + 40)));
  check(`the piston is drawn at its height in ${name}`, above > 500 && above > below + 200, `row ${pistonRow}: ${above} above, ${below} below`);
  const radius = dots ? 2 : (layout.diameter / 2) * v.pixels_per_unit;
  let seen = 0, lit = 0;
  for (const [x, z] of layout.disks) {
    const X = toX(x), Y = toY(z);
    if (X < v.x + radius + 2 || X > v.x + v.w - radius - 2 || Y < v.y + radius + 2 || Y > v.y + v.h - radius - 2) continue;
    ++seen;
    const p = px(X, Y);
    // a disk's colour from the speed map, not the column's grey-blue (or a profile bar's)
    if (bright(p) > 150 || Math.abs(p[0] - p[2]) > 40) ++lit;
  }
  check(`disks are drawn at their centres in ${name}`, (dots ? seen >= 10 : true) && lit >= 0.9 * seen, `${lit} of ${seen} centres lit`);
}

const canvasImage = (page) => page.evaluate(() => document.getElementById('scene').toDataURL('image/png'));

try {
  // ---- loads, draws, no console error ----------------------------------------------------
  {
    const { page, errors } = await open();
    check('the page loads the engine and draws', await page.evaluate(() => vibropiston.ready === true && !vibropiston.fatal));
    await page.waitForFunction(() => vibropiston.frames >= 60, { timeout: 60000 });
    check('no console error', errors.length === 0, errors.join(' | '));

    // disks and piston where the state puts them: pause, draw this state, read the pixels
    await page.keyboard.press('Space');
    const layout = await drawnLayout(page);
    check('the default scene is drawn in the stretched view', layout.mode === 'stretched', layout.mode);
    await checkPixels(page, layout, layout.stretched, 'the stretched view', true);
    await page.keyboard.press('v');  // auto -> stretched -> both: the true-aspect close-up
    await page.keyboard.press('v');
    const both = await drawnLayout(page);
    check('v goes to the true-aspect views', both.mode === 'both' && both.column.shown && both.closeup.shown, both.mode);
    await checkPixels(page, both, both.closeup, 'the close-up', false);

    // pausing freezes the canvas; resuming changes it
    const a = await canvasImage(page);
    await sleep(600);
    const b = await canvasImage(page);
    check('paused: two screenshots identical', a === b);
    await page.keyboard.press('Space');
    await sleep(600);
    check('resumed: the canvas changes', (await canvasImage(page)) !== b);

    // M/m = 1000 through the slider sinks the piston
    await untilSettled(page);
    const before = (await readouts(page)).L_star;
    await page.evaluate(() => {
      const s = document.getElementById('slider-mass_ratio');
      s.value = '1';
      s.dispatchEvent(new Event('change'));
    });
    const scene = (await readouts(page)).scene;
    check('the M/m slider sets M/m = 1000', scene.mass_ratio === 1000, `M/m ${scene.mass_ratio}`);
    await untilSettled(page, 120000);
    const after = (await readouts(page)).L_star;
    check('M/m = 1000 sinks the piston', after < 0.6 * before, `L* ${before.toFixed(3)} -> ${after.toFixed(3)}`);
    check('still no console error', errors.length === 0, errors.join(' | '));
    await page.close();
  }

  // ---- the URL ---------------------------------------------------------------------------
  {
    const { page } = await open('?preset=heavy&seed=3');
    const r = await readouts(page);
    check('a URL preset applies', r.scene.mass_ratio === 150 && r.scene.seed === 3, `M/m ${r.scene.mass_ratio}, seed ${r.scene.seed}`);
    check('the preset menu shows it', (await page.$eval('#preset', (e) => e.value)) === 'heavy');
    // no readout before the transient has passed (2000 collisions per particle)
    const start = r.tau;
    const trace = await page.evaluate(async () => {
      const out = [];
      while (out.length < 2000) {
        await new Promise(requestAnimationFrame);
        const r = vibropiston.last;
        if (!r) continue;
        const text = document.getElementById('readouts').textContent;
        out.push({ tau: r.tau, settling: r.settling, shown: text.includes('L*') || text.includes('T_P/T_L') });
        if (!r.settling) break;
      }
      return out;
    });
    const transientEnd = start + r.settling_left;  // the preset's transient, 2000 collisions per particle
    const early = trace.filter((t) => t.shown && (t.settling || t.tau < transientEnd));
    const last = trace[trace.length - 1];
    check('heavy: settling at first', r.settling && transientEnd >= 2000, `${r.settling_left.toFixed(0)} to go at tau ${start.toFixed(0)}`);
    check('heavy: no readout before the transient has passed', early.length === 0 && !last.settling && last.tau >= transientEnd,
      `${early.length} early, readouts from tau ${last.tau.toFixed(0)}, transient to ${transientEnd.toFixed(0)}`);
    await page.close();
  }
  {
    // the equilibrium preset from the menu: T_P/T_L within 3 SE of 1 once the readouts are shown
    // (its error shows after some thousand collisions per particle: full speed)
    const { page } = await open('?speed=2000');
    await page.select('#preset', 'equilibrium');
    const start = await readouts(page);
    check('equilibrium: settling at first', start.settling && start.scene.wall === 'thermal', start.scene.wall);
    await page.waitForFunction(() => {
      const r = JSON.parse(vibropiston.demo.readouts());
      return r.tp_over_tl_error !== null && r.tau - r.restart_tau >= 1500;
    }, { timeout: 240000, polling: 200 });
    const r = await readouts(page);
    const text = await page.$eval('#readouts', (e) => e.textContent);
    check('equilibrium: T_P/T_L within 3 SE of 1', Math.abs(r.tp_over_tl - 1) < 3 * r.tp_over_tl_error,
      `${r.tp_over_tl.toFixed(3)} +- ${r.tp_over_tl_error.toFixed(3)} after ${(r.tau - r.restart_tau).toFixed(0)} collisions per particle`);
    check('equilibrium: the readout shows its error', text.includes('±'));
    await page.close();
  }
  {
    const { page } = await open('?mass_ratio=-5&colour=3&speed=1e9');
    const text = await page.$eval('#message', (e) => (e.hidden ? '' : e.textContent));
    const r = await readouts(page);
    check('an out-of-range URL value shows its message', /'mass_ratio'.*range/.test(text) && r.scene.mass_ratio === 60, text.replaceAll('\n', ' | '));
    check('an unknown URL key shows its message', /'colour' is unknown/.test(text));
    check("a page key's range is named", /'speed' = 1e9 is out of range: 1 to 2000/.test(text));
    await page.close();
  }
  {
    // the class's data: the CSV holds what the readouts showed (issue 39)
    const { page } = await open('?speed=2000');
    await new Promise((r) => setTimeout(r, 5000));
    await page.evaluate(() => {
      vibropiston.paused = true;
    });
    await new Promise((r) => setTimeout(r, 400));
    const data = await page.evaluate(() => {
      const csv = vibropiston.data.readoutsCsv().trim().split('\n').map((l) => l.split(','));
      const cells = [...document.querySelectorAll('#readouts tr')].map((tr) => [...tr.children].map((td) => td.textContent));
      const screen = Object.fromEntries(cells);
      return { csv, screen, last: vibropiston.last };
    });
    const [header, ...rows] = data.csv;
    const lastRow = Object.fromEntries(header.map((k, i) => [k, rows[rows.length - 1]?.[i]]));
    const shownL = parseFloat((data.screen['L*'] || '').split('±')[0]);
    const csvL = Number(lastRow.L_star);
    const decimals = ((data.screen['L*'] || '').split('±')[0].trim().split('.')[1] || '').length;
    check('Download data: the CSV has a column per readout and error, a row per update', header[0] === 'tau' && header.includes('L_star') && header.includes('L_star_error') && header.includes('tp_over_tl_error') && rows.length > 5,
      `${header.length} columns, ${rows.length} rows`);
    const pell = await page.evaluate(async () => {
      const { ClassData } = await import('./class_data.js');
      const r = JSON.parse(vibropiston.demo.readouts());
      const lines = ClassData.histogramCsv(r).trim().split('\n');
      const rows = lines.slice(1).map((l) => l.split(',').map(Number));
      const width = rows.length > 1 ? rows[1][0] - rows[0][0] : NaN;
      return { header: lines[0], bins: rows.length, n: r.hist_ell.length, mass: rows.reduce((a, row) => a + row[1] * width, 0) };
    });
    check('Download data: P(ell) a row per bin, its density summing to about 1 over the range', pell.header === 'ell,P_ell,gaussian' && pell.bins === pell.n && Math.abs(pell.mass - 1) < 0.02,
      JSON.stringify(pell));
    check('Download data: its last row is what the readouts show', Number(lastRow.tau) === data.last.tau && Number.isFinite(csvL) && Math.abs(csvL - shownL) <= 0.5 * 10 ** -decimals + 1e-12,
      `CSV L* ${csvL}, on screen ${data.screen['L*']}`);
    await page.close();
  }
  {
    // accessibility: axe-core's rules (WCAG 2 A and AA: labels, contrast, roles, ...) over the
    // default page, a lesson, and the phone layout: no violation (issue 39)
    const axe = await axeSource();
    for (const [query, width, height, what] of [['', 1280, 800, 'the default page'], ['?lesson=2', 1280, 800, 'a lesson'], ['', 390, 844, 'the phone layout']]) {
      const { page } = await open(query);
      await page.setViewport({ width, height });
      await page.evaluate(axe);
      const violations = await page.evaluate(async () =>
        (await axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } })).violations.map((v) => `${v.id} (${v.nodes.length})`));
      check(`axe-core: no accessibility violation in ${what}`, violations.length === 0, violations.join(', '));
      await page.close();
    }
  }
  {
    // keyboard: every control is reached by Tab and shows its focus (issue 39)
    const { page } = await open('');
    const result = await page.evaluate(() => {
      const controls = [...document.querySelectorAll('#side button, #side select, #side input')].filter((e) => e.getClientRects().length > 0);
      return { count: controls.length, ids: controls.map((e) => e.id || e.textContent) };
    });
    const reached = new Set();
    let outlined = 0;
    for (let k = 0; k < result.count + 10; ++k) {
      await page.keyboard.press('Tab');
      const f = await page.evaluate(() => {
        const e = document.activeElement;
        return e && e !== document.body ? { id: e.id || e.textContent, outline: parseFloat(getComputedStyle(e).outlineWidth) } : null;
      });
      if (f && !reached.has(f.id)) {
        reached.add(f.id);
        outlined += f.outline > 0;
      }
    }
    const missing = result.ids.filter((id) => !reached.has(id));
    check('keyboard: Tab reaches every control of the side panel, each with a visible focus', missing.length === 0 && outlined >= result.count,
      `${reached.size} reached of ${result.count}, ${outlined} outlined; missing: ${missing.join(', ')}`);
    await page.close();
  }
  {
    // the scene in words for a screen reader: a polite live region, now on the d key
    const { page } = await open('?speed=2000');
    await new Promise((r) => setTimeout(r, 4000));
    // paused first: a readout landing between the key and the read would change L* under the check
    await page.evaluate(() => {
      vibropiston.paused = true;
    });
    await new Promise((r) => setTimeout(r, 400));
    await page.evaluate(() => document.getElementById('scene-description').textContent = '');
    await page.focus('#scene');
    await page.keyboard.press('d');
    const described = await page.evaluate(() => {
      const e = document.getElementById('scene-description');
      return { text: e.textContent, live: e.getAttribute('aria-live'), L: vibropiston.last.text.L_star };
    });
    check('d describes the scene in a polite live region: the height, L* with its error, the histogram in words',
      described.live === 'polite' && /The piston is at height/.test(described.text) && described.text.includes(`L* is ${described.L}`) && /histogram of its excursions is/.test(described.text),
      described.text.slice(0, 160));
    await page.close();
  }
  {
    // a system that asks for reduced motion: the page starts still, and says how to run it
    const pageRM = await browser.newPage();
    await pageRM.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    await pageRM.goto(url);
    await pageRM.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    const state = await pageRM.evaluate(() => ({ paused: vibropiston.paused, message: document.getElementById('message').textContent }));
    check('prefers-reduced-motion: the page starts paused and says why', state.paused && /reduced motion/.test(state.message), JSON.stringify(state));
    await pageRM.close();
  }
  {
    // embedded in a course page (an iframe of 640x480): the column, the run buttons and the
    // readouts only, all inside the frame
    const { page } = await open('?embed=1');
    await page.setViewport({ width: 640, height: 480 });
    await new Promise((r) => setTimeout(r, 300));
    const inside = await page.evaluate(() => ['#scene', '#run-buttons', '#readouts'].every((q) => {
      const r = document.querySelector(q).getBoundingClientRect();
      return r.left >= 0 && r.right <= 640 && r.top >= 0 && r.bottom <= 480 && r.width > 0;
    }));
    check('?embed=1 at 640x480: the column, run buttons and readouts fit inside the frame', inside);
    const shown = await page.evaluate(() => {
      const visible = (q) => { const e = document.querySelector(q); return !!e && e.getClientRects().length > 0; };
      return { header: visible('header'), sliders: visible('#sliders'), preset: visible('#preset'), charts: visible('#hist-chart'),
        canvas: visible('#scene'), run: visible('#run-buttons'), readouts: visible('#readouts') };
    });
    check('?embed=1: the column, the run buttons and the readouts, without title, sliders, presets or charts',
      !shown.header && !shown.sliders && !shown.preset && !shown.charts && shown.canvas && shown.run && shown.readouts, JSON.stringify(shown));
    await page.close();
    // with a lesson: the column beside the lesson panel, the step's words and its buttons in the
    // frame, the rest in the panel's own scrolling column (the frame itself never scrolls sideways)
    const lesson = await open('?embed=1&lesson=2');
    await lesson.page.setViewport({ width: 640, height: 480 });
    await new Promise((r) => setTimeout(r, 300));
    const fits = await lesson.page.evaluate(() => {
      const outside = ['#scene', '#lesson-title', '#lesson-text', '#lesson-question', '#lesson-next', '#lesson-back'].filter((q) => {
        const r = document.querySelector(q).getBoundingClientRect();
        return !(r.left >= 0 && r.right <= 640 && r.top >= 0 && r.bottom <= 480 && r.width > 0);
      });
      const side = document.getElementById('side');
      document.getElementById('readouts').scrollIntoView();
      const r = document.getElementById('readouts').getBoundingClientRect();
      return { outside, sideways: document.documentElement.scrollWidth > 640, readoutsReached: r.top >= 0 && r.top < 480, scrolls: side.scrollHeight > side.clientHeight };
    });
    check('?embed=1&lesson=2 at 640x480: the column, the step\'s words and its buttons inside the frame, the readouts a scroll away in the panel',
      fits.outside.length === 0 && !fits.sideways && fits.readoutsReached, JSON.stringify(fits));
    await lesson.page.close();
  }
  {
    // every scene key of the table is a URL key (n here), checked by the table's ranges (width)
    const { page } = await open('?n=200&width=1');
    const text = await page.$eval('#message', (e) => (e.hidden ? '' : e.textContent));
    const r = await readouts(page);
    check('a scene key in the URL starts the demo from it', r.scene.n === 200, `n = ${r.scene.n}`);
    check("a scene key's bad value is named with its range", /'width' = 1 is out of range: allowed >= 3 diameters/.test(text) && r.scene.width === 70, text);
    await page.close();
  }

  {
    // a browser without WebGL2: a clear message instead of a blank page
    const page = await browser.newPage();
    await page.evaluateOnNewDocument(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
      };
    });
    await page.goto(url);
    await page.waitForFunction(() => window.vibropiston && window.vibropiston.fatal, { timeout: 30000 });
    const text = await page.$eval('#message', (e) => (e.hidden ? '' : e.textContent));
    check('no WebGL2: a visible message says so', /needs WebGL2/.test(text), text.slice(0, 60));
    await page.close();
  }

  {
    // extreme sliders: an inelastic collapse stops the run with its message; reset recovers
    const { page, errors } = await open('?alpha=0.5&mass_ratio=1000&v_wall=1&speed=2000');
    await page.waitForFunction(() => vibropiston.failed, { timeout: 120000, polling: 200 });
    const text = await page.$eval('#message', (e) => (e.hidden ? '' : e.textContent));
    check('an engine failure stops the run with its message', /engine stopped: .*collapse/.test(text), text.slice(0, 90));
    // the way the message suggests: a gentler alpha, then reset
    await page.evaluate(() => {
      const s = document.getElementById('slider-alpha');
      s.value = String((0.95 - 0.5) / 0.5);
      s.dispatchEvent(new Event('change'));
    });
    await page.click('#reset');
    const frames = await page.evaluate(() => vibropiston.frames);
    await sleep(1500);
    const after = await page.evaluate(() => ({ failed: vibropiston.failed, frames: vibropiston.frames, shown: !document.getElementById('message').hidden }));
    check('reset recovers: the run goes on, the message is gone', !after.failed && after.frames > frames && !after.shown, JSON.stringify(after));
    check('the failure is not a console error', errors.length === 0, errors.join(' | '));
    await page.close();
  }

  // ---- every preset after every other: the first frame has the new scene's scale ------------
  {
    const { page, errors } = await open();
    const result = await page.evaluate(() => {
      const presets = vibropiston.controls.presets.map((p) => p.name);
      // an Euler circuit of the complete digraph (Hierholzer): every ordered pair once
      const left = new Set();
      for (const a of presets) for (const b of presets) if (a !== b) left.add(`${a}>${b}`);
      const circuit = [];
      const walk = (at) => {
        for (const b of presets) {
          if (left.delete(`${at}>${b}`)) walk(b);
        }
        circuit.push(at);
      };
      walk(presets[0]);
      const order = circuit.reverse();
      vibropiston.paused = true;  // (the test draws each first frame itself)
      const bad = [];
      let pairs = 0;
      for (let k = 1; k < order.length; ++k) {
        const select = document.getElementById('preset');
        select.value = order[k];
        select.dispatchEvent(new Event('change'));
        vibropiston.demo.frame(0.01);  // the first frame after the switch
        const l = JSON.parse(vibropiston.demo.layout());
        const ratio = l.column_top / l.piston_z;  // (the whole-column views' height: their scale)
        if (!(ratio >= 1 && ratio < 1.5)) bad.push(`${order[k - 1]} -> ${order[k]}: ${ratio.toFixed(2)}`);
        // and in the pixels: the piston's bar (its colour across most of the view's width) where
        // that scale puts it in the whole-column view (a stale scale would put it elsewhere)
        const v = l.stretched.shown ? l.stretched : l.column;
        const scene = document.getElementById('scene');
        const c = document.createElement('canvas');
        c.width = scene.width;
        c.height = scene.height;
        const g = c.getContext('2d');
        g.drawImage(scene, 0, 0);
        const px = g.getImageData(v.x, v.y, v.w, v.h).data;
        const isBar = (row) => {
          let hits = 0;
          for (let col = 0; col < v.w; ++col) {
            const i = 4 * (row * v.w + col);
            if (Math.abs(px[i] - 209) < 14 && Math.abs(px[i + 1] - 212) < 14 && Math.abs(px[i + 2] - 224) < 14) ++hits;
          }
          return hits > 0.6 * v.w;
        };
        // the bar's lowest row, the piston's face (the bar is drawn from it up, several pixels
        // thick: single rows of that colour are the views' frames)
        let bar = -1;
        for (let row = 0, run = 0; row < v.h && bar < 0; ++row) {
          run = isBar(row) ? run + 1 : 0;
          if (run >= 3 && !isBar(row + 1)) bar = row;
        }
        // the bar's face, rows from the top: the stretched view's own z scale, or true aspect's
        const zScale = l.stretched.shown ? v.h / (v.z1 - v.z0) : v.pixels_per_unit;
        const expected = v.h - (l.piston_z - v.z0) * zScale;
        if (!(bar >= 0 && Math.abs(bar - expected) <= 4 && l.column_top >= l.piston_z))
          bad.push(`${order[k - 1]} -> ${order[k]}: piston drawn at row ${bar}, the layout says ${expected.toFixed(0)}`);
        ++pairs;
      }
      return { pairs, bad };
    });
    check(`every preset after every other (${result.pairs} switches): the first frame has the new scene's scale (its layout and its pixels)`,
      result.pairs === 20 && result.bad.length === 0, result.bad.join('; '));
    check('the switches: no console error', errors.length === 0, errors.join(' | '));
    await page.close();
  }

  // ---- the same physics, bit for bit ---------------------------------------------------------
  {
    const { page } = await open();
    const hash = await page.evaluate(async (events) => {
      const text = await (await fetch('test-state.json')).text();
      const hooks = new vibropiston.module.TestHooks(vibropiston.demo);  // (the test build's)
      const error = hooks.load_state(text);
      return error ? `error: ${error}` : hooks.advance_state(events);
    }, EVENTS);
    check(`a native state advanced ${EVENTS} events in the page reaches the native hash`, hash === nativeHash, `page ${hash}, native ${nativeHash}`);
    for (const [name, keys] of Object.entries(seedScenes)) {
      const fromSeed = await page.evaluate((k, events) => new vibropiston.module.TestHooks(vibropiston.demo).seed_hash(k, events),
        keys.join('\n'), SEED_EVENTS);
      check(`${name}: the same seed reaches the native hash after ${SEED_EVENTS} events in the page`, fromSeed === seedHashes[name],
        `page ${fromSeed}, native ${seedHashes[name]}`);
    }
    // the canvas shows what a movie frame shows for the same state (the golden image's tolerance:
    // every channel within 8 at all but 0.5% of the pixels)
    for (const [mode, still] of Object.entries(stills)) {
      const result = await page.evaluate(async (still, mode, s) => {
        vibropiston.failed = true;  // (the page's own loop stops drawing)
        const d = new vibropiston.module.TestHooks(vibropiston.demo);
        let error = d.load_state(await (await fetch('test-state.json')).text());
        if (!error) d.advance_state(s.events);
        if (!error) error = d.draw_state(s.width, s.height, mode);
        if (error) return { error };
        const read = (source) => {
          const c = document.createElement('canvas');
          c.width = s.width;
          c.height = s.height;
          const g = c.getContext('2d');
          g.drawImage(source, 0, 0);
          return g.getImageData(0, 0, s.width, s.height).data;
        };
        const image = new Image();
        image.src = still;
        await image.decode();
        const a = read(document.getElementById('scene')), b = read(image);
        let off = 0, worst = 0;
        for (let k = 0; k < a.length; k += 4) {
          const diff = Math.max(Math.abs(a[k] - b[k]), Math.abs(a[k + 1] - b[k + 1]), Math.abs(a[k + 2] - b[k + 2]));
          worst = Math.max(worst, diff);
          if (diff > 8) ++off;
        }
        return { off, worst, total: a.length / 4 };
      }, still, mode, STILL);
      check(`the canvas shows the movie's frame of the same state (${mode})`, !result.error && result.off <= result.total / 200,
        result.error || `${result.off} of ${result.total} pixels off by more than 8, worst ${result.worst}`);
    }
    await page.close();
  }
  // ---- the page in one file, alone in a folder, opened from disk ---------------------------
  {
    const single = path.join(path.dirname(path.resolve(site)), 'vibropiston.html');
    const alone = mkdtempSync(path.join(tmpdir(), 'vibropiston-single-'));
    copyFileSync(single, path.join(alone, 'vibropiston.html'));
    const page = await browser.newPage();
    await checkSingleFile(page, `file://${alone}/vibropiston.html`, check, '');
    check('the single file is under 2 MB', statSync(single).size < 2e6, `${statSync(single).size} bytes`);
    // the served folder, opened from disk, says what to do
    await page.goto(`file://${path.resolve(site)}/index.html`);
    const message = await page.$eval('#message', (m) => (m.hidden ? '' : m.textContent));
    check('the served folder opened from disk says to serve it or open vibropiston.html', /vibropiston\.html/.test(message), message);
    await page.close();
    rmSync(alone, { recursive: true, force: true });
  }
} catch (e) {
  check('the test ran to its end', false, e.stack || String(e));
} finally {
  await browser.close();
  server.close();
  rmSync(scratch, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
