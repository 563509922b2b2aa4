/* The bag's outline for figures (include/occusim/airbag.h, occ_airbag_outline): read-only,
 * from the same shape the gas and the bodies see. Kept out of airbag.c, which holds the gas
 * and contact model. */
#include "occusim/airbag.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The sagittal mid-plane (Y = 0) of the dome (airbag.h, "Shape"): q = sqrt(1 - v^2), the bag
 * fills u in [1 - 2q, 1]. The front panel is u = 1 - 2 sqrt(1 - v^2), v in [-1, 1], drawn
 * with v = -cos(phi), phi in [0, pi], so sqrt(1 - v^2) = sin(phi) and the points crowd where
 * the panel turns into the rear panel. Around the rear panel's centre R = center + semi_depth
 * e_u (e_u = (cos, -sin) in (x, z), e_v = (sin, cos): the bag's local x and z turned by
 * axis_angle), a front point is R + size (-2 depth_scale semi_depth sin(phi) e_u - semi_height
 * cos(phi) e_v). */
void occ_airbag_outline(const occ_airbag_params *p, double size, double depth_scale, size_t n,
                        double (*xz)[2]) {
  double c = cos(p->axis_angle), s = sin(p->axis_angle);
  double rx = p->center[0] + p->semi_depth * c, rz = p->center[1] - p->semi_depth * s;
  double du = size * 2.0 * depth_scale * p->semi_depth, dv = size * p->semi_height;
  for (size_t k = 0; k < n; ++k) {
    double phi = n > 1 ? M_PI * (double)k / (double)(n - 1) : 0.5 * M_PI;
    double u = -du * sin(phi), v = -dv * cos(phi);
    xz[k][0] = rx + u * c + v * s;
    xz[k][1] = rz - u * s + v * c;
  }
}
