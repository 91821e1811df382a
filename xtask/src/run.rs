//! `cargo xtask run`: the drive-cycle run. Python venv (for the plot), dist, then the release
//! build of examples/drive_cycle.rs runs the closed loop (HybridController + HybridVehicle
//! FMUs) over the cycle and writes `<out>/run.csv` and `<out>/summary.json`;
//! tools/plot_run.py draws `<out>/run.png`.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{self, rel, Result};
use crate::{dist, venv};

pub struct Options {
    /// `wltc`, `nedc` or a path to a `time_s,speed_kmh` CSV.
    pub cycle: String,
    pub params: Option<PathBuf>,
    pub out: Option<PathBuf>,
    /// Only the first [`QUICK_SECONDS`] of the cycle (with `--suite`: of every cycle, a
    /// smoke run).
    pub quick: bool,
    /// The evaluation suite (examples/suite) instead of one cycle.
    pub suite: bool,
}

/// Simulated time of `--quick`: the first three minutes (the start of WLTC's low phase).
pub const QUICK_SECONDS: f64 = 180.0;

/// Parses `[--cycle wltc|nedc|ftp75|hwfet|udds|PATH] [--params PATH] [--out DIR] [--quick]
/// [--suite]`.
pub fn parse(args: &[&str]) -> std::result::Result<Options, String> {
    let mut opts = Options {
        cycle: "wltc".to_owned(),
        params: None,
        out: None,
        quick: false,
        suite: false,
    };
    let mut it = args.iter();
    while let Some(&arg) = it.next() {
        let mut value = || crate::util::option_value(&mut it, arg);
        match arg {
            "--cycle" => opts.cycle = value()?,
            "--params" => opts.params = Some(value()?.into()),
            "--out" => opts.out = Some(value()?.into()),
            "--quick" => opts.quick = true,
            "--suite" => opts.suite = true,
            other => return Err(format!("unexpected argument `{other}` for `run`")),
        }
    }
    Ok(opts)
}

/// A path as given on the command line: relative to the directory cargo xtask was started in.
fn from_cwd(path: &Path) -> PathBuf {
    if path.is_absolute() {
        path.to_owned()
    } else {
        std::env::current_dir()
            .map(|d| d.join(path))
            .unwrap_or_else(|_| path.to_owned())
    }
}

pub fn run(opts: &Options) -> Result<()> {
    if opts.suite {
        return suite(opts);
    }
    let root = util::project_root();
    let (cycle_path, cycle_name) = match opts.cycle.as_str() {
        "wltc" => (root.join("data/cycles/wltc-class3b.csv"), "wltc".to_owned()),
        "nedc" => (root.join("data/cycles/nedc.csv"), "nedc".to_owned()),
        name @ ("ftp75" | "hwfet" | "udds") => (
            root.join(format!("data/cycles/{name}.csv")),
            name.to_owned(),
        ),
        path => {
            let p = from_cwd(Path::new(path));
            let stem = p
                .file_stem()
                .map_or_else(|| "cycle".to_owned(), |s| s.to_string_lossy().into_owned());
            (p, stem)
        }
    };
    if !cycle_path.is_file() {
        return Err(format!(
            "cycle {} not found (give wltc, nedc, ftp75, hwfet, udds or the path of a time_s,speed_kmh CSV)",
            cycle_path.display()
        ));
    }
    let params = opts
        .params
        .as_deref()
        .map_or_else(|| root.join("data/vehicles/default-suv.json"), from_cwd);
    if !params.is_file() {
        return Err(format!("parameter file {} not found", params.display()));
    }
    let out = opts.out.as_deref().map_or_else(
        || {
            let dir = if opts.quick {
                format!("{cycle_name}-quick")
            } else {
                cycle_name.clone()
            };
            root.join("out").join(dir)
        },
        from_cwd,
    );
    let csv = out.join("run.csv");
    let summary = out.join("summary.json");
    let png = out.join("run.png");

    util::header("Python venv (for the plot)");
    let python = venv::ensure()?;

    util::header("dist");
    dist::dist()?;

    util::header("drive cycle (cargo run --release --example drive_cycle)");
    let mut cmd = closed_loop_example("drive_cycle", &params, &out);
    cmd.arg("--cycle").arg(&cycle_path);
    if opts.quick {
        cmd.arg("--duration").arg(QUICK_SECONDS.to_string());
    }
    util::run(&mut cmd)?;

    util::header("plot (tools/plot_run.py)");
    plot_run(&python, &csv, &png, &cycle_name)?;

    println!();
    println!(
        "drive cycle {cycle_name}{}:",
        if opts.quick { " (quick)" } else { "" }
    );
    println!("  time series  {}", rel(&csv));
    println!("  summary      {}", rel(&summary));
    println!("  plot         {}", rel(&png));
    Ok(())
}

