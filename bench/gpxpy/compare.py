#!/usr/bin/env python3
"""Compares gpx2web's travel distance (info --json, tracks only) with gpxpy's length_2d() table.

Usage: python3 bench/gpxpy/compare.py cli/target/gpx2web.jar ../shared/testdata TABLE.tsv
Prints one row per file: gpxpy metres, ours, the relative difference, and the total gap length.
"""
import json
import os
import subprocess
import sys

jar, root, table = sys.argv[1:4]
rows = [l.rstrip("\n").split("\t") for l in open(table) if not l.startswith("#")]
files = [os.path.join(root, r[0]) for r in rows]
out = subprocess.run(["java", "-jar", jar, "info", "--json"] + files, capture_output=True, text=True).stdout
docs = json.loads(out)
if isinstance(docs, dict):
    docs = [docs]
ours = {}
for d in docs:
    tracks = [p for p in d["paths"] if p["type"] == "TRACK"]
    ours[os.path.relpath(d["file"], root)] = (
        sum(p["distanceM"] or 0 for p in tracks),
        sum((p.get("gaps") or {}).get("totalM", 0) for p in tracks),
    )
worst = 0
print("file\tsegments\tgpxpyM\toursM\tdiff%\tgapsM")
for r in rows:
    ref = float(r[3])
    mine, gaps = ours.get(r[0], (float("nan"), 0))
    diff = (mine - ref) / ref * 100 if ref > 0 else 0.0
    worst = max(worst, abs(diff))
    print("%s\t%s\t%.1f\t%.1f\t%+.3f\t%.1f" % (r[0], r[2], ref, mine, diff, gaps))
print("# worst |diff| %.3f %%" % worst)
