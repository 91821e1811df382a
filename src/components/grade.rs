//! A road grade with its cosine and sine, computed once per value of the grade.
//!
//! The grade is an input held over a communication step, while the vehicle's loads use its
//! cosine (rolling resistance, axle loads) and sine (climbing force, load transfer) at every
//! internal step: four transcendental calls a step for a value that rarely changes.

/// Grade angle [rad] and its cosine and sine (`libm`, bit-identical on every platform).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grade {
    pub angle: f64,
    pub cos: f64,
    pub sin: f64,
}

impl Grade {
    pub fn new(angle: f64) -> Self {
        Grade {
            angle,
            cos: libm::cos(angle),
            sin: libm::sin(angle),
        }
    }

    /// `cached` if it is for the same angle (bit for bit), else a new one stored there.
    pub fn cached(cached: &mut Option<Grade>, angle: f64) -> Grade {
        match *cached {
            Some(g) if g.angle.to_bits() == angle.to_bits() => g,
            _ => {
                let g = Grade::new(angle);
                *cached = Some(g);
                g
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cache_returns_the_same_bits_as_a_fresh_computation() {
        let mut cache = None;
        for angle in [0.0, 0.05, 0.05, -0.1, 0.0, -0.0] {
            let g = Grade::cached(&mut cache, angle);
            assert_eq!(g, Grade::new(angle));
            assert_eq!(cache, Some(g));
        }
    }
}
