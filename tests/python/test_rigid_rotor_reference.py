"""Self-consistency of the rigid-blade references in rigid_rotor.py (no FMU here).

Each test compares two independent routes to the same quantity: the textbook closed forms,
a numerical harmonic balance, the exact periodic solution of the flap equation (solve_ivp and
the monodromy matrix), a march from rest, and finite differences of the blade's inertial
positions. The reference flight condition: theta0 = 12 deg at the centre, theta_tw = -8 deg,
uniform inflow lam = 0.03 (down), Lock numbers 6 and 12, mu = 0 ... 0.3.
"""

import math

import numpy as np
import pytest

import rigid_rotor as rr

THETA0, THETA_TW, LAM = math.radians(12.0), math.radians(-8.0), 0.03
CYCLIC = (math.radians(1.5), math.radians(-4.0))  # theta1c, theta1s
MUS = (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3)


def condition(mu, gamma, cyclic=(0.0, 0.0), **kw):
    return rr.FlightCondition(
        mu=mu,
        lam=LAM,
        gamma=gamma,
        theta0=THETA0,
        theta_tw=THETA_TW,
        theta1c=cyclic[0],
        theta1s=cyclic[1],
        **kw,
    )


def closed(mu, gamma, cyclic=(0.0, 0.0), rates=(0.0, 0.0)):
    return rr.closed_form_flapping(mu, LAM, gamma, THETA0, THETA_TW, *cyclic, *rates)


def triple(f):
    return np.array([f.a0, f.a1, f.b1])


def balance(fc, harmonics):
    """(a0, a1, b1) of rr.harmonic_balance with `harmonics` harmonics."""
    c = rr.harmonic_balance(fc, harmonics)
    return np.array([c[0], -c[1], -c[2]])


def truncation_of_the_first_harmonic(sequence):
    """A posteriori error of the first-harmonic balance (the closed form) from the balances
    with 1, 2, 3 and 4 harmonics, `sequence` = [HB1, HB2, HB3, HB4] of one quantity.

    The textbook integrand gives trigonometric-polynomial coefficients, so the harmonic
    balance converges geometrically in the number of harmonics. Then the true error
    |HB1 - exact| differs from the estimate |HB2 - HB1| by at most |exact - HB2| <=
    ||HB3 - HB2|| / (1 - rho), rho = ||HB4 - HB3|| / ||HB3 - HB2|| (max norms, the observed
    contraction; asserted below 1/2 so that the geometric tail is the bound). Returns
    (estimate, tail); the check is | |closed - exact| - estimate | <= tail, componentwise."""
    h1, h2, h3, h4 = sequence
    d3, d4 = np.abs(h3 - h2).max(), np.abs(h4 - h3).max()
    rho = d4 / d3
    assert rho < 0.5, rho
    return np.abs(h2 - h1), d3 / (1.0 - rho)


@pytest.mark.parametrize("gamma", [6.0, 12.0])
@pytest.mark.parametrize("mu", [0.0, 0.15, 0.3, -0.2])
@pytest.mark.parametrize("cyclic", [(0.0, 0.0), CYCLIC])
@pytest.mark.parametrize("rates", [(0.0, 0.0), (0.01, -0.02)])
def test_closed_form_is_the_first_harmonic_balance(gamma, mu, cyclic, rates):
    """The hand-derived closed form equals a numerical Galerkin balance truncated to 1/rev
    (the textbook's truncation) to rounding: checks every coefficient of the algebra,
    the hub-rate terms in forward flight included."""
    fc = condition(mu, gamma, cyclic, pbar=rates[0], qbar=rates[1])
    hb = rr.harmonic_balance(fc, harmonics=1)
    cf = closed(mu, gamma, cyclic, rates)
    expected = np.array([cf.beta0, cf.beta1c, cf.beta1s])
    assert np.max(np.abs(hb - expected)) < 1e-13


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_harmonic_balance_converges_to_the_periodic_solution(gamma):
    """With 8 harmonics the balance reaches the integrated periodic solution (measured gap
    4e-14 at mu = 0.3 with cyclic); with 2 it is still 1e-5 away, so the test can tell."""
    fc = condition(0.3, gamma, CYCLIC)
    num = rr.numerical_flapping(fc).flapping()
    exact = np.array([num.beta0, num.beta1c, num.beta1s])
    assert np.max(np.abs(rr.harmonic_balance(fc, 8)[:3] - exact)) < 1e-11
    assert np.max(np.abs(rr.harmonic_balance(fc, 2)[:3] - exact)) > 1e-7


