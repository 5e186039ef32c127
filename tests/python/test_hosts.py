"""Real hosts on the same case, the default experiment (0-2 s, 1 ms steps, default
parameters): every Co-Simulation host must agree with fmpy on the tip.w series to 1e-9 of its
peak; Model Exchange (fmpy's CVode at rtol 1e-8) to the integrator's tolerance.

| host | how | versions (requirements.txt) |
| --- | --- | --- |
| fmpy CS | `fmpy.simulate_fmu`, output_interval 1 ms | FMPy |
| libcosim | `libcosimpy` (FMI Library parses the XML; integer-nanosecond time) | libcosimpy |
| ecos | `ecospy` (+ `tbb`, preloaded), stepped a count of steps | ecospy, tbb |
| C host | tests/c/fmi_host.c: dlopen + plain fmi2 calls | gcc |
| fmpy ME | `fmi_type="ModelExchange"`, relative_tolerance 1e-8 | FMPy |

The reference fmpy CS series itself is checked against an independent fact: at t = 0 tip.w
is the initial deflection of Eq. 30 (w_slope * l) up to the modal truncation.
"""
import subprocess

import fmpy
import numpy as np
import pytest

import hosts

CS_AGREEMENT = 1e-9  # of the peak |tip.w|
ME_AGREEMENT = 1e-3  # of the peak: CVode at rtol 1e-8 over 2 s of oscillation up to ~200 Hz


@pytest.fixture(scope="module")
def reference(fmu_path):
    t, w = hosts.fmpy_cs(fmu_path)
    assert len(t) == hosts.N_STEPS + 1
    np.testing.assert_allclose(t, np.arange(hosts.N_STEPS + 1) * hosts.STEP, rtol=0, atol=1e-12)
    return t, w


def agreement(reference, t, w):
    """max |w - w_ref| / max |w_ref| over the reference's samples at the host's times."""
    t_ref, w_ref = reference
    k = np.rint(np.asarray(t) / hosts.STEP).astype(int)
    assert np.allclose(k * hosts.STEP, t, rtol=0, atol=1e-9), "host times are not on the 1 ms grid"
    assert k[-1] == hosts.N_STEPS, f"host stopped at t = {t[-1]}"
    peak = float(np.abs(w_ref).max())
    return float(np.abs(np.asarray(w) - w_ref[k]).max()) / peak


def test_reference_starts_at_the_initial_deflection_of_eq30(reference):
    _, w = reference
    assert w[0] == pytest.approx(0.0175 * 4.91, rel=0.01)
    assert np.all(np.isfinite(w))


@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_cosimulation_host_agrees_with_fmpy(host, fmu_path, reference, tmp_path):
    t, w = hosts.run_in_child(host, fmu_path, str(tmp_path / f"{host}.npz"))
    # libcosim starts recording after its first step (initialization happens there).
    assert len(t) == hosts.N_STEPS + (0 if host == "libcosim" else 1)
    assert agreement(reference, t, w) <= CS_AGREEMENT


def test_c_host_agrees_with_fmpy(fmi_host, fmu_dir, reference):
    t, w = hosts.c_host(fmi_host, fmu_dir)
    assert len(t) == hosts.N_STEPS + 1
    assert agreement(reference, t, w) <= CS_AGREEMENT


def test_model_exchange_agrees_to_the_integrator_tolerance(fmu_path, reference):
    t, w = hosts.fmpy_me(fmu_path)
    assert len(t) == hosts.N_STEPS + 1
    assert agreement(reference, t, w) <= ME_AGREEMENT


