//! The platforms an FMU can carry binaries for, and whether this machine can build them.

use std::path::{Path, PathBuf};
use std::process::Command;

/// One platform: its `binaries/<folder>/` in FMI 2.0 and 3.0 archives and how to build
/// its library.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The name `--platforms` takes: the FMI 2.0 folder where there is one.
    pub name: &'static str,
    /// The folder of the FMI 2.0 standard (`linux64`, `win64`, `darwin64`); FMI 2.0 has
    /// none for aarch64.
    pub fmi2_folder: Option<&'static str>,
    /// The folder of the FMI 3.0 standard (`x86_64-linux`, `aarch64-linux`, ...).
    pub fmi3_folder: &'static str,
    /// The Rust target triple that builds it.
    pub rust_target: &'static str,
    /// The library's file name before the crate name (`lib` or nothing).
    prefix: &'static str,
    /// The library's extension.
    pub extension: &'static str,
    /// The C linker cargo uses for this target when it is not the host's.
    linker: &'static str,
    /// What to install to get the linker, as a user would type it.
    linker_install: &'static str,
    /// The only host OS (`std::env::consts::OS`) that can build it, if any.
    host_os: Option<&'static str>,
}

/// Every platform fmu-build knows, in the order binaries are packed.
pub const PLATFORMS: &[Platform] = &[
    Platform {
        name: "linux64",
        fmi2_folder: Some("linux64"),
        fmi3_folder: "x86_64-linux",
        rust_target: "x86_64-unknown-linux-gnu",
        prefix: "lib",
        extension: "so",
        linker: "cc",
        linker_install: "apt-get install gcc",
        host_os: None,
    },
    Platform {
        name: "win64",
        fmi2_folder: Some("win64"),
        fmi3_folder: "x86_64-windows",
        rust_target: "x86_64-pc-windows-gnu",
        prefix: "",
        extension: "dll",
        linker: "x86_64-w64-mingw32-gcc",
        linker_install: "apt-get install gcc-mingw-w64-x86-64 (scripts/install-deps does)",
        host_os: None,
    },
    Platform {
        name: "aarch64-linux",
        fmi2_folder: None,
        fmi3_folder: "aarch64-linux",
        rust_target: "aarch64-unknown-linux-gnu",
        prefix: "lib",
        extension: "so",
        linker: "aarch64-linux-gnu-gcc",
        linker_install: "apt-get install gcc-aarch64-linux-gnu libc6-dev-arm64-cross (scripts/install-deps does)",
        host_os: None,
    },
    Platform {
        name: "darwin64",
        fmi2_folder: Some("darwin64"),
        fmi3_folder: "x86_64-darwin",
        rust_target: "x86_64-apple-darwin",
        prefix: "lib",
        extension: "dylib",
        linker: "cc",
        linker_install: "xcode-select --install",
        host_os: Some("macos"),
    },
];

/// The platform called `name`, or a message listing the known ones.
pub fn by_name(name: &str) -> Result<&'static Platform, String> {
    PLATFORMS.iter().find(|p| p.name == name).ok_or_else(|| {
        let known: Vec<_> = PLATFORMS.iter().map(|p| p.name).collect();
        format!(
            "unknown platform '{name}': the known platforms are {}",
            known.join(", ")
        )
    })
}

/// The platform folder of an archive path `binaries/<platform>/<file>`.
pub fn folder_of(archive_path: &str) -> Option<&str> {
    let rest = archive_path.strip_prefix("binaries/")?;
    let (platform, file) = rest.split_once('/')?;
    (!file.is_empty()).then_some(platform)
}

/// The Rust target triple this fmu-build was compiled for (the host).
pub fn host_target() -> &'static str {
    env!("TARGET_TRIPLE")
}

impl Platform {
    /// Whether this is the machine's own platform (built without `--target`).
    pub fn is_host(&self) -> bool {
        self.rust_target == host_target()
    }

    /// The file name of the library of the crate `library` (`lib<library>.so`, ...).
    pub fn library_file(&self, library: &str) -> String {
        format!("{}{library}.{}", self.prefix, self.extension)
    }

    /// The environment variable that tells cargo this target's linker, and the linker,
    /// for a target that is not the host's (cargo's default `cc` links only the host).
    pub fn linker_variable(&self) -> Option<(String, &'static str)> {
        (!self.is_host()).then(|| {
            let triple = self.rust_target.to_uppercase().replace('-', "_");
            (format!("CARGO_TARGET_{triple}_LINKER"), self.linker)
        })
    }

