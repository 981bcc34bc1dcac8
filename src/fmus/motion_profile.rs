//! The MotionProfile FMU: the reference command of a two-axis move, a trapezoidal velocity
//! profile per axis ([`crate::profile`]), evaluated in closed form at each communication
//! point.

use crate::fmi::{
    DefaultExperiment, DiscreteUpdate, Interface, Model, ModelError, ModelExchange, SnapshotError,
    StateReader, StateWriter, TokenCache, Unit, ValueReference, Values, Variable,
};
use crate::instant;
use crate::profile::{Hoist, HoistParams, Profile, ProfileParams, Sample};

/// Value references of the MotionProfile FMU (their positions in [`VARIABLES`]).
pub mod vr {
    use crate::fmi::ValueReference;
    /// `X`: target displacement of the x axis.
    pub const X: ValueReference = 0;
    /// `Y`: target displacement of the y axis.
    pub const Y: ValueReference = 1;
    /// `v_max`: cruise velocity.
    pub const V_MAX: ValueReference = 2;
    /// `a_max`: acceleration on the ramps.
    pub const A_MAX: ValueReference = 3;
    /// `t_start`: when both axes start.
    pub const T_START: ValueReference = 4;
    /// `x_ref`: position reference, x axis.
    pub const X_REF: ValueReference = 5;
    /// `y_ref`: position reference, y axis.
    pub const Y_REF: ValueReference = 6;
    /// `v_x_ref`: velocity reference, x axis.
    pub const V_X_REF: ValueReference = 7;
    /// `v_y_ref`: velocity reference, y axis.
    pub const V_Y_REF: ValueReference = 8;
    /// `a_x_ref`: acceleration reference, x axis.
    pub const A_X_REF: ValueReference = 9;
    /// `a_y_ref`: acceleration reference, y axis.
    pub const A_Y_REF: ValueReference = 10;
    /// `done`: both axes have finished.
    pub const DONE: ValueReference = 11;
    /// `duration`: time from `t_start` until both axes have finished.
    pub const DURATION: ValueReference = 12;
    /// `hoist_start`: centre of the blend that starts the hoist.
    pub const HOIST_START: ValueReference = 13;
    /// `hoist_change`: rope length change of the hoist (0: none).
    pub const HOIST_CHANGE: ValueReference = 14;
    /// `hoist_speed`: rope speed of the hoist.
    pub const HOIST_SPEED: ValueReference = 15;
    /// `hoist_blend`: duration of each blend of the rope speed.
    pub const HOIST_BLEND: ValueReference = 16;
    /// `l_dot_ref`: rope speed reference.
    pub const L_DOT_REF: ValueReference = 17;
    /// `l_ddot_ref`: rope acceleration reference.
    pub const L_DDOT_REF: ValueReference = 18;
    /// `extend_cruise`: whether `extension_x`, `extension_y` lengthen the cruise.
    pub const EXTEND_CRUISE: ValueReference = 19;
    /// `extension_x`: extra travel of the x axis (input).
    pub const EXTENSION_X: ValueReference = 20;
    /// `extension_y`: extra travel of the y axis (input).
    pub const EXTENSION_Y: ValueReference = 21;
}

