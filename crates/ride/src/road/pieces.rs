//! A road as per-wheel *pieces* in time: from its start on, a piece is
//! `r(τ) = α + β τ + γ cos ωτ + η sin ωτ` (τ = time since the piece started). Every road
//! is exactly piecewise of that form, which is what lets the simulation be exact: the
//! particular solution of each piece is analytic and only the homogeneous part is stepped
//! (see [`crate::sim`]).

use std::f64::consts::PI;

use crate::road::{Road, RoadProfile};
use crate::vehicle::Vehicle;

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

/// The pieces in distance of a polyline `(s, r)`, from its first point (s = 0 there).
fn polyline(points: impl Iterator<Item = (f64, f64)> + Clone) -> (f64, Vec<Piece>) {
    let pts: Vec<(f64, f64)> = points.collect();
    let s0 = pts[0].0;
    let mut pieces: Vec<Piece> = pts
        .windows(2)
        .map(|w| Piece {
            beta: (w[1].1 - w[0].1) / (w[1].0 - w[0].0),
            ..Piece::constant(w[0].0 - s0, w[0].1)
        })
        .collect();
    let last = pts[pts.len() - 1];
    pieces.push(Piece::constant(last.0 - s0, last.1));
    (pts[0].1, pieces)
}

impl Road {
    /// Delays t1..t4 at which wheels FR, FL, RR, RL meet the road's start (SPEC §2):
    /// 0, d/v, (a+b)/v, (a+b+d)/v for a road crossed as one track; 0, 0, (a+b)/v, (a+b)/v
    /// for a two-track profile (each side on its own track, no left–right delay).
    pub fn wheel_delays(&self, vehicle: &Vehicle) -> [f64; 4] {
        let v = self.speed;
        let (d, l) = (vehicle.track_width, vehicle.wheelbase());
        match self.profile {
            RoadProfile::TwoTrack { .. } => [0.0, 0.0, l / v, l / v],
            _ => [0.0, d / v, l / v, (l + d) / v],
        }
    }

    /// The pieces of r(s) in distance and the level before s = 0 of the right and the left
    /// track (the same for a road of one track); and the wavenumber κ (rad/m) of the
    /// harmonic terms.
    fn distance_pieces(&self) -> ([(f64, Vec<Piece>); 2], f64) {
        let same = |p: (f64, Vec<Piece>)| [p.clone(), p];
        match &self.profile {
            RoadProfile::Step { height, ramp_length } => {
                let pieces = if *ramp_length == 0.0 {
                    vec![Piece::constant(0.0, *height)]
                } else {
                    let ramp = Piece { beta: height / ramp_length, ..Piece::constant(0.0, 0.0) };
                    vec![ramp, Piece::constant(*ramp_length, *height)]
                };
                (same((0.0, pieces)), 0.0)
            }
            RoadProfile::Bumps { height, wavelength, count } => {
                let bump = Piece {
                    alpha: height / 2.0,
                    gamma: -height / 2.0,
                    ..Piece::constant(0.0, 0.0)
                };
                let end = Piece::constant(*count as f64 * wavelength, 0.0);
                (same((0.0, vec![bump, end])), 2.0 * PI / wavelength)
            }
            RoadProfile::Profile { points } => (same(polyline(points.iter().copied())), 0.0),
            RoadProfile::TwoTrack { points } => {
                let left = polyline(points.iter().map(|p| (p.0, p.1)));
                let right = polyline(points.iter().map(|p| (p.0, p.2)));
                ([right, left], 0.0)
            }
        }
    }

    /// Whether the road has two tracks (a `distance,left,right` profile).
    pub fn is_two_track(&self) -> bool {
        matches!(self.profile, RoadProfile::TwoTrack { .. })
    }

    /// The per-wheel inputs in time for a vehicle (its geometry sets the delays): wheels
    /// FR and RR on the right track, FL and RL on the left.
    pub fn input(&self, vehicle: &Vehicle) -> RoadInput {
        let delays = self.wheel_delays(vehicle);
        let sides = [Track::Right, Track::Left, Track::Right, Track::Left];
        self.input_at(&[0, 1, 2, 3].map(|w| (delays[w], sides[w])))
    }

    /// The inputs in time of wheels that meet the road's start after the given delays (s),
    /// each on its track (a road of one track is under both sides).
    pub fn input_at(&self, wheels: &[(f64, Track)]) -> RoadInput {
        let v = self.speed;
        let (tracks, kappa) = self.distance_pieces();
        let track = |side: Track| &tracks[side as usize];
        let initial = wheels.iter().map(|&(_, side)| track(side).0).collect();
        let wheels = wheels
            .iter()
            .map(|&(delay, side)| {
                track(side)
                    .1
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
        RoadInput { omega: kappa * v, initial, wheels }
    }
}

/// The track a wheel runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Track {
    /// The right track (wheels FR and RR).
    Right,
    /// The left track (wheels FL and RL).
    Left,
}
