"""What an FMU declares, read from its modelDescription: the one source of truth.

The tools never keep their own list of the FMU's variables: the calibratable parameters are
the FMU's *tunable* parameters (with their start, min and max), the metrics are its
``lastShift*`` outputs. A search configuration only says which of them to search, by name.

Name mapping: the HybridVehicle declares the transmission's tunable shift parameters under
``gearbox.shift.*``, the Gearbox at the top level as ``shift.*`` (the same Rust reader serves
both, src/models/transmission_params.rs). :func:`to_gearbox_name` and
:func:`to_vehicle_name` turn one into the other.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description

#: Prefix of the transmission's parameters in the HybridVehicle.
VEHICLE_PREFIX = "gearbox."


@dataclass(frozen=True)
class Variable:
    name: str
    value_reference: int
    type: str  # "Real", "Integer", "Boolean", ...
    causality: str
    variability: str
    start: float | int | bool | None
    min: float | None
    max: float | None
    unit: str | None
    description: str


def _number(text: object) -> float | None:
    return None if text is None else float(text)


def _start(type_: str, start: object) -> float | int | bool | None:
    if start is None:
        return None
    if type_ == "Boolean":
        return str(start).lower() in ("true", "1")
    if type_ in ("Integer", "Enumeration"):
        return int(start)
    return float(start)


class ModelInfo:
    """The variables of one FMU (``path``: the .fmu file or an unzipped folder)."""

    def __init__(self, path: Path | str):
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self.variables: dict[str, Variable] = {}
        for v in self.md.modelVariables:
            self.variables[v.name] = Variable(
                name=v.name,
                value_reference=v.valueReference,
                type=v.type,
                causality=v.causality,
                variability=v.variability,
                start=_start(v.type, v.start),
                min=_number(v.min),
                max=_number(v.max),
                unit=v.unit or (v.declaredType.unit if v.declaredType is not None else None),
                description=v.description or "",
            )

    @property
    def model_name(self) -> str:
        return self.md.modelName

    def __getitem__(self, name: str) -> Variable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.model_name} has no variable named {name!r}") from None

    def tunable_parameters(self) -> list[Variable]:
        """The Real parameters a master may change between steps (the shift calibration)."""
        return [v for v in self.variables.values()
                if v.causality == "parameter" and v.variability == "tunable" and v.type == "Real"]

    def metric_outputs(self) -> list[Variable]:
        """The shift-quality outputs of the last completed shift, and ``shiftCount``."""
        return [v for v in self.variables.values()
                if v.causality == "output" and (v.name.startswith("lastShift") or v.name == "shiftCount")]

    def check_parameter_value(self, name: str, value: float) -> None:
        """Raises ValueError when ``value`` is outside the declared range of parameter ``name``."""
        v = self[name]
        if v.causality != "parameter":
            raise ValueError(f"{name} is not a parameter of {self.model_name} (causality {v.causality})")
        if (v.min is not None and value < v.min) or (v.max is not None and value > v.max):
            raise ValueError(f"{name} = {value} is outside its range [{v.min}, {v.max}]")


def to_gearbox_name(vehicle_name: str) -> str:
    """``gearbox.shift.fillPulseTime`` (HybridVehicle) -> ``shift.fillPulseTime`` (Gearbox)."""
    if not vehicle_name.startswith(VEHICLE_PREFIX):
        raise ValueError(f"{vehicle_name} is not a transmission parameter of the HybridVehicle "
                         f"(no {VEHICLE_PREFIX!r} prefix)")
    return vehicle_name[len(VEHICLE_PREFIX):]


def to_vehicle_name(gearbox_name: str) -> str:
    """``shift.fillPulseTime`` (Gearbox) -> ``gearbox.shift.fillPulseTime`` (HybridVehicle)."""
    return VEHICLE_PREFIX + gearbox_name
