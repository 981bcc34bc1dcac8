//! The SI units the FMUs use, with their base-unit exponents and display units.

/// A display unit: `display = factor * value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Name, e.g. `deg`.
    pub name: &'static str,
    /// Factor from the unit to the display unit.
    pub factor: f64,
    /// Offset from the unit to the display unit.
    pub offset: f64,
}

/// A unit with its exponents of the SI base units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Name as written in the model description, e.g. `m/s2`.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd and rad, in that order.
    pub exponents: [i8; 8],
    /// Display units offered for this unit.
    pub display_units: &'static [DisplayUnit],
}

/// Names of the SI base units in the order of [`Unit::exponents`].
pub const BASE_UNIT_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

const DEGREE: DisplayUnit = DisplayUnit {
    name: "deg",
    factor: 180.0 / std::f64::consts::PI,
    offset: 0.0,
};

const DEGREE_PER_SECOND: DisplayUnit = DisplayUnit {
    name: "deg/s",
    factor: 180.0 / std::f64::consts::PI,
    offset: 0.0,
};

const fn unit(name: &'static str, exponents: [i8; 8]) -> Unit {
    Unit {
        name,
        exponents,
        display_units: &[],
    }
}

impl Unit {
    /// The non-zero exponents as `BaseUnit` attributes, e.g. `[("m", "1"), ("s", "-2")]`.
    pub fn base_unit_attributes(&self) -> Vec<(&'static str, String)> {
        BASE_UNIT_NAMES
            .iter()
            .zip(self.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(name, e)| (*name, e.to_string()))
            .collect()
    }

    /// Second.
    pub const SECOND: Unit = unit("s", [0, 0, 1, 0, 0, 0, 0, 0]);
    /// Hertz.
    pub const HERTZ: Unit = unit("Hz", [0, 0, -1, 0, 0, 0, 0, 0]);
    /// Metre.
    pub const METRE: Unit = unit("m", [0, 1, 0, 0, 0, 0, 0, 0]);
    /// Metre per second.
    pub const METRE_PER_SECOND: Unit = unit("m/s", [0, 1, -1, 0, 0, 0, 0, 0]);
    /// Metre per second squared.
    pub const METRE_PER_SECOND_SQUARED: Unit = unit("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]);
    /// Kilogram.
    pub const KILOGRAM: Unit = unit("kg", [1, 0, 0, 0, 0, 0, 0, 0]);
    /// Newton.
    pub const NEWTON: Unit = unit("N", [1, 1, -2, 0, 0, 0, 0, 0]);
    /// Newton per metre (a stiffness or proportional gain).
    pub const NEWTON_PER_METRE: Unit = unit("N/m", [1, 0, -2, 0, 0, 0, 0, 0]);
    /// Newton second per metre (a damping or derivative gain).
    pub const NEWTON_SECOND_PER_METRE: Unit = unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]);
    /// Joule.
    pub const JOULE: Unit = unit("J", [1, 2, -2, 0, 0, 0, 0, 0]);
    /// Radian, displayed in degrees.
    pub const RADIAN: Unit = Unit {
        name: "rad",
        exponents: [0, 0, 0, 0, 0, 0, 0, 1],
        display_units: &[DEGREE],
    };
    /// Radian per second, displayed in degrees per second.
    pub const RADIAN_PER_SECOND: Unit = Unit {
        name: "rad/s",
        exponents: [0, 0, -1, 0, 0, 0, 0, 1],
        display_units: &[DEGREE_PER_SECOND],
    };
    /// Radian per second squared.
    pub const RADIAN_PER_SECOND_SQUARED: Unit = unit("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degree_display_unit_converts_pi_to_180() {
        // 180 deg = pi rad by definition.
        let deg = Unit::RADIAN.display_units[0];
        assert!((deg.factor * std::f64::consts::PI - 180.0).abs() < 1e-12);
    }
}
