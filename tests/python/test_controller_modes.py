"""The modes of the HybridController's hybrid control unit one by one, with the controller FMU
alone and scripted inputs (doc.html, src/models/hybrid_controller/hcu.rs):

0 stopped (start-stop), 1 engine start, 2 geared-neutral launch, 3 hybrid (charge sustaining with
the kinetic-energy reserve, boost, torque reduction, regenerative braking blended with the
friction brakes), 4 electric, 5 stopping.

The controller computes its outputs in a doStep from the inputs at the start of the step, so
every check compares the outputs of a step with the closed forms of the documented strategy
evaluated with the inputs set for that step and the driver's wheel torque demand of the same
step (driver.wheelTorqueDemand, whose own formula test_controller_driver.py checks). Torques are
compared to 1e-9 relative (round-off: the controller does a handful of floating-point operations,
a wrong term changes a torque by far more), modes and Booleans exactly.
"""

from __future__ import annotations

import math

import pytest

from test_controller_support import (  # noqa: F401 (fixtures)
    ELECTRIC,
    ENGINE_DRAG,
    HYBRID,
    LAUNCH,
    LIMITS,
    MODE_NAMES,
    STARTING,
    STOPPED,
    STOPPING,
    Z,
    controller_fmu,
    controller_md,
    controller_unzipdir,
    make_controller,
)

TOL = 1e-9


def close(a: float, b: float, tol: float = TOL) -> bool:
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def no_warnings(ctl) -> None:
    bad = [r for r in ctl.inst.log if r.status > 0]
    assert not bad, f"the controller logged warnings or errors:\n{ctl.log()}"


# --------------------------------------------------------------------------------------------
# 0: stopped / start-stop


@pytest.mark.parametrize("values", [{}, {"hcu.brakeHoldTorque": 2345.0}], ids=["default", "hold-2345"])
def test_stopped_holds_the_vehicle_with_the_engine_off(make_controller, values):
    """targetSpeed 0, vehicleSpeed 0: mode 0, engine off, transmission lock engaged (ready to
    crank), brakes at hcu.brakeHoldTorque, no MG or engine torque, K0 open, first gear. Also with
    the engine still running down (iceRunning true, 60 rad/s), the vehicle creeping below
    hcu.stopSpeed and a target below driver.standstillSpeed: nothing may start it."""
    ctl = make_controller("stopped", values)
    hold = ctl.p["hcu.brakeHoldTorque"]
    cases = [("after initialisation", None)] + [("constant inputs", {})] * 20 + [
        ("engine running down", {"iceRunning": True, "iceSpeed": 60.0, "mgSpeed": -Z * 60.0}),
        ("creeping at 0.2 m/s", {"vehicleSpeed": 0.2}),
        ("target below standstillSpeed", {"targetSpeed": 0.9 * ctl.p["driver.standstillSpeed"]}),
    ]
    for what, inputs in cases:
        out = ctl.last if inputs is None else ctl.step(**inputs)
        got = {k: out[k] for k in ("hcu.mode", "iceOn", "transmissionLock", "brakeTorqueRequest",
                                   "mgTorqueRequest", "iceTorqueRequest", "k0SolenoidCurrent",
                                   "gearDemand", "neutral")}
        expected = {"hcu.mode": STOPPED, "iceOn": False, "transmissionLock": True, "brakeTorqueRequest": hold,
                    "mgTorqueRequest": 0.0, "iceTorqueRequest": 0.0, "k0SolenoidCurrent": 0.0,
                    "gearDemand": 1, "neutral": False}
        assert got == expected, f"stopped, {what} (t = {ctl.t:.2f} s):\n got      {got}\n expected {expected}"
    no_warnings(ctl)


# --------------------------------------------------------------------------------------------
# 1: engine start


@pytest.mark.parametrize("values", [{}, {"mgTorqueMin": -60.0}, {"hcu.crankTorque": 70.0}],
                         ids=["default", "mg-limited-60", "crank-70"])
def test_engine_start_cranks_through_the_transmission_lock(make_controller, values):
    """Stopped, targetSpeed > 0, engine not running: mode 1 with the transmission lock, iceOn,
    the brakes holding and MG torque -hcu.crankTorque (or mgTorqueMin when that is smaller in
    magnitude). It stays in mode 1 until iceRunning with iceSpeed > 0.8 hcu.launchIceSpeed
    (strictly: at 1 - 1e-6 of that speed it still cranks), then mode 2 in the same step."""
    ctl = make_controller("start", values)
    p = ctl.p
    crank = max(-p["hcu.crankTorque"], ctl.inputs["mgTorqueMin"])
    w_fire = 0.8 * p["hcu.launchIceSpeed"]
    steps = [
        ("target 2 m/s", {"targetSpeed": 2.0}),
        ("still cranking", {}),
        ("engine turning fast but not running", {"iceSpeed": 2 * w_fire, "mgSpeed": -Z * 2 * w_fire}),
        ("running just below 0.8 launchIceSpeed", {"iceRunning": True, "iceSpeed": w_fire * (1 - 1e-6)}),
        ("running at 0.8 launchIceSpeed", {"iceSpeed": w_fire}),
    ]
    for what, inputs in steps:
        out = ctl.step(**inputs)
        got = {k: out[k] for k in ("hcu.mode", "iceOn", "transmissionLock", "mgTorqueRequest",
                                   "brakeTorqueRequest", "k0SolenoidCurrent", "gearDemand")}
        expected = {"hcu.mode": STARTING, "iceOn": True, "transmissionLock": True, "mgTorqueRequest": crank,
                    "brakeTorqueRequest": p["hcu.brakeHoldTorque"], "k0SolenoidCurrent": 0.0, "gearDemand": 1}
        assert got == expected, f"engine start, {what}:\n got      {got}\n expected {expected}\n{ctl.log()}"
        assert out["driver.wheelTorqueDemand"] > 0, "scenario: the driver must ask for torque"
    out = ctl.step(iceSpeed=w_fire * (1 + 1e-6))
    assert out["hcu.mode"] == LAUNCH, (
        f"engine running at {w_fire * (1 + 1e-6):.6f} rad/s > 0.8 launchIceSpeed = {w_fire:.6f}: mode "
        f"{out['hcu.mode']} ({MODE_NAMES[out['hcu.mode']]}), expected 2 (launch)"
    )
    assert not out["transmissionLock"] and out["iceOn"], (
        f"launch: transmissionLock {out['transmissionLock']} (expected false), iceOn {out['iceOn']} (expected true)"
    )
    no_warnings(ctl)


