//! documentation/index.html, generated from the same variable table as the XML, with the
//! validation table computed by the model itself at packaging time, the cross-section drawn
//! from the section analysis, the enumerations, how to use the FMU from fmpy, libcosim and C,
//! the version and the licence. Numbers are written for people (`doc_format::human`).

use crate::fmi::description::guid;
use crate::fmi::doc_format::{GROUPS, enumeration_users, start_text};
use crate::model::variables::{ENUM_TYPES, variables};
use crate::model::{Inputs, Model, Parameters, PitchMode};
use crate::section::PROFILE_POINTS;
use crate::section::geometry::AirfoilSection;
use crate::structure::fem::ModeKind;
use std::fmt::Write;

/// The paper's Tables 5 and 6, as printed (reference values for the validation table only):
/// (name, analytical, 3-D FE).
const TABLE5: [(&str, f64, f64); 6] = [
    ("f1b", 0.69, 0.65),
    ("f2b", 4.33, 4.04),
    ("f3b", 12.13, 11.27),
    ("f1t", 35.64, 31.36),
    ("f2t", 106.92, 93.93),
    ("f3t", 178.0, 157.10),
];
const TABLE6: [(&str, f64, f64); 3] = [
    ("f1b", 7.77, 7.27),
    ("f2b", 18.54, 18.06),
    ("f3b", 32.30, 30.17),
];

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const INTRO: &str = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>RotorBlade</title>\n\
<style>body{font-family:sans-serif;max-width:72em;margin:auto;padding:0 1em}table{border-collapse:collapse}\
td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}td.n{text-align:right}code{white-space:nowrap}</style></head><body>\n\
<h1>RotorBlade</h1>\n<p><img src=\"../model.png\" alt=\"cross-section of the default blade\" \
width=\"960\" height=\"200\" style=\"max-width:100%;height:auto\"></p>\n<p>An FMI 2.0 unit (Co-Simulation and Model Exchange) of a Bo 105 composite helicopter rotor \
blade: fibreglass-epoxy shell over a Rohacell/honeycomb core, NACA 23012, after <i>Vibration analysis of a \
composite helicopter rotor blade at hovering condition</i>. The picture (<code>model.png</code>) is the \
default blade's cross-section as the <code>airfoil</code> source builds it: shell (blue), Rohacell (light) and \
honeycomb (darker) core, centroid (black), shear centre (magenta), centre of mass (green).</p>\n\
<h2>The model</h2><ul>\
<li><b>Section</b> (<code>section.source</code>): classical lamination theory of the ply layup, E<sub>shell</sub> \
(Eq. 1), G<sub>shell</sub> (Eq. 11); the sandwich section, E<sub>core</sub> (Eq. 4), neutral axis (Eqs. 5&ndash;7), \
D<sub>b</sub> (Eqs. 8&ndash;10, with Eq. 3 for the shell under <code>airfoil</code>), D<sub>t</sub> (Eqs. 12&ndash;13), \
&rho;A (Eq. 15); from the paper's listed areas and inertias (<code>published</code>), from the NACA geometry with \
Bredt&ndash;Batho and Saint-Venant torsion constants (or, with <code>section.torsion = fe</code>, the 2-D \
finite-element Saint-Venant torsion of the bonded shell and core) and the thin-wall shear centre \
(<code>airfoil</code>), or given \
(<code>direct</code>).</li>\
<li><b>Structure</b>: a coupled flap-bending&ndash;torsion finite-element beam derived from the kinetic and strain \
energies (Eqs. 16&ndash;19 in one consistent sign convention): Hermite cubic w, quadratic &theta;, mass coupling \
through e (w &minus; e&theta;), centrifugal tension with the root offset (Eq. 20 corrected), the propeller moment \
and the rotating CG-offset coupling; clamped root (Eqs. 28&ndash;29). Mass-normalised coupled modes, classified by \
kinetic-energy share. Beside it, the paper's closed forms: Eqs. 43&ndash;44 at rest, Eq. 45 (an assumed-mode \
approximation, Table 4) for rotating bending.</li>\
<li><b>Aerodynamics</b>: blade-element lift and moment (Eqs. 21&ndash;24), trim of the base pitch to Eq. 25 \
(<code>rotor.pitch_mode = trim</code>); optionally the flap velocity in the inflow (<code>aero.damping</code>).</li>\
<li><b>Response</b>: the normal-mode solution (Eqs. 46&ndash;49) done exactly: each communication step is \
advanced by the matrix exponential of the modal equations with their forcing (constant, sin &Omega;t, cos 2&Omega;t), \
so results do not depend on the step size; the quasi-static residual of the truncated modes is added; root loads \
by force summation. Initial shape Eqs. 30&ndash;31.</li></ul>\n\
<p>SI units; angles in rad, frequencies in Hz. x runs from root (0) to tip (l); w is flap deflection (up), \
&theta; twist about the shear centre (nose-up); e is positive when the centre of mass is aft of the shear \
centre.</p>\n";

