//! The FMI 3.0 FMUs imported from Rust with the `fmi` crate's FMI 3.0 side
//! (`Fmi3Import`, `instantiate_cs`, `do_step`), a second importer beside fmpy, against
//! closed forms. Needs the FMUs built first (`scripts/build-fmus`). Run natively, under
//! Wine and under qemu-user by `scripts/cross-test`.

use antisway::fmi::Model;
use antisway::fmus::input_shaper::{vr, InputShaper};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{Fmi3Model, GetSet};
use fmi::traits::FmiImport;

mod common;

use common::{import3, Fmi3, Slave, Version};

/// An initialized instance with the Float64 parameters `reals` and the Enumerations
/// (Int64 in FMI 3.0) `items` set; its steps (`Slave::step`) check the out-arguments of
/// fmi3DoStep: no event, no early return, no termination, the whole step.
fn started(import: &Fmi3Import, reals: &[(u32, f64)], items: &[(u32, i32)]) -> InstanceCS {
    Fmi3::start(import, "rust-import", &|i| {
        for &(vr, value) in reals {
            i.set_reals(&[vr], &[value]);
        }
        for &(vr, item) in items {
            i.set_items(&[vr], &[item]);
        }
    })
}

#[test]
fn the_fmi_crate_reads_the_fmi3_description_we_generate() {
    let import = import3("InputShaper");
    let md = import.model_description();
    assert_eq!(md.model_name, "InputShaper");
    assert_eq!(
        md.instantiation_token,
        antisway::fmi3::instantiation_token(InputShaper::INTERFACE)
    );
}

#[test]
fn zv_step_response_through_the_fmi3_c_abi() {
    // ZV at f_n = 0.5 Hz: impulses 1/2 at t = 0 and 1/2 at t = 1 s, so a unit step gives
    // y = 0.5 on [0, 1) and y = 1 from t = 1 s on; `time` reads the instance's time.
    let import = import3("InputShaper");
    let mut instance = started(&import, &[(vr::F_N, 0.5)], &[]);
    let time_vr = antisway::fmi3::model_description::time_value_reference(InputShaper::INTERFACE);
    let (h, mut t) = (0.1, 0.0);
    for _ in 0..20 {
        instance.set_float64(&[vr::U_X], &[1.0]).unwrap();
        let mut y = [0.0, 0.0];
        instance.get_float64(&[vr::Y_X, time_vr], &mut y).unwrap();
        let expected = if t < 1.0 - 1e-9 { 0.5 } else { 1.0 };
        assert_eq!(y, [expected, t], "t = {t}");
        instance.step(t, h);
        t += h;
    }
}

#[test]
fn the_shaper_design_is_an_int64_enumeration() {
    // ZVD (item 3) at 0.5 Hz spans one period: 2 s, as fmi3GetFloat64 of `duration` says;
    // and the Enumeration reads back through fmi3GetInt64.
    let import = import3("InputShaper");
    let mut instance = started(&import, &[(vr::F_N, 0.5)], &[(vr::SHAPER, 3)]);
    let mut duration = [0.0];
    instance
        .get_float64(&[vr::DURATION], &mut duration)
        .unwrap();
    assert!((duration[0] - 2.0).abs() < 1e-12, "{duration:?}");
    let mut item = [0i64];
    instance.get_int64(&[vr::SHAPER], &mut item).unwrap();
    assert_eq!(item, [3]);
    // Int32 is for Integer variables: an Enumeration through it is refused.
    let mut wrong = [0i32];
    assert!(instance.get_int32(&[vr::SHAPER], &mut wrong).is_err());
}

#[test]
fn motion_profile_through_the_fmi3_c_abi_follows_the_closed_form() {
    // The paper's 8 m move: at 5 s the acceleration phase ends at 0.5 a t^2 = 1.3125 m;
    // from 20.238 s on the girder rests at 8 m.
    use antisway::fmus::motion_profile::vr;
    let import = import3("MotionProfile");
    let mut instance = started(&import, &[], &[]);
    let (mut x, mut t) = ([0.0], 0.0);
    for k in 0..2100 {
        if k == 500 {
            instance.get_float64(&[vr::X_REF], &mut x).unwrap();
            assert!((x[0] - 1.3125).abs() < 1e-12, "x_ref(5 s) = {}", x[0]);
        }
        instance.step(t, 0.01);
        t += 0.01;
    }
    instance.get_float64(&[vr::X_REF], &mut x).unwrap();
    assert_eq!(x[0], 8.0);
}

#[test]
fn crane_through_the_fmi3_c_abi_swings_with_the_pendulum_period() {
    // Kinematic mode (item 3), carts held, released at 0.01 rad: after half a period
    // pi sqrt(l / g) = 1.5858 s the angle is -0.01 rad (small-angle, 6e-6 relative).
    use antisway::fmus::overhead_crane::vr;
    let import = import3("OverheadCrane");
    let mut instance = started(&import, &[(vr::THETA_X_0, 0.01)], &[(vr::MODE, 3)]);
    let half_period = std::f64::consts::PI * (2.5f64 / 9.81).sqrt();
    instance.step(0.0, half_period);
    let mut theta = [0.0];
    instance.get_float64(&[vr::THETA_X], &mut theta).unwrap();
    assert!((theta[0] + 0.01).abs() < 1e-6, "theta_x = {}", theta[0]);
}

#[test]
fn event_mode_is_refused_at_instantiation() {
    // hasEventMode="false": asking for it gets no instance.
    let import = import3("MotionProfile");
    assert!(import
        .instantiate_cs("with-events", false, false, true, false, &[])
        .is_err());
}
