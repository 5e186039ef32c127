"""Forward flight at the blade through the FMU (issue 12): the rigid-blade textbook limits,
the hinged flap frequency, hub motion, the step-size convergence of the stepping, the hover
limit against the paper's exact stepping (a second method), the clockwise mirror, and the
hostile inputs.

References: tests/python/rigid_rotor.py (closed forms of Johnson / Padfield / Bramwell and a
second method, the rigid flap equation integrated to its periodic solution; it shares no code
with the model)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

import rigid_rotor as rr

from flight_setup import A, CHORD, OMEGA, RADIUS, RHO, harmonics, rigid


def simulate(sv, stop, h=1e-3, outputs=("root.flap_angle", "blade.azimuth")):
    return simulate_fmu(
        FMU_PATH,
        stop_time=stop,
        step_size=h,
        output_interval=h,
        start_values=sv,
        output=list(outputs),
    )


FMU_PATH = None


@pytest.fixture(autouse=True)
def _fmu(fmu_path):
    global FMU_PATH
    FMU_PATH = fmu_path


# One revolution is 2 pi / 44.5 = 0.1412 s; the rigid flap mode decays as exp(-gamma psi/16):
# 12 revolutions leave exp(-28) of the start at gamma = 6.
SETTLE = 12 * 2 * math.pi / OMEGA


def residual_elasticity(gamma):
    """(Omega / omega_el)^2 of the "rigid" blade of Lock number gamma, omega_el its first
    elastic flap mode (freq.bending[2]; mode 1 is the rigid flap about the hinge): the relative
    order at which the blade's elasticity enters the rigid-blade flap response (the elastic
    deflection under loads at 1/rev and below is that fraction of the rigid motion). About
    1e-5 at gamma = 6, 5e-6 at gamma = 12. The FMU is held to 3 times it against the exact
    rigid references (measured 0.6 to 1.5 times it); the stepping's error (solver.tolerance
    1e-7 per sub-step, the flap transient of 12 revolutions, exp(-28) at gamma = 6) is far
    below."""
    r = simulate(rigid(gamma), 1e-3, outputs=("freq.bending[2]",))
    return (OMEGA / (2 * math.pi * float(r["freq.bending[2]"][-1]))) ** 2


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_rigid_flapping_against_the_closed_form_and_the_periodic_solution(gamma):
    """a0, a1, b1 against mu = 0 ... 0.3 (acceptance: the closed form of Johnson, Helicopter
    Theory ch. 5 / Bramwell, to 1 %; rigid_rotor.closed_form_flapping).

    The FMU is compared with two references, relative to the largest coefficient:
    * the exact periodic solution of the same flap equation with reverse flow (second method,
      rigid_rotor.numerical_flapping): 2e-4 (measured 2.6e-5; what is left is the blade's
      residual elasticity and 12 revolutions of transient);
    * the closed form: 1 % up to mu = 0.2 (measured 0.58 %); at mu = 0.3 the closed form's own
      first-harmonic truncation without reverse flow is 2.0 % (gamma 6) / 1.3 % (gamma 12) from
      the exact solution, so there the bound is that gap + 0.1 %."""
    theta0, lam, theta1s = 0.12, 0.04, -0.03
    worst_num = 0.0
    for mu in [0.0, 0.1, 0.2, 0.3]:
        sv = rigid(
            gamma,
            **{
                "rotor.pitch_base": theta0,
                "rotor.cyclic_sin": theta1s,
                "inflow.nu[1]": lam,
                "hub.velocity[1]": mu * OMEGA * RADIUS,
            },
        )
        got = np.array(harmonics(simulate(sv, SETTLE)))
        cf = rr.closed_form_flapping(mu, lam, gamma, theta0, theta1s=theta1s)
        cf = np.array([cf.a0, cf.a1, cf.b1])
        fc = rr.FlightCondition(mu=mu, lam=lam, gamma=gamma, theta0=theta0, theta1s=theta1s)
        num = rr.numerical_flapping(fc, reverse_flow=True).flapping()
        num = np.array([num.a0, num.a1, num.b1])
        scale = np.abs(cf).max()
        worst_num = max(worst_num, np.abs(got - num).max() / scale)
        own_gap = np.abs(num - cf).max() / scale
        bound = 1e-2 if mu <= 0.2 else own_gap + 1e-3
        off = np.abs(got - cf).max() / scale
        print(f"gamma {gamma} mu {mu}: vs closed form {off:.2e} (its own gap {own_gap:.2e})")
        assert off < bound, (mu, got, cf, off, own_gap)
    print(f"gamma {gamma}: vs periodic solution {worst_num:.2e}")
    assert worst_num < 2e-4, worst_num


def test_hinged_flap_frequency_with_offset():
    """nu_beta^2 = 1 + (3/2) e/(R - e) (uniform blade; rigid_rotor.flap_frequency_ratio) to
    0.1 % (acceptance), read from the FMU's first bending frequency at rotor.omega."""
    from fmpy import read_model_description  # noqa: F401

    for e in [0.0, 0.25, 0.5]:
        sv = rigid(8.0, **{"hinge.offset": e})
        r = simulate(sv, 1e-3, outputs=("freq.bending[1]",))
        nu = r["freq.bending[1]"][-1] * 2 * math.pi / OMEGA
        ref = rr.flap_frequency_ratio(e, e + 4.91)
        print(f"hinge offset {e}: nu {nu:.6f}, closed form {ref:.6f}, {nu / ref - 1:.1e}")
        assert abs(nu / ref - 1) < 1e-3, (e, nu, ref)


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_hub_rates_tilt_the_disc_by_the_textbook_amounts(gamma):
    """Hover, steady pitch rate q and roll rate p: a1 = -16 q/(gamma Omega) + p/Omega,
    b1 = -q/Omega - 16 p/(gamma Omega) (rigid_rotor.closed_form_hub_rate_flapping, Padfield
    ch. 2-3). In hover the first harmonic is the exact periodic solution of the rigid flap
    equation, so the FMU is held to the rigid blade's residual elasticity, 3 (Omega /
    omega_el)^2 of the tilt (residual_elasticity; the acceptance asked for 2 %; measured
    6.2e-6 at gamma 6, 5.3e-6 at gamma 12). The hub's own motion enters both the inertia
    (the gyroscopic term) and the aerodynamics (U_P of the rotating hub)."""
    bound = 3.0 * residual_elasticity(gamma)
    for p, q in [(0.0, 0.2), (0.2, 0.0)]:
        sv = rigid(
            gamma,
            **{
                "rotor.pitch_base": 0.1,
                "inflow.nu[1]": 0.05,
                "hub.angular_velocity[1]": p,
                "hub.angular_velocity[2]": q,
            },
        )
        _, a1, b1 = harmonics(simulate(sv, SETTLE))
        ra1, rb1 = rr.closed_form_hub_rate_flapping(p / OMEGA, q / OMEGA, gamma)
        size = math.hypot(ra1, rb1)
        print(f"hub rates p {p} q {q} gamma {gamma}: a1 {a1:.5f} ({ra1:.5f}), b1 {b1:.5f} ({rb1:.5f}), "
              f"off {math.hypot(a1 - ra1, b1 - rb1) / size:.2e} of the tilt")
        assert math.hypot(a1 - ra1, b1 - rb1) < bound * size, (p, q, a1, b1, ra1, rb1, bound)


