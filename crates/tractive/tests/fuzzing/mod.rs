//! The fuzzing harness shared by the `fuzz` tests of both crates: a seeded generator, the case
//! loop with its budget and failure log, and the generated inputs both crates feed (scenario
//! text, `--set` values, profile files).
//!
//! Budget: `TRACTIVE_FUZZ_SECONDS` (per target) and `TRACTIVE_FUZZ_CASES` (per target); a target
//! stops at whichever comes first, after 60 s when neither is set. `TRACTIVE_FUZZ_SEED` sets the
//! first case's seed (default: from the clock); case i uses seed + i·φ (φ = 0x9e37_79b9_7f4a_7c15),
//! so `TRACTIVE_FUZZ_SEED=<a failing case's seed> TRACTIVE_FUZZ_CASES=1` replays that case.

use std::fmt::Write as _;
use std::panic::{self, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// A case taking longer than this is reported as a hang.
pub const HANG: Duration = Duration::from_secs(10);

const STEP: u64 = 0x9e37_79b9_7f4a_7c15;

/// SplitMix64: small, fast and reproducible from one `u64`.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(STEP);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (`n` > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// Any number a user might type or a program compute: plausible, tiny, huge, negative,
    /// zero, subnormal, non-finite, or random bits.
    pub fn any_f64(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::from_bits(self.next_u64()),
            1 => *self.pick(&[
                0.0,
                -0.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::MAX,
                f64::MIN,
                f64::MIN_POSITIVE,
                5e-324,
                f64::EPSILON,
                1.0,
                -1.0,
            ]),
            2 => 10f64.powi(self.below(700) as i32 - 350),
            3 => -(10f64.powi(self.below(700) as i32 - 350)),
            4 => self.range(-1.0, 1.0),
            5 => self.range(-1e3, 1e3),
            6 => self.below(2000) as f64,
            _ => self.range(-1e6, 1e6).round(),
        }
    }

    /// `value` scaled by a random factor, from slightly to absurdly off.
    pub fn scaled(&mut self, value: f64) -> f64 {
        value
            * *self.pick(&[
                -1.0, 0.0, 1e-12, 1e-6, 1e-3, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e3, 1e6, 1e12,
            ])
    }
}

/// A number as a user might write it, TOML or not: every float format, integer extremes,
/// NaN and infinity spellings, separators, signs, out-of-range literals.
pub fn number_text(rng: &mut Rng) -> String {
    let v = rng.any_f64();
    match rng.below(10) {
        0 => format!("{v:?}"),
        1 => format!("{v:e}"),
        2 => format!("{v}"),
        3 => format!("{}", v as i64),
        4 => rng
            .pick(&[
                "nan",
                "+nan",
                "-nan",
                "inf",
                "+inf",
                "-inf",
                "NaN",
                "Inf",
                "-Infinity",
                "infinity",
                "1e309",
                "-1e400",
                "1e-400",
                "0x7ff0",
                "0o777",
                "0b101",
                "1_000",
                "1__0",
                "_1",
                "+5",
                ".5",
                "5.",
                "1e",
                "--1",
                "+-1",
                "0.0.0",
                "1,5",
                "١٢٣",
            ])
            .to_string(),
        5 => rng
            .pick(&[
                "9223372036854775807",
                "9223372036854775808",
                "-9223372036854775808",
                "-9223372036854775809",
                "18446744073709551616",
                "99999999999999999999999999999999",
                "4294967295",
                "4294967296",
                "0",
                "-0",
                "00",
                "007",
            ])
            .to_string(),
        6 => format!("{}", rng.next_u64() as i64),
        7 => format!("{:.3}", rng.range(-50.0, 50.0)),
        8 => format!("{}e{}", rng.below(10), rng.below(800) as i32 - 400),
        _ => format!("{}", rng.below(100)),
    }
}

