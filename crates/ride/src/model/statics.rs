//! The static equilibrium of a model under gravity (SPEC §9, §10): `K q_s = −g·w` with `w`
//! the masses on the translational coordinates (m_s on z, m1… on the wheels, m_p on the
//! seat; zero on pitch and roll) — the masses, not M, which with inerters also holds
//! inertance that gravity does not act on. Every coordinate of the dynamic model is measured
//! from this equilibrium. It gives each wheel's static tyre load `F_s,i = −k_t z_{s,i}`
//! (N, the tyre's compression force, > 0 for a car standing on its wheels) and static strut
//! deflection `δ_s,i = u_{s,i} − z_{s,i}` (m, negative: compressed).
//!
//! K is factored (Cholesky) on the stack at the family's size (at most 8 × 8): the
//! stochastic evaluation solves it once per design for the lift-off probability, with the K
//! its frequency response has assembled.

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::evaluate::by_family;
use crate::model::{Family, Model, MAX_WHEELS};
use crate::sim::mass::{cholesky, cholesky_solve};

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
) -> Result<[f64; N], RideError> {
    debug_assert_eq!(mech.dof(), N);
    let mut k = [[0.0; N]; N];
    mech.stiffness_into(k.as_flattened_mut());
    solve(&k, mech, f)
}

/// `K q_s = −g·w` for the stiffness matrix `k` (by columns) of a mechanism of family `f`.
fn solve<const N: usize>(
    k: &[[f64; N]; N],
    mech: &Mechanism,
    f: Family,
) -> Result<[f64; N], RideError> {
    // Gravity on the masses of the translational coordinates only.
    let rotations = f.has_pitch() as usize + f.has_roll() as usize;
    let load = std::array::from_fn(|i| {
        if i == 0 || i > rotations {
            -GRAVITY * mech.coordinates[i].inertia
        } else {
            0.0
        }
    });
    cholesky(k).map(|l| cholesky_solve(&l, &load)).ok_or_else(|| {
        RideError::InvalidModel("the stiffness matrix is not positive definite".into())
    })
}

/// Each wheel's static tyre load `F_s,i = −k_t,i z_{s,i}` (N; wheels beyond the family's
/// are 0), from the mechanism's stiffness matrix `k` (by columns) when it is at hand
/// already (the frequency response's), else assembled.
pub(crate) fn static_tyre_loads<const N: usize>(
    mech: &Mechanism,
    f: Family,
    k: Option<&[[f64; N]; N]>,
) -> Result<[f64; MAX_WHEELS], RideError> {
    let q = match k {
        Some(k) => solve(k, mech, f)?,
        None => static_coordinates::<N>(mech, f)?,
    };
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
                .map(|s| s.with_deflection(N, |g| g.iter().zip(&q).map(|(g, q)| g * q).sum()))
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