def test_stopped_with_the_engine_running_launches_at_once(make_controller):
    """Stopped with iceRunning (the engine has not run down yet) and a target: no crank, mode 2
    directly."""
    ctl = make_controller("relaunch")
    ctl.step(iceRunning=True, iceSpeed=90.0, mgSpeed=-Z * 90.0)
    out = ctl.step(targetSpeed=1.0)
    assert out["hcu.mode"] == LAUNCH, f"mode {out['hcu.mode']}, expected 2 (launch) without a new engine start"


# --------------------------------------------------------------------------------------------
# 2: geared-neutral launch


def launch_expected(ctl, out: dict, inputs: dict) -> dict:
    """The documented launch split: T_carrier = max(wheel demand / (tcu.ratio[1] finalDrive), 0),
    T_MG = T_carrier / (1 + z) within the MG limits, T_ICE = z T_MG + iceSpeedGain (launchIceSpeed
    - iceSpeed); brakes take a negative demand; K0 closes (hcu.k0Current) when
    |mgSpeed - iceSpeed| < hcu.k0CloseSlip."""
    p = ctl.p
    wt = out["driver.wheelTorqueDemand"]
    t_carrier = max(wt * ctl.ipw(1), 0.0)
    mg = min(max(t_carrier / (1 + Z), inputs["mgTorqueMin"]), inputs["mgTorqueMax"])
    return {
        "mgTorqueRequest": mg,
        "iceTorqueRequest": Z * mg + p["hcu.iceSpeedGain"] * (p["hcu.launchIceSpeed"] - inputs["iceSpeed"]),
        "brakeTorqueRequest": -wt if wt < 0 else 0.0,
        "k0SolenoidCurrent": p["hcu.k0Current"] if abs(inputs["mgSpeed"] - inputs["iceSpeed"]) < p["hcu.k0CloseSlip"] else 0.0,
    }


@pytest.mark.parametrize("values", [{}, {"mgTorqueMax": 30.0}, {"hcu.iceSpeedGain": 5.0, "hcu.k0Current": 0.7}],
                         ids=["default", "mg-max-30", "gain-5"])
def test_launch_torque_split_and_k0_closing(make_controller, values):
    """A scripted launch: the vehicle speed ramps at 1.6 m/s2 with the target 0.5 m/s ahead up to
    the speed where sun and ring meet at launchIceSpeed and holds it there, the engine speed
    swings ±3 rad/s about launchIceSpeed, the MG speed follows the input planetary set
    (w_MG = (1 + z) w_carrier - z w_ICE) from -z w_ICE into the K0 slip window; the plant
    gear reads 0 for the first 0.3 s (the shift to 1st running), then 1. Every step: mode 2,
    transmissionLock false, gearDemand 1, iceOn, and the torques and K0 current of
    `launch_expected` (1e-9). Then k0Locked: mode 3."""
    ctl = make_controller("launch", values)
    p = ctl.p
    L = p["hcu.launchIceSpeed"]
    ctl.to_launch(0.0, gear=0, targetSpeed=0.5)
    v_meet = L / ctl.input_speed(1.0, 1)  # sun and ring meet at the launch engine speed
    n_open = n_closing = n_mg_limited = 0
    for k in range(300):
        t = k * ctl.h
        v = min(1.6 * t, v_meet)
        w_ice = L + 3.0 * math.sin(2 * math.pi * t / 0.8)
        w_c = ctl.input_speed(v, 1)
        inputs = {"vehicleSpeed": v, "targetSpeed": v + 0.5, "iceSpeed": w_ice,
                  "mgSpeed": (1 + Z) * w_c - Z * w_ice, "gearboxInputSpeed": w_c,
                  "gear": 0 if t < 0.3 else 1}
        out = ctl.step(**inputs)
        exp = launch_expected(ctl, out, ctl.inputs)
        state = {k2: out[k2] for k2 in ("hcu.mode", "transmissionLock", "gearDemand", "iceOn")}
        assert state == {"hcu.mode": LAUNCH, "transmissionLock": False, "gearDemand": 1, "iceOn": True}, (
            f"launch step {k} (v = {v:.3f} m/s): {state}"
        )
        for name, e in exp.items():
            assert close(out[name], e), (
                f"launch step {k}: v = {v:.3f} m/s, iceSpeed {w_ice:.3f}, mgSpeed {inputs['mgSpeed']:.3f} rad/s, "
                f"wheel demand {out['driver.wheelTorqueDemand']:.3f} N·m: {name} = {out[name]!r}, expected "
                f"{e!r} (1e-9)"
            )
        n_mg_limited += out["mgTorqueRequest"] == ctl.inputs["mgTorqueMax"]
        if exp["k0SolenoidCurrent"] > 0:
            n_closing += 1
        else:
            n_open += 1
    assert n_open > 100 and n_closing > 10, (
        f"scenario: {n_open} steps with K0 open and {n_closing} steps closing; both phases must be covered"
    )
    if "mgTorqueMax" in values:
        assert n_mg_limited > 50, f"scenario: the MG limit binds in {n_mg_limited} steps only"
    out = ctl.step(k0Locked=True)
    assert out["hcu.mode"] == HYBRID, f"launch with k0Locked: mode {out['hcu.mode']}, expected 3 (hybrid)"
    no_warnings(ctl)


