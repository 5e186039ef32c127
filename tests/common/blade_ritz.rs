//! A second, independent solution of the rotating blade's free vibration, written for the tests:
//! the quadratic functional of `docs/structure-formulation.md` (BModes v3.00's linear problem:
//! axial, lag, flap and torsion fields, tension, lag softening, CG and tension-centre couplings,
//! propeller moment, tip mass) solved by the Rayleigh–Ritz method.
//!
//! Method (ours): the trial functions are polynomials of high degree `p` on each *property
//! interval* (the spans between the points where a property has a kink or a jump), a
//! hierarchical p-version basis in the sense of Szabó & Babuška (*Finite Element Analysis*,
//! 1991, ch. 3): on an interval mapped to s ∈ [−1, 1], the bending fields v, w use the four cubic
//! Hermite end functions (value and slope shared with the neighbours: C¹) and the bubbles
//! J_k(s) = ∫∫ P_k, k = 2…p−2, which vanish with their slope at both ends; the torsion and axial
//! fields use the two linear end functions (C⁰) and the bubbles I_k(s) = ∫ P_k = (P_{k+1} −
//! P_{k−1})/(2k+1), k = 1…p−1 (P_k Legendre). With no interior break this is a single global
//! Legendre basis on the whole blade. The intervals are the property pieces, not a mesh, and the
//! space is refined by raising `p`, never by cutting them, so it converges exponentially on each
//! smooth piece (unlike a mesh of fixed cubic elements, whose error falls as h⁴). Integrals use
//! Gauss–Legendre quadrature on each interval, so a kink or jump at a break costs no accuracy. The tension T(x) = Ω² cos βp ∫ₓᴸ m (r0 + ξ cos βp) dξ
//! is integrated by nested Gauss quadrature. The generalised eigenproblem K q = ω² M q (both
//! dense symmetric) is solved as M q = ω⁻² K q with the Cholesky factor of the Jacobi-scaled K
//! and nalgebra's symmetric eigen-decomposition, so that the lowest frequencies keep full
//! relative precision next to the very stiff axial modes (M is factored instead if K is not
//! positive definite).
//!
//! Beyond BModes (both off by default, so that the defaults are BModes' functional): `precone`
//! makes the tension that of a blade coned at its root and adds −½Ω² sin²βp ∫ m (w + e_g cos θ φ)² (the structure
//! draft's precone terms), and `tip_mass_in_tension` adds M_tip·Ω² cos βp (r0 + L cos βp) to T and
//! the tip mass's own centrifugal terms: F_t c w'_t φ_t (its force at its offset centre of
//! mass) and the softening −½Ω² M v_t² − ½Ω² sin²βp M (w_t + c φ_t)².

use std::f64::consts::TAU;

use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Section properties at one spanwise point (SI). The inertias are about the reference axis and
/// already turned to the structural axes (see the doc's table), so the torsional inertia is
/// `flap_inertia + edge_inertia` and the propeller moment uses their difference.
#[derive(Clone, Copy, Debug, Default)]
pub struct Section {
    pub mass: f64,
    pub flap_inertia: f64,
    pub edge_inertia: f64,
    pub ei_flap: f64,
    pub ei_edge: f64,
    pub gj: f64,
    pub ea: f64,
    /// CG at `cg_offset`·ĉ from the reference axis.
    pub cg_offset: f64,
    /// Tension centre at `tension_offset`·ĉ (BModes: tc_offst − sc_offst).
    pub tension_offset: f64,
    /// Structural twist (rad), added to the pitch: θ = pitch + twist.
    pub twist: f64,
}

/// A point mass at the tip with its rotary inertias (the doc's T_tip; products of inertia zero).
#[derive(Clone, Copy, Debug, Default)]
pub struct TipMass {
    pub mass: f64,
    /// Chordwise offset c along the unpitched lag axis.
    pub offset: f64,
    /// Spanwise offset a beyond the tip.
    pub axial_offset: f64,
    pub lag_inertia: f64,
    pub flap_inertia: f64,
    pub torsion_inertia: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    Flap,
    Lag,
    Torsion,
    Axial,
}

/// Which fields are active (an inactive field is held at zero).
#[derive(Clone, Copy, Debug)]
pub struct Fields {
    pub flap: bool,
    pub lag: bool,
    pub torsion: bool,
    pub axial: bool,
}

