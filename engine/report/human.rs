//! Numbers for people on the dashboard: metres to the centimetre, angles in whole degrees,
//! integers as integers. A tool call reads `navigate_to target=[7.25, 2.85], standoff_m=0.60`
//! instead of its raw JSON with sixteen digits.

use serde_json::Value;

/// How a number under `key` is shown.
fn number(key: &str, n: &serde_json::Number) -> String {
    if let Some(i) = n.as_i64() {
        return i.to_string();
    }
    let Some(x) = n.as_f64() else {
        return n.to_string();
    };
    if key.ends_with("_deg") {
        format!("{x:.0}°")
    } else if key.ends_with("_rad") {
        format!("{:.0}°", x.to_degrees())
    } else if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        // Metres (the engine's unit) to the centimetre; scores and rates to two places.
        format!("{x:.2}")
    }
}

/// `key` names the unit: `yaw_rad` is shown in degrees, so its name loses the suffix.
fn shown_key(key: &str) -> &str {
    key.strip_suffix("_rad").unwrap_or(key)
}

/// One JSON value, rounded for reading; `key` is the field it sits under.
pub fn human_value(key: &str, v: &Value) -> String {
    match v {
        Value::Null => "-".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => number(key, n),
        Value::String(s) => s.clone(),
        Value::Array(items) => format!(
            "[{}]",
            items
                .iter()
                .map(|x| human_value(key, x))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Value::Object(map) => format!("{{{}}}", fields(map)),
    }
}

fn fields(map: &serde_json::Map<String, Value>) -> String {
    map.iter()
        .map(|(k, v)| format!("{}={}", shown_key(k), human_value(k, v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A tool call as one readable line: the tool, then its arguments as `key=value`.
pub fn action_line(tool: &str, args: &Value) -> String {
    match args {
        Value::Object(map) if map.is_empty() => tool.to_string(),
        Value::Object(map) => format!("{tool} {}", fields(map)),
        Value::Null => tool.to_string(),
        other => format!("{tool} {}", human_value("", other)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn metres_to_the_centimetre_and_angles_in_degrees() {
        let args = json!({"standoff_m": 0.6, "target": [7.250000506817672, 2.8534702329003103],
            "todo_id": "todo-1", "turn_deg": 29.99, "yaw_rad": std::f64::consts::FRAC_PI_2,
            "frontier": 0, "bbox_2d": [609.0, 477.0, 877.0, 1000.0], "view": null});
        assert_eq!(
            action_line("navigate_to", &args),
            "navigate_to bbox_2d=[609, 477, 877, 1000], frontier=0, standoff_m=0.60, \
             target=[7.25, 2.85], todo_id=todo-1, turn_deg=30°, view=-, yaw=90°"
        );
        assert_eq!(action_line("observe", &json!({})), "observe");
        assert_eq!(
            action_line("x", &json!({"a": {"b_m": 1.234}})),
            "x a={b_m=1.23}"
        );
    }
}
