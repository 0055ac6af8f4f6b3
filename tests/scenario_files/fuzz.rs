//! The loader against hostile edits of the real scenario documents (the valid ones of
//! scenarios/smoke, faults, instruction): extreme numbers, wrong types, removed fields, config overrides, tags,
//! aliases, deep nesting and raw byte edits. It never panics, every rejection is located and
//! names a field, and a hostile number put into a field is refused under that field's path.

use std::path::PathBuf;

use harnessvln::scenario::{self, DOCUMENT_FIELD, bounds};
use proptest::prelude::*;
use serde_yaml::Value;

fn documents() -> &'static [String] {
    static DOCS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    DOCS.get_or_init(read_documents)
}

fn read_documents() -> Vec<String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut texts = Vec::new();
    for dir in ["smoke", "faults", "instruction"] {
        let mut paths: Vec<_> = std::fs::read_dir(root.join(dir))
            .expect("scenario folder")
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
            // `bad-*` files are refused as they are; a mutation would hide behind that.
            .filter(|p| {
                !p.file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with("bad-"))
            })
            .collect();
        paths.sort();
        texts.extend(
            paths
                .iter()
                .map(|p| std::fs::read_to_string(p).expect("read")),
        );
    }
    assert!(texts.len() >= 10, "found {} scenarios", texts.len());
    texts
}