impl Fields {
    pub const ALL: Fields = Fields {
        flap: true,
        lag: true,
        torsion: true,
        axial: true,
    };
    pub const BENDING_TORSION: Fields = Fields {
        flap: true,
        lag: true,
        torsion: true,
        axial: false,
    };
    pub const FLAP: Fields = Fields {
        flap: true,
        lag: false,
        torsion: false,
        axial: false,
    };
}

/// The blade as the Ritz solver sees it.
pub struct Blade<'a> {
    /// Flexible length L (m).
    pub length: f64,
    /// r0: distance of the root from the rotation axis (m).
    pub hub_radius: f64,
    /// Ω (rad/s).
    pub omega: f64,
    /// Blade pitch (rad), added to the structural twist.
    pub pitch: f64,
    /// βp (rad); BModes ignores precone, so 0 reproduces it.
    pub precone: f64,
    pub tip: TipMass,
    /// Add the tip mass's centrifugal force to the tension (BModes does not).
    pub tip_mass_in_tension: bool,
    /// x ↦ section, x ∈ (0, L) from the root.
    pub section: &'a dyn Fn(f64) -> Section,
    /// Interior points (0 < x < L) where a property has a kink or a jump.
    pub breaks: Vec<f64>,
    pub fields: Fields,
}

/// One mode: frequency (Hz) and its kinetic-energy shares (flap, lag, torsion, axial).
#[derive(Clone, Debug)]
pub struct Mode {
    pub frequency: f64,
    pub shares: [f64; 4],
}

impl Mode {
    /// The field with the largest share of the kinetic energy.
    pub fn field(&self) -> Field {
        let fields = [Field::Flap, Field::Lag, Field::Torsion, Field::Axial];
        let (i, _) =
            self.shares.iter().enumerate().fold(
                (0, -1.0),
                |best, (i, &s)| if s > best.1 { (i, s) } else { best },
            );
        fields[i]
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from the Tricomi guesses).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 1..=n {
        let mut s = (std::f64::consts::PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre_with_derivative(n, s);
            dp = d;
            let step = p / d;
            s -= step;
            if step.abs() < 1e-16 {
                break;
            }
        }
        let (_, d) = legendre_with_derivative(n, s);
        dp = if d != 0.0 { d } else { dp };
        out.push((s, 2.0 / ((1.0 - s * s) * dp * dp)));
    }
    out
}

fn legendre_with_derivative(n: usize, s: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, s);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * s * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    (p1, n as f64 * (s * p1 - p0) / (s * s - 1.0))
}

/// P_0..=P_n at s.
fn legendre_all(n: usize, s: f64) -> Vec<f64> {
    let mut p = vec![0.0; n + 1];
    p[0] = 1.0;
    if n >= 1 {
        p[1] = s;
    }
    for k in 2..=n {
        p[k] = ((2 * k - 1) as f64 * s * p[k - 1] - (k - 1) as f64 * p[k - 2]) / k as f64;
    }
    p
}

/// One trial function's value and x-derivatives at a point, with its global index.
#[derive(Clone, Copy)]
struct Shape {
    index: usize,
    value: f64,
    d1: f64,
    d2: f64,
}

/// Global numbering of one field's trial functions.
struct Space {
    c1: bool,
    degree: usize,
    /// Per node 1..=n: the value index (and the slope index for a C¹ field).
    nodes: Vec<(usize, usize)>,
    /// Per interval: the first bubble index.
    bubbles: Vec<usize>,
}

impl Space {
    fn new(c1: bool, degree: usize, intervals: usize, next: &mut usize) -> Space {
        let bubbles_per = if c1 { degree - 3 } else { degree - 1 };
        let mut nodes = Vec::with_capacity(intervals);
        for _ in 0..intervals {
            let v = *next;
            *next += 1;
            let s = if c1 {
                *next += 1;
                v + 1
            } else {
                usize::MAX
            };
            nodes.push((v, s));
        }
        let mut bubbles = Vec::with_capacity(intervals);
        for _ in 0..intervals {
            bubbles.push(*next);
            *next += bubbles_per;
        }
        Space {
            c1,
            degree,
            nodes,
            bubbles,
        }
    }

