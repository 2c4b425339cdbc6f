# SPDX-License-Identifier: LGPL-2.1-or-later
# Builds deal.II's step-67 (Debian's libdeal.ii-doc example, patched for the
# benchmark by benchmarks/patch_step67.py) as shipped (REGOLITH_SIMD=off) or
# with regolith's SIMD treatment (cmake/simd.cmake: wide config.h, -march,
# and the MatrixFree/factory instantiations for the wide type).
#   cmake -S benchmarks/step67 -B <dir> -DSTEP67_SOURCE=<patched step-67.cc>
#         -DSTEP67_DIMENSION=2 -DREGOLITH_SIMD=auto|off
cmake_minimum_required(VERSION 3.13)
find_package(deal.II 9.4.0 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(step67_benchmark CXX)

set(STEP67_SOURCE "" CACHE FILEPATH "the patched step-67.cc")
set(STEP67_DIMENSION 2 CACHE STRING "dimension step-67 is compiled for")
set(REGOLITH_SIMD_DIMENSIONS ${STEP67_DIMENSION})
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/simd.cmake)

add_executable(step-67 ${STEP67_SOURCE} ${REGOLITH_SIMD_INSTANTIATIONS})
target_include_directories(step-67 PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
deal_ii_setup_target(step-67)
regolith_setup_simd(step-67)
