//! What a feature needs to answer a request about one file: the database (a snapshot on a worker thread), the
//! file, its URI and a line map in the negotiated position encoding.

use db::{RootDatabase, ShaderLoc, SourceFile};
use lsp_types::Uri;
use syntax::{FileRange, TextRange};

use crate::convert::{LineMap, PositionEncoding, uri_from_path};

pub struct FileCtx<'a> {
    pub db: &'a RootDatabase,
    pub file: SourceFile,
    pub uri: Uri,
    pub encoding: PositionEncoding,
}

impl<'a> FileCtx<'a> {
    pub fn new(db: &'a RootDatabase, file: SourceFile, uri: Uri, encoding: PositionEncoding) -> FileCtx<'a> {
        FileCtx { db, file, uri, encoding }
    }

    /// The file's text as the editor last sent it.
    pub fn text(&self) -> &'a str {
        &self.file.text(self.db).text
    }

    /// Positions of this file.
    pub fn lines(&self) -> LineMap<'a> {
        self.lines_of(self.file)
    }

    /// Positions of another file (a header, for locations that land there).
    pub fn lines_of(&self, file: SourceFile) -> LineMap<'a> {
        LineMap::new(&file.text(self.db).text, db::line_index(self.db, file), self.encoding)
    }

    /// The URI of a file of the database (this one's as the editor named it).
    pub fn uri_of(&self, file: SourceFile) -> Uri {
        if file == self.file { self.uri.clone() } else { uri_from_path(file.path(self.db)) }
    }

    /// The database file of a compiler `FileId` (ranges from the preprocessor name files by id).
    pub fn file_of(&self, id: syntax::FileId) -> Option<SourceFile> {
        self.db.file(id)
    }

    /// The files whose preprocessing and shaders see this one: itself, plus the files that include it when it
    /// defines no shader (a header opened on its own, analysed through the shaders that include it).
    pub fn seeing_files(&self) -> Vec<SourceFile> {
        let mut files = vec![self.file];
        if !db::shaders(self.db, self.file).is_empty() {
            return files;
        }
        let id = *self.file.id(self.db);
        for &file in self.db.workspace().files(self.db) {
            let includes = &db::preprocessed(self.db, file).expansion.includes;
            if file != self.file && includes.iter().any(|include| include.resolved == Some(id)) {
                files.push(file);
            }
        }
        files
    }

    /// The shaders the file defines, with their names (in source order of the preprocessed text).
    pub fn shaders(&self) -> Vec<(ShaderLoc<'a>, smol_str::SmolStr)> {
        let tree = db::file_item_tree(self.db, self.file);
        db::shaders(self.db, self.file).iter().zip(&tree.shaders).map(|(&loc, sig)| (loc, sig.name.clone())).collect()
    }

    /// Maps a range of a shader's HIR source map (its synthetic tree) to the text the user wrote (a macro's
    /// expansion lands on its invocation).
    pub fn user_range(&self, loc: ShaderLoc<'a>, range: TextRange) -> FileRange {
        let offsets = db::shader_offsets(self.db, loc);
        // The shader's own file: for a header, the shader that includes it lives elsewhere.
        let expansion = &db::preprocessed(self.db, *loc.file(self.db)).expansion;
        expansion.source_map().to_file_range(offsets.to_parsed(range))
    }
}
