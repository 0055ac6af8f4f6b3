//! The request budget, checked before anything is sent: at most `max_images` images and
//! `max_request_bytes` of JSON. History is chosen so it fits (paper: forward-view history
//! every two environment steps, subsampled to fit the 50-image budget including current
//! observations); a request that is still over is trimmed, oldest history first, and one
//! that cannot fit even without history is refused.

use super::request::{ChatRequest, ContentPart, ImageSlot};
use crate::state::ContextConfig;
use serde::Serialize;
use std::collections::BTreeMap;

/// JSON wrapping of one image part in the wire body (`{"type":"image_url",...}` etc.).
const IMAGE_PART_OVERHEAD_BYTES: usize = 64;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct RequestBudget {
    pub max_images: usize,
    pub max_request_bytes: usize,
}

impl From<&ContextConfig> for RequestBudget {
    fn from(c: &ContextConfig) -> Self {
        Self {
            max_images: c.max_images,
            max_request_bytes: c.max_request_bytes,
        }
    }
}

/// What trimming did, for the event log.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct TrimReport {
    pub images_before: usize,
    pub images_after: usize,
    pub bytes_before: usize,
    pub bytes_after: usize,
    /// Steps of the history images dropped, oldest first.
    pub dropped_history_steps: Vec<u32>,
}

impl TrimReport {
    pub fn trimmed(&self) -> bool {
        !self.dropped_history_steps.is_empty()
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BudgetError {
    #[error("{count} current observation images exceed the budget of {max} images per request")]
    TooManyCurrentImages { count: usize, max: usize },
    #[error(
        "request is {bytes} bytes with {images} images after dropping all history; the cap is {max} bytes"
    )]
    TooLarge {
        bytes: usize,
        max: usize,
        images: usize,
    },
}

/// Size of the JSON body as it will be sent.
pub fn request_bytes(req: &ChatRequest, model: &str) -> usize {
    serde_json::to_vec(&req.to_wire(model))
        .map(|b| b.len())
        .unwrap_or(usize::MAX)
}

/// How many history images fit beside `current_images` current views.
pub fn history_cap(budget: &RequestBudget, current_images: usize) -> usize {
    budget.max_images.saturating_sub(current_images)
}

/// Forward-view history for the step `current_step`: frames strictly before it, thinned to
/// one per `interval` steps, then uniformly subsampled to at most `cap` (first and most
/// recent kept). Returns `(step, frame)` oldest first.
pub fn select_history<T: Clone>(
    frames_by_step: &BTreeMap<u32, T>,
    current_step: u32,
    interval: u32,
    cap: usize,
) -> Vec<(u32, T)> {
    let interval = interval.max(1);
    let mut thinned: Vec<(u32, T)> = Vec::new();
    for (&step, frame) in frames_by_step.range(..current_step) {
        match thinned.last() {
            Some((last, _)) if step < last.saturating_add(interval) => {}
            _ => thinned.push((step, frame.clone())),
        }
    }
    uniform_subsample(thinned, cap)
}

fn uniform_subsample<T>(items: Vec<T>, cap: usize) -> Vec<T> {
    let n = items.len();
    if n <= cap {
        return items;
    }
    if cap == 0 {
        return Vec::new();
    }
    if cap == 1 {
        return items.into_iter().last().into_iter().collect();
    }
    // i*(n-1)/(cap-1) is strictly increasing because n > cap, and hits 0 and n-1.
    let keep: Vec<usize> = (0..cap).map(|i| i * (n - 1) / (cap - 1)).collect();
    let mut out = Vec::with_capacity(cap);
    let mut k = 0;
    for (i, item) in items.into_iter().enumerate() {
        if k < keep.len() && keep[k] == i {
            out.push(item);
            k += 1;
        }
    }
    out
}

/// Makes `req` fit `budget`, dropping history images oldest first; errors if the current
/// observations and text alone do not fit.
pub fn enforce(
    budget: &RequestBudget,
    req: &mut ChatRequest,
    model: &str,
) -> Result<TrimReport, BudgetError> {
    let images_before = req.image_count();
    let bytes_before = request_bytes(req, model);
    let current = req
        .images()
        .filter(|(_, s)| *s == ImageSlot::Current)
        .count();
    if current > budget.max_images {
        return Err(BudgetError::TooManyCurrentImages {
            count: current,
            max: budget.max_images,
        });
    }
    let mut dropped = Vec::new();
    while req.image_count() > budget.max_images {
        match drop_oldest_history(req) {
            Some((step, _)) => dropped.push(step),
            None => break,
        }
    }
    let mut bytes = request_bytes(req, model);
    while bytes > budget.max_request_bytes {
        // Drop by estimate, then measure once per round rather than per image.
        let mut estimate = bytes;
        let mut any = false;
        while estimate > budget.max_request_bytes {
            match drop_oldest_history(req) {
                Some((step, size)) => {
                    dropped.push(step);
                    estimate = estimate.saturating_sub(size);
                    any = true;
                }
                None => break,
            }
        }
        bytes = request_bytes(req, model);
        if !any {
            return Err(BudgetError::TooLarge {
                bytes,
                max: budget.max_request_bytes,
                images: req.image_count(),
            });
        }
    }
    Ok(TrimReport {
        images_before,
        images_after: req.image_count(),
        bytes_before,
        bytes_after: bytes,
        dropped_history_steps: dropped,
    })
}

