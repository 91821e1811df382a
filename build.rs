//! Reads every `modelDescription/<Model>.xml` (the single source of truth of a model's
//! variables), checks it for consistency, and writes `$OUT_DIR/<model>_variables.rs` with the
//! variable table and one typed constant per variable. Code that names a variable the XML does
//! not declare fails to compile; an XML whose ModelStructure disagrees with its variables fails
//! the build.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;

#[derive(Debug, Default, Clone)]
struct Var {
    name: String,
    vr: u32,
    description: String,
    causality: String,
    variability: String,
    initial: String,
    vtype: String,
    unit: String,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
}

#[derive(Debug, Default)]
struct Md {
    model_name: String,
    guid: String,
    /// The FMI 3.0 instantiationToken.
    token: String,
    version: String,
    model_identifier: String,
    units: HashSet<String>,
    display_units: HashSet<String>,
    categories: Vec<String>,
    vars: Vec<Var>,
    outputs: Vec<(usize, Option<Vec<usize>>)>,
    initial_unknowns: Vec<(usize, Option<Vec<usize>>)>,
    has_default_experiment: bool,
}

fn attrs(e: &BytesStart) -> BTreeMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("malformed XML attribute");
            let key = String::from_utf8(a.key.as_ref().to_vec()).expect("attribute name not UTF-8");
            let value = a
                .unescape_value()
                .expect("bad attribute value")
                .into_owned();
            (key, value)
        })
        .collect()
}

fn parse_deps(s: Option<&String>) -> Option<Vec<usize>> {
    s.map(|s| {
        s.split_whitespace()
            .map(|x| x.parse().expect("dependency index is not an integer"))
            .collect()
    })
}

