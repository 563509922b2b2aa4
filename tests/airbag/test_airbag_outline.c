/* The bag's outline for figures (occ_airbag_outline): the dome's front panel u = 1 - 2q in
 * the bag's own axes, closed by the rear panel, scaled about the rear panel's centre; and the
 * same boundary the bodies meet: a small body just in front of an outline point takes nothing
 * from the bag (occ_airbag_intrusion), one just behind it takes some. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "occusim/airbag.h"
#include "test_util.h"

#include <math.h>

enum { N = 41 };

/* |a - b| <= tol (the values may be zero, so not relative) */
#define assert_near(a, b, tol) assert_true(fabs((a) - (b)) <= (tol))

/* a tilted bag off the origin, one small round body that can enter it */
static occ_airbag_params tilted_bag(void) {
  occ_airbag_params p = occ_airbag_params_default();
  p.inflator_rows = 0;
  p.center[0] = 0.45, p.center[1] = -0.62;
  p.axis_angle = 0.35;
  p.nbodies = 1;
  p.body[0].semi_a = p.body[0].semi_b = 0.004;
  p.body[0].width = 0.05;
  occ_error err = {{0}};
  assert_int_equal(occ_airbag_prepare(&p, &err), OCC_OK);
  return p;
}

/* (x, z) in the bag's normalized axes: u along the depth axis (semi-depths), v across it */
static void uv_of(const occ_airbag_params *p, const double xz[2], double *u, double *v) {
  double dx = xz[0] - p->center[0], dz = xz[1] - p->center[1];
  double c = cos(p->axis_angle), s = sin(p->axis_angle);
  *u = (c * dx - s * dz) / p->semi_depth;
  *v = (s * dx + c * dz) / p->semi_height;
}

static void outline_is_the_dome(void **state) {
  (void)state;
  occ_airbag_params p = tilted_bag();
  double xz[N][2];
  occ_airbag_outline(&p, 1.0, 1.0, N, xz);
  for (int k = 0; k < N; ++k) {
    double u, v;
    uv_of(&p, xz[k], &u, &v);
    assert_true(v >= -1 - 1e-12 && v <= 1 + 1e-12);
    assert_near(u, 1 - 2 * sqrt(fmax(0, 1 - v * v)), 1e-9);
  }
  /* the ends on the rear panel's edges, the middle at the front's apex 2 semi-depths out */
  double u, v;
  uv_of(&p, xz[0], &u, &v);
  assert_near(u, 1, 1e-12);
  assert_near(v, -1, 1e-12);
  uv_of(&p, xz[N - 1], &u, &v);
  assert_near(u, 1, 1e-12);
  assert_near(v, 1, 1e-12);
  uv_of(&p, xz[N / 2], &u, &v);
  assert_near(u, -1, 1e-12);
  assert_near(v, 0, 1e-12);
  /* scaled about the rear panel's centre; a deeper dome keeps its rear panel and height */
  double r[2] = {p.center[0] + p.semi_depth * cos(p.axis_angle),
                 p.center[1] - p.semi_depth * sin(p.axis_angle)};
  double half[N][2], deep[N][2];
  occ_airbag_outline(&p, 0.5, 1.0, N, half);
  occ_airbag_outline(&p, 1.0, 1.5, N, deep);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < 2; ++j) assert_near(half[k][j] - r[j], 0.5 * (xz[k][j] - r[j]), 1e-12);
  for (int k = 0; k < N; ++k) {
    double ud, vd;
    uv_of(&p, xz[k], &u, &v);
    uv_of(&p, deep[k], &ud, &vd);
    assert_near(vd, v, 1e-12);
    assert_near(1 - ud, 1.5 * (1 - u), 1e-12);
  }
}

/* the outline is where the bodies meet the bag: a 4 mm body 6 mm out of a front-panel point
 * (along the outline's outward normal) takes no volume, 6 mm into it some */
static void bodies_meet_the_bag_at_the_outline(void **state) {
  (void)state;
  occ_airbag_params p = tilted_bag();
  double xz[N][2];
  occ_airbag_outline(&p, 1.0, 1.0, N, xz);
  double r[2] = {p.center[0] + p.semi_depth * cos(p.axis_angle),
                 p.center[1] - p.semi_depth * sin(p.axis_angle)};
  double d = 0.006;
  for (int k = 1; k < N - 1; ++k) {
    double tx = xz[k + 1][0] - xz[k - 1][0], tz = xz[k + 1][1] - xz[k - 1][1];
    double len = hypot(tx, tz), nx = tz / len, nz = -tx / len;
    /* outward: the dome is convex and the rear panel's centre lies on it */
    if (nx * (xz[k][0] - r[0]) + nz * (xz[k][1] - r[1]) < 0) nx = -nx, nz = -nz;
    occ_airbag_pose out = {xz[k][0] + d * nx, xz[k][1] + d * nz, 0, 0, 0, 0};
    occ_airbag_pose in = {xz[k][0] - d * nx, xz[k][1] - d * nz, 0, 0, 0, 0};
    if (occ_airbag_intrusion(&p, 0, &out) != 0.0 || !(occ_airbag_intrusion(&p, 0, &in) > 0.0))
      print_error("outline point %d: out %g, in %g m^3\n", k, occ_airbag_intrusion(&p, 0, &out),
                  occ_airbag_intrusion(&p, 0, &in));
    assert_true(occ_airbag_intrusion(&p, 0, &out) == 0.0);
    assert_true(occ_airbag_intrusion(&p, 0, &in) > 0.0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(outline_is_the_dome),
                                     cmocka_unit_test(bodies_meet_the_bag_at_the_outline)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
