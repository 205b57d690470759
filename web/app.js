// The page: the compiled engine and renderer (vibropiston.js/.wasm) driven by HTML controls.
// Each animation frame advances the simulation by 1/60 s of its pace (tau per second), as
// `vibropiston view` does, whatever the browser's frame rate, and draws it on the canvas with
// the movie's own renderer. The readouts and charts come from the shared live simulation.
import createVibropiston from './vibropiston.js';
import { HistogramChart, TraceChart } from './charts.js';
import { ClassData } from './class_data.js';
import { describeScene } from './describe.js';
import { showReadouts, showViewCaption } from './readouts_panel.js';
import { showWorksheet } from './worksheet.js';
import { chooseLanguage, LANGUAGE_NAMES, setLanguage, t, translated, translatedLesson } from './i18n.js';
import { fetchLesson, showLesson } from './lesson_panel.js';
import { pageKeys, pageValue, readQuery, urlNumber, writeQuery } from './url_state.js';

const FRAMES_PER_SECOND = 60;  // the pace's unit, as in `view`
const $ = (id) => document.getElementById(id);

// The sliders, views, pace, presets and keys are the module's tables (`controls()`, the
// same as `vibropiston view` reads): page.controls, set when the module has loaded.

const page = {
  demo: null,
  paused: false,
  failed: false,
  speed: 50,  // tau per second (the pace's initial value once the controls are read)
  controls: null,  // the module's controls table
  view: 'auto',
  log: false,
  preset: 'default',
  url: {},  // what the URL says (kept in step with the controls)
  frames: 0,
  fps: 0,
  readoutsEvery: 6,  // frames between updates of the readouts
  chartsEvery: 12,   // and of the charts
  messages: [],
  recorder: null,
  rate: { tau: 0, time: 0, value: 0 },
};
window.vibropiston = page;  // for the page's tests and the curious

function showMessages(lines) {
  page.messages.push(...lines);
  const m = $('message');
  m.textContent = page.messages.join('\n');
  m.hidden = page.messages.length === 0;
  for (const line of lines) console.warn(line);
}
function clearMessages() {
  page.messages = [];
  $('message').hidden = true;
}

function fatal(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
  document.body.classList.add('failed');
  page.fatal = text;
}

// ---- state in the URL ---------------------------------------------------------------

function updateUrl() {
  history.replaceState(null, '', writeQuery(page.url));
}

function applyQuery() {
  const sliderKeys = page.controls.sliders.map((s) => s.key);
  // every other scene key (n, width, wall, ...) starts the demo from a scene with it
  const sceneKeys = page.controls.scene_keys.map((k) => k.name).filter((k) => k !== 'seed' && !sliderKeys.includes(k));
  const rules = pageKeys(page.controls);
  const known = ['preset', 'seed', 'lesson', 'step', 'lesson_url', ...sceneKeys, ...sliderKeys, ...Object.keys(rules)];
  const { entries, messages } = readQuery(location.search, known);
  const get = (key) => entries.filter(([k]) => k === key).map(([, v]) => v).pop();
  const preset = get('preset');
  if (preset !== undefined) {
    const error = page.demo.preset(preset);
    if (error) messages.push(t('url.default_kept', { error }));
    else {
      page.preset = preset;
      page.url.preset = preset;
    }
  }
  for (const key of sceneKeys) {
    const text = get(key);
    if (text === undefined) continue;
    const error = page.demo.set_scene(key, text);
    if (error) messages.push(t('url.default_kept', { error }));
    else page.url[key] = text;
  }
  const seed = get('seed');
  if (seed !== undefined) {
    const n = urlNumber('seed', seed);
    const error = n.message ? n.message : page.demo.reseed(n.value);
    if (error) messages.push(n.message ? error : t('url.default_kept', { error }));
    else page.url.seed = n.value;
  }
  for (const key of sliderKeys) {
    const text = get(key);
    if (text === undefined) continue;
    const n = urlNumber(key, text);
    const error = n.message ? n.message : page.demo.set(key, n.value);
    if (error) messages.push(n.message ? error : t('url.default_kept', { error }));
    else page.url[key] = n.value;
  }
  for (const key of Object.keys(rules)) {
    const text = get(key);
    if (text === undefined) continue;
    const v = pageValue(rules[key], key, text);
    if (v.message) {
      messages.push(v.message);
      continue;
    }
    page.url[key] = text;
    if (key === 'speed') {
      page.speed = v.value;
      page.speedPinned = true;  // (a lesson step's suggested pace does not replace it)
    }
    if (key === 'view') setView(v.value);
    if (key === 'log') page.log = v.value === '1';
    if (key === 'embed') document.body.classList.toggle('embed', v.value === '1');
    if (key === 'size') page.size = v.value;
    if (key === 'lang') page.url.lang = text;  // (chosen before the page was built: main)
  }
  // a lesson last: its first step sets the scene (?lesson=2&step=3, both 1-based)
  const lesson = get('lesson');
  if (lesson !== undefined) {
    const n = urlNumber('lesson', lesson);
    const stepText = get('step') ?? '1';
    const k = urlNumber('step', stepText);
    const error = n.message || k.message || page.demo.lesson_start(n.value, k.value);
    if (error) messages.push(n.message || k.message ? error : t('url.no_lesson', { error }));
    else beginLessonStep();
  }
  // or a lesson a teacher wrote, from a link (?lesson_url=https://.../my_lesson.json)
  const lessonUrl = get('lesson_url');
  if (lessonUrl !== undefined) loadLessonUrl(lessonUrl);
  if (get('print') === '1') {
    if (page.lesson) worksheet();
    else messages.push(t('url.print_needs_lesson'));
  }
  if (messages.length) showMessages(messages);
}

