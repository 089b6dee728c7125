//! The proof of light additivity (`specialize::light_additivity`) on small surfaces, one per rule: the shapes
//! that must be proven additive, and the constructs that must be refused, each with a reason that names it and
//! the place it points at (a snapshot of the reasons, as a compiler developer reads them).

use std::fmt::Write as _;

use specialize::{Additivity, SurfaceReads, light_additivity, light_additivity_with};

/// The verdict on the one shader of `src`, and the source text of the place a refusal points at.
fn verdict(src: &str) -> (Additivity, Option<String>) {
    let parse = syntax::parse_file(src);
    assert!(parse.errors().is_empty(), "syntax errors: {:?}", parse.errors());
    let file = parse.tree();
    let lowered = hir::lower_shader(&file, 0);
    let typed = hir::check_shader(&lowered);
    let errors: Vec<_> = typed.diagnostics.iter().filter(|d| d.severity == syntax::Severity::Error).collect();
    assert!(errors.is_empty(), "check errors: {errors:?}");
    let verdict = light_additivity(&typed);
    let place = match &verdict {
        Additivity::NotAdditive { expr: Some(e), .. } => Some(lowered.source_map.expr_range(&typed.body, *e)),
        Additivity::NotAdditive { stmt: Some(s), .. } => Some(lowered.source_map.stmt_range(*s)),
        _ => None,
    };
    let place = place.map(|r| src[r].split_whitespace().collect::<Vec<_>>().join(" "));
    (verdict, place)
}

/// The checked shader of `src` (no errors).
fn typed(src: &str) -> hir::TypedShader {
    let parse = syntax::parse_file(src);
    assert!(parse.errors().is_empty(), "syntax errors: {:?}", parse.errors());
    let typed = hir::check_shader(&hir::lower_shader(&parse.tree(), 0));
    assert!(!typed.diagnostics.iter().any(|d| d.severity == syntax::Severity::Error), "{:?}", typed.diagnostics);
    typed
}

fn additive(src: &str) {
    let (v, _) = verdict(src);
    assert_eq!(v, Additivity::Additive, "{src}");
}

/// Asserts a refusal whose reason mentions each of `words`; the reason and the place's text.
fn not_additive(src: &str, words: &[&str]) -> (String, String) {
    match verdict(src) {
        (Additivity::NotAdditive { reason, .. }, place) => {
            for w in words {
                assert!(reason.contains(w), "reason {reason:?} does not mention {w:?}");
            }
            (reason, place.unwrap_or_else(|| "<no place>".into()))
        }
        (Additivity::Additive, _) => panic!("proven additive:\n{src}"),
    }
}

/// A surface with the standard header and `body` as its body.
fn surface(body: &str) -> String {
    format!(
        "surface s(float Ka = 1, Kd = .5, Ks = .5, roughness = .1; color specularcolor = 1)\n{{\n\
         normal Nf = faceforward(normalize(N), I);\nvector V = -normalize(I);\n{body}\n}}\n"
    )
}

#[test]
fn matte_and_plastic_are_additive() {
    additive(&surface("Oi = Os; Ci = Os * Cs * (Ka * ambient() + Kd * diffuse(Nf));"));
    additive(&surface(
        "Oi = Os;\n\
         Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * specular(Nf, V, roughness));",
    ));
}

#[test]
fn an_accumulator_with_per_light_conditions_and_lightsource_is_additive() {
    additive(&surface(
        "color C = 0, spec = 0;\nfloat nd;\nvector H;\n\
         illuminance(P, Nf, PI / 2) {\n\
             nd = 0;\n\
             lightsource(\"__nondiffuse\", nd);\n\
             H = normalize(normalize(L) + V);\n\
             if (nd < 1) {\n\
                 float k = (1 - nd) * (normalize(L) . Nf);\n\
                 if (k <= 0) continue;\n\
                 C += Cl * k;\n\
             }\n\
             spec = spec + Cl * pow(max(0, Nf . H), 1 / roughness);\n\
         }\n\
         Oi = Os; Ci = Os * (Cs * C + Ks * spec);",
    ));
}

#[test]
fn element_accumulators_counters_and_reversed_sums_are_additive() {
    additive(&surface(
        "color a[2] = {0, 0}; float n = 0; color r = 0;\n\
         illuminance(P, Nf, PI / 2) { a[0] += Cl; a[1] -= 0.5 * Cl; n++; r = Cl * Kd + r; }\n\
         Oi = Os; Ci = Cs * (a[0] + a[1] + r) + n * 0.01;",
    ));
}

