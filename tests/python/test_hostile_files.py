"""Hostile file parameters and resource locations, through ctypes on the extracted
binaries/linux64/RotorBlade.so alone (the style of test_hostile.py).

- `aero.airfoil_table` and `blade.properties` pointed at what is not a regular file of
  bounded size: `/dev/zero` (endless), a FIFO without a writer (an open that would block), a
  directory, a sparse file one byte past the 16 MiB cap. Each is an fmi2Error naming the
  parameter and the file, at once, and the instance initializes again with a good value.
  The same read inside fmi2DeSerializeFMUstate (a crafted state naming `/dev/zero`).
- fmuResourceLocation: the `file` scheme and the `localhost` host in any case (RFC 3986
  §3.1, §3.2.2), percent-decoded; a relative name resolves inside `resources/` and may not
  climb out of it with `..`.

Every case runs in a forked child with a time limit and a 4 GiB address-space limit
(`guarded`), so an endless read or a blocking open fails the test instead of hanging the run
or exhausting the machine's memory.
"""
import ctypes
import os
import shutil
import struct
import urllib.parse
from ctypes import byref, c_size_t, c_void_p

import fmpy
import pytest

import fmi2_raw
from fmi2_raw import CS, ERROR, OK, Instance, Library
from test_hostile import _serialized, expect_error, fnv1a

CAP = 16 << 20  # crate::files::MAX_FILE_BYTES
BLADE_CSV = "blades/csv/certtest_blade.csv"  # in the FMU's resources/
AIRFOIL = "airfoil.csv"


def guarded(seconds=30, address_space=4 << 30):
    """fmi2_raw.guarded with a 30 s limit and a 4 GiB memory cap: a file read that blocks or
    grows without bound fails the test with what happened."""
    return fmi2_raw.guarded(seconds, address_space)


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    lib = Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("hostile_files"))))
    # A small valid airfoil table inside resources/ (c_l = 2 pi alpha, +-20 deg).
    with open(os.path.join(lib.dir, "resources", AIRFOIL), "w") as f:
        f.write("alpha_deg, cl, cd, cm\n")
        for d in range(-20, 21, 5):
            f.write(f"{d}, {0.10966 * d:.5f}, 0.01, 0.0\n")
    return lib


class _Raw:
    """What Instance passes as fmuResourceLocation: `.encode()` of it, here bytes or NULL."""

    def __init__(self, raw):
        self.raw = raw

    def encode(self):
        return self.raw


class At:
    """`lib` with another fmuResourceLocation for Instance (None: NULL)."""

    def __init__(self, lib, uri):
        self._lib, self._uri = lib, uri

    def __getattr__(self, name):
        return getattr(self._lib, name)

    def resource_uri(self):
        return _Raw(None if self._uri is None else self._uri.encode())


def refused_at_init(inst, param, value, *fragments):
    """`param = value` makes fmi2ExitInitializationMode an fmi2Error naming both; then a reset,
    an empty value (the default) and a new initialization work."""
    assert inst.set_string(param, value) == OK
    assert inst.setup() == OK and inst.enter_init() == OK
    m = inst.log.mark()
    text = expect_error(inst, m, inst.exit_init(), param, value, *fragments)
    assert len(text) < 600, text
    assert inst.reset() == OK
    inst.configure()
    inst.initialize()
    assert inst.do_step(0.0, 1e-3) == OK
    return text


HOSTILE = ("dev_zero", "fifo", "directory", "sparse")


def _hostile_path(kind, tmp):
    if kind == "dev_zero":
        return "/dev/zero", "character device"
    if kind == "fifo":
        p = os.path.join(tmp, "pipe")
        os.mkfifo(p)
        return p, "FIFO"
    if kind == "directory":
        return tmp, "directory"
    p = os.path.join(tmp, "sparse.csv")
    with open(p, "wb") as f:
        f.truncate(CAP + 1)
    return p, f"{CAP + 1} bytes"


@pytest.mark.parametrize("param", ["aero.airfoil_table", "blade.properties"])
@pytest.mark.parametrize("kind", HOSTILE)
def test_a_file_parameter_that_is_not_a_bounded_regular_file_is_refused(lib, tmp_path, param,
                                                                         kind):
    @guarded()
    def run():
        path, why = _hostile_path(kind, str(tmp_path))
        with Instance(lib) as inst:
            refused_at_init(inst, param, path, why)

    run()


def _crafted_state(lib, good, bad):
    """A serialized state of an initialized instance with `aero.airfoil_table = good`, the
    parameter's value replaced by `bad` (same length) and the checksum made valid again. The
    value is the name's first occurrence (the parameters come first); the list of files read,
    which follows, keeps the resolved path and its hash."""
    with Instance(lib) as inst:
        assert inst.set_string("aero.airfoil_table", good) == OK
        inst.initialize()
        blob = bytes(_serialized(inst))
    payload = blob[16:-8]
    assert struct.pack("<I", len(good)) + good.encode() in payload
    payload = payload.replace(struct.pack("<I", len(good)) + good.encode(),
                              struct.pack("<I", len(bad)) + bad.encode(), 1)
    return blob[:16] + payload + struct.pack("<Q", fnv1a(payload))


