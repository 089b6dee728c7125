//! Semantic tokens (placeholder until the tokens module lands).

use lsp_types::{Range, SemanticToken, SemanticTokensEdit, SemanticTokensLegend};

use crate::context::FileCtx;

pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend { token_types: Vec::new(), token_modifiers: Vec::new() }
}

pub fn full(_ctx: &FileCtx<'_>) -> Vec<SemanticToken> {
    Vec::new()
}

pub fn range(ctx: &FileCtx<'_>, _range: Range) -> Vec<SemanticToken> {
    full(ctx)
}

pub fn delta(_old: &[SemanticToken], _new: &[SemanticToken]) -> Vec<SemanticTokensEdit> {
    Vec::new()
}
