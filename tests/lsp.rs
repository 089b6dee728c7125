//! Protocol tests of `relit lsp`, driven over stdio as an editor would: the handshake, diagnostics on open and
//! change, semantic tokens and hovers on corpus shaders (snapshots), the editable toggle changing the tokens,
//! include paths from every configuration source, cancellation, caught panics, and random edits with no crash.

#[path = "lsp/client.rs"]
mod client;

use std::path::{Path, PathBuf};

use client::{Client, capabilities, decode_tokens, uri};
use serde_json::{Value, json};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn corpus(path: &str) -> PathBuf {
    root().join("corpus/shaders").join(path)
}

fn include_options() -> Value {
    let folders = [corpus("include"), corpus("production/include")];
    json!({ "includePaths": folders.iter().map(|f| f.display().to_string()).collect::<Vec<_>>() })
}

/// The token type and modifier names of the server's legend.
struct Legend {
    types: Vec<String>,
    modifiers: Vec<String>,
}

impl Legend {
    fn of(initialize: &Value) -> Legend {
        let legend = &initialize["capabilities"]["semanticTokensProvider"]["legend"];
        let names = |key: &str| -> Vec<String> {
            legend[key].as_array().into_iter().flatten().filter_map(|v| v.as_str().map(str::to_string)).collect()
        };
        Legend { types: names("tokenTypes"), modifiers: names("tokenModifiers") }
    }
}

/// One decoded token with its text.
struct Token {
    line: u32,
    start: u32,
    text: String,
    kind: String,
    modifiers: Vec<String>,
}

fn tokens(client: &mut Client, legend: &Legend, uri: &str, text: &str) -> Vec<Token> {
    let result = client.request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } })).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    decode_tokens(result["data"].as_array().unwrap())
        .into_iter()
        .map(|(line, start, len, kind, bits)| {
            // Test texts are ASCII on the lines with tokens, so UTF-16 columns are byte columns.
            let source = lines.get(line as usize).copied().unwrap_or("");
            let text = source.get(start as usize..(start + len) as usize).unwrap_or("?").to_string();
            let modifiers =
                (0..32).filter(|b| bits & (1 << b) != 0).map(|b| legend.modifiers[b as usize].clone()).collect();
            Token { line, start, text, kind: legend.types[kind as usize].clone(), modifiers }
        })
        .collect()
}

fn render_tokens(tokens: &[Token]) -> String {
    tokens
        .iter()
        .map(|t| format!("{}:{} {:?} {} [{}]\n", t.line + 1, t.start + 1, t.text, t.kind, t.modifiers.join(" ")))
        .collect()
}

fn position_of(text: &str, needle: &str) -> Value {
    let offset = text.find(needle).unwrap_or_else(|| panic!("`{needle}` not in the text"));
    let line = text[..offset].matches('\n').count();
    let column = offset - text[..offset].rfind('\n').map_or(0, |i| i + 1);
    json!({ "line": line, "character": column })
}

fn hover(client: &mut Client, uri: &str, text: &str, needle: &str) -> String {
    let params = json!({ "textDocument": { "uri": uri }, "position": position_of(text, needle) });
    let result = client.request("textDocument/hover", params).unwrap();
    result["contents"]["value"].as_str().unwrap_or_default().to_string()
}

fn errors(diagnostics: &[Value]) -> Vec<&Value> {
    diagnostics.iter().filter(|d| d["severity"] == 1).collect()
}

/// Opens a corpus shader and waits for its first diagnostics, which must hold no error; returns its URI and text.
fn open_clean(client: &mut Client, shader: &str) -> (String, String) {
    let path = corpus(shader);
    let text = std::fs::read_to_string(&path).unwrap();
    let uri = uri(&path);
    client.open(&uri, &text);
    let diagnostics = client.diagnostics(&uri, 1);
    assert!(errors(&diagnostics).is_empty(), "{shader}: {diagnostics:#?}");
    (uri, text)
}

#[test]
fn handshake_negotiates_the_encoding_and_advertises_the_dynamic_and_cached_modifiers() {
    let (client, init) = Client::start(&root(), json!({}), capabilities(true));
    assert_eq!(init["capabilities"]["positionEncoding"], "utf-8");
    let legend = Legend::of(&init);
    assert!(legend.modifiers.iter().any(|m| m == "dynamic"), "{:?}", legend.modifiers);
    assert!(legend.modifiers.iter().any(|m| m == "cached"), "{:?}", legend.modifiers);
    assert_eq!(init["capabilities"]["executeCommandProvider"]["commands"], json!(["relit.toggleEditable"]));
    client.shutdown();
    let (client, init) = Client::start(&root(), json!({}), capabilities(false));
    assert_eq!(init["capabilities"]["positionEncoding"], "utf-16");
    client.shutdown();
}

