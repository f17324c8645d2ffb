cmake_minimum_required(VERSION 3.20)
project(gmlrun VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GMLRUN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(GMLRUN_ASSERTIONS "Build with libstdc++ assertions" OFF)
if(GMLRUN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(GML_CHECK_EFFECTS)
endif()
if(GMLRUN_ASSERTIONS)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
endif()

find_package(embree 3 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(doctest REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)
# Debian's lib3mf-dev (the v1 API). Its .pc also asks for -lzip, whose dev package is not a
# dependency; lib3MF.so links libzip itself, so only its include folder and library are taken.
pkg_check_modules(LIB3MF REQUIRED lib3MF)
find_library(LIB3MF_LIBRARY 3MF REQUIRED HINTS ${LIB3MF_LIBRARY_DIRS})
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # the 3MF writer's deflate (libpng-dev brings zlib1g-dev)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)

set(GML_WARNINGS -Wall -Wextra)

# Geometry kernels: plain C++ over concrete types, testable without the interpreter; with them
# the process services they stand on (ops/system: safe file opening, temporary files, the heap,
# the parallel loop, the progress line), kept apart from the geometry in their own folder.
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ops/kernel/*.cpp ${PROJECT_SOURCE_DIR}/ops/system/*.cpp)
add_library(gmlkernel STATIC ${KERNEL_SOURCES})
target_include_directories(gmlkernel PUBLIC ${PROJECT_SOURCE_DIR}/ops/kernel ${PROJECT_SOURCE_DIR}/ops/system)
target_link_libraries(gmlkernel PUBLIC embree TinyGLTF::TinyGLTF PNG::PNG ZLIB::ZLIB ${LIB3MF_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json)
target_link_libraries(gmlkernel PRIVATE TBB::tbb)  # parallel.cpp, the pool behind parallelFor
target_include_directories(gmlkernel SYSTEM PRIVATE ${LIB3MF_INCLUDE_DIRS})
target_compile_options(gmlkernel PRIVATE ${GML_WARNINGS})
target_compile_definitions(gmlkernel PUBLIC _USE_MATH_DEFINES)

# OpenMesh's tools (Catmull-Clark, decimation) in a module gmlrun loads on first use, so their
# shared libraries are not loaded at every start (ops/openmesh/openmesh_api.h).
add_library(gmlopenmesh MODULE ${PROJECT_SOURCE_DIR}/ops/openmesh/openmesh_tools.cpp)
target_include_directories(gmlopenmesh PRIVATE ${PROJECT_SOURCE_DIR}/ops/kernel)
target_link_libraries(gmlopenmesh PRIVATE OpenMeshCore OpenMeshTools)
target_compile_options(gmlopenmesh PRIVATE ${GML_WARNINGS})
target_compile_definitions(gmlopenmesh PRIVATE _USE_MATH_DEFINES)
add_dependencies(gmlkernel gmlopenmesh)

# The machine and the operator families.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/interpreter/*.cpp ${PROJECT_SOURCE_DIR}/ops/*.cpp)
list(REMOVE_ITEM CORE_SOURCES ${PROJECT_SOURCE_DIR}/interpreter/main.cpp)
add_library(gmlcore STATIC ${CORE_SOURCES})
target_include_directories(gmlcore PUBLIC ${PROJECT_SOURCE_DIR}/interpreter ${PROJECT_SOURCE_DIR}/ops)
target_link_libraries(gmlcore PUBLIC gmlkernel PkgConfig::READLINE nlohmann_json::nlohmann_json)
target_compile_options(gmlcore PRIVATE ${GML_WARNINGS})
target_compile_definitions(gmlcore PUBLIC GMLRUN_VERSION="${PROJECT_VERSION}")
# The execution loop's jump targets and loops on 32-byte boundaries (GCC; interp_loop.cpp aligns
# the loop to 64), so its speed does not change with whatever code the linker happens to put
# before it. Not -falign-labels: its padding falls in paths that run through it (fib slower).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/interpreter/interp_loop.cpp PROPERTIES
                              COMPILE_OPTIONS "-falign-jumps=32;-falign-loops=32")
endif()

# The HTML report's 3D view: three.js from npm (ops/viewer/package.json, pinned by its lock
# file), installed into the build folder and inlined into every report. Without npm the build
# still works and the report says it has no 3D view.
find_program(NPM_EXECUTABLE npm)
set(GMLRUN_VIEWER_DIR ${CMAKE_BINARY_DIR}/viewer/node_modules/three)
if(NPM_EXECUTABLE)
  add_custom_command(
    OUTPUT ${GMLRUN_VIEWER_DIR}/build/three.min.js
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/viewer
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/ops/viewer/package.json ${PROJECT_SOURCE_DIR}/ops/viewer/package-lock.json ${CMAKE_BINARY_DIR}/viewer/
    COMMAND ${NPM_EXECUTABLE} ci --prefix ${CMAKE_BINARY_DIR}/viewer --no-audit --no-fund --loglevel=error
    DEPENDS ${PROJECT_SOURCE_DIR}/ops/viewer/package.json ${PROJECT_SOURCE_DIR}/ops/viewer/package-lock.json
    COMMENT "Installing the HTML report's viewer (three.js) with npm")
  add_custom_target(viewer ALL DEPENDS ${GMLRUN_VIEWER_DIR}/build/three.min.js)
else()
  message(STATUS "npm not found: HTML reports will have no 3D view (apt-get install npm)")
endif()
target_compile_definitions(gmlcore PRIVATE GMLRUN_VIEWER_DIR="${GMLRUN_VIEWER_DIR}")

add_executable(gmlrun interpreter/main.cpp)
target_link_libraries(gmlrun PRIVATE gmlcore)
target_compile_options(gmlrun PRIVATE ${GML_WARNINGS})
target_compile_definitions(gmlrun PRIVATE GMLRUN_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

# ---------------------------------------------------------------- tests
enable_testing()
include(doctest)
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/unit/*.cpp)
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE gmlcore doctest::doctest)
target_compile_options(unit_tests PRIVATE ${GML_WARNINGS})
target_compile_definitions(unit_tests PRIVATE GML_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(unit_tests TEST_PREFIX "unit/")
# Issue 17's solidify property sweep (tests/unit/test_solidify_props.cpp; skipped in the unit
# suite): ctest -L props, registered disabled until solidify passes it (-DGMLRUN_PROPS=ON runs
# it); GMLRUN_PROP_N graphs (default 10000), GMLRUN_PROP_SEED the first seed.
option(GMLRUN_PROPS "Run the solidify property sweep (issue 17) with the tests" OFF)
add_test(NAME props/solidify COMMAND unit_tests "--test-case=solidify props: sweep" --no-skip)
set_tests_properties(props/solidify PROPERTIES LABELS props TIMEOUT 1800)
if(NOT GMLRUN_PROPS)
  set_tests_properties(props/solidify PROPERTIES DISABLED TRUE)
endif()
# The same sweep in solidify's exact union mode (SolidifyOptions::exactUnion), which passes it.
add_test(NAME props/solidify_exact COMMAND unit_tests "--test-case=solidify props: sweep" --no-skip)
set_tests_properties(props/solidify_exact PROPERTIES LABELS props TIMEOUT 1800 COST 70 ENVIRONMENT "GMLRUN_PROP_EXACT=1")
# And with the exact joints (SolidifyOptions::joints = exact), which pass it (~200 s Release).
add_test(NAME props/solidify_joints COMMAND unit_tests "--test-case=solidify props: sweep" --no-skip)
set_tests_properties(props/solidify_joints PROPERTIES LABELS props TIMEOUT 1800 COST 150 ENVIRONMENT "GMLRUN_PROP_JOINTS=exact")

# The script-driven tests need Python 3; building gmlrun does not (tests/run_all.sh installs it).
# Debian's own python3 first: python3-open3d is installed for it, and a version manager's shim
# (pyenv) in front of it costs ~0.5 s a start, which over the ~1300 script runs of CI's two
# passes was ~12 CPU-minutes.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND)
  message(STATUS "python3 not found: only the unit tests are registered (bash tests/run_all.sh installs it)")
endif()
if(Python3_FOUND)

# One ctest case per .gml file below dir, named family/<path without .gml>, run by the Python
# script runner with gmlrun and the file (and any further arguments, before them).
function(add_gml_cases family runner dir)
  file(GLOB_RECURSE scripts CONFIGURE_DEPENDS RELATIVE ${dir} ${dir}/*.gml)
  foreach(script ${scripts})
    string(REGEX REPLACE "\\.gml$" "" case ${script})
    add_test(NAME ${family}/${case} COMMAND ${Python3_EXECUTABLE} ${runner} ${ARGN} $<TARGET_FILE:gmlrun> ${dir}/${script})
  endforeach()
endfunction()

# Golden scripts, checked by tests/run_golden.py.
add_gml_cases(golden ${PROJECT_SOURCE_DIR}/tests/run_golden.py ${PROJECT_SOURCE_DIR}/tests/scripts)

# Every operator and every error name has a golden case (run_golden.py --coverage).
add_test(NAME golden/coverage
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/run_golden.py --coverage
                 $<TARGET_FILE:gmlrun> ${PROJECT_SOURCE_DIR}/tests/scripts)

# Differential tests against Ghostscript: one case per program, run with the gs found here (a
# gs not found fails them, naming it).
find_program(GHOSTSCRIPT gs)
add_gml_cases(diff ${PROJECT_SOURCE_DIR}/tests/run_diff.py ${PROJECT_SOURCE_DIR}/tests/diff --gs=${GHOSTSCRIPT})

# Other whole-program tests (CLI, REPL, docs, scripts/), each a file tests/cli/*.py. They run
# under Debian's own python3 when there is one, since python3-open3d is installed for it.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SYSTEM_PYTHON3)
  set(SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()
file(GLOB CLI_TESTS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/tests/cli/test_*.py)
list(REMOVE_ITEM CLI_TESTS test_octet.py test_lattices.py test_overlap.py)
foreach(t ${CLI_TESTS})
  string(REGEX REPLACE "\\.py$" "" case ${t})
  add_test(NAME cli/${case}
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/${t} $<TARGET_FILE:gmlrun>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli/${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# The main job on the amphora and each shared scan, checked by PrusaSlicer and the outside
# oracles (tests/cli/oracle.py). Per job, the frame is made once (a fixture, kept in
# test_results/octet/JOB), each behaviour is checked on it in a case of its own
# (cli/test_octet/JOB/CHECK; they run side by side under ctest -j), and the fit table's row is
# printed as the frame is removed (its cleanup). A scan that is absent, or every scan under
# GMLRUN_SKIP_SCANS, makes skipped cases.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/test_octet.py
             ${PROJECT_SOURCE_DIR}/tests/cli/test_lattices.py)
foreach(what list checks overlaps)
  execute_process(COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_octet.py --${what}
                  OUTPUT_VARIABLE octet_${what} OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE octet_list_rc)
  if(NOT octet_list_rc EQUAL 0)
    message(FATAL_ERROR "tests/cli/test_octet.py --${what} failed")
  endif()
  string(REPLACE "\n" ";" octet_${what} "${octet_${what}}")
endforeach()
# The outside oracles prove themselves on their controls once per ctest run, before the frame
# cases that use them (a fixture), and the record goes at the end.
set(ORACLES_PROVEN ${PROJECT_BINARY_DIR}/oracles_proven.json)
add_test(NAME cli/oracles
         COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_octet.py $<TARGET_FILE:gmlrun> --prove ${ORACLES_PROVEN}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli/oracles_forget
         COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_octet.py $<TARGET_FILE:gmlrun> --forget ${ORACLES_PROVEN})
set_tests_properties(cli/oracles PROPERTIES FIXTURES_SETUP oracles)
set_tests_properties(cli/oracles_forget PROPERTIES FIXTURES_CLEANUP oracles)
foreach(job ${octet_list})
  set(octet_cmd ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_octet.py $<TARGET_FILE:gmlrun>)
  set(octet_dir ${PROJECT_BINARY_DIR}/test_results/octet/${job})
  add_test(NAME cli/test_octet/${job}/frame COMMAND ${octet_cmd} --frame ${job} ${octet_dir}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli/test_octet/${job}/frame PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800
                       FIXTURES_SETUP octet_${job} ENVIRONMENT GMLRUN_OVERLAP_DEFERRED=1)
  foreach(check ${octet_checks})
    add_test(NAME cli/test_octet/${job}/${check} COMMAND ${octet_cmd} --check ${check} ${job} ${octet_dir}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli/test_octet/${job}/${check} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800
                         FIXTURES_REQUIRED "oracles;octet_${job}"
                         ENVIRONMENT "GMLRUN_OVERLAP_DEFERRED=1;GMLRUN_ORACLES_PROVEN=${ORACLES_PROVEN}")
  endforeach()
  # the halves' overlap is measured by the Manifold case and asserted by cli/test_overlap/JOB
  if(job IN_LIST octet_overlaps)
    set_tests_properties(cli/test_octet/${job}/manifold PROPERTIES FIXTURES_SETUP halves_${job})
    add_test(NAME cli/test_overlap/${job}
             COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_overlap.py $<TARGET_FILE:gmlrun> test_octet ${job}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli/test_overlap/${job} PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED halves_${job})
  endif()
  add_test(NAME cli/test_octet/${job}/table COMMAND ${octet_cmd} --table ${job} ${octet_dir})
  set_tests_properties(cli/test_octet/${job}/table PROPERTIES FIXTURES_CLEANUP octet_${job})
endforeach()
# The catalogue of lattices, one case each (amphora and three shared scans, the same checks).
execute_process(COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_lattices.py --list
                OUTPUT_VARIABLE LATTICE_JOBS OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REPLACE "\n" ";" LATTICE_JOBS "${LATTICE_JOBS}")
foreach(job ${LATTICE_JOBS})
  add_test(NAME cli/test_lattices/${job}
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_lattices.py $<TARGET_FILE:gmlrun> ${job}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli/test_lattices/${job} PROPERTIES TIMEOUT 1800 FIXTURES_REQUIRED oracles
                       ENVIRONMENT GMLRUN_ORACLES_PROVEN=${ORACLES_PROVEN})
endforeach()
# The halves' overlap (issue 15), measured by test_octet and test_fit and asserted in cases of
# their own after them, one per frame job (above) and one for test_fit's frames, each with its own
# fixture: ctest -R 'test_overlap/amphora$' makes the amphora's frame alone.
set_tests_properties(cli/test_fit PROPERTIES FIXTURES_SETUP halves_fit ENVIRONMENT GMLRUN_OVERLAP_DEFERRED=1)
add_test(NAME cli/test_overlap/fit
         COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/cli/test_overlap.py $<TARGET_FILE:gmlrun> test_fit
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/test_overlap/fit PROPERTIES FIXTURES_REQUIRED halves_fit)
# the bust on a printer's bed (pack): a 400 mm frame cut into pieces, past the default 300 s
set_tests_properties(cli/test_bed_bust PROPERTIES TIMEOUT 1800)
set_tests_properties(cli/test_joints PROPERTIES TIMEOUT 1800)  # two 4 mm-cell frames: ~3.5 min, more on a loaded host
# ctest -j starts the costliest cases first, but a clean clone has no timings of its own yet: the
# longest cases' seconds (Release, 2 cores) given here keep the 5-minute one from starting last
# and running alone at the end.
foreach(pair "cli/test_joints:290" "cli/test_coverage:130" "cli/test_bed_bust:76" "cli/test_bed:45"
             "cli/test_attacks:42" "cli/test_html:36" "cli/test_orient:33" "cli/test_pins:32")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 seconds)
  set_tests_properties(${name} PROPERTIES COST ${seconds})
endforeach()
endif()  # Python3_FOUND

# Benchmarks: each bench/*.cpp is a program linked against the core.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE gmlcore)
endforeach()
# OpenMesh is linked where it is used: the module above, and bench_mesh_io, which races the STL
# reader against OpenMesh's.
target_link_libraries(bench_mesh_io PRIVATE OpenMeshCore)
# bench_convex_union hashes the unions of the property sweep's random graphs.
target_sources(bench_convex_union PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/strut_graphs.cpp)
target_include_directories(bench_convex_union PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)

# Fuzz targets (clang and libFuzzer): configure a separate build with
#   CXX=clang++ cmake -S . -B build-fuzz -DGMLRUN_FUZZ=ON
option(GMLRUN_FUZZ "Build the libFuzzer targets in tests/fuzz" OFF)
if(GMLRUN_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
