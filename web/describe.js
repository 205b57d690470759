// The scene in words, for assistive technology (issue 39): the piston's height and spread, the
// histogram's shape, and the lesson's state, from the module's readouts (their texts already
// rounded by the one formatter). app.js puts it in a polite live region at a calm pace, now on
// the `d` key, and when a lesson step's answer shows.

import { t, translatedStatus } from './i18n.js';

// The shape of P(ell) in words, from its moments (Gaussian: <ell^3> = 0, <ell^4> = 3).
function shape(r) {
  if (r.ell3 === null || r.ell4 === null || r.ell3 === undefined) return '';
  const skew = t(Math.abs(r.ell3) < 0.1 ? 'describe.gaussian' : r.ell3 > 0 ? 'describe.skew_up' : 'describe.skew_down');
  const tails = r.ell4 > 3.3 ? t('describe.heavy_tails') : r.ell4 < 2.7 ? t('describe.light_tails') : '';
  return ` ${t('describe.shape', { skew, tails, ell3: r.text.ell3, ell4: r.text.ell4 })}`;
}

// One paragraph for the readouts `r` and the lesson status `status` (or null).
export function describeScene(r, status) {
  let text = t('describe.height', { z: r.text.z_star });
  if (r.settling) text += ` ${t('describe.settling', { n: Math.round(r.settling_left) })}`;
  else {
    text += ` ${t('describe.mean', { L: r.text.L_star, sigma: r.text.sigma_star })}`;
    text += shape(r);
    if (r.text.tp_over_tl) text += ` ${t('describe.temperatures', { ratio: r.text.tp_over_tl })}`;
  }
  if (status) {
    const lesson = translatedStatus(status);
    text += ` ${t('describe.lesson', { title: lesson.title, step: lesson.step, steps: lesson.steps, label: lesson.watch_label })}`;
    text += ` ${lesson.done ? t('describe.done', { answer: lesson.answer }) : t('describe.running', { percent: Math.round(100 * lesson.progress) })}`;
  }
  return text;
}
