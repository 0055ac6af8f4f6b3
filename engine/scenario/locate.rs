//! Finds the line and column of a field path (`world.doors[0].between`) in YAML text.
//!
//! serde_yaml exposes no node positions, but it stamps the position of the node being
//! deserialized onto any error raised there. So we walk the document generically and raise
//! a marker error exactly at the target node: the error's location is the node's position,
//! as the YAML parser saw it (flow or block style, anchors, comments all handled).

use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};

const MARKER: &str = "\u{1}harnessvln-locate-marker\u{1}";

#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// 1-based `(line, column)` of the node at `path`, or of its deepest existing ancestor when
/// the path names a field that is absent (e.g. a missing `task.target` points at `task`).
pub fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    let mut segments = parse_path(path);
    loop {
        if let Some(found) = locate_exact(text, &segments) {
            return Some(found);
        }
        segments.pop()?;
    }
}

fn locate_exact(text: &str, segments: &[Segment]) -> Option<(usize, usize)> {
    let probe = Probe { rest: segments };
    match probe.deserialize(serde_yaml::Deserializer::from_str(text)) {
        Ok(()) => None,
        Err(err) if err.to_string().contains(MARKER) => {
            err.location().map(|l| (l.line(), l.column()))
        }
        Err(_) => None,
    }
}

/// Splits `a.b[0].c` into keys and indices. Keys containing `.` or `[` cannot be told apart
/// from the separators; scenario keys never contain them.
fn parse_path(path: &str) -> Vec<Segment> {
    let mut out = Vec::new();
    for part in path.split('.').filter(|p| !p.is_empty() && *p != "?") {
        let mut rest = part;
        if let Some(open) = rest.find('[') {
            if open > 0 {
                out.push(Segment::Key(rest[..open].to_string()));
            }
            rest = &rest[open..];
            while let Some(stripped) = rest.strip_prefix('[') {
                let Some(close) = stripped.find(']') else {
                    break;
                };
                if let Ok(index) = stripped[..close].parse() {
                    out.push(Segment::Index(index));
                }
                rest = &stripped[close + 1..];
            }
        } else {
            out.push(Segment::Key(rest.to_string()));
        }
    }
    out
}

/// Walks towards the node at `rest`; at the node itself it raises the marker from inside
/// the node's own `deserialize_any`, which is where serde_yaml attaches the position.
struct Probe<'a> {
    rest: &'a [Segment],
}

impl<'de> DeserializeSeed<'de> for Probe<'_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Probe<'_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any YAML value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let Some((first, rest)) = self.rest.split_first() else {
            return Err(de::Error::custom(MARKER));
        };
        while let Some(key) = map.next_key::<KeyText>()? {
            if matches!(first, Segment::Key(k) if *k == key.0) {
                return map.next_value_seed(Probe { rest });
            }
            map.next_value::<IgnoredAny>()?;
        }
        Ok(())
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let Some((first, rest)) = self.rest.split_first() else {
            return Err(de::Error::custom(MARKER));
        };
        let mut index = 0;
        loop {
            if matches!(first, Segment::Index(i) if *i == index) {
                return seq.next_element_seed(Probe { rest }).map(|_| ());
            }
            if seq.next_element::<IgnoredAny>()?.is_none() {
                return Ok(());
            }
            index += 1;
        }
    }

    fn visit_enum<A: de::EnumAccess<'de>>(self, _data: A) -> Result<(), A::Error> {
        // Tagged values (`!tag`) never occur in scenarios; treat as a leaf.
        self.leaf()
    }

    fn visit_bool<E: de::Error>(self, _: bool) -> Result<(), E> {
        self.leaf()
    }
    fn visit_i64<E: de::Error>(self, _: i64) -> Result<(), E> {
        self.leaf()
    }
    fn visit_u64<E: de::Error>(self, _: u64) -> Result<(), E> {
        self.leaf()
    }
    fn visit_f64<E: de::Error>(self, _: f64) -> Result<(), E> {
        self.leaf()
    }
    fn visit_str<E: de::Error>(self, _: &str) -> Result<(), E> {
        self.leaf()
    }
    fn visit_unit<E: de::Error>(self) -> Result<(), E> {
        self.leaf()
    }
}

impl Probe<'_> {
    /// A scalar is the target only when no path is left; otherwise the path is absent.
    fn leaf<E: de::Error>(self) -> Result<(), E> {
        if self.rest.is_empty() {
            Err(E::custom(MARKER))
        } else {
            Ok(())
        }
    }
}

/// A mapping key rendered as text, whatever its scalar type.
struct KeyText(String);

impl<'de> de::Deserialize<'de> for KeyText {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = KeyText;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a mapping key")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<KeyText, E> {
                Ok(KeyText(v.to_string()))
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<KeyText, E> {
                Ok(KeyText(v.to_string()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<KeyText, E> {
                Ok(KeyText(v.to_string()))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<KeyText, E> {
                Ok(KeyText(v.to_string()))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<KeyText, E> {
                Ok(KeyText(v.to_string()))
            }
            fn visit_unit<E: de::Error>(self) -> Result<KeyText, E> {
                Ok(KeyText(String::new()))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<KeyText, A::Error> {
                while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
                Ok(KeyText(String::new()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<KeyText, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(KeyText(String::new()))
            }
        }
        deserializer.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = "\
name: x
world:
  rooms:
    - {name: a, type: t, min: [0, 0], max: [5, 4]}
    - name: b
      type: t
      min: [5, 0]
      max: [9, 4]
task:
  kind: objectnav
";

    #[test]
    fn finds_block_and_flow_nodes() {
        // Line 4 is `    - {name: a, ...}`: the flow mapping opens at column 7; `min:`'s
        // value `[0, 0]` starts at column 31.
        assert_eq!(locate(DOC, "world.rooms[0]"), Some((4, 7)));
        assert_eq!(locate(DOC, "world.rooms[0].min"), Some((4, 31)));
        // Block style: `      max: [9, 4]` on line 8, value at column 12.
        assert_eq!(locate(DOC, "world.rooms[1].max"), Some((8, 12)));
        assert_eq!(locate(DOC, "task.kind"), Some((10, 9)));
    }

    #[test]
    fn absent_field_falls_back_to_its_parent() {
        // `task:`'s value is the block mapping starting at `kind` (line 10, column 3).
        assert_eq!(locate(DOC, "task.target"), Some((10, 3)));
        assert_eq!(
            locate(DOC, "world.rooms[7].max"),
            locate(DOC, "world.rooms")
        );
    }

    #[test]
    fn parses_paths() {
        use Segment::*;
        assert_eq!(
            parse_path("world.doors[0].between[1]"),
            vec![
                Key("world".into()),
                Key("doors".into()),
                Index(0),
                Key("between".into()),
                Index(1)
            ]
        );
        assert_eq!(
            parse_path("faults[2]"),
            vec![Key("faults".into()), Index(2)]
        );
    }
}
