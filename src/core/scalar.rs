//! The scalar the loop's closed form, the pitch curve and the follower statics are written in: `f64`
//! for values, and a forward-mode dual number [`Dual`] for values with their exact first derivatives
//! with respect to N design variables (the optimizer's Jacobian, docs/optimize.md, "Exact derivatives").
//! One code path serves both: the f64 instance calls the same `f64` operations in the same order as
//! f64-only code, so its results are bit for bit those of that code, and a dual number's value part is
//! computed by the very same operations, so it equals the f64 evaluation exactly.
//!
//! Why a dual number of our own (docs/performance.md, "Optimizer"): the optimizer's model is a few
//! hundred operations a sample on three to five variables, mostly on constants (the linkage's fixed
//! angles, the hip jet's time derivatives). A derivative part stored inline as `[f64; N]` costs N
//! multiply-adds an operation without a branch; num-dual's optional derivative vector, which the first
//! version used, branched on every operation and made the model's dual evaluation 3.4 times the f64
//! one.

use nalgebra::Vector2;
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real scalar: `f64`, or a dual number carrying derivatives. The operations are those the generic
/// kinematics needs; for `f64` each is the inherent method of the same name.
pub trait Real:
    Copy
    + Debug
    + PartialEq
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// The value (the real part of a dual number).
    fn value(self) -> f64;
    /// A constant: the value `v` with zero derivatives.
    fn constant(v: f64) -> Self;
    /// sin x.
    fn sin(self) -> Self;
    /// cos x.
    fn cos(self) -> Self;
    /// (sin x, cos x).
    fn sin_cos(self) -> (Self, Self);
    /// The square root.
    fn sqrt(self) -> Self;
    /// The angle of the point (x, self) (`f64::atan2`).
    fn atan2(self, x: Self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// x^n.
    fn powi(self, n: i32) -> Self;
}

impl Real for f64 {
    #[inline]
    fn value(self) -> f64 {
        self
    }
    #[inline]
    fn constant(v: f64) -> Self {
        v
    }
    #[inline]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
    #[inline]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline]
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
}

/// A point or vector in the plane, in f64 (metres, newtons, m/s, ...: the unit is the field's).
pub type V2 = Vector2<f64>;

/// |v| of a 2-vector in any scalar: sqrt(v_x^2 + v_y^2) (for `f64` the same arithmetic as nalgebra's
/// `norm`, 0 + x^2 + y^2, so the same bits).
#[inline]
pub fn norm<T: Real>(v: &Vector2<T>) -> T {
    (v[0] * v[0] + v[1] * v[1]).sqrt()
}

/// A forward-mode dual number: the value `re` and its derivatives `eps` with respect to N variables,
/// x + sum_k eps_k e_k with e_k e_l = 0. Every operation applies the chain rule to `eps` and computes
/// `re` exactly as the `f64` operation does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<const N: usize> {
    /// The value.
    pub re: f64,
    /// The derivatives with respect to the N variables.
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The value `re` with derivative `d * eps`: the chain rule of a function whose derivative at
    /// `self.re` is `d`.
    #[inline]
    fn chain(self, re: f64, d: f64) -> Self {
        Dual {
            re,
            eps: self.eps.map(|e| e * d),
        }
    }
}

/// The dual number of value `v` whose derivative with respect to variable `index` is `slope` (the
/// others zero): a design variable seeded for forward-mode differentiation.
pub fn seeded<const N: usize>(v: f64, index: usize, slope: f64) -> Dual<N> {
    let mut eps = [0.0; N];
    eps[index] = slope;
    Dual { re: v, eps }
}

/// The derivatives of a dual number with respect to its N variables (zeros for a constant).
#[inline]
pub fn gradient<const N: usize>(x: &Dual<N>) -> [f64; N] {
    x.eps
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Dual {
            re: self.re + o.re,
            eps: std::array::from_fn(|k| self.eps[k] + o.eps[k]),
        }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Dual {
            re: self.re - o.re,
            eps: std::array::from_fn(|k| self.eps[k] - o.eps[k]),
        }
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    /// (a b)' = a' b + a b'.
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)] // the product rule adds
    fn mul(self, o: Self) -> Self {
        Dual {
            re: self.re * o.re,
            eps: std::array::from_fn(|k| self.eps[k] * o.re + self.re * o.eps[k]),
        }
    }
}

impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    /// (a / b)' = (a' - (a / b) b') / b.
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)] // the quotient rule multiplies and subtracts
    fn div(self, o: Self) -> Self {
        let re = self.re / o.re;
        let inv = 1.0 / o.re;
        Dual {
            re,
            eps: std::array::from_fn(|k| (self.eps[k] - re * o.eps[k]) * inv),
        }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: self.eps.map(|e| -e),
        }
    }
}

impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(self, c: f64) -> Self {
        Dual {
            re: self.re + c,
            eps: self.eps,
        }
    }
}

impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(self, c: f64) -> Self {
        Dual {
            re: self.re - c,
            eps: self.eps,
        }
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn mul(self, c: f64) -> Self {
        self.chain(self.re * c, c)
    }
}

