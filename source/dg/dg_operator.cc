// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/dg/dg_operator.h>

#include <string>

namespace regolith::dg
{
  namespace
  {
    // Walks the compiled degrees 0..REGOLITH_MAX_DEGREE at compile time.
    template <int dim, int degree>
    std::unique_ptr<DGOperatorBase<dim>>
    create_for_degree(const unsigned int           requested,
                      const OperatorSettings<dim> &settings)
    {
      if (requested == degree)
        return make_dg_operator<dim, degree>(settings);
      if constexpr (degree < REGOLITH_MAX_DEGREE)
        return create_for_degree<dim, degree + 1>(requested, settings);
      throw InputError("Parameter <Discretization/Polynomial degree>: " +
                       std::to_string(requested) +
                       " is not compiled in; accepted: 0 to " +
                       std::to_string(REGOLITH_MAX_DEGREE));
    }


    // The same over the compiled multi-material degrees and material
    // counts.
    template <int dim, int degree, int n_materials>
    std::unique_ptr<DGOperatorBase<dim>>
    create_multimaterial(const unsigned int           requested,
                         const OperatorSettings<dim> &settings)
    {
      if constexpr (dim > REGOLITH_MAX_MULTIMATERIAL_DIM)
        throw InputError("Parameter <Dimension>: multi-material runs are "
                         "compiled for dimensions 1 to " +
                         std::to_string(REGOLITH_MAX_MULTIMATERIAL_DIM));
      else
        {
          if (requested == degree && settings.materials.size() == n_materials)
            return make_multimaterial_operator<dim, degree, n_materials>(
              settings);
          if constexpr (n_materials < 3)
            return create_multimaterial<dim, degree, n_materials + 1>(requested,
                                                                      settings);
          else if constexpr (degree < REGOLITH_MAX_MULTIMATERIAL_DEGREE)
            return create_multimaterial<dim, degree + 1, 1>(requested,
                                                            settings);
          throw InputError(
            "Parameter <Discretization/Polynomial degree>: " +
            std::to_string(requested) +
            " is not compiled for multi-material runs; accepted: 1 to " +
            std::to_string(REGOLITH_MAX_MULTIMATERIAL_DEGREE));
        }
    }
  } // namespace


  template <int dim>
  std::unique_ptr<DGOperatorBase<dim>>
  create_dg_operator(const unsigned int           degree,
                     const OperatorSettings<dim> &settings)
  {
    if (settings.materials.size() > 0)
      return create_multimaterial<dim, 1, 1>(degree, settings);
    return create_for_degree<dim, 0>(degree, settings);
  }

  template std::unique_ptr<DGOperatorBase<1>>
  create_dg_operator(unsigned int, const OperatorSettings<1> &);
  template std::unique_ptr<DGOperatorBase<2>>
  create_dg_operator(unsigned int, const OperatorSettings<2> &);
  template std::unique_ptr<DGOperatorBase<3>>
  create_dg_operator(unsigned int, const OperatorSettings<3> &);
} // namespace regolith::dg
