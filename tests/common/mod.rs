//! Helpers shared by the Rust integration tests (each includes this module with
//! `mod common;` and uses part of it).
#![allow(dead_code)]

use fmi::fmi2::import::Fmi2Import;
use std::path::PathBuf;

/// The built `target/fmu/<name>.fmu`, imported with the `fmi` crate.
pub fn import(name: &str) -> Fmi2Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with scripts/build-fmus",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate reads the FMU")
}

/// The built `target/fmu/fmi3/<name>.fmu`, imported with the `fmi` crate's FMI 3.0 side.
pub fn import3(name: &str) -> fmi::fmi3::import::Fmi3Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu/fmi3")
        .join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with scripts/build-fmus",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate reads the FMU")
}

/// A co-simulation slave of either FMI version, as the tests drive it.
pub trait Slave {
    /// Set Real (Float64) variables.
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]);
    /// Read Real (Float64) variables.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]);
    /// Set Enumeration variables to items (fmi2SetInteger, fmi3SetInt64).
    fn set_items(&mut self, vrs: &[u32], items: &[i32]);
    /// Read Boolean variables.
    fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]);
    /// One whole communication step from `t` over `h`.
    fn step(&mut self, t: f64, h: f64);
}

/// One FMI version of the `fmi` crate: importing a built FMU and starting an instance.
pub trait Version {
    /// The imported FMU (an unzipped folder and its parsed description).
    type Import: Sync;
    /// An instance.
    type Slave: Slave;
    /// The built FMU called `name`.
    fn import(name: &str) -> Self::Import;
    /// An instance named `name`, with `init` run in initialization mode (from t = 0).
    fn start(import: &Self::Import, name: &str, init: &dyn Fn(&mut dyn Slave)) -> Self::Slave;
}

/// FMI 2.0 (`target/fmu/`).
pub struct Fmi2;
/// FMI 3.0 (`target/fmu/fmi3/`).
pub struct Fmi3;

impl Slave for fmi::fmi2::instance::InstanceCS {
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) {
        use fmi::fmi2::instance::Common;
        self.set_real(vrs, values).ok().unwrap();
    }
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) {
        use fmi::fmi2::instance::Common;
        self.get_real(vrs, values).ok().unwrap();
    }
    fn set_items(&mut self, vrs: &[u32], items: &[i32]) {
        use fmi::fmi2::instance::Common;
        self.set_integer(vrs, items).ok().unwrap();
    }
    fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]) {
        use fmi::fmi2::instance::Common;
        let mut raw = vec![0; vrs.len()];
        self.get_boolean(vrs, &mut raw).ok().unwrap();
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r != 0;
        }
    }
    fn step(&mut self, t: f64, h: f64) {
        use fmi::fmi2::instance::CoSimulation;
        self.do_step(t, h, true).ok().unwrap();
    }
}

impl Version for Fmi2 {
    type Import = Fmi2Import;
    type Slave = fmi::fmi2::instance::InstanceCS;
    fn import(name: &str) -> Fmi2Import {
        import(name)
    }
    fn start(import: &Fmi2Import, name: &str, init: &dyn Fn(&mut dyn Slave)) -> Self::Slave {
        use fmi::fmi2::instance::Common;
        let mut instance = import.instantiate_cs(name, false, false).unwrap();
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        init(&mut instance);
        instance.exit_initialization_mode().ok().unwrap();
        instance
    }
}

impl Slave for fmi::fmi3::instance::InstanceCS {
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) {
        use fmi::fmi3::GetSet;
        self.set_float64(vrs, values).ok().unwrap();
    }
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) {
        use fmi::fmi3::GetSet;
        self.get_float64(vrs, values).ok().unwrap();
    }
    fn set_items(&mut self, vrs: &[u32], items: &[i32]) {
        use fmi::fmi3::GetSet;
        // FMI 3.0 gives Enumerations Int64 values.
        let items: Vec<i64> = items.iter().map(|&i| i64::from(i)).collect();
        self.set_int64(vrs, &items).ok().unwrap();
    }
    fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]) {
        use fmi::fmi3::GetSet;
        self.get_boolean(vrs, values).ok().unwrap();
    }
    fn step(&mut self, t: f64, h: f64) {
        use fmi::fmi3::CoSimulation;
        let (mut event, mut terminate, mut early) = (true, true, true);
        let mut reached = f64::NAN;
        self.do_step(
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut reached,
        )
        .ok()
        .unwrap();
        // No event mode, no request to terminate, no early return: the whole step.
        assert!(
            !event && !terminate && !early && reached == t + h,
            "{t} + {h}: {reached}"
        );
    }
}

