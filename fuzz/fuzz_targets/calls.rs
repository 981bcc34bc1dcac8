//! Random call sequences with random arguments on each FMU.
//!
//! Input: a byte-coded program (see `Op` in src/lib.rs and `program` below). Byte 0 picks the FMU,
//! byte 1 a wrong fmi2Instantiate to try first, byte 2 loggingOn; then each operation is
//! an opcode byte followed by its arguments, read by [`Input`] (value references in and
//! out of range, NULL arrays, NaN, negative, huge and wrong times and steps).
//!
//! Checked: no crash; every status is fmi2OK, fmi2Discard or fmi2Error (fmi2Fatal is a
//! caught panic, a bug), and fmi2Discard comes only from fmi2DoStep and the status
//! functions; besides, whatever the state, the statuses that the arguments alone decide:
//! fmi2Error for NULL arrays with n > 0, unknown value references, wrong types, a wrong
//! size, a changed serialized state or a NULL FMU state, and fmi2OK for fmi2Reset and for
//! the FMU state functions on valid arguments. The Model Exchange functions run on the
//! same instance, or on a Model Exchange one the program switches to.
#![no_main]

use antisway::fmi::interface::BaseType;
use antisway::fmi::{Model, ValueReference};
use antisway::fmi2::ffi;
use antisway::fmi2::sys::*;
use antisway::fmi2::Function;
use antisway::fmus::input_shaper::InputShaper;
use antisway::fmus::motion_profile::MotionProfile;
use antisway::fmus::overhead_crane::OverheadCrane;
use antisway_fuzz::{callbacks, checked, expect, instantiate, model_guid, Fmu, Input, Op};
use libfuzzer_sys::fuzz_target;
use std::ffi::CString;
use std::ptr::{null, null_mut};

fuzz_target!(|data: &[u8]| {
    let mut input = Input::new(data);
    match input.u8() % 3 {
        0 => program::<InputShaper>(&mut input),
        1 => program::<OverheadCrane>(&mut input),
        _ => program::<MotionProfile>(&mut input),
    }
});

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Operations longer programs are cut to, so that one input cannot run for minutes.
const MAX_OPS: usize = 200;

/// FMU state slots a program can use.
const SLOTS: usize = 3;

/// Run the program in `input` on a new instance of `M`.
fn program<M: Model>(input: &mut Input) {
    wrong_instantiate::<M>(input.u8());
    let mut s = Session::<M>::new(input.bool());
    for _ in 0..MAX_OPS {
        if input.is_empty() {
            break;
        }
        let op = Op::from_byte(input.u8());
        s.run(op, input);
    }
    s.free_states();
}

/// fmi2Instantiate with one wrong argument (chosen by `which`) must return NULL.
fn wrong_instantiate<M: Model>(which: u8) {
    let guid = model_guid::<M>();
    let functions = callbacks();
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        ..callbacks()
    };
    let (name, fmu_type, guid, functions) = match which % 8 {
        0 => return,
        1 => (
            None,
            fmi2Type_fmi2CoSimulation,
            Some(guid),
            Some(&functions),
        ),
        2 => (
            Some(""),
            fmi2Type_fmi2CoSimulation,
            Some(guid),
            Some(&functions),
        ),
        // Neither fmi2ModelExchange (0, which the crane and the profile accept) nor
        // fmi2CoSimulation (1).
        3 => (Some("x"), 2, Some(guid), Some(&functions)),
        4 => (
            Some("x"),
            fmi2Type_fmi2CoSimulation,
            Some("{0}"),
            Some(&functions),
        ),
        5 => (Some("x"), fmi2Type_fmi2CoSimulation, None, Some(&functions)),
        6 => (Some("x"), fmi2Type_fmi2CoSimulation, Some(guid), None),
        _ => (
            Some("x"),
            fmi2Type_fmi2CoSimulation,
            Some(guid),
            Some(&no_logger),
        ),
    };
    let c = instantiate::<M>(name, fmu_type, guid, functions, false);
    assert!(
        c.is_null(),
        "fmi2Instantiate accepted wrong argument {}",
        which % 8
    );
}

