"""The transmission control unit of the HybridController (doc.html, tcu.rs), with the controller
FMU alone in hybrid mode (K0 locked, soc 0.5: no electric driving) and scripted speed sweeps.

The scripted plant is ideal: the gear it reports is the gearDemand of the previous step, the
engine, MG and gearbox input turn at vehicleSpeed / wheelRadius * finalDrive * tcu.ratio[gear],
the target equals the vehicle speed (the driver asks for the road load and m a).

The schedule's load is the demand at the gearbox input over the available torque
(iceTorqueMax + mgTorqueMax), filtered with tcu.loadFilterTime. The scripts set the load through
the available torque: 2 x 5000 N·m (the top of the inputs' declared ranges) makes it ~1e-3 ("no
load"); iceTorqueMax 0 and mgTorqueMax = demand / load give any load exactly. The documented schedule, with up(l) / down(l) the lines from
the Low speeds (no load) to the High speeds (full load) and r_g = tcu.ratio[g]:

* upshift g -> g+1 when n_g > up(l) and the next gear keeps n_{g+1} > 1.1 down(l + loadHysteresis)
  (so the upshift speed is max(up(l), 1.1 down(l + hysteresis) r_g / r_{g+1})); where the
  controller has tcu.loadPeakDecayTime, that guard takes the recent peak of the filtered load
  (falling by 1 in loadPeakDecayTime) instead of l;
* downshift g -> g-1 when n_g < down(l);
* no shift within tcu.minimumGearTime of the last one nor while shiftActive.

Every shift must come in the first step that starts beyond the line and that the gear timer and
shiftActive allow (check_shift_points): to one communication step.
"""

from __future__ import annotations

import math

import pytest

from test_controller_support import (  # noqa: F401 (fixtures)
    GRAVITY,
    HYBRID,
    controller_fmu,
    controller_md,
    controller_unzipdir,
    make_controller,
)

NO_LOAD_AVAILABLE = 5000.0  # iceTorqueMax = mgTorqueMax = 5000 N·m (their declared maximum): load ~1e-3


