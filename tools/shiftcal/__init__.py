"""Shift calibration workbench of powertrain-fmu (issue 11, sections 3 and 4).

* :mod:`shiftcal.model`: what the FMU declares (tunable shift parameters with their ranges,
  the shift-quality outputs), read from its modelDescription by name; the name mapping
  between HybridVehicle (``gearbox.shift.*``) and Gearbox (``shift.*``).
* :mod:`shiftcal.cases`: the shift map's cases (shift type x gear pair x load x speed).
* :mod:`shiftcal.rig`: one HybridVehicle instance (fmpy) that sets up an operating point, saves
  the FMU state before the shift and replays the shift with any tunable parameters.
* :mod:`shiftcal.objective`: the targets, pass/fail, and the calibration objective.
* :mod:`shiftcal.parallel`: Dask (LocalCluster by default, or a scheduler address).
* :mod:`shiftcal.shiftmap` and :mod:`shiftcal.calibrate`: the two commands
  (``python -m shiftcal shiftmap|calibrate``; ``cargo xtask shiftmap|calibrate`` run them).
"""
