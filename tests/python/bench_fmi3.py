"""Per-step cost of the FMI 2.0 and the FMI 3.0 interface of the same models, measured in one
run through fmpy (a script, not a test: pytest collects only test_*.py).

    .venv/bin/python tests/python/bench_fmi3.py

For each case, the median wall time of one doStep (fmpy's FMU2Slave.doStep /
FMU3Slave.doStep, ctypes included) over many steps, FMI 2.0 and FMI 3.0 interleaved in
blocks so that machine load affects both alike:
* Clutch, 1 ms steps (one internal step each), locked after an engagement;
* Clutch, 10 ms steps (ten internal steps): FMI 2.0; FMI 3.0 plain (the FMI 2.0 path);
  FMI 3.0 with early return allowed (the step run internal step by internal step); FMI 3.0
  with an intermediateUpdate callback (a Python callback per internal step, which a C master
  would make far cheaper);
* HybridVehicle, 10 ms steps, driving in 2nd gear;
* the same doSteps as bare ctypes calls, which leaves out fmpy's per-call Python work.
"""

from __future__ import annotations

import statistics
import sys
import time
from ctypes import byref, c_bool, c_double

from fmi3_support import Instance

BLOCKS = 5
STEPS_PER_BLOCK = 2000


def clutch(version: int, **kwargs) -> Instance:
    inst = Instance("Clutch", version, "bench", **kwargs)
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    inst.set(solenoidCurrent=1.2)
    for _ in range(1000):
        inst.step(0.001)  # engagement: locked afterwards
    return inst


def vehicle(version: int) -> Instance:
    inst = Instance("HybridVehicle", version, "bench")
    inst.initialize()
    inst.set(mgTorqueRequest=100.0, gearDemand=2)
    for _ in range(300):
        inst.step(0.01)
    return inst


def block(inst, h: float, n: int) -> list[int]:
    out = []
    for _ in range(n):
        t0 = time.perf_counter_ns()
        inst.step(h)
        out.append(time.perf_counter_ns() - t0)
    return out


class Direct:
    """The C call alone: the library's doStep through ctypes with every argument made once
    (fmpy's FMU3Slave.doStep makes four output objects per call, which costs more than the
    FMU's own work here)."""

    def __init__(self, inst: Instance):
        self.inst = inst
        c = inst.fmu.component
        if inst.version == 3:
            f = inst.fmu.dll.fmi3DoStep
            flags = [c_bool() for _ in range(3)]
            last = c_double()
            refs = [byref(x) for x in flags] + [byref(last)]
            self.call = lambda t, h: f(c, t, h, True, *refs)
        else:
            f = inst.fmu.dll.fmi2DoStep
            self.call = lambda t, h: f(c, t, h, 1)

    def step(self, h: float) -> None:
        self.call(self.inst.t, h)
        self.inst.t += h

    def free(self) -> None:
        self.inst.free()


def compare(label: str, makers: dict, h: float) -> None:
    instances = {name: make() for name, make in makers.items()}  # Instance or Direct
    samples: dict[str, list[int]] = {name: [] for name in makers}
    for _ in range(BLOCKS):
        for name, inst in instances.items():
            samples[name].extend(block(inst, h, STEPS_PER_BLOCK))
    for name, inst in instances.items():
        inst.free()
        med = statistics.median(samples[name]) / 1e3
        print(f"{label:32s} {name:38s} median {med:8.2f} us/step  ({len(samples[name])} steps)")


def main() -> None:
    print(f"FMI 2.0 vs FMI 3.0 per-step cost through fmpy (Python {sys.version.split()[0]})")
    noop = lambda *args: None  # noqa: E731
    compare("Clutch, 1 ms step, locked", {
        "FMI 2.0": lambda: clutch(2),
        "FMI 3.0": lambda: clutch(3),
    }, 0.001)
    compare("Clutch, 10 ms step, locked", {
        "FMI 2.0": lambda: clutch(2),
        "FMI 3.0": lambda: clutch(3),
        "FMI 3.0, early return allowed": lambda: clutch(3, early_return=True),
        "FMI 3.0, intermediate update (Python)": lambda: clutch(3, intermediate_update=noop),
    }, 0.01)
    compare("Clutch, 10 ms step, locked", {
        "FMI 2.0, ctypes call only": lambda: Direct(clutch(2)),
        "FMI 3.0, ctypes call only": lambda: Direct(clutch(3)),
    }, 0.01)
    compare("HybridVehicle, 10 ms step", {
        "FMI 2.0": lambda: vehicle(2),
        "FMI 3.0": lambda: vehicle(3),
        "FMI 2.0, ctypes call only": lambda: Direct(vehicle(2)),
        "FMI 3.0, ctypes call only": lambda: Direct(vehicle(3)),
    }, 0.01)


if __name__ == "__main__":
    main()
