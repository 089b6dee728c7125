//! Lowering: the typed AST of one shader (and the file-level functions it calls) becomes a position-free `Body`,
//! with names resolved and every range recorded in a separate `BodySourceMap`.
//!
//! File-level functions are lowered on demand, when a call names them, so a shader's body holds exactly the
//! functions it can reach. Nested functions are declared when their block is entered (so they may be called
//! before their definition in that block) and lowered where they stand (so `extern` sees the variables declared
//! before them). Lowering reports only what it can see without types: undefined names, duplicate declarations,
//! misused `extern`, RSL 2.0 constructs.

mod expr;
mod stmt;
pub(crate) mod types;

use rustc_hash::FxHashMap;
use smol_str::SmolStr;
use syntax::TextRange;
use syntax::ast::{self, AstNode};

use crate::body::{Body, Function, FunctionId, Param, Shader, Stmt, VarId, VarKind, Variable};
use crate::diagnostic::HirDiagnostic;
use crate::globals::{self, globals};
use crate::scope::{ScopeKind, Scopes};
use crate::source_map::BodySourceMap;
use crate::ty::{Detail, ShaderKind, Type};

/// One shader's HIR before type checking, its source map, and what lowering found wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoweredShader {
    pub body: Body,
    pub source_map: BodySourceMap,
    pub diagnostics: Vec<HirDiagnostic>,
}

/// Lowers the `index`-th shader (shader or class definition, in source order) of `file`.
pub fn lower_shader(file: &ast::SourceFile, index: usize) -> LoweredShader {
    let items: Vec<ast::Item> = file.items().collect();
    let file_functions: Vec<ast::FunctionDef> = items
        .iter()
        .filter_map(|it| match it {
            ast::Item::Function(f) => Some(f.clone()),
            _ => None,
        })
        .collect();
    let shader = items.iter().filter(|it| matches!(it, ast::Item::Shader(_) | ast::Item::Class(_))).nth(index).cloned();
    let mut ctx = Lowerer::new(file_functions);
    match shader {
        Some(ast::Item::Shader(def)) => ctx.lower_shader_def(&def),
        Some(ast::Item::Class(def)) => ctx.lower_class_def(&def),
        _ => ctx.lower_missing_shader(file.syntax().text_range(), index),
    }
    ctx.lower_pending_functions();
    LoweredShader { body: ctx.body, source_map: ctx.map, diagnostics: ctx.diags }
}

pub(crate) struct Lowerer {
    pub(crate) body: Body,
    pub(crate) map: BodySourceMap,
    pub(crate) diags: Vec<HirDiagnostic>,
    pub(crate) scopes: Scopes,
    kind: ShaderKind,
    /// Globals and constants, allocated as variables the first time they are named.
    globals: FxHashMap<SmolStr, VarId>,
    file_functions: Vec<ast::FunctionDef>,
    /// The indices into `file_functions` of each name (a call looks its name up here, not through every
    /// definition: a file of thousands of functions would lower in quadratic time).
    file_functions_by_name: FxHashMap<SmolStr, Vec<usize>>,
    /// Which file-level functions have been lowered (by index into `file_functions`).
    file_function_ids: FxHashMap<usize, FunctionId>,
    /// File-level functions whose signature exists but whose body is still to lower.
    pending: Vec<(FunctionId, ast::FunctionDef)>,
    /// Nested functions declared on block entry, by the range of their definition.
    predeclared: FxHashMap<TextRange, FunctionId>,
    /// The function whose body is being lowered (for nested functions' `parent`).
    pub(crate) current_function: Option<FunctionId>,
    reported_rsl2: bool,
}

impl Lowerer {
    fn new(file_functions: Vec<ast::FunctionDef>) -> Lowerer {
        let mut file_functions_by_name: FxHashMap<SmolStr, Vec<usize>> = FxHashMap::default();
        for (i, f) in file_functions.iter().enumerate() {
            if let Some(name) = f.name() {
                file_functions_by_name.entry(SmolStr::new(name.text())).or_default().push(i);
            }
        }
        let mut stmts = la_arena::Arena::new();
        let root = stmts.alloc(Stmt::Block(Box::new([])));
        let body = Body {
            exprs: la_arena::Arena::new(),
            stmts,
            vars: la_arena::Arena::new(),
            functions: la_arena::Arena::new(),
            shader: Shader { name: SmolStr::default(), kind: ShaderKind::Surface, params: Vec::new(), body: root },
        };
        Lowerer {
            body,
            map: BodySourceMap::default(),
            diags: Vec::new(),
            scopes: Scopes::default(),
            kind: ShaderKind::Surface,
            globals: FxHashMap::default(),
            file_functions,
            file_functions_by_name,
            file_function_ids: FxHashMap::default(),
            pending: Vec::new(),
            predeclared: FxHashMap::default(),
            current_function: None,
            reported_rsl2: false,
        }
    }

