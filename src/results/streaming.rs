//! Trailing-window estimators for a running simulation (the FMU's running outputs): fed one sample
//! at a time, with every buffer allocated when the estimator is built, so that feeding and
//! reading allocate nothing.
//!
//! - `HermiteResampler`: turns knots (t, position, velocity) at arbitrary times (the integrator's
//!   landing points) into samples on a uniform grid by cubic Hermite interpolation;
//! - `SampleRing`: the last `capacity` uniform samples of a few channels (the estimators' state);
//! - `SlidingExtent`: running peak-to-peak of planar orbits along a fan of directions
//!   (monotonic deques: amortised O(1) per sample), giving p-p x, p-p y and the orbit diameter;
//! - `WhirlEstimator`: dominant forward sub-synchronous line of z = x + i y over the ring
//!   (Hann-windowed, zero-padded FFT, peak refined on the windowed DTFT).
//!
//! Pure numerics: no simulator, no FMI types.

use super::fft::{dtft_moments, dtft_peak, twiddle_table, Complex, Complex64};
use rustfft::{Fft, FftPlanner};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

/// Cubic Hermite resampling onto the grid t_k = origin + k dt (k = 0, 1, ...). Knots must come
/// in increasing time; every grid time in (previous knot, new knot] is emitted once, the first
/// knot emits the grid point it sits on (if any).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HermiteResampler {
    origin: f64,
    dt: f64,
    /// Index of the next grid time to emit.
    next: u64,
    channels: usize,
    has_knot: bool,
    last_t: f64,
    last_p: Vec<f64>,
    last_v: Vec<f64>,
    #[serde(skip)]
    scratch: Vec<f64>,
}

impl HermiteResampler {
    pub fn new(origin: f64, dt: f64, channels: usize) -> Self {
        HermiteResampler {
            origin,
            dt,
            next: 0,
            channels,
            has_knot: false,
            last_t: origin,
            last_p: vec![0.0; channels],
            last_v: vec![0.0; channels],
            scratch: vec![0.0; channels],
        }
    }

    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Grid time of sample `k`.
    pub fn grid_time(&self, k: u64) -> f64 {
        self.origin + k as f64 * self.dt
    }

    /// Re-create the scratch buffer after deserialization (allocates; not for the hot path).
    pub fn restore_buffers(&mut self) {
        self.scratch.resize(self.channels, 0.0);
    }

    /// Add a knot; `emit` receives every new uniform sample (values per channel) in order.
    /// `p` and `v` must have `channels` entries (extra entries are ignored).
    pub fn push_knot(&mut self, t: f64, p: &[f64], v: &[f64], mut emit: impl FnMut(&[f64])) {
        let n = self.channels.min(p.len()).min(v.len());
        // Grid points within this tolerance of a knot are taken at the knot.
        let tol = 1e-6 * self.dt;
        if !self.has_knot {
            let k0 = ((t - self.origin) / self.dt - 1e-6).ceil().max(0.0) as u64;
            self.next = k0;
            if (self.grid_time(k0) - t).abs() <= tol {
                emit(&p[..n]);
                self.next += 1;
            }
        } else {
            let (t0, h) = (self.last_t, t - self.last_t);
            while self.grid_time(self.next) <= t + tol {
                let tk = self.grid_time(self.next);
                if h <= 0.0 || (tk - t).abs() <= tol {
                    self.scratch[..n].copy_from_slice(&p[..n]);
                } else {
                    let s = ((tk - t0) / h).clamp(0.0, 1.0);
                    let (s2, s3) = (s * s, s * s * s);
                    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
                    let h10 = s3 - 2.0 * s2 + s;
                    let h01 = -2.0 * s3 + 3.0 * s2;
                    let h11 = s3 - s2;
                    hermite(
                        &mut self.scratch[..n],
                        [h00, h * h10, h01, h * h11],
                        [&self.last_p[..n], &self.last_v[..n], &p[..n], &v[..n]],
                    );
                }
                emit(&self.scratch[..n]);
                self.next += 1;
            }
        }
        self.has_knot = true;
        self.last_t = t;
        self.last_p[..n].copy_from_slice(&p[..n]);
        self.last_v[..n].copy_from_slice(&v[..n]);
    }
}

