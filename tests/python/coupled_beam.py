"""A second method for real blades: the free vibration of a rotating, twisted, non-uniform
blade as BModes v3.00 poses it (the functional of docs/structure-formulation.md, "The
functional"), by finite elements written here with numpy/scipy. Shares no code with
src/structure/ and reads the BModes input files itself.

Fields u (axial), v (lag), w (flap), phi (elastic twist); x from the root of the flexible blade,
r = r0 + x; theta = bl_thp + str_tw; chord axis c = (cos theta, sin theta), normal
n = (-sin theta, cos theta) in the (v, w) plane; kappa = (v'', w''):

    T = 1/2 int [m (u_t^2 + v_t^2 + w_t^2) + 2 m e_g phi_t (cos theta w_t - sin theta v_t)
                 + (I_f + I_e) phi_t^2] + T_tip
    U = 1/2 int [EA u'^2 - 2 EA e_T u' (c.kappa) + EI_e (c.kappa)^2 + EI_f (n.kappa)^2
                 + GJ phi'^2 + T(x) (v'^2 + w'^2) - Omega^2 m v^2
                 + 2 Omega^2 m e_g (sin theta v phi + r (cos theta w' - sin theta v') phi)
                 + Omega^2 (I_e - I_f) cos 2 theta phi^2]
    T(x) = Omega^2 int_x^L m (r0 + xi) dxi

with e_T = tc_offst - sc_offst and I_f, I_e the table's inertias turned by
str_tw - tw_iner (product dropped). `axial=False` condenses u out instead (u' = e_T c.kappa,
EI_e -> EI_e - EA e_T^2), the model's documented departure (docs/model.md section 6).

The element is BModes' (Struct.f90, nedof = 15): u on cubic Lagrange (4 equally spaced nodes),
v and w on Hermite cubics, phi on quadratic Lagrange; 6-point Gauss; clamped root. Two ways of
sampling the table:
* "midpoint", BModes' own: per element the properties at its midpoint (the inertias as
  m k^2 of the interpolated k^2 = I/m), the twist at every Gauss point, the tension summed from
  the tip with each element's midpoint mass (exact for piecewise-constant m). On the .bmi's
  el_loc mesh this is BModes' discrete problem.
* "exact": every property linear between the table's stations, evaluated at the Gauss points
  of elements that have a node at every station; the tension integrated exactly for the
  piecewise-linear mass. Refining the mesh converges to the continuous problem.

Ours (BModes has neither): precone and the tip mass in the tension are left out, so only blades
without precone match the model's default physics; `tip_in_tension` adds M Omega^2 (r0 + L).
"""
import math
import pathlib

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

GAUSS = np.polynomial.legendre.leggauss(6)
COLUMNS = ["sec_loc", "str_tw", "tw_iner", "mass_den", "flp_iner", "edge_iner", "flp_stff",
           "edge_stff", "tor_stff", "axial_stff", "cg_offst", "sc_offst", "tc_offst"]


