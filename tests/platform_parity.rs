//! The same numbers on every platform, and in both FMI versions. The paper's cases
//! (MotionProfile -> InputShaper -> OverheadCrane, the master of examples/paper.py) run
//! through the `fmi` crate against the built FMI 2.0 and FMI 3.0 FMUs, and the FMI 2.0
//! state-machine table (every function in every state) and a Model Exchange run (a
//! master's RK4 on the two-mode crane, the profile's time events) against the FMI 2.0
//! ones; each is written as a record, `target/platform-parity/fmi<N>-<platform>.txt`.
//!
//! Run natively (x86_64 Linux), the test writes the reference records and requires the
//! FMI 3.0 FMUs to give the FMI 2.0 FMUs' numbers bit for bit (one model code).
//! Cross-compiled and run under Wine (`x86_64-pc-windows-gnu`) or qemu-user
//! (`aarch64-unknown-linux-gnu`) by `scripts/cross-test`, it loads the Windows or aarch64
//! binaries of the same archives and requires its records to equal the reference ones bit
//! for bit: the models take their transcendental functions from `libm` (src/math.rs), so
//! nothing depends on the platform's C library, and the inputs here are computed without
//! it. FMI 2.0 has no aarch64 platform, so there only the FMI 3.0 record is made.
//! Whether the numbers are right is the business of the other tests (fmpy against closed
//! forms and scipy); a few checks below make sure the record is not empty talk.

use antisway::fmi::{Causality, Interface, Kind, Model};
use antisway::fmus::input_shaper::{self, InputShaper};
use antisway::fmus::motion_profile::{self, MotionProfile};
use antisway::fmus::overhead_crane::{self, OverheadCrane};
use fmi::traits::FmiImport;
use fmi_sys::fmi2 as c;
use std::ffi::CString;
use std::fmt::Write as _;
use std::path::PathBuf;

mod common;

use common::{Fmi2, Fmi3, Slave, Version};

/// The FMI 2.0 platform this test binary runs on, if FMI 2.0 names one.
const FMI2_PLATFORM: Option<&str> = if cfg!(target_arch = "aarch64") {
    None
} else if cfg!(windows) {
    Some("win64")
} else {
    Some("linux64")
};

/// The FMI 3.0 platform this test binary runs on.
const FMI3_PLATFORM: &str = if cfg!(target_arch = "aarch64") {
    "aarch64-linux"
} else if cfg!(windows) {
    "x86_64-windows"
} else {
    "x86_64-linux"
};

fn record_path(version: &str, platform: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/platform-parity")
        .join(format!("{version}-{platform}.txt"))
}

/// Write `record` as this platform's, and on another platform than the reference one
/// require it to equal the reference record line for line.
fn write_and_compare(version: &str, platform: &str, reference: &str, record: &str) {
    let path = record_path(version, platform);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, record).unwrap();
    if platform == reference {
        return;
    }
    let reference_path = record_path(version, reference);
    let expected = std::fs::read_to_string(&reference_path).unwrap_or_else(|e| {
        panic!(
            "{} is missing ({e}): run `cargo test --test platform_parity` natively first",
            reference_path.display()
        )
    });
    assert_eq!(
        expected.lines().count(),
        record.lines().count(),
        "{version}: the records of {reference} and {platform} have different lengths"
    );
    let differing: Vec<_> = expected
        .lines()
        .zip(record.lines())
        .enumerate()
        .filter(|(_, (a, b))| a != b)
        .collect();
    if let Some((line, (there, here))) = differing.first() {
        panic!(
            "{version}: {} of {} lines differ from {reference}; the first, line {}:\n  {reference}: {there}\n  {platform}: {here}",
            differing.len(),
            record.lines().count(),
            line + 1
        );
    }
}

#[test]
fn every_platform_and_version_computes_the_reference_records_bit_for_bit() {
    let mut fmi3 = String::new();
    paper_cases::<Fmi3>(&mut fmi3);
    write_and_compare("fmi3", FMI3_PLATFORM, "x86_64-linux", &fmi3);
    if let Some(platform) = FMI2_PLATFORM {
        let mut fmi2 = String::new();
        paper_cases::<Fmi2>(&mut fmi2);
        // One model code: the FMI 3.0 FMUs compute the FMI 2.0 FMUs' numbers.
        assert!(
            fmi2 == fmi3,
            "the FMI 3.0 paper cases differ from the FMI 2.0 ones"
        );
        state_machine_table(&mut fmi2);
        model_exchange(&mut fmi2);
        write_and_compare("fmi2", platform, "linux64", &fmi2);
    }
}