static VARIABLES: [Variable; 22] = [
    Variable::real_parameter("X", vr::X, 8.0, "Target displacement of the x axis (girder) from its start position; negative moves backwards, 0 not at all")
        .unit(Unit::METRE),
    Variable::real_parameter("Y", vr::Y, 4.0, "Target displacement of the y axis (trolley) from its start position; negative moves backwards, 0 not at all")
        .unit(Unit::METRE),
    Variable::real_parameter("v_max", vr::V_MAX, 0.525, "Cruise velocity of both axes (> 0); a move too short to reach it is triangular")
        .unit(Unit::METRE_PER_SECOND)
        .min(0.0),
    Variable::real_parameter("a_max", vr::A_MAX, 0.105, "Acceleration and deceleration of both axes (> 0)")
        .unit(Unit::METRE_PER_SECOND_SQUARED)
        .min(0.0),
    Variable::real_parameter("t_start", vr::T_START, 0.0, "Time at which both axes start moving")
        .unit(Unit::SECOND),
    Variable::real_output("x_ref", vr::X_REF, "Position reference, x axis: 0 before t_start, X from the end of its move")
        .unit(Unit::METRE),
    Variable::real_output("y_ref", vr::Y_REF, "Position reference, y axis: 0 before t_start, Y from the end of its move")
        .unit(Unit::METRE),
    Variable::real_output("v_x_ref", vr::V_X_REF, "Velocity reference, x axis: the derivative of x_ref")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_output("v_y_ref", vr::V_Y_REF, "Velocity reference, y axis: the derivative of y_ref")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_output("a_x_ref", vr::A_X_REF, "Acceleration reference, x axis: +-a_max or 0; at a corner the value of the segment that starts there")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::real_output("a_y_ref", vr::A_Y_REF, "Acceleration reference, y axis: +-a_max or 0; at a corner the value of the segment that starts there")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::boolean_output("done", vr::DONE, "True once both axes are at rest at their targets"),
    Variable::real_calculated("duration", vr::DURATION, "Duration of the move: time from t_start until both axes have finished")
        .unit(Unit::SECOND),
    Variable::real_parameter("hoist_start", vr::HOIST_START, 5.0, "Hoist: centre of the blend in which the rope speed rises (finite)")
        .unit(Unit::SECOND),
    Variable::real_parameter("hoist_change", vr::HOIST_CHANGE, 0.0, "Hoist: rope length change, negative to hoist up (finite); 0, the default, is no hoist")
        .unit(Unit::METRE),
    Variable::real_parameter("hoist_speed", vr::HOIST_SPEED, 0.2, "Hoist: rope speed between the blends (> 0); the hoist lasts |hoist_change| / hoist_speed between the blends' centres")
        .unit(Unit::METRE_PER_SECOND)
        .min(0.0),
    Variable::real_parameter("hoist_blend", vr::HOIST_BLEND, 0.2, "Hoist: duration of each half-cosine blend of the rope speed, centred on its corner, in [0, |hoist_change| / hoist_speed]; the rope travels exactly hoist_change")
        .unit(Unit::SECOND)
        .min(0.0),
    Variable::real_output("l_dot_ref", vr::L_DOT_REF, "Rope speed reference (positive paying out), for the crane's l_dot")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_output("l_ddot_ref", vr::L_DDOT_REF, "Rope acceleration reference: the derivative of l_dot_ref")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::boolean_parameter("extend_cruise", vr::EXTEND_CRUISE, false, "Let the inputs extension_x and extension_y lengthen each axis's cruise while it has not begun braking (false: they are ignored and the move is the closed-form trapezoid)"),
    Variable::real_input("extension_x", vr::EXTENSION_X, 0.0, "With extend_cruise: extra displacement of the x axis, signed like X (in the direction of the move it lengthens the cruise, against it shortens it), taken at the peak velocity before braking and fixed once braking begins; e.g. InputShaper's shortfall_x")
        .unit(Unit::METRE),
    Variable::real_input("extension_y", vr::EXTENSION_Y, 0.0, "As extension_x, for the y axis")
        .unit(Unit::METRE),
];

static INTERFACE: Interface = Interface {
    model_identifier: "MotionProfile",
    description: "Reference command of a two-axis crane move: a trapezoidal (or, for a short move, triangular) velocity profile per axis, both axes starting together, exact at any communication step",
    variables: &VARIABLES,
    enumerations: &[],
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 30.0,
        step_size: 0.01,
    },
    can_interpolate_inputs: false,
    max_output_derivative_order: 2,
    // No continuous states: the references are closed-form functions of time, whose
    // corners are time events.
    model_exchange: Some(ModelExchange {
        states: &[],
        event_indicators: &[],
    }),
    tokens: TokenCache::new(),
};