/// An instance, its FMU state slots, and the time the program believes it is at.
struct Session<M: Model> {
    fmu: Fmu<M>,
    slots: [fmi2FMUstate; SLOTS],
    /// (time, start time) when each slot was taken.
    slot_times: [(f64, f64); SLOTS],
    time: f64,
    start: f64,
}

/// NULL arrays requested by a flags byte: bit 0 the value references, bit 1 the values.
fn nulls(flags: u8) -> (bool, bool) {
    (flags & 1 != 0, flags & 2 != 0)
}

/// `v`'s pointer, or NULL when `null`.
fn ptr<T>(v: &[T], null: bool) -> *const T {
    if null {
        std::ptr::null()
    } else {
        v.as_ptr()
    }
}

/// `v`'s mutable pointer, or NULL when `null`.
fn ptr_mut<T>(v: &mut [T], null: bool) -> *mut T {
    if null {
        std::ptr::null_mut()
    } else {
        v.as_mut_ptr()
    }
}

impl<M: Model> Session<M> {
    fn new(logging_on: bool) -> Self {
        Self {
            fmu: Fmu::new(logging_on),
            slots: [null_mut(); SLOTS],
            slot_times: [(0.0, 0.0); SLOTS],
            time: 0.0,
            start: 0.0,
        }
    }

    /// Whether every value reference exists and is read by the fmi2 functions of `base`
    /// (fmi2GetInteger and fmi2SetInteger also take Enumerations).
    fn all_valid(vrs: &[ValueReference], base: BaseType) -> bool {
        vrs.iter().all(|&vr| {
            M::INTERFACE
                .variable(vr)
                .is_some_and(|v| match v.kind.base_type() {
                    BaseType::Enumeration => base == BaseType::Integer,
                    own => own == base,
                })
        })
    }

    fn vrs(input: &mut Input, n: usize) -> Vec<ValueReference> {
        (0..n).map(|_| input.vr::<M>()).collect()
    }

