//! Synthetic random roads against SPEC §7: a long generated pair of tracks has the PSD and
//! coherence of its spectrum per octave band (Welch estimate), and the variance of its
//! closed-form integral; the same seed gives the same profile.

use num_complex::Complex64;
use ride::spectral::synthesis::{synthesize, SynthesisOptions};
use ride::spectral::{Coherence, RoadClass, RoadSpectrum};
use rustfft::FftPlanner;

const TRACK: f64 = 1.45;

/// Welch's estimate (Hann window, half overlap) of the one-sided auto spectra of a and b and
/// of their cross spectrum, per spatial frequency k/(n·ds).
fn welch(a: &[f64], b: &[f64], n: usize, ds: f64) -> (Vec<f64>, Vec<f64>, Vec<Complex64>) {
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
        .collect();
    let norm: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(n);
    let (mut saa, mut sbb, mut sab) =
        (vec![0.0; n / 2], vec![0.0; n / 2], vec![Complex64::new(0.0, 0.0); n / 2]);
    let mut segments = 0;
    let mut start = 0;
    while start + n <= a.len() {
        let mut xa: Vec<Complex64> =
            (0..n).map(|i| Complex64::new(a[start + i] * window[i], 0.0)).collect();
        let mut xb: Vec<Complex64> =
            (0..n).map(|i| Complex64::new(b[start + i] * window[i], 0.0)).collect();
        fft.process(&mut xa);
        fft.process(&mut xb);
        for k in 1..n / 2 {
            saa[k] += xa[k].norm_sqr();
            sbb[k] += xb[k].norm_sqr();
            sab[k] += xa[k] * xb[k].conj();
        }
        segments += 1;
        start += n / 2;
    }
    let scale = 2.0 * ds / (norm * segments as f64);
    (
        saa.iter().map(|v| v * scale).collect(),
        sbb.iter().map(|v| v * scale).collect(),
        sab.iter().map(|v| v * scale).collect(),
    )
}

#[test]
fn a_long_synthetic_pair_has_the_spectrum_and_coherence_of_its_class() {
    let spectrum = RoadSpectrum::class(RoadClass::C);
    let opts = SynthesisOptions { length: 20_000.0, spacing: 0.05, seed: 7, per_decade: 500 };
    let road = synthesize(&spectrum, TRACK, &opts).unwrap();
    let (left, right): (Vec<f64>, Vec<f64>) = road.iter().map(|p| (p.1, p.2)).unzip();
    // Variance against the closed-form integral of G_d over the band.
    for track in [&left, &right] {
        let mean = track.iter().sum::<f64>() / track.len() as f64;
        let var = track.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / track.len() as f64;
        let exact = spectrum.height_variance();
        assert!((var / exact - 1.0).abs() < 0.03, "variance {var} vs {exact}");
    }
    let n = 16_384;
    let ds = opts.spacing;
    let (sll, srr, slr) = welch(&left, &right, n, ds);
    let dn = 1.0 / (n as f64 * ds);
    // Octave bands from 0.04 to 5.12 cycles/m: the estimate's mean over each band against
    // the PSD's mean, and the band's coherency Re ΣS_lr / √(ΣS_ll ΣS_rr) against γ weighted
    // by the PSD over the band.
    let mut lo = 0.04;
    while lo < 5.0 {
        let hi = 2.0 * lo;
        let bins: Vec<usize> =
            (1..n / 2).filter(|&k| (lo..hi).contains(&(k as f64 * dn))).collect();
        let sum = |v: &dyn Fn(usize) -> f64| bins.iter().map(|&k| v(k)).sum::<f64>();
        let want = sum(&|k| spectrum.gd(k as f64 * dn));
        for (name, s) in [("left", &sll), ("right", &srr)] {
            let got = sum(&|k| s[k]);
            assert!(
                (got / want - 1.0).abs() < 0.10,
                "{name} PSD in [{lo}, {hi}): {got:e} vs {want:e}"
            );
        }
        let coh = sum(&|k| slr[k].re) / (sum(&|k| sll[k]) * sum(&|k| srr[k])).sqrt();
        let want_coh =
            sum(&|k| Coherence::Isotropic.at(k as f64 * dn, TRACK) * spectrum.gd(k as f64 * dn))
                / want;
        assert!((coh - want_coh).abs() < 0.05, "coherence in [{lo}, {hi}): {coh} vs {want_coh}");
        lo = hi;
    }
}

#[test]
fn the_coherence_settings_give_identical_and_independent_tracks() {
    let opts = SynthesisOptions { length: 2_000.0, ..SynthesisOptions::default() };
    let identical =
        RoadSpectrum { coherence: Coherence::Identical, ..RoadSpectrum::class(RoadClass::B) };
    let road = synthesize(&identical, TRACK, &opts).unwrap();
    assert!(road.iter().all(|p| (p.1 - p.2).abs() <= 1e-12 * p.1.abs().max(1e-6)));
    let independent = RoadSpectrum { coherence: Coherence::Independent, ..identical };
    let long = SynthesisOptions { length: 10_000.0, ..opts };
    let road = synthesize(&independent, TRACK, &long).unwrap();
    let (left, right): (Vec<f64>, Vec<f64>) = road.iter().map(|p| (p.1, p.2)).unzip();
    let (sll, srr, slr) = welch(&left, &right, 8192, long.spacing);
    let (a, b, c) =
        (sll.iter().sum::<f64>(), srr.iter().sum::<f64>(), slr.iter().map(|v| v.re).sum::<f64>());
    assert!((c / (a * b).sqrt()).abs() < 0.05, "coherency {}", c / (a * b).sqrt());
}

#[test]
fn a_seed_gives_the_same_profile_and_another_seed_another() {
    let s = RoadSpectrum::class(RoadClass::D);
    let opts = SynthesisOptions { length: 100.0, ..SynthesisOptions::default() };
    let a = synthesize(&s, TRACK, &opts).unwrap();
    assert_eq!(a, synthesize(&s, TRACK, &opts).unwrap());
    assert_ne!(a, synthesize(&s, TRACK, &SynthesisOptions { seed: 2, ..opts }).unwrap());
    assert_eq!(a.len(), 2001);
    assert_eq!(a[2000].0, 100.0);
}

#[test]
fn bad_layouts_are_refused() {
    let s = RoadSpectrum::class(RoadClass::C);
    for (opts, what) in [
        (SynthesisOptions { spacing: 0.1, ..SynthesisOptions::default() }, "spacing"),
        (SynthesisOptions { length: -1.0, ..SynthesisOptions::default() }, "length"),
        (
            SynthesisOptions { length: 1e6, spacing: 1e-5, ..SynthesisOptions::default() },
            "profile points",
        ),
    ] {
        let e = synthesize(&s, TRACK, &opts).unwrap_err().to_string();
        assert!(e.contains(what), "{e}");
    }
}
