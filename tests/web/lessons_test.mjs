// Every lesson played through in the page (Debian's Chromium, headless, from 127.0.0.1):
//   node tests/web/lessons_test.mjs SITE_DIR [LESSON...]
// Each lesson opens from its link (?lesson=K), each step's text and question show, the
// simulation, paused, is moved on through the page's own module (demo.frame, fast, on a small
// canvas; so the same every time) until the step's answer shows, its claim reads "holds", and Next (the button or the Right
// key) goes on. Prints "ok" or "FAIL: why"; exit 1 if any failed.
import { launch, serve } from './harness.mjs';

const [site, ...which] = process.argv.slice(2);
if (!site) {
  console.error('usage: node lessons_test.mjs SITE_DIR [LESSON...]');
  process.exit(2);
}
const { server, url } = await serve(site);
const browser = await launch();
let failures = 0;
function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
  if (!ok) ++failures;
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const panel = (page) =>
  page.evaluate(() => ({
    count: document.getElementById('lesson-count').textContent,
    text: document.getElementById('lesson-text').textContent,
    question: document.getElementById('lesson-question').textContent,
    answerShown: !document.getElementById('lesson-answer').hidden,
    answer: document.getElementById('lesson-answer').textContent,
    check: document.getElementById('lesson-check').textContent,
    url: location.search,
  }));

