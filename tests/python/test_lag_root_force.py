"""The root force of a lagging blade through the FMU against Newton's law for a rigid blade on
a lag hinge (rigid_rotor.lag_hinge_root_force, checked against the kinematics in
test_rigid_rotor_reference.py): F_r = Omega^2 (e M + S) + 2 Omega S zeta_t (the Coriolis force
of the lagging blade) and F_t = -S zeta_tt + Omega^2 S zeta, to first order, with zeta =
`root.lag_angle` and zeta_t = `tip.v_dot` / l read from the FMU, zeta_tt by central differences
of zeta_t.

The blade: a near-rigid uniform CSV blade (EI 1e9 N m^2), `blade.root = hinged` at e = 0.3 m,
a lag spring, no flap spring, `aero.model = none`, released from a lag angle zeta_0 = 1e-3 rad
(`init.v_slope`, the rigid lag shape v = zeta x), two modes: the rigid lag and flap rotations
on their hinges (the elastic modes of a near-rigid blade, which the release excites, ring at
kHz, and their inertial loads, which a rigid reference has not, would swamp the in-plane
shear). What the reference leaves out, each bounded in the test:
* the blade's own lag bending under the centrifugal and inertial loads (it is near-rigid, not
  rigid), of relative size below m Omega^2 l^4 / (2 EI) = 1.2e-3 of the motion's loads;
* the second-order terms of the motion, which the linear model drops: the exact minus the
  linear reference, evaluated on the run (about Omega zeta_0 / (4 omega_zeta) = 7e-4 of the
  Coriolis part);
* the central difference's truncation, (omega_zeta h)^2 / 6 = 2e-5 at h = 1 ms."""
import math

import fmpy
import numpy as np
import pytest

import rigid_rotor as rr

MASS, EI, LENGTH, OFFSET, OMEGA = 10.0, 1e9, 4.0, 0.3, 30.0
K_ZETA, ZETA0, STEP = 2.0e4, 1e-3, 1e-3


@pytest.fixture(scope="module")
def run(fmu_path, tmp_path_factory):
    path = tmp_path_factory.mktemp("lag_root") / "rigid.csv"
    path.write_text("# a near-rigid uniform blade (tests/python/test_lag_root_force.py)\n"
                    "span_fraction, mass, flap_stiffness, lag_stiffness\n"
                    "-, kg/m, N m^2, N m^2\n"
                    f"0.0, {MASS!r}, {EI!r}, {EI!r}\n1.0, {MASS!r}, {EI!r}, {EI!r}\n")
    start = {
        "blade.properties": str(path.resolve()), "blade.length": LENGTH, "blade.root": 2,
        "hinge.offset": OFFSET, "hinge.flap_stiffness": 0.0, "hinge.lag_stiffness": K_ZETA,
        "rotor.blades": 1, "rotor.omega": OMEGA, "aero.model": 4, "rotor.pitch_mode": 2,
        "rotor.pitch_base": 0.0, "init.state": 2, "init.w_slope": 0.0,
        "init.theta_slope": 0.0, "init.v_slope": ZETA0, "solver.elements": 8,
        "solver.modes": 2, "aero.V_inf": 0.0,
    }
    names = ["root.lag_angle", "tip.v_dot", "root.force[1]", "root.force[2]", "root.flap_angle"]
    r = fmpy.simulate_fmu(fmu_path, stop_time=0.8, step_size=STEP, output_interval=STEP,
                          start_values=start, output=names)
    return {n: np.asarray(r[n], dtype=float) for n in names}


def test_the_blade_lags_in_the_plane(run):
    """The motion the reference assumes: a lag oscillation of about zeta_0, no flap."""
    z = run["root.lag_angle"]
    assert np.abs(z).max() == pytest.approx(ZETA0, rel=0.05)
    assert np.abs(run["root.flap_angle"]).max() < 1e-6 * ZETA0


def reference(run):
    """The exact and the linear reference on the run's own lag angle and rates (interior
    samples: the second derivative by central differences)."""
    z = run["root.lag_angle"][1:-1]
    zt_all = run["tip.v_dot"] / LENGTH
    zt = zt_all[1:-1]
    ztt = (zt_all[2:] - zt_all[:-2]) / (2 * STEP)
    exact = rr.lag_hinge_root_force(z, zt, ztt, OMEGA, OFFSET, LENGTH, MASS)
    s = MASS * LENGTH**2 / 2
    linear = (OMEGA**2 * (OFFSET * MASS * LENGTH + s) + 2 * OMEGA * s * zt,
              -s * ztt + OMEGA**2 * s * z)
    return exact, linear


def bound(run, exact, linear, k):
    """What the reference leaves out (module docstring), in N, for component k."""
    bending = MASS * OMEGA**2 * LENGTH**4 / (2 * EI)
    s = MASS * LENGTH**2 / 2
    zt = run["tip.v_dot"][1:-1] / LENGTH
    motion = np.abs(2 * OMEGA * s * zt).max() if k == 0 else np.abs(exact[1]).max()
    second = np.abs(exact[k] - linear[k]).max() if k == 0 else np.abs(exact[1] - linear[1]).max()
    omega_zeta = math.sqrt((K_ZETA + OMEGA**2 * OFFSET * s) / (MASS * LENGTH**3 / 3))
    fd = (omega_zeta * STEP) ** 2 / 6 * s * np.abs(np.gradient(zt, STEP)).max()
    return 2 * (bending * motion + second + fd), motion


@pytest.mark.parametrize("k, name", [(0, "root.force[1]"), (1, "root.force[2]")])
def test_root_force_is_newtons_law_for_the_lagging_blade(run, k, name):
    """root.force[1] (radial) and root.force[2] (in-plane) against the reference, within twice
    the sum of what it leaves out; without the Coriolis force 2 Omega S zeta_t the radial
    difference would be the whole of the motion's part (asserted to be well outside)."""
    exact, linear = reference(run)
    got = run[name][1:-1]
    tol, motion = bound(run, exact, linear, k)
    err = np.abs(got - linear[k]).max()
    print(f"\n{name}: motion's part {motion:.4g} N, |FMU - Newton| {err:.3e} N, bound {tol:.3e} N")
    assert err < tol
    assert tol < 0.1 * motion
