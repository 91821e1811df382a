//! The evaluation suite: the regulated cycles (WLTC class 3b per phase, NEDC, FTP-75 with its
//! cold start, soak and bag weighting, HWFET, the EPA city/highway combination) with the
//! regulations' charge-balance corrections, and the performance tests (0–100 km/h, 80–120 km/h
//! in kickdown, top speed, steepest start grade; each with and without MG boost).
//!
//! ```text
//! cargo xtask run --suite          # dist, this example (release), the plots
//! cargo run --release --example suite -- [--out DIR] [--params JSON] [--quick]
//! ```
//!
//! Writes `<out>/summary.md`, `<out>/summary.json`, and per cycle `<out>/<cycle>/run.csv` and
//! `summary.json` (the run at the nominal start SOC). The closed loop is the one of
//! examples/drive_cycle.rs (included as a module); the regulation arithmetic is in
//! [`regulation`], the cycles in [`cycles`], the performance tests in [`performance`].
//!
//! Charge balance: every cycle runs three times, at the nominal start SOC and 5 points below
//! and above, so that the correction coefficient (slope of fuel consumption over the battery's
//! energy change per km) comes from tests of both signs, as GTR 15 Annex 8 Appendix 2 asks.
//!
//! Cold start: where the regulation starts cold and the vehicle FMU declares the parameters
//! `engine.initialCoolantTemperature` and `ambient.temperature`, both are set to the soak
//! temperature; otherwise the run starts hot and the table says so.

#[path = "../drive_cycle.rs"]
#[allow(dead_code)]
mod drive_cycle;

mod cycles;
mod performance;
mod regulation;
mod report;

use std::path::{Path, PathBuf};
use std::time::Instant;

use drive_cycle::{
    BoxError, Cycle, ParameterFile, RunExtras, RunOptions, RunOutput, Wiring, RECORD_INTERVAL,
};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::Causality;
use fmi::traits::FmiImport;
use serde_json::{json, Value as Json};

use cycles::{CycleDef, Start};
use regulation::Correction;

/// Offset of the start SOC of the two extra runs that give the correction coefficient.
pub const SOC_OFFSET: f64 = 0.05;
/// Seconds simulated per cycle with `--quick` (the smoke run).
pub const QUICK_SECONDS: f64 = 200.0;
/// Thermal-model variables of HybridVehicle the suite uses when they are declared.
pub const INITIAL_COOLANT: &str = "engine.initialCoolantTemperature";
pub const AMBIENT: &str = "ambient.temperature";
pub const COOLANT_OUT: &str = "engine.coolantTemperature";

/// The two FMUs, their connections and the parameters: everything a run needs.
pub struct Rig<'a> {
    pub vehicle: &'a Fmi2Import,
    pub controller: &'a Fmi2Import,
    pub wiring: &'a Wiring,
    pub params: ParameterFile,
    pub step: f64,
    /// Whether the vehicle declares the thermal model's parameters.
    pub thermal: bool,
}

impl Rig<'_> {
    /// One closed-loop run with vehicle / controller parameter overrides.
    pub fn run(
        &self,
        cycle: &Cycle,
        duration: f64,
        record_interval: f64,
        extras: &RunExtras,
        vehicle: &[(&str, Json)],
        controller: &[(&str, Json)],
    ) -> Result<RunOutput, BoxError> {
        let mut params = self.params.clone();
        override_all(&mut params.vehicle, vehicle);
        override_all(&mut params.controller, controller);
        drive_cycle::run_closed_loop_with(
            self.vehicle,
            self.controller,
            self.wiring,
            &params,
            cycle,
            &RunOptions {
                step: self.step,
                duration,
                record_interval: Some(record_interval),
                progress: false,
            },
            extras,
        )
    }

    /// The parameter value in the parameter file, else the FMU's start value.
    pub fn vehicle_start(&self, name: &str) -> Option<f64> {
        if let Some((_, v)) = self.params.vehicle.iter().find(|(n, _)| n == name) {
            return v.as_f64();
        }
        let md = self.vehicle.model_description();
        let var = md.model_variable_by_name(name).ok()?;
        match &var.elem {
            fmi::fmi2::schema::ScalarVariableElement::Real(r) => r.start,
            _ => None,
        }
    }
}

