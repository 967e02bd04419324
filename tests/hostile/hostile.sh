#!/usr/bin/env bash
# Hostile input, run as a user or an attacker would give it (issue 11): every case runs
# the real command under a time bound and is judged from outside. A case misbehaves when
# - it ends by a signal (a crash: SIGSEGV, SIGBUS, SIGABRT) or is still running at the
#   bound (a hang),
# - its exit status is not the one expected,
# - it fails (exit 2) without a message on stderr, or leaves files in the output
#   directory or temporary files anywhere in it.
# Usage: tests/hostile/hostile.sh REACHGRASP_BINARY SOURCE_DIR   (prints "misbehaved M of N")
set -uo pipefail

bin=$1
src=$2
scratch=$(mktemp -d)
trap 'chmod -R u+w "$scratch" 2>/dev/null; rm -rf "$scratch"' EXIT
cd "$scratch" || exit 2
ex1a=$src/experiments/paper/ex1a_rectangle_open6.1.ini
ex3=$src/experiments/paper/ex3_sah_rectangle.ini
plugins=$(dirname "$bin")/../lib/reachgrasp/plugins

total=0
keeps=
bad=0
# expect STATUS NAME COMMAND...: runs COMMAND with --out (when given) in a fresh directory.
# STATUS may list alternatives: "0|2". On exit 2 only files matching $keeps (a grep
# pattern, when set) may be left.
expect() {
  local want=$1 name=$2
  shift 2
  total=$((total + 1))
  rm -rf out && mkdir -p work
  local status
  timeout -s KILL 60 "$@" >work/stdout 2>work/stderr
  status=$?
  local why=""
  local wanted=no
  case "|$want|" in *"|$status|"*) wanted=yes ;; esac
  if [ "$status" -eq 137 ]; then why="hung (killed at the 60 s bound)"
  elif [ "$status" -gt 128 ] && [ $wanted = no ]; then why="died by signal $((status - 128))"
  elif [ $wanted = no ]; then why="exit $status, expected $want"
  elif [ "$status" -eq 2 ] && [ ! -s work/stderr ]; then why="exit 2 without a message"
  elif [ "$status" -eq 2 ] && [ -d out ] && [ -n "$(ls -A out | grep -v "^\.reachgrasp\.lock\$${keeps:+\|$keeps}")" ]; then
    why="exit 2 but wrote $(ls -A out | tr '\n' ' ')"
  elif [ -d out ] && ls -A out | grep -q 'reachgrasp-\|\.tmp'; then why="left temporary files"
  fi
  if [ -n "$why" ]; then
    bad=$((bad + 1))
    echo "MISBEHAVED $name: $why"
    head -c 300 work/stderr | sed 's/^/    /'
  fi
}

run() { expect "$1" "$2" "$bin" run "${@:3}"; }

# --- output directories -----------------------------------------------------------------
: > a_file
mkdir -p dir_result/result.json dir_figure/figure.svg
for e in "$ex1a" "$src/experiments/paper/ex1b_rectangle_open2.ini" "$src/experiments/paper/ex2_trapezium_open6.1.ini"; do
  # /sys/kernel: a directory even root cannot write in (EACCES)
  for o in /dev/null a_file a_file/below "$(printf 'n%.0s' {1..300})" dir_result dir_figure /proc/version /sys/kernel; do
    run 2 "out $o for $(basename "$e")" "$e" --out "$o"
  done
done
ln -sf /tmp/reachgrasp_hostile_victim planted 2>/dev/null
mkdir -p planted_out && ln -sf "$scratch/victim" planted_out/.result.json.tmp1 && echo keep > victim
run 0 "planted temporary name" "$ex1a" --out planted_out
[ "$(cat victim)" = keep ] || { bad=$((bad + 1)); echo "MISBEHAVED planted temporary name: the victim was written"; }
cp "$ex1a" ...ini
run 2 "experiment named ...ini" ...ini

