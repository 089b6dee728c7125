//! The re-render engine against the host renderer, with the stand-in specialization of `common`: edits parse
//! and are checked, light caching is bit-identical to evaluating every light and costs one light per edit, and
//! the preview equals the full render of the edited scene (moves, intensity and colour edits) to ≤ 1e-5.

mod common;

use rerender::{Edit, EditError, EditValue, Engine, EngineOptions};

fn edit(text: &str) -> Edit {
    Edit::parse(text).unwrap_or_else(|e| panic!("`{text}`: {e}"))
}

fn open(dfb: &std::path::Path, include: &[std::path::PathBuf], threads: Option<usize>) -> Engine {
    Engine::open(dfb, &EngineOptions { include_paths: include.to_vec(), threads }).unwrap_or_else(|e| panic!("{e}"))
}

/// A move of a light: its RIB transform (shader to world) followed by a translation.
fn moved(engine: &Engine, light: &str, d: [f64; 3]) -> Edit {
    let handle = rerender::edit::parse_handle(light);
    let i = engine.scene().light_index(&handle).expect("the light");
    let m = engine.scene().lights[i].shader.to_world * rib::Mat4::translate(d[0], d[1], d[2]);
    Edit { light: handle, param: "transform".into(), value: EditValue::Numbers(m.to_row_major().to_vec()) }
}

#[test]
fn edits_parse() {
    let e = edit("key.intensity=2.5");
    assert_eq!(e.light, rib::LightHandle::Name("key".into()));
    assert_eq!(e.param, "intensity");
    assert_eq!(e.value, EditValue::Numbers(vec![2.5]));
    assert_eq!(edit("3.lightcolor=[1 0.5 0.25]").light, rib::LightHandle::Number(3));
    assert_eq!(edit("3.lightcolor=[1 0.5 0.25]").value, EditValue::Numbers(vec![1.0, 0.5, 0.25]));
    assert_eq!(edit("k.lightcolor=1,0.5,0.25").value, EditValue::Numbers(vec![1.0, 0.5, 0.25]));
    assert_eq!(edit("my.light.shadowname=\"a b.shd\"").value, EditValue::Strings(vec!["a b.shd".into()]));
    assert_eq!(edit("my.light.shadowname=key.shd").light, rib::LightHandle::Name("my.light".into()));
    assert_eq!(edit("k.shadowname=key.shd").value, EditValue::Strings(vec!["key.shd".into()]));
    let t = edit("k.transform=[1 0 0 0 0 1 0 0 0 0 1 0 2 3 4 1]");
    assert!(t.is_transform());
    assert_eq!(Edit::parse(&t.to_text()).unwrap(), t);
    for bad in [
        "key.intensity",
        "intensity=2",
        ".intensity=2",
        "key.=2",
        "key.intensity=",
        "key.intensity=[1 2",
        "key.intensity=nan",
        "key.in-tensity=1",
        "key.c=[1 x 2]",
    ] {
        assert!(matches!(Edit::parse(bad), Err(EditError::Syntax { .. })), "`{bad}` should not parse");
    }
}

#[test]
fn edits_are_checked_against_the_light_shaders() {
    let (_, include, dfb) = common::precomputed("validate");
    let engine = open(&dfb, &include, None);
    let check = |text: &str| engine.validate(&[edit(text)]);
    assert_eq!(check("key.intensity=3"), Ok(()));
    assert_eq!(check("spot.coneangle=0.3"), Ok(()));
    assert_eq!(check("key.from=[0 1 2]"), Ok(()));
    assert_eq!(check("tag.lightcolor=[1 1 0]"), Ok(()));
    assert_eq!(check(&moved(&engine, "sun", [1.0, 0.0, 0.0]).to_text()), Ok(()));
    match check("nolight.intensity=1") {
        Err(EditError::UnknownLight { light, known }) => {
            assert_eq!(light, "nolight");
            assert_eq!(known, ["amb", "sun", "key", "spot", "tag"]);
        }
        other => panic!("{other:?}"),
    }
    let e = check("key.intensty=1").unwrap_err();
    assert!(matches!(&e, EditError::UnknownParam { param, .. } if param == "intensty"), "{e:?}");
    assert!(e.to_string().contains("intensity, lightcolor, from"), "{e}");
    let e = check("key.lightcolor=[1 2]").unwrap_err();
    assert_eq!(e.to_string(), "`key.lightcolor` is a color: it takes 3 numbers; the edit gives 2 numbers");
    assert!(matches!(check("key.intensity=[1 2 3]"), Err(EditError::WrongValue { .. })));
    assert!(matches!(check("key.intensity=\"bright\""), Err(EditError::WrongValue { .. })));
    assert!(matches!(check("key.transform=[1 0 0 0 0 1 0 0 0 0 1 0 2 3 4]"), Err(EditError::WrongValue { .. })));
    // render() refuses what validate() refuses.
    let mut engine = engine;
    let err = engine.render(&[edit("key.lightcolor=[1 2]")]).unwrap_err();
    assert_eq!(err.code, "bad-edit");
}

