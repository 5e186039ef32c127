"""Issue 16: the independent conformance findings, each as a case that failed before its fix.

Through ctypes on the extracted binary (fmi2_raw), like test_hostile.py; every case runs in a
forked child. References are independent of the FMU's own past output: the same values set in
another call order, closed forms of the linear input ramps, finite differences of the FMU's
outputs, the FMI 2.0 text.
"""
import math
import re
import random
from ctypes import byref, c_double, c_int, c_uint

import fmpy
import pytest

from fmi2_raw import CS, ERROR, ME, OK, EventInfo, Instance, Library, isolated


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("conformance"))))


def get_reals(inst, names):
    out = (c_double * len(names))()
    assert inst.lib.fmi2GetReal(inst.c, inst.vrs(names), len(names), out) == OK, \
        inst.log.messages[-3:]
    return list(out)


def set_derivative(inst, name, value, order=1):
    return inst.lib.fmi2SetRealInputDerivatives(inst.c, inst.vrs([name]), 1,
                                                (c_int * 1)(order), (c_double * 1)(value))


# ---- 1: the result depends only on the final values, not on the call order -------------------

FINAL = {"aero.inflow_delta": 2.0, "aero.V_inf": 3.0, "rotor.collective": 0.01,
         "aero.lift_slope": 5.9}
PROBES = ["tip.w", "aero.lift", "rotor.pitch_trim", "freq.bending[1]", "blade.chord",
          "root.shear", "tip.theta"]
AFTER = ["rotor.pitch_trim", "rotor.pitch", "aero.lift", "tip.w", "tip.theta", "root.shear",
         "root.flap_moment"]


def _run_init(lib, actions):
    """Instantiate, setup, enter init, do `actions` (("set", name, value) | ("get", names)),
    exit init, take 20 steps; return the outputs after exit and after the steps."""
    with Instance(lib) as inst:
        assert inst.setup() == OK and inst.enter_init() == OK
        for a in actions:
            if a[0] == "set":
                assert inst.set_real(a[1], a[2]) == OK, inst.log.messages[-3:]
            else:
                get_reals(inst, a[1])
        assert inst.exit_init() == OK, inst.log.messages[-3:]
        first = get_reals(inst, AFTER)
        for k in range(20):
            assert inst.do_step(k * 1e-3, 1e-3) == OK
        return first + get_reals(inst, AFTER)


@isolated
def _interleavings(lib):
    reference = _run_init(lib, [("set", n, v) for n, v in FINAL.items()])
    rng = random.Random(16)
    for _ in range(12):
        # Sometimes an intermediate value first; each variable's final value comes last
        # among its own sets, the variables in a random order.
        names = list(FINAL)
        rng.shuffle(names)
        seq = []
        for n in names:
            if rng.random() < 0.5:
                seq.append(("set", n, FINAL[n] * rng.uniform(0.2, 0.9)))
            seq.append(("set", n, FINAL[n]))
        mixed = []
        for a in seq:
            if rng.random() < 0.6:
                mixed.append(("get", rng.sample(PROBES, rng.randint(1, 3))))
            mixed.append(a)
        if rng.random() < 0.5:
            mixed.append(("get", rng.sample(PROBES, 2)))
        got = _run_init(lib, mixed)
        assert got == reference, (mixed, got, reference)  # bit-identical


def test_initialization_result_is_independent_of_the_call_order(lib):
    _interleavings(lib)


@isolated
def _get_then_set(lib):
    """The tester's sequence: a get, then an input, in Initialization Mode."""
    reference = _run_init(lib, [("set", "aero.inflow_delta", 2.0)])
    got = _run_init(lib, [("get", ["tip.w"]), ("set", "aero.inflow_delta", 2.0)])
    assert got == reference
    # And the trim did see the input: it differs from the default one.
    default = _run_init(lib, [])
    assert abs(got[0] - default[0]) > 1e-3


def test_input_set_after_a_get_reaches_the_trim(lib):
    _get_then_set(lib)


# ---- 12: one invalid parameter in Initialization Mode ----------------------------------------

