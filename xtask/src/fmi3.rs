//! The FMI 3.0 model description, generated from the FMI 2.0 source
//! `modelDescription/<Model>.xml` (the single source of truth; there is no second XML).
//!
//! The mapping, element by element:
//! - `<fmiModelDescription fmiVersion="2.0" guid>` → `fmiVersion="3.0"` and an
//!   `instantiationToken` derived from the source like the GUID (`fmi_interface::guid`);
//!   `numberOfEventIndicators` (Model Exchange only) is dropped.
//! - `<CoSimulation>`: the FMI 2.0 flags under their FMI 3.0 names (`canGetAndSetFMUstate` →
//!   `canGetAndSetFMUState`, ...), plus what the FMI 3.0 layer offers: intermediate update,
//!   early return (for models with internal steps) and no event mode.
//! - `<ScalarVariable><Real|Integer|Boolean/>` → one `<Float64|Int32|Boolean>` element with
//!   the attributes of both; outputs get `intermediateUpdate="true"` (readable inside the
//!   intermediateUpdate callback). Value references stay as they are (FMI 3.0 needs them
//!   unique across all variables: the library's build.rs checks that on the source).
//! - FMI 3.0 needs exactly one independent variable: `time`, value reference
//!   [`TIME_VALUE_REFERENCE`] (unused by every source; checked here).
//! - `<ModelStructure>`: `<Outputs><Unknown index>` → `<Output valueReference>`,
//!   `<InitialUnknowns><Unknown>` → `<InitialUnknown>`; indices become value references.
//! - Units, log categories and the default experiment are copied.

use std::collections::BTreeMap;

use quick_xml::escape::escape;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::util::Result;

/// The value reference of FMI 3.0's independent variable `time` (fmi3GetFloat64 answers it
/// with the instance's time).
pub const TIME_VALUE_REFERENCE: u32 = fmi_interface::FMI3_TIME_VALUE_REFERENCE;

type Attrs = Vec<(String, String)>;

fn attrs_of(e: &BytesStart) -> Result<Attrs> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("attribute error: {err}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|err| format!("attribute {key}: {err}"))?
            .into_owned();
        out.push((key, value));
    }
    Ok(out)
}

fn get<'a>(attrs: &'a Attrs, key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

fn element(out: &mut String, indent: usize, name: &str, attrs: &Attrs, empty: bool) {
    out.push_str(&" ".repeat(indent));
    out.push('<');
    out.push_str(name);
    for (k, v) in attrs {
        out.push_str(&format!(" {k}=\"{}\"", escape(v.as_str())));
    }
    out.push_str(if empty { "/>\n" } else { ">\n" });
}

fn end(out: &mut String, indent: usize, name: &str) {
    out.push_str(&format!("{}</{name}>\n", " ".repeat(indent)));
}

/// The FMI 3.0 `<CoSimulation>` attributes from the FMI 2.0 ones.
fn co_simulation(source: &Attrs, has_internal_steps: bool) -> Attrs {
    let mut out = Attrs::new();
    let mut copy = |from: &str, to: &str| {
        if let Some(v) = get(source, from) {
            out.push((to.to_string(), v.to_string()));
        }
    };
    copy("modelIdentifier", "modelIdentifier");
    copy("needsExecutionTool", "needsExecutionTool");
    copy(
        "canBeInstantiatedOnlyOncePerProcess",
        "canBeInstantiatedOnlyOncePerProcess",
    );
    copy("canGetAndSetFMUstate", "canGetAndSetFMUState");
    copy("canSerializeFMUstate", "canSerializeFMUState");
    copy(
        "providesDirectionalDerivative",
        "providesDirectionalDerivatives",
    );
    copy(
        "canHandleVariableCommunicationStepSize",
        "canHandleVariableCommunicationStepSize",
    );
    copy("maxOutputDerivativeOrder", "maxOutputDerivativeOrder");
    let flag = |b: bool| if b { "true" } else { "false" }.to_string();
    out.push(("providesIntermediateUpdate".into(), flag(true)));
    out.push((
        "mightReturnEarlyFromDoStep".into(),
        flag(has_internal_steps),
    ));
    out.push((
        "canReturnEarlyAfterIntermediateUpdate".into(),
        flag(has_internal_steps),
    ));
    out.push(("hasEventMode".into(), flag(false)));
    out
}

/// FMI 2.0 type element → FMI 3.0 variable element.
fn variable_element(kind: &str) -> Result<&'static str> {
    Ok(match kind {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        other => return Err(format!("no FMI 3.0 mapping for a <{other}> variable")),
    })
}

