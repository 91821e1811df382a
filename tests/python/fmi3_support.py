"""One interface over an FMU instance through FMI 2.0 (fmpy.fmi2.FMU2Slave) or FMI 3.0
(fmpy.fmi3.FMU3Slave), so that the same scenario runs through both and the results can be
compared bit for bit. The FMI 3.0 FMUs are target/fmu/fmi3/<Model>.fmu."""

from __future__ import annotations

from ctypes import POINTER, byref, c_double, c_uint8
from pathlib import Path
from typing import Callable

import numpy as np
import pytest

import fmpy
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import FMU_DIR, LogRecord, new_callbacks

FMI3_DIR = FMU_DIR / "fmi3"

# FMI 2.0 type name -> FMI 3.0 type name.
TYPE_3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


def require(path: Path) -> Path:
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo xtask dist` first", pytrace=False)
    return path


def fmu_file(model: str, version: int) -> Path:
    return require((FMI3_DIR if version == 3 else FMU_DIR) / f"{model}.fmu")


_UNZIPPED: dict[Path, str] = {}


def unzipped(path: Path) -> str:
    if path not in _UNZIPPED:
        _UNZIPPED[path] = fmpy.extract(str(path))
    return _UNZIPPED[path]


class Instance:
    """An instance of `model` through FMI `version` (2 or 3), with name-based access and a
    recording logger (`log`: LogRecord list)."""

    def __init__(
        self,
        model: str,
        version: int,
        name: str = "instance",
        early_return: bool = False,
        intermediate_update: Callable | None = None,
        logging_on: bool = False,
    ):
        self.version = version
        path = fmu_file(model, version)
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        unzipdir = unzipped(path)
        self.log: list[LogRecord] = []
        self.t = 0.0
        if version == 3:
            self.fmu = FMU3Slave(
                guid=self.md.guid,
                unzipDirectory=unzipdir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName=name,
            )

            def log_message(env, status, category, message):
                self.log.append(LogRecord(name, int(status), category.decode(), message.decode()))

            self.fmu.instantiate(
                loggingOn=logging_on,
                earlyReturnAllowed=early_return,
                logMessage=log_message,
                intermediateUpdate=intermediate_update,
            )
        else:
            self.fmu = FMU2Slave(
                guid=self.md.guid,
                unzipDirectory=unzipdir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName=name,
            )
            self.callbacks, self.log = new_callbacks()
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def kind(self, name: str) -> str:
        """The FMI 2.0 type name of a variable (Real, Integer, Boolean) in either version."""
        t = self.vars[name].type
        return {"Float64": "Real", "Int32": "Integer"}.get(t, t)

    def initialize(self, values: dict | None = None, start: float = 0.0, stop: float | None = None):
        if self.version == 3:
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self.fmu.enterInitializationMode()
        self.set(**(values or {}))
        self.fmu.exitInitializationMode()
        self.t = start

    def set(self, **values) -> None:
        for name, value in values.items():
            k, vr = self.kind(name), [self.vr(name)]
            if self.version == 3:
                {"Real": self.fmu.setFloat64, "Integer": self.fmu.setInt32, "Boolean": self.fmu.setBoolean}[k](
                    vr, [float(value) if k == "Real" else int(value) if k == "Integer" else bool(value)])
            else:
                {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean}[k](
                    vr, [float(value) if k == "Real" else int(value) if k == "Integer" else bool(value)])

    def get_many(self, names: list[str]) -> list:
        out = []
        for name in names:
            k, vr = self.kind(name), [self.vr(name)]
            if self.version == 3:
                f = {"Real": self.fmu.getFloat64, "Integer": self.fmu.getInt32, "Boolean": self.fmu.getBoolean}[k]
            else:
                f = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger, "Boolean": self.fmu.getBoolean}[k]
            out.append(f(vr)[0])
        return out

    def get(self, name: str):
        return self.get_many([name])[0]

    def step(self, h: float):
        """One communication step; returns FMI 3.0's (eventHandlingNeeded, terminate,
        earlyReturn, lastSuccessfulTime), or None for FMI 2.0. The time follows
        lastSuccessfulTime."""
        if self.version == 3:
            result = self.fmu.doStep(self.t, h)
            self.t = result[3]
            return result
        self.fmu.doStep(self.t, h)
        self.t += h
        return None

    def outputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def bits(values) -> np.ndarray:
    """The exact bits of a list of numbers (floats as IEEE 754, ints and bools widened)."""
    return np.asarray(values, dtype=np.float64).view(np.uint64)
