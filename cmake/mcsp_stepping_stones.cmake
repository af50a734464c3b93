# The stepping-stones family (scenarios/generate_stepping_stones.py): fields of 10, 100, 1000
# and 4000 stones in build/stepping_stones (the loader takes at most 4096 surfaces), for the search benchmark and the tests of the
# surface index (issue 19). Generated, not bundled: the largest is megabytes of text.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(MCSP_STONES_DIR ${PROJECT_BINARY_DIR}/stepping_stones)
set(MCSP_STONES_SIZES 10 100 1000 4000)
set(stones_outputs)
foreach(n IN LISTS MCSP_STONES_SIZES)
  set(out ${MCSP_STONES_DIR}/stepping_stones_${n}.pbtxt ${MCSP_STONES_DIR}/stepping_stones_${n}.urdf)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scenarios/generate_stepping_stones.py
            --stones ${n} --out ${MCSP_STONES_DIR}
    DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/generate_stepping_stones.py
            ${PROJECT_SOURCE_DIR}/scenarios/generate_scenarios.py
    COMMENT "Generating stepping_stones_${n}"
    VERBATIM)
  list(APPEND stones_outputs ${out})
endforeach()
add_custom_target(mcsp_stepping_stones ALL DEPENDS ${stones_outputs})
