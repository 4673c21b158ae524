//! Constant-speed transient: run the simulator from the centred rotor at rest-position with the
//! shaft at a fixed speed, sample every probe and bearing on a uniform grid, and summarise with
//! the results layer (start-up transient excluded, orbit sizes, whirl lines, limit cycle).

use super::series::TimeSeries;
use super::{StudyError, M_PER_MIL, N_PER_LBF};
use crate::analysis::{static_equilibrium, EquilibriumOptions};
use crate::fe::Rotor;
use crate::model::{BearingKind, RingSpeed, RotorModel};
use crate::results::{
    analyse_orbit, AnalysisOptions, LimitCycle, OrbitAnalysis, ResultsError, Whirl, WhirlLine,
};
use crate::transient::{SimSettings, Simulator, UniformSampler, MAX_SHAFT_SPEED};
use serde::Serialize;
use std::f64::consts::PI;

/// Fewest revolutions a run must cover for the start-up analysis (6 windows of 4 revolutions).
pub const MIN_REVOLUTIONS: f64 = 24.0;
/// Interval between the integrator's landing points in a sampled run [s] (the progress reports).
const SAMPLING_CHUNK: f64 = 1e-3;
/// Most samples one run may record.
pub const MAX_SAMPLES: usize = 5_000_000;
/// Fewest samples per revolution (resolves 1x and its harmonics up to 4x).
pub const MIN_SAMPLES_PER_REVOLUTION: f64 = 8.0;

#[derive(Debug, Clone, PartialEq)]
pub struct RunSettings {
    /// Shaft speed [rad/s].
    pub speed: f64,
    /// Simulated time [s].
    pub duration: f64,
    /// Sampling interval [s].
    pub sample: f64,
    pub sim: SimSettings,
    pub analysis: AnalysisOptions,
    /// Where the rotor starts.
    pub start: StartPoint,
}

/// Initial state of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartPoint {
    /// Shaft straight and centred in its bearings, rings centred (the paper's start).
    #[default]
    Centred,
    /// The whole-rotor static equilibrium on the films at the running speed (gravity and Alford
    /// loads carried, ring spins from the torque balance): only the unbalance and any whirl
    /// instability remain to settle.
    StaticEquilibrium,
}

/// One whirl line as reported.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LineSummary {
    /// Signed: > 0 forward, < 0 backward [Hz].
    pub frequency_hz: f64,
    /// Signed, cycles per minute.
    pub frequency_cpm: f64,
    /// Frequency / running speed, signed (1x forward = 1).
    pub order: f64,
    pub direction: Whirl,
    /// Radius of the circular component [m].
    pub amplitude_m: f64,
    pub amplitude_mil: f64,
}

impl LineSummary {
    pub fn new(l: &WhirlLine, running_hz: f64) -> LineSummary {
        LineSummary {
            frequency_hz: l.frequency_hz,
            frequency_cpm: l.frequency_hz * 60.0,
            order: l.order(running_hz),
            direction: l.direction,
            amplitude_m: l.amplitude,
            amplitude_mil: l.amplitude / M_PER_MIL,
        }
    }
}

/// Orbit results at one probe, after the start-up transient.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProbeSummary {
    pub name: String,
    pub z_m: f64,
    /// Maximum orbit diameter [m] (largest distance between two orbit points, the widest
    /// peak-to-peak over all probe angles).
    pub pp_m: f64,
    pub pp_mil: f64,
    pub x_pp_m: f64,
    pub x_pp_mil: f64,
    pub y_pp_m: f64,
    pub y_pp_mil: f64,
    /// The orbit is stationary after `settle_time_s` (window sizes within the tolerance and no
    /// drift beyond it to the end of the run).
    pub settled: bool,
    /// End of the start-up transient [s] and in revolutions from the start (for an unsettled
    /// orbit: the start of the last windows, which the results then describe).
    pub settle_time_s: f64,
    pub settle_revolutions: f64,
    pub window_revolutions: usize,
    /// Strongest whirl lines, strongest first.
    pub dominant_frequencies: Vec<LineSummary>,
    /// Strongest line below 0.95x running speed.
    pub subsynchronous: Option<LineSummary>,
    pub limit_cycle: LimitCycle,
}