    fn lower_shader_def(&mut self, def: &ast::ShaderDef) {
        let (kind, note) = match def.shader_kind() {
            Some(k) => types::shader_kind(k),
            None => (ShaderKind::Surface, None),
        };
        self.kind = kind;
        let name = def.name().map(|n| n.text()).unwrap_or_default();
        let name_range = def.name().map_or(def.syntax().text_range(), |n| n.syntax().text_range());
        self.map.shader = name_range;
        if let Some(note) = note {
            self.diags.push(HirDiagnostic::warning("obsolete-shader-type", name_range, note));
        }
        self.body.shader.name = name;
        self.body.shader.kind = kind;
        self.scopes.push(ScopeKind::Shader);
        let params = self.lower_params(def.param_list(), None);
        self.body.shader.params = params;
        let root = self.body.shader.body;
        match def.body() {
            Some(block) => {
                let items = self.lower_block_items(&block);
                self.body.stmts[root] = Stmt::Block(items.into());
                self.map.stmts.insert(root, block.syntax().text_range());
            }
            None => {
                self.map.stmts.insert(root, name_range);
            }
        }
        self.scopes.pop();
    }

    /// RSL 2.0 classes: the parameters are lowered (so the shader lists them); the methods are not analysed.
    fn lower_class_def(&mut self, def: &ast::ClassDef) {
        self.kind = ShaderKind::Class;
        let name_range = def.name().map_or(def.syntax().text_range(), |n| n.syntax().text_range());
        self.map.shader = name_range;
        self.body.shader.name = def.name().map(|n| n.text()).unwrap_or_default();
        self.body.shader.kind = ShaderKind::Class;
        self.scopes.push(ScopeKind::Shader);
        self.body.shader.params = self.lower_params(def.param_list(), None);
        self.scopes.pop();
        self.report_rsl2(name_range, "RSL 2.0 classes are parsed but not yet analysed");
    }

    fn lower_missing_shader(&mut self, range: TextRange, index: usize) {
        self.map.shader = TextRange::empty(range.start());
        self.diags.push(HirDiagnostic::error(
            "no-such-shader",
            self.map.shader,
            format!("the file has no shader number {index}"),
        ));
    }

    pub(crate) fn report_rsl2(&mut self, range: TextRange, message: &str) {
        if !self.reported_rsl2 {
            self.reported_rsl2 = true;
            self.diags.push(
                HirDiagnostic::warning("rsl2-unsupported", range, message)
                    .with_help("classic RSL shaders are checked fully; RSL 2.0 semantics come later"),
            );
        }
    }

    /// Shader parameters (`function: None`) or function formals, declared in the innermost scope.
    fn lower_params(&mut self, list: Option<ast::ParamList>, function: Option<FunctionId>) -> Vec<Param> {
        let mut out = Vec::new();
        let Some(list) = list else { return out };
        for group in list.params() {
            let q = group.qualifiers();
            let declared = types::detail(q);
            for decl in group.declarators() {
                let ty = types::declared_type(group.type_ref(), &decl, &mut self.diags);
                let kind = match function {
                    None => VarKind::ShaderParam { output: q.output },
                    Some(function) => VarKind::Formal { function, output: q.output },
                };
                let default = match (function, decl.initializer()) {
                    (None, Some(init)) => Some(self.lower_expr(Some(init))),
                    _ => None,
                };
                let name = decl.name().map(|n| n.text()).unwrap_or_default();
                let range = decl.name().map_or(decl.syntax().text_range(), |n| n.syntax().text_range());
                // A default whose expression the parser could not read was reported by the parser already.
                let has_eq = decl.syntax().children_with_tokens().any(|t| t.kind() == syntax::SyntaxKind::EQ);
                if function.is_none() && default.is_none() && !name.is_empty() && !has_eq {
                    self.diags.push(
                        HirDiagnostic::error(
                            "missing-default",
                            range,
                            format!("shader parameter `{name}` has no default value"),
                        )
                        .with_help(format!("write `{name} = value`: a shader parameter needs a default")),
                    );
                }
                let var = self.declare_var(name, ty, declared, kind, range, "parameter");
                out.push(Param { var, default });
            }
        }
        out
    }

