//! Tests of semantic tokens: each decodes the answer back to `line:col text type [modifiers]` facts about the text.

use std::fmt::Write;
use std::path::Path;

use db::RootDatabase;
use lsp_types::{Position, Range, SemanticToken};

use super::{TOKEN_MODIFIERS, TOKEN_TYPES, delta, full, range};
use crate::context::FileCtx;
use crate::convert::{PositionEncoding, uri_from_path};

/// One decoded token.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Decoded {
    line: u32,
    character: u32,
    text: String,
    kind: String,
    modifiers: Vec<String>,
}

impl Decoded {
    fn has(&self, modifier: &str) -> bool {
        self.modifiers.iter().any(|m| m == modifier)
    }
}

fn with_ctx<R>(db: &RootDatabase, path: &str, encoding: PositionEncoding, f: impl FnOnce(&FileCtx<'_>) -> R) -> R {
    let file = db.file_by_path(Path::new(path)).expect("the file was set");
    let ctx = FileCtx::new(db, file, uri_from_path(Path::new(path)), encoding);
    f(&ctx)
}

fn decode(ctx: &FileCtx<'_>, tokens: &[SemanticToken]) -> Vec<Decoded> {
    let lines = ctx.lines();
    let (mut line, mut character) = (0, 0);
    tokens
        .iter()
        .map(|t| {
            line += t.delta_line;
            character = if t.delta_line == 0 { character + t.delta_start } else { t.delta_start };
            let start = lines.offset(Position { line, character });
            let end = lines.offset(Position { line, character: character + t.length });
            let modifiers = (0..TOKEN_MODIFIERS.len())
                .filter(|bit| t.token_modifiers_bitset & (1 << bit) != 0)
                .map(|bit| TOKEN_MODIFIERS[bit].as_str().to_string())
                .collect();
            Decoded {
                line,
                character,
                text: ctx.text()[usize::from(start)..usize::from(end)].to_string(),
                kind: TOKEN_TYPES[t.token_type as usize].as_str().to_string(),
                modifiers,
            }
        })
        .collect()
}

/// The decoded full tokens of `text` as `/t/x.sl`.
fn tokens_of(text: &str, encoding: PositionEncoding) -> Vec<Decoded> {
    let mut db = RootDatabase::default();
    db.set_file("/t/x.sl", text.as_bytes());
    with_ctx(&db, "/t/x.sl", encoding, |ctx| decode(ctx, &full(ctx)))
}

/// The tokens whose text is `text` (in order).
fn named<'a>(tokens: &'a [Decoded], text: &str) -> Vec<&'a Decoded> {
    tokens.iter().filter(|t| t.text == text).collect()
}

fn render(tokens: &[Decoded]) -> String {
    let mut out = String::new();
    for t in tokens {
        let modifiers = if t.modifiers.is_empty() { String::new() } else { format!(" [{}]", t.modifiers.join(", ")) };
        let _ = writeln!(out, "{}:{} {:?} {}{}", t.line + 1, t.character + 1, t.text, t.kind, modifiers);
    }
    out
}

const PLASTIC: &str = "surface plastic(float Ka = 1, Kd = .5, Ks = .5, roughness = .1; color specularcolor = 1)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * specular(Nf, V, roughness));
}
";

#[test]
fn a_light_loop_keyword_is_dynamic_when_its_body_is() {
    let text = "surface s(float Kd = 1) {
    color c = 0;
    illuminance(P, N, PI / 2) { c += Cl * Kd; }
    illuminance(P) { }
    Ci = c;
}
";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let loops = named(&tokens, "illuminance");
    assert_eq!(loops.len(), 2);
    assert!(loops[0].has("dynamic") && loops[0].kind == "keyword", "{:?}", loops[0]);
    // An empty loop computes nothing per light.
    assert!(!loops[1].has("dynamic"), "{:?}", loops[1]);
}

