#!/usr/bin/env bash
# The simulator live on the wire, the daemon's real drivers on it (deploy/config/sim.yaml), a recorder of the
# raw topics: Health shows lidar, imu and thermal streaming; the simulator stopped, Health shows the link
# lost; restarted (a new power-on), the drivers find it again by themselves, stream again and count the
# reconnect. The recording is complete and decodes independently, and the LiDAR packets' mapped host stamps
# agree with the simulator's ground truth (its true device clock and the run's realtime epoch).
# resource-lock: gige_loopback
# (GigE Vision's GVCP port 3956 and the Livox ports 55000/65000 on 127.0.0.1 are fixed: one user at a time.)
source "$(dirname "$0")/lib.sh"
T_START=$(date +%s)
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
[[ -d "$READER/node_modules" ]] || fail "tests/mcap-reader/node_modules missing: run deploy/install-deps.sh"
CTL=("$BIN/thermolio-ctl" status --device sim-rig --json --timeout 2)
# --duration 0: until SIGINT (the default, 30 s, would end a run by itself). The default true LiDAR clock
# (1234.5 s at power-on, 30 ppm fast) is far from host time: only a working clock sync maps it right.
SIM=("$BIN/thermolio-sim" --scene overpass --live --duration 0)

now_s() { echo "$EPOCHREALTIME"; }
# elapsed T: seconds from T to the daemon's stamp of the last `ctl status` reply (its time of answering).
elapsed() { python3 -c "import json; print(round(json.load(open('$WORK/status.json'))['result']['stamp_ns'] / 1e9 - $1, 2))"; }
# sensors COND: the last `ctl status` satisfies COND, a Python expression over s (sensor name -> entry).
sensors() {
  "${CTL[@]}" > "$WORK/status.json" 2>/dev/null || return 1
  python3 - "$1" "$WORK/status.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[2]))
s = {e["name"]: e for e in d["result"]["sensors"]}
sys.exit(0 if eval(sys.argv[1], {"s": s}) else 1)
PY
}
show() { python3 -c "
import json,sys
for e in json.load(open('$WORK/status.json'))['result']['sensors']:
    print('   ', e['name'], e['state'], round(e['rate_hz'], 1), 'Hz, received', e['received'], 'dropped', e['dropped'], 'reconnects', e['reconnects'], '|', e.get('detail', ''))"; }
STREAMING="all(s[n]['state'] == 'streaming' for n in ('lidar', 'imu', 'thermal'))"
# Rates: about 2500 packets/s, 200 Hz and 50 Hz; tolerant lower bounds, the machine may be loaded.
RATES="s['lidar']['rate_hz'] > 1500 and s['imu']['rate_hz'] > 100 and s['thermal']['rate_hz'] > 5"

log "simulator (run 1), daemon, recorder"
start sim1 "${SIM[@]}" --truth "$WORK/truth1"
start daemon "$BIN/thermolio-daemon" -c "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" \
  --rig "$THERMOLIO_SOURCE_DIR/deploy/config/sim-rig.yaml"
start rec "$BIN/thermolio-record" --output "$WORK/rec" --topics raw/lidar,raw/imu,raw/thermal --status-interval-s 0
t0=$(now_s)
wait_until 25 "lidar, imu and thermal streaming" sensors "$STREAMING"
log "all three streaming $(elapsed "$t0") s after start"
wait_until 10 "rates above lidar 1500/s, imu 100 Hz, thermal 5 Hz" sensors "$STREAMING and $RATES"
show
sleep 2  # a few seconds of data to check the time mapping on

log "simulator stopped: the drivers report the link gone"
t_stop=$(now_s)
kill -INT "$(pid_of sim1)"
# Stall timeouts are 0.5 s (sim.yaml); the bound leaves room for a loaded machine and the status round trip.
wait_until 3 "lidar and thermal no longer streaming" sensors "s['lidar']['state'] != 'streaming' and s['thermal']['state'] != 'streaming'"
log "not streaming $(elapsed "$t_stop") s after SIGINT to the simulator"
show
wait_exit sim1 10; expect_eq "$STOP_RC" 0 "simulator 1 exit code"
# LOST once the driver's reconnect_after_s / lost_timeout_s (3 s each in sim.yaml) pass without data.
wait_until 10 "lidar and thermal lost" sensors "s['lidar']['state'] == 'lost' and s['thermal']['state'] == 'lost'"
log "lost $(elapsed "$t_stop") s after SIGINT"
show
expect_eq "$(python3 -c "import json; print(json.load(open('$WORK/status.json'))['result']['state'])")" running "daemon state"

log "simulator restarted (a new power-on): the drivers recover by themselves"
[[ -s "$WORK/truth1/run.yaml" ]] || fail "simulator 1 wrote no ground truth"
start sim2 "${SIM[@]}" --truth "$WORK/truth2"
t_restart=$(now_s)
wait_until 25 "streaming again" sensors "$STREAMING and s['lidar']['reconnects'] >= 1 and s['thermal']['reconnects'] >= 1"
log "streaming again $(elapsed "$t_restart") s after the restart"
wait_until 10 "rates after the restart" sensors "$STREAMING and $RATES"
show
sleep 2

log "stop everything ($(( $(date +%s) - T_START )) s)"
# The daemon first, while its sensors are still there (as an operator would); then the recorder; the
# simulator last (it writes the second run's truth as it exits).
stop_and_wait daemon INT 10; expect_eq "$STOP_RC" 0 "daemon exit code"
log "daemon stopped in $STOP_SECONDS s"
stop_and_wait rec INT 10; expect_eq "$STOP_RC" 0 "recorder exit code"
stop_and_wait sim2 INT 10; expect_eq "$STOP_RC" 0 "simulator 2 exit code"

log "the recording: complete, raw topics present, every raw message decodes independently"
files=("$WORK"/rec/*.mcap)
expect_eq "${#files[@]}" 1 "recorded files"
node "$READER/check-mcap.mjs" "${files[0]}" --json > "$WORK/check.json" || fail "@mcap/core: $(head -c 1500 "$WORK/check.json")"
expect_eq "$(json "d['files'][0]['complete']" < "$WORK/check.json")" True "file closed with summary and footer"
count() { json "d['files'][0]['topics'].get('thermolio/raw/$1', {}).get('messageCount', 0)" < "$WORK/check.json"; }
log "recorded: raw/lidar $(count lidar), raw/imu $(count imu), raw/thermal $(count thermal)"
(( $(count lidar) > 5000 )) || fail "raw/lidar: $(count lidar) packets (at least 2 s at 2500/s expected)"
(( $(count imu) > 400 )) || fail "raw/imu: $(count imu) samples"
(( $(count thermal) > 20 )) || fail "raw/thermal: $(count thermal) frames"
for t in lidar imu thermal; do
  n=$(node "$READER/fields-mcap.mjs" "${files[0]}" --topic thermolio/raw/$t --fields stamp_ns,device_stamp_ns,receive_ns \
        --out "$WORK/$t.jsonl") || fail "decoding raw/$t with @foxglove/omgidl-serialization"
  expect_eq "$n" "$(count $t)" "raw/$t messages decoded"
done

log "time mapping vs the simulator's truth: each mapped stamp vs the true host time of its device stamp"
# true host time = the run's epoch + the true time of the device stamp through the true device clock
# (sim/rig DeviceClockTruth::true_time_s, the truth folder's clocks.yaml). LiDAR packets (stamp of the first shot) and IMU samples: within 2 ms
# median, 20 ms at the 99th percentile. Thermal frames: the simulator renders each frame a period ahead, so
# a frame leaves right after its instant and the receive times that the camera's clock sync pairs with the
# device stamps trail them by the 650 kB transfer only (medians of 1-5 ms seen on a quiet machine). Under
# load (ctest -j2 beside other tests) the camera wakes late, frames are rendered on demand and leave a
# render later (medians of 13-22 ms, tails past 100 ms seen): 60 ms median and 250 ms at the 99th
# percentile still tell a right mapping from an offset or drift error, which would be off by seconds.
python3 - "$WORK" > "$WORK/mapping.txt" <<'PY' || { cat "$WORK/mapping.txt"; fail "time mapping"; }
import json, sys
work = sys.argv[1]
def mini_yaml(path):
    # The nested "key: value" maps of run.yaml and clocks.yaml (no PyYAML needed on the test machine).
    root, stack = {}, [(-1, None)]
    stack[0] = (-1, root)
    for line in open(path):
        text = line.split(" #")[0].rstrip()
        if not text.strip() or text.lstrip().startswith("#"):
            continue
        indent = len(text) - len(text.lstrip())
        key, _, value = text.strip().partition(":")
        while stack[-1][0] >= indent:
            stack.pop()
        value = value.strip()
        if value == "":
            stack[-1][1][key] = {}
            stack.append((indent, stack[-1][1][key]))
        else:
            stack[-1][1][key] = value.strip('"')
    return root
def truth(folder, sensor):
    run = mini_yaml(f"{work}/{folder}/run.yaml")
    clock = mini_yaml(f"{work}/{folder}/clocks.yaml")[sensor]
    return int(run["epoch_ns"]), float(clock["offset_s"]), float(clock["drift_ppm"])
ok = True
for topic, sensor, median_ms, p99_ms, at_least in (("lidar", "lidar", 2, 20, 2000), ("imu", "lidar", 2, 20, 150),
                                                   ("thermal", "camera", 60, 250, 10)):
    rows = [[int(x) for x in json.loads(l)] for l in open(f"{work}/{topic}.jsonl")]
    runs = [truth("truth1", sensor), truth("truth2", sensor)]
    assert runs[0][0] < runs[1][0], "run 2 powered on after run 1"
    for i, (epoch, offset, drift) in enumerate(runs):
        end = runs[i + 1][0] if i + 1 < len(runs) else None
        # A sample belongs to the run that was powered on when it was received; the first second of each
        # run is left out: the clock sync is locking (stamps are receive times until then).
        mine = [r for r in rows if r[2] >= epoch + 1_000_000_000 and (end is None or r[2] < end)]
        err = sorted(abs(r[0] - (epoch + (r[1] / 1e9 - offset) / (1 + drift * 1e-6) * 1e9)) / 1e6 for r in mine)
        if len(err) < at_least:
            print(f"{topic} run {i + 1}: only {len(err)} samples after the first second"); ok = False; continue
        median, p99, worst = err[len(err) // 2], err[int(len(err) * 0.99)], err[-1]
        good = median < median_ms and p99 < p99_ms
        ok &= good
        print(f"{topic} run {i + 1}: {len(err)} samples, true clock {offset:.4f} s + {drift} ppm: |error| median "
              f"{median:.3f} ms, 99th percentile {p99:.3f} ms, max {worst:.3f} ms "
              f"({'ok' if good else 'TOO LARGE'}: bounds {median_ms} / {p99_ms} ms)")
sys.exit(0 if ok else 1)
PY
while read -r line; do log "$line"; done < "$WORK/mapping.txt"
log "ok ($(( $(date +%s) - T_START )) s)"