// ---- the paper's cases -------------------------------------------------------------

/// The nominal rope the shaper is designed for, and its pendulum frequency.
const L_DESIGN: f64 = 2.5;
const G: f64 = 9.81;

struct Case {
    shaper: (&'static str, i32),
    drive: (&'static str, i32),
    l: f64,
    m: f64,
}

/// The cases of examples/paper.py: both drives; rope at 2.5 m and 1.9 m with no shaper,
/// ZV, ZVD and EI; payload at 3500 kg and 10500 kg with no shaper and EI.
fn cases() -> Vec<Case> {
    const NONE: (&str, i32) = ("none", 1);
    const ZV: (&str, i32) = ("ZV", 2);
    const ZVD: (&str, i32) = ("ZVD", 3);
    const EI: (&str, i32) = ("EI", 6);
    let mut out = Vec::new();
    for drive in [("PD", 1), ("kinematic", 3)] {
        for l in [L_DESIGN, 1.9] {
            for shaper in [NONE, ZV, ZVD, EI] {
                out.push(Case {
                    shaper,
                    drive,
                    l,
                    m: 7000.0,
                });
            }
        }
        for m in [3500.0, 10500.0] {
            for shaper in [NONE, EI] {
                out.push(Case {
                    shaper,
                    drive,
                    l: L_DESIGN,
                    m,
                });
            }
        }
    }
    out
}

/// FNV-1a over the bits of every value of a run.
fn fnv(hash: u64, value: f64) -> u64 {
    value.to_bits().to_le_bytes().iter().fold(hash, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    })
}

fn paper_cases<V: Version>(record: &mut String) {
    let (profile_fmu, shaper_fmu, crane_fmu) = (
        V::import("MotionProfile"),
        V::import("InputShaper"),
        V::import("OverheadCrane"),
    );
    // As in examples/paper.py: the step divides the tap spacing (half a design period).
    let f_n = (G / L_DESIGN).sqrt() / (2.0 * std::f64::consts::PI);
    let tap_spacing = 0.5 / f_n;
    let h = tap_spacing / (tap_spacing / 0.01).round();
    let stop_time = 20.238 + 1.0 / f_n + 70.5;
    let steps = (stop_time / h).round() as usize;
    // The largest |theta| over the last 70 s of each PD case with the rope at 2.5 m.
    let mut residuals = Vec::new();
    for case in cases() {
        use input_shaper::vr as s;
        use motion_profile::vr as p;
        use overhead_crane::vr as k;
        let mut profile = V::start(&profile_fmu, "profile", &|_| {});
        let mut shaper = V::start(&shaper_fmu, "shaper", &|i| {
            i.set_reals(&[s::F_N], &[f_n]);
            i.set_items(&[s::SHAPER], &[case.shaper.1]);
        });
        let mut crane = V::start(&crane_fmu, "crane", &|i| {
            i.set_reals(&[k::L, k::M], &[case.l, case.m]);
            i.set_items(&[k::MODE], &[case.drive.1]);
        });
        let kinematic = case.drive.0 == "kinematic";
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
        let label = format!(
            "paper {} {} l={} m={}",
            case.drive.0, case.shaper.0, case.l, case.m
        );
        let mut hash = 0xcbf2_9ce4_8422_2325u64;
        let mut residual = 0.0f64;
        let (mut u, mut y, mut out) = ([0.0; 2], [0.0; 2], [0.0; 4]);
        for step in 0..=steps {
            let t = step as f64 * h;
            profile.get_reals(&source, &mut u);
            shaper.set_reals(&[s::U_X, s::U_Y], &u);
            shaper.get_reals(&[s::Y_X, s::Y_Y], &mut y);
            crane.set_reals(&sink, &y);
            crane.get_reals(&[k::THETA_X, k::THETA_Y, k::X, k::Y], &mut out);
            hash = u.iter().chain(&y).chain(&out).fold(hash, |h, &v| fnv(h, v));
            if step % 100 == 0 || step == steps {
                let bits: Vec<String> = y
                    .iter()
                    .chain(&out)
                    .map(|v| format!("{:016x}", v.to_bits()))
                    .collect();
                writeln!(record, "{label} t={t:.4} {}", bits.join(" ")).unwrap();
            }
            if t > stop_time - 70.0 {
                residual = residual.max(out[0].abs()).max(out[1].abs());
            }
            if step < steps {
                profile.step(t, h);
                shaper.step(t, h);
                crane.step(t, h);
            }
        }
        writeln!(record, "{label} hash={hash:016x}").unwrap();
        if !kinematic && case.l == L_DESIGN && case.m == 7000.0 {
            residuals.push((case.shaper.0, residual));
        }
        // Every PD move ends at the target (8 m, 4 m) within a centimetre (the drive still
        // carries the unshaped swing at the end; the kinematic drive drifts by the hold of
        // the acceleration over a step, which paper.py does not use).
        assert!(
            kinematic || (out[2] - 8.0).abs() < 1e-2 && (out[3] - 4.0).abs() < 1e-2,
            "{label}: {out:?}"
        );
    }
    // With the rope matched, every shaper leaves under a tenth of the unshaped swing
    // (README: ZV 2.3 %, ZVD 0.5 %, EI 4.9 % of it).
    let unshaped = residuals[0].1;
    assert_eq!(residuals[0].0, "none");
    for (shaper, residual) in &residuals[1..] {
        assert!(
            *residual < 0.1 * unshaped,
            "{shaper}: {residual} against {unshaped} unshaped"
        );
    }
}

// ---- the state-machine table -------------------------------------------------------

const STATES: [&str; 6] = [
    "instantiated",
    "initialization mode",
    "step complete",
    "step failed",
    "terminated",
    "error",
];

const FUNCTIONS: [&str; 30] = [
    "SetDebugLogging",
    "SetupExperiment",
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "GetReal",
    "GetInteger",
    "GetBoolean",
    "GetString",
    "SetReal",
    "SetInteger",
    "SetBoolean",
    "SetString",
    "GetFMUstate",
    "SetFMUstate",
    "FreeFMUstate",
    "SerializedFMUstateSize",
    "SerializeFMUstate",
    "DeSerializeFMUstate",
    "GetDirectionalDerivative",
    "SetRealInputDerivatives",
    "GetRealOutputDerivatives",
    "DoStep",
    "CancelStep",
    "GetStatus",
    "GetRealStatus",
    "GetIntegerStatus",
    "GetBooleanStatus",
    "GetStringStatus",
];

const H: f64 = 0.01;

/// The first Real variable of the first of `causalities` that has one.
fn first_real(interface: &Interface, causalities: &[Causality]) -> u32 {
    let index = causalities
        .iter()
        .find_map(|&causality| {
            interface
                .variables
                .iter()
                .position(|v| v.causality == causality && matches!(v.kind, Kind::Real { .. }))
        })
        .expect("every FMU has Real outputs, and inputs or parameters");
    u32::try_from(index).unwrap()
}

/// One FMU's raw functions, an instance of it, a state saved right after instantiation,
/// and the Real variables set (an input, or a parameter where there is none) and got.
struct Raw<'a> {
    b: &'a c::Fmi2Binding,
    c: c::fmi2Component,
    saved: c::fmi2FMUstate,
    input: u32,
    output: u32,
}

