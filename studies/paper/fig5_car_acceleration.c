/*
 * fig5_car_acceleration.c: the paper's Fig. 5 (Section 4.2), vertical
 * acceleration of the car body on the magnetic two-beam bridge, the ride
 * comfort measure of the study.
 *
 * Plotted: r_cy''(t) (output car_acc, m/s^2, from the equations of motion,
 *   not by differencing) against x_1(t)/L from 0 to 2, one curve per
 *   H_m = 0, 5, 10, 20, 30; panels (a)-(d): v = 0.1, 0.25, 0.5, 1 v_cr with
 *   v_cr = vcr_R2 = 72.31 m/s, the right beam's second critical speed.
 * Model: ttbi (models/ttbi.lua, see ttbi_study.c): car body, two bogies and
 *   four wheelsets with primary and secondary suspensions, Hertz springs to
 *   a layered track on two 50 m beams whose bending stiffness the field
 *   raises by kappa_m (j pi/L)^2; 56 coordinates, RK4 at dt = 1e-4 s.
 * Table: body_acc_rms = sqrt(1/T int car_acc^2 dt) over the whole crossing
 *   (trapezoidal) and body_acc_max = max_t |car_acc|, beside the paper's.
 *
 * Usage: fig5_car_acceleration [output directory [published CSV]]
 *   (default out/fig5) writes fig5.png, fig5a.csv .. fig5d.csv and
 *   fig5_published.csv, and prints the table.
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig5_car_acceleration", "out/fig5", 5, 1, NULL,
                                      "fig5_published.csv", 0};
  return ttbi_sweep_main(&st, argc, argv);
}
