//! The systems `fmu-build` writes as SSP archives: what each wires and binds. The SSD
//! writer is [`crate::ssp`].

use crate::ssp::{Binding, Component, Connection, System};
use Binding::{Boolean, Integer, Real};

/// Every system, in the order they are built.
pub const SYSTEMS: [&System; 2] = [&CRANE_SYSTEM, &CRANE_HOISTING_SYSTEM];

/// The paper's move: 8 m by 4 m at 0.525 m/s and 0.105 m/s^2 (Table 1).
const MOVE: &[(&str, Binding)] = &[
    ("X", Real(8.0)),
    ("Y", Real(4.0)),
    ("v_max", Real(0.525)),
    ("a_max", Real(0.105)),
];

/// The paper's crane (Table 1).
const CRANE: &[(&str, Binding)] = &[
    ("M_x", Real(10000.0)),
    ("M_y", Real(2000.0)),
    ("m", Real(7000.0)),
    ("l", Real(2.5)),
    ("g", Real(9.81)),
];

/// The paper's experiment: the move, shaped by a ZV shaper designed for l = 2.5 m, drives
/// the crane's position loops. 10 ms steps; the shaped move ends at about 21.8 s (20.24 s
/// of profile and half a pendulum period, 1.59 s, of ZV shaper; 23.4 s with the
/// one-period EI or ZVD shaper), followed by 70 s of residual swing.
pub const CRANE_SYSTEM: System = System {
    name: "CraneSystem",
    description: "Anti-sway input shaping of an overhead crane: a trapezoidal motion profile, shaped by a ZV shaper, drives the crane's position loops (the paper's experiment)",
    components: &[
        Component {
            name: "Profile",
            model: "MotionProfile",
            parameters: &[MOVE, &[("t_start", Real(0.0))]],
        },
        Component {
            name: "Shaper",
            model: "InputShaper",
            parameters: &[&[
                ("shaper_item", Integer(2)), // ZV
                ("f_n", Real(0.3153)),
                ("zeta", Real(0.0)),
                ("V_tol", Real(0.05)),
            ]],
        },
        Component {
            name: "Crane",
            model: "OverheadCrane",
            parameters: &[CRANE, &[("mode_item", Integer(1))]], // position
        },
    ],
    connections: &[
        (("Profile", "x_ref"), ("Shaper", "u_x")),
        (("Profile", "y_ref"), ("Shaper", "u_y")),
        (("Shaper", "y_x"), ("Crane", "x_ref")),
        (("Shaper", "y_y"), ("Crane", "y_ref")),
    ],
    step_size: 0.01,
    stop_time: 95.0,
    parameter_set: "paper",
};

/// The pendulum frequency of the 2.5 m rope, sqrt(9.81 / 2.5) / (2 pi) Hz.
const F_2_5_M: f64 = 0.315_271_440_433_689_43;

/// Hoisting while travelling (examples/hoisting.py, the ZVD tracking Jacobian case): the
/// move's accelerations from t = 1 s, shaped by a ZVD shaper whose delays follow the
/// crane's pendulum frequency, drive the carts kinematically while the profile's hoist
/// shortens the rope from 2.5 m to 1.9 m at 0.2 m/s between 6 s and 9 s. The loop
/// Crane.f_pendulum -> Shaper.f_n_in is what makes the shaper follow the rope. The move
/// starts from rest at 1 s, not 0: masters that pass outputs on during initialization
/// (libcosim, ecos) would give the shaper the profile's a_max at t = 0 as the value its
/// input "has rested at". 2 ms steps (the crane holds the shaped acceleration over a
/// step), 60 s.
pub const CRANE_HOISTING_SYSTEM: System = System {
    name: "CraneHoistingSystem",
    description: "Hoisting while travelling: the motion profile's accelerations, shaped by a ZVD shaper that tracks the crane's pendulum frequency (Jacobian form), drive the carts kinematically while the profile's hoist shortens the rope from 2.5 m to 1.9 m",
    components: &[
        Component {
            name: "Profile",
            model: "MotionProfile",
            parameters: &[
                MOVE,
                &[
                    ("t_start", Real(1.0)),
                    ("hoist_start", Real(6.0)),
                    ("hoist_change", Real(-0.6)),
                    ("hoist_speed", Real(0.2)),
                    ("hoist_blend", Real(0.2)),
                    // The cruise correction (Shaper.shortfall -> extension), off: the
                    // system is the study's case.
                    ("extend_cruise", Boolean(false)),
                ],
            ],
        },
        Component {
            name: "Shaper",
            model: "InputShaper",
            parameters: &[&[
                ("shaper_item", Integer(3)), // ZVD
                ("f_n", Real(F_2_5_M)),
                ("zeta", Real(0.0)),
                ("V_tol", Real(0.05)),
                ("track_frequency", Boolean(true)),
                ("jacobian_form", Boolean(true)),
            ]],
        },
        Component {
            name: "Crane",
            model: "OverheadCrane",
            parameters: &[CRANE, &[("mode_item", Integer(3))]], // kinematic
        },
    ],
    connections: HOISTING_CONNECTIONS,
    step_size: 0.002,
    stop_time: 60.0,
    parameter_set: "hoisting",
};

/// The hoisting loop: profile -> shaper -> crane, the rope speed into the crane, the
/// crane's pendulum frequency back into the shaper, and the shaper's shortfall back into
/// the profile's cruise (used with Profile.extend_cruise = true).
const HOISTING_CONNECTIONS: &[Connection] = &[
    (("Profile", "a_x_ref"), ("Shaper", "u_x")),
    (("Profile", "a_y_ref"), ("Shaper", "u_y")),
    (("Shaper", "y_x"), ("Crane", "a_x")),
    (("Shaper", "y_y"), ("Crane", "a_y")),
    (("Profile", "l_dot_ref"), ("Crane", "l_dot")),
    (("Crane", "f_pendulum"), ("Shaper", "f_n_in")),
    (("Shaper", "shortfall_x"), ("Profile", "extension_x")),
    (("Shaper", "shortfall_y"), ("Profile", "extension_y")),
];