fn override_all(list: &mut Vec<(String, Json)>, with: &[(&str, Json)]) {
    for (name, value) in with {
        match list.iter_mut().find(|(n, _)| n == name) {
            Some(entry) => entry.1 = value.clone(),
            None => list.push(((*name).to_owned(), value.clone())),
        }
    }
}

/// Column values of a recording at the row nearest `t`.
pub struct Columns<'a> {
    rec: &'a drive_cycle::Recording,
}

impl<'a> Columns<'a> {
    pub fn new(run: &'a RunOutput) -> Self {
        Columns {
            rec: &run.recording,
        }
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.rec.columns.iter().position(|c| c == name)
    }

    fn row_at(&self, t: f64) -> &[f64] {
        let rows = &self.rec.rows;
        let i = rows
            .partition_point(|r| r[0] < t - 1e-6)
            .min(rows.len() - 1);
        &rows[i]
    }

    pub fn at(&self, name: &str, t: f64) -> f64 {
        self.index(name).map_or(f64::NAN, |i| self.row_at(t)[i])
    }

    /// (time, value) of every row.
    pub fn series(&self, name: &str) -> Vec<(f64, f64)> {
        match self.index(name) {
            Some(i) => self.rec.rows.iter().map(|r| (r[0], r[i])).collect(),
            None => Vec::new(),
        }
    }
}

/// The figures of one stretch of one run.
#[derive(Clone, Debug)]
pub struct Stretch {
    pub distance_km: f64,
    pub fuel_l: f64,
    pub fuel_energy_wh: f64,
    /// Battery energy change, Wh: Δsoc · capacity · U_nom (open-circuit voltage at 50 % SOC).
    pub delta_e_wh: f64,
    pub coolant_start_k: f64,
}

impl Stretch {
    pub fn of(run: &RunOutput, from: f64, to: f64) -> Stretch {
        let c = Columns::new(run);
        let f = &run.facts;
        let d = |n: &str| c.at(n, to) - c.at(n, from);
        let fuel_kg = d("fuelMass");
        Stretch {
            distance_km: d("distance") / 1000.0,
            fuel_l: fuel_kg / (f.fuel_density / 1000.0),
            fuel_energy_wh: fuel_kg * f.fuel_heating_value / 3600.0,
            delta_e_wh: d("soc") * f.battery_capacity * f.ocv_at(0.5) / 3600.0,
            coolant_start_k: c.at(COOLANT_OUT, from),
        }
    }

    pub fn fc(&self) -> f64 {
        regulation::l_per_100km(self.fuel_l, self.distance_km)
    }

    pub fn ec_dc(&self) -> f64 {
        self.delta_e_wh / self.distance_km
    }
}

/// One row of the cycle table.
#[derive(Clone, Debug)]
pub struct PhaseResult {
    pub cycle: &'static str,
    pub phase: String,
    pub stretch: Stretch,
    pub correction: Correction,
    /// The fixed-efficiency alternative, l/100 km.
    pub fc_fixed_efficiency: f64,
}

/// Everything measured on one cycle.
pub struct CycleResult {
    pub def: &'static CycleDef,
    /// "cold 23 °C (thermal model)" / "hot: the FMU has no thermal model" / "hot (regulation)".
    pub start_note: String,
    pub phases: Vec<PhaseResult>,
    pub whole: PhaseResult,
    /// (start SOC, ΔE Wh, EC_DC Wh/km, FC l/100 km) of the runs the coefficient comes from.
    pub soc_runs: Vec<(f64, f64, f64, f64)>,
    /// K: l/100 km per Wh/km.
    pub k: f64,
    pub k_spans_both_signs: bool,
    /// Whole-cycle FC of a hot-start run (thermal model only), l/100 km.
    pub hot_fc: Option<f64>,
    /// Battery energy change over the key-off soaks, Wh (outside every phase; the runner
    /// switches the auxiliary load off where `battery.auxiliaryPower` is tunable).
    pub key_off_delta_e_wh: Option<f64>,
    pub duration: f64,
}

