//! The InputShaper FMU: a causal input-shaping filter for the x and y axes.

use crate::fmi::{
    DefaultExperiment, EnumerationItem, EnumerationType, Interface, Model, ModelError,
    SnapshotError, StateReader, StateWriter, TokenCache, Unit, ValueReference, Values, Variable,
};
use crate::instant;
use crate::shaping::band::{largest_residual, Band, BandError};
use crate::shaping::history::Piece;
use crate::shaping::phase_clock::{PhaseClock, Segment};
use crate::shaping::{
    insensitivity, modes, residual_vibration, DelayLine, Form, ImpulseSequence, InputHistory, Mode,
    ShaperDesign, ShaperKind, TrackingError, TrackingShaper,
};
use crate::validation::positive;
use std::f64::consts::PI;

/// Value references of the InputShaper FMU (their positions in [`VARIABLES`]).
pub mod vr {
    use crate::fmi::ValueReference;
    /// `shaper`: the design (Enumeration ShaperDesign).
    pub const SHAPER: ValueReference = 0;
    /// `f_n`: design frequency in Hz.
    pub const F_N: ValueReference = 1;
    /// `zeta`: design damping ratio.
    pub const ZETA: ValueReference = 2;
    /// `V_tol`: tolerated residual vibration of the EI designs.
    pub const V_TOL: ValueReference = 3;
    /// `u_x`: command on the x axis.
    pub const U_X: ValueReference = 4;
    /// `u_y`: command on the y axis.
    pub const U_Y: ValueReference = 5;
    /// `y_x`: shaped command on the x axis.
    pub const Y_X: ValueReference = 6;
    /// `y_y`: shaped command on the y axis.
    pub const Y_Y: ValueReference = 7;
    /// `n_impulses`: number of impulses of the designed shaper.
    pub const N_IMPULSES: ValueReference = 8;
    /// `duration`: time of the last impulse in s.
    pub const DURATION: ValueReference = 9;
    /// `V_design`: residual vibration at the design frequency.
    pub const V_DESIGN: ValueReference = 10;
    /// `I_5`: insensitivity, the width of the band of omega/omega_n with V <= 5 %.
    pub const I_5: ValueReference = 11;
    /// `track_frequency`: whether the delays follow `f_n_in` instead of `f_n`.
    pub const TRACK_FREQUENCY: ValueReference = 12;
    /// `jacobian_form`: weight the tracked impulses by `1 - tau_k'`.
    pub const JACOBIAN_FORM: ValueReference = 13;
    /// `f_n_min`: lowest frequency the tracking shaper accepts, Hz.
    pub const F_N_MIN: ValueReference = 14;
    /// `f_n_in`: the frequency to track, Hz.
    pub const F_N_IN: ValueReference = 15;
    /// `duration_max`: the longest delay the shaper may need, s.
    pub const DURATION_MAX: ValueReference = 16;
    /// `shaper_item`: `shaper` as an Integer, for importers that cannot set Enumerations.
    pub const SHAPER_ITEM: ValueReference = 17;
    /// `shortfall_x`: travel lost to the changing delays so far, x axis.
    pub const SHORTFALL_X: ValueReference = 18;
    /// `shortfall_y`: travel lost to the changing delays so far, y axis.
    pub const SHORTFALL_Y: ValueReference = 19;
    /// `f_low`: lowest frequency of the SI band, Hz.
    pub const F_LOW: ValueReference = 20;
    /// `f_high`: highest frequency of the SI band, Hz.
    pub const F_HIGH: ValueReference = 21;
    /// `shaper2`: the design for a second mode (Enumeration ShaperDesign).
    pub const SHAPER2: ValueReference = 22;
    /// `f_n2`: design frequency of the second mode, Hz.
    pub const F_N2: ValueReference = 23;
    /// `zeta2`: damping ratio of the second mode.
    pub const ZETA2: ValueReference = 24;
    /// `f_low2`: lowest frequency of the second mode's SI band, Hz.
    pub const F_LOW2: ValueReference = 25;
    /// `f_high2`: highest frequency of the second mode's SI band, Hz.
    pub const F_HIGH2: ValueReference = 26;
    /// `shaper2_item`: `shaper2` as an Integer.
    pub const SHAPER2_ITEM: ValueReference = 27;
    /// `V_band`: largest residual vibration over the band(s).
    pub const V_BAND: ValueReference = 28;
}

