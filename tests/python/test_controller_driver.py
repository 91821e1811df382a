"""The driver of the HybridController (doc.html, driver.rs), which every mode test relies on
through driver.wheelTorqueDemand: wheel force = m a* + m g Cr + 1/2 rho CdA v*^2 (feed-forward
from the target v* and its rate a*, the road load only while the target is above
driver.standstillSpeed) + Kp (v* - v) + Ki integral(v* - v) (anti-windup: |Ki integral| <= 3 kN),
times the wheel radius; zero (and the integral reset) with target and vehicle both at
standstill. a* is the target's change over the communication step (0 in the first step).

A Python replica of that formula runs beside the FMU over a scripted trace (standstill, ramp
with a lagging vehicle, a stuck vehicle winding the integral up to its limit, braking, stop),
1e-9 relative to the largest demand of the trace.
"""

from __future__ import annotations

import math

import pytest

from test_controller_support import (  # noqa: F401 (fixtures)
    GRAVITY,
    controller_fmu,
    controller_md,
    controller_unzipdir,
    make_controller,
)

INTEGRAL_FORCE_LIMIT = 3000.0


def trace(h: float):
    """(targetSpeed, vehicleSpeed) per step."""
    out = []
    t = 0.0
    while t < 16.0 - 1e-9:
        if t < 1.0:
            tgt, v = 0.0, 0.0  # standstill
        elif t < 6.0:
            tgt = 1.2 * (t - 1.0)  # ramp, the vehicle lagging
            v = max(tgt - 0.4 - 0.2 * math.sin(3 * t), 0.0)
        elif t < 10.0:
            tgt, v = 6.0, 1.0  # stuck vehicle: the integral winds up to its limit
        elif t < 15.0:
            tgt = max(6.0 - 1.5 * (t - 10.0), 0.0)  # braking to a stop, the vehicle ahead
            v = tgt + 0.3 if tgt > 0 else max(0.3 - 0.5 * (t - 14.0), 0.0)
        else:
            tgt, v = 0.0, 0.0
        out.append((tgt, v))
        t += h
    return out


@pytest.mark.parametrize("h, values", [(0.01, {}), (0.02, {}), (0.01, {"driver.integralGain": 2000.0,
                                                                         "driver.proportionalGain": 1500.0,
                                                                         "driver.massEstimate": 1800.0})],
                         ids=["10ms", "20ms", "other-gains"])
def test_wheel_torque_demand_formula(make_controller, h, values):
    ctl = make_controller("driver", values, h=h)
    p = ctl.p
    m, r, ss = p["driver.massEstimate"], p["driver.wheelRadius"], p["driver.standstillSpeed"]
    kp, ki = p["driver.proportionalGain"], p["driver.integralGain"]
    integral, prev = 0.0, None
    rows = []
    for tgt, v in trace(h):
        out = ctl.step(targetSpeed=tgt, vehicleSpeed=v)
        a = 0.0 if prev is None else (tgt - prev) / h
        prev = tgt
        e = tgt - v
        if tgt < ss and v < ss:
            integral, expected = 0.0, 0.0
        else:
            road = (m * GRAVITY * p["driver.rollingResistance"] + 0.5 * p["driver.airDensity"] * p["driver.dragArea"] * tgt * tgt) if tgt > ss else 0.0
            limit = INTEGRAL_FORCE_LIMIT / ki
            integral = min(max(integral + e * h, -limit), limit)
            expected = (m * a + road + kp * e + ki * integral) * r
        rows.append((ctl.t, tgt, v, out["driver.wheelTorqueDemand"], expected, out["driver.speedError"], e, integral))
    scale = max(abs(x[4]) for x in rows)
    worst = max(rows, key=lambda x: abs(x[3] - x[4]))
    assert abs(worst[3] - worst[4]) <= 1e-9 * scale, (
        f"h {h}, {values}: at t = {worst[0]:.2f} s (target {worst[1]:.3f}, vehicle {worst[2]:.3f} m/s) "
        f"driver.wheelTorqueDemand {worst[3]!r}, formula {worst[4]!r} N·m (1e-9 of {scale:.0f})"
    )
    bad = [x for x in rows if x[5] != x[6]]
    assert not bad, f"driver.speedError != target - vehicle speed at t = {bad[0][0]:.2f}: {bad[0][5]} vs {bad[0][6]}"
    # the trace reaches the anti-windup limit (else the clamp is not tested)
    assert max(abs(x[7]) for x in rows) * ki == pytest.approx(INTEGRAL_FORCE_LIMIT, rel=1e-12), "scenario: no wind-up"
