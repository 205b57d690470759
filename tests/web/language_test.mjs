// The page's two languages (issue 39, web/i18n.js): the Spanish table translates every string
// the page, the module's tables and the built-in lessons show, with the same placeholders (the
// check itself first shown to catch a missing key, a placeholder that differs and a stray key);
// ?lang=es and a Spanish browser give the page in Spanish with no English sentence left, a
// lesson step's text, answer and claim, the described scene, the worksheet and the URL's
// messages in Spanish, with no accessibility violation; English stays the default and its
// claim words are the module's own. Usage: node language_test.mjs SITE
import { axeSource, checks, launch, openReady, serve } from './harness.mjs';
import { copyFileSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

const [site] = process.argv.slice(2);
const { check, finish } = checks();

// ---- the check, on tables made wrong on purpose (no browser) ----
// (the page's modules as ES modules for node: a folder of their own that says so)
const modules = mkdtempSync(path.join(tmpdir(), 'vibropiston-i18n-'));
writeFileSync(path.join(modules, 'package.json'), '{"type": "module"}');
for (const f of ['i18n.js', 'strings_en.js', 'strings_es.js']) copyFileSync(path.join(site, f), path.join(modules, f));
const i18n = await import(path.join(modules, 'i18n.js'));
rmSync(modules, { recursive: true, force: true });
{
  const manifest = {
    actions: [{ command: 'reset', label: 'r', help: 'reset', button: 'Reset', button_on: '' }],
    sliders: [], presets: [], readouts: [], views: ['auto'],
    lessons: [{ name: 'x', title: 'T', summary: 'S', steps: [{ text: 'a', question: 'b', answer: 'c' }] }],
  };
  const en = { 'page.hint': 'Keys: {keys}.', 'page.rates': '{fps} frames/s' };
  const good = {
    'page.hint': 'Teclas: {keys}.', 'page.rates': '{fps} imágenes/s', 'table.action.reset.label': 'r',
    'table.action.reset.help': 'reiniciar', 'table.action.reset.button': 'Reiniciar', 'table.view.auto.name': 'automática',
    'lesson.x.title': 'T', 'lesson.x.summary': 'S', 'lesson.x.step1.text': 'a', 'lesson.x.step1.question': 'b', 'lesson.x.step1.answer': 'c',
  };
  check('the translation check passes a complete table', i18n.translationProblems('xx', manifest, { en, xx: good }).length === 0,
    i18n.translationProblems('xx', manifest, { en, xx: good }).join('; '));
  const { 'lesson.x.step1.answer': _, ...missing } = good;
  const problems = (table) => i18n.translationProblems('xx', manifest, { en, xx: table }).join('; ');
  check('the translation check fails on a lesson string with no translation', /'lesson\.x\.step1\.answer' has no translation/.test(problems(missing)), problems(missing));
  check('the translation check fails on a placeholder that differs', /'page\.rates' has placeholders \{rate\}/.test(problems({ ...good, 'page.rates': '{rate} imágenes/s' })));
  check('the translation check fails on a table key with no translation', /'table\.action\.reset\.button' has no translation/.test(problems({ ...good, 'table.action.reset.button': undefined })));
  check('the translation check fails on a key that translates nothing', /'page\.gone' translates nothing/.test(problems({ ...good, 'page.gone': 'x' })));
  check('the translation check fails on an empty translation', /'page\.hint' is empty/.test(problems({ ...good, 'page.hint': ' ' })));
  check('the language: ?lang= first, then the browser\'s, else English',
    i18n.chooseLanguage('es', ['en-US']) === 'es' && i18n.chooseLanguage(null, ['de-DE', 'es-MX']) === 'es' &&
    i18n.chooseLanguage('fr', ['de']) === 'en' && i18n.chooseLanguage(null, []) === 'en');
}

const { server, url } = await serve(site);
const browser = await launch();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A page at `query`, ready, its browser's languages `languages`; with its console errors.
const open = (query = '', languages = ['en-US', 'en']) => openReady(browser, url + query, { width: 1280, height: 800, languages });

// Every English sentence the page could show (its table, the manifest's strings) that Spanish
// words differently, cut at its placeholders into pieces of 12 characters or more.
const englishPieces = (page) =>
  page.evaluate(async () => {
    const i18n = await import('./i18n.js');
    const es = i18n.LANGUAGES.es;
    const pairs = [...Object.entries(i18n.LANGUAGES.en), ...i18n.manifestStrings(vibropiston.controls)];
    const pieces = [];
    for (const [key, english] of pairs)
      if (es[key] !== english) for (const piece of english.split(/\{\w+\}/)) if (piece.trim().length >= 12) pieces.push(piece.trim());
    return pieces;
  });
const visibleEnglish = async (page) => {
  const pieces = await englishPieces(page);
  const text = await page.evaluate(() => document.body.innerText);
  return pieces.filter((p) => text.includes(p));
};

try {
  // ---- the Spanish table against the module's own tables and lessons ----
  {
    const { page, errors } = await open('?lang=es');
    const problems = await page.evaluate(async () => (await import('./i18n.js')).translationProblems('es', vibropiston.controls));
    check(`the Spanish table translates every string of the page, the module's tables and the ${await page.evaluate(() => vibropiston.controls.lessons.length)} lessons`,
      problems.length === 0, problems.slice(0, 8).join('; '));
    check('?lang=es: the page is in Spanish (lang, title, buttons, help)',
      (await page.evaluate(() => [document.documentElement.lang, document.title.startsWith('Vibropiston: un gas'),
        document.getElementById('copy-link').textContent, document.getElementById('pause').textContent,
        document.getElementById('help-keys').innerText.includes('esta ayuda')].join('|'))) === 'es|true|Copiar enlace|Pausa|true');
    await sleep(1500);
    const left = await visibleEnglish(page);
    check('?lang=es: no English sentence of the string tables left on the page', left.length === 0, left.slice(0, 5).join(' | '));
    check('?lang=es: the link keeps the language', (await page.evaluate(() => location.search)).includes('lang=es'));
    await page.keyboard.press('d');
    await sleep(300);
    const described = await page.$eval('#scene-description', (e) => e.textContent);
    check('?lang=es: the described scene (d) is in Spanish', described.startsWith('El pistón está a la altura'), described.slice(0, 80));
    const axe = await axeSource();
    await page.evaluate(axe);
    const violations = await page.evaluate(async () =>
      (await axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } })).violations.map((v) => `${v.id} (${v.nodes.length})`));
    check('axe-core: no accessibility violation in the Spanish page', violations.length === 0, violations.join(', '));
    check('?lang=es: no console error', errors.length === 0, errors.join(' | '));
    await page.close();
  }
  // ---- a Spanish browser, and one in neither language ----
  {
    const { page } = await open('', ['es-MX', 'es']);
    check('a browser preferring es-MX gets the page in Spanish', (await page.evaluate(() => document.documentElement.lang + '|' + document.getElementById('download-data').textContent)) === 'es|Descargar datos');
    await page.close();
    const other = await open('', ['de-DE', 'fr']);
    check('a browser preferring German and French gets English', (await other.page.evaluate(() => document.documentElement.lang + '|' + document.getElementById('download-data').textContent)) === 'en|Download data');
    await other.page.close();
  }
  // ---- a lesson step in Spanish: its text, answer and claim ----
  {
    const { page, errors } = await open('?lang=es&lesson=1');
    const heading = await page.$eval('#lesson-title', (e) => e.textContent);
    check('?lang=es&lesson=1: the lesson in Spanish', heading === 'Lección 1: El pistón flota' &&
      (await page.$eval('#lesson-text', (e) => e.textContent)).startsWith('420 discos rebotan'), heading);
    await page.evaluate(() => { vibropiston.speed = 400; });
    await page.waitForFunction(() => vibropiston.lesson && vibropiston.lesson.done && vibropiston.lesson.check.holds !== null, { timeout: 120000 });
    await sleep(500);
    const [answer, claim] = await page.evaluate(() => [document.getElementById('lesson-answer').textContent, document.getElementById('lesson-check').textContent]);
    check('the step run: its answer in Spanish', answer.startsWith("Igual: 'fuerza del suelo / peso' marca 1"), answer.slice(0, 60));
    check('the step run: its claim checked, in Spanish', /^La afirmación, fuerza del suelo \/ peso a menos de 3 errores de 1: (se cumple|no se cumple)\.$/.test(claim), claim);
    const left = await visibleEnglish(page);
    check('the lesson in Spanish: no English sentence left', left.length === 0, left.slice(0, 5).join(' | '));
    check('the lesson in Spanish: no console error', errors.length === 0, errors.join(' | '));
    await page.close();
  }
  // ---- in English the claim's words are the module's own ----
  {
    const { page } = await open('?lesson=2&step=2');
    const [own, page_] = await page.evaluate(async () => {
      const { claimText } = await import('./lesson_panel.js');
      const s = JSON.parse(vibropiston.demo.lesson_status());
      return [s.check.claim, claimText(s.check)];
    });
    check("in English the page's claim words are the module's (lesson 2, step 2: a step claim)", own === page_ && own.length > 10, `${own} | ${page_}`);
    await page.close();
  }
  // ---- the worksheet and the URL's messages in Spanish ----
  {
    const { page } = await open('?lang=es&lesson=2&print=1');
    const sheet = await page.$eval('#worksheet', (e) => e.innerText);
    check('?lang=es&lesson=2&print=1: the worksheet in Spanish', sheet.includes('Los pistones más pesados se hunden') && sheet.includes('Ajustes: escena por defecto') &&
      sheet.includes('Nombre:') && !sheet.includes('Settings:'), sheet.slice(0, 120));
    await page.close();
    const bad = await open('?lang=es&bogus=1&speed=abc');
    const message = await bad.page.$eval('#message', (m) => m.textContent);
    check("?lang=es: the URL's messages in Spanish", message.includes("la clave 'bogus' de la URL es desconocida") && message.includes("la clave 'speed' = 'abc' de la URL no es un número"), message);
    await bad.page.close();
    const unknown = await open('?lang=fr');
    const text = await unknown.page.$eval('#message', (m) => m.textContent);
    check("?lang=fr: English, and a message naming the key and the languages", text.includes("URL key 'lang' = 'fr' is not one of en, es") &&
      (await unknown.page.evaluate(() => document.documentElement.lang)) === 'en', text);
    await unknown.page.close();
  }
} catch (e) {
  check('the test ran to its end', false, e.stack || String(e));
}
await browser.close();
server.close();
finish();
