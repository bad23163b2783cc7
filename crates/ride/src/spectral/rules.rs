//! The Gauss–Kronrod rules of [`super::quadrature`]: the 15-point rule of QUADPACK's `qk15`
//! (Piessens et al. 1983, the 7-point Gauss rule embedded), and the Kronrod extensions of
//! the 3- and 5-point Gauss rules, solved from their moment conditions (exact to degrees 10
//! and 16) to 50 digits.

/// A Kronrod rule with its embedded Gauss rule: the positive half of the nodes on
/// [−1, 1] (x = 0 last), the Kronrod weights, and the Gauss weights at the nodes of odd
/// index (1, 3, …, the centre last).
#[derive(Debug)]
pub(crate) struct Rule {
    pub(super) x: &'static [f64],
    pub(super) wk: &'static [f64],
    pub(super) wg: &'static [f64],
}

impl Rule {
    /// Nodes per panel.
    pub(crate) const fn nodes(&self) -> usize {
        2 * self.x.len() - 1
    }
}

/// Gauss–Kronrod (7, 15).
pub(crate) const K15: Rule = Rule {
    x: &[
        0.991_455_371_120_812_6,
        0.949_107_912_342_758_5,
        0.864_864_423_359_769_1,
        0.741_531_185_599_394_4,
        0.586_087_235_467_691_1,
        0.405_845_151_377_397_2,
        0.207_784_955_007_898_5,
        0.0,
    ],
    wk: &[
        0.022_935_322_010_529_22,
        0.063_092_092_629_978_55,
        0.104_790_010_322_250_2,
        0.140_653_259_715_525_9,
        0.169_004_726_639_267_9,
        0.190_350_578_064_785_4,
        0.204_432_940_075_298_9,
        0.209_482_141_084_727_8,
    ],
    wg: &[
        0.129_484_966_168_869_7,
        0.279_705_391_489_276_7,
        0.381_830_050_505_118_9,
        0.417_959_183_673_469_4,
    ],
};

/// Gauss–Kronrod (3, 7).
pub(crate) const K7: Rule = Rule {
    x: &[0.960_491_268_708_020_3, 0.774_596_669_241_483_4, 0.434_243_749_346_802_54, 0.0],
    wk: &[
        0.104_656_226_026_467_26,
        0.268_488_089_868_333_45,
        0.401_397_414_775_962_25,
        0.450_916_538_658_474_14,
    ],
    wg: &[5.0 / 9.0, 8.0 / 9.0],
};

/// Gauss–Kronrod (5, 11).
pub(crate) const K11: Rule = Rule {
    x: &[
        0.984_085_360_094_842_5,
        0.906_179_845_938_664,
        0.754_166_726_570_849_3,
        0.538_469_310_105_683_1,
        0.279_630_413_161_783_2,
        0.0,
    ],
    wk: &[
        0.042_582_036_751_081_83,
        0.115_233_316_622_473_4,
        0.186_800_796_556_492_65,
        0.241_040_339_228_647_6,
        0.272_849_801_912_558_9,
        0.282_987_417_857_491_2,
    ],
    wg: &[0.236_926_885_056_189_08, 0.478_628_670_499_366_47, 0.568_888_888_888_888_9],
};

/// Which rule a panel takes: the caller's judgement of how smooth the integrand is on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Points {
    /// The 15-point Kronrod rule (7-point Gauss embedded): exact to degree 22.
    Fifteen,
    /// The 11-point Kronrod rule (5-point Gauss embedded): exact to degree 16.
    Eleven,
    /// The 7-point Kronrod rule (3-point Gauss embedded): exact to degree 10.
    Seven,
}

impl Points {
    pub(super) fn rule(self) -> &'static Rule {
        match self {
            Points::Fifteen => &K15,
            Points::Eleven => &K11,
            Points::Seven => &K7,
        }
    }
}
