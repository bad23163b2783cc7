//! The frequency response's solve at each frequency, `Z(jω) = K − ω²M + jωC`: the leaves
//! condensed onto the core by a rank-one update each, a dense LDLᵀ of the core, the leaves back from it (the dense LU
//! of [`super::dense`] where a pivot is tiny for its size).

use crate::spectral::frf::{FrequencyResponse, MAX_CORE};
use crate::spectral::lanes::Lanes;

impl<const N: usize, const O: usize, const W: usize> FrequencyResponse<N, O, W> {
    /// The coordinates (solve order) for each combined input, into `out` (zero on entry):
    /// the leaves are condensed onto the core (a rank-one update each), the core is solved
    /// densely, and the leaves follow from it. (Written in place: returned, the 1 KB of
    /// coordinates were a call to memcpy per four frequencies.)
    #[inline(always)]
    pub(super) fn coordinates_at<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
        out: &mut [[Lanes<L>; N]; P],
    ) {
        // The vehicle's case, a core of three under the rest, with the leaf count a
        // constant: its loops unrolled, no branch on the core's size (the same arithmetic);
        // and without inerters M's off-diagonal zeros and the leaves' couplings β + jωγ
        // constants (the same bits as the general form with them zero, less work).
        let vehicle = N >= MAX_CORE && self.leaves == N - MAX_CORE;
        if vehicle && self.plain {
            self.coordinates_with::<P, L, true>(omega, inputs, out, N - MAX_CORE)
        } else if vehicle {
            self.coordinates_with::<P, L, false>(omega, inputs, out, N - MAX_CORE)
        } else {
            self.coordinates_with::<P, L, false>(omega, inputs, out, self.leaves)
        }
    }

    /// [`FrequencyResponse::coordinates_at`] with `nl` leaves (`self.leaves`); `PLAIN` if M
    /// is diagonal and no leaf's coupling has an inertance.
    #[inline(always)]
    fn coordinates_with<const P: usize, const L: usize, const PLAIN: bool>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
        out: &mut [[Lanes<L>; N]; P],
        nl: usize,
    ) {
        let w2: [f64; L] = omega.map(|w| w * w);
        let entry = |p: usize, q: usize| {
            let m = match PLAIN {
                true if p == q => self.m[p],
                true => 0.0,
                false => self.mm[q][p],
            };
            let mut z = Lanes::ZERO;
            for l in 0..L {
                z.re[l] = (-w2[l]).mul_add(m, self.k[q][p]);
                z.im[l] = omega[l] * self.c[q][p];
            }
            z
        };
        // Whether every pivot so far is large enough for its scale, per lane; tested once,
        // after the factorisation (a tiny pivot's inverse is discarded with the rest).
        let mut sound = [true; L];
        let mut check = |n: &[f64; L], scale: &[f64; L]| {
            for l in 0..L {
                sound[l] &= (n[l] > 1e-24 * scale[l]) & (n[l] > 0.0);
            }
        };
        let nc = N - nl;
        if nc > MAX_CORE {
            *out = self.dense_fallback(omega, inputs);
            return;
        }
        // A leaf's coupling to the core is `λ·g`, `λ = β − ω²μ + jωγ` (μ = 0 without an
        // inerter: then `β − ω²·0` is β to the bit).
        let lambda = |l: usize| {
            let (beta, gamma, mu) = self.link_scale[l];
            let re = if PLAIN { [beta; L] } else { w2.map(|w2| (-w2).mul_add(mu, beta)) };
            Lanes::new(re, omega.map(|w| w * gamma))
        };
        // The core block (upper triangle over core coordinates), padded to MAX_CORE with
        // an identity: fixed in size, so the loops below are unrolled and nothing N × N is
        // cleared per call. The padding only ever meets zeros and leaves the result's bits
        // as they are.
        let mut s = [[Lanes::ZERO; MAX_CORE]; MAX_CORE];
        let mut scale = [0.0f64; L];
        for a in 0..MAX_CORE {
            if a < nc {
                for b in a..nc {
                    s[a][b] = entry(nl + b, nl + a);
                }
                let n = s[a][a].norm_sqr();
                for l in 0..L {
                    scale[l] = scale[l].max(n[l]);
                }
            } else {
                s[a][a] = Lanes::real(1.0);
            }
        }
        // Leaves: their pivots, condensed onto the core by a rank-one update each.
        // (The first `nl` are written below; NaN, not zero, for the same reason as the
        // outputs' PSDs in `coherent_psd_lanes_inline`.)
        let mut inv = [Lanes { re: [f64::NAN; L], im: [f64::NAN; L] }; N];
        for l in 0..nl {
            let d = entry(l, l);
            let n = d.norm_sqr();
            let own: [f64; L] = std::array::from_fn(|i| scale[i].max(n[i]));
            check(&n, &own);
            inv[l] = d.inv();
            // link·linkᵀ/d = (λ²/d)·g gᵀ.
            let lam = lambda(l);
            let sigma = lam * lam * inv[l];
            let gg = &self.link_gg[l];
            for a in 0..MAX_CORE {
                for b in a..MAX_CORE {
                    s[a][b].add_scaled(&sigma, gg[a][b]);
                }
            }
        }
        // Dense LDLᵀ of the condensed core; `s[a][b]` for b > a becomes L_ba.
        let mut inv_core = [Lanes::ZERO; MAX_CORE];
        for a in 0..MAX_CORE {
            if a < nc {
                check(&s[a][a].norm_sqr(), &scale);
            }
            inv_core[a] = s[a][a].inv();
            for b in a + 1..MAX_CORE {
                let t = s[a][b] * inv_core[a];
                for c in b..MAX_CORE {
                    let sac = s[a][c];
                    s[b][c] -= t * sac;
                }
            }
            for b in a + 1..MAX_CORE {
                s[a][b] = s[a][b] * inv_core[a];
            }
        }
        // Every lane at once (`&`, not `&&`: one vector compare, no branch per lane).
        if !sound.iter().fold(true, |all, &ok| all & ok) {
            *out = self.dense_fallback(omega, inputs);
            return;
        }
        for (x, input) in out.iter_mut().zip(inputs) {
            self.add_forces(omega, input, x);
            // (Element by element over the fixed MAX_CORE: a slice copy of run-time length
            // would be a call to memcpy.)
            let mut core = [Lanes::ZERO; MAX_CORE];
            for a in 0..MAX_CORE {
                if a < nc {
                    core[a] = x[nl + a];
                }
            }
            // Condense the leaves' forces onto the core.
            for l in 0..nl {
                if !x[l].is_zero() {
                    let w = lambda(l) * (x[l] * inv[l]);
                    for (ca, &g) in core.iter_mut().zip(&self.link_g[l]) {
                        ca.add_scaled(&w, -g);
                    }
                }
            }
            // Core: forward, diagonal, backward.
            for a in 0..MAX_CORE {
                let xa = core[a];
                for b in a + 1..MAX_CORE {
                    core[b] -= s[a][b] * xa;
                }
            }
            for a in 0..MAX_CORE {
                core[a] = core[a] * inv_core[a];
            }
            for a in (0..MAX_CORE).rev() {
                let mut v = core[a];
                for b in a + 1..MAX_CORE {
                    v -= s[a][b] * core[b];
                }
                core[a] = v;
            }
            for a in 0..MAX_CORE {
                if a < nc {
                    x[nl + a] = core[a];
                }
            }
            // Leaves from the core.
            for l in 0..nl {
                let mut t = Lanes::ZERO;
                for (ca, &g) in core.iter().zip(&self.link_g[l]) {
                    t.add_scaled(ca, g);
                }
                x[l] = (x[l] - lambda(l) * t) * inv[l];
            }
        }
    }

    /// Adds the road forces `(k_t + jω c_t) r_w` on the coordinates (solve order) to `b`.
    #[inline(always)]
    fn add_forces<const L: usize>(
        &self,
        omega: &[f64; L],
        input: &[Lanes<L>; W],
        b: &mut [Lanes<L>; N],
    ) {
        for (w, &(p, kt, ct)) in self.road.iter().enumerate() {
            let mut g = Lanes::real(kt);
            g.im = omega.map(|o| o * ct);
            b[p] += input[w] * g;
        }
    }
}
