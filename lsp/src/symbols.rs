//! Document symbols, the editor's outline of a file as written: shaders (classes, with their kind as detail) with
//! their parameters as fields, functions with their formals and nested functions, RSL 2.0 classes and structs with
//! their members, and the file's own `#define`s. A symbol's range is the whole item; its selection range the name.
//! Functions show their signature as detail, parameters their qualifiers and type.

use lsp_types::{DocumentSymbol, SymbolKind};
use syntax::ast::{self, AstNode};
use syntax::{SyntaxKind, SyntaxNode, TextRange};

use crate::context::FileCtx;
use crate::convert::LineMap;
use crate::navigation::syntactic::{declaration_detail, signature};

pub fn document_symbols(ctx: &FileCtx<'_>) -> Vec<DocumentSymbol> {
    let lines = ctx.lines();
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let mut out: Vec<(TextRange, DocumentSymbol)> = Vec::new();
    let tree = ast::SourceFile::cast(root.clone());
    for item in tree.iter().flat_map(|t| t.items()) {
        let range = item.syntax().text_range();
        let symbol = match &item {
            ast::Item::Shader(def) => {
                let detail = def.shader_kind().map(|k| k.as_str().to_string());
                let mut children = params(&lines, def.param_list(), SymbolKind::FIELD);
                children.extend(nested_functions(&lines, def.body()));
                let name = def.name().and_then(|n| n.ident());
                Some(symbol(&lines, name.as_ref(), SymbolKind::CLASS, detail, range, children))
            }
            ast::Item::Function(def) => Some(function(&lines, def)),
            ast::Item::Class(def) => {
                let mut children = params(&lines, def.param_list(), SymbolKind::FIELD);
                for member in def.members() {
                    match member {
                        ast::ClassMember::Method(method) => {
                            let mut method = function(&lines, &method);
                            method.kind = SymbolKind::METHOD;
                            children.push(method);
                        }
                        ast::ClassMember::Field(field) => children.extend(variables(&lines, &field, SymbolKind::FIELD)),
                    }
                }
                let name = def.name().and_then(|n| n.ident());
                Some(symbol(&lines, name.as_ref(), SymbolKind::CLASS, Some("class".into()), range, children))
            }
            ast::Item::Struct(def) => {
                let children = def.fields().flat_map(|f| variables(&lines, &f, SymbolKind::FIELD)).collect();
                let name = def.name().and_then(|n| n.ident());
                Some(symbol(&lines, name.as_ref(), SymbolKind::STRUCT, Some("struct".into()), range, children))
            }
            ast::Item::VarDecl(decl) => {
                out.extend(variables(&lines, decl, SymbolKind::VARIABLE).into_iter().map(|s| (range, s)));
                None
            }
        };
        out.extend(symbol.map(|s| (range, s)));
    }
    out.extend(macros(ctx, &root, &lines));
    out.sort_by_key(|(range, _)| range.start());
    out.into_iter().map(|(_, s)| s).collect()
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` must be written, though LSP replaced it with `tags`.
fn symbol(
    lines: &LineMap<'_>,
    name: Option<&syntax::SyntaxToken>,
    kind: SymbolKind,
    detail: Option<String>,
    range: TextRange,
    children: Vec<DocumentSymbol>,
) -> DocumentSymbol {
    // Editors reject empty names; a name-less item (half-typed) still gets an entry.
    let (text, selection) = match name {
        Some(token) if !token.text().is_empty() => (token.text().to_string(), token.text_range()),
        _ => ("<unnamed>".to_string(), TextRange::empty(range.start())),
    };
    DocumentSymbol {
        name: text,
        detail: detail.filter(|d| !d.is_empty()),
        kind,
        tags: None,
        deprecated: None,
        range: lines.range(range),
        selection_range: lines.range(selection),
        children: (!children.is_empty()).then_some(children),
    }
}

/// A function with its formals and nested functions; the detail is its signature.
fn function(lines: &LineMap<'_>, def: &ast::FunctionDef) -> DocumentSymbol {
    let mut children = params(lines, def.param_list(), SymbolKind::VARIABLE);
    children.extend(nested_functions(lines, def.body()));
    let name = def.name().and_then(|n| n.ident());
    // `float(float x, output color c)`: the signature without the name the outline shows beside it.
    let full = signature(def.syntax());
    let detail = match name.as_ref().map(|n| format!(" {}(", n.text())) {
        Some(head) => Some(full.replacen(&head, "(", 1)),
        None => Some(full),
    };
    symbol(lines, name.as_ref(), SymbolKind::FUNCTION, detail, def.syntax().text_range(), children)
}

/// Functions defined anywhere inside a body (nested in blocks too), outermost only.
fn nested_functions(lines: &LineMap<'_>, body: Option<ast::Block>) -> Vec<DocumentSymbol> {
    let Some(body) = body else { return Vec::new() };
    let mut out = Vec::new();
    let mut stack: Vec<SyntaxNode> = body.syntax().children().collect();
    stack.reverse();
    while let Some(node) = stack.pop() {
        if let Some(def) = ast::FunctionDef::cast(node.clone()) {
            out.push(function(lines, &def));
            continue;
        }
        let mut children: Vec<SyntaxNode> = node.children().collect();
        children.reverse();
        stack.extend(children);
    }
    out
}

/// One symbol per declarator of a parameter list; a group of one declarator spans its type too.
fn params(lines: &LineMap<'_>, list: Option<ast::ParamList>, kind: SymbolKind) -> Vec<DocumentSymbol> {
    let mut out = Vec::new();
    for group in list.iter().flat_map(|l| l.params()) {
        out.extend(declarators(lines, group.syntax(), kind));
    }
    out
}

fn variables(lines: &LineMap<'_>, decl: &ast::VarDeclStmt, kind: SymbolKind) -> Vec<DocumentSymbol> {
    declarators(lines, decl.syntax(), kind)
}

fn declarators(lines: &LineMap<'_>, group: &SyntaxNode, kind: SymbolKind) -> Vec<DocumentSymbol> {
    let all: Vec<ast::Declarator> = group.children().filter_map(ast::Declarator::cast).collect();
    all.iter()
        .map(|declarator| {
            let range = if all.len() == 1 { group.text_range() } else { declarator.syntax().text_range() };
            let name = declarator.name().and_then(|n| n.ident());
            let detail = Some(declaration_detail(group, declarator.syntax()));
            symbol(lines, name.as_ref(), kind, detail, range, Vec::new())
        })
        .collect()
}

/// The `#define`s written in this file, each spanning its directive line.
fn macros(ctx: &FileCtx<'_>, root: &SyntaxNode, lines: &LineMap<'_>) -> Vec<(TextRange, DocumentSymbol)> {
    let own = *ctx.file.id(ctx.db);
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    let end = root.text_range().end();
    let mut out = Vec::new();
    for def in expansion.macros.iter().filter(|d| d.name_range.file == own && !d.from_config) {
        let name_range = def.name_range.range;
        if name_range.end() > end || name_range.is_empty() {
            continue;
        }
        let directive = root
            .token_at_offset(name_range.start())
            .find(|t| t.kind() == SyntaxKind::PP_DIRECTIVE && t.text_range().contains_range(name_range));
        let range = directive.map_or(name_range, |t| t.text_range());
        let detail = match &def.params {
            Some(params) => format!("({}) {}", params.join(", "), def.body),
            None => def.body.clone(),
        };
        #[allow(deprecated)]
        let symbol = DocumentSymbol {
            name: def.name.to_string(),
            detail: Some(detail.trim().to_string()).filter(|d| !d.is_empty()),
            kind: SymbolKind::CONSTANT,
            tags: None,
            deprecated: None,
            range: lines.range(range),
            selection_range: lines.range(name_range),
            children: None,
        };
        out.push((range, symbol));
    }
    out
}

#[cfg(test)]
mod tests {
    use std::fmt::Write;

    use db::RootDatabase;
    use lsp_types::DocumentSymbol;

    use crate::context::FileCtx;
    use crate::convert::{PositionEncoding, uri_from_path};

    fn outline(text: &str) -> String {
        let mut db = RootDatabase::default();
        let path = std::path::Path::new("/t/x.sl");
        let file = db.set_file(path, text.as_bytes());
        let ctx = FileCtx::new(&db, file, uri_from_path(path), PositionEncoding::Utf16);
        let mut out = String::new();
        render(&super::document_symbols(&ctx), 0, &mut out);
        out
    }

    fn render(symbols: &[DocumentSymbol], depth: usize, out: &mut String) {
        for s in symbols {
            let (r, n) = (s.range, s.selection_range);
            let contained = r.start <= n.start && n.end <= r.end;
            let _ = writeln!(
                out,
                "{:indent$}{:?} {} [{}] {}:{}-{}:{} name {}:{}{}",
                "",
                s.kind,
                s.name,
                s.detail.as_deref().unwrap_or(""),
                r.start.line + 1,
                r.start.character + 1,
                r.end.line + 1,
                r.end.character + 1,
                n.start.line + 1,
                n.start.character + 1,
                if contained { "" } else { " NOT INSIDE" },
                indent = depth * 2
            );
            render(s.children.as_deref().unwrap_or(&[]), depth + 1, out);
        }
    }

    #[test]
    fn symbols_of_the_functions_fixture() {
        insta::assert_snapshot!(outline(include_str!("../../corpus/shaders/fixtures/functions.sl")));
    }

    #[test]
    fn symbols_of_a_standard_shader_with_macros() {
        insta::assert_snapshot!(outline(include_str!("../../corpus/shaders/standard/plastic.sl")));
        let text = "#define GAIN 2\n#define SQ(x) \\\n    ((x) * (x))\nlight l(output float k = 1, j;) {}\n";
        insta::assert_snapshot!("symbols_of_macros_and_a_light", outline(text));
    }

    #[test]
    fn half_typed_items_still_get_named_entries() {
        for text in ["surface", "float (", "surface s(float", "struct { float a; }", "}}{{", ""] {
            let out = outline(text);
            assert!(!out.contains("NOT INSIDE"), "{text}: {out}");
        }
    }
}
