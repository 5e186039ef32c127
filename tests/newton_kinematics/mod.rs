//! The kinematics and momenta of a rotor's blades written out from the model's modal state
//! and mode shapes, for the Newton's-law checks of `tests/hub_newton_components.rs` (its module
//! documentation says what is computed and why).

use nalgebra::{DVector, Vector3};
use rotorblade::model::Model;
use std::f64::consts::TAU;

pub type V3 = Vector3<f64>;

pub const MASS: f64 = 8.0;
pub const LENGTH: f64 = 4.5;
/// The section's flap and lag mass moments of inertia, kg m: equal, so that the propeller
/// moment ΔI Ω² is zero and the section's inertia is isotropic about the chord and the
/// thickness (the pitch does not enter its angular momentum).
pub const I_SECTION: f64 = 0.005;
pub const OMEGA: f64 = 40.0;
/// The fine step of the finite differences, s (Ωh = 0.002 rad: the rotor's harmonics are
/// differentiated to (Ωh)⁴/30 ≈ 5·10⁻¹³ of their part; the elastic blades' kept modes, below
/// 260 rad/s, to 10⁻⁹).
pub const H: f64 = 5e-5;
/// The chord of the air's cases, m.
pub const CHORD: f64 = 0.27;

/// Shape values of every kept mode at one point: (w, w′, θ, v, v′) per mode.
pub struct Point {
    pub x: f64,
    pub dx: f64,
    pub s: Vec<[f64; 5]>,
}

/// The test's quadrature of the span and the shapes there.
pub struct Span {
    pub r0: f64,
    /// Five Gauss points per element (the momentum, the air).
    pub pts: Vec<Point>,
    /// Three Gauss points per element (the model's documented rule for the air).
    pub pts3: Vec<Point>,
    /// Per element, three Gauss points (exact for the foreshortening's degree-4 integrand).
    pub elems: Vec<Vec<Point>>,
    /// Per point of `pts`: its element, and three Gauss points on [x_e, x].
    pub partial: Vec<(usize, Vec<Point>)>,
}

pub const G5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_095),
    (0.230_765_344_947_158, 0.239_314_335_249_683),
    (0.5, 0.284_444_444_444_444),
    (0.769_234_655_052_842, 0.239_314_335_249_683),
    (0.953_089_922_969_332, 0.118_463_442_528_095),
];
pub const G3: [(f64, f64); 3] = [
    (0.112_701_665_379_258, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_742, 5.0 / 18.0),
];

impl Span {
    pub fn new(m: &Model) -> Span {
        let fe = m.fe();
        let n = m.dynamics().n_modes();
        let phis: Vec<DVector<f64>> = (0..n)
            .map(|i| m.modes().shapes.column(i).into_owned())
            .collect();
        let point = |x: f64, dx: f64| Point {
            x,
            dx,
            s: phis
                .iter()
                .map(|p| {
                    let (w, wx, th) = fe.interpolate(p, x);
                    let (v, vx) = fe.interpolate_lag(p, x);
                    [w, wx, th, v, vx]
                })
                .collect(),
        };
        let nodes = fe.mesh.nodes().to_vec();
        let rule = |g: &[(f64, f64)], a: f64, b: f64| -> Vec<Point> {
            g.iter()
                .map(|&(xi, wt)| point(a + xi * (b - a), wt * (b - a)))
                .collect()
        };
        let (mut pts, mut pts3, mut elems, mut partial) = (vec![], vec![], vec![], vec![]);
        for e in 0..nodes.len() - 1 {
            let (a, b) = (nodes[e], nodes[e + 1]);
            for p in rule(&G5, a, b) {
                partial.push((e, rule(&G3, a, p.x)));
                pts.push(p);
            }
            pts3.extend(rule(&G3, a, b));
            elems.push(rule(&G3, a, b));
        }
        Span {
            r0: fe.config.root_offset,
            pts,
            pts3,
            elems,
            partial,
        }
    }
}

