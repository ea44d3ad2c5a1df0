find_package(GTest REQUIRED)
# Under ISPH_SANITIZE the sanitizers check the libraries' code (isph_sim, isph_render, isph_app,
# the executables), which the tests run; the test files themselves are built without them, at
# -O1: a test file took 27 s instrumented at -O2 against 9 s so, and the test files are half of
# the build (bench/README.md, "The test suite's time"). Their executables still link the
# sanitizers' runtimes, so every allocation is checked.
if(ISPH_SANITIZE)
  add_compile_options(-O1)
endif()
include(GoogleTest)
# one gtest binary per library; test files mirror the source tree (tests/sim/<concern>/)
file(GLOB_RECURSE ISPH_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*_test.cpp)
file(GLOB ISPH_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
file(GLOB ISPH_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
set(ISPH_TEST_DEFS ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}"
    ISPH_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/data/reference")
# the test files share their heavy headers (gtest, Eigen, the standard library): each test
# target compiles them once, not once a file
set(ISPH_TEST_PCH <gtest/gtest.h> <Eigen/Core> <Eigen/Dense> <cmath> <vector> <string> <algorithm>
    <filesystem>)
# and the test files of one folder (a concern) build as one unity file: they share the project's
# headers too, the larger part of a test file's compile time (bench/README.md, "The test files as
# unity builds"). Each file keeps its helpers in a namespace named after the file (inside its
# folder's: isph::prediction_test, isph::render::camera_test), so that no file-local name of one
# file meets another's. ISPH_UNITY_TESTS=OFF builds each file alone, which checks that every file
# includes what it uses (a header an earlier file of the group included is visible to the later).
option(ISPH_UNITY_TESTS "Build the test files of a folder as one unity file" ON)
function(isph_unity_by_folder target)
  if(NOT ISPH_UNITY_TESTS)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  get_target_property(sources ${target} SOURCES)
  foreach(source ${sources})
    get_filename_component(folder ${source} DIRECTORY)
    file(RELATIVE_PATH folder ${CMAKE_CURRENT_SOURCE_DIR} ${folder})
    string(MAKE_C_IDENTIFIER "${target}_${folder}" group)
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP ${group})
  endforeach()
endfunction()
if(ISPH_SIM_TESTS)
  add_executable(isph_sim_tests ${ISPH_SIM_TESTS})
  target_link_libraries(isph_sim_tests PRIVATE isph_sim GTest::gtest_main)
  target_precompile_headers(isph_sim_tests PRIVATE ${ISPH_TEST_PCH})
  isph_unity_by_folder(isph_sim_tests)
  # the shared test helpers (run_scene.hpp, test_matrices.hpp) sit in tests/sim
  target_include_directories(isph_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
  target_compile_definitions(isph_sim_tests PRIVATE ${ISPH_TEST_DEFS})
  gtest_discover_tests(isph_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endif()
if(ISPH_RENDER_TESTS)
  add_executable(isph_render_tests ${ISPH_RENDER_TESTS})
  target_link_libraries(isph_render_tests PRIVATE isph_render GTest::gtest_main)
  target_precompile_headers(isph_render_tests PRIVATE ${ISPH_TEST_PCH})
  isph_unity_by_folder(isph_render_tests)
  target_compile_definitions(isph_render_tests PRIVATE ${ISPH_TEST_DEFS})
  gtest_discover_tests(isph_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
if(ISPH_APP_TESTS)
  add_executable(isph_app_tests ${ISPH_APP_TESTS})
  target_link_libraries(isph_app_tests PRIVATE isph_app GTest::gtest_main)
  target_precompile_headers(isph_app_tests PRIVATE ${ISPH_TEST_PCH})
  isph_unity_by_folder(isph_app_tests)
  target_compile_definitions(isph_app_tests PRIVATE ${ISPH_TEST_DEFS}
      ISPH_RENDER_EXE="$<TARGET_FILE:isph-render>"
      ISPH_COMPARE_EXE="$<TARGET_FILE:isph-compare>")
  add_dependencies(isph_app_tests isph-render isph-compare)
  gtest_discover_tests(isph_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endif()
# scripts/sheet.py (matplotlib snapshot sheets) end to end
add_test(NAME Sheet.DamBreakTinyMakesAPrintSheet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/sheet_test.sh $<TARGET_FILE:isph-render>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_output/sheet)
set_tests_properties(Sheet.DamBreakTinyMakesAPrintSheet PROPERTIES TIMEOUT 300)
# scripts/check_layers.py: the include layers of sim/ (clean, and it catches an upward include)
add_test(NAME Layers.CheckRefusesUpwardIncludes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers_test.py ${PROJECT_SOURCE_DIR})
# sim/distributed: one binary run by mpiexec on 1, 2 and 3 ranks (tests/distributed/mpi_main.cpp
# reports every rank's failures). --oversubscribe: more ranks than cores (CI has 2); Open MPI
# refuses root unless told, and CI runs as root: the harness tells it, not the user's shell.
file(GLOB ISPH_DISTRIBUTED_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/distributed/*.cpp)
add_executable(isph_distributed_tests ${ISPH_DISTRIBUTED_TESTS})
target_link_libraries(isph_distributed_tests PRIVATE isph_sim GTest::gtest)
# the sim tests' precompiled headers: the same flags, definitions and headers
target_precompile_headers(isph_distributed_tests REUSE_FROM isph_sim_tests)
isph_unity_by_folder(isph_distributed_tests)
target_include_directories(isph_distributed_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_compile_definitions(isph_distributed_tests PRIVATE ${ISPH_TEST_DEFS})
foreach(ranks 1 2 3)
  add_test(NAME Distributed.Ranks${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:isph_distributed_tests>)
  set_tests_properties(Distributed.Ranks${ranks} PROPERTIES TIMEOUT 300
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
add_test(NAME Distributed.RenderDamBreakOnTwoAndThreeRanks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_render_test.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:isph-render> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/test_output/mpi_render)
set_tests_properties(Distributed.RenderDamBreakOnTwoAndThreeRanks PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME Distributed.KilledRankResumesBitIdentical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_resume_test.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:isph-render> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/test_output/mpi_resume)
set_tests_properties(Distributed.KilledRankResumesBitIdentical PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# every test executable as one target (scripts/sanitize.sh builds it): a build of several targets
# (`--target a b`) builds them one after another, CMake's top Makefile being .NOTPARALLEL, and a
# core idled at each link
add_custom_target(isph_tests)
foreach(t isph_sim_tests isph_render_tests isph_app_tests isph_distributed_tests)
  if(TARGET ${t})
    add_dependencies(isph_tests ${t})
  endif()
endforeach()
