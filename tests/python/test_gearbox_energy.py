"""Power balance of the Gearbox over a run with shifts (spec section 6: "power in = power out +
sum of slip losses").

The run is the 1 -> 6 -> 1 loop of the shift tests: engine 0.25 kg m2 at 150 N m (minus the
torque reduction the gearbox asks for), vehicle 150 kg m2 reflected to the output with a road
load 0.02 w^2, gear demand changed every 2 s from t = 1 s (1 2 3 4 5 6 5 4 3 2 1), 21 s at 1 ms.

Balance at every communication point:
    energy.input = energy.output + energy.friction + energy.mesh + energy.drag
                   + energy.compliance + (energy.stored - energy.stored(t = 0))
within 0.1 % of energy.input (the brief's tolerance; the FMU books every term from the same
sub-step quantities, so the residual should be round-off).

Sign of each term where physics fixes it: friction work (kinetic friction opposes slip), mesh
losses (they oppose the rolling motion of each mesh), drag (viscous, opposes slip) and the
damping losses of the port compliances can never be negative, and as accumulated losses they
can never decrease. energy.stored (kinetic + spring energy) is never negative.
"""

from __future__ import annotations

import numpy as np
import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    H, gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, start_drivetrain,
)

SEQUENCE = [(1.0, 2), (3.0, 3), (5.0, 4), (7.0, 5), (9.0, 6), (11.0, 5), (13.0, 4), (15.0, 3), (17.0, 2), (19.0, 1)]
T_END = 21.0
TERMS = ["output", "friction", "mesh", "drag", "compliance"]


@pytest.fixture(scope="module")
def loop_run(gearbox_unzipdir, gearbox_md):
    from conftest import FmuInstance

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        inst.initialize(values=values)
        return inst

    dt = start_drivetrain(make, 1, 150.0, name="energy-loop")
    dt.run(T_END, {int(round(t / H)): {"gearDemand": g} for t, g in SEQUENCE})
    res = dt.result()
    dt.inst.free()
    return res


def test_run_shifted_through_all_gears(loop_run):
    # Precondition of the balance test: the run really went 1..6..1 (else it proves little).
    assert loop_run["shiftCount"][-1] == len(SEQUENCE), (
        f"{loop_run['shiftCount'][-1]} shifts completed, expected {len(SEQUENCE)}"
    )
    assert loop_run["gear"][-1] == 1
    assert loop_run["energy.friction"][-1] > 0, "shifts must dissipate friction work"


def test_power_balance(loop_run, capsys):
    E_in = loop_run["energy.input"]
    rhs = sum(loop_run[f"energy.{k}"] for k in TERMS) + (loop_run["energy.stored"] - loop_run["energy.stored"][0])
    residual = E_in - rhs
    scale = np.maximum(np.abs(E_in), 1.0)
    worst = int(np.argmax(np.abs(residual) / scale))
    with capsys.disabled():
        print(f"\nGearbox energy over the 1-6-1 loop ({T_END:.0f} s): input {E_in[-1]:.1f} J = "
              + " + ".join(f"{k} {loop_run[f'energy.{k}'][-1]:.1f}" for k in TERMS)
              + f" + stored change {loop_run['energy.stored'][-1] - loop_run['energy.stored'][0]:.1f} J; "
              f"residual {residual[-1]:.3e} J ({residual[-1] / E_in[-1]:.2e} of input), worst relative "
              f"{abs(residual[worst]) / scale[worst]:.2e} at t = {loop_run['time'][worst]:.3f} s")
    assert abs(residual[-1]) <= 1e-3 * abs(E_in[-1]), (
        f"energy balance at the end: input {E_in[-1]:.3f} J vs output + losses + stored change {rhs[-1]:.3f} J: "
        f"residual {residual[-1]:.4f} J exceeds 0.1 % of the input"
    )
    # 1 J floor: at the very start energy.input is ~0 and the relative test is meaningless.
    bad = np.abs(residual) > 1e-3 * np.abs(E_in) + 1.0
    assert not bad.any(), (
        f"energy balance must hold at every communication point (0.1 % of energy.input + 1 J): first "
        f"violation at t = {loop_run['time'][bad][0]:.3f} s, residual {residual[bad][0]:.4f} J"
    )
    # The input work is what the engine put in: integral of -inputTorque * we (the port speed
    # is held over each step, the torque is the FMU's end-of-step value) -- a check of the sign
    # and the meaning of energy.input independent of the FMU's own book-keeping; 1 % because the
    # torque varies inside each step during shifts.
    w_port = loop_run["we"][:-1]
    approx = np.sum(-loop_run["inputTorque"][1:] * w_port * H)
    assert abs(approx - E_in[-1]) <= 1e-2 * abs(E_in[-1]), (
        f"energy.input {E_in[-1]:.1f} J vs sum of -inputTorque * inputSpeed * h = {approx:.1f} J (1 %)"
    )
    approx_out = np.sum(loop_run["outputTorque"][1:] * loop_run["wv"][:-1] * H)
    E_out = loop_run["energy.output"][-1]
    assert abs(approx_out - E_out) <= 1e-2 * abs(E_out), (
        f"energy.output {E_out:.1f} J vs sum of outputTorque * outputSpeed * h = {approx_out:.1f} J (1 %)"
    )


