//! A JSON reader that keeps the key order of the bytes it reads (the crate's `Value` sorts
//! keys), so a test can see the order in which a request body lists a schema's properties.

use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

/// A JSON value with its objects' keys in document order; scalars are kept as JSON text.
#[derive(Debug, Clone, PartialEq)]
pub enum Ordered {
    Object(Vec<(String, Ordered)>),
    Array(Vec<Ordered>),
    Scalar(serde_json::Value),
}

impl Ordered {
    pub fn parse(bytes: &[u8]) -> Ordered {
        serde_json::from_slice(bytes).expect("a JSON body")
    }

    /// The value at `path` (object keys), if every step is there.
    pub fn at(&self, path: &[&str]) -> Option<&Ordered> {
        let mut cur = self;
        for key in path {
            cur = match cur {
                Ordered::Object(entries) => &entries.iter().find(|(k, _)| k == key)?.1,
                _ => return None,
            };
        }
        Some(cur)
    }

    /// The keys of the object at `path`, in the order the bytes list them.
    pub fn keys_at(&self, path: &[&str]) -> Vec<String> {
        match self.at(path) {
            Some(Ordered::Object(entries)) => entries.iter().map(|(k, _)| k.clone()).collect(),
            other => panic!("no object at {path:?}: {other:?}"),
        }
    }

    /// The strings of the array at `path`, in order.
    pub fn strings_at(&self, path: &[&str]) -> Vec<String> {
        match self.at(path) {
            Some(Ordered::Array(items)) => items
                .iter()
                .filter_map(|i| match i {
                    Ordered::Scalar(serde_json::Value::String(s)) => Some(s.clone()),
                    _ => None,
                })
                .collect(),
            other => panic!("no array at {path:?}: {other:?}"),
        }
    }
}

impl<'de> Deserialize<'de> for Ordered {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(OrderedVisitor)
    }
}

struct OrderedVisitor;

impl<'de> Visitor<'de> for OrderedVisitor {
    type Value = Ordered;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_str<E>(self, v: &str) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_string<E>(self, v: String) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(v.into()))
    }
    fn visit_unit<E>(self) -> Result<Ordered, E> {
        Ok(Ordered::Scalar(serde_json::Value::Null))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Ordered, A::Error> {
        let mut items = Vec::new();
        while let Some(v) = seq.next_element()? {
            items.push(v);
        }
        Ok(Ordered::Array(items))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Ordered, A::Error> {
        let mut entries = Vec::new();
        while let Some((k, v)) = map.next_entry::<String, Ordered>()? {
            entries.push((k, v));
        }
        Ok(Ordered::Object(entries))
    }
}

#[test]
fn keys_come_back_in_document_order() {
    let v = Ordered::parse(br#"{"b": {"z": 1, "a": [true, "x"]}, "a": null}"#);
    assert_eq!(v.keys_at(&[]), ["b", "a"]);
    assert_eq!(v.keys_at(&["b"]), ["z", "a"]);
    assert_eq!(v.strings_at(&["b", "a"]), ["x"]);
}