/// out = w0 p0 + w1 v0 + w2 p1 + w3 v1 per channel: slices of their own, so that the compiler
/// knows `out` aliases none of them (the loop vectorises).
fn hermite(out: &mut [f64], w: [f64; 4], [p0, v0, p1, v1]: [&[f64]; 4]) {
    let terms = p0.iter().zip(v0).zip(p1.iter().zip(v1));
    for (o, ((a, b), (c, d))) in out.iter_mut().zip(terms) {
        *o = w[0] * a + w[1] * b + w[2] * c + w[3] * d;
    }
}

/// The last `capacity` samples of `channels` channels, oldest overwritten first. Samples are
/// numbered by a running sequence number (0 for the first ever pushed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleRing {
    channels: usize,
    capacity: usize,
    /// Slot-major: slot s holds channels at [s * channels, (s + 1) * channels).
    data: Vec<f64>,
    /// Sequence number of the next sample.
    next: u64,
    /// Slot of the next sample (= next % capacity, kept so reads need no division).
    head: usize,
}

impl SampleRing {
    pub fn new(capacity: usize, channels: usize) -> Self {
        let capacity = capacity.max(1);
        SampleRing {
            channels,
            capacity,
            data: vec![0.0; capacity * channels],
            next: 0,
            head: 0,
        }
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn channels(&self) -> usize {
        self.channels
    }

    /// Samples held (at most the capacity).
    pub fn len(&self) -> usize {
        (self.next.min(self.capacity as u64)) as usize
    }

    pub fn is_empty(&self) -> bool {
        self.next == 0
    }

    pub fn is_full(&self) -> bool {
        self.next >= self.capacity as u64
    }

    /// Sequence number of the next sample (= samples pushed so far).
    pub fn next_sequence(&self) -> u64 {
        self.next
    }

    /// Sequence number of the oldest sample held.
    pub fn oldest_sequence(&self) -> u64 {
        self.next - self.len() as u64
    }

    /// Append one sample (`values` has one entry per channel; missing ones read as 0).
    pub fn push(&mut self, values: &[f64]) {
        let slot = self.head;
        let row = &mut self.data[slot * self.channels..(slot + 1) * self.channels];
        for (i, r) in row.iter_mut().enumerate() {
            *r = values.get(i).copied().unwrap_or(0.0);
        }
        self.next += 1;
        self.head = if slot + 1 == self.capacity {
            0
        } else {
            slot + 1
        };
    }

    /// Channel `c` of sample `seq` (must be held: oldest_sequence() <= seq < next_sequence()).
    pub fn value(&self, seq: u64, c: usize) -> f64 {
        // Samples held are at most `capacity` back from the head: no division needed.
        let back = (self.next - seq) as usize;
        let slot = if back <= self.head {
            self.head - back
        } else {
            self.head + self.capacity - back
        };
        self.data[slot * self.channels + c]
    }

    /// The held samples as slot-major rows, oldest first: the rows from the oldest slot to the
    /// end of the buffer, then those before it.
    pub fn rows_oldest_first(&self) -> (&[f64], &[f64]) {
        let c = self.channels;
        if self.is_full() {
            let (before, after) = self.data.split_at(self.head * c);
            (after, before)
        } else {
            (&self.data[..self.head * c], &[])
        }
    }

    /// The held samples of channel `c`, oldest first.
    pub fn channel(&self, c: usize) -> impl Iterator<Item = f64> + '_ {
        (self.oldest_sequence()..self.next).map(move |s| self.value(s, c))
    }

    pub fn clear(&mut self) {
        self.next = 0;
        self.head = 0;
    }
}

