//! Newton's law for every component of the root and hub loads, from the blade's own kinematics
//! (`tests/hub_newton.rs` checks the radial force and the mean hub force only).
//!
//! **What is compared.** The load a blade puts on its support is what the other loads on it
//! (air, gravity) leave over from the rate of change of its momentum:
//!
//! ```text
//! root.force  = F_ext − dP/dt,                 P   = ∫ m v_abs dx,
//! root.moment = M_ext,O − dH_O/dt − V_O × P,   H_O = ∫ (p − p_O) × m v_abs dx + ∫ J ω_s dx,
//! ```
//!
//! about the root point O (the hinge or the clamp, at r₀ e_r, moving at V_O), on the rotating
//! triad (e_r, e_t, n) of docs/INTERFACE.md; `hub.force`, `hub.moment` the same for all the
//! blades about the hub centre, in hub axes. The test writes the kinematics out itself
//! (`newton_kinematics`): w, v, θ and their rates at its own quadrature stations (five Gauss
//! points per element) from the model's modal state (`Model::dynamic_state`, every blade) and
//! mode shapes (`Model::modes`, interpolated by `FeModel::interpolate`), the point at
//! p = r₀ e_r + (x + u_a) e_r + v e_t + w n with the foreshortening u_a = −½ ∫₀ˣ (w′² + v′²),
//! its absolute velocity v_abs = V_h + (Ω n + ω_h) × p + ṗ_rel (the hub's translation, the
//! rotor speed, the hub's rate, the elastic motion), and the section's own angular momentum
//! J ω_s (the polar inertia on the twist rate, the flap and lag inertias on the slope rates and
//! the frame's rate). The derivatives are fourth-order central differences
//! D₄(h) = (−f₂ + 8f₁ − 8f₋₁ + f₋₂)/(12h), truncation h⁴ f⁽⁵⁾/30, of these momenta in the hub
//! frame over the model stepped at h = 50 µs around each sample (the hub frame turns at ω_h:
//! d/dt|inertial = d/dt|hub + ω_h ×). The air's load is the test's own strip theory (linear
//! lift with `aero.lift_slope`, the drag c_d0, the moment arm of Eq. 22, U_T, U_P and the
//! uniform inflow as docs/model.md §8 writes them, Glauert's inflow solved in closed form) at
//! the same kinematics; gravity is `hub.gravity`.
//!
//! **Two references.** The *exact* one keeps every term of these kinematics. The *linear* one
//! switches every second-order part off (the foreshortening, the products of the deflection with
//! the relative velocity in the lever arms, the section's rotary inertia beyond the twist's
//! I_p θ̇ e_r) and adds back the second-order terms the model is documented to keep, written from
//! the test's kinematics: the Coriolis force −2m ω × u̇_a e_r of the foreshortening's rate and the
//! axial part of −2m ω × (v̇ e_t + ẇ n) acting at the deflection v e_t + w n (docs/model.md §8,
//! "Coriolis loads of the blade's own motion"). From both, what the model is documented to leave
//! out is taken off, signed (§8, "What is left out"): the hub-motion loads act at the undeformed
//! axis, so the hub rate's acceleration of the deflection d, 2ω_h × (Ω n × d) + ω_h × (ω_h × d),
//! is missing and the hub's acceleration, gravity and the air act with the lever arm x e_r
//! instead of x e_r + d; the twist's angular momentum I_p θ̇ e_r turns with the frame without
//! its gyroscopic moment; and the air is integrated by three Gauss points per element — the
//! test's own three-point integral less its five-point one (reported as "quadrature", up to
//! 16 N in reverse flow).
//!
//! **Tolerances**, per component, from the run itself (the largest over the samples):
//! - the finite differences: Richardson's |D₄(2h) − D₄(h)|/15, taken twice (the elastic blades'
//!   kept modes are below 41 Hz, ωh < 0.013; the near-rigid blade's stiff modes, up to 2.3 kHz,
//!   ωh = 0.73, are barely excited, and the estimate holds their part);
//! - a floor of 10⁻⁹ of Ω²(r₀M + S) (N; times R for moments): rounding and the stepping's own
//!   error (`solver.tolerance` 10⁻¹², 10⁻⁹ with the air, whose reverse flow meets no tighter);
//! - against the linear reference, the next order: the kept second-order terms times the
//!   largest slope |w′|, |v′| of the span, taken twice (the errors measured are 10⁻⁸–10⁻⁶ N
//!   and N m, 1.2·10⁻⁴ N m at most, on the lag moment of the clamped blade on the turning hub);
//! - against the exact reference, the second-order parts themselves, each switched off in turn
//!   (its largest change of the component over the run, summed, taken twice: a bound, since the
//!   model keeps some of them). Forces: a·e_t = v̈ − Ω²v + 2Ω u̇_a and a·n = ẅ are linear but for
//!   the Coriolis term the model keeps, so the in-plane and normal forces take no allowance; the
//!   radial a·e_r = ü_a − 2Ωv̇ − Ω²(r₀ + x + u_a) has the foreshortening's ü_a − Ω²u_a, which
//!   the model leaves out (about Ω²S(β² + ζ²)/2 for a rigid blade), so the radial force takes the
//!   foreshortening's part, and the hub forces the blades' parts along their e_r. Moments: the
//!   lever-arm products, the rotary inertia beyond the twist's, and the foreshortening in the
//!   lever of the blade's own Ω² loads (third order, 2Ω² ∫ m |u_a| (|v| + |w|)).
//!
//! Each component must move over the run by at least five times its linear-reference tolerance,
//! so that the sharp check bites. Flipping or dropping the radial Coriolis force 2Ω ∫ m v̇ of the
//! gyroscopic loads, flipping the foreshortening's Coriolis force in the in-plane force or the
//! axial Coriolis force's moment at the deflected axis, dropping r₀ e_r × F from the hub moment or
//! flipping the hub rate's gyroscopic acceleration fails it (docs/validation.md §8); the test
//! checks the load recovery from the motion, not the modal equations that produce the motion (a
//! sign error there moves the blade, and the loads follow it consistently).

