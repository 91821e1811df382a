//! One time step of a rotational network with stick-slip friction.
//!
//! Over a step the applied torques (external inputs, the friction torque of slipping elements,
//! the couplings' spring and damper torques taken linearly implicit) are constant, so every
//! acceleration is constant and every slip speed is linear in time. The step:
//!
//! 1. **State determination.** Elements at zero slip are tried locked. The reaction torque of
//!    every locked element is the constraint reaction of the whole network; the locked element
//!    whose reaction most exceeds its static capacity breaks away (slipping in the direction of
//!    that reaction) and the system is solved again, until every locked element holds and every
//!    slipping element at zero slip accelerates in its slip direction. Several elements may
//!    change state in one step.
//! 2. **Events.** If a slipping element's slip reaches zero within the step, the step is split
//!    at that instant (found exactly, the slip being linear), the element is locked with a
//!    momentum-conserving projection of the speeds, and the rest of the step is solved anew.
//!    An element locks only where its slip reaches zero and unlocks only when its reaction
//!    exceeds its static capacity: no chattering.
//!
//! 3. **Loss pairs.** An internal torque pair whose torque opposes its relative speed at the
//!    start of the step is a loss (a gear mesh loss evaluated at the start speeds). It acts
//!    only while the motion it opposes lasts: where that relative speed reaches zero inside the
//!    step, the step is split there too (exactly, the speed being linear) and the pair's torque
//!    is zero for the rest of the step. On every sub-interval a loss pair's torque is constant
//!    and its relative speed keeps the sign it opposes, so its work is never positive: the
//!    losses are dissipative by construction, also when a drivetrain oscillation reverses a
//!    mesh inside a step. Pairs that drive their relative motion (the part of a drag law below
//!    its linear drag) act over the whole step.
//!
//! Work is accounted exactly for the discrete trajectory: friction work per element, work of
//! the external torques per body, and work into each coupling.

use super::network::{Network, Node};
use super::operators::{self, Operators};
use super::slots::Slots;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrictionMode {
    /// Stuck: both sides turn together; the torque is a constraint reaction.
    Locked,
    /// Slipping (or open): the torque is the kinetic capacity, opposing the slip.
    Slipping,
}

/// What evolves: speeds, coupling twists and friction modes.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct NetworkState {
    pub omega: Vec<f64>,
    pub twist: Vec<f64>,
    pub mode: Vec<FrictionMode>,
    /// Slip direction assumed for an element slipping at (numerically) zero slip.
    pub direction: Vec<f64>,
}

/// Inputs held over one step.
pub struct StepInputs<'a> {
    /// External torque on each body (positive accelerates it forward).
    pub torque: &'a [f64],
    /// Speed of each driven node.
    pub driven_speed: &'a [f64],
    /// Kinetic torque capacity of each friction element (≥ 0).
    pub capacity: &'a [f64],
    /// Static torque capacity of each friction element (≥ kinetic).
    pub static_capacity: &'a [f64],
    /// Torque of each internal torque pair (−T on `a`, +T on `b`).
    pub pair_torque: &'a [f64],
}

/// Results of one step, accumulated over its sub-intervals.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct StepResult {
    /// Torque each friction element passes from `a` to `b` at the end of the step.
    pub friction_torque: Vec<f64>,
    /// Friction work of each element during the step (≥ 0).
    pub friction_work: Vec<f64>,
    /// Torque of each coupling at the end of the step (acts −T on `a`, +T on `b`).
    pub coupling_torque: Vec<f64>,
    /// Work that flowed into each coupling from its ends during the step.
    pub coupling_work: Vec<f64>,
    /// Energy the damper of each coupling dissipated during the step, c·φ̇²·dt with the
    /// step's (implicit) end speed: never negative. The difference between the work into a
    /// coupling and its damping loss plus the change of its spring energy is the (small)
    /// numerical dissipation of the implicit step.
    pub coupling_damping: Vec<f64>,
    /// Work of the external torque on each body during the step.
    pub external_work: Vec<f64>,
    /// Work done on the network by each driven node during the step.
    pub driven_work: Vec<f64>,
    /// Work done on the bodies by each internal torque pair during the step (≤ 0 for losses).
    pub pair_work: Vec<f64>,
    /// Reaction of each permanent constraint row at the end of the step (for a planetary row
    /// written with coefficient 1 on the sun, the torque the set applies to the sun).
    pub constraint_reaction: Vec<f64>,
    /// Accelerations of the bodies in the last sub-interval.
    pub acceleration: Vec<f64>,
    /// Number of lock-up events inside the step.
    pub lock_events: usize,
    /// True if the state determination did not settle (degenerate friction configuration).
    pub unresolved: bool,
}

