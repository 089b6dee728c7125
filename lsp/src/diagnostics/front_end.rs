//! The front end's findings — preprocessor, parser and type checker, as `db::file_diagnostics` collects them —
//! turned into LSP diagnostics of the open file, with related information an editor can jump to: the `#define` of
//! the macro a diagnostic's code came from, and, for a problem inside a header, the header itself (the problem is
//! reported at the `#include` of this file that brings it in, since the editor shows this file's list).
//!
//! Also the preprocessor's inactive `#if` branches, as faded hints (the code is not compiled).

use lsp_types::{Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, DiagnosticTag, NumberOrString};
use preprocess::{Expansion, IncludeRecord, MacroUse};
use rustc_hash::{FxHashMap, FxHashSet};
use syntax::{FileId, FileRange, Severity};

use super::{SOURCE, location};
use crate::context::FileCtx;

/// An error inside a header, with the `#include`s from this file that reach it.
type HeaderProblem<'a> = (&'a syntax::Diagnostic, Vec<&'a IncludeRecord>);

/// Related locations listed for the problems of one header at most (the first problem is the message itself).
const MAX_HEADER_PROBLEMS: usize = 8;

/// Every preprocessor, parser and type-checker diagnostic of the file, in the order the database lists them; the
/// errors of each included header once, at its `#include`.
pub fn front_end(ctx: &FileCtx<'_>, macros: &MacroContext<'_>) -> Vec<Diagnostic> {
    let root = *ctx.file.id(ctx.db);
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    let mut out = Vec::new();
    // Problems in headers, grouped by the `#include` of this file that brings them in (in include order).
    let mut by_include: Vec<(usize, Vec<HeaderProblem<'_>>)> = Vec::new();
    for d in db::file_diagnostics(ctx.db, ctx.file) {
        if d.range.file == root {
            let related = macros.related(d.range);
            out.push(convert(ctx, d, related));
            continue;
        }
        // Warnings of a header are the header's business (open it to see them); errors break this file too.
        if d.severity != Severity::Error {
            continue;
        }
        let Some(chain) = include_chain(expansion, root, d.range.file) else { continue };
        let Some(top) = expansion.includes.iter().position(|r| std::ptr::eq(r, chain[0])) else { continue };
        match by_include.iter_mut().find(|(i, _)| *i == top) {
            Some((_, problems)) => problems.push((d, chain)),
            None => by_include.push((top, vec![(d, chain)])),
        }
    }
    by_include.sort_by_key(|(i, _)| *i);
    for (top, problems) in by_include {
        out.push(header_problems(ctx, &expansion.includes[top], &problems));
    }
    out
}

/// The inactive branches of `#if`/`#ifdef` in this file, as hints with the "unnecessary" tag (editors fade them).
pub fn inactive_code(ctx: &FileCtx<'_>) -> Vec<Diagnostic> {
    let root = *ctx.file.id(ctx.db);
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    let lines = ctx.lines();
    expansion
        .skipped
        .iter()
        .filter(|r| r.file == root)
        // A branch with nothing in it (`#if 0` right before `#endif`) has nothing to fade.
        .filter(|r| ctx.text().get(std::ops::Range::<usize>::from(r.range)).is_some_and(|t| !t.trim().is_empty()))
        .map(|r| Diagnostic {
            range: lines.range(r.range),
            severity: Some(DiagnosticSeverity::HINT),
            code: Some(NumberOrString::String("inactive-code".to_string())),
            source: Some(SOURCE.to_string()),
            message: "inactive: the preprocessor skips this branch with the current defines".to_string(),
            tags: Some(vec![DiagnosticTag::UNNECESSARY]),
            ..Diagnostic::default()
        })
        .collect()
}

fn severity(severity: Severity) -> DiagnosticSeverity {
    match severity {
        Severity::Error => DiagnosticSeverity::ERROR,
        Severity::Warning => DiagnosticSeverity::WARNING,
        Severity::Note => DiagnosticSeverity::INFORMATION,
    }
}

/// The message with the help appended (LSP has no field for it).
fn message(d: &syntax::Diagnostic) -> String {
    match &d.help {
        Some(help) => format!("{}\nhelp: {help}", d.message),
        None => d.message.clone(),
    }
}

/// A diagnostic of this file, its labels and `extra` as related information.
fn convert(ctx: &FileCtx<'_>, d: &syntax::Diagnostic, extra: Vec<(FileRange, String)>) -> Diagnostic {
    let related: Vec<DiagnosticRelatedInformation> = d
        .labels
        .iter()
        .map(|l| (l.range, l.message.clone()))
        .chain(extra)
        .filter_map(|(range, message)| Some(DiagnosticRelatedInformation { location: location(ctx, range)?, message }))
        .collect();
    let tags = (d.code == "obsolete-shader-type").then(|| vec![DiagnosticTag::DEPRECATED]);
    Diagnostic {
        range: ctx.lines().range(d.range.range),
        severity: Some(severity(d.severity)),
        code: Some(NumberOrString::String(d.code.to_string())),
        source: Some(SOURCE.to_string()),
        message: message(d),
        related_information: (!related.is_empty()).then_some(related),
        tags,
        ..Diagnostic::default()
    }
}

/// The `#include` records from this file (first) down to the one that brought in `file`; `None` when `file` is not
/// reached through an include of this preprocessing run.
fn include_chain(expansion: &Expansion, root: FileId, file: FileId) -> Option<Vec<&IncludeRecord>> {
    let mut chain = Vec::new();
    let mut current = file;
    // Includes nest at most 200 deep (the preprocessor's limit); the bound also ends a malformed cycle.
    while current != root && chain.len() <= 256 {
        let record = expansion.includes.iter().find(|r| r.resolved == Some(current) && r.directive.file != current)?;
        chain.push(record);
        current = record.directive.file;
    }
    (current == root).then(|| {
        chain.reverse();
        chain
    })
}

/// One error diagnostic at `include` for the errors found in the headers it brings in: the first one's message,
/// each problem as related information at its place, and the nested `#include`s leading to the first.
fn header_problems(ctx: &FileCtx<'_>, include: &IncludeRecord, problems: &[HeaderProblem<'_>]) -> Diagnostic {
    let (first, chain) = &problems[0];
    let mut message = format!("in included file \"{}\": {}", include.spec, first.message);
    if problems.len() > 1 {
        let more = problems.len() - 1;
        message.push_str(&format!(" (and {more} more error{} there)", if more == 1 { "" } else { "s" }));
    }
    if let Some(help) = &first.help {
        message.push_str(&format!("\nhelp: {help}"));
    }
    let mut related: Vec<(FileRange, String)> = Vec::new();
    for nested in chain.iter().skip(1) {
        related.push((nested.spec_range, format!("which includes \"{}\"", nested.spec)));
    }
    for (d, _) in problems.iter().take(MAX_HEADER_PROBLEMS) {
        related.push((d.range, d.message.clone()));
        related.extend(d.labels.iter().map(|l| (l.range, l.message.clone())));
    }
    let related: Vec<DiagnosticRelatedInformation> = related
        .into_iter()
        .filter_map(|(range, message)| Some(DiagnosticRelatedInformation { location: location(ctx, range)?, message }))
        .collect();
    Diagnostic {
        range: ctx.lines().range(include.spec_range.range),
        severity: Some(DiagnosticSeverity::ERROR),
        code: Some(NumberOrString::String(first.code.to_string())),
        source: Some(SOURCE.to_string()),
        message,
        related_information: (!related.is_empty()).then_some(related),
        ..Diagnostic::default()
    }
}