    /// Allocates a variable and declares it in the innermost scope, reporting a duplicate there.
    pub(crate) fn declare_var(
        &mut self,
        name: SmolStr,
        ty: Type,
        declared: Option<Detail>,
        kind: VarKind,
        range: TextRange,
        what: &str,
    ) -> VarId {
        let var = self.body.vars.alloc(Variable { name: name.clone(), ty, declared, kind });
        self.map.vars.insert(var, range);
        if name.is_empty() {
            return var;
        }
        if let Err(previous) = self.scopes.declare_var(name.clone(), var) {
            let mut d =
                HirDiagnostic::error("duplicate-definition", range, format!("{what} `{name}` is declared twice"));
            if let Some(first) = self.map.var_range(previous) {
                d = d.with_related(first, "first declared here");
            }
            self.diags.push(d);
        }
        var
    }

    /// A function's signature: allocated with an empty body block, formals lowered in a fresh function scope that
    /// the caller pops (or keeps, to lower the body).
    fn lower_signature(&mut self, def: &ast::FunctionDef, nested: bool) -> FunctionId {
        let name = def.name().map(|n| n.text()).unwrap_or_default();
        let ret = match def.return_type() {
            Some(t) => types::base_type(&t, &mut self.diags).map_or(Type::ERROR, Type::scalar),
            None => Type::VOID,
        };
        let q = def.qualifiers();
        let body = self.body.stmts.alloc(Stmt::Block(Box::new([])));
        let function = self.body.functions.alloc(Function {
            name,
            ret,
            ret_detail: types::detail(q),
            params: Vec::new(),
            body,
            parent: self.current_function,
            nested,
        });
        let range = def.name().map_or(def.syntax().text_range(), |n| n.syntax().text_range());
        self.map.functions.insert(function, range);
        self.map.stmts.insert(body, def.body().map_or(range, |b| b.syntax().text_range()));
        // The formals live in a scope of their own; it is rebuilt when the body is lowered.
        self.scopes.push(ScopeKind::Function);
        let params = self.lower_params(def.param_list(), Some(function));
        self.scopes.pop();
        self.body.functions[function].params = params;
        function
    }

    /// Lowers a function's body in a function scope holding its formals (pushed on the current scopes).
    fn lower_function_body(&mut self, function: FunctionId, def: &ast::FunctionDef) {
        let saved = self.current_function.replace(function);
        self.scopes.push(ScopeKind::Function);
        let params = self.body.functions[function].params.clone();
        for p in &params {
            let name = self.body.vars[p.var].name.clone();
            if !name.is_empty() {
                // Duplicates were reported with the signature.
                let _ = self.scopes.declare_var(name, p.var);
            }
        }
        let items = match def.body() {
            Some(block) => self.lower_block_items(&block),
            None => Vec::new(),
        };
        let body = self.body.functions[function].body;
        self.body.stmts[body] = Stmt::Block(items.into());
        self.scopes.pop();
        self.current_function = saved;
    }

    /// The user functions called `name` visible here: nested ones (innermost first), then file-level ones,
    /// lowered on first use.
    pub(crate) fn function_candidates(&mut self, name: &str) -> Vec<FunctionId> {
        let mut found = self.scopes.lookup_functions(name);
        let indices = self.file_functions_by_name.get(name).cloned().unwrap_or_default();
        for i in indices {
            let id = match self.file_function_ids.get(&i) {
                Some(&id) => id,
                None => {
                    let def = self.file_functions[i].clone();
                    let saved = self.current_function.take();
                    let id = self.lower_signature(&def, false);
                    self.current_function = saved;
                    self.file_function_ids.insert(i, id);
                    self.pending.push((id, def));
                    id
                }
            };
            found.push(id);
        }
        found
    }

    /// Whether a user function called `name` is visible, without lowering it.
    pub(crate) fn has_function_named(&self, name: &str) -> bool {
        !self.scopes.lookup_functions(name).is_empty() || self.file_functions_by_name.contains_key(name)
    }

    fn lower_pending_functions(&mut self) {
        while let Some((function, def)) = self.pending.pop() {
            let saved = std::mem::take(&mut self.scopes);
            self.lower_function_body(function, &def);
            self.scopes = saved;
        }
        self.report_duplicate_file_functions();
    }

    /// Two file-level definitions with the same name and formal types (among those lowered).
    fn report_duplicate_file_functions(&mut self) {
        let mut ids: Vec<(usize, FunctionId)> = self.file_function_ids.iter().map(|(&i, &f)| (i, f)).collect();
        ids.sort();
        // Each definition against the earlier ones of its name only.
        let mut earlier: FxHashMap<SmolStr, Vec<FunctionId>> = FxHashMap::default();
        let mut duplicates = Vec::new();
        for &(_, a) in &ids {
            let same_name = earlier.entry(self.body.functions[a].name.clone()).or_default();
            if let Some(&b) = same_name.iter().find(|&&b| self.same_signature(a, b)) {
                duplicates.push((a, b));
            }
            same_name.push(a);
        }
        for (a, b) in duplicates {
            self.report_duplicate_function(a, b);
        }
    }