@isolated
def _invalid_parameter_in_init(lib):
    with Instance(lib) as inst:
        assert inst.set_real("core.nu", 0.7) == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        # Plain parameters and inputs need no model.
        assert inst.get_real("blade.chord") == (OK, 0.27)
        assert inst.get_real("aero.V_inf") == (OK, 0.5)
        mark = inst.log.mark()
        for _ in range(3):
            assert inst.get_real("tip.w")[0] == ERROR
        errors = inst.log.errors_since(mark)
        assert len(errors) == 3
        assert sum("core.nu = 0.7" in e[3] for e in errors) == 1, errors  # logged in full once
        assert all("core.nu" in e[3] for e in errors)
        # Corrected, the instance goes on.
        assert inst.set_real("core.nu", 0.3) == OK
        assert inst.get_real("tip.w")[0] == OK
        assert inst.exit_init() == OK


def test_one_invalid_parameter_does_not_block_every_get(lib):
    _invalid_parameter_in_init(lib)


# ---- 2: Model Exchange, a rotor-speed change in Event Mode re-projects the states -------------

def _new_discrete_states(inst):
    info = EventInfo()
    assert inst.lib.fmi2NewDiscreteStates(inst.c, byref(info)) == OK
    return info


@isolated
def _omega_in_event_mode(lib):
    with Instance(lib, kind=ME) as inst:
        inst.initialize()
        assert _new_discrete_states(inst).valuesOfContinuousStatesChanged == 0
        assert lib.fmi2EnterContinuousTimeMode(inst.c) == OK
        assert lib.fmi2SetTime(inst.c, 0.01) == OK
        assert lib.fmi2EnterEventMode(inst.c) == OK
        _, before = inst.states()
        assert inst.set_real("rotor.omega", 30.0) == OK
        info = _new_discrete_states(inst)
        _, after = inst.states()
        assert max(abs(a - b) for a, b in zip(after, before)) > 1e-6  # they did change
        assert info.valuesOfContinuousStatesChanged == 1
        # Reported once: nothing changed since.
        assert _new_discrete_states(inst).valuesOfContinuousStatesChanged == 0


def test_rotor_speed_change_in_event_mode_reports_changed_states(lib):
    _omega_in_event_mode(lib)


# ---- 6: a value and a derivative set in either order; a rotor-speed change keeps them --------

def _ramp(lib, calls, omega_at=None, n=25, h=1e-3):
    with Instance(lib) as inst:
        inst.initialize()
        for c in calls:
            assert c(inst) == OK, inst.log.messages[-3:]
        for k in range(n):
            if omega_at is not None and k == omega_at:
                assert inst.set_real("rotor.omega", 40.0) == OK, inst.log.messages[-3:]
            assert inst.do_step(k * h, h) == OK, inst.log.messages[-3:]
        return inst.get_real("rotor.collective")[1]


@isolated
def _value_and_derivative_in_either_order(lib):
    expected = 0.01 + 0.4 * 25e-3  # the linear ramp, closed form
    value = lambda i: i.set_real("rotor.collective", 0.01)  # noqa: E731
    rate = lambda i: set_derivative(i, "rotor.collective", 0.4)  # noqa: E731
    assert _ramp(lib, [rate, value]) == pytest.approx(expected, rel=1e-12)
    assert _ramp(lib, [value, rate]) == pytest.approx(expected, rel=1e-12)
    assert _ramp(lib, [value, rate], omega_at=5) == pytest.approx(expected, rel=1e-12)


def test_input_value_and_derivative_in_either_order(lib):
    _value_and_derivative_in_either_order(lib)


# ---- 16: an input derivative cannot carry an input past the range fmi2SetReal enforces --------

@isolated
def _derivative_past_the_range(lib):
    with Instance(lib) as inst:
        inst.initialize()
        assert set_derivative(inst, "rotor.collective", 1.0) == OK
        k, status = 0, OK
        while status == OK and k < 1000:
            status = inst.do_step(k * 1e-3, 1e-3)
            k += 1
        assert status == ERROR
        text = inst.log.errors_since(0)[-1][3]
        assert "rotor.collective" in text and "derivative" in text, text
        # Refused at the step that would leave ±0.35 rad (fmi2SetReal's range): nothing moved.
        s, c = inst.get_real("rotor.collective")
        assert s == OK and 0.35 - 1.5e-3 < c <= 0.35, c
        assert inst.set_real("rotor.collective", 0.351) == ERROR  # the same range
        assert inst.get_real("tip.w")[0] == OK
        # The host corrects the derivative and goes on from the same time.
        assert set_derivative(inst, "rotor.collective", 0.0) == OK
        assert inst.do_step((k - 1) * 1e-3, 1e-3) == OK


