#!/usr/bin/env python3
"""Macro benchmarks: the flagship cases end to end and the scheme comparison, in one JSON file.

Runs `quakerail run` on the bundled single-car and three-car cases and `quakerail compare` on
them, and writes OUT (default benchmarks/results/macro.json) with, per run, wall time, simulated
time, real-time factor, steps, evaluations and derailment, and per comparison the rows of
work_precision.csv. Usage (from the repository root, after scripts/setup.sh):

    python3 benchmarks/run_macro.py [--out FILE] [--only runs|compare|scaling] [--end-s T]

`--only scaling` runs the cost-per-car table of issue 17: cases/sixteen_car_in_phase_1Hz.yaml with
`train.cars` = 1, 3, 6, 12, 16 for 5 s, with ImEx (the stoppers' breakpoints passed, as the case
has it, and located) and with the central difference, then the whole 15-s sixteen-car case.

`--end-s T` shortens every case to T seconds (a smoke run; the numbers in benchmarks/README.md
are from the full cases). Nothing else should run on the machine while it measures.
"""
import argparse
import csv
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The flagship runs: (name, case file, extra --set overrides).
RUNS = [
    ("single_car_520mm", "cases/single_car_sine_0p5Hz_520mm.yaml", []),
    ("single_car_100mm_no_derailment", "cases/single_car_sine_0p5Hz_520mm.yaml",
     ["excitation.sine.amplitude_mm=100"]),
    ("three_car_car1_only_520mm", "cases/three_car_car1_only_0p5Hz_520mm.yaml", []),
    ("three_car_in_phase_1Hz", "cases/three_car_in_phase_1Hz.yaml", []),
]

# The comparisons of issue 7: ImEx against the central difference (and variants) on both cases;
# the second imex variant of the single car is ImEx with ARKODE's own Newton settings.
# (name, case, schemes, levels, reference rtol)
COMPARES = [
    ("single_car_520mm", "cases/single_car_sine_0p5Hz_520mm.yaml",
     "cd,imex,imex:max_nonlinear_iters=0:predictor=-1:jacobian_reuse_on_retry=false,imex:imex_table=ARK548L2SA",
     3, 1e-9),
    # At rtol 1e-8 the three-car reference run failed (Newton convergence, step size collapse at
    # 6.68 s, after the derailment); 1e-7 is used.
    ("three_car_car1_only_520mm", "cases/three_car_car1_only_0p5Hz_520mm.yaml", "cd,imex", 3, 1e-7),
]


# The cost-per-car table: (cars, scheme) for 5 s of the in-phase 1 Hz / 30 mm case.
SCALING_CASE = "cases/sixteen_car_in_phase_1Hz.yaml"
SCALING_CARS = [1, 3, 6, 12, 16]
# (label, scheme, stoppers' breakpoints located): the case passes them (docs/solvers.md "Events").
SCALING_SCHEMES = [("imex", "imex", "false"), ("imex_located", "imex", "true"), ("cd", "cd", "false")]
SCALING_END_S = 5.0


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def run_case(exe, name, case, sets, end_s, tmp):
    out = os.path.join(tmp, name)
    cmd = [exe, "run", os.path.join(ROOT, case), "-o", out]
    for s in sets + ([f"time.end_s={end_s}"] if end_s else []):
        cmd += ["--set", s]
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if proc.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)} exited with {proc.returncode}:\n{proc.stderr}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if summary["status"] != "ok" or summary["solver"]["steps"] <= 0:
        raise RuntimeError(f"{' '.join(cmd)}: status {summary['status']}, {summary['solver']['steps']} steps")
    return {
        "name": name, "case": case, "overrides": sets, "command": " ".join(cmd[1:]),
        "status": summary["status"], "process_wall_time_s": round(wall, 3),
        "wall_time_s": summary["wall_time_s"], "simulated_time_s": summary["simulated_time_s"],
        "real_time_factor": summary["real_time_factor"], "solver": summary["solver"],
        "derailment": summary.get("derailment"),
    }