impl<'a> Raw<'a> {
    /// A new instance driven into `state`, or `None` where the FMU cannot reach it.
    fn new(
        b: &'a c::Fmi2Binding,
        guid: &CString,
        interface: &Interface,
        state: &str,
    ) -> Option<Self> {
        let callbacks = c::fmi2CallbackFunctions {
            logger: Some(c::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let name = CString::new("table").unwrap();
        let crane = interface.model_identifier == "OverheadCrane";
        if state == "step failed" && !crane {
            return None;
        }
        // SAFETY: the binding holds the FMU's functions; every pointer passed lives across
        // the call; the instance is freed in Drop.
        unsafe {
            let c = b.fmi2Instantiate(
                name.as_ptr(),
                c::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            );
            assert!(!c.is_null(), "instantiate {}", interface.model_identifier);
            let mut saved = std::ptr::null_mut();
            assert_eq!(b.fmi2GetFMUstate(c, &mut saved), c::fmi2Status_fmi2OK);
            let raw = Self {
                b,
                c,
                saved,
                input: first_real(interface, &[Causality::Input, Causality::Parameter]),
                output: first_real(interface, &[Causality::Output]),
            };
            let expect = |status: c::fmi2Status, wanted: c::fmi2Status| {
                assert_eq!(status, wanted, "reaching {state}")
            };
            match state {
                "instantiated" => {}
                "error" => expect(b.fmi2DoStep(c, 0.0, H, 1), c::fmi2Status_fmi2Error),
                _ => {
                    expect(
                        b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                        c::fmi2Status_fmi2OK,
                    );
                    expect(b.fmi2EnterInitializationMode(c), c::fmi2Status_fmi2OK);
                    if state == "step failed" {
                        // Force mode with a force that overflows the step (fmi2Discard).
                        let mode = overhead_crane::vr::MODE;
                        expect(b.fmi2SetInteger(c, &mode, 1, &2), c::fmi2Status_fmi2OK);
                        let f_x = overhead_crane::vr::F_X_IN;
                        expect(b.fmi2SetReal(c, &f_x, 1, &1e300), c::fmi2Status_fmi2OK);
                    }
                    if state != "initialization mode" {
                        expect(b.fmi2ExitInitializationMode(c), c::fmi2Status_fmi2OK);
                        let stepped = if state == "step failed" {
                            c::fmi2Status_fmi2Discard
                        } else {
                            c::fmi2Status_fmi2OK
                        };
                        expect(b.fmi2DoStep(c, 0.0, H, 1), stepped);
                    }
                    if state == "terminated" {
                        expect(b.fmi2Terminate(c), c::fmi2Status_fmi2OK);
                    }
                }
            }
            Some(raw)
        }
    }

    /// The status of `function` called with ordinary arguments.
    fn call(&self, function: &str) -> c::fmi2Status {
        let (b, c) = (self.b, self.c);
        let (input, output) = (self.input, self.output);
        let (mut real, mut integer, mut boolean) = (0.0, 0, 0);
        let mut string: c::fmi2String = std::ptr::null();
        let mut status = 0;
        let no_vr = std::ptr::null::<c::fmi2ValueReference>();
        // SAFETY: as in `new`; the value arrays hold as many values as the calls say, the
        // saved state was made by this instance, and a state got here is freed here.
        unsafe {
            match function {
                "SetDebugLogging" => b.fmi2SetDebugLogging(c, 0, 0, std::ptr::null()),
                "SetupExperiment" => b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                "EnterInitializationMode" => b.fmi2EnterInitializationMode(c),
                "ExitInitializationMode" => b.fmi2ExitInitializationMode(c),
                "Terminate" => b.fmi2Terminate(c),
                "Reset" => b.fmi2Reset(c),
                "GetReal" => b.fmi2GetReal(c, &output, 1, &mut real),
                "GetInteger" => b.fmi2GetInteger(c, no_vr, 0, &mut integer),
                "GetBoolean" => b.fmi2GetBoolean(c, no_vr, 0, &mut boolean),
                "GetString" => b.fmi2GetString(c, no_vr, 0, &mut string),
                "SetReal" => b.fmi2SetReal(c, &input, 1, &0.0),
                "SetInteger" => b.fmi2SetInteger(c, no_vr, 0, &0),
                "SetBoolean" => b.fmi2SetBoolean(c, no_vr, 0, &0),
                "SetString" => b.fmi2SetString(c, no_vr, 0, &string),
                "GetFMUstate" | "FreeFMUstate" => {
                    let mut state = std::ptr::null_mut();
                    let got = b.fmi2GetFMUstate(c, &mut state);
                    let freed = b.fmi2FreeFMUstate(c, &mut state);
                    if function == "GetFMUstate" {
                        got
                    } else {
                        freed
                    }
                }
                "SetFMUstate" => b.fmi2SetFMUstate(c, self.saved),
                "SerializedFMUstateSize" => b.fmi2SerializedFMUstateSize(c, self.saved, &mut 0),
                "SerializeFMUstate" | "DeSerializeFMUstate" => {
                    let mut size = 0;
                    b.fmi2SerializedFMUstateSize(c, self.saved, &mut size);
                    let mut bytes = vec![0 as c::fmi2Byte; size];
                    let serialized =
                        b.fmi2SerializeFMUstate(c, self.saved, bytes.as_mut_ptr(), size);
                    if function == "SerializeFMUstate" {
                        return serialized;
                    }
                    let mut state = std::ptr::null_mut();
                    let status = b.fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut state);
                    if !state.is_null() {
                        b.fmi2FreeFMUstate(c, &mut state);
                    }
                    status
                }
                "GetDirectionalDerivative" => {
                    b.fmi2GetDirectionalDerivative(c, &output, 1, &input, 1, &0.0, &mut real)
                }
                "SetRealInputDerivatives" => b.fmi2SetRealInputDerivatives(c, &input, 1, &1, &0.0),
                "GetRealOutputDerivatives" => {
                    b.fmi2GetRealOutputDerivatives(c, &output, 1, &1, &mut real)
                }
                "DoStep" => b.fmi2DoStep(c, H, H, 1),
                "CancelStep" => b.fmi2CancelStep(c),
                "GetStatus" => b.fmi2GetStatus(c, c::fmi2StatusKind_fmi2DoStepStatus, &mut status),
                "GetRealStatus" => {
                    b.fmi2GetRealStatus(c, c::fmi2StatusKind_fmi2LastSuccessfulTime, &mut real)
                }
                "GetIntegerStatus" => {
                    b.fmi2GetIntegerStatus(c, c::fmi2StatusKind_fmi2DoStepStatus, &mut integer)
                }
                "GetBooleanStatus" => {
                    b.fmi2GetBooleanStatus(c, c::fmi2StatusKind_fmi2Terminated, &mut boolean)
                }
                "GetStringStatus" => {
                    b.fmi2GetStringStatus(c, c::fmi2StatusKind_fmi2PendingStatus, &mut string)
                }
                other => unreachable!("no call for {other}"),
            }
        }
    }
}

impl Drop for Raw<'_> {
    fn drop(&mut self) {
        // SAFETY: the saved state and the instance are this struct's own.
        unsafe {
            self.b.fmi2FreeFMUstate(self.c, &mut self.saved);
            self.b.fmi2FreeInstance(self.c);
        }
    }
}