const LIMITS: &str = "<h2>Limitations</h2><ul>\
<li>The paper's blade: flap bending and torsion only, one uniform section. A real blade \
(<code>blade.properties</code>): flap, lag and torsion with every property varying along the span, the axial \
field condensed out, Coriolis left out of the eigenproblem (as BModes) and of the time response; the lag outputs \
<code>tip.v</code>, <code>root.lag_moment</code>, <code>root.inplane_shear</code>; not yet: in-plane aerodynamic \
loads. Linear, small deflections.</li>\
<li>The aerodynamic moment acts about the elastic axis at the \
arm of Eq. 22; quasi-steady, linear, unstalled lift (|pitch| &le; 0.35 rad); uniform hover inflow (Eq. 24, or \
a host's own through <code>aero.inflow_delta</code>); elastic twist does not change the angle of attack (as in \
the paper).</li>\
<li>Trim needs dynamic pressure: at <code>rotor.omega</code> = 0 use <code>rotor.pitch_mode = fixed</code>.</li>\
<li>The <code>airfoil</code> section's torsion constants: by default thin-wall/solid-section estimates; the \
exact 2-D solution (<code>section.torsion = fe</code>) lies 2.6 % (shell) and 5 % (core) above them and both lie \
above the paper's CAD values (by 17 % and 14 % for the 2-D solution), so the airfoil source's f1t is above \
Table 5's. The shear centre neglects the core.</li>\
<li>Model Exchange declares 2 &times; 40 continuous states; modes past <code>solver.modes</code> stay at zero.</li>\
<li>With <code>aero.damping</code> and a gust (V&infin; &ne; 0) the periodic part of the damping is integrated to \
second order (exponential midpoint), not exactly.</li></ul>\n";

fn validation(html: &mut String) {
    let spin = Model::new(Parameters::default(), Inputs::default(), 0.0);
    let rest = Model::new(
        Parameters {
            omega: 0.0,
            pitch_mode: PitchMode::Fixed,
            ..Parameters::default()
        },
        Inputs::default(),
        0.0,
    );
    let (Ok(spin), Ok(rest)) = (spin, rest) else {
        html.push_str(
            "<p>(validation table unavailable: the default model failed to initialize)</p>\n",
        );
        return;
    };
    let pct = |a: f64, b: f64| 100.0 * (a - b) / b;
    html.push_str("<h2>Validation: the paper's Tables 5 and 6 (computed at packaging)</h2>\n\
<p>Published section, 40 elements. Our finite elements solve the same 1-D equations as the paper's analytical \
column; its FE column is a 3-D shell/solid model, a different structure.</p>\n\
<table><tr><th></th><th>paper analytical</th><th>paper 3-D FE</th><th>ours, closed form</th><th>ours, FE</th><th>FE vs analytical</th></tr>\n");
    let d = rest.derived();
    let (bending, torsion) = (
        rest.kind_frequencies(ModeKind::Bending),
        rest.kind_frequencies(ModeKind::Torsion),
    );
    for (i, (name, ana, fe3)) in TABLE5.iter().enumerate() {
        let (closed, fe) = if i < 3 {
            (d.paper.bending[i], bending[i])
        } else {
            (d.paper.torsion[i - 3], torsion[i - 3])
        };
        let _ = writeln!(
            html,
            "<tr><td>{name}, &Omega; = 0</td><td class=n>{ana:.2}</td><td class=n>{fe3:.2}</td><td class=n>{closed:.3}</td><td class=n>{fe:.3}</td><td class=n>{:+.2} %</td></tr>",
            pct(fe, *ana)
        );
    }
    let d = spin.derived();
    let bending = spin.kind_frequencies(ModeKind::Bending);
    for (i, (name, ana, fe3)) in TABLE6.iter().enumerate() {
        let _ = writeln!(
            html,
            "<tr><td>{name}, &Omega; = 44.5 rad/s</td><td class=n>{ana:.2}</td><td class=n>{fe3:.2}</td><td class=n>{:.3}</td><td class=n>{:.3}</td><td class=n>{:+.2} %</td></tr>",
            d.paper.bending[i],
            bending[i],
            pct(bending[i], *ana)
        );
    }
    let _ = writeln!(
        html,
        "</table>\n<p>Eq. 45 lies above the converged beam (it is an assumed-mode approximation). Trim pitch \
{:.3}&deg; (the paper states 0.5&deg;, which gives a lift of {:.0} N instead of the {:.1} N target).</p>",
        d.pitch_trim.to_degrees(),
        Parameters::default().blade_element().total_lift(
            0.5f64.to_radians(),
            d.inflow_hover,
            Parameters::default().omega,
            0.0
        ),
        Parameters::default().lift_target
    );
}

