"""Running shifts on Dask: a LocalCluster by default, or an existing scheduler.

* :func:`connect`: ``scheduler=None`` starts a ``dask.distributed.LocalCluster`` of ``workers``
  single-threaded worker processes (nothing to start by hand; no dashboard, random ports, so
  that several runs on one machine do not collide); an address (``tcp://host:8786``) connects
  to a running cluster. On a remote cluster the package itself is uploaded to the workers
  (distributed's ``UploadDirectory`` plugin), and the FMU always travels as bytes
  (:class:`FmuBlob`), so the workers need the test venv's packages but no shared file system.
* Each worker process keeps one :class:`~shiftcal.rig.HybridRig` per FMU and vehicle
  parameters (:func:`_rig`): the FMU is unzipped and instantiated once, and each operating
  point's state before the shift is saved once and replayed for every trial.
"""

from __future__ import annotations

import atexit
import hashlib
import json
import logging
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from .cases import ShiftCase
from .rig import HybridRig

PACKAGE_DIR = Path(__file__).resolve().parent


@dataclass(frozen=True)
class FmuBlob:
    """An FMU's bytes with their SHA-256 (the workers' cache key)."""
    data: bytes
    digest: str

    @staticmethod
    def read(path: Path | str) -> "FmuBlob":
        data = Path(path).read_bytes()
        return FmuBlob(data, hashlib.sha256(data).hexdigest())


_RIGS: dict[str, HybridRig] = {}


@atexit.register
def _close_rigs() -> None:
    """Frees the worker's instances and removes its unzipped FMUs when the process ends."""
    for rig in _RIGS.values():
        rig.close()
    _RIGS.clear()
    shutil.rmtree(_folder(), ignore_errors=True)


def _folder() -> Path:
    return Path(tempfile.gettempdir()) / f"shiftcal-{os.getpid()}"


def _rig(blob: FmuBlob, parameters: Mapping[str, Any]) -> HybridRig:
    key = blob.digest + json.dumps(parameters, sort_keys=True)
    rig = _RIGS.get(key)
    if rig is None:
        folder = _folder()
        folder.mkdir(exist_ok=True)
        path = folder / f"{blob.digest[:16]}.fmu"
        if not path.is_file():
            path.write_bytes(blob.data)
        rig = HybridRig(path, parameters, name=f"shiftcal-{os.getpid()}-{len(_RIGS)}")
        _RIGS[key] = rig
    return rig


def run_cases(blob: FmuBlob, parameters: Mapping[str, Any], cases: Sequence[dict],
              tunables: Mapping[str, float] | None = None) -> list[dict]:
    """Task: the shift of every case with one set of tunable parameters."""
    rig = _rig(blob, parameters)
    return [rig.shift(ShiftCase.from_dict(c), tunables) for c in cases]


def run_trials(blob: FmuBlob, parameters: Mapping[str, Any], cases: Sequence[dict],
               trials: Sequence[Mapping[str, float]]) -> list[list[dict]]:
    """Task: for each trial (tunable parameters), the shift of every case."""
    rig = _rig(blob, parameters)
    parsed = [ShiftCase.from_dict(c) for c in cases]
    return [[rig.shift(c, t) for c in parsed] for t in trials]


def connect(scheduler: str | None, workers: int):
    """A ``distributed.Client`` (see the module docstring); close it when done."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler)
        from distributed.diagnostics.plugin import UploadDirectory
        # "all": the scheduler unpickles the task graph too, so it needs the package as well.
        client.register_plugin(UploadDirectory(str(PACKAGE_DIR), update_path=True, mode="all"))
        return client
    # Worker processes import this package by name: make sure they find it.
    tools = str(PACKAGE_DIR.parent)
    paths = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    if tools not in paths:
        os.environ["PYTHONPATH"] = os.pathsep.join([tools, *paths])
    # A fresh scratch folder: Dask puts its worker folder first on the workers' sys.path, so a
    # package uploaded there by an earlier run (UploadDirectory) would shadow this one.
    scratch = tempfile.mkdtemp(prefix="shiftcal-dask-")
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR,
                           local_directory=scratch)
    client = Client(cluster)
    client._shiftcal_cluster = cluster  # closed with the client by close()
    client._shiftcal_scratch = scratch
    return client


def close(client) -> None:
    """Frees the workers' instances and unzipped FMUs, then closes the client (and the
    LocalCluster it started)."""
    cluster = getattr(client, "_shiftcal_cluster", None)
    try:
        client.run(_close_rigs)
    finally:
        client.close()
    if cluster is not None:
        cluster.close()
        shutil.rmtree(client._shiftcal_scratch, ignore_errors=True)