fn parse(path: &Path) -> Md {
    let source = std::fs::read_to_string(path).expect("cannot read model description");
    // The GUID is derived from the content (the same function `cargo xtask dist` stamps the
    // packaged XML with), so the binary and the .fmu always agree.
    let (guid, text) =
        fmi_interface::guid::stamp(&source).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let token = fmi_interface::guid::instantiation_token(&source)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = Reader::from_str(&text);
    let mut md = Md::default();
    let mut section = String::new();
    let mut current: Option<Var> = None;
    let mut unit_name = String::new();
    loop {
        let event = reader
            .read_event()
            .unwrap_or_else(|e| panic!("{}: XML error: {e}", path.display()));
        let (e, is_empty) = match &event {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if name == "ScalarVariable" {
                    md.vars
                        .push(current.take().expect("unbalanced ScalarVariable"));
                }
                if matches!(name.as_str(), "Outputs" | "InitialUnknowns" | "Derivatives") {
                    section.clear();
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let a = attrs(&e);
        match name.as_str() {
            "fmiModelDescription" => {
                md.model_name = a["modelName"].clone();
                md.guid = a["guid"].clone();
                assert_eq!(md.guid, guid, "{}: derived GUID not found", path.display());
                md.token = token.clone();
                md.version = a.get("version").cloned().unwrap_or_default();
                assert_eq!(
                    a["fmiVersion"],
                    "2.0",
                    "{}: fmiVersion must be 2.0",
                    path.display()
                );
            }
            "CoSimulation" => md.model_identifier = a["modelIdentifier"].clone(),
            "ModelExchange" => panic!("{}: only co-simulation is supported", path.display()),
            "Unit" => {
                unit_name = a["name"].clone();
                md.units.insert(unit_name.clone());
            }
            "DisplayUnit" => {
                md.display_units
                    .insert(format!("{unit_name}\u{0}{}", a["name"]));
            }
            "Category" => md.categories.push(a["name"].clone()),
            "DefaultExperiment" => md.has_default_experiment = true,
            "ScalarVariable" => {
                current = Some(Var {
                    name: a["name"].clone(),
                    vr: a["valueReference"].parse().expect("valueReference not u32"),
                    description: a.get("description").cloned().unwrap_or_default(),
                    causality: a.get("causality").cloned().unwrap_or("local".into()),
                    variability: a.get("variability").cloned().unwrap_or("continuous".into()),
                    initial: a.get("initial").cloned().unwrap_or_default(),
                    ..Var::default()
                });
                assert!(
                    !is_empty,
                    "ScalarVariable {} has no type element",
                    a["name"]
                );
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" if current.is_some() => {
                let v = current.as_mut().unwrap();
                v.vtype = name.clone();
                v.unit = a.get("unit").cloned().unwrap_or_default();
                v.start = a.get("start").cloned();
                v.min = a.get("min").cloned();
                v.max = a.get("max").cloned();
                if let Some(d) = a.get("displayUnit") {
                    v.unit.push('\u{1}');
                    v.unit.push_str(d);
                }
            }
            "Outputs" | "InitialUnknowns" | "Derivatives" => section = name.clone(),
            "Unknown" => {
                let idx: usize = a["index"].parse().expect("Unknown index not an integer");
                let deps = parse_deps(a.get("dependencies"));
                match section.as_str() {
                    "Outputs" => md.outputs.push((idx, deps)),
                    "InitialUnknowns" => md.initial_unknowns.push((idx, deps)),
                    _ => panic!(
                        "{}: Unknown outside Outputs/InitialUnknowns",
                        path.display()
                    ),
                }
            }
            _ => {}
        }
    }
    md
}

/// Checks that the XML is complete and self-consistent; panics (fails the build) otherwise.
fn check(path: &Path, md: &mut Md) {
    let file = path.display().to_string();
    let fail = |msg: String| -> ! { panic!("{file}: {msg}") };
    if md.model_identifier.is_empty() {
        fail("no CoSimulation element".into());
    }
    if !md.has_default_experiment {
        fail("no DefaultExperiment".into());
    }
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in md.vars.iter_mut() {
        if !names.insert(v.name.clone()) {
            fail(format!("duplicate variable name {}", v.name));
        }
        if !vrs.insert(v.vr) {
            fail(format!("duplicate valueReference {} ({})", v.vr, v.name));
        }
        if v.description.trim().is_empty() {
            fail(format!("variable {} has no description", v.name));
        }
        let (unit, display) = match v.unit.split_once('\u{1}') {
            Some((u, d)) => (u.to_string(), Some(d.to_string())),
            None => (v.unit.clone(), None),
        };
        if v.vtype == "Real" {
            if unit.is_empty() {
                fail(format!("Real variable {} has no unit", v.name));
            }
            if !md.units.contains(&unit) {
                fail(format!("variable {} uses undefined unit {unit}", v.name));
            }
            if let Some(d) = display {
                if !md.display_units.contains(&format!("{unit}\u{0}{d}")) {
                    fail(format!(
                        "variable {} uses undefined display unit {d}",
                        v.name
                    ));
                }
            }
        }
        v.unit = unit;
        if !matches!(v.vtype.as_str(), "Real" | "Integer" | "Boolean") {
            fail(format!(
                "variable {}: type {} is not supported",
                v.name, v.vtype
            ));
        }
        let needs_start = matches!(v.causality.as_str(), "input" | "parameter");
        if needs_start && v.start.is_none() {
            fail(format!("{} {} needs a start value", v.causality, v.name));
        }
        if let (Some(s), "Real" | "Integer") = (&v.start, v.vtype.as_str()) {
            let s: f64 = s
                .parse()
                .unwrap_or_else(|_| fail(format!("bad start of {}", v.name)));
            let lo = v.min.as_ref().map(|x| x.parse::<f64>().unwrap());
            let hi = v.max.as_ref().map(|x| x.parse::<f64>().unwrap());
            if lo.is_some_and(|lo| s < lo) || hi.is_some_and(|hi| s > hi) {
                fail(format!("start of {} is outside [min, max]", v.name));
            }
        }
        if v.causality == "parameter" && !matches!(v.variability.as_str(), "fixed" | "tunable") {
            fail(format!("parameter {} must be fixed or tunable", v.name));
        }
        check_variability(v).unwrap_or_else(|e| fail(e));
    }
    // ModelStructure: Outputs lists exactly the outputs, in order.
    let outputs: Vec<usize> = (0..md.vars.len())
        .filter(|&i| md.vars[i].causality == "output")
        .map(|i| i + 1)
        .collect();
    let listed: Vec<usize> = md.outputs.iter().map(|o| o.0).collect();
    if outputs != listed {
        fail(format!(
            "ModelStructure/Outputs {listed:?} must list the outputs {outputs:?}"
        ));
    }
    let expected_initial: Vec<usize> = (0..md.vars.len())
        .filter(|&i| {
            let v = &md.vars[i];
            (v.causality == "output" && v.initial != "exact")
                || v.causality == "calculatedParameter"
        })
        .map(|i| i + 1)
        .collect();
    let listed: Vec<usize> = md.initial_unknowns.iter().map(|o| o.0).collect();
    if expected_initial != listed {
        fail(format!(
            "ModelStructure/InitialUnknowns {listed:?} must list {expected_initial:?}"
        ));
    }
    for (idx, deps) in md.outputs.iter().chain(md.initial_unknowns.iter()) {
        for d in deps.iter().flatten() {
            let Some(k) = md.vars.get(d - 1) else {
                fail(format!(
                    "dependency index {d} of unknown {idx} does not exist"
                ))
            };
            let known = k.causality == "input" || k.initial == "exact";
            if !known {
                fail(format!(
                    "unknown {idx} depends on {}, which is not a known",
                    k.name
                ));
            }
        }
    }
}

/// The variability rules of FMI 2.0 (section 2.2.7) that the FMI layer relies on: only Reals
/// are continuous, and only parameters are tunable (the FMI layer hands a tuned parameter to
/// the model; it has no path for tunable locals or calculated parameters).
fn check_variability(v: &Var) -> Result<(), String> {
    let allowed: &[&str] = match v.causality.as_str() {
        "parameter" => &["fixed", "tunable"],
        "calculatedParameter" => &["fixed"],
        "input" => &["discrete", "continuous"],
        "output" => &["constant", "discrete", "continuous"],
        "local" => &["constant", "fixed", "discrete", "continuous"],
        "independent" => &["continuous"],
        other => return Err(format!("variable {}: unknown causality {other}", v.name)),
    };
    if !allowed.contains(&v.variability.as_str()) {
        return Err(format!(
            "variable {}: causality {} cannot have variability {} (allowed: {})",
            v.name,
            v.causality,
            v.variability,
            allowed.join(", ")
        ));
    }
    if v.variability == "continuous" && v.vtype != "Real" {
        return Err(format!(
            "{} variable {} cannot be continuous (FMI 2.0: only Real variables are)",
            v.vtype, v.name
        ));
    }
    if v.variability == "tunable" && v.initial != "exact" {
        return Err(format!(
            "tunable parameter {} needs initial=\"exact\"",
            v.name
        ));
    }
    Ok(())
}

fn rust_ident(name: &str) -> String {
    let mut out = String::new();
    let mut last_us = true;
    let mut prev_lower = false;
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            if c.is_ascii_uppercase() && prev_lower && !last_us {
                out.push('_');
            }
            out.push(c.to_ascii_uppercase());
            last_us = false;
            prev_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
        } else {
            if !last_us {
                out.push('_');
            }
            last_us = true;
            prev_lower = false;
        }
    }
    while out.ends_with('_') {
        out.pop();
    }
    out
}

