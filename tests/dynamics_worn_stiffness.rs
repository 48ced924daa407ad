//! Issue 30: every wear state of the 6-DOF face-gear model receives the mesh stiffness
//! of its own loaded contact, the same k(t) the `ltca` command reports for that state;
//! the fit is the discrete Fourier series of the LTCA's samples (checked against its
//! closed form at the samples); other sources are chosen by a typed option, and bad series are
//! refused before any work, naming the field, with nothing written.

mod common;
use common::facegear;
use serde_json::Value;
use std::path::Path;

fn summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn list(v: &Value, key: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("summary key {key}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("summary key {key}"))
}

/// The short response options: the stiffness a state receives does not depend on them.
const SHORT: [&str; 8] = [
    "--seconds",
    "0.01",
    "--transient-seconds",
    "0.005",
    "--section-revolutions",
    "4",
    "--section-transient-revolutions",
    "2",
];

fn dynamics(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["dynamics", "--out", out.to_str().unwrap()];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(extra);
    facegear(&args)
}

/// `facegear dynamics --worn-cycles 0,5e7,15e7`: each state's k0 and relative
/// amplitude equal the `ltca` command's mean and amplitude of the same state (new and
/// worn at 15e7 cycles from `ltca --worn-cycles 15e7`, worn at 5e7 from `ltca
/// --worn-cycles 5e7`) to 1e-9: one k(t) per wear state whichever command asks. The
/// worn states differ from the new one by more than the tolerance, so the test sees
/// which state went where.
#[test]
fn each_state_gets_the_ltca_stiffness_of_its_flanks() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("dynamics");
    let out = dynamics(&d, &["--worn-cycles", "0,5e7,15e7"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&d);
    assert_eq!(s["mesh_stiffness_source"].as_str(), Some("ltca"));
    let k0 = list(&s, "mesh_stiffness_k0_n_per_mm");
    let amp = list(&s, "mesh_stiffness_amplitude_rel");
    // One `ltca` run a worn count: the 15e7 run gives the new state too.
    let mut ltca = std::collections::HashMap::new();
    for cycles in ["5e7", "15e7"] {
        let l = tmp.path().join(format!("ltca-{cycles}"));
        let o = facegear(&[
            "ltca",
            "--worn-cycles",
            cycles,
            "--out",
            l.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        ltca.insert(cycles, summary(&l));
    }
    let expected: Vec<(f64, f64)> = [("15e7", ""), ("5e7", "worn_"), ("15e7", "worn_")]
        .iter()
        .map(|(cycles, state)| {
            let ls = &ltca[cycles];
            (
                num(ls, &format!("{state}km_mean_n_per_m")) * 1e-3,
                num(ls, &format!("{state}km_amplitude_rel")),
            )
        })
        .collect();
    for (i, (km, a)) in expected.iter().enumerate() {
        eprintln!(
            "state {i}: k0 {:.6e} N/mm (ltca {km:.6e}), amplitude {:.6} (ltca {a:.6})",
            k0[i], amp[i]
        );
        assert!(
            (k0[i] - km).abs() <= 1e-9 * km,
            "state {i}: {} vs {km}",
            k0[i]
        );
        assert!(
            (amp[i] - a).abs() <= 1e-9 * a,
            "state {i}: {} vs {a}",
            amp[i]
        );
    }
    assert!((k0[2] - k0[0]).abs() > 1e-3 * k0[0] && (amp[2] - amp[0]).abs() > 1e-2);
    for (i, state) in ["new", "worn_5e7_cycles", "worn_1.5e8_cycles"]
        .iter()
        .enumerate()
    {
        check_fourier_fit(&d, &s, state, i);
    }
}

/// The series the model integrates against its samples: with $K$ even and $J = K/2 - 1$
/// harmonics, the discrete Fourier series leaves out only the Nyquist term, so at the
/// samples $k_j - k(t_j) = c(-1)^j$ with $c = \frac{1}{K}\sum_j (-1)^j k_j$ (the
/// discrete orthogonality of the harmonics; an odd $K$ is interpolated exactly, $c =
/// 0$). Checked on state `index` (`state` as `dynamics_mesh_stiffness.csv` names it).
fn check_fourier_fit(d: &Path, s: &Value, state: &str, index: usize) {
    let text = std::fs::read_to_string(d.join("dynamics_mesh_stiffness.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (c_state, c_sample, c_series) = (
        col("state"),
        col("km_sample_n_per_mm"),
        col("km_series_n_per_mm"),
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .filter(|r: &Vec<String>| r[c_state] == state)
        .collect();
    let k: Vec<f64> = rows.iter().map(|r| r[c_sample].parse().unwrap()).collect();
    let series: Vec<f64> = rows.iter().map(|r| r[c_series].parse().unwrap()).collect();
    let n = k.len();
    assert!(n >= 8, "{state}: {n} samples");
    let order = list(s, &format!("mesh_stiffness_cos_n_per_mm_{state}")).len();
    assert_eq!(order, ((n - 1) / 2).min(15));
    let alt = |j: usize| if j.is_multiple_of(2) { 1.0 } else { -1.0 };
    let c = if n.is_multiple_of(2) && order == n / 2 - 1 {
        (0..n).map(|j| alt(j) * k[j]).sum::<f64>() / n as f64
    } else {
        0.0
    };
    let scale = k.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for j in 0..n {
        let r = k[j] - series[j];
        assert!(
            (r - c * alt(j)).abs() <= 1e-9 * scale,
            "{state} sample {j}: residual {r} against {}",
            c * alt(j)
        );
    }
    let mean = k.iter().sum::<f64>() / n as f64;
    let k0 = list(s, "mesh_stiffness_k0_n_per_mm")[index];
    assert!((k0 - mean).abs() <= 1e-12 * mean);
}

/// The other sources: `iso6336` gives every state one series (ISO 6336-1 single
/// stiffness times the pairs in contact), `penalty-fe` the curve `facegear stiffness`
/// gives at the `run` density (mean and amplitude to 1e-9), `pair-file` the pair
/// file's, which also wins when no source is asked for.
#[test]
fn a_typed_option_chooses_the_source_and_the_pair_series_wins() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("iso");
    let out = dynamics(
        &d,
        &["--worn-cycles", "0,5e7", "--stiffness-source", "iso6336"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&d);
    assert_eq!(s["mesh_stiffness_source"].as_str(), Some("iso6336"));
    let k0 = list(&s, "mesh_stiffness_k0_n_per_mm");
    assert_eq!(k0[0], k0[1]);
    // penalty-fe: the curve of `facegear stiffness` at the `run` density.
    let d = tmp.path().join("fe");
    let out = dynamics(
        &d,
        &["--worn-cycles", "0", "--stiffness-source", "penalty-fe"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fe = summary(&d);
    assert_eq!(fe["mesh_stiffness_source"].as_str(), Some("penalty-fe"));
    let st = tmp.path().join("stiffness");
    let o = facegear(&[
        "stiffness",
        "--density",
        "12x21x3",
        "--out",
        st.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let st = summary(&st);
    let (km, a) = (
        num(&st, "km_mean_n_per_m") * 1e-3,
        num(&st, "km_amplitude_rel"),
    );
    let (k, amp) = (
        list(&fe, "mesh_stiffness_k0_n_per_mm")[0],
        list(&fe, "mesh_stiffness_amplitude_rel")[0],
    );
    assert!((k - km).abs() <= 1e-9 * km, "{k} vs {km}");
    assert!((amp - a).abs() <= 1e-9 * a, "{amp} vs {a}");
    let pair = tmp.path().join("pair.toml");
    let text = format!(
        "{}\n[dynamics.mesh_stiffness]\nk0_n_per_mm = 5.0e5\ncos_n_per_mm = [4.0e4, 1.0e4]\nsin_n_per_mm = [2.0e4, 0.0]\n",
        facegear::gear_data::DEFAULT_PAIR_TOML
    );
    std::fs::write(&pair, text).unwrap();
    let d = tmp.path().join("file");
    let out = dynamics(&d, &[pair.to_str().unwrap(), "--worn-cycles", "0"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&d);
    assert_eq!(s["mesh_stiffness_source"].as_str(), Some("pair-file"));
    assert_eq!(list(&s, "mesh_stiffness_k0_n_per_mm"), vec![5.0e5]);
    assert_eq!(
        list(&s, "mesh_stiffness_cos_n_per_mm_new"),
        vec![4.0e4, 1.0e4]
    );
    // Peak to peak of k0 + 4e4 cos x + 2e4 sin x + 1e4 cos 2x over its mean, from a
    // fine sampling here.
    let pp = {
        let v: Vec<f64> = (0..100_000)
            .map(|i| {
                let x = std::f64::consts::TAU * i as f64 / 100_000.0;
                5e5 + 4e4 * x.cos() + 2e4 * x.sin() + 1e4 * (2.0 * x).cos()
            })
            .collect();
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(*x), h.max(*x))
            });
        (hi - lo) / 5e5
    };
    let amp = list(&s, "mesh_stiffness_amplitude_rel")[0];
    assert!((amp - pp).abs() < 1e-4 * pp, "{amp} vs {pp}");
}

/// Bad input, before any work and with nothing written: an unknown source is a usage
/// error naming the option and the values; the pair-file source without a series names
/// the missing table; a series whose cos and sin lists differ in length, or that falls
/// to zero or below, is refused at load naming the field.
#[test]
fn bad_sources_and_series_are_refused_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("unknown");
    let out = dynamics(&d, &["--stiffness-source", "hertz"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--stiffness-source") && err.contains("hertz") && err.contains("ltca"),
        "{err}"
    );
    assert!(!d.exists());

    let d = tmp.path().join("no-series");
    let out = dynamics(&d, &["--stiffness-source", "pair-file"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("dynamics.mesh_stiffness"), "{err}");
    assert!(!d.exists());

    for (series, field, what) in [
        (
            "k0_n_per_mm = 5.0e5\ncos_n_per_mm = [4.0e4, 1.0e4]\nsin_n_per_mm = [2.0e4]\n",
            "dynamics.mesh_stiffness.sin_n_per_mm",
            "cos_n_per_mm (2)",
        ),
        (
            "k0_n_per_mm = 5.0e5\ncos_n_per_mm = [4.0e5, 2.0e5]\n",
            "dynamics.mesh_stiffness",
            "positive",
        ),
    ] {
        let pair = tmp.path().join("bad.toml");
        let text = format!(
            "{}\n[dynamics.mesh_stiffness]\n{series}",
            facegear::gear_data::DEFAULT_PAIR_TOML
        );
        std::fs::write(&pair, text).unwrap();
        let d = tmp.path().join("bad-series");
        let out = dynamics(&d, &[pair.to_str().unwrap()]);
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field) && err.contains(what), "{err}");
        assert!(!d.exists());
    }
}
