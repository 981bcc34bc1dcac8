//! The native per-case runner of the sweep (`scripts/sweep --runner native`): the master
//! of examples/paper.py (`paper.simulate`: parameters in the same order, then
//! `paper.record`'s fixed-step Gauss-Seidel loop MotionProfile -> InputShaper ->
//! OverheadCrane with the same calls in the same order) over the three FMI 2.0
//! FMUs, loaded once with the `fmi` crate, a real FMI importer. It gives the fmpy master's
//! numbers bit for bit (`tests/python/test_sweep.py`), many times faster.
//!
//!     sweep-runner FMU_DIR < cases.jsonl > results.jsonl
//!
//! Each input line is one case (JSON, the fields of [`Case`]); each output line its
//! [`Outcome`]: per axis the residual, the largest swing and the move time, or the FMU's
//! error messages where it refused a parameter or a step. Each answer is written (and
//! flushed) as soon as its case is done, so one runner serves a sweep worker's tasks one
//! case at a time until its input closes (examples/sweep.py, `native_runner`).

use antisway::fmus::input_shaper::vr as s;
use antisway::fmus::motion_profile::vr as p;
use antisway::fmus::overhead_crane::vr as k;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;
use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};
use std::path::Path;
use std::sync::Mutex;

/// One case, as examples/sweep.py sends it.
#[derive(Debug, Deserialize)]
struct Case {
    case_id: String,
    /// Rope length (m) and payload (kg).
    l: f64,
    m: f64,
    /// InputShaper's `shaper` item, its design frequency (Hz), zeta and V_tol.
    shaper: i32,
    f_n: f64,
    zeta: f64,
    #[serde(rename = "V_tol")]
    v_tol: f64,
    /// OverheadCrane's `mode` item: 1 position (PD), 3 kinematic.
    drive: i32,
    /// The move (m).
    #[serde(rename = "X")]
    x: f64,
    #[serde(rename = "Y")]
    y: f64,
    /// The rope length change of MotionProfile's hoist during the move (m); 0, none.
    #[serde(default)]
    hoist: f64,
    /// Communication step, stop time and residual window (s).
    h: f64,
    stop_time: f64,
    window: f64,
}

/// The result of one axis: angles in degrees, the move time in s.
#[derive(Debug, Serialize)]
struct Axis {
    residual_deg: f64,
    max_swing_deg: f64,
    move_time_s: f64,
}

/// The result of one case.
#[derive(Debug, Serialize)]
struct Outcome {
    case_id: String,
    axes: Option<[Axis; 2]>,
    error: Option<String>,
}

/// Messages of the FMUs with status Discard or worse (the `fmi` crate hands them to the
/// `log` crate: Error for fmi2Error and fmi2Fatal, Trace for fmi2Discard).
static ERRORS: Mutex<Vec<String>> = Mutex::new(Vec::new());

struct Collect;

impl log::Log for Collect {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        matches!(metadata.level(), log::Level::Error | log::Level::Trace)
    }
    fn log(&self, record: &log::Record) {
        // fmi-sys forwards the FMU's own messages from its C logger as module "logger";
        // the fmi crate's trace of its own work is not one of them.
        if self.enabled(record.metadata()) && record.module_path() == Some("logger") {
            ERRORS.lock().unwrap().push(record.args().to_string());
        }
    }
    fn flush(&self) {}
}

/// What went wrong, as examples/paper.py says it: the FMU and its messages.
fn refused(fmu: &str, what: &str) -> String {
    let said = std::mem::take(&mut *ERRORS.lock().unwrap()).join("; ");
    format!("{fmu}.fmu {what}: {said}")
}

