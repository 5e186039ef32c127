//! The linear span functionals the root loads and tip outputs are made of (force summation
//! over the assembled energy densities, see the module documentation of [`super`]), shared by
//! the exact hover stepping and the forward-flight response ([`crate::flight`]).

use crate::structure::fem::FeModel;
use nalgebra::DVector;
/// The linear functionals the outputs are made of, evaluated on one displacement shape.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Functionals {
    pub(crate) tip_w: f64,
    pub(crate) tip_theta: f64,
    /// ∫ m (w − eθ) dx: shear inertia.
    pub(crate) shear: f64,
    /// ∫ x m (w − eθ) dx: flap-moment inertia.
    pub(crate) moment: f64,
    /// ∫ m Ω² r (w − e cos β θ) dx: centrifugal flap moment.
    pub(crate) moment_cf: f64,
    /// ∫ [(I_cg + me²) θ − m e w] dx: torque inertia.
    pub(crate) torque: f64,
    /// ∫ [−ΔI Ω² cos 2β θ + m e Ω² r cos β w'] dx: centrifugal torque.
    pub(crate) torque_cf: f64,
    /// Tip lag deflection v(l) (0 without a lag field).
    pub(crate) tip_v: f64,
    /// ∫ m v_cg dx, m v_cg = m_vv v + m_vφ φ: in-plane inertia (and, times Ω², the in-plane
    /// component of the centrifugal force).
    pub(crate) inplane: f64,
    /// ∫ x m v_cg dx: lag-moment inertia.
    pub(crate) inplane_moment: f64,
    /// ∫ f_w dx and ∫ x f_w dx with the lateral centrifugal force out of plane
    /// f_w = −(k_ww w + k_wφ φ) (precone's softening; 0 for the paper's blade).
    pub(crate) shear_k: f64,
    pub(crate) moment_k: f64,
    /// The same in plane, f_v = −(k_vv v + k_vφ φ) = Ω² m v_cg.
    pub(crate) inplane_k: f64,
    pub(crate) inplane_k_moment: f64,
    /// ∫ cf v_cg dx: the axial centrifugal force (cf, per length) at the in-plane deflected
    /// centre of mass.
    pub(crate) lag_cf: f64,
}

