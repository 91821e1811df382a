//! The suite's summary table, as Markdown (summary.md) and JSON (summary.json).

use std::fmt::Write as _;

use serde_json::{json, Value as Json};

use super::drive_cycle::{CO2_KG_PER_L, FUEL_TO_BATTERY_EFFICIENCY};
use super::performance::{Performance, GRADE_MAX_RAD};
use super::regulation::{self, ChargeRule};
use super::{epa_figures, CycleResult, PhaseResult};

pub struct Report<'a> {
    pub cycles: &'a [CycleResult],
    pub performance: &'a [Performance],
    pub thermal: bool,
    pub quick: bool,
    pub wall_s: f64,
    pub vehicle_fmu: String,
    pub controller_fmu: String,
    pub params: String,
}

fn co2(l_100km: f64) -> f64 {
    l_100km * CO2_KG_PER_L * 10.0
}

fn num(x: f64) -> Json {
    if x.is_finite() {
        json!(x)
    } else {
        Json::Null
    }
}

fn opt(x: Option<f64>, decimals: usize) -> String {
    x.map_or("not reached".to_owned(), |v| format!("{v:.decimals$}"))
}

fn rule_name(r: ChargeRule) -> &'static str {
    match r {
        ChargeRule::Gtr15 => "GTR 15 Annex 8 App. 2",
        ChargeRule::J1711 => "SAE J1711 NEC",
    }
}

fn phase_json(p: &PhaseResult) -> Json {
    let s = &p.stretch;
    json!({
        "phase": p.phase,
        "distance_km": num(s.distance_km),
        "fuel_l": num(s.fuel_l),
        "fuel_energy_Wh": num(s.fuel_energy_wh),
        "battery_delta_E_Wh": num(s.delta_e_wh),
        "ec_dc_Wh_per_km": num(s.ec_dc()),
        "measured_l_per_100km": num(s.fc()),
        "criterion": num(p.correction.criterion),
        "tolerance": p.correction.tolerance,
        "corrected": p.correction.applied,
        "decision": p.correction.reason,
        "l_per_100km": num(p.correction.fc),
        "co2_g_per_km": num(co2(p.correction.fc)),
        "l_per_100km_at_zero_balance": num(p.correction.fc_at_zero_balance),
        "l_per_100km_fixed_efficiency_alternative": num(p.fc_fixed_efficiency),
        "coolant_temperature_at_start_K": num(s.coolant_start_k),
    })
}

