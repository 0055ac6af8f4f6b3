//! Errors of the geometry subsystem: bad sensor data, bad grids, bad config.

/// What went wrong in a geometric computation, with the sizes involved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    #[error("invalid camera configuration: {0}")]
    InvalidCamera(String),
    #[error("frame is {width}x{height} but holds {depth_len} depth values (expected width*height)")]
    FrameShape {
        width: u32,
        height: u32,
        depth_len: usize,
    },
    #[error("frame is {frame_w}x{frame_h} but the camera model is {camera_w}x{camera_h}")]
    FrameCameraMismatch {
        frame_w: u32,
        frame_h: u32,
        camera_w: u32,
        camera_h: u32,
    },
    #[error("grid of {width}x{height} cells needs {expected} values, got {got}")]
    GridShape {
        width: usize,
        height: usize,
        expected: usize,
        got: usize,
    },
    #[error("invalid map configuration: {0}")]
    InvalidMap(String),
    #[error("map would grow to {cells} cells, above the limit of {limit}")]
    MapTooLarge { cells: usize, limit: usize },
    #[error("non-finite coordinate ({x}, {y})")]
    NonFinite { x: f64, y: f64 },
    #[error("fast marching needs at least one source cell")]
    NoSources,
    #[error("source cell {index} is outside the {width}x{height} grid")]
    SourceOutOfGrid {
        index: usize,
        width: usize,
        height: usize,
    },
    #[error("cell ({col}, {row}) is not reachable from the sources")]
    Unreachable { col: usize, row: usize },
}
