# SPDX-License-Identifier: Apache-2.0
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)
find_library(CMOCKA_LIBRARY cmocka REQUIRED)

# A cmocka test program, linked against the static library (or LIBRARY wrc, the shared one).
function(wrc_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LIBRARY" "")
  if(NOT arg_LIBRARY)
    set(arg_LIBRARY wrc_static)
  endif()
  add_executable(${name} ${name}.c ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMOCKA_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src/core)
  target_link_libraries(${name} PRIVATE ${arg_LIBRARY} ${CMOCKA_LIBRARY} m)
  target_compile_definitions(${name} PRIVATE WRC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  wrc_target_defaults(${name})
endfunction()

foreach(t test_hertz test_kalker test_creepage test_errors test_kernels test_abi test_domain
    test_prepare_lanes)
  wrc_test(${t})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS core)
endforeach()
if(WRC_COUNT_DIVIDER) # the kernel's own count of its divider lanes, checked
  target_compile_definitions(test_kernels PRIVATE WRC_COUNT_DIVIDER)
endif()
# the shares of equation (21) are measured by the bench's code
wrc_test(test_amdahl ${PROJECT_SOURCE_DIR}/bench/shares.c)
add_test(NAME test_amdahl COMMAND test_amdahl)
set_tests_properties(test_amdahl PROPERTIES LABELS core)

# Kalker's exact theory and FASTSIM2 (internal modules under src/theory); the fine-grid
# table of creep coefficients is the slow part, labelled so.
foreach(t test_exact test_exact_published test_fastsim2 test_fastsim2_lanes test_theory)
  wrc_test(${t})
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src/theory
    ${PROJECT_SOURCE_DIR}/src/theory/exact)
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS theory)
endforeach()
add_test(NAME test_exact_slow COMMAND test_exact slow)
set_tests_properties(test_exact_slow PROPERTIES LABELS "theory;slow")

# The conformance suite: the same bodies on every backend, skipped (77) where absent.
wrc_test(test_conformance)
foreach(backend serial openmp opencl)
  add_test(NAME conformance_${backend} COMMAND test_conformance ${backend})
  set_tests_properties(conformance_${backend} PROPERTIES SKIP_RETURN_CODE 77
    LABELS "conformance;${backend}")
endforeach()

# Variants: single precision, and each of the openmp backend's strategies.
foreach(variant "serial float" "openmp float" "openmp double rows" "openmp double contacts"
    "opencl float" "fpgaemu float")
  string(REPLACE " " "_" vname "${variant}")
  separate_arguments(vargs UNIX_COMMAND "${variant}")
  list(GET vargs 0 vbackend)
  add_test(NAME conformance_${vname} COMMAND test_conformance ${vargs})
  set_tests_properties(conformance_${vname} PROPERTIES SKIP_RETURN_CODE 77
    LABELS "conformance;${vbackend}")
endforeach()

# Allocation counting: the test program defines malloc and friends itself, and is linked
# against the shared library, so every allocation in the process (libwrc, the OpenMP and
# OpenCL runtimes) passes its counters; under a sanitizer that owns malloc it counts
# through the sanitizer's allocation hooks instead (test_noalloc.c).
wrc_test(test_noalloc LIBRARY wrc)
find_package(Threads REQUIRED)
target_link_libraries(test_noalloc PRIVATE Threads::Threads)
add_test(NAME test_noalloc COMMAND test_noalloc)
set_tests_properties(test_noalloc PROPERTIES LABELS core)

# The contact geometry; allocation counted as in test_noalloc (tests/alloc_count.h), under
# the sanitizers too.
wrc_test(test_geometry)
add_test(NAME test_geometry COMMAND test_geometry)
set_tests_properties(test_geometry PROPERTIES LABELS geometry)

wrc_test(test_fpgaemu)
add_test(NAME test_fpgaemu COMMAND test_fpgaemu)
set_tests_properties(test_fpgaemu PROPERTIES LABELS fpgaemu)

