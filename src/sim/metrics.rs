//! Drop severity: what a retainer-bearing designer reads off a run (DESIGN §10). Peaks and totals
//! since the drop per retainer bearing, and the whirl indicator.
//!
//! What this stage computes, from samples of the model at *accepted* integrator states (never
//! inside the right-hand side; see [`crate::integrate::OdeSystem::accept`]):
//! - the largest ball load `max Q_i` (Eq. 4) and the Hertz pressures `p_max = 3Q/(2πab)` it
//!   causes at the inner and outer race ([`crate::physics::bearing::RaceContact::max_pressure`],
//!   Eqs. 6–10), and the static safety factor `Q_0/max Q_i` against the ISO 76 pressure;
//! - the power of the rotor–ring friction `F_μ v_s` (Eqs. 23–24) and of the bearing friction
//!   torque `−T ω_R` (Eqs. 14–17), and their energies since the drop (trapezoidal rule over the
//!   accepted steps: second order, like the sampling itself);
//! - peak contact force (Eq. 19) and penetration (Eq. 20), the largest journal orbit radius;
//! - the time until the inner ring rolls: the first time after the drop when the slip of the
//!   surfaces `|Ω r_r − ω_R r_i|` is below the fraction [`MetricSettings::rolling_slip`] of the
//!   rotor surface speed `|Ω r_r|` (the journal's whirl velocity is left out: rolling is about
//!   the ring's spin catching up);
//! - the whirl indicator ([`WhirlTracker`]).
//!
//! # The whirl indicator, and why it is built so
//! Backward whirl is the journal rolling (or rubbing) round the inside of the ring against the
//! sense of the spin, driven by the friction force at the contact. The indicator follows the
//! polar angle ψ of the journal relative to the ring centre, `e = r_J − r_R`:
//! - **Masking near the centre.** ψ is only taken where `|e| ≥ κ c_r` (κ =
//!   [`MetricSettings::whirl_eccentricity`], 0.5 by default): near the centre the angle is noise,
//!   and a journal crossing the ring centre turns ψ by about half a turn in one sample, in a
//!   direction that depends on which side it passes (a bouncing journal read this way once counted
//!   "+1.1 rev forward"). Increments are taken between consecutive *unmasked* samples by the
//!   shorter arc. Across a masked stretch the shorter arc is counted only if it is less than a
//!   quarter turn (a bounce that dips into the disc and comes out on the same side); a larger
//!   sweep means a pass through or near the centre, whose sense cannot be told (the exit is
//!   nearly opposite the entry), and it counts nothing — the unbiased choice. Loops of the
//!   journal about the ring centre inside the disc (the ring's vibration relative to the
//!   journal) are thereby not counted as revolutions either.
//! - **The contact criterion is mechanical: the contact point must go round the whole ring in
//!   contact.** A journal resting on the ring with friction climbs to a friction angle and stays;
//!   one thrown up by an impact (the paper's drop at 15 000 rpm carries it ~145° up the ring) falls
//!   back in free flight and lands near the bottom again; bounces drift either way. None of these
//!   is ever in contact with the *top* of the ring: staying in contact there needs the centripetal
//!   acceleration of the whirl to exceed gravity, `r ψ̇² > g` (r = c_r + δ), which is what a
//!   sustained whirl provides and a bounce cannot. So the ring is divided into
//!   [`WHIRL_SECTORS`] sectors of 30° and the indicator records which sectors the contact point
//!   (ψ while δ > 0) has visited; the coverage is the fraction visited. A whirl is then: net
//!   backward precession of at least [`MetricSettings::whirl_revolutions`] revolutions (one by
//!   default: the journal went round) *and* full coverage. No threshold on the contact time is
//!   used; the fraction of time in contact is reported beside it.
//!
//! Everything is `Copy` data: the trackers are part of the saved FMU state
//! ([`Severity::save`], [`Severity::restore`], which validates every field).

use std::f64::consts::PI;

use super::runner::History;
use super::vars::Output;

