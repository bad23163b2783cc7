//! Linear outputs of a state-space model: `y = c·x + d_r·r + d_v·ṙ`.
//!
//! Every ride quantity of SPEC §3 is such an output: an acceleration is a row of
//! `[A | B_r | B_v]`, a velocity picks a state, a suspension deflection is the element's
//! deflection row `gᵀ q`, and a tyre force is `k_t (r − z) + c_t (ṙ − ż)`.

use nalgebra::DVector;

use crate::elements::{Mechanism, StateSpace};

/// One linear output of the state and the road inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearOutput {
    /// Coefficients on the state x = [q; q̇].
    pub c: DVector<f64>,
    /// Coefficients on the road displacements r.
    pub d_r: DVector<f64>,
    /// Coefficients on the road velocities ṙ.
    pub d_v: DVector<f64>,
    /// `c'` with `y_h = c'·ė` for the homogeneous part (`ė = A e`), where it is known
    /// without inverting A: a velocity is a position entry of ė, an acceleration a velocity
    /// entry. Used for a second, tighter decay bound on fast outputs.
    pub rate: Option<DVector<f64>>,
}

impl LinearOutput {
    fn zeros(states: usize, roads: usize) -> Self {
        Self {
            c: DVector::zeros(states),
            d_r: DVector::zeros(roads),
            d_v: DVector::zeros(roads),
            rate: None,
        }
    }

    /// Acceleration q̈_j of coordinate `j`.
    pub fn acceleration(ss: &StateSpace, j: usize) -> Self {
        let n = ss.a.nrows() / 2;
        let mut rate = DVector::zeros(2 * n);
        rate[n + j] = 1.0;
        Self {
            c: ss.a.row(n + j).transpose(),
            d_r: ss.b_r.row(n + j).transpose(),
            d_v: ss.b_v.row(n + j).transpose(),
            rate: Some(rate),
        }
    }

    /// Velocity q̇_j of coordinate `j`.
    pub fn velocity(m: &Mechanism, j: usize) -> Self {
        let n = m.dof();
        let mut o = Self::zeros(2 * n, m.roads());
        o.c[n + j] = 1.0;
        let mut rate = DVector::zeros(2 * n);
        rate[j] = 1.0;
        o.rate = Some(rate);
        o
    }

    /// Displacement q_j of coordinate `j`.
    pub fn displacement(m: &Mechanism, j: usize) -> Self {
        let mut o = Self::zeros(2 * m.dof(), m.roads());
        o.c[j] = 1.0;
        o
    }

    /// Deflection (upper − lower) of spring–damper `s`.
    pub fn deflection(m: &Mechanism, s: usize) -> Self {
        let n = m.dof();
        let mut o = Self::zeros(2 * n, m.roads());
        o.c.rows_mut(0, n).copy_from(&m.springs[s].deflection_row(n));
        o
    }

    /// Dynamic force of tyre `t`: `k_t (r − z) + c_t (ṙ − ż)`, positive in compression.
    pub fn tyre_force(m: &Mechanism, t: usize) -> Self {
        let n = m.dof();
        let tyre = &m.tyres[t];
        let mut o = Self::zeros(2 * n, m.roads());
        o.c[tyre.wheel] = -tyre.stiffness;
        o.c[n + tyre.wheel] = -tyre.damping;
        o.d_r[tyre.road] = tyre.stiffness;
        o.d_v[tyre.road] = tyre.damping;
        o
    }

    /// The value at state `x` and road `r`, `ṙ`.
    pub fn eval(&self, x: &DVector<f64>, r: &[f64], rd: &[f64]) -> f64 {
        let mut y = self.c.dot(x);
        for i in 0..r.len() {
            y += self.d_r[i] * r[i] + self.d_v[i] * rd[i];
        }
        y
    }
}
