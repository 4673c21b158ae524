//! The Rosenbrock iteration matrix W = I - hd J of the rotor-bearing system, solved through its
//! structure instead of as one dense matrix.
//!
//! J is the linear rotor (A_K = M^-1 K incl. Alford, A_G = M^-1 G in the reduced coordinates)
//! plus the bearings, which act only through their journals' physical DOFs and their rings, plus
//! the unbalance's dependence on the rotor angle. Eliminating the positions (x_q = b_q + hd x_v,
//! ring positions alike, the angle is a clock) leaves for the rotor velocities
//!
//!   W0 x_v = r + hd sum_b C_b g_b,   W0 = I + hd Omega A_G + hd^2 (A_K + Omega' A_G),
//!
//! with r = b_v - hd (A_K + Omega' A_G) b_q + hd (d acc / d theta) b_theta, C_b the two M^-1
//! columns of bearing b's journal and g_b = J_b z_b its journal-force increment. g_b depends on
//! x_v only through b's journal velocities, so with S_b = W0^-1 C_b the journal velocities,
//! ring velocities and ring spins of all bearings (the "interface", 10 unknowns for two
//! torque-balance floating bushes) solve a small dense system; x_v = W0^-1 r + hd sum_b S_b g_b
//! follows. W0^-1, S_b and the journal rows of S_b depend on (hd, Omega, Omega') only and are
//! cached for a few keys, so a step at constant speed factors only the interface system.
//!
//! hd is truncated to 24 significant bits (a relative change below 6e-8: an approximate W, which
//! the W-method tolerates by construction and which is far below the Rosenbrock 4(3) error), so
//! that steps differing in their last bits share a cache entry. During a speed ramp the rotor
//! part takes Omega truncated to 10 bits (the gyroscopic term of W within 1e-3 of itself, about
//! 5e-5 of W at the turbo's steps), so a ramp refactors W0 every few tens of steps, not every
//! step. Every answer is a function of (t, y, hd) alone: a cache miss recomputes exactly what a
//! hit would have returned, so restored snapshots continue bit for bit.
//!
//! Not covered (`structured_jacobian` returns false and the integrator factors the dense J):
//! the quasi-static ring and a rub in contact (and `SystemOptions::dense_iteration_matrix`).

use super::assembly::SupportElement;
use super::SystemError;
use super::{AlfordSlot, RingSpin, RotorBearingSystem};
use crate::numeric::linalg::{
    lu_factor_in_place, lu_inverse_diagonal, lu_solve_in_place, lu_solve_in_place_recip,
};
use crate::numeric::matvec::add_scaled_columns;

/// Cached (hd, Omega, Omega') entries: equal steps inside communication intervals take a few
/// values (interval / 2, / 3, ...), the step ladder and a controller that shrinks the step add
/// some more. Eight were too few for a looser tolerance, which cycled through nine step sizes
/// and missed every time (1.5x slower at rtol 5e-3 with 1 ms intervals); a miss costs a few
/// microseconds, a lookup a few nanoseconds.
const CACHE_ENTRIES: usize = 16;

/// x with its mantissa truncated to `bits` significant bits (a relative change below 2^-bits):
/// nearby values share one cache key, and the result is a function of x alone.
fn truncated(x: f64, bits: u32) -> f64 {
    f64::from_bits(x.to_bits() & !((1u64 << (52 - bits)) - 1))
}

/// hd truncated to 24 significant bits (relative change below 6e-8).
pub(crate) fn quantised_step(hd: f64) -> f64 {
    truncated(hd, 24)
}

/// A ramp's speed truncated to 10 significant bits (relative change below 1e-3).
pub(crate) fn quantised_speed(omega: f64) -> f64 {
    truncated(omega, 10)
}

