#!/usr/bin/env bash
# same_bytes.sh RAST SCENE WORKDIR - the picture does not depend on how the
# work is split: SCENE rendered with the plain C kernel on one worker
# thread is the reference, and every other way must write the same bytes:
# each SIMD kernel this CPU runs (on two threads), then the default kernel
# on 1, 3 and 8 threads. Each forced kernel must also be the one that ran,
# as --stats reports it. Exit 0 when all agree, 1 otherwise.
set -u
rast=$1 scene=$2 work=$3
name=$(basename "$scene" .scene)
mkdir -p "$work"
ref="$work/$name-c-1.png"
fail=0

render() { # KERNEL THREADS OUT: render, and check the kernel that ran
    local kernel=$1 threads=$2 out=$3 stats
    local simd=(env RAST_SIMD="$kernel")
    [ "$kernel" = default ] && simd=(env -u RAST_SIMD)
    if ! stats=$("${simd[@]}" "$rast" render "$scene" -o "$out" --threads "$threads" \
        --stats 2>&1 >/dev/null); then
        echo "FAIL: $name: the render with RAST_SIMD=$kernel, $threads threads failed:"
        echo "$stats"
        return 1
    fi
    if [ "$kernel" != default ] && ! grep -q "^threads:   $threads workers, $kernel kernel$" <<<"$stats"; then
        echo "FAIL: $name: RAST_SIMD=$kernel --threads $threads did not run as asked:"
        grep '^threads:' <<<"$stats"
        return 1
    fi
    return 0
}

same() { # OUT WHAT
    if ! cmp -s "$ref" "$1"; then
        echo "FAIL: $name: $2 differs from the plain C kernel on one thread"
        fail=1
    fi
}

render c 1 "$ref" || exit 1
kernels=$(grep -o 'sse2\|avx2' /proc/cpuinfo 2>/dev/null | sort -u | tr '\n' ' ')
for kernel in $kernels; do
    out="$work/$name-$kernel-2.png"
    render "$kernel" 2 "$out" && same "$out" "RAST_SIMD=$kernel on 2 threads" || fail=1
done
for threads in 1 3 8; do
    out="$work/$name-default-$threads.png"
    render default "$threads" "$out" && same "$out" "the default kernel on $threads threads" || fail=1
done
[ "$fail" -eq 0 ] && echo "ok: $name: the same bytes on every kernel ($kernels) and thread count"
exit $fail
