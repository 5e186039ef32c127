"""The communication step a host chooses, and the steps that fail, through ctypes on the
extracted binaries/linux64/RotorBlade.so alone (as test_hostile.py).

- With `aero.damping` under a gust (V∞ ≠ 0) and inputs moving along their derivatives, the
  result must not depend on the host's step beyond `solver.tolerance`: the periodic damping
  is stepped by the exponential midpoint rule, so the model splits each communication step
  into the sub-steps the tolerance needs (src/response/aero_damping.rs).
- A forward-flight step whose state or loads turn non-finite says so: which quantity, its
  value and the time (not an "estimated error" of 0).
"""
import fmpy
import pytest

from fmi2_raw import ERROR, OK, Instance, Library, isolated
from test_conformance import get_reals, set_derivative


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("step"))))


# ---- the host's step does not show in the damped hover response -----------------------------

INTERVAL, POINTS = 20e-3, 10


def _gust_run(lib, h, tolerance=None):
    """tip.theta_dot every 20 ms over 0.2 s with steps of `h`: aero.damping on, V∞ = 10 m/s
    moving at 5 m/s², the collective at 0.2 rad/s (fmi2SetRealInputDerivatives)."""
    with Instance(lib, elements=0) as inst:
        assert inst.set_boolean("aero.damping", 1) == OK
        assert inst.set_real("aero.V_inf", 10.0) == OK
        if tolerance is not None:
            assert inst.set_real("solver.tolerance", tolerance) == OK
        inst.initialize()
        assert set_derivative(inst, "rotor.collective", 0.2) == OK
        assert set_derivative(inst, "aero.V_inf", 5.0) == OK
        per = round(INTERVAL / h)
        out = []
        for k in range(POINTS * per):
            assert inst.do_step(k * h, h) == OK, inst.log.messages[-2:]
            if (k + 1) % per == 0:
                out.append(get_reals(inst, ["tip.theta_dot"])[0])
        return out


@isolated
def _one_step_or_twenty(lib):
    """One 20 ms step, twenty 1 ms steps and the reference (1 ms steps at a tolerance a
    thousand times tighter; the error goes as tol^(2/3)) agree within 1e-4 of the peak
    tip θ̇: the sum of the per-sub-step local errors the default tolerance 1e-7 allows,
    relative to the state, over the ~10³ sub-steps of 0.2 s (each ≈ 0.17 ms at V∞ ≈ 10 m/s,
    src/response/aero_damping.rs). One step of the midpoint rule per host step was 7.9e-2
    of the peak off at 20 ms."""
    ref = _gust_run(lib, 1e-3, tolerance=1e-10)
    peak = max(abs(v) for v in ref)
    runs = {h: _gust_run(lib, h) for h in (20e-3, 1e-3)}
    for h, got in runs.items():
        worst = max(abs(a - b) for a, b in zip(got, ref)) / peak
        assert worst < 1e-4, (h, worst)
    worst = max(abs(a - b) for a, b in zip(runs[20e-3], runs[1e-3])) / peak
    assert worst < 1e-4, worst


def test_damped_gust_response_does_not_depend_on_the_communication_step(lib):
    _one_step_or_twenty(lib)


# ---- a forward-flight step that turns non-finite says what did ------------------------------

@isolated
def _overflowing_loads(lib):
    """An absurd air density (1e300 kg/m³, accepted: positive) makes the blade-element loads
    overflow within the first step. The error names the quantity (a modal force or
    coordinate, its mode), its value and the time, not "estimated error 0.000e0" (a NaN
    dropped out of the estimate's maximum); the instance is usable after a reset."""
    with Instance(lib, elements=0) as inst:
        assert inst.set_integer("aero.model", 3) == OK  # blade_element
        assert inst.set_integer("rotor.pitch_mode", 2) == OK  # fixed
        assert inst.set_real("aero.rho", 1e300) == OK
        inst.initialize()
        mark = len(inst.log.messages)
        assert inst.do_step(0.0, 1e-2) == ERROR
        errors = inst.log.errors_since(mark)
        assert errors, inst.log.since(mark)
        text = errors[-1][3]
        assert "estimated error" not in text, text
        assert "the modal " in text and "mode 1" in text, text
        assert " is " in text and " at t = " in text, text
        assert "-inf" in text and len(max(text.split(), key=len)) < 40, text  # short numbers
        inst.usable()


def test_non_finite_forward_flight_step_names_the_quantity(lib):
    _overflowing_loads(lib)


# ---- forward flight: adaptive, so the host's step does not show either ----------------------

@isolated
def _forward_flight_steps(lib, rotor):
    """The other stepping paths that are not exact: forward flight (Lawson RK4, sub-steps of
    at most 5° doubled until each meets solver.tolerance), one blade on its own or a rotor
    stepped with its Pitt–Peters inflow. mu = 0.2 with cyclic and the collective moving at
    0.1 rad/s: one 20 ms step against twenty 1 ms steps, tip.w and root.shear every 20 ms
    over 0.2 s within 1e-6 of their peaks (the acceptance bound of test_forward_flight.py's
    1 ms against 0.25 ms at the same tolerance)."""
    def run(h):
        with Instance(lib, elements=0) as inst:
            assert inst.set_integer("aero.model", 3) == OK
            for name, value in rotor.items():
                assert inst.set_integer(name, value) == OK
            assert inst.set_real("hub.velocity[1]", 0.2 * 44.5 * 4.91) == OK
            assert inst.set_real("rotor.cyclic_sin", -0.04) == OK
            assert inst.set_real("rotor.cyclic_cos", 0.01) == OK
            inst.initialize()
            assert set_derivative(inst, "rotor.collective", 0.1) == OK
            per = round(INTERVAL / h)
            out = []
            for k in range(POINTS * per):
                assert inst.do_step(k * h, h) == OK, inst.log.messages[-2:]
                if (k + 1) % per == 0:
                    out.append(get_reals(inst, ["tip.w", "root.shear"]))
            return out
    a, b = run(20e-3), run(1e-3)
    for j, name in enumerate(("tip.w", "root.shear")):
        peak = max(abs(p[j]) for p in b)
        worst = max(abs(p[j] - q[j]) for p, q in zip(a, b)) / peak
        print(f"forward flight {rotor}, 20 ms against 1 ms steps, {name}: {worst:.2e} of "
              "the peak")
        assert worst < 1e-6, (name, worst)


@pytest.mark.parametrize("rotor", [{}, {"rotor.blades": 4, "rotor.inflow": 2}],
                         ids=["one_blade", "pitt_peters_rotor"])
def test_forward_flight_does_not_depend_on_a_long_communication_step(lib, rotor):
    _forward_flight_steps(lib, rotor)