    /// The trial functions living on interval `j` (length h) at local s, x-derivatives.
    fn shapes(&self, j: usize, h: f64, s: f64, p: &[f64], out: &mut Vec<Shape>) {
        out.clear();
        let ds = 2.0 / h;
        let left = if j == 0 {
            None
        } else {
            Some(self.nodes[j - 1])
        };
        let right = self.nodes[j];
        // I_k = (P_{k+1} − P_{k−1})/(2k+1) (k ≥ 1); J_k = (I_{k+1} − I_{k−1})/(2k+1) (k ≥ 2).
        let int_p = |k: usize| (p[k + 1] - p[k - 1]) / (2 * k + 1) as f64;
        if self.c1 {
            let s2 = s * s;
            let s3 = s2 * s;
            let hermite = [
                ((2.0 - 3.0 * s + s3) / 4.0, (-3.0 + 3.0 * s2) / 4.0, 1.5 * s),
                (
                    (1.0 - s - s2 + s3) / 4.0,
                    (-1.0 - 2.0 * s + 3.0 * s2) / 4.0,
                    (-2.0 + 6.0 * s) / 4.0,
                ),
                ((2.0 + 3.0 * s - s3) / 4.0, (3.0 - 3.0 * s2) / 4.0, -1.5 * s),
                (
                    (-1.0 - s + s2 + s3) / 4.0,
                    (-1.0 + 2.0 * s + 3.0 * s2) / 4.0,
                    (2.0 + 6.0 * s) / 4.0,
                ),
            ];
            let mut push = |index: usize, (f, f1, f2): (f64, f64, f64), scale: f64| {
                out.push(Shape {
                    index,
                    value: scale * f,
                    d1: scale * f1 * ds,
                    d2: scale * f2 * ds * ds,
                });
            };
            if let Some((v, sl)) = left {
                push(v, hermite[0], 1.0);
                push(sl, hermite[1], h / 2.0);
            }
            push(right.0, hermite[2], 1.0);
            push(right.1, hermite[3], h / 2.0);
            for (b, k) in (2..=self.degree - 2).enumerate() {
                let value = (int_p(k + 1) - int_p(k - 1)) / (2 * k + 1) as f64;
                out.push(Shape {
                    index: self.bubbles[j] + b,
                    value,
                    d1: int_p(k) * ds,
                    d2: p[k] * ds * ds,
                });
            }
        } else {
            if let Some((v, _)) = left {
                out.push(Shape {
                    index: v,
                    value: (1.0 - s) / 2.0,
                    d1: -0.5 * ds,
                    d2: 0.0,
                });
            }
            out.push(Shape {
                index: right.0,
                value: (1.0 + s) / 2.0,
                d1: 0.5 * ds,
                d2: 0.0,
            });
            for (b, k) in (1..self.degree).enumerate() {
                out.push(Shape {
                    index: self.bubbles[j] + b,
                    value: int_p(k),
                    d1: p[k] * ds,
                    d2: 0.0,
                });
            }
        }
    }
}

fn add_outer(
    a: &mut DMatrix<f64>,
    coef: f64,
    x: &[Shape],
    fx: fn(&Shape) -> f64,
    y: &[Shape],
    fy: fn(&Shape) -> f64,
    symmetric_pair: bool,
) {
    if coef == 0.0 {
        return;
    }
    for p in x {
        let cp = coef * fx(p);
        if cp == 0.0 {
            continue;
        }
        for q in y {
            let v = cp * fy(q);
            a[(p.index, q.index)] += v;
            if symmetric_pair {
                a[(q.index, p.index)] += v;
            }
        }
    }
}

fn val(s: &Shape) -> f64 {
    s.value
}
fn d1(s: &Shape) -> f64 {
    s.d1
}
fn d2(s: &Shape) -> f64 {
    s.d2
}

/// Solve the blade with polynomial degree `degree` (≥ 5) on every property interval; the lowest
/// [`MODES`] modes in ascending frequency.
pub fn solve(blade: &Blade, degree: usize) -> Result<Vec<Mode>, String> {
    let a = assemble(blade, degree)?;
    eigen(a.k, a.m, &a.ranges)
}

