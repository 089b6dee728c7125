//! Folding ranges of the file as written: `{…}` blocks and `(…)` lists that span lines, block comments and runs of
//! `//` lines, runs of `#include` lines, and the branches of `#if`/`#ifdef` … `#endif` (active or not).
//!
//! Folds are whole lines: the line that opens a fold stays visible, and so does a closing `}` or `)` that starts
//! its line (so `} else {` and the shader's last `}` remain on screen).

use std::cmp::Reverse;

use lsp_types::{FoldingRange, FoldingRangeKind};
use syntax::SyntaxKind::*;
use syntax::{SyntaxNode, TextSize};

use crate::context::FileCtx;

pub fn folding_ranges(ctx: &FileCtx<'_>) -> Vec<FoldingRange> {
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let mut folds = Folds { text: ctx.text(), index: db::line_index(ctx.db, ctx.file), out: Vec::new() };
    for node in root.descendants() {
        if matches!(node.kind(), BLOCK | MEMBER_LIST | PARAM_LIST | ARG_LIST | TUPLE_EXPR | ARRAY_LITERAL) {
            folds.delimited(&node);
        }
    }
    folds.trivia(&root);
    let mut out = folds.out;
    // One fold per starting line (an editor shows one marker there): the outermost.
    out.sort_by_key(|f| (f.start_line, Reverse(f.end_line)));
    out.dedup_by_key(|f| f.start_line);
    out
}

struct Folds<'a> {
    text: &'a str,
    index: &'a syntax::LineIndex,
    out: Vec<FoldingRange>,
}

/// Consecutive lines of one sort (`//` comments, `#include`s): the first line and the last.
type Run = Option<(u32, u32)>;

impl Folds<'_> {
    fn line(&self, offset: TextSize) -> u32 {
        self.index.line_of(offset) as u32
    }

    /// Whether only blanks precede `offset` on its line.
    fn starts_line(&self, offset: TextSize) -> bool {
        let line_start = self.index.line_start(self.index.line_of(offset)).unwrap_or_default();
        self.text.get(usize::from(line_start)..usize::from(offset)).is_some_and(|before| before.trim().is_empty())
    }

    fn push(&mut self, start_line: u32, end_line: u32, kind: Option<FoldingRangeKind>) {
        if end_line > start_line {
            self.out.push(FoldingRange {
                start_line,
                start_character: None,
                end_line,
                end_character: None,
                kind,
                collapsed_text: None,
            });
        }
    }

    /// A node opened and closed by delimiters: from the opening line to the closing one (the line before it when
    /// the delimiter starts its line). A node whose closing delimiter is missing folds to its end.
    fn delimited(&mut self, node: &SyntaxNode) {
        let start = self.line(node.text_range().start());
        let close = node.last_token().filter(|t| matches!(t.kind(), R_CURLY | R_PAREN | R_BRACK));
        let end = match close {
            Some(close) => {
                let offset = close.text_range().start();
                self.line(offset).saturating_sub(u32::from(self.starts_line(offset)))
            }
            None => self.line(node.text_range().end()),
        };
        self.push(start, end, None);
    }

    /// Comments and directives, which the tree keeps as trivia tokens.
    fn trivia(&mut self, root: &SyntaxNode) {
        let (mut comments, mut includes): (Run, Run) = (None, None);
        // The first line of the current branch of each open conditional.
        let mut branches: Vec<u32> = Vec::new();
        let mut token = root.first_token();
        while let Some(t) = token {
            let range = t.text_range();
            let (first, last) = (self.line(range.start()), self.line(range.end()));
            match t.kind() {
                COMMENT if t.text().starts_with("/*") => self.push(first, last, Some(FoldingRangeKind::Comment)),
                COMMENT if self.starts_line(range.start()) => {
                    self.extend(&mut comments, first, FoldingRangeKind::Comment);
                }
                PP_DIRECTIVE => match directive_name(t.text()) {
                    "include" | "include_next" | "import" => {
                        self.extend(&mut includes, first, FoldingRangeKind::Imports)
                    }
                    "if" | "ifdef" | "ifndef" => branches.push(first),
                    "elif" | "else" => {
                        if let Some(start) = branches.last_mut() {
                            let begun = std::mem::replace(start, first);
                            self.push(begun, first.saturating_sub(1), Some(FoldingRangeKind::Region));
                        }
                    }
                    "endif" => {
                        if let Some(start) = branches.pop() {
                            self.push(start, first.saturating_sub(1), Some(FoldingRangeKind::Region));
                        }
                    }
                    _ => {}
                },
                _ => {}
            }
            token = t.next_token();
        }
        self.finish(comments, FoldingRangeKind::Comment);
        self.finish(includes, FoldingRangeKind::Imports);
    }

    /// Adds `line` to `run` when it follows the run's last line; otherwise folds the run and starts a new one.
    fn extend(&mut self, run: &mut Run, line: u32, kind: FoldingRangeKind) {
        match run {
            Some((_, last)) if *last + 1 == line => *last = line,
            _ => {
                self.finish(run.take(), kind);
                *run = Some((line, line));
            }
        }
    }

    fn finish(&mut self, run: Run, kind: FoldingRangeKind) {
        if let Some((first, last)) = run {
            self.push(first, last, Some(kind));
        }
    }
}

