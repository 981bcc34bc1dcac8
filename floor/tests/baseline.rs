//! The plain-C crane of the floor benchmark computes what the Rust crane computes, so the
//! benchmark compares the same work.

use antisway::crane::dynamics::EquationsOfMotion;
use antisway::crane::{Crane, CraneParams, DriveInputs, DriveMode, InputValues, Rope, Solver};
use floor::CCrane;

/// A tiny deterministic PRNG (xorshift64): uniform numbers in [-1, 1).
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        2.0 * ((self.0 >> 11) as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// A random state with angles up to 1 rad and rates up to 1.5 rad/s, and references.
fn random_case(rng: &mut XorShift) -> ([f64; 8], [f64; 2]) {
    let mut r = || rng.next();
    let s = [
        5.0 * r(),
        3.0 * r(),
        r(),
        r(),
        r(),
        r(),
        1.5 * r(),
        1.5 * r(),
    ];
    (s, [8.0 * r(), 4.0 * r()])
}

#[test]
fn the_c_right_hand_side_equals_the_rust_equations_of_motion() {
    // 1000 random states, the paper's crane with a force limit of 5e4 N (so some forces
    // saturate): the accelerations agree to 1e-12 relative (both are the same closed form
    // up to rounding, ~1e-15).
    let p = CraneParams {
        f_max: Some(5e4),
        ..CraneParams::default()
    };
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    for _ in 0..1000 {
        let (s, [x_ref, y_ref]) = random_case(&mut rng);
        let mut c = CCrane::new(&p, 1e-3, s);
        c.set_references(x_ref, y_ref);
        let ds = c.rhs(&s);
        let limit = p.force_limit();
        let f = [
            (p.k_p_x * (x_ref - s[0]) - p.k_d_x * s[4]).clamp(-limit, limit),
            (p.k_p_y * (y_ref - s[1]) - p.k_d_y * s[5]).clamp(-limit, limit),
        ];
        let acc = EquationsOfMotion::at(&p, &Rope::fixed(p.l), &s)
            .with_forces(f)
            .unwrap();
        assert_eq!(&ds[..4], &s[4..], "the rates are the state's velocities");
        for (c, rust) in ds[4..].iter().zip(acc.q_dd) {
            assert!(
                (c - rust).abs() <= 1e-12 * rust.abs().max(1.0),
                "C {c} against Rust {rust} at {s:?}"
            );
        }
    }
}

#[test]
fn a_c_step_equals_a_rust_rk4_step() {
    // One 10 ms step of RK4 at 1 ms from 200 random states: the same arithmetic up to the
    // order of the sums, so the states agree to 1e-12 (relative, at least 1 absolute).
    let p = CraneParams::default();
    let mut rng = XorShift(0x2545_F491_4F6C_DD1D);
    let mut rust = Crane::new(p, DriveMode::Position, Solver::Rk4 { h_int: 1e-3 }, 0.0).unwrap();
    for _ in 0..200 {
        let (s, [x_ref, y_ref]) = random_case(&mut rng);
        let mut c = CCrane::new(&p, 1e-3, s);
        c.set_references(x_ref, y_ref);
        c.step(0.01);
        let mut saved = vec![0.0];
        saved.extend_from_slice(&s);
        saved.extend_from_slice(&[0.0, p.l, s[2], s[3], s[6], s[7]]);
        saved.resize(rust.state_vector_len(), 0.0); // no held inputs
        rust.restore(&saved).unwrap();
        let drive = DriveInputs::held(InputValues {
            x_ref,
            y_ref,
            ..InputValues::default()
        });
        rust.advance(0.01, &drive).unwrap();
        for (c, r) in c.state().iter().zip(rust.state()) {
            assert!(
                (c - r).abs() <= 1e-12 * r.abs().max(1.0),
                "C {c} against Rust {r}"
            );
        }
    }
}
