/* The arithmetic floor of RotorBlade's FORWARD-FLIGHT step (aero.model = blade_element, the
 * paper's blade at mu = 0.2 with cyclic, 10 modes, 40 elements = 120 aerodynamic stations):
 * the blade-element arithmetic of one 1 ms communication step and of the hub outputs read
 * after it, written by hand as tight as it goes, with nothing else (no FMI, no checks, no
 * error control, no state machine). bench/floor.c is the hover step's.
 *
 * What one force evaluation g(t, y) does, per blade (src/flight/response.rs `forces`, the
 * strip loads of src/flight/strip.rs `Strip::loads`, linear lift):
 *   - modal kinematics at the 120 stations: w' = sum_i phi'_wi q_i and w-dot =
 *     sum_i phi_wi q-dot_i (2 x 10 multiply-adds per station);
 *   - the section's velocities U_T = Omega r + V sin psi, U_R = V cos psi,
 *     U_P = v_i(r) + w-dot + w' U_R (v_i = Omega R (nu0 + r/R (nus sin psi + nuc cos psi)) under
 *     Pitt-Peters, Glauert's uniform v_i for one blade), theta = theta0 + theta_1c cos psi +
 *     theta_1s sin psi + theta_tw x/l;
 *   - linear lift with the reverse-flow guard, F_n = k (theta U_T|U_T| - U_P|U_T|), M = arm F_n
 *     (k = rho c a / 2);
 *   - the projection onto the modes f_i = sum_k dx_k (phi_wi F_n + phi_thetai M) (2 x 10
 *     multiply-adds per station), and the lift and its moment sum_k dx F_n, sum_k r dx F_n
 *     (Pitt-Peters' thrust and first-harmonic moments);
 * and, once per evaluation, the inflow states' rates (src/flight/pitt_peters.rs `rate`).
 *
 * The stepper (src/numeric/lawson.rs `Lawson4::step`): Lawson's integrating-factor RK4, the
 * oscillators propagated exactly (E = e^{hA}, E_1/2 = e^{hA/2}, four coefficients per mode and
 * step size), the forcing by RK4, the inflow states by the classical RK4; SUBSTEPS equal
 * sub-steps of 1 ms / SUBSTEPS per communication step, four evaluations each. The forcing acts
 * on the velocities only (K = (0, f)), which the floor uses (E K = (e_12 f, e_22 f)).
 *
 * The outputs after the step (src/flight/response.rs `outputs`, src/model/dynamics.rs): one
 * more evaluation with the span integrals (lift, its moments about the root and the hub,
 * in-plane load with induced and profile drag, torque), the Coriolis load of the
 * foreshortening (w' w-dot' per station, src/flight/gyroscopic.rs `add_station`), the modal
 * accelerations and the root-load functionals per mode, and the root loads turned into the
 * hub frame and summed over the blades: hub.force[1..3], hub.moment[1..3], rotor.shaft_torque.
 *
 * Left out: the terms that vanish identically at this flight condition, which the model
 * evaluates with zeros (hub rates and accelerations, gravity, precone, the lag field: the
 * paper's blade has none, the elastic twist in the angle of attack: off by default, tip
 * loss), the probe stations' angles of attack (aero.alpha, not read), the error control
 * (step doubling: the model's check of its sub-steps, not the arithmetic of the result).
 *
 * Operation count (M = 10 modes, S = 120 stations, B blades, N sub-steps; a multiply-add
 * counted as two operations):
 *   per station and evaluation: kinematics 38 (two sums of 10 products), velocities, inflow
 *     and pitch 7, lift 7 (|U_T|, F_n, dx, the moment arm), projection 40, lift sums 3: 95;
 *   per blade and evaluation: S x 95 + ~20 (azimuth, cyclic pitch, inflow) = 11 420;
 *   per evaluation: B x 11 420 + the Pitt-Peters rates (~40, B > 1);
 *   per sub-step: 4 evaluations + the propagators and the stages (~45 per mode and blade);
 *   per output: B x (S x ~165 (four sums of 10 products, the loads with the in-plane one,
 *     the Coriolis terms, five span sums, the projection) + M x 12 (modal accelerations and
 *     functionals) + ~40 (root loads into the hub frame));
 *   per 1 ms step: ~ B (46 130 N + 20 000): one blade at N = 4, 2.0e5 operations; four
 *     blades at N = 4, 8.1e5 (three quarters of it the 16 evaluations' modal kinematics and
 *     projection).
 * N is the smallest sub-step count whose result stays within 4e-7 of the peak of the floor's
 * own N = 256 (`accuracy` below; bench/flight_floor.py picks it, bench/README.md gives it).
 *
 * The coefficients: the paper's blade's own modes from RotorBlade's C API (bench/flight_floor.py
 * writes them: frequencies, w, w', theta at the 120 stations, rho A, e, I_cg), the defaults of
 * docs/INTERFACE.md for the air and the flight condition (rho 1.225, c 0.27, a 5.7, arm 0.0555,
 * Omega 44.5, R 4.91, hub speed 43.7 m/s: mu = 0.2, theta_1s = -0.04, Glauert's inflow of the
 * gross weight 24525 N on 76 m^2 for one blade); the root-load functionals and the Coriolis
 * tail integrals are quadratures of the shapes with the uniform section, not RotorBlade's
 * (the floor measures the operation count, and its sub-step count needs a realistic forcing).
 *
 *   floor_flight COEFFS BLADES SUBSTEPS STEPS REPEATS  ->  {"ns_per_step_min": ..., ...}
 *   floor_flight COEFFS BLADES accuracy STEPS          ->  the error of SUBSTEPS = 1, 2, 4, 8, 16
 *       against SUBSTEPS = 256 over STEPS steps (after two revolutions of the reference from
 *       the static deflection), relative to the peak: blade 1's root shear, the hub moments.
 *
 * BLADES = 1: Glauert's uniform inflow (what rotor.inflow = auto gives one blade); BLADES > 1:
 * Pitt-Peters' three inflow states in the same stepper (rotor.inflow = pitt_peters).
 *
 * Built by `make bench` with -O3 on the baseline x86-64 set (as bench/floor.c); the same source
 * with -mavx2 -mfma is printed beside it for information. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define M 10
#define S 120
#define MAXB 8
#define OUTS 7

/* One blade's modal state, or a stage's forces, as separate arrays. */
typedef struct {
    double q[MAXB][M], v[MAXB][M];
    double nu[3];
} State;

