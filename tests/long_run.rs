//! The long run: 24 hours of simulated time at a 10 ms communication step (8.64 million
//! steps) of the paper's chain MotionProfile -> InputShaper -> OverheadCrane, all three
//! through the C ABI of the built FMUs (imported with the `fmi` crate; needs
//! `scripts/build-fmus` first). The crane moves back and forth: every 30 s a leg of the
//! paper's profile (8 m on x, 4 m on y, v_max = 0.525 m/s, a_max = 0.105 m/s^2, 20.24 s),
//! shaped by EI at the design frequency (3.17 s), out and back, 2,880 legs.
//!
//! Checked at every step: all 14 crane outputs are finite, the cart speeds and rope
//! angles stay within their allowances and the energy E within the bound derived below.
//! Checked at the end against t = 1 h (the same phase of an out-and-back pair): the
//! serialized FMU states of all three FMUs have the same size and the resident memory of
//! the process has grown by less than `RSS_SLACK`.
//!
//! The crane integrates with RK4 at h_int = 10 ms, one RK4 step per communication step
//! (h omega_c = 0.1 for the PD loop's omega_c = 9.9 rad/s): the run takes about 20 s, in a
//! debug as in a release build since the models run in the release-built FMUs. With the
//! default Dormand-Prince it takes about 60 s and gives the same extremes (max E within
//! 0.1 J, the angles to 4 digits).
//!
//! Ignored by default, and run by scripts/test with
//! `cargo test --test long_run -- --ignored` (add `--nocapture` for the figures).
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::fmus::{input_shaper, motion_profile, overhead_crane};
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use std::time::Instant;

const H: f64 = 0.01;
const SIMULATED: f64 = 24.0 * 3600.0;
/// Steps per leg: one move of the profile, shaped, and the rest of 30 s at rest.
const LEG_STEPS: u64 = 3_000;
/// The step at which the reference figures are taken: 1 h, 120 legs (an even number, as
/// at the end, so that the crane is at the same end of its travel).
const HOUR_STEPS: u64 = 360_000;
const V_MAX: f64 = 0.525;
const A_MAX: f64 = 0.105;
const TRAVEL: [f64; 2] = [8.0, 4.0];
/// The EI item of the InputShaper's `shaper`.
const EI: i32 = 6;
/// The cart speed allowance: twice the profile's cruise velocity. The shaped reference
/// never moves faster than v_max (the shaper is a convex combination of delayed copies of
/// the profile) and the PD drive overshoots it by a few percent at most.
const SPEED_ALLOWANCE: f64 = 2.0 * V_MAX;
/// The rope angle allowance, 0.1 rad (5.7 deg): the quasi-static angle at a_max is
/// a_max / g = 0.011 rad and an unshaped start swings to twice that.
const ANGLE_ALLOWANCE: f64 = 0.1;
/// Allowed growth of the resident set between 1 h and 24 h.
const RSS_SLACK: u64 = 1 << 20;

mod common;

use common::import;

