// The class's data (issue 39): the readouts' time series as the page showed them, and P(ell)
// now, as CSV for a spreadsheet. The columns are the module's readouts table (each readout and,
// where it has one, its error), so a readout added to the table is a column here too; numbers
// keep full precision, an unknown one is empty.

export class ClassData {
  constructor(readoutTable) {
    this.columns = [];  // (the table's first readout is tau)
    for (const row of readoutTable) {
      this.columns.push(row.key);
      if (row.error_key) this.columns.push(row.error_key);
    }
    this.rows = [];
  }

  // One update of the readouts (the module's readouts() JSON), unless the time has not moved.
  add(r) {
    const last = this.rows[this.rows.length - 1];
    if (last && last[0] === r.tau) return;
    this.rows.push(this.columns.map((key) => r[key]));
  }

  clear() {
    this.rows = [];
  }

  readoutsCsv() {
    const cell = (v) => (typeof v === 'number' && Number.isFinite(v) ? String(v) : '');
    return [this.columns.join(','), ...this.rows.map((row) => row.map(cell).join(','))].join('\n') + '\n';
  }

  // P(ell) of the readouts `r`: each bin's centre and density, with the unit Gaussian's.
  static histogramCsv(r) {
    const n = r.hist_ell.length, range = r.hist_range;
    const lines = ['ell,P_ell,gaussian'];
    for (let k = 0; k < n; ++k) {
      const ell = -range + (2 * range * (k + 0.5)) / n;
      lines.push(`${ell},${r.hist_ell[k]},${Math.exp(-ell * ell / 2) / Math.sqrt(2 * Math.PI)}`);
    }
    return lines.join('\n') + '\n';
  }

  // "vibropiston-heavy-seed3": the files' names, after the scene and its seed.
  static stem(preset, r) {
    return `vibropiston-${preset}-seed${r.scene.seed}`;
  }
}