/// The static deflection `K q = F` of the same Ritz space under a distributed flap force
/// `f(x)` (N/m, normal to the rotor plane) and torque `t(x)` (N m/m) about the reference axis,
/// `load(x) = (f, t)`; the load is integrated by the solver's own Gauss rule on each interval.
pub fn static_deflection(
    blade: &Blade,
    degree: usize,
    load: &dyn Fn(f64) -> (f64, f64),
) -> Result<StaticDeflection, String> {
    let a = assemble(blade, degree)?;
    let n = a.k.nrows();
    let mut f = DVector::<f64>::zeros(n);
    let rule = gauss_legendre((degree + 6).max(32));
    let (mut sw, mut st) = (Vec::new(), Vec::new());
    for j in 0..a.nodes.len() - 1 {
        let (x0, x1) = (a.nodes[j], a.nodes[j + 1]);
        let h = x1 - x0;
        for &(s, wq) in &rule {
            let x = x0 + (s + 1.0) * h / 2.0;
            let dx = wq * h / 2.0;
            let (q, t) = load(x);
            let legendre = legendre_all(degree + 1, s);
            if let Some(sp) = &a.flap {
                sp.shapes(j, h, s, &legendre, &mut sw);
                for sh in &sw {
                    f[sh.index] += dx * q * sh.value;
                }
            }
            if let Some(sp) = &a.tor {
                sp.shapes(j, h, s, &legendre, &mut st);
                for sh in &st {
                    f[sh.index] += dx * t * sh.value;
                }
            }
        }
    }
    let q =
        a.k.clone()
            .lu()
            .solve(&f)
            .ok_or("the stiffness matrix is singular")?;
    Ok(StaticDeflection { a, q })
}

/// One field's value and first two x-derivatives at a point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Values {
    pub value: f64,
    pub d1: f64,
    pub d2: f64,
}

/// A static solution of [`static_deflection`], to be evaluated along the span.
pub struct StaticDeflection {
    a: Assembled,
    q: DVector<f64>,
}

impl StaticDeflection {
    /// (lag v, flap w, twist φ) at `x` (0 ≤ x ≤ L), each with its derivatives.
    pub fn at(&self, x: f64) -> [Values; 3] {
        let a = &self.a;
        let last = a.nodes.len() - 2;
        let j = (0..=last).find(|&j| x <= a.nodes[j + 1]).unwrap_or(last);
        let (x0, x1) = (a.nodes[j], a.nodes[j + 1]);
        let h = x1 - x0;
        let s = (2.0 * (x - x0) / h - 1.0).clamp(-1.0, 1.0);
        let legendre = legendre_all(a.degree + 1, s);
        let mut out = [Values::default(); 3];
        let mut shapes = Vec::new();
        for (slot, space) in [&a.lag, &a.flap, &a.tor].into_iter().enumerate() {
            if let Some(sp) = space {
                sp.shapes(j, h, s, &legendre, &mut shapes);
                for sh in &shapes {
                    out[slot].value += self.q[sh.index] * sh.value;
                    out[slot].d1 += self.q[sh.index] * sh.d1;
                    out[slot].d2 += self.q[sh.index] * sh.d2;
                }
            }
        }
        out
    }
}

/// The assembled Ritz pencil with the spaces that number it.
struct Assembled {
    k: DMatrix<f64>,
    m: DMatrix<f64>,
    ranges: Vec<(Field, std::ops::Range<usize>)>,
    nodes: Vec<f64>,
    degree: usize,
    lag: Option<Space>,
    flap: Option<Space>,
    tor: Option<Space>,
}

