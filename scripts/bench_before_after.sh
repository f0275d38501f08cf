#!/usr/bin/env bash
# Frame times before and after a change, measured side by side: the same `lucerna bench` command with two binaries,
# alternating (before, after, after, before, ...) so that drift in the machine's speed hits both alike. Writes
# OUT/<scene>_<before|after>_<k>.json for each scene and round; scripts/perf_tables.py reads docs/data/frame_plan/.
#   usage: scripts/bench_before_after.sh BEFORE_LUCERNA AFTER_LUCERNA ROUNDS OUT SCENE[,SCENE...] -- BENCH ARGS...
#   SCENE: demo, hall, or NAME=PATH (NAME names the output files, e.g. nanosuit=../shared/assets/nanosuit/nanosuit.obj)
#   e.g.   scripts/bench_before_after.sh /tmp/base/lucerna build/release/lucerna 4 docs/data/frame_plan demo,hall \
#            -- --size 1280x720 --lights 0,64 --lights-per-pixel 4 --modes forward,deferred --frames 5 --warmup 1
# The before binary must be built from its own checkout (its shaders are found next to its sources).
set -euo pipefail
if [ $# -lt 6 ] || [ "$6" != "--" ]; then sed -n '2,9p' "$0" >&2; exit 2; fi
before=$1 after=$2 rounds=$3 out=$4 scenes=$5
shift 6
mkdir -p "$out"
IFS=, read -r -a scene_list <<<"$scenes"
for ((k = 1; k <= rounds; ++k)); do
    for scene in "${scene_list[@]}"; do
        order=(before after)
        if ((k % 2 == 0)); then order=(after before); fi
        for side in "${order[@]}"; do
            binary=$before
            if [ "$side" = after ]; then binary=$after; fi
            name=${scene%%=*} path=${scene#*=}
            echo "round $k/$rounds: $name $side (load $(cut -d' ' -f1 /proc/loadavg))" >&2
            "$binary" bench "$path" "$@" --no-progress --json "$out/${name}_${side}_${k}.json" >/dev/null
        done
    done
done
