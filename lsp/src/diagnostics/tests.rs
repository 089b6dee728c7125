//! Diagnostics of small fixtures, rendered one per line as `LINE:COL-LINE:COL severity code: message` (zero-based
//! UTF-16 positions, as the editor gets them) with `  -> FILE LINE:COL message` per related location; and a sweep
//! over the corpus.

use std::path::{Path, PathBuf};

use db::RootDatabase;
use lsp_types::{Diagnostic, DiagnosticSeverity, DiagnosticTag};

use crate::context::FileCtx;
use crate::convert::{PositionEncoding, uri_from_path};

/// Loads `files` (path, text; the first is the one diagnosed) into a database, with `include_paths`.
fn database(files: &[(&str, &str)], include_paths: &[PathBuf]) -> (RootDatabase, db::SourceFile) {
    let mut db = RootDatabase::default();
    db.set_include_paths(include_paths.to_vec());
    let mut main = None;
    for (path, text) in files {
        let file = db.set_file(path, text.as_bytes());
        main.get_or_insert(file);
    }
    (db, main.expect("a file"))
}

fn diagnose(db: &RootDatabase, file: db::SourceFile) -> Vec<Diagnostic> {
    let uri = uri_from_path(file.path(db));
    super::diagnostics(&FileCtx::new(db, file, uri, PositionEncoding::Utf16))
}

fn render(diagnostics: &[Diagnostic]) -> String {
    let mut out = String::new();
    for d in diagnostics {
        let severity = match d.severity {
            Some(DiagnosticSeverity::ERROR) => "error",
            Some(DiagnosticSeverity::WARNING) => "warning",
            Some(DiagnosticSeverity::INFORMATION) => "info",
            _ => "hint",
        };
        let code = match &d.code {
            Some(lsp_types::NumberOrString::String(s)) => s.clone(),
            _ => String::new(),
        };
        let r = d.range;
        out.push_str(&format!(
            "{}:{}-{}:{} {severity} {code}: {}\n",
            r.start.line,
            r.start.character,
            r.end.line,
            r.end.character,
            d.message.replace('\n', " / ")
        ));
        for info in d.related_information.iter().flatten() {
            let name = info.location.uri.as_str().rsplit('/').next().unwrap_or_default().to_string();
            let p = info.location.range.start;
            out.push_str(&format!("  -> {name} {}:{} {}\n", p.line, p.character, info.message));
        }
    }
    out
}

fn check(files: &[(&str, &str)]) -> String {
    let (db, file) = database(files, &[]);
    render(&diagnose(&db, file))
}

#[test]
fn a_type_error_lands_on_its_utf16_position_after_non_ascii_text() {
    // "é" is one UTF-16 unit (two bytes), "𝄞" two units (four bytes): the string starts at UTF-16 column 24.
    let text = "// Überschrift: ein Shader\nsurface s() {\n    /* é𝄞 */ float x = \"s\";\n    Ci = x;\n}\n";
    let out = check(&[("/t/utf16.sl", text)]);
    let line = out.lines().next().unwrap_or_default();
    assert!(line.starts_with("2:24-2:27 error type-mismatch: "), "{out}");
}

#[test]
fn a_diagnostic_in_a_macro_expansion_points_at_the_define() {
    let text = "\
#define HALF(x) ((x) * \"half\")
#define TWICE(x) HALF(x) * 4
surface s() {
    float a = HALF(1);
    float b = TWICE(2);
    float c = HALF(nothing);
    Ci = a + b + c;
}
";
    let out = check(&[("/t/macro.sl", text)]);
    let mismatch = "type-mismatch: operator `*` cannot combine `float` and `string` / help: strings can only be \
                    compared, assigned and passed to functions";
    // The body is at fault: the `#define` of HALF (line 0, its name at column 8); through TWICE, whose expansion
    // uses HALF, both; for a name written as an argument, the macro it is an argument of.
    let expected = format!(
        "\
3:14-3:21 error {mismatch}
  -> macro.sl 0:8 in the expansion of macro `HALF`, defined here
4:14-4:22 error {mismatch}
  -> macro.sl 1:8 in the expansion of macro `TWICE`, defined here
  -> macro.sl 0:8 which expands macro `HALF`, defined here
5:19-5:26 error unresolved-name: undefined variable `nothing`
  -> macro.sl 0:8 in an argument of macro `HALF`, defined here
"
    );
    assert_eq!(out, expected);
}

