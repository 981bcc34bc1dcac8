//! 64 instances of each FMU stepped at the same time from 8 threads give, bit for bit, the
//! results of one instance run alone on the main thread, for the FMI 2.0 and the FMI 3.0
//! FMUs. Imports the built FMUs with the `fmi` crate; needs `scripts/build-fmus` first.
//!
//! The `fmi` crate's `InstanceCS` holds the raw `fmi2Component` pointer and is therefore
//! not `Send`, so no instance ever crosses a thread: the import (an unzipped directory
//! and a parsed description, `Sync`) is shared, and each thread instantiates, steps and
//! frees its own 8 instances. All instances load the same shared library of the FMU
//! (dlopen returns one handle per path), so any state shared between instances inside the
//! library, or any data race in it, shows up as a difference. The 8 instances of a
//! thread run 8 different variants (parameters and inputs) and are stepped round robin,
//! so instances of different variants also interleave on one thread.
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::fmus::{input_shaper, motion_profile, overhead_crane};
use std::sync::Barrier;

const THREADS: usize = 8;
const PER_THREAD: usize = 8;
const VARIANTS: usize = 8;
const H: f64 = 0.01;

mod common;

use common::{Fmi2, Fmi3, Slave, Version};

/// Compile-time check that sharing the import between threads is sound.
fn assert_sync<T: Sync>(_: &T) {}

/// One FMU under test: how to set up variant `v` and what one step of it records.
struct Case {
    name: &'static str,
    steps: usize,
    /// Parameters of variant `v`, set in initialization mode.
    parameters: fn(&mut dyn Slave, usize),
    /// One communication step of variant `v` from `t`: set inputs, read outputs, step;
    /// the recorded outputs as bits.
    step: fn(&mut dyn Slave, usize, f64, &mut Vec<u64>),
}

fn started<V: Version>(import: &V::Import, case: &Case, v: usize) -> V::Slave {
    V::start(import, &format!("{}-{v}", case.name), &|i| {
        (case.parameters)(i, v)
    })
}

fn reals(instance: &mut dyn Slave, vrs: &[u32], out: &mut Vec<u64>) {
    let mut values = vec![0.0; vrs.len()];
    instance.get_reals(vrs, &mut values);
    out.extend(values.iter().map(|v| v.to_bits()));
}

/// Variant `v` alone on the calling thread.
fn alone<V: Version>(import: &V::Import, case: &Case, v: usize) -> Vec<u64> {
    let mut instance = started::<V>(import, case, v);
    let mut out = Vec::new();
    for k in 0..case.steps {
        (case.step)(&mut instance, v, k as f64 * H, &mut out);
    }
    out
}

/// 8 threads of 8 instances each, all stepping at once; the records of each instance,
/// with its variant, in thread order.
fn together<V: Version>(import: &V::Import, case: &Case) -> Vec<(usize, Vec<u64>)> {
    assert_sync(import);
    let start = Barrier::new(THREADS);
    std::thread::scope(|scope| {
        let threads: Vec<_> = (0..THREADS)
            .map(|thread| {
                let start = &start;
                scope.spawn(move || {
                    let variants: Vec<usize> =
                        (0..PER_THREAD).map(|j| (thread + j) % VARIANTS).collect();
                    let mut instances: Vec<V::Slave> = variants
                        .iter()
                        .map(|&v| started::<V>(import, case, v))
                        .collect();
                    let mut records = vec![Vec::new(); PER_THREAD];
                    // All 64 instances exist and are initialized before any steps.
                    start.wait();
                    for k in 0..case.steps {
                        let t = k as f64 * H;
                        for (j, instance) in instances.iter_mut().enumerate() {
                            (case.step)(instance, variants[j], t, &mut records[j]);
                        }
                    }
                    variants.into_iter().zip(records).collect::<Vec<_>>()
                })
            })
            .collect();
        threads
            .into_iter()
            .flat_map(|t| t.join().expect("a stepping thread panicked"))
            .collect()
    })
}

