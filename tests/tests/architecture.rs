//! ARCHITECTURE.md against the manifests: its table of packages (name, folder, library name,
//! published or not) and its table of internal dependencies (normal and dev) say what the
//! workspace's `Cargo.toml` files say, as `cargo metadata` reads them, with no crate missing
//! or extra.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use serde_json::Value;

/// One package as its manifest declares it.
#[derive(Debug, PartialEq)]
struct Package {
    /// The folder, relative to the workspace root (`crates/mesh-core`).
    folder: String,
    /// The library target's name, if the package has one.
    library: Option<String>,
    /// Whether it may be published (no `publish = false`).
    published: bool,
    /// Internal normal dependencies, by their keys.
    deps: BTreeSet<String>,
    /// Internal dev-dependencies, by their keys.
    dev_deps: BTreeSet<String>,
}

/// The workspace's packages by name, from `cargo metadata`.
fn manifests() -> BTreeMap<String, Package> {
    let meta = meshseg_tests::workspace_metadata();
    let root = Path::new(meta["workspace_root"].as_str().unwrap());
    let mut out = BTreeMap::new();
    for p in meta["packages"].as_array().unwrap() {
        let name = p["name"].as_str().unwrap().to_string();
        let dir = Path::new(p["manifest_path"].as_str().unwrap())
            .parent()
            .unwrap();
        let folder = dir
            .strip_prefix(root)
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        let library = p["targets"]
            .as_array()
            .unwrap()
            .iter()
            .find(|t| {
                t["kind"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .any(|k| k == "lib" || k == "cdylib" || k == "rlib")
            })
            .map(|t| t["name"].as_str().unwrap().to_string());
        // `publish`: null when publishable, an empty list for `publish = false`.
        let published = !matches!(&p["publish"], Value::Array(a) if a.is_empty());
        let (mut deps, mut dev_deps) = (BTreeSet::new(), BTreeSet::new());
        for d in p["dependencies"].as_array().unwrap() {
            let Some(path) = d["path"].as_str() else {
                continue;
            };
            let key = d["rename"].as_str().or(d["name"].as_str()).unwrap();
            // The naming rule the tables rely on: a dependency's key is its crate's folder.
            assert_eq!(
                Path::new(path).file_name().unwrap().to_str().unwrap(),
                key,
                "{name}: the dependency key {key:?} is not the folder name of {path}"
            );
            match d["kind"].as_str() {
                Some("dev") => dev_deps.insert(key.to_string()),
                _ => deps.insert(key.to_string()),
            };
        }
        out.insert(
            name,
            Package {
                folder,
                library,
                published,
                deps,
                dev_deps,
            },
        );
    }
    out
}

/// The body rows of the Markdown table whose header row is `header`, split into cells.
fn table(text: &str, header: &str) -> Vec<Vec<String>> {
    let mut lines = text.lines().skip_while(|l| l.trim() != header);
    assert!(
        lines.next().is_some(),
        "no table {header:?} in ARCHITECTURE.md"
    );
    lines
        .skip(1) // the |---| row
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim()
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// The names in backticks in a cell (`nothing`, `none (...)`: empty).
fn names(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// The last component of a folder (`crates/mesh-core`: `mesh-core`).
fn folder_name(folder: &str) -> String {
    Path::new(folder)
        .file_name()
        .unwrap()
        .to_str()
        .unwrap()
        .to_string()
}

fn architecture() -> String {
    std::fs::read_to_string(meshseg_tests::workspace_root().join("ARCHITECTURE.md")).unwrap()
}

#[test]
fn the_package_table_matches_the_manifests() {
    let packages = manifests();
    let rows = table(
        &architecture(),
        "| package | folder | library | published |",
    );
    let mut seen = BTreeSet::new();
    for row in &rows {
        assert_eq!(row.len(), 4, "{row:?}");
        let name = names(&row[0]).pop().unwrap_or_else(|| panic!("{row:?}"));
        let p = packages
            .get(&name)
            .unwrap_or_else(|| panic!("ARCHITECTURE.md names {name:?}, no manifest does"));
        assert_eq!(
            names(&row[1]),
            std::slice::from_ref(&p.folder),
            "{name}: folder"
        );
        // "`mesh_core`", or "none (the binary `meshseg`)".
        let library = if row[2].starts_with('`') {
            names(&row[2]).first().cloned()
        } else {
            None
        };
        assert_eq!(library, p.library, "{name}: library");
        let published = match row[3].as_str() {
            "yes" => true,
            "no" => false,
            other => panic!("{name}: published {other:?}, expected yes or no"),
        };
        assert_eq!(published, p.published, "{name}: published");
        assert!(seen.insert(name.clone()), "{name} is listed twice");
    }
    let missing: Vec<_> = packages.keys().filter(|n| !seen.contains(*n)).collect();
    assert!(missing.is_empty(), "not in ARCHITECTURE.md: {missing:?}");
}

#[test]
fn the_dependency_table_matches_the_manifests() {
    let by_folder: BTreeMap<String, Package> = manifests()
        .into_values()
        .map(|p| (folder_name(&p.folder), p))
        .collect();
    let rows = table(
        &architecture(),
        "| crate | depends on (internal) | dev-dependencies (internal) |",
    );
    let mut seen = BTreeSet::new();
    for row in &rows {
        assert_eq!(row.len(), 3, "{row:?}");
        let name = names(&row[0]).pop().unwrap_or_else(|| panic!("{row:?}"));
        let p = by_folder
            .get(&name)
            .unwrap_or_else(|| panic!("ARCHITECTURE.md names {name:?}, no crate folder is"));
        let deps: BTreeSet<String> = names(&row[1]).into_iter().collect();
        let dev: BTreeSet<String> = names(&row[2]).into_iter().collect();
        assert_eq!(deps, p.deps, "{name}: dependencies");
        assert_eq!(dev, p.dev_deps, "{name}: dev-dependencies");
        assert!(seen.insert(name.clone()), "{name} is listed twice");
    }
    let missing: Vec<_> = by_folder.keys().filter(|n| !seen.contains(*n)).collect();
    assert!(missing.is_empty(), "not in ARCHITECTURE.md: {missing:?}");
}

/// A published crate can only depend on published ones (its dev-dependencies on unpublished
/// ones carry no version, and `cargo package` drops them).
#[test]
fn published_crates_depend_on_published_crates_only() {
    let packages = manifests();
    let published: BTreeMap<String, bool> = packages
        .values()
        .map(|p| (folder_name(&p.folder), p.published))
        .collect();
    for (name, p) in packages.iter().filter(|(_, p)| p.published) {
        for d in &p.deps {
            assert!(
                published[d],
                "{name} depends on {d}, which is not published"
            );
        }
    }
}