mod newton_kinematics;

use newton_kinematics::*;
use rotorblade::blade::{BeamSection, BladeTable, Station};
use rotorblade::model::{
    AeroModel, InflowKind, InitState, Input, Inputs, Model, Parameters, PitchMode, RootKind,
};
use std::f64::consts::TAU;
use std::sync::Arc;

/// The blade: Bo 105-like bending and torsion (D_t = 5005 N m² of the paper, flap 2.2 kN m²,
/// lag 22 kN m²) times `stiff`; uniform, the centre of mass on the elastic axis.
#[derive(Clone, Copy)]
struct Case {
    name: &'static str,
    stiff: f64,
    hinged: bool,
    e: f64,
    blades: i32,
    aero: bool,
    w_slope: f64,
    v_slope: f64,
    theta_slope: f64,
}

fn params(c: &Case) -> Parameters {
    let sec = BeamSection {
        mass: MASS,
        flap_inertia: I_SECTION,
        lag_inertia: I_SECTION,
        flap_stiffness: 2.2e3 * c.stiff,
        lag_stiffness: 2.2e4 * c.stiff,
        torsion_stiffness: 5.0e3 * c.stiff,
        axial_stiffness: 1e10,
        ..BeamSection::default()
    };
    let st = |s| Station {
        span_fraction: s,
        section: sec,
    };
    let table = BladeTable::new(vec![st(0.0), st(1.0)], true, true, true).expect("table");
    let mut p = Parameters {
        blade_table: Some(Arc::new(table)),
        length: LENGTH,
        root_offset: c.e,
        omega: OMEGA,
        pitch_base: if c.aero { 0.1 } else { 0.0 },
        damping_ratio: 0.02,
        elements: 8,
        modes: 8,
        init_state: InitState::Paper,
        w_slope: c.w_slope,
        v_slope: c.v_slope,
        theta_slope: c.theta_slope,
        ..Parameters::default()
    };
    p.section.chord = CHORD;
    p.pitch_mode = PitchMode::Fixed;
    let f = &mut p.flight;
    f.model = if c.aero {
        AeroModel::BladeElement
    } else {
        AeroModel::None
    };
    if c.hinged {
        f.root = RootKind::Hinged;
        f.hinge_offset = c.e;
        f.flap_stiffness = 2000.0;
        f.lag_stiffness = 1.5e4;
        f.lag_damping = 3000.0;
    } else {
        f.root = RootKind::Clamped;
    }
    f.blades = c.blades;
    if c.aero {
        f.inflow = InflowKind::Uniform;
        f.drag_coefficient = 0.01;
        f.twist = -0.05;
    }
    // Tight, so that the stepping's own error stays below the floor of the comparison (the
    // air's reverse flow needs a looser one to be met at all).
    f.tolerance = if c.aero { 1e-9 } else { 1e-12 };
    p
}

