//! The interactive viewer, run for real in a virtual X server.
//!
//! For each backend (GPU straight into the surface, CPU through the blit),
//! the test starts the viewer on Xvfb with `--screenshot-after 5`, waits
//! for `presented 5 frames`, takes a screenshot of the screen with `xwd`,
//! then closes the viewer's standard input (`--quit-on-stdin-eof`) and
//! expects exit status 0. The screenshots must show the showcase — many
//! colours, the red sphere, yellow torus, green cone and the floor's light
//! and dark checks — and the two backends must agree. The `car` scene is
//! started the same way with the chase camera on (`--camera chase`): the
//! screenshot must show the car's red body from behind over the floor
//! under the sky.
//!
//! Needs `Xvfb` (package `xvfb`), `xwd` (package `x11-apps`) and a Vulkan
//! driver (`mesa-vulkan-drivers`); `scripts/test.sh` installs them. With
//! `TYPED3D_SKIP_GPU_TESTS=1` the test is skipped (loudly) instead.
//!
//! Every child process (Xvfb, viewer) is killed when the test ends, pass
//! or fail.

use std::io::{BufRead, BufReader, Read};
use std::process::{Child, ChildStdin, Command, ExitStatus, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Generous: debug-build CPU frames on a busy machine are slow.
const PRESENT_TIMEOUT: Duration = Duration::from_secs(240);
const EXIT_TIMEOUT: Duration = Duration::from_secs(30);
const FRAMES: u32 = 5;
const SIZE: (u32, u32) = (640, 480);

fn skip_gpu_tests() -> bool {
    std::env::var("TYPED3D_SKIP_GPU_TESTS").is_ok_and(|v| v == "1")
}

/// A child process killed (and reaped) when dropped.
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        // SIGTERM first, so that Xvfb removes its lock file and socket;
        // SIGKILL if it does not exit promptly.
        let terminated = Command::new("kill")
            .arg(self.0.id().to_string())
            .status()
            .is_ok_and(|s| s.success());
        if !terminated || self.wait_timeout(Duration::from_secs(2)).is_none() {
            let _ = self.0.kill();
        }
        let _ = self.0.wait();
    }
}

impl Killed {
    /// Waits for the process to exit on its own, for at most `timeout`.
    fn wait_timeout(&mut self, timeout: Duration) -> Option<ExitStatus> {
        let deadline = Instant::now() + timeout;
        loop {
            match self.0.try_wait() {
                Ok(Some(status)) => return Some(status),
                Ok(None) if Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(20))
                }
                _ => return None,
            }
        }
    }
}

/// Lines of a child's output, read on a thread, so waits can time out.
fn lines(out: impl Read + Send + 'static) -> mpsc::Receiver<String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    rx
}

/// Whether `program` can be run; panics (or skips) with the package name
/// if not.
fn require(program: &str, probe: &str, package: &str) -> bool {
    match Command::new(program)
        .arg(probe)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
    {
        Ok(_) => true,
        Err(e) if skip_gpu_tests() => {
            eprintln!(
                "SKIPPED viewer test: cannot run {program} ({e}) and TYPED3D_SKIP_GPU_TESTS=1 \
                 (install it with `apt-get install {package}`)"
            );
            false
        }
        Err(e) => panic!(
            "cannot run {program} ({e}): the viewer test needs it. Install it with \
             `apt-get install {package}` (scripts/test.sh does), or set \
             TYPED3D_SKIP_GPU_TESTS=1 to skip the GPU and window tests"
        ),
    }
}

/// Starts Xvfb on a free display (it picks one and reports it through
/// `-displayfd`) and returns it with its number once it accepts clients.
fn start_xvfb() -> (Killed, u32) {
    let mut child = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "800x600x24",
            "-nolisten",
            "tcp",
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb was found above but does not start");
    let stdout = child.stdout.take().expect("piped stdout");
    let xvfb = Killed(child);
    let display = lines(stdout)
        .recv_timeout(Duration::from_secs(30))
        .expect("Xvfb did not report a display number within 30 s");
    let display = display
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("Xvfb reported display {display:?}"));
    (xvfb, display)
}

/// A screenshot: 8-bit RGB pixels, row-major.
struct Screenshot {
    width: usize,
    height: usize,
    rgb: Vec<[u8; 3]>,
}

fn be_u32(bytes: &[u8], field: usize) -> u32 {
    let at = field * 4;
    u32::from_be_bytes(bytes[at..at + 4].try_into().expect("4 bytes"))
}

