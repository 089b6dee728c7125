//! The main loop: owns the database and the open documents, applies edits and toggles (mutations) itself, hands
//! read-only requests to a small pool of workers, publishes diagnostics a short delay after the last change, and
//! honours `$/cancelRequest` (a cancelled request is answered at once; its worker's late answer is dropped).

use std::sync::Arc;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, Sender, select};
use db::{RootDatabase, SourceFile};
use lsp_server::{Connection, ErrorCode, Message, Notification, Request, RequestId, Response};
use lsp_types::notification::{self as notif, Notification as _};
use lsp_types::request::{self as req, Request as _};
use lsp_types::{ClientCapabilities, InitializeParams, PublishDiagnosticsParams, Uri};
use rustc_hash::{FxHashMap, FxHashSet};
use serde_json::{Value, json};

use crate::capabilities::{negotiate_encoding, server_capabilities};
use crate::config::{Config, settings_from_json};
use crate::context::FileCtx;
use crate::convert::{PositionEncoding, path_from_uri};
use crate::dispatch::{self, Shared};
use crate::{commands, diagnostics};

mod documents;

/// Serves the client on stdin/stdout until it exits.
pub fn run_stdio() -> Result<(), String> {
    let (connection, io_threads) = Connection::stdio();
    run(connection)?;
    io_threads.join().map_err(|e| e.to_string())
}

/// Serves one connection: the handshake, then the main loop until `exit`.
pub fn run(connection: Connection) -> Result<(), String> {
    let (id, params) = connection.initialize_start().map_err(|e| e.to_string())?;
    let init: InitializeParams = serde_json::from_value(params.clone()).unwrap_or_default();
    let encoding = negotiate_encoding(&init.capabilities);
    let result = json!({
        "capabilities": server_capabilities(encoding),
        "serverInfo": { "name": "relit", "version": env!("CARGO_PKG_VERSION") },
    });
    connection.initialize_finish(id, result).map_err(|e| e.to_string())?;
    let mut server = Server::new(connection.sender.clone(), &init, &params, encoding);
    server.main_loop(&connection.receiver)
}

/// An open document.
struct Document {
    file: SourceFile,
    version: i32,
    uri: Uri,
}

/// What workers send back.
enum Task {
    Response(Response),
    Diagnostics { uri: Uri, version: i32, diagnostics: Vec<lsp_types::Diagnostic> },
}

type Job = Box<dyn FnOnce() + Send>;

struct Server {
    sender: Sender<Message>,
    db: RootDatabase,
    documents: FxHashMap<String, Document>,
    shared: Shared,
    config: Config,
    client: ClientCapabilities,
    jobs: Sender<Job>,
    tasks: (Sender<Task>, Receiver<Task>),
    /// Requests handed to workers and not yet answered.
    in_flight: FxHashSet<RequestId>,
    /// Documents whose diagnostics are due, and when.
    diagnostics_due: FxHashMap<String, Instant>,
    next_request: i32,
    shutdown: bool,
}

impl Server {
    fn new(sender: Sender<Message>, init: &InitializeParams, raw: &Value, encoding: PositionEncoding) -> Server {
        let (jobs, job_queue) = crossbeam_channel::unbounded::<Job>();
        let threads = std::thread::available_parallelism().map_or(2, |n| n.get()).clamp(2, 4);
        for i in 0..threads {
            let queue = job_queue.clone();
            std::thread::Builder::new()
                .name(format!("relit-lsp-worker-{i}"))
                .spawn(move || {
                    for job in queue {
                        job();
                    }
                })
                .expect("spawning a worker thread");
        }
        let mut config = Config { root: crate::config::root_of(init), ..Config::default() };
        if let Some(options) = raw.get("initializationOptions") {
            config.initialization = settings_from_json(options);
        }
        config.load_file();
        let shared = Shared { encoding, tokens: Arc::default(), next_result_id: Arc::default() };
        let mut server = Server {
            sender,
            db: RootDatabase::default(),
            documents: FxHashMap::default(),
            shared,
            config,
            client: init.capabilities.clone(),
            jobs,
            tasks: crossbeam_channel::unbounded(),
            in_flight: FxHashSet::default(),
            diagnostics_due: FxHashMap::default(),
            next_request: 0,
            shutdown: false,
        };
        if let Some(error) = server.config.file_error.clone() {
            server.show_message(lsp_types::MessageType::WARNING, &error);
        }
        server.apply_config();
        server
    }

