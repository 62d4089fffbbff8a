#!/usr/bin/env bash
# MAVLink interoperability check: the station flies a short simulated mission, and node-mavlink
# (an independent implementation) must accept every frame of the telemetry log it wrote.
#
#   bash run.sh MICROROV_BINARY WORK_DIR
#
# WORK_DIR holds package.json, decode_tlog.mjs, encode_frames.mjs and an installed node_modules.
set -euo pipefail

fail() {
  echo "run.sh: FAIL: $*" >&2
  exit 1
}

[[ $# -eq 2 ]] || fail "usage: bash run.sh MICROROV_BINARY WORK_DIR"
microrov=$1
work=$(cd "$2" && pwd) || fail "no directory $2"
[[ -x $microrov ]] || fail "not an executable: $microrov"
[[ -d $work/node_modules/node-mavlink ]] || fail "node-mavlink is not installed in $work"

# Short, but it goes through every kind of traffic: gains (PARAM_SET/PARAM_VALUE), arm and mode
# (COMMAND_LONG/COMMAND_ACK, STATUSTEXT), setpoints (SET_POSITION_TARGET_LOCAL_NED) and telemetry.
mission=$work/interop_mission.toml
cat >"$mission" <<'EOF'
name = "MAVLink interop: gains, arm, one depth step, disarm"

[[step]]
action = "gains"
heave = [750.85, 188.51]
yaw = [147.80, 46.61]
ff = -0.1016

[[step]]
action = "setpoint"
depth = 0.5
yaw = 0.0

[[step]]
action = "arm"

[[step]]
action = "mode"
mode = "depth_heading_hold"

[[step]]
action = "wait"
duration_s = 5.0

[[step]]
action = "setpoint"
at = 10.0
depth = 1.0

[[step]]
action = "wait_until"
depth = 1.0
tolerance = 0.05
timeout_s = 30.0

[[step]]
action = "disarm"
EOF

"$microrov" station --sim --mission "$mission" --save-params "$work/params.json" \
  --log "$work/log" --quiet || fail "the station's mission did not complete (exit $?)"
[[ -s $work/params.json ]] || fail "the station saved no parameters ($work/params.json)"

# The newest log (names sort by time; -nt breaks ties towards the later name).
tlog=
for f in "$work"/log/*.tlog; do
  [[ -e $f ]] || continue
  if [[ -z $tlog ]] || ! [[ $tlog -nt $f ]]; then tlog=$f; fi
done
[[ -n $tlog ]] || fail "the station wrote no .tlog in $work/log"

# decode_tlog exits 1 on CRC errors or unparsed frames but still prints its summary: check that.
summary=$work/decode_summary.json
decode_rc=0
node "$work/decode_tlog.mjs" "$tlog" >"$summary" || decode_rc=$?
[[ -s $summary ]] || fail "decode_tlog.mjs printed no summary for $tlog (exit $decode_rc)"

node -e '
const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"))
const required = ["HEARTBEAT", "ATTITUDE", "LOCAL_POSITION_NED", "SERVO_OUTPUT_RAW",
  "NAMED_VALUE_FLOAT", "PARAM_VALUE", "PARAM_SET", "COMMAND_LONG", "COMMAND_ACK", "STATUSTEXT",
  "SET_POSITION_TARGET_LOCAL_NED"]
const problems = []
if (s.crc_errors !== 0) problems.push(`${s.crc_errors} CRC errors`)
if (s.torn_tail_bytes !== 0) problems.push(`a torn last record of ${s.torn_tail_bytes} bytes (each record is written whole)`)
if (s.unparsed !== 0) problems.push(`${s.unparsed} frames node-mavlink did not parse`)
if (!(s.frames >= 500)) problems.push(`only ${s.frames} frames (expected >= 500)`)
const missing = required.filter(n => !(s.by_name[n] > 0))
if (missing.length) problems.push(`no ${missing.join(", ")}`)
const vehicle = s.by_system["1"] ?? 0, station = s.by_system["255"] ?? 0
if (!vehicle) problems.push("no frames from the vehicle (system 1)")
if (!station) problems.push("no frames from the station (system 255)")
if (problems.length) {
  console.error(`run.sh: FAIL: ${process.argv[2]}: ${problems.join("; ")}`)
  process.exit(1)
}
console.log(`mavlink interop: ${s.frames} frames accepted by node-mavlink (vehicle 1: ${vehicle},` +
  ` station 255: ${station}), 0 CRC errors, 0 unparsed`)
' "$summary" "$tlog"
[[ $decode_rc -eq 0 ]] || fail "decode_tlog.mjs exited $decode_rc for $tlog"

# A tlog whose last record a kill cut short (another writer's): the reader skips it and says so.
size=$(stat -c %s "$tlog")
head -c $((size - 5)) "$tlog" >"$work/torn.tlog"
node "$work/decode_tlog.mjs" "$work/torn.tlog" >"$work/torn_summary.json" 2>"$work/torn.err" ||
  fail "decode_tlog.mjs refused a tlog with a torn last record: $(cat "$work/torn.err")"
grep -q "the last record is torn" "$work/torn.err" || fail "decode_tlog.mjs did not say that the last record is torn"
node -e '
const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"))
if (!(s.torn_tail_bytes > 5)) { console.error(`run.sh: FAIL: torn tail of ${s.torn_tail_bytes} bytes`); process.exit(1) }
' "$work/torn_summary.json" || fail "the torn tail was not counted"
