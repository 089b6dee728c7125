//! Tests of definition and references: small fixtures with a `$0` cursor, corpus files with their headers, mangled
//! text, and a file of thousands of functions.

use db::RootDatabase;
use lsp_types::Location;

use crate::context::FileCtx;
use crate::convert::{PositionEncoding, uri_from_path};

/// Loads `files` (the first holds the cursor `$0`) and runs `f` on the first with the cursor's position.
pub(crate) fn with_cursor<T>(files: &[(&str, &str)], f: impl FnOnce(&FileCtx<'_>, lsp_types::Position) -> T) -> T {
    let mut db = RootDatabase::default();
    let (path, text) = files[0];
    let cursor = text.find("$0").expect("a $0 cursor");
    let text = text.replacen("$0", "", 1);
    let file = db.set_file(path, text.as_bytes());
    for (path, text) in &files[1..] {
        db.set_file(path, text.as_bytes());
    }
    let ctx = FileCtx::new(&db, file, uri_from_path(std::path::Path::new(path)), PositionEncoding::Utf16);
    let position = ctx.lines().position(syntax::TextSize::from(cursor as u32));
    f(&ctx, position)
}

/// `file:line:col` (one-based) of each location, and the text it covers.
fn show(files: &[(&str, &str)], locations: &[Location]) -> Vec<String> {
    locations
        .iter()
        .map(|l| {
            let path = crate::convert::path_from_uri(&l.uri);
            let text = files.iter().find(|(p, _)| std::path::Path::new(p) == path).map_or("", |(_, t)| t);
            let text = text.replacen("$0", "", 1);
            let line = text.lines().nth(l.range.start.line as usize).unwrap_or("");
            let covered = if l.range.start.line == l.range.end.line {
                line.get(l.range.start.character as usize..l.range.end.character as usize).unwrap_or("?")
            } else {
                "…"
            };
            format!("{}:{}:{} {covered}", path.display(), l.range.start.line + 1, l.range.start.character + 1)
        })
        .collect()
}

fn definition(files: &[(&str, &str)]) -> Vec<String> {
    let locations = with_cursor(files, super::definition);
    show(files, &locations)
}

fn references(files: &[(&str, &str)], include_declaration: bool) -> Vec<String> {
    let locations = with_cursor(files, |ctx, position| super::references(ctx, position, include_declaration));
    show(files, &locations)
}

#[test]
fn definition_of_a_local() {
    let text = "surface s()\n{\n    float x = 1;\n    Ci = x$0 * Cs;\n}\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:3:11 x"]);
}

#[test]
fn definition_of_a_parameter_from_a_default_and_a_body() {
    let text = "surface s(float Kd = 1; float Ks = K$0d;)\n{\n    Ci = Kd * Cs;\n}\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:17 Kd"]);
    let text = "surface s(float Kd = 1;)\n{\n    Ci = $0Kd * Cs;\n}\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:17 Kd"]);
}

#[test]
fn definition_of_a_formal_and_a_user_function() {
    let text = "float sq(float v) { return v$0 * v; }\nsurface s() { Ci = sq(2); }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:16 v"]);
    let text = "float sq(float v) { return v * v; }\nsurface s() { Ci = s$0q(2); }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:7 sq"]);
}

#[test]
fn definition_picks_the_overload_the_call_resolves_to() {
    let text = "float f(float a) { return a; }\nfloat f(color c) { return comp(c, 0); }\n\
                surface s() { Ci = f$0(Cs); }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:2:7 f"]);
}

#[test]
fn extern_declarations_and_the_uses_after_them_go_to_the_enclosing_variable() {
    let text = "surface s()\n{\n    float scale = 2;\n    float inner(float y)\n    {\n        extern float sc$0ale;\n        \
                return y * scale;\n    }\n    Ci = inner(1);\n}\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:3:11 scale"]);
    let text = text.replace("sc$0ale;", "scale;").replace("y * scale", "y * sca$0le");
    assert_eq!(definition(&[("/t/x.sl", &text)]), ["/t/x.sl:3:11 scale"]);
}

#[test]
fn globals_and_builtins_have_no_definition() {
    assert!(definition(&[("/t/x.sl", "surface s() { Ci = C$0s; }\n")]).is_empty());
    assert!(definition(&[("/t/x.sl", "surface s() { Ci = diff$0use(N); }\n")]).is_empty());
}

