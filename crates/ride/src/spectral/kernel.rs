//! The band integral of a layout's integrands on a prepared road, and its kernel: at four
//! frequencies at once, the delay's phasor, the tracks' inputs, the response's output PSDs
//! ([`FrequencyResponse::track_psd_lanes_inline`]), the ISO 2631 weightings and each
//! integrand of the layout's table — one piece of vector code, compiled for AVX2 and FMA
//! where the CPU has them (dispatched once per design; the portable build gives the same
//! bits, test).

use crate::spectral::band::{band_integral_ln_driving, in_ln_f_scaled};
use crate::spectral::frf::FrequencyResponse;
#[cfg(test)]
use crate::spectral::frf::FullCarResponse;
use crate::spectral::lanes::Lanes;
#[cfg(test)]
use crate::spectral::layouts::PaperLayout;
use crate::spectral::layouts::{Layout, Policy, Weight};
use crate::spectral::prepared::PreparedRoad;
use crate::spectral::quadrature::Integral;

/// `$body` for every `$k` in `0..$n` (at most 32), unrolled: each `$k` a constant.
macro_rules! unrolled {
    ($n:expr, |$k:ident| $body:block) => {
        unrolled!(@each $n, $k, $body;
            0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31)
    };
    (@each $n:expr, $k:ident, $body:block; $($i:literal)*) => {
        const { assert!($n <= 32) };
        $( if $i < $n { let $k: usize = $i; $body } )*
    };
}

impl PreparedRoad {
    /// The band integral of a layout's integrands for a car's response with panels on its
    /// `peaks`, the quadrature's own arithmetic compiled for AVX2 and FMA too where the CPU
    /// has them (dispatched once per design; the same bits either way).
    pub(crate) fn integrate_layout<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        #[cfg(target_arch = "x86_64")]
        if crate::spectral::lanes::has_avx2_fma() {
            // SAFETY: the CPU supports AVX2 and FMA, checked just above.
            return unsafe { self.integrate_avx2::<Lay, N, O, W, P, K>(frf, peaks, policy) };
        }
        self.integrate_portable_layout::<Lay, N, O, W, P, K>(frf, peaks, policy)
    }

    /// [`PreparedRoad::integrate_layout`] compiled for the baseline instruction set.
    pub(crate) fn integrate_portable_layout<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        let kernel = |u: &[f64], out: &mut [[f64; K]]| {
            in_ln_f_scaled(u, out, |f, y| {
                self.integrands_lanes_inline::<Lay, N, O, W, P, K, 4>(frf, f, y)
            })
        };
        // (The plain policy a constant where it is the one: its loops unroll.)
        if policy == Lay::PLAIN {
            self.integrate_with(peaks, Lay::PLAIN, kernel)
        } else {
            self.integrate_with(peaks, policy, kernel)
        }
    }

    /// The paper's car's eighteen integrands ([`PaperLayout`]) for its fifteen-output
    /// response, as [`PreparedRoad::integrate_layout`].
    #[cfg(test)]
    pub(crate) fn integrate(&self, frf: &FullCarResponse, peaks: &[(f64, f64)]) -> Integral<18> {
        self.integrate_layout::<PaperLayout, 8, 15, 4, 2, 18>(frf, peaks, PaperLayout::PLAIN)
    }

    /// [`PreparedRoad::integrate`] compiled for the baseline instruction set.
    #[cfg(test)]
    pub(crate) fn integrate_portable(
        &self,
        frf: &FullCarResponse,
        peaks: &[(f64, f64)],
    ) -> Integral<18> {
        self.integrate_portable_layout::<PaperLayout, 8, 15, 4, 2, 18>(
            frf,
            peaks,
            PaperLayout::PLAIN,
        )
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrate_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        // SAFETY (of the call): this function runs only where AVX2 and FMA are.
        let kernel = |u: &[f64], out: &mut [[f64; K]]| unsafe {
            self.integrands_ln_avx2::<Lay, N, O, W, P, K>(frf, u, out)
        };
        // (The plain policy a constant where it is the one: its loops unroll.)
        if policy == Lay::PLAIN {
            self.integrate_with(peaks, Lay::PLAIN, kernel)
        } else {
            self.integrate_with(peaks, policy, kernel)
        }
    }

    /// The quadrature over the band in `ln f` with `integrand` for `f·G(f)` at `f = e^u`,
    /// its first `policy.driving` components driving the refinement to its tolerance.
    #[inline(always)]
    fn integrate_with<const K: usize>(
        &self,
        peaks: &[(f64, f64)],
        Policy { driving, tolerance: tol, .. }: Policy,
        integrand: impl FnMut(&[f64], &mut [[f64; K]]),
    ) -> Integral<K> {
        let (poles, count) = &self.weighting_poles;
        let (band, period) = (self.band_hz, 1.0 / self.delay);
        band_integral_ln_driving(band, peaks, &poles[..*count], period, tol, driving, integrand)
    }

    /// The integrands in `ln f` at the abscissae `u`, into `out`, compiled for AVX2 and FMA:
    /// the frequencies `e^u`, the kernel four at a time, the factor `f` of `d f = f d(ln f)`.
    /// (Its own function so that this loop, too, is vector code: as a closure of the
    /// quadrature it was compiled for the baseline.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_ln_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        u: &[f64],
        out: &mut [[f64; K]],
    ) {
        // SAFETY (of the kernel's call): this function runs only where AVX2 and FMA are.
        in_ln_f_scaled(u, out, |f, y| unsafe {
            self.integrands_lanes_avx2::<Lay, N, O, W, P, K>(frf, f, y)
        })
    }

    /// The integrands of a layout (output PSDs, weighted and not, and rates) at four
    /// frequencies at once, into `out`: the response's PSDs and the ISO 2631 weightings in
    /// one piece of vector code, the entry that the AVX2 loop of `integrands_ln_avx2` calls
    /// (the same body inlined into the quadrature's own loop once cost 45 % more
    /// instructions).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_lanes_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        f: &[f64; 4],
        out: &mut [[f64; K]; 4],
    ) {
        self.integrands_lanes_inline::<Lay, N, O, W, P, K, 4>(frf, f, out)
    }

    #[inline(always)]
    fn integrands_lanes_inline<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
        const L: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        f: &[f64; L],
        out: &mut [[f64; K]; L],
    ) {
        let omega = f.map(|f| 2.0 * std::f64::consts::PI * f);
        let delay = Lanes::unit_phasor(&omega.map(|w| -w * self.delay));
        let inputs = Lay::inputs(delay);
        let gamma = if P == 2 { self.coherence_lanes(f) } else { [0.0; L] };
        let gt = self.temporal_psd_lanes(f);
        let g = frf.track_psd_lanes_inline(&omega, &inputs, &gamma, &gt);
        let (wk, we) = (self.wk.lanes(f), self.we.lanes(f));
        let w2 = omega.map(|w| w * w);
        // Lane by lane, integrand by integrand (unrolled: each one's table entry a constant),
        // then each lane's row times f, of `df = f d(ln f)` (contiguous: vector code).
        for (l, out) in out.iter_mut().enumerate() {
            let mut y = [0.0; K];
            unrolled!(K, |k| {
                let it = Lay::INTEGRANDS[k];
                let g = g[it.output][l];
                let weighted = match it.weight {
                    Weight::Plain => g,
                    Weight::Wk => g * wk[l],
                    Weight::We => g * we[l],
                };
                y[k] = if it.rate { weighted * w2[l] } else { weighted };
            });
            for (o, y) in out.iter_mut().zip(y) {
                *o = y * f[l];
            }
        }
    }
}
