//! Linear multibody elements and their assembly into `M q̈ + C q̇ + K q = F_road(t)`.
//!
//! A [`Mechanism`] holds generalised coordinates (each with its mass or inertia), points whose
//! vertical displacement is a linear combination of coordinates (`u = z + l·θ + s·φ` for a
//! point of a rigid body), and elements between them:
//!
//! - a spring–damper between two points, with deflection `δ = gᵀ q` (g: upper point's row
//!   minus lower point's), adds `k g gᵀ` to K and `c g gᵀ` to C (SPEC §1);
//! - a tyre on coordinate `j` adds `k_t` and `c_t` on the diagonal and a road force
//!   `k_t r + c_t ṙ`;
//! - an inerter (Smith, *Synthesis of mechanical networks: the inerter*, IEEE TAC 2002)
//!   between two points, whose force `b·(ü_upper − ü_lower)` is proportional to their
//!   relative acceleration, adds `b g gᵀ` to M: M stays symmetric positive definite, but is no
//!   longer diagonal;
//! - an anti-roll bar between the deflections `δ_R = g_Rᵀ q`, `δ_L = g_Lᵀ q` of two
//!   spring–dampers (the right and left strut of an axle) of track `d`: a torsion spring of
//!   roll stiffness `k_arb` (N·m/rad) twisted by `(δ_R − δ_L)/d`, whose potential
//!   `½ (k_arb/d²)(δ_R − δ_L)²` adds `(k_arb/d²) h hᵀ` to K with `h = g_R − g_L`.
//!
//! Nothing is hand-expanded: every model in this crate is a list of these elements
//! ([`assembly`] turns them into matrices).

pub mod assembly;

use std::borrow::Cow;

use nalgebra::DVector;

use crate::error::{non_negative, positive, RideError};

pub use assembly::StateSpace;

/// The most coordinates one point moves with: a rigid body's heave, pitch and roll, and one
/// more.
pub const MAX_POINT_TERMS: usize = 4;

/// A point of the mechanism: its vertical displacement is `Σ coef · q[index]`. (Its terms
/// inline, not on the heap: a design's mechanism is built per evaluation.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// `(coordinate index, coefficient)` pairs, the first `len` used; the coefficient is a
    /// lever arm in m for a rotation coordinate and 1 for a translation.
    terms: [(usize, f64); MAX_POINT_TERMS],
    len: usize,
}

impl Point {
    /// The point of the given terms (at most [`MAX_POINT_TERMS`]).
    pub fn new(terms: &[(usize, f64)]) -> Result<Self, RideError> {
        if terms.len() > MAX_POINT_TERMS {
            return Err(RideError::InvalidModel(format!(
                "a point of {} terms: at most {MAX_POINT_TERMS}",
                terms.len()
            )));
        }
        let mut p = Self { terms: [(0, 0.0); MAX_POINT_TERMS], len: terms.len() };
        p.terms[..terms.len()].copy_from_slice(terms);
        Ok(p)
    }

    /// `(coordinate index, coefficient)` of each term.
    pub fn terms(&self) -> &[(usize, f64)] {
        &self.terms[..self.len]
    }

    /// The point that moves with coordinate `index` alone.
    pub fn coordinate(index: usize) -> Self {
        let mut terms = [(0, 0.0); MAX_POINT_TERMS];
        terms[0] = (index, 1.0);
        Self { terms, len: 1 }
    }

    /// A point of a rigid body with heave `z`, pitch `θ` and roll `φ` coordinates at
    /// longitudinal offset `l` and lateral offset `s` (m): `u = z + l·θ + s·φ`.
    pub fn on_body(heave: usize, pitch: usize, roll: usize, l: f64, s: f64) -> Self {
        Self { terms: [(heave, 1.0), (pitch, l), (roll, s), (0, 0.0)], len: 3 }
    }

    /// A point of a rigid body in the pitch plane: `u = z + l·θ`.
    pub fn on_beam(heave: usize, pitch: usize, l: f64) -> Self {
        Self { terms: [(heave, 1.0), (pitch, l), (0, 0.0), (0, 0.0)], len: 2 }
    }

    /// The point's displacement as a row vector over `n` coordinates.
    pub fn row(&self, n: usize) -> DVector<f64> {
        let mut g = DVector::zeros(n);
        self.add_into(g.as_mut_slice(), 1.0);
        g
    }

