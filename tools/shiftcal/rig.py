"""The HybridVehicle plant as a shift rig, driven through its inputs with fmpy.

One :class:`HybridRig` holds one FMU instance. :meth:`HybridRig.prepare` sets an operating
point up (vehicle at the case's speed in the old gear, K0 closed, engine fired, the case's
engine and MG torques, settled) and saves the FMU state just before the shift demand;
:meth:`HybridRig.shift` restores that state, sets the tunable shift parameters (they take
effect at the next shift), demands the new gear and steps until the shift completes. The
metrics are the FMU's own ``lastShift*`` outputs, computed from its 1 ms internal steps,
including ``locks``, the FMU's ``lastShiftOncomingLocks`` (a lock that slips again for a
millisecond counts twice: the engaged ``gear`` sampled at :data:`SAMPLE_STEP` would miss it), so
the communication step only sets how often the engine's torque request follows the reduction.

**The engine honours the gearbox's torque reduction**, as an engine controller would (and as
the HybridController and the Gearbox rig of ``tests/python/test_shift_control.py`` do): in a
power-on shift, at each :data:`SAMPLE_STEP` communication point the rig asks the engine for the
case's torque less the ``torqueReductionRequest`` the gearbox output at the previous point
(never below :data:`ZERO_NET_TORQUE_REQUEST`). Without it the inertia phase of a power-on
upshift passes the full engine torque plus the inertia torque to the wheels and can push the
rear tyres past their grip. The engine's own torque lag (``ice.timeConstant``) acts on the
reduced request. In coast shifts the engine is in fuel cut and nothing is reduced.

**Zero load** is a distinct operating point for each shift type: power-on, the engine fires at
zero net torque (a request of :data:`ZERO_NET_TORQUE_REQUEST`: a request of zero or less hands
the engine to its idle speed control, which above idle cuts the fuel); coast, the engine is in
fuel cut and the MG idle (the input sees the engine's drag). So the map's zero-load power-on and
coast downshifts are no longer the same simulation.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from fmpy import extract
from fmpy.fmi2 import FMU2Slave

from .cases import ShiftCase
from .model import ModelInfo

RPM = 30.0 / math.pi  # rad/s -> rpm

#: Communication step while the shift runs: how often the engine's request follows the torque
#: reduction and the rig checks whether the shift is over (the metrics are the FMU's, exact).
SAMPLE_STEP = 0.01
#: Longest time the rig waits for a shift to complete after the demand.
SHIFT_TIMEOUT = 3.0
#: Steady-state set-up of an operating point: the engine fires, then its torque settles.
FIRE_TIME = 0.3
SETTLE_TIME = 0.4
SETUP_STEP = 0.05
#: K0 closed with the reference controller's current (HybridController hcu.k0Current).
K0_CURRENT = 1.0
#: Smallest engine torque request of a power-on case (N m): positive, so the engine fuels and
#: holds (practically) zero net torque instead of the idle control's fuel cut above idle
#: (components/ice.rs); 1e-3 N m is 3e-6 of the full-load torque.
ZERO_NET_TORQUE_REQUEST = 1e-3


@dataclass
class Prepared:
    state: Any  # the fmi2FMUstate handle
    time: float
    shift_count: int
    engine_rpm: float
    vehicle_speed: float
    full_load_torque: float
    #: The steady operating point just before the demand, for the derived limits
    #: (:mod:`shiftcal.bounds`): net engine and MG shaft torques, vehicle acceleration and
    #: gearbox output speed.
    ice_torque: float = 0.0
    mg_torque: float = 0.0
    acceleration: float = 0.0
    output_speed: float = 0.0
    #: Engine torque request of a power-on case before any reduction (None: coast, fuel cut).
    ice_request: float | None = None


class RigError(RuntimeError):
    pass


class FmuSession:
    """One co-simulation instance of an FMU through fmpy, with name-based set and get (types
    from the modelDescription). ``parameters``: start values by name, checked to exist."""

    def __init__(self, fmu: Path | str, parameters: Mapping[str, Any] | None = None,
                 name: str = "shiftcal"):
        self.info = ModelInfo(fmu)
        self.parameters = dict(parameters or {})
        for n in self.parameters:
            self.info[n]  # unknown names fail here, with the model's name
        self._unzipdir = extract(str(fmu))
        md = self.info.md
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self._unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=False)
        self._vr = {n: v.value_reference for n, v in self.info.variables.items()}

    def set(self, values: Mapping[str, Any]) -> None:
        reals, ints, bools = ([], []), ([], []), ([], [])
        for n, x in values.items():
            t = self.info[n].type
            group = reals if t == "Real" else bools if t == "Boolean" else ints
            group[0].append(self._vr[n])
            group[1].append(x)
        if reals[0]:
            self.fmu.setReal(reals[0], [float(x) for x in reals[1]])
        if ints[0]:
            self.fmu.setInteger(ints[0], [int(x) for x in ints[1]])
        if bools[0]:
            self.fmu.setBoolean(bools[0], [bool(x) for x in bools[1]])

    def get(self, name: str) -> Any:
        t = self.info[name].type
        vr = [self._vr[name]]
        if t == "Real":
            return self.fmu.getReal(vr)[0]
        if t == "Boolean":
            return bool(self.fmu.getBoolean(vr)[0])
        return self.fmu.getInteger(vr)[0]

    def initialize(self, start_inputs: Mapping[str, Any] | None = None) -> None:
        """(Re)starts the instance at t = 0 with the parameters and ``start_inputs``."""
        self.fmu.reset()
        self.set(self.parameters)
        self.set(start_inputs or {})
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self._unzipdir, ignore_errors=True)


class HybridRig(FmuSession):
    """A HybridVehicle instance that replays shifts. ``parameters``: start values by name
    (the vehicle file's ``parameters``), applied before initialization."""

    def __init__(self, fmu: Path | str, parameters: Mapping[str, Any] | None = None,
                 name: str = "shiftcal"):
        super().__init__(fmu, parameters, name)
        self.tunables = {v.name: v for v in self.info.tunable_parameters()}
        self.metrics = self.info.metric_outputs()
        self._real_metrics = [v for v in self.metrics if v.type == "Real"]
        self._other_metrics = [v for v in self.metrics if v.type != "Real"]
        self.states: dict[str, Prepared] = {}
        self.ratios = {g: self._measure_ratio(g) for g in range(1, 7)}

    # ----------------------------------------------------------------------------------------
    # plumbing

    def _value(self, name: str) -> Any:
        """A parameter's value: the given start value, else the declared one."""
        return self.parameters.get(name, self.info[name].start)

    def _measure_ratio(self, gear: int) -> float:
        """Gearbox ratio of ``gear`` (input over output speed at the start, vehicle rolling)."""
        self.initialize({"vehicle.speedStart": 10.0, "gearDemand": gear,
                     "k0SolenoidCurrent": K0_CURRENT})
        return self.get("gearboxInputSpeed") / self.get("gearboxOutputSpeed")

    def _run(self, t: float, duration: float, h: float) -> float:
        n = max(1, int(round(duration / h)))
        for _ in range(n):
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t = round(t + h, 9)
        return t

    def close(self) -> None:
        for p in self.states.values():
            self.fmu.freeFMUstate(p.state)
        self.states.clear()
        super().close()

    # ----------------------------------------------------------------------------------------
    # operating points and shifts

    def vehicle_speed_for(self, case: ShiftCase) -> float:
        """Vehicle speed (m/s) at which the engine turns at the case's speed level in the
        higher gear of the pair (K0 closed: the engine turns with the gearbox input)."""
        w = case.engine_rpm_in_higher_gear / RPM
        wheel = w / self.ratios[case.higher_gear] / float(self._value("finalDrive.ratio"))
        return wheel * float(self._value("vehicle.wheelRadius"))

    def prepare(self, case: ShiftCase) -> Prepared:
        """Sets the case's operating point up and saves the state before the demand (cached)."""
        if case.key in self.states:
            return self.states[case.key]
        self.initialize({"vehicle.speedStart": self.vehicle_speed_for(case),
                     "gearDemand": case.from_gear, "k0SolenoidCurrent": K0_CURRENT,
                     "iceOn": True, "iceTorqueRequest": 0.0, "mgTorqueRequest": 0.0})
        t = self._run(0.0, FIRE_TIME, SETUP_STEP)
        if not self.get("iceRunning"):
            raise RigError(f"{case.key}: the engine did not fire within {FIRE_TIME} s")
        full = self.get("iceTorqueMax")
        ice_request = None
        if case.kind.power_on:
            ice_request = max(case.load * full, ZERO_NET_TORQUE_REQUEST)
            self.set({"iceTorqueRequest": ice_request})
        else:
            z = float(self._value("inputPgs.ringTeeth")) / float(self._value("inputPgs.sunTeeth"))
            self.set({"iceTorqueRequest": -1.0, "mgTorqueRequest": -case.load * full / z})
        t = self._run(t, SETTLE_TIME, SETUP_STEP)
        if self.get("gear") != case.from_gear or self.get("shiftActive"):
            raise RigError(f"{case.key}: not steady in gear {case.from_gear} before the shift")
        prepared = Prepared(state=self.fmu.getFMUstate(), time=t,
                            shift_count=int(self.get("shiftCount")),
                            engine_rpm=self.get("iceSpeed") * RPM,
                            vehicle_speed=self.get("vehicleSpeed"), full_load_torque=full,
                            ice_torque=self.get("iceTorque"), mg_torque=self.get("mgTorque"),
                            acceleration=self.get("vehicleAcceleration"),
                            output_speed=self.get("gearboxOutputSpeed"),
                            ice_request=ice_request)
        self.states[case.key] = prepared
        return prepared

    def default_tunables(self) -> dict[str, float]:
        return {n: float(self._value(n)) for n in self.tunables}

    def shift(self, case: ShiftCase, tunables: Mapping[str, float] | None = None) -> dict[str, Any]:
        """Replays the case's shift with the given tunable parameters (the others at their
        start values) and returns the metrics of the shift by output name, plus ``locks`` (times
        the oncoming element locked: ``lastShiftOncomingLocks``), ``completed`` and the operating point (``engineRpm``,
        ``vehicleSpeed``, ``fullLoadTorque``, ``iceTorque``, ``mgTorque``, ``acceleration``,
        ``outputSpeed``: steady values just before the demand)."""
        p = self.prepare(case)
        self.fmu.setFMUstate(p.state)
        values = self.default_tunables()
        for n, x in (tunables or {}).items():
            if n not in self.tunables:
                raise KeyError(f"{n} is not a tunable parameter of {self.info.model_name}")
            values[n] = x
        self.set(values)
        if p.ice_request is not None:  # the unreduced request, whatever a replay left
            self.set({"iceTorqueRequest": p.ice_request})
        self.set({"gearDemand": case.to_gear})
        vr_count = self._vr["shiftCount"]
        vr_request, vr_reduction = self._vr["iceTorqueRequest"], self._vr["torqueReductionRequest"]
        t, completed = p.time, False
        for _ in range(int(round(SHIFT_TIMEOUT / SAMPLE_STEP))):
            if p.ice_request is not None:
                # The engine controller takes the reduction asked at the last point off.
                reduction = self.fmu.getReal([vr_reduction])[0]
                request = max(p.ice_request - reduction, ZERO_NET_TORQUE_REQUEST)
                self.fmu.setReal([vr_request], [request])
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=SAMPLE_STEP)
            t = round(t + SAMPLE_STEP, 9)
            if self.fmu.getInteger([vr_count])[0] > p.shift_count:
                completed = True
                break
        out: dict[str, Any] = {}
        if self._real_metrics:
            reals = self.fmu.getReal([v.value_reference for v in self._real_metrics])
            out.update({v.name: r for v, r in zip(self._real_metrics, reals)})
        for v in self._other_metrics:
            out[v.name] = self.get(v.name)
        if not completed:
            out["lastShiftDuration"] = math.inf
        # (An unfinished shift's lastShift* outputs are the previous shift's.)
        locks = int(out["lastShiftOncomingLocks"]) if completed else 0
        out.update(locks=locks, completed=completed, engineRpm=p.engine_rpm,
                   vehicleSpeed=p.vehicle_speed, fullLoadTorque=p.full_load_torque,
                   iceTorque=p.ice_torque, mgTorque=p.mg_torque, acceleration=p.acceleration,
                   outputSpeed=p.output_speed)
        return out