    /// Where `cargo build --release` leaves the libraries for this platform.
    pub fn release_dir(&self, target_dir: &Path) -> PathBuf {
        if self.is_host() {
            target_dir.join("release")
        } else {
            target_dir.join(self.rust_target).join("release")
        }
    }

    /// `Ok` if this machine can build the platform, or why not and how to fix it.
    pub fn check_buildable(&self) -> Result<(), String> {
        if self.is_host() {
            return Ok(());
        }
        let why = |reason: String| {
            format!(
                "{} ({}) cannot be built here: {reason}",
                self.name, self.rust_target
            )
        };
        if let Some(os) = self.host_os {
            if std::env::consts::OS != os {
                return Err(why(format!(
                    "it is built on {os} only (Apple's SDK); build it there with \
                     `cargo run -p fmu-build --release -- --platforms {}`, then join the \
                     archives with `fmu-build merge`",
                    self.name
                )));
            }
        }
        if !rust_std_installed(self.rust_target) {
            return Err(why(format!(
                "the Rust standard library for {t} is not installed; install it with `rustup target add {t}`",
                t = self.rust_target
            )));
        }
        if !on_path(self.linker) {
            return Err(why(format!(
                "its linker {} is not on PATH; install it with `{}`",
                self.linker, self.linker_install
            )));
        }
        Ok(())
    }
}

/// Whether rustc has the standard library of `target` (its rustlib folder exists).
fn rust_std_installed(target: &str) -> bool {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let Ok(output) = Command::new(rustc).args(["--print", "sysroot"]).output() else {
        return false;
    };
    let sysroot = String::from_utf8_lossy(&output.stdout).trim().to_string();
    Path::new(&sysroot)
        .join("lib/rustlib")
        .join(target)
        .join("lib")
        .is_dir()
}

/// Whether `program` is an executable file in one of the PATH folders.
fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(program).is_file()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn platform_names_are_found_and_unknown_ones_listed() {
        assert_eq!(
            by_name("win64").unwrap().rust_target,
            "x86_64-pc-windows-gnu"
        );
        let message = by_name("win32").unwrap_err();
        assert!(
            message.contains("'win32'")
                && message.contains("linux64, win64, aarch64-linux, darwin64")
        );
    }

    #[test]
    fn binaries_are_told_by_their_folder() {
        assert_eq!(folder_of("binaries/win64/M.dll"), Some("win64"));
        assert_eq!(folder_of("binaries/win64/"), None);
        assert_eq!(folder_of("documentation/index.html"), None);
    }

    #[test]
    fn library_files_follow_each_platforms_convention() {
        let names: Vec<_> = PLATFORMS.iter().map(|p| p.library_file("shaper")).collect();
        assert_eq!(
            names,
            [
                "libshaper.so",
                "shaper.dll",
                "libshaper.so",
                "libshaper.dylib"
            ]
        );
    }

    #[test]
    fn the_host_builds_and_darwin_explains_itself_on_linux() {
        let host = PLATFORMS.iter().find(|p| p.is_host());
        if let Some(host) = host {
            assert_eq!(host.check_buildable(), Ok(()));
        }
        if host_target().contains("linux") {
            let message = by_name("darwin64").unwrap().check_buildable().unwrap_err();
            assert!(message.contains("darwin64") && message.contains("fmu-build merge"));
        }
    }

    #[test]
    fn a_cross_target_names_its_linker_for_cargo() {
        let aarch64 = by_name("aarch64-linux").unwrap();
        let expected = (
            "CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER".to_string(),
            "aarch64-linux-gnu-gcc",
        );
        if !aarch64.is_host() {
            assert_eq!(aarch64.linker_variable(), Some(expected));
        }
    }

    #[test]
    fn a_missing_target_says_how_to_install_it() {
        let bogus = Platform {
            name: "test64",
            fmi2_folder: None,
            fmi3_folder: "test64",
            rust_target: "x86_64-unknown-none-test",
            prefix: "",
            extension: "bin",
            linker: "cc",
            linker_install: "",
            host_os: None,
        };
        let message = bogus.check_buildable().unwrap_err();
        assert!(
            message.contains("rustup target add x86_64-unknown-none-test"),
            "{message}"
        );
    }
}
