//! Which FMI 2.0 scalars become one FMI 3.0 array variable. Written once here so that the
//! FMI 3.0 model description (`cargo xtask`) and the library's FMI 3.0 value access agree.
//!
//! The rule: scalars named `base[1]`, `base[2]`, ... `base[n]` (n ≥ 2), declared in that
//! order with nothing else between the first and the last index, all of the same type,
//! causality, variability, unit, min and max, form the one-dimensional array `base` with
//! `n` elements. Its value reference is that of `base[1]`; the value references of
//! `base[2]`..`base[n]` do not exist in FMI 3.0.

/// What must be equal for scalars to share an array (case-insensitive names).
#[derive(Debug, Clone, PartialEq)]
pub struct Signature {
    pub kind: String,
    pub causality: String,
    pub variability: String,
    pub unit: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Signature {
    pub fn new(
        kind: &str,
        causality: &str,
        variability: &str,
        unit: &str,
        min: Option<f64>,
        max: Option<f64>,
    ) -> Self {
        Signature {
            kind: kind.to_ascii_lowercase(),
            causality: causality.to_ascii_lowercase(),
            variability: variability.to_ascii_lowercase(),
            unit: unit.to_string(),
            min,
            max,
        }
    }
}

/// One scalar of a model description, in declaration order.
#[derive(Debug, Clone)]
pub struct Scalar<'a> {
    pub name: &'a str,
    pub signature: Signature,
}

/// One FMI 3.0 array: its name and its elements (positions in the scalar list, element
/// order = row-major order).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Array {
    pub name: String,
    pub elements: Vec<usize>,
}

/// `base[k]` → (`base`, k) for k ≥ 1.
pub fn split_index(name: &str) -> Option<(&str, usize)> {
    let inner = name.strip_suffix(']')?;
    let open = inner.rfind('[')?;
    let k: usize = inner[open + 1..].parse().ok()?;
    (open > 0 && k >= 1).then_some((&inner[..open], k))
}

/// The arrays of a model description's scalars (in declaration order of their first element).
pub fn arrays(scalars: &[Scalar]) -> Vec<Array> {
    let mut out: Vec<Array> = Vec::new();
    let mut i = 0;
    while i < scalars.len() {
        let Some((base, 1)) = split_index(scalars[i].name) else {
            i += 1;
            continue;
        };
        let mut j = i + 1;
        while j < scalars.len()
            && split_index(scalars[j].name) == Some((base, j - i + 1))
            && scalars[j].signature == scalars[i].signature
        {
            j += 1;
        }
        let clashes = scalars.iter().any(|s| s.name == base)
            || scalars[j..]
                .iter()
                .any(|s| split_index(s.name).is_some_and(|(b, _)| b == base));
        if j - i >= 2 && !clashes {
            out.push(Array {
                name: base.to_string(),
                elements: (i..j).collect(),
            });
        }
        i = j;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s<'a>(name: &'a str, unit: &str) -> Scalar<'a> {
        Scalar {
            name,
            signature: Signature::new("Real", "parameter", "fixed", unit, None, None),
        }
    }

    #[test]
    fn consecutive_equal_elements_form_an_array() {
        let v = [
            s("x", "A"),
            s("t[1]", "A"),
            s("t[2]", "A"),
            s("t[3]", "A"),
            s("y", "A"),
        ];
        assert_eq!(
            arrays(&v),
            vec![Array {
                name: "t".into(),
                elements: vec![1, 2, 3]
            }]
        );
    }

    #[test]
    fn gaps_other_units_single_elements_and_stray_elements_stay_scalar() {
        assert!(arrays(&[s("t[1]", "A"), s("t[3]", "A")]).is_empty());
        assert!(arrays(&[s("t[1]", "A"), s("t[2]", "bar")]).is_empty());
        assert!(arrays(&[s("t[1]", "A")]).is_empty());
        assert!(arrays(&[s("t[1]", "A"), s("t[2]", "A"), s("u", "A"), s("t[3]", "A")]).is_empty());
        assert!(arrays(&[s("t[0]", "A"), s("t[1]", "A")]).is_empty());
        assert_eq!(split_index("a.b[12]"), Some(("a.b", 12)));
        assert_eq!(split_index("lastShiftEnergyC1"), None);
    }
}
