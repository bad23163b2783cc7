//! Frequency response of a mechanism's outputs to its road inputs, exact at every
//! frequency: `H(jω)` from one complex LDLᵀ factorisation of the dynamic stiffness
//! `Z(jω) = K − ω²M + jωC` per frequency.
//!
//! Z is complex symmetric and, for a vehicle, sparse: each wheel and the seat couple only to
//! the body. Such *leaves* (coordinates coupled to no other leaf, found once from the
//! pattern of K and C) are condensed onto the *core* by one rank-one update each, the core
//! is solved densely, and the leaves follow: the full car's eight coordinates cost five
//! scalar condensations and a 3 × 3 body solve per frequency, not a dense 8 × 8 one. A
//! pivot that is tiny for its size, or a core of more than three coordinates, falls back to a
//! dense LU with partial pivoting.
//!
//! Each output is written as `P(jω)·z`: a polynomial of degree two in jω times a real
//! combination `z` of coordinates and road inputs (an acceleration is `(jω)²·q_j`, a tyre
//! force `(k_t + c_t·jω)·(r − q)`), which is exact and needs no matrix A. Its power under
//! two partially coherent inputs is then `|P|²` times a quadratic form of the two `z`.

use num_complex::Complex64;

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::outputs::Output;
use crate::spectral::lanes::Lanes;
use crate::spectral::output_form::OutputForm;

/// The largest core solved by the condensed LDLᵀ (the full car's body has three
/// coordinates, the half car's two); a larger core is solved by the dense fallback.
pub(super) const MAX_CORE: usize = 3;

/// The frequency response of the full car's fifteen ride outputs to its four wheels.
pub type FullCarResponse = FrequencyResponse<8, { crate::outputs::RIDE_OUTPUTS }, 4>;

/// The frequency response of `O` outputs of a mechanism with `N` coordinates to its `W`
/// road inputs.
#[derive(Debug, Clone)]
pub struct FrequencyResponse<const N: usize, const O: usize, const W: usize> {
    /// M's diagonal, M, K and C in solve order: the leaves first, then the core.
    pub(super) m: [f64; N],
    pub(super) mm: [[f64; N]; N],
    pub(super) k: [[f64; N]; N],
    pub(super) c: [[f64; N]; N],
    /// `perm[p]` is the coordinate at position p.
    perm: [usize; N],
    /// Positions `0..leaves` are leaves: coordinates coupled to no other leaf.
    pub(super) leaves: usize,
    /// Per leaf, its coupling to the core as `(β + jωγ − ω²μ)·g`: `g` per core coordinate
    /// (zero past the core: dense, so that the condensation runs unrolled) and `(β, γ, μ)`.
    /// A leaf hangs on the core by elements of one geometry (a spring, a damper and an
    /// inerter at one point), so that its condensation is a rank-one update by a real `g gᵀ`.
    pub(super) link_g: [[f64; MAX_CORE]; N],
    /// Per leaf, `−g gᵀ` (its condensation's pattern, formed once).
    pub(super) link_gg: [[[f64; MAX_CORE]; MAX_CORE]; N],
    pub(super) link_scale: [(f64, f64, f64); N],
    /// Whether M is diagonal and no leaf's coupling has an inertance (μ = 0).
    pub(super) plain: bool,
    /// Per road input, its tyre's coordinate (position), stiffness and damping: the road
    /// force `(k_t + jω c_t) r`.
    pub(super) road: [(usize, f64, f64); W],
    outputs: [OutputForm; O],
    /// The distinct polynomials `P(jω)` of the outputs (outputs of one kind share theirs),
    /// and each output's.
    factors: [[f64; 3]; O],
    kind: [usize; O],
}

