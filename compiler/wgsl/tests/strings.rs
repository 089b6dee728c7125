//! Compile-time strings and guard switches in the WGSL back end: `printf` generates nothing, `match`,
//! `concat`, `format` and string comparisons of constants fold (with shadeops' own functions), a refused
//! construct behind a float switch that is off is not generated (the module assumes the switch), and a string
//! the generator cannot know is still refused.

use std::path::Path;
use std::sync::Arc;

use db::RootDatabase;
use hir::TypedShader;
use wgsl::{Options, ShaderRef, generate};

/// The shaders of one RSL text, typed.
fn shaders(name: &str, text: &str) -> Vec<Arc<TypedShader>> {
    let mut db = RootDatabase::default();
    let path = db::normalize(&std::env::temp_dir().join(format!("relit-wgsl-strings-{name}.sl")));
    let file = db.set_file(&path, text.as_bytes());
    db::load_missing_headers(&mut db, &[file], |p: &Path| std::fs::read(p).ok());
    let errors: Vec<_> =
        db::file_diagnostics(&db, file).iter().filter(|d| d.severity == syntax::Severity::Error).cloned().collect();
    assert!(errors.is_empty(), "{errors:?}");
    db::shaders(&db, file).iter().map(|loc| db::check_shader(&db, *loc).clone()).collect()
}

const SURFACE: &str = r#"
surface lit() { Ci = 0; illuminance(P) { Ci += Cl; } }
"#;

/// The light part of a module (the prelude is the same everywhere).
fn light_text(source: &str) -> &str {
    let start = source.find("// The light shader").expect("a light");
    let end = source[start..]
        .find("// The light shader")
        .map_or(source.len(), |_| source[start..].find("\n}\n").map_or(source.len(), |e| start + e + 3));
    &source[start..end]
}

fn module(light: &str, options: &Options) -> Result<wgsl::Module, Vec<wgsl::Unsupported>> {
    let s = shaders("surface", SURFACE);
    let l = shaders("light", light);
    generate(&s[0], &[&*l[0]], options)
}

const SWITCHED: &str = r#"
light switched(float intensity = 1; string mode = "soft"; string __category = "shadowkey";
               uniform float raytraceshadows = 0; uniform float debug = 0;
               string maps[2] = { "", "" };)
{
    float k = 1, i = 0;
    printf("switched: %f %s\n", intensity, mode);
    printf("side effect %f\n", i += 1);
    if (match("^shadow", __category) != 0)
        k = 0.5;
    if (concat(mode, "er") == "softer" && format("%s-%g", mode, 2) == "soft-2")
        k *= 3;
    if (debug > 1) {
        string who = "";
        attribute("identifier:name", who);
        printf("%s\n", who);
    }
    for (i = 0; i < 2; i += 1) {
        if (maps[i] == "")
            continue;
        k *= shadow(maps[i], Ps);
    }
    if (raytraceshadows != 0)
        k *= 1 - shadow("raytrace", Ps, "samples", 4);
    illuminate(P) {
        Cl = k * intensity;
    }
}
"#;

#[test]
fn printf_and_constant_strings_fold() {
    let m = module(SWITCHED, &Options::default()).unwrap_or_else(|e| panic!("{e:?}"));
    let light = light_text(&m.source);
    // The assumed switches: the branches they decide held `attribute` and a ray-traced shadow.
    let assumed: Vec<(&str, f32)> = m.assumed.iter().map(|(_, n, v)| (n.as_str(), *v)).collect();
    assert_eq!(assumed, vec![("debug", 0.0), ("raytraceshadows", 0.0)]);
    insta::assert_snapshot!("switched_light", light);
}

#[test]
fn a_switch_that_is_on_keeps_the_refusal() {
    let options =
        Options { float_params: vec![(ShaderRef::Light(0), "raytraceshadows".into(), 1.0)], ..Options::default() };
    let refused = module(SWITCHED, &options).expect_err("ray tracing is reached");
    assert_eq!(refused.len(), 1, "{refused:?}");
    assert!(refused[0].reason.starts_with("`shadow` cannot run on the GPU"), "{refused:?}");
    // A bound shadow map (not "") reaches `shadow(maps[i], …)`, whose name is chosen at run time.
    let options = Options {
        string_array_params: vec![(ShaderRef::Light(0), "maps".into(), vec!["".into(), "key.shd".into()])],
        ..Options::default()
    };
    let generated = module(SWITCHED, &options).expect("the map is chosen at run time among the array's names");
    assert_eq!(generated.textures, ["key.shd"], "the empty name is no map");
    assert!(generated.source.contains(" = RSL_NO_MAP;"), "the map is chosen at run time");
    // A name that is not one of a few known strings stays refused.
    let unknown = SWITCHED.replace("k *= shadow(maps[i], Ps);", "k *= shadow(concat(maps[i], \".shd\"), Ps);");
    let refused = module(&unknown, &options).expect_err("the name is computed");
    assert!(
        refused.iter().any(|u| u.reason.starts_with("`shadow` on the GPU: the map name must be one of a few strings")),
        "{refused:?}"
    );
}

#[test]
fn a_string_not_known_at_generation_is_refused() {
    let light = r#"
light unknown(float intensity = 1;)
{
    string who = "cold";
    if (intensity > 1)
        who = "hot";
    float k = match("^h", who);
    string s = format("%s!", who);
    illuminate(P) { Cl = k * intensity; }
}
"#;
    let refused = module(light, &Options::default()).expect_err("who is not a constant");
    let reasons: Vec<&str> = refused.iter().map(|u| u.reason.as_str()).collect();
    assert_eq!(reasons.len(), 2, "{reasons:?}");
    assert!(reasons[0].starts_with("`match` cannot run on the GPU: it processes strings that are not known"));
    assert!(reasons[1].starts_with("`format` cannot run on the GPU"));
    // A bad pattern is the interpreter's runtime error: not folded either.
    let bad = r#"
light bad(float intensity = 1;) { float k = match("a(", "a"); illuminate(P) { Cl = k * intensity; } }
"#;
    let refused = module(bad, &Options::default()).expect_err("a bad pattern");
    assert!(refused[0].reason.starts_with("`match`"), "{refused:?}");
}
