#!/usr/bin/env bash
# thermolio-daemon's configuration contract: the printed default configuration is valid and complete;
# an unknown key, a wrong type or an out-of-range value exits 2 with a message naming the key and what
# is allowed.
source "$(dirname "$0")/lib.sh"
D="$BIN/thermolio-daemon"

"$D" --print-default-config > "$WORK/default.yaml"
for key in device_id site domain_id profile period_s directory level driver start_on_launch; do
  grep -q "^ *$key:" "$WORK/default.yaml" || fail "default config lacks key $key"
done
run_rc rc "$D" --config "$WORK/default.yaml" --check-config
expect_eq "$rc" 0 "the printed default configuration is valid"
cmp -s <("$D" --print-default-config) "$WORK/default.yaml" || fail "--print-default-config is not deterministic"
expect_eq "$(diff "$THERMOLIO_SOURCE_DIR/deploy/config/daemon.yaml" "$WORK/default.yaml" | grep -c '^[<>] [^#]')" "0" \
  "deploy/config/daemon.yaml matches --print-default-config (run deploy/update-docs.sh)"

# The shipped configurations are valid as they are; sim.yaml's camera needs a rig file (no rig is built in):
# the simulator's, deploy/config/sim-rig.yaml.
run_rc rc "$D" --config "$THERMOLIO_SOURCE_DIR/deploy/config/daemon.yaml" --check-config
expect_eq "$rc" 0 "deploy/config/daemon.yaml passes --check-config ($rc_OUT)"
run_rc rc "$D" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$THERMOLIO_SOURCE_DIR/deploy/config/sim-rig.yaml" --check-config
expect_eq "$rc" 0 "deploy/config/sim.yaml --rig deploy/config/sim-rig.yaml passes --check-config ($rc_OUT)"
run_rc rc "$D" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --check-config
[[ "$rc" != 0 ]] || fail "a camera without a rig file passed --check-config"
expect_contains "$rc_OUT" "rig.file" "the refusal names rig.file"
expect_contains "$rc_OUT" "--rig" "the refusal says what to do"

check_invalid() {  # YAML, text the message must contain
  printf '%b' "$1" > "$WORK/bad.yaml"
  run_rc rc "$D" --config "$WORK/bad.yaml"
  expect_eq "$rc" 2 "exit code for: $1"
  expect_contains "$rc_OUT" "$2" "message for: $1"
  expect_contains "$rc_OUT" "$WORK/bad.yaml" "message names the file for: $1"
}
check_invalid 'bogus_key: 1\n' "key 'bogus_key': unknown key"
check_invalid 'health:\n  perod_s: 1\n' "key 'health.perod_s': unknown key"
check_invalid 'health:\n  period_s: fast\n' "key 'health.period_s': value 'fast' is not a number; allowed 0.1 .. 60.0"
check_invalid 'health:\n  period_s: 0.01\n' "key 'health.period_s': value 0.01 is out of range; allowed 0.1 .. 60.0"
check_invalid 'dds:\n  domain_id: 233\n' "key 'dds.domain_id': value 233 is out of range; allowed -1 .. 232"
check_invalid 'dds:\n  domain_id: 1.5\n' "key 'dds.domain_id': value '1.5' is not an integer"
check_invalid 'log:\n  level: loud\n' "key 'log.level': value 'loud' is not allowed; one of: trace, debug, info, warn, error"
check_invalid 'device_id: "a/b"\n' "key 'device_id'"
check_invalid 'health: 3\n' "key 'health': expected a mapping"
check_invalid 'pipeline:\n  start_on_launch: yes-please\n' "not a boolean"
check_invalid 'health: [\n' "not valid YAML at line"
check_invalid 'sensors:\n  lidar:\n    broadcast_port: 70000\n' "key 'sensors.lidar.broadcast_port': value 70000 is out of range; allowed 0 .. 65535"
check_invalid 'sensors:\n  camera:\n    pixel_format: RGB8\n' "key 'sensors.camera.pixel_format': value 'RGB8' is not allowed; one of: Mono16, Mono14"
check_invalid 'sensors:\n  lidar:\n    host_address: 192.168.1\n' "key 'sensors.lidar.host_address'"
check_invalid 'sensors:\n  lidar:\n    device_addresses: [10.0.0.300]\n' "key 'sensors.lidar.device_addresses': item '10.0.0.300'"
# (A camera needs a rig file before anything else is looked at: the LIO preset reads the rig's LiDAR model.)
check_invalid "sensors:\n  camera:\n    driver: aravis\nrig:\n  file: \"$THERMOLIO_SOURCE_DIR/deploy/config/sim-rig.yaml\"\n" \
  "key 'sensors.camera.serial_number': say which camera to open"
check_invalid '- a\n- b\n' "the top level must be a mapping"

# --set KEY=VALUE reaches any key through the same schema as the file, after it.
run_rc rc "$D" --config "$WORK/default.yaml" --set lio.max_iterations=3 --set fusion.window_s=0.05 --check-config
expect_eq "$rc" 0 "--set of two keys ($rc_OUT)"
run_rc rc "$D" --config "$WORK/default.yaml" --set lio.max_iterations=99
expect_eq "$rc" 2 "exit code for --set out of range"
expect_contains "$rc_OUT" "key 'lio.max_iterations': value 99 is out of range; allowed 1 .. 50" "--set out of range"
run_rc rc "$D" --set lio.max_iterations
expect_eq "$rc" 2 "exit code for --set without ="
expect_contains "$rc_OUT" "expected KEY=VALUE" "--set without ="
run_rc rc "$D" --set no.such_key=1
expect_contains "$rc_OUT" "key 'no.such_key': unknown key" "--set of an unknown key"

run_rc rc "$D" --config "$WORK/missing.yaml"
expect_eq "$rc" 2 "exit code for a missing config file"
run_rc rc "$D" --no-such-option
expect_eq "$rc" 2 "exit code for an unknown option"
run_rc rc "$D" --help
expect_eq "$rc" 0 "--help exit code"
expect_contains "$rc_OUT" "--print-default-config" "--help lists options"
log "ok"
