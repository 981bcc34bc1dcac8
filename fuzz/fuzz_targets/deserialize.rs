//! fmi2DeSerializeFMUstate and fmi3DeserializeFMUState on arbitrary bytes, for each of
//! the three FMUs.
//!
//! Input: one mode byte, then the bytes to deserialize. With an odd mode byte the last 8
//! bytes are replaced by the correct checksum first, so that mutations of the real states
//! in corpus/deserialize/ get past the envelope into the payload parser of the layer and
//! of each model. The FMI 3.0 instance gets the same bytes with, when bit 1 of the mode
//! byte is set, its own instantiation token written into the envelope (and resealed).
//!
//! Checked for every FMU: the status is fmi2OK or fmi2Error and an error is logged; only
//! bytes carrying this model's GUID are accepted; an accepted state serializes to bytes
//! that read back to the same bytes, and it can be set and stepped without fmi2Fatal; and the instance can be
//! reset and run afterwards, whatever happened.
#![no_main]

use antisway::fmi::interface::BaseType;
use antisway::fmi::Model;
use antisway::fmi2::ffi;
use antisway::fmi2::sys::*;
use antisway::fmi3::ffi as ffi3;
use antisway::fmi3::sys::*;
use antisway::fmus::overhead_crane::OverheadCrane;
use antisway::fmus::{input_shaper::InputShaper, motion_profile::MotionProfile};
use antisway_fuzz::{
    checked, envelope_guid, expect, messages, messages3, model_guid, model_token, reseal, vrs_of,
    with_token, Fmu, Fmu3,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let mut bytes = rest.to_vec();
    if mode & 1 == 1 {
        reseal(&mut bytes);
    }
    check::<InputShaper>(&bytes);
    check::<OverheadCrane>(&bytes);
    check::<MotionProfile>(&bytes);
    let retoken = mode & 2 == 2;
    check3::<InputShaper>(&bytes, retoken);
    check3::<OverheadCrane>(&bytes, retoken);
    check3::<MotionProfile>(&bytes, retoken);
});

/// fmi3DeserializeFMUState of `bytes` (with this model's token when `retoken`) on a
/// fresh FMI 3.0 instance of `M`: OK or Error, never Fatal; an error is logged and stores
/// nothing; an accepted state carries the token, reads back to itself, and can be set
/// and stepped from where it stands without fmi3Fatal.
fn check3<M: Model>(bytes: &[u8], retoken: bool) {
    let bytes = if retoken {
        with_token(bytes, model_token::<M>())
    } else {
        bytes.to_vec()
    };
    let fmu = Fmu3::<M>::new();
    let c = fmu.c();
    let logged_before = messages3();
    let mut state: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: `c` is a live FMI 3.0 instance of `M`, `bytes` readable for its length and
    // `state` a writable null state pointer.
    let status =
        unsafe { ffi3::deserialize_fmu_state::<M>(c, bytes.as_ptr(), bytes.len(), &mut state) };
    checked("fmi3DeserializeFMUState", status);
    if status != OK {
        assert_eq!(status, ERROR, "fmi3DeserializeFMUState: only OK or Error");
        assert!(state.is_null(), "a refused state was stored");
        assert!(messages3() > logged_before, "the error was not logged");
        return;
    }
    assert_eq!(envelope_guid(&bytes), Some(model_token::<M>().as_bytes()));
    let written = serialize3::<M>(c, state);
    let mut again: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: as above, for `written` and a new null state pointer.
    let s =
        unsafe { ffi3::deserialize_fmu_state::<M>(c, written.as_ptr(), written.len(), &mut again) };
    expect("fmi3DeserializeFMUState of a written state", s, OK);
    assert_eq!(
        serialize3::<M>(c, again),
        written,
        "a written state does not read back"
    );
    // SAFETY: `again` and `state` are live states of `M`, freed here once each; `c` is live.
    unsafe {
        expect(
            "fmi3FreeFMUState",
            ffi3::free_fmu_state::<M>(c, &mut again),
            OK,
        );
        expect("fmi3SetFMUState", ffi3::set_fmu_state::<M>(c, state), OK);
        let time_vr = antisway::fmi3::model_description::time_value_reference(M::INTERFACE);
        let mut t = 0.0;
        checked(
            "fmi3GetFloat64",
            ffi3::get_float64::<M>(c, &time_vr, 1, &mut t, 1),
        );
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, 0.0);
        checked(
            "fmi3DoStep",
            ffi3::do_step::<M>(
                c,
                t,
                0.01,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            ),
        );
        expect(
            "fmi3FreeFMUState",
            ffi3::free_fmu_state::<M>(c, &mut state),
            OK,
        );
    }
}