// ---- controls -------------------------------------------------------------------------

const paceSlider = () => ({ min: page.controls.pace.min, max: page.controls.pace.max, log: true });
const speedToSlider = (v) => toSlider(paceSlider(), v);
const sliderToSpeed = (s) => fromSlider(paceSlider(), s);

function toSlider(spec, value) {
  return spec.log ? Math.log(value / spec.min) / Math.log(spec.max / spec.min) : (value - spec.min) / (spec.max - spec.min);
}
function fromSlider(spec, s) {
  return spec.log ? spec.min * Math.exp(s * Math.log(spec.max / spec.min)) : spec.min + s * (spec.max - spec.min);
}
const shown = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : Number(v.toPrecision(4)).toString());

function buildControls() {
  const box = $('sliders');
  for (const spec of page.controls.sliders) {
    const label = document.createElement('label');
    label.className = 'slider';
    label.innerHTML = `${translated(`table.slider.${spec.key}.label`, spec.label)} <input type="range" min="0" max="1" step="0.001" id="slider-${spec.key}"><output id="value-${spec.key}"></output>`;
    box.appendChild(label);
    const input = label.querySelector('input');
    input.addEventListener('input', () => {
      $(`value-${spec.key}`).textContent = shown(fromSlider(spec, Number(input.value)));
    });
    // the engine is rebuilt once, when the slider is let go (statistics restart after the transient)
    input.addEventListener('change', () => setParameter(spec.key, Number(shown(fromSlider(spec, Number(input.value))))));
  }
  for (const { name } of page.controls.presets) {
    const option = document.createElement('option');
    option.value = name;
    option.textContent = translated(`table.preset.${name}.name`, name);
    $('preset').appendChild(option);
  }
  for (const name of page.controls.views) {
    const option = document.createElement('option');
    option.value = name;
    option.textContent = translated(`table.view.${name}.name`, name);
    $('view').appendChild(option);
  }
  page.controls.lessons.forEach((l, k) => {
    const option = document.createElement('option');
    option.value = String(k + 1);
    option.textContent = `${k + 1}. ${translatedLesson(l).title}`;
    $('lesson').appendChild(option);
  });
  $('lesson').addEventListener('change', () => startLesson($('lesson').value));
  // (the browser's own file input would speak the browser's language: a button of the page's opens it)
  $('lesson-file-button').addEventListener('click', () => $('lesson-file').click());
  $('lesson-file').addEventListener('change', () => loadLessonFile($('lesson-file').files[0]));
  document.addEventListener('dragover', (e) => e.preventDefault());
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    loadLessonFile(e.dataTransfer?.files?.[0]);
  });
  $('preset').addEventListener('change', () => applyPreset($('preset').value));
  $('view').addEventListener('change', () => {
    setView($('view').value);
    page.url.view = page.view === 'auto' ? undefined : page.view;
    updateUrl();
  });
  $('log').addEventListener('change', () => {
    page.log = $('log').checked;
    page.url.log = page.log ? '1' : undefined;
    updateUrl();
  });
  $('speed').addEventListener('input', () => {
    page.speed = Number(shown(sliderToSpeed(Number($('speed').value))));
    page.url.speed = page.speed;
    syncControls();
    updateUrl();
  });
  $('copy-link').addEventListener('click', () => navigator.clipboard?.writeText(location.href));
  $('download-data').addEventListener('click', () => downloadData());
  $('worksheet-button').addEventListener('click', () => {
    worksheet();
    window.print();
  });
  for (const [code, name] of Object.entries(LANGUAGE_NAMES)) {
    const option = document.createElement('option');
    option.value = code;
    option.textContent = name;
    $('language').appendChild(option);
  }
  $('language').value = page.language;
  // another language: the page again in it, the rest of the state kept in the URL
  $('language').addEventListener('change', () => {
    page.url.lang = $('language').value;
    location.search = writeQuery(page.url);
  });
  const help = $('help-keys');
  const words = (a) => [actionText(a, 'label'), actionText(a, 'help')];
  $('hint').textContent = t('page.hint', { keys: page.controls.actions.map((a) => words(a).join(' ')).join(', ') });
  for (const a of page.controls.actions) {
    const [key, what] = words(a);
    help.insertAdjacentHTML('beforeend', `<tr><td>${key}</td><td>${what}</td></tr>`);
  }
  document.addEventListener('keydown', onKey);
}