impl Report<'_> {
    pub fn json(&self) -> Json {
        let cycles: Vec<Json> = self
            .cycles
            .iter()
            .map(|c| {
                json!({
                    "cycle": c.def.key,
                    "title": c.def.title,
                    "regulation": c.def.regulation,
                    "trace": c.def.file,
                    "simulated_s": c.duration,
                    "start": c.start_note,
                    "charge_balance_rule": rule_name(c.def.rule),
                    "correction_coefficient_l_per_100km_per_Wh_per_km": num(c.k),
                    "coefficient_runs_span_both_signs": c.k_spans_both_signs,
                    "coefficient_runs": c.soc_runs.iter().map(|r| json!({
                        "soc_start": r.0, "delta_E_Wh": num(r.1), "ec_dc_Wh_per_km": num(r.2),
                        "l_per_100km": num(r.3)})).collect::<Vec<_>>(),
                    "whole": phase_json(&c.whole),
                    "phases": c.phases.iter().map(phase_json).collect::<Vec<_>>(),
                    "hot_start_l_per_100km": c.hot_fc.map_or(Json::Null, num),
                    "key_off_battery_delta_E_Wh": c.key_off_delta_e_wh.map_or(Json::Null, num),
                    "cold_start_penalty_percent": c.hot_fc.map_or(Json::Null, |h| num(100.0 * (c.whole.stretch.fc() / h - 1.0))),
                    "cold_start_penalty_definition": "measured l/100 km of the cold-start run over the hot-start run (same ambient, same start SOC, no charge correction), minus 1",
                })
            })
            .collect();
        let epa = epa_figures(self.cycles);
        let perf: Vec<Json> = self
            .performance
            .iter()
            .map(|p| {
                json!({
                    "boost": p.boost,
                    "t_0_100_kmh_s": p.t_0_100.map_or(Json::Null, num),
                    "t_80_120_kmh_kickdown_s": p.t_80_120.map_or(Json::Null, num),
                    "kickdown_speed_kmh": num(p.kickdown_speed_kmh),
                    "kickdown_gear_before": p.kickdown_gears.0,
                    "kickdown_lowest_gear_after": p.kickdown_gears.1,
                    "top_speed_kmh": num(p.top_speed_kmh),
                    "top_speed_held_last_10s_kmh": num(p.top_speed_held_kmh),
                    "start_grade_rad": num(p.grade_rad),
                    "start_grade_percent": num(p.grade_rad.tan() * 100.0),
                    "start_grade_at_input_limit": p.grade_at_limit,
                })
            })
            .collect();
        json!({
            "quick": self.quick,
            "thermal_model": self.thermal,
            "vehicle_fmu": self.vehicle_fmu,
            "controller_fmu": self.controller_fmu,
            "params": self.params,
            "wall_time_s": self.wall_s,
            "co2_kg_per_l": CO2_KG_PER_L,
            "fixed_efficiency_alternative": FUEL_TO_BATTERY_EFFICIENCY,
            "cycles": cycles,
            "epa": epa.map_or(Json::Null, |(city, hw, comb)| json!({
                "city_ftp75_weighted_l_per_100km": num(city),
                "highway_hwfet_l_per_100km": num(hw),
                "combined_55_45_l_per_100km": num(comb),
                "combined_co2_g_per_km": num(co2(comb)),
                "weights": {"ftp_cold": regulation::FTP_COLD_WEIGHT, "ftp_hot": regulation::FTP_HOT_WEIGHT,
                            "city": regulation::EPA_CITY_SHARE, "highway": regulation::EPA_HIGHWAY_SHARE},
            })),
            "performance": perf,
        })
    }

    pub fn markdown(&self) -> String {
        let mut m = String::new();
        let _ = writeln!(
            m,
            "# Evaluation suite{}\n",
            if self.quick {
                " (quick smoke run: cycles cut short)"
            } else {
                ""
            }
        );
        let _ = writeln!(
            m,
            "Vehicle `{}`, controller `{}`, parameters `{}`; {:.0} s wall time. Thermal model: {}.\n",
            self.vehicle_fmu,
            self.controller_fmu,
            self.params,
            self.wall_s,
            if self.thermal { "yes (cold starts at the regulation's soak temperature)" } else { "NO — the vehicle FMU declares no engine.initialCoolantTemperature, so every cycle below starts with a warm engine, whatever its regulation says" }
        );
        let _ = writeln!(m, "## Cycles\n");
        let _ = writeln!(
            m,
            "| cycle | phase | start | km | measured l/100 km | ΔE battery Wh | criterion (whole test) | rule | l/100 km | g CO2/km | fixed-η alt. l/100 km |"
        );
        let _ = writeln!(m, "|---|---|---|---|---|---|---|---|---|---|---|");
        for c in self.cycles {
            for p in std::iter::once(&c.whole).chain(&c.phases) {
                let s = &p.stretch;
                let _ = writeln!(
                    m,
                    "| {} | {} | {} | {:.3} | {:.2} | {:+.1} | {:.2} % (tol. {:.1} %) | {}: {} | **{:.2}** | {:.0} | {:.2} |",
                    c.def.title,
                    p.phase,
                    if p.phase == "whole cycle" { c.start_note.as_str() } else { "" },
                    s.distance_km,
                    s.fc(),
                    s.delta_e_wh,
                    p.correction.criterion * 100.0,
                    p.correction.tolerance * 100.0,
                    rule_name(c.def.rule),
                    if p.correction.applied { "corrected" } else { "measured" },
                    p.correction.fc,
                    co2(p.correction.fc),
                    p.fc_fixed_efficiency
                );
            }
        }
        for c in self.cycles {
            if let Some(e) = c.key_off_delta_e_wh {
                let _ = writeln!(
                    m,
                    "\n{}: the battery changed by {e:+.1} Wh during the key-off soak (outside every phase). The runner switches the auxiliary load off for the soak where the vehicle FMU declares `battery.auxiliaryPower` tunable; a vehicle that does not keeps drawing it, and the next phase starts with that much less charge.",
                    c.def.title
                );
            }
        }
        if let Some((city, hw, comb)) = epa_figures(self.cycles) {
            let _ = writeln!(m, "\n## EPA\n");
            let _ = writeln!(m, "| figure | l/100 km | mpg (US) | g CO2/km |");
            let _ = writeln!(m, "|---|---|---|---|");
            for (name, v) in [
                (
                    "city: FTP-75, 0.43 × (bag 1 + bag 2) + 0.57 × (bag 3 + bag 2)",
                    city,
                ),
                ("highway: HWFET", hw),
                ("combined: 0.55 city + 0.45 highway", comb),
            ] {
                let _ = writeln!(
                    m,
                    "| {name} | {v:.2} | {:.1} | {:.0} |",
                    235.214_583 / v,
                    co2(v)
                );
            }
        }
        let _ = writeln!(m, "\n## Charge-balance coefficients\n");
        let _ = writeln!(m, "| cycle | K (l/100 km per Wh/km) | runs (start SOC: ΔE Wh, l/100 km) | both signs of ΔE | cold-start penalty |");
        let _ = writeln!(m, "|---|---|---|---|---|");
        for c in self.cycles {
            let runs: Vec<String> = c
                .soc_runs
                .iter()
                .map(|r| format!("{:.2}: {:+.0}, {:.2}", r.0, r.1, r.3))
                .collect();
            let penalty = c.hot_fc.map_or_else(
                || {
                    if self.thermal {
                        "hot start".to_owned()
                    } else {
                        "not measured (no thermal model)".to_owned()
                    }
                },
                |h| {
                    format!(
                        "{:+.1} % (hot {:.2} l/100 km)",
                        100.0 * (c.whole.stretch.fc() / h - 1.0),
                        h
                    )
                },
            );
            let _ = writeln!(
                m,
                "| {} | {:.4} | {} | {} | {} |",
                c.def.title,
                c.k,
                runs.join("; "),
                if c.k_spans_both_signs { "yes" } else { "no" },
                penalty
            );
        }
        let _ = writeln!(
            m,
            "\n## Performance (warm engine, level road, nominal SOC)\n"
        );
        let _ = writeln!(m, "| MG boost | 0–100 km/h s | 80–120 km/h kickdown s (gears) | top speed km/h (held last 10 s) | steepest start grade |");
        let _ = writeln!(m, "|---|---|---|---|---|");
        for p in self.performance {
            let _ = writeln!(
                m,
                "| {} | {} | {} (from {:.1} km/h, gear {} → {}) | {:.1} ({:.1}) | {}{:.1} % ({:.1}°) |",
                if p.boost { "on" } else { "off" },
                opt(p.t_0_100, 2),
                opt(p.t_80_120, 2),
                p.kickdown_speed_kmh,
                p.kickdown_gears.0,
                p.kickdown_gears.1,
                p.top_speed_kmh,
                p.top_speed_held_kmh,
                if p.grade_at_limit { "≥ " } else { "" },
                p.grade_rad.tan() * 100.0,
                p.grade_rad.to_degrees()
            );
        }
        if self.performance.len() == 1 {
            let _ = writeln!(
                m,
                "\nThe controller has no `hcu.boost` parameter: the tests ran with boost only."
            );
        }
        if self.performance.iter().any(|p| p.grade_at_limit) {
            let _ = writeln!(m, "\n≥: the vehicle started even on {GRADE_MAX_RAD} rad, the largest grade its roadGrade input accepts.");
        }
        let _ = writeln!(m, "\nDefinitions: see the README section \"Evaluation suite\". l/100 km is the regulation's figure (measured, or corrected where its rule corrects); CO2 at {CO2_KG_PER_L} kg/l; the fixed-η alternative converts ΔE at η = {FUEL_TO_BATTERY_EFFICIENCY} and is not a regulation's method.");
        m
    }
}
