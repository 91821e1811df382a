//! The DriveCycle FMU: plays a drive cycle and outputs the target speed and road grade at each
//! communication point, so that a system (the SSP) needs no signal from outside.
//!
//! The table is a CSV file in the FMU's `resources/cycles/` folder, chosen by the parameter
//! `cycle`: the shipped WLTC class 3b and NEDC, or `user.csv`, the user's own table added to
//! that folder. The format is in [`trace`].

mod trace;
mod variables;

use crate::log_event;
use crate::model::{Log, Model};
use crate::variables::{ModelInfo, Values};
use serde::{Deserialize, Serialize};
use std::path::Path;
use trace::Trace;
use variables as vars;

/// Largest cycle file read, bytes: bounds the work of fmi2ExitInitializationMode
/// ([`trace::MAX_SAMPLES`] lines of a few numbers fit well below it).
const MAX_FILE_BYTES: u64 = 64 << 20;

/// The file of each value of the parameter `cycle`, in `resources/cycles/`.
fn cycle_file(cycle: i32) -> Option<&'static str> {
    match cycle {
        0 => Some("user.csv"),
        1 => Some("wltc-class3b.csv"),
        2 => Some("nedc.csv"),
        _ => None,
    }
}

#[derive(Clone, Serialize, Deserialize)]
pub struct DriveCycle {
    trace: Trace,
    /// Whether the end of the cycle was reported (once per run).
    end_reported: bool,
}

impl DriveCycle {
    fn load(cycle: i32, resources: Result<&Path, &str>) -> Result<Trace, String> {
        let file = cycle_file(cycle).ok_or_else(|| {
            format!("cycle = {cycle} is not one of 0 (user.csv), 1 (WLTC class 3b), 2 (NEDC)")
        })?;
        let dir = resources.map_err(|why| {
            format!("cycle = {cycle} is read from resources/cycles/{file} in the FMU, but {why}")
        })?;
        let path = dir.join("cycles").join(file);
        let size = std::fs::metadata(&path)
            .map_err(|e| {
                let hint = if cycle == 0 {
                    " (for cycle = 0, add your table as resources/cycles/user.csv to the FMU)"
                } else {
                    ""
                };
                format!("cannot read the cycle table {}: {e}{hint}", path.display())
            })?
            .len();
        if size > MAX_FILE_BYTES {
            return Err(format!(
                "the cycle table {} has {size} bytes, more than the {MAX_FILE_BYTES} this FMU reads",
                path.display()
            ));
        }
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read the cycle table {}: {e}", path.display()))?;
        Trace::parse(&text).map_err(|e| format!("the cycle table {}: {e}", path.display()))
    }

    fn write_outputs(&self, values: &mut Values, t: f64) {
        values.set_real(vars::TARGET_SPEED, self.trace.speed_at(t));
        values.set_real(vars::ROAD_GRADE, self.trace.grade_at(t));
    }
}

impl Model for DriveCycle {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    /// The table is part of the state (a state saved with a user's table continues with it
    /// in an instance that loaded another): [`Model::restore_reference`] has checked it.
    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        crate::model::same("trace", &self.trace, &reference.trace)
    }

    fn restore_reference(
        &self,
        _values: &mut Values,
        _start_time: f64,
        _resources: Result<&Path, &str>,
        _log: &mut dyn Log,
    ) -> Result<Self, String> {
        self.trace.check()?;
        Ok(DriveCycle {
            trace: self.trace.clone(),
            end_reported: self.end_reported,
        })
    }

    fn initialize(values: &mut Values, start_time: f64, log: &mut dyn Log) -> Result<Self, String> {
        Self::initialize_with_resources(
            values,
            start_time,
            Err("no resources folder was given"),
            log,
        )
    }

    fn initialize_with_resources(
        values: &mut Values,
        start_time: f64,
        resources: Result<&Path, &str>,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        let cycle = values.integer(vars::CYCLE);
        let trace = Self::load(cycle, resources)?;
        log_event!(
            log,
            "cycle {cycle} ({}): {} samples from {} s over {} s{}",
            cycle_file(cycle).unwrap_or("?"),
            trace.len(),
            trace.start(),
            trace.duration(),
            if trace.has_grade() {
                ", with road grade"
            } else {
                ""
            }
        );
        values.set_real(vars::CYCLE_DURATION, trace.duration());
        let model = DriveCycle {
            trace,
            end_reported: false,
        };
        model.write_outputs(values, start_time);
        Ok(model)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        let t = time + step;
        self.write_outputs(values, t);
        let end = self.trace.start() + self.trace.duration();
        if t >= end && !self.end_reported {
            self.end_reported = true;
            log_event!(
                log,
                "t = {t} s: end of the cycle ({end} s); the last sample holds"
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::NoLog;
    use std::path::PathBuf;

    /// A resources folder holding `cycles/<name>` with `text`.
    /// A resources folder of its own for each call: tests run in parallel, and two writing
    /// the same file in one folder would read each other's half-written table.
    fn resources_with(name: &str, text: &str) -> PathBuf {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!(
            "drive-cycle-test-{}-{n}-{name}",
            std::process::id()
        ));
        std::fs::create_dir_all(dir.join("cycles")).unwrap();
        std::fs::write(dir.join("cycles").join(name), text).unwrap();
        dir
    }

    fn start(cycle: i32, resources: Result<&Path, &str>) -> Result<(DriveCycle, Values), String> {
        let mut values = Values::from_start(DriveCycle::info());
        values.set_integer(vars::CYCLE, cycle);
        let m = DriveCycle::initialize_with_resources(&mut values, 0.0, resources, &mut NoLog)?;
        Ok((m, values))
    }

    #[test]
    fn plays_the_user_table_between_samples() {
        let dir = resources_with(
            "user.csv",
            "time_s,speed_kmh,grade_percent\n0,0,0\n10,72,5\n",
        );
        let (mut m, mut values) = start(0, Ok(&dir)).unwrap();
        assert_eq!(values.real(vars::CYCLE_DURATION), 10.0);
        assert_eq!(values.real(vars::TARGET_SPEED), 0.0);
        m.do_step(&mut values, 0.0, 2.5, &mut NoLog).unwrap();
        assert!((values.real(vars::TARGET_SPEED) - 5.0).abs() < 1e-12);
        assert!((values.real(vars::ROAD_GRADE) - 0.25 * 0.05f64.atan()).abs() < 1e-15);
        m.do_step(&mut values, 2.5, 100.0, &mut NoLog).unwrap();
        assert!((values.real(vars::TARGET_SPEED) - 20.0).abs() < 1e-12);
    }

    #[test]
    fn names_the_file_and_the_problem() {
        let dir = resources_with("user.csv", "time_s,speed_kmh\n0,0\n0,1\n");
        let e = start(0, Ok(&dir)).err().unwrap();
        assert!(
            e.contains("user.csv") && e.contains("does not increase"),
            "{e}"
        );
        let e = start(1, Ok(&dir)).err().unwrap();
        assert!(
            e.contains("wltc-class3b.csv") && e.contains("cannot read"),
            "{e}"
        );
        let e = start(2, Err("the host gave none")).err().unwrap();
        assert!(
            e.contains("resources/cycles/nedc.csv") && e.contains("the host gave none"),
            "{e}"
        );
        let e = start(7, Ok(&dir)).err().unwrap();
        assert!(e.contains("cycle = 7"), "{e}");
    }
}
