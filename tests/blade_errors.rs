//! Blade property files: every error, with its file, line, column and value, on edited
//! copies of the published files of `tests/data/blades/` and on small texts; the fuzz harness
//! on the files and their cuts; the CSV's defaults and units beside its errors.

mod blade_common;
use blade_common::*;
use rotorblade::blade::{self, BladeFileError, Format};
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------- errors: BModes

const SEC: &str = "certtest01_nonunif_blade/blade_sec_props.dat";
const BMI: &str = "certtest01_nonunif_blade/Test01_nonunif_blade.bmi";

fn sec_err(t: &str) -> BladeFileError {
    err(&[("/m/sec.dat", t)])
}

#[test]
fn bmodes_non_monotonic_and_end_stations() {
    let t = text(SEC);
    // Line 8 is the third row (0.05263): move it before the second (0.02105).
    let bad = edit(&t, 8, "0.05263", "0.01000");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        8,
        1,
        &["0.01", "0.02105", "increase"],
    );
    let bad = edit(&t, 6, "0.00000", "0.00100");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        6,
        1,
        &["first station", "0.001"],
    );
    let bad = edit(&t, 26, "1.00000", "0.99000");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        26,
        1,
        &["last station", "0.99"],
    );
}

#[test]
fn bmodes_negative_or_zero_stiffness_and_mass() {
    let t = text(SEC);
    let bad = edit(&t, 9, "771.88E+06", "-771.88E+06");
    let c = col(&bad, 9, "-771.88E+06");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        9,
        c,
        &["flap_stiffness", "-7.7188e8", "> 0", "station 4"],
    );
    let bad = edit(&t, 10, "127.19E+06", "0.0E+00");
    let c = col(&bad, 10, "0.0E+00");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        10,
        c,
        &["torsion_stiffness = 0"],
    );
    let bad = edit(&t, 7, "180.333", "-1.0");
    let c = col(&bad, 7, "-1.0");
    assert_at(&sec_err(&bad), "/m/sec.dat", 7, c, &["mass = -1"]);
}

#[test]
fn bmodes_short_row_bad_numbers_and_row_count() {
    let t = text(SEC);
    // Row 2 (line 7) loses its last column.
    let line7 = t.lines().nth(6).unwrap().trim_end().to_string();
    let cut = line7.rsplit_once(' ').unwrap().0.trim_end().to_string();
    let bad = t.replacen(&line7, &cut, 1);
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        7,
        cut.chars().count() + 1,
        &["short row", "12 values", "tc_offst"],
    );
    for (v, word) in [
        ("NaN", "not a finite"),
        ("Inf", "not a finite"),
        ("1.2.3", "not a number"),
        ("1e999", "not a finite"),
    ] {
        let bad = edit(&t, 8, "181.672", v);
        let c = col(&bad, 8, v);
        assert_at(&sec_err(&bad), "/m/sec.dat", 8, c, &["mass_den", v, word]);
    }
    // n_secs says 22, the table has 21 rows: the error points at the line after them.
    let bad = edit(&t, 2, "21", "22");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        29,
        1,
        &["n_secs = 22", "21 rows"],
    );
    let bad = edit(&t, 2, "21", "20");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        26,
        1,
        &["n_secs = 20", "more rows"],
    );
    let bad = edit(&t, 2, "21", "2x1");
    assert_at(
        &sec_err(&bad),
        "/m/sec.dat",
        2,
        1,
        &["n_secs", "2x1", "whole number"],
    );
}

