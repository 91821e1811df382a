"""The shift calibration workbench (tools/shiftcal; issue 11, sections 3 and 4).

* Case generation: the shift map holds the four shift types x every single-step pair and the
  one-element skips x loads x speeds, each in its direction, with no duplicates.
* Objective: the shift cost at the targets is exactly 3 (each normalized term 1), each hard
  failure adds the penalty, the Pareto front of a known point set.
* Model description: the search space comes from the FMU's tunable parameters (bounds inside
  their declared ranges, the metric-defining parameters never searched) and the HybridVehicle
  -> Gearbox name mapping hits a Gearbox parameter of the same range for every one of them.
* Rig: a replayed shift gives the same metrics twice, and a tunable parameter set before the
  replay takes effect (the torque phase lasts the set time).
* JSON round trip: the written calibration is accepted by both FMUs as start values and read
  back unchanged; an out-of-range value is refused.
* Search: a seeded run on a LocalCluster of 2 workers lowers the objective of a deliberately
  bad start calibration by at least 30 %, and gives the same trials as the same run without
  Dask (reproducible whatever the worker count).
"""

from __future__ import annotations

import json
import math
import sys

import pytest

from conftest import PROJECT_ROOT, require_fmu

sys.path.insert(0, str(PROJECT_ROOT / "tools"))

from shiftcal import calibrate, cases, model, objective  # noqa: E402
from shiftcal.cases import ShiftCase, ShiftKind  # noqa: E402
from shiftcal.rig import FmuSession, HybridRig  # noqa: E402

#: A start calibration that is bad in the parameters that matter for the closed-loop shift
#: control: a speed controller with a fifth of its default gain and no look-ahead (the valve and
#: piston lag make it overshoot: harsh jerk), an inertia-phase trajectory three times the
#: default, a fill pulse over-long for fill detection (0.038 s against 0.033 s: the piston
#: arrives on the plates with too much pressure), a long torque phase and end ramp. It has no
#: hard failure (no tie-up, one lock each, all complete): the search must lower the cost terms.
BAD_START = {
    "gearbox.shift.slipControlGain": 1.0,
    "gearbox.shift.slipControlLookAhead": 0.0,
    "gearbox.shift.inertiaPhaseTime": 0.8,
    "gearbox.shift.fillPulseTime": 0.038,
    "gearbox.shift.torquePhaseTime": 0.6,
    "gearbox.shift.endTime": 0.4,
}


@pytest.fixture(scope="module")
def hv_fmu():
    return require_fmu("HybridVehicle")


@pytest.fixture(scope="module")
def hv_info(hv_fmu):
    return model.ModelInfo(hv_fmu)


@pytest.fixture(scope="module")
def vehicle_params():
    return json.loads((PROJECT_ROOT / "data/vehicles/default-suv.json").read_text())["parameters"]


# ----------------------------------------------------------------------------------------------
# cases


def test_shift_map_cases_cover_the_issue_map(hv_fmu):
    all_cases = cases.shift_map_cases()
    assert len(all_cases) == 4 * 8 * len(cases.LOADS) * len(cases.SPEED_LEVELS_RPM) == 480
    assert len({c.key for c in all_cases}) == len(all_cases)
    for kind in ShiftKind:
        pairs = {(c.from_gear, c.to_gear) for c in all_cases if c.kind is kind}
        singles = {(g, g + 1) for g in range(1, 6)}
        skips = {(2, 4), (3, 5), (4, 6)}
        expected = singles | skips
        if not kind.upshift:
            expected = {(b, a) for a, b in expected}
        assert pairs == expected, kind
    assert {c.load for c in all_cases} == {0.0, 0.25, 0.5, 0.75, 1.0}
    # Every pair stays below the engine's speed limit (ice.maxSpeed, 6500 rpm) with a margin
    # at the high level in the lower gear, with the FMU's own ratios.
    rig = HybridRig(hv_fmu)
    ratios = dict(rig.ratios)
    rig.close()
    for c in all_cases:
        low_gear = min(c.from_gear, c.to_gear)
        rpm = c.engine_rpm_in_higher_gear * ratios[low_gear] / ratios[c.higher_gear]
        assert rpm < 6000.0, c.key


