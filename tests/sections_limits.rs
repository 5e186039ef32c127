//! The sizes of a sections table (`src/blade/sections.rs`) are checked before any station is
//! analysed: the station count (at most `MAX_STATIONS`, under every sampling) and, under
//! `solver.property_sampling = exact`, the mesh its stations make. Each table here has a
//! station 1 the section analysis refuses (a layup with a ply angle `q`): the size error
//! being the one reported shows no station was analysed first.

use rotorblade::blade::sections::MAX_STATIONS;
use rotorblade::model::{Inputs, Model, Parameters};
use rotorblade::section::SectionSource;
use rotorblade::structure::fem::{MAX_ELEMENTS, Sampling};

const HEAD: &str = "span_fraction, chord, airfoil, shell_thickness, layup\n-, m, -, m, -\n";

/// A table of `n` stations evenly from 0 to 1, station 1 with a layup the analysis refuses;
/// written under the test's temporary directory as `name`.
fn table(name: &str, n: usize) -> std::path::PathBuf {
    let mut text = HEAD.to_string();
    for k in 0..n {
        let layup = if k == 0 { "[45/q]s" } else { "[45/-45]s" };
        let x = k as f64 / (n - 1) as f64;
        text += &format!("{x}, 0.27, NACA23012, 0.002, {layup}\n");
    }
    let dir =
        std::env::temp_dir().join(format!("rotorblade-sections-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn params(path: &std::path::Path, sampling: Sampling, elements: i32) -> Parameters {
    let mut p = Parameters::default();
    p.section.source = SectionSource::Airfoil;
    p.blade_properties = path.to_string_lossy().into_owned();
    p.property_sampling = sampling;
    p.elements = elements;
    p
}

fn error_of(p: Parameters) -> String {
    match Model::new(p, Inputs::default(), 0.0) {
        Ok(_) => panic!("the table was accepted"),
        Err(e) => e.0,
    }
}

/// One station more than the cap is refused under both samplings, at the line of the first
/// station past it (the header and units rows are lines 1–2, station k on line k + 2), with
/// the count; not the analysis' error of station 1.
#[test]
fn too_many_stations_are_refused_before_analysis() {
    let n = MAX_STATIONS + 1;
    let path = table("many.csv", n);
    for sampling in [Sampling::Exact, Sampling::Midpoint] {
        let e = error_of(params(&path, sampling, 40));
        let at = format!("many.csv:{}:1:", MAX_STATIONS + 3);
        assert!(e.contains(&at), "{sampling:?}: {e}");
        assert!(e.contains(&format!("{n} stations")), "{sampling:?}: {e}");
        assert!(
            e.contains(&format!("at most {MAX_STATIONS}")),
            "{sampling:?}: {e}"
        );
        assert!(!e.contains("layup"), "{sampling:?}: analysed first: {e}");
    }
}

/// Under `exact` a node at every station: `solver.elements` = MAX_ELEMENTS − 10 with 60
/// stations makes more than MAX_ELEMENTS elements (stations closer than a third of an element
/// to a uniform node replace it, the others add one), refused at station 1's line naming
/// `solver.elements` and the count; under `midpoint` the same table reaches the analysis
/// (station 1's layup error).
#[test]
fn a_mesh_too_large_is_refused_before_analysis() {
    let path = table("mesh.csv", 60);
    let elements = MAX_ELEMENTS as i32 - 10;
    let e = error_of(params(&path, Sampling::Exact, elements));
    assert!(e.contains("mesh.csv:3:1:"), "{e}");
    assert!(e.contains(&format!("solver.elements = {elements}")), "{e}");
    assert!(e.contains("60 stations"), "{e}");
    assert!(e.contains(&format!("more than {MAX_ELEMENTS}")), "{e}");
    assert!(!e.contains("layup"), "analysed first: {e}");
    let e = error_of(params(&path, Sampling::Midpoint, elements));
    assert!(e.contains("layup") && e.contains("station 1"), "{e}");
}
