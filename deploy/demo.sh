#!/usr/bin/env bash
# The main job on this machine, end to end: installs what is needed, builds, then runs the simulated rig
# live on loopback (thermolio-sim --live: a Livox Avia emulator and a GigE Vision thermal camera), the
# daemon with its real drivers on it (deploy/config/sim.yaml), and a recorder of everything it publishes,
# raw sensor topics included, on a private loopback DDS domain. Shows the sensors' health as it streams,
# stops everything cleanly and describes what was recorded. Leaves its files in out/demo/.
#   THERMOLIO_DEMO_BUILD_DIR  build folder (default: build/)
#   THERMOLIO_DEMO_SECONDS    how long to stream (default: 20)
# The simulator uses fixed ports on 127.0.0.1 (GigE Vision 3956, Livox 55000/65000): one demo at a time.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$top/deploy/install-deps.sh" >/dev/null
echo "== building (first build takes a few minutes; later ones are incremental)"
out="$top/out/demo"
build="${THERMOLIO_DEMO_BUILD_DIR:-$top/build}"
seconds="${THERMOLIO_DEMO_SECONDS:-20}"
rm -rf "$out" && mkdir -p "$out"
if ! THERMOLIO_TARGETS="thermolio-sim thermolio-daemon thermolio-record thermolio-ctl" "$top/deploy/build.sh" "$build" \
     >"$out/build.log" 2>&1; then
  tail -n 40 "$out/build.log"; echo "demo: the build failed (log: $out/build.log)"; exit 1
fi
bin="$build/bin"

domain=$(( 150 + RANDOM % 50 ))
export CYCLONEDDS_URI="file://$top/deploy/cyclonedds/loopback.xml,<Domain Id=\"$domain\"/>"
declare -A pids=()
# stop NAME: SIGINT (each program closes its files), then wait for it; SIGKILL after 15 s.
stop() {
  local pid="${pids[$1]:-}"
  [[ -n "$pid" ]] || return 0
  kill -INT "$pid" 2>/dev/null || true
  for _ in $(seq 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  unset "pids[$1]"
}
cleanup() { for name in rec daemon sim; do stop "$name"; done; }
trap cleanup EXIT
alive() { kill -0 "${pids[$1]}" 2>/dev/null || { echo "demo: $1 exited early; its log:"; tail -n 20 "$out/$1.log"; exit 1; }; }

echo "== DDS domain $domain on loopback (deploy/cyclonedds/loopback.xml)"
# deploy/config/sim.yaml as it is, with the daemon's own output folder inside out/demo.
{ cat "$top/deploy/config/sim.yaml"; printf 'output:\n  directory: "%s"\n' "$out/rig"; } > "$out/daemon.yaml"

echo "== thermolio-sim --scene overpass --live   (Livox Avia emulator + GigE Vision camera TLSIM0001 on 127.0.0.1)"
"$bin/thermolio-sim" --scene overpass --live --duration 0 --truth "$out/truth" >"$out/sim.log" 2>&1 & pids[sim]=$!
echo "== thermolio-daemon -c deploy/config/sim.yaml   (real Livox and Aravis drivers, raw topics published)"
"$bin/thermolio-daemon" --config "$out/daemon.yaml" >"$out/daemon.log" 2>&1 & pids[daemon]=$!
echo "== thermolio-record --raw   (every topic, raw sensor streams included)"
"$bin/thermolio-record" --output "$out/recordings" --raw --status-interval-s 0 >"$out/rec.log" 2>&1 & pids[rec]=$!

ctl() { "$bin/thermolio-ctl" "$@"; }
for _ in $(seq 100); do ctl status --device sim-rig --timeout 1 >/dev/null 2>&1 && break; sleep 0.2; done
for name in sim daemon rec; do alive "$name"; done
echo; echo "\$ thermolio-ctl list"; ctl list

# Health as it goes: the drivers find the simulated sensors within a few seconds, then stream.
shows=5
for i in $(seq "$shows"); do
  sleep "$(( seconds / shows ))"
  for name in sim daemon rec; do alive "$name"; done
  echo; echo "\$ thermolio-ctl status --device sim-rig      # after $(( i * seconds / shows )) s"
  ctl status --device sim-rig || true
done

echo; echo "== stopping: recorder, daemon, simulator (SIGINT: files closed, ground truth written)"
stop rec
echo "\$ thermolio-ctl shutdown --device sim-rig"; ctl shutdown --device sim-rig || true
for _ in $(seq 100); do kill -0 "${pids[daemon]}" 2>/dev/null || break; sleep 0.1; done
stop daemon
stop sim

echo; echo "== the recording (thermolio-record info)"
"$bin/thermolio-record" info "$out"/recordings/*.mcap
echo; echo "== files in $out"
(cd "$out" && find . -type f | sort | sed 's/^/  /')
cat <<EOF

== where to look next
  $out/recordings/   the MCAP recording: open it in Foxglove Studio, or replay it through the daemon:
                     thermolio-daemon --config /dev/null --device-id sim-rig --replay FILE --raw --start
  $out/truth/        the simulator's ground truth (true trajectory in TUM format, rig, true clocks)
  $out/*.log         what each program said (sim.log, daemon.log, rec.log, build.log)
EOF