@pytest.mark.parametrize("term", ["friction", "mesh", "drag"])
def test_loss_terms_non_negative_and_non_decreasing(loop_run, term):
    x = loop_run[f"energy.{term}"]
    assert x.min() >= 0.0, (
        f"energy.{term} must never be negative (a dissipation): min {x.min():.6e} J at t = "
        f"{loop_run['time'][np.argmin(x)]:.3f} s"
    )
    d = np.diff(x)
    # 1e-9 J per step: round-off slack only.
    assert d.min() >= -1e-9, (
        f"energy.{term} accumulates a dissipation and must never decrease: largest decrease {d.min():.6e} J "
        f"in the step ending at t = {loop_run['time'][1:][np.argmin(d)]:.3f} s"
    )
    assert x[-1] > 0, f"energy.{term} must be > 0 after 21 s with shifts and open elements: {x[-1]}"


def test_stored_energy_non_negative(loop_run):
    s = loop_run["energy.stored"]
    assert s.min() >= 0.0, f"energy.stored (kinetic + spring) must be >= 0: min {s.min():.6e} J"


def test_compliance_damping_losses_non_negative_and_non_decreasing(loop_run):
    """energy.compliance is documented as the damping losses of the port compliances: a
    dissipation (damping * relative speed^2 >= 0), so it can neither be negative nor decrease.
    Independent estimate from the recorded speeds: the sum of d (w_shaft - w_port)^2 h over
    both compliances (inputShaft.damping 5, outputShaft.damping 50 N m s/rad)."""
    x = loop_run["energy.compliance"]
    t = loop_run["time"]
    d = np.diff(x)
    est = np.cumsum(5.0 * (loop_run["internalInputSpeed"][1:] - loop_run["we"][:-1]) ** 2 * H
                    + 50.0 * (loop_run["internalOutputSpeed"][1:] - loop_run["wv"][:-1]) ** 2 * H)
    k10 = int(round(10.0 / H))
    summary = (f"min {x.min():.4f} J at t = {t[np.argmin(x)]:.3f} s, largest one-step decrease {d.min():.4f} J "
               f"at t = {t[1:][np.argmin(d)]:.3f} s; at t = 10 s the FMU reports {x[k10]:.3f} J where "
               f"sum d dw^2 h gives {est[k10 - 1]:.3f} J; at the end {x[-1]:.3f} J vs {est[-1]:.3f} J")
    # 1e-9 J per step: round-off slack; 1e-6 J on the value.
    ok = bool(x.min() >= -1e-6 and d.min() >= -1e-9)
    assert ok, (
        "energy.compliance (damping losses of the port compliances) must be >= 0 and never decrease: "
        + summary
    )
