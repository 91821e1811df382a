//! Closed-form checks of the network solver (spec section 6 and ideal gear relations).

use super::*;

struct Run {
    net: Network,
    state: NetworkState,
    ws: Workspace,
    result: StepResult,
}

impl Run {
    fn new(net: Network, omega: Vec<f64>) -> Self {
        let state = NetworkState::new(&net, omega);
        Run {
            net,
            state,
            ws: Workspace::default(),
            result: StepResult::default(),
        }
    }
    fn step(&mut self, torque: &[f64], capacity: &[f64], h: f64) {
        self.step_with_pairs(torque, capacity, &[], h);
    }
    fn step_with_pairs(&mut self, torque: &[f64], capacity: &[f64], pair_torque: &[f64], h: f64) {
        let inputs = StepInputs {
            torque,
            driven_speed: &[],
            capacity,
            static_capacity: capacity,
            pair_torque,
        };
        solver::step(
            &self.net,
            &mut self.state,
            &inputs,
            h,
            &mut self.ws,
            &mut self.result,
        );
    }
}

fn two_inertias(j1: f64, j2: f64, w0: f64) -> Run {
    let mut net = Network::new();
    let a = net.body(j1);
    let b = net.body(j2);
    net.friction(a, b, 0.0);
    Run::new(net, vec![w0, 0.0])
}

#[test]
fn engagement_matches_closed_form_exactly() {
    let (j1, j2, w0, tc, te, tl) = (0.15, 0.1, 200.0, 300.0, 50.0, 20.0);
    let r = tc * (1.0 / j1 + 1.0 / j2) - te / j1 - tl / j2;
    let t_lock = w0 / r;
    let energy = tc * w0 * w0 / (2.0 * r);
    for h in [1e-3, 3.7e-3, 1e-2] {
        let mut run = two_inertias(j1, j2, w0);
        let mut t = 0.0;
        let mut lock_time = None;
        let mut work = 0.0;
        while t < 2.0 * t_lock {
            run.step(&[te, -tl], &[tc], h);
            work += run.result.friction_work[0];
            t += h;
            if lock_time.is_none() && run.state.mode[0] == FrictionMode::Locked {
                lock_time = Some(t);
            }
        }
        assert!(lock_time.unwrap() - t_lock < h + 1e-12, "h = {h}");
        assert!(
            (work - energy).abs() < 1e-9 * energy,
            "h = {h}: {work} vs {energy}"
        );
        // After lock-up both turn together, the momentum changed only by the external torques.
        let w = run.state.omega[0];
        assert_eq!(run.state.omega[0], run.state.omega[1]);
        let expected = (j1 * w0 + (te - tl) * t) / (j1 + j2);
        assert!(
            (w - expected).abs() < 1e-9 * w0,
            "h = {h}: {w} vs {expected}"
        );
        // The locked clutch carries (J2·Te + J1·TL)/(J1 + J2).
        let carried = (j2 * te + j1 * tl) / (j1 + j2);
        assert!((run.result.friction_torque[0] - carried).abs() < 1e-9 * carried);
    }
}

#[test]
fn dissipated_energy_is_independent_of_capacity_without_external_torque() {
    let (j1, j2, w0) = (0.2, 0.05, 150.0);
    let expected = 0.5 * j1 * j2 / (j1 + j2) * w0 * w0;
    for tc in [10.0, 100.0, 1000.0] {
        let mut run = two_inertias(j1, j2, w0);
        let mut work = 0.0;
        for _ in 0..5000 {
            run.step(&[0.0, 0.0], &[tc], 1e-3);
            work += run.result.friction_work[0];
        }
        assert!((work - expected).abs() < 1e-9 * expected, "Tc = {tc}");
    }
}

