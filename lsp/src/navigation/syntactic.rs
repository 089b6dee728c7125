//! Name resolution over the file as written, for what the compiler does not lower: file-level functions no shader
//! calls, and headers opened without a file that includes them. It follows RSL's scopes by position (blocks,
//! `for` initializers, parameter lists, nested functions seeing their enclosing variables), skips `extern`
//! re-declarations, and finds functions by name among the nested, file-level and included definitions.
//!
//! Completion reads the same scopes (`visible_at`), because half-typed code at the cursor is rarely lowered.

use lsp_types::Location;
use smol_str::SmolStr;
use syntax::ast::{self, AstNode};
use syntax::{SyntaxKind, SyntaxNode, SyntaxToken, TextRange, TextSize};

use db::SourceFile;

use crate::context::FileCtx;

/// The identifier under the cursor: one starting at `offset`, else one containing or ending there.
pub(crate) fn ident_at(root: &SyntaxNode, offset: TextSize) -> Option<SyntaxToken> {
    if offset > root.text_range().end() {
        return None;
    }
    let at = root.token_at_offset(offset);
    let right = at.clone().right_biased().filter(|t| t.kind() == SyntaxKind::IDENT);
    right.or_else(|| at.left_biased().filter(|t| t.kind() == SyntaxKind::IDENT))
}

/// What a declaration visible at a point declares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum DeclKind {
    Parameter,
    Local,
    Function,
}

/// One declaration visible at a point.
#[derive(Debug, Clone)]
pub(crate) struct Visible {
    pub name: SmolStr,
    /// The `NAME` node.
    pub node: SyntaxNode,
    pub kind: DeclKind,
}

impl Visible {
    /// `uniform float`, `output color[3]`, or a function's signature.
    pub fn detail(&self) -> String {
        let Some(owner) = self.node.parent() else { return String::new() };
        match self.kind {
            DeclKind::Function => signature(&owner),
            DeclKind::Parameter | DeclKind::Local => {
                owner.parent().map(|group| declaration_detail(&group, &owner)).unwrap_or_default()
            }
        }
    }
}

/// The declarations visible at `offset`, innermost scope first and, within a scope, the latest first (so the first
/// of a name is the one that name means there).
pub(crate) fn visible_at(root: &SyntaxNode, offset: TextSize) -> Vec<Visible> {
    let offset = offset.min(root.text_range().end());
    let start = match root.token_at_offset(offset).left_biased() {
        // Just after a block's `}`, its declarations are out of scope.
        Some(token) if token.kind() == SyntaxKind::R_CURLY => token.parent().and_then(|block| block.parent()),
        Some(token) => token.parent(),
        None => Some(root.clone()),
    };
    start.map_or_else(Vec::new, |node| visible_from(&node, offset))
}

/// The declarations visible at `offset` inside `node`, as `visible_at` orders them.
fn visible_from(node: &SyntaxNode, offset: TextSize) -> Vec<Visible> {
    let mut out = Vec::new();
    for scope in node.ancestors() {
        let mut here = Vec::new();
        match scope.kind() {
            SyntaxKind::BLOCK => {
                for stmt in scope.children() {
                    match stmt.kind() {
                        SyntaxKind::VAR_DECL_STMT => locals(&stmt, offset, &mut here),
                        SyntaxKind::FUNCTION_DEF => here.extend(function_decl(&stmt)),
                        _ => {}
                    }
                }
            }
            SyntaxKind::FOR_STMT => {
                for init in scope.children().filter(|c| c.kind() == SyntaxKind::VAR_DECL_STMT) {
                    locals(&init, offset, &mut here);
                }
            }
            SyntaxKind::SHADER_DEF | SyntaxKind::FUNCTION_DEF | SyntaxKind::CLASS_DEF => {
                params(&scope, &mut here);
            }
            _ => {}
        }
        here.reverse();
        out.extend(here);
        let top_level = scope.parent().is_none_or(|p| p.kind() == SyntaxKind::SOURCE_FILE);
        if top_level
            && matches!(scope.kind(), SyntaxKind::SHADER_DEF | SyntaxKind::FUNCTION_DEF | SyntaxKind::CLASS_DEF)
        {
            break;
        }
    }
    out
}

/// The declarators of a (non-`extern`) declaration whose names start before `offset`.
fn locals(stmt: &SyntaxNode, offset: TextSize, out: &mut Vec<Visible>) {
    let Some(decl) = ast::VarDeclStmt::cast(stmt.clone()) else { return };
    if decl.qualifiers().extern_ {
        return;
    }
    for declarator in decl.declarators() {
        let Some(name) = declarator.name() else { continue };
        if name.text().is_empty() || name.syntax().text_range().start() >= offset {
            continue;
        }
        out.push(Visible { name: name.text(), node: name.syntax().clone(), kind: DeclKind::Local });
    }
}

