# C++ tests of the VTK filters (GoogleTest; each test case becomes a ctest test).
include(GoogleTest)
file(GLOB POLYCUBE_FILTER_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS POLYCUBE_FILTER_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(Filters${test_name} "${test_source}" FilterTestUtilities.h)
  target_link_libraries(Filters${test_name} PRIVATE
    Polycube::PolycubeFilters PolycubeCore PolycubeTestGenerator
    VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOXML VTK::FiltersCore VTK::FiltersVerdict VTK::CommonCore
    GTest::gtest GTest::gtest_main)
  target_include_directories(Filters${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(Filters${test_name} PRIVATE POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}"
    POLYCUBE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  vtk_module_autoinit(TARGETS Filters${test_name} MODULES Polycube::PolycubeFilters VTK::IOGeometry VTK::IOXML)
  gtest_discover_tests(Filters${test_name} TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filters)
endforeach()

# The command-line tool on good and bad input: exit status and message.
set(cli "$<TARGET_FILE:polycube>")
set(out "${CMAKE_CURRENT_BINARY_DIR}/cli")
file(MAKE_DIRECTORY "${out}")
add_test(NAME CLI.LabelFandisk
  COMMAND ${cli} label "${POLYCUBE_DATA_DIR}/fandisk.obj" -o "${out}/fandisk_labeled.vtp")
set_tests_properties(CLI.LabelFandisk PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "labeled 12946 triangles")
foreach(case IN ITEMS
    "woody_open|open surface: 119 boundary edges"
    "suzanne_nonmanifold_open|1 non-manifold edge"
    "cow_pinched_vertex|1 non-manifold \\(pinched\\) vertex")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 model)
  list(GET parts 1 message)
  add_test(NAME CLI.Rejects.${model}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=label;${POLYCUBE_DATA_DIR}/bad/${model}.obj;-o;${out}/${model}.vtp"
      "-DEXPECT=${message}" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
  set_tests_properties(CLI.Rejects.${model} PROPERTIES LABELS cli)
endforeach()
add_test(NAME CLI.RejectsMissingFile
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=label;${out}/no_such_file.obj;-o;${out}/x.vtp"
    "-DEXPECT=cannot open" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
add_test(NAME CLI.RejectsBadOption
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=label;${POLYCUBE_DATA_DIR}/fandisk.obj;-o;${out}/x.vtp;--fidelity;abc"
    "-DEXPECT=--fidelity expects a number" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.RejectsMissingFile CLI.RejectsBadOption PROPERTIES LABELS cli)

# validate: mambo_B0's graph-cut labeling is a valid polycube (exit 0); fandisk's closest-axis
# labeling is not (exit 3, the failing condition named).
add_test(NAME CLI.LabelForValidation
  COMMAND ${CMAKE_COMMAND} -E chdir "${out}" sh -c
    "'${cli}' label '${POLYCUBE_DATA_DIR}/mambo_B0.obj' -o mambo_labeled.vtp && '${cli}' label '${POLYCUBE_DATA_DIR}/fandisk.obj' --method closest -o fandisk_closest.vtp")
set_tests_properties(CLI.LabelForValidation PROPERTIES FIXTURES_SETUP labeled_models LABELS cli)
add_test(NAME CLI.ValidateValid COMMAND ${cli} validate "${out}/mambo_labeled.vtp" --json)
set_tests_properties(CLI.ValidateValid PROPERTIES FIXTURES_REQUIRED labeled_models LABELS cli
  PASS_REGULAR_EXPRESSION "\"EnhancedValid\": true")
# A proxy search that keeps an exact CAD labeling: mambo_B0's labeling goes to a 5,000-triangle
# proxy and back without one triangle changed.
add_test(NAME CLI.OptimizeOnAProxy
  COMMAND ${cli} optimize "${out}/mambo_labeled.vtp" -o "${out}/mambo_proxy.vtp" --proxy-triangles 5000)
set_tests_properties(CLI.OptimizeOnAProxy PROPERTIES FIXTURES_REQUIRED labeled_models LABELS cli
  PASS_REGULAR_EXPRESSION "valid, validity energy 0, 10 charts, 0 triangles changed \\(searched on a proxy of [0-9]+ triangles")
add_test(NAME CLI.ValidateInvalid
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=validate;${out}/fandisk_closest.vtp" -DEXPECT_STATUS=3
    "-DEXPECT=validity theorem: INVALID.*condition 3" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.ValidateInvalid PROPERTIES FIXTURES_REQUIRED labeled_models LABELS cli)
add_test(NAME CLI.ValidateUnlabeled
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=validate;${POLYCUBE_DATA_DIR}/fandisk.obj" -DEXPECT_STATUS=1
    "-DEXPECT=no cell array 'PolycubeLabel'" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.ValidateUnlabeled PROPERTIES LABELS cli)

# The whole pipeline from the command line on mambo_B0 (valid after optimisation, maps and
# meshes); and stage commands on bad input.
add_test(NAME CLI.RunMambo COMMAND ${cli} run "${POLYCUBE_DATA_DIR}/mambo_B0.obj" -o "${out}/run_mambo" --hexes 1500)
set_tests_properties(CLI.RunMambo PROPERTIES LABELS cli TIMEOUT 600
  PASS_REGULAR_EXPRESSION "inverted 0, Hausdorff")
add_test(NAME CLI.DeformRejectsUnlabeled
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=deform;${POLYCUBE_DATA_DIR}/fandisk.obj;-o;${out}/x.vtu" -DEXPECT_STATUS=1
    "-DEXPECT=no cell array 'PolycubeLabel'" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
add_test(NAME CLI.ExtractRejectsSurface
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli} "-DARGS=extract;${POLYCUBE_DATA_DIR}/fandisk.obj;-o;${out}/x.vtu" -DEXPECT_STATUS=1
    "-DEXPECT=unknown volume format '.obj' \\(use vtu or vtk" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.DeformRejectsUnlabeled CLI.ExtractRejectsSurface PROPERTIES LABELS cli)
add_test(NAME CLI.RunFandisk COMMAND ${cli} run "${POLYCUBE_DATA_DIR}/fandisk.obj" -o "${out}/run_fandisk" --hexes 1500)
set_tests_properties(CLI.RunFandisk PROPERTIES LABELS cli TIMEOUT 600 PASS_REGULAR_EXPRESSION "inverted 0, Hausdorff"
  FIXTURES_SETUP fandisk_run)
# spot's first map has inverted tets under triangles that alone span chart corners; the
# deformation splits them and maps again, and the second map is injective.
add_test(NAME CLI.RunSpotMapIsInjective COMMAND ${cli} run "${POLYCUBE_DATA_DIR}/spot.obj" -o "${out}/run_spot")
set_tests_properties(CLI.RunSpotMapIsInjective PROPERTIES LABELS cli TIMEOUT 600
  PASS_REGULAR_EXPRESSION "spanning chart corners and mapped again: 0 and 0"
  FAIL_REGULAR_EXPRESSION "MapValid = 0;inverted [1-9][0-9]*, Hausdorff" FIXTURES_SETUP spot_run)
# report.json must be strict JSON (a map with inverted tets has infinite stretch: null).
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SYSTEM_PYTHON3)
  add_test(NAME CLI.RunReportIsJson COMMAND ${SYSTEM_PYTHON3} -c
    "import json,sys; r=json.load(open(sys.argv[1])); assert r['ok'] and r['hexes']['count'] > 0, r"
    "${out}/run_fandisk/fandisk_report.json")
  set_tests_properties(CLI.RunReportIsJson PROPERTIES LABELS cli FIXTURES_REQUIRED fandisk_run)
  # The quality targets with every default (3000 target hexes, seed 1): no inverted hex, mean
  # scaled Jacobian >= 0.85, Hausdorff distance < 1 % of the diagonal, on all four models (other
  # seeds miss some: the seed study in Documentation/results.md).
  set(check_targets "import json,sys; h=json.load(open(sys.argv[1]))['hexes']; print(h); assert h['inverted'] == 0 and h['min_scaled_jacobian'] > 0 and h['mean_scaled_jacobian'] >= 0.85 and h['relative_hausdorff'] < 0.01, h")
  add_test(NAME CLI.HexTargetsSpot COMMAND ${SYSTEM_PYTHON3} -c "${check_targets}" "${out}/run_spot/spot_report.json")
  set_tests_properties(CLI.HexTargetsSpot PROPERTIES LABELS cli FIXTURES_REQUIRED spot_run)
  # The edge ratio sees what the scaled Jacobian does not: spot's mesh has sheets of needle hexes
  # (the quantisation's thin layers), each counted once, with Verdict's ratio above 100.
  set(check_needles "import json,sys; h=json.load(open(sys.argv[1]))['hexes']; print(h); assert 0 < h['needle_hexes'] < h['count'] and h['max_edge_ratio'] > 100, h")
  add_test(NAME CLI.NeedleHexesSpot COMMAND ${SYSTEM_PYTHON3} -c "${check_needles}" "${out}/run_spot/spot_report.json")
  set_tests_properties(CLI.NeedleHexesSpot PROPERTIES LABELS cli FIXTURES_REQUIRED spot_run)
  foreach(model fandisk mambo_B0 rocker-arm)
    add_test(NAME CLI.RunDefault_${model} COMMAND ${cli} run "${POLYCUBE_DATA_DIR}/${model}.obj" -o "${out}/default_${model}")
    set_tests_properties(CLI.RunDefault_${model} PROPERTIES LABELS cli TIMEOUT 600 FIXTURES_SETUP default_${model})
    add_test(NAME CLI.HexTargets_${model} COMMAND ${SYSTEM_PYTHON3} -c "${check_targets}"
      "${out}/default_${model}/${model}_report.json")
    set_tests_properties(CLI.HexTargets_${model} PROPERTIES LABELS cli FIXTURES_REQUIRED default_${model})
  endforeach()
endif()

# rocker-arm with seed 4: the first mesh is 1.43 % from the surface, and triangles near its far
# hexes face away from their labels; the second attempt searches the labeling again with the
# shape kept there and passes (with no strict round first: few of the labels there are nearly
# perpendicular to their triangles). A budget that cuts no attempt short on a loaded machine.
add_test(NAME CLI.RunRockerArmSeed4KeepsTheShape
  COMMAND ${cli} run "${POLYCUBE_DATA_DIR}/rocker-arm.obj" -o "${out}/run_rocker_seed4" --seed 4 --time-budget 600)
set_tests_properties(CLI.RunRockerArmSeed4KeepsTheShape PROPERTIES LABELS cli TIMEOUT 900
  PASS_REGULAR_EXPRESSION "attempt 2 \\(the shape kept where the mesh is far\\).*passes the quality gates"
  FIXTURES_SETUP rocker_seed4_run)
if(SYSTEM_PYTHON3)
  add_test(NAME CLI.HexTargetsRockerArmSeed4 COMMAND ${SYSTEM_PYTHON3} -c
    "import json,sys; r=json.load(open(sys.argv[1])); a=r['search']['attempts']; print(a); assert len(a) == 2 and a[1]['change'] == 'the shape kept where the mesh is far' and a[1]['passed'], a; h=r['hexes']; assert h['inverted'] == 0 and h['relative_hausdorff'] < 0.01, h"
    "${out}/run_rocker_seed4/rocker-arm_report.json")
  set_tests_properties(CLI.HexTargetsRockerArmSeed4 PROPERTIES LABELS cli FIXTURES_REQUIRED rocker_seed4_run)
endif()

# The stage commands chained through a legacy .vtk file: extract reads what deform wrote.
add_test(NAME CLI.ExtractFromLegacyVTK
  COMMAND ${CMAKE_COMMAND} -E chdir "${out}" sh -c
    "'${cli}' label '${POLYCUBE_DATA_DIR}/mambo_B0.obj' -o mambo_for_vtk.vtp && '${cli}' deform mambo_for_vtk.vtp -o mambo_tets.vtk && '${cli}' extract mambo_tets.vtk -o mambo_from_vtk.vtu --hexes 1000")
set_tests_properties(CLI.ExtractFromLegacyVTK PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "extracted [0-9]+ hexes: .* 0 inverted")

# The thin-layer collapse, asked for: mambo_B0's map has one layer between planes closer than
# half a cell at 1000 hexes; a value other than on or off is refused.
add_test(NAME CLI.ExtractCollapsesThinLayers
  COMMAND ${CMAKE_COMMAND} -E chdir "${out}" sh -c
    "'${cli}' extract mambo_tets.vtk -o mambo_collapsed.vtu --hexes 1000 --collapse-thin-layers on")
set_tests_properties(CLI.ExtractCollapsesThinLayers PROPERTIES LABELS cli DEPENDS CLI.ExtractFromLegacyVTK
  PASS_REGULAR_EXPRESSION "extracted [0-9]+ hexes: .* 0 inverted.* [1-9][0-9]* thin layers? collapsed")
add_test(NAME CLI.CollapseThinLayersNeedsOnOrOff
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli}
    "-DARGS=extract;${POLYCUBE_DATA_DIR}/mambo_B0.obj;-o;${out}/never.vtu;--collapse-thin-layers;maybe" -DEXPECT_STATUS=2
    "-DEXPECT=--collapse-thin-layers must be on or off, not 'maybe'"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.CollapseThinLayersNeedsOnOrOff PROPERTIES LABELS cli)

# The quality gates: a mesh that is written but misses one makes `polycube run` exit 3, saying
# which gate and by how much (mambo_B0's 0.22 % against a gate of 0.1 %).
add_test(NAME CLI.RunFailsQualityGate
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli}
    "-DARGS=run;${POLYCUBE_DATA_DIR}/mambo_B0.obj;-o;${out}/run_gate;--max-hausdorff;0.001;--no-retries" -DEXPECT_STATUS=3
    "-DEXPECT=FAILS the quality gates: Hausdorff distance to the surface 0.215 % of the diagonal \\(at most 0.1 % allowed\\)"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.RunFailsQualityGate PROPERTIES LABELS cli TIMEOUT 300)

# The search: with a gate no mesh of mambo_B0 meets and two attempts, the second is the next
# seed, and the run ends with the better of the two, exit 3.
add_test(NAME CLI.RunRetriesAndListsTheAttempts
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${cli}
    "-DARGS=run;${POLYCUBE_DATA_DIR}/mambo_B0.obj;-o;${out}/run_search;--max-hausdorff;0.001;--attempts;2;--hexes;1000"
    -DEXPECT_STATUS=3 "-DEXPECT=attempt 2 \\(seed 2\\).*attempt 1 of 2|attempt 2 \\(seed 2\\).*attempt 2 of 2"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
set_tests_properties(CLI.RunRetriesAndListsTheAttempts PROPERTIES LABELS cli TIMEOUT 300)