/// Design frequency of the paper's crane: sqrt(9.81 / 2.5) / (2 pi) Hz.
pub const F_N_START: f64 = 0.3153;
const ZETA_START: f64 = 0.0;
const V_TOL_START: f64 = 0.05;
/// The lowest tracked frequency by default: a pendulum of about 100 m.
const F_N_MIN_START: f64 = 0.05;
/// The longest delay by default: above the longest default design (ThreeHumpEI tracked
/// down to `f_n_min` = 0.05 Hz, 40 s), and at a 1 ms step at most 60 000 input pieces
/// (1.9 MB) per axis.
const DURATION_MAX_START: f64 = 60.0;
/// The SI band by default: the paper's crane with rope lengths of about 1.6 to 4 m.
const F_LOW_START: f64 = 0.25;
const F_HIGH_START: f64 = 0.40;
/// The second mode by default (used only once `shaper2` is set): about 1 Hz.
const F_N2_START: f64 = 1.0;
const F_LOW2_START: f64 = 0.9;
const F_HIGH2_START: f64 = 1.1;
/// The level at which `I_5` measures the insensitivity.
const INSENSITIVITY_LEVEL: f64 = 0.05;

/// The `shaper` items, one per `ShaperDesign::ALL` entry with its name and description.
static SHAPER_ITEMS: [EnumerationItem; ShaperDesign::ALL.len()] = {
    let mut items = [EnumerationItem {
        name: "",
        description: "",
    }; ShaperDesign::ALL.len()];
    let mut k = 0;
    while k < items.len() {
        let kind = ShaperDesign::ALL[k];
        items[k] = EnumerationItem {
            name: kind.name(),
            description: kind.description(),
        };
        k += 1;
    }
    items
};

/// The `shaper` and `shaper2` choices; item k (from 1) is `ShaperDesign::ALL[k - 1]`.
pub static SHAPER_DESIGN: EnumerationType = EnumerationType {
    name: "ShaperDesign",
    items: &SHAPER_ITEMS,
};

