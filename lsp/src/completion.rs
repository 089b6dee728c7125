//! Completion and signature help (placeholder).

use lsp_types::{CompletionItem, Position, SignatureHelp};

use crate::context::FileCtx;

pub fn completion(_ctx: &FileCtx<'_>, _position: Position) -> Vec<CompletionItem> {
    Vec::new()
}

pub fn signature_help(_ctx: &FileCtx<'_>, _position: Position) -> Option<SignatureHelp> {
    None
}
