#!/usr/bin/env bash
# The inspection report (issue 13 §7 and §9): the hall walk recorded and replayed into a session, then
# `thermolio-analyze report`, checked with tools of its own: the HTML parses (python3's html.parser), holds
# every section, and every image is an embedded PNG whose signature and IHDR size are sound; the anomaly
# table has as many rows as `thermolio-analyze anomalies --json` finds; the PDF (pdfinfo) has pages and each
# page rendered by pdftoppm is not blank. Then the PDF's failure modes: no browser (exit 1, HTML written).
# timeout-s: 360
source "$(dirname "$0")/lib.sh"

# The hall walk at 22:10 (32 s, camera at 10 Hz): lib.sh's session fixture, shared with the anomalies test.
session_fixture S hall-hall-walk-32s --scene hall --trajectory hall-walk --duration 32 --thermal-rate-hz 10 --seed 3
mkdir -p "$WORK/site" && ln -sfn "$S" "$WORK/site/walk"

log "report --session (HTML and PDF)"
t0=$(date +%s%N)
"$BIN/thermolio-analyze" report --session "$WORK/site/walk" --out "$WORK/report" --json > "$WORK/report.json" \
  2> "$WORK/report.log" || fail "report: $(tail -5 "$WORK/report.log")"
report_s=$(python3 -c "print(round(($(date +%s%N) - $t0) / 1e9, 1))")
log "report took $report_s s (target 60 s for the demo's session); stages: $(grep -c '\[' "$WORK/report.log") progress lines"
"$BIN/thermolio-analyze" anomalies --session "$WORK/site/walk" --json > "$WORK/anomalies.json" 2> "$WORK/anomalies.err" \
  || fail "anomalies: $(cat "$WORK/anomalies.err")"

python3 - "$WORK" <<'PY' || fail "the HTML (above)"
import base64, json, struct, sys
from html.parser import HTMLParser
work = sys.argv[1]
summary = json.load(open(f"{work}/report.json"))
assert summary["html"].endswith("report.html") and summary["pdf"].endswith("report.pdf"), summary

class Report(HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.ids, self.images, self.headings, self.scripts, self.links = [], set(), [], [], 0, []
        self.table_class, self.rows, self.in_h2 = None, {}, False
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a: self.ids.add(a["id"])
        if tag == "img": self.images.append(a.get("src", ""))
        if tag == "script": self.scripts += 1
        if tag == "link" or (tag == "a" and not a.get("href", "#").startswith("#")): self.links.append(a)
        if tag == "table": self.table_class = a.get("class")
        if tag == "tbody": self.in_body = True
        if tag == "tr" and self.table_class and getattr(self, "in_body", False):
            self.rows[self.table_class] = self.rows.get(self.table_class, 0) + 1
        if tag == "h2": self.in_h2 = True; self.headings.append("")
    def handle_endtag(self, tag):
        if tag == "tbody": self.in_body = False
        if tag == "table": self.table_class = None
        if tag == "h2": self.in_h2 = False
    def handle_data(self, data):
        if self.in_h2: self.headings[-1] += data

html = open(f"{work}/report/report.html", encoding="utf-8").read()
p = Report()
p.feed(html)
p.close()
print("sections:", p.headings)
for h in ["Session walk", "The thermal model", "Anomalies", "Components", "Temperatures", "Calibration of the rig",
          "The run", "Sessions and epochs"]:
    assert h in p.headings, f"no section {h!r}"
assert "How to read this report" in html, "no reading guide"
assert p.scripts == 0 and not p.links, f"scripts {p.scripts}, outside links {p.links[:3]}"
assert len(p.images) >= 4 + 1 + 2, f"only {len(p.images)} images"
for i, src in enumerate(p.images):
    prefix = "data:image/png;base64,"
    assert src.startswith(prefix), f"image {i} is not an embedded PNG: {src[:60]}"
    png = base64.b64decode(src[len(prefix):], validate=True)
    assert png[:8] == b"\x89PNG\r\n\x1a\n", f"image {i}: no PNG signature"
    length, kind, width, height = struct.unpack(">I4sII", png[8:24])
    assert kind == b"IHDR" and length == 13 and 64 <= width <= 8000 and 64 <= height <= 8000, \
        f"image {i}: IHDR {kind} {width}x{height}"
    assert png[-8:-4] == b"IEND", f"image {i}: cut short"
found = json.load(open(f"{work}/anomalies.json"))["anomalies"]
rows = p.rows.get("anomalies", 0)
print(f"{len(p.images)} embedded PNGs, anomaly table {rows} rows, anomalies --json {len(found)}, "
      f"components table {p.rows.get('components', 0)} rows, {len(html) / 1e6:.1f} MB")
assert rows == len(found) == summary["anomalies"], f"table {rows}, anomalies {len(found)}, summary {summary['anomalies']}"
assert rows > 0, "the walk shows anomalies: none in the report"
assert p.rows.get("components", 0) > 0 and p.rows.get("sensors", 0) == 3, p.rows
for a in range(1, rows + 1):
    assert f"walk-anomaly-{a}" in p.ids, f"no card for anomaly {a}"
PY

log "the PDF: pages and what each shows"
pages=$(pdfinfo "$WORK/report/report.pdf" | awk '/^Pages:/ {print $2}')
[[ "$pages" =~ ^[0-9]+$ ]] && (( pages >= 2 )) || fail "pdfinfo: $pages pages"
pdfinfo "$WORK/report/report.pdf" | grep -q "A4" || fail "the PDF is not A4: $(pdfinfo "$WORK/report/report.pdf" | grep 'Page size')"
mkdir -p "$WORK/pages"
pdftoppm -r 50 -png "$WORK/report/report.pdf" "$WORK/pages/page" || fail "pdftoppm"
python3 - "$WORK/pages" "$pages" <<'PY' || fail "the PDF's pages (above)"
import os, struct, sys, zlib
folder, pages = sys.argv[1], int(sys.argv[2])
files = sorted(f for f in os.listdir(folder) if f.endswith(".png"))
assert len(files) == pages, f"{len(files)} page images for {pages} pages"

def pixels(path):
    """The rows of an 8-bit RGB or grey PNG, decoded here (zlib and the five filters)."""
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8: pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (0, 2), f"{path}: depth {depth} colour type {colour}"
            bpp = 3 if colour == 2 else 1
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1: (y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line)); prev = line
    return rows, bpp

for f in files:
    rows, bpp = pixels(os.path.join(folder, f))
    colours = set()
    for row in rows[::4]:
        for i in range(0, len(row), 4 * bpp):
            colours.add(row[i:i + bpp])
    assert len(colours) > 1, f"{f}: one colour only (blank page)"
print(f"{pages} A4 pages, none blank")
PY

log "no browser: exit 1, the HTML still written, the error says what is missing"
run_rc rc env PATH=/nonexistent "$BIN/thermolio-analyze" report --session "$WORK/site/walk" --out "$WORK/nopdf"
expect_eq "$rc" 1 "report without chromium on PATH"
expect_contains "$rc_OUT" "chromium" "the missing browser named"
[[ -s "$WORK/nopdf/report.html" && ! -e "$WORK/nopdf/report.pdf" ]] || fail "without a browser: HTML missing or a PDF left"

log "bad input: a folder that is no session"
run_rc rc "$BIN/thermolio-analyze" report --session "$WORK" --out "$WORK/bad"
expect_eq "$rc" 2 "report on a folder without session.json"
expect_contains "$rc_OUT" "$WORK" "the folder named"
log "ok"
