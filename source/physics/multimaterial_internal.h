// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// What the multi-material sources share and the header does not show:
// SIMD mask helpers and the resolved fraction of a material.
#pragma once

#include <regolith/physics/multimaterial_system.h>

namespace regolith::physics::detail
{
  /// 1 where @p a > @p b (false for NaN), else 0.
  inline VectorizedNumber
  greater(const VectorizedNumber &a, const VectorizedNumber &b)
  {
    return dealii::compare_and_apply_mask<dealii::SIMDComparison::greater_than>(
      a,
      b,
      VectorizedNumber(1.),
      VectorizedNumber(0.));
  }

  /// @p value where @p mask is 1, else 0 (a NaN in a masked-out lane
  /// does not survive, unlike a product with 0).
  inline VectorizedNumber
  select(const VectorizedNumber &mask, const VectorizedNumber &value)
  {
    return dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
      mask,
      VectorizedNumber(1.),
      value,
      VectorizedNumber(0.));
  }

  /// Volume fraction from which material @p m's density and energy are
  /// its own: MaterialList::resolved_fraction(), for a condensed
  /// material at least 1e-4. Below that a solid or liquid in a cell is a
  /// spray of grains or fragments whose density m_k / a_k is a ratio of
  /// small polynomials (the 2D impact stopped on regolith at 1.9e-5 of a
  /// gas cell's volume and 99.7 % of its mass, at 7.5 rho0); it is held
  /// within its trace density range at the pressure of the others.
  double
  resolved_fraction_of(const MaterialList &materials, unsigned int m);
} // namespace regolith::physics::detail

/// Calls @p MACRO(dim, n, strength) for every compiled dimension, number
/// of materials and strength (the explicit instantiations of the system's
/// sources): every fluid system, and the systems with strength of
/// CMakeLists.txt's REGOLITH_SOLID_SYSTEMS.
#define REGOLITH_FOR_EACH_MULTIMATERIAL_SYSTEM(MACRO) \
  MACRO(1, 1, false)                                  \
  MACRO(1, 2, false)                                  \
  MACRO(1, 3, false)                                  \
  MACRO(2, 1, false)                                  \
  MACRO(2, 2, false)                                  \
  MACRO(2, 3, false)                                  \
  MACRO(3, 1, false)                                  \
  MACRO(3, 2, false)                                  \
  MACRO(3, 3, false)                                  \
  MACRO(1, 1, true)                                   \
  MACRO(1, 2, true)                                   \
  MACRO(2, 1, true)                                   \
  MACRO(2, 2, true)                                   \
  MACRO(2, 3, true)                                   \
  MACRO(3, 3, true)
