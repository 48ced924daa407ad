//! `report.html` of `run` (issue 35, item 1): the pipeline run through the library into
//! a temporary folder, the page parsed with Python's `html.parser`: every section with
//! its `<h2>`, every number of its tables equal to the one of the stage's summary.json
//! it names (`data-key`, `data-index`), every `<img>` an embedded PNG; and
//! `facegear report DIR` on the folder writes the same page. On the default pair and
//! on it at a 20 deg pressure angle (inner radius 230 mm); the pages are left under
//! cargo's test temporary folder, `target/tmp/run-report/`, for a reader (the run
//! folders themselves are removed).

mod common;

use facegear::analysis::{FaceGearAnalysis, PipelineOptions, REPORT_FILE};
use facegear::gear_data::{DEFAULT_PAIR_TOML, GearPair};
use serde_json::Value;
use std::path::Path;
use std::process::Command;
use std::sync::{Mutex, MutexGuard, OnceLock};
use tempfile::TempDir;

const SECTIONS: [&str; 6] = [
    "pair",
    "tca",
    "wear",
    "loaded-contact",
    "stiffness",
    "dynamics",
];

/// The parser: prints, as JSON, the sections (id, whether an `<h2>` opens them), the
/// table cells carrying a `data-key` and every `<img>`'s PNG check.
const PARSE: &str = r#"
import sys, json, base64
from html.parser import HTMLParser
class P(HTMLParser):
    def __init__(self):
        super().__init__()
        self.sections = []; self.cells = []; self.images = []
        self.cell = None; self.in_section = False
        self.scripts = 0; self.external = []
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == 'section':
            self.sections.append({'id': a.get('id'), 'h2': False}); self.in_section = True
        elif tag == 'h2' and self.in_section and self.sections:
            self.sections[-1]['h2'] = True
        elif tag == 'td' and 'data-key' in a:
            self.cell = {'key': a['data-key'], 'index': a.get('data-index'), 'text': ''}
        elif tag == 'img':
            src = a.get('src', '')
            ok, size = False, 0
            prefix = 'data:image/png;base64,'
            if src.startswith(prefix):
                data = base64.b64decode(src[len(prefix):], validate=True)
                ok, size = data.startswith(b'\x89PNG\r\n\x1a\n'), len(data)
            section = self.sections[-1]['id'] if self.in_section and self.sections else None
            self.images.append({'ok': ok, 'bytes': size, 'alt': a.get('alt', ''),
                                'section': section})
        elif tag == 'script':
            self.scripts += 1
        for k in ('href', 'src'):
            v = a.get(k, '')
            if v and not (v.startswith('#') or v.startswith('data:')):
                self.external.append(v)
    def handle_endtag(self, tag):
        if tag == 'td' and self.cell is not None:
            self.cells.append(self.cell); self.cell = None
        elif tag == 'section':
            self.in_section = False
    def handle_data(self, data):
        if self.cell is not None:
            self.cell['text'] += data
p = P()
p.feed(open(sys.argv[1], encoding='utf-8').read())
p.close()
print(json.dumps({'sections': p.sections, 'cells': p.cells, 'images': p.images,
                  'scripts': p.scripts, 'external': p.external}))
"#;

fn parse(page: &Path) -> Value {
    python_json(PARSE, &[page])
}