class Sweep:
    """Scripted plant around a Ctl in hybrid mode."""

    def __init__(self, ctl, v0: float = 1.0):
        self.ctl = ctl
        self.p = ctl.p
        ctl.to_hybrid(v0, 1, soc=0.5, iceTorqueMax=NO_LOAD_AVAILABLE, mgTorqueMax=NO_LOAD_AVAILABLE)
        self.v = v0
        self.prev_target = v0
        self.rec: list[dict] = []
        self.gear = ctl.last["gearDemand"]
        self.filtered = 0.0  # replica of the TCU's load filter (starts with hybrid mode at 0)
        self.peak = 0.0  # and of the decaying peak of the filtered load (tcu.loadPeakDecayTime)
        self._filter(self._load_now(v0, 0.0, 1))  # the hybrid step of to_hybrid

    def _demand(self, v: float, a: float) -> float:
        p = self.p
        road = p["driver.massEstimate"] * GRAVITY * p["driver.rollingResistance"] + 0.5 * p["driver.airDensity"] * p["driver.dragArea"] * v * v
        return (p["driver.massEstimate"] * a + road) * p["driver.wheelRadius"]

    def _load_now(self, v, a, gear, load=None):
        t_in = self._demand(v, a) * self.ctl.ipw(gear)
        if load is None:
            return min(max(t_in / (2 * NO_LOAD_AVAILABLE), 0.0), 1.0)
        return load if t_in > 0 else 0.0

    def _filter(self, load: float) -> None:
        tau = self.p["tcu.loadFilterTime"]
        self.filtered += (load - self.filtered) * (1 - math.exp(-self.ctl.h / tau)) if tau > 0 else load - self.filtered
        if "tcu.loadPeakDecayTime" in self.p:
            self.peak = max(self.peak - self.ctl.h / self.p["tcu.loadPeakDecayTime"], self.filtered)
        else:
            self.peak = self.filtered

    def step(self, v: float, load: float | None = None, shift_active: bool = False) -> dict:
        """One step at vehicle speed v (= target); `load` None: no load, else the exact load."""
        ctl = self.ctl
        g = self.gear
        a = (v - self.prev_target) / ctl.h
        w = ctl.input_speed(v, g)
        inputs = {"vehicleSpeed": v, "targetSpeed": v, "gear": g, "iceSpeed": w, "mgSpeed": w,
                  "gearboxInputSpeed": w, "shiftActive": shift_active}
        if load is None:
            inputs.update(iceTorqueMax=NO_LOAD_AVAILABLE, mgTorqueMax=NO_LOAD_AVAILABLE)
        else:
            t_in = self._demand(v, a) * ctl.ipw(g)
            inputs.update(iceTorqueMax=0.0, mgTorqueMax=max(t_in / load, 1.0) if load > 0 else 5000.0)
        filtered_before = self.filtered
        self._filter(self._load_now(v, a, g, load))
        out = ctl.step(**inputs)
        assert out["hcu.mode"] == HYBRID, f"scenario: mode {out['hcu.mode']} at v = {v:.3f} m/s\n{ctl.log()}"
        self.rec.append({"t": ctl.t, "v": v, "gear_in": g, "w": w, "gearDemand": out["gearDemand"],
                         "filtered": self.filtered, "filtered_before": filtered_before, "peak": self.peak,
                         "demand": out["driver.wheelTorqueDemand"], "shiftActive": shift_active})
        self.gear = out["gearDemand"]
        self.prev_target = v
        self.v = v
        return out

    def ramp(self, v_end: float, a: float, load: float | None = None, shift_active=None) -> None:
        n = int(round(abs(v_end - self.v) / (abs(a) * self.ctl.h)))
        v0 = self.v
        for k in range(1, n + 1):
            v = v0 + math.copysign(a, v_end - v0) * self.ctl.h * k
            self.step(v, load, bool(shift_active(v)) if shift_active else False)

    def hold(self, seconds: float, load: float | None = None) -> None:
        for _ in range(int(round(seconds / self.ctl.h))):
            self.step(self.v, load)

    def shifts(self, since: int = 0) -> list[tuple[int, int, int]]:
        """(record index, from, to) of every gearDemand change."""
        out = []
        prev = self.rec[since - 1]["gearDemand"] if since > 0 else None
        for i in range(since, len(self.rec)):
            g = self.rec[i]["gearDemand"]
            if prev is not None and g != prev:
                out.append((i, prev, g))
            prev = g
        return out

    # documented lines -------------------------------------------------------------------------

    def line(self, low: str, high: str, load: float) -> float:
        lo, hi = self.p[f"tcu.{low}"], self.p[f"tcu.{high}"]
        return lo + (hi - lo) * min(load, 1.0)

    def upshift_speed(self, g: int, load: float, peak: float | None = None) -> float:
        """At filtered load `load`; the guard at the recent peak of the filtered load when the
        controller has tcu.loadPeakDecayTime (else at `load`)."""
        r = self.p
        up = self.line("upshiftSpeedLow", "upshiftSpeedHigh", load)
        guard_load = load if peak is None else peak
        guard = 1.1 * self.line("downshiftSpeedLow", "downshiftSpeedHigh", guard_load + r["tcu.loadHysteresis"])
        return max(up, guard * r[f"tcu.ratio[{g}]"] / r[f"tcu.ratio[{g + 1}]"])

    def downshift_speed(self, load: float) -> float:
        return self.line("downshiftSpeedLow", "downshiftSpeedHigh", load)