impl<const N: usize, const O: usize, const W: usize> FrequencyResponse<N, O, W> {
    /// Prepares the mechanism and its outputs; the sizes must match.
    pub fn new(mech: &Mechanism, outputs: &[Output; O]) -> Result<Self, RideError> {
        mech.validate()?;
        if mech.dof() != N || mech.roads() != W || mech.tyres.len() != W {
            return Err(RideError::InvalidModel(format!(
                "a mechanism of {} coordinates, {} roads and {} tyres for a response of {N} and {W}",
                mech.dof(),
                mech.roads(),
                mech.tyres.len()
            )));
        }
        let (mut k0, mut c0, mut m0) = ([[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N]);
        mech.assemble_stiffness_damping_into(k0.as_flattened_mut(), c0.as_flattened_mut());
        mech.mass_into(m0.as_flattened_mut());
        let coupled = |i: usize, j: usize| {
            let any = |x: &[[f64; N]; N]| x[j][i] != 0.0 || x[i][j] != 0.0;
            i != j && (any(&k0) || any(&c0) || any(&m0))
        };
        // Leaves, fewest couplings first, each coupled to no leaf chosen before it and to
        // the rest by elements of one geometry.
        let degree: [usize; N] = std::array::from_fn(|i| (0..N).filter(|&j| coupled(i, j)).count());
        // Of two candidates as coupled, the lighter first: a light coordinate (a wheel) on a
        // heavy one (the body) is the leaf whose own frequency, and the core's with it
        // condensed, are near the true modes (the quarter car's body as the leaf put both
        // peak estimates 20 % off).
        let mut by_degree: [usize; N] = std::array::from_fn(|i| i);
        by_degree.sort_by(|&i, &j| {
            (degree[i], m0[i][i], i).partial_cmp(&(degree[j], m0[j][j], j)).expect("finite masses")
        });
        let geometry: [Option<Link<N>>; N] =
            std::array::from_fn(|i| one_geometry(&k0[i], &c0[i], &m0[i], i));
        let mut is_leaf = [false; N];
        for &i in &by_degree {
            if geometry[i].is_some() && (0..N).all(|j| !(is_leaf[j] && coupled(i, j))) {
                is_leaf[i] = true;
            }
        }
        if is_leaf.iter().all(|l| *l) {
            // Uncoupled coordinates: keep the last as the core.
            is_leaf[N - 1] = false;
        }
        let mut perm = [0usize; N];
        let order = (0..N).filter(|&i| is_leaf[i]).chain((0..N).filter(|&i| !is_leaf[i]));
        for (p, i) in perm.iter_mut().zip(order) {
            *p = i;
        }
        let leaves = is_leaf.iter().filter(|l| **l).count();
        let mut pos = [0usize; N];
        for (p, &i) in perm.iter().enumerate() {
            pos[i] = p;
        }
        let (mut m, mut mm, mut k, mut c) = ([0.0; N], [[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N]);
        for p in 0..N {
            m[p] = m0[perm[p]][perm[p]];
            for q in 0..N {
                mm[q][p] = m0[perm[q]][perm[p]];
                k[q][p] = k0[perm[q]][perm[p]];
                c[q][p] = c0[perm[q]][perm[p]];
            }
        }
        let (mut link_g, mut link_scale) = ([[0.0; MAX_CORE]; N], [(0.0, 0.0, 0.0); N]);
        if N - leaves <= MAX_CORE {
            for l in 0..leaves {
                let (scale, g) = geometry[perm[l]].expect("chosen so");
                link_scale[l] = scale;
                for q in leaves..N {
                    link_g[l][q - leaves] = g[perm[q]];
                }
            }
        }
        let link_gg = link_g.map(|g| g.map(|ga| g.map(|gb| -(ga * gb))));
        let mut road = [(0, 0.0, 0.0); W];
        for t in &mech.tyres {
            road[t.road] = (pos[t.wheel], t.stiffness, t.damping);
        }
        let mut terms = [OutputForm::NONE; O];
        for (t, &o) in terms.iter_mut().zip(outputs) {
            *t = OutputForm::new(o, mech)?;
            for term in &mut t.q[..t.nq] {
                term.0 = pos[term.0];
            }
        }
        let (mut factors, mut kinds, mut kind) = ([[0.0; 3]; O], 0, [0; O]);
        for (t, kind) in terms.iter().zip(&mut kind) {
            let p = t.polynomial();
            *kind = match factors[..kinds].iter().position(|f| *f == p) {
                Some(i) => i,
                None => {
                    factors[kinds] = p;
                    kinds += 1;
                    kinds - 1
                }
            };
        }
        let plain = (0..N).all(|j| (0..N).all(|i| i == j || mm[j][i] == 0.0))
            && link_scale.iter().all(|s| s.2 == 0.0);
        Ok(Self {
            plain,
            m,
            mm,
            k,
            c,
            perm,
            leaves,
            link_g,
            link_gg,
            link_scale,
            road,
            outputs: terms,
            factors,
            kind,
        })
    }

    /// `H(jω)`: per output, its response to a unit harmonic input at each road input.
    #[inline(always)]
    pub fn at(&self, omega: f64) -> [[Complex64; W]; O] {
        let unit: [[Complex64; W]; W] = std::array::from_fn(|i| {
            std::array::from_fn(|j| Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0))
        });
        self.combined(omega, &unit)
    }

    /// The responses to `P` combined inputs: combination p drives road input w with the
    /// complex amplitude `inputs[p][w]` (e.g. one track under a front and a delayed rear
    /// wheel). Costs P solves, not W.
    #[inline(always)]
    pub fn combined<const P: usize>(
        &self,
        omega: f64,
        inputs: &[[Complex64; W]; P],
    ) -> [[Complex64; P]; O] {
        let lanes = inputs.map(|i| i.map(|c| Lanes::new([c.re], [c.im])));
        self.combined_lanes(&[omega], &lanes).map(|o| o.map(|c| Complex64::new(c.re[0], c.im[0])))
    }

    /// [`FrequencyResponse::combined`] at `L` frequencies at once, lane by lane (compiled
    /// for AVX2 and FMA where the CPU has them: four frequencies per register, the same bits).
    pub fn combined_lanes<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
    ) -> [[Lanes<L>; P]; O] {
        #[cfg(target_arch = "x86_64")]
        if crate::spectral::lanes::has_avx2_fma() {
            // SAFETY: the CPU supports AVX2 and FMA, checked just above.
            return unsafe { self.combined_lanes_avx2(omega, inputs) };
        }
        self.combined_lanes_inline(omega, inputs)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn combined_lanes_avx2<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
    ) -> [[Lanes<L>; P]; O] {
        self.combined_lanes_inline(omega, inputs)
    }