/// The deflection fields at one point from the modal state.
#[derive(Clone, Copy, Default)]
pub struct Fields {
    pub w: f64,
    pub wx: f64,
    pub th: f64,
    pub v: f64,
    pub vx: f64,
    pub wd: f64,
    pub wxd: f64,
    pub thd: f64,
    pub vd: f64,
    pub vxd: f64,
}

pub fn fields(p: &Point, y: &[(f64, f64)]) -> Fields {
    let mut f = Fields::default();
    for (s, &(q, qd)) in p.s.iter().zip(y) {
        f.w += s[0] * q;
        f.wx += s[1] * q;
        f.th += s[2] * q;
        f.v += s[3] * q;
        f.vx += s[4] * q;
        f.wd += s[0] * qd;
        f.wxd += s[1] * qd;
        f.thd += s[2] * qd;
        f.vd += s[3] * qd;
        f.vxd += s[4] * qd;
    }
    f
}

/// The rotating triad at ψ in hub components (docs/INTERFACE.md, "Frames and signs").
pub fn triad(psi: f64) -> (V3, V3, V3) {
    let (s, c) = psi.sin_cos();
    (
        V3::new(-c, s, 0.0),
        V3::new(s, c, 0.0),
        V3::new(0.0, 0.0, -1.0),
    )
}

/// The hub's motion and the air at one instant, hub components.
#[derive(Clone, Copy)]
pub struct Motion {
    /// The hub centre's inertial velocity, its angular velocity, gravity.
    pub vh: V3,
    pub wh: V3,
    pub g: V3,
    pub acc: V3,
    /// The air: the hub's airspeed, the uniform inflow (down), the pitch at the root
    /// (base + collective) and the cyclics, the twist; None under `aero.model = none`.
    pub air: Option<Air>,
}

#[derive(Clone, Copy)]
pub struct Air {
    pub vel: V3,
    pub vi: f64,
    pub pitch: f64,
    pub cyc: (f64, f64),
    pub twist: f64,
    pub rho: f64,
    pub a: f64,
    pub cd0: f64,
    pub arm: f64,
}

/// Which second-order parts of the kinematics are kept (all: the exact reference).
#[derive(Clone, Copy)]
pub struct Keep {
    pub foreshortening: bool,
    pub foreshortening_rate: bool,
    pub arms: bool,
    pub hub_rate_on_deflection: bool,
    pub rotary: bool,
    pub ext_at_deflection: bool,
}

pub const ALL: Keep = Keep {
    foreshortening: true,
    foreshortening_rate: true,
    arms: true,
    hub_rate_on_deflection: true,
    rotary: true,
    ext_at_deflection: true,
};

/// One blade's momenta and external loads, hub components.
#[derive(Clone, Copy, Default)]
pub struct Momenta {
    pub p: V3,
    /// About the root point O and about the hub centre.
    pub h_root: V3,
    pub h_centre: V3,
    pub f_ext: V3,
    pub m_ext_root: V3,
    pub m_ext_centre: V3,
    /// ∫ m |d| dx (d the deflection with the foreshortening), ∫ m |u_a| dx and
    /// ∫ m |u_a| (|v| + |w|) dx: the bounds' span integrals.
    pub defl: f64,
    pub dm: V3,
    pub fore: f64,
    pub fore_third: f64,
    /// What the model is documented to leave out, model − exact (docs/model.md §8, "What is
    /// left out"): the hub-motion loads act at the undeformed axis (so the hub rate's
    /// acceleration of the deflection, 2ω_h × (Ωn × d) + ω_h × (ω_h × d), is missing, and the
    /// hub's, gravity's and the air's loads have the lever arm x e_r, not x e_r + d): on the
    /// force, the moment about the root and about the hub centre.
    pub lo_f: V3,
    pub lo_mr: V3,
    pub lo_mc: V3,
    /// The second-order loads the model keeps, on the hub (the force, about the root, about
    /// the hub centre).
    pub k_f: V3,
    pub k_mr: V3,
    pub k_mc: V3,
    /// The largest slope |w′|, |v′| over the span (the next order's relative size).
    pub slope: f64,
}

