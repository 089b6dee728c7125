//! Signature help inside a call: the built-in's overloads, the user function's definitions (file-level, from
//! headers, or nested in scope) and function-like macros of the name before the open parenthesis, with the active
//! parameter counted from the top-level commas between it and the cursor.
//!
//! The call is found by walking the file's tokens back from the cursor (strings and comments are single tokens, so
//! their commas and parentheses do not count), which works in code too broken to parse into a call.

use lsp_types::{
    Documentation, MarkupContent, MarkupKind, ParameterInformation, ParameterLabel, SignatureHelp, SignatureInformation,
};
use smol_str::SmolStr;
use syntax::{SyntaxKind, SyntaxNode, SyntaxToken, TextSize};

use hir::builtins::{Rest, Signature};
use hir::{Detail, FunctionSig, ParamSig};

use crate::context::FileCtx;
use crate::navigation::syntactic::{self, DeclKind};

/// How far back the search for an open parenthesis goes, in tokens.
const MAX_TOKENS_BACK: usize = 4096;

/// One signature: its label, the ranges of its parameters in the label, and how many arguments it takes.
struct Candidate {
    label: String,
    params: Vec<(usize, usize)>,
    arity: (usize, Option<usize>),
    doc: Option<String>,
}

impl Candidate {
    /// `prefix` `(` parts joined by `, ` `)`.
    fn new(prefix: &str, parts: &[String], arity: (usize, Option<usize>), doc: Option<String>) -> Candidate {
        let mut label = format!("{prefix}(");
        let mut params = Vec::new();
        for (i, part) in parts.iter().enumerate() {
            if i > 0 {
                label.push_str(", ");
            }
            params.push((label.len(), label.len() + part.len()));
            label.push_str(part);
        }
        label.push(')');
        Candidate { label, params, arity, doc }
    }

    fn fits(&self, args: usize) -> bool {
        args >= self.arity.0 && self.arity.1.is_none_or(|max| args <= max)
    }
}

pub fn signature_help(ctx: &FileCtx<'_>, offset: TextSize) -> Option<SignatureHelp> {
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let (name, commas, callee) = open_call(&root, offset)?;
    let candidates = candidates(ctx, &root, &name, &callee, offset);
    if candidates.is_empty() {
        return None;
    }
    let args = commas + 1;
    let active = candidates
        .iter()
        .position(|c| c.fits(args))
        .or_else(|| candidates.iter().position(|c| c.arity.1.is_none_or(|max| max >= args)))
        .unwrap_or(0);
    let signatures = candidates
        .into_iter()
        .map(|c| {
            let active_parameter = match c.params.len() {
                0 => None,
                // A variable tail is the last part: every extra argument lands in it.
                n if c.arity.1.is_none() => Some(commas.min(n - 1) as u32),
                _ => Some(commas as u32),
            };
            let parameters = c
                .params
                .iter()
                .map(|&(start, end)| ParameterInformation {
                    label: ParameterLabel::LabelOffsets([utf16_len(&c.label[..start]), utf16_len(&c.label[..end])]),
                    documentation: None,
                })
                .collect();
            SignatureInformation {
                label: c.label,
                documentation: c
                    .doc
                    .map(|value| Documentation::MarkupContent(MarkupContent { kind: MarkupKind::PlainText, value })),
                parameters: Some(parameters),
                active_parameter,
            }
        })
        .collect::<Vec<_>>();
    let active_parameter = signatures[active].active_parameter;
    Some(SignatureHelp { signatures, active_signature: Some(active as u32), active_parameter })
}

fn utf16_len(text: &str) -> u32 {
    text.encode_utf16().count() as u32
}

/// The name called by the innermost unclosed `(` before `offset` in the same statement, the number of top-level
/// commas between it and `offset`, and the token naming the callee.
fn open_call(root: &SyntaxNode, offset: TextSize) -> Option<(SmolStr, usize, SyntaxToken)> {
    let offset = offset.min(root.text_range().end());
    let mut token = root.token_at_offset(offset).left_biased()?;
    let mut depth = 0usize;
    let mut commas = 0usize;
    for _ in 0..MAX_TOKENS_BACK {
        match token.kind() {
            SyntaxKind::R_PAREN | SyntaxKind::R_BRACK | SyntaxKind::R_CURLY => depth += 1,
            SyntaxKind::L_PAREN if depth == 0 => {
                let callee = previous_significant(&token)?;
                let name = match callee.kind() {
                    SyntaxKind::IDENT
                    | SyntaxKind::ILLUMINANCE_KW
                    | SyntaxKind::ILLUMINATE_KW
                    | SyntaxKind::SOLAR_KW
                    | SyntaxKind::GATHER_KW => SmolStr::new(callee.text()),
                    _ => return None,
                };
                return Some((name, commas, callee));
            }
            SyntaxKind::L_BRACK | SyntaxKind::L_CURLY | SyntaxKind::SEMICOLON if depth == 0 => return None,
            SyntaxKind::L_PAREN | SyntaxKind::L_BRACK | SyntaxKind::L_CURLY => depth -= 1,
            SyntaxKind::COMMA if depth == 0 => commas += 1,
            _ => {}
        }
        token = token.prev_token()?;
    }
    None
}

