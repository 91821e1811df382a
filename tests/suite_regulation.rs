//! The evaluation suite's regulation arithmetic (examples/suite/regulation.rs) against values
//! computed by hand from the regulations' formulas.

#[path = "../examples/suite/regulation.rs"]
#[allow(dead_code)]
mod regulation;

use regulation::{correct, ChargeRule};

fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} vs {b} (tolerance {tol})");
}

#[test]
fn ftp75_bags_weigh_0_43_cold_and_0_57_hot_with_the_stabilized_bag_in_both() {
    // 40 CFR 86.144: 0.43·(Y_ct + Y_s)/(D_ct + D_s) + 0.57·(Y_ht + Y_s)/(D_ht + D_s).
    // Bags (1.0 l, 10 km), (2.0 l, 10 km), (0.8 l, 10 km): cold 3/20 = 0.15 l/km, hot
    // 2.8/20 = 0.14 l/km; 100·(0.43·0.15 + 0.57·0.14) = 6.45 + 7.98 = 14.43 l/100 km.
    close(
        regulation::ftp75_weighted((1.0, 10.0), (2.0, 10.0), (0.8, 10.0)),
        14.43,
        1e-12,
    );
    // Unequal distances: (0.5 l, 5.78 km), (0.5 l, 6.21 km), (0.45 l, 5.78 km):
    // 100·(0.43·1.0/11.99 + 0.57·0.95/11.99) = 100·0.9715/11.99 = 8.1025855 l/100 km.
    close(
        regulation::ftp75_weighted((0.5, 5.78), (0.5, 6.21), (0.45, 5.78)),
        97.15 / 11.99,
        1e-12,
    );
}

#[test]
fn epa_combination_is_55_45_on_fuel_per_distance_which_is_harmonic_on_mpg() {
    // 0.55·10 + 0.45·6 = 8.2 l/100 km.
    close(regulation::epa_combined(10.0, 6.0), 8.2, 1e-12);
    // The same in mpg: 1 / (0.55/mpg_city + 0.45/mpg_hwy) with mpg = 235.2146 / (l/100 km).
    let mpg = |l100: f64| 235.214_583 / l100;
    let combined_mpg = 1.0 / (0.55 / mpg(10.0) + 0.45 / mpg(6.0));
    close(combined_mpg, mpg(8.2), 1e-9);
}

#[test]
fn regression_slope_is_least_squares() {
    close(
        regulation::regression_slope(&[(-10.0, 7.7), (0.0, 8.0), (10.0, 8.3)]).unwrap(),
        0.03,
        1e-12,
    );
    // (1,1), (2,2), (4,3): Sxy = 3, Sxx = 42/9: slope 27/42.
    close(
        regulation::regression_slope(&[(1.0, 1.0), (2.0, 2.0), (4.0, 3.0)]).unwrap(),
        27.0 / 42.0,
        1e-12,
    );
    assert!(regulation::regression_slope(&[(1.0, 1.0)]).is_none());
    assert!(regulation::regression_slope(&[(1.0, 1.0), (1.0, 2.0)]).is_none());
    assert!(regulation::spans_both_signs(&[-1.0, 2.0]));
    assert!(regulation::spans_both_signs(&[0.0, 2.0]));
    assert!(!regulation::spans_both_signs(&[1.0, 2.0]));
}

#[test]
fn gtr15_corrects_a_discharge_above_the_criterion_only() {
    // FC 8.0 l/100 km over 20 km, fuel energy 20 000 Wh, K = 0.03 l/100 km per Wh/km.
    // ΔE = −300 Wh: c = 300/20000 = 1.5 % > 0.5 %, discharged: corrected,
    // EC_DC = −15 Wh/km, FC = 8.0 − 0.03·(−15) = 8.45.
    let c = correct(
        ChargeRule::Gtr15,
        8.0,
        -300.0,
        20.0,
        0.03,
        (-300.0, 20000.0),
    );
    close(c.criterion, 0.015, 1e-15);
    assert!(c.applied);
    close(c.fc, 8.45, 1e-12);
    // ΔE = +300 Wh (charged): the measured value stands; corrected to zero it would be 7.55.
    let c = correct(ChargeRule::Gtr15, 8.0, 300.0, 20.0, 0.03, (300.0, 20000.0));
    assert!(!c.applied);
    close(c.fc, 8.0, 0.0);
    close(c.fc_at_zero_balance, 7.55, 1e-12);
    // ΔE = −50 Wh: c = 0.25 % within 0.5 %: measured.
    let c = correct(ChargeRule::Gtr15, 8.0, -50.0, 20.0, 0.03, (-50.0, 20000.0));
    assert!(!c.applied);
    close(c.fc, 8.0, 0.0);
    // A phase is judged by its test's criterion: phase ΔE −60 Wh over 5 km in a test
    // with c = 1.5 % is corrected, 8.0 − 0.03·(−12) = 8.36.
    let c = correct(ChargeRule::Gtr15, 8.0, -60.0, 5.0, 0.03, (-300.0, 20000.0));
    assert!(c.applied);
    close(c.fc, 8.36, 1e-12);
}

#[test]
fn j1711_accepts_nec_within_one_percent_and_corrects_beyond_either_sign() {
    let c = correct(
        ChargeRule::J1711,
        8.0,
        -150.0,
        20.0,
        0.03,
        (-150.0, 20000.0),
    );
    close(c.criterion, 0.0075, 1e-15);
    assert!(!c.applied);
    close(c.fc, 8.0, 0.0);
    // NEC +300 Wh = 1.5 %: corrected to NEC = 0: 8.0 − 0.03·15 = 7.55.
    let c = correct(ChargeRule::J1711, 8.0, 300.0, 20.0, 0.03, (300.0, 20000.0));
    assert!(c.applied);
    close(c.fc, 7.55, 1e-12);
}

#[test]
fn fixed_efficiency_alternative_turns_battery_energy_into_fuel() {
    // 3.87 MJ drawn from the battery at η = 0.3 and 43 MJ/kg: 0.3 kg = 0.3/0.745 l more.
    close(
        regulation::fixed_efficiency_litres(1.0, -3.87e6, 0.3, 43e6, 0.745),
        1.0 + 0.3 / 0.745,
        1e-12,
    );
}