/// One bearing's share of J and of the interface.
#[derive(Debug, Clone, Copy, Default)]
struct Block {
    /// Journal x and y inside q_r.
    jx: usize,
    jy: usize,
    /// First ring state (x, y, x', y') of a dynamic floating ring.
    ring: Option<usize>,
    /// Ring spin state (torque balance).
    spin: Option<usize>,
    inv_mass: f64,
    inv_inertia: f64,
    /// Local Jacobian, rows [F_journal x, y, F_ring x, y, T_ring], columns [x_j, y_j, vx_j,
    /// vy_j, x_r, y_r, vx_r, vy_r, Omega_r].
    jac: [[f64; 9]; 5],
    /// `jac` folded onto the interface unknowns [vx_j, vy_j, vx_r, vy_r, Omega_r] at hd.
    jw: [[f64; 5]; 5],
    /// `jac` times the eliminated part of the current right-hand side (solve scratch).
    f: [f64; 5],
    /// Ring unknowns after the journal velocities: 0, 2 (ring velocity) or 3 (and its spin).
    nring: usize,
    /// R^-1 for R = I - hd D Jw_rr, D = diag(1/m, 1/m, 1/I), the ring rows on the ring unknowns
    /// (nring x nring, closed form): the per-solve work is then one small product.
    ring_inv: [[f64; 3]; 3],
    /// F = R^-1 hd D Jw_ru: the ring unknowns' response to the journal velocities (row-major
    /// nring x 2), so that r = r0 + F u with r0 = R^-1 (ring right-hand side).
    f_ring: [[f64; 2]; 3],
    /// G = Jw_uu + Jw_ur F: the journal force increment per journal velocity.
    g: [[f64; 2]; 2],
    /// Solve scratch: r0 and then the ring unknowns.
    r: [f64; 3],
}

/// What depends on (hd, Omega, Omega') only.
#[derive(Debug, Clone, Default)]
struct Entry {
    key: Option<[u64; 3]>,
    last_used: u64,
    /// W0^-1, column-major n_r x n_r.
    inv: Vec<f64>,
    /// A_K + Omega' A_G, column-major.
    aq: Vec<f64>,
    /// S = W0^-1 [C_1 .. C_B], column-major n_r x 2B.
    s: Vec<f64>,
    /// The journal rows of S, row-major 2B x 2B: ps[(2a + i) 2B + 2b + j] = S[j_a,i][2b + j].
    ps: Vec<f64>,
}

#[derive(Debug, Clone, Default)]
pub(crate) struct IterationMatrix {
    blocks: Vec<Block>,
    /// d acc / d theta at the Jacobian point (the unbalances).
    d_theta: Vec<f64>,
    omega: f64,
    omega_dot: f64,
    /// hd of the factorisation (quantised) and its cache entry.
    hd: f64,
    current: usize,
    entries: Vec<Entry>,
    /// Factorisations so far (the entries' least-recently-used order).
    clock: u64,
    /// The journal-velocity system (2 per bearing) after eliminating the rings: LU (row-major
    /// m x m) and pivots.
    m: usize,
    lu: Vec<f64>,
    piv: Vec<usize>,
    /// 1 / U's diagonal of that LU.
    inv_diag: Vec<f64>,
    /// Solve scratch.
    r: Vec<f64>,
    x: Vec<f64>,
    u: Vec<f64>,
    /// The journal force increments g_b of all bearings (2 per bearing).
    g: Vec<f64>,
    /// Miss scratch: W0 (row-major) and its pivots.
    w0: Vec<f64>,
    w0_piv: Vec<usize>,
}

impl IterationMatrix {
    /// Sized for `sys`; everything is allocated here, nothing in the step loop.
    pub(crate) fn new(sys: &RotorBearingSystem) -> IterationMatrix {
        let nr = sys.nr;
        let nb = sys.bearings.len();
        let mut blocks = Vec::with_capacity(nb);
        for b in &sys.bearings {
            let mut block = Block {
                jx: b.jx,
                jy: b.jy,
                ..Block::default()
            };
            if let SupportElement::FloatingBush { bush, ring, .. } = &b.element {
                block.ring = Some(*ring);
                block.inv_mass = 1.0 / bush.ring_mass;
                block.nring = 2;
                if let RingSpin::State(i) = b.spin {
                    block.spin = Some(i);
                    block.inv_inertia = 1.0 / bush.ring_polar_inertia;
                    block.nring = 3;
                }
            }
            blocks.push(block);
        }
        let m = 2 * nb;
        let entry = Entry {
            key: None,
            last_used: 0,
            inv: vec![0.0; nr * nr],
            aq: vec![0.0; nr * nr],
            s: vec![0.0; nr * 2 * nb],
            ps: vec![0.0; 4 * nb * nb],
        };
        IterationMatrix {
            blocks,
            d_theta: vec![0.0; nr],
            omega: 0.0,
            omega_dot: 0.0,
            hd: 0.0,
            current: 0,
            entries: vec![entry; CACHE_ENTRIES],
            clock: 0,
            m,
            lu: vec![0.0; m * m],
            piv: vec![0; m],
            inv_diag: vec![0.0; m],
            r: vec![0.0; nr],
            x: vec![0.0; nr],
            u: vec![0.0; m],
            g: vec![0.0; m],
            w0: vec![0.0; nr * nr],
            w0_piv: vec![0; nr],
        }
    }
}

