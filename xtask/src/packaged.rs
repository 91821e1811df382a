//! Checks of a packaged archive as a user receives it: every platform's binary is in the
//! `.fmu` under its folder and passes the platform checks, and every FMU inside the `.ssp`
//! does the same.

use std::io::{Cursor, Read};

use fmi_interface::functions;
use zip::ZipArchive;

use crate::binary;
use crate::model::ModelDescription;
use crate::platforms::{self, Platform};
use crate::util::Result;

/// One line per platform binary found and checked, for the given platforms (every one of
/// [`PLATFORMS`](crate::platforms::PLATFORMS) for what ships; `dist --host` packages one).
pub fn check_fmu(bytes: &[u8], platforms: &[Platform]) -> Result<Vec<String>> {
    let mut archive =
        ZipArchive::new(Cursor::new(bytes)).map_err(|e| format!("not a readable zip: {e}"))?;
    let xml = read_entry(&mut archive, "modelDescription.xml")?;
    let xml = String::from_utf8(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let md = ModelDescription::parse(&xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let mut lines = Vec::new();
    for platform in platforms {
        let name = format!(
            "binaries/{}/{}.{}",
            platform.fmi2_dir,
            md.model_identifier(),
            platform.extension
        );
        let data = read_entry(&mut archive, &name)?;
        let library = binary::inspect(&data).map_err(|e| format!("{name}: {e}"))?;
        let checked = platforms::check(platform, &library, &functions::exported())
            .map_err(|e| format!("{name}: {e}"))?;
        lines.push(format!("{name}: {}", checked.summary));
    }
    Ok(lines)
}

/// As [`check_fmu`] for an FMI 3.0 FMU: `binaries/<tuple>/` holds one thin library per
/// architecture of each platform, each passing the platform's checks for its architecture;
/// the model description is FMI 3.0 and the terminals and icon are there.
pub fn check_fmu3(bytes: &[u8], platforms: &[Platform]) -> Result<Vec<String>> {
    let mut archive =
        ZipArchive::new(Cursor::new(bytes)).map_err(|e| format!("not a readable zip: {e}"))?;
    let xml = read_entry(&mut archive, "modelDescription.xml")?;
    let xml = String::from_utf8(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    if !xml.contains("fmiVersion=\"3.0\"") {
        return Err("modelDescription.xml is not FMI 3.0".into());
    }
    let identifier = xml
        .split("modelIdentifier=\"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .ok_or("modelDescription.xml has no modelIdentifier")?
        .to_string();
    for name in [
        "documentation/index.html",
        "terminalsAndIcons/terminalsAndIcons.xml",
        "terminalsAndIcons/icon.png",
    ] {
        read_entry(&mut archive, name)?;
    }
    let mut lines = Vec::new();
    for platform in platforms {
        for (i, dir) in platform.fmi3_dirs.iter().enumerate() {
            let name = format!("binaries/{dir}/{identifier}.{}", platform.extension);
            let data = read_entry(&mut archive, &name)?;
            let library = binary::inspect(&data).map_err(|e| format!("{name}: {e}"))?;
            let checked =
                platforms::check(&platform.fmi3_slice(i), &library, &functions::exported())
                    .map_err(|e| format!("{name}: {e}"))?;
            lines.push(format!("{name}: {}", checked.summary));
        }
    }
    let stray: Vec<String> = archive
        .file_names()
        .filter(|n| n.starts_with("binaries/"))
        .filter(|n| {
            !platforms.iter().any(|p| {
                p.fmi3_dirs
                    .iter()
                    .any(|d| *n == format!("binaries/{d}/{identifier}.{}", p.extension))
            })
        })
        .map(str::to_string)
        .collect();
    if !stray.is_empty() {
        return Err(format!("unexpected binaries: {}", stray.join(", ")));
    }
    Ok(lines)
}

/// Checks every `.fmu` inside an SSP for the given platforms; returns their entry names.
pub fn check_ssp(bytes: &[u8], platforms: &[Platform]) -> Result<Vec<String>> {
    let mut archive =
        ZipArchive::new(Cursor::new(bytes)).map_err(|e| format!("not a readable zip: {e}"))?;
    let names: Vec<String> = archive
        .file_names()
        .filter(|n| n.ends_with(".fmu"))
        .map(str::to_string)
        .collect();
    if names.is_empty() {
        return Err("the SSP holds no .fmu".into());
    }
    for name in &names {
        let fmu = read_entry(&mut archive, name)?;
        check_fmu(&fmu, platforms).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(names)
}

fn read_entry(archive: &mut ZipArchive<Cursor<&[u8]>>, name: &str) -> Result<Vec<u8>> {
    let mut file = archive
        .by_name(name)
        .map_err(|e| format!("no {name} in the archive: {e}"))?;
    let mut data = Vec::with_capacity(file.size() as usize);
    file.read_to_end(&mut data)
        .map_err(|e| format!("cannot read {name}: {e}"))?;
    Ok(data)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::platforms::PLATFORMS;
    use crate::util;

    /// The archives in target/fmu (run `cargo xtask dist` first; `cargo xtask test` does).
    #[test]
    fn packaged_archives_carry_every_platform() {
        let dir = util::fmu_dir();
        let entries = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask dist` first", dir.display()));
        let mut fmus = 0;
        let mut ssps = 0;
        for entry in entries {
            let path = entry.unwrap().path();
            let bytes = || std::fs::read(&path).unwrap();
            match path.extension().and_then(|e| e.to_str()) {
                Some("fmu") => {
                    let lines = check_fmu(&bytes(), PLATFORMS).unwrap_or_else(|e| {
                        panic!("{}: {e}", path.display());
                    });
                    assert_eq!(lines.len(), PLATFORMS.len());
                    fmus += 1;
                }
                Some("ssp") => {
                    check_ssp(&bytes(), PLATFORMS)
                        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                    ssps += 1;
                }
                _ => {}
            }
        }
        assert!(fmus >= 4, "only {fmus} FMUs in {}", dir.display());
        assert!(ssps >= 1, "no SSP in {}", dir.display());
    }
}
