#!/usr/bin/env bash
# The fleet across two "hosts": network namespaces this test makes, joined by a veth pair whose
# addresses exist only inside them. The coordinator runs in one, an agent and a joint solver
# worker in the other; once with multicast discovery (deploy/cyclonedds/lan-multicast.xml),
# once with unicast peers (unicast-peers.xml, ParticipantIndex=auto). Each plan must equal the
# in-process plan. Processes are stopped before the namespaces are removed; nothing is left.
# Exit 77 (skipped) where namespaces cannot be made.
set -u
bin="$1"
src="$2"
scenario="$src/scenarios/biped_flat.pbtxt"
id=$(( $$ % 10000 ))
nsa="mc$id-a"; nsb="mc$id-b"; va="mc$id-va"; vb="mc$id-vb"
addr_a=10.231.77.1; addr_b=10.231.77.2
tmp=$(mktemp -d)
pids=()

cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 50); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  ip netns del "$nsa" 2>/dev/null
  ip netns del "$nsb" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

if [ "$(id -u)" -ne 0 ] || ! ip netns add "$nsa" 2>/dev/null; then
  echo "SKIP: cannot create network namespaces here (needs root and CAP_NET_ADMIN)"
  exit 77
fi
# Made but not enterable: in a chroot whose / is no mount point, ip netns exec cannot remount
# /sys inside the namespace ("mount --make-rslave / failed").
if ! why=$(ip netns exec "$nsa" true 2>&1); then
  echo "SKIP: cannot enter a network namespace here: $why"
  exit 77
fi
ip netns add "$nsb" || fail "second namespace"
ip link add "$va" type veth peer name "$vb" || fail "veth pair"
ip link set "$va" netns "$nsa" && ip link set "$vb" netns "$nsb" || fail "veth into namespaces"
ip -n "$nsa" addr add "$addr_a/24" dev "$va"
ip -n "$nsb" addr add "$addr_b/24" dev "$vb"
for pair in "$nsa:$va" "$nsb:$vb"; do
  ns=${pair%%:*}; dev=${pair##*:}
  ip -n "$ns" link set lo up
  ip -n "$ns" link set "$dev" up
  ip -n "$ns" route add 224.0.0.0/4 dev "$dev"  # multicast discovery goes out on the veth
done

"$bin/mcsp-plan" "$scenario" --in-process --quiet --out "$tmp/ref.pbtxt" >/dev/null \
  || fail "in-process plan"

same_plan() { diff <(grep -v '_time_s' "$tmp/ref.pbtxt") <(grep -v '_time_s' "$1") >/dev/null; }

run_case() {
  local name="$1" profile="$2" peers_a="$3" peers_b="$4"
  local tag="netns-$name-$$"
  local uri_a="file://$src/deploy/cyclonedds/$profile$peers_a"
  local uri_b="file://$src/deploy/cyclonedds/$profile$peers_b"
  ip netns exec "$nsb" env CYCLONEDDS_URI="$uri_b" MCSP_INTERFACE="$vb" \
    "$bin/mcsp-agent" --robot hrp2 --id agent-hrp2 --tag "$tag" >"$tmp/$name-agent.log" 2>&1 &
  pids+=($!)
  ip netns exec "$nsb" env CYCLONEDDS_URI="$uri_b" MCSP_INTERFACE="$vb" \
    "$bin/mcsp-solver" --id solver-1 --tag "$tag" >"$tmp/$name-solver.log" 2>&1 &
  pids+=($!)
  ip netns exec "$nsa" env CYCLONEDDS_URI="$uri_a" MCSP_INTERFACE="$va" \
    timeout -s KILL 120 "$bin/mcsp-coordinator" "$scenario" --quiet --tag "$tag" \
    --expect-workers 2 --worker-wait 30 --out "$tmp/$name.pbtxt" >"$tmp/$name-coord.log" 2>&1
  local rc=$?
  [ "$rc" -eq 0 ] || fail "$name: coordinator exited $rc"
  same_plan "$tmp/$name.pbtxt" || fail "$name: plan differs from the in-process plan"
  grep -q "worker solver-1 joined: solver on" "$tmp/$name-coord.log" || fail "$name: no remote worker"
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  pids=()
  echo "$name: plan over the veth equals the in-process plan"
}

run_case multicast lan-multicast.xml "" ""
run_case unicast unicast-peers.xml \
  ",<Discovery><Peers><Peer Address=\"$addr_b\"/></Peers></Discovery>" \
  ",<Discovery><Peers><Peer Address=\"$addr_a\"/></Peers></Discovery>"
echo ok
