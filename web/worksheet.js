// A lesson's worksheet (issue 39): its questions laid out for print, each with the step's
// settings, the readout it watches with space to write its value and error, and the link back
// to the step. `?print=1` (with a lesson) and the lesson panel's Worksheet button show it; the
// page's print style prints it alone. In the page's language (i18n.js).
import { t, translated, translatedLesson } from './i18n.js';

const escape = (text) => String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

// The settings a step starts from: its preset (or the step before's scene) and its slider changes.
function settings(step) {
  const parts = [step.preset ? t('sheet.preset', { name: translated(`table.preset.${step.preset}.name`, step.preset) }) : t('sheet.as_before')];
  for (const [key, value] of step.set || []) parts.push(`${key} = ${value}`);
  return parts.join(', ');
}

// The worksheet's HTML for `lesson` (the manifest's form); `link(k)` the URL of step k (1-based,
// null for a lesson from a file).
export function worksheetHtml(lesson, link) {
  const steps = lesson.steps.map((step, k) => {
    const url = link(k + 1);
    return `<li class="sheet-step"><p>${escape(step.text)}</p>
      <p class="sheet-settings">${escape(t('sheet.settings', { settings: settings(step), run: step.run }))}</p>
      <p class="sheet-question"><strong>${escape(step.question)}</strong></p>
      <p class="sheet-readout">${escape(step.watch_label)} = <span class="blank"></span> ± <span class="blank short"></span></p>
      <div class="sheet-answer" aria-label="${escape(t('sheet.answer_space'))}"></div>
      ${url ? `<p class="sheet-link">${escape(t('sheet.link'))} <a href="${escape(url)}">${escape(url)}</a></p>` : ''}</li>`;
  });
  return `<h2>${escape(lesson.title)}</h2><p>${escape(lesson.summary)}</p>
    <p class="sheet-name">${escape(t('sheet.name'))} <span class="blank"></span> ${escape(t('sheet.date'))} <span class="blank short"></span></p>
    <ol>${steps.join('')}</ol>`;
}

// Shows the worksheet of `lesson` (built-in number `number`, 0 for a lesson from a file) in
// place of the page; printing prints it alone (style.css).
export function showWorksheet(lesson, number) {
  const base = `${location.origin}${location.pathname}`;
  const sheet = document.getElementById('worksheet');
  sheet.innerHTML = worksheetHtml(translatedLesson(lesson, number > 0), (k) => (number > 0 ? `${base}?lesson=${number}&step=${k}` : null));
  sheet.hidden = false;
  document.body.classList.add('print');
}
