#!/usr/bin/env bash
# Set up (scripts/bootstrap.sh) and run the whole test suite. Extra arguments go to pytest.
#
# With no test paths among the arguments the suite runs as a few pytest processes side by side
# (TEST_GROUPS below; on a 2-core machine the browser, real-process and Redis tests spend much of
# their time waiting on servers, workers and real-time playback while the others compute),
# each with its own temporary directory; their outputs are printed one after the other and
# the exit status is the worst of them. ANIMEME_TEST_SHARDS=1, or any test path or -k/-m
# among the arguments, runs one plain pytest instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
PYTEST=(.venv/bin/python -m pytest)

# The groups, by directory, of about equal length on 2 cores (idle, 581 tests: 182 s and 198 s
# side by side, 204 s in all; one plain pytest 304 s; three groups contended, 220 s):
# every directory under tests/ with tests must be in exactly one of them.
TEST_GROUPS=("tests/demo tests/e2e" "tests/unit tests/formats tests/api tests/audio tests/capture")

single=${ANIMEME_TEST_SHARDS:-${#TEST_GROUPS[@]}}
for a in "$@"; do
    case "$a" in
        -k|-m|--lf|--last-failed|--co|--collect-only|-k*|-m*) single=1 ;;
        -*) ;;
        *) single=1 ;;
    esac
done
if [ "$single" = 1 ]; then
    exec "${PYTEST[@]}" "$@"
fi

for d in tests/*/; do
    d=${d%/}
    case "$(basename "$d")" in artifacts|__pycache__) continue ;; esac
    case " ${TEST_GROUPS[*]} " in
        *" $d "*) ;;
        *) ls "$d"/test_*.py >/dev/null 2>&1 && { echo "scripts/test.sh: $d is in no group" >&2; exit 2; } ;;
    esac
done

work=$(mktemp -d "${TMPDIR:-/tmp}/animeme-tests.XXXXXX")
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
echo "scripts/test.sh: running ${#TEST_GROUPS[@]} groups side by side; their outputs follow when all end"
pids=()
for i in "${!TEST_GROUPS[@]}"; do
    # shellcheck disable=SC2086  # a group is a list of directories
    "${PYTEST[@]}" -p no:cacheprovider --basetemp "$work/t$i" "$@" ${TEST_GROUPS[$i]} \
        > "$work/$i.log" 2>&1 &
    pids+=($!)
done
worst=0
codes=()
for i in "${!TEST_GROUPS[@]}"; do
    rc=0; wait "${pids[$i]}" || rc=$?
    codes+=("$rc")
    [ "$rc" = 5 ] && rc=0              # pytest's "no tests collected" (a group emptied by options)
    [ "$rc" -gt "$worst" ] && worst=$rc
done
for i in "${!TEST_GROUPS[@]}"; do
    echo "== ${TEST_GROUPS[$i]}"; cat "$work/$i.log"
done
echo "== whole suite: ${#TEST_GROUPS[@]} groups in $(( $(date +%s) - start )) s; exit codes ${codes[*]}"
exit "$worst"
