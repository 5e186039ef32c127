"""The rotor's linear model through the C API (rb_instance_new_at, rb_instance_linearize;
examples/linearize_rotor.py's calls) against the textbook closed form of a rigid flapping
blade in hover (Johnson, Helicopter Theory, 1980, sec. 5.19 / Bramwell): a centrally hinged
rigid blade of Lock number gamma in uniform inflow flaps as
beta'' + (gamma/8) Omega beta' + Omega^2 beta = ..., so its flap eigenvalues are
lambda = Omega (-gamma/16 +- i sqrt(1 - (gamma/16)^2)) — checked here on the rotating-frame
A of one blade, and for four blades on the multiblade A, whose cyclic pair is shifted by
+-i Omega (the regressing and advancing flap modes; the collective and differential stay).
Bound 1e-5: the stand-in blade's residual elasticity (EI 1e6 times the paper's, as
test_rotor's hover thrust)."""

import cmath
import math
import pathlib
import sys

import numpy as np
import pytest

from flight_setup import OMEGA, rigid

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples"))
import linearize_rotor  # noqa: E402

INPUTS = {"aero.V_inf", "rotor.collective"}
GAMMA = 8.0


def split(sv):
    settings = {k: v for k, v in sv.items() if k not in INPUTS}
    inputs = {k: float(v) for k, v in sv.items() if k in INPUTS}
    return settings, inputs


@pytest.mark.parametrize("blades", [1, 4])
def test_rigid_flap_eigenvalues_are_the_closed_form(fmu_path, blades):
    lib = linearize_rotor.load(fmu_path)
    sv = rigid(GAMMA, **{"rotor.blades": blades, "rotor.pitch_base": 0.1})
    settings, inputs = split(sv)
    lin, _ = linearize_rotor.linearize(lib, settings, inputs, 1)
    eig = list(np.linalg.eigvals(lin["A"]))
    g = GAMMA / 16
    flap = OMEGA * complex(-g, math.sqrt(1 - g * g))
    # Four blades: the collective and the differential flap modes both at the blade's own
    # eigenvalue, the cyclic ones shifted by +-i Omega; each computed eigenvalue matches once.
    shifts = [0.0] if blades == 1 else [0.0, 0.0, OMEGA, -OMEGA]
    worst = 0.0
    for s in shifts:
        for want in (flap + 1j * s, flap.conjugate() + 1j * s):
            k = int(np.argmin([abs(e - want) for e in eig]))
            worst = max(worst, abs(eig.pop(k) - want) / abs(flap))
    print(f"\n{blades} blade(s): flap eigenvalue closed form {flap:.6f} 1/s; worst {worst:.1e}")
    assert worst < 1e-5
