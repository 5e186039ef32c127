"""Real blades through the FMU: blade.properties files from the FMU's resources/, BModes'
midpoint convention against BModes' own published results and against a second method written
for the tests (coupled_beam.py), the converged answer beside them, the ElastoDyn blade file,
and malformed files named by file, line and column."""
import math
import pathlib
import sys

import fmpy
import numpy as np
import pytest

import coupled_beam
from fmi2_raw import ERROR, OK, Instance, Library, isolated

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"

CERT = {
    "Test01": "blades/certtest01_nonunif_blade/Test01_nonunif_blade.bmi",
    "Test02": "blades/certtest02_blade_with_tip_mass/Test02_blade_with_tip_mass.bmi",
}
# BModes v3.00.00 (20-Mar-2008), CertTest/TestFiles/Test01_nonunif_blade.out @ e4c1771 and
# Test02_blade_with_tip_mass.out @ 48f692c of old-NWTC/BModes: the first 10 frequencies (Hz)
# as printed (5 significant figures: +-0.005 % by itself), and the mode types read off the
# printed shapes where one field clearly dominates (None: mixed). Provenance and the full
# table: docs/structure-formulation.md.
BMODES = {
    "Test01": ([1.7517, 1.9444, 4.1912, 6.3492, 8.2913, 10.250, 14.021, 14.536, 18.855, 21.607],
               [1, 3, 1, 3, 1, 2, None, None, 2, 1]),
    "Test02": ([1.6266, 1.8294, 3.6155, 5.6497, 7.3368, 9.9827, 12.582, 13.006, 16.942, 20.195],
               [1, 3, 1, 3, 1, 2, None, None, 2, None]),
}
FREQ = [f"modes.frequency[{i}]" for i in range(1, 11)]
KIND = [f"modes.kind[{i}]" for i in range(1, 11)]


def run(fmu_path, names, **start):
    r = fmpy.simulate_fmu(fmu_path, stop_time=1e-3, step_size=1e-3, start_values=start,
                          output=names)
    return {n: float(r[n][-1]) for n in names}


def printed_half_unit(value):
    """Half a unit in the fifth significant digit, the precision BModes prints."""
    return 0.5 * 10.0 ** (math.floor(math.log10(value)) - 4)


@pytest.mark.parametrize("case", sorted(CERT))
def test_second_method_reproduces_bmodes_on_its_mesh(case):
    """coupled_beam (its own reader, BModes' element, midpoint properties on the .bmi's el_loc,
    the axial field kept, Test02's tip offset as v3.00 reads it) against BModes' printed first
    10 frequencies: each within half a unit of the fifth printed digit, i.e. it rounds to
    what BModes printed. So coupled_beam poses BModes' discrete problem, and the same code with
    the properties linear between stations is the converged answer of BModes' functional."""
    got = coupled_beam.frequencies(coupled_beam.read_bmi(DATA / CERT[case]), sampling="midpoint")
    for i, f in enumerate(BMODES[case][0]):
        assert abs(got[i] - f) <= printed_half_unit(f), (case, i + 1, got[i], f)


@pytest.mark.parametrize("case", sorted(CERT))
def test_bmodes_certification_blade_reproduces_bmodes(fmu_path, case):
    """With BModes' midpoint convention on its own mesh (the .bmi's el_loc), the first 10
    frequencies agree with BModes' printed results to 0.1 % (the acceptance criterion; they
    differ by the axial field, which the model condenses and BModes keeps: measured
    <= 0.021 %), each clear mode of the right type; and with coupled_beam on the same mesh
    with the axial field condensed as the model does (EI_e - EA e_T^2): both pose BModes'
    discrete problem to its printed precision, so they agree within twice half a unit of the
    fifth printed digit (measured <= 3.7e-6 relative)."""
    got = run(fmu_path, FREQ + KIND, **{"blade.properties": CERT[case],
                                         "solver.property_sampling": 2})
    ref = coupled_beam.frequencies(coupled_beam.read_bmi(DATA / CERT[case]), sampling="midpoint",
                                   axial=False)
    freqs, kinds = BMODES[case]
    for i, (f, k) in enumerate(zip(freqs, kinds)):
        assert got[FREQ[i]] == pytest.approx(f, rel=1e-3), (case, i + 1)
        assert abs(got[FREQ[i]] - ref[i]) <= 2 * printed_half_unit(f), (case, i + 1, ref[i])
        if k is not None:
            assert got[KIND[i]] == k, (case, i + 1)


def exact_boundaries(stations, n):
    """The model's mesh under `exact` sampling, as docs/model.md section 6 states it: n equal
    elements with a node added at every station, uniform nodes closer than a third of an
    element to a station giving way to it."""
    uniform = [i / n for i in range(n + 1)]
    keep = [x for x in uniform if all(abs(s - x) >= 1 / (3 * n) for s in stations)]
    return np.unique(np.concatenate([keep, stations]))


