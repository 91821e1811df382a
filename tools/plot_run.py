#!/usr/bin/env python3
"""Plot a drive-cycle run of examples/drive_cycle.rs.

    python tools/plot_run.py out/wltc/run.csv out/wltc/run.png --cycle-name wltc

One PNG with stacked panels sharing the time axis: target and vehicle speed (km/h), engaged
gear, engine and MG speed (rpm), battery state of charge (%), fuel used (g). The phases of
WLTC (low 0-589 s, medium 590-1022 s, high 1023-1477 s, extra high 1478-1800 s) and NEDC (ECE
0-780 s, EUDC 781-1180 s), FTP-75 (bags 1-3 and the soak) and HWFET are shaded and labelled
when --cycle-name names one of them (any name containing "wltc", "nedc", "ftp75" or
"hwfet"); other cycles are left unshaded. If summary.json sits next
to the CSV, its headline figures go into the title.

Needs numpy and matplotlib (the Agg backend: no display).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RPM_PER_RAD_S = 60.0 / (2.0 * np.pi)
KMH_PER_M_S = 3.6

# (label, shaded from, shaded to) of the phases; each phase is shaded up to where the next
# one begins, the label gives the seconds as the regulation counts them.
PHASES = {
    "wltc": [
        ("low  0–589 s", 0, 589.5),
        ("medium  590–1022 s", 589.5, 1022.5),
        ("high  1023–1477 s", 1022.5, 1477.5),
        ("extra high  1478–1800 s", 1477.5, 1800),
    ],
    "nedc": [("ECE-15 ×4 (urban)  0–780 s", 0, 780.5), ("EUDC (extra-urban)  781–1180 s", 780.5, 1180)],
    "ftp75": [
        ("bag 1 cold transient  0–505 s", 0, 505),
        ("bag 2 stabilized  505–1369 s", 505, 1369),
        ("soak, key off  10 min", 1369, 1969),
        ("bag 3 hot transient  1969–2474 s", 1969, 2474),
    ],
    "hwfet": [("HWFET  0–765 s", 0, 765)],
}
TITLES = {"wltc": "WLTC class 3b", "nedc": "NEDC", "ftp75": "FTP-75", "hwfet": "HWFET"}
PHASE_COLOURS = ["#e8f1fb", "#fdf3e3", "#eaf6ea", "#f6e9f4"]


def read_run(path: Path) -> dict[str, np.ndarray]:
    with path.open() as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != len(header):
        raise SystemExit(f"{path}: {len(header)} header fields but {data.shape[1]} columns")
    return {name: data[:, i] for i, name in enumerate(header)}


def cycle_kind(name: str | None) -> str | None:
    if not name:
        return None
    lower = name.lower()
    for kind in PHASES:
        if kind in lower:
            return kind
    return None


def shade_phases(axes, kind: str | None, t_end: float) -> None:
    if kind is None:
        return
    for i, (label, a, b) in enumerate(PHASES[kind]):
        if a >= t_end:
            break
        for ax in axes:
            ax.axvspan(a, min(b, t_end), color=PHASE_COLOURS[i % len(PHASE_COLOURS)], zorder=0, lw=0)
        top = axes[0]
        top.text(
            0.5 * (a + min(b, t_end)),
            1.01,
            label,
            transform=top.get_xaxis_transform(),
            ha="center",
            va="bottom",
            fontsize=10,
            color="#444444",
        )


def headline(csv: Path) -> str | None:
    summary = csv.with_name("summary.json")
    if not summary.is_file():
        return None
    try:
        s = json.loads(summary.read_text())
        parts = [
            f"{s['fuel']['l_per_100km']:.2f} l/100 km ({s['soc_corrected']['l_per_100km']:.2f} SOC-corrected)",
            f"{s['fuel']['co2_g_per_km']:.0f} g CO2/km",
            f"SOC {100 * s['soc']['start']:.1f} → {100 * s['soc']['end']:.1f} %",
            f"{s['tracking']['time_outside_band_s']:.1f} s outside ±2 km/h",
            f"{s['shifts']} shifts, {s['engine_starts']:.0f} engine starts",
        ]
        return ",  ".join(parts)
    except (KeyError, TypeError, ValueError):
        return None


def plot(run: dict[str, np.ndarray], png: Path, cycle_name: str | None, subtitle: str | None) -> None:
    t = run["time"]
    kind = cycle_kind(cycle_name)
    fig, axes = plt.subplots(
        5,
        1,
        sharex=True,
        figsize=(16, 12),
        gridspec_kw={"height_ratios": [3, 1.3, 2, 1.5, 1.5], "hspace": 0.12},
    )
    ax_v, ax_g, ax_w, ax_soc, ax_fuel = axes

    target = run["targetSpeed"] * KMH_PER_M_S
    speed = run["vehicleSpeed"] * KMH_PER_M_S
    ax_v.fill_between(t, target - 2.0, target + 2.0, color="#9aa7b8", alpha=0.35, lw=0, label="target ± 2 km/h")
    ax_v.plot(t, target, color="#333333", lw=1.0, label="target")
    ax_v.plot(t, speed, color="#d62728", lw=0.9, label="vehicle")
    ax_v.set_ylabel("speed (km/h)")
    ax_v.set_ylim(bottom=min(0.0, float(np.min(speed)) - 1.0))
    ax_v.legend(loc="upper left", fontsize=9, framealpha=0.9)

    ax_g.step(t, run["gear"], where="post", color="#1f77b4", lw=1.0, label="engaged")
    if "gearDemand" in run:
        ax_g.step(t, run["gearDemand"], where="post", color="#ff7f0e", lw=0.7, ls="--", alpha=0.8, label="demanded")
    ax_g.set_ylabel("gear")
    top_gear = int(max(np.max(run["gear"]), 1))
    ax_g.set_yticks(range(0, top_gear + 1))
    ax_g.set_ylim(-0.5, top_gear + 0.5)
    ax_g.legend(loc="upper left", fontsize=9, framealpha=0.9, ncol=2)

    ax_w.plot(t, run["iceSpeed"] * RPM_PER_RAD_S, color="#2ca02c", lw=0.8, label="engine")
    ax_w.plot(t, run["mgSpeed"] * RPM_PER_RAD_S, color="#9467bd", lw=0.8, alpha=0.85, label="motor-generator")
    ax_w.set_ylabel("speed (rpm)")
    ax_w.legend(loc="upper left", fontsize=9, framealpha=0.9, ncol=2)

    soc = run["soc"] * 100.0
    ax_soc.plot(t, soc, color="#8c564b", lw=1.0)
    ax_soc.set_ylabel("SOC (%)")
    pad = max(0.5, 0.1 * (float(np.max(soc)) - float(np.min(soc))))
    ax_soc.set_ylim(float(np.min(soc)) - pad, float(np.max(soc)) + pad)

    ax_fuel.plot(t, run["fuelMass"] * 1000.0, color="#e377c2", lw=1.2)
    ax_fuel.set_ylabel("fuel used (g)")
    ax_fuel.set_xlabel("time (s)")
    ax_fuel.set_ylim(bottom=0.0)

    for ax in axes:
        ax.grid(True, color="#cccccc", lw=0.5, alpha=0.8)
        ax.set_axisbelow(True)
        ax.margins(x=0)
    ax_fuel.set_xlim(float(t[0]), float(t[-1]))
    shade_phases(axes, kind, float(t[-1]))

    title = TITLES.get(kind, cycle_name or "drive cycle")
    fig.suptitle(f"HybridController + HybridVehicle on {title}", fontsize=14, y=0.975)
    if subtitle:
        fig.text(0.5, 0.945, subtitle, ha="center", fontsize=10.5, color="#333333")
    fig.subplots_adjust(left=0.06, right=0.99, top=0.91, bottom=0.05)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("csv", type=Path, help="run.csv of examples/drive_cycle.rs")
    parser.add_argument("png", type=Path, help="PNG to write")
    parser.add_argument("--cycle-name", help="wltc, nedc, ftp75, hwfet (phases shaded) or any other name")
    args = parser.parse_args(argv)
    run = read_run(args.csv)
    missing = [c for c in ("time", "targetSpeed", "vehicleSpeed", "gear", "iceSpeed", "mgSpeed", "soc", "fuelMass") if c not in run]
    if missing:
        raise SystemExit(f"{args.csv}: missing columns {', '.join(missing)}")
    plot(run, args.png, args.cycle_name, headline(args.csv))
    print(f"wrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
