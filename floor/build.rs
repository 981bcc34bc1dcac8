//! Compiles the C side of the benchmark with -O2: the plain-C crane and the FMU harness
//! into a static library, the minimal feedthrough FMU into a shared library whose path
//! reaches the crate as `FEEDTHROUGH_FMU`.

use std::path::PathBuf;
use std::process::Command;

fn main() {
    for file in [
        "c/floor.h",
        "c/crane.c",
        "c/harness.c",
        "c/feedthrough_fmu.c",
    ] {
        println!("cargo:rerun-if-changed={file}");
    }
    cc::Build::new()
        .files(["c/crane.c", "c/harness.c"])
        .opt_level(2)
        .warnings(true)
        .compile("floor_c");
    println!("cargo:rustc-link-lib=dl");
    println!("cargo:rustc-link-lib=m");

    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let library = out.join("libfeedthrough.so");
    let compiler = cc::Build::new().opt_level(2).get_compiler();
    let status = Command::new(compiler.path())
        .args(["-O2", "-shared", "-fPIC", "-fvisibility=hidden", "-o"])
        .arg(&library)
        .arg("c/feedthrough_fmu.c")
        .arg("-lm")
        .status()
        .expect("the C compiler runs");
    assert!(status.success(), "compiling c/feedthrough_fmu.c failed");
    println!("cargo:rustc-env=FEEDTHROUGH_FMU={}", library.display());
}
