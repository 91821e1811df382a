//! The network's element ends as plain indices into one "slot" vector per quantity, so that the
//! solver's inner loops read speeds and accelerations and add torques without matching on
//! [`Node`] at every element of every step.
//!
//! Slot layout for a network of n bodies and d driven nodes: bodies 0..n, the ground at n,
//! driven nodes n+1..n+1+d. The ground's speed and acceleration slots hold 0.0, and so do the
//! driven nodes' acceleration slots; torques added to the ground and driven slots are ignored.
//! Reading 0.0 from a slot gives the same bits as the former `match` that returned 0.0, so the
//! arithmetic (and every result) is unchanged.

use super::network::{Network, Node};

/// Element ends of one network, as slot indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Slots {
    /// Bodies, driven nodes, frictions, couplings and torque pairs the indices were made for.
    shape: Option<[usize; 5]>,
    pub friction: Vec<(usize, usize)>,
    pub coupling: Vec<(usize, usize)>,
    pub pair: Vec<(usize, usize)>,
    /// Coupling ends at driven nodes, in coupling order (end `a` before `b`): (coupling,
    /// driven node, whether it is end `a`).
    pub driven_coupling_ends: Vec<(usize, usize, bool)>,
}

fn shape(net: &Network) -> [usize; 5] {
    [
        net.body_count(),
        net.driven_count,
        net.frictions.len(),
        net.couplings.len(),
        net.torque_pairs.len(),
    ]
}

impl Slots {
    /// Number of slots: bodies, the ground and the driven nodes.
    pub fn len(net: &Network) -> usize {
        net.body_count() + 1 + net.driven_count
    }

    /// Slot of a node.
    pub fn of(net: &Network, node: Node) -> usize {
        match node {
            Node::Body(i) => i,
            Node::Ground => net.body_count(),
            Node::Driven(j) => net.body_count() + 1 + j,
        }
    }

    /// Makes the indices for `net` unless they are already for a network of its shape. (A
    /// network does not change once built; the shape check guards a workspace moved to
    /// another one.)
    pub fn ensure(&mut self, net: &Network) {
        if self.shape == Some(shape(net)) {
            return;
        }
        let ends = |a: Node, b: Node| (Self::of(net, a), Self::of(net, b));
        *self = Slots {
            shape: Some(shape(net)),
            friction: net.frictions.iter().map(|f| ends(f.a, f.b)).collect(),
            coupling: net.couplings.iter().map(|c| ends(c.a, c.b)).collect(),
            pair: net.torque_pairs.iter().map(|&(a, b)| ends(a, b)).collect(),
            driven_coupling_ends: net
                .couplings
                .iter()
                .enumerate()
                .flat_map(|(k, c)| {
                    let at = |node: Node, at_a: bool| match node {
                        Node::Driven(j) => Some((k, j, at_a)),
                        _ => None,
                    };
                    [at(c.a, true), at(c.b, false)]
                })
                .flatten()
                .collect(),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_follow_the_layout() {
        let mut net = Network::new();
        let a = net.body(1.0);
        let b = net.body(2.0);
        let d = net.driven();
        net.friction(a, Node::Ground, 0.0);
        net.coupling(b, d, 1.0, 0.0);
        net.torque_pair(a, b);
        let mut s = Slots::default();
        s.ensure(&net);
        assert_eq!(Slots::len(&net), 4);
        assert_eq!(s.friction, vec![(0, 2)]);
        assert_eq!(s.coupling, vec![(1, 3)]);
        assert_eq!(s.pair, vec![(0, 1)]);
        assert_eq!(s.driven_coupling_ends, vec![(0, 0, false)]);
    }
}
