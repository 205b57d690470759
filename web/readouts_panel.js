// The page's readouts table and the caption saying what the canvas shows, from the module's
// readouts() and layout() JSON (their texts already rounded by the one formatter).

const $ = (id) => document.getElementById(id);
const fixed = (v, digits) => (v === null || v === undefined ? 'n/a' : v.toFixed(digits));  // (null: none can be estimated)

// The readouts table's rows (the module's manifest, `readoutTable`); statistics wait for the transient.
export function showReadouts(readoutTable, r) {
  const t = r.text;  // each estimate to its error's precision, n/a where none
  const rows = readoutTable.filter((row) => row.shown === 'always').map((row) => [row.label, t[row.key]]);
  if (r.settling) rows.push(['settling', `${fixed(r.settling_left, 0)} collisions per particle to go`]);
  else for (const row of readoutTable) if (row.shown === 'measuring') rows.push([row.label, t[row.key]]);
  rows.push(['speeds coloured in', `|v| / ${r.speed_unit_name}`]);
  $('readouts').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td class="value">${v}</td></tr>`).join('');
  $('readouts').dataset.settling = r.settling ? '1' : '0';
}

// How the density profile is made (core/measure/frame.hpp's profile): averaged since the
// statistics restarted, with the exact equilibrium profile beside it in equilibrium.
function profileText(r) {
  if (!r || r.settling || r.profile_tau === null) return ' (this instant\'s, while settling)';
  const exact = r.scene.wall === 'thermal' && r.scene.alpha === 1 && r.scene.alpha_p === 1;
  return ` (bars: averaged over the last ${Math.round(r.profile_tau)} collisions per particle` +
    (exact ? '; light line: the exact equilibrium profile, point particles corrected to first order in density for the disks\' size)' : ')');
}

// What the canvas shows (`layout`, the module's), in words: the movie's overlay labels its
// views; the page says it here. `r`: the last readouts shown.
export function showViewCaption(layout, r) {
  let text = '';
  if (layout.mode === 'stretched') {
    const v = layout.stretched;
    const stretch = v.w / (v.x1 - v.x0) / v.pixels_per_unit;
    text = `Stretched view: the whole column, x scaled up ${stretch.toFixed(1)} times, disks as dots over the gas's ` +
      `density profile${profileText(r)}; orange: the piston's running mean L and the band L ± σ_Z. Press v for the true-aspect views.`;
  } else if (layout.mode === 'both') text = `Left: the whole column at true aspect, its density profile${profileText(r)} and the close-up's window; right: the close-up under the piston.`;
  else if (layout.mode === 'column') text = `The whole column at true aspect, with its density profile${profileText(r)}.`;
  else text = 'The close-up under the piston, at true aspect.';
  $('view-caption').textContent = text;
}