#[test]
fn plastic_tokens_and_hovers_match_their_snapshots() {
    let (mut client, init) = Client::start(&root(), include_options(), capabilities(false));
    let legend = Legend::of(&init);
    let (uri, text) = open_clean(&mut client, "standard/plastic.sl");
    let tokens = tokens(&mut client, &legend, &uri, &text);
    insta::assert_snapshot!("plastic_tokens", render_tokens(&tokens));
    let mut hovers = String::new();
    for needle in ["diffuse(Nf)", "Kd * diffuse", "specular(Nf", "roughness);", "Nf = RELIT_NF"] {
        hovers += &format!("## hover on `{needle}`\n{}\n\n", hover(&mut client, &uri, &text, needle));
    }
    insta::assert_snapshot!("plastic_hovers", hovers);
    client.shutdown();
}

#[test]
fn parquet_floor_hovers_and_dynamic_lines_match_their_snapshots() {
    let (mut client, init) = Client::start(&root(), include_options(), capabilities(false));
    let legend = Legend::of(&init);
    let (uri, text) = open_clean(&mut client, "production/parquet_floor.sl");
    // The lines with dynamic tokens, each with its dynamic tokens: a compact picture of the region.
    let tokens = tokens(&mut client, &legend, &uri, &text);
    let mut lines = String::new();
    let mut last = u32::MAX;
    for t in tokens.iter().filter(|t| t.modifiers.iter().any(|m| m == "dynamic")) {
        if t.line != last {
            lines += &format!("\n{:>3}:", t.line + 1);
            last = t.line;
        }
        lines += &format!(" {}", t.text);
    }
    insta::assert_snapshot!("parquet_floor_dynamic_lines", lines.trim_start());
    let mut hovers = String::new();
    for needle in [
        "illuminance(P, Nf",
        "lightsource(\"__nonspecular\"",
        "calculatenormal(Pb)",
        "Cvarn += ",
        "varnishcolor * Cvarn",
    ] {
        hovers += &format!("## hover on `{needle}`\n{}\n\n", hover(&mut client, &uri, &text, needle));
    }
    insta::assert_snapshot!("parquet_floor_hovers", hovers);
    client.shutdown();
}

#[test]
fn dynamic_covers_the_illumination_calls_and_a_minority_of_tokens() {
    let (mut client, init) = Client::start(&root(), include_options(), capabilities(false));
    let legend = Legend::of(&init);
    for shader in ["standard/plastic.sl", "standard/matte.sl", "production/parquet_floor.sl"] {
        let (uri, text) = open_clean(&mut client, shader);
        let tokens = tokens(&mut client, &legend, &uri, &text);
        let dynamic: Vec<&Token> = tokens.iter().filter(|t| t.modifiers.iter().any(|m| m == "dynamic")).collect();
        let illumination: Vec<&Token> = tokens
            .iter()
            .filter(|t| ["diffuse", "specular", "illuminance", "phong", "ambient"].contains(&t.text.as_str()))
            .filter(|t| t.kind == "function" || t.kind == "keyword")
            .collect();
        assert!(!illumination.is_empty(), "{shader}: no illumination call found");
        for t in &illumination {
            if t.text != "ambient" {
                assert!(
                    t.modifiers.iter().any(|m| m == "dynamic"),
                    "{shader}:{}:{} `{}` is not dynamic",
                    t.line + 1,
                    t.start + 1,
                    t.text
                );
            }
        }
        assert!(
            dynamic.len() * 2 < tokens.len(),
            "{shader}: {} of {} tokens dynamic, not a minority",
            dynamic.len(),
            tokens.len()
        );
    }
    client.shutdown();
}