@pytest.mark.parametrize("reverse_flow", [False, True])
def test_periodic_solution_is_where_a_march_from_rest_ends(reverse_flow):
    """Monodromy periodic state vs 20 revolutions marched from rest (gamma = 6, the slower
    decay, exp(-gamma/16 * 2 pi * 20) ~ 1e-20): same state at psi = 0."""
    fc = condition(0.3, 6.0, CYCLIC)
    per = rr.numerical_flapping(fc, reverse_flow=reverse_flow)
    end = rr.march_from_rest(fc, 20, reverse_flow=reverse_flow)
    assert abs(end[0] - per.beta[0]) < 1e-9
    assert abs(end[1] - per.dbeta[0]) < 1e-9


# Measured gap of the closed form from the exact periodic solution of the same equation
# (textbook integrand), relative to each coefficient, at mu = 0.3, reference condition without
# cyclic: gamma = 6: a0 +0.067 %, a1 -0.30 %, b1 -3.45 %; gamma = 12: a0 +0.17 %, a1 -0.75 %,
# b1 -2.68 %. At mu = 0.2: gamma 6: 0.014 %, 0.13 %, 1.66 %; gamma 12: 0.035 %, 0.33 %, 1.30 %.
# At mu = 0.1: b1 0.44 % / 0.34 %, the rest below 0.1 %. The gap of b1 grows like mu^2 relative
# (mu^3 absolute). Physically correct reverse flow (lift ~ U_T |U_T|) moves the exact solution
# a further: at mu = 0.3 the closed form is off by a0 +0.56 %, a1 -1.20 %, b1 -3.36 % (gamma 6)
# and a0 +0.66 %, a1 -1.65 %, b1 -2.56 % (gamma 12). So the "1 % to the closed form"
# holds for a0 and a1 (textbook integrand) over mu = 0 ... 0.3 but for b1 only up to about
# mu = 0.15; an exact FMU is to be compared with rr.numerical_flapping.


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_closed_form_vs_exact_periodic_solution(gamma):
    """The gap of the closed form from the integrated periodic solution is the truncation of
    the first-harmonic balance, predicted by the balances with 2-4 harmonics
    (truncation_of_the_first_harmonic; the prediction holds to its geometric tail, 1-5 % of
    the gap): a closed form or an integration with a wrong term leaves it."""
    gaps = []
    for mu in MUS:
        fc = condition(mu, gamma)
        cf = triple(closed(mu, gamma))
        ex = triple(rr.numerical_flapping(fc).flapping())
        if mu == 0.0:
            assert np.max(np.abs(cf - ex)) < 1e-12
            continue
        estimate, tail = truncation_of_the_first_harmonic([balance(fc, n) for n in (1, 2, 3, 4)])
        assert np.all(np.abs(np.abs(cf - ex) - estimate) <= tail), (mu, cf - ex, estimate, tail)
        gaps.append(np.abs(cf - ex) / np.abs(ex))
    gaps = np.array(gaps)
    # the gap grows with mu (b1 like mu^2 relative)
    assert np.all(np.diff(gaps[:, 2]) > 0)
    # a0 and a1 are within the 1 % everywhere, b1 up to mu = 0.15
    assert np.all(gaps[:, :2] < 0.01)
    assert np.all(gaps[:3, 2] < 0.01)


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_reverse_flow_correction_is_small_and_lowers_coning(gamma):
    """Lift ~ |U_T| (U_T theta - U_P) in the reverse-flow circle (diameter mu on the retreating
    side) instead of the textbook integrand: no effect in hover, a0 changes like mu^3, a1 like
    mu^2. Measured, relative to the textbook-integrand exact solution, gamma 6 (12 within
    0.03 % of it): mu = 0.1: a0 -0.018 %, a1 +0.087 %, b1 -0.006 %; mu = 0.2: -0.15 %,
    +0.39 %, -0.04 %; mu = 0.3: -0.48 %, +0.91 %, -0.09 % (gamma 12: b1 -0.12 %)."""
    for mu, bound in ((0.0, 1e-13), (0.1, 1e-3), (0.2, 4.5e-3), (0.3, 1e-2)):
        fc = condition(mu, gamma)
        a = triple(rr.numerical_flapping(fc).flapping())
        b = triple(rr.numerical_flapping(fc, reverse_flow=True).flapping())
        assert np.max(np.abs(b - a) / np.abs(a).clip(1e-3)) <= bound
    fc = condition(0.3, gamma)
    a = rr.numerical_flapping(fc).flapping()
    b = rr.numerical_flapping(fc, reverse_flow=True).flapping()
    # in reverse flow the pitch gives a download (the textbook integrand an upload) and the
    # inflow term a download too: the coning falls, by more than the truncation gap of a0
    assert b.a0 < a.a0
    assert (a.a0 - b.a0) / a.a0 > 0.004


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_hover_limits(gamma):
    """mu = 0: a0 = gamma (theta0/8 + theta_tw/10 - lam/6), no 1/rev flapping without cyclic,
    and with cyclic the flapping equals the cyclic 90 deg later (a1 = theta1s, b1 = -theta1c)."""
    a0 = gamma * (THETA0 / 8 + THETA_TW / 10 - LAM / 6)
    num = rr.numerical_flapping(condition(0.0, gamma)).flapping()
    assert abs(num.a0 - a0) < 1e-12 and abs(num.a1) < 1e-12 and abs(num.b1) < 1e-12
    cf = closed(0.0, gamma)
    assert abs(cf.a0 - a0) < 1e-15 and cf.a1 == 0.0 and cf.b1 == 0.0
    num = rr.numerical_flapping(condition(0.0, gamma, CYCLIC)).flapping()
    assert abs(num.a1 - CYCLIC[1]) < 1e-11 and abs(num.b1 + CYCLIC[0]) < 1e-11