/// The serialized bytes of an FMI 3.0 `state`, which must succeed.
fn serialize3<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: `c` is a live instance and `state` a live state of `M`; `size` is writable.
    let s = unsafe { ffi3::serialized_fmu_state_size::<M>(c, state, &mut size) };
    expect("fmi3SerializedFMUStateSize", s, OK);
    let mut out = vec![0u8; size];
    // SAFETY: as above, and `out` has `size` writable bytes.
    let s = unsafe { ffi3::serialize_fmu_state::<M>(c, state, out.as_mut_ptr(), size) };
    expect("fmi3SerializeFMUState", s, OK);
    out
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Deserialize `bytes` on a fresh instance of `M` and check what follows.
fn check<M: Model>(bytes: &[u8]) {
    let fmu = Fmu::<M>::new(false);
    let c = fmu.c();
    let logged_before = messages();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `c` is a live instance of `M`, `bytes` is readable for its length and
    // `state` is a writable null state pointer.
    let status = unsafe {
        ffi::deserialize_fmu_state::<M>(c, bytes.as_ptr().cast(), bytes.len(), &mut state)
    };
    checked("fmi2DeSerializeFMUstate", status);
    if status != OK {
        assert_eq!(status, ERROR, "fmi2DeSerializeFMUstate: only OK or Error");
        assert!(state.is_null(), "a refused state was stored");
        assert!(messages() > logged_before, "the error was not logged");
        restart::<M>(c);
        return;
    }
    let ours = envelope_guid(bytes) == Some(model_guid::<M>().as_bytes());
    assert!(
        ours,
        "{} accepted a state without its GUID",
        M::INTERFACE.model_identifier
    );
    assert!(!state.is_null(), "fmi2OK without a state");
    // The bytes written back need not be the same (any NaN reads as "no stop time" and
    // is written as the one quiet NaN), but they must read back to themselves.
    let written = serialize::<M>(c, state);
    let mut again: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: as above, for `written` and a new null state pointer.
    let s = unsafe {
        ffi::deserialize_fmu_state::<M>(c, written.as_ptr().cast(), written.len(), &mut again)
    };
    expect("fmi2DeSerializeFMUstate of a written state", s, OK);
    assert_eq!(
        serialize::<M>(c, again),
        written,
        "a written state does not read back"
    );
    // SAFETY: `again` is a live state of `M`; the call frees it.
    expect(
        "fmi2FreeFMUstate",
        unsafe { ffi::free_fmu_state::<M>(c, &mut again) },
        OK,
    );
    // SAFETY: `state` is a live state of `M`, allocated by the deserialization above.
    expect(
        "fmi2SetFMUstate",
        unsafe { ffi::set_fmu_state::<M>(c, state) },
        OK,
    );
    run_on::<M>(c);
    // SAFETY: `state` is a live state of `M`; the call frees it and sets it to null.
    expect(
        "fmi2FreeFMUstate",
        unsafe { ffi::free_fmu_state::<M>(c, &mut state) },
        OK,
    );
    restart::<M>(c);
}

/// The serialized bytes of `state`, which must succeed.
fn serialize<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: `c` is a live instance and `state` a live state of `M`; `size` is writable.
    let s = unsafe { ffi::serialized_fmu_state_size::<M>(c, state, &mut size) };
    expect("fmi2SerializedFMUstateSize", s, OK);
    let mut out = vec![0u8; size];
    // SAFETY: as above, and `out` has `size` writable bytes.
    let s = unsafe { ffi::serialize_fmu_state::<M>(c, state, out.as_mut_ptr().cast(), size) };
    expect("fmi2SerializeFMUstate", s, OK);
    out
}

/// Read every variable, step once from the current time and read again: whatever the
/// restored state, no call may end in fmi2Fatal.
fn run_on<M: Model>(c: fmi2Component) {
    read_all::<M>(c);
    let mut t = 0.0;
    // SAFETY: `c` is a live instance of `M`; `t` is writable.
    let s = unsafe {
        ffi::get_status::<M, fmi2Real>(
            c,
            "fmi2GetRealStatus",
            fmi2StatusKind_fmi2LastSuccessfulTime,
            &mut t,
            |i, _| Some(i.last_successful_time()),
        )
    };
    if checked("fmi2GetRealStatus", s) == OK {
        // SAFETY: `c` is a live instance of `M`.
        checked("fmi2DoStep", unsafe { ffi::do_step::<M>(c, t, 0.01) });
        read_all::<M>(c);
    }
    // SAFETY: `c` is a live instance of `M`.
    checked("fmi2Terminate", unsafe { ffi::terminate::<M>(c) });
}

/// fmi2GetReal, fmi2GetInteger and fmi2GetBoolean of all variables of each type.
fn read_all<M: Model>(c: fmi2Component) {
    let reals = vrs_of::<M>(&[BaseType::Real]);
    let integers = vrs_of::<M>(&[BaseType::Integer, BaseType::Enumeration]);
    let booleans = vrs_of::<M>(&[BaseType::Boolean]);
    let mut r = vec![0.0; reals.len()];
    let mut i = vec![0; integers.len()];
    let mut b = vec![0; booleans.len()];
    // SAFETY: `c` is a live instance of `M`; each value array has as many writable
    // elements as its value-reference array.
    unsafe {
        checked(
            "fmi2GetReal",
            ffi::get_real::<M>(c, reals.as_ptr(), r.len(), r.as_mut_ptr()),
        );
        checked(
            "fmi2GetInteger",
            ffi::get_integer::<M>(c, integers.as_ptr(), i.len(), i.as_mut_ptr()),
        );
        checked(
            "fmi2GetBoolean",
            ffi::get_boolean::<M>(c, booleans.as_ptr(), b.len(), b.as_mut_ptr()),
        );
    }
}

/// After anything, fmi2Reset brings the instance back to a working start: it initializes
/// with the start values and steps.
fn restart<M: Model>(c: fmi2Component) {
    // SAFETY (all calls): `c` is a live instance of `M`.
    unsafe {
        expect("fmi2Reset", ffi::reset::<M>(c), OK);
        expect(
            "fmi2SetupExperiment",
            ffi::setup_experiment::<M>(c, 0.0, 0, 0.0),
            OK,
        );
        expect(
            "fmi2EnterInitializationMode",
            ffi::enter_initialization_mode::<M>(c),
            OK,
        );
        expect(
            "fmi2ExitInitializationMode",
            ffi::exit_initialization_mode::<M>(c),
            OK,
        );
        expect("fmi2DoStep", ffi::do_step::<M>(c, 0.0, 0.01), OK);
    }
}
