/* Restraint keys: parsing, ranges, messages; firing times placed after the onset; summary. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "occusim/restraint.h"
#include "test_util.h"

static void keys_and_apply(void **state) {
  (void)state;
  occ_restraint_config c = occ_restraint_config_default();
  occ_error err = {{0}};
  assert_true(occ_restraint_has_key("restraint.vent_cd"));
  assert_false(occ_restraint_has_key("restraint.vent"));
  assert_int_equal(occ_restraint_set(&c, "restraint.load_limit_N", "4381", "--set", &err), OCC_OK);
  assert_int_equal(occ_restraint_set(&c, "restraint.pretensioner_fire_ms", "-1", "--set", &err),
                   OCC_OK);
  assert_int_equal(occ_restraint_set(&c, "restraint.airbag", "off", "--set", &err), OCC_OK);
  assert_false(c.airbag);
  assert_int_equal(occ_restraint_set(&c, "restraint.vent_cd", "abc", "x.yaml:3", &err),
                   OCC_ERR_PARSE);
  assert_non_null(strstr(err.message, "x.yaml:3: key 'restraint.vent_cd'"));
  assert_int_equal(occ_restraint_set(&c, "restraint.vent_cd", "1.5", "--set", &err),
                   OCC_ERR_INVALID);
  assert_int_equal(occ_restraint_set(&c, "restraint.belt", "maybe", "--set", &err), OCC_ERR_PARSE);
  occ_belt_params b;
  memset(&b, 0, sizeof b);
  b.retractor = occ_retractor_params_default();
  occ_airbag_params a = occ_airbag_params_default();
  occ_restraint_apply(&c, 0.2, &b, &a);
  assert_close(b.retractor.load_limit, 4381.0, 1e-15);
  assert_close(b.retractor.pt_fire_time, 0.199, 1e-12); /* relative to the onset */
  assert_close(b.retractor.pt_stroke, 0.120, 1e-12);
  assert_close(a.fire_time, 0.215, 1e-12);
  /* the bulge: off by default (the prepared fixed dome untouched), on with its key */
  occ_airbag_params dome = occ_airbag_params_default();
  assert_true(a.bulge_recovery == dome.bulge_recovery && a.bulge_max == dome.bulge_max);
  assert_int_equal(occ_restraint_set(&c, "restraint.airbag_bulge", "0.5", "--set", &err), OCC_OK);
  assert_int_equal(occ_restraint_set(&c, "restraint.airbag_bulge", "1", "--set", &err),
                   OCC_ERR_INVALID);
  assert_int_equal(occ_restraint_set(&c, "restraint.airbag_bulge_max", "3", "--set", &err), OCC_OK);
  occ_restraint_apply(&c, 0.2, NULL, &a);
  assert_close(a.bulge_recovery, 0.5, 1e-15);
  assert_close(a.bulge_max, 3.0, 1e-15);
  occ_belt_state bs;
  memset(&bs, 0, sizeof bs);
  bs.peak_shoulder = 3500;
  bs.peak_payout = 0.1;
  bs.retractor.pt_pull_in = 0.05;
  bs.active_limit = 1, bs.unconverged = 2, bs.coupled_ok = 30, bs.coupled_failed = 4;
  occ_restraint_summary s = occ_restraint_summarize(&bs, NULL);
  /* the belt solver's counts, as the state has them */
  assert_int_equal(s.belt_active_limit, 1);
  assert_int_equal(s.belt_unconverged, 2);
  assert_int_equal(s.belt_coupled_ok, 30);
  assert_int_equal(s.belt_coupled_failed, 4);
  occ_restraint_summary none = occ_restraint_summarize(NULL, NULL);
  assert_int_equal(none.belt_coupled_ok, 0);
  assert_close(s.belt_payout_mm, 100.0, 1e-12);
  assert_close(s.pretensioner_pull_in_mm, 50.0, 1e-12);
  assert_true(s.airbag_pressure_kPa == 0.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(keys_and_apply)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