#[test]
fn illumination_calls_are_dynamic_and_parameters_are_not() {
    let tokens = tokens_of(PLASTIC, PositionEncoding::Utf16);
    let diffuse = named(&tokens, "diffuse")[0];
    assert_eq!(diffuse.kind, "function");
    assert!(diffuse.has("dynamic") && diffuse.has("defaultLibrary"), "{diffuse:?}");
    assert!(named(&tokens, "specular")[0].has("dynamic"));
    // `Ci` is assigned a dynamic value.
    assert!(named(&tokens, "Ci")[0].has("dynamic"));
    for kd in named(&tokens, "Kd") {
        assert!(!kd.has("dynamic"), "{kd:?}");
    }
    let kd_use = named(&tokens, "Kd")[1];
    assert_eq!(kd_use.kind, "parameter");
    assert!(named(&tokens, "Kd")[0].has("declaration"));
    // The normal is computed once: static.
    assert!(!named(&tokens, "normalize")[0].has("dynamic"));
    assert!(!named(&tokens, "Nf")[0].has("dynamic"));
    let n = named(&tokens, "N")[0];
    assert_eq!((n.kind.as_str(), n.has("defaultLibrary")), ("variable", true));
    // A minority of tokens is dynamic.
    let dynamic = tokens.iter().filter(|t| t.has("dynamic")).count();
    assert!(dynamic * 3 < tokens.len(), "{dynamic} of {}:\n{}", tokens.len(), render(&tokens));
}

#[test]
fn static_operands_of_dynamic_code_are_cached() {
    let tokens = tokens_of(PLASTIC, PositionEncoding::Utf16);
    // `diffuse(Nf)` reads `Nf`, a static value: a cache point.
    let nf_use = named(&tokens, "Nf")[1];
    assert!(nf_use.has("cached") && !nf_use.has("dynamic"), "{}", render(&tokens));
}

#[test]
fn a_macro_whose_expansion_is_dynamic_is_dynamic() {
    let text = "#define LIT(n) diffuse(n)\n#define NF normalize(N)\nsurface s() { Ci = LIT(NF); }\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let lit = named(&tokens, "LIT");
    assert_eq!(lit[0].kind, "macro");
    assert!(lit[0].has("declaration"));
    assert!(lit[1].has("dynamic"), "{}", render(&tokens));
    assert!(!named(&tokens, "NF")[1].has("dynamic"), "{}", render(&tokens));
    // The definition's body is lexed: its parameter and the built-in it calls.
    let n = named(&tokens, "n");
    assert_eq!((n[0].kind.as_str(), n[1].kind.as_str()), ("parameter", "parameter"));
    assert_eq!(named(&tokens, "diffuse")[0].kind, "function");
    assert_eq!(named(&tokens, "#")[0].kind, "keyword");
}

#[test]
fn declared_variables_take_their_initial_value_s_status() {
    let text = "surface s(float Kd = 1) { color d = Kd * diffuse(N); color k = Kd; Ci = d + k; }\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let d = named(&tokens, "d");
    assert!(d[0].has("declaration") && d[0].has("dynamic"), "{}", render(&tokens));
    assert!(!named(&tokens, "k")[0].has("dynamic"));
    assert_eq!(named(&tokens, "d")[0].kind, "variable");
}

#[test]
fn compound_assignment_targets_are_dynamic_when_the_assignment_is() {
    let text = "surface s() { color c = 0; c += diffuse(N); c = c * 2; Ci = c; }\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let c = named(&tokens, "c");
    assert!(!c[0].has("dynamic"));
    assert!(c[1].has("dynamic"), "{}", render(&tokens));
}

#[test]
fn functions_shared_by_shaders_are_dynamic_if_any_shader_makes_them() {
    let text = "float half(float x) { return x / 2; }\n\
                surface a() { Ci = half(1); }\n\
                surface b() { Ci = half(comp(diffuse(N), 0)); }\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    // `x / 2` is dynamic in `b`'s analysis.
    let slash = named(&tokens, "/")[0];
    assert!(slash.has("dynamic"), "{}", render(&tokens));
    assert!(named(&tokens, "half")[0].has("declaration"));
    assert!(!named(&tokens, "half")[1].has("dynamic"));
    assert!(named(&tokens, "half")[2].has("dynamic"));
    assert_eq!(named(&tokens, "x")[1].kind, "parameter");
}

#[test]
fn editable_light_parameters_are_dynamic() {
    let text =
        "light l(float intensity = 1; color lightcolor = 1) { illuminate(P) { Cl = intensity * lightcolor; } }\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let intensity = named(&tokens, "intensity");
    assert!(intensity[0].has("declaration") && intensity[0].has("dynamic"), "{}", render(&tokens));
    assert!(intensity[1].has("dynamic"));
    assert_eq!(named(&tokens, "illuminate")[0].kind, "keyword");
    let cl = named(&tokens, "Cl")[0];
    assert!(cl.has("defaultLibrary"));
}