def test_forward_flight_does_not_depend_on_the_communication_step():
    """mu = 0.2 with cyclic, the paper's elastic blade: 1 ms against 0.25 ms communication
    steps to 1e-6 of the peak (acceptance; the sub-steps are chosen by the error check,
    solver.tolerance 1e-7 by default)."""
    sv = {
        "aero.model": 3,
        "hub.velocity[1]": 0.2 * OMEGA * RADIUS,
        "rotor.cyclic_sin": -0.04,
        "rotor.cyclic_cos": 0.01,
    }
    outs = ("tip.w", "root.shear", "hub.force[3]", "hub.moment[2]")
    a = simulate(sv, 0.3, 1e-3, outs)
    b = simulate(sv, 0.3, 2.5e-4, outs)
    for n in outs:
        peak = np.abs(a[n]).max()
        diff = np.abs(a[n] - b[n][::4]).max()
        print(f"step 1 ms vs 0.25 ms, {n}: {diff / peak:.2e} of the peak")
        assert diff < 1e-6 * peak, (n, diff, peak)


def test_hover_limit_equals_the_exact_paper_stepping():
    """Second method: at mu = 0 the blade-element response (Lawson RK4) and the paper's exact
    stepping with aero.damping (matrix exponentials) integrate the same equations when the
    gust stays out of reverse flow (root offset 0.5 m: Omega r0 = 22 m/s > V_inf) and the
    elastic twist is out of the angle of attack: root shear to 1e-6 of the peak, tip
    deflection and flap moment to 1e-4 (the paper's quasi-static residual of the truncated
    modes, which forward flight leaves out, measured 2.4e-6 with 20 modes), the lift to 1e-5 (the
    paper stepping's stated second-order error with V_inf != 0, docs/validation.md; measured
    1.2e-6)."""
    common = {"aero.damping": True, "aero.V_inf": 4.0, "blade.root_offset": 0.5, "solver.modes": 20}
    outs = ("tip.w", "root.shear", "root.flap_moment", "aero.lift")
    a = simulate({**common, "aero.model": 2}, 0.4, 1e-3, outs)
    b = simulate({**common, "aero.model": 3}, 0.4, 1e-3, outs)
    tol = {"tip.w": 1e-4, "root.shear": 1e-6, "root.flap_moment": 1e-4, "aero.lift": 1e-5}
    for n in outs:
        peak = np.abs(a[n]).max()
        off = np.abs(a[n] - b[n]).max() / peak
        print(f"hover limit {n}: {off:.2e} of the peak")
        assert off < tol[n], (n, off)


