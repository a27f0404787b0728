#!/usr/bin/env bash
# Set up (scripts/bootstrap.sh) and run the whole test suite. Extra arguments go to pytest.
#
# With no test paths among the arguments the suite runs as two pytest processes side by side
# (a 2-core machine: the real-process, browser and Redis tests spend most of their time
# waiting on servers, workers and real-time playback while the other half computes), each
# with its own temporary directory; their outputs are printed one after the other and the
# exit status is the worse of the two. ANIMEME_TEST_SHARDS=1, or any test path or -k/-m
# among the arguments, runs one plain pytest instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
PYTEST=(.venv/bin/python -m pytest)

# The two halves, by directory: the one that waits (browser, real processes on Redis), and the
# one that computes (about as long: measured with --durations). Every directory under tests/
# with tests must be in exactly one of them.
WAITS=(tests/demo tests/e2e)
COMPUTES=(tests/unit tests/formats tests/api tests/audio tests/capture)

single=${ANIMEME_TEST_SHARDS:-2}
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
    [ "$(basename "$d")" = artifacts ] || [ "$(basename "$d")" = __pycache__ ] && continue
    case " ${WAITS[*]} ${COMPUTES[*]} " in
        *" $d "*) ;;
        *) ls "$d"/test_*.py >/dev/null 2>&1 && { echo "scripts/test.sh: $d is in neither half" >&2; exit 2; } ;;
    esac
done

work=$(mktemp -d "${TMPDIR:-/tmp}/animeme-tests.XXXXXX")
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
echo "scripts/test.sh: running ${WAITS[*]} beside ${COMPUTES[*]}; their outputs follow when both end"
"${PYTEST[@]}" -p no:cacheprovider --basetemp "$work/a" "$@" "${WAITS[@]}" \
    > "$work/a.log" 2>&1 &
pa=$!
"${PYTEST[@]}" -p no:cacheprovider --basetemp "$work/b" "$@" "${COMPUTES[@]}" \
    > "$work/b.log" 2>&1 &
pb=$!
rc_a=0; wait $pa || rc_a=$?
rc_b=0; wait $pb || rc_b=$?
echo "== ${WAITS[*]}"; cat "$work/a.log"
echo "== ${COMPUTES[*]}"; cat "$work/b.log"
echo "== whole suite: two halves in $(( $(date +%s) - start )) s; exit codes $rc_a and $rc_b"
# pytest's 5 is "no tests collected" in a half: only an error if both are.
[ $rc_a = 5 ] && rc_a=0
[ $rc_b = 5 ] && rc_b=0
exit $(( rc_a > rc_b ? rc_a : rc_b ))
