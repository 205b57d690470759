// The page's lesson panel: a lesson step's status (the module's lesson_status()) shown in
// words, and a lesson file fetched from a link. The module plays the lessons
// (core/measure/lessons.hpp); app.js decides when.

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
    return { message: `URL key 'lesson_url' = '${address}': the lesson could not be fetched (${e.message}); no lesson started` };
  }
}

// The panel for a step's status `s` (null: no lesson).
export function showLesson(s) {
  $('lesson-panel').hidden = !s;
  $('lesson').value = s && s.lesson > 0 ? String(s.lesson) : '';
  if (!s) return;
  $('lesson-title').textContent = s.lesson > 0 ? `Lesson ${s.lesson}: ${s.title}` : `Lesson: ${s.title}`;
  $('lesson-count').textContent = `Step ${s.step} of ${s.steps}`;
  $('lesson-text').textContent = s.text;
  $('lesson-question').textContent = s.question;
  $('lesson-progress').value = s.progress;
  $('lesson-watch').textContent = `watch ${s.watch_label}`;
  $('lesson-answer').hidden = !s.done;
  $('lesson-answer').textContent = s.done ? s.answer : '';
  const c = s.check;
  let check = s.done ? '' : 'The answer shows once the step has run.';
  if (s.done && c.claim) {
    const verdict = c.holds === null ? 'no error yet' : c.holds ? 'holds' : 'does not hold';
    check = `The claim, ${s.watch_label} ${c.claim}: ${verdict}.`;
  }
  $('lesson-check').textContent = check;
  $('lesson-back').disabled = s.step === 1;
  $('lesson-next').disabled = s.step === s.steps;
}