/// Scratch space and the operator cache. Not part of the state: rebuilt on demand, and
/// results do not depend on whether an operator came from the cache.
#[derive(Debug, Default)]
pub struct Workspace {
    /// Operators by (mask of locked elements, step length bits), and the last two used (most
    /// recent first).
    index: HashMap<(u64, u64), usize, BuildHasherDefault<KeyHasher>>,
    cache: Vec<Operators>,
    last: [Option<((u64, u64), usize)>; 2],
    /// The modes and step length (bits) of the last call and the index they gave.
    repeat: Option<usize>,
    repeat_h: u64,
    repeat_mode: Vec<FrictionMode>,
    /// Row of each locked element's reaction in `lambda` (usize::MAX when not locked).
    row_of: Vec<usize>,
    /// Element ends as slot indices, and per slot (see [`Slots`]): applied torques,
    /// accelerations, speeds now and at the start of the interval being advanced.
    slots: Slots,
    f: Vec<f64>,
    a: Vec<f64>,
    x: Vec<f64>,
    x0: Vec<f64>,
    /// Slip of each friction element at the current speeds.
    slip: Vec<f64>,
    /// The pair torques acting in the current sub-interval (a loss pair's falls to zero where
    /// the motion it opposes stops), and which pairs are losses in this step.
    pair: Vec<f64>,
    loss_pair: Vec<bool>,
    lambda: Vec<f64>,
    /// Numerical zero of slip speeds for the current speeds (set by [`refresh`]).
    eps_now: f64,
    /// The same, as it was when `solve` last ran (what the torques of slipping elements use).
    eps: f64,
}

/// A clone starts with an empty cache: the cache is only a cache, and copying its matrices
/// would make every fmi2GetFMUstate slow.
impl Clone for Workspace {
    fn clone(&self) -> Self {
        Workspace::default()
    }
}

const MAX_CACHE: usize = 512;