// One of an action's words (label, help, button, button_on) in the page's language.
const actionText = (a, field) => translated(`table.action.${a.command}.${field}`, a[field]);

// The actions table's buttons, each in its place ("run", "media", "lesson"), before what the
// page's HTML already holds there; its label from the table, its key in its tooltip.
function makeButtons() {
  for (const a of page.controls.actions) {
    if (!a.place) continue;
    const button = document.createElement('button');
    button.id = a.id;
    button.title = actionText(a, 'label');
    button.textContent = actionText(a, 'button');
    button.addEventListener('click', () => COMMANDS[a.command]());
    const box = $(`${a.place}-buttons`);
    box.insertBefore(button, box.querySelector('.fixed'));
  }
}

// A toggle's button label: the table's, or its label while on (pause: Resume).
function buttonLabel(command, on) {
  const a = page.controls.actions.find((x) => x.command === command);
  return on && a.button_on ? actionText(a, 'button_on') : actionText(a, 'button');
}

// Puts every control at the engine's current value.
function syncControls() {
  const r = JSON.parse(page.demo.readouts());
  for (const spec of page.controls.sliders) {
    const v = r.scene[spec.key];
    $(`slider-${spec.key}`).value = toSlider(spec, Math.min(Math.max(v, spec.min), spec.max));
    $(`value-${spec.key}`).textContent = shown(v);
    $(`slider-${spec.key}`).disabled = !spec.walls.includes(r.scene.wall);  // (v_W: the sawtooth wall's)
  }
  $('speed').value = speedToSlider(page.speed);
  $('speed-value').textContent = shown(page.speed);
  $('preset').value = page.preset;
  $('preset-text').textContent = translated(`table.preset.${page.preset}.description`, page.controls.presets.find((p) => p.name === page.preset).description);
  $('view').value = page.view;
  $('log').checked = page.log;
  $('pause').textContent = buttonLabel('toggle_pause', page.paused);
  $('paused-mark').hidden = !page.paused;
}

function setParameter(key, value) {
  const error = page.demo.set(key, value);
  if (error) showMessages([error]);
  else {
    page.url[key] = value;
    updateUrl();
  }
  syncControls();
}

