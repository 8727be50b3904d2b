//! The documentation the tests read: README.md and every `docs/*.md`.

use std::path::Path;

/// One Markdown file of the documentation.
pub struct Document {
    /// Its path from the repository's root, with `/` (`README.md`, `docs/cli.md`).
    pub path: String,
    /// Its text.
    pub text: String,
}

/// README.md, then every `docs/*.md` in the order of their names.
pub fn documents() -> Vec<Document> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths = vec!["README.md".to_string()];
    let mut docs: Vec<String> = std::fs::read_dir(root.join("docs"))
        .expect("read docs/")
        .map(|e| e.expect("read docs/").file_name().into_string().unwrap())
        .filter(|name| name.ends_with(".md"))
        .map(|name| format!("docs/{name}"))
        .collect();
    docs.sort();
    paths.extend(docs);
    paths
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(root.join(&path))
                .unwrap_or_else(|e| panic!("read {path}: {e}"));
            Document { path, text }
        })
        .collect()
}