    /// [`FrequencyResponse::combined_lanes`] inlined into the caller, for a caller that is
    /// itself compiled for the vector unit (and uses the responses there, uncopied).
    #[inline(always)]
    pub(crate) fn combined_lanes_inline<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
    ) -> [[Lanes<L>; P]; O] {
        let mut q = [[Lanes::ZERO; N]; P];
        self.coordinates_at(omega, inputs, &mut q);
        let mut h = [[Lanes::ZERO; P]; O];
        for (ho, t) in h.iter_mut().zip(&self.outputs) {
            let factor = t.factor(omega);
            for p in 0..P {
                ho[p] = t.combination(&q[p], &inputs[p]) * factor;
            }
        }
        h
    }

    /// Per output, its PSD `G·(|y₁|² + |y₂|² + 2γ·Re(y₁ ȳ₂))` under two inputs of PSD G
    /// and coherence γ (per lane), each a combination of the road inputs as in
    /// [`FrequencyResponse::combined`]: `|P(jω)|²` times that form of the two `z`, with no
    /// complex product per output. Inlined into a caller compiled for the vector unit.
    #[inline(always)]
    pub(crate) fn coherent_psd_lanes_inline<const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; 2],
        gamma: &[f64; L],
        psd: &[f64; L],
    ) -> [[f64; L]; O] {
        let mut q = [[Lanes::ZERO; N]; 2];
        self.coordinates_at(omega, inputs, &mut q);
        // (Every entry is written below. Filled with NaN, not zero: a zero fill of this size
        // is a call to memset per four frequencies, a NaN fill a few vector stores.)
        let mut out = [[f64::NAN; L]; O];
        // |P|² once per run of outputs of one kind (outputs of one kind share their
        // polynomial).
        let (mut kind, mut pw) = (usize::MAX, [0.0; L]);
        for ((o, t), &k) in out.iter_mut().zip(&self.outputs).zip(&self.kind) {
            if k != kind {
                (kind, pw) = (k, OutputForm::factor_of(&self.factors[k], omega).norm_sqr());
            }
            let [a, b] = t.combination_pair(&q, inputs);
            let (a2, b2, x) = (a.norm_sqr(), b.norm_sqr(), a.dot_conj_re(&b));
            for l in 0..L {
                o[l] = psd[l] * (pw[l] * (a2[l] + b2[l] + 2.0 * gamma[l] * x[l]));
            }
        }
        out
    }

    /// Per output, its PSD under `P` tracks of PSD G (per lane): on one track
    /// (`P = 1`, its wheels' inputs combined in `inputs[0]`) `G·|y|²`, on two that of
    /// [`FrequencyResponse::coherent_psd_lanes_inline`] with coherence γ. Inlined into a
    /// caller compiled for the vector unit.
    #[inline(always)]
    pub(crate) fn track_psd_lanes_inline<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
        gamma: &[f64; L],
        psd: &[f64; L],
    ) -> [[f64; L]; O] {
        if let Ok(two) = <&[[Lanes<L>; W]; 2]>::try_from(&inputs[..]) {
            return self.coherent_psd_lanes_inline(omega, two, gamma, psd);
        }
        assert_eq!(P, 1, "one track or two");
        let one = <&[[Lanes<L>; W]; 1]>::try_from(&inputs[..]).expect("one track");
        let mut q = [[Lanes::ZERO; N]; 1];
        self.coordinates_at(omega, one, &mut q);
        let mut out = [[f64::NAN; L]; O];
        let (mut kind, mut pw) = (usize::MAX, [0.0; L]);
        for ((o, t), &k) in out.iter_mut().zip(&self.outputs).zip(&self.kind) {
            if k != kind {
                (kind, pw) = (k, OutputForm::factor_of(&self.factors[k], omega).norm_sqr());
            }
            let a2 = t.combination(&q[0], &one[0]).norm_sqr();
            for l in 0..L {
                o[l] = psd[l] * (pw[l] * a2[l]);
            }
        }
        out
    }

    /// The coordinates in solve order, and how many of them (the first) are leaves.
    pub fn solve_order(&self) -> ([usize; N], usize) {
        (self.perm, self.leaves)
    }

    /// The stiffness matrix K in coordinate order (as assembled, not solve order), by
    /// columns.
    pub(crate) fn stiffness(&self) -> [[f64; N]; N] {
        let mut pos = [0usize; N];
        for (p, &i) in self.perm.iter().enumerate() {
            pos[i] = p;
        }
        // `k[q][p]` is K's entry of the coordinates at positions p and q.
        std::array::from_fn(|j| std::array::from_fn(|i| self.k[pos[j]][pos[i]]))
    }
}

