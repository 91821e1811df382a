//! The platforms every FMU carries a binary for, and what each binary may depend on.
//!
//! One table, read by `dist` (what to build and where it goes in the archive), by the binary
//! checks below, and printed in the README's platform table.

use std::collections::BTreeSet;

use object::Architecture;

use crate::binary::{self, Library};
use crate::util::Result;

pub struct Platform {
    /// Folder under `binaries/` in an FMI 2.0 archive.
    pub fmi2_dir: &'static str,
    /// Folders under `binaries/` in an FMI 3.0 archive, one per architecture (in the order of
    /// `architectures`): FMI 3.0's platform tuples put each architecture in its own folder,
    /// so the universal macOS binary is packaged as its two thin libraries.
    pub fmi3_dirs: &'static [&'static str],
    /// How the binary is built.
    pub build: Build,
    /// File extension of the library in the archive.
    pub extension: &'static str,
    /// The architectures the binary must hold (two for the universal macOS binary).
    pub architectures: &'static [Architecture],
    /// What the binary may need at load time.
    pub allowed: Dependencies,
}

#[derive(Clone)]
pub enum Build {
    /// `cargo zigbuild --target zig_target` (a glibc version suffix pins the C library);
    /// cargo writes the library to `output` under the target directory.
    Zig {
        zig_target: &'static str,
        rust_target: &'static str,
        output: &'static str,
    },
    /// One `cargo build` per Apple target, linked by the toolchain's rust-lld against
    /// libSystem stubs, then joined into one universal (fat) binary. (zig's Mach-O linker
    /// ignores `-exported_symbols_list` and would export the whole Rust runtime.)
    DarwinUniversal {
        rust_targets: &'static [&'static str],
    },
}

impl Platform {
    /// The platform of architecture `i` alone, as its FMI 3.0 folder holds it (for the
    /// binary checks of a thin library).
    pub fn fmi3_slice(&self, i: usize) -> Platform {
        Platform {
            fmi2_dir: self.fmi3_dirs[i],
            fmi3_dirs: &self.fmi3_dirs[i..=i],
            build: self.build.clone(),
            extension: self.extension,
            architectures: &self.architectures[i..=i],
            allowed: self.allowed.clone(),
        }
    }

    /// The Rust targets `rustup target add` must provide for this platform.
    pub fn rust_targets(&self) -> Vec<&'static str> {
        match &self.build {
            Build::Zig { rust_target, .. } => vec![rust_target],
            Build::DarwinUniversal { rust_targets } => rust_targets.to_vec(),
        }
    }
}

#[derive(Clone)]
pub enum Dependencies {
    /// ELF: these sonames, and no glibc symbol version above `max_glibc`.
    Glibc {
        sonames: &'static [&'static str],
        max_glibc: (u32, u32, u32),
    },
    /// PE: only DLLs that every Windows 10 installation has.
    WindowsSystem(&'static [&'static str]),
    /// Mach-O: only these system libraries.
    Darwin(&'static [&'static str]),
}

const LINUX_SONAMES: &[&str] = &[
    "libc.so.6",
    "libm.so.6",
    "libdl.so.2",
    "libpthread.so.0",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
];

/// DLLs of a plain Windows 10 installation that a Rust (windows-gnu) library may import,
/// and the API-set prefixes Windows 10 resolves (`api-ms-win-crt-*` is the Universal C
/// Runtime, part of Windows since 10). No libgcc_s_seh-1.dll, libwinpthread-1.dll or MSVC
/// redistributable.
const WINDOWS_10_DLLS: &[&str] = &[
    "kernel32.dll",
    "ntdll.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "api-ms-win-core-*",
    "api-ms-win-crt-*",
];

/// Whether `name` is in `allowed`, where an entry ending in `*` is a prefix.
fn allowed_name(allowed: &[&str], name: &str) -> bool {
    allowed.iter().any(|entry| match entry.strip_suffix('*') {
        Some(prefix) => name.starts_with(prefix),
        None => name == *entry,
    })
}

pub const GLIBC_2_17: (u32, u32, u32) = (2, 17, 0);

pub const PLATFORMS: &[Platform] = &[
    Platform {
        fmi2_dir: "linux64",
        fmi3_dirs: &["x86_64-linux"],
        build: Build::Zig {
            zig_target: "x86_64-unknown-linux-gnu.2.17",
            rust_target: "x86_64-unknown-linux-gnu",
            output: "x86_64-unknown-linux-gnu/release/libpowertrain_fmu.so",
        },
        extension: "so",
        architectures: &[Architecture::X86_64],
        allowed: Dependencies::Glibc {
            sonames: LINUX_SONAMES,
            max_glibc: GLIBC_2_17,
        },
    },
    Platform {
        // FMI 2.0 names no aarch64 Linux folder; FMI 2.0.4 and the Reference FMUs use the
        // FMI 3.0 platform tuple for it (README: "Platforms").
        fmi2_dir: "aarch64-linux",
        fmi3_dirs: &["aarch64-linux"],
        build: Build::Zig {
            zig_target: "aarch64-unknown-linux-gnu.2.17",
            rust_target: "aarch64-unknown-linux-gnu",
            output: "aarch64-unknown-linux-gnu/release/libpowertrain_fmu.so",
        },
        extension: "so",
        architectures: &[Architecture::Aarch64],
        allowed: Dependencies::Glibc {
            sonames: LINUX_SONAMES,
            max_glibc: GLIBC_2_17,
        },
    },
    Platform {
        fmi2_dir: "win64",
        fmi3_dirs: &["x86_64-windows"],
        build: Build::Zig {
            zig_target: "x86_64-pc-windows-gnu",
            rust_target: "x86_64-pc-windows-gnu",
            output: "x86_64-pc-windows-gnu/release/powertrain_fmu.dll",
        },
        extension: "dll",
        architectures: &[Architecture::X86_64],
        allowed: Dependencies::WindowsSystem(WINDOWS_10_DLLS),
    },
    Platform {
        // One universal binary serves Intel and Apple silicon Macs.
        fmi2_dir: "darwin64",
        fmi3_dirs: &["x86_64-darwin", "aarch64-darwin"],
        build: Build::DarwinUniversal {
            rust_targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        },
        extension: "dylib",
        architectures: &[Architecture::X86_64, Architecture::Aarch64],
        allowed: Dependencies::Darwin(&["/usr/lib/libSystem.B.dylib"]),
    },
];

