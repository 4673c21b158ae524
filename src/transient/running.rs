//! Running (trailing-window) outputs of a simulation, as the FMU reports them: p-p amplitude and
//! orbit diameter at the first `RUNNING_PROBE_COUNT` probes, dominant forward sub-synchronous
//! whirl at probe 1. Adapts `results::streaming` to the simulator: after every accepted integrator step (`Simulator::advance_to_observed`, steps no
//! longer than `max_knot_interval`) the probe positions and velocities are handed to a cubic
//! Hermite resampler, which feeds a uniform sample ring (`outputs.sample_interval`) over the
//! trailing window (the FMU's `outputs.pp_window`); the whirl estimate is refreshed at the end of a
//! communication step once a quarter window of new samples has come in. Everything is allocated
//! when the instance's simulator is built; feeding and reading allocate nothing.

use super::simulator::{SimError, Simulator};
use crate::results::streaming::{
    HermiteResampler, SampleRing, SlidingExtent, WhirlEstimate, WhirlEstimator, WhirlSearch,
};
use serde::{Deserialize, Serialize};

/// Probes whose running outputs are kept (the first ones of the model).
pub const RUNNING_PROBE_COUNT: usize = 5;
const PROBE_COUNT: usize = RUNNING_PROBE_COUNT;

/// Directions of the orbit-diameter fan (15 degrees apart: diameter within 0.86 % below).
pub const DIAMETER_DIRECTIONS: usize = 12;
/// Smallest and largest sample count of the trailing window.
pub const MIN_WINDOW_SAMPLES: usize = 16;
pub const MAX_WINDOW_SAMPLES: usize = 1 << 17;
/// Longest integrator step, i.e. interval between two of the resampler's knots [s] ...
pub const MAX_KNOT_INTERVAL: f64 = 1e-4;
/// ... and at most this fraction of a revolution (cubic Hermite error ~ (w h)^4 / 384 < 2e-4).
pub const KNOT_REVOLUTION_FRACTION: f64 = 1.0 / 12.0;
/// Smallest sub-synchronous amplitude reported [m] (below: numerical noise).
pub const WHIRL_FLOOR: f64 = 1e-9;

/// What the running outputs are configured with (FMU parameters `outputs.*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunningSettings {
    /// Trailing window [s].
    pub window: f64,
    /// Uniform sample interval [s].
    pub sample_interval: f64,
    /// Sub-synchronous line threshold relative to the 1x line.
    pub whirl_threshold: f64,
}

impl RunningSettings {
    /// Samples in the window (checked range).
    pub fn window_samples(&self) -> Result<usize, SimError> {
        let n = (self.window / self.sample_interval).round();
        if !(n >= MIN_WINDOW_SAMPLES as f64 && n <= MAX_WINDOW_SAMPLES as f64) {
            return Err(SimError::InvalidInput {
                field: format!(
                    "running window / sample interval ({} s / {} s)",
                    self.window, self.sample_interval
                ),
                value: n,
                expected: format!(
                    "between {MIN_WINDOW_SAMPLES} and {MAX_WINDOW_SAMPLES} samples in the window"
                ),
            });
        }
        Ok(n as usize)
    }
}

/// The evolving part (saved with the FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunningState {
    resampler: HermiteResampler,
    ring: SampleRing,
    whirl: WhirlEstimate,
    /// Samples since the last whirl estimate.
    since_whirl: u64,
}

pub struct RunningOutputs {
    state: RunningState,
    extent: SlidingExtent,
    estimator: WhirlEstimator,
    /// Probe displacement rows over the reduced positions, transposed: entry k * channels + c
    /// is the weight of position k in channel c (x, y per probe). A probe's velocity is the same
    /// row over the velocities.
    rows: Vec<f64>,
    nr: usize,
    /// p-p x, p-p y and orbit diameter per probe as of the last `finish_step` (what the
    /// outputs read), and the per-lane extents they come from.
    amplitudes: [[f64; 3]; PROBE_COUNT],
    extents: Vec<f64>,
    /// Knot scratch: positions and velocities (x, y per probe).
    p: [f64; 2 * PROBE_COUNT],
    v: [f64; 2 * PROBE_COUNT],
}

