//! Conversions between the compiler's byte offsets and LSP positions (UTF-16 or UTF-8 code units, lines ended by
//! `\n`, `\r\n` or `\r`), and between `file:` URIs and the paths the database knows files by.
//!
//! Every feature converts through `LineMap`, so a position is exact with non-ASCII comments and CRLF everywhere.

use std::path::{Path, PathBuf};

use lsp_types::{Position, Range, Uri};
use syntax::{LineIndex, TextRange, TextSize};

/// The unit LSP columns count in, as negotiated at `initialize`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PositionEncoding {
    Utf8,
    Utf16,
}

/// One file's text and line starts, for conversions in both directions.
#[derive(Clone, Copy)]
pub struct LineMap<'a> {
    pub text: &'a str,
    pub index: &'a LineIndex,
    pub encoding: PositionEncoding,
}

impl<'a> LineMap<'a> {
    pub fn new(text: &'a str, index: &'a LineIndex, encoding: PositionEncoding) -> LineMap<'a> {
        LineMap { text, index, encoding }
    }

    /// The text of zero-based `line` without its terminator (empty past the end).
    fn line_text(&self, line: usize) -> (usize, &'a str) {
        let Some(start) = self.index.line_start(line) else { return (self.text.len(), "") };
        let start = usize::from(start);
        let end = self.index.line_start(line + 1).map_or(self.text.len(), usize::from);
        let raw = &self.text[start..end];
        (start, raw.trim_end_matches(['\n', '\r']))
    }

    pub fn position(&self, offset: TextSize) -> Position {
        let offset = usize::from(offset).min(self.text.len());
        let line = self.index.line_of(TextSize::from(offset as u32));
        let (start, text) = self.line_text(line);
        let mut column = offset - start;
        // An offset inside a character or the line terminator lands on the nearest boundary before it.
        column = column.min(text.len());
        while !text.is_char_boundary(column) {
            column -= 1;
        }
        let character = match self.encoding {
            PositionEncoding::Utf8 => column,
            PositionEncoding::Utf16 => text[..column].encode_utf16().count(),
        };
        Position { line: line as u32, character: character as u32 }
    }

    /// The byte offset of `position`; a column past the end of its line clamps to the line's end, a line past the
    /// end of the text to the text's end, a column inside a character to its start.
    pub fn offset(&self, position: Position) -> TextSize {
        let line = position.line as usize;
        if line >= self.index.line_count() {
            return TextSize::from(self.text.len() as u32);
        }
        let (start, text) = self.line_text(line);
        let wanted = position.character as usize;
        let column = match self.encoding {
            PositionEncoding::Utf8 => {
                let mut c = wanted.min(text.len());
                while !text.is_char_boundary(c) {
                    c -= 1;
                }
                c
            }
            PositionEncoding::Utf16 => {
                let mut units = 0;
                let mut column = text.len();
                for (i, ch) in text.char_indices() {
                    if units + ch.len_utf16() > wanted {
                        column = i;
                        break;
                    }
                    units += ch.len_utf16();
                }
                column
            }
        };
        TextSize::from((start + column) as u32)
    }

    pub fn range(&self, range: TextRange) -> Range {
        Range { start: self.position(range.start()), end: self.position(range.end()) }
    }

    pub fn text_range(&self, range: Range) -> TextRange {
        let start = self.offset(range.start);
        let end = self.offset(range.end).max(start);
        TextRange::new(start, end)
    }

    /// The length of `range` in this encoding's units (for semantic tokens, which never span lines here).
    pub fn len(&self, range: TextRange) -> u32 {
        let text = &self.text[range];
        match self.encoding {
            PositionEncoding::Utf8 => text.len() as u32,
            PositionEncoding::Utf16 => text.encode_utf16().count() as u32,
        }
    }
}