fn previous_significant(token: &SyntaxToken) -> Option<SyntaxToken> {
    let mut current = token.prev_token()?;
    while current.kind().is_trivia() {
        current = current.prev_token()?;
    }
    Some(current)
}

fn candidates(
    ctx: &FileCtx<'_>,
    root: &SyntaxNode,
    name: &str,
    callee: &SyntaxToken,
    offset: TextSize,
) -> Vec<Candidate> {
    let mut out = Vec::new();
    if let Some(forms) = light_loop_forms(callee.kind()) {
        for form in forms {
            let parts: Vec<String> = form.iter().map(|p| p.to_string()).collect();
            out.push(Candidate::new(name, &parts, (parts.len(), Some(parts.len())), None));
        }
        return out;
    }
    // A function-like macro is what the preprocessor calls.
    let expansion = &db::preprocessed(ctx.db, ctx.file).expansion;
    if let Some(def) = expansion.macros.iter().rev().find(|m| m.name == name && m.params.is_some()) {
        let params = def.params.clone().unwrap_or_default();
        let parts: Vec<String> = params.iter().map(|p| p.to_string()).collect();
        let arity = if def.variadic { (parts.len().saturating_sub(1), None) } else { (parts.len(), Some(parts.len())) };
        out.push(Candidate::new(name, &parts, arity, Some(format!("#define {name}(…) {}", def.body))));
        return out;
    }
    // Nested functions in scope, then file-level ones (headers included).
    for visible in syntactic::visible_at(root, offset) {
        if visible.kind == DeclKind::Function && visible.name == name {
            out.push(from_label(&visible.detail()));
        }
    }
    for function in db::file_item_tree(ctx.db, ctx.file).functions.iter().filter(|f| f.name == name) {
        let (prefix, parts) = user_parts(function);
        let candidate = Candidate::new(&prefix, &parts, (parts.len(), Some(parts.len())), None);
        if !out.iter().any(|c: &Candidate| c.label == candidate.label) {
            out.push(candidate);
        }
    }
    if let Some(builtin) = hir::builtins::lookup(name) {
        for signature in builtin.overloads {
            out.push(builtin_candidate(name, signature, builtin.doc));
        }
    }
    out
}

/// The forms of `illuminance`, `illuminate`, `solar` and `gather` (RI Spec 3.2 §15.5).
fn light_loop_forms(kind: SyntaxKind) -> Option<&'static [&'static [&'static str]]> {
    Some(match kind {
        SyntaxKind::ILLUMINANCE_KW => &[
            &["point position"],
            &["point position", "vector axis", "float angle"],
            &["string category", "point position"],
            &["string category", "point position", "vector axis", "float angle"],
        ],
        SyntaxKind::ILLUMINATE_KW => &[&["point from"], &["point from", "vector axis", "float angle"]],
        SyntaxKind::SOLAR_KW => &[&[], &["vector axis", "float angle"]],
        SyntaxKind::GATHER_KW => &[&[
            "string category",
            "point P",
            "vector dir",
            "float angle",
            "float samples",
            "[\"name\", output value ...]",
        ]],
        _ => return None,
    })
}

/// A candidate from a label `ret name(a, b)` (nested functions, whose signatures come from the syntax).
fn from_label(label: &str) -> Candidate {
    let (prefix, inside) = match (label.find('('), label.rfind(')')) {
        (Some(open), Some(close)) if open < close => (&label[..open], &label[open + 1..close]),
        _ => (label, ""),
    };
    let parts: Vec<String> =
        if inside.is_empty() { Vec::new() } else { inside.split(", ").map(String::from).collect() };
    Candidate::new(prefix, &parts, (parts.len(), Some(parts.len())), None)
}

/// `float sq` and `[uniform float v]` of a file-level function's signature.
pub(super) fn user_parts(function: &FunctionSig) -> (String, Vec<String>) {
    (format!("{} {}", function.ret, function.name), function.params.iter().map(param_text).collect())
}

/// `output varying color c`.
pub(super) fn param_text(param: &ParamSig) -> String {
    let mut words = Vec::new();
    if param.output {
        words.push("output".to_string());
    }
    match param.detail {
        Some(Detail::Uniform) => words.push("uniform".to_string()),
        Some(Detail::Varying) => words.push("varying".to_string()),
        None => {}
    }
    words.push(param.ty.to_string());
    if !param.name.is_empty() {
        words.push(param.name.to_string());
    }
    words.join(" ")
}

/// A built-in overload, its parameters read off `Signature::display` (whose parts are joined by `, `; only the
/// trailing `["name", value ...]` part holds a comma of its own).
fn builtin_candidate(name: &str, signature: &Signature, doc: &str) -> Candidate {
    let display = signature.display(name);
    let head = format!(" {name}(");
    let parts: Vec<String> = match (display.find(&head), display.ends_with(')')) {
        (Some(at), true) => {
            let inside = &display[at + head.len()..display.len() - 1];
            let count = signature.params.len() + usize::from(signature.rest != Rest::None);
            if inside.is_empty() || count == 0 {
                Vec::new()
            } else {
                inside.splitn(count, ", ").map(String::from).collect()
            }
        }
        _ => Vec::new(),
    };
    let prefix = match display.find(&head) {
        Some(at) => display[..at + head.len() - 1].to_string(),
        None => name.to_string(),
    };
    Candidate::new(&prefix, &parts, signature.arity(), Some(doc.to_string()))
}