fn pairs() -> [(usize, usize); PROBE_COUNT] {
    std::array::from_fn(|i| (2 * i, 2 * i + 1))
}

impl RunningOutputs {
    /// Buffers for `settings`; the first knot is the simulator's current state.
    pub fn new(settings: &RunningSettings, sim: &Simulator) -> Result<Self, SimError> {
        let n = settings.window_samples()?;
        let channels = 2 * PROBE_COUNT;
        // The probe displacements are linear in the positions: read the rows off unit states
        // (the same products, in the same order, as `probe_position`).
        let sys = sim.system();
        let nr = sys.reduced_dofs();
        let mut rows = vec![0.0; channels * nr];
        let mut unit = vec![0.0; nr];
        for c in 0..nr {
            unit[c] = 1.0;
            for i in 0..PROBE_COUNT.min(sys.probe_count()) {
                let (px, py) = sys.probe_position(i, &unit);
                rows[c * channels + 2 * i] = px;
                rows[c * channels + 2 * i + 1] = py;
            }
            unit[c] = 0.0;
        }
        let mut out = RunningOutputs {
            state: RunningState {
                resampler: HermiteResampler::new(sim.time(), settings.sample_interval, channels),
                ring: SampleRing::new(n, channels),
                whirl: WhirlEstimate::default(),
                since_whirl: 0,
            },
            extent: SlidingExtent::new(&pairs(), DIAMETER_DIRECTIONS, n),
            estimator: WhirlEstimator::new(
                n,
                WhirlSearch {
                    threshold: settings.whirl_threshold,
                    floor: WHIRL_FLOOR,
                    ..WhirlSearch::default()
                },
            ),
            rows,
            nr,
            amplitudes: [[0.0; 3]; PROBE_COUNT],
            extents: vec![0.0; PROBE_COUNT * DIAMETER_DIRECTIONS],
            p: [0.0; 2 * PROBE_COUNT],
            v: [0.0; 2 * PROBE_COUNT],
        };
        out.knot(sim.time(), &sim.state().y);
        out.update_amplitudes();
        Ok(out)
    }

    /// Longest integrator interval between two knots at shaft speed `omega` [rad/s].
    pub fn max_knot_interval(omega: f64) -> f64 {
        if omega > 0.0 {
            MAX_KNOT_INTERVAL.min(KNOT_REVOLUTION_FRACTION * std::f64::consts::TAU / omega)
        } else {
            MAX_KNOT_INTERVAL
        }
    }

    /// Take in the ODE state `y` at time `t` (after an accepted integrator step) as a knot.
    pub fn knot(&mut self, t: f64, y: &[f64]) {
        let nr = self.nr;
        (self.p, self.v) = probe_motion(&self.rows, &y[..nr], &y[nr..2 * nr]);
        let RunningState {
            resampler,
            ring,
            since_whirl,
            ..
        } = &mut self.state;
        let extent = &mut self.extent;
        let mut new_samples = 0u64;
        resampler.push_knot(t, &self.p, &self.v, |sample| {
            ring.push(sample);
            extent.update(ring);
            new_samples += 1;
        });
        *since_whirl += new_samples;
    }

    /// End of a communication step at shaft speed `omega` [rad/s]: the amplitudes over the
    /// window, and a fresh whirl estimate once the window is full and a quarter window of new
    /// samples has come in since the last one.
    pub fn finish_step(&mut self, omega: f64) {
        self.update_amplitudes();
        self.refresh_whirl(omega);
    }

