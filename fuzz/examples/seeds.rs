//! Writes the seed corpora: real serialized FMU states of each FMU in several states
//! (corpus/deserialize/) and call programs that run a normal simulation
//! (corpus/calls/). Run from fuzz/ with `cargo run --release --example seeds`; the
//! output is checked in, so this is needed only when the state format changes.

use antisway::fmi::{Model, ValueReference};
use antisway::fmi2::ffi;
use antisway::fmi2::sys::*;
use antisway::fmus::input_shaper::{vr as shaper, InputShaper};
use antisway::fmus::motion_profile::{vr as profile, MotionProfile};
use antisway::fmus::overhead_crane::{vr as crane, OverheadCrane};
use antisway_fuzz::{encode_f64, expect, Fmu, Op};
use std::fs;
use std::path::Path;

const OK: fmi2Status = fmi2Status_fmi2OK;

/// Parameters and inputs set before a run: Real and Integer values.
struct Setup {
    reals: &'static [(ValueReference, f64)],
    integers: &'static [(ValueReference, i32)],
    /// Real inputs set during the run, with a slope where the FMU interpolates.
    inputs: &'static [(ValueReference, f64, f64)],
}

const NONE: Setup = Setup {
    reals: &[],
    integers: &[],
    inputs: &[],
};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let states = root.join("deserialize");
    let programs = root.join("calls");
    fs::create_dir_all(&states).unwrap();
    fs::create_dir_all(&programs).unwrap();

    write_states::<InputShaper>(&states, "shaper-zvd", &NONE);
    write_states::<InputShaper>(
        &states,
        "shaper-ei",
        &Setup {
            reals: &[
                (shaper::F_N, 0.5),
                (shaper::ZETA, 0.05),
                (shaper::V_TOL, 0.1),
            ],
            integers: &[(shaper::SHAPER, 6)],
            inputs: &[(shaper::U_X, 1.0, 0.5), (shaper::U_Y, -2.0, 0.0)],
        },
    );
    write_states::<OverheadCrane>(
        &states,
        "crane-position-rk4",
        &Setup {
            reals: &[(crane::THETA_X_0, 0.1)],
            integers: &[],
            inputs: &[(crane::X_REF, 1.0, 0.0), (crane::Y_REF, 0.5, 0.1)],
        },
    );
    write_states::<OverheadCrane>(
        &states,
        "crane-force-dopri",
        &Setup {
            reals: &[(crane::F_MAX, 5000.0)],
            integers: &[(crane::MODE, 2), (crane::SOLVER, 2)],
            inputs: &[(crane::F_X_IN, 1000.0, 0.0), (crane::F_Y_IN, -200.0, 50.0)],
        },
    );
    write_states::<MotionProfile>(
        &states,
        "profile",
        &Setup {
            reals: &[(profile::X, 3.0), (profile::Y, -1.0)],
            integers: &[],
            inputs: &[],
        },
    );

    for (fmu, name, inputs) in [
        (0u8, "shaper", &[shaper::U_X, shaper::U_Y][..]),
        (1, "crane", &[crane::X_REF, crane::Y_REF][..]),
        (2, "profile", &[][..]),
    ] {
        fs::write(
            programs.join(format!("{name}-run")),
            run_program(fmu, inputs),
        )
        .unwrap();
        fs::write(programs.join(format!("{name}-every-op")), every_op(fmu)).unwrap();
    }
    println!("wrote {} and {}", states.display(), programs.display());
}

/// Run `M` with `setup` and write its FMU state, serialized, at several points: in
/// initialization mode, after steps, terminated, and in the error state. Each file is the
/// mode byte 1 (reseal after mutation) and the state.
fn write_states<M: Model>(dir: &Path, name: &str, setup: &Setup) {
    let fmu = Fmu::<M>::new(false);
    let c = fmu.c();
    let save = |what: &str| {
        let bytes = serialized::<M>(c);
        fs::write(
            dir.join(format!("{name}-{what}")),
            [&[1][..], &bytes].concat(),
        )
        .unwrap();
    };
    // SAFETY (all calls): `c` is a live instance of `M`; the arrays are one element long.
    unsafe {
        save("instantiated");
        expect("setup", ffi::setup_experiment::<M>(c, 0.0, 1, 100.0), OK);
        expect("enter", ffi::enter_initialization_mode::<M>(c), OK);
        for &(vr, v) in setup.reals {
            expect("set real", ffi::set_real::<M>(c, &vr, 1, &v), OK);
        }
        for &(vr, v) in setup.integers {
            expect("set integer", ffi::set_integer::<M>(c, &vr, 1, &v), OK);
        }
        save("init");
        expect("exit", ffi::exit_initialization_mode::<M>(c), OK);
        let mut t = 0.0;
        for k in 0..50 {
            for &(vr, v, slope) in setup.inputs {
                let v = v * (f64::from(k) * 0.1).cos();
                expect("set input", ffi::set_real::<M>(c, &vr, 1, &v), OK);
                if slope != 0.0 && M::INTERFACE.can_interpolate_inputs {
                    let s = ffi::set_real_input_derivatives::<M>(c, &vr, 1, &1, &slope);
                    expect("set derivative", s, OK);
                }
            }
            expect("step", ffi::do_step::<M>(c, t, 0.05), OK);
            t += 0.05;
        }
        save("running");
        expect("terminate", ffi::terminate::<M>(c), OK);
        save("terminated");
        expect("reset", ffi::reset::<M>(c), OK);
        expect("setup", ffi::setup_experiment::<M>(c, 0.0, 0, 0.0), OK);
        expect("enter", ffi::enter_initialization_mode::<M>(c), OK);
        expect("exit", ffi::exit_initialization_mode::<M>(c), OK);
        let s = ffi::do_step::<M>(c, 1.0, 0.01);
        expect("wrong step", s, fmi2Status_fmi2Error);
        save("error");
    }
}

