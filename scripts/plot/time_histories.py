#!/usr/bin/env python3
"""Time histories of one run (seed paper Fig. 10-12) from RUNDIR/timeseries.csv (or .h5).

Without --groups / --channels, the report figures whose channels exist:
  excitation   displacement and acceleration of every excited section (the input)
  wheel_rail   wheel/rail relative vertical and lateral displacement, with the case's lateral and
               drop criteria (derailment.lateral_limit_mm, drop_limit_mm)
  carbody      carbody CG lateral and vertical displacement relative to its track section, and
               roll, with the section's displacement (the excitation) drawn beside them
  safety       Y/Q, ΔQ/Q and wheel lift per wheel
  coupler      coupler buffer forces in X, Y, Z
  yaw_damper   force and stroke of the dampers (*damper.force_N, *damper.stroke_m) with the case's
               relief stroke (train.yaw_damper.relief_mm, windowed_dampers[].window_lo_m/hi_m)
and, for a generic case (no carN.* channels), also one figure per channel group.
Trains get one wheel_rail and safety figure per car (..._car1, ...), coloured by wheelset, solid
= left wheel, dashed = right. The first derailment from RUNDIR/summary.json (in a per-car figure:
of that car) is marked with its time and wheel.

--groups G ...    one figure per channel group of docs/outputs.md (bodies section floor elements
                  couplers wheels safety), one panel per quantity
--channels P ...  only channels whose name matches a glob (fnmatch) or, after 're:', a regex;
                  comma-separated or repeated; with --groups, within those groups
Exit 2 when the selection matches no channel or a group name is unknown.

Usage: time_histories.py RUNDIR [--out DIR] [--groups G ...] [--channels P ...]
                         [--formats png,svg] [--t-end S] [--carbody PATTERN]
"""
import argparse
import json
import os
import sys

import numpy as np

import channel_groups as cg
import plot_common
from plot_common import plt

SIDE_STYLE = {"left": "-", "right": "--"}


def load(path):
    """timeseries.csv or timeseries.h5 -> (names, columns) with columns[name] a numpy array."""
    if path.endswith(".h5"):
        import h5py  # Debian's python3-h5py; only needed for HDF5 outputs

        with h5py.File(path, "r") as f:
            names, col = ["t_s"], {"t_s": f["t_s"][:]}
            for g in f:
                if g == "t_s":
                    continue
                data = f[g][:]
                for i, n in enumerate(f[g].attrs["columns"]):
                    n = n.decode() if isinstance(n, bytes) else str(n)
                    names.append(n)
                    col[n] = data[:, i]
        return names, col
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return names, {n: data[:, i] for i, n in enumerate(names)}


class Panel:
    """One axes: a quantity with its unit, the (label, values, style) lines, threshold lines."""

    def __init__(self, quantity, unit, lines, limits=(), symbol=None):
        self.quantity, self.unit, self.lines, self.limits = quantity, unit, lines, list(limits)
        self.symbol = symbol or quantity


def wheel_style(name):
    """Colour by wheelset (C0, C1, ..), line style by side, for car1.wheelset2.left.*."""
    parts = name.split(".")
    ws = next((p for p in parts if p.startswith("wheelset")), None)
    style = {"ls": SIDE_STYLE.get(next((p for p in parts if p in SIDE_STYLE), ""), "-")}
    if ws and ws[8:].isdigit():
        style["color"] = f"C{(int(ws[8:]) - 1) % 10}"
    return style


def label_of(name, strip_prefix):
    base = name.rsplit(".", 1)[0]
    return base[len(strip_prefix):] if strip_prefix and base.startswith(strip_prefix) else base


