//! The arithmetic of the regulations the suite applies: the charge-balance corrections
//! (UN GTR No. 15 for WLTP, SAE J1711 for the EPA cycles), the FTP-75 bag weighting
//! (40 CFR 86.144 as 40 CFR 600.113 applies it to fuel) and the EPA city/highway combination.
//! Plain functions on numbers, no FMU: `tests/suite_regulation.rs` checks them against values
//! computed by hand from the formulas.
//!
//! Units: fuel volume in litres, fuel consumption FC in l/100 km, distance in km, the REESS
//! (battery) energy change ΔE in Wh (positive: the battery gained energy), EC_DC = ΔE / d in
//! Wh/km.

/// Which regulation decides whether and how the fuel is corrected for the battery's charge
/// change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChargeRule {
    /// UN GTR No. 15 (WLTP), Annex 8, Appendix 2, for a not off-vehicle chargeable hybrid
    /// (charge-sustaining test): correction criterion c = |ΔE_REESS| / E_fuel; the fuel is
    /// corrected, FC = FC_nb − K_fuel · EC_DC, when the battery was discharged (ΔE < 0) and
    /// c exceeds the tolerance of the cycle ([`GTR15_TOLERANCE_4_PHASES`] for the complete
    /// class 3 cycle); otherwise the measured (uncorrected) value stands. K_fuel is the slope
    /// of FC over EC_DC from a set of charge-sustaining tests with at least one ΔE ≤ 0 and one
    /// ΔE > 0 (Appendix 2, paragraph 2).
    Gtr15,
    /// SAE J1711 (JUN2010), charge-sustaining HEV test: the net energy change NEC of the
    /// battery must stay within [`J1711_NEC_TOLERANCE`] (1 %) of the fuel energy for the test to
    /// count as charge balanced, and then the measured value stands; outside it the result is
    /// corrected to NEC = 0 with the linear regression of fuel consumption over NEC from tests
    /// of differing NEC (the regression correction J1711 permits). The S-factor method of
    /// J1711 (FEB2023) is not implemented.
    J1711,
}

/// GTR 15 Annex 8 Appendix 2, tolerance of the correction criterion for the complete
/// four-phase WLTC (low + medium + high + extra high).
pub const GTR15_TOLERANCE_4_PHASES: f64 = 0.005;
/// SAE J1711 (2010): |NEC| up to 1 % of the fuel energy counts as charge balanced.
pub const J1711_NEC_TOLERANCE: f64 = 0.01;

/// FTP-75 weighting (40 CFR 86.144): 0.43 for the cold-start test (bags 1 + 2), 0.57 for the
/// hot-start test (bags 3 + 2).
pub const FTP_COLD_WEIGHT: f64 = 0.43;
pub const FTP_HOT_WEIGHT: f64 = 0.57;
/// EPA combined fuel economy: 55 % city (FTP-75), 45 % highway (HWFET), harmonically on
/// miles per gallon, i.e. arithmetically on fuel per distance (40 CFR 600.208 / 600.210).
pub const EPA_CITY_SHARE: f64 = 0.55;
pub const EPA_HIGHWAY_SHARE: f64 = 0.45;

/// Fuel per distance, l/100 km.
pub fn l_per_100km(litres: f64, km: f64) -> f64 {
    if km > 0.0 {
        100.0 * litres / km
    } else {
        f64::NAN
    }
}

/// The FTP-75 weighted result (40 CFR 86.144-94 (a), applied to fuel by 40 CFR 600.113):
/// Y_w = 0.43·(Y_ct + Y_s)/(D_ct + D_s) + 0.57·(Y_ht + Y_s)/(D_ht + D_s), with Y the fuel (l)
/// and D the distance (km) of bag 1 (cold transient, ct), bag 2 (stabilized, s) and bag 3
/// (hot transient, ht). Returned in l/100 km.
pub fn ftp75_weighted(bag1: (f64, f64), bag2: (f64, f64), bag3: (f64, f64)) -> f64 {
    let (y_ct, d_ct) = bag1;
    let (y_s, d_s) = bag2;
    let (y_ht, d_ht) = bag3;
    100.0
        * (FTP_COLD_WEIGHT * (y_ct + y_s) / (d_ct + d_s)
            + FTP_HOT_WEIGHT * (y_ht + y_s) / (d_ht + d_s))
}