typedef struct {
    double f[MAXB][M];
    double nu[3];
} Force;

typedef struct {
    int blades, n;
    double h;
    /* Air, rotor, flight condition. */
    double omega, radius, omega_r, speed, k, kd, arm, theta0, th1c, th1s, vi, mu, climb;
    double thrust_unit, tension;
    /* Stations (structure of arrays; the shapes mode-major: shape[i][k]). */
    double x[S], r[S], dx[S], omr[S], tw[S], tail_m[S], tail_mx[S];
    double w[M][S], wx[M][S], th[M][S], tt[M][S];
    /* Root-load functionals per mode: shear, flap moment, centrifugal flap moment, torque,
     * centrifugal torque. */
    double fs[M], fm[M], fmc[M], ft[M], ftc[M], w2[M];
    /* Propagators of the sub-step: E and E_1/2, four coefficients each per mode. */
    double e[4][M], eh[4][M];
    /* The blades' azimuth offsets 2 pi b / B and the rotation by Omega h / 2. */
    double bs[MAXB], bc[MAXB], rot_s, rot_c;
    /* State: the modal coordinates, the inflow, blade 1's azimuth (sin, cos). */
    State y;
    double s0, c0;
} Flight;

/* One force evaluation of every blade at blade 1's azimuth (sp0, cp0), state y. */
static void force(const Flight *F, double sp0, double cp0, const State *y, Force *out) {
    double lift = 0.0, ms = 0.0, mc = 0.0;
    for (int b = 0; b < F->blades; ++b) {
        double sp = sp0 * F->bc[b] + cp0 * F->bs[b], cp = cp0 * F->bc[b] - sp0 * F->bs[b];
        double vt = F->speed * sp, ur = F->speed * cp;
        double theta0 = F->theta0 + F->th1c * cp + F->th1s * sp;
        double vi0 = F->vi + F->omega_r * y->nu[0];
        double vi1 = F->omega * (y->nu[1] * sp + y->nu[2] * cp);
        const double *q = y->q[b], *v = y->v[b];
        double slope[S], wdot[S], gn[S], gm[S];
        for (int k = 0; k < S; ++k) {
            slope[k] = F->wx[0][k] * q[0];
            wdot[k] = F->w[0][k] * v[0];
        }
        for (int i = 1; i < M; ++i) {
            double qi = q[i], vi = v[i];
            for (int k = 0; k < S; ++k) {
                slope[k] += F->wx[i][k] * qi;
                wdot[k] += F->w[i][k] * vi;
            }
        }
        for (int k = 0; k < S; ++k) {
            double ut = F->omr[k] + vt;
            double up = vi0 + vi1 * F->r[k] + wdot[k] + slope[k] * ur;
            double theta = theta0 + F->tw[k];
            double at = fabs(ut);
            double g = F->dx[k] * (F->k * at * (theta * ut - up));
            gn[k] = g;
            gm[k] = F->arm * g;
        }
        double l0 = 0.0, l1 = 0.0, r0 = 0.0, r1 = 0.0;
        for (int k = 0; k < S; k += 2) {
            l0 += gn[k];
            l1 += gn[k + 1];
            r0 += F->r[k] * gn[k];
            r1 += F->r[k + 1] * gn[k + 1];
        }
        double *f = out->f[b];
        for (int i = 0; i < M; ++i) {
            double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
            const double *wi = F->w[i], *ti = F->th[i];
            for (int k = 0; k < S; k += 4) {
                a0 += wi[k] * gn[k] + ti[k] * gm[k];
                a1 += wi[k + 1] * gn[k + 1] + ti[k + 1] * gm[k + 1];
                a2 += wi[k + 2] * gn[k + 2] + ti[k + 2] * gm[k + 2];
                a3 += wi[k + 3] * gn[k + 3] + ti[k + 3] * gm[k + 3];
            }
            f[i] = (a0 + a1) + (a2 + a3);
        }
        double lb = l0 + l1, rb = r0 + r1;
        lift += lb;
        ms += sp * rb;
        mc += cp * rb;
    }
    if (F->blades > 1) {
        /* Pitt-Peters (src/flight/pitt_peters.rs `rate`), dnu/dt = Omega rate. */
        const double pi = 3.14159265358979323846;
        double ct = lift / F->thrust_unit, cs = ms / (F->thrust_unit * F->radius),
               cc = mc / (F->thrust_unit * F->radius);
        double lambda = F->climb + y->nu[0], mu = F->mu;
        double vt = sqrt(mu * mu + lambda * lambda);
        double vm = (mu * mu + lambda * (lambda + y->nu[0])) / vt;
        double x = mu / (vt + fabs(lambda));
        double a = 0.5, bb = 15.0 * pi / 64.0 * x, d = 2.0 * (1.0 - x * x);
        double det = a * d + bb * bb, ls = 2.0 * (1.0 + x * x);
        double li0 = (d * y->nu[0] + bb * y->nu[2]) / det;
        double lic = (-bb * y->nu[0] + a * y->nu[2]) / det;
        double lis = y->nu[1] / ls;
        out->nu[0] = F->omega * (ct - vt * li0) / (8.0 / (3.0 * pi));
        out->nu[1] = F->omega * (cs - vm * lis) / (16.0 / (45.0 * pi));
        out->nu[2] = F->omega * (cc - vm * lic) / (16.0 / (45.0 * pi));
    } else {
        out->nu[0] = out->nu[1] = out->nu[2] = 0.0;
    }
}