/// Default [`MetricSettings::rolling_slip`]: the ring rolls within 5 % of the rotor surface speed.
pub const DEFAULT_ROLLING_SLIP: f64 = 0.05;
/// Default [`MetricSettings::whirl_eccentricity`]: the angle counts beyond half the air gap.
pub const DEFAULT_WHIRL_ECCENTRICITY: f64 = 0.5;
/// Default [`MetricSettings::whirl_revolutions`]: one net backward revolution.
pub const DEFAULT_WHIRL_REVOLUTIONS: f64 = 1.0;
/// Number of sectors of the ring for the whirl coverage (30° each).
pub const WHIRL_SECTORS: usize = 12;

/// Settings of the severity metrics (parameters `metrics.*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricSettings {
    /// Slip fraction below which the inner ring counts as rolling [-].
    pub rolling_slip: f64,
    /// Fraction κ of the air gap below which the journal's angle is not taken [-].
    pub whirl_eccentricity: f64,
    /// Net backward revolutions (with full coverage) that make a whirl [-].
    pub whirl_revolutions: f64,
}

impl Default for MetricSettings {
    fn default() -> Self {
        Self {
            rolling_slip: DEFAULT_ROLLING_SLIP,
            whirl_eccentricity: DEFAULT_WHIRL_ECCENTRICITY,
            whirl_revolutions: DEFAULT_WHIRL_REVOLUTIONS,
        }
    }
}

/// The angle from `p` to `e` in (−π, π] [rad], the shorter way round: `atan2(p × e, p · e)`.
/// Between consecutive accepted steps it is tiny (35 Hz of whirl at 15 µs is 3e-3 rad): there
/// `atan(x) ≈ x − x³/3 + x⁵/5` with x = (p × e)/(p · e), |x| ≤ 0.1, whose error is below
/// x⁷/7 ≤ 1.5e-8 rad (1.5e-7 of the increment; tested against `atan2`), far below anything a
/// revolution count can see, at a fraction of `atan2`'s cost on every accepted step; beyond,
/// `atan2` itself.
fn angle_between(p: [f64; 2], e: [f64; 2]) -> f64 {
    let c = p[0] * e[1] - p[1] * e[0];
    let d = p[0] * e[0] + p[1] * e[1];
    if d > 0.0 && c.abs() <= 0.1 * d {
        let x = c / d;
        let x2 = x * x;
        x * (1.0 - x2 * (1.0 / 3.0 - x2 * 0.2))
    } else {
        c.atan2(d)
    }
}

/// Index of the 30° sector of the ring that the direction `e` points into, 0..12, counted from
/// the direction −X (angle −π) in the positive sense: `⌊(atan2(e_y, e_x) + π)/(π/6)⌋`, by
/// comparisons (quadrant of −e, then tan 30° and tan 60° within it).
fn sector(e: [f64; 2]) -> usize {
    const TAN_30: f64 = 0.577_350_269_189_625_8;
    const TAN_60: f64 = 1.732_050_807_568_877_2;
    let (u, v) = (-e[0], -e[1]);
    // Rotate −e into the first quadrant [0, π/2) by whole quarter turns.
    let (q, a, b) = if v >= 0.0 {
        if u > 0.0 {
            (0, u, v)
        } else {
            (1, v, -u)
        }
    } else if u <= 0.0 {
        (2, -u, -v)
    } else {
        (3, -v, u)
    };
    3 * q + (b >= TAN_30 * a) as usize + (b >= TAN_60 * a) as usize
}

/// The whirl indicator of one bearing (see the module docs), fed one sample at a time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WhirlTracker {
    /// Position `e` of the last unmasked sample [m], if any.
    prev: Option<[f64; 2]>,
    /// Whether masked samples came after it.
    masked: bool,
    /// Net precession since the first sample, positive in the sense of the spin [rad].
    precession: f64,
    /// Bit i set: the contact point has been in sector i (of [`WHIRL_SECTORS`]) while in contact.
    sectors: u32,
    /// Time in contact and total time since the first sample [s].
    contact_time: f64,
    total_time: f64,
}