impl Block {
    /// Journal force increment at u = 0: f (the eliminated positions) + Jw_ur r0.
    #[inline(always)]
    fn load0(&self, j: usize) -> f64 {
        let mut s = self.f[j];
        for i in 0..self.nring {
            s += self.jw[j][2 + i] * self.r[i];
        }
        s
    }
}

/// Inverse of the leading n x n block (n <= 3) by cofactors; None when singular. R is I plus
/// the ring films' damping times hd / m, diagonally dominant, so the closed form is accurate.
fn small_inverse(a: &[[f64; 3]; 3], n: usize) -> Option<[[f64; 3]; 3]> {
    let mut inv = [[0.0; 3]; 3];
    let ok = |det: f64| det.is_finite() && det != 0.0;
    match n {
        0 => {}
        1 => {
            if !ok(a[0][0]) {
                return None;
            }
            inv[0][0] = 1.0 / a[0][0];
        }
        2 => {
            let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            if !ok(det) {
                return None;
            }
            inv[0] = [a[1][1] / det, -a[0][1] / det, 0.0];
            inv[1] = [-a[1][0] / det, a[0][0] / det, 0.0];
        }
        _ => {
            let c = |i: usize, j: usize| {
                let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
                let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
                a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]
            };
            let det = a[0][0] * c(0, 0) + a[0][1] * c(0, 1) + a[0][2] * c(0, 2);
            if !ok(det) {
                return None;
            }
            let inv_det = 1.0 / det;
            for (i, row) in inv.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    // The inverse is the transposed cofactor matrix over det.
                    *v = c(j, i) * inv_det;
                }
            }
        }
    }
    Some(inv)
}

/// Factor the ring rows of one bearing, R = I - hd D Jw_rr, and form F = R^-1 hd D Jw_ru and
/// G = Jw_uu + Jw_ur F. False when R is singular.
fn eliminate_ring(block: &mut Block, hd: f64) -> bool {
    // Literal ring sizes unroll the small loops (the same operations, so the same bits).
    match block.nring {
        3 => eliminate_ring_sized(block, hd, 3),
        2 => eliminate_ring_sized(block, hd, 2),
        n => eliminate_ring_sized(block, hd, n),
    }
}

#[inline(always)]
fn eliminate_ring_sized(block: &mut Block, hd: f64, n: usize) -> bool {
    let scale = [block.inv_mass, block.inv_mass, block.inv_inertia];
    let mut r = [[0.0; 3]; 3];
    for i in 0..n {
        for k in 0..n {
            let id = if i == k { 1.0 } else { 0.0 };
            r[i][k] = id - hd * scale[i] * block.jw[2 + i][2 + k];
        }
    }
    match small_inverse(&r, n) {
        Some(inv) => block.ring_inv = inv,
        None => return false,
    }
    for c in 0..2 {
        for i in 0..n {
            block.f_ring[i][c] = (0..n)
                .map(|k| block.ring_inv[i][k] * hd * scale[k] * block.jw[2 + k][c])
                .sum();
        }
    }
    for j in 0..2 {
        for c in 0..2 {
            let mut s = block.jw[j][c];
            for i in 0..n {
                s += block.jw[j][2 + i] * block.f_ring[i][c];
            }
            block.g[j][c] = s;
        }
    }
    true
}

