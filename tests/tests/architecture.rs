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
            let key = d["name"].as_str().unwrap();
            // The naming rule the tables rely on: a dependency's key is its package's name (no
            // renames), so the `use` lines say what a user outside the workspace writes.
            assert!(
                d["rename"].is_null(),
                "{name}: the dependency on {key} ({path}) is renamed to {}",
                d["rename"]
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
    let by_folder = manifests();
    let rows = table(
        &architecture(),
        "| package | depends on (internal) | dev-dependencies (internal) |",
    );
    let mut seen = BTreeSet::new();
    for row in &rows {
        assert_eq!(row.len(), 3, "{row:?}");
        let name = names(&row[0]).pop().unwrap_or_else(|| panic!("{row:?}"));
        let p = by_folder
            .get(&name)
            .unwrap_or_else(|| panic!("ARCHITECTURE.md names {name:?}, no package is"));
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
        .iter()
        .map(|(name, p)| (name.clone(), p.published))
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

/// What a user outside the workspace does: a crate that depends on one stage crate by path
/// (its package name) compiles with `use meshseg_geodesic::...`, as with every crate on the
/// registry. Checked offline against the workspace's own lock file.
#[test]
fn a_stage_crate_is_used_by_its_package_name_from_outside() {
    let meta = meshseg_tests::workspace_metadata();
    let root = Path::new(meta["workspace_root"].as_str().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let geodesic = root.join("crates/geodesic");
    let core = root.join("crates/mesh-core");
    std::fs::write(
        dir.path().join("Cargo.toml"),
        format!(
            "[package]\nname = \"outside\"\nversion = \"0.0.0\"\nedition = \"2024\"\n\n\
             [dependencies]\nmeshseg-geodesic = {{ path = {:?} }}\n\
             meshseg-mesh-core = {{ path = {:?} }}\n\n[workspace]\n",
            geodesic.to_str().unwrap(),
            core.to_str().unwrap()
        ),
    )
    .unwrap();
    std::fs::create_dir(dir.path().join("src")).unwrap();
    std::fs::write(
        dir.path().join("src/main.rs"),
        "use meshseg_geodesic::fmm;\nuse meshseg_mesh_core::{Topology, TriMesh, VertexId};\n\n\
         fn main() {\n    let m = TriMesh::from_arrays(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], \
         &[[0, 1, 2]]).unwrap();\n    let t = Topology::new(&m).unwrap();\n    \
         println!(\"{:?}\", fmm(&m, &t, &[VertexId(0)]));\n}\n",
    )
    .unwrap();
    std::fs::copy(root.join("Cargo.lock"), dir.path().join("Cargo.lock")).unwrap();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args(["check", "--offline", "--quiet", "--manifest-path"])
        .arg(dir.path().join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", root.join("target/outside-check"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the outside crate did not compile:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
