//! The syntax half of semantic tokens: what each token of the file as written is (keyword, type, function,
//! parameter, macro, …), from the lossless tree of `db::file_syntax`, directive lines lexed apart, and code in an
//! inactive `#if` branch shown as a comment (as clangd does).
//!
//! Names resolve through the analysed HIR where it covers them (`Regions::variable`) and otherwise by syntax: the
//! parameters of the enclosing definitions, then the shader kind's predefined variables.

use hir::ShaderKind;
use rustc_hash::FxHashSet;
use smol_str::SmolStr;
use syntax::SyntaxKind::{self, *};
use syntax::{SyntaxNode, SyntaxToken, TextRange, TextSize};

use super::regions::Regions;
use super::{DECLARATION, DEFAULT_LIBRARY, DYNAMIC, Highlight, Kind, READONLY};
use crate::context::FileCtx;

/// The tokens of the file with their types and the modifiers syntax decides (`dynamic` only where syntax carries it
/// from an expression to a name: a declared variable, an assigned target, an editable parameter). Sorted, disjoint.
pub(super) fn highlights(ctx: &FileCtx<'_>, regions: &Regions) -> Vec<Highlight> {
    let db = ctx.db;
    let file_id = *ctx.file.id(db);
    let expansion = &db::preprocessed(db, ctx.file).expansion;
    let root = db::file_syntax(db, ctx.file).syntax();
    let mut skipped: Vec<TextRange> =
        expansion.skipped.iter().filter(|r| r.file == file_id && !r.range.is_empty()).map(|r| r.range).collect();
    skipped.sort_by_key(|r| r.start());

    let names = Names {
        ctx,
        regions,
        macro_uses: expansion
            .macro_uses
            .iter()
            .filter(|u| u.invocation.file == file_id)
            .map(|u| u.invocation.range.start())
            .collect(),
        macros: expansion.macros.iter().map(|m| m.name.clone()).collect(),
        functions: user_functions(ctx, &root),
    };

    let mut out = Vec::new();
    let mut next_skipped = 0;
    let mut token = root.first_token();
    while let Some(t) = token {
        let range = t.text_range();
        while skipped.get(next_skipped).is_some_and(|r| r.end() <= range.start()) {
            next_skipped += 1;
        }
        let inactive = skipped.get(next_skipped).is_some_and(|r| r.start() < range.end());
        if !inactive {
            match t.kind() {
                PP_DIRECTIVE => names.directive(range.start(), t.text(), &mut out),
                _ => {
                    if let Some((kind, modifiers)) = names.token(&t) {
                        out.push(Highlight { range, kind, modifiers });
                    }
                }
            }
        }
        token = t.next_token();
    }
    out.extend(skipped.iter().map(|&range| Highlight { range, kind: Kind::Comment, modifiers: 0 }));
    out.sort_by_key(|h| h.range.start());
    let mut end = TextSize::from(0);
    out.retain(|h| {
        let keep = h.range.start() >= end && !h.range.is_empty();
        if keep {
            end = h.range.end();
        }
        keep
    });
    out
}

/// Names of the user functions a call may name: the file's and its headers' (the item tree of the preprocessed
/// text), and functions nested in bodies.
fn user_functions(ctx: &FileCtx<'_>, root: &SyntaxNode) -> FxHashSet<SmolStr> {
    let tree = db::file_item_tree(ctx.db, ctx.file);
    let nested = root.descendants().filter(|n| n.kind() == FUNCTION_DEF).filter_map(|def| name_of(&def));
    tree.functions.iter().map(|f| f.name.clone()).chain(nested).collect()
}

/// The name a definition node (`SHADER_DEF`, `FUNCTION_DEF`, `DECLARATOR`) gives.
fn name_of(def: &SyntaxNode) -> Option<SmolStr> {
    let name = def.children().find(|n| n.kind() == NAME)?;
    let ident = name.children_with_tokens().filter_map(|e| e.into_token()).find(|t| t.kind() == IDENT)?;
    Some(SmolStr::new(ident.text()))
}

fn keyword(kind: SyntaxKind, in_type: bool) -> Kind {
    match kind {
        FLOAT_KW | POINT_KW | VECTOR_KW | NORMAL_KW | COLOR_KW | MATRIX_KW | STRING_KW | VOID_KW => Kind::Type,
        SHADER_KW if in_type => Kind::Type,
        UNIFORM_KW | VARYING_KW | OUTPUT_KW | EXTERN_KW | PUBLIC_KW | PRIVATE_KW => Kind::Modifier,
        _ => Kind::Keyword,
    }
}

