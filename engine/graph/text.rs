//! Text of places and subgoals: tokenising and the graph's own vocabulary.

use std::collections::HashMap;

/// Words that carry no place identity in navigation instructions; dropping them keeps
/// the query norm about the words that can match a place.
const STOP_WORDS: &[&str] = &[
    "a", "an", "the", "to", "of", "and", "or", "in", "on", "at", "into", "onto", "by", "with",
    "from", "for", "near", "next", "until", "then", "there", "here", "it", "its", "is", "are",
    "be", "you", "your", "that", "this", "go", "walk", "move", "turn", "head", "find", "reach",
    "stop", "enter", "exit", "leave", "pass", "past", "toward", "towards", "through", "left",
    "right", "straight", "forward", "up", "down", "around",
];

/// Longest token kept; a pathological alias cannot blow up prompt text.
pub const MAX_TOKEN_CHARS: usize = 24;

/// Lower-cases, splits on anything not alphanumeric (so `living_room` and "living room"
/// agree), drops stop words and single characters, and strips a plural `s` from words
/// longer than three letters unless they end in `ss`, `us` or `is` ("chairs" -> "chair",
/// "glass" stays).
pub fn tokenize(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .filter_map(|w| {
            let mut w: String = w.to_lowercase().chars().take(MAX_TOKEN_CHARS).collect();
            if w.chars().count() < 2 || STOP_WORDS.contains(&w.as_str()) {
                return None;
            }
            if w.len() > 3
                && w.ends_with('s')
                && !(w.ends_with("ss") || w.ends_with("us") || w.ends_with("is"))
            {
                w.pop();
            }
            Some(w)
        })
        .collect()
}

/// Interns tokens to dense ids so postings and place token sets are small integers.
/// Ids are assigned in first-seen order and never change.
#[derive(Debug, Clone, Default)]
pub(crate) struct Vocab {
    ids: HashMap<String, u32>,
    words: Vec<String>,
}

impl Vocab {
    pub fn intern(&mut self, word: &str) -> u32 {
        if let Some(&id) = self.ids.get(word) {
            return id;
        }
        let id = self.words.len() as u32;
        self.ids.insert(word.to_string(), id);
        self.words.push(word.to_string());
        id
    }

    pub fn get(&self, word: &str) -> Option<u32> {
        self.ids.get(word).copied()
    }

    pub fn word(&self, id: u32) -> &str {
        self.words
            .get(id as usize)
            .map(String::as_str)
            .unwrap_or("")
    }

    pub fn len(&self) -> usize {
        self.words.len()
    }
}

/// Smoothed IDF over the graph's places: `idf(t) = ln((1 + N) / (1 + df(t))) + 1`, with
/// N the number of places and df(t) the number of places whose token set holds t. The
/// `+1`s keep it finite for unseen tokens and positive for tokens every place has.
pub fn idf(n_places: usize, df: usize) -> f64 {
    ((1.0 + n_places as f64) / (1.0 + df as f64)).ln() + 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokenizer_normalises_instruction_text() {
        assert_eq!(
            tokenize("Walk to the Living_Room and find the chairs!"),
            ["living", "room", "chair"]
        );
        assert_eq!(tokenize("glass bus tv"), ["glass", "bus", "tv"]);
        assert!(tokenize("   ").is_empty());
    }

    #[test]
    fn idf_matches_the_documented_formula() {
        // N = 3, df = 1: ln(4/2) + 1
        assert!((idf(3, 1) - (2.0f64.ln() + 1.0)).abs() < 1e-12);
        assert!((idf(3, 3) - 1.0).abs() < 1e-12);
    }
}
