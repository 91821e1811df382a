//! `cargo xtask bench`: dist, then the in-process Rust benchmark and the fmpy benchmark,
//! with their output passed through.
//!
//! With `--baseline DIR` or `--baseline-rev REV` the in-process benchmark compares a baseline
//! set of FMUs with the current one, interleaved in one run (`bench_inprocess --baseline`).
//! `--baseline-rev` builds the baseline: `git worktree add` of REV into
//! target/bench-baseline/<commit> (with a copy of our .venv), `cargo xtask dist --host` there,
//! and its target/fmu. The baseline builds share one Cargo target directory,
//! target/bench-baseline/target (the dependencies are built once for all baselines, and the
//! main target's release artefacts are left alone).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{self, Result};
use crate::{dist, venv};

#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Which {
    Both,
    InProcess,
    Fmpy,
}

#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Dist {
    /// `cargo xtask dist` (every platform).
    All,
    /// `--host`: linux64 only.
    Host,
    /// `--no-dist`: the FMUs in target/fmu as they are.
    Skip,
}

#[derive(Clone, PartialEq, Debug)]
pub enum Baseline {
    /// A directory of FMUs.
    Dir(PathBuf),
    /// A git revision to build the FMUs from.
    Rev(String),
}

#[derive(Clone, PartialEq, Debug)]
pub struct Options {
    pub which: Which,
    pub dist: Dist,
    pub quick: bool,
    pub baseline: Option<Baseline>,
    pub baseline_speed: Option<String>,
    pub baseline_drop_missing: bool,
    /// `--rounds N`: the in-process benchmark's closed-loop rounds (scenario runs).
    pub rounds: Option<String>,
}

const INPROCESS: &str = "examples/bench_inprocess.rs";
const FMPY: &str = "tests/python/bench_fmpy.py";
/// FMI 2.0 against FMI 3.0, per step, in one run.
const FMPY_FMI3: &str = "tests/python/bench_fmi3.py";

/// Where `--baseline-rev` puts its worktrees and their shared Cargo target directory.
const BASELINE_ROOT: &str = "target/bench-baseline";

/// Parses `[inprocess|fmpy] [--host|--no-dist] [--quick] [--baseline DIR | --baseline-rev REV]
/// [--baseline-speed X] [--baseline-drop-missing] [--rounds N]`.
pub fn parse(args: &[&str]) -> std::result::Result<Options, String> {
    let mut opts = Options {
        which: Which::Both,
        dist: Dist::All,
        quick: false,
        baseline: None,
        baseline_speed: None,
        baseline_drop_missing: false,
        rounds: None,
    };
    let mut it = args.iter();
    while let Some(&arg) = it.next() {
        let mut value = || crate::util::option_value(&mut it, arg);
        match arg {
            "inprocess" | "fmpy" if opts.which != Which::Both => {
                return Err("give at most one of inprocess, fmpy".to_owned())
            }
            "inprocess" => opts.which = Which::InProcess,
            "fmpy" => opts.which = Which::Fmpy,
            "--host" | "--no-dist" if opts.dist != Dist::All => {
                return Err("give at most one of --host, --no-dist".to_owned())
            }
            "--host" => opts.dist = Dist::Host,
            "--no-dist" => opts.dist = Dist::Skip,
            "--quick" => opts.quick = true,
            "--baseline" | "--baseline-rev" if opts.baseline.is_some() => {
                return Err("give at most one of --baseline, --baseline-rev".to_owned())
            }
            "--baseline" => opts.baseline = Some(Baseline::Dir(value()?.into())),
            "--baseline-rev" => opts.baseline = Some(Baseline::Rev(value()?)),
            "--baseline-speed" => opts.baseline_speed = Some(value()?),
            "--baseline-drop-missing" => opts.baseline_drop_missing = true,
            "--rounds" => opts.rounds = Some(value()?),
            other => return Err(format!("unexpected argument `{other}` for `bench`")),
        }
    }
    if opts.baseline.is_none() && (opts.baseline_speed.is_some() || opts.baseline_drop_missing) {
        return Err(
            "--baseline-speed and --baseline-drop-missing need --baseline or \
                    --baseline-rev"
                .to_owned(),
        );
    }
    if opts.baseline.is_some() {
        match opts.which {
            Which::Fmpy => {
                return Err("--baseline/--baseline-rev are for the in-process benchmark".to_owned())
            }
            // The comparison is the in-process benchmark's; fmpy has no baseline mode.
            Which::Both => opts.which = Which::InProcess,
            Which::InProcess => {}
        }
    }
    Ok(opts)
}

