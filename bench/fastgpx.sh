#!/usr/bin/env bash
# Times fastgpx 0.8.0 (C++ on pugixml, Python bindings, PyPI, CPython >= 3.12) and our GPXFileReader on
# the same GPX file on this machine, best of 10 loads each, and prints both figures side by side.
#
#   bench/fastgpx.sh [FILE.gpx]      (default: the BWR GPX of ../shared/testdata)
#
# Needs bench/target/benchmarks.jar (mvn -q -Pbench -pl bench -am package -DskipTests) and a CPython
# >= 3.12: python3.12 on the PATH, pyenv's 3.12.x, or uv; fastgpx is installed from PyPI (a binary
# wheel, no compiler) into bench/target/fastgpx-venv once.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
file="${1:-}"
if [[ -z "$file" ]]; then
  for d in "$root/../shared/testdata" "$root/../../shared/testdata" "/work/shared/testdata"; do
    if [[ -f "$d/gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx" ]]; then
      file="$d/gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx"
      break
    fi
  done
fi
[[ -f "$file" ]] || { echo "fastgpx.sh: no GPX file (give one as argument)" >&2; exit 2; }
jar="$here/target/benchmarks.jar"
[[ -f "$jar" ]] || { echo "fastgpx.sh: build $jar first (mvn -q -Pbench -pl bench -am package -DskipTests)" >&2; exit 2; }

venv="$here/target/fastgpx-venv"
if [[ ! -x "$venv/bin/python" ]]; then
  py=""
  for c in python3.13 python3.12; do
    if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import sys; assert sys.version_info >= (3, 12)' 2>/dev/null; then
      py="$(command -v "$c")"; break
    fi
  done
  if [[ -z "$py" ]] && command -v pyenv >/dev/null 2>&1; then
    for v in $(pyenv versions --bare 2>/dev/null | grep -E '^3\.(1[2-9])' | sort -rV); do
      if [[ -x "$(pyenv root)/versions/$v/bin/python" ]]; then py="$(pyenv root)/versions/$v/bin/python"; break; fi
    done
  fi
  if [[ -n "$py" ]]; then
    "$py" -m venv "$venv"
  elif command -v uv >/dev/null 2>&1; then
    uv venv --python 3.12 "$venv"
  else
    echo "fastgpx.sh: no CPython >= 3.12 (python3.12, pyenv or uv) on this machine" >&2; exit 2
  fi
  "$venv/bin/python" -m pip install -q --only-binary :all: fastgpx==0.8.0
fi

"$venv/bin/python" - "$file" <<'PY'
import os, sys, time
import fastgpx
f = sys.argv[1]
n = os.path.getsize(f)
best = float("inf")
for _ in range(10):
    t = time.perf_counter()
    g = fastgpx.load(f)
    best = min(best, time.perf_counter() - t)
pts = sum(len(s.points) for t in g.tracks for s in t.segments)
print(f"fastgpx 0.8.0: {best * 1e3:.1f} ms, {n / best / 1e6:.0f} MB/s, {pts} points (lat,lon,ele,time)")
PY
java -Xmx1g -cp "$jar" io.github.glandais.gpx.bench.ReadTimer "$file" fast
java -Xmx1g -cp "$jar" io.github.glandais.gpx.bench.ReadTimer "$file" full
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