impl WhirlTracker {
    /// Adds a sample: journal relative to the ring centre `e` [m], penetration [m], air gap c_r
    /// [m], the sign of the rotor speed (+1 or −1; backward = against it), and the time since
    /// the previous sample `dt` [s] (0 for the first), during which the contact state is taken as
    /// this sample's.
    pub fn push(
        &mut self,
        e: [f64; 2],
        penetration: f64,
        air_gap: f64,
        spin_sign: f64,
        dt: f64,
        settings: &MetricSettings,
    ) {
        let r2 = e[0] * e[0] + e[1] * e[1];
        let in_contact = penetration > 0.0;
        self.total_time += dt;
        if in_contact {
            self.contact_time += dt;
        }
        let r_min = settings.whirl_eccentricity * air_gap;
        if !(r2 >= r_min * r_min && r2 > 0.0) {
            self.masked = true;
            return;
        }
        if let Some(p) = self.prev {
            let d = angle_between(p, e);
            // Across a masked stretch, a sweep of a quarter turn or more is a pass through or
            // near the centre, whose sense is unknown: it counts nothing.
            if !self.masked || d.abs() < 0.5 * PI {
                self.precession += spin_sign * d;
            }
        }
        self.prev = Some(e);
        self.masked = false;
        if in_contact {
            self.sectors |= 1 << sector(e);
        }
    }

    /// Net backward revolutions since the first sample [-] (negative: net forward).
    pub fn backward_revolutions(&self) -> f64 {
        -self.precession / (2.0 * PI)
    }

    /// Fraction of the ring's sectors the contact point has visited in contact [-].
    pub fn coverage(&self) -> f64 {
        self.sectors.count_ones() as f64 / WHIRL_SECTORS as f64
    }

    /// Fraction of the time in contact [-] (0 before any time has passed).
    pub fn contact_fraction(&self) -> f64 {
        if self.total_time > 0.0 {
            self.contact_time / self.total_time
        } else {
            0.0
        }
    }

    /// The verdict: at least `whirl_revolutions` net backward revolutions and every sector of
    /// the ring touched in contact.
    pub fn whirl(&self, settings: &MetricSettings) -> bool {
        self.backward_revolutions() >= settings.whirl_revolutions
            && self.sectors.count_ones() as usize == WHIRL_SECTORS
    }

    const SAVED_LEN: usize = 7;

    fn save(&self, out: &mut Vec<f64>) {
        let [px, py] = self.prev.unwrap_or([f64::NAN; 2]);
        out.push(px);
        out.push(py);
        out.push(self.precession);
        out.push(self.sectors as f64);
        out.push(self.contact_time);
        out.push(self.total_time);
        out.push(if self.masked { 1.0 } else { 0.0 });
    }

    fn restore(s: &[f64]) -> Result<Self, String> {
        let (px, py) = (s[0], s[1]);
        let prev = if px.is_nan() && py.is_nan() {
            None
        } else if px.is_finite() && py.is_finite() {
            Some([px, py])
        } else {
            return Err(format!("whirl position ({px}, {py}) is not finite"));
        };
        let sectors = s[3];
        if !(sectors >= 0.0 && sectors < (1u32 << WHIRL_SECTORS) as f64 && sectors.fract() == 0.0) {
            return Err(format!(
                "whirl sector mask {sectors} is not a {WHIRL_SECTORS}-bit mask"
            ));
        }
        let (ct, tt) = (s[4], s[5]);
        if !(s[2].is_finite() && ct >= 0.0 && tt >= ct && tt.is_finite())
            || !(s[6] == 0.0 || s[6] == 1.0)
        {
            return Err("whirl tracker values are inconsistent".into());
        }
        Ok(Self {
            prev,
            masked: s[6] == 1.0,
            precession: s[2],
            sectors: sectors as u32,
            contact_time: ct,
            total_time: tt,
        })
    }
}

/// What the metrics read at one bearing at one accepted state (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BearingSample {
    /// Journal position in the fixed frame [m] (the orbit).
    pub journal: [f64; 2],
    /// Journal relative to the inner-ring centre, `e = r_J − r_R` [m], and its rate [m/s].
    pub relative: [f64; 2],
    pub relative_velocity: [f64; 2],
    /// Air gap c_r [m].
    pub air_gap: f64,
    /// Penetration δ [m] (negative: gap open) and normal force F_r [N].
    pub penetration: f64,
    pub normal_force: f64,
    /// Rotor–ring friction power `F_μ v_s` [W] and bearing friction power `−T ω_R` [W].
    pub contact_friction_power: f64,
    pub bearing_friction_power: f64,
    /// Largest ball load [N].
    pub max_ball_load: f64,
    /// Rotor surface speed `Ω r_r` and ring surface speed `ω_R r_i` [m/s].
    pub rotor_surface_speed: f64,
    pub ring_surface_speed: f64,
}

