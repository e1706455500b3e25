//! Tests of the severity metrics and the whirl indicator on constructed samples with known
//! answers (the model-level checks are in `tests/severity.rs`).

use super::*;

const GAP: f64 = 300e-6;
const DT: f64 = 1e-4;

/// Feeds a path `e(t)` with penetration `|e| − c_r` to a fresh tracker, sampled every `DT` for
/// `t_end`, spin positive.
fn track(t_end: f64, path: impl Fn(f64) -> [f64; 2]) -> WhirlTracker {
    let set = MetricSettings::default();
    let mut w = WhirlTracker::default();
    let n = (t_end / DT).round() as usize;
    for k in 0..=n {
        let t = k as f64 * DT;
        let e = path(t);
        let pen = e[0].hypot(e[1]) - GAP;
        w.push(e, pen, GAP, 1.0, if k == 0 { 0.0 } else { DT }, &set);
    }
    w
}

fn polar(r: f64, a: f64) -> [f64; 2] {
    [r * a.cos(), r * a.sin()]
}

#[test]
fn steady_backward_whirl_counts_its_revolutions_and_is_a_whirl() {
    // 35 Hz backward (against the positive spin) at 100 µm penetration for 0.1 s: 3.5 rev.
    // 35 Hz at 100 µs samples is 12.6° per sample, far below the half turn the unwrap needs, so
    // the count is exact to round-off (1e-9 rev).
    let w = track(0.1, |t| {
        polar(GAP + 100e-6, -PI / 2.0 - 2.0 * PI * 35.0 * t)
    });
    assert!((w.backward_revolutions() - 3.5).abs() < 1e-9, "{w:?}");
    assert_eq!(w.coverage(), 1.0);
    assert_eq!(w.contact_fraction(), 1.0);
    assert!(w.whirl(&MetricSettings::default()));
    // The same motion forward is not a backward whirl.
    let f = track(0.1, |t| {
        polar(GAP + 100e-6, -PI / 2.0 + 2.0 * PI * 35.0 * t)
    });
    assert!((f.backward_revolutions() + 3.5).abs() < 1e-9);
    assert!(!f.whirl(&MetricSettings::default()));
}

#[test]
fn resting_rotor_is_no_whirl_and_touches_one_sector() {
    // Resting at the friction angle (20° up the ring, backward side) with a 1 µm, 500 Hz
    // vibration: no net precession (a periodic wiggle), one sector, always in contact.
    let w = track(0.1, |t| {
        polar(
            GAP + 100e-6 + 1e-6 * (2.0 * PI * 500.0 * t).sin(),
            -PI / 2.0 - 0.35 + 1e-3 * (2.0 * PI * 500.0 * t).cos(),
        )
    });
    assert!(w.backward_revolutions().abs() < 1e-3, "{w:?}");
    assert_eq!(w.coverage(), 1.0 / 12.0);
    assert_eq!(w.contact_fraction(), 1.0);
    assert!(!w.whirl(&MetricSettings::default()));
}

/// A journal bouncing on the bottom of the ring: every 10 ms a parabolic flight from the bottom
/// up to 0.2 c_r from the centre (inside the masked disc) and back, landing 40° further backward
/// (take-off at −90° − 40°k ... but bounded: the landing points walk back and forth over
/// ±60° about the bottom), 2 ms of contact at each landing.
fn bouncing(t: f64) -> [f64; 2] {
    let period = 0.01;
    let k = (t / period).floor();
    let phase = t / period - k;
    // Landing angles swing between −150° and −30° (a triangle wave), never above the centre.
    let swing = |k: f64| -> f64 {
        let m = (k % 6.0) / 3.0;
        let tri = if m < 1.0 { m } else { 2.0 - m };
        -PI / 2.0 + (tri - 0.5) * 2.0 * (60f64).to_radians()
    };
    let (a0, a1) = (swing(k), swing(k + 1.0));
    if phase < 0.2 {
        return polar(GAP + 50e-6, a0);
    }
    // Flight: straight out to 0.2 c_r from the centre and back, while the angle moves on.
    let s = (phase - 0.2) / 0.8;
    let r = GAP * (1.0 - 0.8 * (PI * s).sin());
    polar(r, a0 + (a1 - a0) * s)
}