#[test]
fn making_kd_editable_grows_the_dynamic_region_and_refreshes_the_editor() {
    let (mut client, init) = Client::start(&root(), include_options(), capabilities(false));
    let legend = Legend::of(&init);
    let (uri, text) = open_clean(&mut client, "standard/plastic.sl");
    let count_dynamic = |tokens: &[Token]| tokens.iter().filter(|t| t.modifiers.iter().any(|m| m == "dynamic")).count();
    let before = count_dynamic(&tokens(&mut client, &legend, &uri, &text));
    let lenses = client.request("textDocument/codeLens", json!({ "textDocument": { "uri": uri } })).unwrap();
    let kd = lenses
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["command"]["arguments"][2] == "Kd")
        .expect("a code lens on Kd")
        .clone();
    assert!(kd["command"]["title"].as_str().unwrap().contains("editable"), "{kd}");
    assert_eq!(kd["command"]["arguments"][1], "plastic");
    let params = json!({ "command": kd["command"]["command"], "arguments": kd["command"]["arguments"] });
    client.request("workspace/executeCommand", params).expect("the toggle succeeds");
    let profile = client.wait_notification("relit/profile", |p| p["shader"] == "plastic");
    assert_eq!(profile["parameter"], "Kd");
    for refresh in ["workspace/semanticTokens/refresh", "workspace/codeLens/refresh", "workspace/inlayHint/refresh"] {
        // The refresh requests were sent before the answer to executeCommand; the client has seen them by now.
        assert!(
            client.server_requests.iter().any(|m| m == refresh),
            "{refresh} not sent: {:?}",
            client.server_requests
        );
    }
    let after = count_dynamic(&tokens(&mut client, &legend, &uri, &text));
    assert!(after > before, "dynamic tokens {before} → {after}: the region did not grow");
    let lenses = client.request("textDocument/codeLens", json!({ "textDocument": { "uri": uri } })).unwrap();
    let kd = lenses.as_array().unwrap().iter().find(|l| l["command"]["arguments"][2] == "Kd").unwrap().clone();
    assert!(kd["command"]["title"].as_str().unwrap().contains("fixed"), "{kd}");
    // And back: the region shrinks to what it was.
    let params = json!({ "command": kd["command"]["command"], "arguments": kd["command"]["arguments"] });
    client.request("workspace/executeCommand", params).unwrap();
    assert_eq!(count_dynamic(&tokens(&mut client, &legend, &uri, &text)), before);
    client.shutdown();
}

/// A CRLF document with a comment in 'é' and '𝄞' before the code: the hover lands on `diffuse` at the column
/// each encoding counts (UTF-16: '𝄞' is two units; UTF-8: bytes), and the semantic token for it starts there.
#[test]
fn positions_are_exact_with_crlf_and_non_ascii_text_in_both_encodings() {
    let text = "surface s(float Kd = 1) {\r\n    /* é𝄞 */ Ci = Kd * diffuse(normalize(N));\r\n}\r\n";
    let line = "    /* é𝄞 */ Ci = Kd * diffuse(normalize(N));";
    let byte = line.find("diffuse").unwrap();
    for (utf8, column) in [(false, line[..byte].encode_utf16().count()), (true, byte)] {
        let (mut client, init) = Client::start(&root(), json!({}), capabilities(utf8));
        let legend = Legend::of(&init);
        let uri = "file:///tmp/relit-lsp-positions.sl";
        client.open(uri, text);
        let params = json!({ "textDocument": { "uri": uri }, "position": { "line": 1, "character": column } });
        let hover = client.request("textDocument/hover", params).unwrap();
        let value = hover["contents"]["value"].as_str().unwrap_or_default();
        assert!(value.contains("diffuse("), "utf8={utf8}: {value}");
        assert_eq!(hover["range"]["start"], json!({ "line": 1, "character": column }), "utf8={utf8}");
        let data =
            client.request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } })).unwrap();
        let tokens = decode_tokens(data["data"].as_array().unwrap());
        let function = legend.types.iter().position(|t| t == "function").unwrap() as u32;
        assert!(
            tokens
                .iter()
                .any(|&(l, start, len, kind, _)| l == 1 && start == column as u32 && len == 7 && kind == function),
            "utf8={utf8}: no `diffuse` token at 2:{column}: {tokens:?}"
        );
        client.shutdown();
    }
}

