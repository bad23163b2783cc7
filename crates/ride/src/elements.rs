//! Linear multibody elements and their assembly into `M q̈ + C q̇ + K q = F_road(t)`.
//!
//! A [`Mechanism`] holds generalised coordinates (each with its mass or inertia), points whose
//! vertical displacement is a linear combination of coordinates (`u = z + l·θ + s·φ` for a
//! point of a rigid body), spring–damper elements between two points, and tyres between a
//! coordinate and a road input. Each spring–damper with deflection `δ = gᵀ q` adds `k g gᵀ`
//! to K and `c g gᵀ` to C (SPEC §1); a tyre on coordinate `j` adds `k_t` and `c_t` on the
//! diagonal and a road force `k_t r + c_t ṙ`. Nothing is hand-expanded: every model in this
//! crate (quarter, half and full car) is a list of these elements.

use std::borrow::Cow;

use nalgebra::{DMatrix, DVector};

use crate::error::{non_negative, positive, RideError};

/// A point of the mechanism: its vertical displacement is `Σ coef · q[index]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// `(coordinate index, coefficient)` pairs; the coefficient is a lever arm in m for a
    /// rotation coordinate and 1 for a translation.
    pub terms: Vec<(usize, f64)>,
}

impl Point {
    /// The point that moves with coordinate `index` alone.
    pub fn coordinate(index: usize) -> Self {
        Self { terms: vec![(index, 1.0)] }
    }

    /// A point of a rigid body with heave `z`, pitch `θ` and roll `φ` coordinates at
    /// longitudinal offset `l` and lateral offset `s` (m): `u = z + l·θ + s·φ`.
    pub fn on_body(heave: usize, pitch: usize, roll: usize, l: f64, s: f64) -> Self {
        Self { terms: vec![(heave, 1.0), (pitch, l), (roll, s)] }
    }

    /// A point of a rigid body in the pitch plane: `u = z + l·θ`.
    pub fn on_beam(heave: usize, pitch: usize, l: f64) -> Self {
        Self { terms: vec![(heave, 1.0), (pitch, l)] }
    }

    /// The point's displacement as a row vector over `n` coordinates.
    pub fn row(&self, n: usize) -> DVector<f64> {
        let mut g = DVector::zeros(n);
        self.add_into(g.as_mut_slice(), 1.0);
        g
    }

    /// Adds `sign ×` the point's row to `g`.
    fn add_into(&self, g: &mut [f64], sign: f64) {
        for &(i, c) in &self.terms {
            g[i] += sign * c;
        }
    }
}

/// A generalised coordinate with its mass (kg) or rotational inertia (kg·m²).
#[derive(Debug, Clone, PartialEq)]
pub struct Coordinate {
    /// Short name used in files, e.g. `z`, `theta`, `z1`.
    pub name: Cow<'static, str>,
    /// Mass (kg) for a translation, inertia (kg·m²) for a rotation.
    pub inertia: f64,
}

/// A linear spring in parallel with a linear damper between two points.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringDamper {
    /// Name used in error messages and outputs.
    pub name: Cow<'static, str>,
    /// The upper point (e.g. the body attachment); deflection is `upper − lower`.
    pub upper: Point,
    /// The lower point (e.g. the wheel).
    pub lower: Point,
    /// Stiffness, N/m.
    pub stiffness: f64,
    /// Damping, N·s/m.
    pub damping: f64,
}

/// A tyre: a spring–damper between a coordinate and a road input.
#[derive(Debug, Clone, PartialEq)]
pub struct Tyre {
    /// Name used in error messages and outputs.
    pub name: Cow<'static, str>,
    /// The wheel coordinate it carries.
    pub wheel: usize,
    /// Index of the road input `r_i(t)` under it.
    pub road: usize,
    /// Tyre stiffness k_t, N/m.
    pub stiffness: f64,
    /// Tyre damping c_t, N·s/m.
    pub damping: f64,
}

/// A linear mechanism: coordinates, spring–dampers and tyres.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mechanism {
    /// The generalised coordinates, in order.
    pub coordinates: Vec<Coordinate>,
    /// Spring–damper elements between points.
    pub springs: Vec<SpringDamper>,
    /// Tyres between coordinates and road inputs.
    pub tyres: Vec<Tyre>,
}

/// The first-order form `ẋ = A x + B_r r + B_v ṙ` with `x = [q; q̇]`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// System matrix, 2n × 2n.
    pub a: DMatrix<f64>,
    /// Road-displacement input matrix, 2n × (number of roads).
    pub b_r: DMatrix<f64>,
    /// Road-velocity input matrix, 2n × (number of roads).
    pub b_v: DMatrix<f64>,
}