fn is_operator(kind: SyntaxKind) -> bool {
    kind.is_punct()
        && !matches!(kind, L_PAREN | R_PAREN | L_BRACK | R_BRACK | L_CURLY | R_CURLY | SEMICOLON | COMMA | HASH | HASH2)
}

/// The type of a token that needs no context: literals, keywords, operators.
fn plain(kind: SyntaxKind) -> Option<Kind> {
    match kind {
        COMMENT => Some(Kind::Comment),
        STRING => Some(Kind::String),
        NUMBER => Some(Kind::Number),
        k if k.is_keyword() => Some(keyword(k, false)),
        k if is_operator(k) => Some(Kind::Operator),
        _ => None,
    }
}

fn shader_kind(keyword: SyntaxKind) -> Option<ShaderKind> {
    Some(match keyword {
        SURFACE_KW => ShaderKind::Surface,
        LIGHT_KW => ShaderKind::Light,
        DISPLACEMENT_KW => ShaderKind::Displacement,
        VOLUME_KW => ShaderKind::Volume,
        IMAGER_KW => ShaderKind::Imager,
        CLASS_KW => ShaderKind::Class,
        _ => return None,
    })
}

/// A predefined variable or constant of shaders of `kind`.
fn predefined(kind: ShaderKind, name: &str) -> Option<(Kind, u32)> {
    if hir::global_constants().iter().any(|g| g.name == name) {
        return Some((Kind::Variable, DEFAULT_LIBRARY | READONLY));
    }
    let global = hir::globals::global(kind, name)?;
    Some((Kind::Variable, DEFAULT_LIBRARY | if global.writable { 0 } else { READONLY }))
}

/// What names in this file refer to.
struct Names<'c, 'db> {
    ctx: &'c FileCtx<'db>,
    regions: &'c Regions,
    /// Starts of the macro invocations the user wrote here.
    macro_uses: FxHashSet<TextSize>,
    macros: FxHashSet<SmolStr>,
    functions: FxHashSet<SmolStr>,
}

impl Names<'_, '_> {
    fn token(&self, token: &SyntaxToken) -> Option<(Kind, u32)> {
        match token.kind() {
            IDENT => self.ident(token),
            ILLUMINANCE_KW | ILLUMINATE_KW | SOLAR_KW => {
                // A light loop runs once per light: its keyword is dynamic when anything in the loop is.
                let stmt =
                    token.parent().filter(|p| matches!(p.kind(), ILLUMINANCE_STMT | ILLUMINATE_STMT | SOLAR_STMT));
                let dynamic = stmt.is_some_and(|s| self.regions.any_dynamic_within(s.text_range()));
                Some((Kind::Keyword, if dynamic { DYNAMIC } else { 0 }))
            }
            kind if kind.is_keyword() => {
                let in_type = token.parent().is_some_and(|p| p.kind() == TYPE_REF);
                Some((keyword(kind, in_type), 0))
            }
            kind => plain(kind).map(|k| (k, 0)),
        }
    }

    fn ident(&self, token: &SyntaxToken) -> Option<(Kind, u32)> {
        let range = token.text_range();
        if self.macro_uses.contains(&range.start()) {
            // Whether it is dynamic is the expansion's status, which `Regions::apply` finds on the invocation.
            return Some((Kind::Macro, 0));
        }
        let parent = token.parent()?;
        match parent.kind() {
            NAME => {
                let owner = parent.parent()?;
                Some(match owner.kind() {
                    SHADER_DEF | FUNCTION_DEF => (Kind::Function, DECLARATION),
                    CLASS_DEF => (Kind::Class, DECLARATION),
                    STRUCT_DEF => (Kind::Struct, DECLARATION),
                    DECLARATOR => self.declarator(&owner),
                    _ => (Kind::Variable, DECLARATION),
                })
            }
            NAME_REF => Some(self.reference(token, &parent)),
            TYPE_REF => Some((Kind::Type, 0)),
            _ => None,
        }
    }

