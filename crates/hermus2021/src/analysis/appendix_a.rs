//! Appendix A: the natural frequencies of the joint-space task, √eig(M(q)⁻¹K_q)/2π, with M the
//! links' rigid-body mass matrix (no rotor inertia, as the paper's model), for each built-in
//! iiwa7 model side by side with the paper's values.

use serde::Serialize;

/// The paper's natural frequencies (Appendix A) [Hz].
pub const PAPER_FREQUENCIES: [f64; 7] = [0.28, 0.38, 0.81, 1.09, 2.52, 3.65, 7.13];

/// One model's frequencies.
#[derive(Clone, Debug, Serialize)]
pub struct ModelFrequencies {
    /// Built-in model name.
    pub model: String,
    /// At q₀ [Hz], ascending.
    pub at_q0_hz: Vec<f64>,
    /// Averaged along the given joint path [Hz], ascending.
    pub along_path_hz: Vec<f64>,
    /// RMS of the relative differences of the path averages from the paper's values.
    pub rms_relative_error: f64,
}

/// Table II's K_q [N·m/rad].
fn kq() -> nalgebra::DMatrix<f64> {
    let c = crate::experiment::table2::preset("paper-1d").expect("preset");
    nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(c.joint.stiffness))
}

fn frequencies(model: &rbd::Model, q: &nalgebra::DVector<f64>) -> Option<Vec<f64>> {
    let mut data = rbd::Data::new(model);
    let m = rbd::crba(model, &mut data, q).clone();
    rbd::natural_frequencies(&m, &kq())
}

/// Both iiwa7 models at q₀ and averaged along `path` (joint positions [rad], e.g. a trial's).
pub fn appendix_a(path: &[Vec<f64>], tool_length: f64) -> Vec<ModelFrequencies> {
    crate::experiment::crank::TRIAL_MODELS
        .iter()
        .filter_map(|name| {
            let model = rbd::builtin::by_name(name, tool_length)?;
            let at_q0_hz = frequencies(&model, &crate::experiment::table2::q0())?;
            let mut sum = [0.0; 7];
            let mut count = 0;
            for q in path {
                if let Some(f) = frequencies(&model, &nalgebra::DVector::from_column_slice(q)) {
                    sum.iter_mut().zip(f).for_each(|(s, x)| *s += x);
                    count += 1;
                }
            }
            let along_path_hz: Vec<f64> = if count > 0 {
                sum.iter().map(|s| s / count as f64).collect()
            } else {
                at_q0_hz.clone()
            };
            let rms_relative_error = (along_path_hz
                .iter()
                .zip(PAPER_FREQUENCIES)
                .map(|(f, p)| ((f - p) / p).powi(2))
                .sum::<f64>()
                / 7.0)
                .sqrt();
            Some(ModelFrequencies {
                model: name.to_string(),
                at_q0_hz,
                along_path_hz,
                rms_relative_error,
            })
        })
        .collect()
}
