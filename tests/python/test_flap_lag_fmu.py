"""The FMU's near-rigid hinged blade against the flap-lag reference (flap_lag_reference.py,
itself checked by second methods in test_flap_lag_reference.py).

The blade: a uniform CSV blade (10 kg/m, flap and lag stiffness EI 1e9 N m², some 1e4 times the
Bo 105's; no torsion field) on coincident flap and lag hinges at `hinge.offset` with the
springs `hinge.flap_stiffness`, `hinge.lag_stiffness` and the damper `hinge.lag_damping`,
coned by `rotor.precone`, `solver.modes` = 2 (the two hinge rotations). In vacuum
(`aero.model = none`):

(a) the C API linearization (rb_instance_new_at, rb_instance_linearize; the library loaded by
    examples/ground_resonance.load) against the reference's closed-form eigenvalues at
    β_p = 0, 2.5° and 10°, to 1e-3 of their modulus (the blade coned at its hinge, the
    structure's tension Ω² cos β_p ∫ m (e + ξ cos β_p); coned about the hub centre instead the
    lag frequency would be 6.2e-3 low at 10°);
(b) an fmpy co-simulation started with the flap alone (init.w_slope, the flap angle of the
    hinged blade): the lag follows through the Coriolis coupling, and the frequencies and
    decay rates fitted to root.flap_angle and root.lag_angle are the reference's to 1e-3.

In hover (`aero.model = blade_element`, external uniform inflow λ = 0.05, linear lift):

(c) without precone, the linearization about the undeflected blade against the reference's at
    the same point, to 1e-3;
(d) Ormiston & Hodges' eigenvalues about the equilibrium, the precone relieving the cone, to
    1e-3 (measured 4.7e-4), and about the undeflected axis against the reference there, with
    and without the transport velocity of the deflection in the section velocity (the model
    has it); the flap-lag stability boundary, a strict xfail (TRANSPORT_GAP: 1.1e-3 high);
    without precone, the model started in its hover equilibrium (init.state = equilibrium):
    the boundary, a strict xfail (2.6 % low).

What the model linearizes about. Its blade-element engine is linear in the elastic
deflection about the coned undeflected axis (its Coriolis loads are those of the moving blade on
the coned triad, flight/gyroscopic.rs), and the linearization is taken at the instance's
state, which starts undeflected (init.w_slope = 0). With precone and no aerodynamics that
is not an equilibrium (the centrifugal force flattens the blade onto its flap spring), so the
reference is evaluated at the same point: the Jacobian of its nonlinear Lagrange equations at
β = 0 (relative to the precone), ζ = 0, rates zero — fl.linearized(blade, (0, 0)), which is
exactly that Jacobian because the mass matrix I diag(cos²ζ, 1) is stationary at ζ = 0. About
the true (flattened) equilibrium the reference's frequencies would differ by far more than the
tolerance (flap 1.7e-3, lag 7.7e-3 at 2.5°; 2.5e-2 and 0.13 at 10°; printed): the
comparison is of the same linearization, not of a looser one.
"""

import math
import pathlib
import shutil
import sys

import numpy as np
import pytest
from scipy.optimize import least_squares

import flap_lag_reference as fl

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples"))
import ground_resonance as ex  # noqa: E402

OMEGA, E, L, MASS = 44.5, 0.5, 4.91, 10.0
K_BETA, K_ZETA = 2e5, 5e4
EI = 1e9


def reference(**kw):
    args = dict(omega=OMEGA, offset=E, length=L, mass=MASS, k_beta=K_BETA, k_zeta=K_ZETA)
    args.update(kw)
    return fl.Blade(**args)


@pytest.fixture(scope="module")
def blade_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("flap_lag") / "rigid.csv"
    path.write_text("# a near-rigid uniform blade (tests/python/test_flap_lag_fmu.py)\n"
                    "span_fraction, mass, flap_stiffness, lag_stiffness\n"
                    "-, kg/m, N m^2, N m^2\n"
                    f"0.0, {MASS!r}, {EI!r}, {EI!r}\n"
                    f"1.0, {MASS!r}, {EI!r}, {EI!r}\n")
    return str(path.resolve())


