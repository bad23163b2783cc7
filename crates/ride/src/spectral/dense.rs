//! The frequency response's fallback: a dense LU with partial pivoting of the whole dynamic
//! stiffness, for a pivot of the condensed solve that is tiny for its size.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::spectral::frf::FrequencyResponse;
use crate::spectral::lanes::Lanes;

impl<const N: usize, const O: usize, const W: usize> FrequencyResponse<N, O, W> {
    /// The same by a dense LU with partial pivoting, lane by lane (a pivot was tiny).
    #[cold]
    pub(super) fn dense_fallback<const P: usize, const L: usize>(
        &self,
        omega: &[f64; L],
        inputs: &[[Lanes<L>; W]; P],
    ) -> [[Lanes<L>; N]; P] {
        let mut out = [[Lanes { re: [f64::NAN; L], im: [f64::NAN; L] }; N]; P];
        for l in 0..L {
            let w = omega[l];
            let z = DMatrix::from_fn(N, N, |i, j| {
                Complex64::new(self.k[j][i] - w * w * self.mm[j][i], w * self.c[j][i])
            });
            let lu = z.lu();
            for (x, input) in out.iter_mut().zip(inputs) {
                let mut b = nalgebra::DVector::from_element(N, Complex64::new(0.0, 0.0));
                for (wi, &(p, kt, ct)) in self.road.iter().enumerate() {
                    let r = Complex64::new(input[wi].re[l], input[wi].im[l]);
                    b[p] += r * Complex64::new(kt, w * ct);
                }
                if let Some(sol) = lu.solve(&b) {
                    for i in 0..N {
                        x[i].re[l] = sol[i].re;
                        x[i].im[l] = sol[i].im;
                    }
                }
            }
        }
        out
    }
}
