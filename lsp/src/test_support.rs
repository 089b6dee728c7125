//! What the unit tests share: corpus files loaded into a database with their include folders and the headers they
//! need, as the server loads them.

use std::path::{Path, PathBuf};

use db::{RootDatabase, SourceFile};

/// A path under the repository's `corpus/`.
pub fn corpus(path: &str) -> PathBuf {
    db::normalize(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../corpus").join(path))
}

/// `path` with the include folders `include_paths`, and every header it includes loaded from disk.
pub fn load(path: &Path, include_paths: &[PathBuf]) -> (RootDatabase, SourceFile) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut db = RootDatabase::default();
    db.set_include_paths(include_paths.to_vec());
    let file = db.set_file(path, &bytes);
    db::load_missing_headers(&mut db, &[file], |p| std::fs::read(p).ok());
    (db, file)
}

/// A corpus file (`corpus/` relative) with corpus include folders.
pub fn load_corpus(path: &str, includes: &[&str]) -> (RootDatabase, SourceFile) {
    let includes: Vec<PathBuf> = includes.iter().map(|i| corpus(i)).collect();
    load(&corpus(path), &includes)
}