impl BearingSample {
    /// Relative slip of the ring surface behind the rotor surface,
    /// `|Ω r_r − ω_R r_i| / |Ω r_r|` [-] (1 with the rotor at rest).
    pub fn slip(&self) -> f64 {
        let v = self.rotor_surface_speed.abs();
        if v > 0.0 {
            (self.rotor_surface_speed - self.ring_surface_speed).abs() / v
        } else {
            1.0
        }
    }

    /// Precession rate of the journal about the ring centre, `(e × ė)/|e|² / 2π` [Hz], positive
    /// about +Z (0 at the centre).
    pub fn whirl_rate(&self) -> f64 {
        let [ex, ey] = self.relative;
        let [vx, vy] = self.relative_velocity;
        let r2 = ex * ex + ey * ey;
        if r2 > 0.0 {
            (ex * vy - ey * vx) / r2 / (2.0 * PI)
        } else {
            0.0
        }
    }

    /// Journal orbit radius `|r_J|` [m].
    pub fn orbit_radius(&self) -> f64 {
        let [x, y] = self.journal;
        (x * x + y * y).sqrt()
    }

    /// Whether every field is finite: their sum is (a sum of finite values overflows only
    /// beyond 1e308, far outside anything physical, and would then be refused too).
    fn is_finite(&self) -> bool {
        (self.journal[0]
            + self.journal[1]
            + self.relative[0]
            + self.relative[1]
            + self.relative_velocity[0]
            + self.relative_velocity[1]
            + self.air_gap
            + self.penetration
            + self.normal_force
            + self.contact_friction_power
            + self.bearing_friction_power
            + self.max_ball_load
            + self.rotor_surface_speed
            + self.ring_surface_speed)
            .is_finite()
    }
}

/// Peaks and totals of one bearing since the drop.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BearingSeverity {
    /// Largest ball load [N].
    pub peak_ball_load: f64,
    /// Largest normal contact force [N] and penetration [m] (0 if never in contact).
    pub peak_force: f64,
    pub peak_penetration: f64,
    /// Largest journal orbit radius squared [m²] (the root is taken when reported).
    orbit_max_squared: f64,
    /// Energies dissipated by the rotor–ring friction and by the bearing friction [J].
    pub contact_friction_energy: f64,
    pub bearing_friction_energy: f64,
    /// Time from the drop to rolling [s], once reached.
    pub time_to_rolling: Option<f64>,
    /// The whirl indicator.
    pub whirl: WhirlTracker,
    /// The last sample's powers (for the trapezoidal rule) [W].
    last_contact_power: f64,
    last_bearing_power: f64,
}

impl BearingSeverity {
    /// Largest journal orbit radius since the drop [m].
    pub fn orbit_max(&self) -> f64 {
        self.orbit_max_squared.sqrt()
    }

    fn add(
        &mut self,
        s: &BearingSample,
        since_drop: f64,
        dt: f64,
        spin_sign: f64,
        set: &MetricSettings,
    ) {
        self.peak_ball_load = self.peak_ball_load.max(s.max_ball_load);
        self.peak_force = self.peak_force.max(s.normal_force);
        self.peak_penetration = self.peak_penetration.max(s.penetration);
        let [x, y] = s.journal;
        self.orbit_max_squared = self.orbit_max_squared.max(x * x + y * y);
        if dt > 0.0 {
            self.contact_friction_energy +=
                0.5 * dt * (self.last_contact_power + s.contact_friction_power);
            self.bearing_friction_energy +=
                0.5 * dt * (self.last_bearing_power + s.bearing_friction_power);
        }
        self.last_contact_power = s.contact_friction_power;
        self.last_bearing_power = s.bearing_friction_power;
        if self.time_to_rolling.is_none() && s.slip() <= set.rolling_slip {
            self.time_to_rolling = Some(since_drop);
        }
        self.whirl
            .push(s.relative, s.penetration, s.air_gap, spin_sign, dt, set);
    }
}

