//! Shared helpers for the interpreter tests: compile RSL text (no preprocessing) into programs, build batches.
//! Each test crate uses some of them.
#![allow(dead_code)]

use std::sync::Arc;

use interp::{Globals, Instance, Lanes, Program, Value};

/// Compiles shader `index` of `src`, asserting it type-checks without errors.
pub fn compile_nth(src: &str, index: usize) -> Arc<Program> {
    let parse = syntax::parse_file(src);
    assert!(parse.errors().is_empty(), "syntax errors: {:?}", parse.errors());
    let lowered = hir::lower_shader(&parse.tree(), index);
    let typed = hir::check_shader(&lowered);
    let errors: Vec<_> = typed.diagnostics.iter().filter(|d| d.severity == syntax::Severity::Error).collect();
    assert!(errors.is_empty(), "type errors: {errors:?}");
    Arc::new(Program::new(Arc::new(typed)))
}

pub fn compile(src: &str) -> Arc<Program> {
    compile_nth(src, 0)
}

pub fn instance(program: &Arc<Program>) -> Instance {
    Instance::new(program.clone(), shadeops::matrix::IDENTITY)
}

pub fn floats(v: &[f32]) -> Value {
    Value::Float(Lanes::Varying(v.to_vec()))
}

pub fn triples(v: &[[f32; 3]]) -> Value {
    Value::Triple(Lanes::Varying(v.to_vec()))
}

/// The per-point values of a float or triple global after a run.
pub fn float_lanes(g: &Globals, name: &str) -> Vec<f32> {
    match g.get(name) {
        Some(Value::Float(l)) => l.to_varying(g.n),
        other => panic!("{name} is not a float: {other:?}"),
    }
}

pub fn triple_lanes(g: &Globals, name: &str) -> Vec<[f32; 3]> {
    match g.get(name) {
        Some(Value::Triple(l)) => l.to_varying(g.n),
        other => panic!("{name} is not a triple: {other:?}"),
    }
}

pub fn param_float(params: &[(smol_str::SmolStr, Value)], name: &str, n: usize) -> Vec<f32> {
    match params.iter().find(|(k, _)| k == name) {
        Some((_, Value::Float(l))) => l.to_varying(n),
        other => panic!("{name}: {other:?}"),
    }
}