#[test]
fn include_paths_come_from_initialization_options_workspace_configuration_and_relit_toml() {
    let dir = std::env::temp_dir().join(format!("relit-lsp-includes-{}", std::process::id()));
    for sub in ["a", "b", "c"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        std::fs::write(dir.join(sub).join(format!("{sub}.h")), format!("#define {}_VALUE 1\n", sub.to_uppercase()))
            .unwrap();
    }
    std::fs::write(dir.join("relit.toml"), "include_paths = [\"c\"]\n").unwrap();
    let shader =
        "#include \"a.h\"\n#include \"b.h\"\n#include \"c.h\"\nsurface s() { Ci = A_VALUE + B_VALUE + C_VALUE; }\n";
    let (mut client, _) = Client::start(&dir, json!({ "includePaths": ["a"] }), capabilities(false));
    client.workspace_settings = json!({ "includePaths": [dir.join("b").display().to_string()] });
    // The server asks for the configuration after `initialized`; let it, then tell it the settings changed.
    client.notify("workspace/didChangeConfiguration", json!({ "settings": {} }));
    let uri = uri(&dir.join("s.sl"));
    client.open(&uri, shader);
    // The first publication may come before the client's configuration arrives; the server publishes again when
    // it does, and one of the next few publications must be clean.
    let mut diagnostics = client.diagnostics(&uri, 1);
    for _ in 0..4 {
        if errors(&diagnostics).is_empty() {
            break;
        }
        diagnostics = client.diagnostics(&uri, 1);
    }
    assert!(errors(&diagnostics).is_empty(), "{diagnostics:#?}");
    client.shutdown();
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_header_changed_on_disk_is_read_again_when_the_client_reports_it() {
    let dir = std::env::temp_dir().join(format!("relit-lsp-watch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let header = dir.join("h.h");
    std::fs::write(&header, "#define VALUE 1\n").unwrap();
    let (mut client, _) = Client::start(&dir, json!({}), capabilities(false));
    let uri = uri(&dir.join("s.sl"));
    client.open(&uri, "#include \"h.h\"\nsurface s() { Ci = VALUE; }\n");
    assert!(errors(&client.diagnostics(&uri, 1)).is_empty());
    std::fs::write(&header, "#define OTHER 1\n").unwrap();
    let changes = json!({ "changes": [{ "uri": client::uri(&header), "type": 2 }] });
    client.notify("workspace/didChangeWatchedFiles", changes);
    // Publications already on their way (after the configuration arrived) may come first and be clean.
    let names_value = |d: &Vec<Value>| errors(d).iter().any(|e| e["message"].as_str().unwrap_or("").contains("VALUE"));
    let mut diagnostics = client.diagnostics(&uri, 1);
    for _ in 0..4 {
        if names_value(&diagnostics) {
            break;
        }
        diagnostics = client.diagnostics(&uri, 1);
    }
    assert!(names_value(&diagnostics), "{diagnostics:#?}");
    client.shutdown();
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn cancelled_requests_are_answered_and_the_server_keeps_serving() {
    let (mut client, _) = Client::start(&root(), include_options(), capabilities(false));
    let path = corpus("library/studio_a/uberlight_big.sl");
    let text = std::fs::read_to_string(&path).unwrap();
    let uri = uri(&path);
    client.open(&uri, &text);
    let ids: Vec<_> = (0..20)
        .map(|_| client.send_request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } })))
        .collect();
    for id in &ids {
        let id_value = serde_json::to_value(id).unwrap();
        client.notify("$/cancelRequest", json!({ "id": id_value }));
    }
    for id in &ids {
        // Each request gets exactly one answer: its tokens, or "cancelled" (-32800).
        match client.wait_response(id) {
            Ok(result) => assert!(result["data"].is_array()),
            Err((code, _)) => assert_eq!(code, -32800),
        }
    }
    let result = client.request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } }));
    assert!(result.unwrap()["data"].as_array().is_some_and(|d| !d.is_empty()));
    client.shutdown();
}

#[test]
fn a_panic_inside_a_request_is_reported_and_the_server_keeps_serving() {
    let (mut client, _) =
        Client::start_with_env(&root(), json!({}), capabilities(false), &[("RELIT_LSP_TEST_PANIC", "1")]);
    let uri = "file:///tmp/relit-panic.sl";
    client.open(uri, "surface s() { Ci = 1; }");
    let error = client.request("relit/testPanic", json!({ "textDocument": { "uri": uri } })).unwrap_err();
    assert_eq!(error.0, -32603, "{error:?}");
    assert!(error.1.contains("internal error"), "{error:?}");
    let symbols = client.request("textDocument/documentSymbol", json!({ "textDocument": { "uri": uri } })).unwrap();
    assert!(symbols.as_array().is_some_and(|s| !s.is_empty()), "{symbols}");
    client.shutdown();
}

