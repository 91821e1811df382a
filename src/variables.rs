//! Types of the variable tables that `build.rs` generates from `modelDescription/<Model>.xml`.
//!
//! The XML is the single source of truth: every model refers to its variables only through the
//! generated constants (`RealVar`, `IntegerVar`, `BooleanVar`), so renaming or removing a
//! variable in the XML without changing the code fails the build.

use crate::number_text::Num;
use serde::{Deserialize, Serialize};

/// Index of a Real variable in [`Values::reals`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RealVar(pub usize);
/// Index of an Integer variable in [`Values::integers`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IntegerVar(pub usize);
/// Index of a Boolean variable in [`Values::booleans`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BooleanVar(pub usize);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// Start value as declared in the XML.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One `ScalarVariable` of a model description.
#[derive(Debug, Clone, Copy)]
pub struct VariableInfo {
    pub name: &'static str,
    pub value_reference: u32,
    pub var_type: VarType,
    /// Index into the value array of its type.
    pub index: usize,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: &'static str,
    pub description: &'static str,
}

impl VariableInfo {
    /// The allowed range as text, e.g. `[0, 2] A`.
    pub fn range_text(&self) -> String {
        let lo = self.min.map_or("-inf".to_string(), |v| Num(v).to_string());
        let hi = self.max.map_or("inf".to_string(), |v| Num(v).to_string());
        if self.unit.is_empty() {
            format!("[{lo}, {hi}]")
        } else {
            format!("[{lo}, {hi}] {}", self.unit)
        }
    }

    /// Whether `value` lies within `[min, max]`.
    pub fn in_range(&self, value: f64) -> bool {
        self.min.is_none_or(|lo| value >= lo) && self.max.is_none_or(|hi| value <= hi)
    }
}

/// Everything the FMI layer needs to know about a model's variables.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub guid: &'static str,
    /// The FMI 3.0 instantiationToken, derived from the same source description as the GUID.
    pub instantiation_token: &'static str,
    pub version: &'static str,
    pub variables: &'static [VariableInfo],
    /// For each value reference, the position in `variables`, or `u32::MAX`.
    pub by_value_reference: &'static [u32],
    pub log_categories: &'static [&'static str],
    pub n_real: usize,
    pub n_integer: usize,
    pub n_boolean: usize,
}

impl ModelInfo {
    /// The variable with value reference `vr`, if there is one.
    pub fn variable(&self, vr: u32) -> Option<&'static VariableInfo> {
        let pos = *self.by_value_reference.get(vr as usize)?;
        self.variables.get(pos as usize)
    }

    /// The variable with name `name` (linear search: for set-up code, not the step loop).
    pub fn variable_by_name(&self, name: &str) -> Option<&'static VariableInfo> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// The current values of all variables of one instance, indexed as in [`VariableInfo::index`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
}

impl Values {
    /// All variables at their start values (zero / false where the XML gives none).
    pub fn from_start(info: &ModelInfo) -> Self {
        let mut values = Values {
            reals: vec![0.0; info.n_real],
            integers: vec![0; info.n_integer],
            booleans: vec![false; info.n_boolean],
        };
        for v in info.variables {
            match v.start {
                Start::Real(x) => values.reals[v.index] = x,
                Start::Integer(x) => values.integers[v.index] = x,
                Start::Boolean(x) => values.booleans[v.index] = x,
                Start::None => {}
            }
        }
        values
    }

    #[inline]
    pub fn real(&self, var: RealVar) -> f64 {
        self.reals[var.0]
    }
    #[inline]
    pub fn set_real(&mut self, var: RealVar, value: f64) {
        self.reals[var.0] = value;
    }
    #[inline]
    pub fn integer(&self, var: IntegerVar) -> i32 {
        self.integers[var.0]
    }
    #[inline]
    pub fn set_integer(&mut self, var: IntegerVar, value: i32) {
        self.integers[var.0] = value;
    }
    #[inline]
    pub fn boolean(&self, var: BooleanVar) -> bool {
        self.booleans[var.0]
    }
    #[inline]
    pub fn set_boolean(&mut self, var: BooleanVar, value: bool) {
        self.booleans[var.0] = value;
    }
}
