//! Typing of calls: user-function overloads chosen by argument types (and the expected result where overloads
//! differ only in it), built-ins through `builtins::resolve_call` with the context's expected type, texture channel
//! selection, `output` arguments that must be writable places, and unknown functions as DSO shadeops.

use smol_str::SmolStr;

use crate::body::{Callee, Expr, ExprId, FunctionId, VarKind};
use crate::builtins::{self, Builtin, CallError, ParamTy};
use crate::ty::{BaseType, Coercion, Detail, Type, coercion};

use super::Checker;

/// Built-ins whose first argument is a map name that may select a channel: `texture("map"[1], s, t)`.
const CHANNEL_LOOKUPS: &[&str] = &["texture", "environment", "shadow", "bump"];

impl Checker<'_> {
    pub(crate) fn infer_call(
        &mut self,
        e: ExprId,
        callee: Callee,
        args: Box<[ExprId]>,
        expected: Option<Type>,
    ) -> (Type, Detail) {
        let (name, candidates) = match callee {
            Callee::Unresolved { name, candidates } => (name, candidates),
            other => {
                // Already resolved (a body checked twice): type the arguments only.
                for &arg in args.iter() {
                    self.infer(arg, None);
                }
                self.body.exprs[e] = Expr::Call { callee: other, args };
                return self.record(e, Type::ERROR, Detail::Varying);
            }
        };
        let builtin = builtins::lookup(&name);
        // `name[k]` selects channel k of the map `name` — unless `name` is an array of strings, whose element it is
        // (`shadow(shadowmaps[i], Ps)`; a channel of that element would be `shadowmaps[i][k]`).
        if let (Some(b), Some(&first)) = (builtin, args.first())
            && CHANNEL_LOOKUPS.contains(&b.name)
            && let Expr::Index { base, index } = self.body.exprs[first].clone()
            && !matches!(self.body.exprs[base], Expr::Var(v) if self.body.vars[v].ty.is_array())
        {
            self.body.exprs[first] = Expr::Channel { map: base, channel: index };
        }
        let hints = self.arg_hints(&candidates, builtin, args.len());
        let mut arg_types = Vec::with_capacity(args.len());
        let mut arg_details = Vec::with_capacity(args.len());
        for (i, &arg) in args.iter().enumerate() {
            let (ty, detail) = self.infer(arg, hints[i]);
            arg_types.push(ty);
            arg_details.push(detail);
        }
        let inputs_detail = arg_details.iter().fold(Detail::Uniform, |a, &b| a.join(b));

        if !candidates.is_empty() {
            if let Some(function) = self.pick_overload(&candidates, &arg_types, expected) {
                return self.apply_user_call(e, function, &args, &arg_details);
            }
            if builtin.is_none() {
                let range = self.range(e);
                let found = arg_types.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(", ");
                let related: Vec<_> = candidates
                    .iter()
                    .map(|&c| (self.map.function_range(c), format!("candidate: {}", self.function_signature(c))))
                    .collect();
                self.error("no-matching-overload", range, format!("no function `{name}` takes ({found})")).related =
                    related;
                self.body.exprs[e] = Expr::Call { callee: Callee::Error(name), args };
                return self.record(e, Type::ERROR, inputs_detail);
            }
        }
        match builtin {
            Some(b) => self.apply_builtin_call(e, b, args, &arg_types, &arg_details, inputs_detail, expected),
            None => {
                let range = self.range(e);
                self.warning(
                    "unknown-function",
                    range,
                    format!("unknown function `{name}`, treated as a DSO shadeop"),
                )
                .help =
                    Some("check the spelling, or make sure the DSO is installed where the renderer finds it".into());
                let ret = expected.filter(|t| !t.is_error() && t.base != BaseType::Void).unwrap_or(Type::FLOAT);
                self.body.exprs[e] = Expr::Call { callee: Callee::Dso(name), args };
                self.record(e, ret, inputs_detail)
            }
        }
    }

    /// The expected type of each argument, where every candidate of that arity agrees on it.
    fn arg_hints(&self, candidates: &[FunctionId], builtin: Option<&Builtin>, n: usize) -> Vec<Option<Type>> {
        (0..n)
            .map(|i| {
                let mut wanted: Vec<Option<Type>> = Vec::new();
                let user = candidates.iter().filter(|&&c| self.body.functions[c].params.len() == n);
                for &c in user {
                    wanted.push(Some(self.body.vars[self.body.functions[c].params[i].var].ty));
                }
                if candidates.is_empty()
                    && let Some(b) = builtin
                {
                    for sig in b.overloads.iter().filter(|s| {
                        let (min, max) = s.arity();
                        n >= min && max.is_none_or(|m| n <= m)
                    }) {
                        wanted.push(match sig.params.get(i).map(|p| p.ty) {
                            Some(ParamTy::Exact(t)) => Some(t),
                            _ => None,
                        });
                    }
                }
                let first = wanted.first().copied().flatten();
                if wanted.iter().all(|w| *w == first) { first } else { None }
            })
            .collect()
    }

    /// The best user overload: every argument fits (outputs without conversion), fewest conversions, then the one
    /// returning the expected type, then the innermost/first declared.
    fn pick_overload(&self, candidates: &[FunctionId], args: &[Type], expected: Option<Type>) -> Option<FunctionId> {
        let mut best: Option<(u32, bool, FunctionId)> = None;
        for &c in candidates {
            let f = &self.body.functions[c];
            if f.params.len() != args.len() {
                continue;
            }
            let mut cost = 0;
            let mut fits = true;
            for (param, &arg) in f.params.iter().zip(args) {
                let v = &self.body.vars[param.var];
                match coercion(arg, v.ty) {
                    Coercion::Identity => {}
                    Coercion::Implicit if arg.base.is_triple() && v.ty.base.is_triple() => cost += 1,
                    Coercion::Implicit if !v.is_output() => cost += 2,
                    _ => fits = false,
                }
            }
            if !fits {
                continue;
            }
            let misses_expected = expected.is_some_and(|t| t != f.ret);
            if best.is_none_or(|(bc, bm, _)| (cost, misses_expected) < (bc, bm)) {
                best = Some((cost, misses_expected, c));
            }
        }
        best.map(|(_, _, c)| c)
    }

    fn apply_user_call(
        &mut self,
        e: ExprId,
        function: FunctionId,
        args: &[ExprId],
        arg_details: &[Detail],
    ) -> (Type, Detail) {
        let f = self.body.functions[function].clone();
        let info = self.functions.get(function).cloned().unwrap_or_default();
        let mut new_args = Vec::with_capacity(args.len());
        for (i, (&arg, param)) in args.iter().zip(&f.params).enumerate() {
            let formal = self.body.vars[param.var].clone();
            if formal.is_output() {
                // An unqualified output takes its class from what the function stores: varying when the body
                // stores varying values on its own, otherwise assumed to follow the inputs.
                let written = match formal.declared {
                    Some(d) => d,
                    None if info.output_varying.get(i).copied().unwrap_or(false) => Detail::Varying,
                    None => inputs_of_user_call(&f.params, &self.body.vars, arg_details),
                };
                self.check_output_arg(arg, i, &f.name, Some(written));
                new_args.push(arg);
            } else {
                let what = format!("argument {} of `{}`", i + 1, f.name);
                let (arg, _) = self.coerce_for(arg, formal.ty, &what);
                new_args.push(arg);
                if formal.declared == Some(Detail::Uniform) && arg_details[i] == Detail::Varying {
                    let range = self.range(arg);
                    self.error(
                        "varying-to-uniform",
                        range,
                        format!("argument {} of `{}` must be uniform, found a varying value", i + 1, f.name),
                    );
                }
            }
        }
        let detail = match f.ret_detail {
            _ if f.ret == Type::VOID => Detail::Uniform,
            Some(d) => d,
            None if info.result_varying => Detail::Varying,
            None => inputs_of_user_call(&f.params, &self.body.vars, arg_details),
        };
        self.body.exprs[e] = Expr::Call { callee: Callee::User(function), args: new_args.into() };
        self.record(e, f.ret, detail)
    }

    #[allow(clippy::too_many_arguments)]
    fn apply_builtin_call(
        &mut self,
        e: ExprId,
        b: &'static Builtin,
        args: Box<[ExprId]>,
        arg_types: &[Type],
        arg_details: &[Detail],
        inputs_detail: Detail,
        expected: Option<Type>,
    ) -> (Type, Detail) {
        let resolved = match builtins::resolve_call(b, arg_types, expected) {
            Ok(r) => r,
            Err(err) => {
                self.report_call_error(e, b, arg_types, err);
                self.body.exprs[e] = Expr::Call { callee: Callee::Error(SmolStr::new(b.name)), args };
                return self.record(e, Type::ERROR, inputs_detail);
            }
        };
        let sig = &b.overloads[resolved.overload];
        let intrinsic_varying = super::uniform_ctx::intrinsically_varying(b);
        let mut result_detail = if intrinsic_varying { Detail::Varying } else { Detail::Uniform };
        for (i, d) in arg_details.iter().enumerate() {
            if !sig.params.get(i).is_some_and(|p| p.output) {
                result_detail = result_detail.join(*d);
            }
        }
        let mut new_args = Vec::with_capacity(args.len());
        for (i, &arg) in args.iter().enumerate() {
            let output = sig.params.get(i).is_some_and(|p| p.output);
            if output {
                // What another shader's variable holds is unknown here: message passing stores either class.
                let written = if b.effects.is_message_passing { None } else { Some(result_detail) };
                self.check_output_arg(arg, i, b.name, written);
                new_args.push(arg);
            } else {
                let to = resolved.param_types.get(i).copied().unwrap_or(arg_types[i]);
                let what = format!("argument {} of `{}`", i + 1, b.name);
                new_args.push(self.coerce_for(arg, to, &what).0);
            }
        }
        self.body.exprs[e] =
            Expr::Call { callee: Callee::Builtin { name: b.name, overload: resolved.overload }, args: new_args.into() };
        let detail = if resolved.ret == Type::VOID { Detail::Uniform } else { result_detail };
        self.record(e, resolved.ret, detail)
    }

    fn report_call_error(&mut self, e: ExprId, b: &Builtin, arg_types: &[Type], err: CallError) {
        let range = self.range(e);
        let found = arg_types.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(", ");
        let (code, message, list) = match err {
            CallError::Arity { expected, found: n } => {
                let noun = if expected == "1" { "argument" } else { "arguments" };
                ("wrong-argument-count", format!("`{}` takes {expected} {noun}, found {n}", b.name), Vec::new())
            }
            CallError::NoMatch { candidates } => {
                ("no-matching-overload", format!("no overload of `{}` takes ({found})", b.name), candidates)
            }
            CallError::Ambiguous { candidates } => {
                ("ambiguous-call", format!("the call of `{}` with ({found}) is ambiguous", b.name), candidates)
            }
        };
        let d = self.error(code, range, message);
        if !list.is_empty() {
            let shown: Vec<String> = list.iter().take(6).cloned().collect();
            let more = if list.len() > 6 { format!(" (and {} more)", list.len() - 6) } else { String::new() };
            d.help = Some(format!("candidates: {}{more}", shown.join("; ")));
        }
    }

    /// An `output` argument: it must name a writable variable; `written` is the class of what the call stores
    /// (`None`: unknown, as for message passing — inferred locals become varying, declared ones are trusted).
    pub(crate) fn check_output_arg(&mut self, arg: ExprId, index: usize, callee: &str, written: Option<Detail>) {
        let range = self.range(arg);
        let is_place = matches!(self.body.exprs[arg], Expr::Var(_) | Expr::Index { .. });
        if self.type_of(arg).0.is_error() {
            return;
        }
        if !is_place {
            self.error(
                "output-not-assignable",
                range,
                format!("argument {} of `{callee}` is an output: pass a variable", index + 1),
            );
            return;
        }
        if let Some(var) = self.body.place_var(arg) {
            let v = self.body.vars[var].clone();
            let readonly = match v.kind {
                VarKind::Global { writable, .. } => !writable,
                VarKind::Constant => true,
                VarKind::Formal { output, .. } => !output,
                _ => false,
            };
            if readonly {
                let d = self.error(
                    "output-not-assignable",
                    range,
                    format!("argument {} of `{callee}` is an output, but `{}` cannot be assigned", index + 1, v.name),
                );
                if matches!(v.kind, VarKind::Formal { .. }) {
                    d.help = Some(format!("declare the formal as `output {} {}`", v.ty, v.name));
                }
                return;
            }
        }
        match written {
            Some(detail) => self.check_store(arg, detail, range),
            // Another shader's variable may differ per point: an inferred destination becomes varying (a declared
            // one is trusted, the renderer delivers the value in its class).
            None => {
                if let Some(var) = self.body.place_var(arg)
                    && self.inferred(var)
                {
                    self.observe(var, Detail::Varying);
                }
            }
        }
    }

    fn function_signature(&self, function: FunctionId) -> String {
        let f = &self.body.functions[function];
        let params: Vec<String> = f
            .params
            .iter()
            .map(|p| {
                let v = &self.body.vars[p.var];
                let output = if v.is_output() { "output " } else { "" };
                format!("{output}{} {}", v.ty, v.name)
            })
            .collect();
        format!("{} {}({})", f.ret, f.name, params.join("; "))
    }
}

/// The class of a user call's non-output arguments joined: what its results are assumed to follow.
fn inputs_of_user_call(
    params: &[crate::body::Param],
    vars: &la_arena::Arena<crate::body::Variable>,
    arg_details: &[Detail],
) -> Detail {
    params
        .iter()
        .zip(arg_details)
        .filter(|(p, _)| !vars[p.var].is_output())
        .fold(Detail::Uniform, |acc, (_, &d)| acc.join(d))
}