static VARIABLES: [Variable; 29] = [
    Variable::enumeration_parameter("shaper", vr::SHAPER, &SHAPER_DESIGN, 2, "Shaper design"),
    Variable::real_parameter("f_n", vr::F_N, F_N_START, "Design frequency of the mode to cancel (> 0)")
        .unit(Unit::HERTZ),
    Variable::real_parameter("zeta", vr::ZETA, ZETA_START, "Design damping ratio of the mode, in [0, 1) (curve-fitted EI designs: [0, 0.3] or [0, 0.2])")
        .min(0.0)
        .max(1.0),
    Variable::real_parameter(
        "V_tol",
        vr::V_TOL,
        V_TOL_START,
        "Tolerated residual vibration of the EI shapers (EI, SinghoseEI, TwoHumpEI, ThreeHumpEI) (fraction)",
    ),
    Variable::real_input("u_x", vr::U_X, 0.0, "Command to shape, x axis"),
    Variable::real_input("u_y", vr::U_Y, 0.0, "Command to shape, y axis"),
    Variable::real_output("y_x", vr::Y_X, "Shaped command, x axis: sum A_i u_x(t - t_i)").depends_on(&["u_x"]),
    Variable::real_output("y_y", vr::Y_Y, "Shaped command, y axis: sum A_i u_y(t - t_i)").depends_on(&["u_y"]),
    Variable::integer_calculated("n_impulses", vr::N_IMPULSES, "Number of impulses of the designed shaper"),
    Variable::real_calculated("duration", vr::DURATION, "Shaper duration: time of the last impulse")
        .unit(Unit::SECOND),
    Variable::real_calculated(
        "V_design",
        vr::V_DESIGN,
        "Residual vibration of the designed shaper at the design frequency and damping (fraction)",
    ),
    Variable::real_calculated(
        "I_5",
        vr::I_5,
        "Insensitivity: width of the band of omega/omega_n where the residual vibration is at most 5 %",
    ),
    Variable::boolean_parameter(
        "track_frequency",
        vr::TRACK_FREQUENCY,
        false,
        "Follow the input f_n_in instead of f_n: each delay tau_k solves integral over [t - tau_k, t] of f_n_in = f_n t_k",
    ),
    Variable::boolean_parameter(
        "jacobian_form",
        vr::JACOBIAN_FORM,
        false,
        "With track_frequency: y = sum A_k (1 - tau_k') u(t - tau_k), which keeps the integral of u (use on accelerations); false: y = sum A_k u(t - tau_k), which keeps a settled value (positions, velocities)",
    ),
    Variable::real_parameter(
        "f_n_min",
        vr::F_N_MIN,
        F_N_MIN_START,
        "Lowest f_n_in accepted with track_frequency (> 0): the input history kept covers the delays at this frequency",
    )
    .unit(Unit::HERTZ),
    Variable::real_input(
        "f_n_in",
        vr::F_N_IN,
        F_N_START,
        "Frequency to track (with track_frequency), >= f_n_min; over each step the shaper's frequency moves linearly to it. 0 stands for no value yet (some masters start connected inputs at 0): the shaper keeps its current frequency",
    )
    .unit(Unit::HERTZ),
    Variable::real_parameter(
        "duration_max",
        vr::DURATION_MAX,
        DURATION_MAX_START,
        "Longest delay the shaper may need (> 0): a design that lasts longer (with track_frequency: whose delays at f_n_min would) is refused, and the SI design searches up to it; it bounds the input history kept to duration_max / step pieces per axis",
    )
    .unit(Unit::SECOND),
    Variable::enumeration_alias(
        "shaper_item",
        vr::SHAPER_ITEM,
        &SHAPER_DESIGN,
        "shaper as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps shaper; an item number 1 (none) .. 11 (SI) overrides it",
    ),
    Variable::real_output(
        "shortfall_x",
        vr::SHORTFALL_X,
        "With track_frequency and jacobian_form on an acceleration: the displacement the x axis has lost so far because the delays changed while it moved (m, signed like the move: the carts end this much short). Connect to MotionProfile's extension_x to end on target. 0 otherwise",
    ),
    Variable::real_output(
        "shortfall_y",
        vr::SHORTFALL_Y,
        "As shortfall_x, for the y axis",
    ),
    Variable::real_parameter("f_low", vr::F_LOW, F_LOW_START, "Lowest frequency of the band the SI shaper covers (> 0), with damping zeta")
        .unit(Unit::HERTZ),
    Variable::real_parameter("f_high", vr::F_HIGH, F_HIGH_START, "Highest frequency of the band the SI shaper covers (>= f_low; = f_low for one frequency)")
        .unit(Unit::HERTZ),
    Variable::enumeration_parameter("shaper2", vr::SHAPER2, &SHAPER_DESIGN, 1, "Shaper design for a second mode (none: one mode); the output is the first design convolved with it, and two SI modes are designed together over both bands"),
    Variable::real_parameter("f_n2", vr::F_N2, F_N2_START, "Design frequency of the second mode (> 0)")
        .unit(Unit::HERTZ),
    Variable::real_parameter("zeta2", vr::ZETA2, ZETA_START, "Damping ratio of the second mode, in [0, 1)")
        .min(0.0)
        .max(1.0),
    Variable::real_parameter("f_low2", vr::F_LOW2, F_LOW2_START, "Lowest frequency of the second mode's SI band (> 0)")
        .unit(Unit::HERTZ),
    Variable::real_parameter("f_high2", vr::F_HIGH2, F_HIGH2_START, "Highest frequency of the second mode's SI band (>= f_low2)")
        .unit(Unit::HERTZ),
    Variable::enumeration_alias(
        "shaper2_item",
        vr::SHAPER2_ITEM,
        &SHAPER_DESIGN,
        "shaper2 as an Integer, for importers that cannot set Enumeration variables: 0 (default) keeps shaper2; an item number 1 (none) .. 11 (SI) overrides it",
    ),
    Variable::real_calculated(
        "V_band",
        vr::V_BAND,
        "Largest residual vibration of the designed shaper over [f_low, f_high] (damping zeta) and, with shaper2 other than none, over [f_low2, f_high2] (zeta2) too (fraction; at most V_tol for SI)",
    ),
];