def parameters(blade_file, ref, aero=4, inflow=1, w_slope=0.0, init_state=2):
    """The FMU parameters of the reference blade (blade file first: it sets others' defaults).
    aero: `aero.model` (4 none, 3 blade_element); inflow: `rotor.inflow` (1 uniform: none
    under `aero.model = none`; 3 external); init_state: `init.state` (2 paper: the shape
    init.w_slope·x at rest; 3 equilibrium)."""
    p = {
        "blade.properties": blade_file,
        "blade.length": ref.length,
        "blade.root": 2,
        "hinge.offset": ref.offset,
        "hinge.flap_stiffness": ref.k_beta,
        "hinge.lag_stiffness": ref.k_zeta,
        "hinge.lag_damping": ref.c_zeta,
        "rotor.precone": ref.precone,
        "rotor.blades": 1,
        "rotor.omega": ref.omega,
        "aero.model": aero,
        "rotor.inflow": inflow,
        "rotor.pitch_mode": 2,
        "rotor.pitch_base": ref.theta0,
        "init.state": init_state,
        "init.w_slope": w_slope,
        "init.theta_slope": 0.0,
        "solver.elements": 8,
        "solver.modes": 2,
    }
    if aero != 4:
        p.update({"aero.rho": ref.rho_air, "blade.chord": ref.chord,
                  "aero.lift_slope": ref.lift_slope, "aero.moment_arm": 0.0})
    return p


def linearize(lib, params, inputs=None):
    """The C API's A (the instance's state at t = 0) and its state names."""
    out, (states, _, _) = ex.linearize_at(lib, params, {"aero.V_inf": 0.0, **(inputs or {})})
    return out["A"], states


def reference_eigenvalues(ref, q0=(0.0, 0.0)):
    """(flap, lag) eigenvalues (upper half-plane) of the reference linearized about q0."""
    return fl.eigenvalues(ref, np.asarray(q0, dtype=float))


def nearest(eig, want):
    return eig[np.argmin(np.abs(eig - want))]


@pytest.fixture(scope="module")
def lib(fmu_path):
    return ex.load(fmu_path)


@pytest.mark.parametrize("c_zeta", [0.0, 2000.0])
@pytest.mark.parametrize("precone_deg", [0.0, 2.5, 10.0])
def test_linearization_has_the_coupled_frequencies(lib, blade_file, precone_deg, c_zeta):
    """The C API linearization's two modes against the reference's closed form (M, G, D, K at
    the coned undeflected axis, module docstring), each eigenvalue to 1e-3 of its modulus
    (the blade's residual elasticity: 2.3e-5 on the flap frequency without precone). With
    precone the flap-lag coupling is the Coriolis term 2 Ω I sin β_p ζ̇, β̇ alone; without it
    (G = 0 in the reference) the eigenvalues would be off by 0.32 % at 2.5° and 5 % at 10°,
    asserted to be well outside the tolerance so the check can tell."""
    ref = reference(precone=math.radians(precone_deg), c_zeta=c_zeta)
    a, states = linearize(lib, parameters(blade_file, ref))
    eig = np.linalg.eigvals(a)
    flap, lag = reference_eigenvalues(ref)
    got_f, got_l = nearest(eig, flap), nearest(eig, lag)
    err_f, err_l = abs(got_f - flap) / abs(flap), abs(got_l - lag) / abs(lag)
    q_eq = fl.equilibrium(ref)
    flap_eq, lag_eq = reference_eigenvalues(ref, q_eq)
    print(f"\nprecone {precone_deg} deg, c_zeta {c_zeta}: states {states}\n"
          f"  flap {got_f:.6f} (reference {flap:.6f}, {err_f:.1e}), "
          f"lag {got_l:.6f} (reference {lag:.6f}, {err_l:.1e}); about the flattened "
          f"equilibrium beta0 = {q_eq[0]:+.2e} rad the reference would have flap {flap_eq:.5f}, "
          f"lag {lag_eq:.5f}")
    if precone_deg:
        mass, _, damp, k = fl.linearized(ref, np.zeros(2))
        minv = np.linalg.inv(mass)
        a0 = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ k, -minv @ damp]])
        eig0 = np.linalg.eigvals(a0)
        off = max(abs(nearest(eig0, flap) - flap) / abs(flap),
                  abs(nearest(eig0, lag) - lag) / abs(lag))
        print(f"  without the Coriolis term: off by {off:.2%}")
        assert off > 3e-3
    assert err_f < 1e-3 and err_l < 1e-3