    /// Adds `sign ×` the point's row to `g`.
    fn add_into(&self, g: &mut [f64], sign: f64) {
        for &(i, c) in self.terms() {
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

/// An inerter between two points: the force `b·(ü_upper − ü_lower)`, equal and opposite on
/// them, adds `b g gᵀ` to M (g the points' relative row, as for a spring–damper).
#[derive(Debug, Clone, PartialEq)]
pub struct Inerter {
    /// Name used in error messages.
    pub name: Cow<'static, str>,
    /// The upper point (e.g. the body attachment).
    pub upper: Point,
    /// The lower point (e.g. the wheel).
    pub lower: Point,
    /// Inertance b, kg.
    pub inertance: f64,
}

/// An anti-roll bar across an axle: a torsion spring twisted by the difference of the
/// deflections of two spring–dampers (its right and left strut), `(δ_R − δ_L)/d` rad. It
/// adds `(k_arb/d²) h hᵀ` to K, `h = g_R − g_L`.
#[derive(Debug, Clone, PartialEq)]
pub struct AntiRollBar {
    /// Name used in error messages.
    pub name: Cow<'static, str>,
    /// Index (in [`Mechanism::springs`]) of the right strut.
    pub right: usize,
    /// Index of the left strut.
    pub left: usize,
    /// Roll stiffness k_arb, N·m/rad.
    pub roll_stiffness: f64,
    /// Lateral distance d between the two struts, m.
    pub track: f64,
}

/// A linear mechanism: coordinates and the elements between them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mechanism {
    /// The generalised coordinates, in order.
    pub coordinates: Vec<Coordinate>,
    /// Spring–damper elements between points.
    pub springs: Vec<SpringDamper>,
    /// Tyres between coordinates and road inputs.
    pub tyres: Vec<Tyre>,
    /// Inerters between points (none: M is diagonal).
    pub inerters: Vec<Inerter>,
    /// Anti-roll bars between pairs of springs' deflections.
    pub bars: Vec<AntiRollBar>,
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

    /// Checks every inertia, stiffness, damping and inertance and every point index.
    pub fn validate(&self) -> Result<(), RideError> {
        let n = self.dof();
        // Names are formatted only on failure: validation runs once per evaluated design.
        for c in &self.coordinates {
            if !(c.inertia.is_finite() && c.inertia > 0.0) {
                positive(&format!("inertia of {}", c.name), c.inertia)?;
            }
        }
        let bad = |v: f64| !(v.is_finite() && v >= 0.0);
        let points = |name: &str, points: [&Point; 2]| {
            for &(i, c) in points.into_iter().flat_map(|p| p.terms()) {
                if i >= n || !c.is_finite() {
                    return Err(RideError::InvalidModel(format!(
                        "{name} refers to coordinate {i} with coefficient {c}"
                    )));
                }
            }
            Ok(())
        };
        for s in &self.springs {
            if bad(s.stiffness) || bad(s.damping) {
                non_negative(&format!("stiffness of {}", s.name), s.stiffness)?;
                non_negative(&format!("damping of {}", s.name), s.damping)?;
            }
            points(&s.name, [&s.upper, &s.lower])?;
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
        for i in &self.inerters {
            if bad(i.inertance) {
                non_negative(&format!("inertance of {}", i.name), i.inertance)?;
            }
            points(&i.name, [&i.upper, &i.lower])?;
        }
        for b in &self.bars {
            if bad(b.roll_stiffness) {
                non_negative(&format!("roll stiffness of {}", b.name), b.roll_stiffness)?;
            }
            if !(b.track.is_finite() && b.track > 0.0) {
                positive(&format!("track of {}", b.name), b.track)?;
            }
            let springs = self.springs.len();
            if b.right >= springs || b.left >= springs || b.right == b.left {
                return Err(RideError::InvalidModel(format!(
                    "{} joins springs {} and {} of {springs}",
                    b.name, b.right, b.left
                )));
            }
        }
        Ok(())
    }

    /// Whether M is diagonal: no inerter with a non-zero inertance.
    pub fn has_diagonal_mass(&self) -> bool {
        self.inerters.iter().all(|i| i.inertance == 0.0)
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
        relative_row(&self.upper, &self.lower, g);
    }

    /// `f` of the deflection row over `n` coordinates, the row on the stack for the models
    /// of this crate (up to 16 coordinates), on the heap beyond: for work done per design.
    pub(crate) fn with_deflection<R>(&self, n: usize, f: impl FnOnce(&[f64]) -> R) -> R {
        with_row(n, |g| self.deflection_into(g), f)
    }
}

impl Inerter {
    /// Writes the relative row g (upper minus lower point) into `g`.
    pub fn row_into(&self, g: &mut [f64]) {
        relative_row(&self.upper, &self.lower, g);
    }
}

impl AntiRollBar {
    /// Its rate on the deflection difference, `k_arb/d²` (N/m).
    pub fn rate(&self) -> f64 {
        self.roll_stiffness / (self.track * self.track)
    }

    /// Writes `h = g_R − g_L` (the right strut's deflection row minus the left's) into `h`.
    pub fn row_into(&self, springs: &[SpringDamper], h: &mut [f64]) {
        springs[self.right].deflection_into(h);
        let (upper, lower) = (&springs[self.left].upper, &springs[self.left].lower);
        upper.add_into(h, -1.0);
        lower.add_into(h, 1.0);
    }
}

/// `g = upper − lower` into `g`.
fn relative_row(upper: &Point, lower: &Point, g: &mut [f64]) {
    g.fill(0.0);
    upper.add_into(g, 1.0);
    lower.add_into(g, -1.0);
}

/// `f` of a row over `n` coordinates written by `fill`: on the stack up to 16 coordinates.
pub(crate) fn with_row<R>(
    n: usize,
    fill: impl FnOnce(&mut [f64]),
    f: impl FnOnce(&[f64]) -> R,
) -> R {
    let (mut stack, mut heap) = ([0.0; 16], Vec::new());
    let g: &mut [f64] = if n <= stack.len() {
        &mut stack[..n]
    } else {
        heap.resize(n, 0.0);
        &mut heap
    };
    fill(g);
    f(g)
}

#[cfg(test)]
mod tests;
