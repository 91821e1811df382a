//! Performance tests, each run with and without the MG's boost (HybridController parameter
//! `hcu.boost`), warm engine, nominal start SOC, level road unless stated:
//!
//! * 0–100 km/h: target speed 250 km/h from standstill (full demand), time until the vehicle
//!   reaches 100 km/h.
//! * 80–120 km/h in kickdown: the trace ramps to 80 km/h in 25 s and holds it until
//!   [`KICKDOWN_AT`]; then the target jumps to 250 km/h (full demand, the TCU downshifts on
//!   load); time from the jump to 120 km/h.
//! * Top speed: target 300 km/h for [`TOP_SPEED_SECONDS`]; the highest speed reached, and the
//!   mean over the last 10 s (what the vehicle holds, with the battery as it is by then).
//! * Steepest start grade: the vehicle stands on a constant grade (`roadGrade`, rad) and the
//!   target ramps to 20 km/h in 5 s; it "starts" if after [`GRADE_SECONDS`] it has covered
//!   at least [`GRADE_DISTANCE_M`] forwards and drives at least [`GRADE_SPEED_KMH`]. Bisection
//!   over the grade angle in [0, 0.5 rad] (the input's range).

use std::path::Path;

use serde_json::json;

use super::drive_cycle::{BoxError, Cycle, RunExtras, RunOutput};
use super::{Columns, Progress, Rig};

pub const BOOST: &str = "hcu.boost";
pub const KICKDOWN_AT: f64 = 55.0;
pub const TOP_SPEED_SECONDS: f64 = 240.0;
pub const GRADE_SECONDS: f64 = 30.0;
pub const GRADE_DISTANCE_M: f64 = 30.0;
pub const GRADE_SPEED_KMH: f64 = 10.0;
/// Largest grade angle the vehicle's `roadGrade` input accepts, rad.
pub const GRADE_MAX_RAD: f64 = 0.5;
const BISECTIONS: usize = 10;
const BISECTIONS_QUICK: usize = 3;
/// Rows every step in the timed tests (0.01 s resolution).
const FINE: f64 = 0.01;

/// The results of one boost setting.
#[derive(Clone, Debug, Default)]
pub struct Performance {
    pub boost: bool,
    pub t_0_100: Option<f64>,
    pub t_80_120: Option<f64>,
    /// Vehicle speed at the kickdown, km/h, and the gears just before and lowest after.
    pub kickdown_speed_kmh: f64,
    pub kickdown_gears: (i32, i32),
    pub top_speed_kmh: f64,
    pub top_speed_held_kmh: f64,
    /// Steepest grade the vehicle starts on, rad; `at_limit` if it started on the largest.
    pub grade_rad: f64,
    pub grade_at_limit: bool,
}

/// How many runs [`run_all`] makes.
pub fn run_count(quick: bool, has_boost: bool) -> usize {
    let per_setting = 3 + if quick { BISECTIONS_QUICK } else { BISECTIONS };
    per_setting * if has_boost { 2 } else { 1 }
}

fn trace(name: &str, points: &[(f64, f64)]) -> Cycle {
    Cycle {
        name: name.to_owned(),
        time: points.iter().map(|p| p.0).collect(),
        speed_kmh: points.iter().map(|p| p.1).collect(),
    }
}

/// First time (linearly interpolated) at or after `after` the speed reaches `kmh`.
fn time_to(run: &RunOutput, kmh: f64, after: f64) -> Option<f64> {
    let s = Columns::new(run).series("vehicleSpeed");
    let v = kmh / 3.6;
    s.windows(2)
        .filter(|w| w[1].0 >= after)
        .find(|w| w[1].1 >= v)
        .map(|w| {
            if w[0].1 >= v || w[1].1 == w[0].1 {
                w[1].0
            } else {
                w[0].0 + (v - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0)
            }
        })
}

