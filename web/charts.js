// The two live charts beside the scene, drawn with uPlot: the time-weighted histogram of ell
// with the unit Gaussian (linear or log scale), and the strip chart of Z*(tau) with the
// statistics' last restart marked.
import uPlot from './uPlot.esm.js';
import { t } from './i18n.js';

const axisStyle = { stroke: '#aab', grid: { stroke: '#2a2e38' }, ticks: { stroke: '#2a2e38' } };

function gaussian(x) {
  return Math.exp(-0.5 * x * x) / Math.sqrt(2 * Math.PI);
}

export class HistogramChart {
  constructor(element, width) {
    this.element = element;
    this.width = width;
    this.log = false;
    this.make();
  }
  make() {
    if (this.plot) this.plot.destroy();
    const options = {
      width: this.width,
      height: 170,
      title: t(this.log ? 'chart.histogram_log' : 'chart.histogram'),
      scales: { x: { time: false, range: [-5, 5] }, y: this.log ? { distr: 3, range: [1e-4, 1] } : { range: [0, 0.6] } },
      axes: [{ ...axisStyle }, { ...axisStyle, size: 44 }],
      legend: { show: false },
      cursor: { show: false },
      series: [
        {},
        { label: t('chart.histogram'), stroke: '#7fb3ff', fill: '#7fb3ff44', paths: uPlot.paths.stepped({ align: 1 }), points: { show: false } },
        { label: t('chart.gaussian'), stroke: '#ffb347', width: 1.5, points: { show: false } },
      ],
    };
    this.plot = new uPlot(options, [[0], [0], [0]], this.element);
  }
  setLog(log) {
    if (log === this.log) return;
    this.log = log;
    this.make();
  }
  update(range, densities) {
    const n = densities.length;
    if (n === 0) return;
    const x = [], y = [], g = [];
    for (let k = 0; k < n; ++k) {
      const lo = -range + (2 * range * k) / n;
      x.push(lo);
      y.push(this.log ? Math.max(densities[k], 1e-6) : densities[k]);
      g.push(gaussian(lo + range / n));
    }
    x.push(range);
    y.push(y[n - 1]);
    g.push(gaussian(range));
    this.plot.setData([x, y, g]);
  }
}

export class TraceChart {
  constructor(element, width) {
    this.tau = [];
    this.z = [];
    this.restart = -1;
    this.plot = new uPlot(
      {
        width,
        height: 130,
        title: t('chart.trace'),
        scales: { x: { time: false } },
        axes: [{ ...axisStyle }, { ...axisStyle, size: 44 }],
        legend: { show: false },
        cursor: { show: false },
        series: [{}, { stroke: '#9fdf9f', points: { show: false } }],
        hooks: { draw: [(u) => this.markRestart(u)] },
      },
      [[], []],
      element,
    );
  }
  // The statistics' last restart as a vertical line.
  markRestart(u) {
    if (!(this.restart >= 0) || this.tau.length === 0 || this.restart < this.tau[0]) return;
    const x = u.valToPos(this.restart, 'x', true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = '#ff7070';
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  }
  add(tau, z, restart, redraw = true) {
    if (this.tau.length && tau <= this.tau[this.tau.length - 1]) return;
    this.tau.push(tau);
    this.z.push(z);
    this.restart = restart;
    const keep = 600;
    if (this.tau.length > keep) {
      this.tau.splice(0, this.tau.length - keep);
      this.z.splice(0, this.z.length - keep);
    }
    if (redraw) this.plot.setData([this.tau, this.z]);
  }
  clear() {
    this.tau = [];
    this.z = [];
    this.plot.setData([[], []]);
  }
}