/// Bearing results after the start-up transient of all probes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingSummary {
    pub name: String,
    pub ring_speed_ratio_mean: f64,
    /// A torque-balance ring's spin: when it settled and whether it did (None for a prescribed
    /// or seized ring).
    pub ring_spin: Option<RingSpinSettling>,
    /// Largest magnitude of the force transmitted to the housing.
    pub max_force_n: f64,
    pub max_force_lbf: f64,
    pub friction_power_mean_w: f64,
    pub min_inner_film_m: f64,
    pub min_outer_film_m: f64,
    pub max_inner_eccentricity: f64,
    pub max_outer_eccentricity: f64,
}

/// Settling of a torque-balance ring's spin, the slowest state of the rotor: it counts as
/// settled when, from its settle time on, its speed ratio (averaged over each revolution) stays
/// within `RING_SETTLE_BAND` of its final value for at least `RING_SETTLED_FRACTION` of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RingSpinSettling {
    pub settled: bool,
    /// From here on the revolution-averaged ratio stays within the band of its final value [s].
    pub settle_time_s: f64,
    /// Relative change of the mean ratio from the first to the second half of the bearing
    /// analysis window.
    pub drift: f64,
}

/// Relative band around its final value a settled ring speed ratio stays in.
pub const RING_SETTLE_BAND: f64 = 0.005;
/// Least fraction of the run a settled ring spends in its band.
pub const RING_SETTLED_FRACTION: f64 = 1.0 / 3.0;

/// Rub results after the start-up transient of all probes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RubSummary {
    pub name: String,
    /// Largest contact force [N].
    pub max_force_n: f64,
    pub max_force_lbf: f64,
    pub max_penetration_m: f64,
    /// Fraction of the analysed samples in contact.
    pub contact_fraction: f64,
    pub friction_power_mean_w: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    pub model: String,
    /// Initial state of the run.
    pub start: StartPoint,
    pub speed_rpm: f64,
    pub speed_rad_s: f64,
    pub running_hz: f64,
    pub duration_s: f64,
    pub sample_s: f64,
    pub samples: usize,
    pub revolutions: f64,
    /// Bearing statistics start here: the latest settle time over the probes and the
    /// torque-balance ring spins [s].
    pub analysed_from_s: f64,
    pub probes: Vec<ProbeSummary>,
    pub bearings: Vec<BearingSummary>,
    /// Rotor-to-housing rubs (empty when the model has none).
    pub rubs: Vec<RubSummary>,
    pub total_friction_power_mean_w: f64,
    /// All probes reached a bounded stationary orbit.
    pub limit_cycle_reached: bool,
    /// Every torque-balance ring spin settled (true when there is none).
    pub ring_spins_settled: bool,
    /// The orbit at every probe and every ring spin settled.
    pub settled: bool,
    /// When not settled: a duration estimated to be long enough [s].
    pub suggested_duration_s: Option<f64>,
    /// Revolutions until the last probe settled (when reached).
    pub limit_cycle_revolutions: Option<f64>,
    /// Name of the probe nearest the compressor end (smallest z), whose lines are repeated in
    /// `dominant_frequencies`.
    pub reference_probe: String,
    pub dominant_frequencies: Vec<LineSummary>,
    pub subsynchronous: Option<LineSummary>,
}

/// A run: the sampled series, the per-probe analyses and the summary.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientRun {
    pub series: TimeSeries,
    pub analyses: Vec<OrbitAnalysis>,
    pub summary: RunSummary,
}

fn invalid(field: &str, value: f64, expected: String) -> StudyError {
    StudyError::InvalidInput {
        field: field.into(),
        value,
        expected,
    }
}

/// Check speed, duration and sampling of a constant-speed run; returns the sample count.
pub(crate) fn check_run(speed: f64, duration: f64, sample: f64) -> Result<usize, StudyError> {
    if !(speed.is_finite() && speed > 0.0 && speed <= MAX_SHAFT_SPEED) {
        return Err(invalid(
            "speed",
            speed,
            format!("a speed in (0, {MAX_SHAFT_SPEED}] rad/s"),
        ));
    }
    if !(duration.is_finite() && duration > 0.0 && duration <= 100.0) {
        return Err(invalid("duration", duration, "a time in (0, 100] s".into()));
    }
    let period = 2.0 * PI / speed;
    let longest = period / MIN_SAMPLES_PER_REVOLUTION;
    if !(sample.is_finite() && sample > 0.0 && sample <= longest) {
        return Err(invalid(
            "sample",
            sample,
            format!(
                "an interval in (0, {longest:.3e}] s ({MIN_SAMPLES_PER_REVOLUTION} samples per revolution at this speed)"
            ),
        ));
    }
    let n = (duration / sample).round();
    if n > MAX_SAMPLES as f64 {
        return Err(invalid(
            "sample",
            sample,
            format!("at most {MAX_SAMPLES} samples over the duration"),
        ));
    }
    Ok(n as usize)
}