static INTERFACE: Interface = Interface {
    model_identifier: "InputShaper",
    description: "Causal input-shaping filter (ZV family, EI, MZV, one-, two- and three-hump EI, specified insensitivity over a band; one or two modes) for the x and y axes of an overhead crane, with fixed delays or delays that track a changing frequency",
    variables: &VARIABLES,
    enumerations: &[&SHAPER_DESIGN],
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 20.0,
        step_size: 0.01,
    },
    can_interpolate_inputs: true,
    max_output_derivative_order: 1,
    model_exchange: None,
    tokens: TokenCache::new(),
};

/// The figures that tell the user what was designed.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DesignSummary {
    n_impulses: i32,
    duration: f64,
    v_design: f64,
    i_5: f64,
    v_band: f64,
}

/// The filters of both axes: fixed delays, or delays that track `f_n_in`.
#[derive(Debug, Clone, PartialEq)]
enum Filter {
    /// One delay line per axis, both with the same shaper.
    Fixed { x: DelayLine, y: DelayLine },
    /// One input history per axis and the tracking shaper they share.
    Tracking {
        shaper: TrackingShaper,
        x: InputHistory,
        y: InputHistory,
        /// The travel lost to the changing delays so far, per axis
        /// ([`TrackingShaper::shortfall_rates`] integrated over the steps).
        shortfall: [f64; 2],
    },
}

impl Filter {
    fn new(
        shaper: ImpulseSequence,
        values: &Values,
        start_time: f64,
    ) -> Result<Self, TrackingError> {
        let (u_x, u_y) = (values.real(vr::U_X), values.real(vr::U_Y));
        // Checked whatever track_frequency, like the design parameters.
        positive("f_n_min", values.real(vr::F_N_MIN))?;
        if !values.boolean(vr::TRACK_FREQUENCY) {
            return Ok(Filter::Fixed {
                x: DelayLine::new(shaper.clone(), u_x),
                y: DelayLine::new(shaper, u_y),
            });
        }
        let form = if values.boolean(vr::JACOBIAN_FORM) {
            Form::Jacobian
        } else {
            Form::Plain
        };
        let shaper = TrackingShaper::new(
            &shaper,
            values.real(vr::F_N),
            form,
            values.real(vr::F_N_MIN),
            start_time,
            values.real(vr::F_N_IN),
        )?;
        Ok(Filter::Tracking {
            shaper,
            x: InputHistory::new(u_x),
            y: InputHistory::new(u_y),
            shortfall: [0.0; 2],
        })
    }

    /// The shaped commands at time `t`, with the inputs' current values.
    fn outputs(&self, t: f64, current: [f64; 2]) -> [f64; 2] {
        match self {
            Filter::Fixed { x, y } => [x.output(t, current[0]), y.output(t, current[1])],
            Filter::Tracking { shaper, x, y, .. } => shaper.outputs([x, y], current),
        }
    }

    /// Record the inputs from `t` on and move on by `h`; a refused `f_n_in` changes nothing.
    fn step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), TrackingError> {
        let input = |vr| (values.real(vr), values.slope(vr));
        let ((u_x, s_x), (u_y, s_y)) = (input(vr::U_X), input(vr::U_Y));
        match self {
            Filter::Fixed { x, y } => {
                x.record(t, u_x, s_x);
                y.record(t, u_y, s_y);
            }
            Filter::Tracking {
                shaper,
                x,
                y,
                shortfall,
            } => {
                // 0 is no frequency yet (masters such as fmpy's SSP master start every
                // connected input at 0 before the first exchange): keep the current one.
                let frequency = match values.real(vr::F_N_IN) {
                    0.0 => shaper.clock().frequency(),
                    f => f,
                };
                shaper.advance(h, frequency)?;
                let horizon = shaper.horizon();
                x.record(t, u_x, s_x, horizon);
                y.record(t, u_y, s_y, horizon);
                // The rate at the end of the step, times the step (its own error is
                // O(h) of the shortfall: 0.1 % at 2 ms over a 3 s hoist).
                for (lost, rate) in shortfall.iter_mut().zip(shaper.shortfall_rates([x, y])) {
                    *lost += rate * h;
                }
            }
        }
        Ok(())
    }

    /// The travel lost to the changing delays so far, per axis (zero for fixed delays).
    fn shortfall(&self) -> [f64; 2] {
        match self {
            Filter::Fixed { .. } => [0.0; 2],
            Filter::Tracking { shortfall, .. } => *shortfall,
        }
    }

    fn histories(&self) -> [&InputHistory; 2] {
        match self {
            Filter::Fixed { x, y } => [x.history(), y.history()],
            Filter::Tracking { x, y, .. } => [x, y],
        }
    }

    fn histories_mut(&mut self) -> [&mut InputHistory; 2] {
        match self {
            Filter::Fixed { x, y } => [x.history_mut(), y.history_mut()],
            Filter::Tracking { x, y, .. } => [x, y],
        }
    }
}

