//! Strict input: every object the JS API reads rejects a field it does not know, naming it by
//! its full path and suggesting the nearest known name (`laods: unknown field; did you mean
//! loads?`). One mechanism for every input type and every source of data: [`deserialize`]
//! wraps any serde `Deserializer` (serde-wasm-bindgen in the bindings, serde_json natively)
//! so that each struct is read as a map of *all* its keys (serde-wasm-bindgen otherwise reads
//! only the known ones), and checks each key against the field list the derive gives.
//!
//! A new input type needs nothing: derive `Deserialize` and read it through [`deserialize`]
//! (the bindings' `from_js` does). [`fields_of`] gives a struct's field names (for fast paths
//! that read objects by name, which must fall back when an object has other keys).

use std::fmt;

use serde::de::{
    self, DeserializeSeed, Deserializer, EnumAccess, IntoDeserializer, MapAccess, SeqAccess,
    VariantAccess, Visitor,
};
use serde::Deserialize;

use crate::error::FlexlabError;

/// A deserialization error with the path of the offending field (serde_path_to_error's
/// notation, `segments[0].flexure.length`; empty for the root) and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct StrictError {
    /// Path of the offending field (an unknown or missing field's own path).
    pub path: String,
    /// What is wrong, as the deserializer said it (or `unknown field; did you mean …?`).
    pub reason: String,
}

impl StrictError {
    /// As a [`FlexlabError`] whose field is `root` joined with the path (`root` alone for
    /// the root itself).
    pub fn at(self, root: &str) -> FlexlabError {
        FlexlabError::invalid(join(root, &self.path), self.reason)
    }
}

/// `root` and `path` joined as a field path (`options` + `modes` → `options.modes`,
/// `rods` + `[1]` → `rods[1]`); `root` alone for an empty path.
pub fn join(root: &str, path: &str) -> String {
    match (root.is_empty(), path.is_empty()) {
        (_, true) if root.is_empty() => "scenario".into(),
        (_, true) => root.into(),
        (true, false) => path.into(),
        (false, false) if path.starts_with('[') => format!("{root}{path}"),
        (false, false) => format!("{root}.{path}"),
    }
}

/// Deserialize a `T` strictly from `de`: unknown fields anywhere are errors, and the error
/// names the field's full path.
pub fn deserialize<'de, T: Deserialize<'de>, D: Deserializer<'de>>(
    de: D,
) -> Result<T, StrictError> {
    serde_path_to_error::deserialize(Strict(de)).map_err(|e| {
        let path = clean(&e.path().to_string());
        let reason = e.into_inner().to_string();
        let child = |name: &str| {
            if path.is_empty() {
                name.to_string()
            } else {
                format!("{path}.{name}")
            }
        };
        // A missing field is named by its own path, not its parent's.
        if let Some(m) = reason
            .split("missing field `")
            .nth(1)
            .and_then(|t| t.split('`').next())
        {
            return StrictError {
                path: child(m),
                reason,
            };
        }
        // serde's own unknown field (`deny_unknown_fields`, for objects it reads whole, as
        // an internally tagged enum's) and unknown variant: in the same form as ours.
        if let Some((name, expected)) = unknown_name(&reason, "field") {
            return StrictError {
                path: child(name),
                reason: unknown("field", name, &expected),
            };
        }
        if let Some((name, expected)) = unknown_name(&reason, "variant") {
            return StrictError {
                path,
                reason: unknown("value", name, &expected),
            };
        }
        StrictError { path, reason }
    })
}

/// The fields a `previous` argument of `solve`, `modes` and `loadPath` may carry: those of a
/// chain's result ([`super::SolveResult`]) and of a mechanism's
/// ([`super::MechanismResult`]), and `warm_only` (tests/strict_input.rs checks the list
/// against real results).
pub const PREVIOUS: &[&str] = &[
    "status",
    "message",
    "model",
    "stable",
    "energy",
    "iterations",
    "segments",
    "tip",
    "base_moment",
    "tip_compliance",
    "probes",
    "tendon",
    "bodies",
    "flexures",
    "reactions",
    "state",
    "warm_only",
];

/// The fields a `previous` argument of `rigStatics` may carry: those of its result.
pub const RIG_PREVIOUS: &[&str] = &[
    "rods",
    "forces",
    "end",
    "flexure_tips",
    "frames",
    "stable",
    "energy",
    "unknowns",
    "shapes",
    "linkage",
];