@pytest.mark.parametrize("case", ["default", "damped gust", "Test02 tip mass"])
def test_hover_keeps_the_paper_stepping_bit_for_bit(case):
    """aero.model = auto (the default) picks the paper's exact stepping when no forward-flight
    input or parameter is set: its hover series are those of aero.model = paper bit for bit
    (the results of docs/validation.md sections 1-7 were obtained with it and their tests
    hold them), for the default case, aero.damping with V_inf = 3 m/s, and BModes' Test02
    blade with its tip mass; over 1 s at 1 ms. With the test above (the forward-flight engine
    in its hover limit against the paper stepping) this holds the "hover unchanged" of
    docs/validation.md section 8."""
    start = {
        "default": {},
        "damped gust": {"aero.damping": True, "aero.V_inf": 3.0},
        "Test02 tip mass": {"blade.properties":
                            "blades/certtest02_blade_with_tip_mass/Test02_blade_with_tip_mass.bmi"},
    }[case]
    outs = ("tip.w", "tip.theta", "tip.v", "root.shear", "root.flap_moment", "root.torque",
            "root.lag_moment", "aero.lift")
    auto = simulate(start, 1.0, 1e-3, outs)
    paper_stepping = simulate({**start, "aero.model": 2}, 1.0, 1e-3, outs)
    for n in outs:
        assert np.array_equal(auto[n], paper_stepping[n], equal_nan=True), n
    assert np.abs(auto["tip.w"]).max() > 0.0


def test_a_clockwise_rotor_is_the_mirror_image():
    """The mirror image through the x-z plane: a clockwise rotor with mirrored inputs reports
    the counter-clockwise rotor's hub loads mirrored (force y and moments x, z flip), its
    rotating-frame loads unchanged."""
    v = 0.15 * OMEGA * RADIUS
    base = {"aero.model": 3, "hub.velocity[1]": v, "hub.velocity[2]": 3.0, "hub.angular_velocity[1]": 0.1,
            "hub.angular_velocity[2]": 0.05, "rotor.cyclic_sin": -0.03}
    mirrored = {**base, "rotor.clockwise": True, "hub.velocity[2]": -3.0, "hub.angular_velocity[1]": -0.1}
    outs = ("hub.force[1]", "hub.force[2]", "hub.force[3]", "hub.moment[1]", "hub.moment[2]",
            "hub.moment[3]", "root.force[2]", "tip.w")
    a = simulate(base, 0.2, 1e-3, outs)
    b = simulate(mirrored, 0.2, 1e-3, outs)
    sign = {"hub.force[2]": -1, "hub.moment[1]": -1, "hub.moment[3]": -1}
    for n in outs:
        s = sign.get(n, 1)
        print(f"mirror {n}: {np.abs(a[n] - s * b[n]).max() / np.abs(a[n]).max():.1e}")
        assert np.abs(a[n] - s * b[n]).max() <= 1e-12 * np.abs(a[n]).max(), n


def test_a_central_hinge_puts_no_flap_moment_on_the_hub():
    """A centrally hinged blade without spring transmits no flap moment: the rotating-frame
    root moment about e_t is zero (force summation over the whole blade, aerodynamic and
    inertial, against the hinge's zero moment), to 1e-6 of the moment a clamped root carries."""
    sv = rigid(8.0, **{"rotor.pitch_base": 0.1, "inflow.nu[1]": 0.04, "hub.velocity[1]": 20.0})
    r = simulate(sv, 0.3, 1e-3, ("root.moment[2]", "root.shear"))
    clamped = simulate({**sv, "blade.root": 1}, 0.3, 1e-3, ("root.moment[2]",))
    ratio = np.abs(r["root.moment[2]"]).max() / np.abs(clamped["root.moment[2]"]).max()
    print(f"central hinge moment / clamped: {ratio:.1e}")
    assert np.abs(r["root.moment[2]"]).max() < 1e-6 * np.abs(clamped["root.moment[2]"]).max()