pub fn bench(opts: &Options) -> Result<()> {
    let root = util::project_root();
    let want_inprocess = opts.which != Which::Fmpy;
    let want_fmpy = opts.which != Which::InProcess;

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

    // The baseline first: a bad directory or revision fails before any long build.
    let baseline_dir = match &opts.baseline {
        None => None,
        Some(Baseline::Dir(dir)) => Some(check_fmu_dir(&from_cwd(dir))?),
        Some(Baseline::Rev(rev)) => Some(build_baseline(rev)?),
    };

    let python = if want_fmpy {
        util::header("Python venv");
        Some(venv::ensure()?)
    } else {
        None
    };

    match opts.dist {
        Dist::All => {
            util::header("dist");
            dist::dist()?;
        }
        Dist::Host => {
            util::header("dist --host");
            dist::dist_for(dist::Scope::Host)?;
        }
        Dist::Skip => println!("--no-dist: the FMUs in target/fmu as they are"),
    }

    if want_inprocess {
        util::header("in-process benchmark (cargo run --release --example bench_inprocess)");
        let mut cmd = util::cargo();
        cmd.args([
            "run",
            "--release",
            "-p",
            "powertrain-fmu",
            "--example",
            "bench_inprocess",
            "--",
        ]);
        if opts.quick {
            cmd.arg("--quick");
        }
        if let Some(n) = &opts.rounds {
            cmd.args(["--rounds", n]);
        }
        if let Some(dir) = &baseline_dir {
            cmd.arg("--baseline").arg(dir);
            if let Some(x) = &opts.baseline_speed {
                cmd.args(["--baseline-speed", x]);
            }
            if opts.baseline_drop_missing {
                cmd.arg("--baseline-drop-missing");
            }
        }
        util::run(&mut cmd)?;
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

/// A path as given on the command line: relative to the directory cargo xtask was started in
/// (the benchmark itself runs in the project root).
fn from_cwd(path: &Path) -> PathBuf {
    if path.is_absolute() {
        return path.to_owned();
    }
    std::env::current_dir()
        .map(|cwd| cwd.join(path))
        .unwrap_or_else(|_| path.to_owned())
}

/// `dir` if it holds the FMUs the comparison needs.
fn check_fmu_dir(dir: &Path) -> Result<PathBuf> {
    let wanted = ["HybridVehicle.fmu", "HybridController.fmu"];
    let absent: Vec<&str> = wanted
        .iter()
        .copied()
        .filter(|f| !dir.join(f).is_file())
        .collect();
    if absent.len() == wanted.len() {
        return Err(format!(
            "baseline directory {} has neither {}",
            dir.display(),
            wanted.join(" nor ")
        ));
    }
    for f in absent {
        println!(
            "note: baseline {} has no {f}; its cases will be skipped",
            dir.display()
        );
    }
    Ok(dir.to_owned())
}

/// Output of a git command run in the project root, trimmed; a failure is an error.
fn git(args: &[&str]) -> Result<String> {
    let out = Command::new("git")
        .current_dir(util::project_root())
        .args(args)
        .output()
        .map_err(|e| format!("could not run git: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "`git {}` failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

/// Builds the baseline FMUs of `rev` (once per commit) and returns their directory.
fn build_baseline(rev: &str) -> Result<PathBuf> {
    let root = util::project_root();
    let commit = git(&["rev-parse", "--verify", &format!("{rev}^{{commit}}")])?;
    let short = &commit[..12.min(commit.len())];
    let base_root = root.join(BASELINE_ROOT);
    let tree = base_root.join(short);
    let fmu_dir = tree.join("target").join("fmu");
    util::header(&format!("baseline FMUs of {rev} ({short})"));
    if fmu_dir.join("HybridVehicle.fmu").is_file() {
        println!("reusing {} (delete it to rebuild)", util::rel(&fmu_dir));
        return check_fmu_dir(&fmu_dir);
    }
    if !tree.join(".git").exists() {
        util::create_dir_all(&base_root)?;
        util::run(
            Command::new("git")
                .current_dir(&root)
                .args(["worktree", "add", "--detach"])
                .arg(&tree)
                .arg(&commit),
        )?;
    }
    // dist sets up the worktree's Python venv when it has none; a copy of ours is ready (a
    // venv works from a copy) and saves installing it from the package index.
    let venv = root.join(".venv");
    if venv.is_dir() && !tree.join(".venv").exists() {
        util::run(Command::new("cp").arg("-a").arg(&venv).arg(&tree))?;
    }
    // The worktree's own xtask writes its target/fmu; only the Cargo target directory is
    // shared between baselines (the same cargo as ours builds it).
    let mut cmd = util::cargo();
    cmd.current_dir(&tree)
        .env("CARGO_TARGET_DIR", base_root.join("target"))
        .args(["xtask", "dist", "--host"]);
    util::run(&mut cmd).map_err(|e| {
        format!(
            "{e}\nbuilding the baseline of {rev} failed; build it by hand (in {}: \
             `cargo xtask dist`, or what that revision offers) and pass --baseline {}",
            util::rel(&tree),
            util::rel(&fmu_dir)
        )
    })?;
    check_fmu_dir(&fmu_dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_bench_is_unchanged() {
        let o = parse(&[]).unwrap();
        assert_eq!((o.which, o.dist, o.quick), (Which::Both, Dist::All, false));
        assert!(o.baseline.is_none());
        assert_eq!(parse(&["fmpy"]).unwrap().which, Which::Fmpy);
        assert_eq!(parse(&["inprocess"]).unwrap().which, Which::InProcess);
    }

    #[test]
    fn baseline_options() {
        let o = parse(&[
            "inprocess",
            "--no-dist",
            "--quick",
            "--baseline",
            "/tmp/old",
            "--baseline-speed",
            "893",
            "--rounds",
            "7",
        ])
        .unwrap();
        assert_eq!(o.baseline, Some(Baseline::Dir("/tmp/old".into())));
        assert_eq!(o.baseline_speed.as_deref(), Some("893"));
        assert_eq!(o.rounds.as_deref(), Some("7"));
        assert_eq!((o.dist, o.quick), (Dist::Skip, true));
        // A baseline implies the in-process benchmark only.
        let o = parse(&["--baseline-rev", "HEAD~3", "--host"]).unwrap();
        assert_eq!(o.which, Which::InProcess);
        assert_eq!(o.baseline, Some(Baseline::Rev("HEAD~3".into())));
    }

    #[test]
    fn bad_combinations_are_refused() {
        assert!(parse(&["--baseline-speed", "893"]).is_err());
        assert!(parse(&["fmpy", "--baseline", "x"]).is_err());
        assert!(parse(&["--baseline", "x", "--baseline-rev", "y"]).is_err());
        assert!(parse(&["--host", "--no-dist"]).is_err());
        assert!(parse(&["--baseline"]).is_err());
        assert!(parse(&["inprocess", "fmpy"]).is_err());
        assert!(parse(&["--bogus"]).is_err());
    }
}