#[test]
fn bmi_missing_section_file_and_bad_values() {
    let t = text(BMI);
    // The section file is not there: the error is at the .bmi's file-name token.
    let e = err(&[("/m/a.bmi", &t)]);
    let line = 1 + t
        .lines()
        .position(|l| l.contains("sec_props_file"))
        .unwrap();
    assert_at(
        &e,
        "/m/a.bmi",
        line,
        2,
        &[
            "blade_sec_props.dat",
            "/m/blade_sec_props.dat",
            "cannot be read",
        ],
    );
    // Through the real file system as well.
    let dir = std::env::temp_dir().join(format!("rb_blade_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("lonely.bmi");
    std::fs::write(&p, &t).unwrap();
    let e = blade::load(&p).unwrap_err();
    assert_eq!((e.line, e.column), (line, 2));
    assert!(e.message.contains("blade_sec_props.dat"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();

    // An error inside the named section file names that file.
    let sec = edit(&text(SEC), 9, "771.88E+06", "-771.88E+06");
    let e = err(&[("/m/a.bmi", &t), ("/m/blade_sec_props.dat", &sec)]);
    assert_eq!(e.path, PathBuf::from("/m/blade_sec_props.dat"));
    assert_eq!(e.line, 9);

    // Multipliers apply to the table, and a non-positive one is refused at its token.
    let l = 1 + t.lines().position(|l| l.contains("flp_stff_mult")).unwrap();
    let scaled = edit(&t, l, "1.0", "2.0");
    let f = parse_mem(&[
        ("/m/a.bmi", &scaled),
        ("/m/blade_sec_props.dat", &text(SEC)),
    ])
    .unwrap();
    assert_eq!(
        f.table.stations()[2].section.flap_stiffness,
        2.0 * 1020.62e6
    );
    assert_eq!(f.table.stations()[2].section.lag_stiffness, 1092.28e6);
    let bad = edit(&t, l, "1.0", "-2.0");
    assert_at(
        &err(&[("/m/a.bmi", &bad)]),
        "/m/a.bmi",
        l,
        1,
        &["flp_stff_mult = -2"],
    );

    // A tower, a bad rotor speed, element boundaries out of order.
    let l = 1 + t.lines().position(|l| l.contains("beam_type")).unwrap();
    let bad = edit(&t, l, "1 ", "2 ");
    assert_at(
        &err(&[("/m/a.bmi", &bad)]),
        "/m/a.bmi",
        l,
        1,
        &["beam_type = 2", "tower"],
    );
    let l = 1 + t.lines().position(|l| l.contains("rot_rpm")).unwrap();
    let bad = edit(&t, l, "60.0", "abc");
    assert_at(
        &err(&[("/m/a.bmi", &bad)]),
        "/m/a.bmi",
        l,
        1,
        &["rot_rpm", "abc"],
    );
    let l = 1 + t.lines().position(|l| l.starts_with("0.  0.08")).unwrap();
    let bad = edit(&t, l, "0.24", "0.10");
    let c = col(&bad, l, "0.10");
    assert_at(
        &err(&[("/m/a.bmi", &bad)]),
        "/m/a.bmi",
        l,
        c,
        &["el_loc(4) = 0.1", "0.16"],
    );
    // Cut before the multipliers: the end of the file is named.
    let cut: String = t.lines().take(36).collect::<Vec<_>>().join("\n");
    let e = err(&[("/m/a.bmi", &cut)]);
    assert_eq!((e.line, e.column), (37, 1), "{e}");
    assert!(e.message.contains("ends"), "{e}");
}

// ---------------------------------------------------------------- errors: ElastoDyn

const ED: &str = "nrel5mw_elastodyn/NRELOffshrBsline5MW_Blade.dat";

#[test]
fn elastodyn_errors() {
    let t = text(ED);
    let e = |s: &str| err(&[("/m/ed.dat", s)]);
    // Line 19 is the third row (BlFract 1.951e-2).
    let bad = edit(&t, 19, "1.9510000E-02", "1.0000000E-03");
    assert_at(&e(&bad), "/m/ed.dat", 19, 1, &["0.001", "increase"]);
    let bad = edit(&t, 20, "1.7455900E+10", "-1.7455900E+10");
    let c = col(&bad, 20, "-1.7455900E+10");
    assert_at(
        &e(&bad),
        "/m/ed.dat",
        20,
        c,
        &["flap_stiffness", "> 0", "station 4"],
    );
    let bad = edit(&t, 20, "7.4055000E+02", "nan");
    let c = col(&bad, 20, "nan");
    assert_at(&e(&bad), "/m/ed.dat", 20, c, &["BMassDen", "nan"]);
    let bad = edit(&t, 4, "49", "50");
    assert_at(&e(&bad), "/m/ed.dat", 66, 1, &["NBlInpSt = 50", "only 49"]);
    let bad = edit(&t, 4, "49", "48");
    assert_at(&e(&bad), "/m/ed.dat", 65, 1, &["NBlInpSt = 48", "more"]);
    let bad = edit(&t, 11, "1.04536", "0");
    assert_at(&e(&bad), "/m/ed.dat", 11, 5, &["AdjBlMs = 0"]);
    let bad = edit(&t, 15, "EdgStff", "EdgStiff");
    let c = col(&bad, 15, "EdgStiff");
    assert_at(
        &e(&bad),
        "/m/ed.dat",
        15,
        c,
        &["unknown column", "EdgStiff"],
    );
    let l17 = t
        .split('\n')
        .nth(16)
        .unwrap()
        .trim_end_matches('\r')
        .to_string();
    let cut = l17.rsplit_once("  ").unwrap().0.to_string();
    let bad = t.replacen(&l17, &cut, 1);
    assert_at(
        &e(&bad),
        "/m/ed.dat",
        17,
        cut.chars().count() + 1,
        &["short row", "EdgStff"],
    );
}

/// The older format: a small file written for the test with every column; then each
/// unrepresentable column made non-zero.
#[test]
fn elastodyn_old_format() {
    let head = "------- FAST INDIVIDUAL BLADE FILE -------\nTest blade\n--- BLADE PARAMETERS ---\n\
                3   NBlInpSt    - Number of blade input stations (-)\n\
                F   CalcBMode   - ignored\n\
                1   BldFlDmp(1) - damping\n\
                2   AdjBlMs     - Factor to adjust blade mass density (-)\n\
                1   AdjFlSt     - flap\n\
                1   AdjEdSt     - edge\n\
                --- DISTRIBUTED BLADE PROPERTIES ---\n\
                BlFract AeroCent StrcTwst BMassDen FlpStff EdgStff GJStff EAStff Alpha FlpIner EdgIner PrecrvRef PreswpRef FlpcgOf EdgcgOf FlpEAOf EdgEAOf\n\
                (-) (-) (deg) (kg/m) (Nm^2) (Nm^2) (Nm^2) (N) (-) (kg m) (kg m) (m) (m) (m) (m) (m) (m)\n";
    let rows = "0.0 0.25 10 50 1e7 2e7 3e6 1e9 0 2.0 4.0 0 0 0 0.05 0 0.02\n\
                0.5 0.25 5 40 8e6 1.5e7 2e6 8e8 0 1.5 3.0 0 0 0 0.04 0 0.01\n\
                1.0 0.25 0 30 6e6 1e7 1e6 6e8 0 1.0 2.0 0 0 0 0.03 0 0.00\n\
                --- BLADE MODE SHAPES ---\n";
    let good = format!("{head}{rows}");
    let f = parse_mem(&[("/m/old.dat", &good)]).unwrap();
    assert_eq!(f.format, Format::ElastoDynBladeOld);
    let t = &f.table;
    assert!(t.has_torsion && t.has_inertias && t.has_axial);
    let c = t.stations()[1].section;
    assert_eq!(c.mass, 80.0); // 40 × AdjBlMs 2
    assert_eq!((c.torsion_stiffness, c.axial_stiffness), (2e6, 8e8));
    assert_eq!((c.flap_inertia, c.lag_inertia), (1.5, 3.0));
    assert_eq!((c.cg_offset, c.sc_offset, c.tc_offset), (0.04, 0.01, 0.01));
    assert_eq!(c.structural_twist, 5f64.to_radians());
    assert_eq!(c.inertia_twist, c.structural_twist);
    // Columns we cannot represent: (name, index in the row).
    for (name, k) in [
        ("Alpha", 8),
        ("PrecrvRef", 11),
        ("PreswpRef", 12),
        ("FlpcgOf", 13),
        ("FlpEAOf", 15),
    ] {
        let mut row: Vec<&str> = rows.lines().nth(1).unwrap().split(' ').collect();
        row[k] = "0.125";
        let line = row.join(" ");
        let bad = good.replacen(rows.lines().nth(1).unwrap(), &line, 1);
        let c = line.split(' ').take(k).map(|s| s.len() + 1).sum::<usize>() + 1;
        let e = err(&[("/m/old.dat", &bad)]);
        assert_at(
            &e,
            "/m/old.dat",
            14,
            c,
            &[name, "0.125", "cannot be represented"],
        );
    }
}

// ---------------------------------------------------------------- errors: CSV and detection

const CSV_OK: &str = "# test\n\
span_fraction, mass, flap_stiffness, lag_stiffness, structural_twist\n\
-, kg/m, N m^2, N·m², deg\n\
0.0, 10, 1e4, 1e5, 8\n\
0.5, 9, 9e3, 9e4, 4\n\
1.0, 8, 8e3, 8e4, 0\n";

fn csv_err(t: &str) -> BladeFileError {
    err(&[("/m/b.csv", t)])
}

#[test]
fn csv_reads_defaults_and_units() {
    let f = parse_mem(&[("/m/b.csv", CSV_OK)]).unwrap();
    let t = &f.table;
    assert!(!t.has_torsion && !t.has_inertias && !t.has_axial);
    let c = t.stations()[1].section;
    assert_eq!((c.mass, c.flap_stiffness, c.lag_stiffness), (9.0, 9e3, 9e4));
    assert_eq!(c.structural_twist, 4f64.to_radians());
    assert_eq!(c.inertia_twist, c.structural_twist);
    assert_eq!((c.cg_offset, c.torsion_stiffness), (0.0, 0.0));
    // Radians, columns in another order.
    let r = "mass,span_fraction,lag_stiffness,flap_stiffness,inertia_twist,structural_twist\n\
             kg/m,-,Nm^2,Nm^2,rad,rad\n1,0,1,1,0.1,0.2\n1,1,1,1,0.1,0.2\n";
    let c = parse_mem(&[("/m/r.csv", r)]).unwrap().table.stations()[0].section;
    assert_eq!((c.inertia_twist, c.structural_twist), (0.1, 0.2));
}

#[test]
fn csv_errors() {
    // Wrong unit: line 3, the 'N·m²' cell replaced.
    let bad = CSV_OK.replace("N·m², deg", "N m, deg");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        3,
        col(&bad, 3, "N m,"),
        &["lag_stiffness", "'N m'", "N m^2"],
    );
    let bad = CSV_OK.replace("kg/m", "kg");
    assert_at(&csv_err(&bad), "/m/b.csv", 3, 4, &["mass", "'kg'"]);
    let bad = CSV_OK.replace(", deg", ", grad");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        3,
        col(&bad, 3, "grad"),
        &["structural_twist", "deg or rad"],
    );
    // Missing required column, unknown and repeated ones.
    let bad = CSV_OK.replace("lag_stiffness,", "tc_offset,");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        2,
        1,
        &["missing column 'lag_stiffness'"],
    );
    let bad = CSV_OK.replace("mass,", "masse,");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        2,
        16,
        &["unknown column 'masse'"],
    );
    let bad = CSV_OK.replace("structural_twist", "mass");
    let c = bad.lines().nth(1).unwrap().rfind("mass").unwrap() + 1;
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        2,
        c,
        &["column 'mass' appears twice"],
    );
    // Short row, extra value, NaN, unparsable.
    let bad = CSV_OK.replace("0.5, 9, 9e3, 9e4, 4", "0.5, 9, 9e3, 9e4");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        5,
        17,
        &["short row", "structural_twist"],
    );
    let bad = CSV_OK.replace("0.5, 9, 9e3, 9e4, 4", "0.5, 9, 9e3, 9e4, 4, 7");
    assert_at(&csv_err(&bad), "/m/b.csv", 5, 22, &["extra value '7'"]);
    let bad = CSV_OK.replace("0.5, 9, 9e3", "0.5, NaN, 9e3");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        5,
        6,
        &["mass", "NaN", "not a finite"],
    );
    let bad = CSV_OK.replace("0.5, 9, 9e3", "0.5, 9, nine");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        5,
        9,
        &["flap_stiffness", "nine", "not a number"],
    );
    // Table rules at the cell: non-monotonic, end stations, zero stiffness.
    let bad = CSV_OK.replace("0.5, 9", "1.5, 9");
    assert_at(&csv_err(&bad), "/m/b.csv", 6, 1, &["1 follows 1.5"]);
    let bad = CSV_OK.replace("0.0, 10", "0.1, 10");
    assert_at(&csv_err(&bad), "/m/b.csv", 4, 1, &["first station", "0.1"]);
    let bad = CSV_OK.replace("1.0, 8", "0.9, 8");
    assert_at(&csv_err(&bad), "/m/b.csv", 6, 1, &["last station", "0.9"]);
    let bad = CSV_OK.replace("9e4, 4", "0, 4");
    assert_at(
        &csv_err(&bad),
        "/m/b.csv",
        5,
        14,
        &["lag_stiffness = 0", "> 0"],
    );
    // No units row, no rows.
    let bad: String = CSV_OK.lines().take(2).collect::<Vec<_>>().join("\n");
    assert!(csv_err(&bad).message.contains("units row"));
    let bad: String = CSV_OK.lines().take(3).collect::<Vec<_>>().join("\n");
    assert!(csv_err(&bad).message.contains("at least 2 stations"));
}