@pytest.mark.parametrize("mg_speed, closes", [(108.0, False), (107.99, True), (92.0, False), (92.01, True)])
def test_k0_closes_strictly_inside_the_slip_window(make_controller, mg_speed, closes):
    """iceSpeed 100 rad/s, hcu.k0CloseSlip 8 rad/s: K0 current only for |mgSpeed - iceSpeed| < 8
    (exactly 8 on either side: open)."""
    ctl = make_controller("k0-window")
    ctl.to_launch(2.0, ice_speed=100.0, targetSpeed=2.5)
    out = ctl.step(mgSpeed=mg_speed)
    expected = ctl.p["hcu.k0Current"] if closes else 0.0
    assert out["hcu.mode"] == LAUNCH and out["k0SolenoidCurrent"] == expected, (
        f"mgSpeed {mg_speed}, iceSpeed 100, slip window 8 rad/s: mode {out['hcu.mode']}, "
        f"k0SolenoidCurrent {out['k0SolenoidCurrent']} (expected {expected})"
    )


def test_launch_brakes_a_negative_demand_and_returns_to_stopped(make_controller):
    """In the launch a negative demand goes to the friction brakes (no MG torque: the carrier
    torque is not negative); with the target at standstill and the vehicle below hcu.stopSpeed
    the controller returns to mode 0 (engine off, lock engaged)."""
    ctl = make_controller("launch-brake")
    ctl.to_launch(2.0, targetSpeed=2.0)
    out = ctl.step(targetSpeed=1.0)  # a step down of the target: negative demand
    wt = out["driver.wheelTorqueDemand"]
    assert wt < 0, f"scenario: wheel demand {wt} must be negative"
    assert out["hcu.mode"] == LAUNCH and out["mgTorqueRequest"] == 0.0 and close(out["brakeTorqueRequest"], -wt), (
        f"launch, demand {wt:.2f} N·m: mode {out['hcu.mode']}, mg {out['mgTorqueRequest']}, brake "
        f"{out['brakeTorqueRequest']} (expected mode 2, 0, {-wt:.6f})"
    )
    out = ctl.step(targetSpeed=0.0, vehicleSpeed=0.9 * ctl.p["hcu.stopSpeed"])
    assert (out["hcu.mode"], out["iceOn"], out["transmissionLock"]) == (STOPPED, False, True), (
        f"launch, target 0 and vehicle at 0.9 stopSpeed: mode {out['hcu.mode']}, iceOn {out['iceOn']}, "
        f"transmissionLock {out['transmissionLock']} (expected 0, false, true)"
    )


# --------------------------------------------------------------------------------------------
# 3: hybrid


def hybrid_expected(ctl, out: dict, inputs: dict, gear: int) -> dict:
    """The documented hybrid split for a positive demand T_in = wheel demand / (ratio finalDrive):
    MG = -clamp(socGain (target(v) - soc), ±80) (load-point shift), target(v) the state-of-charge
    target less the kinetic-energy reserve; boost when T_in - MG > iceTorqueMax; the engine never
    below 0 (the MG then gives all of T_in); the torque reduction comes off the engine."""
    p = ctl.p
    t_in = out["driver.wheelTorqueDemand"] * ctl.ipw(gear)
    charge = min(max(p["hcu.socGain"] * (ctl.soc_target(inputs["vehicleSpeed"]) - inputs["soc"]), -80.0), 80.0)
    mg = -charge
    ice = t_in - mg
    if ice > inputs["iceTorqueMax"]:
        mg, ice = t_in - inputs["iceTorqueMax"], inputs["iceTorqueMax"]
    if ice < 0:
        mg, ice = t_in, 0.0
    return {"mgTorqueRequest": mg, "iceTorqueRequest": max(ice - inputs["torqueReductionRequest"], 0.0),
            "t_in": t_in, "charge": charge}


