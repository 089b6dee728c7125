//! The engine with the real specializer (`compiler/specialize`) standing in for `relit precompute`: every corpus
//! scene of the standard shaders, random light edits (moves included), preview against the host renderer's
//! full render of the edited scene.

mod common;

#[test]
fn standard_scenes_rerender_what_the_host_renderer_renders() {
    let root = common::root();
    let mut failures = Vec::new();
    let (standard, hard) = (common::corpus_scenes("standard"), common::corpus_scenes("hard"));
    let scenes = standard.iter().map(|n| ("standard", n)).chain(hard.iter().map(|n| ("hard", n)));
    for (folder, name) in scenes {
        let name = name.as_str();
        let scene = root.join(format!("corpus/scenes/{folder}/{name}.rib"));
        let dir = common::temp_dir(&format!("spec-{name}"));
        let options = rerender::verify::VerifyOptions {
            scene,
            include_paths: vec![],
            edits: 4,
            seed: 3,
            threads: None,
            dfb: Some(dir.join(format!("{name}.dfb.exr"))),
            gpu: None,
        };
        match rerender::verify::run(&options, &common::specializer_precompute) {
            Ok(r) => {
                eprintln!(
                    "{name}: max error {:.3e}, cache vs all lights {:.1e}, changes {:?}",
                    r.max_abs_error(),
                    r.reports.iter().map(|r| r.cache_error).fold(0.0, f64::max),
                    r.reports.iter().map(|r| r.change).collect::<Vec<_>>()
                );
                let changed = r.reports.iter().filter(|r| r.change > 0.0).count();
                let within = r.max_abs_error() <= 1e-5;
                let cache_within = r.reports.iter().all(|r| r.cache_error <= 1e-5);
                if !within || !cache_within || (changed < 2 && name != "constant") {
                    failures.push(format!("{name}: max error {} {:?}", r.max_abs_error(), r.reports));
                }
            }
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