/// Running extent (max - min over the samples of a `SampleRing`) of planar orbits projected on
/// `directions` directions theta_j = j pi / directions (j = 0 is x; with an even count,
/// j = directions / 2 is y). The largest projected extent is the orbit diameter (the largest
/// distance between two samples) from below, within the factor cos(pi / (2 directions)).
///
/// Sliding max/min by blocks (van Herk / Gil-Werman): the sample sequence is cut into blocks of
/// `capacity` samples (block b holds sequence numbers b n .. (b + 1) n). The window (the ring's
/// last n samples) is the tail of the previous block plus the head of the current one, so its
/// max is max(suffix max of the previous block at the head's length, running max of the head).
/// The running max costs one comparison per sample and lane; the suffix maxima are computed in
/// one backward pass over the block's stored projections when it completes. Each lane (orbit, direction) is branch-free and contiguous, so the per-sample work is
/// a few vectorisable loops; the values are exactly the max and min of the window's samples.
#[derive(Debug, Clone)]
pub struct SlidingExtent {
    /// (x channel, y channel) of each orbit in the ring.
    pairs: Vec<(usize, usize)>,
    /// cos and sin of each direction (separate arrays: the projections vectorise).
    cos: Vec<f64>,
    sin: Vec<f64>,

    /// Block length = window length = ring capacity.
    capacity: usize,
    /// Samples in the current block (0 .. capacity).
    head_len: usize,
    /// A completed block precedes the current one.
    has_tail: bool,
    /// Running max / min of the current block per lane (lane = orbit * directions + direction).
    head_max: Vec<f64>,
    head_min: Vec<f64>,
    /// Suffix max / min of the previous block: entry k * lanes + lane covers offsets k .. n.
    /// Rows below the head's length are out of the window's reach: there `tail_max` holds the
    /// current block's projections instead.
    tail_max: Vec<f64>,
    tail_min: Vec<f64>,
}

impl SlidingExtent {
    /// For orbits `pairs` of a ring with `capacity` samples (`directions` >= 2). Allocates
    /// 2 x capacity x lanes values for the suffix extrema.
    pub fn new(pairs: &[(usize, usize)], directions: usize, capacity: usize) -> Self {
        let d = directions.max(2);
        let capacity = capacity.max(1);
        let dirs: Vec<(f64, f64)> = (0..d)
            .map(|j| {
                let a = j as f64 * PI / d as f64;
                // Exact axes: the p-p of x and y must be exactly max - min.
                if 2 * j == d {
                    (0.0, 1.0)
                } else if j == 0 {
                    (1.0, 0.0)
                } else {
                    (a.cos(), a.sin())
                }
            })
            .collect();
        let lanes = pairs.len() * d;
        SlidingExtent {
            pairs: pairs.to_vec(),
            cos: dirs.iter().map(|d| d.0).collect(),
            sin: dirs.iter().map(|d| d.1).collect(),

            capacity,
            head_len: 0,
            has_tail: false,
            head_max: vec![f64::NEG_INFINITY; lanes],
            head_min: vec![f64::INFINITY; lanes],
            tail_max: vec![f64::NEG_INFINITY; capacity * lanes],
            tail_min: vec![f64::INFINITY; capacity * lanes],
        }
    }

    pub fn directions(&self) -> usize {
        self.cos.len()
    }

    fn lanes(&self) -> usize {
        self.head_max.len()
    }

    /// Project sample `seq` of `ring` onto every lane, into `out`.
    fn project(
        (pairs, cos, sin): (&[(usize, usize)], &[f64], &[f64]),
        ring: &SampleRing,
        seq: u64,
        out: &mut [f64],
    ) {
        let d = cos.len();
        for (&(cx, cy), o) in pairs.iter().zip(out.chunks_exact_mut(d)) {
            let (x, y) = (ring.value(seq, cx), ring.value(seq, cy));
            for ((o, &c), &s) in o.iter_mut().zip(cos).zip(sin) {
                *o = x * c + y * s;
            }
        }
    }

    /// Take in the newest sample of `ring` (call after every `ring.push`; the ring's capacity
    /// must be the one given to `new`).
    pub fn update(&mut self, ring: &SampleRing) {
        if ring.is_empty() {
            return;
        }
        debug_assert_eq!(ring.capacity(), self.capacity);
        self.absorb(ring, ring.next_sequence() - 1);
        if self.head_len == self.capacity {
            self.fill_tail(0);
        }
    }

