//! The blade's modal response in forward flight: the kept modes driven by the strip loads
//! ([`super::strip`]) and the inertial loads of the hub's motion, integrated by Lawson's RK4
//! ([`crate::numeric::lawson_dp`]: Lawson's form of the Dormand–Prince 5(4) pair, its
//! embedded error estimate and sub-step control; [`stepping`]).
//!
//! **Equations.** With the mass-normalised modes φᵢ of the rotating blade (flap w, lag v,
//! twist θ; the clamped or hinged root of the finite-element model),
//!
//! ```text
//! q̈ᵢ + 2ζωᵢ q̇ᵢ + ωᵢ² qᵢ = ∫ (φ_wᵢ f_n + φ_vᵢ f_t + φ_θᵢ m) dx − c_ζ φ'_vᵢ(0) Σⱼ φ'_vⱼ(0) q̇ⱼ,
//! ```
//!
//! f_n, f_t, m the section loads of the strip theory at
//!
//! ```text
//! U_T = Ω r + V∞ sin ψ + (V + ω_h × r e_r)·e_t + v̇,   (V∞: the paper's gust, Eq. 23)
//! U_R = −(V + ω_h × r e_r)·e_r,
//! U_P = v_i + (V + ω_h × r e_r)·n + ẇ + w′ U_R,          (Johnson's u_P = λ + r β̇ + μ β cos ψ)
//! θ   = θ_base + θ₀ + θ_1c cos ψ + θ_1s sin ψ + θ_tw x/l [+ θ_elastic],
//! ```
//!
//! the elastic twist in θ when `aero.elastic_twist` is set (off by default, as in the paper:
//! with the paper's moment arm of 0.0555 m ahead of the elastic axis the aerodynamic
//! torsional stiffness arm·k·(ΩR)² ≈ 2.5 kN m/m exceeds the blade's GJ/l² ≈ 0.2 kN m/m many
//! times and the blade diverges in torsion — physics, not a fault of the stepping).
//!
//! plus the inertial load −m a of the section's acceleration beyond the rotating frame's own
//! centrifugal field (which the stiffness carries): with the total angular velocity
//! Ω n + ω_h and its rate Ω ω_h × n + ω̇_h, for a point at r e_r,
//!
//! ```text
//! a = a_h − g + r [ ω̇ × e_r + Ω (n × (ω_h × e_r) + ω_h × (n × e_r)) + ω_h × (ω_h × e_r) ],
//! ```
//!
//! the hub's translation, gravity, the angular acceleration, the gyroscopic (Coriolis of the
//! rotation with the hub's rate) and the hub rate's centripetal terms; and the Coriolis loads
//! of the blade's own velocities, −2 m ω × u̇ ([`super::gyroscopic`]). With precone β_p the
//! blade axis is a = cos β_p e_r + sin β_p n: the stations sit at cos β_p x from the shaft and
//! sin β_p x above the hub plane, the inertial loads act on a, e_t and the flap direction b,
//! the centrifugal force flattens the coned blade (its b part, Ω² sin β_p cos β_p ∫ m r_h),
//! and the air's velocity is resolved on the coned triad (U_P, U_R above on b and −a). Left
//! out (stated in docs/model.md §8): the elastic displacement in the hub-motion lever arms
//! and the quasi-static residual of the truncated modes.
//!
//! **Quadrature** (ours): the strip loads at three Gauss points per element ([`AERO_GAUSS`],
//! exact for the paper's hover load against the element shapes); the hub-motion inertia,
//! linear in r, integrated once at set-up on the structure's own quadrature points of its
//! energy densities ([`Inertia`]), so each load evaluation only sums a few products for it.
//!
//! **Root loads** by force summation, as in hover ([`crate::response`]): the integrated
//! section loads minus the modal inertial loads, with the centrifugal terms of the modes'
//! span functionals.

use super::frames::{Triad, mirror_axial, mirror_polar};
use super::gyroscopic::{Gyroscopic, Rates, RootTerms};
use super::inflow::glauert;
pub(crate) use super::non_finite::non_finite_message;
pub use super::setup::{FlightSetup, InflowModel};
use crate::model::{Input, Inputs};
use crate::numeric::lawson_dp::LawsonDp54;
use crate::response::{Functionals, ResponseError, Sums, natural_frequencies};
use crate::structure::fem::{FeModel, Field, Modes};
use nalgebra::{DVector, Vector3};