/// Runs `/usr/bin/python3 -c script ARGS` and reads the JSON it prints.
fn python_json(script: &str, args: &[&Path]) -> Value {
    let out = Command::new("/usr/bin/python3")
        .arg("-c")
        .arg(script)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn stage_summary(dir: &Path, stage: &str) -> Value {
    let path = dir.join(stage).join("summary.json");
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The page of the run in `dir`: sections, numbers, images.
fn check_page(dir: &Path) {
    let parsed = parse(&dir.join(REPORT_FILE));
    let ids: Vec<&str> = parsed["sections"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            assert_eq!(s["h2"], Value::Bool(true), "section {s} has no <h2>");
            s["id"].as_str().unwrap()
        })
        .collect();
    for id in SECTIONS {
        assert!(ids.contains(&id), "no section {id} in {ids:?}");
    }
    assert_eq!(parsed["scripts"], 0);
    assert_eq!(parsed["external"].as_array().unwrap().len(), 0, "{parsed}");

    let cells = parsed["cells"].as_array().unwrap();
    let mut numbers = 0;
    let mut stages = std::collections::BTreeSet::new();
    for c in cells {
        let (stage, key) = c["key"].as_str().unwrap().split_once('/').unwrap();
        let summary = stage_summary(dir, stage);
        let mut v = summary
            .get(key)
            .unwrap_or_else(|| panic!("{stage}/summary.json has no {key}"));
        if let Some(i) = c["index"].as_str() {
            v = &v.as_array().unwrap()[i.parse::<usize>().unwrap()];
        }
        let text = c["text"].as_str().unwrap();
        match v {
            Value::Number(n) => {
                let shown: f64 = text.parse().unwrap_or_else(|_| panic!("{c}: not a number"));
                assert_eq!(shown, n.as_f64().unwrap(), "{c} against {v}");
                assert_eq!(text, n.to_string(), "{c}: summary.json prints {v}");
                numbers += 1;
            }
            Value::String(s) => assert_eq!(text, s, "{c}"),
            other => assert_eq!(text, other.to_string(), "{c}"),
        }
        stages.insert(stage.to_string());
    }
    // Every stage but the mesh deck's has numbers in the tables.
    for stage in ["geometry", "tca", "wear", "stiffness", "dynamics"] {
        assert!(stages.contains(stage), "no table value from {stage}");
    }
    assert!(numbers >= 40, "only {numbers} numbers in the tables");

    let images = parsed["images"].as_array().unwrap();
    // Sections, contact pattern, TE, 2 wear maps, wear against cycles, 2 pressure maps,
    // k_m, 4 dynamics.
    assert!(images.len() >= 13, "{} images", images.len());
    for img in images {
        assert_eq!(img["ok"], Value::Bool(true), "not an embedded PNG: {img}");
        assert!(img["bytes"].as_u64().unwrap() > 100, "{img}");
    }
    // The loaded-contact section shows the wear life's pressure maps, new and worn.
    for state in ["new", "worn"] {
        let alt = format!("flank, {state} (the wear life's LTCA) (wear/ltca_pressure_{state}.png)");
        assert!(
            images
                .iter()
                .any(|i| i["section"] == "loaded-contact"
                    && i["alt"].as_str().unwrap().contains(&alt)),
            "no {state} pressure map in the loaded-contact section: {images:?}"
        );
    }
    let bytes = std::fs::metadata(dir.join(REPORT_FILE)).unwrap().len();
    assert!(bytes < 5_000_000, "report.html has {bytes} bytes");
    // The page names the validity limits and shows the pair file.
    let page = std::fs::read_to_string(dir.join(REPORT_FILE)).unwrap();
    for text in [
        "L1 inner limit [mm]",
        "L2 pointing limit [mm]",
        "[pair]",
        "pressure_angle_deg",
    ] {
        assert!(page.contains(text), "page lacks {text}");
    }
}

/// Checks the page of the run in `dir`, then `facegear report` on the folder; copies
/// the page to `target/tmp/run-report/<name>.html`.
fn check_run(dir: &Path, name: &str) {
    check_page(dir);
    let first = std::fs::read(dir.join(REPORT_FILE)).unwrap();
    std::fs::remove_file(dir.join(REPORT_FILE)).unwrap();
    let o = common::facegear(&["report", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let second = std::fs::read(dir.join(REPORT_FILE)).unwrap();
    assert!(
        first == second,
        "facegear report writes another page than run"
    );
    keep(dir, name);
}

/// Copies the page of `dir` to `target/tmp/run-report/<name>.html` for a reader.
fn keep(dir: &Path, name: &str) {
    let keep = Path::new(env!("CARGO_TARGET_TMPDIR")).join("run-report");
    std::fs::create_dir_all(&keep).unwrap();
    std::fs::copy(dir.join(REPORT_FILE), keep.join(format!("{name}.html"))).unwrap();
}

/// The default pair's `facegear run --quiet` into a temporary folder, once per test
/// binary (the tests that read it hold the lock): stderr must stay empty.
fn default_run() -> MutexGuard<'static, TempDir> {
    static RUN: OnceLock<Mutex<TempDir>> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("run");
        let o = common::facegear(&["run", "--quiet", "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{err}");
        assert!(err.is_empty(), "run --quiet wrote to stderr: {err}");
        Mutex::new(dir)
    })
    .lock()
    .unwrap_or_else(|e| e.into_inner())
}

#[test]
fn run_report_of_the_default_pair() {
    let run = default_run();
    check_run(&run.path().join("run"), "default");
}

#[test]
fn run_report_of_a_20_deg_pair() {
    // At 20 deg the default pair's inner radius 222 mm lies below the top-land
    // generation limit L0 = 228.31 mm: the face width starts at 230 mm.
    let text = DEFAULT_PAIR_TOML
        .replace("pressure_angle_deg = 25.0", "pressure_angle_deg = 20.0")
        .replace("inner_radius_mm = 222.0", "inner_radius_mm = 230.0")
        .replace("name = \"face-gear-seed\"", "name = \"face-gear-20-deg\"");
    assert!(text.contains("pressure_angle_deg = 20.0") && text.contains("= 230.0"));
    let pair = GearPair::from_toml_str(&text, "20 deg pair").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let analysis = FaceGearAnalysis::new(&pair).unwrap();
    let pipeline = analysis
        .pipeline(&PipelineOptions::default(), &mut |_| {})
        .unwrap();
    pipeline.write(dir.path()).unwrap();
    check_run(dir.path(), "pressure-angle-20");
    let page = std::fs::read_to_string(dir.path().join(REPORT_FILE)).unwrap();
    assert!(
        page.contains("pressure_angle_deg = 20.0"),
        "the page shows another pair"
    );
}

/// A folder that is no `run` output is refused, naming it.
#[test]
fn report_of_a_folder_without_summaries_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = common::facegear(&["report", dir.path().to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("not a `facegear run` output"), "{err}");
    assert!(!dir.path().join(REPORT_FILE).exists());
}

/// `facegear stress` into the run's folder (coarse: 4 positions, 3 teeth of 12 x 21 x
/// 3 elements, worn at its default 1.5e8 cycles), then `facegear report`: the page
/// gains the `stress` section, every number of its table equal to
/// `stress/summary.json` (the checks of [`check_page`]), with its images embedded.
/// The stress folder is removed and the page rebuilt afterwards, as `run` wrote it.
#[test]
fn report_shows_the_stress_output_of_the_run_folder() {
    let run = default_run();
    let dir = run.path().join("run");
    let stress = dir.join("stress");
    let o = common::facegear(&[
        "stress",
        "--quiet",
        "--positions",
        "4",
        "--teeth",
        "3",
        "--density",
        "12x21x3",
        "--out",
        stress.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = common::facegear(&["report", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    check_page(&dir);
    keep(&dir, "default-with-stress");
    let parsed = parse(&dir.join(REPORT_FILE));
    let sections = parsed["sections"].as_array().unwrap();
    assert!(
        sections
            .iter()
            .any(|s| s["id"] == "stress" && s["h2"] == true),
        "{sections:?}"
    );
    let summary = stage_summary(&dir, "stress");
    let cells: Vec<&Value> = parsed["cells"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["key"].as_str().unwrap().starts_with("stress/"))
        .collect();
    // Root stress of both members and the contact pressure, new and worn.
    assert_eq!(cells.len(), 6, "{cells:?}");
    for c in &cells {
        let key = c["key"].as_str().unwrap().trim_start_matches("stress/");
        let want = summary[key].as_f64().unwrap();
        assert!(want > 0.0, "{key} = {want}");
        assert_eq!(c["text"].as_str().unwrap().parse::<f64>().unwrap(), want);
    }
    let images: Vec<&Value> = parsed["images"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|i| i["section"] == "stress")
        .collect();
    assert_eq!(images.len(), 2, "{images:?}");
    assert!(images.iter().all(|i| i["ok"] == true));
    std::fs::remove_dir_all(&stress).unwrap();
    let o = common::facegear(&["report", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// meshio reads the worn mesh `run` writes (`mesh/mesh_worn.vtu`) and the new deck
/// beside it (`mesh/mesh.inp`, the same meshes on new flanks): the VTU's points and
/// hexahedra are the mesh stage's counts, its `body` cells each member's elements;
/// every worn flank node's `wear_depth` is its distance from the same node of the new
/// deck (the worn flank $R - h n$ moves it by $h$ along the unit normal; the nodes
/// inside the teeth follow the flank and carry no depth); each member's
/// largest `wear_depth` is the mesh summary's (as printed), and is at most the wear
/// summary's largest depth of that member: the mesh's flank nodes sample the worn
/// surface, which never rises above its deepest wear-grid node (`wear::pchip`;
/// `tests/wear_face_gear.rs` samples it 5 x 5 times finer than the grid and finds the
/// grid's maximum to 1e-12). The mesh's nodes do not sample the wear grid's: they read
/// the face gear's deepest wear to 1.5 % (1.849 against 1.878 um at 15e7 cycles), but
/// the pinion's deepest node is a one-node spike at its form limit (19.84 um beside
/// 13.9 and 12.2 um; an edge value, which `tests/worn_state_convergence.rs` finds
/// unconverged) and the mesh reads 16.5 um there: hence the 25 % bound below.
#[test]
#[ignore = "needs /usr/bin/python3 with meshio (Debian python3-meshio)"]
fn meshio_reads_the_worn_mesh_of_run() {
    const SCRIPT: &str = r#"
import sys, json
import numpy as np
import meshio
worn = meshio.read(sys.argv[1])
new = meshio.read(sys.argv[2])
w = worn.point_data['wear_depth']
body = worn.cell_data['body'][0]
conn = worn.cells[0].data
n = len(worn.points)
moved = np.linalg.norm(worn.points - new.points[:n], axis=1)
flank = w > 0
out = {'points': n, 'cells': int(sum(len(c.data) for c in worn.cells)),
       'types': sorted({c.type for c in worn.cells}), 'inp_points': len(new.points),
       'cells_of_body': [int((body == b).sum()) for b in (0, 1)],
       'max_um': [float(w[np.unique(conn[body == b])].max() * 1e3) for b in (0, 1)],
       'move_error_mm': float(np.abs(moved[flank] - w[flank]).max()),
       'worn_nodes': int(flank.sum())}
print(json.dumps(out))
"#;
    let run = default_run();
    let dir = run.path().join("run");
    let mesh = dir.join("mesh");
    let got = python_json(
        SCRIPT,
        &[&mesh.join("mesh_worn.vtu"), &mesh.join("mesh.inp")],
    );
    eprintln!("meshio: {got}");
    let m = stage_summary(&dir, "mesh");
    let w = stage_summary(&dir, "wear");
    assert_eq!(got["points"], m["worn_vtu_nodes"]);
    assert_eq!(got["cells"], m["worn_vtu_elements"]);
    assert_eq!(got["types"], serde_json::json!(["hexahedron"]));
    // The CalculiX deck adds the two members' rotation and reference nodes.
    assert_eq!(
        got["inp_points"].as_u64(),
        m["nodes"].as_u64().map(|n| n + 4)
    );
    assert_eq!(got["cells_of_body"][0], m["pinion_elements"]);
    assert_eq!(got["cells_of_body"][1], m["face_gear_elements"]);
    assert!(got["worn_nodes"].as_u64().unwrap() > 1000, "{got}");
    let move_error = got["move_error_mm"].as_f64().unwrap();
    assert!(
        move_error < 1e-9,
        "a node moved {move_error} mm off its wear depth"
    );
    for (b, member) in [(0, "pinion"), (1, "face_gear")] {
        let vtu = got["max_um"][b].as_f64().unwrap();
        let printed = m[format!("worn_vtu_{member}_wear_max_um")]
            .as_f64()
            .unwrap();
        assert!(
            (vtu - printed).abs() <= 1e-12 * printed,
            "{member}: {vtu} {printed}"
        );
        let grid = w[format!("{member}_wear_max_um")]
            .as_array()
            .and_then(|a| a.last())
            .and_then(Value::as_f64)
            .unwrap();
        eprintln!("{member}: largest VTU wear {vtu} um, the wear grid's {grid} um");
        assert!(
            vtu <= grid * (1.0 + 1e-9) && vtu > 0.75 * grid,
            "{member}: largest nodal wear {vtu} um, the wear grid's {grid} um"
        );
    }
}

/// Chromium's binary, if installed (Debian's `chromium`).
fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser"].into_iter().find(|c| {
        Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

/// Appended to a copy of the page for the browser only (the page itself has no
/// script): records every resource that fails to load, and after the load event writes
/// each `<img>`'s decoded size and the failures into `<pre id="load-check">`.
const LOAD_CHECK: &str = r#"<script>
var failed = [];
window.addEventListener('error', function (e) {
  failed.push(e.target && e.target.tagName ? e.target.tagName : String(e.message));
}, true);
window.addEventListener('load', function () {
  var imgs = Array.prototype.map.call(document.images, function (i) {
    return {w: i.naturalWidth, h: i.naturalHeight, complete: i.complete};
  });
  var pre = document.createElement('pre');
  pre.id = 'load-check';
  pre.textContent = JSON.stringify({images: imgs, failed: failed});
  document.body.appendChild(pre);
});
</script>"#;

/// The default run's page loaded by headless Chromium (`--dump-dom`): the rendered
/// DOM has every section, every `<img>` decoded to a non-empty bitmap, and nothing
/// failed to load. Skipped, saying so, only where Chromium is missing outside CI
/// (`.ci/run` installs it; the `CI` variable set means it must be there).
#[test]
#[ignore = "needs Chromium (Debian chromium)"]
fn report_opens_in_headless_chromium() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set but chromium is not installed (.ci/run installs it)"
        );
        eprintln!("SKIPPED: chromium is not installed (apt-get install chromium)");
        return;
    };
    let run = default_run();
    let page = std::fs::read_to_string(run.path().join("run").join(REPORT_FILE)).unwrap();
    let profile = tempfile::tempdir().unwrap();
    let checked = profile.path().join("report-checked.html");
    let head = page.find("<head>").unwrap() + "<head>".len();
    std::fs::write(
        &checked,
        format!("{}{LOAD_CHECK}{}", &page[..head], &page[head..]),
    )
    .unwrap();
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--virtual-time-budget=10000",
        ])
        .arg(format!(
            "--user-data-dir={}",
            profile.path().join("profile").display()
        ))
        .arg("--dump-dom")
        .arg(format!("file://{}", checked.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && !dom.is_empty(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for id in SECTIONS {
        assert!(
            dom.contains(&format!("<section id=\"{id}\">")),
            "the rendered DOM has no section {id}"
        );
    }
    let start = dom
        .find("<pre id=\"load-check\">")
        .expect("the load event ran and wrote its check")
        + "<pre id=\"load-check\">".len();
    let end = start + dom[start..].find("</pre>").unwrap();
    let text = dom[start..end].replace("&quot;", "\"");
    let check: Value = serde_json::from_str(&text).unwrap();
    eprintln!("chromium: {check}");
    let images = check["images"].as_array().unwrap();
    assert!(images.len() >= 13, "{check}");
    for i in images {
        assert!(
            i["complete"] == true && i["w"].as_u64().unwrap() > 0 && i["h"].as_u64().unwrap() > 0,
            "an image did not decode: {i}"
        );
    }
    assert_eq!(check["failed"], serde_json::json!([]), "failed to load");
}