    fn run(&mut self, op: Op, input: &mut Input) {
        let c = self.fmu.c();
        let name = format!("{op:?}");
        // SAFETY (every ffi call below): `c` is a live instance of `M`; every array
        // pointer is NULL or points to at least `n` elements of a live Vec; every FMU
        // state passed is NULL or a live state of `M` from `self.slots`, which holds only
        // states the layer returned and sets a slot to NULL when it is freed.
        let status = unsafe {
            match op {
                Op::SetupExperiment => {
                    let (start, defined, stop) = (input.f64(), input.bool(), input.f64());
                    let s = ffi::setup_experiment::<M>(c, start, defined.into(), stop);
                    if s == OK {
                        self.start = start;
                    }
                    s
                }
                Op::EnterInitializationMode => {
                    let s = ffi::enter_initialization_mode::<M>(c);
                    if s == OK {
                        self.time = self.start;
                    }
                    s
                }
                Op::ExitInitializationMode => ffi::exit_initialization_mode::<M>(c),
                Op::Terminate => ffi::terminate::<M>(c),
                Op::Reset => {
                    let s = ffi::reset::<M>(c);
                    expect("fmi2Reset", s, OK);
                    (self.time, self.start) = (0.0, 0.0);
                    s
                }
                Op::Get => self.get(input),
                Op::Set => self.set(input),
                Op::DoStep => {
                    let t = if input.u8() < 0xc0 {
                        self.time
                    } else {
                        input.f64()
                    };
                    let h = input.f64();
                    let s = ffi::do_step::<M>(c, t, h);
                    if s == OK {
                        self.time = t + h;
                    }
                    s
                }
                Op::GetFmuState => {
                    let k = input.u8() as usize % SLOTS;
                    if input.u8() == 0xff {
                        expect(&name, ffi::get_fmu_state::<M>(c, null_mut()), ERROR);
                    }
                    let s = ffi::get_fmu_state::<M>(c, &mut self.slots[k]);
                    expect(&name, s, OK);
                    self.slot_times[k] = (self.time, self.start);
                    s
                }
                Op::SetFmuState => {
                    let k = input.u8() as usize % SLOTS;
                    let s = ffi::set_fmu_state::<M>(c, self.slots[k]);
                    let expected = if self.slots[k].is_null() { ERROR } else { OK };
                    expect(&name, s, expected);
                    if s == OK {
                        (self.time, self.start) = self.slot_times[k];
                    }
                    s
                }
                Op::FreeFmuState => {
                    let k = input.u8() as usize % SLOTS;
                    if input.u8() == 0xff {
                        expect(&name, ffi::free_fmu_state::<M>(c, null_mut()), ERROR);
                    }
                    let s = ffi::free_fmu_state::<M>(c, &mut self.slots[k]);
                    expect(&name, s, OK);
                    assert!(self.slots[k].is_null(), "fmi2FreeFMUstate left the pointer");
                    s
                }
                Op::SerializeRoundTrip => self.serialize_round_trip(input),
                Op::SerializedSize => {
                    let k = input.u8() as usize % SLOTS;
                    let state = self.slots[k];
                    let mut size = 0;
                    let s = ffi::serialized_fmu_state_size::<M>(c, state, &mut size);
                    expect(&name, s, if state.is_null() { ERROR } else { OK });
                    let s = ffi::serialized_fmu_state_size::<M>(c, state, null_mut());
                    expect(&name, s, ERROR);
                    s
                }
                Op::SetDebugLogging => self.set_debug_logging(input),
                Op::SetRealInputDerivatives => {
                    let n = input.u8() as usize % 4;
                    let vrs = Self::vrs(input, n);
                    let orders: Vec<i32> = (0..n).map(|_| input.i32()).collect();
                    let slopes: Vec<f64> = (0..n).map(|_| input.f64()).collect();
                    let flags = input.u8();
                    let (vr_null, value_null) = nulls(flags);
                    let s = ffi::set_real_input_derivatives::<M>(
                        c,
                        ptr(&vrs, vr_null),
                        n,
                        ptr(&orders, flags & 4 != 0),
                        ptr(&slopes, value_null),
                    );
                    let refused =
                        n > 0 && (flags & 7 != 0 || !Self::all_valid(&vrs, BaseType::Real));
                    if refused {
                        expect(&name, s, ERROR);
                    }
                    s
                }
                Op::GetStatus => self.get_status(input),
                Op::Strings => {
                    let n = input.u8() as usize % 3;
                    let (f, fname) = if input.bool() {
                        (Function::GetValues, "fmi2GetString")
                    } else {
                        (Function::SetValues, "fmi2SetString")
                    };
                    let s = ffi::no_strings::<M>(c, f, fname, n);
                    if n > 0 {
                        expect(fname, s, ERROR);
                    }
                    s
                }
                Op::NotProvided => {
                    let (f, fname) = match input.u8() % 3 {
                        0 => (
                            Function::GetDirectionalDerivative,
                            "fmi2GetDirectionalDerivative",
                        ),
                        1 => (
                            Function::GetRealOutputDerivatives,
                            "fmi2GetRealOutputDerivatives",
                        ),
                        _ => (Function::CancelStep, "fmi2CancelStep"),
                    };
                    let s = ffi::not_provided::<M>(c, f, fname, "not provided");
                    expect(fname, s, ERROR);
                    s
                }
                Op::ModelExchange => self.model_exchange(input),
            }
        };
        checked(&name, status);
        if status == fmi2Status_fmi2Discard {
            assert!(
                matches!(op, Op::DoStep | Op::GetStatus),
                "{name} returned fmi2Discard"
            );
        }
    }