#[test]
fn unknown_format_and_bytes() {
    let e = err(&[("/m/x.txt", "hello\nworld\n")]);
    assert_at(&e, "/m/x.txt", 1, 1, &["unknown blade file format"]);
    let e = err(&[("/m/x.txt", "")]);
    assert_at(&e, "/m/x.txt", 1, 1, &["unknown blade file format"]);
    let mut read = |_: &Path| Err(std::io::Error::other("no"));
    let e = blade::parse(
        Path::new("/m/y.csv"),
        b"span_fraction,mass\n\xff\xfe",
        &mut read,
    )
    .unwrap_err();
    assert_eq!((e.line, e.column), (2, 1), "{e}");
    assert!(e.message.contains("UTF-8"));
    let e = blade::load(Path::new("/nonexistent/blade.dat")).unwrap_err();
    assert_eq!(e.line, 0);
    assert!(e.to_string().contains("/nonexistent/blade.dat"));
}

#[test]
fn fuzz_harness_on_the_published_files_and_their_cuts() {
    for rel in [SEC, BMI, ED, "csv/certtest_blade.csv"] {
        let bytes = std::fs::read(data(rel)).unwrap();
        for n in (0..bytes.len()).step_by(97) {
            rotorblade::fuzzing::blade_parse(&bytes[..n]);
        }
        rotorblade::fuzzing::blade_parse(&bytes);
    }
}
