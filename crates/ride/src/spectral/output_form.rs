//! A ride output in the form the frequency response evaluates it: `P(jω)·z`, a polynomial
//! of degree two in jω times a real combination `z` of coordinates and road inputs.

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::outputs::Output;
use crate::spectral::lanes::Lanes;

/// Most coordinates in one output (a deflection between two body points has up to six).
const MAX_TERMS: usize = 8;

/// An output `P(jω)·z`, `P(jω) = p₀ + p₁·jω + p₂·(jω)²`, `z = Σ c_i q_i + d·r_w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct OutputForm {
    /// Coordinate (index; solve order once prepared) and coefficient of each term of `z`.
    pub(crate) q: [(usize, f64); MAX_TERMS],
    pub(crate) nq: usize,
    /// The road input in `z`, if any, and its coefficient.
    r: Option<(usize, f64)>,
    /// `p₀, p₁, p₂`.
    p: [f64; 3],
}

impl OutputForm {
    /// No output (zero): the value an array of them starts from.
    pub(crate) const NONE: Self = Self { q: [(0, 0.0); MAX_TERMS], nq: 0, r: None, p: [0.0; 3] };

    pub(crate) fn new(o: Output, mech: &Mechanism) -> Result<Self, RideError> {
        let single = |j: usize, p: [f64; 3]| {
            let mut q = [(0, 0.0); MAX_TERMS];
            q[0] = (j, 1.0);
            Self { q, nq: 1, r: None, p }
        };
        Ok(match o {
            Output::Acceleration(j) => single(j, [0.0, 0.0, 1.0]),
            Output::Velocity(j) => single(j, [0.0, 1.0, 0.0]),
            Output::Displacement(j) => single(j, [1.0, 0.0, 0.0]),
            Output::Deflection(s) => mech.springs[s].with_deflection(mech.dof(), |g| {
                let mut t = Self { p: [1.0, 0.0, 0.0], ..Self::NONE };
                for (j, &v) in g.iter().enumerate().filter(|(_, v)| **v != 0.0) {
                    if t.nq == MAX_TERMS {
                        return Err(RideError::InvalidModel(format!(
                            "output {o:?} has more than {MAX_TERMS} terms"
                        )));
                    }
                    t.q[t.nq] = (j, v);
                    t.nq += 1;
                }
                Ok(t)
            })?,
            Output::TyreForce(k) => {
                let tyre = &mech.tyres[k];
                let mut t = single(tyre.wheel, [tyre.stiffness, tyre.damping, 0.0]);
                t.q[0].1 = -1.0;
                t.r = Some((tyre.road, 1.0));
                t
            }
        })
    }

    /// `P(jω)` per lane.
    #[inline(always)]
    pub(crate) fn factor<const L: usize>(&self, omega: &[f64; L]) -> Lanes<L> {
        Self::factor_of(&self.p, omega)
    }

    /// The coefficients `p₀, p₁, p₂` of `P(jω)`: outputs of one kind share them.
    pub(crate) fn polynomial(&self) -> [f64; 3] {
        self.p
    }

    /// `P(jω)` per lane, of the coefficients `p`.
    #[inline(always)]
    pub(crate) fn factor_of<const L: usize>(p: &[f64; 3], omega: &[f64; L]) -> Lanes<L> {
        let [p0, p1, p2] = *p;
        Lanes::new(omega.map(|w| (-p2).mul_add(w * w, p0)), omega.map(|w| p1 * w))
    }

    /// `z` for two sets of coordinates and road inputs at once (one pass over the terms;
    /// each the same arithmetic as [`OutputForm::combination`]).
    #[inline(always)]
    pub(crate) fn combination_pair<const L: usize, const N: usize, const W: usize>(
        &self,
        q: &[[Lanes<L>; N]; 2],
        input: &[[Lanes<L>; W]; 2],
    ) -> [Lanes<L>; 2] {
        let mut z = [Lanes::ZERO; 2];
        for &(j, c) in &self.q[..self.nq] {
            z[0].add_scaled(&q[0][j], c);
            z[1].add_scaled(&q[1][j], c);
        }
        if let Some((w, d)) = self.r {
            z[0].add_scaled(&input[0][w], d);
            z[1].add_scaled(&input[1][w], d);
        }
        z
    }

    /// `z` from the coordinates (solve order) and the road inputs.
    #[inline(always)]
    pub(crate) fn combination<const L: usize, const N: usize, const W: usize>(
        &self,
        q: &[Lanes<L>; N],
        input: &[Lanes<L>; W],
    ) -> Lanes<L> {
        let mut z = Lanes::ZERO;
        for &(j, c) in &self.q[..self.nq] {
            z.add_scaled(&q[j], c);
        }
        if let Some((w, d)) = self.r {
            z.add_scaled(&input[w], d);
        }
        z
    }
}