/// Parses an XWD file (X11 window dump, version 7): a header of big-endian
/// u32 fields, a colour map of 12-byte entries, then ZPixmap pixels of 24
/// or 32 bits in the header's byte order, decoded with its colour masks.
fn parse_xwd(bytes: &[u8]) -> Result<Screenshot, String> {
    if bytes.len() < 100 {
        return Err(format!(
            "{} bytes is too short for an XWD header",
            bytes.len()
        ));
    }
    let field = |i| be_u32(bytes, i);
    let (header_size, version, format) = (field(0) as usize, field(1), field(2));
    let (width, height) = (field(4) as usize, field(5) as usize);
    let (byte_order, bits_per_pixel, bytes_per_line) = (field(7), field(11), field(12) as usize);
    let masks = [field(14), field(15), field(16)];
    let colours = field(19) as usize;
    if version != 7 || format != 2 {
        return Err(format!(
            "expected an XWD v7 ZPixmap, got version {version}, format {format}"
        ));
    }
    if bits_per_pixel != 24 && bits_per_pixel != 32 {
        return Err(format!(
            "expected 24 or 32 bits per pixel, got {bits_per_pixel}"
        ));
    }
    let bpp = bits_per_pixel as usize / 8;
    let start = header_size + 12 * colours;
    let end = start + bytes_per_line * height;
    if bytes.len() < end || bytes_per_line < width * bpp {
        return Err(format!("XWD truncated: {} bytes, need {end}", bytes.len()));
    }
    let channel = |pixel: u32, mask: u32| -> u8 {
        if mask == 0 {
            return 0;
        }
        let value = (pixel & mask) >> mask.trailing_zeros();
        let max = mask >> mask.trailing_zeros();
        (value * 255 / max) as u8
    };
    let mut rgb = Vec::with_capacity(width * height);
    for row in bytes[start..end].chunks_exact(bytes_per_line) {
        for p in row[..width * bpp].chunks_exact(bpp) {
            let mut b = [0u8; 4];
            b[..bpp].copy_from_slice(p);
            // byte_order 0 is LSBFirst.
            let pixel = if byte_order == 0 {
                u32::from_le_bytes(b)
            } else {
                u32::from_be_bytes(b) >> (8 * (4 - bpp))
            };
            rgb.push(masks.map(|m| channel(pixel, m)));
        }
    }
    Ok(Screenshot { width, height, rgb })
}

fn xwd(display: u32) -> Screenshot {
    let out = Command::new("xwd")
        .args(["-root", "-silent", "-display", &format!(":{display}")])
        .output()
        .expect("xwd was found above but does not run");
    assert!(
        out.status.success(),
        "xwd failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    parse_xwd(&out.stdout).unwrap_or_else(|e| panic!("cannot read xwd's output: {e}"))
}

/// What is wrong with a screenshot, if anything.
type Problem = fn(&str, &Screenshot) -> Result<(), String>;

/// Runs the viewer with `backend` until it has presented its frames, takes
/// a screenshot, lets it exit, and checks it exited 0.
fn screenshot_viewer(display: u32, backend: &str) -> Screenshot {
    screenshot_viewer_with(display, backend, &[], showcase_problem)
}

/// [`screenshot_viewer`] with more arguments, retaking the screenshot until
/// `problem` finds none (or a deadline passes).
fn screenshot_viewer_with(
    display: u32,
    backend: &str,
    extra: &[&str],
    problem: Problem,
) -> Screenshot {
    let size = format!("{}x{}", SIZE.0, SIZE.1);
    let frames = FRAMES.to_string();
    let mut child = Command::new(env!("CARGO_BIN_EXE_viewer"))
        .args([
            "--backend",
            backend,
            "--size",
            &size,
            "--screenshot-after",
            &frames,
        ])
        .args(extra)
        .args(["--linger-ms", "120000", "--quit-on-stdin-eof"])
        .env("DISPLAY", format!(":{display}"))
        .env("NODEVICE_SELECT", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("cannot start the viewer binary");
    let stdin: ChildStdin = child.stdin.take().expect("piped stdin");
    let stdout = lines(child.stdout.take().expect("piped stdout"));
    let mut viewer = Killed(child);

    let expected = format!("presented {FRAMES} frames");
    let deadline = Instant::now() + PRESENT_TIMEOUT;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match stdout.recv_timeout(left) {
            Ok(line) if line == expected => break,
            Ok(_) => {}
            Err(mpsc::RecvTimeoutError::Timeout) => {
                panic!(
                    "{backend}: the viewer did not print {expected:?} within {PRESENT_TIMEOUT:?}"
                )
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                let status = viewer.wait_timeout(EXIT_TIMEOUT);
                panic!(
                    "{backend}: the viewer exited ({status:?}) before printing {expected:?}; see its stderr above"
                )
            }
        }
    }
    // Presentation to the X server is asynchronous: retake the screenshot
    // until it shows the showcase, or a deadline passes (the caller then
    // reports what is wrong with the last one).
    let mut shot = xwd(display);
    let until = Instant::now() + Duration::from_secs(10);
    while problem(backend, &shot).is_err() && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(100));
        shot = xwd(display);
    }
    drop(stdin);
    let status = viewer.wait_timeout(EXIT_TIMEOUT);
    assert!(
        status.is_some_and(|s| s.success()),
        "{backend}: the viewer should exit 0 once its stdin closes, got {status:?}"
    );
    shot
}