fn params(item: &SyntaxNode, out: &mut Vec<Visible>) {
    let Some(list) = item.children().find_map(ast::ParamList::cast) else { return };
    for group in list.params() {
        for declarator in group.declarators() {
            let Some(name) = declarator.name() else { continue };
            if name.text().is_empty() {
                continue;
            }
            out.push(Visible { name: name.text(), node: name.syntax().clone(), kind: DeclKind::Parameter });
        }
    }
}

fn function_decl(def: &SyntaxNode) -> Option<Visible> {
    let function = ast::FunctionDef::cast(def.clone())?;
    let name = function.name().filter(|n| !n.text().is_empty())?;
    Some(Visible { name: name.text(), node: name.syntax().clone(), kind: DeclKind::Function })
}

/// `output varying color[3]`: the qualifiers and type of a declaration group (`PARAM` or `VAR_DECL_STMT`) with the
/// array size of one of its declarators.
pub(crate) fn declaration_detail(group: &SyntaxNode, declarator: &SyntaxNode) -> String {
    let mut words: Vec<String> = Vec::new();
    for element in group.children_with_tokens() {
        if let Some(token) = element.as_token() {
            if matches!(
                token.kind(),
                SyntaxKind::UNIFORM_KW | SyntaxKind::VARYING_KW | SyntaxKind::OUTPUT_KW | SyntaxKind::EXTERN_KW
            ) {
                words.push(token.text().to_string());
            }
        } else if let Some(node) = element.as_node()
            && node.kind() == SyntaxKind::TYPE_REF
        {
            words.push(compact(&node.text().to_string()));
        }
    }
    let mut detail = words.join(" ");
    if let Some(size) = declarator.children().find(|c| c.kind() == SyntaxKind::ARRAY_SIZE) {
        detail.push_str(&compact(&size.text().to_string()));
    }
    detail
}

/// `float f(float x, output color c)`: a function definition's signature as written (formals joined by commas).
pub(crate) fn signature(def: &SyntaxNode) -> String {
    let Some(function) = ast::FunctionDef::cast(def.clone()) else { return String::new() };
    let ret = function.return_type().map_or_else(|| "void".to_string(), |t| compact(&t.syntax().text().to_string()));
    let name = function.name().map(|n| n.text()).unwrap_or_default();
    let formals: Vec<String> = function
        .param_list()
        .iter()
        .flat_map(|list| list.params())
        .flat_map(|group| {
            let group_node = group.syntax().clone();
            group.declarators().map(move |d| {
                let name = d.name().map(|n| n.text()).unwrap_or_default();
                format!("{} {name}", declaration_detail(&group_node, d.syntax()))
            })
        })
        .collect();
    format!("{ret} {name}({})", formals.join(", "))
}