def cosimulate(fmu_path, params, stop, step, outputs=("root.flap_angle", "root.lag_angle"),
               inputs=None):
    """t and the outputs per communication point of an fmpy co-simulation (FMU2Slave) with
    the parameters and the inputs (held; aero.V_inf = 0, the others at their defaults)."""
    inputs = {"aero.V_inf": 0.0, **(inputs or {})}
    import fmpy
    from fmpy.fmi2 import FMU2Slave
    from fmpy.model_description import read_model_description

    md = read_model_description(fmu_path)
    var = {v.name: v for v in md.modelVariables}
    unzipdir = fmpy.extract(fmu_path)
    slave = None
    try:
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="blade")
        slave.instantiate()
        for name, value in params.items():
            v = var[name]
            setter = {"Real": slave.setReal, "Integer": slave.setInteger,
                      "Enumeration": slave.setInteger, "String": slave.setString}[v.type]
            setter([v.valueReference], [value])
        slave.setupExperiment(startTime=0.0, stopTime=stop)
        slave.enterInitializationMode()
        slave.setReal([var[k].valueReference for k in inputs], list(inputs.values()))
        slave.exitInitializationMode()
        vr = [var[n].valueReference for n in outputs]
        n = round(stop / step)
        t, y = np.arange(n + 1) * step, np.empty((n + 1, len(outputs)))
        for i in range(n + 1):
            y[i] = slave.getReal(vr)
            if i < n:
                slave.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
        slave.terminate()
    finally:
        if slave is not None:
            slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return t, y


def fit_two_modes(t, y, lam):
    """Least squares fit of every column of y to c + Σₖ e^{sₖt}(aₖ cos ωₖt + bₖ sin ωₖt), the two
    modes (sₖ + iωₖ) shared by the columns, each column its own c, a, b; started 1 % off lam.
    Returns the fitted (s₁ + iω₁, s₂ + iω₂)."""
    ncol = y.shape[1]
    scale = np.abs(y - y.mean(axis=0)).max(axis=0)

    def model(p):
        s = p[:4]
        out = []
        for j in range(ncol):
            c, a1, b1, a2, b2 = p[4 + 5 * j: 9 + 5 * j]
            out.append((c + np.exp(s[0] * t) * (a1 * np.cos(s[1] * t) + b1 * np.sin(s[1] * t))
                        + np.exp(s[2] * t) * (a2 * np.cos(s[3] * t) + b2 * np.sin(s[3] * t))
                        - y[:, j]) / scale[j])
        return np.concatenate(out)

    p0 = [lam[0].real * 1.01, lam[0].imag * 1.01, lam[1].real * 0.99, lam[1].imag * 0.99]
    for j in range(ncol):
        p0 += [y[-1, j], scale[j], 0.0, scale[j], 0.0]
    p = least_squares(model, p0, xtol=1e-15, ftol=1e-15, gtol=1e-15, method="lm").x
    return complex(p[0], p[1]), complex(p[2], p[3])


def held_cone(ref):
    """The reference with the vertical hub acceleration (hub.acceleration[3], down) whose
    inertial load holds the blade on its coned undeflected axis: the flap equation's
    centrifugal flattening S A·b_β + I C·b_β at β = ζ = 0 cancelled (it is affine in the hub
    acceleration: two evaluations), so that (0, 0) is the equilibrium of the nonlinear
    equations and the model's linearization point at once."""
    f = [fl.rhs(ref.with_(hub_accel=(0.0, 0.0, a)))(0.0, np.zeros(4))[2] for a in (0.0, 1.0)]
    return ref.with_(hub_accel=(0.0, 0.0, -f[0] / (f[1] - f[0])))


def jacobian(ref, h=1e-6):
    """The state matrix of the reference's nonlinear equations at β = ζ = 0, rates 0, by
    central differences (test_flap_lag_reference checks them against the closed form to
    1e-8): the closed form's linearized() takes no hub motion."""
    f = fl.rhs(ref)
    jac = np.zeros((4, 4))
    for j in range(4):
        d = np.zeros(4)
        d[j] = h
        jac[:, j] = (f(0.0, d) - f(0.0, -d)) / (2 * h)
    return jac


def upper_modes(a, like):
    """The two eigenvalues of a (upper half-plane) nearest `like` (flap, lag)."""
    eig = np.linalg.eigvals(a)
    return tuple(nearest(eig, w) for w in like)