def test_input_derivative_cannot_leave_the_input_range(lib):
    _derivative_past_the_range(lib)


# ---- 4: output derivatives with input derivatives in force -----------------------------------

def _poly_derivatives(samples, h):
    """First and second derivative at the first sample of the degree-4 polynomial through
    five equally spaced samples (an independent second method: the FMU's own outputs)."""
    y0, y1, y2, y3, y4 = samples
    d1 = (-25 * y0 + 48 * y1 - 36 * y2 + 16 * y3 - 3 * y4) / (12 * h)
    d2 = (35 * y0 - 104 * y1 + 114 * y2 - 56 * y3 + 11 * y4) / (12 * h * h)
    return d1, d2


OUT = ["aero.lift", "tip.w", "tip.theta_dot", "root.shear", "root.torque", "rotor.pitch"]


@isolated
def _output_derivatives_with_rates(lib, damping):
    with Instance(lib) as inst:
        if damping:
            assert inst.set_boolean("aero.damping", 1) == OK
        inst.initialize()
        for k in range(30):
            assert inst.do_step(k * 1e-3, 1e-3) == OK
        t0 = 0.03
        assert set_derivative(inst, "rotor.collective", 0.2) == OK
        assert set_derivative(inst, "aero.V_inf", 5.0) == OK
        n = len(OUT)
        got = {}
        for order in (1, 2):
            out = (c_double * n)()
            assert lib.fmi2GetRealOutputDerivatives(inst.c, inst.vrs(OUT), n,
                                                    (c_int * n)(*[order] * n), out) == OK
            got[order] = list(out)
        h = 2e-5
        samples = [get_reals(inst, OUT)]
        for k in range(4):
            assert inst.do_step(t0 + k * h, h) == OK
            samples.append(get_reals(inst, OUT))
        for i, name in enumerate(OUT):
            d1, d2 = _poly_derivatives([s[i] for s in samples], h)
            scale1 = max(abs(d1), 1e-9)
            assert abs(got[1][i] - d1) <= 1e-4 * scale1 + 1e-9, (name, got[1][i], d1)
            if name != "rotor.pitch":
                assert abs(got[2][i] - d2) <= 2e-2 * abs(d2) + 1e-6, (name, got[2][i], d2)
        assert got[1][OUT.index("rotor.pitch")] == 0.2  # the collective's rate, exactly


@pytest.mark.parametrize("damping", [False, True])
def test_output_derivatives_follow_the_input_derivatives(lib, damping):
    _output_derivatives_with_rates(lib, damping)


# ---- 7: stopTime -----------------------------------------------------------------------------

@isolated
def _stop_time(lib):
    with Instance(lib) as inst:
        mark = inst.log.mark()
        assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 1.0, 1, 0.5) == ERROR  # stop < start
        assert "stopTime = 0.5" in inst.log.errors_since(mark)[-1][3]
        assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 1, 0.01) == OK
        assert inst.enter_init() == OK and inst.exit_init() == OK
        for k in range(10):  # up to stopTime exactly: allowed (t = k h within round-off)
            assert inst.do_step(k * 1e-3, 1e-3) == OK, inst.log.messages[-2:]
        mark = inst.log.mark()
        assert inst.do_step(0.01, 1e-3) == ERROR  # past it: FMI 2.0 section 4.2.1
        assert "stopTime" in inst.log.errors_since(mark)[-1][3]
        assert inst.get_real("tip.w")[0] == OK


def test_steps_past_stop_time_are_refused(lib):
    _stop_time(lib)


# ---- 8: the communication-point tolerance does not grow with |t| -----------------------------

