//! fmi2DoStep of a 3-impulse shaper (ZVD) through the C ABI of the built InputShaper.fmu,
//! against the same step on the Rust filter directly. A co-simulation step is: set both
//! inputs, step, read both outputs.
//!
//! Run with `cargo bench --bench shaper_step` after `scripts/build-fmus`. Besides
//! criterion's report it prints both figures measured side by side and their ratio.
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::fmi::{Model, Values};
use antisway::fmus::input_shaper::{vr, InputShaper};
use criterion::{criterion_group, Criterion};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

mod common;

const H: f64 = 0.01;
const ZVD: i32 = 3;

fn import() -> Fmi2Import {
    common::import("InputShaper")
}

fn fmu_instance(import: &Fmi2Import) -> InstanceCS {
    let mut instance = import.instantiate_cs("bench", false, false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.set_integer(&[vr::SHAPER], &[ZVD]).unwrap();
    instance.exit_initialization_mode().unwrap();
    instance
}

/// One co-simulation step through the C ABI.
fn fmu_step(instance: &mut InstanceCS, t: f64) -> f64 {
    let u = (t * 0.7).sin();
    instance.set_real(&[vr::U_X, vr::U_Y], &[u, -u]).unwrap();
    instance.do_step(t, H, true).unwrap();
    let mut y = [0.0; 2];
    instance.get_real(&[vr::Y_X, vr::Y_Y], &mut y).unwrap();
    y[0]
}

/// The same step on the model directly: inputs into the values, step, outputs out.
struct Direct {
    model: InputShaper,
    values: Values,
}

impl Direct {
    fn new() -> Self {
        Self::with(false)
    }

    /// The ZVD model, its delays following `f_n_in` when `track_frequency`.
    fn with(track_frequency: bool) -> Self {
        let mut values = Values::start(InputShaper::INTERFACE);
        values.set_integer(vr::SHAPER, ZVD);
        values.set_boolean(vr::TRACK_FREQUENCY, track_frequency);
        let model = InputShaper::initialize(&values, 0.0).unwrap();
        Self { model, values }
    }

    fn step(&mut self, t: f64) -> f64 {
        let u = (t * 0.7).sin();
        self.values.set_real(vr::U_X, u);
        self.values.set_real(vr::U_Y, -u);
        // A rope that pays out and hauls in between 2.5 m and 1.9 m (f_n 0.32 to 0.36 Hz).
        self.values
            .set_real(vr::F_N_IN, 0.34 + 0.02 * (0.1 * t).sin());
        self.model.do_step(&self.values, t, H).unwrap();
        self.model.calculate(&mut self.values);
        self.values.real(vr::Y_X)
    }
}

fn bench(c: &mut Criterion) {
    let import = import();
    let mut instance = fmu_instance(&import);
    let mut direct = Direct::new();
    common::bench_pair(
        c,
        "shaper step (ZVD, set 2 inputs + doStep + get 2 outputs)",
        common::clocked(H, |t| fmu_step(&mut instance, t)),
        common::clocked(H, |t| direct.step(t)),
    );
}

/// Both paths measured alternately in one run, so the ratio is not skewed by drift.
fn side_by_side() {
    let import = import();
    let mut instance = fmu_instance(&import);
    let mut direct = Direct::new();
    common::side_by_side(
        "",
        5,
        200_000,
        common::clocked(H, |t| fmu_step(&mut instance, t)),
        common::clocked(H, |t| direct.step(t)),
    );
    let mut fixed = Direct::with(false);
    let mut tracking = Direct::with(true);
    common::compare(
        " (Rust model, ZVD)",
        ["tracking f_n_in", "fixed f_n"],
        5,
        200_000,
        common::clocked(H, |t| tracking.step(t)),
        common::clocked(H, |t| fixed.step(t)),
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    side_by_side();
}
