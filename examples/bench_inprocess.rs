//! In-process benchmark of the packaged FMUs, driven through the third-party `fmi` crate (0.8)
//! importer exactly like a co-simulation master would: unzip, parse, dlopen, fmi2DoStep.
//!
//! ```text
//! cargo xtask dist                                   # builds target/fmu/*.fmu
//! cargo run --release --example bench_inprocess      # full run (~200k steps per case)
//! cargo run --release --example bench_inprocess -- --quick
//! cargo run --release --example bench_inprocess -- --quick --baseline DIR [--baseline-speed X]
//! ```
//!
//! `--baseline DIR` compares the FMUs in DIR (e.g. built from an older commit, see
//! `cargo xtask bench --baseline-rev REV`) with the current ones, interleaved in one run
//! ([`baseline`]); without it the output is the single-set report below.
//!
//! The FMU directory can be overridden with `POWERTRAIN_FMU_DIR` (default `<workspace>/target/fmu`).
//! The FMU binary itself is whatever `cargo xtask dist` packaged; the profile of this example only
//! affects the (thin) importer side.
//!
//! Adding a model: write `fn bench_<model>(import: &Fmi2Import, opts: &Options, report: &mut
//! Report) -> Result<(), BoxError>` and add one line to [`DRIVERS`].

use std::error::Error;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use fmi::fmi2::binding::{fmi2Boolean, fmi2ValueReference};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, FmuState, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};

#[path = "bench_inprocess/baseline.rs"]
mod baseline;

type BoxError = Box<dyn Error>;
type Driver = fn(&Fmi2Import, &Options, &mut Report) -> Result<(), BoxError>;

/// The FMUs this benchmark knows how to drive: (model identifier, driver).
const DRIVERS: &[(&str, Driver)] = &[
    ("Clutch", bench_clutch),
    ("Gearbox", bench_gearbox),
    ("HybridVehicle", bench_hybrid),
    ("HybridController", bench_closed_loop),
];

/// Target cost of one fmi2DoStep at a 1 ms communication step.
const TARGET_NS_PER_STEP: f64 = 1000.0;

/// Communication step size.
const H: f64 = 1e-3;

// ---------------------------------------------------------------------------------------------
// Options and report
// ---------------------------------------------------------------------------------------------

struct Options {
    /// Timed steps per doStep case (split into `batches` batches).
    steps: u64,
    batches: u64,
    warmup_steps: u64,
    /// Repetitions of each scenario (wall-time measurements); with `--baseline`, the rounds of
    /// the closed loop.
    scenario_runs: usize,
    /// `--baseline DIR`: compare against the FMUs in DIR, interleaved ([`baseline`]).
    baseline: Option<PathBuf>,
    /// `--baseline-speed X`: the baseline's closed-loop × real time on a quiet machine.
    baseline_speed: Option<f64>,
    /// `--baseline-drop-missing`: run the baseline without the parameters it does not have.
    baseline_drop_missing: bool,
}

const USAGE: &str = "\
usage: bench_inprocess [--quick] [--rounds N] [--baseline DIR [--baseline-speed X] [--baseline-drop-missing]]

  --quick                  fewer steps and runs (20k steps per case, 3 runs/rounds)
  --baseline DIR           run the HybridVehicle cases and the closed-loop WLTC on the FMUs in
                           DIR (e.g. built from an older commit) and on the current ones,
                           interleaved in one run, and report current/baseline per case
  --baseline-speed X       the baseline's closed-loop × real time measured on a quiet machine:
                           also print the current build's figure scaled by the measured ratio
                           (an estimate)
  --baseline-drop-missing  run the baseline closed loop without the parameters of the parameter
                           file it does not have (listed), instead of skipping the case
  --rounds N               closed-loop rounds per side with --baseline (default 5, --quick 3),
                           scenario runs otherwise
";

impl Options {
    fn from_args() -> Result<Self, BoxError> {
        Self::parse(std::env::args().skip(1))
    }

    fn parse(args: impl IntoIterator<Item = String>) -> Result<Self, BoxError> {
        let mut opts = Options {
            steps: 200_000,
            batches: 20,
            warmup_steps: 20_000,
            scenario_runs: 5,
            baseline: None,
            baseline_speed: None,
            baseline_drop_missing: false,
        };
        let mut rounds = None;
        let mut args = args.into_iter();
        while let Some(arg) = args.next() {
            let mut value = |name: &str| {
                args.next()
                    .ok_or_else(|| format!("{name} needs a value (try --help)"))
            };
            match arg.as_str() {
                "--quick" => {
                    opts.steps = 20_000;
                    opts.warmup_steps = 2_000;
                    opts.scenario_runs = 3;
                }
                "--baseline" => opts.baseline = Some(PathBuf::from(value("--baseline")?)),
                "--baseline-speed" => {
                    let text = value("--baseline-speed")?;
                    let x: f64 = text
                        .parse()
                        .ok()
                        .filter(|x: &f64| x.is_finite() && *x > 0.0)
                        .ok_or_else(|| {
                            format!("--baseline-speed: {text:?} is not a positive number")
                        })?;
                    opts.baseline_speed = Some(x);
                }
                "--baseline-drop-missing" => opts.baseline_drop_missing = true,
                "--rounds" => {
                    let text = value("--rounds")?;
                    rounds = text
                        .parse()
                        .ok()
                        .filter(|n| *n > 0)
                        .map(Some)
                        .ok_or_else(|| format!("--rounds: {text:?} is not a positive count"))?;
                }
                "-h" | "--help" => {
                    print!("{USAGE}");
                    std::process::exit(0);
                }
                other => return Err(format!("unknown argument {other:?} (try --help)").into()),
            }
        }
        // After the loop: `--rounds` wins over `--quick` in either order.
        if let Some(n) = rounds {
            opts.scenario_runs = n;
        }
        if opts.baseline.is_none() && (opts.baseline_speed.is_some() || opts.baseline_drop_missing)
        {
            return Err("--baseline-speed and --baseline-drop-missing need --baseline DIR".into());
        }
        Ok(opts)
    }

    fn steps_per_batch(&self) -> u64 {
        (self.steps / self.batches).max(1)
    }
}

/// Per-step cost of one doStep case, from `batches` timed batches.
struct StepRow {
    fmu: &'static str,
    case: String,
    steps: u64,
    total: Duration,
    batch_ns_per_step: Vec<f64>,
    /// Whether this row is judged against [`TARGET_NS_PER_STEP`].
    headline: bool,
}

impl StepRow {
    fn mean_ns(&self) -> f64 {
        self.total.as_nanos() as f64 / self.steps as f64
    }

    fn median_ns(&self) -> f64 {
        median(&self.batch_ns_per_step)
    }

    fn min_ns(&self) -> f64 {
        self.batch_ns_per_step
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    }

    fn max_ns(&self) -> f64 {
        self.batch_ns_per_step.iter().copied().fold(0.0, f64::max)
    }
}

/// Wall time of a complete simulated scenario, from several runs.
struct ScenarioRow {
    fmu: &'static str,
    scenario: String,
    sim_time: f64,
    steps: u64,
    /// Loop wall time of each run (set inputs + doStep + get outputs, every step).
    runs: Vec<Duration>,
    /// Instantiate + setup + initialization time of each run.
    setup: Vec<Duration>,
    note: String,
}

