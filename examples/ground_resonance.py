"""Ground resonance of a lag-hinged rotor on a hub with springs and dampers, two ways.

    python examples/ground_resonance.py [--fmu fmu/RotorBlade.fmu] [--out out] [--blades 4]
        [--omega-min 10] [--omega-max 50] [--points 41] [--orthotropic]
        [--lag-damping 0] [--hub-damping 0] [--cosim-omega 30] [--stop 2] [--step 1e-3]

The rotor is the FMU's: near-rigid uniform blades from a CSV blade file (EI 1e9 N m², the
first elastic mode some 500 times the lag frequency), `blade.root = hinged` with the lag
hinge at `hinge.offset`, a lag spring and damper, `rotor.blades` blades, negligible
aerodynamics (`aero.rho` = 1e-12 kg/m³, external inflow 0, zero pitch). The hub is this
script's: masses M_x, M_y (without the blades), springs K_x, K_y and dampers C_x, C_y in the
plane of rotation (hub frame x forward, y starboard), driven by the blades' `hub.force`:

    M ẍ = F_hub(ẍ, rotor state) − K x − C ẋ.

1. **Eigenvalues against Ω.** At each rotor speed the C API linearization (rb_instance_new_at,
   rb_instance_linearize; examples/linearize_rotor.py) gives the rotor's ẋ_r = A x_r + B u,
   y = C x_r + D u in multiblade coordinates with u = `hub.acceleration[1..2]`,
   y = `hub.force[1..2]`. The loop closes through D (the force depends at once on the
   acceleration: the blades' inertia): (M − D) ẍ = C x_r − K x − C_h ẋ, and the coupled
   eigenvalues are those of the state (x_r, x, ẋ). Plotted: frequency and real part against Ω
   (`ground_resonance_eigenvalues.png`); the unstable band is where a real part turns
   positive.
2. **Co-simulation through fmpy.** The hub is stepped here, the FMU (one FMU2Slave,
   `hub.acceleration` in, `hub.force` out) with it. The algebraic loop is closed through the
   direct feedthrough, measured once by probing the FMU (`hub.force` is linear in
   `hub.acceleration`): each step reads the force at the last acceleration, solves
   (M − D) a = F − D a_last − K x − C ẋ for the new acceleration, sets it with its rate (a
   linear extrapolation: `fmi2SetRealInputDerivatives`) and advances hub and rotor by one step.
   The growth rate of the motion is fitted and printed beside the linear model's
   (`ground_resonance_cosimulation.png`).

Printed: the regressive lag eigenvalue, the band edges, the critical hub damper at the
co-simulation speed, and the co-simulation's growth rate against the linear model's.
"""
import argparse
import ctypes
import dataclasses
import math
import pathlib
import shutil
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from linearize_rotor import load as load_library  # noqa: E402
from native import _check  # noqa: E402

FORCE = ["hub.force[1]", "hub.force[2]"]
ACCELERATION = ["hub.acceleration[1]", "hub.acceleration[2]"]


@dataclasses.dataclass(frozen=True)
class Setup:
    """The rotor (uniform blades of `length` from the hinge at `offset`) and the hub (masses
    without the blades, per axis x, y)."""

    blades: int = 4
    offset: float = 0.3
    length: float = 4.0
    mass_per_length: float = 10.0
    lag_stiffness: float = 0.0
    lag_damping: float = 0.0
    hub_mass: tuple = (500.0, 500.0)
    hub_stiffness: tuple = (264000.0, 264000.0)
    hub_damping: tuple = (0.0, 0.0)
    stiffness: float = 1e9

    def replace(self, **kw):
        return dataclasses.replace(self, **kw)


def orthotropic(setup):
    """The orthotropic hub of tests/python/ground_resonance_reference.example_rotor: 20 rad/s
    on x, 25 rad/s on y with an 800 kg hub."""
    blades_mass = setup.blades * setup.mass_per_length * setup.length
    kx = (setup.hub_mass[0] + blades_mass) * 20.0**2
    return setup.replace(hub_mass=(setup.hub_mass[0], 800.0),
                         hub_stiffness=(kx, (800.0 + blades_mass) * 25.0**2))


