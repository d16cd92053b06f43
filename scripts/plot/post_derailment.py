#!/usr/bin/python3
"""After derailment: where the car goes and what it touches, from a run's output folder.

    /usr/bin/python3 scripts/plot/post_derailment.py OUTDIR [--car car1] [-o FIGURE.png]

Panels: (a) carbody lateral displacement relative to its section and roll; (b) the normal force of
every part pair that touched (part_contacts.csv), grouped by vehicle part kind; (c) the viaduct
cross-section (from OUTDIR/resolved_case.yaml's `viaduct`, the program's defaults where absent)
with the carbody's CG path relative to the section and the contact points of the last second.
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

DEFAULTS = {  # the case-file defaults of `viaduct` (docs/case_file.md)
    "slab_width_m": 2.34, "slab_thickness_m": 0.16, "mortar_thickness_m": 0.05, "roadbed_width_m": 2.54,
    "roadbed_thickness_m": 0.30, "parapet_inner_y_m": 3.0, "parapet_height_m": 2.0,
    "adjacent_track_y_m": -4.3, "far_parapet_inner_y_m": -7.3,
}
RAIL_TOP = 0.204  # rail top above the slab top [m] (rail 0.174 + fastening 0.030, the track defaults)


def read_csv(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        rows = [row for row in r]
    return head, rows


def cross_section(ax, v):
    """Draws the structure parts as rectangles in the section frame (y, z from the slab top)."""
    zs, zm = 0.0, -v["slab_thickness_m"]
    zr = zm - v["mortar_thickness_m"]
    zd = zr - v["roadbed_thickness_m"]
    hs, hr = v["slab_width_m"] / 2, v["roadbed_width_m"] / 2
    rects = []
    for y0 in (0.0, v["adjacent_track_y_m"]):
        rects += [(y0 - hs, zm, 2 * hs, zs - zm, "#b0b0b0"), (y0 - hs, zr, 2 * hs, zm - zr, "#d8c8a0"),
                  (y0 - hr, zd, 2 * hr, zr - zd, "#c8c8c8")]
    top = RAIL_TOP + v["parapet_height_m"]
    rects += [(v["far_parapet_inner_y_m"] - 0.2, zd - 0.3, v["parapet_inner_y_m"] - v["far_parapet_inner_y_m"] + 0.4, 0.3,
               "#a0a0a0"),
              (v["parapet_inner_y_m"], zd, 0.2, top - zd, "#909090"),
              (v["far_parapet_inner_y_m"] - 0.2, zd, 0.2, top - zd, "#909090")]
    for y, z, w, h, c in rects:
        ax.add_patch(plt.Rectangle((y, z), w, h, color=c, lw=0))
    for y0 in (0.0, v["adjacent_track_y_m"]):
        for s in (-1, 1):
            ax.add_patch(plt.Rectangle((y0 + s * 0.7535 - 0.036, RAIL_TOP - 0.174), 0.072, 0.174, color="#505050", lw=0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--car", default="car1")
    ap.add_argument("-o", "--output", default=None)
    a = ap.parse_args()
    head, rows = read_csv(os.path.join(a.outdir, "timeseries.csv"))
    data = np.array([[float(x) for x in row] for row in rows])
    ix = {n: i for i, n in enumerate(head)}
    t = data[:, 0]
    sec_y = data[:, ix[f"{a.car}.section.dy_m"]] if f"{a.car}.section.dy_m" in ix else 0 * t
    sec_z = data[:, ix[f"{a.car}.section.dz_m"]] if f"{a.car}.section.dz_m" in ix else 0 * t
    cy = data[:, ix[f"{a.car}.carbody.y_m"]] - sec_y
    cz = data[:, ix[f"{a.car}.carbody.z_m"]] - sec_z + RAIL_TOP  # from the slab top
    roll = data[:, ix[f"{a.car}.carbody.roll_rad"]]
    summary = json.load(open(os.path.join(a.outdir, "summary.json")))
    t_der = summary["derailment"]["t_s"] if summary.get("derailment") else None

    v = dict(DEFAULTS)
    resolved = os.path.join(a.outdir, "resolved_case.yaml")
    if os.path.exists(resolved):
        v.update((yaml.safe_load(open(resolved)) or {}).get("viaduct", {}) or {})

    fig, axs = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1, 1, 1.3]})
    ax = axs[0]
    ax.plot(t, 1e3 * cy, color="C0", label="carbody lateral, relative to the section")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("carbody lateral displacement [mm]")
    ax2 = ax.twinx()
    ax2.plot(t, np.degrees(roll), color="C3", label="carbody roll")
    ax2.set_ylabel("carbody roll [deg]")
    if t_der is not None:
        ax.axvline(t_der, color="k", ls=":", lw=1)
        ax.text(t_der, ax.get_ylim()[1], " first derailment", va="top", fontsize=9)
    ax.legend(loc="lower left", fontsize=9)
    ax2.legend(loc="upper left", fontsize=9)
    ax.set_title("(a) carbody motion")

    ax = axs[1]
    pc = os.path.join(a.outdir, "part_contacts.csv")
    last_points = []
    if os.path.exists(pc):
        _, prow = read_csv(pc)
        groups = {}
        for r in prow:
            tt, pair, fn = float(r[0]), r[1], float(r[2])
            vpart = pair.split("/")[0].split(".")[-1]
            track = pair.split("/")[1].split(".")[-1]
            key = f"{vpart} on {'rail' if track.startswith('rail') else track}"
            groups.setdefault(key, {}).setdefault(tt, 0.0)
            groups[key][tt] += fn
            if tt >= t[-1] - 1.0 and track in ("slab", "ca_mortar", "roadbed", "deck", "parapet", "far_parapet",
                                              "adjacent_slab", "adjacent_ca_mortar", "adjacent_roadbed"):
                last_points.append((float(r[7]), float(r[8])))
        for i, (k, series) in enumerate(sorted(groups.items())):
            ts = sorted(series)
            ax.semilogy(ts, [1e-3 * series[x] for x in ts], ".", ms=3, color=f"C{i % 10}", label=k)
        ax.legend(fontsize=8, loc="lower left")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("normal force, summed over the pairs [kN]")
    ax.set_title("(b) what touched what (part contact)")

    ax = axs[2]
    cross_section(ax, v)
    ax.plot(cy, cz, color="C0", lw=1, label="carbody CG path")
    ax.plot(cy[-1], cz[-1], "o", color="C0", label=f"carbody CG at {t[-1]:.1f} s")
    if last_points:
        p = np.array(last_points)
        ax.plot(p[:, 0], p[:, 1], "x", color="C3", ms=5, label="contact points, last second")
    ax.set_aspect("equal")
    ax.set_xlim(v["far_parapet_inner_y_m"] - 0.5, v["parapet_inner_y_m"] + 0.5)
    ax.set_ylim(-1.0, RAIL_TOP + v["parapet_height_m"] + 0.3)
    ax.set_xlabel("lateral position from the track centre [m]")
    ax.set_ylabel("height above the slab top [m]")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("(c) viaduct cross-section (section frame)")
    fig.tight_layout()
    out = a.output or os.path.join(a.outdir, "post_derailment.png")
    fig.savefig(out, dpi=300)  # as plot_common.DPI
    print(out)


if __name__ == "__main__":
    main()