/// Run `model` at constant speed and summarise it.
/// Largest |(x, y)| from sample `from` on.
fn largest_magnitude(x: &[f64], y: &[f64], from: usize) -> f64 {
    x.iter()
        .zip(y)
        .skip(from)
        .map(|(a, b)| a.hypot(*b))
        .fold(0.0, f64::max)
}

/// Start `sim` from the static equilibrium at the run's speed and gravity.
fn place_at_equilibrium(
    sim: &mut Simulator,
    model: &RotorModel,
    settings: &RunSettings,
) -> Result<(), StudyError> {
    let rotor = Rotor::assemble(model)?;
    let opts = EquilibriumOptions {
        gravity: settings.sim.gravity,
        ..EquilibriumOptions::default()
    };
    let eq = static_equilibrium(&rotor, model, settings.speed, &opts)
        .map_err(|e| StudyError::Model(format!("start from the static equilibrium: {e}")))?;
    let rings: Vec<Option<[f64; 2]>> = eq.bearings.iter().map(|b| b.ring).collect();
    let spins: Vec<Option<f64>> = eq.bearings.iter().map(|b| b.ring_speed).collect();
    sim.place_at_rest(&eq.displacement, &rings, &spins)?;
    Ok(())
}

pub fn run_constant_speed(
    model: &RotorModel,
    settings: &RunSettings,
) -> Result<TransientRun, StudyError> {
    run_constant_speed_with_progress(model, settings, &mut |_| {})
}