def read_bmi(path):
    """The scalars, the tip mass, the element boundaries and the section table of a BModes
    v3.00 main input file (.bmi) and its section file. The `cm_axial` line is returned as
    `cm_axial` (BModes v3.00 itself reads it over `cm_loc`)."""
    path = pathlib.Path(path)
    lines = path.read_text().splitlines()
    value = {}
    alias = {"romg": "rot_rpm", "romg_mult": "rpm_mult"}  # the two spellings of v3.00 files
    for ln in lines:
        parts = ln.split()
        if len(parts) >= 2:
            parts[1] = alias.get(parts[1].rstrip(":"), parts[1])
        if len(parts) >= 2 and parts[1].rstrip(":") in (
                "rot_rpm", "rpm_mult", "radius", "hub_rad", "precone", "bl_thp", "tip_mass",
                "cm_loc", "cm_axial", "ixx_tip", "iyy_tip", "izz_tip", "nselt",
                "sec_mass_mult", "flp_iner_mult", "lag_iner_mult", "flp_stff_mult",
                "edge_stff_mult", "tor_stff_mult", "axial_stff_mult", "cg_offst_mult",
                "sc_offst_mult", "tc_offst_mult"):
            value[parts[1].rstrip(":")] = float(parts[0])
        if len(parts) >= 2 and parts[1] == "sec_props_file":
            sec_file = parts[0].strip("'\"")
    at = next(i for i, ln in enumerate(lines) if ln.lstrip().startswith("Distance of element"))
    el_loc = [float(t) for t in lines[at + 1].split()]
    assert len(el_loc) == int(value["nselt"]) + 1
    rows = []
    sec_lines = (path.parent / sec_file).read_text().splitlines()
    n_secs = int(sec_lines[1].split()[0])
    start = next(i for i, ln in enumerate(sec_lines) if ln.split()[:1] == ["sec_loc"]) + 2
    for ln in sec_lines[start:start + n_secs]:
        rows.append([float(t) for t in ln.split()[:13]])
    table = {c: np.array([r[i] for r in rows]) for i, c in enumerate(COLUMNS)}
    for col, mult in [("mass_den", "sec_mass_mult"), ("flp_stff", "flp_stff_mult"),
                      ("edge_stff", "edge_stff_mult"), ("tor_stff", "tor_stff_mult"),
                      ("axial_stff", "axial_stff_mult"), ("cg_offst", "cg_offst_mult"),
                      ("sc_offst", "sc_offst_mult"), ("tc_offst", "tc_offst_mult")]:
        assert value[mult] == 1.0, mult  # the files here are unscaled
    assert value["flp_iner_mult"] == 1.0 and value["lag_iner_mult"] == 1.0
    value["el_loc"] = el_loc
    value["table"] = table
    return value


class Section:
    """Properties at span fractions s (arrays), interpolated linearly between stations."""

    def __init__(self, table):
        self.t = table

    def __call__(self, s, name):
        return np.interp(s, self.t["sec_loc"], self.t[name])

    def props(self, s, at_midpoint=None):
        """The properties the functional needs at span fractions s: all linear in s, or
        (BModes' midpoint rule) at the span fraction at_midpoint except the twists."""
        p = s if at_midpoint is None else np.full_like(s, at_midpoint)
        out = {k: self(p, c) for k, c in [("m", "mass_den"), ("EI_f", "flp_stff"),
                                           ("EI_e", "edge_stff"), ("GJ", "tor_stff"),
                                           ("EA", "axial_stff"), ("e_g", "cg_offst")]}
        out["e_T"] = self(p, "tc_offst") - self(p, "sc_offst")
        if at_midpoint is None:
            i_flap, i_edge = self(p, "flp_iner"), self(p, "edge_iner")
        else:
            ratio = lambda c: np.interp(p, self.t["sec_loc"], self.t[c] / self.t["mass_den"])
            i_flap, i_edge = out["m"] * ratio("flp_iner"), out["m"] * ratio("edge_iner")
        tw = np.radians(self(s, "str_tw"))
        c2d = np.cos(2 * (tw - np.radians(self(s, "tw_iner"))))
        mean, half = (i_edge + i_flap) / 2, (i_edge - i_flap) / 2
        out["I_f"], out["I_e"], out["twist"] = mean - half * c2d, mean + half * c2d, tw
        return out


def shapes(s, h):
    """Shape functions at local s in [0, 1] of an element of length h: Hermite (value, d/dx,
    d2/dx2), cubic Lagrange for u (value, d/dx), quadratic Lagrange for phi (value, d/dx)."""
    herm = np.array([1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3,
                     h * (s**3 - s**2)])
    dherm = np.array([6 * s**2 - 6 * s, h * (1 - 4 * s + 3 * s**2), 6 * s - 6 * s**2,
                      h * (3 * s**2 - 2 * s)]) / h
    ddherm = np.array([12 * s - 6, h * (6 * s - 4), 6 - 12 * s, h * (6 * s - 2)]) / h**2

    def lagrange(nodes):
        n = len(nodes)
        val, der = np.zeros(n), np.zeros(n)
        for i in range(n):
            others = [nodes[j] for j in range(n) if j != i]
            den = np.prod([nodes[i] - o for o in others])
            val[i] = np.prod([s - o for o in others]) / den
            der[i] = sum(np.prod([s - o for o in others if o != q]) for q in others) / den / h
        return val, der

    return (herm, dherm, ddherm), lagrange([0, 1 / 3, 2 / 3, 1]), lagrange([0, 0.5, 1])