def write_blade_file(setup, path):
    """The near-rigid uniform blade as a RotorBlade CSV (docs/blade-files.md)."""
    path = pathlib.Path(path)
    m, k = setup.mass_per_length, setup.stiffness
    path.write_text("# a near-rigid uniform blade for ground resonance (examples/ground_resonance.py)\n"
                    "span_fraction, mass, flap_stiffness, lag_stiffness\n"
                    "-, kg/m, N m^2, N m^2\n"
                    f"0.0, {m!r}, {k!r}, {k!r}\n"
                    f"1.0, {m!r}, {k!r}, {k!r}\n")
    return path.resolve()


def parameters(setup, omega, blade_file):
    """The FMU parameters of the rotor at Ω (blade file first: it sets defaults of others)."""
    return {
        "blade.properties": str(blade_file),
        "blade.length": setup.length,
        "blade.root": 2,
        "hinge.offset": setup.offset,
        "hinge.lag_stiffness": setup.lag_stiffness,
        "hinge.lag_damping": setup.lag_damping,
        "rotor.blades": setup.blades,
        "rotor.omega": omega,
        "aero.rho": 1e-12,
        "rotor.inflow": 3,
        "rotor.pitch_mode": 2,
        "rotor.pitch_base": 0.0,
        "init.w_slope": 0.0,
        "init.theta_slope": 0.0,
        "solver.elements": 8,
        "solver.modes": 2,
    }


def load(fmu):
    """The C API on the FMU's binary, with rb_config_set_string."""
    lib = load_library(fmu)
    lib.rb_config_set_string.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_char_p]
    return lib


def linearize_at(lib, params, inputs):
    """The C API linearization (rb_instance_new_at, rb_instance_linearize) of the instance
    with `params` (name: value) and the start `inputs` (name: value) at t = 0: the matrices
    {"A", "B", "C", "D"} and the names of its states, inputs and outputs."""
    cfg = lib.rb_config_new()
    try:
        for name, value in params.items():
            if isinstance(value, str):
                status = lib.rb_config_set_string(cfg, name.encode(), value.encode())
            elif isinstance(value, int):
                status = lib.rb_config_set_integer(cfg, name.encode(), value)
            else:
                status = lib.rb_config_set_real(cfg, name.encode(), value)
            _check(lib, status, name)
        names = (ctypes.c_char_p * len(inputs))(*[k.encode() for k in inputs])
        values = (ctypes.c_double * len(inputs))(*inputs.values())
        inst = ctypes.c_void_p()
        _check(lib, lib.rb_instance_new_at(cfg, 0.0, names, values, len(inputs),
                                           ctypes.byref(inst)), "rb_instance_new_at")
        lin = ctypes.c_void_p()
        try:
            _check(lib, lib.rb_instance_linearize(inst, 1, ctypes.byref(lin)),
                   "rb_instance_linearize")
        finally:
            lib.rb_instance_free(inst)
        try:
            dims = [ctypes.c_size_t() for _ in range(3)]
            _check(lib, lib.rb_linearization_dims(lin, *[ctypes.byref(d) for d in dims]), "dims")
            nx, nu, ny = (d.value for d in dims)
            out = {}
            for key, (r, c) in {"A": (nx, nx), "B": (nx, nu), "C": (ny, nx), "D": (ny, nu)}.items():
                buf = (ctypes.c_double * (r * c))()
                _check(lib, lib.rb_linearization_matrix(lin, key.encode(), buf, r * c), key)
                out[key] = np.array(buf).reshape(r, c)
            names = [[lib.rb_linearization_name(lin, kind, i).decode() for i in range(size)]
                     for kind, size in ((0, nx), (1, nu), (2, ny))]
        finally:
            lib.rb_linearization_free(lin)
    finally:
        lib.rb_config_free(cfg)
    return out, names