def test_a_crafted_fmu_state_naming_dev_zero_is_refused(lib):
    @guarded()
    def run():
        # The table under a name as long as "/dev/zero" (a link inside resources/).
        bad, good = "/dev/zero", "aaa_9.csv"
        link = os.path.join(_resources(lib), good)
        if not os.path.lexists(link):
            os.symlink(AIRFOIL, link)
        blob = _crafted_state(lib, good, bad)
        with Instance(lib, name="restored") as other:
            back = c_void_p()
            m = other.log.mark()
            buf = ctypes.create_string_buffer(blob, len(blob))
            st = lib.fmi2DeSerializeFMUstate(other.c, buf, len(blob), byref(back))
            expect_error(other, m, st, "aero.airfoil_table", bad, "character device")
            assert not back
            other.initialize()
            assert other.do_step(0.0, 1e-3) == OK

    run()


# ---- resource locations ----------------------------------------------------------------------

def _resources(lib):
    return os.path.join(lib.dir, "resources")


def _uris(lib):
    path = urllib.parse.quote(_resources(lib))
    return {
        "lower": "file://" + path,
        "upper": "FILE://" + path,
        "mixed": "File://localhost" + path,
        "host_upper": "file://LOCALHOST" + path,
        "no_authority": "FILE:" + path,
    }


@pytest.mark.parametrize("case", ["lower", "upper", "mixed", "host_upper", "no_authority"])
def test_a_file_uri_in_any_case_finds_the_resources(lib, case):
    @guarded()
    def run():
        with Instance(At(lib, _uris(lib)[case])) as inst:
            assert not [m for m in inst.log.messages if m[1] != OK], inst.log.messages
            assert inst.set_string("blade.properties", BLADE_CSV) == OK
            assert inst.set_string("aero.airfoil_table", AIRFOIL) == OK
            m = inst.log.mark()
            inst.initialize()
            assert not inst.log.errors_since(m)
            assert inst.do_step(0.0, 1e-3) == OK

    run()


def test_a_percent_encoded_resource_location_is_decoded(lib, tmp_path):
    @guarded()
    def run():
        spaced = tmp_path / "with space %" / "resources"
        shutil.copytree(_resources(lib), spaced, symlinks=True)
        uri = "file://" + urllib.parse.quote(str(spaced))
        assert "%20" in uri and "%25" in uri
        with Instance(At(lib, uri)) as inst:
            assert inst.set_string("blade.properties", BLADE_CSV) == OK
            inst.initialize()

    run()


@pytest.mark.parametrize("param", ["blade.properties", "aero.airfoil_table"])
@pytest.mark.parametrize("name", ["../outside.csv", "blades/../../outside.csv", "./../outside.csv"])
def test_a_relative_name_may_not_climb_out_of_resources(lib, param, name):
    @guarded()
    def run():
        # The file exists beside resources/: the escape would have read it.
        src = BLADE_CSV if param == "blade.properties" else AIRFOIL
        shutil.copy(os.path.join(_resources(lib), src), os.path.join(lib.dir, "outside.csv"))
        with Instance(At(lib, _uris(lib)["lower"])) as inst:
            refused_at_init(inst, param, name, "resources/", "'..'")
            # A `..` that stays inside resources/ is fine.
            inside = "blades/../" + src
            assert inst.reset() == OK
            inst.configure()
            assert inst.set_string(param, inside) == OK
            inst.initialize()

    run()


def test_without_a_resource_location_relative_names_are_read_from_the_working_directory(
        lib, tmp_path):
    @guarded()
    def run():
        os.chdir(tmp_path)
        shutil.copy(os.path.join(_resources(lib), BLADE_CSV), tmp_path / "mine.csv")
        with Instance(At(lib, None)) as inst:
            assert inst.set_string("blade.properties", "mine.csv") == OK
            inst.initialize()
        # There is no resources/ to leave: '..' is the working directory's parent.
        os.mkdir(tmp_path / "sub")
        os.chdir(tmp_path / "sub")
        with Instance(At(lib, None)) as inst:
            assert inst.set_string("blade.properties", "../mine.csv") == OK
            inst.initialize()

    run()


# ---- blade-file values through the FMU ---------------------------------------------------------

@pytest.mark.parametrize("line, old, new, fragments", [
    (13, "1 ", "2 ", ("hub_conn = 2", "free-free", "only hub_conn = 1")),
    (11, "0.  ", "90. ", ("precone = 90", "(-90, 90) deg")),
    (7, "57.295780", "1e7", ("rot_rpm = 1e7", "m/s")),
    (12, "0.  ", "30. ", ("bl_thp = 30.", "0.35 rad")),
])
def test_a_bmi_value_is_refused_at_its_line_and_the_instance_recovers(lib, tmp_path, line, old,
                                                                       new, fragments):
    @guarded()
    def run():
        src = os.path.join(_resources(lib), "blades", "pybmodes_03_rotating_uniform_blade")
        for f in os.listdir(src):
            shutil.copy(os.path.join(src, f), tmp_path)
        bmi = tmp_path / "rotating_blade.bmi"
        lines = bmi.read_text().split("\n")
        assert old in lines[line - 1], lines[line - 1]
        lines[line - 1] = lines[line - 1].replace(old, new, 1)
        bmi.write_text("\n".join(lines))
        with Instance(lib) as inst:
            text = refused_at_init(inst, "blade.properties", str(bmi), f"{bmi}:{line}:1",
                                   *fragments)
            assert "rotor.precone =" not in text and "definite" not in text, text

    run()
