//! Semantic tokens: RSL syntax colored by meaning, plus the custom modifiers `dynamic` (recomputed per light edit)
//! and `cached` (a static value the dynamic code reads from the deep framebuffer), so an editor shows a shader's
//! dynamic regions as the user types.
//!
//! Tokens come from the file as written (`db::file_syntax`, directives lexed apart), so text a macro expands to is
//! colored where its invocation stands (`lexical`); the analysis of every shader of the file adds the two modifiers
//! (`regions`). This module turns the result into LSP's relative encoding, one token per line, and answers range and
//! delta requests.

mod lexical;
mod regions;
#[cfg(test)]
mod tests;

use lsp_types::{
    Position, Range, SemanticToken, SemanticTokenModifier, SemanticTokenType, SemanticTokensEdit, SemanticTokensLegend,
};
use syntax::{TextRange, TextSize};

use crate::context::FileCtx;
use crate::convert::{LineMap, PositionEncoding};

/// A token type; the discriminant is the index in the legend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Keyword,
    Type,
    Modifier,
    Function,
    Method,
    Variable,
    Parameter,
    Property,
    Macro,
    Class,
    Struct,
    Comment,
    String,
    Number,
    Operator,
}

/// The legend's token types, in `Kind` order.
const TOKEN_TYPES: [SemanticTokenType; 15] = [
    SemanticTokenType::KEYWORD,
    SemanticTokenType::TYPE,
    SemanticTokenType::MODIFIER,
    SemanticTokenType::FUNCTION,
    SemanticTokenType::METHOD,
    SemanticTokenType::VARIABLE,
    SemanticTokenType::PARAMETER,
    SemanticTokenType::PROPERTY,
    SemanticTokenType::MACRO,
    SemanticTokenType::CLASS,
    SemanticTokenType::STRUCT,
    SemanticTokenType::COMMENT,
    SemanticTokenType::STRING,
    SemanticTokenType::NUMBER,
    SemanticTokenType::OPERATOR,
];

/// Modifier bits, in legend order.
const DECLARATION: u32 = 1 << 0;
/// Built-in functions, predefined variables (`P`, `N`, `Cs`, `L`, `Cl`) and constants.
const DEFAULT_LIBRARY: u32 = 1 << 1;
/// Predefined variables the shader may not assign, and constants.
const READONLY: u32 = 1 << 2;
/// Recomputed per preview: dynamic in the static/dynamic analysis.
const DYNAMIC: u32 = 1 << 3;
/// A static value read by dynamic code (a cache point, stored in a deep-framebuffer slot).
const CACHED: u32 = 1 << 4;

const TOKEN_MODIFIERS: [SemanticTokenModifier; 5] = [
    SemanticTokenModifier::DECLARATION,
    SemanticTokenModifier::DEFAULT_LIBRARY,
    SemanticTokenModifier::READONLY,
    SemanticTokenModifier::new("dynamic"),
    SemanticTokenModifier::new("cached"),
];

/// One token before encoding: a byte range of the file (possibly spanning lines), its type and modifier bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Highlight {
    range: TextRange,
    kind: Kind,
    modifiers: u32,
}

/// One token after splitting at line ends, in encoding units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Placed {
    line: u32,
    start: u32,
    len: u32,
    kind: Kind,
    modifiers: u32,
}

pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend { token_types: TOKEN_TYPES.to_vec(), token_modifiers: TOKEN_MODIFIERS.to_vec() }
}

pub fn full(ctx: &FileCtx<'_>) -> Vec<SemanticToken> {
    encode(&placed(ctx))
}

/// The tokens that intersect `range`, encoded relative to the first one kept.
pub fn range(ctx: &FileCtx<'_>, range: Range) -> Vec<SemanticToken> {
    let kept: Vec<Placed> = placed(ctx)
        .into_iter()
        .filter(|t| {
            let start = Position { line: t.line, character: t.start };
            let end = Position { line: t.line, character: t.start + t.len };
            start < range.end && end > range.start
        })
        .collect();
    encode(&kept)
}

/// The single edit that turns `old` into `new`: what lies between their common prefix and common suffix. Starts and
/// counts are in `u32`s of the flat array (five per token). No edit when they are equal.
pub fn delta(old: &[SemanticToken], new: &[SemanticToken]) -> Vec<SemanticTokensEdit> {
    let prefix = old.iter().zip(new).take_while(|(a, b)| a == b).count();
    let room = old.len().min(new.len()) - prefix;
    let suffix = old.iter().rev().zip(new.iter().rev()).take(room).take_while(|(a, b)| a == b).count();
    if prefix == old.len() && prefix == new.len() {
        return Vec::new();
    }
    let inserted = &new[prefix..new.len() - suffix];
    vec![SemanticTokensEdit {
        start: (prefix * 5) as u32,
        delete_count: ((old.len() - prefix - suffix) * 5) as u32,
        data: if inserted.is_empty() { None } else { Some(inserted.to_vec()) },
    }]
}

