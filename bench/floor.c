/* The arithmetic floor of RotorBlade's hover step (issue 14): the same arithmetic the FMU's
 * fmi2DoStep + fmi2GetReal of the outputs performs per 1 ms step at the defaults, written by
 * hand as tight as it goes, with nothing else — no FMI, no checks, no state machine.
 *
 *   - 10 modes, the state as separate q and q-dot arrays (structure of arrays, vectorisable);
 *   - the exact step of the paper response (src/response/mod.rs, Response::step): per mode
 *     and row r, x_r = P_r q + P_{2+r} v + P_{4+r} + sum_k P_{4+2k+r} z_k with the load's
 *     harmonics z = (cos psi, sin psi, cos 2psi, sin 2psi); the state-independent forcing
 *     (the last five terms) summed first;
 *   - the 1/rev carried by a rotation through Omega h, the 2/rev by the double angle;
 *   - the output map, two ways: `dense`, the statement of it (9 outputs, each a
 *     combination of the 20 modal states, the 4 harmonics and a constant: 25 terms, in four
 *     partial sums; 216 multiply-adds), and `sparse`, RotorBlade's own map
 *     (Response::output_values_into: 8 outputs from the 5 harmonic rows, 40 terms, and per
 *     mode the tip's w, θ on q and q̇ and the three root loads on (q, q̇), 10 terms; 140
 *     multiply-adds);
 *   - both called through function pointers, as a host calls the FMU.
 *
 * The coefficients are not RotorBlade's (a damped rotation per mode and small fixed forcing):
 * the floor measures the operation count and its dependencies, not the values.
 *
 *   floor STEPS REPEATS [dense|sparse]  ->  {"ns_per_step_min": ..., "ns_per_step": ..., ...}
 *
 * Left out (RotorBlade computes them for its other outputs each evaluation): the probe
 * stations' angles of attack, the hub-frame loads, the azimuth's wrap, the rotor sums.
 *
 * Built by `make bench` with the flags the Rust release build uses for the FMU (-O3, the
 * baseline x86-64 instruction set: no -march). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define MODES 10
#define OUTS 9
#define TERMS 25
#define SPARSE_OUTS 8

typedef struct {
    double q[MODES], v[MODES];
    double p[14][MODES];
    double map[OUTS][TERMS];
    /* The sparse map: harmonic rows (z0 = 1, z1..z4) x 8 outputs, and per mode the tip's
     * two shape values and the three root loads' (q, q-dot) coefficients. */
    double zrow[5][SPARSE_OUTS];
    double tip[2][MODES], qroot[3][MODES], vroot[3][MODES];
    double s, c, rs, rc;
    double z[4];
} Floor;

static void step(Floor *f) {
    double s = f->s * f->rc + f->c * f->rs;
    double c = f->c * f->rc - f->s * f->rs;
    f->s = s;
    f->c = c;
    double z1 = c, z2 = s, z3 = c * c - s * s, z4 = 2.0 * s * c;
    f->z[0] = z1;
    f->z[1] = z2;
    f->z[2] = z3;
    f->z[3] = z4;
    for (int i = 0; i < MODES; ++i) {
        double f0 = f->p[4][i] + f->p[6][i] * z1 + f->p[8][i] * z2 + f->p[10][i] * z3 +
                    f->p[12][i] * z4;
        double f1 = f->p[5][i] + f->p[7][i] * z1 + f->p[9][i] * z2 + f->p[11][i] * z3 +
                    f->p[13][i] * z4;
        double q = f->q[i], v = f->v[i];
        f->q[i] = f->p[0][i] * q + f->p[2][i] * v + f0;
        f->v[i] = f->p[1][i] * q + f->p[3][i] * v + f1;
    }
}

static void outputs(const Floor *f, double *y) {
    for (int o = 0; o < OUTS; ++o) {
        const double *m = f->map[o];
        double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
        for (int i = 0; i < MODES; i += 2) {
            a += m[i] * f->q[i];
            b += m[i + 1] * f->q[i + 1];
            c += m[MODES + i] * f->v[i];
            d += m[MODES + i + 1] * f->v[i + 1];
        }
        y[o] = (a + b) + (c + d) + m[20] * f->z[0] + m[21] * f->z[1] + m[22] * f->z[2] +
               m[23] * f->z[3] + m[24];
    }
}