    /// `again` has the name and formal types of `first`, defined before it.
    fn report_duplicate_function(&mut self, again: FunctionId, first: FunctionId) {
        let name = self.body.functions[again].name.clone();
        let (range, first) = (self.map.function_range(again), self.map.function_range(first));
        self.diags.push(
            HirDiagnostic::error(
                "duplicate-definition",
                range,
                format!("function `{name}` is defined twice with the same formals"),
            )
            .with_related(first, "first defined here"),
        );
    }

    pub(crate) fn same_signature(&self, a: FunctionId, b: FunctionId) -> bool {
        let (fa, fb) = (&self.body.functions[a], &self.body.functions[b]);
        fa.name == fb.name
            && fa.params.len() == fb.params.len()
            && fa.params.iter().zip(&fb.params).all(|(x, y)| self.body.vars[x.var].ty == self.body.vars[y.var].ty)
    }

    /// Declares the nested functions of a block before its statements are lowered.
    pub(crate) fn predeclare_functions(&mut self, block: &ast::Block) {
        for stmt in block.statements() {
            if let ast::Stmt::FunctionDef(def) = stmt {
                let id = self.lower_signature(&def, true);
                let name = self.body.functions[id].name.clone();
                let duplicate =
                    self.scopes.local_functions(&name).iter().copied().find(|&other| self.same_signature(id, other));
                if let Some(other) = duplicate {
                    self.report_duplicate_function(id, other);
                }
                self.scopes.declare_function(name, id);
                self.predeclared.insert(def.syntax().text_range(), id);
            }
        }
    }

    pub(crate) fn lower_nested_function(&mut self, def: &ast::FunctionDef) -> FunctionId {
        let id = match self.predeclared.get(&def.syntax().text_range()) {
            Some(&id) => id,
            None => {
                let id = self.lower_signature(def, true);
                let name = self.body.functions[id].name.clone();
                self.scopes.declare_function(name, id);
                id
            }
        };
        self.lower_function_body(id, def);
        id
    }

    /// A global variable or constant of this shader kind, as a variable of the body.
    pub(crate) fn global(&mut self, name: &str) -> Option<VarId> {
        if let Some(&var) = self.globals.get(name) {
            return Some(var);
        }
        let (global, kind) = if let Some(g) = globals::global(self.kind, name) {
            (g, VarKind::Global { writable: g.writable, light_loops_only: g.only_in_light_loops })
        } else {
            let g = globals::global_constants().iter().find(|g| g.name == name)?;
            (g, VarKind::Constant)
        };
        let var = self.body.vars.alloc(Variable {
            name: SmolStr::new(global.name),
            ty: global.ty,
            declared: Some(global.detail),
            kind,
        });
        self.globals.insert(SmolStr::new(name), var);
        Some(var)
    }

    /// A standard global of *another* shader kind (`Ps` in a surface, `s` in an imager). Classic compilers (aqsl)
    /// declare every standard variable in every shader, so such code compiles there; relit accepts it read-only
    /// with a warning that its value is unspecified here, instead of an undefined-name error.
    pub(crate) fn foreign_global(&mut self, name: &str, range: TextRange) -> Option<VarId> {
        const KINDS: [ShaderKind; 5] =
            [ShaderKind::Surface, ShaderKind::Light, ShaderKind::Displacement, ShaderKind::Volume, ShaderKind::Imager];
        if let Some(&var) = self.globals.get(name) {
            return Some(var);
        }
        let (owner, global) = KINDS.iter().find_map(|&k| globals::global(k, name).map(|g| (k, g)))?;
        let var = self.body.vars.alloc(Variable {
            name: SmolStr::new(global.name),
            ty: global.ty,
            declared: Some(global.detail),
            kind: VarKind::Global { writable: false, light_loops_only: false },
        });
        self.globals.insert(SmolStr::new(name), var);
        self.diags.push(
            HirDiagnostic::warning(
                "foreign-global",
                range,
                format!(
                    "`{name}` is not a global variable of {} shaders (it belongs to {} shaders): its value is unspecified here",
                    self.kind.name(),
                    owner.name()
                ),
            )
            .with_help("compute the value you need, or pass it as a shader parameter"),
        );
        Some(var)
    }

    /// Every global and constant name of this shader kind (for suggestions).
    pub(crate) fn global_names(&self) -> impl Iterator<Item = &'static str> {
        globals(self.kind).iter().chain(globals::global_constants()).map(|g| g.name)
    }
}
