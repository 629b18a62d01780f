//! What a reader found in a file besides the heights: an ordered tree of values (the
//! `metadata` dict of a Python `Scan`, key order kept).

/// A metadata value.
#[derive(Debug, Clone, PartialEq)]
pub enum Meta {
    /// No value (Python's None).
    None,
    /// A flag.
    Bool(bool),
    /// A count.
    Int(i64),
    /// A number.
    Float(f64),
    /// Text.
    Str(String),
    /// A list.
    List(Vec<Meta>),
    /// Named values, in order.
    Map(Vec<(String, Meta)>),
    /// An 8-bit image, `height × width × channels` samples row-major (channels ≥ 1); one
    /// channel is a `height × width` array.
    Image {
        /// Rows.
        height: usize,
        /// Pixels per row.
        width: usize,
        /// Samples per pixel.
        channels: usize,
        /// The samples.
        samples: Vec<u8>,
    },
}

impl From<&str> for Meta {
    fn from(s: &str) -> Self {
        Meta::Str(s.to_string())
    }
}

impl From<String> for Meta {
    fn from(s: String) -> Self {
        Meta::Str(s)
    }
}

impl From<f64> for Meta {
    fn from(v: f64) -> Self {
        Meta::Float(v)
    }
}

impl From<bool> for Meta {
    fn from(v: bool) -> Self {
        Meta::Bool(v)
    }
}

impl From<usize> for Meta {
    fn from(v: usize) -> Self {
        Meta::Int(i64::try_from(v).unwrap_or(i64::MAX))
    }
}

impl<T: Into<Meta>> From<Option<T>> for Meta {
    fn from(v: Option<T>) -> Self {
        v.map_or(Meta::None, Into::into)
    }
}

impl<T: Into<Meta>> From<Vec<T>> for Meta {
    fn from(v: Vec<T>) -> Self {
        Meta::List(v.into_iter().map(Into::into).collect())
    }
}

/// An ordered map being built: [`Entries::set`] replaces a key's value in its first place, as
/// a Python dict does.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Entries(pub Vec<(String, Meta)>);

impl Entries {
    /// Sets `key` to `value`.
    pub fn set(&mut self, key: &str, value: impl Into<Meta>) {
        let value = value.into();
        match self.0.iter_mut().find(|(k, _)| k == key) {
            Some(e) => e.1 = value,
            None => self.0.push((key.to_string(), value)),
        }
    }

    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<&Meta> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }
}

impl From<Entries> for Meta {
    fn from(e: Entries) -> Self {
        Meta::Map(e.0)
    }
}
