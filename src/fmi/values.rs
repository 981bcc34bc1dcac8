//! The current values of all variables of an instance, and the input derivatives.

use super::interface::{Interface, Kind, ValueReference};

/// A value of any base type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer or Enumeration.
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
}

/// One slot per variable of the interface, in value-reference order, plus the time
/// derivative of each Real input as set by fmi2SetRealInputDerivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    slots: Vec<Value>,
    slopes: Vec<f64>,
    /// How many slopes are not zero (so that a step without any skips the extrapolation).
    sloped: usize,
}

impl Values {
    /// The start values of `interface` (outputs and calculated values start at zero).
    pub fn start(interface: &Interface) -> Self {
        let slots: Vec<Value> = interface
            .variables
            .iter()
            .map(|v| match v.kind {
                Kind::Real { start, .. } => Value::Real(start.unwrap_or(0.0)),
                Kind::Integer { start, .. } | Kind::Enumeration { start, .. } => {
                    Value::Integer(start.unwrap_or(0))
                }
                Kind::Boolean { start } => Value::Boolean(start.unwrap_or(false)),
            })
            .collect();
        let slopes = vec![0.0; slots.len()];
        Self {
            slots,
            slopes,
            sloped: 0,
        }
    }

    /// Build from raw slots and slopes (deserialization); `None` if their lengths differ
    /// from the template's or a slot's type does not match.
    pub fn from_parts(template: &Values, slots: Vec<Value>, slopes: Vec<f64>) -> Option<Self> {
        let same_shape = slots.len() == template.slots.len()
            && slopes.len() == template.slopes.len()
            && slots
                .iter()
                .zip(&template.slots)
                .all(|(a, b)| std::mem::discriminant(a) == std::mem::discriminant(b));
        let sloped = slopes.iter().filter(|&&s| s != 0.0).count();
        same_shape.then_some(Self {
            slots,
            slopes,
            sloped,
        })
    }

    /// All slots in value-reference order.
    pub fn slots(&self) -> &[Value] {
        &self.slots
    }

    /// All slopes in value-reference order.
    pub fn slopes(&self) -> &[f64] {
        &self.slopes
    }

    /// The value of `vr`.
    pub fn get(&self, vr: ValueReference) -> Value {
        self.slots[vr as usize]
    }

    /// Overwrite the value of `vr` (the caller has checked type and permission).
    pub fn set(&mut self, vr: ValueReference, value: Value) {
        self.slots[vr as usize] = value;
    }

    /// The Real value of `vr`.
    ///
    /// # Panics
    /// If `vr` is not a Real variable: a programming error of the adapter, which the
    /// export layer's tests rule out for every FMU.
    pub fn real(&self, vr: ValueReference) -> f64 {
        match self.get(vr) {
            Value::Real(v) => v,
            other => panic!("variable {vr} is not Real: {other:?}"),
        }
    }

    /// The Integer or Enumeration value of `vr` (panics like [`Values::real`]).
    pub fn integer(&self, vr: ValueReference) -> i32 {
        match self.get(vr) {
            Value::Integer(v) => v,
            other => panic!("variable {vr} is not Integer: {other:?}"),
        }
    }

    /// The Boolean value of `vr` (panics like [`Values::real`]).
    pub fn boolean(&self, vr: ValueReference) -> bool {
        match self.get(vr) {
            Value::Boolean(v) => v,
            other => panic!("variable {vr} is not Boolean: {other:?}"),
        }
    }

    /// Set the Real value of `vr` (for outputs and calculated parameters).
    pub fn set_real(&mut self, vr: ValueReference, value: f64) {
        self.set(vr, Value::Real(value));
    }

    /// Set the Integer value of `vr` (for outputs and calculated parameters).
    pub fn set_integer(&mut self, vr: ValueReference, value: i32) {
        self.set(vr, Value::Integer(value));
    }

    /// Set the Boolean value of `vr` (for outputs).
    pub fn set_boolean(&mut self, vr: ValueReference, value: bool) {
        self.set(vr, Value::Boolean(value));
    }

    /// The time derivative of the Real input `vr` (zero unless the master set one).
    pub fn slope(&self, vr: ValueReference) -> f64 {
        self.slopes[vr as usize]
    }

    /// Set the time derivative of the Real input `vr`.
    pub fn set_slope(&mut self, vr: ValueReference, slope: f64) {
        let old = std::mem::replace(&mut self.slopes[vr as usize], slope);
        self.sloped = self.sloped + usize::from(slope != 0.0) - usize::from(old != 0.0);
    }

    /// Move every Real input along its slope by `h` seconds, as the FMU extrapolates the
    /// inputs over a step.
    pub fn extrapolate_inputs(&mut self, h: f64) {
        if self.sloped == 0 {
            return;
        }
        for (slot, slope) in self.slots.iter_mut().zip(&self.slopes) {
            if let (Value::Real(v), true) = (slot, *slope != 0.0) {
                *v += slope * h;
            }
        }
    }
}
