//! Time series sampled from the simulator on a uniform grid, and their CSV form.

use crate::transient::SimOutputs;
use std::fmt::Write as _;

/// One bearing's outputs over time (see `transient::BearingOutput`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BearingSeries {
    pub ring_speed_ratio: Vec<f64>,
    pub inner_eccentricity: Vec<f64>,
    pub outer_eccentricity: Vec<f64>,
    pub inner_min_film: Vec<f64>,
    pub outer_min_film: Vec<f64>,
    pub force_x: Vec<f64>,
    pub force_y: Vec<f64>,
    pub friction_power: Vec<f64>,
}

/// Samples of one rub.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RubSeries {
    pub force_x: Vec<f64>,
    pub force_y: Vec<f64>,
    pub penetration: Vec<f64>,
    pub friction_power: Vec<f64>,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct TimeSeries {
    pub time: Vec<f64>,
    /// Shaft speed at each sample [rad/s].
    pub speed: Vec<f64>,
    pub probe_names: Vec<String>,
    /// Per probe, x and y [m].
    pub probe_x: Vec<Vec<f64>>,
    pub probe_y: Vec<Vec<f64>>,
    pub bearing_names: Vec<String>,
    pub bearings: Vec<BearingSeries>,
    pub total_friction_power: Vec<f64>,
    /// One per rub of the outputs (filled as they come).
    pub rubs: Vec<RubSeries>,
}

impl TimeSeries {
    pub fn new(probe_names: Vec<String>, bearing_names: Vec<String>, capacity: usize) -> Self {
        let np = probe_names.len();
        let nb = bearing_names.len();
        TimeSeries {
            time: Vec::with_capacity(capacity),
            speed: Vec::with_capacity(capacity),
            probe_names,
            probe_x: vec![Vec::with_capacity(capacity); np],
            probe_y: vec![Vec::with_capacity(capacity); np],
            bearing_names,
            bearings: vec![BearingSeries::default(); nb],
            total_friction_power: Vec::with_capacity(capacity),
            rubs: vec![],
        }
    }

    pub fn len(&self) -> usize {
        self.time.len()
    }

    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    pub fn push(&mut self, time: f64, speed: f64, out: &SimOutputs) {
        self.time.push(time);
        self.speed.push(speed);
        for (i, p) in out.probes.iter().enumerate().take(self.probe_x.len()) {
            self.probe_x[i].push(p.x);
            self.probe_y[i].push(p.y);
        }
        for (s, b) in self.bearings.iter_mut().zip(&out.bearings) {
            s.ring_speed_ratio.push(b.ring_speed_ratio);
            s.inner_eccentricity.push(b.inner_eccentricity);
            s.outer_eccentricity.push(b.outer_eccentricity);
            s.inner_min_film.push(b.inner_min_film);
            s.outer_min_film.push(b.outer_min_film);
            s.force_x.push(b.force_x);
            s.force_y.push(b.force_y);
            s.friction_power.push(b.friction_power);
        }
        self.total_friction_power.push(out.total_friction_power);
        self.rubs.resize(out.rubs.len(), RubSeries::default());
        for (s, r) in self.rubs.iter_mut().zip(&out.rubs) {
            s.force_x.push(r.force_x);
            s.force_y.push(r.force_y);
            s.penetration.push(r.penetration);
            s.friction_power.push(r.friction_power);
        }
    }

    /// CSV with a header row, SI units named in the column titles.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("time_s,speed_rpm");
        for p in &self.probe_names {
            let _ = write!(s, ",{p}.x_m,{p}.y_m");
        }
        for b in &self.bearing_names {
            let _ = write!(
                s,
                ",{b}.ring_speed_ratio,{b}.inner_eccentricity,{b}.outer_eccentricity,{b}.inner_min_film_m,{b}.outer_min_film_m,{b}.force_x_n,{b}.force_y_n,{b}.friction_power_w"
            );
        }
        s.push_str(",total_friction_power_w\n");
        for i in 0..self.len() {
            let _ = write!(
                s,
                "{:e},{}",
                self.time[i],
                self.speed[i] * 30.0 / std::f64::consts::PI
            );
            for (x, y) in self.probe_x.iter().zip(&self.probe_y) {
                let _ = write!(s, ",{:e},{:e}", x[i], y[i]);
            }
            for b in &self.bearings {
                let _ = write!(
                    s,
                    ",{},{},{},{:e},{:e},{},{},{}",
                    b.ring_speed_ratio[i],
                    b.inner_eccentricity[i],
                    b.outer_eccentricity[i],
                    b.inner_min_film[i],
                    b.outer_min_film[i],
                    b.force_x[i],
                    b.force_y[i],
                    b.friction_power[i]
                );
            }
            let _ = writeln!(s, ",{}", self.total_friction_power[i]);
        }
        s
    }
}