impl RotorBearingSystem {
    /// Evaluate the bearings' local Jacobians and the unbalance column at (t, y). False where
    /// the structure does not hold (quasi-static ring, a rub in contact).
    pub(crate) fn structured_jacobian_at(
        &mut self,
        t: f64,
        y: &[f64],
    ) -> Result<bool, SystemError> {
        if self.quasi_static_ring || self.dense_iteration_matrix {
            return Ok(false);
        }
        let (omega, omega_dot) = self.speed_at(t);
        // The films' Jacobians often came with the last right-hand side at this very point.
        let prepared = self.prepared.at(omega, y).is_some();
        let rub_contact = if prepared {
            self.prepared.rub_contact
        } else {
            self.rubs
                .iter()
                .any(|rb| self.rub_force(rb, y, omega).penetration > 0.0)
        };
        if rub_contact {
            return Ok(false);
        }
        // During a speed ramp every Jacobian has its own speed: the rotor part of W takes the
        // speed on a 2^-10 relative grid, so that a ramp finds its W0 cached for many steps.
        self.iteration.omega = if omega_dot != 0.0 {
            quantised_speed(omega)
        } else {
            omega
        };
        self.iteration.omega_dot = omega_dot;
        for ib in 0..self.bearings.len() {
            let fresh;
            let local = if prepared {
                &self.prepared.local[ib]
            } else {
                fresh = self.bearing_local_jacobian(ib, &self.bearings[ib], y, omega)?;
                &fresh
            };
            self.iteration.blocks[ib].jac.copy_from_slice(&local[..5]);
        }
        let it = &mut self.iteration;
        it.d_theta.fill(0.0);
        let theta = if prepared {
            self.prepared.theta_sin_cos
        } else {
            crate::numeric::elementary::sin_cos(y[self.theta])
        };
        for u in &self.unbalances {
            let (s, c) = u.angle(theta);
            let dfx = u.magnitude * (-omega * omega * s + omega_dot * c);
            let dfy = u.magnitude * (omega * omega * c + omega_dot * s);
            for ((d, cx), cy) in it.d_theta.iter_mut().zip(&u.col_x).zip(&u.col_y) {
                *d += cx * dfx + cy * dfy;
            }
        }
        Ok(true)
    }

    /// Prepare W for hd (quantised): the cached rotor part and the interface LU.
    pub(crate) fn structured_factor_for(&mut self, hd: f64) -> bool {
        let rotor = RotorPart {
            nr: self.nr,
            a_k: &self.a_k,
            a_g: &self.a_g,
            alford: &self.alford,
            boundary_cols: &self.boundary_cols,
        };
        rotor.factor_into(&mut self.iteration, hd)
    }
}

/// The linear rotor's matrices that the cached part of W is made of (borrowed beside the
/// iteration matrix, which is then updated in place).
struct RotorPart<'a> {
    nr: usize,
    a_k: &'a [f64],
    a_g: &'a [f64],
    /// The Alford couplings (their speed-dependent part of M^-1 K).
    alford: &'a [AlfordSlot],
    boundary_cols: &'a [Vec<f64>],
}