impl std::ops::AddAssign for Momenta {
    fn add_assign(&mut self, o: Momenta) {
        self.p += o.p;
        self.h_root += o.h_root;
        self.h_centre += o.h_centre;
        self.f_ext += o.f_ext;
        self.m_ext_root += o.m_ext_root;
        self.m_ext_centre += o.m_ext_centre;
        self.defl += o.defl;
        self.dm += o.dm;
        self.fore += o.fore;
        self.fore_third += o.fore_third;
        self.lo_f += o.lo_f;
        self.lo_mr += o.lo_mr;
        self.lo_mc += o.lo_mc;
        self.k_f += o.k_f;
        self.k_mr += o.k_mr;
        self.k_mc += o.k_mc;
        self.slope = self.slope.max(o.slope);
    }
}

/// The strip loads of linear lift (docs/model.md §8, "Strip loads"): F_n up, F_t in the
/// direction of rotation, M nose-up, per unit span.
pub fn strip(air: &Air, ut: f64, up: f64, theta: f64) -> (f64, f64, f64) {
    let k = 0.5 * air.rho * CHORD * air.a;
    let fn_ = k * (theta * ut * ut.abs() - up * ut.abs());
    let ft = -k * (theta * up * ut.abs() - up * up * ut.signum())
        - 0.5 * air.rho * CHORD * air.cd0 * ut * ut.abs();
    (fn_, ft, air.arm * fn_)
}

/// The air's load on the blade at ψ from the kinematics at `pts` (per unit span on n, e_t,
/// the moment about e_r), integrated: (∫F_n, ∫F_t, ∫M, ∫x F_n, ∫x F_t, and the radial part of
/// the loads on the deflected sections −∫(F_n w′ + F_t v′)).
pub fn air_integrals(
    pts: &[Point],
    y: &[(f64, f64)],
    psi: f64,
    mo: &Motion,
    air: &Air,
    r0: f64,
) -> [f64; 6] {
    let (er, et, n) = triad(psi);
    let om = OMEGA;
    let mut out = [0.0; 6];
    for p in pts {
        let f = fields(p, y);
        let r = r0 + p.x;
        let rel = air.vel + mo.wh.cross(&(er * r));
        let ur = -rel.dot(&er);
        // The chord turned by the lag slope takes the radial flow's part v′ U_R.
        let ut = om * r + rel.dot(&et) + f.vd + f.vx * ur;
        let upv = air.vi + rel.dot(&n) + f.wd + f.wx * ur;
        let theta =
            air.pitch + air.cyc.0 * psi.cos() + air.cyc.1 * psi.sin() + air.twist * p.x / LENGTH;
        let (fn_, ft, mm) = strip(air, ut, upv, theta);
        out[0] += p.dx * fn_;
        out[1] += p.dx * ft;
        out[2] += p.dx * mm;
        out[3] += p.dx * p.x * fn_;
        out[4] += p.dx * p.x * ft;
        out[5] -= p.dx * (fn_ * f.wx + ft * f.vx);
    }
    out
}