/// What [`check`] found, for the dist log and the README table.
pub struct Checked {
    pub summary: String,
}

/// Checks one platform's binary: its architectures, that it exports exactly `required`
/// (no other unmangled symbol that could clash in a host process), and that it needs
/// nothing beyond what the platform allows.
pub fn check(platform: &Platform, library: &Library, required: &[&str]) -> Result<Checked> {
    let architectures: Vec<Architecture> = library.slices.iter().map(|s| s.architecture).collect();
    if architectures != platform.architectures {
        return Err(format!(
            "{}: holds {:?}, expected {:?}",
            platform.fmi2_dir, architectures, platform.architectures
        ));
    }
    let required: BTreeSet<&str> = required.iter().copied().collect();
    let mut notes = Vec::new();
    for slice in &library.slices {
        let arch = format!("{:?}", slice.architecture);
        let missing: Vec<&str> = required
            .iter()
            .copied()
            .filter(|name| !slice.exports.contains(*name))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "{} ({arch}) does not export {} of the {} required functions: {}",
                platform.fmi2_dir,
                missing.len(),
                required.len(),
                missing.join(", ")
            ));
        }
        let extra: Vec<&String> = slice
            .exports
            .iter()
            .filter(|name| !required.contains(name.as_str()))
            .collect();
        if !extra.is_empty() {
            return Err(format!(
                "{} ({arch}) exports symbols beyond the FMI API, which could clash with the \
                 host's or another FMU's: {}",
                platform.fmi2_dir,
                extra
                    .iter()
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        match &platform.allowed {
            Dependencies::Glibc { sonames, max_glibc } => {
                let foreign: Vec<&String> = slice
                    .needed
                    .iter()
                    .filter(|n| !allowed_name(sonames, n))
                    .collect();
                if !foreign.is_empty() {
                    return Err(format!(
                        "{} needs libraries a plain Linux lacks: {foreign:?}",
                        platform.fmi2_dir
                    ));
                }
                let too_new: Vec<&String> = slice
                    .required_versions
                    .iter()
                    .filter(|v| binary::glibc_version(v).is_some_and(|parsed| parsed > *max_glibc))
                    .collect();
                if !too_new.is_empty() {
                    return Err(format!(
                        "{} requires glibc symbol versions above {}.{}: {too_new:?}",
                        platform.fmi2_dir, max_glibc.0, max_glibc.1
                    ));
                }
                notes.push(format!(
                    "{arch}: highest {}, needs {}",
                    binary::highest_glibc(slice).unwrap_or_else(|| "no GLIBC version".into()),
                    join(&slice.needed)
                ));
            }
            Dependencies::WindowsSystem(dlls) | Dependencies::Darwin(dlls) => {
                let foreign: Vec<&String> = slice
                    .needed
                    .iter()
                    .filter(|n| !allowed_name(dlls, n))
                    .collect();
                if !foreign.is_empty() {
                    return Err(format!(
                        "{} needs libraries that are not part of the operating system: {foreign:?}",
                        platform.fmi2_dir
                    ));
                }
                notes.push(format!("{arch}: needs {}", join(&slice.needed)));
            }
        }
    }
    Ok(Checked {
        summary: notes.join("; "),
    })
}

fn join(set: &BTreeSet<String>) -> String {
    set.iter().cloned().collect::<Vec<_>>().join(", ")
}

/// Every Rust target the platforms need.
pub fn rust_targets() -> Vec<&'static str> {
    PLATFORMS.iter().flat_map(Platform::rust_targets).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes_and_exact_names() {
        assert!(allowed_name(
            WINDOWS_10_DLLS,
            "api-ms-win-crt-math-l1-1-0.dll"
        ));
        assert!(allowed_name(WINDOWS_10_DLLS, "kernel32.dll"));
        assert!(!allowed_name(WINDOWS_10_DLLS, "libgcc_s_seh-1.dll"));
        assert!(!allowed_name(WINDOWS_10_DLLS, "libwinpthread-1.dll"));
        assert!(!allowed_name(LINUX_SONAMES, "libstdc++.so.6"));
    }
}