impl<const N: usize> Div<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn div(self, c: f64) -> Self {
        Dual {
            re: self.re / c,
            eps: self.eps.map(|e| e / c),
        }
    }
}

macro_rules! assign_from_binary {
    ($($trait:ident $method:ident $op:tt),*) => {$(
        impl<const N: usize> $trait for Dual<N> {
            #[inline]
            fn $method(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    )*};
}
assign_from_binary!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

impl<const N: usize> Real for Dual<N> {
    #[inline]
    fn value(self) -> f64 {
        self.re
    }
    #[inline]
    fn constant(v: f64) -> Self {
        Dual {
            re: v,
            eps: [0.0; N],
        }
    }
    #[inline]
    fn sin(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(s, c)
    }
    #[inline]
    fn cos(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(c, -s)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    /// (sqrt x)' = x' / (2 sqrt x).
    #[inline]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, 0.5 / r)
    }
    /// d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
    #[inline]
    fn atan2(self, x: Self) -> Self {
        let inv = 1.0 / (x.re * x.re + self.re * self.re);
        Dual {
            re: self.re.atan2(x.re),
            eps: std::array::from_fn(|k| (x.re * self.eps[k] - self.re * x.eps[k]) * inv),
        }
    }
    /// |x|' = sign(x) x' (the derivative of x's branch, +x' at zero).
    #[inline]
    fn abs(self) -> Self {
        if self.re < 0.0 {
            -self
        } else {
            self
        }
    }
    /// (x^n)' = n x^(n - 1) x'.
    #[inline]
    fn powi(self, n: i32) -> Self {
        let d = f64::from(n) * self.re.powi(n - 1);
        self.chain(self.re.powi(n), d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A seeded variable carries its slope; a product of two follows the product rule.
    #[test]
    fn seeded_variables_differentiate_a_product() {
        let x: Dual<2> = seeded(3.0, 0, 2.0);
        let y: Dual<2> = seeded(5.0, 1, 1.0);
        let z = x * y * 0.5 + 1.0;
        assert_eq!(z.value(), 8.5);
        // dz/dvar0 = 0.5 y * 2 = 5, dz/dvar1 = 0.5 x = 1.5.
        assert_eq!(gradient(&z), [5.0, 1.5]);
        assert_eq!(gradient(&Dual::<2>::constant(4.0)), [0.0, 0.0]);
    }

    /// Every operation's derivative against central differences of its f64 form, and its value equal
    /// to the f64 operation's to the bit, at points on both sides of zero.
    #[test]
    fn every_operation_matches_central_differences() {
        type F = fn(f64, f64) -> f64;
        type D = fn(Dual<2>, Dual<2>) -> Dual<2>;
        let cases: [(&str, F, D); 16] = [
            ("add", |x, y| x + y, |x, y| x + y),
            ("sub", |x, y| x - y, |x, y| x - y),
            ("mul", |x, y| x * y, |x, y| x * y),
            ("div", |x, y| x / y, |x, y| x / y),
            ("neg", |x, _| -x, |x, _| -x),
            ("add_f", |x, _| x + 0.3, |x, _| x + 0.3),
            ("sub_f", |x, _| x - 0.3, |x, _| x - 0.3),
            ("mul_f", |x, _| x * 1.7, |x, _| x * 1.7),
            ("div_f", |x, _| x / 1.7, |x, _| x / 1.7),
            ("sin", |x, _| x.sin(), |x, _| Real::sin(x)),
            ("cos", |x, _| x.cos(), |x, _| Real::cos(x)),
            (
                "sin_cos",
                |x, y| x.sin_cos().0 * y.sin_cos().1,
                |x, y| Real::sin_cos(x).0 * Real::sin_cos(y).1,
            ),
            (
                "sqrt",
                |x, y| (x * x + y * y).sqrt(),
                |x, y| Real::sqrt(x * x + y * y),
            ),
            ("atan2", |x, y| x.atan2(y), |x, y| Real::atan2(x, y)),
            ("abs", |x, y| (x * y).abs(), |x, y| Real::abs(x * y)),
            ("powi", |x, y| (x + y).powi(3), |x, y| Real::powi(x + y, 3)),
        ];
        let points = [(0.7, 1.3), (-0.4, 2.1), (1.9, -0.8), (-1.1, -0.6)];
        let h = 1e-6;
        for (name, f, d) in cases {
            for (x, y) in points {
                let v = d(seeded(x, 0, 1.0), seeded(y, 1, 1.0));
                assert_eq!(v.re.to_bits(), f(x, y).to_bits(), "{name} at ({x}, {y})");
                let fd = [
                    (f(x + h, y) - f(x - h, y)) / (2.0 * h),
                    (f(x, y + h) - f(x, y - h)) / (2.0 * h),
                ];
                for (k, (exact, fd)) in v.eps.iter().zip(fd).enumerate() {
                    assert!(
                        (exact - fd).abs() <= 1e-8 * (1.0 + fd.abs()),
                        "{name} at ({x}, {y}), variable {k}: {exact} vs {fd}"
                    );
                }
            }
        }
    }
}
