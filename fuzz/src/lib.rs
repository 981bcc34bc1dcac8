//! What both fuzz targets share: an FMU instance created through the generic export
//! layer with a real C logger, the status checks, and a reader that turns fuzz input
//! into arguments.

// The FMI constants keep their C names (fmi2Status_fmi2OK), also in patterns.
#![allow(non_upper_case_globals)]

use antisway::fmi::interface::BaseType;
use antisway::fmi::{Model, ValueReference};
use antisway::fmi2::ffi;
use antisway::fmi2::guid;
use antisway::fmi2::sys::*;
use antisway::fmi3::ffi as ffi3;
use antisway::fmi3::sys::*;
use std::collections::BTreeMap;
use std::ffi::CString;
use std::marker::PhantomData;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

extern "C" {
    /// The logger of src/logger.c: formats the message and counts it.
    fn antisway_fuzz_logger(
        environment: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
    fn antisway_fuzz_messages() -> u64;
}

/// How many messages the FMUs have logged so far in this process.
pub fn messages() -> u64 {
    // SAFETY: a C function without arguments that reads a counter.
    unsafe { antisway_fuzz_messages() }
}

/// The callbacks a master passes to fmi2Instantiate: only the logger is used.
pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(antisway_fuzz_logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Call `ffi::instantiate::<M>` with C strings made from the arguments (None for NULL).
pub fn instantiate<M: Model>(
    name: Option<&str>,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    functions: Option<&fmi2CallbackFunctions>,
    logging_on: bool,
) -> fmi2Component {
    let name = name.map(|s| CString::new(s).unwrap());
    let guid = guid.map(|s| CString::new(s).unwrap());
    let ptr = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
    let functions = functions.map_or(std::ptr::null(), |f| f as *const _);
    // SAFETY: every pointer is null or points to a live, NUL-terminated string or to a
    // callback struct, which outlive the call; the layer keeps copies, not the pointers.
    unsafe {
        ffi::instantiate::<M>(
            ptr(&name),
            fmu_type,
            ptr(&guid),
            functions,
            fmi2Boolean::from(logging_on),
        )
    }
}

/// The GUID of `M`, computed once: [`guid`] writes the whole model description, which
/// would otherwise take most of the time of each fuzz run.
pub fn model_guid<M: Model>() -> &'static str {
    static GUIDS: Mutex<BTreeMap<&'static str, &'static str>> = Mutex::new(BTreeMap::new());
    let mut guids = GUIDS.lock().unwrap();
    guids
        .entry(M::INTERFACE.model_identifier)
        .or_insert_with(|| guid(M::INTERFACE).leak())
}

/// A live instance of model `M`, freed on drop.
pub struct Fmu<M: Model> {
    c: fmi2Component,
    model: PhantomData<M>,
}

impl<M: Model> Fmu<M> {
    /// A new co-simulation instance with the right GUID.
    pub fn new(logging_on: bool) -> Self {
        Self::of_type(fmi2Type_fmi2CoSimulation, logging_on)
            .expect("fmi2Instantiate refused a correct call")
    }

    /// A new Model Exchange instance with the right GUID, for a model that has the
    /// interface; `None` (after checking that fmi2Instantiate refused) for one without.
    pub fn model_exchange(logging_on: bool) -> Option<Self> {
        let fmu = Self::of_type(fmi2Type_fmi2ModelExchange, logging_on);
        assert_eq!(
            fmu.is_some(),
            M::INTERFACE.model_exchange.is_some(),
            "fmi2Instantiate for Model Exchange"
        );
        fmu
    }

    fn of_type(fmu_type: fmi2Type, logging_on: bool) -> Option<Self> {
        let c = instantiate::<M>(
            Some("fuzz"),
            fmu_type,
            Some(model_guid::<M>()),
            Some(&callbacks()),
            logging_on,
        );
        (!c.is_null()).then_some(Self {
            c,
            model: PhantomData,
        })
    }

    /// The instance pointer, a live instance of `M` until `self` is dropped.
    pub fn c(&self) -> fmi2Component {
        self.c
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        // SAFETY: `c` is a live instance of `M`, created in `new` and freed only here.
        unsafe { ffi::free_instance::<M>(self.c) }
    }
}

/// Name of a status, for assertion messages.
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2Status_fmi2OK => "fmi2OK",
        fmi2Status_fmi2Warning => "fmi2Warning",
        fmi2Status_fmi2Discard => "fmi2Discard",
        fmi2Status_fmi2Error => "fmi2Error",
        fmi2Status_fmi2Fatal => "fmi2Fatal",
        fmi2Status_fmi2Pending => "fmi2Pending",
        _ => "not a status",
    }
}

