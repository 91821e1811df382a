//! The FMI 3.0 arrays of a model: which scalars of its variable table one FMI 3.0 array value
//! reference stands for. Derived at instantiation from the generated variable table by the
//! same rule the FMI 3.0 model description is written with ([`fmi_interface::arrays`]), so the
//! two cannot drift; the FMI 2.0 layer does not use it.

use std::collections::HashMap;

use fmi_interface::arrays::{Scalar, Signature};

use crate::variables::ModelInfo;

/// What a value reference is in FMI 3.0, if an array is involved.
#[derive(Debug, Clone)]
enum Role {
    /// The array's own value reference (that of its element \[1\]): the scalars' value
    /// references of its elements, in row-major order.
    Array(Vec<u32>),
    /// Element `k` (1-based) of the array `name` whose value reference is `array`: this value
    /// reference does not exist in FMI 3.0.
    Element { name: String, array: u32, k: usize },
}

#[derive(Debug, Clone, Default)]
pub struct ArrayTable {
    roles: HashMap<u32, Role>,
}

impl ArrayTable {
    pub fn of(info: &ModelInfo) -> Self {
        let scalars: Vec<Scalar> = info
            .variables
            .iter()
            .map(|v| Scalar {
                name: v.name,
                signature: Signature::new(
                    &format!("{:?}", v.var_type),
                    &format!("{:?}", v.causality),
                    &format!("{:?}", v.variability),
                    v.unit,
                    v.min,
                    v.max,
                ),
            })
            .collect();
        let mut roles = HashMap::new();
        for array in fmi_interface::arrays::arrays(&scalars) {
            let vrs: Vec<u32> = array
                .elements
                .iter()
                .map(|&e| info.variables[e].value_reference)
                .collect();
            for (k, vr) in vrs.iter().enumerate().skip(1) {
                roles.insert(
                    *vr,
                    Role::Element {
                        name: array.name.clone(),
                        array: vrs[0],
                        k: k + 1,
                    },
                );
            }
            roles.insert(vrs[0], Role::Array(vrs));
        }
        ArrayTable { roles }
    }

    /// The scalars' value references that FMI 3.0 value references `vr` stand for, in the
    /// order their values are serialized (FMI 3.0: by value reference, each array row-major).
    pub fn expand(&self, vr: &[u32]) -> Result<Vec<u32>, String> {
        let mut out = Vec::with_capacity(vr.len());
        for r in vr {
            match self.roles.get(r) {
                None => out.push(*r),
                Some(Role::Array(elements)) => out.extend_from_slice(elements),
                Some(Role::Element { name, array, k }) => {
                    return Err(format!(
                        "unknown value reference {r}: in FMI 3.0 it is element [{k}] of the array {name} (value reference {array}), which is read and set whole"
                    ))
                }
            }
        }
        Ok(out)
    }

    /// The number of elements of the array with value reference `vr` (1 for a scalar).
    pub fn len_of(&self, vr: u32) -> usize {
        match self.roles.get(&vr) {
            Some(Role::Array(elements)) => elements.len(),
            _ => 1,
        }
    }
}
