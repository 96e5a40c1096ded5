#!/usr/bin/env bash
# The main job: installs the packages, builds gbc, starts the four services locally
# (segmenter, fitter, classifier, planner: separate Fast DDS processes), submits the bundled
# objects (synthetic mug, hammer and bottle), prints their grasps with the stages that served
# them (and writes their pictures, build/objects/*.png), checks the mug's result against the in-process `gbc plan`, and stops the services.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GBC_BUILD_DIR:-$root/build}
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
gbc="$build_dir/services/cli/gbc"
out="$build_dir/objects"
mkdir -p "$out"
for object in mug hammer bottle; do
  "$gbc" generate "$object" --out "$out/$object.ply" > /dev/null
done
"$gbc" inspect "$out/mug.ply"

# One host: shared memory with a large segment plus loopback UDP, 3 s participant lease.
# GBC_DOMAIN picks the DDS domain (default 7), so several systems can share a machine.
export SKIP_DEFAULT_XML_FILE=1
export FASTRTPS_DEFAULT_PROFILES_FILE="$root/deploy/dds/local.xml"
domain=${GBC_DOMAIN:-7}
logs="$build_dir/logs"
mkdir -p "$logs"
pids=()
stop_services() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
}
trap stop_services EXIT
for stage in segmenter fitter classifier planner; do
  "$build_dir/services/gbc-$stage" --domain "$domain" > "$logs/$stage.log" 2>&1 &
  pids+=("$!")
done
echo "started gbc-segmenter, gbc-fitter, gbc-classifier, gbc-planner on domain $domain (logs in $logs)"

"$gbc" submit "$out/mug.ply" "$out/hammer.ply" "$out/bottle.ply" --domain "$domain" --json --png-dir "$out" > "$out/grasps.json"
"$gbc" status --domain "$domain" || true
# The same mug in one process: the distributed answer must be the same grasp.
"$gbc" plan "$out/mug.ply" --json "$out/mug_plan.json" > /dev/null
python3 - "$out/grasps.json" "$out/mug_plan.json" << 'PY'
import json, sys
results = json.load(open(sys.argv[1]))
plan = json.load(open(sys.argv[2]))
for r in results:
    print(f"{r['file']}: {r['status']} handle part {r['handle']['part'] if r['handle'] else '-'}, "
          f"Ferrari-Canny {r['quality']}, certificate verified {r['certificate']['verified'] if r['certificate'] else '-'}, "
          f"served by {r['trace']['segment']} / {r['trace']['fit']} / {r['trace']['classify']} / {r['trace']['plan']}, "
          f"{r['timings_ms']['total']:.0f} ms")
    for c in r['contacts']:
        print(f"    finger {c['finger']}: position {[round(x, 5) for x in c['position']]} {r['units']}, normal {[round(x, 3) for x in c['normal']]}")
mug = results[0]
same = all(mug[k] == plan[k] for k in ('status', 'contacts', 'certificate', 'quality'))
print("mug: distributed result equals the in-process gbc plan:", same)
sys.exit(0 if same and all(r['status'] == 'OK' for r in results) else 1)
PY