@isolated
def _epoch_clock(lib):
    t0 = 1.7e9
    with Instance(lib) as inst:
        assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, t0, 0, 0.0) == OK
        assert inst.enter_init() == OK and inst.exit_init() == OK
        mark = inst.log.mark()
        assert inst.do_step(t0 - 0.5, 1e-3) == ERROR
        assert "currentCommunicationPoint" in inst.log.errors_since(mark)[-1][3]
        assert inst.do_step(t0 + 1e-4, 1e-3) == ERROR
        # A host computing t0 + k h (not the FMU's sum) is let through, with no drift.
        for k in range(200):
            assert inst.do_step(t0 + k * 1e-3, 1e-3) == OK, inst.log.messages[-2:]
        tt = c_double()
        assert lib.fmi2GetRealStatus(inst.c, 2, byref(tt)) == OK
        assert abs(tt.value - (t0 + 199e-3 + 1e-3)) <= 4.8e-7  # two ulps of t


def test_communication_point_tolerance_at_epoch_clocks(lib):
    _epoch_clock(lib)


# ---- 9: never a NaN with fmi2OK --------------------------------------------------------------

def _fnv1a(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def _serialize(inst):
    from ctypes import c_char, c_size_t, c_void_p
    s = c_void_p()
    assert inst.lib.fmi2GetFMUstate(inst.c, byref(s)) == OK
    n = c_size_t()
    assert inst.lib.fmi2SerializedFMUstateSize(inst.c, s, byref(n)) == OK
    buf = (c_char * n.value)()
    assert inst.lib.fmi2SerializeFMUstate(inst.c, s, buf, n.value) == OK
    assert inst.lib.fmi2FreeFMUstate(inst.c, byref(s)) == OK
    return bytes(buf)


@isolated
def _no_nan_with_ok(lib):
    import struct
    from ctypes import c_char, c_void_p
    for arm in (1e300, -1e300):
        with Instance(lib) as inst:
            assert inst.set_real("aero.moment_arm", arm) == OK
            assert inst.setup() == OK and inst.enter_init() == OK
            mark = inst.log.mark()
            assert inst.exit_init() == ERROR
            assert "aero.moment_arm" in inst.log.errors_since(mark)[-1][3]
    with Instance(lib) as inst:  # before initialization: the range, not "no dynamic pressure"
        assert inst.set_real("aero.V_inf", 1e154) == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        mark = inst.log.mark()
        assert inst.exit_init() == ERROR
        text = inst.log.errors_since(mark)[-1][3]
        assert "aero.V_inf" in text and "340 m/s" in text, text
    with Instance(lib) as inst:  # after: refused, the old value kept
        inst.initialize()
        for name in ("aero.V_inf", "aero.inflow_delta"):
            mark = inst.log.mark()
            assert inst.set_real(name, 1e154) == ERROR
            assert name in inst.log.errors_since(mark)[-1][3]
        assert inst.do_step(0.0, 1e-3) == OK
        s, v = inst.get_real("aero.lift")
        assert s == OK and math.isfinite(v)
    with Instance(lib) as inst:
        mark = inst.log.mark()
        assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 1e308, 0, 0.0) == ERROR
        assert "startTime" in inst.log.errors_since(mark)[-1][3]
    with Instance(lib) as inst:  # a crafted state, valid checksum, NaN start time
        inst.initialize()
        good = bytearray(_serialize(inst))
        payload = good[16:-8]
        struct.pack_into("<d", payload, 2, float("nan"))  # state u8, dirty u8, start f64
        crafted = bytes(good[:16] + payload + struct.pack("<Q", _fnv1a(payload)))
        back = c_void_p()
        buf = (c_char * len(crafted)).from_buffer_copy(crafted)
        mark = inst.log.mark()
        assert lib.fmi2DeSerializeFMUstate(inst.c, buf, len(crafted), byref(back)) == ERROR
        assert "start time" in inst.log.errors_since(mark)[-1][3]
        assert not back


def test_no_nan_is_returned_with_ok(lib):
    _no_nan_with_ok(lib)


# ---- 10, 11: log messages: '#' escaped, user strings bounded ---------------------------------

@isolated
def _log_escaping(lib):
    with Instance(lib) as inst:
        assert inst.set_string("shell.layup", "[45/#r45#/-45]s") == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        mark = inst.log.mark()
        assert inst.exit_init() == ERROR
        raw = inst.log.errors_since(mark)[-1][4]
        assert "##r45##" in raw, raw  # FMI 2.0 section 2.1.5: "##" is a '#'
        assert "#r45#" not in raw.replace("##", ""), raw


