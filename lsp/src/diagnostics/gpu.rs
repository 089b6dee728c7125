//! Warnings where a light edit's re-render cannot run on the GPU. The re-render engine (`runtime/rerender`,
//! `gpu_backend.rs`) generates one WGSL module per material from the surface's **re-render program** (the
//! specializer's dynamic part) and the material's lights; a module the WGSL back end refuses renders on the CPU.
//! These diagnostics ask the same back end the same question, so they say exactly what the engine will do:
//!
//! - a surface: `db::shader_specialization`, the re-render program compiled as the engine compiles it, then
//!   `wgsl::generate` with probe lights (one of no category, one of every category the shader names, so every
//!   `illuminance` body is generated). The refusals name constructs of the re-render program, whose text the user
//!   never wrote; they are placed in the original by asking the back end about the original shader too and
//!   matching the reasons (a dynamic construct first: the re-render keeps the dynamic code);
//! - a light: it runs whole on the GPU with every material it lights, so `wgsl::generate` over it, as it is.
//!
//! The verdict is a query (`gpu_verdict`) over position-free data, so it re-runs only when the shader's checked
//! HIR or its analysis changes; placing it in the text is cheap. A surface the specializer refuses gets one
//! warning at its name (a deep-framebuffer render stops there).

use std::sync::OnceLock;

use db::{AnalysisRequest, ShaderLoc};
use hir::{Expr, Literal, ShaderKind, TypedShader};
use lsp_types::{Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, NumberOrString};
use smol_str::SmolStr;
use syntax::{FileRange, Severity, TextRange, TextSize};
use wgsl::At;

use super::{SOURCE, location};
use crate::context::FileCtx;

/// What the GPU re-render makes of a shader.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Verdict {
    /// Not a surface or light shader, or one with errors (the errors speak for it).
    NotApplicable,
    /// The WGSL back end generates (and naga validates) its module.
    Runs,
    /// The specializer does not handle the surface: no re-render program at all.
    NotSpecializable(String),
    /// The back end refuses these constructs: the re-render falls back to the CPU.
    Refused(Vec<Refusal>),
}

/// One construct the back end refuses.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refusal {
    pub place: Place,
    pub reason: String,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Place {
    /// In the shader as the user wrote it (its checked HIR).
    Original(At),
    /// Only in the re-render program, with no counterpart found in the original: its line's text.
    Rerender(String),
}

/// Whether the engine generates `texture()` lookups (`RELIT_GPU_TEXTURES=0` turns them off), read once.
fn texture_lookups() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(wgsl::Options::texture_lookups_from_env)
}

fn has_errors(typed: &TypedShader) -> bool {
    typed.diagnostics.iter().any(|d| d.severity == Severity::Error || d.code == "rsl2-unsupported")
}

/// The GPU verdict on the shader of `request` (a context-sensitive request with the shader's current seeds).
#[salsa::tracked(returns(ref))]
pub fn gpu_verdict<'db>(db: &'db dyn salsa::Database, request: AnalysisRequest<'db>) -> Verdict {
    let loc = *request.loc(db);
    let typed = db::check_shader(db, loc);
    if has_errors(typed) {
        return Verdict::NotApplicable;
    }
    let options = wgsl::Options { texture_lookups: texture_lookups(), ..wgsl::Options::default() };
    match typed.body.shader.kind {
        ShaderKind::Surface => surface_verdict(db, request, typed, &options),
        ShaderKind::Light => {
            let Some(probe) = compile_probe(PROBE_SURFACE) else { return Verdict::NotApplicable };
            match wgsl::generate(&probe, &[&**typed], &options) {
                Ok(_) => Verdict::Runs,
                Err(problems) => Verdict::Refused(
                    problems
                        .into_iter()
                        .filter(|u| u.shader == typed.body.shader.name)
                        .map(|u| Refusal { place: Place::Original(u.at), reason: u.reason })
                        .collect(),
                ),
            }
        }
        _ => Verdict::NotApplicable,
    }
}

