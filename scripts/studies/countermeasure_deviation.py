#!/usr/bin/env python3
"""Post-derailment deviation with each countermeasure, over frequency (docs/countermeasures.md).

Reads the limits of the countermeasures study (`quakerail sweep cases/studies/countermeasures.yaml
-o OUT`), then runs every device case of cases/countermeasures/ at each frequency with the same
input: FACTOR times the no-device car's first derailing amplitude there (so the car without a
device derails; a device may prevent it), five periods and FREE seconds after. Collects
summary.json post_derailment into OUT/deviation.csv and draws OUT/figures/deviation.png.

Usage: scripts/studies/countermeasure_deviation.py OUT [--factor 1.2] [--free 3] [-j 2]
       [--quakerail build/quakerail]
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEVICES = ["none", "guard", "l_guide", "stopper"]


def read_limits(path):
    first = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["first_derailing_amplitude_mm"]:
                first[(row["case"], float(row["frequency_hz"]))] = float(row["first_derailing_amplitude_mm"])
    return first


def run_one(args, device, f, amplitude_mm):
    out = os.path.join(args.out, "deviation", f"{device}_{f:g}Hz")
    cmd = [args.quakerail, "run", os.path.join(ROOT, "cases", "countermeasures", device + ".yaml"), "-o", out, "--force",
           "--set", f"excitation.sine.frequency_hz={f}", "--set", f"excitation.sine.amplitude_mm={amplitude_mm:g}",
           "--set", f"time.end_s={5.0 / f + args.free:g}"]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as fh:
        s = json.load(fh)
    p = s["post_derailment"][0]
    return {
        "device": device, "frequency_hz": f, "amplitude_mm": amplitude_mm, "status": s.get("status", ""),
        "derailed": int(p["derailed"]),
        "max_lateral_deviation_m": p["max_lateral_deviation_m"] if p["derailed"] else 0.0,
        "carbody_max_lateral_deviation_m": p["carbody_max_lateral_deviation_m"] if p["derailed"] else 0.0,
        "touched_adjacent_track": int(p["touched_adjacent_track_s"] is not None),
        "intruded_adjacent_vehicle_gauge": int(bool(p.get("intruded_adjacent_vehicle_gauge", False))),
        "device_peak_N": max([d["peak_normal_N"] for d in p["devices"]], default=0.0),
    }


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    labels = {"none": "no device", "guard": "guard", "l_guide": "L-shaped guide", "stopper": "stopper"}
    for d, marker in zip(DEVICES, "osd^"):
        pts = sorted((r["frequency_hz"], r["max_lateral_deviation_m"]) for r in rows if r["device"] == d)
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, label=labels[d])
    ax.set_xlabel("excitation frequency f [Hz]")
    ax.set_ylabel("largest wheelset deviation from\nthe track centre line after derailment [m]")
    ax.set_title("Post-derailment deviation, input 1.2 x the no-device limit", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=300)
    fig.savefig(os.path.splitext(path)[0] + ".svg")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--factor", type=float, default=1.2)
    ap.add_argument("--free", type=float, default=3.0)
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--quakerail", default=os.path.join(ROOT, "build", "quakerail"))
    args = ap.parse_args()
    first = read_limits(os.path.join(args.out, "limits.csv"))
    freqs = sorted({f for (c, f) in first if c == "none"})
    if not freqs:
        sys.exit("no derailing amplitude of case 'none' in limits.csv")
    jobs = [(d, f, args.factor * first[("none", f)]) for f in freqs for d in DEVICES]
    with cf.ThreadPoolExecutor(max_workers=args.j) as pool:
        rows = list(pool.map(lambda j: run_one(args, *j), jobs))
    path = os.path.join(args.out, "deviation.csv")
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    plot(rows, os.path.join(args.out, "figures", "deviation.png"))
    for r in rows:
        print(f"{r['device']:8s} {r['frequency_hz']:4.1f} Hz {r['amplitude_mm']:7.1f} mm  derailed {r['derailed']}  "
              f"deviation {r['max_lateral_deviation_m']:.3f} m  device peak {r['device_peak_N'] / 1e3:.0f} kN")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