def linear_response(a, t, y0):
    """y(t) = e^{At} y0 of the linear system, by its eigenvectors."""
    lam, vec = np.linalg.eig(a)
    c = np.linalg.solve(vec, np.asarray(y0, float))
    return ((vec * c) @ np.exp(np.outer(lam, t))).real


def state_matrix(ref, q0=(0.0, 0.0)):
    mass, gyro, damp, k = fl.linearized(ref, np.asarray(q0, dtype=float))
    minv = np.linalg.inv(mass)
    return np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ k, -minv @ (gyro + damp)]])


@pytest.mark.parametrize("precone_deg, omega", [(2.5, OMEGA), (10.0, 30.0)])
def test_cosimulated_flap_start_has_the_coupled_modes(fmu_path, lib, blade_file, precone_deg,
                                                      omega):
    """fmpy co-simulation (1 ms steps, 1.5 s) of the blade released from a 1e-3 rad flap
    deflection (init.w_slope), the lag at rest, the lag damper 2000 N m s/rad: the lag moves
    only through the Coriolis coupling. In vacuum the blade would flatten by several times its
    precone from there (module docstring), far from where the model is linear, so the cone is
    held by the vertical hub acceleration of held_cone (33 g at 2.5°; at 10° the rotor turns at
    30 rad/s to keep it, 60 g, inside the input's 100 g): (0, 0) is then the
    equilibrium of the model and of the reference. The model applies the hub-motion loads to
    the undeflected blade (docs/model.md §8, "What is left out": the elastic displacement in
    the inertial lever arms), so they give it no stiffness — its C API linearization with the
    acceleration is the one without, asserted to 1e-9 — and the reference is taken the same
    way: the acceleration's load a constant generalized force, the linear system
    fl.linearized about the coned axis (the exact reference's geometric stiffness of the load,
    S a sin β_p, is printed beside it). The two modes fitted jointly to root.flap_angle and
    root.lag_angle (fit_two_modes) have the reference's eigenvalues to 1e-3 of their modulus,
    and the flap and lag histories are the reference's linear response from the same start to
    3e-2 of their peaks (the phase that a frequency error of 1e-3 builds over the run,
    1e-3 ω_ζ t ≈ 3e-2; measured 6e-3 at 2.5°, where the lag frequency is 3.2e-4 off). The
    amplitude's own nonlinear part, 2 Ω I β β̇, is β/sin β_p of the coupling at most."""
    bp = math.radians(precone_deg)
    base = reference(precone=bp, c_zeta=2000.0, omega=omega)
    held = held_cone(base)
    a_z = held.hub_accel[2]
    a_ref = state_matrix(base)
    flap, lag = reference_eigenvalues(base)
    exact = upper_modes(jacobian(held), (flap, lag))
    a_free, _ = linearize(lib, parameters(blade_file, base))
    a_held, _ = linearize(lib, parameters(blade_file, base), {"hub.acceleration[3]": a_z})
    assert np.abs(a_held - a_free).max() < 1e-9 * np.abs(a_free).max()
    beta0 = 1e-3
    params = parameters(blade_file, base, w_slope=beta0)
    t, y = cosimulate(fmu_path, params, 1.5, 1e-3, inputs={"hub.acceleration[3]": a_z})
    got = fit_two_modes(t, y, (flap, lag))
    want = linear_response(a_ref, t, [beta0, 0.0, 0.0, 0.0])
    lag_peak = np.abs(want[1]).max()
    lag_err = np.abs(y[:, 1] - want[1]).max() / lag_peak
    flap_err = np.abs(y[:, 0] - want[0]).max() / np.abs(want[0]).max()
    print(f"\nprecone {precone_deg}: hub acceleration {a_z:.3f} m/s^2 (the exact reference with "
          f"its geometric stiffness: flap {exact[0]:.5f}, lag {exact[1]:.5f}); fitted flap "
          f"{got[0]:.6f} (reference {flap:.6f}, {abs(got[0] - flap) / abs(flap):.1e}), lag "
          f"{got[1]:.6f} (reference {lag:.6f}, {abs(got[1] - lag) / abs(lag):.1e}); lag peak "
          f"{lag_peak:.3e} rad, history off by {lag_err:.1e} of it, flap history {flap_err:.1e}")
    assert abs(got[0] - flap) < 1e-3 * abs(flap)
    assert abs(got[1] - lag) < 1e-3 * abs(lag)
    assert lag_peak > 1e-2 * beta0 * math.sin(bp)
    assert lag_err < 3e-2
    assert flap_err < 3e-2


