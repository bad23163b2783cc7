//! Road inputs (SPEC §2): an ideal or ramped step, n cosine bumps, or a measured profile,
//! met by each wheel after its own delay.
//!
//! A road is turned into per-wheel *pieces*: from its start time on, a piece is
//! `r(τ) = α + β τ + γ cos ωτ + η sin ωτ` (τ = time since the piece started). Every road of
//! this module is exactly piecewise of that form, which is what lets the simulation be exact:
//! the particular solution of each piece is analytic and only the homogeneous part is
//! stepped (see [`crate::sim`]).

use std::f64::consts::PI;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{in_range, shown, RideError};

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
use crate::vehicle::Vehicle;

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
    /// (distance m, height m), flat at the first and last height beyond its ends.
    Profile {
        /// Strictly increasing distances, m, each with its height, m.
        points: Vec<(f64, f64)>,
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

/// One piece of a wheel's road input, valid from `start` until the next piece starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Start time, s.
    pub start: f64,
    /// Constant term α, m.
    pub alpha: f64,
    /// Slope β, m/s.
    pub beta: f64,
    /// Cosine amplitude γ, m.
    pub gamma: f64,
    /// Sine amplitude η, m.
    pub eta: f64,
}

impl Piece {
    /// A constant piece `α` from `start` on.
    pub fn constant(start: f64, alpha: f64) -> Self {
        Self { start, alpha, beta: 0.0, gamma: 0.0, eta: 0.0 }
    }

    /// The same signal expressed as a piece starting `dt` later.
    pub fn shifted(&self, dt: f64, omega: f64) -> Self {
        let (s, c) = (omega * dt).sin_cos();
        Self {
            start: self.start + dt,
            alpha: self.alpha + self.beta * dt,
            beta: self.beta,
            gamma: self.gamma * c + self.eta * s,
            eta: self.eta * c - self.gamma * s,
        }
    }

    /// r and ṙ at time τ after the piece's start.
    pub fn eval(&self, tau: f64, omega: f64) -> (f64, f64) {
        let (s, c) = (omega * tau).sin_cos();
        (
            self.alpha + self.beta * tau + self.gamma * c + self.eta * s,
            self.beta + omega * (self.eta * c - self.gamma * s),
        )
    }

    /// Whether the piece is constant in time.
    pub fn is_constant(&self) -> bool {
        self.beta == 0.0 && self.gamma == 0.0 && self.eta == 0.0
    }
}

/// The pieces of every wheel's input, and the one angular frequency ω they share.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadInput {
    /// Angular frequency ω of the harmonic terms, rad/s (0 if there are none).
    pub omega: f64,
    /// Level of every road input before its first piece, m.
    pub initial: Vec<f64>,
    /// Per wheel, pieces sorted by start time; the last one is constant.
    pub wheels: Vec<Vec<Piece>>,
}

impl RoadInput {
    /// r and ṙ of wheel `w` at time `t` (a binary search of its pieces).
    pub fn eval(&self, w: usize, t: f64) -> (f64, f64) {
        let pieces = &self.wheels[w];
        match pieces.partition_point(|p| p.start <= t) {
            0 => (self.initial[w], 0.0),
            k => pieces[k - 1].eval(t - pieces[k - 1].start, self.omega),
        }
    }

    /// Time of the last piece start over all wheels, s.
    pub fn last_event(&self) -> f64 {
        self.wheels.iter().filter_map(|p| p.last()).map(|p| p.start).fold(0.0, f64::max)
    }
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

