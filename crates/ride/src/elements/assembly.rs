//! The matrices of a [`Mechanism`]: M (the coordinates' masses on the diagonal plus
//! `b g gᵀ` per inerter), K (`k g gᵀ` per spring, `k_t` per tyre, `(k_arb/d²) h hᵀ` per
//! anti-roll bar) and C (`c g gᵀ` per damper, `c_t` per tyre), and the first-order form
//! `ẋ = A x + B_r r + B_v ṙ`, `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`, `B = [0; M⁻¹ F]`.

use nalgebra::{DMatrix, DVector};

use crate::elements::{with_row, Mechanism, SpringDamper, Tyre};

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

/// `out[j·n + i] += value·g_i·g_j` over the non-zero entries of `g` (zero entries would
/// add zeros, which leave every sum's bits as they are).
#[inline(always)]
fn add_outer<const V: usize>(out: &mut [&mut [f64]; V], values: [f64; V], g: &[f64]) {
    let n = g.len();
    for j in (0..n).filter(|&j| g[j] != 0.0) {
        for i in (0..n).filter(|&i| g[i] != 0.0) {
            for (m, value) in out.iter_mut().zip(values) {
                m[j * n + i] += value * g[i] * g[j];
            }
        }
    }
}

impl Mechanism {
    /// The mass matrix M into the column-major n × n `out` (added to what is there): each
    /// coordinate's inertia on the diagonal, then `b g gᵀ` per inerter.
    pub(crate) fn mass_into(&self, out: &mut [f64]) {
        let n = self.dof();
        for (i, c) in self.coordinates.iter().enumerate() {
            out[i * n + i] += c.inertia;
        }
        for e in self.inerters.iter().filter(|e| e.inertance != 0.0) {
            with_row(n, |g| e.row_into(g), |g| add_outer(&mut [&mut *out], [e.inertance], g));
        }
    }

    /// The mass matrix M, kg (and kg·m² for rotations).
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        let n = self.dof();
        let mut m = DMatrix::zeros(n, n);
        self.mass_into(m.as_mut_slice());
        m
    }

    /// The stiffness matrix K into `k` and the damping matrix C into `c` (column-major,
    /// added to what is there): every element's stiffness and damping, each element's
    /// deflection row found once; the anti-roll bars add to K only.
    pub(crate) fn assemble_stiffness_damping_into(&self, k: &mut [f64], c: &mut [f64]) {
        self.assemble_many_into(
            [k, c],
            |s| [s.stiffness, s.damping],
            |t| [t.stiffness, t.damping],
            [true, false],
        );
    }

    /// The stiffness matrix K into the column-major n × n `k` (added to what is there).
    pub(crate) fn stiffness_into(&self, k: &mut [f64]) {
        self.assemble_many_into([k], |s| [s.stiffness], |t| [t.stiffness], [true]);
    }

    /// Every element's `V` values into `V` matrices at once (column-major n × n, added to
    /// what is there): `value · g gᵀ` for each spring–damper, `value` on the wheel's diagonal
    /// for each tyre; the anti-roll bars' rates `h hᵀ` into the matrices marked in `bars`.
    fn assemble_many_into<const V: usize>(
        &self,
        mut out: [&mut [f64]; V],
        spring: impl Fn(&SpringDamper) -> [f64; V],
        tyre: impl Fn(&Tyre) -> [f64; V],
        bars: [bool; V],
    ) {
        let n = self.dof();
        for s in &self.springs {
            let values = spring(s);
            s.with_deflection(n, |g| add_outer(&mut out, values, g));
        }
        for t in &self.tyres {
            for (m, value) in out.iter_mut().zip(tyre(t)) {
                m[t.wheel * n + t.wheel] += value;
            }
        }
        for b in self.bars.iter().filter(|b| b.roll_stiffness != 0.0) {
            let rate = b.rate();
            let values = bars.map(|on| if on { rate } else { 0.0 });
            with_row(n, |h| b.row_into(&self.springs, h), |h| add_outer(&mut out, values, h));
        }
    }

    fn assemble(
        &self,
        spring: impl Fn(&SpringDamper) -> f64,
        tyre: impl Fn(&Tyre) -> f64,
        bars: bool,
    ) -> DMatrix<f64> {
        let n = self.dof();
        let mut m = DMatrix::zeros(n, n);
        self.assemble_many_into([m.as_mut_slice()], |s| [spring(s)], |t| [tyre(t)], [bars]);
        m
    }

    /// The stiffness matrix K, N/m (and N·m/rad for rotations).
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        self.assemble(|s| s.stiffness, |t| t.stiffness, true)
    }

    /// The damping matrix C, N·s/m.
    pub fn damping_matrix(&self) -> DMatrix<f64> {
        self.assemble(|s| s.damping, |t| t.damping, false)
    }

    /// The first-order state-space form; M must be positive (checked by
    /// [`validate`](Self::validate)).
    pub fn state_space(&self) -> StateSpace {
        self.state_space_with(&self.stiffness_matrix(), &self.damping_matrix())
    }

    /// The state-space form from already assembled K and C: with M diagonal by its
    /// reciprocals, otherwise by solves with the Cholesky factor of M.
    pub fn state_space_with(&self, k: &DMatrix<f64>, c: &DMatrix<f64>) -> StateSpace {
        let n = self.dof();
        let w = self.roads();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        let mut b_r = DMatrix::zeros(2 * n, w);
        let mut b_v = DMatrix::zeros(2 * n, w);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        if self.has_diagonal_mass() {
            let minv = DVector::from_iterator(n, self.coordinates.iter().map(|c| 1.0 / c.inertia));
            for i in 0..n {
                for j in 0..n {
                    a[(n + i, j)] = -minv[i] * k[(i, j)];
                    a[(n + i, n + j)] = -minv[i] * c[(i, j)];
                }
            }
            for t in &self.tyres {
                b_r[(n + t.wheel, t.road)] += minv[t.wheel] * t.stiffness;
                b_v[(n + t.wheel, t.road)] += minv[t.wheel] * t.damping;
            }
        } else {
            let chol = self
                .mass_matrix()
                .cholesky()
                .expect("M is positive definite: positive inertias plus b g gᵀ, b ≥ 0");
            let (mk, mc) = (chol.solve(k), chol.solve(c));
            let (mut fr, mut fv) = (DMatrix::zeros(n, w), DMatrix::zeros(n, w));
            for t in &self.tyres {
                fr[(t.wheel, t.road)] += t.stiffness;
                fv[(t.wheel, t.road)] += t.damping;
            }
            let (mr, mv) = (chol.solve(&fr), chol.solve(&fv));
            for i in 0..n {
                for j in 0..n {
                    a[(n + i, j)] = -mk[(i, j)];
                    a[(n + i, n + j)] = -mc[(i, j)];
                }
                for r in 0..w {
                    b_r[(n + i, r)] = mr[(i, r)];
                    b_v[(n + i, r)] = mv[(i, r)];
                }
            }
        }
        StateSpace { a, b_r, b_v }
    }
}
