//! The one JPEG encoder of the engine (run-folder frames, model images, dashboards): RGB
//! buffers to JPEG bytes or data URLs, downscaled (aspect kept) when asked.

use base64::Engine;
use image::RgbImage;
use image::imageops::FilterType;

/// JPEG quality: small files with detail enough for grounding boxes.
pub const JPEG_QUALITY: u8 = 80;

#[derive(Debug, thiserror::Error)]
pub enum ImageError {
    #[error("rgb buffer has {got} bytes, expected {want} for {w}x{h}x3")]
    BadBuffer {
        got: usize,
        want: usize,
        w: u32,
        h: u32,
    },
    #[error("image has zero size ({w}x{h})")]
    Empty { w: u32, h: u32 },
    #[error("image of {w}x{h} is too large for JPEG (at most 65535 per side)")]
    TooLarge { w: u32, h: u32 },
    #[error("jpeg encoding failed: {0}")]
    Encode(#[from] jpeg_encoder::EncodingError),
}

/// Output size with the longer side at most `max_side_px` (never upscaled, never 0).
pub fn fit_within(w: u32, h: u32, max_side_px: u32) -> (u32, u32) {
    let longest = w.max(h);
    if max_side_px == 0 || longest <= max_side_px {
        return (w, h);
    }
    let scale = max_side_px as f64 / longest as f64;
    let nw = ((w as f64 * scale).round() as u32).max(1);
    let nh = ((h as f64 * scale).round() as u32).max(1);
    (nw, nh)
}

/// JPEG bytes of an HxWx3 RGB buffer, downscaled to fit `max_side_px` (0 = keep size).
/// The one JPEG encoder of the engine: run-folder frames and model images both use it.
pub fn jpeg_bytes(rgb: &[u8], w: u32, h: u32, max_side_px: u32) -> Result<Vec<u8>, ImageError> {
    if w == 0 || h == 0 {
        return Err(ImageError::Empty { w, h });
    }
    let want = w as usize * h as usize * 3;
    if rgb.len() != want {
        return Err(ImageError::BadBuffer {
            got: rgb.len(),
            want,
            w,
            h,
        });
    }
    let img = RgbImage::from_raw(w, h, rgb.to_vec()).ok_or(ImageError::BadBuffer {
        got: rgb.len(),
        want,
        w,
        h,
    })?;
    let (nw, nh) = fit_within(w, h, max_side_px);
    let img = if (nw, nh) == (w, h) {
        img
    } else {
        image::imageops::resize(&img, nw, nh, FilterType::Triangle)
    };
    let (Ok(ew), Ok(eh)) = (u16::try_from(nw), u16::try_from(nh)) else {
        return Err(ImageError::TooLarge { w: nw, h: nh });
    };
    // jpeg-encoder (SIMD) is about 3x faster than image's encoder; every observation is saved.
    let mut out = Vec::new();
    jpeg_encoder::Encoder::new(&mut out, JPEG_QUALITY).encode(
        img.as_raw(),
        ew,
        eh,
        jpeg_encoder::ColorType::Rgb,
    )?;
    Ok(out)
}

/// `data:image/jpeg;base64,...` of an RGB frame.
pub fn jpeg_data_url(rgb: &[u8], w: u32, h: u32, max_side_px: u32) -> Result<String, ImageError> {
    let bytes = jpeg_bytes(rgb, w, h, max_side_px)?;
    Ok(data_url_from_jpeg(&bytes))
}

pub fn data_url_from_jpeg(jpeg: &[u8]) -> String {
    format!(
        "data:image/jpeg;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(jpeg)
    )
}

/// Width and height of the image in a `data:image/...;base64,` URL, read from its header
/// (no pixels decoded); None when it is not one.
pub fn data_url_size(url: &str) -> Option<[u32; 2]> {
    let (_, b64) = url.strip_prefix("data:image/")?.split_once(";base64,")?;
    let bytes = base64::engine::general_purpose::STANDARD.decode(b64).ok()?;
    let (w, h) = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .ok()?
        .into_dimensions()
        .ok()?;
    Some([w, h])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_size_of_a_data_url_is_read_from_its_header() {
        let rgb = vec![90u8; 64 * 48 * 3];
        let url = jpeg_data_url(&rgb, 64, 48, 32).expect("encode");
        assert_eq!(data_url_size(&url), Some([32, 24]));
        assert_eq!(data_url_size("data:image/jpeg;base64,AAAA"), None);
        assert_eq!(data_url_size("https://example.com/a.jpg"), None);
    }

    #[test]
    fn downscale_keeps_aspect() {
        assert_eq!(fit_within(640, 480, 320), (320, 240));
        assert_eq!(fit_within(480, 640, 320), (240, 320));
        assert_eq!(fit_within(100, 50, 320), (100, 50));
        assert_eq!(fit_within(1000, 1, 10), (10, 1));
    }

    #[test]
    fn encodes_a_decodable_jpeg_of_the_fitted_size() {
        let (w, h) = (64u32, 48u32);
        let rgb: Vec<u8> = (0..w * h * 3).map(|i| (i % 251) as u8).collect();
        let url = jpeg_data_url(&rgb, w, h, 32).expect("encode");
        let b64 = url.strip_prefix("data:image/jpeg;base64,").expect("prefix");
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(b64)
            .expect("base64");
        let img =
            image::load_from_memory_with_format(&bytes, image::ImageFormat::Jpeg).expect("decode");
        assert_eq!((img.width(), img.height()), (32, 24));
    }

    #[test]
    fn bad_buffers_are_errors() {
        assert!(matches!(
            jpeg_data_url(&[0; 10], 4, 4, 0),
            Err(ImageError::BadBuffer { .. })
        ));
        assert!(matches!(
            jpeg_data_url(&[], 0, 4, 0),
            Err(ImageError::Empty { .. })
        ));
    }
}
