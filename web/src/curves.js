// Weight curves on a canvas: one line per morph target over time, a playhead, and the phones.

const PALETTE = ['#ff6b6b', '#ffd166', '#06d6a0', '#4cc9f0', '#b388ff', '#f78c6b', '#90be6d', '#f15bb5', '#00bbf9', '#fee440'];

export class CurvesPlot {
  /** canvas: an HTMLCanvasElement; the plot fills its CSS size. */
  constructor(canvas) {
    this.canvas = canvas;
    this.data = null;
    this.segments = null;
    this.t = 0;
  }

  /**
   * data: {times (T,), values: flat T*N or [T][N], n, names}; segments: [{phoneme, start, end}] or null.
   * Shows at most `maxLines` curves: the ones that move most.
   */
  set(data, segments = null, maxLines = 8) {
    const { times, n } = data;
    const T = times.length;
    const at = Array.isArray(data.values[0])
      ? (k, i) => data.values[k][i]
      : (k, i) => data.values[k * n + i];
    const ranges = [];
    for (let i = 0; i < n; i++) {
      let lo = Infinity;
      let hi = -Infinity;
      for (let k = 0; k < T; k++) {
        const v = at(k, i);
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
      ranges.push({ i, lo, hi, span: hi - lo });
    }
    const shown = ranges.filter((r) => r.span > 1e-6).sort((a, b) => b.span - a.span).slice(0, maxLines);
    let lo = Math.min(0, ...shown.map((r) => r.lo));
    let hi = Math.max(1e-6, ...shown.map((r) => r.hi));
    if (hi - lo < 1e-6) hi = lo + 1;
    this.data = { times, at, names: data.names, shown, lo, hi, duration: times[T - 1] || 1 };
    this.segments = segments;
    this.draw();
  }

  setTime(t) {
    this.t = t;
    this.draw();
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth || 480;
    const h = c.clientHeight || 160;
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = '#121821';
    g.fillRect(0, 0, w, h);
    if (!this.data) {
      g.fillStyle = '#7d8a9c';
      g.font = '12px system-ui, sans-serif';
      g.fillText('Weight curves appear here after Speak.', 10, h / 2);
      return;
    }
    const { times, at, names, shown, lo, hi, duration } = this.data;
    const padL = 6;
    const padR = 128;
    const padT = 6;
    const padB = this.segments ? 22 : 8;
    const x = (t) => padL + (t / duration) * (w - padL - padR);
    const y = (v) => padT + (1 - (v - lo) / (hi - lo)) * (h - padT - padB);
    g.strokeStyle = '#2a3442';
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(padL, y(0));
    g.lineTo(w - padR, y(0));
    g.stroke();
    shown.forEach((r, s) => {
      g.strokeStyle = PALETTE[s % PALETTE.length];
      g.lineWidth = 1.5;
      g.beginPath();
      for (let k = 0; k < times.length; k++) {
        const px = x(times[k]);
        const py = y(at(k, r.i));
        if (k === 0) g.moveTo(px, py);
        else g.lineTo(px, py);
      }
      g.stroke();
      g.fillStyle = PALETTE[s % PALETTE.length];
      g.font = '11px system-ui, sans-serif';
      g.fillText(String(names[r.i]).slice(0, 20), w - padR + 8, padT + 12 + s * 14, padR - 12);
    });
    if (this.segments) {
      g.font = '10px ui-monospace, monospace';
      for (const seg of this.segments) {
        const x0 = x(seg.start);
        const x1 = x(seg.end);
        g.fillStyle = '#2a3442';
        g.fillRect(x0, h - padB + 4, 1, padB - 6);
        g.fillStyle = '#9aa7b8';
        const label = String(seg.phoneme);
        if (x1 - x0 > g.measureText(label).width + 2) g.fillText(label, x0 + 2, h - 6);
      }
    }
    g.strokeStyle = '#ffffff';
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(x(Math.min(this.t, duration)), padT);
    g.lineTo(x(Math.min(this.t, duration)), h - padB);
    g.stroke();
  }
}
