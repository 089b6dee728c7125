//! Every corpus surface shader with the standard lights: either a module naga validates, or only `Unsupported`
//! items that say why; snapshots of the WGSL of the standard shaders and of every corpus light. (The WGSL of every
//! specialized surface's re-render shader is snapshotted beside its precompute shader: `tests/specialize_exec.rs`.)

mod common;

use common::{Corpus, standard_lights};
use wgsl::{At, Options, generate};

#[test]
fn every_corpus_surface_generates_or_says_why() {
    let corpus = Corpus::load();
    let lights = standard_lights(&corpus);
    let light_refs: Vec<&hir::TypedShader> = lights.iter().map(|s| &*s.typed).collect();
    let (mut ok, mut refused) = (0, 0);
    let mut reasons: std::collections::BTreeMap<String, usize> = Default::default();
    for s in corpus.shaders.iter().filter(|s| s.kind == hir::ShaderKind::Surface && s.unusable.is_none()) {
        match generate(&s.typed, &light_refs, &Options::default()) {
            Ok(module) => {
                ok += 1;
                // generate validated it; validate again to make the contract explicit.
                wgsl::validate(&module.source).unwrap_or_else(|e| panic!("{}: {e}", s.path));
            }
            Err(items) => {
                refused += 1;
                assert!(!items.is_empty());
                for item in &items {
                    assert!(!item.reason.is_empty(), "{}: an Unsupported item without a reason", s.path);
                    assert!(!item.reason.starts_with("internal error"), "{} ({}): {}", s.path, s.name, item.reason);
                    if let At::Expr(_) | At::Stmt(_) = item.at {
                        // located at a construct of the shader
                    }
                    let key: String = item.reason.split(':').next().unwrap_or("").chars().take(90).collect();
                    *reasons.entry(key).or_default() += 1;
                }
                println!("refused {} ({}): {} item(s), first: {}", s.name, s.path, items.len(), items[0].reason);
            }
        }
    }
    println!("corpus surfaces: {ok} generated and validated, {refused} refused with reasons");
    for (reason, n) in &reasons {
        println!("  {n:4} × {reason}");
    }
    assert!(ok >= 10, "only {ok} corpus surfaces generate");
}

#[test]
fn standard_shaders_snapshot() {
    let corpus = Corpus::load();
    let lights = standard_lights(&corpus);
    let light_refs: Vec<&hir::TypedShader> = lights.iter().map(|s| &*s.typed).collect();
    for name in ["matte", "plastic", "metal"] {
        let s = corpus.find(name).expect("standard surface");
        let module = generate(&s.typed, &light_refs, &Options::default()).expect("standard surfaces generate");
        // The prelude is the same in every module; the snapshot shows what the shaders became.
        let start = module.source.find("// ---- shader variables").expect("shader part");
        insta::assert_snapshot!(format!("{name}_with_standard_lights"), &module.source[start..]);
    }
}

/// `studio_spot` with a gel slide: a validated module that names the map and reads the neighbour inputs its
/// one-point lookup needs; refused with `Options::texture_lookups` off.
#[test]
fn studio_spot_slide_lookup_runs_on_the_gpu() {
    let corpus = Corpus::load();
    let spot = corpus.find("studio_spot").expect("studio_spot");
    let matte = corpus.find("matte").expect("matte");
    let lights = [&*spot.typed];
    let options = Options::default().with_string(wgsl::ShaderRef::Light(0), "slidename", "gel.png");
    let off = Options { texture_lookups: false, ..options.clone() };
    let refused = generate(&matte.typed, &lights, &off).expect_err("texture is refused when turned off");
    assert!(refused.iter().any(|u| u.reason.contains("texture")), "{refused:?}");
    let module = generate(&matte.typed, &lights, &options).unwrap_or_else(|e| panic!("{e:?}"));
    assert_eq!(module.textures, vec![smol_str::SmolStr::new("gel.png")]);
    for name in wgsl::NEIGHBOUR_INPUTS {
        assert!(module.layout.point_input(name).is_some(), "{name}");
    }
    assert!(module.source.contains("fn l0_body(") && module.source.contains("rsl_texture("));
}

/// The light mask: the last uniforms, one word per light, and every place that visits the lights asks it
/// (`rsl_eval_lights`, `ambient()` and `diffuse()` in matte: one guard each per light). A module without lights
/// has none. (That a masked light is as if absent is checked on the GPU: `runtime/gpu/tests/equivalence.rs`.)
#[test]
fn the_light_mask_guards_every_light() {
    let corpus = Corpus::load();
    let lights = standard_lights(&corpus);
    let light_refs: Vec<&hir::TypedShader> = lights.iter().map(|s| &*s.typed).collect();
    let matte = corpus.find("matte").expect("matte");
    let module = generate(&matte.typed, &light_refs, &Options::default()).expect("matte generates");
    let mask = module.layout.light_mask().expect("a module with lights has a mask");
    assert_eq!(mask.words as usize, light_refs.len());
    assert_eq!(mask.offset + mask.words, module.layout.uniform_words, "the mask is last");
    for k in 0..light_refs.len() {
        assert_eq!(module.source.matches(&format!("rsl_light_on({k}u)")).count(), 3, "light {k}");
    }
    let alone = generate(&matte.typed, &[], &Options::default()).expect("matte without lights");
    assert!(alone.layout.light_mask().is_none() && !alone.source.contains("rsl_light_on"));
}

/// Snapshots of every corpus light shader's WGSL, lighting `matte` with its parameters' defaults (the module's
/// shader part: the light's variables and run function, the light loop, the surface), or the back end's
/// refusals with their reasons.
#[test]
fn every_corpus_light_snapshot() {
    let corpus = Corpus::load();
    let matte = corpus.find("matte").expect("matte");
    let mut count = 0;
    for light in corpus.shaders.iter().filter(|s| s.kind == hir::ShaderKind::Light && s.unusable.is_none()) {
        let text = match generate(&matte.typed, &[&*light.typed], &Options::default()) {
            Ok(module) => {
                let start = module.source.find("// ---- shader variables").expect("shader part");
                module.source[start..].to_string()
            }
            Err(items) => {
                let lines: Vec<String> = items.iter().map(|u| format!("refused: {}", u.reason)).collect();
                format!("// not on the GPU:\n{}\n", lines.join("\n"))
            }
        };
        let stem = light.path.trim_start_matches("corpus/shaders/").trim_end_matches(".sl").replace('/', "__");
        let name = if stem.ends_with(&light.name) { stem } else { format!("{stem}__{}", light.name) };
        insta::assert_snapshot!(format!("light__{name}"), text);
        count += 1;
    }
    assert!(count >= 10, "only {count} corpus lights");
}
