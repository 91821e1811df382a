"""HybridVehicle: engine warm-up and cold friction (issue 12, item 2), the one-way clutch on the
engine side (item 5), the inverter losses (item 3) and the open-clutch drag law (item 6), each
against a closed form, through the FMU.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import format_log
from test_hybrid_support import (  # noqa: F401 (fixtures)
    HybridLoop,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    input_pgs_ratio,
    make_hybrid,
    parameter_values,
)

H = 0.1
#: One-way clutch capacity (the default since issue 12: fitted); the tests that need it set it
#: explicitly.
OWC = 1000.0


def test_engine_cools_to_ambient_with_the_closed_form_time_constant(make_hybrid, hybrid_md):
    """Engine off, vehicle at rest, thermostat closed (start at 340 K < 361.15 K): no heat in,
    so T(t) = T_amb + (T0 - T_amb) exp(-t k_a / C); after 600 s with the defaults
    (C = 40 kJ/K, k_a = 15 W/K, T_amb = 296.15 K): 296.15 + 43.85 exp(-0.225) = 331.165 K."""
    values = {"engine.initialCoolantTemperature": 340.0, "iceOn": False, "k0SolenoidCurrent": 0.0,
              "brakeTorqueRequest": 500.0}
    p = parameter_values(hybrid_md, values)
    inst = make_hybrid("cool-down", values=values)
    loop = HybridLoop(inst)
    loop.run(600.0, 1.0)
    t_amb, c, k = p["ambient.temperature"], p["engine.thermalCapacity"], p["engine.ambientConductance"]
    expected = t_amb + (340.0 - t_amb) * math.exp(-600.0 * k / c)
    assert abs(expected - 331.165) < 1e-3
    got = loop.last["engine.coolantTemperature"]
    assert abs(got - expected) < 1e-6, f"{got} K after 600 s, closed form {expected} K"


def test_cold_engine_has_the_friction_of_its_oil_viscosity(make_hybrid, hybrid_md):
    """At 23 °C the friction factor is (nu(296.15 K)/nu(363.15 K))^0.3 with the Vogel
    constants of the oil: exp(1195 (1/156.15 - 1/223.15))^0.3 = 1.9924; warm it is 1."""
    inst = make_hybrid("cold", values={"engine.initialCoolantTemperature": 296.15})
    loop = HybridLoop(inst)
    p = parameter_values(hybrid_md)
    b, c, n = p["engine.oil.vogelB"], p["engine.oil.vogelC"], p["engine.frictionViscosityExponent"]
    expected = math.exp(b * (1 / (296.15 - c) - 1 / (363.15 - c))) ** n
    assert abs(expected - 1.9924) < 1e-3
    assert abs(loop.last["engine.frictionFactor"] - expected) < 1e-9
    warm = HybridLoop(make_hybrid("warm"))
    assert warm.last["engine.frictionFactor"] == 1.0


def electric_launch(make_hybrid, name: str, values: dict) -> dict:
    """K0 open, engine off, first gear, MG 100 N·m for 4 s from rest."""
    base = {"iceOn": False, "k0SolenoidCurrent": 0.0, "gearDemand": 1, "mgTorqueRequest": 100.0,
            "brakeTorqueRequest": 0.0}
    inst = make_hybrid(name, values={**base, **values})
    loop = HybridLoop(inst)
    loop.run(4.0, H)
    r = loop.result()
    r["log"] = format_log(inst.log)
    return r


def test_one_way_clutch_holds_the_engine_side_in_an_electric_launch(make_hybrid, hybrid_md):
    """Without the one-way clutch the ring's reaction turns the engine backwards (the MG can
    then only push against the engine side's inertia and friction); with it the ring stands
    still and the input planetary set is a fixed reduction: the MG turns (1 + z) times as
    fast as the carrier (Willis equation with the ring at rest), and the vehicle launches
    more than twice as fast."""
    p = parameter_values(hybrid_md)
    z = input_pgs_ratio(p)
    free = electric_launch(make_hybrid, "no-owc", {"ice.oneWayClutch.torqueCapacity": 0.0})
    held = electric_launch(make_hybrid, "owc", {"ice.oneWayClutch.torqueCapacity": OWC})
    assert free["iceSpeed"].min() < -50.0, f"expected the engine to turn backwards: {free['iceSpeed'].min()}"
    assert held["iceSpeed"].min() > -1e-3, f"engine turned backwards to {held['iceSpeed'].min()} rad/s"
    w_mg, w_c = held["mgSpeed"][-1], held["gearboxInputSpeed"][-1]
    assert w_c > 10.0, held["log"]
    assert abs(w_mg / w_c - (1 + z)) < 1e-6 * (1 + z), f"{w_mg / w_c} vs 1 + z = {1 + z}"
    # Defaults: 6.28 m/s after 4 s held, 2.44 m/s free (the free ring's reaction is only the
    # engine side's inertia and friction).
    assert held["vehicleSpeed"][-1] > 2.0 * free["vehicleSpeed"][-1], (
        f"{held['vehicleSpeed'][-1]} vs {free['vehicleSpeed'][-1]} m/s")
    for r in (free, held):
        fuel = r["energy.fuel"][-1] + abs(r["energy.battery"][-1])
        # The implicit DMF spring step dissipates a little numerically (1e-3: as test_hybrid_energy).
        assert abs(r["energy.balanceError"][-1]) < 1e-3 * fuel


def test_inverter_losses_at_a_map_point(make_hybrid, hybrid_md):
    """Transmission lock, K0 open, engine held by the one-way clutch: the MG turns against
    nothing but inertia, so after a few steps the torque is constant; the electric power
    minus the shaft power is the loss model at that point:
    (k_cu + k_c) T^2 + k_sw |T| + k_fe w^2 + k_fr |w| (the inverter share in
    energy.inverterLoss grows at k_sw |T| + k_c T^2)."""
    # The carrier held and the ring held: the sun is locked too. Use neutral instead: the
    # carrier turns freely with the gearbox input side; the MG accelerates the free inertias.
    values = {"iceOn": False, "k0SolenoidCurrent": 0.0, "neutral": True, "mgTorqueRequest": 20.0,
              "ice.oneWayClutch.torqueCapacity": OWC}
    p = parameter_values(hybrid_md, values)
    inst = make_hybrid("inverter", values=values)
    loop = HybridLoop(inst)
    loop.run(0.5, 0.01)
    r = loop.result()
    t, w = r["mgTorque"][-1], r["mgSpeed"][-1]
    assert t == 20.0 and w > 1.0, format_log(inst.log)
    e0 = r["energy.inverterLoss"][-2]
    e1 = r["energy.inverterLoss"][-1]
    k_sw, k_c = p["mg.inverter.linearLossCoefficient"], p["mg.inverter.quadraticLossCoefficient"]
    assert abs((e1 - e0) / 0.01 - (k_sw * 20.0 + k_c * 400.0)) < 1e-9 * (1 + e1)
    # Electric power at the end of the step is at the step's mean speed: compare with the
    # loss model at the mean of the last internal step's speeds (within the speed change).
    loss = (p["mg.copperLossCoefficient"] + k_c) * t * t + k_sw * abs(t) \
        + p["mg.ironLossCoefficient"] * w * w + p["mg.frictionLossCoefficient"] * abs(w)
    mech = t * w
    got = r["mgElectricPower"][-1] - mech
    dw = (r["mgSpeed"][-1] - r["mgSpeed"][-2]) / 10  # change over one 1 ms internal step
    slack = abs(t * dw) + 2 * p["mg.ironLossCoefficient"] * abs(w * dw) + p["mg.frictionLossCoefficient"] * abs(dw)
    assert abs(got - loss) <= slack + 1e-9, f"loss {got} W, model {loss} W (slack {slack})"


def test_drag_energy_is_part_of_the_gear_loss(make_hybrid):
    """energy.clutchDrag (the open wet clutches' drag) is a part of energy.gearLoss; with the
    drag law linear (criticalSlipSpeed above any slip) it is the linear drag's work."""
    values = {"iceOn": False, "k0SolenoidCurrent": 0.0, "gearDemand": 1, "mgTorqueRequest": 100.0,
              "ice.oneWayClutch.torqueCapacity": OWC}
    r = HybridLoop(make_hybrid("drag", values=values))
    r.run(3.0, H)
    last = r.last
    assert 0.0 < last["energy.clutchDrag"] <= last["energy.gearLoss"] + 1e-9
    lin = HybridLoop(make_hybrid("drag-linear", values={**values, "drag.criticalSlipSpeed": 1e6}))
    lin.run(3.0, H)
    assert lin.last["energy.clutchDrag"] >= last["energy.clutchDrag"] - 1e-9
    assert np.isfinite(lin.last["energy.clutchDrag"])


@pytest.mark.parametrize("mu, a_closed, window", [(0.3, 1.13199, (0.5, 1.5)), (None, 4.10835, (0.2, 0.5))],
                         ids=["mu0.3", "default-mu0.9"])
def test_traction_limited_electric_launch_by_hand(make_hybrid, hybrid_md, mu, a_closed, window):
    """Slipping tyres (tyre.rigid = false, the default) on a low-friction road (mu = 0.3) and on
    the default dry road (road.frictionCoefficient = 0.9): an electric launch
    in first gear with the MG at its 240 N·m (K0 open, engine side held by the one-way clutch)
    asks for about 24 kN at the driven wheels, far above the grip, so the driven wheels spin and
    the tyres transmit their sliding force mu_s F_z with the rear-axle load transfer:

        m_v a = mu_s m (g s + a h/L) - m g C_r  ->  a = g (mu_s s - C_r) / (m_v/m - mu_s h/L),

    m_v the vehicle body's mass (the vehicle plus the undriven wheels at the wheel radius,
    2 J_w / r^2), mu_s = 0.83 mu. Defaults: mu_s = 0.249, s = 0.48, h = 0.68 m, L = 2.9 m,
    C_r = 0.01, m_v/m = 1 + 2/(0.36^2 2150) = 1.007177: a = 9.80665 (0.249 0.48 - 0.01) /
    (1.007177 - 0.249 0.68/2.9) = 1.07403/0.94879 = 1.13199 m/s^2. At mu = 0.9 (mu_s = 0.747,
    still far below the 24 kN asked): a = 9.80665 (0.747 0.48 - 0.01)/(1.007177 - 0.747
    0.68/2.9) = 3.41820/0.83202 = 4.10835 m/s^2 (0.42 g), against the 6.3 m/s^2 the rigid
    tyres gave; there the wheels spin only until the MG reaches its power limit (42 kW at the
    spinning wheels' speed falls below the grip at about 4.8 m/s), so the mean acceleration is
    taken over 0.2-0.5 s (0.5-1.5 s at mu = 0.3). The aerodynamic drag c v^2 (up to 0.25 % of the force at mu = 0.9 by 1.5 s) is
    added to the closed form at the measured speed; tolerance 0.1 % of the mean acceleration."""
    values = {"iceOn": False, "ice.oneWayClutch.torqueCapacity": OWC,
              "k0SolenoidCurrent": 0.0, "gearDemand": 1, "mgTorqueRequest": 240.0, "brakeTorqueRequest": 0.0}
    if mu is not None:
        values["road.frictionCoefficient"] = mu
    p = parameter_values(hybrid_md, values)
    inst = make_hybrid("traction", values=values)
    loop = HybridLoop(inst)
    loop.run(1.5, 0.01)
    r = loop.result()
    g = 9.80665
    m, rw = p["vehicle.mass"], p["vehicle.wheelRadius"]
    undriven = (p["vehicle.wheelCount"] - p["vehicle.drivenWheelCount"]) * p["vehicle.wheelInertia"]
    mv = m + undriven / rw**2
    mu_s = p["road.frictionCoefficient"] * p["tyre.slidingFrictionRatio"]
    s, hl, cr = p["vehicle.drivenAxleLoadShare"], p["vehicle.cgHeight"] / p["vehicle.wheelbase"], p["vehicle.rollingResistance"]
    assert not p["tyre.rigid"]
    a = g * (mu_s * s - cr) / (mv / m - mu_s * hl)
    assert abs(a - a_closed) < 1e-4, a
    sel = (r["time"] > window[0]) & (r["time"] <= window[1] + 1e-9)
    v = r["vehicleSpeed"]
    assert (r["tyreSlip"][sel] > 0.5).all(), f"the driven wheels should spin: slip {r['tyreSlip'][sel].min():.3f}"
    k0, k1 = int(np.argmax(sel)), int(np.nonzero(sel)[0][-1])
    got = (v[k1] - v[k0]) / (r["time"][k1] - r["time"][k0])
    # Aerodynamic drag at the mean of v^2 over the window (trapezoid over the 10 ms points).
    c_aero = 0.5 * p["vehicle.airDensity"] * p["vehicle.dragArea"]
    tt, vv = r["time"][k0:k1 + 1], v[k0:k1 + 1]
    v2 = np.sum(0.5 * (vv[1:] ** 2 + vv[:-1] ** 2) * np.diff(tt)) / (tt[-1] - tt[0])
    a_aero = a - c_aero * v2 / m / (mv / m - mu_s * hl)
    assert abs(got - a_aero) < 1e-3 * a_aero, (
        f"mean acceleration {got:.5f} m/s^2, closed form {a_aero:.5f} m/s^2 ({a:.5f} without aerodynamic drag)")
    fz = m * (g * s + a_aero * hl)
    assert abs(r["tyreForce"][k1] - mu_s * fz) < 2e-3 * mu_s * fz, (r["tyreForce"][k1], mu_s * fz)
    # Rigid tyres (the former model) launch far faster: at mu = 0.3 more than twice as fast by
    # 1.5 s; at mu = 0.9 (12.5 m/s^2 until the MG's power limit) 1.5 times as fast by 0.5 s.
    rigid = HybridLoop(make_hybrid("traction-rigid", values={**values, "tyre.rigid": True}))
    rigid.run(window[1], 0.01)
    assert rigid.last["vehicleSpeed"] > (2.0 if mu is not None else 1.5) * v[k1], (rigid.last["vehicleSpeed"], v[k1])
    fuel_battery = abs(r["energy.battery"][-1])
    assert abs(r["energy.balanceError"][-1]) < 1e-3 * fuel_battery
    assert r["energy.tyreLoss"][-1] > 0.0