/// The fractions x/l of the stations whose angle of attack and inflow are outputs.
pub const PROBES: [f64; 5] = [0.1, 0.3, 0.5, 0.7, 0.9];

/// Largest azimuth swept by one sub-step, rad (ours: 5°, so that the 1/rev and 2/rev loads
/// are resolved before the error check refines further).
pub(crate) const MAX_AZIMUTH_STEP: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Most sub-steps of one communication step before the step is refused.
pub(crate) const MAX_SUBSTEPS: usize = 1 << 14;

/// One quadrature station of the span.
#[derive(Debug, Clone, Copy)]
struct Station {
    x: f64,
    dx: f64,
    r: f64,
    /// The distance r₀ + x cos β_p from the shaft and the height x sin β_p of the coned axis.
    rh: f64,
    z: f64,
}

/// The three-point Gauss–Legendre rule on [0, 1] of the aerodynamic stations: exact for the
/// paper's quadratic load against the cubic flap and quadratic twist shapes (degree ≤ 5), so
/// that hover integrates as exactly as the paper's own polynomials (ours).
const AERO_GAUSS: [(f64, f64); 3] = [
    (0.112_701_665_379_258_31, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// The hub-motion inertia, integrated once at set-up over the energy densities (and the tip
/// mass as a point at x = l): an acceleration a(r) = A + r B loads the modes and the root
/// with linear combinations of these (module documentation).
#[derive(Debug, Clone, Default)]
struct Inertia {
    /// Per mode: ∫ (m φ_w + m_wφ φ_θ) and ∫ r (…) (normal), ∫ (m_v φ_v + m_vφ φ_θ) and
    /// ∫ r (…) (in plane).
    p0: Vec<f64>,
    p1: Vec<f64>,
    t0: Vec<f64>,
    t1: Vec<f64>,
    /// Root loads: [∫ m, ∫ m r, ∫ m x, ∫ m x r] with m the normal mass, the in-plane mass,
    /// and [∫ m_wφ, ∫ m_wφ r], [∫ m_vφ, ∫ m_vφ r] of the torque.
    normal: [f64; 4],
    inplane: [f64; 4],
    torque_n: [f64; 2],
    torque_t: [f64; 2],
}

/// Shape values of every kept mode at one point: w, w′, θ, v, v′ (`5n`, in that order by
/// block).
#[derive(Debug, Clone)]
struct Shapes(Vec<f64>);

/// The modal state de-interleaved for the station loops (no allocation: the kept modes are
/// at most [`crate::model::variables::MAX_MODES`]).
struct Split {
    q: [f64; MAX_MODES],
    v: [f64; MAX_MODES],
}

impl Split {
    fn of(y: &[f64]) -> Split {
        let mut s = Split {
            q: [0.0; MAX_MODES],
            v: [0.0; MAX_MODES],
        };
        for (i, p) in y.chunks_exact(2).enumerate() {
            s.q[i] = p[0];
            s.v[i] = p[1];
        }
        s
    }
}

use crate::model::variables::MAX_MODES;

mod stepping;
pub(crate) use stepping::{control, failure};

/// Σᵢ aᵢ bᵢ in four partial sums.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    crate::numeric::dot(a, b)
}

/// The span integrals of the section loads that the root loads are made of.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Integrals {
    pub(crate) lift: f64,
    /// ∫ r F_n dr of the aerodynamic normal load about the hub centre (Pitt–Peters' forcing).
    pub(crate) lift_moment: f64,
    normal: f64,
    normal_moment: f64,
    inplane: f64,
    inplane_moment: f64,
    torque: f64,
    radial: f64,
    /// The Coriolis loads' part of the above (outputs only).
    coriolis: RootTerms,
}

