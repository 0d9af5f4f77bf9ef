#!/usr/bin/env bash
# The main job on this machine, end to end: installs what is needed, builds, then runs a simulated thermal
# inspection of the overpass live on loopback — thermolio-sim --live (a Livox Avia emulator and a GigE Vision
# thermal camera), the daemon with its real drivers on it (LIO + thermal fusion), a recorder of everything
# the daemon publishes, and the live viewer (thermolio-view: open its URL in a browser while the walk runs) —
# for about a minute of walking under the deck, then asks the rig to save its model and turns it into the
# files an engineer takes away. Leaves in out/:
#   overpass-thermal.ply   the 3D temperature model (binary PLY, per-voxel temperature and statistics)
#   overpass-thermal.las   the same model as LAS 1.4 (temperature in an extra-bytes field, iron colours)
#   overpass-thermal.png   a rendered view of the model with a temperature colour bar and a scale bar
#   viewer.png             the live viewer near the end of the walk, as headless Chromium showed it
#   overpass-foxglove.mcap the recording with Foxglove's own channels beside ours (thermolio-analyze foxglove)
#   trajectory.tum         the rig's trajectory (TUM: stamp x y z qx qy qz qw)
#   thermolio-*.mcap       the recording of the rig's topics (pose, thermal clouds, map tiles, health)
#   logs/                  what each program said, the daemon's save folder, the simulator's ground truth
#   THERMOLIO_DEMO_BUILD_DIR  build folder (default: build/)
#   THERMOLIO_DEMO_SECONDS    how long to walk (default: 60)
#   THERMOLIO_DEMO_VIEW_PORT  the viewer's port (default: 8080); it listens on every interface, so a tablet on
#                             the same network can watch too
# The simulator uses fixed ports on 127.0.0.1 (GigE Vision 3956, Livox 55000/65000): one demo at a time.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
started=$SECONDS
"$top/deploy/install-deps.sh" >/dev/null
echo "== building (first build takes a few minutes; later ones are incremental)"
out="$top/out"
logs="$out/logs"
build="${THERMOLIO_DEMO_BUILD_DIR:-$top/build}"
seconds="${THERMOLIO_DEMO_SECONDS:-60}"
rm -rf "$out" && mkdir -p "$logs"
if ! THERMOLIO_TARGETS="thermolio-sim thermolio-daemon thermolio-record thermolio-ctl thermolio-analyze thermolio-view thermolio-view-web" \
     "$top/deploy/build.sh" "$build" >"$logs/build.log" 2>&1; then
  tail -n 40 "$logs/build.log"; echo "demo: the build failed (log: $logs/build.log)"; exit 1
fi
bin="$build/bin"
built=$SECONDS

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
cleanup() { for name in shot view rec daemon sim; do stop "$name"; done; }
trap cleanup EXIT
alive() { kill -0 "${pids[$1]}" 2>/dev/null || { echo "demo: $1 exited early; its log:"; tail -n 20 "$logs/$1.log"; exit 1; }; }

echo "== DDS domain $domain on loopback (deploy/cyclonedds/loopback.xml)"
# deploy/config/sim.yaml with the raw sensor topics off (the recording keeps what the rig computed, not
# 33 MB/s of raw frames) and the daemon's output folder inside out/logs.
sed 's/^  publish: true .*$/  publish: false/' "$top/deploy/config/sim.yaml" > "$logs/daemon.yaml"
printf 'output:\n  directory: "%s"\n' "$logs/rig" >> "$logs/daemon.yaml"

echo "== thermolio-sim --scene overpass --trajectory walk --live   (Livox Avia emulator + GigE Vision camera on 127.0.0.1)"
"$bin/thermolio-sim" --scene overpass --trajectory walk --live --duration 0 --truth "$logs/truth" \
  >"$logs/sim.log" 2>&1 & pids[sim]=$!
# The simulator states the rig it simulates at once: the daemon takes it as the rig's calibration (a real rig
# has its calibrated rig file; thermolio-calib makes one).
for _ in $(seq 100); do [[ -s "$logs/truth/rig.yaml" ]] && break; sleep 0.1; done
alive sim
echo "== thermolio-daemon -c deploy/config/sim.yaml --rig truth/rig.yaml   (real Livox and Aravis drivers, LIO, thermal fusion)"
"$bin/thermolio-daemon" --config "$logs/daemon.yaml" --rig "$logs/truth/rig.yaml" >"$logs/daemon.log" 2>&1 & pids[daemon]=$!
echo "== thermolio-record   (pose, thermal clouds, map tiles, health)"
"$bin/thermolio-record" --output "$logs/recording" --status-interval-s 0 >"$logs/rec.log" 2>&1 & pids[rec]=$!

