"""The root force of a rigid flapping blade in forward flight through the FMU against Newton's
law (rigid_rotor.hinge_root_force: F = F_aero n − ∫ m a, derived and checked against the
kinematics in test_rigid_rotor_reference.py), every component of `root.force`:

    F_r = −F_aero β + S Ω²           (the lift tilted with the blade; the centrifugal force)
    F_t = F_ip + 2 S Ω β β̇           (the in-plane aerodynamic load; the Coriolis force of
                                       the flapping blade, moving inward as it flaps)
    F_u = F_aero − S β̈               (the lift; the blade's own inertia)

to first order about the coned, flapping blade (the model is linear in the deflection; the
second-order terms hinge_root_force keeps, S Ω² β²/2, S β̈ β, S β̇², are printed beside).
The blade is flight_setup.rigid (γ = 8, a central hinge, EI 10⁶ times the paper's) at
μ = 0.2 with θ0 = 0.12, θ1s = −0.03, λ = 0.04, after 12 revolutions; β = `root.flap_angle`,
β̇ = `tip.w_dot`/R from the FMU, β̈ by central differences of β̇.

F_aero and F_ip are the strip loads of rigid_rotor (the small-angle section load with reverse
flow, F_n = k(θ U_T|U_T| − U_P|U_T|) and F_t = −F_n U_P/U_T, no profile drag: the FMU's
`aero.drag_coefficient` is 0) integrated on the FMU's own rule, three Gauss points on each of
its eight elements: the exact integral differs from that rule by up to 1e-3 across the
reverse-flow kink r = −μ R sin ψ, which is the rule's error, not a difference of the loads
(printed). What is left out, and bounds each check: the blade's residual elasticity,
3 (Ω/ω_el)² of the loads (test_forward_flight.residual_elasticity's argument), and the
difference quotient's truncation, h² β⁽⁴⁾/6 with β⁽⁴⁾ bounded by (2Ω)² β̈ (the flapping's
harmonics above the first are a tenth of it). The comparison is of the harmonics 0 to 8/rev
of the last revolution (least squares on the sampled azimuth): the elastic flap mode, at
2.6 kHz (363/rev), rings at about 1e-4 of the shear, excited by the load's kinks where the
stations cross the reverse-flow boundary, and the rigid reference has no such mode."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

import rigid_rotor as rr
from flight_setup import A, CHORD, OMEGA, RADIUS, RHO, rigid

GAMMA, THETA0, LAM, THETA1S, MU = 8.0, 0.12, 0.04, -0.03, 0.2
H = 1e-4
ELEMENTS, GAUSS = 8, 3


@pytest.fixture(scope="module")
def run(fmu_path):
    sv = rigid(GAMMA, **{"rotor.pitch_base": THETA0, "rotor.cyclic_sin": THETA1S,
                         "inflow.nu[1]": LAM, "hub.velocity[1]": MU * OMEGA * RADIUS})
    names = ["root.flap_angle", "blade.azimuth", "tip.w_dot", "root.force[1]",
             "root.force[2]", "root.force[3]", "aero.lift", "freq.bending[2]"]
    r = simulate_fmu(fmu_path, stop_time=12 * 2 * math.pi / OMEGA, step_size=H,
                     output_interval=H, start_values=sv, output=names)
    n = int(2 * math.pi / OMEGA / H)
    bd_all = np.asarray(r["tip.w_dot"]) / RADIUS
    # The last revolution, clear of the series' end (the differences need both neighbours).
    sl = slice(-n - 3, -3)
    out = {k: np.asarray(r[k], dtype=float)[sl] for k in names}
    out["beta_dot"] = bd_all[sl]
    out["beta_ddot"] = ((bd_all[2:] - bd_all[:-2]) / (2 * H))[-n - 2:-2]
    out["omega_el"] = 2 * math.pi * float(r["freq.bending[2]"][0])
    return out


def strip_loads(psi, beta, dbeta, fc):
    """(F_n, F_t) over rho a c (Omega R)^2 R: rigid_rotor's section loads with reverse flow on
    the FMU's quadrature rule (module docstring)."""
    xg, wg = np.polynomial.legendre.leggauss(GAUSS)
    s, c = math.sin(psi), math.cos(psi)
    fn = ft = 0.0
    for a, b in zip(np.linspace(0, 1, ELEMENTS + 1)[:-1], np.linspace(0, 1, ELEMENTS + 1)[1:]):
        r, w = 0.5 * (b - a) * xg + 0.5 * (a + b), 0.5 * (b - a) * wg
        ut = r + fc.mu * s
        theta = fc.theta0 + fc.theta_tw * r + fc.theta1c * c + fc.theta1s * s
        up = fc.lam + r * dbeta + fc.mu * beta * c
        n = 0.5 * (theta * ut * np.abs(ut) - up * np.abs(ut))
        fn += np.sum(w * n)
        ft -= np.sum(w * n * up / ut)
    return fn, ft