/// Check an object's `keys` against the `known` ones: the first unknown one is an error
/// named `root.key`, as [`deserialize`] names it.
pub fn check_keys<'a>(
    root: &str,
    keys: impl IntoIterator<Item = &'a str>,
    known: &[&str],
) -> Result<(), FlexlabError> {
    match keys.into_iter().find(|k| !known.contains(k)) {
        None => Ok(()),
        Some(k) => Err(FlexlabError::invalid(
            join(root, k),
            unknown("field", k, known),
        )),
    }
}

/// serde_path_to_error's path without its unknown segments (`?`, a key that was not read) and
/// its root mark (`.`): the deepest named field.
fn clean(path: &str) -> String {
    let path = path.strip_suffix(".?").unwrap_or(path);
    match path {
        "." | "?" => String::new(),
        p => p.replace(".?", "").replace("?.", ""),
    }
}

/// serde's `unknown variant `x`, expected `a` or `b`` (`what` = "variant") → ("x", ["a",
/// "b"]).
fn unknown_name<'a>(msg: &'a str, what: &str) -> Option<(&'a str, Vec<&'a str>)> {
    let rest = msg.split(&format!("unknown {what} `")).nth(1)?;
    let (name, rest) = rest.split_once('`')?;
    let expected = rest.split('`').skip(1).step_by(2).collect();
    Some((name, expected))
}

/// The reason for an unknown `what` (field, value) `name` among `known`: the nearest known
/// name when one is near (a typo, a wrong case), else the list.
fn unknown(what: &str, name: &str, known: &[&str]) -> String {
    match nearest(name, known) {
        Some(n) => format!("unknown {what}; did you mean {n}?"),
        None if known.is_empty() => format!("unknown {what}; this object takes no fields"),
        None if known.len() == 1 => format!("unknown {what}; expected {}", known[0]),
        None => format!("unknown {what}; expected one of {}", known.join(", ")),
    }
}

/// The known name nearest to `name` by edit distance (case-insensitive, a swap of adjacent
/// letters counting one), when it is within a third of the name's length (at least 2).
pub fn nearest<'a>(name: &str, known: &[&'a str]) -> Option<&'a str> {
    let lower = name.to_lowercase();
    known
        .iter()
        .map(|k| (distance(&lower, &k.to_lowercase()), *k))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, _)| *d <= (name.chars().count() / 3).max(2))
        .map(|(_, k)| k)
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of
/// adjacent characters, each 1.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let (n, m) = (a.len(), b.len());
    let mut d = vec![vec![0usize; m + 1]; n + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for j in 0..=m {
        d[0][j] = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[n][m]
}

/// The field names of the struct `T` (as its derive lists them), or of one struct variant
/// `variant` of the enum `T`; empty if `T` is not one.
pub fn fields_of<'de, T: Deserialize<'de>>(
    variant: Option<&'static str>,
) -> &'static [&'static str] {
    let mut probe = Probe {
        variant,
        fields: &[],
    };
    let _ = T::deserialize(&mut probe);
    probe.fields
}

/// A deserializer that only records the field list it is asked for.
struct Probe {
    variant: Option<&'static str>,
    fields: &'static [&'static str],
}

#[derive(Debug)]
struct ProbeDone;

impl fmt::Display for ProbeDone {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("probed")
    }
}
impl std::error::Error for ProbeDone {}
impl de::Error for ProbeDone {
    fn custom<T: fmt::Display>(_: T) -> Self {
        ProbeDone
    }
}

impl<'de> Deserializer<'de> for &mut Probe {
    type Error = ProbeDone;
    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, ProbeDone> {
        Err(ProbeDone)
    }
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        fields: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, ProbeDone> {
        self.fields = fields;
        Err(ProbeDone)
    }
    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, ProbeDone> {
        visitor.visit_enum(self)
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map identifier
        ignored_any
    }
}

impl<'de> EnumAccess<'de> for &mut Probe {
    type Error = ProbeDone;
    type Variant = Self;
    fn variant_seed<V: DeserializeSeed<'de>>(self, seed: V) -> Result<(V::Value, Self), ProbeDone> {
        let name = self.variant.ok_or(ProbeDone)?;
        let v = seed.deserialize(name.into_deserializer())?;
        Ok((v, self))
    }
}

