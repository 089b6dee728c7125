//! The texture cache: the one piece of shared state in the crate. It resolves map names against the caller's
//! search path and loads each file once, whatever the number of threads asking; results (and load errors)
//! stay until [`TextureCache::clear`].

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use crate::error::TextureError;
use crate::map::TextureMap;

type Slot = Arc<OnceLock<Result<Arc<TextureMap>, TextureError>>>;
/// A map name and the search path it was resolved on.
type NameKey = (String, Vec<PathBuf>);

/// Maps by resolved path, shared by every lookup of a render. `Sync`: share it by reference or `Arc`.
#[derive(Debug, Default)]
pub struct TextureCache {
    maps: Mutex<HashMap<PathBuf, Slot>>,
    resolved: Mutex<HashMap<NameKey, Result<PathBuf, TextureError>>>,
    /// The slot of each (search path, name) already loaded: a lookup hit allocates nothing and hashes only the
    /// name and the search path (shaders call `texture()` once per batch and lookup, with the same few names).
    loaded: Mutex<HashMap<Vec<PathBuf>, HashMap<String, Slot>>>,
}

impl TextureCache {
    pub fn new() -> TextureCache {
        TextureCache::default()
    }

    /// The file a map name refers to. An absolute name is used as is; a relative one is tried in each
    /// search-path directory in order (the current directory when the list is empty) and the first existing
    /// file wins. The answer is remembered per (name, search path).
    pub fn resolve(&self, name: &str, search_path: &[PathBuf]) -> Result<PathBuf, TextureError> {
        let key = (name.to_string(), search_path.to_vec());
        if let Some(hit) = lock(&self.resolved).get(&key) {
            return hit.clone();
        }
        let result = resolve_uncached(name, search_path);
        lock(&self.resolved).insert(key, result.clone());
        result
    }

    /// The map `name` on `search_path`, read on first use. Concurrent first uses of one file read it once.
    pub fn get(&self, name: &str, search_path: &[PathBuf]) -> Result<Arc<TextureMap>, TextureError> {
        let hit = lock(&self.loaded).get(search_path).and_then(|names| names.get(name)).cloned();
        if let Some(done) = hit.as_ref().and_then(|slot| slot.get()) {
            return done.clone();
        }
        let path = self.resolve(name, search_path)?;
        let slot = lock(&self.maps).entry(path.clone()).or_default().clone();
        let result = slot.get_or_init(|| TextureMap::open(&path).map(Arc::new)).clone();
        lock(&self.loaded).entry(search_path.to_vec()).or_default().insert(name.to_string(), slot);
        result
    }

    /// Forgets the map read from `path` (after the renderer rewrote that file, e.g. a shadow map made this
    /// session), so the next [`TextureCache::get`] reads it again.
    pub fn forget(&self, path: &Path) {
        let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        lock(&self.maps).remove(&path);
        lock(&self.loaded).clear();
    }

    /// The number of files loaded or being loaded.
    pub fn len(&self) -> usize {
        lock(&self.maps).len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Forgets every map and resolution (for example after texture files changed on disk).
    pub fn clear(&self) {
        lock(&self.maps).clear();
        lock(&self.resolved).clear();
        lock(&self.loaded).clear();
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    // A panic elsewhere while holding the lock leaves the maps consistent (inserts are single calls).
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

fn resolve_uncached(name: &str, search_path: &[PathBuf]) -> Result<PathBuf, TextureError> {
    if name.is_empty() {
        return Err(TextureError::NotFound { name: String::new(), searched: Vec::new() });
    }
    let given = Path::new(name);
    let candidates: Vec<PathBuf> = if given.is_absolute() || search_path.is_empty() {
        vec![given.to_path_buf()]
    } else {
        search_path.iter().map(|dir| dir.join(given)).collect()
    };
    for candidate in &candidates {
        if candidate.is_file() {
            return Ok(std::fs::canonicalize(candidate).unwrap_or_else(|_| candidate.clone()));
        }
    }
    Err(TextureError::NotFound { name: name.to_string(), searched: candidates })
}