#[test]
fn definition_of_a_macro() {
    let text = "#define KD 0.5\nsurface s() { Ci = K$0D * Cs; }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:9 KD"]);
    let text = "#define SQ(x) ((x) * (x))\nsurface s() { float a = 2; Ci = SQ$0(a); }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:1:9 SQ"]);
}

#[test]
fn a_macro_argument_resolves_where_it_is_written() {
    let text = "#define SQ(x) ((x) * (x))\nsurface s() { float a = 2; Ci = SQ(a$0); }\n";
    assert_eq!(definition(&[("/t/x.sl", text)]), ["/t/x.sl:2:21 a"]);
}

#[test]
fn definition_of_an_include_target() {
    let files = [("/t/x.sl", "#include \"li$0b.h\"\nsurface s() { Ci = Cs; }\n"), ("/t/lib.h", "// lib\n")];
    assert_eq!(definition(&files), ["/t/lib.h:1:1 "]);
    // Anywhere on the line.
    let files = [("/t/x.sl", "#inc$0lude \"lib.h\"\nsurface s() { Ci = Cs; }\n"), ("/t/lib.h", "// lib\n")];
    assert_eq!(definition(&files), ["/t/lib.h:1:1 "]);
}

#[test]
fn definitions_in_headers() {
    let header = "#define GAIN 2\nfloat half(float x) { return x / GAIN; }\n";
    let main = "#include \"lib.h\"\nsurface s() { Ci = ha$0lf(GAIN) * Cs; }\n";
    assert_eq!(definition(&[("/t/x.sl", main), ("/t/lib.h", header)]), ["/t/lib.h:2:7 half"]);
    let main = "#include \"lib.h\"\nsurface s() { Ci = half(GA$0IN) * Cs; }\n";
    assert_eq!(definition(&[("/t/x.sl", main), ("/t/lib.h", header)]), ["/t/lib.h:1:9 GAIN"]);
}

#[test]
fn a_header_opened_alone_resolves_through_its_includers() {
    let header = "float half(float x) { return x$0 / 2; }\n";
    let main = "#include \"lib.h\"\nsurface s() { Ci = half(1) * Cs; }\n";
    assert_eq!(definition(&[("/t/lib.h", header), ("/t/x.sl", main)]), ["/t/lib.h:1:18 x"]);
    let header = "float $0half(float x) { return x / 2; }\n";
    let refs = references(&[("/t/lib.h", header), ("/t/x.sl", main)], true);
    assert_eq!(refs, ["/t/lib.h:1:7 half", "/t/x.sl:2:20 half"]);
}

#[test]
fn functions_no_shader_calls_resolve_by_syntax() {
    let text =
        "float unused(float a)\n{\n    float b = a * 2;\n    {\n        float b = 3;\n    }\n    return b$0;\n}\n";
    assert_eq!(definition(&[("/t/x.h", text)]), ["/t/x.h:3:11 b"]);
    assert_eq!(references(&[("/t/x.h", text)], true), ["/t/x.h:3:11 b", "/t/x.h:7:12 b"]);
    let text = "float one() { return 1; }\nfloat two() { return o$0ne() + one(); }\n";
    assert_eq!(definition(&[("/t/x.h", text)]), ["/t/x.h:1:7 one"]);
    assert_eq!(references(&[("/t/x.h", text)], false).len(), 2);
}

#[test]
fn references_of_a_local_with_and_without_its_declaration() {
    let text = "surface s()\n{\n    float x$0 = 1;\n    x += 1;\n    Ci = x * Cs;\n}\n";
    assert_eq!(references(&[("/t/x.sl", text)], true), ["/t/x.sl:3:11 x", "/t/x.sl:4:5 x", "/t/x.sl:5:10 x"]);
    assert_eq!(references(&[("/t/x.sl", text)], false).len(), 2);
}

#[test]
fn references_of_a_function_called_by_two_shaders_are_deduplicated() {
    let text =
        "float sq(float v) { return v * v; }\nsurface a() { Ci = sq(1); }\nsurface b() { Ci = s$0q(2) + sq(3); }\n";
    assert_eq!(
        references(&[("/t/x.sl", text)], true),
        ["/t/x.sl:1:7 sq", "/t/x.sl:2:20 sq", "/t/x.sl:3:20 sq", "/t/x.sl:3:28 sq"]
    );
}

#[test]
fn references_of_globals_and_builtins_are_their_uses() {
    let text = "surface s() { Ci = C$0s * diffuse(N); Oi = Cs; }\n";
    assert_eq!(references(&[("/t/x.sl", text)], true), ["/t/x.sl:1:20 Cs", "/t/x.sl:1:42 Cs"]);
}

