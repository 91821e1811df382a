"""Bad parameter values of the HybridVehicle FMU are refused with fmi2Error and a logged message
that names the parameter, and the instance can still be freed afterwards.

* Out of the declared range (vehicle.mass < min = 1 kg): fmi2SetReal itself returns fmi2Error.
  vehicle.mass has no further in-range check to reach: its declared minimum (1 kg) is positive,
  so 0 and negative masses are out of range too (the model's own `mass <= 0` check cannot be
  reached through the FMI interface); both are tried.
* Within the declared ranges but inconsistent: ice.fullLoad.speed breakpoints not strictly
  increasing, battery.capacity = 0 (its declared min is 0): fmi2ExitInitializationMode returns
  fmi2Error.

Every test body runs in a forked child (conftest.isolated): a crash fails only that test.
"""

from __future__ import annotations

from ctypes import c_double, c_uint

import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK

from conftest import format_log, isolated, raw_call, status_name
from test_hybrid_support import (  # noqa: F401 (fixtures)
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    make_hybrid,
)


def set_real_status(inst, name: str, value: float) -> int:
    return raw_call(inst.fmu, "fmi2SetReal", inst.component, (c_uint * 1)(inst.vr[name]), 1, (c_double * 1)(value))


def error_messages(inst, since: int) -> list:
    return [m for m in inst.log[since:] if m.status == fmi2Error]


def assert_refused_then_freeable(inst, status: int, since: int, name: str, where: str) -> None:
    assert status == fmi2Error, (
        f"{where} with bad {name}: got {status_name(status)}, expected fmi2Error\n{format_log(inst.log[since:])}"
    )
    errors = error_messages(inst, since)
    assert errors, f"{where} returned fmi2Error without logging a message"
    assert any(name in m.message for m in errors), (
        f"the error message must name {name}:\n{format_log(errors)}"
    )
    # The instance is in the error state: a doStep is refused, not run with bad parameters.
    st = raw_call(inst.fmu, "fmi2DoStep", inst.component, 0.0, 1e-3, 1)
    assert st >= fmi2Error, f"doStep after the error returned {status_name(st)}"
    # Freeing works (a crash here would fail the isolated test).
    inst.free()


@pytest.mark.parametrize("mass", [-5.0, 0.0, 0.5])
@isolated()
def test_mass_out_of_range_refused_at_set(make_hybrid, hybrid_md, mass):
    inst = make_hybrid("bad-mass", init=False)
    inst.fmu.setupExperiment(startTime=0.0)
    since = len(inst.log)
    st = set_real_status(inst, "vehicle.mass", mass)
    assert_refused_then_freeable(inst, st, since, "vehicle.mass", "fmi2SetReal")


@isolated()
def test_mass_at_declared_minimum_accepted(make_hybrid):
    """The boundary itself (1 kg) is a legal value: set and initialisation succeed (so the
    refusals above are the range check, not a blanket one)."""
    inst = make_hybrid("mass-min", init=False)
    inst.fmu.setupExperiment(startTime=0.0)
    assert set_real_status(inst, "vehicle.mass", 1.0) == fmi2OK
    assert raw_call(inst.fmu, "fmi2EnterInitializationMode", inst.component) == fmi2OK
    assert raw_call(inst.fmu, "fmi2ExitInitializationMode", inst.component) == fmi2OK, format_log(inst.log)
    assert raw_call(inst.fmu, "fmi2DoStep", inst.component, 0.0, 1e-3, 1) == fmi2OK
    inst.free()


def exit_init_status(inst, values: dict) -> tuple[int, int]:
    """setupExperiment, set `values` (each must be accepted), enter and exit initialization;
    returns (status of exit, log index before exit)."""
    inst.fmu.setupExperiment(startTime=0.0)
    for name, value in values.items():
        st = set_real_status(inst, name, value)
        assert st == fmi2OK, f"{name} = {value} is within its declared range but fmi2SetReal gave {status_name(st)}"
    assert raw_call(inst.fmu, "fmi2EnterInitializationMode", inst.component) == fmi2OK, format_log(inst.log)
    since = len(inst.log)
    return raw_call(inst.fmu, "fmi2ExitInitializationMode", inst.component), since


@pytest.mark.parametrize("case", ["decreasing", "repeated"])
@isolated()
def test_full_load_speed_not_increasing_refused_at_exit_init(make_hybrid, case):
    """Default breakpoints 0, 83.8, 104.7, 209.4, ... rad/s: speed[4] = 100 < speed[3]
    ('decreasing'), speed[3] = speed[2] = 83.8 ('repeated', not strictly increasing)."""
    values = {"decreasing": {"ice.fullLoad.speed[4]": 100.0},
              "repeated": {"ice.fullLoad.speed[3]": 83.8}}[case]
    inst = make_hybrid("bad-full-load", init=False)
    st, since = exit_init_status(inst, values)
    assert_refused_then_freeable(inst, st, since, "ice.fullLoad.speed", "fmi2ExitInitializationMode")


@isolated()
def test_zero_battery_capacity_refused_at_exit_init(make_hybrid):
    inst = make_hybrid("bad-capacity", init=False)
    st, since = exit_init_status(inst, {"battery.capacity": 0.0})
    assert_refused_then_freeable(inst, st, since, "battery.capacity", "fmi2ExitInitializationMode")
