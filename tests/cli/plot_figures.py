"""`quakerail plot` on a run folder: report figures at 300 dpi with SVG, --channels and --groups
restrict what is drawn, threshold lines come from the case, bad selections exit 2.

Usage: /usr/bin/python3 plot_figures.py QUAKERAIL RAILWAY_RUN_DIR GENERIC_RUN_DIR
(RAILWAY_RUN_DIR: a short single-car run; GENERIC_RUN_DIR: cases/two_body_stopper_damper.yaml)
"""
import glob
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

exe, railway, generic = sys.argv[1:4]


def plot(run_dir, *args, code=0):
    shutil.rmtree(os.path.join(run_dir, "figures"), ignore_errors=True)
    r = subprocess.run([exe, "plot", run_dir, *args], capture_output=True, text=True)
    assert r.returncode == code, f"plot {run_dir} {args}: exit {r.returncode}, expected {code}\n{r.stdout}\n{r.stderr}"
    return r.stdout + r.stderr


def figures(run_dir, ext):
    return sorted(os.path.basename(p)[: -len(ext) - 1] for p in glob.glob(os.path.join(run_dir, "figures", f"*.{ext}")))


def png_dpi(path):
    """Horizontal and vertical resolution from the PNG pHYs chunk [dots per inch]."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos = 8
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        assert zlib.crc32(kind + body) == struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0], f"{path}: bad CRC"
        if kind == b"pHYs":
            x, y, unit = struct.unpack(">IIB", body)
            assert unit == 1, f"{path}: pHYs unit {unit}, expected metres"
            return x * 0.0254, y * 0.0254
        pos += 12 + n
    raise AssertionError(f"{path}: no pHYs chunk")


def svg(run_dir, name):
    return open(os.path.join(run_dir, "figures", f"{name}.svg"), encoding="utf-8").read()


# Report figures: PNG at 300 dpi and SVG of each.
plot(railway)
png, vec = figures(railway, "png"), figures(railway, "svg")
assert png == vec, f"PNG {png} vs SVG {vec}"
for name in ("excitation", "wheel_rail", "carbody", "safety"):
    assert name in png, f"no {name} figure: {png}"
for name in png:
    dpi = png_dpi(os.path.join(railway, "figures", f"{name}.png"))
    assert all(abs(d - 300) < 0.1 for d in dpi), f"{name}.png: {dpi} dpi"
# Threshold lines labelled with the case's values (derailment: lateral 70 mm, drop 50 mm), axes
# with quantity and unit, the carbody relative to its section with the excitation beside it.
wr = svg(railway, "wheel_rail")
for text in ("lateral criterion +70 mm", "lateral criterion -70 mm", "drop criterion -50 mm",
             "wheel/rail relative lateral displacement", "Δy [mm]", "time t [s]", "wheelset1.left"):
    assert text in wr, f"wheel_rail.svg lacks '{text}'"
first = min(json.load(open(os.path.join(railway, "summary.json")))["derailment_criteria"], key=lambda c: c["t_s"])
mark = f"derailed {first['t_s']:.3f} s ({first['wheel']})"
assert mark in wr, f"wheel_rail.svg lacks the derailment mark '{mark}'"
cb = svg(railway, "carbody")
for text in ("car1.carbody − car1.section", "car1.section (excitation)", "carbody lateral displacement relative to the track section", "y − d_y [mm]"):
    assert text in cb, f"carbody.svg lacks '{text}'"

# A case with other limits draws those: the lateral criterion from resolved_case.yaml.
resolved = os.path.join(railway, "resolved_case.yaml")
text = open(resolved).read()
shutil.copy(resolved, resolved + ".orig")
try:
    with open(resolved, "w") as f:
        f.write(text.replace("lateral_limit_mm: 70", "lateral_limit_mm: 55", 1))
    plot(railway, "--formats", "svg")
    assert "lateral criterion +55 mm" in svg(railway, "wheel_rail"), "the case's lateral limit is not drawn"
finally:
    shutil.move(resolved + ".orig", resolved)

# --channels: one figure with only the matching channels (glob and regex), PDF on request.
plot(railway, "--channels", "car1.wheelset1.left.Y_Q,car1.wheelset2.*.Q_N", "--formats", "svg,pdf")
assert figures(railway, "svg") == ["channels"] and figures(railway, "pdf") == ["channels"], figures(railway, "svg")
ch = svg(railway, "channels")
assert re.search(r"derailed 0\.\d+ s \(car1\.wheelset\d\.right\)", ch), "the derailment is not marked"
# The mark names the first wheel over the criterion (the four right wheels cross it within a few
# microseconds here, so which one is rounding): channel names are checked without it.
ch = re.sub(r"derailed [0-9.]+ s \([^)]*\)", "", ch)
for text in ("car1.wheelset1.left", "car1.wheelset2.left", "car1.wheelset2.right", "derailment coefficient Y/Q", "Y/Q [–]"):
    assert text in ch, f"channels.svg lacks '{text}'"
for text in ("car1.wheelset1.right", "car1.wheelset3", "wheel unloading ratio"):
    assert text not in ch, f"channels.svg has '{text}', which --channels did not ask for"
plot(railway, "--channels", r"re:^car1\.wheelset4\.right\.(Y|Q)_N$", "--formats", "svg")
ch = re.sub(r"derailed [0-9.]+ s \([^)]*\)", "", svg(railway, "channels"))
assert "Q [kN]" in ch and "lateral wheel force Y" in ch and "wheelset3" not in ch

# --groups: one figure per channel group.
plot(railway, "--groups", "safety,section", "--formats", "png")
assert figures(railway, "png") == ["safety", "section"], figures(railway, "png")

# Bad selections: exit 2 with a message.
out = plot(railway, "--channels", "no_such_channel*", code=2)
assert "no channel matches" in out, out
out = plot(railway, "--groups", "wheel", code=2)
assert "wheel" in out and "safety" in out, out
out = plot(railway, "--formats", "jpg", code=2)
assert "unknown figure format 'jpg'" in out, out

# A generic case: one figure per channel group present (and the carbody and damper figures, as
# its bodies and dampers have those names), the relief window from the case.
plot(generic)
gen = figures(generic, "png")
assert gen == ["bodies", "carbody", "elements", "section", "yaw_damper"], gen
assert "window +20 mm" in svg(generic, "elements"), "relief window of relief_damper not drawn"
assert "relief stroke -20 mm" in svg(generic, "yaw_damper"), "relief window of relief_damper not drawn"
print(f"railway figures {png}, generic figures {gen}, 300 dpi")

# A limit diagram: the guide lines labelled (inside the frame), which side derails, 300 dpi.
sweep = os.path.join(os.path.dirname(os.path.abspath(generic)), "plot_limits")
os.makedirs(sweep, exist_ok=True)
with open(os.path.join(sweep, "limits.csv"), "w") as f:
    f.write("case,frequency_hz,limit_amplitude_mm,first_derailing_amplitude_mm\n"
            "single_car,0.5,520,540\nsingle_car,1.0,180,190\nsingle_car,2.0,60,65\n")
plot(sweep)
lim = svg(sweep, "limit_diagram")
for text in ("derailed", "safe", "5 m/s²", "10 m/s²", "15 m/s²", "frequency [Hz]", "amplitude just before derailment [mm]"):
    assert text in lim, f"limit_diagram.svg lacks '{text}'"
dpi = png_dpi(os.path.join(sweep, "figures", "limit_diagram.png"))
assert all(abs(d - 300) < 0.1 for d in dpi), f"limit_diagram.png: {dpi} dpi"
print("limit diagram: guide lines labelled, derailed/safe marked, 300 dpi")
out = plot(sweep, "--channels", "car1.*", code=2)
assert "no timeseries.csv or timeseries.h5" in out, out
