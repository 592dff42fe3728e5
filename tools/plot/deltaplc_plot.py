#!/usr/bin/env python3
"""Figures of the deltaplc host tools, drawn with matplotlib from data files the C++ writes.

usage: deltaplc_plot.py figure SPEC.json [SPEC.json ...]

A SPEC is a JSON object:
  {"out": "fig.png", "csv": "fig.csv", "title": "...", "x": "t_s", "xlabel": "time (s)",
   "panels": [{"ylabel": "...", "yscale": "linear" | "log", "ymin": 0 (optional),
               "series": [{"column": "...", "label": "...", "dashed": false, "color": "C0"}],
               "hlines": [{"y": 54.5, "label": "limit"}]}],
   "notes": ["one line per remark, printed under the panels (e.g. runs left out and why)"]}
Paths are relative to the SPEC's folder. One column of the CSV is the x axis; empty cells are gaps.
Conventions: the x axis starts at 0 (a 0 tick on time axes), legends sit right of the panels (they
never cover the data or the axis labels), log panels drop values <= 0 and show three decades.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    cols = {h: [] for h in head}
    for r in body:
        for h, v in zip(head, r):
            cols[h].append(float(v) if v not in ("", "nan") else math.nan)
    return cols


def draw(spec_path):
    base = os.path.dirname(os.path.abspath(spec_path))
    with open(spec_path) as f:
        spec = json.load(f)
    cols = read_csv(os.path.join(base, spec["csv"]))
    x = cols[spec.get("x", "t_s")]
    panels = spec["panels"]
    notes = spec.get("notes", [])
    height = 2.9 * len(panels) + 0.9 + 0.22 * len(notes)
    fig, axes = plt.subplots(len(panels), 1, figsize=(10.5, height), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, p in zip(axes, panels):
        log = p.get("yscale") == "log"
        for i, s in enumerate(p["series"]):
            y = cols[s["column"]]
            if log:
                y = [v if v > 0 else math.nan for v in y]
            ax.plot(x, y, linestyle="--" if s.get("dashed") else "-", linewidth=1.3,
                    color=s.get("color", f"C{i}"), label=s["label"])
        for h in p.get("hlines", []):
            ax.axhline(h["y"], color="red", linestyle=":", linewidth=1.0, label=h.get("label"))
        if log:
            ax.set_yscale("log")
            vals = [v for s in p["series"] for v in cols[s["column"]] if v > 0]
            if vals:  # three decades below the largest value: start-up transients do not stretch the axis
                ax.set_ylim(bottom=max(min(vals), 1e-3 * max(vals)))
        elif "ymin" in p:
            ax.set_ylim(bottom=p["ymin"])
        ax.set_ylabel(p["ylabel"])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    finite = [v for v in x if not math.isnan(v)]
    axes[-1].set_xlim(0.0, max(finite) if finite else 1.0)
    axes[-1].set_xlabel(spec.get("xlabel", "time (s)"))
    fig.suptitle(spec.get("title", ""), fontsize=11)
    bottom = (0.22 * len(notes) + 0.15) / height if notes else None
    for i, n in enumerate(notes):
        fig.text(0.01, (0.22 * (len(notes) - i) - 0.1) / height, n, fontsize=8, ha="left", va="bottom")
    fig.tight_layout(rect=(0, bottom or 0, 1, 1))
    out = os.path.join(base, spec["out"])
    fig.savefig(out, dpi=90, pil_kwargs={"optimize": True})
    plt.close(fig)
    return out


def main(argv):
    if len(argv) < 3 or argv[1] != "figure":
        print(__doc__, file=sys.stderr)
        return 2
    for spec in argv[2:]:
        try:
            draw(spec)
        except (OSError, ValueError, KeyError, IndexError) as e:
            print(f"deltaplc_plot: {spec}: {e}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