#[test]
fn bouncing_journal_is_no_whirl_and_never_touches_the_top() {
    let w = track(0.3, bouncing);
    // The landings walk to and fro over 120° of the bottom: no net precession beyond the last
    // half-swing (0.17 rev), contact about 20 % of the time, at most 5 of the 12 sectors.
    assert!(w.backward_revolutions().abs() < 0.2, "{w:?}");
    assert!((w.contact_fraction() - 0.2).abs() < 0.03, "{w:?}");
    assert!(w.coverage() <= 5.0 / 12.0, "{w:?}");
    assert!(!w.whirl(&MetricSettings::default()));
}

#[test]
fn climbing_and_falling_back_is_no_whirl_even_when_counted_backward() {
    // The paper's drop at 15 000 rpm: each impact throws the journal 145° up the backward side
    // in contact, from where it falls back in free flight. Here the fall is taken as a jump back
    // to the bottom through the masked disc, and with a masking so wide (κ = 0.99) that only the
    // climbs are seen: the indicator then counts 0.4 rev backward per cycle, 1.6 rev in four
    // cycles — yet the contact point never reached the top sectors, so it is no whirl.
    let set = MetricSettings {
        whirl_eccentricity: 0.99,
        ..MetricSettings::default()
    };
    let mut w = WhirlTracker::default();
    for cycle in 0..4 {
        for k in 0..=40 {
            let a = -PI / 2.0 - (145f64).to_radians() * k as f64 / 40.0;
            let dt = if cycle == 0 && k == 0 { 0.0 } else { DT };
            w.push(polar(GAP + 20e-6, a), 20e-6, GAP, 1.0, dt, &set);
        }
        // The fall: masked samples near the centre, then the landing at the bottom.
        for r in [0.5, 0.1, 0.5] {
            w.push(polar(r * GAP, 0.3), (r - 1.0) * GAP, GAP, 1.0, DT, &set);
        }
        // Landing just behind the bottom (the shorter arc from the last climb point, 145° up,
        // is back down the same side).
        w.push(polar(GAP + 20e-6, -PI / 2.0), 20e-6, GAP, 1.0, DT, &set);
    }
    assert!(w.coverage() < 1.0, "{w:?}");
    assert!(!w.whirl(&set), "{w:?}");
}

#[test]
fn centre_passes_with_small_loops_count_no_revolutions_once_masked() {
    // A journal crossing the ring centre along x, bouncing between the two sides, while the ring
    // vibrates about it in small 0.1 c_r circles at 2.5 kHz (4 samples a loop): near the centre the relative
    // position loops round the origin, each loop a full revolution of the raw angle.
    let path = |t: f64| {
        let x = GAP * 0.95 * (2.0 * PI * 20.0 * t).sin();
        let loop_ = polar(0.1 * GAP, 2.0 * PI * 2500.0 * t);
        [x + loop_[0], 2e-6 + loop_[1]]
    };
    // With the default mask (0.5 c_r) the loops are not counted: the net precession stays at
    // the chord sweeps of the straight crossings, which cancel over whole oscillations.
    let masked = track(0.1, path);
    assert!(masked.backward_revolutions().abs() < 0.2, "{masked:?}");
    // Without the mask, the same path reads as many revolutions (the corruption the mask
    // prevents): at least 5 net.
    let set = MetricSettings {
        whirl_eccentricity: 0.0,
        ..MetricSettings::default()
    };
    let mut raw = WhirlTracker::default();
    for k in 0..=1000 {
        let t = k as f64 * DT;
        let e = path(t);
        raw.push(e, e[0].hypot(e[1]) - GAP, GAP, 1.0, DT, &set);
    }
    assert!(raw.backward_revolutions().abs() > 5.0, "{raw:?}");
    // The straight crossings by themselves (no loops) read zero net with or without the mask.
    let straight = track(0.1, |t| [GAP * 0.95 * (2.0 * PI * 20.0 * t).sin(), 2e-6]);
    assert!(straight.backward_revolutions().abs() < 1e-9);
}

fn sample(load: f64, p_contact: f64, p_bearing: f64, slip: f64) -> BearingSample {
    BearingSample {
        journal: [0.0, -GAP - 10e-6],
        relative: [0.0, -GAP - 10e-6],
        relative_velocity: [0.0, 0.0],
        air_gap: GAP,
        penetration: 10e-6,
        normal_force: 1000.0,
        contact_friction_power: p_contact,
        bearing_friction_power: p_bearing,
        max_ball_load: load,
        rotor_surface_speed: 50.0,
        ring_surface_speed: 50.0 * (1.0 - slip),
    }
}