# --- input files --------------------------------------------------------------------------
mkfifo fifo.ini
head -c 2000000 /dev/zero | tr '\0' '#' > huge.ini
: > empty.ini
printf '\x00\x01\x02\xff\xfe binary' > binary.ini
printf '[object]\nshape = rectangle\nwidth = 12\nheight = 6\npoints = 200\n[hand]\nplugin = two_finger_opening\nmax_opening = 6.1\n\xff\xfe = 1\n' > bad_utf8.ini
head -c 200000 /dev/zero | tr '\0' 'x' > long_line.ini
mkdir -p folder.ini
for f in /dev/zero fifo.ini huge.ini empty.ini binary.ini bad_utf8.ini long_line.ini folder.ini missing.ini /dev/stdin; do
  run 2 "experiment $f" "$f" --out out
  expect 2 "check $f" "$bin" check "$f" --contacts 1,2
  expect 2 "bench $f" "$bin" bench "$f" --out out
done
printf '[object]\nshape = polygon\nfile = /dev/zero\n[hand]\nplugin = two_finger_opening\n' > object_device.ini
printf '[object]\nshape = polygon\nfile = fifo.ini\n[hand]\nplugin = two_finger_opening\n' > object_fifo.ini
printf '[object]\nshape = polygon\nfile = .\n[hand]\nplugin = two_finger_opening\n' > object_dir.ini
printf '0 0\n1e300 0\n1e300 1e300\n0 1e300\n' > huge_coordinates.txt
printf '0 0\n1e-300 0\n1e-300 1e-300\n0 1e-300\n' > tiny_coordinates.txt
printf '0 0\nnan 0\n1 1\n' > nan_coordinates.txt
for c in huge tiny nan; do
  printf '[object]\nshape = polygon\nfile = %s_coordinates.txt\n[hand]\nplugin = two_finger_opening\n' "$c" > "object_$c.ini"
done
for f in object_device.ini object_fifo.ini object_dir.ini object_huge.ini object_tiny.ini object_nan.ini; do
  run 2 "object data $f" "$f" --out out
done

# Large polygons: a zigzag whose 200 000 edges all overlap in x (the quadratic check
# took hours), the same crossed by its closing edge, and more vertices than allowed.
awk 'BEGIN { for (i = 0; i < 200000; i++) print (i % 2 ? 1000 : 0), i; print -1000, 199999; print -1000, 0 }' > zigzag.txt
awk 'BEGIN { for (i = 0; i < 200000; i++) print (i % 2 ? 1000 : 0), i; print -1000, 199999; print 500, 0.3 }' > zigzag_cross.txt
awk 'BEGIN { for (i = 0; i <= 1000000; i++) printf "%.9f %.9f\n", cos(i * 6.283185307 / 1000001), sin(i * 6.283185307 / 1000001) }' > million.txt
for c in zigzag zigzag_cross million; do
  printf '[object]\nshape = polygon\nfile = %s.txt\n[hand]\nplugin = two_finger_opening\nmax_opening = 3000\n' "$c" > "object_$c.ini"
done
run "0|1" "a 200 000-vertex zigzag polygon" object_zigzag.ini --out out
run 2 "a 200 000-vertex zigzag polygon crossed by its closing edge" object_zigzag_cross.ini --out out
run 2 "a polygon of more than 10^6 vertices" object_million.ini --out out

# --- plugin libraries ---------------------------------------------------------------------
mkdir -p bad_plugins
grid=$plugins/libreachgrasp_sampler_grid.so
size=$(stat -c %s "$grid")
for cut in 0 10 63 64 500 4000 8000 $((size / 2)) $((size - 100)); do
  head -c "$cut" "$grid" > "bad_plugins/libreachgrasp_sampler_cut$cut.so"
  run 2 "sampler library cut at $cut bytes" "$ex1a" --plugin-path bad_plugins --set "sampler.plugin=cut$cut" --out out