/// A fast hasher for the cache keys (the default SipHash costs more than a step's products).
#[derive(Debug, Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.write_u64(u64::from(*b));
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Workspace {
    /// How fast body `i` accelerates per unit torque on it [1/(kg·m²)] with the friction
    /// modes `mode` and step length h (the diagonal of the acceleration operator: the inverse
    /// of the inertia the body sees, the couplings taken implicit).
    pub fn mobility(&mut self, net: &Network, mode: &[FrictionMode], h: f64, i: usize) -> f64 {
        self.operators(net, mode, h).p[(i, i)]
    }

    /// Sizes the scratch vectors for `net` (slots of the ground and driven nodes stay 0.0 in
    /// the acceleration vector).
    fn prepare(&mut self, net: &Network) {
        self.slots.ensure(net);
        let len = Slots::len(net);
        for v in [&mut self.f, &mut self.a, &mut self.x, &mut self.x0] {
            if v.len() != len {
                v.clear();
                v.resize(len, 0.0);
            }
        }
        self.a[net.body_count()..].fill(0.0);
        self.slip.resize(net.frictions.len(), 0.0);
    }

    fn operators(&mut self, net: &Network, mode: &[FrictionMode], h: f64) -> &Operators {
        // Most calls repeat the last modes and step length: compare them as they are, which
        // costs less than building the key.
        if let Some(i) = self.repeat {
            if h.to_bits() == self.repeat_h && mode == &self.repeat_mode[..] {
                return &self.cache[i];
            }
        }
        let i = self.operators_index(net, mode, h);
        self.repeat = Some(i);
        self.repeat_h = h.to_bits();
        self.repeat_mode.clear();
        self.repeat_mode.extend_from_slice(mode);
        &self.cache[i]
    }

    /// Index in the cache of the operators for `mode` and `h`, computed if missing.
    fn operators_index(&mut self, net: &Network, mode: &[FrictionMode], h: f64) -> usize {
        let mut mask = 0u64;
        for (k, m) in mode.iter().enumerate() {
            mask |= u64::from(*m == FrictionMode::Locked) << k;
        }
        // Without couplings the operators do not depend on the step length.
        let h_key = if net.couplings.is_empty() {
            0
        } else {
            h.to_bits()
        };
        let key = (mask, h_key);
        // The two most recent keys first: a step and the model's queries between steps
        // (Workspace::mobility) alternate between two mode sets around a lock-up or breakaway.
        match self.last {
            [Some((k, i)), _] if k == key => return i,
            [first, Some((k, i))] if k == key => {
                self.last = [Some((k, i)), first];
                return i;
            }
            _ => {}
        }
        let i = match self.index.get(&key) {
            Some(&i) => i,
            None => {
                if self.cache.len() >= MAX_CACHE {
                    self.cache.clear();
                    self.index.clear();
                    self.last = [None, None];
                    self.repeat = None;
                }
                let locked: Vec<bool> = mode.iter().map(|m| *m == FrictionMode::Locked).collect();
                self.cache.push(operators::compute(net, &locked, h));
                self.index.insert(key, self.cache.len() - 1);
                self.cache.len() - 1
            }
        };
        self.last = [Some((key, i)), self.last[0]];
        i
    }
}

#[inline]
fn speed(node: Node, omega: &[f64], driven: &[f64]) -> f64 {
    match node {
        Node::Ground => 0.0,
        Node::Body(i) => omega[i],
        Node::Driven(i) => driven[i],
    }
}

/// Speed slots and friction slips from the state's speeds and the driven speeds: after every
/// change of the speeds.
fn refresh(net: &Network, state: &NetworkState, driven: &[f64], ws: &mut Workspace) {
    let n = net.body_count();
    let (bodies, rest) = ws.x.split_at_mut(n);
    // The speeds into their slots and their largest magnitude, in one pass.
    let mut largest = 0.0f64;
    for (x, &w) in bodies.iter_mut().zip(&state.omega) {
        *x = w;
        largest = larger_magnitude(largest, w);
    }
    rest[0] = 0.0;
    if !driven.is_empty() {
        rest[1..].copy_from_slice(driven);
    }
    let x = &ws.x;
    for (s, &(a, b)) in ws.slip.iter_mut().zip(&ws.slots.friction) {
        *s = x[a] - x[b];
    }
    // Numerical zero for slip speeds, relative to the speeds in the system.
    ws.eps_now = 1e-10 * (1.0 + largest);
}

impl NetworkState {
    pub fn new(net: &Network, omega: Vec<f64>) -> Self {
        assert_eq!(omega.len(), net.body_count());
        NetworkState {
            omega,
            twist: vec![0.0; net.couplings.len()],
            mode: vec![FrictionMode::Slipping; net.frictions.len()],
            direction: vec![0.0; net.frictions.len()],
        }
    }

    #[inline]
    pub fn slip(&self, net: &Network, k: usize) -> f64 {
        let f = &net.frictions[k];
        speed(f.a, &self.omega, &[]) - speed(f.b, &self.omega, &[])
    }

    /// Kinetic energy of the bodies.
    pub fn kinetic_energy(&self, net: &Network) -> f64 {
        net.inertias
            .iter()
            .zip(&self.omega)
            .map(|(j, w)| 0.5 * j * w * w)
            .sum()
    }

