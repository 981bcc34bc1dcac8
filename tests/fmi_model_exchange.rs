//! OverheadCrane.fmu and MotionProfile.fmu through the `fmi` crate's Model Exchange
//! importer: a master's own classical RK4 over fmi2SetTime / fmi2SetContinuousStates /
//! fmi2GetDerivatives, held against the co-simulation interface of the same FMU and
//! against the pendulum's closed form; the profile's time events against its corners.
//! Needs the FMUs built first (`scripts/build-fmus`).

use antisway::fmus::motion_profile::vr as profile;
use antisway::fmus::overhead_crane::vr as crane;
use fmi::fmi2::instance::{CoSimulation, Common, ModelExchange};
use fmi::EventFlags;

mod common;

use common::{import, rk4, start_me as started, STATES};

const KINEMATIC: i32 = 3;

#[test]
fn a_masters_rk4_swings_the_crane_with_the_pendulum_period() {
    // Kinematic mode, carts held, released at 0.01 rad: after half a period
    // pi sqrt(l / g) = 1.5858 s the angle is -0.01 rad (small-angle amplitude error
    // theta^2 / 16 ~ 6e-6 relative), as the CS test in fmi_import.rs finds.
    let import = import("OverheadCrane");
    let start = [(crane::THETA_X_0, 0.01)];
    let (mut me, _) = started(&import, &start, &[(crane::MODE, KINEMATIC)]);
    let half_period = std::f64::consts::PI * (2.5f64 / 9.81).sqrt();
    let x = rk4(&mut me, 0.0, half_period, 2000);
    assert!((x[2] + 0.01).abs() < 1e-6, "theta_x = {}", x[2]);
    // The outputs follow the states the master set.
    let mut theta = [0.0];
    me.get_real(&[crane::THETA_X], &mut theta).unwrap();
    assert_eq!(theta[0], x[2]);
}

#[test]
fn model_exchange_and_co_simulation_agree_on_a_two_mode_swing() {
    // A hook (700 kg) on 1.5 m of rigging, force mode with no force: the two-mode free
    // swing from 0.1 rad for 3 s. RK4 at 1 ms (error ~ (2 pi f_mode2 h)^4 / 120 per
    // period, 1e-10 here) against the crane's own Dormand-Prince at rtol 1e-10: the same
    // right-hand side, so the states agree to 1e-8; and energy is conserved.
    const FORCE: i32 = 2;
    let import = import("OverheadCrane");
    let reals = [
        (crane::THETA_X_0, 0.1),
        (crane::THETA_Y_0, -0.05),
        (crane::M_HOOK, 700.0),
        (crane::L_RIGGING, 1.5),
        (crane::RTOL, 1e-10),
        (crane::ATOL, 1e-12),
    ];
    let integers = [(crane::MODE, FORCE)];
    let (mut me, _) = started(&import, &reals, &integers);
    let mut energy = [[0.0]; 2];
    me.get_real(&[crane::E], &mut energy[0]).unwrap();
    let x = rk4(&mut me, 0.0, 3.0, 3000);
    me.get_real(&[crane::E], &mut energy[1]).unwrap();
    assert!(
        (energy[1][0] - energy[0][0]).abs() < 1e-9 * energy[0][0].abs(),
        "{energy:?}"
    );

    let mut cs = import.instantiate_cs("rust-cs", false, false).unwrap();
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    for &(vr, value) in &reals {
        cs.set_real(&[vr], &[value]).unwrap();
    }
    cs.set_integer(&[crane::MODE], &[FORCE]).unwrap();
    cs.exit_initialization_mode().unwrap();
    for k in 0..300 {
        cs.do_step(k as f64 * 0.01, 0.01, true).unwrap();
    }
    let state_vrs = [
        crane::X,
        crane::Y,
        crane::THETA_X,
        crane::THETA_Y,
        crane::V_X,
        crane::V_Y,
        crane::OMEGA_X,
        crane::OMEGA_Y,
        crane::L_ROPE,
        crane::PHI_X,
        crane::PHI_Y,
        crane::OMEGA_PHI_X,
        crane::OMEGA_PHI_Y,
    ];
    let mut reached = [0.0; STATES];
    cs.get_real(&state_vrs, &mut reached).unwrap();
    for k in 0..STATES {
        assert!(
            (x[k] - reached[k]).abs() < 1e-8,
            "state {k}: ME {}, CS {}",
            x[k],
            reached[k]
        );
    }
}

#[test]
fn the_profile_announces_each_corner_as_the_next_time_event() {
    // The paper's move, v_max 0.525 m/s, a_max 0.105 m/s^2: ramps of 5 s; y (4 m) brakes
    // from 7.619 s and stops at 12.619 s, x (8 m) brakes from 15.238 s and stops at
    // 20.238 s. The master jumps from event to event: the events are those corners (the
    // values on both sides of each are checked in test_model_exchange.py), and at the end
    // the girder's reference is its target.
    let import = import("MotionProfile");
    let (mut me, mut flags) = started(&import, &[], &[]);
    let (v, a) = (0.525, 0.105);
    let ramp = v / a;
    let braking = |d: f64| ramp + (d - v * v / a) / v;
    let expected = [
        ramp,
        braking(4.0),
        braking(4.0) + ramp,
        braking(8.0),
        braking(8.0) + ramp,
    ];
    let mut seen = Vec::new();
    while let Some(t) = flags.next_event_time {
        seen.push(t);
        me.set_time(t).unwrap();
        me.enter_event_mode().unwrap();
        flags = EventFlags::default();
        me.new_discrete_states(&mut flags).unwrap();
        me.enter_continuous_time_mode().unwrap();
    }
    assert_eq!(seen.len(), expected.len(), "{seen:?}");
    for (t, e) in seen.iter().zip(expected) {
        assert!((t - e).abs() < 1e-12, "event at {t}, corner at {e}");
    }
    let mut x = [0.0];
    me.get_real(&[profile::X_REF], &mut x).unwrap();
    assert_eq!(x[0], 8.0);
}