static void outputs_sparse(const Floor *f, double *y) {
    const double z[5] = {1.0, f->z[0], f->z[1], f->z[2], f->z[3]};
    for (int o = 0; o < SPARSE_OUTS; ++o) {
        y[o] = 0.0;
    }
    for (int j = 0; j < 5; ++j) {
        for (int o = 0; o < SPARSE_OUTS; ++o) {
            y[o] += z[j] * f->zrow[j][o];
        }
    }
    double tq0 = 0.0, tv0 = 0.0, tq1 = 0.0, tv1 = 0.0, r0 = 0.0, r1 = 0.0, r2 = 0.0;
    for (int i = 0; i < MODES; ++i) {
        double q = f->q[i], v = f->v[i];
        tq0 += f->tip[0][i] * q;
        tv0 += f->tip[0][i] * v;
        tq1 += f->tip[1][i] * q;
        tv1 += f->tip[1][i] * v;
        r0 += f->qroot[0][i] * q + f->vroot[0][i] * v;
        r1 += f->qroot[1][i] * q + f->vroot[1][i] * v;
        r2 += f->qroot[2][i] * q + f->vroot[2][i] * v;
    }
    y[0] += tq0;
    y[1] += tv0;
    y[2] += tq1;
    y[3] += tv1;
    y[4] += r0;
    y[5] += r1;
    y[6] += r2;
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

int main(int argc, char **argv) {
    long steps = argc > 1 ? atol(argv[1]) : 1000000;
    int repeats = argc > 2 ? atoi(argv[2]) : 5;
    int sparse = argc > 3 && argv[3][0] == 's';
    if (steps < 1 || repeats < 1 || repeats > 100) {
        fprintf(stderr, "usage: %s STEPS REPEATS [dense|sparse]\n", argv[0]);
        return 2;
    }
    static Floor f;
    for (int i = 0; i < MODES; ++i) {
        double w = 40.0 + 60.0 * i, h = 1e-3, decay = exp(-0.01 * w * h);
        f.p[0][i] = decay * cos(w * h);
        f.p[1][i] = -decay * w * sin(w * h);
        f.p[2][i] = decay * sin(w * h) / w;
        f.p[3][i] = decay * cos(w * h);
        for (int k = 4; k < 14; ++k) {
            f.p[k][i] = 1e-4 / (1.0 + k + i);
        }
        f.q[i] = 1e-3 / (1.0 + i);
    }
    for (int o = 0; o < OUTS; ++o) {
        for (int t = 0; t < TERMS; ++t) {
            f.map[o][t] = 1.0 / (1.0 + o + t);
        }
    }
    for (int j = 0; j < 5; ++j) {
        for (int o = 0; o < SPARSE_OUTS; ++o) {
            f.zrow[j][o] = 1.0 / (2.0 + j + o);
        }
    }
    for (int i = 0; i < MODES; ++i) {
        for (int k = 0; k < 3; ++k) {
            f.qroot[k][i] = 1.0 / (1.0 + k + i);
            f.vroot[k][i] = 0.5 / (1.0 + k + i);
        }
        f.tip[0][i] = 1.0 / (1.0 + i);
        f.tip[1][i] = 0.1 / (1.0 + i);
    }
    f.s = 0.0;
    f.c = 1.0;
    f.rs = sin(44.5e-3);
    f.rc = cos(44.5e-3);
    void (*volatile do_step)(Floor *) = step;
    void (*volatile get)(const Floor *, double *) = sparse ? outputs_sparse : outputs;
    double times[100], sum = 0.0, y[OUTS];
    for (int r = 0; r < repeats; ++r) {
        double t0 = now();
        for (long k = 0; k < steps; ++k) {
            do_step(&f);
            get(&f, y);
            sum += y[0] + y[6];
        }
        times[r] = (now() - t0) / (double)steps * 1e9;
    }
    qsort(times, (size_t)repeats, sizeof(double), cmp);
    printf("{\"ns_per_step_min\": %.3f, \"ns_per_step\": %.3f, \"steps\": %ld, \"map\": \"%s\", "
           "\"checksum\": %.6g}\n",
           times[0], times[repeats / 2], steps, sparse ? "sparse" : "dense", sum);
    return 0;
}