/* One Lawson RK4 sub-step of F->h (src/numeric/lawson.rs `Lawson4::step`). */
static void substep(Flight *F) {
    static State s;
    static Force k1, k2, k3, k4;
    State *y = &F->y;
    const double h = F->h, h2 = 0.5 * h, h6 = h / 6.0;
    double sh = F->s0 * F->rot_c + F->c0 * F->rot_s, ch = F->c0 * F->rot_c - F->s0 * F->rot_s;
    double s1 = sh * F->rot_c + ch * F->rot_s, c1 = ch * F->rot_c - sh * F->rot_s;
    const int B = F->blades;
    force(F, F->s0, F->c0, y, &k1);
    /* Stage 2 at E_1/2 (y + h/2 K1). */
    for (int b = 0; b < B; ++b) {
        for (int i = 0; i < M; ++i) {
            double q = y->q[b][i], v = y->v[b][i] + h2 * k1.f[b][i];
            s.q[b][i] = F->eh[0][i] * q + F->eh[1][i] * v;
            s.v[b][i] = F->eh[2][i] * q + F->eh[3][i] * v;
        }
    }
    for (int j = 0; j < 3; ++j) s.nu[j] = y->nu[j] + h2 * k1.nu[j];
    force(F, sh, ch, &s, &k2);
    /* Stage 3 at E_1/2 y + h/2 K2. */
    for (int b = 0; b < B; ++b) {
        for (int i = 0; i < M; ++i) {
            double q = y->q[b][i], v = y->v[b][i];
            s.q[b][i] = F->eh[0][i] * q + F->eh[1][i] * v;
            s.v[b][i] = F->eh[2][i] * q + F->eh[3][i] * v + h2 * k2.f[b][i];
        }
    }
    for (int j = 0; j < 3; ++j) s.nu[j] = y->nu[j] + h2 * k2.nu[j];
    force(F, sh, ch, &s, &k3);
    /* Stage 4 at E y + h E_1/2 K3; E y kept in y's place afterwards. */
    double eq[MAXB][M], ev[MAXB][M];
    for (int b = 0; b < B; ++b) {
        for (int i = 0; i < M; ++i) {
            double q = y->q[b][i], v = y->v[b][i];
            eq[b][i] = F->e[0][i] * q + F->e[1][i] * v;
            ev[b][i] = F->e[2][i] * q + F->e[3][i] * v;
            s.q[b][i] = eq[b][i] + h * F->eh[1][i] * k3.f[b][i];
            s.v[b][i] = ev[b][i] + h * F->eh[3][i] * k3.f[b][i];
        }
    }
    for (int j = 0; j < 3; ++j) s.nu[j] = y->nu[j] + h * k3.nu[j];
    force(F, s1, c1, &s, &k4);
    /* y = E y + h/6 (E K1 + 2 E_1/2 (K2 + K3) + K4). */
    for (int b = 0; b < B; ++b) {
        for (int i = 0; i < M; ++i) {
            double f1 = k1.f[b][i], f23 = k2.f[b][i] + k3.f[b][i];
            y->q[b][i] = eq[b][i] + h6 * (F->e[1][i] * f1 + 2.0 * F->eh[1][i] * f23);
            y->v[b][i] =
                ev[b][i] + h6 * (F->e[3][i] * f1 + 2.0 * F->eh[3][i] * f23 + k4.f[b][i]);
        }
    }
    if (B > 1) {
        for (int j = 0; j < 3; ++j)
            y->nu[j] += h6 * (k1.nu[j] + 2.0 * (k2.nu[j] + k3.nu[j]) + k4.nu[j]);
    }
    F->s0 = s1;
    F->c0 = c1;
}