/// An initialized instance with `items` and then `reals` set (paper.simulate's order), or
/// the FMU's refusal.
fn start(
    import: &Fmi2Import,
    fmu: &str,
    reals: &[(u32, f64)],
    items: &[(u32, i32)],
) -> Result<InstanceCS, String> {
    let fail = |_| refused(fmu, "refused its parameters");
    let mut i = import
        .instantiate_cs(fmu, false, false)
        .map_err(|e| format!("{fmu}: {e}"))?;
    i.setup_experiment(None, 0.0, None).map_err(fail)?;
    i.enter_initialization_mode().map_err(fail)?;
    for &(vr, v) in items {
        i.set_integer(&[vr], &[v]).map_err(fail)?;
    }
    for &(vr, v) in reals {
        i.set_real(&[vr], &[v]).map_err(fail)?;
    }
    i.exit_initialization_mode().map_err(fail)?;
    Ok(i)
}

/// The three FMUs, imported once.
struct Fmus {
    profile: Fmi2Import,
    shaper: Fmi2Import,
    crane: Fmi2Import,
}

fn run(fmus: &Fmus, case: &Case) -> Result<[Axis; 2], String> {
    ERRORS.lock().unwrap().clear();
    let mut profile = start(
        &fmus.profile,
        "MotionProfile",
        &[
            (p::X, case.x),
            (p::Y, case.y),
            (p::HOIST_CHANGE, case.hoist),
        ],
        &[],
    )?;
    let mut shaper = start(
        &fmus.shaper,
        "InputShaper",
        &[
            (s::F_N, case.f_n),
            (s::ZETA, case.zeta),
            (s::V_TOL, case.v_tol),
        ],
        &[(s::SHAPER, case.shaper)],
    )?;
    let mut crane = start(
        &fmus.crane,
        "OverheadCrane",
        &[(k::L, case.l), (k::M, case.m)],
        &[(k::MODE, case.drive)],
    )?;
    let kinematic = case.drive == 3;
    let source = if kinematic {
        [p::A_X_REF, p::A_Y_REF]
    } else {
        [p::X_REF, p::Y_REF]
    };
    let sink = if kinematic {
        [k::A_X, k::A_Y]
    } else {
        [k::X_REF, k::Y_REF]
    };
    let (mut d_profile, mut d_shaper) = ([0.0], [0.0]);
    profile
        .get_real(&[p::DURATION], &mut d_profile)
        .map_err(|_| refused("MotionProfile", "failed"))?;
    shaper
        .get_real(&[s::DURATION], &mut d_shaper)
        .map_err(|_| refused("InputShaper", "failed"))?;
    let reference_end = d_profile[0] + d_shaper[0];
    let n = (case.stop_time / case.h).round() as usize;
    let (mut u, mut y, mut theta, mut l_dot) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0]);
    let (mut residual, mut max_swing) = ([0.0f64; 2], [0.0f64; 2]);
    for step in 0..=n {
        // As numpy's arange(n + 1) * H in paper.record.
        let t = step as f64 * case.h;
        profile
            .get_real(&source, &mut u)
            .map_err(|_| refused("MotionProfile", "failed"))?;
        shaper
            .set_real(&[s::U_X, s::U_Y], &u)
            .map_err(|_| refused("InputShaper", "failed"))?;
        shaper
            .get_real(&[s::Y_X, s::Y_Y], &mut y)
            .map_err(|_| refused("InputShaper", "failed"))?;
        crane
            .set_real(&sink, &y)
            .map_err(|_| refused("OverheadCrane", "failed"))?;
        if case.hoist != 0.0 {
            // As paper.record: the profile's rope speed into the crane's l_dot.
            profile
                .get_real(&[p::L_DOT_REF], &mut l_dot)
                .map_err(|_| refused("MotionProfile", "failed"))?;
            crane
                .set_real(&[k::L_DOT], &l_dot)
                .map_err(|_| refused("OverheadCrane", "failed"))?;
        }
        crane
            .get_real(&[k::THETA_X, k::THETA_Y], &mut theta)
            .map_err(|_| refused("OverheadCrane", "failed"))?;
        for axis in 0..2 {
            let a = theta[axis].abs();
            if t <= reference_end + 1e-9 {
                max_swing[axis] = max_swing[axis].max(a);
            }
            if t > reference_end && t <= reference_end + case.window + 1e-9 {
                residual[axis] = residual[axis].max(a);
            }
        }
        if step < n {
            for (fmu, i) in [
                ("MotionProfile", &mut profile),
                ("InputShaper", &mut shaper),
                ("OverheadCrane", &mut crane),
            ] {
                i.do_step(t, case.h, true)
                    .map_err(|_| refused(fmu, "stopped"))?;
            }
        }
    }
    // As numpy's degrees: x * (180 / pi).
    let degrees = |x: f64| x * (180.0 / std::f64::consts::PI);
    Ok([0, 1].map(|axis| Axis {
        residual_deg: degrees(residual[axis]),
        max_swing_deg: degrees(max_swing[axis]),
        move_time_s: reference_end,
    }))
}

