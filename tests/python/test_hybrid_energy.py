"""Energy balance of the HybridVehicle over a scripted drive (about 65 s of simulated time at
a 1 ms communication step): ICE start by the MG with the transmission locked, geared-neutral
launch, K0 lock-up, full-load acceleration with MG boost through the upshifts 1-2-3-4, cruise,
regenerative braking with the engine off (fuel cut, dragged), an engine restart while moving
(second start), friction braking with regeneration and the downshifts 4-3-2-1, K0 release and
start-stop at standstill.

energy.balanceError = fuel + battery - road - brake - all losses - (stored - stored at start);
it must stay below 1 % of fuel + battery, and it is recomputed here from the individual
energy.* outputs.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import format_log
from test_hybrid_support import (  # noqa: F401 (fixtures)
    CRANK_TORQUE,
    HybridLoop,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    input_pgs_ratio,
    new_hybrid,
    parameter_values,
)

H = 1e-3

SINKS = ["road", "brake", "iceLoss", "iceFriction", "mgLoss", "batteryLoss", "auxiliary",
         "clutchLoss", "gearLoss", "dmfLoss", "tyreLoss"]
#: Accounts that only grow (every one is a dissipation or a one-way flow; the road on a flat
#: road is rolling resistance + aerodynamic drag).
MONOTONIC = ["fuel", "road", "brake", "iceLoss", "iceFriction", "mgLoss", "batteryLoss", "auxiliary",
             "clutchLoss", "gearLoss", "tyreLoss"]


class DriveScript:
    """The driver and the hybrid controller, open loop over time and phases. Called before
    every 1 ms step with the loop (outputs of the last point); returns the inputs."""

    def __init__(self, p: dict):
        self.p = p
        self.z = input_pgs_ratio(p)
        self.c_k0 = p["k0.dragCoefficient"]
        self.phase = "crank"
        self.t_phase = 0.0
        self.gear = 1
        self.log: list[tuple[float, str, dict]] = []

    def enter(self, lp: HybridLoop, phase: str) -> None:
        self.phase = phase
        self.t_phase = lp.t
        self.log.append((lp.t, phase, dict(lp.last)))

    def __call__(self, lp: HybridLoop) -> dict:
        o, t = lp.last, lp.t
        w_e, w_mg, w_in, v = o["iceSpeed"], o["mgSpeed"], o["gearboxInputSpeed"], o["vehicleSpeed"]
        red = o["torqueReductionRequest"]
        dt = t - self.t_phase
        ph = self.phase
        u: dict = {}
        if ph == "crank":  # ICE start with the transmission locked
            u = {"transmissionLock": True, "iceOn": True,
                 "mgTorqueRequest": 0.0 if o["iceRunning"] else CRANK_TORQUE}
            if dt >= 3.0:
                self.enter(lp, "geared-neutral")
        elif ph == "geared-neutral":  # lock released, gear 1, MG cancels the K0 drag
            u = {"transmissionLock": False, "gearDemand": 1,
                 "mgTorqueRequest": -self.c_k0 * (w_e - w_mg)}
            if dt >= 1.0:
                self.enter(lp, "launch")
        elif ph == "launch":  # MG drives the carrier, engine holds its speed
            t_mg = min(40.0, 40.0 * dt / 0.5)
            u = {"mgTorqueRequest": t_mg, "iceTorqueRequest": max(0.0, self.z * t_mg + 8.0 * (100.0 - w_e))}
            if abs(w_mg - w_e) < 8.0:
                self.enter(lp, "lock-up")
        elif ph == "lock-up":  # K0 closes when sun and ring meet
            u = {"k0SolenoidCurrent": 1.0, "mgTorqueRequest": 20.0, "iceTorqueRequest": 60.0}
            if o["k0Locked"] and dt > 0.05:
                self.enter(lp, "boost")
        elif ph == "boost":  # full load + MG boost, upshifts at 260 rad/s
            if w_in > 260.0 and self.gear < 4 and not o["shiftActive"]:
                self.gear += 1
            u = {"gearDemand": self.gear, "mgTorqueRequest": 60.0, "iceTorqueRequest": 200.0 - red}
            if self.gear == 4 and not o["shiftActive"] and o["gear"] == 4 and w_in > 200.0:
                self.enter(lp, "cruise")
        elif ph == "cruise":
            u = {"mgTorqueRequest": 0.0, "iceTorqueRequest": 55.0}
            if dt >= 20.0:
                self.enter(lp, "regen")
        elif ph == "regen":  # ICE off (fuel cut, dragged through K0), MG generates
            u = {"iceOn": False, "iceTorqueRequest": 0.0, "mgTorqueRequest": -120.0}
            if dt >= 10.0:
                self.enter(lp, "restart")
        elif ph == "restart":  # iceOn again: the dragged engine fires (second start); load-point shift
            u = {"iceOn": True, "iceTorqueRequest": 130.0, "mgTorqueRequest": -30.0}
            if dt >= 12.0:
                self.enter(lp, "brake")
        elif ph == "brake":  # friction brakes + regeneration, downshifts at 120 rad/s
            if w_in < 120.0 and self.gear > 1 and not o["shiftActive"]:
                self.gear -= 1
            u = {"iceOn": False, "iceTorqueRequest": 0.0, "mgTorqueRequest": -60.0,
                 "brakeTorqueRequest": 2500.0, "gearDemand": self.gear}
            if v < 3.0:  # K0 open before the engine side comes down to low speed
                u.update(k0SolenoidCurrent=0.0, mgTorqueRequest=0.0)
            if v < 1e-3:
                self.enter(lp, "standstill")
        elif ph == "standstill":  # start-stop: engine off, held on the brakes
            u = {"iceOn": False, "brakeTorqueRequest": 500.0, "mgTorqueRequest": 0.0, "k0SolenoidCurrent": 0.0}
            if dt >= 4.0:
                self.enter(lp, "end")
        return u


@pytest.fixture(scope="module")
def drive(hybrid_unzipdir, hybrid_md):
    p = parameter_values(hybrid_md)
    inst = new_hybrid(hybrid_unzipdir, hybrid_md, "energy-drive",
                      values={"transmissionLock": True, "iceOn": True})
    try:
        loop = HybridLoop(inst)
        script = DriveScript(p)
        finished = loop.run_until(lambda lp: script.phase == "end", H, 120.0, script)
        r = loop.result()
        return dict(r=r, p=p, script=script, finished=finished, log=list(inst.log))
    finally:
        inst.free()


def energies(r, k=-1) -> dict:
    return {n[len("energy."):]: r[n][k] for n in r if n.startswith("energy.")}


def test_print_energy_figures(drive, capsys):
    r, script = drive["r"], drive["script"]
    e = energies(r)
    lines = [f"scripted drive: {r['time'][-1]:.1f} s, {r['distance'][-1]:.0f} m, top speed "
             f"{r['vehicleSpeed'].max() * 3.6:.1f} km/h, {r['iceStarts'][-1]} engine starts, "
             f"fuel {r['fuelMass'][-1] * 1000:.1f} g, soc {r['soc'][0]:.4f} -> {r['soc'][-1]:.4f}"]
    for t, phase, o in script.log:
        lines.append(f"  t = {t:6.2f} s  {phase:15s} v {o['vehicleSpeed']:6.2f} m/s  gear {o['gear']}  "
                     f"ICE {o['iceSpeed']:6.1f}  MG {o['mgSpeed']:7.1f} rad/s  soc {o['soc']:.4f}")
    for k, v in e.items():
        lines.append(f"  energy.{k:13s} {v / 1000:12.3f} kJ")
    lines.append(f"  |balanceError| / (fuel + battery) = {abs(e['balanceError']) / (e['fuel'] + e['battery']):.3g}")
    with capsys.disabled():
        print("\n" + "\n".join(lines))


def test_drive_covers_the_functions(drive):
    """The script did what it claims (otherwise the balance would be checked on less)."""
    r, script, log = drive["r"], drive["script"], drive["log"]
    assert drive["finished"], f"the script did not finish within 120 s: stuck in phase {script.phase}"
    assert not any(m.status > 1 for m in log), format_log([m for m in log if m.status > 1])
    phases = [ph for _, ph, _ in script.log]
    assert phases == ["geared-neutral", "launch", "lock-up", "boost", "cruise", "regen", "restart",
                      "brake", "standstill", "end"], phases
    assert r["iceStarts"][-1] == 2, f"engine starts: {r['iceStarts'][-1]} (expected 2: locked crank + restart)"
    gears = r["gear"]
    assert {1, 2, 3, 4} <= set(gears.tolist()), f"gears engaged: {sorted(set(gears.tolist()))}"
    changes = [(int(a), int(b)) for a, b in zip(gears[:-1], gears[1:]) if a != b and a > 0 and b > 0]
    assert any(b < a for a, b in changes) and any(b > a for a, b in changes), f"shifts seen: {changes}"
    moving_locked = r["k0Locked"] & (r["vehicleSpeed"] > 1.0)
    assert (moving_locked & (r["mgTorque"] > 50.0)).any(), "no boost (MG > 50 N·m with K0 locked while moving)"
    t_phase = {ph: t for t, ph, _ in script.log}
    sel = (r["time"] >= t_phase["regen"]) & (r["time"] <= t_phase["restart"])
    assert r["soc"][sel][-1] > r["soc"][sel][0] + 0.01, "regeneration did not raise soc by 1 %"
    assert r["energy.brake"][-1] > 50e3, f"friction braking work only {r['energy.brake'][-1]:.0f} J"
    assert r["energy.clutchLoss"][-1] > 0
    assert abs(r["vehicleSpeed"][-1]) < 1e-3 and not r["iceRunning"][-1] and r["fuelMassFlow"][-1] == 0.0, (
        "the drive must end at rest with the engine off (start-stop)"
    )


def test_balance_error_below_one_percent(drive):
    r = drive["r"]
    e = energies(r)
    supplied = e["fuel"] + e["battery"]
    assert supplied > 1e5, f"fuel + battery only {supplied:.0f} J"
    assert abs(e["balanceError"]) < 0.01 * supplied, (
        f"|energy.balanceError| {abs(e['balanceError']):.3f} J vs 1 % of fuel + battery "
        f"({supplied:.0f} J)"
    )
    # along the whole drive as well, against the energy supplied by then (with a floor of 1 kJ
    # for the first instants)
    bal = np.abs(r["energy.balanceError"])
    supplied_k = np.maximum(r["energy.fuel"] + r["energy.battery"], 1e3)
    worst = int(np.argmax(bal / supplied_k))
    assert (bal < 0.01 * supplied_k).all(), (
        f"balance error {bal[worst]:.3f} J at t = {r['time'][worst]:.3f} s, fuel + battery then "
        f"{supplied_k[worst]:.0f} J"
    )


def test_balance_error_recomputed_from_the_accounts(drive):
    """fuel + battery - Σ sinks - (stored - stored(0)) from the individual outputs equals
    energy.balanceError at every point (1e-9 of fuel + |battery|: rounding only)."""
    r = drive["r"]
    sinks = sum(r["energy." + n] for n in SINKS)
    recomputed = r["energy.fuel"] + r["energy.battery"] - sinks - (r["energy.stored"] - r["energy.stored"][0])
    scale = r["energy.fuel"][-1] + np.abs(r["energy.battery"]).max()
    diff = np.abs(recomputed - r["energy.balanceError"])
    k = int(np.argmax(diff))
    assert diff.max() < 1e-9 * scale, (
        f"recomputed balance {recomputed[k]:.6f} J vs energy.balanceError {r['energy.balanceError'][k]:.6f} J "
        f"at t = {r['time'][k]:.3f} s"
    )
    assert abs(recomputed[-1]) < 0.01 * (r["energy.fuel"][-1] + r["energy.battery"][-1])


@pytest.mark.parametrize("account", MONOTONIC)
def test_losses_never_decrease(drive, account):
    """Dissipations and one-way flows never decrease (1e-9 J of rounding per step)."""
    x = drive["r"]["energy." + account]
    d = np.diff(x)
    k = int(np.argmin(d))
    assert (x >= -1e-9).all() and d.min() > -1e-9, (
        f"energy.{account} decreases by {-d.min():.3g} J at t = {drive['r']['time'][k + 1]:.3f} s"
    )


def test_dmf_loss_and_stored_energy_non_negative(drive):
    r = drive["r"]
    assert r["energy.dmfLoss"].min() > -1e-6, f"energy.dmfLoss down to {r['energy.dmfLoss'].min():.3g} J"
    assert r["energy.stored"].min() >= 0.0


def test_accounts_agree_with_the_flows(drive):
    """Independent flows: fuel mass x heating value = energy.fuel; Σ batteryPower h (terminal
    energy, 1 ms steps = one internal step each) = energy.battery - energy.batteryLoss; Σ
    auxiliary power = energy.auxiliary; Δsoc = -Σ I h / capacity (1e-6 relative)."""
    r, p = drive["r"], drive["p"]
    lhv = p["ice.fuelHeatingValue"]
    assert abs(r["fuelMass"][-1] * lhv - r["energy.fuel"][-1]) < 1e-9 * r["energy.fuel"][-1], (
        f"fuelMass x LHV {r['fuelMass'][-1] * lhv:.3f} J vs energy.fuel {r['energy.fuel'][-1]:.3f} J"
    )
    h = np.diff(r["time"])
    terminal = np.sum(r["batteryPower"][1:] * h)
    chem_minus_loss = r["energy.battery"][-1] - r["energy.batteryLoss"][-1]
    scale = np.sum(np.abs(r["batteryPower"][1:]) * h)
    assert abs(terminal - chem_minus_loss) < 1e-6 * scale, (
        f"Σ batteryPower h = {terminal:.3f} J vs energy.battery - energy.batteryLoss = {chem_minus_loss:.3f} J"
    )
    aux = p["battery.auxiliaryPower"] * (r["time"][-1] - r["time"][0])
    assert abs(r["energy.auxiliary"][-1] - aux) < 1e-6 * aux
    d_soc = r["soc"][-1] - r["soc"][0]
    from_current = -np.sum(r["batteryCurrent"][1:] * h) / p["battery.capacity"]
    assert abs(d_soc - from_current) < 1e-6 * np.sum(np.abs(r["batteryCurrent"][1:]) * h) / p["battery.capacity"], (
        f"Δsoc {d_soc:.8f} vs -Σ I h / capacity {from_current:.8f}"
    )
