"""Functions of the Gearbox besides driving (spec sections 1, 4 and 6): neutral, the
transmission lock (ICE start by the MG), reverse, and the element states of every gear.

Neutral bound. With every element open the only torques between the members are the viscous
drags of the open elements, c_i * slip_i with c_i = 0.01 N m s/rad. At an input speed of
200 rad/s the slips stay below ~200 rad/s, so each drag is below ~2 N m and their sum below
~5 N m; reaching the output through at most the largest lever of the gear train (~3.5) they
could give ~17 N m in the worst case, but the measured value is 2.6-3.5 N m. The bound is
|outputTorque| <= 5 N m (1 % of the ~500 N m 1st gear gives at 150 N m): drag only, nothing
like a gear. That it is drag only is shown by a second run with all drags 0, where
|outputTorque| must be < 1e-9 N m, and by the power balance: all the input power goes into drag.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import fixed_steps
from test_gearbox_support import (  # noqa: F401 (fixtures)
    ELEMENTS, GEAR_ELEMENTS, GEARS, H, LOCK_ELEMENTS, LOSSLESS, closed_form_ratio, gear_name,
    gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, start_drivetrain,
)

NEUTRAL_BOUND = 5.0  # N m at 200 rad/s, see the module docstring
NEUTRAL_BOUND_PER_SPEED = NEUTRAL_BOUND / 200.0  # viscous drag scales with the speeds
W_IN = 200.0  # rad/s


def run_fixed_speeds(make_gearbox, values, w_in, w_out, t_end=2.0, name="fixed"):
    """Both ports driven at constant speeds (dynamometers)."""
    dt = start_drivetrain(make_gearbox, int(values.get("gearDemand", 1)), w_in, w_out, values=values, name=name,
                          input_speed_fixed=w_in, output_speed_fixed=w_out)
    dt.run(t_end)
    return dt.result()


NEUTRAL_CASES = {
    "neutral=true,demand3": {"neutral": True, "gearDemand": 3},
    "gearDemand=0": {"gearDemand": 0},
}


@pytest.mark.parametrize("w_out", [0.0, 30.0], ids=["output-held", "output-30rad/s"])
@pytest.mark.parametrize("case", list(NEUTRAL_CASES))
def test_neutral_transmits_only_drag(make_gearbox, case, w_out):
    res = run_fixed_speeds(make_gearbox, NEUTRAL_CASES[case], W_IN, w_out, name=f"neutral-{case}")
    after = res["time"] >= 0.2  # the port springs settle within ~0.1 s
    t_out = res["outputTorque"][after]
    assert np.abs(t_out).max() <= NEUTRAL_BOUND, (
        f"{case}, input at {W_IN} rad/s, output at {w_out} rad/s: |outputTorque| up to {np.abs(t_out).max():.3f} N m; "
        f"in neutral only the drag of the open elements may reach the output (bound {NEUTRAL_BOUND} N m)"
    )
    assert np.all(res["gear"] == 0), f"{case}: gear output must be 0 (neutral): {sorted(set(res['gear'].tolist()))}"
    for e in ELEMENTS:
        assert np.all(res[f"{e}.state"] == 0) and np.all(res[f"{e}.capacity"] == 0.0), (
            f"{case}: {e} must be open (state 0, no capacity): states {sorted(set(res[f'{e}.state'].tolist()))}, "
            f"max capacity {res[f'{e}.capacity'].max()}"
        )
    assert abs(res["internalInputSpeed"][-1] - W_IN) < 1e-3, "the input shaft must follow the spinning input"
    # Power balance in steady state (last 0.5 s): the input power goes into drag and the output,
    # plus the mesh losses of the drag torques passing through the gears (a few % of the drag).
    k = int(round(0.5 / H))
    p_in = float(np.mean(-res["inputTorque"][-k:] * W_IN))
    p_out = float(np.mean(res["outputTorque"][-k:] * w_out))
    p_drag = (res["energy.drag"][-1] - res["energy.drag"][-k - 1]) / (k * H)
    p_mesh = (res["energy.mesh"][-1] - res["energy.mesh"][-k - 1]) / (k * H)
    assert p_in > 0 and abs(p_in - p_out - p_drag - p_mesh) <= 1e-2 * p_in, (
        f"{case}: in neutral the input power {p_in:.2f} W must go into drag ({p_drag:.2f} W), mesh losses "
        f"({p_mesh:.2f} W) and the output ({p_out:.2f} W) (1 %)"
    )
    assert 0 <= p_mesh <= 0.05 * p_drag, (
        f"{case}: without a gear, mesh losses come only from the drag torques: {p_mesh:.3f} W must be "
        f"<= 5 % of the drag power {p_drag:.2f} W (2 % mesh loss per path)"
    )
    assert res["energy.friction"][-1] == 0.0, f"{case}: no friction work with every element open"



@pytest.mark.parametrize("case", list(NEUTRAL_CASES))
def test_neutral_without_drag_transmits_nothing(make_gearbox, case):
    values = {**NEUTRAL_CASES[case], **LOSSLESS}
    res = run_fixed_speeds(make_gearbox, values, W_IN, 30.0, name=f"neutral-nodrag-{case}")
    after = res["time"] >= 0.2
    m = np.abs(res["outputTorque"][after]).max()
    assert m < 1e-9, f"{case}, all drags 0: outputTorque must vanish (1e-9 N m), max {m:.3e} N m"
    m_in = np.abs(res["inputTorque"][after]).max()
    assert m_in < 1e-9, f"{case}, all drags 0: inputTorque must vanish (1e-9 N m), max {m_in:.3e} N m"


def test_neutral_at_runtime_releases_the_load(make_gearbox):
    """3rd gear under load (engine 150 N m, vehicle), neutral=true at t = 0.5 s: once the
    release is over (at most torquePhaseTime, 0.15 s) all elements are open, the gear output is 0, the
    output torque is drag only, and the unloaded engine runs up."""
    dt = start_drivetrain(make_gearbox, 3, 200.0, name="neutral-runtime")
    k_n = 500
    dt.run(1.5, {k_n: {"neutral": True}})
    res = dt.result()
    t = res["time"]
    assert res["outputTorque"][k_n] > 150, f"set-up: 3rd gear must carry load before neutral: {res['outputTorque'][k_n]:.1f}"
    done = np.nonzero((t > t[k_n]) & ~res["shiftActive"])[0]
    assert len(done) and t[done[0]] - t[k_n] < 0.5, "the release to neutral must finish within 0.5 s"
    k_d = int(done[0])
    t_out = res["outputTorque"][k_d:]
    # The unloaded engine runs up, and the drags grow with it: bound 5 N m per 200 rad/s.
    bound = NEUTRAL_BOUND_PER_SPEED * np.maximum(np.abs(res["we"][k_d:]), 200.0)
    worst = int(np.argmax(np.abs(t_out) / bound))
    assert np.all(np.abs(t_out) <= bound), (
        f"after the release to neutral (t >= {t[k_d]:.3f} s) |outputTorque| reaches {abs(t_out[worst]):.3f} N m at "
        f"we = {res['we'][k_d + worst]:.0f} rad/s (bound {NEUTRAL_BOUND} N m per 200 rad/s of input speed: drag only)"
    )
    assert np.all(res["gear"][k_d:] == 0)
    for e in ELEMENTS:
        assert np.all(res[f"{e}.state"][k_d:] == 0), f"{e} must be open in neutral: {sorted(set(res[f'{e}.state'][k_d:].tolist()))}"
    assert res["we"][-1] > res["we"][k_d] + 100, "the unloaded engine must run up in neutral"


# --------------------------------------------------------------------------------------------
# Transmission lock


CRANK = 100.0  # N m: with the lock C1 carries 3.1 x this (316 N m), far below its ~1170 N m


@pytest.mark.parametrize("crank", [CRANK, -CRANK], ids=["forward", "backward"])
def test_transmission_lock_holds_the_input_shaft(make_gearbox, crank):
    """transmissionLock = true from the start, everything at rest; the engine side (Je 0.25 kg
    m2) is pushed with a cranking torque of 100 N m (the MG cranking the ICE pushes back on the
    gearbox input), and the output side (vehicle 150 kg m2) with 200 N m. The gear train must
    not move: internalInputSpeed and internalOutputSpeed stay 0 (1e-9 rad/s: every element
    locked, no degree of freedom left); the engine-side shaft only winds the input compliance up
    (crank / stiffness = 0.02 rad), so its speed oscillates and settles to 0 (< 1e-3 rad/s after
    1 s); the gearbox reacts the whole cranking torque (inputTorque -> -crank, 1e-3 relative).
    The vehicle only winds the output compliance up: against a held shaft a 200 N m step moves
    it by at most 2 x 200 / 20000 = 0.02 rad (the spring's overshoot; 5 % margin), while it
    oscillates lightly damped (inputShaft/outputShaft damping 5/50 N m s/rad) about -200 N m."""
    dt = start_drivetrain(make_gearbox, 1, 0.0, 0.0, values={"transmissionLock": True}, Te=crank,
                          road=(0.0, 0.0, 0.0), vehicle_torque=200.0, name="lock", use_reduction=False)
    dt.run(1.5)
    res = dt.result()
    for q in ["internalInputSpeed", "internalOutputSpeed"]:
        m = np.abs(res[q]).max()
        assert m <= 1e-9, f"transmission lock, cranking torque {crank} N m: |{q}| up to {m:.3e} rad/s (must stay 0, 1e-9)"
    k1 = int(round(1.0 / H))
    assert np.abs(res["we"][k1:]).max() < 1e-3, (
        f"the engine-side shaft must come to rest against the locked gearbox: |we| up to "
        f"{np.abs(res['we'][k1:]).max():.3e} rad/s after 1 s (1e-3)"
    )
    assert abs(res["inputTorque"][-1] + crank) <= 1e-3 * abs(crank), (
        f"the locked gearbox must react the cranking torque: inputTorque {res['inputTorque'][-1]:.4f} N m vs {-crank}"
    )
    angle = np.cumsum(res["wv"][:-1]) * H
    assert np.abs(angle).max() <= 1.05 * 2 * 200.0 / 20000.0, (
        f"the vehicle pushed with 200 N m must stay where the held output shaft and its compliance keep it: "
        f"it moved {np.abs(angle).max():.5f} rad (bound 1.05 x 2 x 200/20000 = 0.021 rad)"
    )
    k_half = int(round(0.5 / H))
    mean_out = float(np.mean(res["outputTorque"][k_half:]))
    assert abs(mean_out + 200.0) <= 0.1 * 200.0, (
        f"the locked gearbox must hold the output against the 200 N m pushing it: mean outputTorque after 0.5 s "
        f"{mean_out:.2f} N m, expected about -200 (10 %: the vehicle still oscillates on the output spring)"
    )
    for e in ELEMENTS:
        want = 2 if e in LOCK_ELEMENTS else 0
        assert np.all(res[f"{e}.state"] == want), (
            f"lock: {e}.state must stay {want}: values {sorted(set(res[f'{e}.state'].tolist()))}"
        )
    assert not res["tieUp"].any(), "the transmission lock is wanted: it must not be reported as a tie-up"
    assert res["energy.friction"][-1] == 0.0, "nothing slips in the lock: no friction work"


def test_transmission_lock_engaged_at_standstill_holds_cranking(make_gearbox):
    """ICE start sequence: at standstill in 1st, transmissionLock = true at t = 0.2 s; once the
    engagement is over the cranking torque is applied and must be held as in the test above."""
    dt = start_drivetrain(make_gearbox, 1, 0.0, 0.0, Te=0.0, road=(0.0, 0.0, 0.0), name="lock-runtime",
                          use_reduction=False)
    dt.run(1.0, {200: {"transmissionLock": True}})
    res1 = dt.result()
    t = res1["time"]
    done = np.nonzero((t > 0.2) & ~res1["shiftActive"])[0]
    assert len(done), "the engagement of the lock must finish within 0.8 s"
    for e in LOCK_ELEMENTS:
        assert res1[f"{e}.state"][-1] == 2, f"{e} must be locked after the lock engagement"
    dt.Te = CRANK
    dt.run(1.0)
    res = dt.result()
    k = len(res1["time"])
    for q in ["internalInputSpeed", "internalOutputSpeed"]:
        m = np.abs(res[q][k:]).max()
        assert m <= 1e-9, f"runtime lock, cranking {CRANK} N m: |{q}| up to {m:.3e} rad/s (must stay 0)"
    assert abs(res["inputTorque"][-1] + CRANK) <= 1e-2 * CRANK, (
        f"runtime lock: inputTorque {res['inputTorque'][-1]:.3f} N m must react the cranking torque {CRANK} (1 %)"
    )


STANDSTILL_CASES = {
    # name: (start gear, values set at t = 0.2 s, target elements, expected gear output)
    "1-to-lock": (1, {"transmissionLock": True}, LOCK_ELEMENTS, 0),
    "1-to-neutral": (1, {"neutral": True}, set(), 0),
    "3-to-gearDemand0": (3, {"gearDemand": 0}, set(), 0),
    "1-to-2": (1, {"gearDemand": 2}, GEAR_ELEMENTS[2], 2),
}


@pytest.mark.parametrize("case", list(STANDSTILL_CASES))
def test_released_elements_open_at_standstill(make_gearbox, case):
    """Shifts at standstill (start-stop: ICE off, vehicle at rest; or before the ICE start by the
    lock): once the transition is over (shiftActive false) plus 0.1 s, the released elements have
    no pressure and no capacity, so they must be reported open (state 0), only the target's
    elements locked, the gear output must be the target's, and no tie-up may be reported (a
    transient tie-up while the off-going element still has pressure is allowed)."""
    g0, values, target, gear_out = STANDSTILL_CASES[case]
    dt = start_drivetrain(make_gearbox, g0, 0.0, 0.0, Te=0.0, road=(0.0, 0.0, 0.0), name=f"standstill-{case}",
                          use_reduction=False)
    dt.run(1.0, {200: values})
    res = dt.result()
    t = res["time"]
    done = np.nonzero((t > 0.2) & ~res["shiftActive"])[0]
    assert len(done), f"{case}: the transition must finish within 0.8 s"
    k = int(done[0]) + 100
    states = {e: int(res[f"{e}.state"][k]) for e in ELEMENTS}
    want = {e: (2 if e in target else 0) for e in ELEMENTS}
    caps = {e: round(float(res[f"{e}.capacity"][k]), 1) for e in ELEMENTS}
    problems = []
    if states != want:
        problems.append(f"element states {states}, expected {want} (capacities {caps} N m)")
    if res["gear"][k] != gear_out:
        problems.append(f"gear output {res['gear'][k]}, expected {gear_out}")
    if res["tieUp"][k:].any():
        problems.append(f"tieUp true until t = {t[k:][res['tieUp'][k:]][-1]:.3f} s")
    assert not problems, (
        f"{case} at standstill, {t[k]:.3f} s (0.1 s after the transition ended at {t[k - 100]:.3f} s): "
        + "; ".join(problems)
    )


# --------------------------------------------------------------------------------------------
# Reverse


def test_reverse_turns_the_output_backwards(make_gearbox):
    """Reverse from standstill: the engine (150 N m) turns forward and drives the vehicle
    backwards. The speed ratio of the shafts is the closed form -i0 R/Sl = -3.0891 exactly
    (kinematics, 1e-9), the port speeds follow it (1e-3 after 2 s), the output torque is
    negative (drives backwards) and the gear output is -1."""
    dt = start_drivetrain(make_gearbox, -1, 0.0, 0.0, name="reverse")
    dt.run(2.0)
    res = dt.result()
    cf = closed_form_ratio(-1)
    k = int(round(0.5 / H))
    w_in, w_out = res["internalInputSpeed"][k:], res["internalOutputSpeed"][k:]
    assert np.all(w_in > 0) and np.all(w_out < 0), (
        f"reverse: forward-turning input ({w_in.min():.2f}..{w_in.max():.2f} rad/s) must turn the output "
        f"backwards ({w_out.min():.2f}..{w_out.max():.2f} rad/s)"
    )
    ratio = w_in / w_out
    assert np.all(np.abs(ratio / cf - 1) < 1e-9), (
        f"reverse: speed ratio of the shafts {ratio.min():.10f}..{ratio.max():.10f} vs closed form {cf:.10f} (1e-9)"
    )
    port_ratio = res["we"][-1] / res["wv"][-1]
    assert abs(port_ratio / cf - 1) < 1e-3, f"port speed ratio {port_ratio:.5f} vs {cf:.5f} (1e-3)"
    assert np.all(res["outputTorque"][k:] < 0) and np.all(res["inputTorque"][k:] < 0), (
        "reverse: the engine drives (inputTorque < 0) and the output is driven backwards (outputTorque < 0)"
    )
    assert np.all(res["gear"] == -1), f"gear output must be -1: {sorted(set(res['gear'].tolist()))}"


# --------------------------------------------------------------------------------------------
# Element states in every gear


@pytest.mark.parametrize("gear", GEARS, ids=gear_name)
def test_element_states_in_each_gear(make_gearbox, gear):
    """Initialised in `gear` and driven (engine 150 N m, vehicle, road load) for 0.5 s: its two
    elements are locked (state 2), the other three open (state 0, no capacity), at every point."""
    we0 = 150.0
    dt = start_drivetrain(make_gearbox, gear, we0, name=f"states-{gear_name(gear)}")
    dt.run(0.5)
    res = dt.result()
    for e in ELEMENTS:
        want = 2 if e in GEAR_ELEMENTS[gear] else 0
        st = res[f"{e}.state"]
        assert np.all(st == want), (
            f"gear {gear_name(gear)} ({'+'.join(sorted(GEAR_ELEMENTS[gear]))}): {e}.state must be {want} at every "
            f"point: values {sorted(set(st.tolist()))}"
        )
        if want == 0:
            assert np.all(res[f"{e}.capacity"] == 0.0), f"gear {gear_name(gear)}: open {e} must have no capacity"
        else:
            assert np.all(np.abs(res[f"{e}.slipSpeed"]) <= 1e-9), f"gear {gear_name(gear)}: locked {e} must not slip"
    locked = sum(int(np.all(res[f"{e}.state"] == 2)) for e in ELEMENTS)
    assert locked == 2, f"gear {gear_name(gear)}: exactly two elements locked, found {locked}"
    assert np.all(res["gear"] == gear)


def test_element_states_in_lock_and_neutral(make_gearbox):
    for label, values, want_locked in [("lock", {"transmissionLock": True}, LOCK_ELEMENTS),
                                       ("neutral", {"neutral": True}, set())]:
        inst = make_gearbox(f"states-{label}", values={"inputSpeed": 0.0, "outputSpeed": 0.0, **values})
        res = inst.simulate(fixed_steps(H, 0.2))
        ints = {e: inst.get(f"{e}.state") for e in ELEMENTS}
        want = {e: (2 if e in want_locked else 0) for e in ELEMENTS}
        assert ints == want, f"{label}: element states {ints}, expected {want}"
        assert inst.get("gear") == 0, f"{label}: gear output must be 0, got {inst.get('gear')}"
        assert not res["tieUp"].any(), f"{label}: no tie-up"
