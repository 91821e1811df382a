"""Derived limits of the shift map (issue 11: "state where a target is physically out of reach").

A shift must change the speed of everything that turns with the gearbox input by
``dw = w_in(new gear) - w_in(old gear)``. In the inertia phase the input is decoupled from the
vehicle by a slipping element, so the torque that changes its speed, ``J_in dw/dt``, passes
through the controlling element to the wheels and appears in the vehicle's acceleration. The
part-load targets ask for both: the shift within 1.0 s of the demand, and the filtered
longitudinal jerk at most 10 m/s3. This module derives, for each map shift, from the FMU's
parameters and the shift's steady operating point, how far any calibration can go:

* :func:`jerk_bound`: the smallest peak jerk of *any* shift within a given duration;
* :func:`duration_bound`: the shortest duration of any shift whose peak jerk stays within a
  given limit.

The two are the same inequality solved for the other variable, so at part load "the 1.0 s is
out of reach within 10 m/s3" and "10 m/s3 is out of reach within 1.0 s" hold together
(:attr:`Bound.limited`). A failure of such a shift is *beyond the derived limit*: no
calibration of the pressure control meets both targets. Any other failure is a *control
shortfall*.

Model (each assumption says in which direction it errs; all keep the bound a lower bound
except the two marked "approximation", which the map checks: a measured shift that beats the
bound proves the bound wrong, :mod:`tests/python/test_shiftcal_bounds.py`):

1. **Input inertia.** K0 closed locks the input planetary set (the map's operating points), so
   engine, DMF, MG and carrier turn as one block:
   ``J_in = ice.inertia + dmf.primaryInertia + dmf.secondaryInertia + mg.inertia +
   inputPgs.carrierInertia`` (0.39 kg m2 by default). The gearbox members that also change
   speed are left out (a smaller J_in: a lower bound). The DMF spring is taken as stiff
   (approximation: its 13 Hz mode is short against an inertia phase of 0.3 s or more).
2. **Input torque** ``T_in = iceTorque + mgTorque`` (the block), constant through the shift
   except where the gearbox asks for a change: in a power-on upshift the rig reduces the engine's
   torque by ``torqueReductionRequest`` (that only moves the level the element passes), and in a
   coast downshift (the input speeding up with ``T_in <= 0``) the HybridVehicle's MG adds the
   torque increase its gearbox asks for (``gearbox.shift.inertiaCoastDownshiftAssist``). A source that
   can speed the input up itself need not take ``J_in dw/dt`` from the vehicle: for those
   shifts any calibration may leave the inertia pulse to the MG, so the bound takes its area as
   0 (only the change of level from ``a0`` to ``a1`` remains; the MG's own limits are left out:
   a lower bound).
3. **Which element controls** the inertia phase (the one that slips with torque towards the new
   speed), from the direction of the speed change and the sign of T_in (not the case's label:
   at zero load the map's "power-on" downshift runs with the engine's drag and is a coast
   downshift): the input slowing (upshift) with T_in >= 0, the oncoming element (ratio
   ``r_to``); with T_in < 0 either (the off-going may release, the oncoming pull; both
   evaluated, the smaller bound kept); the input speeding up (downshift) with T_in <= 0, the
   oncoming element (``r_to``); with T_in > 0 the off-going element releases (``r_from``),
   but at most T_in: a deviation beyond ``T_in r_from k / m_out`` needs the oncoming element's
   help, which takes torque from the output at the larger ratio, so beyond that knee each m/s2
   of deviation is worth only ``r_from / r_to`` of the area (:meth:`Pulse.worth`). While
   element c slips, the vehicle sees
   ``a = (T_c r_c k - R) / m_out`` and the input ``J_in dw/dt = T_in - T_c``, so the
   acceleration differs from the level ``a_n = (T_in r_c k - R) / m_out`` by
   ``-J_in (dw/dt) r_c k / m_out``, whose integral over the inertia phase is
   ``A = J_in |dw| r_c k / m_out`` (m/s) - whatever the calibration does.
   ``k = eta fd / r_wheel`` with ``eta`` the product of the final-drive and both mesh
   efficiencies (the smallest transfer: a lower bound).
4. **Masses.** ``m_out = vehicle.mass + (wheelCount wheelInertia + finalDrive.inertia fd^2) /
   r_wheel^2`` (everything on the wheel side of the slipping element; the gearbox output members
   are left out, < 0.1 %). In a locked gear g the input block turns with the vehicle:
   ``m_g = m_out + J_in (r_g fd / r_wheel)^2``. The steady accelerations before and after the
   shift are ``a0`` (measured at the operating point) and
   ``a1 = (T_in r_to k - R) / m_to``, with the road load ``R`` taken from a0 (constant over the
   shift: the speed changes by under 5 %). The efficiency in these levels is uncertain (it
   depends on the gear and the direction of power flow, approximation): ``eta``, 1 and ``1 / eta``
   are evaluated and the smallest bound kept.
5. **The speed step** ``|dw|`` is the sync step at the start speed, ``|r_to - r_from| w_out``,
   corrected for the output's own speed change during the inertia phase: the input ends at
   ``r_to w_out(end)``, and ``w_out`` moves by ``(fd / r_wheel)`` times the integral of the
   acceleration, ``a_n T_i + A`` (sign included), ``T_i`` at most the whole duration; the
   smaller |dw| of ``T_i = 0`` and ``T_i = duration`` is kept.
6. **Jerk-limited profile.** Relative to a_n (sign chosen so the inertia pulse is positive),
   the acceleration starts at ``e_s = s (a0 - a_n)``, ends at ``e_e = s (a1 - a_n)`` and must
   contain a hump of area A, all within the duration D, with |de/dt| <= J. The largest area
   any such profile can have above zero is that of the tent ``min(e_s + J t, e_e + J (D - t))``
   (it bounds every such profile from above), peak ``p = (J D + e_s + e_e) / 2``, area
   ``(p^2 - max(e_s, 0)^2 + p^2 - max(e_e, 0)^2) / (2 J)``. The smallest J whose tent holds A
   is the bound (bisection: the area grows with J). With ``e_s = e_e = 0`` this is the closed
   form ``J = 4 A / D^2`` of a symmetric triangle. The driven axle's grip caps the profile on
   the pulse's side (:meth:`Driveline.grip_limits`: ``|F| <= mu N``, rear-axle load
   ``N = m g share + m a h / L``), which cuts the tent's tip off: area less ``(p - cap)^2 / J``.
7. **The jerk metric's filter.** ``lastShiftPeakJerk`` is the largest slope of the
   acceleration through a first-order filter of ``gearbox.shift.jerkFilterTimeConstant``
   ``tau`` (10 ms). For the filtered signal y, ``a - y = tau dy/dt`` exactly, so over the
   inertia phase the area of y falls short of A by at most ``tau`` times the change of y, at
   most ``tau p`` (no undershoot below the level, approximation), and y may still be above its
   final value by ``tau J`` at the end. The bound is the tent argument applied to y:
   area ``>= A - tau p`` and end value ``e_e + tau J``. The tyre's relaxation (its length over
   the speed, about 20 ms at 10 m/s) is a further lag of the same kind between the wheel torque
   and the vehicle's acceleration; it is not modelled (approximation).

The whole duration from the demand counts (no minimum fill time is deducted, although the
oncoming element cannot carry torque before its piston reaches the plates): a lower bound.
At full load the issue sets no jerk target, and without one the torque that can change the
input speed is limited only by the elements' capacity: no duration bound is derived there
(:attr:`Bound.duration_bound` is 0).

Worked example, the map's "power-on upshift 1->2 load 0.5 medium" (2026-12-20 map): steady
before the demand T_in = 163.7 N m (engine; MG 0), a0 = 1.883 m/s2, w_out = 104.53 rad/s;
ratios 3.5304 -> 2.1397, so the sync step is 1.3907 x 104.53 = 145.4 rad/s. J_in = 0.39 kg m2,
m_out = 2150 + (4 x 1.0 + 0.02 x 3.5^2) / 0.36^2 = 2182.75 kg, eta = 0.97 x 0.985 x 0.985 =
0.9363, k = eta x 3.5 / 0.36 = 9.103 1/m: A per rad/s c = 0.39 x 2.1397 x 9.103 / 2182.75 =
3.48e-3, and with the output's speed change over a 1.0 s inertia phase |dw| = 112.4 rad/s,
A = 0.391 m/s. The locked masses are m_1 = 2642.2 and m_2 = 2351.5 kg; with the levels at
efficiency 1/eta the acceleration starts e_s = 0.687 m/s2 above a_n and ends 0.086 below it.
The tent needs J >= 0.93 m/s3 to hold A within 1.0 s (filter included), and at 10 m/s3 the
shift could be as short as 0.285 s. Measured with the default calibration: 25.8 m/s3 in
0.746 s, a control shortfall by a factor 28.

What the bounds say about the map (2026-12-21, tenth session, default vehicle and calibration):
the largest jerk bound within 1.0 s is 4.2 m/s3 (kickdown 2->1 at full load, high speed; the
coast downshifts, whose inertia torque may come from the MG, at most 0.59) and the longest
part-load duration bound within 10 m/s3 is 0.575 s (kickdown 2->1 at 0.25 load, high speed): no
part-load shift is beyond the derived limit; its failures are control shortfalls. The closest
any measured shift comes to its bound is 2.2 x (kickdown 4->2 at full load, high speed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping

from .cases import ShiftCase, ShiftKind

#: Parameters the bounds read (HybridVehicle names, SI units).
PARAMETER_NAMES = (
    "gearbox.pgs1.sunTeeth", "gearbox.pgs1.ringTeeth", "gearbox.ravigneaux.smallSunTeeth",
    "gearbox.ravigneaux.largeSunTeeth", "gearbox.ravigneaux.ringTeeth",
    "gearbox.pgs1.meshEfficiency", "gearbox.ravigneaux.meshEfficiency",
    "finalDrive.ratio", "finalDrive.efficiency", "finalDrive.inertia",
    "vehicle.mass", "vehicle.wheelRadius", "vehicle.wheelInertia", "vehicle.wheelCount",
    "ice.inertia", "dmf.primaryInertia", "dmf.secondaryInertia", "mg.inertia",
    "inputPgs.carrierInertia", "gearbox.shift.jerkFilterTimeConstant",
    "road.frictionCoefficient", "vehicle.drivenAxleLoadShare", "vehicle.cgHeight", "vehicle.wheelbase",
)
GRAVITY = 9.80665


def lepelletier_ratio(gear: int, pgs1_sun: float, pgs1_ring: float, small_sun: float,
                      large_sun: float, ring: float) -> float:
    """Input over output speed of ``gear`` 1..6 (the Lepelletier closed forms of the spec,
    section 4: PGS1 with its sun held feeds the Ravigneaux set at i0 = 1 + sun/ring)."""
    i0 = 1.0 + pgs1_sun / pgs1_ring
    return {
        1: i0 * ring / small_sun,
        2: i0 * (1.0 + large_sun / small_sun) / (1.0 + large_sun / ring),
        3: i0,
        4: 1.0 / (1.0 - (small_sun / ring) * (1.0 - 1.0 / i0)),
        5: 1.0 / (1.0 + (large_sun / ring) * (1.0 - 1.0 / i0)),
        6: 1.0 / (1.0 + large_sun / ring),
    }[gear]


@dataclass(frozen=True)
class Driveline:
    """What the bounds need of the vehicle, from its parameters (see the module docstring)."""

    ratios: dict[int, float]
    final_drive: float
    wheel_radius: float
    efficiency: float  # final drive x both mesh efficiencies
    input_inertia: float  # kg m2, the K0-locked input block
    out_mass: float  # kg, vehicle plus everything on the wheel side of the gearbox
    filter_time: float  # s, the jerk metric's filter
    body_mass: float  # kg, vehicle.mass
    grip: float  # road.frictionCoefficient (peak)
    axle_share: float  # static share of the weight on the driven axle
    transfer: float  # cgHeight / wheelbase

    @staticmethod
    def from_parameters(p: Mapping[str, Any]) -> "Driveline":
        """``p``: parameter values by name (the modelDescription start values, overridden by
        the vehicle file), at least :data:`PARAMETER_NAMES`."""
        missing = [n for n in PARAMETER_NAMES if n not in p]
        if missing:
            raise KeyError(f"parameters missing for the derived limits: {missing}")
        f = {n: float(p[n]) for n in PARAMETER_NAMES}
        ratios = {g: lepelletier_ratio(g, f["gearbox.pgs1.sunTeeth"], f["gearbox.pgs1.ringTeeth"],
                                       f["gearbox.ravigneaux.smallSunTeeth"],
                                       f["gearbox.ravigneaux.largeSunTeeth"],
                                       f["gearbox.ravigneaux.ringTeeth"]) for g in range(1, 7)}
        r, fd = f["vehicle.wheelRadius"], f["finalDrive.ratio"]
        wheel_side = f["vehicle.wheelCount"] * f["vehicle.wheelInertia"] + f["finalDrive.inertia"] * fd * fd
        return Driveline(
            ratios=ratios, final_drive=fd, wheel_radius=r,
            efficiency=f["finalDrive.efficiency"] * f["gearbox.pgs1.meshEfficiency"]
            * f["gearbox.ravigneaux.meshEfficiency"],
            input_inertia=f["ice.inertia"] + f["dmf.primaryInertia"] + f["dmf.secondaryInertia"]
            + f["mg.inertia"] + f["inputPgs.carrierInertia"],
            out_mass=f["vehicle.mass"] + wheel_side / (r * r),
            filter_time=f["gearbox.shift.jerkFilterTimeConstant"],
            body_mass=f["vehicle.mass"], grip=f["road.frictionCoefficient"],
            axle_share=f["vehicle.drivenAxleLoadShare"],
            transfer=f["vehicle.cgHeight"] / f["vehicle.wheelbase"],
        )

    def grip_limits(self, road: float) -> tuple[float, float]:
        """Smallest and largest vehicle acceleration the driven axle's grip allows against the
        road load ``road`` (N): ``|F| <= mu N`` with the axle load
        ``N = m g share + m a h / L`` and ``a = (F - road) / m``."""
        mu, g, m = self.grip, GRAVITY, self.body_mass
        a_max = (mu * g * self.axle_share - road / m) / (1.0 - mu * self.transfer)
        a_min = -(mu * g * self.axle_share + road / m) / (1.0 + mu * self.transfer)
        return a_min, a_max

    def locked_mass(self, gear: int) -> float:
        """Effective mass in a locked gear: the input block turns with the vehicle."""
        g = self.ratios[gear] * self.final_drive / self.wheel_radius
        return self.out_mass + self.input_inertia * g * g


@dataclass(frozen=True)
class OperatingPoint:
    """The steady state just before the demand (the rig's ``iceTorque + mgTorque``,
    ``vehicleAcceleration``, ``gearboxOutputSpeed``)."""

    input_torque: float  # N m at the gearbox input
    acceleration: float  # m/s2
    output_speed: float  # rad/s, gearbox output


@dataclass(frozen=True)
class Pulse:
    """The jerk-limited profile problem of one shift (module docstring, items 3-6), relative
    to the level a_n and signed so that the inertia pulse is positive."""

    area: float  # A, m/s
    start: float  # e_s, m/s2
    end: float  # e_e, m/s2
    cap: float = math.inf  # the grip limit on the pulse's side, m/s2
    #: Deviation up to which the pulse is bought at the controlling ratio (a kickdown's
    #: off-going element can release at most T_in); beyond it each m/s2 buys only ``beyond``
    #: of the area (the oncoming element's help at the larger ratio: r_from / r_to).
    knee: float = math.inf
    beyond: float = 1.0

    def worth(self, e: float) -> float:
        """Area rate of a deviation e (m/s2 -> m/s per s)."""
        if e <= 0.0:
            return 0.0
        return e if e <= self.knee else self.knee + self.beyond * (e - self.knee)

    def worth_integral(self, e: float) -> float:
        """The integral of :meth:`worth` from 0 to e."""
        if e <= 0.0:
            return 0.0
        if e <= self.knee:
            return 0.5 * e * e
        x = e - self.knee
        return 0.5 * self.knee * self.knee + self.knee * x + 0.5 * self.beyond * x * x


def tent_area(jerk: float, duration: float, start: float, end: float,
              cap: float = math.inf, pulse: "Pulse | None" = None) -> tuple[float, float]:
    """Largest area above zero (weighted by ``pulse.worth`` where given) of a profile from
    ``start`` to ``end`` within ``duration`` with slope at most ``jerk`` and values at most
    ``cap``, and the (capped) tent's peak; area -1 where the slope cannot even join the end
    points. Each ramp from u to p contributes (G(p) - G(max(u, 0))) / J, G the integral of the
    worth; a tip cut off by the cap is a plateau of width 2 (p_tent - cap) / J."""
    if jerk <= 0.0 or jerk * duration < abs(end - start):
        return -1.0, max(start, end)
    p_tent = 0.5 * (jerk * duration + start + end)
    if p_tent <= 0.0:
        return 0.0, p_tent
    weight = pulse or Pulse(area=0.0, start=start, end=end)
    p = min(p_tent, max(cap, start, end))
    g = weight.worth_integral
    area = (2.0 * g(p) - g(start) - g(end)) / jerk
    area += weight.worth(p) * 2.0 * (p_tent - p) / jerk
    return area, p


def _feasible(pulse: Pulse, jerk: float, duration: float, tau: float) -> bool:
    """Whether a filtered profile of peak slope ``jerk`` fits the pulse within ``duration``
    (module docstring, items 6 and 7)."""
    area, peak = tent_area(jerk, duration, pulse.start, pulse.end + tau * jerk, pulse.cap, pulse)
    return area >= pulse.area - tau * max(peak, 0.0)


def _smallest_feasible(feasible: Callable[[float], bool], cap: float) -> float:
    """The smallest x > 0 with ``feasible(x)`` (feasibility grows with x), by doubling from 1
    then 60 bisections; inf if none up to ``cap``."""
    lo, hi = 0.0, 1.0
    while not feasible(hi):
        hi *= 2.0
        if hi > cap:
            return math.inf
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    return hi


def min_jerk(pulse: Pulse, duration: float, tau: float) -> float:
    """The smallest peak jerk (m/s3) of any profile that fits the pulse within ``duration``."""
    if duration <= 0.0:
        return math.inf
    return _smallest_feasible(lambda jerk: _feasible(pulse, jerk, duration, tau), 1e7)


def min_duration(pulse: Pulse, jerk: float, tau: float) -> float:
    """The shortest duration (s) in which a profile of peak jerk ``jerk`` fits the pulse."""
    return _smallest_feasible(lambda duration: _feasible(pulse, jerk, duration, tau), 1e4)


def controlling_ratios(r_from: float, r_to: float, input_torque: float) -> list[float]:
    """Ratio of the element(s) that can control the inertia phase (module docstring, item 3),
    from the direction of the speed change and the sign of the input torque (not the case's
    label: a zero-load "power-on" downshift with the engine's drag is a coast downshift)."""
    if r_to > r_from:  # downshift: the input speeds up
        return [r_from] if input_torque > 0.0 else [r_to]
    return [r_from, r_to] if input_torque < 0.0 else [r_to]


def pulses(case: ShiftCase, d: Driveline, op: OperatingPoint, duration: float) -> list[Pulse]:
    """Every variant of the profile problem (controlling element, efficiency in the levels,
    inertia-phase length for the output's speed change) whose bound is evaluated; the smallest
    bound of them is the shift's (module docstring, items 3-5)."""
    r_from, r_to = d.ratios[case.from_gear], d.ratios[case.to_gear]
    fd_r = d.final_drive / d.wheel_radius
    d0 = (r_to - r_from) * op.output_speed
    sigma = 1.0 if d0 >= 0.0 else -1.0
    s = -sigma  # the input speeds up (sigma > 0): the pulse is a dip in acceleration
    out = []
    for r_c in controlling_ratios(r_from, r_to, op.input_torque):
        c = d.input_inertia * r_c * d.efficiency * fd_r / d.out_mass  # A per rad/s
        for eta in (d.efficiency, 1.0, 1.0 / d.efficiency):
            t = op.input_torque * eta * fd_r
            road = t * r_from - op.acceleration * d.locked_mass(case.from_gear)
            a1 = (t * r_to - road) / d.locked_mass(case.to_gear)
            a_n = (t * r_c - road) / d.out_mass
            a_min, a_max = d.grip_limits(road)
            cap = a_max - a_n if s > 0 else a_n - a_min
            # a kickdown's off-going element releases at most T_in: beyond, the oncoming helps
            knee = (op.input_torque * r_c * d.efficiency * fd_r / d.out_mass
                    if r_to > r_from and r_c == r_from else math.inf)
            beyond = r_from / r_to if math.isfinite(knee) else 1.0
            # item 2: a coast downshift's inertia torque may come from the MG instead
            assisted = r_to > r_from and op.input_torque <= 0.0
            for t_i in (0.0, duration):
                dw = (abs(d0) + sigma * r_to * fd_r * a_n * t_i) / (1.0 + r_to * fd_r * c)
                dw = max(dw, 0.0)
                out.append(Pulse(area=0.0 if assisted else c * dw, start=s * (op.acceleration - a_n),
                                 end=s * (a1 - a_n), cap=cap, knee=knee, beyond=beyond))
    return out


@dataclass(frozen=True)
class Bound:
    """The derived limits of one shift."""

    jerk_bound: float  # m/s3: no shift within ``max_duration`` has a smaller peak jerk
    duration_bound: float  # s: no shift within ``max_jerk`` is shorter (0: none derived)
    part_load: bool
    max_duration: float
    max_jerk: float

    @property
    def limited(self) -> bool:
        """The part-load targets cannot both be met (no calibration can)."""
        return self.part_load and self.jerk_bound > self.max_jerk


def jerk_bound(case: ShiftCase, d: Driveline, op: OperatingPoint, duration: float) -> float:
    """The smallest peak filtered jerk of any shift of ``case`` completing within
    ``duration`` (module docstring)."""
    return min(min_jerk(p, duration, d.filter_time) for p in pulses(case, d, op, duration))


def duration_bound(case: ShiftCase, d: Driveline, op: OperatingPoint, jerk: float) -> float:
    """The shortest duration of any shift of ``case`` whose peak filtered jerk is at most
    ``jerk``. The output's speed change (item 5) is taken over a 2 s inertia phase, longer than
    any bound found, so the |dw| used is never too large."""
    return min(min_duration(p, jerk, d.filter_time) for p in pulses(case, d, op, 2.0))


def bound_of(case: ShiftCase, d: Driveline, op: OperatingPoint, max_duration: float,
             max_jerk: float) -> Bound:
    part = case.part_load
    return Bound(
        jerk_bound=jerk_bound(case, d, op, max_duration),
        duration_bound=duration_bound(case, d, op, max_jerk) if part else 0.0,
        part_load=part, max_duration=max_duration, max_jerk=max_jerk,
    )


def operating_point(metrics: Mapping[str, Any]) -> OperatingPoint:
    """The operating point of a rig result (:meth:`shiftcal.rig.HybridRig.shift`)."""
    return OperatingPoint(input_torque=float(metrics["iceTorque"]) + float(metrics["mgTorque"]),
                          acceleration=float(metrics["acceleration"]),
                          output_speed=float(metrics["outputSpeed"]))


def parameters_of(info: Any, overrides: Mapping[str, Any]) -> dict[str, float]:
    """The values of :data:`PARAMETER_NAMES`: ``overrides`` (the vehicle file) where given,
    else the FMU's start values (``info``: a :class:`shiftcal.model.ModelInfo`)."""
    return {n: float(overrides[n]) if n in overrides else float(info[n].start) for n in PARAMETER_NAMES}