/// Text with runs of whitespace (and comments' line breaks) collapsed to single spaces.
fn compact(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// What the name under the cursor refers to, syntactically.
enum Target {
    /// A variable, by the `NAME` node declaring it.
    Variable(SyntaxNode),
    /// A function, by name: every definition of it is a candidate (overloads).
    Function(SmolStr),
}

fn target_at(root: &SyntaxNode, offset: TextSize) -> Option<(SyntaxToken, Target)> {
    let token = ident_at(root, offset)?;
    let parent = token.parent()?;
    let name = SmolStr::new(token.text());
    let target = match parent.kind() {
        SyntaxKind::NAME => match parent.parent()?.kind() {
            // `extern float x;` names a variable of an enclosing scope.
            SyntaxKind::DECLARATOR if is_extern(&parent) => Target::Variable(resolve_variable(&parent, &name)?),
            SyntaxKind::DECLARATOR => Target::Variable(parent),
            SyntaxKind::FUNCTION_DEF => Target::Function(name),
            _ => return None,
        },
        SyntaxKind::NAME_REF if is_callee(&parent) => Target::Function(name),
        SyntaxKind::NAME_REF => Target::Variable(resolve_variable(&parent, &name)?),
        _ => return None,
    };
    Some((token, target))
}

/// Whether a declarator's `NAME` is in an `extern` declaration.
fn is_extern(name: &SyntaxNode) -> bool {
    let statement = name.parent().and_then(|declarator| declarator.parent());
    statement.and_then(ast::VarDeclStmt::cast).is_some_and(|decl| decl.qualifiers().extern_)
}

/// Whether a `NAME_REF` is the name of a call.
fn is_callee(name_ref: &SyntaxNode) -> bool {
    name_ref
        .parent()
        .and_then(ast::CallExpr::cast)
        .and_then(|call| call.name_ref())
        .is_some_and(|n| n.syntax() == name_ref)
}

fn resolve_variable(name_ref: &SyntaxNode, name: &str) -> Option<SyntaxNode> {
    visible_from(name_ref, name_ref.text_range().start())
        .into_iter()
        .find(|v| v.kind != DeclKind::Function && v.name == name)
        .map(|v| v.node)
}

/// The files `ctx.file` includes (directly or not) that the database has loaded.
fn included_files(ctx: &FileCtx<'_>) -> Vec<SourceFile> {
    let mut out: Vec<SourceFile> = Vec::new();
    for include in &db::preprocessed(ctx.db, ctx.file).expansion.includes {
        if let Some(file) = include.resolved.and_then(|id| ctx.file_of(id))
            && file != ctx.file
            && !out.contains(&file)
        {
            out.push(file);
        }
    }
    out
}

/// The name ranges of every function definition called `name` in `root` (nested ones included when `nested`).
fn definitions_in(root: &SyntaxNode, name: &str, nested: bool) -> Vec<TextRange> {
    let named = |node: &SyntaxNode| {
        ast::FunctionDef::cast(node.clone())
            .and_then(|f| f.name())
            .filter(|n| n.text() == name)
            .and_then(|n| n.ident())
            .map(|t| t.text_range())
    };
    if nested {
        root.descendants().filter(|n| n.kind() == SyntaxKind::FUNCTION_DEF).filter_map(|n| named(&n)).collect()
    } else {
        root.children().filter_map(|n| named(&n)).collect()
    }
}

/// Every definition of function `name` this file can mean: its own (nested ones included) and its headers'.
fn function_locations(ctx: &FileCtx<'_>, root: &SyntaxNode, name: &str) -> Vec<Location> {
    let lines = ctx.lines();
    let mut out: Vec<Location> = definitions_in(root, name, true)
        .into_iter()
        .map(|range| Location { uri: ctx.uri.clone(), range: lines.range(range) })
        .collect();
    for header in included_files(ctx) {
        let header_root = db::file_syntax(ctx.db, header).syntax();
        let header_lines = ctx.lines_of(header);
        for range in definitions_in(&header_root, name, false) {
            out.push(Location { uri: ctx.uri_of(header), range: header_lines.range(range) });
        }
    }
    out
}

fn name_location(ctx: &FileCtx<'_>, name: &SyntaxNode) -> Location {
    let range = ast::Name::cast(name.clone()).and_then(|n| n.ident()).map_or(name.text_range(), |t| t.text_range());
    Location { uri: ctx.uri.clone(), range: ctx.lines().range(range) }
}

pub(super) fn definition(ctx: &FileCtx<'_>, offset: TextSize) -> Vec<Location> {
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    match target_at(&root, offset) {
        Some((_, Target::Variable(name))) => vec![name_location(ctx, &name)],
        Some((_, Target::Function(name))) => function_locations(ctx, &root, &name),
        None => Vec::new(),
    }
}

pub(super) fn references(ctx: &FileCtx<'_>, offset: TextSize, include_declaration: bool) -> Vec<Location> {
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let Some((token, target)) = target_at(&root, offset) else { return Vec::new() };
    let name = token.text();
    let lines = ctx.lines();
    let uses = |scope: &SyntaxNode, wanted: &dyn Fn(&SyntaxNode) -> bool| -> Vec<Location> {
        scope
            .descendants()
            .filter(|n| n.kind() == SyntaxKind::NAME_REF)
            .filter(|n| ast::NameRef::cast(n.clone()).is_some_and(|r| r.text() == name))
            .filter(|n| wanted(n))
            .map(|n| Location { uri: ctx.uri.clone(), range: lines.range(n.text_range()) })
            .collect()
    };
    match target {
        Target::Variable(decl) => {
            // A variable is visible only inside the top-level item that declares it.
            let scope = decl.ancestors().find(|n| n.parent().is_some_and(|p| p.kind() == SyntaxKind::SOURCE_FILE));
            let scope = scope.unwrap_or_else(|| root.clone());
            let mut out = Vec::new();
            if include_declaration {
                out.push(name_location(ctx, &decl));
            }
            out.extend(uses(&scope, &|n| !is_callee(n) && resolve_variable(n, name).as_ref() == Some(&decl)));
            out
        }
        Target::Function(function) => {
            let mut out = if include_declaration { function_locations(ctx, &root, &function) } else { Vec::new() };
            out.extend(uses(&root, &is_callee));
            out
        }
    }
}
