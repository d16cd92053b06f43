#!/usr/bin/env python3
"""Derailment fragility of a suite study: the fraction of runs that derailed at each intensity
level (markers sized by the number of runs), the lognormal fit by maximum likelihood and its
bootstrap percentile band, one colour per case; median and beta in the legend.

Usage: fragility.py OUTDIR --out PREFIX [--formats png,svg]
Reads OUTDIR/fragility.csv, fragility_band.csv and fragility_fit.json (quakerail sweep).
"""
import argparse
import csv
import json
import os
import sys

import plot_common
from plot_common import plt

UNITS = {"pga": "PGA [m/s$^2$]", "pgv": "PGV [m/s]", "housner_si": "Housner SI [m]", "japanese_si": "SI [m/s]"}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("outdir")
    p.add_argument("--out", required=True, help="output path without extension")
    p.add_argument("--formats", default="png,svg")
    a = p.parse_args()

    counts = rows(os.path.join(a.outdir, "fragility.csv"))
    if not counts:
        sys.exit(f"{a.outdir}/fragility.csv: no levels")
    band_path = os.path.join(a.outdir, "fragility_band.csv")
    band = rows(band_path) if os.path.exists(band_path) else []
    fit = json.load(open(os.path.join(a.outdir, "fragility_fit.json")))
    im = counts[0]["im"]

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for i, name in enumerate(sorted({r["case"] for r in counts})):
        color = f"C{i}"
        c = fit["cases"].get(name, {})
        pts = [r for r in counts if r["case"] == name]
        ax.scatter([float(r["im_value"]) for r in pts], [float(r["probability"]) for r in pts],
                   s=[12 + 4 * int(r["runs"]) for r in pts], color=color, zorder=3,
                   label=f"{name}: derailed / runs")
        b = [r for r in band if r["case"] == name]
        if c.get("status") == "ok" and b:
            x = [float(r["im_value"]) for r in b]
            ax.fill_between(x, [float(r["probability_lo"]) for r in b], [float(r["probability_hi"]) for r in b],
                            color=color, alpha=0.2, lw=0, label="95 % bootstrap band")
            ax.plot(x, [float(r["probability_fit"]) for r in b], color=color,
                    label=f"lognormal: median {c['median']:.3g}, $\\beta$ {c['beta']:.2f}"
                          + (" ($\\beta$ not identified: separated outcomes)" if c.get("separated") else ""))
        elif c:
            ax.text(0.02, 0.95 - 0.06 * i, f"{name}: {c.get('message', c.get('status'))}", transform=ax.transAxes,
                    fontsize=8, color=color)
    ax.set_xscale("log")
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel(UNITS.get(im, im))
    ax.set_ylabel("probability of derailment")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title(f"{fit.get('study', '')}: derailment fragility")
    plot_common.save(fig, a.out, a.formats)


if __name__ == "__main__":
    main()