def test_cosimulated_flap_start_without_precone_leaves_the_lag_at_rest(fmu_path, blade_file):
    """Without precone the linear coupling vanishes (G ∝ sin β_p, K diagonal at zero cone): a
    1e-5 rad flap-only start leaves the lag at rest but for the second-order Coriolis force
    2 Ω I β β̇ (test_flap_lag_reference: 1.2e-3 of the flap for a 1e-3 rad start, so 1.2e-5 of
    it at 1e-5 rad; measured 1.2e-5), asserted below 1e-4 of the flap amplitude."""
    ref = reference()
    beta0 = 1e-5
    t, y = cosimulate(fmu_path, parameters(blade_file, ref, w_slope=beta0), 0.5, 1e-3)
    lag = np.abs(y[:, 1]).max()
    print(f"\nlag {lag:.2e} rad for a flap start of {beta0} rad")
    assert np.abs(y[:, 0]).max() > 0.5 * beta0
    assert lag < 1e-4 * beta0


# Hover with aerodynamics: `aero.model = blade_element`, `rotor.inflow = external` with the
# uniform inflow inflow.nu[1] = λ (normalised by Ω R, R = e + L) — the reference's uniform v_i =
# λ Ω R exactly — linear lift (a = 5.7, no drag, no tip loss), θ0 at the root (no twist).
LAMBDA = 0.05


def hover(theta0=0.2, precone=0.0, **kw):
    return reference(rho_air=1.225, theta0=theta0, inflow=LAMBDA * OMEGA * (E + L),
                     precone=precone, **kw)


def hover_eigenvalues(lib, blade_file, ref):
    """The C API linearization's (flap, lag) eigenvalues of the hovering blade, matched to the
    reference's about the undeflected axis."""
    a, _ = linearize(lib, parameters(blade_file, ref, aero=3, inflow=3),
                     {"inflow.nu[1]": LAMBDA})
    return upper_modes(a, reference_eigenvalues(ref))


@pytest.mark.parametrize("theta0", [0.1, 0.2, 0.3])
def test_hover_linearization_about_the_undeflected_blade(lib, blade_file, theta0):
    """Without precone: the C API linearization of the hovering blade (taken at the instance's
    undeflected initial state, rates zero) against the Jacobian of the reference's nonlinear
    equations with quasi-steady strip aerodynamics at the same point (fl.linearized about
    β = ζ = 0: the aerodynamic stiffness, damping and flap-lag rate coupling of Ormiston &
    Hodges' linear equations with β0 = ζ0 = 0), each eigenvalue to 1e-3 (measured 2.4e-5, the
    residual elasticity). The point is not the hover equilibrium (the blade cones to β0, lags
    to ζ0): the eigenvalues about it are printed beside, and the comparison at the equilibrium
    is the test below."""
    ref = hover(theta0)
    got = hover_eigenvalues(lib, blade_file, ref)
    want = reference_eigenvalues(ref)
    q_eq = fl.equilibrium(ref)
    at_eq = reference_eigenvalues(ref, q_eq)
    for name, g, w, x in zip(("flap", "lag"), got, want, at_eq):
        err = abs(g - w) / abs(w)
        print(f"\ntheta0 {theta0}: {name} {g:.6f} (reference {w:.6f}, {err:.1e}); about the "
              f"equilibrium ({q_eq[0]:+.4f}, {q_eq[1]:+.4f}) rad: {x:.5f}")
        assert err < 1e-3
    assert got[1].real < -0.05


def cone_relieved(theta0, nu_beta, nu_zeta, precone=None):
    """The Ormiston-Hodges blade (hinge at the shaft, e = 0, so that ν_β² = 1 + k_β/(IΩ²)
    and ν_ζ² = k_ζ/(IΩ²)) in hover, its precone the equilibrium cone (so that the flap
    spring is unloaded and the equilibrium flap angle relative to the precone is zero, to
    1e-12 rad: the model's linearization point in flap). The lag's equilibrium deflection ζ0
    (the induced drag's) remains."""
    b = reference(offset=0.0, rho_air=1.225, theta0=theta0, inflow=LAMBDA * OMEGA * L)
    b = b.with_(k_beta=b.I * OMEGA**2 * (nu_beta**2 - 1.0), k_zeta=b.I * OMEGA**2 * nu_zeta**2)
    if precone is None:
        p = 0.0
        for _ in range(40):
            p += fl.equilibrium(b.with_(precone=p))[0]
        precone = p
    return b.with_(precone=precone)


