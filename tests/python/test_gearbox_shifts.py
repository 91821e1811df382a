"""Shifts under load with the built-in pressure control (spec section 3), a deliberately bad
calibration, and a tie-up of three elements (spec section 6).

Load case (the co-simulation loop of the brief): engine Je = 0.25 kg m2 at Te = 150 N m minus
the torqueReductionRequest, vehicle Jv = 150 kg m2 reflected to the gearbox output, road load
0.02 w^2 N m; both integrated here with explicit Euler at the 1 ms communication step. The
gear demand goes 1 2 3 4 5 6 5 4 3 2 1, one change every 2 s from t = 1 s: every neighbouring
upshift and downshift once, each from a settled state (a shift takes < 1 s).

Bounds (measured with the default calibration first, then set with a margin and a reason):

* duration (lastShiftDuration) < 1.5 s (the brief's bound; the measured shifts take 0.5-0.9 s).
* flare (lastShiftFlare, input speed above both synchronous speeds) <= 25 rad/s (240 rpm).
  Measured <= 17.4 rad/s for upshifts (3->4: the off-going element is released in the torque
  phase before the oncoming one carries the whole load, so the engine runs up a little) and
  <= 1.2 rad/s for power-on downshifts. 25 rad/s leaves ~40 % over the worst measured value for
  calibration-neutral model changes while staying below the ~250-300 rpm at which a flare is
  plainly felt and heard; a runaway (element released without the oncoming taking over) flares
  by hundreds of rad/s.
* output-torque overshoot: the peak outputTorque during the part of the shift in which the new
  gear carries the load, relative to the steady outputTorque in the new gear 0.3-0.8 s after the
  shift, must stay <= 1.75. For upshifts that part starts with the inertia phase (before it the
  old, higher ratio still carries the load, so its torque is not an overshoot); for downshifts it
  is the whole shift. Reason: in the inertia phase of an upshift the control sets the oncoming
  capacity to (1 + inertiaPhaseMargin) = 1.6 x its share of the shift-start input torque
  (lossless statics); while the oncoming element slips the output torque follows that capacity,
  i.e. ~1.6 x the steady torque, a little more since the steady torque carries the mesh losses
  (1.6 / 0.967 = 1.65 in 2nd). 1.75 allows that plus ~6 % for the hydraulic and shaft
  dynamics; a pressure overshoot or a lock-up shock exceeds it. Measured: upshifts 1.32-1.58,
  downshifts 1.23-1.49.
* no tie-up: tieUp never true during the whole run.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import format_log
from test_gearbox_support import (  # noqa: F401 (fixtures)
    ELEMENTS, GEAR_ELEMENTS, H, gearbox_fmu, gearbox_md, gearbox_unzipdir,
    make_gearbox, start_drivetrain,
)

SEQUENCE = [(1.0, 2), (3.0, 3), (5.0, 4), (7.0, 5), (9.0, 6), (11.0, 5), (13.0, 4), (15.0, 3), (17.0, 2), (19.0, 1)]
T_END = 21.0
MAX_DURATION = 1.5  # s
MAX_FLARE = 25.0  # rad/s
MAX_OVERSHOOT = 1.75  # peak / steady output torque in the new gear
STEADY_WINDOW = (0.3, 0.8)  # s after the end of the shift


def _make_factory(gearbox_unzipdir, gearbox_md):
    from conftest import FmuInstance

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        if categories is not None:
            inst.fmu.setDebugLogging(True, categories)
        inst.initialize(values=values)
        return inst

    return make


def analyse_shift(res, k0: int, k_next: int, old: int, new: int) -> dict:
    """Figures of the shift demanded before step k0 (communication point index k0)."""
    active = res["shiftActive"]
    started = bool(active[k0 + 1])
    after = np.nonzero(~active[k0 + 1:k_next])[0]
    kend = k0 + 1 + int(after[0]) if len(after) else None
    out = dict(old=old, new=new, started=started, kend=kend)
    if kend is None:
        return out
    t_out = res["outputTorque"]
    a, b = (kend + int(round(STEADY_WINDOW[0] / H)), kend + int(round(STEADY_WINDOW[1] / H)))
    steady = float(np.mean(t_out[a:b]))
    phases = res["shiftPhase"][k0 + 1:kend]
    upshift = new > old
    if upshift:
        k_inertia = k0 + 1 + int(np.argmax(phases == 3)) if (phases == 3).any() else None
        w0 = k_inertia
    else:
        w0 = k0 + 1
    peak = float(t_out[w0:kend + 1].max()) if w0 is not None else float("nan")
    out.update(
        duration=float(res["lastShiftDuration"][kend]),
        wall_duration=(kend - k0) * H,
        flare=float(res["lastShiftFlare"][kend]),
        jerk=float(res["lastShiftPeakJerk"][kend]),
        energy=float(res["lastShiftEnergy"][kend]),
        count_before=int(res["shiftCount"][k0]),
        count_after=int(res["shiftCount"][kend]),
        gear_end=int(res["gear"][kend]),
        gear_after=res["gear"][kend:k_next],
        active_after=res["shiftActive"][kend:k_next],
        steady=steady,
        peak=peak,
        overshoot=peak / steady,
        phases=sorted(set(phases.tolist())),
        inertia_start=w0,
        states_after={e: int(res[f"{e}.state"][a]) for e in ELEMENTS},
        drive_torque_at_start=float(-res["inputTorque"][k0]),
    )
    return out


@pytest.fixture(scope="module")
def loop(gearbox_unzipdir, gearbox_md):
    make = _make_factory(gearbox_unzipdir, gearbox_md)
    dt = start_drivetrain(make, 1, 150.0, name="shift-loop")
    dt.run(T_END, {int(round(t / H)): {"gearDemand": g} for t, g in SEQUENCE})
    res = dt.result()
    dt.inst.free()
    shifts = []
    gear = 1
    for i, (t, g) in enumerate(SEQUENCE):
        k0 = int(round(t / H))
        k_next = int(round(SEQUENCE[i + 1][0] / H)) if i + 1 < len(SEQUENCE) else len(res["time"]) - 1
        shifts.append(analyse_shift(res, k0, k_next, gear, g))
        gear = g
    return res, shifts


SHIFT_IDS = [f"{a}to{b}" for a, b in zip([1] + [g for _, g in SEQUENCE[:-1]], [g for _, g in SEQUENCE])]


def test_print_shift_figures(loop, capsys):
    _, shifts = loop
    with capsys.disabled():
        print("\nShifts under load (Te 150 N m, Jv 150 kg m2), default calibration:")
        print("  shift  duration  flare    peak jerk   energy  steady Tout  peak Tout  overshoot")
        for s in shifts:
            if s["kend"] is None:
                print(f"  {s['old']}->{s['new']}: did not complete")
                continue
            print(f"  {s['old']}->{s['new']}   {s['duration']:.3f} s  {s['flare']:5.2f}  {s['jerk']:9.0f}  "
                  f"{s['energy']:7.1f} J  {s['steady']:8.1f}    {s['peak']:8.1f}    {s['overshoot']:.3f}")


@pytest.mark.parametrize("i", range(len(SEQUENCE)), ids=SHIFT_IDS)
def test_shift_completes(loop, i):
    res, shifts = loop
    s = shifts[i]
    name = f"shift {s['old']} -> {s['new']}"
    assert s["started"], f"{name}: shiftActive must be true in the step after the demand changed"
    assert s["kend"] is not None, f"{name}: shiftActive still true 2 s after the demand (no completion)"
    assert s["count_after"] == s["count_before"] + 1, (
        f"{name}: shiftCount must increase by exactly 1: {s['count_before']} -> {s['count_after']}"
    )
    assert s["gear_end"] == s["new"] and np.all(s["gear_after"] == s["new"]), (
        f"{name}: gear output must be {s['new']} from the end of the shift to the next demand: "
        f"values {sorted(set(s['gear_after'].tolist()))}"
    )
    assert not s["active_after"].any(), f"{name}: shiftActive must stay false after the shift"
    assert s["duration"] < MAX_DURATION, f"{name}: lastShiftDuration {s['duration']:.3f} s >= {MAX_DURATION} s"
    assert abs(s["duration"] - s["wall_duration"]) <= 1.5 * H, (
        f"{name}: lastShiftDuration {s['duration']:.4f} s must be the time from the demand to the end of "
        f"shiftActive, {s['wall_duration']:.4f} s (one step)"
    )
    assert s["phases"] == [1, 2, 3, 4], f"{name}: the shift must go through fill, torque, inertia, end: {s['phases']}"
    want = {e: (2 if e in GEAR_ELEMENTS[s["new"]] else 0) for e in ELEMENTS}
    assert s["states_after"] == want, (
        f"{name}: element states {STEADY_WINDOW[0]} s after the shift must be those of gear {s['new']} "
        f"({'+'.join(sorted(GEAR_ELEMENTS[s['new']]))} locked, the others open): {s['states_after']}"
    )


@pytest.mark.parametrize("i", range(len(SEQUENCE)), ids=SHIFT_IDS)
def test_shift_quality(loop, i):
    _, shifts = loop
    s = shifts[i]
    assert s["kend"] is not None, "shift did not complete"
    name = f"shift {s['old']} -> {s['new']}"
    assert 0.0 <= s["flare"] <= MAX_FLARE, (
        f"{name}: flare (lastShiftFlare) {s['flare']:.2f} rad/s exceeds {MAX_FLARE} rad/s (measured <= 17.4 up, "
        f"<= 1.2 down with the default calibration; see the module docstring)"
    )
    assert s["overshoot"] <= MAX_OVERSHOOT, (
        f"{name}: peak output torque {s['peak']:.1f} N m while the new gear carries the load is "
        f"{s['overshoot']:.3f} x the steady {s['steady']:.1f} N m in gear {s['new']} (bound {MAX_OVERSHOOT}: "
        f"1.6 x inertia-phase capacity target + losses + ~6 % dynamics)"
    )
    assert s["energy"] > 0 and s["jerk"] > 0, f"{name}: shift energy {s['energy']} J and jerk {s['jerk']} must be > 0"


def test_no_tie_up_during_the_loop(loop):
    res, _ = loop
    tie = res["tieUp"]
    assert not tie.any(), (
        f"the default calibration must never tie the gear train up: tieUp true at t = {res['time'][tie][:5]} s"
    )


@pytest.mark.parametrize("i", range(len(SEQUENCE)), ids=SHIFT_IDS)
def test_torque_reduction_only_in_upshift_inertia_phase(loop, i):
    """Spec section 3: during the inertia phase (of an upshift) the control asks the engine for
    a torque reduction, torqueReductionFraction 0.4 x the input torque at the shift start; at no
    other time. Power-on downshifts need the engine to speed up: no reduction (at most an increase)."""
    res, shifts = loop
    s = shifts[i]
    k0 = int(round(SEQUENCE[i][0] / H))
    red = res["torqueReductionRequest"][k0 + 1:s["kend"] + 1]
    phase = res["shiftPhase"][k0 + 1:s["kend"] + 1]
    name = f"shift {s['old']} -> {s['new']}"
    if s["new"] > s["old"]:
        inertia = phase == 3
        expected = 0.4 * s["drive_torque_at_start"]
        assert np.all(red[~inertia] == 0.0), f"{name}: torque reduction outside the inertia phase: max {red[~inertia].max()}"
        # The control enters the inertia phase at the end of the torque phase's last sub-step and
        # sets the request from the next one: the first inertia-phase point may still show 0.
        during = red[inertia][1:]
        assert inertia.sum() > 10 and red[inertia][0] in (0.0, during[0]), (
            f"{name}: inertia phase {inertia.sum()} points, first request {red[inertia][0]}"
        )
        ok = bool(np.all(np.abs(during - expected) <= 0.02 * expected))
        assert ok, (
            f"{name}: torque reduction during the inertia phase must be 0.4 x the input torque at the shift "
            f"start = {expected:.2f} N m (2 %): {during.min():.2f}..{during.max():.2f}"
        )
    else:
        # A negative request is no reduction but the kickdown's assist, a torque increase asked
        # of the source (shift.downshiftAssistRatio), which this rig's constant-torque engine
        # does not follow.
        assert np.all(red <= 0.0), f"{name}: a power-on downshift must not ask for a torque reduction: max {red.max()}"


# --------------------------------------------------------------------------------------------
# A bad calibration


def single_shift(make, old, new, values=None, name="shift"):
    dt = start_drivetrain(make, old, 150.0, values=values, name=name)
    k0 = 500
    dt.run(2.5, {k0: {"gearDemand": new}})
    res = dt.result()
    dt.inst.free()
    return res, analyse_shift(res, k0, len(res["time"]) - 1, old, new)


def test_too_long_fill_pulse_is_a_bad_shift(gearbox_unzipdir, gearbox_md, capsys):
    """shift.fillPulseTime 0.2 s instead of the default 0.033 s (1 A for 0.2 s) over-fills the oncoming
    element: it grips at full pressure while the off-going one still holds (a tie-up during the
    fill), so the output torque collapses (the gear train brakes the vehicle) and rings, and the
    jerk multiplies. The same 1 -> 2 shift from the same settled start must show a peak jerk at
    least 2x and a torque dip (steady output torque in 2nd minus the lowest output torque during
    the shift; with the default calibration that is the ordinary torque-phase hole) at least 2x
    those of the default calibration (measured ~5.5x and ~9x; the runs are deterministic, so 2x
    is a margin against calibration-neutral model changes, not against noise)."""
    make = _make_factory(gearbox_unzipdir, gearbox_md)
    good_res, good = single_shift(make, 1, 2, name="good")
    bad_res, bad = single_shift(make, 1, 2, values={"shift.fillPulseTime": 0.2}, name="bad")
    assert good["kend"] is not None and bad["kend"] is not None, "both shifts must complete"

    def deviation(res, s):
        k0 = 500
        return float(s["steady"] - res["outputTorque"][k0 + 1:s["kend"] + 1].min())

    dev_good, dev_bad = deviation(good_res, good), deviation(bad_res, bad)
    with capsys.disabled():
        print(f"\n1->2 default: jerk {good['jerk']:.0f} N m/s, torque dip {dev_good:.1f} N m, "
              f"min Tout {good_res['outputTorque'][501:good['kend']].min():.1f} N m, tie-up {good_res['tieUp'].any()}; "
              f"fillPulseTime 0.2 s: jerk {bad['jerk']:.0f} N m/s, torque dip {dev_bad:.1f} N m, "
              f"min Tout {bad_res['outputTorque'][501:bad['kend']].min():.1f} N m, tie-up {bad_res['tieUp'].any()}")
    assert bad["jerk"] >= 2.0 * good["jerk"], (
        f"a 0.2 s fill pulse must give a clearly worse shift: peak jerk {bad['jerk']:.0f} N m/s vs "
        f"{good['jerk']:.0f} N m/s with the default 0.033 s (expected >= 2x)"
    )
    assert dev_bad >= 2.0 * dev_good, (
        f"a 0.2 s fill pulse must disturb the output torque more: torque dip below the steady 2nd-gear torque "
        f"{dev_bad:.1f} N m vs "
        f"{dev_good:.1f} N m (expected >= 2x)"
    )
    assert not good_res["tieUp"].any(), "the default 1 -> 2 shift must not tie up"
    assert bad_res["tieUp"].any(), (
        "with the oncoming element at full pressure while the off-going one still holds, tieUp must be "
        "reported during the bad shift"
    )


# --------------------------------------------------------------------------------------------
# Tie-up of three elements


def test_three_incompatible_elements_flag_a_tie_up(gearbox_unzipdir, gearbox_md):
    """External valve control: C2 + B2 (1st gear) at 1.0 A while the engine drives the vehicle
    at Te = 150 N m; at t = 0.5 s B1 is also commanded to 1.0 A. C2 + B2 + B1 cannot turn
    together (B1 holds the large sun, which 1st gear turns backwards): tieUp must become true
    once B1 grips, the gear train brakes itself (B1 slips at its capacity against the engine):
    the engine, which accelerated before, decelerates although it still delivers 150 N m, the
    output torque turns negative (the vehicle is braked), and a warning names the tie-up."""
    make = _make_factory(gearbox_unzipdir, gearbox_md)
    vals = {"externalValveControl": True, "C2.solenoidCurrentCommand": 1.0, "B2.solenoidCurrentCommand": 1.0}
    dt = start_drivetrain(make, 1, 150.0, values=vals, name="tie-up", logging_on=True,
                          categories=["logEvents", "logStatusWarning"])
    k_cmd = 500
    dt.run(1.5, {k_cmd: {"B1.solenoidCurrentCommand": 1.0}})
    res = dt.result()
    t = res["time"]
    tie = res["tieUp"]
    log = list(dt.inst.log)
    assert not tie[:k_cmd + 1].any(), f"no tie-up with C2 + B2 only: tieUp at t = {t[:k_cmd + 1][tie[:k_cmd + 1]][:3]}"
    assert tie[k_cmd + 1:].any(), (
        f"C2 + B2 + B1 at 1.0 A: tieUp must become true (B1 capacity reached {res['B1.capacity'].max():.0f} N m)"
    )
    k_tie = k_cmd + 1 + int(np.argmax(tie[k_cmd + 1:]))
    assert t[k_tie] - t[k_cmd] < 0.15, (
        f"tieUp only {t[k_tie] - t[k_cmd]:.3f} s after B1 was commanded (fill ~0.05 s expected, 0.15 s allowed)"
    )
    assert tie[k_tie:].all(), f"tieUp must stay true while the three elements stay engaged"
    # The gear train brakes: engine decelerates against its own 150 N m, the output is braked.
    k_a, k_b = int(round(0.3 / H)), k_cmd
    acc_before = (res["we"][k_b] - res["we"][k_a]) / (t[k_b] - t[k_a])
    k_c, k_d = int(round(0.8 / H)), len(t) - 1
    acc_after = (res["we"][k_d] - res["we"][k_c]) / (t[k_d] - t[k_c])
    assert acc_before > 0, f"set-up: the engine must accelerate before the tie-up: {acc_before:.2f} rad/s2"
    assert acc_after < -5.0, (
        f"in tie-up the gear train brakes: the engine (still at 150 N m) must decelerate; "
        f"dwe/dt = {acc_after:.2f} rad/s2 over 0.8..1.5 s (before: {acc_before:+.2f} rad/s2; bound -5 rad/s2)"
    )
    t_out_after = res["outputTorque"][k_c:]
    assert t_out_after.max() < 0, (
        f"in tie-up the output is braked: outputTorque must be < 0 after 0.8 s: max {t_out_after.max():.1f} N m "
        f"(it was {res['outputTorque'][k_cmd]:.1f} N m driving before)"
    )
    b1 = np.abs(res["B1.torque"])
    assert b1[k_c:].min() > 0.9 * res["B1.capacity"][-1] and b1[:k_cmd].max() == 0.0, (
        f"B1 must carry nothing before and slip at its capacity {res['B1.capacity'][-1]:.0f} N m in the tie-up: "
        f"|B1.torque| {b1[k_c:].min():.0f}..{b1[k_c:].max():.0f} N m"
    )
    assert np.all(res["B1.state"][k_c:] == 1), "B1 must be slipping (state 1) in the tie-up"
    warnings = [r for r in log if r.status == 1 and "tie-up" in r.message.lower()]
    assert warnings, "a warning (fmi2Warning) mentioning the tie-up must be logged:\n" + format_log(log)
    msg = warnings[0].message
    assert all(e in msg for e in ["C2", "B1", "B2"]), f"the tie-up warning must name C2, B1 and B2: {msg!r}"
    assert len(warnings) == 1, "one warning when the tie-up begins, not one per step:\n" + format_log(warnings)