    /// The name a declarator declares: a parameter, a struct or class field, or a variable; `dynamic` when its
    /// initial value is, or when it is an editable shader parameter (a seed of the analysis).
    fn declarator(&self, declarator: &SyntaxNode) -> (Kind, u32) {
        let group = declarator.parent();
        let group_kind = group.as_ref().map(|g| g.kind());
        let in_members = group.as_ref().and_then(|g| g.parent()).is_some_and(|p| p.kind() == MEMBER_LIST);
        let kind = match group_kind {
            Some(PARAM) => Kind::Parameter,
            _ if in_members => Kind::Property,
            _ => Kind::Variable,
        };
        let init = declarator.children().filter(|n| !matches!(n.kind(), NAME | ARRAY_SIZE)).last();
        let dynamic = init.is_some_and(|init| self.regions.is_dynamic(init.text_range()))
            || (kind == Kind::Parameter && self.is_editable(declarator));
        (kind, DECLARATION | if dynamic { DYNAMIC } else { 0 })
    }

    /// Whether the shader parameter `declarator` declares is editable in the shader's current seeds.
    fn is_editable(&self, declarator: &SyntaxNode) -> bool {
        let Some(shader) = declarator.ancestors().nth(3).filter(|n| n.kind() == SHADER_DEF) else { return false };
        let (Some(shader_name), Some(param)) = (name_of(&shader), name_of(declarator)) else { return false };
        let tree = db::file_item_tree(self.ctx.db, self.ctx.file);
        let Some(sig) = tree.shaders.iter().find(|s| s.name == shader_name) else { return false };
        crate::code_lens::is_editable(self.ctx.db, self.ctx.file, &shader_name, sig.kind, &param)
    }

    fn reference(&self, token: &SyntaxToken, name_ref: &SyntaxNode) -> (Kind, u32) {
        let owner = name_ref.parent();
        let leading = owner.as_ref().and_then(|o| o.first_child()).as_ref() == Some(name_ref);
        match owner.as_ref().map(|o| o.kind()) {
            Some(CALL_EXPR) if leading => self.function(token.text()),
            Some(METHOD_CALL_EXPR) if !leading => (Kind::Method, 0),
            Some(MEMBER_EXPR) if !leading => (Kind::Property, 0),
            _ => {
                let range = token.text_range();
                let (kind, modifiers) =
                    self.regions.variable(range).unwrap_or_else(|| self.guess_variable(token, name_ref));
                (kind, modifiers | if self.is_dynamic_target(name_ref) { DYNAMIC } else { 0 })
            }
        }
    }

    fn function(&self, name: &str) -> (Kind, u32) {
        let builtin = !self.functions.contains(name) && hir::builtins::lookup(name).is_some();
        (Kind::Function, if builtin { DEFAULT_LIBRARY } else { 0 })
    }

    /// Whether `name_ref` is the variable an assignment or `++`/`--` that the analysis found dynamic writes (a
    /// compound assignment's target shows its old value's status otherwise).
    fn is_dynamic_target(&self, name_ref: &SyntaxNode) -> bool {
        let mut place = name_ref.clone();
        while let Some(parent) = place.parent() {
            if parent.first_child().as_ref() != Some(&place) {
                return false;
            }
            match parent.kind() {
                INDEX_EXPR => place = parent,
                ASSIGN_EXPR => return self.regions.is_dynamic(parent.text_range()),
                PREFIX_EXPR | POSTFIX_EXPR => {
                    let steps = parent.children_with_tokens().any(|e| matches!(e.kind(), PLUS2 | MINUS2));
                    return steps && self.regions.is_dynamic(parent.text_range());
                }
                _ => return false,
            }
        }
        false
    }

    /// A name the analysis does not cover (a function no shader calls, code that does not compile): a parameter
    /// of an enclosing definition, a predefined variable of the enclosing shader's kind (a surface's in functions),
    /// else a variable.
    fn guess_variable(&self, token: &SyntaxToken, name_ref: &SyntaxNode) -> (Kind, u32) {
        let name = token.text();
        let mut kind = ShaderKind::Surface;
        for def in name_ref.ancestors().filter(|n| matches!(n.kind(), FUNCTION_DEF | SHADER_DEF)) {
            let params = def.children().filter(|n| n.kind() == PARAM_LIST).flat_map(|list| list.descendants());
            if params.filter(|n| n.kind() == DECLARATOR).any(|d| name_of(&d).is_some_and(|n| n == name)) {
                return (Kind::Parameter, 0);
            }
            if def.kind() == SHADER_DEF {
                let keyword = def.children_with_tokens().filter_map(|e| e.into_token()).find(|t| t.kind().is_keyword());
                kind = keyword.and_then(|k| shader_kind(k.kind())).unwrap_or(kind);
            }
        }
        predefined(kind, name).unwrap_or((Kind::Variable, 0))
    }

