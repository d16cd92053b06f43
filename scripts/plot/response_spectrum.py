#!/usr/bin/env python3
"""Elastic response spectra written by `quakerail motion RECORD --spectrum -o DIR`: pseudo- and
absolute acceleration Sa [g], relative and pseudo-velocity Sv [m/s] and displacement Sd [m]
against the period, one line per damping ratio; log period axis.

Usage: response_spectrum.py DIR/spectra.csv --out PREFIX [--title TEXT] [--target TABLE.csv]
                            [--formats png,svg]
--target draws a target spectrum table (period [s], Sa [g], as `quakerail synth --target`).
"""
import argparse
import csv
import sys

import plot_common
from plot_common import plt

G = 9.80665


def read_spectra(path):
    by_damping = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            by_damping.setdefault(float(row["damping"]), []).append(row)
    return by_damping


def read_target(path):
    out = []
    for line in open(path):
        parts = line.replace(",", " ").split()
        if len(parts) != 2 or line.lstrip().startswith("#"):
            continue
        try:
            out.append((float(parts[0]), float(parts[1])))
        except ValueError:
            continue
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spectra_csv")
    p.add_argument("--out", required=True, help="output path without extension")
    p.add_argument("--title", default=None)
    p.add_argument("--target", default=None)
    p.add_argument("--formats", default="png,svg")
    a = p.parse_args()

    spectra = read_spectra(a.spectra_csv)
    if not spectra:
        sys.exit(f"{a.spectra_csv}: no spectral values")
    fig, axes = plt.subplots(1, 3, figsize=(12.8, 4.0))
    for i, (z, rows) in enumerate(sorted(spectra.items())):
        t = [float(r["period_s"]) for r in rows]
        lab, c = f"{100 * z:g} %", f"C{i}"
        axes[0].plot(t, [float(r["PSa_mps2"]) / G for r in rows], color=c, label=f"PSa {lab}")
        axes[0].plot(t, [float(r["Sa_mps2"]) / G for r in rows], color=c, ls=":", lw=1, label=f"Sa {lab}")
        axes[1].plot(t, [float(r["PSv_mps"]) for r in rows], color=c, label=f"PSv {lab}")
        axes[1].plot(t, [float(r["Sv_mps"]) for r in rows], color=c, ls=":", lw=1, label=f"Sv {lab}")
        axes[2].plot(t, [float(r["Sd_m"]) for r in rows], color=c, label=f"Sd {lab}")
    if a.target:
        tgt = read_target(a.target)
        axes[0].plot([x for x, _ in tgt], [y for _, y in tgt], "k--", lw=1.5, label="target")
    for ax, ylab in zip(axes, ["acceleration [g]", "velocity [m/s]", "displacement [m]"]):
        ax.set_xscale("log")
        ax.set_xlabel("period T [s]")
        ax.set_ylabel(ylab)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(a.title or "elastic response spectra (Nigam-Jennings)")
    fig.tight_layout()
    plot_common.save(fig, a.out, a.formats)


if __name__ == "__main__":
    main()
