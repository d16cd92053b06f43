"""Opens a quakerail animation with VTK's own readers: the .pvd index and every file it lists.

Usage: /usr/bin/python3 read_vtk.py OUTDIR/vtk/animation.pvd MOVING_BODIES [STATIC_BODIES [MIN_WIDTH_M]]
Checks that every file is VTK XML binary (zlib-compressed raw appended data, no ASCII arrays),
that each body frame parses with one piece per moving body and triangles, that the bodies move,
that the static part is one file written once, and that the names are zero-padded (they sort in
time order). With wheels_NNNNNN.vtp (railway cases): one vertex per wheel with the contact
arrays, whose values equal OUTDIR/timeseries.csv at the frame times, and the `derailed` flag of
each wheel set exactly when summary.json's derailment_criteria has it reaching a criterion.
Prints the bytes per frame.
"""
import csv
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import vtk

pvd, moving = sys.argv[1], int(sys.argv[2])
static_bodies = int(sys.argv[3]) if len(sys.argv) > 3 else 0
min_width_m = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0  # lateral extent of the first frame
vtk_dir = os.path.dirname(pvd)
out_dir = os.path.dirname(vtk_dir)
datasets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
steps = {}
for ds in datasets:
    steps.setdefault(float(ds.get("timestep")), []).append(ds.get("file"))
times = sorted(steps)
assert len(times) >= 2, f"{pvd}: {len(times)} frames"
frames = [next(f for f in steps[t] if f.startswith("frame_")) for t in times]
assert all(re.fullmatch(r"frame_\d{6}\.vtp", n) for n in frames), frames[:3]
assert frames == sorted(frames) and len(set(frames)) == len(frames), "frame names do not sort in time order"
wheels = [next((f for f in steps[t] if f.startswith("wheels_")), None) for t in times]
statics = {f for t in times for f in steps[t] if f == "static.vtp"}
assert len(statics) == (1 if static_bodies else 0), f"static part: {statics}"
assert all(len(steps[t]) == len(steps[times[0]]) for t in times), "every time lists the same parts"


def read(name):
    path = os.path.join(vtk_dir, name)
    head = open(path, "rb").read(4096).decode("latin-1")
    assert 'compressor="vtkZLibDataCompressor"' in head and 'format="appended"' in head, f"{name}: not compressed binary"
    assert 'format="ascii"' not in head and 'format="binary"' not in head, f"{name}: inline arrays"
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


if static_bodies:
    r = read("static.vtp")
    assert r.GetNumberOfPieces() == static_bodies, f"static.vtp: {r.GetNumberOfPieces()} pieces"
bounds = []
for name in frames:
    r = read(name)
    assert r.GetNumberOfPieces() == moving, f"{name}: {r.GetNumberOfPieces()} pieces, expected {moving}"
    out = r.GetOutput()
    assert out.GetNumberOfPolys() >= 12 * moving, f"{name}: {out.GetNumberOfPolys()} triangles"
    assert out.GetCellData().GetArray("body") is not None, f"{name}: no body array"
    bounds.append(out.GetBounds())
assert bounds[0][3] - bounds[0][2] >= min_width_m, f"first frame {bounds[0][3] - bounds[0][2]:.2f} m across, expected >= {min_width_m} m (the viaduct)"
moved = max(abs(b[2] - bounds[0][2]) for b in bounds)
assert moved > 1e-3, "bodies do not move between frames"

# Wheel data against the time series and the summary.
checked = 0
if any(wheels):
    assert all(wheels), "a frame without its wheels file"
    with open(os.path.join(out_dir, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    header, table = rows[0], [[float(v) for v in row] for row in rows[1:]]
    t_col = [row[0] for row in table]
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    reached = {}
    for c in summary.get("derailment_criteria") or []:
        reached[c["wheel"]] = min(c["t_s"], reached.get(c["wheel"], math.inf))
    wheel_names = [h[: -len(".Q_N")] for h in header if h.endswith(".Q_N")]
    for t, name in zip(times, wheels):
        out = read(name).GetOutput()
        pd = out.GetPointData()
        assert out.GetNumberOfVerts() == len(wheel_names), f"{name}: {out.GetNumberOfVerts()} wheels"
        for arr in ("Q_N", "Y_N", "Y_Q", "dQ_Q", "lift_m", "rail_normal_N", "flange_contact", "rail_contact", "derailed"):
            assert pd.GetArray(arr) is not None and pd.GetArray(arr).GetNumberOfTuples() == len(wheel_names), f"{name}: {arr}"
        row = min(range(len(t_col)), key=lambda i: abs(t_col[i] - t))
        if abs(t_col[row] - t) > 1e-9:
            continue  # a frame between output times
        for k, w in enumerate(wheel_names):
            for q in ("Q_N", "Y_N", "lift_m"):
                want, got = table[row][header.index(f"{w}.{q}")], pd.GetArray(q).GetValue(k)
                assert (math.isnan(want) and math.isnan(got)) or abs(got - want) <= 1e-6 * max(1.0, abs(want)), \
                    f"{name}: {w}.{q} = {got}, timeseries.csv {want} at t = {t}"
            flag = pd.GetArray("derailed").GetValue(k)
            assert flag == (1 if reached.get(w, math.inf) <= t else 0), f"{name}: {w} derailed = {flag} at t = {t}"
        checked += 1
    assert checked >= 2, f"only {checked} frames at output times"

sizes = [os.path.getsize(os.path.join(vtk_dir, n)) for n in frames + [w for w in wheels if w]]
static = os.path.getsize(os.path.join(vtk_dir, "static.vtp")) if statics else 0
print(f"read {len(times)} frames with VTK {vtk.vtkVersion.GetVTKVersion()}, lateral motion {moved:.4f} m, "
      f"{checked} wheel frames checked against timeseries.csv; {sum(sizes) / len(times):.0f} bytes per frame, "
      f"static part {static} bytes")