def check_gaps(sw: Sweep, what: str) -> list[float]:
    t_min = sw.p["tcu.minimumGearTime"]
    idx = [i for i, _, _ in sw.shifts()]
    gaps = [(b - a) * sw.ctl.h for a, b in zip(idx, idx[1:])]
    short = [g for g in gaps if g < t_min - 1e-9]
    assert not short, f"{what}: gear changes {short} s apart, tcu.minimumGearTime {t_min} s"
    return gaps


def beyond_line(sw: Sweep, r: dict, g0: int, g1: int) -> bool:
    """The documented shift condition g0 -> g1 for record r (its input speed in g0 and the
    filtered load of that step)."""
    if g1 > g0:
        return r["w"] > sw.upshift_speed(g0, r["filtered"], r["peak"])
    return r["w"] < sw.downshift_speed(r["filtered"])


def check_shift_points(sw: Sweep, shifts, what: str) -> list[bool]:
    """Each shift in the first step that is beyond the documented line at the filtered load of
    that step, with shiftActive false and at least tcu.minimumGearTime after the previous gear
    change (the gear timer counts the hybrid steps: the to_hybrid step and every record; a
    timer that ends exactly at a step may, by the round-off of summing h, let the shift come one
    step later). Returns, per shift, whether the timer (not the line) set its time."""
    t_min, h = sw.p["tcu.minimumGearTime"], sw.ctl.h
    all_idx = [i for i, _, _ in sw.shifts()]
    timer_bound = []
    for i, g0, g1 in shifts:
        assert abs(g1 - g0) == 1, f"{what}: shift {g0} -> {g1} skips a gear"
        prev = max([j for j in all_idx if j < i], default=None)

        def timer(k):  # time in gear after the increment of record k
            return (k - prev) * h if prev is not None else (k + 2) * h

        first = prev + 1 if prev is not None else 0
        k_exp = next((k for k in range(first, len(sw.rec))
                      if timer(k) >= t_min - 1e-9 and not sw.rec[k]["shiftActive"]
                      and beyond_line(sw, sw.rec[k], g0, g1)), None)
        bound = k_exp is not None and k_exp > first and beyond_line(sw, sw.rec[k_exp - 1], g0, g1) and (
            timer(k_exp - 1) < t_min - 1e-9 or sw.rec[k_exp - 1]["shiftActive"])
        timer_bound.append(bool(bound))
        r = sw.rec[i]
        line = sw.upshift_speed(g0, r["filtered"], r["peak"]) if g1 > g0 else sw.downshift_speed(r["filtered"])
        ok = k_exp is not None and (i == k_exp or (bound and i == k_exp + 1 and abs(timer(k_exp) - t_min) < 1e-6))
        exp_txt = "never" if k_exp is None else f"at t = {sw.rec[k_exp]['t']:.2f} s (v = {sw.rec[k_exp]['v']:.3f} m/s)"
        assert ok, (
            f"{what}: shift {g0} -> {g1} at t = {r['t']:.2f} s, v = {r['v']:.3f} m/s, input {r['w']:.3f} rad/s, "
            f"filtered load {r['filtered']:.5f} (documented line {line:.3f} rad/s); by the schedule, the gear timer "
            f"({t_min} s) and shiftActive it is due {exp_txt}"
        )
    return timer_bound


# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("load", [None, 0.5, 1.0], ids=["no-load", "half-load", "full-load"])
def test_upshifts_follow_the_schedule(make_controller, load):
    """Ramp from 1 m/s at 1 m/s2 (no load) or 2 m/s2 (loads 0.5, 1; after 8 tcu.loadFilterTime
    at 1 m/s with that load so that the filtered load has settled): the five upshifts 1..6 once
    each, each in the first step beyond the documented upshift speed (and the gear timer). At no
    load the shifts whose next gear clears the guard come at tcu.upshiftSpeedLow (+0.5 rad/s),
    the others later; with load later, at full load at tcu.upshiftSpeedHigh or beyond."""
    ctl = make_controller("upshifts")
    sw = Sweep(ctl)
    sw.hold(8 * sw.p["tcu.loadFilterTime"] + 1.0, load)
    start = len(sw.rec)
    a = 1.0 if load is None else 2.0
    sw.ramp(46.0 if load else 30.0, a, load)
    shifts = sw.shifts(start)
    assert [(g0, g1) for _, g0, g1 in shifts] == [(g, g + 1) for g in range(1, 6)], (
        f"load {load}: gear changes {[(round(sw.rec[i]['v'], 2), g0, g1) for i, g0, g1 in shifts]}, expected 1 -> 2 .. 5 -> 6"
    )
    check_shift_points(sw, shifts, f"upshifts at load {load}")
    check_gaps(sw, f"upshifts at load {load}")
    w = {g0: sw.rec[i]["w"] for i, g0, _ in shifts}
    filtered = {g0: sw.rec[i]["filtered"] for i, g0, _ in shifts}
    low, high = sw.p["tcu.upshiftSpeedLow"], sw.p["tcu.upshiftSpeedHigh"]
    if load is None:
        free = [g for g in range(1, 6) if sw.upshift_speed(g, 0.0) == low]
        for g in free:
            # the "no load" is ~1e-3: the line sits that fraction of the way to the High speed
            line = sw.line("upshiftSpeedLow", "upshiftSpeedHigh", filtered[g])
            assert low < w[g] < line + 0.5, (
                f"no load: {g} -> {g + 1} at {w[g]:.3f} rad/s, upshiftSpeedLow {low}, line at load "
                f"{filtered[g]:.5f}: {line:.3f}"
            )
    else:
        lmin = min(sw.rec[i]["filtered"] for i, _, _ in shifts)
        assert lmin > 0.999 * load, f"scenario: filtered load {lmin:.5f} at a shift, load {load}"
        floor = low + (high - low) * 0.999 * load
        assert all(x > floor for x in w.values()), f"load {load}: upshift speeds {w}, at least {floor:.1f} rad/s"
    print(f"load {load}: upshift input speeds [rad/s] " + ", ".join(f"{g}->{g + 1} {x:.1f}" for g, x in w.items()))


def test_downshifts_follow_the_schedule(make_controller):
    """Up to 2 m/s above the 5 -> 6 upshift speed at no load, then braking at 1 m/s2 to 3 m/s
    (negative demand: load 0):
    downshifts 6 .. 2 -> 1 once each, each in the first step below tcu.downshiftSpeedLow (at the
    decaying filtered load)."""
    ctl = make_controller("downshifts")
    sw = Sweep(ctl)
    v_top = sw.upshift_speed(5, 0.0) / ctl.input_speed(1.0, 5) + 2.0  # 2 m/s above the 5 -> 6 speed
    sw.ramp(v_top, 1.0)
    sw.hold(3.0)
    start = len(sw.rec)
    assert sw.gear == 6, f"scenario: gear {sw.gear} at {v_top:.1f} m/s"
    sw.ramp(3.0, 1.0)
    shifts = sw.shifts(start)
    assert [(g0, g1) for _, g0, g1 in shifts] == [(g, g - 1) for g in range(6, 1, -1)], (
        f"gear changes while braking: {[(round(sw.rec[i]['v'], 2), g0, g1) for i, g0, g1 in shifts]}"
    )
    check_shift_points(sw, shifts, "downshifts, braking")
    check_gaps(sw, "downshifts")