    /// Potential energy of the coupling springs.
    pub fn spring_energy(&self, net: &Network) -> f64 {
        net.couplings
            .iter()
            .zip(&self.twist)
            .map(|(c, p)| 0.5 * c.stiffness * p * p)
            .sum()
    }
}

/// Largest magnitude in `v` (0 when empty).
fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, &x| larger_magnitude(m, x))
}

/// max(m, |x|) for m ≥ 0. The values are finite (the FMI layer rejects NaN), so a plain
/// comparison gives the same maximum as f64::max, without its NaN handling in the inner loops
/// of every step.
#[inline(always)]
fn larger_magnitude(m: f64, x: f64) -> f64 {
    let a = x.abs();
    if a > m {
        a
    } else {
        m
    }
}

/// Advances `state` by `h` seconds. `result` is overwritten.
pub fn step(
    net: &Network,
    state: &mut NetworkState,
    inputs: &StepInputs,
    h: f64,
    ws: &mut Workspace,
    result: &mut StepResult,
) {
    let nf = net.frictions.len();
    let np = net.torque_pairs.len();
    result.reset(net);
    ws.prepare(net);
    refresh(net, state, inputs.driven_speed, ws);
    start_pairs(inputs, ws);

    let mut remaining = h;
    if remaining <= 0.0 {
        result.clear_motion();
    }
    // Each element can lock, and each loss pair stop, at most once per step in exact
    // arithmetic; the bound only guards against round-off loops.
    for _ in 0..(2 * (nf + np) + 2) {
        if remaining <= 0.0 {
            break;
        }
        // A loss pair whose motion has stopped (or reversed by a lock-up projection) stops.
        stop_pairs(ws);
        // The couplings' implicit terms always assume the full sub-step h, also for the rest of
        // a sub-step after an event: one set of operators per mode set (no recomputation at
        // every event), and accelerations, event times and work stay consistent.
        if !determine_modes(net, state, inputs, h, ws, result) {
            result.unresolved = true;
        }
        // Earliest lock-up within the remaining time.
        let eps = ws.eps_now;
        let mut event: Option<(Event, f64)> = None;
        for (k, ((mode, &(fa, fb)), &w)) in state
            .mode
            .iter()
            .zip(&ws.slots.friction)
            .zip(&ws.slip)
            .enumerate()
        {
            if *mode != FrictionMode::Slipping {
                continue;
            }
            let dw = ws.a[fa] - ws.a[fb];
            if w.abs() > eps && w * dw < 0.0 {
                let t = -w / dw;
                if t < remaining && event.is_none_or(|(_, te)| t < te) {
                    event = Some((Event::Lock(k), t));
                }
            }
        }
        // Earliest stop of a loss pair's relative motion.
        for (k, &(a, b)) in ws.slots.pair.iter().enumerate() {
            if !ws.loss_pair[k] || ws.pair[k] == 0.0 {
                continue;
            }
            let w = ws.x[b] - ws.x[a];
            let dw = ws.a[b] - ws.a[a];
            if w * dw < 0.0 {
                let t = -w / dw;
                if t < remaining && event.is_none_or(|(_, te)| t < te) {
                    event = Some((Event::PairStop(k), t));
                }
            }
        }
        let dt = match event {
            Some((_, t)) => t,
            None => remaining,
        };
        advance(net, state, inputs, dt, h, ws, result);
        if let Some((Event::PairStop(k), _)) = event {
            ws.pair[k] = 0.0;
        }
        if let Some((Event::Lock(k), _)) = event {
            // The slip of k has reached zero: lock it, removing round-off from the speeds.
            state.mode[k] = FrictionMode::Locked;
            let ops = ws.operators(net, &state.mode, h);
            let omega = DVector::from_column_slice(&state.omega);
            let projected = &ops.q * omega;
            state.omega.copy_from_slice(projected.as_slice());
            refresh(net, state, inputs.driven_speed, ws);
            result.lock_events += 1;
        }
        remaining -= dt;
        if event.is_none() {
            break;
        }
    }
    // Torques at the end of the step, for the outputs: re-determine at the final state.
    finish_outputs(net, state, inputs, ws, result);
}

