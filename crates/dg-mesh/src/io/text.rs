//! Byte-level helpers shared by the text parsers: lines, tokens, numbers.

/// Iterates over the lines of a byte buffer with their 1-based numbers, without the line
/// terminator (`\n`, `\r\n` or a lone `\r`, the old Mac line end).
pub(crate) struct Lines<'a> {
    rest: &'a [u8],
    line: usize,
}

impl<'a> Lines<'a> {
    /// Lines of `bytes`, the first one numbered `first_line`.
    pub(crate) fn new(bytes: &'a [u8], first_line: usize) -> Self {
        Lines {
            rest: bytes,
            line: first_line,
        }
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, &'a [u8]);

    fn next(&mut self) -> Option<Self::Item> {
        if self.rest.is_empty() {
            return None;
        }
        let (line, advance) = match self.rest.iter().position(|&b| b == b'\n' || b == b'\r') {
            Some(end) if self.rest[end] == b'\r' && self.rest.get(end + 1) == Some(&b'\n') => {
                (&self.rest[..end], end + 2)
            }
            Some(end) => (&self.rest[..end], end + 1),
            None => (self.rest, self.rest.len()),
        };
        self.rest = &self.rest[advance..];
        let number = self.line;
        self.line += 1;
        Some((number, line))
    }
}

/// The whitespace-separated tokens of a line.
pub(crate) fn tokens(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

/// The part of a line before a `#` comment.
pub(crate) fn strip_comment(line: &[u8]) -> &[u8] {
    match line.iter().position(|&b| b == b'#') {
        Some(hash) => &line[..hash],
        None => line,
    }
}

/// Whether the line holds only whitespace.
pub(crate) fn is_blank(line: &[u8]) -> bool {
    line.iter().all(|b| b.is_ascii_whitespace())
}

/// The bytes without a leading UTF-8 byte-order mark (some editors write one into text files).
pub(crate) fn strip_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes)
}

/// Refuses what is not a text file, with a message that says what it is: UTF-16 (a byte-order
/// mark `FF FE` / `FE FF`, or NUL bytes in every other position) or binary data (a NUL byte, or
/// more than 1% control characters other than tab, line ends, form feed and `^Z`, in the first
/// 64 KiB). Non-UTF-8 bytes alone are accepted (Latin-1 comments are common).
pub(crate) fn check_text(bytes: &[u8], file: &str) -> Result<(), super::IoError> {
    let head = &bytes[..bytes.len().min(1 << 16)];
    let refuse = |found: String| super::IoError::Malformed {
        file: file.to_owned(),
        at: super::Location::Line(1),
        expected: "a text file (ASCII or UTF-8)".to_owned(),
        found,
    };
    let utf16_bom = head.starts_with(b"\xFF\xFE") || head.starts_with(b"\xFE\xFF");
    let pairs = head.len() / 2;
    let odd_nul = head
        .chunks_exact(2)
        .filter(|p| p[1] == 0 && p[0] != 0)
        .count();
    let even_nul = head
        .chunks_exact(2)
        .filter(|p| p[0] == 0 && p[1] != 0)
        .count();
    if utf16_bom || (pairs >= 2 && (odd_nul.max(even_nul)) * 10 >= pairs * 9) {
        return Err(refuse(
            "UTF-16 encoded text (save the file as UTF-8 or ASCII)".to_owned(),
        ));
    }
    if let Some(offset) = head.iter().position(|&b| b == 0) {
        return Err(refuse(format!(
            "binary data (a NUL byte at offset {offset})"
        )));
    }
    let control = |b: &u8| (*b < 0x20 && !b"\t\n\r\x0b\x0c\x1a".contains(b)) || *b == 0x7f;
    let n_control = head.iter().filter(|b| control(b)).count();
    if n_control * 100 > head.len() {
        let offset = head.iter().position(control).unwrap_or(0);
        return Err(refuse(format!(
            "binary data ({n_control} control bytes, the first at offset {offset})"
        )));
    }
    Ok(())
}

/// Parses a decimal floating-point number (Rust's correctly rounded parser: `1.5`, `-2e-3`,
/// `.5`, `inf`, `NaN`). Returns `None` for anything else.
pub(crate) fn parse_f64(token: &[u8]) -> Option<f64> {
    std::str::from_utf8(token).ok()?.parse::<f64>().ok()
}

/// Parses a decimal number correctly rounded to `f32` (one rounding, not via `f64`).
pub(crate) fn parse_f32(token: &[u8]) -> Option<f32> {
    std::str::from_utf8(token).ok()?.parse::<f32>().ok()
}

/// Parses a decimal integer with an optional sign; `None` on anything else or on overflow.
pub(crate) fn parse_i64(token: &[u8]) -> Option<i64> {
    let (negative, digits) = match token.first()? {
        b'-' => (true, &token[1..]),
        b'+' => (false, &token[1..]),
        _ => (false, token),
    };
    if digits.is_empty() {
        return None;
    }
    let mut value: i64 = 0;
    for &d in digits {
        if !d.is_ascii_digit() {
            return None;
        }
        let digit = i64::from(d - b'0');
        value = value.checked_mul(10)?;
        value = if negative {
            value.checked_sub(digit)?
        } else {
            value.checked_add(digit)?
        };
    }
    Some(value)
}