/// The serialized bytes of the instance's current FMU state.
fn serialized<M: Model>(c: fmi2Component) -> Vec<u8> {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0;
    // SAFETY: `c` is a live instance of `M`; `state` starts NULL and holds the new live
    // state until it is freed at the end; `bytes` has `size` writable bytes.
    unsafe {
        expect("get state", ffi::get_fmu_state::<M>(c, &mut state), OK);
        let s = ffi::serialized_fmu_state_size::<M>(c, state, &mut size);
        expect("size", s, OK);
        let mut bytes = vec![0u8; size];
        let s = ffi::serialize_fmu_state::<M>(c, state, bytes.as_mut_ptr().cast(), size);
        expect("serialize", s, OK);
        expect("free state", ffi::free_fmu_state::<M>(c, &mut state), OK);
        bytes
    }
}

/// A program for the `calls` target, written op by op.
#[derive(Default)]
struct Program(Vec<u8>);

impl Program {
    fn new(fmu: u8) -> Self {
        // FMU, no wrong fmi2Instantiate, loggingOn = false.
        Program(vec![fmu, 0, 0])
    }

    fn op(mut self, op: Op, args: &[u8]) -> Self {
        self.0.push(op as u8);
        self.0.extend_from_slice(args);
        self
    }

    fn real(self, op: Op, prefix: &[u8], x: f64) -> Self {
        self.op(op, &[prefix, &encode_f64(x)].concat())
    }

    /// fmi2DoStep from the current time over `h`.
    fn step(self, h: f64) -> Self {
        self.real(Op::DoStep, &[0], h)
    }

    fn start(self) -> Self {
        self.op(
            Op::SetupExperiment,
            &[encode_f64(0.0), vec![0], encode_f64(0.0)].concat(),
        )
        .op(Op::EnterInitializationMode, &[])
        .op(Op::ExitInitializationMode, &[])
    }
}

/// Initialize, set inputs, step, take, serialize and restore a state, read, terminate.
fn run_program(fmu: u8, inputs: &[ValueReference]) -> Vec<u8> {
    let mut p = Program::new(fmu).start();
    for k in 0..20 {
        for &vr in inputs {
            // Set: Real, n = 1, the value reference, no NULL arrays, the value.
            let value = encode_f64([1.0, 0.5, -1.0][k % 3]);
            p = p.op(Op::Set, &[&[0, 1, vr as u8, 0][..], &value].concat());
        }
        p = p.step(0.01);
        if k == 10 {
            // Take slot 0, serialize it into slot 1 unchanged.
            p = p
                .op(Op::GetFmuState, &[0, 0])
                .op(Op::SerializeRoundTrip, &[0, 1, 0, 0, 0, 0, 0, 0, 0]);
        }
    }
    p.op(Op::SetFmuState, &[1])
        .op(Op::Get, &[0, 7, 0, 1, 2, 3, 4, 5, 6, 0])
        .op(Op::Get, &[1, 2, 0, 1, 0])
        .op(Op::GetStatus, &[2, 0, 1])
        .op(Op::Terminate, &[])
        .op(Op::Reset, &[])
        .0
}

/// Every operation once, with plain arguments, after a start.
fn every_op(fmu: u8) -> Vec<u8> {
    Program::new(fmu)
        .op(Op::SetDebugLogging, &[1, 1, 3, 0])
        .start()
        .step(0.1)
        .op(Op::GetFmuState, &[0, 0])
        .op(Op::SerializedSize, &[0])
        .op(Op::SerializeRoundTrip, &[0, 2, 0, 0, 0, 0, 0, 0, 0])
        .op(Op::SetRealInputDerivatives, &[0, 0])
        .op(Op::GetStatus, &[3, 0, 3])
        .op(Op::Strings, &[0, 1])
        .op(Op::NotProvided, &[0])
        .step(0.1)
        .op(Op::SetFmuState, &[2])
        .op(Op::FreeFmuState, &[0, 0])
        .op(Op::Terminate, &[])
        .op(Op::Reset, &[])
        .0
}