impl RotorPart<'_> {
    fn factor_into(&self, it: &mut IterationMatrix, hd: f64) -> bool {
        let hd = quantised_step(hd);
        it.hd = hd;
        let key = [hd.to_bits(), it.omega.to_bits(), it.omega_dot.to_bits()];
        it.clock += 1;
        match it.entries.iter().position(|e| e.key == Some(key)) {
            Some(i) => it.current = i,
            None => {
                // Replace the least recently used entry.
                let mut i = 0;
                for (k, e) in it.entries.iter().enumerate() {
                    if e.last_used < it.entries[i].last_used {
                        i = k;
                    }
                }
                it.entries[i].key = None;
                if !self.fill_entry(it, i, hd) {
                    return false;
                }
                it.entries[i].key = Some(key);
                it.current = i;
            }
        }
        it.entries[it.current].last_used = it.clock;
        // Fold the local Jacobians onto the interface unknowns and eliminate each ring.
        for block in &mut it.blocks {
            let j = &block.jac;
            for row in 0..5 {
                block.jw[row] = [
                    hd * j[row][0] + j[row][2],
                    hd * j[row][1] + j[row][3],
                    hd * j[row][4] + j[row][6],
                    hd * j[row][5] + j[row][7],
                    j[row][8],
                ];
            }
            if !eliminate_ring(block, hd) {
                return false;
            }
        }
        // Journal rows: u_a - hd sum_b PS_ab G_b u_b.
        let m = it.m;
        let ps = &it.entries[it.current].ps;
        let a = &mut it.lu;
        for row in 0..m {
            for (ib, bb) in it.blocks.iter().enumerate() {
                let p = &ps[row * m + 2 * ib..row * m + 2 * ib + 2];
                for k in 0..2 {
                    a[row * m + 2 * ib + k] = -hd * (p[0] * bb.g[0][k] + p[1] * bb.g[1][k]);
                }
            }
            a[row * m + row] += 1.0;
        }
        if !lu_factor_in_place(&mut it.lu, m, &mut it.piv) {
            return false;
        }
        lu_inverse_diagonal(&it.lu, m, &mut it.inv_diag);
        true
    }

    /// W0 = I + hd Omega A_G + hd^2 (A_K + Omega' A_G), its inverse, S and its journal rows.
    fn fill_entry(&self, it: &mut IterationMatrix, i: usize, hd: f64) -> bool {
        let nr = self.nr;
        let (omega, omega_dot) = (it.omega, it.omega_dot);
        let e = &mut it.entries[i];
        for r in 0..nr {
            for c in 0..nr {
                let (mut k, g) = (self.a_k[r * nr + c], self.a_g[r * nr + c]);
                for a in self.alford {
                    let ka = a.law.stiffness(omega);
                    k += ka * (a.col_x[r] * a.row_y[c] - a.col_y[r] * a.row_x[c]);
                }
                let aq = k + omega_dot * g;
                e.aq[c * nr + r] = aq;
                let id = if r == c { 1.0 } else { 0.0 };
                it.w0[r * nr + c] = id + hd * omega * g + hd * hd * aq;
            }
        }
        if !lu_factor_in_place(&mut it.w0, nr, &mut it.w0_piv) {
            return false;
        }
        for c in 0..nr {
            let col = &mut e.inv[c * nr..(c + 1) * nr];
            col.fill(0.0);
            col[c] = 1.0;
            lu_solve_in_place(&it.w0, nr, &it.w0_piv, col);
        }
        let nb2 = 2 * it.blocks.len();
        for k in 0..nb2 {
            let col = &mut e.s[k * nr..(k + 1) * nr];
            col.copy_from_slice(&self.boundary_cols[k]);
            lu_solve_in_place(&it.w0, nr, &it.w0_piv, col);
        }
        for (ia, ba) in it.blocks.iter().enumerate() {
            for (i, jrow) in [ba.jx, ba.jy].into_iter().enumerate() {
                for k in 0..nb2 {
                    e.ps[(2 * ia + i) * nb2 + k] = e.s[k * nr + jrow];
                }
            }
        }
        true
    }
}

