//! `cargo xtask shiftmap` and `cargo xtask calibrate`: the shift calibration workbench
//! (tools/shiftcal, a Python package run with the test venv). Python venv, dist, then
//! `python -m shiftcal <command> <options>`; the options go to the tool as they are
//! (`--help` lists them), except `--host`, which packages only the linux64 binary first.

use std::process::Command;

use crate::util::{self, Result};
use crate::{dist, venv};

/// `command` is `shiftmap` or `calibrate`; `args` are passed to the tool.
pub fn run(command: &str, args: &[&str]) -> Result<()> {
    let root = util::project_root();
    let host_only = args.contains(&"--host");
    let tool_args: Vec<&str> = args.iter().copied().filter(|a| *a != "--host").collect();
    let help = tool_args.iter().any(|a| *a == "-h" || *a == "--help");

    util::header("Python venv");
    let python = venv::ensure()?;
    if !help {
        util::header(if host_only { "dist --host" } else { "dist" });
        if host_only {
            dist::dist_for(dist::Scope::Host)?;
        } else {
            dist::dist()?;
        }
    }
    util::header(&format!("python -m shiftcal {command}"));
    util::run(
        Command::new(python)
            .current_dir(&root)
            .env("PYTHONPATH", root.join("tools"))
            .arg("-m")
            .arg("shiftcal")
            .arg(command)
            .args(&tool_args),
    )
}
