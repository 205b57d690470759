// The page's languages (issue 39): English and Spanish, chosen by `?lang=` or else the
// browser's preferred languages. Every word the page shows comes through here: its own
// strings (strings_en.js, and each other language's table with the same keys and
// placeholders), the module's tables (English in the manifest, translated as
// `table.KIND.ID.FIELD`) and the built-in lessons (`lesson.NAME.*`). A lesson a teacher
// loads from a file plays in the language it is written in.
import EN from './strings_en.js';
import ES from './strings_es.js';

export const LANGUAGES = { en: EN, es: ES };
// Each language by its own name (the same in every language, as language menus do).
export const LANGUAGE_NAMES = { en: 'English', es: 'Español' };
let strings = EN;

// The language for a `?lang=` value (or null) and the browser's list (navigator.languages):
// the query's if the page has it, else the first preferred one the page has, else English.
export function chooseLanguage(query, preferred = []) {
  if (query && LANGUAGES[query]) return query;
  for (const tag of preferred) {
    const base = String(tag).toLowerCase().split('-')[0];
    if (LANGUAGES[base]) return base;
  }
  return 'en';
}

export function setLanguage(language) {
  strings = LANGUAGES[language] || EN;
}

const fill = (text, params) => text.replace(/\{(\w+)\}/g, (whole, name) => (name in params ? String(params[name]) : whole));

// One of the page's own strings, its placeholders filled.
export function t(key, params = {}) {
  const text = strings[key] ?? EN[key];
  if (text === undefined) throw new Error(`no string '${key}' in strings_en.js`);
  return fill(text, params);
}

// A string of the module's tables or lessons (English there) in the page's language.
export function translated(key, english) {
  return strings === EN ? english : strings[key] ?? english;
}

// The names of a string's placeholders, sorted ("{a} {b}" -> ["a", "b"]).
export function placeholders(text) {
  return [...String(text).matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
}

// Every string of the manifest a language translates: [key, English] pairs.
export function manifestStrings(manifest) {
  const out = [];
  for (const a of manifest.actions) {
    out.push([`table.action.${a.command}.label`, a.label], [`table.action.${a.command}.help`, a.help]);
    if (a.button) out.push([`table.action.${a.command}.button`, a.button]);
    if (a.button_on) out.push([`table.action.${a.command}.button_on`, a.button_on]);
  }
  for (const s of manifest.sliders) out.push([`table.slider.${s.key}.label`, s.label]);
  for (const p of manifest.presets) out.push([`table.preset.${p.name}.name`, p.name], [`table.preset.${p.name}.description`, p.description]);
  for (const r of manifest.readouts) out.push([`table.readout.${r.key}.label`, r.label]);
  for (const v of manifest.views) out.push([`table.view.${v}.name`, v]);
  for (const l of manifest.lessons) {
    out.push([`lesson.${l.name}.title`, l.title], [`lesson.${l.name}.summary`, l.summary]);
    l.steps.forEach((s, k) => {
      for (const field of ['text', 'question', 'answer']) out.push([`lesson.${l.name}.step${k + 1}.${field}`, s[field]]);
    });
  }
  return out;
}

// What a language's table lacks or gets wrong, one line each: a key of the English table or
// of the manifest with no translation, a translation whose placeholders differ, an empty one,
// or a key nobody asks for.
export function translationProblems(language, manifest, tables = LANGUAGES) {
  const table = tables[language];
  const wanted = [...Object.entries(tables.en), ...manifestStrings(manifest)];
  const problems = [];
  for (const [key, english] of wanted) {
    const text = table[key];
    if (text === undefined) problems.push(`${language}: '${key}' has no translation (English: ${JSON.stringify(english)})`);
    else if (String(text).trim() === '') problems.push(`${language}: '${key}' is empty`);
    else if (placeholders(text).join() !== placeholders(english).join())
      problems.push(`${language}: '${key}' has placeholders {${placeholders(text).join('}, {')}}, English {${placeholders(english).join('}, {')}}`);
  }
  const known = new Set(wanted.map(([key]) => key));
  for (const key of Object.keys(table)) if (!known.has(key)) problems.push(`${language}: '${key}' translates nothing the page shows`);
  return problems;
}

// A lesson (the manifest's form) with its words in the page's language; `builtIn` false: a
// lesson from a file, which keeps its own words but for the readouts' names.
export function translatedLesson(lesson, builtIn = true) {
  const key = (k) => `lesson.${lesson.name}.${k}`;
  const own = (k, english) => (builtIn ? translated(key(k), english) : english);
  return {
    ...lesson,
    title: own('title', lesson.title),
    summary: own('summary', lesson.summary),
    steps: lesson.steps.map((s, k) => ({
      ...s,
      text: own(`step${k + 1}.text`, s.text),
      question: own(`step${k + 1}.question`, s.question),
      watch_label: translated(`table.readout.${s.watch}.label`, s.watch_label),
    })),
  };
}

// A step's status (lesson_status()) with its words in the page's language (a lesson from a
// file, number 0, keeps its own but for the readout's name).
export function translatedStatus(s) {
  if (s.lesson === 0) return { ...s, watch_label: translated(`table.readout.${s.watch}.label`, s.watch_label) };
  const key = (k) => `lesson.${s.name}.${k}`;
  const step = `step${s.step}`;
  return {
    ...s,
    title: translated(key('title'), s.title),
    text: translated(key(`${step}.text`), s.text),
    question: translated(key(`${step}.question`), s.question),
    answer: s.answer === null ? null : translated(key(`${step}.answer`), s.answer),
    watch_label: translated(`table.readout.${s.watch}.label`, s.watch_label),
  };
}
