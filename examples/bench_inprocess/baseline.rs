//! `--baseline DIR`: the HybridVehicle doStep cases and the closed-loop WLTC, each run on a
//! baseline set of FMUs (DIR) and on the current set, interleaved in one run.
//!
//! The shared machine's speed drifts by up to 3× between hours, so absolute figures from
//! different runs cannot be compared; a baseline timed alongside, round by round, can. Both
//! sides run in every round (the order alternates, ABBA..., so that a steady drift within a
//! round does not favour one side), and each round gives one current/baseline ratio; the
//! ratio reported is their median, the spread their min–max.

use fmi::fmi2::schema::Fmi2ModelDescription;
use serde_json::Value as Json;

use super::*;

/// Issue 12's performance budget: the in-process HybridVehicle step (scripted drive, h = 1 ms).
const BUDGET_HYBRID_NS: f64 = 1500.0;

/// One case measured on both sides: per-round figures (ns per step) of each.
struct Paired {
    case: String,
    steps_per_round: u64,
    base: Vec<f64>,
    cur: Vec<f64>,
}

impl Paired {
    /// current / baseline of each round.
    fn ratios(&self) -> Vec<f64> {
        self.cur.iter().zip(&self.base).map(|(c, b)| c / b).collect()
    }

    fn ratio(&self) -> f64 {
        median(&self.ratios())
    }

    fn spread(&self) -> (f64, f64) {
        let r = self.ratios();
        (
            r.iter().copied().fold(f64::INFINITY, f64::min),
            r.iter().copied().fold(0.0, f64::max),
        )
    }
}

/// The closed loop's wall-time figures of both sides (the per-step rows live in a [`Paired`]).
struct LoopResult {
    sim_time: f64,
    base_rtf: f64,
    cur_rtf: f64,
    ratio: f64,
}

#[derive(Default)]
struct Comparison {
    rows: Vec<Paired>,
    closed_loop: Option<LoopResult>,
    /// Cases not run, with the reason.
    skipped: Vec<String>,
    notes: Vec<String>,
}

/// `rounds` rounds of `base` and `cur`, in alternating order; each returns one figure.
fn interleave(
    rounds: usize,
    mut base: impl FnMut() -> Result<f64, BoxError>,
    mut cur: impl FnMut() -> Result<f64, BoxError>,
) -> Result<(Vec<f64>, Vec<f64>), BoxError> {
    let (mut b, mut c) = (Vec::with_capacity(rounds), Vec::with_capacity(rounds));
    for round in 0..rounds {
        if round % 2 == 0 {
            b.push(base()?);
            c.push(cur()?);
        } else {
            c.push(cur()?);
            b.push(base()?);
        }
    }
    Ok((b, c))
}

fn ns_per_step(d: Duration, steps: u64) -> f64 {
    d.as_nanos() as f64 / steps.max(1) as f64
}

/// Imports `<dir>/<model>.fmu`, or says why not.
fn import(dir: &Path, model: &str) -> Result<Fmi2Import, String> {
    let path = dir.join(format!("{model}.fmu"));
    if !path.is_file() {
        return Err(format!("{} missing", path.display()));
    }
    fmi::import::from_path(&path).map_err(|e| format!("cannot import {}: {e}", path.display()))
}

