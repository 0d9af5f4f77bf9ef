#!/usr/bin/env bash
# thermolio-analyze export and render on a small map of known content (thermolio-test-make-map: a wall at
# 15 degC with a 35 degC patch, 15 000 voxels), from the saved map, from a recording of map tiles (each tile
# at revision 1 with wrong temperatures, then revision 2: the newest must win) and from our own PLY:
# every format written and recognisable (PLY header, PCD header, LAS signature, CSV header), PNGs of the
# asked size; bad input (no map tiles, missing file, unknown format, bad range) -> exit 2 naming it.
source "$(dirname "$0")/lib.sh"
A="$BIN/thermolio-analyze"

"$BIN/thermolio-test-make-map" --map "$WORK/map.tlmap" --recording "$WORK/tiles.mcap" \
  --no-tiles-recording "$WORK/raw.mcap" >"$WORK/make.log" 2>&1 || fail "thermolio-test-make-map failed"

# --- export from the saved map to every format
for ext in ply pcd las csv; do
  run_rc R "$A" export --map "$WORK/map.tlmap" --out "$WORK/map.$ext" --colormap iron
  expect_eq "$R" 0 "export --map to .$ext"
  expect_contains "$R_OUT" "15,000 voxels" "export --map summary"
  [[ -s "$WORK/map.$ext" ]] || fail "map.$ext not written"
done
header="$(head -c 1200 "$WORK/map.ply" | tr -d '\0' | head -n 40)"
expect_contains "$header" "format binary_little_endian 1.0" "PLY header"
expect_contains "$header" "element vertex 15000" "PLY vertex count"
expect_contains "$header" "property float temperature" "PLY temperature field"
expect_contains "$header" "property uchar red" "PLY colours with --colormap"
expect_contains "$(head -c 600 "$WORK/map.pcd" | tr -d '\0')" "POINTS 15000" "PCD header"
expect_eq "$(head -c 4 "$WORK/map.las")" "LASF" "LAS signature"
expect_contains "$(head -n 1 "$WORK/map.csv")" "temperature" "CSV header"
expect_eq "$(( $(wc -l <"$WORK/map.csv") ))" "$(( 15000 + $(grep -c '^#' "$WORK/map.csv" || true) + 1 ))" "CSV rows"

# --- export from the recording: the newest revision of each tile (15..35 degC, not the 0 degC revision)
run_rc R "$A" export --recording "$WORK/tiles.mcap" --out "$WORK/rec.ply" --json
expect_eq "$R" 0 "export --recording"
expect_eq "$(echo "$R_OUT" | json "d['voxels']")" 15000 "voxels from the recording"
expect_eq "$(echo "$R_OUT" | json "d['device_id']")" "itest-rig" "device of the tiles"
expect_eq "$(echo "$R_OUT" | json "round(d['range_min_c'], 3)")" "15.0" "robust minimum (newest revision)"
expect_eq "$(echo "$R_OUT" | json "round(d['range_max_c'], 3)")" "35.0" "robust maximum"

# --- export from our PLY back to CSV (read_ply round trip)
run_rc R "$A" export --cloud "$WORK/map.ply" --out "$WORK/back.csv"
expect_eq "$R" 0 "export --cloud"
expect_contains "$R_OUT" "15,000 voxels from $WORK/map.ply" "export --cloud summary"

# --- render from each input; PNG size from the IHDR
png_size() {
  python3 - "$1" <<'PY'
import struct, sys
b = open(sys.argv[1], "rb").read(33)
assert b[:8] == b"\x89PNG\r\n\x1a\n" and b[12:16] == b"IHDR", "not a PNG"
print("%dx%d" % struct.unpack(">II", b[16:24]))
PY
}
run_rc R "$A" render --map "$WORK/map.tlmap" --out "$WORK/view.png"
expect_eq "$R" 0 "render --map"
expect_eq "$(png_size "$WORK/view.png")" "1600x1000" "render --map PNG size"
expect_contains "$R_OUT" "15000 of 15000 voxels in view" "render summary"
run_rc R "$A" render --recording "$WORK/tiles.mcap" --out "$WORK/front.png" --ortho --azimuth-deg -90 \
  --elevation-deg 0 --width-px 800 --height-px 600 --range 10:40 --colormap rainbow --title "Wall, front"
expect_eq "$R" 0 "render --recording --ortho"
expect_eq "$(png_size "$WORK/front.png")" "800x600" "render --recording PNG size"
run_rc R "$A" render --cloud "$WORK/map.ply" --out "$WORK/cloud.png" --elevation-deg 90 --ortho
expect_eq "$R" 0 "render --cloud"
# --set: the renderer's keys beyond the options, over them; a refused value or an unknown key is bad input.
run_rc R "$A" render --map "$WORK/map.tlmap" --out "$WORK/set.png" --width-px 800 --set height_px=640 \
  --set splat_scale=3 --set eye_dome_strength=0 --set projection=orthographic --set show_info=false
expect_eq "$R" 0 "render --set"
expect_eq "$(png_size "$WORK/set.png")" "800x640" "render --set PNG size"
expect_contains "$R_OUT" "orthographic" "render --set projection"
run_rc R "$A" render --map "$WORK/map.tlmap" --out "$WORK/set2.png" --set splat_scale=99
expect_eq "$R" 2 "render --set out of range"
expect_contains "$R_OUT" "splat_scale" "render --set names the key"
[[ ! -e "$WORK/set2.png" ]] || fail "a PNG was written for a refused --set"
run_rc R "$A" render --map "$WORK/map.tlmap" --out "$WORK/set2.png" --set no_such_key=1
expect_eq "$R" 2 "render --set unknown key"
expect_contains "$R_OUT" "no_such_key" "render --set unknown key named"
file "$WORK/cloud.png" | grep -q "PNG image data" || fail "render --cloud: not a PNG"

# --- bad input: exit 2 with a message naming the input
run_rc R "$A" export --recording "$WORK/raw.mcap" --out "$WORK/x.ply"
expect_eq "$R" 2 "recording without map tiles"
expect_contains "$R_OUT" "$WORK/raw.mcap: no thermolio/map_tile messages" "no-tiles message"
run_rc R "$A" render --map "$WORK/missing.tlmap" --out "$WORK/x.png"
expect_eq "$R" 2 "missing map"
expect_contains "$R_OUT" "$WORK/missing.tlmap: no such file" "missing-file message"
run_rc R "$A" export --map "$WORK/map.tlmap" --out "$WORK/x.xyz"
expect_eq "$R" 2 "unknown output format"
expect_contains "$R_OUT" "x.xyz" "unknown-format message"
run_rc R "$A" export --map "$WORK/map.tlmap" --out "$WORK/x.ply" --range 30:20
expect_eq "$R" 2 "inverted range"
run_rc R "$A" render --out "$WORK/x.png"
expect_eq "$R" 2 "no input given"
head -c 100 "$WORK/map.tlmap" >"$WORK/cut.tlmap"
run_rc R "$A" render --map "$WORK/cut.tlmap" --out "$WORK/x.png"
expect_eq "$R" 2 "truncated map"
expect_contains "$R_OUT" "cut.tlmap" "truncated-map message"
[[ ! -e "$WORK/x.png" ]] || fail "a PNG was written for bad input"
log "ok"
