#!/usr/bin/env python3
"""realism_row.py [--header] NAME < ANALYZE.json: one row of `orogen analyze --json`'s realism measures (issue 28
item 7) for bench/realism_table.sh and docs/make_realism_pictures.sh: cell size, slope IQR, modal slope and the
share within 2.5 deg of it, flats (< 2 deg), walls (> 60 deg), hilltop curvature, Strahler Rb, spectral slope,
grid-aligned share, the 2 km low-pass correlation with the --reference (- without one) and whether theta is
set by a parameter (m/n; - when not, or for a heightmap file, which carries no document)."""
import json
import sys

FMT = "%-33s %6s %7s %6s %6s %7s %7s %6s %6s %6s %6s %6s %5s"
if sys.argv[1:2] == ["--header"]:
    print(FMT % ("map", "dx_m", "iqr_deg", "mode", "mode_sh", "flats%", "walls%", "ht/km", "Rb", "beta", "aligned",
                 "corr", "theta"))
    sys.exit(0)
try:
    j = json.load(sys.stdin)
except ValueError:
    sys.exit("realism_row.py: %s: no JSON from orogen analyze" % sys.argv[1])
r = j["realism"]
f = lambda v, p, k=1: "-" if v is None else p % (v * k)
print(FMT % (sys.argv[1], "%.1f" % j["spacing_m"], f(r["slope_iqr_deg"], "%.1f"), f(r["slope_mode_deg"], "%.1f"),
             f(r["slope_mode_share"], "%.2f"), f(r["flat_share"], "%.2f", 100), f(r["steep_share"], "%.3f", 100),
             f(r["hilltop_curvature_per_km"], "%.2f"), f(r["bifurcation_ratio"], "%.2f"),
             f(r["spectral_slope"], "%.2f"), f(r["grid_alignment_share"], "%.3f"), f(r.get("lowpass_correlation"), "%.3f"),
             "m/n" if r["theta_set_by_parameter"] else "-"))