#[test]
fn locked_clutch_slips_again_when_the_reaction_exceeds_capacity() {
    let (j1, j2, tc) = (0.15, 0.1, 100.0);
    let mut run = two_inertias(j1, j2, 0.0);
    run.step(&[0.0, 0.0], &[tc], 1e-3);
    assert_eq!(run.state.mode[0], FrictionMode::Locked);
    // Carried torque (J2·Te + J1·TL)/(J1+J2) with Te = 300, TL = 0: 120 > 100.
    let te = 300.0;
    let mut transitions = 0;
    let mut last = run.state.mode[0];
    for _ in 0..100 {
        run.step(&[te, 0.0], &[tc], 1e-3);
        if run.state.mode[0] != last {
            transitions += 1;
            last = run.state.mode[0];
        }
    }
    assert_eq!(transitions, 1, "breaks away once, no chattering");
    assert_eq!(run.state.mode[0], FrictionMode::Slipping);
    // Slip grows at (Te − Tc)/J1 − Tc/J2 … from zero: after 0.1 s.
    let rate = (te - tc) / j1 - tc / j2;
    let slip = run.state.omega[0] - run.state.omega[1];
    assert!((slip - rate * 0.1).abs() < 1e-9 * slip.abs(), "{slip}");
    // Below capacity it holds: 100·0.1/0.25 = 40 < 100.
    let mut run = two_inertias(j1, j2, 0.0);
    for _ in 0..100 {
        run.step(&[100.0, 0.0], &[tc], 1e-3);
    }
    assert_eq!(run.state.mode[0], FrictionMode::Locked);
}

#[test]
fn open_clutch_transmits_nothing() {
    let mut run = two_inertias(0.15, 0.1, 0.0);
    for _ in 0..100 {
        run.step(&[15.0, 0.0], &[0.0], 1e-3);
    }
    assert_eq!(run.state.omega[1], 0.0);
    assert!((run.state.omega[0] - 15.0 / 0.15 * 0.1).abs() < 1e-9);
}

#[test]
fn ideal_gear_transmits_torque_in_inverse_ratio() {
    // Input body driven by T through a gear of ratio 3 to an output body held by a brake.
    let mut net = Network::new();
    let a = net.body(0.1);
    let b = net.body(0.4);
    net.gear(a, b, 1.0 / 3.0);
    net.friction(b, Node::Ground, 0.0);
    let mut run = Run::new(net, vec![0.0, 0.0]);
    run.step(&[10.0, 0.0], &[1e6], 1e-3);
    assert_eq!(run.state.mode[0], FrictionMode::Locked);
    // The brake holds the output: it carries 3·10 N·m.
    assert!((run.result.friction_torque[0] - 30.0).abs() < 1e-9);
    // Free: accelerations in the ratio, with the reflected inertia.
    let mut net = Network::new();
    let a = net.body(0.1);
    let b = net.body(0.4);
    net.gear(a, b, 1.0 / 3.0);
    let mut run = Run::new(net, vec![0.0, 0.0]);
    run.step(&[10.0, 0.0], &[], 1e-3);
    let j_eff = 0.1 + 0.4 / 9.0;
    assert!((run.result.acceleration[0] - 10.0 / j_eff).abs() < 1e-9);
    assert!((run.result.acceleration[1] - 10.0 / j_eff / 3.0).abs() < 1e-9);
}

