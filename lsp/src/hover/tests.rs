//! Hover tests: fixtures are small shaders with a `$0` cursor marker.

use lsp_types::{HoverContents, Position};

use super::hover;
use crate::context::FileCtx;
use crate::convert::{PositionEncoding, uri_from_path};

/// The hover text at `$0` in `fixture`.
fn hover_at(fixture: &str) -> Option<String> {
    let offset = fixture.find("$0").expect("a $0 marker");
    let text = fixture.replacen("$0", "", 1);
    let mut db = db::RootDatabase::default();
    let path = std::path::Path::new("/t/x.sl");
    let file = db.set_file(path, text.as_bytes());
    let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
    let position = ctx.lines().position(syntax::TextSize::from(offset as u32));
    hover(&ctx, position).map(|h| markdown(h.contents))
}

fn markdown(contents: HoverContents) -> String {
    match contents {
        HoverContents::Markup(m) => m.value,
        other => panic!("expected Markdown, got {other:?}"),
    }
}

const PLASTIC: &str = "surface s(float Kd = .5; float Ks = .5) {\n    normal Nf = faceforward(normalize(N), I);\n    Ci = Cs * Kd * $DIFFUSE + Ks * specular(Nf, -normalize(I), .1);\n    Oi = Os;\n}\n";

fn plastic(marked: &str) -> String {
    PLASTIC.replace("$DIFFUSE", marked)
}

#[test]
fn diffuse_is_dynamic_because_it_reads_the_lights() {
    let text = hover_at(&plastic("dif$0fuse(Nf)")).expect("a hover");
    assert!(text.starts_with("```rsl\ndiffuse(Nf): varying color\n```"), "{text}");
    assert!(text.contains("**Dynamic** because `diffuse(Nf)` reads the lights"), "{text}");
    assert!(text.contains("Cost: 6 instructions"), "{text}");
    assert!(text.contains("Re-render cost of `s`"), "{text}");
}

#[test]
fn a_fixed_parameter_is_static() {
    let text = hover_at("surface s(float $0Kd = .5) { Ci = Kd * diffuse(N); }").expect("a hover");
    assert!(text.contains("uniform float Kd"), "{text}");
    assert!(text.contains("**fixed**"), "{text}");
    assert!(text.contains("**Static**"), "{text}");
    let read = hover_at("surface s(float Kd = .5) { Ci = $0Kd * diffuse(N); }").expect("a hover");
    assert!(read.contains("**Static**"), "{read}");
    assert!(read.contains("parameter of `s`"), "{read}");
}

#[test]
fn a_light_parameter_is_editable_and_dynamic() {
    let text = hover_at("light l(float $0intensity = 1) { illuminate(P) { Cl = intensity; } }").expect("a hover");
    assert!(text.contains("**editable**"), "{text}");
    assert!(text.contains("**Dynamic**"), "{text}");
}

#[test]
fn a_cache_point_names_its_slot_and_channels() {
    let text = hover_at(&plastic("diffuse($0Nf)")).expect("a hover");
    assert!(text.contains("**Cache point**"), "{text}");
    assert!(text.contains("`__cache_"), "{text}");
    assert!(text.contains("channels `cache.0"), "{text}");
}

#[test]
fn an_implicit_conversion_is_shown() {
    // `Kd` is a float that the product with a color converts.
    let text = hover_at("surface s(float Kd = .5) { Ci = Cs * $0Kd * diffuse(N); }").expect("a hover");
    assert!(text.starts_with("```rsl\nKd: uniform float\n```"), "{text}");
}

#[test]
fn arrays_show_their_length() {
    let text = hover_at("surface s() { float a[3] = {1, 2, 3}; Ci = $0a[1]; }").expect("a hover");
    assert!(text.contains("a: varying float[3]") || text.contains("a: uniform float[3]"), "{text}");
}

#[test]
fn function_bodies_are_answered_by_a_calling_shader() {
    let text =
        hover_at("color f(normal n) { return $0diffuse(n); }\nsurface s() { Ci = f(normalize(N)); }").expect("a hover");
    assert!(text.contains("diffuse(n)"), "{text}");
    assert!(text.contains("**Dynamic**"), "{text}");
}

#[test]
fn a_light_caches_nothing() {
    let fixture = "light l(float intensity = 1) { illuminate(P) { Cl = intensity * $0xcomp(Ps); } }";
    let text = hover_at(fixture).expect("a hover");
    assert!(text.contains("**Cache point** of the analysis"), "{text}");
    assert!(text.contains("light shaders are not specialized"), "{text}");
}

#[test]
fn nothing_to_say_outside_code() {
    assert_eq!(hover_at("/* $0comment */ surface s() { Ci = 1; }"), None);
}

