"""Opens a quakerail animation with VTK's own readers: the .pvd index and every frame it lists.

Usage: /usr/bin/python3 read_vtk.py OUTDIR/vtk/animation.pvd EXPECTED_BODIES
Checks that each frame parses, has one piece per body with triangles, that the bodies move, and
that the frame files are named frame_NNNNNN.vtp in order (zero-padded: they sort by name).
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

import vtk

pvd, expected_bodies = sys.argv[1], int(sys.argv[2])
datasets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
assert len(datasets) >= 2, f"{pvd}: {len(datasets)} frames"
names = [ds.get("file") for ds in datasets]
assert all(re.fullmatch(r"frame_\d{6}\.vtp", n) for n in names), names[:3]
assert names == sorted(names), "frame names do not sort in time order"
bounds = []
for ds in datasets:
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(os.path.dirname(pvd), ds.get("file")))
    reader.Update()
    assert reader.GetNumberOfPieces() == expected_bodies, f"{ds.get('file')}: {reader.GetNumberOfPieces()} pieces"
    out = reader.GetOutput()
    assert out.GetNumberOfPolys() >= 12 * expected_bodies, f"{ds.get('file')}: {out.GetNumberOfPolys()} triangles"
    bounds.append(out.GetBounds())
moved = max(abs(b[2] - bounds[0][2]) for b in bounds)
assert moved > 1e-3, "bodies do not move between frames"
print(f"read {len(datasets)} frames with VTK {vtk.vtkVersion.GetVTKVersion()}, lateral motion {moved:.4f} m")