OH_CASE = dict(theta0=0.2, nu_beta=1.1)


def test_cone_relieved_blade_is_at_equilibrium_in_flap():
    """The precone of cone_relieved leaves the equilibrium flap angle at zero (1e-12 rad)."""
    b = cone_relieved(OH_CASE["theta0"], OH_CASE["nu_beta"], 1.0)
    q = fl.equilibrium(b)
    print(f"\nprecone {b.precone:.6f} rad; equilibrium beta {q[0]:.1e}, zeta {q[1]:+.5f} rad")
    assert abs(q[0]) < 1e-12
    assert 0.02 < b.precone < 0.2


# The model linearizes about the undeflected coned axis (with the transport velocity
# Ω n × u of the deflection in the section velocity: −Ω w sin β_p in plane, Ω v sin β_p
# normal to the section), the reference's boundary is about its own equilibrium (the lag
# deflected by the induced drag, ζ0 = −2.9e-3 rad, and the lag difference above): the lower
# lag boundary comes out 1.1e-3 above the reference's, against the 1e-3 asked.
TRANSPORT_GAP = pytest.mark.xfail(
    strict=True, raises=AssertionError, reason="linearized about the undeflected axis, not "
    "the reference's equilibrium (ζ0 = −2.9e-3 rad): the lag stability boundary 1.1e-3 above "
    "Ormiston & Hodges' (1.09965 against 1.09840), the 1e-3 asked")


def model_lag_real(lib, blade_file, ref):
    """The larger real part of the C API linearization's two modes (the lag's: the flap mode
    decays at some 8 1/s)."""
    return max(g.real for g in hover_eigenvalues(lib, blade_file, ref))


def test_ormiston_hodges_eigenvalues_at_the_equilibrium(lib, blade_file):
    """Ormiston & Hodges (1972) in hover, the precone relieving the cone (cone_relieved,
    θ0 = 0.2, λ = 0.05, ν_β = 1.1, ν_ζ = 1.0): the C API linearization against the reference
    linearized about its equilibrium (β0 = 0 relative to the precone, ζ0 = −2.9e-3 rad from
    the induced drag; fl.eigenvalues), each eigenvalue to 1e-3. (About the undeflected axis,
    the model's linearization point, the reference's eigenvalues are within 1e-4 of these.)
    Measured: flap 4.2e-4, lag 4.7e-4."""
    ref = cone_relieved(nu_zeta=1.0, **OH_CASE)
    got = hover_eigenvalues(lib, blade_file, ref)
    want = fl.eigenvalues(ref)
    for name, g, w in zip(("flap", "lag"), got, want):
        err = abs(g - w) / abs(w)
        print(f"\n{name} {g:.6f} (reference {w:.6f}, {err:.1e})")
        assert err < 1e-3


def undeflected_reference(ref, got, transport_velocity):
    """The reference's two modes linearized about the undeflected coned axis (the model's
    linearization point), nearest the model's."""
    mass, gyro, damp, k = fl.linearized(ref, np.zeros(2), transport_velocity=transport_velocity)
    minv = np.linalg.inv(mass)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ k, -minv @ (gyro + damp)]])
    return upper_modes(a, got)


@pytest.mark.parametrize("nu_zeta", [0.9, 1.0, 1.15])
def test_ormiston_hodges_about_the_undeflected_axis(lib, blade_file, nu_zeta):
    """The model linearizes about the undeflected coned axis: against the reference linearized
    there (fl.linearized about (0, 0)), with the transport velocity Ω n × u of the deflection
    in the section velocity, each eigenvalue to 1e-3 (measured: flap 2e-5, lag 3.7e-4 to
    5.9e-4, a lag difference of the aerodynamics not found yet); without the term in the
    reference the lag is off by more, 1.0e-3 to 1.5e-3 (asserted: the comparison sees it)."""
    ref = cone_relieved(nu_zeta=nu_zeta, precone=cone_relieved(nu_zeta=1.0, **OH_CASE).precone,
                        **OH_CASE)
    got = hover_eigenvalues(lib, blade_file, ref)
    want = undeflected_reference(ref, got, True)
    without = undeflected_reference(ref, got, False)
    errs = [abs(g - w) / abs(w) for g, w in zip(got, want)]
    gap = abs(got[1] - without[1]) / abs(without[1])
    print(f"\nnu_zeta {nu_zeta}: model {got[0]:.5f}, {got[1]:.5f}; reference {want[0]:.5f}, "
          f"{want[1]:.5f}: {errs[0]:.1e}, {errs[1]:.1e}; without the transport velocity the "
          f"lag is {gap:.1e} off")
    assert errs[0] < 1e-3 and errs[1] < 1e-3
    assert gap > errs[1]


