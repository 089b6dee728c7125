//! relit's language server (`relit lsp`): shader writers see which code is recomputed per light edit (dynamic),
//! which values come from the deep framebuffer (cached), why, and at what cost; a code lens makes a parameter
//! editable or fixed and the regions change at once.
//!
//! The only crate that knows LSP types. It is served by the compiler's salsa database (`db::RootDatabase`), the
//! same the CLI uses: the main loop (`server`) owns it and applies edits; requests run on worker threads over a
//! clone of it, which salsa cancels when an edit arrives (`dispatch`). Each feature is a pure function of a
//! `FileCtx` (`context`) in a module of its own.

mod capabilities;
mod code_lens;
mod commands;
mod completion;
mod config;
mod context;
pub mod convert;
mod diagnostics;
mod dispatch;
mod folding;
mod hover;
mod inlay_hints;
mod navigation;
mod semantic_tokens;
mod server;
mod symbols;
#[cfg(test)]
mod test_support;

pub use server::{run, run_stdio};
