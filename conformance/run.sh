#!/usr/bin/env bash
# conformance/run.sh — build every conformance program and scene, run it on Mesa and on glimmer, compare.
# Usage: bash conformance/run.sh [--mesa-only] [--only NAME]... [--softpipe] [--keep-going-build]
#   --mesa-only     run only the Mesa side (reference generation); also MESA_ONLY=1
#   --only NAME     only this program (repeatable; NAME without .c)
#   --softpipe      also run Mesa with GALLIUM_DRIVER=softpipe and print llvmpipe-vs-softpipe as a column
#   --update-scene-refs  with --mesa-only: copy the Mesa images of scenes/*.c into scenes/ref/ (committed refs)
# Env: GLIMMER_DROPIN_DIR (default <repo>/target/dropin), CC (default gcc), LP_NUM_THREADS (default 1),
#      GLIMMER_ALLOW_MESA=1 (harness self-test: accept a "glimmer" side that reports a Mesa renderer),
#      GLIMMER_SIDE_ENV="VAR=value ..." (harness self-test: extra environment for the glimmer side only).
set -u
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/.." && pwd)
OUT="$HERE/out"
DROPIN_DIR=${GLIMMER_DROPIN_DIR:-$REPO/target/dropin}
CC=${CC:-gcc}
export LP_NUM_THREADS=${LP_NUM_THREADS:-1}
MESA_ONLY=${MESA_ONLY:-0}
SOFTPIPE=0
UPDATE_REFS=0
ONLY=()
while [ $# -gt 0 ]; do
    case "$1" in
        --mesa-only) MESA_ONLY=1 ;;
        --softpipe) SOFTPIPE=1 ;;
        --update-scene-refs) UPDATE_REFS=1 ;;
        --only) shift; ONLY+=("${1%.c}") ;;
        -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
        *) echo "unknown argument: $1" >&2; exit 2 ;;
    esac
    shift
done

