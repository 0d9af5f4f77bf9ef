#!/usr/bin/env bash
# The inspection report (issue 13 §7 and §9): the hall walk recorded at 22:10 and at 12:45, each replayed into a
# session, then `thermolio-analyze report` over both with the 22:10 recording, checked with tools of its own:
# the HTML parses (python3's html.parser), holds every section, and every image is an embedded PNG whose
# signature and IHDR size are sound; the anomaly table has as many rows per session as `thermolio-analyze
# anomalies --json` finds; the epochs section shows the curves and the dT map (decoded here, not blank) and
# its table agrees with epochs.json; each anomaly's thermal frame crop decodes, and its choice is checked
# independently: the centroid, projected here with rig.yaml's intrinsics and extrinsics from the trajectory
# interpolated at the frame's stamp, lands inside the crop, in front of the camera and within the view range.
# The PDF (pdfinfo) has pages and each page rendered by pdftoppm is not blank. Then one session without a
# recording keeps the notes of one session, no browser gives exit 1 with the HTML written, and recordings that
# are no MCAP file or of another session are refused by name.
# timeout-s: 600
source "$(dirname "$0")/lib.sh"

# The hall walk (32 s, camera at 10 Hz): lib.sh's session fixture, shared with the anomalies test; the same walk
# at 12:45 (same seed and path, so the same LIO frame: the epochs need no registration).
session_fixture S hall-hall-walk-32s --scene hall --trajectory hall-walk --duration 32 --thermal-rate-hz 10 --seed 3
session_fixture N hall-hall-walk-32s-1245 --scene hall --trajectory hall-walk --duration 32 --thermal-rate-hz 10 \
  --seed 3 --time-of-day 12:45
mkdir -p "$WORK/site" && ln -sfn "$S" "$WORK/site/walk" && ln -sfn "$N" "$WORK/site/noon"

log "report --session walk --session noon --recording (the walk's), HTML and PDF"
t0=$(date +%s%N)
"$BIN/thermolio-analyze" report --session "$WORK/site/walk" --session "$WORK/site/noon" --recording "$S_MCAP" \
  --out "$WORK/report" --json > "$WORK/report.json" 2> "$WORK/report.log" || fail "report: $(tail -5 "$WORK/report.log")"
report_s=$(python3 -c "print(round(($(date +%s%N) - $t0) / 1e9, 1))")
log "report of two sessions took $report_s s (target 60 s for one session of the demo); $(grep -c '\[' "$WORK/report.log") progress lines"
for n in walk noon; do
  "$BIN/thermolio-analyze" anomalies --session "$WORK/site/$n" --json > "$WORK/anomalies-$n.json" 2> "$WORK/anomalies.err" \
    || fail "anomalies $n: $(cat "$WORK/anomalies.err")"
done

python3 - "$WORK" "$S_MCAP" <<'PY' || fail "the HTML (above)"
import base64, json, math, os, struct, sys
from html.parser import HTMLParser
import yaml
from png_pixels import png_pixels, colours
from tum_poses import read_tum, rot
work, mcap = sys.argv[1:]
summary = json.load(open(f"{work}/report.json"))
assert summary["html"].endswith("report.html") and summary["pdf"].endswith("report.pdf"), summary

