/* The paper's crane in plain C, as a hand-written FMU would have it: position mode (PD
 * drive, force saturation), fixed rope, the 4x4 mass matrix eliminated by hand to the
 * 2x2 system of the carts, straight-line RK4. The floor the Rust crane is measured
 * against (floor/benches/floor.rs); checked against the Rust model in
 * floor/tests/baseline.rs. */
#define _GNU_SOURCE /* sincos */
#include <math.h>
#include "floor.h"

static double clamp(double f, double limit) {
    return f > limit ? limit : (f < -limit ? -limit : f);
}

void floor_crane_rhs(const floor_crane *c, const double s[8], double ds[8]) {
    const double m = c->m, l = c->l, g = c->g;
    double sx, cx, sy, cy;
    sincos(s[2], &sx, &cx);
    sincos(s[3], &sy, &cy);
    const double wx = s[6], wy = s[7];
    const double f_x = clamp(c->k_p_x * (c->x_ref - s[0]) - c->k_d_x * s[4], c->f_max);
    const double f_y = clamp(c->k_p_y * (c->y_ref - s[1]) - c->k_d_y * s[5], c->f_max);
    /* Right-hand sides: cart rows, pendulum rows divided by m l cy and m l. */
    const double r_x = m * l * (sx * cy * (wx * wx + wy * wy) + 2.0 * cx * sy * wx * wy) + f_x;
    const double r_y = m * l * sy * wy * wy + f_y;
    const double p_x = 2.0 * l * sy * wx * wy - g * sx;
    const double p_y = -(l * sy * cy * wx * wx + g * cx * sy);
    /* The carts' 2x2 system after eliminating the pendulum rows. */
    const double s_xx = c->m_x + m - m * (cx * cx + sx * sx * sy * sy);
    const double s_xy = m * sx * sy * cy;
    const double s_yy = c->m_y + m - m * cy * cy;
    const double g_x = r_x - m * (cx * p_x - sx * sy * p_y);
    const double g_y = r_y - m * cy * p_y;
    const double det = s_xx * s_yy - s_xy * s_xy;
    const double a_x = (s_yy * g_x - s_xy * g_y) / det;
    const double a_y = (s_xx * g_y - s_xy * g_x) / det;
    ds[0] = s[4];
    ds[1] = s[5];
    ds[2] = s[6];
    ds[3] = s[7];
    ds[4] = a_x;
    ds[5] = a_y;
    ds[6] = (p_x - cx * a_x) / (l * cy);
    ds[7] = (p_y + sx * sy * a_x - cy * a_y) / l;
}

void floor_crane_step(floor_crane *c, double h) {
    const int n = (int)ceil(h / c->h_int - 1e-9);
    const double dt = h / n;
    double k1[8], k2[8], k3[8], k4[8], x[8];
    for (int i = 0; i < n; i++) {
        floor_crane_rhs(c, c->s, k1);
        for (int j = 0; j < 8; j++) x[j] = c->s[j] + 0.5 * dt * k1[j];
        floor_crane_rhs(c, x, k2);
        for (int j = 0; j < 8; j++) x[j] = c->s[j] + 0.5 * dt * k2[j];
        floor_crane_rhs(c, x, k3);
        for (int j = 0; j < 8; j++) x[j] = c->s[j] + dt * k3[j];
        floor_crane_rhs(c, x, k4);
        for (int j = 0; j < 8; j++)
            c->s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
}