done
cp /bin/true bad_plugins/libreachgrasp_sampler_program.so
run 2 "a program as sampler library" "$ex1a" --plugin-path bad_plugins --set sampler.plugin=program --out out
expect 2 "plugins with bad libraries" "$bin" plugins --plugin-path bad_plugins
expect 2 "plugins --plugin-path ''" "$bin" plugins --plugin-path ''
run 2 "run --plugin-path ''" "$ex1a" --plugin-path '' --out out
expect 2 "check --plugin-path ''" "$bin" check "$ex1a" --contacts 33,125 --plugin-path ''

# --- contacts and starts ------------------------------------------------------------------
for c in "33,125," ",33,125" "33,,125" "" "33" "33,125,7" "-1,125" "33,200" "4294967329,1" "x,1" "1.5,2" " , " "33;125"; do
  expect 2 "check --contacts '$c'" "$bin" check "$ex1a" --contacts "$c"
  [ -n "$c" ] && run 2 "start '$c'" "$ex1a" --set "search.start=$c" --out out  # an empty start is random
done

# --- numbers -----------------------------------------------------------------------------
for s in contact.friction=-1 contact.friction=nan contact.friction=inf object.points=2 object.points=-5 \
         object.width=1e300 object.width=1e-300 object.height=1e200 \
         object.points=abc object.width=0 object.width=-1 object.width=nan object.thickness=0 \
         object.thickness=inf search.quality_ratio=0 search.quality_ratio=2 search.quality_ratio=nan \
         search.max_seconds=0 search.max_seconds=-1 search.max_seconds=nan search.max_iterations=-3 \
         search.max_starts=0 search.start_candidates=0 hand.max_opening=nan hand.max_opening=-1 \
         sampler.samples=-1 ik.plugin=nonexistent object.shape=blob; do
  run 2 "--set $s" "$ex1a" --set "$s" --out out
done
for s in "set" "=1" "object.=1" ".points=1" "object.points" "nosuchsection.key=1"; do
  run 2 "--set '$s'" "$ex1a" --set "$s" --out out
done
run 0 "friction 1e300 is the limit of large friction" "$ex1a" --set contact.friction=1e300 --out out

# --- bench arguments ------------------------------------------------------------------------
printf 'experiment = %s\nsearch.seed = 1..2\n' "$ex1a" > two.ini
for shard in -1/-1 0/2 3/2 1/ x/2 1/2/3 /2 1/0; do
  expect 2 "bench --shard $shard" "$bin" bench two.ini --out out --shard "$shard"
done
expect 0 "bench merge --help" "$bin" bench merge --help a.db
[ -e ./--help ] && { bad=$((bad + 1)); echo "MISBEHAVED bench merge --help: created a file named --help"; }
expect 2 "bench merge with an unknown option" "$bin" bench merge a.db --frobnicate
expect 2 "bench summary of a missing database" "$bin" bench summary missing.db
head -c 8192 /dev/urandom > damaged.db
expect 2 "bench summary of a damaged database" "$bin" bench summary damaged.db
expect 2 "bench merge of a damaged database" "$bin" bench merge merged.db damaged.db
[ -e merged.db ] && { bad=$((bad + 1)); echo "MISBEHAVED bench merge of a damaged database: wrote merged.db"; }
mkdir -p summary_dir/summary.txt
expect 2 "bench whose --out holds a directory named summary.txt" "$bin" bench two.ini --out summary_dir
[ -e summary_dir/bench.db ] && { bad=$((bad + 1)); echo "MISBEHAVED bench with summary.txt a directory: ran"; }
printf 'experiment = %s\nsearch.seed = 1..100000\nsampler.samples = 1..100\n' "$ex1a" > product.ini
expect 2 "bench with 10^7 cells" "$bin" bench product.ini --out out
printf 'experiment = %s\nsearch.seed = 1..10000000000\n' "$ex1a" > range.ini
expect 2 "bench with a range of 10^10" "$bin" bench range.ini --out out

