//! Run-up: the shaft speed stepped in equal blocks from a start to an end speed (held constant
//! within a block, so each block's spectrum is that of a quasi-stationary orbit), the probe nearest
//! the compressor end sampled, and a short-time whirl spectrum computed per block after its
//! first part (the response to the speed step) is dropped. Feeds a waterfall plot.

use super::run::{check_run, LineSummary};
use super::StudyError;
use crate::model::RotorModel;
use crate::results::{dominant_subsynchronous, whirl_lines, whirl_spectrum, LineOptions, Whirl};
use crate::transient::{SimSettings, Simulator, UniformSampler};
use serde::Serialize;
use std::f64::consts::PI;

/// Fewest revolutions in the analysed part of a block at the start speed.
pub const MIN_BLOCK_REVOLUTIONS: f64 = 4.0;

#[derive(Debug, Clone, PartialEq)]
pub struct RunupSettings {
    /// First and last block speed [rad/s].
    pub start_speed: f64,
    pub end_speed: f64,
    /// Total simulated time [s], split into `blocks` equal blocks.
    pub duration: f64,
    pub blocks: usize,
    /// Sampling interval [s].
    pub sample: f64,
    /// Fraction of each block dropped before its spectrum (0 <= f < 1).
    pub skip_fraction: f64,
    pub sim: SimSettings,
    pub lines: LineOptions,
    pub profile: SpeedProfile,
}