/// Text of every script and of none: ASCII, accents, CJK, emoji, controls, quotes, a lone
/// surrogate's replacement, right-to-left marks.
pub fn unicode_text(rng: &mut Rng, max_len: usize) -> String {
    const PIECES: &[&str] = &[
        "a", "Z", "_", " ", "-", ".", "=", "[", "]", "{", "}", "\"", "'", "\\", "#", ",", "\t",
        "é", "ł", "ß", "Ω", "μ", "‰", "—", "中", "文", "🚂", "\u{200f}", "\u{feff}", "\u{0}",
        "\u{7f}", "\u{fffd}", "\r", "\n", "\u{2028}", "𝟘", "ﬁ",
    ];
    let len = rng.below(max_len + 1);
    (0..len).map(|_| *rng.pick(PIECES)).collect()
}

/// A TOML value of any type, most of them the wrong one somewhere: numbers, NaN and infinity,
/// booleans, strings (the words the scenario knows and unicode), arrays small and huge, nested
/// arrays and tables, dates, and text that is no TOML at all.
pub fn value_text(rng: &mut Rng) -> String {
    match rng.below(16) {
        0..=4 => number_text(rng),
        5 => rng.pick(&["true", "false", "True", "yes", "1"]).to_string(),
        6 => format!(
            "\"{}\"",
            rng.pick(&[
                "wet",
                "dry",
                "wet_linear_fit",
                "schedule",
                "automatic",
                "polach",
                "ideal",
                "lumped",
                "drawbar",
                "all",
                "figures",
                "summary_only",
                "",
                "WET",
                " dry",
            ])
        ),
        7 => format!(
            "\"{}\"",
            unicode_text(rng, 12).replace(['"', '\\', '\n', '\r'], "")
        ),
        8 => {
            let n = rng.below(8);
            let items: Vec<String> = (0..n).map(|_| number_text(rng)).collect();
            format!("[{}]", items.join(", "))
        }
        9 => {
            // A huge array: thousands of entries, all alike or all different.
            let n = 1000 + rng.below(20_000);
            let same = rng.chance(0.5);
            let items: Vec<String> = (0..n)
                .map(|i| {
                    if same {
                        "0.5".to_string()
                    } else {
                        format!("{}", i)
                    }
                })
                .collect();
            format!("[{}]", items.join(","))
        }
        10 => {
            let deepest = if rng.chance(0.1) { 5000 } else { 100 };
            let depth = 1 + rng.below(deepest);
            format!("{}1{}", "[".repeat(depth), "]".repeat(depth))
        }
        11 => {
            let deepest = if rng.chance(0.1) { 5000 } else { 100 };
            let depth = 1 + rng.below(deepest);
            format!("{}1{}", "{ a = ".repeat(depth), " }".repeat(depth))
        }
        12 => rng
            .pick(&[
                "[{ t_s = 1.0, position = 2 }]",
                "[{ t_s = 0, position = 1, field_step = 9 }]",
                "{ t_s = 1, position = 2 }",
                "[{ length_m = 1e-300, gradient_permille = 100 }]",
                "[{ length_m = 1, gradient_permille = 0, curve_radius_m = 100 }]",
                "{}",
                "[]",
                "[[]]",
                "[1, \"a\", true]",
                "1979-05-27T07:32:00Z",
                "07:32:00",
                "1979-05-27",
            ])
            .to_string(),
        13 => unicode_text(rng, 16),
        14 => format!("'''{}'''", unicode_text(rng, 10).replace('\'', "")),
        _ => rng
            .pick(&[
                "", " ", "=", "==", "\"", "[", "]", "{", "}", "#", "\"\"\"", "nul",
            ])
            .to_string(),
    }
}

/// Lines of `text` that assign a value (`key = value`), as byte ranges of the value.
fn assignment_values(text: &str) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        if let Some(eq) = code.find('=') {
            let value = code[eq + 1..].trim_end_matches(['\n', '\r']);
            if !value.trim().is_empty() {
                spans.push((start + eq + 1, start + eq + 1 + value.len()));
            }
        }
        start += line.len();
    }
    spans
}

