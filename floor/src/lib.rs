//! The performance floor of the FMUs: what the same work costs in plain C.
//!
//! The C side (`c/`, compiled with -O2 by the build script) holds a plain-C crane (the
//! paper's equations with the mass matrix eliminated by hand, straight-line RK4), a
//! minimal FMI 2.0 feedthrough FMU, and a harness that dlopens an FMU and drives it in a
//! tight loop as a C master would. `benches/floor.rs` prints the ratios; the tests check
//! that the C crane computes what the Rust crane computes.

mod ffi;

use antisway::crane::{CraneParams, State};
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::ffi::{c_char, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::NonNull;

/// The plain-C crane in position mode (PD drive with saturation, fixed rope), stepped
/// with RK4 sub-steps of `h_int`.
pub struct CCrane(ffi::FloorCrane);

impl CCrane {
    /// The crane `p` at `state`, integrated with sub-steps of at most `h_int`.
    pub fn new(p: &CraneParams, h_int: f64, state: State) -> Self {
        Self(ffi::FloorCrane {
            m_x: p.m_x,
            m_y: p.m_y,
            m: p.m,
            l: p.l,
            g: p.g,
            k_p_x: p.k_p_x,
            k_d_x: p.k_d_x,
            k_p_y: p.k_p_y,
            k_d_y: p.k_d_y,
            f_max: p.force_limit(),
            h_int,
            x_ref: 0.0,
            y_ref: 0.0,
            s: state,
        })
    }

    /// Set the position references.
    pub fn set_references(&mut self, x_ref: f64, y_ref: f64) {
        self.0.x_ref = x_ref;
        self.0.y_ref = y_ref;
    }

    /// The state `[x, y, theta_x, theta_y, x', y', theta_x', theta_y']`.
    pub fn state(&self) -> &State {
        &self.0.s
    }

    /// `d/dt` of state `s` under the current references.
    pub fn rhs(&self, s: &State) -> State {
        let mut ds = [0.0; 8];
        // SAFETY: both pointers are to 8 valid f64s and `self.0` is a valid struct; the C
        // function reads `s` and the struct and writes `ds` only.
        unsafe { ffi::floor_crane_rhs(&self.0, s.as_ptr(), ds.as_mut_ptr()) };
        ds
    }

    /// Advance over `h`.
    pub fn step(&mut self, h: f64) {
        // SAFETY: `self.0` is a valid, exclusively borrowed struct; the C function only
        // reads and writes its fields.
        unsafe { ffi::floor_crane_step(&mut self.0, h) };
    }
}

/// An FMI 2.0 co-simulation FMU loaded by the C harness (dlopen), instantiated and
/// initialized, ready for stepping.
pub struct CHarness(NonNull<ffi::FloorFmu>);

/// Parameters to set before initialization, as (value reference, value).
#[derive(Debug, Clone, Default)]
pub struct Parameters {
    /// Integer (and Enumeration) parameters.
    pub ints: Vec<(u32, i32)>,
    /// Boolean parameters.
    pub bools: Vec<(u32, bool)>,
    /// Real parameters.
    pub reals: Vec<(u32, f64)>,
}

/// Where an FMU's binary and resources are, and its GUID.
pub struct Binary {
    /// The shared library.
    pub library: PathBuf,
    /// The GUID of its model description.
    pub guid: String,
    /// The resources folder as a file URI.
    pub resources: String,
}

impl CHarness {
    /// Load `binary`, set the `parameters` in initialization mode and initialize; the
    /// harness's message on failure.
    pub fn open(binary: &Binary, parameters: &Parameters) -> Result<Self, String> {
        let Parameters { ints, bools, reals } = parameters;
        let text = |s: &str| CString::new(s).map_err(|e| format!("{s:?}: {e}"));
        let library = text(&binary.library.to_string_lossy())?;
        let (guid, resources) = (text(&binary.guid)?, text(&binary.resources)?);
        let (int_vrs, int_values): (Vec<u32>, Vec<i32>) = ints.iter().copied().unzip();
        let (bool_vrs, bool_values): (Vec<u32>, Vec<i32>) =
            bools.iter().map(|&(vr, b)| (vr, i32::from(b))).unzip();
        let (real_vrs, real_values): (Vec<u32>, Vec<f64>) = reals.iter().copied().unzip();
        let mut error = [0 as c_char; 256];
        // SAFETY: the strings are NUL-terminated and outlive the call, each array has the
        // length passed with it, and `error` has the 256 bytes the harness may write.
        let fmu = unsafe {
            ffi::floor_fmu_open(
                library.as_ptr(),
                guid.as_ptr(),
                resources.as_ptr(),
                ints.len() as i32,
                int_vrs.as_ptr(),
                int_values.as_ptr(),
                bools.len() as i32,
                bool_vrs.as_ptr(),
                bool_values.as_ptr(),
                reals.len() as i32,
                real_vrs.as_ptr(),
                real_values.as_ptr(),
                error.as_mut_ptr(),
            )
        };
        NonNull::new(fmu).map(Self).ok_or_else(|| {
            // SAFETY: the harness wrote a NUL-terminated message into `error`.
            unsafe { CStr::from_ptr(error.as_ptr()) }
                .to_string_lossy()
                .into_owned()
        })
    }

    /// `n` steps of `h`: set the inputs `in_vrs` (at most 2: to `inputs[0..]` for `period`
    /// steps, then to `inputs[2..]`, alternating), fmi2DoStep, get the outputs `out_vrs`.
    /// The sum of the first output; NaN if a call failed.
    pub fn steps(
        &mut self,
        n: u64,
        h: f64,
        in_vrs: &[u32],
        inputs: [f64; 4],
        period: u64,
        out_vrs: [u32; 2],
    ) -> f64 {
        assert!(in_vrs.len() <= 2, "the harness sets at most 2 inputs");
        // SAFETY: the handle is open (closed only by Drop); the harness reads `in_vrs.len()`
        // value references, 4 inputs and 2 output value references.
        unsafe {
            ffi::floor_fmu_steps(
                self.0.as_ptr(),
                n as i64,
                h,
                in_vrs.len() as i32,
                in_vrs.as_ptr(),
                inputs.as_ptr(),
                period as i64,
                out_vrs.as_ptr(),
            )
        }
    }

    /// `n` calls of fmi2SetReal (`set`) or fmi2GetReal of the one value `vr`; NaN if a
    /// call failed.
    pub fn calls(&mut self, n: u64, set: bool, vr: u32) -> f64 {
        // SAFETY: the handle is open (closed only by Drop).
        unsafe { ffi::floor_fmu_calls(self.0.as_ptr(), n as i64, i32::from(set), vr) }
    }
}

impl Drop for CHarness {
    fn drop(&mut self) {
        // SAFETY: the handle came from floor_fmu_open and is closed only here, once.
        unsafe { ffi::floor_fmu_close(self.0.as_ptr()) }
    }
}

/// A built FMU of `target/fmu/`, extracted (kept as long as this value lives).
pub struct BuiltFmu {
    import: Fmi2Import,
}

impl BuiltFmu {
    /// `target/fmu/<name>.fmu` of the workspace.
    pub fn open(name: &str) -> Result<Self, String> {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../target/fmu/{name}.fmu"));
        fmi::import::from_path(&path)
            .map(|import| Self { import })
            .map_err(|e| {
                format!(
                    "{}: {e}; build the FMUs first: scripts/build-fmus",
                    path.display()
                )
            })
    }

    /// The binary for this machine.
    pub fn binary(&self) -> Binary {
        let md = self.import.model_description();
        let id = md
            .co_simulation
            .as_ref()
            .map_or("", |cs| cs.model_identifier.as_str());
        let library = self.import.archive_path().join(
            self.import
                .shared_lib_path(id)
                .expect("a supported platform"),
        );
        Binary {
            library,
            guid: md.guid.clone(),
            resources: self.import.canonical_resource_path_string(),
        }
    }
}

/// The minimal C feedthrough FMU built for the benchmark: inputs vr 0, 1, outputs vr 2, 3.
pub fn feedthrough() -> Binary {
    Binary {
        library: PathBuf::from(env!("FEEDTHROUGH_FMU")),
        guid: String::new(),
        resources: String::new(),
    }
}