/// EPA combined fuel consumption (l/100 km) from city and highway (l/100 km):
/// 0.55·city + 0.45·highway, which is 1 / (0.55/mpg_city + 0.45/mpg_highway) in mpg.
pub fn epa_combined(city: f64, highway: f64) -> f64 {
    EPA_CITY_SHARE * city + EPA_HIGHWAY_SHARE * highway
}

/// Least-squares straight line y = a + k·x through the points; `None` with fewer than two
/// distinct x.
pub fn regression_slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 1e-12 * (1.0 + mx * mx)).then(|| sxy / sxx)
}

/// Whether the runs the slope comes from span both signs of ΔE, as GTR 15 Annex 8 Appendix 2
/// paragraph 2.2 asks (at least one test with ΔE ≤ 0 and one with ΔE > 0).
pub fn spans_both_signs(delta_e_wh: &[f64]) -> bool {
    delta_e_wh.iter().any(|&e| e <= 0.0) && delta_e_wh.iter().any(|&e| e > 0.0)
}

/// The outcome of a charge-balance check and correction.
#[derive(Clone, Debug, PartialEq)]
pub struct Correction {
    /// c (GTR 15) or NEC / fuel energy (J1711), as a fraction: |ΔE| / E_fuel.
    pub criterion: f64,
    pub tolerance: f64,
    /// Whether the rule corrects this result.
    pub applied: bool,
    /// FC as the regulation reports it, l/100 km (corrected or measured).
    pub fc: f64,
    /// FC corrected to ΔE = 0 whatever the rule says (for information), l/100 km.
    pub fc_at_zero_balance: f64,
    /// Why the rule did or did not correct.
    pub reason: &'static str,
}

/// Applies `rule` to one result: measured fuel consumption `fc` (l/100 km), battery energy
/// change `delta_e_wh` (Wh) over `distance_km`, fuel energy `fuel_energy_wh` (Wh) and the
/// correction coefficient `k` (l/100 km per Wh/km, the slope of FC over EC_DC).
/// `criterion_of` is the (ΔE, E_fuel) the criterion is judged on: the complete test, which
/// decides for its phases as well.
pub fn correct(
    rule: ChargeRule,
    fc: f64,
    delta_e_wh: f64,
    distance_km: f64,
    k: f64,
    criterion_of: (f64, f64),
) -> Correction {
    let (de_test, e_fuel_test) = criterion_of;
    let criterion = de_test.abs() / e_fuel_test;
    let ec_dc = delta_e_wh / distance_km;
    let fc_at_zero_balance = fc - k * ec_dc;
    let (tolerance, applied, reason) = match rule {
        ChargeRule::Gtr15 => {
            let t = GTR15_TOLERANCE_4_PHASES;
            if criterion <= t {
                (t, false, "c within the tolerance: measured value")
            } else if de_test > 0.0 {
                (t, false, "battery charged (ΔE > 0): measured value")
            } else {
                (
                    t,
                    true,
                    "battery discharged and c above the tolerance: corrected",
                )
            }
        }
        ChargeRule::J1711 => {
            let t = J1711_NEC_TOLERANCE;
            if criterion <= t {
                (
                    t,
                    false,
                    "|NEC| within 1 % of the fuel energy: measured value",
                )
            } else {
                (
                    t,
                    true,
                    "|NEC| above 1 % of the fuel energy: corrected to NEC = 0",
                )
            }
        }
    };
    Correction {
        criterion,
        tolerance,
        applied,
        fc: if applied { fc_at_zero_balance } else { fc },
        fc_at_zero_balance,
        reason,
    }
}

/// The fixed-efficiency alternative (not a regulation's method): the battery energy change is
/// turned into fuel at one assumed fuel-to-battery efficiency η, fuel += −ΔE / (η·LHV).
/// Returns the corrected litres. `delta_e_j` in J, `lhv` in J/kg, `density` in kg/l.
pub fn fixed_efficiency_litres(
    litres: f64,
    delta_e_j: f64,
    efficiency: f64,
    lhv: f64,
    density: f64,
) -> f64 {
    litres - delta_e_j / (efficiency * lhv) / density
}