def test_shift_case_refuses_inconsistent_cases():
    with pytest.raises(ValueError):
        ShiftCase(ShiftKind.POWER_ON_UP, 3, 2, 0.5, "low")
    with pytest.raises(ValueError):
        ShiftCase(ShiftKind.COAST_DOWN, 3, 2, 1.5, "low")
    with pytest.raises(ValueError):
        ShiftCase(ShiftKind.COAST_DOWN, 3, 2, 0.5, "fast")
    c = ShiftCase(ShiftKind.COAST_DOWN, 5, 3, 0.25, "high")
    assert ShiftCase.from_dict(c.as_dict()) == c


def test_chosen_cases_load_from_json(tmp_path):
    chosen = [cases.CALIBRATION_POINTS[6], cases.CALIBRATION_POINTS[0]]
    path = tmp_path / "cases.json"
    path.write_text(json.dumps([c.as_dict() for c in chosen]))
    assert cases.load_cases(str(path)) == chosen
    assert len(cases.load_cases("map")) == 480
    path.write_text(json.dumps([{"kind": "power-on upshift", "from_gear": 2, "to_gear": 1,
                                 "load": 0.5, "speed": "low"}]))
    with pytest.raises(ValueError, match="not valid"):
        cases.load_cases(str(path))


# ----------------------------------------------------------------------------------------------
# objective


def _metrics(**kw) -> dict:
    m = {"lastShiftDuration": 1.0, "lastShiftPeakJerk": 10.0, "lastShiftFlare": 200.0 / objective.RPM,
         "lastShiftTieUp": False, "lastShiftVdv": 0.5, "locks": 1, "completed": True}
    m.update(kw)
    return m


def test_shift_cost_is_one_per_term_at_the_targets_and_penalizes_failures():
    assert objective.shift_cost(_metrics()) == pytest.approx(3.0, rel=1e-12)
    assert objective.shift_cost(_metrics(lastShiftDuration=2.0)) == pytest.approx(6.0, rel=1e-12)
    assert objective.shift_cost(_metrics(lastShiftTieUp=True)) == pytest.approx(3.0 + objective.PENALTY)
    assert objective.shift_cost(_metrics(locks=2)) == pytest.approx(3.0 + objective.PENALTY)
    # Not completed: counted at the rig's timeout, plus the penalty.
    undone = _metrics(completed=False, lastShiftDuration=math.inf)
    assert objective.shift_cost(undone) == pytest.approx(
        (objective.SHIFT_TIMEOUT / 1.0) ** 2 + 2.0 + objective.PENALTY)
    assert objective.objective([_metrics(), _metrics(locks=0)]) == pytest.approx(3.0 + objective.PENALTY / 2)


def test_checks_judge_jerk_only_at_part_load():
    part = ShiftCase(ShiftKind.POWER_ON_UP, 1, 2, 0.5, "low")
    full = ShiftCase(ShiftKind.POWER_ON_UP, 1, 2, 1.0, "low")
    harsh = _metrics(lastShiftPeakJerk=30.0)
    assert objective.checks(part, harsh)["jerk_ok"] is False and not objective.checks(part, harsh)["pass"]
    assert objective.checks(full, harsh)["jerk_ok"] is None and objective.checks(full, harsh)["pass"]
    assert objective.checks(part, _metrics(lastShiftDuration=1.001))["duration_ok"] is False


def test_pareto_front_of_a_known_set():
    pts = [(1.0, 5.0), (2.0, 2.0), (1.5, 6.0), (3.0, 1.0), (2.5, 2.5), (1.0, 4.0)]
    assert objective.pareto_front(pts) == [5, 1, 3]


# ----------------------------------------------------------------------------------------------
# model description