try {
  const count = await (async () => {
    const page = await browser.newPage();
    await page.goto(url);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    const n = await page.evaluate(() => vibropiston.controls.lessons.length);
    await page.close();
    return n;
  })();
  const lessons = which.length ? which.map(Number) : Array.from({ length: count }, (_, k) => k + 1);
  for (const lesson of lessons) {
    const page = await browser.newPage();
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(e.message));
    await page.setViewport({ width: 1280, height: 800 });
    await page.goto(`${url}?lesson=${lesson}&size=320x180`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    // paused: only the test's frames move it, so a lesson plays the same every time (same seed)
    await page.evaluate(() => {
      vibropiston.paused = true;
    });
    const steps = await page.evaluate((k) => vibropiston.controls.lessons[k - 1].steps.length, lesson);
    for (let step = 1; step <= steps; ++step) {
      await sleep(300);  // (the page's next update of its panel)
      const before = await panel(page);
      check(`lesson ${lesson} step ${step}: its text and question show, no answer yet`,
        before.count === `Step ${step} of ${steps}` && before.text.length > 20 && before.question.endsWith('?') && !before.answerShown,
        `${before.count}; answer shown: ${before.answerShown}`);
      check(`lesson ${lesson} step ${step}: the URL says where`, before.url.includes(`lesson=${lesson}`) && before.url.includes(`step=${step}`), before.url);
      // on through the page's module until the step is done (its length, and its readout's error)
      const done = await page.evaluate(async () => {
        const started = performance.now();
        for (;;) {
          for (let k = 0; k < 40; ++k) vibropiston.demo.frame(10);  // (frames as at a fast pace)
          const s = JSON.parse(vibropiston.demo.lesson_status());
          if (s.done) {
            vibropiston.dirty = true;  // (the paused page redraws once and shows the step)
            return true;
          }
          if (performance.now() - started > 240000) return false;
          await new Promise((r) => setTimeout(r, 0));
        }
      });
      // (the panel shows it at the page's next frame: waited for, since a loaded machine is slow to draw)
      if (done) await page.waitForFunction(() => !document.getElementById('lesson-answer').hidden, { timeout: 20000 }).catch(() => {});
      const after = await panel(page);
      check(`lesson ${lesson} step ${step}: once run, its answer shows`, done && after.answerShown && after.answer.length > 20, after.answer.slice(0, 60));
      if (/claim/i.test(after.check))
        check(`lesson ${lesson} step ${step}: its claim holds`, /: holds\.$/.test(after.check), after.check);
      if (step < steps) {
        if (step % 2) await page.click('#lesson-next');
        else await page.keyboard.press('ArrowRight');
      }
    }
    check(`lesson ${lesson}: no console error`, errors.length === 0, errors.join(' | '));
    await page.close();
  }
  // a lesson played with the keyboard alone (no mouse event): Tab to the lesson menu, Down picks
  // lesson 1, Shift+Tab back to the canvas, Right goes on once each step has run
  {
    const page = await browser.newPage();
    await page.goto(`${url}?size=320x180`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    await page.evaluate(() => {
      vibropiston.paused = true;
      window.mouseEvents = 0;
      for (const type of ['mousedown', 'mouseup', 'click', 'pointerdown']) document.addEventListener(type, (e) => { if (e.isTrusted) ++window.mouseEvents; }, true);
    });
    for (let k = 0; k < 40; ++k) {
      await page.keyboard.press('Tab');
      if (await page.evaluate(() => document.activeElement?.id === 'lesson')) break;
    }
    await page.keyboard.press('ArrowDown');
    await page.waitForFunction(() => !document.getElementById('lesson-panel').hidden, { timeout: 20000 });
    await page.keyboard.down('Shift');
    await page.keyboard.press('Tab');
    await page.keyboard.up('Shift');
    const steps = await page.evaluate(() => vibropiston.controls.lessons[0].steps.length);
    let reached = 0;
    for (let step = 1; step <= steps; ++step) {
      const done = await page.evaluate(async () => {
        for (let tries = 0; tries < 20000; ++tries) {
          for (let k = 0; k < 40; ++k) vibropiston.demo.frame(10);
          if (JSON.parse(vibropiston.demo.lesson_status()).done) return true;
          await new Promise((r) => setTimeout(r, 0));
        }
        return false;
      });
      if (!done) break;
      reached = step;
      if (step < steps) await page.keyboard.press('ArrowRight');
      await new Promise((r) => setTimeout(r, 200));
    }
    const end = await page.evaluate(() => ({ s: JSON.parse(vibropiston.demo.lesson_status()), mouse: window.mouseEvents, focus: document.activeElement?.id }));
    check('a lesson played with the keyboard alone: picked with Tab and Down, every step reached with Right, no mouse event',
      reached === steps && end.s.lesson === 1 && end.s.step === steps && end.s.done && end.mouse === 0, `${reached} of ${steps} steps, lesson ${end.s.lesson} step ${end.s.step}, ${end.mouse} mouse events, focus on ${end.focus}`);
    await page.close();
  }
  // a lesson's worksheet (?print=1): its questions, settings, blanks and links, printed to PDF
  {
    const page = await browser.newPage();
    await page.goto(`${url}?lesson=2&print=1`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    const sheet = await page.evaluate(() => {
      const e = document.getElementById('worksheet');
      const lesson = vibropiston.controls.lessons[1];
      return {
        shown: !e.hidden && e.getClientRects().length > 0,
        mainHidden: document.querySelector('main').getClientRects().length === 0,
        steps: e.querySelectorAll('.sheet-step').length,
        expected: lesson.steps.length,
        questions: lesson.steps.every((s) => e.textContent.includes(s.question)),
        links: [...e.querySelectorAll('.sheet-link a')].map((a) => a.getAttribute('href')),
      };
    });
    check('?print=1: the lesson\'s worksheet alone, a question per step with its settings, blanks and link back',
      sheet.shown && sheet.mainHidden && sheet.steps === sheet.expected && sheet.questions && sheet.links.length === sheet.expected &&
        sheet.links.every((l, k) => l.endsWith(`?lesson=2&step=${k + 1}`)), JSON.stringify({ ...sheet, links: sheet.links.length }));
    const pdf = await page.pdf({ format: 'A4', printBackground: true });
    const pages = (Buffer.from(pdf).toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
    check('the worksheet prints to PDF: one or two A4 pages', pages >= 1 && pages <= 2, `${pages} pages, ${pdf.length} bytes`);
    if (process.env.VIBROPISTON_WORKSHEET_PDF) (await import('node:fs')).writeFileSync(process.env.VIBROPISTON_WORKSHEET_PDF, pdf);
    await page.close();
  }
  // a linked step starts from its lesson's scene: lesson 3, step 3 is the default scene at alpha 0.8
  {
    const page = await browser.newPage();
    await page.goto(`${url}?lesson=3&step=3&size=320x180`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    const r = await page.evaluate(() => JSON.parse(vibropiston.demo.readouts()).scene);
    check('?lesson=3&step=3 starts from the lesson\'s scene at that step', r.alpha === 0.8 && r.wall === 'sawtooth', JSON.stringify({ alpha: r.alpha, wall: r.wall }));
    await page.goto(`${url}?lesson=9`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    const message = await page.$eval('#message', (m) => (m.hidden ? '' : m.textContent));
    check('a lesson that does not exist is named with the range', /lesson 9 does not exist \(allowed: 1 to 5\)/.test(message), message);
    await page.close();
  }
  // a lesson a teacher wrote, from the file picker (issue 39): it plays; a bad one is named
  {
    const fs = await import('node:fs');
    const os = await import('node:os');
    const path = await import('node:path');
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'vibropiston-lesson-'));
    const good = path.join(dir, 'my_lesson.json'), bad = path.join(dir, 'bad_lesson.json');
    const step = { text: 'Look at the piston.', preset: 'heavy', run: 20, watch: 'L_star', question: 'Where is it?', answer: 'Low.' };
    fs.writeFileSync(good, JSON.stringify({ title: 'A teacher\'s own', summary: 'From a file.', steps: [step] }));
    fs.writeFileSync(bad, JSON.stringify({ title: 't', summary: 's', steps: [{ ...step, watch: 'L_stra' }] }));
    const page = await browser.newPage();
    await page.goto(`${url}?size=320x180`);
    await page.waitForFunction(() => window.vibropiston?.ready, { timeout: 60000 });
    await (await page.$('#lesson-file')).uploadFile(good);
    await page.waitForFunction(() => !document.getElementById('lesson-panel').hidden, { timeout: 20000 });
    const title = await page.$eval('#lesson-title', (e) => e.textContent);
    const scene = await page.evaluate(() => JSON.parse(vibropiston.demo.readouts()).scene);
    check('a lesson file from the picker plays: its title shows and its preset applies', title === 'Lesson: A teacher\'s own' && scene.mass_ratio === 150, `${title}, M/m ${scene.mass_ratio}`);
    await (await page.$('#lesson-file')).uploadFile(bad);
    await page.waitForFunction(() => !document.getElementById('message').hidden, { timeout: 20000 });
    const message = await page.$eval('#message', (m) => m.textContent);
    check('a bad lesson file is named by lesson, step and field', /lesson 'bad_lesson': step 1: 'watch' = 'L_stra' is not a readout/.test(message), message);
    // the same lesson from a link (?lesson_url=), served beside the page; a missing one is named
    const served = path.join(site, 'lesson_url_test.json');
    fs.copyFileSync(good, served);
    try {
      await page.goto(`${url}?lesson_url=lesson_url_test.json&size=320x180`);
      await page.waitForFunction(() => !document.getElementById('lesson-panel').hidden, { timeout: 60000 });
      const linked = await page.$eval('#lesson-title', (e) => e.textContent);
      const search = await page.evaluate(() => location.search);
      check('?lesson_url= plays a lesson from a link, and the link keeps it', linked === 'Lesson: A teacher\'s own' && search.includes('lesson_url=lesson_url_test.json'), `${linked}; ${search}`);
      await page.goto(`${url}?lesson_url=no_such_lesson.json`);
      await page.waitForFunction(() => !document.getElementById('message').hidden, { timeout: 60000 });
      const missing = await page.$eval('#message', (m) => m.textContent);
      check('a lesson_url that cannot be fetched is named, with why', /URL key 'lesson_url' = 'no_such_lesson.json': the lesson could not be fetched \(HTTP 404\)/.test(missing), missing);
    } finally {
      fs.rmSync(served, { force: true });
    }
    await page.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
} catch (e) {
  check('the test ran to its end', false, e.stack || String(e));
} finally {
  await browser.close();
  server.close();
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
