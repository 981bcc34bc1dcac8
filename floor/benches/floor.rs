//! The performance floor of the FMUs, every ratio of issue 14 printed in one run.
//!
//! Each FMU is loaded by the C harness of `c/harness.c` (dlopen) and driven as a C master
//! drives it: set the inputs, fmi2DoStep, get two outputs. Against it, measured
//! alternately in the same run:
//! - the plain-C crane of `c/crane.c` (same equations, mass matrix eliminated by hand,
//!   straight-line RK4, -O2), for the crane;
//! - the minimal C feedthrough FMU of `c/feedthrough_fmu.c` under the same harness, for
//!   the shaper;
//! - the same loop on the Rust model directly (no C ABI), for the FMI layer's overhead.
//!
//! Then the per-call cost of fmi2SetReal / fmi2GetReal of one value, and the heap of one
//! instance of each model after initialization and after a day of simulated time.
//!
//! Run with `scripts/bench-floor` (it builds the FMUs first), or `cargo bench -p floor`
//! after `scripts/build-fmus`. `FLOOR_HOURS` sets the simulated hours of the memory run
//! (default 24).
// Reference inputs may use the platform's math (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::crane::{Crane, CraneParams, DriveInputs, DriveMode, InputValues, Solver};
use antisway::fmi::{Model, ValueReference, Values};
use antisway::fmus::{input_shaper, motion_profile, overhead_crane};
use floor::{feedthrough, BuiltFmu, CCrane, CHarness, Parameters};
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicIsize, Ordering};
use std::time::Instant;

/// The communication step.
const H: f64 = 0.01;
/// Steps per half period of the alternating inputs (10 s).
const PERIOD: u64 = 1_000;
/// Rounds of alternating measurements; each figure is the fastest round.
const ROUNDS: u32 = 5;

/// Counts the bytes the Rust models hold on the heap (the FMUs loaded by the harness
/// have their own allocator and are not counted).
struct Counting;

static LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);
static PEAK_BYTES: AtomicIsize = AtomicIsize::new(0);

// SAFETY: every call is forwarded to the system allocator with the same layout; the
// counters only observe.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let live = LIVE_BYTES.fetch_add(layout.size() as isize, Ordering::Relaxed);
        PEAK_BYTES.fetch_max(live + layout.size() as isize, Ordering::Relaxed);
        // SAFETY: the caller's layout is passed on unchanged.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// A loop of `n` steps, returning something that depends on the work.
type Loop<'a> = Box<dyn FnMut(u64) -> f64 + 'a>;

/// The ns per step of each loop, measured alternately `ROUNDS` times `n` steps: the
/// fastest round of each (the one least disturbed by the rest of the machine).
fn side_by_side(n: u64, loops: &mut [Loop<'_>]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; loops.len()];
    for _ in 0..ROUNDS {
        for (run, best) in loops.iter_mut().zip(&mut best) {
            let start = Instant::now();
            let checksum = black_box(run(n));
            assert!(
                checksum.is_finite(),
                "a loop failed (NaN): see the log above"
            );
            *best = best.min(start.elapsed().as_nanos() as f64 / n as f64);
        }
    }
    best
}

/// One line of a ratio against its goal.
fn ratio_line(what: &str, ratio: f64, goal: f64) {
    let verdict = if ratio <= goal { "meets" } else { "MISSES" };
    println!("  {what:<52} {ratio:>6.2}   goal <= {goal:<4} {verdict}");
}

/// The inputs of step `k`: the first pair for `PERIOD` steps, then the second, and so on.
fn input_at(k: u64, inputs: &[f64; 4]) -> [f64; 2] {
    let base = 2 * ((k / PERIOD) % 2) as usize;
    [inputs[base], inputs[base + 1]]
}

/// The loop the harness runs, on the Rust model directly: the same inputs into the
/// values, the step, the outputs computed and read.
struct Direct<M: Model> {
    model: M,
    values: Values,
    time: f64,
    k: u64,
}

impl<M: Model> Direct<M> {
    fn new(parameters: &Parameters) -> Self {
        let mut values = Values::start(M::INTERFACE);
        for &(vr, v) in &parameters.ints {
            values.set_integer(vr, v);
        }
        for &(vr, v) in &parameters.bools {
            values.set_boolean(vr, v);
        }
        for &(vr, v) in &parameters.reals {
            values.set_real(vr, v);
        }
        let model = M::initialize(&values, 0.0).expect("valid parameters");
        Self {
            model,
            values,
            time: 0.0,
            k: 0,
        }
    }

    fn steps(
        &mut self,
        n: u64,
        in_vrs: &[ValueReference],
        inputs: &[f64; 4],
        out: [ValueReference; 2],
    ) -> f64 {
        let mut sum = 0.0;
        for _ in 0..n {
            let u = input_at(self.k, inputs);
            for (&vr, &value) in in_vrs.iter().zip(&u) {
                self.values.set_real(vr, value);
            }
            self.model
                .do_step(&self.values, self.time, H)
                .expect("the step succeeds");
            self.model.calculate(&mut self.values);
            black_box(self.values.real(out[1]));
            sum += self.values.real(out[0]);
            self.time += H;
            self.k += 1;
        }
        sum
    }
}

/// One FMU's loop: the parameters, the inputs it is given and the outputs read.
struct Scenario {
    name: &'static str,
    parameters: Parameters,
    in_vrs: &'static [ValueReference],
    inputs: [f64; 4],
    out_vrs: [ValueReference; 2],
}

impl Scenario {
    fn harness<'a>(&'a self, fmu: &'a mut CHarness) -> Loop<'a> {
        Box::new(move |n| fmu.steps(n, H, self.in_vrs, self.inputs, PERIOD, self.out_vrs))
    }

    fn direct<'a, M: Model + 'a>(&'a self, direct: &'a mut Direct<M>) -> Loop<'a> {
        Box::new(move |n| direct.steps(n, self.in_vrs, &self.inputs, self.out_vrs))
    }
}