#[test]
fn half_typed_code_never_panics() {
    let texts = [
        "surface s(float Kd = ) { Ci = Kd * diffuse(; }",
        "surface",
        "surface s() { Ci = (1, 2; Oi = ",
        "color f( { return diffuse(",
        "#define M(x) (x *\nsurface s() { Ci = M(1); }",
        "é𝄞 surface s() { Ci = \"é\" + 1; }\r\n}}}",
        "light l() { illuminate( { Cl = ; } }",
    ];
    for text in texts {
        let mut db = db::RootDatabase::default();
        let path = std::path::Path::new("/t/x.sl");
        let file = db.set_file(path, text.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
        let lines = ctx.lines();
        for line in 0..4 {
            for character in 0..40 {
                let _ = hover(&ctx, Position::new(line, character));
            }
        }
        let _ = lines;
    }
}

#[test]
fn a_user_call_costs_its_callee() {
    let text = hover_at("float f(float x) { return sqrt(x) + 1; }\nsurface s() { Ci = $0f(s); }").expect("a hover");
    assert!(text.contains("Cost: 2 instructions (2 arithmetic)"), "{text}");
}

#[test]
fn the_shaders_own_outputs_come_before_the_cache_channels() {
    // `glow` takes cache.000–cache.002, so the first slot starts at cache.003.
    let fixture =
        "surface s(output varying color glow = 0) { normal Nf = normalize(N); glow = Cs; Ci = diffuse($0Nf); }";
    let text = hover_at(fixture).expect("a hover");
    assert!(text.contains("channels `cache.003`–`cache.005`"), "{text}");
    assert!(!text.contains("`cache.000`"), "{text}");
}

#[test]
fn random_edits_never_panic() {
    let mut rng = fastrand::Rng::with_seed(6);
    let base = plastic("diffuse(Nf)");
    let pieces = ["(", ")", ";", "{", "}", "diffuse(", "Nf", "\"", "/*", "#define X(a) a", "\n", "é", "1.", "[", "?"];
    for _ in 0..60 {
        let mut text: Vec<char> = base.chars().collect();
        for _ in 0..rng.usize(1..6) {
            let at = rng.usize(0..=text.len());
            if rng.bool() && at < text.len() {
                let end = (at + rng.usize(1..8)).min(text.len());
                text.drain(at..end);
            } else {
                let piece = pieces[rng.usize(0..pieces.len())];
                text.splice(at..at, piece.chars());
            }
        }
        let text: String = text.into_iter().collect();
        let mut db = db::RootDatabase::default();
        let path = std::path::Path::new("/t/x.sl");
        let file = db.set_file(path, text.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
        for _ in 0..20 {
            let _ = hover(&ctx, Position::new(rng.u32(0..6), rng.u32(0..80)));
        }
        let all = lsp_types::Range { start: Position::new(0, 0), end: Position::new(99, 0) };
        let _ = crate::inlay_hints::inlay_hints(&ctx, all);
    }
}

/// Hovers over the corpus' `plastic.sl` (which takes `RELIT_NF()` and `RELIT_V()` from relit.h).
#[test]
fn corpus_plastic_hovers() {
    let (db, file) = crate::test_support::load_corpus("shaders/standard/plastic.sl", &["shaders/include"]);
    let ctx = FileCtx::new(&db, file, uri_from_path(file.path(&db)), PositionEncoding::Utf16);
    let text = ctx.text();
    let mut out = String::new();
    // (what to hover, which occurrence)
    let spots = [
        ("Kd = .5", 0),
        ("RELIT_NF()", 0),
        ("Cs *", 0),
        ("Ka *", 0),
        ("diffuse(Nf)", 0),
        ("Nf)", 0),
        ("Nf, V", 0),
        ("specularcolor * Ks", 0),
        ("V, roughness", 0),
        ("Os;", 0),
        ("Ci =", 0),
    ];
    for (needle, nth) in spots {
        let offset = text.match_indices(needle).nth(nth).map(|(i, _)| i).expect(needle);
        let position = ctx.lines().position(syntax::TextSize::from(offset as u32));
        let hover = hover(&ctx, position).map(|h| markdown(h.contents)).unwrap_or_else(|| "(none)".to_string());
        out.push_str(&format!("==== {needle} (occurrence {nth}, line {})\n{hover}\n", position.line + 1));
    }
    insta::assert_snapshot!("corpus_plastic", out);
}

#[test]
fn a_light_loop_keyword_says_whether_its_body_is_recomputed() {
    let text = "surface s(float Kd = 1) {\n    color c = 0;\n    illumin$0ance(P, N, PI / 2) { c += Cl * Kd; }\n    Ci = c;\n}\n";
    let hover = hover_at(text).expect("a hover on the loop");
    assert!(hover.contains("**Dynamic** light loop"), "{hover}");
    let empty = "surface s() {\n    illumin$0ance(P) { }\n    Ci = 1;\n}\n";
    let hover = hover_at(empty).expect("a hover on the empty loop");
    assert!(hover.contains("**Static** light loop"), "{hover}");
}

#[test]
fn a_header_opened_alone_is_answered_by_a_shader_that_includes_it() {
    let mut db = db::RootDatabase::default();
    let header = std::path::Path::new("/t/h.h");
    let text = "color lit(normal n) { return diffuse(n); }\n";
    let file = db.set_file(header, text.as_bytes());
    db.set_file("/t/s.sl", b"#include \"h.h\"\nsurface s(float Kd = 1) { Ci = Kd * lit(normalize(N)); }\n");
    let ctx = FileCtx::new(&db, file, uri_from_path(header), PositionEncoding::Utf16);
    let offset = text.find("diffuse").unwrap() + 2;
    let position = ctx.lines().position(syntax::TextSize::from(offset as u32));
    let hover = hover(&ctx, position).map(|h| markdown(h.contents)).expect("a hover in the header");
    assert!(hover.contains("**Dynamic**"), "{hover}");
}