fn assemble(blade: &Blade, degree: usize) -> Result<Assembled, String> {
    let l = blade.length;
    if l.is_nan() || l <= 0.0 || degree < 5 {
        return Err(format!("length {l} and degree {degree} (≥ 5) needed"));
    }
    let mut nodes = vec![0.0];
    let mut breaks: Vec<f64> = blade
        .breaks
        .iter()
        .copied()
        .filter(|&x| x > 1e-12 * l && x < l * (1.0 - 1e-12))
        .collect();
    breaks.sort_by(|a, b| a.partial_cmp(b).unwrap());
    breaks.dedup_by(|a, b| (*a - *b).abs() < 1e-12 * l);
    nodes.extend(breaks);
    nodes.push(l);
    let intervals = nodes.len() - 1;

    let f = blade.fields;
    let mut n = 0;
    let lag = f.lag.then(|| Space::new(true, degree, intervals, &mut n));
    let flap = f.flap.then(|| Space::new(true, degree, intervals, &mut n));
    let tor = f
        .torsion
        .then(|| Space::new(false, degree, intervals, &mut n));
    let axial = f
        .axial
        .then(|| Space::new(false, degree, intervals, &mut n));
    let ranges: Vec<(Field, std::ops::Range<usize>)> = {
        let mut r = Vec::new();
        let mut start = 0;
        for (field, space) in [
            (Field::Lag, &lag),
            (Field::Flap, &flap),
            (Field::Torsion, &tor),
            (Field::Axial, &axial),
        ] {
            if let Some(sp) = space {
                let end = sp.bubbles.last().copied().unwrap_or(start)
                    + if sp.c1 { degree - 3 } else { degree - 1 };
                r.push((field, start..end));
                start = end;
            }
        }
        r
    };

    let omega2 = blade.omega * blade.omega;
    let (cb, sb) = (blade.precone.cos(), blade.precone.sin());
    let (cb2, sb2) = (cb * cb, sb * sb);
    let r0 = blade.hub_radius;
    // The blade coned at its root (r0 in the hub plane): its point ξ at r0 + ξ cos βp from the
    // shaft, the axial centrifugal force Ω² cos βp (r0 + ξ cos βp) = Ω² cos²βp (r0/cos βp + ξ).
    let rt = r0 / cb;
    let sec = blade.section;

    // Tension at the interval ends, accumulated from the tip, and inside an interval by a
    // nested Gauss rule (exact for the polynomial pieces the properties are made of).
    let inner = gauss_legendre(24);
    let centrifugal = |a: f64, b: f64| -> f64 {
        let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
        inner
            .iter()
            .map(|&(s, w)| {
                let x = mid + half * s;
                w * half * sec(x).mass * (rt + x)
            })
            .sum::<f64>()
    };
    let tip_tension = if blade.tip_mass_in_tension {
        blade.tip.mass * (rt + l)
    } else {
        0.0
    };
    let mut t_end = vec![0.0; intervals + 1];
    t_end[intervals] = tip_tension;
    for j in (0..intervals).rev() {
        t_end[j] = t_end[j + 1] + centrifugal(nodes[j], nodes[j + 1]);
    }

    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    let rule = gauss_legendre((degree + 6).max(32));
    let (mut sv, mut sw, mut st, mut su) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for j in 0..intervals {
        let (a, b) = (nodes[j], nodes[j + 1]);
        let h = b - a;
        for &(s, wq) in &rule {
            let x = a + (s + 1.0) * h / 2.0;
            let dx = wq * h / 2.0;
            let p = sec(x);
            let legendre = legendre_all(degree + 1, s);
            if let Some(sp) = &lag {
                sp.shapes(j, h, s, &legendre, &mut sv);
            }
            if let Some(sp) = &flap {
                sp.shapes(j, h, s, &legendre, &mut sw);
            }
            if let Some(sp) = &tor {
                sp.shapes(j, h, s, &legendre, &mut st);
            }
            if let Some(sp) = &axial {
                sp.shapes(j, h, s, &legendre, &mut su);
            }
            let theta = blade.pitch + p.twist;
            let (c, sn) = (theta.cos(), theta.sin());
            let r = r0 + x;
            let tension = omega2 * cb2 * (t_end[j + 1] + centrifugal(x, b));
            let me = p.mass * p.cg_offset;
            let (ei_e, ei_f) = (p.ei_edge, p.ei_flap);
            if lag.is_some() {
                add_outer(
                    &mut k,
                    dx * (ei_e * c * c + ei_f * sn * sn),
                    &sv,
                    d2,
                    &sv,
                    d2,
                    false,
                );
                add_outer(&mut k, dx * tension, &sv, d1, &sv, d1, false);
                add_outer(&mut k, -dx * omega2 * p.mass, &sv, val, &sv, val, false);
                add_outer(&mut m, dx * p.mass, &sv, val, &sv, val, false);
            }
            if flap.is_some() {
                add_outer(
                    &mut k,
                    dx * (ei_e * sn * sn + ei_f * c * c),
                    &sw,
                    d2,
                    &sw,
                    d2,
                    false,
                );
                add_outer(&mut k, dx * tension, &sw, d1, &sw, d1, false);
                add_outer(
                    &mut k,
                    -dx * omega2 * sb2 * p.mass,
                    &sw,
                    val,
                    &sw,
                    val,
                    false,
                );
                add_outer(&mut m, dx * p.mass, &sw, val, &sw, val, false);
            }
            if lag.is_some() && flap.is_some() {
                add_outer(&mut k, dx * (ei_e - ei_f) * c * sn, &sv, d2, &sw, d2, true);
            }
            if tor.is_some() {
                let prop = omega2 * (p.edge_inertia - p.flap_inertia) * (2.0 * theta).cos()
                    - omega2 * sb2 * me * p.cg_offset * c * c;
                add_outer(&mut k, dx * p.gj, &st, d1, &st, d1, false);
                add_outer(&mut k, dx * prop, &st, val, &st, val, false);
                add_outer(
                    &mut m,
                    dx * (p.flap_inertia + p.edge_inertia),
                    &st,
                    val,
                    &st,
                    val,
                    false,
                );
                if lag.is_some() {
                    add_outer(&mut k, dx * omega2 * me * sn, &sv, val, &st, val, true);
                    add_outer(&mut k, -dx * omega2 * me * r * sn, &sv, d1, &st, val, true);
                    add_outer(&mut m, -dx * me * sn, &sv, val, &st, val, true);
                }
                if flap.is_some() {
                    add_outer(&mut k, dx * omega2 * me * r * c, &sw, d1, &st, val, true);
                    add_outer(
                        &mut k,
                        -dx * omega2 * sb2 * me * c,
                        &sw,
                        val,
                        &st,
                        val,
                        true,
                    );
                    add_outer(&mut m, dx * me * c, &sw, val, &st, val, true);
                }
            }
            if axial.is_some() {
                let eat = p.ea * p.tension_offset;
                add_outer(&mut k, dx * p.ea, &su, d1, &su, d1, false);
                add_outer(&mut m, dx * p.mass, &su, val, &su, val, false);
                if lag.is_some() {
                    add_outer(&mut k, -dx * eat * c, &su, d1, &sv, d2, true);
                }
                if flap.is_some() {
                    add_outer(&mut k, -dx * eat * sn, &su, d1, &sw, d2, true);
                }
            }
        }
    }

    // Tip mass: the tip node's value (and slope) functions are the only ones not zero there.
    let tip = blade.tip;
    let last = intervals - 1;
    let at_tip = |sp: &Option<Space>| sp.as_ref().map(|s| s.nodes[last]);
    let (tv, tw, tt, tu) = (at_tip(&lag), at_tip(&flap), at_tip(&tor), at_tip(&axial));
    let mut add = |i: Option<usize>, j: Option<usize>, coef: f64| {
        if let (Some(i), Some(j)) = (i, j) {
            if i == j {
                m[(i, i)] += coef;
            } else {
                m[(i, j)] += coef;
                m[(j, i)] += coef;
            }
        }
    };
    let (mt, c, a) = (tip.mass, tip.offset, tip.axial_offset);
    let (v, vs) = (tv.map(|n| n.0), tv.map(|n| n.1));
    let (w, ws) = (tw.map(|n| n.0), tw.map(|n| n.1));
    let (ph, u) = (tt.map(|n| n.0), tu.map(|n| n.0));
    add(u, u, mt);
    add(v, v, mt);
    add(w, w, mt);
    add(w, ph, mt * c);
    add(u, vs, -mt * c);
    add(v, vs, mt * a);
    add(w, ws, mt * a);
    add(vs, vs, tip.lag_inertia + mt * (c * c + a * a));
    add(ws, ws, tip.flap_inertia + mt * a * a);
    add(ph, ph, tip.torsion_inertia + mt * c * c);
    if blade.tip_mass_in_tension {
        // With the tip mass in the tension, its centrifugal softening as the span's:
        // −½Ω² M v_t² − ½Ω² sin²βp M (w_t + c φ_t)².
        let mut add_k = |i: Option<usize>, j: Option<usize>, coef: f64| {
            if let (Some(i), Some(j)) = (i, j) {
                k[(i, j)] += coef;
                if i != j {
                    k[(j, i)] += coef;
                }
            }
        };
        add_k(v, v, -omega2 * mt);
        // Its axial centrifugal force at the offset centre of mass: F_t c w'_t φ_t.
        add_k(ws, ph, omega2 * cb2 * mt * (rt + l) * c);
        add_k(w, w, -omega2 * sb2 * mt);
        add_k(w, ph, -omega2 * sb2 * mt * c);
        add_k(ph, ph, -omega2 * sb2 * mt * c * c);
    }

    Ok(Assembled {
        k,
        m,
        ranges,
        nodes,
        degree,
        lag,
        flap,
        tor,
    })
}

