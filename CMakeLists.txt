# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(wrc VERSION 0.1.0 DESCRIPTION "Real-time wheel-rail contact mechanics" LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# As a subproject (add_subdirectory, FetchContent) libwrc builds the libraries only: the
# tests, the CLI and the bench are for libwrc's own tree.
option(WRC_BUILD_TESTS "Build the cmocka test suite" ${PROJECT_IS_TOP_LEVEL})
option(WRC_BUILD_TOOLS "Build the wrc command-line tool and bench" ${PROJECT_IS_TOP_LEVEL})
option(WRC_WERROR "Treat warnings as errors" OFF)
set(WRC_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
set(WRC_WITH_OPENMP AUTO CACHE STRING "OpenMP backend: ON, OFF or AUTO")
set(WRC_WITH_OPENCL AUTO CACHE STRING "OpenCL backend: ON, OFF or AUTO")
set_property(CACHE WRC_WITH_OPENMP WRC_WITH_OPENCL PROPERTY STRINGS ON OFF AUTO)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Per target, not CMAKE_* variables, so that a parent project's settings stay its own.
set(WRC_TARGET_PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
set(WRC_GNU_LIKE "$<C_COMPILER_ID:GNU,Clang,AppleClang>")

# Warnings for everything built here (the flags gcc and clang share; other compilers get
# their defaults).
add_library(wrc_warnings INTERFACE)
target_compile_options(wrc_warnings INTERFACE
  $<${WRC_GNU_LIKE}:-Wall -Wextra -Wpedantic -Wshadow -Wmissing-prototypes -Wstrict-prototypes>
  $<$<AND:${WRC_GNU_LIKE},$<BOOL:${WRC_WERROR}>>:-Werror>
  $<$<AND:$<C_COMPILER_ID:MSVC>,$<BOOL:${WRC_WERROR}>>:/WX>)

# The sanitizers, on the targets that link this (never global add_compile_options). The
# libraries take the compile flags through wrc_objects; executables link it themselves.
add_library(wrc_sanitize INTERFACE)
if(WRC_SANITIZE)
  target_compile_options(wrc_sanitize INTERFACE -fsanitize=${WRC_SANITIZE}
    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(wrc_sanitize INTERFACE -fsanitize=${WRC_SANITIZE})
endif()

# The settings of every target libwrc builds.
function(wrc_target_defaults target)
  set_target_properties(${target} PROPERTIES ${WRC_TARGET_PROPERTIES})
  target_link_libraries(${target} PRIVATE wrc_warnings wrc_sanitize)
endfunction()

# ---- the version header, generated from project(VERSION) ----------------------------------
configure_file(include/wrc/version.h.in ${PROJECT_BINARY_DIR}/include/wrc/version.h @ONLY)

# ---- the Hertz table, generated from the exact solution -------------------------------------
add_executable(wrc_gen_hertz_table tools/gen_hertz_table.c src/core/elliptic.c)
target_include_directories(wrc_gen_hertz_table PRIVATE include ${PROJECT_BINARY_DIR}/include)
target_link_libraries(wrc_gen_hertz_table PRIVATE m)
wrc_target_defaults(wrc_gen_hertz_table)
set(WRC_HERTZ_TABLE_C ${PROJECT_BINARY_DIR}/generated/hertz_table.c)
add_custom_command(
  OUTPUT ${WRC_HERTZ_TABLE_C}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/generated
  # theta from 5 to 90 deg in 340 steps of sin(theta/2); the build fails above 1e-3 error
  COMMAND wrc_gen_hertz_table ${WRC_HERTZ_TABLE_C} 5.0 340 1e-3
  DEPENDS wrc_gen_hertz_table
  COMMENT "Generating the Hertz coefficient table from the exact solution")

# ---- the library -------------------------------------------------------------------------------
set(WRC_SOURCES
  src/core/status.c src/core/elliptic.c src/core/hertz.c src/core/kalker.c
  src/core/creepage.c src/core/validate.c src/core/fastsim_ref.c src/core/registry.c
  src/core/solver.c src/core/amdahl.c src/core/kernels.c src/core/batch.c src/core/prepare.c src/core/options.c
  src/core/fast_generic.c
  src/core/fast_generic_float.c
  ${WRC_HERTZ_TABLE_C}
  src/serial/serial.c)
set(WRC_DEFINITIONS "")
set(WRC_LINK m)

# The AVX2 kernels: one file built for AVX2 + FMA, called only where the CPU has both
# (gcc and clang spell the flags -mavx2 -mfma; elsewhere the generic kernels only).
option(WRC_WITH_AVX2 "Build the AVX2/FMA FASTSIM kernels (x86-64)" ON)
if(WRC_WITH_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86"
    AND CMAKE_C_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  list(APPEND WRC_SOURCES src/core/fast_avx2.c src/core/fast_avx2_float.c)
  set_source_files_properties(src/core/fast_avx2.c src/core/fast_avx2_float.c
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  # FASTSIM2's lanes kernel keeps the scalar row's bits: no contraction into FMA
  list(APPEND WRC_SOURCES src/theory/fastsim2_avx2.c)
  set_source_files_properties(src/theory/fastsim2_avx2.c
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  # the preparation in AVX2 lanes keeps the scalar preparation's bits likewise
  list(APPEND WRC_SOURCES src/core/prepare_avx2.c)
  set_source_files_properties(src/core/prepare_avx2.c
    PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  list(APPEND WRC_DEFINITIONS WRC_HAVE_AVX2_KERNEL)
endif()

# The scalar preparation must give the lanes' bits on every target: no contraction into
# FMA where the baseline has it (aarch64, or -march=native), as prepare_avx2.c above.
if(CMAKE_C_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  set_property(SOURCE src/core/prepare.c src/core/validate.c src/core/hertz.c src/core/kalker.c
    APPEND PROPERTY COMPILE_OPTIONS "-ffp-contract=off")
endif()

# A diagnostic build: the fast kernels count the square roots and divisions they run
# (wrc__divider_lanes), which bench kernels and test_kernels set against their replay of
# the kernel's vectors on the reference slip map. Off in every normal build.
option(WRC_COUNT_DIVIDER "Count the fast FASTSIM kernels' divider lanes (diagnostic)" OFF)
if(WRC_COUNT_DIVIDER)
  list(APPEND WRC_DEFINITIONS WRC_COUNT_DIVIDER)
endif()

if(NOT WRC_WITH_OPENMP STREQUAL "OFF")
  find_package(OpenMP COMPONENTS C)
  if(OpenMP_C_FOUND)
    find_package(Threads REQUIRED) # the contacts strategy's own team (src/openmp/pool.c)
    list(APPEND WRC_SOURCES src/openmp/openmp.c src/openmp/pool.c)
    list(APPEND WRC_DEFINITIONS WRC_HAVE_OPENMP)
    list(APPEND WRC_LINK OpenMP::OpenMP_C Threads::Threads)
  elseif(WRC_WITH_OPENMP STREQUAL "ON")
    message(FATAL_ERROR "WRC_WITH_OPENMP=ON but no OpenMP was found")
  endif()
endif()

if(NOT WRC_WITH_OPENCL STREQUAL "OFF")
  find_package(OpenCL)
  find_package(Threads)
  if(OpenCL_FOUND AND Threads_FOUND)
    # The kernels are real .cl files, embedded as byte arrays; a change rebuilds them.
    set(WRC_CL_C ${PROJECT_BINARY_DIR}/generated/fastsim_cl.c)
    add_custom_command(OUTPUT ${WRC_CL_C}
      COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/src/opencl/fastsim.cl -DOUT=${WRC_CL_C}
        -DNAME=wrc__fastsim_cl -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
      DEPENDS src/opencl/fastsim.cl cmake/embed.cmake
      COMMENT "Embedding src/opencl/fastsim.cl")
    list(APPEND WRC_SOURCES src/opencl/opencl.c ${WRC_CL_C})
    list(APPEND WRC_DEFINITIONS WRC_HAVE_OPENCL CL_TARGET_OPENCL_VERSION=120)
    # the program cache shared by handles is guarded by a mutex
    list(APPEND WRC_LINK OpenCL::OpenCL Threads::Threads)
  elseif(WRC_WITH_OPENCL STREQUAL "ON")
    message(FATAL_ERROR "WRC_WITH_OPENCL=ON but no OpenCL headers and library were found")
  endif()
endif()

# Kalker's exact theory and FASTSIM2 (internal modules, docs/exact.md)
list(APPEND WRC_SOURCES src/theory/exact/influence.c src/theory/exact/normal.c
  src/theory/exact/tangential.c src/theory/exact/exact.c src/theory/exact/solve.c
  src/theory/fastsim2.c src/theory/fastsim2_generic.c)

# the FPGA emulation is plain C: always built, its API (wrc/fpgaemu.h) always there
list(APPEND WRC_SOURCES src/fpgaemu/fpgaemu.c src/fpgaemu/program.c src/fpgaemu/schedule.c)

# the contact geometry of real profiles (wrc/geometry.h); the benchmark's S1002 and UIC60
# files are compiled in (wrc_profile_builtin), so the installed tool needs no data path
foreach(prof S1002:MBench_S1002_v3.prw UIC60:MBench_UIC60_v3.prr)
  string(REPLACE ":" ";" prof "${prof}")
  list(GET prof 0 pname)
  list(GET prof 1 pfile)
  string(TOLOWER "${pname}" plower)
  set(pout ${PROJECT_BINARY_DIR}/generated/profile_${plower}.c)
  add_custom_command(OUTPUT ${pout}
    COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/data/profiles/${pfile} -DOUT=${pout}
      -DNAME=wrc__profile_${plower} -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
    DEPENDS data/profiles/${pfile} cmake/embed.cmake
    COMMENT "Embedding data/profiles/${pfile}")
  list(APPEND WRC_SOURCES ${pout})
endforeach()
list(APPEND WRC_SOURCES src/geometry/spline.c src/geometry/read.c src/geometry/wheelset.c
  src/geometry/solve.c src/geometry/table.c)

add_library(wrc_objects OBJECT ${WRC_SOURCES})
target_include_directories(wrc_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE src/core)
target_compile_definitions(wrc_objects PRIVATE WRC_BUILDING ${WRC_DEFINITIONS})
# The library never reads errno, so libm's sqrt may compile to the instruction (and vectorise).
target_compile_options(wrc_objects PRIVATE $<${WRC_GNU_LIKE}:-fno-math-errno>)
target_link_libraries(wrc_objects PRIVATE ${WRC_LINK})
wrc_target_defaults(wrc_objects)

add_library(wrc SHARED $<TARGET_OBJECTS:wrc_objects>)
add_library(wrc_static STATIC $<TARGET_OBJECTS:wrc_objects>)
foreach(t wrc wrc_static)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PRIVATE ${WRC_LINK})
  set_target_properties(${t} PROPERTIES ${WRC_TARGET_PROPERTIES})
endforeach()
# (not wrc_target_defaults: the exported targets may name no build-only target; the static
# library links nothing itself, the shared one takes the sanitizer runtime directly)
if(WRC_SANITIZE)
  target_link_options(wrc PRIVATE -fsanitize=${WRC_SANITIZE})
endif()
target_link_libraries(wrc_static INTERFACE m)
target_compile_definitions(wrc_static INTERFACE WRC_STATIC)
set_target_properties(wrc PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME wrc)
set_target_properties(wrc_static PROPERTIES OUTPUT_NAME wrc EXPORT_NAME wrc_static)
add_library(wrc::wrc ALIAS wrc)
add_library(wrc::wrc_static ALIAS wrc_static)

# ---- command-line tool and bench ---------------------------------------------------------------
if(WRC_BUILD_TOOLS)
  file(GLOB WRC_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c)
  add_library(wrc_sim STATIC src/sim/vehicle.c src/sim/track.c src/sim/run.c src/sim/wheel_rail.c)
  target_link_libraries(wrc_sim PUBLIC wrc_static m)
  wrc_target_defaults(wrc_sim)
  # the plots of wrc sim, wrc replay and bench
  add_library(wrc_plot STATIC src/plot/plot.c src/plot/svg.c)
  target_link_libraries(wrc_plot PUBLIC m)
  wrc_target_defaults(wrc_plot)
  add_executable(wrc_cli ${WRC_CLI_SOURCES})
  set_target_properties(wrc_cli PROPERTIES OUTPUT_NAME wrc)
  target_link_libraries(wrc_cli PRIVATE wrc_sim wrc_plot wrc_static m)
  wrc_target_defaults(wrc_cli)
  file(GLOB WRC_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.c)
  if(WRC_BENCH_SOURCES)
    add_executable(wrc_bench ${WRC_BENCH_SOURCES} src/cli/flags.c src/cli/csv.c)
    set_target_properties(wrc_bench PROPERTIES OUTPUT_NAME bench)
    target_include_directories(wrc_bench PRIVATE src/core src/theory src/theory/exact)
    target_link_libraries(wrc_bench PRIVATE wrc_plot wrc_static m ${WRC_LINK})
    wrc_target_defaults(wrc_bench)
    string(TOUPPER "${CMAKE_BUILD_TYPE}" WRC_BT)
    target_compile_definitions(wrc_bench PRIVATE ${WRC_DEFINITIONS}
      WRC_BENCH_FLAGS="${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${WRC_BT}}")
  endif()
  install(TARGETS wrc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET wrc_bench)
    install(TARGETS wrc_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()

# ---- the FMI 2.0 co-simulation FMU (fmu/) ---------------------------------------------------
option(WRC_BUILD_FMU "Build wrc-contact.fmu, an FMI 2.0 co-simulation FMU" OFF)
if(WRC_BUILD_FMU)
  add_subdirectory(fmu)
endif()

# ---- install: headers, libraries, CMake package, pkg-config -----------------------------------
install(DIRECTORY include/wrc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/wrc/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wrc)
install(TARGETS wrc wrc_static EXPORT wrcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT wrcTargets NAMESPACE wrc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wrc)
# The same targets from the build tree: find_package(wrc) with wrc_DIR=<this build>.
export(EXPORT wrcTargets NAMESPACE wrc:: FILE ${PROJECT_BINARY_DIR}/wrcTargets.cmake)
configure_package_config_file(cmake/wrcConfig.cmake.in ${PROJECT_BINARY_DIR}/wrcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wrc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wrcConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wrcConfig.cmake ${PROJECT_BINARY_DIR}/wrcConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wrc)
# The .pc file finds its prefix from its own place, so an installed tree can be moved.
file(RELATIVE_PATH WRC_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" WRC_PC_TO_PREFIX "${WRC_PC_TO_PREFIX}")
# What a static link needs besides libwrc.a.
set(WRC_PC_PRIVATE "-lm")
if("WRC_HAVE_OPENMP" IN_LIST WRC_DEFINITIONS)
  string(APPEND WRC_PC_PRIVATE " -fopenmp -pthread") # -pthread: the backend's own team
endif()
if("WRC_HAVE_OPENCL" IN_LIST WRC_DEFINITIONS)
  string(APPEND WRC_PC_PRIVATE " -lOpenCL -pthread")
endif()
configure_file(cmake/wrc.pc.in ${PROJECT_BINARY_DIR}/wrc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/wrc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(WRC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()
