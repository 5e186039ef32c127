//! Values of a blade file outside what the model can take: refused where they stand in the
//! file (path, line, column, the file's field and the value in short form), in the parser
//! and through the model, instead of a failure of the structure or a check of an FMI
//! parameter the user never set. On edited copies of
//! `tests/data/blades/pybmodes_03_rotating_uniform_blade` (a two-station uniform blade).

mod blade_common;
use blade_common::*;
use rotorblade::blade::{BladeTable, Columns};
use rotorblade::model::{Inputs, Model, Parameters};
use std::path::{Path, PathBuf};

const BMI: &str = "pybmodes_03_rotating_uniform_blade/rotating_blade.bmi";
const SEC: &str = "pybmodes_03_rotating_uniform_blade/rotating_blade_sec_props.dat";
const BMI_MEM: &str = "/m/rotating_blade.bmi";
const SEC_MEM: &str = "/m/rotating_blade_sec_props.dat";

/// A fresh folder with the two files, `bmi` and `sec` as given.
fn on_disk(tag: &str, bmi: &str, sec: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("rb_values_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let b = dir.join("rotating_blade.bmi");
    std::fs::write(&b, bmi).unwrap();
    std::fs::write(dir.join("rotating_blade_sec_props.dat"), sec).unwrap();
    (dir, b)
}

/// The model's initialization error with `blade.properties = path` (a small mesh).
fn model_error(path: &Path) -> String {
    let params = Parameters {
        blade_properties: path.display().to_string(),
        elements: 8,
        modes: 4,
        ..Parameters::default()
    };
    match Model::new(params, Inputs::default(), 0.0) {
        Ok(_) => panic!("{} initialized, an error was expected", path.display()),
        Err(e) => e.0,
    }
}

fn has_all(text: &str, words: &[&str]) {
    for w in words {
        assert!(text.contains(w), "'{w}' not in: {text}");
    }
    assert!(text.len() < 600, "{} characters: {text}", text.len());
}

#[test]
fn the_unedited_files_initialize() {
    let (dir, b) = on_disk("plain", &text(BMI), &text(SEC));
    let params = Parameters {
        blade_properties: b.display().to_string(),
        elements: 8,
        modes: 4,
        ..Parameters::default()
    };
    Model::new(params, Inputs::default(), 0.0).expect("the published files");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn hub_conn_other_than_cantilevered_is_refused_by_name() {
    let t = text(BMI);
    for (v, what) in [
        ("2", "free-free"),
        ("3", "axial and torsion"),
        ("4", "pinned-free"),
    ] {
        let bad = edit(&t, 13, "1 ", &format!("{v} "));
        let e = err(&[(BMI_MEM, &bad), (SEC_MEM, &text(SEC))]);
        assert_at(
            &e,
            BMI_MEM,
            13,
            1,
            &[
                &format!("hub_conn = {v}"),
                what,
                "only hub_conn = 1",
                "cantilevered",
            ],
        );
    }
}

#[test]
fn a_stiffness_or_mass_of_1e300_is_refused_at_its_cell() {
    let sec = text(SEC);
    for (from, field) in [
        ("1.0e8", "flap_stiffness"),
        ("100.0", "mass"),
        ("1.0e9", "lag_stiffness"),
        ("1.0e10", "axial_stiffness"),
    ] {
        let bad = edit(&sec, 6, from, "1e300");
        let c = col(&bad, 6, "1e300");
        let e = err(&[(BMI_MEM, &text(BMI)), (SEC_MEM, &bad)]);
        assert_at(
            &e,
            SEC_MEM,
            6,
            c,
            &[
                &format!("{field} = 1e300"),
                "physically meaningful",
                "station 1",
            ],
        );
        // Through the model: the file, its line and column, not the eigen solver's failure.
        let (dir, b) = on_disk("huge", &text(BMI), &bad);
        let m = model_error(&b);
        let sec_path = dir.join("rotating_blade_sec_props.dat");
        has_all(
            &m,
            &[
                "blade.properties",
                &format!("{}:6:{c}", sec_path.display()),
                &format!("{field} = 1e300"),
            ],
        );
        assert!(!m.contains("converge") && !m.contains("definite"), "{m}");
        std::fs::remove_dir_all(dir).unwrap();
    }
    // At the top of the ranges (a direction held rigid, a heavy section) the model builds.
    let mut top = edit(&sec, 6, "1.0e10", "1e20");
    top = edit(&top, 7, "1.0e10", "1e20");
    top = edit(&top, 6, "1.0e5", "1e20");
    top = edit(&top, 7, "1.0e5", "1e20");
    let (dir, b) = on_disk("top", &text(BMI), &top);
    let params = Parameters {
        blade_properties: b.display().to_string(),
        elements: 8,
        modes: 4,
        ..Parameters::default()
    };
    Model::new(params, Inputs::default(), 0.0).expect("stiffnesses of 1e20");
    std::fs::remove_dir_all(dir).unwrap();
    // A tiny stiffness is as meaningless (and as fatal to the solve).
    let bad = edit(&sec, 6, "1.0e8", "1e-300");
    let e = err(&[(BMI_MEM, &text(BMI)), (SEC_MEM, &bad)]);
    assert_at(
        &e,
        SEC_MEM,
        6,
        col(&bad, 6, "1e-300"),
        &["1e-300", "between"],
    );
}

#[test]
fn a_table_as_arrays_gets_the_same_ranges() {
    let x = [0.0, 1.0];
    let ok = [100.0, 100.0];
    let huge = [100.0, 1e300];
    let e = BladeTable::from_columns(&Columns {
        span_fraction: &x,
        mass: &ok,
        flap_stiffness: &huge,
        lag_stiffness: &ok,
        ..Columns::default()
    })
    .unwrap_err();
    assert_eq!(e.index, 1);
    assert!(e.to_string().contains("flap_stiffness[1]"), "{e}");
    assert!(e.message.contains("1e300"), "{e}");
}

#[test]
fn a_bmi_rotor_speed_of_1e7_rpm_is_refused_at_rot_rpm() {
    let bad = edit(&text(BMI), 7, "57.295780", "1e7");
    let e = err(&[(BMI_MEM, &bad), (SEC_MEM, &text(SEC))]);
    assert_at(
        &e,
        BMI_MEM,
        7,
        1,
        &["rot_rpm = 1e7", "m/s", "radius = 31.623"],
    );
    let (dir, b) = on_disk("rpm", &bad, &text(SEC));
    let m = model_error(&b);
    has_all(&m, &[&format!("{}:7:1", b.display()), "rot_rpm = 1e7"]);
    assert!(!m.contains("definite"), "{m}");
    std::fs::remove_dir_all(dir).unwrap();
    // A fast but real rotor (a 31.6 m blade at 300 m/s, 90.6 rpm) is fine.
    let fast = edit(&text(BMI), 7, "57.295780", "90.6");
    parse_mem(&[(BMI_MEM, &fast), (SEC_MEM, &text(SEC))]).expect("a fast rotor");
}

#[test]
fn a_bmi_precone_of_90_deg_names_the_file_not_rotor_precone() {
    // 90 deg = 1.5708 rad, where the model's rotor.precone range (-pi/2, pi/2) ends.
    let bad = edit(&text(BMI), 11, "0.  ", "90. ");
    let e = err(&[(BMI_MEM, &bad), (SEC_MEM, &text(SEC))]);
    assert_at(&e, BMI_MEM, 11, 1, &["precone = 90", "(-90, 90) deg"]);
    let (dir, b) = on_disk("precone", &bad, &text(SEC));
    let m = model_error(&b);
    has_all(&m, &[&format!("{}:11:1", b.display()), "precone = 90"]);
    assert!(!m.contains("rotor.precone"), "{m}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_bmi_pitch_the_model_refuses_names_bl_thp_where_it_stands() {
    // bl_thp = 30 deg: a valid BModes input, beyond the model's ±0.35 rad pitch.
    let bad = edit(&text(BMI), 12, "0.  ", "30. ");
    parse_mem(&[(BMI_MEM, &bad), (SEC_MEM, &text(SEC))]).expect("BModes takes any pitch");
    let (dir, b) = on_disk("pitch", &bad, &text(SEC));
    let m = model_error(&b);
    has_all(
        &m,
        &[
            "blade.properties",
            &format!("{}:12:1: bl_thp = 30.", b.display()),
            "0.35 rad",
        ],
    );
    std::fs::remove_dir_all(dir).unwrap();
}
