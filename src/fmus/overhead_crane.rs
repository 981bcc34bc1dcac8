//! The OverheadCrane FMU: the nonlinear two-axis overhead crane of [`crate::crane`] with its
//! drive control, integrated inside each communication step.

use crate::crane::rigging::Rigging;
use crate::crane::CONTINUOUS_STATES;
use crate::crane::{Crane, CraneError, CraneParams, DriveInputs, DriveMode, InputValues, Solver};
use crate::fmi::{
    ContinuousState, DefaultExperiment, DiscreteUpdate, EnumerationItem, EnumerationType,
    Interface, Model, ModelError, ModelExchange, SnapshotError, StateReader, StateWriter,
    TokenCache, Unit, ValueReference, Values, Variable,
};
use crate::validation::{between, non_negative, RangeError};
use std::f64::consts::FRAC_PI_2;

/// Value references of the OverheadCrane FMU (their positions in [`VARIABLES`]).
pub mod vr {
    use crate::fmi::ValueReference;
    /// `mode`: how the carts are driven (Enumeration DriveMode).
    pub const MODE: ValueReference = 0;
    /// `M_x`: mass moving along x (girder), payload excluded.
    pub const M_X: ValueReference = 1;
    /// `M_y`: mass moving along y (trolley), payload excluded.
    pub const M_Y: ValueReference = 2;
    /// `m`: payload mass.
    pub const M: ValueReference = 3;
    /// `l`: rope length.
    pub const L: ValueReference = 4;
    /// `g`: gravitational acceleration.
    pub const G: ValueReference = 5;
    /// `K_p_x`: position gain of the x drive.
    pub const K_P_X: ValueReference = 6;
    /// `K_d_x`: velocity gain of the x drive.
    pub const K_D_X: ValueReference = 7;
    /// `K_p_y`: position gain of the y drive.
    pub const K_P_Y: ValueReference = 8;
    /// `K_d_y`: velocity gain of the y drive.
    pub const K_D_Y: ValueReference = 9;
    /// `f_max`: drive force limit per axis, 0 for none.
    pub const F_MAX: ValueReference = 10;
    /// `x_0`: initial girder position.
    pub const X_0: ValueReference = 11;
    /// `y_0`: initial trolley position.
    pub const Y_0: ValueReference = 12;
    /// `theta_x_0`: initial rope angle in the x-z plane.
    pub const THETA_X_0: ValueReference = 13;
    /// `theta_y_0`: initial rope angle out of the x-z plane.
    pub const THETA_Y_0: ValueReference = 14;
    /// `solver`: the integrator (Enumeration Solver).
    pub const SOLVER: ValueReference = 15;
    /// `h_int`: internal step of RK4.
    pub const H_INT: ValueReference = 16;
    /// `rtol`: relative tolerance of the adaptive solvers.
    pub const RTOL: ValueReference = 17;
    /// `atol`: absolute tolerance of the adaptive solvers.
    pub const ATOL: ValueReference = 18;
    /// `x_ref`: girder position reference (position mode).
    pub const X_REF: ValueReference = 19;
    /// `y_ref`: trolley position reference (position mode).
    pub const Y_REF: ValueReference = 20;
    /// `f_x`: girder drive force (force mode).
    pub const F_X_IN: ValueReference = 21;
    /// `f_y`: trolley drive force (force mode).
    pub const F_Y_IN: ValueReference = 22;
    /// `a_x`: girder acceleration (kinematic mode).
    pub const A_X: ValueReference = 23;
    /// `a_y`: trolley acceleration (kinematic mode).
    pub const A_Y: ValueReference = 24;
    /// `x`: girder position.
    pub const X: ValueReference = 25;
    /// `y`: trolley position.
    pub const Y: ValueReference = 26;
    /// `v_x`: girder velocity.
    pub const V_X: ValueReference = 27;
    /// `v_y`: trolley velocity.
    pub const V_Y: ValueReference = 28;
    /// `theta_x`: rope angle in the x-z plane.
    pub const THETA_X: ValueReference = 29;
    /// `theta_y`: rope angle out of the x-z plane.
    pub const THETA_Y: ValueReference = 30;
    /// `omega_x`: rate of `theta_x`.
    pub const OMEGA_X: ValueReference = 31;
    /// `omega_y`: rate of `theta_y`.
    pub const OMEGA_Y: ValueReference = 32;
    /// `x_p`: payload position, x.
    pub const X_P: ValueReference = 33;
    /// `y_p`: payload position, y.
    pub const Y_P: ValueReference = 34;
    /// `z_p`: payload position, z.
    pub const Z_P: ValueReference = 35;
    /// `F_x`: drive force applied to the girder.
    pub const F_X: ValueReference = 36;
    /// `F_y`: drive force applied to the trolley.
    pub const F_Y: ValueReference = 37;
    /// `E`: total mechanical energy.
    pub const E: ValueReference = 38;
    /// `l_dot`: rope speed, positive while the rope pays out.
    pub const L_DOT: ValueReference = 39;
    /// `l_min`: shortest rope hoisting may reach.
    pub const L_MIN: ValueReference = 40;
    /// `l_max`: longest rope hoisting may reach.
    pub const L_MAX: ValueReference = 41;
    /// `l_rope`: current rope length.
    pub const L_ROPE: ValueReference = 42;
    /// `f_pendulum`: small-swing natural frequency at the current rope length.
    pub const F_PENDULUM: ValueReference = 43;
    /// `T_rope`: rope tension.
    pub const T_ROPE: ValueReference = 44;
    /// `mode_item`: `mode` as an Integer, for importers that cannot set Enumerations.
    pub const MODE_ITEM: ValueReference = 45;
    /// `solver_item`: `solver` as an Integer, for importers that cannot set Enumerations.
    pub const SOLVER_ITEM: ValueReference = 46;
    /// `m_hook`: the hook block's mass.
    pub const M_HOOK: ValueReference = 47;
    /// `l_rigging`: the rigging's length, hook to payload (0: no rigging).
    pub const L_RIGGING: ValueReference = 48;
    /// `phi_x`: rigging angle in the x-z plane.
    pub const PHI_X: ValueReference = 49;
    /// `phi_y`: rigging angle out of the x-z plane.
    pub const PHI_Y: ValueReference = 50;
    /// `f_mode1`: the lower small-swing mode frequency.
    pub const F_MODE1: ValueReference = 51;
    /// `f_mode2`: the higher small-swing mode frequency (0 without rigging).
    pub const F_MODE2: ValueReference = 52;
    /// `l_ddot`: rope acceleration, the derivative of `l_dot`.
    pub const L_DDOT: ValueReference = 53;
    /// `omega_phi_x`: rate of `phi_x`.
    pub const OMEGA_PHI_X: ValueReference = 54;
    /// `omega_phi_y`: rate of `phi_y`.
    pub const OMEGA_PHI_Y: ValueReference = 55;
    /// `der(v_x)`: girder acceleration.
    pub const DER_V_X: ValueReference = 56;
    /// `der(v_y)`: trolley acceleration.
    pub const DER_V_Y: ValueReference = 57;
    /// `der(omega_x)`: angular acceleration of `theta_x`.
    pub const DER_OMEGA_X: ValueReference = 58;
    /// `der(omega_y)`: angular acceleration of `theta_y`.
    pub const DER_OMEGA_Y: ValueReference = 59;
    /// `der(l_rope)`: the rope speed.
    pub const DER_L_ROPE: ValueReference = 60;
    /// `der(omega_phi_x)`: angular acceleration of `phi_x`.
    pub const DER_OMEGA_PHI_X: ValueReference = 61;
    /// `der(omega_phi_y)`: angular acceleration of `phi_y`.
    pub const DER_OMEGA_PHI_Y: ValueReference = 62;
    /// `margin_l_min`: `l_rope - l_min`, an event indicator.
    pub const MARGIN_L_MIN: ValueReference = 63;
    /// `margin_l_max`: `l_max - l_rope`, an event indicator.
    pub const MARGIN_L_MAX: ValueReference = 64;
}

