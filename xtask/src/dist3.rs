//! `cargo xtask dist`, FMI 3.0 part: target/fmu/fmi3/<Model>.fmu for every model, from the
//! same binaries and the same source description as the FMI 2.0 FMU.
//!
//! Layout: `modelDescription.xml` (generated, [`crate::fmi3`]), `binaries/<tuple>/` for
//! each FMI 3.0 platform tuple (macOS: the two thin libraries the universal FMI 2.0 binary
//! is made of), `documentation/index.html` (the FMI 2.0 page plus the FMI 3.0 mapping),
//! `terminalsAndIcons/` ([`crate::fmi3_package`]) and the model's resources.

use std::path::{Path, PathBuf};

use crate::dist::{zip_entries, PlatformBinary};
use crate::model::ModelFile;
use crate::platforms::{Build, Platform};
use crate::util::{self, rel, Result};
use crate::{doc, fmi3, fmi3_package, packaged};

/// One FMI 3.0 binary: its folder under `binaries/`, the file extension and the bytes.
pub struct Fmi3Binary {
    pub dir: &'static str,
    pub extension: &'static str,
    pub bytes: Vec<u8>,
}

/// The FMI 3.0 binaries: each platform's library, and the macOS universal binary's thin
/// libraries (as cargo wrote them) in their own folders.
pub fn binaries(built: &[PlatformBinary]) -> Result<Vec<Fmi3Binary>> {
    let mut out = Vec::new();
    for b in built {
        match &b.platform.build {
            Build::DarwinUniversal { rust_targets } => {
                for (dir, target) in b.platform.fmi3_dirs.iter().zip(rust_targets.iter()) {
                    let path = util::target_dir()
                        .join(target)
                        .join("release")
                        .join("libpowertrain_fmu.dylib");
                    out.push(Fmi3Binary {
                        dir,
                        extension: b.platform.extension,
                        bytes: util::read(&path)?,
                    });
                }
            }
            Build::Zig { .. } => out.push(Fmi3Binary {
                dir: b.platform.fmi3_dirs[0],
                extension: b.platform.extension,
                bytes: b.bytes.clone(),
            }),
        }
    }
    Ok(out)
}

/// The documentation page: the FMI 2.0 one with a section on what differs in FMI 3.0.
fn documentation(root: &Path, m: &ModelFile) -> Result<String> {
    let fragment_path = doc::fragment_path(root, m.md.model_name());
    let fragment = if fragment_path.is_file() {
        Some(util::read_to_string(&fragment_path)?)
    } else {
        None
    };
    let page = doc::render(&m.md, &rel(&m.path), fragment.as_deref());
    let source = util::read_to_string(&m.path)?;
    let (_, arrays) = fmi3::model_description_and_arrays(&source)
        .map_err(|e| format!("{}: {e}", rel(&m.path)))?;
    let array_text = if arrays.is_empty() {
        "All variables are scalars (the tables above list them).".to_string()
    } else {
        let rows: String = arrays
            .iter()
            .map(|a| {
                format!(
                    "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td><code>{}</code>..<code>{}[{}]</code></td></tr>\n",
                    doc::escape(&a.name),
                    doc::escape(&a.value_reference),
                    a.len,
                    doc::escape(&a.first_element),
                    doc::escape(&a.name),
                    a.len
                )
            })
            .collect();
        format!(
            "Each indexed family <code>name[1]</code>..<code>name[n]</code> of the tables above \
(same type, causality, variability, unit and range) is one FMI 3.0 array <code>name</code> with \
<code>&lt;Dimension start=\"n\"/&gt;</code>: its value reference is that of element [1] (the \
other elements' value references do not exist in FMI 3.0), its start lists the elements' start \
values, and <code>fmi3Get</code>/<code>fmi3Set</code> read and write its n elements in order \
(<code>nValues</code> counts elements). Other variables, such as the per-element outputs named \
after a clutch or brake, stay scalars.</p>\n<table>\n<tr><th>FMI 3.0 array</th><th>value \
reference</th><th>elements</th><th>FMI 2.0 scalars</th></tr>\n{rows}</table>\n<p>"
        )
    };
    let section = format!(
        "<h2 id=\"fmi3\">FMI 3.0</h2>\n<section>\n<p>This is the FMI 3.0 co-simulation FMU of {name}, \
generated from the same source description as its FMI 2.0 FMU: the same variables, value \
references, units, ranges and defaults. Mapping: <code>Real</code> → <code>Float64</code>, \
<code>Integer</code> → <code>Int32</code>, <code>Boolean</code> → <code>Boolean</code>; the GUID \
becomes an <code>instantiationToken</code> derived the same way; FMI 3.0's independent variable \
<code>time</code> has value reference {time_vr}. No parameter sizes anything, so there are no \
structural parameters. {array_text}</p>\n\
<p>Intermediate update: a master that passes an <code>intermediateUpdate</code> callback gets \
every internal step (<code>maxInternalStep</code>), with the outputs of that step readable in the \
callback. Early return: with <code>earlyReturnAllowed</code>, <code>fmi3DoStep</code> returns at \
the end of the internal step in which a discrete event happened (clutch lock-up or break-away, \
shift start and end, engine firing and stall: what the <code>logEvents</code> category reports), \
or where the master asks in the callback. Event mode is not offered \
(<code>hasEventMode=\"false\"</code>). An FMU state of the FMI 2.0 FMU is refused by this one, \
and the other way round.</p>\n</section>\n",
        name = doc::escape(m.md.model_name()),
        time_vr = fmi3::TIME_VALUE_REFERENCE,
        array_text = array_text
    );
    Ok(match page.rfind("<footer>") {
        Some(at) => format!("{}{section}{}", &page[..at], &page[at..]),
        None => page + &section,
    })
}

