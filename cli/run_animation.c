/* The run's animation (cli/run_animation.h). The geometry is the library's, as the run's
 * figures draw it (src/occupant/draw.c, src/scenario/restraint_draw.c): body ellipses from
 * occ_model_ellipse_pose, surfaces from occ_model_surface_world at the recorded coordinates,
 * the belt path through its points, the bag's dome section (occ_airbag_outline) scaled to its
 * deployed share (occ_restraint_snapshot). Everything is drawn in the drawing frame: x forward, z up, in
 * metres, fixed to the vehicle. */
#include "run_animation.h"

#include "animation.h"

#include "occusim/airbag.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a plane surface (the floor) is drawn as a segment from 1.3 m behind its point to 0.5 m
 * ahead, as src/occupant/draw.c does */
static const double PLANE_BEHIND = 1.3, PLANE_AHEAD = 0.5; /* m */
static const double SURFACE_WIDTH = 0.015;                 /* m, stroke of a surface segment */
static const double BELT_WIDTH = 0.012;                    /* m, stroke of the belt path */
/* points of the bag's front panel (occ_airbag_outline): 6 degrees of its arc apart */
enum { BAG_POINTS = 31 };

/* numbers rounded to 10 um (and 1e-5 rad): far below what a drawing shows, and the file
 * holds short decimals instead of 17 digits */
static void round_all(double *g, size_t n) {
  for (size_t i = 0; i < n; ++i) g[i] = round(g[i] * 1e5) / 1e5;
}

static bool set_rounded(cli_animation *a, int shape, double *g, size_t n) {
  round_all(g, n);
  return cli_animation_set(a, shape, g, n);
}