/// The blade's outputs of the forward-flight response (the model completes `pitch`).
#[derive(Debug, Clone, Copy, Default)]
pub struct FlightOutputs {
    /// The outputs shared with the hover response.
    pub base: crate::response::Outputs,
    /// Radial root force, N (outward: the centrifugal force).
    pub root_radial: f64,
    /// Flap angle β (hinged: w′(0); clamped: w(l)/l), rad; lag angle likewise.
    pub flap_angle: f64,
    /// Lag angle ζ, rad, positive in the direction of rotation.
    pub lag_angle: f64,
    /// Angle of attack at [`PROBES`], rad.
    pub alpha: [f64; 5],
    /// Inflow ratio U_P/(ΩR) at [`PROBES`].
    pub inflow: [f64; 5],
    /// ∫ r F_n dr of the aerodynamic normal load about the hub centre, N m (Pitt–Peters'
    /// forcing; the trim's).
    pub lift_moment: f64,
    /// Precone β_p, rad: the root loads above are on the coned blade's triad (a, e_t, b).
    pub precone: f64,
}

/// The forward-flight modal model.
#[derive(Debug, Clone)]
pub struct FlightResponse {
    setup: FlightSetup,
    n: usize,
    w: Vec<f64>,
    stepper: LawsonDp54,
    /// The sub-step size the next communication step starts from (the last accepted
    /// sub-step's controller proposal; 0 before the first step), s.
    step_size: f64,
    /// Modal state, interleaved (q₀, q̇₀, q₁, q̇₁, …).
    y: Vec<f64>,
    stations: Vec<Station>,
    shapes: Vec<Shapes>,
    inertia: Inertia,
    gyro: Gyroscopic,
    /// (sin β_p, cos β_p).
    cone: (f64, f64),
    probes: Vec<(f64, Shapes)>,
    /// φ′_w(0), φ′_v(0) per mode when the root is hinged.
    root_slope: Option<Vec<f64>>,
    root_lag_slope: Option<Vec<f64>>,
    mode_out: Vec<Functionals>,
    root_offset: f64,
    length: f64,
    radius: f64,
    lag: bool,
    /// The centrifugal root tension ∫ m Ω² r dx (+ the tip mass's), N.
    tension: f64,
    inputs: Inputs,
    rates: Inputs,
    /// The largest local error estimate of the last step, relative to the state's norm.
    last_error: f64,
}