impl<'de> VariantAccess<'de> for &mut Probe {
    type Error = ProbeDone;
    fn unit_variant(self) -> Result<(), ProbeDone> {
        Err(ProbeDone)
    }
    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, _: T) -> Result<T::Value, ProbeDone> {
        Err(ProbeDone)
    }
    fn tuple_variant<V: Visitor<'de>>(self, _: usize, _: V) -> Result<V::Value, ProbeDone> {
        Err(ProbeDone)
    }
    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, ProbeDone> {
        self.fields = fields;
        Err(ProbeDone)
    }
}

/// The strict deserializer: `D`, with every struct read as a map of all its keys, checked.
struct Strict<D>(D);

/// A visitor (or seed) wrapped so that whatever it reads nested is strict too; `fields`, for
/// a struct, the keys it knows.
struct Wrap<V> {
    inner: V,
    fields: Option<&'static [&'static str]>,
}

fn wrap<V>(inner: V) -> Wrap<V> {
    Wrap {
        inner,
        fields: None,
    }
}

macro_rules! forward {
    ($($method:ident($($arg:ident: $ty:ty),*)),* $(,)?) => {
        $(fn $method<V: Visitor<'de>>(self, $($arg: $ty,)* visitor: V) -> Result<V::Value, D::Error> {
            self.0.$method($($arg,)* wrap(visitor))
        })*
    };
}

impl<'de, D: Deserializer<'de>> Deserializer<'de> for Strict<D> {
    type Error = D::Error;
    forward! {
        deserialize_any(), deserialize_bool(), deserialize_i8(), deserialize_i16(),
        deserialize_i32(), deserialize_i64(), deserialize_i128(), deserialize_u8(),
        deserialize_u16(), deserialize_u32(), deserialize_u64(), deserialize_u128(),
        deserialize_f32(), deserialize_f64(), deserialize_char(), deserialize_str(),
        deserialize_string(), deserialize_bytes(), deserialize_byte_buf(),
        deserialize_option(), deserialize_unit(), deserialize_seq(), deserialize_map(),
        deserialize_identifier(), deserialize_ignored_any(),
        deserialize_unit_struct(name: &'static str),
        deserialize_newtype_struct(name: &'static str),
        deserialize_tuple(len: usize),
        deserialize_tuple_struct(name: &'static str, len: usize),
        deserialize_enum(name: &'static str, variants: &'static [&'static str]),
    }
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        // All the keys, not only the known ones (the derive's visitor takes a map).
        self.0.deserialize_map(Wrap {
            inner: visitor,
            fields: Some(fields),
        })
    }
    fn is_human_readable(&self) -> bool {
        self.0.is_human_readable()
    }
}

impl<'de, S: DeserializeSeed<'de>> DeserializeSeed<'de> for Wrap<S> {
    type Value = S::Value;
    fn deserialize<D: Deserializer<'de>>(self, de: D) -> Result<S::Value, D::Error> {
        self.inner.deserialize(Strict(de))
    }
}

macro_rules! visit {
    ($($method:ident($ty:ty)),* $(,)?) => {
        $(fn $method<E: de::Error>(self, v: $ty) -> Result<V::Value, E> {
            self.inner.$method(v)
        })*
    };
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Wrap<V> {
    type Value = V::Value;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.inner.expecting(f)
    }
    visit! {
        visit_bool(bool), visit_i8(i8), visit_i16(i16), visit_i32(i32), visit_i64(i64),
        visit_i128(i128), visit_u8(u8), visit_u16(u16), visit_u32(u32), visit_u64(u64),
        visit_u128(u128), visit_f32(f32), visit_f64(f64), visit_char(char), visit_str(&str),
        visit_borrowed_str(&'de str), visit_string(String), visit_bytes(&[u8]),
        visit_borrowed_bytes(&'de [u8]), visit_byte_buf(Vec<u8>),
    }
    fn visit_none<E: de::Error>(self) -> Result<V::Value, E> {
        self.inner.visit_none()
    }
    fn visit_unit<E: de::Error>(self) -> Result<V::Value, E> {
        self.inner.visit_unit()
    }
    fn visit_some<D: Deserializer<'de>>(self, de: D) -> Result<V::Value, D::Error> {
        self.inner.visit_some(Strict(de))
    }
    fn visit_newtype_struct<D: Deserializer<'de>>(self, de: D) -> Result<V::Value, D::Error> {
        self.inner.visit_newtype_struct(Strict(de))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<V::Value, A::Error> {
        self.inner.visit_seq(Wrap {
            inner: seq,
            fields: None,
        })
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<V::Value, A::Error> {
        self.inner.visit_map(Wrap {
            inner: map,
            fields: self.fields,
        })
    }
    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<V::Value, A::Error> {
        self.inner.visit_enum(wrap(data))
    }
}

impl<'de, A: SeqAccess<'de>> SeqAccess<'de> for Wrap<A> {
    type Error = A::Error;
    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, A::Error> {
        self.inner.next_element_seed(wrap(seed))
    }
    fn size_hint(&self) -> Option<usize> {
        self.inner.size_hint()
    }
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Wrap<A> {
    type Error = A::Error;
    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, A::Error> {
        let Some(known) = self.fields else {
            return self.inner.next_key_seed(wrap(seed));
        };
        // (a key that is not a string: an iterable given for an object, read as pairs)
        let key = self.inner.next_key::<String>().map_err(|_| {
            de::Error::custom("must be an object of named fields, got a list or a map")
        })?;
        let Some(key) = key else {
            return Ok(None);
        };
        let unknown_key = !known.contains(&key.as_str());
        let why = unknown_key.then(|| unknown("field", &key, known));
        // The key goes to the seed even when unknown, so that the error's path ends in it.
        let value = seed.deserialize(key.into_deserializer())?;
        match why {
            Some(why) => Err(de::Error::custom(why)),
            None => Ok(Some(value)),
        }
    }
    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, A::Error> {
        self.inner.next_value_seed(wrap(seed))
    }
    fn size_hint(&self) -> Option<usize> {
        self.inner.size_hint()
    }
}

impl<'de, A: EnumAccess<'de>> EnumAccess<'de> for Wrap<A> {
    type Error = A::Error;
    type Variant = Wrap<A::Variant>;
    fn variant_seed<T: DeserializeSeed<'de>>(
        self,
        seed: T,
    ) -> Result<(T::Value, Self::Variant), A::Error> {
        let (v, access) = self.inner.variant_seed(seed)?;
        Ok((v, wrap(access)))
    }
}

impl<'de, A: VariantAccess<'de>> VariantAccess<'de> for Wrap<A> {
    type Error = A::Error;
    fn unit_variant(self) -> Result<(), A::Error> {
        self.inner.unit_variant()
    }
    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, A::Error> {
        self.inner.newtype_variant_seed(wrap(seed))
    }
    fn tuple_variant<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, A::Error> {
        self.inner.tuple_variant(len, wrap(visitor))
    }
    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, A::Error> {
        // Its body read as a struct: all the keys, checked (a deserializer's own
        // `struct_variant` may read only the known ones).
        self.inner.newtype_variant_seed(Body { visitor, fields })
    }
}