@pytest.mark.parametrize("reverse_flow", [False, True])
def test_flight_backward_is_the_disc_turned_half_round(reverse_flow):
    """mu -> -mu with psi -> psi + pi leaves U_T, U_P and the equation unchanged if the cyclic
    changes sign: a0 equal, a1 and b1 change sign. A sign error in any mu term breaks it.
    (Tolerance 1e-9: with reverse flow the coefficients have a kink in psi where the circle
    opens, psi = pi, and the integration error is 1e-10 there.)"""
    fwd = rr.numerical_flapping(condition(0.25, 8.0, CYCLIC), reverse_flow=reverse_flow)
    back = rr.numerical_flapping(
        condition(-0.25, 8.0, (-CYCLIC[0], -CYCLIC[1])), reverse_flow=reverse_flow
    )
    f, b = fwd.flapping(), back.flapping()
    assert abs(f.a0 - b.a0) < 1e-9
    assert abs(f.a1 + b.a1) < 1e-9 and abs(f.b1 + b.b1) < 1e-9
    assert abs(f.a1) > 1e-2
    # 2/rev is unchanged by the half turn
    assert np.allclose(fwd.harmonic(2), back.harmonic(2), atol=1e-9)


def test_flapping_is_linear_in_the_controls():
    """Superposition (the equation is linear in theta0, theta_tw, cyclic, lam jointly): the
    response to (controls + lam) is the sum of the parts; cyclic alone has no coning in hover."""
    mu, gamma = 0.2, 6.0
    whole = triple(rr.numerical_flapping(condition(mu, gamma, CYCLIC)).flapping())
    base = triple(rr.numerical_flapping(condition(mu, gamma)).flapping())
    cyc = rr.FlightCondition(mu=mu, lam=0.0, gamma=gamma, theta0=0.0, theta1c=CYCLIC[0],
                             theta1s=CYCLIC[1])
    part = triple(rr.numerical_flapping(cyc).flapping())
    assert np.max(np.abs(whole - base - part)) < 1e-11
    assert np.max(np.abs(part)) > 1e-3