def channel_panels(chans, col, limits_of=lambda s: (), strip_prefix=""):
    """One panel per quantity (channel suffix), in the order the quantities first appear."""
    by_suffix = {}
    for c in chans:
        by_suffix.setdefault(cg.suffix(c), []).append(c)
    panels = []
    for s, cs in by_suffix.items():
        q, unit, k = cg.quantity(cs[0])
        lines = [(label_of(c, strip_prefix), col[c] * k, wheel_style(c)) for c in sorted(cs, key=cg.natural_key)]
        panels.append(Panel(q, unit, lines, limits_of(s), cg.symbol(cs[0])))
    return panels


def report_figures(names, col, lim, carbody_glob):
    """{figure name: [Panel]} of the report figures whose channels exist."""
    figs = {}
    sections = sorted({n.rsplit(".", 1)[0] for n in names if cg.group_of(n, names) == "section"}, key=cg.natural_key)
    if sections:
        figs["excitation"] = channel_panels([f"{s}.{q}" for q in ("dy_m", "dz_m", "ay_mps2", "az_mps2") for s in sections
                                             if np.any(col.get(f"{s}.{q}", np.zeros(1)) != 0)], col)

    def wheel_limits(s):
        if s == "dy_rel_m" and "lateral_mm" in lim:
            return [(v, f"lateral criterion {v:+g} mm") for v in (lim["lateral_mm"], -lim["lateral_mm"])]
        if s == "dz_rel_m" and "drop_mm" in lim:
            return [(-lim["drop_mm"], f"drop criterion {-lim['drop_mm']:g} mm")]
        return []

    for fig, suffixes in (("wheel_rail", ("dz_rel_m", "dy_rel_m")), ("safety", ("Y_Q", "dQ_Q", "lift_m"))):
        cars = sorted({cg.car_of(n) for n in names if cg.suffix(n) in suffixes and cg.car_of(n)}, key=cg.natural_key) or [None]
        for car in cars:
            chans = [n for n in names if cg.suffix(n) in suffixes and (car is None or cg.car_of(n) == car)]
            chans.sort(key=lambda n: suffixes.index(cg.suffix(n)))
            if chans:
                name = fig if len(cars) == 1 else f"{fig}_{car}"
                figs[name] = channel_panels(chans, col, wheel_limits, f"{car}." if car else "")

    # Carbody displacements relative to the car's section, with the section's displacement.
    import fnmatch

    bodies = sorted({n.rsplit(".", 1)[0] for n in names if cg.group_of(n, names) == "bodies"
                     and fnmatch.fnmatchcase(n.rsplit(".", 1)[0].lower(), carbody_glob)}, key=cg.natural_key)
    if bodies:
        excitation = []
        for i, b in enumerate(bodies):
            sec = f"{cg.car_of(b)}.section.dy_m" if cg.car_of(b) else None
            if sec in col and np.any(col[sec] != 0):
                excitation.append((f"{cg.car_of(b)}.section (excitation)", 1e3 * col[sec], {"color": f"C{i % 10}", "ls": ":"}))
        panels = [Panel("track section lateral displacement (the excitation)", "mm", excitation, symbol="d_y")] if excitation else []
        for axis, q in (("y", "lateral"), ("z", "vertical")):
            lines, relative = [], True
            for i, b in enumerate(bodies):
                if f"{b}.{axis}_m" not in col:
                    continue
                car = cg.car_of(b)
                sec = f"{car}.section.d{axis}_m" if car else None
                v = 1e3 * (col[f"{b}.{axis}_m"] - col[f"{b}.{axis}_m"][0])
                if sec in col:
                    lines.append((f"{b} − {car}.section", v - 1e3 * col[sec], {"color": f"C{i % 10}"}))
                else:
                    lines.append((f"{b} (from its initial pose)", v, {"color": f"C{i % 10}"}))
                    relative = False
            if lines:
                panels.append(Panel(f"carbody {q} displacement" + (" relative to the track section" if relative else ""),
                                    "mm", lines, symbol=axis + (" − d_" + axis if relative else "")))
        roll = [f"{b}.roll_rad" for b in bodies if f"{b}.roll_rad" in col]
        panels += channel_panels(roll, col)
        figs["carbody"] = panels

    coupler = [n for n in names if cg.group_of(n, names) == "couplers" and cg.suffix(n) in ("fx_N", "fy_N", "fz_N")]
    if coupler:
        figs["coupler"] = channel_panels(sorted(coupler, key=lambda n: cg.suffix(n)), col)
    dampers = [n for n in names if n.endswith(("damper.force_N", "damper.stroke_m"))]
    if dampers:
        def relief(s):
            if s != "stroke_m":
                return []
            windows = {w for pat, w in lim.get("relief_mm", {}).items() if any(cg.matches(n.rsplit(".", 1)[0], [pat]) for n in dampers)}
            return [(v, f"relief stroke {v:+g} mm") for lo, hi in sorted(windows) for v in (lo, hi)]
        figs["yaw_damper"] = channel_panels(sorted(dampers, key=lambda n: cg.suffix(n)), col, relief)
    return {k: v for k, v in figs.items() if v}