@isolated
def _log_bounded(lib):
    with Instance(lib) as inst:
        big = "NACA" + "9" * (1 << 20)
        assert inst.set_string("blade.airfoil", big) == OK
        assert inst.setup() == OK and inst.enter_init() == OK
        mark = inst.log.mark()
        assert inst.exit_init() == ERROR
        text = inst.log.errors_since(mark)[-1][3]
        assert "blade.airfoil" in text and "NACA999" in text
        assert len(text.encode()) < 4096, len(text)


def test_log_messages_escape_hash(lib):
    _log_escaping(lib)


def test_log_messages_quote_a_bounded_prefix_of_user_strings(lib):
    _log_bounded(lib)


# ---- 13, 14: units and declared ranges -------------------------------------------------------

def test_dimensionless_units_have_no_base_dimension(lib):
    units = {u.name: u for u in lib.md.unitDefinitions}
    base = units["m/m"].baseUnit
    assert base is None or all(getattr(base, d, 0) in (0, None)
                               for d in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")), base
    # The modal coordinates are in sqrt(kg).m, which FMI 2 base units cannot express.
    for name in ("modes.q[1]", "modes.q_dot[1]", "der(modes.q_dot[1])"):
        assert lib.vars[name].unit in (None, ""), (name, lib.vars[name].unit)
        assert "sqrt(kg)" in lib.vars[name].description


ENFORCED = ["solver.elements", "solver.modes", "damping.ratio", "rotor.omega",
            "rotor.collective", "blade.length", "rotor.pitch_base", "aero.V_inf",
            "aero.inflow_delta", "aero.rho", "aero.disk_area"]


def test_enforced_ranges_are_declared(lib):
    for name in ENFORCED:
        v = lib.vars[name]
        assert v.min is not None, name
        if v.start is not None:
            start = float(v.start)
            assert float(v.min) <= start and (v.max is None or start <= float(v.max)), name


@isolated
def _beyond_declared_ranges(lib):
    """Each declared bound is a real one: a value just beyond it is refused (at fmi2SetReal
    or at initialization), naming the variable."""
    for v in lib.md.modelVariables:
        for bound, sign in ((v.min, -1), (v.max, +1)):
            if bound is None:
                continue
            b = float(bound)
            with Instance(lib) as inst:
                if v.type == "Integer":
                    value = int(b) + sign
                    status = inst.set_integer(v.name, value)
                else:
                    value = b + sign * max(1e-3 * abs(b), 1e-3)
                    status = inst.set_real(v.name, value)
                mark = inst.log.mark()
                if status == OK:
                    assert inst.setup() == OK and inst.enter_init() == OK
                    status = inst.exit_init()
                assert status == ERROR, (v.name, value)
                assert v.name in inst.log.errors_since(0)[-1][3], (v.name, inst.log.messages)


def test_values_beyond_declared_ranges_are_refused(lib):
    _beyond_declared_ranges(lib)


@isolated
def _at_declared_ranges(lib):
    """FMI 2.0 section 2.2.7: min and max are inclusive. A value at a declared bound is
    accepted by fmi2SetReal/fmi2SetInteger, and initialization does not refuse it as out of
    its range (it may fail for what the value does to the model, in a message that names
    another cause)."""
    refused = []
    for v in lib.md.modelVariables:
        if v.causality not in ("parameter", "input"):
            continue
        for bound in (v.min, v.max):
            if bound is None:
                continue
            with Instance(lib) as inst:
                if v.type == "Integer":
                    status = inst.set_integer(v.name, int(bound))
                else:
                    status = inst.set_real(v.name, float(bound))
                if status != OK:
                    refused.append((v.name, bound, "set"))
                    continue
                assert inst.setup() == OK and inst.enter_init() == OK
                mark = inst.log.mark()
                if inst.exit_init() != OK:
                    text = inst.log.errors_since(mark)[-1][3]
                    if re.search(re.escape(v.name) + r" = [^:]*: must", text):
                        refused.append((v.name, bound, text))
    assert not refused, refused


def test_values_at_declared_ranges_are_accepted(lib):
    _at_declared_ranges(lib)


# ---- 15: Model Exchange states past solver.modes ---------------------------------------------

@isolated
def _states_past_solver_modes(lib):
    """FMI 2 fixes the state count in the XML; the slots the rotor does not use are spare
    states: modes past solver.modes, blades past rotor.blades, the inflow without dynamic
    inflow. Kept as set and read back (d q/dt = q_dot, d q_dot/dt = 0, inflow 0), and no
    output depends on them (a finite-difference Jacobian perturbs every state)."""
    with Instance(lib, kind=ME) as inst:
        modes = int(lib.vars["solver.modes"].start)
        n = lib.n_states
        m = len([v for v in lib.vars if v.startswith("modes.q[")])  # modes per blade
        per = 2 * m
        assert 2 * modes < per and n == 8 * per + 3
        inst.initialize()
        assert lib.fmi2EnterContinuousTimeMode(inst.c) == OK
        s, x = inst.states()
        assert s == OK and all(v == 0.0 for i, v in enumerate(x)
                               if i >= per or i % m >= modes)
        outputs = get_reals(inst, AFTER)
        y = list(x)
        # Blade 1's spare mode, blade 2 (spare: rotor.blades = 1), the inflow (uniform).
        y[modes], y[m + modes] = 0.5, -0.25
        y[per + 3], y[per + m + 3] = 0.75, 2.0
        y[n - 1] = 3.0
        assert lib.fmi2SetContinuousStates(inst.c, (c_double * n)(*y), n) == OK
        assert inst.states()[1] == y  # read back, not ignored
        s, dx = inst.derivatives()
        assert dx[modes] == -0.25 and dx[per + 3] == 2.0  # d q/dt = q_dot
        assert dx[m + modes] == 0.0 and dx[per + m + 3] == 0.0  # d q_dot/dt = 0
        assert dx[n - 1] == 0.0
        assert get_reals(inst, AFTER) == outputs  # decoupled from the rotor


def test_states_past_solver_modes_are_kept_and_decoupled(lib):
    _states_past_solver_modes(lib)


# ---- 3: aerodynamic damping with input derivatives -------------------------------------------

def _damped_run(lib, h, v_inf, rates, stop=0.1):
    with Instance(lib, elements=0) as inst:
        assert inst.set_boolean("aero.damping", 1) == OK
        assert inst.set_real("aero.V_inf", v_inf) == OK
        inst.initialize()
        for name, rate in rates.items():
            assert set_derivative(inst, name, rate) == OK
        for k in range(round(stop / h)):
            assert inst.do_step(k * h, h) == OK, inst.log.messages[-2:]
        return get_reals(inst, ["tip.theta_dot", "tip.w", "aero.lift"])


def _relative(got, ref):
    return max(abs(a - b) / abs(b) for a, b in zip(got, ref))


@isolated
def _damping_with_rates_exact(lib):
    """V∞ = 0: the damped stepping is exact for inputs moving along their rates too, so a
    20 ms step lands where 2000 steps of 0.05 ms do (it was 149 % off)."""
    rates = {"rotor.collective": 0.2, "aero.inflow_delta": 1.0}
    ref = _damped_run(lib, 5e-5, 0.0, rates)
    for h in (20e-3, 1e-3):
        assert _relative(_damped_run(lib, h, 0.0, rates), ref) < 1e-9, h


def test_aero_damping_with_input_derivatives_is_exact_without_gust(lib):
    _damping_with_rates_exact(lib)


@isolated
def _damping_gust_bound(lib):
    """V∞ ≠ 0: the stated bound of src/response/aero_damping.rs, 3e-5 for V∞ ≤ 10 m/s at
    h ≤ 1 ms, against the converged run (h = 0.05 ms), held and moving inputs (the tester
    measured 6.8e-4 before)."""
    for rates in ({}, {"rotor.collective": 0.2}):
        ref = _damped_run(lib, 5e-5, 10.0, rates)
        assert _relative(_damped_run(lib, 1e-3, 10.0, rates), ref) < 3e-5, rates


def test_aero_damping_with_gust_stays_within_its_stated_bound(lib):
    _damping_gust_bound(lib)