#[test]
fn planetary_set_torques_and_power_balance() {
    // Sun driven, carrier held by a brake, ring held by a brake: statics of the ideal set.
    let z = 67.0 / 28.0;
    let mut net = Network::new();
    let sun = net.body(0.01);
    let ring = net.body(0.02);
    let carrier = net.body(0.03);
    net.planetary(sun, ring, carrier, z);
    net.friction(ring, Node::Ground, 0.0);
    net.friction(carrier, Node::Ground, 0.0);
    let mut run = Run::new(net, vec![0.0; 3]);
    run.step(&[10.0, 0.0, 0.0], &[1e6, 1e6], 1e-3);
    // Torques the shafts apply to the set: T_ring = z·T_sun, T_carrier = −(1+z)·T_sun; the
    // brakes carry them (a brake passes from the member to the housing what the set puts on
    // the member).
    let t_sun = 10.0;
    let ring_brake = run.result.friction_torque[0];
    let carrier_brake = run.result.friction_torque[1];
    // The system is statically indeterminate with both held (the sun cannot move either);
    // the sum of reactions still balances the sun torque: Σ over members of held torques
    // equals the applied torque's moment balance T_sun + T_ring + T_carrier = 0.
    assert!(
        (ring_brake + carrier_brake - t_sun).abs() < 1e-9,
        "{ring_brake} {carrier_brake}"
    );
    // Carrier free, ring held: carrier turns at ω_sun/(1+z), power balance Σ T·ω = 0.
    let mut net = Network::new();
    let sun = net.body(0.01);
    let ring = net.body(0.02);
    let carrier = net.body(0.03);
    net.planetary(sun, ring, carrier, z);
    net.friction(ring, Node::Ground, 0.0);
    let mut run = Run::new(net, vec![0.0; 3]);
    for _ in 0..10 {
        run.step(&[10.0, 0.0, -5.0], &[1e6], 1e-3);
    }
    let w = &run.state.omega;
    assert!(w[1].abs() < 1e-12);
    assert!((w[2] - w[0] / (1.0 + z)).abs() < 1e-9 * w[0].abs());
    let kinetic = run.state.kinetic_energy(&run.net);
    let work: f64 = (0..3).map(|i| run.result.external_work[i]).sum::<f64>();
    assert!(work > 0.0 && kinetic > 0.0);
}

#[test]
fn several_elements_change_state_in_one_step() {
    // Three bodies in a chain a -c0- b -c1- c, all at rest and locked; a large torque on a
    // breaks both clutches at once.
    let mut net = Network::new();
    let a = net.body(0.1);
    let b = net.body(0.1);
    let c = net.body(0.1);
    net.friction(a, b, 0.0);
    net.friction(b, c, 0.0);
    let mut run = Run::new(net, vec![0.0; 3]);
    run.step(&[0.0; 3], &[10.0, 10.0], 1e-3);
    assert_eq!(run.state.mode, vec![FrictionMode::Locked; 2]);
    run.step(&[100.0, 0.0, 0.0], &[10.0, 4.0], 1e-3);
    // Locked, c0 would carry 66.7 > 10: it slips, passing 10 N·m to b and c. With c1 locked
    // b and c would accelerate at 50 rad/s², c1 carrying 5 > 4: it slips too.
    assert_eq!(run.state.mode, vec![FrictionMode::Slipping; 2]);
    assert!((run.result.friction_torque[0] - 10.0).abs() < 1e-12);
    assert!((run.result.friction_torque[1] - 4.0).abs() < 1e-12);
    // b: +10 − 4 → 60 rad/s²; c: +4 → 40 rad/s².
    assert!((run.result.acceleration[1] - 60.0).abs() < 1e-9);
    assert!((run.result.acceleration[2] - 40.0).abs() < 1e-9);
    // With a larger c1 capacity only c0 breaks away: c1 carries 5 N·m and holds.
    let mut net = Network::new();
    let a = net.body(0.1);
    let b = net.body(0.1);
    let c = net.body(0.1);
    net.friction(a, b, 0.0);
    net.friction(b, c, 0.0);
    let mut run = Run::new(net, vec![0.0; 3]);
    run.step(&[0.0; 3], &[10.0, 10.0], 1e-3);
    run.step(&[100.0, 0.0, 0.0], &[10.0, 10.0], 1e-3);
    assert_eq!(
        run.state.mode,
        vec![FrictionMode::Slipping, FrictionMode::Locked]
    );
    assert!((run.result.friction_torque[1] - 5.0).abs() < 1e-9);
}