fn phase_result(
    def: &'static CycleDef,
    name: &str,
    s: Stretch,
    k: f64,
    whole: &Stretch,
    run: &RunOutput,
) -> PhaseResult {
    let correction = regulation::correct(
        def.rule,
        s.fc(),
        s.delta_e_wh,
        s.distance_km,
        k,
        (whole.delta_e_wh, whole.fuel_energy_wh),
    );
    let fixed = regulation::fixed_efficiency_litres(
        s.fuel_l,
        s.delta_e_wh * 3600.0,
        drive_cycle::FUEL_TO_BATTERY_EFFICIENCY,
        run.facts.fuel_heating_value,
        run.facts.fuel_density / 1000.0,
    );
    PhaseResult {
        cycle: def.key,
        phase: name.to_owned(),
        correction,
        fc_fixed_efficiency: regulation::l_per_100km(fixed, s.distance_km),
        stretch: s,
    }
}

/// Runs one cycle at the three start SOCs (and hot, with a thermal model), writes its folder.
fn run_cycle(
    rig: &Rig,
    def: &'static CycleDef,
    quick: bool,
    out: &Path,
    progress: &mut Progress,
) -> Result<CycleResult, BoxError> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let cycle = Cycle::load(&root.join(def.file))?;
    let full = cycle.end() - cycle.start();
    let duration = if quick { full.min(QUICK_SECONDS) } else { full };
    let extras = RunExtras {
        fixed_inputs: Vec::new(),
        key_off: def.key_off.to_vec(),
    };
    let (temps, start_note): (Vec<(&str, Json)>, String) = match (def.start, rig.thermal) {
        (Start::Cold(k), true) => (
            vec![(INITIAL_COOLANT, json!(k)), (AMBIENT, json!(k))],
            format!("cold {:.0} °C", k - 273.15),
        ),
        (Start::Cold(k), false) => (
            Vec::new(),
            format!(
                "HOT, not the regulation's cold {:.0} °C start: the vehicle FMU has no thermal model ({INITIAL_COOLANT} not declared)",
                k - 273.15
            ),
        ),
        (Start::Hot, true) => (
            vec![(AMBIENT, json!(cycles::FTP_SOAK_K))],
            "hot (as the regulation runs it)".to_owned(),
        ),
        (Start::Hot, false) => (Vec::new(), "hot (as the regulation runs it)".to_owned()),
    };
    let soc0 = rig.vehicle_start("battery.socStart").unwrap_or(0.6);
    let mut runs = Vec::new();
    for soc in [soc0, soc0 - SOC_OFFSET, soc0 + SOC_OFFSET] {
        let mut vehicle = temps.clone();
        vehicle.push(("battery.socStart", json!(soc)));
        let t = Instant::now();
        let run = rig.run(&cycle, duration, RECORD_INTERVAL, &extras, &vehicle, &[])?;
        let whole = Stretch::of(&run, 0.0, duration);
        progress.done(&format!(
            "{} start SOC {:.2}: {:.0} s in {:.2} s, {:.2} l/100 km, ΔE {:+.1} Wh",
            def.title,
            soc,
            duration,
            t.elapsed().as_secs_f64(),
            whole.fc(),
            whole.delta_e_wh
        ));
        runs.push(run);
    }
    let nominal = &runs[0];
    let stretches: Vec<Stretch> = runs.iter().map(|r| Stretch::of(r, 0.0, duration)).collect();
    let points: Vec<(f64, f64)> = stretches.iter().map(|s| (s.ec_dc(), s.fc())).collect();
    let k = regulation::regression_slope(&points).unwrap_or(f64::NAN);
    let spans =
        regulation::spans_both_signs(&stretches.iter().map(|s| s.delta_e_wh).collect::<Vec<_>>());
    let soc_runs = [soc0, soc0 - SOC_OFFSET, soc0 + SOC_OFFSET]
        .iter()
        .zip(&stretches)
        .map(|(&soc, s)| (soc, s.delta_e_wh, s.ec_dc(), s.fc()))
        .collect();

    let whole_s = stretches[0].clone();
    let phases = def
        .phases
        .iter()
        .filter(|p| p.to <= duration + 1e-9)
        .map(|p| {
            phase_result(
                def,
                p.name,
                Stretch::of(nominal, p.from, p.to),
                k,
                &whole_s,
                nominal,
            )
        })
        .collect();
    let whole = phase_result(def, "whole cycle", whole_s.clone(), k, &whole_s, nominal);

    let hot_fc = if let (true, Start::Cold(ambient)) = (rig.thermal, def.start) {
        // Same ambient, the engine starting warm (the FMU's default).
        let vehicle = vec![(AMBIENT, json!(ambient)), ("battery.socStart", json!(soc0))];
        let run = rig.run(&cycle, duration, RECORD_INTERVAL, &extras, &vehicle, &[])?;
        let s = Stretch::of(&run, 0.0, duration);
        progress.done(&format!("{} hot start: {:.2} l/100 km", def.title, s.fc()));
        Some(s.fc())
    } else {
        None
    };

    let dir = out.join(def.key);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    drive_cycle::write_csv(&dir.join("run.csv"), &nominal.recording)?;
    let inputs = json!({ "cycle": def.file, "suite": true, "start": start_note });
    let summary = drive_cycle::summarize(
        nominal,
        &cycle,
        &inputs,
        nominal.setup_wall + nominal.loop_wall,
    );
    std::fs::write(
        dir.join("summary.json"),
        serde_json::to_string_pretty(&summary.json)? + "\n",
    )?;

    let soaks: Vec<f64> = def
        .key_off
        .iter()
        .filter(|(_, b)| *b <= duration + 1e-9)
        .map(|&(a, b)| Stretch::of(nominal, a, b).delta_e_wh)
        .collect();
    let key_off_delta_e_wh = (!soaks.is_empty()).then(|| soaks.iter().sum());

    Ok(CycleResult {
        key_off_delta_e_wh,
        def,
        start_note,
        phases,
        whole,
        soc_runs,
        k,
        k_spans_both_signs: spans,
        hot_fc,
        duration,
    })
}

