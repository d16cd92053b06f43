#!/usr/bin/env python3
"""Time histories of one run (seed paper Fig. 10-12) from RUNDIR/timeseries.csv. One figure per
channel group whose channels exist:
  wheel_rail   wheel/rail relative vertical and lateral displacement (*.dz_rel_m, *.dy_rel_m),
               with the +-70 mm lateral derailment criterion
  carbody      carbody CG lateral and vertical displacement and roll (bodies named *carbody*,
               or --carbody PATTERN)
  coupler      coupler buffer force in X, Y, Z (*.buffer_1.f?_N, *.buffer_2.f?_N)
  yaw_damper   yaw damper force and stroke with the +-40 mm relief lines (*damper.force_N,
               *damper.stroke_m)
The derailment time from RUNDIR/summary.json, if any, is marked on every panel.

Usage: time_histories.py RUNDIR [--out DIR] [--groups wheel_rail carbody coupler yaw_damper]
                         [--carbody PATTERN] [--relief-mm 40] [--criterion-mm 70]
                         [--formats png,svg] [--t-end S]
--t-end draws the time axis only up to S seconds (e.g. before a derailed car leaves the modelled
structure), so that the axes' ranges follow the part of the run that is shown.
"""
import argparse
import fnmatch
import json
import math
import os
import sys

import numpy as np

import plot_common
from plot_common import plt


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


def match(names, patterns):
    return [n for n in names if any(fnmatch.fnmatchcase(n, p) for p in patterns)]


def panels_for(group, names, carbody):
    """[(title, channels, scale, unit, zero_start)] of a group; empty if its channels are absent."""
    if group == "wheel_rail":
        return [("wheel/rail relative vertical displacement", match(names, ["*.dz_rel_m"]), 1e3, "mm", False),
                ("wheel/rail relative lateral displacement", match(names, ["*.dy_rel_m"]), 1e3, "mm", False)]
    if group == "carbody":
        def body(q):
            return [n for n in names if fnmatch.fnmatchcase(n.rsplit(".", 1)[0].lower(), carbody)
                    and n.endswith("." + q)]
        return [("carbody CG lateral displacement", body("y_m"), 1e3, "mm", True),
                ("carbody CG vertical displacement", body("z_m"), 1e3, "mm", True),
                ("carbody roll", body("roll_rad"), 180 / math.pi, "deg", False)]
    if group == "coupler":
        return [(f"coupler buffer force {ax.upper()}", match(names, [f"*.buffer_?.f{ax}_N"]), 1e-3, "kN", False)
                for ax in "xyz"]
    if group == "yaw_damper":
        return [("yaw damper force", match(names, ["*damper.force_N"]), 1e-3, "kN", False),
                ("yaw damper stroke", match(names, ["*damper.stroke_m"]), 1e3, "mm", False)]
    raise ValueError(group)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir")
    p.add_argument("--out", default=None, help="figure folder (default RUNDIR/figures)")
    p.add_argument("--groups", nargs="*", default=["wheel_rail", "carbody", "coupler", "yaw_damper"])
    p.add_argument("--carbody", default="*carbody*", help="glob (lower case) of carbody body names")
    p.add_argument("--relief-mm", type=float, default=40.0, help="yaw damper relief stroke [mm]")
    p.add_argument("--criterion-mm", type=float, default=70.0, help="lateral derailment criterion [mm]")
    p.add_argument("--formats", default="png,svg")
    p.add_argument("--t-end", type=float, default=None, help="last time drawn [s] (default: the whole run)")
    a = p.parse_args()

    csv_path = os.path.join(a.run_dir, "timeseries.csv")
    if not os.path.exists(csv_path):
        csv_path = os.path.join(a.run_dir, "timeseries.h5")  # outputs.format: hdf5
    if not os.path.exists(csv_path):
        sys.exit(f"{os.path.join(a.run_dir, 'timeseries.csv')}: not found (nor timeseries.h5)")
    names, col = load(csv_path)
    if a.t_end is not None:
        keep = col["t_s"] <= a.t_end
        col = {n: v[keep] for n, v in col.items()}
    t = col["t_s"]
    t_derail = None
    summary = os.path.join(a.run_dir, "summary.json")
    if os.path.exists(summary):
        d = json.load(open(summary)).get("derailment")
        t_derail = d.get("t_s") if d else None
    out = a.out or os.path.join(a.run_dir, "figures")

    # One figure per group with channels; one panel per quantity.
    drawn = 0
    for group in a.groups:
        panels = [pn for pn in panels_for(group, names, a.carbody) if pn[1]]
        if not panels:
            continue
        fig, axes = plt.subplots(len(panels), 1, figsize=(7.0, 2.3 * len(panels)), sharex=True, squeeze=False)
        for ax, (title, chans, scale, unit, zero_start) in zip(axes[:, 0], panels):
            for c in chans:
                y = col[c] * scale
                ax.plot(t, y - y[0] if zero_start else y, lw=0.9, label=c)
            # Threshold lines: the damper relief stroke, the lateral derailment criterion.
            limit = a.relief_mm if group == "yaw_damper" and unit == "mm" else \
                a.criterion_mm if group == "wheel_rail" and "lateral" in title else None
            for s in (limit, -limit) if limit else ():
                ax.axhline(s, color="r", lw=0.7, ls="--")
            if t_derail is not None:
                ax.axvline(t_derail, color="k", lw=0.7, ls=":")
            ax.set_ylabel(f"[{unit}]")
            ax.set_title(title, fontsize=9)
            ax.grid(True, lw=0.3, alpha=0.6)
            if len(chans) <= 8:
                ax.legend(fontsize=6, loc="best")
        axes[-1, 0].set_xlabel("time [s]")
        plot_common.save(fig, os.path.join(out, group), a.formats)
        drawn += 1
    if drawn == 0:
        sys.exit(f"{csv_path}: none of the channel groups {a.groups} is present")


if __name__ == "__main__":
    main()
