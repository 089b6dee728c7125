//! Diagnostics, published on open and a short delay after every change: the front end's findings (preprocessor,
//! parser, type checker; `front_end`), inactive `#if` branches as faded hints, and warnings where a light edit's
//! re-render cannot run on the GPU (`gpu`).
//!
//! Never panics on user code: the GPU checks of each shader run under `catch_unwind` (a failure there loses only
//! those warnings), and salsa's cancellation passes through so a newer edit can go ahead.

mod front_end;
mod gpu;
#[cfg(test)]
mod tests;

use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};

use lsp_types::{Diagnostic, Location};
use syntax::FileRange;

use crate::context::FileCtx;

/// The `source` of every diagnostic the server publishes.
const SOURCE: &str = "relit";

pub fn diagnostics(ctx: &FileCtx<'_>) -> Vec<Diagnostic> {
    let macros = front_end::MacroContext::new(ctx);
    let mut out = front_end::front_end(ctx, &macros);
    out.extend(front_end::inactive_code(ctx));
    // Half-parsed code has no stable meaning to generate from; its syntax errors speak first.
    if db::parsed(ctx.db, ctx.file).errors().is_empty() {
        let mut findings = Vec::new();
        for (loc, name) in ctx.shaders() {
            match catch_unwind(AssertUnwindSafe(|| gpu::gpu_findings(ctx, loc))) {
                Ok(found) => findings.extend(found),
                Err(payload) if payload.downcast_ref::<salsa::Cancelled>().is_some() => resume_unwind(payload),
                Err(payload) => {
                    let why = crate::dispatch::panic_message(&*payload);
                    eprintln!("relit lsp: the GPU check of `{name}` failed: {why}");
                }
            }
        }
        out.extend(gpu::warnings(ctx, findings, |range| macros.related(range)));
    }
    out
}

/// The editor location of a range of any file of the database (`None` for a file it does not know).
fn location(ctx: &FileCtx<'_>, range: FileRange) -> Option<Location> {
    let file = ctx.file_of(range.file)?;
    Some(Location { uri: ctx.uri_of(file), range: ctx.lines_of(file).range(range.range) })
}