/// Progress lines: `[n/N] what (elapsed)`.
pub struct Progress {
    pub done: usize,
    pub total: usize,
    pub started: Instant,
}

impl Progress {
    pub fn done(&mut self, what: &str) {
        self.done += 1;
        println!(
            "  [{:>2}/{}] {what}  ({:.1} s)",
            self.done,
            self.total,
            self.started.elapsed().as_secs_f64()
        );
    }
}

struct Args {
    out: PathBuf,
    params: PathBuf,
    vehicle: PathBuf,
    controller: PathBuf,
    quick: bool,
}

const USAGE: &str =
    "usage: suite [--out DIR] [--params JSON] [--vehicle FMU] [--controller FMU] [--quick]";

fn parse_args() -> Result<Args, BoxError> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut a = Args {
        out: root.join("out/suite"),
        params: root.join("data/vehicles/default-suv.json"),
        vehicle: drive_cycle::fmu_dir().join("HybridVehicle.fmu"),
        controller: drive_cycle::fmu_dir().join("HybridController.fmu"),
        quick: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = || {
            it.next()
                .ok_or_else(|| format!("{arg} needs a value\n{USAGE}"))
        };
        match arg.as_str() {
            "--out" => a.out = value()?.into(),
            "--params" => a.params = value()?.into(),
            "--vehicle" => a.vehicle = value()?.into(),
            "--controller" => a.controller = value()?.into(),
            "--quick" => a.quick = true,
            "-h" | "--help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?}\n{USAGE}").into()),
        }
    }
    Ok(a)
}

