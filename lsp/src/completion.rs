//! Completion of what a name at the cursor can be — the locals and parameters in scope, the file's functions (its
//! headers' included) and macros, the global variables of the enclosing shader's kind, the built-in functions and
//! the keywords — and signature help inside a call (`signatures`).
//!
//! Everything is read from the file as written and from per-file summaries, never from a lowered body, so it
//! answers in half-typed code. Inside comments, strings and numbers, and where a new name is being declared, it
//! offers nothing; on a directive line it offers directive names or macros.

mod signatures;

use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionItemLabelDetails, Documentation, MarkupContent, MarkupKind, Position,
    SignatureHelp,
};
use rustc_hash::{FxHashMap, FxHashSet};
use syntax::ast::{self, AstNode};
use syntax::{SyntaxKind, SyntaxNode, SyntaxToken, TextSize};

use hir::ShaderKind;

use crate::context::FileCtx;
use crate::navigation::syntactic::{self, DeclKind};

pub fn completion(ctx: &FileCtx<'_>, position: Position) -> Vec<CompletionItem> {
    let offset = ctx.lines().offset(position);
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let mut items = Items::default();
    match place_at(&root, offset) {
        Place::Nothing => {}
        Place::DirectiveName => {
            for name in DIRECTIVES {
                items.push(item(name, CompletionItemKind::KEYWORD, Group::Keyword, None, None));
            }
        }
        Place::MacroName => add_macros(ctx, offset, &mut items),
        Place::Code => {
            add_scope(&root, offset, &mut items);
            add_functions(ctx, &mut items);
            add_macros(ctx, offset, &mut items);
            add_globals(shader_kind_at(&root, offset), &mut items);
            add_builtins(&mut items);
            add_keywords(&root, offset, &mut items);
        }
    }
    items.list
}

pub fn signature_help(ctx: &FileCtx<'_>, position: Position) -> Option<SignatureHelp> {
    signatures::signature_help(ctx, ctx.lines().offset(position))
}

const DIRECTIVES: [&str; 13] = [
    "define", "undef", "include", "if", "ifdef", "ifndef", "elif", "else", "endif", "line", "pragma", "error",
    "warning",
];

const TYPES: [&str; 8] = ["float", "point", "vector", "normal", "color", "matrix", "string", "void"];
const QUALIFIERS: [&str; 4] = ["uniform", "varying", "output", "extern"];
const STATEMENTS: [&str; 11] =
    ["if", "else", "while", "for", "break", "continue", "return", "illuminance", "illuminate", "solar", "gather"];
const SHADER_KINDS: [&str; 6] = ["surface", "light", "displacement", "volume", "imager", "transformation"];

/// What the cursor is in, for what to offer.
enum Place {
    /// A comment, string or number, or a name being declared.
    Nothing,
    /// Just after `#` on a directive line.
    DirectiveName,
    /// After `#ifdef`, `#ifndef`, `#undef`, or in `#if` / `#elif`.
    MacroName,
    Code,
}

fn place_at(root: &SyntaxNode, offset: TextSize) -> Place {
    let offset = offset.min(root.text_range().end());
    let Some(token) = root.token_at_offset(offset).left_biased() else { return Place::Code };
    let inside = token.text_range().start() < offset && offset < token.text_range().end();
    let at_end = token.text_range().end() == offset;
    let text = token.text();
    match token.kind() {
        SyntaxKind::COMMENT if inside || (at_end && text.starts_with("//")) => Place::Nothing,
        SyntaxKind::COMMENT if at_end && !text.ends_with("*/") => Place::Nothing,
        SyntaxKind::STRING if inside || (at_end && (text.len() < 2 || !text.ends_with('"'))) => Place::Nothing,
        SyntaxKind::NUMBER if at_end || inside => Place::Nothing,
        SyntaxKind::PP_DIRECTIVE | SyntaxKind::PP_DISABLED if inside || at_end => {
            let before = text.get(..usize::from(offset - token.text_range().start())).unwrap_or(text);
            directive_place(before)
        }
        SyntaxKind::IDENT if declares(&token) => Place::Nothing,
        _ => Place::Code,
    }
}