fn surface_verdict<'db>(
    db: &'db dyn salsa::Database,
    request: AnalysisRequest<'db>,
    typed: &TypedShader,
    options: &wgsl::Options,
) -> Verdict {
    let spec = match db::shader_specialization(db, request) {
        Ok(spec) => spec,
        Err(e) => return Verdict::NotSpecializable(e.clone()),
    };
    // As the engine compiles it (`runtime/rerender`: the text through the front end, no headers).
    let parse = syntax::parse_file(&spec.rerender);
    let tree = parse.tree();
    let Some(index) = hir::item_tree(&tree).shaders.iter().position(|s| s.name == spec.rerender_name) else {
        return Verdict::NotApplicable;
    };
    let lowered = hir::lower_shader(&tree, index);
    let rerender = hir::check_shader(&lowered);
    if !parse.errors().is_empty() || has_errors(&rerender) {
        // The specializer's output always compiles (its tests check it); if not, that is no user problem.
        return Verdict::NotApplicable;
    }
    let probes = probe_lights(typed);
    let lights: Vec<&TypedShader> = probes.iter().collect();
    let refused = match wgsl::generate(&rerender, &lights, options) {
        Ok(_) => return Verdict::Runs,
        Err(problems) => problems,
    };
    let name = &rerender.body.shader.name;
    let refused: Vec<(Option<String>, String)> = refused
        .into_iter()
        .filter(|u| u.shader == *name)
        .map(|u| (rerender_line(&spec.rerender, &lowered.source_map, &rerender, u.at), u.reason))
        .collect();
    // The same question about the original, for places in the text the user wrote.
    let original = match wgsl::generate(typed, &lights, options) {
        Ok(_) => Vec::new(),
        Err(problems) => problems.into_iter().filter(|u| u.shader == typed.body.shader.name).collect(),
    };
    let analysis = db::shader_analysis(db, request);
    Verdict::Refused(place(refused, original, |at| rank(analysis, at)))
}

/// Which of the original's refusals are likelier the re-render's: dynamic expressions (the re-render keeps
/// them), statements, static expressions (usually cached, but recomputed in a few cases), the whole shader.
fn rank(analysis: &analysis::Analysis, at: At) -> u8 {
    match at {
        At::Expr(e) if analysis.is_dynamic(e) => 0,
        At::Stmt(_) => 1,
        At::Expr(_) => 2,
        At::Shader => 3,
    }
}

/// Matches each refusal of the re-render program to one of the original with the same reason (best rank first).
/// A function cloned per call path is refused once per clone: a reason whose originals are all taken is already
/// reported. A refusal with no counterpart keeps its re-render line.
fn place(
    refused: Vec<(Option<String>, String)>,
    original: Vec<wgsl::Unsupported>,
    rank: impl Fn(At) -> u8,
) -> Vec<Refusal> {
    let mut candidates: Vec<(u8, usize, &wgsl::Unsupported)> =
        original.iter().enumerate().map(|(i, u)| (rank(u.at), i, u)).collect();
    candidates.sort_by_key(|(r, i, _)| (*r, *i));
    let mut taken = vec![false; candidates.len()];
    let mut out = Vec::new();
    for (line, reason) in refused {
        let free = candidates.iter().enumerate().find(|(k, (_, _, u))| !taken[*k] && u.reason == reason);
        if let Some((k, (_, _, u))) = free {
            taken[k] = true;
            out.push(Refusal { place: Place::Original(u.at), reason });
        } else if candidates.iter().any(|(_, _, u)| u.reason == reason) {
            continue;
        } else {
            out.push(Refusal { place: Place::Rerender(line.unwrap_or_default()), reason });
        }
    }
    out
}

/// The trimmed text of the re-render program's line at `at`.
fn rerender_line(text: &str, map: &hir::BodySourceMap, typed: &TypedShader, at: At) -> Option<String> {
    let range = match at {
        At::Expr(e) => map.expr_range(&typed.body, e),
        At::Stmt(s) => map.stmt_range(s),
        At::Shader => return None,
    };
    let start = usize::from(range.start()).min(text.len());
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    Some(text[line_start..line_end].trim().to_string())
}

