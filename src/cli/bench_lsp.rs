//! `relit bench lsp`: the language server's latencies as an editor sees them, through the protocol over an
//! in-memory connection — semantic tokens after a one-character edit in the 500-line shader of the corpus, the
//! editable toggle to refreshed tokens, and the memory of the whole corpus open at once. Each latency is reported
//! beside its check: the tokens after the edits equal those a fresh server computes for the same text.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use lsp_server::{Connection, Message, Notification, Request, RequestId};
use serde_json::{Value, json};

pub struct LspBenchOptions {
    pub include_paths: Vec<PathBuf>,
    pub iterations: usize,
    pub out: PathBuf,
    /// The edited shader (default: the corpus' 500-line light).
    pub shader: PathBuf,
    /// The toggled surface and parameter.
    pub surface: PathBuf,
    pub parameter: String,
    /// Every shader opened for the memory figure.
    pub corpus: PathBuf,
}

/// An in-process client of `lsp::run`.
struct Client {
    connection: Connection,
    server: Option<std::thread::JoinHandle<Result<(), String>>>,
    next_id: i32,
}

impl Client {
    fn start(include_paths: &[PathBuf]) -> Client {
        let (server, connection) = Connection::memory();
        let server = std::thread::spawn(move || lsp::run(server));
        let mut client = Client { connection, server: Some(server), next_id: 0 };
        let paths: Vec<String> = include_paths
            .iter()
            .map(|p| db::normalize(&std::path::absolute(p).unwrap_or_else(|_| p.clone())).display().to_string())
            .collect();
        let capabilities = json!({ "workspace": { "semanticTokens": { "refreshSupport": true } } });
        client.request(
            "initialize",
            json!({ "capabilities": capabilities, "initializationOptions": { "includePaths": paths } }),
        );
        client.notify("initialized", json!({}));
        client
    }

    fn notify(&self, method: &str, params: Value) {
        self.connection.sender.send(Notification::new(method.to_string(), params).into()).ok();
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        self.next_id += 1;
        let id: RequestId = self.next_id.into();
        self.connection.sender.send(Request::new(id.clone(), method.to_string(), params).into()).ok();
        loop {
            match self.connection.receiver.recv_timeout(Duration::from_secs(120)) {
                Ok(Message::Response(r)) if r.id == id => return r.response_result.unwrap_or(Value::Null),
                Ok(Message::Request(r)) => {
                    let answer = lsp_server::Response::new_ok(r.id, Value::Null);
                    self.connection.sender.send(answer.into()).ok();
                }
                Ok(_) => {}
                Err(e) => panic!("relit bench lsp: the server did not answer `{method}`: {e}"),
            }
        }
    }

    fn open(&self, uri: &str, text: &str) {
        let doc = json!({ "uri": uri, "languageId": "rsl", "version": 1, "text": text });
        self.notify("textDocument/didOpen", json!({ "textDocument": doc }));
    }

    fn tokens(&mut self, uri: &str) -> Value {
        self.request("textDocument/semanticTokens/full", json!({ "textDocument": { "uri": uri } }))["data"].clone()
    }

    fn stop(mut self) {
        self.request("shutdown", Value::Null);
        self.notify("exit", Value::Null);
        if let Some(server) = self.server.take() {
            server.join().ok();
        }
    }
}

fn uri(path: &Path) -> String {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    format!("file://{}", db::normalize(&absolute).display())
}

/// Resident memory of this process, in bytes (Linux; 0 elsewhere).
fn resident_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let kb = status.lines().find_map(|l| l.strip_prefix("VmRSS:")).and_then(|v| v.split_whitespace().next());
    kb.and_then(|k| k.parse::<u64>().ok()).unwrap_or(0) * 1024
}

fn summary(mut times: Vec<Duration>) -> (f64, f64, f64) {
    times.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let p90 = times[(times.len() * 9 / 10).min(times.len() - 1)];
    (ms(times[times.len() / 2]), ms(p90), ms(*times.last().unwrap()))
}

/// The LSP change replacing `len` bytes at `offset` (ASCII context) of `text` by `insert`.
fn change(text: &str, offset: usize, len: usize, insert: &str, version: i32, uri: &str) -> Value {
    let position = |o: usize| {
        let line = text[..o].matches('\n').count();
        let column = text[text[..o].rfind('\n').map_or(0, |i| i + 1)..o].encode_utf16().count();
        json!({ "line": line, "character": column })
    };
    json!({
        "textDocument": { "uri": uri, "version": version },
        "contentChanges": [{ "range": { "start": position(offset), "end": position(offset + len) }, "text": insert }],
    })
}

/// Times `iterations` edits of one kind: each sends one change and waits for the full tokens. Returns the times
/// and whether the final tokens equal a fresh server's.
fn edit_latency(options: &LspBenchOptions, edits: &[(usize, usize, &str)]) -> (Vec<Duration>, bool) {
    let mut text = std::fs::read_to_string(&options.shader).unwrap_or_default();
    let uri = uri(&options.shader);
    let mut client = Client::start(&options.include_paths);
    client.open(&uri, &text);
    client.tokens(&uri);
    let mut times = Vec::new();
    for i in 0..options.iterations {
        let (offset, len, insert) = edits[i % edits.len()];
        let params = change(&text, offset, len, insert, i as i32 + 2, &uri);
        text.replace_range(offset..offset + len, insert);
        let start = Instant::now();
        client.notify("textDocument/didChange", params);
        client.tokens(&uri);
        times.push(start.elapsed());
    }
    let edited = client.tokens(&uri);
    client.stop();
    let mut fresh = Client::start(&options.include_paths);
    fresh.open(&uri, &text);
    let same = fresh.tokens(&uri) == edited;
    fresh.stop();
    (times, same)
}