/// Where in a directive line the cursor is, given the line's text before it.
fn directive_place(before: &str) -> Place {
    let Some(rest) = before.trim_start().strip_prefix('#') else { return Place::Code };
    let rest = rest.trim_start();
    let word_end = rest.find(|c: char| !c.is_ascii_alphanumeric() && c != '_').unwrap_or(rest.len());
    if word_end == rest.len() {
        return Place::DirectiveName;
    }
    match &rest[..word_end] {
        "ifdef" | "ifndef" | "undef" | "if" | "elif" => Place::MacroName,
        "include" | "error" | "warning" | "pragma" | "line" => Place::Nothing,
        // A macro's name or body: its name is new, its body is code.
        "define" => {
            let after = rest[word_end..].trim_start();
            let name_end = after.find(|c: char| !c.is_ascii_alphanumeric() && c != '_').unwrap_or(after.len());
            if name_end == after.len() { Place::Nothing } else { Place::Code }
        }
        _ => Place::Code,
    }
}

/// Whether an identifier is a name being declared (a variable, parameter, function or shader name).
fn declares(token: &SyntaxToken) -> bool {
    token.parent().is_some_and(|p| p.kind() == SyntaxKind::NAME)
}

/// Groups, in the order the list shows them (`sort_text`).
#[derive(Clone, Copy)]
enum Group {
    Scope,
    Function,
    Macro,
    Global,
    Builtin,
    Keyword,
}

#[derive(Default)]
struct Items {
    list: Vec<CompletionItem>,
    labels: FxHashSet<String>,
}

impl Items {
    /// Adds an item unless one with its label is already there (inner declarations shadow outer ones).
    fn push(&mut self, item: CompletionItem) {
        if self.labels.insert(item.label.clone()) {
            self.list.push(item);
        }
    }
}

fn item(
    label: &str,
    kind: CompletionItemKind,
    group: Group,
    detail: Option<String>,
    doc: Option<String>,
) -> CompletionItem {
    let description = match group {
        Group::Scope => None,
        Group::Function => Some("function"),
        Group::Macro => Some("macro"),
        Group::Global => Some("global"),
        Group::Builtin => Some("built-in"),
        Group::Keyword => None,
    };
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail,
        label_details: description
            .map(|d| CompletionItemLabelDetails { detail: None, description: Some(d.to_string()) }),
        documentation: doc
            .map(|value| Documentation::MarkupContent(MarkupContent { kind: MarkupKind::PlainText, value })),
        sort_text: Some(format!("{}{label}", group as u8)),
        ..CompletionItem::default()
    }
}

/// Locals, parameters and nested functions visible at the cursor.
fn add_scope(root: &SyntaxNode, offset: TextSize, items: &mut Items) {
    for visible in syntactic::visible_at(root, offset) {
        let (kind, what) = match visible.kind {
            DeclKind::Parameter => (CompletionItemKind::VARIABLE, "parameter"),
            DeclKind::Local => (CompletionItemKind::VARIABLE, "local"),
            DeclKind::Function => (CompletionItemKind::FUNCTION, "function"),
        };
        let detail = visible.detail();
        let mut item = item(&visible.name, kind, Group::Scope, Some(detail), None);
        item.label_details = Some(CompletionItemLabelDetails { detail: None, description: Some(what.to_string()) });
        items.push(item);
    }
}

/// The file-level functions the file sees (its own and its headers'), overloads in one item.
fn add_functions(ctx: &FileCtx<'_>, items: &mut Items) {
    let mut by_name: FxHashMap<&str, Vec<String>> = FxHashMap::default();
    let mut order = Vec::new();
    for function in &db::file_item_tree(ctx.db, ctx.file).functions {
        if function.name.is_empty() {
            continue;
        }
        let (prefix, parts) = signatures::user_parts(function);
        let labels = by_name.entry(function.name.as_str()).or_insert_with(|| {
            order.push(function.name.as_str());
            Vec::new()
        });
        labels.push(format!("{prefix}({})", parts.join(", ")));
    }
    for name in order {
        let detail = overloads(&by_name[name]);
        items.push(item(name, CompletionItemKind::FUNCTION, Group::Function, Some(detail), None));
    }
}

