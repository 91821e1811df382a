"""Coast-down of the vehicle against the closed form of spec section 6.

From 100 km/h in neutral (neutral = true: all five shift elements open; K0 open, ICE off, no
brake, flat road) the vehicle obeys m_eff dv/dt = -(F0 + c v^2) with F0 = m g Cr and
c = 1/2 rho CdA. The rolling resistance is a Coulomb friction element on the wheel body, so F0
is constant down to rest and the vehicle then sticks: stop time
(m_eff / sqrt(F0 c)) atan(v0 sqrt(c/F0)) and distance (m_eff / (2c)) ln(1 + c v0^2 / F0) hold
exactly.

Lossless driveline (test_hybrid_support.LOSSLESS_NEUTRAL): the drag coefficients of the five
open shift elements are 0 (their drag would turn the gearbox input, and through it the engine
side, and absorb energy), and finalDrive.efficiency, gearbox.pgs1.meshEfficiency and
gearbox.ravigneaux.meshEfficiency are 1 (the final drive and the Ravigneaux still carry the
inertia torques of the output-side members).

Effective mass (test_hybrid_support.neutral_effective_mass), default vehicle:
m_eff = mass + (4 wheelInertia + (finalDrive.inertia + J_rav) finalDrive.ratio^2) / r^2 with
J_rav the inertia the free Ravigneaux members (carrier, small and large sun) add at its ring in
neutral (Schur complement of their inertia matrix, 0.01955 kg m2):
2150 + 30.864 (wheels) + 1.890 (final drive, output shaft) + 1.848 (Ravigneaux) = 2184.60 kg.
The gearbox input side (input planetary set, PGS1, engine, MG) stands still and is not included.

v0 is the vehicle speed the FMU reports at t = 0 (vehicle.speedStart = 100 km/h; that the two
agree is checked in test_hybrid_modes.test_moving_start_at_speed_start).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import format_log
from test_hybrid_support import (  # noqa: F401 (fixtures)
    LOSSLESS_NEUTRAL,
    HybridLoop,
    coast_down_closed_form,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    input_pgs_ratio,
    neutral_effective_mass,
    new_hybrid,
    parameter_values,
    road_load_constants,
)

V0 = 100 / 3.6
H = 0.1  # communication step; the FMU integrates at maxInternalStep = 1 ms inside it
T_MAX = 400.0
NEUTRAL_COAST = {"neutral": True, "vehicle.speedStart": V0, "k0SolenoidCurrent": 0.0, "iceOn": False,
                 "brakeTorqueRequest": 0.0, "roadGrade": 0.0}


def coast(unzipdir, md, values: dict, name: str) -> dict:
    inst = new_hybrid(unzipdir, md, name, values=values)
    try:
        loop = HybridLoop(inst)
        stopped = loop.run_until(lambda lp: lp.last["vehicleSpeed"] <= 1e-9, H, T_MAX)
        r = loop.result()
        r["stopped"] = stopped
        r["log"] = list(inst.log)
        v, t, a = r["vehicleSpeed"], r["time"], r["vehicleAcceleration"]
        if stopped:
            # The vehicle came to rest inside the last communication step: from the point
            # before it, at the deceleration there (F0 + c v^2 with v < 0.1 m/s: constant to 1e-4).
            t_stop = t[-2] + v[-2] / -a[-2]
            assert t[-2] <= t_stop <= t[-1] + 1e-9, f"stop time {t_stop} outside the last step [{t[-2]}, {t[-1]}]"
        else:
            t_stop = math.nan
        r["t_stop"] = t_stop
        return r
    finally:
        inst.free()


@pytest.fixture(scope="module")
def lossless(hybrid_unzipdir, hybrid_md):
    values = dict(NEUTRAL_COAST, **LOSSLESS_NEUTRAL)
    r = coast(hybrid_unzipdir, hybrid_md, values, "coast-lossless")
    p = parameter_values(hybrid_md, values)
    m = neutral_effective_mass(p)
    f0, c = road_load_constants(p)
    v0 = r["vehicleSpeed"][0]
    t_ref, x_ref = coast_down_closed_form(m["total"], f0, c, v0)
    return dict(r=r, p=p, m=m, f0=f0, c=c, v0=v0, t_ref=t_ref, x_ref=x_ref)


@pytest.fixture(scope="module")
def default_losses(hybrid_unzipdir, hybrid_md):
    return coast(hybrid_unzipdir, hybrid_md, dict(NEUTRAL_COAST), "coast-default")


def test_print_coast_down_figures(lossless, default_losses, capsys):
    d = lossless
    r = d["r"]
    m = d["m"]
    lines = [
        f"coast-down from {d['v0'] * 3.6:.4f} km/h in neutral, lossless driveline:",
        f"  m_eff = {m['mass']:.1f} + {m['wheels']:.3f} (wheels) + {m['finalDrive']:.3f} (final drive) + "
        f"{m['ravigneaux']:.3f} (Ravigneaux) = {m['total']:.3f} kg; F0 = {d['f0']:.3f} N, c = {d['c']:.4f} N s2/m2",
        f"  stop time {r['t_stop']:.3f} s vs closed form {d['t_ref']:.3f} s ({(r['t_stop'] / d['t_ref'] - 1) * 100:+.4f} %)",
        f"  distance  {r['distance'][-1]:.3f} m vs closed form {d['x_ref']:.3f} m "
        f"({(r['distance'][-1] / d['x_ref'] - 1) * 100:+.4f} %)",
    ]
    dl = default_losses
    if dl["stopped"]:
        lines.append(f"  default losses (element drag, meshes, final drive 0.97): stop {dl['t_stop']:.2f} s, "
                     f"{dl['distance'][-1]:.1f} m")
    else:
        v = dl["vehicleSpeed"]
        k = int(np.argmax(v < 1e-3))
        lines.append(f"  default losses: below 1 mm/s at {dl['time'][k]:.1f} s, {dl['distance'][-1]:.1f} m "
                     f"(speed never exactly 0: {v[-1]:.3g} m/s at {dl['time'][-1]:.0f} s)")
    with capsys.disabled():
        print("\n" + "\n".join(lines))


def test_coast_down_stops(lossless):
    r = lossless["r"]
    assert r["stopped"], (
        f"the vehicle did not come to rest within {T_MAX} s (v = {r['vehicleSpeed'][-1]:.3g} m/s)"
    )
    assert not any(m.status > 1 for m in r["log"]), format_log(r["log"])
    # At rest it stays at rest (the rolling-resistance friction element sticks): no creeping
    # back or forth after the stop.
    assert r["vehicleSpeed"][-1] > -1e-9, f"the vehicle reversed: v = {r['vehicleSpeed'][-1]:.3g} m/s"


def test_coast_down_stop_time_matches_closed_form(lossless):
    d = lossless
    err = d["r"]["t_stop"] / d["t_ref"] - 1
    assert abs(err) < 0.01, (
        f"stop time {d['r']['t_stop']:.3f} s vs closed form {d['t_ref']:.3f} s ({err * 100:+.3f} %, "
        f"allowed 1 %) with m_eff {d['m']['total']:.3f} kg, F0 {d['f0']:.3f} N, c {d['c']:.4f}"
    )


def test_coast_down_distance_matches_closed_form(lossless):
    d = lossless
    x = d["r"]["distance"][-1]
    err = x / d["x_ref"] - 1
    assert abs(err) < 0.01, (
        f"distance {x:.3f} m vs closed form {d['x_ref']:.3f} m ({err * 100:+.3f} %, allowed 1 %) "
        f"with m_eff {d['m']['total']:.3f} kg"
    )


def test_effective_mass_from_stored_energy(lossless):
    """energy.stored (kinetic energy of all bodies) against 1/2 m_eff v^2 along the coast-down:
    a least-squares fit E = 1/2 m v^2 + E0 gives m = m_eff within 0.02 % (the inertias are exact
    parameters: this separates the wheels, the final drive and the Ravigneaux members, which the
    1 % of the closed-form checks cannot). E0 is the constant energy of the free Ravigneaux
    coordinate (its momentum is conserved, the start speeds need not make it zero): it must not
    change, i.e. the fit residual is below 1e-6 of the initial energy."""
    r = lossless["r"]
    m_eff = lossless["m"]["total"]
    v, e = r["vehicleSpeed"], r["energy.stored"]
    a = np.vstack([0.5 * v ** 2, np.ones_like(v)]).T
    (m_fit, e0), *_ = np.linalg.lstsq(a, e, rcond=None)
    resid = np.abs(a @ np.array([m_fit, e0]) - e).max()
    assert abs(m_fit / m_eff - 1) < 2e-4, (
        f"m from energy.stored {m_fit:.3f} kg vs documented m_eff {m_eff:.3f} kg "
        f"({(m_fit / m_eff - 1) * 100:+.4f} %, allowed 0.02 %); without the Ravigneaux members it "
        f"would be {m_eff - lossless['m']['ravigneaux']:.3f} kg"
    )
    assert resid < 1e-6 * e[0], f"E - (1/2 m v^2 + E0) up to {resid:.3g} J (E0 = {e0:.3g} J)"
    assert 0 <= e0 < 1e-3 * e[0]


def test_lossless_coast_down_balances_energy(lossless):
    """Nothing but the road takes energy: energy.road equals the drop of energy.stored
    (1e-6 of the initial kinetic energy) and no other loss accumulates."""
    r = lossless["r"]
    e_road = r["energy.road"][-1]
    drop = r["energy.stored"][0] - r["energy.stored"][-1]
    assert abs(e_road - drop) < 1e-6 * r["energy.stored"][0], (
        f"energy.road {e_road:.3f} J vs stored-energy drop {drop:.3f} J"
    )
    for k in ["energy.brake", "energy.clutchLoss", "energy.gearLoss", "energy.fuel", "energy.iceFriction"]:
        assert abs(r[k][-1]) < 1e-6 * r["energy.stored"][0], f"{k} = {r[k][-1]:.3g} J in a lossless neutral coast-down"


def test_default_losses_shorten_the_coast_down(lossless, default_losses):
    """With the default drag and efficiencies the vehicle stops sooner and shorter (the open
    elements drag the gearbox input along)."""
    dl = default_losses
    v = dl["vehicleSpeed"]
    k = int(np.argmax(v < 1e-3)) if (v < 1e-3).any() else len(v) - 1
    assert v[k] < 1e-3, f"default losses: still at {v[-1]:.3g} m/s after {T_MAX} s"
    assert dl["time"][k] < lossless["r"]["t_stop"], (
        f"default losses: below 1 mm/s at {dl['time'][k]:.1f} s, lossless stop {lossless['r']['t_stop']:.1f} s"
    )
    assert dl["distance"][-1] < lossless["r"]["distance"][-1]
    assert dl["energy.gearLoss"][-1] > 0


# --------------------------------------------------------------------------------------------
# Coast-down in gear with the open-clutch drag (the closed form of the documentation)

GEAR_ELEMENTS_ENGAGED = {1: ("C2", "B2"), 2: ("C2", "B1"), 3: ("C2", "C3"), 4: ("C1", "C2"),
                         5: ("C1", "C3"), 6: ("C1", "B1")}
#: In 6th from 6 m/s the fastest open-element slip (K0, the MG at (1 + z) times the gearbox
#: input) is 134 rad/s, below drag.criticalSlipSpeed = 150 rad/s: the drag law is linear.
DRAG_GEAR, DRAG_V0 = 6, 6.0
#: Meshes and final drive lossless, so that the open elements' drag is the only driveline loss;
#: K0 open, engine off (held at rest by its friction: the K0 drag on it stays below 1.5 N·m).
DRAG_COAST = {"gearDemand": DRAG_GEAR, "vehicle.speedStart": DRAG_V0, "k0SolenoidCurrent": 0.0,
              "iceOn": False, "brakeTorqueRequest": 0.0, "roadGrade": 0.0, "mgTorqueRequest": 0.0,
              "finalDrive.efficiency": 1.0, "gearbox.pgs1.meshEfficiency": 1.0,
              "gearbox.ravigneaux.meshEfficiency": 1.0, "inputPgs.meshEfficiency": 1.0}


def gear_member_speeds(p: dict, gear: int) -> dict:
    """Speeds of the gearbox members per unit output speed in a gear, from the report's path
    equations (PGS1 sun on the housing: w_C1 = z1/(1 + z1) w_in; Ravigneaux
    w_Ss = (1 - a) w_C + a w_R, w_Sl = (1 + b) w_C - b w_R) and the two engaged elements
    (C1: input = Ravigneaux carrier, C2: PGS1 carrier = small sun, C3: PGS1 carrier = large
    sun, B1: large sun held, B2: Ravigneaux carrier held; src/components/lepelletier.rs)."""
    z1 = p["gearbox.pgs1.ringTeeth"] / p["gearbox.pgs1.sunTeeth"]
    a = p["gearbox.ravigneaux.ringTeeth"] / p["gearbox.ravigneaux.smallSunTeeth"]
    b = p["gearbox.ravigneaux.ringTeeth"] / p["gearbox.ravigneaux.largeSunTeeth"]
    names = ["in", "c1", "cr", "ss", "sl", "out"]
    col = {n: i for i, n in enumerate(names)}
    rows, rhs = [], []

    def eq(terms: dict, value: float = 0.0) -> None:
        row = np.zeros(len(names))
        for n, c in terms.items():
            row[col[n]] = c
        rows.append(row)
        rhs.append(value)

    eq({"c1": 1.0, "in": -z1 / (1 + z1)})
    eq({"ss": 1.0, "cr": -(1 - a), "out": -a})
    eq({"sl": 1.0, "cr": -(1 + b), "out": b})
    slips = {"C1": {"in": 1.0, "cr": -1.0}, "C2": {"c1": 1.0, "ss": -1.0}, "C3": {"c1": 1.0, "sl": -1.0},
             "B1": {"sl": 1.0}, "B2": {"cr": 1.0}}
    for e in GEAR_ELEMENTS_ENGAGED[gear]:
        eq(slips[e])
    eq({"out": 1.0}, 1.0)
    w = np.linalg.solve(np.array(rows), np.array(rhs))
    speeds = {n: w[col[n]] for n in names}
    speeds["slip"] = {e: sum(c * speeds[n] for n, c in s.items()) for e, s in slips.items()
                      if e not in GEAR_ELEMENTS_ENGAGED[gear]}
    return speeds


def in_gear_drag_constants(p: dict, gear: int) -> dict:
    """Effective mass and linear drag constant of the vehicle coasting in `gear` with K0 open
    and the engine side (ring) at rest: every body's speed is v times a constant of the gear
    train, so m_eff = m + sum J_i (dw_i/dv)^2 and the open elements' linear drag (all slips
    below drag.criticalSlipSpeed, oil at the reference temperature and clearance) is a force
    k_d v, k_d = sum c_i (d slip_i / dv)^2, K0 slipping at the MG speed (1 + z) w_in."""
    assert p["drag.oilTemperature"] == p["drag.referenceTemperature"]
    assert p["drag.clearance"] == p["drag.referenceClearance"]
    r, i_fd = p["vehicle.wheelRadius"], p["finalDrive.ratio"]
    g = gear_member_speeds(p, gear)
    out = i_fd / r  # output shaft speed per vehicle speed
    z = input_pgs_ratio(p)
    w = {"carrier": g["in"] * out, "mg": (1 + z) * g["in"] * out, "c1": g["c1"] * out, "cr": g["cr"] * out,
         "ss": g["ss"] * out, "sl": g["sl"] * out, "out": out}
    jw = p["vehicle.wheelInertia"]
    wheels = p["vehicle.wheelCount"] * jw
    if not p["tyre.rigid"]:
        wheels += 0.01 * p["vehicle.drivenWheelCount"] * jw  # the contact patch body
    parts = {
        "mass": p["vehicle.mass"],
        "wheels": wheels / r ** 2,
        "finalDrive": p["finalDrive.inertia"] * w["out"] ** 2,
        "gearbox": (p["gearbox.pgs1CarrierInertia"] * w["c1"] ** 2 + p["gearbox.ravigneauxCarrierInertia"] * w["cr"] ** 2
                    + p["gearbox.smallSunInertia"] * w["ss"] ** 2 + p["gearbox.largeSunInertia"] * w["sl"] ** 2),
        "inputSide": p["inputPgs.carrierInertia"] * w["carrier"] ** 2 + p["mg.inertia"] * w["mg"] ** 2,
    }
    k_d = p["k0.dragCoefficient"] * w["mg"] ** 2
    slip_per_v = {"K0": w["mg"]}
    for e, s in g["slip"].items():
        k_d += p[f"gearbox.{e}.dragCoefficient"] * (s * out) ** 2
        slip_per_v[e] = s * out
    return dict(m_eff=sum(parts.values()), parts=parts, k_d=k_d, slip_per_v=slip_per_v)


def coast_with_drag_closed_form(m: float, f0: float, k: float, c: float, v0: float, t: np.ndarray):
    """m dv/dt = -(F0 + k v + c v^2) with 4 c F0 > k^2, D = sqrt(4 c F0 - k^2):
    v(t) = (D tan(atan((2 c v0 + k)/D) - D t/(2 m)) - k)/(2 c) until the stop time
    t_s = 2 m/D (atan((2 c v0 + k)/D) - atan(k/D)); zero after it (the rolling resistance holds)."""
    d = math.sqrt(4 * c * f0 - k * k)
    phi0 = math.atan((2 * c * v0 + k) / d)
    t_stop = 2 * m / d * (phi0 - math.atan(k / d))
    v = (d * np.tan(phi0 - d * np.minimum(t, t_stop) / (2 * m)) - k) / (2 * c)
    return np.maximum(v, 0.0), t_stop


def test_in_gear_coast_down_with_open_clutch_drag_matches_closed_form(hybrid_unzipdir, hybrid_md, capsys):
    """Coast-down in 6th from 6 m/s, K0 open, engine at rest, meshes lossless: the speed follows
    m_eff dv/dt = -(F0 + k_d v + c v^2) of the documentation, the drag of the open elements
    (K0, C2, C3, B2) included, within 0.02 % of v0 at every point and in the stop time
    (measured: 0.001 %).
    (The remaining differences: the 1 ms implicit steps and the tyres' slip, whose force is
    only the driveline's inertia and drag, about 1e-4 of the road load.) Without the drag
    term the closed form is more than a hundred times the tolerance off (7.6 % of v0)."""
    p = parameter_values(hybrid_md, DRAG_COAST)
    k = in_gear_drag_constants(p, DRAG_GEAR)
    assert max(abs(s) for s in k["slip_per_v"].values()) * DRAG_V0 < p["drag.criticalSlipSpeed"]
    f0, c = road_load_constants(p)
    r = coast(hybrid_unzipdir, hybrid_md, DRAG_COAST, "coast-in-gear-drag")
    assert r["stopped"], f"still at {r['vehicleSpeed'][-1]:.3g} m/s after {T_MAX} s"
    assert not any(m.status > 1 for m in r["log"]), format_log(r["log"])
    assert np.abs(r["iceSpeed"]).max() < 1e-9, "the engine side should stay at rest"
    assert (r["gear"] == DRAG_GEAR).all()
    t, v = r["time"], r["vehicleSpeed"]
    v0 = v[0]
    v_ref, t_ref = coast_with_drag_closed_form(k["m_eff"], f0, k["k_d"], c, v0, t)
    err = np.abs(v - v_ref).max()
    v_nodrag, t_nodrag = coast_with_drag_closed_form(k["m_eff"], f0, 0.0, c, v0, t)
    err_nodrag = np.abs(v - v_nodrag).max()
    # The effective mass by hand against the kinetic energy (energy.stored, springs ~0).
    e = r["energy.stored"]
    m_fit = np.sum(0.5 * v ** 2 * e) / np.sum((0.5 * v ** 2) ** 2)
    with capsys.disabled():
        print(f"\nin-gear coast-down with drag from {v0:.3f} m/s in gear {DRAG_GEAR}: m_eff {k['m_eff']:.2f} kg "
              f"(from energy.stored {m_fit:.2f}), F0 {f0:.2f} N, k_d {k['k_d']:.3f} N s/m, c {c:.4f} N s2/m2; "
              f"stop {r['t_stop']:.3f} s vs {t_ref:.3f} s ({(r['t_stop'] / t_ref - 1) * 100:+.4f} %), max |v - v_ref| "
              f"{err:.2e} m/s ({err / v0 * 100:.4f} % of v0); without drag stop {t_nodrag:.2f} s, max |dv| "
              f"{err_nodrag / v0 * 100:.2f} % of v0")
    assert abs(m_fit / k["m_eff"] - 1) < 2e-4, f"m from energy.stored {m_fit:.3f} kg vs by hand {k['m_eff']:.3f} kg"
    assert err < 2e-4 * v0, f"max |v - closed form| {err:.3g} m/s ({err / v0 * 100:.4f} % of v0, allowed 0.02 %)"
    assert abs(r["t_stop"] / t_ref - 1) < 2e-4, f"stop time {r['t_stop']:.3f} s vs closed form {t_ref:.3f} s"
    assert err_nodrag > 100 * 2e-4 * v0, "the drag term should matter in this coast-down"
    assert r["energy.clutchDrag"][-1] > 0.0
