#!/usr/bin/env bash
# The gateway (thermolio-view) benchmarks of issue 12 §5, with stock WebSocket clients (client.mjs, npm `ws`):
#   1. latency publish -> page, p50/p99, split at the gateway (DDS -> gateway, gateway -> client), with a
#      stand-in rig whose samples are stamped at the write (bench_view_publisher stream: Mid-70 scans + poses),
#      next to Cyclone's ddsperf one-way at the same sizes in the same run; the gateway's CPU for it, 0 and 3
#      clients
#   2. the real rig: thermolio-daemon (deploy/config/sim.yaml with the raw topics off, as deploy/demo.sh) on the
#      simulated overpass walk + thermolio-view: the gateway's CPU with 0 and 3 clients after the late-join
#      burst, and per-client Mbit/s by message type (cross-checked with /api/clients). Avia: thermolio-sim --live
#      and the daemon's real drivers; Mid-70: the simulator's recording replayed by the daemon in real time
#      (the live simulator gives a Mid-70 no IMU; see below)
#   3. late join of a 1.5 M-voxel model (bench_view_publisher model: transient-local map tiles): connect ->
#      `model` end with every tile, on loopback and over an emulated link (network namespace + veth, tbf
#      20 Mbit/s both ways, 2 % random input loss by nftables in the client's namespace), alone and with the
#      Mid-70 stream running
# Prints figures; never fails on time. Builds nothing: the programs come from build/bin.
# Usage: tests/bench/view/run.sh [--quick] [--seconds S] [--only latency,live,latejoin] [--voxels N]
#                                 [--avia-replay] [--wait-sim-s S]
#   --quick         shorter windows (about 3 minutes in all instead of about 5)
#   --seconds S     measuring window of each CPU/bandwidth step (default 20, quick 8)
#   --only LIST     run only these parts
#   --voxels N      voxels of the late-join model (default 1500000)
#   --avia-replay   the Avia from a recording too, not live (no simulator ports needed)
#   --wait-sim-s S  how long to wait for another thermolio-sim to end before replaying the Avia (default 120)
# THERMOLIO_BIN: the programs' folder (default build/bin). The live Avia needs the simulator's fixed ports (GVCP
# 3956, Livox 55000/65000 on 127.0.0.1). The emulated link needs root, ip, tc and nft (Debian nftables).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/../../.." && pwd)"
bin="${THERMOLIO_BIN:-$top/build/bin}"
seconds=20 warmup=6 repeats=3 only="latency,live,latejoin" voxels=1500000 quick=0 wait_sim_s=120 avia_replay=0
while (( $# )); do
  case "$1" in
    --quick) quick=1 seconds=8 warmup=4 repeats=2 ;;
    --seconds) seconds="$2"; shift ;;
    --only) only="$2"; shift ;;
    --voxels) voxels="$2"; shift ;;
    --avia-replay) avia_replay=1 ;;
    --wait-sim-s) wait_sim_s="$2"; shift ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1 (--help)" >&2; exit 2 ;;
  esac
  shift
done
wants() { [[ ",$only," == *",$1,"* ]]; }
for p in thermolio-view thermolio-sim thermolio-daemon bench_view_publisher; do
  [[ -x "$bin/$p" ]] || { echo "run.sh: $bin/$p missing (deploy/build.sh builds it)" >&2; exit 1; }
done
if [[ ! -d "$here/node_modules/ws" ]]; then
  (cd "$here" && npm ci --no-audit --no-fund >/dev/null) || { echo "run.sh: npm ci in $here failed" >&2; exit 1; }
fi

work="$(mktemp -d /tmp/thermolio-bench-view.XXXXXX)"
mkdir -p "$work/web"
echo '<!doctype html><title>bench</title>' > "$work/web/index.html"  # the gateway wants a web app; none is timed
# ...but for the late join in Chromium (part 3), where the web app as built is what is timed.
app="${THERMOLIO_WEB_ROOT:-$(dirname "$bin")/share/thermolio/web}"
# A private DDS domain, claimed as tests/integration/lib.sh claims it (a lock held on fd 9 while we run).
domain=""
for try in $(seq 0 199); do
  candidate=$(( 1 + ($$ + RANDOM + try) % 200 ))
  exec 9> "/tmp/thermolio-dds-domain-$candidate.lock"
  if flock -n 9; then domain=$candidate; break; fi
  exec 9>&-
