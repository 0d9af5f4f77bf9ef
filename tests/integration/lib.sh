# Shared helpers of the integration tests: an isolated loopback DDS domain per test run, background
# processes that are always cleaned up, and assertions that say what was expected.
set -euo pipefail
: "${THERMOLIO_BIN:?run through ctest (THERMOLIO_BIN unset)}"
: "${THERMOLIO_SOURCE_DIR:?run through ctest (THERMOLIO_SOURCE_DIR unset)}"

TEST_NAME="$(basename "$0" .sh)"
WORK="$(mktemp -d "/tmp/thermolio-$TEST_NAME.XXXXXX")"
# A private DDS domain per run, so parallel tests (and other users) never see each other. A random pick
# alone collided now and then (two tests in one domain answered each other's commands), so the domain is
# claimed with a lock held on fd 9 for the life of this script (and of the processes it starts, which
# inherit the descriptor).
DOMAIN=""
for _try in $(seq 0 199); do
  _candidate=$(( 1 + ($$ + RANDOM + _try) % 200 ))
  exec 9> "/tmp/thermolio-dds-domain-$_candidate.lock"
  if flock -n 9; then DOMAIN=$_candidate; break; fi
  exec 9>&-
done
[[ -n "$DOMAIN" ]] || { echo "FAIL [$TEST_NAME]: no free DDS domain (all 200 locks under /tmp held)" >&2; exit 1; }
export CYCLONEDDS_URI="file://$THERMOLIO_SOURCE_DIR/deploy/cyclonedds/loopback.xml,<Domain Id=\"$DOMAIN\"/>"
BIN="$THERMOLIO_BIN"
# The tests' Python helpers (tum_poses.py) for their `python3 - <<'PY'` checks.
export PYTHONPATH="$THERMOLIO_SOURCE_DIR/tests/integration${PYTHONPATH:+:$PYTHONPATH}"
declare -A BG_PIDS=()
CLEANUP_HOOKS=()   # commands run at exit, after the background processes are gone
FAILED=0

