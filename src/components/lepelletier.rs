//! The gear train of the six-speed Lepelletier automatic (spec section 4): a simple planetary
//! set PGS1 with its sun on the housing, ring on the input shaft and carrier as the
//! reduced-speed shaft, followed by a Ravigneaux set (one ring = output, one carrier, small sun
//! on the double-pinion path, large sun on the single-pinion path), and five shift elements.
//!
//! [`GearTrain::build`] adds the members, the kinematic constraints, the shift elements and the
//! mesh-loss torque pairs to a rotational network, between an input and an output node the
//! caller provides; the Gearbox FMU and the HybridVehicle both use it.

use super::mesh_loss::mesh_loss_torque;
use crate::mechanics::{operators, Network, Node};
use serde::{Deserialize, Serialize};

/// The five shift elements, in the order used everywhere (arrays, outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Element {
    C1,
    C2,
    C3,
    B1,
    B2,
}

impl Element {
    pub const ALL: [Element; 5] = [
        Element::C1,
        Element::C2,
        Element::C3,
        Element::B1,
        Element::B2,
    ];

    pub const fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        ["C1", "C2", "C3", "B1", "B2"][self.index()]
    }
}

/// [`Gear::driving_gear_locked_by`] for every mask of the five elements, worked out at compile
/// time (it is asked at every internal step).
const DRIVING_GEAR_LOCKED_BY: [Option<Gear>; 32] = {
    let mut table = [None; 32];
    let mut mask = 0;
    while mask < 32 {
        let mut found = None;
        let mut count = 0;
        let mut g = 0;
        while g < Gear::DRIVING.len() {
            let elements = Gear::DRIVING[g].elements();
            if elements & mask == elements {
                found = Some(Gear::DRIVING[g]);
                count += 1;
            }
            g += 1;
        }
        if count == 1 {
            table[mask as usize] = found;
        }
        mask += 1;
    }
    table
};

/// Gears the gearbox can be asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Gear {
    Reverse,
    Neutral,
    Forward(u8),
    /// C1 + C2 + C3: the input shaft is held.
    Lock,
}

impl Gear {
    /// From the Integer encoding of the interface (−1 reverse, 0 neutral, 1..6).
    pub fn from_demand(demand: i32) -> Option<Gear> {
        match demand {
            -1 => Some(Gear::Reverse),
            0 => Some(Gear::Neutral),
            1..=6 => Some(Gear::Forward(demand as u8)),
            _ => None,
        }
    }

    /// The gear the interface asks for: the transmission lock before neutral before the
    /// demanded gear (an out-of-range demand, which the FMI layer refuses, counts as neutral).
    pub fn requested(lock: bool, neutral: bool, demand: i32) -> Gear {
        if lock {
            Gear::Lock
        } else if neutral {
            Gear::Neutral
        } else {
            Gear::from_demand(demand).unwrap_or(Gear::Neutral)
        }
    }

    pub fn number(self) -> i32 {
        match self {
            Gear::Reverse => -1,
            Gear::Neutral | Gear::Lock => 0,
            Gear::Forward(n) => i32::from(n),
        }
    }

    /// The elements engaged in this gear (spec section 4 element table) as a bit mask.
    pub const fn elements(self) -> u8 {
        use Element::*;
        const fn bits(es: &[Element]) -> u8 {
            let mut m = 0u8;
            let mut i = 0;
            while i < es.len() {
                m |= 1 << es[i].index();
                i += 1;
            }
            m
        }
        match self {
            Gear::Forward(1) => bits(&[C2, B2]),
            Gear::Forward(2) => bits(&[C2, B1]),
            Gear::Forward(3) => bits(&[C2, C3]),
            Gear::Forward(4) => bits(&[C1, C2]),
            Gear::Forward(5) => bits(&[C1, C3]),
            Gear::Forward(6) => bits(&[C1, B1]),
            Gear::Reverse => bits(&[C3, B2]),
            Gear::Lock => bits(&[C1, C2, C3]),
            _ => 0,
        }
    }

