//! The model's time-domain response: the paper's exact hover stepping or the forward-flight
//! blade-element response, behind one interface, and the outputs both report beyond the
//! paper's (rotating- and hub-frame root loads, azimuth, angles, station values).

use super::Outputs as ModelOutputs;
use crate::flight::frames::{Triad, mirror_axial, mirror_polar};
use crate::flight::{FlightOutputs, FlightResponse, PROBES};
use crate::response::{
    Azimuth, BLADE_FIELDS, BladeOutputs, LoadInputs, MAX_BLADES, Outputs, Response, ResponseError,
    RotorOutputs,
};
use nalgebra::Vector3;

/// Which response a model runs.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // one per model, never in a collection
pub enum Dynamics {
    /// The paper's prescribed hover loads, stepped exactly.
    Paper(Response),
    /// Forward flight (boxed: it carries the span's stations).
    Flight(Box<FlightResponse>),
}

/// What the paper response needs to report the forward-flight outputs in hover.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperExtras {
    /// The centrifugal root tension, N.
    pub tension: f64,
    /// Ω, ψ₀, root offset, length, clockwise.
    pub omega: f64,
    pub azimuth0: f64,
    pub root_offset: f64,
    pub length: f64,
    pub clockwise: bool,
    /// (sin β_p, cos β_p) of the precone (the root loads' triad, [`frame_loads`]).
    pub cone: (f64, f64),
}

impl Dynamics {
    /// Number of kept modes.
    pub fn n_modes(&self) -> usize {
        match self {
            Dynamics::Paper(r) => r.n_modes(),
            Dynamics::Flight(f) => f.n_modes(),
        }
    }

    /// The modal state (qᵢ, q̇ᵢ).
    pub fn state(&self) -> Vec<(f64, f64)> {
        match self {
            Dynamics::Paper(r) => r.state().collect(),
            Dynamics::Flight(f) => f.state().collect(),
        }
    }

    /// Turn the blade by `offset` in azimuth (blade k of a rotor is blade 1's response at
    /// ψ + 2π(k−1)/N: the set-up is the same, only the azimuth of its loads differs).
    pub fn shift_azimuth(&mut self, offset: f64) {
        match self {
            Dynamics::Paper(r) => {
                let mut load = *r.load_inputs();
                load.azimuth += offset;
                r.set_load(&load);
            }
            Dynamics::Flight(f) => f.shift_azimuth(offset),
        }
    }

    /// The modal state (qᵢ, q̇ᵢ) of kept mode `i` (no allocation).
    pub fn pair(&self, i: usize) -> (f64, f64) {
        match self {
            Dynamics::Paper(r) => r.pair(i),
            Dynamics::Flight(f) => {
                let y = f.y();
                (y[2 * i], y[2 * i + 1])
            }
        }
    }

    /// Set the modal state.
    pub fn set_state(&mut self, pairs: impl IntoIterator<Item = (f64, f64)>) {
        match self {
            Dynamics::Paper(r) => r.set_state(pairs),
            Dynamics::Flight(f) => f.set_state(pairs),
        }
    }

    /// q̈ of every kept mode at time t.
    pub fn accelerations(&self, t: f64, out: &mut [f64]) {
        match self {
            Dynamics::Paper(r) => r.accelerations(t, out),
            Dynamics::Flight(f) => f.accelerations(t, out),
        }
    }

    /// q̈ of kept mode `i` at time t (the forcing evaluated once; no allocation).
    pub fn acceleration(&self, t: f64, i: usize) -> f64 {
        match self {
            Dynamics::Paper(r) => r.acceleration(t, i),
            Dynamics::Flight(f) => {
                let mut a = [0.0; crate::model::variables::MAX_MODES];
                f.accelerations(t, &mut a[..f.n_modes()]);
                a[i]
            }
        }
    }