@pytest.mark.parametrize("tau", [1.0, 3.0], ids=["filter-1s", "filter-3s"])
def test_full_load_downshifts_of_the_schedule_at_constant_speed(make_controller, tau):
    """The schedule alone (tcu.kickdownLoad 1.5 switches the kickdown detent off; see
    test_kickdown_detent for it), tcu.loadHysteresis 0.2 and tcu.loadFilterTime `tau` (set
    here: the scenario needs 6th gear at 23 m/s). Cruising at 23 m/s in 6th (input 151.4
    rad/s), then full load: the filtered load
    raises the downshift line; 6 -> 5 in the first step where down(l) exceeds the input
    (l = 0.446: 0.59 s after the load step with 1 s, 1.77 s with 3 s), then 5 -> 4 where the
    line passes 193.9 rad/s (l = 0.85) or, with the 1 s filter (1.9 s), when the gear timer
    allows it (0.59 s + minimumGearTime 1.5 s = 2.09 s); no more (4th: 258.5 rad/s >
    downshiftSpeedHigh 209.4)."""
    ctl = make_controller("kickdown", {"tcu.loadHysteresis": 0.2, "tcu.loadFilterTime": tau,
                                       "tcu.minimumGearTime": 1.5, "tcu.kickdownLoad": 1.5})
    sw = Sweep(ctl)
    sw.ramp(23.0, 1.0)
    sw.hold(3.0)
    assert sw.gear == 6, f"scenario: gear {sw.gear} at 23 m/s"
    start = len(sw.rec)
    sw.hold(10.0, 1.0)
    shifts = sw.shifts(start)
    assert [(g0, g1) for _, g0, g1 in shifts] == [(6, 5), (5, 4)], f"kickdown: {[(sw.rec[i]['t'], g0, g1) for i, g0, g1 in shifts]}"
    bound = check_shift_points(sw, shifts, f"kickdown, filter {tau} s")
    assert bound == [False, tau == 1.0], f"scenario: timer-bound shifts {bound}"


def test_kickdown_detent(make_controller):
    """The same cruise at 23 m/s in 6th with the default kickdown (tcu.kickdownLoad 0.95,
    tcu.kickdownSpeedFraction 0.943 of tcu.upshiftSpeedHigh 366.5 = 345.6 rad/s): full load
    gives 6 -> 4 in the first step (4th: 151.4 * 1.156/0.677 = 258.5 rad/s, at most 345.6; a
    one-element swap), and nothing more while the speed holds (2nd would be two more down;
    from 4th the limit allows 3rd only below 345.6 rad/s: 151.4 * 1.475/0.677 = 329.9, so
    4 -> 3 follows once the 4th-gear shift has ended: kickdown passes the minimum time in gear)."""
    ctl = make_controller("kickdown-detent", {"tcu.loadHysteresis": 0.2, "tcu.loadFilterTime": 1.0})
    sw = Sweep(ctl)
    sw.ramp(23.0, 1.0)
    sw.hold(3.0)
    assert sw.gear == 6, f"scenario: gear {sw.gear} at 23 m/s"
    start = len(sw.rec)
    sw.hold(3.0, 1.0)
    shifts = sw.shifts(start)
    steps = [i - start for i, _, _ in shifts]
    assert [(g0, g1) for _, g0, g1 in shifts] == [(6, 4), (4, 3)], f"kickdown: {shifts}"
    assert steps[0] == 0, f"the kickdown came {steps[0]} steps after the full-load step"


@pytest.mark.parametrize("t_min", [None, 0.8], ids=["default", "0.8s"])
def test_minimum_time_in_gear(make_controller, t_min):
    """Acceleration at 8 m/s2 at no load: the schedule would shift faster than the gear timer
    allows; every gap >= tcu.minimumGearTime, each shift exactly when timer and line allow it,
    and at least three shifts are set by the timer."""
    values = {} if t_min is None else {"tcu.minimumGearTime": t_min}
    ctl = make_controller("min-gear-time", values)
    sw = Sweep(ctl)
    t_min = sw.p["tcu.minimumGearTime"]
    sw.ramp(min(1.0 + 8.0 * (5 * t_min + 2.0), 99.0), 8.0)
    shifts = sw.shifts()
    assert [(g0, g1) for _, g0, g1 in shifts] == [(g, g + 1) for g in range(1, 6)], f"shifts {shifts}"
    gaps = check_gaps(sw, f"8 m/s2, minimumGearTime {t_min}")
    bound = check_shift_points(sw, shifts, f"8 m/s2, minimumGearTime {t_min}")
    assert sum(bound) >= 3, f"scenario: only {sum(bound)} shifts set by the gear timer (gaps {gaps})"