#[derive(Default)]
struct Report {
    imports: Vec<(&'static str, Duration)>,
    steps: Vec<StepRow>,
    scenarios: Vec<ScenarioRow>,
    notes: Vec<String>,
}

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn median_duration(values: &[Duration]) -> Duration {
    let secs: Vec<f64> = values.iter().map(Duration::as_secs_f64).collect();
    Duration::from_secs_f64(median(&secs))
}

fn fmt_duration(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s >= 1.0 {
        format!("{s:.3} s")
    } else if s >= 1e-3 {
        format!("{:.3} ms", s * 1e3)
    } else {
        format!("{:.1} µs", s * 1e6)
    }
}

// ---------------------------------------------------------------------------------------------
// A thin co-simulation driver (shared by all models)
// ---------------------------------------------------------------------------------------------

fn vr(import: &Fmi2Import, name: &str) -> Result<fmi2ValueReference, BoxError> {
    Ok(import
        .model_description()
        .model_variable_by_name(name)?
        .value_reference)
}

/// One co-simulation instance plus its communication-point counter.
struct Cs {
    inst: InstanceCS,
    /// Completed communication steps; the time is `k * H` (no accumulated rounding drift).
    k: u64,
}

/// A saved FMU state together with the communication point it belongs to.
struct Saved {
    state: FmuState,
    k: u64,
}

impl Cs {
    /// Instantiates (logging off), sets up the experiment and the `exact` start values, enters
    /// initialization mode, sets the `inputs`, and exits initialization mode.
    fn start(
        import: &Fmi2Import,
        name: &str,
        parameters: &[(fmi2ValueReference, f64)],
        inputs: &[(fmi2ValueReference, f64)],
    ) -> Result<Self, BoxError> {
        let mut inst = import.instantiate_cs(name, false, false)?;
        inst.setup_experiment(None, 0.0, None)?;
        let (vrs, vals): (Vec<_>, Vec<_>) = parameters.iter().copied().unzip();
        inst.set_real(&vrs, &vals)?;
        inst.enter_initialization_mode()?;
        let (vrs, vals): (Vec<_>, Vec<_>) = inputs.iter().copied().unzip();
        inst.set_real(&vrs, &vals)?;
        inst.exit_initialization_mode()?;
        Ok(Cs { inst, k: 0 })
    }

    fn time(&self) -> f64 {
        self.k as f64 * H
    }

    #[inline]
    fn step(&mut self) -> Result<(), BoxError> {
        self.inst.do_step(self.k as f64 * H, H, true)?;
        self.k += 1;
        Ok(())
    }

    /// `n` doSteps and nothing else inside the timed region.
    fn timed_steps(&mut self, n: u64) -> Result<Duration, BoxError> {
        let t0 = Instant::now();
        for _ in 0..n {
            self.inst.do_step(self.k as f64 * H, H, true)?;
            self.k += 1;
        }
        Ok(t0.elapsed())
    }

    fn set(&mut self, vr: fmi2ValueReference, value: f64) -> Result<(), BoxError> {
        self.inst.set_real(&[vr], &[value])?;
        Ok(())
    }

    fn get(&mut self, vr: fmi2ValueReference) -> Result<f64, BoxError> {
        let mut v = [f64::NAN];
        self.inst.get_real(&[vr], &mut v)?;
        Ok(v[0])
    }

    fn get_bool(&mut self, vr: fmi2ValueReference) -> Result<bool, BoxError> {
        let mut v: [fmi2Boolean; 1] = [0];
        self.inst.get_boolean(&[vr], &mut v)?;
        Ok(v[0] != 0)
    }

    fn save(&mut self) -> Result<Saved, BoxError> {
        Ok(Saved {
            state: self.inst.get_fmu_state()?,
            k: self.k,
        })
    }

    fn restore(&mut self, saved: &Saved) -> Result<(), BoxError> {
        self.inst.set_fmu_state(&saved.state).ok()?;
        self.k = saved.k;
        Ok(())
    }
}

/// Times `batches` batches; `batch` runs one batch and returns (steps done, time spent in doStep).
fn time_batches(
    fmu: &'static str,
    case: impl Into<String>,
    batches: u64,
    headline: bool,
    mut batch: impl FnMut() -> Result<(u64, Duration), BoxError>,
) -> Result<StepRow, BoxError> {
    let mut row = StepRow {
        fmu,
        case: case.into(),
        steps: 0,
        total: Duration::ZERO,
        batch_ns_per_step: Vec::new(),
        headline,
    };
    for _ in 0..batches {
        let (n, d) = batch()?;
        row.steps += n;
        row.total += d;
        row.batch_ns_per_step
            .push(d.as_nanos() as f64 / n.max(1) as f64);
    }
    Ok(row)
}

// ---------------------------------------------------------------------------------------------
// Clutch
// ---------------------------------------------------------------------------------------------

struct ClutchVrs {
    current: fmi2ValueReference,
    input_torque: fmi2ValueReference,
    load_torque: fmi2ValueReference,
    input_speed_start: fmi2ValueReference,
    output_speed_start: fmi2ValueReference,
    input_speed: fmi2ValueReference,
    output_speed: fmi2ValueReference,
    slip_speed: fmi2ValueReference,
    locked: fmi2ValueReference,
    transmitted_torque: fmi2ValueReference,
    torque_capacity: fmi2ValueReference,
    dissipated_energy: fmi2ValueReference,
}

impl ClutchVrs {
    fn new(import: &Fmi2Import) -> Result<Self, BoxError> {
        Ok(Self {
            current: vr(import, "solenoidCurrent")?,
            input_torque: vr(import, "inputTorque")?,
            load_torque: vr(import, "loadTorque")?,
            input_speed_start: vr(import, "inputSpeedStart")?,
            output_speed_start: vr(import, "outputSpeedStart")?,
            input_speed: vr(import, "inputSpeed")?,
            output_speed: vr(import, "outputSpeed")?,
            slip_speed: vr(import, "slipSpeed")?,
            locked: vr(import, "locked")?,
            transmitted_torque: vr(import, "transmittedTorque")?,
            torque_capacity: vr(import, "torqueCapacity")?,
            dissipated_energy: vr(import, "dissipatedEnergy")?,
        })
    }