/// The crane's position references: a step to (8, 4) m and back every 10 s.
const CRANE_INPUTS: [f64; 4] = [8.0, 4.0, 0.0, 0.0];

fn crane_scenario(name: &'static str, solver: Solver) -> Scenario {
    use overhead_crane::vr;
    let (item, reals) = match solver {
        Solver::Rk4 { h_int } => (1, vec![(vr::H_INT, h_int)]),
        Solver::DormandPrince { rtol, atol } => (2, vec![(vr::RTOL, rtol), (vr::ATOL, atol)]),
        Solver::Dop853 { rtol, atol } => (3, vec![(vr::RTOL, rtol), (vr::ATOL, atol)]),
    };
    Scenario {
        name,
        parameters: Parameters {
            ints: vec![(vr::SOLVER, item)],
            reals,
            ..Parameters::default()
        },
        in_vrs: &[vr::X_REF, vr::Y_REF],
        inputs: CRANE_INPUTS,
        out_vrs: [vr::THETA_X, vr::THETA_Y],
    }
}

/// The C crane's loop: references in, step, the rope angles out.
fn c_crane_loop(crane: &mut CCrane) -> Loop<'_> {
    let mut k = 0;
    Box::new(move |n| {
        let mut sum = 0.0;
        for _ in 0..n {
            let [x_ref, y_ref] = input_at(k, &CRANE_INPUTS);
            crane.set_references(x_ref, y_ref);
            crane.step(H);
            black_box(crane.state()[3]);
            sum += crane.state()[2];
            k += 1;
        }
        sum
    })
}

/// The rope angles at every step of `steps` of the crane scenario with `solver`, from the
/// Rust crane.
fn rust_angles(solver: Solver, steps: u64) -> Vec<[f64; 2]> {
    let mut crane = Crane::new(CraneParams::default(), DriveMode::Position, solver, 0.0).unwrap();
    (0..steps)
        .map(|k| {
            let [x_ref, y_ref] = input_at(k, &CRANE_INPUTS);
            let drive = DriveInputs::held(InputValues {
                x_ref,
                y_ref,
                ..InputValues::default()
            });
            crane.advance(H, &drive).unwrap();
            [crane.state()[2], crane.state()[3]]
        })
        .collect()
}

/// The same from the C crane with RK4 sub-steps of `h_int`.
fn c_angles(h_int: f64, steps: u64) -> Vec<[f64; 2]> {
    let mut crane = CCrane::new(&CraneParams::default(), h_int, [0.0; 8]);
    (0..steps)
        .map(|k| {
            let [x_ref, y_ref] = input_at(k, &CRANE_INPUTS);
            crane.set_references(x_ref, y_ref);
            crane.step(H);
            [crane.state()[2], crane.state()[3]]
        })
        .collect()
}

