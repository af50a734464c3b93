#!/usr/bin/env bash
# The fleet under DDS Security, with identities made by deploy/security/make-security.sh in a
# fresh folder:
#   a. coordinator, agent and joint solver worker, each with its own identity, plan biped_flat
#      equal to the in-process plan, and mcsp-record with an observer identity (added to the
#      kit by a second run) records it;
#   b. meanwhile a worker without credentials and a worker whose certificate comes from
#      another CA (same subject name) wait on the same tag: neither is ever matched, neither
#      loads the scenario;
#   c. a worker's identity used by mcsp-coordinator is refused by access control (it may not
#      write mcsp/scenario): the coordinator fails, and no secured worker loads its plan;
#   e. the solver's identity revoked (make-security.sh --revoke): with the new revocation list
#      it cannot start, and without the list (a thief's copy) the fleet, which holds the list,
#      refuses its handshakes while the agent alone still plans biped_flat.
# With --netns instead (root only, exit 77 where network namespaces cannot be made):
#   d. the secured fleet across two namespaces joined by a veth pair (coordinator in one,
#      agent and solver in the other; lan-multicast.xml profile) plans biped_flat equal to the
#      in-process plan.
# Every process is bounded by timeout and stopped on exit; nothing is left behind. Long-lived
# ones run under timeout --foreground, which passes one SIGTERM on to the program (without it,
# timeout signals the program and then its process group again, and mcsp's second-signal rule
# makes it _exit(130) before a clean stop).
set -u
netns=0
if [ "${1:-}" = "--netns" ]; then
  netns=1
  shift