wrc_test(test_opencl)
add_test(NAME test_opencl COMMAND test_opencl)
set_tests_properties(test_opencl PROPERTIES SKIP_RETURN_CODE 77 LABELS opencl)
# The program shared by handles, built once, its whole log kept (internal counters: only
# where the backend is built).
if("WRC_HAVE_OPENCL" IN_LIST WRC_DEFINITIONS)
  wrc_test(test_opencl_build)
  target_link_libraries(test_opencl_build PRIVATE Threads::Threads)
  add_test(NAME test_opencl_build COMMAND test_opencl_build)
  set_tests_properties(test_opencl_build PROPERTIES SKIP_RETURN_CODE 77 LABELS opencl)
endif()
# The conformance suite again with the Hertz part on the device.
add_test(NAME conformance_opencl_device_hertz COMMAND test_conformance opencl)
set_tests_properties(conformance_opencl_device_hertz PROPERTIES SKIP_RETURN_CODE 77
  LABELS "conformance;opencl" ENVIRONMENT WRC_OPENCL_HERTZ=device)

wrc_test(test_openmp)
target_link_libraries(test_openmp PRIVATE Threads::Threads)
add_test(NAME test_openmp COMMAND test_openmp)
set_tests_properties(test_openmp PROPERTIES SKIP_RETURN_CODE 77 LABELS openmp)

if(WRC_BUILD_TOOLS)
  wrc_test(test_vehicle)
  target_link_libraries(test_vehicle PRIVATE wrc_sim)
  # the cone model's tests, and the real profiles' apart (slow: minutes under ASan)
  add_test(NAME test_vehicle COMMAND test_vehicle cone)
  set_tests_properties(test_vehicle PROPERTIES LABELS sim)
  add_test(NAME test_vehicle_profiles COMMAND test_vehicle profiles)
  set_tests_properties(test_vehicle_profiles PROPERTIES LABELS "sim;slow")
  wrc_test(test_plot)
  target_link_libraries(test_plot PRIVATE wrc_plot)
  add_test(NAME test_plot COMMAND test_plot)
  set_tests_properties(test_plot PROPERTIES LABELS cli)
  # a short smoke run of the bench: it must run; no timing is asserted
  add_test(NAME bench_smoke COMMAND wrc_bench --quick)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:wrc_cli>
    ${CMAKE_CURRENT_BINARY_DIR}/cli $<TARGET_FILE:wrc_bench>)
  set_tests_properties(cli PROPERTIES LABELS cli)
endif()

set(WRC_CONSUMER_FLAGS "")
if(WRC_SANITIZE)
  set(WRC_CONSUMER_FLAGS "-fsanitize=${WRC_SANITIZE}")
endif()
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/install ${CMAKE_C_COMPILER}
  "${WRC_CONSUMER_FLAGS}")
set_tests_properties(install PROPERTIES LABELS install)
# libwrc as a parent project's subproject: libraries only, no flag leaking into the parent.
add_test(NAME subproject COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/subproject/run.sh
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/subproject ${CMAKE_C_COMPILER}
  "${WRC_CONSUMER_FLAGS}")
set_tests_properties(subproject PROPERTIES LABELS install)

# Only wrc_-prefixed global symbols in libwrc.so and libwrc.a.
add_test(NAME symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh
  $<TARGET_FILE:wrc> $<TARGET_FILE:wrc_static> ${CMAKE_NM})
set_tests_properties(symbols PROPERTIES LABELS "core;symbols")

# Every test gets a time limit (a hung backend must fail, not stall CI). The default is
# about seven times the slowest test's time in any CI configuration on the 2-core machine
# (conformance_opencl_float, 45 s in the clang Debug build under ctest -j2; 31 s for
# conformance_opencl under ASan+UBSan); a test that sets its own TIMEOUT keeps it. A subdirectory calls wrc_default_timeouts() at its end for its own tests
# (CMake 3.25 sets test properties only in the directory that made the test); .ci/run
# also passes --timeout to ctest for anything missed.
set(WRC_TEST_TIMEOUT 300 CACHE STRING "Default ctest TIMEOUT of libwrc's tests, in seconds")
function(wrc_default_timeouts)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} TIMEOUT current)
    if(NOT current)
      set_tests_properties(${t} PROPERTIES TIMEOUT ${WRC_TEST_TIMEOUT})
    endif()
  endforeach()
endfunction()
# the fuzz targets' replays (and, with WRC_FUZZ, the fuzzers), after the function above
add_subdirectory(fuzz)
# deferred to the end of this file, so that tests added below this line are covered too
cmake_language(DEFER CALL wrc_default_timeouts)