def _table(path, rows):
    with open(path, "w") as f:
        f.write("alpha_deg, cl, cd, cm\n")
        for a, cl in rows:
            f.write(f"{a}, {cl}, 0.0, 0.0\n")
    return str(path)


def test_an_airfoil_table_of_linear_lift_matches_linear_lift(tmp_path):
    """A CSV table with c_l = a alpha (every degree, +-20 deg, flat plate beyond) at mu = 0.2
    gives the linear model's loads up to the small-angle approximation the linear model makes
    (exact angles, U^2 = U_T^2 + U_P^2 in the table path): the root shear within 1 % of its
    peak, the flapping within 1 %."""
    a_per_deg = A * math.pi / 180.0
    path = _table(tmp_path / "linear.csv", [(d, a_per_deg * d) for d in range(-20, 21)])
    common = {"aero.model": 3, "hub.velocity[1]": 0.2 * OMEGA * RADIUS, "rotor.cyclic_sin": -0.04,
              "aero.V_inf": 0.0, "blade.root_offset": 0.5}
    outs = ("root.shear", "tip.w")
    lin = simulate(common, 0.3, 1e-3, outs)
    tab = simulate({**common, "aero.airfoil_table": path}, 0.3, 1e-3, outs)
    for n in outs:
        peak = np.abs(lin[n]).max()
        off = np.abs(lin[n] - tab[n]).max() / peak
        print(f"linear table vs linear lift, {n}: {off:.2e} of the peak")
        assert off < 1e-2, (n, off)


def test_a_stalled_table_caps_the_lift(tmp_path):
    """Stall: c_l = a alpha up to 6 deg, then flat at c_l_max = a 0.105 (to 60 deg). In hover
    with no inflow (inflow.nu = 0, external) and 14 deg of pitch every section is stalled, so
    at rest (t = 0) the lift is the closed form 1/2 rho c c_l_max Omega^2 (R^3 - r0^3)/3 (the
    quadrature is exact for it: 1e-12); as the blade flaps (undamped in stall) its own
    velocity changes the dynamic pressure by about (w_dot/U_T)^2 and tilts the lift, within
    3 % here, where unstalled linear lift would give 14/6 = 2.3 times as much."""
    cl_max = A * math.radians(6.0)
    rows = [(d, A * math.radians(d)) for d in range(-6, 7)]
    rows = [(-60, -cl_max)] + rows + [(60, cl_max)]
    path = _table(tmp_path / "stall.csv", rows)
    r0 = 0.5
    sv = {"aero.model": 3, "aero.airfoil_table": path, "rotor.inflow": 3, "aero.V_inf": 0.0,
          "rotor.pitch_mode": 2, "rotor.pitch_base": math.radians(14.0), "blade.root_offset": r0,
          "aero.moment_arm": 0.0}
    r = simulate(sv, 0.2, 1e-3, ("aero.lift",))
    big_r = r0 + 4.91
    closed = 0.5 * RHO * CHORD * cl_max * OMEGA**2 * (big_r**3 - r0**3) / 3.0
    at_rest = abs(r["aero.lift"][0] / closed - 1)
    worst = np.abs(r["aero.lift"] / closed - 1).max()
    print(f"stalled lift vs closed form: {at_rest:.1e} at rest, {worst:.2e} flapping")
    assert at_rest < 1e-12 and worst < 3e-2, (at_rest, worst)


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    import fmpy

    from fmi2_raw import Library

    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("flight"))))


def _error(inst, mark, status, *fragments):
    from fmi2_raw import ERROR

    assert status == ERROR, (status, inst.log.since(mark))
    text = inst.log.errors_since(mark)[-1][3]
    for f in fragments:
        assert f in text, (f, text)
    return text