/// [`run_constant_speed`], telling `progress` the fraction of the simulated time done (0 to 1,
/// about a thousand times per run) so that a front end can show it; the library prints nothing.
pub fn run_constant_speed_with_progress(
    model: &RotorModel,
    settings: &RunSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<TransientRun, StudyError> {
    let n = check_run(settings.speed, settings.duration, settings.sample)?;
    let revolutions = settings.duration * settings.speed / (2.0 * PI);
    if revolutions < MIN_REVOLUTIONS {
        return Err(invalid(
            "duration",
            settings.duration,
            format!(
                "at least {MIN_REVOLUTIONS} revolutions ({:.4} s at this speed) for the start-up analysis",
                MIN_REVOLUTIONS * 2.0 * PI / settings.speed
            ),
        ));
    }
    if model.probes.is_empty() {
        return Err(StudyError::Model(format!(
            "model '{}' has no probes: nothing to report",
            model.name
        )));
    }
    let mut sim = Simulator::new(model, &settings.sim, 0.0)?;
    sim.set_shaft_speed(settings.speed)?;
    if settings.start == StartPoint::StaticEquilibrium {
        place_at_equilibrium(&mut sim, model, settings)?;
    }
    let mut series = TimeSeries::new(
        model.probes.iter().map(|p| p.name.clone()).collect(),
        model.bearings.iter().map(|b| b.name.clone()).collect(),
        n + 1,
    );
    series.push(0.0, settings.speed, sim.outputs());
    let series = record_on_a_second_thread(&mut sim, settings, n, series, progress)?;
    if series.time.len() != n + 1 {
        return Err(StudyError::Model(format!(
            "internal: {} samples recorded, {} expected",
            series.time.len(),
            n + 1
        )));
    }
    let analyses = analyse_probes(&series, settings.speed / (2.0 * PI), &settings.analysis)?;
    let summary = summarise(model, settings, &series, &analyses);
    Ok(TransientRun {
        series,
        analyses,
        summary,
    })
}

/// Samples of one integration chunk for the recorder: (t, y) rows of `stride` values, and the
/// quasi-static rings' warm starts at the chunk's end.
#[derive(Default)]
struct Chunk {
    rows: Vec<f64>,
    ring_guess: Vec<f64>,
}

/// Integrate `sim` to sample `n` and record every sample into `series`. The integrator keeps its
/// own steps; the samples are interpolated inside them, so the solution does not depend on the
/// sampling, and it lands only at the end of each chunk. The outputs of the samples (bearing
/// reports: films, forces, friction) are evaluated on a second thread while the integrator goes
/// on: they cost about half as much as the integration at the default 10 us.
fn record_on_a_second_thread(
    sim: &mut Simulator,
    settings: &RunSettings,
    n: usize,
    mut series: TimeSeries,
    progress: &mut dyn FnMut(f64),
) -> Result<TimeSeries, StudyError> {
    let mut sampler = UniformSampler::new(sim, settings.sample)?;
    let end = n as f64 * settings.sample;
    // (A hair of tolerance: a duration of whole chunks must not leave a sliver of a last chunk.)
    let chunks = (end / SAMPLING_CHUNK * (1.0 - 1e-12)).ceil().max(1.0) as usize;
    let stride = 1 + sim.state().y.len();
    let mut evaluator = sim.output_evaluator();
    let mut out = sim.outputs().clone();
    let speed = settings.speed;
    std::thread::scope(|scope| {
        let (to_recorder, arriving) = std::sync::mpsc::sync_channel::<Chunk>(16);
        let (give_back, spare) = std::sync::mpsc::channel::<Chunk>();
        let recorder = scope.spawn(move || {
            for chunk in arriving {
                evaluator.sync(&chunk.ring_guess);
                for row in chunk.rows.chunks_exact(stride) {
                    evaluator.outputs_at(row[0], &row[1..], &mut out);
                    series.push(row[0], speed, &out);
                }
                // The integrating side may have stopped already; the buffer is then dropped.
                let _ = give_back.send(chunk);
            }
            series
        });
        let integrated = (|| -> Result<(), StudyError> {
            for c in 1..=chunks {
                let t_end = if c == chunks {
                    end
                } else {
                    c as f64 * SAMPLING_CHUNK
                };
                let mut chunk = spare.try_recv().unwrap_or_default();
                chunk.rows.clear();
                for (t, y) in sampler.advance(sim, t_end, None)? {
                    chunk.rows.push(*t);
                    chunk.rows.extend_from_slice(y);
                }
                chunk.ring_guess.clear();
                chunk.ring_guess.extend(sim.system().ring_guess());
                if to_recorder.send(chunk).is_err() {
                    break; // the recorder has panicked: its join below reports it
                }
                progress(c as f64 / chunks as f64);
            }
            Ok(())
        })();
        drop(to_recorder);
        let series = recorder
            .join()
            .unwrap_or_else(|e| std::panic::resume_unwind(e));
        integrated.map(|()| series)
    })
}

/// The orbit analysis of every probe, spread over the machine's cores (the probes are
/// independent and each analysis reads only its own record).
fn analyse_probes(
    series: &TimeSeries,
    running_hz: f64,
    options: &AnalysisOptions,
) -> Result<Vec<OrbitAnalysis>, StudyError> {
    let count = series.probe_x.len();
    let analyse = |i: usize| {
        analyse_orbit(
            &series.time,
            &series.probe_x[i],
            &series.probe_y[i],
            running_hz,
            options,
        )
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(count);
    if threads <= 1 {
        return Ok((0..count).map(analyse).collect::<Result<Vec<_>, _>>()?);
    }
    let mut done: Vec<(usize, Result<OrbitAnalysis, ResultsError>)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|w| {
                s.spawn(move || {
                    (w..count)
                        .step_by(threads)
                        .map(|i| (i, analyse(i)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    Ok(done
        .into_iter()
        .map(|(_, r)| r)
        .collect::<Result<Vec<_>, _>>()?)
}

fn summarise(
    model: &RotorModel,
    settings: &RunSettings,
    series: &TimeSeries,
    analyses: &[OrbitAnalysis],
) -> RunSummary {
    let running_hz = settings.speed / (2.0 * PI);
    let probes: Vec<ProbeSummary> = model
        .probes
        .iter()
        .zip(analyses)
        .map(|(p, a)| ProbeSummary {
            name: p.name.clone(),
            z_m: p.z,
            pp_m: a.orbit.max_diameter,
            pp_mil: a.orbit.max_diameter / M_PER_MIL,
            x_pp_m: a.orbit.x_pp,
            x_pp_mil: a.orbit.x_pp / M_PER_MIL,
            y_pp_m: a.orbit.y_pp,
            y_pp_mil: a.orbit.y_pp / M_PER_MIL,
            // Settled in the reported sense: stationary to the end, not drifting (see limit_cycle).
            settled: a.limit_cycle.reached,
            settle_time_s: a.settling.settle_time,
            settle_revolutions: a.settle_revolutions,
            window_revolutions: a.window_revolutions,
            dominant_frequencies: a
                .lines
                .iter()
                .map(|l| LineSummary::new(l, running_hz))
                .collect(),
            subsynchronous: a.subsynchronous.map(|l| LineSummary::new(&l, running_hz)),
            limit_cycle: a.limit_cycle,
        })
        .collect();
    let orbit_from = analyses
        .iter()
        .map(|a| a.settling.start_index)
        .max()
        .unwrap_or(0)
        .min(series.len().saturating_sub(1));
    let per_revolution = ((2.0 * PI / settings.speed) / settings.sample)
        .round()
        .max(1.0) as usize;
    let rings: Vec<Option<(usize, f64)>> = model
        .bearings
        .iter()
        .zip(&series.bearings)
        .map(|(mb, b)| {
            let free_torque_balance = matches!(&mb.kind, BearingKind::FloatingBush(fb)
                if fb.ring_speed == RingSpeed::TorqueBalance && !fb.seized);
            free_torque_balance.then(|| ring_settle(&b.ring_speed_ratio, per_revolution))
        })
        .collect();
    let from = rings
        .iter()
        .flatten()
        .map(|&(i, _)| i)
        .fold(orbit_from, usize::max)
        .min(series.len().saturating_sub(1));
    let mean = |v: &[f64]| {
        let s = &v[from.min(v.len())..];
        if s.is_empty() {
            f64::NAN
        } else {
            s.iter().sum::<f64>() / s.len() as f64
        }
    };
    let fold = |v: &[f64], init: f64, f: fn(f64, f64) -> f64| {
        v[from.min(v.len())..].iter().copied().fold(init, f)
    };
    let bearings: Vec<BearingSummary> = series
        .bearing_names
        .iter()
        .zip(&series.bearings)
        .zip(&rings)
        .map(|((name, b), ring)| {
            let force = largest_magnitude(&b.force_x, &b.force_y, from);
            let ring_spin = ring.map(|(i, _)| {
                let window = series.len().saturating_sub(i);
                RingSpinSettling {
                    settled: window as f64 >= RING_SETTLED_FRACTION * series.len() as f64,
                    settle_time_s: series.time.get(i).copied().unwrap_or(0.0),
                    drift: half_drift(&b.ring_speed_ratio[from.min(b.ring_speed_ratio.len())..]),
                }
            });
            BearingSummary {
                name: name.clone(),
                ring_speed_ratio_mean: mean(&b.ring_speed_ratio),
                ring_spin,
                max_force_n: force,
                max_force_lbf: force / N_PER_LBF,
                friction_power_mean_w: mean(&b.friction_power),
                min_inner_film_m: fold(&b.inner_min_film, f64::INFINITY, f64::min),
                min_outer_film_m: fold(&b.outer_min_film, f64::INFINITY, f64::min),
                max_inner_eccentricity: fold(&b.inner_eccentricity, 0.0, f64::max),
                max_outer_eccentricity: fold(&b.outer_eccentricity, 0.0, f64::max),
            }
        })
        .collect();
    let rubs: Vec<RubSummary> = model
        .rubs
        .iter()
        .zip(&series.rubs)
        .map(|(rb, r)| {
            let force = largest_magnitude(&r.force_x, &r.force_y, from);
            let pen = &r.penetration[from.min(r.penetration.len())..];
            RubSummary {
                name: rb.name.clone(),
                max_force_n: force,
                max_force_lbf: force / N_PER_LBF,
                max_penetration_m: fold(&r.penetration, 0.0, f64::max),
                contact_fraction: pen.iter().filter(|p| **p > 0.0).count() as f64
                    / pen.len().max(1) as f64,
                friction_power_mean_w: mean(&r.friction_power),
            }
        })
        .collect();
    let reached = analyses.iter().all(|a| a.limit_cycle.reached);
    let ring_spins_settled = bearings
        .iter()
        .all(|b| b.ring_spin.is_none_or(|r| r.settled));
    let settled = reached && ring_spins_settled;
    let suggested_duration_s = (!settled).then(|| {
        let ring_need = rings
            .iter()
            .flatten()
            .map(|&(_, need)| need * settings.sample)
            .fold(0.0, f64::max);
        // An orbit that did not settle: twice as long; a drifting ring: its estimate.
        let orbit_need = if reached {
            0.0
        } else {
            2.0 * settings.duration
        };
        let ring_need = if ring_need.is_finite() {
            ring_need
        } else {
            4.0 * settings.duration
        };
        let need = ring_need.max(orbit_need).max(1.5 * settings.duration);
        (need * 10.0).ceil() / 10.0
    });
    let reference = probes
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.z_m.total_cmp(&b.1.z_m))
        .map(|(i, _)| i)
        .unwrap_or(0);
    RunSummary {
        model: model.name.clone(),
        start: settings.start,
        speed_rpm: settings.speed * 30.0 / PI,
        speed_rad_s: settings.speed,
        running_hz,
        duration_s: settings.duration,
        sample_s: settings.sample,
        samples: series.len(),
        revolutions: settings.duration * running_hz,
        analysed_from_s: series.time.get(from).copied().unwrap_or(0.0),
        bearings,
        rubs,
        total_friction_power_mean_w: mean(&series.total_friction_power),
        limit_cycle_reached: reached,
        ring_spins_settled,
        settled,
        suggested_duration_s,
        limit_cycle_revolutions: if reached {
            analyses
                .iter()
                .filter_map(|a| a.limit_cycle.after_revolutions)
                .reduce(f64::max)
        } else {
            None
        },
        reference_probe: probes
            .get(reference)
            .map(|p| p.name.clone())
            .unwrap_or_default(),
        dominant_frequencies: probes
            .get(reference)
            .map(|p| p.dominant_frequencies.clone())
            .unwrap_or_default(),
        subsynchronous: probes.get(reference).and_then(|p| p.subsynchronous),
        probes,
    }
}

/// Settle index of a ring speed ratio series and the run length estimated to let it settle
/// [samples]. The series is averaged over each revolution (the whirl ripples it); the settle index is
/// the first sample from which the average stays within `RING_SETTLE_BAND` of its final value.
/// The estimate fits an exponential approach to the means of the last three quarters of the run
/// in thirds: the ring settles once the band holds over `RING_SETTLED_FRACTION` of the run.
fn ring_settle(ratio: &[f64], per_revolution: usize) -> (usize, f64) {
    let n = ratio.len();
    if n < 2 * per_revolution {
        return (n.saturating_sub(1), f64::INFINITY);
    }
    let smooth: Vec<f64> = (0..n)
        .map(|i| {
            let a = i.saturating_sub(per_revolution / 2);
            let b = (a + per_revolution).min(n);
            ratio[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect();
    let last = smooth[n - 1];
    let band = RING_SETTLE_BAND * last.abs();
    let settle = smooth
        .iter()
        .rposition(|r| (r - last).abs() > band)
        .map_or(0, |i| i + 1)
        .min(n - 1);
    (settle, needed_duration(&smooth, band, last))
}

/// Run length [samples] after which the exponential approach seen in `smooth` stays within
/// `band` of its limit over the last third of the run (infinite when no such approach is seen).
fn needed_duration(smooth: &[f64], band: f64, last: f64) -> f64 {
    let n = smooth.len();
    let start = n / 4;
    let third = (n - start) / 3;
    if third < 2 {
        return f64::INFINITY;
    }
    let m = |k: usize| {
        let s = &smooth[start + k * third..start + (k + 1) * third];
        s.iter().sum::<f64>() / s.len() as f64
    };
    let (m1, m2, m3) = (m(0), m(1), m(2));
    let r = (m3 - m2) / (m2 - m1);
    if !(r > 0.0 && r < 1.0) {
        return f64::INFINITY;
    }
    // m(k) = m_inf - A r^k: the distance to the limit at the end of the run, and the time
    // constant in samples.
    let tau = third as f64 / (1.0 / r).ln();
    let remaining = ((m3 - m2) * r / (1.0 - r)).abs() + (last - m3).abs().min(band);
    // The band must hold from 2/3 of the new run on: remaining * exp(-(2/3 T' - n) / tau) <= band.
    let extra = (tau * (remaining / band).ln()).max(0.0);
    1.5 * (n as f64 + extra)
}

/// |mean of the second half - mean of the first half| / |mean of the second half|.
fn half_drift(v: &[f64]) -> f64 {
    let h = v.len() / 2;
    if h == 0 {
        return 0.0;
    }
    let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
    let (a, b) = (mean(&v[..h]), mean(&v[h..]));
    ((b - a) / b).abs()
}
