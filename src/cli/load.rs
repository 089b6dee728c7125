//! Loads what a command names into the database: files and folders (searched for `*.sl`), then the headers they
//! include, found on disk on demand until nothing new is missing.

use std::path::{Path, PathBuf};

use db::{RootDatabase, SourceFile};

/// A file named on the command line: loaded, or the reason it could not be read.
pub enum Input {
    Loaded(SourceFile),
    Unreadable { path: PathBuf, reason: String },
}

/// Extensions of shader sources when a folder is given.
const SHADER_EXTENSIONS: &[&str] = &["sl", "rsl"];

/// Expands folders into the shader files under them (sorted, recursive) and loads every file.
pub fn load_inputs(db: &mut RootDatabase, paths: &[PathBuf]) -> Vec<Input> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            collect_shaders(path, &mut files);
        } else {
            files.push(path.clone());
        }
    }

    files
        .into_iter()
        .map(|path| {
            let path = db::normalize(&path);
            match std::fs::read(&path) {
                Ok(bytes) => Input::Loaded(db.set_file(&path, &bytes)),
                Err(e) => Input::Unreadable { path, reason: e.to_string() },
            }
        })
        .collect()
}

/// The shader files under a folder (sorted, recursive).
pub fn shader_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    collect_shaders(dir, &mut files);
    files
}

fn collect_shaders(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect_shaders(&path, out);
        } else if path.extension().and_then(|e| e.to_str()).is_some_and(|e| SHADER_EXTENSIONS.contains(&e)) {
            out.push(path);
        }
    }
}

/// Loads the headers that preprocessing looked for and that exist on disk (see `db::load_missing_headers`).
pub fn load_headers(db: &mut RootDatabase, roots: &[SourceFile]) {
    db::load_missing_headers(db, roots, |path| if path.is_file() { std::fs::read(path).ok() } else { None });
}

/// A database with `include_paths` set and the one file `path` loaded (and, with `headers`, the headers it
/// includes); an unreadable file is reported and gives the exit code 1.
pub fn load_one(include_paths: &[PathBuf], path: &Path, headers: bool) -> Result<(RootDatabase, SourceFile), i32> {
    let mut db = RootDatabase::default();
    db.set_include_paths(include_paths.iter().map(|p| db::normalize(p)).collect());
    match load_inputs(&mut db, &[path.to_path_buf()]).into_iter().next() {
        Some(Input::Loaded(file)) => {
            if headers {
                load_headers(&mut db, &[file]);
            }
            Ok((db, file))
        }
        Some(Input::Unreadable { path, reason }) => {
            eprintln!("error[unreadable-file]: cannot read `{}`: {reason}", path.display());
            Err(1)
        }
        None => Err(1),
    }
}
