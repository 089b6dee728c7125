//! The documents side of the main loop: open and changed texts (incremental edits through `LineMap`), headers
//! loaded from disk on demand and read again when they change outside the editor, and the configuration applied
//! to the database.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use db::SourceFile;
use lsp_types::Uri;
use rustc_hash::FxHashSet;

use super::{Document, Server};
use crate::convert::path_from_uri;

impl Server {
    /// Sets a document's whole text (opening it if new); returns its key.
    pub(super) fn set_text(&mut self, uri: Uri, version: i32, text: String) -> String {
        let key = uri.as_str().to_string();
        let path = path_from_uri(&uri);
        let file = self.db.set_file(&path, text.as_bytes());
        self.documents.insert(key.clone(), Document { file, version, uri });
        self.load_headers();
        key
    }

    /// Applies incremental (or whole-text) changes, and schedules diagnostics after the configured delay.
    pub(super) fn change_text(&mut self, params: lsp_types::DidChangeTextDocumentParams) {
        let key = params.text_document.uri.as_str().to_string();
        let Some(doc) = self.documents.get(&key) else { return };
        let mut text = doc.file.text(&self.db).text.clone();
        for change in params.content_changes {
            match change.range {
                Some(range) => {
                    let index = syntax::LineIndex::new(&text);
                    let lines = crate::convert::LineMap::new(&text, &index, self.shared.encoding);
                    let range = lines.text_range(range);
                    text.replace_range(std::ops::Range::<usize>::from(range), &change.text);
                }
                None => text = change.text,
            }
        }
        self.set_text(params.text_document.uri, params.text_document.version, text);
        let delay = Duration::from_millis(self.config.diagnostics_delay_ms());
        self.diagnostics_due.insert(key, Instant::now() + delay);
    }

    /// Loads from disk the headers open documents include and the database lacks.
    pub(super) fn load_headers(&mut self) {
        let roots: Vec<SourceFile> = self.documents.values().map(|d| d.file).collect();
        let open: FxHashSet<PathBuf> = self.documents.values().map(|d| d.file.path(&self.db).clone()).collect();
        // An open header's text is the editor's, never the disk's.
        db::load_missing_headers(&mut self.db, &roots, |path| {
            if open.contains(path) { None } else { std::fs::read(path).ok() }
        });
    }

    /// Files changed on disk (headers, `relit.toml`): a header the database holds and the editor does not have open
    /// is read again (a deleted one becomes empty, so its includers report what they miss); then diagnostics.
    pub(super) fn reload_from_disk(&mut self, changes: &[lsp_types::FileEvent]) {
        let open: FxHashSet<PathBuf> = self.documents.values().map(|d| d.file.path(&self.db).clone()).collect();
        for change in changes {
            let path = path_from_uri(&change.uri);
            if path.file_name().is_some_and(|n| n == "relit.toml") {
                self.config.load_file();
                if let Some(error) = self.config.file_error.clone() {
                    self.show_message(lsp_types::MessageType::WARNING, &error);
                }
                continue;
            }
            if open.contains(&path) || self.db.file_by_path(&path).is_none() {
                continue;
            }
            let bytes = std::fs::read(&path).unwrap_or_default();
            self.db.set_file(&path, &bytes);
        }
        self.apply_config();
    }

    pub(super) fn apply_config(&mut self) {
        self.db.set_include_paths(self.config.include_paths());
        self.db.set_defines(self.config.defines());
        self.load_headers();
        let now = Instant::now();
        for key in self.documents.keys() {
            self.diagnostics_due.insert(key.clone(), now);
        }
    }
}