/// The macros defined before the cursor (a header's anywhere, as it is included before the code that uses it).
fn add_macros(ctx: &FileCtx<'_>, offset: TextSize, items: &mut Items) {
    let own = *ctx.file.id(ctx.db);
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    for def in expansion.macros.iter().rev() {
        if def.name_range.file == own && !def.from_config && def.name_range.range.start() >= offset {
            continue;
        }
        let head = match &def.params {
            Some(params) => format!("{}({})", def.name, params.join(", ")),
            None => def.name.to_string(),
        };
        let kind = if def.params.is_some() { CompletionItemKind::FUNCTION } else { CompletionItemKind::CONSTANT };
        let detail = format!("#define {head} {}", def.body);
        items.push(item(&def.name, kind, Group::Macro, Some(detail.trim_end().to_string()), None));
    }
}

/// The shader kind whose globals the cursor sees: the enclosing shader's, or `None` outside shaders (a function
/// runs in any shader).
fn shader_kind_at(root: &SyntaxNode, offset: TextSize) -> Option<ShaderKind> {
    let offset = offset.min(root.text_range().end());
    let token = root.token_at_offset(offset).left_biased()?;
    let shader = token.parent_ancestors().find_map(ast::ShaderDef::cast)?;
    Some(shader.shader_kind().and_then(|k| ShaderKind::from_name(k.as_str())).unwrap_or(ShaderKind::Surface))
}

fn add_globals(kind: Option<ShaderKind>, items: &mut Items) {
    const KINDS: [ShaderKind; 5] =
        [ShaderKind::Surface, ShaderKind::Light, ShaderKind::Displacement, ShaderKind::Volume, ShaderKind::Imager];
    let kinds: &[ShaderKind] = match &kind {
        Some(kind) => std::slice::from_ref(kind),
        None => &KINDS,
    };
    let globals = kinds.iter().flat_map(|&k| hir::globals(k)).chain(hir::global_constants());
    for global in globals {
        let class = match global.detail {
            hir::Detail::Uniform => "uniform",
            hir::Detail::Varying => "varying",
        };
        let detail = format!("{class} {}", global.ty);
        let mut doc = global.doc.to_string();
        if global.only_in_light_loops {
            doc.push_str(" (inside light loops)");
        }
        items.push(item(global.name, CompletionItemKind::VARIABLE, Group::Global, Some(detail), Some(doc)));
    }
}

fn add_builtins(items: &mut Items) {
    for builtin in hir::builtins::all() {
        let labels: Vec<String> = builtin.overloads.iter().map(|s| s.display(builtin.name)).collect();
        let doc = Some(builtin.doc.to_string());
        items.push(item(builtin.name, CompletionItemKind::FUNCTION, Group::Builtin, Some(overloads(&labels)), doc));
    }
}

/// The first signature, and how many more there are.
fn overloads(labels: &[String]) -> String {
    match labels {
        [] => String::new(),
        [one] => one.clone(),
        [first, rest @ ..] => format!("{first} (+{} overloads)", rest.len()),
    }
}

/// Types and qualifiers everywhere; statements inside bodies; shader kinds at top level.
fn add_keywords(root: &SyntaxNode, offset: TextSize, items: &mut Items) {
    let offset = offset.min(root.text_range().end());
    let in_body = root
        .token_at_offset(offset)
        .left_biased()
        .is_some_and(|t| t.parent_ancestors().any(|n| n.kind() == SyntaxKind::BLOCK));
    let in_item = root.token_at_offset(offset).left_biased().is_some_and(|t| {
        t.parent_ancestors().any(|n| {
            matches!(n.kind(), SyntaxKind::SHADER_DEF | SyntaxKind::FUNCTION_DEF | SyntaxKind::CLASS_DEF)
                && n.text_range().end() > offset
        })
    });
    let mut words: Vec<&str> = TYPES.iter().chain(&QUALIFIERS).copied().collect();
    if in_body {
        words.extend(STATEMENTS);
    }
    if !in_item {
        words.extend(SHADER_KINDS);
    }
    for word in words {
        items.push(item(word, CompletionItemKind::KEYWORD, Group::Keyword, None, None));
    }
}

#[cfg(test)]
mod tests;
