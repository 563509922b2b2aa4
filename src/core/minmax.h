/* fmax and fmin without the library call (gcc calls it at -O2 for the NaN rules, and the
 * belt's and the airbag's steps use them at every step): a NaN argument gives the other one,
 * as fmax and fmin do; signed zeros are not ordered (none of the callers compare them). */
#ifndef OCCUSIM_CORE_MINMAX_H
#define OCCUSIM_CORE_MINMAX_H

#include <math.h>

static inline double occ_max(double a, double b) {
  return isnan(a) ? b : (a > b || isnan(b) ? a : b);
}
static inline double occ_min(double a, double b) {
  return isnan(a) ? b : (a < b || isnan(b) ? a : b);
}

#endif
