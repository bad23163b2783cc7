//! Road inputs (SPEC §2): an ideal or ramped step, n cosine bumps, or a measured profile of
//! one or two tracks, met by each wheel after its own delay; turned into per-wheel pieces
//! in time ([`pieces`]); profiles read from CSV ([`file`](mod@file)). Random roads, which have a
//! spectrum rather than a shape, are [`spectrum::RandomRoad`] (ISO 8608), whose responses
//! [`crate::spectral`] computes.

pub mod file;
pub mod pieces;
pub mod spectrum;

pub use pieces::{Piece, RoadInput, Track};

use serde::{Deserialize, Serialize};

use crate::error::{in_range, shown, RideError};
use spectrum::RandomRoad;

/// Plausible ranges of a road's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadLimits {
    /// Speed, m/s.
    pub speed: (f64, f64),
    /// |height| of a step or bumps, m.
    pub height: f64,
    /// Ramp length, m.
    pub length: f64,
    /// Bump wavelength, m.
    pub wavelength: (f64, f64),
    /// Number of bumps.
    pub count: u32,
    /// |distance| of a profile point, m.
    pub distance: f64,
    /// |height| of a profile point, m.
    pub profile_height: f64,
}

/// The ranges every road is checked against: any speed from walking pace to 360 km/h,
/// steps and bumps up to 1 m, wavelengths from 1 cm to 10 km.
pub const ROAD_LIMITS: RoadLimits = RoadLimits {
    speed: (0.1, 100.0),
    height: 1.0,
    length: 1000.0,
    wavelength: (0.01, 1e4),
    count: 10_000,
    distance: 1e7,
    profile_height: 100.0,
};

/// The shape r(s) of the road as a function of distance s past its start, m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RoadProfile {
    /// `r = h` for `s ≥ 0`; with `ramp_length > 0`, r rises linearly over that length.
    Step {
        /// Step height h, m.
        height: f64,
        /// Length of the linear ramp, m; 0 for an ideal step.
        #[serde(default)]
        ramp_length: f64,
    },
    /// `count` successive bumps `r = (h/2)(1 − cos(2π s/λ))` for `0 ≤ s ≤ count·λ`.
    Bumps {
        /// Bump height h, m.
        height: f64,
        /// Bump wavelength λ, m.
        wavelength: f64,
        /// Number of bumps n.
        count: u32,
    },
    /// A measured or synthetic profile, linearly interpolated between points
    /// (distance m, height m), flat at the first and last height beyond its ends; every
    /// wheel drives over it.
    Profile {
        /// Strictly increasing distances, m, each with its height, m.
        points: Vec<(f64, f64)>,
    },
    /// A profile of two tracks (distance m, left m, right m): wheels FR and RR on the right
    /// track, FL and RL on the left, the rear delayed by (a+b)/v; linear between points and
    /// flat beyond its ends.
    TwoTrack {
        /// Strictly increasing distances, m, each with the left and right heights, m.
        points: Vec<(f64, f64, f64)>,
    },
}

/// A road profile driven over at a constant speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Road {
    /// Forward speed v, m/s.
    pub speed: f64,
    /// The road's shape.
    pub profile: RoadProfile,
}

impl Default for Road {
    /// The paper's step road.
    fn default() -> Self {
        Self::paper_step()
    }
}

impl Road {
    /// The paper's step road: h = 0.05 m, v = 20 m/s, ideal.
    pub fn paper_step() -> Self {
        Self { speed: 20.0, profile: RoadProfile::Step { height: 0.05, ramp_length: 0.0 } }
    }

    /// The paper's low-frequency road: two bumps, h = 0.05 m, λ = 20 m, v = 20 m/s (1 Hz).
    pub fn paper_bumps_low() -> Self {
        Self {
            speed: 20.0,
            profile: RoadProfile::Bumps { height: 0.05, wavelength: 20.0, count: 2 },
        }
    }