fn snake(name: &str) -> String {
    rust_ident(name).to_ascii_lowercase()
}

fn generate(md: &Md) -> String {
    let mut s = String::new();
    let mut counts = BTreeMap::new();
    let mut index = Vec::new();
    for v in &md.vars {
        let c = counts.entry(v.vtype.clone()).or_insert(0usize);
        index.push(*c);
        *c += 1;
    }
    let max_vr = md.vars.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
    let mut by_vr = vec![u32::MAX; max_vr + 1];
    for (i, v) in md.vars.iter().enumerate() {
        by_vr[v.vr as usize] = i as u32;
    }
    writeln!(
        s,
        "// Generated by build.rs from modelDescription/{}.xml. Do not edit.",
        md.model_name
    )
    .unwrap();
    writeln!(s, "#[allow(unused_imports)]\nuse crate::variables::*;\n").unwrap();
    writeln!(s, "pub const MODEL_NAME: &str = {:?};", md.model_name).unwrap();
    writeln!(
        s,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        md.model_identifier
    )
    .unwrap();
    writeln!(s, "pub const GUID: &str = {:?};", md.guid).unwrap();
    writeln!(s, "pub const INSTANTIATION_TOKEN: &str = {:?};\n", md.token).unwrap();
    writeln!(s, "static VARIABLES: [VariableInfo; {}] = [", md.vars.len()).unwrap();
    for (i, v) in md.vars.iter().enumerate() {
        let causality = match v.causality.as_str() {
            "parameter" => "Parameter",
            "calculatedParameter" => "CalculatedParameter",
            "input" => "Input",
            "output" => "Output",
            "local" => "Local",
            "independent" => "Independent",
            other => panic!("unknown causality {other}"),
        };
        let variability = match v.variability.as_str() {
            "constant" => "Constant",
            "fixed" => "Fixed",
            "tunable" => "Tunable",
            "discrete" => "Discrete",
            "continuous" => "Continuous",
            other => panic!("unknown variability {other}"),
        };
        let start = match (&v.start, v.vtype.as_str()) {
            (None, _) => "Start::None".to_string(),
            (Some(x), "Real") => format!("Start::Real({:?})", x.parse::<f64>().unwrap()),
            (Some(x), "Integer") => format!("Start::Integer({})", x.parse::<i32>().unwrap()),
            (Some(x), "Boolean") => format!("Start::Boolean({})", x == "true" || x == "1"),
            _ => unreachable!(),
        };
        let opt = |x: &Option<String>| match x {
            Some(x) => format!("Some({:?})", x.parse::<f64>().unwrap()),
            None => "None".into(),
        };
        writeln!(
            s,
            "    VariableInfo {{ name: {:?}, value_reference: {}, var_type: VarType::{}, index: {}, causality: Causality::{causality}, variability: Variability::{variability}, start: {start}, min: {}, max: {}, unit: {:?}, description: {:?} }},",
            v.name, v.vr, v.vtype, index[i], opt(&v.min), opt(&v.max), v.unit, v.description
        )
        .unwrap();
    }
    writeln!(s, "];\n").unwrap();
    writeln!(
        s,
        "static BY_VALUE_REFERENCE: [u32; {}] = {:?};\n",
        by_vr.len(),
        by_vr
    )
    .unwrap();
    writeln!(
        s,
        "static LOG_CATEGORIES: [&str; {}] = {:?};\n",
        md.categories.len(),
        md.categories
    )
    .unwrap();
    writeln!(
        s,
        "pub static INFO: ModelInfo = ModelInfo {{ model_name: MODEL_NAME, guid: GUID, instantiation_token: INSTANTIATION_TOKEN, version: {:?}, variables: &VARIABLES, by_value_reference: &BY_VALUE_REFERENCE, log_categories: &LOG_CATEGORIES, n_real: {}, n_integer: {}, n_boolean: {} }};\n",
        md.version,
        counts.get("Real").copied().unwrap_or(0),
        counts.get("Integer").copied().unwrap_or(0),
        counts.get("Boolean").copied().unwrap_or(0)
    )
    .unwrap();
    // One constant per variable, in nested modules following the dotted names
    // ("C1.valve.current[2]" → c1::valve::CURRENT_2), and one array per family
    // `name[1]..name[n]` (c1::valve::CURRENT).
    type ModulePath = Vec<String>;
    type ArrayItems = Vec<(usize, String)>;
    let mut modules: BTreeMap<ModulePath, Vec<String>> = BTreeMap::new();
    let mut arrays: BTreeMap<(ModulePath, String), ArrayItems> = BTreeMap::new();
    for (i, v) in md.vars.iter().enumerate() {
        let ty = format!("{}Var", v.vtype);
        let parts: Vec<&str> = v.name.split('.').collect();
        let path: Vec<String> = parts[..parts.len() - 1].iter().map(|p| snake(p)).collect();
        let leaf = parts[parts.len() - 1];
        let item = format!(
            "/// {} [{}]\npub const {}: {ty} = {ty}({});",
            v.description.replace('\n', " "),
            v.unit,
            rust_ident(leaf),
            index[i]
        );
        modules.entry(path.clone()).or_default().push(item);
        if let Some((base, rest)) = leaf.rsplit_once('[') {
            if let Some(k) = rest.strip_suffix(']').and_then(|k| k.parse::<usize>().ok()) {
                arrays
                    .entry((path.clone(), rust_ident(base)))
                    .or_default()
                    .push((k, format!("{ty}({})", index[i])));
            }
        }
    }
    for ((path, base), mut items) in arrays {
        items.sort();
        for (pos, (k, _)) in items.iter().enumerate() {
            assert_eq!(
                *k,
                pos + 1,
                "array {base} must be numbered 1..n without gaps"
            );
        }
        let ty = items[0].1.split('(').next().unwrap().to_string();
        let elems: Vec<&str> = items.iter().map(|x| x.1.as_str()).collect();
        modules.entry(path).or_default().push(format!(
            "pub const {base}: [{ty}; {}] = [{}];",
            elems.len(),
            elems.join(", ")
        ));
    }
    // Make sure every intermediate module exists, then emit the tree.
    let paths: Vec<Vec<String>> = modules.keys().cloned().collect();
    for p in paths {
        for k in 0..p.len() {
            modules.entry(p[..k].to_vec()).or_default();
        }
    }
    fn emit(s: &mut String, modules: &BTreeMap<Vec<String>, Vec<String>>, path: &[String]) {
        for item in &modules[path] {
            writeln!(s, "{item}").unwrap();
        }
        let children: Vec<&Vec<String>> = modules
            .keys()
            .filter(|k| k.len() == path.len() + 1 && k.starts_with(path))
            .collect();
        for child in children {
            writeln!(
                s,
                "pub mod {} {{\n#[allow(unused_imports)]\nuse crate::variables::*;",
                child.last().unwrap()
            )
            .unwrap();
            emit(s, modules, child);
            writeln!(s, "}}").unwrap();
        }
    }
    emit(&mut s, &modules, &[]);
    s
}