    /// Add sample `seq` to the head's running extrema, and keep its projections in the tail's
    /// row at its offset: the window no longer reaches that row of the previous block, and the
    /// block's completion turns the rows into suffix extrema without projecting again.
    fn absorb(&mut self, ring: &SampleRing, seq: u64) {
        let lanes = self.lanes();
        let row = self.head_len * lanes..(self.head_len + 1) * lanes;
        let args = AbsorbLanes {
            projected: &mut self.tail_max[row],
            hi: &mut self.head_max,
            lo: &mut self.head_min,
            cos: &self.cos,
            sin: &self.sin,
            pairs: &self.pairs,
            ring,
            seq,
        };
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { absorb_lanes_avx2(args) };
            self.head_len += 1;
            return;
        }
        absorb_lanes(args);
        self.head_len += 1;
    }

    /// The block is complete, its projections stored in the tail's rows `from` .. n: turn them
    /// into suffix extrema (row k covers offsets k .. n), and start an empty head.
    fn fill_tail(&mut self, from: usize) {
        let lanes = self.lanes();
        // Row by row (contiguous), the running extrema in the head's buffers.
        let (hi, lo) = (&mut self.head_max, &mut self.head_min);
        hi.fill(f64::NEG_INFINITY);
        lo.fill(f64::INFINITY);
        let rows = self
            .tail_max
            .chunks_exact_mut(lanes)
            .zip(self.tail_min.chunks_exact_mut(lanes));
        for (th, tl) in rows.skip(from).rev() {
            suffix_row(hi, lo, th, tl);
        }
        hi.fill(f64::NEG_INFINITY);
        lo.fill(f64::INFINITY);
        self.head_len = 0;
        self.has_tail = true;
    }

    /// Rebuild from the samples held in `ring` (after restoring a saved ring): the same state as
    /// if every sample had been fed through `update`.
    pub fn rebuild(&mut self, ring: &SampleRing) {
        self.head_max.fill(f64::NEG_INFINITY);
        self.head_min.fill(f64::INFINITY);
        self.head_len = 0;
        self.has_tail = false;
        let (n, next) = (self.capacity as u64, ring.next_sequence());
        if ring.capacity() != self.capacity || next == 0 {
            return;
        }
        let head = next % n;
        if next >= n {
            // The ring holds the previous block from offset `head` on (all the window can still
            // reach of it), then the current block's head.
            let lanes = self.lanes();
            let block_start = next - head - n;
            for k in head as usize..self.capacity {
                let row = k * lanes..(k + 1) * lanes;
                Self::project(
                    (&self.pairs, &self.cos, &self.sin),
                    ring,
                    block_start + k as u64,
                    &mut self.tail_max[row],
                );
            }
            self.fill_tail(head as usize);
        }
        for seq in next - head..next {
            self.absorb(ring, seq);
        }
    }

    /// (max, min) of lane `i` over the window.
    fn lane_extrema(&self, i: usize) -> (f64, f64) {
        let (mut hi, mut lo) = (self.head_max[i], self.head_min[i]);
        if self.has_tail {
            let k = self.head_len * self.lanes() + i;
            (hi, lo) = (hi.max(self.tail_max[k]), lo.min(self.tail_min[k]));
        }
        (hi, lo)
    }

    /// `extent` of every (orbit, direction) lane at once into `out` (orbit-major; as many as
    /// `out` holds).
    pub fn extents_into(&self, ring: &SampleRing, out: &mut [f64]) {
        let lanes = self.lanes();
        let n = out.len().min(lanes);
        if ring.is_empty() {
            out[..n].fill(0.0);
            return;
        }
        let (hi, lo) = (&self.head_max[..n], &self.head_min[..n]);
        if self.has_tail {
            let row = self.head_len * lanes;
            let (th, tl) = (&self.tail_max[row..row + n], &self.tail_min[row..row + n]);
            for i in 0..n {
                let (h, l) = (hi[i].max(th[i]), lo[i].min(tl[i]));
                out[i] = if h >= l { h - l } else { 0.0 };
            }
        } else {
            for i in 0..n {
                out[i] = if hi[i] >= lo[i] { hi[i] - lo[i] } else { 0.0 };
            }
        }
    }

    /// max - min of orbit `pair` along direction `dir` over the ring's samples (0 when empty).
    pub fn extent(&self, ring: &SampleRing, pair: usize, dir: usize) -> f64 {
        if ring.is_empty() {
            return 0.0;
        }
        let (hi, lo) = self.lane_extrema(pair * self.cos.len() + dir);
        if hi >= lo {
            hi - lo
        } else {
            0.0
        }
    }

    /// Peak-to-peak of the x channel of orbit `pair`.
    pub fn peak_to_peak_x(&self, ring: &SampleRing, pair: usize) -> f64 {
        self.extent(ring, pair, 0)
    }

    /// Peak-to-peak of the y channel (needs an even direction count).
    pub fn peak_to_peak_y(&self, ring: &SampleRing, pair: usize) -> f64 {
        self.extent(ring, pair, self.cos.len() / 2)
    }

    /// Largest projected extent: the orbit diameter within cos(pi / (2 directions)) below.
    pub fn diameter(&self, ring: &SampleRing, pair: usize) -> f64 {
        (0..self.cos.len())
            .map(|d| self.extent(ring, pair, d))
            .fold(0.0, f64::max)
    }
}

