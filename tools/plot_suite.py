#!/usr/bin/env python3
"""One-page overview of an evaluation-suite run (examples/suite, `cargo xtask run --suite`).

    python tools/plot_suite.py out/suite out/suite/overview.png

Reads <dir>/summary.json and <dir>/<cycle>/run.csv. Panels: the speed traces of the four
cycles (target and vehicle); fuel consumption per cycle and phase as the regulation reports
it (measured or charge-corrected) beside the fixed-efficiency alternative; the battery energy
change per cycle; the EPA city/highway/combined figures; the performance tests with and
without MG boost. Needs numpy and matplotlib (Agg backend).
"""

from __future__ import annotations

import argparse
import json
import sys
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

KMH_PER_M_S = 3.6


def read_speeds(csv: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    with csv.open() as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    col = {name: data[:, i] for i, name in enumerate(header)}
    return col["time"], col["targetSpeed"] * KMH_PER_M_S, col["vehicleSpeed"] * KMH_PER_M_S


def plot(folder: Path, png: Path) -> None:
    summary = json.loads((folder / "summary.json").read_text())
    cycles = summary["cycles"]
    fig = plt.figure(figsize=(16.5, 11.7))
    grid = fig.add_gridspec(3, 4, height_ratios=[1.0, 1.25, 1.0], hspace=0.45, wspace=0.28)

    for i, c in enumerate(cycles):
        ax = fig.add_subplot(grid[0, i])
        csv = folder / c["cycle"] / "run.csv"
        if csv.is_file():
            t, target, speed = read_speeds(csv)
            ax.plot(t, target, color="#333333", lw=0.8, label="target")
            ax.plot(t, speed, color="#d62728", lw=0.6, label="vehicle")
        ax.set_title(f"{c['title']}: {c['whole']['l_per_100km']:.2f} l/100 km", fontsize=10)
        ax.set_xlabel("time (s)", fontsize=8)
        ax.set_ylabel("km/h", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.text(0.01, 0.97, textwrap.fill(c["start"], 55), transform=ax.transAxes, fontsize=6.5, va="top", color="#555555")
        if i == 0:
            ax.legend(fontsize=7, loc="upper right")

    ax = fig.add_subplot(grid[1, :3])
    labels, reg, alt, colours = [], [], [], []
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"]
    for i, c in enumerate(cycles):
        for p in [c["whole"]] + c["phases"]:
            if p["phase"] == "whole cycle" or len(c["phases"]) > 1:
                name = c["title"] if p["phase"] == "whole cycle" else f"  {p['phase']}"
                labels.append(name)
                reg.append(p["l_per_100km"] or np.nan)
                alt.append(p["l_per_100km_fixed_efficiency_alternative"] or np.nan)
                colours.append(palette[i % len(palette)])
    x = np.arange(len(labels))
    ax.bar(x - 0.2, reg, 0.4, color=colours, label="regulation (measured or charge-corrected)")
    ax.bar(x + 0.2, alt, 0.4, color=colours, alpha=0.35, hatch="//", label="fixed-η alternative (not a regulation's)")
    for xi, v in zip(x, reg):
        if np.isfinite(v):
            ax.text(xi - 0.2, v + 0.05, f"{v:.2f}", ha="center", fontsize=7)
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel("fuel (l/100 km)")
    ax.set_title("Fuel consumption per cycle and phase")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(True, axis="y", lw=0.4, alpha=0.6)

    ax = fig.add_subplot(grid[1, 3])
    epa = summary.get("epa")
    if epa:
        names = ["city\nFTP-75", "highway\nHWFET", "combined\n55/45"]
        vals = [epa["city_ftp75_weighted_l_per_100km"], epa["highway_hwfet_l_per_100km"], epa["combined_55_45_l_per_100km"]]
        bars = ax.bar(names, vals, color=["#2ca02c", "#9467bd", "#8c564b"])
        for b, v in zip(bars, vals):
            if v is not None:
                ax.text(b.get_x() + b.get_width() / 2, v + 0.05, f"{v:.2f}\n({235.214583 / v:.1f} mpg)", ha="center", fontsize=8)
        ax.set_ylim(0, max(v for v in vals if v is not None) * 1.3)
    else:
        ax.text(0.5, 0.5, "EPA figures need the whole\nFTP-75 and HWFET", ha="center", va="center")
    ax.set_title("EPA (l/100 km)")
    ax.tick_params(labelsize=8)

    ax = fig.add_subplot(grid[2, :2])
    ax.axis("off")
    perf = summary["performance"]
    rows = []
    for p in perf:
        grade = ("≥ " if p["start_grade_at_input_limit"] else "") + f"{p['start_grade_percent']:.1f} %"
        rows.append([
            "on" if p["boost"] else "off",
            "—" if p["t_0_100_kmh_s"] is None else f"{p['t_0_100_kmh_s']:.2f} s",
            "—" if p["t_80_120_kmh_kickdown_s"] is None else f"{p['t_80_120_kmh_kickdown_s']:.2f} s",
            f"{p['top_speed_kmh']:.1f} km/h",
            grade,
        ])
    table = ax.table(cellText=rows, colLabels=["MG boost", "0–100 km/h", "80–120 kickdown", "top speed", "start grade"], loc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(10)
    table.scale(1, 1.8)
    ax.set_title("Performance (warm engine, level road)")

    ax = fig.add_subplot(grid[2, 2:])
    names = [c["title"] for c in cycles]
    runs = [c["coefficient_runs"] for c in cycles]
    for i, (name, rs) in enumerate(zip(names, runs)):
        pts = sorted((r["ec_dc_Wh_per_km"], r["l_per_100km"]) for r in rs if r["l_per_100km"] is not None)
        ec = [e for e, _ in pts]
        fc = [f for _, f in pts]
        ax.plot(ec, fc, "o-", color=palette[i % len(palette)], label=f"{name}: K = {cycles[i]['correction_coefficient_l_per_100km_per_Wh_per_km']:.4f}")
    ax.axvline(0.0, color="#888888", lw=0.8)
    ax.set_xlabel("battery energy change EC_DC (Wh/km)")
    ax.set_ylabel("fuel (l/100 km)")
    ax.set_title("Charge-balance regression (three start SOCs per cycle)")
    ax.legend(fontsize=7)
    ax.grid(True, lw=0.4, alpha=0.6)

    thermal = "thermal model: cold starts" if summary["thermal_model"] else "NO thermal model in the FMU: every cycle ran hot"
    fig.suptitle(f"Evaluation suite{' (quick smoke run)' if summary['quick'] else ''} — {thermal}", fontsize=14)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=100)
    plt.close(fig)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="output folder of the suite (summary.json inside)")
    parser.add_argument("png", type=Path, help="PNG to write")
    args = parser.parse_args(argv)
    if not (args.folder / "summary.json").is_file():
        raise SystemExit(f"{args.folder / 'summary.json'} not found: run `cargo xtask run --suite` first")
    plot(args.folder, args.png)
    print(f"wrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