fn max_error(a: &[[f64; 2]], reference: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(reference)
        .flat_map(|(a, r)| [(a[0] - r[0]).abs(), (a[1] - r[1]).abs()])
        .fold(0.0, f64::max)
}

fn open(fmu: &BuiltFmu, scenario: &Scenario) -> CHarness {
    CHarness::open(&fmu.binary(), &scenario.parameters)
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.name))
}

/// The crane: RK4 at 1 ms and Dormand-Prince 5(4) at the default tolerances against the C
/// crane.
fn crane(layer: &mut Vec<(String, f64)>) {
    let fmu = BuiltFmu::open("OverheadCrane").unwrap();
    println!("OverheadCrane: set x_ref, y_ref; fmi2DoStep(10 ms); get theta_x, theta_y");

    let rk4 = crane_scenario("RK4 h_int = 1 ms", Solver::Rk4 { h_int: 1e-3 });
    let (mut harness, mut direct) = (
        open(&fmu, &rk4),
        Direct::<overhead_crane::OverheadCrane>::new(&rk4.parameters),
    );
    let mut c = CCrane::new(&CraneParams::default(), 1e-3, [0.0; 8]);
    let t = side_by_side(
        2 * PERIOD,
        &mut [
            rk4.harness(&mut harness),
            rk4.direct(&mut direct),
            c_crane_loop(&mut c),
        ],
    );
    println!(
        "  RK4 h_int = 1 ms: FMU {:.0} ns, Rust model {:.0} ns, plain C {:.0} ns per step",
        t[0], t[1], t[2]
    );
    ratio_line("crane RK4 1 ms: FMU / plain C", t[0] / t[2], 1.2);
    layer.push(("OverheadCrane (RK4 1 ms)".into(), t[0] / t[1]));

    // Dormand-Prince at its default tolerances against the C crane at the RK4 step that
    // is at least as accurate, both against a converged reference over 20 s.
    let steps = 2 * PERIOD;
    let reference = rust_angles(
        Solver::DormandPrince {
            rtol: 1e-12,
            atol: 1e-14,
        },
        steps,
    );
    let dormand_prince = Solver::DormandPrince {
        rtol: 1e-8,
        atol: 1e-10,
    };
    let dp_error = max_error(&rust_angles(dormand_prince, steps), &reference);
    let (h_int, c_error) = (0..10)
        .map(|k| {
            let h_int = H / f64::from(1 << k);
            (h_int, max_error(&c_angles(h_int, steps), &reference))
        })
        .find(|&(_, e)| e <= dp_error)
        .expect("RK4 at h / 512 is as accurate as Dormand-Prince at 1e-8");
    let dp = crane_scenario("Dormand-Prince 5(4) rtol 1e-8", dormand_prince);
    let (mut harness, mut direct) = (
        open(&fmu, &dp),
        Direct::<overhead_crane::OverheadCrane>::new(&dp.parameters),
    );
    let mut c = CCrane::new(&CraneParams::default(), h_int, [0.0; 8]);
    let t = side_by_side(
        2 * PERIOD,
        &mut [
            dp.harness(&mut harness),
            dp.direct(&mut direct),
            c_crane_loop(&mut c),
        ],
    );
    println!(
        "  Dormand-Prince rtol 1e-8 (max angle error {dp_error:.1e} rad over 20 s): FMU {:.0} ns, \
         Rust model {:.0} ns; plain C RK4 at h_int = {} ms (error {c_error:.1e} rad) {:.0} ns per step",
        t[0],
        t[1],
        h_int * 1e3,
        t[2]
    );
    ratio_line(
        "crane Dormand-Prince: FMU / plain C at equal error",
        t[0] / t[2],
        1.2,
    );
    layer.push(("OverheadCrane (Dormand-Prince)".into(), t[0] / t[1]));
}

