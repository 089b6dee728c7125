//! Go to definition and find references for variables (locals, parameters, formals), user functions, macros and
//! `#include` targets, across the headers the database has loaded.
//!
//! The compiler's own resolution answers first (`index`: the HIR of every shader that sees the file, plus the
//! preprocessor's macro and include records); where it has nothing at the cursor — a function no shader calls, a
//! header opened on its own — a resolution over the file as written answers (`syntactic`). Globals and built-ins
//! have no definition to go to; their references are every use by name.

mod index;
pub(crate) mod syntactic;

use lsp_types::{Location, Position, Range};
use rustc_hash::FxHashSet;
use syntax::{FileId, FileRange, TextSize};

use crate::context::FileCtx;
use index::{Index, Symbol};

pub fn definition(ctx: &FileCtx<'_>, position: Position) -> Vec<Location> {
    let offset = ctx.lines().offset(position);
    if let Some(header) = include_at(ctx, offset) {
        return header_location(ctx, header).into_iter().collect();
    }
    let index = Index::build(ctx);
    let Some(found) = index.at(*ctx.file.id(ctx.db), offset) else { return syntactic::definition(ctx, offset) };
    match &found.symbol {
        Symbol::Header(header) => header_location(ctx, *header).into_iter().collect(),
        symbol => locations(ctx, index.of(symbol).filter(|o| o.declaration).map(|o| o.range)),
    }
}

pub fn references(ctx: &FileCtx<'_>, position: Position, include_declaration: bool) -> Vec<Location> {
    let offset = ctx.lines().offset(position);
    let index = Index::build(ctx);
    let symbol = match include_at(ctx, offset) {
        Some(header) => Symbol::Header(header),
        None => match index.at(*ctx.file.id(ctx.db), offset) {
            Some(found) => found.symbol.clone(),
            None => return syntactic::references(ctx, offset, include_declaration),
        },
    };
    let mut out = locations(ctx, index.of(&symbol).filter(|o| include_declaration || !o.declaration).map(|o| o.range));
    if let Symbol::Header(header) = symbol
        && include_declaration
    {
        out.extend(header_location(ctx, header));
    }
    out
}

/// The header an `#include` line of this file loads, when `offset` is on that line.
fn include_at(ctx: &FileCtx<'_>, offset: TextSize) -> Option<FileId> {
    let id = *ctx.file.id(ctx.db);
    let includes = &db::preprocessed(ctx.db, ctx.file).expansion.includes;
    includes
        .iter()
        .find(|include| include.directive.file == id && include.directive.range.contains_inclusive(offset))
        .and_then(|include| include.resolved)
}

/// The start of a header.
fn header_location(ctx: &FileCtx<'_>, header: FileId) -> Option<Location> {
    let file = ctx.file_of(header)?;
    Some(Location { uri: ctx.uri_of(file), range: Range::default() })
}

/// Locations of user-text ranges, deduplicated, in file then text order.
fn locations(ctx: &FileCtx<'_>, ranges: impl Iterator<Item = FileRange>) -> Vec<Location> {
    let mut ranges: Vec<FileRange> = ranges.collect::<FxHashSet<_>>().into_iter().collect();
    // This file first, then the others by id.
    let own = *ctx.file.id(ctx.db);
    ranges.sort_by_key(|r| (r.file != own, r.file, r.range.start(), r.range.end()));
    ranges
        .into_iter()
        .filter_map(|r| {
            let file = ctx.file_of(r.file)?;
            Some(Location { uri: ctx.uri_of(file), range: ctx.lines_of(file).range(r.range) })
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod tests;