/// A surface for asking about a light: lights are generated whatever the surface does.
const PROBE_SURFACE: &str = "surface __relit_gpu_probe() { illuminance(P) { Ci += Cl; } }";

fn compile_probe(text: &str) -> Option<TypedShader> {
    let parse = syntax::parse_file(text);
    let typed = hir::check_shader(&hir::lower_shader(&parse.tree(), 0));
    (!has_errors(&typed)).then_some(typed)
}

/// Two lights that between them match every `illuminance` of `surface`: one with no category (matching no
/// category and every `"-name"`), one in every category a string of the shader names (matching every `"name"`).
/// The back end generates an `illuminance` body only when a light matches.
fn probe_lights(surface: &TypedShader) -> Vec<TypedShader> {
    let mut categories: Vec<&str> = Vec::new();
    for (_, e) in surface.body.exprs.iter() {
        if let Expr::Literal(Literal::String(s)) = e {
            for name in s.split(',').map(|n| n.trim().trim_start_matches('-')) {
                let plain = !name.is_empty() && name.bytes().all(|b| b.is_ascii_alphanumeric() || b"_.:".contains(&b));
                if plain && !categories.contains(&name) {
                    categories.push(name);
                }
            }
        }
    }
    let body = "{ illuminate(P) { Cl = 1; } }";
    let mut texts = vec![format!("light __relit_gpu_probe() {body}")];
    if !categories.is_empty() {
        texts.push(format!("light __relit_gpu_probe_all(string __category = \"{}\") {body}", categories.join(",")));
    }
    texts.iter().filter_map(|t| compile_probe(t)).collect()
}

/// One warning to publish, before warnings of several shaders about the same construct are merged.
pub struct Finding {
    pub at: FileRange,
    pub code: &'static str,
    /// The shader it is about, and whether a light (whose refusals stop every material it lights).
    pub shader: SmolStr,
    pub light: bool,
    pub reason: String,
    /// Further lines: why the re-render runs it, or the re-render program's line.
    pub notes: Vec<String>,
    pub related: Vec<(FileRange, String)>,
}

/// The findings for one shader of the file (nothing for a shader the back end runs, or one with errors), in
/// source order.
pub fn gpu_findings(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>) -> Vec<Finding> {
    let db = ctx.db;
    let typed = db::check_shader(db, loc);
    if has_errors(typed) || !matches!(typed.body.shader.kind, ShaderKind::Surface | ShaderKind::Light) {
        return Vec::new();
    }
    let request = db.analysis_request(loc, true);
    let lowered = db::lower_shader(db, loc);
    let shader = typed.body.shader.name.clone();
    let light = typed.body.shader.kind == ShaderKind::Light;
    let shader_at = ctx.user_range(loc, lowered.source_map.shader);
    let finding = |at: FileRange, code: &'static str, reason: String| Finding {
        at,
        code,
        shader: shader.clone(),
        light,
        reason,
        notes: Vec::new(),
        related: Vec::new(),
    };
    let refusals = match gpu_verdict(db, request) {
        Verdict::NotApplicable | Verdict::Runs => return Vec::new(),
        Verdict::NotSpecializable(reason) => return vec![finding(shader_at, "not-specializable", reason.clone())],
        Verdict::Refused(refusals) => refusals,
    };
    let analysis = db::shader_analysis(db, request);
    let mut out = Vec::new();
    for refusal in refusals {
        let mut f = finding(shader_at, "gpu-fallback", refusal.reason.clone());
        match &refusal.place {
            Place::Original(at) => {
                if !light
                    && let At::Expr(e) = at
                    && let Some(witness) = analysis.witnesses.get(*e)
                {
                    // "dynamic because …": why the re-render keeps it.
                    f.notes.push(format!("the re-render runs it: it is {}", witness.explain(&typed.body)));
                }
                let range = match *at {
                    At::Expr(e) => lowered.source_map.expr_range(&typed.body, e),
                    At::Stmt(s) => first_line(ctx, loc, lowered.source_map.stmt_range(s)),
                    At::Shader => lowered.source_map.shader,
                };
                f.at = ctx.user_range(loc, range);
            }
            Place::Rerender(line) if !line.is_empty() => f.notes.push(format!("in the re-render program: `{line}`")),
            Place::Rerender(_) => {}
        }
        // A construct inside a header's function: reported at the shader, pointing there.
        if f.at.file != *ctx.file.id(db) {
            f.related.push((f.at, "the construct is here".to_string()));
            f.at = shader_at;
        }
        out.push(f);
    }
    out.sort_by_key(|f| f.at.range.start());
    out
}

