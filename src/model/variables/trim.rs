//! The trim's rows of the variable table, appended after the rotor's so that no
//! value reference moves: `trim.mode`, `trim.thrust_target` and the trimmed controls.

use super::flight::enum_setter;
use super::{Access, Causality as C, EnumType, Table, Variability as V};
use crate::model::TrimMode;

/// `trim.mode`.
pub static TRIM_MODE: EnumType = EnumType {
    name: "TrimMode",
    items: &[
        ("none", "the pitch controls are the inputs alone"),
        (
            "thrust_and_moments",
            "collective and cyclics solved at initialization for trim.thrust_target and zero mean hub roll and pitch moments, the blades started on their periodic orbit",
        ),
    ],
};

pub(super) fn variables(t: &mut Table) {
    t.push(
        "trim.mode",
        C::Parameter,
        V::Fixed,
        "",
        "rotor trim: none, or thrust_and_moments (selects the blade-element response; the trimmed controls are added to the rotor.collective and cyclic inputs)",
        Access::Integer(
            |p| p.flight.trim as i32,
            |p, v| {
                p.flight.trim = enum_setter("trim.mode", TrimMode::from_index, v)?;
                Ok(())
            },
        ),
    )
    .enumeration = Some(&TRIM_MODE);
    t.real(
        "trim.thrust_target",
        "N",
        "rotor thrust T* the trim solves for (all rotor.blades blades; default the default aero.gross_weight); under trim the uniform inflow is this thrust's, sqrt(T*/(2 rho A_d))",
        |p| p.flight.thrust_target,
        |p, v| p.flight.thrust_target = v,
    );
    let controls: [(&str, &str); 3] = [
        (
            "trim.collective",
            "trimmed collective theta_0, added to the base pitch with rotor.collective (0 unless trim.mode = thrust_and_moments)",
        ),
        (
            "trim.cyclic_cos",
            "trimmed lateral cyclic theta_1c, added to rotor.cyclic_cos (0 unless trim.mode = thrust_and_moments)",
        ),
        (
            "trim.cyclic_sin",
            "trimmed longitudinal cyclic theta_1s, added to rotor.cyclic_sin (0 unless trim.mode = thrust_and_moments)",
        ),
    ];
    for (i, (name, desc)) in controls.into_iter().enumerate() {
        t.calculated(name, true, "rad", desc, |m, i| m.derived().trim[i], i);
    }
}