/// Removes the history image with the smallest step; returns its step and wire size.
pub(crate) fn drop_oldest_history(req: &mut ChatRequest) -> Option<(u32, usize)> {
    let mut best: Option<(u32, usize, usize)> = None;
    for (mi, m) in req.messages.iter().enumerate() {
        for (pi, p) in m.content.iter().enumerate() {
            if let ContentPart::Image {
                slot: ImageSlot::History(step),
                ..
            } = p
                && best.is_none_or(|(s, _, _)| *step < s)
            {
                best = Some((*step, mi, pi));
            }
        }
    }
    let (step, mi, pi) = best?;
    let part = req.messages[mi].content.remove(pi);
    let size = match part {
        ContentPart::Image {
            data_url, caption, ..
        } => {
            data_url.len()
                + caption
                    .map(|c| c.len() + IMAGE_PART_OVERHEAD_BYTES)
                    .unwrap_or(0)
                + IMAGE_PART_OVERHEAD_BYTES
        }
        ContentPart::Text { text } => text.len(),
    };
    Some((step, size))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::request::{ChatRequest, ContentPart};
    use crate::planner::roles::{Role, RoleTable};

    fn frames(n: u32) -> BTreeMap<u32, u32> {
        (0..n).map(|s| (s, s)).collect()
    }

    #[test]
    fn history_every_two_steps_before_now() {
        let got: Vec<u32> = select_history(&frames(10), 9, 2, 100)
            .into_iter()
            .map(|(s, _)| s)
            .collect();
        assert_eq!(got, vec![0, 2, 4, 6, 8]);
        let sparse: BTreeMap<u32, u32> = [(0, 0), (1, 1), (5, 5), (6, 6), (7, 7)]
            .into_iter()
            .collect();
        let got: Vec<u32> = select_history(&sparse, 8, 2, 100)
            .into_iter()
            .map(|(s, _)| s)
            .collect();
        assert_eq!(got, vec![0, 5, 7]);
    }

    #[test]
    fn history_subsampled_to_cap_keeps_ends() {
        let got: Vec<u32> = select_history(&frames(500), 499, 2, 46)
            .into_iter()
            .map(|(s, _)| s)
            .collect();
        assert_eq!(got.len(), 46);
        assert_eq!((got[0], got[45]), (0, 498));
        assert!(got.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(select_history(&frames(10), 9, 2, 1).len(), 1);
        assert!(select_history(&frames(10), 9, 2, 0).is_empty());
    }

    fn req_with(current: usize, history: u32, url_len: usize) -> ChatRequest {
        let url = format!("data:image/jpeg;base64,{}", "A".repeat(url_len));
        let mut parts = vec![ContentPart::Text {
            text: "task".into(),
        }];
        for s in 0..history {
            parts.push(ContentPart::Image {
                data_url: url.clone(),
                caption: Some(format!("[history step {s}]")),
                slot: ImageSlot::History(s * 2),
            });
        }
        for _ in 0..current {
            parts.push(ContentPart::Image {
                data_url: url.clone(),
                caption: None,
                slot: ImageSlot::Current,
            });
        }
        ChatRequest::new(Role::Plan, RoleTable::default().plan, "sys", parts)
    }

    #[test]
    fn trims_oldest_history_to_image_cap() {
        let budget = RequestBudget {
            max_images: 50,
            max_request_bytes: usize::MAX,
        };
        let mut r = req_with(4, 60, 10);
        let rep = enforce(&budget, &mut r, "m").expect("fits");
        assert_eq!(rep.images_after, 50);
        assert_eq!(
            rep.dropped_history_steps,
            (0..14).map(|s| s * 2).collect::<Vec<_>>()
        );
        assert!(
            !r.text_parts().contains(&"[history step 0]"),
            "caption dropped with image"
        );
    }

    #[test]
    fn trims_to_byte_cap_or_refuses() {
        let mut r = req_with(2, 10, 1000);
        let full = request_bytes(&r, "m");
        let budget = RequestBudget {
            max_images: 50,
            max_request_bytes: full - 3000,
        };
        let rep = enforce(&budget, &mut r, "m").expect("fits");
        assert!(rep.bytes_after <= budget.max_request_bytes);
        assert!(rep.trimmed() && rep.images_after >= 2);
        let mut r = req_with(2, 3, 1000);
        let tight = RequestBudget {
            max_images: 50,
            max_request_bytes: 500,
        };
        assert!(matches!(
            enforce(&tight, &mut r, "m"),
            Err(BudgetError::TooLarge { images: 2, .. })
        ));
        let mut r = req_with(51, 0, 1);
        assert!(matches!(
            enforce(&budget, &mut r, "m"),
            Err(BudgetError::TooManyCurrentImages { count: 51, .. })
        ));
    }

    #[test]
    fn within_budget_is_untouched() {
        let budget = RequestBudget::from(&ContextConfig::default());
        let mut r = req_with(4, 5, 10);
        let before = r.clone();
        let rep = enforce(&budget, &mut r, "m").expect("fits");
        assert!(!rep.trimmed());
        assert_eq!(r, before);
    }
}
