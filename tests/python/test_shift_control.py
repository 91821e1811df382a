"""Closed-loop shift control across the operating map (issue 11, section 1), from the outside.

Rig (the issue's): engine inertia Je = 0.35 kg m2 with a constant torque Te (the engine honours
torqueReductionRequest, as an engine controller would), 25 kg m2 on the gearbox output against a
constant 15 N m drag, both integrated by the master at the 1 ms communication step
(test_gearbox_support.Drivetrain). Each shift starts from a settled state 0.3 s in.

Targets, with the default calibration: the shift completes within 1.0 s of the demand, the
oncoming element locks once, no tie-up, flare (input above both synchronous speeds) at most
200 rpm; on the HybridVehicle (the default vehicle) the peak longitudinal jerk of a part-load
upshift is at most 10 m/s3.

Where 1.0 s is out of reach: the speed change of the inertia phase needs at least
t_min = J_in |dw| / T, with J_in = Je + 0.10 kg m2 (the gear-train members that turn with the
input while both shifting elements slip: the rig's input accelerates at 220 rad/s2 under 100 N m
with both open, 100 / 220 - 0.35 = 0.10) and T the torque that can change the input speed:

* power-on upshift: what the oncoming element may pull with, max(2 (1 + inertiaPhaseMargin)
  max(Te, minReferenceTorque), pullTorque), less the engine torque left after the reduction;
* power-off upshift: pullTorque plus the engine's drag;
* power-on downshift: Te plus the oncoming element's help, pullTorque. The help builds up and
  fades at downshiftTorqueRate of output torque (the jerk limit), i.e. at
  downshiftTorqueRate / |r_to| of input torque: each ramp takes t_help = pullTorque |r_to| /
  downshiftTorqueRate and gives half the help, so the two miss pullTorque t_help of impulse,
  which takes another t_ramps = pullTorque t_help / (Te + pullTorque) to make up;
* coast downshift: pullTorque less the engine's drag.

A controller that follows a smooth trajectory takes longer than the bang-bang t_min: the bound
used is fill (pulse + hold) + torque phase + end phase + 1.5 t_min, where that exceeds 1.0 s; on a
power-on downshift the torque phase is the handover ramp, the step from the old gear's output
torque to the new gear's over downshiftTorqueRate (at least downshiftTorquePhaseTime) plus the
40 ms over which its rate eases in and out, plus the synchronization, downshiftSyncTime, and the
help's ramps add t_ramps. E.g. a kickdown 3 -> 2 at 30 N m from 3000 rpm: dw = 314 (2.14 / 1.48
- 1) = 140 rad/s, T = 30 + 220 = 250 N m, t_min = 0.45 x 140 / 250 = 0.25 s, t_help = 220 x 2.14
/ 1800 = 0.26 s, t_ramps = 220 x 0.26 / 250 = 0.23 s, bound 0.113 + (0.1 + 0.04 + 0.07) + 0.04 +
1.5 x 0.25 + 0.23 = 0.97 s (measured 0.60 s: the input needs less than the whole help). E.g. a
coast 6 -> 4 at 3500 rpm: dw = 367 (1.156 / 0.677 - 1) = 259 rad/s, T = 220 - 15 = 205 N m,
t_min = 0.45 x 259 / 205 = 0.57 s, bound 0.113 + 0.15 + 0.04 + 1.5 x 0.57 = 1.16 s (0.15 s the
torque phase, torquePhaseTime): no calibration with pullTorque = 220 N m shifts it in 1.0 s
(from 2500 rpm, dw = 185 rad/s, it is in reach: 0.91 s; with the earlier default of 180 N m
it was not).
A larger pullTorque buys time with a deeper torque hole.
"""

from __future__ import annotations

import numpy as np
import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    GEAR_ELEMENTS, H, closed_form_ratio, gearbox_fmu, gearbox_md, gearbox_unzipdir,
    make_gearbox, start_drivetrain,
)
from test_hybrid_support import HybridLoop, hybrid_fmu, hybrid_md, hybrid_unzipdir, make_hybrid  # noqa: F401

RPM = np.pi / 30.0
JE, JV, DRAG = 0.35, 25.0, 15.0
J_IN = JE + 0.10  # kg m2, see the module docstring
K0 = int(round(0.3 / H))  # the demand changes before this step
MAX_DURATION = 1.0  # s
MAX_FLARE = 200.0  # rpm
MAX_JERK = 10.0  # m/s3, part load, default vehicle
#: The handover ramp's rate eases in and out over this time (shift_control/mod.rs
#: HANDOVER_EASE_TIME), which lengthens the ramp by as much.
HANDOVER_EASE_TIME = 0.04  # s


