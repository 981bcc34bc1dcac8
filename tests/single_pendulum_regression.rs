//! Without rigging (`l_rigging = 0`, the default) the crane must stay the single pendulum
//! it was before the hook and rigging were added, bit for bit. The hash below was computed
//! by this same run on the crane of commit 9ef167f, the last one without rigging, and
//! checked equal on the crane with it: any change of the single pendulum's arithmetic,
//! however small, changes it. (A deliberate change of the single pendulum must record the
//! new hash and say why in its commit.) The crane's default solver is now Dormand-Prince
//! 8(5,3); the hash of Dormand-Prince 5(4) and RK4 is the one of 9ef167f, and the runs with
//! Dormand-Prince 8(5,3) have their own, recorded when it was added.

use antisway::crane::{Crane, CraneParams, DriveInputs, DriveMode, InputValues, Solver};
use antisway::math;

/// FNV-1a over the bits of every state vector of a 20 s run in each drive mode with each
/// of `solvers`: position references, forces and accelerations that move, and a hoist.
fn run_hash(solvers: &[Solver]) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for mode in [DriveMode::Position, DriveMode::Force, DriveMode::Kinematic] {
        for &solver in solvers {
            let p = CraneParams {
                theta_x_0: 0.05,
                ..Default::default()
            };
            let mut crane = Crane::new(p, mode, solver, 0.0).unwrap();
            for k in 0..2000 {
                let t = k as f64 * 0.01;
                let inputs = DriveInputs::held(InputValues {
                    x_ref: (0.3 * t).min(2.0),
                    y_ref: 0.5 * math::sin(0.2 * t),
                    f_x: 3e3 * math::cos(0.5 * t),
                    f_y: -1e3,
                    a_x: if t < 5.0 { 0.1 } else { 0.0 },
                    a_y: 0.05 * math::sin(0.3 * t),
                    l_dot: if (2.0..4.0).contains(&t) { -0.2 } else { 0.0 },
                });
                crane.advance(0.01, &inputs).unwrap();
                // The rope's part: what the vector held before the swing joined it (a
                // copy of the rope's angles and rates without rigging).
                let v = crane.state_vector();
                let (rope, rest) = v.split_at(antisway::crane::STATE_VECTOR_LEN);
                let s = crane.state();
                assert_eq!(rest[..4], [s[2], s[3], s[6], s[7]]);
                for v in rope {
                    for b in v.to_bits().to_le_bytes() {
                        hash ^= u64::from(b);
                        hash = hash.wrapping_mul(0x0100_0000_01b3);
                    }
                }
            }
        }
    }
    hash
}

#[test]
fn without_rigging_the_crane_is_bit_for_bit_the_single_pendulum_it_was() {
    let dormand_prince = Solver::DormandPrince {
        rtol: 1e-8,
        atol: 1e-10,
    };
    let rk4 = Solver::Rk4 { h_int: 1e-3 };
    assert_eq!(run_hash(&[dormand_prince, rk4]), 0x82ab_d6f2_f65f_8858);
    assert_eq!(run_hash(&[Solver::default()]), 0xd775_9d2e_e91e_3ef5);
}