/* The communication step: N sub-steps. */
static void step(Flight *F) {
    for (int k = 0; k < F->n; ++k) substep(F);
}

/* The hub outputs at the current state: hub.force[1..3], hub.moment[1..3],
 * rotor.shaft_torque; `shear` (if not NULL) gets blade 1's root shear. */
static void outputs(const Flight *F, double *out, double *shear) {
    double hub[6] = {0};
    for (int b = 0; b < F->blades; ++b) {
        double sp = F->s0 * F->bc[b] + F->c0 * F->bs[b],
               cp = F->c0 * F->bc[b] - F->s0 * F->bs[b];
        double vt = F->speed * sp, ur = F->speed * cp;
        double theta0 = F->theta0 + F->th1c * cp + F->th1s * sp;
        double vi0 = F->vi + F->omega_r * F->y.nu[0];
        double vi1 = F->omega * (F->y.nu[1] * sp + F->y.nu[2] * cp);
        const double *q = F->y.q[b], *v = F->y.v[b];
        double slope[S], wdot[S], sdot[S], tail[S], gn[S], gm[S];
        for (int k = 0; k < S; ++k) {
            slope[k] = F->wx[0][k] * q[0];
            wdot[k] = F->w[0][k] * v[0];
            sdot[k] = F->wx[0][k] * v[0];
            tail[k] = F->tt[0][k] * v[0];
        }
        for (int i = 1; i < M; ++i) {
            for (int k = 0; k < S; ++k) {
                slope[k] += F->wx[i][k] * q[i];
                wdot[k] += F->w[i][k] * v[i];
                sdot[k] += F->wx[i][k] * v[i];
                tail[k] += F->tt[i][k] * v[i];
            }
        }
        double lift = 0.0, nmom = 0.0, inpl = 0.0, imom = 0.0, torque = 0.0;
        for (int k = 0; k < S; ++k) {
            double ut = F->omr[k] + vt;
            double up = vi0 + vi1 * F->r[k] + wdot[k] + slope[k] * ur;
            double theta = theta0 + F->tw[k];
            double at = fabs(ut), sg = ut >= 0.0 ? 1.0 : -1.0;
            double fn = F->k * at * (theta * ut - up);
            double ft = -F->k * (theta * up * at - up * up * sg) - F->kd * ut * at;
            double dx = F->dx[k], n = dx * fn, gt = dx * ft;
            gn[k] = n;
            gm[k] = F->arm * n;
            /* The Coriolis load of the foreshortening (g = w' w-dot'), its tail integrals. */
            double g = slope[k] * sdot[k], a = 2.0 * F->omega * tail[k];
            lift += n;
            nmom += F->x[k] * n - slope[k] * a * dx;
            inpl += gt + 2.0 * F->omega * g * F->tail_m[k] * dx;
            imom += F->x[k] * gt + 2.0 * F->omega * g * F->tail_mx[k] * dx;
            torque += gm[k];
        }
        double sh = 0.0, mo = 0.0, mcf = 0.0, to = 0.0, tcf = 0.0;
        for (int i = 0; i < M; ++i) {
            /* The modal force (the projection of `force`) and acceleration. */
            double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
            const double *wi = F->w[i], *ti = F->th[i];
            for (int k = 0; k < S; k += 4) {
                a0 += wi[k] * gn[k] + ti[k] * gm[k];
                a1 += wi[k + 1] * gn[k + 1] + ti[k + 1] * gm[k + 1];
                a2 += wi[k + 2] * gn[k + 2] + ti[k + 2] * gm[k + 2];
                a3 += wi[k + 3] * gn[k + 3] + ti[k + 3] * gm[k + 3];
            }
            double acc = ((a0 + a1) + (a2 + a3)) - F->w2[i] * q[i];
            sh += F->fs[i] * acc;
            mo += F->fm[i] * acc;
            mcf += F->fmc[i] * q[i];
            to += F->ft[i] * acc;
            tcf += F->ftc[i] * q[i];
        }
        double root = lift - sh, flap = nmom - mo - mcf, tq = torque - to + tcf;
        if (b == 0 && shear) *shear = root;
        /* The blade's load on the hub on (e_r, e_t, n), e_r = (-cos, sin, 0),
         * e_t = (sin, cos, 0), n = (0, 0, -1) (hub frame x forward, z down). */
        double fr = F->tension, ft = -inpl, fnn = root;
        double mr = tq, mt = -flap, mn = imom;
        hub[0] += -cp * fr + sp * ft;
        hub[1] += sp * fr + cp * ft;
        hub[2] -= fnn;
        hub[3] += -cp * mr + sp * mt;
        hub[4] += sp * mr + cp * mt;
        hub[5] -= mn;
    }
    for (int j = 0; j < 6; ++j) out[j] = hub[j];
    out[6] = -hub[5];
}