/// Finds the friction modes and torques at the current instant without advancing (for the
/// outputs at the start time). `h` is the step length the implicit couplings assume.
pub fn evaluate(
    net: &Network,
    state: &mut NetworkState,
    inputs: &StepInputs,
    h: f64,
    ws: &mut Workspace,
    result: &mut StepResult,
) {
    result.reset(net);
    result.clear_motion();
    ws.prepare(net);
    refresh(net, state, inputs.driven_speed, ws);
    start_pairs(inputs, ws);
    if !determine_modes(net, state, inputs, h, ws, result) {
        result.unresolved = true;
    }
    result
        .acceleration
        .copy_from_slice(&ws.a[..net.body_count()]);
    finish_outputs(net, state, inputs, ws, result);
}

/// What ends a sub-interval early.
#[derive(Debug, Clone, Copy)]
enum Event {
    /// A slipping element's slip reaches zero.
    Lock(usize),
    /// The relative motion a loss pair opposes stops.
    PairStop(usize),
}

/// The pair torques of a new step, and which of them are losses: those opposing the relative
/// speed of their pair at the start of the step (speed slots refreshed).
fn start_pairs(inputs: &StepInputs, ws: &mut Workspace) {
    ws.pair.clear();
    ws.pair.extend_from_slice(inputs.pair_torque);
    ws.loss_pair.resize(ws.pair.len(), false);
    let x = &ws.x;
    for ((loss, &(a, b)), &t) in ws.loss_pair.iter_mut().zip(&ws.slots.pair).zip(&ws.pair) {
        *loss = t * (x[b] - x[a]) < 0.0;
    }
}

/// A loss pair stops acting once the relative speed it opposes is zero or has reversed.
fn stop_pairs(ws: &mut Workspace) {
    let x = &ws.x;
    for ((t, &(a, b)), &loss) in ws.pair.iter_mut().zip(&ws.slots.pair).zip(&ws.loss_pair) {
        if loss && *t != 0.0 && *t * (x[b] - x[a]) >= 0.0 {
            *t = 0.0;
        }
    }
}

impl StepResult {
    /// The coupling torques and accelerations of an interval that did not advance.
    fn clear_motion(&mut self) {
        self.coupling_torque.fill(0.0);
        self.acceleration.fill(0.0);
    }

    /// Zeroes what a step accumulates; what every step writes at its end (friction and
    /// coupling torques, reactions, accelerations) is only sized here, and zeroed by a step
    /// that does not advance (see [`StepResult::clear_motion`]).
    fn reset(&mut self, net: &Network) {
        let (n, nf, nc) = (net.body_count(), net.frictions.len(), net.couplings.len());
        for (v, len) in [
            (&mut self.friction_work, nf),
            (&mut self.coupling_work, nc),
            (&mut self.coupling_damping, nc),
            (&mut self.external_work, n),
            (&mut self.driven_work, net.driven_count),
            (&mut self.pair_work, net.torque_pairs.len()),
        ] {
            if v.len() == len {
                v.fill(0.0);
            } else {
                v.clear();
                v.resize(len, 0.0);
            }
        }
        for (v, len) in [
            (&mut self.friction_torque, nf),
            (&mut self.constraint_reaction, net.constraints.len()),
            (&mut self.coupling_torque, nc),
            (&mut self.acceleration, n),
        ] {
            v.resize(len, 0.0);
        }
        self.lock_events = 0;
        self.unresolved = false;
    }
}

