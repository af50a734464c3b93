# Sourced by the third-party robot tests: plan a scenario through the local DDS fleet and check
# the plan with mcsp-validate, requiring its collision pairs to be checked.
# plan_and_validate SCENARIO NAME MIN_PAIRS TIME_LIMIT: uses $bin and $tmp, writes
# $tmp/plan.pbtxt and $tmp/plan.json, calls fail (defined by the caller) on any failure.
plan_and_validate() {
  local scenario="$1" name="$2" min_pairs="$3" limit="$4"
  timeout --kill-after=20 $((limit + 100)) "$bin/mcsp-plan" "$scenario" --workers 1 \
    --time-limit "$limit" --quiet --out "$tmp/plan.pbtxt" --json "$tmp/plan.json" \
    >"$tmp/plan.log" 2>&1
  local rc=$?
  [ "$rc" -eq 0 ] || fail "mcsp-plan exited $rc"
  grep -h "$name: solved" "$tmp/plan.log" || fail "no solved line"
  "$bin/mcsp-validate" "$scenario" "$tmp/plan.pbtxt" >"$tmp/validate.log" 2>&1 ||
    { cat "$tmp/validate.log"; fail "the plan does not validate"; }
  local pairs
  pairs=$(sed -n 's/^collision pairs *\([0-9]*\) checked.*/\1/p' "$tmp/validate.log")
  [ -n "$pairs" ] && [ "$pairs" -gt "$min_pairs" ] ||
    { cat "$tmp/validate.log"; fail "only '$pairs' pairs checked"; }
  grep "minimum distance\|collision pairs" "$tmp/validate.log"
}
