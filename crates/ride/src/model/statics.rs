//! The static equilibrium of a model under gravity (SPEC §9, §10): `K q_s = −g·w` with `w`
//! the masses on the translational coordinates (m_s on z, m1… on the wheels, m_p on the
//! seat; zero on pitch and roll) — the masses, not M, which with inerters also holds
//! inertance that gravity does not act on. Every coordinate of the dynamic model is measured
//! from this equilibrium. It gives each wheel's static tyre load `F_s,i = −k_t z_{s,i}`
//! (N, the tyre's compression force, > 0 for a car standing on its wheels) and static strut
//! deflection `δ_s,i = u_{s,i} − z_{s,i}` (m, negative: compressed).
//!
//! K is assembled and factored on the stack at the family's size (at most 8 × 8): the
//! stochastic evaluation solves it once per design for the lift-off probability.

use nalgebra::{SMatrix, SVector};

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::evaluate::by_family;
use crate::model::{Family, Model, MAX_WHEELS};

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

/// The equilibrium coordinates `q_s` of a mechanism of `N` coordinates of family `f`.
pub(crate) fn static_coordinates<const N: usize>(
    mech: &Mechanism,
    f: Family,
) -> Result<SVector<f64, N>, RideError> {
    debug_assert_eq!(mech.dof(), N);
    let mut k = SMatrix::<f64, N, N>::zeros();
    mech.stiffness_into(k.as_mut_slice());
    // Gravity on the masses of the translational coordinates only.
    let rotations = f.has_pitch() as usize + f.has_roll() as usize;
    let load = SVector::<f64, N>::from_fn(|i, _| {
        if i == 0 || i > rotations {
            -GRAVITY * mech.coordinates[i].inertia
        } else {
            0.0
        }
    });
    let chol = k.cholesky().ok_or_else(|| {
        RideError::InvalidModel("the stiffness matrix is not positive definite".into())
    })?;
    Ok(chol.solve(&load))
}

/// Each wheel's static tyre load `F_s,i = −k_t,i z_{s,i}` (N; wheels beyond the family's
/// are 0).
pub(crate) fn static_tyre_loads<const N: usize>(
    mech: &Mechanism,
    f: Family,
) -> Result<[f64; MAX_WHEELS], RideError> {
    let q = static_coordinates::<N>(mech, f)?;
    let mut loads = [0.0; MAX_WHEELS];
    for (load, t) in loads.iter_mut().zip(&mech.tyres) {
        *load = -t.stiffness * q[t.wheel];
    }
    Ok(loads)
}

impl Model {
    /// The static equilibrium under gravity [`GRAVITY`].
    pub fn statics(&self) -> Result<Statics, RideError> {
        self.validate()?;
        let mech = self.mechanism();
        mech.validate()?;
        fn run<const N: usize, const S: usize, const O: usize, const W: usize>(
            f: Family,
            mech: &Mechanism,
        ) -> Result<Statics, RideError> {
            let q = static_coordinates::<N>(mech, f)?;
            let wheels = f.wheels();
            let tyre_loads =
                mech.tyres[..wheels].iter().map(|t| -t.stiffness * q[t.wheel]).collect();
            let strut_deflections = mech.springs[..wheels]
                .iter()
                .map(|s| s.with_deflection(N, |g| g.iter().zip(q.iter()).map(|(g, q)| g * q).sum()))
                .collect();
            Ok(Statics {
                family: f,
                coordinates: q.iter().copied().collect(),
                tyre_loads,
                strut_deflections,
            })
        }
        let f = self.family;
        by_family!(f, run(f, &mech))
    }
}