# ---------------------------------------------------------------------------------------
# Hub rates in hover
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_hub_rate_tilt_closed_form_vs_flap_equation(gamma):
    """Steady p, q in hover: the integrated periodic solution gives the textbook tilt
    a1 = pbar - 16 qbar/gamma, b1 = -qbar - 16 pbar/gamma (in hover the first harmonic is exact,
    so to integration tolerance), and the coning is untouched."""
    for pbar, qbar in ((0.0, 0.01), (0.01, 0.0), (-0.004, 0.007)):
        num = rr.numerical_flapping(condition(0.0, gamma, pbar=pbar, qbar=qbar)).flapping()
        a1, b1 = rr.closed_form_hub_rate_flapping(pbar, qbar, gamma)
        assert abs(num.a1 - a1) < 1e-10 and abs(num.b1 - b1) < 1e-10
        assert abs(num.a0 - gamma * (THETA0 / 8 + THETA_TW / 10 - LAM / 6)) < 1e-11
    # signs in words: a nose-up pitch rate tilts the disc forward relative to the shaft (it
    # lags) and toward port; a right-side-down roll rate tilts it to port (lag) and back
    a1, b1 = rr.closed_form_hub_rate_flapping(0.0, 0.01, gamma)
    assert a1 < 0 and b1 < 0 and abs(a1 / b1) == pytest.approx(16 / gamma)
    a1, b1 = rr.closed_form_hub_rate_flapping(0.01, 0.0, gamma)
    assert b1 < 0 and a1 > 0 and abs(b1 / a1) == pytest.approx(16 / gamma)


def test_hub_rate_response_is_axisymmetric():
    """In hover a rate vector turned 90 deg about the shaft turns the tilt vector (b1, a1)
    by 90 deg: the map (p, q) -> (b1, a1) is a I + b J. Numerical, so it checks the relative
    sign of the gyroscopic and aerodynamic terms for p against those for q."""
    gamma = 8.0
    fp = rr.numerical_flapping(condition(0.0, gamma, pbar=0.01)).flapping()
    fq = rr.numerical_flapping(condition(0.0, gamma, qbar=0.01)).flapping()
    col_p, col_q = np.array([fp.b1, fp.a1]), np.array([fq.b1, fq.a1])
    assert np.allclose(col_q, [-col_p[1], col_p[0]], atol=1e-11)


def test_gyroscopic_term_from_the_kinematics():
    """The inertial hinge moment computed by finite differences of the inertial positions of
    the blade (hub turning at p, q) equals I (beta_tt + Omega^2 beta + 2 Omega omega_r),
    omega_r = -p cos psi + q sin psi, to the neglected second order (measured 3e-6 of the
    I Omega^2 |beta| scale); without the 2 Omega omega_r term it is off by 100 %."""
    omega, radius, m = 30.0, 5.0, 10.0
    inertia = m * radius**3 / 3
    b0, b1c, b1s = 2e-3, 1e-3, -1.5e-3
    p, q = 0.001 * omega, 0.0015 * omega
    scale = inertia * omega**2 * 3e-3

    def beta(t):
        return b0 + b1c * math.cos(omega * t) + b1s * math.sin(omega * t)

    for t in np.linspace(0.0, 0.2, 7):
        psi = omega * t
        moment, _ = rr.inertial_hinge_moment_fd(beta, t, omega, 0.0, radius, m, (p, q, 0.0))
        btt = -(omega**2) * (b1c * math.cos(psi) + b1s * math.sin(psi))
        gyro = 2.0 * omega * (-p * math.cos(psi) + q * math.sin(psi))
        linear = inertia * (btt + omega**2 * beta(t) + gyro)
        assert abs(moment - linear) < 1e-5 * scale
        assert abs(moment - (linear - inertia * gyro)) > 0.3 * abs(inertia * gyro)


def test_hub_rate_normal_velocity_from_the_kinematics():
    """The section's velocity along n by finite differences equals
    Omega r (beta' - pbar sin psi - qbar cos psi): the U_P term of the hub rotation."""
    omega, r = 30.0, 4.0
    p, q = 0.02 * omega, -0.01 * omega

    def beta(t):
        return 0.02 + 0.01 * math.cos(omega * t) - 0.005 * math.sin(omega * t)

    for t in (0.0, 0.03, 0.07):
        psi = omega * t
        dbeta = -0.01 * math.sin(psi) - 0.005 * math.cos(psi)
        expected = omega * r * (dbeta - (p * math.sin(psi) + q * math.cos(psi)) / omega)
        got = rr.normal_velocity_fd(beta, t, omega, r, (p, q, 0.0))
        assert abs(got - expected) < 5e-4 * abs(expected) + 1e-6


