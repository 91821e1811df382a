"""The derived limits of the shift map (tools/shiftcal/bounds.py, issue 11: "state where a
target is physically out of reach, with the numbers").

* Known answers of the profile problem: the symmetric triangle J = 4 A / D^2, the same pulse
  under a grip cap (a trapezoid), the shortest duration D = 2 sqrt(A / J).
* Three shifts worked by hand from the FMU's default parameters (efficiencies set to 1 and the
  jerk filter off, so that each bound is the root of one quadratic): a power-on upshift 2 -> 3,
  a kickdown 3 -> 2 and a coast downshift 4 -> 3 at stated operating points, within 0.1 % (the
  coast downshift with and without the MG's torque increase).
* A bound must be a lower bound: on a fresh run of map shifts (the ones closest to their bound
  and the ones with the largest bounds of the 2026-12-20 map), no measured peak jerk is below
  the bound at the duration that shift took. A shift that beat it would prove the model wrong.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from shiftcal import bounds  # noqa: E402
from shiftcal.cases import ShiftCase, ShiftKind  # noqa: E402
from shiftcal.model import ModelInfo  # noqa: E402
from shiftcal.objective import duration_of  # noqa: E402

FMU = ROOT / "target" / "fmu" / "HybridVehicle.fmu"
VEHICLE = ROOT / "data" / "vehicles" / "default-suv.json"


@pytest.fixture(scope="module")
def info():
    if not FMU.is_file():
        pytest.fail(f"{FMU} missing: run cargo xtask dist --host")
    return ModelInfo(FMU)


@pytest.fixture(scope="module")
def lossless(info):
    """The default driveline with efficiencies 1 and no jerk filter (the hand cases)."""
    p = bounds.parameters_of(info, {"finalDrive.efficiency": 1.0, "gearbox.pgs1.meshEfficiency": 1.0,
                                    "gearbox.ravigneaux.meshEfficiency": 1.0})
    return dataclasses.replace(bounds.Driveline.from_parameters(p), filter_time=0.0)


# --------------------------------------------------------------------------------------------
# the profile problem


def test_symmetric_pulse_needs_four_area_over_duration_squared():
    # e_s = e_e = 0: the best profile is a triangle of base D and height J D / 2.
    pulse = bounds.Pulse(area=0.4, start=0.0, end=0.0)
    assert bounds.min_jerk(pulse, 1.0, 0.0) == pytest.approx(4 * 0.4 / 1.0**2, rel=1e-9)
    assert bounds.min_jerk(pulse, 0.5, 0.0) == pytest.approx(4 * 0.4 / 0.5**2, rel=1e-9)
    # and the shortest duration at a given jerk, D = 2 sqrt(A / J): 2 sqrt(0.04) = 0.4 s
    assert bounds.min_duration(pulse, 10.0, 0.0) == pytest.approx(0.4, rel=1e-9)


def test_grip_cap_turns_the_triangle_into_a_trapezoid():
    # cap 0.5 m/s2, A = 0.4 m/s, D = 1 s: J/4 - (J/2 - 0.5)^2 / J = 0.4 gives J = 2.5 m/s3
    # (rise 0.2 s, plateau 0.6 s, fall 0.2 s: area 0.5 x (1 + 0.6) / 2 = 0.4).
    pulse = bounds.Pulse(area=0.4, start=0.0, end=0.0, cap=0.5)
    assert bounds.min_jerk(pulse, 1.0, 0.0) == pytest.approx(2.5, rel=1e-9)


def test_kickdown_knee_makes_the_deviation_beyond_it_worth_less():
    # knee 0.5 m/s2, beyond it half the worth (r_from / r_to = 0.5), A = 0.4 m/s, D = 1 s,
    # triangle of peak x = J / 2: area 2 G(x) / J with G(x) = 0.125 + 0.5 y + 0.25 y^2,
    # y = x - 0.5; 2 G / J = 0.4 -> 0.25 y^2 + 0.1 y - 0.075 = 0 -> y = 0.38310, J = 1.76619
    # (1.6 without the knee).
    pulse = bounds.Pulse(area=0.4, start=0.0, end=0.0, knee=0.5, beyond=0.5)
    assert bounds.min_jerk(pulse, 1.0, 0.0) == pytest.approx(1.76619, rel=1e-5)


def test_zero_load_power_on_downshift_is_bounded_as_the_coast_downshift(lossless):
    """The same physical shift (the input torque is the engine's drag) gets the same bound
    whatever its label."""
    op = bounds.OperatingPoint(input_torque=-24.0, acceleration=-0.77, output_speed=450.0)
    on = bounds.jerk_bound(ShiftCase(ShiftKind.POWER_ON_DOWN, 6, 4, 0.0, "high"), lossless, op, 1.0)
    coast = bounds.jerk_bound(ShiftCase(ShiftKind.COAST_DOWN, 6, 4, 0.0, "high"), lossless, op, 1.0)
    assert on == coast


def test_filter_only_lowers_the_bound_and_by_little():
    pulse = bounds.Pulse(area=0.3, start=0.2, end=-0.05)
    raw, filtered = bounds.min_jerk(pulse, 1.0, 0.0), bounds.min_jerk(pulse, 1.0, 0.01)
    assert 0.95 * raw < filtered < raw


def test_lepelletier_ratios_are_the_fmus(info):
    """The closed forms against the ratios the map's rig measures on the FMU (input over output
    speed at the start in each gear): 3.5304, 2.1397, 1.4754, 1.1556, 0.8666, 0.6768."""
    d = bounds.Driveline.from_parameters(bounds.parameters_of(info, {}))
    measured = {1: 3.530444964871187, 2: 2.1396636150734545, 3: 1.4754098360655743,
                4: 1.1556151782292068, 5: 0.86662834147743, 6: 0.6767676767676633}
    for g, r in measured.items():
        assert d.ratios[g] == pytest.approx(r, rel=1e-9), g


# --------------------------------------------------------------------------------------------
# three shifts by hand
#
# Common numbers (default parameters, efficiencies 1):
#   J_in  = 0.15 + 0.10 + 0.06 + 0.05 + 0.03 = 0.39 kg m2
#   m_out = 2150 + (4 x 1.0 + 0.02 x 3.5^2) / 0.36^2 = 2150 + 4.245 / 0.1296 = 2182.755 kg
#   k     = fd / r_wheel = 3.5 / 0.36 = 9.7222 1/m
#   ratios 2nd 2.13966, 3rd 1.47541, 4th 1.15562
#   m_g   = m_out + J_in (r_g k)^2: m_2 = 2351.52, m_3 = 2263.00, m_4 = 2231.98 kg
#   c     = J_in r_c k / m_out = 0.39 x 1.47541 x 9.7222 / 2182.755 = 2.5629e-3 m/s per rad/s
#           (r_c = r_3 in all three: the oncoming 3rd, the off-going 3rd, the oncoming 3rd)
# Per case: road R = T_in k r_from - a0 m_from; a1 = (T_in k r_to - R) / m_to;
# a_n = (T_in k r_c - R) / m_out; |dw| = min over T_i in {0, 1 s} of
# (|r_to - r_from| w_out + sigma r_to k a_n T_i) / (1 + r_to k c); A = c |dw|;
# e_s = s (a0 - a_n), e_e = s (a1 - a_n); then the tent's area equation, a quadratic in J.


def _bound(lossless, kind, a, b, torque, w_out, a0):
    case = ShiftCase(kind, a, b, 0.5, "medium")
    op = bounds.OperatingPoint(input_torque=torque, acceleration=a0, output_speed=w_out)
    return bounds.jerk_bound(case, lossless, op, 1.0)


def test_hand_power_on_upshift_2_3(lossless):
    # T_in = 100 N m, w_out = 150 rad/s, a0 = 0.8 m/s2:
    # R = 972.22 x 2.13966 - 0.8 x 2351.52 = 199.01 N; a1 = (1434.43 - 199.01) / 2263.00 = 0.5459;
    # a_n = 1235.42 / 2182.755 = 0.5660; |dw| = min(99.638 / 1.036764, (99.638 - 14.3443 x 0.5660)
    # / 1.036764) = min(96.105, 88.274) = 88.274 rad/s; A = 0.22624 m/s; s = +1: e_s = 0.23401,
    # e_e = -0.02007. Tent (e_e < 0): (J + e_s + e_e)^2 / 2 - e_s^2 = 2 J A
    # -> 0.5 J^2 - 0.23860 J - 0.031885 = 0 -> J = 0.58589 m/s3.
    assert _bound(lossless, ShiftKind.POWER_ON_UP, 2, 3, 100.0, 150.0, 0.8) == pytest.approx(0.58589, rel=1e-3)


def test_hand_kickdown_3_2(lossless):
    # T_in = 150 N m, w_out = 150 rad/s, a0 = 0.9 m/s2, the off-going 3rd controls:
    # R = 1458.33 x 1.47541 - 0.9 x 2263.00 = 114.94 N; a1 = (3120.35 - 114.94) / 2351.52 = 1.27807;
    # a_n = (2151.64 - 114.94) / 2182.755 = 0.93309; |dw| = min(99.638 / 1.053315,
    # (99.638 + 20.8022 x 0.93309) / 1.053315) = 94.595 rad/s; A = 0.24244 m/s; s = -1:
    # e_s = 0.03309, e_e = -0.34498. Tent: (J - 0.31189)^2 / 2 - e_s^2 = 2 J A
    # -> 0.5 J^2 - 0.79677 J + 0.047543 = 0 -> J = 1.53146 m/s3.
    assert _bound(lossless, ShiftKind.POWER_ON_DOWN, 3, 2, 150.0, 150.0, 0.9) == pytest.approx(1.53146, rel=1e-3)


def test_hand_coast_downshift_4_3(lossless):
    # T_in = -40 N m, w_out = 200 rad/s, a0 = -0.8 m/s2, the oncoming 3rd controls:
    # R = -388.89 x 1.15562 + 0.8 x 2231.98 = 1336.18 N; a1 = (-573.79 - 1336.18) / 2263.00 = -0.84399;
    # a_n = -1909.97 / 2182.755 = -0.87502; |dw| = min(63.959 / 1.036764,
    # (63.959 - 14.3443 x 0.87502) / 1.036764) = 49.585 rad/s; A = 0.12708 m/s; s = -1:
    # e_s = -0.07502, e_e = -0.03103. Both below the level: the tent's area is p^2 / J with
    # p = (J + e_s + e_e) / 2: (J - 0.10605)^2 = 4 J A -> J^2 - 0.72042 J + 0.011246 = 0
    # -> J = 0.70446 m/s3 for the element pulling the input up alone.
    alone = bounds.Pulse(area=0.12708, start=-0.07502, end=-0.03103)
    assert bounds.min_jerk(alone, 1.0, 0.0) == pytest.approx(0.70446, rel=1e-3)
    # But the MG may give the inertia torque (bounds item 2, shift.inertiaCoastDownshiftAssist):
    # A = 0, and what remains is the slope that joins the levels within 1 s, |e_e - e_s| / D =
    # 0.04399 m/s3.
    assert _bound(lossless, ShiftKind.COAST_DOWN, 4, 3, -40.0, 200.0, -0.8) == pytest.approx(0.04399, rel=1e-3)


def test_duration_bound_inverts_the_jerk_bound(lossless):
    """The shortest shift within the jerk bound of 1.0 s is 1.0 s (the same inequality)."""
    case = ShiftCase(ShiftKind.POWER_ON_UP, 2, 3, 0.5, "medium")
    op = bounds.OperatingPoint(input_torque=100.0, acceleration=0.8, output_speed=150.0)
    j = bounds.jerk_bound(case, lossless, op, 1.0)
    # duration_bound takes the output's speed change over 2 s (a smaller |dw|, item 5), so it
    # may only be shorter than 1.0 s, and by the few per cent that change is worth
    assert 0.9 < bounds.duration_bound(case, lossless, op, j) <= 1.0 + 1e-9


# --------------------------------------------------------------------------------------------
# a bound is a lower bound: measured shifts never beat it

CHECKED = [
    # closest to their bound on the 2026-12-20 map (peak jerk 3.2-3.4 x the bound)
    ShiftCase(ShiftKind.POWER_ON_DOWN, 4, 2, 0.75, "high"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 5, 3, 1.0, "high"),
    # the largest bounds (4.2-4.3 m/s3 within 1.0 s)
    ShiftCase(ShiftKind.COAST_DOWN, 2, 1, 1.0, "high"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 2, 1, 1.0, "high"),
    # one of each other type, and the slowest shift of the map
    ShiftCase(ShiftKind.POWER_ON_UP, 1, 2, 0.5, "medium"),
    ShiftCase(ShiftKind.COAST_UP, 2, 3, 0.25, "low"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 6, 4, 0.0, "high"),
]


@pytest.fixture(scope="module")
def measured(info):
    from shiftcal.rig import HybridRig
    from shiftcal.shiftmap import load_parameters

    params = load_parameters(VEHICLE)
    rig = HybridRig(FMU, params, name="bounds")
    try:
        results = [rig.shift(c) for c in CHECKED]
    finally:
        rig.close()
    return bounds.Driveline.from_parameters(bounds.parameters_of(info, params)), results


@pytest.mark.parametrize("i", range(len(CHECKED)), ids=[c.key for c in CHECKED])
def test_no_measured_shift_beats_its_bound(measured, i):
    driveline, results = measured
    case, m = CHECKED[i], results[i]
    assert m["completed"], case.key
    duration, jerk = duration_of(m), float(m["lastShiftPeakJerk"])
    bound = bounds.jerk_bound(case, driveline, bounds.operating_point(m), duration)
    assert 0.0 < bound <= jerk, f"{case.key}: measured {jerk:.2f} m/s3 in {duration:.3f} s, bound {bound:.2f}"
    if case.part_load:
        shortest = bounds.duration_bound(case, driveline, bounds.operating_point(m), jerk)
        assert shortest <= duration, f"{case.key}: took {duration:.3f} s at {jerk:.2f} m/s3, bound {shortest:.3f} s"


def test_the_whole_map_respects_its_bounds():
    """Every shift of the last `cargo xtask shiftmap` run (out/shiftmap/shiftmap.csv)."""
    path = ROOT / "out" / "shiftmap" / "shiftmap.csv"
    if not path.is_file():
        pytest.skip(f"{path} not written (cargo xtask shiftmap --host)")
    rows = list(csv.DictReader(path.open()))
    if "jerkBoundMeasured" not in rows[0]:
        pytest.skip(f"{path} was written before the derived limits")
    beaten = [r for r in rows if r["completed"] == "1"
              and float(r["lastShiftPeakJerk"]) < float(r["jerkBoundMeasured"])]
    assert not beaten, [(r["shiftType"], r["fromGear"], r["toGear"], r["load"], r["speedLevel"]) for r in beaten]
    for r in rows:
        assert math.isfinite(float(r["jerkBound"])) and float(r["jerkBound"]) > 0.0
