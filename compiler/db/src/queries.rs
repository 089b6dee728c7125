//! The tracked queries, one per phase: preprocess → parse → item tree → per-shader source → lower → check.
//!
//! The per-shader firewall: `shader_source` is a position-free projection (the shader's green node and the file's
//! function definitions, which are all it can call). Editing another shader in the same file, or moving text around,
//! leaves it equal, so salsa backdates it and that shader's lowering and checking do not re-run. Positions live apart,
//! in `shader_offsets`.

use std::path::PathBuf;
use std::sync::Arc;

use rowan::{GreenNode, NodeOrToken};
use rustc_hash::FxHashMap;
use syntax::{SyntaxKind, SyntaxNode, TextRange, TextSize, ast::AstNode};

use crate::inputs::{SourceFile, Workspace};
use crate::resolver::DbResolver;

/// The preprocessed token stream of a file, plus the header paths it looked for and did not find (the driver loads
/// those that exist on disk and asks again).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Preprocessed {
    pub expansion: preprocess::Expansion,
    pub missing: Vec<PathBuf>,
}

#[salsa::tracked(returns(ref))]
pub fn path_index(db: &dyn salsa::Database, workspace: Workspace) -> FxHashMap<PathBuf, SourceFile> {
    workspace.files(db).iter().map(|&file| (file.path(db).clone(), file)).collect()
}

#[salsa::tracked(returns(ref))]
pub fn preprocessed(db: &dyn salsa::Database, file: SourceFile) -> Preprocessed {
    let workspace = Workspace::get(db);
    let mut resolver = DbResolver { db, workspace, missing: Vec::new() };
    let expansion = preprocess::preprocess(*file.id(db), &file.text(db).text, workspace.config(db), &mut resolver);
    Preprocessed { expansion, missing: resolver.missing }
}

/// The parse of the preprocessed tokens: what every semantic phase reads.
#[salsa::tracked(returns(ref))]
pub fn parsed(db: &dyn salsa::Database, file: SourceFile) -> syntax::Parse {
    let expansion = &preprocessed(db, file).expansion;
    syntax::parse_tokens(expansion.tokens.iter().map(|t| (t.kind, t.text.as_str())))
}

/// The lossless parse of the file as written (directives as trivia): for `relit parse --tree` and the editor.
#[salsa::tracked(returns(ref))]
pub fn file_syntax(db: &dyn salsa::Database, file: SourceFile) -> syntax::Parse {
    syntax::parse_file(&file.text(db).text)
}

/// The position-free summary of a file's shaders and functions.
#[salsa::tracked(returns(ref))]
pub fn file_item_tree(db: &dyn salsa::Database, file: SourceFile) -> hir::ItemTree {
    hir::item_tree(&parsed(db, file).tree())
}

/// One shader of a file, by its index in the file's item tree.
#[salsa::interned(debug)]
pub struct ShaderLoc {
    pub file: SourceFile,
    pub index: u32,
}

/// The shaders a file defines.
#[salsa::tracked(returns(ref))]
pub fn shaders(db: &dyn salsa::Database, file: SourceFile) -> Vec<ShaderLoc<'_>> {
    let count = file_item_tree(db, file).shaders.len();
    (0..count as u32).map(|index| ShaderLoc::new(db, file, index)).collect()
}

/// The syntax one shader depends on, without positions: a synthetic file of the shader and the function definitions
/// of its file (in source order).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct ShaderSource {
    pub green: GreenNode,
}

impl ShaderSource {
    pub fn tree(&self) -> syntax::ast::SourceFile {
        syntax::ast::SourceFile::cast(SyntaxNode::new_root(self.green.clone())).expect("a SOURCE_FILE root")
    }
}

/// Where each piece of a `ShaderSource` sits in the parsed text: `(start in synthetic tree, start in parsed text, len)`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct ShaderOffsets {
    pub pieces: Vec<(TextSize, TextSize, TextSize)>,
}