@pytest.fixture(scope="module")
def reference(run):
    fc = rr.FlightCondition(mu=MU, lam=LAM, gamma=GAMMA, theta0=THETA0, theta1s=THETA1S)
    scale = RHO * A * CHORD * OMEGA**2 * RADIUS**3
    beta, bd, bdd = run["root.flap_angle"], run["beta_dot"], run["beta_ddot"]
    loads = np.array([strip_loads(p, b, d / OMEGA, fc)
                      for p, b, d in zip(run["blade.azimuth"], beta, bd)]) * scale
    exact_lift = np.array([rr.aero_normal_force(p, b, d / OMEGA, fc, reverse_flow=True)
                           for p, b, d in zip(run["blade.azimuth"], beta, bd)]) * scale
    mass = 3.0 * RHO * A * CHORD * RADIUS / GAMMA
    s = 0.5 * mass * RADIUS**2
    f_aero, f_ip = loads[:, 0], loads[:, 1]
    linear = (s * OMEGA**2 - f_aero * beta, f_ip + 2 * s * OMEGA * bd * beta, f_aero - s * bdd)
    exact = rr.hinge_root_force(beta, bd / OMEGA, bdd / OMEGA**2, f_aero, OMEGA, RADIUS, mass)
    print(f"\nthe rule's quadrature error on the lift: {np.abs(exact_lift - f_aero).max():.2f} N "
          f"of {np.abs(f_aero).max():.0f} N")
    return {"linear": linear, "exact": exact, "s": s, "f_aero": f_aero}


def harmonics(psi, x, highest=8):
    """The least-squares harmonics 0..highest/rev of x over the sampled azimuth, evaluated."""
    cols = [np.ones_like(psi)]
    for k in range(1, highest + 1):
        cols += [np.cos(k * psi), np.sin(k * psi)]
    basis = np.array(cols).T
    return basis @ np.linalg.lstsq(basis, x, rcond=None)[0]


def bound(run, ref, k):
    """What the first-order reference leaves out for component k (module docstring), N."""
    elastic = 3 * (OMEGA / run["omega_el"]) ** 2
    loads = np.abs(ref["linear"][k]).max() if k != 0 else np.abs(ref["f_aero"] * run[
        "root.flap_angle"]).max() + ref["s"] * OMEGA**2
    fd = (H * 2 * OMEGA) ** 2 / 6 * ref["s"] * np.abs(run["beta_ddot"]).max() if k == 2 else 0.0
    return 2 * (elastic * loads + fd)


@pytest.mark.parametrize("k, name", [(0, "root.force[1]"), (1, "root.force[2]"),
                                     (2, "root.force[3]")])
def test_root_force_is_newtons_law_for_the_flapping_blade(run, reference, k, name):
    """Each component against the first-order reference within what it leaves out; the
    check sees the terms it is about: without the lift's tilt (F_r), the Coriolis force (F_t)
    or the blade's inertia (F_u) the difference is far outside (asserted)."""
    psi = run["blade.azimuth"]
    lin = harmonics(psi, reference["linear"][k])
    got = harmonics(psi, run[name])
    err = np.abs(got - lin).max()
    tol = bound(run, reference, k)
    second = np.abs(reference["exact"][k] - lin).max()
    term = {0: reference["f_aero"] * run["root.flap_angle"],
            1: 2 * reference["s"] * OMEGA * run["beta_dot"] * run["root.flap_angle"],
            2: reference["s"] * run["beta_ddot"]}[k]
    print(f"{name}: |FMU - Newton| {err:.3e} N, bound {tol:.3e} N; the term checked "
          f"{np.abs(term).max():.1f} N; second order left out {second:.1f} N")
    assert err < tol
    assert tol < 5e-2 * np.abs(term).max()