/// Applied torques (everything but constraint reactions) for a step of length h, into the
/// torque slots `ws.f` (bodies first; the ground and driven slots collect what is ignored).
fn applied_torques(
    net: &Network,
    state: &NetworkState,
    inputs: &StepInputs,
    h: f64,
    ws: &mut Workspace,
) {
    let n = net.body_count();
    let f = &mut ws.f;
    f[..n].copy_from_slice(inputs.torque);
    f[n..].fill(0.0);
    for (&(a, b), &t) in ws.slots.pair.iter().zip(&ws.pair) {
        if t != 0.0 {
            f[a] += -t;
            f[b] += t;
        }
    }
    let x = &ws.x;
    for ((c, &(a, b)), &phi) in net
        .couplings
        .iter()
        .zip(&ws.slots.coupling)
        .zip(&state.twist)
    {
        let w = x[a] - x[b];
        // Explicit part of the implicit coupling torque k(φ + h·w) + c·w.
        let t = c.stiffness * (phi + h * w) + c.damping * w;
        f[a] += -t;
        f[b] += t;
    }
    let eps = ws.eps_now;
    for ((((&(a, b), mode), &w), &direction), &capacity) in ws
        .slots
        .friction
        .iter()
        .zip(&state.mode)
        .zip(&ws.slip)
        .zip(&state.direction)
        .zip(inputs.capacity)
    {
        if *mode != FrictionMode::Slipping {
            continue;
        }
        let s = if w.abs() > eps { w.signum() } else { direction };
        let t = s * capacity;
        f[a] += -t;
        f[b] += t;
    }
}

/// Solves for accelerations (ws.a) and reactions (ws.lambda) in the current modes.
fn solve(
    net: &Network,
    state: &NetworkState,
    inputs: &StepInputs,
    h: f64,
    ws: &mut Workspace,
    _result: &mut StepResult,
) {
    let n = net.body_count();
    applied_torques(net, state, inputs, h, ws);
    let f = std::mem::take(&mut ws.f);
    let mut a = std::mem::take(&mut ws.a);
    let mut lambda = std::mem::take(&mut ws.lambda);
    let ops = ws.operators(net, &state.mode, h);
    operators::product(ops.p.as_slice(), &f[..n], &mut a[..n]);
    lambda.resize(ops.r.nrows(), 0.0);
    operators::product(ops.r.as_slice(), &f[..n], &mut lambda);
    ws.eps = ws.eps_now;
    // Rows of the reactions: the permanent constraints, then the locked elements in order.
    ws.row_of.resize(state.mode.len(), usize::MAX);
    let mut next = net.constraints.len();
    for (row, m) in ws.row_of.iter_mut().zip(&state.mode) {
        *row = if *m == FrictionMode::Locked {
            next += 1;
            next - 1
        } else {
            usize::MAX
        };
    }
    ws.f = f;
    ws.a = a;
    ws.lambda = lambda;
}

/// Torque element k passes from a to b in the current solution.
#[inline(always)]
fn element_torque(state: &NetworkState, inputs: &StepInputs, ws: &Workspace, k: usize) -> f64 {
    match state.mode[k] {
        FrictionMode::Locked => locked_torque(ws, ws.row_of[k]),
        FrictionMode::Slipping => slipping_torque(state, inputs, ws, k),
    }
}

/// Torque of a locked element: its reaction (row `row` of the solution).
#[inline(always)]
fn locked_torque(ws: &Workspace, row: usize) -> f64 {
    0.0 - ws.lambda[row] // (0.0 − x: no negative zero)
}

/// Torque of a slipping element: its kinetic capacity against the slip.
#[inline(always)]
fn slipping_torque(state: &NetworkState, inputs: &StepInputs, ws: &Workspace, k: usize) -> f64 {
    let w = ws.slip[k];
    let s = if w.abs() > ws.eps {
        w.signum()
    } else {
        state.direction[k]
    };
    s * inputs.capacity[k]
}

