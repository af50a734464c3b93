#!/usr/bin/env bash
# systemd_units_test.sh BIN_DIR [SRC_DIR]: the worker units of deploy/systemd/.
#
# 1. Both units hold the restart, stop and sandbox lines deploy/README.md promises, and stop
#    within a bound longer than the shutdown bound the programs state in --help.
# 2. systemd-analyze verify finds nothing to say about them, nor about the DDS Security drop-in
#    that deploy/README.md gives. verify wants ExecStart's program to exist, so it checks copies
#    with ExecStart pointing into BIN_DIR and EnvironmentFile into a temporary folder.
# 3. The programs run as the units run them, without systemd (a container has no service
#    manager to start them): the unit's Environment= defaults, then the env file, then its
#    ExecStart line with %i filled in. A solver and an agent serve a plan of a coordinator
#    (plain, then under DDS Security with the key handed in the way LoadCredential= does), and
#    each stops on one SIGTERM with exit 0 within the unit's TimeoutStopSec. An agent without
#    MCSP_ROBOT exits 2, which the unit does not restart.
# Each run has its own Discovery/Tag; every process started here is stopped on exit.
set -u
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: systemd_units_test.sh BIN_DIR [SRC_DIR]"
  exit 2
fi
bin=$(cd "$1" && pwd) || exit 2
src=$(cd "${2:-$(dirname "$0")/../..}" && pwd) || exit 2
units="$src/deploy/systemd"
profile="file://$src/deploy/cyclonedds/loopback.xml"
scenario="$src/scenarios/biped_flat.pbtxt"
tag="systemd-$$"
tmp=$(mktemp -d)
pids=()

# shellcheck source=tests/lib/processes.sh
source "$(dirname "$0")/../lib/processes.sh"
cleanup() {
  stop_all
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
now_ms() { echo $(($(date +%s%N) / 1000000)); }
# wait_ready ID PID LABEL: until the worker ID logs "ready"; fails at once if it exits first.
wait_ready() {
  local deadline=$((SECONDS + 20)) rc
  until grep -qF -- "] ready" "$tmp/$1.log" 2>/dev/null; do
    if ! kill -0 "$2" 2>/dev/null; then
      wait "$2"
      rc=$?
      fail "$3: $1 exited $rc before it was ready"
    fi
    [ "$SECONDS" -lt "$deadline" ] || fail "$3: $1 not ready within 20 s"
    sleep 0.1
  done
}

if ! command -v systemd-analyze >/dev/null 2>&1; then
  fail "systemd-analyze is not installed: it comes with Debian's systemd package" \
    "(apt-get install systemd)"
fi

# ---- 1. the lines that matter, in [Service] ----
# section_lines UNIT: every setting as "[Section] Key=value" (comments and blank lines dropped).
section_lines() {
  awk '/^\[/ { section = $0; next } /^[ \t]*(#|;|$)/ { next } { print section " " $0 }' "$1"
}
sandbox=(
  DynamicUser=yes ProtectSystem=strict ProtectHome=yes NoNewPrivileges=yes PrivateTmp=yes
  PrivateDevices=yes ProtectKernelTunables=yes ProtectKernelModules=yes ProtectKernelLogs=yes
  ProtectControlGroups=yes "RestrictAddressFamilies=AF_INET AF_INET6 AF_UNIX AF_NETLINK"
  LockPersonality=yes MemoryDenyWriteExecute=yes SystemCallFilter=@system-service
  "CapabilityBoundingSet=" RestrictNamespaces=yes RestrictSUIDSGID=yes
)
lifecycle=(
  Type=exec "EnvironmentFile=/etc/mcsp/%i.env" Restart=on-failure RestartPreventExitStatus=2
  KillMode=mixed KillSignal=SIGTERM
)
for role in solver agent; do
  unit="$units/mcsp-$role@.service"
  [ -f "$unit" ] || fail "no $unit"
  section_lines "$unit" >"$tmp/$role.settings"
  for line in "${sandbox[@]}" "${lifecycle[@]}"; do
    grep -qxF -- "[Service] $line" "$tmp/$role.settings" || fail "mcsp-$role@.service: no '$line' in [Service]"
  done
  grep -qxF "[Install] WantedBy=multi-user.target" "$tmp/$role.settings" ||
    fail "mcsp-$role@.service: not WantedBy=multi-user.target"
  exec_line=$(grep '^\[Service\] ExecStart=' "$tmp/$role.settings" | sed 's/^\[Service\] ExecStart=//')
  case "$exec_line" in
    "/usr/bin/mcsp-$role "*"--id %i "*) ;;
    *) fail "mcsp-$role@.service: ExecStart is not /usr/bin/mcsp-$role ... --id %i ...: $exec_line" ;;
  esac
  # The unit must outwait the program's own shutdown bound ("within N s" in --help), or systemd
  # kills a worker that is still stopping cleanly.
  bound=$("$bin/mcsp-$role" --help | sed -n 's/.*SIGTERM (within \([0-9][0-9]*\) s).*/\1/p')
  [ -n "$bound" ] || fail "mcsp-$role --help states no shutdown bound ('within N s')"
  stop_s=$(sed -n 's/^\[Service\] TimeoutStopSec=\([0-9][0-9]*\)s\{0,1\}$/\1/p' "$tmp/$role.settings")
  [ -n "$stop_s" ] || fail "mcsp-$role@.service: no TimeoutStopSec=Ns"
  [ "$stop_s" -gt "$bound" ] ||
    fail "mcsp-$role@.service: TimeoutStopSec=${stop_s}s is not above the program's ${bound} s bound"
  # Every variable ExecStart reads is documented in the example env file.
  # shellcheck disable=SC2016
  for var in $(grep -o '\$[{]\{0,1\}[A-Z_][A-Z0-9_]*' <<<"$exec_line" | tr -d '${' | sort -u); do
    grep -q "^#\{0,1\}$var=" "$units/worker.env.example" ||
      fail "worker.env.example does not document $var (used by mcsp-$role@.service)"
  done