/// A statement's range cut at the end of its first line (a refused loop would underline all of it).
fn first_line(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>, range: TextRange) -> TextRange {
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    let offsets = db::shader_offsets(ctx.db, loc);
    let parsed = offsets.to_parsed(range);
    let text = expansion.text();
    let start = usize::from(parsed.start()).min(text.len());
    let end = usize::from(parsed.end()).min(text.len()).max(start);
    let cut = text[start..end].find('\n').map_or(end, |i| start + i);
    TextRange::new(range.start(), range.start() + TextSize::from((cut - start) as u32))
}

/// The findings as warnings; one construct refused for several shaders of the file (a function they share) is one
/// warning naming them all. `related` adds locations to a range (the `#define` of a macro it lies in).
pub fn warnings(
    ctx: &FileCtx<'_>,
    findings: Vec<Finding>,
    related: impl Fn(FileRange) -> Vec<(FileRange, String)>,
) -> Vec<Diagnostic> {
    let mut merged: Vec<(Finding, Vec<SmolStr>)> = Vec::new();
    for f in findings {
        let same = merged.iter_mut().find(|(g, _)| {
            g.at == f.at && g.code == f.code && g.reason == f.reason && g.light == f.light && g.notes == f.notes
        });
        match same {
            Some((_, shaders)) => shaders.push(f.shader.clone()),
            None => {
                let shader = f.shader.clone();
                merged.push((f, vec![shader]));
            }
        }
    }
    merged.sort_by_key(|(f, _)| f.at.range.start());
    merged
        .into_iter()
        .map(|(f, shaders)| {
            let names = shaders.iter().map(|s| format!("`{s}`")).collect::<Vec<_>>().join(", ");
            let mut message = match (f.code, f.light) {
                ("not-specializable", _) => format!(
                    "{names} cannot be re-rendered: the specializer does not handle it: {}\nhelp: light edits of \
                     this surface need full renders (a deep-framebuffer render stops at it)",
                    f.reason
                ),
                (_, true) => format!("materials lit by {names} re-render on the CPU, not the GPU: {}", f.reason),
                (_, false) if shaders.len() > 1 => {
                    format!("{names} re-render on the CPU, not the GPU: {}", f.reason)
                }
                (_, false) => format!("{names} re-renders on the CPU, not the GPU: {}", f.reason),
            };
            for note in &f.notes {
                message.push_str(&format!("\n({note})"));
            }
            let related: Vec<DiagnosticRelatedInformation> = f
                .related
                .iter()
                .cloned()
                .chain(related(f.at))
                .filter_map(|(range, message)| {
                    Some(DiagnosticRelatedInformation { location: location(ctx, range)?, message })
                })
                .collect();
            Diagnostic {
                range: ctx.lines().range(f.at.range),
                severity: Some(DiagnosticSeverity::WARNING),
                code: Some(NumberOrString::String(f.code.to_string())),
                source: Some(SOURCE.to_string()),
                message,
                related_information: (!related.is_empty()).then_some(related),
                ..Diagnostic::default()
            }
        })
        .collect()
}
