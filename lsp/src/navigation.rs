//! Go to definition and find references (placeholder).

use lsp_types::{Location, Position};

use crate::context::FileCtx;

pub fn definition(_ctx: &FileCtx<'_>, _position: Position) -> Vec<Location> {
    Vec::new()
}

pub fn references(_ctx: &FileCtx<'_>, _position: Position, _include_declaration: bool) -> Vec<Location> {
    Vec::new()
}