impl From<TrackingError> for ModelError {
    fn from(e: TrackingError) -> Self {
        ModelError::error(e.to_string())
    }
}

/// The InputShaper model: the filters of both axes and what was designed.
#[derive(Debug, Clone, PartialEq)]
pub struct InputShaper {
    filter: Filter,
    time: f64,
    summary: DesignSummary,
}

impl InputShaper {
    /// The designs and filters from `values`, each parameter checked on its own.
    fn build(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let modes = requested_modes(values, true)?;
        if values.boolean(vr::TRACK_FREQUENCY) && !tracks_one_frequency(&modes) {
            return Err(ModelError::error(format!(
                "track_frequency follows the frequency of one closed-form design and no second \
                 mode, not {}: set shaper to a closed form and shaper2 to none, or leave \
                 track_frequency off and design SI over the band the frequency moves in",
                describe(&modes)
            )));
        }
        let v_tol = values.real(vr::V_TOL);
        let duration_max = positive("duration_max", values.real(vr::DURATION_MAX))?;
        let shaper = modes::design(&modes, v_tol, duration_max).map_err(design_error)?;
        let (f_n, zeta) = (values.real(vr::F_N), values.real(vr::ZETA));
        let omega_n = 2.0 * PI * f_n;
        let second_mode = modes[1].design != ShaperDesign::Kind(ShaperKind::None);
        let bands = if second_mode {
            vec![modes[0].band, modes[1].band]
        } else {
            vec![modes[0].band]
        };
        let summary = DesignSummary {
            n_impulses: i32::try_from(shaper.len()).unwrap_or(i32::MAX),
            duration: shaper.duration(),
            v_design: residual_vibration(&shaper, omega_n, zeta),
            i_5: insensitivity(&shaper, omega_n, zeta, INSENSITIVITY_LEVEL),
            v_band: largest_residual(&shaper, &bands),
        };
        Ok(Self {
            filter: Filter::new(shaper, values, start_time)?,
            time: start_time,
            summary,
        })
    }

    /// Refuse a shaper whose delays can exceed `duration_max`, naming what sets them.
    fn check_duration(&self, values: &Values) -> Result<(), ModelError> {
        let limit = positive("duration_max", values.real(vr::DURATION_MAX))?;
        let refused = |longest: f64, why: String| {
            ModelError::error(format!(
                "{why}: its delays reach {longest} s, longer than duration_max = {limit} s. \
                 The shaper keeps the input history of its longest delay; raise duration_max \
                 if such a shaper is meant"
            ))
        };
        match &self.filter {
            Filter::Fixed { .. } if self.summary.duration > limit => Err(refused(
                self.summary.duration,
                format!(
                    "the design ({})",
                    requested_modes(values, true)
                        .map(|modes| describe(&modes))
                        .unwrap_or_default()
                ),
            )),
            Filter::Tracking { shaper, .. } if shaper.horizon() > limit => Err(refused(
                shaper.horizon(),
                format!(
                    "the tracking shaper down to f_n_min = {} Hz",
                    values.real(vr::F_N_MIN)
                ),
            )),
            _ => Ok(()),
        }
    }
}