/* e^{tau A} of q'' + w^2 q = 0 (undamped: the model's default modal damping ratio is 0),
 * row-major (src/numeric/lawson.rs `propagator`). */
static void propagator(double w, double tau, double *p) {
    double s = sin(w * tau), c = cos(w * tau);
    p[0] = c;
    p[1] = s / w;
    p[2] = -w * s;
    p[3] = c;
}

static void set_substeps(Flight *F, int n) {
    F->n = n;
    F->h = 1e-3 / n;
    for (int i = 0; i < M; ++i) {
        double p[4], ph[4], w = sqrt(F->w2[i]);
        propagator(w, F->h, p);
        propagator(w, 0.5 * F->h, ph);
        for (int j = 0; j < 4; ++j) {
            F->e[j][i] = p[j];
            F->eh[j][i] = ph[j];
        }
    }
    F->rot_s = sin(0.5 * F->omega * F->h);
    F->rot_c = cos(0.5 * F->omega * F->h);
}

/* Glauert's induced velocity v_i sqrt(V^2 + v_i^2) = v_h^2 in level flight, by Newton from
 * v_h (src/flight/inflow.rs `glauert`). */
static double glauert(double vh, double vx) {
    double v = vh;
    for (int k = 0; k < 100; ++k) {
        double root = sqrt(vx * vx + v * v);
        double next = v - (v * root - vh * vh) / (root + v * v / root);
        if (!(next < v) || next <= 0.0) break;
        v = next;
    }
    return v;
}

