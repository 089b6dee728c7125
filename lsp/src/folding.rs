//! Folding ranges (placeholder).

use lsp_types::FoldingRange;

use crate::context::FileCtx;

pub fn folding_ranges(_ctx: &FileCtx<'_>) -> Vec<FoldingRange> {
    Vec::new()
}
