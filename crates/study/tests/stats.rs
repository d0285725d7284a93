//! The statistics against statsmodels and scipy (fixtures/stats/reference.json).

use serde_json::Value;
use study::stats::*;

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-9 * want.abs().max(1e-3),
        "{what}: {got} vs {want}"
    );
}

#[test]
fn anova_and_t_tests_agree_with_statsmodels_and_scipy() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/stats/reference.json"
    );
    let fx: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    for (k, case) in fx["anova"].as_array().unwrap().iter().enumerate() {
        let cells: Vec<Vec<Vec<f64>>> = serde_json::from_value(case["cells"].clone()).unwrap();
        let t = two_way_anova(&cells).unwrap();
        for (name, got) in [("a", t.a), ("b", t.b), ("interaction", t.interaction)] {
            let want = &case[name];
            close(&format!("anova {k} {name} SS"), got.ss, f(&want["ss"]));
            assert_eq!(got.df as f64, f(&want["df"]));
            close(&format!("anova {k} {name} F"), got.f, f(&want["f"]));
            close(&format!("anova {k} {name} p"), got.p, f(&want["p"]));
            close(
                &format!("anova {k} {name} partial eta squared"),
                got.partial_eta_squared,
                f(&want["partial_eta_squared"]),
            );
            assert_eq!(got.df_error as f64, f(&case["df_error"]));
        }
        close("SS error", t.ss_error, f(&case["ss_error"]));
    }
    for (k, case) in fx["ttests"].as_array().unwrap().iter().enumerate() {
        let x: Vec<f64> = serde_json::from_value(case["x"].clone()).unwrap();
        let y: Vec<f64> = serde_json::from_value(case["y"].clone()).unwrap();
        let mu0 = f(&case["mu0"]);
        for (name, got, shift) in [
            ("one_sample", one_sample_t(&x, mu0).unwrap(), mu0),
            ("student", two_sample_t(&x, &y, false).unwrap(), 0.0),
            ("welch", two_sample_t(&x, &y, true).unwrap(), 0.0),
        ] {
            let want = &case[name];
            // scipy's one-sample interval is of x̄; ours of x̄ − μ₀.
            for i in 0..2 {
                close(
                    &format!("t test {k} {name} ci95[{i}]"),
                    got.ci95[i] + shift,
                    f(&want["ci95"][i]),
                );
            }
            close(&format!("t test {k} {name} t"), got.t, f(&want["t"]));
            close(&format!("t test {k} {name} df"), got.df, f(&want["df"]));
            close(&format!("t test {k} {name} p"), got.p, f(&want["p"]));
        }
    }
}

#[test]
fn the_papers_designs_give_the_papers_degrees_of_freedom() {
    // RMSE 0 − I: nullspace (2) × controller (3), n = 4 revolutions: F(1,18), F(2,18), F(2,18).
    let cells = vec![vec![vec![1.0, 2.0, 3.0, 4.5]; 3]; 2];
    let t = two_way_anova(&cells).unwrap();
    assert_eq!(
        (t.a.df, t.b.df, t.interaction.df, t.df_error),
        (1, 2, 2, 18)
    );
    // RMSE I − W: weighting (3) × controller (3): F(2,27), F(2,27), F(4,27).
    let cells = vec![vec![vec![1.0, 2.0, 3.0, 4.5]; 3]; 3];
    let t = two_way_anova(&cells).unwrap();
    assert_eq!(
        (t.a.df, t.b.df, t.interaction.df, t.df_error),
        (2, 2, 4, 27)
    );
    assert!(two_way_anova(&[
        vec![vec![1.0, 2.0], vec![1.0]],
        vec![vec![1.0, 2.0], vec![3.0, 4.0]]
    ])
    .is_err());
}
