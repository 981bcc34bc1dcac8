//! fmi2DoStep of the OverheadCrane through the C ABI of the built OverheadCrane.fmu,
//! against the same step on the Rust model directly, for both solvers: RK4 with
//! h_int = 1 ms and Dormand-Prince with rtol = 1e-8. A co-simulation step is: set both
//! position references, step 10 ms, read both rope angles. The references step to
//! (x_ref, y_ref) = (8, 4) m and back to 0 every 10 s, so the steps keep covering the
//! transient rather than a crane at rest.
//!
//! Run with `cargo bench --bench crane_step` after `scripts/build-fmus`. Besides
//! criterion's report it prints both figures measured side by side with their ratio, what
//! the platform-independent `sin_cos` of src/math.rs (libm) costs against the platform's
//! (glibc's here), and then a work-precision table of both solvers on the Rust crane model.

use antisway::crane::{Crane, CraneParams, DriveInputs, DriveMode, InputValues, Solver};
use antisway::fmi::{Model, ValueReference, Values};
use antisway::fmus::overhead_crane::{vr, OverheadCrane};
use criterion::{criterion_group, Criterion};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

mod common;

const H: f64 = 0.01;
/// The references step up and back down every `HALF_PERIOD` seconds.
const HALF_PERIOD: f64 = 10.0;
/// Steps in one up-and-down period of the references.
const PERIOD_STEPS: u32 = 2_000;

/// The two benchmarked solver settings, as FMU parameters.
#[derive(Clone, Copy)]
enum Case {
    /// RK4 with h_int = 1 ms.
    Rk4,
    /// Dormand-Prince with rtol = 1e-8 (and atol = 1e-10).
    DormandPrince,
}

impl Case {
    const ALL: [Self; 2] = [Self::Rk4, Self::DormandPrince];

    fn name(self) -> &'static str {
        match self {
            Self::Rk4 => "RK4 h_int = 1 ms",
            Self::DormandPrince => "Dormand-Prince rtol = 1e-8",
        }
    }

    /// `(solver item, [(vr, value)])`: the Enumeration item and the Real parameters.
    fn parameters(self) -> (i32, &'static [(ValueReference, f64)]) {
        match self {
            Self::Rk4 => (1, &[(vr::H_INT, 1e-3)]),
            Self::DormandPrince => (2, &[(vr::RTOL, 1e-8), (vr::ATOL, 1e-10)]),
        }
    }
}

/// The position references at time `t`: a step to (8, 4) m, back to 0 after
/// `HALF_PERIOD`, and so on.
fn references(t: f64) -> [f64; 2] {
    if (t / HALF_PERIOD).floor() as i64 % 2 == 0 {
        [8.0, 4.0]
    } else {
        [0.0, 0.0]
    }
}

