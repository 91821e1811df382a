"""Shared fixtures and helpers of the fmpy-based FMU tests.

* Locating the project and the packaged FMUs (target/fmu/<Model>.fmu). A missing FMU is a
  failure that says to run `cargo xtask dist`, never a silent skip. POWERTRAIN_FMU_DIR may point
  at another folder holding the .fmu files (for checks against a hand-packaged FMU).
* `FmuInstance`: an instance made through fmpy's low-level `fmpy.fmi2.FMU2Slave`, with a logger
  that records every message (instance name, status, category, message), name-based get/set
  and a recording stepper.
* `raw_call`: calls an FMI function of the loaded library and returns its status instead of
  raising (fmpy raises FMICallException for any status above fmi2Warning).
* `isolated`: runs a test body in a forked child so that a crash of the FMU (segfault, abort)
  fails that one test with the signal number instead of killing the whole pytest session.
"""

from __future__ import annotations

import functools
import math
import multiprocessing
import os
import re
import threading
import traceback
from ctypes import byref, c_double, c_int, c_uint
from pathlib import Path
from typing import Callable, Iterable, NamedTuple

import numpy as np
import pytest

import fmpy
from fmpy import calloc, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2False,
    fmi2OK,
    fmi2True,
)
from fmpy.logging import addLoggerProxy

PROJECT_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("POWERTRAIN_FMU_DIR", PROJECT_ROOT / "target" / "fmu"))

STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]


def status_name(status: int) -> str:
    return STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else f"illegal status {status}"


# --------------------------------------------------------------------------------------------
# Locating the FMUs


def fmu_path(model: str) -> Path:
    return FMU_DIR / f"{model}.fmu"


def require_fmu(model: str) -> Path:
    """The packaged FMU of `model`; fails (does not skip) when it has not been built."""
    path = fmu_path(model)
    if not path.is_file():
        pytest.fail(
            f"{path} does not exist: build and package the FMUs first with `cargo xtask dist` "
            f"(run from {PROJECT_ROOT}), or point POWERTRAIN_FMU_DIR at a folder holding "
            f"{model}.fmu",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="session")
def project_root() -> Path:
    return PROJECT_ROOT


def model_fixtures(model: str, prefix: str):
    """Session fixtures `<prefix>_fmu` (the packaged FMU), `<prefix>_md` (its model
    description) and `<prefix>_unzipdir` (the FMU extracted once) for one model. Bind the
    returned triple at module level, e.g. `gearbox_fmu, gearbox_md, gearbox_unzipdir =
    model_fixtures("Gearbox", "gearbox")`."""

    @pytest.fixture(scope="session", name=f"{prefix}_fmu")
    def fmu() -> Path:
        return require_fmu(model)

    @pytest.fixture(scope="session", name=f"{prefix}_md")
    def md(request):
        return read_model_description(str(request.getfixturevalue(f"{prefix}_fmu")))

    @pytest.fixture(scope="session", name=f"{prefix}_unzipdir")
    def unzipdir(request, tmp_path_factory) -> Path:
        target = tmp_path_factory.mktemp(f"{model}_unzipped")
        fmpy.extract(str(request.getfixturevalue(f"{prefix}_fmu")), unzipdir=str(target))
        return target

    return fmu, md, unzipdir


clutch_fmu, clutch_md, clutch_unzipdir = model_fixtures("Clutch", "clutch")


def vr_map(md) -> dict[str, int]:
    """name -> value reference, from fmpy.read_model_description."""
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def clutch_vr(clutch_md) -> dict[str, int]:
    return vr_map(clutch_md)


def variables_by_name(md) -> dict:
    return {v.name: v for v in md.modelVariables}


def start_value(md, name: str) -> float:
    v = variables_by_name(md)[name]
    return float(v.start)


# --------------------------------------------------------------------------------------------
# Logger: every message of every instance is recorded


class LogRecord(NamedTuple):
    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        return f"[{self.instance}] {status_name(self.status)} {self.category}: {self.message}"