const NAMES: [&str; 12] = [
    "root.force[1]",
    "root.force[2]",
    "root.force[3]",
    "root.moment[1]",
    "root.moment[2]",
    "root.moment[3]",
    "hub.force[1]",
    "hub.force[2]",
    "hub.force[3]",
    "hub.moment[1]",
    "hub.moment[2]",
    "hub.moment[3]",
];

/// The run's figures per component.
#[derive(Default, Debug)]
struct Figures {
    error: [f64; 12],
    tolerance: [f64; 12],
    /// The spread of the reference over the samples (the first-order content).
    content: [f64; 12],
    /// Against the linear reference with the model's documented second-order terms: the error
    /// and the tolerance per component.
    linear_error: [f64; 12],
    linear_tolerance: [f64; 12],
}

/// The model's outputs as the twelve values.
fn model_values(m: &Model) -> [f64; 12] {
    let o = m.outputs();
    let b = &o.blade;
    let mut v = [0.0; 12];
    for (k, a) in [b.root_force, b.root_moment, b.hub_force, b.hub_moment]
        .iter()
        .enumerate()
    {
        v[3 * k..3 * k + 3].copy_from_slice(a);
    }
    v
}

/// Run `case` with `inputs` held for `samples` samples spaced `spacing` s (the first after
/// `settle` s), and compare.
// The parallel arrays of the twelve components are indexed together.
#[allow(clippy::needless_range_loop)]
fn run(case: &Case, inputs: Inputs, settle: f64, samples: usize, spacing: f64) -> Figures {
    let p = params(case);
    let mut m = Model::new(p.clone(), inputs, 0.0).expect("model");
    let span = Span::new(&m);
    let [ax, ay, az] = inputs.vec3(Input::HubAccelerationX);
    let acc = V3::new(ax, ay, az);
    let [wx, wy, wz] = inputs.vec3(Input::HubRateX);
    let wh = V3::new(wx, wy, wz);
    assert!(
        wh.norm() == 0.0 || acc.norm() == 0.0,
        "the test's hub translates or turns, not both"
    );
    let [gx, gy, gz] = inputs.vec3(Input::GravityX);
    let [vx, vy, vz] = inputs.vec3(Input::HubVelocityX);
    let air = case.aero.then(|| {
        let vel = V3::new(vx, vy, vz);
        // Glauert's uniform inflow of the gross weight with no climb (docs/model.md §8,
        // "Inflow"): v_i² = (−V² + √(V⁴ + 4 v_h⁴))/2, v_h² = W/(2ρA_d).
        let vh2 = p.gross_weight / (2.0 * p.rho * p.disk_area);
        let v2 = vx * vx + vy * vy;
        Air {
            vel,
            vi: (0.5 * (-v2 + (v2 * v2 + 4.0 * vh2 * vh2).sqrt())).sqrt()
                + inputs[Input::InflowDelta],
            pitch: p.pitch_base + inputs[Input::Collective],
            cyc: (inputs[Input::CyclicCos], inputs[Input::CyclicSin]),
            twist: p.flight.twist,
            rho: p.rho,
            a: p.lift_slope,
            cd0: p.flight.drag_coefficient,
            arm: p.moment_arm,
        }
    });
    // The hub starts at rest (t = 0) and accelerates at a: V_h = a t.
    let motion = |t: f64| Motion {
        vh: acc * t,
        wh,
        acc,
        g: V3::new(gx, gy, gz),
        air,
    };
    let mass = MASS * LENGTH;
    let s = MASS * LENGTH * LENGTH / 2.0;
    let scale = OMEGA * OMEGA * (span.r0 * mass + s);
    let floor = 1e-9 * scale;
    let offs = [
        Keep {
            foreshortening: false,
            ..ALL
        },
        Keep {
            foreshortening_rate: false,
            ..ALL
        },
        Keep { arms: false, ..ALL },
        Keep {
            rotary: false,
            ..ALL
        },
        Keep {
            foreshortening: false,
            foreshortening_rate: false,
            ..ALL
        },
        Keep {
            foreshortening: false,
            foreshortening_rate: false,
            arms: false,
            rotary: false,
            ..ALL
        },
    ];
    let mut fig = Figures::default();
    let (mut lo, mut hi) = ([f64::INFINITY; 12], [f64::NEG_INFINITY; 12]);
    let (mut fd, mut piece, mut quad) = ([0.0f64; 12], [[0.0f64; 12]; 6], [0.0f64; 12]);
    let mut field = [0.0f64; 12];
    let mut left = [0.0f64; 12];
    let mut third = [0.0f64; 12];
    let mut hub_radial = [0.0f64; 2];
    let coarse = 1e-3;
    let goto = |m: &mut Model, t: f64| {
        while m.time() + coarse < t - 1e-12 {
            m.step(coarse).expect("step");
        }
        if t - m.time() > 1e-12 {
            m.step(t - m.time()).expect("step");
        }
    };
    let variants: Vec<Keep> = std::iter::once(ALL).chain(offs).collect();
    for j in 0..samples {
        let tj = settle + j as f64 * spacing;
        goto(&mut m, tj - 4.0 * H);
        let mut snaps: Vec<[Vec<(f64, Momenta)>; 9]> = (0..variants.len())
            .map(|_| std::array::from_fn(|_| Vec::new()))
            .collect();
        let mut got = [0.0; 12];
        let mut rule = [0.0; 12];

        for k in 0..9 {
            if k > 0 {
                m.step(H).expect("step");
            }
            let mo = motion(m.time());
            for (v, keep) in variants.iter().enumerate() {
                snaps[v][k] = rotor(&m, &span, &mo, *keep);
            }
            if k == 4 {
                got = model_values(&m);
                if let Some(air) = &air {
                    rule = air_quadrature(&m, &span, &mo, air);
                }
            }
        }
        let mo = motion(tj);
        let (exact, coarse2, radial) = newton(&snaps[0], span.r0, &mo);
        // The model's documented approximations, model − exact: what it leaves out, and its
        // three-point rule for the air (docs/model.md §8) against the test's five-point one.
        let mut delta = left_out(&snaps[0][4]);
        for c in 0..12 {
            delta[c] += rule[c];
            quad[c] = quad[c].max(rule[c].abs());
        }
        // The foreshortening in the lever arm of the blade's own Ω² loads (third order).
        let mut total = Momenta::default();
        for (_, b) in &snaps[0][4] {
            total += *b;
        }
        for c in 3..6 {
            field[c] = field[c].max(2.0 * OMEGA * OMEGA * snaps[0][4][0].1.fore_third);
            field[c + 6] = field[c + 6].max(2.0 * OMEGA * OMEGA * total.fore_third);
        }
        for c in 0..12 {
            fig.error[c] = fig.error[c].max((got[c] - exact[c] - delta[c]).abs());
            left[c] = left[c].max(delta[c].abs());
            fd[c] = fd[c].max((coarse2[c] - exact[c]).abs() / 15.0);
            lo[c] = lo[c].min(exact[c]);
            hi[c] = hi[c].max(exact[c]);
        }
        let mut offs_v = Vec::new();
        for (i, pc) in piece.iter_mut().enumerate() {
            let (off, _, off_radial) = newton(&snaps[i + 1], span.r0, &mo);
            offs_v.push(off);
            if i == 4 {
                // Σ_k of blade k's radial foreshortening part along its e_r: what the hub
                // force may miss of it.
                let mut v = V3::zeros();
                for (kb, (r_exact, r_lin)) in radial.iter().zip(&off_radial).enumerate() {
                    v += triad(snaps[0][4][kb].0).0 * (r_exact - r_lin);
                }
                hub_radial[0] = hub_radial[0].max(v.x.abs());
                hub_radial[1] = hub_radial[1].max(v.y.abs());
            }
            for c in 0..12 {
                pc[c] = pc[c].max((exact[c] - off[c]).abs());
            }
        }
        // The linear reference: every second-order part of the kinematics off, the
        // documented omissions and the three-point rule taken off, the second-order terms the
        // model keeps added (the foreshortening's Coriolis force, the axial Coriolis force at
        // the deflected axis). Its tolerance: the next order, those kept terms times the largest
        // slope.
        let lin_lo = left_out(&snaps[6][4]);
        let k = kept(&snaps[0][4]);
        let slope1 = snaps[0][4][0].1.slope;
        let slope = snaps[0][4].iter().fold(0.0f64, |a, (_, b)| a.max(b.slope));
        for c in 0..12 {
            let r = offs_v[5][c] + lin_lo[c] + rule[c] + k[c];
            fig.linear_error[c] = fig.linear_error[c].max((got[c] - r).abs());
            let s = if c < 6 { slope1 } else { slope };
            third[c] = third[c].max(k[c].abs() * s);
        }
    }
    // The exact reference's allowance per component (module documentation), of the pieces
    // [foreshortening, its rate, lever-arm products, rotary inertia, both foreshortenings,
    // all]: the radial force the foreshortening's, the in-plane and normal forces none, the
    // moments the lever-arm products and the rotary inertia (with the third-order bound).
    for c in 0..12 {
        let pieces: &[usize] = match c {
            0 => &[0, 1],
            1 | 2 | 6 | 7 | 8 => &[],
            _ => &[2, 3],
        };
        let mut second: f64 = pieces.iter().map(|&i| piece[i][c]).sum();
        second += field[c];
        if c == 6 || c == 7 {
            second += hub_radial[c - 6];
        }
        let lever = if (3..6).contains(&c) || c >= 9 {
            LENGTH + span.r0
        } else {
            1.0
        };
        fig.tolerance[c] = 2.0 * (second + fd[c]) + floor * lever;
        fig.linear_tolerance[c] = 2.0 * (third[c] + fd[c]) + floor * lever;
        fig.content[c] = hi[c] - lo[c];
        eprintln!(
            "{}: {:<15} linear reference: error {:10.3e}  tolerance {:10.3e} (next order {:9.2e})",
            case.name, NAMES[c], fig.linear_error[c], fig.linear_tolerance[c], third[c]
        );
        eprintln!(
            "{}: {:<15} pieces {:9.2e} {:9.2e} {:9.2e} {:9.2e} {:9.2e} left out {:9.2e}",
            case.name,
            NAMES[c],
            piece[0][c],
            piece[1][c],
            piece[2][c],
            piece[3][c],
            piece[4][c],
            left[c]
        );
        eprintln!(
            "{}: {:<15} error {:10.3e}  tolerance {:10.3e} (second order {:9.2e}, FD {:9.2e}, quadrature {:9.2e})  content {:10.3e}",
            case.name,
            NAMES[c],
            fig.error[c],
            fig.tolerance[c],
            second,
            fd[c],
            quad[c],
            fig.content[c]
        );
    }
    fig
}