    fn main_loop(&mut self, receiver: &Receiver<Message>) -> Result<(), String> {
        if self.supports_configuration() {
            self.request_configuration();
        }
        loop {
            let timeout =
                self.next_deadline().map_or(Duration::from_secs(3600), |d| d.saturating_duration_since(Instant::now()));
            let tasks = self.tasks.1.clone();
            select! {
                recv(receiver) -> message => {
                    let Ok(message) = message else { return Ok(()) };
                    if self.handle_message(message) {
                        return Ok(());
                    }
                }
                recv(tasks) -> task => {
                    if let Ok(task) = task {
                        self.handle_task(task);
                    }
                }
                default(timeout) => {}
            }
            self.publish_due_diagnostics();
        }
    }

    /// Handles one client message; `true` when the client said `exit`.
    fn handle_message(&mut self, message: Message) -> bool {
        match message {
            Message::Request(request) => self.handle_request(request),
            Message::Notification(notification) => return self.handle_notification(notification),
            Message::Response(response) => self.handle_response(response),
        }
        false
    }

    fn handle_request(&mut self, request: Request) {
        if self.shutdown {
            let error = Response::new_err(request.id, ErrorCode::InvalidRequest as i32, "shut down".to_string());
            self.send(error.into());
            return;
        }
        match request.method.as_str() {
            req::Shutdown::METHOD => {
                self.shutdown = true;
                self.send(Response::new_ok(request.id, Value::Null).into());
            }
            req::ExecuteCommand::METHOD => {
                let response = self.execute_command(&request);
                self.send(response.into());
            }
            method if dispatch::is_read_only(method) => self.spawn_request(request),
            _ => {
                let message = format!("relit lsp does not handle `{}`", request.method);
                self.send(Response::new_err(request.id, ErrorCode::MethodNotFound as i32, message).into());
            }
        }
    }

    /// Hands a read-only request to a worker with a snapshot of the database.
    fn spawn_request(&mut self, request: Request) {
        let Some(document) = dispatch::document_of(&request) else {
            let message = format!("{}: no textDocument", request.method);
            self.send(Response::new_err(request.id, ErrorCode::InvalidParams as i32, message).into());
            return;
        };
        let Some((file, uri)) = self.lookup(&document) else {
            // A document the client never opened (and no header of one): nothing to say about it.
            self.send(Response::new_ok(request.id, Value::Null).into());
            return;
        };
        self.in_flight.insert(request.id.clone());
        let db = self.db.clone();
        let shared = self.shared.clone();
        let tasks = self.tasks.0.clone();
        let job: Job = Box::new(move || {
            let response = dispatch::answer(&db, file, uri, &shared, request);
            // Release the snapshot before reporting, so an edit waiting on it goes ahead.
            drop(db);
            tasks.send(Task::Response(response)).ok();
        });
        self.jobs.send(job).ok();
    }

    /// The file and URI of a document: an open one, or a header the database loaded from disk.
    fn lookup(&self, uri: &str) -> Option<(SourceFile, Uri)> {
        if let Some(doc) = self.documents.get(uri) {
            return Some((doc.file, doc.uri.clone()));
        }
        let parsed: Uri = uri.parse().ok()?;
        let file = self.db.file_by_path(&path_from_uri(&parsed))?;
        Some((file, parsed))
    }