/// The shaper designs against the minimal C feedthrough FMU.
fn shaper(layer: &mut Vec<(String, f64)>) {
    use input_shaper::vr;
    let fmu = BuiltFmu::open("InputShaper").unwrap();
    println!("InputShaper: set 2 inputs; fmi2DoStep(10 ms); get y_x, y_y");
    let mut feed = CHarness::open(&feedthrough(), &Parameters::default()).unwrap();
    let design = |name, item, track: bool| Scenario {
        name,
        parameters: Parameters {
            ints: vec![(vr::SHAPER, item)],
            bools: vec![(vr::TRACK_FREQUENCY, track)],
            ..Parameters::default()
        },
        // The tracking shaper is given u_x and its frequency f_n_in (0.3153 Hz, then 0.33).
        in_vrs: if track {
            &[vr::U_X, vr::F_N_IN]
        } else {
            &[vr::U_X, vr::U_Y]
        },
        inputs: if track {
            [1.0, 0.3153, 0.0, 0.33]
        } else {
            [1.0, -0.5, 0.0, 0.0]
        },
        out_vrs: [vr::Y_X, vr::Y_Y],
    };
    let passthrough = Scenario {
        name: "C feedthrough",
        parameters: Parameters::default(),
        in_vrs: &[0, 1],
        inputs: [1.0, -0.5, 0.0, 0.0],
        out_vrs: [2, 3],
    };
    for scenario in [
        design("ZV", 2, false),
        design("ZVD", 3, false),
        design("EI", 6, false),
        design("ZVD tracking f_n_in", 3, true),
    ] {
        let mut harness = open(&fmu, &scenario);
        let mut direct = Direct::<input_shaper::InputShaper>::new(&scenario.parameters);
        let t = side_by_side(
            20 * PERIOD,
            &mut [
                scenario.harness(&mut harness),
                scenario.direct(&mut direct),
                passthrough.harness(&mut feed),
            ],
        );
        println!(
            "  {:<20} FMU {:.1} ns, Rust model {:.1} ns, C feedthrough FMU {:.1} ns per step",
            scenario.name, t[0], t[1], t[2]
        );
        ratio_line(
            &format!("shaper {}: FMU / C feedthrough FMU", scenario.name),
            t[0] / t[2],
            1.5,
        );
        layer.push((format!("InputShaper ({})", scenario.name), t[0] / t[1]));
    }
}

/// The profile: no inputs, the two position references read.
fn profile(layer: &mut Vec<(String, f64)>) {
    use motion_profile::vr;
    let fmu = BuiltFmu::open("MotionProfile").unwrap();
    let scenario = Scenario {
        name: "MotionProfile",
        parameters: Parameters::default(),
        in_vrs: &[],
        inputs: [0.0; 4],
        out_vrs: [vr::X_REF, vr::Y_REF],
    };
    let mut harness = open(&fmu, &scenario);
    let mut direct = Direct::<motion_profile::MotionProfile>::new(&scenario.parameters);
    let t = side_by_side(
        20 * PERIOD,
        &mut [scenario.harness(&mut harness), scenario.direct(&mut direct)],
    );
    println!("MotionProfile: fmi2DoStep(10 ms); get x_ref, y_ref: FMU {:.1} ns, Rust model {:.1} ns per step", t[0], t[1]);
    layer.push(("MotionProfile".into(), t[0] / t[1]));
}

/// fmi2SetReal and fmi2GetReal of one value, per call, for each FMU and the C one.
fn calls() {
    println!("fmi2SetReal / fmi2GetReal of one value, ns per call:");
    let n = 2_000_000;
    let rows = [
        (
            "InputShaper",
            Some(input_shaper::vr::U_X),
            input_shaper::vr::Y_X,
        ),
        (
            "OverheadCrane",
            Some(overhead_crane::vr::X_REF),
            overhead_crane::vr::THETA_X,
        ),
        ("MotionProfile", None, motion_profile::vr::X_REF),
    ];
    for (name, input, output) in rows {
        let fmu = BuiltFmu::open(name).unwrap();
        let harness = CHarness::open(&fmu.binary(), &Parameters::default()).unwrap();
        let (set, get) = set_and_get(harness, input, output, n);
        let set_text = set.map_or("(no input)".into(), |t| format!("{t:.1}"));
        println!("  {name:<14} set {set_text:>10}  get {get:>5.1}");
        ratio_line(
            &format!("{name}: slower of set/get, ns (not a ratio)"),
            set.unwrap_or(0.0).max(get),
            10.0,
        );
    }
    let (set, get) = set_and_get(
        CHarness::open(&feedthrough(), &Parameters::default()).unwrap(),
        Some(0),
        2,
        n,
    );
    println!(
        "  {:<14} set {:>10.1}  get {get:>5.1}",
        "C feedthrough",
        set.unwrap_or(f64::NAN)
    );
}

