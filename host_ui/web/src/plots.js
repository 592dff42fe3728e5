// Live plots (uPlot) of the last 10 s: newest status values appended, redrawn once per animation frame.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";

const WINDOW_S = 10;

export class LivePlot {
  constructor(el, series, yLabel) {
    this.n = series.length;
    this.data = [[], ...series.map(() => [])];
    this.dirty = false;
    this.draws = 0;
    const colors = ["#1f6fd1", "#e07b00", "#2f8f4e", "#b3261e"];
    this.u = new uPlot({
      width: el.clientWidth || 600,
      height: 150,
      scales: { x: { time: false } },
      axes: [{ label: "task time (s)" }, { label: yLabel }],
      series: [{ label: "t" }, ...series.map((s, i) => ({ label: s, stroke: colors[i % colors.length], width: 1.5 }))],
      legend: { live: false },
    }, this.data, el);
    new ResizeObserver(() => this.u.setSize({ width: el.clientWidth, height: 150 })).observe(el);
  }
  push(t, values) {
    const d = this.data;
    if (d[0].length && t < d[0][d[0].length - 1]) for (const a of d) a.length = 0;  // runtime restarted
    d[0].push(t);
    for (let i = 0; i < this.n; ++i) d[i + 1].push(values[i] ?? null);
    let cut = 0;
    while (cut < d[0].length && d[0][cut] < t - WINDOW_S) ++cut;
    if (cut) for (const a of d) a.splice(0, cut);
    this.dirty = true;
  }
  frame() {
    if (!this.dirty) return false;
    this.dirty = false;
    this.u.setData(this.data);
    ++this.draws;
    return true;
  }
}
