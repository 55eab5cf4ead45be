//! Second-order forward-mode differentiation in one variable (the rising angle α).
//!
//! A [`Jet`] carries $f$, $f'$ and $f''$ of a quantity that depends on α alone. Every
//! kinematic quantity of the frame (closure angles, joint and centre-of-mass positions) is
//! computed once as a jet, so the velocity ratios $\partial\beta/\partial\alpha$,
//! $\partial\gamma/\partial\alpha$ and their derivatives are exact to rounding, not finite
//! differences.

use std::ops::{Add, Mul, Neg, Sub};

/// A value with its first and second derivative with respect to α.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet {
    /// $f(\alpha)$.
    pub value: f64,
    /// $f'(\alpha)$.
    pub d1: f64,
    /// $f''(\alpha)$.
    pub d2: f64,
}

impl Jet {
    /// A constant (both derivatives zero).
    pub const fn constant(value: f64) -> Self {
        Self {
            value,
            d1: 0.0,
            d2: 0.0,
        }
    }

    /// The independent variable itself: $f = \alpha$, $f' = 1$, $f'' = 0$.
    pub const fn variable(value: f64) -> Self {
        Self {
            value,
            d1: 1.0,
            d2: 0.0,
        }
    }

    /// Applies a scalar function $g$ given $g(u)$, $g'(u)$, $g''(u)$ (chain rule).
    fn compose(self, g: f64, dg: f64, ddg: f64) -> Self {
        Self {
            value: g,
            d1: dg * self.d1,
            d2: ddg * self.d1 * self.d1 + dg * self.d2,
        }
    }

    /// $\sin f$.
    pub fn sin(self) -> Self {
        let (s, c) = self.value.sin_cos();
        self.compose(s, c, -s)
    }

    /// $\cos f$.
    pub fn cos(self) -> Self {
        let (s, c) = self.value.sin_cos();
        self.compose(c, -s, -c)
    }

    /// $\sqrt f$ for $f > 0$.
    pub fn sqrt(self) -> Self {
        let r = self.value.sqrt();
        self.compose(r, 0.5 / r, -0.25 / (r * self.value))
    }

    /// $\arccos f$ for $|f| < 1$.
    pub fn acos(self) -> Self {
        let x = self.value;
        let one_minus = 1.0 - x * x;
        let root = one_minus.sqrt();
        self.compose(x.acos(), -1.0 / root, -x / (one_minus * root))
    }

    /// $1/f$.
    pub fn recip(self) -> Self {
        let r = 1.0 / self.value;
        self.compose(r, -r * r, 2.0 * r * r * r)
    }

    /// `atan2(self, x)`: the angle of the vector $(x, y = \text{self})$.
    pub fn atan2(self, x: Jet) -> Self {
        let y = self;
        let norm2 = x.value * x.value + y.value * y.value;
        let numerator = x.value * y.d1 - y.value * x.d1;
        let numerator_d1 = x.value * y.d2 - y.value * x.d2;
        let norm2_d1 = 2.0 * (x.value * x.d1 + y.value * y.d1);
        Self {
            value: y.value.atan2(x.value),
            d1: numerator / norm2,
            d2: (numerator_d1 * norm2 - numerator * norm2_d1) / (norm2 * norm2),
        }
    }

    /// Multiplies by a constant.
    pub fn scale(self, factor: f64) -> Self {
        Self {
            value: self.value * factor,
            d1: self.d1 * factor,
            d2: self.d2 * factor,
        }
    }
}

impl Add for Jet {
    type Output = Jet;
    fn add(self, rhs: Jet) -> Jet {
        Jet {
            value: self.value + rhs.value,
            d1: self.d1 + rhs.d1,
            d2: self.d2 + rhs.d2,
        }
    }
}

impl Sub for Jet {
    type Output = Jet;
    fn sub(self, rhs: Jet) -> Jet {
        Jet {
            value: self.value - rhs.value,
            d1: self.d1 - rhs.d1,
            d2: self.d2 - rhs.d2,
        }
    }
}

impl Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Jet {
        self.scale(-1.0)
    }
}

impl Mul for Jet {
    type Output = Jet;
    fn mul(self, rhs: Jet) -> Jet {
        Jet {
            value: self.value * rhs.value,
            d1: self.d1 * rhs.value + self.value * rhs.d1,
            d2: self.d2 * rhs.value + 2.0 * self.d1 * rhs.d1 + self.value * rhs.d2,
        }
    }
}

#[cfg(test)]
mod tests;
