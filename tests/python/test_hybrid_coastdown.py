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