/// A coordinate's coupling to the others, `(β + jωγ − ω²μ)·g`: `((β, γ, μ), g)`.
type Link<const N: usize> = ((f64, f64, f64), [f64; N]);

/// Whether coordinate `i`, of stiffness, damping and mass rows `k`, `c` and `m`, is coupled
/// to the others by elements of one geometry: its off-diagonal couplings
/// `(β + jωγ − ω²μ)·g` for one real `g` (to rounding). Gives `(β, γ, μ)` and `g` (zero at
/// `i`), `g` the stiffness row where there is one, else the damping row, else the mass row.
fn one_geometry<const N: usize>(
    k: &[f64; N],
    c: &[f64; N],
    m: &[f64; N],
    i: usize,
) -> Option<Link<N>> {
    let off = |row: &[f64; N]| {
        let mut g = *row;
        g[i] = 0.0;
        g
    };
    let (gk, gc, gm) = (off(k), off(c), off(m));
    let largest = |g: &[f64; N]| (0..N).max_by(|&a, &b| g[a].abs().total_cmp(&g[b].abs()));
    // `row = ratio · g` entry by entry, to rounding.
    let proportional = |row: &[f64; N], ratio: f64, g: &[f64; N]| {
        (0..N).all(|j| {
            let expected = ratio * g[j];
            (row[j] - expected).abs() <= 1e-12 * (row[j].abs() + expected.abs())
        })
    };
    let r = largest(&gk)?;
    if gk[r] == 0.0 {
        // Coupled by dampers and inerters alone (or not at all): (jωγ − ω²μ)·g.
        let r = largest(&gc)?;
        if gc[r] == 0.0 && gm.iter().any(|v| *v != 0.0) {
            return Some(((0.0, 0.0, 1.0), gm));
        }
        let mu = if gc[r] == 0.0 { 0.0 } else { gm[r] / gc[r] };
        return proportional(&gm, mu, &gc).then_some(((0.0, 1.0, mu), gc));
    }
    let gamma = gc[r] / gk[r];
    if gm.iter().all(|v| *v == 0.0) {
        // (No inertance: μ = 0, its test trivial.)
        return proportional(&gc, gamma, &gk).then_some(((1.0, gamma, 0.0), gk));
    }
    let mu = gm[r] / gk[r];
    (proportional(&gc, gamma, &gk) && proportional(&gm, mu, &gk)).then_some(((1.0, gamma, mu), gk))
}
