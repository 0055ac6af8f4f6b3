//! Dashboard frames to an animated GIF (`run --dashboard --gif`).

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, imageops};

use super::ReportError;

/// GIFs of full-size dashboards run to tens of megabytes; this width keeps the text
/// legible at a fraction of that.
pub const GIF_MAX_WIDTH: u32 = 960;
const FRAME_DELAY_MS: u32 = 400;

/// Write the frames (PNG/JPEG files, in order) as a looping GIF at `out`. Every frame
/// is scaled to the size of the first one, at most `GIF_MAX_WIDTH` wide.
pub fn write_gif(frames: &[PathBuf], out: &Path) -> Result<(), ReportError> {
    if frames.is_empty() {
        return Err(ReportError::Invalid {
            what: "GIF",
            detail: "no frames to encode".into(),
            path: out.to_path_buf(),
        });
    }
    let file = File::create(out).map_err(|cause| ReportError::Write {
        what: "GIF",
        path: out.to_path_buf(),
        cause,
    })?;
    let mut enc = GifEncoder::new_with_speed(BufWriter::new(file), 10);
    let gif_err = |cause| ReportError::Image {
        what: "GIF",
        path: out.to_path_buf(),
        cause,
    };
    enc.set_repeat(Repeat::Infinite).map_err(gif_err)?;
    let mut size: Option<(u32, u32)> = None;
    for path in frames {
        let img = image::open(path)
            .map_err(|cause| ReportError::Image {
                what: "dashboard frame",
                path: path.clone(),
                cause,
            })?
            .to_rgba8();
        let (w, h) = *size.get_or_insert_with(|| {
            let w = img.width().clamp(1, GIF_MAX_WIDTH);
            let h =
                ((u64::from(img.height()) * u64::from(w)) / u64::from(img.width().max(1))).max(1);
            (w, h.min(u64::from(u16::MAX)) as u32)
        });
        let img = if img.dimensions() == (w, h) {
            img
        } else {
            imageops::resize(&img, w, h, imageops::FilterType::Triangle)
        };
        let frame = Frame::from_parts(img, 0, 0, Delay::from_numer_denom_ms(FRAME_DELAY_MS, 1));
        enc.encode_frame(frame).map_err(gif_err)?;
    }
    Ok(())
}