function applyPreset(name) {
  const error = page.demo.preset(name);
  if (error) {
    showMessages([error]);
    return;
  }
  page.preset = name;
  const sliders = page.controls.sliders.map((s) => s.key);
  const kept = Object.entries(page.url).filter(([k]) => !sliders.includes(k) && page.controls.scene_keys.some((s) => s.name === k));
  page.url = { preset: name === 'default' ? undefined : name, speed: page.url.speed, view: page.url.view, log: page.url.log, ...Object.fromEntries(kept) };
  page.trace.clear();
  page.data?.clear();
  syncControls();
  updateUrl();
}

// ---- lessons (core/measure/lessons.hpp: the module plays them; the page shows the step) ----

function startLesson(value) {
  if (value === '') {
    page.demo.lesson_stop();
    page.lesson = null;
    page.url.lesson = page.url.step = undefined;
    showLesson(null);
    updateUrl();
    return;
  }
  const error = page.demo.lesson_start(Number(value), 1);
  if (error) showMessages([error]);
  else {
    page.url.lesson_url = undefined;
    beginLessonStep();
  }
}

// A lesson a teacher wrote, from the file picker or dropped on the page (docs/LESSONS.md): the
// module checks it as the built-in ones (a one-line error names the lesson, step and field).
async function loadLessonFile(file) {
  if (!file) return;
  if (loadLessonText(await file.text(), file.name)) page.url.lesson_url = undefined;
}