# (vehicle speed, gear, soc, target - vehicle speed, what)
CHARGE_CASES = {
    "generate-10ms": (10.0, 3, 0.57, 0.0, "soc below the target: the MG generates"),
    "generate-clamped": (20.0, 5, 0.45, 0.3, "far below: generating torque limited to 80 N·m"),
    "assist-20ms": (20.0, 5, 0.59, 0.3, "soc above the lowered target at 20 m/s: the MG assists"),
    "assist-clamped": (20.0, 5, 0.66, 0.3, "far above: assist limited to 80 N·m"),
    "assist-all": (20.0, 5, 0.66, 0.0, "assist wanted beyond the demand: the MG gives it all, engine 0"),
}


@pytest.mark.parametrize("case", list(CHARGE_CASES))
def test_hybrid_charge_sustaining(make_controller, case):
    """Hybrid mode (K0 locked) at a steady speed: the MG shifts the engine's load point towards
    the state-of-charge target (generating below it: MG < 0 and the engine above the demand;
    assisting above it), with the engine and MG adding up to the demand at the gearbox input
    (1e-9), over 30 steps."""
    v, gear, soc, dv, what = CHARGE_CASES[case]
    ctl = make_controller(f"charge-{case}")
    # The target is set in the first step (no target rate: the driver has no previous target).
    ctl.to_hybrid(v, gear, soc=soc, targetSpeed=v + dv)
    for k in range(30):
        out = ctl.step()
        assert out["hcu.mode"] == HYBRID, f"{what}: mode {out['hcu.mode']} at step {k}, expected 3"
        e = hybrid_expected(ctl, out, ctl.inputs, gear)
        for name in ("mgTorqueRequest", "iceTorqueRequest"):
            assert close(out[name], e[name]), (
                f"{what} (v {v} m/s, soc {soc}, target(v) {ctl.soc_target(v):.6f}, demand at the input "
                f"{e['t_in']:.4f} N·m), step {k}: {name} = {out[name]!r}, expected {e[name]!r}"
            )
        assert close(out["mgTorqueRequest"] + out["iceTorqueRequest"], e["t_in"]), (
            f"{what}: MG {out['mgTorqueRequest']:.6f} + engine {out['iceTorqueRequest']:.6f} N·m != input "
            f"demand {e['t_in']:.6f} N·m"
        )
        assert out["iceOn"] and out["k0SolenoidCurrent"] == ctl.p["hcu.k0Current"] and out["brakeTorqueRequest"] == 0.0
    mg, ice, t_in = out["mgTorqueRequest"], out["iceTorqueRequest"], e["t_in"]
    if case.startswith("generate"):
        assert mg < 0 and ice > t_in, f"{what}: MG {mg:.3f} N·m (expected < 0), engine {ice:.3f} > demand {t_in:.3f}"
    else:
        assert mg > 0 and ice < t_in, f"{what}: MG {mg:.3f} N·m (expected > 0), engine {ice:.3f} < demand {t_in:.3f}"
    if "clamped" in case:
        assert abs(mg) == 80.0, f"{what}: |MG| = {abs(mg)}, expected the 80 N·m limit"
    if case == "assist-all":
        assert ice == 0.0 and close(mg, t_in), f"{what}: engine {ice}, MG {mg} vs demand {t_in}"
    no_warnings(ctl)


@pytest.mark.parametrize("reserve", [None, 0.0, 0.7], ids=["default", "reserve-0", "reserve-0.7"])
def test_kinetic_energy_reserve_lowers_the_target_at_speed(make_controller, reserve):
    """The same state of charge 0.575 (below socTarget 0.6) at 5 m/s and at 20 m/s: the MG torque
    differs by socGain regenReserve 1/2 m (v2^2 - v1^2) / batteryEnergy (1e-9; 66.96 N·m with the
    defaults), i.e. the effective target is lower at speed; with the default reserve the MG
    even assists at 20 m/s although the state of charge is below socTarget."""
    values = {} if reserve is None else {"hcu.regenReserve": reserve}
    mg = {}
    for v, gear in ((5.0, 2), (20.0, 5)):
        ctl = make_controller(f"reserve-{v}", values)
        ctl.to_hybrid(v, gear, soc=0.575)
        out = ctl.step()
        assert out["hcu.mode"] == HYBRID
        mg[v] = out["mgTorqueRequest"]
    p = ctl.p
    expected = p["hcu.socGain"] * p["hcu.regenReserve"] * 0.5 * p["driver.massEstimate"] * (20.0**2 - 5.0**2) / p["hcu.batteryEnergy"]
    assert max(abs(m) for m in mg.values()) < 80, f"scenario: MG {mg}: the 80 N·m limit must not bind"
    assert close(mg[20.0] - mg[5.0], expected), (
        f"soc 0.575, regenReserve {p['hcu.regenReserve']}: MG {mg[5.0]:.6f} N·m at 5 m/s, {mg[20.0]:.6f} N·m at "
        f"20 m/s; difference {mg[20.0] - mg[5.0]:.6f}, expected {expected:.6f}"
    )
    if reserve is None:
        assert mg[5.0] < 0 < mg[20.0], f"default reserve: MG {mg[5.0]:.3f} at 5 m/s (< 0), {mg[20.0]:.3f} at 20 m/s (> 0)"