# ---------------------------------------------------------------------------------------
# Flap frequency, vertical acceleration, root loads
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("offset_ratio", [0.0, 0.05, 0.1, 0.2])
def test_flap_frequency_with_offset_from_the_kinematics(offset_ratio):
    """nu^2 = 1 + (3/2) e/(R - e) against a least-squares fit of the finite-difference
    inertial hinge moment of a uniform blade to I beta_tt + K beta (a small two-tone motion):
    nu^2 = K/(I Omega^2), measured within 5e-7; the fitted I is m L^3/3."""
    omega, radius, m = 30.0, 5.0, 10.0
    e = offset_ratio * radius
    length = radius - e
    w, amp = 17.0, 1e-4

    def beta(t):
        return amp * (math.sin(w * t) + 0.7 * math.cos(2.3 * w * t))

    ts = np.linspace(0.0, 0.3, 40)
    moments = np.array([rr.inertial_hinge_moment_fd(beta, t, omega, e, length, m)[0] for t in ts])
    btt = -amp * (w**2 * np.sin(w * ts) + 0.7 * (2.3 * w) ** 2 * np.cos(2.3 * w * ts))
    bval = np.array([beta(t) for t in ts])
    (inertia, stiffness), *_ = np.linalg.lstsq(np.column_stack([btt, bval]), moments, rcond=None)
    assert inertia == pytest.approx(m * length**3 / 3, rel=1e-5)
    nu = rr.flap_frequency_ratio(e, radius)
    assert stiffness / (inertia * omega**2) == pytest.approx(nu**2, rel=5e-6)
    assert nu**2 == pytest.approx(1 + 1.5 * e / (radius - e), rel=1e-15)


def test_flap_frequency_with_spring():
    """The spring adds k/(I Omega^2) to nu^2: a spring equal to the centrifugal stiffness
    I Omega^2 doubles nu^2 of the central hinge."""
    assert rr.flap_frequency_ratio(0.0, 5.0, 1000.0 * 900.0, 1000.0, 30.0) == pytest.approx(
        math.sqrt(2.0), rel=1e-15
    )


def test_coning_from_vertical_acceleration():
    """The hub accelerating up at a (body z down, so hub_accel = (0, 0, -a)): the FD inertial
    moment of a blade held at beta0 grows by S a with S = m L^2/2, so the coning falls by
    S a/(I nu^2 Omega^2) = 3 a/(2 L nu^2 Omega^2); gravity acts the same way."""
    omega, radius, m, a = 30.0, 5.0, 10.0, 9.81
    for e in (0.0, 0.4):
        length = radius - e
        const = lambda t: 0.03  # noqa: E731
        m0, _ = rr.inertial_hinge_moment_fd(const, 0.01, omega, e, length, m, step=1e-3)
        m1, _ = rr.inertial_hinge_moment_fd(
            const, 0.01, omega, e, length, m, hub_accel=(0.0, 0.0, -a), step=1e-3
        )
        s_beta = (m1 - m0) / (a * math.cos(0.03))
        assert s_beta == pytest.approx(m * length**2 / 2, rel=1e-6)
        nu2 = rr.flap_frequency_ratio(e, radius) ** 2
        expected = -s_beta * a / (m * length**3 / 3 * nu2 * omega**2)
        got = rr.coning_change_vertical_acceleration(a, omega, radius, e)
        assert got == pytest.approx(expected, rel=1e-6)
        assert rr.coning_change_vertical_acceleration(0.0, omega, radius, e, gravity=a) == got


def test_hover_thrust_per_blade():
    """The span-integrated normal force in steady hover is the blade-element thrust
    int (1/2)(theta r^2 - lam r) dr = theta0/6 + theta_tw/8 - lam/4 (the hover
    blade-element thrust of the textbooks, C_T = (sigma a/2)(theta_0.75/3 - lam/2), per blade)."""
    fc = condition(0.0, 6.0)
    force = rr.aero_normal_force(1.0, 0.05, 0.0, fc)
    assert force == pytest.approx(THETA0 / 6 + THETA_TW / 8 - LAM / 4, rel=1e-13)
    th75 = THETA0 + 0.75 * THETA_TW
    assert force == pytest.approx(0.5 * (th75 / 3 - LAM / 2), rel=1e-13)