impl FlightResponse {
    /// Set up on the first `n_modes` of `modes` from the displacement `u0` at rest.
    pub fn new(
        fe: &FeModel,
        modes: &Modes,
        n_modes: usize,
        setup: FlightSetup,
        inputs: Inputs,
        u0: &DVector<f64>,
    ) -> Result<FlightResponse, ResponseError> {
        let n = n_modes.min(modes.shapes.ncols());
        let w = natural_frequencies(modes, n)?;
        let phis: Vec<DVector<f64>> = (0..n)
            .map(|i| modes.shapes.column(i).into_owned())
            .collect();
        let lag = fe.mesh.has(Field::Lag);
        let shapes_at = |x: f64| {
            let mut s = vec![0.0; 5 * n];
            for (i, phi) in phis.iter().enumerate() {
                let (wv, wx, th) = fe.interpolate(phi, x);
                s[i] = wv;
                s[n + i] = wx;
                s[2 * n + i] = th;
                if lag {
                    (s[3 * n + i], s[4 * n + i]) = fe.interpolate_lag(phi, x);
                }
            }
            Shapes(s)
        };
        let c = &fe.config;
        let (sb, cb) = setup.precone.sin_cos();
        let mut stations = Vec::new();
        let mut shapes = Vec::new();
        for e in 0..fe.mesh.n_elements() {
            let (xa, h) = (fe.mesh.nodes()[e], fe.mesh.length_of(e));
            for &(xi, wt) in &AERO_GAUSS {
                let x = xa + xi * h;
                stations.push(Station {
                    x,
                    dx: wt * h,
                    r: c.root_offset + x,
                    rh: c.root_offset + x * cb,
                    z: x * sb,
                });
                shapes.push(shapes_at(x));
            }
        }
        // The inertia on the structure's own quadrature (exact for its densities), the tip
        // mass a point at x = l with m_wφ = M c (its centre of mass at w + cθ).
        let mut inertia = Inertia {
            p0: vec![0.0; n],
            p1: vec![0.0; n],
            t0: vec![0.0; n],
            t1: vec![0.0; n],
            ..Default::default()
        };
        let mut tension = 0.0;
        let mut add = |x: f64, dx: f64, m: f64, m_wphi: f64, m_v: f64, m_vphi: f64, sh: &Shapes| {
            let r = c.root_offset + x;
            let ws = &sh.0;
            for i in 0..n {
                let pn = m * ws[i] + m_wphi * ws[2 * n + i];
                let pt = m_v * ws[3 * n + i] + m_vphi * ws[2 * n + i];
                inertia.p0[i] += dx * pn;
                inertia.p1[i] += dx * r * pn;
                inertia.t0[i] += dx * pt;
                inertia.t1[i] += dx * r * pt;
            }
            for (acc, mm) in [(&mut inertia.normal, m), (&mut inertia.inplane, m_v)] {
                acc[0] += dx * mm;
                acc[1] += dx * mm * r;
                acc[2] += dx * mm * x;
                acc[3] += dx * mm * x * r;
            }
            inertia.torque_n[0] += dx * m_wphi;
            inertia.torque_n[1] += dx * m_wphi * r;
            inertia.torque_t[0] += dx * m_vphi;
            inertia.torque_t[1] += dx * m_vphi * r;
        };
        for (e, dens) in fe.densities.iter().enumerate() {
            let (xa, h) = (fe.mesh.nodes()[e], fe.mesh.length_of(e));
            for &(xi, wt, ref d) in dens {
                let x = xa + xi * h;
                let (m_v, m_vphi) = if lag {
                    (d.m_vv, d.m_vphi)
                } else {
                    (d.m_ww, 0.0)
                };
                add(x, wt * h, d.m_ww, d.m_wphi, m_v, m_vphi, &shapes_at(x));
                tension += wt * h * d.cf;
            }
        }
        if let Some(t) = fe.tip {
            add(
                c.length,
                1.0,
                t.mass,
                t.mass * t.offset,
                t.mass,
                0.0,
                &shapes_at(c.length),
            );
            tension += t.axial_cf;
        }
        let slope_of = |dof: Option<usize>| dof.map(|d| phis.iter().map(|p| p[d]).collect());
        let (flap_dof, lag_dof) = fe.root_slope_dofs();
        let (root_slope, root_lag_slope) = (slope_of(flap_dof), slope_of(lag_dof));
        let mode_out = phis.iter().map(|p| Functionals::of(fe, p)).collect();
        let xs: Vec<f64> = stations.iter().map(|s| s.x).collect();
        let gyro = Gyroscopic::new(
            fe,
            n,
            lag,
            |x| {
                let s = shapes_at(x).0;
                (
                    s[..n].to_vec(),
                    s[2 * n..3 * n].to_vec(),
                    s[3 * n..4 * n].to_vec(),
                )
            },
            &xs,
        );
        let mq = &fe.mass * u0;
        let mut y = vec![0.0; 2 * n];
        for (i, phi) in phis.iter().enumerate() {
            y[2 * i] = phi.dot(&mq);
        }
        let probes = PROBES
            .iter()
            .map(|f| (f * c.length, shapes_at(f * c.length)))
            .collect();
        Ok(FlightResponse {
            stepper: LawsonDp54::new(w.clone(), setup.damping_ratio, 0),
            step_size: 0.0,
            setup,
            n,
            w,
            y,
            stations,
            shapes,
            inertia,
            gyro,
            cone: (sb, cb),
            probes,
            root_slope,
            root_lag_slope,
            mode_out,
            root_offset: c.root_offset,
            length: c.length,
            radius: c.root_offset + c.length,
            lag,
            tension,
            inputs,
            rates: Inputs::ZERO,
            last_error: 0.0,
        })
    }

    /// Number of kept modes.
    pub fn n_modes(&self) -> usize {
        self.n
    }

    /// Number of aerodynamic stations (the strip loads' quadrature points).
    pub fn n_stations(&self) -> usize {
        self.stations.len()
    }

    /// The modal state (qᵢ, q̇ᵢ).
    pub fn state(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.y.chunks_exact(2).map(|p| (p[0], p[1]))
    }

    /// Set the modal state (missing pairs left as they are).
    pub fn set_state(&mut self, pairs: impl IntoIterator<Item = (f64, f64)>) {
        for (slot, (q, v)) in self.y.chunks_exact_mut(2).zip(pairs) {
            slot[0] = q;
            slot[1] = v;
        }
    }

