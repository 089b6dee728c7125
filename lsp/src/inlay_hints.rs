//! Inlay hints (placeholder).

use lsp_types::{InlayHint, Range};

use crate::context::FileCtx;

pub fn inlay_hints(_ctx: &FileCtx<'_>, _range: Range) -> Vec<InlayHint> {
    Vec::new()
}
