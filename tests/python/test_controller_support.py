"""Shared fixtures and helpers of the HybridController tests (test_controller_*.py).

This module holds no test of the controller itself; its only test checks the Python form of
the driver's road load against the one in src/models/hybrid_controller/driver.rs (unit test
`feed_forward_matches_road_load_at_steady_speed`), so that the other files can trust it.

* Fixtures `controller_fmu`, `controller_md`, `controller_unzipdir`, `make_controller` (like the
  HybridVehicle ones in test_hybrid_support.py; every instance made is freed at teardown).
* `Ctl`: one controller instance driven with scripted inputs. `ctl.step(**inputs)` sets the
  inputs (they keep their values until set again), runs one doStep of `ctl.h` and returns every
  output at the end of the step (Real, Integer, Boolean). The controller computes its outputs in
  a doStep from the inputs at the start of the step (doc.html), so the outputs returned belong
  to the inputs just set.
* `Ctl.to_launch` / `to_hybrid`: the scripted way from Stopped (mode 0) to geared-neutral launch
  (2) and hybrid (3) at a given speed, asserting every mode on the way.
* Closed forms of the documented controller (doc.html, HybridController.xml): road load of the
  driver, gearbox input torque per wheel torque, the state-of-charge target with the
  kinetic-energy reserve, the input planetary set z = 67/28.

Modes (hcu.mode): 0 stopped, 1 engine start, 2 geared-neutral launch, 3 hybrid, 4 electric,
5 stopping.
"""

from __future__ import annotations

import math

import pytest


from conftest import FmuInstance, format_log, model_fixtures
from test_hybrid_support import HybridLoop, parameter_values

STOPPED, STARTING, LAUNCH, HYBRID, ELECTRIC, STOPPING = range(6)
MODE_NAMES = {0: "stopped", 1: "engine start", 2: "launch", 3: "hybrid", 4: "electric", 5: "stopping"}

#: Communication step of the drive-cycle run (10 ms task rate).
H = 0.01
GRAVITY = 9.80665  # src/models/hybrid_controller/driver.rs
#: Input planetary set ring/sun teeth, hard-wired in the controller (mod.rs: z = 67/28).
Z = 67.0 / 28.0
#: Engine drag estimate of electric driving, T0 + c1 w (mod.rs: engine_drag = (15.0, 0.03)).
ENGINE_DRAG = (15.0, 0.03)
#: Torque limits the plant reports when the engine runs and the MG is not derated
#: (HybridVehicle in the WLTC run: mgTorqueMax 240, mgTorqueMin -240 N m).
LIMITS = {"iceTorqueMax": 320.0, "mgTorqueMax": 240.0, "mgTorqueMin": -240.0}
CATEGORIES = ["logEvents", "logStatusWarning", "logStatusError", "logStatusFatal"]


# --------------------------------------------------------------------------------------------
# Fixtures


controller_fmu, controller_md, controller_unzipdir = model_fixtures("HybridController", "controller")


@pytest.fixture
def make_controller(controller_unzipdir, controller_md):
    """Factory: make_controller(name='controller', values=None, h=H) -> Ctl, initialised at t = 0
    with `values` (parameters and start inputs; LIMITS are set first unless overridden). Every
    instance made is freed at teardown."""
    made: list[Ctl] = []

    def make(name: str = "controller", values: dict | None = None, h: float = H) -> "Ctl":
        ctl = Ctl(controller_unzipdir, controller_md, name, values, h)
        made.append(ctl)
        return ctl

    yield make
    for ctl in made:
        try:
            ctl.inst.free()
        except Exception:
            pass


# --------------------------------------------------------------------------------------------
# Scripted controller


