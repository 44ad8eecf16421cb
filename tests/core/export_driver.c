/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs an exported controller (resetlab_NAME.h/.c) on samples read from standard input and
 * prints what it returns, for the export tests. Compiled with
 *   -DCONTROLLER=NAME -DCONTROLLER_HEADER="\"resetlab_NAME.h\"" -DHAS_RESET=0|1.
 * Input: "open N" then N lines "e x v a" (the error, the reference's position, velocity and
 * acceleration): prints "u reset" per sample, u = step(e) + feedforward(x, v, a).
 * Or "closed N n", the plant x+ = A x + B u, y = C x (A row by row, then B, then C), then N lines
 * "r x v a": prints "y u" per sample, with e = r - y. */
#include <stdio.h>
#include <string.h>

#include CONTROLLER_HEADER

#define JOIN(a, b, c) a##b##c
#define NAMED(a, b, c) JOIN(a, b, c)
#define STATE NAMED(resetlab_, CONTROLLER, _state)
#define INIT NAMED(resetlab_, CONTROLLER, _init)
#define STEP NAMED(resetlab_, CONTROLLER, _step)
#define FEEDFORWARD NAMED(resetlab_, CONTROLLER, _feedforward)

enum { kMaxPlant = 8 };

int main(void)
{
    char mode[16];
    long n = 0, i = 0;
    int p = 0, r = 0, c = 0;
    double a[kMaxPlant][kMaxPlant], b[kMaxPlant], cp[kMaxPlant], x[kMaxPlant], t[kMaxPlant];
    STATE s;
    if (scanf("%15s %ld", mode, &n) != 2) return 2;
    if (strcmp(mode, "closed") == 0) {
        if (scanf("%d", &p) != 1 || p < 1 || p > kMaxPlant) return 2;
        for (r = 0; r < p; ++r)
            for (c = 0; c < p; ++c)
                if (scanf("%lf", &a[r][c]) != 1) return 2;
        for (r = 0; r < p; ++r)
            if (scanf("%lf", &b[r]) != 1) return 2;
        for (r = 0; r < p; ++r)
            if (scanf("%lf", &cp[r]) != 1) return 2;
        for (r = 0; r < p; ++r) x[r] = 0.0;
    }
    INIT(&s);
    for (i = 0; i < n; ++i) {
        double in, pos, vel, acc, y = 0.0, u;
        if (scanf("%lf %lf %lf %lf", &in, &pos, &vel, &acc) != 4) return 2;
        if (p > 0) {
            for (r = 0; r < p; ++r) y += cp[r] * x[r];
            u = STEP(&s, in - y) + FEEDFORWARD(pos, vel, acc);
            /* A x first, then B u: the order in which the simulation sums them */
            for (r = 0; r < p; ++r) {
                t[r] = a[r][0] * x[0];
                for (c = 1; c < p; ++c) t[r] += a[r][c] * x[c];
                t[r] += b[r] * u;
            }
            for (r = 0; r < p; ++r) x[r] = t[r];
            printf("%.17g %.17g\n", y, u);
        } else {
            u = STEP(&s, in) + FEEDFORWARD(pos, vel, acc);
#if HAS_RESET
            printf("%.17g %d\n", u, s.reset_fired);
#else
            printf("%.17g 0\n", u);
#endif
        }
    }
    return 0;
}
