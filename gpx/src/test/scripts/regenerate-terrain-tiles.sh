#!/usr/bin/env bash
# Regenerates the analytic Terrarium WebP fixtures of the elevation tests
# (gpx/src/test/resources/tiles/terrarium/<surface>/12/<x>/<y>.webp) from the closed-form surfaces
# in io.github.glandais.gpx.testsupport.TerrariumFixtures. Needs cwebp (Debian package `webp`).
# Run from anywhere; TerrariumFixturesTest then checks the files decode to the exact values.
set -euo pipefail
cd "$(dirname "$0")/../../../.."
command -v cwebp >/dev/null || { echo "cwebp not found: apt-get install webp" >&2; exit 1; }
mvn -q -pl gpx test-compile
rm -rf gpx/src/test/resources/tiles/terrarium
java -cp gpx/target/test-classes io.github.glandais.gpx.testsupport.TerrariumFixtures gpx/src/test/resources/tiles/terrarium