    /// The inputs and their rates over the next steps (from the current time on).
    pub fn set_inputs(&mut self, inputs: Inputs, rates: Inputs) {
        self.inputs = inputs;
        self.rates = rates;
    }

    /// The largest relative local error estimate of the last step (the embedded pair's).
    pub fn error_estimate(&self) -> f64 {
        self.last_error
    }

    /// The sub-step size the next step starts from, s (0: none yet; an FMU state's).
    pub fn step_size(&self) -> f64 {
        self.step_size
    }

    /// Restore the carried sub-step size (an FMU state).
    pub fn set_step_size(&mut self, h: f64) {
        self.step_size = h;
    }

    /// Restore the last step's error estimate (an FMU state).
    pub fn set_error_estimate(&mut self, e: f64) {
        self.last_error = e;
    }

    /// Turn the blade by `offset` rad in azimuth (ψ₀ += offset).
    pub(crate) fn shift_azimuth(&mut self, offset: f64) {
        self.setup.azimuth0 += offset;
    }

    /// The modal state, interleaved (q₀, q̇₀, q₁, q̇₁, …).
    pub(crate) fn y(&self) -> &[f64] {
        &self.y
    }

    /// Set the interleaved modal state.
    pub(crate) fn set_y(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
    }

    /// The kept modes' circular frequencies, rad/s.
    pub(crate) fn frequencies(&self) -> &[f64] {
        &self.w
    }

    /// What the response was set up with.
    pub(crate) fn setup(&self) -> &FlightSetup {
        &self.setup
    }

    /// The inputs and their rates.
    pub(crate) fn inputs_and_rates(&self) -> (Inputs, Inputs) {
        (self.inputs, self.rates)
    }

    /// R = root offset + length, m.
    pub(crate) fn radius(&self) -> f64 {
        self.radius
    }

    /// ψ at time t, rad (not wrapped).
    pub(crate) fn azimuth(&self, t: f64) -> f64 {
        self.setup.omega * t + self.setup.azimuth0
    }

    /// Modal forces `f` at (t, y), the inputs at `inputs`; the span integrals, and the probe
    /// values when asked, into `out`.
    pub(crate) fn forces(
        &self,
        t: f64,
        y: &[f64],
        inputs: &Inputs,
        f: &mut [f64],
        out: Option<(&mut Integrals, Option<&mut FlightOutputs>)>,
    ) {
        self.forces_with(t, y, inputs, f, out, true);
    }

    /// [`FlightResponse::forces`] with only the lift integrals ∫ F_n dr and ∫ r F_n dr into
    /// `ints` (Pitt–Peters' forcing, at every stage of a rotor's step): the same forces `f`,
    /// bit for bit, without the root-load sums (the Coriolis ones cost a pass over the modes
    /// per station).
    pub(crate) fn lift_forces(
        &self,
        t: f64,
        y: &[f64],
        inputs: &Inputs,
        f: &mut [f64],
        ints: &mut Integrals,
    ) {
        self.forces_with(t, y, inputs, f, Some((ints, None)), false);
    }