/// Lanes of `absorb`: the tail row taking the projections, the head's running max and min,
/// the directions' cosines and sines, the orbits' (x, y) channels, and the sample.
struct AbsorbLanes<'a> {
    projected: &'a mut [f64],
    hi: &'a mut [f64],
    lo: &'a mut [f64],
    cos: &'a [f64],
    sin: &'a [f64],
    pairs: &'a [(usize, usize)],
    ring: &'a SampleRing,
    seq: u64,
}

/// Projection and running extrema of every lane. Plain multiplies and adds (no fused
/// multiply-add) and selects: the vector and scalar builds give the same values.
#[inline(always)]
fn absorb_lanes(l: AbsorbLanes) {
    if l.cos.len() == DIRECTIONS_UNROLLED {
        absorb_orbits::<DIRECTIONS_UNROLLED>(l);
    } else {
        absorb_orbits_any(l);
    }
}

/// The running outputs' direction count: their orbits' lanes as fixed-size arrays, which the
/// compiler unrolls into whole vector registers.
const DIRECTIONS_UNROLLED: usize = 12;

#[inline(always)]
fn absorb_orbits<const D: usize>(l: AbsorbLanes) {
    let (Ok(cos), Ok(sin)) = (<&[f64; D]>::try_from(l.cos), <&[f64; D]>::try_from(l.sin)) else {
        return;
    };
    let orbits = l
        .projected
        .chunks_exact_mut(D)
        .zip(l.hi.chunks_exact_mut(D))
        .zip(l.lo.chunks_exact_mut(D))
        .zip(l.pairs);
    for (((o, h), w), &(cx, cy)) in orbits {
        let (Ok(o), Ok(h), Ok(w)) = (
            <&mut [f64; D]>::try_from(o),
            <&mut [f64; D]>::try_from(h),
            <&mut [f64; D]>::try_from(w),
        ) else {
            return;
        };
        let (x, y) = (l.ring.value(l.seq, cx), l.ring.value(l.seq, cy));
        // Whole arrays computed before they are stored: no store can alias a later load, so
        // the compiler keeps them in vector registers.
        let v: [f64; D] = std::array::from_fn(|j| x * cos[j] + y * sin[j]);
        let high: [f64; D] = std::array::from_fn(|j| if v[j] > h[j] { v[j] } else { h[j] });
        let low: [f64; D] = std::array::from_fn(|j| if v[j] < w[j] { v[j] } else { w[j] });
        (*o, *h, *w) = (v, high, low);
    }
}