/// A struct variant's body, read as a struct of `fields` by the strict deserializer.
struct Body<V> {
    visitor: V,
    fields: &'static [&'static str],
}

impl<'de, V: Visitor<'de>> DeserializeSeed<'de> for Body<V> {
    type Value = V::Value;
    fn deserialize<D: Deserializer<'de>>(self, de: D) -> Result<V::Value, D::Error> {
        Strict(de).deserialize_struct("", self.fields, self.visitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_names() {
        let k = ["model", "options", "segments", "loads", "probes"];
        assert_eq!(nearest("laods", &k), Some("loads"));
        assert_eq!(nearest("modle", &k), Some("model"));
        assert_eq!(nearest("Segments", &k), Some("segments"));
        assert_eq!(nearest("zzzzzzzz", &k), None);
        assert_eq!(nearest("EI", &["length", "ei"]), Some("ei"));
    }

    #[test]
    fn unknown_path_segments_name_the_parent() {
        assert_eq!(clean("."), "");
        assert_eq!(clean("?"), "");
        assert_eq!(clean("segments[0].?"), "segments[0]");
        assert_eq!(clean("loads[0].momnet"), "loads[0].momnet");
    }

    #[test]
    fn join_paths() {
        assert_eq!(join("", ""), "scenario");
        assert_eq!(join("options", ""), "options");
        assert_eq!(join("options", "modes"), "options.modes");
        assert_eq!(join("rods", "[1]"), "rods[1]");
        assert_eq!(join("", "loads[0].momnet"), "loads[0].momnet");
    }
}