def test_search_space_comes_from_the_tunable_parameters(hv_info):
    config = json.loads(calibrate.DEFAULT_SPACE.read_text())
    dims = calibrate.search_space(hv_info, config, {})
    tunables = {v.name: v for v in hv_info.tunable_parameters()}
    assert {"gearbox.shift.fillPulseTime", "gearbox.shift.torquePhaseTime",
            "gearbox.shift.torqueReductionFraction"} <= {d.name for d in dims}
    for d in dims:
        v = tunables[d.name]
        assert v.min <= d.low < d.high <= v.max, d
        assert d.start == v.start
    # The parameters that define the metrics are never searched.
    names = {d.name for d in dims}
    assert "gearbox.shift.jerkFilterTimeConstant" not in names
    assert "gearbox.shift.tieUpCapacityRatio" not in names
    with pytest.raises(ValueError, match="not a tunable"):
        calibrate.search_space(hv_info, {**config, "bounds": {"noSuchParameter": [0, 1]}}, {})


def test_vehicle_to_gearbox_name_mapping(hv_info):
    gb = model.ModelInfo(require_fmu("Gearbox"))
    shift = [v for v in hv_info.tunable_parameters() if v.name.startswith("gearbox.shift.")]
    assert shift
    for v in shift:
        g = gb[model.to_gearbox_name(v.name)]
        assert (g.variability, g.min, g.max, g.start, g.unit) == (v.variability, v.min, v.max, v.start, v.unit)
        assert model.to_vehicle_name(g.name) == v.name
    with pytest.raises(ValueError):
        model.to_gearbox_name("vehicle.mass")


# ----------------------------------------------------------------------------------------------
# rig and JSON


def test_rig_replays_a_shift_with_the_set_tunables(hv_fmu, vehicle_params):
    rig = HybridRig(hv_fmu, vehicle_params)
    try:
        c = ShiftCase(ShiftKind.POWER_ON_UP, 2, 3, 0.5, "medium")
        a, b = rig.shift(c), rig.shift(c)
        assert a == b and a["completed"] and a["locks"] == 1
        slow = rig.shift(c, {"gearbox.shift.torquePhaseTime": 0.45,
                             "gearbox.shift.torquePhaseRate": 1.0})
        assert slow["lastShiftTorquePhaseTime"] == pytest.approx(0.45, abs=1e-9)
        # Default: the output torque steps from 2nd's to 3rd's at torquePhaseRate (the load,
        # with the margin, times the ratio step), within [0.05 s, torquePhaseTime].
        p = {n: float(vehicle_params[f"gearbox.shift.{n}"])
             for n in ["torqueMargin", "torquePhaseRate", "torquePhaseTime"]}
        step = a["iceTorque"] * (1.0 + p["torqueMargin"]) * (rig.ratios[2] - rig.ratios[3])
        expected = min(max(step / p["torquePhaseRate"], 0.05), p["torquePhaseTime"])
        assert a["lastShiftTorquePhaseTime"] == pytest.approx(expected, abs=0.01)
        assert rig.shift(c) == a  # the replay restores the state: nothing carries over
    finally:
        rig.close()


def test_a_coast_downshift_takes_its_inertia_torque_from_the_mg(hv_fmu, vehicle_params):
    """Coast 2 -> 1 at 3/4 coast load from 2000 rpm: pulled up by the oncoming element alone
    (shift.inertiaCoastDownshiftAssist 0) the input's inertia torque reached the wheels and the
    rear tyres broke away (some 46 m/s3); with the default assist the gearbox asks its MG for it
    within the plant: the MG's torque rises above the controller's request while the output
    torqueReductionRequest (the engine's part) stays >= 0, and the peak jerk falls by more than
    half."""
    case = ShiftCase(ShiftKind.COAST_DOWN, 2, 1, 0.75, "medium")
    rig = HybridRig(hv_fmu, vehicle_params)
    try:
        alone = rig.shift(case, {"gearbox.shift.inertiaCoastDownshiftAssist": 0.0})
        assisted = rig.shift(case)
        assert alone["completed"] and assisted["completed"] and assisted["locks"] == 1
        assert assisted["lastShiftPeakJerk"] < 0.5 * alone["lastShiftPeakJerk"], (
            assisted["lastShiftPeakJerk"], alone["lastShiftPeakJerk"])
        # Stepped by hand: the MG gives more than it is asked for, the reduction output does not
        # go negative.
        p = rig.prepare(case)
        rig.fmu.setFMUstate(p.state)
        rig.set(rig.default_tunables())
        rig.set({"gearDemand": case.to_gear})
        request = rig.get("mgTorqueRequest")
        t, extra, lowest = p.time, 0.0, 0.0
        for _ in range(100):
            rig.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
            t = round(t + 0.01, 9)
            extra = max(extra, rig.get("mgTorque") - request)
            lowest = min(lowest, rig.get("torqueReductionRequest"))
        assert extra > 5.0, extra
        assert lowest >= 0.0, lowest
    finally:
        rig.close()