class Ctl:
    def __init__(self, unzipdir, md, name: str, values: dict | None, h: float):
        self.md = md
        self.h = h
        vals = dict(LIMITS)
        vals.update(values or {})
        self.p = parameter_values(md, {k: v for k, v in vals.items()
                                       if md_causality(md, k) == "parameter"})
        self.inst = FmuInstance(unzipdir, md, instance_name=name, logging_on=True)
        self.inst.fmu.setDebugLogging(True, CATEGORIES)
        self.inst.initialize(values=vals)
        self.loop = HybridLoop(self.inst)
        self.inputs = {v.name: _start(v) for v in md.modelVariables if v.causality == "input"}
        self.inputs.update({k: v for k, v in vals.items() if k in self.inputs})

    @property
    def last(self) -> dict:
        return self.loop.last

    @property
    def t(self) -> float:
        return self.loop.t

    def step(self, **inputs) -> dict:
        """Sets `inputs`, one doStep of h; the outputs at the end of the step (a copy)."""
        self.inputs.update(inputs)
        self.loop.step(self.h, inputs)
        return dict(self.loop.last)

    def save(self):
        """FMU state, time, outputs and inputs, for `restore`."""
        return (self.inst.fmu.getFMUstate(), self.loop.t, dict(self.loop.last), dict(self.inputs))

    def restore(self, saved) -> None:
        state, t, last, inputs = saved
        self.inst.fmu.setFMUstate(state)
        self.loop.t = self.inst.t = t
        self.loop.last = dict(last)
        self.inputs = dict(inputs)
        self.inst.set_values(inputs)

    def log(self) -> str:
        return format_log(self.inst.log)

    # closed forms ----------------------------------------------------------------------------

    def ipw(self, gear: int) -> float:
        """Gearbox input torque per wheel torque in `gear`: 1/(tcu.ratio[gear] finalDriveRatio)."""
        return 1.0 / (self.p[f"tcu.ratio[{gear}]"] * self.p["driver.finalDriveRatio"])

    def road_torque(self, v: float) -> float:
        return road_torque(self.p, v)

    def soc_target(self, v: float) -> float:
        """Charge-sustaining target lowered by the kinetic-energy reserve (doc.html):
        socTarget - regenReserve 1/2 m v^2 / batteryEnergy, m = driver.massEstimate."""
        p = self.p
        return p["hcu.socTarget"] - p["hcu.regenReserve"] * 0.5 * p["driver.massEstimate"] * v * v / p["hcu.batteryEnergy"]

    def input_speed(self, v: float, gear: int) -> float:
        """Gearbox input speed at vehicle speed v in `gear` [rad/s]."""
        return v / self.p["driver.wheelRadius"] * self.p["driver.finalDriveRatio"] * self.p[f"tcu.ratio[{gear}]"]

    # scripted paths --------------------------------------------------------------------------

    def expect_mode(self, out: dict, mode: int, what: str) -> None:
        assert out["hcu.mode"] == mode, (
            f"{what}: hcu.mode {out['hcu.mode']} ({MODE_NAMES.get(out['hcu.mode'])}), expected {mode} "
            f"({MODE_NAMES[mode]}) at t = {self.t:.2f} s; inputs {self.inputs}\n{self.log()}"
        )

    def to_launch(self, v: float, gear: int = 1, ice_speed: float | None = None, **inputs) -> dict:
        """From Stopped with the engine running: targetSpeed = vehicleSpeed = v (> 0, so the
        driver asks for the road load) -> mode 2 in the same step."""
        out = self.last
        self.expect_mode(out, STOPPED, "before the launch")
        w = self.p["hcu.launchIceSpeed"] if ice_speed is None else ice_speed
        values = {"targetSpeed": v, "vehicleSpeed": v, "iceRunning": True, "iceSpeed": w,
                  "mgSpeed": -Z * w, "gear": gear}
        values.update(inputs)
        out = self.step(**values)
        self.expect_mode(out, LAUNCH, "stopped, target > 0, engine running")
        return out

    def to_hybrid(self, v: float, gear: int, ice_speed: float | None = None, soc: float = 0.5,
                  **inputs) -> dict:
        """Stopped -> launch -> hybrid (K0 locked) at speed v in `gear`; the engine and MG turn
        with the gearbox input (ice_speed, default the input speed of `gear`). soc 0.5 by default
        (below hcu.electricSocThreshold: no electric driving)."""
        w = self.input_speed(v, gear) if ice_speed is None else ice_speed
        self.to_launch(v, gear=gear, ice_speed=w, soc=soc, **inputs)
        out = self.step(k0Locked=True, mgSpeed=w, gearboxInputSpeed=w)
        self.expect_mode(out, HYBRID, "launch, K0 locked")
        return out


def md_causality(md, name: str) -> str | None:
    for v in md.modelVariables:
        if v.name == name:
            return v.causality
    return None


def _start(v):
    if v.type == "Boolean":
        return str(v.start).lower() == "true"
    if v.type == "Integer":
        return int(v.start)
    return float(v.start)


def road_torque(p: dict, v: float) -> float:
    """Driver feed-forward at a steady target v: (m g Cr + 1/2 rho CdA v^2) r [N m]."""
    force = (p["driver.massEstimate"] * GRAVITY * p["driver.rollingResistance"]
             + 0.5 * p["driver.airDensity"] * p["driver.dragArea"] * v * v)
    return force * p["driver.wheelRadius"]


def rel(a: float, b: float) -> float:
    """|a - b| relative to max(|a|, |b|, 1e-300)."""
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def test_road_torque_matches_the_rust_unit_test():
    """road_torque with the defaults of driver.rs's unit test at 20 m/s (1e-12)."""
    p = {"driver.massEstimate": 2250.0, "driver.rollingResistance": 0.01, "driver.airDensity": 1.2,
         "driver.dragArea": 0.98, "driver.wheelRadius": 0.36}
    expected = (2250.0 * 9.80665 * 0.01 + 0.5 * 1.2 * 0.98 * 400.0) * 0.36
    assert math.isclose(road_torque(p, 20.0), expected, rel_tol=1e-12)