@pytest.mark.parametrize("half", [0.5, 1.0], ids=["1Hz", "0.5Hz"])
@pytest.mark.parametrize("v", [7.0, 9.5, 12.25, 15.0, 20.0])
def test_no_hunting_with_a_pulsing_load(make_controller, v, half):
    """Cruising (after 15 s at no load), then 30 s of a pedal pulsing between no load and full
    load (`half` seconds each, 1 Hz and 0.5 Hz: faster than or as fast as the load filter's
    tcu.loadFilterTime of 1 s, which "keeps a pulsing pedal from moving the shift lines"): the
    filter and the hysteresis allow at most one gear change (to the gear that suits the mean
    load); a hunting schedule changes gear with every pulse or two."""
    # A pedal pulsing below the kickdown detent: the schedule and its filter alone.
    ctl = make_controller("pulsing", {"tcu.kickdownLoad": 1.5})
    sw = Sweep(ctl)
    sw.ramp(v, 1.0)
    sw.hold(15.0)
    start = len(sw.rec)
    for k in range(int(round(30 / half))):
        sw.hold(half, 1.0 if k % 2 == 0 else 1e-9)
    shifts = sw.shifts(start)
    lo = min(r["filtered"] for r in sw.rec[start + 500:])
    hi = max(r["filtered"] for r in sw.rec[start + 500:])
    assert len(shifts) <= 1, (
        f"pulsing load ({half} s on, {half} s off) at {v} m/s: the filtered load swings {lo:.3f} .. {hi:.3f}; "
        f"{len(shifts)} gear changes in 30 s (time, from, to): "
        f"{[(round(sw.rec[i]['t'], 2), g0, g1) for i, g0, g1 in shifts]}"
    )
    check_gaps(sw, f"pulsing at {v} m/s")


def test_holds_while_shift_active(make_controller):
    """shiftActive true across the 3 -> 4 upshift speed (no load, 1 m/s2) and across the 4 -> 3
    downshift speed (braking): no gear change while it is true; the held shift comes in the
    first step with shiftActive false."""
    ctl = make_controller("shift-active")
    sw = Sweep(ctl)
    v_up = sw.upshift_speed(3, 0.0) / ctl.input_speed(1.0, 3)  # vehicle speed of the 3 -> 4 line
    v_down = sw.downshift_speed(0.0) / ctl.input_speed(1.0, 4)
    sw.ramp(25.0, 1.0, shift_active=lambda x: v_up - 0.5 < x < v_up + 0.8)
    sw.hold(2.0)
    sw.ramp(3.0, 1.0, shift_active=lambda x: v_down - 0.8 < x < v_down + 0.5)
    for i, g0, g1 in sw.shifts():
        r = sw.rec[i]
        assert not r["shiftActive"], f"gear change {g0} -> {g1} at v = {r['v']:.3f} m/s while shiftActive"
    check_shift_points(sw, sw.shifts(), "shiftActive windows")
    for (g0, g1), v_line in (((3, 4), v_up), ((4, 3), v_down)):
        k = [i for i, a, b in sw.shifts() if (a, b) == (g0, g1)]
        assert len(k) == 1, f"{g0} -> {g1}: {len(k)} times"
        r, prev = sw.rec[k[0]], sw.rec[k[0] - 1]
        assert prev["shiftActive"] and abs(r["v"] - v_line) > 0.4, (
            f"{g0} -> {g1} at v = {r['v']:.3f} m/s (line at {v_line:.3f}): expected in the first step after "
            f"shiftActive fell (the step before had shiftActive {prev['shiftActive']})"
        )