    /// Whether this value is one of the gears the gearbox has (a `Forward` outside 1..6 can only
    /// come from a crafted FMU state).
    pub fn is_valid(self) -> bool {
        !matches!(self, Gear::Forward(n) if !(1..=6).contains(&n))
    }

    /// All gears that transmit torque, for tables.
    pub const DRIVING: [Gear; 7] = [
        Gear::Forward(1),
        Gear::Forward(2),
        Gear::Forward(3),
        Gear::Forward(4),
        Gear::Forward(5),
        Gear::Forward(6),
        Gear::Reverse,
    ];

    /// The driving gear whose elements are all within `locked` (a bit mask of elements), if
    /// exactly one is.
    pub const fn driving_gear_locked_by(locked: u8) -> Option<Gear> {
        DRIVING_GEAR_LOCKED_BY[(locked & 31) as usize]
    }

    /// Index into per-gear tables ordered as [`Gear::DRIVING`].
    pub fn driving_index(self) -> Option<usize> {
        Gear::DRIVING.iter().position(|g| *g == self)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearTrainParams {
    pub pgs1_sun_teeth: f64,
    pub pgs1_ring_teeth: f64,
    pub small_sun_teeth: f64,
    pub large_sun_teeth: f64,
    pub ring_teeth: f64,
    pub pgs1_efficiency: f64,
    pub ravigneaux_efficiency: f64,
    pub pgs1_carrier_inertia: f64,
    pub ravigneaux_carrier_inertia: f64,
    pub small_sun_inertia: f64,
    pub large_sun_inertia: f64,
    /// Viscous drag of each open element [N·m·s/rad].
    pub drag: [f64; 5],
}

impl GearTrainParams {
    /// Checks that the sets can assemble; `prefix` starts parameter names in messages.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if self.ring_teeth <= self.large_sun_teeth || self.large_sun_teeth <= self.small_sun_teeth {
            return Err(format!(
                "{prefix}ravigneaux teeth: need smallSunTeeth ({}) < largeSunTeeth ({}) < ringTeeth ({}) for the set to assemble",
                self.small_sun_teeth, self.large_sun_teeth, self.ring_teeth
            ));
        }
        if self.pgs1_ring_teeth <= self.pgs1_sun_teeth {
            return Err(format!(
                "{prefix}pgs1.ringTeeth ({}) must exceed {prefix}pgs1.sunTeeth ({})",
                self.pgs1_ring_teeth, self.pgs1_sun_teeth
            ));
        }
        Ok(())
    }

    /// PGS1 ratio with the sun held, i0 = 1 + Z_sun/Z_ring.
    pub fn i0(&self) -> f64 {
        1.0 + self.pgs1_sun_teeth / self.pgs1_ring_teeth
    }

    /// Ratio input speed / output speed of each driving gear, in closed form (spec section 4).
    pub fn closed_form_ratio(&self, gear: Gear) -> Option<f64> {
        let (i0, r, ss, sl) = (
            self.i0(),
            self.ring_teeth,
            self.small_sun_teeth,
            self.large_sun_teeth,
        );
        Some(match gear {
            Gear::Forward(1) => i0 * r / ss,
            Gear::Forward(2) => i0 * (1.0 + sl / ss) / (1.0 + sl / r),
            Gear::Forward(3) => i0,
            Gear::Forward(4) => 1.0 / (1.0 - (ss / r) * (1.0 - 1.0 / i0)),
            Gear::Forward(5) => 1.0 / (1.0 + (sl / r) * (1.0 - 1.0 / i0)),
            Gear::Forward(6) => 1.0 / (1.0 + sl / r),
            Gear::Reverse => -i0 * r / sl,
            _ => return None,
        })
    }
}

