# SPDX-License-Identifier: LGPL-2.1-or-later
# regolith: adaptive high-order DG shock physics on deal.II.
cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4.0 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(regolith CXX)

# Debian's deal.II puts -g into its general compiler flags; debug information
# makes the instantiation units a third slower to compile and 15x larger.
# Release builds leave it out unless asked for (Debug builds keep -ggdb).
option(REGOLITH_DEBUG_INFO "Compile Release builds with -g" OFF)
if(NOT REGOLITH_DEBUG_INFO)
  string(REGEX REPLACE "(^| )-g( |$)" " " DEAL_II_CXX_FLAGS
    "${DEAL_II_CXX_FLAGS}")
endif()

# Degrees compiled into the DG operator (runtime choice within this range).
set(REGOLITH_MAX_DEGREE 5 CACHE STRING "Highest polynomial degree compiled")
# The multi-material system (2 and 3 materials) is compiled for these
# dimensions and degrees 1..REGOLITH_MAX_MULTIMATERIAL_DEGREE.
set(REGOLITH_MAX_MULTIMATERIAL_DIM 2 CACHE STRING
  "Highest dimension of the multi-material operators")
set(REGOLITH_MAX_MULTIMATERIAL_DEGREE 3 CACHE STRING
  "Highest degree of the multi-material operators")

# SIMD width of the DG operators (REGOLITH_SIMD=auto|off|avx2|avx512).
include(${CMAKE_SOURCE_DIR}/cmake/simd.cmake)

# ---------------------------------------------------------------------------
# The library: everything but main.cc. The DG operator is instantiated per
# dimension and degree in its own translation unit, so the build runs in
# parallel and each unit stays small.
# ---------------------------------------------------------------------------
file(GLOB_RECURSE REGOLITH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM REGOLITH_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

set(REGOLITH_INSTANTIATIONS)
foreach(dim 1 2 3)
  foreach(degree RANGE 0 ${REGOLITH_MAX_DEGREE})
    set(_file ${CMAKE_BINARY_DIR}/instantiations/dg_operator_${dim}d_p${degree}.cc)
    configure_file(${CMAKE_SOURCE_DIR}/source/dg/dg_operator.inst.in ${_file} @ONLY)
    list(APPEND REGOLITH_INSTANTIATIONS ${_file})
  endforeach()
endforeach()

foreach(dim RANGE 1 ${REGOLITH_MAX_MULTIMATERIAL_DIM})
  foreach(degree RANGE 1 ${REGOLITH_MAX_MULTIMATERIAL_DEGREE})
    foreach(materials 1 2 3)
      set(_file ${CMAKE_BINARY_DIR}/instantiations/multimaterial_operator_${dim}d_p${degree}_m${materials}.cc)
      configure_file(${CMAKE_SOURCE_DIR}/source/dg/multimaterial_operator.inst.in ${_file} @ONLY)
      list(APPEND REGOLITH_INSTANTIATIONS ${_file})
    endforeach()
  endforeach()
endforeach()

# The multi-material system with strength (solids, doc/solids.md) for these
# dimension:materials pairs (kept in step with
# source/physics/multimaterial_internal.h) and degrees
# 1..REGOLITH_MAX_SOLID_DEGREE (1..REGOLITH_MAX_SOLID_DEGREE_3D in 3D: the
# 3D impact, parameter_files/impact_oblique_3d.prm).
set(REGOLITH_SOLID_SYSTEMS "1:1;1:2;2:1;2:2;2:3;3:3")
set(REGOLITH_MAX_SOLID_DEGREE 2 CACHE STRING
  "Highest degree of the operators with strength")
set(REGOLITH_MAX_SOLID_DEGREE_3D 1 CACHE STRING
  "Highest degree of the 3D operators with strength")
set(REGOLITH_SOLID_DEFINITIONS)
foreach(pair ${REGOLITH_SOLID_SYSTEMS})
  string(REPLACE ":" ";" _pair ${pair})
  list(GET _pair 0 dim)
  list(GET _pair 1 materials)
  list(APPEND REGOLITH_SOLID_DEFINITIONS REGOLITH_SOLID_${dim}D_M${materials}=1)
  set(_max_degree ${REGOLITH_MAX_SOLID_DEGREE})
  if(dim EQUAL 3)
    set(_max_degree ${REGOLITH_MAX_SOLID_DEGREE_3D})
  endif()
  foreach(degree RANGE 1 ${_max_degree})
    set(_file ${CMAKE_BINARY_DIR}/instantiations/solid_operator_${dim}d_p${degree}_m${materials}.cc)
    configure_file(${CMAKE_SOURCE_DIR}/source/dg/solid_operator.inst.in ${_file} @ONLY)
    list(APPEND REGOLITH_INSTANTIATIONS ${_file})
  endforeach()
endforeach()

add_library(regolith_lib SHARED ${REGOLITH_SOURCES} ${REGOLITH_INSTANTIATIONS}
  ${REGOLITH_SIMD_INSTANTIATIONS})
target_include_directories(regolith_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(regolith_lib PUBLIC
  REGOLITH_MAX_DEGREE=${REGOLITH_MAX_DEGREE}
  REGOLITH_MAX_MULTIMATERIAL_DIM=${REGOLITH_MAX_MULTIMATERIAL_DIM}
  REGOLITH_MAX_MULTIMATERIAL_DEGREE=${REGOLITH_MAX_MULTIMATERIAL_DEGREE}
  REGOLITH_MAX_SOLID_DEGREE=${REGOLITH_MAX_SOLID_DEGREE}
  REGOLITH_MAX_SOLID_DEGREE_3D=${REGOLITH_MAX_SOLID_DEGREE_3D}
  ${REGOLITH_SOLID_DEFINITIONS}
  REGOLITH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
deal_ii_setup_target(regolith_lib)
regolith_setup_simd(regolith_lib)
set_target_properties(regolith_lib PROPERTIES OUTPUT_NAME regolith)

add_executable(regolith ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(regolith regolith_lib)
deal_ii_setup_target(regolith)

# ---------------------------------------------------------------------------
# Tests: tests/<topic>_<NN>.{cc,prm} with <name>.output, run by ctest.
# ---------------------------------------------------------------------------
enable_testing()
add_subdirectory(tests)
