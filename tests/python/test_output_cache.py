"""The output cache through the FMU binary (issue 14): after each kind of change, what
fmi2GetReal serves on an instance that had read (and cached) its outputs before the change
equals, bit for bit, what a second instance brought to the same point without any earlier read
serves (its first evaluation, no cache involved); per-variable reads equal one-call reads."""
import ctypes
import struct

import fmpy
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave

SEVEN = ["tip.w", "tip.w_dot", "tip.theta", "tip.theta_dot", "root.shear",
         "root.flap_moment", "root.torque", "aero.lift", "rotor.pitch"]


def bits(values):
    return [struct.pack("<d", v) for v in values]


@pytest.fixture
def make(fmus):
    """The shared instance factory of conftest.py."""
    new, vr, _ = fmus
    return new, vr


def vr_states(vr):
    """The continuous states in their order: every blade's modes.q[i], modes.q_dot[i], then
    inflow.state[1..3] (docs/model.md section 9)."""
    names = [n for n in vr if n.startswith(("modes.q[", "modes.q_dot[", "inflow.state["))
             or (n.startswith("blade[") and ".modes.q" in n)]
    return sorted(names, key=lambda n: vr[n])


def outs(fmu, vr):
    refs = [vr[n] for n in SEVEN]
    one = fmu.getReal(refs)
    singles = [fmu.getReal([r])[0] for r in reversed(refs)][::-1]
    assert bits(one) == bits(singles)
    return one


def steps(fmu, t, n, h=1e-3):
    for _ in range(n):
        fmu.doStep(t, h)
        t += h
    return t


def test_cs_changes_serve_fresh_outputs(make):
    new, vr = make
    a, b = new(), new()
    cv = [vr["rotor.collective"], vr["aero.V_inf"]]
    for f in (a, b):
        f.setReal(cv, [0.02, 0.5])
        f.setRealInputDerivatives(cv, [1, 1], [0.4, 3.0])
    # a reads after every step; b only at the checks below.
    t = 0.0
    for _ in range(50):
        a.doStep(t, 1e-3)
        t += 1e-3
        outs(a, vr)
    steps(b, 0.0, 50)
    assert bits(outs(a, vr)) == bits(outs(b, vr)), "after steps"
    # An input set after the read.
    before = outs(a, vr)
    for f in (a, b):
        f.setReal([vr["rotor.collective"]], [0.06])
    after = outs(a, vr)
    assert bits(after) != bits(before)
    c = new()
    c.setReal(cv, [0.02, 0.5])
    c.setRealInputDerivatives(cv, [1, 1], [0.4, 3.0])
    steps(c, 0.0, 50)
    c.setReal([vr["rotor.collective"]], [0.06])
    assert bits(after) == bits(outs(c, vr)), "after an input"
    # A tunable parameter.
    for f in (a, c):
        f.setReal([vr["rotor.omega"]], [30.0])
    assert bits(outs(a, vr)) == bits(outs(c, vr)), "after rotor.omega"
    # An FMU state restore, and a deserialized one.
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    at = outs(a, vr)
    t = steps(a, t, 7)
    moved = outs(a, vr)
    assert bits(moved) != bits(at)
    a.setFMUstate(state)
    assert bits(outs(a, vr)) == bits(at), "after fmi2SetFMUstate"
    steps(a, t - 7e-3, 3)
    outs(a, vr)
    restored = a.deSerializeFMUstate(blob)
    a.setFMUstate(restored)
    assert bits(outs(a, vr)) == bits(at), "after fmi2DeSerializeFMUstate"
    a.freeFMUstate(state)
    a.freeFMUstate(restored)
    # Reset and initialize again: the outputs at t = 0 of a fresh instance.
    a.reset()
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    a.exitInitializationMode()
    assert bits(outs(a, vr)) == bits(outs(new(), vr)), "after fmi2Reset"


def test_me_time_and_states_serve_fresh_outputs(make):
    new, vr = make
    a, b = new(FMU2Model), new(FMU2Model)
    for f in (a, b):
        f.enterContinuousTimeMode()
    first = outs(a, vr)
    for f in (a, b):
        f.setTime(0.0137)
    assert bits(outs(a, vr)) != bits(first)
    assert bits(outs(a, vr)) == bits(outs(b, vr)), "after fmi2SetTime"
    n = len(vr_states(vr))
    xs = (ctypes.c_double * n)()
    a.getContinuousStates(xs, n)
    xs[0] += 1e-3
    xs[n // 2] += 1e-2
    c = new(FMU2Model)
    c.enterContinuousTimeMode()
    for f in (a, c):
        f.setTime(0.0137)
        f.setContinuousStates(xs, n)
    assert bits(outs(a, vr)) == bits(outs(c, vr)), "after fmi2SetContinuousStates"
