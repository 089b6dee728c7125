//! What a feature needs to answer a request about one file: the database (a snapshot on a worker thread), the
//! file, its URI and a line map in the negotiated position encoding.

use db::{RootDatabase, SourceFile};
use lsp_types::Uri;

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
}