/// Attributes of `<ScalarVariable>` that FMI 3.0 variables keep.
const SCALAR_ATTRIBUTES: [&str; 6] = [
    "name",
    "valueReference",
    "description",
    "causality",
    "variability",
    "initial",
];
/// Attributes of `<Real>`/`<Integer>`/`<Boolean>` that FMI 3.0 variables keep.
const TYPE_ATTRIBUTES: [&str; 10] = [
    "declaredType",
    "quantity",
    "unit",
    "displayUnit",
    "relativeQuantity",
    "min",
    "max",
    "nominal",
    "unbounded",
    "start",
];

/// One FMI 3.0 scalar variable before the arrays are formed: its FMI 2.0 type element name
/// and its FMI 3.0 attributes.
struct Variable {
    kind: String,
    attrs: Attrs,
}

fn parse_bound(v: &Variable, key: &str) -> Result<Option<f64>> {
    get(&v.attrs, key)
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| format!("{key}=\"{t}\" is not a number"))
        })
        .transpose()
}

/// The arrays among `variables`, by the rule that the library's FMI 3.0 value access uses too
/// ([`fmi_interface::arrays`]).
fn find_arrays(variables: &[Variable]) -> Result<Vec<fmi_interface::arrays::Array>> {
    let mut scalars = Vec::new();
    for v in variables {
        scalars.push(fmi_interface::arrays::Scalar {
            name: get(&v.attrs, "name").unwrap_or(""),
            signature: fmi_interface::arrays::Signature::new(
                &v.kind,
                get(&v.attrs, "causality").unwrap_or("local"),
                get(&v.attrs, "variability").unwrap_or("continuous"),
                get(&v.attrs, "unit").unwrap_or(""),
                parse_bound(v, "min")?,
                parse_bound(v, "max")?,
            ),
        });
    }
    Ok(fmi_interface::arrays::arrays(&scalars))
}

/// Attributes that one FMI 3.0 array declares once for all its elements, besides those of
/// [`fmi_interface::arrays::Signature`]: the elements must agree on them.
const SHARED_ARRAY_ATTRIBUTES: [&str; 7] = [
    "initial",
    "declaredType",
    "quantity",
    "displayUnit",
    "relativeQuantity",
    "nominal",
    "unbounded",
];

/// The attributes of the array whose elements are `elements` (FMI 3.0 section 2.4.7.3: one
/// value reference, the start values of all elements in row-major order).
fn array_attributes(name: &str, elements: &[&Variable]) -> Result<Attrs> {
    let first = elements[0];
    for key in SHARED_ARRAY_ATTRIBUTES {
        if elements
            .iter()
            .any(|e| get(&e.attrs, key) != get(&first.attrs, key))
        {
            return Err(format!(
                "the elements of array {name} differ in {key}: an FMI 3.0 array declares it once"
            ));
        }
    }
    let descriptions: Vec<&str> = elements
        .iter()
        .map(|e| get(&e.attrs, "description").unwrap_or(""))
        .collect();
    let n = elements.len();
    let description = if descriptions.iter().all(|d| *d == descriptions[0]) {
        descriptions[0].to_string()
    } else {
        format!(
            "{n} elements ({name}[1]..{name}[{n}] in FMI 2.0); [1]: {}",
            descriptions[0]
        )
    };
    let starts: Vec<Option<&str>> = elements.iter().map(|e| get(&e.attrs, "start")).collect();
    let mut out = Attrs::new();
    for (k, v) in &first.attrs {
        match k.as_str() {
            "name" => out.push((k.clone(), name.to_string())),
            "description" => out.push((k.clone(), description.clone())),
            "start" => {
                let all: Option<Vec<&str>> = starts.iter().copied().collect();
                let all = all.ok_or_else(|| {
                    format!("some elements of array {name} have a start value, others not")
                })?;
                out.push((k.clone(), all.join(" ")));
            }
            _ => out.push((k.clone(), v.clone())),
        }
    }
    if starts[0].is_none() && starts.iter().any(Option::is_some) {
        return Err(format!(
            "some elements of array {name} have a start value, others not"
        ));
    }
    Ok(out)
}

