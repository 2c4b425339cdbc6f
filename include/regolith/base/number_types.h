// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/vectorization.h>

/**
 * The one place where the SIMD number type of the DG operators is chosen.
 *
 * Debian builds deal.II with DEAL_II_VECTORIZATION_WIDTH_IN_BITS = 0, so the
 * default VectorizedArray<double> has a single lane. The build sets
 * REGOLITH_SIMD_LANES to pick a wider type (see CMakeLists.txt).
 */
namespace regolith
{
#ifndef REGOLITH_SIMD_LANES
#  define REGOLITH_SIMD_LANES 1
#endif

  /// The vectorized number type the matrix-free operators work on.
  using VectorizedNumber = dealii::VectorizedArray<double, REGOLITH_SIMD_LANES>;

  /// Number of SIMD lanes of VectorizedNumber.
  constexpr unsigned int n_simd_lanes = VectorizedNumber::size();
} // namespace regolith