#[test]
fn columns_count_utf16_units_after_non_ascii_text() {
    // "é" is one UTF-16 unit and two bytes; "𝄞" two units and four bytes.
    let text = "/* é𝄞 */ surface s() { Ci = 1; }\n";
    let utf16 = tokens_of(text, PositionEncoding::Utf16);
    assert_eq!((utf16[0].text.as_str(), utf16[0].character), ("/* é𝄞 */", 0));
    let surface = named(&utf16, "surface")[0];
    assert_eq!(surface.character, 10);
    let utf8 = tokens_of(text, PositionEncoding::Utf8);
    assert_eq!(named(&utf8, "surface")[0].character, 13);
    // Lengths too: the comment is 9 UTF-16 units (12 bytes).
    let mut db = RootDatabase::default();
    db.set_file("/t/x.sl", text.as_bytes());
    with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, |ctx| assert_eq!(full(ctx)[0].length, 9));
}

#[test]
fn block_comments_split_per_line_and_crlf_ends_lines() {
    let text = "/* one\r\n   two é\r\n*/\r\nsurface s() {\r\n  Ci = 1;\r\n}\r\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let comments: Vec<_> =
        tokens.iter().filter(|t| t.kind == "comment").map(|t| (t.line, t.character, t.text.as_str())).collect();
    assert_eq!(comments, [(0, 0, "/* one"), (1, 3, "two é"), (2, 0, "*/")]);
    let ci = named(&tokens, "Ci")[0];
    assert_eq!((ci.line, ci.character), (4, 2));
}

#[test]
fn inactive_branches_are_comments() {
    let text = "#if 0\nfloat old(float x) { return x; }\n#else\nfloat f() { return 1; }\n#endif\n";
    let tokens = tokens_of(text, PositionEncoding::Utf16);
    let old = tokens.iter().find(|t| t.line == 1).unwrap();
    assert_eq!((old.text.as_str(), old.kind.as_str()), ("float old(float x) { return x; }", "comment"));
    assert_eq!(named(&tokens, "f")[0].kind, "function");
    let include = tokens_of("#include <std.h>\n#include \"a.h\"\n", PositionEncoding::Utf16);
    assert_eq!(named(&include, "<std.h>")[0].kind, "string");
    assert_eq!(named(&include, "\"a.h\"")[0].kind, "string");
    assert_eq!(named(&include, "include")[0].kind, "keyword");
}

#[test]
fn range_keeps_the_tokens_it_intersects_relative_to_the_first() {
    let mut db = RootDatabase::default();
    db.set_file("/t/x.sl", PLASTIC.as_bytes());
    with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, |ctx| {
        let all = decode(ctx, &full(ctx));
        let wanted = Range { start: Position { line: 2, character: 0 }, end: Position { line: 3, character: 0 } };
        let some = decode(ctx, &range(ctx, wanted));
        let expected: Vec<_> = all.iter().filter(|t| t.line == 2).cloned().collect();
        assert_eq!(some, expected);
        assert_eq!(some[0].text, "normal");
    });
}

/// Applies LSP edits to a flat token array.
fn apply(old: &[SemanticToken], edits: &[lsp_types::SemanticTokensEdit]) -> Vec<SemanticToken> {
    let mut flat: Vec<u32> = old
        .iter()
        .flat_map(|t| [t.delta_line, t.delta_start, t.length, t.token_type, t.token_modifiers_bitset])
        .collect();
    for edit in edits.iter().rev() {
        let (start, count) = (edit.start as usize, edit.delete_count as usize);
        let data = edit
            .data
            .iter()
            .flatten()
            .flat_map(|t| [t.delta_line, t.delta_start, t.length, t.token_type, t.token_modifiers_bitset]);
        flat.splice(start..start + count, data);
    }
    flat.chunks(5)
        .map(|c| SemanticToken {
            delta_line: c[0],
            delta_start: c[1],
            length: c[2],
            token_type: c[3],
            token_modifiers_bitset: c[4],
        })
        .collect()
}