    /// The pieces of a directive line starting at `at`: `#` and the directive's name as keywords, then what the
    /// directive takes (a header name, a macro's name, parameters and body, a condition).
    fn directive(&self, at: TextSize, text: &str, out: &mut Vec<Highlight>) {
        let mut pieces: Vec<(SyntaxKind, TextRange)> = Vec::new();
        let mut offset = at;
        for token in syntax::lexer::tokenize_directive(text).0 {
            let range = TextRange::at(offset, token.len);
            offset += token.len;
            match token.kind {
                WHITESPACE | NEWLINE => {}
                COMMENT => out.push(Highlight { range, kind: Kind::Comment, modifiers: 0 }),
                kind => pieces.push((kind, range)),
            }
        }
        let text_of = |range: TextRange| text.get(usize::from(range.start() - at)..usize::from(range.end() - at));
        let mut push = |range: TextRange, kind: Kind, modifiers: u32| out.push(Highlight { range, kind, modifiers });
        let [(HASH, hash), (_, name), rest @ ..] = pieces.as_slice() else { return };
        push(*hash, Kind::Keyword, 0);
        push(*name, Kind::Keyword, 0);
        match text_of(*name).unwrap_or("") {
            "include" | "include_next" | "import" => match rest {
                [(STRING, range), ..] => push(*range, Kind::String, 0),
                [(LT, open), tail @ ..] => {
                    if let Some((_, close)) = tail.iter().find(|(kind, _)| *kind == GT) {
                        push(open.cover(*close), Kind::String, 0);
                    }
                }
                [(IDENT, range), ..] => push(*range, Kind::Macro, 0),
                _ => {}
            },
            "define" => self.define(rest, &text_of, &mut push),
            "undef" | "ifdef" | "ifndef" | "if" | "elif" => {
                for &(kind, range) in rest {
                    match kind {
                        IDENT if text_of(range) == Some("defined") => push(range, Kind::Keyword, 0),
                        IDENT => push(range, Kind::Macro, 0),
                        kind => plain(kind).into_iter().for_each(|k| push(range, k, 0)),
                    }
                }
            }
            _ => {
                for &(kind, range) in rest {
                    if matches!(kind, STRING | NUMBER) {
                        plain(kind).into_iter().for_each(|k| push(range, k, 0));
                    }
                }
            }
        }
    }

    /// `#define NAME(params) body`: the name, the parameters where declared and used, and the body's tokens.
    fn define<'t>(
        &self,
        pieces: &[(SyntaxKind, TextRange)],
        text_of: &impl Fn(TextRange) -> Option<&'t str>,
        push: &mut impl FnMut(TextRange, Kind, u32),
    ) {
        let [(IDENT, name), after_name @ ..] = pieces else { return };
        let mut body = after_name;
        push(*name, Kind::Macro, DECLARATION);
        let mut params: Vec<&str> = Vec::new();
        if let [(L_PAREN, open), after @ ..] = body
            && open.start() == name.end()
        {
            let close = after.iter().position(|(kind, _)| *kind == R_PAREN).unwrap_or(after.len());
            for &(kind, range) in &after[..close] {
                if kind == IDENT {
                    push(range, Kind::Parameter, DECLARATION);
                    params.extend(text_of(range));
                }
            }
            body = after.get(close + 1..).unwrap_or(&[]);
        }
        for (i, &(kind, range)) in body.iter().enumerate() {
            let called = body.get(i + 1).is_some_and(|(next, _)| *next == L_PAREN);
            let classified = match (kind, text_of(range)) {
                (IDENT, Some(word)) if params.contains(&word) || word == "__VA_ARGS__" => Some((Kind::Parameter, 0)),
                (IDENT, Some(word)) if self.macros.contains(word) => Some((Kind::Macro, 0)),
                (IDENT, Some(word)) if called => Some(self.function(word)),
                (IDENT, Some(word)) => Some(predefined(ShaderKind::Surface, word).unwrap_or((Kind::Variable, 0))),
                (HASH | HASH2, _) => Some((Kind::Operator, 0)),
                (kind, _) => plain(kind).map(|k| (k, 0)),
            };
            if let Some((kind, modifiers)) = classified {
                push(range, kind, modifiers);
            }
        }
    }
}
