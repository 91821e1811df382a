//! The regulated cycles of the suite: trace file, phases, start temperature and the
//! charge-balance rule each regulation applies. The traces and their sources are listed in
//! data/cycles/README.md.

use super::regulation::ChargeRule;

/// One phase of a cycle, `[from, to]` in s of the trace.
#[derive(Clone, Copy, Debug)]
pub struct Phase {
    pub name: &'static str,
    pub from: f64,
    pub to: f64,
}

/// How the regulation starts the engine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// After a soak at this ambient temperature, K.
    Cold(f64),
    /// Warmed up (the HWFET follows a warm-up drive).
    Hot,
}

pub struct CycleDef {
    /// Short name: the output folder and the plot's phase shading.
    pub key: &'static str,
    pub title: &'static str,
    pub file: &'static str,
    pub regulation: &'static str,
    pub phases: &'static [Phase],
    pub start: Start,
    pub rule: ChargeRule,
    /// Key-off soaks `[from, to)`, s.
    pub key_off: &'static [(f64, f64)],
}

const fn phase(name: &'static str, from: f64, to: f64) -> Phase {
    Phase { name, from, to }
}

/// 23 °C: the WLTP type 1 test's soak and test-cell temperature (GTR 15 Annex 6).
pub const WLTP_SOAK_K: f64 = 296.15;
/// 25 °C: the middle of the 20–30 °C of the FTP-75 (40 CFR 86.130) and of the NEDC (UN R83).
pub const FTP_SOAK_K: f64 = 298.15;

pub const WLTC: CycleDef = CycleDef {
    key: "wltc",
    title: "WLTC class 3b",
    file: "data/cycles/wltc-class3b.csv",
    regulation: "UN GTR No. 15 (WLTP), Annex 1",
    phases: &[
        phase("low", 0.0, 589.0),
        phase("medium", 589.0, 1022.0),
        phase("high", 1022.0, 1477.0),
        phase("extra high", 1477.0, 1800.0),
    ],
    start: Start::Cold(WLTP_SOAK_K),
    rule: ChargeRule::Gtr15,
    key_off: &[],
};

pub const NEDC: CycleDef = CycleDef {
    key: "nedc",
    title: "NEDC",
    file: "data/cycles/nedc.csv",
    regulation: "UNECE R83 / R101",
    phases: &[phase("ECE-15 ×4", 0.0, 780.0), phase("EUDC", 780.0, 1179.0)],
    start: Start::Cold(FTP_SOAK_K),
    // R101's own correction is not implemented: the GTR 15 method stands in for it.
    rule: ChargeRule::Gtr15,
    key_off: &[],
};

/// FTP-75: the UDDS (bag 1 = its first 505 s, bag 2 = the rest), 10 minutes key-off, the
/// first 505 s again (bag 3, hot start).
pub const FTP75: CycleDef = CycleDef {
    key: "ftp75",
    title: "FTP-75",
    file: "data/cycles/ftp75.csv",
    regulation: "40 CFR 86.115 / App. I (UDDS), 40 CFR 86.144 weighting",
    phases: &[
        phase("bag 1 cold transient", 0.0, 505.0),
        phase("bag 2 stabilized", 505.0, 1369.0),
        phase("bag 3 hot transient", 1969.0, 2474.0),
    ],
    start: Start::Cold(FTP_SOAK_K),
    rule: ChargeRule::J1711,
    key_off: &[(1369.0, 1969.0)],
};

pub const HWFET: CycleDef = CycleDef {
    key: "hwfet",
    title: "HWFET",
    file: "data/cycles/hwfet.csv",
    regulation: "40 CFR 600 App. I (HFEDS)",
    phases: &[phase("highway", 0.0, 765.0)],
    start: Start::Hot,
    rule: ChargeRule::J1711,
    key_off: &[],
};

pub const ALL: [&CycleDef; 4] = [&WLTC, &NEDC, &FTP75, &HWFET];
