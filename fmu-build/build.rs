//! Tells fmu-build which target it runs on (its host platform).
fn main() {
    let target = std::env::var("TARGET").expect("cargo sets TARGET for build scripts");
    println!("cargo:rustc-env=TARGET_TRIPLE={target}");
}