impl Functionals {
    /// The functionals of displacement `u`, integrated with the energy densities the
    /// matrices were assembled from (so they hold for properties varying along the span):
    /// with `m_ww = m`, `m_wφ = −m e`, `m_φφ = I_cg + m e²`, `k_w1φ = −m e Ω² r cos β`,
    /// `k_φφ = ΔI Ω² cos 2β` for the paper's blade, the sums of the module documentation.
    pub(crate) fn of(fe: &FeModel, u: &DVector<f64>) -> Functionals {
        let c = &fe.config;
        let (tip_w, _, tip_theta) = fe.interpolate(u, c.length);
        let (tip_v, _) = fe.interpolate_lag(u, c.length);
        let lag = fe.mesh.has(crate::structure::fem::Field::Lag);
        let mut f = Functionals {
            tip_w,
            tip_theta,
            tip_v,
            ..Default::default()
        };
        for (e, dens) in fe.densities.iter().enumerate() {
            let xa = fe.mesh.nodes()[e];
            let h = fe.mesh.length_of(e);
            for &(xi, wt, ref d) in dens {
                let x = xa + xi * h;
                let dx = wt * h;
                let (w, wx, th) = fe.interpolate(u, x);
                // The CG's flap displacement times m: m (w − eθ).
                let mw = d.m_ww * w + d.m_wphi * th;
                f.shear += dx * mw;
                f.moment += dx * x * mw;
                f.moment_cf += dx * (d.cf * w + d.k_w1phi * th);
                f.torque += dx * (d.m_phiphi * th + d.m_wphi * w);
                f.torque_cf += dx * (-d.k_phiphi * th - d.k_w1phi * wx);
                let fw = -(d.k_ww * w + d.k_wphi * th);
                f.shear_k += dx * fw;
                f.moment_k += dx * x * fw;
                if lag {
                    let (v, vx) = fe.interpolate_lag(u, x);
                    let mv = d.m_vv * v + d.m_vphi * th;
                    f.inplane += dx * mv;
                    f.inplane_moment += dx * x * mv;
                    let fv = -(d.k_vv * v + d.k_vphi * th);
                    f.inplane_k += dx * fv;
                    f.inplane_k_moment += dx * x * fv;
                    // m v_cg with the CG offset as the axial force's point of action.
                    f.lag_cf += dx * d.cf * (v + d.m_vphi / d.m_vv * th);
                    f.torque += dx * d.m_vphi * v;
                    f.torque_cf += dx * (-d.k_vphi * v - d.k_v1phi * vx);
                }
            }
        }
        if let Some(t) = &fe.tip {
            // The tip mass at x = l: its centre of mass at (v, w + cφ), rotary inertias on
            // the slopes and the twist (docs/structure-formulation.md, tip mass).
            let l = c.length;
            let (_, wx, _) = fe.interpolate(u, l);
            let (v, vx) = fe.interpolate_lag(u, l);
            let wc = tip_w + t.offset * tip_theta;
            f.shear += t.mass * wc;
            f.moment += l * t.mass * wc + t.iyy_flap * wx;
            f.moment_cf += t.axial_cf * wc;
            f.shear_k += t.flap_cf * wc;
            f.moment_k += l * t.flap_cf * wc;
            f.torque += (t.izz_torsion + t.mass * t.offset * t.offset) * tip_theta
                + t.mass * t.offset * tip_w;
            f.torque_cf -= t.flap_cf * t.offset * wc + t.axial_cf * t.offset * wx;
            f.inplane += t.mass * v;
            f.inplane_moment += l * t.mass * v + (t.ixx_lag + t.mass * t.offset * t.offset) * vx;
            f.inplane_k += t.inplane_cf * v;
            f.inplane_k_moment += l * t.inplane_cf * v;
            f.lag_cf += t.axial_cf * v;
        }
        f
    }
}

/// The outputs' span functionals summed over shapes weighted by their coordinate, velocity
/// and acceleration (a mode's q, q̇, q̈, or a residual shape's cₖ, ċₖ, c̈ₖ).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Sums {
    pub(crate) tip_w: f64,
    pub(crate) tip_w_dot: f64,
    pub(crate) tip_theta: f64,
    pub(crate) tip_theta_dot: f64,
    pub(crate) shear: f64,
    pub(crate) moment: f64,
    pub(crate) moment_cf: f64,
    pub(crate) torque: f64,
    pub(crate) torque_cf: f64,
    pub(crate) tip_v: f64,
    pub(crate) tip_v_dot: f64,
    pub(crate) inplane_acc: f64,
    pub(crate) inplane_moment_acc: f64,
    pub(crate) shear_k: f64,
    pub(crate) moment_k: f64,
    pub(crate) inplane_k: f64,
    pub(crate) inplane_k_moment: f64,
    pub(crate) lag_cf: f64,
    /// ∫ m w_cg dx (the flap displacement's first mass moment), m·kg.
    pub(crate) mass_w: f64,
}

impl Sums {
    pub(crate) fn add(&mut self, f: &Functionals, q: f64, v: f64, acc: f64) {
        self.tip_w += f.tip_w * q;
        self.tip_w_dot += f.tip_w * v;
        self.tip_theta += f.tip_theta * q;
        self.tip_theta_dot += f.tip_theta * v;
        self.shear += f.shear * acc;
        self.moment += f.moment * acc;
        self.moment_cf += f.moment_cf * q;
        self.torque += f.torque * acc;
        self.torque_cf += f.torque_cf * q;
        self.tip_v += f.tip_v * q;
        self.tip_v_dot += f.tip_v * v;
        self.inplane_acc += f.inplane * acc;
        self.inplane_moment_acc += f.inplane_moment * acc;
        self.shear_k += f.shear_k * q;
        self.moment_k += f.moment_k * q;
        self.inplane_k += f.inplane_k * q;
        self.inplane_k_moment += f.inplane_k_moment * q;
        self.lag_cf += f.lag_cf * q;
        self.mass_w += f.shear * q;
    }
}