class Report(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.images, self.headings, self.scripts, self.links = set(), [], [], 0, []
        self.table_class, self.rows, self.in_h2, self.section = None, {}, False, None
        self.section_images, self.cells, self.in_td = {}, {}, False
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a: self.ids.add(a["id"])
        if tag == "section": self.section = a.get("id")
        if tag == "img":
            self.images.append(a.get("src", ""))
            self.section_images.setdefault(self.section, []).append(a.get("src", ""))
        if tag == "script": self.scripts += 1
        if tag == "link" or (tag == "a" and not a.get("href", "#").startswith("#")): self.links.append(a)
        if tag == "table": self.table_class = a.get("class")
        if tag == "tbody": self.in_body = True
        if tag == "tr" and self.table_class and getattr(self, "in_body", False):
            self.rows[self.table_class] = self.rows.get(self.table_class, 0) + 1
            self.cells.setdefault(self.table_class, []).append([])
        if tag == "td" and self.table_class and getattr(self, "in_body", False):
            self.in_td = True
            self.cells[self.table_class][-1].append("")
        if tag == "h2": self.in_h2 = True; self.headings.append("")
    def handle_endtag(self, tag):
        if tag == "tbody": self.in_body = False
        if tag == "table": self.table_class = None
        if tag == "h2": self.in_h2 = False
        if tag == "td": self.in_td = False
    def handle_data(self, data):
        if self.in_h2: self.headings[-1] += data
        if self.in_td: self.cells[self.table_class][-1][-1] += data

html = open(f"{work}/report/report.html", encoding="utf-8").read()
p = Report()
p.feed(html)
p.close()
print("sections:", p.headings)
for h in ["Session walk", "Session noon", "The thermal model", "Anomalies", "Components", "Temperatures",
          "Calibration of the rig", "The run", "Sessions and epochs"]:
    assert h in p.headings, f"no section {h!r}"
assert "How to read this report" in html, "no reading guide"
assert p.scripts == 0 and not p.links, f"scripts {p.scripts}, outside links {p.links[:3]}"
def embedded(src, what):
    prefix = "data:image/png;base64,"
    assert src.startswith(prefix), f"{what} is not an embedded PNG: {src[:60]}"
    png = base64.b64decode(src[len(prefix):], validate=True)
    assert png[:8] == b"\x89PNG\r\n\x1a\n", f"{what}: no PNG signature"
    length, kind, width, height = struct.unpack(">I4sII", png[8:24])
    assert kind == b"IHDR" and length == 13 and 64 <= width <= 8000 and 64 <= height <= 8000, \
        f"{what}: IHDR {kind} {width}x{height}"
    assert png[-8:-4] == b"IEND", f"{what}: cut short"
    return png
for i, src in enumerate(p.images):
    embedded(src, f"image {i}")
total = 0
for n in ("walk", "noon"):
    found = json.load(open(f"{work}/anomalies-{n}.json"))["anomalies"]
    cards = sum(1 for a in range(1, len(found) + 2) if f"{n}-anomaly-{a}" in p.ids)
    assert cards == len(found) > 0, f"{n}: {cards} cards, anomalies --json {len(found)}"
    total += len(found)
rows = p.rows.get("anomalies", 0)
print(f"{len(p.images)} embedded PNGs, anomaly tables {rows} rows, components {p.rows.get('components', 0)} rows, "
      f"{len(html) / 1e6:.1f} MB")
assert rows == total == summary["anomalies"], f"tables {rows}, anomalies {total}, summary {summary['anomalies']}"
assert p.rows.get("components", 0) > 0 and p.rows.get("sensors", 0) == 6, p.rows

# The epochs: the curves and one dT map embedded in their section, decoded and not blank; the table's row is
# epochs.json's pair.
ej = json.load(open(f"{work}/report/epochs/epochs.json"))
(pair,) = ej["pairs"]
assert (pair["earlier"], pair["later"]) == ("noon", "walk") and pair["consecutive"], pair
figures = p.section_images.get("epochs", [])
assert len(figures) == 2, f"{len(figures)} images in the epochs section, want the curves and a dT map"
for what, src, disk in (("curves", figures[0], "curves.png"), ("dT map", figures[1], pair["delta_png"])):
    png = embedded(src, what)
    assert png == open(f"{work}/report/epochs/{disk}", "rb").read(), f"{what}: not {disk}"
    tmp = f"{work}/{disk}"
    open(tmp, "wb").write(png)
    w, h, bpp, px = png_pixels(tmp)
    n = len(colours(px, bpp, step=3))
    assert n > 50, f"{what}: {n} colours: blank"
    print(f"epochs {what}: {w}x{h}, {n} colours")
(row,) = p.cells["epoch-changes"]
mean_shown = float(row[4].replace("\u2212", "-"))
assert abs(mean_shown - pair["delta_c"]["mean_c"]) <= 0.006, (row, pair["delta_c"]["mean_c"])
assert int(row[3]) == pair["cells"], (row, pair["cells"])
assert "Temperatures through the day" in html and "Change from 12:45 to 22:10" in html, "epoch captions"

# The thermal frames (the walk's): the centroid projected here from the trajectory at the frame's stamp and
# rig.yaml lands inside the crop, in front of the camera and within the view range (15 m).
(walk,) = [s for s in summary["sessions"] if s["name"] == "walk"]
(noon,) = [s for s in summary["sessions"] if s["name"] == "noon"]
assert walk["recording"] == mcap and noon["recording"] is None and not noon["anomaly_frames"], (walk["recording"], noon)
frames = walk["anomaly_frames"]
with_views = min(len(json.load(open(f"{work}/anomalies-walk.json"))["anomalies"]), 60)
assert len(frames) >= with_views // 2, f"only {len(frames)} of {with_views} anomalies got a frame"
rig = yaml.safe_load(open(f"{work}/site/walk/rig.yaml"))
# PyYAML reads YAML 1.1, where "-5e-04" (no dot) is a string: every number through float().
K = {k: float(v) for k, v in rig["camera"]["intrinsics"].items()}
poses = read_tum(f"{work}/site/walk/trajectory.tum")

def transform(t):  # (R, p)
    return rot([float(c) for c in t["rotation_xyzw"]]), [float(c) for c in t["translation_m"]]
def compose(a, b):  # a * b
    Ra, pa = a; Rb, pb = b
    return [[sum(Ra[i][k] * Rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)], \
           [sum(Ra[i][k] * pb[k] for k in range(3)) + pa[i] for i in range(3)]
def inverse(a):
    R, p = a
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    return Rt, [-sum(Rt[i][k] * p[k] for k in range(3)) for i in range(3)]
def apply(a, x):
    R, p = a
    return [sum(R[i][k] * x[k] for k in range(3)) + p[i] for i in range(3)]
def body_at(t):  # linear position, normalised linear quaternion (0.1 s apart: as good as slerp here)
    for (t0, p0, q0), (t1, p1, q1) in zip(poses, poses[1:]):
        if t0 <= t <= t1:
            f = (t - t0) / (t1 - t0)
            if sum(a * b for a, b in zip(q0, q1)) < 0: q1 = [-c for c in q1]
            q = [a + f * (b - a) for a, b in zip(q0, q1)]
            norm = math.sqrt(sum(c * c for c in q))
            return rot([c / norm for c in q]), [a + f * (b - a) for a, b in zip(p0, p1)]
    raise AssertionError(f"stamp {t} outside the trajectory {poses[0][0]} .. {poses[-1][0]}")
T_cam_body = compose(transform(rig["extrinsics"]["T_cam_lidar"]), inverse(transform(rig["extrinsics"]["T_imu_lidar"])))
def project(x):  # OpenCV's model
    a, b = x[0] / x[2], x[1] / x[2]
    r2 = a * a + b * b
    radial = 1 + K["k1"] * r2 + K["k2"] * r2 ** 2 + K["k3"] * r2 ** 3
    ad = a * radial + 2 * K["p1"] * a * b + K["p2"] * (r2 + 2 * a * a)
    bd = b * radial + K["p1"] * (r2 + 2 * b * b) + 2 * K["p2"] * a * b
    return K["fx_px"] * ad + K["cx_px"], K["fy_px"] * bd + K["cy_px"]
decoded = 0
for f in frames:
    T_cam_world = compose(T_cam_body, inverse(body_at(f["stamp_ns"])))
    x = apply(T_cam_world, f["centroid_m"])
    distance = math.sqrt(sum(c * c for c in x))
    assert x[2] > 0 and distance <= 15.0, f"anomaly {f['id']}: camera z {x[2]:.2f} m, {distance:.2f} m away"
    u, v = project(x)
    x0, y0, w, h = f["crop_px"]
    assert x0 <= u + 0.5 <= x0 + w and y0 <= v + 0.5 <= y0 + h, f"anomaly {f['id']}: ({u:.1f}, {v:.1f}) outside {f['crop_px']}"
    assert 0 <= x0 and 0 <= y0 and x0 + w <= K["width_px"] + 1e-6 and y0 + h <= K["height_px"] + 1e-6, f["crop_px"]
    assert abs(u - f["centroid_px"][0]) < 0.5 and abs(v - f["centroid_px"][1]) < 0.5, (u, v, f["centroid_px"])
    assert abs(distance - f["range_m"]) < 0.01, (distance, f["range_m"])
    card = html[html.index(f'id="walk-anomaly-{f["id"]}"'):]
    card = card[:card.index('<div class="card"', 10) if '<div class="card"' in card[10:] else len(card)]
    assert "The camera&#39;s best frame of it" in card, f"anomaly {f['id']}: no frame in its card"
    if decoded < 6:  # decoding in pure Python takes a while: the first six
        w_px, h_px, bpp, px = png_pixels(f["png"])
        assert (w_px, h_px) == (640, 360), (f["png"], w_px, h_px)
        seen = colours(px, bpp, step=2)
        assert len(seen) > 100, f"{f['png']}: {len(seen)} colours"
        assert b"\x00\xe6\xff" in seen, f"{f['png']}: no ring (cyan)"
        decoded += 1
print(f"{len(frames)} of {with_views} anomalies with a thermal frame, each centroid inside its crop "
      f"({min(f['range_m'] for f in frames):.1f}-{max(f['range_m'] for f in frames):.1f} m away); {decoded} decoded")
PY

log "the PDF: pages and what each shows"
pages=$(pdfinfo "$WORK/report/report.pdf" | awk '/^Pages:/ {print $2}')
[[ "$pages" =~ ^[0-9]+$ ]] && (( pages >= 2 )) || fail "pdfinfo: $pages pages"
pdfinfo "$WORK/report/report.pdf" | grep -q "A4" || fail "the PDF is not A4: $(pdfinfo "$WORK/report/report.pdf" | grep 'Page size')"
mkdir -p "$WORK/pages"
pdftoppm -r 50 -png "$WORK/report/report.pdf" "$WORK/pages/page" || fail "pdftoppm"
python3 - "$WORK/pages" "$pages" <<'PY' || fail "the PDF's pages (above)"
import os, sys
from png_pixels import png_pixels, colours
folder, pages = sys.argv[1], int(sys.argv[2])
files = sorted(f for f in os.listdir(folder) if f.endswith(".png"))
assert len(files) == pages, f"{len(files)} page images for {pages} pages"

for f in files:
    _, _, bpp, rows = png_pixels(os.path.join(folder, f))
    assert len(colours(rows, bpp, step=4)) > 1, f"{f}: one colour only (blank page)"
print(f"{pages} A4 pages, none blank")
PY

log "one session, no recording, no browser: exit 1, the HTML still written with one session's notes"
run_rc rc env PATH=/nonexistent "$BIN/thermolio-analyze" report --session "$WORK/site/walk" --out "$WORK/nopdf"
expect_eq "$rc" 1 "report without chromium on PATH"
expect_contains "$rc_OUT" "chromium" "the missing browser named"
[[ -s "$WORK/nopdf/report.html" && ! -e "$WORK/nopdf/report.pdf" ]] || fail "without a browser: HTML missing or a PDF left"
grep -q "One session gives each anomaly's contrast at one time of day only" "$WORK/nopdf/report.html" \
  || fail "one session: the epochs section's note is missing"
grep -q "holds the model, not the thermal camera's frames" "$WORK/nopdf/report.html" \
  || fail "no recording: the note that no frame is shown is missing"
! grep -q "anomaly-[0-9]*-frame.png\|best frame of it" "$WORK/nopdf/report.html" || fail "no recording, yet frames"
[[ ! -e "$WORK/nopdf/epochs" ]] || fail "one session, yet an epochs folder"

log "bad recordings: not MCAP, another session's"
echo "not a recording" > "$WORK/text.mcap"
run_rc rc "$BIN/thermolio-analyze" report --session "$WORK/site/walk" --recording "$WORK/text.mcap" --out "$WORK/bad" --no-pdf
expect_eq "$rc" 2 "a recording that is no MCAP file"
expect_contains "$rc_OUT" "$WORK/text.mcap" "the file named"
run_rc rc "$BIN/thermolio-analyze" report --session "$WORK/site/walk" --recording "$N_MCAP" --out "$WORK/bad" --no-pdf
expect_eq "$rc" 2 "the 12:45 recording for the 22:10 session"
expect_contains "$rc_OUT" "$N_MCAP" "the file named"
expect_contains "$rc_OUT" "do not cover" "why"

log "bad input: a folder that is no session"
run_rc rc "$BIN/thermolio-analyze" report --session "$WORK" --out "$WORK/bad"
expect_eq "$rc" 2 "report on a folder without session.json"
expect_contains "$rc_OUT" "$WORK" "the folder named"
log "ok"
