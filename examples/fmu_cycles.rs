//! The life cycle of every FMU, many times over, through the C ABI of the built FMUs
//! (imported with the `fmi` crate): the workload of `scripts/valgrind-check`, which runs
//! this under valgrind memcheck and fails on any leak or invalid access.
//!
//! One cycle: fmi2Instantiate (logging on), fmi2SetupExperiment, initialization with
//! parameters set, 10 steps with inputs set and outputs read, fmi2GetFMUstate,
//! fmi2SerializedFMUstateSize + fmi2SerializeFMUstate, fmi2DeSerializeFMUstate,
//! fmi2SetFMUstate to both states with a step after each (results compared), fmi2GetFMUstate
//! into an existing state, one refused call (an unknown value reference, which logs an
//! error and puts the instance into the error state), then fmi2FreeFMUstate of every state
//! and fmi2FreeInstance. Every cycle with its own parameters, so the designs differ. For
//! the FMUs with Model Exchange (the crane, the profile) each cycle also runs a Model
//! Exchange instance: the event iteration, 10 explicit Euler steps through fmi2SetTime,
//! fmi2SetContinuousStates, fmi2GetDerivatives and fmi2GetEventIndicators, an FMU state
//! round trip, and fmi2FreeInstance.
//!
//!     cargo run --release --example fmu_cycles -- [cycles per FMU, default 1000]
//!
//! Needs the FMUs built first (`scripts/build-fmus`).
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::fmus::{input_shaper, motion_profile, overhead_crane};
use antisway::shaping::ShaperKind;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS, ModelExchange};
use fmi::traits::{FmiImport, FmiStatus};
use fmi::EventFlags;
use std::time::Instant;

const H: f64 = 0.01;
const STEPS: usize = 10;

/// What one FMU does in a cycle besides the common part.
struct Fmu {
    name: &'static str,
    /// Set the parameters of cycle `i` (in initialization mode).
    parameters: fn(&mut InstanceCS, usize),
    /// Set the inputs at `t`.
    inputs: fn(&mut InstanceCS, f64),
    /// Real outputs to read after every step.
    outputs: &'static [u32],
    /// A value reference that does not exist.
    unknown: u32,
}

const FMUS: [Fmu; 3] = [
    Fmu {
        name: "InputShaper",
        parameters: |instance, i| {
            use input_shaper::vr;
            let item = 1 + (i % ShaperKind::ALL.len()) as i32;
            instance.set_integer(&[vr::SHAPER], &[item]).unwrap();
            let f_n = 0.2 + 0.01 * (i % 50) as f64;
            instance.set_real(&[vr::F_N], &[f_n]).unwrap();
        },
        inputs: |instance, t| {
            use input_shaper::vr;
            let u = [t.sin(), 2.0 * t];
            instance.set_real(&[vr::U_X, vr::U_Y], &u).unwrap();
        },
        outputs: &[input_shaper::vr::Y_X, input_shaper::vr::Y_Y],
        unknown: 1_000,
    },
    Fmu {
        name: "OverheadCrane",
        parameters: |instance, i| {
            use overhead_crane::vr;
            instance
                .set_real(&[vr::L], &[2.0 + 0.01 * (i % 100) as f64])
                .unwrap();
            if i % 2 == 1 {
                instance.set_integer(&[vr::SOLVER], &[1]).unwrap();
            }
        },
        inputs: |instance, t| {
            use overhead_crane::vr;
            let r = [0.5 * t, 0.25 * t];
            instance.set_real(&[vr::X_REF, vr::Y_REF], &r).unwrap();
        },
        outputs: &[
            overhead_crane::vr::X,
            overhead_crane::vr::THETA_X,
            overhead_crane::vr::THETA_Y,
            overhead_crane::vr::E,
        ],
        unknown: 1_000,
    },
    Fmu {
        name: "MotionProfile",
        parameters: |instance, i| {
            use motion_profile::vr;
            let x = 1.0 + (i % 10) as f64;
            instance.set_real(&[vr::X, vr::T_START], &[x, 0.0]).unwrap();
        },
        inputs: |_, _| {},
        outputs: &[motion_profile::vr::X_REF, motion_profile::vr::V_Y_REF],
        unknown: 1_000,
    },
];