impl Mechanism {
    /// Number of generalised coordinates n.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Number of road inputs (one more than the largest tyre road index).
    pub fn roads(&self) -> usize {
        self.tyres.iter().map(|t| t.road + 1).max().unwrap_or(0)
    }

    /// Checks every inertia, stiffness and damping and every point index.
    pub fn validate(&self) -> Result<(), RideError> {
        let n = self.dof();
        // Names are formatted only on failure: validation runs once per evaluated design.
        for c in &self.coordinates {
            if !(c.inertia.is_finite() && c.inertia > 0.0) {
                positive(&format!("inertia of {}", c.name), c.inertia)?;
            }
        }
        let bad = |v: f64| !(v.is_finite() && v >= 0.0);
        for s in &self.springs {
            if bad(s.stiffness) || bad(s.damping) {
                non_negative(&format!("stiffness of {}", s.name), s.stiffness)?;
                non_negative(&format!("damping of {}", s.name), s.damping)?;
            }
            for &(i, c) in s.upper.terms.iter().chain(&s.lower.terms) {
                if i >= n || !c.is_finite() {
                    return Err(RideError::InvalidModel(format!(
                        "{} refers to coordinate {i} with coefficient {c}",
                        s.name
                    )));
                }
            }
        }
        for t in &self.tyres {
            if bad(t.stiffness) || bad(t.damping) {
                non_negative(&format!("stiffness of {}", t.name), t.stiffness)?;
                non_negative(&format!("damping of {}", t.name), t.damping)?;
            }
            if t.wheel >= n {
                return Err(RideError::InvalidModel(format!(
                    "{} sits on coordinate {} of {n}",
                    t.name, t.wheel
                )));
            }
        }
        Ok(())
    }

    /// The diagonal mass matrix M.
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&DVector::from_iterator(
            self.dof(),
            self.coordinates.iter().map(|c| c.inertia),
        ))
    }

    /// Adds every element's `value` into the column-major n × n matrix `out`: `value · g gᵀ`
    /// for each spring–damper, `value` on the wheel's diagonal for each tyre.
    pub(crate) fn assemble_into(
        &self,
        out: &mut [f64],
        spring: impl Fn(&SpringDamper) -> f64,
        tyre: impl Fn(&Tyre) -> f64,
    ) {
        self.assemble_many_into([out], |s| [spring(s)], |t| [tyre(t)]);
    }

    /// The stiffness matrix K into `k` and the damping matrix C into `c` (column-major,
    /// added to what is there): [`Mechanism::assemble_into`] of both, each element's
    /// deflection row found once.
    pub(crate) fn assemble_stiffness_damping_into(&self, k: &mut [f64], c: &mut [f64]) {
        self.assemble_many_into([k, c], |s| [s.stiffness, s.damping], |t| [t.stiffness, t.damping]);
    }

    /// [`Mechanism::assemble_into`] of `V` element values into `V` matrices at once. (Zero
    /// entries of a deflection row are skipped: their terms are zeros, which leave every
    /// sum's bits as they are.)
    fn assemble_many_into<const V: usize>(
        &self,
        mut out: [&mut [f64]; V],
        spring: impl Fn(&SpringDamper) -> [f64; V],
        tyre: impl Fn(&Tyre) -> [f64; V],
    ) {
        let n = self.dof();
        for s in &self.springs {
            let values = spring(s);
            s.with_deflection(n, |g| {
                for j in (0..n).filter(|&j| g[j] != 0.0) {
                    for i in (0..n).filter(|&i| g[i] != 0.0) {
                        for (m, value) in out.iter_mut().zip(values) {
                            m[j * n + i] += value * g[i] * g[j];
                        }
                    }
                }
            });
        }
        for t in &self.tyres {
            for (m, value) in out.iter_mut().zip(tyre(t)) {
                m[t.wheel * n + t.wheel] += value;
            }
        }
    }

    fn assemble(
        &self,
        spring: impl Fn(&SpringDamper) -> f64,
        tyre: impl Fn(&Tyre) -> f64,
    ) -> DMatrix<f64> {
        let n = self.dof();
        let mut m = DMatrix::zeros(n, n);
        self.assemble_into(m.as_mut_slice(), spring, tyre);
        m
    }

    /// The stiffness matrix K, N/m (and N·m/rad for rotations).
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        self.assemble(|s| s.stiffness, |t| t.stiffness)
    }

    /// The damping matrix C, N·s/m.
    pub fn damping_matrix(&self) -> DMatrix<f64> {
        self.assemble(|s| s.damping, |t| t.damping)
    }

    /// The first-order state-space form; M must be positive (checked by [`validate`](Self::validate)).
    pub fn state_space(&self) -> StateSpace {
        self.state_space_with(&self.stiffness_matrix(), &self.damping_matrix())
    }

    /// The state-space form from already assembled K and C.
    pub fn state_space_with(&self, k: &DMatrix<f64>, c: &DMatrix<f64>) -> StateSpace {
        let n = self.dof();
        let w = self.roads();
        let minv = DVector::from_iterator(n, self.coordinates.iter().map(|c| 1.0 / c.inertia));
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -minv[i] * k[(i, j)];
                a[(n + i, n + j)] = -minv[i] * c[(i, j)];
            }
        }
        let mut b_r = DMatrix::zeros(2 * n, w);
        let mut b_v = DMatrix::zeros(2 * n, w);
        for t in &self.tyres {
            b_r[(n + t.wheel, t.road)] += minv[t.wheel] * t.stiffness;
            b_v[(n + t.wheel, t.road)] += minv[t.wheel] * t.damping;
        }
        StateSpace { a, b_r, b_v }
    }
}

