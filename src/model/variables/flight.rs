//! The forward-flight rows of the variable table, appended after the real-blade
//! ones so that every earlier value reference stays.

use super::{Access, Causality as C, EnumType, Table, Variability as V};
use crate::model::{AeroModel, InflowKind, Input, RootKind};

/// `aero.model`.
pub static AERO_MODEL: EnumType = EnumType {
    name: "AeroModel",
    items: &[
        (
            "auto",
            "paper unless a forward-flight parameter or input is set at initialization",
        ),
        (
            "paper",
            "the paper's prescribed hover loads (Eqs. 21-25), stepped exactly",
        ),
        (
            "blade_element",
            "quasi-steady blade-element loads in forward flight with the blade's motion, Lawson Dormand-Prince 5(4)",
        ),
        (
            "none",
            "no aerodynamic load and no inflow (ground resonance, shake tests): the blade-element response with zero strip loads, the inertial, hub-motion, gravity, hinge and centrifugal loads kept",
        ),
    ],
};

/// `blade.root`.
pub static BLADE_ROOT: EnumType = EnumType {
    name: "BladeRoot",
    items: &[
        (
            "clamped",
            "hingeless: the root is clamped (the paper's blade)",
        ),
        (
            "hinged",
            "flap and lag hinges at hinge.offset with springs and a lag damper (articulated)",
        ),
    ],
};

/// `rotor.inflow`.
pub static INFLOW: EnumType = EnumType {
    name: "Inflow",
    items: &[
        (
            "uniform",
            "Glauert's uniform momentum inflow of the gross weight (Eq. 24 in hover)",
        ),
        (
            "pitt_peters",
            "Pitt-Peters three-state dynamic inflow driven by the rotor's own thrust and moments (inflow.state[1..3])",
        ),
        (
            "external",
            "lambda = nu_0 + (r/R)(nu_s sin psi + nu_c cos psi) from the inflow.nu inputs",
        ),
        (
            "momentum",
            "uniform inflow of the rotor's own current thrust: Glauert's momentum inflow reached by the first-order lag of the uniform Pitt-Peters row, M0 = 8/(3 pi) (state inflow.state[1])",
        ),
        (
            "auto",
            "momentum for rotor.blades >= 2, uniform for one blade and under aero.model = paper",
        ),
    ],
};

pub(super) fn enum_setter<T>(
    name: &'static str,
    from: fn(i32) -> Option<T>,
    v: i32,
) -> Result<T, String> {
    from(v).ok_or_else(|| format!("{name} = {v}: not one of the enumeration's values"))
}