#[inline(always)]
fn absorb_orbits_any(l: AbsorbLanes) {
    let d = l.cos.len();
    let orbits = l
        .projected
        .chunks_exact_mut(d)
        .zip(l.hi.chunks_exact_mut(d))
        .zip(l.lo.chunks_exact_mut(d))
        .zip(l.pairs);
    for (((o, h), w), &(cx, cy)) in orbits {
        let (x, y) = (l.ring.value(l.seq, cx), l.ring.value(l.seq, cy));
        for j in 0..d {
            let v = x * l.cos[j] + y * l.sin[j];
            o[j] = v;
            h[j] = if v > h[j] { v } else { h[j] };
            w[j] = if v < w[j] { v } else { w[j] };
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn absorb_lanes_avx2(lanes: AbsorbLanes) {
    absorb_lanes(lanes);
}

/// One row of the suffix pass: running extrema `hi`, `lo` take in the projections in `th`,
/// which become the row's suffix max, and `tl` its suffix min (4-wide AVX2 where the CPU has
/// it: selects only, the same values).
fn suffix_row(hi: &mut [f64], lo: &mut [f64], th: &mut [f64], tl: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above).
        unsafe { suffix_row_avx2(hi, lo, th, tl) };
        return;
    }
    suffix_row_lanes(hi, lo, th, tl);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn suffix_row_avx2(hi: &mut [f64], lo: &mut [f64], th: &mut [f64], tl: &mut [f64]) {
    suffix_row_lanes(hi, lo, th, tl);
}

/// A function of its own so that the four slices are known not to overlap (the loop
/// vectorises).
#[inline(always)]
fn suffix_row_lanes(hi: &mut [f64], lo: &mut [f64], th: &mut [f64], tl: &mut [f64]) {
    for (((h, l), t), u) in hi.iter_mut().zip(lo.iter_mut()).zip(th).zip(tl) {
        let v = *t;
        *h = if v > *h { v } else { *h };
        *l = if v < *l { v } else { *l };
        (*t, *u) = (*h, *l);
    }
}

/// Settings of the sub-synchronous whirl search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WhirlSearch {
    /// Band searched, as fractions of the running speed.
    pub min_ratio: f64,
    pub max_ratio: f64,
    /// A line counts when its amplitude is at least `threshold` x the synchronous (1x) amplitude
    /// ...
    pub threshold: f64,
    /// ... and at least this absolute amplitude [signal unit].
    pub floor: f64,
}

impl Default for WhirlSearch {
    fn default() -> Self {
        WhirlSearch {
            min_ratio: 0.05,
            max_ratio: 0.95,
            threshold: 0.1,
            floor: 1e-9,
        }
    }
}

/// Result of one whirl estimate. `frequency` and `ratio` are 0 when no forward sub-synchronous
/// line passes the thresholds (`amplitude` is then the largest candidate's amplitude, or 0).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WhirlEstimate {
    /// Frequency of the dominant forward sub-synchronous line [Hz].
    pub frequency: f64,
    /// frequency / running frequency.
    pub ratio: f64,
    /// Radius of that forward circular whirl component [signal unit].
    pub amplitude: f64,
    /// Radius of the forward synchronous (1x) component [signal unit].
    pub synchronous_amplitude: f64,
}

/// Planned FFTs, indexed by log2 of the length minus one.
#[derive(Clone)]
struct FftPlans(Vec<Arc<dyn Fft<f64>>>);

impl std::fmt::Debug for FftPlans {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FftPlans(lengths 2 to {})", 1usize << self.0.len())
    }
}

impl FftPlans {
    fn up_to(m: usize) -> FftPlans {
        let mut planner = FftPlanner::new();
        FftPlans(
            (1..=m.trailing_zeros())
                .map(|b| planner.plan_fft_forward(1 << b))
                .collect(),
        )
    }

    fn scratch_len(&self) -> usize {
        self.0
            .iter()
            .map(|p| p.get_inplace_scratch_len())
            .max()
            .unwrap_or(0)
    }

    /// Transform every consecutive chunk of length `len` (a planned power of two) in `data`.
    fn forward(&self, len: usize, data: &mut [Complex64], scratch: &mut [Complex64]) {
        if len >= 2 {
            self.0[len.trailing_zeros() as usize - 1].process_with_scratch(data, scratch);
        }
    }
}