/// The severity metrics of both bearings since the drop.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Severity {
    pub bearings: [BearingSeverity; 2],
    /// Time of the last sample [s] (`None` before the first after the drop).
    last_time: Option<f64>,
}

/// Number of severity outputs per bearing (from `rbK.ball.maxLoad` to `rbK.orbit.max`).
pub const SEVERITY_OUTPUTS: usize = 23;

impl Severity {
    /// Adds the samples of both bearings at an accepted state at time `t` after the drop at
    /// `drop_time`; `spin` is the rotor speed Ω (its sign says what backward is). A sample at or
    /// before the last one's time is ignored (the integrators may offer the same state twice);
    /// so is a non-finite one (the integrator reports that state as its error).
    pub fn observe(
        &mut self,
        t: f64,
        drop_time: f64,
        spin: f64,
        samples: &[BearingSample; 2],
        settings: &MetricSettings,
    ) {
        if t < drop_time || !samples.iter().all(BearingSample::is_finite) {
            return;
        }
        let dt = match self.last_time {
            Some(last) if t <= last => return,
            Some(last) => t - last,
            None => 0.0,
        };
        let spin_sign = if spin < 0.0 { -1.0 } else { 1.0 };
        for (b, s) in self.bearings.iter_mut().zip(samples) {
            b.add(s, t - drop_time, dt, spin_sign, settings);
        }
        self.last_time = Some(t);
    }

    /// Whether either bearing whirls.
    pub fn whirl(&self, settings: &MetricSettings) -> bool {
        self.bearings.iter().any(|b| b.whirl.whirl(settings))
    }

    /// Length of [`Self::save`]'s output.
    pub const SAVED_LEN: usize = 1 + 2 * (9 + WhirlTracker::SAVED_LEN);

    /// The metrics as values, for the FMU state (NaN: absent).
    pub fn save(&self, out: &mut Vec<f64>) {
        out.push(self.last_time.unwrap_or(f64::NAN));
        for b in &self.bearings {
            out.extend_from_slice(&[
                b.peak_ball_load,
                b.peak_force,
                b.peak_penetration,
                b.orbit_max_squared,
                b.contact_friction_energy,
                b.bearing_friction_energy,
                b.time_to_rolling.unwrap_or(f64::NAN),
                b.last_contact_power,
                b.last_bearing_power,
            ]);
            b.whirl.save(out);
        }
    }

    /// Restores [`Self::save`]'s values, checking each: peaks, energies and powers finite and not
    /// negative, times finite (or absent), the whirl tracker consistent.
    pub fn restore(s: &[f64]) -> Result<Self, String> {
        if s.len() != Self::SAVED_LEN {
            return Err(format!(
                "severity metrics have {} values, expected {}",
                s.len(),
                Self::SAVED_LEN
            ));
        }
        let opt = |x: f64, what: &str| -> Result<Option<f64>, String> {
            if x.is_nan() {
                Ok(None)
            } else if x.is_finite() {
                Ok(Some(x))
            } else {
                Err(format!("{what} {x} is not finite"))
            }
        };
        let last_time = opt(s[0], "last metrics time")?;
        let mut bearings = [BearingSeverity::default(); 2];
        for (k, b) in bearings.iter_mut().enumerate() {
            let v = &s[1 + k * (9 + WhirlTracker::SAVED_LEN)..];
            let names = [
                "peak ball load",
                "peak contact force",
                "peak penetration",
                "largest orbit squared",
                "contact friction energy",
                "bearing friction energy",
            ];
            for (x, name) in v[..6].iter().zip(names) {
                if !(x.is_finite() && *x >= 0.0) {
                    return Err(format!("rb{}: {name} {x} must be finite and >= 0", k + 1));
                }
            }
            if !(v[7].is_finite() && v[8].is_finite()) {
                return Err(format!("rb{}: friction powers must be finite", k + 1));
            }
            let ttr = opt(v[6], "time to rolling")?;
            if ttr.is_some_and(|x| x < 0.0) {
                return Err(format!("rb{}: time to rolling must be >= 0", k + 1));
            }
            *b = BearingSeverity {
                peak_ball_load: v[0],
                peak_force: v[1],
                peak_penetration: v[2],
                orbit_max_squared: v[3],
                contact_friction_energy: v[4],
                bearing_friction_energy: v[5],
                time_to_rolling: ttr,
                last_contact_power: v[7],
                last_bearing_power: v[8],
                whirl: WhirlTracker::restore(&v[9..9 + WhirlTracker::SAVED_LEN])
                    .map_err(|e| format!("rb{}: {e}", k + 1))?,
            };
        }
        Ok(Self {
            bearings,
            last_time,
        })
    }
}