impl Model for InputShaper {
    const INTERFACE: &'static Interface = &INTERFACE;

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let model = Self::build(values, start_time)?;
        model.check_duration(values)?;
        Ok(model)
    }

    /// Each value on its own: `duration_max` against the design and the SI program wait
    /// for fmi2ExitInitializationMode, so the parameters can be set in any order (and an
    /// SI design runs once).
    fn check_parameter(values: &Values) -> Result<(), ModelError> {
        positive("duration_max", values.real(vr::DURATION_MAX))?;
        positive("f_n_min", values.real(vr::F_N_MIN))?;
        let modes = requested_modes(values, false)?;
        modes::check(&modes, values.real(vr::V_TOL)).map_err(design_error)
    }

    fn calculate(&self, values: &mut Values) {
        let current = [values.real(vr::U_X), values.real(vr::U_Y)];
        let [y_x, y_y] = self.filter.outputs(self.time, current);
        values.set_real(vr::Y_X, y_x);
        values.set_real(vr::Y_Y, y_y);
        let [lost_x, lost_y] = self.filter.shortfall();
        values.set_real(vr::SHORTFALL_X, lost_x);
        values.set_real(vr::SHORTFALL_Y, lost_y);
        values.set_integer(vr::N_IMPULSES, self.summary.n_impulses);
        values.set_real(vr::DURATION, self.summary.duration);
        values.set_real(vr::V_DESIGN, self.summary.v_design);
        values.set_real(vr::I_5, self.summary.i_5);
        values.set_real(vr::V_BAND, self.summary.v_band);
    }

    /// y' = sum_i A_i u'(t - t_i) with fixed delays, from the inputs' slopes (the current
    /// one set by fmi2SetRealInputDerivatives, the delayed ones recorded with their pieces);
    /// the shortfall is then constant. With tracking delays, the plain form's
    /// `sum_k A_k u'(t - tau_k) (1 - tau_k')` and the shortfall's rate; the Jacobian form's
    /// outputs have none (their weights follow f_n_in over the coming step).
    fn output_derivative(
        &self,
        values: &Values,
        vr: ValueReference,
        _order: i32,
    ) -> Result<f64, String> {
        let slopes = [values.slope(vr::U_X), values.slope(vr::U_Y)];
        match (&self.filter, vr) {
            (Filter::Fixed { x, .. }, vr::Y_X) => Ok(x.output_rate(self.time, slopes[0])),
            (Filter::Fixed { y, .. }, vr::Y_Y) => Ok(y.output_rate(self.time, slopes[1])),
            (Filter::Fixed { .. }, vr::SHORTFALL_X | vr::SHORTFALL_Y) => Ok(0.0),
            (Filter::Tracking { shaper, x, y, .. }, vr::Y_X | vr::Y_Y) => {
                let rates = shaper.output_rates([x, y], slopes).ok_or(
                    "with jacobian_form the weights 1 - tau_k' change at the rate of f_n_in over \
                     the coming step, which the FMU learns only when the step is taken (the \
                     plain form, jacobian_form = false, gives it)",
                )?;
                Ok(rates[usize::from(vr == vr::Y_Y)])
            }
            (Filter::Tracking { shaper, x, y, .. }, vr::SHORTFALL_X | vr::SHORTFALL_Y) => {
                Ok(shaper.shortfall_rates([x, y])[usize::from(vr == vr::SHORTFALL_Y)])
            }
            _ => Err("not a continuous output".into()),
        }
    }

    fn do_step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.filter.step(values, t, h)?;
        self.time = t + h;
        Ok(())
    }

    fn save(&self, out: &mut StateWriter) {
        out.f64(self.time);
        for history in self.filter.histories() {
            out.f64(history.rest());
            let flat: Vec<f64> = history
                .pieces()
                .flat_map(|p| [p.start, p.value, p.slope, p.area])
                .collect();
            out.f64s(&flat);
        }
        if let Filter::Tracking {
            shaper, shortfall, ..
        } = &self.filter
        {
            out.f64s(shortfall);
            let (head, segments) = shaper.clock().parts();
            out.f64s(&head);
            let flat: Vec<f64> = segments
                .flat_map(|s| [s.start, s.frequency, s.rate, s.phase])
                .collect();
            out.f64s(&flat);
        }
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), SnapshotError> {
        self.time = input.f64()?;
        for history in self.filter.histories_mut() {
            let rest = input.f64()?;
            let flat = input.f64s()?;
            if flat.len() % 4 != 0 || !rest.is_finite() || flat.iter().any(|v| !v.is_finite()) {
                return Err(SnapshotError::Invalid("malformed input history".into()));
            }
            let pieces = flat.chunks_exact(4).map(|c| Piece {
                start: c[0],
                value: c[1],
                slope: c[2],
                area: c[3],
            });
            history.restore(rest, pieces);
        }
        if let Filter::Tracking {
            shaper, shortfall, ..
        } = &mut self.filter
        {
            let lost: [f64; 2] = input
                .f64s()?
                .try_into()
                .map_err(|_| SnapshotError::Invalid("malformed shortfall".into()))?;
            if lost.iter().any(|v| !v.is_finite()) {
                return Err(SnapshotError::Invalid("shortfall not finite".into()));
            }
            let clock = read_clock(input)?;
            if !instant::same(clock.now(), self.time) {
                return Err(SnapshotError::Invalid("phase clock out of step".into()));
            }
            shaper.set_clock(clock);
            *shortfall = lost;
        }
        Ok(())
    }
}