def lag_boundary(real_part, lo, hi, tol=1e-10):
    """ν_ζ in [lo, hi] at which real_part(ν_ζ) changes sign, by bisection."""
    f_lo = real_part(lo)
    if f_lo * real_part(hi) > 0:
        raise ValueError(f"lag_boundary: no sign change of the lag real part on [{lo}, {hi}]")
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if real_part(mid) * f_lo > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@TRANSPORT_GAP
def test_ormiston_hodges_stability_boundary(lib, blade_file):
    """The flap-lag stability boundary of Ormiston & Hodges (1972): at θ0 = 0.2, λ = 0.05,
    ν_β = 1.1, the precone relieving the cone of ν_ζ = 1 (2.65°), the lag mode is unstable for
    ν_ζ from about ν_β to 1.21. The lower boundary, where the lag's real part crosses zero, by
    bisection on the reference linearized about its equilibrium (re-solved at every ν_ζ, the
    same precone) and on the C API linearization: to 1e-3. The model's lag must first change
    sign across the reference's boundary ±2 %."""
    precone = cone_relieved(nu_zeta=1.0, **OH_CASE).precone

    def blade(nu):
        return cone_relieved(nu_zeta=nu, precone=precone, **OH_CASE)

    def ref_real(nu):
        return max(lam.real for lam in fl.eigenvalues(blade(nu)))

    def model_real(nu):
        return model_lag_real(lib, blade_file, blade(nu))

    want = lag_boundary(ref_real, 1.0, 1.15)
    below, above = model_real(0.98 * want), model_real(1.02 * want)
    print(f"\nreference boundary nu_zeta {want:.6f}; model's lag real part {below:+.5f} at "
          f"-2 %, {above:+.5f} at +2 % (reference {ref_real(0.98 * want):+.5f}, "
          f"{ref_real(1.02 * want):+.5f})")
    assert below < 0.0 < above
    got = lag_boundary(model_real, 0.98 * want, 1.02 * want)
    print(f"model boundary {got:.6f} ({got / want - 1:+.1e})")
    assert got == pytest.approx(want, rel=1e-3)


@pytest.mark.xfail(
    strict=True, raises=AssertionError,
    reason="about its deflected hover equilibrium (init.state = equilibrium, cone 0.038 rad) "
    "the model's lag stability boundary lies 2.6 % below Ormiston & Hodges' (1.0079 against "
    "1.0352): it is linear in the deflection about the undeflected axis (products of the "
    "static cone with the motion, its transport velocity and geometric stiffness, left out)")
def test_ormiston_hodges_stability_boundary_from_the_equilibrium_start(lib, blade_file):
    """Ormiston & Hodges (1972) without precone (θ0 = 0.2, λ = 0.05, ν_β = 1.1, e = 0): the
    model started in its static hover equilibrium (init.state = equilibrium: cone 0.038 rad,
    lag −2.9e-3 rad) and linearized there, against the reference linearized about its own
    equilibrium (re-solved at every ν_ζ): the lower lag stability boundary in ν_ζ, by
    bisection on both, to 1e-3 (the reference's: 1.0352)."""

    def blade(nu):
        return cone_relieved(nu_zeta=nu, precone=0.0, **OH_CASE)

    def ref_real(nu):
        return max(lam.real for lam in fl.eigenvalues(blade(nu)))

    def model_real(nu):
        a, _ = linearize(lib, parameters(blade_file, blade(nu), aero=3, inflow=3, init_state=3),
                         {"inflow.nu[1]": LAMBDA})
        return float(np.max(np.linalg.eigvals(a).real))

    want = lag_boundary(ref_real, 0.8, OH_CASE["nu_beta"])
    got = lag_boundary(model_real, 0.8, OH_CASE["nu_beta"])
    print(f"\nlag stability boundary nu_zeta from the equilibrium start: model {got:.6f}, "
          f"reference {want:.6f} ({got / want - 1:+.1e})")
    assert got == pytest.approx(want, rel=1e-3)
