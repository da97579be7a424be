//! What the bench binaries share: writing their JSON part for `tools/bench-js-scipy/table.mjs`.

/// With `BENCH_JSON=path` set, writes `json` there (creating the directory) and says so.
pub fn write_json(json: &str) {
    let Ok(path) = std::env::var("BENCH_JSON") else {
        return;
    };
    if let Some(dir) = std::path::Path::new(&path).parent() {
        std::fs::create_dir_all(dir).ok();
    }
    match std::fs::write(&path, json) {
        Ok(()) => println!("wrote {path}"),
        Err(e) => eprintln!("could not write {path}: {e}"),
    }
}