/// A char boundary of `text` at or before `at`.
fn boundary(text: &str, mut at: usize) -> usize {
    at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// A scenario file mutated from `base` by 1–6 edits: a value replaced by any value, a line
/// deleted or doubled, a header turned into an array of tables, an unknown or deeply dotted key,
/// a key or table inserted, noise spliced in, the text cut short.
pub fn mutated_scenario(rng: &mut Rng, base: &str) -> String {
    let mut text = base.to_string();
    for _ in 0..1 + rng.below(6) {
        let lines: Vec<&str> = text.lines().collect();
        let line = if lines.is_empty() {
            0
        } else {
            rng.below(lines.len())
        };
        text = match rng.below(10) {
            0..=3 => {
                let spans = assignment_values(&text);
                if spans.is_empty() {
                    text
                } else {
                    let (a, b) = *rng.pick(&spans);
                    format!("{} {}{}", &text[..a], value_text(rng), &text[b..])
                }
            }
            4 => {
                let mut kept = lines.clone();
                if !kept.is_empty() {
                    kept.remove(line);
                }
                kept.join("\n")
            }
            5 => {
                let mut doubled = lines.clone();
                if let Some(l) = lines.get(line) {
                    doubled.insert(line, l);
                }
                doubled.join("\n")
            }
            6 => {
                let key = match rng.below(4) {
                    0 => unicode_text(rng, 8),
                    1 => {
                        let deepest = if rng.chance(0.1) { 20_000 } else { 50 };
                        let depth = 2 + rng.below(deepest);
                        vec!["k"; depth].join(".")
                    }
                    2 => rng
                        .pick(&[
                            "name",
                            "duration_s",
                            "mass_t",
                            "segments",
                            "schedule",
                            "rail",
                        ])
                        .to_string(),
                    _ => "unknown_key".to_string(),
                };
                let mut inserted = lines.clone();
                let new = format!("{key} = {}", value_text(rng));
                inserted.insert(line.min(inserted.len()), &new);
                inserted.join("\n")
            }
            7 => {
                let header = rng
                    .pick(&[
                        "[simulation]",
                        "[[simulation]]",
                        "[motor.magnetisation]",
                        "[[control.schedule]]\nt_s = 0\nposition = 1",
                        "[[track.segments]]\nlength_m = 10\ngradient_permille = 0",
                        "[train.resistance]",
                        "[name]",
                        "[]",
                        "[a.b.c.d.e.f.g]",
                    ])
                    .to_string();
                let mut inserted = lines.clone();
                inserted.insert(line.min(inserted.len()), &header);
                inserted.join("\n")
            }
            8 => {
                let at = boundary(&text, rng.below(text.len() + 1));
                format!("{}{}{}", &text[..at], unicode_text(rng, 6), &text[at..])
            }
            _ => {
                let at = boundary(&text, rng.below(text.len() + 1));
                text[..at].to_string()
            }
        };
    }
    text
}

/// A `--set` assignment: a path of the scenario (or one made up, deep, empty or odd), `=`,
/// and any value text.
pub fn set_assignment(rng: &mut Rng, paths: &[String]) -> String {
    let path = match rng.below(10) {
        0..=6 => rng.pick(paths).clone(),
        7 => format!("{}.{}", rng.pick(paths), rng.pick(&["x", "0", "[0]", ""])),
        8 => {
            let deepest = if rng.chance(0.1) { 20_000 } else { 30 };
            let depth = 1 + rng.below(deepest);
            vec!["a"; depth].join(".")
        }
        _ => unicode_text(rng, 10),
    };
    let sep = if rng.chance(0.95) { "=" } else { "" };
    format!("{path}{sep}{}", value_text(rng))
}

/// A profile file mutated from `base` (a SIMPACK file or `y z` text): points moved, doubled,
/// deleted or spiked, settings replaced by any value, blocks cut or repeated, noise spliced in.
pub fn mutated_profile(rng: &mut Rng, base: &str) -> String {
    let mut lines: Vec<String> = base.lines().map(String::from).collect();
    for _ in 0..1 + rng.below(5) {
        if lines.is_empty() {
            lines.push(value_text(rng));
            continue;
        }
        let i = rng.below(lines.len());
        match rng.below(9) {
            0 => {
                lines[i] = format!("{} {}", number_text(rng), number_text(rng));
            }
            1 => {
                let mut fields: Vec<String> =
                    lines[i].split_whitespace().map(String::from).collect();
                if let Some(f) = fields.first_mut() {
                    let v: f64 = f.parse().unwrap_or(0.0);
                    *f = format!("{}", rng.scaled(v) + rng.range(-1.0, 1.0));
                }
                lines[i] = fields.join(" ");
            }
            2 => {
                let copies = 1 + rng.below(3);
                for _ in 0..copies {
                    lines.insert(i, lines[i].clone());
                }
            }
            3 => {
                let n = 1 + rng.below(lines.len().min(40));
                lines.drain(i..(i + n).min(lines.len()));
            }
            4 => {
                if let Some((key, _)) = lines[i].split_once('=') {
                    lines[i] = format!("{key}= {}", value_text(rng));
                } else {
                    lines[i] = format!("{} = {}", lines[i].trim(), value_text(rng));
                }
            }
            5 => {
                let block = *rng.pick(&[
                    "header.begin",
                    "header.end",
                    "spline.begin",
                    "spline.end",
                    "point.begin",
                    "point.end",
                    "type = 0",
                    "type = 1",
                    "mirror.y = 1",
                    "inversion = 1",
                    "units.len.f = 0",
                    "units.len.f = 1e308",
                    "shift.z = 1e308",
                    "bound.y.min = 1e9",
                ]);
                lines.insert(i, block.to_string());
            }
            6 => {
                let at = boundary(&lines[i], rng.below(lines[i].len() + 1));
                let noise = unicode_text(rng, 4);
                lines[i].insert_str(at, &noise);
            }
            7 => {
                // Many extra points past the end: a long or dense profile.
                let n = 1 + rng.below(5000);
                let y0 = rng.range(-100.0, 100.0);
                let dy = *rng.pick(&[1e-9, 1e-3, 0.1, 1.0, -0.1]);
                let extra: Vec<String> = (0..n)
                    .map(|k| format!("{} {}", y0 + k as f64 * dy, rng.range(-1.0, 1.0)))
                    .collect();
                lines.splice(i..i, extra);
            }
            _ => lines.truncate(i),
        }
    }
    lines.join("\n")
}

/// One case: its generator and a description of the input, kept for the failure report.
pub struct Case {
    pub rng: Rng,
    input: String,
    outcome: &'static str,
}

impl Case {
    /// Records what this case feeds in (replaces the previous description).
    pub fn input(&mut self, description: impl Into<String>) {
        self.input = description.into();
    }

    /// Names how the case ended (`refused`, `ran`, …), counted in the closing line.
    pub fn outcome(&mut self, outcome: &'static str) {
        self.outcome = outcome;
    }
}

struct Budget {
    seed: u64,
    cases: u64,
    time: Duration,
}

fn env_u64(name: &str) -> Option<u64> {
    let text = std::env::var(name).ok()?;
    let text = text.trim();
    let parsed = match text.strip_prefix("0x") {
        Some(hex) => u64::from_str_radix(hex, 16),
        None => text.parse(),
    };
    Some(parsed.unwrap_or_else(|e| panic!("{name}={text}: {e}")))
}

fn budget() -> Budget {
    let seconds = env_u64("TRACTIVE_FUZZ_SECONDS");
    let cases = env_u64("TRACTIVE_FUZZ_CASES");
    let seed = env_u64("TRACTIVE_FUZZ_SEED").unwrap_or_else(|| {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64)
    });
    let time = match (seconds, cases) {
        (Some(s), _) => Duration::from_secs(s),
        (None, Some(_)) => Duration::MAX,
        (None, None) => Duration::from_secs(60),
    };
    Budget {
        seed,
        cases: cases.unwrap_or(u64::MAX),
        time,
    }
}