/// What [`whirl_indicator`] found at one bearing over a time window of a sampled history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WhirlIndicator {
    /// Start and end of the window [s].
    pub window: (f64, f64),
    /// Fraction of the window's time in contact (penetration > 0) [-].
    pub contact_fraction: f64,
    /// Net precession of the journal about the ring centre in revolutions, positive in the sense
    /// of the spin (backward whirl is negative) [-].
    pub precession_revolutions: f64,
    /// Mean whirl frequency over the window, precession_revolutions / window length [Hz].
    pub whirl_frequency: f64,
    /// Fraction of the ring's sectors the contact point visited in contact [-].
    pub coverage: f64,
    /// Largest rotor–ring contact force in the window [N].
    pub max_contact_force: f64,
    /// The verdict of [`WhirlTracker::whirl`] with the default settings.
    pub whirl: bool,
}

/// The whirl indicator at RB2 over the samples with `time ≥ from` of a history of outputs (the
/// same [`WhirlTracker`] the FMU runs at every accepted step, here on the output samples, which
/// must be dense enough that ψ turns by less than half a turn between two: at 100 µs up to 5 kHz
/// of whirl). The air gap is read off the outputs (`|e| − δ`).
pub fn whirl_indicator(hist: &History, from: f64) -> WhirlIndicator {
    let col = |o: Output| o as usize;
    let settings = MetricSettings::default();
    let mut tracker = WhirlTracker::default();
    let mut out = WhirlIndicator {
        window: (from, from),
        contact_fraction: 0.0,
        precession_revolutions: 0.0,
        whirl_frequency: 0.0,
        coverage: 0.0,
        max_contact_force: 0.0,
        whirl: false,
    };
    let rows: Vec<usize> = (0..hist.time.len())
        .filter(|&i| hist.time[i] >= from)
        .collect();
    let spin: f64 = rows
        .iter()
        .map(|&i| hist.rows[i][col(Output::ROTOR_SPEED)])
        .sum();
    let spin_sign = if spin < 0.0 { -1.0 } else { 1.0 };
    let mut last: Option<f64> = None;
    for &i in &rows {
        let (t, r) = (hist.time[i], &hist.rows[i]);
        let e = [
            r[col(Output::RB2_ROTOR_X)] - r[col(Output::RB2_RING_X)],
            r[col(Output::RB2_ROTOR_Y)] - r[col(Output::RB2_RING_Y)],
        ];
        let pen = r[col(Output::RB2_CONTACT_PEN)];
        let gap = e[0].hypot(e[1]) - pen;
        out.max_contact_force = out.max_contact_force.max(r[col(Output::RB2_CONTACT_FORCE)]);
        match last {
            None => out.window = (t, t),
            Some(_) => out.window.1 = t,
        }
        let dt = last.map_or(0.0, |l| t - l);
        last = Some(t);
        tracker.push(e, pen, gap, spin_sign, dt, &settings);
    }
    out.contact_fraction = tracker.contact_fraction();
    out.precession_revolutions = -tracker.backward_revolutions();
    let span = out.window.1 - out.window.0;
    if span > 0.0 {
        out.whirl_frequency = out.precession_revolutions / span;
    }
    out.coverage = tracker.coverage();
    out.whirl = tracker.whirl(&settings);
    out
}

#[cfg(test)]
#[path = "metrics_tests.rs"]
mod tests;