def test_hostile_forward_flight_inputs_are_refused_by_name(lib, tmp_path):
    """Stated behaviours, each a clear error naming the variable and the value with the
    instance usable after it: mu past 1 (set, and at initialization), a forward-flight input
    under the paper model chosen at initialization, Pitt-Peters on one blade, a
    non-monotonic airfoil table (file, line, column); NaN and +-Inf of every input are
    test_hostile's (every Real input)."""
    from fmi2_raw import OK, Instance

    with Instance(lib) as inst:  # the paper model: a forward-flight input is refused
        inst.initialize()
        m = inst.log.mark()
        _error(inst, m, inst.set_real("hub.velocity[1]", 10.0), "hub.velocity[1] = 10",
               "aero.model = blade_element")
        assert inst.get_real("hub.velocity[1]") == (OK, 0.0)
        assert inst.do_step(0.0, 1e-3) == OK
    with Instance(lib) as inst:  # mu past 1: refused at the set, the old value kept
        inst.set_integer("aero.model", 3)
        inst.initialize()
        assert inst.set_real("hub.velocity[1]", 100.0) == OK  # mu = 0.46
        m = inst.log.mark()
        _error(inst, m, inst.set_real("hub.velocity[1]", 250.0), "advance ratio mu = 1.14")
        assert inst.get_real("hub.velocity[1]") == (OK, 100.0)
        assert inst.do_step(0.0, 1e-3) == OK
    with Instance(lib) as inst:  # mu past 1 at initialization
        inst.set_real("hub.velocity[1]", 300.0)
        inst.setup()
        inst.enter_init()
        m = inst.log.mark()
        _error(inst, m, inst.exit_init(), "initialization failed", "hub.velocity", "mu = 1.37")
        inst.usable()
    with Instance(lib) as inst:  # Pitt-Peters computes the inflow the inputs would give
        inst.set_integer("rotor.inflow", 2)
        inst.set_real("inflow.nu[1]", 0.05)
        inst.setup()
        inst.enter_init()
        m = inst.log.mark()
        _error(inst, m, inst.exit_init(), "inflow.nu[1] = 0.05", "pitt_peters computes")
        inst.usable()
    bad = tmp_path / "bad.csv"
    bad.write_text("alpha_deg, cl, cd, cm\n0, 0, 0.01, 0\n5, 0.5, 0.01, 0\n4, 0.4, 0.01, 0\n")
    with Instance(lib) as inst:
        inst.set_string("aero.airfoil_table", str(bad))
        inst.setup()
        inst.enter_init()
        m = inst.log.mark()
        text = _error(inst, m, inst.exit_init(), "aero.airfoil_table", "bad.csv:4:1")
        assert "alpha" in text, text
        inst.usable()


def test_model_exchange_integrates_the_same_forward_flight(fmu_path):
    """fmpy's Model Exchange (CVode, rtol 1e-8) on the same right-hand side as the
    Co-Simulation's Lawson stepping, mu = 0.2 with cyclic: within 1e-5 of the peak (measured
    3e-8 tip deflection, 1.0e-6 root shear)."""
    sv = {"aero.model": 3, "hub.velocity[1]": 0.2 * OMEGA * RADIUS, "rotor.cyclic_sin": -0.04}
    outs = ["tip.w", "root.shear"]
    cs = simulate_fmu(fmu_path, stop_time=0.3, step_size=1e-3, output_interval=1e-3,
                      start_values=sv, output=outs)
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=0.3, output_interval=1e-3,
                      start_values=sv, output=outs, relative_tolerance=1e-8)
    for n in outs:
        off = np.abs(cs[n] - me[n]).max() / np.abs(cs[n]).max()
        print(f"ME vs CS {n}: {off:.1e}")
        assert off < 1e-5, (n, off)


def test_gravity_and_a_vertical_hub_acceleration_lower_the_coning():
    """Rigid central hinge, gamma = 8: gravity (hub.gravity[3] = 9.81, z down) and an upward
    hub acceleration (hub.acceleration[3] = -5) lower the coning. In hover by exactly
    (3/2)(a + g)/(Omega^2 L) (rigid_rotor.coning_change_vertical_acceleration; the flap
    equation's blade-weight term); at mu = 0.2 by the change of the exact periodic solution of
    the rigid flap equation with the weight term and reverse flow (rr.numerical_flapping with
    accel = (a + g)/(Omega^2 R); the hover formula is its first harmonic, 1.4e-4 away). Both to
    3 (Omega / omega_el)^2 of the change, the residual elasticity (residual_elasticity, 7.6e-6;
    measured 1.1e-5 at both mu)."""
    base = {"rotor.pitch_base": 0.1, "inflow.nu[1]": 0.04}
    bound = 3.0 * residual_elasticity(8.0)
    for mu in (0.0, 0.2):
        cond = {**base, "hub.velocity[1]": mu * OMEGA * RADIUS}
        a0 = harmonics(simulate(rigid(8.0, **cond), SETTLE))[0]
        plain = rr.FlightCondition(mu=mu, lam=0.04, gamma=8.0, theta0=0.1)
        for extra, up, g in (({"hub.gravity[3]": 9.81}, 0.0, 9.81),
                             ({"hub.acceleration[3]": -5.0}, 5.0, 0.0)):
            a0x = harmonics(simulate(rigid(8.0, **cond, **extra), SETTLE))[0]
            if mu == 0.0:
                ref = rr.coning_change_vertical_acceleration(up, OMEGA, RADIUS, gravity=g)
            else:
                heavy = rr.FlightCondition(mu=mu, lam=0.04, gamma=8.0, theta0=0.1,
                                           accel=(up + g) / (OMEGA**2 * RADIUS))
                ref = (rr.numerical_flapping(heavy, reverse_flow=True).flapping().a0
                       - rr.numerical_flapping(plain, reverse_flow=True).flapping().a0)
            off = abs((a0x - a0) / ref - 1)
            print(f"coning change mu {mu} {extra}: {a0x - a0:.4e} vs {ref:.4e} ({off:.1e})")
            assert off < bound, (mu, extra, a0x - a0, ref, bound)