done
echo "1: both units restart on failure, stop on SIGTERM within TimeoutStopSec=${stop_s}s" \
  "(the programs' bound: ${bound} s), and hold the ${#sandbox[@]} sandbox lines"

# ---- 2. systemd-analyze verify ----
# The DDS Security drop-in, as deploy/README.md gives it: the fenced block (indented in a list
# item) whose first line is its path, for both units.
dropin=$(awk '/^[ \t]*```/ { if (inside) exit; next_is_block = 1; next }
  next_is_block && /^[ \t]*# \/etc\/systemd\/system\/mcsp-solver@\.service\.d\/security\.conf/ {
    inside = 1; match($0, /^[ \t]*/); indent = RLENGTH }
  { next_is_block = 0 } inside { print substr($0, indent + 1) }' "$src/deploy/README.md")
grep -q '^LoadCredential=key.pem:' <<<"$dropin" || fail "deploy/README.md: no security.conf drop-in block"
mkdir -p "$tmp/units" "$tmp/env"
for role in solver agent; do
  sed -e "s#^ExecStart=/usr/bin/mcsp-$role #ExecStart=$bin/mcsp-$role #" \
    -e "s#^EnvironmentFile=/etc/mcsp/%i.env\$#EnvironmentFile=$tmp/env/%i.env#" \
    "$units/mcsp-$role@.service" >"$tmp/units/mcsp-$role@.service"
  grep -q "^ExecStart=$bin/mcsp-$role " "$tmp/units/mcsp-$role@.service" || fail "ExecStart not rewritten"
  grep -q "^EnvironmentFile=$tmp/env/" "$tmp/units/mcsp-$role@.service" || fail "EnvironmentFile not rewritten"
done
# verify_units LABEL: systemd-analyze verify on an instance of each unit in $tmp/units.
# verify also loads what the units name (multi-user.target, network-online.target and what
# those pull in) and may warn about the host's own unit files; such lines name neither a file
# under $tmp nor an mcsp unit, and are shown but not counted. Every line about our units
# (they carry the path of the file or the unit's name) fails the test, warnings included:
# verify exits 0 after "Unknown key" or a value it cannot parse, which it ignores.
verify_units() {
  (cd "$tmp/units" && systemd-analyze verify ./mcsp-solver@test-solver.service \
    ./mcsp-agent@test-agent.service) >"$tmp/verify.out" 2>&1
  local rc=$?
  grep -F -e "$tmp/" -e "mcsp-solver@" -e "mcsp-agent@" "$tmp/verify.out" >"$tmp/verify.ours"
  grep -v -F -e "$tmp/" -e "mcsp-solver@" -e "mcsp-agent@" "$tmp/verify.out" >"$tmp/verify.other"
  if [ -s "$tmp/verify.other" ]; then
    echo "2 ($1): systemd-analyze said about other units (not counted):"
    sed 's/^/    /' "$tmp/verify.other"
  fi
  if [ "$rc" -ne 0 ] || [ -s "$tmp/verify.ours" ]; then
    echo "systemd-analyze verify ($1) exited $rc:"
    sed 's/^/    /' "$tmp/verify.ours"
    fail "systemd-analyze verify ($1) found problems in the units"
  fi
}
verify_units "units"
for role in solver agent; do
  mkdir -p "$tmp/units/mcsp-$role@.service.d"
  printf '%s\n' "${dropin//mcsp-solver@/mcsp-$role@}" >"$tmp/units/mcsp-$role@.service.d/security.conf"