    /// The paper's high-frequency road: ten bumps, h = 0.05 m, λ = 0.4 m, v = 20 m/s (50 Hz).
    pub fn paper_bumps_high() -> Self {
        Self {
            speed: 20.0,
            profile: RoadProfile::Bumps { height: 0.05, wavelength: 0.4, count: 10 },
        }
    }

    /// Checks the road against its plausible ranges ([`ROAD_LIMITS`]); `tyre_damping` > 0
    /// with an ideal step is an error (infinite force).
    pub fn validate(&self, tyre_damping: f64) -> Result<(), RideError> {
        let l = &ROAD_LIMITS;
        in_range("road.speed", self.speed, l.speed.0, l.speed.1, "m/s")?;
        match &self.profile {
            RoadProfile::Step { height, ramp_length } => {
                in_range("road.height", *height, -l.height, l.height, "m")?;
                in_range("road.ramp_length", *ramp_length, 0.0, l.length, "m")?;
                if tyre_damping > 0.0 && *ramp_length == 0.0 {
                    return Err(RideError::InvalidParameter {
                        name: "road.ramp_length".into(),
                        value: 0.0,
                        expected: format!(
                            "a ramp length > 0: with tyre damping c_t = {} an ideal step gives an infinite tyre force",
                            shown(tyre_damping)
                        ),
                    });
                }
            }
            RoadProfile::Bumps { height, wavelength, count } => {
                in_range("road.height", *height, -l.height, l.height, "m")?;
                in_range("road.wavelength", *wavelength, l.wavelength.0, l.wavelength.1, "m")?;
                if *count == 0 || *count > l.count {
                    return Err(RideError::InvalidParameter {
                        name: "road.count".into(),
                        value: *count as f64,
                        expected: format!("1 to {} bumps", l.count),
                    });
                }
            }
            RoadProfile::Profile { points } => {
                check_profile(points.iter().map(|p| (p.0, [p.1, p.1])), points.len())?;
            }
            RoadProfile::TwoTrack { points } => {
                check_profile(points.iter().map(|p| (p.0, [p.1, p.2])), points.len())?;
            }
        }
        Ok(())
    }

    /// Whether the road is flat: it excites nothing (a zero-height step or bumps, a
    /// constant profile).
    pub fn is_flat(&self) -> bool {
        match &self.profile {
            RoadProfile::Step { height, .. } | RoadProfile::Bumps { height, .. } => *height == 0.0,
            RoadProfile::Profile { points } => points.iter().all(|p| p.1 == points[0].1),
            RoadProfile::TwoTrack { points } => {
                points.iter().all(|p| p.1 == points[0].1 && p.2 == points[0].2)
            }
        }
    }
}

/// A road of either kind: a shape driven over ([`Road`]: peak metrics and time
/// histories) or a random road's spectrum ([`RandomRoad`]: the stochastic metrics).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AnyRoad {
    /// A road of a given shape.
    Time(Road),
    /// A random road of a given spectrum.
    Random(RandomRoad),
}

impl AnyRoad {
    /// The speed, m/s.
    pub fn speed(&self) -> f64 {
        match self {
            AnyRoad::Time(r) => r.speed,
            AnyRoad::Random(r) => r.speed,
        }
    }

    /// The same road at another speed.
    pub fn at_speed(&self, speed: f64) -> Self {
        match self {
            AnyRoad::Time(r) => AnyRoad::Time(Road { speed, ..r.clone() }),
            AnyRoad::Random(r) => AnyRoad::Random(RandomRoad { speed, ..*r }),
        }
    }

    /// Checks the road (and, for a shape, the tyre damping it allows).
    pub fn validate(&self, tyre_damping: f64) -> Result<(), RideError> {
        match self {
            AnyRoad::Time(r) => r.validate(tyre_damping),
            AnyRoad::Random(r) => r.validate(),
        }
    }

    /// Whether it excites nothing (a flat shape; a random road never is).
    pub fn is_flat(&self) -> bool {
        matches!(self, AnyRoad::Time(r) if r.is_flat())
    }

