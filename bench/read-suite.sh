#!/usr/bin/env bash
# Every figure issue 22's "Done when" needs, from one JMH run: our GPX read of the BWR file against
# the bare scans of the JDK's StAX parser, Aalto and Woodstox, jpx and our full parser; our FIT read
# against the Garmin SDK's bare decode; the whole-corpus read (MB/s and files/s, one and two
# threads). Then the report table (BenchReport) of that run. Extra arguments go to JMH.
#
#   bench/read-suite.sh [JMH options]     (results in bench/results-read.json)
#
# Needs bench/target/benchmarks.jar (mvn -q -Pbench -pl bench -am package -DskipTests) and the
# shared corpus (../shared/testdata, or -Dgpx2web.testdata=DIR in JAVA_OPTS).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
jar="$here/target/benchmarks.jar"
[[ -f "$jar" ]] || { echo "read-suite.sh: build $jar first (mvn -q -Pbench -pl bench -am package -DskipTests)" >&2; exit 2; }
out="${READ_SUITE_JSON:-$here/results-read.json}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%H:%M) UTC"
# shellcheck disable=SC2086
java ${JAVA_OPTS:-} -jar "$jar" \
  'GpxReadBenchmark\.(ours|oursFullParser|jpx|staxScanJdk|staxScanAalto|staxScanWoodstox)$|FitBenchmark\.(readOurs|decodeGarminSdk|decodeGarminSdkNoExpansion)$|CorpusReadBenchmark' \
  -rf json -rff "$out" "$@"
echo "machine: load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%H:%M) UTC"
# shellcheck disable=SC2086
java ${JAVA_OPTS:-} -cp "$jar" io.github.glandais.gpx.bench.BenchReport "$out"
