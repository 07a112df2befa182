// The live page's time chart: r~_ax and r~_tx [m] and theta~ [deg] of the current
// episode against episode time, three strips on one 2D canvas, each scaled to its data.
const SERIES = [
  { key: 'r_ax', label: 'r̃_ax [m]', colour: '#ff8c42' },
  { key: 'r_tx', label: 'r̃_tx [m]', colour: '#06d6a0' },
  { key: 'theta_deg', label: 'θ̃ [deg]', colour: '#ffd166' },
];

export class Chart {
  constructor(canvas) {
    this.canvas = canvas;
    this.clear();
  }

  clear() {
    this.episode = null;
    this.points = [];
    this.request();
  }

  // One telemetry frame; a new episode (or a restarted FSW: seq going back) starts a new chart.
  add(t) {
    const last = this.points[this.points.length - 1];
    if (t.episode !== this.episode || (last && t.seq < last.seq)) {
      this.episode = t.episode;
      this.points = [];
    }
    this.points.push(t);
    this.request();
  }

  request() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.draw(); });
  }

  draw() {
    const c = this.canvas, g = c.getContext('2d');
    const w = (c.width = c.clientWidth || 900), h = (c.height = c.clientHeight || 260);
    g.fillStyle = '#151a24';
    g.fillRect(0, 0, w, h);
    g.font = '12px system-ui, sans-serif';
    const p = this.points, left = 60, right = w - 10, strip = h / SERIES.length;
    const t0 = p.length ? p[0].t_s : 0, t1 = p.length ? Math.max(p[p.length - 1].t_s, t0 + 1) : 1;
    const x = (t) => left + (right - left) * (t - t0) / (t1 - t0);
    SERIES.forEach((s, i) => {
      const top = i * strip + 14, bottom = (i + 1) * strip - 6;
      const vals = p.map((q) => q[s.key]).filter((v) => Number.isFinite(v));
      const vmax = vals.length ? Math.max(...vals, 1e-9) * 1.1 : 1;
      const y = (v) => bottom - (bottom - top) * v / vmax;
      g.strokeStyle = '#2a3142';
      g.strokeRect(left, top, right - left, bottom - top);
      g.fillStyle = '#9fb3c8';
      g.fillText(s.label, 4, top + 10);
      g.fillText(vmax.toPrecision(3), 4, top + 24);
      g.fillText('0', 4, bottom);
      g.strokeStyle = s.colour;
      g.beginPath();
      p.forEach((q, k) => (k ? g.lineTo(x(q.t_s), y(q[s.key])) : g.moveTo(x(q.t_s), y(q[s.key]))));
      g.stroke();
    });
    g.fillStyle = '#9fb3c8';
    g.fillText(p.length ? `t = ${t0.toFixed(0)} … ${p[p.length - 1].t_s.toFixed(0)} s (episode ${this.episode})` : 'no telemetry yet', left + 4, h - 10);
  }
}
