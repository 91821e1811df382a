"""Fill adaptation of the built-in shift control, on the Gearbox rig (engine 0.35 kg m2 at a
constant 60 N m, 25 kg m2 on the output against 15 N m): five power-on 2 -> 3 upshifts, each
followed by the 3 -> 2 kickdown, 2.5 s apart so that every fill starts from drained elements.

A fill pulse that is wrong for the unit (`shift.fillPulseTime` 0.030 s underfills C3: its piston
has not landed when the fill-hold time runs out; 0.036 s overfills it: the piston lands on the
pulse's pressure, a capacity spike) is learned from shift to shift: each shift that fills its
oncoming element from drained moves that element's correction (`C3.fillAdaptation`) by
`shift.fillAdaptationGain` times the landing delay's error from `shift.fillLandingDelay`.

Bounds:
* after the first underfilled shift the correction is exactly gain x (fillHoldTime -
  fillLandingDelay) = 0.03 x (0.08 - 0.04) s = 1.2 ms (a piston not landed by the end of the
  hold counts as landing then), within 1e-9 s;
* the corrections move the right way and the fifth upshift's peak output-torque rate falls to
  at most 0.3 of the first's (measured: underfill 9467 -> 1389 N m/s, overfill 12115 -> 1395;
  the default pulse's first upshift here 3863) - an adaptation that did not converge, or moved
  the wrong way, stays at or above the first;
* with the gain at 0 nothing is learned.

Oil left in a released element: a 2 -> 3 one second after the 3 -> 2 (engine at 100 N m from
2000 rpm, adaptation off) finds C3 at 0.75 bar, its lines still part full. Its pulse is shorter
by the time the drained fill took to put that oil in (from the fill curve the first 2 -> 3
recorded). Bound: that second upshift's peak output-torque rate is at most 1.5 x the first's,
from drained (measured 2373 against 3708 N m/s; with the whole pulse it overfilled and gripped
on the pulse's pressure: 81759 N m/s, 22 x).
"""

from __future__ import annotations

import math

import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, start_drivetrain,
)

PAIRS = 5
SPACING = 2.5  # s between shifts: the released element drains (below 0.1 bar) in between
T0 = 0.3  # s, first shift
H = 0.001


def shift_pairs(make, values: dict, pairs: int = PAIRS, spacing: float = SPACING,
                te: float = 60.0, rpm: float = 1300.0) -> list[dict]:
    """Figures of each shift: its peak output-torque rate, fill time and C3's correction after."""
    dt = start_drivetrain(make, 2, rpm * math.pi / 30, Je=0.35, Te=te, Jv=25.0,
                          road=(15.0, 0, 0), values=values, name="fill-adaptation")
    schedule = {}
    for i in range(2 * pairs):
        schedule[round((T0 + i * spacing) / H)] = {"gearDemand": 3 if i % 2 == 0 else 2}
    dt.run(T0 + 2 * pairs * spacing, schedule)
    r = dt.result()
    shifts = []
    for i in range(2 * pairs):
        k = round((T0 + (i + 1) * spacing) / H) - 1
        shifts.append({
            "up": i % 2 == 0,
            "jerk": float(r["lastShiftPeakJerk"][k]),
            "fill": float(r["lastShiftFillTime"][k]),
            "locks": int(r["lastShiftOncomingLocks"][k]),
            "C3": float(r["C3.fillAdaptation"][k]),
            "B1": float(r["B1.fillAdaptation"][k]),
        })
    return shifts


@pytest.mark.parametrize("pulse,sign", [(0.030, 1.0), (0.036, -1.0)], ids=["underfill", "overfill"])
def test_a_wrong_fill_pulse_is_learned_from_shift_to_shift(make_gearbox, pulse, sign):
    shifts = shift_pairs(make_gearbox, {"shift.fillPulseTime": pulse})
    ups = [s for s in shifts if s["up"]]
    print(f"fill pulse {pulse} s: " + "; ".join(
        f"jerk {s['jerk']:.0f} N m/s, fill {s['fill']:.3f} s, C3 {s['C3'] * 1e3:+.2f} ms" for s in ups))
    assert all(s["locks"] == 1 for s in shifts)
    if sign > 0:
        assert ups[0]["C3"] == pytest.approx(0.03 * (0.08 - 0.04), abs=1e-9)
    assert sign * ups[0]["C3"] > 0.0
    assert sign * ups[-1]["C3"] > sign * ups[0]["C3"]
    # The kickdowns fill B1 and learn it the same way.
    assert sign * shifts[-1]["B1"] > 0.0
    assert ups[-1]["jerk"] <= 0.3 * ups[0]["jerk"], [s["jerk"] for s in ups]


def test_no_adaptation_with_the_gain_at_zero(make_gearbox):
    shifts = shift_pairs(make_gearbox, {"shift.fillPulseTime": 0.030, "shift.fillAdaptationGain": 0.0})
    assert all(s["C3"] == 0.0 and s["B1"] == 0.0 for s in shifts)
    ups = [s for s in shifts if s["up"]]
    # Unlearned, every upshift runs the whole fill-hold time (0.03 + 0.08 s).
    assert all(s["fill"] >= 0.109 for s in ups), [s["fill"] for s in ups]


def test_oil_left_in_a_released_element_shortens_its_next_pulse(make_gearbox):
    shifts = shift_pairs(make_gearbox, {"shift.fillAdaptationGain": 0.0}, pairs=2, spacing=1.0,
                         te=100.0, rpm=2000.0)
    first, second = shifts[0], shifts[2]
    print(f"2->3 from drained: {first['jerk']:.0f} N m/s; 1 s after the 3->2: {second['jerk']:.0f} N m/s")
    assert first["up"] and second["up"]
    assert all(s["locks"] == 1 for s in shifts)
    assert second["jerk"] <= 1.5 * first["jerk"]
