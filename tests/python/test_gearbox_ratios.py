"""Steady-state ratios and efficiencies of every gear (spec section 4).

Set-up per gear: the output port is driven at a constant speed (a dynamometer: 30 rad/s, or
-30 rad/s in reverse so that the input turns forward); on the input port an engine model of
inertia Je = 0.25 kg m2 delivers a constant Te = 100 N m (integrated here at the 1 ms
communication step: Je dwe/dt = Te + inputTorque; its speed is the inputSpeed input). The run
starts with inputSpeed = ratio * outputSpeed and settles for 4 s: the engine must end at the
speed the gear imposes and the gearbox must react exactly Te (inputTorque = -Te).

Lossless (both mesh efficiencies 1, every element's drag 0) the torque ratio
-outputTorque/inputTorque and the speed ratio inputSpeed/outputSpeed must both equal the closed
form of spec section 4 (teeth 29/61 and 28/32/67) to 1e-6: in steady state nothing else can
change either ratio, and 1e-6 is far above round-off yet far below any modelling error (a wrong
tooth count or lever changes a ratio by > 1e-3). They must also match the report's table to
0.5 % (the tolerance spec section 4 gives the tooth-count choice).

With the default losses the efficiency -outputTorque w_out / (inputTorque w_in) is printed and
must lie in (0.9, 1.0): mesh efficiencies 0.985/0.98 and a drag of 0.01 N m s/rad per open
element cost a few per cent at this light load, never more than 10 %, and a value >= 1 would
create energy.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    ELEMENTS, GEAR_ELEMENTS, GEARS, LOSSLESS, REPORT_RATIOS, closed_form_ratio,
    gear_name, gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, rel_err, start_drivetrain,
)

W_OUT = 30.0  # rad/s at the output port (-30 in reverse)
JE_RATIO, TE_RATIO = 0.25, 100.0
SETTLE = 4.0  # s: the slowest mode (1st gear) is below 1e-7 relative after 3 s
AVG = 0.1  # s: the last 100 communication points are averaged (and must agree with the last)


def steady_run(make_gearbox, gear: int, values: dict | None) -> dict[str, np.ndarray]:
    w_out = W_OUT if gear > 0 else -W_OUT
    dt = start_drivetrain(make_gearbox, gear, closed_form_ratio(gear) * w_out, w_out,
                          values=values, name=f"ratio-{gear_name(gear)}", output_speed_fixed=w_out,
                          Je=JE_RATIO, Te=TE_RATIO, use_reduction=False)
    dt.run(SETTLE)
    res = dt.result()
    dt.inst.free()
    res["w_out"] = np.full_like(res["time"], w_out)
    return res


@pytest.fixture(scope="module")
def lossless_runs(gearbox_unzipdir, gearbox_md):
    from conftest import FmuInstance

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        inst.initialize(values=values)
        return inst

    return {g: steady_run(make, g, LOSSLESS) for g in GEARS}


@pytest.fixture(scope="module")
def lossy_runs(gearbox_unzipdir, gearbox_md):
    from conftest import FmuInstance

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        inst.initialize(values=values)
        return inst

    return {g: steady_run(make, g, None) for g in GEARS}


def tail(res, name):
    n = int(round(AVG / 1e-3))
    return res[name][-n:]


@pytest.mark.parametrize("gear", GEARS, ids=gear_name)
def test_lossless_ratio_matches_closed_form(lossless_runs, gear):
    res = lossless_runs[gear]
    cf = closed_form_ratio(gear)
    t_in, t_out = tail(res, "inputTorque"), tail(res, "outputTorque")
    w_in, w_out = tail(res, "we"), tail(res, "w_out")
    torque_ratio = -t_out / t_in
    speed_ratio = w_in / w_out
    internal = tail(res, "internalInputSpeed") / tail(res, "internalOutputSpeed")
    # settled: the ratios do not move over the last 0.1 s
    for label, x in [("torque ratio", torque_ratio), ("speed ratio", speed_ratio)]:
        assert np.ptp(x) <= 1e-7 * abs(cf), (
            f"gear {gear_name(gear)}: {label} still moving after {SETTLE} s: {x.min():.10f}..{x.max():.10f}"
        )
    tr, sr = torque_ratio[-1], speed_ratio[-1]
    print(f"gear {gear_name(gear)}: closed form {cf:.9f}, torque ratio {tr:.9f}, speed ratio {sr:.9f}, "
          f"report {REPORT_RATIOS[gear]}")
    assert rel_err(tr, cf) < 1e-6, (
        f"gear {gear_name(gear)}, lossless steady state: torque ratio -outputTorque/inputTorque = {tr:.9f} "
        f"vs closed form {cf:.9f} (relative error {rel_err(tr, cf):.2e}, tolerance 1e-6)"
    )
    assert rel_err(sr, cf) < 1e-6, (
        f"gear {gear_name(gear)}, lossless steady state: speed ratio inputSpeed/outputSpeed = {sr:.9f} "
        f"vs closed form {cf:.9f} (relative error {rel_err(sr, cf):.2e}, tolerance 1e-6)"
    )
    assert np.all(np.abs(internal / cf - 1) < 1e-9), (
        f"gear {gear_name(gear)}: internal shaft speeds must be tied by the gear's kinematics (1e-9): "
        f"{internal[-1]:.12f} vs {cf:.12f}"
    )
    assert rel_err(tr, REPORT_RATIOS[gear]) < 5e-3 and rel_err(sr, REPORT_RATIOS[gear]) < 5e-3, (
        f"gear {gear_name(gear)}: ratio {tr:.5f} / {sr:.5f} differs from the report's {REPORT_RATIOS[gear]} "
        f"by more than 0.5 %"
    )
    assert math.isclose(t_in[-1], -TE_RATIO, rel_tol=1e-6), (
        f"gear {gear_name(gear)}: in steady state the gearbox must react the engine torque exactly: "
        f"inputTorque {t_in[-1]:.9f} N m vs -Te = {-TE_RATIO} (1e-6)"
    )
    if gear > 0:
        assert t_in[-1] < 0 and t_out[-1] > 0, (
            f"gear {gear}: the engine drives (inputTorque < 0) and the output is driven forward "
            f"(outputTorque > 0): {t_in[-1]:.3f}, {t_out[-1]:.3f}"
        )
    else:
        assert t_in[-1] < 0 and t_out[-1] < 0 and w_in[-1] > 0, (
            f"reverse: a forward-turning engine driving (inputTorque < 0) drives the output backwards "
            f"(outputTorque < 0): we = {w_in[-1]:.3f}, inputTorque {t_in[-1]:.3f}, outputTorque {t_out[-1]:.3f}"
        )


@pytest.mark.parametrize("gear", GEARS, ids=gear_name)
def test_gear_output_and_element_states(lossless_runs, lossy_runs, gear):
    for label, res in [("lossless", lossless_runs[gear]), ("default losses", lossy_runs[gear])]:
        g = res["gear"]
        assert np.all(g == gear), (
            f"{label}: gear output must equal the demand {gear} at every point: values {sorted(set(g.tolist()))}"
        )
        for e in ELEMENTS:
            want = 2 if e in GEAR_ELEMENTS[gear] else 0
            st = res[f"{e}.state"]
            assert np.all(st == want), (
                f"{label}, gear {gear_name(gear)}: {e}.state must stay {want} "
                f"({'locked' if want == 2 else 'open'}): values {sorted(set(st.tolist()))}"
            )
        assert not res["shiftActive"].any() and not res["tieUp"].any()


def test_efficiency_with_default_losses(lossy_runs, capsys):
    rows = []
    for gear in GEARS:
        res = lossy_runs[gear]
        t_in, t_out = tail(res, "inputTorque"), tail(res, "outputTorque")
        w_in, w_out = tail(res, "we"), tail(res, "w_out")
        eff = -t_out * w_out / (t_in * w_in)
        assert np.ptp(eff) < 1e-6, f"gear {gear_name(gear)}: efficiency not settled: {eff.min()}..{eff.max()}"
        p_in = -t_in[-1] * w_in[-1]
        # The losses the FMU books over the last 0.1 s must be the power difference (1e-3).
        n = len(t_in)
        dE = {k: res[f"energy.{k}"][-1] - res[f"energy.{k}"][-n - 1] for k in ["mesh", "drag", "friction"]}
        loss_booked = (dE["mesh"] + dE["drag"] + dE["friction"]) / (n * 1e-3)
        loss_measured = p_in * (1 - eff[-1])
        rows.append((gear, eff[-1], p_in, dE["mesh"] / (n * 1e-3), dE["drag"] / (n * 1e-3), loss_measured))
        assert 0.9 < eff[-1] < 1.0, (
            f"gear {gear_name(gear)}: efficiency {eff[-1]:.5f} must lie in (0.9, 1.0) with the default "
            f"losses (mesh 0.985/0.98, drag 0.01 N m s/rad per open element)"
        )
        assert abs(loss_booked - loss_measured) <= 1e-3 * loss_measured, (
            f"gear {gear_name(gear)}: the losses booked in energy.mesh + energy.drag + energy.friction "
            f"({loss_booked:.4f} W) must equal the power lost between the ports ({loss_measured:.4f} W) in "
            f"steady state (0.1 %)"
        )
        assert dE["friction"] == 0.0, f"gear {gear_name(gear)}: no element slips in steady state, friction work {dE['friction']}"
    with capsys.disabled():
        print("\nGearbox efficiency with the default losses (Te = 100 N m, |w_out| = 30 rad/s):")
        for gear, eff, p_in, mesh, drag, loss in rows:
            print(f"  gear {gear_name(gear):>2}: efficiency {eff:.5f}  (input {p_in:8.1f} W, mesh loss {mesh:6.1f} W, "
                  f"drag {drag:6.1f} W)")