@pytest.mark.parametrize("ice_max", [60.0, 0.0])
def test_boost_beyond_the_engine_limit(make_controller, ice_max):
    """A demand at the gearbox input beyond iceTorqueMax: the engine at its limit, the MG adds
    the rest (within mgTorqueMax), whatever the state of charge (0.45: it would generate)."""
    ctl = make_controller("boost", {"iceTorqueMax": ice_max})
    ctl.to_hybrid(12.0, 3, soc=0.45, targetSpeed=12.5)
    out = ctl.step()
    t_in = out["driver.wheelTorqueDemand"] * ctl.ipw(3)
    assert ice_max + 40 < t_in < ice_max + LIMITS["mgTorqueMax"], f"scenario: demand {t_in:.1f} N·m"
    assert close(out["iceTorqueRequest"], ice_max) and close(out["mgTorqueRequest"], t_in - ice_max), (
        f"boost, demand {t_in:.4f} N·m, iceTorqueMax {ice_max}: engine {out['iceTorqueRequest']!r} (expected "
        f"{ice_max}), MG {out['mgTorqueRequest']!r} (expected {t_in - ice_max!r})"
    )


@pytest.mark.parametrize("soc", [0.45, 0.75])
def test_no_boost_leaves_the_engine_alone_at_full_load(make_controller, soc):
    """hcu.boost = false (the suite's performance tests without boost): the same demand beyond
    iceTorqueMax gives the engine its limit and the MG no drive torque: its charging torque at a
    low SOC (< 0), nothing at a high one (where the load-point shift would discharge)."""
    ice_max = 60.0
    ctl = make_controller(f"no-boost-{soc}", {"iceTorqueMax": ice_max, "hcu.boost": False})
    ctl.to_hybrid(12.0, 3, soc=soc, targetSpeed=12.5)
    out = ctl.step()
    t_in = out["driver.wheelTorqueDemand"] * ctl.ipw(3)
    assert t_in > ice_max + 40, f"scenario: demand {t_in:.1f} N·m"
    assert close(out["iceTorqueRequest"], ice_max), f"no boost: engine {out['iceTorqueRequest']!r}, expected {ice_max}"
    if soc < 0.5:
        assert out["mgTorqueRequest"] < 0, f"no boost, SOC {soc}: MG {out['mgTorqueRequest']!r} must keep charging"
    else:
        assert out["mgTorqueRequest"] == 0.0, f"no boost, SOC {soc}: MG {out['mgTorqueRequest']!r}, expected 0"


@pytest.mark.parametrize("reduction", [25.0, 1000.0])
def test_torque_reduction_comes_off_the_engine(make_controller, reduction):
    """torqueReductionRequest during a shift lowers the engine torque request by that much (to 0
    at most), the MG request unchanged: the same step from the same FMU state with and without
    the request."""
    ctl = make_controller("reduction")
    ctl.to_hybrid(12.0, 3, soc=0.55, targetSpeed=12.3)
    saved = ctl.save()
    base = ctl.step()
    ctl.restore(saved)
    red = ctl.step(torqueReductionRequest=reduction)
    assert base["driver.wheelTorqueDemand"] == red["driver.wheelTorqueDemand"], "the restored state differs"
    expected = max(base["iceTorqueRequest"] - reduction, 0.0)
    assert base["iceTorqueRequest"] > 25.0, f"scenario: engine request {base['iceTorqueRequest']:.2f} N·m"
    assert close(red["iceTorqueRequest"], expected) and red["mgTorqueRequest"] == base["mgTorqueRequest"], (
        f"torque reduction {reduction} N·m: engine {base['iceTorqueRequest']:.6f} -> {red['iceTorqueRequest']:.6f} "
        f"(expected {expected:.6f}), MG {base['mgTorqueRequest']:.6f} -> {red['mgTorqueRequest']:.6f} (unchanged)"
    )


def test_requests_respect_the_reported_limits(make_controller):
    """doc.html: "The controller respects the limits the plant reports (iceTorqueMax,
    mgTorqueMax, mgTorqueMin)". Demands beyond engine + MG together: in the launch (the MG at
    its limit, the engine reaction z T_MG above iceTorqueMax) and in hybrid boost with the MG
    saturated, the requests must stay within [mgTorqueMin, mgTorqueMax] and <= iceTorqueMax;
    in the launch the MG's reaction on the engine, z T_MG, must be within iceTorqueMax too (the
    engine has to carry it, or it is pulled down and stalls: test_controller_cycle.py).

    Launch: iceTorqueMax 230 N·m is the default engine's full load at launchIceSpeed (1000 rpm,
    ice.fullLoad.torque[3]), 150 and 89 N·m what it has just after firing; targets 1 .. 5 m/s
    ahead ask for up to 7.5 kN·m at the wheels (T_carrier / (1 + z) up to 175 N·m); the engine
    0, 10 or 40 rad/s below launchIceSpeed. Each case from the same FMU state."""
    problems = []
    ctl = make_controller("limits-launch")
    L = ctl.p["hcu.launchIceSpeed"]
    ctl.to_launch(5.0)  # target = vehicle speed = 5 m/s; then the vehicle set behind the target
    saved = ctl.save()
    n = 0
    for ice_max in (230.0, 150.0, 89.0):
        for ahead in (1.0, 3.0, 5.0):
            for sag in (0.0, 10.0, 40.0):
                ctl.restore(saved)
                out = ctl.step(iceTorqueMax=ice_max, vehicleSpeed=5.0 - ahead, iceSpeed=L - sag,
                               mgSpeed=-Z * (L - sag))
                assert out["hcu.mode"] == LAUNCH
                what = f"launch, iceTorqueMax {ice_max}, target {ahead} m/s ahead, engine {sag} rad/s below launch speed"
                problems += check_limits(what, out, ctl.inputs)
                if Z * out["mgTorqueRequest"] > ice_max:
                    problems.append(f"{what}: MG {out['mgTorqueRequest']:.2f} N·m, reaction on the engine "
                                    f"z T_MG = {Z * out['mgTorqueRequest']:.2f} N·m > iceTorqueMax {ice_max}")
                n += 1
    # Hybrid boost with the MG saturated.
    ctl = make_controller("limits-boost", {"iceTorqueMax": 60.0, "mgTorqueMax": 40.0})
    ctl.to_hybrid(12.0, 3, soc=0.5, targetSpeed=12.5)
    out = ctl.step()
    problems += check_limits("hybrid boost, MG saturated", out, ctl.inputs)
    assert not problems, f"{len(problems)} of {n + 1} cases:\n" + "\n".join(problems)


