//! Read-only requests: decoded on the main thread, answered on a worker over a clone of the database. A panic in a
//! handler is caught and answered as an internal error (the server keeps serving); salsa's cancellation (an edit
//! arrived while the request ran) is answered `ContentModified`, as LSP asks.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Arc, Mutex};

use db::RootDatabase;
use lsp_server::{ErrorCode, Request, RequestId, Response};
use lsp_types::request::{self as req, Request as _};
use lsp_types::{SemanticToken, SemanticTokensDeltaParams, SemanticTokensFullDeltaResult};
use rustc_hash::FxHashMap;
use serde_json::Value;

use crate::context::FileCtx;
use crate::convert::PositionEncoding;
use crate::{code_lens, completion, folding, hover, inlay_hints, navigation, semantic_tokens, symbols};

/// The last full token set sent per document, for `semanticTokens/full/delta`: (result id, tokens).
pub type TokenCache = Arc<Mutex<FxHashMap<String, (String, Vec<SemanticToken>)>>>;

/// What a worker needs besides the database.
#[derive(Clone)]
pub struct Shared {
    pub encoding: PositionEncoding,
    pub tokens: TokenCache,
    /// Counts result ids (shared so ids never repeat across documents).
    pub next_result_id: Arc<std::sync::atomic::AtomicU64>,
}

/// The document a request is about, for the main thread to look up before handing the request to a worker.
pub fn document_of(request: &Request) -> Option<String> {
    let doc = request.params.get("textDocument")?.get("uri")?.as_str()?;
    Some(doc.to_string())
}

/// A request that panics on purpose when `RELIT_LSP_TEST_PANIC` is set: the protocol tests' proof that a panic in
/// one request is caught and the server keeps serving.
const TEST_PANIC: &str = "relit/testPanic";

/// Whether the method is one `answer` handles.
pub fn is_read_only(method: &str) -> bool {
    matches!(
        method,
        req::SemanticTokensFullRequest::METHOD
            | req::SemanticTokensFullDeltaRequest::METHOD
            | req::SemanticTokensRangeRequest::METHOD
            | req::HoverRequest::METHOD
            | req::InlayHintRequest::METHOD
            | req::CodeLensRequest::METHOD
            | req::DocumentSymbolRequest::METHOD
            | req::GotoDefinition::METHOD
            | req::References::METHOD
            | req::Completion::METHOD
            | req::SignatureHelpRequest::METHOD
            | req::FoldingRangeRequest::METHOD
            | TEST_PANIC
    )
}

/// Answers a read-only request about `file` (already looked up). Never panics.
pub fn answer(
    db: &RootDatabase,
    file: db::SourceFile,
    uri: lsp_types::Uri,
    shared: &Shared,
    request: Request,
) -> Response {
    let id = request.id.clone();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let ctx = FileCtx::new(db, file, uri, shared.encoding);
        route(&ctx, shared, request)
    }));
    match result {
        Ok(Ok(value)) => Response { id, response_result: Ok(value) },
        Ok(Err(message)) => Response::new_err(id, ErrorCode::InvalidParams as i32, message),
        Err(payload) => panic_response(id, payload),
    }
}

/// The answer for a request whose handler panicked: `ContentModified` for salsa's cancellation, else an internal
/// error whose message names the panic (also written to the log by the panic hook).
pub fn panic_response(id: RequestId, payload: Box<dyn std::any::Any + Send>) -> Response {
    if payload.downcast_ref::<salsa::Cancelled>().is_some() {
        return Response::new_err(id, ErrorCode::ContentModified as i32, "the document changed".to_string());
    }
    let message = panic_message(&*payload);
    Response::new_err(id, ErrorCode::InternalError as i32, format!("relit lsp: internal error: {message}"))
}

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_string())
}

fn params<P: serde::de::DeserializeOwned>(request: &Request) -> Result<P, String> {
    serde_json::from_value(request.params.clone()).map_err(|e| format!("{}: bad parameters: {e}", request.method))
}

fn json(value: impl serde::Serialize) -> Result<Value, String> {
    serde_json::to_value(value).map_err(|e| e.to_string())
}

