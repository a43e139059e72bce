#!/usr/bin/env bash
# make test-cpus: the float-sensitive tests (pytest -m float_rounding) once per OpenBLAS kernel
# among Prescott, Sandybridge, Haswell, Zen and SkylakeX that this CPU can run.
#
#   tests/cpus.sh PYTHON [pytest options...]
#
# A kernel whose instructions /proc/cpuinfo does not list is skipped with a line saying so (a
# forced kernel the CPU cannot run crashes). OPENBLAS_CORETYPE is set only in the environment of
# each run; the kernel OpenBLAS reports is printed before it, and a run whose reported kernel is
# not the forced one fails (OpenBLAS names Prescott "Katmai" and runs its Haswell kernel for Zen).
# Exit status 1 when any run fails.
set -u
PY=${1:?usage: tests/cpus.sh PYTHON [pytest options...]}
shift
cd "$(dirname "$0")/.."

# kernel, the /proc/cpuinfo flags it needs, the names OpenBLAS may report for it
KERNELS=(
    "Prescott|pni|Prescott Katmai"
    "Sandybridge|avx|Sandybridge"
    "Haswell|avx2 fma|Haswell"
    "Zen|avx2 fma|Zen Haswell"
    "SkylakeX|avx512f avx512vl avx512bw avx512dq avx512cd|SkylakeX"
)

flags=" $(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null | cut -d: -f2) "
failed=()
summary=()
for entry in "${KERNELS[@]}"; do
    IFS='|' read -r kernel needs names <<<"$entry"
    lacks=""
    for f in $needs; do
        [[ "$flags" == *" $f "* ]] || lacks="$lacks $f"
    done
    if [ -n "$lacks" ]; then
        echo "test-cpus: skipping $kernel: this CPU lacks${lacks}"
        summary+=("$kernel: skipped (lacks${lacks})")
        continue
    fi
    running=$(OPENBLAS_CORETYPE=$kernel "$PY" tests/blas_kernel.py)
    echo "test-cpus: OPENBLAS_CORETYPE=$kernel: OpenBLAS runs: $running"
    ok=1
    for lib in ${running//;/ }; do
        case "$lib" in *.so*|"") continue ;; esac
        [[ " $names " == *" $lib "* ]] || ok=0
    done
    if [ "$ok" = 0 ]; then
        echo "test-cpus: $kernel: OpenBLAS does not run the forced kernel"
        failed+=("$kernel")
        summary+=("$kernel: FAILED (not the forced kernel)")
        continue
    fi
    out=$(mktemp)
    OPENBLAS_CORETYPE=$kernel "$PY" -m pytest -q -p no:cacheprovider -m float_rounding "$@" \
        2>&1 | tee "$out"
    rc=${PIPESTATUS[0]}
    last=$(tail -n 1 "$out")
    rm -f "$out"
    if [ "$rc" != 0 ]; then
        failed+=("$kernel")
        summary+=("$kernel: FAILED: $last")
    else
        summary+=("$kernel: $last")
    fi
done
for line in "${summary[@]}"; do
    echo "test-cpus: $line"
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "test-cpus: failed under: ${failed[*]}"
    exit 1
fi
