"""Bounded work through the FMU (docs/model.md "Bounded work"): with every value inside its
declared range, a call whose work (counted in load points, not timed) passes the cap is
refused with fmi2Error and a message giving the estimate and the cap, and the instance stays
usable. Through ctypes on the extracted binary (fmi2_raw); each case runs in a forked child
whose 120 s wait is only a hang guard: the assertions are on the status and the message."""
import math
from ctypes import byref, c_double

import fmpy
import pytest

from fmi2_raw import CS, ERROR, OK, Instance, Library, isolated

OMEGA, RADIUS = 44.5, 4.91
CAP = "cap of 4.0e8"


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("work"))))


def last_error(inst, mark):
    errors = inst.log.errors_since(mark)
    assert errors, inst.log.since(mark)
    return errors[-1][3]


def forward_flight(inst, mu, blades, modes, inflow):
    """`blades` blades of `modes` modes at advance ratio `mu` (the default 40 elements)."""
    for name, v in [("rotor.blades", blades), ("solver.modes", modes), ("aero.model", 3),
                    ("rotor.inflow", inflow)]:
        assert inst.set_integer(name, v) == OK
    assert inst.set_real("aero.V_inf", 0.0) == OK
    assert inst.set_real("hub.velocity[1]", mu * OMEGA * RADIUS) == OK


@isolated
def test_a_step_past_the_cap_is_refused_and_a_shorter_one_taken(lib):
    """A 4 s step of an 8-blade Pitt-Peters rotor of 40 modes: its first pass of 5-degree
    sub-steps (six evaluations each, docs/model.md "Bounded work") alone passes the cap;
    refused before anything moves (fmi2LastSuccessfulTime stays 0), with the longest step that
    fits; a 2 ms step is then taken."""
    with Instance(lib, CS, elements=0) as inst:
        forward_flight(inst, 0.3, 8, 40, 2)
        inst.initialize()
        mark = len(inst.log.messages)
        assert inst.do_step(0.0, 4.0) == ERROR
        text = last_error(inst, mark)
        assert CAP in text and "take communication steps of at most" in text, text
        t = c_double(-1.0)
        assert lib.fmi2GetRealStatus(inst.c, 2, byref(t)) == OK
        assert t.value == 0.0
        assert inst.do_step(0.0, 2e-3) == OK, inst.log.since(mark)
        s, w = inst.get_real("tip.w")
        assert s == OK and math.isfinite(w)


@isolated
def test_a_trim_past_the_cap_is_refused_at_initialization(lib):
    """The trim at mu = 0.9 with 40 modes (its first Newton step alone passes the cap):
    fmi2ExitInitializationMode refuses it with the estimate; the instance resets and runs."""
    with Instance(lib, CS, elements=0) as inst:
        forward_flight(inst, 0.9, 4, 40, 1)
        assert inst.set_integer("trim.mode", 2) == OK
        assert inst.set_real("trim.thrust_target", 20000.0) == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        mark = len(inst.log.messages)
        assert inst.exit_init() == ERROR
        text = last_error(inst, mark)
        assert "one Newton step of the trim" in text and CAP in text, text
        inst.usable()


@isolated
def test_a_sections_table_of_too_many_stations_is_refused_before_analysis(lib, tmp_path):
    """65 stations (one past the cap of 64), station 1's layup one the section analysis refuses:
    the count is what is reported, at the line of station 65 (line 67), under midpoint
    sampling too."""
    rows = ["span_fraction, chord, airfoil, shell_thickness, layup", "-, m, -, m, -"]
    for k in range(65):
        layup = "[45/q]s" if k == 0 else "[45/-45]s"
        rows.append(f"{k / 64}, 0.27, NACA23012, 0.002, {layup}")
    path = tmp_path / "many.csv"
    path.write_text("\n".join(rows) + "\n")
    with Instance(lib, CS) as inst:
        assert inst.set_string("blade.properties", str(path)) == OK
        assert inst.set_integer("solver.property_sampling", 2) == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        mark = len(inst.log.messages)
        assert inst.exit_init() == ERROR
        text = last_error(inst, mark)
        assert "many.csv:67:1:" in text and "65 stations" in text, text
        assert "layup" not in text, text
        inst.usable()
