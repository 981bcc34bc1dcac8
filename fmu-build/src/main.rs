//! fmu-build: compiles each FMU's FMI 2.0 and FMI 3.0 cdylibs in release mode for every
//! platform this machine can build (x86_64 Linux and, cross-compiled, Windows and aarch64
//! Linux), packages the FMI 2.0 archives into `target/fmu/` and the FMI 3.0 ones into
//! `target/fmu/fmi3/`, then the systems of all three, `target/fmu/CraneSystem.ssp` (the
//! paper's experiment) and `target/fmu/CraneHoistingSystem.ssp` (hoisting while
//! travelling, the shaper following the crane's pendulum frequency).
//!
//! ```text
//! cargo run -p fmu-build --release                          # every FMU, every platform it can
//! cargo run -p fmu-build --release -- --platforms linux64   # only these platforms
//! cargo run -p fmu-build --release -- merge A.fmu B.fmu -o OUT.fmu   # join builds
//! cargo run -p fmu-build --release -- descriptions          # rewrite modelDescription/*.xml
//! ```

mod archive;
mod catalogue;
mod documentation;
mod merge;
mod platform;
mod ssp;
mod systems;
mod version;

use antisway::fmi2::model_description;
use catalogue::{Fmu, FMUS};
use platform::{Platform, PLATFORMS};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use version::Version;

/// The workspace root (the parent of this crate).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root.join(p) })
        .unwrap_or_else(|| root.join("target"))
}

/// Compile the cdylibs of all FMUs in release mode for `platform`: of each FMI version
/// that has a folder for it.
fn compile(root: &Path, platform: &Platform) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command
        .current_dir(root)
        .args(["build", "--release", "--locked"]);
    if !platform.is_host() {
        command.args(["--target", platform.rust_target]);
    }
    if let Some((variable, linker)) = platform.linker_variable() {
        if std::env::var_os(&variable).is_none() {
            command.env(variable, linker);
        }
    }
    for version in Version::ALL {
        if version.folder(platform).is_some() {
            for fmu in FMUS {
                command.args(["-p", version.package(fmu)]);
            }
        }
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    status.success().then_some(()).ok_or_else(|| {
        format!(
            "cargo build of the FMU libraries for {} ({}) failed ({status})",
            platform.name, platform.rust_target
        )
    })
}

/// Write `<out_dir>/<modelIdentifier>.fmu` of `version` with the libraries built for
/// those of `platforms` that the version has a folder for.
fn package(
    fmu: &Fmu,
    version: Version,
    platforms: &[&Platform],
    target: &Path,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let interface = fmu.interface;
    interface.validate().map_err(|e| e.to_string())?;
    let mut binaries = Vec::new();
    for platform in platforms {
        let Some(folder) = version.folder(platform) else {
            continue;
        };
        let library = platform
            .release_dir(target)
            .join(platform.library_file(version.library(fmu)));
        let bytes = std::fs::read(&library)
            .map_err(|e| format!("cannot read {}: {e}", library.display()))?;
        let name = format!(
            "binaries/{folder}/{}.{}",
            interface.model_identifier, platform.extension
        );
        binaries.push(archive::Entry::new(&name, bytes));
    }
    let binary_names: Vec<String> = binaries.iter().map(|b| b.name().to_string()).collect();
    let mut files = vec![archive::Entry::new(
        "modelDescription.xml",
        version.model_description(interface).into_bytes(),
    )];
    files.extend(binaries);
    files.push(archive::Entry::new(
        "documentation/index.html",
        documentation::html(interface, version.label(), &binary_names).into_bytes(),
    ));
    let path = out_dir.join(format!("{}.fmu", interface.model_identifier));
    archive::write(&path, &files).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

/// The platforms to build: those asked for (each must be buildable here), or by default
/// every platform this machine can build, with a note on each it cannot.
fn choose_platforms(requested: Option<&str>) -> Result<Vec<&'static Platform>, String> {
    if let Some(list) = requested {
        let named: Vec<&Platform> = list
            .split(',')
            .map(|name| platform::by_name(name.trim()))
            .collect::<Result<_, _>>()?;
        // In the packing order, each once.
        let chosen: Vec<&Platform> = PLATFORMS.iter().filter(|p| named.contains(p)).collect();
        for p in &chosen {
            p.check_buildable()?;
        }
        return Ok(chosen);
    }
    let mut chosen = Vec::new();
    for p in PLATFORMS {
        match p.check_buildable() {
            Ok(()) => chosen.push(p),
            Err(why) => println!("Not built: {why}"),
        }
    }
    if chosen.is_empty() {
        return Err(format!(
            "none of the platforms can be built on this machine ({})",
            platform::host_target()
        ));
    }
    Ok(chosen)
}

