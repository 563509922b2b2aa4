/* The simulation evaluation: designs as scenario keys, finite assessed quantities, the
 * WBIM split by region summing to WBIM, a diverged design recorded while the study goes on,
 * and the checks of keys and quantity names. Short runs keep it fast. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "occusim/sim_eval.h"
#include "test_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* a short event: 60 ms after 200 ms of settling */
static void short_scenario(occ_scenario *s) {
  occ_scenario_default(s);
  assert_int_equal(occ_scenario_set(s, "simulation.duration_ms", "60", "test", NULL), OCC_OK);
  assert_int_equal(occ_scenario_set(s, "simulation.settle_ms", "200", "test", NULL), OCC_OK);
}

/* the evaluation of the short scenario (sc) and a problem of one variable, var, with the
 * objective WBIM */
static void short_study(occ_scenario *sc, occ_sim_eval *e, occ_study_problem *p, const char *var,
                        occ_error *err) {
  short_scenario(sc);
  assert_int_equal(occ_sim_eval_init(e, sc, NULL, err), OCC_OK);
  memset(p, 0, sizeof *p);
  assert_int_equal(occ_study_parse_var(p, var, err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(p, "WBIM", err), OCC_OK);
}

static void finite_quantities(void **state) {
  (void)state;
  occ_scenario sc;
  occ_sim_eval e;
  occ_study_problem p;
  occ_error err = {{0}};
  short_study(&sc, &e, &p, "pulse.delta_v_kmh=30:60", &err);
  assert_int_equal(occ_study_parse_objective(&p, "HIC15", &err), OCC_OK);
  assert_int_equal(occ_study_parse_constraint(&p, "max_head_dx_mm<=2000", &err), OCC_OK);
  assert_int_equal(occ_sim_eval_check(&e, &p, &err), OCC_OK);
  double xs[2] = {35, 56};
  double wbim[2];
  for (int i = 0; i < 2; ++i) {
    occ_eval_result r;
    memset(&r, 0, sizeof r);
    assert_int_equal(occ_sim_eval_fn(&p, &xs[i], &r, &e), 0);
    assert_int_equal(r.status, OCC_EVAL_OK);
    assert_true(isfinite(r.objectives[0]) && r.objectives[0] >= 0 && r.objectives[0] <= 1);
    assert_true(isfinite(r.objectives[1]) && r.objectives[1] >= 0);
    assert_true(isfinite(r.constraints[0]) && r.constraints[0] > 0); /* the head moves forward */
    wbim[i] = r.objectives[0];
  }
  /* the harder pulse is no less harmful */
  assert_true(wbim[1] >= wbim[0]);

  /* the region shares sum to WBIM; the named criteria agree with the report */
  const char *keys[1] = {"pulse.delta_v_kmh"};
  occ_sim_outcome o;
  assert_int_equal(occ_sim_eval_design(&e, keys, &xs[1], 1, true, &o, &err), OCC_OK);
  double total = 0, v = 0;
  const char *regions[5] = {"WBIM_head", "WBIM_neck", "WBIM_chest", "WBIM_thigh", "WBIM_leg"};
  for (int r = 0; r < 5; ++r) {
    assert_true(occ_sim_quantity(&o, regions[r], &v));
    assert_true(v >= 0);
    total += v;
  }
  assert_true(occ_sim_quantity(&o, "WBIM", &v));
  assert_close(total, v, 1e-9);
  assert_close(v, wbim[1], 1e-12); /* the same design gives the same answer */
  assert_true(occ_sim_quantity(&o, "femur_kN", &v));
  assert_close(v, o.injury.criteria.value[OCC_CRIT_FEMUR_KN], 1e-15);
  assert_true(o.channels.nrows > 10);
  /* the belt solver's counts: in the outcome's restraint summary and in the evaluation's
   * result (the database's belt_* columns), the same run's */
  assert_true(o.belt_fitted);
  assert_true(o.restraint.belt_coupled_ok > 0);
  assert_int_equal(o.restraint.belt_active_limit, 0);
  assert_true(o.restraint.belt_coupled_ok + o.restraint.belt_coupled_failed >= o.summary.steps);
  {
    occ_eval_result r;
    memset(&r, 0, sizeof r);
    assert_int_equal(occ_sim_eval_fn(&p, &xs[1], &r, &e), 0);
    assert_true(r.has_belt_solver);
    assert_int_equal(r.belt_coupled_ok, o.restraint.belt_coupled_ok);
    assert_int_equal(r.belt_coupled_failed, o.restraint.belt_coupled_failed);
    assert_int_equal(r.belt_unconverged, o.restraint.belt_unconverged);
  }
  assert_false(occ_sim_quantity(&o, "no_such_quantity", &v));
  occ_sim_outcome_free(&o);
  occ_sim_eval_free(&e);
}

static void checks(void **state) {
  (void)state;
  occ_scenario sc;
  occ_sim_eval e;
  occ_study_problem p;
  occ_error err = {{0}};
  short_study(&sc, &e, &p, "pulse.delta_v_kmh=30:300", &err);
  /* the upper bound is out of the key's range */
  assert_int_not_equal(occ_sim_eval_check(&e, &p, &err), OCC_OK);
  assert_non_null(strstr(err.message, "pulse.delta_v_kmh"));
  memset(&p, 0, sizeof p);
  assert_int_equal(occ_study_parse_var(&p, "occupant.no_such_key=0:1", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "WBIM", &err), OCC_OK);
  assert_int_not_equal(occ_sim_eval_check(&e, &p, &err), OCC_OK);
  assert_non_null(strstr(err.message, "occupant.no_such_key"));
  memset(&p, 0, sizeof p);
  assert_int_equal(occ_study_parse_var(&p, "pulse.delta_v_kmh=30:60", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "f", &err), OCC_OK);
  assert_int_not_equal(occ_sim_eval_check(&e, &p, &err), OCC_OK);
  assert_non_null(strstr(err.message, "'f'"));
  assert_true(occ_sim_key_available(&sc, "pulse.delta_v_kmh", "50"));
  assert_false(occ_sim_key_available(&sc, "occupant.no_such_key", "0.5"));
  /* a fixed key is checked at once */
  assert_int_not_equal(occ_sim_eval_fix(&e, "pulse.delta_v_kmh", "-3", &err), OCC_OK);
  assert_int_equal(occ_sim_eval_fix(&e, "pulse.delta_v_kmh", "40", &err), OCC_OK);
  occ_sim_eval_free(&e);
}

/* an absurdly stiff seat (illustrative test interior, as tests/cli/test_run.sh): with a
 * coarse step the run diverges, with a fine one it does not */
static const char STIFF[] =
    "# test interior (illustrative): an absurdly stiff seat, so a coarse step diverges\n"
    "surfaces:\n"
    "  - name: seat_cushion\n"
    "    type: segment\n"
    "    from_m: [-0.32, -0.095]\n"
    "    to_m: [0.22, -0.095]\n"
    "contacts:\n"
    "  - ellipse: pelvis\n"
    "    surface: seat_cushion\n"
    "    loading_m_N_per_m: [[0, 0], [0.001, 1.0e9]]\n";

static void diverged_design(void **state) {
  (void)state;
  occ_scenario sc;
  occ_scenario_default(&sc);
  occ_error err = {{0}};
  const char *interior = test_write_file("sim_eval_stiff.yaml", STIFF);
  assert_int_equal(occ_scenario_set(&sc, "interior.file", interior, "test", &err), OCC_OK);
  assert_int_equal(occ_scenario_set(&sc, "simulation.output_ms", "1", "test", &err), OCC_OK);
  assert_int_equal(occ_scenario_set(&sc, "simulation.duration_ms", "20", "test", &err), OCC_OK);
  assert_int_equal(occ_scenario_set(&sc, "simulation.settle_ms", "0", "test", &err), OCC_OK);
  occ_sim_eval e;
  assert_int_equal(occ_sim_eval_init(&e, &sc, NULL, &err), OCC_OK);
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  assert_int_equal(occ_study_parse_var(&p, "simulation.dt_ms=0.01:1", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "WBIM", &err), OCC_OK);
  assert_int_equal(occ_sim_eval_check(&e, &p, &err), OCC_OK);
  double x = 1;
  occ_eval_result r;
  memset(&r, 0, sizeof r);
  assert_true(occ_sim_eval_fn(&p, &x, &r, &e) > 0);
  assert_int_equal(r.status, OCC_EVAL_DIVERGED);
  assert_non_null(strstr(r.message, "diverged at t ="));

  /* a study over the step records the diverged designs and goes on to its budget */
  const char *db = test_tmp_path("sim_eval_diverged.db");
  unlink(db);
  occ_study_options o;
  memset(&o, 0, sizeof o);
  o.method = OCC_METHOD_SOBOL;
  o.budget = 4;
  o.threads = 2;
  o.db_path = db;
  occ_study_outcome out;
  assert_int_equal(occ_study_run(&p, occ_sim_eval_fn, &e, &o, &out, &err), OCC_OK);
  assert_int_equal(out.n_records, 4);
  size_t diverged = 0, ok = 0;
  for (size_t i = 0; i < out.n_records; ++i) {
    diverged += out.records[i].result.status == OCC_EVAL_DIVERGED;
    ok += out.records[i].result.status == OCC_EVAL_OK;
    if (out.records[i].result.status == OCC_EVAL_DIVERGED)
      assert_non_null(strstr(out.records[i].result.message, "diverged at t ="));
  }
  assert_true(diverged >= 1);
  assert_int_equal(ok + diverged, 4);
  occ_study_outcome_free(&out);
  occ_sim_eval_free(&e);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(finite_quantities), cmocka_unit_test(checks),
                                     cmocka_unit_test(diverged_design)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