    fn handle_task(&mut self, task: Task) {
        match task {
            Task::Response(response) => {
                if let Err(error) = &response.response_result
                    && error.code == ErrorCode::InternalError as i32
                {
                    self.log(&error.message);
                }
                // A cancelled request was answered already.
                if self.in_flight.remove(&response.id) {
                    self.send(response.into());
                }
            }
            Task::Diagnostics { uri, version, diagnostics } => {
                let current = self.documents.get(uri.as_str()).is_some_and(|d| d.version == version);
                if current {
                    let params = PublishDiagnosticsParams { uri, diagnostics, version: Some(version) };
                    self.notify(notif::PublishDiagnostics::METHOD, params);
                }
            }
        }
    }

    fn handle_response(&mut self, response: Response) {
        // The only request whose answer matters is workspace/configuration: `[settings of the relit section]`.
        if let Ok(Value::Array(items)) = response.response_result
            && let Some(settings) = items.first()
            && settings.is_object()
        {
            self.config.workspace = settings_from_json(settings);
            self.apply_config();
        }
    }

    /// Returns `true` on `exit`.
    fn handle_notification(&mut self, notification: Notification) -> bool {
        let method = notification.method.as_str();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.notification(notification.clone())));
        match result {
            Ok(exit) => exit,
            Err(payload) => {
                let message = format!("relit lsp: `{method}` failed: {}", dispatch::panic_message(&*payload));
                self.log(&message);
                false
            }
        }
    }

    fn notification(&mut self, notification: Notification) -> bool {
        match notification.method.as_str() {
            notif::Exit::METHOD => return true,
            notif::Cancel::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp_types::CancelParams>(notification.params) {
                    let id: RequestId = match p.id {
                        lsp_types::NumberOrString::Number(n) => n.into(),
                        lsp_types::NumberOrString::String(s) => s.into(),
                    };
                    if self.in_flight.remove(&id) {
                        let response = Response::new_err(id, ErrorCode::RequestCanceled as i32, "cancelled".into());
                        self.send(response.into());
                    }
                }
            }
            notif::DidOpenTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp_types::DidOpenTextDocumentParams>(notification.params) {
                    let doc = p.text_document;
                    let key = self.set_text(doc.uri, doc.version, doc.text);
                    self.diagnostics_due.insert(key, Instant::now());
                }
            }
            notif::DidChangeTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp_types::DidChangeTextDocumentParams>(notification.params) {
                    self.change_text(p);
                }
            }
            notif::DidCloseTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp_types::DidCloseTextDocumentParams>(notification.params) {
                    let key = p.text_document.uri.as_str().to_string();
                    self.documents.remove(&key);
                    self.diagnostics_due.remove(&key);
                    self.shared.tokens.lock().unwrap_or_else(|e| e.into_inner()).remove(&key);
                    let params =
                        PublishDiagnosticsParams { uri: p.text_document.uri, diagnostics: vec![], version: None };
                    self.notify(notif::PublishDiagnostics::METHOD, params);
                }
            }
            notif::DidChangeConfiguration::METHOD => {
                let settings = notification.params.get("settings").and_then(|s| s.get("relit")).cloned();
                match settings {
                    Some(settings) if settings.is_object() => {
                        self.config.workspace = settings_from_json(&settings);
                        self.apply_config();
                    }
                    _ if self.supports_configuration() => self.request_configuration(),
                    _ => {}
                }
            }
            notif::DidSaveTextDocument::METHOD => {
                // relit.toml may have changed beside the shaders.
                self.config.load_file();
                self.apply_config();
            }
            notif::DidChangeWatchedFiles::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp_types::DidChangeWatchedFilesParams>(notification.params) {
                    self.reload_from_disk(&p.changes);
                }
            }
            _ => {}
        }
        false
    }

    fn next_deadline(&self) -> Option<Instant> {
        self.diagnostics_due.values().min().copied()
    }

    /// Hands the documents whose delay has passed to workers.
    fn publish_due_diagnostics(&mut self) {
        let now = Instant::now();
        let due: Vec<String> =
            self.diagnostics_due.iter().filter(|(_, t)| **t <= now).map(|(k, _)| k.clone()).collect();
        for key in due {
            self.diagnostics_due.remove(&key);
            let Some(doc) = self.documents.get(&key) else { continue };
            let (file, uri, version) = (doc.file, doc.uri.clone(), doc.version);
            let db = self.db.clone();
            let encoding = self.shared.encoding;
            let tasks = self.tasks.0.clone();
            let job: Job = Box::new(move || {
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    diagnostics::diagnostics(&FileCtx::new(&db, file, uri.clone(), encoding))
                }));
                drop(db);
                // Cancelled (a newer edit) or failed: the next change publishes again.
                if let Ok(diagnostics) = result {
                    tasks.send(Task::Diagnostics { uri, version, diagnostics }).ok();
                }
            });
            self.jobs.send(job).ok();
        }
    }

    /// `relit.toggleEditable`: mutates the shader's seeds, then asks the client to refresh what depends on them and
    /// sends `relit/profile`.
    fn execute_command(&mut self, request: &Request) -> Response {
        let id = request.id.clone();
        let params: lsp_types::ExecuteCommandParams = match serde_json::from_value(request.params.clone()) {
            Ok(p) => p,
            Err(e) => return Response::new_err(id, ErrorCode::InvalidParams as i32, e.to_string()),
        };
        let toggle = match commands::parse_toggle(&params.command, &params.arguments) {
            Ok(t) => t,
            Err(e) => return Response::new_err(id, ErrorCode::InvalidParams as i32, e),
        };
        let result =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| commands::apply_toggle(&mut self.db, &toggle)));
        let report = match result {
            Ok(Ok(report)) => report,
            Ok(Err(e)) => return Response::new_err(id, ErrorCode::InvalidParams as i32, e),
            Err(payload) => return dispatch::panic_response(id, payload),
        };
        let workspace = self.client.workspace.clone().unwrap_or_default();
        if workspace.semantic_tokens.and_then(|c| c.refresh_support) == Some(true) {
            self.request_client(req::SemanticTokensRefresh::METHOD, Value::Null);
        }
        if workspace.code_lens.and_then(|c| c.refresh_support) == Some(true) {
            self.request_client(req::CodeLensRefresh::METHOD, Value::Null);
        }
        if workspace.inlay_hint.and_then(|c| c.refresh_support) == Some(true) {
            self.request_client(req::InlayHintRefreshRequest::METHOD, Value::Null);
        }
        self.send(Notification::new(commands::PROFILE_NOTIFICATION.to_string(), report.clone()).into());
        if self.documents.contains_key(&toggle.uri) {
            self.diagnostics_due.insert(toggle.uri.clone(), Instant::now());
        }
        Response::new_ok(id, report)
    }

    fn supports_configuration(&self) -> bool {
        self.client.workspace.as_ref().and_then(|w| w.configuration) == Some(true)
    }

    fn request_configuration(&mut self) {
        let params = json!({ "items": [{ "section": "relit" }] });
        self.request_client(req::WorkspaceConfiguration::METHOD, params);
    }

    fn request_client(&mut self, method: &str, params: Value) {
        self.next_request += 1;
        let id: RequestId = format!("relit-{}", self.next_request).into();
        self.send(Request::new(id, method.to_string(), params).into());
    }

    fn notify(&self, method: &str, params: impl serde::Serialize) {
        self.send(Notification::new(method.to_string(), params).into());
    }

    fn send(&self, message: Message) {
        // The client has gone if this fails; the main loop ends when its receiver closes.
        self.sender.send(message).ok();
    }

    fn log(&self, message: &str) {
        eprintln!("{message}");
        let params = lsp_types::LogMessageParams { typ: lsp_types::MessageType::ERROR, message: message.to_string() };
        self.notify(notif::LogMessage::METHOD, params);
    }

    fn show_message(&self, typ: lsp_types::MessageType, message: &str) {
        self.notify(notif::ShowMessage::METHOD, lsp_types::ShowMessageParams { typ, message: message.to_string() });
    }
}
