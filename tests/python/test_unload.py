"""The library unloads cleanly: after instances have lived and died in it, dlclose removes it
from the process, and loading it again gives the same results (no state survives in the
process, and no thread-local destructor pins the library)."""

import shutil

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import require_fmu

def _mapped(path: str) -> bool:
    with open("/proc/self/maps") as maps:
        return any(path in line for line in maps)


def _engage(unzipdir: str, md) -> tuple[float, float]:
    """An engagement with the default clutch; returns (final output speed, dissipated energy).
    fmpy's freeInstance also unloads the library (dlclose)."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="Clutch", instanceName="unload")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["solenoidCurrent"], vr["inputSpeedStart"]], [0.8, 200.0])
    fmu.exitInitializationMode()
    t = 0.0
    for _ in range(500):
        fmu.doStep(t, 1e-3)
        t += 1e-3
    out = tuple(fmu.getReal([vr["outputSpeed"], vr["dissipatedEnergy"]]))
    fmu.terminate()
    fmu.freeInstance()
    return out


def test_library_unloads_and_reloads(tmp_path):
    path = require_fmu("Clutch")
    md = read_model_description(str(path))
    unzipdir = extract(str(path), unzipdir=str(tmp_path / "Clutch"))
    so = f"{unzipdir}/binaries/linux64/Clutch.so"
    first = _engage(unzipdir, md)
    assert not _mapped(so), "the FMU library is still mapped after dlclose: it cannot be unloaded"
    second = _engage(unzipdir, md)
    assert not _mapped(so), "the FMU library is still mapped after the second dlclose"
    assert first == second, f"reloaded library gives other results: {first} vs {second}"
    shutil.rmtree(unzipdir)