/// Platform-specific linking of the cdylib (the target, not the build machine, decides).
fn link_arguments(out_dir: &Path) {
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let family = std::env::var("CARGO_CFG_TARGET_FAMILY").unwrap_or_default();
    if os == "windows" {
        // Export exactly the FMI 2.0 and FMI 3.0 functions. Without a module-definition file, the mingw-mode
        // linker of zig exports every global symbol of the Rust runtime (about 4,000).
        let def = out_dir.join("exports.def");
        std::fs::write(
            &def,
            fmi_interface::functions::module_definition(
                "powertrain_fmu.dll",
                &fmi_interface::functions::exported(),
            ),
        )
        .expect("cannot write exports.def");
        println!("cargo:rustc-cdylib-link-arg={}", def.display());
    } else if family == "unix" && os != "macos" {
        // ELF: bind the library's own references to its own symbols, so that two FMUs built
        // from this one library, loaded into one process, never call into each other.
        // (Mach-O's two-level namespace already does this.)
        println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic");
    }
}

fn main() {
    let out_dir = std::env::var("OUT_DIR").unwrap();
    link_arguments(Path::new(&out_dir));
    println!("cargo:rerun-if-changed=modelDescription");
    let mut entries: Vec<_> = std::fs::read_dir("modelDescription")
        .expect("modelDescription/ missing")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    entries.sort();
    for path in entries {
        println!("cargo:rerun-if-changed={}", path.display());
        let mut md = parse(&path);
        check(&path, &mut md);
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        assert_eq!(
            stem,
            md.model_name,
            "{}: file name must be the modelName",
            path.display()
        );
        let code = generate(&md);
        std::fs::write(
            Path::new(&out_dir).join(format!("{}_variables.rs", snake(&md.model_name))),
            code,
        )
        .expect("cannot write generated variables");
    }
}