def run_compare(exe, name, case, schemes, levels, reference_rtol, end_s, tmp):
    out = os.path.join(tmp, "compare_" + name)
    cmd = [exe, "compare", os.path.join(ROOT, case), "-o", out, "--schemes", schemes, "--levels", str(levels),
           "--reference-rtol", str(reference_rtol), "--no-plot"]
    if end_s:
        cmd += ["--set", f"time.end_s={end_s}"]
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited with {proc.returncode}:\n{proc.stderr}")
    with open(os.path.join(out, "work_precision.csv")) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != levels * len(schemes.split(",")):
        raise RuntimeError(f"{' '.join(cmd)}: {len(rows)} rows in work_precision.csv")
    for r in rows:
        for k in ("wall_time_s", "err_rel_lateral_mm", "err_carbody_roll_rad", "derailment_time_s",
                  "derailment_time_error_s"):
            r[k] = float(r[k])
        for k in ("rhs_evals", "steps"):
            r[k] = int(r[k])
        r["derailed"] = r["derailed"] == "true"
    return {"name": name, "case": case, "command": " ".join(cmd[1:]), "wall_time_s": round(wall, 3), "rows": rows}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "macro.json"))
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "quakerail"))
    ap.add_argument("--only", choices=["runs", "compare", "scaling"])
    ap.add_argument("--end-s", type=float, default=0.0, help="shorten every case to this end time [s]")
    ap.add_argument("--select", default="", help="comma-separated names of the runs/comparisons to do (default: all)")
    a = ap.parse_args()
    if not os.access(a.exe, os.X_OK):
        sys.exit(f"run_macro: {a.exe} not found; build first (bash scripts/setup.sh)")
    result = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": git_commit(), "cpu": cpu_model(), "cores": os.cpu_count(), "end_s_override": a.end_s or None,
        "paper_reference": "LS-DYNA, about 45 min per 15-s three-car case on a dual-core PC (Goto et al. 2025)",
        "runs": [], "compare": [], "scaling": [],
    }
    selected = set(filter(None, a.select.split(",")))
    with tempfile.TemporaryDirectory(prefix="quakerail_macro_") as tmp:
        if a.only not in ("compare", "scaling"):
            for name, case, sets in RUNS:
                if selected and name not in selected:
                    continue
                r = run_case(a.exe, name, case, sets, a.end_s, tmp)
                print(f"{name:34} wall {r['wall_time_s']:8.2f} s  RTF {r['real_time_factor']:7.3f}  "
                      f"steps {r['solver']['steps']:7}  jac {r['solver']['jacobian_evals']:6}", flush=True)
                result["runs"].append(r)
        if a.only == "scaling":
            for label, scheme, located in SCALING_SCHEMES:
                for cars in SCALING_CARS:
                    name = f"in_phase_{cars}_cars_{label}"
                    r = run_case(a.exe, name, SCALING_CASE, [f"train.cars={cars}", f"solver.scheme={scheme}",
                                                            f"solver.locate_spring_breakpoints={located}"],
                                 a.end_s or SCALING_END_S, tmp)
                    r["cars"], r["scheme"], r["breakpoints_located"] = cars, scheme, located == "true"
                    r["wall_per_car_s"] = round(r["wall_time_s"] / cars, 4)
                    print(f"{name:34} wall {r['wall_time_s']:8.2f} s  per car {r['wall_per_car_s']:7.3f} s  "
                          f"steps {r['solver']['steps']:7}  jac {r['solver']['jacobian_evals']:6}", flush=True)
                    result["scaling"].append(r)
            r = run_case(a.exe, "sixteen_car_in_phase_15s_imex", SCALING_CASE, [], a.end_s, tmp)
            print(f"{'sixteen_car_in_phase_15s_imex':34} wall {r['wall_time_s']:8.2f} s  RTF {r['real_time_factor']:7.3f}  "
                  f"steps {r['solver']['steps']:7}  jac {r['solver']['jacobian_evals']:6}", flush=True)
            result["runs"].append(r)
        if a.only not in ("runs", "scaling"):
            for name, case, schemes, levels, reference_rtol in COMPARES:
                if selected and name not in selected:
                    continue
                try:
                    c = run_compare(a.exe, name, case, schemes, levels, reference_rtol, a.end_s, tmp)
                except RuntimeError as e:  # recorded; the other measurements are kept
                    print(f"compare {name}: FAILED: {e}", flush=True)
                    result["compare"].append({"name": name, "case": case, "error": str(e)})
                    continue
                print(f"compare {name:26} {c['wall_time_s']:8.1f} s", flush=True)
                for r in c["rows"]:
                    print(f"  {r['scheme']:30} {r['setting']:12} wall {r['wall_time_s']:8.2f} s  "
                          f"err_lat {r['err_rel_lateral_mm']:9.3g} mm  err_roll {r['err_carbody_roll_rad']:9.3g} rad",
                          flush=True)
                result["compare"].append(c)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