impl SpringDamper {
    /// The deflection `δ = gᵀ q` as the vector g (upper minus lower point).
    pub fn deflection_row(&self, n: usize) -> DVector<f64> {
        let mut g = DVector::zeros(n);
        self.deflection_into(g.as_mut_slice());
        g
    }

    /// Writes the deflection row g into `g` (its length is the number of coordinates).
    pub fn deflection_into(&self, g: &mut [f64]) {
        g.fill(0.0);
        self.upper.add_into(g, 1.0);
        self.lower.add_into(g, -1.0);
    }

    /// `f` of the deflection row over `n` coordinates, the row on the stack for the models
    /// of this crate (up to 16 coordinates), on the heap beyond: for work done per design.
    pub(crate) fn with_deflection<R>(&self, n: usize, f: impl FnOnce(&[f64]) -> R) -> R {
        let (mut stack, mut heap) = ([0.0; 16], Vec::new());
        let g: &mut [f64] = if n <= stack.len() {
            &mut stack[..n]
        } else {
            heap.resize(n, 0.0);
            &mut heap
        };
        self.deflection_into(g);
        f(g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One mass on one spring to ground through a "tyre": K = k, M = m.
    #[test]
    fn single_mass_assembles_scalar_matrices() {
        let m = Mechanism {
            coordinates: vec![Coordinate { name: "z".into(), inertia: 2.0 }],
            springs: vec![],
            tyres: vec![Tyre { name: "t".into(), wheel: 0, road: 0, stiffness: 8.0, damping: 1.0 }],
        };
        let ss = m.state_space();
        assert_eq!(ss.a[(1, 0)], -4.0);
        assert_eq!(ss.a[(1, 1)], -0.5);
        assert_eq!(ss.b_r[(1, 0)], 4.0);
        assert_eq!(ss.b_v[(1, 0)], 0.5);
    }

    #[test]
    fn spring_between_body_point_and_wheel_is_symmetric_outer_product() {
        let m = Mechanism {
            coordinates: ["z", "theta", "w"]
                .iter()
                .map(|&n| Coordinate { name: n.into(), inertia: 1.0 })
                .collect(),
            springs: vec![SpringDamper {
                name: "s".into(),
                upper: Point::on_beam(0, 1, 2.0),
                lower: Point::coordinate(2),
                stiffness: 3.0,
                damping: 0.0,
            }],
            tyres: vec![],
        };
        let k = m.stiffness_matrix();
        // g = (1, 2, -1): K = 3 g gᵀ.
        let expected = [[3.0, 6.0, -3.0], [6.0, 12.0, -6.0], [-3.0, -6.0, 3.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(k[(i, j)], expected[i][j]);
            }
        }
    }

    #[test]
    fn negative_stiffness_is_rejected_with_its_name() {
        let m = Mechanism {
            coordinates: vec![Coordinate { name: "z".into(), inertia: 1.0 }],
            springs: vec![],
            tyres: vec![Tyre {
                name: "tyre FR".into(),
                wheel: 0,
                road: 0,
                stiffness: -1.0,
                damping: 0.0,
            }],
        };
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("stiffness of tyre FR") && e.contains("-1"), "{e}");
    }
}
