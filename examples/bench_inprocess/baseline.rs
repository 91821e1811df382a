//! `--baseline DIR`: the HybridVehicle doStep cases and the closed-loop WLTC, each run on a
//! baseline set of FMUs (DIR) and on the current set, interleaved in one run.
//!
//! The shared machine's speed drifts by up to 3× between hours, so absolute figures from
//! different runs cannot be compared; a baseline timed alongside, round by round, can. Both
//! sides run in every round (the order alternates, B C / C B, so that a drift within a round
//! does not favour one side), and each round gives one current/baseline ratio; the ratio
//! reported is their median, the spread their min–max (and interquartile range).
//!
//! Other users' processes preempt ours. The doStep cases are therefore timed in short rounds
//! ([`CHUNK_STEPS`], about a millisecond) and a round counts only if neither side was switched
//! out during its timed stretch (the timeslice counter of /proc/thread-self/schedstat did not
//! move). A closed-loop round lasts seconds and is always preempted: it is measured on the
//! thread's on-CPU time (schedstat's run time, updated at least every scheduler tick, so
//! within a few ms over several seconds) as well as on the wall clock.

use fmi::fmi2::schema::Fmi2ModelDescription;
use serde_json::Value as Json;

use super::*;

/// Issue 12's performance budget: the in-process HybridVehicle step (scripted drive, h = 1 ms).
const BUDGET_HYBRID_NS: f64 = 1500.0;

/// Steps per side per round in the doStep cases: short enough that most rounds run without a
/// preemption on a loaded machine, long enough that the clock reads do not matter.
const CHUNK_STEPS: u64 = 250;

/// Fewest clean rounds for a doStep case to be judged on clean rounds only.
const MIN_CLEAN_ROUNDS: usize = 5;

/// This thread's scheduler statistics: (on-CPU time in ns, timeslices run so far).
fn schedstat() -> Option<(u64, u64)> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let mut fields = text.split_whitespace().map(str::parse::<u64>);
    let run_ns = fields.next()?.ok()?;
    let _wait_ns = fields.next()?;
    let slices = fields.next()?.ok()?;
    Some((run_ns, slices))
}

/// One side's timed stretch of one round.
#[derive(Clone, Copy)]
struct Sample {
    /// Wall time of the stretch.
    wall: f64,
    /// On-CPU time of the thread over the stretch (`None`: schedstat unreadable).
    cpu: Option<f64>,
    /// The thread was not switched out during the stretch (`false` if unknown).
    clean: bool,
}

/// Times `f` (which returns the wall time of its timed part), with the scheduler statistics
/// read just outside it.
fn sample(f: impl FnOnce() -> Result<Duration, BoxError>) -> Result<Sample, BoxError> {
    let before = schedstat();
    let wall = f()?.as_secs_f64();
    let after = schedstat();
    Ok(match (before, after) {
        (Some((r0, s0)), Some((r1, s1))) => Sample {
            wall,
            cpu: Some(r1.saturating_sub(r0) as f64 * 1e-9),
            clean: s1 == s0,
        },
        _ => Sample {
            wall,
            cpu: None,
            clean: false,
        },
    })
}

/// One case measured on both sides: per-round figures (ns per step) of each.
struct Paired {
    case: String,
    /// Which time the figures are: "wall", "on-CPU", "wall, clean rounds".
    clock: &'static str,
    /// Rounds run (the figures may hold only the clean ones).
    rounds: usize,
    steps_per_round: u64,
    base: Vec<f64>,
    cur: Vec<f64>,
}