/// The model's three-point rule for the air less the test's five-point one, per component
/// (blade 1's root loads, the rotor's hub loads).
fn air_quadrature(m: &Model, span: &Span, mo: &Motion, air: &Air) -> [f64; 12] {
    let mut rule = [0.0; 12];
    let st = m.dynamic_state();
    let nb = st.pairs.len();
    let psi = OMEGA * m.time() + m.params().azimuth;
    let (mut f_hub, mut m_hub) = (V3::zeros(), V3::zeros());
    for (kb, y) in st.pairs.iter().enumerate() {
        let pk = psi + TAU * kb as f64 / nb as f64;
        let a5 = air_integrals(&span.pts, y, pk, mo, air, span.r0);
        let a3 = air_integrals(&span.pts3, y, pk, mo, air, span.r0);
        let d: Vec<f64> = a3.iter().zip(&a5).map(|(a, b)| a - b).collect();
        let (er, et, n) = triad(pk);
        // On the blade: F_n n + F_t e_t and the radial part −(F_n w′ + F_t v′) of the
        // deflected sections, the moment M e_r + x e_r × (F_n n + F_t e_t).
        let f = n * d[0] + et * d[1] + er * d[5];
        let mm = er * d[2] - et * d[3] + n * d[4];
        if kb == 0 {
            rule[..6].copy_from_slice(&[d[5], d[1], d[0], d[2], -d[3], d[4]]);
        }
        f_hub += f;
        m_hub += mm + (er * span.r0).cross(&f);
    }
    for c in 0..3 {
        rule[6 + c] = f_hub[c];
        rule[9 + c] = m_hub[c];
    }
    rule
}

