//! Spatial algebra (Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2), with Pinocchio's
//! ordering: a motion is (linear v, angular ω), a force is (linear f, angular n).
//!
//! All algorithms of this crate work in the base (world) frame, with spatial vectors expressed
//! at the base origin. That choice makes composite and articulated inertias plain sums: no
//! coordinate transform is needed between a body and its parent.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// A rigid transform: `x ↦ R x + p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation matrix R ∈ SO(3).
    pub rotation: Matrix3<f64>,
    /// Translation p.
    pub translation: Vector3<f64>,
}

impl Pose {
    /// The identity transform.
    pub fn identity() -> Self {
        Self {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// The URDF pose: translation `xyz` and rotation R = Rz(yaw) Ry(pitch) Rx(roll).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self {
            rotation: rpy_to_matrix(rpy),
            translation: Vector3::from(xyz),
        }
    }

    /// Composition `self ∘ other`: (R₁R₂, R₁p₂ + p₁).
    #[inline]
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// The inverse transform (Rᵀ, −Rᵀp).
    pub fn inverse(&self) -> Pose {
        let rt = self.rotation.transpose();
        Pose {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }

    /// Applies the transform to a point: R x + p.
    #[inline]
    pub fn act(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * x + self.translation
    }
}

/// R = Rz(y) Ry(p) Rx(r), the URDF convention for `rpy`.
pub fn rpy_to_matrix([r, p, y]: [f64; 3]) -> Matrix3<f64> {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Rodrigues' formula: the rotation by `angle` about the unit axis `a`,
/// R = I + sin θ [a]× + (1 − cos θ) [a]×².
pub fn axis_angle_to_matrix(a: &Vector3<f64>, angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    axis_angle_to_matrix_sc(a, s, c)
}

/// Rodrigues' formula from s = sin θ and c = cos θ.
#[inline]
pub fn axis_angle_to_matrix_sc(a: &Vector3<f64>, s: f64, c: f64) -> Matrix3<f64> {
    let t = 1.0 - c;
    Matrix3::new(
        c + t * a.x * a.x,
        t * a.x * a.y - s * a.z,
        t * a.x * a.z + s * a.y,
        t * a.x * a.y + s * a.z,
        c + t * a.y * a.y,
        t * a.y * a.z - s * a.x,
        t * a.x * a.z - s * a.y,
        t * a.y * a.z + s * a.x,
        c + t * a.z * a.z,
    )
}

/// The rotation vector û θ of a rotation matrix (its logarithm), θ ∈ [0, π]. Exact and finite
/// everywhere: the sine form near θ = 0 (û θ → vee(R − Rᵀ)/2), the cosine form near π where
/// sin θ vanishes (û ûᵀ = ((R + Rᵀ)/2 − cos θ I)/(1 − cos θ), sign from vee(R − Rᵀ)).
pub fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    let w = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let s = w.norm();
    let c = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let theta = s.atan2(c);
    if c > -0.9 {
        // θ < ~154°: θ / sin θ is well conditioned; its series for tiny s.
        let k = if s < 1e-8 {
            1.0 + theta * theta / 6.0
        } else {
            theta / s
        };
        return w * k;
    }
    // Near π: the axis from the symmetric part, largest diagonal entry first.
    let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
    let d = 1.0 - c;
    let i = (0..3)
        .max_by(|&a, &b2| b[(a, a)].total_cmp(&b[(b2, b2)]))
        .unwrap_or(0);
    let mut u = b.column(i) / (b[(i, i)].max(0.0) * d).sqrt();
    if u.dot(&w) < 0.0 {
        u = -u;
    }
    u.normalize() * theta
}

/// The skew-symmetric matrix [v]× with [v]× w = v × w.
#[inline]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// A spatial motion vector (twist) at the base origin: (v, ω).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// Linear part: the velocity of the body point at the base origin.
    pub lin: Vector3<f64>,
    /// Angular part ω.
    pub ang: Vector3<f64>,
}

/// A spatial force vector (wrench) at the base origin: (f, n).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Linear part f.
    pub lin: Vector3<f64>,
    /// Moment n about the base origin.
    pub ang: Vector3<f64>,
}

impl Motion {
    /// The zero motion.
    pub fn zeros() -> Self {
        Self::default()
    }

    /// Motion cross product m₁ × m₂ = (ω₁ × v₂ + v₁ × ω₂, ω₁ × ω₂) (Featherstone 2.31).
    #[inline]
    pub fn cross(&self, m: &Motion) -> Motion {
        Motion {
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
            ang: self.ang.cross(&m.ang),
        }
    }

