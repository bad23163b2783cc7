//! A model in the frequency domain: its modes (natural frequencies, damping ratios and
//! labels of the family's coordinates) and its frequency response `H(jω)` of every output to
//! every wheel's road input, with the output PSDs on a random road: `G_t |h|²` on one track
//! (the half car's `h = H_front + e^{−jωτ} H_rear`, τ = (a+b)/v), SPEC §7's two-track form
//! `G_t (|h_R|² + |h_L|² + 2γ Re(h_R h̄_L))` on two.

use num_complex::Complex64;

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::modal::{modes, Mode};
use crate::model::evaluate::{by_family, outputs_of};
use crate::model::{Family, Model, Signal};
use crate::road::spectrum::RandomRoad;
use crate::spectral::FrequencyResponse;

/// A model's frequency response on a grid of frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseTable {
    /// The family.
    pub family: Family,
    /// The frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Per frequency, output ([`Family::outputs`]) and wheel, `H` per m of road at that
    /// wheel (flattened in that order).
    h: Vec<Complex64>,
    /// Per frequency and output, its one-sided PSD on the random road, if one was given.
    psd: Option<Vec<f64>>,
}

impl ResponseTable {
    /// The outputs, in order.
    pub fn outputs(&self) -> &'static [Signal] {
        self.family.outputs()
    }

    /// `H` of output `o` (its index in [`ResponseTable::outputs`]) to wheel `w` at
    /// frequency index `k`.
    pub fn at(&self, k: usize, o: usize, w: usize) -> Complex64 {
        let (no, nw) = (self.family.outputs().len(), self.family.wheels());
        self.h[(k * no + o) * nw + w]
    }

    /// The PSD of output `o` at frequency index `k` on the road given, unit²/Hz.
    pub fn psd(&self, k: usize, o: usize) -> Option<f64> {
        let no = self.family.outputs().len();
        self.psd.as_ref().map(|p| p[k * no + o])
    }
}

impl Model {
    /// The modes, sorted by natural frequency, labelled by the family's coordinates
    /// ([`Family::mode_labels`]).
    pub fn modes(&self) -> Result<Vec<Mode>, RideError> {
        self.validate()?;
        modes(&self.mechanism(), self.family.mode_labels())
    }

    /// The frequency response of every output at `frequencies` (Hz), and on `road` (if
    /// given) every output's PSD.
    pub fn frequency_response(
        &self,
        frequencies: &[f64],
        road: Option<&RandomRoad>,
    ) -> Result<ResponseTable, RideError> {
        self.validate()?;
        if let Some(r) = road {
            r.validate()?;
        }
        fn run<const N: usize, const S: usize, const O: usize, const W: usize>(
            model: &Model,
            mech: &Mechanism,
            frequencies: &[f64],
            road: Option<&RandomRoad>,
        ) -> Result<ResponseTable, RideError> {
            let f = model.family();
            let frf = FrequencyResponse::<N, O, W>::new(mech, &outputs_of::<O>(f))?;
            let mut h = Vec::with_capacity(frequencies.len() * O * W);
            let mut psd = road.map(|_| Vec::with_capacity(frequencies.len() * O));
            for &fk in frequencies {
                let omega = 2.0 * std::f64::consts::PI * fk;
                let hk = frf.at(omega);
                for row in &hk {
                    h.extend(row);
                }
                if let (Some(psd), Some(road)) = (&mut psd, road) {
                    let gt = road.temporal_psd(fk);
                    let delay = Complex64::from_polar(1.0, -omega * model.wheelbase() / road.speed);
                    for row in &hk {
                        psd.push(
                            gt * match f.tracks() {
                                1 => row
                                    .iter()
                                    .enumerate()
                                    .map(|(w, hw)| if w == 0 { *hw } else { hw * delay })
                                    .sum::<Complex64>()
                                    .norm_sqr(),
                                _ => {
                                    let (hr, hl) =
                                        (row[0] + delay * row[2], row[1] + delay * row[3]);
                                    let d = model.track_width().expect("two tracks");
                                    let gamma = road.spectrum.coherence.at(fk / road.speed, d);
                                    hr.norm_sqr()
                                        + hl.norm_sqr()
                                        + 2.0 * gamma * (hr * hl.conj()).re
                                }
                            },
                        );
                    }
                }
            }
            Ok(ResponseTable { family: f, frequencies: frequencies.to_vec(), h, psd })
        }
        by_family!(self.family, run(self, &self.mechanism(), frequencies, road))
    }
}
