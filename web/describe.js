// The scene in words, for assistive technology (issue 39): the piston's height and spread, the
// histogram's shape, and the lesson's state, from the module's readouts (their texts already
// rounded by the one formatter). app.js puts it in a polite live region at a calm pace, now on
// the `d` key, and when a lesson step's answer shows.

// The shape of P(ell) in words, from its moments (Gaussian: <ell^3> = 0, <ell^4> = 3).
function shape(r) {
  if (r.ell3 === null || r.ell4 === null || r.ell3 === undefined) return '';
  const skew = Math.abs(r.ell3) < 0.1 ? 'close to the Gaussian' : r.ell3 > 0 ? 'skewed, with longer excursions upward' : 'skewed, with longer excursions downward';
  const tails = r.ell4 > 3.3 ? ', with heavier tails than the Gaussian' : r.ell4 < 2.7 ? ', with lighter tails than the Gaussian' : '';
  return ` The histogram of its excursions is ${skew}${tails} (<ell^3> ${r.text.ell3}, <ell^4> ${r.text.ell4}).`;
}

// One paragraph for the readouts `r` and the lesson status `lesson` (or null).
export function describeScene(r, lesson) {
  let text = `The piston is at height ${r.text.z_star}.`;
  if (r.settling) text += ` The statistics wait for the gas to settle: ${Math.round(r.settling_left)} collisions per particle to go.`;
  else {
    text += ` Its mean height L* is ${r.text.L_star}; it wanders about it by sigma*_Z = ${r.text.sigma_star}.`;
    text += shape(r);
    if (r.text.tp_over_tl) text += ` The piston's temperature over the gas's below it, T_P/T_L, is ${r.text.tp_over_tl}.`;
  }
  if (lesson) {
    text += ` Lesson: ${lesson.title}, step ${lesson.step} of ${lesson.steps}, watching ${lesson.watch_label}:`;
    text += lesson.done ? ` done. ${lesson.answer}` : ` ${Math.round(100 * lesson.progress)}% run.`;
  }
  return text;
}