/// `cargo run --release --example <example> --` with the parameter file, the output folder
/// and the packaged vehicle and controller FMUs: what the drive-cycle runner and the suite
/// both take.
fn closed_loop_example(example: &str, params: &Path, out: &Path) -> Command {
    let mut cmd = util::cargo();
    cmd.args([
        "run",
        "--release",
        "-p",
        "powertrain-fmu",
        "--example",
        example,
        "--",
    ]);
    cmd.arg("--params")
        .arg(params)
        .arg("--out")
        .arg(out)
        .arg("--vehicle")
        .arg(util::fmu_dir().join("HybridVehicle.fmu"))
        .arg("--controller")
        .arg(util::fmu_dir().join("HybridController.fmu"));
    cmd
}

/// tools/plot_run.py: the plot of one run's CSV.
fn plot_run(python: &Path, csv: &Path, png: &Path, cycle_name: &str) -> Result<()> {
    util::run(
        Command::new(python)
            .current_dir(util::project_root())
            .arg("tools/plot_run.py")
            .arg(csv)
            .arg(png)
            .arg("--cycle-name")
            .arg(cycle_name),
    )
}

/// The cycles of the suite, as examples/suite/cycles.rs names their folders.
const SUITE_CYCLES: [&str; 4] = ["wltc", "nedc", "ftp75", "hwfet"];

/// `cargo xtask run --suite`: venv, dist, examples/suite.rs (release), then one plot per cycle
/// (tools/plot_run.py) and the one-page overview (tools/plot_suite.py).
fn suite(opts: &Options) -> Result<()> {
    let root = util::project_root();
    let params = opts
        .params
        .as_deref()
        .map_or_else(|| root.join("data/vehicles/default-suv.json"), from_cwd);
    if !params.is_file() {
        return Err(format!("parameter file {} not found", params.display()));
    }
    let out = opts.out.as_deref().map_or_else(
        || {
            root.join("out")
                .join(if opts.quick { "suite-quick" } else { "suite" })
        },
        from_cwd,
    );

    util::header("Python venv (for the plots)");
    let python = venv::ensure()?;

    util::header("dist");
    dist::dist()?;

    util::header("evaluation suite (cargo run --release --example suite)");
    let mut cmd = closed_loop_example("suite", &params, &out);
    if opts.quick {
        cmd.arg("--quick");
    }
    util::run(&mut cmd)?;

    util::header("plots (tools/plot_run.py per cycle, tools/plot_suite.py overview)");
    for name in SUITE_CYCLES {
        let dir = out.join(name);
        plot_run(&python, &dir.join("run.csv"), &dir.join("run.png"), name)?;
    }
    let overview = out.join("overview.png");
    util::run(
        Command::new(&python)
            .current_dir(&root)
            .arg("tools/plot_suite.py")
            .arg(&out)
            .arg(&overview),
    )?;

    println!();
    println!(
        "evaluation suite{}:",
        if opts.quick { " (quick)" } else { "" }
    );
    println!(
        "  table     {} and summary.json",
        rel(&out.join("summary.md"))
    );
    println!("  overview  {}", rel(&overview));
    println!(
        "  cycles    {}/{{{}}}/run.csv, summary.json, run.png",
        rel(&out),
        SUITE_CYCLES.join(",")
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_options() {
        let o = parse(&["--cycle", "nedc", "--quick", "--out", "x"]).expect("parses");
        assert_eq!(o.cycle, "nedc");
        assert!(o.quick);
        assert_eq!(o.out.as_deref(), Some(Path::new("x")));
        assert!(parse(&["--cycle"]).is_err());
        assert!(parse(&["--bogus"]).is_err());
        let o = parse(&["--suite", "--quick"]).expect("parses");
        assert!(o.suite && o.quick);
    }
}