def group_figures(names, col, groups, lim, keep_zero=False):
    """{group (per car for trains' wheel groups): [Panel]} of the channels in `names`; channels
    that are zero throughout are left out unless keep_zero (they were asked for by name)."""
    figs = {}
    for g in groups:
        chans = [n for n in names if n != "t_s" and cg.group_of(n, names) == g
                 and (keep_zero or np.any(np.nan_to_num(col[n]) != 0))]
        if not chans:
            continue
        cars = sorted({cg.car_of(n) for n in chans if cg.car_of(n)}, key=cg.natural_key)
        split = g in ("wheels", "safety") and len(cars) > 1
        for car in cars if split else [None]:
            cs = [n for n in chans if car is None or cg.car_of(n) == car]

            def limits(s, c=cs):
                if s == "stroke_m":
                    return [(v, f"window {v:+g} mm") for pat, (lo, hi) in lim.get("relief_mm", {}).items()
                            if any(cg.matches(n.rsplit(".", 1)[0], [pat]) for n in c) for v in (lo, hi)]
                if s == "dy_rel_m" and "lateral_mm" in lim:
                    return [(v, f"lateral criterion {v:+g} mm") for v in (lim["lateral_mm"], -lim["lateral_mm"])]
                return []
            figs[f"{g}_{car}" if car else g] = channel_panels(cs, col, limits, f"{car}." if car else "")
    return figs


def first_derailment(summary, car=None):
    """(t, wheel) of the first derailment criterion reached (by a wheel of `car`), else None."""
    hits = [(c["t_s"], c["wheel"]) for c in summary.get("derailment_criteria") or []
            if car is None or c["wheel"].startswith(car + ".")]
    d = summary.get("derailment")
    if car is None and not hits and d:
        hits = [(d["t_s"], d.get("wheel", ""))]
    return min(hits) if hits else None


