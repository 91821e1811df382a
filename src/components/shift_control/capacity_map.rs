//! An element's steady characteristic, solenoid current to capacity, and its inverse: how the
//! control turns a torque into a current.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CapacityMap {
    current: Vec<f64>,
    capacity: Vec<f64>,
    /// The action point: the largest current without capacity, to `CURRENT_RESOLUTION`.
    action: f64,
    /// The kiss point (see `kiss_current`).
    kiss: f64,
}

/// Resolution of the action point's and the kiss point's currents [A]. The map's samples are
/// 1/200 of the largest current apart, which on the default valves is 0.1 bar, as wide as the
/// seal friction's band.
const CURRENT_RESOLUTION: f64 = 1e-10;

/// The last x in [lo, hi] (to `CURRENT_RESOLUTION`) where the non-decreasing `reached(x)` does
/// not hold yet (`hi` if it never does), with `reached(lo)` false.
pub fn last_before(mut lo: f64, mut hi: f64, reached: impl Fn(f64) -> bool) -> f64 {
    if !reached(hi) {
        return hi;
    }
    while hi - lo > CURRENT_RESOLUTION {
        let mid = 0.5 * (lo + hi);
        if reached(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

impl CapacityMap {
    /// `capacity_at(current)` must be non-decreasing on [0, max_current]. `kiss` is the
    /// current the element waits at, ready to carry torque (at most the action point's).
    pub fn new(max_current: f64, capacity_at: impl Fn(f64) -> f64, kiss: f64) -> Self {
        let n = 200;
        let current: Vec<f64> = (0..=n).map(|k| max_current * k as f64 / n as f64).collect();
        let capacity: Vec<f64> = current.iter().map(|&i| capacity_at(i)).collect();
        let k = capacity.partition_point(|&c| c <= 0.0);
        let lo = current[k.saturating_sub(1)];
        let hi = current.get(k).copied().unwrap_or(lo);
        let action = last_before(lo, hi, |i| capacity_at(i) > 0.0);
        CapacityMap {
            current,
            capacity,
            action,
            kiss: kiss.clamp(0.0, action),
        }
    }

    /// Smallest current giving at least `capacity` (the largest current if none does).
    pub fn current_for(&self, capacity: f64) -> f64 {
        let k = self.capacity.partition_point(|&c| c < capacity);
        if k == 0 {
            return self.current[0];
        }
        if k >= self.capacity.len() {
            return *self.current.last().unwrap();
        }
        let (c0, c1) = (self.capacity[k - 1], self.capacity[k]);
        // The capacity rises from the action point, not from the sample below it.
        let i0 = if c0 <= 0.0 {
            self.action
        } else {
            self.current[k - 1]
        };
        let i1 = self.current[k];
        if c1 > c0 {
            i0 + (i1 - i0) * (capacity - c0) / (c1 - c0)
        } else {
            i1
        }
    }

    /// The current an element waits at, ready to carry torque: its piston rests on the plates
    /// without force, so the capacity follows the current within a valve time constant.
    pub fn kiss_current(&self) -> f64 {
        self.kiss
    }

    /// The largest current without capacity.
    pub fn action_current(&self) -> f64 {
        self.action
    }

    pub fn full_capacity(&self) -> f64 {
        *self.capacity.last().unwrap()
    }
}