# --- resource limits ------------------------------------------------------------------------
# Under a file-size limit a write fails with its message (not SIGXFSZ), and a benchmark
# that recorded no run leaves no bench.db. Under an address-space limit a command either
# runs or says it is out of memory (Eigen's failed resize frees twice if unwound: see
# cli/main.cpp); below 32 MiB it is refused at once.
limited=(bash -c 'ulimit $0 && exec "$@"')  # "${limited[@]}" "-f 8" COMMAND...
printf 'experiment = %s\nsearch.seed = 1..3\n' "$ex3" > three.ini
for f in 1 8 16; do
  expect 2 "bench under ulimit -f $f" "${limited[@]}" "-f $f" "$bin" bench two.ini --out out
  expect 2 "run under ulimit -f $f" "${limited[@]}" "-f $f" "$bin" run "$ex1a" --out out
done
for v in 20000 32768 36000 40000 48000 64000 100000; do
  expect "0|2" "run ex3 under ulimit -v $v" "${limited[@]}" "-v $v" "$bin" run "$ex3" --out out
  expect "0|2" "run ex1a with 10^6 points under ulimit -v $v" "${limited[@]}" "-v $v" "$bin" run "$ex1a" \
    --set object.points=1000000 --out out
  keeps='bench\.db'  # the runs finished before memory ran out
  expect "0|2" "bench --jobs 16 under ulimit -v $v" "${limited[@]}" "-v $v" "$bin" bench three.ini --jobs 16 --out out
  keeps=
done

# --- limits inside long work ------------------------------------------------------------------
run 1 "max_seconds inside a long IK (COBYLA)" "$ex3" --set ik.plugin=nlopt --set ik.algorithm=LN_COBYLA \
  --set ik.max_iterations=100000000 --set ik.xtol_rel=0 --set ik.ftol_rel=0 --set search.max_seconds=1 --out out
# sigterm NAME DELAY COMMAND...: SIGTERM DELAY seconds after the start must end COMMAND
# with exit 143 within 1 s.
sigterm() {
  local name=$1 delay=$2
  shift 2
  total=$((total + 1))
  "$@" >/dev/null 2>&1 &
  local pid=$!
  sleep "$delay"
  kill -TERM "$pid"
  local sent
  sent=$(date +%s%N)
  ( sleep 10; kill -KILL "$pid" 2>/dev/null ) &
  wait "$pid"
  local status=$?
  local took=$((($(date +%s%N) - sent) / 1000000))
  if [ "$status" != 143 ] || [ "$took" -gt 1000 ]; then
    bad=$((bad + 1)); echo "MISBEHAVED SIGTERM $name: exit $status after $took ms"
  fi
}
sigterm "inside a long IK" 1 "$bin" run "$ex3" --set ik.plugin=nlopt --set ik.algorithm=LN_COBYLA \
  --set ik.max_iterations=100000000 --set ik.xtol_rel=0 --set ik.ftol_rel=0 --set search.max_seconds=3600 --out sigterm_ik
# While a large object file is read (2 s) and a benchmark's 900 000 cells are expanded
# (2 s): nothing is written.
head -n 1000000 million.txt > circle.txt
printf '[object]\nshape = polygon\nfile = circle.txt\n[hand]\nplugin = two_finger_opening\n' > object_circle.ini
sigterm "while reading an object" 0.3 "$bin" run object_circle.ini --out sigterm_load
printf 'experiment = %s\nsearch.seed = 1..90000\nsampler.samples = 10 11 12 13 14 15 16 17 18 19\n' "$ex1a" > cells.ini
for delay in 0.3 1.5; do
  sigterm "while a benchmark's cells are loaded ($delay s)" "$delay" "$bin" bench cells.ini --out sigterm_bench
done
total=$((total + 1))
if [ -e sigterm_load ] || [ -e sigterm_bench ]; then bad=$((bad + 1)); echo "MISBEHAVED SIGTERM while loading: wrote output"; fi

echo "misbehaved $bad of $total"
[ "$bad" -eq 0 ]
