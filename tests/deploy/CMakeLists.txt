# The systemd units of deploy/systemd/: their restart, stop and sandbox lines, systemd-analyze
# verify (also with deploy/README.md's DDS Security drop-in), and a solver and an agent started
# the way the units start them serving a plan, plain and secured, each stopping on SIGTERM with
# exit 0 within the unit's TimeoutStopSec. It starts the fleet's programs: they are built first.
add_test(NAME deploy_systemd_units
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_systemd_units PROPERTIES LABELS deploy TIMEOUT 120)