#[test]
fn a_missing_header_is_reported_at_its_include() {
    let text = "// Uses a header that is not there.\n#include \"nothere.h\"\nsurface s() { Ci = 1; }\n";
    let out = check(&[("/t/missing.sl", text)]);
    assert_eq!(
        out,
        "1:9-1:20 error missing-header: cannot find header \"nothere.h\" / help: add its folder with -I (names in \
         \"…\" are looked up beside the including file first, then in the -I folders)\n"
    );
}

#[test]
fn errors_inside_a_header_are_reported_at_the_include_and_point_into_the_header() {
    let main = "#include \"outer.h\"\nsurface s() { Ci = helper(); }\n";
    let outer = "#include \"inner.h\"\n";
    let inner = "float helper() { return \"no\"; }\n#include \"gone.h\"\n";
    let out = check(&[("/t/main.sl", main), ("/t/outer.h", outer), ("/t/inner.h", inner)]);
    let first = out.lines().next().unwrap_or_default();
    assert!(first.starts_with("0:9-0:18 error "), "{out}");
    assert!(first.contains("in included file \"outer.h\": "), "{out}");
    assert!(first.contains("(and 1 more error there)"), "{out}");
    assert!(out.contains("  -> outer.h 0:9 which includes \"inner.h\""), "{out}");
    assert!(out.contains("  -> inner.h 1:9 cannot find header \"gone.h\""), "{out}");
    assert!(out.contains("  -> inner.h 0:24 "), "{out}");
    assert_eq!(out.lines().filter(|l| !l.starts_with("  ->")).count(), 1, "{out}");
}

#[test]
fn inactive_branches_are_faded_hints() {
    let text = "#ifdef NOT_DEFINED\nfloat junk() { return 1; }\n#endif\nsurface s() { Ci = 1; }\n";
    let (db, file) = database(&[("/t/inactive.sl", text)], &[]);
    let diagnostics = diagnose(&db, file);
    assert_eq!(
        render(&diagnostics),
        "0:18-2:0 hint inactive-code: inactive: the preprocessor skips this branch with the current defines\n"
    );
    assert_eq!(diagnostics[0].tags, Some(vec![DiagnosticTag::UNNECESSARY]));
}

#[test]
fn dynamic_code_the_gpu_refuses_is_a_warning_at_the_construct() {
    let text = "\
surface speckle(float Kd = 1) {
    normal Nf = faceforward(normalize(N), I);
    color c = 0;
    illuminance(P, Nf, PI/2) {
        c += Cl * Du(normalize(L) . Nf);
    }
    Ci = Kd * c + random();
}
";
    let out = check(&[("/t/speckle.sl", text)]);
    let warnings: Vec<&str> = out.lines().filter(|l| l.contains("gpu-fallback")).collect();
    assert_eq!(warnings.len(), 2, "{out}");
    assert!(
        warnings[0].starts_with(
            "4:18-4:39 warning gpu-fallback: `speckle` re-renders on the CPU, not the GPU: `Du` of a varying value"
        ),
        "{out}"
    );
    assert!(warnings[0].contains("(the re-render runs it: it is dynamic because"), "{out}");
    assert!(
        warnings[1].starts_with("6:18-6:26 warning gpu-fallback: `speckle` re-renders on the CPU, not the GPU: `random` cannot run on the GPU"),
        "{out}"
    );
}

#[test]
fn a_static_refused_construct_is_cached_and_not_reported() {
    // `Du(s)` does not depend on the lights: the precompute caches it, the re-render reads the slot.
    let text = "surface stripes() {\n    float w = Du(s);\n    Ci = w * diffuse(normalize(N));\n}\n";
    let out = check(&[("/t/stripes.sl", text)]);
    assert_eq!(out, "");
}

#[test]
fn a_light_the_gpu_refuses_warns_for_the_materials_it_lights() {
    let text =
        "light flicker(float intensity = 1) {\n    illuminate(P) {\n        Cl = intensity * random();\n    }\n}\n";
    let out = check(&[("/t/flicker.sl", text)]);
    assert!(
        out.starts_with(
            "2:25-2:33 warning gpu-fallback: materials lit by `flicker` re-render on the CPU, not the GPU: `random`"
        ),
        "{out}"
    );
}

