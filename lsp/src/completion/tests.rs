//! Tests of completion and signature help on small fixtures with a `$0` cursor, half-typed code and garbage.

use lsp_types::{CompletionItem, CompletionItemKind, ParameterLabel};

use crate::navigation::tests::with_cursor;

fn complete(text: &str) -> Vec<CompletionItem> {
    with_cursor(&[("/t/x.sl", text)], super::completion)
}

fn labels(text: &str) -> Vec<String> {
    complete(text).into_iter().map(|i| i.label).collect()
}

fn find<'a>(items: &'a [CompletionItem], label: &str) -> &'a CompletionItem {
    items.iter().find(|i| i.label == label).unwrap_or_else(|| panic!("no `{label}` item"))
}

#[test]
fn completion_offers_builtins_globals_and_the_scope_in_half_typed_code() {
    let text =
        "float sq(float v) { return v * v; }\nsurface s(float Kd = 1;)\n{\n    float x = 1;\n    Ci = diff$0\n}\n";
    let items = complete(text);
    let diffuse = find(&items, "diffuse");
    assert_eq!(diffuse.kind, Some(CompletionItemKind::FUNCTION));
    assert_eq!(diffuse.detail.as_deref(), Some("color diffuse(normal)"));
    assert!(diffuse.documentation.is_some());
    assert_eq!(find(&items, "P").detail.as_deref(), Some("varying point"));
    assert_eq!(find(&items, "x").detail.as_deref(), Some("float"));
    assert_eq!(find(&items, "Kd").detail.as_deref(), Some("float"));
    assert!(find(&items, "sq").detail.as_deref().is_some_and(|d| d.starts_with("float sq(")));
    for keyword in ["float", "if", "illuminance", "uniform"] {
        find(&items, keyword);
    }
    // Surface globals only, and no shader kinds inside a shader (`surface` is also a built-in).
    let labels: Vec<&str> = items.iter().map(|i| i.label.as_str()).collect();
    assert!(!labels.contains(&"Ps") && !labels.contains(&"imager"));
}

#[test]
fn completion_sees_locals_declared_before_the_cursor_in_enclosing_blocks() {
    let text = "surface s()\n{\n    float a = 1;\n    {\n        float b = 2;\n    }\n    {\n        float c = 3;\n        Ci = $0;\n        float d = 4;\n    }\n}\n";
    let labels = labels(text);
    assert!(labels.contains(&"a".to_string()) && labels.contains(&"c".to_string()));
    assert!(!labels.contains(&"b".to_string()) && !labels.contains(&"d".to_string()));
}

#[test]
fn completion_offers_macros_defined_before_the_cursor_and_light_globals_in_lights() {
    let text = "#define GAIN 2\n#define SQ(x) ((x)*(x))\nlight l() { Cl = GA$0; }\n#define LATE 1\n";
    let items = complete(text);
    assert_eq!(find(&items, "GAIN").detail.as_deref(), Some("#define GAIN 2"));
    assert_eq!(find(&items, "SQ").detail.as_deref(), Some("#define SQ(x) ((x)*(x))"));
    find(&items, "Ps");
    assert!(!items.iter().any(|i| i.label == "LATE"));
}

#[test]
fn completion_is_quiet_in_comments_strings_numbers_and_new_names() {
    for text in [
        "// diff$0\nsurface s() {}",
        "/* diff$0 */ surface s() {}",
        "surface s() { printf(\"diff$0\"); }",
        "surface s() { float x = 1.5$0; }",
        "surface s() { float dif$0 }",
        "#include \"di$0",
    ] {
        assert!(labels(text).is_empty(), "{text}");
    }
    assert!(labels("#if$0").contains(&"ifdef".to_string()));
    assert!(labels("#define KD 1\n#ifdef K$0").contains(&"KD".to_string()));
    assert!(labels("/* done */$0").contains(&"surface".to_string()));
}

#[test]
fn completion_never_panics_on_garbage() {
    for text in ["$0", "}}}$0", "surface$0", "surface s( float$0", "\u{e9}\u{1d11e}$0 (", "#$0", "\"$0", "/*$0"] {
        let _ = complete(text);
        let _ = with_cursor(&[("/t/x.sl", text)], super::signature_help);
    }
}

fn help(text: &str) -> Option<(Vec<String>, u32, u32)> {
    let help = with_cursor(&[("/t/x.sl", text)], super::signature_help)?;
    let labels = help.signatures.iter().map(|s| s.label.clone()).collect();
    Some((labels, help.active_signature?, help.active_parameter?))
}

#[test]
fn signature_help_counts_top_level_commas() {
    let (labels, signature, parameter) = help("surface s() { Ci = specular(N, normalize(-I), $0) }").unwrap();
    assert_eq!(labels, ["color specular(normal, vector, float)"]);
    assert_eq!((signature, parameter), (0, 2));
    // Commas in nested calls, strings and comments do not count.
    let (_, _, parameter) = help("surface s() { Ci = mix(f(1, 2), \"a,b\" /* , */, $0").unwrap();
    assert_eq!(parameter, 2);
    assert!(help("surface s() { Ci = diffuse(N)$0; }").is_none());
    assert!(help("surface s() { Ci = 1; $0 }").is_none());
}

#[test]
fn signature_help_picks_an_overload_that_takes_the_arguments() {
    let (labels, signature, _) = help("surface s() { float f = noise(1, $0").unwrap();
    assert!(labels.len() > 1);
    assert_eq!(labels[signature as usize], "float|color|point|vector noise(float, float)");
}

#[test]
fn signature_help_labels_parameters_by_offsets() {
    let help = with_cursor(&[("/t/x.sl", "surface s() { Ci = texture(\"m\", s, $0")], |ctx, position| {
        super::signature_help(ctx, position)
    })
    .unwrap();
    let signature = &help.signatures[help.active_signature.unwrap() as usize];
    let params = signature.parameters.as_ref().unwrap();
    let texts: Vec<&str> = params
        .iter()
        .map(|p| match p.label {
            ParameterLabel::LabelOffsets([a, b]) => &signature.label[a as usize..b as usize],
            ParameterLabel::Simple(_) => "?",
        })
        .collect();
    assert_eq!(texts.first(), Some(&"string"));
    assert_eq!(texts.last(), Some(&"[\"name\", value ...]"));
}

#[test]
fn signature_help_for_user_functions_macros_and_light_loops() {
    let text = "float sq(float v; uniform float w) { return v * w; }\nsurface s() { Ci = sq(1, $0";
    assert_eq!(help(text).unwrap(), (vec!["float sq(float v, uniform float w)".to_string()], 0, 1));
    let text = "#define SQ(a, b) ((a)*(b))\nsurface s() { Ci = SQ($0";
    assert_eq!(help(text).unwrap(), (vec!["SQ(a, b)".to_string()], 0, 0));
    let (labels, signature, parameter) = help("surface s() { illuminance(P, N, $0").unwrap();
    assert_eq!(
        (labels[signature as usize].as_str(), parameter),
        ("illuminance(point position, vector axis, float angle)", 2)
    );
    let text = "surface s() { float inner(float q) { return q; } Ci = inner($0";
    assert_eq!(help(text).unwrap().0, ["float inner(float q)"]);
}