done
[[ -n "$domain" ]] || { echo "run.sh: no free DDS domain" >&2; exit 1; }
export CYCLONEDDS_URI="file://$top/deploy/cyclonedds/loopback.xml,<Domain Id=\"$domain\"/>"

declare -A pids=()
netns="" veth=""
start() { local name="$1"; shift; "$@" >"$work/$name.out" 2>"$work/$name.log" & pids[$name]=$!; }
# stop NAME: SIGINT (each program closes cleanly), SIGKILL after 10 s.
stop() {
  local pid="${pids[$1]:-}"
  [[ -n "$pid" ]] || return 0
  kill -INT "$pid" 2>/dev/null || true
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  unset "pids[$1]"
}
cleanup() {
  for name in "${!pids[@]}"; do stop "$name"; done
  [[ -n "$netns" ]] && ip netns del "$netns" 2>/dev/null || true
  [[ -n "$veth" ]] && ip link del "$veth" 2>/dev/null || true
  if [[ -n "${keep_work:-}" ]]; then echo "run.sh: logs kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM
alive() { kill -0 "${pids[$1]}" 2>/dev/null || { keep_work=1; echo "run.sh: $1 exited; its log:"; tail -n 20 "$work/$1.log"; exit 1; }; }

# gateway ADDRESS: starts thermolio-view on ADDRESS, port chosen by the system; sets gw_port.
gateway() {  # ADDRESS [WEB_ROOT]
  start view "$bin/thermolio-view" --bind "$1" --port 0 --web-root "${2:-$work/web}"
  gw_port=""
  for _ in $(seq 100); do
    gw_port=$(grep -o "http://$1:[0-9]*" "$work/view.out" 2>/dev/null | head -1 | sed 's/.*://') && [[ -n "$gw_port" ]] && break
    sleep 0.1
  done
  [[ -n "$gw_port" ]] || { alive view; echo "run.sh: thermolio-view printed no URL" >&2; exit 1; }
}
client() { node "$here/client.mjs" "$@"; }
rigs() { curl -sf "http://$1:$gw_port/api/rigs"; }

echo "thermolio-view benchmarks: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), DDS domain $domain," \
     "window ${seconds} s after ${warmup} s, $(cd "$top" && git rev-parse --short HEAD 2>/dev/null || echo '?')"

# ---- 1. latency and CPU with the stand-in rig ---------------------------------------------------------------
if wants latency; then
  echo; echo "== 1. stand-in rig (bench_view_publisher stream: Mid-70 scans 10 Hz + poses 50 Hz, stamped at the write)"
  "$bin/bench_view_publisher" ddsperf --domain "$domain" --size 400 --seconds $(( quick ? 4 : 6 )) > "$work/ddsperf-pose.json"
  "$bin/bench_view_publisher" ddsperf --domain "$domain" --size 31000 --seconds $(( quick ? 4 : 6 )) > "$work/ddsperf-scan.json"
  gateway 127.0.0.1
  start pub "$bin/bench_view_publisher" stream --seconds $(( 3 * (warmup + seconds) + 10 ))
  client stream --url "ws://127.0.0.1:$gw_port/ws" --clients 0 --warmup-s "$warmup" --seconds "$seconds" \
    --gateway-pid "${pids[view]}" > "$work/synthetic-0.json"
  client stream --url "ws://127.0.0.1:$gw_port/ws" --clients 3 --warmup-s "$warmup" --seconds "$seconds" \
    --gateway-pid "${pids[view]}" > "$work/synthetic-3.json"
  # The same stream received in headless Chromium: the browser's own receive path.
  browser_latency=""
  if [[ -x "${THERMOLIO_CHROMIUM:-/usr/bin/chromium}" ]]; then
    node "$here/latency-chromium.mjs" --url "http://127.0.0.1:$gw_port/" --seconds "$seconds" --json \
      > "$work/chromium-latency.json" 2> "$work/chromium-latency.log" && browser_latency="$work/chromium-latency.json"
  fi
  stop pub; stop view
  python3 "$here/report.py" latency "$work/synthetic-0.json" "$work/synthetic-3.json" "$work/pub.out" \
    "$work/ddsperf-pose.json" "$work/ddsperf-scan.json" $browser_latency
fi

# ---- 2. the real rig: simulator + daemon ---------------------------------------------------------------------
# The Avia live: thermolio-sim --live and the daemon's real Livox and Aravis drivers. The Mid-70 has no built-in
# IMU and the live simulator serves no other (its --imu external is record-only), so the Mid-70 rig is the
# simulator's recording (--imu external) replayed by the daemon in real time (--replay-rate 1): the same
# pipeline, LIO, fusion and publishers, fed from the file instead of the drivers. `--avia-replay` (or a
# simulator that stays busy for --wait-sim-s) replays the Avia the same way.
if wants live; then
  echo; echo "== 2. thermolio-sim + thermolio-daemon (deploy/config/sim.yaml, raw topics off) + thermolio-view"
  sed 's/^  publish: true .*$/  publish: false/' "$top/deploy/config/sim.yaml" > "$work/daemon.yaml"
  printf 'output:\n  directory: "%s"\n' "$work/rig" >> "$work/daemon.yaml"
  live_results=()
  replay_s=$(( 2 * seconds + warmup + 14 ))
  for lidar in mid70 avia; do
    source=replay
    if [[ $lidar == avia && $avia_replay == 0 ]]; then
      for _ in $(seq "$wait_sim_s"); do pgrep -x thermolio-sim >/dev/null || break; sleep 1; done
      if pgrep -x thermolio-sim >/dev/null; then
        echo "   (another thermolio-sim holds the simulator's fixed ports after ${wait_sim_s} s: the Avia is replayed)"
      else
        source=live
      fi
    fi
    if [[ $source == live ]]; then
      start sim "$bin/thermolio-sim" --scene overpass --trajectory walk --live --duration 0 --lidar "$lidar" \
        --truth "$work/truth-$lidar"
      for _ in $(seq 100); do [[ -s "$work/truth-$lidar/rig.yaml" ]] && break; sleep 0.1; done
      alive sim
      rig="$work/truth-$lidar/rig.yaml"
      start daemon "$bin/thermolio-daemon" --config "$work/daemon.yaml" --rig "$rig"
    else
      echo "   recording ${replay_s} s of the $lidar walk (thermolio-sim --record, as fast as it goes) ..."
      imu=builtin; [[ $lidar == mid70 ]] && imu=external
      "$bin/thermolio-sim" --scene overpass --trajectory walk --lidar "$lidar" --imu "$imu" --duration "$replay_s" \
        --record "$work/$lidar.mcap" > "$work/record-$lidar.log" 2>&1
      rig="$work/$lidar.mcap.truth/rig.yaml"
      start daemon "$bin/thermolio-daemon" --config "$work/daemon.yaml" --rig "$rig" --replay "$work/$lidar.mcap" \
        --replay-rate 1
    fi
    gateway 127.0.0.1
    # Until the rig tracks and its model grows (scans and tiles flow), at most 40 s.
    for _ in $(seq 80); do
      rigs 127.0.0.1 2>/dev/null | python3 -c 'import json,sys; r=json.load(sys.stdin); sys.exit(0 if r and r[0]["lio_status"] in ("tracking","degenerate") and r[0]["model"]["tiles"] > 0 else 1)' && break
      sleep 0.5
    done
    for name in daemon view; do alive "$name"; done
    client stream --url "ws://127.0.0.1:$gw_port/ws" --clients 0 --warmup-s 1 --seconds "$seconds" \
      --gateway-pid "${pids[view]}" > "$work/live-$lidar-0.json"
    client stream --url "ws://127.0.0.1:$gw_port/ws" --clients 3 --warmup-s "$warmup" --seconds "$seconds" \
      --gateway-pid "${pids[view]}" > "$work/live-$lidar-3.json"
    rigs 127.0.0.1 > "$work/live-$lidar-rigs.json" || true
    stop view; stop daemon; stop sim
    rm -f "$work/$lidar.mcap"
    live_results+=("$lidar ($source)" "$work/live-$lidar-0.json" "$work/live-$lidar-3.json" "$work/live-$lidar-rigs.json")
  done
  python3 "$here/report.py" live "${live_results[@]}"
fi

# ---- 3. late join of a large model ---------------------------------------------------------------------------
if wants latejoin; then
  echo; echo "== 3. late join of a $voxels-voxel model (bench_view_publisher model: transient-local map tiles)"
  address=127.0.0.1
  if [[ $(id -u) == 0 ]] && command -v nft >/dev/null && command -v tc >/dev/null; then
    # The client's namespace behind a veth pair on a private /30; the gateway listens on the root side's
    # address (which a client of the root namespace reaches through loopback).
    netns="tlvb-$$" veth="tlvb$$a"
    octet=$(( RANDOM % 250 ))
    address="10.213.$octet.1"
    ip netns add "$netns"
    ip link add "$veth" type veth peer name "tlvb$$b"
    ip link set "tlvb$$b" netns "$netns"
    ip addr add "$address/30" dev "$veth" && ip link set "$veth" up
    ip -n "$netns" addr add "10.213.$octet.2/30" dev "tlvb$$b"
    ip -n "$netns" link set "tlvb$$b" up && ip -n "$netns" link set lo up
    tc qdisc add dev "$veth" root tbf rate 20mbit burst 32kbit latency 400ms
    ip netns exec "$netns" tc qdisc add dev "tlvb$$b" root tbf rate 20mbit burst 32kbit latency 400ms
    printf 'table inet tlvb {\n chain input {\n  type filter hook input priority 0; policy accept;\n  numgen random mod 100 < 2 counter drop\n }\n}\n' |
      ip netns exec "$netns" nft -f -
  else
    echo "   (no emulated link: it needs root, tc and nft (Debian nftables); loopback only)"
  fi
  chromium_too=0
  [[ -f "$app/index.html" && -x "${THERMOLIO_CHROMIUM:-/usr/bin/chromium}" ]] && chromium_too=1
  (( chromium_too )) || echo "   (no Chromium join: needs $app (built web app) and Debian's chromium)"
  gateway "$address" "$( (( chromium_too )) && echo "$app" || echo "$work/web")"
  start model "$bin/bench_view_publisher" model --voxels "$voxels"
  for _ in $(seq 240); do
    got=$(rigs "$address" 2>/dev/null | python3 -c 'import json,sys; r=json.load(sys.stdin); print(r[0]["model"]["voxels"] if r else 0)' || echo 0)
    (( got >= voxels )) && break
    alive model; sleep 0.5
  done
  (( got >= voxels )) || { keep_work=1; echo "run.sh: the gateway holds $got of $voxels voxels after 120 s" >&2; exit 1; }
  client latejoin --url "ws://$address:$gw_port/ws" --repeats "$repeats" > "$work/join-loopback.json"
  results=(loopback "$work/join-loopback.json")
  chromium=()
  if (( chromium_too )); then
    node "$here/latejoin-chromium.mjs" --url "http://$address:$gw_port/" --repeats "$repeats" --json \
      > "$work/chromium-loopback.json" 2>"$work/chromium-loopback.log"
    chromium=(loopback "$work/chromium-loopback.json")
  fi
  if [[ -n "$netns" ]]; then
    ip netns exec "$netns" node "$here/client.mjs" latejoin --url "ws://$address:$gw_port/ws" --repeats "$repeats" \
      > "$work/join-link.json"
    results+=("20 Mbit/s, 2 % loss" "$work/join-link.json")
    if (( chromium_too )); then
      ip netns exec "$netns" node "$here/latejoin-chromium.mjs" --url "http://$address:$gw_port/" --repeats "$repeats" \
        --json > "$work/chromium-link.json" 2>"$work/chromium-link.log"
      chromium+=("20 Mbit/s, 2 % loss" "$work/chromium-link.json")
    fi
    start pub "$bin/bench_view_publisher" stream --seconds 600
    sleep 2
    ip netns exec "$netns" node "$here/client.mjs" latejoin --url "ws://$address:$gw_port/ws" --repeats "$repeats" \
      > "$work/join-link-live.json"
    stop pub
    results+=("20 Mbit/s, 2 % loss, Mid-70 live" "$work/join-link-live.json")
    ip netns exec "$netns" nft list ruleset > "$work/nft.txt"
  fi
  python3 "$here/report.py" latejoin "$work/model.out" "$work/nft.txt" "${results[@]}"
  (( ${#chromium[@]} )) && python3 "$here/report.py" chromium "${chromium[@]}"
  stop model; stop view
fi
echo; echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
