//! The integer conversions of the parameter calls, with the arithmetic written out.
//! (tests/mesa_probes.rs checks the same functions against Mesa's output.)

use glimmer_state::int_conversion::*;

#[test]
fn int_colors_to_float() {
    // Mesa: ((2·(float)c + 1) as f64 · 1/(2^32 − 2)) as f32.
    // i32::MAX: (float)c = 2147483648 (rounded), 2·c + 1 = 4294967296 (the +1 is lost in f32);
    // 4294967296 / 4294967294 = 1.00000000047 → 1.0 in f32.
    assert_eq!(int_to_float_color(i32::MAX), 1.0);
    // i32::MIN: −4294967296 + 1 → −4294967296 in f32; / 4294967294 → −1.0.
    assert_eq!(int_to_float_color(i32::MIN), -1.0);
    // 0: 1 / 4294967294 = 2.3283064e-10, which rounds to 2^-32 in f32 — not 0.
    assert_eq!(int_to_float_color(0), 2f32.powi(-32));
    // −1: (−2 + 1) / 4294967294 = −2^-32.
    assert_eq!(int_to_float_color(-1), -(2f32.powi(-32)));
    // 1: 3 / 4294967294 → 3·2^-32.
    assert_eq!(int_to_float_color(1), 3.0 * 2f32.powi(-32));
    // 2^30: (2^31 + 1) → 2^31 in f32; 2^31 / (2^32 − 2) = 0.50000000023 → 0.5.
    assert_eq!(int_to_float_color(1 << 30), 0.5);
    assert_eq!(int_to_float_color(-(1 << 30)), -0.5);
}

#[test]
fn float_colors_to_int() {
    // (int)(2147483647 · x), truncating.
    assert_eq!(float_to_int_color(1.0), 2147483647);
    assert_eq!(float_to_int_color(-1.0), -2147483647);
    // 0.5 → 1073741823.5 → 1073741823.
    assert_eq!(float_to_int_color(0.5), 1073741823);
    // 0.25 → 536870911.75 → 536870911; −0.5 → −1073741823.
    assert_eq!(float_to_int_color(0.25), 536870911);
    assert_eq!(float_to_int_color(-0.5), -1073741823);
    // 0.2f32 = 0.20000000298… → 429496735.8 → 429496735.
    assert_eq!(float_to_int_color(0.2), 429496735);
    // −2^-32 → −0.5 → 0 (truncation toward zero).
    assert_eq!(float_to_int_color(-(2f32.powi(-32))), 0);
    // Out of range: 1.5 → 3221225470.5 does not fit; x86-64 gives i32::MIN, and so does Mesa.
    assert_eq!(float_to_int_color(1.5), i32::MIN);
    assert_eq!(float_to_int_color(2.0), i32::MIN);
    assert_eq!(float_to_int_color(-2.0), i32::MIN);
    assert_eq!(float_to_int_color(f32::NAN), i32::MIN);
}

#[test]
fn round_trip_of_an_int_color() {
    // 123456789 → (float)123456792 → 2·c + 1 = 246913585 → 246913584 in f32 → ·1/(2^32 − 2)
    // = 0.057484… ; back: 2147483647 · that = 123456791.9… → 123456791 (Mesa gives the same).
    assert_eq!(float_to_int_color(int_to_float_color(123456789)), 123456791);
}

#[test]
fn other_values_truncate() {
    assert_eq!(float_to_int_truncated(1.7), 1);
    assert_eq!(float_to_int_truncated(-1.7), -1);
    assert_eq!(float_to_int_truncated(2.5), 2);
    assert_eq!(float_to_int_truncated(-2.5), -2);
    assert_eq!(float_to_int_truncated(127.6), 127);
    assert_eq!(float_to_int_truncated(16777216.0), 16777216);
    assert_eq!(float_to_int_truncated(3e9), i32::MIN);
    assert_eq!(float_to_int_truncated(-3e9), i32::MIN);
    assert_eq!(float_to_int_truncated(f32::NAN), i32::MIN);
}

#[test]
fn material_queries_round_half_away_from_zero() {
    assert_eq!(float_to_int_rounded(10.5), 11);
    assert_eq!(float_to_int_rounded(2.5), 3);
    assert_eq!(float_to_int_rounded(-3.5), -4);
    assert_eq!(float_to_int_rounded(0.49999997), 0);
    assert_eq!(float_to_int_rounded(-0.5), -1);
    // 3e9 fits a 64-bit long; its low 32 bits are 3000000000 − 2^32 = −1294967296.
    assert_eq!(float_to_int_rounded(3e9), -1294967296);
    // NaN: lroundf gives LONG_MIN, whose low 32 bits are 0.
    assert_eq!(float_to_int_rounded(f32::NAN), 0);
}