/// `instance` (fresh or reset) initialized from `t0` with the `reals` and `integers` set.
fn initialize(instance: &mut InstanceCS, t0: f64, reals: &[(u32, f64)], integers: &[(u32, i32)]) {
    instance.setup_experiment(None, t0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    for &(vr, value) in reals {
        instance.set_real(&[vr], &[value]).unwrap();
    }
    for &(vr, value) in integers {
        instance.set_integer(&[vr], &[value]).unwrap();
    }
    instance.exit_initialization_mode().unwrap();
}

/// Start leg `leg` of the profile at `t0`: out (+TRAVEL) on even legs, back on odd ones.
fn start_leg(profile: &mut InstanceCS, leg: u64, t0: f64) {
    use motion_profile::vr;
    let sign = if leg.is_multiple_of(2) { 1.0 } else { -1.0 };
    let reals = [
        (vr::X, sign * TRAVEL[0]),
        (vr::Y, sign * TRAVEL[1]),
        (vr::V_MAX, V_MAX),
        (vr::A_MAX, A_MAX),
        (vr::T_START, t0),
    ];
    initialize(profile, t0, &reals, &[]);
}

/// Where leg `leg` starts from.
fn leg_origin(leg: u64) -> [f64; 2] {
    if leg.is_multiple_of(2) {
        [0.0, 0.0]
    } else {
        TRAVEL
    }
}

fn state_size(instance: &mut InstanceCS) -> usize {
    let state = instance.get_fmu_state().unwrap();
    instance.serialize_fmu_state(&state).unwrap().len()
}

/// Resident set size of this process in bytes.
fn rss() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

/// The most energy the crane can have with both carts at `SPEED_ALLOWANCE` and the rope at
/// `ANGLE_ALLOWANCE` on both axes, from its parameters `[M_x, M_y, m, l, g]`.
///
/// E = T + V with T = M_x v_x^2 / 2 + M_y v_y^2 / 2 + m |v_p|^2 / 2 and V = m g z_p,
/// z_p = -l cos(theta_x) cos(theta_y) (zero potential at the suspension height). With
/// |v_x|, |v_y| <= S the suspension point moves at most sqrt(2) S; a pendulum that swings
/// to at most phi (cos phi = cos^2 of the angle allowance) moves relative to it at most
/// sqrt(2 g l (1 - cos phi)), the speed it gains falling from phi. So
///
///   E <= (M_x + M_y) S^2 / 2 + m (sqrt(2) S + sqrt(2 g l (1 - cos phi)))^2 / 2 - m g l cos phi.
///
/// At rest E = -m g l; the default crane (-171,675 J at rest) gets the bound -146,653 J,
/// while the run peaks at about -168,123 J (both axes at cruise speed).
fn energy_bound([m_x, m_y, m, l, g]: [f64; 5]) -> f64 {
    let s = SPEED_ALLOWANCE;
    let cos_phi = ANGLE_ALLOWANCE.cos().powi(2);
    let swing = (2.0 * g * l * (1.0 - cos_phi)).sqrt();
    0.5 * (m_x + m_y) * s * s + 0.5 * m * (2f64.sqrt() * s + swing).powi(2) - m * g * l * cos_phi
}

#[derive(Debug, Default)]
struct Extremes {
    speed: f64,
    angle: f64,
    energy: f64,
}

#[test]
#[ignore = "24 h of simulated time (about 20 s): run with cargo test --test long_run -- --ignored"]
fn a_day_of_shaped_moves_stays_finite_bounded_and_constant_in_memory() {
    use overhead_crane::vr as c;
    let wall = Instant::now();
    let (profile_fmu, shaper_fmu, crane_fmu) = (
        import("MotionProfile"),
        import("InputShaper"),
        import("OverheadCrane"),
    );
    let mut profile = profile_fmu.instantiate_cs("profile", false, false).unwrap();
    let mut shaper = shaper_fmu.instantiate_cs("shaper", false, false).unwrap();
    let mut crane = crane_fmu.instantiate_cs("crane", false, false).unwrap();
    start_leg(&mut profile, 0, 0.0);
    initialize(&mut shaper, 0.0, &[], &[(input_shaper::vr::SHAPER, EI)]);
    // Position mode (the default); RK4 with h_int = 10 ms.
    initialize(&mut crane, 0.0, &[(c::H_INT, 0.01)], &[(c::SOLVER, 1)]);

    let mut parameters = [0.0; 5];
    crane
        .get_real(&[c::M_X, c::M_Y, c::M, c::L, c::G], &mut parameters)
        .unwrap();
    let bound = energy_bound(parameters);
    let outputs: Vec<u32> = (c::X..=c::E).collect();
    let at = |vr: u32| (vr - c::X) as usize;

    let steps = (SIMULATED / H).round() as u64;
    assert_eq!(steps, 8_640_000);
    let mut extremes = Extremes {
        energy: f64::NEG_INFINITY,
        ..Extremes::default()
    };
    let mut y = vec![0.0; outputs.len()];
    let mut after_an_hour = None;
    for k in 0..steps {
        let t = k as f64 * H;
        let leg = k / LEG_STEPS;
        if k % LEG_STEPS == 0 && k > 0 {
            profile.reset().unwrap();
            start_leg(&mut profile, leg, t);
        }
        if k == HOUR_STEPS {
            let sizes = [
                state_size(&mut profile),
                state_size(&mut shaper),
                state_size(&mut crane),
            ];
            after_an_hour = Some((sizes, rss()));
        }
        // Gauss-Seidel as in examples/paper.py: profile -> shaper -> crane, then step all.
        let mut r = [0.0; 2];
        profile
            .get_real(
                &[motion_profile::vr::X_REF, motion_profile::vr::Y_REF],
                &mut r,
            )
            .unwrap();
        let origin = leg_origin(leg);
        let u = [origin[0] + r[0], origin[1] + r[1]];
        shaper
            .set_real(&[input_shaper::vr::U_X, input_shaper::vr::U_Y], &u)
            .unwrap();
        let mut shaped = [0.0; 2];
        shaper
            .get_real(&[input_shaper::vr::Y_X, input_shaper::vr::Y_Y], &mut shaped)
            .unwrap();
        crane.set_real(&[c::X_REF, c::Y_REF], &shaped).unwrap();
        profile.do_step(t, H, true).unwrap();
        shaper.do_step(t, H, true).unwrap();
        crane.do_step(t, H, true).unwrap();

        crane.get_real(&outputs, &mut y).unwrap();
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            panic!("t = {}: output {} = {}", t + H, outputs[i], y[i]);
        }
        let speed = y[at(c::V_X)].abs().max(y[at(c::V_Y)].abs());
        let angle = y[at(c::THETA_X)].abs().max(y[at(c::THETA_Y)].abs());
        let energy = y[at(c::E)];
        extremes.speed = extremes.speed.max(speed);
        extremes.angle = extremes.angle.max(angle);
        extremes.energy = extremes.energy.max(energy);
        assert!(
            speed <= SPEED_ALLOWANCE && angle <= ANGLE_ALLOWANCE && energy <= bound,
            "t = {}: speed {speed} m/s, angle {angle} rad, E = {energy} J (bound {bound} J)",
            t + H
        );
    }
    // At the end the crane is back at the origin, at rest.
    assert!(
        y[at(c::X)].abs() < 1e-3 && y[at(c::Y)].abs() < 1e-3,
        "{y:?}"
    );

    let sizes = [
        state_size(&mut profile),
        state_size(&mut shaper),
        state_size(&mut crane),
    ];
    let rss_end = rss();
    let (sizes_hour, rss_hour) = after_an_hour.unwrap();
    println!(
        "long run: {steps} steps in {:.1} s; max |v| = {:.4} m/s (allowance {SPEED_ALLOWANCE}), \
         max |theta| = {:.5} rad (allowance {ANGLE_ALLOWANCE}), max E = {:.1} J \
         (bound {bound:.1} J, at rest {:.1} J); serialized states (profile, shaper, crane) \
         {sizes_hour:?} bytes at 1 h, {sizes:?} at 24 h; RSS {rss_hour} B at 1 h, {rss_end} B \
         at 24 h",
        wall.elapsed().as_secs_f64(),
        extremes.speed,
        extremes.angle,
        extremes.energy,
        -parameters[2] * parameters[4] * parameters[3],
    );
    assert_eq!(sizes, sizes_hour, "the serialized FMU states grew");
    assert!(
        rss_end <= rss_hour + RSS_SLACK,
        "resident memory grew from {rss_hour} B at 1 h to {rss_end} B at 24 h"
    );
}