#[derive(Debug, Clone, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every node's path, in document order (the root excluded).
fn node_paths(value: &Value, prefix: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match value {
        Value::Mapping(map) => {
            for (k, v) in map {
                prefix.push(Step::Key(k.as_str().unwrap_or("?").to_string()));
                out.push(prefix.clone());
                node_paths(v, prefix, out);
                prefix.pop();
            }
        }
        Value::Sequence(items) => {
            for (i, v) in items.iter().enumerate() {
                prefix.push(Step::Index(i));
                out.push(prefix.clone());
                node_paths(v, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

fn dotted(path: &[Step]) -> String {
    let mut s = String::new();
    for step in path {
        match step {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => s.push_str(&format!(".{k}")),
            Step::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

fn node_mut<'a>(value: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    let Some((first, rest)) = path.split_first() else {
        return Some(value);
    };
    let child = match (first, value) {
        (Step::Key(k), Value::Mapping(map)) => map.get_mut(k.as_str())?,
        (Step::Index(i), Value::Sequence(items)) => items.get_mut(*i)?,
        _ => return None,
    };
    node_mut(child, rest)
}

fn remove(value: &mut Value, path: &[Step]) {
    let Some((last, parent)) = path.split_last() else {
        return;
    };
    match (last, node_mut(value, parent)) {
        (Step::Key(k), Some(Value::Mapping(map))) => {
            map.remove(k.as_str());
        }
        (Step::Index(i), Some(Value::Sequence(items))) if *i < items.len() => {
            items.remove(*i);
        }
        _ => {}
    }
}

/// Numbers chosen to break things: extremes, non-finite, zero, negative, just past limits.
const HOSTILE_NUMBERS: &[f64] = &[
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -1.0,
    1e-300,
    4294967296.0,
    1.8446744073709552e19,
    1e6,
    -0.0,
];

fn hostile_value(pick: usize) -> Value {
    let n = HOSTILE_NUMBERS.len();
    if pick < n {
        return Value::from(HOSTILE_NUMBERS[pick]);
    }
    match pick - n {
        0 => Value::from(""),
        1 => Value::from("x".repeat(5000)),
        2 => Value::from("\u{1b}[2J\u{0}"),
        3 => Value::Bool(true),
        4 => Value::Null,
        5 => Value::Sequence(vec![]),
        6 => Value::Mapping(Default::default()),
        7 => serde_yaml::from_str("[[[[[[[[1]]]]]]]]").unwrap(),
        8 => serde_yaml::from_str("[1e308, .nan, -1]").unwrap(),
        _ => serde_yaml::from_str("{a: 1, b: [2]}").unwrap(),
    }
}

const HOSTILE_VALUES: usize = 22;

/// Text edits the value model cannot express.
fn text_edit(text: &str, kind: u8, at: usize, c: char) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let line = at % lines.len().max(1);
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let kind = kind % 6;
    match kind {
        // A tag in front of the value on one line.
        0 | 1 => {
            let tag = if kind == 0 {
                "!foo "
            } else {
                "!!python/object:os.system "
            };
            if let Some(colon) = out[line].find(": ") {
                out[line].insert_str(colon + 2, tag);
            }
        }
        // An anchor on one value and aliases of it at the end.
        2 => {
            if let Some(colon) = out[line].find(": ") {
                out[line].insert_str(colon + 2, "&big ");
                out.push(format!("seed: [{}]", vec!["*big"; 500].join(", ")));
            }
        }
        // Deep nesting in place of a value.
        3 => {
            if let Some(colon) = out[line].find(": ") {
                out[line].truncate(colon + 2);
                out[line].push_str(&format!("{}0{}", "[".repeat(60), "]".repeat(60)));
            }
        }
        // One raw character in the middle of a line.
        _ => {
            let mut chars: Vec<char> = out[line].chars().collect();
            let k = at % (chars.len() + 1);
            if kind == 4 {
                chars.insert(k, c);
            } else if k < chars.len() {
                chars[k] = c;
            }
            out[line] = chars.into_iter().collect();
        }
    }
    out.join("\n") + "\n"
}

/// Whether error field `f` concerns mutated field `m`: the same, an ancestor, a descendant,
/// or a sibling under the same parent (pairs like `min_steps` and `max_steps`).
fn related(f: &str, m: &str) -> bool {
    let under = |x: &str, y: &str| {
        x == y || x.starts_with(&format!("{y}.")) || x.starts_with(&format!("{y}["))
    };
    let parent = m.rfind(['.', '[']).map(|cut| &m[..cut]);
    under(f, m) || under(m, f) || parent.is_some_and(|p| under(f, p))
}

/// Loads `text`; on rejection checks every diagnostic is located and names a field, and
/// returns the fields. Panics in the loader fail the property.
fn load_fields(text: &str) -> Result<Option<Vec<String>>, TestCaseError> {
    match scenario::from_str(text, "fuzz.yaml") {
        Ok(_) => Ok(None),
        Err(err) => {
            let ds = err.diagnostics();
            prop_assert!(!ds.is_empty(), "{}", err);
            for d in ds {
                prop_assert!(d.line.is_some() && d.column.is_some(), "unlocated: {}", d);
                prop_assert!(!d.field.is_empty(), "no field: {}", d);
            }
            Ok(Some(ds.iter().map(|d| d.field.clone()).collect()))
        }
    }
}

fn yaml_char() -> impl Strategy<Value = char> {
    prop_oneof![
        prop::sample::select(vec![
            ':', '-', '[', ']', '{', '}', ',', ' ', '\t', '#', '&', '*', '!', '"', '\'', '|', '>',
            '%', '@', '`', '?', '\u{0}', '\u{feff}'
        ]),
        any::<char>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// A hostile value in place of any node; a wild number in place of a number is refused
    /// under that number's field (or its parent, child or sibling).
    #[test]
    fn a_hostile_value_in_any_field(doc in any::<prop::sample::Index>(), node in any::<prop::sample::Index>(), pick in 0..HOSTILE_VALUES) {
        let docs = documents();
        let mut value: Value = serde_yaml::from_str(doc.get(docs).as_str()).unwrap();
        let mut paths = Vec::new();
        node_paths(&value, &mut Vec::new(), &mut paths);
        let path = node.get(&paths).clone();
        let target = node_mut(&mut value, &path).unwrap();
        let was_number = target.is_number();
        *target = hostile_value(pick);
        let text = serde_yaml::to_string(&value).unwrap();
        if let Some(fields) = load_fields(&text)? {
            prop_assert!(!fields.iter().any(|f| f == DOCUMENT_FIELD), "{:?}\n{}", fields, text);
            let mutated = dotted(&path);
            // No field admits a non-finite or astronomically large number, so such a number
            // is refused where it stands (a small one may be refused elsewhere: a shrunk
            // room leaves its objects outside).
            let wild = pick < HOSTILE_NUMBERS.len()
                && (!HOSTILE_NUMBERS[pick].is_finite() || HOSTILE_NUMBERS[pick].abs() >= 1e9);
            if was_number && wild {
                prop_assert!(fields.iter().any(|f| related(f, &mutated)), "{} mutated, errors name {:?}", mutated, fields);
            }
        }
    }

    #[test]
    fn a_removed_field(doc in any::<prop::sample::Index>(), node in any::<prop::sample::Index>()) {
        let docs = documents();
        let mut value: Value = serde_yaml::from_str(doc.get(docs).as_str()).unwrap();
        let mut paths = Vec::new();
        node_paths(&value, &mut Vec::new(), &mut paths);
        remove(&mut value, node.get(&paths).as_slice());
        let text = serde_yaml::to_string(&value).unwrap();
        load_fields(&text)?;
    }

    /// A hostile number for any config field is refused under that field.
    #[test]
    fn a_hostile_config_value(doc in any::<prop::sample::Index>(), field in any::<prop::sample::Index>(), pick in 0..HOSTILE_NUMBERS.len()) {
        let docs = documents();
        let mut value: Value = serde_yaml::from_str(doc.get(docs).as_str()).unwrap();
        let bound = field.get(bounds::CONFIG);
        let keys: Vec<&str> = bound.field.split('.').skip(1).collect();
        let override_ = format!("{{{}: {{{}: {}}}}}", keys[0], keys[1], serde_yaml::to_string(&Value::from(HOSTILE_NUMBERS[pick])).unwrap().trim());
        value.as_mapping_mut().unwrap().insert("config".into(), serde_yaml::from_str(&override_).unwrap());
        let text = serde_yaml::to_string(&value).unwrap();
        let number = HOSTILE_NUMBERS[pick];
        match load_fields(&text)? {
            Some(fields) => prop_assert!(fields.iter().any(|f| f == bound.field), "{} = {}: {:?}", bound.field, number, fields),
            None => prop_assert!(bound.range.contains(number), "{} = {} loaded", bound.field, number),
        }
    }

    #[test]
    fn a_text_edit(doc in any::<prop::sample::Index>(), edits in prop::collection::vec((any::<u8>(), any::<usize>(), yaml_char()), 1..4)) {
        let docs = documents();
        let mut text = doc.get(docs).clone();
        for (kind, at, c) in edits {
            text = text_edit(&text, kind, at, c);
        }
        load_fields(&text)?;
    }
}