#[test]
fn references_of_a_macro_include_conditionals() {
    let text = "#ifndef KD\n#define K$0D 0.5\n#endif\nsurface s() { Ci = KD * Cs + KD; }\n";
    assert_eq!(
        references(&[("/t/x.sl", text)], true),
        ["/t/x.sl:1:9 KD", "/t/x.sl:2:9 KD", "/t/x.sl:4:20 KD", "/t/x.sl:4:30 KD"]
    );
    assert_eq!(references(&[("/t/x.sl", text)], false).len(), 3);
}

#[test]
fn references_of_an_include_target() {
    let files =
        [("/t/x.sl", "#include \"lib.h\"$0\n#include \"lib.h\"\nsurface s() { Ci = Cs; }\n"), ("/t/lib.h", "// lib\n")];
    assert_eq!(references(&files, true), ["/t/x.sl:1:10 \"lib.h\"", "/t/x.sl:2:10 \"lib.h\"", "/t/lib.h:1:1 "]);
}

#[test]
fn nothing_on_garbage_and_past_the_end() {
    for text in ["$0", "surface s( { Ci = $0", "}}}{{( $0 float", "surface s() { Ci = x$0; }"] {
        assert!(definition(&[("/t/x.sl", text)]).is_empty(), "{text}");
        let _ = references(&[("/t/x.sl", text)], true);
    }
}

mod corpus {
    use std::path::Path;

    use db::RootDatabase;
    use lsp_types::Position;
    use syntax::SyntaxKind;

    use crate::context::FileCtx;
    use crate::convert::{PositionEncoding, uri_from_path};

    use crate::test_support::{corpus, load_corpus as load};

    /// Every feature at random positions of corpus files cut and spliced at random: answers, never a panic.
    #[test]
    fn features_never_panic_on_mangled_corpus_files() {
        let files = [
            "shaders/fixtures/functions.sl",
            "shaders/fixtures/preprocessor.sl",
            "shaders/standard/spotlight.sl",
            "shaders/rsl2",
        ];
        let mut rng = fastrand::Rng::with_seed(6);
        let mut sources: Vec<String> = Vec::new();
        for path in files {
            let path = corpus(path);
            if path.is_dir() {
                for entry in std::fs::read_dir(&path).expect("a corpus folder").flatten() {
                    sources.extend(std::fs::read_to_string(entry.path()).ok());
                }
            } else {
                sources.push(std::fs::read_to_string(&path).expect("a corpus file"));
            }
        }
        let fragments =
            ["(", ")", "{", "}", ";", ",", "\"", "/*", "#define X(a) a ## 1\n", "#include \"x.h\"\n", "diff", "é"];
        for source in &sources {
            for _ in 0..6 {
                let mut text = source.clone();
                for _ in 0..rng.usize(1..6) {
                    let mut at = rng.usize(0..=text.len());
                    while !text.is_char_boundary(at) {
                        at -= 1;
                    }
                    if rng.bool() {
                        let mut end = (at + rng.usize(0..40)).min(text.len());
                        while !text.is_char_boundary(end) {
                            end -= 1;
                        }
                        text.replace_range(at..end, "");
                    } else {
                        text.insert_str(at, fragments[rng.usize(0..fragments.len())]);
                    }
                }
                let mut db = RootDatabase::default();
                let path = Path::new("/t/mangled.sl");
                let file = db.set_file(path, text.as_bytes());
                db.set_file("/t/x.h", b"float helper(float a) { return a; }\n#define H 1\n");
                let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
                let _ = crate::symbols::document_symbols(&ctx);
                let line_count = text.lines().count() as u32 + 2;
                for _ in 0..8 {
                    let position = Position { line: rng.u32(0..line_count), character: rng.u32(0..90) };
                    let _ = crate::navigation::definition(&ctx, position);
                    let _ = crate::navigation::references(&ctx, position, rng.bool());
                    let _ = crate::completion::completion(&ctx, position);
                    let _ = crate::completion::signature_help(&ctx, position);
                }
            }
        }
    }