#[test]
fn a_helper_with_the_loop_and_an_output_accumulator_is_additive() {
    additive(
        "color wrapped(normal Nn; float wrap) {\n\
             color C = 0;\n\
             extern point P;\n\
             illuminance(P, Nn, PI) {\n\
                 float d = ((normalize(L) . Nn) + wrap) / (1 + wrap);\n\
                 C += Cl * max(0, d);\n\
             }\n\
             return C;\n\
         }\n\
         void lobes(normal Nn; vector V; output color diff; output color spec) {\n\
             diff = 0; spec = 0;\n\
             illuminance(P, Nn, PI / 2) {\n\
                 vector Ln = normalize(L);\n\
                 diff += Cl * (Ln . Nn);\n\
                 spec += Cl * specularbrdf(Ln, Nn, V, 0.2);\n\
             }\n\
         }\n\
         surface s(float Kd = .5) {\n\
             normal Nf = faceforward(normalize(N), I);\n\
             color d, sp;\n\
             lobes(Nf, -normalize(I), d, sp);\n\
             Oi = Os; Ci = Os * Cs * (Kd * wrapped(Nf, 0.3) + d) + sp;\n\
         }\n",
    );
}

#[test]
fn mix_with_a_free_weight_an_emissive_term_and_free_branches_are_additive() {
    additive(&surface("Ci = mix(Cs, diffuse(Nf), 0.3);"));
    additive(&surface("color glow = Cs * 0.2; Ci = Os * (Cs * diffuse(Nf) + glow) + 0.5;"));
    additive(&surface(
        "color c = 0;\nif (s > 0.5) c = diffuse(Nf); else c = Cs * ambient();\n\
         Ci = (t > 0.5 ? c : 0.5 * c) + color(comp(c, 0), 0, 0); Oi = Os;",
    ));
    additive(&surface("float i; color acc = 0; for (i = 0; i < 3; i += 1) acc += Cs * i; Ci = acc * diffuse(Nf);"));
    additive(&surface("Ci = Cs;"));
}

#[test]
fn constructs_that_break_additivity_are_refused_with_their_reason() {
    let cases: &[(&str, String, &[&str])] = &[
        ("clamp of a light sum", surface("Ci = clamp(diffuse(Nf), 0, 1);"), &["`clamp`", "light sum", "`Ci`"]),
        ("product of two light sums", surface("Ci = diffuse(Nf) * diffuse(Nf);"), &["product `*`", "two light sums"]),
        (
            "max over the lights",
            surface("color m = 0; illuminance(P, Nf, PI / 2) { m = max(m, Cl); } Ci = m;"),
            &["`m`", "illuminance"],
        ),
        (
            "break in a light loop",
            surface("color c = 0; illuminance(P, Nf, PI / 2) { c += Cl; if (comp(Cl, 0) > 1) break; } Ci = c;"),
            &["`break`", "illuminance"],
        ),
        (
            "a flag set in the loop and read after it",
            surface(
                "float lit = 0; color c = 0;\n\
                 illuminance(P, Nf, PI / 2) { lit = 1; c += Cl; }\n\
                 if (lit > 0) Ci = c; else Ci = Cs;",
            ),
            &["`lit`", "illuminance", "last light"],
        ),
        (
            "a condition on a light sum",
            surface("if (comp(diffuse(Nf), 0) > .5) Ci = 1; else Ci = 0;"),
            &["comparison `>`", "light sum"],
        ),
        (
            "a loop that runs while a light sum is small",
            surface("color c = 0; while (comp(c, 0) < 1) c += diffuse(Nf); Ci = c;"),
            &["comparison `<`", "light sum"],
        ),
        (
            "a light sum squared by a loop",
            surface("float i; color c = diffuse(Nf); for (i = 0; i < 2; i += 1) c *= c; Ci = c;"),
            &["product", "two light sums"],
        ),
        (
            "an accumulator read inside its loop",
            surface("color c = 0; illuminance(P, Nf, PI / 2) { c += Cl * comp(c, 0); } Ci = c;"),
            &["accumulator `c`", "read inside"],
        ),
        (
            "a light sum read inside a light loop",
            surface("color d = diffuse(Nf), c = 0; illuminance(P, Nf, PI / 2) { c += Cl * d; } Ci = c;"),
            &["light sum `d`", "illuminance"],
        ),
        (
            "a nested light sum",
            surface("color c = 0; illuminance(P, Nf, PI / 2) { c += diffuse(Nf); } Ci = c;"),
            &["`diffuse`", "loop over the lights"],
        ),
        (
            "a normal that depends on the lights",
            surface("N = N * comp(ambient(), 0); Ci = diffuse(Nf);"),
            &["`N`", "`diffuse`"],
        ),
        (
            "an assignment under a light-dependent condition",
            surface("float k = comp(ambient(), 1); Ci = 0; if (k) Ci = Cs;"),
            &["`if` condition on a light sum"],
        ),
        (
            "random inside a light loop",
            surface("color c = 0; illuminance(P, Nf, PI / 2) { c += Cl * random(); } Ci = c;"),
            &["`random`"],
        ),
        (
            "a return from a helper's light loop",
            "color first(normal n) { illuminance(P, n, PI / 2) { return Cl; } return 0; }\n\
             surface s() { Ci = first(normalize(N)); }\n"
                .to_string(),
            &["`return`", "illuminance"],
        ),
        (
            "a derivative inside a light loop",
            surface("color c = 0; illuminance(P, Nf, PI / 2) { c += Cl * Du(s); } Ci = c;"),
            &["`Du`", "neighbouring points"],
        ),
        (
            "a light shader",
            "light l(float intensity = 1) { illuminate(point \"shader\" (0, 0, 0)) { Cl = intensity; } }\n".to_string(),
            &["`illuminate`"],
        ),
        (
            "an output parameter holding a light sum when the lights run again",
            "surface s(output varying color aov = 0) { aov = diffuse(N); Ci = ambient(); }\n".to_string(),
            &["parameter `aov`", "`surface()`"],
        ),
    ];
    let mut listing = String::new();
    for (name, src, words) in cases {
        let (reason, place) = not_additive(src, words);
        let _ = writeln!(listing, "{name}\n  reason: {reason}\n  at: {place}");
    }
    insta::assert_snapshot!(listing);
}

