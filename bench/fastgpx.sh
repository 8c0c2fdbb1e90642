#!/usr/bin/env bash
# Times fastgpx 0.8.0 (C++ on pugixml, Python bindings, PyPI, CPython >= 3.12) and our GPXFileReader on
# the same GPX file on this machine, best of 10 loads each, and prints both figures side by side.
#
#   bench/fastgpx.sh [FILE.gpx]      (default: the BWR GPX of ../shared/testdata)
#
# fastgpx alone (best of 10) and our reader with its fast path off first; then FASTGPX_ROUNDS (6)
# interleaved rounds in one JVM warmed up until its JIT is quiet: per round our best of FASTGPX_N (20)
# reads of the file (wall, with that read's CPU time) and from memory (thread CPU time), then one run
# of fastgpx's best of FASTGPX_N loads (wall: perf_counter, CPU: thread_time), one line per round and
# the best of all rounds at the end. On a loaded machine compare the CPU pairs of the same round.
#
# Needs bench/target/benchmarks.jar (mvn -q -Pbench -pl bench -am package -DskipTests) and a CPython
# >= 3.12: python3.12 on the PATH, pyenv's 3.12.x, or uv; fastgpx is installed from PyPI (a binary
# wheel, no compiler) into bench/target/fastgpx-venv once (or FASTGPX_VENV names a venv that has it).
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

venv="${FASTGPX_VENV:-$here/target/fastgpx-venv}"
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

peer="$here/target/fastgpx-peer.py"
cat > "$peer" <<'PY'
# One round of fastgpx 0.8.0 on the file: best wall time (perf_counter) and best thread CPU time
# (thread_time) of N loads each, printed as "wall X ms" and "cpu Y ms" for ReadTimer's rounds.
# Each load's result is kept until the next load has returned (`g = fastgpx.load(f)`, as a caller
# holds its document): a result dropped at once hands its memory back to the system and the next
# load pays ~12 000 page faults (42 instead of 13 ms here), which is not fastgpx's speed.
import os, sys, time
import fastgpx
f, k = sys.argv[1], int(sys.argv[2])
n = os.path.getsize(f)
g = fastgpx.load(f)
wall = cpu = float("inf")
for _ in range(k):
    t = time.perf_counter()
    g = fastgpx.load(f)
    wall = min(wall, time.perf_counter() - t)
for _ in range(k):
    t = time.thread_time()
    g = fastgpx.load(f)
    cpu = min(cpu, time.thread_time() - t)
pts = sum(len(s.points) for t in g.tracks for s in t.segments)
print(f"fastgpx 0.8.0: wall {wall * 1e3:.1f} ms, cpu {cpu * 1e3:.1f} ms, {n / wall / 1e6:.0f} MB/s, {pts} points (lat,lon,ele,time)")
PY
rounds="${FASTGPX_ROUNDS:-6}"
per_round="${FASTGPX_N:-20}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
"$venv/bin/python" "$peer" "$file" 10
java -Xmx1g -cp "$jar" io.github.glandais.gpx.bench.ReadTimer "$file" full
# interleaved rounds in the same minutes: per round the best of $per_round reads each (wall and CPU)
java -Xmx1g -cp "$jar" io.github.glandais.gpx.bench.ReadTimer "$file" fast rounds "$rounds" "$per_round" \
  "$venv/bin/python" "$peer" "$file" "$per_round"
echo "machine: load average $(cut -d' ' -f1-3 /proc/loadavg)"