/// The path of a `file:` URI (percent-decoded); other schemes (`untitled:` buffers) get a stable pseudo-path under
/// `/relit-virtual/` so the database can hold them too.
pub fn path_from_uri(uri: &Uri) -> PathBuf {
    let text = uri.as_str();
    if let Some(rest) = text.strip_prefix("file://") {
        // `file:///C:/x` on Windows; `file://host/x` keeps no host (UNC shares are not supported).
        let path = rest.find('/').map_or(rest, |i| &rest[i..]);
        let decoded = percent_decode(path);
        #[cfg(windows)]
        let decoded = decoded.trim_start_matches('/').to_string();
        return PathBuf::from(decoded);
    }
    PathBuf::from("/relit-virtual").join(percent_encode(text, true))
}

/// The `file:` URI of a path (or the original URI of a pseudo-path made by `path_from_uri`).
pub fn uri_from_path(path: &Path) -> Uri {
    let text = path.to_string_lossy().replace('\\', "/");
    let uri = match text.strip_prefix("/relit-virtual/") {
        Some(original) => percent_decode(original),
        None if text.starts_with('/') => format!("file://{}", percent_encode(&text, false)),
        None => format!("file:///{}", percent_encode(&text, false)),
    };
    uri.parse().unwrap_or_else(|_| "file:///invalid".parse().expect("a valid URI"))
}

fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && let Some(hex) = text.get(i + 1..i + 3)
            && let Ok(byte) = u8::from_str_radix(hex, 16)
        {
            out.push(byte);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Percent-encodes what may not appear in a URI path (`all`: every byte but unreserved ones, for pseudo-paths).
fn percent_encode(text: &str, all: bool) -> String {
    let mut out = String::with_capacity(text.len());
    for &byte in text.as_bytes() {
        let keep = byte.is_ascii_alphanumeric() || b"-._~".contains(&byte) || (!all && b"/:".contains(&byte));
        if keep {
            out.push(byte as char);
        } else {
            out.push_str(&format!("%{byte:02X}"));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(text: &str, encoding: PositionEncoding, f: impl FnOnce(LineMap<'_>)) {
        let index = LineIndex::new(text);
        f(LineMap::new(text, &index, encoding));
    }

    #[test]
    fn utf16_columns_count_surrogate_pairs_and_crlf_lines() {
        // "é" is 2 bytes / 1 unit, "𝄞" 4 bytes / 2 units.
        let text = "/* é𝄞 */ x\r\ny = 1;\rz";
        map(text, PositionEncoding::Utf16, |m| {
            let x = TextSize::from(text.find('x').unwrap() as u32);
            assert_eq!(m.position(x), Position { line: 0, character: 10 });
            assert_eq!(m.offset(Position { line: 0, character: 10 }), x);
            let y = TextSize::from(text.find('y').unwrap() as u32);
            assert_eq!(m.position(y), Position { line: 1, character: 0 });
            let z = TextSize::from(text.find('z').unwrap() as u32);
            assert_eq!(m.position(z), Position { line: 2, character: 0 });
            // Past the end of line 0: clamps before "\r\n".
            assert_eq!(m.offset(Position { line: 0, character: 99 }), TextSize::from(text.find('\r').unwrap() as u32));
            // Inside the surrogate pair: the start of the character.
            assert_eq!(m.offset(Position { line: 0, character: 5 }), TextSize::from(5));
        });
    }

    #[test]
    fn utf8_columns_are_bytes() {
        let text = "é = 1;";
        map(text, PositionEncoding::Utf8, |m| {
            assert_eq!(m.position(TextSize::from(2)), Position { line: 0, character: 2 });
            assert_eq!(m.offset(Position { line: 0, character: 1 }), TextSize::from(0));
            assert_eq!(m.offset(Position { line: 7, character: 0 }), TextSize::from(text.len() as u32));
        });
    }

    #[test]
    fn uris_round_trip() {
        let uri: Uri = "file:///tmp/my%20shaders/plastic.sl".parse().unwrap();
        let path = path_from_uri(&uri);
        assert_eq!(path, PathBuf::from("/tmp/my shaders/plastic.sl"));
        assert_eq!(uri_from_path(&path).as_str(), uri.as_str());
        let untitled: Uri = "untitled:Untitled-1".parse().unwrap();
        assert_eq!(uri_from_path(&path_from_uri(&untitled)).as_str(), "untitled:Untitled-1");
    }
}