pub(super) fn variables(t: &mut Table) {
    t.push(
        "aero.model",
        C::Parameter,
        V::Fixed,
        "",
        "aerodynamics and stepping: auto (the paper's hover model unless forward flight is asked for), paper, blade_element (forward flight), or none (no aerodynamic load, no inflow)",
        Access::Integer(
            |p| p.flight.model as i32,
            |p, v| {
                p.flight.model = enum_setter("aero.model", AeroModel::from_index, v)?;
                Ok(())
            },
        ),
    )
    .enumeration = Some(&AERO_MODEL);
    t.push(
        "blade.root",
        C::Parameter,
        V::Fixed,
        "",
        "root condition: clamped (hingeless) or hinged (flap and lag hinges)",
        Access::Integer(
            |p| p.flight.root as i32,
            |p, v| {
                p.flight.root = enum_setter("blade.root", RootKind::from_index, v)?;
                Ok(())
            },
        ),
    )
    .enumeration = Some(&BLADE_ROOT);
    t.real(
        "hinge.offset",
        "m",
        "radius of the flap and lag hinges (blade.root = hinged); the blade starts there",
        |p| p.flight.hinge_offset,
        |p, v| p.flight.hinge_offset = v,
    );
    t.real(
        "hinge.flap_stiffness",
        "N.m/rad",
        "flap hinge spring",
        |p| p.flight.flap_stiffness,
        |p, v| p.flight.flap_stiffness = v,
    );
    t.real(
        "hinge.lag_stiffness",
        "N.m/rad",
        "lag hinge spring",
        |p| p.flight.lag_stiffness,
        |p, v| p.flight.lag_stiffness = v,
    );
    t.real(
        "hinge.lag_damping",
        "N.m.s/rad",
        "lag damper at the lag hinge",
        |p| p.flight.lag_damping,
        |p, v| p.flight.lag_damping = v,
    );
    t.real(
        "blade.twist",
        "rad",
        "linear twist over the blade: pitch gains blade.twist * x/l",
        |p| p.flight.twist,
        |p, v| p.flight.twist = v,
    );
    t.push(
        "aero.tip_loss",
        C::Parameter,
        V::Fixed,
        "",
        "Prandtl's tip-loss factor on the lift (rotor.blades blades)",
        Access::Boolean(|p| p.flight.tip_loss, |p, v| p.flight.tip_loss = v),
    );
    t.push(
        "aero.airfoil_table",
        C::Parameter,
        V::Fixed,
        "",
        "airfoil table file (C81 or CSV of alpha, cl, cd, cm, Mach; docs/airfoil-tables.md), relative to the FMU's resources/ folder or absolute; empty: linear lift",
        Access::String(
            |p| &p.flight.airfoil_table,
            |p, v| p.flight.airfoil_table = v.to_string(),
        ),
    );
    t.real(
        "aero.drag_coefficient",
        "1",
        "profile drag coefficient c_d0 of linear lift (in-plane load)",
        |p| p.flight.drag_coefficient,
        |p, v| p.flight.drag_coefficient = v,
    );
    t.real(
        "aero.speed_of_sound",
        "m/s",
        "speed of sound (the airfoil table's Mach number)",
        |p| p.flight.speed_of_sound,
        |p, v| p.flight.speed_of_sound = v,
    );
    t.push(
        "rotor.inflow",
        C::Parameter,
        V::Fixed,
        "",
        "inflow model: uniform (the gross weight's), pitt_peters (whole rotor only), external (inflow.nu inputs), momentum (the rotor's own thrust, lagged) or auto (momentum for rotor.blades >= 2, else uniform)",
        Access::Integer(
            |p| p.flight.inflow as i32,
            |p, v| {
                p.flight.inflow = enum_setter("rotor.inflow", InflowKind::from_index, v)?;
                Ok(())
            },
        ),
    )
    .enumeration = Some(&INFLOW);
    t.push(
        "rotor.clockwise",
        C::Parameter,
        V::Fixed,
        "",
        "the rotor turns clockwise seen from above (the mirror image of the counter-clockwise one)",
        Access::Boolean(|p| p.flight.clockwise, |p, v| p.flight.clockwise = v),
    );
    t.push(
        "rotor.blades",
        C::Parameter,
        V::Fixed,
        "",
        "number of blades N of the rotor, all in this one unit: identical blades at psi_k = psi + 2 pi (k-1)/N sharing the structure and modes, each with its own state and blade[k].* outputs, their loads summed at the hub (also the blade count of Prandtl's tip loss)",
        Access::Integer(
            |p| p.flight.blades,
            |p, v| {
                p.flight.blades = v;
                Ok(())
            },
        ),
    );
    t.push(
        "aero.elastic_twist",
        C::Parameter,
        V::Fixed,
        "",
        "forward flight: the elastic twist enters the angle of attack (off as in the paper: the paper's blade, its aerodynamic centre 0.0555 m ahead of the elastic axis, diverges in torsion with it)",
        Access::Boolean(|p| p.flight.elastic_twist, |p, v| p.flight.elastic_twist = v),
    );
    t.real(
        "solver.tolerance",
        "1",
        "relative local error accepted per sub-step: forward flight (the embedded estimate of Lawson's Dormand-Prince 5(4) pair, adaptive solver.substeps = 0) and the hover stepping with aero.damping under a gust (step doubling of the exponential midpoint rule)",
        |p| p.flight.tolerance,
        |p, v| p.flight.tolerance = v,
    );
    for k in Input::ALL {
        if k.is_flight() {
            t.input(k);
        }
    }
    for i in 0..3 {
        let n = i + 1;
        t.output_indexed(
            &format!("root.force[{n}]"),
            "N",
            &format!(
                "root force the blade puts on the hub, rotating frame {} component",
                [
                    "radial (e_r, outward)",
                    "in-plane (e_t, direction of rotation)",
                    "normal (n, up the shaft)"
                ][i]
            ),
            |o, i| o.root_force[i],
            i,
        );
    }
    for i in 0..3 {
        let n = i + 1;
        t.output_indexed(
            &format!("root.moment[{n}]"),
            "N.m",
            &format!(
                "root moment the blade puts on the hub, rotating frame {} component",
                [
                    "about e_r (torque, nose up)",
                    "about e_t (minus the flap moment)",
                    "about n (lag moment)"
                ][i]
            ),
            |o, i| o.root_moment[i],
            i,
        );
    }
    for i in 0..3 {
        let n = i + 1;
        let axis = ["x (forward)", "y (starboard)", "z (down)"][i];
        t.output_indexed(
            &format!("hub.force[{n}]"),
            "N",
            &format!("the blade's force on the hub, hub frame {axis}"),
            |o, i| o.hub_force[i],
            i,
        );
    }
    for i in 0..3 {
        let n = i + 1;
        let axis = ["x (roll)", "y (pitch)", "z (yaw)"][i];
        t.output_indexed(
            &format!("hub.moment[{n}]"),
            "N.m",
            &format!("the blade's moment about the hub centre, hub frame {axis}"),
            |o, i| o.hub_moment[i],
            i,
        );
    }
    t.output(
        "root.flap_angle",
        "rad",
        "flap angle beta: the slope at the hinge (hinged) or w(l)/l (clamped), up",
        |o| o.flap_angle,
    );
    t.output(
        "root.lag_angle",
        "rad",
        "lag angle: the lag slope at the hinge (hinged) or v(l)/l (clamped), in the direction of rotation",
        |o| o.lag_angle,
    );
    t.output(
        "blade.azimuth",
        "rad",
        "azimuth psi = rotor.omega t + rotor.azimuth wrapped to [0, 2 pi), from the tail in the direction of rotation",
        |o| o.azimuth,
    );
    for (i, f) in crate::flight::PROBES.iter().enumerate() {
        t.output_indexed(
            &format!("aero.alpha[{}]", i + 1),
            "rad",
            &format!("angle of attack at x/l = {f}"),
            |o, i| o.alpha[i],
            i,
        );
    }
    for (i, f) in crate::flight::PROBES.iter().enumerate() {
        t.output_indexed(
            &format!("aero.inflow_ratio[{}]", i + 1),
            "1",
            &format!("inflow ratio U_P/(Omega R) at x/l = {f} (positive down through the disc)"),
            |o, i| o.inflow[i],
            i,
        );
    }
    t.output(
        "solver.error_estimate",
        "1",
        "forward flight: the last step's largest local error estimate relative to the modal state (0 for the paper's exact stepping)",
        |o| o.error_estimate,
    );
}