    /// fmi2GetReal/Integer/Boolean of `n` value references.
    fn get(&mut self, input: &mut Input) -> fmi2Status {
        // SAFETY: as in `run`: a live instance, arrays of at least `n` elements of
        // live Vecs or NULL, and FMU states from `self.slots`.
        unsafe {
            let c = self.fmu.c();
            let base =
                [BaseType::Real, BaseType::Integer, BaseType::Boolean][input.u8() as usize % 3];
            let n = input.u8() as usize % 8;
            let vrs = Self::vrs(input, n);
            let (vr_null, value_null) = nulls(input.u8());
            let vr = ptr(&vrs, vr_null);
            let s = match base {
                BaseType::Real => {
                    let mut v = vec![0.0; n];
                    ffi::get_real::<M>(c, vr, n, ptr_mut(&mut v, value_null))
                }
                BaseType::Integer | BaseType::Enumeration => {
                    let mut v = vec![0; n];
                    ffi::get_integer::<M>(c, vr, n, ptr_mut(&mut v, value_null))
                }
                BaseType::Boolean => {
                    let mut v = vec![0; n];
                    ffi::get_boolean::<M>(c, vr, n, ptr_mut(&mut v, value_null))
                }
            };
            if n > 0 && (vr_null || value_null || !Self::all_valid(&vrs, base)) {
                expect("fmi2Get*", s, ERROR);
            }
            s
        }
    }

    /// fmi2SetReal/Integer/Boolean of `n` value references.
    fn set(&mut self, input: &mut Input) -> fmi2Status {
        // SAFETY: as in `run`: a live instance, arrays of at least `n` elements of
        // live Vecs or NULL, and FMU states from `self.slots`.
        unsafe {
            let c = self.fmu.c();
            let base =
                [BaseType::Real, BaseType::Integer, BaseType::Boolean][input.u8() as usize % 3];
            let n = input.u8() as usize % 8;
            let vrs = Self::vrs(input, n);
            let (vr_null, value_null) = nulls(input.u8());
            let vr = ptr(&vrs, vr_null);
            let s = match base {
                BaseType::Real => {
                    let v: Vec<f64> = (0..n).map(|_| input.f64()).collect();
                    ffi::set_real::<M>(c, vr, n, ptr(&v, value_null))
                }
                BaseType::Integer | BaseType::Enumeration => {
                    let v: Vec<i32> = (0..n).map(|_| input.i32()).collect();
                    ffi::set_integer::<M>(c, vr, n, ptr(&v, value_null))
                }
                BaseType::Boolean => {
                    // Any nonzero fmi2Boolean is true; 0..3 covers 0, 1 and others.
                    let v: Vec<i32> = (0..n).map(|_| i32::from(input.u8() % 3)).collect();
                    ffi::set_boolean::<M>(c, vr, n, ptr(&v, value_null))
                }
            };
            if n > 0 && (vr_null || value_null || !Self::all_valid(&vrs, base)) {
                expect("fmi2Set*", s, ERROR);
            }
            s
        }
    }

    /// Serialize slot `j` (with a size that may be wrong), maybe change one byte, and
    /// deserialize into slot `k`.
    fn serialize_round_trip(&mut self, input: &mut Input) -> fmi2Status {
        // SAFETY: as in `run`: a live instance, arrays of at least `n` elements of
        // live Vecs or NULL, and FMU states from `self.slots`.
        unsafe {
            let c = self.fmu.c();
            let (j, k) = (input.u8() as usize % SLOTS, input.u8() as usize % SLOTS);
            let state = self.slots[j];
            let mut size = 0;
            let s = ffi::serialized_fmu_state_size::<M>(c, state, &mut size);
            if state.is_null() {
                expect("fmi2SerializedFMUstateSize", s, ERROR);
                return s;
            }
            expect("fmi2SerializedFMUstateSize", s, OK);
            let delta = [0, 0, 0, 1, -1, 8][input.u8() as usize % 6];
            let given = size.wrapping_add_signed(delta);
            let mut bytes = vec![0u8; size.max(given)];
            let s = ffi::serialize_fmu_state::<M>(c, state, bytes.as_mut_ptr().cast(), given);
            expect(
                "fmi2SerializeFMUstate",
                s,
                if delta == 0 { OK } else { ERROR },
            );
            if delta != 0 {
                return s;
            }
            // Change one byte (or none), or cut the bytes short.
            let (position, xor, cut) = (input.u32() as usize % size, input.u8(), input.u8());
            bytes[position] ^= xor;
            let length = if cut == 0xff { position } else { size };
            let changed = xor != 0 || length != size;
            let s = ffi::deserialize_fmu_state::<M>(
                c,
                bytes.as_ptr().cast(),
                length,
                &mut self.slots[k],
            );
            expect(
                "fmi2DeSerializeFMUstate",
                s,
                if changed { ERROR } else { OK },
            );
            if s == OK {
                self.slot_times[k] = self.slot_times[j];
            }
            s
        }
    }

