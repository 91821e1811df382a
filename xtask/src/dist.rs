//! `cargo xtask dist`: build the cdylib and package one .fmu per model description.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipArchive, ZipWriter};

use std::process::Command;

use fmi_interface::functions::{self, FMI2_CO_SIMULATION, FMI3_CO_SIMULATION};

use crate::model::{self, ModelFile};
use crate::platforms::{self, Build, Platform, PLATFORMS};
use crate::util::{self, rel, Result};
use crate::{binary, doc, packaged, toolchain};

/// Fixed timestamp of every zip entry (1980-01-01 00:00:00, the earliest a zip can hold),
/// so that the same inputs give the same bytes.
fn entry_time() -> DateTime {
    DateTime::default()
}

/// One platform's library, read and checked.
pub struct PlatformBinary {
    pub platform: &'static Platform,
    pub bytes: Vec<u8>,
}

/// Which platforms `dist` builds.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Every platform of [`PLATFORMS`]: what ships and what the tests check.
    All,
    /// linux64 only (`cargo xtask dist --host`): a quick build for iterating on the models;
    /// these archives are not for release and the platform tests reject them.
    Host,
}

impl Scope {
    fn platforms(self) -> &'static [Platform] {
        match self {
            Scope::All => PLATFORMS,
            Scope::Host => {
                let host = PLATFORMS.iter().position(|p| p.fmi2_dir == "linux64");
                let host = host.expect("the platform table has linux64");
                &PLATFORMS[host..=host]
            }
        }
    }
}

/// Builds the library for every platform and writes target/fmu/<modelName>.fmu for every
/// model description. Returns the paths written.
pub fn dist() -> Result<Vec<PathBuf>> {
    dist_for(Scope::All)
}

/// As [`dist`], for the platforms of `scope`.
pub fn dist_for(scope: Scope) -> Result<Vec<PathBuf>> {
    let root = util::project_root();

    // Read the descriptions first: a broken XML fails in a second, not after a release build.
    let models = model::load_all(&root.join("modelDescription"))?;
    println!(
        "models: {}",
        models
            .iter()
            .map(|m| format!("{} ({})", m.md.model_name(), rel(&m.path)))
            .collect::<Vec<_>>()
            .join(", ")
    );

    let platforms = scope.platforms();
    let binaries = build_platforms(platforms)?;
    if scope == Scope::Host {
        println!(
            "note: --host packages the {} binary only; run `cargo xtask dist` before a release or the full test suite",
            platforms[0].fmi2_dir
        );
    }

    let out_dir = util::fmu_dir();
    util::create_dir_all(&out_dir)?;
    remove_stale(&out_dir, &models)?;

    // The library picks the model by GUID; a GUID that is not even in the binary means
    // fmi2Instantiate will reject that FMU (a model description without its model yet).
    for m in &models {
        let guid = m.md.guid().as_bytes();
        for binary in &binaries {
            if !binary.bytes.windows(guid.len()).any(|w| w == guid) {
                println!(
                    "warning: the {} binary does not contain the GUID {} of {}: its \
                     fmi2Instantiate will not know this model (not implemented yet?)",
                    binary.platform.fmi2_dir,
                    m.md.guid(),
                    m.md.model_name()
                );
            }
        }
    }

    let mut written = Vec::new();
    for m in &models {
        let path = out_dir.join(format!("{}.fmu", m.md.model_name()));
        write_fmu(&root, m, &binaries, platforms, &path)?;
        written.push(path);
    }
    // The FMI 3.0 FMUs of the same models, from the same binaries.
    written.extend(crate::dist3::write_all(
        &root,
        &models,
        &binaries,
        platforms,
        &out_dir.join("fmi3"),
    )?);
    // The closed loop (DriveCycle, HybridController, HybridVehicle) as an SSP, from the FMUs
    // just written.
    if let Some(path) = crate::ssp::write_system(&models, &out_dir)? {
        let fmus = packaged::check_ssp(&util::read(&path)?, platforms)
            .map_err(|e| format!("{}: {e}", rel(&path)))?;
        println!(
            "{}: its {} FMUs carry the binaries of {}",
            rel(&path),
            fmus.len(),
            platforms
                .iter()
                .map(|p| p.fmi2_dir)
                .collect::<Vec<_>>()
                .join(", ")
        );
        written.push(path);
    }
    Ok(written)
}