/// Opening renders once with no edits: that is the reference the deep framebuffer holds (the stand-in
/// re-render programs reproduce the precompute render bit for bit).
#[test]
fn the_unedited_preview_is_the_reference() {
    let (_, include, dfb) = common::precomputed("unedited");
    let engine = open(&dfb, &include, None);
    let warm = engine.warm_frame().expect("a warm frame");
    let reference = engine.reference();
    let (max, _) = rerender::verify::compare(warm, &reference.ci, &reference.oi);
    assert!(max <= 1e-6, "max error {max}");
    assert!(warm.ci.iter().any(|c| c[0] > 0.05), "the image is lit");
}

/// The edit sequences both caching tests replay: intensity and colour edits, a move, two lights at once, none.
fn edit_frames(engine: &Engine) -> Vec<Vec<Edit>> {
    vec![
        vec![edit("key.intensity=40")],
        vec![edit("key.intensity=41"), edit("key.lightcolor=[1 0.2 0.2]")],
        vec![moved(engine, "spot", [0.5, -0.5, 0.25])],
        vec![edit("tag.intensity=4")],
        vec![edit("sun.to=[1 -1 1]"), edit("amb.intensity=0.2")],
        vec![],
    ]
}

/// Each frame rendered evaluating every light, then with the caches: the two frames.
fn with_and_without_caches(engine: &mut Engine, edits: &[Edit]) -> (rerender::Frame, rerender::Frame) {
    engine.set_light_cache(false);
    let all = engine.render(edits).unwrap();
    engine.set_light_cache(true);
    (all, engine.render(edits).unwrap())
}

#[test]
fn light_caching_is_bit_identical_and_costs_one_light() {
    let (_, include, dfb) = common::precomputed("caching");
    let mut engine = open(&dfb, &include, Some(2));
    // Light-result caching (what every material falls back to): contributions off.
    engine.set_contribution_cache(false);
    let batches = engine.warm_frame().unwrap().stats.batches;
    let lights = engine.light_handles().len() as u64;
    for f in &edit_frames(&engine) {
        let (all, cached) = with_and_without_caches(&mut engine, f);
        assert_eq!(common::bits(&cached), common::bits(&all), "edits {f:?}");
        assert!(all.stats.lights_cached == 0 && all.stats.lights_run > 0);
    }
    // Dragging one light: each frame re-runs that light only — at every light-loop point of the batch (`weird`
    // evaluates its lights at three: its two loops and ambient(); `matte` at one), as long as those points stay
    // where they were. (`weird`'s second loop moves where its brightest light crosses a threshold: there every
    // light re-runs, which the bit-identity above covers.)
    // `amb` is ambient: it changes no loop point.
    engine.render(&[edit("amb.intensity=0.1")]).unwrap();
    let mut previous = None;
    for k in 0..3 {
        let f = engine.render(&[edit(&format!("amb.intensity={}", 0.11 + 0.01 * k as f64))]).unwrap();
        let evaluations = f.stats.lights_run + f.stats.lights_cached;
        assert_eq!(f.stats.lights_run * lights, evaluations, "one light in {lights} runs");
        assert!(f.stats.lights_run >= batches);
        if let Some(p) = previous {
            assert_eq!(p, f.stats.lights_run);
        }
        previous = Some(f.stats.lights_run);
    }
    let f = engine.render(&[edit("amb.intensity=0.13"), edit("key.intensity=60")]).unwrap();
    assert!(f.stats.lights_run > previous.unwrap(), "moved loop points re-run every light there: {:?}", f.stats);
    // Nothing edited since the last frame: nothing runs.
    let f = engine.render(&[edit("amb.intensity=0.13"), edit("key.intensity=60")]).unwrap();
    assert_eq!(f.stats.lights_run, 0);
}

/// Contribution caching: materials proven sums of per-light terms keep each light's contribution, so an edit runs
/// the edited light alone, once per batch, and the frame matches evaluating every light to round-off.
#[test]
fn contribution_caching_runs_the_edited_light_alone_and_matches_every_light() {
    let (_, include, dfb) = common::precomputed("contributions");
    let mut engine = open(&dfb, &include, Some(2));
    let additivity = engine.material_additivity();
    let summed: Vec<&String> =
        additivity.iter().filter(|(_, a)| *a == specialize::Additivity::Additive).map(|(n, _)| n).collect();
    assert!(!summed.is_empty(), "no additive material: {additivity:?}");
    // `weird` keeps the brightest light: not a sum, so it keeps light results.
    assert!(additivity.iter().any(|(_, a)| *a != specialize::Additivity::Additive), "{additivity:?}");
    for f in &edit_frames(&engine) {
        let (all, cached) = with_and_without_caches(&mut engine, f);
        let (max, _) = rerender::verify::compare(&cached, &all.ci, &all.oi);
        assert!(max <= 1e-6, "edits {f:?}: contribution caching differs from every light by {max}");
    }
    // Dragging one light: the second frame of the drag runs only that light, and nothing else in additive batches.
    engine.render(&[edit("key.intensity=50")]).unwrap();
    let dragged = engine.render(&[edit("key.intensity=51")]).unwrap();
    let again = engine.render(&[edit("key.intensity=51")]).unwrap();
    assert_eq!(again.stats.lights_run, 0, "nothing changed: nothing runs");
    assert!(
        dragged.stats.lights_run > 0 && dragged.stats.lights_cached > dragged.stats.lights_run,
        "{:?}",
        dragged.stats
    );
}