/// Parses a non-negative decimal integer count.
pub(crate) fn parse_count(token: &[u8]) -> Option<u64> {
    let value = parse_i64(token)?;
    u64::try_from(value).ok()
}

/// A stream of whitespace-separated tokens over many lines, with the line of each token.
pub(crate) struct TokenStream<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> TokenStream<'a> {
    /// Tokens of `bytes`, whose first line is numbered `first_line`.
    pub(crate) fn new(bytes: &'a [u8], first_line: usize) -> Self {
        TokenStream {
            bytes,
            pos: 0,
            line: first_line,
        }
    }

    /// The current line number (of the last token returned, or of the position reached).
    pub(crate) fn line(&self) -> usize {
        self.line
    }

    /// Skips whitespace (counting newlines) and, when `comments` is set, `#` comments.
    fn skip_space(&mut self, comments: bool) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' || (b == b'\r' && self.bytes.get(self.pos + 1) != Some(&b'\n')) {
                self.line += 1;
                self.pos += 1;
            } else if b.is_ascii_whitespace() {
                self.pos += 1;
            } else if comments && b == b'#' {
                while let Some(&c) = self.bytes.get(self.pos) {
                    if c == b'\n' || c == b'\r' {
                        break;
                    }
                    self.pos += 1;
                }
            } else {
                break;
            }
        }
    }

    /// The next token and its line, or `None` at the end of the input.
    pub(crate) fn next_token(&mut self, comments: bool) -> Option<(usize, &'a [u8])> {
        self.skip_space(comments);
        if self.pos >= self.bytes.len() {
            return None;
        }
        let start = self.pos;
        while let Some(&b) = self.bytes.get(self.pos) {
            if b.is_ascii_whitespace() || (comments && b == b'#') {
                break;
            }
            self.pos += 1;
        }
        Some((self.line, &self.bytes[start..self.pos]))
    }

    /// Skips the rest of the current line (not the newline itself).
    pub(crate) fn skip_line(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' || b == b'\r' {
                break;
            }
            self.pos += 1;
        }
    }

    /// Bytes not consumed yet.
    pub(crate) fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_end_at_lf_crlf_or_cr_and_number_from_one() {
        let cr: Vec<_> = Lines::new(b"a\rb\r\rc", 1).collect();
        assert_eq!(cr.len(), 4);
        assert_eq!(cr[3], (4, &b"c"[..]));
        let mut ts = TokenStream::new(b"a\rb\r\nc", 1);
        let got: Vec<_> = std::iter::from_fn(|| ts.next_token(true))
            .map(|t| t.0)
            .collect();
        assert_eq!(got, vec![1, 2, 3]);
        let lines: Vec<_> = Lines::new(b"a\r\nb\n\nc", 1).collect();
        assert_eq!(
            lines,
            vec![
                (1, &b"a"[..]),
                (2, &b"b"[..]),
                (3, &b""[..]),
                (4, &b"c"[..])
            ]
        );
    }

    #[test]
    fn text_check_names_utf16_and_binary() {
        let utf16: Vec<u8> = "v 0 0 0\n"
            .encode_utf16()
            .flat_map(u16::to_le_bytes)
            .collect();
        let msg = check_text(&utf16, "a.obj").unwrap_err().to_string();
        assert!(msg.contains("UTF-16"), "{msg}");
        let msg = check_text(b"v 0\x00 0", "a.obj").unwrap_err().to_string();
        assert!(msg.contains("binary data"), "{msg}");
        assert!(check_text("v 0 0 0 # caf\u{e9}\r\n".as_bytes(), "a.obj").is_ok());
        assert!(check_text(b"# \xe9t\xe9 (Latin-1)\n", "a.obj").is_ok());
    }

    #[test]
    fn integers_parse_with_sign_and_reject_overflow() {
        assert_eq!(parse_i64(b"-17"), Some(-17));
        assert_eq!(parse_i64(b"+4"), Some(4));
        assert_eq!(parse_i64(b"9223372036854775807"), Some(i64::MAX));
        assert_eq!(parse_i64(b"-9223372036854775808"), Some(i64::MIN));
        assert_eq!(parse_i64(b"9223372036854775808"), None);
        assert_eq!(parse_i64(b"1.0"), None);
        assert_eq!(parse_i64(b"-"), None);
        assert_eq!(parse_i64(b""), None);
        assert_eq!(parse_count(b"-1"), None);
    }

    #[test]
    fn floats_round_trip_through_display() {
        for x in [0.1f64, -1.0 / 3.0, 1e-300, 6.02214076e23, f64::MIN_POSITIVE] {
            assert_eq!(parse_f64(x.to_string().as_bytes()), Some(x));
        }
        assert!(parse_f64(b"nan").is_some_and(f64::is_nan));
        assert_eq!(parse_f64(b"1,5"), None);
        assert_eq!(parse_f64(&[0xff, 0x31]), None);
    }

    #[test]
    fn token_stream_tracks_lines_and_comments() {
        let mut ts = TokenStream::new(b"a b # c\n\n d\ne", 1);
        let got: Vec<_> = std::iter::from_fn(|| ts.next_token(true)).collect();
        assert_eq!(
            got,
            vec![
                (1, &b"a"[..]),
                (1, &b"b"[..]),
                (3, &b"d"[..]),
                (4, &b"e"[..])
            ]
        );
    }
}