    /// The first identifier of each name in the big studio shader: a definition wherever the name is not a global
    /// or built-in (which a user name may shadow, so those are not checked).
    #[test]
    fn every_user_name_of_a_big_corpus_shader_has_a_definition() {
        let includes = ["shaders/library/studio_a/include", "shaders/include"];
        let (db, file) = load("shaders/library/studio_a/uberlight_big.sl", &includes);
        let ctx = FileCtx::new(&db, file, uri_from_path(file.path(&db)), PositionEncoding::Utf16);
        let root = db::file_syntax(&db, file).syntax();
        let lines = ctx.lines();
        let mut missing = Vec::new();
        let mut seen = std::collections::BTreeSet::new();
        let skipped = &db::preprocessed(&db, file).expansion.skipped;
        for token in root.descendants_with_tokens().filter_map(|e| e.into_token()) {
            // Names in inactive `#if` branches mean nothing the compiler knows.
            if token.kind() != SyntaxKind::IDENT || skipped.iter().any(|s| s.range.contains_range(token.text_range())) {
                continue;
            }
            if !seen.insert(token.text().to_string()) {
                continue;
            }
            let name = token.text();
            let library = hir::builtins::lookup(name).is_some()
                || [hir::ShaderKind::Surface, hir::ShaderKind::Light]
                    .iter()
                    .any(|&k| hir::globals(k).iter().any(|g| g.name == name))
                || name == "PI";
            let position: Position = lines.position(token.text_range().start());
            let found = crate::navigation::definition(&ctx, position);
            if !library && found.is_empty() {
                let p = lines.position(token.text_range().start());
                missing.push(format!("{name}@{}:{}", p.line + 1, p.character + 1));
            }
        }
        assert!(missing.is_empty(), "no definition for {missing:?}");
    }
}

mod scale {
    use std::time::Instant;

    use lsp_types::Position;

    use super::with_cursor;

    #[test]
    fn a_file_of_four_hundred_functions() {
        big_file(400);
    }

    /// 50,000 lines, 4,100 functions (`cargo test -p lsp --release -- --nocapture fifty` prints where the time
    /// goes). Lowering once looked every call's name up through every definition: 7.2 s in a release build
    /// before, 0.13 s since.
    #[test]
    fn a_fifty_thousand_line_file() {
        big_file(4100);
    }

    /// A file of `functions` functions and a shader calling a quarter of them: every feature answers (timings are
    /// printed, never asserted; run with `--nocapture`).
    fn big_file(functions: usize) {
        let mut text = String::new();
        for i in 0..functions {
            text.push_str(&format!(
                "float f{i}(float x)\n{{\n    float y = x * {i};\n    if (y > 1)\n        y = f{}(y - 1);\n    \
                 y += sin(y);\n    y *= cos(x);\n    y -= noise(y);\n    y /= 1 + abs(y);\n    return y + x;\n}}\n\n",
                i.saturating_sub(1)
            ));
        }
        text.push_str("surface big(float Kd = 1;)\n{\n    float total = 0;\n");
        for i in (0..functions).step_by(4) {
            text.push_str(&format!("    total += f{i}(Kd);\n"));
        }
        text.push_str("    Ci = Cs * total$0;\n}\n");
        let lines = text.lines().count();
        with_cursor(&[("/t/big.sl", &text)], |ctx, position| {
            let start = Instant::now();
            for &loc in db::shaders(ctx.db, ctx.file) {
                let _ = db::lower_shader(ctx.db, loc);
            }
            let lowering = start.elapsed();
            let start = Instant::now();
            for &loc in db::shaders(ctx.db, ctx.file) {
                let _ = db::check_shader(ctx.db, loc);
            }
            let front_end = start.elapsed();
            let start = Instant::now();
            let found = crate::navigation::definition(ctx, position);
            let first = start.elapsed();
            assert_eq!(found.len(), 1);
            let start = Instant::now();
            let refs = crate::navigation::references(ctx, position, true);
            let again = start.elapsed();
            assert_eq!(refs.len(), 1 + functions / 4 + 1);
            let start = Instant::now();
            let items = crate::completion::completion(ctx, position);
            let completion = start.elapsed();
            assert!(items.iter().any(|i| i.label == "total"));
            let start = Instant::now();
            let symbols = crate::symbols::document_symbols(ctx);
            let outline = start.elapsed();
            assert_eq!(symbols.len(), functions + 1);
            let start = Instant::now();
            let _ = crate::navigation::definition(ctx, Position { line: 5, character: 14 });
            let header = start.elapsed();
            eprintln!(
                "{lines} lines: lowering {lowering:?}, checking {front_end:?}, first definition {first:?}, references {again:?}, completion {completion:?}, symbols {outline:?}, definition {header:?}"
            );
        });
    }
}