cleanup() {
  local rc=$?
  for name in "${!BG_PIDS[@]}"; do kill -KILL "${BG_PIDS[$name]}" 2>/dev/null || true; done
  wait 2>/dev/null || true
  for hook in "${CLEANUP_HOOKS[@]}"; do eval "$hook" || true; done
  if (( rc != 0 || FAILED )); then
    echo "---- logs of $TEST_NAME (kept in $WORK)"
    for f in "$WORK"/*.log; do [[ -f "$f" ]] && { echo "--- $f"; tail -n 40 "$f"; }; done
  else
    rm -rf "$WORK"
  fi
}
trap cleanup EXIT

log() { echo "[$TEST_NAME] $*"; }
fail() { FAILED=1; echo "FAIL [$TEST_NAME]: $*" >&2; exit 1; }

# start NAME COMMAND...: runs COMMAND in the background, output in $WORK/NAME.log
start() {
  local name="$1"; shift
  "$@" >"$WORK/$name.log" 2>&1 &
  BG_PIDS[$name]=$!
}
pid_of() { echo "${BG_PIDS[$1]}"; }

# stop_and_wait NAME SIGNAL MAX_SECONDS: sends SIGNAL, fails unless the process exits within MAX_SECONDS;
# leaves its exit code in STOP_RC and the time it took in STOP_SECONDS.
stop_and_wait() {
  local name="$1" sig="$2" max="$3" pid="${BG_PIDS[$1]}"
  local t0; t0=$(date +%s%N)
  kill -"$sig" "$pid"
  local deadline=$(( t0 + max * 1000000000 ))
  while kill -0 "$pid" 2>/dev/null; do
    (( $(date +%s%N) > deadline )) && fail "$name did not exit within $max s of SIG$sig"
    sleep 0.02
  done
  STOP_RC=0; wait "$pid" || STOP_RC=$?
  STOP_SECONDS=$(python3 -c "print(round(($(date +%s%N) - $t0) / 1e9, 3))")
  unset "BG_PIDS[$name]"
}

# wait_exit NAME MAX_SECONDS: waits for a process that should end by itself; exit code in STOP_RC.
wait_exit() {
  local name="$1" max="$2" pid="${BG_PIDS[$1]}" waited=0
  while kill -0 "$pid" 2>/dev/null; do
    (( waited >= max * 50 )) && fail "$name still running after $max s"
    sleep 0.02; waited=$((waited + 1))
  done
  STOP_RC=0; wait "$pid" || STOP_RC=$?
  unset "BG_PIDS[$name]"
}

# wait_until MAX_SECONDS DESCRIPTION COMMAND...: polls COMMAND until it succeeds.
wait_until() {
  local max="$1" what="$2"; shift 2
  local tries=$(( max * 10 ))
  until "$@" >/dev/null 2>&1; do
    (( --tries > 0 )) || fail "timed out after $max s waiting for: $what"
    sleep 0.1
  done
}

expect_eq() { [[ "$1" == "$2" ]] || fail "$3: expected '$2', got '$1'"; }
expect_contains() { [[ "$1" == *"$2"* ]] || fail "$3: expected output containing '$2', got: $1"; }
# run_rc VAR COMMAND...: runs COMMAND, stores its exit code in VAR and its output in VAR_OUT.
run_rc() {
  local _run_var="$1"; shift
  local _run_out _run_rc=0
  _run_out="$("$@" 2>&1)" || _run_rc=$?
  printf -v "$_run_var" '%s' "$_run_rc"
  printf -v "${_run_var}_OUT" '%s' "$_run_out"
}
json() { python3 -c "import json,sys; d=json.load(sys.stdin); print(eval(sys.argv[1], {'d': d}))" "$1"; }

log "work dir $WORK, DDS domain $DOMAIN"

# session_fixture VAR NAME SIM_OPTIONS...: a saved session of a simulator recording, made once per build and
# shared by every test that asks for the same one (several tests analyse the hall walk; recording and
# replaying it again for each would cost CI a minute): `thermolio-sim SIM_OPTIONS --record`, then the daemon
# replays it with deploy/config/sim.yaml and --save-out. Kept under THERMOLIO_BUILD_DIR/test-sessions, keyed by
# the options and the programs' and the config's content, made under a lock (tests run in parallel). Sets VAR
# to the session folder, VAR_TRUTH to the truth folder, VAR_MCAP to the recording, VAR_LOG to the daemon's log.
session_fixture() {
  local var="$1" name="$2"
  shift 2
  local key
  key=$( { printf '%s\n' "$@"; sha256sum "$BIN/thermolio-sim" "$BIN/thermolio-daemon" \
           "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml"; } | sha256sum | cut -c1-12)
  local root="${THERMOLIO_BUILD_DIR:-/tmp}/test-sessions"
  local dir="$root/$name-$key"
  mkdir -p "$root"
  (
    flock 9
    if [[ ! -f "$dir/.done" ]]; then
      rm -rf "$dir" && mkdir -p "$dir"
      "$BIN/thermolio-sim" "$@" --record "$dir/run.mcap" > "$dir/sim.log" 2>&1 || exit 1
      "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" \
        --rig "$dir/run.mcap.truth/rig.yaml" --replay "$dir/run.mcap" --save-out "$dir/session" \
        > "$dir/daemon.log" 2>&1 || exit 1
      touch "$dir/.done"
    fi
  ) 9> "$dir.lock" || fail "session fixture $name ($*): $(tail -3 "$dir/sim.log" "$dir/daemon.log" 2>/dev/null)"
  printf -v "$var" '%s' "$dir/session"
  printf -v "${var}_TRUTH" '%s' "$dir/run.mcap.truth"
  printf -v "${var}_MCAP" '%s' "$dir/run.mcap"
  printf -v "${var}_LOG" '%s' "$dir/daemon.log"
  log "session fixture $name: $dir"
}
