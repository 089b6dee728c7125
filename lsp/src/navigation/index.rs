//! The occurrence index behind go to definition and find references: every name the compiler resolved in the
//! shaders that see a file, every `#define` and macro use, and every `#include`, located in the text the user
//! wrote and keyed by what it names.
//!
//! Names come from the HIR (so scoping, overloads and `extern` are the compiler's), mapped token by token through
//! the preprocessor's origins: a variable written as a macro argument or inside a `#define` body lands where its
//! text was written, and a name that no text spells (a pasted `a ## b`) is left out rather than misplaced. The
//! same file-level function appears in every shader's synthetic source, so occurrences are deduplicated.

use rustc_hash::{FxHashMap, FxHashSet};
use smol_str::SmolStr;
use syntax::{FileId, FileRange, SyntaxKind, TextRange, TextSize};

use db::{ShaderLoc, SourceFile};
use hir::{Callee, Expr, VarKind};
use preprocess::{Expansion, MacroDef, SourceMap};

use crate::context::FileCtx;

/// What a name stands for.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) enum Symbol {
    /// A shader parameter, function formal or local, by the range of its declaration's name in user text.
    Variable(FileRange),
    /// A user function, by the range of the name in its definition.
    Function(FileRange),
    /// A shader, by the range of its name.
    Shader(FileRange),
    /// A global variable or constant of a shader kind (`P`, `Ci`, `PI`): no declaration in any file.
    Global(SmolStr),
    /// A built-in function or an unknown (DSO) one: no declaration in any file.
    Library(SmolStr),
    /// A `#define`, by the range of its name.
    Macro(FileRange),
    /// A `-D` define, by name.
    ConfigMacro(SmolStr),
    /// A header: its occurrences are the names in the `#include` lines that load it.
    Header(FileId),
}

/// One place a symbol is named.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) struct Occurrence {
    pub range: FileRange,
    pub symbol: Symbol,
    /// The place that declares or defines it.
    pub declaration: bool,
}

pub(crate) struct Index {
    pub occurrences: Vec<Occurrence>,
}

impl Index {
    /// The index of everything that sees `ctx.file`: its own shaders and macros, or, for a header without
    /// shaders, those of the files that include it.
    pub fn build(ctx: &FileCtx<'_>) -> Index {
        let mut builder = Builder { ctx, texts: FxHashMap::default(), seen: FxHashSet::default(), out: Vec::new() };
        let roots = ctx.seeing_files();
        for &root in &roots {
            let expansion = &db::preprocessed(ctx.db, root).expansion;
            builder.add_expansion(expansion);
            let map = expansion.source_map();
            for &loc in db::shaders(ctx.db, root) {
                builder.add_shader(loc, &map);
            }
        }
        builder.add_conditional_names(&roots);
        Index { occurrences: builder.out }
    }

    /// The occurrence under the cursor at `offset` of `file`: one containing it, else one ending there (the cursor
    /// just after a name); the innermost when several do.
    pub fn at(&self, file: FileId, offset: TextSize) -> Option<&Occurrence> {
        let here = self.occurrences.iter().filter(|o| o.range.file == file && o.range.range.contains_inclusive(offset));
        here.min_by_key(|o| (o.range.range.end() == offset && !o.range.range.is_empty(), o.range.range.len()))
    }

    pub fn of<'s>(&'s self, symbol: &'s Symbol) -> impl Iterator<Item = &'s Occurrence> + 's {
        self.occurrences.iter().filter(move |o| &o.symbol == symbol)
    }
}

struct Builder<'c, 'a> {
    ctx: &'c FileCtx<'a>,
    texts: FxHashMap<FileId, Option<&'a str>>,
    seen: FxHashSet<Occurrence>,
    out: Vec<Occurrence>,
}

fn macro_symbol(def: &MacroDef) -> Symbol {
    if def.from_config { Symbol::ConfigMacro(def.name.clone()) } else { Symbol::Macro(def.name_range) }
}