def test_an_fmu_state_of_forward_flight_continues_bit_identically(fmu_path):
    """fmi2GetFMUstate / SetFMUstate and the serialized form in forward flight: the run
    continued from a restored state repeats the original's outputs bit for bit (the sub-step
    count is chosen per step from the state, inputs and step size only), every output
    including solver.error_estimate."""
    import shutil

    import fmpy
    from fmpy.fmi2 import FMU2Slave
    from fmpy.model_description import read_model_description

    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    d = fmpy.extract(fmu_path)
    try:
        f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="RotorBlade", instanceName="s")
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setInteger([vr["aero.model"]], [3])
        f.setReal([vr["hub.velocity[1]"], vr["rotor.cyclic_sin"]], [40.0, -0.03])
        f.exitInitializationMode()
        t = 0.0
        for _ in range(20):
            f.doStep(t, 1e-3)
            t += 1e-3
        saved = f.getFMUState()
        blob = f.serializeFMUState(saved)

        def run(t0):
            rows = []
            for k in range(15):
                f.doStep(t0 + k * 1e-3, 1e-3)
                rows.append(f.getReal(outs))
            return rows

        first = run(t)
        f.setFMUState(saved)
        assert run(t) == first
        f.setFMUState(f.deserializeFMUState(blob))
        assert run(t) == first
        f.freeFMUState(saved)
        f.terminate()
        f.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


def test_a_yaw_rate_adds_to_a_clockwise_rotation_and_subtracts_from_a_counter_clockwise_one():
    """Physics, not the mirror's bookkeeping: a positive yaw rate r (nose to starboard, about
    +z down) turns the hub clockwise seen from above, so a clockwise rotor's blades meet the
    air faster (U_T = (Omega + r) r_s) and lift more, a counter-clockwise rotor's slower
    ((Omega - r) r_s) and lift less; in hover with no inflow the lift at rest is
    k theta ((Omega +- r)^2 (R^3 - r0^3)/3): to 1e-12 at t = 0."""
    theta, r0, yaw = 0.08, 0.5, 2.0
    big_r = r0 + 4.91
    k = 0.5 * RHO * CHORD * A
    for clockwise, sign in ((False, -1.0), (True, 1.0)):
        sv = {"aero.model": 3, "rotor.clockwise": clockwise, "rotor.inflow": 3, "aero.V_inf": 0.0,
              "rotor.pitch_mode": 2, "rotor.pitch_base": theta, "blade.root_offset": r0,
              "hub.angular_velocity[3]": yaw}
        lift = simulate(sv, 1e-3, 1e-3, ("aero.lift",))["aero.lift"][0]
        closed = k * theta * (OMEGA + sign * yaw) ** 2 * (big_r**3 - r0**3) / 3.0
        assert abs(lift / closed - 1) < 1e-12, (clockwise, lift, closed)


def test_reverse_flow_over_the_whole_blade_is_computed_with_its_signs():
    """Stated behaviour: a blade that runs backwards through the air (rotor.omega = 5 rad/s, a
    counter-clockwise rotor, yaw rate 10 rad/s: the blade's net rotation is 5 rad/s the other
    way) is in reverse flow over its whole span; the linear lift then pushes a positively
    pitched blade down, k theta U_T|U_T| < 0, the closed form at rest (no inflow, r0 = 0.5 m):
    -k theta (5 rad/s)^2 (R^3 - r0^3)/3, to 1e-12; the run stays finite."""
    theta, r0 = 0.08, 0.5
    big_r = r0 + 4.91
    sv = {"aero.model": 3, "rotor.omega": 5.0, "rotor.inflow": 3, "aero.V_inf": 0.0,
          "rotor.pitch_mode": 2, "rotor.pitch_base": theta, "blade.root_offset": r0,
          "hub.angular_velocity[3]": 10.0}
    r = simulate(sv, 0.05, 1e-3, ("aero.lift", "tip.w", "root.shear"))
    closed = -0.5 * RHO * CHORD * A * theta * 25.0 * (big_r**3 - r0**3) / 3.0
    assert abs(r["aero.lift"][0] / closed - 1) < 1e-12
    assert all(np.isfinite(r[n]).all() for n in ("aero.lift", "tip.w", "root.shear"))


