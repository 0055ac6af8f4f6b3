//! Lean numbers for what goes into a request: a feedback line carrying 17-digit floats
//! (`"dist_m":0.28499205142822426`) costs tokens and means nothing to the planner. Two
//! decimals are centimetres for metres and finer than any heading the planner acts on.
//! Only request text uses this; events.jsonl keeps full precision.

use serde_json::{Number, Value};

/// Decimals kept for floats in prompt text.
pub const PROMPT_DECIMALS: i32 = 2;

/// `v` with every non-integer number rounded to `decimals` (integers are left alone).
pub fn round_numbers(v: &Value, decimals: i32) -> Value {
    match v {
        Value::Number(n) if n.is_f64() => {
            let scale = 10f64.powi(decimals);
            let x = n.as_f64().map(|x| (x * scale).round() / scale);
            match x {
                // A whole number prints without a fraction (`2.0` -> `2`).
                Some(x) if x.fract() == 0.0 && x.abs() < 1e15 => Value::from(x as i64),
                Some(x) => Number::from_f64(x).map_or(Value::Null, Value::Number),
                None => v.clone(),
            }
        }
        Value::Array(a) => Value::Array(a.iter().map(|x| round_numbers(x, decimals)).collect()),
        Value::Object(o) => Value::Object(
            o.iter()
                .map(|(k, x)| (k.clone(), round_numbers(x, decimals)))
                .collect(),
        ),
        other => other.clone(),
    }
}

/// Compact JSON of `v` with numbers rounded for a prompt.
pub fn lean_json(v: &Value) -> String {
    round_numbers(v, PROMPT_DECIMALS).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn floats_round_to_two_decimals_integers_untouched() {
        let v = json!({"dist_m": 0.28499205142822426, "steps": 12, "yaw": [-1.4907963, 2.0],
                       "id": "ob-000001", "ok": true, "big": 123456789012u64});
        assert_eq!(
            lean_json(&v),
            r#"{"big":123456789012,"dist_m":0.28,"id":"ob-000001","ok":true,"steps":12,"yaw":[-1.49,2]}"#
        );
    }
}