/// Whirl line search over the samples of two channels (x, y) of a full `SampleRing`.
#[derive(Debug, Clone)]
pub struct WhirlEstimator {
    pub search: WhirlSearch,
    window: Vec<f64>,
    window_sum: f64,
    /// Windowed, mean-free samples (length = ring capacity).
    z: Vec<Complex>,
    /// The same samples' real and imaginary parts as separate arrays (the DTFT vectorises).
    z_re: Vec<f64>,
    z_im: Vec<f64>,
    /// Zero-padded spectrum (power of two >= 2 x capacity).
    spectrum: Vec<Complex64>,
    /// exp(-2 pi i k / spectrum length), k < length / 2: the recombination's twiddle factors.
    twiddles: Vec<Complex>,
    /// Forward FFTs of every power-of-two length 2 .. spectrum length, planned here so that an
    /// estimate allocates nothing, and their shared scratch.
    plans: FftPlans,
    scratch: Vec<Complex64>,
    /// The low bins of the spectrum (the searched band and its neighbours).
    bins: Vec<Complex>,
}

impl WhirlEstimator {
    /// For rings of `capacity` samples (>= 8).
    pub fn new(capacity: usize, search: WhirlSearch) -> Self {
        let n = capacity.max(8);
        // Periodic-free symmetric Hann over the n samples.
        let window: Vec<f64> = (0..n)
            .map(|k| 0.5 - 0.5 * (2.0 * PI * (k as f64 + 0.5) / n as f64).cos())
            .collect();
        let window_sum = window.iter().sum();
        let m = (2 * n).next_power_of_two();
        let twiddles = twiddle_table(m);
        let plans = FftPlans::up_to(m);
        let scratch = vec![Complex64::default(); plans.scratch_len()];
        WhirlEstimator {
            search,
            window,
            window_sum,
            z: vec![(0.0, 0.0); n],
            z_re: vec![0.0; n],
            z_im: vec![0.0; n],
            spectrum: vec![Complex64::default(); m],
            twiddles,
            plans,
            scratch,
            bins: vec![(0.0, 0.0); m],
        }
    }