    /// Force cross product m ×* f = (ω × f, ω × n + v × f) (Featherstone 2.32).
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            lin: self.ang.cross(&f.lin),
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
        }
    }

    /// Power of a force on this motion: f·v + n·ω.
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.lin.dot(&f.lin) + self.ang.dot(&f.ang)
    }

    /// Scales the motion.
    #[inline]
    pub fn scale(&self, s: f64) -> Motion {
        Motion {
            lin: self.lin * s,
            ang: self.ang * s,
        }
    }

    /// `self + m`.
    #[inline]
    pub fn add(&self, m: &Motion) -> Motion {
        Motion {
            lin: self.lin + m.lin,
            ang: self.ang + m.ang,
        }
    }

    /// The 6-vector (v, ω).
    #[inline]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z,
        )
    }

    /// From the 6-vector (v, ω).
    #[inline]
    pub fn from_vector(x: &Vector6<f64>) -> Self {
        Self {
            lin: Vector3::new(x[0], x[1], x[2]),
            ang: Vector3::new(x[3], x[4], x[5]),
        }
    }

    /// The velocity of the body point at `p`: v + ω × p.
    #[inline]
    pub fn velocity_at(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.lin + self.ang.cross(p)
    }
}

impl Force {
    /// The zero force.
    pub fn zeros() -> Self {
        Self::default()
    }

    /// `self + f`.
    #[inline]
    pub fn add(&self, f: &Force) -> Force {
        Force {
            lin: self.lin + f.lin,
            ang: self.ang + f.ang,
        }
    }

    /// `self − f`.
    #[inline]
    pub fn sub(&self, f: &Force) -> Force {
        Force {
            lin: self.lin - f.lin,
            ang: self.ang - f.ang,
        }
    }

    /// The 6-vector (f, n).
    #[inline]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z,
        )
    }

    /// From the 6-vector (f, n).
    #[inline]
    pub fn from_vector(x: &Vector6<f64>) -> Self {
        Self {
            lin: Vector3::new(x[0], x[1], x[2]),
            ang: Vector3::new(x[3], x[4], x[5]),
        }
    }

    /// The pure force `f` applied at the point `p`: (f, p × f).
    #[inline]
    pub fn at_point(f: &Vector3<f64>, p: &Vector3<f64>) -> Self {
        Self {
            lin: *f,
            ang: p.cross(f),
        }
    }
}

/// The inertial parameters of a body in its own frame: mass m, centre of mass c and the
/// rotational inertia I_c about the centre of mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass m [kg].
    pub mass: f64,
    /// Centre of mass c [m], in the body frame.
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass [kg·m²], in the body frame.
    pub inertia_com: Matrix3<f64>,
}

impl Inertia {
    /// A massless body.
    pub fn zero() -> Self {
        Self {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia_com: Matrix3::zeros(),
        }
    }

    /// This inertia seen in the frame `X` maps from: mass, X c, R I_c Rᵀ.
    pub fn transformed(&self, x: &Pose) -> Inertia {
        Inertia {
            mass: self.mass,
            com: x.act(&self.com),
            inertia_com: x.rotation * self.inertia_com * x.rotation.transpose(),
        }
    }

    /// The sum of two inertias (parallel-axis theorem), the inertia of the rigid union.
    pub fn merged(&self, other: &Inertia) -> Inertia {
        let m = self.mass + other.mass;
        if m <= 0.0 {
            return Inertia {
                mass: 0.0,
                com: Vector3::zeros(),
                inertia_com: self.inertia_com + other.inertia_com,
            };
        }
        let c = (self.com * self.mass + other.com * other.mass) / m;
        let shift = |i: &Inertia| {
            let d = i.com - c;
            i.inertia_com + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * i.mass
        };
        Inertia {
            mass: m,
            com: c,
            inertia_com: shift(self) + shift(other),
        }
    }
}

/// A spatial inertia at the base origin, in base coordinates: mass m, first moment h = m c and
/// rotational inertia about the origin I_O = I_c + m([c]ᵀ[c]). Sums of these are composite inertias.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia {
    /// Mass m.
    pub mass: f64,
    /// First moment of mass h = m c.
    pub h: Vector3<f64>,
    /// Rotational inertia about the origin.
    pub inertia_o: Matrix3<f64>,
}

impl SpatialInertia {
    /// The zero inertia.
    pub fn zeros() -> Self {
        Self {
            mass: 0.0,
            h: Vector3::zeros(),
            inertia_o: Matrix3::zeros(),
        }
    }