fn fmu_instance(import: &Fmi2Import, case: Case) -> InstanceCS {
    let (solver, reals) = case.parameters();
    let mut instance = import.instantiate_cs("bench", false, false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.set_integer(&[vr::SOLVER], &[solver]).unwrap();
    for &(vr, value) in reals {
        instance.set_real(&[vr], &[value]).unwrap();
    }
    instance.exit_initialization_mode().unwrap();
    instance
}

/// One co-simulation step through the C ABI.
fn fmu_step(instance: &mut InstanceCS, t: f64) -> f64 {
    instance
        .set_real(&[vr::X_REF, vr::Y_REF], &references(t))
        .unwrap();
    instance.do_step(t, H, true).unwrap();
    let mut y = [0.0; 2];
    instance
        .get_real(&[vr::THETA_X, vr::THETA_Y], &mut y)
        .unwrap();
    y[0]
}

/// The same step on the model directly: inputs into the values, step, outputs out.
struct Direct {
    model: OverheadCrane,
    values: Values,
}

impl Direct {
    fn new(case: Case) -> Self {
        let (solver, reals) = case.parameters();
        let mut values = Values::start(OverheadCrane::INTERFACE);
        values.set_integer(vr::SOLVER, solver);
        for &(vr, value) in reals {
            values.set_real(vr, value);
        }
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        Self { model, values }
    }

    fn step(&mut self, t: f64) -> f64 {
        let [x_ref, y_ref] = references(t);
        self.values.set_real(vr::X_REF, x_ref);
        self.values.set_real(vr::Y_REF, y_ref);
        self.model.do_step(&self.values, t, H).unwrap();
        self.model.calculate(&mut self.values);
        self.values.real(vr::THETA_X)
    }
}

fn bench(c: &mut Criterion) {
    let import = common::import("OverheadCrane");
    for case in Case::ALL {
        let mut instance = fmu_instance(&import, case);
        let mut direct = Direct::new(case);
        common::bench_pair(
            c,
            &format!(
                "crane step ({}, set 2 inputs + doStep + get 2 outputs)",
                case.name()
            ),
            common::clocked(H, |t| fmu_step(&mut instance, t)),
            common::clocked(H, |t| direct.step(t)),
        );
    }
}

/// Both paths measured alternately in one run, over whole periods of the references.
fn side_by_side() {
    let import = common::import("OverheadCrane");
    for case in Case::ALL {
        let mut instance = fmu_instance(&import, case);
        let mut direct = Direct::new(case);
        common::side_by_side(
            &format!(" ({})", case.name()),
            5,
            5 * PERIOD_STEPS,
            common::clocked(H, |t| fmu_step(&mut instance, t)),
            common::clocked(H, |t| direct.step(t)),
        );
    }
}

/// `libm`'s `sin_cos` (what the models use, the same bits on every platform) against the
/// platform's, over rope angles of the crane's range; one call per "step".
fn math_cost() {
    let angle = |k: &mut u32| {
        *k = k.wrapping_add(1);
        -0.6 + 1.2 * f64::from(*k % 1000) / 1000.0
    };
    let (mut i, mut j) = (0u32, 0u32);
    common::compare(
        " (sin_cos of a rope angle)",
        ["libm", "platform"],
        5,
        2_000_000,
        || {
            let (s, c) = antisway::math::sin_cos(angle(&mut i));
            s + c
        },
        || {
            #[allow(clippy::disallowed_methods)]
            let (s, c) = angle(&mut j).sin_cos();
            s + c
        },
    );
}

/// Work-precision run: force mode with zero force from theta_x_0 = 0.6, theta_y_0 = -0.4
/// rad, 10 s in 10 ms communication steps.
const WP_STEPS: usize = 1_000;

/// The rope angles at every communication point, and the RHS evaluations it took.
fn swing(solver: Solver) -> (Vec<[f64; 2]>, u64) {
    let params = CraneParams {
        theta_x_0: 0.6,
        theta_y_0: -0.4,
        ..CraneParams::default()
    };
    let mut crane = Crane::new(params, DriveMode::Force, solver, 0.0).unwrap();
    let drive = DriveInputs::held(InputValues::default());
    let angles = (0..WP_STEPS)
        .map(|_| {
            crane.advance(H, &drive).unwrap();
            [crane.state()[2], crane.state()[3]]
        })
        .collect();
    (angles, crane.rhs_evaluations())
}

/// Error against a tight Dormand-Prince reference vs RHS evaluations, both solvers.
fn work_precision() {
    let (reference, _) = swing(Solver::DormandPrince {
        rtol: 1e-12,
        atol: 1e-14,
    });
    // The reference's own error, estimated against a tighter run: the floor of the table.
    let (tighter, _) = swing(Solver::DormandPrince {
        rtol: 1e-13,
        atol: 1e-15,
    });
    let rk4 = [20.0, 10.0, 5.0, 2.0, 1.0, 0.5].map(|ms: f64| {
        let solver = Solver::Rk4 { h_int: ms * 1e-3 };
        ("RK4", format!("h_int = {ms} ms"), solver)
    });
    let dormand_prince = [1e-4, 1e-6, 1e-8, 1e-10].map(|rtol: f64| {
        let solver = Solver::DormandPrince {
            rtol,
            atol: rtol * 1e-2,
        };
        ("Dormand-Prince", format!("rtol = {rtol:e}"), solver)
    });
    println!();
    println!("work-precision: force mode, zero force, theta_x_0 = 0.6, theta_y_0 = -0.4 rad,");
    println!("10 s at h = 10 ms; error against Dormand-Prince rtol = 1e-12, atol = 1e-14");
    println!(
        "{:<16} {:<18} {:>16} {:>22}",
        "solver", "setting", "RHS evaluations", "max angle error (rad)"
    );
    for (name, setting, solver) in rk4.into_iter().chain(dormand_prince) {
        let (angles, evaluations) = swing(solver);
        let error = max_angle_error(&angles, &reference);
        println!("{name:<16} {setting:<18} {evaluations:>16} {error:>22.3e}");
    }
    println!(
        "(reference vs rtol = 1e-13: {:.3e} rad. Both solvers end a step on every \
         communication point: RK4's h_int is at most 10 ms, Dormand-Prince takes at least \
         one step of 7 evaluations per 10 ms)",
        max_angle_error(&tighter, &reference)
    );
}

/// The largest difference of either rope angle over the run.
fn max_angle_error(angles: &[[f64; 2]], reference: &[[f64; 2]]) -> f64 {
    angles
        .iter()
        .zip(reference)
        .flat_map(|(a, r)| [(a[0] - r[0]).abs(), (a[1] - r[1]).abs()])
        .fold(0.0, f64::max)
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    side_by_side();
    math_cost();
    work_precision();
}
