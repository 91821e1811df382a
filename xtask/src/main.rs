//! `cargo xtask`: project automation for powertrain-fmu (the rust-analyzer xtask pattern).
//!
//! The alias in `.cargo/config.toml` runs this binary; every command is plain Rust calling
//! `cargo`, `python3` and friends through `std::process::Command`.

mod bench;
mod binary;
mod dist;
mod dist3;
mod doc;
mod fmi3;
mod fmi3_package;
mod fuzz;
mod libclang;
mod memcheck;
mod model;
mod packaged;
mod platforms;
mod resources;
mod run;
mod shiftcal;
mod ssp;
mod ssv;
mod test;
mod toolchain;
mod util;
mod venv;

use std::process::ExitCode;

const USAGE: &str = "\
usage: cargo xtask <command> [options]

commands:
  dist            build the cdylib (release) and write target/fmu/<modelName>.fmu
                  for every modelDescription/*.xml, and the SSP target/fmu/HybridVehicleSystem.ssp
                  --host  linux64 only: a quick build while iterating on a model (not for release)
  run [--cycle wltc|nedc|PATH] [--params PATH] [--out DIR] [--quick]
                  dist, then the closed-loop drive cycle (examples/drive_cycle.rs, release):
                  out/<cycle>/run.csv, summary.json and run.png (tools/plot_run.py)
                  defaults: WLTC class 3b, data/vehicles/default-suv.json, out/<cycle>
                  --quick  only the first 180 s of the cycle (out/<cycle>-quick)
                  cycles: wltc, nedc, ftp75, hwfet, udds (data/cycles) or a CSV
  run --suite [--params PATH] [--out DIR] [--quick]
                  the evaluation suite (examples/suite): WLTC per phase, NEDC, FTP-75,
                  HWFET, EPA combined, charge-balance corrections, performance tests;
                  out/suite/summary.md + summary.json, per-cycle CSVs/plots, overview.png
                  --quick  a smoke run: every cycle cut to 200 s (out/suite-quick)
  test [--quick]  the whole test suite: environment check, Python venv, cargo fmt,
                  cargo clippy, dist, cargo test, pytest, memcheck, fuzz (60 s per target)
                  --quick  skip cargo fmt, cargo clippy, memcheck and fuzz
  memcheck        the FMI API under valgrind (examples/memcheck.rs): 0 errors, 0 leaks
  fuzz [--seconds N] [TARGET...]
                  the cargo-fuzz targets (state_then_step, call_sequence), N s each
                  (default 60); installs nightly and cargo-fuzz when missing
  bench [WHICH] [--host|--no-dist] [--quick] [--rounds N] [BASELINE]
                  dist, then the benchmarks: examples/bench_inprocess.rs (release)
                  and tests/python/bench_fmpy.py; WHICH = inprocess | fmpy runs one only
                  --host  linux64-only dist; --no-dist  the FMUs in target/fmu as they are
                  --quick  the in-process benchmark's short run; --rounds N  its closed-loop
                          rounds (default 5, --quick 3)
                  BASELINE (in-process only): before and after in one run, interleaved:
                  --baseline DIR  compare with the FMUs in DIR (HybridVehicle steps and the
                          closed-loop WLTC: current/baseline ratio and its spread per case)
                  --baseline-rev REV  the same with FMUs built from git revision REV: a
                          worktree in target/bench-baseline/<commit>, `cargo xtask dist --host`
                          there (Cargo target dir target/bench-baseline/target), reused later
                  --baseline-speed X  the baseline's × real time on a quiet machine: also the
                          current figure scaled by the measured ratio (an estimate)
                  --baseline-drop-missing  run the baseline closed loop without the parameters
                          it lacks (listed) instead of skipping that case
  shiftmap [--host] [OPTIONS]
                  dist, then the shift map (tools/shiftcal): every shift type, gear pair, load
                  and speed on the HybridVehicle; out/shiftmap/shiftmap.csv, heat-map PNGs and
                  the worst cases. --host: linux64-only dist; --help: the tool's options
  calibrate [--host] [--bench] [OPTIONS]
                  dist, then the seeded shift calibration search on Dask (tools/shiftcal):
                  out/calibrate/calibration.json (a --params file for `run`), before_after.md,
                  pareto.png; --bench: 1,000 trials x 12 points on 1 and 2 workers
  venv            create/update the Python venv .venv from tests/python/requirements.txt
  help            print this text
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((command, rest)) = args.split_first() else {
        eprint!("{USAGE}");
        return ExitCode::from(2);
    };
    let rest: Vec<&str> = rest.iter().map(String::as_str).collect();

    let result = match (command.as_str(), rest.as_slice()) {
        ("help" | "-h" | "--help", _) => {
            print!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        ("dist", []) => dist::dist().map(|_| ()),
        ("dist", ["--host"]) => dist::dist_for(dist::Scope::Host).map(|_| ()),
        ("test", []) => test::test(false),
        ("test", ["--quick"]) => test::test(true),
        ("bench", args) => match bench::parse(args) {
            Ok(opts) => bench::bench(&opts),
            Err(message) => {
                eprintln!("error: {message}\n");
                eprint!("{USAGE}");
                return ExitCode::from(2);
            }
        },
        ("venv", []) => venv::ensure().map(|_| ()),
        ("memcheck", []) => memcheck::memcheck(),
        ("fuzz", args) => match fuzz::parse(args) {
            Ok((seconds, targets)) => fuzz::fuzz(seconds, &targets),
            Err(message) => {
                eprintln!("error: {message}\n");
                eprint!("{USAGE}");
                return ExitCode::from(2);
            }
        },
        ("shiftmap", args) => shiftcal::run("shiftmap", args),
        ("calibrate", args) => shiftcal::run("calibrate", args),
        ("run", args) => match run::parse(args) {
            Ok(opts) => run::run(&opts),
            Err(message) => {
                eprintln!("error: {message}\n");
                eprint!("{USAGE}");
                return ExitCode::from(2);
            }
        },
        ("dist" | "test" | "venv" | "memcheck", extra) => {
            eprintln!(
                "error: unexpected argument(s) for `{command}`: {}\n",
                extra.join(" ")
            );
            eprint!("{USAGE}");
            return ExitCode::from(2);
        }
        (other, _) => {
            eprintln!("error: unknown command `{other}`\n");
            eprint!("{USAGE}");
            return ExitCode::from(2);
        }
    };

    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