def linearize(lib, setup, omega, blade_file):
    """The rotor's A, B, C, D at Ω with B's columns `hub.acceleration[1..2]` and C's, D's rows
    `hub.force[1..2]`."""
    out, (_, inputs, outputs) = linearize_at(lib, parameters(setup, omega, blade_file),
                                             {"aero.V_inf": 0.0})
    iu = [inputs.index(n) for n in ACCELERATION]
    iy = [outputs.index(n) for n in FORCE]
    return out["A"], out["B"][:, iu], out["C"][iy, :], out["D"][np.ix_(iy, iu)]


def coupled_matrix(rotor, setup, hub_damping=None):
    """The closed-loop state matrix of (x_r, x, y, ẋ, ẏ): the rotor's (A, B, C, D) with the
    hub M ẍ = C x_r + D ẍ − K x − C_h ẋ."""
    a, b, c, d = rotor
    n = a.shape[0]
    mass = np.diag(setup.hub_mass)
    k = np.diag(setup.hub_stiffness)
    ch = np.diag(setup.hub_damping if hub_damping is None else hub_damping)
    inv = np.linalg.inv(mass - d)
    # ẍ = inv (C x_r − K x − C_h ẋ)
    acc = np.hstack([inv @ c, -inv @ k, -inv @ ch])
    top = np.hstack([a + b @ inv @ c, -b @ inv @ k, -b @ inv @ ch])
    mid = np.hstack([np.zeros((2, n + 2)), np.eye(2)])
    return np.vstack([top, mid, acc])


def coupled_eigenvalues(rotor, setup, hub_damping=None):
    return np.linalg.eigvals(coupled_matrix(rotor, setup, hub_damping))


def growing(eig, omega, tol=1e-7):
    """Whether an eigenvalue's real part exceeds tol·Ω (the neutral modes of the linearization
    lie within about 1e-11 1/s of the imaginary axis here)."""
    return float(np.max(eig.real)) > tol * omega


def regressive_lag(eig, omega, lag_frequency):
    """The coupled eigenvalue (Im > 0) nearest the uncoupled regressive lag frequency
    Ω − ω_ζ."""
    up = eig[eig.imag > 0]
    return up[np.argmin(np.abs(up.imag - (omega - lag_frequency)))]


def _bisect(pred, lo, hi, rel=1e-10):
    flo = pred(lo)
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        if pred(mid) == flo:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def band_edges(lib, setup, blade_file, omegas):
    """The speed intervals where a coupled mode grows: the sweep `omegas`, each switch refined
    by bisection (a linearization per speed)."""

    def test(w):
        return growing(coupled_eigenvalues(linearize(lib, setup, w, blade_file), setup), w)

    flags = [test(w) for w in omegas]
    edges = [_bisect(test, a, b) for a, b, fa, fb in zip(omegas, omegas[1:], flags, flags[1:])
             if fa != fb]
    if flags[0]:
        edges.insert(0, omegas[0])
    if flags[-1]:
        edges.append(omegas[-1])
    return list(zip(edges[::2], edges[1::2]))


def critical_hub_damping(rotor, setup, omega, rel=1e-10):
    """The least hub damper C (both axes) with no growing coupled mode, by bisection."""

    def grows(c):
        return float(np.max(coupled_eigenvalues(rotor, setup, (c, c)).real)) > 0.0

    if not grows(0.0):
        return 0.0
    hi = 1.0
    while grows(hi):
        hi *= 2
        if hi > 1e15:
            raise ValueError(f"omega = {omega:g}: no hub damper stabilizes the rotor")
    lo = 0.0
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if grows(mid) else (lo, mid)
    return hi