const fn item(name: &'static str, description: &'static str) -> EnumerationItem {
    EnumerationItem { name, description }
}

/// The `mode` choices; item k (from 1) is `DRIVE_MODES[k - 1]`.
pub static DRIVE_MODE: EnumerationType = EnumerationType {
    name: "DriveMode",
    items: &[
        item("position", "PD position loop per axis, f = K_p (r - x) - K_d v, following x_ref and y_ref; saturated at f_max"),
        item("force", "The inputs f_x and f_y are the drive forces; saturated at f_max"),
        item("kinematic", "Ideal drive: the carts follow the accelerations a_x and a_y exactly; only the pendulum is integrated"),
    ],
};
/// The crane's drive modes in the order of the `DriveMode` items.
const DRIVE_MODES: [DriveMode; 3] = [DriveMode::Position, DriveMode::Force, DriveMode::Kinematic];

/// The `solver` choices: item 1 is RK4 (`h_int`), item 2 Dormand-Prince 5(4) and item 3
/// Dormand-Prince 8(5,3) (both `rtol`, `atol`).
pub static SOLVER: EnumerationType = EnumerationType {
    name: "Solver",
    items: &[
        item("RK4", "Classic Runge-Kutta 4 with fixed internal step h_int, the last sub-step landing on the communication point"),
        item("DormandPrince", "Adaptive Dormand-Prince 5(4) with error control by rtol and atol"),
        item("Dop853", "Adaptive Dormand-Prince 8(5,3) with error control by rtol and atol: about half the evaluations of DormandPrince at tight tolerances; while the inputs stay the same, DormandPrince steps past the communication points"),
    ],
};

/// What `f_max` allows: the FMI value 0 stands for the crane's "no limit".
const F_MAX_ALLOWED: &str = "[0, inf), where 0 means no limit";