/// Which macro invocations of this file a range lies in, and which `#define`s made their text.
pub struct MacroContext<'e> {
    expansion: &'e Expansion,
    /// The invocations written in this file (not those inside headers).
    uses: Vec<&'e MacroUse>,
    /// For each invocation with a diagnostic on its whole text, the other macros its expansion ran, built on first
    /// need (it walks every token).
    nested: std::cell::OnceCell<FxHashMap<FileRange, Vec<(smol_str::SmolStr, FileRange)>>>,
}

impl<'e> MacroContext<'e> {
    pub fn new(ctx: &FileCtx<'e>) -> MacroContext<'e> {
        let root = *ctx.file.id(ctx.db);
        let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
        let uses = expansion.macro_uses.iter().filter(|u| u.invocation.file == root).collect();
        MacroContext { expansion, uses, nested: std::cell::OnceCell::new() }
    }

    /// Related locations for a diagnostic at `range`: the `#define` of the innermost macro invocation around it
    /// (the whole invocation: its expansion is at fault; inside it: an argument), then the definitions of the
    /// macros that expansion used in turn.
    pub fn related(&self, range: FileRange) -> Vec<(FileRange, String)> {
        let Some(using) = self
            .uses
            .iter()
            .filter(|u| u.invocation.file == range.file && u.invocation.range.contains_range(range.range))
            .min_by_key(|u| u.invocation.range.len())
        else {
            return Vec::new();
        };
        let Some(def) = self.expansion.macros.get(using.macro_index) else { return Vec::new() };
        let mut out = Vec::new();
        let whole = using.invocation.range == range.range;
        if !def.from_config && !def.name_range.range.is_empty() {
            let what = if whole { "in the expansion of macro" } else { "in an argument of macro" };
            out.push((def.name_range, format!("{what} `{}`, defined here", def.name)));
        }
        if whole {
            let nested = self.nested.get_or_init(|| nested_macros(self.expansion));
            let mut seen: FxHashSet<&str> = FxHashSet::default();
            seen.insert(def.name.as_str());
            for (name, definition) in nested.get(&using.invocation).into_iter().flatten() {
                if seen.insert(name.as_str()) && !definition.range.is_empty() && out.len() < 5 {
                    out.push((*definition, format!("which expands macro `{name}`, defined here")));
                }
            }
        }
        out
    }
}

/// For each outermost invocation, the macros whose bodies produced tokens of its expansion, in order.
fn nested_macros(expansion: &Expansion) -> FxHashMap<FileRange, Vec<(smol_str::SmolStr, FileRange)>> {
    let mut out: FxHashMap<FileRange, Vec<(smol_str::SmolStr, FileRange)>> = FxHashMap::default();
    let mut last: Option<*const preprocess::ExpansionInfo> = None;
    for token in &expansion.tokens {
        let Some(info) = &token.origin.expansion else { continue };
        // Tokens of one expansion share their info: look at each once.
        if last == Some(std::sync::Arc::as_ptr(info)) {
            continue;
        }
        last = Some(std::sync::Arc::as_ptr(info));
        let list = out.entry(info.invocation).or_default();
        if !list.iter().any(|(name, _)| *name == info.macro_name) {
            list.push((info.macro_name.clone(), info.definition));
        }
    }
    out
}