fn run_main() -> Result<(), BoxError> {
    let args = parse_args()?;
    let started = Instant::now();
    let vehicle = drive_cycle::import_fmu(&args.vehicle)?;
    let controller = drive_cycle::import_fmu(&args.controller)?;
    let vmd = vehicle.model_description();
    let cmd = controller.model_description();
    let wiring = Wiring::new(vmd, cmd)?;
    let is_parameter = |name: &str| {
        vmd.model_variable_by_name(name)
            .is_ok_and(|v| v.causality == Causality::Parameter)
    };
    let thermal = is_parameter(INITIAL_COOLANT) && is_parameter(AMBIENT);
    let has_boost = cmd
        .model_variable_by_name(performance::BOOST)
        .is_ok_and(|v| v.causality == Causality::Parameter);
    let rig = Rig {
        vehicle: &vehicle,
        controller: &controller,
        wiring: &wiring,
        params: ParameterFile::load(&args.params)?,
        step: cmd
            .default_experiment
            .as_ref()
            .and_then(|d| d.step_size)
            .unwrap_or(drive_cycle::DEFAULT_STEP),
        thermal,
    };
    println!(
        "suite: {} + {}, parameters {}, step {} s{}",
        args.controller.display(),
        args.vehicle.display(),
        args.params.display(),
        rig.step,
        if args.quick {
            ", quick (smoke run)"
        } else {
            ""
        }
    );
    println!(
        "  thermal model: {}",
        if thermal {
            format!("{INITIAL_COOLANT} and {AMBIENT} declared: cold starts at the regulation's soak temperature")
        } else {
            format!("{INITIAL_COOLANT} not declared: every cycle starts hot (said in the table)")
        }
    );
    let cold_cycles = cycles::ALL
        .iter()
        .filter(|c| matches!(c.start, Start::Cold(_)))
        .count();
    let perf_runs = performance::run_count(args.quick, has_boost);
    let mut progress = Progress {
        done: 0,
        total: cycles::ALL.len() * 3 + if thermal { cold_cycles } else { 0 } + perf_runs,
        started,
    };
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;

    let mut results = Vec::new();
    for def in cycles::ALL {
        results.push(run_cycle(&rig, def, args.quick, &args.out, &mut progress)?);
    }
    let perf = performance::run_all(&rig, args.quick, has_boost, &args.out, &mut progress)?;

    let report = report::Report {
        cycles: &results,
        performance: &perf,
        thermal,
        quick: args.quick,
        wall_s: started.elapsed().as_secs_f64(),
        vehicle_fmu: args.vehicle.display().to_string(),
        controller_fmu: args.controller.display().to_string(),
        params: args.params.display().to_string(),
    };
    let md = report.markdown();
    std::fs::write(args.out.join("summary.md"), &md)?;
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&report.json())? + "\n",
    )?;
    println!("\n{md}");
    println!(
        "wrote {}/summary.md, summary.json and one folder per cycle ({:.1} s)",
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run_main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("suite: error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// EPA city (FTP-75 weighted), highway and combined, l/100 km, from the cycle results.
pub fn epa_figures(results: &[CycleResult]) -> Option<(f64, f64, f64)> {
    let ftp = results.iter().find(|r| r.def.key == "ftp75")?;
    let hw = results.iter().find(|r| r.def.key == "hwfet")?;
    if ftp.phases.len() < 3 {
        return None;
    }
    let bag = |i: usize| {
        let p = &ftp.phases[i];
        (
            p.correction.fc * p.stretch.distance_km / 100.0,
            p.stretch.distance_km,
        )
    };
    let city = regulation::ftp75_weighted(bag(0), bag(1), bag(2));
    let highway = hw.whole.correction.fc;
    Some((city, highway, regulation::epa_combined(city, highway)))
}