fn check<V: Version>(case: &Case) {
    let import = V::import(case.name);
    let reference: Vec<Vec<u64>> = (0..VARIANTS)
        .map(|v| alone::<V>(&import, case, v))
        .collect();
    let results = together::<V>(&import, case);
    assert_eq!(results.len(), THREADS * PER_THREAD);
    for (i, (v, record)) in results.iter().enumerate() {
        assert_eq!(record.len(), reference[*v].len());
        if let Some(k) = record.iter().zip(&reference[*v]).position(|(a, b)| a != b) {
            panic!(
                "{}: instance {i} (variant {v}) differs from the lone run at value {k}: {} vs {}",
                case.name,
                f64::from_bits(record[k]),
                f64::from_bits(reference[*v][k])
            );
        }
    }
    // The variants really differ, so a mixed-up instance could not pass.
    for v in 1..VARIANTS {
        assert_ne!(reference[v], reference[0], "{}: variant {v}", case.name);
    }
}

fn input_shaper_case() -> Case {
    use input_shaper::vr;
    Case {
        name: "InputShaper",
        steps: 1_500,
        parameters: |instance, v| {
            // Every design (items 1..6), at design frequencies around the paper's.
            let item = 1 + (v % 6) as i32;
            instance.set_items(&[vr::SHAPER], &[item]);
            let f_n = input_shaper::F_N_START * (1.0 + 0.05 * v as f64);
            instance.set_reals(&[vr::F_N], &[f_n]);
        },
        step: |instance, v, t, out| {
            let w = 0.7 * (1.0 + v as f64 / 8.0);
            let u = [(w * t).sin(), (0.4 * t).min(2.0) - 0.1 * v as f64];
            instance.set_reals(&[vr::U_X, vr::U_Y], &u);
            reals(instance, &[vr::Y_X, vr::Y_Y, vr::DURATION], out);
            instance.step(t, H);
        },
    }
}

fn overhead_crane_case() -> Case {
    use overhead_crane::vr;
    Case {
        name: "OverheadCrane",
        steps: 1_000,
        parameters: |instance, v| {
            // Position mode (the default) with rope lengths 2.0 .. 2.7 m; even variants
            // keep the default Dormand-Prince, odd ones use RK4 with h_int = 2 ms.
            let l = 2.0 + 0.1 * v as f64;
            instance.set_reals(&[vr::L], &[l]);
            if v % 2 == 1 {
                instance.set_items(&[vr::SOLVER], &[1]);
                instance.set_reals(&[vr::H_INT], &[2e-3]);
            }
        },
        step: |instance, v, t, out| {
            // A ramp to 4 m (x) and 2 m (y) at 0.5 and 0.25 m/s, scaled per variant.
            let s = 1.0 + v as f64 / 10.0;
            let r = [s * (0.5 * t).min(4.0), s * (0.25 * t).min(2.0)];
            instance.set_reals(&[vr::X_REF, vr::Y_REF], &r);
            instance.step(t, H);
            reals(instance, &(vr::X..=vr::E).collect::<Vec<_>>(), out);
        },
    }
}

fn motion_profile_case() -> Case {
    use motion_profile::vr;
    Case {
        name: "MotionProfile",
        steps: 2_500,
        parameters: |instance, v| {
            let v = v as f64;
            let p = [
                8.0 - v,
                4.0 + 0.5 * v,
                0.525 + 0.02 * v,
                0.105 + 0.01 * v,
                0.1 * v,
            ];
            let vrs = [vr::X, vr::Y, vr::V_MAX, vr::A_MAX, vr::T_START];
            instance.set_reals(&vrs, &p);
        },
        step: |instance, _, t, out| {
            reals(
                instance,
                &(vr::X_REF..=vr::A_Y_REF).collect::<Vec<_>>(),
                out,
            );
            let mut done = [false];
            instance.get_booleans(&[vr::DONE], &mut done);
            out.push(u64::from(done[0]));
            instance.step(t, H);
        },
    }
}

#[test]
fn input_shaper_instances_are_independent() {
    check::<Fmi2>(&input_shaper_case());
    check::<Fmi3>(&input_shaper_case());
}

#[test]
fn overhead_crane_instances_are_independent() {
    check::<Fmi2>(&overhead_crane_case());
    check::<Fmi3>(&overhead_crane_case());
}

#[test]
fn motion_profile_instances_are_independent() {
    check::<Fmi2>(&motion_profile_case());
    check::<Fmi3>(&motion_profile_case());
}
