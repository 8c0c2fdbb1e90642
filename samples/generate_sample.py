#!/usr/bin/env python3
"""Generates samples/col-de-l-exemple.gpx, the bundled sample route of the README.

The route is invented (authored for this project, not taken from any dataset): a 42 km loop in
Provence-like terrain with a flat approach, a 9 km climb at about 6.5 % up eight switchbacks
with hairpin bends, a winding descent and a flat return. Elevations are analytic, so the file is
reproducible: run `python3 samples/generate_sample.py` to rewrite it byte for byte.
"""
import math

R = 6378137.0
lat0, lon0 = 44.100000, 5.200000


def step(lat, lon, bearing_deg, dist_m):
    b = math.radians(bearing_deg)
    dlat = dist_m * math.cos(b) / R
    dlon = dist_m * math.sin(b) / (R * math.cos(math.radians(lat)))
    return lat + math.degrees(dlat), lon + math.degrees(dlon)


points = []  # (lat, lon, ele)
lat, lon, ele = lat0, lon0, 310.0


def leg(bearing_start, bearing_end, length_m, grade, spacing=20.0):
    """A leg whose bearing turns linearly from start to end, at a constant grade."""
    global lat, lon, ele
    n = max(1, int(round(length_m / spacing)))
    for i in range(n):
        b = bearing_start + (bearing_end - bearing_start) * (i + 0.5) / n
        lat, lon = step(lat, lon, b, length_m / n)
        ele += grade * length_m / n
        points.append((lat, lon, ele))


points.append((lat, lon, ele))
# flat approach to the east, a gentle bend
leg(90, 70, 5000, 0.002)
leg(70, 20, 1500, 0.01)
# the climb: eight switchbacks with hairpins of ~12 m radius (each hairpin is 38 m of road)
heading = 20
for k in range(8):
    leg(heading, heading, 1050, 0.068)
    turn = 160 if k % 2 == 0 else -160
    leg(heading, heading + turn, 38, 0.05, spacing=4)
    heading += turn
leg(heading, 80, 600, 0.03)
# summit plateau, then a winding descent to the south-east
leg(80, 110, 800, -0.01)
for k in range(6):
    leg(110 + (25 if k % 2 else -25), 110 + (-25 if k % 2 else 25), 1300, -0.058)
# valley road back to the west, then to the start
leg(200, 250, 4000, -0.004)
# close the loop: head straight for the start
while True:
    d = math.hypot((lat0 - lat) * 111320, (lon0 - lon) * 111320 * math.cos(math.radians(lat)))
    if d < 25:
        break
    b = math.degrees(math.atan2((lon0 - lon) * math.cos(math.radians(lat)), lat0 - lat))
    lat, lon = step(lat, lon, b, min(20.0, d))
    ele += (310.0 - ele) * min(20.0, d) / max(d, 1.0)
    points.append((lat, lon, ele))
points.append((lat0, lon0, 310.0))

with open(__file__.replace("generate_sample.py", "col-de-l-exemple.gpx"), "w", encoding="utf-8") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    f.write('<gpx version="1.1" creator="gpx2web samples/generate_sample.py" '
            'xmlns="http://www.topografix.com/GPX/1/1" '
            'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:schemaLocation="http://www.topografix.com/GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd">\n')
    f.write('  <metadata><name>Col de l\'Exemple</name></metadata>\n')
    top = max(range(len(points)), key=lambda i: points[i][2])
    for name, i in (("Départ", 0), ("Col de l'Exemple", top)):
        la, lo, el = points[i]
        f.write(f'  <wpt lat="{la:.7f}" lon="{lo:.7f}"><ele>{el:.1f}</ele><name>{name}</name></wpt>\n')
    f.write("  <trk>\n    <name>Col de l'Exemple</name>\n    <type>cycling</type>\n    <trkseg>\n")
    for la, lo, el in points:
        f.write(f'      <trkpt lat="{la:.7f}" lon="{lo:.7f}"><ele>{el:.1f}</ele></trkpt>\n')
    f.write("    </trkseg>\n  </trk>\n</gpx>\n")
print(len(points), "points")