fn step(instance: &mut InstanceCS, fmu: &Fmu, t: f64) -> Vec<f64> {
    (fmu.inputs)(instance, t);
    instance.do_step(t, H, true).unwrap();
    let mut y = vec![0.0; fmu.outputs.len()];
    instance.get_real(fmu.outputs, &mut y).unwrap();
    assert!(y.iter().all(|v| v.is_finite()), "{}: {y:?}", fmu.name);
    y
}

fn cycle(import: &Fmi2Import, fmu: &Fmu, i: usize) {
    let mut instance = import.instantiate_cs("cycle", false, true).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    (fmu.parameters)(&mut instance, i);
    instance.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for _ in 0..STEPS {
        step(&mut instance, fmu, t);
        t += H;
    }
    let state = instance.get_fmu_state().unwrap();
    let bytes = instance.serialize_fmu_state(&state).unwrap();
    let restored = instance.deserialize_fmu_state(&bytes).unwrap();
    let first = step(&mut instance, fmu, t);
    instance.set_fmu_state(&state).ok().unwrap();
    let again = step(&mut instance, fmu, t);
    instance.set_fmu_state(&restored).ok().unwrap();
    let from_bytes = step(&mut instance, fmu, t);
    assert_eq!(first, again, "{}: fmi2SetFMUstate", fmu.name);
    assert_eq!(first, from_bytes, "{}: fmi2DeSerializeFMUstate", fmu.name);
    instance.update_fmu_state(&state).ok().unwrap();
    let mut y = [0.0];
    assert!(
        instance.get_real(&[fmu.unknown], &mut y).is_err(),
        "{}: an unknown value reference is refused",
        fmu.name
    );
    // Dropping the instance frees both FMU states and then the instance.
}

/// The Model Exchange cycle of an FMU that has the interface (a no-op for one without).
fn exchange_cycle(import: &Fmi2Import, fmu: &Fmu) {
    let md = import.model_description();
    if md.model_exchange.is_none() {
        return;
    }
    let (nx, nz) = (md.num_states(), md.num_event_indicators());
    let mut instance = import.instantiate_me("cycle-me", false, true).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    let mut flags = EventFlags::default();
    instance.new_discrete_states(&mut flags).unwrap();
    instance.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx, mut z) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz]);
    instance.get_continuous_states(&mut x).unwrap();
    let state = instance.get_fmu_state().unwrap();
    let bytes = instance.serialize_fmu_state(&state).unwrap();
    for k in 0..STEPS {
        instance.get_derivatives(&mut dx).unwrap();
        x.iter_mut().zip(&dx).for_each(|(x, d)| *x += H * d);
        instance.set_time((k + 1) as f64 * H).unwrap();
        instance.set_continuous_states(&x).unwrap();
        instance.get_event_indicators(&mut z).unwrap();
    }
    let mut y = vec![0.0; fmu.outputs.len()];
    instance.get_real(fmu.outputs, &mut y).unwrap();
    assert!(y.iter().all(|v| v.is_finite()), "{} (ME): {y:?}", fmu.name);
    let restored = instance.deserialize_fmu_state(&bytes).unwrap();
    instance.set_fmu_state(&restored).ok().unwrap();
    instance.terminate().unwrap();
}

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the number of cycles per FMU"))
        .unwrap_or(1_000);
    for fmu in &FMUS {
        let path = format!("{}/target/fmu/{}.fmu", env!("CARGO_MANIFEST_DIR"), fmu.name);
        let import: Fmi2Import =
            fmi::import::from_path(&path).expect("build the FMUs first: scripts/build-fmus");
        // The first cycle loads and unloads the shared library; from then on one handle
        // keeps it loaded, as in a master, so that the cycles do not measure the dynamic
        // loader (each load costs valgrind a quarter of a second of reading symbols).
        cycle(&import, fmu, 0);
        exchange_cycle(&import, fmu);
        let _loaded = import
            .binding(fmu.name)
            .expect("the FMU's shared library loads");
        let start = Instant::now();
        for i in 1..cycles {
            cycle(&import, fmu, i);
            exchange_cycle(&import, fmu);
        }
        println!(
            "{}: {cycles} cycles in {:.2} s",
            fmu.name,
            start.elapsed().as_secs_f64()
        );
    }
}