def test_converged_answer_is_reported_beside_bmodes(fmu_path):
    """`exact` sampling (the default; a node at every station, properties linear between
    them), Test01, first 10 frequencies:
    * on the model's 200-element mesh, coupled_beam with the axial field condensed solves the
      same discrete problem (measured 8e-9; asserted 1e-7, the two codes' quadratures of the
      twisted section differing);
    * the converged answer: coupled_beam with every station interval cut into 16 elements,
      whose own error is below its change from 8 (monotone: conforming elements, nested
      meshes; the change falls about tenfold per halving). The model's 200 elements lie
      above it (an upper bound) by at most 5e-5, the convergence the answer is reported with
      (docs/validation.md: its five printed digits); so do 350.
    It lies above BModes' published midpoint answer (+1.57 % on the first flap mode, up to
    +5.5 %): BModes' first element, midpoint at span 0.04, never sees the heavy, stiff root
    stations (1448 -> 180 kg/m in 0.7 m)."""
    bmi = coupled_beam.read_bmi(DATA / CERT["Test01"])
    stations = bmi["table"]["sec_loc"]
    a = run(fmu_path, FREQ, **{"blade.properties": CERT["Test01"], "solver.elements": 200})
    b = run(fmu_path, FREQ, **{"blade.properties": CERT["Test01"], "solver.elements": 350})
    fmu200, fmu350 = np.array([a[n] for n in FREQ]), np.array([b[n] for n in FREQ])
    same_mesh = coupled_beam.frequencies(bmi, exact_boundaries(stations, 200), axial=False)
    np.testing.assert_array_less(np.abs(fmu200 / same_mesh - 1), 1e-7)
    coarse = coupled_beam.frequencies(bmi, coupled_beam.refined(bmi, 8), axial=False)
    limit = coupled_beam.frequencies(bmi, coupled_beam.refined(bmi, 16), axial=False)
    own = coarse / limit - 1
    assert np.all(own >= 0) and np.all(own < 5e-5), own
    np.testing.assert_array_less(-own, fmu200 / limit - 1)
    np.testing.assert_array_less(fmu200 / limit - 1, 5e-5)
    np.testing.assert_array_less(fmu350 / limit - 1, 5e-5)
    np.testing.assert_array_less(-own, fmu350 / limit - 1)
    print("converged, against BModes (%):", np.round(100 * (limit / BMODES["Test01"][0] - 1), 3))


def test_bmi_values_apply_unless_set(fmu_path):
    """A .bmi's rotor speed applies while rotor.omega stays at its default; set, it wins (at
    rest the certification blade's first flap mode is lower: no centrifugal stiffening)."""
    spin = run(fmu_path, FREQ[:1], **{"blade.properties": CERT["Test01"],
                                       "solver.property_sampling": 2})
    still = run(fmu_path, FREQ[:1], **{"blade.properties": CERT["Test01"],
                                        "solver.property_sampling": 2, "rotor.omega": 0.0})
    assert spin[FREQ[0]] == pytest.approx(1.7517, rel=1e-3)
    assert still[FREQ[0]] < 0.9 * spin[FREQ[0]]


def test_elastodyn_blade_has_flap_and_lag_only(fmu_path):
    """The NREL 5 MW blade from two independent files: OpenFAST's ElastoDyn blade file (no
    torsion stiffness, ElastoDyn has no torsion: flap and lag only; its mass carries
    AdjBlMs = 1.04536) and pyBModes' BModes table of the same blade (torsion made rigid,
    no offsets, so torsion decouples). At rest on the same mesh, the flap and lag frequencies
    agree once the ElastoDyn mass adjustment is divided out (ω ∝ 1/√m): 0.1 %, the tables'
    five printed digits and the small rotary inertias only the BModes table has."""
    names = ["freq.bending[1]", "freq.bending[2]", "freq.lag[1]", "freq.lag[2]",
             "freq.torsion[1]"]
    common = {"blade.length": 61.5, "blade.root_offset": 1.5, "rotor.omega": 0.0,
              "rotor.pitch_base": 0.0, "solver.elements": 96}
    ed = run(fmu_path, names, **{
        "blade.properties": "blades/nrel5mw_elastodyn/NRELOffshrBsline5MW_Blade.dat", **common})
    bm = run(fmu_path, names, **{
        "blade.properties": "blades/pybmodes_nrel5mw_land_blade/01_nrel5mw_land_blade.bmi",
        **common})
    assert math.isnan(ed["freq.torsion[1]"])
    for n in names[:4]:
        assert ed[n] * math.sqrt(1.04536) == pytest.approx(bm[n], rel=1e-3), n


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("blades"))))


GOOD_CSV = """# a uniform blade
span_fraction,mass,flap_stiffness,lag_stiffness,torsion_stiffness,flap_inertia,lag_inertia
1,kg/m,N m2,N m2,N m2,kg m,kg m
0,10,2e5,6e6,5e4,0.02,0.5
1,10,2e5,6e6,5e4,0.02,0.5
"""
BAD_CSV = {
    "non-monotonic": (GOOD_CSV.replace("1,10,2e5", "0.5,10,2e5", 1)
                      .replace("\n0,10", "\n0,10", 1) + "0.4,10,2e5,6e6,5e4,0.02,0.5\n", 6),
    "negative stiffness": (GOOD_CSV.replace("0,10,2e5", "0,10,-2e5", 1), 4),
    "NaN": (GOOD_CSV.replace("0,10,2e5,6e6", "0,10,2e5,nan", 1), 4),
    "wrong unit": (GOOD_CSV.replace("N m2,N m2,N m2", "N m2,N m,N m2", 1), 3),
    "missing column": (GOOD_CSV.replace("1,10,2e5,6e6,5e4,0.02,0.5", "1,10,2e5,6e6,5e4,0.02"), 5),
}