/// ns per call of setting `input` (if any) and of getting `output`, measured alternately.
fn set_and_get(
    harness: CHarness,
    input: Option<ValueReference>,
    output: ValueReference,
    n: u64,
) -> (Option<f64>, f64) {
    let vr = input.unwrap_or_default();
    let harness = std::cell::RefCell::new(harness);
    let mut loops: Vec<Loop<'_>> = vec![Box::new(|n| harness.borrow_mut().calls(n, false, output))];
    if input.is_some() {
        loops.push(Box::new(|n| harness.borrow_mut().calls(n, true, vr)));
    }
    let t = side_by_side(n, &mut loops);
    (t.get(1).copied(), t[0])
}

fn live_bytes() -> isize {
    LIVE_BYTES.load(Ordering::Relaxed)
}

/// The heap of one instance after initialization and its growth over `hours` of
/// simulated time at a 1 ms step, for each model (Rust models directly, counted by the
/// global allocator).
fn memory() {
    let hours: f64 = std::env::var("FLOOR_HOURS")
        .ok()
        .and_then(|h| h.parse().ok())
        .unwrap_or(24.0);
    let steps = (hours * 3600.0 / 1e-3).round() as u64;
    println!(
        "heap of one instance (Values + model) after initialization, and after {hours} h at 1 ms:"
    );
    fn run<M: Model>(
        name: &str,
        parameters: &Parameters,
        inputs: &[ValueReference],
        out: ValueReference,
        steps: u64,
    ) {
        let before = live_bytes();
        let mut values = Values::start(M::INTERFACE);
        for &(vr, v) in &parameters.ints {
            values.set_integer(vr, v);
        }
        for &(vr, v) in &parameters.reals {
            values.set_real(vr, v);
        }
        let mut model = M::initialize(&values, 0.0).expect("valid parameters");
        let initialized = live_bytes() - before;
        PEAK_BYTES.store(live_bytes(), Ordering::Relaxed);
        let start = Instant::now();
        for k in 0..steps {
            // An input that changes every step (a new history piece each time).
            let u = (k as f64 * 1e-3 * 0.7).sin();
            for &vr in inputs {
                values.set_real(vr, u);
            }
            model
                .do_step(&values, k as f64 * 1e-3, 1e-3)
                .expect("the step succeeds");
        }
        model.calculate(&mut values);
        black_box(values.real(out));
        let after = live_bytes() - before;
        let peak = PEAK_BYTES.load(Ordering::Relaxed) - before;
        println!(
            "  {name:<34} {initialized:>8} B after init, {after:>8} B after, peak {peak:>8} B ({:.0} s)",
            start.elapsed().as_secs_f64()
        );
        drop(model);
    }
    let shaper = |item| Parameters {
        ints: vec![(input_shaper::vr::SHAPER, item)],
        ..Parameters::default()
    };
    let inputs = [input_shaper::vr::U_X, input_shaper::vr::U_Y];
    run::<input_shaper::InputShaper>(
        "InputShaper ZVD (f_n 0.3153 Hz)",
        &shaper(3),
        &inputs,
        input_shaper::vr::Y_X,
        steps,
    );
    run::<input_shaper::InputShaper>(
        "InputShaper ThreeHumpEI",
        &shaper(10),
        &inputs,
        input_shaper::vr::Y_X,
        steps,
    );
    let crane = Parameters {
        ints: vec![(overhead_crane::vr::SOLVER, 1)],
        reals: vec![(overhead_crane::vr::H_INT, 1e-3)],
        ..Parameters::default()
    };
    run::<overhead_crane::OverheadCrane>(
        "OverheadCrane (RK4 1 ms)",
        &crane,
        &[overhead_crane::vr::X_REF],
        overhead_crane::vr::THETA_X,
        steps,
    );
    run::<motion_profile::MotionProfile>(
        "MotionProfile",
        &Parameters::default(),
        &[],
        motion_profile::vr::X_REF,
        steps,
    );
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` runs it as a quick smoke test.
    let smoke = std::env::args().any(|a| a == "--test");
    if smoke {
        println!("floor: run with `cargo bench -p floor` (skipped under cargo test)");
        return;
    }
    let mut layer = Vec::new();
    crane(&mut layer);
    shaper(&mut layer);
    profile(&mut layer);
    println!("FMI layer: the loop through the C ABI / the same loop on the Rust model:");
    for (name, ratio) in &layer {
        ratio_line(name, *ratio, 1.1);
    }
    calls();
    memory();
}