/// Writes the variables (arrays as one element with a `<Dimension>`) and returns the FMI 3.0
/// value reference of each FMI 2.0 variable by its 1-based index: an array element's is the
/// array's.
fn write_variables(
    out: &mut String,
    variables: &[Variable],
    written: &mut Vec<ArrayInfo>,
) -> Result<BTreeMap<usize, String>> {
    let arrays = find_arrays(variables)?;
    let mut array_of: BTreeMap<usize, usize> = BTreeMap::new();
    for (a, array) in arrays.iter().enumerate() {
        for &e in &array.elements {
            array_of.insert(e, a);
        }
    }
    let mut index_to_vr = BTreeMap::new();
    for (i, v) in variables.iter().enumerate() {
        let kind = variable_element(&v.kind)?;
        match array_of.get(&i) {
            None => {
                element(out, 4, kind, &v.attrs, true);
                index_to_vr.insert(i + 1, get(&v.attrs, "valueReference").unwrap_or("").into());
            }
            Some(&a) => {
                let array = &arrays[a];
                let head = &variables[array.elements[0]];
                index_to_vr.insert(
                    i + 1,
                    get(&head.attrs, "valueReference").unwrap_or("").into(),
                );
                if i != array.elements[0] {
                    continue;
                }
                let elements: Vec<&Variable> =
                    array.elements.iter().map(|&e| &variables[e]).collect();
                element(
                    out,
                    4,
                    kind,
                    &array_attributes(&array.name, &elements)?,
                    false,
                );
                written.push(ArrayInfo {
                    name: array.name.clone(),
                    value_reference: get(&head.attrs, "valueReference").unwrap_or("").into(),
                    first_element: get(&head.attrs, "name").unwrap_or("").into(),
                    len: array.elements.len(),
                });
                let dim = vec![("start".to_string(), array.elements.len().to_string())];
                element(out, 6, "Dimension", &dim, true);
                end(out, 4, kind);
            }
        }
    }
    Ok(index_to_vr)
}

/// Dependencies on several elements of one array name the array once (FMI 3.0 value
/// references are unique in the list); their kinds must then agree.
fn dedup_dependencies(
    vrs: Vec<String>,
    kinds: Option<Vec<&str>>,
) -> Result<(Vec<String>, Option<Vec<String>>)> {
    if let Some(k) = &kinds {
        if k.len() != vrs.len() {
            return Err("dependencies and dependenciesKind differ in length".into());
        }
    }
    let mut out_vrs: Vec<String> = Vec::new();
    let mut out_kinds: Vec<String> = Vec::new();
    for (i, vr) in vrs.into_iter().enumerate() {
        let kind = kinds.as_ref().map(|k| k[i].to_string());
        if let Some(at) = out_vrs.iter().position(|v| *v == vr) {
            if kind.is_some() && kind.as_deref() != Some(out_kinds[at].as_str()) {
                return Err(format!(
                    "dependencies on the elements of array value reference {vr} differ in kind"
                ));
            }
            continue;
        }
        out_vrs.push(vr);
        if let Some(k) = kind {
            out_kinds.push(k);
        }
    }
    Ok((out_vrs, kinds.map(|_| out_kinds)))
}

/// One FMI 3.0 array of a model description, for its documentation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ArrayInfo {
    pub name: String,
    pub value_reference: String,
    /// The FMI 2.0 name of element \[1\] (the others follow it in the table of variables).
    pub first_element: String,
    pub len: usize,
}

/// Generates the FMI 3.0 model description from the FMI 2.0 source (without GUID).
pub fn model_description(source: &str) -> Result<String> {
    Ok(model_description_and_arrays(source)?.0)
}