def _start(md, name: str) -> float:
    return float(next(v.start for v in md.modelVariables if v.name == name))


def run_shift(make_gearbox, a: int, b: int, te: float, rpm: float, t_run: float = 2.2,
              engine_torque=None) -> dict:
    """One shift on the rig; `engine_torque(t)` replaces the constant `te` where given."""
    extra = {} if engine_torque is None else {"engine_torque": engine_torque}
    dt = start_drivetrain(make_gearbox, a, rpm * RPM, Je=JE, Te=te, Jv=JV, road=(DRAG, 0.0, 0.0),
                          name=f"shift-{a}{b}", **extra)
    dt.run(0.3 + t_run, {K0: {"gearDemand": b}})
    r = dt.result()
    dt.inst.free()
    on = sorted(GEAR_ELEMENTS[b] - GEAR_ELEMENTS[a])[0]
    active = r["shiftActive"][K0 + 1:]
    out = dict(done=not active.all(), oncoming=on)
    if not out["done"]:
        return out
    kend = K0 + 1 + int(np.argmin(active))
    state = r[f"{on}.state"][K0:]
    out.update(
        duration=float(r["lastShiftDuration"][kend]),
        inertia=float(r["lastShiftInertiaPhaseTime"][kend]),
        torque_phase=float(r["lastShiftTorquePhaseTime"][kend]),
        flare_rpm=float(r["lastShiftFlare"][kend]) / RPM,
        tie_up=bool(r["lastShiftTieUp"][kend]) or bool(r["tieUp"][K0:].any()),
        locks=int(np.sum((state[1:] == 2) & (state[:-1] != 2))),
        fmu_locks=int(r["lastShiftOncomingLocks"][kend]),
        gear_after=int(r["gear"][-1]),
        count=int(r["shiftCount"][-1]),
    )
    return out


def duration_limit(kind: str, a: int, b: int, te: float, rpm: float, md) -> float:
    """1.0 s, or the bound of the module docstring where 1.0 s is out of reach."""
    p = {n: _start(md, f"shift.{n}") for n in [
        "fillPulseTime", "fillHoldTime", "torquePhaseTime", "downshiftTorquePhaseTime", "endTime",
        "pullTorque", "inertiaPhaseMargin", "torqueReductionFraction", "minReferenceTorque",
        "downshiftTorqueRate", "downshiftSyncTime"]}
    dw = rpm * RPM * abs(1.0 - closed_form_ratio(b) / closed_form_ratio(a))
    if kind == "up":
        pull = max(2.0 * (1.0 + p["inertiaPhaseMargin"]) * max(te, p["minReferenceTorque"]), p["pullTorque"])
        torque = pull - (1.0 - p["torqueReductionFraction"]) * te
    elif kind == "off-up":
        torque = p["pullTorque"] + abs(te)
    elif kind == "kick":
        torque = te + p["pullTorque"]
        t_help = p["pullTorque"] * closed_form_ratio(b) / p["downshiftTorqueRate"]
    else:
        torque = p["pullTorque"] - abs(te)
    if kind == "kick":
        step = te * (closed_form_ratio(b) - closed_form_ratio(a))
        ramp = max(p["downshiftTorquePhaseTime"], step / p["downshiftTorqueRate"])
        handover = ramp + min(HANDOVER_EASE_TIME, ramp) + p["downshiftSyncTime"]
        handover += p["pullTorque"] * t_help / torque  # t_ramps
    else:
        handover = p["torquePhaseTime"]
    fixed = p["fillPulseTime"] + p["fillHoldTime"] + handover + p["endTime"]
    return max(MAX_DURATION, fixed + 1.5 * J_IN * dw / torque)


def check_targets(s: dict, name: str, limit: float) -> None:
    assert s["done"], f"{name}: still shifting 2.2 s after the demand"
    assert s["count"] == 1, f"{name}: shiftCount {s['count']} (one shift expected)"
    assert s["duration"] <= limit, f"{name}: {s['duration']:.3f} s > {limit:.3f} s"
    assert s["locks"] == 1, f"{name}: the oncoming {s['oncoming']} locked {s['locks']} times"
    assert not s["tie_up"], f"{name}: tie-up"
    assert s["flare_rpm"] <= MAX_FLARE, f"{name}: flare {s['flare_rpm']:.0f} rpm > {MAX_FLARE} rpm"