impl ShaderOffsets {
    /// Maps a range of the synthetic tree to the parsed text.
    pub fn to_parsed(&self, range: TextRange) -> TextRange {
        // Pieces are sorted by their synthetic start (one per function of the file: binary search).
        let after = self.pieces.partition_point(|(synthetic, _, _)| *synthetic <= range.start());
        let piece = after.checked_sub(1).map(|i| &self.pieces[i]);
        match piece {
            Some(&(synthetic, parsed, len)) => {
                let start = parsed + (range.start() - synthetic);
                let end = (parsed + len).min(start + range.len());
                TextRange::new(start, end.max(start))
            }
            None => range,
        }
    }
}

/// The top-level items a shader's source keeps: the `index`-th shader definition and every function definition.
fn shader_pieces(parse: &syntax::Parse, index: u32) -> Vec<SyntaxNode> {
    let mut shader_no = 0u32;
    let mut pieces = Vec::new();
    for item in parse.syntax().children() {
        match item.kind() {
            SyntaxKind::FUNCTION_DEF => pieces.push(item),
            SyntaxKind::SHADER_DEF | SyntaxKind::CLASS_DEF => {
                if shader_no == index {
                    pieces.push(item);
                }
                shader_no += 1;
            }
            _ => {}
        }
    }
    pieces
}

#[salsa::tracked(returns(ref))]
pub fn shader_source<'db>(db: &'db dyn salsa::Database, loc: ShaderLoc<'db>) -> ShaderSource {
    let parse = parsed(db, *loc.file(db));
    let children: Vec<_> = shader_pieces(parse, *loc.index(db))
        .into_iter()
        .map(|node| NodeOrToken::Node(node.green().to_owned()))
        .collect();
    ShaderSource { green: GreenNode::new(SyntaxKind::SOURCE_FILE.into(), children) }
}

#[salsa::tracked(returns(ref))]
pub fn shader_offsets<'db>(db: &'db dyn salsa::Database, loc: ShaderLoc<'db>) -> ShaderOffsets {
    let parse = parsed(db, *loc.file(db));
    let mut synthetic = TextSize::from(0);
    let pieces = shader_pieces(parse, *loc.index(db))
        .into_iter()
        .map(|node| {
            let range = node.text_range();
            let piece = (synthetic, range.start(), range.len());
            synthetic += range.len();
            piece
        })
        .collect();
    ShaderOffsets { pieces }
}

#[salsa::tracked(returns(ref))]
pub fn lower_shader<'db>(db: &'db dyn salsa::Database, loc: ShaderLoc<'db>) -> Arc<hir::LoweredShader> {
    let source = shader_source(db, loc);
    // The synthetic file holds exactly one shader.
    Arc::new(hir::lower_shader(&source.tree(), 0))
}

#[salsa::tracked(returns(ref))]
pub fn check_shader<'db>(db: &'db dyn salsa::Database, loc: ShaderLoc<'db>) -> Arc<hir::TypedShader> {
    Arc::new(hir::check_shader(lower_shader(db, loc)))
}

/// Line starts of a file, for rendering positions.
#[salsa::tracked(returns(ref))]
pub fn line_index(db: &dyn salsa::Database, file: SourceFile) -> syntax::LineIndex {
    syntax::LineIndex::new(&file.text(db).text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_ranges_map_into_their_piece_and_clamp_at_its_end() {
        let at = |n: u32| TextSize::from(n);
        let offsets =
            ShaderOffsets { pieces: vec![(at(0), at(10), at(5)), (at(5), at(40), at(20)), (at(25), at(90), at(3))] };
        let cases = [
            ((0, 2), (10, 12)),
            ((4, 3), (14, 15)),
            ((5, 0), (40, 40)),
            ((7, 30), (42, 60)),
            ((25, 3), (90, 93)),
            ((27, 9), (92, 93)),
        ];
        for ((start, len), (from, to)) in cases {
            let range = TextRange::at(at(start), at(len));
            assert_eq!(offsets.to_parsed(range), TextRange::new(at(from), at(to)), "{range:?}");
        }
    }
}
