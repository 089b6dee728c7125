//! Inlay hints at the cache points of surface shaders: after each static value the dynamic code reads, the slot
//! the precompute pass stores it in (`slot 4`), or `recomputed` when the re-render computes it again instead; the
//! tooltip names the deep-framebuffer channels and the type.
//!
//! The hints follow the specializer (`db::shader_specialization`) and the analysis' cache points; a function shared
//! by several shaders gets the hints of the first one (in source order) that caches something there.

use lsp_types::{InlayHint, InlayHintLabel, InlayHintTooltip, MarkupContent, MarkupKind, Range};
use rustc_hash::{FxHashMap, FxHashSet};
use syntax::TextRange;

use crate::context::FileCtx;
use crate::hover::locate::shader_defs;
use crate::hover::slots::cache_layout;
use crate::hover::snippet;

pub fn inlay_hints(ctx: &FileCtx<'_>, range: Range) -> Vec<InlayHint> {
    let lines = ctx.lines();
    let wanted = lines.text_range(range);
    let file_id = *ctx.file.id(ctx.db);
    let defs = shader_defs(ctx);
    // Ranges outside every shader definition (function bodies) already hinted by an earlier shader.
    let mut claimed: FxHashSet<TextRange> = FxHashSet::default();
    let mut hints = Vec::new();
    for def in &defs {
        let loc = def.loc;
        let typed = db::check_shader(ctx.db, loc);
        if typed.body.shader.kind != hir::ShaderKind::Surface {
            continue;
        }
        let request = ctx.db.analysis_request(loc, true);
        let analysis = db::shader_analysis(ctx.db, request);
        let layout = cache_layout(ctx, loc);
        let points: FxHashSet<hir::ExprId> = analysis.cache_points.iter().map(|c| c.expr).collect();
        // The cache points (and any other expression a slot holds) of this file, one hint per user range.
        let mut by_range: FxHashMap<TextRange, Vec<hir::ExprId>> = FxHashMap::default();
        let mut order = Vec::new();
        for e in db::annotated_exprs(ctx.db, request) {
            let range = e.range.range;
            if e.range.file != file_id || !wanted.contains_range(TextRange::empty(range.end())) {
                continue;
            }
            let slotted =
                layout.as_ref().is_ok_and(|l| l.slots_of(&typed.body, e.expr).iter().any(|s| s.global.is_none()));
            if !(points.contains(&e.expr) || slotted) {
                continue;
            }
            let entry = by_range.entry(range).or_default();
            if entry.is_empty() {
                order.push(range);
            }
            entry.push(e.expr);
        }
        for range in order {
            if !def.contains(range) && !claimed.insert(range) {
                continue;
            }
            let exprs = &by_range[&range];
            let mut indices: Vec<usize> = Vec::new();
            let mut lines_of_tooltip = Vec::new();
            let text = snippet(ctx.text(), range);
            match &layout {
                Ok(layout) => {
                    for &e in exprs {
                        for slot in layout.slots_of(&typed.body, e) {
                            // A global's slot holds the value a cache point reads, not any read of the global.
                            if (slot.global.is_none() || points.contains(&e)) && !indices.contains(&slot.index) {
                                indices.push(slot.index);
                                lines_of_tooltip.push(format!("`{text}` is stored in {}", slot.describe()));
                            }
                        }
                    }
                    if indices.is_empty() {
                        let (ty, _) = typed.inference.type_of(exprs[0]);
                        lines_of_tooltip.push(format!(
                            "`{text}` ({ty}) is a cache point the re-render recomputes instead of reading it from \
                             the deep framebuffer"
                        ));
                    }
                }
                Err(reason) => lines_of_tooltip.push(format!("`{text}` is a cache point of the analysis; {reason}")),
            }
            if !def.contains(range) {
                lines_of_tooltip.push(format!("(as called from `{}`)", typed.body.shader.name));
            }
            indices.sort_unstable();
            let label = match (indices.as_slice(), &layout) {
                (_, Err(_)) => "cache point".to_string(),
                ([], Ok(_)) => "recomputed".to_string(),
                ([one], Ok(_)) => format!("slot {one}"),
                (many, Ok(_)) => {
                    format!("slots {}", many.iter().map(ToString::to_string).collect::<Vec<_>>().join(", "))
                }
            };
            hints.push(InlayHint {
                position: lines.position(range.end()),
                label: InlayHintLabel::String(label),
                kind: None,
                text_edits: None,
                tooltip: Some(InlayHintTooltip::MarkupContent(MarkupContent {
                    kind: MarkupKind::Markdown,
                    value: lines_of_tooltip.join("\n\n"),
                })),
                padding_left: Some(true),
                padding_right: None,
                data: None,
            });
        }
    }
    hints.sort_by_key(|h| (h.position.line, h.position.character));
    hints
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convert::{PositionEncoding, uri_from_path};
    use lsp_types::Position;

    fn hints_of(text: &str) -> Vec<InlayHint> {
        let mut db = db::RootDatabase::default();
        let path = std::path::Path::new("/t/x.sl");
        let file = db.set_file(path, text.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
        let whole = Range { start: Position::new(0, 0), end: Position::new(u32::MAX, 0) };
        inlay_hints(&ctx, whole)
    }

    const SURFACE: &str = "surface s(float Kd = .5; float Ks = .5) {\n    normal Nf = faceforward(normalize(N), I);\n    Ci = Cs * Kd * diffuse(Nf) + Ks * specular(Nf, -normalize(I), .1);\n    Oi = Os;\n}\n";

    #[test]
    fn one_hint_per_cache_point() {
        let mut db = db::RootDatabase::default();
        let file = db.set_file("/t/x.sl", SURFACE.as_bytes());
        let loc = db::shaders(&db, file)[0];
        let analysis = db::shader_analysis(&db, db.analysis_request(loc, true));
        let hints = hints_of(SURFACE);
        assert!(!analysis.cache_points.is_empty());
        assert_eq!(hints.len(), analysis.cache_points.len(), "{hints:#?}");
        let labels: Vec<String> = hints
            .iter()
            .map(|h| match &h.label {
                InlayHintLabel::String(s) => s.clone(),
                InlayHintLabel::LabelParts(_) => String::new(),
            })
            .collect();
        assert!(labels.iter().any(|l| l.starts_with("slot ")), "{labels:?}");
    }

    #[test]
    fn hints_stay_in_the_requested_range() {
        let mut db = db::RootDatabase::default();
        let path = std::path::Path::new("/t/x.sl");
        let file = db.set_file(path, SURFACE.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
        let line_1 = Range { start: Position::new(1, 0), end: Position::new(1, 99) };
        assert!(inlay_hints(&ctx, line_1).is_empty());
        let line_2 = Range { start: Position::new(2, 0), end: Position::new(2, 99) };
        let hints = inlay_hints(&ctx, line_2);
        assert!(!hints.is_empty());
        assert!(hints.iter().all(|h| h.position.line == 2));
    }

    #[test]
    fn lights_get_no_hints() {
        let light = "light l(float intensity = 1) { illuminate(point \"shader\" (0,0,0)) { Cl = intensity; } }\n";
        assert!(hints_of(light).is_empty());
    }

    /// The hints of the corpus' `plastic.sl`, one line each: position, label, tooltip.
    #[test]
    fn corpus_plastic_hints() {
        let (db, file) = crate::test_support::load_corpus("shaders/standard/plastic.sl", &["shaders/include"]);
        let ctx = FileCtx::new(&db, file, uri_from_path(file.path(&db)), PositionEncoding::Utf16);
        let whole = Range { start: Position::new(0, 0), end: Position::new(u32::MAX, 0) };
        let mut out = String::new();
        for hint in inlay_hints(&ctx, whole) {
            let InlayHintLabel::String(label) = &hint.label else { continue };
            let tooltip = match &hint.tooltip {
                Some(InlayHintTooltip::MarkupContent(m)) => m.value.replace("\n\n", " / "),
                _ => String::new(),
            };
            let (line, character) = (hint.position.line + 1, hint.position.character + 1);
            out.push_str(&format!("{line}:{character} [{label}] {tooltip}\n"));
        }
        let loc = db::shaders(&db, file)[0];
        let points = db::shader_analysis(&db, db.analysis_request(loc, true)).cache_points.len();
        assert_eq!(out.lines().count(), points);
        insta::assert_snapshot!("corpus_plastic_hints", out);
    }

    #[test]
    fn garbage_gets_no_panic() {
        for text in ["surface", "surface s(", "surface s() { Ci = diffuse(", "}{;;((\"", "surface s() { Ci = 1 +; }"] {
            let _ = hints_of(text);
        }
    }
}