/// Where the gear train sits in a network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearTrain {
    pub input: Node,
    pub output: Node,
    pub pgs1_carrier: Node,
    pub ravigneaux_carrier: Node,
    pub small_sun: Node,
    pub large_sun: Node,
    /// Friction element index of each shift element in the network.
    pub element: [usize; 5],
    /// Constraint rows of PGS1, the double-pinion path and the single-pinion path.
    pub rows: [usize; 3],
    /// Torque pairs carrying the mesh losses of the three paths.
    pub loss_pairs: [usize; 3],
    pub efficiency: [f64; 3],
    /// For each driving gear, the torque each element carries per unit input torque (lossless
    /// statics), ordered as [`Gear::DRIVING`].
    pub torque_factors: [[f64; 5]; 7],
    /// Closed-form ratio of each driving gear, ordered as [`Gear::DRIVING`] (kept here so that
    /// the shift control does not redo the divisions at every step).
    pub ratios: [f64; 7],
    /// For each set of elements (bit mask), whether locking them all leaves the gear train
    /// unable to turn.
    pub immobile: [bool; 32],
}

impl GearTrain {
    /// Adds the gear train to `net` between `input` (the input shaft, carrying the PGS1 ring)
    /// and `output` (the Ravigneaux ring), both bodies the caller owns.
    pub fn build(net: &mut Network, input: Node, output: Node, p: &GearTrainParams) -> GearTrain {
        let mut train = GearTrain::assemble(net, input, output, p);
        train.torque_factors = GearTrain::statics(p);
        train.ratios =
            std::array::from_fn(|i| p.closed_form_ratio(Gear::DRIVING[i]).unwrap_or(0.0));
        train.immobile = train.mobility(net);
        train
    }

    /// Element torques per unit input torque in each gear: the gear train alone, output held,
    /// solved by the network itself (so the table can never disagree with the simulation).
    fn statics(p: &GearTrainParams) -> [[f64; 5]; 7] {
        use crate::mechanics::{solver, NetworkState, StepInputs, StepResult, Workspace};
        let mut table = [[0.0; 5]; 7];
        for (g, gear) in Gear::DRIVING.iter().enumerate() {
            let mut net = Network::new();
            let input = net.body(1.0);
            let output = net.body(1.0);
            let lossless = GearTrainParams {
                pgs1_efficiency: 1.0,
                ravigneaux_efficiency: 1.0,
                drag: [0.0; 5],
                ..p.clone()
            };
            let t = GearTrain::assemble(&mut net, input, output, &lossless);
            let hold = net.friction(output, Node::Ground, 0.0);
            let mut state = NetworkState::new(&net, vec![0.0; net.body_count()]);
            let mut capacity = vec![0.0; net.frictions.len()];
            for e in Element::ALL {
                if gear.elements() & (1 << e.index()) != 0 {
                    capacity[t.element[e.index()]] = 1e9;
                }
            }
            capacity[hold] = 1e9;
            let mut torque = vec![0.0; net.body_count()];
            if let Node::Body(i) = input {
                torque[i] = 1.0;
            }
            let pairs = vec![0.0; net.torque_pairs.len()];
            let inputs = StepInputs {
                torque: &torque,
                driven_speed: &[],
                capacity: &capacity,
                static_capacity: &capacity,
                pair_torque: &pairs,
            };
            let mut ws = Workspace::default();
            let mut result = StepResult::default();
            solver::evaluate(&net, &mut state, &inputs, 1e-3, &mut ws, &mut result);
            for e in Element::ALL {
                table[g][e.index()] = result.friction_torque[t.element[e.index()]];
            }
        }
        table
    }

