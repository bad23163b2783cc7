//! The layouts' own checks: each integrates every output of its family, its passengers are
//! what they are meant to be, and the paper's car keeps its eighteen integrands first.

use super::layouts::*;
use crate::model::{Family, Signal::BodyAcc};
use crate::outputs::RideOutput;

fn check<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>() {
    let f = Lay::FAMILY;
    assert_eq!((N, W, P), (f.dof(), f.wheels(), f.tracks()), "{f}");
    assert!(Lay::PLAIN.driving <= K && Lay::EXTENDED.driving <= K);
    // The outputs are the family's, and every one of them is integrated.
    assert_eq!(&Lay::OUTPUTS[..f.outputs().len().min(O)], &f.outputs()[..f.outputs().len().min(O)]);
    for o in 0..O {
        assert!(Lay::INTEGRANDS.iter().any(|i| i.output == o), "{f} output {o}");
    }
    // Passengers are rates (deflection velocities), or the paper's car's body
    // acceleration.
    for i in &Lay::INTEGRANDS[Lay::PLAIN.driving..] {
        let s = Lay::OUTPUTS[i.output];
        assert!(i.rate || (f == Family::FullSeat && s == BodyAcc), "{f} {s:?}");
    }
}

#[test]
fn every_layout_integrates_every_output_of_its_family() {
    check::<QuarterLayout, 2, 4, 1, 1, 6>();
    check::<HalfLayout, 4, 8, 2, 1, 12>();
    check::<FullLayout, 7, 15, 4, 2, 22>();
    check::<FullSeatLayout, 8, 17, 4, 2, 25>();
    check::<PaperLayout, 8, 15, 4, 2, 18>();
    // The paper's car's outputs are RideOutput::ALL, its eighteen integrands the ones
    // `spectral::metrics` has always had.
    for (s, o) in PaperLayout::OUTPUTS.iter().zip(RideOutput::ALL) {
        assert_eq!(s.code(), o.code());
    }
    assert_eq!(&FullSeatLayout::INTEGRANDS[..18], &PaperLayout::INTEGRANDS[..]);
}