fn state_machine_table(record: &mut String) {
    const OK: c::fmi2Status = c::fmi2Status_fmi2OK;
    const ERROR: c::fmi2Status = c::fmi2Status_fmi2Error;
    for interface in [
        InputShaper::INTERFACE,
        OverheadCrane::INTERFACE,
        MotionProfile::INTERFACE,
    ] {
        let name = interface.model_identifier;
        let import = common::import(name);
        let binding = import.binding(name).expect("the FMU's library loads");
        let guid = CString::new(import.model_description().guid.as_str()).unwrap();
        for state in STATES {
            for function in FUNCTIONS {
                let Some(raw) = Raw::new(&binding, &guid, interface, state) else {
                    continue;
                };
                let status = raw.call(function);
                writeln!(record, "table {name} {state:?} fmi2{function} {status}").unwrap();
                // Spot checks against the standard's table (FMI 2.0.4, 4.2.4), so that a
                // record of refusals only could not pass.
                let expected = match (state, function) {
                    ("step complete", "DoStep" | "GetReal" | "Terminate") => Some(OK),
                    ("initialization mode", "SetReal" | "ExitInitializationMode") => Some(OK),
                    ("instantiated", "SetupExperiment" | "SetReal") => Some(OK),
                    ("instantiated", "DoStep" | "GetReal" | "ExitInitializationMode") => {
                        Some(ERROR)
                    }
                    ("terminated", "DoStep" | "SetReal") => Some(ERROR),
                    (_, "Reset" | "GetFMUstate" | "SetFMUstate") => Some(OK),
                    _ => None,
                };
                if let Some(expected) = expected {
                    assert_eq!(status, expected, "{name} in {state}: fmi2{function}");
                }
            }
        }
    }
}