def test_c_host_threads_are_bitwise_identical(fmi_host, fmu_dir):
    """Four instances on four POSIX threads at once (no GIL in the way) reproduce the
    single-threaded series bit for bit."""
    out = subprocess.run([fmi_host, fmu_dir, "threads", "4", "0.5"], capture_output=True,
                         text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    assert "identical yes" in out.stdout


@pytest.fixture(scope="module")
def fmi_host():
    import conftest

    path = conftest.ROOT / "target" / "fmi_host"
    assert path.exists(), "make test builds target/fmi_host (make fmihost)"
    return str(path)


@pytest.fixture(scope="module")
def fmu_dir(fmu_path, tmp_path_factory):
    return fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


def test_libcosim_with_an_initial_value_trims_like_fmpy(fmu_path, tmp_path):
    """Issue 16, finding 1: libcosim reads outputs in Initialization Mode before it sets the
    initial values; the trim must still see them. fmpy sets start values before any get."""
    t, rows = hosts.run_in_child("libcosim_initial", fmu_path, str(tmp_path / "init.npz"))
    r = fmpy.simulate_fmu(fmu_path, start_values=hosts.INITIAL, stop_time=t[-1],
                          output=hosts.INITIAL_OUTPUTS, output_interval=hosts.STEP)
    k = np.rint(t / hosts.STEP).astype(int)
    expected = np.column_stack([r[n] for n in hosts.INITIAL_OUTPUTS])[k]
    default = fmpy.simulate_fmu(fmu_path, stop_time=1e-3, output=["rotor.pitch_trim"])
    assert abs(expected[0, 0] - default["rotor.pitch_trim"][0]) > 1e-3  # the value matters
    np.testing.assert_allclose(rows, expected, rtol=1e-12, atol=1e-9)


def test_reload_cycles_do_not_accumulate_memory(fmi_host, fmu_dir):
    """Issue 16, finding 5: 1000 dlclose/dlopen cycles of the binary, each with a full 2 s
    simulation at 1 ms, grow the resident set by less than 1 MB (it was about 112 kB per
    cycle: the variable table, a Rust static, was never given back)."""
    out = subprocess.run([fmi_host, fmu_dir, "reload", "1000", "20"], capture_output=True,
                         text=True, timeout=300, check=False)
    assert out.returncode == 0, out.stderr
    fields = out.stdout.split()
    growth_kb = int(fields[fields.index("rss_growth_kb") + 1])
    assert growth_kb < 1024, out.stdout


@pytest.fixture(scope="module")
def rotor_reference(fmu_path):
    t, y = hosts.fmpy_cs_rotor(fmu_path)
    assert len(t) == hosts.ROTOR_STEPS + 1
    # The four blades are in the series: one blade alone carries about a quarter of it.
    r1 = fmpy.simulate_fmu(fmu_path, output=[hosts.ROTOR_OUTPUT], output_interval=hosts.STEP,
                           step_size=hosts.STEP, stop_time=hosts.ROTOR_STOP,
                           start_values={**hosts.ROTOR, "rotor.blades": 1})
    assert np.abs(y).mean() > 3.0 * np.abs(r1[hosts.ROTOR_OUTPUT]).mean()
    return t, y


@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_cosimulation_host_agrees_with_fmpy_on_the_four_blade_rotor(host, fmu_path,
                                                                    rotor_reference, tmp_path):
    """Issue 13's acceptance: the whole rotor (rotor.blades = 4 in one instance, forward
    flight with cyclic) in libcosim and ecos agrees with fmpy on rotor.thrust to 1e-9 of its
    peak (measured 6e-16, 8e-16)."""
    t, y = hosts.run_in_child(f"{host}_rotor", fmu_path, str(tmp_path / f"{host}.npz"))
    t_ref, y_ref = rotor_reference
    k = np.rint(np.asarray(t) / hosts.STEP).astype(int)
    assert k[-1] == hosts.ROTOR_STEPS
    worst = float(np.abs(y - y_ref[k]).max() / np.abs(y_ref).max())
    print(f"\n{host}, four-blade rotor: {worst:.1e} of the peak thrust")
    assert worst <= CS_AGREEMENT


def test_c_host_agrees_with_fmpy_on_the_four_blade_rotor(fmi_host, fmu_dir, rotor_reference):
    """The rotor case through the plain-C FMI host: rotor.thrust to 1e-9 of its peak."""
    t, y = hosts.c_host_rotor(fmi_host, fmu_dir)
    t_ref, y_ref = rotor_reference
    assert len(t) == len(t_ref)
    worst = float(np.abs(y - y_ref).max() / np.abs(y_ref).max())
    print(f"\nC host, four-blade rotor: {worst:.1e} of the peak thrust")
    assert worst <= CS_AGREEMENT