    /// fmi2SetDebugLogging with up to 3 categories, known, unknown or NULL.
    fn set_debug_logging(&mut self, input: &mut Input) -> fmi2Status {
        // SAFETY: as in `run`: a live instance, arrays of at least `n` elements of
        // live Vecs or NULL, and FMU states from `self.slots`.
        unsafe {
            const NAMES: [&str; 5] = [
                "logStatusDiscard",
                "logStatusError",
                "logStatusFatal",
                "logCalls",
                "bogus",
            ];
            let on = input.bool();
            let n = input.u8() as usize % 4;
            let picks: Vec<usize> = (0..n)
                .map(|_| input.u8() as usize % (NAMES.len() + 1))
                .collect();
            let strings: Vec<CString> = NAMES.iter().map(|s| CString::new(*s).unwrap()).collect();
            let categories: Vec<fmi2String> = picks
                .iter()
                .map(|&p| strings.get(p).map_or(null(), |s| s.as_ptr()))
                .collect();
            let array_null = input.u8() == 0xff;
            let s = ffi::set_debug_logging::<M>(
                self.fmu.c(),
                on.into(),
                n,
                ptr(&categories, array_null),
            );
            let bad_name = picks.iter().any(|&p| p >= NAMES.len() - 1);
            if n > 0 && (array_null || bad_name) {
                expect("fmi2SetDebugLogging", s, ERROR);
            }
            s
        }
    }

    /// fmi2Get*Status, with the answers that export_fmu! gives.
    fn get_status(&mut self, input: &mut Input) -> fmi2Status {
        // SAFETY: as in `run`: a live instance, arrays of at least `n` elements of
        // live Vecs or NULL, and FMU states from `self.slots`.
        unsafe {
            let c = self.fmu.c();
            let kind = fmi2StatusKind::from(input.u8() % 6);
            let no_value = input.u8() == 0xff;
            let s = match input.u8() % 5 {
                0 => {
                    let mut v = 0;
                    let p = if no_value { null_mut() } else { &mut v };
                    ffi::get_status::<M, fmi2Status>(c, "fmi2GetStatus", kind, p, |_, _| None)
                }
                1 => {
                    let mut v = 0.0;
                    let p = if no_value { null_mut() } else { &mut v };
                    ffi::get_status::<M, fmi2Real>(c, "fmi2GetRealStatus", kind, p, |i, k| {
                        (k == fmi2StatusKind_fmi2LastSuccessfulTime)
                            .then(|| i.last_successful_time())
                    })
                }
                2 => {
                    let mut v = 0;
                    let p = if no_value { null_mut() } else { &mut v };
                    ffi::get_status::<M, fmi2Integer>(c, "fmi2GetIntegerStatus", kind, p, |_, _| {
                        None
                    })
                }
                3 => {
                    let mut v = 0;
                    let p = if no_value { null_mut() } else { &mut v };
                    ffi::get_status::<M, fmi2Boolean>(c, "fmi2GetBooleanStatus", kind, p, |_, k| {
                        (k == fmi2StatusKind_fmi2Terminated).then_some(0)
                    })
                }
                _ => {
                    let mut v = null();
                    let p = if no_value { null_mut() } else { &mut v };
                    ffi::get_status::<M, fmi2String>(c, "fmi2GetStringStatus", kind, p, |_, _| None)
                }
            };
            if no_value {
                expect("fmi2Get*Status", s, ERROR);
            }
            s
        }
    }

