//! A test client for `relit lsp`: spawns the binary, speaks JSON-RPC over its stdin/stdout with plain JSON values
//! (as an independent client would, without the server's types), answers the server's own requests, and keeps
//! the notifications it receives.

use std::io::{BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, RecvTimeoutError};
use lsp_server::{Message, Notification, Request, RequestId, Response};
use serde_json::{Value, json};

/// How long any answer may take before a test fails.
pub const TIMEOUT: Duration = Duration::from_secs(60);

pub struct Client {
    child: Child,
    stdin: ChildStdin,
    incoming: Receiver<Message>,
    next_id: i32,
    /// Notifications received and not yet taken.
    pub notifications: Vec<Notification>,
    /// Methods of the requests the server sent us, in order.
    pub server_requests: Vec<String>,
    /// What `workspace/configuration` answers for the `relit` section.
    pub workspace_settings: Value,
    /// Answers that arrived while another was awaited.
    responses: Vec<Response>,
}

/// Client capabilities of a full-featured editor: refresh support, UTF-16 only unless `utf8`.
pub fn capabilities(utf8: bool) -> Value {
    let encodings = if utf8 { json!(["utf-8", "utf-16"]) } else { json!(["utf-16"]) };
    json!({
        "general": { "positionEncodings": encodings },
        "workspace": {
            "configuration": true,
            "semanticTokens": { "refreshSupport": true },
            "codeLens": { "refreshSupport": true },
            "inlayHint": { "refreshSupport": true },
        },
        "textDocument": {
            "semanticTokens": {
                "requests": { "full": { "delta": true }, "range": true },
                "tokenTypes": [], "tokenModifiers": [], "formats": ["relative"],
            },
            "publishDiagnostics": { "relatedInformation": true, "versionSupport": true },
        },
    })
}

impl Client {
    /// Starts `relit lsp` and completes the handshake.
    pub fn start(root: &Path, initialization_options: Value, capabilities: Value) -> (Client, Value) {
        Client::start_with_env(root, initialization_options, capabilities, &[])
    }

