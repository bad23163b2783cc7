//! The static equilibrium of a model under gravity (SPEC §9, §10): `K q_s = −g·w` with `w`
//! the masses on the translational coordinates (m_s on z, m1… on the wheels, m_p on the
//! seat; zero on pitch and roll) — the masses, not M, which with inerters also holds
//! inertance that gravity does not act on. Every coordinate of the dynamic model is measured
//! from this equilibrium. It gives each wheel's static tyre load `F_s,i = −k_t z_{s,i}`
//! (N, the tyre's compression force, > 0 for a car standing on its wheels) and static strut
//! deflection `δ_s,i = u_{s,i} − z_{s,i}` (m, negative: compressed).

use nalgebra::{DMatrix, DVector};

use crate::error::RideError;
use crate::model::{Family, Model, Parameter, MAX_WHEELS};

/// Gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// A model's static equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Statics {
    /// The family.
    pub family: Family,
    /// The coordinates at equilibrium, m and rad, from where the springs are unloaded.
    pub coordinates: Vec<f64>,
    /// Static tyre load F_s,i per wheel, N.
    pub tyre_loads: Vec<f64>,
    /// Static strut deflection δ_s,i per wheel, m.
    pub strut_deflections: Vec<f64>,
}

impl Model {
    /// The static equilibrium under gravity [`GRAVITY`].
    pub fn statics(&self) -> Result<Statics, RideError> {
        self.validate()?;
        let mech = self.mechanism();
        mech.validate()?;
        let f = self.family;
        let n = f.dof();
        let k = mech.stiffness_matrix();
        let mut load = DVector::zeros(n);
        // Gravity on the masses of the translational coordinates only.
        let rotations = f.has_pitch() as usize + f.has_roll() as usize;
        for (i, c) in mech.coordinates.iter().enumerate() {
            if i == 0 || i > rotations {
                load[i] = -GRAVITY * c.inertia;
            }
        }
        let q = DMatrix::cholesky(k)
            .ok_or_else(|| {
                RideError::InvalidModel("the stiffness matrix is not positive definite".into())
            })?
            .solve(&load);
        let wheels = f.wheels();
        let kt = self.v(Parameter::TyreStiffness);
        let first = f.first_wheel();
        let tyre_loads = (0..wheels).map(|i| -kt * q[first + i]).collect();
        let strut_deflections =
            mech.springs[..wheels].iter().map(|s| s.deflection_row(n).dot(&q)).collect();
        debug_assert!(wheels <= MAX_WHEELS);
        Ok(Statics {
            family: f,
            coordinates: q.iter().copied().collect(),
            tyre_loads,
            strut_deflections,
        })
    }
}
