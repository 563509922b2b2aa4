/* The outputs of the built occupant (docs/mechanics.md "Speed of the full occupant", session
 * 4): the channels that are components of one instrument share one engine sensor
 * (src/occupant/model_build.c), and occ_mbd_sensors sums the joint reactions of the load
 * cells' subtrees only (src/mechanics/sensors.c). Checked bit for bit on random states of the
 * full occupant in the default interior (contacts attached, a vehicle pulse) against
 * independent evaluations: every channel against a model built with that one sensor alone,
 * and the reactions of every load cell's body against the engine's full sweep
 * (occ_mbd_reactions, every body). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "mechanics/mbd_internal.h"
#include "occusim/model_build.h"
#include "occusim/scenario.h"
#include "test_util.h"
#include "test_fixtures.h"

#include <math.h>
#include <string.h>

/* xorshift64*: a deterministic uniform in [-1, 1) (Vigna, "An experimental exploration of
 * Marsaglia's xorshift generators, scrambled", ACM TOMS 42(4), 2016) */
static double uniform_pm1(uint64_t *x) {
  *x ^= *x >> 12, *x ^= *x << 25, *x ^= *x >> 27;
  uint64_t r = *x * 2685821657736338717ull;
  return (double)(r >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* one model with its event state: contacts attached, a 20 g pulse ramp */
typedef struct run {
  occ_model m;
  occ_mbd_state *s;
  occ_contact_element ce;
} run;

static const double PULSE_T[] = {0.0, 0.1}, PULSE_AX[] = {0.0, -200.0};

static void run_open(run *r, const occ_model_desc *d) {
  occ_error err = {{0}};
  occ_status st = occ_model_build(d, NULL, &r->m, &err);
  if (st != OCC_OK) print_error("%s\n", err.message);
  assert_int_equal(st, OCC_OK);
  occ_mbd_options opt = occ_mbd_options_default();
  r->s = occ_mbd_state_create(r->m.mbd, &opt, &err);
  assert_non_null(r->s);
  assert_int_equal(occ_contact_element_init(&r->ce, &r->m, &err), OCC_OK);
  assert_int_equal(occ_mbd_state_add_force(r->s, &r->ce.base, &err), OCC_OK);
  occ_mbd_pulse_spec ps = {2, PULSE_T, PULSE_AX, NULL};
  assert_int_equal(occ_mbd_state_set_pulse(r->s, &ps, &err), OCC_OK);
}

static void run_close(run *r) {
  occ_contact_element_free(&r->ce);
  occ_mbd_state_free(r->s);
  occ_model_free(&r->m);
}

/* the state of r set to q, qd at time t, then its sensors */
static void sense(run *r, const double *q, const double *qd, double t) {
  int nv = r->m.mbd->nv;
  memcpy(r->s->q, q, (size_t)nv * sizeof *q);
  memcpy(r->s->qd, qd, (size_t)nv * sizeof *qd);
  r->s->time = t;
  occ_error err = {{0}};
  assert_int_equal(occ_mbd_sensors(r->m.mbd, r->s, &err), OCC_OK);
}

static void outputs_equal_independent_evaluations(void **state) {
  (void)state;
  occ_model_desc d;
  occ_occupant_info info;
  test_describe_default(&d, &info);
  size_t ns = d.nsensors;
  assert_true(ns > 20);

  run full;
  run_open(&full, &d);
  const occ_mbd_model *mm = full.m.mbd;
  /* the components share their instrument's engine sensor */
  assert_true(mm->nsensor < (int)ns);
  int nloadcell = 0;
  for (int i = 0; i < mm->nsensor; ++i) nloadcell += mm->sensor_type[i] == OCC_MBD_SENSOR_LOADCELL;
  assert_true(nloadcell >= 5);

  /* one model per channel with that sensor alone (same bodies, joints and contacts) */
  run *single = calloc(ns, sizeof *single);
  assert_non_null(single);
  occ_sensor_desc *all = d.sensors;
  for (size_t i = 0; i < ns; ++i) {
    d.sensors = all + i;
    d.nsensors = 1;
    run_open(&single[i], &d);
    assert_int_equal(single[i].m.mbd->nsensor, 1);
  }
  d.sensors = all;
  d.nsensors = ns;

  int nv = mm->nv, nb = mm->nbody;
  double *q0 = malloc((size_t)nv * sizeof *q0), *q = malloc((size_t)nv * sizeof *q);
  double *qd = malloc((size_t)nv * sizeof *qd), *v = malloc((ns + 1) * sizeof *v);
  double *fj = malloc(3 * (size_t)nb * sizeof *fj), *origin = malloc((ns + 1) * sizeof *origin);
  assert_true(q0 && q && qd && v && fj && origin);
  memcpy(q0, full.s->q, (size_t)nv * sizeof *q0);
  sense(&full, q0, full.s->qd, 0.0);
  occ_model_channels(&full.m, full.s, NULL, origin);

  uint64_t rng = 0x2545f4914f6cdd1dull;
  size_t nonzero = 0;
  for (int n = 0; n < 200; ++n) {
    for (int k = 0; k < nv; ++k) {
      q[k] = q0[k] + 0.05 * uniform_pm1(&rng);
      qd[k] = 3.0 * uniform_pm1(&rng);
    }
    double t = 0.1 * (uniform_pm1(&rng) + 1.0) / 2.0;
    sense(&full, q, qd, t);
    occ_model_channels(&full.m, full.s, origin, v);
    /* the reactions of the bodies the load cells read, against the sweep over every body */
    memcpy(fj, full.s->cfrc_joint, 3 * (size_t)nb * sizeof *fj);
    occ_mbd_reactions(mm, full.s, NULL);
    for (int i = 0; i < mm->nsensor; ++i)
      if (mm->sensor_type[i] == OCC_MBD_SENSOR_LOADCELL) {
        int b = mm->sensor_body[i];
        assert_memory_equal(fj + 3 * b, full.s->cfrc_joint + 3 * b, 3 * sizeof *fj);
        nonzero += fj[3 * b + 2] != 0.0;
      }
    /* every channel against its own model's */
    for (size_t i = 0; i < ns; ++i) {
      sense(&single[i], q, qd, t);
      double vi, oi = origin[i];
      occ_model_channels(&single[i].m, single[i].s, &oi, &vi);
      if (memcmp(&vi, &v[i], sizeof vi) != 0)
        print_error("state %d channel %s: %.17g vs %.17g alone\n", n, all[i].name, v[i], vi);
      assert_memory_equal(&vi, &v[i], sizeof vi);
    }
  }
  assert_true(nonzero > 100); /* the load cells read loads */

  for (size_t i = 0; i < ns; ++i) run_close(&single[i]);
  free(single);
  run_close(&full);
  free(q0), free(q), free(qd), free(v), free(fj), free(origin);
  occ_model_desc_free(&d);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(outputs_equal_independent_evaluations),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