    /// Free every state still held: fmi2OK in any state but fatal.
    /// A Model Exchange call chosen by the next byte, or a new instance of either type
    /// (the FMU states of the old one freed). Arrays of a wrong length or NULL are
    /// fmi2Error whatever the state.
    fn model_exchange(&mut self, input: &mut Input) -> fmi2Status {
        let c = self.fmu.c();
        let me = M::INTERFACE.model_exchange;
        let states = me.map_or(0, |me| me.states.len());
        let indicators = me.map_or(0, |me| me.event_indicators.len());
        // SAFETY: as in `run`: a live instance, and arrays of at least `n` elements of
        // live Vecs or NULL.
        unsafe {
            match input.u8() % 11 {
                0 => {
                    let logging_on = input.bool();
                    let fresh = if input.bool() {
                        Fmu::<M>::model_exchange(logging_on)
                    } else {
                        Some(Fmu::<M>::new(logging_on))
                    };
                    if let Some(fmu) = fresh {
                        self.free_states();
                        self.fmu = fmu;
                        (self.time, self.start) = (0.0, 0.0);
                    }
                    OK
                }
                1 => ffi::enter_event_mode::<M>(c),
                2 => ffi::enter_continuous_time_mode::<M>(c),
                3 => {
                    let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
                    let null = input.u8() == 0xff;
                    let out = if null { null_mut() } else { info.as_mut_ptr() };
                    let s = ffi::new_discrete_states::<M>(c, out);
                    if null {
                        expect("fmi2NewDiscreteStates", s, ERROR);
                    }
                    s
                }
                4 => {
                    let (mut event, mut stop) = (0, 0);
                    let null = input.u8() == 0xff;
                    let event_ptr: *mut fmi2Boolean = if null { null_mut() } else { &mut event };
                    let s = ffi::completed_integrator_step::<M>(c, event_ptr, &mut stop);
                    if null {
                        expect("fmi2CompletedIntegratorStep", s, ERROR);
                    }
                    s
                }
                5 => ffi::set_time::<M>(c, input.f64()),
                which => {
                    let n = input.u8() as usize % 16;
                    let mut x: Vec<f64> = (0..n).map(|_| input.f64()).collect();
                    let null = input.u8() == 0xff;
                    let (name, s, expected) = match which {
                        6 => (
                            "fmi2SetContinuousStates",
                            ffi::set_continuous_states::<M>(c, ptr(&x, null), n),
                            states,
                        ),
                        7 => (
                            "fmi2GetContinuousStates",
                            ffi::get_continuous_states::<M>(c, ptr_mut(&mut x, null), n),
                            states,
                        ),
                        8 => (
                            "fmi2GetDerivatives",
                            ffi::get_derivatives::<M>(c, ptr_mut(&mut x, null), n),
                            states,
                        ),
                        9 => (
                            "fmi2GetEventIndicators",
                            ffi::get_event_indicators::<M>(c, ptr_mut(&mut x, null), n),
                            indicators,
                        ),
                        _ => (
                            "fmi2GetNominalsOfContinuousStates",
                            ffi::get_nominals_of_continuous_states::<M>(
                                c,
                                ptr_mut(&mut x, null),
                                n,
                            ),
                            states,
                        ),
                    };
                    if n != expected || (null && n > 0) {
                        expect(name, s, ERROR);
                    }
                    s
                }
            }
        }
    }

    fn free_states(&mut self) {
        for slot in &mut self.slots {
            // SAFETY: `c` is a live instance of `M`; `slot` is NULL or a live state of it.
            let s = unsafe { ffi::free_fmu_state::<M>(self.fmu.c(), slot) };
            expect("fmi2FreeFMUstate", s, OK);
        }
    }
}
