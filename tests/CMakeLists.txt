include(GoogleTest)
# One GoogleTest executable per module: tests/<folder>/*_test.cpp -> <name>_test,
# where <folder> mirrors the module's folder in the source tree.
function(pegaso_module_test name folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name}_test ${srcs})
  target_link_libraries(${name}_test PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name}_test PRIVATE PEGASO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pegaso_precompile(${name}_test <gtest/gtest.h> <gmock/gmock.h> ${PEGASO_TEST_PCH_${name}})
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS ${name})
endfunction()

# What each module's tests include besides GoogleTest, to precompile.
set(PEGASO_TEST_PCH_sim <fcl/fcl.h> <Eigen/Dense> <nlohmann/json.hpp>)
set(PEGASO_TEST_PCH_vision <opencv2/core.hpp>)
set(PEGASO_TEST_PCH_planner <fcl/fcl.h> <Eigen/Dense>)
set(PEGASO_TEST_PCH_physics <fcl/fcl.h> <Eigen/Dense> <nlohmann/json.hpp> <opencv2/core.hpp>)
set(PEGASO_TEST_PCH_report <nlohmann/json.hpp>)
set(PEGASO_TEST_PCH_cli <nlohmann/json.hpp>)
set(PEGASO_TEST_PCH_mc <nlohmann/json.hpp>)
pegaso_module_test(reasoning reasoning reasoning)
pegaso_module_test(sim sim sim scenario)
pegaso_module_test(vision vision vision)
pegaso_module_test(golog controller/golog golog scenario)
pegaso_module_test(planner controller/planner planner scenario)
pegaso_module_test(monitor controller/monitor monitor loop)
pegaso_module_test(scenario bench/scenario scenario)
pegaso_module_test(mc bench/mc mc scenario)
pegaso_module_test(io bench/io io)
pegaso_module_test(physics bench/physics physics)
pegaso_module_test(report bench/report report)
pegaso_module_test(cli bench/cli cli)
# The tests of the command line (and of the child processes of bench/io) run
# the built pegaso.
foreach(t cli_test io_test)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE PEGASO_BIN="$<TARGET_FILE:pegaso>")
    add_dependencies(${t} pegaso)
  endif()
endforeach()
# Every comment, README and document names only repository paths that exist.
add_test(NAME doc_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths.sh)
set_tests_properties(doc_paths PROPERTIES LABELS docs)
# report.html of `pegaso run`, rendered by headless Chromium (bench/quickstart.sh
# test installs it and python3).
if(TARGET pegaso)
  add_test(NAME report_browser
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/report/report_browser_test.py
                   $<TARGET_FILE:pegaso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(report_browser PROPERTIES LABELS "bench;browser" TIMEOUT 900)
  # report.html of `pegaso mc` (its plots drawn by gnuplot) on express_pallet
  # and express_pallet_mismatch, rendered by headless Chromium.
  add_test(NAME mc_report_browser
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/report/mc_report_browser_test.py
                   $<TARGET_FILE:pegaso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mc_report_browser PROPERTIES LABELS "bench;browser" TIMEOUT 900)
  # runs.jsonl.zst of a model-world `pegaso mc` read by pandas, in Debian's
  # python3 (bench/quickstart.sh test installs python3-pandas and
  # python3-zstandard for it, not for another python3 on PATH).
  add_test(NAME runs_pandas
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/mc/runs_pandas_test.py
                   $<TARGET_FILE:pegaso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(runs_pandas PROPERTIES LABELS "bench;cli;pandas" TIMEOUT 300)
  # bench/mc/paired.py on a physics MC's runs and on copies changed in known ways.
  add_test(NAME mc_paired
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/mc/paired_test.py
                   $<TARGET_FILE:pegaso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mc_paired PROPERTIES LABELS "bench;cli;paired" TIMEOUT 300)
  # bench/slurm on a private single-node Slurm cluster started in a temporary
  # folder (bench/quickstart.sh test installs slurm-wlm and munge).
  add_test(NAME slurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/slurm/slurm_test.sh
                   $<TARGET_FILE:pegaso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm PROPERTIES LABELS "bench;slurm" TIMEOUT 600)
endif()
# The layering check (.ci/layering) on a copy of the tree, and on forbidden
# includes and links added to it.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS layering)