def draw(name, panels, t, derail, out, formats):
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.0, 0.6 + 2.0 * len(panels)), sharex=True, squeeze=False,
                             layout="constrained")
    first_labels = [label for label, _, _ in panels[0].lines]  # one legend when every panel has the same lines
    for ax, pn in zip(axes[:, 0], panels):
        for label, y, style in pn.lines:
            ax.plot(t, y, lw=0.9, label=label, **style)
        for value, text in pn.limits:
            ax.axhline(value, color="r", lw=0.7, ls="--")
            ax.annotate(text, (0.99, value), xycoords=("axes fraction", "data"), ha="right",
                        va="bottom" if value >= 0 else "top", fontsize=7, color="r", annotation_clip=True)
        if pn.limits:
            lo, hi = ax.get_ylim()
            vals = [v for v, _ in pn.limits]
            pad = 0.08 * (max(hi, *vals) - min(lo, *vals))
            ax.set_ylim(min(lo, min(vals) - pad), max(hi, max(vals) + pad))
        if derail is not None:
            t_derail, wheel = derail
            ax.axvline(t_derail, color="k", lw=0.7, ls=":")
            ax.annotate(f"derailed {t_derail:.3f} s ({wheel})", (t_derail, 0.97), xycoords=("data", "axes fraction"),
                        xytext=(3, 0), textcoords="offset points", ha="left", va="top", fontsize=7)
        ax.set_ylabel(f"{pn.symbol} [{pn.unit}]", fontsize=8)
        ax.set_title(pn.quantity, fontsize=8, loc="left")
        ax.grid(True, lw=0.3, alpha=0.6)
        n = len(pn.lines)
        labels = [label for label, _, _ in pn.lines]
        if n <= 24 and (ax is axes[0, 0] or labels != first_labels):
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1 if n <= 8 else 2,
                      frameon=False, borderaxespad=0)
    axes[-1, 0].set_xlabel("time t [s]")
    fig.suptitle(name.replace("_", " "), fontsize=9)
    return plot_common.save(fig, os.path.join(out, name), formats)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir")
    p.add_argument("--out", default=None, help="figure folder (default RUNDIR/figures)")
    p.add_argument("--groups", nargs="*", default=None, help=f"channel groups: {' '.join(cg.GROUPS)}")
    p.add_argument("--channels", nargs="*", default=None, help="channel name globs, or 're:REGEX'")
    p.add_argument("--carbody", default="*carbody*", help="glob (lower case) of carbody body names")
    p.add_argument("--formats", default="png,svg")
    p.add_argument("--t-end", type=float, default=None, help="last time drawn [s] (default: the whole run)")
    a = p.parse_args()

    groups = [g for v in a.groups or [] for g in v.split(",") if g]
    bad = [g for g in groups if g not in cg.GROUPS]
    if bad:
        print(f"time_histories.py: unknown channel group {', '.join(bad)}; allowed: {', '.join(cg.GROUPS)}", file=sys.stderr)
        sys.exit(2)
    path = os.path.join(a.run_dir, "timeseries.csv")
    if not os.path.exists(path):
        path = os.path.join(a.run_dir, "timeseries.h5")  # outputs.format: hdf5
    if not os.path.exists(path):
        print(f"{os.path.join(a.run_dir, 'timeseries.csv')}: not found (nor timeseries.h5)", file=sys.stderr)
        sys.exit(2)
    names, col = load(path)
    if a.t_end is not None:
        keep = col["t_s"] <= a.t_end
        col = {n: v[keep] for n, v in col.items()}
    t = col["t_s"]
    summary = os.path.join(a.run_dir, "summary.json")
    summary = json.load(open(summary)) if os.path.exists(summary) else {}
    lim = cg.thresholds(a.run_dir)
    out = a.out or os.path.join(a.run_dir, "figures")

    patterns = cg.split_patterns(a.channels)
    if patterns or groups:
        chosen = [n for n in names if n != "t_s" and (not patterns or cg.matches(n, patterns))]
        figs = group_figures(chosen, col, groups or cg.GROUPS, lim, keep_zero=bool(patterns))
        if patterns and not groups and figs:  # one figure of the chosen channels, whatever their group
            figs = {"channels": [pn for f in figs.values() for pn in f]}
        what = f"channels {' '.join(patterns)}" if patterns else ""
        what += (" in " if what else "") + (f"groups {' '.join(groups)}" if groups else "")
    else:
        railway = any(cg.car_of(n) for n in names)
        figs = report_figures(names, col, lim, a.carbody)
        if not railway:  # a generic case: the figures that apply, and one per channel group
            figs.pop("excitation", None)
            figs.update(group_figures(names, col, cg.GROUPS, lim))
        what = "any channel group"
    if not figs:
        print(f"{path}: no channel matches {what}", file=sys.stderr)
        sys.exit(2)
    for name, panels in figs.items():
        car = name.rsplit("_", 1)[-1] if cg.car_of(name.rsplit("_", 1)[-1] + ".") else None  # wheel_rail_car2
        draw(name, panels, t, first_derailment(summary, car), out, a.formats)


if __name__ == "__main__":
    main()