/// The two modes the parameters ask for (the second with design none unless `shaper2`
/// is set), each parameter checked for range; with `ordered` false each band edge is
/// checked alone (`f_high >= f_low` waits for the model, so the edges can be set in any
/// order).
fn requested_modes(values: &Values, ordered: bool) -> Result<[Mode; 2], ModelError> {
    let design = |(name, vr), (alias, alias_vr)| {
        SHAPER_DESIGN.choice_or_alias(
            (name, values.integer(vr)),
            (alias, values.integer(alias_vr)),
            &ShaperDesign::ALL,
        )
    };
    let band = |(low_name, low_vr), (high_name, high_vr), zeta| {
        let (low, high) = (values.real(low_vr), values.real(high_vr));
        let high = if ordered {
            high
        } else {
            positive(high_name, high)?.max(low)
        };
        Band::new((low_name, low), (high_name, high), zeta)
    };
    let (zeta, zeta2) = (values.real(vr::ZETA), values.real(vr::ZETA2));
    let first = Mode {
        design: design(("shaper", vr::SHAPER), ("shaper_item", vr::SHAPER_ITEM))?,
        f_n: values.real(vr::F_N),
        zeta,
        band: band(("f_low", vr::F_LOW), ("f_high", vr::F_HIGH), ("zeta", zeta))?,
    };
    let second = Mode {
        design: design(("shaper2", vr::SHAPER2), ("shaper2_item", vr::SHAPER2_ITEM))?,
        f_n: positive("f_n2", values.real(vr::F_N2))?,
        zeta: zeta2,
        band: band(
            ("f_low2", vr::F_LOW2),
            ("f_high2", vr::F_HIGH2),
            ("zeta2", zeta2),
        )?,
    };
    Ok([first, second])
}

/// The modes' designs in words, e.g. `shaper = ZV at f_n = 0.3 Hz, shaper2 = SI over
/// [0.9, 1.1] Hz`.
fn describe(modes: &[Mode; 2]) -> String {
    let one =
        |(name, f_name, band_names): (&str, &str, (&str, &str)), mode: &Mode| match mode.design {
            ShaperDesign::Si => format!(
                "{name} = SI over [{}, {}] = [{}, {}] Hz",
                band_names.0, band_names.1, mode.band.f_low, mode.band.f_high
            ),
            design => format!("{name} = {} at {f_name} = {} Hz", design.name(), mode.f_n),
        };
    let first = one(("shaper", "f_n", ("f_low", "f_high")), &modes[0]);
    match modes[1].design {
        ShaperDesign::Kind(ShaperKind::None) => first,
        _ => format!(
            "{first}, {}",
            one(("shaper2", "f_n2", ("f_low2", "f_high2")), &modes[1])
        ),
    }
}

/// Whether the tracking shaper can follow `modes`: one closed-form mode, the second none.
fn tracks_one_frequency(modes: &[Mode; 2]) -> bool {
    matches!(modes[0].design, ShaperDesign::Kind(_))
        && modes[1].design == ShaperDesign::Kind(ShaperKind::None)
}

/// A design refusal as the FMU reports it.
fn design_error(e: BandError) -> ModelError {
    ModelError::error(e.to_string())
}

/// The phase clock saved by [`InputShaper::save`], checked.
fn read_clock(input: &mut StateReader<'_>) -> Result<PhaseClock, SnapshotError> {
    let malformed = || SnapshotError::Invalid("malformed phase clock".into());
    let head: [f64; 4] = input.f64s()?.try_into().map_err(|_| malformed())?;
    let flat = input.f64s()?;
    if flat.len() % 4 != 0 {
        return Err(malformed());
    }
    let segments = flat.chunks_exact(4).map(|c| Segment {
        start: c[0],
        frequency: c[1],
        rate: c[2],
        phase: c[3],
    });
    PhaseClock::from_parts(head, segments).ok_or_else(malformed)
}