pub fn run(opts: &Options, cur_dir: &Path, base_dir: &Path) -> Result<(), BoxError> {
    println!(
        "  baseline: {} (B = baseline, C = current: {}); rounds alternate B C / C B",
        base_dir.display(),
        cur_dir.display()
    );
    let mut cmp = Comparison::default();

    match (
        import(base_dir, "HybridVehicle"),
        import(cur_dir, "HybridVehicle"),
    ) {
        (Ok(base), Ok(cur)) => {
            println!("  HybridVehicle: doStep cases, {} rounds ...", opts.batches);
            if let Err(e) = hybrid_cases(&base, &cur, opts, &mut cmp) {
                cmp.skipped.push(format!("HybridVehicle doStep cases: {e}"));
            }
        }
        (b, c) => {
            for (side, e) in [("baseline", b.err()), ("current", c.err())] {
                if let Some(e) = e {
                    cmp.skipped
                        .push(format!("HybridVehicle doStep cases: {side} {e}"));
                }
            }
        }
    }

    println!(
        "  closed-loop WLTC: {} rounds of one full cycle per side ...",
        opts.scenario_runs
    );
    if let Err(e) = closed_loop(opts, cur_dir, base_dir, &mut cmp) {
        cmp.skipped.push(format!("closed-loop WLTC: {e}"));
    }

    print_comparison(&cmp, opts);
    if cmp.rows.is_empty() {
        return Err("no case could be compared (see \"Skipped\" above)".into());
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// HybridVehicle doStep cases (the same cases as the single-set run)
// ---------------------------------------------------------------------------------------------

/// The variables the HybridVehicle driver sets or reads, resolved on one side.
fn hybrid_vrs(import: &Fmi2Import, side: &str) -> Result<HybridVrs, BoxError> {
    HybridVrs::new(import).map_err(|e| {
        format!("the {side} HybridVehicle lacks a variable the driver sets or reads ({e})").into()
    })
}

fn hybrid_cases(
    base: &Fmi2Import,
    cur: &Fmi2Import,
    opts: &Options,
    cmp: &mut Comparison,
) -> Result<(), BoxError> {
    let vb = hybrid_vrs(base, "baseline")?;
    let vc = hybrid_vrs(cur, "current")?;
    let (period, starts) = hybrid_phase_steps();
    let rounds = opts.batches as usize;

    // Scripted drive: at least one whole period over all rounds; both instances follow the
    // same pattern, so each round compares the same stretch of it.
    let per_round = opts.steps.max(period).div_ceil(opts.batches);
    let mut sb = vb.start(base, "baseline-hybrid-drive")?;
    let mut sc = vc.start(cur, "current-hybrid-drive")?;
    hybrid_run_pattern(&vb, period, &starts, &mut sb, opts.warmup_steps)?;
    hybrid_run_pattern(&vc, period, &starts, &mut sc, opts.warmup_steps)?;
    let (b, c) = interleave(
        rounds,
        || {
            let d = hybrid_run_pattern(&vb, period, &starts, &mut sb, per_round)?;
            Ok(ns_per_step(d, per_round))
        },
        || {
            let d = hybrid_run_pattern(&vc, period, &starts, &mut sc, per_round)?;
            Ok(ns_per_step(d, per_round))
        },
    )?;
    for (side, v, cs) in [("baseline", &vb, &mut sb), ("current", &vc, &mut sc)] {
        let speed = cs.get(v.vehicle_speed)?;
        if !(speed.is_finite() && speed.abs() < 100.0) {
            cmp.notes.push(format!(
                "{side} HybridVehicle drive pattern ended at an implausible vehicle speed {speed} m/s"
            ));
        }
    }
    cmp.rows.push(Paired {
        case: format!("HybridVehicle doStep, scripted drive ({HYBRID_PERIOD:.0} s pattern)"),
        steps_per_round: per_round,
        base: b,
        cur: c,
    });

    // Standstill on the brakes.
    let per_round = opts.steps_per_batch();
    let mut sb = vb.start(base, "baseline-hybrid-rest")?;
    let mut sc = vc.start(cur, "current-hybrid-rest")?;
    sb.timed_steps(opts.warmup_steps)?;
    sc.timed_steps(opts.warmup_steps)?;
    let (b, c) = interleave(
        rounds,
        || Ok(ns_per_step(sb.timed_steps(per_round)?, per_round)),
        || Ok(ns_per_step(sc.timed_steps(per_round)?, per_round)),
    )?;
    cmp.rows.push(Paired {
        case: "HybridVehicle doStep, standstill on the brakes".to_owned(),
        steps_per_round: per_round,
        base: b,
        cur: c,
    });

    // Cruise in 4th: the pattern up to 25 s, then its cruise inputs held.
    let mut sb = vb.start(base, "baseline-hybrid-cruise")?;
    let mut sc = vc.start(cur, "current-hybrid-cruise")?;
    let to_cruise = (25.0 / H).round() as u64;
    hybrid_run_pattern(&vb, period, &starts, &mut sb, to_cruise)?;
    hybrid_run_pattern(&vc, period, &starts, &mut sc, to_cruise)?;
    let (b, c) = interleave(
        rounds,
        || Ok(ns_per_step(sb.timed_steps(per_round)?, per_round)),
        || Ok(ns_per_step(sc.timed_steps(per_round)?, per_round)),
    )?;
    for (side, v, cs) in [("baseline", &vb, &mut sb), ("current", &vc, &mut sc)] {
        let gear = v.get_int(cs, v.gear)?;
        if gear != 4 {
            cmp.notes
                .push(format!("{side} HybridVehicle cruise case ended in gear {gear}, not 4"));
        }
    }
    cmp.rows.push(Paired {
        case: "HybridVehicle doStep, cruise in 4th".to_owned(),
        steps_per_round: per_round,
        base: b,
        cur: c,
    });
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// The closed-loop WLTC (examples/drive_cycle.rs loop, as in the single-set run)
// ---------------------------------------------------------------------------------------------

/// One side's closed loop: both imports (alive for the runs), their wiring and parameters.
struct LoopSide {
    vehicle: Fmi2Import,
    controller: Fmi2Import,
    wiring: drive_cycle::Wiring,
    params: drive_cycle::ParameterFile,
}

/// Names of `values` that `md` has no variable for.
fn lacking(md: &Fmi2ModelDescription, values: &[(String, Json)]) -> Vec<String> {
    values
        .iter()
        .filter(|(name, _)| md.model_variable_by_name(name).is_err())
        .map(|(name, _)| name.clone())
        .collect()
}

/// Sets up one side. Parameters of `params` that the side's FMUs lack are an error naming
/// them, unless `drop_missing` (then they are left out, and a note says which).
fn loop_side(
    dir: &Path,
    side: &str,
    params: &drive_cycle::ParameterFile,
    drop_missing: bool,
    notes: &mut Vec<String>,
) -> Result<LoopSide, String> {
    let vehicle = import(dir, "HybridVehicle").map_err(|e| format!("{side} {e}"))?;
    let controller = import(dir, "HybridController").map_err(|e| format!("{side} {e}"))?;
    let wiring =
        drive_cycle::Wiring::new(vehicle.model_description(), controller.model_description())
            .map_err(|e| format!("{side}: {e}"))?;
    let mut params = params.clone();
    let missing_v = lacking(vehicle.model_description(), &params.vehicle);
    let missing_c = lacking(controller.model_description(), &params.controller);
    if !missing_v.is_empty() || !missing_c.is_empty() {
        let list = missing_v
            .iter()
            .map(|n| format!("HybridVehicle.{n}"))
            .chain(missing_c.iter().map(|n| format!("HybridController.{n}")))
            .collect::<Vec<_>>()
            .join(", ");
        if !drop_missing {
            return Err(format!(
                "the {side} FMUs lack {list}, which the parameter file sets{}",
                if side == "baseline" {
                    " (--baseline-drop-missing runs the baseline without them)"
                } else {
                    ""
                }
            ));
        }
        params.vehicle.retain(|(n, _)| !missing_v.contains(n));
        params.controller.retain(|(n, _)| !missing_c.contains(n));
        notes.push(format!(
            "the {side} closed loop ran without {list} (it lacks them; --baseline-drop-missing): \
             its own built-in values, so the two sides do not simulate the same calibration"
        ));
    }
    Ok(LoopSide {
        vehicle,
        controller,
        wiring,
        params,
    })
}

fn closed_loop(
    opts: &Options,
    cur_dir: &Path,
    base_dir: &Path,
    cmp: &mut Comparison,
) -> Result<(), BoxError> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let params_path = root.join("data/vehicles/default-suv.json");
    let cycle = drive_cycle::Cycle::load(&root.join("data/cycles/wltc-class3b.csv"))?;
    let params = drive_cycle::ParameterFile::load(&params_path)?;
    let base = loop_side(
        base_dir,
        "baseline",
        &params,
        opts.baseline_drop_missing,
        &mut cmp.notes,
    )?;
    let cur = loop_side(cur_dir, "current", &params, false, &mut cmp.notes)?;

    let step = drive_cycle::DEFAULT_STEP;
    let run_opts = drive_cycle::RunOptions {
        step,
        duration: cycle.end() - cycle.start(),
        record_interval: Some(drive_cycle::RECORD_INTERVAL),
        progress: false,
    };
    // Untimed warm-up of each side (page faults, caches): the first 100 s of the cycle.
    let warm = drive_cycle::RunOptions {
        duration: run_opts.duration.min(100.0),
        ..run_opts
    };
    let once = |s: &LoopSide, o: &drive_cycle::RunOptions| {
        drive_cycle::run_closed_loop(&s.vehicle, &s.controller, &s.wiring, &s.params, &cycle, o)
    };
    once(&base, &warm)?;
    once(&cur, &warm)?;

    let mut steps = 0u64;
    let mut summaries: [Option<String>; 2] = [None, None];
    let mut timed = |s: &LoopSide, which: usize| -> Result<f64, BoxError> {
        let out = once(s, &run_opts)?;
        steps = out.steps;
        if summaries[which].is_none() {
            let end = |name: &str| out.vehicle_end.get(name).copied().unwrap_or(f64::NAN);
            let litres = end("fuelMass") / out.facts.fuel_density * 1000.0;
            summaries[which] = Some(format!(
                "{:.2} l/100 km, SOC {:.3} → {:.3}, {:.2} s outside the band, {} shifts",
                litres / (end("distance") / 1000.0) * 100.0,
                out.vehicle_start.get("soc").copied().unwrap_or(f64::NAN),
                end("soc"),
                out.stats.time_outside_band,
                out.stats.shifts,
            ));
        }
        Ok(out.loop_wall.as_secs_f64())
    };
    let (mut b, mut c) = (Vec::new(), Vec::new());
    for round in 0..opts.scenario_runs {
        if round % 2 == 0 {
            b.push(timed(&base, 0)?);
            c.push(timed(&cur, 1)?);
        } else {
            c.push(timed(&cur, 1)?);
            b.push(timed(&base, 0)?);
        }
    }
    for (side, s) in ["baseline", "current"].iter().zip(&summaries) {
        if let Some(s) = s {
            cmp.notes
                .push(format!("closed-loop WLTC, {side} (first round): {s}"));
        }
    }
    let per_step = |walls: &[f64]| walls.iter().map(|w| w * 1e9 / steps as f64).collect();
    let row = Paired {
        case: format!(
            "closed loop (controller + vehicle), WLTC, per {} ms step",
            step * 1e3
        ),
        steps_per_round: steps,
        base: per_step(&b),
        cur: per_step(&c),
    };
    cmp.closed_loop = Some(LoopResult {
        sim_time: run_opts.duration,
        base_rtf: run_opts.duration / median(&b),
        cur_rtf: run_opts.duration / median(&c),
        ratio: row.ratio(),
    });
    cmp.rows.push(row);
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Report
// ---------------------------------------------------------------------------------------------

fn print_comparison(cmp: &Comparison, opts: &Options) {
    println!(
        "\nBaseline vs current, interleaved in this run (ns per step: median over rounds; \
         C/B: median of the per-round ratios, (min–max) over rounds):\n"
    );
    let case_w = cmp
        .rows
        .iter()
        .map(|r| r.case.chars().count())
        .max()
        .unwrap_or(4)
        .max(4);
    println!(
        "  {:<case_w$} {:>6} {:>9} {:>11} {:>11} {:>7}  (min–max)",
        "case", "rounds", "steps/rd", "baseline", "current", "C/B"
    );
    println!("  {}", "-".repeat(case_w + 6 + 9 + 11 + 11 + 7 + 17));
    for r in &cmp.rows {
        let (lo, hi) = r.spread();
        println!(
            "  {:<case_w$} {:>6} {:>9} {:>11.1} {:>11.1} {:>7.3}  ({lo:.3}–{hi:.3})",
            r.case,
            r.base.len(),
            r.steps_per_round,
            median(&r.base),
            median(&r.cur),
            r.ratio(),
        );
    }

    if let Some(l) = &cmp.closed_loop {
        println!(
            "\nClosed-loop WLTC ({:.0} s simulated), × real time (median over rounds): \
             baseline {:.0}×, current {:.0}×",
            l.sim_time, l.base_rtf, l.cur_rtf
        );
        if let Some(x) = opts.baseline_speed {
            println!(
                "  scaled (an estimate): the baseline at {x:.0}× on a quiet machine (as stated with \
                 --baseline-speed) → current ≈ {:.0}× ({x:.0} / {:.3})",
                x / l.ratio,
                l.ratio
            );
        }
    }

    if !cmp.skipped.is_empty() {
        println!("\nSkipped:");
        for s in &cmp.skipped {
            println!("  - {s}");
        }
    }
    if !cmp.notes.is_empty() {
        println!("\nNotes:");
        for n in &cmp.notes {
            println!("  - {n}");
        }
    }

    // Issue 12's budget, judged on the current build's figures of this run.
    println!();
    if let Some(r) = cmp.rows.iter().find(|r| r.case.contains("scripted drive")) {
        let med = median(&r.cur);
        println!(
            "Budget: HybridVehicle step ≤ {BUDGET_HYBRID_NS:.0} ns (scripted drive, h = 1 ms): \
             current median {med:.1} ns in this run → {}",
            if med <= BUDGET_HYBRID_NS {
                "MET"
            } else {
                "NOT MET"
            }
        );
    }
    if let Some(l) = &cmp.closed_loop {
        let verdict = |x: f64| {
            if x >= TARGET_CLOSED_LOOP_RTF {
                "MET"
            } else {
                "NOT MET"
            }
        };
        print!(
            "Budget: closed-loop WLTC ≥ {TARGET_CLOSED_LOOP_RTF:.0}× real time: current {:.0}× \
             in this run → {}",
            l.cur_rtf,
            verdict(l.cur_rtf)
        );
        match opts.baseline_speed {
            Some(x) => println!(
                "; scaled estimate {:.0}× → {}",
                x / l.ratio,
                verdict(x / l.ratio)
            ),
            None => println!(),
        }
    }
}