/// Finds a consistent set of friction modes; returns false if it had to give up.
fn determine_modes(
    net: &Network,
    state: &mut NetworkState,
    inputs: &StepInputs,
    h: f64,
    ws: &mut Workspace,
    result: &mut StepResult,
) -> bool {
    let nf = net.frictions.len();
    let eps = ws.eps_now;
    // An element with no capacity left is open, even if nothing has moved since it held;
    // elements at zero slip that can hold are tried locked first.
    for k in 0..nf {
        let can_hold = inputs.static_capacity[k] > 0.0;
        match state.mode[k] {
            FrictionMode::Locked if !can_hold => {
                state.mode[k] = FrictionMode::Slipping;
                state.direction[k] = 0.0;
            }
            FrictionMode::Slipping if can_hold && ws.slip[k].abs() <= eps => {
                state.mode[k] = FrictionMode::Locked;
            }
            _ => {}
        }
    }
    for _ in 0..(4 * nf + 4) {
        solve(net, state, inputs, h, ws, result);
        // 1. The locked element most over its static capacity breaks away.
        let mut worst: Option<(usize, f64, f64)> = None;
        for (k, ((mode, &row), &cap)) in state
            .mode
            .iter()
            .zip(&ws.row_of)
            .zip(inputs.static_capacity)
            .enumerate()
        {
            if *mode != FrictionMode::Locked {
                continue;
            }
            let t = locked_torque(ws, row);
            let excess = t.abs() - cap;
            if excess > 1e-9 * (1.0 + cap) {
                let ratio = if cap > 0.0 {
                    t.abs() / cap
                } else {
                    f64::INFINITY
                };
                if worst.is_none_or(|(_, r, _)| ratio > r) {
                    worst = Some((k, ratio, t));
                }
            }
        }
        if let Some((k, _, t)) = worst {
            state.mode[k] = FrictionMode::Slipping;
            state.direction[k] = t.signum();
            continue;
        }
        // 2. An element slipping at zero slip must accelerate in its slip direction (beyond
        //    round-off of the accelerations).
        // (The round-off level of the accelerations only where an element slips at zero slip:
        // usually none does.)
        let n = net.body_count();
        let mut acc_eps = None;
        let mut changed = false;
        for k in 0..nf {
            if state.mode[k] != FrictionMode::Slipping || ws.slip[k].abs() > eps {
                continue;
            }
            let acc_eps = *acc_eps.get_or_insert_with(|| 1e-9 * (1.0 + max_abs(&ws.a[..n])));
            let (fa, fb) = ws.slots.friction[k];
            let dw = ws.a[fa] - ws.a[fb];
            let dir = state.direction[k];
            if inputs.capacity[k] > 0.0 && dir != 0.0 && dw * dir < -acc_eps {
                // Friction would reverse the slip it opposes: it cannot slip this way.
                if inputs.static_capacity[k] > 0.0 {
                    state.mode[k] = FrictionMode::Locked;
                } else {
                    state.direction[k] = -dir;
                }
                changed = true;
                break;
            }
            if dir == 0.0 && dw != 0.0 {
                state.direction[k] = dw.signum();
                changed = inputs.capacity[k] > 0.0;
                if changed {
                    break;
                }
            }
        }
        if !changed {
            return true;
        }
    }
    // Not settled: leave the solution consistent with the modes as they stand.
    solve(net, state, inputs, h, ws, result);
    false
}