def frequencies(bmi, boundaries=None, sampling="exact", axial=True, modes=10, omega=None,
                tip_offset=None, tip_in_tension=False):
    """The lowest `modes` natural frequencies (Hz) of the blade of `bmi` (read_bmi's dict),
    ascending. boundaries: element boundaries as span fractions (default the .bmi's el_loc);
    omega: rotor speed in rad/s (default the file's); tip_offset: the tip mass' chordwise
    offset c (default the cm_axial line, as BModes v3.00 reads it)."""
    assert bmi["precone"] == 0.0, "precone is not in this functional"
    b = np.array(bmi["el_loc"] if boundaries is None else boundaries, dtype=float)
    r0, L = bmi["hub_rad"], bmi["radius"] - bmi["hub_rad"]
    om = bmi["rot_rpm"] * bmi["rpm_mult"] * math.pi / 30 if omega is None else omega
    pitch = math.radians(bmi["bl_thp"])
    sec = Section(bmi["table"])
    n_el = len(b) - 1
    # Global numbering: node k has (u, v, v', w, w', phi) at 6k..6k+5; element e's interior
    # dofs (u at 1/3, 2/3; phi at 1/2) follow all nodes. Element order: u(4) v(4) w(4) phi(3).
    interior = 6 * (n_el + 1)
    size = interior + 3 * n_el

    def dofs(e):
        a, c, i = 6 * e, 6 * (e + 1), interior + 3 * e
        return np.array([a, i, i + 1, c, a + 1, a + 2, c + 1, c + 2, a + 3, a + 4, c + 3, c + 4,
                         a + 5, i + 2, c + 5])

    # Tension at the right end of every element, summed from the tip.
    stations = bmi["table"]["sec_loc"]
    t_end = np.zeros(n_el + 1)
    if tip_in_tension:
        t_end[n_el] = bmi["tip_mass"] * om**2 * (r0 + L)
    for e in range(n_el - 1, -1, -1):
        if sampling == "midpoint":
            m_mid = sec(np.array([(b[e] + b[e + 1]) / 2]), "mass_den")[0]
            piece = 0.5 * m_mid * ((r0 + b[e + 1] * L) ** 2 - (r0 + b[e] * L) ** 2)
        else:
            inside = stations[(stations > b[e]) & (stations < b[e + 1])]
            assert inside.size == 0, "exact sampling needs a node at every station"
            g, gw = np.polynomial.legendre.leggauss(3)  # m (r0 + x) is quadratic: exact
            xs = b[e] + (b[e + 1] - b[e]) * (g + 1) / 2
            piece = np.sum(gw / 2 * sec(xs, "mass_den") * (r0 + xs * L)) * (b[e + 1] - b[e]) * L
        t_end[e] = t_end[e + 1] + om**2 * piece

    rows, cols, kv, mv = [], [], [], []
    for e in range(n_el):
        h = (b[e + 1] - b[e]) * L
        s = (GAUSS[0] + 1) / 2
        span = b[e] + s * (b[e + 1] - b[e])
        p = sec.props(span, (b[e] + b[e + 1]) / 2 if sampling == "midpoint" else None)
        x = span * L
        if sampling == "midpoint":
            tension = t_end[e + 1] + 0.5 * om**2 * p["m"] * ((r0 + b[e + 1] * L) ** 2
                                                            - (r0 + x) ** 2)
        else:
            g, gw = np.polynomial.legendre.leggauss(3)
            tension = np.empty_like(x)
            for q in range(len(x)):
                xs = span[q] + (b[e + 1] - span[q]) * (g + 1) / 2
                tension[q] = t_end[e + 1] + om**2 * np.sum(
                    gw / 2 * sec(xs, "mass_den") * (r0 + xs * L)) * (b[e + 1] - span[q]) * L
        ke, me = np.zeros((15, 15)), np.zeros((15, 15))
        for q in range(len(s)):
            (hv, hd, hdd), (lu, ldu), (lp, ldp) = shapes(s[q], h)
            z4, z3 = np.zeros(4), np.zeros(3)
            U, dU = np.r_[lu, z4, z4, z3], np.r_[ldu, z4, z4, z3]
            V, dV, ddV = (np.r_[z4, f, z4, z3] for f in (hv, hd, hdd))
            W, dW, ddW = (np.r_[z4, z4, f, z3] for f in (hv, hd, hdd))
            P, dP = np.r_[z4, z4, z4, lp], np.r_[z4, z4, z4, ldp]
            th = pitch + p["twist"][q]
            sn, cs = math.sin(th), math.cos(th)
            ck, nk = cs * ddV + sn * ddW, -sn * ddV + cs * ddW
            m, eg, et, ea = p["m"][q], p["e_g"][q], p["e_T"][q], p["EA"][q]
            i_f, i_e, r = p["I_f"][q], p["I_e"][q], r0 + x[q]
            o = np.outer
            sym = lambda a, c: o(a, c) + o(c, a)
            ei_e = p["EI_e"][q] if axial else p["EI_e"][q] - ea * et**2
            k = (ei_e * o(ck, ck) + p["EI_f"][q] * o(nk, nk) + p["GJ"][q] * o(dP, dP)
                 + tension[q] * (o(dV, dV) + o(dW, dW)) - om**2 * m * o(V, V)
                 + om**2 * m * eg * (sn * sym(V, P) + r * cs * sym(dW, P) - r * sn * sym(dV, P))
                 + om**2 * (i_e - i_f) * math.cos(2 * th) * o(P, P))
            mm = (m * (o(V, V) + o(W, W)) + m * eg * (cs * sym(W, P) - sn * sym(V, P))
                  + (i_f + i_e) * o(P, P))
            if axial:
                k += ea * o(dU, dU) - ea * et * sym(dU, ck)
                mm += m * o(U, U)
            w = GAUSS[1][q] / 2 * h
            ke += w * k
            me += w * mm
        d = dofs(e)
        rows.append(np.repeat(d, 15))
        cols.append(np.tile(d, 15))
        kv.append(ke.ravel())
        mv.append(me.ravel())
    K = scipy.sparse.coo_matrix((np.concatenate(kv), (np.concatenate(rows),
                                                       np.concatenate(cols))), (size, size))
    M = scipy.sparse.coo_matrix((np.concatenate(mv), (np.concatenate(rows),
                                                       np.concatenate(cols))), (size, size))
    M = M.tolil()
    tip = 6 * n_el
    mt = bmi["tip_mass"]
    if mt:
        c = bmi["cm_axial"] if tip_offset is None else tip_offset
        # T_tip (a = 0): 1/2 M (u_t^2 + v_t^2 + w_t^2) + M c (w_t phi_t - u_t v'_t)
        #   + 1/2 (I_lag + M c^2) v'_t^2 + 1/2 I_flap w'_t^2 + 1/2 (I_tor + M c^2) phi_t^2
        u_, v_, v1, w_, w1, ph = range(tip, tip + 6)
        for i in (u_, v_, w_):
            M[i, i] += mt
        M[w_, ph] += mt * c
        M[ph, w_] += mt * c
        M[u_, v1] -= mt * c
        M[v1, u_] -= mt * c
        M[v1, v1] += bmi["ixx_tip"] + mt * c**2
        M[w1, w1] += bmi["iyy_tip"]
        M[ph, ph] += bmi["izz_tip"] + mt * c**2
    keep = np.arange(6, size)  # clamped root: u, v, v', w, w', phi of node 0
    if not axial:
        axial_dofs = set(range(0, interior, 6)) | {interior + 3 * e + j for e in range(n_el)
                                                   for j in (0, 1)}
        keep = np.array([i for i in keep if i not in axial_dofs])
    K = K.tocsc()[keep][:, keep]
    M = M.tocsc()[keep][:, keep]
    # Shift-invert about 0 factors K, not M: the axial modes put omega^2 over ~10 decades.
    lam = scipy.sparse.linalg.eigsh(K, k=modes, M=M, sigma=0.0, which="LM", tol=0,
                                    return_eigenvectors=False)
    return np.sqrt(np.sort(lam)) / (2 * math.pi)


def refined(bmi, per_interval):
    """Element boundaries with a node at every station, each station interval cut into
    `per_interval` equal elements (every element's properties linear)."""
    s = bmi["table"]["sec_loc"]
    return np.concatenate([np.linspace(a, c, per_interval + 1)[:-1] for a, c in zip(s, s[1:])]
                          + [[s[-1]]])
