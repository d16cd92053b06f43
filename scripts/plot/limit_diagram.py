#!/usr/bin/env python3
"""Derailment-limit diagram (seed paper Fig. 9 and 13): the amplitude just before derailment
versus frequency, one series per excitation case, with guide lines of constant acceleration
a = A (2 pi f)^2, i.e. A = a / (2 pi f)^2.

Usage: limit_diagram.py OUTDIR/limits.csv --out PREFIX [--scale loglog|linear]
                        [--accelerations 5 10 15] [--title TEXT] [--formats png,svg]
Tasks that never derailed up to to_mm (empty limit and first derailing amplitude) are drawn as
open triangles at to_mm when limits.json beside limits.csv gives it.
"""
import argparse
import json
import math
import os
import sys

import numpy as np
from matplotlib import ticker

import plot_common
from plot_common import plt


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("limits_csv")
    p.add_argument("--out", required=True, help="output path without extension")
    p.add_argument("--scale", choices=["loglog", "linear"], default="loglog")
    p.add_argument("--accelerations", type=float, nargs="*", default=[5.0, 10.0, 15.0],
                   help="guide lines of constant acceleration [m/s^2]")
    p.add_argument("--title", default=None)
    p.add_argument("--formats", default="png,svg")
    a = p.parse_args()

    cases = plot_common.read_limits(a.limits_csv)
    if not cases:
        sys.exit(f"{a.limits_csv}: no tasks")
    meta_path = os.path.join(os.path.dirname(os.path.abspath(a.limits_csv)), "limits.json")
    meta = json.load(open(meta_path)) if os.path.exists(meta_path) else {}
    to_mm = meta.get("to_mm")

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    markers = "osD^v<>pXh"
    freqs = [f for rows in cases.values() for f, _, _ in rows]
    f_lo, f_hi = min(freqs), max(freqs)
    if f_hi <= f_lo:
        f_lo, f_hi = f_lo * 0.8, f_hi * 1.25

    # One series per excitation case; never-derailing tasks as open triangles at to_mm.
    for i, (name, rows) in enumerate(sorted(cases.items())):
        pts = [(f, lim) for f, lim, _ in rows if lim is not None]
        line = None
        if pts:
            line, = ax.plot([f for f, _ in pts], [v for _, v in pts], marker=markers[i % len(markers)],
                            ms=4, lw=1.2, label=name)
        never = [f for f, lim, first in rows if lim is None and first is None]
        if never and to_mm:
            ax.plot(never, [to_mm] * len(never), ls="none", marker="^", mfc="none",
                    color=line.get_color() if line else None,
                    label=f"{name}: no derailment up to {to_mm:g} mm")

    # Guide lines of constant acceleration, A [mm] = 1000 a / (2 pi f)^2, over the data's range
    # (a factor 2 either way on log axes).
    y_lo, y_hi = ax.get_ylim()
    if a.scale == "loglog":
        values = [v for line in ax.get_lines() for v in line.get_ydata() if v > 0]
        if values:
            y_lo, y_hi = min(values) / 2, max(values) * 2
    else:
        y_lo, y_hi = 0, y_hi * 1.2
    f = np.geomspace(f_lo, f_hi, 200) if a.scale == "loglog" else np.linspace(f_lo, f_hi, 200)
    for acc in a.accelerations:
        amp = 1000.0 * acc / (2 * math.pi * f) ** 2
        ax.plot(f, amp, color="0.55", lw=0.8, ls="--")
        # The label sits on the line where it is well inside the frame (clipped to it).
        inside = np.nonzero((amp >= y_lo * 1.3) & (amp <= y_hi / 1.3) & (f <= f_lo + 0.85 * (f_hi - f_lo)))[0]
        if inside.size:
            k = inside[len(inside) * 3 // 4]
            ax.text(f[k], amp[k], f"{acc:g} m/s²", fontsize=7, color="0.3", ha="center", va="center",
                    clip_on=True, bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85})

    # Which side is which: above a limit curve the car derails, below it it does not (arrows from
    # the middle point of the first series).
    pts = next((p_ for _, rows in sorted(cases.items()) for p_ in [[(f_, v) for f_, v, _ in rows if v is not None]] if p_), None)
    if pts:
        kw = {"fontsize": 8, "ha": "center", "textcoords": "offset points", "annotation_clip": True,
              "arrowprops": {"arrowstyle": "<-", "lw": 0.8, "color": "0.2", "shrinkA": 1, "shrinkB": 3}}
        mid = pts[len(pts) // 2]
        ax.annotate("derailed", mid, xytext=(0, 30), va="bottom", **kw)
        ax.annotate("safe", mid, xytext=(0, -30), va="top", **kw)

    if a.scale == "loglog":
        ax.set_xscale("log")
        ax.set_yscale("log")
        y_lo = max(y_lo, 1e-3)
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(ticker.FormatStrFormatter("%g"))
            # Minor labels at 2, 3 and 5 times a power of ten only, so that they do not overlap.
            axis.set_minor_formatter(ticker.FuncFormatter(
                lambda v, _: f"{v:g}" if round(v / 10 ** math.floor(math.log10(v)), 6) in (2.0, 3.0, 5.0) else ""))
    ax.set_ylim(y_lo, y_hi)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude just before derailment [mm]")
    ax.set_title(a.title or meta.get("study", "derailment limit"))
    ax.grid(True, which="both", lw=0.3, alpha=0.6)
    ax.legend(fontsize=8)
    plot_common.save(fig, a.out, a.formats)


if __name__ == "__main__":
    main()