pub fn run_all(
    rig: &Rig,
    quick: bool,
    has_boost: bool,
    out: &Path,
    progress: &mut Progress,
) -> Result<Vec<Performance>, BoxError> {
    let settings: &[bool] = if has_boost { &[true, false] } else { &[true] };
    let mut results = Vec::new();
    for &boost in settings {
        let ctl: Vec<(&str, serde_json::Value)> = if has_boost {
            vec![(BOOST, json!(boost))]
        } else {
            Vec::new()
        };
        let label = if boost { "with boost" } else { "without boost" };
        let none = RunExtras::default();
        let mut p = Performance {
            boost,
            ..Default::default()
        };

        let full = trace("full-load", &[(0.0, 250.0), (1.0, 250.0)]);
        let run = rig.run(&full, 40.0, FINE, &none, &[], &ctl)?;
        p.t_0_100 = time_to(&run, 100.0, 0.0);
        progress.done(&format!("0–100 km/h {label}: {:?} s", p.t_0_100));

        let kd = trace(
            "kickdown",
            &[
                (0.0, 0.0),
                (25.0, 80.0),
                (KICKDOWN_AT, 80.0),
                (KICKDOWN_AT + 0.01, 250.0),
                (KICKDOWN_AT + 1.0, 250.0),
            ],
        );
        let run = rig.run(&kd, KICKDOWN_AT + 40.0, FINE, &none, &[], &ctl)?;
        let c = Columns::new(&run);
        p.kickdown_speed_kmh = c.at("vehicleSpeed", KICKDOWN_AT) * 3.6;
        let gear_before = c.at("gear", KICKDOWN_AT) as i32;
        let lowest_after = c
            .series("gear")
            .iter()
            .filter(|(t, g)| *t > KICKDOWN_AT && *t <= KICKDOWN_AT + 3.0 && *g > 0.0)
            .map(|(_, g)| *g as i32)
            .min()
            .unwrap_or(gear_before);
        p.kickdown_gears = (gear_before, lowest_after);
        p.t_80_120 = time_to(&run, 120.0, KICKDOWN_AT).map(|t| t - KICKDOWN_AT);
        progress.done(&format!("80–120 km/h kickdown {label}: {:?} s", p.t_80_120));

        let top = trace("top-speed", &[(0.0, 300.0), (1.0, 300.0)]);
        let run = rig.run(&top, TOP_SPEED_SECONDS, 0.1, &none, &[], &ctl)?;
        let speeds = Columns::new(&run).series("vehicleSpeed");
        p.top_speed_kmh = speeds.iter().map(|s| s.1).fold(0.0, f64::max) * 3.6;
        let tail: Vec<f64> = speeds
            .iter()
            .filter(|s| s.0 >= TOP_SPEED_SECONDS - 10.0)
            .map(|s| s.1)
            .collect();
        p.top_speed_held_kmh = tail.iter().sum::<f64>() / tail.len().max(1) as f64 * 3.6;
        std::fs::create_dir_all(out.join("performance"))?;
        super::drive_cycle::write_csv(
            &out.join("performance").join(format!(
                "top-speed-{}.csv",
                if boost { "boost" } else { "noboost" }
            )),
            &run.recording,
        )?;
        progress.done(&format!(
            "top speed {label}: {:.1} km/h (held {:.1})",
            p.top_speed_kmh, p.top_speed_held_kmh
        ));

        let launch = trace(
            "grade-start",
            &[(0.0, 0.0), (1.0, 0.0), (6.0, 20.0), (7.0, 20.0)],
        );
        let starts = |grade: f64| -> Result<bool, BoxError> {
            let extras = RunExtras {
                fixed_inputs: vec![("roadGrade".to_owned(), grade)],
                key_off: Vec::new(),
            };
            let run = rig.run(&launch, GRADE_SECONDS, 0.1, &extras, &[], &ctl)?;
            let c = Columns::new(&run);
            let d = c.at("distance", GRADE_SECONDS);
            let v = c.at("vehicleSpeed", GRADE_SECONDS) * 3.6;
            Ok(d >= GRADE_DISTANCE_M && v >= GRADE_SPEED_KMH)
        };
        let (mut lo, mut hi) = (0.0, GRADE_MAX_RAD);
        let n = if quick { BISECTIONS_QUICK } else { BISECTIONS };
        if starts(hi)? {
            p.grade_rad = hi;
            p.grade_at_limit = true;
            progress.done(&format!("start grade {label}: starts even on {hi} rad"));
            progress.done += n - 1;
        } else {
            progress.done(&format!("start grade {label}: not on {hi} rad"));
            for _ in 1..n {
                let mid = 0.5 * (lo + hi);
                if starts(mid)? {
                    lo = mid;
                } else {
                    hi = mid;
                }
                progress.done(&format!(
                    "start grade {label}: between {:.1} % and {:.1} %",
                    lo.tan() * 100.0,
                    hi.tan() * 100.0
                ));
            }
            p.grade_rad = lo;
        }
        results.push(p);
    }
    Ok(results)
}