    pub fn start_with_env(
        root: &Path,
        initialization_options: Value,
        capabilities: Value,
        env: &[(&str, &str)],
    ) -> (Client, Value) {
        let mut command = Command::new(env!("CARGO_BIN_EXE_relit"));
        command.arg("lsp").stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::null());
        for (key, value) in env {
            command.env(key, value);
        }
        let mut child = command.spawn().expect("relit lsp starts");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = child.stdout.take().expect("stdout");
        let (sender, incoming) = crossbeam_channel::unbounded();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            while let Ok(Some(message)) = Message::read(&mut reader) {
                if sender.send(message).is_err() {
                    break;
                }
            }
        });
        let mut client = Client {
            child,
            stdin,
            incoming,
            next_id: 0,
            notifications: Vec::new(),
            server_requests: Vec::new(),
            workspace_settings: json!({}),
            responses: Vec::new(),
        };
        let root_uri = uri(root);
        let result = client
            .request(
                "initialize",
                json!({
                    "processId": null,
                    "rootUri": root_uri,
                    "workspaceFolders": [{ "uri": root_uri, "name": "root" }],
                    "capabilities": capabilities,
                    "initializationOptions": initialization_options,
                }),
            )
            .expect("initialize succeeds");
        client.notify("initialized", json!({}));
        (client, result)
    }

    pub fn notify(&mut self, method: &str, params: Value) {
        self.write(Notification::new(method.to_string(), params).into());
    }

    /// Sends a request and returns its id without waiting.
    pub fn send_request(&mut self, method: &str, params: Value) -> RequestId {
        self.next_id += 1;
        let id: RequestId = self.next_id.into();
        self.write(Request::new(id.clone(), method.to_string(), params).into());
        id
    }

    /// Sends a request and waits for its answer: `Ok(result)` or `Err((code, message))`.
    pub fn request(&mut self, method: &str, params: Value) -> Result<Value, (i32, String)> {
        let id = self.send_request(method, params);
        self.wait_response(&id)
    }

    pub fn wait_response(&mut self, id: &RequestId) -> Result<Value, (i32, String)> {
        let deadline = Instant::now() + TIMEOUT;
        loop {
            let response = match self.responses.iter().position(|r| &r.id == id) {
                Some(i) => self.responses.remove(i),
                None => match self.next_message(deadline) {
                    Message::Response(response) => response,
                    other => {
                        self.keep(other);
                        continue;
                    }
                },
            };
            if &response.id == id {
                return response.response_result.map_err(|e| (e.code, e.message));
            }
            self.responses.push(response);
        }
    }

    /// Waits for a notification `method` whose params satisfy `accept`, and takes it.
    pub fn wait_notification(&mut self, method: &str, accept: impl Fn(&Value) -> bool) -> Value {
        if let Some(i) = self.notifications.iter().position(|n| n.method == method && accept(&n.params)) {
            return self.notifications.remove(i).params;
        }
        let deadline = Instant::now() + TIMEOUT;
        loop {
            match self.next_message(deadline) {
                Message::Notification(n) if n.method == method && accept(&n.params) => return n.params,
                other => self.keep(other),
            }
        }
    }

    /// The latest diagnostics published for `uri` at `version` (waits for them).
    pub fn diagnostics(&mut self, uri: &str, version: i64) -> Vec<Value> {
        let params = self.wait_notification("textDocument/publishDiagnostics", |p| {
            p["uri"] == uri && p["version"].as_i64() == Some(version)
        });
        params["diagnostics"].as_array().cloned().unwrap_or_default()
    }

    pub fn open(&mut self, uri: &str, text: &str) {
        let params = json!({ "textDocument": { "uri": uri, "languageId": "rsl", "version": 1, "text": text } });
        self.notify("textDocument/didOpen", params);
    }

    /// Ends the session with `shutdown` and `exit`; the server must exit with status 0.
    pub fn shutdown(mut self) {
        self.request("shutdown", Value::Null).expect("shutdown succeeds");
        self.notify("exit", Value::Null);
        let status = self.child.wait().expect("the server exits");
        assert!(status.success(), "relit lsp exited with {status}");
    }

    fn keep(&mut self, message: Message) {
        match message {
            Message::Notification(n) => self.notifications.push(n),
            Message::Request(request) => {
                self.server_requests.push(request.method.clone());
                let result = match request.method.as_str() {
                    "workspace/configuration" => json!([self.workspace_settings.clone()]),
                    _ => Value::Null,
                };
                self.write(Response::new_ok(request.id, result).into());
            }
            Message::Response(_) => {}
        }
    }

    fn next_message(&mut self, deadline: Instant) -> Message {
        match self.incoming.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Ok(message) => message,
            Err(RecvTimeoutError::Timeout) => panic!("relit lsp did not answer within {TIMEOUT:?}"),
            Err(RecvTimeoutError::Disconnected) => panic!("relit lsp closed its output (crashed?)"),
        }
    }

    fn write(&mut self, message: Message) {
        message.write(&mut self.stdin).expect("writing to relit lsp");
        self.stdin.flush().expect("flushing");
    }
}

impl Drop for Client {
    fn drop(&mut self) {
        // A failed test must not leave the server running.
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The `file:` URI of an absolute path (test paths have no characters that need escaping).
pub fn uri(path: &Path) -> String {
    format!("file://{}", path.display())
}

/// Decodes LSP relative semantic tokens into `(line, start, length, type index, modifier bits)`.
pub fn decode_tokens(data: &[Value]) -> Vec<(u32, u32, u32, u32, u32)> {
    let numbers: Vec<u32> = data.iter().map(|v| v.as_u64().unwrap_or(0) as u32).collect();
    let (mut line, mut start) = (0u32, 0u32);
    numbers
        .chunks_exact(5)
        .map(|t| {
            if t[0] > 0 {
                line += t[0];
                start = t[1];
            } else {
                start += t[1];
            }
            (line, start, t[2], t[3], t[4])
        })
        .collect()
}
