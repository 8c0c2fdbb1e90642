#!/usr/bin/env python3
"""Travel distance reference: gpxpy's length_2d() of every GPX of the corpus.

Usage: pip install gpxpy==1.6.2; python3 bench/gpxpy/length2d.py ../shared/testdata > \
    gpx/src/test/resources/io/github/glandais/gpx/data/gpxpy-length2d.tsv

One row per GPX file that gpxpy reads: the path relative to the corpus, the number of tracks, the
number of track segments, and the sum of the tracks' length_2d() in metres (gpxpy sums inside
segments: the jump between two segments is not length). Routes are left out (gpxpy's length_2d()
of a GPX is its tracks'). gpxpy measures on a sphere of radius 6 378 137 m, as we do, but with an
equirectangular formula for short legs: up to 2.4 % (0.04 m) apart from ours on the corpus tracks
shorter than 100 m, at most 0.015 % on the longer ones (bench/gpxpy/compare.py prints the table).
GpxTravelDistanceCorpusTest asserts our travel distance within 1 % of these numbers.
"""
import os
import sys

import gpxpy

root = sys.argv[1]
print("# file\ttracks\tsegments\tlength2dM (gpxpy %s)" % gpxpy.__version__)
for dirpath, _, names in sorted(os.walk(os.path.join(root, "gpx"))):
    for name in sorted(names):
        if not name.endswith(".gpx"):
            continue
        full = os.path.join(dirpath, name)
        rel = os.path.relpath(full, root)
        try:
            with open(full, "rb") as f:
                g = gpxpy.parse(f)
        except Exception as e:  # gpxpy refuses it: no reference
            print("# %s: gpxpy: %s" % (rel, str(e).splitlines()[0][:80]), file=sys.stderr)
            continue
        if not g.tracks:
            continue
        segments = sum(len(t.segments) for t in g.tracks)
        length = sum(t.length_2d() for t in g.tracks)
        print("%s\t%d\t%d\t%.3f" % (rel, len(g.tracks), segments, length))