def _decode(b) -> str:
    if b is None:
        return "<NULL>"
    return b.decode("utf-8", errors="replace")


class _LogRouter:
    """fmpy's native logger proxy (it formats the printf-style message, which ctypes cannot)
    keeps ONE Python target per process in a static variable. So a single Python callback
    receives the messages of all instances and routes them by componentEnvironment: each
    instance gets its own callbacks struct whose componentEnvironment is a key to its list."""

    def __init__(self):
        self._lock = threading.Lock()
        self._sinks: dict[int, list[LogRecord]] = {}
        self._next_key = 1
        self.unrouted: list[LogRecord] = []
        self.c_logger = fmi2CallbackLoggerTYPE(self._callback)
        self.c_calloc = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.c_free = fmi2CallbackFreeMemoryTYPE(free)

    def _callback(self, env, instance_name, status, category, message):
        record = LogRecord(_decode(instance_name), int(status), _decode(category), _decode(message))
        with self._lock:
            sink = self._sinks.get(env) if env is not None else None
        (sink if sink is not None else self.unrouted).append(record)

    def new_callbacks(self) -> tuple[fmi2CallbackFunctions, list[LogRecord]]:
        with self._lock:
            key = self._next_key
            self._next_key += 1
            records: list[LogRecord] = []
            self._sinks[key] = records
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = self.c_logger
        callbacks.allocateMemory = self.c_calloc
        callbacks.freeMemory = self.c_free
        # stepFinished stays NULL (the struct is zero-initialised): no asynchronous doStep.
        callbacks.componentEnvironment = key
        addLoggerProxy(byref(callbacks))
        return callbacks, records


_ROUTER = _LogRouter()


def new_callbacks() -> tuple[fmi2CallbackFunctions, list[LogRecord]]:
    """A callbacks struct whose logger records into the returned list."""
    return _ROUTER.new_callbacks()


def format_log(records: Iterable[LogRecord]) -> str:
    lines = [str(r) for r in records]
    return "\n".join(lines) if lines else "<no message logged>"


# --------------------------------------------------------------------------------------------
# Raw FMI calls (status returned, not raised)


def raw_call(fmu: FMU2Slave, name: str, *args) -> int:
    """Call FMI function `name` of the loaded library with ctypes and return its status (or
    result), bypassing fmpy's exception on status > fmi2Warning."""
    return fmu._functions[name](*args)


def status_of(func: Callable[[], object]) -> int:
    """Status of an fmpy high-level call: fmi2OK if it returned, else the FMICallException's."""
    try:
        func()
    except FMICallException as e:
        return e.status
    return fmi2OK


