#!/usr/bin/env bash
# Captures a fixed set of answers of a lemmm-server and a lemmm binary into a folder, so that two builds can
# be compared byte for byte (`diff -r`): a refactor must leave every answer unchanged. The git commit of the
# build is blanked (it differs between any two builds). Usage:
#   scripts/goldens.sh SERVER_BINARY CLI_BINARY OUT_DIR [PORT]
set -euo pipefail
server=$(realpath "$1") cli=$(realpath "$2") out=$3 port=${4:-18391}
root=$(cd "$(dirname "$0")/.." && pwd)
trial=$root/data/trials/winter_gait.json
ik=$root/tests/data/opensim/gait2392_ik.mot id=$root/tests/data/opensim/gait2392_id.sto
scale=$root/tests/data/opensim/subject01_scaleSet_applied.xml
rm -rf "$out" && mkdir -p "$out"
"$server" --port "$port" --threads 2 --log-requests off --shutdown-delay-s 0 & pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do curl -sf "localhost:$port/livez" >/dev/null && break; sleep 0.1; done
blank() { sed -E -e "s/ +[0-9]+\.[0-9]{2}\$//; s/; [0-9.]+ s \(--jobs/; T s (--jobs/" -e "s/(commit[\" =:]*)[0-9a-f]{7,40}/\\1COMMIT/g" -e "s/\"instance\":\"[^\"]*\"/\"instance\":\"ID\"/g"; }
get() { curl -s -D "$out/$1.headers" "${@:2}" | blank > "$out/$1"; grep -iv '^date:\|^x-request-id' "$out/$1.headers" | blank > "$out/$1.h"; rm "$out/$1.headers"; }
post_json() { local name=$1 path=$2 body=$3; shift 3; get "$name" -X POST "localhost:$port$path" -H 'Content-Type: application/json' --data-binary "$body" "$@"; }
with_options() { python3 -c "import json,sys; d=json.load(open('$trial')); d.update(json.loads(sys.argv[1])); print(json.dumps(d))" "$1"; }
for ep in geometry muscle-state forces; do post_json "$ep.json" "/$ep" "@$trial"; done
post_json forces_all.json /forces "$(with_options '{"outputs":["force","activation","mt_length","moment_arms","fiber_length","tendon_strain","state","dynamic_force"]}')"
post_json forces_p3.json /forces "$(with_options '{"options":{"criterion":{"type":"activation","exponent":3}}}')"
post_json forces_p1.json /forces "$(with_options '{"options":{"criterion":{"type":"activation","exponent":1}}}')"
post_json forces_minmax.json /forces "$(with_options '{"options":{"criterion":{"type":"minmax"}}}')"
post_json forces_stress.json /forces "$(with_options '{"options":{"criterion":{"type":"stress","exponent":2}}}')"
post_json forces_reserves.json /forces "$(with_options '{"options":{"reserves":{"optimal_torque_Nm":1}}}')"
post_json forces_ipopt.json /forces "$(with_options '{"options":{"solver":"ipopt"}}')"
post_json forces_subject.json /forces "$(with_options '{"subject":{"height_m":1.5,"mass_kg":60,"strength":"mass"}}')"
post_json forces.csv "/forces?format=csv&quantity=force" "@$trial"
post_json geometry_ma.sto "/geometry?format=sto&quantity=moment_arms&coordinate=knee_angle" "@$trial"
post_json forces.sto /forces "@$trial" -H 'Accept: text/x-opensim-storage'
post_json err_exponent.json /forces "$(with_options '{"options":{"criterion":{"exponent":11}}}')"
post_json err_syntax.json /forces '{"time": [0, 0.01,'
post_json err_output.json /geometry "$(with_options '{"outputs":["nothing"]}')"
post_json err_format.json "/forces?format=xls" "@$trial"
get files_forces.json -X POST "localhost:$port/forces" -F "kinematics=@$ik" -F "kinetics=@$id"
get files_subject.json -X POST "localhost:$port/forces" -F "kinematics=@$ik" -F "kinetics=@$id" -F "subject=@$scale" -F 'options={"outputs":["force","mt_length"]}'
get files_geometry.sto -X POST "localhost:$port/geometry?format=sto&quantity=mt_length" -F "kinematics=@$ik"
get files_err.json -X POST "localhost:$port/forces" -F "kinematics=@$id" -F "kinetics=@$ik"
get model.json "localhost:$port/model"
post_json model_subject.json /model '{"subject":{"height_m":1.6},"side":"l"}'
get health.json "localhost:$port/healthz"
get notfound.json "localhost:$port/nothing"
# The command line: JSON, tables and the thesis' files of the fixtures.
work=$(mktemp -d) && cp "$ik" "$id" "$work/" && cp "$trial" "$work/"
(cd "$work" && "$cli" forces . --out "$out/cli_json" --quiet 2>&1 | blank > "$out/cli_json.stderr" || true)
(cd "$work" && "$cli" geometry . --out "$out/cli_sto" --format sto --quantity moment_arms --coordinate hip_flexion --quiet 2>&1 | blank > "$out/cli_sto.stderr" || true)
(cd "$work" && "$cli" forces winter_gait.json --out "$out/cli_thesis" --format thesis --quiet --exponent 3 2>&1 | blank > "$out/cli_thesis.stderr" || true)
"$cli" forces --kinematics "$ik" --kinetics "$id" --subject "$scale" --format csv --quantity activation 2>/dev/null | blank > "$out/cli_subject.csv" || true
"$cli" forces --exponent 12 --out "$work/x" "$work" > "$out/cli_usage.stdout" 2> "$out/cli_usage.stderr" || echo "exit $?" >> "$out/cli_usage.stderr"
find "$out" -type f \( -path '*cli_*/*' \) -exec sed -i -E 's/(commit[" =:]*)[0-9a-f]{7,40}/\1COMMIT/g' {} +
rm -rf "$work"
echo "goldens: $(find "$out" -type f | wc -l) files in $out"