view_port="${THERMOLIO_DEMO_VIEW_PORT:-8080}"
# The page may command the rig (start, stop, save) with this token; without one it would be read-only.
head -c 12 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$logs/operator-token"
echo "== thermolio-view --port $view_port   (the live viewer: open the URL below in a browser)"
"$bin/thermolio-view" --port "$view_port" --operator-token-file "$logs/operator-token" >"$logs/view.log" 2>&1 & pids[view]=$!
for _ in $(seq 50); do grep -q "open http" "$logs/view.log" && break; sleep 0.1; done
alive view
grep "open http" "$logs/view.log" | sed 's/^ */   /'
echo "   (commands from the page need the operator token in $logs/operator-token)"

ctl() { "$bin/thermolio-ctl" "$@"; }
for _ in $(seq 100); do ctl status --device sim-rig --timeout 1 >/dev/null 2>&1 && break; sleep 0.2; done
for name in sim daemon rec view; do alive "$name"; done

# Progress as it goes: the sensors' health, the LIO state and the size of the model.
shows=4
for i in $(seq "$shows"); do
  sleep "$(( seconds / shows ))"
  for name in sim daemon rec view; do alive "$name"; done
  echo; echo "\$ thermolio-ctl status --device sim-rig      # after $(( i * seconds / shows )) s of walking"
  ctl status --device sim-rig || true
  if (( i == shows - 1 )); then
    # The last quarter of the walk: a headless Chromium opens the viewer like a tablet would and keeps a
    # screenshot of the live page once it has drawn the whole model.
    echo "== headless Chromium on http://127.0.0.1:$view_port/ -> out/viewer.png"
    node "$top/tests/browser/screenshot.mjs" "http://127.0.0.1:$view_port/" "$out/viewer.png" \
      >"$logs/screenshot.log" 2>&1 & pids[shot]=$!
  fi
done
if [[ -n "${pids[shot]:-}" ]]; then
  if wait "${pids[shot]}"; then echo "   $(tail -n 1 "$logs/screenshot.log")"; else echo "   no viewer.png: $(tail -n 3 "$logs/screenshot.log")"; fi
  unset "pids[shot]"
fi

echo; echo "\$ thermolio-ctl save --device sim-rig --name overpass      # the rig writes its model and trajectory"
ctl save --device sim-rig --name overpass
saved="$logs/rig/overpass"

echo; echo "== stopping: viewer, recorder, daemon, simulator (SIGINT: files closed, ground truth written)"
stop view
stop rec
ctl shutdown --device sim-rig >/dev/null || true
for _ in $(seq 100); do kill -0 "${pids[daemon]}" 2>/dev/null || break; sleep 0.1; done
stop daemon
stop sim

echo; echo "== the model: exports and a rendered view (thermolio-analyze)"
analyze() { echo "\$ thermolio-analyze $*"; "$bin/thermolio-analyze" "$@"; }
cp "$saved/map.ply" "$out/overpass-thermal.ply"
cp "$saved/trajectory.tum" "$out/trajectory.tum"
analyze export --map "$saved/map.tlmap" --out "$out/overpass-thermal.las" --colormap iron
analyze render --map "$saved/map.tlmap" --out "$out/overpass-thermal.png" --title "Overpass, simulated walk ($seconds s)"
mv "$logs"/recording/*.mcap "$out/"
recording=("$out"/thermolio-*.mcap)
analyze foxglove "${recording[0]}" "$out/overpass-foxglove.mcap" --map final
summary="$("$bin/thermolio-analyze" export --map "$saved/map.tlmap" --out "$logs/model.csv" --json)"

echo; echo "== the recording (thermolio-record info)"
"$bin/thermolio-record" info "$out"/*.mcap

poses=$(grep -vc '^#' "$out/trajectory.tum" || true)
cat <<EOF

== summary
  model:       $(python3 -c 'import json,sys; d=json.load(sys.stdin); print("%d voxels, %.1f .. %.1f °C (1st .. 99th percentile)" % (d["voxels"], d["range_min_c"], d["range_max_c"]))' <<<"$summary")
  trajectory:  $poses poses
  time:        $(( SECONDS - started )) s in all ($(( built - started )) s install + build check, ${seconds} s walking)
  files in $out:
$(cd "$out" && find . -maxdepth 1 -type f -printf '%f\n' | sort | while read -r f; do printf '    %-28s %s\n' "$f" "$(du -h "$f" | cut -f1)"; done)

== where to look next
  overpass-thermal.png   open it: the model from above the road, iron colours, °C colour bar, scale bar
  viewer.png             the live viewer as a browser showed it; run it yourself: thermolio-view --recording out/thermolio-*.mcap
  overpass-thermal.ply   CloudCompare: File > Open, keep 'temperature' as a scalar field
  overpass-thermal.las   any LAS 1.4 reader; temperature is the extra-bytes field 'temperature_c'
  overpass-foxglove.mcap Foxglove: 3D panel (frame world, foxglove/map coloured by temperature_c), Image panel
  thermolio-*.mcap       thermolio-view --recording FILE (a timeline), or thermolio-analyze export --recording FILE --out model.ply
  logs/truth/            the simulator's ground truth (true trajectory, rig, clocks)
EOF