/// How many of the lowest modes `solve` returns.
pub const MODES: usize = 60;

/// The symmetric pencil (a, b), b positive definite, reduced by the Cholesky factor L of the
/// Jacobi-scaled b: the generalised eigenvalues of a x = μ b x (ascending) and a map from an
/// eigenvalue's position to its b-orthonormal vector. `None` if b is not positive definite.
struct Reduced {
    values: Vec<f64>,
    order: Vec<usize>,
    eig: SymmetricEigen<f64, nalgebra::Dyn>,
    lt: DMatrix<f64>,
    d: DVector<f64>,
}

impl Reduced {
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<Reduced> {
        let n = a.nrows();
        let d = DVector::from_iterator(n, (0..n).map(|i| 1.0 / b[(i, i)].abs().sqrt()));
        let scale = |x: &DMatrix<f64>| DMatrix::from_fn(n, n, |i, j| x[(i, j)] * d[i] * d[j]);
        let lo = scale(b).cholesky()?.l();
        let x = lo.solve_lower_triangular(&scale(a))?;
        let c = lo.solve_lower_triangular(&x.transpose())?;
        let eig = SymmetricEigen::new((&c + c.transpose()) * 0.5);
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].partial_cmp(&eig.eigenvalues[j]).unwrap());
        let values = order.iter().map(|&i| eig.eigenvalues[i]).collect();
        Some(Reduced {
            values,
            order,
            eig,
            lt: lo.transpose(),
            d,
        })
    }

    /// The vector of the `k`-th eigenvalue (ascending).
    fn vector(&self, k: usize) -> DVector<f64> {
        let y = self.eig.eigenvectors.column(self.order[k]).into_owned();
        self.lt
            .solve_upper_triangular(&y)
            .expect("triangular factor")
            .component_mul(&self.d)
    }
}