/// Every comparison of the run; all failures are reported together.
// The parallel arrays of the twelve components are indexed together.
#[allow(clippy::needless_range_loop)]
fn check(case: &Case, fig: &Figures) {
    let mut failed = Vec::new();
    for c in 0..12 {
        if fig.linear_error[c] > fig.linear_tolerance[c] {
            failed.push(format!(
                "{} against the linear reference: {:e} beyond {:e}",
                NAMES[c], fig.linear_error[c], fig.linear_tolerance[c]
            ));
        }
        // The sharp check bites: what it compares moves by several times what it allows.
        if fig.content[c] < 5.0 * fig.linear_tolerance[c] {
            failed.push(format!(
                "{} moves by {:e} only, against a tolerance of {:e}",
                NAMES[c], fig.content[c], fig.linear_tolerance[c]
            ));
        }
    }
    for c in 0..12 {
        if fig.error[c] > fig.tolerance[c] {
            failed.push(format!(
                "{}: {:e} beyond {:e} (content {:e})",
                NAMES[c], fig.error[c], fig.tolerance[c], fig.content[c]
            ));
        }
    }
    assert!(
        failed.is_empty(),
        "{}: departs from Newton's law:\n  {}",
        case.name,
        failed.join("\n  ")
    );
}

/// A near-rigid hinged blade, flapping and lagging from a disturbed start, on a hub that
/// accelerates, under gravity, no air.
#[test]
fn rigid_hinged_blade_under_hub_acceleration() {
    let case = Case {
        name: "rigid hinged",
        stiff: 1e4,
        hinged: true,
        e: 0.3,
        blades: 1,
        aero: false,
        w_slope: 0.01,
        v_slope: 0.005,
        theta_slope: 0.0,
    };
    let mut inputs = Inputs::paper(0.0, 0.0, 0.0);
    inputs[Input::HubAccelerationX] = 1.5;
    inputs[Input::HubAccelerationY] = -0.8;
    inputs[Input::HubAccelerationZ] = 0.6;
    inputs[Input::GravityX] = 0.5;
    inputs[Input::GravityY] = -0.3;
    inputs[Input::GravityZ] = 9.81;
    let fig = run(&case, inputs, 0.05, 8, 0.0377);
    check(&case, &fig);
}