# ---- collect programs ----
declare -A SRC
NAMES=()
for f in "$HERE"/programs/*.c "$HERE"/scenes/*.c; do
    [ -e "$f" ] || continue
    n=$(basename "$f" .c)
    if [ ${#ONLY[@]} -gt 0 ]; then
        keep=0
        for o in "${ONLY[@]}"; do [ "$o" = "$n" ] && keep=1; done
        [ $keep = 1 ] || continue
    fi
    if [ -n "${SRC[$n]:-}" ]; then echo "duplicate program name $n" >&2; exit 2; fi
    SRC[$n]=$f
    NAMES+=("$n")
done
if [ ${#NAMES[@]} -eq 0 ]; then echo "no programs selected" >&2; exit 2; fi

# ---- expected differences: one program name per line, '#' starts a comment ----
declare -A EXPECTED
if [ -f "$HERE/expected-differences.txt" ]; then
    while IFS= read -r line; do
        line=${line%%#*}
        for w in $line; do EXPECTED[$w]=1; break; done
    done < "$HERE/expected-differences.txt"
fi

# ---- build ----
mkdir -p "$OUT/bin" "$OUT/log"
declare -A BUILD_OK
if ! $CC -O1 -Wall -c "$HERE/common.c" -o "$OUT/bin/common.o" 2>"$OUT/log/common.build.log" \
   || [ -s "$OUT/log/common.build.log" ]; then
    cat "$OUT/log/common.build.log" >&2
    echo "common.c failed to build cleanly" >&2
    exit 1
fi
for n in "${NAMES[@]}"; do
    log="$OUT/log/$n.build.log"
    if $CC -O1 -Wall -I"$HERE" -o "$OUT/bin/$n" "${SRC[$n]}" "$OUT/bin/common.o" -lOSMesa -lGLU -lm 2>"$log" \
       && [ ! -s "$log" ]; then
        BUILD_OK[$n]=1
    else
        BUILD_OK[$n]=0
        echo "build of $n failed or warned:" >&2
        cat "$log" >&2
    fi
done

# run_side SIDE NAME [env assignments...]: runs out/bin/NAME into out/SIDE/NAME, sets RC
run_side() {
    local side=$1 n=$2; shift 2
    local dir="$OUT/$side/$n"
    rm -rf "$dir"
    mkdir -p "$dir"
    ( cd "$dir" && env "$@" timeout 60 "$OUT/bin/$n" "$dir" >"$dir/stdout.log" 2>"$dir/stderr.log" )
    RC=$?
    echo "$RC" >"$dir/rc"
}

count_outputs() { # dir -> "I images, T reports"
    local d=$1
    local i t
    i=$(find "$d" -maxdepth 1 -name '*.ppm' | wc -l)
    t=$(find "$d" -maxdepth 1 -name '*.txt' | wc -l)
    echo "$i $t"
}

rc_reason() { # rc -> text
    case $1 in
        0) echo "" ;;
        124) echo "timeout" ;;
        *) if [ "$1" -gt 128 ]; then echo "crash (signal $(( $1 - 128 )))"; else echo "exit $1"; fi ;;
    esac
}

PASSED=0
FAILED=0

# ---------------- Mesa only ----------------
if [ "$MESA_ONLY" = 1 ]; then
    printf '%-22s | %-6s | %-7s | %-7s | %s\n' program rc images reports verdict
    for n in "${NAMES[@]}"; do
        if [ "${BUILD_OK[$n]}" != 1 ]; then
            printf '%-22s | %-6s | %-7s | %-7s | %s\n' "$n" - - - "FAIL (build)"
            FAILED=$((FAILED+1)); continue
        fi
        run_side mesa "$n"
        read -r imgs reps < <(count_outputs "$OUT/mesa/$n")
        verdict=OK
        why=$(rc_reason $RC)
        if [ -n "$why" ]; then verdict="FAIL ($why)"
        elif [ $((imgs + reps)) -eq 0 ]; then verdict="FAIL (no output)"
        elif grep -q 'unexpected GL error' "$OUT/mesa/$n/stderr.log"; then verdict="OK (unexpected GL errors: see stderr.log)"
        fi
        printf '%-22s | %-6s | %-7s | %-7s | %s\n' "$n" "$RC" "$imgs" "$reps" "$verdict"
        case $verdict in OK*) PASSED=$((PASSED+1)) ;; *) FAILED=$((FAILED+1)) ;; esac
        if [ $UPDATE_REFS = 1 ] && [ "$verdict" = OK ] && [ "${SRC[$n]}" = "$HERE/scenes/$n.c" ]; then
            mkdir -p "$HERE/scenes/ref"
            cp "$OUT/mesa/$n/"*.ppm "$OUT/mesa/$n/"*.pam "$HERE/scenes/ref/" 2>/dev/null
            sed -n 's/^GL_RENDERER = //p' "$OUT/mesa/$n/stderr.log" | head -1 >"$HERE/scenes/ref/$n.renderer.txt"
        fi
    done
    echo "$PASSED passed, $FAILED failed"
    [ $FAILED -eq 0 ]
    exit $?
fi

# ---------------- Mesa vs glimmer ----------------
DROPIN_OK=1
[ -f "$DROPIN_DIR/libOSMesa.so.8" ] || DROPIN_OK=0
rm -rf "$OUT/diff"
mkdir -p "$OUT/diff"

field() { # line key -> value
    printf '%s\n' "$1" | tr '\t' '\n' | sed -n "s/^$2=//p"
}

if [ $SOFTPIPE = 1 ]; then
    printf '%-22s | %10s | %4s | %7s | %9s | %10s | %s\n' program "within1(%)" max mean "state" "softpipe%" verdict
else
    printf '%-22s | %10s | %4s | %7s | %9s | %s\n' program "within1(%)" max mean "state" verdict
fi
DETAILS=()
for n in "${NAMES[@]}"; do
    within=- mx=- mean=- lines=- sp=- verdict=""
    if [ "${BUILD_OK[$n]}" != 1 ]; then
        verdict="FAIL (build)"
    elif [ $DROPIN_OK = 0 ]; then
        verdict="FAIL (drop-in library missing: $DROPIN_DIR/libOSMesa.so.8)"
    else
        run_side mesa "$n"; mrc=$RC
        # shellcheck disable=SC2086  # GLIMMER_SIDE_ENV: extra VAR=value words, harness self-test only
        run_side glimmer "$n" LD_LIBRARY_PATH="$DROPIN_DIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" ${GLIMMER_SIDE_ENV:-}; grc=$RC
        if [ $SOFTPIPE = 1 ]; then
            run_side softpipe "$n" GALLIUM_DRIVER=softpipe
            if [ $RC = 0 ]; then
                sl=$(python3 "$HERE/compare.py" dir "$OUT/mesa/$n" "$OUT/softpipe/$n")
                sp=$(field "$sl" within)
            else
                sp="rc$RC"
            fi
        fi
        if [ -n "$(rc_reason $mrc)" ]; then
            verdict="FAIL (mesa: $(rc_reason $mrc))"
        elif [ -n "$(rc_reason $grc)" ]; then
            verdict="FAIL (glimmer: $(rc_reason $grc))"
        elif [ "${GLIMMER_ALLOW_MESA:-0}" != 1 ] && grep -qE '^GL_RENDERER = .*(llvmpipe|softpipe)' "$OUT/glimmer/$n/stderr.log"; then
            verdict="FAIL (glimmer side ran on Mesa: $(sed -n 's/^GL_RENDERER = //p' "$OUT/glimmer/$n/stderr.log" | head -1))"
        else
            line=$(python3 "$HERE/compare.py" dir "$OUT/mesa/$n" "$OUT/glimmer/$n" --diff-dir "$OUT/diff/$n")
            within=$(field "$line" within); mx=$(field "$line" max); mean=$(field "$line" mean)
            lines=$(field "$line" lines); problems=$(field "$line" problems); fd=$(field "$line" firstdiff)
            eq=${lines%/*}; tot=${lines#*/}
            ok_img=$(python3 -c "import sys; print(1 if float(sys.argv[1]) >= 99.99 else 0)" "$within")
            if [ -n "$problems" ]; then
                verdict="FAIL (missing output)"; DETAILS+=("$n: $problems")
            elif [ "$ok_img" = 1 ] && [ "$eq" = "$tot" ]; then
                verdict=PASS
            else
                verdict="FAIL"
                [ "$ok_img" = 1 ] || DETAILS+=("$n: images: $within% within 1/255, max $mx (diff images in out/diff/$n/)")
                [ "$eq" = "$tot" ] || DETAILS+=("$n: state: first difference $fd")
            fi
            if [ "$verdict" != PASS ] && [ -n "${EXPECTED[$n]:-}" ]; then verdict="DIFFERS (documented)"; fi
            # keep diff images only for failures
            if [ "$verdict" = PASS ]; then rm -rf "$OUT/diff/$n"; fi
        fi
    fi
    if [ $SOFTPIPE = 1 ]; then
        printf '%-22s | %10s | %4s | %7s | %9s | %10s | %s\n' "$n" "$within" "$mx" "$mean" "$lines" "$sp" "$verdict"
    else
        printf '%-22s | %10s | %4s | %7s | %9s | %s\n' "$n" "$within" "$mx" "$mean" "$lines" "$verdict"
    fi
    case $verdict in PASS|DIFFERS*) PASSED=$((PASSED+1)) ;; *) FAILED=$((FAILED+1)) ;; esac
done
for d in "${DETAILS[@]+"${DETAILS[@]}"}"; do echo "  $d"; done
echo "$PASSED passed, $FAILED failed"
[ $FAILED -eq 0 ]
