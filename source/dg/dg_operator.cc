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

    // Whether CMakeLists.txt's REGOLITH_SOLID_SYSTEMS holds (dim, n).
    constexpr bool
    solid_system_compiled(const int dim, const int n)
    {
      const bool table[3][3] = {
#ifdef REGOLITH_SOLID_1D_M1
        {true,
#else
        {false,
#endif
#ifdef REGOLITH_SOLID_1D_M2
         true,
#else
         false,
#endif
#ifdef REGOLITH_SOLID_1D_M3
         true},
#else
         false},
#endif
#ifdef REGOLITH_SOLID_2D_M1
        {true,
#else
        {false,
#endif
#ifdef REGOLITH_SOLID_2D_M2
         true,
#else
         false,
#endif
#ifdef REGOLITH_SOLID_2D_M3
         true},
#else
         false},
#endif
        {false,
         false,
#ifdef REGOLITH_SOLID_3D_M3
         true}};
#else
         false}};
#endif
      return dim <= 3 && n >= 1 && n <= 3 && table[dim - 1][n - 1];
    }

    // The highest compiled degree with strength in @p dim dimensions.
    constexpr int
    max_solid_degree(const int dim)
    {
      return dim == 3 ? REGOLITH_MAX_SOLID_DEGREE_3D :
                        REGOLITH_MAX_SOLID_DEGREE;
    }


    // The compiled solid operators (materials with strength).
    template <int dim, int degree, int n_materials>
    std::unique_ptr<DGOperatorBase<dim>>
    create_solid(const unsigned int           requested,
                 const OperatorSettings<dim> &settings)
    {
      if constexpr (solid_system_compiled(dim, n_materials) &&
                    degree <= max_solid_degree(dim))
        if (requested == degree && settings.materials.size() == n_materials)
          return make_solid_operator<dim, degree, n_materials>(settings);
      if constexpr (n_materials < 3)
        return create_solid<dim, degree, n_materials + 1>(requested, settings);
      else if constexpr (degree < REGOLITH_MAX_SOLID_DEGREE)
        return create_solid<dim, degree + 1, 1>(requested, settings);
      std::string compiled;
      for (int d = 1; d <= 3; ++d)
        for (int n = 1; n <= 3; ++n)
          if (solid_system_compiled(d, n))
            compiled += (compiled.empty() ? "" : ", ") + std::to_string(d) +
                        "D with " + std::to_string(n);
      throw InputError(
        "Parameter <Discretization/Polynomial degree>: solids (a material "
        "with strength) are compiled for degrees 1 to " +
        std::to_string(REGOLITH_MAX_SOLID_DEGREE) + " (1 to " +
        std::to_string(REGOLITH_MAX_SOLID_DEGREE_3D) + " in 3D) and for " +
        compiled + " materials; asked: " + std::to_string(dim) + "D, " +
        std::to_string(settings.materials.size()) + " materials, degree " +
        std::to_string(requested));
    }
  } // namespace


  template <int dim>
  std::unique_ptr<DGOperatorBase<dim>>
  create_dg_operator(const unsigned int           degree,
                     const OperatorSettings<dim> &settings)
  {
    if (settings.materials.has_strength())
      return create_solid<dim, 1, 1>(degree, settings);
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