static VARIABLES: [Variable; 65] = [
    Variable::enumeration_parameter("mode", vr::MODE, &DRIVE_MODE, 1, "Drive mode: position (PD loop on x_ref, y_ref), force (f_x, f_y) or kinematic (a_x, a_y)"),
    Variable::real_parameter("M_x", vr::M_X, 10_000.0, "Mass moving along x (girder), payload excluded (> 0)")
        .unit(Unit::KILOGRAM)
        .min(0.0),
    Variable::real_parameter("M_y", vr::M_Y, 2_000.0, "Mass moving along y (trolley), payload excluded (> 0)")
        .unit(Unit::KILOGRAM)
        .min(0.0),
    Variable::real_parameter("m", vr::M, 7_000.0, "Payload mass, a point mass (> 0)")
        .unit(Unit::KILOGRAM)
        .min(0.0),
    Variable::real_parameter("l", vr::L, 2.5, "Initial rope length, rigid and massless, in [l_min, l_max]; hoisting (l_dot) changes it")
        .unit(Unit::METRE)
        .min(0.0),
    Variable::real_parameter("g", vr::G, 9.81, "Gravitational acceleration (> 0)")
        .unit(Unit::METRE_PER_SECOND_SQUARED)
        .min(0.0),
    Variable::real_parameter("K_p_x", vr::K_P_X, 1_667_700.0, "Position gain of the x drive (>= 0); default (M_x + m) w_c^2 with w_c = 5 sqrt(g/l)")
        .unit(Unit::NEWTON_PER_METRE)
        .min(0.0),
    Variable::real_parameter("K_d_x", vr::K_D_X, 235_728.157, "Velocity gain of the x drive (>= 0); default 2 0.7 (M_x + m) w_c")
        .unit(Unit::NEWTON_SECOND_PER_METRE)
        .min(0.0),
    Variable::real_parameter("K_p_y", vr::K_P_Y, 882_900.0, "Position gain of the y drive (>= 0); default (M_y + m) w_c^2 with w_c = 5 sqrt(g/l)")
        .unit(Unit::NEWTON_PER_METRE)
        .min(0.0),
    Variable::real_parameter("K_d_y", vr::K_D_Y, 124_797.259_6, "Velocity gain of the y drive (>= 0); default 2 0.7 (M_y + m) w_c")
        .unit(Unit::NEWTON_SECOND_PER_METRE)
        .min(0.0),
    Variable::real_parameter("f_max", vr::F_MAX, 0.0, "Limit on the magnitude of each axis' drive force in position and force mode; 0 means no limit")
        .unit(Unit::NEWTON)
        .min(0.0),
    Variable::real_parameter("x_0", vr::X_0, 0.0, "Initial girder position (at rest)")
        .unit(Unit::METRE),
    Variable::real_parameter("y_0", vr::Y_0, 0.0, "Initial trolley position (at rest)")
        .unit(Unit::METRE),
    Variable::real_parameter("theta_x_0", vr::THETA_X_0, 0.0, "Initial rope angle in the x-z plane, in (-90, 90) deg (zero rate)")
        .unit(Unit::RADIAN)
        .display_unit("deg")
        .min(-FRAC_PI_2)
        .max(FRAC_PI_2),
    Variable::real_parameter("theta_y_0", vr::THETA_Y_0, 0.0, "Initial rope angle out of the x-z plane, in (-90, 90) deg (zero rate)")
        .unit(Unit::RADIAN)
        .display_unit("deg")
        .min(-FRAC_PI_2)
        .max(FRAC_PI_2),
    Variable::enumeration_parameter("solver", vr::SOLVER, &SOLVER, 3, "Integrator: RK4 (fixed step h_int), DormandPrince or Dop853 (adaptive, rtol and atol)"),
    Variable::real_parameter("h_int", vr::H_INT, 1e-3, "Internal step of RK4 (> 0)")
        .unit(Unit::SECOND)
        .min(0.0),
    Variable::real_parameter("rtol", vr::RTOL, 1e-8, "Relative tolerance of DormandPrince and Dop853 (> 0)")
        .min(0.0),
    Variable::real_parameter("atol", vr::ATOL, 1e-10, "Absolute tolerance of DormandPrince and Dop853, in the SI unit of each state (> 0)")
        .min(0.0),
    Variable::real_input("x_ref", vr::X_REF, 0.0, "Girder position reference (position mode)")
        .unit(Unit::METRE),
    Variable::real_input("y_ref", vr::Y_REF, 0.0, "Trolley position reference (position mode)")
        .unit(Unit::METRE),
    Variable::real_input("f_x", vr::F_X_IN, 0.0, "Girder drive force (force mode)")
        .unit(Unit::NEWTON),
    Variable::real_input("f_y", vr::F_Y_IN, 0.0, "Trolley drive force (force mode)")
        .unit(Unit::NEWTON),
    Variable::real_input("a_x", vr::A_X, 0.0, "Girder acceleration (kinematic mode)")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::real_input("a_y", vr::A_Y, 0.0, "Trolley acceleration (kinematic mode)")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::real_output("x", vr::X, "Girder position")
        .unit(Unit::METRE),
    Variable::real_output("y", vr::Y, "Trolley position")
        .unit(Unit::METRE),
    Variable::real_output("v_x", vr::V_X, "Girder velocity")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_output("v_y", vr::V_Y, "Trolley velocity")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_output("theta_x", vr::THETA_X, "Rope angle in the x-z plane")
        .unit(Unit::RADIAN)
        .display_unit("deg"),
    Variable::real_output("theta_y", vr::THETA_Y, "Rope angle out of the x-z plane")
        .unit(Unit::RADIAN)
        .display_unit("deg"),
    Variable::real_output("omega_x", vr::OMEGA_X, "Rate of the rope angle theta_x")
        .unit(Unit::RADIAN_PER_SECOND)
        .display_unit("deg/s"),
    Variable::real_output("omega_y", vr::OMEGA_Y, "Rate of the rope angle theta_y")
        .unit(Unit::RADIAN_PER_SECOND)
        .display_unit("deg/s"),
    Variable::real_output("x_p", vr::X_P, "Payload position, x: x + l_rope sin(theta_x) cos(theta_y) (+ l_rigging sin(phi_x) cos(phi_y) with rigging)")
        .unit(Unit::METRE),
    Variable::real_output("y_p", vr::Y_P, "Payload position, y: y + l_rope sin(theta_y) (+ l_rigging sin(phi_y) with rigging)")
        .unit(Unit::METRE),
    Variable::real_output("z_p", vr::Z_P, "Payload position, z: -l_rope cos(theta_x) cos(theta_y) (- l_rigging cos(phi_x) cos(phi_y) with rigging), below the suspension point")
        .unit(Unit::METRE),
    // Direct feedthrough: the PD law on x_ref (position mode), the saturated f_x (force
    // mode), and in kinematic mode the force realising a_x, which couples to a_y through
    // the payload at nonzero angles and to l_dot through the hoisting terms.
    Variable::real_output("F_x", vr::F_X, "Drive force on the girder: after saturation (position, force mode) or the force that realises a_x (kinematic mode)")
        .unit(Unit::NEWTON)
        .depends_on(&["x_ref", "f_x", "a_x", "a_y", "l_dot", "l_ddot"]),
    Variable::real_output("F_y", vr::F_Y, "Drive force on the trolley: after saturation (position, force mode) or the force that realises a_y (kinematic mode)")
        .unit(Unit::NEWTON)
        .depends_on(&["y_ref", "f_y", "a_x", "a_y", "l_dot", "l_ddot"]),
    // The payload's velocity includes l_dot along the rope.
    Variable::real_output("E", vr::E, "Total mechanical energy T + V, zero potential at the suspension height; the winch adds -T_rope l_dot to dE/dt")
        .unit(Unit::JOULE)
        .depends_on(&["l_dot"]),
    Variable::real_input("l_dot", vr::L_DOT, 0.0, "Rope speed, positive while the rope pays out (lengthens); the rope length is l plus its integral, within [l_min, l_max]")
        .unit(Unit::METRE_PER_SECOND),
    Variable::real_parameter("l_min", vr::L_MIN, 0.5, "Shortest rope hoisting may reach (> 0, <= l); a step that would go below it is refused")
        .unit(Unit::METRE)
        .min(0.0),
    Variable::real_parameter("l_max", vr::L_MAX, 20.0, "Longest rope hoisting may reach (>= l); a step that would go beyond it is refused")
        .unit(Unit::METRE)
        .min(0.0),
    Variable::real_output("l_rope", vr::L_ROPE, "Current rope length")
        .unit(Unit::METRE),
    Variable::real_output("f_pendulum", vr::F_PENDULUM, "Small-swing natural frequency sqrt(g/l_rope)/(2 pi) at the current rope length, for a shaper's frequency input")
        .unit(Unit::HERTZ),
    // The tension follows the cart accelerations (the drive inputs) and the hoisting terms.
    Variable::real_output("T_rope", vr::T_ROPE, "Rope tension: m g for a payload hanging at rest ((m_hook + m) g with rigging), m (g - l'') when paying out at acceleration l''")
        .unit(Unit::NEWTON)
        .depends_on(&["x_ref", "y_ref", "f_x", "f_y", "a_x", "a_y", "l_dot", "l_ddot"]),
    Variable::enumeration_alias("mode_item", vr::MODE_ITEM, &DRIVE_MODE, "mode as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps mode; 1 position, 2 force, 3 kinematic override it"),
    Variable::enumeration_alias("solver_item", vr::SOLVER_ITEM, &SOLVER, "solver as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps solver; 1 RK4, 2 DormandPrince, 3 Dop853 override it"),
    Variable::real_parameter("m_hook", vr::M_HOOK, 0.0, "Hook block mass (>= 0; > 0 with rigging): a point mass at the end of the hoist rope. Without rigging it adds to the payload")
        .unit(Unit::KILOGRAM)
        .min(0.0),
    Variable::real_parameter("l_rigging", vr::L_RIGGING, 0.0, "Rigging length from the hook to the payload, in [0, l_max]; 0 (default): the payload hangs on the rope (one mode), > 0: hook and payload form a double pendulum (two modes)")
        .unit(Unit::METRE)
        .min(0.0),
    Variable::real_output("phi_x", vr::PHI_X, "Rigging angle in the x-z plane (theta_x without rigging)")
        .unit(Unit::RADIAN)
        .display_unit("deg"),
    Variable::real_output("phi_y", vr::PHI_Y, "Rigging angle out of the x-z plane (theta_y without rigging)")
        .unit(Unit::RADIAN)
        .display_unit("deg"),
    Variable::real_output("f_mode1", vr::F_MODE1, "Lower small-swing mode frequency at the current rope length, the carts held (f_pendulum without rigging), for a shaper's frequency input")
        .unit(Unit::HERTZ),
    Variable::real_output("f_mode2", vr::F_MODE2, "Higher small-swing mode frequency at the current rope length, the carts held (0 without rigging)")
        .unit(Unit::HERTZ),
    Variable::real_input("l_ddot", vr::L_DDOT, 0.0, "Rope acceleration, the derivative of l_dot (e.g. MotionProfile's l_ddot_ref). Model Exchange needs it, as the FMU cannot see l_dot's derivative there; in co-simulation it extrapolates l_dot over a step where the master gives l_dot no input derivative")
        .unit(Unit::METRE_PER_SECOND_SQUARED),
    Variable::real_output("omega_phi_x", vr::OMEGA_PHI_X, "Rate of the rigging angle phi_x (omega_x without rigging)")
        .unit(Unit::RADIAN_PER_SECOND)
        .display_unit("deg/s"),
    Variable::real_output("omega_phi_y", vr::OMEGA_PHI_Y, "Rate of the rigging angle phi_y (omega_y without rigging)")
        .unit(Unit::RADIAN_PER_SECOND)
        .display_unit("deg/s"),
    // The state derivatives (Model Exchange); the accelerations follow the drive inputs
    // as the forces do.
    Variable::real_output("der(v_x)", vr::DER_V_X, "Girder acceleration, the derivative of v_x")
        .unit(Unit::METRE_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("der(v_y)", vr::DER_V_Y, "Trolley acceleration, the derivative of v_y")
        .unit(Unit::METRE_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("der(omega_x)", vr::DER_OMEGA_X, "Angular acceleration of theta_x, the derivative of omega_x")
        .unit(Unit::RADIAN_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("der(omega_y)", vr::DER_OMEGA_Y, "Angular acceleration of theta_y, the derivative of omega_y")
        .unit(Unit::RADIAN_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("der(l_rope)", vr::DER_L_ROPE, "Rate of the rope length, the derivative of l_rope: l_dot")
        .unit(Unit::METRE_PER_SECOND)
        .depends_on(&["l_dot"]),
    Variable::real_output("der(omega_phi_x)", vr::DER_OMEGA_PHI_X, "Angular acceleration of phi_x, the derivative of omega_phi_x")
        .unit(Unit::RADIAN_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("der(omega_phi_y)", vr::DER_OMEGA_PHI_Y, "Angular acceleration of phi_y, the derivative of omega_phi_y")
        .unit(Unit::RADIAN_PER_SECOND_SQUARED)
        .depends_on(&ACCELERATION_INPUTS),
    Variable::real_output("margin_l_min", vr::MARGIN_L_MIN, "l_rope - l_min: how far the rope may still be hauled in; the event indicator of l_min (Model Exchange)")
        .unit(Unit::METRE),
    Variable::real_output("margin_l_max", vr::MARGIN_L_MAX, "l_max - l_rope: how far the rope may still be paid out; the event indicator of l_max (Model Exchange)")
        .unit(Unit::METRE),
];

/// The inputs every acceleration follows directly: the drive inputs and the hoist's.
const ACCELERATION_INPUTS: [&str; 8] = [
    "x_ref", "y_ref", "f_x", "f_y", "a_x", "a_y", "l_dot", "l_ddot",
];

/// A continuous state and its derivative.
const fn state(state: ValueReference, derivative: ValueReference) -> ContinuousState {
    ContinuousState { state, derivative }
}

/// The continuous states of Model Exchange, in the order of [`Crane::continuous_state`]:
/// the carts and the rope angles with their rates, the rope length, and the rigging's
/// angles and rates (without rigging they copy the rope's).
static STATES: [ContinuousState; CONTINUOUS_STATES] = [
    state(vr::X, vr::V_X),
    state(vr::Y, vr::V_Y),
    state(vr::THETA_X, vr::OMEGA_X),
    state(vr::THETA_Y, vr::OMEGA_Y),
    state(vr::V_X, vr::DER_V_X),
    state(vr::V_Y, vr::DER_V_Y),
    state(vr::OMEGA_X, vr::DER_OMEGA_X),
    state(vr::OMEGA_Y, vr::DER_OMEGA_Y),
    state(vr::L_ROPE, vr::DER_L_ROPE),
    state(vr::PHI_X, vr::OMEGA_PHI_X),
    state(vr::PHI_Y, vr::OMEGA_PHI_Y),
    state(vr::OMEGA_PHI_X, vr::DER_OMEGA_PHI_X),
    state(vr::OMEGA_PHI_Y, vr::DER_OMEGA_PHI_Y),
];

static INTERFACE: Interface = Interface {
    model_identifier: "OverheadCrane",
    description: "Nonlinear two-axis overhead crane (girder x, trolley y, spherical payload pendulum, optionally a hook block and rigging: two swing modes) with position, force or kinematic drive, integrated by RK4 or Dormand-Prince 5(4) or 8(5,3)",
    variables: &VARIABLES,
    enumerations: &[&DRIVE_MODE, &SOLVER],
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 60.0,
        step_size: 0.01,
    },
    can_interpolate_inputs: true,
    max_output_derivative_order: 0,
    model_exchange: Some(ModelExchange {
        states: &STATES,
        event_indicators: &[vr::MARGIN_L_MIN, vr::MARGIN_L_MAX],
    }),
    tokens: TokenCache::new(),
};

/// The OverheadCrane model: a [`Crane`] advanced over each communication step.
#[derive(Debug, Clone, PartialEq)]
pub struct OverheadCrane {
    crane: Crane,
}

/// The crane parameters given by `values`, checked; errors are named by the variable.
fn params(values: &Values) -> Result<CraneParams, RangeError> {
    let p = unchecked_params(values);
    p.validate().map_err(in_fmi_terms)?;
    Ok(p)
}

/// A parameter error as the FMU's variables say it (`f_max = 0` means no limit).
fn in_fmi_terms(e: RangeError) -> RangeError {
    match e.name {
        "f_max" => RangeError {
            allowed: F_MAX_ALLOWED.into(),
            ..e
        },
        _ => e,
    }
}

/// The crane parameters given by `values`, not yet checked.
fn unchecked_params(values: &Values) -> CraneParams {
    let f_max = values.real(vr::F_MAX);
    CraneParams {
        m_x: values.real(vr::M_X),
        m_y: values.real(vr::M_Y),
        m: values.real(vr::M),
        l: values.real(vr::L),
        g: values.real(vr::G),
        k_p_x: values.real(vr::K_P_X),
        k_d_x: values.real(vr::K_D_X),
        k_p_y: values.real(vr::K_P_Y),
        k_d_y: values.real(vr::K_D_Y),
        f_max: (f_max != 0.0).then_some(f_max),
        x_0: values.real(vr::X_0),
        y_0: values.real(vr::Y_0),
        theta_x_0: values.real(vr::THETA_X_0),
        theta_y_0: values.real(vr::THETA_Y_0),
        l_min: values.real(vr::L_MIN),
        l_max: values.real(vr::L_MAX),
    }
}

/// `m_hook` and `l_rigging`, each checked on its own (>= 0).
fn hook(values: &Values) -> Result<(f64, f64), RangeError> {
    Ok((
        non_negative("m_hook", values.real(vr::M_HOOK))?,
        non_negative("l_rigging", values.real(vr::L_RIGGING))?,
    ))
}

/// The integrator settings given by `values` in the order of the `Solver` items, `[RK4,
/// Dormand-Prince 5(4), Dormand-Prince 8(5,3)]`, all checked whichever `solver` selects.
fn solvers(values: &Values) -> Result<[Solver; 3], RangeError> {
    let rk4 = Solver::Rk4 {
        h_int: values.real(vr::H_INT),
    };
    let (rtol, atol) = (values.real(vr::RTOL), values.real(vr::ATOL));
    let dormand_prince = Solver::DormandPrince { rtol, atol };
    rk4.validate()?;
    dormand_prince.validate()?;
    Ok([rk4, dormand_prince, Solver::Dop853 { rtol, atol }])
}

/// The inputs read from `values` by `read` (their values or their slopes).
fn inputs(values: &Values, read: fn(&Values, ValueReference) -> f64) -> InputValues {
    InputValues {
        x_ref: read(values, vr::X_REF),
        y_ref: read(values, vr::Y_REF),
        f_x: read(values, vr::F_X_IN),
        f_y: read(values, vr::F_Y_IN),
        a_x: read(values, vr::A_X),
        a_y: read(values, vr::A_Y),
        l_dot: read(values, vr::L_DOT),
    }
}

/// The inputs in `values` with their slopes. The slope of `l_dot` (the rope's
/// acceleration) is its input derivative where the master gives one, else `l_ddot`.
fn drive_inputs(values: &Values) -> DriveInputs {
    let mut slope = inputs(values, Values::slope);
    if slope.l_dot == 0.0 {
        slope.l_dot = values.real(vr::L_DDOT);
    }
    DriveInputs {
        value: inputs(values, Values::real),
        slope,
    }
}

/// Where the rope counts as at a limit in an event (the solver locates the crossing to
/// within its tolerance).
const LIMIT_REACHED: f64 = 1e-9;

/// The drive mode and the integrator selected by `values`.
fn settings(values: &Values) -> Result<(DriveMode, Solver), ModelError> {
    let mode = DRIVE_MODE.choice_or_alias(
        ("mode", values.integer(vr::MODE)),
        ("mode_item", values.integer(vr::MODE_ITEM)),
        &DRIVE_MODES,
    )?;
    let solvers = solvers(values)?;
    let solver = SOLVER.choice_or_alias(
        ("solver", values.integer(vr::SOLVER)),
        ("solver_item", values.integer(vr::SOLVER_ITEM)),
        &solvers,
    )?;
    Ok((mode, solver))
}

impl Model for OverheadCrane {
    const INTERFACE: &'static Interface = &INTERFACE;

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let (mode, solver) = settings(values)?;
        let mut p = params(values)?;
        let (m_hook, l_rigging) = hook(values)?;
        between("l_rigging", l_rigging, ("0", 0.0), ("l_max", p.l_max))?;
        if l_rigging == 0.0 {
            // The hook and the payload are one point mass on the rope.
            p.m += m_hook;
            return Ok(Self {
                crane: Crane::new(p, mode, solver, start_time)?,
            });
        }
        let rigging = Rigging::new(m_hook, l_rigging)?;
        Ok(Self {
            crane: Crane::new(p, mode, solver, start_time)?.with_rigging(rigging)?,
        })
    }

    /// Each value on its own: `l` against `l_min` and `l_max` waits for
    /// fmi2ExitInitializationMode, so the three can be set in any order.
    fn check_parameter(values: &Values) -> Result<(), ModelError> {
        settings(values)?;
        hook(values)?;
        unchecked_params(values)
            .validate_each()
            .map_err(in_fmi_terms)?;
        Ok(())
    }

    fn calculate(&self, values: &mut Values) {
        let o = self.crane.outputs(&drive_inputs(values));
        let margins = self.crane.rope_limit_margins();
        // No rope, no equations of motion (a Model Exchange solver's trial state past
        // l = 0): the accelerations are NaN, which the layer reports as a discard.
        let accelerations = if o.rope_length > 0.0 {
            o.accelerations
        } else {
            [f64::NAN; 6]
        };
        let outputs = [
            (vr::X, o.x),
            (vr::Y, o.y),
            (vr::V_X, o.v_x),
            (vr::V_Y, o.v_y),
            (vr::THETA_X, o.theta_x),
            (vr::THETA_Y, o.theta_y),
            (vr::OMEGA_X, o.omega_x),
            (vr::OMEGA_Y, o.omega_y),
            (vr::X_P, o.x_p),
            (vr::Y_P, o.y_p),
            (vr::Z_P, o.z_p),
            (vr::F_X, o.force_x),
            (vr::F_Y, o.force_y),
            (vr::E, o.energy),
            (vr::L_ROPE, o.rope_length),
            (vr::F_PENDULUM, o.pendulum_frequency),
            (vr::T_ROPE, o.rope_tension),
            (vr::PHI_X, o.phi_x),
            (vr::PHI_Y, o.phi_y),
            (vr::F_MODE1, o.mode_frequencies[0]),
            (vr::F_MODE2, o.mode_frequencies[1]),
            (vr::OMEGA_PHI_X, o.omega_phi[0]),
            (vr::OMEGA_PHI_Y, o.omega_phi[1]),
            (vr::DER_V_X, accelerations[0]),
            (vr::DER_V_Y, accelerations[1]),
            (vr::DER_OMEGA_X, accelerations[2]),
            (vr::DER_OMEGA_Y, accelerations[3]),
            (vr::DER_L_ROPE, values.real(vr::L_DOT)),
            (vr::DER_OMEGA_PHI_X, accelerations[4]),
            (vr::DER_OMEGA_PHI_Y, accelerations[5]),
            (vr::MARGIN_L_MIN, margins[0]),
            (vr::MARGIN_L_MAX, margins[1]),
        ];
        for (vr, value) in outputs {
            values.set_real(vr, value);
        }
    }

    fn do_step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.crane
            .advance(h, &drive_inputs(values))
            .map_err(|e| match e {
                CraneError::Integration(_) => ModelError::discard(format!(
                "the step from t = {t} over h = {h}: {e}; the crane keeps its state at t = {t}: \
                 restore an FMU state to retry (smaller step, tighter tolerance or other inputs)"
            )),
                // A bad input or a rope limit: the master must change its inputs.
                _ => ModelError::error(format!("the step from t = {t}: {e}")),
            })
    }

    fn set_time(&mut self, t: f64) {
        self.crane.set_time(t);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Ok(x) = x.try_into() {
            self.crane.set_continuous_state(x);
        }
    }

    /// At a rope limit with the rope moving past it (its speed, or where that is 0 its
    /// acceleration, pointing out), or beyond a limit, the simulation ends, as a
    /// co-simulation step past the limit is refused.
    fn update_discrete_states(&mut self, values: &Values) -> DiscreteUpdate {
        let rope = drive_inputs(values);
        let (l_dot, l_ddot) = (rope.value.l_dot, rope.slope.l_dot);
        let leaving = |margin: f64, outward: f64, outward_rate: f64| {
            margin < -LIMIT_REACHED
                || (margin <= LIMIT_REACHED
                    && (outward > 0.0 || (outward == 0.0 && outward_rate > 0.0)))
        };
        let [to_min, to_max] = self.crane.rope_limit_margins();
        let p = self.crane.params();
        let reached = if leaving(to_min, -l_dot, -l_ddot) {
            Some(("l_min", p.l_min))
        } else if leaving(to_max, l_dot, l_ddot) {
            Some(("l_max", p.l_max))
        } else {
            None
        };
        DiscreteUpdate {
            next_event_time: None,
            terminate: reached.map(|(name, limit)| {
                format!(
                    "the rope reached {name} = {limit} m at t = {} (l_rope = {} m) with l_dot = \
                     {l_dot} m/s, l_ddot = {l_ddot} m/s2",
                    self.crane.time(),
                    self.crane.rope_length()
                )
            }),
        }
    }

    fn save(&self, out: &mut StateWriter) {
        out.f64s(&self.crane.state_vector());
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), SnapshotError> {
        let saved = input.f64s()?;
        self.crane
            .restore(&saved)
            .map_err(|e| SnapshotError::Invalid(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::{Kind, Severity, Value};

    fn start() -> Values {
        Values::start(&INTERFACE)
    }

    /// The values of `vrs` after `calculate`.
    fn reals(
        model: &OverheadCrane,
        values: &mut Values,
        vrs: impl Iterator<Item = ValueReference>,
    ) -> Vec<f64> {
        model.calculate(values);
        vrs.map(|vr| values.real(vr)).collect()
    }

    /// The rate of the states the crane's own integrator produces, by Richardson's
    /// difference of a step of `h` and one of `2h` (`(4 (x(h) - x0) - (x(2h) - x0)) / 2h`,
    /// exact to O(h^2)), against the derivative variables Model Exchange reads.
    fn difference_agrees_with_the_derivatives(hook: (f64, f64)) {
        let mut values = start();
        for (vr, v) in [
            (vr::THETA_X_0, 0.1),
            (vr::THETA_Y_0, -0.05),
            (vr::M_HOOK, hook.0),
            (vr::L_RIGGING, hook.1),
            (vr::X_REF, 1.0),
            (vr::Y_REF, 0.5),
            (vr::L_DOT, 0.2),
            (vr::L_DDOT, -0.05),
        ] {
            values.set_real(vr, v);
        }
        let me = INTERFACE.model_exchange.unwrap();
        let states = || me.states.iter().map(|s| s.state);
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        let start = reals(&model, &mut values, states());
        let rate = reals(&model, &mut values, me.states.iter().map(|s| s.derivative));
        // The PD drive's jerk (~2e3 m/s^3) leaves j h^2 / 3 ~ 1e-7 at this step.
        let h = 1e-5;
        let mut reached = |step: f64| {
            let mut m = model.clone();
            m.do_step(&values, 0.0, step).unwrap();
            reals(&m, &mut values, states())
        };
        let (one, two) = (reached(h), reached(2.0 * h));
        for k in 0..start.len() {
            let difference = (4.0 * (one[k] - start[k]) - (two[k] - start[k])) / (2.0 * h);
            assert!(
                (difference - rate[k]).abs() <= 1e-6 * (1.0 + rate[k].abs()),
                "state {k}: difference {difference}, derivative {}",
                rate[k]
            );
        }
    }

    #[test]
    fn the_derivatives_are_the_right_hand_side_the_crane_integrates() {
        difference_agrees_with_the_derivatives((0.0, 0.0));
        difference_agrees_with_the_derivatives((700.0, 1.5));
    }

    #[test]
    fn interface_is_consistent_and_value_references_match_names() {
        INTERFACE.validate().unwrap();
        let named = [
            ("mode", vr::MODE),
            ("theta_y_0", vr::THETA_Y_0),
            ("atol", vr::ATOL),
            ("x_ref", vr::X_REF),
            ("f_x", vr::F_X_IN),
            ("a_y", vr::A_Y),
            ("x", vr::X),
            ("F_x", vr::F_X),
            ("E", vr::E),
            ("l_dot", vr::L_DOT),
            ("l_min", vr::L_MIN),
            ("l_max", vr::L_MAX),
            ("l_rope", vr::L_ROPE),
            ("f_pendulum", vr::F_PENDULUM),
            ("T_rope", vr::T_ROPE),
        ];
        for (name, vr) in named {
            assert_eq!(INTERFACE.by_name(name).unwrap().vr, vr, "{name}");
        }
    }

    #[test]
    fn start_values_are_the_crane_defaults() {
        // Table 1 and no force limit exactly; the gains are printed to 10 significant
        // digits in the description, so they agree with pd_gains to 1e-9.
        let p = params(&start()).unwrap();
        let d = CraneParams::default();
        let gains = |p: &CraneParams| [p.k_p_x, p.k_d_x, p.k_p_y, p.k_d_y];
        for (a, b) in gains(&p).iter().zip(gains(&d)) {
            assert!(((a - b) / b).abs() < 1e-9, "{a} vs {b}");
        }
        let without_gains = |p: CraneParams| CraneParams {
            k_p_x: 0.0,
            k_d_x: 0.0,
            k_p_y: 0.0,
            k_d_y: 0.0,
            ..p
        };
        assert_eq!(without_gains(p), without_gains(d));
        // Defaults: position mode and the crane's default solver, Dormand-Prince 8(5,3).
        let model = OverheadCrane::initialize(&start(), 0.0).unwrap();
        assert_eq!(model.crane.mode(), DriveMode::Position);
        assert_eq!(*model.crane.solver(), Solver::default());
        let [rk4, _, _] = solvers(&start()).unwrap();
        assert_eq!(rk4, Solver::Rk4 { h_int: 1e-3 });
    }

    #[test]
    fn bad_parameters_are_refused_where_set_and_at_initialization() {
        // One case per check; each names the variable, the value and the range.
        let cases: [(ValueReference, f64, &str); 9] = [
            (
                vr::M_X,
                0.0,
                "M_x = 0 is not allowed: the allowed range is (0, inf)",
            ),
            (
                vr::L,
                -2.5,
                "l = -2.5 is not allowed: the allowed range is (0, inf)",
            ),
            (vr::G, f64::NAN, "g = NaN is not allowed"),
            (
                vr::K_D_Y,
                -1.0,
                "K_d_y = -1 is not allowed: the allowed range is [0, inf)",
            ),
            (
                vr::F_MAX,
                -5.0,
                "f_max = -5 is not allowed: the allowed range is [0, inf), where 0 means no limit",
            ),
            (
                vr::THETA_X_0,
                2.0,
                "theta_x_0 = 2 is not allowed: the allowed range is (-pi/2, pi/2)",
            ),
            (vr::H_INT, 0.0, "h_int = 0 is not allowed"),
            (vr::RTOL, f64::INFINITY, "rtol = inf is not allowed"),
            (vr::ATOL, -1e-9, "atol = -0.000000001 is not allowed"),
        ];
        for (vr, value, message) in cases {
            let mut values = start();
            values.set_real(vr, value);
            let err = OverheadCrane::initialize(&values, 0.0).unwrap_err();
            assert_eq!(err.severity, Severity::Error);
            assert!(err.message.starts_with(message), "{}", err.message);
        }
    }

    #[test]
    fn good_values_pass_the_checks() {
        for (vr, value) in [
            (vr::F_MAX, Value::Real(0.0)),
            (vr::F_MAX, Value::Real(5e4)),
            (vr::K_P_X, Value::Real(0.0)),
            (vr::THETA_Y_0, Value::Real(-1.5)),
            (vr::X_REF, Value::Real(8.0)),
            (vr::SOLVER, Value::Integer(1)),
        ] {
            let mut values = start();
            values.set(vr, value);
            assert!(OverheadCrane::initialize(&values, 0.0).is_ok(), "{vr}");
        }
        let mut values = start();
        values.set_real(vr::F_MAX, 5e4);
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        assert_eq!(model.crane.params().f_max, Some(5e4));
    }

    #[test]
    fn rope_limits_are_checked_against_the_rope_only_at_initialization() {
        // l = 25 m is fine where it is set (the default l_max = 20 m may be raised after
        // it), refused when the model is built; a limit <= 0 is refused where it is set.
        let mut values = start();
        values.set_real(vr::L, 25.0);
        assert!(OverheadCrane::check_parameter(&values).is_ok());
        let err = OverheadCrane::initialize(&values, 0.0).unwrap_err();
        assert_eq!(
            err.message,
            "l = 25 is not allowed: the allowed range is [l_min, l_max] = [0.5, 20]"
        );
        values.set_real(vr::L_MAX, 30.0);
        assert!(OverheadCrane::initialize(&values, 0.0).is_ok());
        let mut values = start();
        values.set_real(vr::L_MIN, 0.0);
        let err = OverheadCrane::check_parameter(&values).unwrap_err();
        assert_eq!(
            err.message,
            "l_min = 0 is not allowed: the allowed range is (0, inf)"
        );
    }

    #[test]
    fn a_hoist_past_a_rope_limit_is_an_error_and_keeps_the_state() {
        // Reeling in at 1 m/s from 2.5 m for 2.5 s would reach 0 m < l_min = 0.5 m.
        let mut values = start();
        values.set_real(vr::L_DOT, -1.0);
        let mut model = OverheadCrane::initialize(&values, 0.0).unwrap();
        let before = model.clone();
        let err = model.do_step(&values, 0.0, 2.5).unwrap_err();
        assert_eq!(err.severity, Severity::Error);
        assert!(
            err.message
                .starts_with("the step from t = 0: l_rope would leave"),
            "{}",
            err.message
        );
        assert_eq!(model, before);
    }

    #[test]
    fn enumerations_select_mode_and_solver() {
        let mut values = start();
        values.set_integer(vr::MODE, 3);
        values.set_integer(vr::SOLVER, 1);
        values.set_real(vr::H_INT, 2e-3);
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        assert_eq!(model.crane.mode(), DriveMode::Kinematic);
        assert_eq!(*model.crane.solver(), Solver::Rk4 { h_int: 2e-3 });
        values.set_integer(vr::SOLVER, 3);
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        let (rtol, atol) = (1e-8, 1e-10);
        assert_eq!(*model.crane.solver(), Solver::Dop853 { rtol, atol });
        values.set_integer(vr::SOLVER, 4);
        let err = OverheadCrane::initialize(&values, 0.0).unwrap_err();
        assert_eq!(
            err.message,
            "solver = 4 is not allowed: the allowed range is 1 (RK4) .. 3 (Dop853)"
        );
        for item in [0, i32::MIN] {
            values.set_integer(vr::MODE, item);
            assert!(OverheadCrane::initialize(&values, 0.0).is_err(), "{item}");
        }
    }

    #[test]
    fn only_kinematic_inputs_move_the_carts_in_kinematic_mode() {
        // a_x = 0.2 m/s^2 for 1 s from rest: x = a t^2 / 2 = 0.1 m, v_x = 0.2 m/s exactly
        // (the carts follow the acceleration); the force input is ignored.
        let mut values = start();
        values.set_integer(vr::MODE, 3);
        values.set_real(vr::A_X, 0.2);
        values.set_real(vr::F_Y_IN, 1e5);
        let mut model = OverheadCrane::initialize(&values, 0.0).unwrap();
        model.do_step(&values, 0.0, 1.0).unwrap();
        model.calculate(&mut values);
        assert!((values.real(vr::X) - 0.1).abs() < 1e-9);
        assert!((values.real(vr::V_X) - 0.2).abs() < 1e-9);
        assert_eq!(values.real(vr::Y), 0.0);
        assert!(values.real(vr::THETA_X) < 0.0, "the payload lags behind");
    }

    #[test]
    fn input_slopes_reach_the_crane() {
        // Force mode with f_x = 0 and slope 1000 N/s over 1 s: the same state as the crane
        // advanced directly with that slope, and not the state with the force held at 0.
        let mut values = start();
        values.set_integer(vr::MODE, 2);
        values.set_slope(vr::F_X_IN, 1000.0);
        let mut model = OverheadCrane::initialize(&values, 0.0).unwrap();
        model.do_step(&values, 0.0, 1.0).unwrap();
        let p = params(&values).unwrap();
        let mut crane = Crane::new(p, DriveMode::Force, Solver::default(), 0.0).unwrap();
        let mut drive = DriveInputs::default();
        drive.slope.f_x = 1000.0;
        crane.advance(1.0, &drive).unwrap();
        assert_eq!(model.crane.state_vector(), crane.state_vector());
        assert!(crane.state()[0] > 0.0, "the girder moved");
    }

    #[test]
    fn a_failed_integration_is_a_discard_and_keeps_the_state() {
        // A force of 1e300 N overflows the state within the step (see tests/crane_physics.rs).
        let mut values = start();
        values.set_integer(vr::MODE, 2);
        values.set_real(vr::THETA_X_0, 0.2);
        let mut model = OverheadCrane::initialize(&values, 0.0).unwrap();
        model.do_step(&values, 0.0, 0.1).unwrap();
        let before = model.clone();
        values.set_real(vr::F_X_IN, 1e300);
        let err = model.do_step(&values, 0.1, 0.1).unwrap_err();
        assert_eq!(err.severity, Severity::Discard);
        assert!(err.message.contains("NaN or infinite"), "{}", err.message);
        assert_eq!(model.crane.state_vector(), before.crane.state_vector());
    }

    #[test]
    fn saved_state_loads_into_a_fresh_model() {
        let mut values = start();
        values.set_real(vr::X_REF, 1.0);
        let mut a = OverheadCrane::initialize(&values, 0.0).unwrap();
        a.do_step(&values, 0.0, 0.5).unwrap();
        let mut out = StateWriter::new();
        a.save(&mut out);
        let bytes = out.into_bytes();
        let mut b = OverheadCrane::initialize(&values, 0.0).unwrap();
        b.load(&mut StateReader::new(&bytes)).unwrap();
        assert_eq!(a.crane.state_vector(), b.crane.state_vector());
        // A state vector of the wrong length is refused.
        let mut out = StateWriter::new();
        out.f64s(&[0.0; 3]);
        let bytes = out.into_bytes();
        assert!(b.load(&mut StateReader::new(&bytes)).is_err());
    }

    #[test]
    fn angles_are_radians_displayed_in_degrees() {
        for v in INTERFACE.variables {
            if let Kind::Real {
                unit: Some(unit),
                display_unit,
                ..
            } = v.kind
            {
                match unit.name {
                    "rad" => assert_eq!(display_unit, Some("deg"), "{}", v.name),
                    "rad/s" => assert_eq!(display_unit, Some("deg/s"), "{}", v.name),
                    _ => assert_eq!(display_unit, None, "{}", v.name),
                }
            }
        }
    }

    #[test]
    fn a_hook_without_rigging_adds_to_the_payload() {
        // m_hook = 700 kg, l_rigging = 0: one point mass of 7700 kg on the rope, bit for bit.
        let mut values = start();
        values.set_real(vr::M_HOOK, 700.0);
        let with_hook = OverheadCrane::initialize(&values, 0.0).unwrap();
        let mut values = start();
        values.set_real(vr::M, 7700.0);
        let heavier = OverheadCrane::initialize(&values, 0.0).unwrap();
        assert_eq!(with_hook, heavier);
        assert!(with_hook.crane.rigging().is_none());
    }

    #[test]
    fn rigging_makes_the_two_mode_plant_and_bad_rigging_is_refused_by_name() {
        let mut values = start();
        values.set_real(vr::M_HOOK, 700.0);
        values.set_real(vr::L_RIGGING, 1.0);
        let model = OverheadCrane::initialize(&values, 0.0).unwrap();
        assert_eq!(model.crane.rigging().unwrap().l_rigging, 1.0);
        let refused = |edits: &[(ValueReference, f64)]| {
            let mut values = start();
            for &(vr, v) in edits {
                values.set_real(vr, v);
            }
            OverheadCrane::initialize(&values, 0.0).unwrap_err().message
        };
        let cases: [(&[(ValueReference, f64)], &str); 4] = [
            (
                &[(vr::M_HOOK, -1.0)],
                "m_hook = -1 is not allowed: the allowed range is [0, inf)",
            ),
            (
                &[(vr::L_RIGGING, f64::NAN)],
                "l_rigging = NaN is not allowed",
            ),
            (
                &[(vr::M_HOOK, 700.0), (vr::L_RIGGING, 25.0)],
                "l_rigging = 25 is not allowed: the allowed range is [0, l_max] = [0, 20]",
            ),
            (
                &[(vr::L_RIGGING, 1.0)],
                "m_hook = 0 is not allowed: the allowed range is (0, inf) with rigging",
            ),
        ];
        for (edits, message) in cases {
            let text = refused(edits);
            assert!(text.starts_with(message), "{text}");
        }
        // A negative mass is refused when it is set, the rigging against l_max at exit.
        let mut values = start();
        values.set_real(vr::M_HOOK, -1.0);
        assert!(OverheadCrane::check_parameter(&values).is_err());
        let mut values = start();
        values.set_real(vr::L_RIGGING, 25.0);
        assert!(OverheadCrane::check_parameter(&values).is_ok());
    }

    #[test]
    fn rk4_refuses_an_h_int_that_cannot_follow_the_second_mode() {
        // Under 7 t on 1 m of rigging, f_mode2 at l_min = 0.5 m is 72 Hz for a 1 kg hook
        // (h_int <= 2.5 / (2 pi 72 Hz) = 5.5e-3 s: the default 1 ms is fine) and 722 Hz for
        // a 10 g hook (h_int <= 5.5e-4 s): refused, naming h_int and the limit.
        let rigged = |m_hook: f64, solver: i32| {
            let mut values = start();
            values.set_real(vr::M_HOOK, m_hook);
            values.set_real(vr::L_RIGGING, 1.0);
            values.set_integer(vr::SOLVER, solver);
            OverheadCrane::initialize(&values, 0.0)
        };
        assert!(rigged(1.0, 1).is_ok());
        let err = rigged(0.01, 1).unwrap_err().message;
        assert!(
            err.starts_with("h_int = 0.001 is not allowed: the allowed range is (0, 5.508e-4]"),
            "{err}"
        );
        assert!(
            err.contains("for RK4 with this hook and rigging") && err.contains("DormandPrince"),
            "{err}"
        );
        assert!(rigged(0.01, 2).is_ok());
    }
}