fn route(ctx: &FileCtx<'_>, shared: &Shared, request: Request) -> Result<Value, String> {
    match request.method.as_str() {
        req::SemanticTokensFullRequest::METHOD => {
            let tokens = semantic_tokens::full(ctx);
            json(store_tokens(shared, ctx.uri.as_str(), tokens))
        }
        req::SemanticTokensFullDeltaRequest::METHOD => {
            let p: SemanticTokensDeltaParams = params(&request)?;
            let tokens = semantic_tokens::full(ctx);
            let previous = shared.tokens.lock().unwrap_or_else(|e| e.into_inner()).get(ctx.uri.as_str()).cloned();
            match previous {
                Some((id, old)) if id == p.previous_result_id => {
                    let edits = semantic_tokens::delta(&old, &tokens);
                    let result_id = remember(shared, ctx.uri.as_str(), tokens);
                    json(SemanticTokensFullDeltaResult::TokensDelta(lsp_types::SemanticTokensDelta {
                        result_id: Some(result_id),
                        edits,
                    }))
                }
                _ => json(SemanticTokensFullDeltaResult::Tokens(store_tokens(shared, ctx.uri.as_str(), tokens))),
            }
        }
        req::SemanticTokensRangeRequest::METHOD => {
            let p: lsp_types::SemanticTokensRangeParams = params(&request)?;
            let data = semantic_tokens::range(ctx, p.range);
            json(lsp_types::SemanticTokens { result_id: None, data })
        }
        req::HoverRequest::METHOD => {
            let p: lsp_types::HoverParams = params(&request)?;
            json(hover::hover(ctx, p.text_document_position_params.position))
        }
        req::InlayHintRequest::METHOD => {
            let p: lsp_types::InlayHintParams = params(&request)?;
            json(inlay_hints::inlay_hints(ctx, p.range))
        }
        req::CodeLensRequest::METHOD => json(code_lens::code_lenses(ctx)),
        req::DocumentSymbolRequest::METHOD => {
            json(lsp_types::DocumentSymbolResponse::Nested(symbols::document_symbols(ctx)))
        }
        req::GotoDefinition::METHOD => {
            let p: lsp_types::GotoDefinitionParams = params(&request)?;
            let locations = navigation::definition(ctx, p.text_document_position_params.position);
            json(if locations.is_empty() { None } else { Some(lsp_types::GotoDefinitionResponse::Array(locations)) })
        }
        req::References::METHOD => {
            let p: lsp_types::ReferenceParams = params(&request)?;
            let include = p.context.include_declaration;
            json(navigation::references(ctx, p.text_document_position.position, include))
        }
        req::Completion::METHOD => {
            let p: lsp_types::CompletionParams = params(&request)?;
            json(lsp_types::CompletionResponse::Array(completion::completion(ctx, p.text_document_position.position)))
        }
        req::SignatureHelpRequest::METHOD => {
            let p: lsp_types::SignatureHelpParams = params(&request)?;
            json(completion::signature_help(ctx, p.text_document_position_params.position))
        }
        req::FoldingRangeRequest::METHOD => json(folding::folding_ranges(ctx)),
        TEST_PANIC if std::env::var_os("RELIT_LSP_TEST_PANIC").is_some() => panic!("a deliberate panic ({TEST_PANIC})"),
        other => Err(format!("relit lsp does not answer `{other}`")),
    }
}

fn remember(shared: &Shared, uri: &str, tokens: Vec<SemanticToken>) -> String {
    let id = shared.next_result_id.fetch_add(1, std::sync::atomic::Ordering::Relaxed).to_string();
    shared.tokens.lock().unwrap_or_else(|e| e.into_inner()).insert(uri.to_string(), (id.clone(), tokens));
    id
}

fn store_tokens(shared: &Shared, uri: &str, tokens: Vec<SemanticToken>) -> lsp_types::SemanticTokens {
    let result_id = remember(shared, uri, tokens.clone());
    lsp_types::SemanticTokens { result_id: Some(result_id), data: tokens }
}