    /// Start speeds (parameters) and constant inputs.
    fn start(
        &self,
        import: &Fmi2Import,
        name: &str,
        speeds: (f64, f64),
        current: f64,
        torques: (f64, f64),
    ) -> Result<Cs, BoxError> {
        Cs::start(
            import,
            name,
            &[
                (self.input_speed_start, speeds.0),
                (self.output_speed_start, speeds.1),
            ],
            &[
                (self.current, current),
                (self.input_torque, torques.0),
                (self.load_torque, torques.1),
            ],
        )
    }
}

/// Mixed duty cycle: engine and load torque 20 N·m each, both sides start at 150 rad/s; the
/// current alternates 0 A (open: the sides drift apart) and 0.8 A (fill, slip, lock) every
/// 200 ms. Net external torque is zero, so the cycle is periodic and speeds stay bounded.
const CYCLE_HALF_STEPS: u64 = 200;
const CYCLE_CURRENT: f64 = 0.8;
const CYCLE_TORQUE: f64 = 20.0;

fn bench_clutch(import: &Fmi2Import, opts: &Options, report: &mut Report) -> Result<(), BoxError> {
    const FMU: &str = "Clutch";
    let v = ClutchVrs::new(import)?;
    let per_batch = opts.steps_per_batch();

    // --- Mixed cycle ------------------------------------------------------------------------
    let mut cs = v.start(
        import,
        "bench-cycle",
        (150.0, 150.0),
        0.0,
        (CYCLE_TORQUE, CYCLE_TORQUE),
    )?;
    // One untimed period to characterize the phase mix.
    let (mut open, mut slipping, mut locked) = (0u32, 0u32, 0u32);
    for half in 0..2 {
        cs.set(v.current, if half == 0 { 0.0 } else { CYCLE_CURRENT })?;
        for _ in 0..CYCLE_HALF_STEPS {
            cs.step()?;
            if cs.get_bool(v.locked)? {
                locked += 1;
            } else if cs.get(v.torque_capacity)? > 0.0 {
                slipping += 1;
            } else {
                open += 1;
            }
        }
    }
    let period = 2 * CYCLE_HALF_STEPS;
    let pct = |n: u32| 100.0 * f64::from(n) / period as f64;
    // Warm-up (whole periods so that the timed batches start at a period boundary).
    let mut half_index = 0u64;
    let mut run_cycle = |cs: &mut Cs, n: u64| -> Result<Duration, BoxError> {
        let mut spent = Duration::ZERO;
        let mut left = n;
        while left > 0 {
            let pos = cs.k % CYCLE_HALF_STEPS;
            if pos == 0 {
                // Input changes sit outside the timed region.
                let current = if half_index.is_multiple_of(2) {
                    0.0
                } else {
                    CYCLE_CURRENT
                };
                cs.set(v.current, current)?;
                half_index += 1;
            }
            let chunk = (CYCLE_HALF_STEPS - pos).min(left);
            spent += cs.timed_steps(chunk)?;
            left -= chunk;
        }
        Ok(spent)
    };
    run_cycle(&mut cs, opts.warmup_steps.div_ceil(period) * period)?;
    let row = time_batches(
        FMU,
        format!(
            "doStep, mixed cycle ({:.0}% open, {:.0}% slipping, {:.0}% locked)",
            pct(open),
            pct(slipping),
            pct(locked)
        ),
        opts.batches,
        true,
        || Ok((per_batch, run_cycle(&mut cs, per_batch)?)),
    )?;
    report.steps.push(row);
    let w_in = cs.get(v.input_speed)?;
    let w_out = cs.get(v.output_speed)?;
    if !(w_in.is_finite() && w_out.is_finite() && w_in.abs() < 1000.0 && w_out.abs() < 1000.0) {
        report.notes.push(format!(
            "Clutch mixed cycle ended at implausible speeds {w_in} / {w_out} rad/s"
        ));
    }
    drop(cs);

    // --- Steady open clutch (no capacity, constant slip) ------------------------------------
    let mut cs = v.start(import, "bench-open", (200.0, 0.0), 0.0, (0.0, 0.0))?;
    cs.timed_steps(opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        "doStep, open (0 A, 200 rad/s slip)",
        opts.batches,
        false,
        || Ok((per_batch, cs.timed_steps(per_batch)?)),
    )?;
    report.steps.push(row);
    drop(cs);

    // --- Slipping under friction (replayed from a saved state) ------------------------------
    // 400 rad/s of slip at 0.5 A: save as soon as the plates carry torque, measure how many
    // steps the slip lasts, then time that window again and again from the saved state.
    let mut cs = v.start(import, "bench-slip", (400.0, 0.0), 0.5, (0.0, 0.0))?;
    while cs.get(v.torque_capacity)? <= 0.0 {
        cs.step()?;
        if cs.time() > 2.0 {
            return Err("Clutch: torqueCapacity still 0 after 2 s at 0.5 A".into());
        }
    }
    let touch_time = cs.time();
    let saved = cs.save()?;
    let mut slip_steps = 0u64;
    while !cs.get_bool(v.locked)? {
        cs.step()?;
        slip_steps += 1;
        if slip_steps > 100_000 {
            return Err("Clutch: no lock-up within 100 s of slipping at 0.5 A".into());
        }
    }
    let window = slip_steps.saturating_sub(2).max(1);
    let replay = |cs: &mut Cs, n: u64| -> Result<(u64, Duration), BoxError> {
        let (mut done, mut spent) = (0, Duration::ZERO);
        while done < n {
            cs.restore(&saved)?; // untimed
            spent += cs.timed_steps(window)?;
            done += window;
        }
        Ok((done, spent))
    };
    replay(&mut cs, opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        format!("doStep, slipping with friction ({window}-step window)"),
        opts.batches,
        false,
        || replay(&mut cs, per_batch),
    )?;
    report.steps.push(row);
    report.notes.push(format!(
        "Clutch slipping case: torqueCapacity > 0 from t = {touch_time:.3} s, slip lasts \
         {slip_steps} steps of 1 ms at 0.5 A from 400 rad/s"
    ));
    drop(cs);

    // --- Steady locked clutch under torque --------------------------------------------------
    let mut cs = v.start(
        import,
        "bench-locked",
        (100.0, 100.0),
        1.0,
        (CYCLE_TORQUE, CYCLE_TORQUE),
    )?;
    while !cs.get_bool(v.locked)? {
        cs.step()?;
        if cs.time() > 2.0 {
            return Err("Clutch: not locked after 2 s at 1 A with equal speeds".into());
        }
    }
    cs.timed_steps(opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        "doStep, locked (1 A, 20 N·m through)",
        opts.batches,
        false,
        || Ok((per_batch, cs.timed_steps(per_batch)?)),
    )?;
    report.steps.push(row);
    if !cs.get_bool(v.locked)? {
        report
            .notes
            .push("Clutch locked case broke away during timing".to_owned());
    }
    drop(cs);

    // --- 20 s current ramp (wall time) ------------------------------------------------------
    let sim_time = 20.0;
    let n = (sim_time / H).round() as u64;
    let outputs = [
        v.input_speed,
        v.output_speed,
        v.transmitted_torque,
        v.torque_capacity,
    ];
    let mut row = ScenarioRow {
        fmu: FMU,
        scenario: "current ramp 0→1 A from 200/0 rad/s, set+step+get".to_owned(),
        sim_time,
        steps: n,
        runs: Vec::new(),
        setup: Vec::new(),
        note: String::new(),
    };
    for run in 0..opts.scenario_runs {
        let t_setup = Instant::now();
        let mut cs = v.start(import, "bench-ramp", (200.0, 0.0), 0.0, (0.0, 0.0))?;
        row.setup.push(t_setup.elapsed());
        let mut out = [0.0; 4];
        let mut locked: [fmi2Boolean; 1] = [0];
        let mut lock_time = None;
        let mut checksum = 0.0;
        let t_loop = Instant::now();
        for k in 0..n {
            let t = k as f64 * H;
            cs.inst.set_real(&[v.current], &[t / sim_time])?;
            cs.inst.do_step(t, H, true)?;
            cs.inst.get_real(&outputs, &mut out)?;
            cs.inst.get_boolean(&[v.locked], &mut locked)?;
            checksum += out[2];
            if locked[0] != 0 && lock_time.is_none() {
                lock_time = Some(t + H);
            }
        }
        row.runs.push(t_loop.elapsed());
        cs.k = n;
        if run == 0 {
            let energy = cs.get(v.dissipated_energy)?;
            let slip = cs.get(v.slip_speed)?;
            row.note = format!(
                "lock at t = {}, final speed {:.3} rad/s, slip {slip:.1e}, \
                 dissipated {energy:.1} J (Σ torque {checksum:.3e})",
                lock_time.map_or("never".to_owned(), |t| format!("{t:.3} s")),
                out[1],
            );
        }
    }
    report.scenarios.push(row);
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Gearbox
// ---------------------------------------------------------------------------------------------

/// Target cost of one Gearbox fmi2DoStep at a 1 ms communication step (five wet elements, the
/// gear-train solver and the pressure control).
const GEARBOX_TARGET_NS_PER_STEP: f64 = 2000.0;

/// The co-simulation loop of the Python tests (tests/python/test_gearbox_support.py): engine
/// 0.25 kg·m² at 150 N·m minus the gearbox's torque reduction request, vehicle 150 kg·m²
/// reflected to the gearbox output with a road load 0.02·ω·|ω|, explicit Euler at H.
const GB_JE: f64 = 0.25;
const GB_TE: f64 = 150.0;
const GB_JV: f64 = 150.0;
const GB_ROAD: f64 = 0.02;
/// Start speed of the engine and 1st-gear ratio (spec section 4 closed form, teeth 29/61 and
/// 28/32/67): the vehicle starts at the synchronous speed.
const GB_START_SPEED: f64 = 150.0;
const GB_RATIO_1: f64 = (1.0 + 29.0 / 61.0) * 67.0 / 28.0;
/// Demanded gears, one change every `GB_SHIFT_INTERVAL` steps from step `GB_SHIFT_INTERVAL / 2`.
const GB_SEQUENCE: [i32; 11] = [1, 2, 3, 4, 5, 6, 5, 4, 3, 2, 1];
const GB_SHIFT_INTERVAL: u64 = 2000;

struct GearboxVrs {
    input_speed: fmi2ValueReference,
    output_speed: fmi2ValueReference,
    gear_demand: fmi2ValueReference,
    /// inputTorque, outputTorque, torqueReductionRequest (read together every step).
    torques: [fmi2ValueReference; 3],
    gear: fmi2ValueReference,
    shift_count: fmi2ValueReference,
    shift_active: fmi2ValueReference,
    tie_up: fmi2ValueReference,
    energy_input: fmi2ValueReference,
    last_flare: fmi2ValueReference,
}

impl GearboxVrs {
    fn new(import: &Fmi2Import) -> Result<Self, BoxError> {
        Ok(Self {
            input_speed: vr(import, "inputSpeed")?,
            output_speed: vr(import, "outputSpeed")?,
            gear_demand: vr(import, "gearDemand")?,
            torques: [
                vr(import, "inputTorque")?,
                vr(import, "outputTorque")?,
                vr(import, "torqueReductionRequest")?,
            ],
            gear: vr(import, "gear")?,
            shift_count: vr(import, "shiftCount")?,
            shift_active: vr(import, "shiftActive")?,
            tie_up: vr(import, "tieUp")?,
            energy_input: vr(import, "energy.input")?,
            last_flare: vr(import, "lastShiftFlare")?,
        })
    }

    /// A gearbox in 1st gear (the default demand) with the port speeds consistent with it.
    fn start(&self, import: &Fmi2Import, name: &str) -> Result<(Cs, Drive), BoxError> {
        let drive = Drive {
            we: GB_START_SPEED,
            wv: GB_START_SPEED / GB_RATIO_1,
            reduction: 0.0,
        };
        let cs = Cs::start(
            import,
            name,
            &[],
            &[(self.input_speed, drive.we), (self.output_speed, drive.wv)],
        )?;
        Ok((cs, drive))
    }

    fn demand(&self, cs: &mut Cs, gear: i32) -> Result<(), BoxError> {
        cs.inst.set_integer(&[self.gear_demand], &[gear])?;
        Ok(())
    }

    fn get_int(&self, cs: &mut Cs, vr: fmi2ValueReference) -> Result<i32, BoxError> {
        let mut v = [0];
        cs.inst.get_integer(&[vr], &mut v)?;
        Ok(v[0])
    }
}

/// Engine and vehicle state of the loop.
#[derive(Clone, Copy)]
struct Drive {
    we: f64,
    wv: f64,
    /// torqueReductionRequest read at the last communication point.
    reduction: f64,
}

impl Drive {
    /// One communication step: set the port speeds, doStep (the only timed part), read the
    /// torques, integrate engine and vehicle. Returns the time spent in doStep.
    fn step(&mut self, cs: &mut Cs, v: &GearboxVrs) -> Result<Duration, BoxError> {
        cs.inst
            .set_real(&[v.input_speed, v.output_speed], &[self.we, self.wv])?;
        let t0 = Instant::now();
        cs.step()?;
        let spent = t0.elapsed();
        let mut out = [0.0; 3];
        cs.inst.get_real(&v.torques, &mut out)?;
        let engine = GB_TE - self.reduction;
        self.we += H * (engine + out[0]) / GB_JE;
        self.wv += H * (out[1] - GB_ROAD * self.wv * self.wv.abs()) / GB_JV;
        self.reduction = out[2];
        Ok(spent)
    }

    fn steps(&mut self, cs: &mut Cs, v: &GearboxVrs, n: u64) -> Result<Duration, BoxError> {
        let mut spent = Duration::ZERO;
        for _ in 0..n {
            spent += self.step(cs, v)?;
        }
        Ok(spent)
    }
}

fn bench_gearbox(import: &Fmi2Import, opts: &Options, report: &mut Report) -> Result<(), BoxError> {
    const FMU: &str = "Gearbox";
    let v = GearboxVrs::new(import)?;
    let per_batch = opts.steps_per_batch();

    // Cost of the two Instant::now() calls around each timed doStep (included in the rows).
    let timer_ns = {
        let n = 100_000u32;
        let t0 = Instant::now();
        let mut sink = Duration::ZERO;
        for _ in 0..n {
            let t = Instant::now();
            sink += t.elapsed();
        }
        std::hint::black_box(sink);
        t0.elapsed().as_nanos() as f64 / f64::from(n)
    };

    // --- 3rd gear held under load (closed loop; road load keeps the speeds bounded) ---------
    let (mut cs, mut drive) = v.start(import, "bench-held")?;
    v.demand(&mut cs, 3)?;
    drive.steps(&mut cs, &v, opts.warmup_steps.max(3000))?;
    if v.get_int(&mut cs, v.gear)? != 3 || cs.get_bool(v.shift_active)? {
        return Err("Gearbox: not settled in 3rd gear after the warm-up".into());
    }
    let row = time_batches(
        FMU,
        "doStep, 3rd gear held under load (engine/vehicle loop)",
        opts.batches,
        false,
        || Ok((per_batch, drive.steps(&mut cs, &v, per_batch)?)),
    )?;
    let held = (row.mean_ns(), row.median_ns());
    report.steps.push(row);
    if v.get_int(&mut cs, v.gear)? != 3 || cs.get_bool(v.tie_up)? {
        report
            .notes
            .push("Gearbox held case left 3rd gear or tied up during timing".to_owned());
    }
    report.notes.push(format!(
        "Gearbox held case ended at engine {:.1} rad/s, vehicle {:.2} rad/s (the road load bounds them)",
        drive.we, drive.wv
    ));
    drop(cs);

    // --- During shifts (every shift of the sequence, replayed from saved states) -----------
    // One untimed pass saves the state (FMU + engine/vehicle) at each demand change and counts
    // the steps until shiftActive falls; the timed batches replay those windows.
    let (mut cs, mut drive) = v.start(import, "bench-shifts")?;
    let mut windows: Vec<(Saved, Drive, u64)> = Vec::new();
    drive.steps(&mut cs, &v, GB_SHIFT_INTERVAL / 2)?;
    for &gear in &GB_SEQUENCE[1..] {
        v.demand(&mut cs, gear)?;
        let saved = cs.save()?;
        let at = drive;
        let mut n = 0u64;
        loop {
            drive.step(&mut cs, &v)?;
            n += 1;
            if !cs.get_bool(v.shift_active)? {
                break;
            }
            if n > GB_SHIFT_INTERVAL {
                return Err(format!("Gearbox: shift to {gear} still active after 2 s").into());
            }
        }
        windows.push((saved, at, n));
        drive.steps(&mut cs, &v, GB_SHIFT_INTERVAL - n)?;
    }
    let window_steps: u64 = windows.iter().map(|w| w.2).sum();
    let mut next = 0usize;
    let mut replay = |cs: &mut Cs, n: u64| -> Result<(u64, Duration), BoxError> {
        let (mut done, mut spent) = (0u64, Duration::ZERO);
        while done < n {
            let (saved, at, steps) = &windows[next % windows.len()];
            next += 1;
            cs.restore(saved)?; // untimed
            let mut d = *at;
            spent += d.steps(cs, &v, *steps)?;
            done += steps;
        }
        Ok((done, spent))
    };
    replay(&mut cs, opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        format!(
            "doStep, during shifts ({} shifts, {window_steps} steps replayed)",
            windows.len()
        ),
        opts.batches,
        false,
        || replay(&mut cs, per_batch),
    )?;
    let shifting = (row.mean_ns(), row.median_ns());
    report.steps.push(row);
    drop(cs);

    // --- The 1-2-3-4-5-6-5-4-3-2-1 sequence (wall time) -------------------------------------
    let n = GB_SHIFT_INTERVAL * (GB_SEQUENCE.len() as u64 - 1) + GB_SHIFT_INTERVAL / 2;
    let mut row = ScenarioRow {
        fmu: FMU,
        scenario: "shifts 1-2-3-4-5-6-5-4-3-2-1, engine/vehicle loop".to_owned(),
        sim_time: n as f64 * H,
        steps: n,
        runs: Vec::new(),
        setup: Vec::new(),
        note: String::new(),
    };
    for run in 0..opts.scenario_runs {
        let t_setup = Instant::now();
        let (mut cs, mut drive) = v.start(import, "bench-sequence")?;
        row.setup.push(t_setup.elapsed());
        let mut tie_up_steps = 0u64;
        let mut max_flare = 0.0f64;
        let t_loop = Instant::now();
        for k in 0..n {
            if k >= GB_SHIFT_INTERVAL / 2
                && (k - GB_SHIFT_INTERVAL / 2).is_multiple_of(GB_SHIFT_INTERVAL)
            {
                let i = ((k - GB_SHIFT_INTERVAL / 2) / GB_SHIFT_INTERVAL) as usize + 1;
                v.demand(&mut cs, GB_SEQUENCE[i])?;
            }
            drive.step(&mut cs, &v)?;
            if cs.get_bool(v.tie_up)? {
                tie_up_steps += 1;
            }
            max_flare = max_flare.max(cs.get(v.last_flare)?);
        }
        row.runs.push(t_loop.elapsed());
        if run == 0 {
            let shifts = v.get_int(&mut cs, v.shift_count)?;
            let gear = v.get_int(&mut cs, v.gear)?;
            let energy = cs.get(v.energy_input)?;
            row.note = format!(
                "{shifts} shifts completed (expected {}), final gear {gear}, tie-up in \
                 {tie_up_steps} steps, largest flare {max_flare:.1} rad/s, input work {:.1} kJ, \
                 final speeds {:.1} / {:.2} rad/s",
                GB_SEQUENCE.len() - 1,
                energy * 1e-3,
                drive.we,
                drive.wv
            );
            if shifts != GB_SEQUENCE.len() as i32 - 1 || gear != 1 || tie_up_steps > 0 {
                report.notes.push(format!(
                    "Gearbox shift sequence did not run as expected: {}",
                    row.note
                ));
            }
        }
    }
    report.scenarios.push(row);

    // --- Target ------------------------------------------------------------------------------
    let verdict = |(mean, median): (f64, f64)| {
        if mean <= GEARBOX_TARGET_NS_PER_STEP && median <= GEARBOX_TARGET_NS_PER_STEP {
            "MET"
        } else {
            "NOT MET"
        }
    };
    report.notes.push(format!(
        "Gearbox target ≤ {GEARBOX_TARGET_NS_PER_STEP:.0} ns per doStep: gear held under load mean \
         {:.1} ns, median {:.1} ns → {}; during shifts mean {:.1} ns, median {:.1} ns → {} \
         (each timed step includes ~{timer_ns:.0} ns of Instant::now() overhead)",
        held.0,
        held.1,
        verdict(held),
        shifting.0,
        shifting.1,
        verdict(shifting),
    ));
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// HybridVehicle
// ---------------------------------------------------------------------------------------------

/// Target cost of one HybridVehicle fmi2DoStep at a 1 ms communication step (the whole
/// drivetrain and vehicle: one internal step at the default maxInternalStep of 1 ms).
const HYBRID_TARGET_NS_PER_STEP: f64 = 3000.0;

/// Length of the repeating open-loop drive pattern [s].
const HYBRID_PERIOD: f64 = 60.0;

/// Simulated time of the HybridVehicle wall-time scenario [s].
const HYBRID_SCENARIO_TIME: f64 = 1800.0;

/// One phase of the repeating drive: inputs held from `start` (s into the period) to the next.
struct HybridPhase {
    start: f64,
    ice_on: bool,
    ice_torque: f64,
    mg_torque: f64,
    brake_torque: f64,
    k0_current: f64,
    gear: i32,
}

const fn phase(
    start: f64,
    ice_on: bool,
    ice_torque: f64,
    mg_torque: f64,
    brake_torque: f64,
    gear: i32,
) -> HybridPhase {
    HybridPhase {
        start,
        ice_on,
        ice_torque,
        mg_torque,
        brake_torque,
        k0_current: 1.0,
        gear,
    }
}

/// Open loop, K0 locked throughout (1 A): held on the brakes; electric launch (MG 150 N·m, the
/// engine dragged); iceOn: the dragged engine fires, full load 150 N·m + 40 N·m boost with
/// upshifts 1-2-3-4 at fixed times; cruise in 4th (MG charging 20 N·m); engine off, friction
/// brakes + regeneration with downshifts; standstill. About 82 km/h top speed; soc drifts by
/// about -0.35 % per period.
const HYBRID_PATTERN: &[HybridPhase] = &[
    phase(0.0, false, 0.0, 0.0, 1000.0, 1),
    phase(2.0, false, 0.0, 150.0, 0.0, 1),
    phase(3.0, true, 150.0, 40.0, 0.0, 1),
    phase(6.0, true, 150.0, 40.0, 0.0, 2),
    phase(10.0, true, 150.0, 40.0, 0.0, 3),
    phase(15.0, true, 150.0, 30.0, 0.0, 4),
    phase(20.0, true, 65.0, -20.0, 0.0, 4),
    phase(40.0, false, 0.0, -80.0, 2000.0, 4),
    phase(44.0, false, 0.0, -80.0, 2000.0, 3),
    phase(47.0, false, 0.0, -80.0, 2000.0, 2),
    phase(50.0, false, 0.0, -40.0, 2000.0, 1),
    phase(53.0, false, 0.0, 0.0, 1000.0, 1),
];

struct HybridVrs {
    ice_on: fmi2ValueReference,
    ice_torque: fmi2ValueReference,
    mg_torque: fmi2ValueReference,
    brake_torque: fmi2ValueReference,
    k0_current: fmi2ValueReference,
    gear_demand: fmi2ValueReference,
    vehicle_speed: fmi2ValueReference,
    distance: fmi2ValueReference,
    ice_speed: fmi2ValueReference,
    mg_speed_out: fmi2ValueReference,
    soc: fmi2ValueReference,
    fuel_mass: fmi2ValueReference,
    balance_error: fmi2ValueReference,
    energy_fuel: fmi2ValueReference,
    gear: fmi2ValueReference,
    ice_starts: fmi2ValueReference,
}

impl HybridVrs {
    fn new(import: &Fmi2Import) -> Result<Self, BoxError> {
        Ok(Self {
            ice_on: vr(import, "iceOn")?,
            ice_torque: vr(import, "iceTorqueRequest")?,
            mg_torque: vr(import, "mgTorqueRequest")?,
            brake_torque: vr(import, "brakeTorqueRequest")?,
            k0_current: vr(import, "k0SolenoidCurrent")?,
            gear_demand: vr(import, "gearDemand")?,
            vehicle_speed: vr(import, "vehicleSpeed")?,
            distance: vr(import, "distance")?,
            ice_speed: vr(import, "iceSpeed")?,
            mg_speed_out: vr(import, "mgSpeed")?,
            soc: vr(import, "soc")?,
            fuel_mass: vr(import, "fuelMass")?,
            balance_error: vr(import, "energy.balanceError")?,
            energy_fuel: vr(import, "energy.fuel")?,
            gear: vr(import, "gear")?,
            ice_starts: vr(import, "iceStarts")?,
        })
    }

    /// A default-parameter instance at rest with the inputs of the first phase.
    fn start(&self, import: &Fmi2Import, name: &str) -> Result<Cs, BoxError> {
        let mut cs = Cs::start(import, name, &[], &[])?;
        self.apply(&mut cs, &HYBRID_PATTERN[0])?;
        Ok(cs)
    }

    fn apply(&self, cs: &mut Cs, p: &HybridPhase) -> Result<(), BoxError> {
        cs.inst.set_real(
            &[
                self.ice_torque,
                self.mg_torque,
                self.brake_torque,
                self.k0_current,
            ],
            &[p.ice_torque, p.mg_torque, p.brake_torque, p.k0_current],
        )?;
        cs.inst.set_integer(&[self.gear_demand], &[p.gear])?;
        cs.inst
            .set_boolean(&[self.ice_on], &[fmi2Boolean::from(p.ice_on)])?;
        Ok(())
    }

    fn get_int(&self, cs: &mut Cs, vr: fmi2ValueReference) -> Result<i32, BoxError> {
        let mut v = [0];
        cs.inst.get_integer(&[vr], &mut v)?;
        Ok(v[0])
    }
}

/// Steps of one pattern period, and the first step of every phase.
fn hybrid_phase_steps() -> (u64, Vec<u64>) {
    let period = (HYBRID_PERIOD / H).round() as u64;
    let starts = HYBRID_PATTERN
        .iter()
        .map(|p| (p.start / H).round() as u64)
        .collect();
    (period, starts)
}

/// The phase at step position `pos` of the period, and the step where the next phase starts.
fn hybrid_phase_at(pos: u64, period: u64, starts: &[u64]) -> (usize, u64) {
    let idx = starts.iter().rposition(|&s| s <= pos).unwrap_or(0);
    let next = starts.get(idx + 1).copied().unwrap_or(period);
    (idx, next)
}

/// Runs the drive pattern for `n` steps from the instance's current step; the inputs of a phase
/// are set (outside the timed region) when it begins. Returns the time spent in doStep.
fn hybrid_run_pattern(
    v: &HybridVrs,
    period: u64,
    starts: &[u64],
    cs: &mut Cs,
    n: u64,
) -> Result<Duration, BoxError> {
    let mut spent = Duration::ZERO;
    let mut left = n;
    while left > 0 {
        let pos = cs.k % period;
        let (idx, next) = hybrid_phase_at(pos, period, starts);
        if pos == starts[idx] {
            v.apply(cs, &HYBRID_PATTERN[idx])?;
        }
        let chunk = (next - pos).min(left);
        spent += cs.timed_steps(chunk)?;
        left -= chunk;
    }
    Ok(spent)
}

fn bench_hybrid(import: &Fmi2Import, opts: &Options, report: &mut Report) -> Result<(), BoxError> {
    const FMU: &str = "HybridVehicle";
    let v = HybridVrs::new(import)?;
    let (period, starts) = hybrid_phase_steps();

    let run_pattern = |cs: &mut Cs, n: u64| hybrid_run_pattern(&v, period, &starts, cs, n);

    // --- The drive pattern (headline of this model) -----------------------------------------
    // At least one whole period is timed, so that every phase is in the mean.
    let total = opts.steps.max(period);
    let per_batch = total.div_ceil(opts.batches);
    let mut cs = v.start(import, "bench-hybrid-drive")?;
    run_pattern(&mut cs, opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        format!(
            "doStep, scripted drive ({:.0} s pattern: launch, 1-4 with K0 locked, cruise, brake)",
            HYBRID_PERIOD
        ),
        opts.batches,
        false,
        || Ok((per_batch, run_pattern(&mut cs, per_batch)?)),
    )?;
    let (mean, med) = (row.mean_ns(), row.median_ns());
    report.steps.push(row);
    let speed = cs.get(v.vehicle_speed)?;
    if !(speed.is_finite() && speed.abs() < 100.0) {
        report.notes.push(format!(
            "HybridVehicle drive pattern ended at an implausible vehicle speed {speed} m/s"
        ));
    }
    drop(cs);
    let met = mean <= HYBRID_TARGET_NS_PER_STEP && med <= HYBRID_TARGET_NS_PER_STEP;
    let verdict = format!(
        "Target ≤ {HYBRID_TARGET_NS_PER_STEP:.0} ns per doStep (HybridVehicle, scripted drive, h = 1 ms): \
         mean {mean:.1} ns, median {med:.1} ns → {}",
        if met { "MET" } else { "NOT MET" }
    );
    println!("  {FMU}: {verdict}");
    report.notes.push(verdict);

    // --- Steady cases (not judged) ----------------------------------------------------------
    // Standstill on the brakes (K0 locked, engine off): the friction elements stick.
    let mut cs = v.start(import, "bench-hybrid-rest")?;
    cs.timed_steps(opts.warmup_steps)?;
    let row = time_batches(
        FMU,
        "doStep, standstill on the brakes (K0 locked, ICE off)",
        opts.batches,
        false,
        || Ok((per_batch, cs.timed_steps(per_batch)?)),
    )?;
    report.steps.push(row);
    drop(cs);
    // Cruise in 4th: the pattern up to 25 s, then its cruise inputs held.
    let mut cs = v.start(import, "bench-hybrid-cruise")?;
    run_pattern(&mut cs, (25.0 / H).round() as u64)?;
    let row = time_batches(
        FMU,
        "doStep, cruise in 4th (K0 locked, ICE 65 N·m, MG -20 N·m)",
        opts.batches,
        false,
        || Ok((per_batch, cs.timed_steps(per_batch)?)),
    )?;
    report.steps.push(row);
    let gear = v.get_int(&mut cs, v.gear)?;
    if gear != 4 {
        report.notes.push(format!(
            "HybridVehicle cruise case ended in gear {gear}, not 4"
        ));
    }
    drop(cs);

    // --- 1800 s of the pattern (wall time) --------------------------------------------------
    let n = (HYBRID_SCENARIO_TIME / H).round() as u64;
    let outputs = [v.vehicle_speed, v.ice_speed, v.mg_speed_out, v.soc];
    let runs = opts.scenario_runs.min(3);
    let mut row = ScenarioRow {
        fmu: FMU,
        scenario: format!(
            "{}× {HYBRID_PERIOD:.0} s drive pattern, set+step+get",
            (HYBRID_SCENARIO_TIME / HYBRID_PERIOD).round()
        ),
        sim_time: HYBRID_SCENARIO_TIME,
        steps: n,
        runs: Vec::new(),
        setup: Vec::new(),
        note: String::new(),
    };
    for run in 0..runs {
        let t_setup = Instant::now();
        let mut cs = v.start(import, "bench-hybrid-1800s")?;
        row.setup.push(t_setup.elapsed());
        let soc0 = cs.get(v.soc)?;
        let mut out = [0.0; 4];
        let mut top_speed: f64 = 0.0;
        let t_loop = Instant::now();
        for k in 0..n {
            let pos = k % period;
            let (idx, _) = hybrid_phase_at(pos, period, &starts);
            if pos == starts[idx] {
                v.apply(&mut cs, &HYBRID_PATTERN[idx])?;
            }
            cs.inst.do_step(k as f64 * H, H, true)?;
            cs.inst.get_real(&outputs, &mut out)?;
            top_speed = top_speed.max(out[0]);
        }
        row.runs.push(t_loop.elapsed());
        cs.k = n;
        if run == 0 {
            let distance = cs.get(v.distance)?;
            let fuel = cs.get(v.fuel_mass)?;
            let balance = cs.get(v.balance_error)?;
            let fuel_energy = cs.get(v.energy_fuel)?;
            let starts_count = v.get_int(&mut cs, v.ice_starts)?;
            row.note = format!(
                "{:.1} km, top {:.1} km/h, {starts_count} engine starts, fuel {:.3} kg, soc {:.3} → {:.3}, \
                 balance error {balance:.1} J ({:.1e} of the fuel energy)",
                distance / 1000.0,
                top_speed * 3.6,
                fuel,
                soc0,
                out[3],
                balance.abs() / fuel_energy.max(1.0),
            );
        }
    }
    report.scenarios.push(row);
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Main
// ---------------------------------------------------------------------------------------------

fn fmu_dir() -> PathBuf {
    match std::env::var_os("POWERTRAIN_FMU_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("target")
            .join("fmu"),
    }
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".to_owned())
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_owned))
        .unwrap_or_else(|| "?".to_owned())
}

fn run_driver(
    name: &'static str,
    driver: Driver,
    path: &Path,
    opts: &Options,
    report: &mut Report,
) -> Result<(), BoxError> {
    let t0 = Instant::now();
    let import: Fmi2Import = fmi::import::from_path(path)
        .map_err(|e| format!("fmi crate cannot import {}: {e}", path.display()))?;
    report.imports.push((name, t0.elapsed()));
    let md = import.model_description();
    if let Some(step) = md.default_experiment.as_ref().and_then(|d| d.step_size) {
        if (step - H).abs() > 1e-15 {
            report.notes.push(format!(
                "{name}: DefaultExperiment stepSize is {step} s; this benchmark uses {H} s"
            ));
        }
    }
    driver(&import, opts, report)
}

fn print_report(report: &Report) {
    if !report.imports.is_empty() {
        println!("\nImport (unzip + parse modelDescription.xml):");
        for (name, d) in &report.imports {
            println!("  {name:<14} {}", fmt_duration(*d));
        }
    }

    if !report.steps.is_empty() {
        println!("\nCost of one fmi2DoStep at h = 1 ms (only doStep inside the timed region):\n");
        let case_w = report
            .steps
            .iter()
            .map(|r| r.case.chars().count())
            .max()
            .unwrap_or(4)
            .max(4);
        println!(
            "  {:<8} {:<case_w$} {:>9} {:>8} {:>8} {:>8} {:>8}  (ns/step; median/min/max over batches)",
            "FMU",
            "case",
            "steps",
            "mean",
            "median",
            "min",
            "max",
        );
        println!("  {}", "-".repeat(8 + case_w + 9 + 4 * 9 + 6));
        for r in &report.steps {
            println!(
                "  {:<8} {:<case_w$} {:>9} {:>8.1} {:>8.1} {:>8.1} {:>8.1}",
                r.fmu,
                r.case,
                r.steps,
                r.mean_ns(),
                r.median_ns(),
                r.min_ns(),
                r.max_ns()
            );
        }
    }

    if !report.scenarios.is_empty() {
        println!("\nWall time of complete simulations at h = 1 ms (inputs set and outputs read every step):\n");
        println!(
            "  {:<8} {:<48} {:>7} {:>7} {:>11} {:>11} {:>9} {:>10} {:>11}",
            "FMU",
            "scenario",
            "sim",
            "steps",
            "wall(med)",
            "wall(min)",
            "ns/step",
            "×realtime",
            "init(med)"
        );
        println!(
            "  {}",
            "-".repeat(8 + 48 + 7 + 7 + 11 + 11 + 9 + 10 + 11 + 8)
        );
        for r in &report.scenarios {
            let med = median_duration(&r.runs);
            let min = r.runs.iter().copied().min().unwrap_or_default();
            println!(
                "  {:<8} {:<48} {:>5.0} s {:>7} {:>11} {:>11} {:>9.1} {:>10.0} {:>11}",
                r.fmu,
                r.scenario,
                r.sim_time,
                r.steps,
                fmt_duration(med),
                fmt_duration(min),
                med.as_nanos() as f64 / r.steps as f64,
                r.sim_time / med.as_secs_f64(),
                fmt_duration(median_duration(&r.setup)),
            );
            if !r.note.is_empty() {
                println!("  {:<8} ({} runs; run 1: {})", "", r.runs.len(), r.note);
            }
        }
    }

    if !report.notes.is_empty() {
        println!("\nNotes:");
        for n in &report.notes {
            println!("  - {n}");
        }
    }

    println!();
    let headline: Vec<&StepRow> = report.steps.iter().filter(|r| r.headline).collect();
    if headline.is_empty() {
        println!("Target ≤ {TARGET_NS_PER_STEP:.0} ns per doStep: not evaluated (no FMU was benchmarked)");
    }
    for r in headline {
        let worst_phase = report
            .steps
            .iter()
            .filter(|s| s.fmu == r.fmu)
            .map(StepRow::median_ns)
            .fold(0.0, f64::max);
        let met = r.median_ns() <= TARGET_NS_PER_STEP && r.mean_ns() <= TARGET_NS_PER_STEP;
        println!(
            "Target ≤ {TARGET_NS_PER_STEP:.0} ns per doStep ({}, mixed cycle): mean {:.1} ns, median {:.1} ns \
             → {} (slowest case median {worst_phase:.1} ns{})",
            r.fmu,
            r.mean_ns(),
            r.median_ns(),
            if met { "MET" } else { "NOT MET" },
            if worst_phase <= TARGET_NS_PER_STEP { ", also within target" } else { ", above target" },
        );
    }
}

fn main() -> Result<(), BoxError> {
    let opts = Options::from_args()?;
    let dir = fmu_dir();
    println!(
        "bench_inprocess: FMUs from {} via the fmi 0.8 importer",
        dir.display()
    );
    println!(
        "  CPU: {} ({} threads, load average {}); example built {}; {} timed steps per case \
         in {} batches, {} warm-up steps",
        cpu_model(),
        std::thread::available_parallelism().map_or(0, usize::from),
        load_average(),
        if cfg!(debug_assertions) {
            "in DEBUG (use --release)"
        } else {
            "in release"
        },
        opts.steps,
        opts.batches,
        opts.warmup_steps
    );

    if let Some(base) = &opts.baseline {
        return baseline::run(&opts, &dir, base);
    }

    let mut report = Report::default();
    let mut failures = Vec::new();
    for &(name, driver) in DRIVERS {
        let path = dir.join(format!("{name}.fmu"));
        if !path.is_file() {
            println!(
                "  {name}: {} missing (build it with `cargo xtask dist`), skipped",
                path.display()
            );
            continue;
        }
        println!("  {name}: benchmarking {} ...", path.display());
        if let Err(e) = run_driver(name, driver, &path, &opts, &mut report) {
            println!("  {name}: FAILED: {e}");
            failures.push(format!("{name}: {e}"));
        }
    }
    if let Ok(entries) = std::fs::read_dir(&dir) {
        let mut unknown: Vec<String> = entries
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|f| f.ends_with(".fmu"))
            .filter(|f| !DRIVERS.iter().any(|(n, _)| *f == format!("{n}.fmu")))
            .collect();
        unknown.sort();
        for f in unknown {
            println!("  {f}: no driver in bench_inprocess yet, skipped");
        }
    }

    print_report(&report);
    if report.imports.is_empty() && failures.is_empty() {
        return Err(format!(
            "no FMU found in {}: run `cargo xtask dist` first",
            dir.display()
        )
        .into());
    }
    if !failures.is_empty() {
        return Err(failures.join("; ").into());
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// HybridController + HybridVehicle: the closed-loop drive cycle of examples/drive_cycle.rs
// ---------------------------------------------------------------------------------------------

#[path = "drive_cycle.rs"]
#[allow(dead_code)]
mod drive_cycle;

/// Target real-time factor of the closed-loop WLTC run.
const TARGET_CLOSED_LOOP_RTF: f64 = 1000.0;

/// The closed loop over WLTC class 3b exactly as `cargo xtask run` runs it
/// ([`drive_cycle::run_closed_loop`]: 10 ms communication step, controller then vehicle, band
/// analysis, 10 Hz recording), without writing files. Driven by the HybridController FMU; the
/// vehicle comes from HybridVehicle.fmu next to it.
fn bench_closed_loop(
    import: &Fmi2Import,
    opts: &Options,
    report: &mut Report,
) -> Result<(), BoxError> {
    const FMU: &str = "HybridController";
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let t_import = Instant::now();
    let vehicle = drive_cycle::import_fmu(&fmu_dir().join("HybridVehicle.fmu"))?;
    report.imports.push(("HybridVehicle", t_import.elapsed()));
    let wiring = drive_cycle::Wiring::new(vehicle.model_description(), import.model_description())?;
    let cycle = drive_cycle::Cycle::load(&root.join("data/cycles/wltc-class3b.csv"))?;
    let params = drive_cycle::ParameterFile::load(&root.join("data/vehicles/default-suv.json"))?;
    let step = drive_cycle::DEFAULT_STEP;
    let run_opts = drive_cycle::RunOptions {
        step,
        duration: cycle.end() - cycle.start(),
        record_interval: Some(drive_cycle::RECORD_INTERVAL),
        progress: false,
    };
    let mut row = ScenarioRow {
        fmu: FMU,
        scenario: format!("closed loop + HybridVehicle, WLTC, h = {} ms", step * 1e3),
        sim_time: run_opts.duration,
        steps: 0,
        runs: Vec::new(),
        setup: Vec::new(),
        note: String::new(),
    };
    for run in 0..opts.scenario_runs.min(3) {
        let out =
            drive_cycle::run_closed_loop(&vehicle, import, &wiring, &params, &cycle, &run_opts)?;
        row.steps = out.steps;
        row.runs.push(out.loop_wall);
        row.setup.push(out.setup_wall);
        if run == 0 {
            let end = |name: &str| out.vehicle_end.get(name).copied().unwrap_or(f64::NAN);
            let litres = end("fuelMass") / out.facts.fuel_density * 1000.0;
            row.note = format!(
                "{:.2} l/100 km, SOC {:.3} → {:.3}, {:.2} s outside the band, {} shifts, \
                 {:.0} engine starts",
                litres / (end("distance") / 1000.0) * 100.0,
                out.vehicle_start.get("soc").copied().unwrap_or(f64::NAN),
                end("soc"),
                out.stats.time_outside_band,
                out.stats.shifts,
                end("iceStarts"),
            );
        }
    }
    let rtf = row.sim_time / median_duration(&row.runs).as_secs_f64();
    report.notes.push(format!(
        "closed-loop WLTC (HybridController + HybridVehicle, examples/drive_cycle.rs loop): \
         median {rtf:.0}× real time → target ≥ {TARGET_CLOSED_LOOP_RTF:.0}× {}",
        if rtf >= TARGET_CLOSED_LOOP_RTF {
            "MET"
        } else {
            "NOT MET"
        }
    ));
    report.scenarios.push(row);
    Ok(())
}
