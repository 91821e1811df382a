//! A one-dimensional look-up table with linear interpolation.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table1D {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table1D {
    /// Checks that the breakpoints are finite and strictly increasing; `name` is used in the
    /// error message (e.g. "valve.current").
    pub fn new(x: Vec<f64>, y: Vec<f64>, name: &str) -> Result<Self, String> {
        if x.len() != y.len() || x.len() < 2 {
            return Err(format!(
                "{name}: a table needs at least two breakpoints and one value per breakpoint"
            ));
        }
        for (i, w) in x.windows(2).enumerate() {
            if w[1] <= w[0] || w[1].is_nan() || w[0].is_nan() {
                return Err(format!(
                    "{name}[{}] = {} must be greater than {name}[{}] = {}: breakpoints must be strictly increasing",
                    i + 2,
                    w[1],
                    i + 1,
                    w[0]
                ));
            }
        }
        if x.iter().chain(&y).any(|v| !v.is_finite()) {
            return Err(format!("{name}: table entries must be finite"));
        }
        Ok(Table1D { x, y })
    }

    /// Linear interpolation; outside the breakpoints the end values hold (documented at each
    /// use: e.g. a valve cannot deliver more than its supply pressure).
    pub fn eval(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.y[0];
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        // Few breakpoints: a linear scan beats a binary search.
        let mut i = 1;
        while self.x[i] < x {
            i += 1;
        }
        let (x0, x1, y0, y1) = (self.x[i - 1], self.x[i], self.y[i - 1], self.y[i]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    pub fn x(&self) -> &[f64] {
        &self.x
    }

    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Whether the values never decrease.
    pub fn is_monotone(&self) -> bool {
        self.y.windows(2).all(|w| w[1] >= w[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_holds_ends() {
        let t = Table1D::new(vec![0.0, 1.0, 3.0], vec![0.0, 10.0, 30.0], "t").unwrap();
        assert_eq!(t.eval(0.5), 5.0);
        assert_eq!(t.eval(2.0), 20.0);
        assert_eq!(t.eval(-1.0), 0.0);
        assert_eq!(t.eval(5.0), 30.0);
    }

    #[test]
    fn rejects_non_increasing_breakpoints_naming_the_entry() {
        let e =
            Table1D::new(vec![0.0, 1.0, 1.0], vec![0.0, 1.0, 2.0], "valve.current").unwrap_err();
        assert!(e.contains("valve.current[3]"), "{e}");
    }
}