impl Paired {
    /// current / baseline of each round.
    fn ratios(&self) -> Vec<f64> {
        self.cur
            .iter()
            .zip(&self.base)
            .map(|(c, b)| c / b)
            .collect()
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

    /// 25th and 75th percentiles of the per-round ratios (nearest rank).
    fn quartiles(&self) -> (f64, f64) {
        let mut r = self.ratios();
        r.sort_by(f64::total_cmp);
        let at = |q: f64| r[((q * (r.len() - 1) as f64).round() as usize).min(r.len() - 1)];
        if r.is_empty() {
            (f64::NAN, f64::NAN)
        } else {
            (at(0.25), at(0.75))
        }
    }
}

/// The closed loop's × real time of both sides (the per-step rows live in [`Paired`]s).
struct LoopResult {
    sim_time: f64,
    base_rtf: f64,
    cur_rtf: f64,
    /// From on-CPU time: what a quiet machine would show, roughly.
    cpu_rtf: Option<(f64, f64)>,
    /// current/baseline used for the scaled figure (on-CPU if available, else wall), and its
    /// min–max over the rounds.
    ratio: f64,
    spread: (f64, f64),
    ratio_clock: &'static str,
}

#[derive(Default)]
struct Comparison {
    rows: Vec<Paired>,
    closed_loop: Option<LoopResult>,
    /// Cases not run, with the reason.
    skipped: Vec<String>,
    notes: Vec<String>,
}

/// `rounds` rounds of `base` and `cur`, in alternating order; each returns one sample.
fn interleave(
    rounds: usize,
    mut base: impl FnMut() -> Result<Sample, BoxError>,
    mut cur: impl FnMut() -> Result<Sample, BoxError>,
) -> Result<Vec<(Sample, Sample)>, BoxError> {
    let mut pairs = Vec::with_capacity(rounds);
    for round in 0..rounds {
        if round % 2 == 0 {
            let b = base()?;
            pairs.push((b, cur()?));
        } else {
            let c = cur()?;
            pairs.push((base()?, c));
        }
    }
    Ok(pairs)
}

/// A doStep case's row from its samples: wall time per step over the clean rounds (all
/// rounds, with a note, when fewer than [`MIN_CLEAN_ROUNDS`] are clean).
fn step_row(
    case: String,
    steps: u64,
    pairs: &[(Sample, Sample)],
    notes: &mut Vec<String>,
) -> Paired {
    let clean: Vec<&(Sample, Sample)> = pairs.iter().filter(|(b, c)| b.clean && c.clean).collect();
    let (used, clock): (Vec<&(Sample, Sample)>, _) = if clean.len() >= MIN_CLEAN_ROUNDS {
        (clean, "wall, clean rounds")
    } else {
        notes.push(format!(
            "{case}: only {} of {} rounds ran without a preemption; all rounds used",
            clean.len(),
            pairs.len()
        ));
        (pairs.iter().collect(), "wall, all rounds")
    };
    let per_step = |s: &Sample| s.wall * 1e9 / steps as f64;
    Paired {
        case,
        clock,
        rounds: pairs.len(),
        steps_per_round: steps,
        base: used.iter().map(|(b, _)| per_step(b)).collect(),
        cur: used.iter().map(|(_, c)| per_step(c)).collect(),
    }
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
            println!("  HybridVehicle: doStep cases, rounds of {CHUNK_STEPS} steps per side ...");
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
    let rounds = |total: u64| total.div_ceil(CHUNK_STEPS) as usize;

    // Scripted drive: at least one whole period; both instances follow the same pattern, so
    // each round compares the same stretch of it.
    let mut sb = vb.start(base, "baseline-hybrid-drive")?;
    let mut sc = vc.start(cur, "current-hybrid-drive")?;
    hybrid_run_pattern(&vb, period, &starts, &mut sb, opts.warmup_steps)?;
    hybrid_run_pattern(&vc, period, &starts, &mut sc, opts.warmup_steps)?;
    let pairs = interleave(
        rounds(opts.steps.max(period)),
        || sample(|| hybrid_run_pattern(&vb, period, &starts, &mut sb, CHUNK_STEPS)),
        || sample(|| hybrid_run_pattern(&vc, period, &starts, &mut sc, CHUNK_STEPS)),
    )?;
    for (side, v, cs) in [("baseline", &vb, &mut sb), ("current", &vc, &mut sc)] {
        let speed = cs.get(v.vehicle_speed)?;
        if !(speed.is_finite() && speed.abs() < 100.0) {
            cmp.notes.push(format!(
                "{side} HybridVehicle drive pattern ended at an implausible vehicle speed {speed} m/s"
            ));
        }
    }
    let row = step_row(
        format!("HybridVehicle doStep, scripted drive ({HYBRID_PERIOD:.0} s pattern)"),
        CHUNK_STEPS,
        &pairs,
        &mut cmp.notes,
    );
    cmp.rows.push(row);

    // Standstill on the brakes.
    let mut sb = vb.start(base, "baseline-hybrid-rest")?;
    let mut sc = vc.start(cur, "current-hybrid-rest")?;
    sb.timed_steps(opts.warmup_steps)?;
    sc.timed_steps(opts.warmup_steps)?;
    let pairs = interleave(
        rounds(opts.steps),
        || sample(|| sb.timed_steps(CHUNK_STEPS)),
        || sample(|| sc.timed_steps(CHUNK_STEPS)),
    )?;
    let row = step_row(
        "HybridVehicle doStep, standstill on the brakes".to_owned(),
        CHUNK_STEPS,
        &pairs,
        &mut cmp.notes,
    );
    cmp.rows.push(row);

    // Cruise in 4th: the pattern up to 25 s, then its cruise inputs held.
    let mut sb = vb.start(base, "baseline-hybrid-cruise")?;
    let mut sc = vc.start(cur, "current-hybrid-cruise")?;
    let to_cruise = (25.0 / H).round() as u64;
    hybrid_run_pattern(&vb, period, &starts, &mut sb, to_cruise)?;
    hybrid_run_pattern(&vc, period, &starts, &mut sc, to_cruise)?;
    let pairs = interleave(
        rounds(opts.steps),
        || sample(|| sb.timed_steps(CHUNK_STEPS)),
        || sample(|| sc.timed_steps(CHUNK_STEPS)),
    )?;
    for (side, v, cs) in [("baseline", &vb, &mut sb), ("current", &vc, &mut sc)] {
        let gear = v.get_int(cs, v.gear)?;
        if gear != 4 {
            cmp.notes.push(format!(
                "{side} HybridVehicle cruise case ended in gear {gear}, not 4"
            ));
        }
    }
    let row = step_row(
        "HybridVehicle doStep, cruise in 4th".to_owned(),
        CHUNK_STEPS,
        &pairs,
        &mut cmp.notes,
    );
    cmp.rows.push(row);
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
    let mut timed = |s: &LoopSide, which: usize| -> Result<Sample, BoxError> {
        sample(|| {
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
            // The loop only: setup (instantiate, initialize) is not part of the real-time
            // figure. The on-CPU time of the sample includes it (a few ms of seconds).
            Ok(out.loop_wall)
        })
    };
    // The rounds of [`interleave`], written out: both sides share `timed`.
    let mut pairs = Vec::with_capacity(opts.scenario_runs);
    for round in 0..opts.scenario_runs {
        if round % 2 == 0 {
            let b = timed(&base, 0)?;
            pairs.push((b, timed(&cur, 1)?));
        } else {
            let c = timed(&cur, 1)?;
            pairs.push((timed(&base, 0)?, c));
        }
    }
    for (side, s) in ["baseline", "current"].iter().zip(&summaries) {
        if let Some(s) = s {
            cmp.notes
                .push(format!("closed-loop WLTC, {side} (first round): {s}"));
        }
    }
    let case = format!(
        "closed loop (controller + vehicle), WLTC, per {} ms step",
        step * 1e3
    );
    let per_step = |t: f64| t * 1e9 / steps as f64;
    let wall = Paired {
        case: case.clone(),
        clock: "wall",
        rounds: pairs.len(),
        steps_per_round: steps,
        base: pairs.iter().map(|(b, _)| per_step(b.wall)).collect(),
        cur: pairs.iter().map(|(_, c)| per_step(c.wall)).collect(),
    };
    let rtf = |per_step_ns: &[f64]| run_opts.duration / (median(per_step_ns) * 1e-9 * steps as f64);
    let cpu: Option<Paired> = pairs
        .iter()
        .map(|(b, c)| Some((per_step(b.cpu?), per_step(c.cpu?))))
        .collect::<Option<Vec<_>>>()
        .map(|v| Paired {
            case,
            clock: "on-CPU",
            rounds: pairs.len(),
            steps_per_round: steps,
            base: v.iter().map(|p| p.0).collect(),
            cur: v.iter().map(|p| p.1).collect(),
        });
    cmp.closed_loop = Some(LoopResult {
        sim_time: run_opts.duration,
        base_rtf: rtf(&wall.base),
        cur_rtf: rtf(&wall.cur),
        cpu_rtf: cpu.as_ref().map(|c| (rtf(&c.base), rtf(&c.cur))),
        ratio: cpu.as_ref().unwrap_or(&wall).ratio(),
        spread: cpu.as_ref().unwrap_or(&wall).spread(),
        ratio_clock: cpu.as_ref().unwrap_or(&wall).clock,
    });
    cmp.rows.push(wall);
    cmp.rows.extend(cpu);
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Report
// ---------------------------------------------------------------------------------------------

fn print_comparison(cmp: &Comparison, opts: &Options) {
    println!(
        "\nBaseline (B) vs current (C), interleaved in this run. ns per step: median over the \
         rounds used; C/B: median of the per-round ratios, (min–max) and [25th–75th percentile] \
         over those rounds:\n"
    );
    let case_w = cmp
        .rows
        .iter()
        .map(|r| r.case.chars().count())
        .max()
        .unwrap_or(4)
        .max(4);
    println!(
        "  {:<case_w$} {:<18} {:>9} {:>9} {:>10} {:>10} {:>7}  (min–max)      [p25–p75]",
        "case", "time", "rounds", "steps/rd", "B ns/step", "C ns/step", "C/B"
    );
    println!("  {}", "-".repeat(case_w + 18 + 9 + 9 + 10 + 10 + 7 + 36));
    for r in &cmp.rows {
        let (lo, hi) = r.spread();
        let (q1, q3) = r.quartiles();
        let rounds = if r.base.len() == r.rounds {
            r.rounds.to_string()
        } else {
            format!("{}/{}", r.base.len(), r.rounds)
        };
        println!(
            "  {:<case_w$} {:<18} {:>9} {:>9} {:>10.1} {:>10.1} {:>7.3}  ({lo:.3}–{hi:.3}) \
             [{q1:.3}–{q3:.3}]",
            r.case,
            r.clock,
            rounds,
            r.steps_per_round,
            median(&r.base),
            median(&r.cur),
            r.ratio(),
        );
    }
    println!(
        "  (rounds a/b: a of the b rounds ran without a preemption on either side; only those \
         are used)"
    );

    if let Some(l) = &cmp.closed_loop {
        println!(
            "\nClosed-loop WLTC ({:.0} s simulated), × real time, median over rounds: \
             wall clock B {:.0}×, C {:.0}×",
            l.sim_time, l.base_rtf, l.cur_rtf
        );
        if let Some((b, c)) = l.cpu_rtf {
            println!(
                "  from on-CPU time (what a quiet machine would show, roughly): B {b:.0}×, C {c:.0}×"
            );
        }
        if let Some(x) = opts.baseline_speed {
            println!(
                "  scaled, an estimate: B at {x:.0}× on a quiet machine (--baseline-speed) → \
                 C ≈ {:.0}× ({x:.0} / {:.3}, the {} C/B ratio; {:.0}–{:.0}× over the rounds' \
                 ratios)",
                x / l.ratio,
                l.ratio,
                l.ratio_clock,
                x / l.spread.1,
                x / l.spread.0,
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
    let verdict = |met: bool| if met { "MET" } else { "NOT MET" };
    if let Some(r) = cmp.rows.iter().find(|r| r.case.contains("scripted drive")) {
        let med = median(&r.cur);
        println!(
            "Budget: HybridVehicle step ≤ {BUDGET_HYBRID_NS:.0} ns (scripted drive, h = 1 ms): \
             C median {med:.1} ns in this run ({}) → {}",
            r.clock,
            verdict(med <= BUDGET_HYBRID_NS)
        );
    }
    if let Some(l) = &cmp.closed_loop {
        let mut line = format!(
            "Budget: closed-loop WLTC ≥ {TARGET_CLOSED_LOOP_RTF:.0}× real time: C {:.0}× wall \
             clock in this run → {}",
            l.cur_rtf,
            verdict(l.cur_rtf >= TARGET_CLOSED_LOOP_RTF)
        );
        if let Some((_, c)) = l.cpu_rtf {
            line += &format!(
                "; {c:.0}× from on-CPU time → {}",
                verdict(c >= TARGET_CLOSED_LOOP_RTF)
            );
        }
        if let Some(x) = opts.baseline_speed {
            line += &format!(
                "; scaled estimate {:.0}× (rounds {:.0}–{:.0}×) → {}",
                x / l.ratio,
                x / l.spread.1,
                x / l.spread.0,
                verdict(x / l.ratio >= TARGET_CLOSED_LOOP_RTF)
            );
        }
        println!("{line}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paired(base: &[f64], cur: &[f64]) -> Paired {
        Paired {
            case: "t".to_owned(),
            clock: "wall",
            rounds: base.len(),
            steps_per_round: 1,
            base: base.to_vec(),
            cur: cur.to_vec(),
        }
    }

    #[test]
    fn ratio_is_paired_per_round() {
        // The machine slows down 3× between rounds; each round's ratio is still 1.1.
        let p = paired(&[100.0, 300.0, 200.0], &[110.0, 330.0, 220.0]);
        assert!((p.ratio() - 1.1).abs() < 1e-12);
        let (lo, hi) = p.spread();
        assert!((lo - 1.1).abs() < 1e-12 && (hi - 1.1).abs() < 1e-12);
        let p = paired(&[1.0; 5], &[0.8, 0.9, 1.0, 1.1, 1.5]);
        assert_eq!(p.ratio(), 1.0);
        assert_eq!(p.spread(), (0.8, 1.5));
        assert_eq!(p.quartiles(), (0.9, 1.1));
    }

    #[test]
    fn interleave_alternates_the_order() {
        let log = std::cell::RefCell::new(String::new());
        let s = Sample {
            wall: 1.0,
            cpu: None,
            clean: true,
        };
        let pairs = interleave(
            4,
            || {
                log.borrow_mut().push('B');
                Ok(s)
            },
            || {
                log.borrow_mut().push('C');
                Ok(s)
            },
        )
        .unwrap();
        assert_eq!(pairs.len(), 4);
        assert_eq!(log.into_inner(), "BCCBBCCB");
    }

    #[test]
    fn options_parse() {
        let args = |a: &[&str]| Options::parse(a.iter().map(|s| (*s).to_owned()));
        let o = args(&["--quick", "--baseline", "/tmp/x", "--baseline-speed", "893"]).unwrap();
        assert_eq!(o.baseline.as_deref(), Some(Path::new("/tmp/x")));
        assert_eq!(o.baseline_speed, Some(893.0));
        assert_eq!(o.scenario_runs, 3);
        assert!(args(&["--baseline-speed", "893"]).is_err());
        assert!(args(&["--baseline", "/tmp/x", "--baseline-speed", "-1"]).is_err());
        assert!(args(&["--baseline"]).is_err());
        assert!(args(&[]).unwrap().baseline.is_none());
        assert_eq!(
            args(&["--quick", "--rounds", "9"]).unwrap().scenario_runs,
            9
        );
        assert_eq!(
            args(&["--rounds", "9", "--quick"]).unwrap().scenario_runs,
            9
        );
        assert!(args(&["--rounds", "0"]).is_err());
    }
}
