"""Independent references for the rigid flapping blade (issue 12's acceptance tests).

A library, no tests in it (``test_rigid_rotor_reference.py`` checks it). Everything here is
written for the tests, in Python, and shares nothing with the Rust model: closed forms of the
textbooks, and a second method (the same flap equation integrated numerically to its exact
periodic solution) that says how far the closed forms are from it.

Conventions (the FMU variables are mapped onto these by the tests that use this module)
----------------------------------------------------------------------------------------
* Hub non-rotating frame = body axes: x forward, y right (starboard), z down. The shaft points
  up, along -z. The rotor turns counter-clockwise seen from above (angular velocity Omega
  along -z).
* Azimuth psi = Omega t, zero with the blade pointing downwind over the tail (-x), increasing
  in the direction of rotation: psi = 90 deg blade to starboard (the advancing side, blade
  moving forward), 180 deg over the nose, 270 deg to port (the retreating side). Unit vectors of
  the rotating frame in body axes: radial e_r = (-cos psi, sin psi, 0), tangential (direction
  of rotation) e_t = (sin psi, cos psi, 0), up e_u = (0, 0, -1).
* beta: flap angle, positive up (tip above the plane normal to the shaft).
* Flapping harmonics, two notations of the same thing::

      beta = a0 - a1 cos psi - b1 sin psi = beta0 + beta1c cos psi + beta1s sin psi
      a0 = beta0,  a1 = -beta1c,  b1 = -beta1s

  (a0, a1, b1: Glauert / NACA, e.g. Gessow & Myers; beta0, beta1c, beta1s: Johnson). The tip
  height over the hub plane at body position (x, y) is R a0 + a1 x - b1 y, so
  - a1 > 0: the disc (tip-path plane) is tilted back, high over the nose, low over the tail: a
    nose-up tilt, a rotation about +y (the sense of a positive pitch rate q) by a1; the thrust
    tilts aft;
  - b1 > 0: the disc is low on the advancing (starboard) side, high on the retreating side:
    tilted toward the advancing side, a rotation about +x (the sense of a positive,
    right-side-down roll rate p) by b1; the thrust tilts to starboard.
  The upward normal of the tip-path plane in body axes is (-a1, b1, -1) (to first order).
* Pitch (feathering) theta(rbar, psi) = theta0 + theta_tw rbar + theta1c cos psi + theta1s sin psi,
  rbar = r/R; theta0 is the pitch extrapolated to the rotor centre and theta_tw the linear
  twist over the radius (negative for a washed-out blade).
* mu = in-plane hub speed / (Omega R), wind from the nose (flight along +x); mu < 0 means
  wind from the tail (used by a symmetry test), |mu| <= 1 accepted.
* lam (lambda): uniform inflow through the disc, **positive down**, normalised by Omega R
  (Johnson's lambda = mu tan(alpha) + lambda_i; NACA's lambda is positive up, the opposite).
* gamma = rho a c R^4 / I_beta, the Lock number.
* Hub rates p (roll, right side down), q (pitch, nose up): body-axis components of the hub's
  angular velocity; pbar = p/Omega, qbar = q/Omega.

The flap equation (the model both methods solve)
------------------------------------------------
Rigid blade on a central flap hinge (no offset, no spring), uniform mass, linear lift, no tip
loss; derivatives ' = d/dpsi. The blade-element velocities, normalised by Omega R, are
(Johnson, Helicopter Theory, 1980, Ch. 5, blade-element theory in forward flight;
Rotorcraft Aeromechanics, 2013, Ch. 6)::

    U_T = rbar + mu sin psi                                      (in-plane, at the blade)
    U_P = lam + rbar beta' + mu beta cos psi                     (normal, down through the disc)
    U_R = mu cos psi                                             (radial; no lift in this model)

With the small-angle lift of a section of chord c and lift slope a, the section force normal
to the blade is F_z = (1/2) rho a c (Omega R)^2 (U_T^2 theta - U_P U_T) per unit span. The
moment of the forces about the hinge (positive raising the tip), all over I_beta Omega^2,
gives::

    I_beta (beta_tt + Omega^2 beta) = int_0^R r F_z dr           (beta_tt = d2 beta/dt2)
    beta'' + beta = gamma M,   M = (1/2) int_0^1 rbar (U_T^2 theta - U_P U_T) drbar      (F1)

The inertial side, derived in :func:`inertial_hinge_moment_fd`'s docstring, is
I_beta [beta_tt + Omega^2 sin(beta) cos(beta)] exactly for a central hinge, linearised to
I_beta (beta_tt + Omega^2 beta). (F1) is the rigid flap equation of Johnson (Helicopter
Theory Ch. 5, the flapping solution in forward flight, nu = 1; Rotorcraft Aeromechanics
Ch. 6) and of Padfield (Helicopter Flight Dynamics, 2nd ed., 2007, Ch. 3, the rotor flapping
dynamics, with zero spring).

Equation numbers: the books are not reachable from here (the search corpora hold none of them),
so the harmonic balance is derived in full in the docstrings, term by term, checkable without
the books; we cite chapters, not equation numbers we could not check. Cross-checks against
printed or independently transcribed forms: Johnson's beta1s - theta1c = -(4/3) mu beta0 / (1 +
mu^2/2) and beta1c + theta1s = -(8/3) mu (theta0 + 3/4 theta_tw + 3/4 mu theta1s - 3/4 lam) /
(1 - mu^2/2) (Helicopter Theory Ch. 5, as we know them), reproduced exactly; the coning row of
Padfield's quasi-steady flapping matrices (Helicopter Flight Dynamics 2007, Ch. 3) as
transcribed in a third-party rotor simulation (D. Zamblera, ``BladeFlappingModel.hpp``, 2024,
Apache-2.0: gamma/8 [(1 + mu^2) theta0 + (4/5 + 2/3 mu^2) theta_tw + 4/3 mu theta1s - 4/3 lam]
for a central hinge), and its hover hub-rate rows, equal to ours at zero spring; the hover
hub-rate tilt a1 = (p - 16 q/gamma)/Omega, b1 = (-q - 16 p/gamma)/Omega of the TU Delft AE4314
helicopter course exercise (repository Mayukh-Sarkar/AE4314P, ``flapping_hover.m``), equal to
ours with signs. Reference only: no code of theirs is in this file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

# ---------------------------------------------------------------------------------------
# 1. Closed form, steady flapping in forward flight
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Flapping:
    """First-harmonic flapping, both notations (module docstring)."""

    a0: float
    a1: float
    b1: float

    @property
    def beta0(self) -> float:
        return self.a0

    @property
    def beta1c(self) -> float:
        return -self.a1

    @property
    def beta1s(self) -> float:
        return -self.b1


def _check(name, value, low=-math.inf, high=math.inf):
    """value as a float, or ValueError naming the variable and the value."""
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not a number") from None
    if not math.isfinite(value) or not (low <= value <= high):
        raise ValueError(f"{name} = {value!r} outside [{low}, {high}]")
    return value


def closed_form_flapping(
    mu, lam, gamma, theta0, theta_tw=0.0, theta1c=0.0, theta1s=0.0, pbar=0.0, qbar=0.0
):
    """Steady flapping a0, a1, b1 of the rigid centrally hinged blade, closed form.

    Source: Johnson, *Helicopter Theory*, Princeton 1980, Ch. 5 (the flapping solution in
    forward flight, uniform inflow, linear twist; also *Rotorcraft Aeromechanics*, Cambridge
    2013, Ch. 6), and without cyclic the classical NACA-era forms of Gessow & Myers,
    *Aerodynamics of the Helicopter*, 1952, and Bramwell, *Helicopter Dynamics*, 1976
    (a1 = 2 mu (4/3 theta0 + theta_tw - lam)/(1 - mu^2/2), b1 = (4/3) mu a0/(1 + mu^2/2) in
    our sign of lam). Equation numbers not given: not checked against the printed pages (see
    the module docstring). Assumptions: (F1) of the module docstring; the periodic solution
    truncated to its first harmonic (beta = beta0 + beta1c cos + beta1s sin substituted, the
    constant, cos and sin parts of (F1) kept, the 2/rev and 3/rev parts of M dropped); reverse
    flow not corrected (the integrand of (F1) used over the whole disc); no tip loss.

    Derivation (ours, checkable). With s = sin psi, c = cos psi and the radial moments
    int rbar^n drbar = 1/(n+1), the parts of 2M are:

    * constant: theta0 (1/4 + mu^2/4) + theta_tw (1/5 + mu^2/6) + theta1s mu/3 - lam/3; the
      flap terms cancel (-mu beta1c/6 from rbar beta' mu s, +mu beta1c/6 from mu beta c rbar);
      with beta'' + beta -> beta0:
      beta0 = (gamma/8) [theta0 (1 + mu^2) + (4/5) theta_tw (1 + 5/6 mu^2) + (4/3) mu theta1s
      - (4/3) lam];
    * cos psi (beta'' + beta has no 1/rev part, so it must vanish):
      theta1c (1/4 + mu^2/8) - beta1s (1/4 + mu^2/8) - mu beta0/3 = 0, i.e.
      beta1s = theta1c - (4/3) mu beta0 / (1 + mu^2/2);
    * sin psi: (2/3) mu theta0 + mu theta_tw/2 + theta1s (1/4 + 3/8 mu^2) - mu lam/2
      + (beta1c/4)(1 - mu^2/2) = 0, i.e.
      beta1c = -[(8/3) mu theta0 + 2 mu theta_tw - 2 mu lam + theta1s (1 + 3/2 mu^2)]
      / (1 - mu^2/2).

    These are Johnson's printed forms (module docstring). Steady hub rates pbar, qbar (ours,
    same balance with the two hub-rate terms of :func:`numerical_flapping`; mu and lam held
    fixed relative to the hub) add gamma mu pbar/12 to beta0, (16 qbar/gamma - pbar)/
    (1 - mu^2/2) to beta1c and (qbar + 16 pbar/gamma)/(1 + mu^2/2) to beta1s (beta1s with
    the beta0 that includes the pbar term); in hover these are
    :func:`closed_form_hub_rate_flapping`. At mu = 0: a0 = gamma (theta0/8 +
    theta_tw/10 - lam/6), a1 = theta1s, b1 = -theta1c (flapping equals the cyclic, 90 deg
    later). The closed form is singular at mu = sqrt(2); we refuse |mu| > 1.
    """
    mu = _check("mu", mu, -1.0, 1.0)
    lam = _check("lam", lam)
    gamma = _check("gamma", gamma, 0.0)
    theta0, theta_tw = _check("theta0", theta0), _check("theta_tw", theta_tw)
    theta1c, theta1s = _check("theta1c", theta1c), _check("theta1s", theta1s)
    pbar, qbar = _check("pbar", pbar), _check("qbar", qbar)
    if gamma == 0.0 and (pbar != 0.0 or qbar != 0.0):
        raise ValueError("gamma = 0.0: no aerodynamic damping, the hub-rate response is unbounded")
    rate_c = 16.0 * qbar / gamma - pbar if gamma else 0.0
    rate_s = qbar + 16.0 * pbar / gamma if gamma else 0.0
    beta0 = (gamma / 8.0) * (
        theta0 * (1.0 + mu**2)
        + 0.8 * theta_tw * (1.0 + 5.0 / 6.0 * mu**2)
        + 4.0 / 3.0 * mu * theta1s
        - 4.0 / 3.0 * lam
        + 2.0 / 3.0 * mu * pbar
    )
    beta1s = theta1c + (rate_s - (4.0 / 3.0) * mu * beta0) / (1.0 + 0.5 * mu**2)
    beta1c = (
        rate_c
        - (
            8.0 / 3.0 * mu * theta0
            + 2.0 * mu * theta_tw
            - 2.0 * mu * lam
            + theta1s * (1.0 + 1.5 * mu**2)
        )
    ) / (1.0 - 0.5 * mu**2)
    return Flapping(a0=beta0, a1=-beta1c, b1=-beta1s)


# ---------------------------------------------------------------------------------------
# 3. Flap frequency with hinge offset and spring
# ---------------------------------------------------------------------------------------


def flap_frequency_ratio(offset, radius, spring=0.0, inertia=None, omega=None):
    """nu_beta = (rotating flap frequency) / Omega of a rigid uniform blade on a flap hinge.

    Uniform blade of mass m per length from the hinge at radius e (``offset``) to the tip R
    (``radius``), length L = R - e. About the hinge: first moment S_beta = m L^2/2, inertia
    I_beta = m L^3/3. The element at distance rho from the hinge sits at radius
    e + rho cos(beta); its centrifugal force m Omega^2 (e + rho cos beta) d rho, radial, has the
    arm rho sin(beta) about the hinge, so the restoring moment is
    Omega^2 sin(beta) [e S_beta + I_beta cos(beta)] ~ Omega^2 beta (I_beta + e S_beta).
    With a hinge spring k_beta the equation of free flapping is
    I_beta beta_tt + (I_beta Omega^2 + e S_beta Omega^2 + k_beta) beta = 0, so::

        nu_beta^2 = 1 + e S_beta / I_beta + k_beta/(I_beta Omega^2)
                  = 1 + (3/2) e/(R - e) + k_beta/(I_beta Omega^2)          (uniform blade)

    Johnson, Helicopter Theory 1980, Ch. 9 (rotary-wing dynamics: the flap frequency with
    hinge offset and spring, nu^2 = 1 + e S_beta/I_beta + K_beta/(I_beta Omega^2), for a
    uniform blade 1 + (3/2) e/(1 - e) with e normalised by R); Padfield, Helicopter Flight
    Dynamics 2007, Ch. 3, lambda_beta^2 = 1 + K_beta/(I_beta Omega^2) + e S_beta/I_beta (his
    lambda_beta is our nu_beta). ``inertia`` (I_beta about the hinge) and ``omega`` are needed
    only with a spring.
    """
    e = _check("offset", offset, 0.0)
    r = _check("radius", radius, 0.0)
    if not e < r:
        raise ValueError(f"offset = {e!r} must be below radius = {r!r}")
    k = _check("spring", spring, 0.0)
    nu2 = 1.0 + 1.5 * e / (r - e)
    if k != 0.0:
        i_b = _check("inertia", inertia, 0.0)
        w = _check("omega", omega, 0.0)
        if i_b == 0.0 or w == 0.0:
            raise ValueError(f"inertia = {i_b!r} and omega = {w!r} must be positive with a spring")
        nu2 += k / (i_b * w * w)
    return math.sqrt(nu2)


# ---------------------------------------------------------------------------------------
# 4. Hub motion in hover, and a vertical hub acceleration
# ---------------------------------------------------------------------------------------


def closed_form_hub_rate_flapping(pbar, qbar, gamma):
    """Tip-path-plane tilt of the rigid centrally hinged blade in hover under steady hub rates.

    Result (the quasi-steady flapping due to hub angular velocity: Padfield, Helicopter
    Flight Dynamics, 3rd ed. 2018, Sections 2.3.4-2.3.6 "The flapping rotor in a vacuum",
    "... in air - aerodynamic damping", "Flapping derivatives" (section titles checked
    against the book's published contents), and Ch. 3, the hub-rate columns of the
    quasi-steady flapping solution; Johnson, Helicopter Theory 1980, the
    flapping derivatives of the flight-dynamics chapters; the same in the Delft AE4314 course
    exercise named in the module docstring), in our axes::

        a1 = -16 qbar/gamma + pbar,       b1 = -qbar - 16 pbar/gamma
        (beta1c = 16 qbar/gamma - pbar,   beta1s = qbar + 16 pbar/gamma)

    Meaning: under a nose-up pitch rate (qbar > 0) the disc lags the shaft, tilting forward
    relative to it by 16 qbar/gamma (gyroscopic moment over aerodynamic flap damping gamma/8,
    90 deg apart), and tilts toward port by qbar (the aerodynamic moment of the hub's own
    rotation, U_P change -rbar qbar cos psi, answered 90 deg later). A right-side-down roll rate
    (pbar > 0) gives b1 = -16 pbar/gamma (the disc lags the roll, tilted toward port relative
    to the shaft) and a1 = +pbar (tilted back, the aerodynamic cross term).

    Derivation: :func:`numerical_flapping` docstring (the two hub-rate terms of the flap
    equation), then the steady first harmonic of beta'' + (gamma/8) beta' + beta = forcing.
    """
    pbar, qbar = _check("pbar", pbar), _check("qbar", qbar)
    gamma = _check("gamma", gamma, 0.0)
    if gamma == 0.0:
        raise ValueError("gamma = 0.0: no aerodynamic damping, the hub-rate response is unbounded")
    beta1c = 16.0 * qbar / gamma - pbar
    beta1s = qbar + 16.0 * pbar / gamma
    return -beta1c, -beta1s


def coning_change_vertical_acceleration(accel_up, omega, radius, offset=0.0, gravity=0.0):
    """Change of coning from a steady upward hub acceleration (and gravity), uniform blade.

    The hinge moment of the inertial forces gains S_beta a_up (hub acceleration a_up upward;
    gravity g acts like a_up = g), the aerodynamic moment's mean part does not depend on beta0
    (module docstring: the flap terms of the constant part cancel) so::

        delta a0 = -(S_beta / (I_beta nu^2)) (a_up + g) / Omega^2
                 = -(3 / (2 L nu^2)) (a_up + g) / Omega^2,   L = R - e   (uniform blade)

    nu^2 = 1 + (3/2) e/L (no spring). Ours, from the same moment balance as
    :func:`flap_frequency_ratio` (the blade-weight term of the coning equation in the
    textbooks, e.g. Johnson 1980 Ch. 5).
    """
    a = _check("accel_up", accel_up) + _check("gravity", gravity)
    w = _check("omega", omega, 0.0)
    r = _check("radius", radius, 0.0)
    e = _check("offset", offset, 0.0)
    if w == 0.0 or not e < r:
        raise ValueError(f"omega = {w!r} must be > 0 and offset = {e!r} below radius = {r!r}")
    length = r - e
    nu2 = 1.0 + 1.5 * e / length
    return -1.5 * a / (length * nu2 * w * w)


# ---------------------------------------------------------------------------------------
# 2. Second method: the flap equation integrated to its exact periodic solution
# ---------------------------------------------------------------------------------------

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _gauss(a, b):
    """Gauss-Legendre nodes/weights on [a, b] (8 points: exact up to degree 15)."""
    half = 0.5 * (b - a)
    return a + half * (_GL_X + 1.0), half * _GL_W


@dataclass(frozen=True)
class FlightCondition:
    """Arguments of the flap equation (module docstring conventions)."""

    mu: float
    lam: float
    gamma: float
    theta0: float
    theta_tw: float = 0.0
    theta1c: float = 0.0
    theta1s: float = 0.0
    pbar: float = 0.0
    qbar: float = 0.0
    accel: float = 0.0  # (hub upward acceleration + g) / (Omega^2 R)

    def validated(self):
        for name in self.__dataclass_fields__:
            _check(name, getattr(self, name))
        _check("mu", self.mu, -1.0, 1.0)
        _check("gamma", self.gamma, 0.0)
        return self


def aero_coefficients(psi, fc: FlightCondition, reverse_flow: bool):
    """(F, D, K) with gamma M = F - D beta' - K beta at azimuth psi, by quadrature over rbar.

    ``reverse_flow=False``: exactly the textbook integrand of (F1), U_T^2 theta - U_P U_T
    everywhere. ``reverse_flow=True``: the physical small-angle section load of a symmetric
    section, F_z ~ |U_T| (U_T theta - U_P) = U_T |U_T| theta - U_P |U_T|: the normal
    velocity of the air relative to the chord line is U_T theta - U_P whichever way the air
    passes, and the lift scales with the speed |U_T|. In the reverse-flow circle
    (rbar < -mu sin psi, retreating side) the pitch then gives lift of the opposite sign and
    the flap damping stays a damping (the textbook integrand gives negative damping there).
    Johnson 1980 Ch. 5 discusses this region; this treatment is ours.

    Hub rates enter U_P through the section's up-velocity from the hub rotation,
    (omega_hub x r e_r) . e_u = -r (omega_hub . e_t) = -r (p sin psi + q cos psi): so
    U_P = lam + rbar beta' + mu beta cos psi - rbar (pbar sin psi + qbar cos psi).

    The integrand is a polynomial in rbar of degree <= 4 on each side of the kink
    rbar = -mu sin psi, integrated exactly by Gauss-Legendre on each piece.
    """
    s, c = math.sin(psi), math.cos(psi)
    kink = -fc.mu * s
    pieces = [(0.0, kink), (kink, 1.0)] if 0.0 < kink < 1.0 else [(0.0, 1.0)]
    theta_c = fc.theta1c * c + fc.theta1s * s
    omega_t = fc.pbar * s + fc.qbar * c
    f = d = k = 0.0
    for a, b in pieces:
        r, w = _gauss(a, b)
        ut = r + fc.mu * s
        if reverse_flow:
            g, h = ut * np.abs(ut), np.abs(ut)
        else:
            g, h = ut * ut, ut
        theta = fc.theta0 + fc.theta_tw * r + theta_c
        f += np.sum(w * r * (g * theta - h * (fc.lam - r * omega_t)))
        d += np.sum(w * r * h * r)
        k += np.sum(w * r * h * fc.mu * c)
    half_gamma = 0.5 * fc.gamma
    return half_gamma * f, half_gamma * d, half_gamma * k


def _forced_coefficients(fc, reverse_flow):
    """psi -> (f, d, k): beta'' = -(nu2 + k) beta - d beta' + f, hub-rate terms included."""

    def coefficients(psi):
        f, d, k = aero_coefficients(psi, fc, reverse_flow)
        # gyroscopic term 2 omega_r/Omega, omega_r = omega_hub . e_r = -p cos psi + q sin psi
        gyro = 2.0 * (-fc.pbar * math.cos(psi) + fc.qbar * math.sin(psi))
        # hub vertical acceleration and gravity: S_beta (a_up + g)/(I_beta Omega^2), with
        # S_beta/I_beta = 3/(2R) for the uniform blade on a central hinge
        return f - gyro - 1.5 * fc.accel, d, k

    return coefficients


def _rhs_monodromy(fc, reverse_flow, nu2):
    """Three states at once, [beta_p, beta_h1, beta_h2, their psi-derivatives]: the forcing
    drives only the first (particular) solution."""
    coefficients = _forced_coefficients(fc, reverse_flow)

    def rhs(psi, y):
        f, d, k = coefficients(psi)
        out = np.empty_like(y)
        out[:3] = y[3:]
        out[3:] = -(nu2 + k) * y[:3] - d * y[3:]
        out[3] += f
        return out

    return rhs


def _rhs_single(fc, reverse_flow, nu2):
    """Right-hand side for one state [beta, beta'] with the forcing."""
    coefficients = _forced_coefficients(fc, reverse_flow)

    def rhs(psi, y):
        f, d, k = coefficients(psi)
        return np.array([y[1], -(nu2 + k) * y[0] - d * y[1] + f])

    return rhs


@dataclass(frozen=True)
class PeriodicFlapping:
    """The exact periodic solution sampled at ``psi`` (n equally spaced points over 2 pi)."""

    psi: np.ndarray
    beta: np.ndarray
    dbeta: np.ndarray  # d beta / d psi
    ddbeta: np.ndarray  # d2 beta / d psi2 (from the flap equation)

    def harmonic(self, n):
        """(cos, sin) coefficients of harmonic n (trapezoid over the period: exact for the
        sampled trigonometric polynomial, spectrally accurate otherwise)."""
        return (
            2.0 * np.mean(self.beta * np.cos(n * self.psi)),
            2.0 * np.mean(self.beta * np.sin(n * self.psi)),
        )

    def flapping(self) -> Flapping:
        c1, s1 = self.harmonic(1)
        return Flapping(a0=float(np.mean(self.beta)), a1=-c1, b1=-s1)


def numerical_flapping(fc: FlightCondition, reverse_flow=False, samples=256, rtol=1e-10, nu2=1.0):
    """Exact periodic solution of the rigid flap equation, by integration (second method).

    Solves beta'' + nu2 beta = gamma M - 2 omega_r (nu2 = 1: central hinge, no spring;
    nu2 = 1 + k_beta/(I_beta Omega^2) a central hinge with a spring; a hinge offset also
    changes the aerodynamic and gyroscopic moments, which this function does not model) with
    gamma M = F(psi) - D(psi) beta' - K(psi) beta from :func:`aero_coefficients`. The equation
    is linear in beta with 2 pi-periodic coefficients, so its periodic solution is found
    exactly: integrate over one revolution (solve_ivp, DOP853, rtol 1e-10) the particular
    solution from rest and the two homogeneous solutions (the monodromy matrix Phi), solve
    (I - Phi) y0 = y_p(2 pi) for the periodic initial state, integrate again from y0 and sample
    ``samples`` points. Nothing of the harmonic balance is used. (The test suite also marches
    the equation from rest over many revolutions and finds the same solution.)

    Hub-rate terms (steady body rates p, q; in forward flight mu and lam are held fixed
    relative to the hub, the quasi-steady view of the flight-dynamics texts). Inertial side: the
    section at distance rho along the blade unit vector b = cos(beta) e_r + sin(beta) e_u, in
    the rotating frame whose angular velocity is W = omega_hub + Omega e_u, has the absolute
    acceleration a = a_rel + 2 W x v_rel + W_dot x x + W x (W x x), with
    v_rel = rho beta_t n, n = -sin(beta) e_r + cos(beta) e_u,
    a_rel = rho beta_tt n - rho beta_t^2 b.
    The hinge moment of the inertial forces (about e_h = e_r x e_u = -e_t) is
    int m rho (a . n) drho, and term by term: a_rel . n = rho beta_tt; (W x v_rel) . n = 0;
    (W_dot x b) . n = W_dot . (b x n) = W_dot . e_h, with W_dot = Omega omega_hub x e_u
    (e_u turns with the hub) so W_dot . e_h = Omega omega_r, omega_r = omega_hub . e_r;
    W x (W x b) . n = (W . b)(W . n) = (omega_r cos beta + Omega sin beta)(Omega cos beta -
    omega_r sin beta) (yaw rate left out), linearised Omega^2 beta + Omega omega_r. Sum, over
    I_beta Omega^2::

        beta'' + beta + 2 omega_r/Omega = gamma M,
        omega_r = -p cos psi + q sin psi        (e_r = (-cos psi, sin psi, 0) in body axes)

    the gyroscopic term. Aerodynamic side: the U_P term of :func:`aero_coefficients`. A hub
    accelerating up at a_up (and gravity g) adds int m rho (a_hub . n) drho = S_beta (a_up + g)
    to the inertial side (:func:`coning_change_vertical_acceleration`): the term
    -(3/2) ``fc.accel`` on the right, accel = (a_up + g)/(Omega^2 R).
    (:func:`inertial_hinge_moment_fd` checks the inertial side by finite differences of the
    inertial positions.) In hover gamma M = gamma (theta0/8 + theta_tw/10 - lam/6)
    - (gamma/8) beta' + (gamma/8)(pbar sin psi + qbar cos psi), which with the gyroscopic
    term gives :func:`closed_form_hub_rate_flapping`.
    """
    fc = fc.validated()
    _check("samples", samples, 8)
    rhs = _rhs_monodromy(fc, reverse_flow, nu2)
    period = 2.0 * math.pi
    # columns: particular from rest, homogeneous from (1, 0) and (0, 1)
    y_start = np.array([0.0, 1.0, 0.0, 0.0, 0.0, 1.0])  # [beta_p, beta_h1, beta_h2, dbeta...]
    sol = solve_ivp(rhs, (0.0, period), y_start, method="DOP853", rtol=rtol, atol=rtol * 1e-3)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    end = sol.y[:, -1]
    y_p = np.array([end[0], end[3]])
    phi = np.array([[end[1], end[2]], [end[4], end[5]]])
    y0 = np.linalg.solve(np.eye(2) - phi, y_p)
    psi = np.linspace(0.0, period, samples, endpoint=False)
    sol = solve_ivp(
        _rhs_single(fc, reverse_flow, nu2),
        (0.0, period),
        y0,
        method="DOP853",
        rtol=rtol,
        atol=rtol * 1e-3,
        t_eval=psi,
    )
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    beta, dbeta = sol.y
    single = _rhs_single(fc, reverse_flow, nu2)
    ddbeta = np.array([single(p, y)[1] for p, y in zip(psi, sol.y.T)])
    return PeriodicFlapping(psi=psi, beta=beta, dbeta=dbeta, ddbeta=ddbeta)


def march_from_rest(fc: FlightCondition, revolutions, reverse_flow=False, rtol=1e-10):
    """beta, beta' after ``revolutions`` revolutions from beta = beta' = 0 (transient check)."""
    fc = fc.validated()
    sol = solve_ivp(
        _rhs_single(fc, reverse_flow, 1.0),
        (0.0, 2.0 * math.pi * revolutions),
        np.zeros(2),
        method="DOP853",
        rtol=rtol,
        atol=rtol * 1e-3,
    )
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y[:, -1]


def harmonic_balance(fc: FlightCondition, harmonics, quadrature=64, nu2=1.0):
    """Harmonic balance of (F1) with the textbook integrand, by numerical Galerkin projection.

    A third, purely numerical route to the same equation: beta = sum_{n=0..N} (c_n cos n psi
    + s_n sin n psi) put into beta'' + nu2 beta + D beta' + K beta - F_total = 0 (F_total:
    :func:`numerical_flapping`'s forcing with the hub-rate and acceleration terms), and the
    residual projected on cos k psi, sin k psi (k = 0..N) with ``quadrature`` equally spaced
    azimuths (exact for these trigonometric polynomials; F, D, K come from
    :func:`aero_coefficients`). ``harmonics=1`` is the truncation the textbooks make and must
    reproduce :func:`closed_form_flapping`; large N converges to :func:`numerical_flapping`.
    Returns the coefficient vector [c_0, c_1, s_1, ..., c_N, s_N].
    """
    fc = fc.validated()
    n_h = int(harmonics)
    if n_h < 1 or quadrature < 4 * n_h + 8:
        raise ValueError(f"harmonics = {harmonics!r}, quadrature = {quadrature!r}")
    psi = np.linspace(0.0, 2.0 * math.pi, quadrature, endpoint=False)
    coefficients = _forced_coefficients(fc, False)
    f, d, k = np.array([coefficients(p) for p in psi]).T
    # basis functions and their derivatives
    basis, dbasis, ddbasis = [np.ones_like(psi)], [np.zeros_like(psi)], [np.zeros_like(psi)]
    for n in range(1, n_h + 1):
        c, s = np.cos(n * psi), np.sin(n * psi)
        basis += [c, s]
        dbasis += [-n * s, n * c]
        ddbasis += [-n * n * c, -n * n * s]
    basis, dbasis, ddbasis = map(np.array, (basis, dbasis, ddbasis))
    operator = ddbasis + nu2 * basis + d * dbasis + k * basis  # residual of each basis function
    matrix = basis @ operator.T / quadrature
    rhs = basis @ f / quadrature
    return np.linalg.solve(matrix, rhs)


# ---------------------------------------------------------------------------------------
# Kinematic check of the inertial terms, and 5. root loads
# ---------------------------------------------------------------------------------------


def _rodrigues(axis_angle):
    angle = float(np.linalg.norm(axis_angle))
    if angle == 0.0:
        return np.eye(3)
    k = np.asarray(axis_angle) / angle
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * kx + (1.0 - math.cos(angle)) * kx @ kx


def _frame(psi):
    """e_r, e_t, e_u in body axes (module docstring)."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([-c, s, 0.0]), np.array([s, c, 0.0]), np.array([0.0, 0.0, -1.0])


def inertial_hinge_moment_fd(
    beta_of_t,
    t,
    omega,
    offset,
    length,
    mass_per_length,
    hub_rate=(0.0, 0.0, 0.0),
    hub_accel=(0.0, 0.0, 0.0),
    nodes=16,
    step=1e-4,
):
    """Hinge moment and resultant of the blade's inertial forces, by finite differences.

    A second method for the inertial side of the flap equation, written from the kinematics
    only: the inertial position of the point at distance rho from the hinge is
    X(t) = X_hub(t) + C(t) [e e_r(Omega t) + rho (cos(beta) e_r + sin(beta) e_u)], with C(t) =
    exp(t [omega_hub x]) (steady body rates ``hub_rate`` = (p, q, r) in body axes, the
    body frame coinciding with the inertial one at t = 0) and X_hub = hub_accel t^2/2 (body
    axes at t = 0). The absolute acceleration is the central second difference of X with
    ``step`` (s); the hinge moment of the inertial forces is int m rho (a . n) drho
    (n = C (-sin(beta) e_r + cos(beta) e_u), the direction a tip rises in), by Gauss-Legendre
    quadrature with ``nodes`` points, and the resultant int m a drho. The flap equation
    says: (this moment) = (aerodynamic hinge moment) - k_beta beta.

    Returns (moment, force) with force in the rotating frame (e_r, e_t, e_u) components.
    """
    xg, wg = np.polynomial.legendre.leggauss(int(nodes))
    rho, w = 0.5 * length * (xg + 1.0), 0.5 * length * wg
    rate = np.asarray(hub_rate, dtype=float)
    accel = np.asarray(hub_accel, dtype=float)

    def position(time):
        beta = beta_of_t(time)
        e_r, _, e_u = _frame(omega * time)
        body = offset * e_r[None, :] + rho[:, None] * (
            math.cos(beta) * e_r + math.sin(beta) * e_u
        )[None, :]
        return 0.5 * accel * time * time + body @ _rodrigues(rate * time).T

    a = (position(t + step) - 2.0 * position(t) + position(t - step)) / (step * step)
    beta = beta_of_t(t)
    rot = _rodrigues(rate * t)
    e_r, e_t, e_u = (rot @ v for v in _frame(omega * t))
    n = -math.sin(beta) * e_r + math.cos(beta) * e_u
    moment = float(np.sum(w * mass_per_length * rho * (a @ n)))
    total = (w * mass_per_length) @ a
    return moment, np.array([total @ e_r, total @ e_t, total @ e_u])


def normal_velocity_fd(beta_of_t, t, omega, rho, hub_rate=(0.0, 0.0, 0.0), step=1e-5):
    """Velocity of the blade point at rho (central hinge) along n, by a central difference.

    The kinematic check of the hub-rate term in U_P: the air sees the section move along n at
    this speed, so U_P = lam + v_n/(Omega R) in still air with inflow lam (hover).
    """
    rate = np.asarray(hub_rate, dtype=float)

    def position(time):
        beta = beta_of_t(time)
        e_r, _, e_u = _frame(omega * time)
        return _rodrigues(rate * time) @ (rho * (math.cos(beta) * e_r + math.sin(beta) * e_u))

    v = (position(t + step) - position(t - step)) / (2.0 * step)
    beta = beta_of_t(t)
    e_r, _, e_u = (_rodrigues(rate * t) @ u for u in _frame(omega * t))
    return float(v @ (-math.sin(beta) * e_r + math.cos(beta) * e_u))


def aero_normal_force(psi, beta, dbeta, fc: FlightCondition, reverse_flow=False):
    """Aerodynamic force normal to the blade, integrated over the span, over rho a c (Omega R)^2 R.

    Same section load as :func:`aero_coefficients` (F_z = (1/2)(U_T^2 theta - U_P U_T), or
    the reverse-flow form), without the radial weight: int_0^1 F_z drbar. Multiply by
    rho a c Omega^2 R^3 for newtons.
    """
    s, c = math.sin(psi), math.cos(psi)
    kink = -fc.mu * s
    pieces = [(0.0, kink), (kink, 1.0)] if 0.0 < kink < 1.0 else [(0.0, 1.0)]
    total = 0.0
    for a, b in pieces:
        r, w = _gauss(a, b)
        ut = r + fc.mu * s
        g, h = (ut * np.abs(ut), np.abs(ut)) if reverse_flow else (ut * ut, ut)
        theta = fc.theta0 + fc.theta_tw * r + fc.theta1c * c + fc.theta1s * s
        up = fc.lam + r * dbeta + fc.mu * beta * c - r * (fc.pbar * s + fc.qbar * c)
        total += np.sum(w * 0.5 * (g * theta - h * up))
    return float(total)


def hinge_root_force(beta, dbeta, ddbeta, aero_force, omega, radius, mass_per_length):
    """Force of a rigid centrally hinged uniform blade on the hub, rotating frame, N.

    Blade of mass m per length on a flap hinge at the rotor centre (offset 0, length R), rotor
    speed Omega steady, hub fixed. ``beta``, ``dbeta`` = d beta/d psi, ``ddbeta`` =
    d2 beta/d psi2 (e.g. a :class:`PeriodicFlapping`), ``aero_force`` = the aerodynamic force
    normal to the blade in N (positive in n, the tip-raising direction;
    :func:`aero_normal_force` times rho a c Omega^2 R^3), arrays or scalars.

    Derivation (ours). With S = m R^2/2 and the acceleration of the point rho b of the blade
    (:func:`numerical_flapping`'s docstring with omega_hub = 0),
    a = rho (beta_tt n - beta_t^2 b) - 2 Omega rho beta_t sin(beta) e_t - Omega^2 rho cos(beta) e_r,
    Newton for the blade, R_hinge + F_aero n = int m a drho, gives the force the blade puts on
    the hub, F = -R_hinge = F_aero n - int m a drho::

        F_r = -F_aero sin(beta) + S (beta_tt sin(beta) + beta_t^2 cos(beta) + Omega^2 cos(beta))
        F_t = 2 S Omega beta_t sin(beta)                         (Coriolis)
        F_u = F_aero cos(beta) - S (beta_tt cos(beta) - beta_t^2 sin(beta))

    (F_r outward along e_r: the centrifugal pull S Omega^2; F_u up the shaft; F_t in the
    direction of rotation.) The in-plane aerodynamic force (drag, induced drag) and gravity are
    left out: the textbook rigid-flap model has none. Moments: a hinge carries none about its
    axis; the hub moment of this force is zero for a central hinge.
    """
    beta = np.asarray(beta, dtype=float)
    bt = omega * np.asarray(dbeta, dtype=float)
    btt = omega * omega * np.asarray(ddbeta, dtype=float)
    s = 0.5 * mass_per_length * radius * radius
    sb, cb = np.sin(beta), np.cos(beta)
    f_r = -aero_force * sb + s * (btt * sb + bt * bt * cb + omega * omega * cb)
    f_t = 2.0 * s * omega * bt * sb
    f_u = aero_force * cb - s * (btt * cb - bt * bt * sb)
    return f_r, f_t, f_u


def lag_hinge_root_force(zeta, dzeta, ddzeta, omega, offset, length, mass_per_length):
    """Force of a rigid uniform blade on a lag hinge at radius ``offset`` on the hub, in the
    plane of rotation (no flap), rotating frame, N; hub fixed, Omega steady, no aerodynamic
    load. ``zeta`` is the lag angle, positive in the direction of rotation (the FMU's
    `root.lag_angle`); ``dzeta``, ``ddzeta`` its first and second time derivatives (1/s,
    1/s^2: time, not azimuth). Returns (F_r, F_t): along e_r (outward) and e_t (direction of
    rotation).

    Derivation (ours). The point rho along the blade is at p = e e_r + rho s, s = cos(zeta) e_r
    + sin(zeta) e_t, s_perp = -sin(zeta) e_r + cos(zeta) e_t; with k the shaft (k x e_r = e_t,
    k x e_t = -e_r, so k x s = s_perp, k x s_perp = -s), the inertial acceleration is
    a = p_rel'' + 2 Omega k x p_rel' - Omega^2 p = rho zeta_tt s_perp - rho (zeta_t^2
    + 2 Omega zeta_t) s - Omega^2 (e e_r + rho s). The force on the hub is F = -int m a drho
    (the hinge carries it; no other load acts), with M = m L, S = m L^2/2::

        F_r = S zeta_tt sin(zeta) + S (zeta_t^2 + 2 Omega zeta_t) cos(zeta) + Omega^2 (e M + S cos(zeta))
        F_t = -S zeta_tt cos(zeta) + S (zeta_t^2 + 2 Omega zeta_t) sin(zeta) + Omega^2 S sin(zeta)

    To first order in the motion: F_r = Omega^2 (e M + S) + 2 Omega S zeta_t (the centrifugal
    force and the Coriolis force of the lagging blade), F_t = -S zeta_tt + Omega^2 S zeta.
    """
    z = np.asarray(zeta, dtype=float)
    zt = np.asarray(dzeta, dtype=float)
    ztt = np.asarray(ddzeta, dtype=float)
    mass = mass_per_length * length
    s = 0.5 * mass_per_length * length * length
    sz, cz = np.sin(z), np.cos(z)
    spin = zt * zt + 2.0 * omega * zt
    f_r = s * ztt * sz + s * spin * cz + omega * omega * (offset * mass + s * cz)
    f_t = -s * ztt * cz + s * spin * sz + omega * omega * s * sz
    return f_r, f_t


def rotating_to_hub(psi, f_r, f_t, f_u):
    """Rotating-frame components (e_r, e_t, e_u) at azimuth psi to hub body axes (x forward,
    y right, z down): f_r e_r + f_t e_t + f_u e_u with the module docstring's unit vectors."""
    psi = np.asarray(psi, dtype=float)
    c, s = np.cos(psi), np.sin(psi)
    return -c * f_r + s * f_t, s * f_r + c * f_t, -np.asarray(f_u, dtype=float) + 0.0 * psi


# ---------------------------------------------------------------------------------------
# The check table (for make demo / the FMU acceptance test to print beside the FMU)
# ---------------------------------------------------------------------------------------

TABLE_CONDITION = {"lam": 0.03, "theta0": math.radians(12.0), "theta_tw": math.radians(-8.0)}


def flapping_table(gammas=(6.0, 12.0), mus=(0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3), **condition):
    """Rows (gamma, mu, closed form, exact periodic (textbook integrand), exact periodic with
    reverse flow) of Flapping, for the condition ``TABLE_CONDITION`` updated by ``condition``
    (keys of :class:`FlightCondition` other than mu and gamma)."""
    args = dict(TABLE_CONDITION, **condition)
    rows = []
    for gamma in gammas:
        for mu in mus:
            fc = FlightCondition(mu=mu, gamma=gamma, **args)
            cyclic = (args.get("theta1c", 0.0), args.get("theta1s", 0.0))
            closed = closed_form_flapping(
                mu, args["lam"], gamma, args["theta0"], args.get("theta_tw", 0.0), *cyclic
            )
            rows.append(
                (
                    gamma,
                    mu,
                    closed,
                    numerical_flapping(fc).flapping(),
                    numerical_flapping(fc, reverse_flow=True).flapping(),
                )
            )
    return rows


def format_table(rows):
    """The rows of :func:`flapping_table` as text, angles in degrees."""
    deg = math.degrees
    lines = [
        "gamma   mu   | closed form a0 a1 b1 (deg) | exact periodic a0 a1 b1 | with reverse flow",
    ]
    for gamma, mu, c, e, r in rows:
        cells = [f"{deg(x):7.4f}" for f in (c, e, r) for x in (f.a0, f.a1, f.b1)]
        lines.append(
            f"{gamma:5.1f} {mu:5.2f} | "
            + " ".join(cells[0:3])
            + " | "
            + " ".join(cells[3:6])
            + " | "
            + " ".join(cells[6:9])
        )
    return "\n".join(lines)


if __name__ == "__main__":
    print(format_table(flapping_table()))
