//! Deterministic fuzzing of [`parse_eng`]: thousands of random mutations of the built-in files
//! (and some plain garbage) must never panic, and must give either valid motors or an error
//! that names a line.

use super::{parse_eng, BUILTIN_FILES};
use std::panic::catch_unwind;

/// xorshift64* (Vigna, "An experimental exploration of Marsaglia's xorshift generators", 2016).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in `0..n` (`n` > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const JUNK: [&str; 16] = [
    "0", "-0", "-1", "1e400", "-1e308", "1e308", "nan", "NaN", "inf", "-inf", "0.5", "1e-320", "x",
    ";", "\t", "17 0.2 3",
];

/// Applies one random edit to the lines of a file.
fn mutate(rng: &mut Rng, lines: &mut Vec<String>) {
    if lines.is_empty() {
        lines.push(rng.pick(&JUNK).to_string());
        return;
    }
    let i = rng.below(lines.len());
    match rng.below(7) {
        0 => drop(lines.remove(i)),
        1 => lines.insert(i, lines[i].clone()),
        2 => {
            let j = rng.below(lines.len());
            lines.swap(i, j);
        }
        3 => lines.insert(i, format!("{} {}", rng.pick(&JUNK), rng.pick(&JUNK))),
        4 => lines[i] = format!("{} {}", lines[i], rng.pick(&JUNK)),
        5 => {
            let line: Vec<char> = lines[i].chars().collect();
            let replacement = rng.pick(&["0", "9", ".", "-", "e", " ", ";", "\r", "é", "\u{0}"]);
            let at = rng.below(line.len() + 1);
            let (head, tail) = line.split_at(at);
            let tail: String = tail.iter().skip(1).collect();
            lines[i] = format!("{}{replacement}{tail}", head.iter().collect::<String>());
        }
        _ => lines.truncate(i),
    }
}

/// Parses `text` and checks the outcome: no panic; valid motors or a line-naming error.
/// Returns whether it parsed.
fn check(text: &str) -> bool {
    let result = catch_unwind(|| parse_eng(text));
    let Ok(result) = result else { panic!("parse_eng panicked on {text:?}") };
    match result {
        Ok(motors) => {
            for motor in motors {
                let curve = &motor.curve;
                let points = curve.points();
                assert_eq!(points[0].0, 0.0, "{text:?}");
                assert!(points.iter().all(|p| p.0.is_finite() && p.1.is_finite() && p.1 >= 0.0));
                assert!(points.windows(2).all(|w| w[0].0 < w[1].0), "{text:?}");
                assert!(curve.total_impulse_n_s().is_finite() && curve.burn_time_s() > 0.0);
                let burnt_kg = motor.propellant_burnt_kg(curve.burn_time_s() / 2.0);
                assert!((0.0..=motor.propellant_mass_kg).contains(&burnt_kg), "{text:?}");
                assert!(motor.propellant_mass_kg < motor.total_mass_kg);
            }
            true
        }
        Err(error) => {
            let message = error.to_string();
            assert!(message.contains("line ") || message.contains("no motor"), "{message}");
            false
        }
    }
}

#[test]
fn fuzz_mutated_builtin_files_never_panic() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut parsed = 0;
    for round in 0..4000 {
        let (_, text) = BUILTIN_FILES[round % BUILTIN_FILES.len()];
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        for _ in 0..=rng.below(4) {
            mutate(&mut rng, &mut lines);
        }
        let mut mutated = lines.join(rng.pick(&["\n", "\r\n"]));
        if rng.below(8) == 0 {
            let cut = rng.below(mutated.len() + 1);
            let cut = (0..=cut).rev().find(|&c| mutated.is_char_boundary(c)).unwrap_or(0);
            mutated.truncate(cut);
        }
        parsed += usize::from(check(&mutated));
    }
    // Both outcomes must be exercised for the loop to test anything.
    assert!((400..3600).contains(&parsed), "{parsed} of 4000 parsed");
}

#[test]
fn fuzz_random_bytes_never_panic() {
    let mut rng = Rng(12345);
    for _ in 0..1000 {
        let length = rng.below(400);
        let bytes: Vec<u8> = (0..length).map(|_| rng.next() as u8).collect();
        assert!(!check(&String::from_utf8_lossy(&bytes)));
        let digits: String =
            (0..length).map(|_| b"0123456789 .-e\n;"[rng.below(16)] as char).collect();
        let _ = check(&format!("M 1 1 0 0 1 X\n{digits}"));
    }
}