/// Writes target/fmu/fmi3/<Model>.fmu for every model; returns the paths.
pub fn write_all(
    root: &Path,
    models: &[ModelFile],
    built: &[PlatformBinary],
    platforms: &[Platform],
    out_dir: &Path,
) -> Result<Vec<PathBuf>> {
    let binaries = binaries(built)?;
    util::create_dir_all(out_dir)?;
    crate::dist::remove_stale(out_dir, models)?;
    let mut written = Vec::new();
    for m in models {
        let source = util::read_to_string(&m.path)?;
        let xml = fmi3::model_description(&source).map_err(|e| format!("{}: {e}", rel(&m.path)))?;
        let terminals = fmi3_package::terminals_and_icons(&m.md)?;
        let icon = fmi3_package::icon_png(&m.md)?;
        let html = documentation(root, m)?;
        let names: Vec<String> = binaries
            .iter()
            .map(|b| {
                format!(
                    "binaries/{}/{}.{}",
                    b.dir,
                    m.md.model_identifier(),
                    b.extension
                )
            })
            .collect();
        let mut entries: Vec<(&str, &[u8], u32)> =
            vec![("modelDescription.xml", xml.as_bytes(), 0o644)];
        for (name, b) in names.iter().zip(&binaries) {
            entries.push((name, &b.bytes, 0o755));
        }
        entries.push(("documentation/index.html", html.as_bytes(), 0o644));
        entries.push((
            "terminalsAndIcons/terminalsAndIcons.xml",
            terminals.as_bytes(),
            0o644,
        ));
        entries.push(("terminalsAndIcons/icon.png", &icon, 0o644));
        let resources = crate::resources::entries(root, m.md.model_name())?;
        entries.extend(
            resources
                .iter()
                .map(|(n, d)| (n.as_str(), d.as_slice(), 0o644)),
        );
        let path = out_dir.join(format!("{}.fmu", m.md.model_name()));
        let bytes =
            zip_entries(&entries).map_err(|e| format!("cannot build {}: {e}", rel(&path)))?;
        let tmp = path.with_extension("fmu.tmp");
        util::write(&tmp, &bytes)?;
        std::fs::rename(&tmp, &path)
            .map_err(|e| format!("cannot move {} to {}: {e}", rel(&tmp), rel(&path)))?;
        let lines =
            packaged::check_fmu3(&bytes, platforms).map_err(|e| format!("{}: {e}", rel(&path)))?;
        println!(
            "wrote {} ({}): {} binaries ({}), documentation, terminalsAndIcons",
            rel(&path),
            util::size(bytes.len() as u64),
            lines.len(),
            binaries
                .iter()
                .map(|b| b.dir)
                .collect::<Vec<_>>()
                .join(", ")
        );
        written.push(path);
    }
    Ok(written)
}