@pytest.mark.parametrize("tuned", [{"gearbox.shift.fillPulseTime": 0.0355},
                                   {"gearbox.shift.slipControlLookAhead": 0.046}],
                         ids=["fillPulseTime", "slipControlLookAhead"])
def test_kickdown_breaks_away_once(hv_fmu, vehicle_params, tuned):
    """Regression: with either value (a 3-% step of the default search found them) the off-going
    element of a full-load 2 -> 1 from low speed slipped for 2 ms and locked again for 23 ms, over
    and over, because each lock restarted the breakaway ramp and the trajectory; the shift never
    ended. The breakaway now runs once: the shift completes, within the target."""
    rig = HybridRig(hv_fmu, vehicle_params)
    try:
        m = rig.shift(ShiftCase(ShiftKind.POWER_ON_DOWN, 2, 1, 1.0, "low"), tuned)
        assert m["completed"] and m["locks"] == 1 and not m["lastShiftTieUp"]
        assert m["lastShiftDuration"] <= 1.0, m["lastShiftDuration"]
    finally:
        rig.close()


def test_every_shift_ends_under_any_searched_calibration(hv_fmu, hv_info, vehicle_params,
                                                        monkeypatch):
    """Robustness of the shift control against its calibration: every shift ends, whatever
    calibration the search may try. Calibrations: 12 near the default (each parameter moved by
    a normal step of 3 % of its range, as the default search steps: on the build before the fix
    of test_kickdown_breaks_away_once, several of them held 2 -> 1 kickdowns at full load in the
    breakaway limit cycle) and 8 drawn uniformly
    from the whole search box; shifts: the 24 full-load power-on downshifts and 12 more drawn
    from the map, seeded. Each phase has its timeout, so a shift lasts at most fill +
    2 x shift.inertiaPhaseTimeout + end phase (< 4 s with the search's bounds): the rig waits 6 s."""
    import random
    import shiftcal.rig as rig_module

    monkeypatch.setattr(rig_module, "SHIFT_TIMEOUT", 6.0)
    config = json.loads(calibrate.DEFAULT_SPACE.read_text())
    dims = calibrate.search_space(hv_info, config, {})
    rnd = random.Random(11)

    def near(d: calibrate.Dimension) -> float:
        return min(d.high, max(d.low, d.start + rnd.gauss(0.0, 0.03) * (d.high - d.low)))

    calibrations = ([{d.name: near(d) for d in dims} for _ in range(12)]
                    + [{d.name: rnd.uniform(d.low, d.high) for d in dims} for _ in range(8)])
    all_cases = cases.shift_map_cases()
    full_load_kickdowns = [c for c in all_cases if c.kind == ShiftKind.POWER_ON_DOWN and c.load == 1.0]
    sample = full_load_kickdowns + rnd.sample(all_cases, 12)
    rig = HybridRig(hv_fmu, vehicle_params)
    try:
        stuck = [(k, c.key) for k, cal in enumerate(calibrations) for c in sample
                 if not rig.shift(c, cal)["completed"]]
    finally:
        rig.close()
    assert not stuck, f"shifts that did not end within 6 s (calibration, case): {stuck}"