    /// The body inertia `i` of a body at pose `x`, expressed at the base origin:
    /// c = R c_b + p, h = m c, I_O = R I_c Rᵀ + m ([c]ᵀ[c]) = R I_c Rᵀ + (cᵀh) 1 − h cᵀ.
    #[inline(always)]
    pub fn from_body(i: &Inertia, x: &Pose) -> Self {
        let c = x.act(&i.com);
        let r = &x.rotation;
        let ri = r * i.inertia_com;
        let h = c * i.mass;
        // m [c]ᵀ[c] = m (cᵀc I − c cᵀ)
        let cc = c.dot(&h);
        // The six distinct entries of the symmetric R I_c Rᵀ − h cᵀ + (cᵀh) 1, each once:
        // exactly symmetric, and a third fewer products than the full R I_c Rᵀ.
        let mut io = Matrix3::zeros();
        for a in 0..3 {
            for b in a..3 {
                let mut e =
                    ri[(a, 0)] * r[(b, 0)] + ri[(a, 1)] * r[(b, 1)] + ri[(a, 2)] * r[(b, 2)];
                e -= h[a] * c[b];
                if a == b {
                    e += cc;
                }
                io[(a, b)] = e;
                io[(b, a)] = e;
            }
        }
        Self {
            mass: i.mass,
            h,
            inertia_o: io,
        }
    }

    /// The momentum I v = (m v + ω × h, I_O ω + h × v).
    #[inline]
    pub fn apply(&self, m: &Motion) -> Force {
        Force {
            lin: m.lin * self.mass + m.ang.cross(&self.h),
            ang: self.inertia_o * m.ang + self.h.cross(&m.lin),
        }
    }

    /// `self += other`.
    #[inline]
    pub fn add_assign(&mut self, other: &SpatialInertia) {
        self.mass += other.mass;
        self.h += other.h;
        self.inertia_o += other.inertia_o;
    }

    /// Writes [`to_matrix`](Self::to_matrix) into `out` without a temporary.
    #[inline]
    pub fn write_matrix(&self, out: &mut Matrix6<f64>) {
        let (m, h, io) = (self.mass, &self.h, &self.inertia_o);
        // Column-major rows (v, ω): columns 0–2 act on v, 3–5 on ω.
        let cols: [[f64; 6]; 6] = [
            [m, 0.0, 0.0, 0.0, h.z, -h.y],
            [0.0, m, 0.0, -h.z, 0.0, h.x],
            [0.0, 0.0, m, h.y, -h.x, 0.0],
            [0.0, -h.z, h.y, io[(0, 0)], io[(1, 0)], io[(2, 0)]],
            [h.z, 0.0, -h.x, io[(0, 1)], io[(1, 1)], io[(2, 1)]],
            [-h.y, h.x, 0.0, io[(0, 2)], io[(1, 2)], io[(2, 2)]],
        ];
        for (dst, src) in out.as_mut_slice().chunks_exact_mut(6).zip(cols.iter()) {
            dst.copy_from_slice(src);
        }
    }

    /// The 6×6 matrix [[m I, −[h]×], [[h]×, I_O]] acting on (v, ω).
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let hx = skew(&self.h);
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia_o);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_matches_rodrigues_composition() {
        let rpy = [0.3, -0.7, 1.9];
        let r = axis_angle_to_matrix(&Vector3::z(), rpy[2])
            * axis_angle_to_matrix(&Vector3::y(), rpy[1])
            * axis_angle_to_matrix(&Vector3::x(), rpy[0]);
        assert!((rpy_to_matrix(rpy) - r).norm() < 1e-14);
    }

    #[test]
    fn rotation_vector_inverts_rodrigues_from_zero_to_pi() {
        let axis = Vector3::new(0.3, -0.5, 0.81).normalize();
        for theta in [
            0.0,
            1e-12,
            1e-6,
            0.3,
            2.0,
            2.7,
            3.0,
            3.1,
            std::f64::consts::PI - 1e-9,
        ] {
            let r = axis_angle_to_matrix(&axis, theta);
            let v = rotation_vector(&r);
            assert!(v.iter().all(|x| x.is_finite()));
            assert!((v - axis * theta).norm() < 1e-7, "θ = {theta}: {v}");
        }
        let v = rotation_vector(&axis_angle_to_matrix(&axis, std::f64::consts::PI));
        assert!((v.norm() - std::f64::consts::PI).abs() < 1e-12);
        assert!(v.normalize().dot(&axis).abs() > 1.0 - 1e-12);
    }

    #[test]
    fn spatial_inertia_matches_its_matrix() {
        let i = Inertia {
            mass: 2.5,
            com: Vector3::new(0.1, -0.2, 0.3),
            inertia_com: Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.2, -0.03, 0.02, -0.03, 0.25),
        };
        let x = Pose::from_xyz_rpy([0.4, 0.5, -0.6], [0.2, 0.3, -0.4]);
        let si = SpatialInertia::from_body(&i, &x);
        let m = Motion {
            lin: Vector3::new(0.3, -1.0, 2.0),
            ang: Vector3::new(-0.5, 0.7, 0.1),
        };
        let f = si.apply(&m).to_vector();
        let f2 = si.to_matrix() * m.to_vector();
        assert!((f - f2).norm() < 1e-13);
        let mut w = Matrix6::zeros();
        si.write_matrix(&mut w);
        assert_eq!(w, si.to_matrix());
        let mat = si.to_matrix();
        assert!((mat - mat.transpose()).norm() < 1e-14);
    }
}
