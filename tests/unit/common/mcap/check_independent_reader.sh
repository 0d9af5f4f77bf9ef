#!/usr/bin/env bash
# ctest mcap_independent_reader: thermolio::mcap against the reference TypeScript library (@mcap/core).
#  1. files our writer produced (each compression, a crashed one, its recovery) read with @mcap/core;
#  2. files @mcap/core's writer produced (zstd chunks, unchunked, crashed) read with our reader, and the
#     crashed one recovered by us and read back with @mcap/core.
# Usage: check_independent_reader.sh MCAP_WRITE_FIXTURE MCAP_READ_FIXTURE READER_DIR WORK_DIR
set -euo pipefail
write_fixture=$1
read_fixture=$2
reader_dir=$3
work=$4
here=$(cd "$(dirname "$0")" && pwd)

if ! command -v node >/dev/null; then
  echo "FAIL: node (>= 20) is not installed; mcap_independent_reader needs it" >&2
  exit 1
fi
if [ ! -f "$reader_dir/node_modules/@mcap/core/package.json" ]; then
  echo "FAIL: $reader_dir/node_modules is missing. Run: npm ci --prefix tests/mcap-reader" >&2
  exit 1
fi

# check-mcap exits 1 when some file is incomplete (the crashed ones are, on purpose); more is a failure.
check_mcap() {
  local rc=0
  node "$reader_dir/check-mcap.mjs" --json "$@" || rc=$?
  if [ "$rc" -gt 1 ]; then
    echo "FAIL: check-mcap.mjs exited with $rc" >&2
    return 1
  fi
}

rm -rf "$work"
mkdir -p "$work/ours" "$work/foreign"

echo "== our writer, read by @mcap/core"
"$write_fixture" "$work/ours" 300
check_mcap "$work"/ours/*.mcap >"$work/ours/actual.json"
node "$here/compare_independent_reader.mjs" "$work/ours/expected.json" "$work/ours/actual.json"

echo "== @mcap/core's writer, read by our reader"
node "$reader_dir/write-foreign.mjs" "$work/foreign" 300
"$read_fixture" "$work"/foreign/ts-*.mcap >"$work/foreign/ours.json"
node -e '
  const fs = require("node:fs");
  const expected = JSON.parse(fs.readFileSync(process.argv[1], "utf8"));
  const ours = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
  const canonical = (v) =>
    v && typeof v === "object" ? `{${Object.keys(v).sort().map((k) => `${k}:${canonical(v[k])}`).join(",")}}` : JSON.stringify(v);
  let failed = 0;
  for (const [name, got] of Object.entries(ours)) {
    const want = JSON.stringify(expected[name]);
    if (canonical(got) !== canonical(expected[name])) { console.error(`FAIL ${name}: our reader says ${JSON.stringify(got)}, expected ${want}`); failed++; }
  }
  console.log(`${Object.keys(ours).length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
' "$work/foreign/expected-foreign.json" "$work/foreign/ours.json"

echo "== @mcap/core's crashed file, recovered by us, read by @mcap/core"
"$read_fixture" --recover "$work/foreign/ts-crashed.mcap" "$work/foreign/ts-recovered.mcap"
check_mcap "$work/foreign/ts-recovered.mcap" >"$work/foreign/recovered.json"
node -e '
  const fs = require("node:fs");
  const all = JSON.parse(fs.readFileSync(process.argv[1], "utf8"));
  fs.writeFileSync(process.argv[2], JSON.stringify({ "ts-recovered.mcap": all["ts-recovered.mcap"] }));
' "$work/foreign/expected-foreign.json" "$work/foreign/expected-recovered.json"
node "$here/compare_independent_reader.mjs" "$work/foreign/expected-recovered.json" "$work/foreign/recovered.json"
