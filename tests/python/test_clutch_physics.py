"""Physics of the Clutch FMU through fmpy, against closed forms (spec sections 2 and 6).

Sign conventions (modelDescription): inputTorque > 0 accelerates the input side forward;
loadTorque > 0 opposes forward rotation of the output; transmittedTorque is the torque the
clutch passes from the input to the output side (> 0 drives the output forward);
slipSpeed = inputSpeed - outputSpeed.

Closed forms for two inertias J1 (input), J2 (output) joined by a clutch of constant capacity
Tc with initial slip dw0 > 0, drive Te on the input, load TL on the output:
  slip falls at r = Tc (1/J1 + 1/J2) - Te/J1 - TL/J2,  lock-up at t = dw0 / r,
  energy dissipated Tc dw0^2 / (2 r),  momentum J1 w1 + J2 w2 grows by (Te - TL) t,
  torque carried when locked (J2 Te + J1 TL) / (J1 + J2),
  without external torques the energy is J1 J2 / (J1 + J2) dw0^2 / 2 whatever Tc is.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import fixed_steps, start_value

BAR = 1e5

# Inertias larger than the FMU's defaults (0.15 / 0.1 kg m2) so that lock-up takes ~0.7 s and
# is resolved by many communication points even at 10 ms steps.
J1, J2 = 1.0, 2.0
DW0 = 200.0  # rad/s
CURRENT = 0.4  # A: 5.83 bar applied with the default valve table, ~200 N m capacity

CASES = {
    "no_external_torque": dict(Te=0.0, TL=0.0),
    "with_drive_and_load": dict(Te=50.0, TL=30.0),
}


def engagement_values(J1=J1, J2=J2, dw0=DW0, Te=0.0, TL=0.0, current=CURRENT, w2_0=0.0) -> dict:
    return dict(
        inputInertia=J1,
        outputInertia=J2,
        inputSpeedStart=w2_0 + dw0,
        outputSpeedStart=w2_0,
        solenoidCurrent=current,
        inputTorque=Te,
        loadTorque=TL,
    )


def slip_rate_r(Tc, J1, J2, Te, TL):
    """Rate at which a positive slip falls (spec section 6)."""
    return Tc * (1.0 / J1 + 1.0 / J2) - Te / J1 - TL / J2


def carried_torque(J1, J2, Te, TL):
    """Torque through the stuck clutch (constraint reaction)."""
    return (J2 * Te + J1 * TL) / (J1 + J2)


def transitions(flags) -> int:
    flags = np.asarray(flags, dtype=bool)
    return int(np.count_nonzero(flags[1:] != flags[:-1]))


def rel_err(actual, expected):
    return abs(actual - expected) / abs(expected)


def assert_locked_consistent(res, ratio, where=""):
    """Invariant at every communication point: a stuck clutch never carries more than its
    static capacity (staticFrictionRatio x kinetic capacity); a slipping one carries exactly
    the kinetic capacity, opposing the slip."""
    locked = res["locked"]
    T = res["transmittedTorque"]
    Tc = res["torqueCapacity"]
    slip = res["slipSpeed"]
    over = locked & (np.abs(T) > ratio * Tc * (1 + 1e-9) + 1e-9)
    assert not over.any(), (
        f"{where}: locked while carrying more than the static capacity at t = "
        f"{res['time'][over][:5]} s: |T| = {np.abs(T[over][:5])} N m > {ratio} x Tc = {ratio * Tc[over][:5]} N m"
    )
    slipping = ~locked & (np.abs(slip) > 1e-6)
    expected = np.sign(slip[slipping]) * Tc[slipping]
    bad = np.abs(T[slipping] - expected) > 1e-9 * np.maximum(Tc[slipping], 1.0)
    assert not bad.any(), (
        f"{where}: while slipping the transmitted torque must be Tc * sign(slip) (1e-9 relative): "
        f"t = {res['time'][slipping][bad][:5]} s, T = {T[slipping][bad][:5]}, expected {expected[bad][:5]}"
    )


# --------------------------------------------------------------------------------------------
# Quasi-static pressure ramp


RAMP_T, HOLD_T, RAMP_H = 20.0, 0.5, 1e-3


@pytest.fixture(scope="module")
def ramp_result(clutch_unzipdir, clutch_md):
    """solenoidCurrent ramped 0 -> 1.0 A over 20 s at 1 ms steps, then held 0.5 s."""
    from conftest import FmuInstance

    inst = FmuInstance(clutch_unzipdir, clutch_md, "ramp")
    try:
        inst.initialize(values={"solenoidCurrent": 0.0})
        res = inst.simulate(
            fixed_steps(RAMP_H, RAMP_T + HOLD_T),
            inputs=lambda t: {"solenoidCurrent": min(t / RAMP_T, 1.0)},
        )
    finally:
        inst.free()
    return res


def kiss_pressure(md):
    """Applied pressure at which the plates touch on a rising ramp, in steady state: the
    piston force balances return spring preload + rate x action-point stroke + seal friction."""
    F0 = start_value(md, "returnSpringPreload")
    d0 = start_value(md, "returnSpringRate")
    s_ap = start_value(md, "actionPointStroke")
    Ff = start_value(md, "pistonFriction")
    A = start_value(md, "pistonArea")
    return (F0 + Ff + d0 * s_ap) / A


def capacity_slope(md):
    """dTc/dp above the kiss point in steady state: n mu R A d1 / (d1 + d0) (the return spring
    keeps compressing as the plates are squeezed)."""
    n = start_value(md, "frictionSurfaces")
    mu = start_value(md, "frictionCoefficient")
    R = start_value(md, "effectiveRadius")
    A = start_value(md, "pistonArea")
    d0 = start_value(md, "returnSpringRate")
    d1 = start_value(md, "plateStiffness")
    return n * mu * R * A * d1 / (d1 + d0)


def test_ramp_zero_capacity_below_kiss_point(ramp_result, clutch_md):
    p = ramp_result["appliedPressure"]
    Tc = ramp_result["torqueCapacity"]
    p_kiss = kiss_pressure(clutch_md)
    below = p < p_kiss
    assert below.sum() > 1000, f"the ramp should spend > 1 s below the kiss point {p_kiss / BAR:.3f} bar"
    assert np.all(Tc[below] == 0.0), (
        f"torque capacity must be exactly 0 while the applied pressure is below the kiss point "
        f"{p_kiss / BAR:.4f} bar (plates open, no contact force): max {Tc[below].max()} N m at "
        f"p = {p[below][np.argmax(Tc[below])] / BAR:.4f} bar"
    )
    assert np.all(ramp_result["effectivePressure"][below] == 0.0), "effective pressure must be 0 below the kiss point"
    assert Tc.max() > 0, "capacity never rose above 0 during the ramp"


def test_ramp_capacity_linear_above_kiss_point(ramp_result, clutch_md):
    t = ramp_result["time"]
    p = ramp_result["appliedPressure"]
    Tc = ramp_result["torqueCapacity"]
    first = int(np.argmax(Tc > 0))
    p_first = p[first]
    # Fit range: from 1 bar above where the capacity appeared (the fill lag delays the kiss
    # on a ramp; the plate-pack pressure settles within ~10 ms after) to the end of the ramp.
    sel = (p >= p_first + 1.0 * BAR) & (t <= RAMP_T + 1e-9)
    assert sel.sum() > 10000, f"too few samples above the kiss point: {sel.sum()}"
    a, b = np.polyfit(p[sel], Tc[sel], 1)
    dev = np.abs(Tc[sel] - (a * p[sel] + b))
    worst = int(np.argmax(dev))
    assert dev.max() < 0.01 * 700.0, (
        f"capacity must be linear in applied pressure above the kiss point: max deviation from the "
        f"linear fit {dev.max():.3f} N m at p = {p[sel][worst] / BAR:.3f} bar (tolerance 1 % of 700 N m = 7 N m)"
    )


def test_ramp_700Nm_at_17_5_bar(ramp_result):
    p_end = ramp_result["appliedPressure"][-1]
    Tc_end = ramp_result["torqueCapacity"][-1]
    assert math.isclose(p_end, 17.5 * BAR, rel_tol=1e-3), (
        f"1.0 A held for {HOLD_T} s must give the table's 17.5 bar (0.1 %): got {p_end / BAR:.4f} bar"
    )
    assert abs(Tc_end - 700.0) <= 0.02 * 700.0, (
        f"capacity at 17.5 bar must be 700 N m +-2 % (the report's validation point): got {Tc_end:.2f} N m"
    )


def test_ramp_matches_closed_form_statics(ramp_result, clutch_md):
    """Above the kiss point the quasi-static capacity follows the piston force balance:
    Tc = n mu R A d1/(d1+d0) (p - p_kiss); and Tc = n p_eff A R mu at every sample."""
    n = start_value(clutch_md, "frictionSurfaces")
    mu = start_value(clutch_md, "frictionCoefficient")
    R = start_value(clutch_md, "effectiveRadius")
    A = start_value(clutch_md, "pistonArea")
    Tc = ramp_result["torqueCapacity"]
    p_eff = ramp_result["effectivePressure"]
    formula = n * p_eff * A * R * mu
    bad = np.abs(Tc - formula) > 1e-9 * np.maximum(np.abs(formula), 1.0)
    assert not bad.any(), (
        f"torqueCapacity must be n p_eff A R mu (1e-9 relative): first mismatch at t = "
        f"{ramp_result['time'][bad][0]} s: {Tc[bad][0]} vs {formula[bad][0]}"
    )
    t, p = ramp_result["time"], ramp_result["appliedPressure"]
    first = int(np.argmax(Tc > 0))
    sel = (p >= p[first] + 1.0 * BAR) & (t <= RAMP_T + 1e-9)
    a, b = np.polyfit(p[sel], Tc[sel], 1)
    a_cf = capacity_slope(clutch_md)
    p_kiss = kiss_pressure(clutch_md)
    # 0.1 %: on a ramp linear in time the pressure lag only shifts the line, it does not tilt
    # it; 0.1 % resolves the return-spring term d0/(d0+d1) = 0.25 % of the slope.
    assert rel_err(a, a_cf) < 1e-3, (
        f"slope dTc/dp {a:.6e} N m/Pa differs from the force balance n mu R A d1/(d1+d0) = "
        f"{a_cf:.6e} by more than 0.1 %"
    )
    p0 = -b / a
    # 0.05 bar: the chamber lags the 0.97 bar/s ramp by ~A^2/(G d1) ~ 7 ms, i.e. ~0.007 bar.
    assert abs(p0 - p_kiss) < 0.05 * BAR, (
        f"the linear part extrapolates to zero at {p0 / BAR:.4f} bar; the force balance gives the kiss "
        f"point at (F0 + Ff + d0 s_ap)/A = {p_kiss / BAR:.4f} bar (tolerance 0.05 bar)"
    )
    chamber = ramp_result["chamberPressure"]
    lag = np.abs(chamber[sel] - p[sel])
    assert lag.max() < 0.05 * BAR, (
        f"above the kiss point the chamber pressure must follow the applied pressure on a slow ramp "
        f"(lag ~0.007 bar expected, tolerance 0.05 bar): max lag {lag.max() / BAR:.4f} bar"
    )


# --------------------------------------------------------------------------------------------
# Two-inertia engagement against the closed form


def run_engagement(make_clutch, h, t_extra=0.3, name="engage", **kw):
    """Initialise with the hydraulics in steady state at the start current, then run to
    lock-up + t_extra. Returns (result, Tc, closed-form dict)."""
    vals = engagement_values(**kw)
    inst = make_clutch(name, values=vals)
    Tc = inst.get("torqueCapacity")
    J1_, J2_ = vals["inputInertia"], vals["outputInertia"]
    Te, TL = vals["inputTorque"], vals["loadTorque"]
    dw0 = vals["inputSpeedStart"] - vals["outputSpeedStart"]
    assert Tc > 0, f"capacity at t = 0 must be > 0 with {vals['solenoidCurrent']} A set before initialisation, got {Tc}"
    assert dw0 > 0, "run_engagement is for a positive initial slip"
    r = slip_rate_r(Tc, J1_, J2_, Te, TL)
    assert r > 0, f"test set-up error: the slip does not close (r = {r})"
    t_lock = abs(dw0) / r
    t_end = math.ceil((t_lock + t_extra) / 0.01) * 0.01
    res = inst.simulate(fixed_steps(h, t_end))
    cf = dict(Tc=Tc, r=r, t_lock=t_lock, E=Tc * dw0**2 / (2 * r), J1=J1_, J2=J2_, Te=Te, TL=TL, dw0=dw0,
              w1_0=vals["inputSpeedStart"], w2_0=vals["outputSpeedStart"], t_end=t_end,
              ratio=inst.get("staticFrictionRatio"))
    inst.free()
    return res, cf


def lock_time_estimate(res):
    """Lock-up instant from the samples: the linear fit of the slip before lock crossed with 0."""
    unlocked = ~res["locked"]
    k = int(np.argmax(res["locked"]))
    t = res["time"][:k][unlocked[:k]]
    s = res["slipSpeed"][:k][unlocked[:k]]
    b, a = np.polyfit(t, s, 1)
    return -a / b, b


STEPS = [1e-2, 1e-3, 1e-4]


@pytest.fixture(scope="module")
def engagement_runs(clutch_unzipdir, clutch_md):
    from conftest import FmuInstance

    def make(name, values=None, **_):
        inst = FmuInstance(clutch_unzipdir, clutch_md, name)
        inst.initialize(values=values)
        return inst

    return {(case, h): run_engagement(make, h, **CASES[case]) for case in CASES for h in STEPS}


@pytest.mark.parametrize("h", STEPS, ids=lambda h: f"h={h * 1e3:g}ms")
@pytest.mark.parametrize("case", list(CASES))
def test_engagement_closed_form(engagement_runs, case, h):
    res, cf = engagement_runs[(case, h)]
    t = res["time"]
    locked = res["locked"]
    Tc = cf["Tc"]
    # capacity constant from t = 0: the hydraulics start in steady state for the start current
    dev = np.abs(res["torqueCapacity"] - Tc).max()
    assert dev <= 1e-6 * Tc, (
        f"capacity must stay at its initial {Tc:.6f} N m (steady-state hydraulics, constant current): "
        f"deviates by {dev:.3e} N m (tolerance 1e-6 relative)"
    )
    assert locked.any(), f"never locked by t = {t[-1]:.3f} s; closed-form lock-up at {cf['t_lock']:.4f} s"
    k = int(np.argmax(locked))
    assert not locked[0], "must not be locked at t = 0 with a slip of 200 rad/s"
    # slip trajectory before lock: linear, dw0 - r t (0.1 % of dw0)
    slip_cf = cf["dw0"] - cf["r"] * t[:k]
    sdev = np.abs(res["slipSpeed"][:k] - slip_cf).max()
    assert sdev <= 1e-3 * cf["dw0"], (
        f"slip before lock must follow dw0 - r t with r = {cf['r']:.4f} rad/s2: max deviation {sdev:.4e} rad/s "
        f"(tolerance 0.1 % of dw0)"
    )
    # lock-up time, 1 %
    t_first = t[k]
    assert cf["t_lock"] * 0.99 <= t_first <= cf["t_lock"] * 1.01 + h + 1e-12, (
        f"first communication point reporting locked is {t_first:.6f} s; closed-form lock-up at "
        f"{cf['t_lock']:.6f} s (1 % + one step {h} s allowed)"
    )
    t_est, _ = lock_time_estimate(res)
    assert rel_err(t_est, cf["t_lock"]) < 0.01, (
        f"lock-up time from the slip samples {t_est:.6f} s vs closed form dw0/r = {cf['t_lock']:.6f} s (tolerance 1 %)"
    )
    # stays locked, slip 0, carries the constraint torque
    assert locked[k:].all(), (
        f"must stay locked after lock-up (constant inputs, carried torque below capacity): unlocked again at "
        f"t = {t[k:][~locked[k:]][:5]}"
    )
    assert transitions(locked) == 1, f"locked flag changed {transitions(locked)} times, expected exactly 1 (no chatter)"
    assert np.abs(res["slipSpeed"][k:]).max() <= 1e-9, (
        f"slipSpeed must be 0 once locked (1e-9 rad/s): max {np.abs(res['slipSpeed'][k:]).max():.3e}"
    )
    T_lock = carried_torque(cf["J1"], cf["J2"], cf["Te"], cf["TL"])
    tdev = np.abs(res["transmittedTorque"][k:] - T_lock).max()
    assert tdev <= 1e-6 * Tc + 1e-9, (
        f"after lock the clutch must carry (J2 Te + J1 TL)/(J1+J2) = {T_lock:.6f} N m: max deviation "
        f"{tdev:.3e} N m (tolerance 1e-6 Tc)"
    )
    # dissipated energy, 1 %, and no dissipation once locked
    E = res["dissipatedEnergy"]
    assert rel_err(E[-1], cf["E"]) < 0.01, (
        f"dissipated energy {E[-1]:.4f} J vs closed form Tc dw0^2/(2 r) = {cf['E']:.4f} J (tolerance 1 %)"
    )
    assert np.abs(E[k:] - E[-1]).max() <= 1e-9 * cf["E"], "dissipated energy must not grow once locked"
    assert np.all(np.diff(E) >= 0), "dissipated energy must never decrease"
    # momentum: J1 w1 + J2 w2 = initial + (Te - TL) t at every point
    p = cf["J1"] * res["inputSpeed"] + cf["J2"] * res["outputSpeed"]
    p_cf = cf["J1"] * cf["w1_0"] + cf["J2"] * cf["w2_0"] + (cf["Te"] - cf["TL"]) * t
    pdev = np.abs(p - p_cf).max()
    assert pdev <= 1e-6 * (cf["J1"] + cf["J2"]) * cf["dw0"], (
        f"angular momentum J1 w1 + J2 w2 must change by (Te - TL) t (clutch torque is internal): "
        f"max deviation {pdev:.3e} N m s (tolerance 1e-6 (J1+J2) dw0)"
    )
    w_end = (cf["J1"] * cf["w1_0"] + cf["J2"] * cf["w2_0"] + (cf["Te"] - cf["TL"]) * t[-1]) / (cf["J1"] + cf["J2"])
    for name in ["inputSpeed", "outputSpeed"]:
        assert rel_err(res[name][-1], w_end) < 1e-6, (
            f"final {name} {res[name][-1]:.9f} rad/s vs common speed from momentum {w_end:.9f} rad/s (1e-6)"
        )
    assert_locked_consistent(res, cf["ratio"], where=f"{case}, h={h}")


@pytest.mark.parametrize("case", list(CASES))
def test_engagement_converges_with_step(engagement_runs, case):
    errors = []
    for h in STEPS:
        res, cf = engagement_runs[(case, h)]
        t_est, _ = lock_time_estimate(res)
        errors.append((h, rel_err(res["dissipatedEnergy"][-1], cf["E"]), rel_err(t_est, cf["t_lock"])))
    floor = 1e-9  # relative round-off floor below which errors count as equal
    for (h1, e1, l1), (h2, e2, l2) in zip(errors, errors[1:]):
        assert e2 <= e1 + floor, (
            f"energy error must not grow as the step shrinks: {e1:.3e} at h = {h1} s, {e2:.3e} at h = {h2} s"
        )
        assert l2 <= l1 + floor, (
            f"lock-up time error must not grow as the step shrinks: {l1:.3e} at h = {h1} s, {l2:.3e} at h = {h2} s"
        )


@pytest.mark.parametrize(
    "J1_, J2_, current",
    [(1.0, 2.0, 0.3), (1.0, 2.0, 0.6), (1.0, 2.0, 1.0), (0.15, 0.1, 1.0)],
    ids=["J1=1,J2=2,0.3A", "J1=1,J2=2,0.6A", "J1=1,J2=2,1.0A", "default-inertias,1.0A"],
)
def test_free_engagement_energy_independent_of_capacity(make_clutch, J1_, J2_, current):
    res, cf = run_engagement(make_clutch, 1e-3, J1=J1_, J2=J2_, current=current, t_extra=0.05)
    E_cf = 0.5 * J1_ * J2_ / (J1_ + J2_) * DW0**2
    assert rel_err(res["dissipatedEnergy"][-1], E_cf) < 0.01, (
        f"with no external torque the dissipated energy must be J1 J2/(J1+J2) dw0^2/2 = {E_cf:.3f} J whatever "
        f"Tc is (Tc = {cf['Tc']:.2f} N m): got {res['dissipatedEnergy'][-1]:.3f} J (tolerance 1 %)"
    )
    w_end = J1_ * DW0 / (J1_ + J2_)
    assert res["locked"][-1] and rel_err(res["outputSpeed"][-1], w_end) < 1e-6, (
        f"final common speed must be J1 dw0/(J1+J2) = {w_end:.6f} rad/s: output {res['outputSpeed'][-1]:.6f}, "
        f"locked {res['locked'][-1]}"
    )


def test_engagement_with_output_faster(make_clutch):
    """Negative slip: the output spins at 200 rad/s, the input at rest. The clutch brakes the
    output (transmittedTorque = -Tc) and drives the input; same energy closed form."""
    vals = engagement_values(dw0=-DW0, w2_0=DW0)
    inst = make_clutch("negative-slip", values=vals)
    Tc = inst.get("torqueCapacity")
    r = Tc * (1 / J1 + 1 / J2)
    t_lock = DW0 / r
    res = inst.simulate(fixed_steps(1e-3, math.ceil((t_lock + 0.2) / 0.01) * 0.01))
    slipping = ~res["locked"]
    assert slipping[0] and res["slipSpeed"][0] == -DW0
    T = res["transmittedTorque"][slipping]
    assert np.abs(T + Tc).max() <= 1e-9 * Tc, (
        f"with the output faster the clutch passes -Tc = {-Tc:.4f} N m to the output: got {T[:3]}"
    )
    E_cf = 0.5 * J1 * J2 / (J1 + J2) * DW0**2
    assert rel_err(res["dissipatedEnergy"][-1], E_cf) < 0.01, (
        f"dissipated energy {res['dissipatedEnergy'][-1]:.3f} J vs {E_cf:.3f} J (1 %)"
    )
    w_end = J2 * DW0 / (J1 + J2)
    assert res["locked"][-1] and rel_err(res["inputSpeed"][-1], w_end) < 1e-6, (
        f"final common speed J2 w2_0/(J1+J2) = {w_end:.6f}: got {res['inputSpeed'][-1]:.6f}"
    )
    k = int(np.argmax(res["locked"]))
    t_est, _ = lock_time_estimate({**res, "slipSpeed": -res["slipSpeed"]})
    assert rel_err(t_est, t_lock) < 0.01, f"lock-up at {t_est:.5f} s vs dw0/r = {t_lock:.5f} s (1 %)"
    assert transitions(res["locked"]) == 1 and res["locked"][k:].all()


# --------------------------------------------------------------------------------------------
# Leaving the locked state


def test_reslip_when_load_exceeds_capacity(make_clutch):
    Te, TL = CASES["with_drive_and_load"]["Te"], CASES["with_drive_and_load"]["TL"]
    inst = make_clutch("reslip", values=engagement_values(Te=Te, TL=TL))
    Tc = inst.get("torqueCapacity")
    ratio = inst.get("staticFrictionRatio")
    h = 1e-3
    t_lock = DW0 / slip_rate_r(Tc, J1, J2, Te, TL)
    t1 = math.ceil((t_lock + 0.2) / h) * h
    n1 = int(round(t1 / h))
    res1 = inst.simulate([h] * n1)
    assert res1["locked"][-1], f"not locked at t = {inst.t:.3f} s (closed-form lock-up {t_lock:.4f} s)"
    # raise the load so the torque a stuck clutch would have to carry is 1.5 x its static capacity
    TL_new = (1.5 * ratio * Tc * (J1 + J2) - J2 * Te) / J1
    inst.set(loadTorque=TL_new)
    res2 = inst.simulate(fixed_steps(h, 0.5))
    res = {k: np.concatenate([res1[k], res2[k][1:]]) for k in res1}
    after = res2["time"] > res2["time"][0] + 1e-12
    assert not res2["locked"][after].any(), (
        f"the load {TL_new:.1f} N m needs {carried_torque(J1, J2, Te, TL_new):.1f} N m through the clutch > "
        f"static capacity {ratio * Tc:.1f} N m: it must slip; locked again at t = {res2['time'][after][res2['locked'][after]][:5]}"
    )
    rate_cf = -slip_rate_r(Tc, J1, J2, Te, TL_new)
    tt = res2["time"][after] - res2["time"][0]
    s = res2["slipSpeed"][after]
    slope = np.polyfit(tt, s, 1)[0]
    assert rel_err(slope, rate_cf) < 0.01, (
        f"after break-away the slip must grow at Te/J1 + TL/J2 - Tc (1/J1 + 1/J2) = {rate_cf:.4f} rad/s2: "
        f"fitted {slope:.4f} rad/s2 (1 %)"
    )
    sdev = np.abs(s - rate_cf * tt).max()
    assert sdev <= 0.01 * rate_cf * tt[-1], (
        f"slip after break-away deviates from rate x (t - t1) by {sdev:.4e} rad/s (1 % of the final slip)"
    )
    n_tr = transitions(res["locked"])
    assert n_tr == 2, f"locked flag changed {n_tr} times; expected 2 (lock-up, break-away): chatter"
    assert_locked_consistent(res, ratio, where="re-slip")


def test_slips_when_current_lowered_below_carried_torque(make_clutch):
    Te, TL = CASES["with_drive_and_load"]["Te"], CASES["with_drive_and_load"]["TL"]
    inst = make_clutch("release", values=engagement_values(Te=Te, TL=TL))
    Tc0 = inst.get("torqueCapacity")
    ratio = inst.get("staticFrictionRatio")
    h = 1e-3
    t_lock = DW0 / slip_rate_r(Tc0, J1, J2, Te, TL)
    res1 = inst.simulate([h] * int(math.ceil((t_lock + 0.2) / h)))
    assert res1["locked"][-1], "not locked before lowering the current"
    T_carried = carried_torque(J1, J2, Te, TL)
    # 0.18 A: 1.56 bar applied, ~21-28 N m capacity (seal friction either way) < 43.3 N m carried
    inst.set(solenoidCurrent=0.18)
    res2 = inst.simulate(fixed_steps(h, 2.0))
    res = {k: np.concatenate([res1[k], res2[k][1:]]) for k in res1}
    Tc_end = res2["torqueCapacity"][-1]
    assert Tc_end * ratio < T_carried, (
        f"test set-up: capacity after lowering the current {Tc_end:.2f} N m should be below the carried "
        f"{T_carried:.2f} N m"
    )
    assert not res2["locked"][-1], (
        f"capacity {Tc_end:.2f} N m below the carried torque {T_carried:.2f} N m: the clutch must slip"
    )
    n_tr = transitions(res["locked"])
    assert n_tr == 2, f"locked flag changed {n_tr} times; expected 2 (lock-up, release): chatter"
    assert_locked_consistent(res, ratio, where="current lowered")
    # settled window: last second
    win = res2["time"] >= res2["time"][0] + 1.0
    Tc_w = res2["torqueCapacity"][win]
    assert np.ptp(Tc_w) <= 1e-4 * Tc_w.mean(), f"capacity still changing in the last second: {Tc_w.min()}..{Tc_w.max()}"
    rate_cf = -slip_rate_r(Tc_w.mean(), J1, J2, Te, TL)
    slope = np.polyfit(res2["time"][win], res2["slipSpeed"][win], 1)[0]
    assert rel_err(slope, rate_cf) < 0.01, (
        f"slip must grow at Te/J1 + TL/J2 - Tc (1/J1 + 1/J2) = {rate_cf:.4f} rad/s2 with Tc = {Tc_w.mean():.3f}: "
        f"fitted {slope:.4f} (1 %)"
    )


def test_no_pressure_output_stays_at_rest(make_clutch):
    Te = 50.0
    inst = make_clutch("open", values=engagement_values(dw0=0.0, Te=Te, current=0.0))
    res = inst.simulate(fixed_steps(1e-3, 1.0))
    assert np.all(res["torqueCapacity"] == 0.0), f"capacity must be 0 without pressure: max {res['torqueCapacity'].max()}"
    assert np.all(res["outputSpeed"] == 0.0), (
        f"an open clutch passes nothing: the output must stay exactly at rest, max |w2| = {np.abs(res['outputSpeed']).max():.3e}"
    )
    assert np.all(res["transmittedTorque"] == 0.0), (
        f"transmittedTorque must be exactly 0 with the clutch open: max {np.abs(res['transmittedTorque']).max():.3e}"
    )
    assert not res["locked"].any(), (
        f"with zero capacity the clutch cannot hold the {carried_torque(J1, J2, Te, 0):.2f} N m a lock would need: "
        f"locked at t = {res['time'][res['locked']][:5]}"
    )
    w1_cf = Te / J1 * res["time"]
    dev = np.abs(res["inputSpeed"] - w1_cf).max()
    assert dev <= 1e-9 * w1_cf[-1], f"input must accelerate at Te/J1 = {Te / J1} rad/s2: max deviation {dev:.3e} rad/s"
    assert np.all(res["dissipatedEnergy"] == 0.0), "no friction work without contact"


# --------------------------------------------------------------------------------------------
# Step sizes: fixed vs variable, and convergence through a hydraulic transient


def variable_steps(kind, t_end, seed=1):
    if kind == "alternating_1_3ms":
        steps, t = [], 0.0
        while t < t_end - 1e-9:
            for h in (1e-3, 3e-3):
                if t < t_end - 1e-9:
                    h = min(h, t_end - t)
                    steps.append(h)
                    t += h
        return steps
    rng = np.random.default_rng(seed)
    steps, t = [], 0.0
    while t_end - t > 3e-3:
        h = float(rng.uniform(0.2e-3, 3e-3))
        steps.append(h)
        t += h
    steps.append(t_end - t)
    return steps


END_QUANTITIES = ["inputSpeed", "outputSpeed", "dissipatedEnergy"]


@pytest.mark.parametrize("kind", ["alternating_1_3ms", "random_0.2_3ms"])
def test_variable_steps_match_fixed_steps_engagement(make_clutch, kind):
    """Constant inputs through lock-up: the communication grid must not change the result.
    Tolerance 1e-4 relative: the closed form is piecewise linear in time, so only the location
    of lock-up inside a step could depend on the grid."""
    vals = engagement_values(**CASES["with_drive_and_load"])
    t_end = 1.2
    ref = make_clutch("fixed", values=vals).simulate(fixed_steps(1e-3, t_end))
    var = make_clutch("variable", values=vals).simulate(variable_steps(kind, t_end))
    assert abs(var["time"][-1] - t_end) < 1e-9
    for q in END_QUANTITIES:
        assert rel_err(var[q][-1], ref[q][-1]) < 1e-4, (
            f"{q} at t = {t_end} s: variable steps ({kind}) {var[q][-1]:.9g} vs fixed 1 ms {ref[q][-1]:.9g} (1e-4 relative)"
        )
    assert var["locked"][-1] and ref["locked"][-1]


def hydraulic_transient_values():
    # Hydraulics start empty (0 A at initialisation); 0.6 A applied from t = 0: valve lag,
    # fill, stroke, pressure build-up and engagement all happen during the run.
    return engagement_values(current=0.0, **CASES["with_drive_and_load"])


def run_transient(make_clutch, steps, name="transient", extra=None):
    vals = hydraulic_transient_values()
    if extra:
        vals.update(extra)
    inst = make_clutch(name, values=vals)
    inst.set(solenoidCurrent=0.6)
    return inst.simulate(steps)


TRANSIENT_T = 1.5


def test_variable_steps_match_fixed_steps_hydraulic_transient(make_clutch):
    """Constant inputs, full hydraulic transient: random steps vs fixed 1 ms vs a 0.05 ms
    reference. Tolerance 0.5 % on the end speeds and energy (what a user of the default 1 ms
    step may expect from a converged model)."""
    ref = run_transient(make_clutch, fixed_steps(5e-5, TRANSIENT_T), "ref")
    fixed = run_transient(make_clutch, fixed_steps(1e-3, TRANSIENT_T), "fixed")
    var = run_transient(make_clutch, variable_steps("random", TRANSIENT_T, seed=7), "variable")
    assert ref["locked"][-1], "test set-up: the reference run should end locked"
    for q in END_QUANTITIES:
        for label, r in [("fixed 1 ms", fixed), ("random steps", var)]:
            assert rel_err(r[q][-1], ref[q][-1]) < 5e-3, (
                f"{q} at t = {TRANSIENT_T} s: {label} {r[q][-1]:.6g} vs 0.05 ms reference {ref[q][-1]:.6g} (0.5 %)"
            )
        assert rel_err(var[q][-1], fixed[q][-1]) < 5e-3, (
            f"{q}: random steps {var[q][-1]:.6g} vs fixed 1 ms {fixed[q][-1]:.6g} (0.5 %)"
        )


def test_hydraulic_transient_converges(make_clutch):
    """Communication step and internal step both shrink (maxInternalStep = h): the error against
    a 0.02 ms reference must shrink at least like a first-order method (ratio >= 1.5 per halving)
    for the end energy and for the trajectory mid-transient (piston stroke during the fill at
    0.05 s, chamber pressure and capacity during the build-up at 0.08 s)."""
    hs = [2e-3, 1e-3, 5e-4, 2.5e-4]
    h_ref = 2e-5
    probes = [("dissipatedEnergy", TRANSIENT_T), ("pistonStroke", 0.05), ("chamberPressure", 0.08),
              ("torqueCapacity", 0.08)]

    def sample(r, h, q, t):
        return r[q][int(round(t / h))]

    ref = run_transient(make_clutch, fixed_steps(h_ref, TRANSIENT_T), "ref", extra={"maxInternalStep": h_ref})
    errs = {p: [] for p in probes}
    for h in hs:
        r = run_transient(make_clutch, fixed_steps(h, TRANSIENT_T), f"h{h}", extra={"maxInternalStep": h})
        for q, t in probes:
            errs[(q, t)].append(rel_err(sample(r, h, q, t), sample(ref, h_ref, q, t)))
    floor = 1e-9  # relative round-off floor
    for (q, t), e in errs.items():
        table = ", ".join(f"h={h * 1e3:g} ms: {x:.3e}" for h, x in zip(hs, e))
        for (h1, e1), (h2, e2) in zip(zip(hs, e), zip(hs[1:], e[1:])):
            if e1 < floor and e2 < floor:
                continue
            assert e2 * 1.5 <= e1 + floor, (
                f"{q} at t = {t} s: the error against the {h_ref * 1e3:g} ms reference must fall at least 1.5x "
                f"per halving of the step (first-order convergence): {table}"
            )
    e_end = errs[("dissipatedEnergy", TRANSIENT_T)][hs.index(1e-3)]
    assert e_end < 5e-3, f"end energy error at h = 1 ms is {e_end:.3e} (tolerance 0.5 %)"