    /// Bins 0 .. count of the DFT of the zero-padded samples (length = spectrum length m) into
    /// `bins`, by transform decomposition: with L >= count a power of two and P = m / L,
    /// X[k] = sum_r W^(r k) Y_r[k] (W = exp(-2 pi i / m)), where Y_r is the L-point DFT of the
    /// samples r, r + P, r + 2P, ... So P short FFTs and count x P products instead of one
    /// m-point FFT: the whirl band holds a few dozen of the m bins. Uses `spectrum` as scratch.
    fn low_bins(&mut self, count: usize) {
        let m = self.spectrum.len();
        let n = self.z.len();
        let count = count.min(m);
        let l = count.next_power_of_two().max(2);
        let c64 = |v: Complex| Complex64::new(v.0, v.1);
        if l >= m {
            for (s, z) in self.spectrum.iter_mut().zip(&self.z) {
                *s = c64(*z);
            }
            self.spectrum[n..].fill(Complex64::default());
            self.plans.forward(m, &mut self.spectrum, &mut self.scratch);
            for (b, s) in self.bins[..count].iter_mut().zip(&self.spectrum) {
                *b = (s.re, s.im);
            }
            return;
        }
        let p = m / l;
        for (r, y) in self.spectrum.chunks_exact_mut(l).enumerate() {
            for (q, v) in y.iter_mut().enumerate() {
                *v = self
                    .z
                    .get(r + p * q)
                    .map_or(Complex64::default(), |z| c64(*z));
            }
        }
        // All P transforms in one call.
        self.plans.forward(l, &mut self.spectrum, &mut self.scratch);
        let half = m / 2;
        for (k, bin) in self.bins[..count].iter_mut().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (r, y) in self.spectrum.chunks_exact(l).enumerate() {
                let j = r * k; // < P L = m
                let w = if j < half {
                    self.twiddles[j]
                } else {
                    let t = self.twiddles[j - half];
                    (-t.0, -t.1)
                };
                let v = y[k];
                re += v.re * w.0 - v.im * w.1;
                im += v.re * w.1 + v.im * w.0;
            }
            *bin = (re, im);
        }
    }

    /// |windowed DTFT| / window sum of the stored samples at `f` [Hz]: the radius of a forward
    /// circular component at exactly f (negative f: backward).
    fn amplitude_at(&self, f: f64, dt: f64) -> f64 {
        let [s] = dtft_moments::<1>(&self.z_re, &self.z_im, 2.0 * PI * f * dt);
        (s.0 * s.0 + s.1 * s.1).sqrt() / self.window_sum
    }

    /// Dominant forward sub-synchronous whirl of z = x + i y (channels `cx`, `cy`), sampled every
    /// `dt` [s], at running frequency `running_hz` [Hz]. Needs a full ring of the capacity given
    /// to `new` and running_hz > 0; otherwise (or with non-finite samples) returns all zeros.
    pub fn estimate(
        &mut self,
        ring: &SampleRing,
        cx: usize,
        cy: usize,
        dt: f64,
        running_hz: f64,
    ) -> WhirlEstimate {
        let n = self.z.len();
        if ring.len() != n
            || !(running_hz > 0.0 && running_hz.is_finite())
            || dt.is_nan()
            || dt <= 0.0
        {
            return WhirlEstimate::default();
        }
        // The held samples oldest first, as rows of the ring's channels.
        let rows = || {
            let (old, new) = ring.rows_oldest_first();
            let c = ring.channels();
            old.chunks_exact(c).chain(new.chunks_exact(c))
        };
        let (mut mx, mut my) = (0.0, 0.0);
        for row in rows() {
            mx += row[cx];
            my += row[cy];
        }
        (mx, my) = (mx / n as f64, my / n as f64);
        if !(mx.is_finite() && my.is_finite()) {
            return WhirlEstimate::default();
        }
        for (k, row) in rows().enumerate() {
            let w = self.window[k];
            self.z[k] = (w * (row[cx] - mx), w * (row[cy] - my));
            (self.z_re[k], self.z_im[k]) = self.z[k];
        }
        let sync = self.amplitude_at(running_hz, dt);
        let mut result = WhirlEstimate {
            synchronous_amplitude: sync,
            ..WhirlEstimate::default()
        };

        let m = self.spectrum.len();
        let df = 1.0 / (m as f64 * dt);
        // Hann main lobe half width: 2 / T. Stay clear of the mean (DC) and of the 1x line.
        let lobe = 2.0 / (n as f64 * dt);
        let f_lo = (self.search.min_ratio * running_hz).max(lobe);
        let f_hi = (self.search.max_ratio * running_hz)
            .min(running_hz - lobe)
            .min(0.5 / dt - lobe);
        if f_hi <= f_lo {
            return result;
        }
        let k_lo = ((f_lo / df).ceil() as usize).max(1);
        let k_hi = ((f_hi / df).floor() as usize).min(m / 2 - 1);
        if k_hi < k_lo {
            return result;
        }
        self.low_bins(k_hi + 2);
        let mag = |k: usize| -> f64 {
            let (re, im) = self.bins[k];
            (re * re + im * im).sqrt()
        };
        let mut best: Option<(usize, f64)> = None;
        for k in k_lo..=k_hi {
            let a = mag(k);
            if a >= mag(k - 1) && a >= mag(k + 1) && best.is_none_or(|(_, b)| a > b) {
                best = Some((k, a));
            }
        }
        let Some((k, _)) = best else {
            return result;
        };
        // Parabola through the log magnitudes of the three bins for the start, then Newton
        // steps on the DTFT itself within the neighbouring bins.
        let (a, b, c) = (
            mag(k - 1).max(1e-300).ln(),
            mag(k).max(1e-300).ln(),
            mag(k + 1).max(1e-300).ln(),
        );
        let den = a - 2.0 * b + c;
        let delta = if den < 0.0 {
            (0.5 * (a - c) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        let (f, magnitude) = dtft_peak(
            &self.z_re,
            &self.z_im,
            dt,
            (k - 1) as f64 * df,
            (k + 1) as f64 * df,
            (k as f64 + delta) * df,
        );
        let amplitude = magnitude / self.window_sum;
        result.amplitude = amplitude;
        if amplitude >= self.search.threshold * sync && amplitude >= self.search.floor {
            result.frequency = f;
            result.ratio = f / running_hz;
        }
        result
    }
}

#[cfg(test)]
mod tests;