occ_status cli_run_animation_write(const occ_restraint_run *rr, const occ_run_result *r,
                                   const occ_scenario *sc, const char *path, occ_error *err) {
  size_t nf = occ_restraint_run_frames(rr);
  if (nf == 0) return occ_fail(err, OCC_ERR_INVALID, "%s: the run recorded no frames", path);
  const occ_model *m = &r->model;
  const occ_model_desc *d = &m->desc;
  occ_mbd_options opt = occ_mbd_options_default();
  occ_mbd_state *s = occ_mbd_state_create(m->mbd, &opt, err);
  if (!s) return OCC_ERR_NOMEM;
  char title[256];
  snprintf(title, sizeof title, "occusim run: %s, %s pulse%s, belt %s, airbag %s", sc->population,
           sc->pulse_type, sc->delta_v_kmh > 0 ? " scaled" : "",
           occ_restraint_run_belt_params(rr) ? "on" : "off",
           occ_restraint_run_airbag_params(rr) ? "on" : "off");
  cli_animation *a = cli_animation_new(title);
  int *ell = calloc(d->nellipses + 1, sizeof *ell), *srf = calloc(d->nsurfaces + 1, sizeof *srf);
  bool ok = a && ell && srf;
  /* shapes: the interior, the occupant, the belt, the bag (drawn by layer) */
  for (size_t i = 0; ok && i < d->nsurfaces; ++i) {
    occ_surface_type t = d->surfaces[i].geom.type;
    srf[i] = cli_animation_shape(a, d->surfaces[i].name,
                                 t == OCC_SURFACE_CIRCLE ? CLI_SHAPE_CIRCLE : CLI_SHAPE_SEGMENT,
                                 CLI_LAYER_INTERIOR, t == OCC_SURFACE_CIRCLE ? 0 : SURFACE_WIDTH);
    ok = srf[i] >= 0;
  }
  for (size_t e = 0; ok && e < d->nellipses; ++e) {
    ell[e] = cli_animation_shape(a, d->ellipses[e].name, CLI_SHAPE_ELLIPSE, CLI_LAYER_OCCUPANT, 0);
    ok = ell[e] >= 0;
  }
  occ_restraint_snapshot sn;
  bool have_belt = occ_restraint_run_frame(rr, 0, &sn) && sn.nbelt >= 2;
  bool have_bag = occ_restraint_run_airbag_params(rr) != NULL;
  int belt = ok && have_belt ? cli_animation_shape(a, "belt", CLI_SHAPE_POLYLINE, CLI_LAYER_BELT,
                                                   BELT_WIDTH) : -1;
  int bag = ok && have_bag ? cli_animation_shape(a, "airbag", CLI_SHAPE_POLYGON, CLI_LAYER_AIRBAG, 0)
                           : -1;
  ok = ok && (!have_belt || belt >= 0) && (!have_bag || bag >= 0);
  for (size_t k = 0; ok && k < nf; ++k) {
    ok = occ_restraint_run_frame(rr, k, &sn) && cli_animation_frame(a, sn.time);
    if (!ok) break;
    memcpy(s->q, sn.q, (size_t)m->mbd->nv * sizeof *s->q);
    occ_mbd_kinematics(m->mbd, s);
    for (size_t i = 0; ok && i < d->nsurfaces; ++i) {
      occ_surface g;
      occ_model_surface_world(m, s, i, &g);
      if (g.type == OCC_SURFACE_CIRCLE) {
        double c[3] = {g.p0[0], g.p0[1], g.r};
        ok = set_rounded(a, srf[i], c, 3);
      } else if (g.type == OCC_SURFACE_SEGMENT) {
        double c[4] = {g.p0[0], g.p0[1], g.p1[0], g.p1[1]};
        ok = set_rounded(a, srf[i], c, 4);
      } else {
        double tx = -g.n[1], ty = g.n[0]; /* along the plane */
        double c[4] = {g.p0[0] + PLANE_BEHIND * tx, g.p0[1] + PLANE_BEHIND * ty,
                       g.p0[0] - PLANE_AHEAD * tx, g.p0[1] - PLANE_AHEAD * ty};
        ok = set_rounded(a, srf[i], c, 4);
      }
    }
    for (size_t e = 0; ok && e < d->nellipses; ++e) {
      occ_ellipse_pose p;
      occ_model_ellipse_pose(m, s, e, &p);
      double c[5] = {p.cx, p.cy, p.a, p.b, p.angle};
      ok = set_rounded(a, ell[e], c, 5);
    }
    if (ok && belt >= 0) ok = set_rounded(a, belt, &sn.belt[0][0], 2 * sn.nbelt);
    if (ok && bag >= 0 && sn.bag_fraction > 0) {
      /* the dome's sagittal section (occ_airbag_outline) scaled by the cube root of the
       * deployed share about the rear panel's centre; the polygon closes it along the rear
       * panel. Before it fires the bag is absent (null). */
      double xz[BAG_POINTS][2];
      occ_airbag_outline(occ_restraint_run_airbag_params(rr), cbrt(sn.bag_fraction), 1.0,
                         BAG_POINTS, xz);
      for (size_t j = 0; j < BAG_POINTS; ++j) xz[j][1] = -xz[j][1]; /* z down to y up */
      ok = set_rounded(a, bag, &xz[0][0], 2 * BAG_POINTS);
    }
  }
  if (ok)
    ok = cli_animation_note(
        a, "The occupant's contact ellipses and the interior's surfaces at the recorded "
           "coordinates; the belt path through its points projected on the side view (the "
           "two lap points coincide); the airbag as the dome's sagittal section (its rear "
           "panel on the hub) scaled by the cube root of its deployed volume share about the "
           "rear panel's centre (the bag model is a "
           "uniform-pressure volume, so the drawn section overlaps the head and chest where "
           "they load it). Time from the start of the event.");
  occ_status st = ok ? cli_animation_write(a, path, err)
                     : occ_fail(err, OCC_ERR_NOMEM, "%s: could not build the animation", path);
  cli_animation_free(a);
  free(ell), free(srf);
  occ_mbd_state_free(s);
  return st;
}