/// Moves the state forward by dt with the current accelerations, accounting work.
/// `h` is the step length the operators (and so the implicit coupling torques) assume.
fn advance(
    net: &Network,
    state: &mut NetworkState,
    inputs: &StepInputs,
    dt: f64,
    h: f64,
    ws: &mut Workspace,
    result: &mut StepResult,
) {
    let n = net.body_count();
    let d = inputs.driven_speed;
    // Friction torques over this interval (constant) and slips at its start.
    for k in 0..net.frictions.len() {
        if state.mode[k] == FrictionMode::Slipping {
            let (fa, fb) = ws.slots.friction[k];
            let w0 = ws.slip[k];
            let dw = ws.a[fa] - ws.a[fb];
            let w1 = w0 + dw * dt;
            let t = element_torque(state, inputs, ws, k);
            // Work of the friction torque against the slip (exact: the slip is linear).
            result.friction_work[k] += t * 0.5 * (w0 + w1) * dt;
        }
    }
    for (((w, &a), &torque), work) in state
        .omega
        .iter_mut()
        .zip(&ws.a[..n])
        .zip(inputs.torque)
        .zip(result.external_work.iter_mut())
    {
        let w0 = *w;
        *w += a * dt;
        *work += torque * 0.5 * (w0 + *w) * dt;
    }
    // Speeds at the start of the interval in x0, at its end in x.
    std::mem::swap(&mut ws.x, &mut ws.x0);
    refresh(net, state, d, ws);
    let (x0, x) = (&ws.x0, &ws.x);
    for (k, &(a, b)) in ws.slots.pair.iter().enumerate() {
        // A pair without torque does no work (adding its ±0 would leave the sum's bits as
        // they are: it starts at +0).
        let t = ws.pair[k];
        if t == 0.0 {
            continue;
        }
        let w0 = x0[b] - x0[a];
        let w1 = x[b] - x[a];
        result.pair_work[k] += t * 0.5 * (w0 + w1) * dt;
    }
    let full = dt == h;
    let acc = &ws.a;
    for ((((c, &(a, b)), twist), (t_out, work)), damping) in net
        .couplings
        .iter()
        .zip(&ws.slots.coupling)
        .zip(state.twist.iter_mut())
        .zip(
            result
                .coupling_torque
                .iter_mut()
                .zip(result.coupling_work.iter_mut()),
        )
        .zip(result.coupling_damping.iter_mut())
    {
        let w0 = x0[a] - x0[b];
        let w1 = x[a] - x[b];
        // Linearly implicit: the torque the accelerations were computed with is
        // k·(φ + h·w_h) + c·w_h, w_h = w0 + h·ẇ the slip speed at the end of the full sub-step
        // h the operators assume. Over a full interval that is w1; over the part of a step
        // before an event it is not, and taking w1 there would make the coupling's work differ
        // from what it did to the bodies (the kinetic energy would not balance).
        let w_h = if full { w1 } else { w0 + h * (acc[a] - acc[b]) };
        let phi = *twist;
        let t = c.stiffness * (phi + h * w_h) + c.damping * w_h;
        *twist = phi + dt * w1;
        *t_out = t;
        *work += t * 0.5 * (w0 + w1) * dt;
        *damping += c.damping * w1 * w1 * dt;
    }
    // The coupling pushes `a` with −t and `b` with +t: a driver at `b` receives t·ω, so it
    // does −t·ω·dt of work on the network (and +t·ω·dt at `a`).
    for &(k, j, at_a) in &ws.slots.driven_coupling_ends {
        let t = result.coupling_torque[k];
        if at_a {
            result.driven_work[j] += t * d[j] * dt;
        } else {
            result.driven_work[j] -= t * d[j] * dt;
        }
    }
    result.acceleration.copy_from_slice(&ws.a[..n]);
}

/// Friction torques at the end of the step: the reactions of locked elements with the modes
/// found for the next instant, so that the outputs describe the state reached.
fn finish_outputs(
    net: &Network,
    state: &NetworkState,
    inputs: &StepInputs,
    ws: &Workspace,
    result: &mut StepResult,
) {
    debug_assert_eq!(result.friction_torque.len(), net.frictions.len());
    for (k, ((out, mode), &row)) in result
        .friction_torque
        .iter_mut()
        .zip(&state.mode)
        .zip(&ws.row_of)
        .enumerate()
    {
        *out = match mode {
            FrictionMode::Locked => locked_torque(ws, row),
            FrictionMode::Slipping => slipping_torque(state, inputs, ws, k),
        };
    }
    for (r, l) in result.constraint_reaction.iter_mut().zip(&ws.lambda) {
        *r = *l;
    }
}