/// Loops over light values are interpreted to a fixed point: a layered surface that sums its layers' lighting,
/// a light sum scaled round after round, and a loop that adds a light sum each round.
#[test]
fn loops_around_light_sums_are_additive() {
    additive(&surface(
        "float i; color c = 0;\n\
         for (i = 0; i < 2; i += 1) { illuminance(P, Nf, PI / 2) { c += Cl * (i + 1); } }\n\
         Ci = c;",
    ));
    additive(&surface("float i; color c = diffuse(Nf); for (i = 0; i < 2; i += 1) c *= 0.5; Ci = c;"));
    additive(&surface(
        "float i; color c = 0; for (i = 0; i < 3; i += 1) c = 0.5 * c + Kd * diffuse(Nf) + ambient(); Ci = c;",
    ));
}

/// A parameter holding a light sum is harmless when no light of the scene reads it with `surface()`:
/// `SurfaceReads::of_lights` lists what the lights read, and the proof checks only those.
#[test]
fn parameters_the_lights_do_not_read_may_hold_light_sums() {
    let shader = typed("surface s(output varying color aov = 0) { aov = diffuse(N); Ci = ambient(); }\n");
    let reader = typed(
        "light l(float intensity = 1) { float k = 0; surface(\"aov\", k); illuminate(point \"shader\" (0, 0, 0)) { Cl = k; } }\n",
    );
    let other =
        typed("light l(float intensity = 1) { float k = 0; surface(\"Kd\", k); solar() { Cl = intensity * k; } }\n");
    let computed = typed("light l(string which = \"aov\") { float k = 0; surface(which, k); solar() { Cl = k; } }\n");
    assert!(matches!(light_additivity(&shader), Additivity::NotAdditive { .. }));
    let none = SurfaceReads::of_lights([&other]);
    assert_eq!(none, SurfaceReads::Names(["Kd".into()].into_iter().collect()));
    assert_eq!(light_additivity_with(&shader, &none), Additivity::Additive);
    let reads_aov = SurfaceReads::of_lights([&other, &reader]);
    assert!(matches!(light_additivity_with(&shader, &reads_aov), Additivity::NotAdditive { .. }));
    assert_eq!(SurfaceReads::of_lights([&computed]), SurfaceReads::Any);
}