/// One blade at azimuth ψ with modal state `y`: its momenta and the external loads on it.
pub fn blade(span: &Span, y: &[(f64, f64)], psi: f64, mo: &Motion, keep: Keep) -> Momenta {
    let (er, et, n) = triad(psi);
    let om = OMEGA;
    let w_frame = n * om + mo.wh;
    let r0 = span.r0;
    // The foreshortening's span integrals element by element, then within each element.
    let g = |pts: &[Point]| {
        pts.iter().fold((0.0, 0.0), |(a, b), p| {
            let f = fields(p, y);
            (
                a + p.dx * (f.wx * f.wx + f.vx * f.vx),
                b + p.dx * 2.0 * (f.wx * f.wxd + f.vx * f.vxd),
            )
        })
    };
    let whole: Vec<(f64, f64)> = span.elems.iter().map(|e| g(e)).collect();
    let mut out = Momenta::default();
    for (p, (e, part)) in span.pts.iter().zip(&span.partial) {
        let f = fields(p, y);
        let (mut ua, mut uad) = g(part);
        for wh in &whole[..*e] {
            ua += wh.0;
            uad += wh.1;
        }
        let uad_exact = -0.5 * uad;
        let ua = if keep.foreshortening { -0.5 * ua } else { 0.0 };
        let uad = if keep.foreshortening_rate {
            -0.5 * uad
        } else {
            0.0
        };
        let d = er * ua + et * f.v + n * f.w;
        let dd = er * uad + et * f.vd + n * f.wd;
        let rho0 = er * p.x;
        let root = er * r0;
        let v_rigid = mo.vh + w_frame.cross(&(root + rho0));
        let turn = if keep.hub_rate_on_deflection {
            w_frame
        } else {
            n * om
        };
        let v1 = turn.cross(&d) + dd;
        let v = v_rigid + v1;
        let m = MASS * p.dx;
        out.p += v * m;
        out.defl += m * d.norm();
        out.dm += d * m;
        out.fore += m * ua.abs();
        out.fore_third += m * ua.abs() * (f.v.abs() + f.w.abs());
        let spin = n * om;
        let da = mo.wh.cross(&spin.cross(&d)) * 2.0 + mo.wh.cross(&mo.wh.cross(&d));
        let p0 = root + rho0;
        let a_field = mo.acc + mo.wh.cross(&spin.cross(&p0)) * 2.0 + mo.wh.cross(&mo.wh.cross(&p0));
        let lever = d.cross(&(a_field - mo.g)) * m;
        out.lo_f += da * m;
        // The twist's angular momentum I_p θ̇ e_r turns with the frame: its gyroscopic moment
        // −I_p θ̇ ω × e_r is the rotary inertia's gyroscopic term the model leaves out.
        let gyro = w_frame.cross(&er) * (2.0 * I_SECTION * f.thd * p.dx);
        out.lo_mr += rho0.cross(&da) * m + lever + gyro;
        out.lo_mc += p0.cross(&da) * m + lever + gyro;
        // The second-order Coriolis loads the model keeps (its gyroscopic loads, docs/model.md
        // §8): −2m ω × u̇_a e_r of the foreshortening's rate at x e_r, and the axial part of
        // −2m ω × (v̇ e_t + ẇ n) at the deflection v e_t + w n.
        let f_fore = -w_frame.cross(&(er * uad_exact)) * (2.0 * m);
        let f_axial = er * (-w_frame.cross(&(et * f.vd + n * f.wd)) * (2.0 * m)).dot(&er);
        let lateral = et * f.v + n * f.w;
        let kept = rho0.cross(&f_fore) + lateral.cross(&f_axial);
        out.k_f += f_fore;
        out.k_mr += kept;
        out.k_mc += root.cross(&f_fore) + kept;
        out.slope = out.slope.max(f.wx.abs()).max(f.vx.abs());
        let arm_v = if keep.arms {
            (rho0 + d).cross(&v)
        } else {
            rho0.cross(&v) + d.cross(&v_rigid)
        };
        // The section's own rotation: the twist rate about the axis, the slope rates, the
        // frame's rate; J = I_f (1 + a′a′) about the deflected axis a′ (I_f = I_l, I_p = 2 I_f).
        let hs = if keep.rotary {
            let a = (er + et * f.vx + n * f.wx).normalize();
            let ws = w_frame + a * f.thd + n * f.vxd - et * f.wxd;
            (ws + a * ws.dot(&a)) * I_SECTION
        } else {
            er * (2.0 * I_SECTION * f.thd)
        };
        out.h_root += arm_v * m + hs * p.dx;
        out.h_centre += root.cross(&v) * m + arm_v * m + hs * p.dx;
        let at = if keep.ext_at_deflection {
            rho0 + d
        } else {
            rho0
        };
        let fg = mo.g * m;
        out.f_ext += fg;
        out.m_ext_root += at.cross(&fg);
        out.m_ext_centre += (root + at).cross(&fg);
        if let Some(air) = &mo.air {
            let r = r0 + p.x;
            let rel = air.vel + mo.wh.cross(&(er * r));
            let ur = -rel.dot(&er);
            let ut = om * r + rel.dot(&et) + f.vd + f.vx * ur;
            let upv = air.vi + rel.dot(&n) + f.wd + f.wx * ur;
            let theta = air.pitch
                + air.cyc.0 * psi.cos()
                + air.cyc.1 * psi.sin()
                + air.twist * p.x / LENGTH;
            let (fn_, ft, mm) = strip(air, ut, upv, theta);
            // On the deflected section: its normal and chord turned by w′ and v′ (first order,
            // under the steady lift).
            let fa = (n * fn_ + et * ft - er * (fn_ * f.wx + ft * f.vx)) * p.dx;
            out.f_ext += fa;
            out.m_ext_root += at.cross(&fa) + er * (mm * p.dx);
            out.m_ext_centre += (root + at).cross(&fa) + er * (mm * p.dx);
            out.lo_mr -= d.cross(&fa);
            out.lo_mc -= d.cross(&fa);
        }
    }
    out
}