fi
if [ $# -ne 2 ]; then
  echo "usage: secure_fleet_test.sh [--netns] BIN_DIR SRC_DIR"
  exit 2
fi
bin="$1"
src="$2"
scenario="$src/scenarios/biped_flat.pbtxt"
make_kit="$src/deploy/security/make-security.sh"
tag="secure-$$"
tmp=$(mktemp -d)
pids=()
nsa=""
nsb=""

# shellcheck source=tests/lib/processes.sh
source "$(dirname "$0")/../lib/processes.sh"
cleanup() {
  stop_all
  [ -n "$nsa" ] && ip netns del "$nsa" 2>/dev/null
  [ -n "$nsb" ] && ip netns del "$nsb" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# wait_for FILE TEXT SECONDS: until FILE holds TEXT.
wait_for() {
  local deadline=$((SECONDS + $3))
  until grep -qF -- "$2" "$1" 2>/dev/null; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.1
  done
}
same_plan() { diff <(grep -v '_time_s' "$tmp/ref.pbtxt") <(grep -v '_time_s' "$1") >/dev/null; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# In the namespaces only root can run; check before making anything.
if [ "$netns" -eq 1 ]; then
  id=$(($$ % 10000))
  if [ "$(id -u)" -ne 0 ] || ! ip netns add "mc$id-sa" 2>/dev/null; then
    echo "SKIP: cannot create network namespaces here (needs root and CAP_NET_ADMIN)"
    exit 77
  fi
  nsa="mc$id-sa"
  # Made but not enterable (a chroot whose / is no mount point: ip netns exec cannot remount
  # /sys inside the namespace).
  if ! why=$(ip netns exec "$nsa" true 2>&1); then
    echo "SKIP: cannot enter a network namespace here: $why"
    exit 77
  fi
fi

kit="$tmp/kit"
bash "$make_kit" "$kit" >"$tmp/make-security.log" 2>&1 || fail "make-security.sh $kit"
for n in coordinator agent solver; do
  [ -s "$kit/$n/security.xml" ] || fail "make-security.sh made no $n/security.xml"
done
"$bin/mcsp-plan" "$scenario" --in-process --quiet --out "$tmp/ref.pbtxt" >/dev/null 2>&1 ||
  fail "in-process plan"

if [ "$netns" -eq 1 ]; then
  # d. Two "hosts".
  nsb="mc$id-sb"
  va="mc$id-sva"
  vb="mc$id-svb"
  ip netns add "$nsb" || fail "second namespace"
  ip link add "$va" type veth peer name "$vb" || fail "veth pair"
  ip link set "$va" netns "$nsa" || fail "veth into $nsa"
  ip link set "$vb" netns "$nsb" || fail "veth into $nsb"
  ip -n "$nsa" addr add 10.231.78.1/24 dev "$va"
  ip -n "$nsb" addr add 10.231.78.2/24 dev "$vb"
  for pair in "$nsa:$va" "$nsb:$vb"; do
    ns=${pair%%:*}
    dev=${pair##*:}
    ip -n "$ns" link set lo up
    ip -n "$ns" link set "$dev" up
    ip -n "$ns" route add 224.0.0.0/4 dev "$dev" # multicast discovery goes out on the veth
  done
  profile="file://$src/deploy/cyclonedds/lan-multicast.xml"
  ip netns exec "$nsb" env CYCLONEDDS_URI="$profile,file://$kit/agent/security.xml" \
    MCSP_INTERFACE="$vb" timeout --foreground -s KILL 200 "$bin/mcsp-agent" --robot hrp2 --id agent-hrp2 \
    --tag "$tag" >"$tmp/d-agent.log" 2>&1 &
  pids+=($!)
  ip netns exec "$nsb" env CYCLONEDDS_URI="$profile,file://$kit/solver/security.xml" \
    MCSP_INTERFACE="$vb" timeout --foreground -s KILL 200 "$bin/mcsp-solver" --id solver-1 \
    --tag "$tag" >"$tmp/d-solver.log" 2>&1 &
  pids+=($!)
  start=$(now)
  ip netns exec "$nsa" env CYCLONEDDS_URI="$profile,file://$kit/coordinator/security.xml" \
    MCSP_INTERFACE="$va" timeout -s KILL 120 "$bin/mcsp-coordinator" "$scenario" --quiet \
    --tag "$tag" --expect-workers 2 --worker-wait 30 --out "$tmp/d.pbtxt" \
    >"$tmp/d-coordinator.log" 2>&1
  rc=$?
  took=$(elapsed "$start" "$(now)")
  [ "$rc" -eq 0 ] || fail "d: secured coordinator across namespaces exited $rc"
  same_plan "$tmp/d.pbtxt" || fail "d: plan differs from the in-process plan"
  grep -q "worker solver-1 joined: solver on" "$tmp/d-coordinator.log" || fail "d: no remote solver"
  grep -q "worker agent-hrp2 joined" "$tmp/d-coordinator.log" || fail "d: no remote agent"
  echo "d: secured fleet over the veth (multicast discovery) equals the in-process plan (coordinator ${took} s)"
  echo ok
  exit 0
fi

profile="file://$src/deploy/cyclonedds/loopback.xml"
secured() { echo "$profile,file://$kit/$1/security.xml"; }

# An observer added to the existing kit, as for a new host.
cp "$kit/ca/identity_ca.pem" "$kit/solver/key.pem" "$tmp/"
bash "$make_kit" "$kit" rec:observer >"$tmp/make-observer.log" 2>&1 || fail "make-security.sh $kit rec:observer"
if ! cmp -s "$tmp/identity_ca.pem" "$kit/ca/identity_ca.pem" || ! cmp -s "$tmp/key.pem" "$kit/solver/key.pem"; then
  fail "the second make-security.sh run changed the CA or the solver's key"
fi
rm -f "$tmp/identity_ca.pem" "$tmp/key.pem"

# Another CA's identity with the same subject (CN=solver,O=mcsp) and a valid grant of its own.
bash "$make_kit" "$tmp/foreign" solver:solver >"$tmp/make-foreign.log" 2>&1 ||
  fail "make-security.sh $tmp/foreign"

# start NAME URI PROGRAM ARGS...: a worker in the background, its log in NAME.log.
start() {
  local name="$1" uri="$2"
  shift 2
  CYCLONEDDS_URI="$uri" timeout --foreground -s KILL 200 "$@" --tag "$tag" >"$tmp/$name.log" 2>&1 &
  pids+=($!)
}
start intruder-plain "$profile" "$bin/mcsp-solver" --id intruder-plain
start intruder-foreign "$profile,file://$tmp/foreign/solver/security.xml" \
  "$bin/mcsp-solver" --id intruder-foreign
start agent "$(secured agent)" "$bin/mcsp-agent" --robot hrp2 --id agent-hrp2
start solver "$(secured solver)" "$bin/mcsp-solver" --id solver-1
for w in intruder-plain intruder-foreign agent solver; do
  wait_for "$tmp/$w.log" "ready" 20 || fail "$w never got ready"
done
CYCLONEDDS_URI="$(secured rec)" timeout --foreground -s KILL 200 "$bin/mcsp-record" -o "$tmp/a.mcap" \
  --tag "$tag" >"$tmp/recorder.log" 2>&1 &
recorder=$!
pids+=("$recorder")
wait_for "$tmp/recorder.log" "recording" 20 || fail "mcsp-record (observer) never started"

# a. The secured fleet.
plan_a="secure-$$-a"
start_a=$(now)
CYCLONEDDS_URI="$(secured coordinator)" timeout -s KILL 120 "$bin/mcsp-coordinator" "$scenario" \
  --quiet --tag "$tag" --plan-id "$plan_a" --expect-workers 2 --worker-wait 30 \
  --out "$tmp/a.pbtxt" >"$tmp/a-coordinator.log" 2>&1
rc=$?
took=$(elapsed "$start_a" "$(now)")
[ "$rc" -eq 0 ] || fail "a: secured coordinator exited $rc"
same_plan "$tmp/a.pbtxt" || fail "a: plan differs from the in-process plan"
grep -q "worker solver-1 joined: solver on" "$tmp/a-coordinator.log" || fail "a: solver-1 never joined"
grep -q "worker agent-hrp2 joined" "$tmp/a-coordinator.log" || fail "a: agent-hrp2 never joined"
grep -q "plan $plan_a loaded" "$tmp/solver.log" || fail "a: solver-1 never loaded the plan"
kill -TERM "$recorder"
wait "$recorder"
rc=$?
[ "$rc" -eq 0 ] || fail "a: mcsp-record exited $rc"
for t in mcsp/scenario mcsp/solve_request mcsp/solve_result mcsp/worker_status mcsp/plan; do
  grep -q "+ $t (" "$tmp/recorder.log" || fail "a: mcsp-record (observer) never saw a writer of $t"
done
grep -q "wrote $tmp/a.mcap: [1-9][0-9]* messages" "$tmp/recorder.log" || fail "a: mcsp-record recorded nothing"
echo "a: secured fleet (own identity each) equals the in-process plan (coordinator ${took} s); the observer recorded it"

# b. Neither intruder was matched, and both are still there (so nothing was missed by a crash).
for w in intruder-plain intruder-foreign; do
  ! grep -q "worker $w joined" "$tmp/a-coordinator.log" || fail "b: the coordinator matched $w"
  ! grep -q "loaded" "$tmp/$w.log" || fail "b: $w loaded a plan"
done
for i in 0 1; do
  kill -0 "${pids[$i]}" 2>/dev/null || fail "b: an intruder worker died early"
done
# The foreign identity did meet the fleet: its handshakes were refused on certificate grounds.
grep -q "Certificate not valid" "$tmp/intruder-foreign.log" ||
  fail "b: the worker from another CA never tried a handshake (was the fleet discovered at all?)"
echo "b: a worker without credentials and one from another CA were never matched"

# c. A worker's identity acting as coordinator.
plan_c="secure-$$-c"
CYCLONEDDS_URI="$(secured solver)" timeout -s KILL 60 "$bin/mcsp-coordinator" "$scenario" \
  --quiet --tag "$tag" --plan-id "$plan_c" --expect-workers 1 --worker-wait 10 \
  --out "$tmp/c.pbtxt" >"$tmp/c-coordinator.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || fail "c: mcsp-coordinator with the solver's identity succeeded"
grep -q "Not Allowed By Security" "$tmp/c-coordinator.log" ||
  fail "c: mcsp-coordinator with the solver's identity failed (exit $rc) without the DDS refusal"
sleep 2 # anything it had sent would have arrived by now
for w in agent solver intruder-plain intruder-foreign; do
  ! grep -q "plan $plan_c" "$tmp/$w.log" || fail "c: $w saw plan $plan_c"
done
echo "c: the solver's identity may not coordinate (exit $rc: $(grep -m1 -o 'DDS: .*' "$tmp/c-coordinator.log"))"

stop_all

# f. The local fleet, secured by one option: mcsp-plan --security DIR (and MCSP_SECURITY) gives
# each child its role's identity; a folder without them is refused before anything starts.
start_f=$(now)
timeout -s KILL 120 "$bin/mcsp-plan" "$scenario" --quiet --security "$kit" --out "$tmp/f.pbtxt" \
  >"$tmp/f-plan.log" 2>&1
rc=$?
took=$(elapsed "$start_f" "$(now)")
[ "$rc" -eq 0 ] || fail "f: mcsp-plan --security exited $rc"
same_plan "$tmp/f.pbtxt" || fail "f: plan differs from the in-process plan"
MCSP_SECURITY="$kit" timeout -s KILL 120 "$bin/mcsp-plan" "$scenario" --quiet \
  --out "$tmp/f2.pbtxt" >"$tmp/f2-plan.log" 2>&1 || fail "f: mcsp-plan with MCSP_SECURITY exited $?"
same_plan "$tmp/f2.pbtxt" || fail "f: plan with MCSP_SECURITY differs from the in-process plan"
mkdir -p "$tmp/empty-kit"
timeout -s KILL 30 "$bin/mcsp-plan" "$scenario" --quiet --security "$tmp/empty-kit" \
  --out "$tmp/f3.pbtxt" >"$tmp/f3-plan.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "f: mcsp-plan --security with an empty folder exited $rc, not 2"
grep -q "no readable $tmp/empty-kit/agent/security.xml" "$tmp/f3-plan.log" ||
  fail "f: the refusal does not name the missing file"
timeout -s KILL 30 "$bin/mcsp-plan" "$scenario" --quiet --security "$kit" --domain 231 \
  >"$tmp/f4-plan.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "covers domains 0..230" "$tmp/f4-plan.log" ||
  fail "f: mcsp-plan --security --domain 231 exited $rc without naming the domain range"
echo "f: mcsp-plan --security DIR equals the in-process plan (${took} s); MCSP_SECURITY too; an empty DIR exits 2"

# e. Revocation. The thief keeps a copy of the solver's files and drops the revocation list.
stolen="$tmp/stolen"
cp -r "$kit/solver" "$stolen"
sed -e "s#$kit/solver/#$stolen/#" "$kit/solver/security.xml" >"$stolen/with-crl.xml"
sed -e '/<CRL>/d' "$stolen/with-crl.xml" >"$stolen/security.xml"
bash "$make_kit" --revoke solver "$kit" >"$tmp/make-revoke.log" 2>&1 || fail "make-security.sh --revoke solver"
[ ! -e "$kit/solver" ] || fail "e: $kit/solver is still there after --revoke"
CYCLONEDDS_URI="$profile,file://$stolen/with-crl.xml" timeout -s KILL 30 "$bin/mcsp-solver" \
  --id solver-revoked --tag "$tag" >"$tmp/e-revoked.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || fail "e: the revoked solver started although it holds the new list"
grep -q "certificate revoked" "$tmp/e-revoked.log" || fail "e: the revoked solver failed (exit $rc) for another reason"
start e-agent "$(secured agent)" "$bin/mcsp-agent" --robot hrp2 --id agent-hrp2
start e-stolen "$profile,file://$stolen/security.xml" "$bin/mcsp-solver" --id solver-stolen
for w in e-agent e-stolen; do
  wait_for "$tmp/$w.log" "ready" 20 || fail "$w never got ready"
done
wait_for "$tmp/e-agent.log" "certificate revoked" 20 || fail "e: the agent never refused the revoked solver"
plan_e="secure-$$-e"
CYCLONEDDS_URI="$(secured coordinator)" timeout -s KILL 120 "$bin/mcsp-coordinator" "$scenario" \
  --quiet --tag "$tag" --plan-id "$plan_e" --expect-workers 1 --worker-wait 30 \
  --out "$tmp/e.pbtxt" >"$tmp/e-coordinator.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "e: secured coordinator (agent only) exited $rc"
same_plan "$tmp/e.pbtxt" || fail "e: plan differs from the in-process plan"
grep -q "worker agent-hrp2 joined" "$tmp/e-coordinator.log" || fail "e: agent-hrp2 never joined"
! grep -q "worker solver-stolen joined" "$tmp/e-coordinator.log" || fail "e: the coordinator matched the revoked solver"
! grep -q "loaded" "$tmp/e-stolen.log" || fail "e: the revoked solver loaded a plan"
echo "e: a revoked identity cannot start with the list and is refused by the fleet without it"

stop_all
echo "d (two namespaces): secure_fleet_test.sh --netns (ctest fleet_secure_netns)"
echo ok
