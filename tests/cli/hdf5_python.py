"""The HDF5 example of docs/outputs.md runs on a real timeseries.h5 (h5py), and every dataset
matches timeseries.csv of the same run (numpy, 10 significant digits), units as attributes.
Usage: /usr/bin/python3 hdf5_python.py DOC RUNDIR"""
import os
import re
import subprocess
import sys

import h5py
import numpy as np

doc, run_dir = sys.argv[1], sys.argv[2]
blocks = re.findall(r"```python\n(.*?)```", open(doc).read(), re.S)
example = [b for b in blocks if "h5py" in b][0]
assert len(example.strip().splitlines()) <= 7, "the docs example is meant to be short"
path = os.path.join(run_dir, "timeseries.h5")
script = example.replace("out/single_car/timeseries.h5", path)
out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
assert out.returncode == 0, out.stderr
print("docs example printed:", out.stdout.strip())

names = open(os.path.join(run_dir, "timeseries.csv")).readline().strip().split(",")
csv = np.loadtxt(os.path.join(run_dir, "timeseries.csv"), delimiter=",", skiprows=1, ndmin=2)
seen = 1
with h5py.File(path, "r") as f:
    assert np.array_equal(np.float64([float("%.10g" % v) for v in f["t_s"][:]]), csv[:, 0])
    for g in f:
        if g == "t_s":
            continue
        d = f[g]
        cols = [str(c) for c in d.attrs["columns"]]
        assert len(d.attrs["units"]) == len(cols) == d.shape[1], g
        for j, c in enumerate(cols):
            a = np.float64([float("%.10g" % v) for v in d[:, j]])
            b = csv[:, names.index(c)]
            assert np.array_equal(a, b, equal_nan=True), (g, c)
            seen += 1
assert seen == len(names), (seen, len(names))
print(f"{seen} columns identical in HDF5 and CSV")