    fn forces_with(
        &self,
        t: f64,
        y: &[f64],
        inputs: &Inputs,
        f: &mut [f64],
        mut out: Option<(&mut Integrals, Option<&mut FlightOutputs>)>,
        root_loads: bool,
    ) {
        let s = &self.setup;
        let n = self.n;
        let psi = self.azimuth(t);
        let (sp, cp) = psi.sin_cos();
        let tr = Triad::at(sp, cp);
        let v3 = |i: Input| {
            let [a, b, c] = inputs.vec3(i);
            Vector3::new(a, b, c)
        };
        let (mut vel, mut rate, mut acc, mut ang, mut grav) = (
            v3(Input::HubVelocityX),
            v3(Input::HubRateX),
            v3(Input::HubAccelerationX),
            v3(Input::HubAngularAccelerationX),
            v3(Input::GravityX),
        );
        if s.clockwise {
            vel = mirror_polar(vel);
            acc = mirror_polar(acc);
            grav = mirror_polar(grav);
            rate = mirror_axial(rate);
            ang = mirror_axial(ang);
        }
        let om = s.omega;
        // The coned blade's triad: the axis a, e_t and the flap direction b.
        let (sb, cb) = self.cone;
        let axis = tr.er * cb + tr.n * sb;
        let flap_dir = tr.n * cb - tr.er * sb;
        let on_blade = |v: &Vector3<f64>| [v.dot(&axis), v.dot(&tr.et), v.dot(&flap_dir)];
        let [vr, vt, vn] = tr.to_rotating(&vel);
        let cvec = rate.cross(&tr.er);
        let [cr, ct, cn] = tr.to_rotating(&cvec);
        let [dr, dt, dn] = tr.to_rotating(&rate.cross(&tr.n));
        // Inertial acceleration of the axis point r₀ e_r + x a: a = A + r B (module
        // documentation), B = L(a) with L the rigid-body map below, A = a_h − g + r₀ (L(e_r) −
        // L(a)), and the centrifugal acceleration −Ω² (r₀ + x cos β_p) e_r of the coned axis
        // on the flap direction (its axial part is the tension).
        let a0 = acc - grav;
        let rate_total = rate.cross(&tr.n) * om + ang;
        let lmap = |u: &Vector3<f64>, nu: &Vector3<f64>| {
            let c = rate.cross(u);
            rate_total.cross(u) + (tr.n.cross(&c) + rate.cross(nu)) * om + rate.cross(&c)
        };
        let b = lmap(&axis, &tr.n.cross(&axis));
        let a0 = if sb != 0.0 {
            a0 + (lmap(&tr.er, &tr.et) - b) * self.root_offset
        } else {
            a0
        };
        let [a0r, a0t, mut a0n] = on_blade(&a0);
        let [br, bt, mut bn] = on_blade(&b);
        a0n += om * om * sb * self.root_offset * (1.0 - cb);
        bn += om * om * sb * cb;
        let w_all = rate + tr.n * om;
        let rates = Rates {
            a: w_all.dot(&axis),
            t: w_all.dot(&tr.et),
            b: w_all.dot(&flap_dir),
        };
        let vi_uniform = match s.inflow {
            InflowModel::Uniform { vh } => glauert(vh, (vel.x * vel.x + vel.y * vel.y).sqrt(), vn),
            InflowModel::External => 0.0,
        };
        let delta = inputs[Input::InflowDelta];
        // The paper's 1/rev gust of Eq. 23, V∞ sin ψ (kept as it is in hover).
        let gust = inputs[Input::VInf] * sp;
        let big_r = self.radius;
        let (nu0, nus, nuc) = (
            inputs[Input::Nu0],
            inputs[Input::NuSin],
            inputs[Input::NuCos],
        );
        // At the distance r from the shaft.
        let inflow_at = |r: f64| match s.inflow {
            InflowModel::Uniform { .. } => vi_uniform + delta,
            InflowModel::External => om * big_r * (nu0 + r / big_r * (nus * sp + nuc * cp)) + delta,
        };
        let theta0 = s.base_pitch
            + inputs[Input::Collective]
            + inputs[Input::CyclicCos] * cp
            + inputs[Input::CyclicSin] * sp;
        let split = Split::of(y);
        let (q, qd) = (&split.q[..n], &split.v[..n]);
        let dq = |a: &[f64]| dot(a, q);
        let dv = |a: &[f64]| dot(a, qd);
        // Kinematics of one point at distance rh from the shaft and height z: (U_T, U_P, θ)
        // and the slopes (w′, v′) from the shapes there; sr, sn the rigid section's velocity relative to the air on
        // e_r and n (the inflow down the shaft), turned onto the coned axis and flap direction.
        let section = |x: f64, rh: f64, z: f64, sh: &Shapes| {
            let ws = &sh.0;
            let wx = dq(&ws[n..2 * n]);
            let wd = dv(&ws[..n]);
            let th = if s.elastic_twist {
                dq(&ws[2 * n..3 * n])
            } else {
                0.0
            };
            let vd = if self.lag { dv(&ws[3 * n..4 * n]) } else { 0.0 };
            // On a coned blade the rotation carries the deflection u = w b + v e_t with the
            // transport velocity Ω n × u = −Ω w sin βp e_t − Ω v e_r (the velocity of the
            // deformed position in the rotating frame; ours on top of the undeflected
            // kinematics): −Ω w sin βp along e_t and Ω v sin βp along b, first order in the
            // deflection (its axial part −Ω v cos βp reaches U_P only through a product with
            // w′ and is left out). Zero without a cone.
            let (ut_transport, up_transport) = if sb != 0.0 {
                let w = dq(&ws[..n]);
                let v = if self.lag { dq(&ws[3 * n..4 * n]) } else { 0.0 };
                (-om * sb * w, om * sb * v)
            } else {
                (0.0, 0.0)
            };
            let sr = vr + rh * cr + z * dr;
            let sn = inflow_at(rh) + vn + rh * cn + z * dn;
            let ur = -(cb * sr + sb * sn);
            // The section's normal and chord turned by w′ and v′: the radial flow's parts
            // w′ U_R normal to it and v′ U_R along the chord.
            let vx = if self.lag { dq(&ws[4 * n..5 * n]) } else { 0.0 };
            let ut = om * rh + gust + vt + rh * ct + z * dt + vd + ut_transport + vx * ur;
            let up = cb * sn - sb * sr + wd + wx * ur + up_transport;
            let theta = theta0 + s.twist * x / self.length + th;
            (ut, up, theta, wx, vx)
        };
        // The inertial loads, from the set-up integrals (a = A + r B).
        let inr = &self.inertia;
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = -(a0n * inr.p0[i] + bn * inr.p1[i] + a0t * inr.t0[i] + bt * inr.t1[i]);
        }
        let mut ints = Integrals::default();
        let want = out.is_some();
        let root = want && root_loads;
        if self.lag {
            self.gyro.add_linear(rates, qd, f);
        }
        for (k, (st, sh)) in self.stations.iter().zip(&self.shapes).enumerate() {
            let (ut, up, theta, wx, vx) = section(st.x, st.rh, st.z, sh);
            let l = s.strip.loads(ut, up, theta, st.r, big_r);
            let ws = &sh.0;
            let (gn, gm, gt) = (st.dx * l.normal, st.dx * l.moment, st.dx * l.inplane);
            for i in 0..n {
                f[i] += ws[i] * gn + ws[2 * n + i] * gm;
            }
            if self.lag {
                for i in 0..n {
                    f[i] += ws[3 * n + i] * gt;
                }
            }
            if self.lag || root {
                let slopes = (&ws[n..2 * n], &ws[4 * n..5 * n]);
                self.gyro.add_station(
                    k,
                    st.dx,
                    rates,
                    slopes,
                    (q, qd),
                    self.lag.then_some(&mut *f),
                    root.then_some(&mut ints.coriolis),
                );
            }
            if want {
                ints.lift += gn;
                ints.lift_moment += st.r * gn;
            }
            if root {
                // The strip's load acts on the deflected section, whose normal and chord
                // directions are b − w′ a and e_t − v′ a to first order (a, b the coned axis and
                // flap direction): its axial part −(F_n w′ + F_t v′) dx, first order in the
                // deflection under the steady lift (the tilt of the thrust with the disc).
                ints.radial -= gn * wx + gt * vx;
                ints.normal_moment += st.x * gn;
                ints.inplane += gt;
                ints.inplane_moment += st.x * gt;
                ints.torque += gm;
            }
        }
        if root {
            let (nm, im) = (&inr.normal, &inr.inplane);
            ints.normal = ints.lift - (a0n * nm[0] + bn * nm[1]);
            ints.normal_moment -= a0n * nm[2] + bn * nm[3];
            ints.inplane -= a0t * im[0] + bt * im[1];
            ints.inplane_moment -= a0t * im[2] + bt * im[3];
            ints.torque -= a0n * inr.torque_n[0]
                + bn * inr.torque_n[1]
                + a0t * inr.torque_t[0]
                + bt * inr.torque_t[1];
            ints.radial -= a0r * nm[0] + br * nm[1];
            self.gyro.add_root_linear(rates, qd, &mut ints.coriolis);
            let c = ints.coriolis;
            ints.normal += c.normal;
            ints.normal_moment += c.normal_moment;
            ints.inplane += c.inplane;
            ints.inplane_moment += c.inplane_moment;
            ints.torque += c.torque;
            ints.radial += c.radial;
        }
        if let Some(sl) = &self.root_lag_slope
            && s.lag_damping != 0.0
        {
            let rate = dv(sl);
            for (fi, si) in f.iter_mut().zip(sl) {
                *fi -= s.lag_damping * si * rate;
            }
        }
        if let Some((ints_out, probes)) = out.as_mut() {
            **ints_out = ints;
            let Some(o) = probes else { return };
            for (k, (x, sh)) in self.probes.iter().enumerate() {
                let (ut, up, theta, ..) = section(*x, self.root_offset + x * cb, x * sb, sh);
                o.alpha[k] = s.strip.alpha(ut, up, theta);
                o.inflow[k] = if om * big_r > 0.0 {
                    up / (om * big_r)
                } else {
                    0.0
                };
            }
        }
    }

    /// Model Exchange: q̈ of the kept modes at time t (the current inputs held), into `out`
    /// (at least [`FlightResponse::n_modes`] long).
    pub fn accelerations(&self, t: f64, out: &mut [f64]) {
        let f = &mut out[..self.n];
        self.forces(t, &self.y, &self.inputs, f, None);
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.acceleration(i, *fi);
        }
    }

    /// q̈ᵢ = fᵢ − 2ζωᵢq̇ᵢ − ωᵢ²qᵢ: mode `i`'s acceleration under the modal force `force`.
    pub(crate) fn acceleration(&self, i: usize, force: f64) -> f64 {
        let (q, v) = (self.y[2 * i], self.y[2 * i + 1]);
        force - 2.0 * self.setup.damping_ratio * self.w[i] * v - self.w[i] * self.w[i] * q
    }

    /// The outputs at time `t` (inputs at their current values).
    pub fn outputs(&self, t: f64) -> FlightOutputs {
        let n = self.n;
        let mut f = vec![0.0; n];
        let mut ints = Integrals::default();
        let mut o = FlightOutputs::default();
        self.forces(
            t,
            &self.y,
            &self.inputs,
            &mut f,
            Some((&mut ints, Some(&mut o))),
        );
        let mut sums = Sums::default();
        for (i, &fi) in f.iter().enumerate() {
            let (q, v) = (self.y[2 * i], self.y[2 * i + 1]);
            sums.add(&self.mode_out[i], q, v, self.acceleration(i, fi));
        }
        let b = &mut o.base;
        b.tip_w = sums.tip_w;
        b.tip_w_dot = sums.tip_w_dot;
        b.tip_theta = sums.tip_theta;
        b.tip_theta_dot = sums.tip_theta_dot;
        b.tip_v = sums.tip_v;
        b.tip_v_dot = sums.tip_v_dot;
        b.root_shear = ints.normal - sums.shear + sums.shear_k;
        b.root_flap_moment = ints.normal_moment - sums.moment - sums.moment_cf + sums.moment_k;
        b.root_torque = ints.torque - sums.torque + sums.torque_cf;
        b.root_inplane_shear = ints.inplane - sums.inplane_acc + sums.inplane_k;
        b.root_lag_moment =
            ints.inplane_moment - sums.inplane_moment_acc + sums.inplane_k_moment - sums.lag_cf;
        b.aero_lift = ints.lift;
        o.lift_moment = ints.lift_moment;
        // The flap displacement w moves the coned blade's mass off the axis by −w sin βp
        // radially: its centrifugal force has the axial part −Ω² sin βp cos βp ∫ m w (the
        // flap direction's part, Ω² sin²βp ∫ m w, is the structure's softening in shear_k).
        let (sb, cb) = self.cone;
        let om = self.setup.omega;
        o.root_radial = self.tension + ints.radial - om * om * sb * cb * sums.mass_w;
        o.precone = self.setup.precone;
        let q: Vec<f64> = self.y.iter().step_by(2).copied().collect();
        let dot = |a: &[f64]| a.iter().zip(&q).map(|(x, y)| x * y).sum::<f64>();
        o.flap_angle = match &self.root_slope {
            Some(s) => dot(s),
            None => b.tip_w / self.length,
        };
        o.lag_angle = match &self.root_lag_slope {
            Some(s) => dot(s),
            None => b.tip_v / self.length,
        };
        o
    }
}
