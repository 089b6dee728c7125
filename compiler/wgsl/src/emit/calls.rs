//! Calls. A user function call binds its formals (the private variables of the callee's formals) to the
//! argument values, all evaluated first, calls the WGSL function, and copies `output` formals back to the
//! argument places, as the interpreter does. A function is generated at its first call: one that only dead
//! code calls is not generated (nor refused). Built-ins go to `builtins.rs` or, for the ones that read lights
//! and other shaders, to `lights.rs`.

use hir::{Callee, ExprId, FunctionId, Type};

use super::Emitter;
use crate::At;
use crate::types::{wgsl_type, zero};

/// The built-ins the interpreter's evaluator owns (they read the lights or another shader).
const LIGHT_BUILTINS: &[&str] = &[
    "ambient",
    "diffuse",
    "specular",
    "phong",
    "lightsource",
    "surface",
    "displacement",
    "atmosphere",
    "incident",
    "opposite",
];

impl Emitter<'_, '_> {
    pub fn call(&mut self, e: ExprId, callee: &Callee, args: &[ExprId]) -> String {
        match callee {
            Callee::User(f) => self.user_call(e, *f, args),
            Callee::Builtin { name, overload } if LIGHT_BUILTINS.contains(name) => self.light_builtin(e, name, args),
            Callee::Builtin { name, overload } => self.builtin(e, name, *overload, args),
            Callee::Dso(name) => {
                self.unsupported(
                    At::Expr(e),
                    format!("`{name}` is not a built-in: a DSO shadeop is native CPU code, which cannot run on a GPU"),
                );
                zero(self.ty(e))
            }
            Callee::Unresolved { name, .. } | Callee::Error(name) => {
                self.unsupported(At::Expr(e), format!("the call to `{name}` has an error the checker reported"));
                zero(self.ty(e))
            }
        }
    }

    fn user_call(&mut self, e: ExprId, f: FunctionId, args: &[ExprId]) -> String {
        let typed = self.typed();
        let function = &typed.body.functions[f];
        if args.len() != function.params.len() {
            self.unsupported(At::Expr(e), format!("`{}` takes {} arguments", function.name, function.params.len()));
            return zero(self.ty(e));
        }
        let values = self.operands(args);
        // Bind every argument before the first formal is written (an argument may read a formal of an outer call).
        let values: Vec<String> = values.into_iter().map(|v| self.bind(v)).collect();
        for (p, v) in function.params.iter().zip(&values) {
            let formal = self.info().var(p.var);
            if wgsl_type(self.info().var_type(p.var)).is_none() {
                self.unsupported(
                    At::Expr(e),
                    format!(
                        "the formal `{}` of `{}` has no fixed type here",
                        typed.body.vars[p.var].name, function.name
                    ),
                );
            }
            self.line(&format!("{formal} = {v};"));
        }
        self.ensure_function(f);
        let name = self.info().function_name(f);
        let result = if function.ret == Type::VOID || wgsl_type(function.ret).is_none() {
            self.line(&format!("{name}();"));
            zero(self.ty(e))
        } else {
            let t = self.fresh();
            self.line(&format!("let {t} = {name}();"));
            t
        };
        for (p, a) in function.params.iter().zip(args) {
            if typed.body.vars[p.var].is_output() {
                let formal = self.info().var(p.var);
                let place = self.place(*a);
                self.line(&format!("{place} = {formal};"));
            }
        }
        result
    }

    /// Emits the WGSL function of a user function at its first call (the emitter's state is kept).
    fn ensure_function(&mut self, f: FunctionId) {
        if self.sh.emitted_fns.contains(&(self.me, f)) {
            return;
        }
        self.sh.emitted_fns.push((self.me, f));
        let (buf, indent, function) = (std::mem::take(&mut self.buf), self.indent, self.function);
        self.function(f);
        (self.buf, self.indent, self.function) = (buf, indent, function);
    }

    /// Emits the WGSL function of a user function.
    fn function(&mut self, f: FunctionId) {
        let typed = self.typed();
        let function = &typed.body.functions[f];
        let name = self.info().function_name(f);
        self.function = Some(f);
        self.buf.clear();
        self.indent = 1;
        self.stmt(function.body);
        let body = std::mem::take(&mut self.buf);
        let text = match wgsl_type(function.ret) {
            Some(ret) if function.ret != Type::VOID => {
                format!("fn {name}() -> {ret} {{\n{body}    return {};\n}}\n\n", zero(function.ret))
            }
            _ => format!("fn {name}() {{\n{body}}}\n\n"),
        };
        self.sh.fns.push_str(&text);
        self.function = None;
    }
}