#[test]
fn a_shared_function_is_one_warning_and_a_macro_points_at_its_define() {
    let text = "\
#define NOISY(x) (x * random())
float helper(color c) { return comp(c, 0) * random(); }
surface one() {
    float f = 0;
    illuminance(P) {
        float i, j;
        for (i = 0; i < 3; i += 1) {
            for (j = 0; j < 3; j += 1) {
                f += comp(Cl, 0);
                if (f > 2) break 2;
            }
        }
        f += NOISY(comp(Cl, 1)) + helper(Cl);
    }
    Ci = f;
}
surface two() {
    Ci = 0;
    illuminance(P) { Ci += helper(Cl); }
}
";
    let out = check(&[("/t/shared.sl", text)]);
    let random =
        "`random` cannot run on the GPU: its sequence (per pixel and call site) is not reproduced on the GPU yet";
    let expected = format!(
        "\
1:44-1:52 warning gpu-fallback: `one`, `two` re-render on the CPU, not the GPU: {random}
9:27-9:35 warning gpu-fallback: `one` re-renders on the CPU, not the GPU: `break`/`continue` out of 2 loops has no WGSL translation yet (one level only)
12:13-12:31 warning gpu-fallback: `one` re-renders on the CPU, not the GPU: {random}
  -> shared.sl 0:8 in the expansion of macro `NOISY`, defined here
"
    );
    assert_eq!(out, expected);
}

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../corpus/shaders")
}

fn corpus_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            corpus_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "sl") {
            out.push(path);
        }
    }
}

use crate::test_support::load;

#[test]
fn clean_corpus_shaders_have_no_errors() {
    let include = vec![corpus().join("include")];
    for name in ["plastic", "matte", "spotlight", "depthcue"] {
        let (db, file) = load(&corpus().join(format!("standard/{name}.sl")), &include);
        let out = render(&diagnose(&db, file));
        assert!(!out.contains(" error "), "{name}: {out}");
        // The standard shaders run on the GPU.
        assert!(!out.contains("gpu-fallback"), "{name}: {out}");
    }
}

#[test]
fn every_corpus_file_is_diagnosed_without_a_panic() {
    let mut files = Vec::new();
    corpus_files(&corpus(), &mut files);
    let mut include: Vec<PathBuf> =
        files.iter().filter_map(|f| f.parent()).filter(|d| d.ends_with("include")).map(Path::to_path_buf).collect();
    include.extend(
        ["include", "library/studio_a/include", "library/studio_b/include", "library/oldschool/include"]
            .iter()
            .chain(&["library/public_style/include", "production/include", "fixtures/include"])
            .map(|d| corpus().join(d)),
    );
    include.dedup();
    assert!(files.len() > 50, "the corpus is at {}", corpus().display());
    for path in &files {
        let (db, file) = load(path, &include);
        let diagnostics = diagnose(&db, file);
        let errors = diagnostics.iter().filter(|d| d.severity == Some(DiagnosticSeverity::ERROR)).count();
        let fixture_of_errors = path.components().any(|c| c.as_os_str() == "errors");
        let rsl2 = path.components().any(|c| c.as_os_str() == "rsl2");
        if !fixture_of_errors && !rsl2 {
            assert_eq!(errors, 0, "{}: {}", path.display(), render(&diagnostics));
        }
    }
}

#[test]
fn truncated_and_mutated_shaders_never_panic() {
    let include = vec![corpus().join("include"), corpus().join("library/studio_a/include")];
    let path = corpus().join("library/studio_a/layered_surface.sl");
    let text = std::fs::read_to_string(&path).expect("a corpus file");
    let mut rng = fastrand::Rng::with_seed(6);
    let pieces = [";", "(", ")", "{", "}", "\"", "x", "1", "+", " ", "#define", "illuminance", "break 2;", "é"];
    let mut variants: Vec<String> =
        (1..40).map(|k| text[..text.floor_char_boundary(text.len() * k / 40)].to_string()).collect();
    for _ in 0..40 {
        let mut mutated = text.clone();
        for _ in 0..3 {
            let at = mutated.floor_char_boundary(rng.usize(..mutated.len()));
            mutated.insert_str(at, pieces[rng.usize(..pieces.len())]);
        }
        variants.push(mutated);
    }
    let (mut db, file) = load(&path, &include);
    for variant in variants {
        db.set_file(&path, variant.as_bytes());
        // Each edit re-runs only what changed, as in the server.
        diagnose(&db, file);
    }
}