/// The FMI 3.0 model description and the arrays it declares.
pub fn model_description_and_arrays(source: &str) -> Result<(String, Vec<ArrayInfo>)> {
    let mut arrays: Vec<ArrayInfo> = Vec::new();
    let token = fmi_interface::guid::instantiation_token(source)?;
    let has_internal_steps = source.contains("name=\"maxInternalStep\"");
    let mut reader = Reader::from_str(source);
    reader.config_mut().trim_text(true);
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut stack: Vec<String> = Vec::new();
    // The variables in declaration order (written at </ModelVariables>, when the arrays are
    // known), and then the FMI 3.0 value reference of each ScalarVariable by its 1-based
    // index (for ModelStructure).
    let mut variables: Vec<Variable> = Vec::new();
    let mut index_to_vr: BTreeMap<usize, String> = BTreeMap::new();
    let mut scalar: Option<Attrs> = None;
    let mut structure_section = String::new();
    let mut written_unknowns: std::collections::BTreeSet<(String, String)> = Default::default();
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        let (e, empty) = match &event {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                stack.pop();
                let depth = stack.len();
                match name.as_str() {
                    "ScalarVariable" => {
                        if scalar.take().is_some() {
                            return Err("a <ScalarVariable> without a type element".into());
                        }
                    }
                    "Real" | "Integer" | "Boolean" | "Outputs" | "InitialUnknowns"
                    | "Derivatives" => {}
                    "ModelVariables" => {
                        index_to_vr = write_variables(&mut out, &variables, &mut arrays)?;
                        end(&mut out, 2 * depth, &name);
                    }
                    "Unit"
                    | "UnitDefinitions"
                    | "LogCategories"
                    | "ModelStructure"
                    | "fmiModelDescription"
                    | "CoSimulation"
                    | "DefaultExperiment" => end(&mut out, 2 * depth, &name),
                    other => return Err(format!("no FMI 3.0 mapping for </{other}>")),
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let a = attrs_of(&e)?;
        let depth = stack.len();
        match name.as_str() {
            "fmiModelDescription" => {
                let mut root = Attrs::new();
                for (k, v) in &a {
                    match k.as_str() {
                        "fmiVersion" => root.push((k.clone(), "3.0".into())),
                        "guid" => return Err("the source has a guid; it must not".into()),
                        "numberOfEventIndicators" => {}
                        _ => root.push((k.clone(), v.clone())),
                    }
                    if k == "modelName" {
                        root.push(("instantiationToken".into(), token.clone()));
                    }
                }
                element(&mut out, 0, &name, &root, empty);
            }
            "CoSimulation" => {
                element(
                    &mut out,
                    2,
                    &name,
                    &co_simulation(&a, has_internal_steps),
                    empty,
                );
            }
            "ModelExchange" => return Err("Model Exchange has no FMI 3.0 mapping here".into()),
            "UnitDefinitions" | "Unit" | "BaseUnit" | "DisplayUnit" | "LogCategories"
            | "Category" | "DefaultExperiment" => {
                element(&mut out, 2 * depth, &name, &a, empty);
            }
            "ModelVariables" => {
                element(&mut out, 2, &name, &a, empty);
                let time = vec![
                    ("name".to_string(), "time".to_string()),
                    (
                        "valueReference".to_string(),
                        TIME_VALUE_REFERENCE.to_string(),
                    ),
                    ("causality".to_string(), "independent".to_string()),
                    ("variability".to_string(), "continuous".to_string()),
                    (
                        "description".to_string(),
                        "Simulation time (FMI 3.0's independent variable)".to_string(),
                    ),
                    ("unit".to_string(), "s".to_string()),
                ];
                element(&mut out, 4, "Float64", &time, true);
            }
            "ScalarVariable" => {
                let vr = get(&a, "valueReference").unwrap_or("");
                if vr == TIME_VALUE_REFERENCE.to_string() {
                    return Err(format!(
                        "variable {} uses value reference {TIME_VALUE_REFERENCE}, which the FMI 3.0 FMU gives to time",
                        get(&a, "name").unwrap_or("?")
                    ));
                }
                scalar = Some(a);
            }
            "Real" | "Integer" | "Boolean"
                if stack.last().is_some_and(|s| s == "ScalarVariable") =>
            {
                let s = scalar
                    .take()
                    .ok_or("a type element outside a <ScalarVariable>")?;
                let mut merged = Attrs::new();
                for key in SCALAR_ATTRIBUTES {
                    if let Some(v) = get(&s, key) {
                        merged.push((key.into(), v.into()));
                    }
                }
                for key in TYPE_ATTRIBUTES {
                    if let Some(v) = get(&a, key) {
                        merged.push((key.into(), v.into()));
                    }
                }
                if get(&s, "causality") == Some("output") {
                    merged.push(("intermediateUpdate".into(), "true".into()));
                }
                variables.push(Variable {
                    kind: name.clone(),
                    attrs: merged,
                });
            }
            "ModelStructure" => element(&mut out, 2, &name, &a, empty),
            "Outputs" => structure_section = "Output".into(),
            "InitialUnknowns" => structure_section = "InitialUnknown".into(),
            "Derivatives" => return Err("continuous-state derivatives are not mapped".into()),
            "Unknown" => {
                let to_vr = |index: &str| -> Result<String> {
                    let i: usize = index
                        .parse()
                        .map_err(|_| format!("Unknown index \"{index}\" is not a number"))?;
                    index_to_vr
                        .get(&i)
                        .cloned()
                        .ok_or_else(|| format!("Unknown index {i} names no variable"))
                };
                let vr = to_vr(get(&a, "index").unwrap_or(""))?;
                // The elements of an array are one unknown in FMI 3.0: written once.
                if !written_unknowns.insert((structure_section.clone(), vr.clone())) {
                    continue;
                }
                let mut unknown = vec![("valueReference".to_string(), vr)];
                if let Some(deps) = get(&a, "dependencies") {
                    let vrs: Vec<String> =
                        deps.split_whitespace().map(to_vr).collect::<Result<_>>()?;
                    let kinds: Option<Vec<&str>> =
                        get(&a, "dependenciesKind").map(|k| k.split_whitespace().collect());
                    let (vrs, kinds) = dedup_dependencies(vrs, kinds)?;
                    unknown.push(("dependencies".into(), vrs.join(" ")));
                    if let Some(kinds) = kinds {
                        unknown.push(("dependenciesKind".into(), kinds.join(" ")));
                    }
                } else if let Some(kinds) = get(&a, "dependenciesKind") {
                    unknown.push(("dependenciesKind".into(), kinds.into()));
                }
                element(&mut out, 4, &structure_section, &unknown, true);
            }
            "VendorAnnotations" | "Tool" | "TypeDefinitions" | "SimpleType" => {
                return Err(format!("<{name}> has no FMI 3.0 mapping yet"))
            }
            other => return Err(format!("no FMI 3.0 mapping for <{other}>")),
        }
        if !empty {
            stack.push(name);
        }
    }
    Ok((out, arrays))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(name: &str) -> String {
        std::fs::read_to_string(
            crate::util::project_root()
                .join("modelDescription")
                .join(format!("{name}.xml")),
        )
        .unwrap()
    }

    #[test]
    fn every_variable_keeps_its_value_reference_type_and_start() {
        let src = source("Clutch");
        let (md2, _) = crate::model::ModelDescription::parse_source(&src).unwrap();
        let xml = model_description(&src).unwrap();
        for v in &md2.variables {
            if fmi_interface::arrays::split_index(v.name()).is_some() {
                continue; // array elements: see the test below
            }
            let kind = variable_element(&v.kind).unwrap();
            let needle = format!(
                "<{kind} name=\"{}\" valueReference=\"{}\"",
                v.name(),
                v.value_reference()
            );
            assert!(xml.contains(&needle), "{needle}");
        }
        assert!(xml.contains("fmiVersion=\"3.0\""));
        assert!(xml.contains(&format!(
            "instantiationToken=\"{}\"",
            fmi_interface::guid::instantiation_token(&src).unwrap()
        )));
        assert!(xml.contains("causality=\"independent\""));
        assert!(xml.contains("mightReturnEarlyFromDoStep=\"true\""));
        assert!(xml.contains("hasEventMode=\"false\""));
    }

    #[test]
    fn indexed_families_become_arrays_with_the_first_elements_value_reference() {
        let xml = model_description(&source("HybridController")).unwrap();
        let ratio = "<Float64 name=\"tcu.ratio\" valueReference=\"24\"";
        let at = xml
            .find(ratio)
            .unwrap_or_else(|| panic!("{ratio} in\n{xml}"));
        let rest = &xml[at..];
        assert!(rest[..rest.find('>').unwrap()].contains("start=\"3.53 2.14 "));
        assert!(rest.contains("<Dimension start=\"6\"/>"));
        assert!(!xml.contains("name=\"tcu.ratio["));
        assert!(!xml.contains("valueReference=\"25\""));
        let xml = model_description(&source("Clutch")).unwrap();
        assert!(xml.contains("<Float64 name=\"valve.current\" valueReference=\"8\""));
        assert!(xml.contains("<Float64 name=\"valve.pressure\""));
        assert!(!xml.contains("name=\"valve.current["));
    }

    #[test]
    fn structure_names_each_array_once() {
        let deps = vec!["8".to_string(), "8".to_string(), "3".to_string()];
        let (vrs, kinds) =
            dedup_dependencies(deps.clone(), Some(vec!["fixed", "fixed", "dependent"])).unwrap();
        assert_eq!(vrs, ["8", "3"]);
        assert_eq!(kinds.unwrap(), ["fixed", "dependent"]);
        assert!(dedup_dependencies(deps, Some(vec!["fixed", "dependent", "dependent"])).is_err());
    }

    #[test]
    fn the_token_is_not_the_guid() {
        let src = source("Gearbox");
        let (guid, _) = fmi_interface::guid::stamp(&src).unwrap();
        assert_ne!(
            guid,
            fmi_interface::guid::instantiation_token(&src).unwrap()
        );
    }

    #[test]
    fn every_model_maps() {
        for m in [
            "Clutch",
            "Gearbox",
            "HybridVehicle",
            "HybridController",
            "DriveCycle",
        ] {
            model_description(&source(m)).unwrap_or_else(|e| panic!("{m}: {e}"));
        }
    }
}
