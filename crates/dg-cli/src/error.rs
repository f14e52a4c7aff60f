//! Errors of the parsers of the command's inputs.

/// Why a piece of input (a file's text or an option's value) could not be parsed.
///
/// File errors carry the 1-based line number; the caller prefixes the file name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InputError {
    /// A line of a file does not have the expected form.
    #[error("line {line}: expected {expected}, found {found:?}")]
    Malformed {
        /// 1-based line number.
        line: usize,
        /// What was expected there.
        expected: &'static str,
        /// The offending text (shortened).
        found: String,
    },
    /// A number in a file is NaN or infinite.
    #[error("line {line}: the value {found:?} is not finite")]
    NonFinite {
        /// 1-based line number.
        line: usize,
        /// The offending text.
        found: String,
    },
    /// The header line of a CSV file is not the expected one.
    #[error("line 1: expected the header {expected:?}, found {found:?}")]
    BadHeader {
        /// The required header.
        expected: &'static str,
        /// What the file has.
        found: String,
    },
    /// The file has no data (no header, or no value at all).
    #[error("the file has no {what}")]
    Empty {
        /// What is missing ("header", "values").
        what: &'static str,
    },
    /// The number of values does not match the mesh.
    #[error("the file has {found} values, but the mesh has {expected} vertices")]
    CountMismatch {
        /// Values in the file.
        found: usize,
        /// Vertices of the mesh.
        expected: usize,
    },
    /// An option's value does not have the expected form.
    #[error("expected {expected}, found {found:?}")]
    BadValue {
        /// What was expected, e.g. "AZ,EL in degrees".
        expected: &'static str,
        /// The offending text.
        found: String,
    },
}

/// Shortens `text` for an error message (at most 40 characters).
pub(crate) fn snippet(text: &str) -> String {
    const MAX: usize = 40;
    let mut s: String = text.chars().take(MAX).collect();
    if text.chars().count() > MAX {
        s.push('…');
    }
    s
}
