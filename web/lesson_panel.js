// The page's lesson panel: a lesson step's status (the module's lesson_status()) shown in
// words, and a lesson file fetched from a link. The module plays the lessons
// (core/measure/lessons.hpp); app.js decides when. Its words are the page's language's (i18n.js).
import { t, translatedStatus } from './i18n.js';

const $ = (id) => document.getElementById(id);

// A lesson's text from a link, where the browser allows the fetch: a page served over http(s)
// and a lesson on its server or one that allows others (CORS); a page opened from disk fetches
// nothing. {text} or {message} naming the URL key and why.
export async function fetchLesson(address) {
  try {
    const response = await fetch(address);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    return { text: await response.text() };
  } catch (e) {
    return { message: t('url.lesson_not_fetched', { address, reason: e.message }) };
  }
}

// A step's claim in words (its check's parts: kind, sigmas, claimed, reference_step).
export function claimText(c) {
  return t(`claim.${c.kind}`, { sigmas: c.sigmas, value: c.claimed, step: c.reference_step });
}

// The panel for a step's status `status` (null: no lesson).
export function showLesson(status) {
  $('lesson-panel').hidden = !status;
  document.body.classList.toggle('lesson', !!status);  // (the embedded layout makes room for it)
  $('lesson').value = status && status.lesson > 0 ? String(status.lesson) : '';
  if (!status) return;
  const s = translatedStatus(status);
  $('lesson-title').textContent = s.lesson > 0 ? t('panel.heading', { number: s.lesson, title: s.title }) : t('panel.heading_file', { title: s.title });
  $('lesson-count').textContent = t('panel.count', { step: s.step, steps: s.steps });
  $('lesson-text').textContent = s.text;
  $('lesson-question').textContent = s.question;
  $('lesson-progress').value = s.progress;
  $('lesson-watch').textContent = t('panel.watch', { label: s.watch_label });
  $('lesson-answer').hidden = !s.done;
  $('lesson-answer').textContent = s.done ? s.answer : '';
  const c = s.check;
  let check = s.done ? '' : t('panel.wait');
  if (s.done && c.claim) {
    const verdict = t(c.holds === null ? 'panel.no_error' : c.holds ? 'panel.holds' : 'panel.does_not_hold');
    check = t('panel.claim', { label: s.watch_label, claim: claimText(c), verdict });
  }
  $('lesson-check').textContent = check;
  $('lesson-back').disabled = s.step === 1;
  $('lesson-next').disabled = s.step === s.steps;
}
