#!/usr/bin/env bash
# bench/run.sh — build the C benchmark scenes once against Mesa's libOSMesa and run each on
# Mesa llvmpipe (default threads), llvmpipe with LP_NUM_THREADS=1, Mesa softpipe and glimmer's
# drop-in libOSMesa.so.8; print a Markdown table (see BENCHMARKS.md for the method).
#
# Usage: bash bench/run.sh [--update] [--frames N] [--rounds R] [--softpipe-frames N] [--no-softpipe] [--only NAME]...
#   --update             also rewrite the "Latest results" section of BENCHMARKS.md
#   --frames N           timed frames per run on llvmpipe and glimmer (default 20, at least 5)
#   --rounds R           llvmpipe and glimmer runs per scene, alternating (default 3): the table
#                        shows the median of the runs' medians and the fastest frame of all runs
#   --softpipe-frames N  timed frames per run on softpipe (default 5, at least 5)
#   --no-softpipe        skip softpipe (column shows "skipped")
#   --only NAME          only this scene (repeatable; names as in the table)
# Env: GLIMMER_DROPIN_DIR (default <repo>/target/dropin), GLIMMER_CLI (default <repo>/target/release/glimmer,
#      else $CARGO_TARGET_DIR/release/glimmer),
#      CC (default gcc).
set -u
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/.." && pwd)
OUT="$HERE/out"
DROPIN_DIR=${GLIMMER_DROPIN_DIR:-$REPO/target/dropin}
CLI=${GLIMMER_CLI:-$REPO/target/release/glimmer}
if [ -z "${GLIMMER_CLI:-}" ] && [ ! -x "$CLI" ] && [ -n "${CARGO_TARGET_DIR:-}" ] && [ -x "$CARGO_TARGET_DIR/release/glimmer" ]; then
    CLI=$CARGO_TARGET_DIR/release/glimmer
fi
CC=${CC:-gcc}
FRAMES=20
ROUNDS=3
SP_FRAMES=5
SOFTPIPE=1
UPDATE=0
ONLY=()
while [ $# -gt 0 ]; do
    case "$1" in
        --update) UPDATE=1 ;;
        --frames) shift; FRAMES=$1 ;;
        --rounds) shift; ROUNDS=$1 ;;
        --softpipe-frames) shift; SP_FRAMES=$1 ;;
        --no-softpipe) SOFTPIPE=0 ;;
        --only) shift; ONLY+=("$1") ;;
        -h|--help) sed -n "2,15p" "$0"; exit 0 ;;
        *) echo "unknown argument: $1" >&2; exit 2 ;;
    esac
    shift
done
[ "$FRAMES" -ge 5 ] 2>/dev/null || { echo "--frames must be >= 5" >&2; exit 2; }
[ "$ROUNDS" -ge 1 ] 2>/dev/null || { echo "--rounds must be >= 1" >&2; exit 2; }
[ "$SP_FRAMES" -ge 5 ] 2>/dev/null || { echo "--softpipe-frames must be >= 5" >&2; exit 2; }

# name | program | mode argument ("-" = none)
SCENES=(
    "spheres_8lights spheres_8lights -"
    "fill_large fill_large -"
    "small_triangles small_triangles -"
    "mid_immediate mid_spheres immediate"
    "mid_arrays mid_spheres arrays"
    "mid_lists mid_spheres lists"
    "mid_colors mid_spheres colors"
    "mid_readback mid_spheres readback"
    "mid_readback_rgb mid_spheres readback_rgb"
    "teapots teapots -"
    "redbook_light redbook light"
    "redbook_material redbook material"
    "redbook_scene redbook scene"
    "wireframe paths wireframe"
    "flat paths flat"
    "two_sided paths two_sided"
    "blended paths blended"
    "strips paths strips"
    "fogged paths fogged"
    "labelled paths labelled"
)

# ---- build once ----
mkdir -p "$OUT/bin"
PROGS=$(for s in "${SCENES[@]}"; do set -- $s; echo "$2"; done | sort -u)
for p in $PROGS; do
    if ! $CC -O2 -Wall -Wextra -o "$OUT/bin/$p" "$HERE/scenes/$p.c" "$HERE/scenes/bench.c" \
         -lOSMesa -lGLU -lm 2>"$OUT/bin/$p.build.log" || [ -s "$OUT/bin/$p.build.log" ]; then
        cat "$OUT/bin/$p.build.log" >&2
        echo "build of $p failed or warned" >&2
        exit 1
    fi