def test_calibration_json_round_trip(tmp_path, hv_fmu, hv_info, vehicle_params):
    values = {"gearbox.shift.fillPulseTime": 0.05, "gearbox.shift.torquePhaseTime": 0.27,
              "gearbox.shift.torqueReductionFraction": 0.33}
    base_file = PROJECT_ROOT / "data/vehicles/default-suv.json"
    doc = calibrate.calibration_document(values, base_file, vehicle_params, hv_info, 9.0, 6.0)
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(doc))
    back = json.loads(path.read_text())
    assert back["calibrated"] == values
    assert back["parameters"] == {**vehicle_params, **values}
    # The HybridVehicle takes `parameters` as start values (all of them: the drive-cycle file).
    rig = HybridRig(hv_fmu, back["parameters"])
    try:
        rig.initialize({"vehicle.speedStart": 10.0, "gearDemand": 2})
        for n, x in values.items():
            assert rig.get(n) == x
    finally:
        rig.close()
    # The Gearbox takes `gearboxParameters`.
    gb = FmuSession(require_fmu("Gearbox"), back["gearboxParameters"], name="gb")
    try:
        gb.initialize()
        for n, x in values.items():
            assert gb.get(model.to_gearbox_name(n)) == x
    finally:
        gb.close()
    with pytest.raises(ValueError, match="outside its range"):
        calibrate.calibration_document({"gearbox.shift.fillPulseTime": 7.0}, base_file,
                                       vehicle_params, hv_info, 1.0, 1.0)


# ----------------------------------------------------------------------------------------------
# the search


def test_small_seeded_search_lowers_a_bad_objective(hv_fmu, hv_info, vehicle_params):
    config = json.loads(calibrate.DEFAULT_SPACE.read_text())
    dims = calibrate.search_space(hv_info, config, BAD_START)
    points = cases.CALIBRATION_POINTS[::3]  # one of each shift type
    parameters = {**vehicle_params, **BAD_START}

    def run(workers: int) -> calibrate.SearchResult:
        ev = calibrate.Evaluator(hv_fmu, parameters, points, workers, None)
        try:
            # A poor start: a larger step than the default's refinement of a tuned one.
            return calibrate.search(ev, dims, 97, seed=7, batch=16, progress=False, sigma0=0.15)
        finally:
            ev.close()

    res = run(2)
    start, best = res.values[0][0], res.values[res.best][0]
    assert res.trials[0] == {d.name: d.start for d in dims}
    # The start is bad in parameters that matter: far worse than the default calibration, and
    # through the cost terms alone (no penalty the search could remove by one parameter).
    ev = calibrate.Evaluator(hv_fmu, vehicle_params, points, 0, None)
    try:
        default = objective.objective(ev([{d.name: hv_info[d.name].start for d in dims}])[0])
    finally:
        ev.close()
    assert start >= 3.0 * default, f"bad start {start:.3f}, default calibration {default:.3f}"
    assert not any(m["lastShiftTieUp"] or m["locks"] != 1 or not m["completed"]
                   for m in res.results[0])
    assert best <= 0.7 * start, f"objective {start:.3f} -> {best:.3f}: less than 30 % lower"
    again = run(0)  # in-process, no Dask: the same seed gives the same trials and values
    assert again.trials == res.trials and again.values == res.values


def test_two_objective_search_gives_a_front(hv_fmu, hv_info, vehicle_params):
    dims = calibrate.search_space(hv_info, json.loads(calibrate.DEFAULT_SPACE.read_text()), {})
    ev = calibrate.Evaluator(hv_fmu, vehicle_params, cases.CALIBRATION_POINTS[:4], 0, None)
    try:
        res = calibrate.search(ev, dims, 24, seed=3, batch=8, objectives=2, progress=False)
        again = calibrate.search(ev, dims, 24, seed=3, batch=8, objectives=2, progress=False)
    finally:
        ev.close()
    assert len(res.trials) == 24 and again.trials == res.trials
    pts = [v[1:] for v in res.values]
    front = objective.pareto_front(pts)
    assert front
    for i in front:  # nothing evaluated dominates a front point
        assert not any(p[0] <= pts[i][0] and p[1] <= pts[i][1] and p != pts[i] for p in pts)