def test_root_force_against_the_kinematics():
    """hinge_root_force (aerodynamic force 0) against minus the finite-difference resultant
    of the inertial forces, in the rotating frame, for a flapping with 1/rev and 2/rev."""
    omega, radius, m = 30.0, 5.0, 10.0
    h = (0.05, 0.02, -0.03, 0.01, 0.004)  # beta0, b1c, b1s, b2c, b2s

    def beta_psi(psi, d=0):
        terms = [(h[1], 1, 0.0), (h[2], 1, math.pi / 2), (h[3], 2, 0.0), (h[4], 2, math.pi / 2)]
        val = h[0] if d == 0 else 0.0
        for amp, n, ph in terms:
            val += amp * n**d * math.cos(n * psi - ph + d * math.pi / 2)
        return val

    scale = m * radius**2 / 2 * omega**2
    for psi in (0.0, 1.0, 2.5, 4.0):
        t = psi / omega
        _, inertial = rr.inertial_hinge_moment_fd(
            lambda tt: beta_psi(omega * tt), t, omega, 0.0, radius, m, step=1e-5
        )
        got = rr.hinge_root_force(
            beta_psi(psi), beta_psi(psi, 1), beta_psi(psi, 2), 0.0, omega, radius, m
        )
        assert np.max(np.abs(np.array(got) + inertial)) < 1e-6 * scale
    # steady coning in hover: centrifugal pull S Omega^2 cos(beta0) outward, no shear left
    # when the aerodynamic force balances nothing (aero 0)
    f_r, f_t, f_u = rr.hinge_root_force(0.05, 0.0, 0.0, 0.0, omega, radius, m)
    assert f_r == pytest.approx(scale * math.cos(0.05), rel=1e-15) and f_t == 0.0 and f_u == 0.0