    /// A profile road read from a CSV file whose header names its columns `distance` (m) and
    /// `height` (m), in either order; any other header is refused, as is a file without one.
    pub fn from_csv(path: &Path, speed: f64) -> Result<Self, RideError> {
        let io = |message: String| RideError::Io { path: path.display().to_string(), message };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(path)
            .map_err(|e| io(e.to_string()))?;
        let header = reader.headers().map_err(|e| io(format!("line 1: {e}")))?.clone();
        let names: Vec<&str> = header.iter().collect();
        let column = |name: &str| names.iter().position(|h| *h == name);
        let (Some(dist), Some(height), 2) = (column("distance"), column("height"), names.len())
        else {
            return Err(io(format!(
                "the header is {:?}: expected the column names distance,height (m), in either order",
                names.join(",")
            )));
        };
        let mut points = Vec::new();
        for rec in reader.records() {
            let rec = rec.map_err(|e| io(e.to_string()))?;
            let line = rec.position().map_or(0, |p| p.line());
            let field = |k: usize, name: &str| -> Result<f64, RideError> {
                let s = rec.get(k).unwrap_or("");
                let v: f64 = s
                    .parse()
                    .map_err(|_| io(format!("line {line}: {name} = {s:?} is not a number")))?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(io(format!("line {line}: {name} = {v} is not finite")))
                }
            };
            points.push((field(dist, "distance")?, field(height, "height")?));
        }
        let road = Self { speed, profile: RoadProfile::Profile { points } };
        road.validate(0.0).map_err(|e| io(e.to_string()))?;
        Ok(road)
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
                            "a ramp length > 0: with tyre damping c_t = {tyre_damping} an ideal step gives an infinite tyre force"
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
                if points.len() < 2 {
                    return Err(RideError::InvalidRoad(format!(
                        "a profile needs at least 2 points, found {}",
                        points.len()
                    )));
                }
                for (i, &(s, h)) in points.iter().enumerate() {
                    let at = |what: &str| format!("profile point {}: {what}", i + 1);
                    in_range(&at("distance"), s, -l.distance, l.distance, "m")?;
                    in_range(&at("height"), h, -l.profile_height, l.profile_height, "m")?;
                }
                for (i, w) in points.windows(2).enumerate() {
                    if w[1].0 <= w[0].0 {
                        return Err(RideError::InvalidRoad(format!(
                            "profile distances must increase strictly: point {} has distance {} after {}",
                            i + 2,
                            shown(w[1].0),
                            shown(w[0].0)
                        )));
                    }
                }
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
        }
    }

    /// Delays t1..t4 at which wheels FR, FL, RR, RL meet the road's start (SPEC §2):
    /// 0, d/v, (a+b)/v, (a+b+d)/v.
    pub fn wheel_delays(&self, vehicle: &Vehicle) -> [f64; 4] {
        let v = self.speed;
        let (d, l) = (vehicle.track_width, vehicle.wheelbase());
        [0.0, d / v, l / v, (l + d) / v]
    }

    /// Pieces of r(s) in distance, with their wavenumber κ (rad/m); the level before s = 0.
    fn distance_pieces(&self) -> (f64, Vec<Piece>, f64) {
        match &self.profile {
            RoadProfile::Step { height, ramp_length } => {
                if *ramp_length == 0.0 {
                    (0.0, vec![Piece::constant(0.0, *height)], 0.0)
                } else {
                    let ramp = Piece { beta: height / ramp_length, ..Piece::constant(0.0, 0.0) };
                    (0.0, vec![ramp, Piece::constant(*ramp_length, *height)], 0.0)
                }
            }
            RoadProfile::Bumps { height, wavelength, count } => {
                let bump = Piece {
                    alpha: height / 2.0,
                    gamma: -height / 2.0,
                    ..Piece::constant(0.0, 0.0)
                };
                let end = Piece::constant(*count as f64 * wavelength, 0.0);
                (0.0, vec![bump, end], 2.0 * PI / wavelength)
            }
            RoadProfile::Profile { points } => {
                let s0 = points[0].0;
                let mut pieces: Vec<Piece> = points
                    .windows(2)
                    .map(|w| Piece {
                        beta: (w[1].1 - w[0].1) / (w[1].0 - w[0].0),
                        ..Piece::constant(w[0].0 - s0, w[0].1)
                    })
                    .collect();
                let last = points[points.len() - 1];
                pieces.push(Piece::constant(last.0 - s0, last.1));
                (points[0].1, pieces, 0.0)
            }
        }
    }

    /// The per-wheel inputs in time for a vehicle (its geometry sets the delays).
    pub fn input(&self, vehicle: &Vehicle) -> RoadInput {
        let v = self.speed;
        let (initial, pieces, kappa) = self.distance_pieces();
        let wheels = self
            .wheel_delays(vehicle)
            .iter()
            .map(|&delay| {
                pieces
                    .iter()
                    .map(|p| Piece {
                        start: delay + p.start / v,
                        alpha: p.alpha,
                        beta: p.beta * v,
                        gamma: p.gamma,
                        eta: p.eta,
                    })
                    .collect()
            })
            .collect();
        RoadInput { omega: kappa * v, initial: vec![initial; 4], wheels }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
