//! Diagnostics (placeholder).

use crate::context::FileCtx;

pub fn diagnostics(_ctx: &FileCtx<'_>) -> Vec<lsp_types::Diagnostic> {
    Vec::new()
}