def test_lag_hinge_root_force_against_the_kinematics():
    """lag_hinge_root_force against minus the resultant of m times the acceleration of the
    blade's points, written in the inertial frame (x along the blade at t = 0, the hub turning
    counter-clockwise at Omega) and differentiated twice by central differences (truncation
    h^2/12 of the fourth derivative, (Omega h)^2/12 ~ 1e-8 relative at h = 1e-5 s, and the
    rounding of positions of 4 m over h^2, 4e-8 relative: tolerance 1e-7 of the centrifugal
    force), the resultant by 32-point Gauss over the span, for a lag motion with 1/rev and
    3/rev."""
    omega, offset, length, m = 30.0, 0.3, 4.0, 10.0
    amp = ((0.05, 1.0, 0.2), (0.01, 3.0, -0.4))  # (amplitude, frequency / Omega, phase)

    def zeta(t, d=0):
        return sum(a * (n * omega) ** d * math.cos(n * omega * t + ph + d * math.pi / 2)
                   for a, n, ph in amp)

    xg, wg = np.polynomial.legendre.leggauss(32)
    rho, w = 0.5 * length * (xg + 1), 0.5 * length * wg

    def momentum_points(t):
        psi = omega * t
        er = np.array([math.cos(psi), math.sin(psi)])
        et = np.array([-math.sin(psi), math.cos(psi)])
        z = zeta(t)
        s = math.cos(z) * er + math.sin(z) * et
        return offset * er[:, None] + rho[None, :] * s[:, None], er, et

    h = 1e-5
    scale = omega**2 * (offset * m * length + 0.5 * m * length**2)
    for t in (0.0, 0.011, 0.05, 0.13):
        (pm, _, _), (p0, er, et), (pp, _, _) = (momentum_points(t + k * h) for k in (-1, 0, 1))
        acc = (pp - 2 * p0 + pm) / h**2
        force = -(m * acc) @ w
        f_r, f_t = rr.lag_hinge_root_force(zeta(t), zeta(t, 1), zeta(t, 2), omega, offset,
                                           length, m)
        assert abs(f_r - force @ er) < 1e-7 * scale, (t, f_r, force @ er)
        assert abs(f_t - force @ et) < 1e-7 * scale, (t, f_t, force @ et)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: rr.closed_form_flapping(float("nan"), 0.0, 6.0, 0.1), "mu"),
        (lambda: rr.closed_form_flapping(1.5, 0.0, 6.0, 0.1), "mu"),
        (lambda: rr.closed_form_flapping(0.1, float("inf"), 6.0, 0.1), "lam"),
        (lambda: rr.closed_form_flapping(0.1, 0.0, -1.0, 0.1), "gamma"),
        (lambda: rr.flap_frequency_ratio(5.0, 5.0), "offset"),
        (lambda: rr.flap_frequency_ratio(0.1, 5.0, 10.0), "inertia"),
        (lambda: rr.closed_form_hub_rate_flapping(0.0, 0.01, 0.0), "gamma"),
        (lambda: rr.numerical_flapping(condition(0.1, float("nan"))), "gamma"),
    ],
)
def test_bad_input_names_the_variable(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_hinge_spring_in_hover():
    """A central hinge with a spring, nu^2 = 1 + k/(I Omega^2) = 1.4: coning
    gamma/nu^2 (theta0/8 + theta_tw/10 - lam/6), and the cyclic response from the 1/rev
    balance (nu^2 - 1) beta1c + (gamma/8) beta1s = (gamma/8) theta1c,
    (nu^2 - 1) beta1s - (gamma/8) beta1c = (gamma/8) theta1s (the phase lag drops below 90 deg);
    in forward flight the integration agrees with the 8-harmonic balance."""
    gamma, nu2 = 8.0, 1.4
    fc = condition(0.0, gamma, CYCLIC)
    num = rr.numerical_flapping(fc, nu2=nu2).flapping()
    g8 = gamma / 8
    matrix = np.array([[nu2 - 1, g8], [-g8, nu2 - 1]])
    b1c, b1s = np.linalg.solve(matrix, [g8 * CYCLIC[0], g8 * CYCLIC[1]])
    assert num.a0 == pytest.approx(gamma / nu2 * (THETA0 / 8 + THETA_TW / 10 - LAM / 6), rel=1e-10)
    assert abs(num.beta1c - b1c) < 1e-11 and abs(num.beta1s - b1s) < 1e-11
    fc = condition(0.3, gamma, CYCLIC)
    per = rr.numerical_flapping(fc, nu2=nu2).flapping()
    hb = rr.harmonic_balance(fc, 8, nu2=nu2)
    assert np.max(np.abs(hb[:3] - [per.beta0, per.beta1c, per.beta1s])) < 1e-11


def test_table_prints():
    """The check table the demo can print: one line per (gamma, mu), closed form first, in
    degrees to 4 decimals. Its numbers against references written here: in hover every column
    is a0 = gamma (theta0/8 + theta_tw/10 - lam/6) with no 1/rev flapping; at mu = 0.3 the
    closed-form column is Bramwell's printed forms a0 = (gamma/8) [theta0 (1 + mu^2) + (4/5)
    theta_tw (1 + 5/6 mu^2) - (4/3) lam], a1 = 2 mu (4/3 theta0 + theta_tw - lam)/(1 - mu^2/2),
    b1 = (4/3) mu a0/(1 + mu^2/2), and the exact column lies from it by the first-harmonic
    truncation (truncation_of_the_first_harmonic). Print precision: 5e-5 deg."""
    gamma, mu = 6.0, 0.3
    rows = rr.flapping_table(gammas=(gamma,), mus=(0.0, mu))
    text = rr.format_table(rows)
    lines = text.splitlines()
    assert len(lines) == 3
    cells = [np.array([float(v) for v in line.replace("|", " ").split()[2:]]) for line in lines[1:]]
    a0 = gamma * (THETA0 / 8 + THETA_TW / 10 - LAM / 6)
    assert cells[0] == pytest.approx(np.degrees([a0, 0.0, 0.0] * 3), abs=5e-5)
    a0 = gamma / 8 * (THETA0 * (1 + mu**2) + 0.8 * THETA_TW * (1 + 5 / 6 * mu**2) - 4 / 3 * LAM)
    a1 = 2 * mu * (4 / 3 * THETA0 + THETA_TW - LAM) / (1 - mu**2 / 2)
    b1 = 4 / 3 * mu * a0 / (1 + mu**2 / 2)
    assert cells[1][:3] == pytest.approx(np.degrees([a0, a1, b1]), abs=5e-5)
    fc = condition(mu, gamma)
    estimate, tail = truncation_of_the_first_harmonic([balance(fc, n) for n in (1, 2, 3, 4)])
    gap = np.abs(cells[1][3:6] - cells[1][:3])
    assert np.all(np.abs(gap - np.degrees(estimate)) <= np.degrees(tail) + 1e-4), gap


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_gravity_in_the_flap_equation(gamma):
    """Gravity (or an upward hub acceleration) in the integrated flap equation: in hover the
    coning falls by exactly (3/2)(a + g)/(Omega^2 R) (coning_change_vertical_acceleration) and
    nothing else moves. At mu = 0.3 the first-harmonic balance of the change is that hover
    value in a0 and the closed form's (4/3) mu delta_a0/(1 + mu^2/2) in b1 (to rounding), and
    the integrated change lies from them by the first-harmonic truncation
    (truncation_of_the_first_harmonic; measured 0.04 % / 0.11 % in a0 for gamma 6 / 12)."""
    omega, radius = 44.5, 4.91
    accel = 9.81 / (omega**2 * radius)
    delta = rr.coning_change_vertical_acceleration(0.0, omega, radius, gravity=9.81)
    base = rr.numerical_flapping(condition(0.0, gamma)).flapping()
    heavy = rr.numerical_flapping(condition(0.0, gamma, accel=accel)).flapping()
    assert abs((heavy.a0 - base.a0) / delta - 1) < 1e-12
    assert abs(heavy.a1 - base.a1) < 1e-14 and abs(heavy.b1 - base.b1) < 1e-14
    mu = 0.3
    change = [balance(condition(mu, gamma, accel=accel), n) - balance(condition(mu, gamma), n)
              for n in (1, 2, 3, 4)]
    db1 = 4 / 3 * mu * delta / (1 + mu**2 / 2)
    assert np.max(np.abs(change[0] - [delta, 0.0, db1])) < 1e-15
    exact = triple(rr.numerical_flapping(condition(mu, gamma, accel=accel)).flapping()) - triple(
        rr.numerical_flapping(condition(mu, gamma)).flapping()
    )
    estimate, tail = truncation_of_the_first_harmonic(change)
    assert np.all(np.abs(np.abs(change[0] - exact) - estimate) <= tail), (exact, estimate, tail)


def test_root_force_in_the_hub_frame():
    """Steady coned blade in hover, averaged over the azimuth (a rotor of equally spaced
    blades, per blade): the centrifugal pulls cancel and only the thrust remains, along -z;
    a blade over the tail pulls aft, one to starboard pulls along +y."""
    omega, radius, m, thrust = 30.0, 5.0, 10.0, 1500.0
    psi = np.linspace(0.0, 2 * math.pi, 8, endpoint=False)
    f = rr.hinge_root_force(0.05 + 0 * psi, 0 * psi, 0 * psi, thrust, omega, radius, m)
    x, y, z = rr.rotating_to_hub(psi, *f)
    assert abs(np.mean(x)) < 1e-9 and abs(np.mean(y)) < 1e-9
    assert np.mean(z) == pytest.approx(-thrust * math.cos(0.05), rel=1e-14)
    pull = m * radius**2 / 2 * omega**2 * math.cos(0.05) - thrust * math.sin(0.05)
    assert x[0] == pytest.approx(-pull) and abs(y[0]) < 1e-9
    assert y[2] == pytest.approx(pull) and abs(x[2]) < 1e-9


@pytest.mark.parametrize("gamma", [6.0, 12.0])
def test_hub_rate_flapping_in_forward_flight(gamma):
    """The flapping added by pbar or qbar = 0.02 in forward flight: the closed form (the
    first-harmonic balance, to rounding) lies from the exact periodic solution by the
    first-harmonic truncation (truncation_of_the_first_harmonic). Measured gap over the
    largest added component: gamma 6: 0.20 % at mu = 0.1, 1.9 % at mu = 0.3; gamma 12:
    0.31 %, 3.2 % (a1 from pbar the worst). The hover values are exact
    (test_hub_rate_tilt_closed_form_vs_flap_equation)."""
    for mu in (0.1, 0.3):
        base_exact = triple(rr.numerical_flapping(condition(mu, gamma)).flapping())
        base_closed = triple(closed(mu, gamma))
        base_hb = [balance(condition(mu, gamma), n) for n in (1, 2, 3, 4)]
        for rates in ((0.02, 0.0), (0.0, 0.02)):
            fc = condition(mu, gamma, pbar=rates[0], qbar=rates[1])
            exact = triple(rr.numerical_flapping(fc).flapping()) - base_exact
            added = triple(closed(mu, gamma, rates=rates)) - base_closed
            hb = [balance(fc, n) - b for n, b in zip((1, 2, 3, 4), base_hb)]
            assert np.max(np.abs(added - hb[0])) < 1e-15
            estimate, tail = truncation_of_the_first_harmonic(hb)
            assert np.all(np.abs(np.abs(added - exact) - estimate) <= tail), (mu, rates)