done

# ---- glimmer side available? ----
GLIMMER_OK=1
GLIMMER_NOTE=""
DROPIN_INFO="-"
if [ ! -f "$DROPIN_DIR/libOSMesa.so.8" ]; then
    GLIMMER_OK=0
    GLIMMER_NOTE="glimmer drop-in missing: $DROPIN_DIR/libOSMesa.so.8 (build it with: bash tools/build-dropin.sh)"
    echo "$GLIMMER_NOTE" >&2
else
    # Snapshot the library so that a rebuild during the run cannot mix two versions in one table.
    DROPIN_INFO="$(date -u -r "$DROPIN_DIR/libOSMesa.so.8" '+%Y-%m-%d %H:%M UTC'), sha256 $(sha256sum "$DROPIN_DIR/libOSMesa.so.8" | cut -c1-12)"
    mkdir -p "$OUT/dropin"
    cp "$DROPIN_DIR/libOSMesa.so.8" "$OUT/dropin/libOSMesa.so.8"
    DROPIN_DIR=$OUT/dropin
fi

# run SIDE NAME PROG MODE FRAMES [VAR=value...]: sets LINE (the BENCH line or ""), RENDERER, RC
run() {
    local side=$1 name=$2 prog=$3 mode=$4 frames=$5; shift 5
    local dir="$OUT/$side/$name"
    rm -rf "$dir"; mkdir -p "$dir"
    local args=("$frames" "$dir")
    [ "$mode" != - ] && args+=("$mode")
    env "$@" timeout 900 "$OUT/bin/$prog" "${args[@]}" >"$dir/stdout.log" 2>"$dir/stderr.log"
    RC=$?
    LINE=$(grep '^BENCH ' "$dir/stdout.log" | head -1)
    RENDERER=$(sed -n 's/^GL_RENDERER = //p' "$dir/stderr.log" | head -1)
}

field() { # LINE key -> value
    printf '%s\n' "$1" | tr ' ' '\n' | sed -n "s/^$2=//p"
}

# ms from a run, or a short reason
ms_or_reason() {
    if [ "$RC" != 0 ]; then
        case $RC in 124) echo "timeout" ;; *) if [ "$RC" -gt 128 ]; then echo "crash (sig $((RC - 128)))"; else echo "exit $RC"; fi ;; esac
    elif [ -z "$LINE" ]; then echo "no output"
    else awk -v m="$(field "$LINE" median_ms)" 'BEGIN { printf "%.3f", m }'
    fi
}

# ms for the tables: two decimals below 10 ms (the small scenes' frames are under a
# millisecond), one above; reasons as they are
ms_shown() {
    is_number "$1" || { echo "$1"; return; }
    awk -v m="$1" 'BEGIN { printf (m < 10 ? "%.2f" : "%.1f"), m }'
}

mb() { # kB -> "12.3 MB"
    case $1 in ''|-*) echo "-" ;; *) awk -v k="$1" 'BEGIN { printf "%.1f MB", k / 1024 }' ;; esac
}

is_number() { [[ $1 =~ ^[0-9]+(\.[0-9]+)?$ ]]; }