#[test]
fn delta_edits_turn_the_old_tokens_into_the_new() {
    let mut db = RootDatabase::default();
    db.set_file("/t/x.sl", PLASTIC.as_bytes());
    let old = with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, full);
    let edited = PLASTIC.replace("Oi = Os;", "Oi = Os; float extra = 2 * Kd;");
    db.set_file("/t/x.sl", edited.as_bytes());
    let new = with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, full);
    let edits = delta(&old, &new);
    assert_eq!(edits.len(), 1);
    assert_eq!(apply(&old, &edits), new);
    // The edit is small: only the tokens of the inserted declaration.
    assert!(edits[0].data.as_ref().is_some_and(|d| d.len() <= 8), "{edits:?}");
    assert_eq!(edits[0].start % 5, 0);
    assert!(delta(&new, &new).is_empty());
    // Random token arrays round-trip too.
    let mut rng = fastrand::Rng::with_seed(7);
    let token = |rng: &mut fastrand::Rng| SemanticToken {
        delta_line: rng.u32(0..2),
        delta_start: rng.u32(0..3),
        length: 1,
        token_type: rng.u32(0..2),
        token_modifiers_bitset: 0,
    };
    for _ in 0..200 {
        let a: Vec<_> = (0..rng.usize(0..8)).map(|_| token(&mut rng)).collect();
        let b: Vec<_> = (0..rng.usize(0..8)).map(|_| token(&mut rng)).collect();
        assert_eq!(apply(&a, &delta(&a, &b)), b);
    }
}

#[test]
fn any_text_gets_sorted_tokens_without_panicking() {
    let mut rng = fastrand::Rng::with_seed(11);
    // Pieces of RSL and of trouble, separated by `|`.
    let pieces: Vec<&str> = "surface| s(|float x = |1|;|)|{|}|Ci| = |diffuse(N)|/*|*/|\"str|\n|\r\n|#define M(a) a\n|\
                             #if 1\n|#endif\n|M(|é|𝄞|illuminance(P) {|\\\n|+=|["
        .split('|')
        .collect();
    for round in 0..300 {
        let mut text = String::new();
        for _ in 0..rng.usize(0..40) {
            text.push_str(pieces[rng.usize(0..pieces.len())]);
        }
        if round % 10 == 0 {
            text = (0..rng.usize(0..200)).map(|_| char::from(rng.u8(0..128))).collect();
        }
        let mut db = RootDatabase::default();
        db.set_file("/t/x.sl", text.as_bytes());
        with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, |ctx| {
            let tokens = decode(ctx, &full(ctx));
            for pair in tokens.windows(2) {
                let (a, b) = (&pair[0], &pair[1]);
                assert!((a.line, a.character) < (b.line, b.character), "{text:?}");
            }
            assert!(tokens.iter().all(|t| !t.text.is_empty() && !t.text.contains(['\n', '\r'])), "{text:?}");
        });
    }
    let mut db = RootDatabase::default();
    db.set_file("/t/x.sl", &(0..=255u8).cycle().take(5000).collect::<Vec<u8>>());
    with_ctx(&db, "/t/x.sl", PositionEncoding::Utf16, |ctx| full(ctx).len());
}

#[test]
fn corpus_plastic_snapshot() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../corpus/shaders");
    let path = root.join("standard/plastic.sl");
    let mut db = RootDatabase::default();
    db.set_include_paths(vec![db::normalize(&root.join("include"))]);
    let text = std::fs::read(&path).expect("the corpus has plastic.sl");
    let file = db.set_file("/corpus/plastic.sl", &text);
    db::load_missing_headers(&mut db, &[file], |p| std::fs::read(p).ok());
    let tokens = with_ctx(&db, "/corpus/plastic.sl", PositionEncoding::Utf16, |ctx| decode(ctx, &full(ctx)));
    assert!(named(&tokens, "diffuse")[0].has("dynamic"));
    insta::assert_snapshot!(render(&tokens));
}

#[test]
fn a_header_opened_alone_is_colored_through_the_shaders_that_include_it() {
    let mut db = RootDatabase::default();
    db.set_file("/t/h.h", b"color lit(normal n) { return diffuse(n); }\nfloat unused() { return 1; }\n");
    db.set_file("/t/s.sl", b"#include \"h.h\"\nsurface s(float Kd = 1) { Ci = Kd * lit(normalize(N)); }\n");
    let tokens = with_ctx(&db, "/t/h.h", PositionEncoding::Utf16, |ctx| decode(ctx, &full(ctx)));
    assert!(named(&tokens, "diffuse")[0].has("dynamic"), "{}", render(&tokens));
    // Code no includer runs stays plain.
    assert!(tokens.iter().all(|t| t.line != 1 || !t.has("dynamic")), "{}", render(&tokens));
}
