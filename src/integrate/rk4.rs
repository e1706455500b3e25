//! Classic fourth-order Runge–Kutta with a fixed step on a global time grid (the paper's method,
//! Δt = 1.5e-5 s; DESIGN §5).
//!
//! Tableau (Kutta 1901; Hairer, Nørsett & Wanner, *Solving ODEs I*, Table II.1.2):
//! `c = (0, ½, ½, 1)`, `a₂₁ = a₃₂ = ½`, `a₄₃ = 1`, `b = (⅙, ⅓, ⅓, ⅙)`.
//!
//! **Global grid.** Steps run between grid points `t_k = t_origin + k·h` with `k` an integer
//! counter (never an accumulated sum), so advancing `0 → T` in one call or in many calls whose end
//! times lie on the grid gives bit-identical results. A grid step always uses the step `h` itself and
//! starts at the recomputed `t_k`, whatever the caller's `t` holds within the snap tolerance.
//! When `t_end` falls strictly between grid points, the last step is shortened to land on `t_end`,
//! and the next call first takes a short step from there to the next grid point, then continues on
//! the grid. The grid origin is the start time of the first `advance` after construction or
//! `reset` (or set explicitly with [`Rk4::set_origin`]).
//!
//! **Snap tolerance.** A time within `1e-9·h + 4ε·|t|` (ε = `f64::EPSILON`) of a grid point counts as
//! being on that grid point, and a remaining interval of at most that length counts as arrived:
//! `*t` is set to `t_end` without a sliver step (a time shift ≤ 1e-9·h, far below the method's
//! error; the `4ε·|t|` term covers the rounding of a caller's `t_end` computed as a sum of
//! communication steps).
//!
//! **Stability.** For `y' = λy` one step multiplies by `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`,
//! `z = λh`. On the imaginary axis (undamped modes) `|R(iy)|² = 1 − y⁶/72 + y⁸/576`, so the step is
//! stable exactly for `|y| ≤ 2√2 ≈ 2.828` ([`rk4_stability_limit`]). The number 2.785 quoted in
//! DESIGN §5 is the *negative real axis* limit (root of `x³ − 4x² + 12x − 24 = 0`,
//! [`rk4_real_axis_limit`]); it is conservative for lightly damped modes, but not the imaginary-axis
//! value. For a damped mode use [`rk4_max_stable_step`].
//!
//! **Modal (exponential) form.** [`Rk4::new_modal`] builds the same grid integrator, but for a
//! system that declares [`Oscillators`] it takes the exponential RK4 step of Cox & Matthews
//! (*Exponential time differencing for stiff systems*, J. Comput. Phys. 176, 2002, "ETDRK4"; in
//! the φ-function form of Hochbruck & Ostermann, *Exponential integrators*, Acta Numerica 2010):
//! with `f = L y + N(t, y)`, L the block-diagonal oscillator matrix, `E(τ) = e^{τL}` and
//! `φₖ` as in [`oscillator_phi`] (2×2 per oscillator),
//! `k₁ = N(t, y)`, `a = E(h/2) y + (h/2)φ₁(hL/2) k₁`, `k₂ = N(t + h/2, a)`,
//! `b = E(h/2) y + (h/2)φ₁(hL/2) k₂`, `k₃ = N(t + h/2, b)`,
//! `c = E(h/2) a + (h/2)φ₁(hL/2)(2k₃ − k₁)`, `k₄ = N(t + h, c)`,
//! `y⁺ = E(h) y + h[(φ₁ − 3φ₂ + 4φ₃) k₁ + (2φ₂ − 4φ₃)(k₂ + k₃) + (−φ₂ + 4φ₃) k₄]` (φ at hL).
//! It is exact for the oscillators alone and for constant forcing of them (the quasi-static
//! response of a stiff mode comes out right at any ωh, which the simpler integrating-factor
//! (Lawson) form gets wrong: tried first, 40–70× less accurate on the drop), fourth order for a
//! non-stiff N, and reduces to classic RK4 where L = 0. The step is then no longer limited by the
//! highest retained mode, only by what stays in N. `N = f − L y` is formed from the system's full
//! `rhs`. When the system declares no oscillators (e.g. a rotor held by its drive before the
//! drop), the step is classic RK4.

use super::{
    check_call, first_non_finite, IntegrationError, OdeSystem, Oscillators, Stats,
    INTERNAL_STATE_LEN,
};

/// `e^{τA}` for `A = [[0, 1], [−ω², −c]]` (ω² = `omega2` ≥ 0, c = `damping` ≥ 0): the exact
/// propagator of `ẍ + c ẋ + ω² x = 0` over τ, row-major `[m11, m12, m21, m22]` acting on (x, v).
///
/// With σ = c/2 and λ² = ω² − σ²: `e^{−στ} [[C + σS, S], [−ω² S, C − σS]]`, where `C = cos λτ`,
/// `S = sin(λτ)/λ` (underdamped), `cosh`/`sinh` with |λ| (overdamped, in a form that cannot
/// overflow), and their series in λ²τ² when |λ²τ²| < 1e-6 (rigid-body modes, critical damping;
/// the first omitted term is below 1e-19).
pub fn oscillator_propagator(omega2: f64, damping: f64, tau: f64) -> [f64; 4] {
    let sigma = 0.5 * damping;
    let lam2 = omega2 - sigma * sigma;
    let z = lam2 * tau * tau;
    let (c, s) = if z.abs() < 1e-6 {
        // C = 1 − z/2 + z²/24, S = τ(1 − z/6 + z²/120).
        (
            1.0 - z / 2.0 + z * z / 24.0,
            tau * (1.0 - z / 6.0 + z * z / 120.0),
        )
    } else if lam2 > 0.0 {
        let l = lam2.sqrt();
        ((l * tau).cos(), (l * tau).sin() / l)
    } else {
        // Overdamped: e^{−στ}cosh(mτ) and e^{−στ}sinh(mτ) overflow separately for large mτ
        // although their products are finite; written with the slow rate σ − m = ω²/(σ + m)
        // (no cancellation) and q = e^{−2mτ} ≤ 1 instead.
        let m = (-lam2).sqrt();
        let slow = omega2 / (sigma + m);
        let base = 0.5 * (-slow * tau).exp();
        let q = (-2.0 * m * tau).exp();
        let es = -base * (-2.0 * m * tau).exp_m1() / m;
        return [
            base * ((1.0 + sigma / m) - q * slow / m),
            es,
            -omega2 * es,
            base * (-slow / m + q * (1.0 + sigma / m)),
        ];
    };
    let e = (-sigma * tau).exp();
    [
        e * (c + sigma * s),
        e * s,
        -e * omega2 * s,
        e * (c - sigma * s),
    ]
}

/// `(x, v) ← M (x, v)` for a row-major 2×2 `m`.
#[inline(always)]
fn apply(m: &[f64; 4], x: f64, v: f64) -> (f64, f64) {
    (m[0] * x + m[1] * v, m[2] * x + m[3] * v)
}

/// Row-major 2×2 product `a·b`.
fn mat_mul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] + a[1] * b[2],
        a[0] * b[1] + a[1] * b[3],
        a[2] * b[0] + a[3] * b[2],
        a[2] * b[1] + a[3] * b[3],
    ]
}

/// `Σ cᵢ Mᵢ` of row-major 2×2 matrices.
fn mat_comb(terms: &[(f64, &[f64; 4])]) -> [f64; 4] {
    let mut r = [0.0; 4];
    for (c, m) in terms {
        for (ri, mi) in r.iter_mut().zip(m.iter()) {
            *ri += c * mi;
        }
    }
    r
}

const IDENTITY: [f64; 4] = [1.0, 0.0, 0.0, 1.0];