/// Cross-builds the release library for the given platforms and checks each binary: the zig
/// targets in one cargo invocation (cargo schedules them together), the Apple targets in
/// another.
fn build_platforms(platforms: &'static [Platform]) -> Result<Vec<PlatformBinary>> {
    let toolchain = toolchain::ensure()?;
    let root = util::project_root();

    let mut zig = Command::new(&toolchain.cargo_zigbuild);
    zig.current_dir(&root).env("PATH", &toolchain.path).args([
        "zigbuild",
        "--release",
        "--lib",
        "-p",
        "powertrain-fmu",
    ]);
    let mut apple = util::cargo();
    apple
        .args(["build", "--release", "--lib", "-p", "powertrain-fmu"])
        .env("SDKROOT", &toolchain.darwin_sdk);
    let mut apple_targets = 0;
    for platform in platforms {
        match &platform.build {
            Build::Zig { zig_target, .. } => {
                zig.args(["--target", zig_target]);
            }
            Build::DarwinUniversal { rust_targets } => {
                for target in *rust_targets {
                    let key = target.to_ascii_uppercase().replace('-', "_");
                    apple.args(["--target", target]);
                    apple.env(format!("CARGO_TARGET_{key}_LINKER"), "rust-lld");
                    apple.env(
                        format!("CARGO_TARGET_{key}_RUSTFLAGS"),
                        "-C linker-flavor=ld64.lld \
                         -C link-arg=-install_name -C link-arg=@rpath/powertrain_fmu.dylib",
                    );
                    apple_targets += 1;
                }
            }
        }
    }
    util::run(&mut zig).map_err(|e| format!("building the FMU library failed: {e}"))?;
    if apple_targets > 0 {
        util::run(&mut apple)
            .map_err(|e| format!("building the FMU library for macOS failed: {e}"))?;
    }

    let mut binaries = Vec::new();
    for platform in platforms {
        let (label, bytes) = match &platform.build {
            Build::Zig { output, .. } => {
                let path = util::target_dir().join(output);
                (rel(&path), util::read(&path)?)
            }
            Build::DarwinUniversal { rust_targets } => universal_binary(rust_targets)?,
        };
        let library = binary::inspect(&bytes).map_err(|e| format!("{label}: {e}"))?;
        let checked = platforms::check(platform, &library, &functions::exported())
            .map_err(|e| format!("{label}: {e}"))?;
        println!(
            "{:<14} {:<10} {label}, {}: exports exactly the {} FMI 2.0 and {} FMI 3.0 functions; {}",
            platform.fmi2_dir,
            util::size(bytes.len() as u64),
            library.format,
            FMI2_CO_SIMULATION.len(),
            FMI3_CO_SIMULATION.len(),
            checked.summary
        );
        binaries.push(PlatformBinary { platform, bytes });
    }
    Ok(binaries)
}

/// Joins the per-architecture macOS libraries into one universal binary (fat-macho: the
/// fat header and slice alignment as Apple's lipo writes them).
fn universal_binary(rust_targets: &[&str]) -> Result<(String, Vec<u8>)> {
    let mut writer = fat_macho::FatWriter::new();
    let mut parts = Vec::new();
    for target in rust_targets {
        let path = util::target_dir()
            .join(target)
            .join("release")
            .join("libpowertrain_fmu.dylib");
        writer
            .add(util::read(&path)?)
            .map_err(|e| format!("{}: {e}", rel(&path)))?;
        parts.push(rel(&path));
    }
    let mut bytes = Vec::new();
    writer
        .write_to(&mut bytes)
        .map_err(|e| format!("cannot write the universal macOS binary: {e}"))?;
    Ok((format!("universal binary of {}", parts.join(" + ")), bytes))
}

/// Removes target/fmu/*.fmu files of models that no longer exist, so tests cannot pick
/// up an old archive.
pub fn remove_stale(out_dir: &Path, models: &[ModelFile]) -> Result<()> {
    let entries =
        std::fs::read_dir(out_dir).map_err(|e| format!("cannot list {}: {e}", rel(out_dir)))?;
    for entry in entries.flatten() {
        let path = entry.path();
        let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
            continue;
        };
        let is_fmu = path.extension().is_some_and(|ext| ext == "fmu");
        if is_fmu && !models.iter().any(|m| m.md.model_name() == stem) {
            std::fs::remove_file(&path)
                .map_err(|e| format!("cannot remove stale {}: {e}", rel(&path)))?;
            println!("removed stale {}", rel(&path));
        }
    }
    Ok(())
}