/// The MotionProfile model: the travel profile, the hoist and the time of the current
/// communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionProfile {
    profile: Profile,
    hoist: Hoist,
    time: f64,
    /// Model Exchange: the next time event, announced but not yet handled. At that instant
    /// the outputs keep the segment before it until the event is handled (FMI: discrete
    /// changes happen in event mode). Always `None` in co-simulation.
    pending: Option<f64>,
}

/// The profile parameters given by `values` (checked by [`Profile::new`]).
fn params(values: &Values) -> ProfileParams {
    ProfileParams {
        x: values.real(vr::X),
        y: values.real(vr::Y),
        v_max: values.real(vr::V_MAX),
        a_max: values.real(vr::A_MAX),
        t_start: values.real(vr::T_START),
    }
}

/// The hoist parameters given by `values` (checked by [`Hoist::new`]).
fn hoist_params(values: &Values) -> HoistParams {
    HoistParams {
        start: values.real(vr::HOIST_START),
        change: values.real(vr::HOIST_CHANGE),
        speed: values.real(vr::HOIST_SPEED),
        blend: values.real(vr::HOIST_BLEND),
    }
}

impl Model for MotionProfile {
    const INTERFACE: &'static Interface = &INTERFACE;

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        Ok(Self {
            profile: Profile::new(&params(values))?,
            hoist: Hoist::new(&hoist_params(values))?,
            time: start_time,
            pending: None,
        })
    }

    /// Each value on its own: `hoist_blend` against the hoist's duration waits for
    /// fmi2ExitInitializationMode, so the hoist can be set in any order.
    fn check_parameter(values: &Values) -> Result<(), ModelError> {
        Profile::new(&params(values))?;
        hoist_params(values).validate_each()?;
        Ok(())
    }

    fn calculate(&self, values: &mut Values) {
        let [x, y] = self.profile.sample(self.time);
        let rope = self.hoist.sample(self.time);
        // At an event not yet handled, what jumps there (the accelerations, a rope speed
        // without blend, done) is the value just before it; positions and velocities are
        // continuous.
        let (jumps, [x_before, y_before], rope_before) = match self.pending {
            Some(event) if instant::same(self.time, event) => {
                let before = self.time - instant::tolerance(self.time);
                (true, self.profile.sample(before), self.hoist.sample(before))
            }
            _ => (false, [x, y], rope),
        };
        let outputs = [
            (vr::L_DOT_REF, rope_before.velocity),
            (vr::L_DDOT_REF, rope_before.acceleration),
            (vr::X_REF, x.position),
            (vr::Y_REF, y.position),
            (vr::V_X_REF, x.velocity),
            (vr::V_Y_REF, y.velocity),
            (vr::A_X_REF, x_before.acceleration),
            (vr::A_Y_REF, y_before.acceleration),
            (vr::DURATION, self.profile.duration()),
        ];
        for (vr, value) in outputs {
            values.set_real(vr, value);
        }
        let done_at = if jumps {
            self.time - instant::tolerance(self.time)
        } else {
            self.time
        };
        values.set_boolean(vr::DONE, self.profile.is_done(done_at));
    }

    /// The references' derivatives in closed form: a position's are its velocity and
    /// acceleration, a velocity's its acceleration and 0, an acceleration's 0 (it is
    /// constant between corners); the rope speed's follow its cosine blends.
    fn output_derivative(
        &self,
        _values: &Values,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, String> {
        let [x, y] = self.profile.sample(self.time);
        let rope = self.hoist.sample(self.time);
        let [jerk, snap] = self.hoist.higher_derivatives(self.time);
        let axis = |s: &Sample, level: usize| {
            let chain = [s.position, s.velocity, s.acceleration, 0.0, 0.0];
            chain[level + order as usize]
        };
        Ok(match vr {
            vr::X_REF => axis(&x, 0),
            vr::Y_REF => axis(&y, 0),
            vr::V_X_REF => axis(&x, 1),
            vr::V_Y_REF => axis(&y, 1),
            vr::A_X_REF => axis(&x, 2),
            vr::A_Y_REF => axis(&y, 2),
            vr::L_DOT_REF => [rope.acceleration, jerk][order as usize - 1],
            vr::L_DDOT_REF => [jerk, snap][order as usize - 1],
            _ => return Err("not a continuous output".into()),
        })
    }

    fn do_step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        if values.boolean(vr::EXTEND_CRUISE) {
            let extension = [values.real(vr::EXTENSION_X), values.real(vr::EXTENSION_Y)];
            self.profile.extend(t, t + h, extension);
        }
        self.time = t + h;
        Ok(())
    }

    /// The cruise extension reads its inputs at communication points, which Model
    /// Exchange does not have.
    fn check_model_exchange(&self, values: &Values) -> Result<(), ModelError> {
        if values.boolean(vr::EXTEND_CRUISE) {
            return Err(ModelError::error(
                "extend_cruise = true is not allowed in Model Exchange: the extension is taken at communication points (co-simulation only); the allowed value is false",
            ));
        }
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// The event now is handled (the outputs take their values after it), and the next
    /// corner of the travel or the hoist after now is the next time event.
    fn update_discrete_states(&mut self, _values: &Values) -> DiscreteUpdate {
        let now = self.time;
        let next_event_time = self
            .profile
            .corners()
            .chain(self.hoist.corners())
            .filter(|&c| c > now && !instant::same(c, now))
            .min_by(f64::total_cmp);
        self.pending = next_event_time;
        DiscreteUpdate {
            next_event_time,
            terminate: None,
        }
    }

    fn save(&self, out: &mut StateWriter) {
        out.f64(self.time);
        out.f64s(&self.profile.extension_state());
        out.f64(self.pending.unwrap_or(f64::NAN));
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), SnapshotError> {
        let time = input.f64()?;
        if !time.is_finite() {
            return Err(SnapshotError::Invalid(format!("time {time} is not finite")));
        }
        let malformed = || SnapshotError::Invalid("malformed cruise extension".into());
        let state: [f64; 4] = input.f64s()?.try_into().map_err(|_| malformed())?;
        let pending = Some(input.f64()?).filter(|t| !t.is_nan());
        if pending.is_some_and(|t| !t.is_finite() || t < time) {
            return Err(SnapshotError::Invalid(format!(
                "the next time event {pending:?} is not a finite time from {time} on"
            )));
        }
        self.profile
            .restore_extension(state)
            .ok_or_else(malformed)?;
        self.time = time;
        self.pending = pending;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::{Severity, ValueReference};

    fn start() -> Values {
        Values::start(&INTERFACE)
    }

    #[test]
    fn interface_is_consistent_and_value_references_match_names() {
        INTERFACE.validate().unwrap();
        let named = [
            ("X", vr::X),
            ("t_start", vr::T_START),
            ("x_ref", vr::X_REF),
            ("a_y_ref", vr::A_Y_REF),
            ("done", vr::DONE),
            ("duration", vr::DURATION),
        ];
        for (name, vr) in named {
            assert_eq!(INTERFACE.by_name(name).unwrap().vr, vr, "{name}");
        }
    }

    #[test]
    fn start_values_are_the_papers_move() {
        // X = 8 m, Y = 4 m, v_max = 0.525 m/s, a_max = 0.105 m/s^2, from t = 0.
        assert_eq!(params(&start()), ProfileParams::default());
    }

    #[test]
    fn bad_parameters_are_refused_with_name_value_and_range() {
        let cases: [(ValueReference, f64, &str); 4] = [
            (
                vr::V_MAX,
                0.0,
                "v_max = 0 is not allowed: the allowed range is (0, inf)",
            ),
            (
                vr::A_MAX,
                f64::INFINITY,
                "a_max = inf is not allowed: the allowed range is (0, inf)",
            ),
            (
                vr::X,
                f64::NAN,
                "X = NaN is not allowed: the allowed range is any finite number",
            ),
            (
                vr::T_START,
                f64::NEG_INFINITY,
                "t_start = -inf is not allowed: the allowed range is any finite number",
            ),
        ];
        for (vr, value, message) in cases {
            let mut values = start();
            values.set_real(vr, value);
            let err = MotionProfile::initialize(&values, 0.0).unwrap_err();
            assert_eq!(err.severity, Severity::Error);
            assert_eq!(err.message, message);
        }
    }

    #[test]
    fn outputs_are_the_profile_at_the_communication_point() {
        // After steps 0 -> 0.3 -> 7.3 the outputs are the profile sampled at 7.3 s
        // (cruising, since 5 s < 7.3 s < 15.238 s), whatever the steps were.
        let mut values = start();
        let mut model = MotionProfile::initialize(&values, 0.0).unwrap();
        model.do_step(&values, 0.0, 0.3).unwrap();
        model.do_step(&values, 0.3, 7.0).unwrap();
        model.calculate(&mut values);
        let [x, y] = model.profile.sample(0.3 + 7.0);
        assert_eq!(values.real(vr::X_REF), x.position);
        assert_eq!(values.real(vr::V_Y_REF), y.velocity);
        assert_eq!(
            (values.real(vr::V_X_REF), values.real(vr::A_X_REF)),
            (0.525, 0.0)
        );
        assert!(!values.boolean(vr::DONE));
        assert_eq!(values.real(vr::DURATION), model.profile.duration());
    }

    #[test]
    fn saved_state_loads_into_a_fresh_model() {
        let values = start();
        let mut a = MotionProfile::initialize(&values, 0.0).unwrap();
        a.do_step(&values, 0.0, 12.5).unwrap();
        let mut out = StateWriter::new();
        a.save(&mut out);
        let bytes = out.into_bytes();
        let mut b = MotionProfile::initialize(&values, 0.0).unwrap();
        b.load(&mut StateReader::new(&bytes)).unwrap();
        assert_eq!(a, b);
        // A time that is not finite is refused.
        let mut out = StateWriter::new();
        out.f64(f64::NAN);
        let bytes = out.into_bytes();
        assert!(b.load(&mut StateReader::new(&bytes)).is_err());
    }

    #[test]
    fn the_hoist_gives_the_rope_speed_and_its_blend_is_checked_at_initialization() {
        // hoist_change = -0.6 m at 0.2 m/s from 5 s: l_dot_ref = -0.2 m/s at 6 s, and the
        // derivative 0 there; 0 before 4.9 s. A blend longer than the hoist is accepted
        // as it is set (hoist_change may still change) and refused at initialization.
        let mut values = start();
        values.set_real(vr::HOIST_CHANGE, -0.6);
        let mut model = MotionProfile::initialize(&values, 0.0).unwrap();
        model.do_step(&values, 0.0, 6.0).unwrap();
        model.calculate(&mut values);
        assert_eq!(values.real(vr::L_DOT_REF), -0.2);
        assert_eq!(values.real(vr::L_DDOT_REF), 0.0);
        let early = MotionProfile::initialize(&values, 0.0).unwrap();
        early.calculate(&mut values);
        assert_eq!(values.real(vr::L_DOT_REF), 0.0);
        values.set_real(vr::HOIST_CHANGE, 0.01);
        assert!(MotionProfile::check_parameter(&values).is_ok());
        let err = MotionProfile::initialize(&values, 0.0).unwrap_err();
        assert!(
            err.message.starts_with("hoist_blend = 0.2 is not allowed"),
            "{}",
            err.message
        );
    }
}