def test_the_advance_ratio_is_held_below_one_along_input_derivatives_and_speed_changes(lib):
    """mu <= 1 is enforced however it would be reached: a hub.velocity derivative that would
    pass it within a step refuses the step, and lowering the tunable rotor.omega between
    steps past it is refused with the old speed kept."""
    from fmi2_raw import OK, Instance

    with Instance(lib) as inst:
        inst.set_integer("aero.model", 3)
        inst.initialize()
        assert inst.set_real("hub.velocity[1]", 200.0) == OK  # mu = 0.92
        vr = inst.vrs(["hub.velocity[1]"])
        import ctypes

        order = (ctypes.c_int * 1)(1)
        der = (ctypes.c_double * 1)(30000.0)  # +30 m/s in 1 ms: mu = 1.05
        assert inst.lib.fmi2SetRealInputDerivatives(inst.c, vr, 1, order, der) == OK
        m = inst.log.mark()
        _error(inst, m, inst.do_step(0.0, 1e-3), "advance ratio mu = 1.05266")
    with Instance(lib) as inst:
        inst.set_integer("aero.model", 3)
        inst.initialize()
        assert inst.set_real("hub.velocity[1]", 200.0) == OK
        m = inst.log.mark()
        _error(inst, m, inst.set_real("rotor.omega", 40.0), "advance ratio mu = 1.018")
        assert inst.get_real("rotor.omega") == (OK, 44.5)
        assert inst.do_step(0.0, 1e-3) == OK


def _stiff_lag_blade(path, mass):
    """A uniform blade file (our CSV, docs/blade-files.md) 10^4 times stiffer than the NREL
    5 MW blade's root in every direction: its first lag mode is the rigid lag about the
    hinge."""
    with open(path, "w") as f:
        f.write("span_fraction, structural_twist, inertia_twist, mass, flap_inertia, lag_inertia, "
                "flap_stiffness, lag_stiffness, torsion_stiffness, axial_stiffness, cg_offset, "
                "sc_offset, tc_offset\n")
        f.write("-, rad, deg, kg/m, kg m, kg m, N m^2, N m^2, N m^2, N, m, m, m\n")
        for frac in (0.0, 1.0):
            f.write(f"{frac}, 0, 0, {mass}, 0.01, 0.01, 1e12, 1e12, 1e11, 1e13, 0, 0, 0\n")
    return str(path)


def test_the_lag_damper_adds_its_modal_damping(tmp_path):
    """A rigid blade on a lag hinge at e = 0.5 m (no lag spring; the rigid lag frequency
    nu^2 = (3/2) e/L from the centrifugal field, Johnson ch. 9): the lag damper c adds
    c/(2 I_zeta) to the decay rate of the lag motion, I_zeta = m L^3/3 about the hinge. Measured
    as the difference of the decay rates with and without the damper (the aerodynamic lag
    damping cancels), each fitted (least squares, a damped sinusoid about its equilibrium) to
    the lag angle after a profile-drag step: to 1 % (measured 0.08 %)."""
    mass, length, e = 10.0, 4.91, 0.5
    blade = _stiff_lag_blade(tmp_path / "stiff.csv", mass)
    i_zeta = mass * length**3 / 3.0
    c = 2.0 * i_zeta * 0.4  # 0.4 1/s of decay
    base = {"aero.model": 3, "blade.properties": blade, "blade.root": 2, "hinge.offset": e,
            "hinge.flap_stiffness": 0.0, "aero.drag_coefficient": 0.02, "aero.V_inf": 0.0,
            "rotor.pitch_mode": 2, "rotor.pitch_base": 0.05, "blade.length": length,
            "solver.elements": 6, "solver.modes": 4, "init.w_slope": 0.0,
            # From the paper's shape at rest (a blade file's default start is the
            # equilibrium, which has no lag transient to fit).
            "init.state": 2}

    def decay(sv):
        from scipy.optimize import curve_fit

        r = simulate(sv, 3.0, 1e-3, ("root.lag_angle",))
        t, z = r["time"][200:], r["root.lag_angle"][200:]
        wd = OMEGA * math.sqrt(1.5 * e / length)

        def model(t, c0, a, b, s, w):
            return c0 + np.exp(-s * t) * (a * np.cos(w * t) + b * np.sin(w * t))

        p0 = [z[-1], z[0] - z[-1], 0.0, 0.3, wd]
        p, _ = curve_fit(model, t, z, p0=p0, maxfev=20000)
        return p[3]

    plain = decay(base)
    damped = decay({**base, "hinge.lag_damping": c})
    added = damped - plain
    print(f"lag damper: decay {plain:.4f} -> {damped:.4f} 1/s, added {added:.4f} vs c/(2I) {c / (2 * i_zeta):.4f}")
    assert abs(added / (c / (2 * i_zeta)) - 1) < 1e-2, (plain, damped)