/// How the speed goes from the start to the end speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpeedProfile {
    /// Constant speed in each block, a step between blocks (each block a steady state).
    #[default]
    Stepped,
    /// One linear ramp over the whole duration (speed-change terms included); each block's
    /// spectrum is labelled with the mean speed of its analysed part.
    Ramp,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunupBlock {
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    pub start_s: f64,
    pub end_s: f64,
    /// Strongest whirl lines of the block, strongest first.
    pub lines: Vec<LineSummary>,
    /// The forward line within 3 % of 1x, if any.
    pub synchronous: Option<LineSummary>,
    /// Strongest line below 0.95x.
    pub subsynchronous: Option<LineSummary>,
    /// Amplitude spectrum on `RunupResult::frequency_hz` [m] (not serialised).
    #[serde(skip)]
    pub amplitude: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunupResult {
    pub model: String,
    pub probe: String,
    pub duration_s: f64,
    pub sample_s: f64,
    pub profile: SpeedProfile,
    /// Spectrum frequencies shared by all blocks [Hz] (not serialised).
    #[serde(skip)]
    pub frequency_hz: Vec<f64>,
    pub blocks: Vec<RunupBlock>,
}

fn invalid(field: &str, value: f64, expected: String) -> StudyError {
    StudyError::InvalidInput {
        field: field.into(),
        value,
        expected,
    }
}

pub fn run_up(model: &RotorModel, s: &RunupSettings) -> Result<RunupResult, StudyError> {
    run_up_with_progress(model, s, &mut |_| {})
}

/// [`run_up`], telling `progress` the fraction of the run done (0 to 1, about a thousand times
/// per run) so that a front end can show it; the library prints nothing.
pub fn run_up_with_progress(
    model: &RotorModel,
    s: &RunupSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<RunupResult, StudyError> {
    if !(2..=200).contains(&s.blocks) {
        return Err(invalid("blocks", s.blocks as f64, "2 to 200 blocks".into()));
    }
    if !(0.0..0.9).contains(&s.skip_fraction) {
        return Err(invalid(
            "skip_fraction",
            s.skip_fraction,
            "a fraction in [0, 0.9)".into(),
        ));
    }
    if !(s.end_speed > s.start_speed) {
        return Err(invalid(
            "end_speed",
            s.end_speed,
            format!("a speed above the start speed {} rad/s", s.start_speed),
        ));
    }
    // Both ends must suit a constant-speed block: the top speed bounds the sample interval.
    check_run(s.start_speed, s.duration, s.sample)?;
    check_run(s.end_speed, s.duration, s.sample)?;
    let block_time = s.duration / s.blocks as f64;
    let analysed_revs = block_time * (1.0 - s.skip_fraction) * s.start_speed / (2.0 * PI);
    if analysed_revs < MIN_BLOCK_REVOLUTIONS {
        let need = MIN_BLOCK_REVOLUTIONS * 2.0 * PI / s.start_speed / (1.0 - s.skip_fraction)
            * s.blocks as f64;
        return Err(invalid(
            "duration",
            s.duration,
            format!(
                "at least {need:.4} s: {MIN_BLOCK_REVOLUTIONS} analysed revolutions per block at the start speed with {} blocks",
                s.blocks
            ),
        ));
    }
    let probe = model
        .probes
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.z.total_cmp(&b.1.z))
        .map(|(i, _)| i)
        .ok_or_else(|| StudyError::Model(format!("model '{}' has no probes", model.name)))?;
    let per_block = (block_time / s.sample).round() as usize;
    let skip = (per_block as f64 * s.skip_fraction).round() as usize;
    let samples = per_block * s.blocks;
    let mut sim = Simulator::new(model, &s.sim, 0.0)?;
    let mut sampler = UniformSampler::new(&sim, s.sample)?;
    // Samples per landing of the integrator: about a millisecond.
    let chunk = ((1e-3 / s.sample).round() as usize).max(1);
    let mut blocks = Vec::with_capacity(s.blocks);
    let mut frequency_hz = Vec::new();
    let mut k_total = 0usize;
    let ramp_speed = |t: f64| s.start_speed + (s.end_speed - s.start_speed) * t / s.duration;
    if s.profile == SpeedProfile::Ramp {
        sim.set_shaft_speed(s.start_speed)?;
    }
    for b in 0..s.blocks {
        let speed = match s.profile {
            SpeedProfile::Stepped => {
                let w = s.start_speed
                    + (s.end_speed - s.start_speed) * b as f64 / (s.blocks - 1) as f64;
                sim.set_shaft_speed(w)?;
                w
            }
            // Mean speed over the analysed samples (skip + 1 ..= per_block).
            SpeedProfile::Ramp => ramp_speed(
                (k_total as f64 + 0.5 * ((skip + 1) as f64 + per_block as f64)) * s.sample,
            ),
        };
        let start = sim.time();
        let (mut x, mut y) = (Vec::with_capacity(per_block), Vec::with_capacity(per_block));
        // Samples interpolated inside the integrator's steps (no landing on each sample); it
        // lands at the speed steps and at the ends of the chunks.
        let mut k = 0;
        while k < per_block {
            let k_end = (k + chunk).min(per_block);
            let t = (k_total + k_end) as f64 * s.sample;
            let speed_end = match s.profile {
                SpeedProfile::Stepped => None,
                SpeedProfile::Ramp => Some(ramp_speed(t)),
            };
            for (_, state) in sampler.advance(&mut sim, t, speed_end)? {
                k += 1;
                if k > skip {
                    let (px, py) = sim.system().probe_position(probe, state);
                    x.push(px);
                    y.push(py);
                }
            }
            if k != k_end {
                return Err(StudyError::Model(format!(
                    "internal: {k} samples of block {b} recorded, {k_end} expected"
                )));
            }
            progress((k_total + k) as f64 / samples as f64);
        }
        k_total += per_block;
        let running_hz = speed / (2.0 * PI);
        let spectrum = whirl_spectrum(&x, &y, s.sample)?;
        let lines = whirl_lines(&x, &y, s.sample, &s.lines)?;
        let summaries: Vec<LineSummary> = lines
            .iter()
            .map(|l| LineSummary::new(l, running_hz))
            .collect();
        let synchronous = summaries
            .iter()
            .filter(|l| l.direction == Whirl::Forward && (l.order - 1.0).abs() < 0.03)
            .max_by(|a, b| a.amplitude_m.total_cmp(&b.amplitude_m))
            .copied();
        let subsynchronous = dominant_subsynchronous(&lines, running_hz, 0.95)
            .map(|l| LineSummary::new(&l, running_hz));
        if frequency_hz.is_empty() {
            frequency_hz = spectrum.frequency_hz.clone();
        }
        blocks.push(RunupBlock {
            speed_rad_s: speed,
            speed_rpm: speed * 30.0 / PI,
            start_s: start,
            end_s: sim.time(),
            lines: summaries,
            synchronous,
            subsynchronous,
            amplitude: spectrum.amplitude,
        });
    }
    Ok(RunupResult {
        model: model.name.clone(),
        probe: model.probes[probe].name.clone(),
        duration_s: s.duration,
        sample_s: s.sample,
        profile: s.profile,
        frequency_hz,
        blocks,
    })
}