# --------------------------------------------------------------------------------------------
# The cases: power-on 2 -> 1 and 3 -> 2 at 100 N m took 1.97 s and 1.4 s (the off-going
# element held, the inertia phase ran into its timeout).


@pytest.mark.parametrize("a,b", [(2, 1), (3, 2)], ids=["2to1", "3to2"])
def test_rig_power_on_downshift_within_one_second(make_gearbox, gearbox_md, a, b):
    s = run_shift(make_gearbox, a, b, 100.0, 2000.0)
    name = f"power-on {a} -> {b} at 100 N m, 2000 rpm"
    check_targets(s, name, MAX_DURATION)
    timeout = _start(gearbox_md, "shift.inertiaPhaseTimeout")
    assert s["inertia"] < 0.5 * timeout, f"{name}: inertia phase {s['inertia']:.3f} s (timeout {timeout} s)"
    assert s["gear_after"] == b


def test_kickdown_holds_an_engine_torque_that_arrives_during_the_shift(make_gearbox):
    """The WLTC case (a 2 -> 1 kickdown during which the hybrid controller starts the engine):
    the shift's torque caps are sized by the input torque at its start, 60 N m here, and 0.2 s
    into the shift 240 N m arrive. The flare guard lets the caps grow with the flare beyond
    twice the sync offset, so the flare stays within the 200 rpm target and the shift completes
    within 1.0 s with one lock. (Without the guard the WLTC's such kickdown flared 1033 rpm and
    took 2.0 s.)"""
    t_jump = 0.3 + 0.2
    s = run_shift(make_gearbox, 2, 1, 60.0, 1100.0,
                  engine_torque=lambda t: 60.0 if t < t_jump else 240.0)
    name = "power-on 2 -> 1 from 1100 rpm, 60 -> 240 N m 0.2 s into the shift"
    check_targets(s, name, MAX_DURATION)
    assert s["gear_after"] == 1


# --------------------------------------------------------------------------------------------
# A sample of the map: the four shift types, every single-step pair, the one-element skip
# shifts 6<->4, 5<->3, 4<->2, loads from overrun (-15 N m) and zero to full (300 N m), low to
# high speeds.

SAMPLE = [
    # power-on upshifts
    ("up", 1, 2, 100, 1500), ("up", 1, 2, 300, 2500), ("up", 2, 3, 250, 3000), ("up", 3, 4, 20, 4500),
    ("up", 4, 5, 100, 3000), ("up", 5, 6, 250, 1500), ("up", 2, 4, 100, 3000), ("up", 3, 5, 250, 1500),
    ("up", 4, 6, 20, 4500),
    # power-off upshifts (engine overrun and zero torque)
    ("off-up", 2, 3, -15, 1500), ("off-up", 4, 5, -15, 3000), ("off-up", 3, 5, -15, 3000),
    ("off-up", 5, 6, 0, 3000), ("off-up", 1, 2, 0, 2500), ("off-up", 3, 4, -15, 2000),
    # power-on downshifts (kickdown)
    ("kick", 2, 1, 300, 1200), ("kick", 3, 2, 30, 3000), ("kick", 4, 3, 250, 1200),
    ("kick", 5, 4, 100, 2000), ("kick", 6, 5, 30, 2000), ("kick", 4, 2, 250, 2000),
    ("kick", 5, 3, 100, 1200), ("kick", 6, 4, 30, 3000), ("kick", 6, 4, 300, 2000),
    # coast downshifts
    ("coast", 2, 1, -15, 1200), ("coast", 3, 2, -15, 2500), ("coast", 4, 3, -15, 1200),
    ("coast", 5, 4, -15, 2500), ("coast", 6, 5, -15, 1200), ("coast", 4, 2, -15, 2500),
    ("coast", 5, 3, -15, 1200), ("coast", 6, 4, -15, 2500),
]


@pytest.mark.parametrize("kind,a,b,te,rpm", SAMPLE, ids=[f"{k}-{a}to{b}-{t}Nm-{r}rpm" for k, a, b, t, r in SAMPLE])
def test_shift_map_sample_meets_the_targets(make_gearbox, gearbox_md, kind, a, b, te, rpm):
    s = run_shift(make_gearbox, a, b, float(te), float(rpm))
    limit = duration_limit(kind, a, b, float(te), float(rpm), gearbox_md)
    check_targets(s, f"{kind} {a} -> {b} at {te} N m, {rpm} rpm", limit)
    assert s["gear_after"] == b
    # The FMU's own count, from its internal steps, is the rig's count from the element state.
    assert s["fmu_locks"] == s["locks"]