def numbers_in(text: str) -> list[float]:
    """Every number written in `text` (1e-06, 0.000001, 1000, 1000.0, 2, -2000 ...)."""
    return [float(m) for m in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", text)]


def mentions_number(text: str, value: float, rel: float = 1e-9) -> bool:
    return any(math.isclose(x, value, rel_tol=rel, abs_tol=1e-300) for x in numbers_in(text))


# --------------------------------------------------------------------------------------------
# An FMU instance


class FmuInstance:
    """One co-simulation instance through fmpy.fmi2.FMU2Slave, with a recording logger."""

    def __init__(
        self,
        unzipdir: Path | str,
        md,
        instance_name: str = "instance",
        logging_on: bool = True,
        instantiate: bool = True,
    ):
        self.md = md
        self.name = instance_name
        self.unzipdir = Path(unzipdir)
        self.vars = variables_by_name(md)
        self.vr = vr_map(md)
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.callbacks, self.log = new_callbacks()
        self.t = 0.0
        self.freed = False
        self.instantiated = False
        if instantiate:
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
            self.instantiated = True
        self.real_outputs = [
            v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"
        ]
        self.bool_outputs = [
            v.name for v in md.modelVariables if v.causality == "output" and v.type == "Boolean"
        ]
        self._out_real_vr = (c_uint * len(self.real_outputs))(*[self.vr[n] for n in self.real_outputs])
        self._out_real_val = (c_double * len(self.real_outputs))()
        self._out_bool_vr = (c_uint * len(self.bool_outputs))(*[self.vr[n] for n in self.bool_outputs])
        self._out_bool_val = (c_int * len(self.bool_outputs))()

    @property
    def component(self):
        return self.fmu.component

    # values by name ------------------------------------------------------------------------

    def set(self, **values) -> None:
        self.set_values(values)

    def set_values(self, values: dict) -> None:
        """Set variables by name, each with the setter of its declared type (raises on error)."""
        for name, value in values.items():
            kind = self.vars[name].type
            vr = [self.vr[name]]
            if kind == "Real":
                self.fmu.setReal(vr, [float(value)])
            elif kind == "Integer":
                self.fmu.setInteger(vr, [int(value)])
            elif kind == "Boolean":
                self.fmu.setBoolean(vr, [fmi2True if value else fmi2False])
            else:
                raise TypeError(f"{name}: type {kind} not handled")

    def get(self, name: str):
        kind = self.vars[name].type
        vr = [self.vr[name]]
        if kind == "Real":
            return self.fmu.getReal(vr)[0]
        if kind == "Integer":
            return self.fmu.getInteger(vr)[0]
        if kind == "Boolean":
            return self.fmu.getBoolean(vr)[0] != fmi2False
        raise TypeError(f"{name}: type {kind} not handled")

    def outputs(self) -> dict:
        """All outputs at the current time (one fmi2GetReal and one fmi2GetBoolean call)."""
        st = raw_call(self.fmu, "fmi2GetReal", self.component, self._out_real_vr, len(self.real_outputs), self._out_real_val)
        if st > 1:
            raise FMICallException("fmi2GetReal", st)
        out = dict(zip(self.real_outputs, list(self._out_real_val)))
        if self.bool_outputs:
            st = raw_call(self.fmu, "fmi2GetBoolean", self.component, self._out_bool_vr, len(self.bool_outputs), self._out_bool_val)
            if st > 1:
                raise FMICallException("fmi2GetBoolean", st)
            out.update({n: v != fmi2False for n, v in zip(self.bool_outputs, list(self._out_bool_val))})
        return out

    # lifecycle -----------------------------------------------------------------------------

    def initialize(self, start_time: float = 0.0, stop_time: float | None = None, values: dict | None = None) -> None:
        """setupExperiment, set `values` (parameters and start inputs), enter and exit
        initialization mode."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        if values:
            self.set_values(values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = start_time

    def step(self, h: float) -> None:
        self.fmu.doStep(self.t, h)
        self.t += h

    def do_step_status(self, t: float, h: float) -> int:
        return raw_call(self.fmu, "fmi2DoStep", self.component, t, h, fmi2True)

    def simulate(
        self,
        steps: Iterable[float],
        inputs: Callable[[float], dict] | None = None,
        on_step: Callable[["FmuInstance", int], None] | None = None,
    ) -> dict[str, np.ndarray]:
        """Step through `steps` (communication step sizes) from the current time, setting
        inputs(t) before each doStep at t; returns the outputs at t and after every step."""
        rec: dict[str, list] = {"time": [self.t]}
        out = self.outputs()
        for k, v in out.items():
            rec[k] = [v]
        for i, h in enumerate(steps):
            if inputs is not None:
                values = inputs(self.t)
                if values:
                    self.set_values(values)
            if on_step is not None:
                on_step(self, i)
            self.step(h)
            rec["time"].append(self.t)
            for k, v in self.outputs().items():
                rec[k].append(v)
        return {k: np.array(v) for k, v in rec.items()}

    def free(self) -> None:
        if self.freed:
            return
        self.freed = True
        if self.instantiated and self.fmu.component is not None:
            self.fmu.fmi2FreeInstance(self.fmu.component)
        self.fmu.freeLibrary()

    # log -----------------------------------------------------------------------------------

    def messages(self, status: int | None = None, category: str | None = None, since: int = 0) -> list[LogRecord]:
        return [
            r
            for r in self.log[since:]
            if (status is None or r.status == status) and (category is None or r.category == category)
        ]


def fixed_steps(h: float, t_end: float) -> list[float]:
    return [h] * int(round(t_end / h))


def new_instance(unzipdir, md, name: str, logging_on: bool = True, values: dict | None = None,
                 init: bool = True, categories: list[str] | None = None) -> FmuInstance:
    """An instance; with `categories`, debug logging is switched on for just those. With
    init=True it is set up at t = 0 with `values` (parameters and start inputs) set before
    fmi2EnterInitializationMode; otherwise `values` are only set."""
    inst = FmuInstance(unzipdir, md, instance_name=name, logging_on=logging_on)
    if categories is not None:
        inst.fmu.setDebugLogging(True, list(categories))
    if init:
        inst.initialize(values=values)
    elif values:
        inst.set_values(values)
    return inst


def instance_factory(unzipdir, md, default_name: str, logging_on: bool = True, new=None):
    """Body of the make_<model> fixtures: yields make(name, logging_on, values, init,
    categories, unzipdir) -> FmuInstance, built by `new` (default new_instance, same
    arguments), and frees every instance made at teardown."""
    made: list[FmuInstance] = []
    build = new or new_instance
    defaults = (logging_on, unzipdir)

    def make(name: str = default_name, logging_on: bool = defaults[0], values: dict | None = None,
             init: bool = True, categories: list[str] | None = None,
             unzipdir: Path | None = None) -> FmuInstance:
        inst = build(unzipdir or defaults[1], md, name, logging_on, values, init, categories)
        made.append(inst)
        return inst

    yield make
    for inst in made:
        try:
            inst.free()
        except Exception:
            pass


@pytest.fixture
def make_clutch(clutch_unzipdir, clutch_md):
    """Factory: make_clutch(name='clutch', logging_on=True, values=None, init=True) -> FmuInstance.
    With init=True the instance is set up at t = 0, `values` applied before
    enterInitializationMode. Every instance made is freed at teardown."""
    yield from instance_factory(clutch_unzipdir, clutch_md, "clutch")


# --------------------------------------------------------------------------------------------
# Crash guard


def isolated(timeout: float = 300.0):
    """Decorator: run the test body in a forked child process. An assertion failure or
    exception in the child fails the test with its traceback; a crash (signal) or a hang fails
    it with that fact, and the rest of the session goes on."""

    def decorate(test):
        @functools.wraps(test)
        def wrapper(*args, **kwargs):
            ctx = multiprocessing.get_context("fork")
            receiver, sender = ctx.Pipe(duplex=False)

            def child():
                try:
                    test(*args, **kwargs)
                    sender.send(("ok", None))
                except pytest.skip.Exception as e:
                    sender.send(("skip", str(e)))
                except BaseException as e:  # noqa: BLE001 - report everything to the parent
                    sender.send(("fail", f"{type(e).__name__}: {e}\n\n{traceback.format_exc()}"))
                finally:
                    sender.close()
                    os._exit(0)

            proc = ctx.Process(target=child)
            proc.start()
            sender.close()
            result = None
            if receiver.poll(timeout):
                try:
                    result = receiver.recv()
                except EOFError:
                    result = None
            proc.join(10 if result is not None else 1)
            if proc.is_alive():
                proc.kill()
                proc.join()
                if result is None:
                    pytest.fail(f"test body did not finish within {timeout} s (hang in the FMU?)", pytrace=False)
            if result is None:
                code = proc.exitcode
                how = f"killed by signal {-code}" if code is not None and code < 0 else f"exit code {code}"
                pytest.fail(f"the process running the FMU died ({how}) before the test finished: "
                            f"the FMU crashed the importer", pytrace=False)
            kind, text = result
            if kind == "skip":
                pytest.skip(text)
            if kind == "fail":
                pytest.fail(text, pytrace=False)

        return wrapper

    return decorate
