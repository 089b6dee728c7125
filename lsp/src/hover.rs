//! Hover (placeholder).

use lsp_types::{Hover, Position};

use crate::context::FileCtx;

pub fn hover(_ctx: &FileCtx<'_>, _position: Position) -> Option<Hover> {
    None
}