def test_duration_limit_is_one_second_where_it_is_in_reach(gearbox_md):
    """The bound only relaxes the target where the physics does: a mid-load upshift and a
    kickdown at 100 N m from 2000 rpm keep 1.0 s; the coast 6 -> 4 from 3500 rpm of the module
    docstring, whose speed step the pull torque cannot make in time, does not."""
    assert duration_limit("up", 2, 3, 100.0, 3000.0, gearbox_md) == MAX_DURATION
    assert duration_limit("kick", 2, 1, 100.0, 2000.0, gearbox_md) == MAX_DURATION
    assert duration_limit("coast", 6, 4, -15.0, 3500.0, gearbox_md) > 1.1


# --------------------------------------------------------------------------------------------
# Peak longitudinal jerk of the default vehicle (HybridVehicle, electric drive through the closed
# K0, the MG torque as the load) at part load.

UPSHIFTS_PART_LOAD = [(2, 3, 120.0, 10.0), (3, 4, 60.0, 15.0), (4, 5, 60.0, 20.0), (5, 6, 30.0, 25.0)]
# Power-on downshifts: the output torque comes back as a ramp at shift.downshiftTorqueRate while
# the oncoming element still slips forward, and it locks along a smooth step (10.3 -> 8.6 m/s3 on
# 6 -> 5 with rigid tyres). 3 -> 2 (42 -> 10.25 m/s3 rigid; with the tyres' slip, the default,
# 12.1, then 11.95 since the speed controller restarts from the held load at the breakaway)
# peaked at the handover ramp's start and end, where its rate stepped and rang the tread: the
# rate eased in and out over 20 ms (shift_control/mod.rs HANDOVER_EASE_TIME), 9.83 m/s3 (30 ms:
# 9.50, but the Gearbox rig's 2 -> 1 above then took 1.007 s); over 40 ms, a smooth step whose
# jerk spectrum has its first zero near the driveline's first mode, with shift.downshiftTorqueRate
# 1800 N.m/s instead of 1600 (2026-12-21). 4 -> 3 (20 -> 15.2 m/s3 rigid,
# 15.35 with slip, a strict xfail until 2026-12-20) peaked just after the off-going element broke
# away: the oncoming C3, waiting at the fill-hold current, landed on its plates and carried some
# 20 N.m before the fill was detected at shift.fillDetectionPressure, slipping at the whole speed
# step. Its landing is now detected by the chamber pressure's rise above its lowest since the
# pulse (shift.fillLandingRise), and the element goes to its kiss point: 6.69 m/s3.
DOWNSHIFTS_PART_LOAD = [(6, 5, 30.0, 25.0), (3, 2, 120.0, 10.0), (4, 3, 60.0, 15.0)]


def hybrid_shift(make_hybrid, a: int, b: int, mg: float, v: float) -> dict:
    inst = make_hybrid(f"jerk-{a}{b}", values={"vehicle.speedStart": v, "gearDemand": a,
                                               "k0SolenoidCurrent": 1.0, "mgTorqueRequest": mg})
    loop = HybridLoop(inst)
    loop.run(0.5, H)
    loop.step(H, {"gearDemand": b})
    loop.run(2.0, H)
    last = dict(loop.last)
    inst.free()
    return last


PART_LOAD_MET = [("up", *c) for c in UPSHIFTS_PART_LOAD] + [("down", *c) for c in DOWNSHIFTS_PART_LOAD]


@pytest.mark.parametrize("kind,a,b,mg,v", PART_LOAD_MET, ids=[f"{k}-{a}to{b}" for k, a, b, _, _ in PART_LOAD_MET])
def test_part_load_shift_jerk_of_the_default_vehicle(make_hybrid, kind, a, b, mg, v):
    """Part-load upshifts, and the power-on downshifts that meet it, within 10 m/s3."""
    last = hybrid_shift(make_hybrid, a, b, mg, v)
    assert last["shiftCount"] == 1 and last["gear"] == b
    assert last["lastShiftDuration"] <= MAX_DURATION
    assert not last["lastShiftTieUp"]
    assert 0.0 < last["lastShiftPeakJerk"] <= MAX_JERK, (
        f"{a} -> {b} at MG {mg} N m, {v} m/s: peak jerk {last['lastShiftPeakJerk']:.1f} m/s3")
