//! InputShaper.fmu imported from Rust with the `fmi` crate (fmi-rs), a second importer
//! beside fmpy. Needs the FMU built first (`scripts/build-fmus`).
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::fmi::Model;
use antisway::fmus::input_shaper::{vr, InputShaper};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};

mod common;

use common::import;

/// An initialized InputShaper with `f_n` set, ready to step from t = 0.
fn started(import: &Fmi2Import, f_n: f64) -> InstanceCS {
    started_with(import, &[(vr::F_N, f_n)], &[])
}

#[test]
fn the_fmi_crate_reads_the_description_we_generate() {
    let import = import("InputShaper");
    let md = import.model_description();
    assert_eq!(md.model_name, "InputShaper");
    assert_eq!(md.guid, antisway::fmi2::guid(InputShaper::INTERFACE));
}

#[test]
fn zv_step_response_through_the_c_abi() {
    // ZV at f_n = 0.5 Hz: impulses 1/2 at t = 0 and 1/2 at t = 1 s (half a period), so a
    // unit step at t = 0 gives y = 0.5 on [0, 1) and y = 1 from t = 1 s on.
    let import = import("InputShaper");
    let mut instance = started(&import, 0.5);

    let h = 0.1;
    let mut outputs = Vec::new();
    for k in 0..20 {
        let t = k as f64 * h;
        instance.set_real(&[vr::U_X], &[1.0]).unwrap();
        let mut y = [0.0];
        instance.get_real(&[vr::Y_X], &mut y).unwrap();
        outputs.push((t, y[0]));
        instance.do_step(t, h, true).unwrap();
    }
    for (t, y) in outputs {
        let expected = if t < 1.0 - 1e-9 { 0.5 } else { 1.0 };
        assert_eq!(y, expected, "t = {t}");
    }
}

#[test]
fn serialized_state_round_trips_through_the_fmi_crate() {
    let import = import("InputShaper");
    let mut instance = started(&import, 0.3153);
    let mut t = 0.0;
    let run = |instance: &mut InstanceCS, t: &mut f64, n: usize| {
        let mut out = Vec::new();
        for _ in 0..n {
            instance.set_real(&[vr::U_X], &[(*t * 2.0).sin()]).unwrap();
            instance.do_step(*t, 0.05, true).unwrap();
            *t += 0.05;
            let mut y = [0.0];
            instance.get_real(&[vr::Y_X], &mut y).unwrap();
            out.push(y[0]);
        }
        out
    };
    run(&mut instance, &mut t, 30);
    let state = instance.get_fmu_state().unwrap();
    let bytes = instance.serialize_fmu_state(&state).unwrap();
    let t_saved = t;
    let first = run(&mut instance, &mut t, 50);
    let restored = instance.deserialize_fmu_state(&bytes).unwrap();
    instance.set_fmu_state(&restored).ok().unwrap();
    t = t_saved;
    let again = run(&mut instance, &mut t, 50);
    assert_eq!(first, again);
}

/// An initialized instance with the Real parameters `reals` and the
/// Integer (Enumeration) parameters `integers` set.
fn started_with(import: &Fmi2Import, reals: &[(u32, f64)], integers: &[(u32, i32)]) -> InstanceCS {
    let mut instance = import.instantiate_cs("rust-import", false, false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    for &(vr, value) in reals {
        instance.set_real(&[vr], &[value]).unwrap();
    }
    for &(vr, value) in integers {
        instance.set_integer(&[vr], &[value]).unwrap();
    }
    instance.exit_initialization_mode().unwrap();
    instance
}

#[test]
fn motion_profile_through_the_c_abi_follows_the_closed_form() {
    // The paper's 8 m move: at 5 s the acceleration phase ends at 0.5 a t^2 = 1.3125 m;
    // from 5 s + 10.238 s + 5 s = 20.238 s on the girder rests at 8 m.
    use antisway::fmus::motion_profile::vr;
    let import = import("MotionProfile");
    let mut instance = started_with(&import, &[], &[]);
    let mut x = [0.0];
    for k in 0..2100 {
        let t = k as f64 * 0.01;
        if k == 500 {
            instance.get_real(&[vr::X_REF], &mut x).unwrap();
            assert!((x[0] - 1.3125).abs() < 1e-12, "x_ref(5 s) = {}", x[0]);
        }
        instance.do_step(t, 0.01, true).unwrap();
    }
    instance.get_real(&[vr::X_REF], &mut x).unwrap();
    assert_eq!(x[0], 8.0);
}

#[test]
fn crane_through_the_c_abi_swings_with_the_pendulum_period() {
    // Kinematic mode, carts held (a = 0), released at 0.01 rad: after half a period
    // pi sqrt(l / g) = 1.5858 s the angle is -0.01 rad (small-angle, amplitude error
    // theta^2/16 ~ 6e-6 relative).
    use antisway::fmus::overhead_crane::vr;
    let import = import("OverheadCrane");
    const KINEMATIC: i32 = 3;
    let mut instance = started_with(&import, &[(vr::THETA_X_0, 0.01)], &[(vr::MODE, KINEMATIC)]);
    let half_period = std::f64::consts::PI * (2.5f64 / 9.81).sqrt();
    instance.do_step(0.0, half_period, true).unwrap();
    let mut theta = [0.0];
    instance.get_real(&[vr::THETA_X], &mut theta).unwrap();
    assert!((theta[0] + 0.01).abs() < 1e-6, "theta_x = {}", theta[0]);
}