@pytest.mark.parametrize("model", [2, 3])
def test_the_hub_loads_are_the_root_loads_turned_into_body_axes(model):
    """Independent of the FMU's frame code: a blade at azimuth psi (from the tail, counter-
    clockwise) whose root flap moment M is positive tip-up pushes the hub, in body axes
    (x forward, y starboard, z down), with (-M sin psi, -M cos psi, 0)
    (examples/four_blade_rotor.py's rule turned from its x-aft, z-up axes), its torque tau about
    e_r = (-cos psi, sin psi, 0) and its lag moment about n = (0, 0, -1); the force
    F_r e_r + F_t e_t + F_n n with e_t = (sin psi, cos psi, 0). Both the paper's hover stepping
    and forward flight, to 1e-12 of the largest load."""
    sv = {"aero.model": model, "rotor.azimuth": 0.7}
    if model == 3:
        sv["hub.velocity[1]"] = 20.0
    names = ["blade.azimuth", "root.flap_moment", "root.torque", "root.lag_moment",
             "root.force[1]", "root.inplane_shear", "root.shear"] + \
        [f"hub.{k}[{i}]" for k in ("force", "moment") for i in (1, 2, 3)]
    r = simulate(sv, 0.05, 1e-3, names)
    psi, m, tau, lag = r["blade.azimuth"], r["root.flap_moment"], r["root.torque"], r["root.lag_moment"]
    fr, ft, fn = r["root.force[1]"], r["root.inplane_shear"], r["root.shear"]
    s, c = np.sin(psi), np.cos(psi)
    expect = {
        "hub.moment[1]": -m * s - tau * c, "hub.moment[2]": -m * c + tau * s, "hub.moment[3]": -lag,
        "hub.force[1]": -fr * c + ft * s, "hub.force[2]": fr * s + ft * c, "hub.force[3]": -fn,
    }
    scale = max(np.abs(r[n]).max() for n in expect)
    for n, e in expect.items():
        assert np.abs(r[n] - e).max() <= 1e-12 * scale, (n, np.abs(r[n] - e).max())


def test_prandtl_tip_loss_against_the_integrated_lift():
    """aero.tip_loss with rotor.blades = 4: at rest in hover with an external uniform inflow
    (nu_0 = 0.05) the lift is the integral of k (theta U_T^2 - U_P U_T) F(r) with Prandtl's
    F = (2/pi) arccos exp(-(N/2)(R - r)/(r sin phi)), sin phi = U_P/U, computed here by
    adaptive quadrature (scipy.integrate.quad): to 1e-3 (the FMU's three Gauss points per
    element meet F's steep fall at the tip); and it is below the lift without tip loss."""
    from scipy.integrate import quad

    theta, nu0, r0, n = 0.1, 0.05, 0.5, 4
    big_r = r0 + 4.91
    k = 0.5 * RHO * CHORD * A
    up = nu0 * OMEGA * big_r

    def lift_density(r, tip_loss):
        ut = OMEGA * r
        f = 1.0
        if tip_loss:
            sin_phi = up / math.hypot(ut, up)
            f = 2 / math.pi * math.acos(math.exp(-(n / 2) * (big_r - r) / (r * sin_phi)))
        return k * (theta * ut * ut - up * ut) * f

    sv = {"aero.model": 3, "rotor.inflow": 3, "inflow.nu[1]": nu0, "aero.V_inf": 0.0,
          "rotor.pitch_mode": 2, "rotor.pitch_base": theta, "blade.root_offset": r0,
          "aero.tip_loss": True, "rotor.blades": n}
    with_loss = simulate(sv, 1e-3, 1e-3, ("aero.lift",))["aero.lift"][0]
    without = simulate({**sv, "aero.tip_loss": False}, 1e-3, 1e-3, ("aero.lift",))["aero.lift"][0]
    ref = quad(lambda r: lift_density(r, True), r0, big_r, limit=200, epsabs=0, epsrel=1e-12)[0]
    ref0 = quad(lambda r: lift_density(r, False), r0, big_r, epsrel=1e-12)[0]
    print(f"tip loss: lift {with_loss:.3f} vs {ref:.3f} ({with_loss / ref - 1:.1e}); without {without:.3f} vs {ref0:.3f}")
    assert abs(with_loss / ref - 1) < 1e-3 and abs(without / ref0 - 1) < 1e-12
    assert with_loss < without