static int read_coefficients(const char *path, Flight *F, int blades) {
    FILE *fp = fopen(path, "r");
    if (!fp) {
        fprintf(stderr, "cannot open the coefficients %s\n", path);
        return 0;
    }
    int modes, stations;
    double omega, length, pitch, mass, offset, ip, wfreq[M];
    int ok = fscanf(fp, "%d %d %lf %lf %lf %lf %lf %lf", &modes, &stations, &omega, &length,
                    &pitch, &mass, &offset, &ip) == 8 &&
             modes == M && stations == S;
    for (int i = 0; ok && i < M; ++i) ok = fscanf(fp, "%lf", &wfreq[i]) == 1;
    for (int k = 0; ok && k < S; ++k) {
        ok = fscanf(fp, "%lf %lf", &F->x[k], &F->dx[k]) == 2;
        for (int i = 0; ok && i < M; ++i) ok = fscanf(fp, "%lf", &F->w[i][k]) == 1;
        for (int i = 0; ok && i < M; ++i) ok = fscanf(fp, "%lf", &F->wx[i][k]) == 1;
        for (int i = 0; ok && i < M; ++i) ok = fscanf(fp, "%lf", &F->th[i][k]) == 1;
    }
    fclose(fp);
    if (!ok) {
        fprintf(stderr, "%s: not %d modes at %d stations as floor_flight.c expects\n", path, M,
                S);
        return 0;
    }
    const double pi = 3.14159265358979323846, rho = 1.225, chord = 0.27, a = 5.7;
    F->blades = blades;
    F->omega = omega;
    F->radius = length; /* blade.root_offset = 0 */
    F->omega_r = omega * length;
    F->speed = 43.7;
    F->mu = F->speed / F->omega_r;
    F->climb = 0.0;
    F->k = 0.5 * rho * chord * a;
    F->kd = 0.5 * rho * chord * 0.0; /* aero.drag_coefficient = 0 */
    F->arm = 0.0555;
    F->theta0 = pitch;
    F->th1c = 0.0;
    F->th1s = -0.04;
    F->thrust_unit = rho * pi * length * length * F->omega_r * F->omega_r;
    /* One blade: Glauert's inflow of the gross weight; a rotor: the Pitt-Peters states. */
    F->vi = blades > 1 ? 0.0 : glauert(sqrt(24525.0 / (2.0 * rho * 76.0)), F->speed);
    F->tension = 0.0;
    for (int k = 0; k < S; ++k) {
        F->r[k] = F->x[k];
        F->omr[k] = omega * F->r[k];
        F->tw[k] = 0.0 * F->x[k] / length; /* blade.twist = 0 */
        F->tail_m[k] = mass * (length - F->x[k]);
        F->tail_mx[k] = 0.5 * mass * (length * length - F->x[k] * F->x[k]);
        F->tension += F->dx[k] * mass * omega * omega * F->r[k];
    }
    for (int i = 0; i < M; ++i) {
        F->w2[i] = wfreq[i] * wfreq[i];
        F->fs[i] = F->fm[i] = F->fmc[i] = F->ft[i] = F->ftc[i] = 0.0;
        for (int k = 0; k < S; ++k) {
            double dx = F->dx[k], wv = F->w[i][k], tv = F->th[i][k];
            double pn = mass * (wv - offset * tv);
            F->fs[i] += dx * pn;
            F->fm[i] += dx * F->x[k] * pn;
            /* src/response/functionals.rs `Functionals::of`, the paper's uniform blade (I_cg
             * standing in for the inertia difference of the centrifugal torque). */
            F->fmc[i] += dx * omega * omega * F->r[k] * pn;
            F->ft[i] += dx * ((ip + mass * offset * offset) * tv - mass * offset * wv);
            F->ftc[i] += dx * omega * omega * (mass * offset * F->r[k] * F->wx[i][k] - ip * tv);
            F->tt[i][k] = mass * (length - F->x[k]) * F->wx[i][k];
        }
    }
    for (int b = 0; b < blades; ++b) {
        F->bs[b] = sin(2.0 * pi * b / blades);
        F->bc[b] = cos(2.0 * pi * b / blades);
    }
    memset(&F->y, 0, sizeof F->y);
    F->s0 = 0.0;
    F->c0 = 1.0;
    return 1;
}

