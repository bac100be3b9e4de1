//! `tractive report` in a real browser: headless Chromium opens the page of a short run, the
//! page's own script counts the figures it shows, and a screenshot is taken.
//!
//! Ignored in `cargo test`: it needs Chromium (`CHROMIUM`, or `/usr/bin/chromium`). `.ci/run`
//! installs it and runs this test with `--ignored`.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The longest a browser may take to load the page and exit.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(120);

/// The Chromium to use: `CHROMIUM`, or `/usr/bin/chromium`; a clear failure when it is absent.
fn chromium() -> PathBuf {
    let path =
        std::env::var_os("CHROMIUM").map_or_else(|| "/usr/bin/chromium".into(), PathBuf::from);
    assert!(
        path.is_file(),
        "Chromium not found at {} (set CHROMIUM to its path, or install it: \
         `apt-get install -y --no-install-recommends chromium`, as .ci/run does)",
        path.display()
    );
    path
}

/// Runs headless Chromium on the page `page` with `extra` arguments and a fresh profile in
/// `work`; returns what it printed on standard output.
fn browse(page: &Path, extra: &[String], work: &Path) -> String {
    let profile = tempfile::tempdir_in(work).unwrap();
    let stdout_path = work.join("browser-stdout.txt");
    let mut child = Command::new(chromium())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--virtual-time-budget=5000",
            "--window-size=1200,3000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(format!("file://{}", page.display()))
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout_path).unwrap())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > BROWSER_TIMEOUT {
            child.kill().unwrap();
            panic!("Chromium did not finish within {BROWSER_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    assert!(status.success(), "Chromium failed: {status}");
    std::fs::read_to_string(stdout_path).unwrap()
}

/// The `shown/total` the page's script wrote into the body, from the dumped DOM.
fn figures_visible(dom: &str) -> &str {
    let attribute = "data-figures-visible=\"";
    let start = dom
        .find(attribute)
        .expect("the body carries the figure check")
        + attribute.len();
    &dom[start..start + dom[start..].find('"').unwrap()]
}

#[test]
#[ignore = "needs Chromium: .ci/run installs it and runs this test"]
fn every_figure_of_a_run_report_is_visible_in_headless_chromium() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let o = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args([
            "run",
            "--quiet",
            "--set",
            "simulation.duration_s=5",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .arg("report")
        .arg(&run)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = run.join("report.html").canonicalize().unwrap();
    let figures: BTreeSet<_> = std::fs::read_dir(run.join("plots"))
        .unwrap()
        .map(|e| e.unwrap().path().file_stem().unwrap().to_owned())
        .collect();
    assert!(figures.len() >= 10, "{figures:?}");

    let dom = browse(&page, &["--dump-dom".to_string()], dir.path());
    assert!(
        dom.contains("<h1>EU07 start-up, 224 t train"),
        "the page rendered"
    );
    assert!(dom.contains("<h2>Events"), "the page rendered");
    let total = figures.len();
    assert_eq!(figures_visible(&dom), format!("{total}/{total}"));

    let shot = dir.path().join("report.png");
    browse(
        &page,
        &[format!("--screenshot={}", shot.display())],
        dir.path(),
    );
    let decoder = png::Decoder::new(std::fs::File::open(&shot).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    assert_eq!((frame.width, frame.height), (1200, 3000));
    let bytes_per_pixel = frame.line_size / frame.width as usize;
    let colours: BTreeSet<&[u8]> = pixels[..frame.buffer_size()]
        .chunks(bytes_per_pixel)
        .collect();
    assert!(
        colours.len() > 50,
        "a nearly blank screenshot: {} colours",
        colours.len()
    );
}