impl<'a> Builder<'_, 'a> {
    fn push(&mut self, range: FileRange, symbol: Symbol, declaration: bool) {
        let occurrence = Occurrence { range, symbol, declaration };
        if self.seen.insert(occurrence.clone()) {
            self.out.push(occurrence);
        }
    }

    fn text(&mut self, file: FileId) -> Option<&'a str> {
        let ctx = self.ctx;
        *self.texts.entry(file).or_insert_with(|| ctx.file_of(file).map(|f| f.text(ctx.db).text.as_str()))
    }

    /// Whether the user text at `range` is exactly `name`.
    fn spells(&mut self, range: FileRange, name: &str) -> bool {
        let r = range.range;
        !name.is_empty()
            && self.text(range.file).and_then(|t| t.get(usize::from(r.start())..usize::from(r.end()))) == Some(name)
    }

    /// Macro definitions and uses, and `#include` names.
    fn add_expansion(&mut self, expansion: &Expansion) {
        for def in &expansion.macros {
            if !def.from_config && self.spells(def.name_range, &def.name) {
                self.push(def.name_range, macro_symbol(def), true);
            }
        }
        for site in &expansion.macro_uses {
            let Some(def) = expansion.macros.get(site.macro_index) else { continue };
            let start = site.invocation.range.start();
            let range = FileRange { file: site.invocation.file, range: TextRange::at(start, TextSize::of(&*def.name)) };
            if self.spells(range, &def.name) {
                self.push(range, macro_symbol(def), false);
            }
        }
        for include in &expansion.includes {
            if let Some(header) = include.resolved {
                self.push(include.spec_range, Symbol::Header(header), false);
            }
        }
    }

    /// Every declaration, variable use and call of one shader (and the functions it reaches).
    fn add_shader(&mut self, loc: ShaderLoc<'a>, map: &SourceMap<'_>) {
        let db = self.ctx.db;
        let lowered = db::lower_shader(db, loc);
        let typed = db::check_shader(db, loc);
        let offsets = db::shader_offsets(db, loc);
        // (the range a declaration is known by, the range of its name's token where that token spells it). A name
        // no text spells (pasted by `##`) is declared where the macro invocation that made it stands.
        let place = |builder: &mut Self, range: TextRange, name: &str| {
            let parsed = offsets.to_parsed(range);
            let origin = map.origin_at(parsed.start());
            let token = FileRange { file: origin.file, range: origin.range };
            let written = builder.spells(token, name).then_some(token);
            (map.to_file_range(parsed), written)
        };

        let mut vars = FxHashMap::default();
        for (id, var) in lowered.body.vars.iter() {
            let declared = match (var.kind, lowered.source_map.var_range(id)) {
                (VarKind::Global { .. } | VarKind::Constant, _) | (_, None) => None,
                (_, Some(range)) => Some(range),
            };
            let symbol = match declared {
                None => Symbol::Global(var.name.clone()),
                Some(range) => {
                    let (identity, written) = place(self, range, &var.name);
                    self.push(written.unwrap_or(identity), Symbol::Variable(identity), true);
                    Symbol::Variable(identity)
                }
            };
            vars.insert(id, symbol);
        }
        let mut functions = FxHashMap::default();
        for (id, function) in lowered.body.functions.iter() {
            let Some(&range) = lowered.source_map.functions.get(id) else { continue };
            let (identity, written) = place(self, range, &function.name);
            self.push(written.unwrap_or(identity), Symbol::Function(identity), true);
            functions.insert(id, Symbol::Function(identity));
        }
        let shader = &lowered.body.shader;
        if !shader.name.is_empty() {
            let (identity, written) = place(self, lowered.source_map.shader, &shader.name);
            self.push(written.unwrap_or(identity), Symbol::Shader(identity), true);
        }

        // The checked body extends the lowered one (same ids, implicit casts appended) with calls resolved.
        for ((id, expr), before) in typed.body.exprs.iter().zip(lowered.body.exprs.values()) {
            let Some(&range) = lowered.source_map.exprs.get(id) else { continue };
            let (name, symbols): (SmolStr, Vec<Symbol>) = match expr {
                Expr::Var(var) => {
                    let Some(symbol) = vars.get(var) else { continue };
                    (lowered.body.vars[*var].name.clone(), vec![symbol.clone()])
                }
                Expr::Call { callee, .. } => match callee {
                    Callee::User(f) => match functions.get(f) {
                        Some(symbol) => (lowered.body.functions[*f].name.clone(), vec![symbol.clone()]),
                        None => continue,
                    },
                    Callee::Builtin { name, .. } => (SmolStr::new(name), vec![Symbol::Library(SmolStr::new(name))]),
                    Callee::Dso(name) => (name.clone(), vec![Symbol::Library(name.clone())]),
                    // Not resolved (wrong arguments): every user function of the name the call could mean.
                    Callee::Error(name) | Callee::Unresolved { name, .. } => {
                        let candidates: Vec<Symbol> = match before {
                            Expr::Call { callee: Callee::Unresolved { candidates, .. }, .. } => {
                                candidates.iter().filter_map(|f| functions.get(f).cloned()).collect()
                            }
                            _ => Vec::new(),
                        };
                        if candidates.is_empty() {
                            (name.clone(), vec![Symbol::Library(name.clone())])
                        } else {
                            (name.clone(), candidates)
                        }
                    }
                },
                _ => continue,
            };
            let (_, written) = place(self, range, &name);
            if let Some(written) = written {
                for symbol in symbols {
                    self.push(written, symbol, false);
                }
            }
        }
    }

    /// Macro names in `#ifdef`, `#ifndef`, `#undef` and `defined(...)`, which the preprocessor does not record as
    /// uses: bound to the macro when one definition of that name is known.
    fn add_conditional_names(&mut self, roots: &[SourceFile]) {
        let db = self.ctx.db;
        let mut by_name: FxHashMap<SmolStr, FxHashSet<Symbol>> = FxHashMap::default();
        let mut files: Vec<SourceFile> = Vec::new();
        for &root in roots {
            let expansion = &db::preprocessed(db, root).expansion;
            for def in &expansion.macros {
                by_name.entry(def.name.clone()).or_default().insert(macro_symbol(def));
            }
            files.push(root);
            files.extend(expansion.includes.iter().filter_map(|i| i.resolved).filter_map(|id| self.ctx.file_of(id)));
        }
        if by_name.is_empty() {
            return;
        }
        let mut done = FxHashSet::default();
        for file in files {
            if !done.insert(file) {
                continue;
            }
            let id = *file.id(db);
            let root = db::file_syntax(db, file).syntax();
            for token in root.descendants_with_tokens().filter_map(|e| e.into_token()) {
                if token.kind() != SyntaxKind::PP_DIRECTIVE {
                    continue;
                }
                let start = token.text_range().start();
                for (name, range) in conditional_names(token.text()) {
                    let Some(symbols) = by_name.get(name) else { continue };
                    if symbols.len() != 1 {
                        continue;
                    }
                    let Some(symbol) = symbols.iter().next().cloned() else { continue };
                    let range = FileRange { file: id, range: range + start };
                    let is_definition = matches!(&symbol, Symbol::Macro(def) if *def == range);
                    self.push(range, symbol, is_definition);
                }
            }
        }
    }
}

