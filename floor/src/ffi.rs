//! The C functions of `c/floor.h`.

use std::ffi::c_char;

/// `floor_crane` of `c/floor.h`.
#[repr(C)]
pub struct FloorCrane {
    pub m_x: f64,
    pub m_y: f64,
    pub m: f64,
    pub l: f64,
    pub g: f64,
    pub k_p_x: f64,
    pub k_d_x: f64,
    pub k_p_y: f64,
    pub k_d_y: f64,
    pub f_max: f64,
    pub h_int: f64,
    pub x_ref: f64,
    pub y_ref: f64,
    pub s: [f64; 8],
}

/// The harness's opaque FMU handle.
#[repr(C)]
pub struct FloorFmu {
    _private: [u8; 0],
}

extern "C" {
    pub fn floor_crane_rhs(c: *const FloorCrane, s: *const f64, ds: *mut f64);
    pub fn floor_crane_step(c: *mut FloorCrane, h: f64);
    pub fn floor_fmu_open(
        library: *const c_char,
        guid: *const c_char,
        resources: *const c_char,
        n_int: i32,
        int_vrs: *const u32,
        int_values: *const i32,
        n_bool: i32,
        bool_vrs: *const u32,
        bool_values: *const i32,
        n_real: i32,
        real_vrs: *const u32,
        real_values: *const f64,
        error: *mut c_char,
    ) -> *mut FloorFmu;
    pub fn floor_fmu_steps(
        fmu: *mut FloorFmu,
        n: i64,
        h: f64,
        n_in: i32,
        in_vrs: *const u32,
        inputs: *const f64,
        period: i64,
        out_vrs: *const u32,
    ) -> f64;
    pub fn floor_fmu_calls(fmu: *mut FloorFmu, n: i64, set: i32, vr: u32) -> f64;
    pub fn floor_fmu_close(fmu: *mut FloorFmu);
}
