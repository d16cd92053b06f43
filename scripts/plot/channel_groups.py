"""Channels of a run's time series: their group (docs/outputs.md), quantity and unit, selection by
name pattern, and the threshold lines the run's case defines (OUTDIR/resolved_case.yaml)."""
import fnmatch
import os
import re

GROUPS = ["bodies", "section", "floor", "elements", "couplers", "wheels", "safety"]

_POSE = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"}
_MOTION = {f"{k}{a}_{u}" for k, u in (("d", "m"), ("v", "mps"), ("a", "mps2")) for a in "xyz"}
_WHEELS = {"rail_normal_N", "rail_lateral_N", "flange_contact", "slab_normal_N", "Y_N", "Q_N"}
_SAFETY = {"dy_rel_m", "dz_rel_m", "Y_Q", "dQ_Q", "lift_m"}

# Channel suffix -> (quantity, unit drawn, factor from the channel's SI unit).
_QUANTITIES = {
    "x_m": ("CG position x", "mm", 1e3), "y_m": ("CG position y", "mm", 1e3), "z_m": ("CG position z", "mm", 1e3),
    "roll_rad": ("roll angle", "deg", 57.29577951308232), "pitch_rad": ("pitch angle", "deg", 57.29577951308232),
    "yaw_rad": ("yaw angle", "deg", 57.29577951308232),
    "fx_N": ("force x", "kN", 1e-3), "fy_N": ("force y", "kN", 1e-3), "fz_N": ("force z", "kN", 1e-3),
    "force_N": ("force", "kN", 1e-3), "stroke_m": ("stroke", "mm", 1e3), "active": ("damper active", "–", 1.0),
    "bar_force_N": ("coupler bar force", "kN", 1e-3),
    "rail_normal_N": ("rail normal force", "kN", 1e-3), "rail_lateral_N": ("rail lateral force", "kN", 1e-3),
    "flange_contact": ("flange contact", "–", 1.0), "slab_normal_N": ("slab normal force", "kN", 1e-3),
    "Y_N": ("lateral wheel force Y", "kN", 1e-3), "Q_N": ("vertical wheel force Q", "kN", 1e-3),
    "dy_rel_m": ("wheel/rail relative lateral displacement", "mm", 1e3),
    "dz_rel_m": ("wheel/rail relative vertical displacement", "mm", 1e3),
    "Y_Q": ("derailment coefficient Y/Q", "–", 1.0), "dQ_Q": ("wheel unloading ratio ΔQ/Q", "–", 1.0),
    "lift_m": ("wheel lift", "mm", 1e3),
}
for _k, _u, _f in (("d", "mm", 1e3), ("v", "m/s", 1.0), ("a", "m/s²", 1.0)):
    for _a in "xyz":
        _what = {"d": "displacement", "v": "velocity", "a": "acceleration"}[_k]
        _QUANTITIES[f"{_k}{_a}_{ {'d': 'm', 'v': 'mps', 'a': 'mps2'}[_k] }"] = (f"{_what} {_a}", _u, _f)


# Channel suffix -> the symbol on the axis (the quantity is the panel's title).
_SYMBOLS = {
    "x_m": "x", "y_m": "y", "z_m": "z", "roll_rad": "roll", "pitch_rad": "pitch", "yaw_rad": "yaw",
    "fx_N": "F_x", "fy_N": "F_y", "fz_N": "F_z", "force_N": "F", "stroke_m": "s", "active": "on",
    "bar_force_N": "F_bar", "rail_normal_N": "N_rail", "rail_lateral_N": "F_y,rail", "flange_contact": "flange",
    "slab_normal_N": "N_slab", "Y_N": "Y", "Q_N": "Q", "dy_rel_m": "Δy", "dz_rel_m": "Δz", "Y_Q": "Y/Q",
    "dQ_Q": "ΔQ/Q", "lift_m": "lift",
}


def symbol(name):
    """Short axis label of a channel's quantity: Y/Q, Δy, a_y, ..."""
    s = suffix(name)
    if s in _SYMBOLS:
        return _SYMBOLS[s]
    m = re.fullmatch(r"([dva])([xyz])_(m|mps|mps2)", s)
    return f"{m.group(1)}_{m.group(2)}" if m else s


def suffix(name):
    """The quantity part of a channel name: car1.wheelset1.left.Y_Q -> Y_Q."""
    return name.rsplit(".", 1)[-1]


def quantity(name):
    """(quantity, unit drawn, factor) of a channel; unknown suffixes are drawn as they are."""
    s = suffix(name)
    if s in _QUANTITIES:
        return _QUANTITIES[s]
    unit = {"m": "m", "rad": "rad", "N": "N", "mps": "m/s", "mps2": "m/s²"}.get(s.rsplit("_", 1)[-1], "–")
    return s, unit, 1.0


def group_of(name, names):
    """The channel group of a channel (docs/outputs.md) from its name and the names beside it."""
    s, prefix = suffix(name), name.rsplit(".", 1)[0]
    if ".coupler." in name or prefix.endswith(".coupler"):
        return "couplers"
    if ".floor." in name:
        return "floor"
    if s in _SAFETY:
        return "safety"
    if s in _WHEELS:
        return "wheels"
    if s in _MOTION and prefix + ".vx_mps" in names:  # a spring also has dx_m .. dz_m, no velocity
        return "section"
    if s in _POSE:
        return "bodies"
    return "elements"


def natural_key(name):
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def matches(name, patterns):
    """A pattern is a glob (fnmatch, case-sensitive), or a Python regex after 're:' (re.search)."""
    for p in patterns:
        if p.startswith("re:"):
            if re.search(p[3:], name):
                return True
        elif fnmatch.fnmatchcase(name, p):
            return True
    return False


def split_patterns(values):
    """--channels 'a*,b*' 'c*' -> ['a*', 'b*', 'c*'] (a regex may hold commas: 're:' takes the rest)."""
    out = []
    for v in values or []:
        out.extend([v] if v.startswith("re:") else [p for p in v.split(",") if p])
    return out


def car_of(name):
    m = re.match(r"(car\d+)\.", name)
    return m.group(1) if m else None


def thresholds(run_dir):
    """Limits the run's case sets, from OUTDIR/resolved_case.yaml (every default written out):
    {'lateral_mm': .., 'drop_mm': .., 'relief_mm': {damper glob: (lo_mm, hi_mm)}}; {} without it."""
    path = os.path.join(run_dir, "resolved_case.yaml")
    if not os.path.exists(path):
        return {}
    import yaml  # Debian's python3-yaml

    with open(path) as f:
        case = yaml.safe_load(f) or {}
    out = {"relief_mm": {}}
    der = case.get("derailment") or {}
    if "lateral_limit_mm" in der:
        out["lateral_mm"] = float(der["lateral_limit_mm"])
    if "drop_limit_mm" in der:
        out["drop_mm"] = float(der["drop_limit_mm"])
    yd = (case.get("train") or {}).get("yaw_damper") or {}
    if "relief_mm" in yd:
        r = float(yd["relief_mm"])
        out["relief_mm"]["*yaw_damper.*.damper"] = (-r, r)
    for d in case.get("windowed_dampers") or []:
        if "name" in d and "window_lo_m" in d and "window_hi_m" in d:
            out["relief_mm"][d["name"]] = (1e3 * float(d["window_lo_m"]), 1e3 * float(d["window_hi_m"]))
    return out