/// Panic (a crash for libFuzzer) unless `s` is fmi2OK, fmi2Discard or fmi2Error: fmi2Fatal
/// means the layer caught a panic, which is a bug.
pub fn checked(call: &str, s: fmi2Status) -> fmi2Status {
    assert!(
        matches!(
            s,
            fmi2Status_fmi2OK | fmi2Status_fmi2Discard | fmi2Status_fmi2Error
        ),
        "{call} returned {}",
        status_name(s)
    );
    s
}

/// Panic unless `s` is `expected`.
pub fn expect(call: &str, s: fmi2Status, expected: fmi2Status) {
    checked(call, s);
    assert_eq!(
        s,
        expected,
        "{call} returned {}, expected {}",
        status_name(s),
        status_name(expected)
    );
}

/// Messages logged through the FMI 3.0 logger below.
static FMI3_MESSAGES: AtomicU64 = AtomicU64::new(0);

/// The FMI 3.0 logger callback: counts the message (FMI 3.0 messages are plain text).
extern "C" fn fmi3_logger(
    _environment: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    _message: fmi3String,
) {
    FMI3_MESSAGES.fetch_add(1, Ordering::Relaxed);
}

/// How many messages the FMI 3.0 instances have logged so far in this process.
pub fn messages3() -> u64 {
    FMI3_MESSAGES.load(Ordering::Relaxed)
}

/// The FMI 3.0 instantiation token of `M`, computed once (as [`model_guid`]).
pub fn model_token<M: Model>() -> &'static str {
    static TOKENS: Mutex<BTreeMap<&'static str, &'static str>> = Mutex::new(BTreeMap::new());
    let mut tokens = TOKENS.lock().unwrap();
    tokens
        .entry(M::INTERFACE.model_identifier)
        .or_insert_with(|| antisway::fmi3::instantiation_token(M::INTERFACE).leak())
}

/// A live FMI 3.0 co-simulation instance of model `M`, freed on drop.
pub struct Fmu3<M: Model> {
    c: fmi3Instance,
    model: PhantomData<M>,
}

impl<M: Model> Fmu3<M> {
    /// A new instance with the right token and the counting logger (logging on: with
    /// loggingOn = false an FMI 3.0 FMU calls no logger at all).
    pub fn new() -> Self {
        let name = CString::new("fuzz3").unwrap();
        let token = CString::new(model_token::<M>()).unwrap();
        // SAFETY: both strings are live and NUL-terminated; the logger is a valid
        // callback for the whole process.
        let c = unsafe {
            ffi3::instantiate_co_simulation::<M>(
                name.as_ptr(),
                token.as_ptr(),
                true,
                false,
                std::ptr::null_mut(),
                Some(fmi3_logger),
            )
        };
        assert!(
            !c.is_null(),
            "fmi3InstantiateCoSimulation refused a correct call"
        );
        Self {
            c,
            model: PhantomData,
        }
    }

    /// The instance pointer, a live instance of `M` until `self` is dropped.
    pub fn c(&self) -> fmi3Instance {
        self.c
    }
}

impl<M: Model> Default for Fmu3<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Drop for Fmu3<M> {
    fn drop(&mut self) {
        // SAFETY: `c` is a live instance of `M`, created in `new` and freed only here.
        unsafe { ffi3::free_instance::<M>(self.c) }
    }
}

/// `bytes` with the token in its envelope replaced by `token` (when the envelope holds
/// one of the same length) and resealed: a state of the FMI 2.0 corpus made into one an
/// FMI 3.0 instance reads past its envelope.
pub fn with_token(bytes: &[u8], token: &str) -> Vec<u8> {
    let mut out = bytes.to_vec();
    if envelope_guid(bytes).is_some_and(|g| g.len() == token.len()) {
        out[16..16 + token.len()].copy_from_slice(token.as_bytes());
        reseal(&mut out);
    }
    out
}

/// The value references of `M` whose variables have one of the types `bases`.
pub fn vrs_of<M: Model>(bases: &[BaseType]) -> Vec<ValueReference> {
    M::INTERFACE
        .variables
        .iter()
        .filter(|v| bases.contains(&v.kind.base_type()))
        .map(|v| v.vr)
        .collect()
}