/// The word after `#` in a directive line (`include`, `ifdef`, …).
fn directive_name(line: &str) -> &str {
    let rest = line.trim_start().trim_start_matches('#').trim_start_matches([' ', '\t']);
    let end = rest.find(|c: char| !c.is_ascii_alphanumeric() && c != '_').unwrap_or(rest.len());
    &rest[..end]
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use db::RootDatabase;

    use super::*;
    use crate::convert::{PositionEncoding, uri_from_path};

    fn kind_name(kind: &Option<FoldingRangeKind>) -> &'static str {
        match kind {
            Some(FoldingRangeKind::Comment) => "comment",
            Some(FoldingRangeKind::Imports) => "imports",
            Some(FoldingRangeKind::Region) => "region",
            _ => "code",
        }
    }

    /// The folds of `text` as `(first line, last line, kind)`, lines counted from 1.
    fn folds(text: &str) -> Vec<(u32, u32, &'static str)> {
        let mut db = RootDatabase::default();
        let file = db.set_file("/t/x.sl", text.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(Path::new("/t/x.sl")), PositionEncoding::Utf16);
        folding_ranges(&ctx).iter().map(|f| (f.start_line + 1, f.end_line + 1, kind_name(&f.kind))).collect()
    }

    #[test]
    fn blocks_and_parameter_lists_keep_their_closing_line_visible() {
        let text = "surface s(float a = 1;\n          float b = 2)\n{\n    if (a > b) {\n        Ci = 1;\n    } else {\n        Ci = 0;\n    }\n    Oi = color(1,\n               1, 1);\n}\n";
        assert_eq!(folds(text), [(1, 2, "code"), (3, 10, "code"), (4, 5, "code"), (6, 7, "code"), (9, 10, "code")]);
    }

    #[test]
    fn comments_includes_and_conditionals_fold() {
        let text = "/* a\n * b\n */\n#include \"a.h\"\n#include \"b.h\"\n// one\n// two\nfloat x = 1; // trailing\n#ifdef A\nfloat f() { return 1; }\n#elif B\nfloat g() { return 2; }\nfloat h() { return 3; }\n#else\n#endif\n";
        assert_eq!(
            folds(text),
            [(1, 3, "comment"), (4, 5, "imports"), (6, 7, "comment"), (9, 10, "region"), (11, 13, "region")]
        );
    }

    #[test]
    fn crlf_lines_and_unclosed_blocks() {
        assert_eq!(folds("surface s()\r\n{\r\n  Ci = 1;\r\n}\r\n"), [(2, 3, "code")]);
        assert_eq!(folds("surface s() {\n  Ci = 1;\n  if (x) {\n"), [(1, 3, "code")]);
    }

    #[test]
    fn any_text_folds_without_panicking() {
        let mut rng = fastrand::Rng::with_seed(5);
        let pieces =
            ["{", "}", "(", ")", "\n", "\r\n", "/*", "*/", "//", "#if 1\n", "#else\n", "#endif\n", "#include x\n", "é"];
        for _ in 0..300 {
            let text: String = (0..rng.usize(0..60)).map(|_| pieces[rng.usize(0..pieces.len())]).collect();
            for (start, end, _) in folds(&text) {
                assert!(start < end, "{text:?}");
            }
        }
    }
}