/// `φ₀ … φ₃` of τA for the oscillator matrix `A = [[0, 1], [−ω², −c]]`, row-major on (x, v):
/// `φ₀(z) = e^z`, `φₖ(z) = (φₖ₋₁(z) − 1/(k−1)!)/z`, i.e. `φₖ(M) = Σⱼ Mʲ/(j+k)!`.
///
/// Computed on the balanced matrix `M = τ S A S⁻¹ = τ[[0, ω], [−ω, −c]]` (S = diag(1, 1/ω);
/// ‖M‖ ~ max(ωτ, cτ), where τA itself has the entry τω², large even for slow modes; M = τA for
/// ω = 0), by scaling and squaring (Skaflestad & Wright, *The scaling and modified squaring
/// method for matrix functions related to the exponential*, Appl. Numer. Math. 59, 2009): the
/// Taylor series (30 terms) at X = M/2^s with ‖X‖∞ ≤ 0.5, then s doublings
/// `φ₀(2X) = φ₀(X)²`, `φₖ(2X) = 2^{−k}[φ₀(X)φₖ(X) + Σ_{j=1..k} φⱼ(X)/(k−j)!]`; then transformed back
/// with S. Accurate for any damping (under-, over-, critically damped, damped rigid modes).
/// ω², c ≥ 0 and τ finite are the caller's to ensure ([`planes_fit`] checks them).
pub fn oscillator_phi(omega2: f64, damping: f64, tau: f64) -> [[f64; 4]; 4] {
    let w = omega2.sqrt();
    let m = if w > 0.0 {
        [0.0, w * tau, -w * tau, -damping * tau]
    } else {
        [0.0, tau, 0.0, -damping * tau]
    };
    let norm = (m[0].abs() + m[1].abs()).max(m[2].abs() + m[3].abs());
    let mut squarings = 0;
    let mut scale = 1.0;
    while norm * scale > 0.5 && squarings < 1000 {
        scale *= 0.5;
        squarings += 1;
    }
    let x = m.map(|v| v * scale);
    // Taylor series at X.
    let mut phi = [[0.0; 4]; 4];
    let mut power = IDENTITY;
    let mut inv_fact = [1.0; 34];
    for n in 1..inv_fact.len() {
        inv_fact[n] = inv_fact[n - 1] / n as f64;
    }
    for j in 0..30 {
        for (k, p) in phi.iter_mut().enumerate() {
            for (pi, qi) in p.iter_mut().zip(power.iter()) {
                *pi += qi * inv_fact[j + k];
            }
        }
        power = mat_mul(&power, &x);
    }
    // Doublings back to M.
    for _ in 0..squarings {
        let [p0, p1, p2, p3] = phi;
        let (e1, e2, e3) = (mat_mul(&p0, &p1), mat_mul(&p0, &p2), mat_mul(&p0, &p3));
        phi = [
            mat_mul(&p0, &p0),
            mat_comb(&[(0.5, &e1), (0.5, &p1)]),
            mat_comb(&[(0.25, &e2), (0.25, &p1), (0.25, &p2)]),
            mat_comb(&[(0.125, &e3), (0.0625, &p1), (0.125, &p2), (0.125, &p3)]),
        ];
    }
    if w > 0.0 {
        phi.map(|x| [x[0], x[1] / w, x[2] * w, x[3]])
    } else {
        phi
    }
}

/// The exponential-RK4 coefficients of one oscillator for one step h, row-major 2×2 each:
/// `[E(h/2), (h/2)φ₁(hA/2), E(h), h(φ₁ − 3φ₂ + 4φ₃), h(2φ₂ − 4φ₃), h(−φ₂ + 4φ₃)]` (the last
/// three at hA), see the module docs.
fn etd_coefficients(omega2: f64, damping: f64, h: f64) -> [[f64; 4]; 6] {
    let half = oscillator_phi(omega2, damping, 0.5 * h);
    let full = oscillator_phi(omega2, damping, h);
    let [_, p1, p2, p3] = &full;
    // The exponentials from the closed form (exact to rounding), the φ's from the doublings.
    [
        oscillator_propagator(omega2, damping, 0.5 * h),
        mat_comb(&[(0.5 * h, &half[1])]),
        oscillator_propagator(omega2, damping, h),
        mat_comb(&[(h, p1), (-3.0 * h, p2), (4.0 * h, p3)]),
        mat_comb(&[(2.0 * h, p2), (-4.0 * h, p3)]),
        mat_comb(&[(-h, p2), (4.0 * h, p3)]),
    ]
}

/// Exponential-RK4 coefficients of every oscillator for one step size, and the oscillators they
/// were made for.
#[derive(Debug, Clone, Default)]
struct EtdCoefficients {
    hs: f64,
    omega2: Vec<f64>,
    damping: Vec<f64>,
    coef: Vec<[[f64; 4]; 6]>,
}

impl EtdCoefficients {
    fn with_capacity(n: usize) -> Self {
        EtdCoefficients {
            hs: f64::NAN,
            omega2: Vec::with_capacity(n),
            damping: Vec::with_capacity(n),
            coef: Vec::with_capacity(n),
        }
    }

    /// Make these the coefficients of `osc` for step `hs`; recomputed only if either changed.
    /// Stays within the capacity reserved at construction, so it never allocates.
    fn prepare(&mut self, osc: &Oscillators<'_>, hs: f64) {
        if hs == self.hs && self.omega2 == osc.omega2 && self.damping == osc.damping {
            return;
        }
        self.hs = hs;
        self.omega2.clear();
        self.omega2.extend_from_slice(osc.omega2);
        self.damping.clear();
        self.damping.extend_from_slice(osc.damping);
        self.coef.clear();
        for (&w2, &c) in osc.omega2.iter().zip(osc.damping) {
            self.coef.push(etd_coefficients(w2, c, hs));
        }
    }
}

/// Whether a declaration (with at least one oscillator and one plane) is usable: one damping per
/// ω², all finite and ≥ 0, m ≤ dim, and the windows `[x0, x0 + m)` and `[v0, v0 + m)` of every
/// plane inside a state of length `dim` and disjoint from each other and from those of the other
/// planes (at most four): what [`two_windows`] and the reserved buffers rely on.
fn planes_fit(osc: &Oscillators<'_>, dim: usize) -> bool {
    let m = osc.omega2.len();
    if osc.damping.len() != m || m == 0 || m > dim {
        return false;
    }
    let valid = |x: &f64| x.is_finite() && *x >= 0.0;
    if !osc.omega2.iter().all(valid) || !osc.damping.iter().all(valid) {
        return false;
    }
    let mut windows: [(usize, usize); 8] = [(0, 0); 8];
    if 2 * osc.planes.len() > windows.len() {
        return false;
    }
    for (p, &(x0, v0)) in osc.planes.iter().enumerate() {
        windows[2 * p] = (x0, x0.saturating_add(m));
        windows[2 * p + 1] = (v0, v0.saturating_add(m));
    }
    let w = &windows[..2 * osc.planes.len()];
    w.iter().all(|&(a, b)| b <= dim && a <= b)
        && w.iter()
            .enumerate()
            .all(|(i, &(a, b))| w[i + 1..].iter().all(|&(c, d)| b <= c || d <= a))
}

/// The two disjoint windows `s[a..a + m]` and `s[b..b + m]` (mutable), for `a ≠ b` that
/// [`planes_fit`] has checked.
#[inline(always)]
fn two_windows(s: &mut [f64], a: usize, b: usize, m: usize) -> (&mut [f64], &mut [f64]) {
    if a < b {
        let (lo, hi) = s.split_at_mut(b);
        (&mut lo[a..a + m], &mut hi[..m])
    } else {
        let (lo, hi) = s.split_at_mut(a);
        let (wb, wa) = (&mut lo[b..b + m], &mut hi[..m]);
        (wa, wb)
    }
}

/// What the modal form keeps between steps: the coefficients for the grid step and for the last
/// two off-grid (shortened) steps (a call ending off the grid takes one onto its end, the next
/// one back onto the grid, and a periodic master repeats that pair), and the oscillator planes.
#[derive(Debug, Clone)]
struct ModalCache {
    grid: EtdCoefficients,
    partial: [EtdCoefficients; 2],
    /// The partial slot to overwrite next.
    next_partial: usize,
    planes: Vec<(usize, usize)>,
    /// The oscillators' part of the second stage state, kept for the fourth.
    stage_a: Vec<[f64; 2]>,
}

/// Largest grid index |k| [`Rk4::advance`] accepts (2^52: every integer up to it is exact in f64).
const MAX_GRID_INDEX: f64 = 4_503_599_627_370_496.0;

/// Relative (to h) snap tolerance of the time grid; see the module docs.
const GRID_SNAP_REL: f64 = 1e-9;

/// Stability limit of classic RK4 on the imaginary axis: `|R(iωh)| ≤ 1` iff `ω·h ≤ 2√2`
/// (≈ 2.8284271). Use it for undamped modes: the largest stable step for a mode of angular
/// frequency ω [rad/s] is `2√2/ω`.
pub fn rk4_stability_limit() -> f64 {
    2.0 * std::f64::consts::SQRT_2
}

/// Stability limit of classic RK4 on the negative real axis: `|R(−x)| ≤ 1` iff `x ≤ 2.7852935634…`,
/// the real root of `x³ − 4x² + 12x − 24 = 0` (the "2.78" of DESIGN §5).
pub fn rk4_real_axis_limit() -> f64 {
    2.785_293_563_405_282
}

/// `|R(z)|` of classic RK4 at `z = re + i·im` (the one-step amplification of `y' = λy`, `z = λh`).
pub fn rk4_amplification(re: f64, im: f64) -> f64 {
    // R(z) = 1 + z(1 + z/2(1 + z/3(1 + z/4))), in complex arithmetic on (re, im) pairs.
    let mul = |(a, b): (f64, f64), (c, d): (f64, f64)| (a * c - b * d, a * d + b * c);
    let z = (re, im);
    let mut p = (1.0 + re / 4.0, im / 4.0);
    let q = mul(z, p);
    p = (1.0 + q.0 / 3.0, q.1 / 3.0);
    let q = mul(z, p);
    p = (1.0 + q.0 / 2.0, q.1 / 2.0);
    let q = mul(z, p);
    (1.0 + q.0).hypot(q.1)
}

