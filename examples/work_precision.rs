//! Work-precision data of the crane's integrators: RK4 at several internal steps and
//! Dormand-Prince 5(4) and 8(5,3) at several tolerances, each one integration over the whole horizon
//! with the inputs held, on two problems:
//!
//! - `paper`: position mode from rest, references held at (x_ref, y_ref) = (8, 4) m, the
//!   paper's crane (`CraneParams::default()`) with the drive force limited to
//!   `f_max` = [`F_MAX`] (without a limit the PD step demands ~1e7 N and the payload whirls
//!   over the top);
//! - `swing`: force mode with zero force from theta_x_0 = 0.6, theta_y_0 = -0.4 rad.
//!
//! Prints one JSON line per problem and setting: `problem`, `solver`, `setting`, `value`
//! (h_int \[s\] or rtol; atol = rtol 1e-2), `rhs_evaluations`, `seconds` (wall time of the
//! integration, best of 3) and the final `state` `[x, y, theta_x, theta_y, x', y', theta_x',
//! theta_y']`. The last Dormand-Prince line per problem, rtol = 1e-13, is the reference
//! (`"reference": true`). `examples/work_precision.py` runs this and compares with scipy.
//!
//!     cargo run --release --example work_precision -- [--t-end T] [--reference-only]
//!
//! `--t-end` sets the horizon (default 70 s); `--reference-only` prints the reference lines
//! only (what tests/python/test_work_precision.py checks the Python RHS against).

use antisway::crane::{Crane, CraneParams, DriveInputs, DriveMode, InputValues, Solver};
use std::process::ExitCode;
use std::time::Instant;

/// Drive force limit of the `paper` problem \[N\].
const F_MAX: f64 = 2e4;
/// RK4 internal steps \[ms\].
const H_INT_MS: [f64; 7] = [20.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.2];
/// Dormand-Prince relative tolerances, two per decade; the last is the reference.
const RTOL: [f64; 18] = [
    1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11,
    3e-12, 1e-12, 1e-13,
];
/// Timed repetitions per setting; the fastest counts.
const REPEATS: usize = 3;

/// One of the two problems: its name, the crane, the drive mode and the held inputs.
struct Problem {
    name: &'static str,
    params: CraneParams,
    mode: DriveMode,
    inputs: InputValues,
}

fn problems() -> [Problem; 2] {
    [
        Problem {
            name: "paper",
            params: CraneParams {
                f_max: Some(F_MAX),
                ..CraneParams::default()
            },
            mode: DriveMode::Position,
            inputs: InputValues {
                x_ref: 8.0,
                y_ref: 4.0,
                ..Default::default()
            },
        },
        Problem {
            name: "swing",
            params: CraneParams {
                theta_x_0: 0.6,
                theta_y_0: -0.4,
                ..CraneParams::default()
            },
            mode: DriveMode::Force,
            inputs: InputValues::default(),
        },
    ]
}

/// Integrate `problem` over `t_end` with `solver` in one `advance`, `REPEATS` times: the
/// final state, the RHS evaluations and the fastest wall time \[s\].
fn run(problem: &Problem, solver: Solver, t_end: f64) -> Result<([f64; 8], u64, f64), String> {
    let drive = DriveInputs::held(problem.inputs);
    let mut fastest = f64::INFINITY;
    let mut crane = None;
    for _ in 0..REPEATS {
        let mut fresh =
            Crane::new(problem.params, problem.mode, solver, 0.0).map_err(|e| e.to_string())?;
        let start = Instant::now();
        fresh
            .advance(t_end, &drive)
            .map_err(|e| format!("{} {solver:?}: {e}", problem.name))?;
        fastest = fastest.min(start.elapsed().as_secs_f64());
        crane = Some(fresh);
    }
    let crane = crane.expect("REPEATS > 0");
    Ok((*crane.state(), crane.rhs_evaluations(), fastest))
}

/// Every setting as `(solver name, setting label, value, solver, is the reference)`.
fn settings() -> Vec<(&'static str, String, f64, Solver, bool)> {
    let rk4 = H_INT_MS.map(|ms| {
        let solver = Solver::Rk4 { h_int: ms * 1e-3 };
        ("RK4", format!("h_int = {ms} ms"), ms * 1e-3, solver, false)
    });
    let dp = RTOL.map(|rtol| {
        let solver = Solver::DormandPrince {
            rtol,
            atol: rtol * 1e-2,
        };
        let reference = rtol == RTOL[RTOL.len() - 1];
        (
            "DP5(4)",
            format!("rtol = {rtol:e}"),
            rtol,
            solver,
            reference,
        )
    });
    let dop = RTOL[..RTOL.len() - 1].iter().map(|&rtol| {
        let solver = Solver::Dop853 {
            rtol,
            atol: rtol * 1e-2,
        };
        ("DP8(5,3)", format!("rtol = {rtol:e}"), rtol, solver, false)
    });
    rk4.into_iter().chain(dp).chain(dop).collect()
}

/// `--t-end T` and `--reference-only`.
fn parse(mut args: impl Iterator<Item = String>) -> Result<(f64, bool), String> {
    let (mut t_end, mut reference_only) = (70.0, false);
    while let Some(flag) = args.next() {
        match flag.as_str() {
            "--t-end" => {
                let value = args.next().ok_or("--t-end needs a value")?;
                t_end = value.parse().map_err(|e| format!("--t-end {value}: {e}"))?;
            }
            "--reference-only" => reference_only = true,
            _ => {
                return Err(format!(
                    "unknown option {flag}; the options are --t-end T, --reference-only"
                ))
            }
        }
    }
    Ok((t_end, reference_only))
}

fn main() -> ExitCode {
    let result = parse(std::env::args().skip(1)).and_then(|(t_end, reference_only)| {
        for problem in problems() {
            for (solver_name, setting, value, solver, reference) in settings() {
                if reference_only && !reference {
                    continue;
                }
                let (state, evaluations, seconds) = run(&problem, solver, t_end)?;
                // `{:?}` prints the shortest text that reads back as the same f64.
                let state: Vec<String> = state.iter().map(|v| format!("{v:?}")).collect();
                println!(
                    "{{\"problem\": \"{}\", \"solver\": \"{solver_name}\", \"setting\": \
                     \"{setting}\", \"value\": {value:?}, \"reference\": {reference}, \
                     \"t_end\": {t_end:?}, \"rhs_evaluations\": {evaluations}, \
                     \"seconds\": {seconds:?}, \"state\": [{}]}}",
                    problem.name,
                    state.join(", ")
                );
            }
        }
        Ok(())
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("work_precision: {message}");
            ExitCode::FAILURE
        }
    }
}