#[test]
fn energies_integrate_the_powers_and_time_to_rolling_is_the_first_crossing() {
    // Powers ramp linearly P(t) = 1000 t W (contact) and 10 t W (bearing) from the drop at
    // t = 0.02 s for 0.01 s: the trapezoidal rule is exact for a linear integrand, 0.05 J and
    // 5e-4 J. The slip falls linearly from 1 to 0 over the same 10 ms, so it reaches 0.05 at
    // 9.5 ms: with samples every 0.1 ms, the first sample at or below it is exactly there.
    let set = MetricSettings::default();
    let mut s = Severity::default();
    let td = 0.02;
    for k in 0..=100 {
        let tau = k as f64 * DT;
        let x = sample(100.0 + k as f64, 1000.0 * tau, 10.0 * tau, 1.0 - tau / 0.01);
        s.observe(td + tau, td, 1.0, &[x, x], &set);
    }
    let b = &s.bearings[0];
    assert!((b.contact_friction_energy - 0.05).abs() < 1e-12, "{b:?}");
    assert!((b.bearing_friction_energy - 5e-4).abs() < 1e-14, "{b:?}");
    assert!((b.time_to_rolling.unwrap() - 0.0095).abs() < 1e-12, "{b:?}");
    assert_eq!(b.peak_ball_load, 200.0);
    // A sample before the drop, a repeated time and a non-finite sample change nothing.
    let before = s;
    let x = sample(1e6, 1e6, 1e6, 0.0);
    s.observe(td - 1e-3, td, 1.0, &[x, x], &set);
    s.observe(td + 0.01, td, 1.0, &[x, x], &set);
    let mut bad = x;
    bad.normal_force = f64::NAN;
    s.observe(td + 0.02, td, 1.0, &[bad, bad], &set);
    assert_eq!(s, before);
}

#[test]
fn saved_metrics_restore_bit_for_bit_and_corrupt_fields_are_refused() {
    let set = MetricSettings::default();
    let mut s = Severity::default();
    for k in 0..500 {
        let t = k as f64 * DT;
        let e = polar(GAP + 50e-6, -2.0 * PI * 30.0 * t);
        let mut x = sample(300.0, 20.0, 1.0, 0.5);
        x.relative = e;
        x.journal = e;
        s.observe(t, 0.0, 1.0, &[x, x], &set);
    }
    let mut v = Vec::new();
    s.save(&mut v);
    assert_eq!(v.len(), Severity::SAVED_LEN);
    let back = Severity::restore(&v).unwrap();
    assert_eq!(back, s);
    let mut w = Vec::new();
    back.save(&mut w);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&w), bits(&v));
    // Each kind of corruption names what is wrong.
    let per = 9 + WhirlTracker::SAVED_LEN;
    for (i, value, what) in [
        (1, -1.0, "peak ball load"),
        (1 + 4, f64::INFINITY, "contact friction energy"),
        (1 + per + 5, f64::NAN, "bearing friction energy"),
        (1 + 6, -0.5, "time to rolling"),
        (1 + 9 + 3, 4096.0, "sector mask"),
        (1 + 9 + 3, 3.5, "sector mask"),
        (1 + 9, f64::INFINITY, "whirl position"),
        (1 + 9 + 1, f64::NAN, "whirl position"),
        (1 + 9 + 4, 1e9, "inconsistent"),
        (1 + 9 + 6, 0.5, "inconsistent"),
    ] {
        let mut c = v.clone();
        c[i] = value;
        let e = Severity::restore(&c).unwrap_err();
        assert!(e.contains(what), "{i} = {value}: {e}");
    }
    assert!(Severity::restore(&v[1..]).is_err());
}

#[test]
fn sector_and_angle_increments_equal_their_atan2_definitions() {
    // 10 000 directions (avoiding the sector boundaries by 1e-9 rad, where either side is
    // right) and increments from 1e-6 rad to 3 rad either way, against atan2.
    for k in 0..10_000 {
        let a = -PI + (k as f64 + 0.37) * (2.0 * PI / 10_000.0);
        let e = polar(3e-4, a);
        let want = ((a + PI) / (PI / 6.0)).floor() as usize;
        let frac = (a + PI) / (PI / 6.0) - want as f64;
        if frac > 1e-9 && frac < 1.0 - 1e-9 {
            assert_eq!(sector(e), want.min(11), "angle {a}");
        }
        for d in [1e-6, 3e-3, 0.0999, 0.1001, 0.5, 1.5, 3.0] {
            for sgn in [1.0, -1.0] {
                let got = angle_between(e, polar(2.9e-4, a + sgn * d));
                assert!((got - sgn * d).abs() < 2e-8 * d.max(1e-3), "{a} {d}: {got}");
            }
        }
    }
}
