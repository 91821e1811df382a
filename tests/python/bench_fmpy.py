"""Benchmark of the Clutch FMU through fmpy (a script, not a test: pytest collects only
test_*.py).

    .venv/bin/python tests/python/bench_fmpy.py [path/to/Clutch.fmu]

Prints
* the cost of one fmi2DoStep at 1 ms through fmpy's FMU2Slave (median, and percentiles, over
  many steps of an engagement: slipping, locking, locked), with and without the per-step
  setReal/getReal a co-simulation master does;
* the wall time of a 20 s ramp (solenoidCurrent 0 -> 1 A, 1 ms steps): a hand-written FMU2Slave
  loop, and fmpy.simulate_fmu with an input array.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import fmpy
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
H = 1e-3
ENGAGE = dict(inputInertia=1.0, outputInertia=2.0, inputSpeedStart=200.0, outputSpeedStart=0.0,
              solenoidCurrent=0.4, inputTorque=50.0, loadTorque=30.0)
# Cases for the doStep cost: the clutch locked (after a 0.8 s engagement: warm-up), slipping
# throughout (the drive exceeds the ~207 N m capacity), and with the hydraulics moving (the
# current steps from 0 to 0.6 A at t = 0: valve lag, fill, stroke, pressure build-up).
CASES = {
    "locked": (ENGAGE, None, 1000),
    "slipping": ({**ENGAGE, "inputTorque": 1000.0}, None, 0),
    "hydraulic transient": ({**ENGAGE, "solenoidCurrent": 0.0}, 0.6, 0),
}


def make(unzipdir, md, values):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="bench")
    fmu.instantiate(loggingOn=False)
    fmu.setupExperiment(startTime=0.0)
    for k, v in values.items():
        fmu.setReal([vr[k]], [v])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


def percentiles(ns):
    a = np.array(ns) / 1e3  # microseconds
    return statistics.median(a), np.percentile(a, 10), np.percentile(a, 90), np.percentile(a, 99)


def bench_dostep(unzipdir, md, case, n=20000, repeats=3):
    values, current, warmup = CASES[case]
    if case == "hydraulic transient":
        n = 1000  # the first second: the transient is over after that
    results = []
    for _ in range(repeats):
        fmu, vr = make(unzipdir, md, values)
        if current is not None:
            fmu.setReal([vr["solenoidCurrent"]], [current])
        t = 0.0
        for _ in range(warmup):
            fmu.doStep(t, H)
            t += H
        times = []
        for _ in range(n):
            t0 = time.perf_counter_ns()
            fmu.doStep(t, H)
            times.append(time.perf_counter_ns() - t0)
            t += H
        fmu.terminate()
        fmu.freeInstance()
        results.extend(times)
    return percentiles(results)


def bench_master_step(unzipdir, md, n=20000):
    fmu, vr = make(unzipdir, md, ENGAGE)
    out = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    cur = [vr["solenoidCurrent"]]
    t = 0.0
    times = []
    for _ in range(n):
        t0 = time.perf_counter_ns()
        fmu.setReal(cur, [0.4])
        fmu.doStep(t, H)
        fmu.getReal(out)
        times.append(time.perf_counter_ns() - t0)
        t += H
    fmu.terminate()
    fmu.freeInstance()
    return percentiles(times)


def bench_ramp_loop(unzipdir, md, t_end=20.0):
    t_wall = time.perf_counter()
    fmu, vr = make(unzipdir, md, {"solenoidCurrent": 0.0})
    out = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    cur = [vr["solenoidCurrent"]]
    n = int(round(t_end / H))
    rows = np.empty((n, len(out)))
    t = 0.0
    for i in range(n):
        fmu.setReal(cur, [min(t / t_end, 1.0)])
        fmu.doStep(t, H)
        t += H
        rows[i] = fmu.getReal(out)
    fmu.terminate()
    fmu.freeInstance()
    wall = time.perf_counter() - t_wall
    cap = rows[-1][[v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"].index("torqueCapacity")]
    return wall, n, cap


def bench_ramp_simulate_fmu(fmu_path, unzipdir, t_end=20.0):
    signals = np.array([(0.0, 0.0, 0.0, 0.0), (t_end, 1.0, 0.0, 0.0)],
                       dtype=[("time", np.float64), ("solenoidCurrent", np.float64),
                              ("inputTorque", np.float64), ("loadTorque", np.float64)])
    t_wall = time.perf_counter()
    res = simulate_fmu(unzipdir, start_time=0.0, stop_time=t_end, step_size=H, output_interval=H,
                       input=signals, output=["appliedPressure", "torqueCapacity"], fmi_type="CoSimulation")
    wall = time.perf_counter() - t_wall
    return wall, len(res), res["torqueCapacity"][-1]


def main():
    fmu_path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target" / "fmu" / "Clutch.fmu"
    if not fmu_path.is_file():
        sys.exit(f"{fmu_path} not found: run `cargo xtask dist` first")
    md = read_model_description(str(fmu_path))
    with tempfile.TemporaryDirectory() as unzipdir:
        fmpy.extract(str(fmu_path), unzipdir=unzipdir)
        print(f"Clutch FMU: {fmu_path}  (fmpy {fmpy.__version__}, Python {sys.version.split()[0]})")
        for case in CASES:
            med, p10, p90, p99 = bench_dostep(unzipdir, md, case)
            print(f"fmi2DoStep, 1 ms step, FMU2Slave.doStep, {case + ':':21s} median {med:8.2f} us   "
                  f"(p10 {p10:.2f}, p90 {p90:.2f}, p99 {p99:.2f} us)")
        med, p10, p90, p99 = bench_master_step(unzipdir, md)
        print(f"setReal + doStep + getReal(all outputs), 1 ms, locked:       median {med:8.2f} us   (p10 {p10:.2f}, p90 {p90:.2f}, p99 {p99:.2f} us; 20000 steps)")
        wall, n, cap = bench_ramp_loop(unzipdir, md)
        print(f"20 s ramp 0 -> 1 A, 1 ms steps, FMU2Slave loop (set, doStep, get): {wall:8.3f} s wall for {n} steps ({wall / n * 1e6:.1f} us/step; "
              f"final capacity {cap:.1f} N m)")
        wall, n, cap = bench_ramp_simulate_fmu(fmu_path, unzipdir)
        print(f"20 s ramp 0 -> 1 A, 1 ms steps, fmpy.simulate_fmu with input:     {wall:8.3f} s wall for {n} output rows ({wall / n * 1e6:.1f} us/row; "
              f"final capacity {cap:.1f} N m)")


if __name__ == "__main__":
    main()