done
verify_units "units with the security drop-in"
rm -rf "$tmp/units/"*.service.d
echo "2: systemd-analyze verify: nothing to say about either unit, with or without the security drop-in"

# ---- 3. the programs, run as the units run them ----
# start_as_unit ROLE ID [VAR=VALUE...]: the worker ID in the background as mcsp-ROLE@ID would
# start it, its log in ID.log, its pid (the program's own: the subshell execs it) in pids.
# The extra VAR=VALUE stand for what systemd adds (CREDENTIALS_DIRECTORY).
start_as_unit() {
  local role="$1" id="$2" unit="$tmp/units/mcsp-$1@.service"
  shift 2
  local defaults exec_line
  defaults=$(sed -n 's/^Environment=//p' "$unit")
  exec_line=$(sed -n 's/^ExecStart=//p' "$unit")
  exec_line=${exec_line//%i/$id}
  case "$exec_line" in *%*) fail "ExecStart uses a specifier this test does not fill in: $exec_line" ;; esac
  # systemd passes ${VAR} as one argument even when empty, and splits $VAR at whitespace: the
  # same as "${VAR}" and $VAR in the shell (the env files here hold no quotes or '$').
  exec_line=$(sed -E 's/\$\{([A-Za-z_][A-Za-z0-9_]*)\}/"${\1}"/g' <<<"$exec_line")
  (
    eval "export $defaults"
    set -a
    # shellcheck source=/dev/null
    . "$tmp/env/$id.env"
    set +a
    for assignment in "$@"; do export "${assignment?}"; done
    eval "exec $exec_line"
  ) >"$tmp/$id.log" 2>&1 </dev/null &
  pids+=($!)
}
# stop_as_systemd PID ID: one SIGTERM to the program, as KillMode=mixed sends it; it must be
# gone within TimeoutStopSec with exit 0 and have said so.
stop_as_systemd() {
  local pid="$1" id="$2" t0 rc
  t0=$(now_ms)
  kill -TERM "$pid" || fail "$id is not running"
  while kill -0 "$pid" 2>/dev/null; do
    [ $(($(now_ms) - t0)) -le $((stop_s * 1000)) ] || fail "$id still runs ${stop_s} s after SIGTERM"
    sleep 0.05
  done
  wait "$pid"
  rc=$?
  stop_ms=$(($(now_ms) - t0))
  [ "$rc" -eq 0 ] || fail "$id exited $rc after SIGTERM, not 0"
  grep -q "^\[[a-z]* $id\] stopping$" "$tmp/$id.log" || fail "$id did not log its stop"
}
# serve_plan LABEL COORDINATOR_URI: the two workers started by start_as_unit serve one plan.
serve_plan() {
  local w
  wait_ready test-solver "${pids[0]}" "$1"
  wait_ready test-agent "${pids[1]}" "$1"
  CYCLONEDDS_URI="$2" timeout -s KILL 120 "$bin/mcsp-coordinator" "$scenario" --quiet \
    --tag "$tag" --plan-id "$tag-$1" --expect-workers 2 --worker-wait 30 \
    --out "$tmp/$1.pbtxt" >"$tmp/$1-coordinator.log" 2>&1 || fail "$1: mcsp-coordinator exited $?"
  grep -q "worker test-solver joined: solver on" "$tmp/$1-coordinator.log" || fail "$1: test-solver never joined"
  grep -q "worker test-agent joined: agent for hrp2 on" "$tmp/$1-coordinator.log" || fail "$1: test-agent never joined"
  grep -q "plan $tag-$1 loaded" "$tmp/test-solver.log" || fail "$1: test-solver never loaded the plan"
  local times=""
  for i in 0 1; do
    w=$([ "$i" -eq 0 ] && echo test-solver || echo test-agent)
    stop_as_systemd "${pids[$i]}" "$w"
    times="$times $w ${stop_ms} ms,"
  done
  pids=()
  echo "3 ($1): solver and agent as the units start them served a plan; SIGTERM: exit 0 in${times%,}"
}

