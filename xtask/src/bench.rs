//! `cargo xtask bench`: dist, then the in-process Rust benchmark and the fmpy benchmark,
//! with their output passed through.

use std::process::Command;

use crate::util::{self, Result};
use crate::{dist, venv};

#[derive(Clone, Copy, PartialEq)]
pub enum Which {
    Both,
    InProcess,
    Fmpy,
}

const INPROCESS: &str = "examples/bench_inprocess.rs";
const FMPY: &str = "tests/python/bench_fmpy.py";
/// FMI 2.0 against FMI 3.0, per step, in one run.
const FMPY_FMI3: &str = "tests/python/bench_fmi3.py";

pub fn bench(which: Which) -> Result<()> {
    let root = util::project_root();
    let want_inprocess = which != Which::Fmpy;
    let want_fmpy = which != Which::InProcess;

    // Say up front what is missing instead of failing after a long release build.
    let mut missing = Vec::new();
    if want_inprocess && !root.join(INPROCESS).is_file() {
        missing.push(INPROCESS);
    }
    if want_fmpy && !root.join(FMPY).is_file() {
        missing.push(FMPY);
    }
    if want_fmpy && !root.join(FMPY_FMI3).is_file() {
        missing.push(FMPY_FMI3);
    }
    if !missing.is_empty() {
        return Err(format!(
            "benchmark source missing: {} (not written yet?)",
            missing.join(", ")
        ));
    }

    let python = if want_fmpy {
        util::header("Python venv");
        Some(venv::ensure()?)
    } else {
        None
    };

    util::header("dist");
    dist::dist()?;

    if want_inprocess {
        util::header("in-process benchmark (cargo run --release --example bench_inprocess)");
        util::run(util::cargo().args([
            "run",
            "--release",
            "-p",
            "powertrain-fmu",
            "--example",
            "bench_inprocess",
        ]))?;
    }
    if let Some(python) = python {
        util::header(&format!("fmpy benchmark ({FMPY})"));
        util::run(Command::new(&python).current_dir(&root).arg(FMPY))?;
        util::header(&format!("FMI 2.0 / FMI 3.0 benchmark ({FMPY_FMI3})"));
        util::run(
            Command::new(&python)
                .current_dir(root.join("tests/python"))
                .arg(root.join(FMPY_FMI3)),
        )?;
    }
    Ok(())
}