/* The static deflection under the loads at psi = 0 (a few fixed-point sweeps q = f(q) / w^2,
 * velocities zero), the inflow states at their steady values for it: a start near the orbit,
 * so the accuracy scan measures the stepping of the flight, not of a start-up transient. */
static void start(Flight *F) {
    static Force f;
    memset(&F->y, 0, sizeof F->y);
    F->s0 = 0.0;
    F->c0 = 1.0;
    for (int it = 0; it < 50; ++it) {
        force(F, F->s0, F->c0, &F->y, &f);
        for (int b = 0; b < F->blades; ++b)
            for (int i = 0; i < M; ++i) F->y.q[b][i] = f.f[b][i] / F->w2[i];
        if (F->blades > 1)
            for (int j = 0; j < 3; ++j) F->y.nu[j] += 0.5 * f.nu[j] / F->omega;
    }
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

#define REF 256
#define SERIES 4 /* blade 1's root shear, hub.moment[1..3] */

/* The series of `steps` steps at `n` sub-steps from the state `at`. */
static void series(Flight *F, const Flight *at, int n, int steps, double *out) {
    *F = *at;
    set_substeps(F, n);
    for (int s = 0; s < steps; ++s) {
        double y[OUTS], shear;
        step(F);
        outputs(F, y, &shear);
        out[SERIES * s] = shear;
        out[SERIES * s + 1] = y[3];
        out[SERIES * s + 2] = y[4];
        out[SERIES * s + 3] = y[5];
    }
}

static int accuracy(Flight *F, int steps) {
    static Flight at, work;
    start(F);
    set_substeps(F, REF);
    /* Two revolutions of the reference: the start's transient in the flap modes decays. */
    int warm = (int)ceil(2.0 * 2.0 * 3.14159265358979323846 / (F->omega * 1e-3));
    for (int s = 0; s < warm; ++s) step(F);
    at = *F;
    double *ref = malloc(sizeof(double) * SERIES * (size_t)steps);
    double *run = malloc(sizeof(double) * SERIES * (size_t)steps);
    if (!ref || !run) return 1;
    series(&work, &at, REF, steps, ref);
    double peak[SERIES] = {0};
    for (int s = 0; s < steps; ++s)
        for (int j = 0; j < SERIES; ++j)
            if (fabs(ref[SERIES * s + j]) > peak[j]) peak[j] = fabs(ref[SERIES * s + j]);
    printf("{\"blades\": %d, \"steps\": %d, \"reference_substeps\": %d, \"peak\": [%.9g, %.9g, "
           "%.9g, %.9g], \"relative_error\": {",
           F->blades, steps, REF, peak[0], peak[1], peak[2], peak[3]);
    const int ns[] = {1, 2, 4, 8, 16};
    for (int c = 0; c < 5; ++c) {
        series(&work, &at, ns[c], steps, run);
        double err[SERIES] = {0};
        for (int s = 0; s < steps; ++s)
            for (int j = 0; j < SERIES; ++j) {
                double d = fabs(run[SERIES * s + j] - ref[SERIES * s + j]) / peak[j];
                if (d > err[j]) err[j] = d;
            }
        printf("%s\"%d\": [%.3e, %.3e, %.3e, %.3e]", c ? ", " : "", ns[c], err[0], err[1],
               err[2], err[3]);
    }
    printf("}}\n");
    free(ref);
    free(run);
    return 0;
}

int main(int argc, char **argv) {
    static Flight F;
    if (argc < 5) {
        fprintf(stderr,
                "usage: %s COEFFS BLADES SUBSTEPS STEPS REPEATS | COEFFS BLADES accuracy STEPS\n",
                argv[0]);
        return 2;
    }
    int blades = atoi(argv[2]);
    if (blades < 1 || blades > MAXB) {
        fprintf(stderr, "BLADES = %s: must be 1 to %d\n", argv[2], MAXB);
        return 2;
    }
    if (!read_coefficients(argv[1], &F, blades)) return 1;
    if (strcmp(argv[3], "accuracy") == 0) {
        int steps = atoi(argv[4]);
        if (steps < 1) {
            fprintf(stderr, "STEPS = %s: must be at least 1\n", argv[4]);
            return 2;
        }
        return accuracy(&F, steps);
    }
    int n = atoi(argv[3]);
    long steps = atol(argv[4]);
    int repeats = argc > 5 ? atoi(argv[5]) : 5;
    if (n < 1 || steps < 1 || repeats < 1 || repeats > 100) {
        fprintf(stderr, "SUBSTEPS = %s, STEPS = %s, REPEATS = %d: SUBSTEPS and STEPS at least 1, "
                "REPEATS 1 to 100\n", argv[3], argv[4], repeats);
        return 2;
    }
    start(&F);
    set_substeps(&F, n);
    void (*volatile do_step)(Flight *) = step;
    void (*volatile get)(const Flight *, double *, double *) = outputs;
    double times[100], sum = 0.0, y[OUTS];
    for (int r = 0; r < repeats; ++r) {
        double t0 = now();
        for (long k = 0; k < steps; ++k) {
            do_step(&F);
            get(&F, y, NULL);
            sum += y[2] + y[3];
        }
        times[r] = (now() - t0) / (double)steps * 1e9;
    }
    qsort(times, (size_t)repeats, sizeof(double), cmp);
    printf("{\"ns_per_step_min\": %.3f, \"ns_per_step\": %.3f, \"steps\": %ld, \"blades\": %d, "
           "\"substeps\": %d, \"checksum\": %.6g}\n",
           times[0], times[repeats / 2], steps, blades, n, sum);
    return 0;
}