    /// p-p and diameters of every probe from the extents of all lanes at once.
    fn update_amplitudes(&mut self) {
        let ring = &self.state.ring;
        self.extent.extents_into(ring, &mut self.extents);
        let d = self.extent.directions();
        for (a, lanes) in self.amplitudes.iter_mut().zip(self.extents.chunks_exact(d)) {
            let diameter = lanes.iter().fold(0.0, |m: f64, &e| m.max(e));
            *a = [lanes[0], lanes[d / 2], diameter];
        }
    }

    fn refresh_whirl(&mut self, omega: f64) {
        let RunningState {
            resampler,
            ring,
            whirl,
            since_whirl,
        } = &mut self.state;
        if ring.is_full() && *since_whirl >= (ring.capacity() as u64).div_ceil(4) {
            let running_hz = omega / std::f64::consts::TAU;
            *whirl = self
                .estimator
                .estimate(ring, 0, 1, resampler.dt(), running_hz);
            *since_whirl = 0;
        }
    }

    /// p-p of x, y or the orbit diameter of probe `i` over the trailing window [m], as of the
    /// last `finish_step`.
    pub fn peak_to_peak(&self, i: usize, kind: PeakToPeak) -> f64 {
        let a = self.amplitudes.get(i).copied().unwrap_or_default();
        match kind {
            PeakToPeak::X => a[0],
            PeakToPeak::Y => a[1],
            PeakToPeak::Diameter => a[2],
        }
    }

    pub fn whirl(&self) -> &WhirlEstimate {
        &self.state.whirl
    }

    pub fn state(&self) -> &RunningState {
        &self.state
    }

    /// Continue from a saved state (taken with the same settings).
    pub fn restore(&mut self, saved: &RunningState) -> Result<(), SimError> {
        if saved.ring.capacity() != self.state.ring.capacity()
            || saved.ring.channels() != self.state.ring.channels()
        {
            return Err(SimError::Model(format!(
                "the saved running outputs hold {} samples of {} channels; this instance needs {} of {}",
                saved.ring.capacity(),
                saved.ring.channels(),
                self.state.ring.capacity(),
                self.state.ring.channels()
            )));
        }
        self.state = saved.clone();
        self.state.resampler.restore_buffers();
        self.extent.rebuild(&self.state.ring);
        self.update_amplitudes();
        Ok(())
    }
}

const CHANNELS: usize = 2 * PROBE_COUNT;

/// Probe positions and velocities (x, y per probe) from the reduced positions `q` and
/// velocities `dq`: all channels at once (independent sums), each summed over k in order. With
/// 4-wide AVX2 arithmetic where the CPU has it: plain multiplies and adds, the same values.
fn probe_motion(rows: &[f64], q: &[f64], dq: &[f64]) -> ([f64; CHANNELS], [f64; CHANNELS]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above).
        return unsafe { probe_motion_avx2(rows, q, dq) };
    }
    probe_motion_lanes(rows, q, dq)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn probe_motion_avx2(
    rows: &[f64],
    q: &[f64],
    dq: &[f64],
) -> ([f64; CHANNELS], [f64; CHANNELS]) {
    probe_motion_lanes(rows, q, dq)
}

#[inline(always)]
fn probe_motion_lanes(rows: &[f64], q: &[f64], dq: &[f64]) -> ([f64; CHANNELS], [f64; CHANNELS]) {
    let (mut p, mut v) = ([0.0; CHANNELS], [0.0; CHANNELS]);
    for ((row, &qk), &vk) in rows.chunks_exact(CHANNELS).zip(q).zip(dq) {
        let row: &[f64; CHANNELS] = row.try_into().unwrap_or(&[0.0; CHANNELS]);
        for c in 0..CHANNELS {
            p[c] += row[c] * qk;
            v[c] += row[c] * vk;
        }
    }
    (p, v)
}

/// Which running amplitude of a probe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeakToPeak {
    X,
    Y,
    /// Largest extent over the direction fan (orbit diameter).
    Diameter,
}