write_env() {  # ID CYCLONEDDS_URI [LINE...]
  local id="$1" uri="$2"
  shift 2
  printf '%s\n' "# $id, as an operator writes it (worker.env.example)" "MCSP_TAG=$tag" \
    "MCSP_DOMAIN=0" "CYCLONEDDS_URI=$uri" "$@" >"$tmp/env/$id.env"
}

# a. Plain.
write_env test-solver "$profile"
write_env test-agent "$profile" "MCSP_ROBOT=hrp2" "MCSP_WORKER_ARGS=--verbose"
start_as_unit solver test-solver
start_as_unit agent test-agent
serve_plan plain "$profile"
grep -q "^\[agent test-agent\] request [0-9]* attempt" "$tmp/test-agent.log" ||
  fail "MCSP_WORKER_ARGS=--verbose did not reach the agent"

# b. An agent without MCSP_ROBOT: exit 2 at once, which RestartPreventExitStatus=2 leaves down.
write_env test-norobot "$profile"
start_as_unit agent test-norobot
norobot="${pids[0]}"
wait "$norobot"
rc=$?
pids=()
[ "$rc" -eq 2 ] || fail "an agent without MCSP_ROBOT exited $rc, not 2"
grep -q "robot NAME is required" "$tmp/test-norobot.log" || fail "the agent without MCSP_ROBOT did not say why"
echo "3 (no robot): an agent without MCSP_ROBOT exits 2, not restarted by the unit"

# c. DDS Security as deploy/README.md sets it up: each identity's systemd.xml is its security.xml
# with the key read from $CREDENTIALS_DIRECTORY, where LoadCredential= puts a copy readable by
# the dynamic user. The key is moved there, so that the worker can have read only that copy.
kit="$tmp/kit"
bash "$src/deploy/security/make-security.sh" "$kit" coord:coordinator test-solver:solver \
  test-agent:agent >"$tmp/make-security.log" 2>&1 || fail "make-security.sh"
for id in test-solver test-agent; do
  # The same sed as deploy/README.md's; ${CREDENTIALS_DIRECTORY} is Cyclone's to expand.
  # shellcheck disable=SC2016
  sed 's#<PrivateKey>file:.*</PrivateKey>#<PrivateKey>file:${CREDENTIALS_DIRECTORY}/key.pem</PrivateKey>#' \
    "$kit/$id/security.xml" >"$kit/$id/systemd.xml"
  # shellcheck disable=SC2016
  grep -qF '<PrivateKey>file:${CREDENTIALS_DIRECTORY}/key.pem</PrivateKey>' "$kit/$id/systemd.xml" ||
    fail "the sed made no credential path in $id/systemd.xml"
  mkdir -p "$tmp/credentials/$id"
  mv "$kit/$id/key.pem" "$tmp/credentials/$id/key.pem"
done
write_env test-solver "$profile,file://$kit/test-solver/systemd.xml"
write_env test-agent "$profile,file://$kit/test-agent/systemd.xml" "MCSP_ROBOT=hrp2"
start_as_unit solver test-solver "CREDENTIALS_DIRECTORY=$tmp/credentials/test-solver"
start_as_unit agent test-agent "CREDENTIALS_DIRECTORY=$tmp/credentials/test-agent"
wait_ready test-solver "${pids[0]}" secured
# MemoryDenyWriteExecute=yes holds only while nothing the worker maps needs W+X: no executable
# stack, no text relocations, also in the DDS Security plugins Cyclone loads at run time.
if command -v readelf >/dev/null 2>&1; then
  checked=0
  # shellcheck disable=SC2013 # paths without spaces (/usr/lib/...)
  for lib in $(awk '$2 ~ /x/ && $6 ~ /^\// { print $6 }' "/proc/${pids[0]}/maps" | sort -u); do
    stack=$(readelf -lW "$lib" 2>/dev/null | awk '$1 == "GNU_STACK" { print $7 }')
    [ "$stack" != "RWE" ] || fail "$lib wants an executable stack: MemoryDenyWriteExecute=yes would break it"
    ! readelf -dW "$lib" 2>/dev/null | grep -q TEXTREL ||
      fail "$lib has text relocations: MemoryDenyWriteExecute=yes would break it"
    checked=$((checked + 1))
  done
  grep -q 'libdds_security_auth' "/proc/${pids[0]}/maps" || fail "secured: the solver loaded no DDS Security plugin"
  echo "3 (secured): none of the $checked files the secured solver maps executable needs W+X"
fi
serve_plan secured "$profile,file://$kit/coord/security.xml"
echo ok
