//! Document symbols (placeholder).

use lsp_types::DocumentSymbol;

use crate::context::FileCtx;

pub fn document_symbols(_ctx: &FileCtx<'_>) -> Vec<DocumentSymbol> {
    Vec::new()
}
