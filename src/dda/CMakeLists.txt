# The DDA rigid-disc library: plain C++17 + Eigen (libccd only for the
# optional polygon bodies). It never includes an OpenFOAM header.
cmake_minimum_required(VERSION 3.16)
project(dda LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # linked into OpenFOAM shared objects
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(DDA_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(DDA_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# One folder per concept under src/ (scene, contact, integrators, ...), one concept per file;
# every .cpp in them is part of the library, except src/polygons/ (dda_polygons, below). The
# internal headers are included by their folder ("io/CsvTable.hpp") from the src/ root.
file(GLOB_RECURSE DDA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER DDA_SOURCES EXCLUDE REGEX "/src/polygons/")
add_library(dda STATIC ${DDA_SOURCES})
target_include_directories(dda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(dda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dda PUBLIC Eigen3::Eigen)
target_compile_options(dda PRIVATE -Wall -Wextra)
# This machine's instructions (-march=native) without those that round twice as once:
# no FMA (GCC 12's vectoriser fuses a*b - c*d into vfmaddsub even with -ffp-contract=off, and
# Eigen then uses FMA too), hence no AVX-512 (Eigen needs FMA with it). So built, every result
# is that of the default build, bit for bit (peerComparisonBench out= files at 5,050 and
# 20,100 discs, cmp). Measured no faster (docs/performance.md: the AVX-512 + FMA build ran 4 %
# faster but its trajectories differ after one step), and a library built so runs only on
# CPUs like this one: off by default.
# The explicit integrator's contact pass does not need it: its AVX2 functions carry their own
# target attribute (no FMA either) and run when the CPU has AVX2, chosen at run time
# (ExplicitIntegrator.cpp; DDA_SIMD=sse2 in the environment forces the two-lane path).
option(DDA_NATIVE "Build the library for this CPU (-march=native, no FMA: same results)" OFF)
if(DDA_NATIVE)
  target_compile_options(dda PRIVATE -march=native -mno-avx512f -mno-fma -ffp-contract=off)
endif()

if(DDA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB DDA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(ddaTests ${DDA_TESTS})
  target_link_libraries(ddaTests PRIVATE dda GTest::gtest_main)
  target_compile_definitions(ddaTests PRIVATE
    DDA_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  gtest_discover_tests(ddaTests DISCOVERY_TIMEOUT 60)
endif()

# Optional convex polygon bodies: libccd is linked into dda_polygons only, never into
# dda, so a scene of discs only never reaches it (PolygonLibrary tests check both).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CCD QUIET IMPORTED_TARGET ccd)
endif()
option(DDA_BUILD_POLYGONS "Build dda_polygons (needs libccd)" ${CCD_FOUND})
if(DDA_BUILD_POLYGONS)
  file(GLOB DDA_POLYGON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/polygons/*.cpp)
  add_library(dda_polygons STATIC ${DDA_POLYGON_SOURCES})
  target_link_libraries(dda_polygons PUBLIC dda PRIVATE PkgConfig::CCD)
  target_include_directories(dda_polygons PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(dda_polygons PRIVATE -Wall -Wextra)
  install(TARGETS dda_polygons ARCHIVE DESTINATION lib)
  if(DDA_BUILD_TESTS)
    file(GLOB DDA_POLYGON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/polygons/*.cpp)
    add_executable(ddaPolygonTests ${DDA_POLYGON_TESTS})
    target_link_libraries(ddaPolygonTests PRIVATE dda_polygons GTest::gtest_main)
    target_include_directories(ddaPolygonTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    gtest_discover_tests(ddaPolygonTests DISCOVERY_TIMEOUT 60)
    # target dda must not reference libccd: no undefined ccd* symbol in libdda.a
    find_program(NM_PROGRAM NAMES nm)
    if(NM_PROGRAM)
      add_test(NAME PolygonLibrary.DiscLibraryLinksNoLibccd
               COMMAND sh -c "! '${NM_PROGRAM}' -u '$<TARGET_FILE:dda>' | grep -E 'ccd(GJK|MPR|FirstDir)'")
      add_test(NAME PolygonLibrary.PolygonLibraryDoesLinkLibccd
               COMMAND sh -c "'${NM_PROGRAM}' -u '$<TARGET_FILE:dda_polygons>' | grep -q -E 'ccdGJKPenetration'")
    endif()
  endif()
endif()

if(DDA_BUILD_BENCH)
  file(GLOB DDA_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${DDA_BENCH})
    get_filename_component(name ${src} NAME_WE)
    if(name MATCHES "^polygon")
      # polygon benches need dda_polygons (libccd)
      if(TARGET dda_polygons)
        add_executable(${name} ${src})
        target_link_libraries(${name} PRIVATE dda_polygons)
      endif()
    else()
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE dda)
      # a bench may measure a test's scene (tests/SlideScenes.hpp) beyond what the test asserts
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    endif()
  endforeach()
endif()

install(TARGETS dda ARCHIVE DESTINATION lib)