    /// The shape, if it is one.
    pub fn time(&self) -> Option<&Road> {
        match self {
            AnyRoad::Time(r) => Some(r),
            AnyRoad::Random(_) => None,
        }
    }

    /// The spectrum, if it is a random road.
    pub fn random(&self) -> Option<&RandomRoad> {
        match self {
            AnyRoad::Random(r) => Some(r),
            AnyRoad::Time(_) => None,
        }
    }
}

/// Checks a profile's points: at least two, distances strictly increasing, every value
/// within [`ROAD_LIMITS`].
fn check_profile(
    points: impl Iterator<Item = (f64, [f64; 2])>,
    count: usize,
) -> Result<(), RideError> {
    let l = &ROAD_LIMITS;
    if count < 2 {
        return Err(RideError::InvalidRoad(format!(
            "a profile needs at least 2 points, found {count}"
        )));
    }
    let mut previous: Option<(f64, [f64; 2])> = None;
    for (i, (s, heights)) in points.enumerate() {
        let at = |what: &str| format!("profile point {} (points[{i}]): {what}", i + 1);
        in_range(&at("distance"), s, -l.distance, l.distance, "m")?;
        for h in heights {
            in_range(&at("height"), h, -l.profile_height, l.profile_height, "m")?;
        }
        if let Some((p, _)) = previous.filter(|p| s <= p.0) {
            return Err(RideError::InvalidRoad(format!(
                "profile distances must increase strictly: point {} has distance {} after {}",
                i + 1,
                shown(s),
                shown(p)
            )));
        }
        // A rise between neighbours larger than the largest step and steeper than 1:1 is
        // a wall, not a road (a grade over a long interval is a road).
        if let Some((p, before)) = previous {
            for (h, b) in heights.iter().zip(before) {
                let rise = (h - b).abs();
                if rise > l.height && rise > s - p {
                    return Err(RideError::InvalidRoad(format!(
                        "profile point {}: the height changes by {} m over {} m from point {}: expected at most {} m (the largest step) or a slope of at most 1",
                        i + 1,
                        shown(rise),
                        shown(s - p),
                        i,
                        shown(l.height)
                    )));
                }
            }
        }
        previous = Some((s, heights));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::Vehicle;

    #[test]
    fn bumps_follow_the_cosine_shape_and_end_flat() {
        let road = Road::paper_bumps_low();
        let input = road.input(&Vehicle::default());
        // Wheel 1 at t = 0.5 s has travelled 10 m: half a wavelength, the top of the bump.
        let (r, rd) = input.eval(0, 0.5);
        assert!((r - 0.05).abs() < 1e-15 && rd.abs() < 1e-12);
        // After two bumps (40 m = 2 s) the road is flat at 0.
        assert_eq!(input.eval(0, 2.5), (0.0, 0.0));
        // Wheel 3 starts (a+b)/v later.
        let t3 = Vehicle::default().wheelbase() / 20.0;
        let (r3, _) = input.eval(2, t3 + 0.25);
        assert!((r3 - 0.025).abs() < 1e-12);
    }

    #[test]
    fn shifted_piece_is_the_same_signal() {
        let p = Piece { start: 1.0, alpha: 0.1, beta: 0.2, gamma: 0.3, eta: -0.4 };
        let q = p.shifted(0.37, 5.0);
        for tau in [0.0, 0.1, 0.9] {
            let (a, ad) = p.eval(tau + 0.37, 5.0);
            let (b, bd) = q.eval(tau, 5.0);
            assert!((a - b).abs() < 1e-14 && (ad - bd).abs() < 1e-13);
        }
    }

    #[test]
    fn ideal_step_with_tyre_damping_is_rejected() {
        let e = Road::paper_step().validate(100.0).unwrap_err().to_string();
        assert!(e.contains("road.ramp_length") && e.contains("infinite"), "{e}");
        let ramped =
            Road { speed: 20.0, profile: RoadProfile::Step { height: 0.05, ramp_length: 0.1 } };
        assert!(ramped.validate(100.0).is_ok());
    }
}