#[test]
fn garbage_and_a_50000_line_file_get_answers() {
    let (mut client, _) = Client::start(&root(), json!({}), capabilities(false));
    let mut rng = fastrand::Rng::with_seed(7);
    let garbage: String = (0..20_000).map(|_| char::from_u32(rng.u32(0..0x3000)).unwrap_or('\u{fffd}')).collect();
    let big: String = (0..50_000).map(|i| format!("float f{i}(float x) {{ return x * {i}; }}\n")).collect::<String>()
        + "surface big(float Kd = 1) { Ci = Kd * diffuse(N); }\n";
    for (name, text) in [("garbage.sl", garbage), ("big.sl", big)] {
        let uri = format!("file:///tmp/relit-lsp-{name}");
        client.open(&uri, &text);
        client.diagnostics(&uri, 1);
        for method in ["textDocument/semanticTokens/full", "textDocument/foldingRange", "textDocument/documentSymbol"] {
            let result = client.request(method, json!({ "textDocument": { "uri": uri } }));
            assert!(result.is_ok(), "{name}: {method}: {result:?}");
        }
        let position = json!({ "line": 3, "character": 5 });
        for method in ["textDocument/hover", "textDocument/completion", "textDocument/definition"] {
            let params = json!({ "textDocument": { "uri": uri }, "position": position });
            let result = client.request(method, params);
            assert!(result.is_ok(), "{name}: {method}: {result:?}");
        }
    }
    client.shutdown();
}

/// Applies an LSP change (ASCII text, so UTF-16 columns are byte columns) to `text`.
fn apply(text: &mut String, start: usize, end: usize, insert: &str) {
    text.replace_range(start..end, insert);
}

#[test]
fn a_thousand_random_edits_get_answers_throughout() {
    let (mut client, _) = Client::start(&root(), include_options(), capabilities(false));
    let path = corpus("standard/plastic.sl");
    let mut text = std::fs::read_to_string(&path).unwrap();
    let uri = uri(&path);
    client.open(&uri, &text);
    let mut rng = fastrand::Rng::with_seed(2026);
    let pieces = [
        "(",
        ")",
        "{",
        "}",
        ";",
        "diffuse(",
        "Nf",
        " + ",
        "#define X(a) a*",
        "\"",
        "/*",
        "*/",
        "\n",
        "illuminance(P) {",
        "Kd",
        "1.5e",
        "\u{e9}",
    ];
    let methods =
        ["textDocument/semanticTokens/full", "textDocument/hover", "textDocument/codeLens", "textDocument/inlayHint"];
    for version in 2..1002 {
        let start = rng.usize(0..=text.len());
        let start = (0..=start).rev().find(|&i| text.is_char_boundary(i)).unwrap();
        let end = (start + rng.usize(0..4)).min(text.len());
        let end = (end..=text.len()).find(|&i| text.is_char_boundary(i)).unwrap();
        let insert = if rng.bool() { pieces[rng.usize(0..pieces.len())] } else { "" };
        // UTF-16 positions: the only non-ASCII piece is 'é', one unit; compute columns in UTF-16 units.
        let range = json!({ "start": utf16_position(&text, start), "end": utf16_position(&text, end) });
        apply(&mut text, start, end, insert);
        client.notify(
            "textDocument/didChange",
            json!({ "textDocument": { "uri": uri, "version": version }, "contentChanges": [{ "range": range, "text": insert }] }),
        );
        let method = methods[version as usize % methods.len()];
        let offset = rng.usize(0..=text.len());
        let offset = (0..=offset).rev().find(|&i| text.is_char_boundary(i)).unwrap();
        let params = json!({
            "textDocument": { "uri": uri },
            "position": utf16_position(&text, offset),
            "range": { "start": { "line": 0, "character": 0 }, "end": utf16_position(&text, text.len()) },
        });
        match client.request(method, params) {
            Ok(_) => {}
            // An edit may overtake a request; the server then says the content changed.
            Err((code, message)) => assert_eq!(code, -32801, "{method} at version {version}: {message}"),
        }
    }
    // The server's text is the client's: the diagnostics are for the last version, and its tokens equal those of
    // a fresh document opened with the client's text.
    client.diagnostics(&uri, 1001);
    let full = |client: &mut Client, uri: &str| {
        client.request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } })).unwrap()["data"]
            .clone()
    };
    let edited = full(&mut client, &uri);
    let fresh = uri.replace("plastic.sl", "plastic_copy.sl");
    client.open(&fresh, &text);
    assert_eq!(edited, full(&mut client, &fresh), "the server's text differs from the client's after 1,000 edits");
    client.shutdown();
}

fn utf16_position(text: &str, offset: usize) -> Value {
    let line = text[..offset].matches('\n').count();
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let column: usize = text[line_start..offset].encode_utf16().count();
    json!({ "line": line, "character": column })
}