fn build_all(requested_platforms: Option<&str>) -> Result<(), String> {
    let root = workspace_root();
    let target = target_dir(&root);
    let platforms = choose_platforms(requested_platforms)?;
    for platform in &platforms {
        compile(&root, platform)?;
    }
    println!("Built:");
    for version in Version::ALL {
        let out_dir = version.out_dir(&target);
        std::fs::create_dir_all(&out_dir)
            .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
        let folders: Vec<&str> = platforms.iter().filter_map(|p| version.folder(p)).collect();
        for fmu in FMUS {
            let path = package(fmu, version, &platforms, &target, &out_dir)?;
            let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
            let shown = path.strip_prefix(&root).unwrap_or(&path);
            println!(
                "  {}  {} kB  {} {}  {} variables  platforms {}",
                shown.display(),
                size.div_ceil(1024),
                version.token_name(),
                version.token(fmu.interface),
                fmu.interface.variables.len(),
                folders.join(", ")
            );
        }
    }
    let out_dir = Version::Fmi2.out_dir(&target);
    for system in systems::SYSTEMS {
        match ssp::write(system, &out_dir, FMUS)? {
            ssp::Outcome::Written(path) => {
                let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
                let shown = path.strip_prefix(&root).unwrap_or(&path);
                println!(
                    "  {}  {} kB  SSP 1.0: {} connections between {}",
                    shown.display(),
                    size.div_ceil(1024),
                    system.connections.len(),
                    system
                        .components
                        .iter()
                        .map(|c| c.name)
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
            ssp::Outcome::Skipped(reason) => {
                println!("Not built: {} ({reason})", ssp::file_name(system));
            }
        }
    }
    Ok(())
}

/// Rewrite the checked-in model descriptions (FMI 2.0 in `modelDescription/`, FMI 3.0 in
/// `modelDescription/fmi3/`) from the interface tables.
fn write_descriptions() -> Result<(), String> {
    let root = workspace_root();
    for fmu in FMUS {
        fmu.interface.validate().map_err(|e| e.to_string())?;
        let id = fmu.interface.model_identifier;
        let versions = [
            (
                format!("modelDescription/{id}.xml"),
                model_description(fmu.interface),
            ),
            (
                format!("modelDescription/fmi3/{id}.xml"),
                antisway::fmi3::model_description(fmu.interface),
            ),
        ];
        for (relative, text) in versions {
            let path = root.join(&relative);
            std::fs::create_dir_all(path.parent().expect("a file in a folder"))
                .map_err(|e| format!("cannot create the folder of {}: {e}", path.display()))?;
            std::fs::write(&path, text)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("wrote {relative}");
        }
    }
    Ok(())
}

const USAGE: &str = "usage: fmu-build [build] [--platforms P1,P2]
       fmu-build merge A.fmu B.fmu ... -o OUT.fmu
       fmu-build descriptions
  build         compile and package every FMU into target/fmu/ (FMI 2.0) and
                target/fmu/fmi3/ (FMI 3.0), the default, for every platform this machine
                can build (linux64, win64, aarch64-linux), or for --platforms
  merge         one FMU with the binaries of all inputs (builds of the same model
                description made on other machines, e.g. darwin64 on a Mac)
  descriptions  rewrite modelDescription/*.xml (FMI 2.0) and modelDescription/fmi3/*.xml
                (FMI 3.0) from the interface tables";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] | ["build"] => build_all(None),
        ["--platforms", list] | ["build", "--platforms", list] => build_all(Some(list)),
        ["merge", rest @ ..] => merge::run(rest),
        ["descriptions"] => write_descriptions(),
        ["-h" | "--help" | "help"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmu-build: {message}");
            ExitCode::FAILURE
        }
    }
}