/// Keeps the message and place of the last panic of this thread.
fn capture_panics() -> Arc<Mutex<String>> {
    let last = Arc::new(Mutex::new(String::new()));
    let store = Arc::clone(&last);
    panic::set_hook(Box::new(move |info| {
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let place = info
            .location()
            .map_or(String::new(), |l| format!(" at {}:{}", l.file(), l.line()));
        if let Ok(mut last) = store.lock() {
            *last = format!("panicked{place}: {message}");
        }
    }));
    last
}

/// The input, cut to a readable length, on one line.
fn shorten(input: &str) -> String {
    const MAX: usize = 2000;
    let escaped = format!("{input:?}");
    if escaped.len() <= MAX {
        escaped
    } else {
        let cut = boundary(&escaped, MAX);
        format!("{}… ({} bytes)", &escaped[..cut], input.len())
    }
}

/// Runs `case` over seeded cases within the budget. A case fails by returning an error, by
/// panicking, or by taking longer than [`HANG`] (a watchdog names it while it still runs).
/// Each failure is printed at once with its seed and the command that replays it; the test
/// fails at the end if any case did. The whole input of a failure is written to
/// `$TMPDIR/tractive-fuzz-<target>-<seed>.txt`, and the seed of the running case is kept in
/// `$TMPDIR/tractive-fuzz-<target>-<process id>.seed`, for a case that aborts the process.
pub fn fuzz(
    package: &str,
    test: &str,
    target: &str,
    mut case: impl FnMut(&mut Case) -> Result<(), String>,
) {
    let budget = budget();
    let last_panic = capture_panics();
    // The process id keeps apart runs of several worktrees sharing one temporary directory.
    let seed_file = std::env::temp_dir().join(format!(
        "tractive-fuzz-{target}-{}.seed",
        std::process::id()
    ));
    eprintln!(
        "FUZZ {target}: the running case's seed is kept in {}",
        seed_file.display()
    );
    let running: Arc<Mutex<Option<(u64, Instant)>>> = Arc::new(Mutex::new(None));
    let done = Arc::new(AtomicBool::new(false));
    let watchdog = {
        let running = Arc::clone(&running);
        let done = Arc::clone(&done);
        let target = target.to_string();
        std::thread::spawn(move || {
            let mut told = None;
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(500));
                if let Some((seed, since)) = *running.lock().unwrap() {
                    if since.elapsed() > HANG && told != Some(seed) {
                        eprintln!("FUZZ {target}: seed 0x{seed:016x} still running after {HANG:?}");
                        told = Some(seed);
                    }
                }
            }
        })
    };
    let replay = |seed: u64| {
        format!(
            "TRACTIVE_FUZZ_SEED=0x{seed:016x} TRACTIVE_FUZZ_CASES=1 cargo test --release -p {package} --test {test} -- --ignored --exact {target} --nocapture"
        )
    };
    let started = Instant::now();
    let mut failures = Vec::new();
    let mut slowest = Duration::ZERO;
    let mut outcomes = std::collections::BTreeMap::<&str, u64>::new();
    let mut n = 0u64;
    while n < budget.cases && started.elapsed() < budget.time {
        let seed = budget.seed.wrapping_add(n.wrapping_mul(STEP));
        n += 1;
        std::fs::write(&seed_file, format!("0x{seed:016x}\n")).expect("the seed file is written");
        let mut c = Case {
            rng: Rng::new(seed),
            input: String::new(),
            outcome: "other",
        };
        let t0 = Instant::now();
        *running.lock().unwrap() = Some((seed, t0));
        let outcome = panic::catch_unwind(AssertUnwindSafe(|| case(&mut c)));
        *running.lock().unwrap() = None;
        let took = t0.elapsed();
        *outcomes.entry(c.outcome).or_default() += 1;
        slowest = slowest.max(took);
        let problem = match outcome {
            Ok(Ok(())) if took > HANG => Some(format!("took {took:.1?} (a hang)")),
            Ok(Ok(())) => None,
            Ok(Err(message)) => Some(message),
            Err(_) => Some(last_panic.lock().unwrap().clone()),
        };
        if let Some(problem) = problem {
            let whole =
                std::env::temp_dir().join(format!("tractive-fuzz-{target}-{seed:016x}.txt"));
            std::fs::write(&whole, &c.input).expect("the failing input is written");
            let mut report = String::new();
            let _ = write!(
                report,
                "FUZZ FAILURE {target} seed 0x{seed:016x}: {problem}\n  input ({}): {}\n  replay: {}",
                whole.display(),
                shorten(&c.input),
                replay(seed)
            );
            eprintln!("{report}");
            failures.push(report);
        }
    }
    done.store(true, Ordering::Relaxed);
    watchdog.join().expect("the watchdog ends");
    let _ = std::fs::remove_file(&seed_file);
    eprintln!(
        "FUZZ {target}: {n} cases {outcomes:?} in {:.0?} (first seed 0x{:016x}, slowest case {slowest:.2?}), {} failed",
        started.elapsed(),
        budget.seed,
        failures.len()
    );
    let _ = panic::take_hook();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