// The same from a link (lesson_panel.js, fetchLesson).
async function loadLessonUrl(address) {
  const { text, message } = await fetchLesson(address);
  if (message) {
    showMessages([message]);
    return;
  }
  if (loadLessonText(text, address.split(/[?#]/)[0].split('/').pop())) {
    page.url.lesson_url = address;  // (the link keeps it)
    updateUrl();
  }
}

// A lesson's JSON text, named after its file; true once it plays.
function loadLessonText(text, fileName) {
  const result = JSON.parse(page.demo.lesson_load(text, fileName.replace(/\.json$/i, '') || 'lesson'));
  if (result.error) {
    showMessages([result.error]);
    return false;
  }
  page.fileLesson = result.lesson;
  $('lesson').value = '';
  beginLessonStep();
  return true;
}

// A step has begun: its scene is set (a preset is a new scene: the trace restarts), the pace it
// suggests taken unless the URL fixed one, the URL says where the class is.
function beginLessonStep() {
  const s = JSON.parse(page.demo.lesson_status());
  page.lesson = s;
  if (s.speed !== null && !page.speedPinned) page.speed = s.speed;
  // (a lesson from a file has no link: its number is 0)
  page.url.lesson = s.lesson > 0 ? s.lesson : undefined;
  page.url.step = s.lesson > 0 ? s.step : undefined;
  // the preset the step's scene comes from: the last one at or before it
  const lesson = s.lesson > 0 ? page.controls.lessons[s.lesson - 1] : page.fileLesson;
  const steps = lesson.steps.slice(0, s.step);
  page.preset = steps.map((k) => k.preset).filter((p) => p).pop() || page.preset;
  page.trace?.clear();
  page.dirty = true;
  if (page.ready) {
    syncControls();
    updateUrl();
  }
  showLesson(s);
}


function setView(name) {
  const error = page.demo.set_view(name);
  if (error) showMessages([error]);
  else page.view = name;
}

function togglePause() {
  page.paused = !page.paused;
  syncControls();
}

function step() {
  page.paused = true;
  page.stepOnce = true;
  syncControls();
}

function reset() {
  page.demo.reset();
  if (page.failed) page.paused = false;  // (the failure paused it: reset is the way back)
  page.failed = false;
  page.dirty = true;
  clearMessages();
  page.trace.clear();
  page.data?.clear();
  syncControls();
}

function reseed() {
  const r = JSON.parse(page.demo.readouts());
  const error = page.demo.reseed(r.scene.seed + 1);
  if (error) showMessages([error]);
  page.url.seed = r.scene.seed + 1;
  updateUrl();
  page.trace.clear();
  page.data?.clear();
}

function onKey(event) {
  if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
  // (typed: characters, each one key, or one key's name such as ArrowRight)
  const action = page.controls.actions.find((a) => a.typed === event.key || (event.key.length === 1 && a.typed.includes(event.key)));
  if (!action) return;
  event.preventDefault();
  COMMANDS[action.command]();
}

// What each command of the actions table does on the page.
const COMMANDS = {
  toggle_pause: () => togglePause(),
  step: () => step(),
  reset: () => reset(),
  reseed: () => reseed(),
  cycle_view: () => {
    const views = page.controls.views;
    setView(views[(views.indexOf(page.view) + 1) % views.length]);
    syncControls();
  },
  toggle_log_histogram: () => {
    page.log = !page.log;
    syncControls();
  },
  screenshot: () => screenshot(),
  toggle_recording: () => toggleRecording(),
  describe: () => describe(),
  toggle_help: () => {
    $('help').hidden = !$('help').hidden;
  },
  faster: () => faster(page.controls.pace.step),
  slower: () => faster(1 / page.controls.pace.step),
  lesson_next: () => {
    if (!page.lesson) return;
    page.demo.lesson_next();
    beginLessonStep();
  },
  lesson_back: () => {
    if (!page.lesson) return;
    page.demo.lesson_back();
    beginLessonStep();
  },
};

function faster(factor) {
  const { min, max } = page.controls.pace;
  page.speed = Math.min(max, Math.max(min, page.speed * factor));
  syncControls();
}

// ---- output ---------------------------------------------------------------------------

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// The readouts' time series and P(ell), two CSV files named after the scene and seed.
function downloadData() {
  const r = JSON.parse(page.demo.readouts());
  const stem = ClassData.stem(page.preset, r);
  download(new Blob([page.data.readoutsCsv()], { type: 'text/csv' }), `${stem}-readouts.csv`);
  download(new Blob([ClassData.histogramCsv(r)], { type: 'text/csv' }), `${stem}-P_ell.csv`);
}

// The running lesson's worksheet in place of the page (worksheet.js).
function worksheet() {
  const s = page.lesson;
  showWorksheet(s.lesson > 0 ? page.controls.lessons[s.lesson - 1] : page.fileLesson, s.lesson);  // (translated there)
}

// The scene in words into the polite live region (describe.js).
function describe() {
  page.describedAt = performance.now();
  const r = page.last || JSON.parse(page.demo.readouts());
  $('scene-description').textContent = describeScene(r, page.lesson);
}

function screenshot() {
  const r = JSON.parse(page.demo.readouts());
  $('scene').toBlob((blob) => download(blob, `vibropiston-${page.preset}-tau${Math.round(r.tau)}.png`), 'image/png');
}

function toggleRecording() {
  if (page.recorder) {
    page.recorder.stop();
    return;
  }
  if (typeof MediaRecorder === 'undefined') {
    showMessages([t('page.no_recorder')]);
    return;
  }
  const chunks = [];
  const recorder = new MediaRecorder($('scene').captureStream(FRAMES_PER_SECOND), { mimeType: 'video/webm' });
  recorder.ondataavailable = (e) => chunks.push(e.data);
  recorder.onstop = () => {
    page.recorder = null;
    $('recording-mark').hidden = true;
    $('record').textContent = buttonLabel('toggle_recording', false);
    download(new Blob(chunks, { type: 'video/webm' }), `vibropiston-${page.preset}.webm`);
  };
  recorder.start();
  page.recorder = recorder;
  $('recording-mark').hidden = false;
  $('record').textContent = buttonLabel('toggle_recording', true);
}

// ---- readouts -------------------------------------------------------------------------

function updateRate(now) {
  const dt = (now - page.rate.time) / 1000;
  if (dt >= 1 && page.last) {
    const r = page.last;
    page.rate.value = ((r.tau - page.rate.tau) * r.scene.n) / 2 / dt;
    page.rate.tau = r.tau;
    page.rate.time = now;
    page.fps = page.framesInSecond / dt;
    page.framesInSecond = 0;
    $('rates').textContent = t('page.rates', { fps: page.fps.toFixed(0), rate: page.rate.value.toPrecision(3) });
  }
}

// ---- the frame loop ---------------------------------------------------------------------

function tick(now) {
  requestAnimationFrame(tick);
  if (page.failed) return;
  const moving = !page.paused || page.stepOnce;
  page.stepOnce = false;
  if (!moving && !page.dirty) return;  // a paused canvas stays exactly as it is
  page.dirty = false;
  const failure = page.demo.frame(moving ? page.speed / FRAMES_PER_SECOND : 0);
  if (failure) {
    page.failed = true;
    page.paused = true;
    showMessages([t('page.failure', { failure })]);
    syncControls();
    return;
  }
  ++page.frames;
  page.framesInSecond = (page.framesInSecond || 0) + 1;
  // The text and the charts at 10 and 5 per second: each update repaints part of the page,
  // which in software rendering costs as much as a frame of the scene.
  if (page.frames % page.readoutsEvery === 0 || !moving) {
    const r = JSON.parse(page.demo.readouts());
    page.last = r;
    showReadouts(page.controls.readouts, r);
    page.data.add(r);
    if (page.lesson) {
      const wasDone = page.lesson.done;
      page.lesson = JSON.parse(page.demo.lesson_status());
      showLesson(page.lesson);
      if (page.lesson.done && !wasDone) describe();  // (the step's answer, announced)
    }
    if (now - (page.describedAt || 0) > 10000) describe();  // a calm pace for a screen reader
    if (page.frames % page.chartsEvery === 0 || !moving) {
      showViewCaption(JSON.parse(page.demo.layout()), page.last);
      page.histogram.setLog(page.log);
      if (!r.settling) page.histogram.update(r.hist_range, r.hist_ell);
    }
    if (r.z_star !== null) page.trace.add(r.tau, r.z_star, r.restart_tau, page.frames % page.chartsEvery === 0);
  }
  updateRate(now);
}

// The page's language: ?lang= if it names one the page has, else the browser's (i18n.js);
// the HTML's own words (data-i18n, and data-i18n-label for an aria-label) put in it.
function chooseWords() {
  page.language = chooseLanguage(new URLSearchParams(location.search).get('lang'), navigator.languages || [navigator.language]);
  setLanguage(page.language);
  document.documentElement.lang = page.language;
  document.title = t('page.title');
  for (const e of document.querySelectorAll('[data-i18n]')) e.textContent = t(e.dataset.i18n);
  for (const e of document.querySelectorAll('[data-i18n-label]')) e.setAttribute('aria-label', t(e.dataset.i18nLabel));
}

async function main() {
  chooseWords();
  if (!document.createElement('canvas').getContext('webgl2')) {
    fatal(t('page.no_webgl2'));
    return;
  }
  let module;
  try {
    module = await createVibropiston();
  } catch (e) {
    fatal(t('page.not_loaded', { error: e }));
    return;
  }
  page.module = module;
  page.controls = JSON.parse(module.controls());
  page.speed = page.controls.pace.initial;
  page.demo = new module.Demo();
  makeButtons();  // (before the query: a lesson in it shows its step, with its buttons)
  applyQuery();
  const [width, height] = page.size || [1280, 720];
  const error = page.demo.open_canvas(width, height);
  if (error) {
    fatal(error);
    return;
  }
  page.data = new ClassData(page.controls.readouts);
  page.histogram = new HistogramChart($('hist-chart'), 370);
  page.trace = new TraceChart($('trace-chart'), 370);
  buildControls();
  syncControls();
  updateUrl();
  // a system that asks for reduced motion gets a still page until the user starts it
  if (window.matchMedia?.('(prefers-reduced-motion: reduce)').matches && !page.lesson) {
    page.paused = true;
    syncControls();
    showMessages([t('page.reduced_motion')]);
  }
  page.rate.time = performance.now();
  page.ready = true;
  page.dirty = true;
  requestAnimationFrame(tick);
}

main();