/// Every blade's momenta at the model's current time (blade k at ψ + 2π(k−1)/N), with their
/// azimuths.
pub fn rotor(m: &Model, span: &Span, mo: &Motion, keep: Keep) -> Vec<(f64, Momenta)> {
    let st = m.dynamic_state();
    let nb = st.pairs.len();
    let psi = OMEGA * m.time() + m.params().azimuth;
    st.pairs
        .iter()
        .enumerate()
        .map(|(k, y)| {
            let pk = psi + TAU * k as f64 / nb as f64;
            (pk, blade(span, y, pk, mo, keep))
        })
        .collect()
}

/// Fourth-order central difference of `f` over the nine samples k = −4..4 at spacing
/// `H` (index k + 4): D₄(h) (error h⁴ f⁽⁵⁾/30) and D₄(2h) (sixteen times that).
pub fn d4(f: &[V3; 9]) -> (V3, V3) {
    let d1 = (-f[6] + f[5] * 8.0 - f[3] * 8.0 + f[2]) / (12.0 * H);
    let d2 = (-f[8] + f[6] * 8.0 - f[2] * 8.0 + f[0]) / (24.0 * H);
    (d1, d2)
}

pub fn pick(s: &[Momenta; 9], f: fn(&Momenta) -> V3) -> [V3; 9] {
    std::array::from_fn(|k| f(&s[k]))
}

/// A blade's root force and moment (on e_r, e_t, n at ψ) from its nine snapshots, by D₄(h)
/// and by D₄(2h).
pub fn newton_root(b: &[Momenta; 9], psi: f64, r0: f64, mo: &Motion) -> [[f64; 6]; 2] {
    let (er, et, n) = triad(psi);
    let v_root = mo.vh + (n * OMEGA + mo.wh).cross(&(er * r0));
    let b0 = &b[4];
    let (pd, hd) = (d4(&pick(b, |m| m.p)), d4(&pick(b, |m| m.h_root)));
    let on = |v: V3| [v.dot(&er), v.dot(&et), v.dot(&n)];
    let mut out = [[0.0; 6]; 2];
    for (o, (p, h)) in out.iter_mut().zip([(pd.0, hd.0), (pd.1, hd.1)]) {
        let f = b0.f_ext - (p + mo.wh.cross(&b0.p));
        let m = b0.m_ext_root - (h + mo.wh.cross(&b0.h_root) + v_root.cross(&b0.p));
        o[..3].copy_from_slice(&on(f));
        o[3..].copy_from_slice(&on(m));
    }
    out
}