/// The lowest [`MODES`] ω² of K q = ω² M q. K is factored when it is positive definite (a
/// stable blade): the lowest ω² are then the largest eigenvalues of (M, K) and keep full
/// relative precision however stiff the highest (axial) modes are; otherwise M is factored.
fn eigen(
    k: DMatrix<f64>,
    m: DMatrix<f64>,
    ranges: &[(Field, std::ops::Range<usize>)],
) -> Result<Vec<Mode>, String> {
    let n = k.nrows();
    let count = n.min(MODES);
    let (omega2, vectors): (Vec<f64>, Vec<DVector<f64>>) = match Reduced::new(&m, &k) {
        Some(r) => (0..count)
            .map(|i| (1.0 / r.values[n - 1 - i], r.vector(n - 1 - i)))
            .unzip(),
        None => {
            let r = Reduced::new(&k, &m).ok_or("mass matrix not positive definite")?;
            if r.values[0] < 0.0 {
                return Err(format!(
                    "negative eigenvalue {:e}: the blade is unstable",
                    r.values[0]
                ));
            }
            (0..count).map(|i| (r.values[i], r.vector(i))).unzip()
        }
    };
    let mut modes = Vec::with_capacity(count);
    for (w2, z) in omega2.into_iter().zip(vectors) {
        let mut shares = [0.0; 4];
        for (field, range) in ranges {
            let zf = z.rows(range.start, range.len());
            let mf = m.view((range.start, range.start), (range.len(), range.len()));
            let slot = match field {
                Field::Flap => 0,
                Field::Lag => 1,
                Field::Torsion => 2,
                Field::Axial => 3,
            };
            shares[slot] = (zf.transpose() * mf * zf)[(0, 0)];
        }
        let total: f64 = shares.iter().sum();
        shares.iter_mut().for_each(|s| *s /= total);
        modes.push(Mode {
            frequency: w2.max(0.0).sqrt() / TAU,
            shares,
        });
    }
    Ok(modes)
}
