"""Instances do not share state: concurrently in threads, and with the same binary loaded twice
from two paths in one process. Log messages carry the right instance name."""

from __future__ import annotations

import threading

import fmpy
import numpy as np
import pytest

from conftest import FmuInstance, format_log, isolated

PARAMS_A = dict(inputInertia=1.0, outputInertia=2.0, inputSpeedStart=200.0, outputSpeedStart=0.0,
                solenoidCurrent=0.4, inputTorque=50.0, loadTorque=30.0)
PARAMS_B = dict(inputInertia=0.3, outputInertia=0.5, inputSpeedStart=-50.0, outputSpeedStart=120.0,
                solenoidCurrent=0.8, inputTorque=-20.0, loadTorque=10.0)
N = 3000
H = 1e-3


def scenario(inst: FmuInstance, params: dict):
    """Engage, then (at 1.5 s) drop the current to release: locks and slips in one run."""
    base = params["solenoidCurrent"]
    return inst.simulate([H] * N, inputs=lambda t: {"solenoidCurrent": base if t < 1.5 - 1e-9 else 0.15})


def alone(unzipdir, md, params, name="alone"):
    inst = FmuInstance(unzipdir, md, name)
    try:
        inst.initialize(values=params)
        return scenario(inst, params)
    finally:
        inst.free()


def assert_identical(a, b, what):
    for k in a:
        if not np.array_equal(a[k], b[k]):
            i = int(np.argmax(a[k] != b[k]))
            pytest.fail(f"{what}: {k} differs from the run alone, first at t = {a['time'][i]}: "
                        f"{b[k][i]!r} instead of {a[k][i]!r}", pytrace=False)


def test_scenarios_differ(clutch_unzipdir, clutch_md):
    a = alone(clutch_unzipdir, clutch_md, PARAMS_A)
    b = alone(clutch_unzipdir, clutch_md, PARAMS_B)
    assert not np.array_equal(a["inputSpeed"], b["inputSpeed"]), "the two parameter sets must give different runs"
    for r, label in [(a, "A"), (b, "B")]:
        assert r["locked"].any() and not r["locked"][-1], f"scenario {label} should lock and then slip again"


@isolated()
def test_two_threads_concurrently(clutch_unzipdir, clutch_md):
    ref = {"A": alone(clutch_unzipdir, clutch_md, PARAMS_A), "B": alone(clutch_unzipdir, clutch_md, PARAMS_B)}
    for repetition in range(3):
        results, errors = {}, {}
        barrier = threading.Barrier(2)

        def worker(label, params):
            try:
                inst = FmuInstance(clutch_unzipdir, clutch_md, f"thread-{label}")
                inst.initialize(values=params)
                barrier.wait()
                results[label] = scenario(inst, params)
                inst.free()
            except BaseException as e:  # noqa: BLE001
                errors[label] = e
                barrier.abort()

        threads = [threading.Thread(target=worker, args=(k, p)) for k, p in [("A", PARAMS_A), ("B", PARAMS_B)]]
        for th in threads:
            th.start()
        for th in threads:
            th.join(timeout=300)
        assert not errors, f"repetition {repetition}: worker failed: {errors}"
        for label in "AB":
            assert_identical(ref[label], results[label], f"repetition {repetition}, thread {label}")


@isolated()
def test_same_binary_loaded_twice_from_two_paths(clutch_fmu, clutch_md, tmp_path):
    dirs = []
    for label in "AB":
        d = tmp_path / f"copy_{label}"
        fmpy.extract(str(clutch_fmu), unzipdir=str(d))
        dirs.append(d)
    ref_a = alone(dirs[0], clutch_md, PARAMS_A)
    ref_b = alone(dirs[0], clutch_md, PARAMS_B)
    a = FmuInstance(dirs[0], clutch_md, "copyA")
    b = FmuInstance(dirs[1], clutch_md, "copyB")
    assert a.fmu.dll._handle != b.fmu.dll._handle, "the two copies should be two loaded libraries"
    a.initialize(values=PARAMS_A)
    b.initialize(values=PARAMS_B)
    # interleave the two, step by step
    base_a, base_b = PARAMS_A["solenoidCurrent"], PARAMS_B["solenoidCurrent"]
    ra = {"time": [a.t], **{k: [v] for k, v in a.outputs().items()}}
    rb = {"time": [b.t], **{k: [v] for k, v in b.outputs().items()}}
    for _ in range(N):
        for inst, r, base in [(a, ra, base_a), (b, rb, base_b)]:
            inst.set(solenoidCurrent=base if inst.t < 1.5 - 1e-9 else 0.15)
            inst.step(H)
            r["time"].append(inst.t)
            for k, v in inst.outputs().items():
                r[k].append(v)
    assert_identical(ref_a, {k: np.array(v) for k, v in ra.items()}, "copy A interleaved with copy B")
    assert_identical(ref_b, {k: np.array(v) for k, v in rb.items()}, "copy B interleaved with copy A")
    a.free()
    b.free()


@isolated()
def test_instance_names_in_log_messages(clutch_unzipdir, clutch_md):
    a = FmuInstance(clutch_unzipdir, clutch_md, "clutch-front")
    b = FmuInstance(clutch_unzipdir, clutch_md, "clutch-rear")
    for inst, params in [(a, PARAMS_A), (b, PARAMS_B)]:
        inst.fmu.setDebugLogging(True, ["logEvents"])
        inst.initialize(values=params)
    for _ in range(N):
        for inst, params in [(a, PARAMS_A), (b, PARAMS_B)]:
            inst.set(solenoidCurrent=params["solenoidCurrent"] if inst.t < 1.5 - 1e-9 else 0.15)
            inst.step(H)
    # an error on B only
    since_a = len(a.log)
    b.do_step_status(b.t, -1.0)
    for inst in (a, b):
        assert inst.log, f"{inst.name}: no message logged (logEvents on, lock-up and release happened)"
        wrong = [r for r in inst.log if r.instance != inst.name]
        assert not wrong, f"messages delivered to {inst.name} carry another instance name:\n{format_log(wrong)}"
        assert inst.messages(category="logEvents"), f"{inst.name}: no logEvents message:\n{format_log(inst.log)}"
    assert b.messages(status=3), "the error on clutch-rear was not logged"
    assert not a.messages(status=3, since=since_a), (
        f"the error of clutch-rear reached clutch-front's logger:\n{format_log(a.log[since_a:])}"
    )
    a.free()
    b.free()