fn section_svg(html: &mut String) {
    let p = Parameters::default();
    let s = &p.section;
    let Ok(air) = AirfoilSection::new(
        &s.airfoil,
        s.chord,
        s.shell_thickness,
        s.rohacell_to,
        PROFILE_POINTS,
    ) else {
        return;
    };
    let mut airfoil_inputs = s.clone();
    airfoil_inputs.source = crate::section::SectionSource::Airfoil;
    let Ok(sec) = airfoil_inputs.analyse() else {
        return;
    };
    // 1 m = 3000 px; y up.
    let k = 3000.0;
    let (w, h, ox, oy) = (s.chord * k + 40.0, 180.0, 20.0, 100.0);
    let pts = |poly: &[[f64; 2]]| {
        poly.iter()
            .map(|q| format!("{:.1},{:.1}", ox + q[0] * k, oy - q[1] * k))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let _ = write!(
        html,
        "<h2>Cross-section (<code>airfoil</code> source, defaults)</h2>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\n\
<polygon points=\"{}\" fill=\"#4a7ab0\"/>\n<polygon points=\"{}\" fill=\"#f3d9a4\"/>\n",
        pts(&air.outer.polygon()),
        pts(&air.inner.polygon())
    );
    let xs = ox + s.rohacell_to * s.chord * k;
    let _ = writeln!(
        html,
        "<line x1=\"{xs:.1}\" y1=\"{:.1}\" x2=\"{xs:.1}\" y2=\"{:.1}\" stroke=\"#7a5\" stroke-dasharray=\"3,2\"/>",
        oy - 0.02 * k,
        oy + 0.015 * k
    );
    let na = oy - sec.neutral_axis * k;
    let _ = writeln!(
        html,
        "<line x1=\"{ox}\" y1=\"{na:.1}\" x2=\"{:.1}\" y2=\"{na:.1}\" stroke=\"#c33\" stroke-width=\"0.8\"/>",
        ox + s.chord * k
    );
    let mark = |html: &mut String, x: f64, y: f64, colour: &str, label: &str, dy: f64| {
        let (cx, cy) = (ox + x * k, oy - y * k);
        let _ = writeln!(
            html,
            "<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"4\" fill=\"{colour}\"/><text x=\"{cx:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\">{label}</text>",
            cy + dy
        );
    };
    mark(html, air.solid.cx, air.solid.cy, "#000", "centroid", -10.0);
    mark(
        html,
        sec.x_shear_centre,
        air.cell.shear_centre[1],
        "#c0c",
        "shear centre",
        22.0,
    );
    mark(
        html,
        sec.x_mass_centre,
        air.solid.cy,
        "#080",
        "mass centre",
        38.0,
    );
    let _ = writeln!(
        html,
        "</svg>\n<p>Shell (blue, {:.1} mm), Rohacell forward of x/c = {:.3} and honeycomb aft (tan, dashed split), \
neutral axis (red), section centroid, shear centre and centre of mass (e = {:.4} m from the shear centre).</p>",
        s.shell_thickness * 1e3,
        s.rohacell_to,
        sec.beam.offset()
    );
}

const USAGE: &str = "<h2>How to use it</h2>\n\
<p><b>fmpy</b> (Python; Co-Simulation or Model Exchange; enumerations by their number):</p>\n\
<pre><code>import fmpy\n\
r = fmpy.simulate_fmu(\"RotorBlade.fmu\", output=[\"tip.w\", \"root.shear\"], output_interval=1e-3)\n\
me = fmpy.simulate_fmu(\"RotorBlade.fmu\", fmi_type=\"ModelExchange\", output=[\"tip.w\"])\n\
# at rest: trim has no dynamic pressure, choose the fixed pitch (rotor.pitch_mode = fixed = 2)\n\
f = fmpy.simulate_fmu(\"RotorBlade.fmu\", stop_time=1e-3,\n\
                      start_values={\"rotor.omega\": 0.0, \"rotor.pitch_mode\": 2},\n\
                      output=[\"freq.bending[1]\", \"freq.torsion[1]\"])</code></pre>\n\
<p><b>libcosim</b> (Open Simulation Platform, through libcosimpy; step size in nanoseconds; libcosim does \
not set FMI 2 enumerations, so <code>section.source</code> and <code>rotor.pitch_mode</code> keep their \
defaults):</p>\n\
<pre><code>from libcosimpy.CosimExecution import CosimExecution\n\
from libcosimpy.CosimObserver import CosimObserver\n\
from libcosimpy.CosimSlave import CosimLocalSlave\n\
execution = CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms\n\
blade = execution.add_local_slave(CosimLocalSlave(fmu_path=\"/abs/path/RotorBlade.fmu\", instance_name=\"blade\"))\n\
observer = CosimObserver.create_last_value()\n\
execution.add_observer(observer=observer)\n\
execution.step(2000)  # 2 s\n\
vr = TIP_W_VR  # the value reference of tip.w (modelDescription.xml)\n\
print(observer.last_real_values(blade, [vr]))</code></pre>\n\
<p><b>C / C++</b>, without FMI: the native library <code>librotorblade</code> and <code>rotorblade.h</code> \
from the source repository (<code>make install PREFIX=/opt/rotorblade</code>, then \
<code>pkg-config --cflags --libs rotorblade</code> or CMake <code>find_package(RotorBlade)</code>):</p>\n\
<pre><code>#include &lt;rotorblade.h&gt;\n\
rb_config *cfg = rb_config_new();\n\
if (rb_config_set_real(cfg, \"blade.length\", 5.0) != RB_STATUS_OK) puts(rb_last_error());\n\
rb_instance *blade = NULL;\n\
rb_instance_new(cfg, 0.0, &amp;blade);\n\
rb_inputs in = rb_inputs_default();   /* V_inf = 0.5 m/s, as the FMU's start values */\n\
rb_instance_set_inputs(blade, &amp;in);\n\
rb_outputs out;\n\
for (int k = 0; k &lt; 2000; ++k) rb_instance_step(blade, 1e-3);\n\
rb_instance_outputs(blade, &amp;out);\n\
rb_instance_free(blade);\n\
rb_config_free(cfg);</code></pre>\n\
<p>A four-blade rotor is four instances at <code>rotor.azimuth</code> = 0, &pi;/2, &pi;, 3&pi;/2. \
<code>rotor.omega</code> is tunable: changed at a communication point, the modes are re-solved and the modal \
state carried over.</p>\n";

fn enumerations(html: &mut String) {
    html.push_str("<h2>Enumerations</h2>\n<p>FMI 2 enumeration values, numbered from 1.</p>\n");
    for e in ENUM_TYPES {
        let users = enumeration_users(e)
            .iter()
            .map(|n| format!("<code>{}</code>", escape(n)))
            .collect::<Vec<_>>()
            .join(", ");
        let _ = writeln!(
            html,
            "<h3 id=\"enum-{0}\">{0} ({users})</h3>\n<table><tr><th>value</th><th>item</th><th>meaning</th></tr>",
            e.name
        );
        for (i, (item, meaning)) in e.items.iter().enumerate() {
            let _ = writeln!(
                html,
                "<tr><td class=n>{}</td><td><code>{item}</code></td><td>{}</td></tr>",
                i + 1,
                escape(meaning)
            );
        }
        html.push_str("</table>\n");
    }
}

fn about(html: &mut String) {
    let _ = writeln!(
        html,
        "<h2>About</h2>\n<table>\
<tr><th>version</th><td>{}</td></tr>\
<tr><th>licence</th><td>MIT (see LICENSE in the source repository)</td></tr>\
<tr><th>author</th><td>The RotorBlade contributors</td></tr>\
<tr><th>GUID</th><td><code>{}</code></td></tr>\
<tr><th>FMI</th><td>2.0, Co-Simulation and Model Exchange, <code>binaries/linux64</code></td></tr></table>\n\
<p>In the source repository, <code>docs/</code> holds the interface contract (INTERFACE.md), every \
variable (variables.md), the model and its equations (model.md), the validation tables and how each was \
obtained (validation.md) and the known differences from the paper (paper-differences.md).</p>",
        env!("CARGO_PKG_VERSION"),
        guid()
    );
}

/// The Campbell diagram of the shipped NREL 5 MW blade ([`crate::fmi::campbell`]).
fn campbell(html: &mut String) {
    html.push_str("<h2>Real blades: Campbell diagram of the NREL 5 MW blade</h2>\n");
    match crate::fmi::campbell::nrel5mw_svg() {
        Ok(svg) => html.push_str(&svg),
        Err(e) => {
            let _ = writeln!(
                html,
                "<p>Campbell diagram unavailable: {}</p>",
                escape(&e.0)
            );
        }
    }
    html.push_str(
        "<p>The blade file <code>blades/nrel5mw_csv/nrel5mw_blade.csv</code> (shipped under \
<code>resources/</code>: OpenFAST's BeamDyn properties of the blade, with its torsion stiffness and inertias) \
with <code>blade.length</code> = 61.5 m, <code>blade.root_offset</code> = 1.5 m, <code>rotor.precone</code> = \
&minus;2.5&deg;, pitch 0, swept over <code>rotor.omega</code>: flap (circles), lag (squares) and torsion \
(triangles) told apart by <code>modes.kind</code>, each kind's modes joined in order, the dashed lines n per \
rev. Free vibration as BModes solves it: undamped, Coriolis left out of the eigenproblem.</p>\n",
    );
}

/// The documentation page.
pub fn index_html() -> String {
    let mut html = String::from(INTRO);
    about(&mut html);
    let tip_w = crate::model::variables::by_name("tip.w").map_or(0, |v| v.vr);
    html.push_str(&USAGE.replace("TIP_W_VR", &tip_w.to_string()));
    validation(&mut html);
    section_svg(&mut html);
    campbell(&mut html);
    html.push_str(LIMITS);
    enumerations(&mut html);
    for (title, causality) in GROUPS {
        let _ = writeln!(
            html,
            "<h2>{title}</h2>\n<table><tr><th>name</th><th>unit</th><th>default</th><th>variability</th><th>meaning</th></tr>"
        );
        for v in variables().iter().filter(|v| v.causality == causality) {
            let _ = writeln!(
                html,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{:?}</td><td>{}</td></tr>",
                escape(&v.name),
                escape(v.unit),
                escape(&start_text(v)),
                v.variability,
                escape(&v.description)
            );
        }
        html.push_str("</table>\n");
    }
    html.push_str("</body></html>\n");
    html
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every variable of the table appears on the page, and the validation table was computed.
    #[test]
    fn page_lists_every_variable_and_the_validation() {
        let html = index_html();
        for v in variables() {
            assert!(
                html.contains(&format!("<code>{}</code>", escape(&v.name))),
                "{}",
                v.name
            );
        }
        assert!(html.contains("f1t, &Omega; = 0") && html.contains("<svg"));
        assert!(html.contains("Campbell diagram of the NREL 5 MW blade"));
        assert!(!html.contains("unavailable"));
        // Enumeration items with their numbers, the version, numbers for people.
        assert!(html.contains("<td class=n>2</td><td><code>fixed</code>"));
        assert!(html.contains("<td class=n>2</td><td><code>airfoil</code>"));
        assert!(html.contains(env!("CARGO_PKG_VERSION")) && html.contains("MIT"));
        assert!(html.contains("45 × 10⁹ Pa") && html.contains("(0.5°)"));
        assert!(!html.contains("45000000000") && !html.contains("0.008726646259971648"));
    }
}
