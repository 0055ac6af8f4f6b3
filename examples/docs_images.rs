//! Regenerates the README's pictures under docs/ (`make docs-images`):
//! `cargo run --release --example docs_images -- [--val EVAL_DIR] [--ablate ABLATE_DIR] [--out docs]`.
//!
//! - docs/report-val.png: `report.html` of a finished val-suite eval, from the top through
//!   the step-budget section;
//! - docs/report-ablate.png: the ablation page of an `eval --ablate` folder;
//! - docs/dashboard-furnished.png: the stop decision of scenarios/furnished/objectnav-chair.yaml
//!   (a furnished house, NanoDet's box on the chair);
//! - docs/viewer-furnished.png: that episode's viewer (`viewer.html`).
//!
//! Pages are shot in headless Chromium over the DevTools protocol (the browser tests'
//! client) and re-encoded with the strongest PNG compression, so each stays small.

#[path = "../tests/report/fixtures/cdp.rs"]
#[allow(dead_code)]
mod cdp;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use serde_json::json;

const WIDTH: u32 = 1180;
const DEMO: &str = "scenarios/furnished/objectnav-chair.yaml";
/// The decision that requests the stop (its checks pass in panel 5).
const DEMO_DECISION: u32 = 8;

fn arg(args: &[String], name: &str) -> Option<PathBuf> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
}

/// Best-compression PNG of an RGB(A) image, returning its size in bytes.
fn save_small(img: &image::DynamicImage, path: &Path) -> Result<u64> {
    let file = std::fs::File::create(path).with_context(|| path.display().to_string())?;
    let rgb = img.to_rgb8();
    rgb.write_with_encoder(PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        CompressionType::Best,
        FilterType::Adaptive,
    ))?;
    Ok(std::fs::metadata(path)?.len())
}

/// Screenshot `page` at WIDTH CSS pixels, down to the bottom of the element `until` (the
/// whole page when None).
fn shoot(page: &Path, until: Option<&str>, out: &Path) -> Result<u64> {
    shoot_when(page, "window.__reportReady === true", until, out)
}

/// [`shoot`] once `ready` (a JavaScript condition) holds.
fn shoot_when(page: &Path, ready: &str, until: Option<&str>, out: &Path) -> Result<u64> {
    let profile = std::env::temp_dir().join(format!("harnessvln-docs-{}", std::process::id()));
    let mut b = cdp::Browser::launch(&profile).map_err(anyhow::Error::msg)?;
    let url = format!("file://{}", std::fs::canonicalize(page)?.display());
    b.call("Page.navigate", json!({"url": url}))
        .map_err(anyhow::Error::msg)?;
    b.wait_for(ready).map_err(anyhow::Error::msg)?;
    b.call(
        "Emulation.setDeviceMetricsOverride",
        json!({"width": WIDTH, "height": 1000, "deviceScaleFactor": 1, "mobile": false}),
    )
    .map_err(anyhow::Error::msg)?;
    let bottom = match until {
        Some(id) => format!(
            "(function(){{var e=document.getElementById('{id}'); e=e.closest('section')||e; return Math.ceil(e.getBoundingClientRect().bottom + window.scrollY + 14);}})()"
        ),
        None => "Math.ceil(document.documentElement.scrollHeight)".to_string(),
    };
    // Let layout settle after the resize (long <pre> blocks paint late in headless mode).
    std::thread::sleep(std::time::Duration::from_millis(500));
    let height = b
        .eval(&bottom)
        .map_err(anyhow::Error::msg)?
        .as_f64()
        .context("page height")?;
    let shot = b
        .call(
            "Page.captureScreenshot",
            json!({"format": "png", "captureBeyondViewport": true,
                   "clip": {"x": 0, "y": 0, "width": WIDTH, "height": height, "scale": 1}}),
        )
        .map_err(anyhow::Error::msg)?;
    use base64::Engine;
    let png = base64::engine::general_purpose::STANDARD
        .decode(shot["data"].as_str().context("no screenshot data")?)?;
    save_small(&image::load_from_memory(&png)?, out)
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = arg(&args, "--out").unwrap_or_else(|| PathBuf::from("docs"));
    std::fs::create_dir_all(&out)?;
    // The report shots need finished eval folders; without them only the episode pictures.
    if let Some(val) = arg(&args, "--val") {
        let page = harnessvln::report::write_report(&val)?;
        let n = shoot(&page, Some("budget-table"), &out.join("report-val.png"))?;
        println!("{} ({} KB)", out.join("report-val.png").display(), n / 1024);
    }
    if let Some(ablate) = arg(&args, "--ablate") {
        let page = harnessvln::report::write_report(&ablate)?;
        let n = shoot(&page, None, &out.join("report-ablate.png"))?;
        println!(
            "{} ({} KB)",
            out.join("report-ablate.png").display(),
            n / 1024
        );
    }

    let run = std::env::temp_dir().join(format!("harnessvln-docs-demo-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&run);
    harnessvln::episode::run_episode(
        Path::new(DEMO),
        &harnessvln::episode::EpisodeOptions {
            out_dir: Some(run.join("demo")),
            dashboard: true,
            quiet: true,
            ..Default::default()
        },
    )?;
    let frame = harnessvln::report::dashboard_path(&run.join("demo"), DEMO_DECISION);
    let n = save_small(&image::open(&frame)?, &out.join("dashboard-furnished.png"))?;
    println!(
        "{} ({} KB)",
        out.join("dashboard-furnished.png").display(),
        n / 1024
    );
    let viewer = harnessvln::report::write_episode_viewer(&run.join("demo"))?;
    let n = shoot_when(
        &viewer,
        "window.__viewerReady === true",
        Some("frame"),
        &out.join("viewer-furnished.png"),
    )?;
    println!(
        "{} ({} KB)",
        out.join("viewer-furnished.png").display(),
        n / 1024
    );
    let _ = std::fs::remove_dir_all(&run);
    Ok(())
}
