//! Exact calling contexts: a helper called from another helper keeps the status of each call path, so the
//! static path through `outer` → `inner` stays static while the light-dependent path is dynamic.

use analysis::{Analysis, Options, SeedSet, Status};
use hir::{Callee, Expr, ExprId, TypedShader};

const SRC: &str = r#"
float inner(float v) { return v * v + 1; }
float outer(float v) { return inner(v) * 2; }
surface nested(float Kd = 1) {
    float a = outer(s);
    color c = 0;
    illuminance(P) { c += Cl * outer(comp(Cl, 0)); }
    Ci = c * a * Kd;
}
"#;

fn checked() -> TypedShader {
    let parse = syntax::parse_file(SRC);
    assert!(parse.errors().is_empty(), "{:?}", parse.errors());
    let typed = hir::check_shader(&hir::lower_shader(&parse.tree(), 0));
    assert!(typed.diagnostics.iter().all(|d| d.severity != syntax::Severity::Error), "{:?}", typed.diagnostics);
    typed
}

/// The calls of the user function `name`, in source order.
fn calls_of(typed: &TypedShader, name: &str) -> Vec<ExprId> {
    let mut calls: Vec<ExprId> = typed
        .body
        .exprs
        .iter()
        .filter(
            |(_, e)| matches!(e, Expr::Call { callee: Callee::User(f), .. } if typed.body.functions[*f].name == name),
        )
        .map(|(id, _)| id)
        .collect();
    calls.sort_by_key(|e| u32::from(e.into_raw()));
    calls
}

/// Whether any expression of `inner`'s body is dynamic in the context `ctx`.
fn inner_dynamic(a: &Analysis, ctx: usize) -> bool {
    a.contexts[ctx].statuses.iter().any(|(_, &s)| s == Status::Dynamic)
}

#[test]
fn nested_calls_keep_each_call_paths_status() {
    let typed = checked();
    let a = analysis::analyze(&typed, &SeedSet::lighting(), Options::default());
    let outer_calls = calls_of(&typed, "outer");
    let inner_call = calls_of(&typed, "inner")[0];
    assert_eq!(outer_calls.len(), 2);
    // Which of the two calls of `outer` is the light-dependent one: the one whose result is dynamic.
    let (dynamic_call, static_call) =
        if a.is_dynamic(outer_calls[0]) { (outer_calls[0], outer_calls[1]) } else { (outer_calls[1], outer_calls[0]) };
    assert!(a.is_dynamic(dynamic_call) && !a.is_dynamic(static_call));
    let static_outer = a.context_of_call(None, static_call).expect("a context for the static call");
    let dynamic_outer = a.context_of_call(None, dynamic_call).expect("a context for the dynamic call");
    let static_inner = a.context_of_call(Some(static_outer), inner_call).expect("nested context, static path");
    let dynamic_inner = a.context_of_call(Some(dynamic_outer), inner_call).expect("nested context, dynamic path");
    assert!(!inner_dynamic(&a, static_inner), "inner stays static on the static path");
    assert!(inner_dynamic(&a, dynamic_inner), "inner is dynamic on the light-dependent path");
    // The joined per-call map cannot tell the paths apart: it is dynamic for the nested call.
    assert!(a.call_contexts[&inner_call].iter().any(|(_, &s)| s == Status::Dynamic));
}

#[test]
fn profiles_count_nested_helpers_per_call_path() {
    let typed = checked();
    let lighting = analysis::analyze(&typed, &SeedSet::lighting(), Options::default());
    let varying = analysis::analyze(&typed, &SeedSet::varying(), Options::default());
    let profile = analysis::profile(&typed, &varying, &lighting);
    // `inner` costs 2 (`v * v`, `+ 1`) and `outer` 1 (`* 2`) per call path; only the light-dependent path of the
    // two counts in Dynamic, so the helpers add 3 there, not 6.
    let helpers_on_both_paths = 2 * (2 + 1);
    assert!(profile.dynamic.arithmetic < profile.complete.arithmetic);
    let without_helpers = profile.complete.arithmetic - helpers_on_both_paths;
    assert!(
        profile.dynamic.arithmetic <= without_helpers + 3,
        "dynamic {} counts the static path's helpers (complete {})",
        profile.dynamic.arithmetic,
        profile.complete.arithmetic
    );
}

/// `CalleeBodies::Skipped` (the thesis' reading, `relit profile --callee-bodies skipped`) leaves the helpers'
/// bodies out of Varying and Dynamic, exactly the 3 instructions of the light-dependent path's `outer` → `inner`,
/// and changes nothing in Complete.
#[test]
fn skipping_callee_bodies_leaves_out_the_helpers_work_in_the_portions() {
    let typed = checked();
    let lighting = analysis::analyze(&typed, &SeedSet::lighting(), Options::default());
    let varying = analysis::analyze(&typed, &SeedSet::varying(), Options::default());
    let counted = analysis::profile(&typed, &varying, &lighting);
    let skipped = analysis::profile_with(&typed, &varying, &lighting, analysis::CalleeBodies::Skipped);
    assert_eq!(skipped.complete, counted.complete);
    assert_eq!(counted.dynamic.arithmetic - skipped.dynamic.arithmetic, 3, "{counted:?}\n{skipped:?}");
    assert!(skipped.varying.arithmetic < counted.varying.arithmetic);
}