    /// Members, constraints, elements and loss pairs, without the derived tables.
    fn assemble(net: &mut Network, input: Node, output: Node, p: &GearTrainParams) -> GearTrain {
        let c1 = net.body(p.pgs1_carrier_inertia);
        let cr = net.body(p.ravigneaux_carrier_inertia);
        let ss = net.body(p.small_sun_inertia);
        let sl = net.body(p.large_sun_inertia);
        let first_row = net.constraints.len();
        net.planetary(
            Node::Ground,
            input,
            c1,
            p.pgs1_ring_teeth / p.pgs1_sun_teeth,
        );
        net.double_pinion_planetary(ss, output, cr, p.ring_teeth / p.small_sun_teeth);
        net.planetary(sl, output, cr, p.ring_teeth / p.large_sun_teeth);
        // Element sides (first → second member) as in the spec's element table.
        let element = [
            net.friction(input, cr, p.drag[0]),
            net.friction(c1, ss, p.drag[1]),
            net.friction(c1, sl, p.drag[2]),
            net.friction(sl, Node::Ground, p.drag[3]),
            net.friction(cr, Node::Ground, p.drag[4]),
        ];
        // Mesh losses act between each sun and its carrier (the rolling motion of the mesh).
        let loss_pairs = [
            net.torque_pair(c1, Node::Ground),
            net.torque_pair(cr, ss),
            net.torque_pair(cr, sl),
        ];
        GearTrain {
            input,
            output,
            pgs1_carrier: c1,
            ravigneaux_carrier: cr,
            small_sun: ss,
            large_sun: sl,
            element,
            rows: [first_row, first_row + 1, first_row + 2],
            loss_pairs,
            efficiency: [
                p.pgs1_efficiency,
                p.ravigneaux_efficiency,
                p.ravigneaux_efficiency,
            ],
            torque_factors: [[0.0; 5]; 7],
            ratios: [0.0; 7],
            immobile: [false; 32],
        }
    }

    /// For each set of elements: can the gear train still turn with all of them locked?
    /// (Only the gear train's own constraints and elements count, not the rest of `net`.)
    fn mobility(&self, net: &Network) -> [bool; 32] {
        let mut out = [false; 32];
        for (mask, o) in out.iter_mut().enumerate() {
            let mut locked = vec![false; net.frictions.len()];
            for e in Element::ALL {
                if mask & (1 << e.index()) != 0 {
                    locked[self.element[e.index()]] = true;
                }
            }
            // A sub-network holding just the gear train's rows and elements.
            let mut sub = Network {
                inertias: net.inertias.clone(),
                ..Network::default()
            };
            for &r in &self.rows {
                sub.constraints.push(net.constraints[r].clone());
            }
            let mut sub_locked = Vec::new();
            for e in Element::ALL {
                let f = net.frictions[self.element[e.index()]];
                sub.frictions.push(f);
                sub_locked.push(locked[self.element[e.index()]]);
            }
            let members = [
                self.input,
                self.output,
                self.pgs1_carrier,
                self.ravigneaux_carrier,
                self.small_sun,
                self.large_sun,
            ];
            // The gear train's own degrees of freedom: all bodies minus those outside it.
            let outside = net.body_count() - members.len();
            let dof = operators::degrees_of_freedom(&sub, &sub_locked) - outside;
            *o = dof == 0;
        }
        out
    }

    /// Mesh-loss torques for the three loss pairs from the constraint reactions of the last
    /// step (one step of lag) and the current speeds: the loss opposes the rolling motion of
    /// each sun relative to its carrier, with magnitude (1 − η)·|T_sun|.
    pub fn mesh_loss_torques(&self, reactions: &[f64], omega: &[f64], out: &mut [f64; 3]) {
        let speed = |n: Node| match n {
            Node::Body(i) => omega[i],
            _ => 0.0,
        };
        let rel = [
            0.0 - speed(self.pgs1_carrier),
            speed(self.small_sun) - speed(self.ravigneaux_carrier),
            speed(self.large_sun) - speed(self.ravigneaux_carrier),
        ];
        for k in 0..3 {
            out[k] = mesh_loss_torque(self.efficiency[k], reactions[self.rows[k]], rel[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compile_time_table_finds_the_one_locked_driving_gear() {
        for mask in 0u8..32 {
            let matching: Vec<Gear> = Gear::DRIVING
                .iter()
                .copied()
                .filter(|g| g.elements() & mask == g.elements())
                .collect();
            let expected = (matching.len() == 1).then(|| matching[0]);
            assert_eq!(
                Gear::driving_gear_locked_by(mask),
                expected,
                "mask {mask:05b}"
            );
        }
        // C1 + C2 lock 4th; C1 + C2 + C3 (the input lock) match 3rd, 4th and 5th: none alone.
        assert_eq!(
            Gear::driving_gear_locked_by(0b00011),
            Some(Gear::Forward(4))
        );
        assert_eq!(Gear::driving_gear_locked_by(0b00111), None);
    }
}
