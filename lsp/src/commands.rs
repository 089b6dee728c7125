//! `workspace/executeCommand`: `relit.toggleEditable [uri, shader, parameter, editable]` sets the shader's seeds
//! input (only that shader's analysis re-runs) and reports its new Complete/Varying/Dynamic counts, which the
//! server also sends as the `relit/profile` notification.

use db::RootDatabase;
use serde_json::{Value, json};

use crate::code_lens::TOGGLE_COMMAND;
use crate::convert::path_from_uri;

/// The custom notification carrying a shader's profile after a toggle.
pub const PROFILE_NOTIFICATION: &str = "relit/profile";

/// A parsed toggle: which shader parameter, and what it becomes.
#[derive(Debug, Clone)]
pub struct Toggle {
    pub uri: String,
    pub shader: String,
    pub parameter: String,
    pub editable: bool,
}

pub fn parse_toggle(command: &str, arguments: &[Value]) -> Result<Toggle, String> {
    if command != TOGGLE_COMMAND {
        return Err(format!("unknown command `{command}` (relit offers `{TOGGLE_COMMAND}`)"));
    }
    let text = |i: usize, what: &str| -> Result<String, String> {
        arguments.get(i).and_then(Value::as_str).map(str::to_string).ok_or_else(|| {
            format!("`{TOGGLE_COMMAND}` takes [uri, shader, parameter, editable]; argument {i} ({what}) is missing")
        })
    };
    let editable = arguments
        .get(3)
        .and_then(Value::as_bool)
        .ok_or_else(|| format!("`{TOGGLE_COMMAND}`: argument 3 (editable) must be true or false"))?;
    Ok(Toggle { uri: text(0, "uri")?, shader: text(1, "shader")?, parameter: text(2, "parameter")?, editable })
}

/// Applies a toggle to the database and returns the shader's profile report.
pub fn apply_toggle(db: &mut RootDatabase, toggle: &Toggle) -> Result<Value, String> {
    let uri: lsp_types::Uri = toggle.uri.parse().map_err(|_| format!("`{}` is not a URI", toggle.uri))?;
    let path = path_from_uri(&uri);
    let file = db.file_by_path(&path).ok_or_else(|| format!("{} is not open", toggle.uri))?;
    let tree = db::file_item_tree(db, file);
    let Some(sig) = tree.shaders.iter().find(|s| s.name == toggle.shader) else {
        return Err(format!("no shader `{}` in {}", toggle.shader, toggle.uri));
    };
    if !sig.params.iter().any(|p| p.name == toggle.parameter) {
        return Err(format!("shader `{}` has no parameter `{}`", toggle.shader, toggle.parameter));
    }
    db.set_editable(file, &toggle.shader, &toggle.parameter, toggle.editable);
    let mut report = profile_report(db, file, &toggle.shader).unwrap_or_else(|| json!({}));
    report["uri"] = json!(toggle.uri);
    report["parameter"] = json!(toggle.parameter);
    report["editable"] = json!(toggle.editable);
    Ok(report)
}

/// The profile of shader `name` of `file` as JSON: `{shader, complete, varying, dynamic}`.
pub fn profile_report(db: &RootDatabase, file: db::SourceFile, name: &str) -> Option<Value> {
    let tree = db::file_item_tree(db, file);
    let index = tree.shaders.iter().position(|s| s.name == name)?;
    let loc = *db::shaders(db, file).get(index)?;
    let profile = db::shader_profile(db, db.profile_request(loc));
    Some(json!({
        "shader": name,
        "complete": counts_json(&profile.complete),
        "varying": counts_json(&profile.varying),
        "dynamic": counts_json(&profile.dynamic),
    }))
}

pub fn counts_json(c: &analysis::Counts) -> Value {
    json!({
        "instructions": c.instructions,
        "arithmetic": c.arithmetic,
        "unhandled": c.unhandled,
        "texture": c.texture,
        "conditionals": c.conditionals,
        "conditionalsDataDependent": c.conditionals_data_dependent,
        "loops": c.loops,
        "loopsDataDependent": c.loops_data_dependent,
        "messagePassing": c.message_passing,
        "dso": c.dso,
    })
}