def check_limits(what: str, out: dict, inputs: dict) -> list[str]:
    t_in_info = f"wheel demand {out['driver.wheelTorqueDemand']:.1f} N·m"
    bad = []
    if out["iceTorqueRequest"] > inputs["iceTorqueMax"]:
        bad.append(f"{what} ({t_in_info}): iceTorqueRequest {out['iceTorqueRequest']:.2f} N·m > iceTorqueMax "
                   f"{inputs['iceTorqueMax']:.2f} (MG request {out['mgTorqueRequest']:.2f})")
    if not inputs["mgTorqueMin"] <= out["mgTorqueRequest"] <= inputs["mgTorqueMax"]:
        bad.append(f"{what}: mgTorqueRequest {out['mgTorqueRequest']:.2f} outside [{inputs['mgTorqueMin']}, "
                   f"{inputs['mgTorqueMax']}]")
    return bad


# --------------------------------------------------------------------------------------------
# Regenerative braking


# (vehicle speed, gear, target - speed, mgTorqueMin, expect regen)
REGEN_CASES = {
    "light": (12.0, 3, -0.15, -240.0, True),
    "hard": (12.0, 3, -2.0, -240.0, True),
    "hard-mg-derated": (12.0, 3, -1.0, -50.0, True),
    "above-regen-speed-min": (1.6, 2, -0.5, -240.0, True),
    "at-regen-speed-min": (1.5, 2, -0.5, -240.0, False),
    "below-regen-speed-min": (1.2, 2, -0.5, -240.0, False),
}


@pytest.mark.parametrize("mode", [HYBRID, ELECTRIC], ids=["hybrid", "electric"])
@pytest.mark.parametrize("case", list(REGEN_CASES))
def test_regenerative_braking_blended_with_friction_brakes(make_controller, case, mode):
    """A negative demand with K0 locked: fuel cut (iceTorqueRequest < 0), MG = max(T_in,
    mgTorqueMin) above hcu.regenSpeedMin (strictly; at and below it 0), the friction brakes take
    the rest: -T_MG ratio finalDrive + brake = -wheel demand (1e-9 relative, the blend closes),
    brake >= 0. In hybrid (soc 0.5) and electric mode (soc 0.62, engine off)."""
    v, gear, dv, mg_min, regen = REGEN_CASES[case]
    ctl = make_controller(f"regen-{case}", {"mgTorqueMin": mg_min})
    # Launch and hybrid with the vehicle 0.1 m/s below the target (a light positive demand),
    # the engine side at 150 rad/s; one more step (electric with soc 0.62); then the vehicle
    # speed set 'dv' above the target: a negative demand without a target rate.
    soc = 0.62 if mode == ELECTRIC else 0.5
    ctl.to_hybrid(v, gear, ice_speed=150.0, soc=soc, targetSpeed=v + dv, vehicleSpeed=v + dv - 0.1)
    out = ctl.step()
    assert out["hcu.mode"] == mode, f"scenario: mode {out['hcu.mode']}, expected {mode}\n{ctl.log()}"
    out = ctl.step(vehicleSpeed=v)
    wt = out["driver.wheelTorqueDemand"]
    assert wt < 0 and out["hcu.mode"] == mode, f"scenario: demand {wt} N·m, mode {out['hcu.mode']}"
    t_in = wt * ctl.ipw(gear)
    mg_exp = max(t_in, mg_min) if regen else 0.0
    mg, brake, ice = out["mgTorqueRequest"], out["brakeTorqueRequest"], out["iceTorqueRequest"]
    mg_wheel = mg / ctl.ipw(gear)
    assert ice < 0, f"{case}: iceTorqueRequest {ice} while braking (expected < 0: fuel cut)"
    assert close(mg, mg_exp), (
        f"{case}: v {v} m/s, demand {wt:.4f} N·m at the wheel ({t_in:.4f} at the input), mgTorqueMin {mg_min}: "
        f"MG {mg!r}, expected {mg_exp!r}"
    )
    assert brake >= 0 and abs(-mg_wheel + brake - (-wt)) <= 1e-9 * abs(wt), (
        f"{case}: blend does not close: MG at the wheel {-mg_wheel:.6f} + brake {brake:.6f} = "
        f"{-mg_wheel + brake:.6f} N·m, wheel demand {-wt:.6f} N·m"
    )
    if case == "light":
        assert brake <= 1e-9 * abs(wt), f"light braking within the MG's reach: brake {brake} (expected 0)"
    if not regen:
        assert close(brake, -wt), f"{case}: friction brakes only: brake {brake}, demand {-wt}"
    assert out["k0SolenoidCurrent"] == ctl.p["hcu.k0Current"] and out["iceOn"] == (mode == HYBRID)


