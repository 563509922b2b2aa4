# occusim run writes DIR/animation.json (issue 8): one frame every 2 ms of the event (or every
# output sample when those are coarser), a shape for every body ellipse and every interior
# surface of the model the run used (read back from `occusim model write`), the belt path and
# the airbag, all numbers finite; invariants of the drawing: the retractor and the D-ring are
# fixed to the vehicle, the bag (the dome's section, a polygon) is absent until it fires and
# its back (the rear panel's centre) stays on the hub.
. "$(dirname "$0")/lib.sh"

short="--set simulation.duration_ms=40 --set simulation.settle_ms=100 --set pulse.delta_v_kmh=40"

expect 0 '' -- run --out "$work/r1" $short
expect 0 '' -- model write $short --out "$work/model.yaml"
check "animation.json written" test -s "$work/r1/animation.json"
check "the report holds the animation" grep -q 'id="anim-data"' "$work/r1/report.html"

# check_anim DIR FRAMES INTERVAL_S BELT(0/1) BAG(0/1) [FIRE_S]
check_anim() {
  python3 - "$work/model.yaml" "$@" <<'PY'
import json, math, sys, yaml
model, folder, nframes, dt = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
belt, bag = sys.argv[5] == "1", sys.argv[6] == "1"
fire = float(sys.argv[7]) if len(sys.argv) > 7 else None
m = yaml.safe_load(open(model))
a = json.load(open(folder + "/animation.json"))
bad = []
def need(cond, what):
    if not cond: bad.append(what)
need(a["format"] == "occusim-animation" and a["version"] == 1, "format")
shapes = {s["name"]: (i, s) for i, s in enumerate(a["shapes"])}
need(len(a["frames"]) == nframes, "%d frames, want %d" % (len(a["frames"]), nframes))
for k, f in enumerate(a["frames"]):
    need(abs(f["t"] - k * dt) < 1e-6, "frame %d at %g s, want %g" % (k, f["t"], k * dt))
    need(len(f["g"]) == len(a["shapes"]), "frame %d: one geometry per shape" % k)
    for g in f["g"]:
        need(g is None or all(isinstance(x, (int, float)) and math.isfinite(x) for x in g),
             "frame %d: a number is not finite" % k)
for e in m["ellipses"]:
    i, s = shapes.get(e["name"], (None, None))
    need(s is not None and s["kind"] == "ellipse" and s["layer"] == "occupant", "ellipse " + e["name"])
    if s is None: continue
    ax = sorted(e["semi_axes_m"])
    for f in a["frames"]:
        g = f["g"][i]
        need(g is not None and sorted([abs(g[2]), abs(g[3])]) == [round(x, 5) for x in ax],
             "ellipse %s keeps its semi-axes" % e["name"])
for srf in m["surfaces"]:
    s = shapes.get(srf["name"], (None, None))[1]
    need(s is not None and s["layer"] == "interior", "surface " + srf["name"])
need(("belt" in shapes) == belt, "belt shape present: %s" % belt)
need(("airbag" in shapes) == bag, "airbag shape present: %s" % bag)
if belt:
    i = shapes["belt"][0]
    pts = [f["g"][i] for f in a["frames"]]
    need(all(p is not None and len(p) == 16 for p in pts), "belt: 8 points in every frame")
    # retractor and D-ring are fixed to the vehicle (the first two points)
    need(all(max(abs(p[j] - pts[0][j]) for j in range(4)) < 1e-9 for p in pts), "belt: fixed points move")
if bag:
    i = shapes["airbag"][0]
    backs = []
    for f in a["frames"]:
        g = f["g"][i]
        if fire is not None and f["t"] < fire - 1e-9: need(g is None, "airbag drawn at %g s before it fires" % f["t"])
        if g is None: continue
        # a polygon of the dome's front panel: its first and last points end the rear panel
        need(shapes["airbag"][1]["kind"] == "polygon" and len(g) >= 8 and len(g) % 2 == 0,
             "airbag: a polygon")
        backs.append(((g[0] + g[-2]) / 2, (g[1] + g[-1]) / 2, math.hypot(g[-2] - g[0], g[-1] - g[1])))
    need(len(backs) > 0, "airbag: drawn in some frame")
    need(all(math.hypot(b[0] - backs[0][0], b[1] - backs[0][1]) < 1e-4 for b in backs), "airbag: its back leaves the hub")
    if backs:
        # it grows to its full section once deployed (the rear panel's height: 2 x 0.32 m)
        need(max(b[2] for b in backs) > 0.4, "airbag: never grows")
for b in bad[:8]: print("  " + b)
sys.exit(1 if bad else 0)
PY
}
# 40 ms at 2 ms: 21 frames; the bag fires 15 ms after the onset (the default, onset at 0)
check "frames, shapes, finite, belt and bag" check_anim "$work/r1" 21 0.002 1 1 0.015

# without belt and airbag only the occupant and the interior are drawn
expect 0 '' -- run --out "$work/r2" $short --set restraint.belt=off --set restraint.airbag=off
check "no belt and no bag shapes" check_anim "$work/r2" 21 0.002 0 0

# output sampling coarser than 2 ms: one frame per output sample (40 ms at 5 ms: 9 frames)
expect 0 '' -- run --out "$work/r3" $short --set simulation.output_ms=5
check "frames at the output sampling" check_anim "$work/r3" 9 0.005 1 1
finish