impl RotorBearingSystem {
    /// b <- W^-1 b with the factors of `structured_factor_for`.
    pub(crate) fn structured_solve_in_place(&mut self, b: &mut [f64]) {
        let nr = self.nr;
        let theta = self.theta;
        let it = &mut self.iteration;
        let hd = it.hd;
        let e = &it.entries[it.current];
        let (bq, rest) = b.split_at_mut(nr);
        // r = b_v - hd (A_K + Omega' A_G) b_q + hd (d acc / d theta) b_theta.
        let r = &mut it.r;
        r.copy_from_slice(&rest[..nr]);
        let bt = hd * rest[theta - nr];
        for (ri, d) in r.iter_mut().zip(&it.d_theta) {
            *ri += bt * d;
        }
        add_scaled_columns(r, &e.aq, bq, -hd);
        // x = W0^-1 r.
        let x = &mut it.x;
        x.fill(0.0);
        add_scaled_columns(x, &e.inv, r, 1.0);
        // Eliminated parts of the bearings' local unknowns: f = J [b_q(j); 0; b_ring pos; 0; 0].
        for block in &mut it.blocks {
            let (qx, qy) = (bq[block.jx], bq[block.jy]);
            let (px, py) = match block.ring {
                Some(ring) => (rest[ring - nr], rest[ring + 1 - nr]),
                None => (0.0, 0.0),
            };
            for (f, j) in block.f.iter_mut().zip(&block.jac) {
                *f = j[0] * qx + j[1] * qy + j[4] * px + j[5] * py;
            }
        }
        // Each ring's r0 = R^-1 (b_ring + hd D f_ring), then the journal-velocity system.
        for bb in &mut it.blocks {
            if let Some(ring) = bb.ring {
                for i in 0..2 {
                    bb.r[i] = rest[ring + 2 + i - nr] + hd * bb.inv_mass * bb.f[2 + i];
                }
            }
            if let Some(spin) = bb.spin {
                bb.r[2] = rest[spin - nr] + hd * bb.inv_inertia * bb.f[4];
            }
            let rhs = bb.r;
            for i in 0..bb.nring {
                let row = &bb.ring_inv[i];
                bb.r[i] = row[0] * rhs[0] + row[1] * rhs[1] + row[2] * rhs[2];
            }
        }
        // The journal force increments at u = 0, load0_b = f_b + Jw_ur r0_b (once each).
        let g = &mut it.g;
        for (ib, bb) in it.blocks.iter().enumerate() {
            g[2 * ib] = bb.load0(0);
            g[2 * ib + 1] = bb.load0(1);
        }
        // u_a = x_j,a + hd sum_b PS_ab load0_b + hd sum_b PS_ab G_b u_b.
        let m = it.m;
        let u = &mut it.u;
        for (ia, ba) in it.blocks.iter().enumerate() {
            for (i, jrow) in [ba.jx, ba.jy].into_iter().enumerate() {
                let p = &e.ps[(2 * ia + i) * m..(2 * ia + i + 1) * m];
                let mut s = 0.0;
                for (pb, gb) in p.chunks_exact(2).zip(g.chunks_exact(2)) {
                    s += pb[0] * gb[0] + pb[1] * gb[1];
                }
                u[2 * ia + i] = x[jrow] + hd * s;
            }
        }
        lu_solve_in_place_recip(&it.lu, m, &it.piv, &it.inv_diag, u);
        // Rings r = r0 + F u; x_v = W0^-1 r + hd sum_b S_b g_b, g_b = load0_b + G_b u_b.
        for (ib, bb) in it.blocks.iter_mut().enumerate() {
            let ub = [u[2 * ib], u[2 * ib + 1]];
            g[2 * ib] = g[2 * ib] + bb.g[0][0] * ub[0] + bb.g[0][1] * ub[1];
            g[2 * ib + 1] = g[2 * ib + 1] + bb.g[1][0] * ub[0] + bb.g[1][1] * ub[1];
            for i in 0..bb.nring {
                bb.r[i] += bb.f_ring[i][0] * ub[0] + bb.f_ring[i][1] * ub[1];
            }
        }
        add_scaled_columns(x, &e.s, g, hd);
        // Back to the full state: x_q = b_q + hd x_v, ring positions alike, theta unchanged.
        for ((q, v), xi) in bq.iter_mut().zip(&mut rest[..nr]).zip(x.iter()) {
            *v = *xi;
            *q += hd * xi;
        }
        for bb in &it.blocks {
            if let Some(ring) = bb.ring {
                for i in 0..2 {
                    let v = bb.r[i];
                    rest[ring + 2 + i - nr] = v;
                    rest[ring + i - nr] += hd * v;
                }
            }
            if let Some(spin) = bb.spin {
                rest[spin - nr] = bb.r[2];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{RotorBearingSystem, SupportElement, SystemOptions};
    use super::quantised_step;
    use crate::model::{
        reference_model, BearingKind, LinearBearing, LinearCoefficients, RingSpeed,
    };
    use crate::ode::integrator::OdeSystem;

    /// An eccentric, moving state with the rings off centre and spinning.
    fn moving_state(sys: &RotorBearingSystem) -> Vec<f64> {
        let nr = sys.nr;
        let mut y = sys.initial_state();
        for (k, b) in sys.bearings.iter().enumerate() {
            y[b.jx] = 9e-6 + 2e-6 * k as f64;
            y[b.jy] = -12e-6;
            y[nr + b.jx] = 0.02;
            y[nr + b.jy] = -0.03;
            if let SupportElement::FloatingBush { ring, .. } = &b.element {
                y[*ring] = 15e-6;
                y[ring + 1] = -20e-6;
                y[ring + 2] = 0.01;
                y[ring + 3] = 0.015;
            }
        }
        // The shaft bent a little, so that the modal coordinates are not zero either.
        for i in 0..nr {
            y[i] += 1e-7 * ((i * 7 % 5) as f64 - 2.0);
            y[nr + i] += 1e-3 * ((i * 3 % 4) as f64 - 1.5);
        }
        y[sys.theta] = 0.7;
        y
    }

    /// The reference turbo with the bearing variant the structure distinguishes: "torque
    /// balance" and "ring speed ratio" floating bushes, or "seized + linear" (the first bush
    /// seized, the second bearing linear).
    fn bearing_variant(case: &str) -> RotorBearingSystem {
        let mut model = reference_model();
        for (k, b) in model.bearings.iter_mut().enumerate() {
            let BearingKind::FloatingBush(fb) = &mut b.kind else {
                panic!("the reference turbo has floating bushes")
            };
            match case {
                "torque balance" => fb.ring_speed = RingSpeed::TorqueBalance,
                "ring speed ratio" => fb.ring_speed = RingSpeed::Ratio(0.2),
                _ if k == 0 => fb.seized = true,
                _ => {
                    b.kind = BearingKind::Linear(LinearBearing {
                        table: vec![LinearCoefficients {
                            speed: 0.0,
                            k: [[2e6, 3e5], [-4e5, 1.5e6]],
                            c: [[300.0, 20.0], [-10.0, 250.0]],
                        }],
                    })
                }
            }
        }
        RotorBearingSystem::new(&model, &SystemOptions::default()).unwrap()
    }

    /// The structured solve against the dense W = I - hd J with the same (quantised) hd: the
    /// residual of W x = b, for every bearing variant the structure distinguishes.
    #[test]
    fn structured_solve_inverts_the_dense_iteration_matrix() {
        let cases = ["torque balance", "ring speed ratio", "seized + linear"];
        for case in cases {
            let mut sys = bearing_variant(case);
            // A speed ramp, anchored at the Jacobian's time so that its speed (9000 rad/s) lies
            // on the ramp's speed grid: the dense W is then the structured one exactly.
            let t = 1e-3;
            sys.set_speed(9000.0, 400.0, t);
            assert_eq!(super::quantised_speed(9000.0), 9000.0);
            let n = sys.state_len();
            let y = moving_state(&sys);
            let mut jac = vec![0.0; n * n];
            assert!(sys.jacobian(t, &y, &mut jac).unwrap());
            assert!(sys.structured_jacobian(t, &y).unwrap(), "{case}");
            for hd in [3e-6, 7.3e-6, 3e-6] {
                assert!(sys.structured_factor(hd), "{case}");
                let hq = quantised_step(hd);
                assert!(((hq - hd) / hd).abs() < 6e-8);
                let b: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.1).collect();
                let mut x = b.clone();
                sys.structured_solve(&mut x);
                // Residual W x - b, row by row against the row's scale.
                for r in 0..n {
                    let mut wx = x[r];
                    let mut scale = x[r].abs() + b[r].abs();
                    for c in 0..n {
                        let term = hq * jac[r * n + c] * x[c];
                        wx -= term;
                        scale += term.abs();
                    }
                    assert!(
                        (wx - b[r]).abs() <= 1e-11 * scale.max(1e-300),
                        "{case}, hd {hd}: row {r}: W x = {wx}, b = {}",
                        b[r]
                    );
                }
            }
        }
    }

    /// The bearing Jacobians and reports that come with `rhs_preparing_jacobian` are those of a
    /// separate evaluation, bit for bit; a different state, a speed change or a viscosity change
    /// is never served from them.
    #[test]
    fn prepared_bearing_jacobians_and_reports_equal_fresh_ones() {
        let cases = ["torque balance", "seized + linear"];
        for case in cases {
            let mut sys = bearing_variant(case);
            sys.set_speed(9000.0, 0.0, 0.0);
            let n = sys.state_len();
            let y = moving_state(&sys);
            let fresh = |sys: &RotorBearingSystem, y: &[f64]| -> Vec<String> {
                (0..sys.bearings.len())
                    .map(|ib| {
                        let j = sys.bearing_local_jacobian(ib, &sys.bearings[ib], y, 9000.0);
                        let mut guess = [0.0; 2];
                        let r = sys.bearing_forces(
                            &sys.bearings[ib],
                            y,
                            None,
                            None,
                            9000.0,
                            &mut guess,
                        );
                        format!("{:?} {:?}", j.unwrap(), r.unwrap())
                    })
                    .collect()
            };
            let want = fresh(&sys, &y);
            let (mut f_plain, mut f_prep) = (vec![0.0; n], vec![0.0; n]);
            sys.rhs(0.0, &y, &mut f_plain).unwrap();
            sys.rhs_preparing_jacobian(0.0, &y, &mut f_prep).unwrap();
            assert_eq!(format!("{f_plain:?}"), format!("{f_prep:?}"), "{case}");
            let local = sys.prepared.at(9000.0, &y).expect("prepared at this point");
            for (ib, w) in want.iter().enumerate() {
                let r = sys.bearing_report(ib, 0.0, &y).unwrap();
                assert_eq!(&format!("{:?} {r:?}", local[ib]), w, "{case}");
            }
            // Not served for another state, another speed or after a viscosity change.
            let mut y2 = y.clone();
            y2[sys.nr] += 1e-9;
            assert!(sys.prepared.at(9000.0, &y2).is_none());
            assert!(sys.prepared.at(9000.5, &y).is_none());
            sys.set_viscosity_scales(0, 1.0, 1.0).unwrap();
            assert!(sys.prepared.at(9000.0, &y).is_some(), "unchanged oil");
            sys.set_viscosity_scales(0, 1.1, 1.1).unwrap();
            assert!(sys.prepared.at(9000.0, &y).is_none());
            sys.rhs_preparing_jacobian(0.0, &y, &mut f_prep).unwrap();
            // Re-anchoring the same constant speed keeps them; another speed does not.
            sys.set_speed(9000.0, 0.0, 1e-3);
            assert!(sys.prepared.at(9000.0, &y).is_some());
            sys.set_speed(9100.0, 0.0, 1e-3);
            assert!(sys.prepared.at(9000.0, &y).is_none());
        }
    }

    #[test]
    fn ramp_speeds_share_a_grid_within_a_thousandth() {
        let mut w = 3000.0;
        while w < 60000.0 {
            let q = super::quantised_speed(w);
            assert!(q <= w && (w - q) / w < 1e-3, "{w} -> {q}");
            assert_eq!(super::quantised_speed(q), q);
            w *= 1.0137;
        }
        // A spool-up's consecutive step speeds mostly share one W0.
        assert_eq!(
            super::quantised_speed(10471.2),
            super::quantised_speed(10471.6)
        );
    }

    /// Where the structure does not hold, the integrator is told to use the dense Jacobian.
    #[test]
    fn quasi_static_ring_and_rub_contact_fall_back_to_the_dense_jacobian() {
        let model = reference_model();
        let opts = SystemOptions {
            quasi_static_ring: true,
            ..SystemOptions::default()
        };
        let mut sys = RotorBearingSystem::new(&model, &opts).unwrap();
        sys.set_speed(9000.0, 0.0, 0.0);
        let y = sys.initial_state();
        assert!(!sys.structured_jacobian(0.0, &y).unwrap());

        let mut model = reference_model();
        for r in &mut model.rubs {
            r.clearance = 1e-6;
        }
        let mut sys = RotorBearingSystem::new(&model, &SystemOptions::default()).unwrap();
        sys.set_speed(9000.0, 0.0, 0.0);
        let y = moving_state(&sys);
        assert!(sys.rub_report(0, 0.0, &y).penetration > 0.0);
        assert!(!sys.structured_jacobian(0.0, &y).unwrap());
        // Also when the bearing Jacobians were prepared with the right-hand side there.
        let mut dy = vec![0.0; y.len()];
        sys.rhs_preparing_jacobian(0.0, &y, &mut dy).unwrap();
        assert!(sys.prepared.at(9000.0, &y).is_some());
        assert!(!sys.structured_jacobian(0.0, &y).unwrap());
    }
}