// ---- Model Exchange ------------------------------------------------------------------

/// The two-mode crane (a 700 kg hook on 1.5 m of rigging) released at 0.1 rad in force
/// mode without force, 2 s of a master's RK4 at 1 ms through the FMU's derivatives: the
/// 13 states every 100 steps; then the profile's time events.
fn model_exchange(record: &mut String) {
    use fmi::fmi2::instance::ModelExchange;
    use overhead_crane::vr;
    let import = common::import("OverheadCrane");
    let reals = [
        (vr::THETA_X_0, 0.1),
        (vr::THETA_Y_0, -0.05),
        (vr::M_HOOK, 700.0),
        (vr::L_RIGGING, 1.5),
    ];
    let (mut crane, _) = common::start_me(&import, &reals, &[(vr::MODE, 2)]);
    for k in 1..=20 {
        let x = common::rk4(&mut crane, 0.1 * (k - 1) as f64, 0.1 * k as f64, 100);
        let bits: Vec<String> = x.iter().map(|v| format!("{:016x}", v.to_bits())).collect();
        writeln!(record, "me OverheadCrane {k} {}", bits.join(" ")).unwrap();
    }
    let import = common::import("MotionProfile");
    let (mut profile, mut flags) = common::start_me(&import, &[], &[]);
    let mut events = 0;
    while let Some(t) = flags.next_event_time {
        writeln!(record, "me MotionProfile event {:016x}", t.to_bits()).unwrap();
        profile.set_time(t).unwrap();
        profile.enter_event_mode().unwrap();
        flags = fmi::EventFlags::default();
        profile.new_discrete_states(&mut flags).unwrap();
        profile.enter_continuous_time_mode().unwrap();
        events += 1;
    }
    // Not empty talk: the move's five corners after t = 0.
    assert_eq!(events, 5);
}
