"""The functions of spec section 1, driven open-loop through fmpy: ICE start by the MG with the
transmission locked, geared neutral and the launch from it, regenerative braking and boosting,
start-stop, standing on a grade, and the MG / battery limits.

Scenarios start from the default vehicle (data/vehicles/default-suv.json = the XML starts);
every parameter changed for a test is named in it together with the reason. Controllers that
close a loop over the FMU (engine crank, MG torque feed-forward) run at a 1 ms communication
step (= maxInternalStep); open-loop phases use longer steps, the FMU sub-steps internally.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import format_log
from test_hybrid_support import (  # noqa: F401 (fixtures)
    GRAVITY,
    HybridLoop,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    input_pgs_ratio,
    make_hybrid,
    neutral_effective_mass,
    parameter_values,
    start_engine_locked,
)

H = 1e-3
RPM = 30 / math.pi  # rad/s -> rpm
#: ±1 rpm: "gearbox input at rest".
INPUT_AT_REST = 1 / RPM


def gear_ratio(p: dict, gear: int) -> float:
    """Gearbox input / output speed of `gear` (spec section 4 closed forms)."""
    i0 = 1 + p["gearbox.pgs1.sunTeeth"] / p["gearbox.pgs1.ringTeeth"]
    r, ss, sl = (p["gearbox.ravigneaux.ringTeeth"], p["gearbox.ravigneaux.smallSunTeeth"],
                 p["gearbox.ravigneaux.largeSunTeeth"])
    return {1: i0 * r / ss, 4: 1 / (1 - (ss / r) * (1 - 1 / i0))}[gear]


def messages(inst, since=0, status=None, contains=""):
    return [m for m in inst.log[since:] if (status is None or m.status == status) and contains in m.message]


# --------------------------------------------------------------------------------------------
# ICE start


@pytest.mark.parametrize("k0_drag", [None, 0.0], ids=["default-K0-drag", "no-K0-drag"])
def test_ice_start_with_transmission_lock(make_hybrid, hybrid_md, k0_drag):
    """transmissionLock holds the carrier; MG torque -80 N·m turns the sun backwards and the
    ring (engine) forwards until the engine fires above ice.firingSpeed; then the MG lets go
    and the idle control holds ice.idleSpeed.

    Without K0 drag ('no-K0-drag') nothing loads the engine after its start-up overshoot: the
    idle speed control must still bring it back to idle, i.e. it must be able to ask for less
    than zero net torque (down to fuel cut); one that only adds torque would leave the engine
    hovering above idle (it did, at 1140 rpm, before the fix of 8d5ce56)."""
    values = {"transmissionLock": True, "iceOn": True}
    if k0_drag is not None:
        values["k0.dragCoefficient"] = k0_drag
    p = parameter_values(hybrid_md, values)
    inst = make_hybrid("ice-start", values=values)
    loop = start_engine_locked(inst, duration=6.0, h=H)
    r = loop.result()
    assert r["iceRunning"][-1], f"the engine is not running after 6 s of cranking:\n{format_log(inst.log)}"
    assert r["iceStarts"][-1] == 1, f"iceStarts = {r['iceStarts'][-1]}, expected exactly 1 start"
    fired = messages(inst, contains="engine fires")
    assert len(fired) == 1, f"expected one 'engine fires' event:\n{format_log(inst.log)}"
    # The engine fires in the first step that starts above ice.firingSpeed (the firing is decided
    # with the speed at the start of a step; 1 ms = one internal step).
    k_fire = int(np.argmax(r["iceRunning"]))
    w_fire = p["ice.firingSpeed"]
    assert r["iceSpeed"][k_fire - 1] > w_fire >= r["iceSpeed"][k_fire - 2], (
        f"the engine fired in the step from {r['iceSpeed'][k_fire - 1] * RPM:.1f} rpm (the one before "
        f"started at {r['iceSpeed'][k_fire - 2] * RPM:.1f} rpm); ice.firingSpeed {w_fire * RPM:.1f} rpm"
    )
    # Idle: the last 2 s within ±3 % (±25 rpm) of ice.idleSpeed. The idle PI (4 N·m·s/rad,
    # 20 N·m/rad) settles within about 3 s after the start-up overshoot.
    tail = r["time"] >= 4.0
    w_idle = p["ice.idleSpeed"]
    dev = np.abs(r["iceSpeed"][tail] - w_idle) / w_idle
    assert dev.max() < 0.03, (
        f"engine speed over the last 2 s: {r['iceSpeed'][tail].min() * RPM:.0f} to "
        f"{r['iceSpeed'][tail].max() * RPM:.0f} rpm, ice.idleSpeed {w_idle * RPM:.0f} rpm (±3 %); "
        f"net engine torque at the end {r['iceTorque'][-1]:.3g} N·m"
    )
    # The transmission lock holds the vehicle.
    assert np.abs(r["vehicleSpeed"]).max() < 1e-3, (
        f"the vehicle moved during the ICE start: |vehicleSpeed| up to {np.abs(r['vehicleSpeed']).max():.3g} m/s"
    )
    assert np.abs(r["distance"]).max() < 1e-3, f"distance {np.abs(r['distance']).max():.3g} m during the ICE start"
    assert np.abs(r["gearboxInputSpeed"]).max() < INPUT_AT_REST, (
        f"the locked gearbox input turned at up to {np.abs(r['gearboxInputSpeed']).max():.3g} rad/s"
    )
    # Kinematics of the locked set: w_ring = -w_sun / z; the engine follows the ring through the
    # DMF, so at steady idle w_MG = -z w_ICE (0.1 %).
    z = input_pgs_ratio(p)
    assert abs(r["mgSpeed"][-1] + z * r["iceSpeed"][-1]) < 1e-3 * abs(r["mgSpeed"][-1]), (
        f"w_MG = {r['mgSpeed'][-1]:.3f}, -z w_ICE = {-z * r['iceSpeed'][-1]:.3f} rad/s"
    )


# --------------------------------------------------------------------------------------------
# Geared neutral and launch


def geared_neutral_start(make_hybrid, values: dict, name: str) -> HybridLoop:
    """ICE started with the transmission lock (3 s), then the lock released with gearDemand 1
    (the built-in shift control engages C2 + B2), K0 open, brake released."""
    vals = {"transmissionLock": True, "iceOn": True, "gearDemand": 1}
    vals.update(values)
    inst = make_hybrid(name, values=vals)
    loop = start_engine_locked(inst, duration=3.0, h=H)
    assert loop.last["iceRunning"], f"ICE start failed:\n{format_log(inst.log)}"
    return loop


def test_geared_neutral_with_free_sun_then_launch(make_hybrid, hybrid_md):
    """Geared neutral: K0 open, the engine running, MG torque 0 and brake released. With the
    sun free the set turns about the carrier: w_sun = -z w_ring and the carrier (gearbox input)
    stands still, gear 1 engaged, the vehicle still (rolling resistance holds it).

    k0.dragCoefficient = 0 makes the sun free: with the default K0 drag (0.01 N·m·s/rad at
    ~285 rad/s of slip) the drag torque drives the carrier with (1+z)·2.8 N·m, more than the
    rolling resistance holds (see test_geared_neutral_with_k0_drag).

    Then the launch: MG torque ramped to +40 N·m and an engine torque z·T_MG + a P term on the
    engine speed (holding it where it was): the vehicle drives off and the MG speed rises from
    -z w_ICE."""
    values = {"k0.dragCoefficient": 0.0}
    p = parameter_values(hybrid_md, values)
    z = input_pgs_ratio(p)
    loop = geared_neutral_start(make_hybrid, values, "geared-neutral")
    inst = loop.inst
    t_release = loop.t
    loop.run(2.0, H, lambda lp: {"transmissionLock": False, "mgTorqueRequest": 0.0})
    r = loop.result(since=t_release + 0.5)  # after the shift 0 -> 1 (0.32 s)
    assert (r["gear"] == 1).all(), f"gear 1 not engaged after the lock release: gears {set(r['gear'])}"
    w_in = r["gearboxInputSpeed"]
    assert np.abs(w_in).max() < INPUT_AT_REST, (
        f"geared neutral: gearbox input up to {np.abs(w_in).max():.3g} rad/s (allowed ±1 rpm = "
        f"{INPUT_AT_REST:.3f} rad/s) with MG torque 0 and K0 open"
    )
    assert np.abs(r["vehicleSpeed"]).max() < 1e-3, (
        f"geared neutral: vehicle speed up to {np.abs(r['vehicleSpeed']).max():.3g} m/s"
    )
    w_e, w_mg = r["iceSpeed"][-1], r["mgSpeed"][-1]
    assert w_e > p["ice.idleSpeed"] * 0.9, f"engine at {w_e * RPM:.0f} rpm, expected at least idle"
    assert abs(w_mg + z * w_e) < 2e-3 * abs(w_mg), (
        f"geared neutral kinematics: w_MG = {w_mg:.3f} rad/s, -z w_ICE = {-z * w_e:.3f} rad/s (0.2 %)"
    )

    # Launch.
    t0 = loop.t
    w_hold = loop.last["iceSpeed"]
    mg0 = loop.last["mgSpeed"]

    def launch(lp):
        t_mg = min(40.0, 40.0 * (lp.t - t0) / 1.0)
        return {"mgTorqueRequest": t_mg,
                "iceTorqueRequest": max(0.0, z * t_mg + 8.0 * (w_hold - lp.last["iceSpeed"]))}

    loop.run(2.5, H, launch)
    r = loop.result(since=t0)
    v = r["vehicleSpeed"]
    assert v[-1] > 1.0, f"launch: vehicle speed {v[-1]:.3f} m/s after 2.5 s (expected > 1 m/s)"
    assert np.all(np.diff(v[r["time"] > t0 + 0.3]) > -1e-6), "launch: the vehicle speed does not rise steadily"
    assert r["mgSpeed"][-1] > mg0 + 50.0, (
        f"launch: MG speed from {mg0:.1f} to {r['mgSpeed'][-1]:.1f} rad/s (expected to rise from -z w_ICE)"
    )
    dev = np.abs(r["iceSpeed"] - w_hold) / w_hold
    assert dev.max() < 0.10, (
        f"launch: the engine speed left ±10 % of {w_hold * RPM:.0f} rpm "
        f"({r['iceSpeed'].min() * RPM:.0f} to {r['iceSpeed'].max() * RPM:.0f} rpm)"
    )
    # carrier kinematics w_c = (w_sun + z w_ring)/(1+z), the ring taken as the engine speed
    # (DMF twist rate small): 2 %
    w_c = (r["mgSpeed"][-1] + z * r["iceSpeed"][-1]) / (1 + z)
    assert abs(r["gearboxInputSpeed"][-1] - w_c) < 0.02 * abs(w_c), (
        f"gearbox input {r['gearboxInputSpeed'][-1]:.2f} rad/s, (w_MG + z w_ICE)/(1+z) = {w_c:.2f}"
    )
    assert not any(m.status > 1 for m in inst.log), format_log(inst.log)


def k0_drag_torque(p: dict, slip: float) -> float:
    """The open-clutch drag law (HybridVehicle doc, "Open-clutch drag"): c·slip up to
    drag.criticalSlipSpeed, then falling as (criticalSlipSpeed/slip)^decayExponent (oil at its
    reference temperature and clearance, the defaults)."""
    c, wc, m = p["k0.dragCoefficient"], p["drag.criticalSlipSpeed"], p["drag.decayExponent"]
    if abs(slip) <= wc:
        return c * slip
    return c * wc * math.copysign(1.0, slip) * (wc / abs(slip)) ** m


def test_geared_neutral_with_k0_drag(make_hybrid, hybrid_md):
    """Default parameters (K0 drag 0.01 N·m·s/rad). The open K0 drags the sun towards the ring
    with T = T_drag(w_ring - w_sun) (k0_drag_torque); that torque reaches the carrier as (1 + z) T.

    * MG torque cancelling the drag (-T_drag(w_ICE - w_MG), the ring speed taken as the engine's):
      the sun is free again and the gearbox input stays at rest within ±1 rpm.
    * MG torque 0: (1 + z) T_drag(Δw) is compared with the rolling resistance the carrier can lean on in
      gear 1, m g Cr r / (i1 i_fd): if larger the vehicle must creep forward, else stay at rest
      (with the default drag law it is smaller; with drag.criticalSlipSpeed = 1e6, the linear
      law, it was larger)."""
    p = parameter_values(hybrid_md)
    z = input_pgs_ratio(p)
    loop = geared_neutral_start(make_hybrid, {}, "gn-drag")
    saved = loop.inst.fmu.getFMUstate()
    t_release = loop.t

    loop.run(2.5, H, lambda lp: {"transmissionLock": False,
                                 "mgTorqueRequest": -k0_drag_torque(p, lp.last["iceSpeed"] - lp.last["mgSpeed"])})
    r = loop.result(since=t_release + 0.5)
    assert (r["gear"] == 1).all(), f"gear 1 not engaged: {set(r['gear'])}"
    assert np.abs(r["gearboxInputSpeed"]).max() < INPUT_AT_REST, (
        f"MG cancelling the K0 drag: gearbox input up to {np.abs(r['gearboxInputSpeed']).max():.3g} rad/s"
    )
    assert np.abs(r["vehicleSpeed"]).max() < 1e-3

    # Same start, MG torque 0.
    inst = loop.inst
    inst.fmu.setFMUstate(saved)
    inst.t = t_release
    loop2 = HybridLoop(inst)
    loop2.run(2.5, H, lambda lp: {"transmissionLock": False, "mgTorqueRequest": 0.0})
    r2 = loop2.result(since=t_release + 0.5)
    slip = r2["iceSpeed"][0] - r2["mgSpeed"][0]
    drive = (1 + z) * k0_drag_torque(p, slip)
    hold = (p["vehicle.mass"] * GRAVITY * p["vehicle.rollingResistance"] * p["vehicle.wheelRadius"]
            / (gear_ratio(p, 1) * p["finalDrive.ratio"]))
    if drive > hold:
        assert r2["gearboxInputSpeed"][-1] > INPUT_AT_REST and r2["vehicleSpeed"][-1] > 0, (
            f"MG torque 0: the K0 drag ({drive:.2f} N·m at the carrier) exceeds the rolling resistance "
            f"hold ({hold:.2f} N·m) but the vehicle does not creep: gearbox input "
            f"{r2['gearboxInputSpeed'][-1]:.3g} rad/s, vehicle {r2['vehicleSpeed'][-1]:.3g} m/s"
        )
    else:
        # The default drag law: the film has broken up at this slip (about 330 rad/s), the drag
        # at the carrier (2.7 N·m) stays below the hold (6.1 N·m): the vehicle stays at rest.
        assert np.abs(r2["vehicleSpeed"]).max() < 1e-3, (
            f"MG torque 0: the K0 drag ({drive:.2f} N·m at the carrier) is below the rolling resistance "
            f"hold ({hold:.2f} N·m) but the vehicle moves: {np.abs(r2['vehicleSpeed']).max():.3g} m/s"
        )
    inst.fmu.freeFMUstate(saved)


# --------------------------------------------------------------------------------------------
# Moving start, regeneration and boost


MOVING = {"vehicle.speedStart": 20.0, "gearDemand": 4, "k0SolenoidCurrent": 1.0}


MOVING_STARTS = {
    "neutral": {"neutral": True},
    "gear4-K0-open": {"gearDemand": 4},
    "gear4-K0-locked": {"gearDemand": 4, "k0SolenoidCurrent": 1.0},
    "gear6-K0-locked": {"gearDemand": 6, "k0SolenoidCurrent": 1.0},
}


@pytest.mark.parametrize("case", list(MOVING_STARTS))
def test_moving_start_at_speed_start(make_hybrid, case):
    """vehicle.speedStart is 'Vehicle speed at the start time': the vehicle speed at t = 0 equals
    it (1e-6 relative; the initial speeds are a least-squares fit, whose other terms must not pull
    the vehicle speed). With K0 locked the engine turns with the locked set (no DMF wind-up at the
    start), and in the first 0.2 s with constant inputs no shift element slips and the gear
    stays engaged (a wound-up DMF used to make C1 slip)."""
    values = {"vehicle.speedStart": 20.0}
    values.update(MOVING_STARTS[case])
    inst = make_hybrid("moving-start", values=values)
    v = inst.get("vehicleSpeed")
    assert abs(v - 20.0) < 20.0 * 1e-6, (
        f"{case}: vehicleSpeed at t = 0 is {v:.6f} m/s, vehicle.speedStart 20 m/s "
        f"({(v / 20.0 - 1) * 100:+.3f} %); gearbox input {inst.get('gearboxInputSpeed'):.2f} rad/s, "
        f"engine {inst.get('iceSpeed'):.2f} rad/s, K0 locked {inst.get('k0Locked')}"
    )
    if "K0-locked" in case:
        w_e, w_mg, w_in = inst.get("iceSpeed"), inst.get("mgSpeed"), inst.get("gearboxInputSpeed")
        assert inst.get("k0Locked"), "K0 at 1 A must start locked"
        assert abs(w_e - w_in) < 1e-9 * w_in and abs(w_mg - w_in) < 1e-9 * w_in, (
            f"K0 locked: engine {w_e:.6f}, MG {w_mg:.6f}, gearbox input {w_in:.6f} rad/s must be equal"
        )
    since = len(inst.log)
    loop = HybridLoop(inst)
    loop.run(0.2, H)
    r = loop.result()
    gear = 0 if case == "neutral" else MOVING_STARTS[case]["gearDemand"]
    assert (r["gear"] == gear).all(), (
        f"{case}: gear output {sorted(set(r['gear'].tolist()))} in the first 0.2 s, expected {gear}:\n"
        f"{format_log(inst.log[since:])}"
    )
    slips = messages(inst, since, contains="slips")
    assert not slips, f"{case}: elements slip right after the start:\n{format_log(slips)}"
    assert abs(r["vehicleAcceleration"]).max() < 1.0, (
        f"{case}: start jolt, |vehicleAcceleration| up to {abs(r['vehicleAcceleration']).max():.3f} m/s2 "
        f"with constant inputs (road load alone gives about 0.3)"
    )


def run_moving(make_hybrid, mg_torque: float, name: str, duration: float = 2.0,
               extra: dict | None = None) -> dict:
    """From 20 m/s in gear 4, K0 locked (1 A), ICE off: 0.5 s with no MG torque (the common
    reference state of the compared runs), then `mg_torque` for `duration` s at 1 ms. Returns the records since the
    torque step (time relative to it), the log index before it in 'log_since'."""
    values = dict(MOVING)
    values.update(extra or {})
    inst = make_hybrid(name, values=values)
    loop = HybridLoop(inst)
    loop.run(0.5, 0.01)
    t0 = loop.t
    since = len(inst.log)
    loop.run(duration, H, lambda lp: {"mgTorqueRequest": mg_torque})
    r = loop.result(since=t0)
    r["time"] = r["time"] - t0
    r["log_since"] = since
    r["inst"] = inst
    return r


def test_regen_raises_soc_and_boost_lowers_it(make_hybrid, hybrid_md):
    """K0 locked, gear 4, ICE off (dragged), from 20 m/s: MG -100 N·m (regeneration) and +100 N·m
    (boost) against MG 0.

    * Regeneration raises soc, the battery current is negative (charging) and the vehicle slows
      down more than without it; boosting lowers soc more than the MG-0 run (auxiliaries and MG
      losses) and the vehicle accelerates more.
    * The extra speed change after 1 s is compared with the lossless estimate
      T_MG i4 i_fd / (r m_eff) t, m_eff = vehicle + wheels + final drive + the input side
      (engine, DMF, MG, carrier) reflected with i4 i_fd (the gearbox members are left out, so the
      estimate is an upper bound of the boost response): both within ±10 %, and the losses make the
      regenerative braking stronger and the boost weaker at the wheels than the estimate.
    * soc changes by -∫I dt / capacity (0.1 %)."""
    p = parameter_values(hybrid_md)
    base = run_moving(make_hybrid, 0.0, "mg0")
    regen = run_moving(make_hybrid, -100.0, "regen")
    boost = run_moving(make_hybrid, 100.0, "boost")
    i_tot = gear_ratio(p, 4) * p["finalDrive.ratio"]
    r_w = p["vehicle.wheelRadius"]
    j_in = (p["ice.inertia"] + p["dmf.primaryInertia"] + p["dmf.secondaryInertia"] + p["mg.inertia"]
            + p["inputPgs.carrierInertia"])
    m_eff = p["vehicle.mass"] + (p["vehicle.wheelCount"] * p["vehicle.wheelInertia"]
                                 + p["finalDrive.inertia"] * p["finalDrive.ratio"] ** 2
                                 + j_in * i_tot ** 2) / r_w ** 2

    def change(r, name, t=None):
        k = -1 if t is None else int(np.searchsorted(r["time"], t - 1e-9))
        return r[name][k] - r[name][0]

    for label, r in [("MG 0", base), ("regen", regen), ("boost", boost)]:
        assert r["k0Locked"].all() and (r["gear"] == 4).all(), (
            f"{label}: K0 must stay locked and gear 4 engaged: K0 locked {r['k0Locked'].all()}, "
            f"gears {set(r['gear'])}"
        )
        assert not r["iceRunning"].any(), f"{label}: the engine must stay off"
        d_soc = change(r, "soc")
        from_current = -np.sum(r["batteryCurrent"][1:] * H) / p["battery.capacity"]
        assert abs(d_soc - from_current) <= 1e-3 * abs(from_current) + 1e-12, (
            f"{label}: Δsoc {d_soc:.6g}, -∫I dt / capacity {from_current:.6g} (0.1 %)"
        )
    assert change(regen, "soc") > 0, f"regeneration: soc changed by {change(regen, 'soc'):.3g} (must rise)"
    assert (regen["batteryCurrent"][1:] < 0).all(), "regeneration: the battery must be charged (current < 0)"
    assert change(boost, "soc") < change(base, "soc") < 0, (
        f"Δsoc: boost {change(boost, 'soc'):.4g}, MG 0 {change(base, 'soc'):.4g} "
        f"(boost must discharge more; MG 0 still draws the auxiliaries)"
    )
    dv0 = change(base, "vehicleSpeed", 1.0)
    dv_regen = change(regen, "vehicleSpeed", 1.0) - dv0
    dv_boost = change(boost, "vehicleSpeed", 1.0) - dv0
    ideal = 100.0 * i_tot / (r_w * m_eff) * 1.0
    ratio_regen, ratio_boost = -dv_regen / ideal, dv_boost / ideal
    print(f"\n1 s after the MG step: Δv vs MG 0: regen {dv_regen:+.4f} m/s, boost {dv_boost:+.4f} m/s, "
          f"lossless estimate ±{ideal:.4f} m/s (m_eff {m_eff:.1f} kg): ratios {ratio_regen:.4f} / "
          f"{ratio_boost:.4f}; Δsoc over 2 s: regen {change(regen, 'soc'):+.5f}, boost "
          f"{change(boost, 'soc'):+.5f}, MG 0 {change(base, 'soc'):+.5f}")
    assert 0.9 < ratio_regen < 1.1 and 0.9 < ratio_boost < 1.1, (
        f"extra speed change after 1 s vs the lossless estimate {ideal:.4f} m/s: regen "
        f"{ratio_regen:.4f}, boost {ratio_boost:.4f} (±10 %: drivetrain efficiency and gearbox inertias)"
    )
    assert ratio_regen > ratio_boost, (
        f"with mesh and final-drive losses regen must act more strongly at the wheels than boost "
        f"(ratios {ratio_regen:.4f} / {ratio_boost:.4f})"
    )
    assert ratio_boost <= 1.0, f"boost above the lossless upper bound: ratio {ratio_boost:.4f}"


# --------------------------------------------------------------------------------------------
# Start-stop


def test_start_stop_at_standstill(make_hybrid):
    """ICE running at idle with the vehicle at rest (transmission locked); iceOn false switches
    it off: iceRunning false, fuel flow exactly 0, fuel mass constant, the engine comes to rest
    on its friction, the vehicle stays put."""
    inst = make_hybrid("start-stop", values={"transmissionLock": True, "iceOn": True})
    loop = start_engine_locked(inst, duration=3.0, h=H)
    assert loop.last["iceRunning"] and loop.last["fuelMassFlow"] > 0, "scenario: the engine should idle"
    since = len(inst.log)
    t_off = loop.t
    fuel_before = loop.last["fuelMass"]
    loop.run(4.0, 0.01, lambda lp: {"iceOn": False})
    r = loop.result(since=t_off + 0.01)
    assert not r["iceRunning"].any(), "iceRunning must be false after iceOn = false"
    assert (r["fuelMassFlow"] == 0.0).all(), f"fuel flow after switch-off up to {r['fuelMassFlow'].max():.3g} kg/s"
    assert (r["fuelMass"] == fuel_before).all(), "fuel mass must not change after switch-off"
    assert abs(r["iceSpeed"][-1]) < 0.1, f"engine at {r['iceSpeed'][-1]:.3g} rad/s 4 s after switch-off"
    assert np.abs(r["vehicleSpeed"]).max() < 1e-3, "the vehicle moved"
    assert messages(inst, since, contains="engine switched off"), (
        f"no 'engine switched off' event:\n{format_log(inst.log[since:])}"
    )
    assert r["iceStarts"][-1] == 1


# --------------------------------------------------------------------------------------------
# Grade


GRADE = 0.05  # rad, about 5 %


@pytest.mark.parametrize("brake_fraction", [0.0, 0.9, 1.1, 10.0])
def test_grade_rolls_back_unless_braked(make_hybrid, hybrid_md, brake_fraction):
    """Neutral, ICE off, on roadGrade = 0.05 rad. Standing still needs a wheel torque of
    T_hold = (m g sin θ - m g Cr cos θ) r (rolling resistance sticks at standstill up to its
    Coulomb value). Brake below it (0, 0.9 T_hold): the vehicle rolls back with
    a = -(m g sin θ - m g Cr cos θ - T_b / r) / m_eff (2 %: open-element drag, m_eff from
    test_hybrid_support.neutral_effective_mass); above it (1.1 T_hold, 10 T_hold): it holds
    (|v| < 1e-6 m/s, |x| < 1e-6 m)."""
    p = parameter_values(hybrid_md)
    m, r_w, cr = p["vehicle.mass"], p["vehicle.wheelRadius"], p["vehicle.rollingResistance"]
    t_hold = (m * GRAVITY * math.sin(GRADE) - m * GRAVITY * cr * math.cos(GRADE)) * r_w
    t_brake = brake_fraction * t_hold
    inst = make_hybrid("grade", values={"neutral": True, "roadGrade": GRADE, "brakeTorqueRequest": t_brake})
    loop = HybridLoop(inst)
    loop.run(3.0, 0.01)
    r = loop.result()
    v, x = r["vehicleSpeed"], r["distance"]
    if brake_fraction < 1.0:
        m_eff = neutral_effective_mass(p)["total"]
        a_expected = -(t_hold - t_brake) / r_w / m_eff
        a_measured = (v[-1] - v[0]) / (r["time"][-1] - r["time"][0])
        assert v[-1] < -0.01, f"brake {t_brake:.0f} N·m < hold {t_hold:.0f} N·m: the vehicle must roll back (v = {v[-1]:.3g})"
        assert abs(a_measured / a_expected - 1) < 0.02, (
            f"roll-back acceleration {a_measured:.5f} m/s2, expected {a_expected:.5f} m/s2 (2 %)"
        )
    else:
        assert np.abs(v).max() < 1e-6 and np.abs(x).max() < 1e-6, (
            f"brake {t_brake:.0f} N·m > hold {t_hold:.0f} N·m: the vehicle must stand still, "
            f"|v| up to {np.abs(v).max():.3g} m/s, |x| up to {np.abs(x).max():.3g} m"
        )
        assert t_brake <= p["brake.maxTorque"] and (r["brakeTorque"][1:] == t_brake).all(), (
            f"brakeTorque {r['brakeTorque'][1:].min():.1f}..{r['brakeTorque'][1:].max():.1f} N·m, requested {t_brake:.1f}"
        )


# --------------------------------------------------------------------------------------------
# MG and battery limits


@pytest.mark.parametrize("case", ["motor", "generator", "discharge-current", "charge-current"])
def test_mg_and_battery_limits(make_hybrid, hybrid_md, case):
    """From 20 m/s in gear 4 with K0 locked, a huge MG torque request (±1e4 N·m) for 0.5 s:
    mgTorque equals the limit the FMU reported for that step (mgTorqueMax / mgTorqueMin of the
    previous communication point, 1 ms = one internal step: 1e-9), mgTorqueLimited is true, one
    warning names the request, and the battery stays within its current and power limits
    (0.1 %: the limit is computed at the speed at the start of the step). The current cases lower
    the battery current limit so that it, not the machine or the power limit, binds."""
    extra, request = {
        "motor": ({}, 1e4),
        "generator": ({}, -1e4),
        "discharge-current": ({"battery.maxDischargeCurrent": 100.0}, 1e4),
        "charge-current": ({"battery.maxChargeCurrent": 50.0}, -1e4),
    }[case]
    p = parameter_values(hybrid_md, extra)
    r = run_moving(make_hybrid, request, f"limit-{case}", duration=0.5, extra=extra)
    inst = r["inst"]
    limit = r["mgTorqueMax"] if request > 0 else r["mgTorqueMin"]
    got = r["mgTorque"][1:]
    expected = limit[:-1]
    err = np.abs(got - expected).max()
    assert err <= 1e-9 * np.abs(expected).max(), (
        f"mgTorque differs from the reported limit by up to {err:.3g} N·m "
        f"(mgTorque {got.min():.2f}..{got.max():.2f}, limit {expected.min():.2f}..{expected.max():.2f})"
    )
    assert r["mgTorqueLimited"][1:].all(), "mgTorqueLimited must be true while the request is cut"
    assert np.abs(got).max() <= p["mg.maxTorque"] + 1e-9
    warnings = [m for m in inst.log[r["log_since"]:] if m.status == 1 and "MG torque request" in m.message]
    assert len(warnings) == 1 and "limited" in warnings[0].message, (
        f"expected one warning about the limited MG torque request:\n{format_log(inst.log[r['log_since']:])}"
    )
    i = r["batteryCurrent"][1:]
    pw = r["batteryPower"][1:]
    i_max, i_chg = p["battery.maxDischargeCurrent"], p["battery.maxChargeCurrent"]
    assert (i <= i_max * 1.001).all() and (i >= -i_chg * 1.001).all(), (
        f"battery current {i.min():.2f}..{i.max():.2f} A outside [-{i_chg}, {i_max}] A (0.1 %)"
    )
    assert (pw <= p["battery.maxDischargePower"] * 1.001).all() and (pw >= -p["battery.maxChargePower"] * 1.001).all(), (
        f"battery power {pw.min():.0f}..{pw.max():.0f} W outside the power limits"
    )
    if case == "discharge-current":
        assert i.max() > 0.99 * i_max, f"the discharge current limit should bind: max current {i.max():.2f} A"
    if case == "charge-current":
        assert i.min() < -0.99 * i_chg, f"the charge current limit should bind: min current {i.min():.2f} A"


def test_vehicle_acceleration_is_the_mean_over_the_step(make_hybrid):
    """`vehicleAcceleration` is the vehicle's mean acceleration over the step, its speed's change
    over the step: at the 1 ms internal step it is the difference quotient of `vehicleSpeed`,
    also through a coast downshift 2 -> 1, where the gear-train member B1 held turns backwards once
    released and its mesh loss stops inside a step (the solver splits the step there; the
    acceleration of the step's last part, reported before, differed from the mean by up to
    0.1 m/s2 for one step)."""
    inst = make_hybrid("accel-mean", values={"vehicle.speedStart": 9.0, "gearDemand": 2,
                                             "k0SolenoidCurrent": 1.0, "mgTorqueRequest": -100.0})
    loop = HybridLoop(inst)
    loop.run(0.3, H)
    loop.step(H, {"gearDemand": 1})
    loop.run(1.2, H)
    v = np.array(loop.rec["vehicleSpeed"])
    a = np.array(loop.rec["vehicleAcceleration"])
    assert loop.last["gear"] == 1 and loop.last["shiftCount"] >= 1
    quotient = np.diff(v) / H
    worst = np.abs(a[1:] - quotient).max()
    assert worst < 1e-8, f"vehicleAcceleration differs from the speed's difference quotient by {worst:.3g} m/s2"