/// Every token of the file, split at line ends, in document order.
fn placed(ctx: &FileCtx<'_>) -> Vec<Placed> {
    let regions = regions::Regions::collect(ctx);
    let mut highlights = lexical::highlights(ctx, &regions);
    regions.apply(&mut highlights);
    place(ctx.lines(), &highlights)
}

/// Splits the (sorted, disjoint) highlights at line ends — a block comment becomes one token per line, without the
/// blanks around its text on each — and converts them to lines and columns.
fn place(lines: LineMap<'_>, highlights: &[Highlight]) -> Vec<Placed> {
    let mut columns = Columns::new(lines);
    let mut out = Vec::with_capacity(highlights.len());
    for h in highlights {
        let (start, end) = (usize::from(h.range.start()), usize::from(h.range.end()).min(lines.text.len()));
        let mut at = start;
        while at < end {
            let line = lines.index.line_of(TextSize::from(at as u32));
            let next_line = lines.index.line_start(line + 1).map_or(lines.text.len(), usize::from);
            let content_end = line_content_end(lines.text, next_line).max(at);
            let segment_end = end.min(content_end);
            let (mut a, mut b) = (at, segment_end);
            if start < at || end > content_end {
                // A piece of a multi-line token: drop the indentation and trailing blanks of each line.
                let piece = lines.text.get(a..b).unwrap_or("");
                a += piece.len() - piece.trim_start().len();
                b -= piece.len() - piece.trim_end().len();
            }
            if a < b
                && lines.text.is_char_boundary(b)
                && let Some(position) = columns.position(a)
            {
                let range = TextRange::new(TextSize::from(a as u32), TextSize::from(b as u32));
                out.push(Placed {
                    line: position.line,
                    start: position.character,
                    len: lines.len(range),
                    kind: h.kind,
                    modifiers: h.modifiers,
                });
            }
            if next_line <= at {
                break;
            }
            at = next_line;
        }
    }
    out
}

/// Where the text of the line ending at `next_line` (the next line's start) stops, before its terminator.
fn line_content_end(text: &str, next_line: usize) -> usize {
    let before = &text.as_bytes()[..next_line.min(text.len())];
    match before {
        [.., b'\r', b'\n'] => before.len() - 2,
        [.., b'\n' | b'\r'] => before.len() - 1,
        _ => before.len(),
    }
}

/// Converts increasing byte offsets to positions in time linear in the text (one long line with many tokens must
/// not cost the square of its length, as converting each offset from its line's start would).
struct Columns<'a> {
    lines: LineMap<'a>,
    line: usize,
    offset: usize,
    character: u32,
}

impl<'a> Columns<'a> {
    fn new(lines: LineMap<'a>) -> Columns<'a> {
        Columns { lines, line: 0, offset: 0, character: 0 }
    }

    /// The position of `offset` (a character boundary; `None` otherwise).
    fn position(&mut self, offset: usize) -> Option<Position> {
        let text = self.lines.text;
        if !text.is_char_boundary(offset) {
            return None;
        }
        let line = self.lines.index.line_of(TextSize::from(offset as u32));
        let from = if line == self.line && offset >= self.offset {
            self.offset
        } else {
            self.character = 0;
            self.lines.index.line_start(line).map_or(0, usize::from)
        };
        let between = text.get(from..offset)?;
        self.character += match self.lines.encoding {
            PositionEncoding::Utf8 => between.len() as u32,
            PositionEncoding::Utf16 => between.encode_utf16().count() as u32,
        };
        self.line = line;
        self.offset = offset;
        Some(Position { line: line as u32, character: self.character })
    }
}

/// LSP's relative encoding: each token's line and start relative to the previous token's.
fn encode(tokens: &[Placed]) -> Vec<SemanticToken> {
    let mut previous = (0, 0);
    tokens
        .iter()
        .map(|t| {
            let delta_line = t.line - previous.0;
            let delta_start = if delta_line == 0 { t.start - previous.1 } else { t.start };
            previous = (t.line, t.start);
            SemanticToken {
                delta_line,
                delta_start,
                length: t.len,
                token_type: t.kind as u32,
                token_modifiers_bitset: t.modifiers,
            }
        })
        .collect()
}