# median / minimum of the numbers given as arguments (a non-number, e.g. a failure reason, wins)
median_of() {
    for v in "$@"; do is_number "$v" || { echo "$v"; return; }; done
    printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { printf "%.3f", (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}
min_of() { printf '%s\n' "$@" | grep -E '^[0-9]+(\.[0-9]+)?$' | sort -g | head -1; }
# "median× (q1–q3)" of the ratios given as arguments (lower and upper quartile by rank)
quartiles_of() {
    printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END {
        if (NR == 0) { print "-"; exit }
        m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
        printf "%.2f× (%.2f–%.2f)", m, a[int((NR + 3) / 4)], a[NR + 1 - int((NR + 3) / 4)] }'
}

TABLE="| scene | size | llvmpipe ms | llvmpipe 1-thread ms | softpipe ms | glimmer ms | glimmer/llvmpipe speed | RSS llvmpipe | RSS glimmer | image match % |
|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
MINTABLE="| scene | llvmpipe min ms | glimmer min ms | speed ratio of the minima | paired speed ratio, median (quartiles) |
|---|---:|---:|---:|---:|"
NOTES=()
for s in "${SCENES[@]}"; do
    set -- $s
    name=$1 prog=$2 mode=$3
    if [ ${#ONLY[@]} -gt 0 ]; then
        keep=0; for o in "${ONLY[@]}"; do [ "$o" = "$name" ] && keep=1; done
        [ $keep = 1 ] || continue
    fi
    echo "running $name ..." >&2

    run llvmpipe1 "$name" "$prog" "$mode" "$FRAMES" LP_NUM_THREADS=1
    lp1=$(ms_or_reason)

    if [ $SOFTPIPE = 1 ]; then
        run softpipe "$name" "$prog" "$mode" "$SP_FRAMES" GALLIUM_DRIVER=softpipe
        sp=$(ms_or_reason)
        case $RENDERER in *softpipe*) ;; *) sp="not softpipe"; NOTES+=("$name: softpipe run reported '$RENDERER'") ;; esac
    else
        sp=skipped
    fi

    # llvmpipe and glimmer alternately, so that a burst of load from other users of the machine
    # falls on both sides.
    lp_meds=() lp_mins=() gl_meds=() gl_mins=() paired=()
    gl=- ratio=- rss_gl=- match=- gl_min=""
    for ((round = 1; round <= ROUNDS; round++)); do
        run llvmpipe "$name" "$prog" "$mode" "$FRAMES"
        lp_meds+=("$(ms_or_reason)"); lp_mins+=("$(field "$LINE" min_ms)")
        size=$(field "$LINE" size); rss_lp=$(field "$LINE" rss_kb)
        case $RENDERER in *llvmpipe*) ;; *) NOTES+=("$name: llvmpipe run reported GL_RENDERER '$RENDERER'") ;; esac
        if [ $GLIMMER_OK = 1 ]; then
            run glimmer "$name" "$prog" "$mode" "$FRAMES" LD_LIBRARY_PATH="$DROPIN_DIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
            g=$(ms_or_reason)
            is_number "$g" && case $RENDERER in
                *llvmpipe*|*softpipe*|"")
                    g="not glimmer"
                    NOTES+=("$name: the glimmer run reported GL_RENDERER '$RENDERER' (drop-in not picked up)") ;;
            esac
            gl_meds+=("$g"); gl_mins+=("$(field "$LINE" min_ms)"); rss_gl=$(field "$LINE" rss_kb)
            # This round's ratio: the two runs back to back, so a slow spell of the machine
            # that spans both cancels out.
            lp_r=${lp_meds[${#lp_meds[@]} - 1]}
            if is_number "$g" && is_number "$lp_r"; then
                paired+=("$(awk -v a="$lp_r" -v b="$g" 'BEGIN { if (b > 0) printf "%.4f", a / b }')")
            fi
        fi
    done
    lp=$(median_of "${lp_meds[@]}"); lp_min=$(min_of "${lp_mins[@]}")
    if [ $GLIMMER_OK = 1 ]; then
        gl=$(median_of "${gl_meds[@]}"); gl_min=$(min_of "${gl_mins[@]}")
        is_number "$gl" || rss_gl=""
        if is_number "$gl" && is_number "$lp"; then
            ratio=$(awk -v a="$lp" -v b="$gl" 'BEGIN { if (b > 0) printf "%.2f×", a / b; else print "-" }')
        fi
        if is_number "$gl" && [ -f "$OUT/llvmpipe/$name/$name.ppm" ]; then
            cmp=$(python3 "$REPO/conformance/compare.py" dir "$OUT/llvmpipe/$name" "$OUT/glimmer/$name")
            match=$(printf '%s\n' "$cmp" | tr '\t' '\n' | sed -n 's/^within=//p')
            [ -n "$match" ] || match="?"
        fi
        if grep -q 'unexpected GL error' "$OUT/glimmer/$name/stderr.log" 2>/dev/null; then
            NOTES+=("$name: glimmer raised $(grep 'unexpected GL error' "$OUT/glimmer/$name/stderr.log" | head -1)")
        fi
    fi
    if grep -q 'unexpected GL error' "$OUT/llvmpipe/$name/stderr.log" 2>/dev/null; then
        NOTES+=("$name: llvmpipe raised $(grep 'unexpected GL error' "$OUT/llvmpipe/$name/stderr.log" | head -1)")
    fi
    min_ratio=-
    if is_number "$gl" && is_number "$lp" && [ -n "$gl_min" ] && [ -n "$lp_min" ]; then
        min_ratio=$(awk -v a="$lp_min" -v b="$gl_min" 'BEGIN { if (b > 0) printf "%.2f×", a / b; else print "-" }')
    fi
    MINTABLE+="
| $name | $(ms_shown "${lp_min:-0}") | $( [ -n "$gl_min" ] && ms_shown "$gl_min" || echo -) | $min_ratio | $(quartiles_of "${paired[@]}") |"
    TABLE+="
| $name | ${size:--} | $(ms_shown "$lp") | $(ms_shown "$lp1") | $(ms_shown "$sp") | $(ms_shown "$gl") | $ratio | $(mb "$rss_lp") | $(mb "$rss_gl") | $match |"
done

# ---- whole-process time of the glimmer CLI (default scene) ----
CLI_LINE=""
if [ ${#ONLY[@]} -eq 0 ]; then
    if [ -x "$CLI" ]; then
        tmp=$(mktemp -d)
        if command -v hyperfine >/dev/null 2>&1; then
            ( cd "$tmp" && hyperfine -N --warmup 1 --runs 10 --export-json "$tmp/h.json" "$CLI" >"$tmp/h.log" 2>&1 )
            CLI_LINE=$(python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))['results'][0]
print('\`glimmer\` (default scene, whole process, hyperfine 10 runs): median %.1f ms, min %.1f ms' % (r['median'] * 1e3, r['min'] * 1e3))
" "$tmp/h.json" 2>/dev/null)
        fi
        if [ -z "$CLI_LINE" ]; then
            ts=()
            ( cd "$tmp" && "$CLI" >/dev/null 2>&1 )   # warm-up (page cache)
            for _ in 1 2 3 4 5 6 7 8 9 10; do
                t0=$(date +%s%N); ( cd "$tmp" && "$CLI" >/dev/null 2>&1 ); t1=$(date +%s%N)
                ts+=($(( (t1 - t0) / 1000 )))
            done
            CLI_LINE=$(printf '%s\n' "${ts[@]}" | sort -n | awk '{ a[NR] = $1 } END {
                m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
                printf "`glimmer` (default scene, whole process, loop of 10 runs): median %.1f ms, min %.1f ms", m / 1000, a[1] / 1000 }')
        fi
        rm -rf "$tmp"
    else
        CLI_LINE="\`glimmer\` CLI timing skipped: $CLI not built (cargo build --release -p glimmer-cli)"
    fi
fi

# ---- machine info ----
CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
COMMIT=$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$REPO" status --porcelain --untracked-files=no -- crates 2>/dev/null)" ]; then
    COMMIT="$COMMIT (crates/ had uncommitted changes)"
fi
LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
INFO="- date: $(date -u '+%Y-%m-%d %H:%M UTC'); git commit: $COMMIT; drop-in built: $DROPIN_INFO
- machine: $(nproc) CPUs ($CPU); load average before the table was printed: $LOAD
- Mesa: $(dpkg-query -W -f '${Version}' libosmesa6 2>/dev/null || echo unknown), $(sed -n 's/^GL_RENDERER = //p' "$OUT"/llvmpipe/*/stderr.log 2>/dev/null | head -1)
- frames: 1 warm-up + $FRAMES timed per run; $ROUNDS alternating runs each of llvmpipe and glimmer (ms = median of the runs' median ms/frame), one run of llvmpipe 1-thread and of softpipe (1 + $SP_FRAMES frames)"
[ -n "$CLI_LINE" ] && INFO+="
- $CLI_LINE"
[ -n "$GLIMMER_NOTE" ] && INFO+="
- $GLIMMER_NOTE"
for n in "${NOTES[@]}"; do INFO+="
- note: $n"; done

REPORT="$TABLE

$INFO

Fastest frame of all runs of each side, and the median (quartiles) of each round's ratio of its two back-to-back runs (both less sensitive to the other users of this shared machine than the ratio of the medians):

$MINTABLE"
printf '%s\n' "$REPORT"

if [ $UPDATE = 1 ]; then
    python3 - "$REPO/BENCHMARKS.md" "$REPORT" <<'EOF'
import sys
path, report = sys.argv[1], sys.argv[2]
begin = '<!-- BEGIN LATEST RESULTS: generated by bench/run.sh --update, do not edit by hand -->'
end = '<!-- END LATEST RESULTS -->'
text = open(path).read()
i, j = text.find(begin), text.find(end)
if i < 0 or j < i:
    sys.exit('BENCHMARKS.md: result markers not found')
text = text[:i + len(begin)] + '\n' + report + '\n' + text[j:]
open(path, 'w').write(text)
print('updated ' + path, file=sys.stderr)
EOF
fi