def cosimulate(fmu, setup, omega, blade_file, stop, step, x0=(1e-6, 0.0)):
    """The FMU with this script's hub through fmpy: t and the hub state (x, y, ẋ, ẏ) per
    step, and the measured direct feedthrough D (2 × 2, N per m/s²)."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave
    from fmpy.model_description import read_model_description

    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    unzipdir = fmpy.extract(fmu)
    slave = None
    try:
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="rotor")
        slave.instantiate()
        for name, value in parameters(setup, omega, blade_file).items():
            v = var[name]
            setter = {"Real": slave.setReal, "Integer": slave.setInteger,
                      "Enumeration": slave.setInteger, "String": slave.setString}[v.type]
            setter([v.valueReference], [value])
        slave.setupExperiment(startTime=0.0, stopTime=stop)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        vu = [var[n].valueReference for n in ACCELERATION]
        vy = [var[n].valueReference for n in FORCE]

        def force(a):
            slave.setReal(vu, list(a))
            return np.array(slave.getReal(vy))

        # The direct feedthrough, probed at t = 0 (hub.force is linear in hub.acceleration).
        f0 = force((0.0, 0.0))
        d = np.column_stack([force((1.0, 0.0)) - f0, force((0.0, 1.0)) - f0])
        mass = np.diag(setup.hub_mass)
        k, ch = np.diag(setup.hub_stiffness), np.diag(setup.hub_damping)
        solve = np.linalg.inv(mass - d)
        x, v = np.array(x0, float), np.zeros(2)
        a_last = np.zeros(2)
        n = round(stop / step)
        ts, states = np.empty(n + 1), np.empty((n + 1, 4))
        for i in range(n + 1):
            ts[i], states[i] = i * step, np.concatenate([x, v])
            if i == n:
                break
            # The force at the last acceleration, less its feedthrough, is what the state gives.
            f = force(a_last)
            a = solve @ (f - d @ a_last - k @ x - ch @ v)
            # Over the step the acceleration goes on at the rate of the last one.
            rate = np.zeros(2) if i == 0 else (a - a_last) / step
            slave.setReal(vu, list(a))
            slave.setRealInputDerivatives(vu, [1, 1], list(rate))
            slave.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
            x = x + step * v + step**2 / 2 * a + step**3 / 6 * rate
            v = v + step * a + step**2 / 2 * rate
            a_last = a
        slave.terminate()
    finally:
        if slave is not None:
            slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return ts, states, d


def growth_rate(t, states, start, every=5):
    """The growth rate (1/s) and frequency (rad/s) of the dominant motion from `start` on: the
    least-squares linear map z_{n+1} = Φ z_n of the hub state sampled every `every` steps, its
    eigenvalue of the largest modulus as ln(μ)/Δt."""
    keep = t >= start
    z = states[keep][::every]
    z = z / np.max(np.abs(z), axis=0)
    dt = (t[1] - t[0]) * every
    phi = np.linalg.lstsq(z[:-1], z[1:], rcond=None)[0].T
    mu = np.linalg.eigvals(phi)
    lam = np.log(mu[np.argmax(np.abs(mu))].astype(complex)) / dt
    return lam.real, abs(lam.imag)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=str(HERE.parent / "fmu" / "RotorBlade.fmu"))
    ap.add_argument("--out", default="out")
    ap.add_argument("--blades", type=int, default=4)
    ap.add_argument("--omega-min", type=float, default=10.0)
    ap.add_argument("--omega-max", type=float, default=50.0)
    ap.add_argument("--points", type=int, default=41)
    ap.add_argument("--orthotropic", action="store_true")
    ap.add_argument("--lag-damping", type=float, default=0.0, help="c_zeta, N m s/rad")
    ap.add_argument("--hub-damping", type=float, default=0.0, help="C_x = C_y, N s/m")
    ap.add_argument("--cosim-omega", type=float, default=30.0)
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--step", type=float, default=1e-3)
    a = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    setup = Setup(blades=a.blades, lag_damping=a.lag_damping,
                  hub_damping=(a.hub_damping, a.hub_damping))
    if a.orthotropic:
        setup = orthotropic(setup)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    blade_file = write_blade_file(setup, out / "ground_resonance_blade.csv")
    lib = load(a.fmu)
    omegas = np.linspace(a.omega_min, a.omega_max, a.points)
    eigs = [coupled_eigenvalues(linearize(lib, setup, w, blade_file), setup) for w in omegas]
    bands = band_edges(lib, setup, blade_file, list(omegas))
    inertia = setup.mass_per_length * setup.length**3 / 3
    first = setup.mass_per_length * setup.length**2 / 2
    lag_freq = math.sqrt((setup.lag_stiffness + setup.offset * first * omegas[0]**2) / inertia)
    reg = regressive_lag(eigs[0], omegas[0], lag_freq)
    print(f"regressive lag at {omegas[0]:.4g} rad/s: {reg.real:.6g} {reg.imag:+.6g}i 1/s")
    for lo, hi in bands:
        print(f"unstable band: {lo:.6f} to {hi:.6f} rad/s")
    rotor = linearize(lib, setup, a.cosim_omega, blade_file)
    lin_eig = coupled_eigenvalues(rotor, setup)
    lam = lin_eig[np.argmax(lin_eig.real)]
    print(f"linear model at {a.cosim_omega:g} rad/s: growth {lam.real:.6g} 1/s, "
          f"frequency {abs(lam.imag):.6g} rad/s")
    if a.lag_damping > 0:
        print(f"critical hub damper at {a.cosim_omega:g} rad/s: "
              f"{critical_hub_damping(rotor, setup, a.cosim_omega):.6g} N s/m")

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    for w, e in zip(omegas, eigs):
        e = e[(e.imag >= 0) & (np.abs(e.imag) < 3 * a.omega_max)]
        grow = e.real > 1e-7 * w
        for sel, style in ((~grow, "k."), (grow, "r.")):
            ax1.plot([w] * int(sel.sum()), e.imag[sel] / (2 * math.pi), style, ms=3)
            ax2.plot([w] * int(sel.sum()), e.real[sel], style, ms=3)
    for lo, hi in bands:
        for ax in (ax1, ax2):
            ax.axvspan(lo, hi, color="tab:red", alpha=0.15)
    ax1.set_ylabel("frequency (Hz)")
    ax2.set_ylabel("real part (1/s)")
    ax2.set_xlabel("rotor speed Ω (rad/s)")
    ax1.set_title(f"{setup.blades} blades on the hub: coupled eigenvalues (growing: red)")
    fig.tight_layout()
    fig.savefig(out / "ground_resonance_eigenvalues.png", dpi=120)
    plt.close(fig)

    t, states, d = cosimulate(a.fmu, setup, a.cosim_omega, blade_file, a.stop, a.step)
    sigma, freq = growth_rate(t, states, a.stop / 2)
    print(f"direct feedthrough dF/da: {d[0, 0]:.6g} {d[0, 1]:.6g}; {d[1, 0]:.6g} {d[1, 1]:.6g} kg")
    print(f"co-simulation at {a.cosim_omega:g} rad/s: growth {sigma:.6g} 1/s, "
          f"frequency {freq:.6g} rad/s")
    fig, ax = plt.subplots(figsize=(7, 4))
    radius = np.hypot(states[:, 0], states[:, 1])
    ax.semilogy(t, radius, label="|(x, y)|, co-simulation")
    late = t >= a.stop / 2
    fit = radius[late].max() * np.exp(lam.real * (t - t[late][np.argmax(radius[late])]))
    ax.semilogy(t[late], fit[late], "k--", label=f"exp({lam.real:.4g} t), linear model")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("hub displacement (m)")
    ax.set_title(f"fmpy co-simulation at Ω = {a.cosim_omega:g} rad/s: growth {sigma:.4g} 1/s")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "ground_resonance_cosimulation.png", dpi=120)
    plt.close(fig)
    print(f"wrote {out / 'ground_resonance_eigenvalues.png'} and "
          f"{out / 'ground_resonance_cosimulation.png'}")
    return {"bands": bands, "regressive": reg, "linear": lam, "cosim": (sigma, freq), "D": d}


if __name__ == "__main__":
    main()
    sys.exit(0)