impl Version for Fmi3 {
    type Import = fmi::fmi3::import::Fmi3Import;
    type Slave = fmi::fmi3::instance::InstanceCS;
    fn import(name: &str) -> Self::Import {
        import3(name)
    }
    fn start(import: &Self::Import, name: &str, init: &dyn Fn(&mut dyn Slave)) -> Self::Slave {
        use fmi::fmi3::{Common, Fmi3Model};
        let mut instance = import
            .instantiate_cs(name, false, false, false, false, &[])
            .unwrap();
        instance
            .enter_initialization_mode(None, 0.0, None)
            .ok()
            .unwrap();
        init(&mut instance);
        instance.exit_initialization_mode().ok().unwrap();
        instance
    }
}

/// The crane's continuous states (Model Exchange).
pub const STATES: usize = 13;

/// A Model Exchange instance of `import` with `reals` and `integers` set, through the event iteration at t = 0
/// and in continuous-time mode; and the flags of that iteration.
pub fn start_me(
    import: &Fmi2Import,
    reals: &[(u32, f64)],
    integers: &[(u32, i32)],
) -> (fmi::fmi2::instance::InstanceME, fmi::EventFlags) {
    use fmi::fmi2::instance::{Common, ModelExchange};
    let mut instance = import.instantiate_me("rust-me", false, false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    for &(vr, value) in reals {
        instance.set_real(&[vr], &[value]).unwrap();
    }
    for &(vr, value) in integers {
        instance.set_integer(&[vr], &[value]).unwrap();
    }
    instance.exit_initialization_mode().unwrap();
    let mut flags = fmi::EventFlags::default();
    instance.new_discrete_states(&mut flags).unwrap();
    instance.enter_continuous_time_mode().unwrap();
    (instance, flags)
}

/// `d/dt x` at `(t, x)` from the FMU.
fn derivative(
    instance: &mut fmi::fmi2::instance::InstanceME,
    t: f64,
    x: &[f64; STATES],
) -> [f64; STATES] {
    use fmi::fmi2::instance::ModelExchange;
    instance.set_time(t).unwrap();
    instance.set_continuous_states(x).unwrap();
    let mut dx = [0.0; STATES];
    instance.get_derivatives(&mut dx).unwrap();
    dx
}

/// A master's classical RK4 on a Model Exchange crane, from its state at `t0` to `t_end`
/// in `n` steps: the state then (also set in the instance).
pub fn rk4(
    instance: &mut fmi::fmi2::instance::InstanceME,
    t0: f64,
    t_end: f64,
    n: usize,
) -> [f64; STATES] {
    use fmi::fmi2::instance::ModelExchange;
    let mut x = [0.0; STATES];
    instance.get_continuous_states(&mut x).unwrap();
    let h = (t_end - t0) / n as f64;
    let along =
        |x: &[f64; STATES], k: &[f64; STATES], c: f64| std::array::from_fn(|i| x[i] + c * k[i]);
    for step in 0..n {
        let t = t0 + step as f64 * h;
        let k1 = derivative(instance, t, &x);
        let k2 = derivative(instance, t + h / 2.0, &along(&x, &k1, h / 2.0));
        let k3 = derivative(instance, t + h / 2.0, &along(&x, &k2, h / 2.0));
        let k4 = derivative(instance, t + h, &along(&x, &k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    instance.set_time(t_end).unwrap();
    instance.set_continuous_states(&x).unwrap();
    x
}