pub fn run(options: LspBenchOptions) -> i32 {
    let Ok(text) = std::fs::read_to_string(&options.shader) else {
        eprintln!("error: cannot read {}", options.shader.display());
        return 2;
    };
    let lines = text.lines().count();
    // A space inserted and removed again in the middle of the file: positions move, the shader's syntax does not.
    let middle = text[..text.len() / 2].rfind(' ').unwrap_or(0);
    let (space, space_same) = edit_latency(&options, &[(middle, 0, " "), (middle, 1, "")]);
    // A digit of a literal changed back and forth: the shader's syntax changes, so it is lowered, checked and
    // analysed again.
    let digit = text[text.len() / 2..].find(|c: char| c.is_ascii_digit()).map_or(0, |i| i + text.len() / 2);
    let original = &text[digit..digit + 1];
    let other = if original == "7" { "8" } else { "7" };
    let (literal, literal_same) = edit_latency(&options, &[(digit, 1, other), (digit, 1, original)]);

    // The toggle: executeCommand, then the tokens the refresh asks for.
    let surface_text = std::fs::read_to_string(&options.surface).unwrap_or_default();
    let surface_uri = uri(&options.surface);
    let mut client = Client::start(&options.include_paths);
    client.open(&surface_uri, &surface_text);
    let before = client.tokens(&surface_uri);
    // The command as the editor gets it: from the code lens on the parameter.
    let lenses = client.request("textDocument/codeLens", json!({ "textDocument": { "uri": surface_uri } }));
    let lens =
        lenses.as_array().into_iter().flatten().find(|l| l["command"]["arguments"][2] == options.parameter.as_str());
    let Some(shader_name) = lens.and_then(|l| l["command"]["arguments"][1].as_str()).map(str::to_string) else {
        eprintln!("error: no code lens on parameter `{}` in {}", options.parameter, options.surface.display());
        return 2;
    };
    let mut toggles = Vec::new();
    let mut editable_tokens = Value::Null;
    for i in 0..options.iterations {
        let editable = i % 2 == 0;
        let start = Instant::now();
        let args = json!([surface_uri, shader_name, options.parameter, editable]);
        client.request("workspace/executeCommand", json!({ "command": "relit.toggleEditable", "arguments": args }));
        let tokens = client.tokens(&surface_uri);
        toggles.push(start.elapsed());
        if editable {
            editable_tokens = tokens;
        }
    }
    let after = client.tokens(&surface_uri);
    client.stop();
    let toggled_back = after == before;
    let changed = editable_tokens != before;

    // The whole corpus open at once.
    let files: Vec<PathBuf> = super::load::shader_files(&options.corpus);
    let rss_before = resident_bytes();
    let start = Instant::now();
    let mut client = Client::start(&options.include_paths);
    let mut token_count = 0usize;
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap_or_default();
        let uri = uri(file);
        client.open(&uri, &text);
        token_count += client.tokens(&uri).as_array().map_or(0, |d| d.len() / 5);
    }
    let open_all = start.elapsed();
    let rss_after = resident_bytes();
    client.stop();

    let (sm, sp, sx) = summary(space);
    let (lm, lp, lx) = summary(literal);
    let (tm, tp, tx) = summary(toggles);
    let yes = |b: bool| if b { "yes" } else { "NO" };
    let mut report = String::new();
    let _ = writeln!(report, "# relit bench lsp\n");
    let _ = writeln!(
        report,
        "Command: `relit bench lsp --iterations {}` ({} build). Latencies are from sending the notification or \
         request to receiving the semantic tokens, through the protocol (in-memory connection, JSON encoded).\n",
        options.iterations,
        if cfg!(debug_assertions) { "debug" } else { "release" }
    );
    let _ = writeln!(report, "| measurement | median ms | p90 ms | max ms | check |");
    let _ = writeln!(report, "| --- | ---: | ---: | ---: | --- |");
    let name = options.shader.display();
    let _ = writeln!(
        report,
        "| tokens after a one-character edit (a space) in `{name}` ({lines} lines) | {sm:.2} | {sp:.2} | {sx:.2} | \
         tokens equal a fresh server's: {} |",
        yes(space_same)
    );
    let _ = writeln!(
        report,
        "| tokens after a one-character edit (a literal's digit: re-analysis) in `{name}` | {lm:.2} | {lp:.2} | \
         {lx:.2} | tokens equal a fresh server's: {} |",
        yes(literal_same)
    );
    let _ = writeln!(
        report,
        "| toggle `{}` of `{}` → refreshed tokens | {tm:.2} | {tp:.2} | {tx:.2} | tokens change: {}; toggled back \
         equal the original: {} |",
        options.parameter,
        options.surface.display(),
        yes(changed),
        yes(toggled_back)
    );
    let _ = writeln!(
        report,
        "\nWhole corpus open at once: {} shaders, {token_count} semantic tokens, opened and tokenized in {:.0} ms; \
         resident memory grew by {:.1} MiB (VmRSS of this process, {:.1} → {:.1} MiB).",
        files.len(),
        open_all.as_secs_f64() * 1e3,
        (rss_after.saturating_sub(rss_before)) as f64 / (1 << 20) as f64,
        rss_before as f64 / (1 << 20) as f64,
        rss_after as f64 / (1 << 20) as f64
    );
    print!("{report}");
    if let Some(dir) = options.out.parent() {
        std::fs::create_dir_all(dir).ok();
    }
    if let Err(e) = std::fs::write(&options.out, &report) {
        eprintln!("error: cannot write {}: {e}", options.out.display());
        return 1;
    }
    eprintln!("report written to {}", options.out.display());
    if space_same && literal_same && changed && toggled_back { 0 } else { 1 }
}
