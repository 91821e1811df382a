//! Environment check: bindgen (build dependency of the `fmi` dev-dependency, the importer
//! used by the Rust integration test) needs libclang and clang's builtin headers.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{self, Result};

/// The Debian package that brings libclang.so and clang's headers (stddef.h, ...).
const DEBIAN_PACKAGE: &str = "libclang-dev";

struct Found {
    library: Option<PathBuf>,
    headers: Option<PathBuf>,
}

fn is_libclang(name: &str) -> bool {
    // libclang.so, libclang.so.1, libclang-14.so, libclang-14.so.1 (not libclang-cpp).
    name.starts_with("libclang.so")
        || name.strip_prefix("libclang-").is_some_and(|rest| {
            rest.starts_with(|c: char| c.is_ascii_digit()) && rest.contains(".so")
        })
}

fn sorted_dir(dir: &Path) -> Vec<PathBuf> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    entries.sort();
    entries
}

/// `/usr/lib/llvm-*` directories, newest last.
fn llvm_dirs() -> Vec<PathBuf> {
    sorted_dir(Path::new("/usr/lib"))
        .into_iter()
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("llvm-"))
        })
        .collect()
}

fn search() -> Found {
    let mut library_dirs: Vec<PathBuf> = Vec::new();
    if let Some(dir) = std::env::var_os("LIBCLANG_PATH").filter(|d| !d.is_empty()) {
        library_dirs.push(PathBuf::from(dir));
    }
    library_dirs.extend(llvm_dirs().into_iter().map(|d| d.join("lib")));
    library_dirs.push(PathBuf::from("/usr/lib/x86_64-linux-gnu"));

    let library = library_dirs.iter().find_map(|dir| {
        sorted_dir(dir).into_iter().find(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(is_libclang)
        })
    });

    // clang's resource directory: /usr/lib/llvm-N/lib/clang/<version>/include/stddef.h
    // (libclang-common-N-dev, a dependency of libclang-dev).
    let mut clang_dirs: Vec<PathBuf> = llvm_dirs()
        .into_iter()
        .map(|d| d.join("lib").join("clang"))
        .collect();
    clang_dirs.push(PathBuf::from("/usr/lib/clang"));
    let headers = clang_dirs.iter().find_map(|dir| {
        sorted_dir(dir)
            .into_iter()
            .map(|version| version.join("include").join("stddef.h"))
            .find(|p| p.is_file())
    });

    Found { library, headers }
}

/// Succeeds when libclang is usable; installs it with apt-get when missing and allowed.
pub fn ensure() -> Result<()> {
    let found = search();
    if let (Some(library), Some(headers)) = (&found.library, &found.headers) {
        println!("libclang: {}", library.display());
        println!("clang headers: {}", headers.display());
        return Ok(());
    }
    let what = match (&found.library, &found.headers) {
        (None, _) => "libclang.so (searched $LIBCLANG_PATH, /usr/lib/llvm-*/lib, /usr/lib/x86_64-linux-gnu)".to_string(),
        (Some(library), _) => format!(
            "clang's builtin headers (stddef.h under /usr/lib/llvm-*/lib/clang/*/include; libclang itself is at {})",
            library.display()
        ),
    };
    println!("missing: {what}");
    println!("bindgen, used by the `fmi` dev-dependency (the Rust integration test's FMU importer), needs them.");

    if !(util::is_root() && util::on_path("apt-get")) {
        return Err(format!(
            "libclang not found. Install the Debian package `{DEBIAN_PACKAGE}`:\n    sudo apt-get update && sudo apt-get install -y {DEBIAN_PACKAGE}\n(or point LIBCLANG_PATH at a directory holding libclang.so)"
        ));
    }

    println!("installing {DEBIAN_PACKAGE} with apt-get (running as root)");
    util::run(Command::new("apt-get").arg("update"))
        .map_err(|e| format!("apt-get update failed: {e}"))?;
    util::run(
        Command::new("apt-get")
            .args(["install", "-y", "--no-install-recommends", DEBIAN_PACKAGE])
            .env("DEBIAN_FRONTEND", "noninteractive"),
    )
    .map_err(|e| format!("installing {DEBIAN_PACKAGE} failed: {e}"))?;

    let found = search();
    match (found.library, found.headers) {
        (Some(library), Some(headers)) => {
            println!("libclang: {}", library.display());
            println!("clang headers: {}", headers.display());
            Ok(())
        }
        _ => Err(format!(
            "{DEBIAN_PACKAGE} was installed but libclang.so or clang's stddef.h is still not found"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::is_libclang;

    #[test]
    fn library_names() {
        assert!(is_libclang("libclang.so"));
        assert!(is_libclang("libclang.so.1"));
        assert!(is_libclang("libclang-14.so.1"));
        assert!(!is_libclang("libclang-cpp.so.14"));
        assert!(!is_libclang("libclangBasic.a"));
    }
}
