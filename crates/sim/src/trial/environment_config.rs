//! What the task frame touches, as declared in a trial ([`EnvironmentConfig`]), and the
//! handle's sensors ([`SensorNoise`]).

use crate::environment::{Environment, FreeSpace, HandleParams, PlanarHandle, Plane, Spring};
use crate::plant::in_range;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// What the handle's sensors add to what they measure: white noise and an encoder's
/// quantisation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorNoise {
    /// Position noise [m].
    #[serde(default)]
    pub position_std: f64,
    /// Force noise [N].
    #[serde(default)]
    pub force_std: f64,
    /// Quantum of the position per axis [m] (0: none).
    #[serde(default)]
    pub position_quantum: f64,
}

impl SensorNoise {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), String> {
        in_range(
            "environment.sensors.position_std",
            self.position_std,
            0.0,
            0.01,
        )?;
        in_range("environment.sensors.force_std", self.force_std, 0.0, 100.0)?;
        in_range(
            "environment.sensors.position_quantum",
            self.position_quantum,
            0.0,
            0.01,
        )
    }
}

/// What the task frame's origin touches. Offsets are from its position at the rest pose.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EnvironmentConfig {
    /// Nothing (a struct variant, so that serde refuses keys it does not have).
    Free {},
    /// A planar handle coupled in x–y ([`PlanarHandle`]), on a circular constraint about the
    /// trajectory's circle centre (the rest position for other paths) when `constrained`.
    Handle {
        /// Render the circular constraint.
        #[serde(default)]
        constrained: bool,
        /// The handle's parameters; default [`HandleParams::ideal`].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        params: Option<HandleParams>,
        /// What its sensors add to the position and force they read; default none.
        #[serde(default)]
        sensors: SensorNoise,
    },
    /// A stiff one-sided plane ([`Plane`]).
    Plane {
        /// A point of the plane, offset from the rest position [m]; default 0 (touching).
        #[serde(default)]
        offset: [f64; 3],
        /// Outward normal (normalised); default +z (a table under the tool).
        #[serde(default = "up")]
        normal: [f64; 3],
        /// Contact stiffness [N/m]; default 2e4.
        #[serde(default = "plane_stiffness")]
        stiffness: f64,
        /// Contact damping [N·s/m]; default 100.
        #[serde(default = "plane_damping")]
        damping: f64,
    },
    /// A spring-damper to a point ([`Spring`]), which may oscillate (a moving contact).
    Spring {
        /// The anchor, offset from the rest position [m]; default 0.
        #[serde(default)]
        anchor: [f64; 3],
        /// Stiffness [N/m]; default 500.
        #[serde(default = "spring_stiffness")]
        stiffness: f64,
        /// Damping [N·s/m]; default 20.
        #[serde(default = "spring_damping")]
        damping: f64,
        /// The anchor's oscillation, a₀ + A sin(2π f t): A [m]; default 0 (fixed).
        #[serde(default, skip_serializing_if = "is_zero3")]
        amplitude: [f64; 3],
        /// Its frequency f [Hz]; default 0 (fixed). Given with a non-zero amplitude only.
        #[serde(default, skip_serializing_if = "is_zero")]
        frequency_hz: f64,
    },
}

impl Default for EnvironmentConfig {
    fn default() -> Self {
        Self::Free {}
    }
}

fn up() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}
fn plane_stiffness() -> f64 {
    2e4
}
fn plane_damping() -> f64 {
    100.0
}
fn spring_stiffness() -> f64 {
    500.0
}
fn spring_damping() -> f64 {
    20.0
}
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}
fn is_zero3(x: &[f64; 3]) -> bool {
    x.iter().all(|v| *v == 0.0)
}

impl EnvironmentConfig {
    /// Its name: free, handle, plane or spring.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Free {} => "free",
            Self::Handle { .. } => "handle",
            Self::Plane { .. } => "plane",
            Self::Spring { .. } => "spring",
        }
    }

    /// The handle, if the environment is one: its centre at `center` (the rest position
    /// `rest` without one) plus its registration error, its sensors checked.
    pub fn handle(
        &self,
        rest: Vector3<f64>,
        center: Option<Vector3<f64>>,
    ) -> Result<Option<PlanarHandle>, String> {
        let Self::Handle {
            constrained,
            params,
            sensors,
        } = self
        else {
            return Ok(None);
        };
        let mut p = params.clone().unwrap_or_else(HandleParams::ideal);
        p.validate()
            .map_err(|e| format!("environment.params: {e}"))?;
        sensors.validate()?;
        p.constrained = *constrained;
        let reg = p.registration_error;
        Ok(Some(PlanarHandle {
            params: p,
            center: center.unwrap_or(rest) + Vector3::new(reg[0], reg[1], 0.0),
        }))
    }

    /// The handle's sensors (none for other environments).
    pub fn sensors(&self) -> SensorNoise {
        match self {
            Self::Handle { sensors, .. } => sensors.clone(),
            _ => SensorNoise::default(),
        }
    }

    /// The environment about `rest` (the task frame's position at the rest pose); `center` is
    /// the trajectory's circle centre, if it is a circle.
    pub fn build(
        &self,
        rest: Vector3<f64>,
        center: Option<Vector3<f64>>,
    ) -> Result<Box<dyn Environment>, String> {
        let finite3 = |key: &str, v: &[f64; 3], max: f64| {
            for (i, x) in v.iter().enumerate() {
                in_range(&format!("environment.{key}[{i}]"), *x, -max, max)?;
            }
            Ok::<_, String>(Vector3::from(*v))
        };
        Ok(match self {
            Self::Free {} => Box::new(FreeSpace),
            Self::Handle { .. } => Box::new(self.handle(rest, center)?.expect("a handle")),
            Self::Plane {
                offset,
                normal,
                stiffness,
                damping,
            } => {
                let n = finite3("normal", normal, 1e3)?;
                let n = n
                    .try_normalize(1e-9)
                    .ok_or_else(|| format!("environment.normal = {normal:?}: must not be zero"))?;
                in_range("environment.stiffness", *stiffness, 1.0, 1e8)?;
                in_range("environment.damping", *damping, 0.0, 1e5)?;
                Box::new(Plane {
                    point: rest + finite3("offset", offset, 10.0)?,
                    normal: n,
                    stiffness: *stiffness,
                    damping: *damping,
                })
            }
            Self::Spring {
                anchor,
                stiffness,
                damping,
                amplitude,
                frequency_hz,
            } => {
                in_range("environment.stiffness", *stiffness, 0.0, 1e8)?;
                in_range("environment.damping", *damping, 0.0, 1e5)?;
                let a = finite3("amplitude", amplitude, 1.0)?;
                in_range("environment.frequency_hz", *frequency_hz, 0.0, 50.0)?;
                if (a == Vector3::zeros()) != (*frequency_hz == 0.0) {
                    return Err(format!(
                        "environment.amplitude = {amplitude:?}, environment.frequency_hz = {frequency_hz}: an oscillating anchor needs both (a non-zero amplitude and a frequency), a fixed one neither"
                    ));
                }
                Box::new(Spring {
                    anchor: rest + finite3("anchor", anchor, 10.0)?,
                    stiffness: *stiffness,
                    damping: *damping,
                    amplitude: a,
                    angular_frequency: 2.0 * std::f64::consts::PI * frequency_hz,
                })
            }
        })
    }
}