/// The macro names a conditional or `#undef` directive line tests, with their ranges in the line.
fn conditional_names(line: &str) -> Vec<(&str, TextRange)> {
    let mut words = identifiers(line);
    let mut out = Vec::new();
    // The directive's own name is the first identifier after `#`.
    if !line.trim_start().starts_with('#') {
        return out;
    }
    let Some((directive, _)) = words.next() else { return out };
    match directive {
        "ifdef" | "ifndef" | "undef" => out.extend(words.next()),
        "if" | "elif" => {
            let words: Vec<_> = words.collect();
            for pair in words.windows(2) {
                if pair[0].0 == "defined" {
                    out.push(pair[1]);
                }
            }
        }
        _ => {}
    }
    out
}

/// The identifiers of a directive line outside string literals and comments, with their ranges.
fn identifiers(line: &str) -> impl Iterator<Item = (&str, TextRange)> {
    let bytes = line.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let b = bytes[i];
            if b == b'"' {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            } else if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
                return None;
            } else if b.is_ascii_alphabetic() || b == b'_' {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                let range = TextRange::new(TextSize::from(start as u32), TextSize::from(i as u32));
                return Some((&line[start..i], range));
            } else if b.is_ascii_digit() {
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_' || bytes[i] == b'.') {
                    i += 1;
                }
            } else {
                i += 1;
            }
        }
        None
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conditional_directives_name_their_macros() {
        let names = |line| conditional_names(line).into_iter().map(|(n, _)| n).collect::<Vec<_>>();
        assert_eq!(names("#ifndef RELIT_H"), ["RELIT_H"]);
        assert_eq!(names("  #  undef X // why"), ["X"]);
        assert_eq!(names("#if defined(A) && !defined B || C > 2"), ["A", "B"]);
        assert_eq!(names("#define X 1"), Vec::<&str>::new());
        assert_eq!(names("#include \"defined x.h\""), Vec::<&str>::new());
        let (_, range) = conditional_names("#ifdef  FOO")[0];
        assert_eq!(range, TextRange::new(8.into(), 11.into()));
    }
}
