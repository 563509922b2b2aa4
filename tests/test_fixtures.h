/* Set-ups shared by several unit tests (the library's objects, unlike test_util.h): include
 * after <cmocka.h>, whose assertions they use. */
#ifndef OCCUSIM_TEST_FIXTURES_H
#define OCCUSIM_TEST_FIXTURES_H

#include "occusim/contact.h"
#include "occusim/scenario.h"

#include <string.h>

/* a contact law loading linearly to 1e5 N per m of width at 0.1 m (1e6 N/m per m), slip
 * velocity 0.1 m/s, no unloading curve, damping or friction (callers add theirs) */
static inline occ_contact_law test_linear_contact_law(void) {
  occ_contact_law law;
  memset(&law, 0, sizeof law);
  law.loading.n = 2;
  law.loading.x[0] = 0, law.loading.y[0] = 0;
  law.loading.x[1] = 0.1, law.loading.y[1] = 1e5;
  law.slip_velocity = 0.1;
  return law;
}

/* the default scenario's model description (occ_scenario_describe), the test failing with the
 * library's message when it cannot be made; the caller frees d */
static inline void test_describe_default(occ_model_desc *d, occ_occupant_info *info) {
  occ_scenario sc;
  occ_scenario_default(&sc);
  occ_error err = {{0}};
  occ_status st = occ_scenario_describe(&sc, d, info, &err);
  if (st != OCC_OK) print_error("%s\n", err.message);
  assert_int_equal(st, OCC_OK);
}

#endif