    /// The azimuth carrier of the paper response (none for forward flight).
    pub fn azimuth_carrier(&self) -> Azimuth {
        match self {
            Dynamics::Paper(r) => r.azimuth_carrier(),
            Dynamics::Flight(_) => Azimuth {
                t: f64::NAN,
                sin: 0.0,
                cos: 1.0,
                age: 0,
            },
        }
    }

    /// The last step's error estimate (0 for the exact paper stepping).
    pub fn error_estimate(&self) -> f64 {
        match self {
            Dynamics::Paper(_) => 0.0,
            Dynamics::Flight(f) => f.error_estimate(),
        }
    }

    /// The sub-step size the next step starts from (0 for the exact paper stepping).
    pub fn step_size(&self) -> f64 {
        match self {
            Dynamics::Paper(_) => 0.0,
            Dynamics::Flight(f) => f.step_size(),
        }
    }

    /// Restore the carried sub-step size (ignored by the paper stepping).
    pub fn set_step_size(&mut self, h: f64) {
        if let Dynamics::Flight(f) = self {
            f.set_step_size(h);
        }
    }

    /// Restore the last step's error estimate (ignored by the paper stepping).
    pub fn set_error_estimate(&mut self, e: f64) {
        if let Dynamics::Flight(f) = self {
            f.set_error_estimate(e);
        }
    }

    /// Restore the paper response's carrier (ignored by forward flight).
    pub fn set_azimuth_carrier(&mut self, a: Azimuth) -> Result<(), ResponseError> {
        match self {
            Dynamics::Paper(r) => r.set_azimuth_carrier(a),
            Dynamics::Flight(_) => Ok(()),
        }
    }

    /// The paper response's load (forward flight takes the inputs themselves).
    pub fn set_load(&mut self, load: &LoadInputs) {
        if let Dynamics::Paper(r) = self {
            r.set_load(load);
        }
    }

    /// Advance from t by h.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), ResponseError> {
        match self {
            Dynamics::Paper(r) => r.step(t, h),
            Dynamics::Flight(f) => f.step(t, h),
        }
    }

    /// [`Dynamics::step`] within `budget` load points of forward flight's work
    /// ([`super::work`]; the paper's exact stepping costs none); returns the work spent.
    pub fn step_within(&mut self, t: f64, h: f64, budget: f64) -> Result<f64, ResponseError> {
        match self {
            Dynamics::Paper(r) => {
                r.step(t, h)?;
                Ok(0.0)
            }
            Dynamics::Flight(f) => f.step_within(t, h, budget),
        }
    }
}

/// The root loads (rotating components on e_r, e_t, n: the load the blade puts on the hub)
/// and their hub-frame form, from the shear, moments and radial force; the moment about the
/// hub centre adds r₀ e_r × F (`cone` = (sin β_p, cos β_p)). The shear, moments and radial force are on the blade's coned
/// triad (a, e_t, b), a = cos β_p e_r + sin β_p n, b = −sin β_p e_r + cos β_p n.
fn frame_loads(
    o: &mut Outputs,
    radial: f64,
    psi: f64,
    (s, c): (f64, f64),
    (root_offset, (sb, cb)): (f64, (f64, f64)),
    clockwise: bool,
) {
    let cone = |a: f64, t: f64, b: f64| [cb * a - sb * b, t, sb * a + cb * b];
    o.root_force = cone(radial, o.root_inplane_shear, o.root_shear);
    o.root_moment = cone(o.root_torque, -o.root_flap_moment, o.root_lag_moment);
    let tr = Triad::at(s, c);
    let f = tr.to_hub(o.root_force);
    let m = tr.to_hub(o.root_moment) + (tr.er * root_offset).cross(&f);
    let (f, m): (Vector3<f64>, Vector3<f64>) = if clockwise {
        (mirror_polar(f), mirror_axial(m))
    } else {
        (f, m)
    };
    o.hub_force = [f.x, f.y, f.z];
    o.hub_moment = [m.x, m.y, m.z];
    o.azimuth = crate::flight::frames::wrap_azimuth(psi);
}

