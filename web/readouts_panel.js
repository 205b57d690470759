// The page's readouts table and the caption saying what the canvas shows, from the module's
// readouts() and layout() JSON (their texts already rounded by the one formatter), in the
// page's language (i18n.js).
import { t, translated } from './i18n.js';

const $ = (id) => document.getElementById(id);
const fixed = (v, digits) => (v === null || v === undefined ? 'n/a' : v.toFixed(digits));  // (null: none can be estimated)

// The readouts table's rows (the module's manifest, `readoutTable`); statistics wait for the transient.
export function showReadouts(readoutTable, r) {
  // (r.text: each estimate to its error's precision, n/a where none)
  const label = (row) => translated(`table.readout.${row.key}.label`, row.label);
  const rows = readoutTable.filter((row) => row.shown === 'always').map((row) => [label(row), r.text[row.key]]);
  if (r.settling) rows.push([t('readouts.settling'), t('readouts.to_go', { n: fixed(r.settling_left, 0) })]);
  else for (const row of readoutTable) if (row.shown === 'measuring') rows.push([label(row), r.text[row.key]]);
  rows.push([t('readouts.speeds'), `|v| / ${r.speed_unit_name}`]);
  $('readouts').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td class="value">${v}</td></tr>`).join('');
  $('readouts').dataset.settling = r.settling ? '1' : '0';
}

// How the density profile is made (core/measure/frame.hpp's profile): averaged since the
// statistics restarted, with the exact equilibrium profile beside it in equilibrium.
function profileText(r) {
  if (!r || r.settling || r.profile_tau === null) return t('view.profile_settling');
  const exact = r.scene.wall === 'thermal' && r.scene.alpha === 1 && r.scene.alpha_p === 1;
  return t(exact ? 'view.profile_exact' : 'view.profile_averaged', { tau: Math.round(r.profile_tau) });
}

// What the canvas shows (`layout`, the module's), in words: the movie's overlay labels its
// views; the page says it here. `r`: the last readouts shown.
export function showViewCaption(layout, r) {
  let text;
  if (layout.mode === 'stretched') {
    const v = layout.stretched;
    const stretch = v.w / (v.x1 - v.x0) / v.pixels_per_unit;
    text = t('view.stretched', { stretch: stretch.toFixed(1), profile: profileText(r) });
  } else if (layout.mode === 'both') text = t('view.both', { profile: profileText(r) });
  else if (layout.mode === 'column') text = t('view.column', { profile: profileText(r) });
  else text = t('view.closeup');
  $('view-caption').textContent = text;
}