/// 64-bit FNV-1a, the checksum of the serialized-state envelope (src/fmi/hash.rs).
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Replace the last 8 bytes by the checksum of the others, so that a mutated state
/// reaches the payload parser instead of stopping at the checksum.
pub fn reseal(bytes: &mut [u8]) {
    if let Some(body) = bytes.len().checked_sub(8) {
        let checksum = fnv1a_64(&bytes[..body]);
        bytes[body..].copy_from_slice(&checksum.to_le_bytes());
    }
}

/// The GUID recorded in a state envelope (magic, version u32, GUID length u32, GUID),
/// if the bytes are long enough to hold one.
pub fn envelope_guid(bytes: &[u8]) -> Option<&[u8]> {
    let len = u32::from_le_bytes(bytes.get(12..16)?.try_into().ok()?) as usize;
    bytes.get(16..16usize.checked_add(len)?)
}

/// The operations of the `calls` target, by opcode (the byte modulo their number).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Op {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    DoStep,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeRoundTrip,
    SerializedSize,
    SetDebugLogging,
    SetRealInputDerivatives,
    GetStatus,
    Strings,
    NotProvided,
    ModelExchange,
}

impl Op {
    const ALL: [Op; 19] = [
        Op::SetupExperiment,
        Op::EnterInitializationMode,
        Op::ExitInitializationMode,
        Op::Terminate,
        Op::Reset,
        Op::Get,
        Op::Set,
        Op::DoStep,
        Op::GetFmuState,
        Op::SetFmuState,
        Op::FreeFmuState,
        Op::SerializeRoundTrip,
        Op::SerializedSize,
        Op::SetDebugLogging,
        Op::SetRealInputDerivatives,
        Op::GetStatus,
        Op::Strings,
        Op::NotProvided,
        Op::ModelExchange,
    ];

    /// The operation of an opcode byte.
    pub fn from_byte(b: u8) -> Op {
        Op::ALL[b as usize % Op::ALL.len()]
    }
}

/// The bytes that [`Input::f64`] reads back as `x`, for writing seed programs.
pub fn encode_f64(x: f64) -> Vec<u8> {
    match SPECIAL.iter().position(|s| s.to_bits() == x.to_bits()) {
        Some(k) => vec![k as u8],
        None => [&[0xff][..], &x.to_bits().to_le_bytes()].concat(),
    }
}

/// Fuzz input read as a stream of arguments; reads past the end give zeros.
pub struct Input<'a> {
    data: &'a [u8],
}

/// Doubles that find the edge cases faster than random bits.
const SPECIAL: [f64; 24] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.01,
    1e-3,
    0.1,
    0.5,
    2.0,
    3.0,
    10.0,
    100.0,
    1e6,
    -0.01,
    1e300,
    -1e300,
    1e-300,
    f64::MIN_POSITIVE,
    5e-324,
    f64::MAX,
    f64::EPSILON,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

impl<'a> Input<'a> {
    /// Read `data` from the start.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data }
    }

    /// Whether everything was read.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// The next byte.
    pub fn u8(&mut self) -> u8 {
        let (&b, rest) = self.data.split_first().unwrap_or((&0, &[]));
        self.data = rest;
        b
    }

    /// The next `N` bytes, zero-padded.
    pub fn bytes<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0; N];
        let n = N.min(self.data.len());
        out[..n].copy_from_slice(&self.data[..n]);
        self.data = &self.data[n..];
        out
    }

    /// A Boolean.
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    /// A little-endian u32.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.bytes())
    }

    /// An i32: usually small, sometimes any.
    pub fn i32(&mut self) -> i32 {
        match self.u8() {
            b @ 0..=0xef => i32::from(b % 16) - 4,
            _ => self.u32() as i32,
        }
    }

    /// A double: usually one of [`SPECIAL`], sometimes any bit pattern.
    pub fn f64(&mut self) -> f64 {
        let b = self.u8() as usize;
        match SPECIAL.get(b) {
            Some(&x) => x,
            None if b < 0xe0 => (b as f64 - 100.0) / 8.0,
            None => f64::from_bits(u64::from_le_bytes(self.bytes())),
        }
    }

    /// A value reference of `M`: usually one that exists, sometimes any u32.
    pub fn vr<M: Model>(&mut self) -> ValueReference {
        let n = M::INTERFACE.variables.len() as u32;
        match self.u8() {
            b @ 0..=0xef => u32::from(b) % (n + 1),
            _ => self.u32(),
        }
    }
}