/// An elastic cantilevered blade (Bo 105-like stiffness), flapping, lagging and twisting from
/// a disturbed start, on a hub turning steadily (roll, pitch and yaw rates), no air.
#[test]
fn elastic_clamped_blade_on_a_turning_hub() {
    let case = Case {
        name: "elastic clamped",
        stiff: 1.0,
        hinged: false,
        e: 0.3,
        blades: 1,
        aero: false,
        w_slope: 0.01,
        v_slope: 0.004,
        theta_slope: 0.02,
    };
    let mut inputs = Inputs::paper(0.0, 0.0, 0.0);
    inputs[Input::HubRateX] = 0.05;
    inputs[Input::HubRateY] = -0.03;
    inputs[Input::HubRateZ] = 0.02;
    let fig = run(&case, inputs, 0.05, 8, 0.0377);
    check(&case, &fig);
}

/// A rotor of three elastic hinged blades, each flapping, lagging and twisting, on a hub that
/// accelerates, under gravity, no air: the hub loads against the rotor's total momentum.
#[test]
fn three_elastic_hinged_blades_under_hub_acceleration() {
    let case = Case {
        name: "3 elastic hinged",
        stiff: 1.0,
        hinged: true,
        e: 0.3,
        blades: 3,
        aero: false,
        w_slope: 0.01,
        v_slope: 0.005,
        theta_slope: 0.02,
    };
    let mut inputs = Inputs::paper(0.0, 0.0, 0.0);
    inputs[Input::HubAccelerationX] = -1.2;
    inputs[Input::HubAccelerationY] = 0.9;
    inputs[Input::HubAccelerationZ] = -0.5;
    inputs[Input::GravityX] = -0.4;
    inputs[Input::GravityY] = 0.2;
    inputs[Input::GravityZ] = 9.81;
    let fig = run(&case, inputs, 0.05, 8, 0.0377);
    check(&case, &fig);
}

