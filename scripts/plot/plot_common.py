"""Helpers shared by the quakerail figure scripts: matplotlib set-up, saving, CSV reading."""
import csv
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

matplotlib.rcParams["svg.fonttype"] = "none"  # SVG text stays text (searchable, editable)
matplotlib.rcParams["pdf.fonttype"] = 42       # TrueType in PDF, editable in vector tools


DPI = 300  # raster figures (PNG) for print; SVG and PDF are vector


def save(fig, prefix, formats):
    """Writes fig as PREFIX.<fmt> for each format (png at 300 dpi, svg, pdf); SVG and PDF without
    a date so reruns are identical."""
    folder = os.path.dirname(prefix)
    if folder:
        os.makedirs(folder, exist_ok=True)
    written = []
    for fmt in formats.split(","):
        fmt = fmt.strip()
        if not fmt:
            continue
        path = f"{prefix}.{fmt}"
        metadata = {"Date": None} if fmt == "svg" else {"CreationDate": None} if fmt == "pdf" else None
        fig.savefig(path, dpi=DPI, bbox_inches="tight", metadata=metadata)
        written.append(path)
    plt.close(fig)
    for p in written:
        print(p)
    return written


def read_limits(path):
    """limits.csv -> {case: [(frequency_hz, limit_mm or None, first_derailing_mm or None)]}."""
    cases = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            def num(key):
                v = row.get(key, "")
                return float(v) if v not in ("", None) else None

            cases.setdefault(row["case"], []).append(
                (float(row["frequency_hz"]), num("limit_amplitude_mm"), num("first_derailing_amplitude_mm")))
    for rows in cases.values():
        rows.sort()
    return cases