/// Complete the paper response's order-0 outputs: the hover kinematics of Eq. 21 at the
/// probe stations (α = pitch − u_p/u_t, u_t = Ω r + V∞ sin ψ), the tip-path angles w(l)/l
/// and v(l)/l, and the frame loads.
///
/// `sc` = (sin ψ, cos ψ) at t: the response's carried azimuth when it is for t (no
/// trigonometry per output evaluation, ours for speed), else evaluated.
pub fn complete_paper(
    o: &mut Outputs,
    x: &PaperExtras,
    load: &LoadInputs,
    t: f64,
    sc: Option<(f64, f64)>,
) {
    let psi = x.omega * t + x.azimuth0;
    let sc = sc.unwrap_or_else(|| psi.sin_cos());
    let radius = x.root_offset + x.length;
    let gust = load.v_inf * sc.0;
    // The inflow ratio is uniform over the span (one division for the five probes).
    let inflow = if x.omega > 0.0 {
        load.inflow / (x.omega * radius)
    } else {
        0.0
    };
    for (k, f) in PROBES.iter().enumerate() {
        let r = x.root_offset + f * x.length;
        let ut = x.omega * r + gust;
        o.alpha[k] = if ut != 0.0 {
            load.pitch - load.inflow / ut
        } else {
            load.pitch
        };
        o.inflow[k] = inflow;
    }
    o.flap_angle = o.tip_w / x.length;
    o.lag_angle = o.tip_v / x.length;
    frame_loads(o, x.tension, psi, sc, (x.root_offset, x.cone), x.clockwise);
}

/// The forward-flight response's outputs in the model's form.
pub fn complete_flight(f: &FlightOutputs, psi: f64, root_offset: f64, clockwise: bool) -> Outputs {
    let mut o = f.base;
    o.alpha = f.alpha;
    o.inflow = f.inflow;
    o.flap_angle = f.flap_angle;
    o.lag_angle = f.lag_angle;
    frame_loads(
        &mut o,
        f.root_radial,
        psi,
        psi.sin_cos(),
        (root_offset, f.precone.sin_cos()),
        clockwise,
    );
    o
}

/// Every output as one array (the order of the fields of [`Outputs`], then the rotor's).
fn flatten(o: &ModelOutputs) -> Vec<f64> {
    let mut v = vec![
        o.tip_w,
        o.tip_w_dot,
        o.tip_theta,
        o.tip_theta_dot,
        o.root_shear,
        o.root_flap_moment,
        o.root_torque,
        o.aero_lift,
        o.pitch,
        o.tip_v,
        o.tip_v_dot,
        o.root_inplane_shear,
        o.root_lag_moment,
    ];
    for a in [o.root_force, o.root_moment, o.hub_force, o.hub_moment] {
        v.extend(a);
    }
    v.extend([o.flap_angle, o.lag_angle, o.azimuth]);
    v.extend(o.alpha);
    v.extend(o.inflow);
    v.push(o.error_estimate);
    let r = &o.rotor;
    for b in &r.blade {
        v.extend(b.to_array());
    }
    v.extend([r.thrust, r.ct, r.shaft_torque, r.power]);
    for a in [r.mbc_flap, r.mbc_lag, r.mbc_twist] {
        v.extend(a);
    }
    v
}

/// Length of [`flatten`]'s array.
const FLAT: usize = 39 + MAX_BLADES * BLADE_FIELDS + 4 + 12;

