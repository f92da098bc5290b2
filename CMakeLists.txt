cmake_minimum_required(VERSION 3.25)
project(nashgrid VERSION 0.1.0 LANGUAGES CXX)

# Layers live in src/nashgrid/<layer>/ with headers beside sources (docs/architecture.md).
# Every layer is a static library built from src/nashgrid/<layer>/*.cc minus *_test.cc; its
# tests are src/nashgrid/<layer>/*_test.cc, one GoogleTest binary per layer, linked to that
# layer alone, so that an include pointing up a layer fails to link.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NASHGRID_TESTS "Build the tests" ON)
option(NASHGRID_BENCH "Build the benchmarks" ON)
option(NASHGRID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python package's module nashgrid._nashgrid (python/, docs/python.md): on by default when
# pybind11 and the headers of Debian's /usr/bin/python3 (or -DPython3_EXECUTABLE) are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the nashgrid module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND AND NOT NASHGRID_SANITIZE)
  set(nashgrid_python_default ON)
else()
  set(nashgrid_python_default OFF)
endif()
option(NASHGRID_PYTHON "Build the Python module nashgrid._nashgrid (pybind11)" ${nashgrid_python_default})

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# g++ 12 reports -Wrestrict on ordinary std::string concatenation at -O2 (GCC bug 105651,
# fixed in 13); it is a false positive, so that one warning is off.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(NASHGRID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer targets of fuzz/ (scripts/fuzz.sh): clang only; every layer is instrumented
# for coverage (fuzzer-no-link) and built under ASan + UBSan, the targets link libFuzzer.
option(NASHGRID_FUZZ "Build the libFuzzer targets of fuzz/ (clang; scripts/fuzz.sh)" OFF)
if(NASHGRID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NASHGRID_FUZZ needs clang (scripts/fuzz.sh uses clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # the libFuzzer convention: checks that random bytes cannot pass (a checkpoint's checksum) are off
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

# The nashgrid command is linked statically (not under the sanitizers, which need shared
# libraries): loading and relocating its 16 shared libraries (CLP, CoinUtils, LAPACK,
# libgfortran, yaml-cpp, ...) took most of a small command's ~20 ms (docs/performance.md).
# Every layer then links the static archives, which Debian ships for each dependency.
option(NASHGRID_STATIC_COMMAND "Link the nashgrid command statically (fast start-up)" ON)
if(NASHGRID_SANITIZE OR NASHGRID_FUZZ)
  set(NASHGRID_STATIC_COMMAND OFF)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# pkg_check_modules caches the library paths it found; find them again, so that switching
# between static and shared archives (or an older build folder) takes effect.
get_cmake_property(nashgrid_cache_vars CACHE_VARIABLES)
foreach(v ${nashgrid_cache_vars})
  if(v MATCHES "^pkgcfg_lib_(GMPXX|CLP)_")
    unset(${v} CACHE)
  endif()
endforeach()
if(NASHGRID_STATIC_COMMAND)
  # the C library's libm stays shared for everything but the static command (-lm)
  set(pkgcfg_lib_CLP_m m CACHE FILEPATH "libm, linked by name")
  set(nashgrid_saved_suffixes ${CMAKE_FIND_LIBRARY_SUFFIXES})
  set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
endif()
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(yaml-cpp REQUIRED)
set(NASHGRID_YAML_CPP yaml-cpp)
set(NASHGRID_CLP_EXTRA "")
if(NASHGRID_STATIC_COMMAND)
  find_library(NASHGRID_YAML_CPP_ARCHIVE yaml-cpp REQUIRED)
  set(NASHGRID_YAML_CPP ${NASHGRID_YAML_CPP_ARCHIVE})
  # the static LAPACK that CoinUtils uses is Fortran
  set(NASHGRID_CLP_EXTRA gfortran quadmath)
  set(CMAKE_FIND_LIBRARY_SUFFIXES ${nashgrid_saved_suffixes})
  # the shared CLP, for the targets that link shared libraries (nashgrid_dep below)
  pkg_check_modules(CLP_SHARED REQUIRED IMPORTED_TARGET clp)
endif()
# fmt as a header-only library: Debian ships no static libfmt.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Many machines (docs/scaling.md): `mpirun -np K nashgrid ...` shares analyze, sweep and
# experiment over K ranks. The MPI build is a second command, nashgrid-mpi, linked with Open MPI
# (Debian ships it shared only); the static nashgrid starts it in its place under a launcher.
set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only: no libmpi_cxx
find_package(MPI COMPONENTS CXX QUIET)
option(NASHGRID_MPI "Build nashgrid-mpi, the command for mpirun / srun (Open MPI)" ${MPI_CXX_FOUND})
if(NASHGRID_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
endif()

set(NASHGRID_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src/nashgrid)
set(NASHGRID_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(NASHGRID_LAYERS "")

# nashgrid_layer(<name> [DEPS <targets>...] [PRIVATE_DEPS <targets>...] [INTERNAL <headers>...])
# Every header of the layer is installed as <nashgrid/<name>/...> except those named INTERNAL
# (implementation details and test helpers); the install test checks that the installed
# headers compile on their own, so a public header cannot include an internal one.
function(nashgrid_layer name)
  cmake_parse_arguments(L "" "" "DEPS;PRIVATE_DEPS;INTERNAL" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${NASHGRID_SRC}/${name}/*.cc)
  # *_mpi.cc: the MPI implementation of a layer's interface, in its own library (NASHGRID_MPI)
  list(FILTER srcs EXCLUDE REGEX "(_test|_bench|_mpi)\\.cc$")
  file(GLOB hdrs CONFIGURE_DEPENDS ${NASHGRID_SRC}/${name}/*.h)
  if(srcs)
    add_library(nashgrid_${name} STATIC ${srcs} ${hdrs})
    set(scope PUBLIC)
  else()  # a layer still being written: headers only
    add_library(nashgrid_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(nashgrid::${name} ALIAS nashgrid_${name})
  set_target_properties(nashgrid_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(nashgrid_${name} ${scope}
    $<BUILD_INTERFACE:${NASHGRID_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(srcs)
    target_link_libraries(nashgrid_${name} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  else()
    target_link_libraries(nashgrid_${name} INTERFACE ${L_DEPS})
  endif()
  set(public_hdrs ${hdrs})
  foreach(h ${L_INTERNAL})
    if(NOT EXISTS ${NASHGRID_SRC}/${name}/${h})
      message(FATAL_ERROR "nashgrid_layer(${name}): INTERNAL header ${h} does not exist")
    endif()
    list(REMOVE_ITEM public_hdrs ${NASHGRID_SRC}/${name}/${h})
  endforeach()
  install(FILES ${public_hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nashgrid/${name})
  set(NASHGRID_LAYERS ${NASHGRID_LAYERS} nashgrid_${name} PARENT_SCOPE)
endfunction()

# nashgrid_embed_file(<target> <file> <symbol> <what>): the bytes of <file> become
# `const char nashgrid::detail::<symbol>[]` inside <target> (cmake/embed_file.cmake).
function(nashgrid_embed_file target file symbol what)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cc)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DFILE=${file} -DOUT=${out} -DSYMBOL=${symbol}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_file.cmake
    DEPENDS ${file} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_file.cmake ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_common.cmake
    COMMENT "Embedding ${what}" VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()

# The third-party libraries each layer links: static archives for the static command, shared
# libraries for a target with the property NASHGRID_SHARED_DEPS (the Python module: Debian's
# archives are not position-independent). $<TARGET_PROPERTY:...> in a link interface reads
# the target being linked, so one set of layer archives serves both.
function(nashgrid_dep name)
  cmake_parse_arguments(D "" "" "STATIC;SHARED" ${ARGN})
  add_library(nashgrid_dep_${name} INTERFACE)
  set(shared "$<BOOL:$<TARGET_PROPERTY:NASHGRID_SHARED_DEPS>>")
  target_link_libraries(nashgrid_dep_${name} INTERFACE "$<$<NOT:${shared}>:${D_STATIC}>" "$<${shared}:${D_SHARED}>")
  install(TARGETS nashgrid_dep_${name} EXPORT nashgridTargets)
endfunction()
if(NASHGRID_STATIC_COMMAND)
  nashgrid_dep(gmp STATIC PkgConfig::GMPXX SHARED gmpxx gmp)
  nashgrid_dep(clp STATIC PkgConfig::CLP ${NASHGRID_CLP_EXTRA} SHARED PkgConfig::CLP_SHARED)
  nashgrid_dep(yaml STATIC ${NASHGRID_YAML_CPP} SHARED yaml-cpp)
else()
  nashgrid_dep(gmp STATIC PkgConfig::GMPXX SHARED PkgConfig::GMPXX)
  nashgrid_dep(clp STATIC PkgConfig::CLP SHARED PkgConfig::CLP)
  nashgrid_dep(yaml STATIC yaml-cpp SHARED yaml-cpp)
endif()

nashgrid_layer(core DEPS nashgrid_dep_gmp INTERNAL distributed_mpi.h)
nashgrid_layer(equilibrium DEPS nashgrid_core PRIVATE_DEPS nashgrid_dep_clp
               INTERNAL lex_dictionary.h mask_map.h polytope_form.h lemke_howson_workspace.h vertex_search.h)
nashgrid_layer(topology DEPS nashgrid_core)
nashgrid_layer(scenario DEPS nashgrid_topology PRIVATE_DEPS nashgrid_dep_yaml)
# The built-in scenarios are scenarios/*.yaml, embedded into the scenario library at build time.
file(GLOB NASHGRID_SCENARIO_YAML CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.yaml)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios_data.cc
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/scenarios
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios_data.cc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scenarios.cmake
  DEPENDS ${NASHGRID_SCENARIO_YAML} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scenarios.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_common.cmake
  COMMENT "Embedding the built-in scenarios" VERBATIM)
target_sources(nashgrid_scenario PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios_data.cc)
nashgrid_layer(game DEPS nashgrid_scenario)
nashgrid_layer(analysis DEPS nashgrid_game nashgrid_equilibrium Threads::Threads INTERNAL test_games.h distributed_sweep.h)
nashgrid_layer(learning DEPS nashgrid_game nashgrid_equilibrium)
nashgrid_layer(experiment DEPS nashgrid_learning nashgrid_analysis Threads::Threads
               PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt-header-only)
# The viewer (nashgrid view): pages that play paths and episodes; its script travels inside it.
nashgrid_layer(viewer DEPS nashgrid_experiment nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt-header-only)
nashgrid_embed_file(nashgrid_viewer ${NASHGRID_SRC}/viewer/viewer.js kViewerScript "the viewer's script")
nashgrid_layer(report DEPS nashgrid_experiment nashgrid_viewer nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt-header-only
               INTERNAL reproduction_context.h)
# The paper's published numbers travel inside the report library (compared, never expected).
nashgrid_embed_file(nashgrid_report ${CMAKE_CURRENT_SOURCE_DIR}/data/paper_published.json kPublishedJson
                    "the paper's published numbers")
# The solver library's umbrella header, <nashgrid/equilibrium.h> (docs/equilibrium.md).
install(FILES ${NASHGRID_SRC}/equilibrium.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nashgrid)
install(FILES data/paper_published.json DESTINATION ${CMAKE_INSTALL_DATADIR}/nashgrid)

# The whole library in one name.
add_library(nashgrid_all INTERFACE)
add_library(nashgrid::nashgrid ALIAS nashgrid_all)
set_target_properties(nashgrid_all PROPERTIES EXPORT_NAME nashgrid)
target_link_libraries(nashgrid_all INTERFACE ${NASHGRID_LAYERS})

file(GLOB cli_srcs CONFIGURE_DEPENDS ${NASHGRID_SRC}/cli/*.cc)
list(FILTER cli_srcs EXCLUDE REGEX "(_test|/main)\\.cc$")
# The subcommands, compiled once for nashgrid and nashgrid-mpi (which differ in main.cc only).
add_library(nashgrid_cli OBJECT ${cli_srcs})
target_link_libraries(nashgrid_cli PUBLIC nashgrid_all CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt-header-only)
add_executable(nashgrid ${NASHGRID_SRC}/cli/main.cc)
target_link_libraries(nashgrid PRIVATE nashgrid_cli)
if(NASHGRID_MPI)
  add_library(nashgrid_core_mpi STATIC ${NASHGRID_SRC}/core/distributed_mpi.cc)
  target_link_libraries(nashgrid_core_mpi PUBLIC nashgrid_core PRIVATE MPI::MPI_CXX)
  add_executable(nashgrid-mpi ${NASHGRID_SRC}/cli/main.cc)
  target_compile_definitions(nashgrid-mpi PRIVATE NASHGRID_WITH_MPI=1)
  target_link_libraries(nashgrid-mpi PRIVATE nashgrid_cli nashgrid_core_mpi)
  # A dynamic executable: the shared third-party libraries (Debian's archives are not
  # position-independent); its start-up cost only matters under a launcher, beside MPI_Init.
  set_target_properties(nashgrid-mpi PROPERTIES NASHGRID_SHARED_DEPS TRUE)
  install(TARGETS nashgrid-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(NASHGRID_STATIC_COMMAND)
  # libgfortran (under the static LAPACK) calls the POSIX thread functions through weak
  # references, which a static link leaves at address 0 unless something else pulls them in
  # (it crashed closing its units at exit): pull them in.
  set(nashgrid_pthread_weak cond_broadcast cond_destroy cond_init cond_wait create getspecific join
      key_create key_delete mutex_destroy mutex_init mutex_lock mutex_trylock mutex_unlock self setspecific)
  list(TRANSFORM nashgrid_pthread_weak PREPEND "LINKER:-u,pthread_")
  target_link_options(nashgrid PRIVATE -static ${nashgrid_pthread_weak})
endif()

# The command is installed but not exported: nashgrid::nashgrid names the whole library.
install(TARGETS nashgrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${NASHGRID_LAYERS} nashgrid_all EXPORT nashgridTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT nashgridTargets NAMESPACE nashgrid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nashgrid)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/nashgridConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/nashgridConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nashgrid)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nashgridConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nashgridConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/nashgridConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nashgrid)

if(NASHGRID_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
  set(NASHGRID_RAPIDCHECK_SEED 20261215 CACHE STRING "rapidcheck seed of the property tests under CTest")
  foreach(layer core equilibrium topology scenario game analysis learning experiment viewer report cli)
    file(GLOB tsrcs CONFIGURE_DEPENDS ${NASHGRID_SRC}/${layer}/*_test.cc)
    if(tsrcs)
      add_executable(${layer}_test ${tsrcs})
      if(layer STREQUAL "cli")
        # The command tests run the built command; they may use any layer for their checks.
        target_link_libraries(${layer}_test PRIVATE nashgrid_all)
        target_compile_definitions(${layer}_test PRIVATE NASHGRID_BINARY="$<TARGET_FILE:nashgrid>")
        add_dependencies(${layer}_test nashgrid)
      else()
        target_link_libraries(${layer}_test PRIVATE nashgrid_${layer})
      endif()
      target_link_libraries(${layer}_test PRIVATE GTest::gtest GTest::gtest_main
                            GTest::gmock rapidcheck nlohmann_json::nlohmann_json fmt::fmt-header-only)
      target_compile_definitions(${layer}_test PRIVATE
        NASHGRID_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
      # rapidcheck draws a fresh seed per run unless told; under CTest every property test runs
      # with a fixed one (same seed, same result), changed with -DNASHGRID_RAPIDCHECK_SEED=N.
      gtest_discover_tests(${layer}_test DISCOVERY_TIMEOUT 60
                           PROPERTIES ENVIRONMENT "NASHGRID_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
                                      ENVIRONMENT_MODIFICATION "RC_PARAMS=set:seed=${NASHGRID_RAPIDCHECK_SEED}")
    endif()
  endforeach()
endif()

if(NASHGRID_TESTS)
  # Issue 10 item 17: `analyze` on random small scenarios (maps, robots, rules, rewards,
  # overrides), each under a time limit: it ends, certified or with an honest exit 2 / 3. In
  # the sanitizer build two robots only (three are ~10x slower there) and fewer cases.
  if(NASHGRID_SANITIZE)
    set(soak_args --cases 15 --max-robots 2)
  else()
    set(soak_args --cases 30)
  endif()
  add_test(NAME analyze_soak
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/soak/analyze_soak.py
                   $<TARGET_FILE:nashgrid> ${soak_args} --timeout 300 --keep ${CMAKE_CURRENT_BINARY_DIR}/soak)
  set_tests_properties(analyze_soak PROPERTIES TIMEOUT 1500)
endif()

if(NASHGRID_TESTS AND NOT NASHGRID_SANITIZE)
  # The main job end to end: a quick reproduction, opened in headless Chromium (skipped, exit
  # 77, where no Chromium is installed). Not in the sanitizer build: there CLP's many large
  # allocations per linear program make the CE-Q runs ~50x slower (6 of CI's minutes), and
  # every layer it touches is already under ASan + UBSan through its own tests.
  add_test(NAME reproduce_quick_in_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/quick_reproduction.sh
                   $<TARGET_FILE:nashgrid> ${CMAKE_CURRENT_BINARY_DIR}/reproduction-quick)
  set_tests_properties(reproduce_quick_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # The viewer pages in headless Chromium: paths and episodes stepped through and checked
  # against analyze and the episode files, screenshots, the 32x32 page's opening time.
  add_test(NAME viewer_in_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/check_viewer.sh
                   $<TARGET_FILE:nashgrid> ${CMAKE_CURRENT_BINARY_DIR}/viewer-check)
  set_tests_properties(viewer_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # docs/equilibrium.md's example, built against the solver library alone and run; the page
  # must show the file as it is.
  add_executable(example_solve_four_ways examples/solve_four_ways.cc)
  target_link_libraries(example_solve_four_ways PRIVATE nashgrid_equilibrium)
  add_test(NAME example_solve_four_ways COMMAND example_solve_four_ways)
  add_test(NAME example_solve_four_ways_in_docs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs_example.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/docs/equilibrium.md ${CMAKE_CURRENT_SOURCE_DIR}/examples/solve_four_ways.cc)
  add_test(NAME install_and_find_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cmake_consumer/check_install.sh ${CMAKE_CURRENT_BINARY_DIR})
endif()

if(NASHGRID_TESTS AND NASHGRID_MPI AND NOT NASHGRID_SANITIZE AND MPIEXEC_EXECUTABLE)
  # `mpirun -np 1/2/3 nashgrid ...` against one process, byte for byte (tests/mpi/). Not in the
  # sanitizer build: Open MPI's start-up leaves ~3,300 allocations that LeakSanitizer reports
  # at exit (most from its plugins, unloaded by then: "<unknown module>", so no suppression
  # file can name them); there the partitioned computations run under ASan + UBSan with the
  # ranks as threads (analysis/distributed_test.cc).
  set(nashgrid_scen ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/scenarios)
  function(nashgrid_mpi_test name ranks)
    add_test(NAME mpi_${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/mpi/same_output.sh $<TARGET_FILE:nashgrid>
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi/${name} "${ranks}" -- ${ARGN})
    set_tests_properties(mpi_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endfunction()
  nashgrid_mpi_test(analyze_paper_2 "1 2 3" analyze paper-2 -q)
  nashgrid_mpi_test(analyze_room_4x4 "1 2 3" analyze ${nashgrid_scen}/room-4x4.yaml -q)
  nashgrid_mpi_test(analyze_room_6x6_json "2 3" analyze ${nashgrid_scen}/room-6x6.yaml -q --format json -o out/analysis.json)
  nashgrid_mpi_test(analyze_three_robots "2 3" analyze ${nashgrid_scen}/room3-3x3.yaml -q --all-states)
  nashgrid_mpi_test(sweep_paper_2 "1 2 3" sweep paper-2 --param p=0.001:0.05:0.004 --format json -o out/sweep.json)
  nashgrid_mpi_test(sweep_bad_point "2 3" sweep paper-2 --param p=0.3:0.6:0.1)
  set_tests_properties(mpi_sweep_bad_point PROPERTIES ENVIRONMENT EXPECT_CODE=2)
  nashgrid_mpi_test(experiment_path_length "1 2 3" experiment path-length paper-1 --seeds 3 --episodes 100
                    --exploit-prob 0,0.5 --out out)
  nashgrid_mpi_test(experiment_compare "2 3" experiment compare paper-1 --seeds 2 --steps 2000 --algos nashq,iql,wolf
                    --out out)
endif()

if(NASHGRID_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  foreach(b ${bsrcs})
    get_filename_component(bname ${b} NAME_WE)
    add_executable(bench_${bname} ${b})
    target_link_libraries(bench_${bname} PRIVATE nashgrid_all benchmark::benchmark)
  endforeach()
  # The command end to end: it runs the built nashgrid.
  target_compile_definitions(bench_command_bench PRIVATE NASHGRID_BINARY="$<TARGET_FILE:nashgrid>"
                             NASHGRID_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(bench_command_bench nashgrid)
  target_compile_definitions(bench_checkpoint_bench PRIVATE NASHGRID_BINARY="$<TARGET_FILE:nashgrid>")
  add_dependencies(bench_checkpoint_bench nashgrid)
  target_compile_definitions(bench_analysis_bench PRIVATE NASHGRID_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# The Python package (python/CMakeLists.txt): after enable_testing(), for its tests.
if(NASHGRID_FUZZ)
  add_subdirectory(fuzz)
endif()
if(NASHGRID_PYTHON)
  add_subdirectory(python)
endif()