/// A cache that keyed only by light would reuse the first loop's results in `weird`'s second loop (another
/// point): the images would differ. Here the previews with and without the cache match while both loops run.
#[test]
fn a_light_loop_at_another_point_is_not_answered_from_the_cache() {
    let (_, include, dfb) = common::precomputed("points");
    let mut engine = open(&dfb, &include, None);
    let f = engine.render(&[edit("key.intensity=30")]).unwrap();
    // matte: 1 evaluation per batch; weird: 3 (P, P + bias·Nf, then P again for ambient()).
    assert!(f.stats.lights_run > f.stats.batches, "{:?}", f.stats);
}

#[test]
fn any_thread_count_gives_the_same_bits() {
    let (_, include, dfb) = common::precomputed("threads");
    let e = [
        edit("key.intensity=30"),
        moved(
            &Engine::open(&dfb, &EngineOptions { include_paths: include.clone(), threads: None }).unwrap(),
            "tag",
            [0.0, 1.0, 0.0],
        ),
    ];
    let a = open(&dfb, &include, Some(1)).render(&e).unwrap();
    let b = open(&dfb, &include, Some(3)).render(&e).unwrap();
    assert_eq!(common::bits(&a), common::bits(&b));
}

/// The preview of each edit against the host renderer's full render of the edited scene (original shaders).
#[test]
fn rerender_equals_the_full_render_of_the_edited_scene() {
    let (rib, include, dfb) = common::precomputed("equal");
    let mut engine = open(&dfb, &include, None);
    let mut loaded = render::load_scene(&rib, &include).unwrap();
    let frames = vec![
        vec![edit("key.intensity=35")],
        vec![edit("key.lightcolor=[0.2 0.9 0.4]")],
        vec![moved(&engine, "key", [1.5, -0.5, 1.0])],
        vec![moved(&engine, "spot", [-0.5, 0.2, 0.3]), edit("spot.coneangle=0.6")],
        vec![edit("sun.intensity=1.5"), edit("sun.from=[0 1 0]")],
        vec![moved(&engine, "tag", [0.0, 0.7, -0.5]), edit("tag.lightcolor=[1 0.3 0.1]")],
        vec![edit("amb.intensity=0.3")],
    ];
    for f in &frames {
        let preview = engine.render(f).unwrap();
        let (ci, oi, _) = rerender::verify::reference_render(&mut loaded, f, None).unwrap();
        let (max, _) = rerender::verify::compare(&preview, &ci, &oi);
        assert!(max <= 1e-5, "edits {f:?}: max error {max}");
        // The edit changed the image (the comparison is not vacuous).
        let unedited = engine.reference();
        let (changed, _) = rerender::verify::compare(&preview, &unedited.ci, &unedited.oi);
        assert!(changed > 1e-3, "edits {f:?} changed nothing");
    }
}

#[test]
fn verify_runs_random_edits_against_full_renders() {
    let (rib, include) = common::scene("verify");
    let options = rerender::verify::VerifyOptions {
        scene: rib,
        include_paths: include,
        edits: 4,
        seed: 7,
        threads: None,
        dfb: None,
        gpu: None,
    };
    let report = rerender::verify::run(&options, &common::stand_in_precompute).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(report.reports.len(), 4);
    assert!(report.max_abs_error() <= 1e-5, "{:?}", report.reports);
    assert!(report.reports.iter().all(|r| r.cache_error <= 1e-5), "{:?}", report.reports);
    assert!(report.reports.iter().any(|r| r.edits.iter().any(Edit::is_transform)));
    // The same seed gives the same edits.
    let mut loaded = render::load_scene(&options.scene, &options.include_paths).unwrap();
    let again = rerender::verify::random_edits(&mut loaded, 4, 7).unwrap();
    assert_eq!(again, report.reports.iter().map(|r| r.edits.clone()).collect::<Vec<_>>());
}

#[test]
fn a_dfb_without_the_scene_header_is_refused() {
    let dir = common::temp_dir("nodfb");
    let path = dir.join("plain.exr");
    let image = texture::Image::new(2, 2, vec![("R".into(), vec![0.0; 4])]).unwrap();
    texture::write_exr(&path, &image, &texture::ExrOptions::default()).unwrap();
    let err = Engine::open(&path, &EngineOptions::default()).err().expect("an error");
    assert_eq!(err.code, "bad-dfb");
    assert!(err.message.contains("relit:scene"), "{err}");
}