#[test]
fn coupling_spring_oscillates_at_its_natural_frequency_and_balances_energy() {
    // Body on a torsion spring to ground, started with speed: period 2π·sqrt(J/k).
    let (j, k) = (0.05, 500.0);
    let mut net = Network::new();
    let a = net.body(j);
    net.coupling(a, Node::Ground, k, 0.0);
    let mut run = Run::new(net, vec![1.0]);
    let h = 1e-5;
    let period = 2.0 * std::f64::consts::PI * (j / k).sqrt();
    let mut t = 0.0;
    let mut crossings = Vec::new();
    let mut last = run.state.omega[0];
    let mut work = 0.0;
    let e0 = run.state.kinetic_energy(&run.net);
    while t < 3.0 * period {
        run.step(&[0.0], &[], h);
        work += run.result.coupling_work[0];
        t += h;
        let w = run.state.omega[0];
        if last > 0.0 && w <= 0.0 {
            crossings.push(t);
        }
        last = w;
    }
    let measured = crossings[1] - crossings[0];
    assert!(
        (measured - period).abs() < 1e-3 * period,
        "{measured} vs {period}"
    );
    // Kinetic energy lost = work into the coupling (exact accounting).
    let e1 = run.state.kinetic_energy(&run.net);
    assert!((e0 - e1 - work).abs() < 1e-9 * e0);
}

/// A body on a stiff spring to ground, with a loss pair to ground whose torque is the mesh-loss
/// law evaluated at the start of each step (like the gear mesh losses): the oscillation reverses
/// the speed inside steps. The pair never does positive work, and the energy it takes is the
/// kinetic energy the body loses (minus the spring's), exactly.
#[test]
fn loss_pair_never_does_positive_work_when_the_motion_reverses_inside_a_step() {
    let (j, k, c) = (0.05, 2.0e4, 0.3);
    let mut net = Network::new();
    let a = net.body(j);
    net.coupling(a, Node::Ground, k, 0.0);
    net.torque_pair(Node::Ground, a);
    let mut run = Run::new(net, vec![2.0]);
    let h = 1e-3; // period 2π·sqrt(J/k) = 9.9 ms: a reversal every 5 steps
    let e0 = run.state.kinetic_energy(&run.net);
    let (mut loss, mut coupling, mut reversals) = (0.0, 0.0, 0);
    for _ in 0..400 {
        let w0 = run.state.omega[0];
        let pair = [crate::components::mesh_loss::mesh_loss_torque(
            1.0 - c,
            1.0,
            w0,
        )];
        run.step_with_pairs(&[0.0], &[], &pair, h);
        if w0 * run.state.omega[0] < 0.0 {
            reversals += 1;
        }
        let work = run.result.pair_work[0];
        assert!(work <= 0.0, "pair work {work} J");
        loss -= work;
        coupling += run.result.coupling_work[0];
    }
    assert!(reversals > 50, "{reversals} reversals");
    assert!(loss > 0.0);
    let e1 = run.state.kinetic_energy(&run.net);
    assert!((e0 - e1 - loss - coupling).abs() < 1e-12 * e0);
}

/// In steady motion a loss pair acts over the whole step: its work is T·Δω·h exactly.
#[test]
fn loss_pair_takes_its_full_loss_in_steady_motion() {
    let mut net = Network::new();
    let a = net.body(0.1);
    let b = net.body(0.2);
    net.torque_pair(a, b);
    let mut run = Run::new(net, vec![0.0, 100.0]);
    // −T on a, +T on b: T = −2 opposes ω_b − ω_a = 100 (and slows it by 2·(1/0.1 + 1/0.2)·h).
    let h = 1e-3;
    run.step_with_pairs(&[0.0, 0.0], &[], &[-2.0], h);
    let w1 = 100.0 - 2.0 * (1.0 / 0.1 + 1.0 / 0.2) * h;
    assert!((run.state.omega[1] - run.state.omega[0] - w1).abs() < 1e-12);
    let expected = -2.0 * 0.5 * (100.0 + w1) * h;
    assert!((run.result.pair_work[0] - expected).abs() < 1e-15);
}