/// The FMU at `path` with only what this machine needs extracted: the model description,
/// this platform's binary folder and the resources. The FMUs carry binaries for several
/// platforms; inflating only one makes a batch start several times faster.
fn import_for_this_machine(path: &Path) -> Result<Fmi2Import, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
    let dir = tempfile::Builder::new()
        .prefix("sweep-runner")
        .tempdir()
        .map_err(|e| e.to_string())?;
    let mut description = String::new();
    std::io::Read::read_to_string(
        &mut archive
            .by_name("modelDescription.xml")
            .map_err(|e| format!("modelDescription.xml: {e}"))?,
        &mut description,
    )
    .map_err(|e| e.to_string())?;
    std::fs::write(dir.path().join("modelDescription.xml"), &description)
        .map_err(|e| e.to_string())?;
    let import = <Fmi2Import as FmiImport>::new(dir, &description).map_err(|e| e.to_string())?;
    let id = import
        .model_description()
        .co_simulation
        .as_ref()
        .map(|cs| cs.model_identifier.clone())
        .ok_or("the FMU has no co-simulation interface")?;
    let library = import.shared_lib_path(&id).map_err(|e| e.to_string())?;
    let binaries = library.parent().ok_or("no binary folder")?.to_path_buf();
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| e.to_string())?;
        // Names that would leave the folder are not extracted (nor needed).
        let Some(name) = entry.enclosed_name() else {
            continue;
        };
        if entry.is_dir() || !(name.starts_with(&binaries) || name.starts_with("resources")) {
            continue;
        }
        let target = import.archive_path().join(&name);
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
        }
        let mut out = std::fs::File::create(&target).map_err(|e| e.to_string())?;
        std::io::copy(&mut entry, &mut out).map_err(|e| format!("{}: {e}", name.display()))?;
    }
    Ok(import)
}

fn main() {
    log::set_logger(&Collect).expect("the only logger");
    log::set_max_level(log::LevelFilter::Trace);
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: sweep-runner FMU_DIR < cases.jsonl > results.jsonl");
        std::process::exit(2);
    };
    let import = |name: &str| {
        let path = Path::new(&dir).join(format!("{name}.fmu"));
        import_for_this_machine(&path).unwrap_or_else(|e| {
            eprintln!("sweep-runner: cannot import {}: {e}", path.display());
            std::process::exit(2);
        })
    };
    let fmus = Fmus {
        profile: import("MotionProfile"),
        shaper: import("InputShaper"),
        crane: import("OverheadCrane"),
    };
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for line in std::io::stdin().lock().lines() {
        let line = line.expect("stdin is readable");
        if line.trim().is_empty() {
            continue;
        }
        let outcome = match serde_json::from_str::<Case>(&line) {
            Ok(case) => match run(&fmus, &case) {
                Ok(axes) => Outcome {
                    case_id: case.case_id,
                    axes: Some(axes),
                    error: None,
                },
                Err(error) => Outcome {
                    case_id: case.case_id,
                    axes: None,
                    error: Some(error),
                },
            },
            Err(e) => Outcome {
                case_id: String::new(),
                axes: None,
                error: Some(format!("not a case: {e}")),
            },
        };
        serde_json::to_writer(&mut out, &outcome).expect("stdout is writable");
        writeln!(out).expect("stdout is writable");
        out.flush().expect("stdout is writable");
    }
}
