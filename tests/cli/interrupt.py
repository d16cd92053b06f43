#!/usr/bin/env python3
"""A run stopped by a signal: exit code 130, summary.json status "interrupted" with the time
reached, the time series kept, the console says so.
Usage: interrupt.py EXE CASE OUTDIR SIGNAL(INT|TERM)"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

exe, case, out, sig = sys.argv[1:5]
shutil.rmtree(out, ignore_errors=True)
proc = subprocess.Popen([exe, "run", case, "-o", out, "--set", "time.end_s=1000"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.monotonic() + 60
while not os.path.exists(os.path.join(out, "timeseries.csv")):
    if proc.poll() is not None or time.monotonic() > deadline:
        sys.exit(f"the run ended or never started writing: {proc.communicate()}")
    time.sleep(0.05)
time.sleep(1.0)
proc.send_signal(signal.SIGINT if sig == "INT" else signal.SIGTERM)
try:
    stdout, stderr = proc.communicate(timeout=60)
except subprocess.TimeoutExpired:
    proc.kill()
    sys.exit("the run did not stop within 60 s of the signal")
if proc.returncode != 130:
    sys.exit(f"exit code {proc.returncode}, expected 130\n{stdout}\n{stderr}")
with open(os.path.join(out, "summary.json")) as f:
    s = json.load(f)
if s["status"] != "interrupted" or not 0 < s["t_reached_s"] < 1000:
    sys.exit(f"summary.json: status {s['status']}, t_reached_s {s['t_reached_s']}")
with open(os.path.join(out, "timeseries.csv")) as f:
    rows = sum(1 for _ in f)
if rows < 3:
    sys.exit(f"timeseries.csv has {rows} lines")
if "INTERRUPTED at t = " not in stdout or "interrupted" not in stderr:
    sys.exit(f"the console does not say the run was interrupted:\n{stdout}\n{stderr}")
print(f"interrupted at t = {s['t_reached_s']} s, {rows} lines kept: {stdout.strip()}")