/// The hub force and moment (hub axes, about the hub centre) from the rotor's nine summed
/// snapshots, by D₄(h) and by D₄(2h).
pub fn newton_hub(r: &[Momenta; 9], mo: &Motion) -> [[f64; 6]; 2] {
    let r0 = &r[4];
    let (pd, hd) = (d4(&pick(r, |m| m.p)), d4(&pick(r, |m| m.h_centre)));
    let mut out = [[0.0; 6]; 2];
    for (o, (p, h)) in out.iter_mut().zip([(pd.0, hd.0), (pd.1, hd.1)]) {
        let f = r0.f_ext - (p + mo.wh.cross(&r0.p));
        let m = r0.m_ext_centre - (h + mo.wh.cross(&r0.h_centre) + mo.vh.cross(&r0.p));
        o[..3].copy_from_slice(&[f.x, f.y, f.z]);
        o[3..].copy_from_slice(&[m.x, m.y, m.z]);
    }
    out
}

/// The twelve Newton values (blade 1's root force and moment, the hub force and moment) from
/// the nine snapshots of every blade: by D₄(h), by D₄(2h), and each blade's radial root force
/// by D₄(h).
// The parallel arrays of the twelve components are indexed together.
#[allow(clippy::needless_range_loop)]
pub fn newton(
    snaps: &[Vec<(f64, Momenta)>; 9],
    r0: f64,
    mo: &Motion,
) -> ([f64; 12], [f64; 12], Vec<f64>) {
    let nb = snaps[0].len();
    let mut total = [Momenta::default(); 9];
    let mut radial = Vec::new();
    let mut root = [[0.0; 6]; 2];
    for kb in 0..nb {
        let b: [Momenta; 9] = std::array::from_fn(|k| snaps[k][kb].1);
        let v = newton_root(&b, snaps[4][kb].0, r0, mo);
        radial.push(v[0][0]);
        if kb == 0 {
            root = v;
        }
        for k in 0..9 {
            total[k] += b[k];
        }
    }
    let hub = newton_hub(&total, mo);
    let join = |a: [f64; 6], b: [f64; 6]| -> [f64; 12] {
        std::array::from_fn(|k| if k < 6 { a[k] } else { b[k - 6] })
    };
    (join(root[0], hub[0]), join(root[1], hub[1]), radial)
}

/// What the model leaves out by its documented approximations ([`Momenta::lo_f`]), model −
/// exact, in the twelve values' layout, from the snapshot at the sample time.
pub fn left_out(snap: &[(f64, Momenta)]) -> [f64; 12] {
    let (er, et, n) = triad(snap[0].0);
    let b = &snap[0].1;
    let on = |v: V3| [v.dot(&er), v.dot(&et), v.dot(&n)];
    let (mut f, mut m) = (V3::zeros(), V3::zeros());
    for (_, x) in snap {
        f += x.lo_f;
        m += x.lo_mc;
    }
    let mut out = [0.0; 12];
    out[..3].copy_from_slice(&on(b.lo_f));
    out[3..6].copy_from_slice(&on(b.lo_mr));
    out[6..9].copy_from_slice(&[f.x, f.y, f.z]);
    out[9..].copy_from_slice(&[m.x, m.y, m.z]);
    out
}

/// The second-order loads the model keeps ([`Momenta::k_f`]), in the twelve values' layout.
pub fn kept(snap: &[(f64, Momenta)]) -> [f64; 12] {
    let (er, et, n) = triad(snap[0].0);
    let b = &snap[0].1;
    let on = |v: V3| [v.dot(&er), v.dot(&et), v.dot(&n)];
    let (mut f, mut m) = (V3::zeros(), V3::zeros());
    for (_, x) in snap {
        f += x.k_f;
        m += x.k_mc;
    }
    let mut out = [0.0; 12];
    out[..3].copy_from_slice(&on(b.k_f));
    out[3..6].copy_from_slice(&on(b.k_mr));
    out[6..9].copy_from_slice(&[f.x, f.y, f.z]);
    out[9..].copy_from_slice(&[m.x, m.y, m.z]);
    out
}