# --------------------------------------------------------------------------------------------
# 4: electric


def to_electric(ctl, v=10.0, gear=3, soc=0.62, ice_speed=None) -> dict:
    ctl.to_hybrid(v, gear, soc=soc, ice_speed=ice_speed)
    out = ctl.step()
    ctl.expect_mode(out, ELECTRIC, f"hybrid at {v} m/s, soc {soc}, road load")
    return out


def test_electric_drives_with_the_mg_alone(make_controller):
    """soc 0.62 > hcu.electricSocThreshold, road load at 10 m/s (2.8 kW), K0 locked: mode 4,
    engine off (iceOn false, no torque request), K0 kept closed, and the MG gives the demand plus
    the engine drag estimate 15 N·m + 0.03 N·m·s/rad * iceSpeed (1e-9), at two engine speeds."""
    ctl = make_controller("electric")
    to_electric(ctl)
    for w in (ctl.input_speed(10.0, 3), 250.0):
        out = ctl.step(iceSpeed=w, mgSpeed=w)
        t_in = out["driver.wheelTorqueDemand"] * ctl.ipw(3)
        drag = ENGINE_DRAG[0] + ENGINE_DRAG[1] * w
        assert out["hcu.mode"] == ELECTRIC
        assert close(out["mgTorqueRequest"], t_in + drag), (
            f"electric at iceSpeed {w:.2f} rad/s: MG {out['mgTorqueRequest']!r}, expected demand {t_in:.6f} + "
            f"drag {drag:.6f} = {t_in + drag!r} N·m"
        )
        state = (out["iceOn"], out["iceTorqueRequest"], out["k0SolenoidCurrent"], out["brakeTorqueRequest"],
                 out["transmissionLock"])
        assert state == (False, 0.0, ctl.p["hcu.k0Current"], 0.0, False), (
            f"electric: (iceOn, iceTorqueRequest, k0SolenoidCurrent, brake, lock) = {state}"
        )


# scenario -> (vehicle speed, soc, target - speed, extra inputs); all would be electric but one
NOT_ELECTRIC = {
    "soc-at-threshold": (10.0, 0.58, 0.0, {}),
    "speed-above-limit": (16.8, 0.62, 0.0, {}),
    "power-above-limit": (10.0, 0.62, 0.3, {}),
    "mg-too-weak": (10.0, 0.62, 0.0, {"mgTorqueMax": 30.0}),
}


@pytest.mark.parametrize("case", list(NOT_ELECTRIC))
def test_electric_entry_conditions(make_controller, case):
    """Electric only with soc > electricSocThreshold (strictly), vehicle speed < electricSpeedLimit,
    wheel power < electricPowerLimit and demand + drag within mgTorqueMax: each case breaks one
    condition and must stay hybrid for 20 steps."""
    v, soc, dv, extra = NOT_ELECTRIC[case]
    ctl = make_controller(f"not-electric-{case}", extra)
    ctl.to_hybrid(v, 3, soc=soc, targetSpeed=v + dv)
    for k in range(20):
        out = ctl.step()
        assert out["hcu.mode"] == HYBRID, (
            f"{case}: mode {out['hcu.mode']} at step {k}, expected 3 (wheel power "
            f"{out['driver.wheelTorqueDemand'] * v / ctl.p['driver.wheelRadius']:.0f} W)"
        )
    if case == "power-above-limit":
        power = out["driver.wheelTorqueDemand"] * v / ctl.p["driver.wheelRadius"]
        assert power > ctl.p["hcu.electricPowerLimit"], f"scenario: {power:.0f} W"


# scenario -> (inputs, stays electric)
ELECTRIC_EXIT = {
    "soc-0.565-stays": ({"soc": 0.565}, True),
    "soc-0.559-leaves": ({"soc": 0.559}, False),
    "speed-18-stays": ({"vehicleSpeed": 18.0}, True),
    "speed-20.1-leaves": ({"vehicleSpeed": 20.1}, False),
}


@pytest.mark.parametrize("case", list(ELECTRIC_EXIT))
def test_electric_exit_hysteresis(make_controller, case):
    """Back to hybrid only beyond the widened limits (doc.html "hysteresis on the way back":
    soc margin 0.02, speed and power x 1.2): soc 0.565 and 18 m/s stay electric, 0.559 and
    20.1 m/s (> 1.2 x 16.7) go back to hybrid. (The vehicle speed is set above the 10 m/s
    target: a braking demand, so no power limit interferes.)"""
    inputs, stays = ELECTRIC_EXIT[case]
    ctl = make_controller(f"electric-exit-{case}")
    to_electric(ctl)
    ctl.step(**inputs)
    out = ctl.step()
    expected = ELECTRIC if stays else HYBRID
    assert out["hcu.mode"] == expected, f"electric, {inputs}: mode {out['hcu.mode']}, expected {expected}"