fn write_fmu(
    root: &Path,
    m: &ModelFile,
    binaries: &[PlatformBinary],
    platforms: &[Platform],
    path: &Path,
) -> Result<()> {
    let md = &m.md;
    let fragment_path = doc::fragment_path(root, md.model_name());
    let fragment = if fragment_path.is_file() {
        let text = util::read_to_string(&fragment_path)?;
        let lower = text.to_ascii_lowercase();
        if lower.contains("<html") || lower.contains("<body") {
            println!(
                "warning: {} looks like a whole HTML document; it should be a fragment (it is inserted inside <main>)",
                rel(&fragment_path)
            );
        }
        Some(text)
    } else {
        None
    };
    let html = doc::render(md, &rel(&m.path), fragment.as_deref());

    let binary_names: Vec<String> = binaries
        .iter()
        .map(|b| {
            format!(
                "binaries/{}/{}.{}",
                b.platform.fmi2_dir,
                md.model_identifier(),
                b.platform.extension
            )
        })
        .collect();
    let mut entries: Vec<(&str, &[u8], u32)> = vec![("modelDescription.xml", &m.raw, 0o644)];
    for (name, b) in binary_names.iter().zip(binaries) {
        entries.push((name, &b.bytes, 0o755));
    }
    entries.push(("documentation/index.html", html.as_bytes(), 0o644));
    let resources = crate::resources::entries(root, md.model_name())?;
    entries.extend(
        resources
            .iter()
            .map(|(n, d)| (n.as_str(), d.as_slice(), 0o644)),
    );

    let bytes = zip_entries(&entries).map_err(|e| format!("cannot build {}: {e}", rel(path)))?;

    // Write next to the target and rename, so a reader never sees a half-written FMU.
    let tmp = path.with_extension("fmu.tmp");
    util::write(&tmp, &bytes)?;
    std::fs::rename(&tmp, path)
        .map_err(|e| format!("cannot move {} to {}: {e}", rel(&tmp), rel(path)))?;

    println!(
        "wrote {} ({}){}",
        rel(path),
        util::size(bytes.len() as u64),
        if fragment.is_some() {
            format!(", documentation includes {}", rel(&fragment_path))
        } else {
            format!(", no {} (tables only)", rel(&fragment_path))
        }
    );
    // Read the archive back: every platform's binary is in it and passes its checks.
    packaged::check_fmu(&bytes, platforms).map_err(|e| format!("{}: {e}", rel(path)))?;
    // And show what is inside.
    let mut archive = ZipArchive::new(Cursor::new(&bytes))
        .map_err(|e| format!("{} is not a readable zip: {e}", rel(path)))?;
    for i in 0..archive.len() {
        let file = archive
            .by_index(i)
            .map_err(|e| format!("{}: entry {i}: {e}", rel(path)))?;
        println!(
            "    {:<40} {:>12} (deflated to {})",
            file.name(),
            util::size(file.size()),
            util::size(file.compressed_size())
        );
    }
    Ok(())
}

/// Builds a zip in memory with fixed entry order, timestamps and permissions.
pub fn zip_entries(entries: &[(&str, &[u8], u32)]) -> zip::result::ZipResult<Vec<u8>> {
    let mut writer = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, data, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(9))
            .last_modified_time(entry_time())
            .unix_permissions(*mode);
        writer.start_file(*name, options)?;
        writer.write_all(data)?;
    }
    Ok(writer.finish()?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zip_is_reproducible() {
        let entries: [(&str, &[u8], u32); 2] = [
            ("a.txt", b"hello hello hello", 0o644),
            ("b/c.bin", &[0u8; 1000], 0o755),
        ];
        let first = zip_entries(&entries).expect("zip");
        let second = zip_entries(&entries).expect("zip");
        assert_eq!(first, second);
        let archive = ZipArchive::new(Cursor::new(&first)).expect("readable");
        assert_eq!(archive.len(), 2);
    }
}