fn unflatten(v: &[f64]) -> ModelOutputs {
    let a3 = |k: usize| [v[k], v[k + 1], v[k + 2]];
    let a5 = |k: usize| [v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4]];
    let blade = Outputs {
        tip_w: v[0],
        tip_w_dot: v[1],
        tip_theta: v[2],
        tip_theta_dot: v[3],
        root_shear: v[4],
        root_flap_moment: v[5],
        root_torque: v[6],
        aero_lift: v[7],
        pitch: v[8],
        tip_v: v[9],
        tip_v_dot: v[10],
        root_inplane_shear: v[11],
        root_lag_moment: v[12],
        root_force: a3(13),
        root_moment: a3(16),
        hub_force: a3(19),
        hub_moment: a3(22),
        flap_angle: v[25],
        lag_angle: v[26],
        azimuth: v[27],
        alpha: a5(28),
        inflow: a5(33),
        error_estimate: v[38],
    };
    ModelOutputs {
        blade,
        rotor: {
            let at = 39 + MAX_BLADES * BLADE_FIELDS;
            let a4 = |k: usize| [v[k], v[k + 1], v[k + 2], v[k + 3]];
            RotorOutputs {
                blade: std::array::from_fn(|k| {
                    BladeOutputs::from_array(&v[39 + k * BLADE_FIELDS..])
                }),
                thrust: v[at],
                ct: v[at + 1],
                shaft_torque: v[at + 2],
                power: v[at + 3],
                mbc_flap: a4(at + 4),
                mbc_lag: a4(at + 8),
                mbc_twist: a4(at + 12),
            }
        },
    }
}

/// The `order`-th time derivative (1…3) of every output by one-sided differences over the
/// model stepped ahead (copies; the model is not moved): the four-point stencils
/// (−11y₀ + 18y₁ − 9y₂ + 2y₃)/(6δ), (2y₀ − 5y₁ + 4y₂ − y₃)/δ², (−y₀ + 3y₁ − 3y₂ + y₃)/δ³ with
/// δ = 2·10⁻⁴ s (ours: of order (Ωδ)^(4−order) relative for the rotor's harmonics). The
/// azimuth's derivative is Ω (its wrap is skipped); the error estimate's is 0. A step that
/// fails makes every value NaN (the FMI layer refuses a non-finite value with an error).
pub fn numerical_derivative(m: &super::Model, order: usize) -> ModelOutputs {
    const DELTA: f64 = 2e-4;
    let mut ys = Vec::with_capacity(4);
    let mut c = m.clone();
    ys.push(flatten(&c.outputs()));
    for _ in 0..3 {
        if c.step(DELTA).is_err() {
            return unflatten(&[f64::NAN; FLAT]);
        }
        ys.push(flatten(&c.outputs()));
    }
    let w: [f64; 4] = match order {
        1 => [-11.0 / 6.0, 3.0, -1.5, 1.0 / 3.0],
        2 => [2.0, -5.0, 4.0, -1.0],
        _ => [-1.0, 3.0, -3.0, 1.0],
    };
    let scale = DELTA.powi(order as i32);
    let d: Vec<f64> = (0..ys[0].len())
        .map(|j| (0..4).map(|k| w[k] * ys[k][j]).sum::<f64>() / scale)
        .collect();
    let mut o = unflatten(&d);
    o.azimuth = if order == 1 { m.params().omega } else { 0.0 };
    o.error_estimate = 0.0;
    o
}

/// The numerical derivative `num` with the paper response's exact fields from `exact`.
pub fn merge_exact(num: ModelOutputs, exact: Outputs) -> ModelOutputs {
    let blade = Outputs {
        root_force: num.root_force,
        root_moment: num.root_moment,
        hub_force: num.hub_force,
        hub_moment: num.hub_moment,
        flap_angle: num.flap_angle,
        lag_angle: num.lag_angle,
        azimuth: num.azimuth,
        alpha: num.alpha,
        inflow: num.inflow,
        error_estimate: 0.0,
        ..exact
    };
    ModelOutputs {
        blade,
        rotor: num.rotor,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// flatten/unflatten list every field of Outputs, each once: the lengths agree with the
    /// struct's size (a new field that is not listed fails) and distinct values survive the
    /// round trip in place.
    #[test]
    fn flatten_covers_every_output_once() {
        let n = flatten(&ModelOutputs::default()).len();
        assert_eq!(
            n * std::mem::size_of::<f64>(),
            std::mem::size_of::<ModelOutputs>()
        );
        let v: Vec<f64> = (0..n).map(|k| k as f64 + 0.5).collect();
        assert_eq!(flatten(&unflatten(&v)), v);
    }
}