# --------------------------------------------------------------------------------------------
# 5: stopping


def test_stopping_opens_k0_then_stops(make_controller):
    """Hybrid in 1st gear at 4 m/s, then braking at 2 m/s2 (target 0.5 m/s below the speed): the
    step the engine (locked to the gearbox input) first starts below hcu.k0OpenSpeed the mode is
    5 - K0 current 0, engine on and idling, no engine or MG torque, the brakes take the demand,
    first gear; at target 0 and vehicle speed below hcu.stopSpeed mode 0 (engine off, lock)."""
    ctl = make_controller("stopping")
    ctl.to_hybrid(4.0, 1, soc=0.5)
    w_open = ctl.p["hcu.k0OpenSpeed"]
    v, mode_switch = 4.0, None
    for k in range(200):
        v -= 0.02
        w = ctl.input_speed(v, 1) if mode_switch is None else 83.8
        out = ctl.step(vehicleSpeed=v, targetSpeed=max(v - 0.5, 0.0), iceSpeed=w,
                       mgSpeed=ctl.input_speed(v, 1), gearboxInputSpeed=ctl.input_speed(v, 1),
                       k0Locked=mode_switch is None)
        assert out["driver.wheelTorqueDemand"] <= 0, "scenario: braking"
        if mode_switch is None:
            expected = STOPPING if w < w_open else HYBRID
            assert out["hcu.mode"] == expected, (
                f"braking in 1st gear, engine {w:.3f} rad/s (k0OpenSpeed {w_open}): mode {out['hcu.mode']}, "
                f"expected {expected}"
            )
            if expected == STOPPING:
                mode_switch = v
        if mode_switch is not None:
            if v < ctl.p["hcu.stopSpeed"] and ctl.inputs["targetSpeed"] < ctl.p["driver.standstillSpeed"]:
                break
            state = {k2: out[k2] for k2 in ("hcu.mode", "k0SolenoidCurrent", "iceOn", "iceTorqueRequest",
                                            "mgTorqueRequest", "gearDemand", "transmissionLock")}
            assert state == {"hcu.mode": STOPPING, "k0SolenoidCurrent": 0.0, "iceOn": True, "iceTorqueRequest": 0.0,
                             "mgTorqueRequest": 0.0, "gearDemand": 1, "transmissionLock": False}, (
                f"stopping at {v:.2f} m/s: {state}"
            )
            assert close(out["brakeTorqueRequest"], -out["driver.wheelTorqueDemand"]), (
                f"stopping: brake {out['brakeTorqueRequest']}, demand {out['driver.wheelTorqueDemand']}"
            )
    assert mode_switch is not None, "never entered mode 5"
    assert out["hcu.mode"] == STOPPED and not out["iceOn"] and out["transmissionLock"], (
        f"stopped at {v:.2f} m/s with target 0: mode {out['hcu.mode']}, iceOn {out['iceOn']}, lock "
        f"{out['transmissionLock']} (expected 0, false, true)"
    )
    assert close(out["brakeTorqueRequest"], ctl.p["hcu.brakeHoldTorque"])


@pytest.mark.parametrize("running, expected", [(True, LAUNCH), (False, STARTING)], ids=["engine-running", "engine-off"])
def test_stopping_relaunches_on_demand(make_controller, running, expected):
    """In mode 5 a positive demand (the target rises again before the stop) launches again:
    mode 2 with the engine running, mode 1 (crank) without."""
    ctl = make_controller("relaunch-from-stopping")
    ctl.to_hybrid(2.0, 1, soc=0.5, ice_speed=200.0)
    out = ctl.step(iceSpeed=80.0, targetSpeed=1.5)
    assert out["hcu.mode"] == STOPPING, f"scenario: mode {out['hcu.mode']}"
    out = ctl.step(targetSpeed=2.5, iceRunning=running)
    assert out["driver.wheelTorqueDemand"] > 0 and out["hcu.mode"] == expected, (
        f"stopping, positive demand, iceRunning {running}: mode {out['hcu.mode']}, expected {expected}"
    )


# case -> (gear, engine speed, target - speed)
NOT_STOPPING = {
    "second-gear": (2, 80.0, -0.5),
    "engine-at-open-speed": (1, None, -0.5),
    "positive-demand": (1, 80.0, 0.3),
}


@pytest.mark.parametrize("case", list(NOT_STOPPING))
def test_stopping_needs_first_gear_low_engine_speed_and_no_demand(make_controller, case):
    """Mode 5 only in (or below) 1st gear, with the engine below hcu.k0OpenSpeed (strictly) and
    no positive demand: each case breaks one condition and stays hybrid."""
    gear, w, dv = NOT_STOPPING[case]
    ctl = make_controller(f"not-stopping-{case}")
    ctl.to_hybrid(3.0, gear, soc=0.5, ice_speed=200.0)
    w = ctl.p["hcu.k0OpenSpeed"] if w is None else w
    out = ctl.step(iceSpeed=w, targetSpeed=3.0 + dv)
    assert out["hcu.mode"] == HYBRID, (
        f"{case}: gear {gear}, engine {w} rad/s, demand {out['driver.wheelTorqueDemand']:.1f} N·m: mode "
        f"{out['hcu.mode']}, expected 3"
    )