@pytest.mark.parametrize("what", sorted(BAD_CSV))
@isolated
def test_malformed_file_is_named_and_the_instance_recovers(lib, tmp_path, what):
    text, line = BAD_CSV[what]
    bad = tmp_path / "bad.csv"
    bad.write_text(text)
    good = tmp_path / "good.csv"
    good.write_text(GOOD_CSV)
    with Instance(lib) as inst:
        assert inst.set_string("blade.properties", str(bad)) == OK
        inst.setup()
        inst.enter_init()
        m = inst.log.mark()
        assert inst.exit_init() == ERROR
        text = inst.log.errors_since(m)[-1][3]
        assert f"{bad}:{line}:" in text, text  # file:line:column
        assert inst.reset() == OK
        assert inst.set_string("blade.properties", str(good)) == OK
        assert inst.set_real("blade.length", 8.0) == OK
        inst.initialize()
        assert inst.do_step(0.0, 1e-3) == OK
        st, f = inst.get_real("freq.lag[1]")
        assert st == OK and math.isfinite(f) and f > 0


@isolated
def test_missing_file_is_named(lib):
    with Instance(lib) as inst:
        assert inst.set_string("blade.properties", "blades/no_such_blade.bmi") == OK
        inst.setup()
        inst.enter_init()
        m = inst.log.mark()
        assert inst.exit_init() == ERROR
        assert "no_such_blade.bmi" in inst.log.errors_since(m)[-1][3]


@isolated
def test_parameters_in_use_are_read_back_after_initialization(lib):
    """After fmi2ExitInitializationMode a parameter reads back the value in use: the .bmi's
    60 rpm, flexible length 35 − 1.75 m and pitch (as `fixed`), where the host left the
    default; the file name as set. An FMU state of it restores and steps on."""
    with Instance(lib) as inst:
        assert inst.set_string("blade.properties", CERT["Test01"]) == OK
        inst.initialize()
        assert inst.get_real("rotor.omega") == (OK, pytest.approx(2 * math.pi))
        assert inst.get_real("blade.length") == (OK, pytest.approx(33.25))
        assert inst.get_integer("rotor.pitch_mode") == (OK, 2)
        assert inst.get_string("blade.properties") == (OK, CERT["Test01"])
        assert inst.do_step(0.0, 1e-3) == OK


def test_fmu_state_of_a_blade_file_restores_the_speed_set(fmu_path, tmp_path):
    """A .bmi at 6 rad/s, rotor.omega changed after initialization to 44.5 rad/s (which is also
    the parameter's default): a serialized state restores at 44.5 rad/s, not at the file's
    speed (the file's values are applied once, the state says so)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path, unzipdir=str(tmp_path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="state")
    fmu.instantiate()
    fmu.setString([vr["blade.properties"]],
                  ["blades/pybmodes_03_rotating_uniform_blade/rotating_blade.bmi"])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    names = ["rotor.omega", "modes.frequency[1]"]
    assert fmu.getReal([vr["rotor.omega"]])[0] == pytest.approx(6.0, rel=1e-7)  # 57.295780 rpm
    fmu.setReal([vr["rotor.omega"]], [44.5])
    fmu.doStep(0.0, 1e-3)
    before = fmu.getReal([vr[n] for n in names])
    saved = fmu.deSerializeFMUstate(fmu.serializeFMUstate(fmu.getFMUstate()))
    fmu.setReal([vr["rotor.omega"]], [10.0])
    fmu.doStep(1e-3, 1e-3)
    fmu.setFMUstate(saved)
    assert fmu.getReal([vr[n] for n in names]) == before
    fmu.freeFMUstate(saved)
    fmu.terminate()
    fmu.freeInstance()


def test_readme_real_blades_snippet_runs_verbatim(fmu_path):
    """The README's "Real blades" fmpy snippet, run as written from the repository root, prints
    what its comments say: the NREL 5 MW blade's first flap and lag frequencies at 12.1 rpm
    within 2 % above pyBModes' published 0.7343 and 1.1083 Hz (exact sampling sees the root
    stations BModes' midpoint rule skips), and BModes' first Test01 frequency, 1.7517 Hz as
    BModes v3.00 prints it, to 0.1 %."""
    import pathlib
    import re
    import subprocess
    import sys

    root = pathlib.Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    section = readme[readme.index("### Real blades"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    r = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    (flap, lag), (first,) = [list(map(float, l.split())) for l in r.stdout.split("\n")[:2]]
    assert 0 < flap / 0.7343 - 1 < 0.02 and 0 < lag / 1.1083 - 1 < 0.02, (flap, lag)
    assert first == pytest.approx(1.7517, rel=1e-3)