/// The air's cases: an elastic hinged blade with linear lift, drag and the pitching moment of
/// Eq. 22, the gross weight's uniform inflow, flapping, lagging and twisting from a disturbed
/// start.
fn air_case(name: &'static str) -> Case {
    Case {
        name,
        stiff: 1.0,
        hinged: true,
        e: 0.3,
        blades: 1,
        aero: true,
        w_slope: 0.01,
        v_slope: 0.005,
        theta_slope: 0.02,
    }
}

/// In hover: the root loads are the strips' loads less the rate of change of the momentum.
#[test]
fn hover_root_loads_are_the_air_less_the_momentum_rate() {
    let case = air_case("hover");
    // The gross weight's inflow (11.5 m/s, a rotor's) less 8 m/s: a single blade's lift,
    // moderate coning.
    let fig = run(&case, Inputs::paper(0.0, 0.0, -8.0), 0.05, 8, 0.0377);
    check(&case, &fig);
}

/// In forward flight at μ = 0.2 with cyclic pitch (reverse flow inboard on the retreating
/// side): the same.
#[test]
fn forward_flight_root_loads_are_the_air_less_the_momentum_rate() {
    let case = air_case("mu = 0.2");
    let mut inputs = Inputs::paper(0.0, 0.0, 0.0);
    // The gross weight's inflow at μ = 0.2 (3.4 m/s) plus 5 m/s: moderate coning.
    inputs[Input::InflowDelta] = 5.0;
    inputs[Input::HubVelocityX] = 0.2 * OMEGA * (0.3 + LENGTH);
    inputs[Input::CyclicCos] = 0.02;
    inputs[Input::CyclicSin] = -0.06;
    let fig = run(&case, inputs, 0.05, 8, 0.0377);
    check(&case, &fig);
}