/// Largest RK4 step [s] that is stable for a linear mode `ẍ + 2ζωẋ + ω²x = 0` of angular frequency
/// `omega` [rad/s] and damping ratio `zeta` ≥ 0 (eigenvalues `λ = ω(−ζ ± i√(1−ζ²))`, or real for
/// ζ > 1). Returns `+∞` for ω = 0 and NaN for negative or non-finite arguments.
///
/// ζ = 0 gives exactly `2√2/ω`. Otherwise the first crossing of `|R(λh)| = 1` along the ray of λ
/// is found by a scan in steps of 1e-3 in `|λ|h` followed by bisection to full precision
/// (deterministic, about 4000 evaluations of `R`: call it at set-up, not per step).
pub fn rk4_max_stable_step(omega: f64, zeta: f64) -> f64 {
    if !(omega.is_finite() && zeta.is_finite()) || omega < 0.0 || zeta < 0.0 {
        return f64::NAN;
    }
    if omega == 0.0 {
        return f64::INFINITY;
    }
    if zeta == 0.0 {
        return rk4_stability_limit() / omega;
    }
    if zeta >= 1.0 {
        // Real eigenvalues; the fastest is −ω(ζ + √(ζ²−1)).
        let fastest = omega * (zeta + (zeta * zeta - 1.0).sqrt());
        return rk4_real_axis_limit() / fastest;
    }
    // Unit direction of λ/|λ| (|λ| = ω for an underdamped mode).
    let (dr, di) = (-zeta, (1.0 - zeta * zeta).sqrt());
    let unstable = |r: f64| rk4_amplification(r * dr, r * di) > 1.0;
    let scan = 1e-3;
    let mut lo = 0.0;
    let mut hi = scan;
    while !unstable(hi) {
        lo = hi;
        hi += scan;
        if hi > 10.0 {
            // The RK4 region lies inside |z| < 3; cannot happen, kept as a guard.
            return f64::NAN;
        }
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo / omega
}

/// Fixed-step classic RK4 on a global grid `t_k = t_origin + k·h`. Work buffers are allocated once
/// here for the given dimension.
#[derive(Debug, Clone)]
pub struct Rk4 {
    /// Step h [s].
    h: f64,
    /// Grid origin t_origin [s]; `None` until the first `advance` fixes it at its start time.
    origin: Option<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    ytmp: Vec<f64>,
    ynew: Vec<f64>,
    stats: Stats,
    /// Exponential (ETDRK4) form ([`Rk4::new_modal`]); `None` for classic RK4.
    modal: Option<Box<ModalCache>>,
}

impl Rk4 {
    /// The modal (exponential, ETDRK4) form of RK4 for `dim` states with step `h` [s]: see the
    /// module docs. Work space for up to `dim` oscillators is reserved here.
    pub fn new_modal(dim: usize, h: f64) -> Result<Self, IntegrationError> {
        let mut rk = Rk4::new(dim, h)?;
        rk.modal = Some(Box::new(ModalCache {
            grid: EtdCoefficients::with_capacity(dim),
            partial: [
                EtdCoefficients::with_capacity(dim),
                EtdCoefficients::with_capacity(dim),
            ],
            next_partial: 0,
            planes: Vec::with_capacity(dim),
            stage_a: Vec::with_capacity(dim),
        }));
        Ok(rk)
    }

    /// Whether this is the modal (exponential) form.
    pub fn is_modal(&self) -> bool {
        self.modal.is_some()
    }

    /// An RK4 integrator for `dim` states with step `h` [s] (> 0, finite).
    pub fn new(dim: usize, h: f64) -> Result<Self, IntegrationError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrationError::InvalidSettings {
                what: "RK4 step size must be positive and finite",
            });
        }
        Ok(Rk4 {
            h,
            origin: None,
            k1: vec![0.0; dim],
            k2: vec![0.0; dim],
            k3: vec![0.0; dim],
            k4: vec![0.0; dim],
            ytmp: vec![0.0; dim],
            ynew: vec![0.0; dim],
            stats: Stats::default(),
            modal: None,
        })
    }

    /// State dimension.
    pub fn dim(&self) -> usize {
        self.k1.len()
    }

    /// The fixed step h [s].
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// The grid origin [s], if fixed.
    pub fn origin(&self) -> Option<f64> {
        self.origin
    }

    /// Fix the grid origin [s] (`None`: the next `advance` fixes it at its start time).
    pub fn set_origin(&mut self, origin: Option<f64>) -> Result<(), IntegrationError> {
        if matches!(origin, Some(o) if !o.is_finite()) {
            return Err(IntegrationError::InvalidSettings {
                what: "RK4 grid origin must be finite",
            });
        }
        self.origin = origin;
        Ok(())
    }

    /// Work counters since construction or the last `reset`.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Forget the grid origin and zero the statistics.
    pub fn reset(&mut self) {
        self.origin = None;
        self.stats = Stats::default();
    }

    /// `[grid origin [s] (NaN = not yet fixed), step h [s]]`. The step is included only so that
    /// [`Rk4::set_internal_state`] can refuse a state saved with a different step.
    pub fn internal_state(&self) -> [f64; INTERNAL_STATE_LEN] {
        [self.origin.unwrap_or(f64::NAN), self.h]
    }

    /// Restore [`Rk4::internal_state`]; fails if it was saved with a different step.
    pub fn set_internal_state(
        &mut self,
        s: [f64; INTERNAL_STATE_LEN],
    ) -> Result<(), IntegrationError> {
        if s[1] != self.h {
            return Err(IntegrationError::InvalidSettings {
                what: "RK4 internal state was saved with a different step size",
            });
        }
        if s[0].is_infinite() {
            return Err(IntegrationError::InvalidSettings {
                what: "RK4 grid origin must be finite",
            });
        }
        self.origin = if s[0].is_nan() { None } else { Some(s[0]) };
        Ok(())
    }

    /// Grid point `t_k = t_origin + k·h`: the one expression used everywhere, so that a grid time
    /// is bit-identical however it is reached.
    #[inline]
    fn grid(&self, origin: f64, k: i64) -> f64 {
        origin + k as f64 * self.h
    }

    /// Snap tolerance at time `t`, see the module docs.
    #[inline]
    fn snap(&self, t: f64) -> f64 {
        GRID_SNAP_REL * self.h + 4.0 * f64::EPSILON * t.abs()
    }

    /// `(k, on_grid)`: on grid point k (within the snap tolerance), or strictly between k and k+1.
    fn locate(&self, origin: f64, t: f64) -> (i64, bool) {
        let x = (t - origin) / self.h;
        let kr = x.round() as i64;
        if (t - self.grid(origin, kr)).abs() <= self.snap(t) {
            return (kr, true);
        }
        let mut k = x.floor() as i64;
        while self.grid(origin, k + 1) <= t {
            k += 1;
        }
        while self.grid(origin, k) > t {
            k -= 1;
        }
        (k, false)
    }

    /// Advance `y` from `*t` to `t_end` on the grid; on success `*t == t_end` exactly.
    /// On error `*t` and `y` hold the start of the failing step.
    pub fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
    ) -> Result<(), IntegrationError> {
        check_call(self.dim(), sys, *t, y, t_end)?;
        let h = self.h;
        let origin = *self.origin.get_or_insert(*t);
        // Grid indices are exact integers in f64 and i64 only below 2^52; beyond it `locate`
        // could not find the grid point (a corrupt or foreign origin, or an absurd time).
        if !(((*t - origin) / h).abs() < MAX_GRID_INDEX
            && ((t_end - origin) / h).abs() < MAX_GRID_INDEX)
        {
            return Err(IntegrationError::InvalidSettings {
                what: "time is more than 2^52 steps from the RK4 grid origin",
            });
        }
        let snap = self.snap(t_end);
        if t_end - *t <= snap {
            *t = t_end;
            return Ok(());
        }
        let (mut k, mut on_grid) = self.locate(origin, *t);
        loop {
            // On the grid, start from the recomputed t_k (not the caller's t, which may differ by
            // up to the snap tolerance) so the arithmetic is the same however t_k was reached.
            let t_start = if on_grid { self.grid(origin, k) } else { *t };
            let t_next = self.grid(origin, k + 1);
            if t_next <= t_end + snap {
                let hs = if on_grid { h } else { t_next - t_start };
                self.step(sys, *t, t_start, hs, y)?;
                k += 1;
                on_grid = true;
                if t_end - t_next <= snap {
                    *t = t_end;
                    return Ok(());
                }
                *t = t_next;
            } else {
                // t_end strictly inside (t_start, t_next): a short step onto it.
                self.step(sys, *t, t_start, t_end - t_start, y)?;
                *t = t_end;
                return Ok(());
            }
        }
    }

    /// One RK4 step of size `hs` from `(t0, y)`, written back into `y` only if everything is
    /// finite. `t_report` is the caller's current time, named in a failure. The modal form takes
    /// the exponential step whenever the system declares oscillators.
    fn step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t_report: f64,
        t0: f64,
        hs: f64,
        y: &mut [f64],
    ) -> Result<(), IntegrationError> {
        let Some(mut cache) = self.modal.take() else {
            return self.classic_step(sys, t_report, t0, hs, y);
        };
        let result = match sys.oscillators() {
            Some(osc) if osc.omega2.is_empty() || osc.planes.is_empty() => {
                self.classic_step(sys, t_report, t0, hs, y)
            }
            Some(osc) if !planes_fit(&osc, self.k1.len()) => Err(IntegrationError::InvalidSettings {
                what: "declared oscillators do not fit the state (windows out of range or overlapping, or a negative or non-finite coefficient)",
            }),
            Some(osc) => {
                // Which coefficient set: the grid's, a partial slot holding hs, or the older one.
                let slot = if hs == self.h {
                    None
                } else if let Some(i) = cache.partial.iter().position(|p| p.hs == hs) {
                    cache.next_partial = 1 - i;
                    Some(i)
                } else {
                    let i = cache.next_partial;
                    cache.next_partial = 1 - i;
                    Some(i)
                };
                match slot {
                    None => cache.grid.prepare(&osc, hs),
                    Some(i) => cache.partial[i].prepare(&osc, hs),
                }
                if cache.planes.as_slice() != osc.planes {
                    cache.planes.clear();
                    cache.planes.extend_from_slice(osc.planes);
                }
                let ModalCache {
                    grid,
                    partial,
                    planes,
                    stage_a,
                    ..
                } = &mut *cache;
                let props = match slot {
                    None => &*grid,
                    Some(i) => &partial[i],
                };
                self.etd_step(props, planes, stage_a, sys, t_report, t0, hs, y)
            }
            None => self.classic_step(sys, t_report, t0, hs, y),
        };
        // The box moves back (no allocation), on success and on error alike.
        self.modal = Some(cache);
        result
    }

    /// The exponential RK4 step of the module docs, with the oscillators' coefficients `props`
    /// for this step size, their `planes` (checked by [`planes_fit`]), and `stage_a` to keep the
    /// second stage in. The oscillator loops run over windows of the state vectors, one per
    /// plane, so that they index without bounds checks.
    #[allow(clippy::too_many_arguments)]
    fn etd_step<S: OdeSystem + ?Sized>(
        &mut self,
        props: &EtdCoefficients,
        planes: &[(usize, usize)],
        stage_a: &mut Vec<[f64; 2]>,
        sys: &mut S,
        t_report: f64,
        t0: f64,
        hs: f64,
        y: &mut [f64],
    ) -> Result<(), IntegrationError> {
        let half = 0.5 * hs;
        let h6 = hs / 6.0;
        let fail = |index: usize, what: &'static str| IntegrationError::NonFinite {
            time: t_report,
            index,
            what,
        };
        let m = props.coef.len();
        let coef = &props.coef[..m];
        let (omega2, damping) = (&props.omega2[..m], &props.damping[..m]);
        // N = f − L y at the stage state `ys`: L y is (v, −ω² x − c v) on each oscillator.
        let nonlinear = |k: &mut [f64], ys: &[f64]| {
            for &(x0, v0) in planes {
                let (kx, kv) = two_windows(k, x0, v0, m);
                let (yx, yv) = (&ys[x0..x0 + m], &ys[v0..v0 + m]);
                for i in 0..m {
                    kx[i] -= yv[i];
                    kv[i] += omega2[i] * yx[i] + damping[i] * yv[i];
                }
            }
        };
        stage_a.clear();
        stage_a.resize(planes.len() * m, [0.0; 2]);

        // Stage 1 at y; stage 2 at a = E(h/2) y + (h/2)φ₁ k1 (classic: y + h/2 k1).
        self.stats.rhs_evals += 1;
        sys.rhs_recorded(t0, y, &mut self.k1);
        nonlinear(&mut self.k1, y);
        if let Some(i) = first_non_finite(&self.k1) {
            return Err(fail(i, "derivative"));
        }
        sys.accept(t0, y);
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k1) {
            *yt = yi + half * ki;
        }
        for (p, &(x0, v0)) in planes.iter().enumerate() {
            let (tx, tv) = two_windows(&mut self.ytmp, x0, v0, m);
            let (yx, yv) = (&y[x0..x0 + m], &y[v0..v0 + m]);
            let (kx, kv) = (&self.k1[x0..x0 + m], &self.k1[v0..v0 + m]);
            let sa = &mut stage_a[p * m..(p + 1) * m];
            for i in 0..m {
                let (ex, ev) = apply(&coef[i][0], yx[i], yv[i]);
                let (px, pv) = apply(&coef[i][1], kx[i], kv[i]);
                (tx[i], tv[i]) = (ex + px, ev + pv);
                sa[i] = [tx[i], tv[i]];
            }
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + half, &self.ytmp, &mut self.k2);
        nonlinear(&mut self.k2, &self.ytmp);
        if let Some(i) = first_non_finite(&self.k2) {
            return Err(fail(i, "derivative"));
        }
        // Stage 3 at b = E(h/2) y + (h/2)φ₁ k2 (classic: y + h/2 k2).
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k2) {
            *yt = yi + half * ki;
        }
        for &(x0, v0) in planes {
            let (tx, tv) = two_windows(&mut self.ytmp, x0, v0, m);
            let (yx, yv) = (&y[x0..x0 + m], &y[v0..v0 + m]);
            let (kx, kv) = (&self.k2[x0..x0 + m], &self.k2[v0..v0 + m]);
            for i in 0..m {
                let (ex, ev) = apply(&coef[i][0], yx[i], yv[i]);
                let (px, pv) = apply(&coef[i][1], kx[i], kv[i]);
                (tx[i], tv[i]) = (ex + px, ev + pv);
            }
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + half, &self.ytmp, &mut self.k3);
        nonlinear(&mut self.k3, &self.ytmp);
        if let Some(i) = first_non_finite(&self.k3) {
            return Err(fail(i, "derivative"));
        }
        // Stage 4 at E(h/2) a + (h/2)φ₁ (2 k3 − k1) (classic: y + h k3).
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k3) {
            *yt = yi + hs * ki;
        }
        for (p, &(x0, v0)) in planes.iter().enumerate() {
            let (tx, tv) = two_windows(&mut self.ytmp, x0, v0, m);
            let (k1x, k1v) = (&self.k1[x0..x0 + m], &self.k1[v0..v0 + m]);
            let (k3x, k3v) = (&self.k3[x0..x0 + m], &self.k3[v0..v0 + m]);
            let sa = &stage_a[p * m..(p + 1) * m];
            for i in 0..m {
                let [ax, av] = sa[i];
                let (ex, ev) = apply(&coef[i][0], ax, av);
                let (px, pv) = apply(&coef[i][1], 2.0 * k3x[i] - k1x[i], 2.0 * k3v[i] - k1v[i]);
                (tx[i], tv[i]) = (ex + px, ev + pv);
            }
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + hs, &self.ytmp, &mut self.k4);
        nonlinear(&mut self.k4, &self.ytmp);
        if let Some(i) = first_non_finite(&self.k4) {
            return Err(fail(i, "derivative"));
        }
        // y⁺ = E(h) y + B₁ k1 + B₂ (k2 + k3) + B₄ k4 (classic: y + h/6 (k1 + 2 k2 + 2 k3 + k4)).
        let stages = self.k1.iter().zip(&self.k2).zip(&self.k3).zip(&self.k4);
        for ((yn, &yi), (((&a, &b), &c), &d)) in self.ynew.iter_mut().zip(y.iter()).zip(stages) {
            *yn = yi + h6 * (a + 2.0 * (b + c) + d);
        }
        for &(x0, v0) in planes {
            let (nx, nv) = two_windows(&mut self.ynew, x0, v0, m);
            let (yx, yv) = (&y[x0..x0 + m], &y[v0..v0 + m]);
            let (k1x, k1v) = (&self.k1[x0..x0 + m], &self.k1[v0..v0 + m]);
            let (k2x, k2v) = (&self.k2[x0..x0 + m], &self.k2[v0..v0 + m]);
            let (k3x, k3v) = (&self.k3[x0..x0 + m], &self.k3[v0..v0 + m]);
            let (k4x, k4v) = (&self.k4[x0..x0 + m], &self.k4[v0..v0 + m]);
            for i in 0..m {
                let c = &coef[i];
                let (ex, ev) = apply(&c[2], yx[i], yv[i]);
                let (b1x, b1v) = apply(&c[3], k1x[i], k1v[i]);
                let (b2x, b2v) = apply(&c[4], k2x[i] + k3x[i], k2v[i] + k3v[i]);
                let (b4x, b4v) = apply(&c[5], k4x[i], k4v[i]);
                (nx[i], nv[i]) = (ex + b1x + b2x + b4x, ev + b1v + b2v + b4v);
            }
        }
        if let Some(i) = first_non_finite(&self.ynew) {
            return Err(fail(i, "state"));
        }
        y.copy_from_slice(&self.ynew);
        self.stats.steps += 1;
        self.stats.last_step = hs;
        Ok(())
    }

    /// The classic RK4 step (Kutta's tableau, see the module docs).
    fn classic_step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t_report: f64,
        t0: f64,
        hs: f64,
        y: &mut [f64],
    ) -> Result<(), IntegrationError> {
        let half = 0.5 * hs;
        let fail = |index: usize, what: &'static str| IntegrationError::NonFinite {
            time: t_report,
            index,
            what,
        };

        self.stats.rhs_evals += 1;
        sys.rhs_recorded(t0, y, &mut self.k1);
        if let Some(i) = first_non_finite(&self.k1) {
            return Err(fail(i, "derivative"));
        }
        sys.accept(t0, y);
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k1) {
            *yt = yi + half * ki;
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + half, &self.ytmp, &mut self.k2);
        if let Some(i) = first_non_finite(&self.k2) {
            return Err(fail(i, "derivative"));
        }
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k2) {
            *yt = yi + half * ki;
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + half, &self.ytmp, &mut self.k3);
        if let Some(i) = first_non_finite(&self.k3) {
            return Err(fail(i, "derivative"));
        }
        for ((yt, &yi), &ki) in self.ytmp.iter_mut().zip(y.iter()).zip(&self.k3) {
            *yt = yi + hs * ki;
        }
        self.stats.rhs_evals += 1;
        sys.rhs(t0 + hs, &self.ytmp, &mut self.k4);
        if let Some(i) = first_non_finite(&self.k4) {
            return Err(fail(i, "derivative"));
        }
        let h6 = hs / 6.0;
        let stages = self.k1.iter().zip(&self.k2).zip(&self.k3).zip(&self.k4);
        for ((yn, &yi), (((&a, &b), &c), &d)) in self.ynew.iter_mut().zip(y.iter()).zip(stages) {
            *yn = yi + h6 * (a + 2.0 * (b + c) + d);
        }
        if let Some(i) = first_non_finite(&self.ynew) {
            return Err(fail(i, "state"));
        }
        y.copy_from_slice(&self.ynew);
        self.stats.steps += 1;
        self.stats.last_step = hs;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_problems::{max_err, DampedOscillator, GyroPair};
    use super::*;

    /// Global error at `t_end` of RK4 with `n` steps from 0 on `sys` against `exact`.
    fn rk4_error<S: OdeSystem>(sys: &mut S, y0: &[f64], exact: &[f64], t_end: f64, n: u32) -> f64 {
        let mut m = Rk4::new(y0.len(), t_end / n as f64).unwrap();
        let mut y = y0.to_vec();
        let mut t = 0.0;
        m.advance(sys, &mut t, &mut y, t_end).unwrap();
        assert_eq!(t, t_end);
        assert_eq!(m.stats().steps, n as u64);
        max_err(&y, exact)
    }

    // Fourth order: e(h) ≈ C·h⁴, so e(h)/e(h/2) → 16. At ω·h ≤ 0.19 the h⁶ term of the error
    // expansion is below (0.19)²/… ≈ 1 % of the leading one, and the errors (≥ 1e-7) are far
    // above rounding (~1e-15·steps), so ±20 % is a wide but honest band.
    #[test]
    fn rk4_error_falls_16x_per_halving_on_damped_oscillator() {
        let mut sys = DampedOscillator {
            omega: 2.0 * std::f64::consts::PI,
            zeta: 0.05,
        };
        let y0 = [1.0, 0.5];
        let t_end = 3.0;
        let exact = sys.exact(y0, t_end);
        let e: Vec<f64> = [100, 200, 400]
            .iter()
            .map(|&n| rk4_error(&mut sys, &y0, &exact, t_end, n))
            .collect();
        let (r1, r2) = (e[0] / e[1], e[1] / e[2]);
        println!("damped oscillator RK4 errors {e:?}, ratios {r1:.3} {r2:.3}");
        for r in [r1, r2] {
            assert!((12.8..=19.2).contains(&r), "ratio {r}");
        }
    }

    #[test]
    fn rk4_error_falls_16x_per_halving_on_gyroscopic_pair() {
        let mut sys = GyroPair {
            omega: 2.0 * std::f64::consts::PI,
            spin: std::f64::consts::PI,
        };
        let y0 = [1.0, 0.0, 0.0, 2.0];
        let t_end = 3.0;
        let exact = sys.exact(y0, t_end);
        let e: Vec<f64> = [100, 200, 400]
            .iter()
            .map(|&n| rk4_error(&mut sys, &y0, &exact, t_end, n))
            .collect();
        let (r1, r2) = (e[0] / e[1], e[1] / e[2]);
        println!("gyroscopic pair RK4 errors {e:?}, ratios {r1:.3} {r2:.3}");
        for r in [r1, r2] {
            assert!((12.8..=19.2).contains(&r), "ratio {r}");
        }
    }

    #[test]
    fn gyroscopic_pair_exact_solution_satisfies_its_ode() {
        // Guards the test oracle itself: central difference of the exact solution vs the rhs.
        let mut sys = GyroPair {
            omega: 3.0,
            spin: 1.7,
        };
        let y0 = [0.3, -0.2, 1.1, 0.4];
        assert!(max_err(&sys.exact(y0, 0.0), &y0) < 1e-14);
        let (t, d) = (0.77, 1e-5);
        let yp = sys.exact(y0, t + d);
        let ym = sys.exact(y0, t - d);
        let y = sys.exact(y0, t);
        let mut f = [0.0; 4];
        sys.rhs(t, &y, &mut f);
        let fd: Vec<f64> = (0..4).map(|i| (yp[i] - ym[i]) / (2.0 * d)).collect();
        // Central difference error ~ d²·|y'''|/6 ≈ 1e-10·30.
        assert!(max_err(&fd, &f) < 1e-8, "{fd:?} vs {f:?}");
    }

    fn gyro() -> GyroPair {
        GyroPair {
            omega: 2.0 * std::f64::consts::PI,
            spin: 1.3,
        }
    }

    #[test]
    fn rk4_and_etdrk4_offer_every_accepted_state_once_with_its_recorded_evaluation() {
        // Classic and exponential RK4 on irregular end times (grid steps and short off-grid
        // steps): each step's start state is offered once, so after the run every state but the
        // last has been seen; one more advance call offers the last one too.
        for modal in [false, true] {
            let osc = DampedOscillator {
                omega: 50.0,
                zeta: 0.05,
            };
            let mut sys = super::super::test_problems::Recorder::new(osc);
            let mut m = if modal {
                Rk4::new_modal(2, 1e-3).unwrap()
            } else {
                Rk4::new(2, 1e-3).unwrap()
            };
            let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
            for end in [0.0105, 0.02, 0.0333, 0.1] {
                m.advance(&mut sys, &mut t, &mut y, end).unwrap();
            }
            let steps = m.stats().steps;
            let (t_end, y_end) = (t, y.clone());
            m.advance(&mut sys, &mut t, &mut y, 0.1005).unwrap();
            // The state at 0.1 s is the start of the step to 0.1005 s: accepted now.
            let i = sys
                .accepted
                .iter()
                .position(|(ta, _)| *ta == t_end)
                .expect("0.1 s offered");
            assert_eq!(sys.accepted[i].1, y_end);
            sys.accepted.truncate(i + 1);
            sys.check(t_end, &y_end, steps);
        }
    }

    #[test]
    fn rk4_one_call_and_seven_irregular_on_grid_calls_are_bit_identical() {
        let h = 1e-3;
        let t0 = 0.3;
        let y0 = [1.0, 0.0, 0.0, 2.0];
        let mut sys = gyro();

        let mut m = Rk4::new(4, h).unwrap();
        let (mut t_a, mut y_a) = (t0, y0.to_vec());
        let t_end = t0 + 500.0 * h;
        m.advance(&mut sys, &mut t_a, &mut y_a, t_end).unwrap();
        assert_eq!(m.stats().steps, 500);

        // Ends as a caller would compute them: accumulated communication steps (rounding drift of
        // a few ulps) and some deliberately off by ±1e-11·h, all within the snap tolerance.
        let mut m = Rk4::new(4, h).unwrap();
        let (mut t_b, mut y_b) = (t0, y0.to_vec());
        let mut t_comm = t0;
        let chunks = [37, 1, 82, 1, 129, 83, 167];
        assert_eq!(chunks.iter().sum::<i32>(), 500);
        for (j, &c) in chunks.iter().enumerate() {
            t_comm += c as f64 * h;
            let jitter = [0.0, 1e-11, -1e-11][j % 3] * h;
            let end = if j + 1 == chunks.len() {
                t_end
            } else {
                t_comm + jitter
            };
            m.advance(&mut sys, &mut t_b, &mut y_b, end).unwrap();
            assert_eq!(t_b, end);
        }
        assert_eq!(m.stats().steps, 500);
        for (a, b) in y_a.iter().zip(&y_b) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }

    #[test]
    fn rk4_lands_exactly_on_an_off_grid_end_and_then_rejoins_the_grid() {
        let h = 1e-3;
        let y0 = [1.0, 0.0, 0.0, 2.0];
        let mut sys = gyro();

        let mut m = Rk4::new(4, h).unwrap();
        let (mut t_a, mut y_a) = (0.0, y0.to_vec());
        m.advance(&mut sys, &mut t_a, &mut y_a, 0.5).unwrap();

        let mut m = Rk4::new(4, h).unwrap();
        let (mut t_b, mut y_b) = (0.0, y0.to_vec());
        let mid = 0.123_456_7; // between grid points 123 and 124
        m.advance(&mut sys, &mut t_b, &mut y_b, mid).unwrap();
        assert_eq!(t_b, mid);
        assert_eq!(m.stats().steps, 124);
        assert!((m.stats().last_step - 0.456_7e-3).abs() < 1e-15);
        m.advance(&mut sys, &mut t_b, &mut y_b, 0.5).unwrap();
        assert_eq!(t_b, 0.5);
        // One extra step: 123 grid steps, 2 short ones around `mid`, 376 grid steps.
        assert_eq!(m.stats().steps, 501);
        assert!((m.stats().last_step - h).abs() < 1e-18);
        // Splitting one step into two changes the result by a local error, O((ωh)⁵) ≈ 1e-13
        // relative; with |y| ≈ 13 a bound of 1e-11 is generous yet far below the global error.
        let d = max_err(&y_a, &y_b);
        println!("off-grid split changes the state by {d:e}");
        assert!(d > 0.0 && d < 1e-11, "{d}");
    }

    #[test]
    fn rk4_stability_limit_is_two_sqrt_two_on_the_imaginary_axis() {
        let lim = rk4_stability_limit();
        assert!((lim - 8f64.sqrt()).abs() < 1e-15);
        assert!(rk4_amplification(0.0, lim * (1.0 - 1e-6)) <= 1.0);
        assert!(rk4_amplification(0.0, lim * (1.0 + 1e-6)) > 1.0);
        // |R(iy)|² = 1 − y⁶/72 + y⁸/576: check the closed form at an arbitrary point.
        let y: f64 = 2.1;
        let closed = (1.0 - y.powi(6) / 72.0 + y.powi(8) / 576.0).sqrt();
        assert!((rk4_amplification(0.0, y) - closed).abs() < 1e-14);
        // DESIGN's 2.78 is the real-axis limit; on the imaginary axis it is stable with margin.
        let real = rk4_real_axis_limit();
        assert!(rk4_amplification(-real * (1.0 - 1e-9), 0.0) <= 1.0);
        assert!(rk4_amplification(-real * (1.0 + 1e-9), 0.0) > 1.0);
        assert!(rk4_amplification(0.0, 2.78) < 0.9);
    }

    #[test]
    fn rk4_max_stable_step_brackets_the_stability_boundary_for_damped_modes() {
        let omega = 2.0 * std::f64::consts::PI * 5000.0;
        assert_eq!(
            rk4_max_stable_step(omega, 0.0),
            rk4_stability_limit() / omega
        );
        for zeta in [0.001, 0.02, 0.1, 0.5, 0.99, 2.0] {
            let h = rk4_max_stable_step(omega, zeta);
            let lam = |h: f64| {
                if zeta < 1.0 {
                    (-zeta * omega * h, omega * (1.0 - zeta * zeta).sqrt() * h)
                } else {
                    (-omega * (zeta + (zeta * zeta - 1.0).sqrt()) * h, 0.0)
                }
            };
            let (a, b) = lam(h * (1.0 - 1e-6));
            let (c, d) = lam(h * (1.0 + 1e-6));
            println!("zeta {zeta}: omega*h_max = {:.6}", omega * h);
            assert!(rk4_amplification(a, b) <= 1.0, "zeta {zeta}");
            assert!(rk4_amplification(c, d) > 1.0, "zeta {zeta}");
        }
        assert_eq!(rk4_max_stable_step(0.0, 0.1), f64::INFINITY);
        assert!(rk4_max_stable_step(-1.0, 0.1).is_nan());
    }

    #[test]
    fn rk4_undamped_mode_amplitude_follows_r_to_the_n_across_the_limit() {
        // In the coordinates (x, v/ω) the oscillator matrix is ω·[[0,1],[−1,0]] (normal), so after
        // N steps the amplitude is exactly |R(iωh)|^N times the initial one (to rounding).
        let omega = 1.0;
        let n = 2000;
        for wh in [2.80, 2.86] {
            let mut sys = DampedOscillator { omega, zeta: 0.0 };
            let mut m = Rk4::new(2, wh / omega).unwrap();
            let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
            m.advance(&mut sys, &mut t, &mut y, n as f64 * wh / omega)
                .unwrap();
            let amp = y[0].hypot(y[1] / omega);
            let expect = rk4_amplification(0.0, wh).powi(n);
            println!("omega*h = {wh}: amplitude after {n} steps {amp:e} (|R|^N = {expect:e})");
            assert!((amp / expect - 1.0).abs() < 1e-9, "{amp} vs {expect}");
            assert_eq!(amp < 1.0, wh < rk4_stability_limit());
        }
    }

    /// rhs that returns NaN in component 1 for t ≥ t_bad.
    struct NanAfter {
        inner: DampedOscillator,
        t_bad: f64,
    }
    impl OdeSystem for NanAfter {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            self.inner.rhs(t, y, dy);
            if t >= self.t_bad {
                dy[1] = f64::NAN;
            }
        }
    }

    #[test]
    fn rk4_reports_non_finite_derivative_with_step_start_time_and_keeps_last_good_state() {
        let h = 0.01;
        let mut sys = NanAfter {
            inner: DampedOscillator {
                omega: 3.0,
                zeta: 0.1,
            },
            t_bad: 0.505,
        };
        let mut m = Rk4::new(2, h).unwrap();
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        let err = m.advance(&mut sys, &mut t, &mut y, 1.0).unwrap_err();
        // The step from t_50 = 0.50 evaluates its midpoint stages at 0.505.
        let t50 = 50.0 * h;
        assert_eq!(
            err,
            IntegrationError::NonFinite {
                time: t50,
                index: 1,
                what: "derivative"
            }
        );
        assert_eq!(t, t50);
        // The state is the clean solution at 0.50, bit for bit.
        let mut clean = Rk4::new(2, h).unwrap();
        let (mut tc, mut yc) = (0.0, vec![1.0, 0.0]);
        clean
            .advance(&mut sys.inner, &mut tc, &mut yc, t50)
            .unwrap();
        assert_eq!(y, yc);
        println!("{err}");
    }

    #[test]
    fn rk4_rejects_bad_settings_and_arguments() {
        assert!(Rk4::new(2, 0.0).is_err());
        assert!(Rk4::new(2, f64::NAN).is_err());
        let mut m = Rk4::new(2, 0.1).unwrap();
        let mut sys = DampedOscillator {
            omega: 1.0,
            zeta: 0.0,
        };
        let mut t = 1.0;
        let mut y = vec![1.0, 0.0];
        assert!(matches!(
            m.advance(&mut sys, &mut t, &mut y, 0.5),
            Err(IntegrationError::InvalidSettings { .. })
        ));
        let mut short = vec![1.0];
        assert!(m.advance(&mut sys, &mut t, &mut short, 2.0).is_err());
        let mut bad = vec![f64::NAN, 0.0];
        assert_eq!(
            m.advance(&mut sys, &mut t, &mut bad, 2.0),
            Err(IntegrationError::NonFinite {
                time: 1.0,
                index: 0,
                what: "state"
            })
        );
        assert_eq!(t, 1.0);
    }

    /// A test system with its linear oscillators declared for the modal form: `inner` with
    /// oscillators `omega2`/`damping` in `planes` (or none).
    struct Declared<S> {
        inner: S,
        omega2: Vec<f64>,
        damping: Vec<f64>,
        planes: Vec<(usize, usize)>,
        declare: bool,
    }

    impl<S: OdeSystem> OdeSystem for Declared<S> {
        fn dim(&self) -> usize {
            self.inner.dim()
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            self.inner.rhs(t, y, dy)
        }
        fn oscillators(&self) -> Option<Oscillators<'_>> {
            self.declare.then_some(Oscillators {
                omega2: &self.omega2,
                damping: &self.damping,
                planes: &self.planes,
            })
        }
    }

    fn modal_run<S: OdeSystem>(sys: &mut S, y0: &[f64], t_end: f64, n: u32) -> Vec<f64> {
        let mut m = Rk4::new_modal(y0.len(), t_end / n as f64).unwrap();
        assert!(m.is_modal());
        let mut y = y0.to_vec();
        let mut t = 0.0;
        m.advance(sys, &mut t, &mut y, t_end).unwrap();
        assert_eq!(t, t_end);
        y
    }

    #[test]
    fn oscillator_propagator_is_the_exact_flow() {
        // Against the closed form of DampedOscillator (underdamped) and a classic RK4 run at a
        // tiny step (overdamped, critical, rigid): the RK4 error at ωh ≤ 1e-3 is ~1e-13
        // relative, so 1e-10 bounds both. Also M(a)M(b) = M(a + b) (the group property the
        // step relies on) to 1e-13, and the rigid-body case is exactly [[1, τ], [0, 1]].
        let cases = [
            (4.0 * std::f64::consts::PI.powi(2), 0.2, 0.37),
            (1e6, 0.5, 1.3e-3),
            (4.0, 10.0, 0.8),
            (4.0, 4.0, 0.8),
            (0.0, 0.0, 2.0),
            (0.0, 3.0, 0.5),
        ];
        for (w2, c, tau) in cases {
            let m = oscillator_propagator(w2, c, tau);
            let mut sys = FreeOsc { w2, c };
            for y0 in [[1.0, 0.0], [0.0, 1.0]] {
                let n = 100_000;
                let mut rk = Rk4::new(2, tau / n as f64).unwrap();
                let (mut t, mut y) = (0.0, y0.to_vec());
                rk.advance(&mut sys, &mut t, &mut y, tau).unwrap();
                let (x, v) = apply(&m, y0[0], y0[1]);
                let scale = 1.0 + y[0].abs().max(y[1].abs());
                assert!(
                    (x - y[0]).abs() < 1e-10 * scale,
                    "{w2} {c} {tau}: x {x} vs {}",
                    y[0]
                );
                assert!(
                    (v - y[1]).abs() < 1e-10 * scale,
                    "{w2} {c} {tau}: v {v} vs {}",
                    y[1]
                );
            }
            let (a, b) = (0.3 * tau, 0.7 * tau);
            let (ma, mb) = (
                oscillator_propagator(w2, c, a),
                oscillator_propagator(w2, c, b),
            );
            let prod = [
                ma[0] * mb[0] + ma[1] * mb[2],
                ma[0] * mb[1] + ma[1] * mb[3],
                ma[2] * mb[0] + ma[3] * mb[2],
                ma[2] * mb[1] + ma[3] * mb[3],
            ];
            let big = m.iter().fold(1.0_f64, |s, x| s.max(x.abs()));
            for (p, q) in prod.iter().zip(&m) {
                assert!((p - q).abs() < 1e-13 * big, "group property {w2} {c} {tau}");
            }
        }
        assert_eq!(oscillator_propagator(0.0, 0.0, 0.25), [1.0, 0.25, 0.0, 1.0]);
    }

    /// ẍ + c ẋ + ω² x = 0 as an ODE system.
    struct FreeOsc {
        w2: f64,
        c: f64,
    }

    impl OdeSystem for FreeOsc {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -self.w2 * y[0] - self.c * y[1];
        }
    }

    #[test]
    fn modal_rk4_is_exact_on_declared_oscillators_far_beyond_the_rk4_limit() {
        // ω h = 50 (classic RK4 is unstable beyond 2.83): with the oscillator declared, N = 0 up
        // to rounding and the step is the exact propagator; 20 steps of it accumulate ~1e-14.
        let osc = DampedOscillator {
            omega: 1000.0,
            zeta: 0.01,
        };
        let exact = osc.exact([1.0, 0.0], 1.0);
        let mut sys = Declared {
            omega2: vec![1e6],
            damping: vec![2.0 * 0.01 * 1000.0],
            planes: vec![(0, 1)],
            declare: true,
            inner: osc,
        };
        let y = modal_run(&mut sys, &[1.0, 0.0], 1.0, 20);
        let err = max_err(&y, &exact);
        println!("modal RK4, omega h = 50: error {err:e}");
        assert!(err < 1e-10, "{err:e}");
    }

    /// ẍ + c ẋ + ω² x = F (constant) as an ODE system.
    struct ForcedOsc {
        w2: f64,
        c: f64,
        force: f64,
    }

    impl OdeSystem for ForcedOsc {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = self.force - self.w2 * y[0] - self.c * y[1];
        }
    }

    #[test]
    fn modal_rk4_is_exact_for_a_constantly_forced_stiff_oscillator() {
        // N = F constant: the exponential form is exact at any ωh (here 20), so a stiff mode
        // pushed by a slowly varying force gets its quasi-static deflection F/ω² right; the
        // solution is x_s + E(t)(y0 − x_s) with x_s = (F/ω², 0). 1e-12 relative: 50 steps of
        // round-off on O(1) coefficients.
        let (w2, c, force) = (4e6, 40.0, 3e3);
        let xs = force / w2;
        let t_end = 0.5;
        let e = oscillator_propagator(w2, c, t_end);
        let (dx, dv) = apply(&e, 0.0 - xs, 0.2);
        let exact = [xs + dx, dv];
        let mut sys = Declared {
            omega2: vec![w2],
            damping: vec![c],
            planes: vec![(0, 1)],
            declare: true,
            inner: ForcedOsc { w2, c, force },
        };
        let y = modal_run(&mut sys, &[0.0, 0.2], t_end, 50);
        let scale = xs.abs().max(0.2 / w2.sqrt());
        assert!(
            max_err(&y[..1], &exact[..1]) < 1e-12 * scale.max(1e-3),
            "{y:?} vs {exact:?}"
        );
        assert!((y[1] - exact[1]).abs() < 1e-9, "{y:?} vs {exact:?}");
    }

    #[test]
    fn oscillator_phi_matches_quadratures_of_the_propagator() {
        // φ₁ and φ₂ against ∫ quadratures of the exact propagator: φ₁(τA) = (1/τ)∫₀^τ E(s) ds and
        // φ₂(τA) = (1/τ²)∫₀^τ (τ − s) E(s) ds (Simpson, 2000 intervals: error ~1e-12 for these
        // smooth integrands), with and without doublings (‖M‖ above and below 0.5) and for a
        // rigid-body mode.
        for (w2, c, tau) in [
            (1.0e4, 2.0, 1e-3),
            (1.0e4, 2.0, 0.2),
            (4e8, 30.0, 3.3e-5),
            (0.0, 0.0, 0.1),
        ] {
            let phi = oscillator_phi(w2, c, tau);
            let n = 2000;
            let ds = tau / n as f64;
            let (mut q1, mut q2) = ([0.0; 4], [0.0; 4]);
            for k in 0..=n {
                let s = k as f64 * ds;
                let wgt = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let e = oscillator_propagator(w2, c, s);
                for j in 0..4 {
                    q1[j] += wgt * e[j] * ds / 3.0 / tau;
                    q2[j] += wgt * (tau - s) * e[j] * ds / 3.0 / (tau * tau);
                }
            }
            for j in 0..4 {
                let scale = 1.0 + q1[j].abs();
                assert!(
                    (phi[1][j] - q1[j]).abs() < 1e-9 * scale,
                    "phi1 {w2} {c} {tau}: {:?} vs {q1:?}",
                    phi[1]
                );
                let scale = 1.0 + q2[j].abs();
                assert!(
                    (phi[2][j] - q2[j]).abs() < 1e-9 * scale,
                    "phi2 {w2} {c} {tau}: {:?} vs {q2:?}",
                    phi[2]
                );
            }
        }
    }

    #[test]
    fn modal_rk4_error_falls_16x_per_halving_on_the_gyroscopic_pair() {
        // GyroPair with ω = 200 rad/s declared as two oscillators and the gyroscopic coupling
        // Ω = 20 rad/s left in N (which depends on the fast velocities, so the error constant
        // still grows with ωh): measured ratios 12.4, 14.0, 15.2, 15.7, 15.9 from ωh = 2 down to
        // 0.0625, fourth order from ωh = 1 on; those four are asserted within 16 ± 20 % as for
        // classic RK4 (errors ≥ 6e-8, far above rounding).
        let gp = GyroPair {
            omega: 200.0,
            spin: 20.0,
        };
        let y0 = [1e-3, 0.0, 0.0, 0.1];
        let t_end = 2.0;
        let exact = gp.exact(y0, t_end);
        let mut sys = Declared {
            omega2: vec![4e4, 4e4],
            damping: vec![0.0, 0.0],
            planes: vec![(0, 2)],
            declare: true,
            inner: gp,
        };
        let e: Vec<f64> = [200, 400, 800, 1600, 3200, 6400]
            .iter()
            .map(|&n| max_err(&modal_run(&mut sys, &y0, t_end, n), &exact))
            .collect();
        let ratios: Vec<f64> = e.windows(2).map(|w| w[0] / w[1]).collect();
        println!("modal RK4 on the gyroscopic pair, omega h = 2 ... 0.0625: errors {e:?}, ratios {ratios:?}");
        for &r in &ratios[1..] {
            assert!((12.8..=19.2).contains(&r), "ratio {r}");
        }
    }

    #[test]
    fn modal_rk4_without_declared_oscillators_is_classic_rk4_bit_for_bit() {
        let gp = GyroPair {
            omega: 3.0,
            spin: 1.0,
        };
        let y0 = [1.0, 0.0, 0.0, 1.0];
        let mut sys = Declared {
            omega2: vec![9.0, 9.0],
            damping: vec![0.0, 0.0],
            planes: vec![(0, 2)],
            declare: false,
            inner: gp,
        };
        let modal = modal_run(&mut sys, &y0, 1.7, 300);
        let mut rk = Rk4::new(4, 1.7 / 300.0).unwrap();
        let (mut t, mut y) = (0.0, y0.to_vec());
        rk.advance(&mut sys, &mut t, &mut y, 1.7).unwrap();
        assert_eq!(modal, y);
    }

    #[test]
    fn modal_rk4_lands_on_off_grid_ends_and_rejoins_the_grid_like_rk4() {
        // The same grid logic as classic RK4: one call to T equals a sequence of on-grid calls
        // bit for bit, and off-grid calls (which use the partial-step propagators) stay within
        // the method's error of the one-call run (h = 4 ms, ωh = 0.8).
        let mk = || Declared {
            omega2: vec![4e4, 4e4],
            damping: vec![0.0, 0.0],
            planes: vec![(0, 2)],
            declare: true,
            inner: GyroPair {
                omega: 200.0,
                spin: 20.0,
            },
        };
        let y0 = [1e-3, 0.0, 0.0, 0.1];
        let h = 0.004;
        let one = {
            let mut sys = mk();
            let mut m = Rk4::new_modal(4, h).unwrap();
            let (mut t, mut y) = (0.0, y0.to_vec());
            m.advance(&mut sys, &mut t, &mut y, 1.0).unwrap();
            y
        };
        let mut sys = mk();
        let mut m = Rk4::new_modal(4, h).unwrap();
        let (mut t, mut y) = (0.0, y0.to_vec());
        for k in 1..=50 {
            m.advance(&mut sys, &mut t, &mut y, k as f64 * 5.0 * h)
                .unwrap();
        }
        assert_eq!(y, one);
        let mut m = Rk4::new_modal(4, h).unwrap();
        let (mut t, mut y) = (0.0, y0.to_vec());
        for k in 1..=70 {
            let te = (k as f64 / 70.0).min(1.0);
            m.advance(&mut sys, &mut t, &mut y, te).unwrap();
            assert_eq!(t, te);
        }
        // Off-grid, the steps differ (shortened ones onto each end, then back to the grid), so
        // the runs differ by the method's error: within twice the one-call run's own error.
        let exact = GyroPair {
            omega: 200.0,
            spin: 20.0,
        }
        .exact(y0, 1.0);
        let (d, e_one) = (max_err(&y, &one), max_err(&one, &exact));
        println!("off-grid calls vs one call: {d:e} (one-call error {e_one:e})");
        assert!(d < 2.0 * e_one, "{d:e} vs {e_one:e}");
    }

    #[test]
    fn modal_rk4_refuses_oscillator_declarations_that_do_not_fit_the_state() {
        // Windows out of range, overlapping, or coefficient arrays of different lengths are a
        // typed error at the first step (never an out-of-bounds access), with y and t unchanged.
        type Declaration = (Vec<f64>, Vec<f64>, Vec<(usize, usize)>);
        let bad: [Declaration; 6] = [
            (vec![1.0], vec![0.0], vec![(0, 2)]), // v window past the end (dim 2)
            (vec![1.0, 1.0], vec![0.0, 0.0], vec![(0, 1)]), // x and v windows overlap
            (vec![1.0], vec![0.0, 0.0], vec![(0, 1)]), // damping longer than omega2
            (vec![1.0], vec![0.0], vec![(0, 1), (1, 0)]), // two planes on the same states
            (vec![-1.0], vec![0.0], vec![(0, 1)]), // negative ω²
            (vec![1.0], vec![f64::NAN], vec![(0, 1)]), // non-finite damping
        ];
        for (omega2, damping, planes) in bad {
            let mut sys = Declared {
                omega2,
                damping,
                planes,
                declare: true,
                inner: FreeOsc { w2: 1.0, c: 0.0 },
            };
            let mut m = Rk4::new_modal(2, 0.01).unwrap();
            let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
            let r = m.advance(&mut sys, &mut t, &mut y, 0.1);
            assert!(
                matches!(r, Err(IntegrationError::InvalidSettings { .. })),
                "{r:?}"
            );
            assert_eq!((t, y), (0.0, vec![1.0, 0.0]));
        }
    }

    /// `φ₀ … φ₃(τA)` from the exponential of the 8×8 augmented matrix
    /// `[[τA, I, 0, 0], [0, 0, I, 0], [0, 0, 0, I], [0, 0, 0, 0]]`, whose first block row is
    /// `[e^{τA}, φ₁, φ₂, φ₃]` (Saad 1992; Sidje 1998): an independent reference, by nalgebra's
    /// Padé scaling-and-squaring on the unbalanced matrix.
    fn phi_reference(w2: f64, c: f64, tau: f64) -> [[f64; 4]; 4] {
        let mut a = nalgebra::SMatrix::<f64, 8, 8>::zeros();
        a[(0, 1)] = tau;
        a[(1, 0)] = -w2 * tau;
        a[(1, 1)] = -c * tau;
        for k in 0..3 {
            a[(2 * k, 2 * k + 2)] = 1.0;
            a[(2 * k + 1, 2 * k + 3)] = 1.0;
        }
        let e = a.exp();
        let mut out = [[0.0; 4]; 4];
        for (k, o) in out.iter_mut().enumerate() {
            *o = [
                e[(0, 2 * k)],
                e[(0, 2 * k + 1)],
                e[(1, 2 * k)],
                e[(1, 2 * k + 1)],
            ];
        }
        out
    }

    #[test]
    fn oscillator_phi_matches_the_augmented_matrix_exponential_for_any_damping() {
        // Normwise relative error of φ₀ … φ₃ against phi_reference. Cases: both sides of the
        // 0.5 norm where the doublings start (ωτ = 0.49, 0.51), ζ = 0, 0.5, 1, 3 and 20, damped
        // rigid-body modes (ω = 0, cτ up to 1000), the drop's fastest modes (23 kHz at 3.3e-5 s),
        // and large ωτ. The reference's own error is ~1e-15·cond; 1e-11 leaves room for the
        // doublings (s ≤ 12 here) and for the poorer conditioning of the heavily damped cases.
        let mut worst = 0.0_f64;
        let mut cases = vec![(0.0, 3.0, 0.5), (0.0, 1000.0, 1.0), (0.0, 0.0, 2.0)];
        for wt in [0.49, 0.51, 2.0, 5.0, 40.0] {
            for zeta in [0.0, 0.5, 1.0, 3.0, 20.0] {
                let w = 1.0e3;
                cases.push((w * w, 2.0 * zeta * w, wt / w));
            }
        }
        let w = 2.0 * std::f64::consts::PI * 23_336.7;
        cases.push((w * w, 2.0 * 0.00164 * w, 1e-4 / 3.0));
        for (w2, c, tau) in cases {
            let (phi, reference) = (oscillator_phi(w2, c, tau), phi_reference(w2, c, tau));
            for k in 0..4 {
                let scale = reference[k].iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                let err = phi[k]
                    .iter()
                    .zip(&reference[k])
                    .fold(0.0_f64, |a, (x, y)| a.max((x - y).abs()));
                let rel = err / scale;
                worst = worst.max(rel);
                assert!(
                    rel < 1e-11,
                    "phi{k}({w2}, {c}, {tau}): {:?} vs {:?} ({rel:e})",
                    phi[k],
                    reference[k]
                );
            }
        }
        println!("oscillator_phi worst normwise relative error {worst:e}");
    }

    #[test]
    fn oscillator_propagator_stays_finite_and_exact_when_heavily_overdamped() {
        // ζ = 2 at ωτ = 1000 and ζ = 1e3: cosh and sinh alone overflow here; the product forms do
        // not. Against the augmented-matrix exponential to 1e-12 normwise.
        for (w2, c, tau) in [(1e6, 4e3, 1.0), (1e8, 2e7, 1e-4), (1.0, 2e3, 5.0)] {
            let m = oscillator_propagator(w2, c, tau);
            assert!(m.iter().all(|x| x.is_finite()), "{m:?}");
            let r = phi_reference(w2, c, tau)[0];
            let scale = r.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            let err = m
                .iter()
                .zip(&r)
                .fold(0.0_f64, |a, (x, y)| a.max((x - y).abs()));
            assert!(err < 1e-12 * scale, "({w2}, {c}, {tau}): {m:?} vs {r:?}");
        }
    }

    /// ẍ + ω² x = 0 with the state stored as [v, x] (velocity first): a plane with v0 < x0.
    struct SwappedOsc {
        w2: f64,
    }

    impl OdeSystem for SwappedOsc {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = -self.w2 * y[1];
            dy[1] = y[0];
        }
    }

    #[test]
    fn modal_rk4_handles_a_plane_with_the_velocities_before_the_positions() {
        let w2 = 1e4;
        let mut sys = Declared {
            omega2: vec![w2],
            damping: vec![0.0],
            planes: vec![(1, 0)],
            declare: true,
            inner: SwappedOsc { w2 },
        };
        let y = modal_run(&mut sys, &[0.0, 1.0], 1.0, 7);
        let (x, v) = ((100.0_f64).cos(), -100.0 * (100.0_f64).sin());
        assert!(
            (y[1] - x).abs() < 1e-12 && (y[0] - v).abs() < 1e-10,
            "{y:?} vs {x} {v}"
        );
    }
}