/// Writes `shot` to `target/tmp/viewer/<backend>.png`, to look at.
fn save_screenshot(shot: &Screenshot, backend: &str) {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer");
    std::fs::create_dir_all(&dir).expect("create the screenshot directory");
    let bytes: Vec<u8> = shot
        .rgb
        .iter()
        .flat_map(|&[r, g, b]| [r, g, b, 255])
        .collect();
    let image = shaders::Image::from_rgba8(shot.width as u32, shot.height as u32, &bytes)
        .expect("the screenshot has a valid size");
    let path = dir.join(format!("{backend}.png"));
    image.save_png(&path).expect("write the screenshot");
    println!("{backend} screenshot: {}", path.display());
}

/// Checks that `shot` shows the showcase, not a blank or single-colour
/// screen.
fn check_showcase(backend: &str, shot: &Screenshot) {
    if let Err(problem) = showcase_problem(backend, shot) {
        panic!("{problem}");
    }
}

/// What is wrong with `shot` as a picture of the showcase, if anything.
fn showcase_problem(backend: &str, shot: &Screenshot) -> Result<(), String> {
    let pixels = shot.rgb.len();
    if (shot.width, shot.height) != (800, 600) {
        return Err(format!(
            "the Xvfb screen is {}×{}, expected 800×600",
            shot.width, shot.height
        ));
    }
    let mut counts = std::collections::HashMap::new();
    for p in &shot.rgb {
        *counts.entry(*p).or_insert(0usize) += 1;
    }
    let most = counts.values().copied().max().unwrap_or(0);
    if counts.len() < 1000 {
        return Err(format!(
            "{backend}: only {} distinct colours: the window looks blank",
            counts.len()
        ));
    }
    if most * 2 >= pixels {
        return Err(format!(
            "{backend}: one colour covers {most} of {pixels} pixels"
        ));
    }
    let count = |f: &dyn Fn(i32, i32, i32) -> bool| {
        shot.rgb
            .iter()
            .filter(|p| f(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
            .count()
    };
    let features: [(&str, usize); 5] = [
        (
            "red sphere",
            count(&|r, g, b| r > 150 && g < 100 && b < 100),
        ),
        (
            "yellow torus",
            count(&|r, g, b| r > 180 && g > 140 && b < 110),
        ),
        ("green cone", count(&|r, g, b| g > r + 40 && g > b + 20)),
        (
            "light floor checks",
            count(&|r, g, b| r > 170 && g > 170 && b > 160 && (r - b).abs() < 40),
        ),
        (
            "dark floor checks",
            count(&|r, g, b| (40..110).contains(&r) && (r - b).abs() < 20 && (r - g).abs() < 12),
        ),
    ];
    for (what, n) in features {
        if n < 300 {
            return Err(format!(
                "{backend}: the {what} is missing from the screenshot ({n} pixels)"
            ));
        }
    }
    Ok(())
}

/// What is wrong with `shot` as the chase camera's view of the car, if
/// anything: the red body, the floor's checks and the sky must all show.
fn chase_problem(backend: &str, shot: &Screenshot) -> Result<(), String> {
    let count = |f: &dyn Fn(i32, i32, i32) -> bool| {
        shot.rgb
            .iter()
            .filter(|p| f(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
            .count()
    };
    let features: [(&str, usize); 4] = [
        (
            "red car body",
            count(&|r, g, b| r > 150 && g < 110 && b < 110),
        ),
        (
            "light floor checks",
            count(&|r, g, b| r > 170 && g > 170 && b > 160 && (r - b).abs() < 40),
        ),
        (
            "dark floor checks",
            count(&|r, g, b| (40..130).contains(&r) && (r - b).abs() < 24 && (r - g).abs() < 12),
        ),
        ("sky", count(&|r, g, b| b > 180 && b > r + 30 && g > r)),
    ];
    for (what, n) in features {
        if n < 1000 {
            return Err(format!(
                "{backend}: the {what} is missing from the chase view ({n} pixels)"
            ));
        }
    }
    Ok(())
}

#[test]
fn viewer_drives_the_car_with_the_chase_camera() {
    if !require("Xvfb", "-help", "xvfb") || !require("xwd", "-help", "x11-apps") {
        return;
    }
    if skip_gpu_tests() {
        eprintln!("SKIPPED viewer test: TYPED3D_SKIP_GPU_TESTS=1 (it needs a Vulkan adapter)");
        return;
    }
    let (_xvfb, display) = start_xvfb();
    let shot = screenshot_viewer_with(display, "gpu", &["car", "--camera", "chase"], chase_problem);
    save_screenshot(&shot, "car-chase");
    if let Err(problem) = chase_problem("gpu", &shot) {
        panic!("{problem}");
    }
}

#[test]
fn viewer_presents_the_showcase_on_both_backends() {
    if !require("Xvfb", "-help", "xvfb") || !require("xwd", "-help", "x11-apps") {
        return;
    }
    if skip_gpu_tests() {
        eprintln!("SKIPPED viewer test: TYPED3D_SKIP_GPU_TESTS=1 (it needs a Vulkan adapter)");
        return;
    }
    let (_xvfb, display) = start_xvfb();
    let gpu = screenshot_viewer(display, "gpu");
    save_screenshot(&gpu, "gpu");
    check_showcase("gpu", &gpu);
    let cpu = screenshot_viewer(display, "cpu");
    save_screenshot(&cpu, "cpu");
    check_showcase("cpu", &cpu);

    // The same view on both backends: the CPU blit path keeps orientation
    // and colour (the backends agree within 2/255 offscreen).
    let differing = gpu
        .rgb
        .iter()
        .zip(&cpu.rgb)
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 8))
        .count();
    assert!(
        differing * 100 < gpu.rgb.len(),
        "GPU and CPU screenshots differ in {differing} of {} pixels",
        gpu.rgb.len()
    );
}

#[test]
fn viewer_reports_bad_arguments_without_a_window() {
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_viewer"))
            .args(args)
            .env_remove("DISPLAY")
            .output()
            .expect("runs")
    };
    let out = run(&["--backend", "tpu"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("invalid value 'tpu' for '--backend <BACKEND>'")
            && stderr.contains("[possible values: gpu, cpu]"),
        "{stderr}"
    );
    // --help documents the options and exits 0.
    let out = run(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout);
    for option in [
        "--backend",
        "--size",
        "--camera",
        "--screenshot-after",
        "--linger-ms",
    ] {
        assert!(help.contains(option), "{help}");
    }
    let out = run(&["--camera", "chase"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs the `car` scene"));
    let out = run(&["no_such_scene"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown scene \"no_such_scene\""));
    // No X server: a clear error, not a panic.
    let out = run(&["--screenshot-after", "1"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot open a window") && !stderr.contains("panicked"),
        "{stderr}"
    );
}

#[test]
fn xwd_parser_reads_a_32_bit_zpixmap() {
    // 2×1 pixels, LSBFirst, masks 0xff0000/0xff00/0xff, no colour map,
    // rows padded to 12 bytes.
    let mut header = [0u32; 25];
    header[0] = 100;
    header[1] = 7;
    header[2] = 2;
    header[3] = 24;
    (header[4], header[5]) = (2, 1);
    header[11] = 32;
    header[12] = 12;
    (header[14], header[15], header[16]) = (0xff0000, 0xff00, 0xff);
    let mut bytes: Vec<u8> = header.iter().flat_map(|v| v.to_be_bytes()).collect();
    bytes.extend_from_slice(&[0x30, 0x20, 0x10, 0, 0xff, 0x80, 0x00, 0, 9, 9, 9, 9]);
    let shot = parse_xwd(&bytes).expect("valid");
    assert_eq!((shot.width, shot.height), (2, 1));
    assert_eq!(shot.rgb, vec![[0x10, 0x20, 0x30], [0x00, 0x80, 0xff]]);
    assert!(parse_xwd(&bytes[..50]).is_err());
}
