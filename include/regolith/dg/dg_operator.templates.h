// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/operators.h>
#include <deal.II/matrix_free/tools.h>

#include <regolith/base/exceptions.h>
#include <regolith/dg/dg_operator.h>
#include <regolith/dg/positivity_points.h>
#include <regolith/dg/thinc_profile.h>
#include <regolith/physics/characteristic_boundary.h>
#include <regolith/physics/conserved_state.h>
#include <regolith/physics/euler_system.h>
#include <regolith/physics/multimaterial_system.h>
#include <regolith/physics/numerical_flux.h>

#include <array>
#include <functional>
#include <limits>

namespace regolith::dg
{
  /**
   * The two-register update of a low-storage Runge–Kutta stage on @p n
   * entries, with k in @p next on entry: w += b k and, if @p update_next,
   * next = w + a k (w before its update). Written with VectorizedNumber:
   * deal.II's -O2 does not vectorize such loops by itself.
   */
  inline void
  low_storage_update(const unsigned int n,
                     const double       a,
                     const double       b,
                     const bool         update_next,
                     double            *w,
                     double            *next)
  {
    constexpr unsigned int width = VectorizedNumber::size();
    const VectorizedNumber a_v(a), b_v(b);
    unsigned int           i = 0;
    if (update_next)
      {
        for (; i + width <= n; i += width)
          {
            VectorizedNumber w_i, k_i;
            w_i.load(w + i);
            k_i.load(next + i);
            (w_i + b_v * k_i).store(w + i);
            (w_i + a_v * k_i).store(next + i);
          }
        for (; i < n; ++i)
          {
            const double w_i = w[i], k_i = next[i];
            w[i]    = w_i + b * k_i;
            next[i] = w_i + a * k_i;
          }
      }
    else
      {
        for (; i + width <= n; i += width)
          {
            VectorizedNumber w_i, k_i;
            w_i.load(w + i);
            k_i.load(next + i);
            (w_i + b_v * k_i).store(w + i);
          }
        for (; i < n; ++i)
          w[i] += b * next[i];
      }
  }


  /**
   * DG operator of polynomial degree k. Cell and face integrals use
   * k + 2 Gauss points per direction (over-integration of the nonlinear
   * flux); the inverse mass matrix and projections use k + 1 points,
   * where the tensor-product inverse is exact (Kronbichler & Kormann 2019).
   *
   * The EOS is called once per cell or face batch on arrays of quadrature
   * point values: this is the one place where a thermodynamic or
   * constitutive closure enters the operator.
   */
  template <int dim, int k, typename System = physics::EulerSystem<dim>>
  class DGOperator : public DGOperatorBase<dim>
  {
  public:
    static constexpr int fe_degree    = k;
    using State                       = physics::ConservedState<dim>;
    static constexpr int n_components = System::n_components;
    static constexpr int n_q_1d       = k + 2;
    using Number                      = VectorizedNumber;
    using MatrixFreeType = typename DGOperatorBase<dim>::MatrixFreeType;
    using CellEvaluation =
      dealii::FEEvaluation<dim, k, n_q_1d, n_components, double, Number>;
    using FaceEvaluation =
      dealii::FEFaceEvaluation<dim, k, n_q_1d, n_components, double, Number>;
    using MassEvaluation =
      dealii::FEEvaluation<dim, k, k + 1, n_components, double, Number>;
    using StateTensor = dealii::Tensor<1, n_components, Number>;
    /// The cell integral: the flux against gradients and, with
    /// non-conservative products, their volume part against values.
    static constexpr auto cell_evaluation_flags =
      System::has_nonconservative_terms ?
        static_cast<dealii::EvaluationFlags::EvaluationFlags>(
          static_cast<unsigned int>(dealii::EvaluationFlags::values) |
          static_cast<unsigned int>(dealii::EvaluationFlags::gradients)) :
        dealii::EvaluationFlags::values;
    static constexpr auto cell_integration_flags =
      System::has_nonconservative_terms ?
        static_cast<dealii::EvaluationFlags::EvaluationFlags>(
          static_cast<unsigned int>(dealii::EvaluationFlags::values) |
          static_cast<unsigned int>(dealii::EvaluationFlags::gradients)) :
        dealii::EvaluationFlags::gradients;
    /// r-z adds the hoop source, tested against values.
    static constexpr auto axisymmetric_integration_flags =
      static_cast<dealii::EvaluationFlags::EvaluationFlags>(
        static_cast<unsigned int>(dealii::EvaluationFlags::values) |
        static_cast<unsigned int>(dealii::EvaluationFlags::gradients));

    DGOperator(const OperatorSettings<dim> &settings, System system);

    /// r-z (OperatorSettings::axisymmetric, 2D only).
    const bool axisymmetric;

    /// What the cell integral tests against.
    dealii::EvaluationFlags::EvaluationFlags
    integration_flags() const
    {
      return axisymmetric ? axisymmetric_integration_flags :
                            cell_integration_flags;
    }

    /// The radius at point @p q of @p phi in r-z (x = r), else 1: the
    /// factor of the r-z equations, which are the Cartesian ones times r
    /// plus the hoop terms.
    template <typename Evaluation>
    Number
    radius(const Evaluation &phi, const unsigned int q) const
    {
      if (axisymmetric)
        return phi.quadrature_point(q)[0];
      return Number(1.);
    }

    /// The weight of a point in integrals over the body: 2 pi r in r-z
    /// (per radian it would be r), else 1.
    template <typename Evaluation>
    Number
    body_weight(const Evaluation &phi, const unsigned int q) const
    {
      if (axisymmetric)
        return Number(2. * dealii::numbers::PI) * phi.quadrature_point(q)[0];
      return Number(1.);
    }

    unsigned int
    n_solution_components() const override
    {
      return n_components;
    }

    void
    reinit(const dealii::Mapping<dim>    &mapping,
           const dealii::DoFHandler<dim> &dof_handler) override;

    void
    initialize_vector(VectorType &vector) const override;

    void
    apply(double time, const VectorType &src, VectorType &dst) const override;

    void
    apply_low_storage_stage(double            time,
                            double            a_dt,
                            double            b_dt,
                            bool              update_next,
                            const VectorType &input,
                            VectorType       &rate,
                            VectorType       &solution,
                            VectorType       &next) const override;

    bool
    has_cell_centric_stages() const override
    {
      return cell_centric;
    }

    void
    apply_cell_centric_stage(double            time,
                             double            a_dt,
                             double            b_dt,
                             bool              first_stage,
                             bool              last_stage,
                             const VectorType &input,
                             VectorType       &next,
                             VectorType       &solution) const override;

    void
    project(const dealii::Function<dim> &conserved_state,
            VectorType                  &dst) const override;

    double
    compute_time_step(const VectorType         &solution,
                      double                    courant,
                      AdmissibilityReport<dim> &report) const override;

    SolutionIntegrals<dim>
    compute_integrals(const VectorType &solution) const override;

    void
    limit(VectorType &solution) const override;

    void
    relax(VectorType &solution) const override;

    std::vector<std::string>
    component_names() const override
    {
      return system.component_names();
    }

    const dealii::Vector<float> &
    blending_factors() const override
    {
      return blending;
    }

    unsigned long
    take_repaired_means() const override;

    double
    take_removed_energy() const override;

    void
    weight_boundary_fluxes(double weight) const override;

    std::vector<double>
    take_boundary_fluxes() const override;

    const std::vector<dealii::types::boundary_id> &
    boundary_ids() const override
    {
      return flux_boundary_ids;
    }

    const MatrixFreeType &
    get_matrix_free() const override
    {
      return matrix_free;
    }

    unsigned int
    degree() const override
    {
      return static_cast<unsigned int>(fe_degree);
    }

  private:
    using CellRange = std::pair<unsigned int, unsigned int>;

    void
    local_apply_cell(const MatrixFreeType &,
                     VectorType       &dst,
                     const VectorType &src,
                     const CellRange  &cell_range) const;
    void
    local_apply_face(const MatrixFreeType &,
                     VectorType       &dst,
                     const VectorType &src,
                     const CellRange  &face_range) const;
    void
    local_apply_boundary_face(const MatrixFreeType &,
                              VectorType       &dst,
                              const VectorType &src,
                              const CellRange  &face_range) const;
    void
    local_apply_inverse_mass(const MatrixFreeType &,
                             VectorType       &dst,
                             const VectorType &src,
                             const CellRange  &cell_range) const;

    /// dst = R(time, src), face-centric (MatrixFree::loop).
    void
    compute_rate(double time, const VectorType &src, VectorType &dst) const;

    /// The cells of apply_cell_centric_stage()
    /// (dg_cell_centric_stage.templates.h).
    void
    local_apply_cell_centric_stage(VectorType       &next,
                                   const VectorType &src,
                                   VectorType       &solution,
                                   double            a_dt,
                                   double            b_dt,
                                   bool              first_stage,
                                   bool              last_stage,
                                   const CellRange  &cell_range) const;

    /**
     * Submits the flux of the Euler equations at the quadrature points of
     * @p phi, which holds the values of the cell; the cell part of R.
     */
    void
    submit_cell_flux(CellEvaluation &phi) const;

    /**
     * The numerical flux, with the normal of @p phi_m, at the points of an
     * interior face whose two sides hold their values: submit(q, f_m, f_p)
     * per point (submit_face_flux()). The states are read from the evaluators,
     * not copied (3D states are 320 bytes per point).
     */
    template <typename Submit>
    void
    interior_face_fluxes(const FaceEvaluation &phi_m,
                         const FaceEvaluation &phi_p,
                         const Submit         &submit) const;

    /**
     * The numerical flux at point @p q of a face, from the closures in
     * p_m, c_m, thermo_m (side of @p w_m) and p_p, c_p, thermo_p:
     * submit(q, f_m, f_p) with the fluxes seen by the two sides, which
     * differ by the non-conservative fluctuation of the system.
     */
    template <typename Submit>
    void
    submit_face_flux(const Submit                         &submit,
                     unsigned int                          q,
                     const StateTensor                    &w_m,
                     const StateTensor                    &w_p,
                     const dealii::Tensor<1, dim, Number> &normal) const;

    /// The flux out of the domain at the points of a boundary face (values
    /// of the interior side in @p phi) with boundary id @p id:
    /// submit(q, flux) per point. @p far_field is the face's first entry in
    /// the far-field tables (outflow boundaries only). The flux integral of
    /// the first @p n_lanes lanes is added to rate_boundary_flux.
    template <typename Submit>
    void
    boundary_face_fluxes(const FaceEvaluation            &phi,
                         const dealii::types::boundary_id id,
                         const unsigned int               far_field,
                         const unsigned int               n_lanes,
                         const Submit                    &submit) const;

    /**
     * Ghost states of a characteristic outflow boundary into values_p, with
     * the interior pressure and sound speed in p_m and c_m: the waves of
     * physics::characteristic_ghost_state(), the ghost energy from the EOS
     * as e + (e(rho_g, p_g) - e(rho, p)), so that a uniform state equal to
     * the far field is its own ghost state, and the interior state in lanes
     * where the linearized ghost would be inadmissible.
     */
    void
    far_field_ghost_states(const FaceEvaluation &phi,
                           const unsigned int    far_field) const;

    /// Evaluates the far-field states of all outflow boundary points of the
    /// mesh into the far-field tables (once per reinit()).
    void
    setup_far_field();

    /// The values of @p phi at its points, as a callable for the system.
    template <typename Evaluation>
    static auto
    values_of(const Evaluation &phi)
    {
      return [&phi](const unsigned int q) { return phi.get_value(q); };
    }

    /// Position of point @p point of the PositivityPoints of lane @p lane
    /// of cell batch @p cell (for error messages).
    dealii::Point<dim>
    point_location(unsigned int cell,
                   unsigned int lane,
                   unsigned int point) const;

    /// The exterior state on a non-periodic boundary face point.
    StateTensor
    boundary_state(BoundaryType                          type,
                   dealii::types::boundary_id            id,
                   const StateTensor                    &w_m,
                   const dealii::Tensor<1, dim, Number> &normal,
                   const dealii::Point<dim, Number>     &point) const;

    OperatorSettings<dim> settings;
    System                system;
    MatrixFreeType        matrix_free;
    mutable double        evaluation_time = 0.;
    bool                  cell_centric    = false;

    // Scratch space per batch, sized once in reinit(): no allocation in the
    // loops. The loops run without threads (MPI parallelism only).
    mutable dealii::AlignedVector<StateTensor> values_m, values_p;
    mutable typename System::Thermodynamics    thermo_m, thermo_p;
    mutable dealii::AlignedVector<Number>      p_m, p_p, c_m, c_p;
    mutable dealii::AlignedVector<Number>      rho_g, p_g;
    mutable dealii::AlignedVector<Number>      cell_rate;
    mutable dealii::AlignedVector<dealii::Tensor<1, dim, Number>> velocities;
    mutable dealii::Vector<double> boundary_value;

    // Far-field states of outflow boundaries, primitive, per point of each
    // outflow face (face batches, and the faces of cell batches for
    // cell-centric stages); the offset tables give a face's first point or
    // invalid_far_field.
    static constexpr unsigned int invalid_far_field = ~0u;
    dealii::AlignedVector<Number> far_rho, far_p;
    dealii::AlignedVector<dealii::Tensor<1, dim, Number>> far_u;
    std::vector<unsigned int> far_field_of_face, far_field_of_cell_face;

    // The points where admissibility is enforced and checked, with scratch
    // for their values (components one after the other) and closure.
    PositivityPoints<dim, k>                positivity_points;
    mutable dealii::AlignedVector<Number>   point_values;
    mutable typename System::Thermodynamics point_thermo;
    mutable dealii::AlignedVector<Number>   point_p, point_c, point_admissible;
    mutable dealii::AlignedVector<dealii::Tensor<1, dim, Number>> point_u;

    // Limiter data (dg_limiter.templates.h): the inverse Vandermonde matrix
    // of the Legendre modes at the nodes, each mode's degree, scratch.
    dealii::FullMatrix<double>  inverse_vandermonde;
    std::vector<unsigned int>   mode_degree;
    mutable std::vector<double> node_states, node_rho, node_e, node_p, node_c,
      modes;
    mutable dealii::Vector<float> blending;
    /// Means repaired by limit() (System::repair_mean()) on this rank.
    mutable unsigned long repaired_means = 0;
    /// Total energy relax() removed on this rank (energy ceilings).
    mutable double removed_energy = 0.;
    /// Boundary integral of the outward flux per component on this rank:
    /// of the last rate evaluation, and weighted over the step so far; the
    /// whole boundary's, then per boundary id (flux_boundary_ids, slot
    /// flux_slot[id] + 1; outflow ones less the far-field pressure force).
    mutable std::vector<double> rate_boundary_flux, step_boundary_flux;
    std::vector<dealii::types::boundary_id> flux_boundary_ids;
    std::vector<unsigned int>               flux_slot;

    void
    setup_limiter();

    /// In place on the DoF values @p dofs of the cell batch of @p phi (a
    /// MassEvaluation, reinit()ed): the inverse of the mass matrix, in r-z
    /// of the r-weighted one, exact with the k + 1 Gauss points (r times a
    /// product of degree 2k is degree 2k + 1 per direction) and diagonal in
    /// their Lagrange basis.
    template <typename Inverse>
    void
    apply_inverse_mass(const MassEvaluation &phi,
                       const Inverse        &inverse,
                       Number               *dofs) const
    {
      if (!axisymmetric)
        {
          inverse.apply(dofs, dofs);
          return;
        }
      inverse.fill_inverse_JxW_values(inverse_weights);
      for (unsigned int q = 0; q < phi.n_q_points; ++q)
        inverse_weights[q] /=
          std::max(phi.quadrature_point(q)[0], Number(1e-300));
      inverse.apply(inverse_weights, n_components, dofs, dofs);
    }
    mutable dealii::AlignedVector<Number> inverse_weights;

    /// Largest factor by which the interpolant through the k + 1 Gauss
    /// points (where the relaxation acts) can amplify a deviation at the
    /// other points of the cell (the Lebesgue constant of those points on
    /// [0, 1], to the power dim): the distortion limiter's allowance.
    double gauss_extrapolation = 1.;

    /**
     * Distortion limiter (systems with strength): for every material with
     * strength in lane @p v, the largest t <= 1 such that its H = a_k rho_k
     * B'e, scaled towards the cell mean as H_mean + t (H - H_mean), is
     * positive definite with an isochoric trace of at most 3 +
     * gauss_extrapolation^2 (@p bounds[m] - 3) at every point of
     * PositivityPoints (@p bounds[m]: the largest at the Gauss points); only
     * these components change. See the definition.
     */
    void
    bound_distortions(const double      *w_mean,
                      const double      *bounds,
                      const unsigned int v,
                      Number            *dofs) const;

    // Interface sharpening (systems with has_interface_sharpening): the
    // THINC profile at the Gauss points and scratch.
    ThincProfile<dim>           thinc{k + 1};
    mutable std::vector<double> thinc_weights, thinc_phi, thinc_states;
    mutable dealii::AlignedVector<Number> thinc_values, thinc_dofs;

    /**
     * Replaces the polynomial of every lane of the batch @p phi (whose
     * dofs are @p dofs) holding an interface between two materials by the
     * interpolant of the THINC states at the Gauss points
     * (MultiMaterialSystem::sharpened_states()), from the lane's mean @p
     * w_mean: after the shock-capturing blend, before positivity.
     */
    void
    sharpen_interfaces(const MassEvaluation &phi,
                       const double (*w_mean)[n_components],
                       const bool  *good_mean,
                       unsigned int n_lanes,
                       Number      *dofs) const;

    // Local density bounds (LimiterSettings::density_bounds): the mean
    // density of every locally owned and ghost cell, indexed by the global
    // active cell index's partitioner, and per lane of each cell batch the
    // entries of the cell itself and of its face neighbours (CSR).
    std::shared_ptr<const dealii::Utilities::MPI::Partitioner> cell_partitioner;
    mutable dealii::LinearAlgebra::distributed::Vector<double>
                              cell_density_means;
    std::vector<unsigned int> own_cell, neighbor_offsets, neighbor_cells;

    void
    setup_density_bounds();

    /// Fills cell_density_means (with ghosts) from @p solution.
    void
    compute_density_means(const VectorType &solution) const;
  };



  template <int dim, int k, typename System>
  DGOperator<dim, k, System>::DGOperator(const OperatorSettings<dim> &settings,
                                         System                       system)
    : axisymmetric(dim == 2 && settings.axisymmetric)
    , settings(settings)
    , system(std::move(system))
  {
    // HLLC's star states assume a scalar pressure: a shear traction has
    // no contact wave in them.
    if constexpr (System::has_strength)
      check_input(settings.flux != physics::NumericalFlux::hllc,
                  "Discretization/Numerical flux",
                  "local Lax-Friedrichs with solids (a material with a "
                  "Constitutive model of strength): HLLC assumes a scalar "
                  "pressure");
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::reinit(const dealii::Mapping<dim>    &mapping,
                                     const dealii::DoFHandler<dim> &dof_handler)
  {
    using namespace dealii;
    typename MatrixFreeType::AdditionalData data;
    data.tasks_parallel_scheme = MatrixFreeType::AdditionalData::none;
    data.mapping_update_flags  = update_gradients | update_JxW_values |
                                update_quadrature_points | update_values;
    data.mapping_update_flags_inner_faces =
      update_JxW_values | update_quadrature_points | update_normal_vectors |
      update_values;
    data.mapping_update_flags_boundary_faces =
      data.mapping_update_flags_inner_faces;
    // Cell-centric stages need the faces seen from each cell and cell
    // batches whose lanes share their boundary ids; FEFaceEvaluation's
    // per-cell faces know no hanging faces in deal.II 9.4, and its
    // MatrixFreeTools::categorize_by_boundary_ids() crashes on 1D meshes
    // (two faces per cell: nothing to gain there anyway).
    cell_centric = settings.cell_centric_stages && dim > 1 &&
                   !dof_handler.get_triangulation().has_hanging_nodes();
    if (cell_centric)
      MatrixFreeTools::categorize_by_boundary_ids(
        dof_handler.get_triangulation(),
        data);

    // The vector forms of reinit(): one DoFHandler, two quadratures.
    AffineConstraints<double> no_constraints;
    no_constraints.close();
    const std::vector<const DoFHandler<dim> *> dof_handlers = {&dof_handler};
    const std::vector<const AffineConstraints<double> *> constraints = {
      &no_constraints};
    const std::vector<Quadrature<1>> quadratures = {QGauss<1>(n_q_1d),
                                                    QGauss<1>(k + 1)};
    matrix_free.reinit(mapping, dof_handlers, constraints, quadratures, data);

    const unsigned int n_q_max = Utilities::pow(n_q_1d, dim);
    for (auto *v : {&values_m, &values_p})
      v->resize(n_q_max);
    thermo_m.resize(n_q_max);
    thermo_p.resize(n_q_max);
    for (auto *v : {&p_m, &p_p, &c_m, &c_p, &rho_g, &p_g})
      v->resize(n_q_max);
    cell_rate.resize(CellEvaluation::static_dofs_per_cell);
    velocities.resize(n_q_max);
    constexpr unsigned int n_p = PositivityPoints<dim, k>::n_points;
    point_values.resize(n_components * n_p);
    point_thermo.resize(n_p);
    for (auto *v : {&point_p, &point_c, &point_admissible})
      v->resize(n_p);
    point_u.resize(n_p);
    system.reserve(std::max(n_q_max, n_p));
    boundary_value.reinit(n_components);
    inverse_weights.resize(dealii::Utilities::pow(k + 1, dim));
    // (In 1D a refined mesh lists the interior vertices' id too.)
    flux_boundary_ids.clear();
    for (const auto id :
         matrix_free.get_dof_handler().get_triangulation().get_boundary_ids())
      if (id != dealii::numbers::internal_face_boundary_id)
        flux_boundary_ids.push_back(id);
    flux_slot.clear();
    for (unsigned int i = 0; i < flux_boundary_ids.size(); ++i)
      {
        if (flux_boundary_ids[i] >= flux_slot.size())
          flux_slot.resize(flux_boundary_ids[i] + 1, 0);
        flux_slot[flux_boundary_ids[i]] = i;
      }
    rate_boundary_flux.assign(n_components * (1 + flux_boundary_ids.size()),
                              0.);
    step_boundary_flux.assign(rate_boundary_flux.size(), 0.);
    setup_far_field();
    setup_limiter();
    setup_density_bounds();
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::setup_far_field()
  {
    using namespace dealii;
    far_rho.clear();
    far_p.clear();
    far_u.clear();
    const unsigned int n_inner = matrix_free.n_inner_face_batches();
    far_field_of_face.assign(matrix_free.n_boundary_face_batches(),
                             invalid_far_field);
    far_field_of_cell_face.assign(cell_centric ?
                                    matrix_free.n_cell_batches() * 2 * dim :
                                    0,
                                  invalid_far_field);

    FaceEvaluation phi(matrix_free, true);
    Vector<double> w(n_components);
    // Appends the far-field states at the points of phi (lanes without a
    // face repeat the first lane) and returns their first index.
    const auto append = [&](const types::boundary_id id,
                            const unsigned int       n_lanes) {
      const Function<dim> &state = *settings.boundaries.far_field_states.at(id);
      const unsigned int   first = far_rho.size();
      for (unsigned int q = 0; q < phi.n_q_points; ++q)
        {
          const auto             x = phi.quadrature_point(q);
          Number                 rho_q, p_q;
          Tensor<1, dim, Number> u_q;
          for (unsigned int v = 0; v < Number::size(); ++v)
            {
              Point<dim> point;
              for (unsigned int d = 0; d < dim; ++d)
                point[d] = x[d][v < n_lanes ? v : 0];
              state.vector_value(point, w);
              for (unsigned int d = 0; d < dim; ++d)
                u_q[d][v] = w[State::first_momentum + d] / w[0];
              rho_q[v] = w[State::density];
              p_q[v]   = system.pressure(w.begin());
            }
          far_rho.push_back(rho_q);
          far_p.push_back(p_q);
          far_u.push_back(u_q);
        }
      return first;
    };

    for (unsigned int face = n_inner;
         face < n_inner + matrix_free.n_boundary_face_batches();
         ++face)
      {
        const auto id = matrix_free.get_boundary_id(face);
        if (settings.boundaries.type(id) != BoundaryType::outflow)
          continue;
        phi.reinit(face);
        far_field_of_face[face - n_inner] =
          append(id, matrix_free.n_active_entries_per_face_batch(face));
      }
    if (cell_centric)
      for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
        for (unsigned int f = 0; f < 2 * dim; ++f)
          {
            const auto id =
              matrix_free.get_faces_by_cells_boundary_id(cell, f)[0];
            if (id == numbers::internal_face_boundary_id ||
                settings.boundaries.type(id) != BoundaryType::outflow)
              continue;
            phi.reinit(cell, f);
            far_field_of_cell_face[cell * 2 * dim + f] =
              append(id, matrix_free.n_active_entries_per_cell_batch(cell));
          }
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::initialize_vector(VectorType &vector) const
  {
    matrix_free.initialize_dof_vector(vector);
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::compute_rate(const double      time,
                                           const VectorType &src,
                                           VectorType       &dst) const
  {
    evaluation_time = time;
    std::fill(rate_boundary_flux.begin(), rate_boundary_flux.end(), 0.);
    // The cell integrals overwrite dst (local_apply_cell()); the faces
    // add into the owned part and into zeroed ghosts.
    dst.zero_out_ghost_values();
    matrix_free.loop(&DGOperator::local_apply_cell,
                     &DGOperator::local_apply_face,
                     &DGOperator::local_apply_boundary_face,
                     this,
                     dst,
                     src,
                     false,
                     MatrixFreeType::DataAccessOnFaces::values,
                     MatrixFreeType::DataAccessOnFaces::values);
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::apply(const double      time,
                                    const VectorType &src,
                                    VectorType       &dst) const
  {
    compute_rate(time, src, dst);
    matrix_free.cell_loop(&DGOperator::local_apply_inverse_mass,
                          this,
                          dst,
                          dst);
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::apply_low_storage_stage(const double time,
                                                      const double a_dt,
                                                      const double b_dt,
                                                      const bool   update_next,
                                                      const VectorType &input,
                                                      VectorType       &rate,
                                                      VectorType &solution,
                                                      VectorType &next) const
  {
    compute_rate(time, input, rate);
    // next <- M^{-1} rate per batch of cells; right after each batch, the
    // updates on its (contiguous, locally owned) DoF range.
    matrix_free.cell_loop(&DGOperator::local_apply_inverse_mass,
                          this,
                          next,
                          rate,
                          std::function<void(unsigned int, unsigned int)>(),
                          [&](const unsigned int begin,
                              const unsigned int end) {
                            low_storage_update(end - begin,
                                               a_dt,
                                               b_dt,
                                               update_next,
                                               solution.begin() + begin,
                                               next.begin() + begin);
                          });
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::local_apply_cell(
    const MatrixFreeType &,
    VectorType       &dst,
    const VectorType &src,
    const CellRange  &cell_range) const
  {
    CellEvaluation phi(matrix_free);
    for (unsigned int cell = cell_range.first; cell < cell_range.second; ++cell)
      {
        phi.reinit(cell);
        phi.gather_evaluate(src, cell_evaluation_flags);
        submit_cell_flux(phi);
        // Set, not add: MatrixFree::loop (deal.II 9.4, TaskInfo::loop)
        // processes the cells of each range before the faces of that range,
        // and faces never touch cells of later ranges (its in-cache zeroing
        // of dst relies on the same order). So dst needs no zeroing pass.
        phi.integrate(integration_flags());
        phi.set_dof_values(dst);
      }
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::submit_cell_flux(CellEvaluation &phi) const
  {
    const unsigned int n_q = phi.n_q_points;
    system.volume_closure(n_q,
                          values_of(phi),
                          thermo_m,
                          velocities.data(),
                          p_m.data());
    // submit_value() and submit_gradient() overwrite what get_value() and
    // get_gradient() read at that point: read both first.
    // r-z: r times the Cartesian terms, with div u and the distortion rate
    // completed by the hoop strain rate u_r/r, and the hoop force
    // -sigma_thetatheta = p - s_thetatheta on the radial momentum
    // (doc/axisymmetric.md).
    for (unsigned int q = 0; q < n_q; ++q)
      {
        const StateTensor w    = phi.get_value(q);
        const Number      r    = radius(phi, q);
        const Number hoop_rate = axisymmetric ? velocities[q][0] / r : Number();
        if constexpr (System::has_strength)
          {
            // sigma = -p I + s: the flux of m and rho E less s and s u.
            const auto  L = System::velocity_gradient(w, phi.get_gradient(q));
            StateTensor value =
              system.nonconservative_product(w,
                                             thermo_m,
                                             q,
                                             L,
                                             dealii::trace(L) + hoop_rate,
                                             hoop_rate);
            auto flux     = physics::euler_flux<dim>(w, velocities[q], p_m[q]);
            const auto &s = thermo_m.deviator[q];
            for (unsigned int d = 0; d < dim; ++d)
              for (unsigned int e = 0; e < dim; ++e)
                {
                  flux[State::first_momentum + e][d] -= s[e][d];
                  flux[State::energy][d] -= s[e][d] * velocities[q][e];
                }
            if (axisymmetric)
              {
                value *= r;
                flux *= r;
                // s_thetatheta = -(s_rr + s_zz): s is traceless.
                value[State::first_momentum] += p_m[q] + dealii::trace(s);
              }
            phi.submit_value(value, q);
            phi.submit_gradient(flux, q);
            continue;
          }
        auto flux = physics::euler_flux<dim>(w, velocities[q], p_m[q]);
        if constexpr (System::has_nonconservative_terms)
          {
            StateTensor value =
              system.nonconservative_coefficients(w, thermo_m, q) *
              (System::velocity_divergence(w, phi.get_gradient(q)) + hoop_rate);
            if (axisymmetric)
              {
                value *= r;
                flux *= r;
                value[State::first_momentum] += p_m[q];
              }
            phi.submit_value(value, q);
          }
        else if (axisymmetric)
          {
            StateTensor value;
            value[State::first_momentum] = p_m[q];
            phi.submit_value(value, q);
            flux *= r;
          }
        phi.submit_gradient(flux, q);
      }
  }



  template <int dim, int k, typename System>
  template <typename Submit>
  void
  DGOperator<dim, k, System>::interior_face_fluxes(const FaceEvaluation &phi_m,
                                                   const FaceEvaluation &phi_p,
                                                   const Submit &submit) const
  {
    const unsigned int n_q = phi_m.n_q_points;
    system.closure(n_q, values_of(phi_m), thermo_m, p_m.data(), c_m.data());
    system.closure(n_q, values_of(phi_p), thermo_p, p_p.data(), c_p.data());
    system.raise_to_wave_speed_bound(n_q, thermo_m, p_m.data(), c_m.data());
    system.raise_to_wave_speed_bound(n_q, thermo_p, p_p.data(), c_p.data());
    if (axisymmetric)
      for (unsigned int q = 0; q < n_q; ++q)
        submit_face_flux(
          [&](const unsigned int point,
              const StateTensor &f_m,
              const StateTensor &f_p) {
            const Number r = phi_m.quadrature_point(point)[0];
            submit(point, f_m * r, f_p * r);
          },
          q,
          phi_m.get_value(q),
          phi_p.get_value(q),
          phi_m.get_normal_vector(q));
    else
      for (unsigned int q = 0; q < n_q; ++q)
        submit_face_flux(submit,
                         q,
                         phi_m.get_value(q),
                         phi_p.get_value(q),
                         phi_m.get_normal_vector(q));
  }



  template <int dim, int k, typename System>
  template <typename Submit>
  void
  DGOperator<dim, k, System>::submit_face_flux(
    const Submit                         &submit,
    const unsigned int                    q,
    const StateTensor                    &w_m,
    const StateTensor                    &w_p,
    const dealii::Tensor<1, dim, Number> &normal) const
  {
    StateTensor flux = physics::numerical_flux<dim>(settings.flux,
                                                    w_m,
                                                    w_p,
                                                    p_m[q],
                                                    p_p[q],
                                                    c_m[q],
                                                    c_p[q],
                                                    normal);
    if constexpr (System::has_strength)
      {
        // Local Lax-Friedrichs (the constructor allows no other) with the
        // longitudinal speeds: the mean of both sides' stress fluxes. The
        // volume fractions and energies see the mean velocity (the normal
        // part of LLF's unit scalar flux, so that uniform fractions stay
        // uniform); the stretching of B'e, L = (u* - u) (x) n, sees the
        // contact velocity of the acoustic Riemann problem,
        // u* = (Z- u- + Z+ u+ + (sigma+ - sigma-) n) / (Z- + Z+), Z = rho c_L
        // (Toro 2009, sec. 9.3): a solid against a light gas is strained by
        // its own motion, not by the gas's.
        const auto                     u_m    = physics::velocity<dim>(w_m);
        const auto                     u_p    = physics::velocity<dim>(w_p);
        const auto                    &s_m    = thermo_m.deviator[q];
        const auto                    &s_p    = thermo_p.deviator[q];
        const Number                   z_m    = w_m[State::density] * c_m[q];
        const Number                   z_p    = w_p[State::density] * c_p[q];
        const Number                   z_inv  = Number(1.) / (z_m + z_p);
        const auto                     u_mean = Number(0.5) * (u_m + u_p);
        dealii::Tensor<1, dim, Number> u_star;
        for (unsigned int e = 0; e < dim; ++e)
          {
            Number traction_jump = (p_m[q] - p_p[q]) * normal[e];
            for (unsigned int d = 0; d < dim; ++d)
              traction_jump += (s_p[e][d] - s_m[e][d]) * normal[d];
            u_star[e] = (z_m * u_m[e] + z_p * u_p[e] + traction_jump) * z_inv;
          }
        for (unsigned int e = 0; e < dim; ++e)
          {
            Number traction = Number(), power = Number();
            for (unsigned int d = 0; d < dim; ++d)
              {
                traction += (s_m[e][d] + s_p[e][d]) * normal[d];
                power += (s_m[e][d] * u_m[e] + s_p[e][d] * u_p[e]) * normal[d];
              }
            flux[State::first_momentum + e] -= Number(0.5) * traction;
            flux[State::energy] -= Number(0.5) * power;
          }
        typename System::Gradient jump_m, jump_p;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            {
              jump_m[i][j] = (u_star[i] - u_m[i]) * normal[j];
              jump_p[i][j] = (u_star[i] - u_p[i]) * normal[j];
            }
        submit(q,
               flux - system.nonconservative_product(w_m,
                                                     thermo_m,
                                                     q,
                                                     jump_m,
                                                     (u_mean - u_m) * normal),
               flux - system.nonconservative_product(w_p,
                                                     thermo_p,
                                                     q,
                                                     jump_p,
                                                     (u_mean - u_p) * normal));
      }
    else if constexpr (System::has_nonconservative_terms)
      {
        // S div u on the face: each side's S times the difference between
        // the numerical velocity flux (that of the conservative flux for a
        // scalar 1) and that side's own u.n (doc/multimaterial.md).
        const Number u_hat = physics::unit_scalar_flux<dim>(settings.flux,
                                                            w_m,
                                                            w_p,
                                                            p_m[q],
                                                            p_p[q],
                                                            c_m[q],
                                                            c_p[q],
                                                            normal);
        submit(q,
               flux - system.nonconservative_coefficients(w_m, thermo_m, q) *
                        (u_hat - physics::velocity<dim>(w_m) * normal),
               flux - system.nonconservative_coefficients(w_p, thermo_p, q) *
                        (u_hat - physics::velocity<dim>(w_p) * normal));
      }
    else
      submit(q, flux, flux);
  }



  template <int dim, int k, typename System>
  template <typename Submit>
  void
  DGOperator<dim, k, System>::boundary_face_fluxes(
    const FaceEvaluation            &phi,
    const dealii::types::boundary_id id,
    const unsigned int               far_field,
    const unsigned int               n_lanes,
    const Submit                    &submit) const
  {
    const auto         type = settings.boundaries.type(id);
    const unsigned int n_q  = phi.n_q_points;
    if (type == BoundaryType::inflow)
      settings.boundaries.inflow_states.at(id)->set_time(evaluation_time);

    system.closure(n_q, values_of(phi), thermo_m, p_m.data(), c_m.data());
    if (type == BoundaryType::outflow)
      far_field_ghost_states(phi, far_field);
    else
      for (unsigned int q = 0; q < n_q; ++q)
        values_p[q] = boundary_state(type,
                                     id,
                                     phi.get_value(q),
                                     phi.get_normal_vector(q),
                                     phi.quadrature_point(q));
    // The wave-speed bounds of both sides.
    system.raise_to_wave_speed_bound(n_q, thermo_m, p_m.data(), c_m.data());
    const StateTensor *exterior = values_p.data();
    system.closure(
      n_q,
      [exterior](const unsigned int q) { return exterior[q]; },
      thermo_p,
      p_p.data(),
      c_p.data());
    system.raise_to_wave_speed_bound(n_q, thermo_p, p_p.data(), c_p.data());
    StateTensor                    outflow;
    dealii::Tensor<1, dim, Number> far_force;
    for (unsigned int q = 0; q < n_q; ++q)
      submit_face_flux(
        [&](const unsigned int point,
            const StateTensor &f,
            const StateTensor &g) {
          const Number r = radius(phi, point);
          outflow += f * (r * phi.JxW(point));
          if (type == BoundaryType::outflow)
            far_force += phi.get_normal_vector(point) *
                         (far_p[far_field + point] * r * phi.JxW(point));
          submit(point, f * r, g * r);
        },
        q,
        phi.get_value(q),
        values_p[q],
        phi.get_normal_vector(q));
    // The whole boundary's, then this id's (without the far field's
    // pressure force).
    double *by_id =
      rate_boundary_flux.data() +
      n_components * (1 + (id < flux_slot.size() ? flux_slot[id] : 0));
    for (unsigned int c = 0; c < n_components; ++c)
      for (unsigned int v = 0; v < n_lanes; ++v)
        {
          rate_boundary_flux[c] += outflow[c][v];
          by_id[c] += outflow[c][v];
        }
    for (unsigned int d = 0; d < dim; ++d)
      for (unsigned int v = 0; v < n_lanes; ++v)
        by_id[State::first_momentum + d] -= far_force[d][v];
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::far_field_ghost_states(
    const FaceEvaluation &phi,
    const unsigned int    far_field) const
  {
    Assert(far_field != invalid_far_field, dealii::ExcInternalError());
    const unsigned int n_q = phi.n_q_points;
    // Ghost density, velocity and pressure from the waves, then the rest of
    // the ghost state from the system.
    for (unsigned int q = 0; q < n_q; ++q)
      {
        const StateTensor w = phi.get_value(q);
        const auto        u = physics::velocity<dim>(w);
        physics::characteristic_ghost_state<dim>(
          thermo_m.rho[q],
          u,
          p_m[q],
          c_m[q],
          far_rho[far_field + q],
          far_u[far_field + q],
          far_p[far_field + q],
          phi.get_normal_vector(q),
          rho_g[q],
          velocities[q],
          p_g[q],
          !System::has_nonconservative_terms);
      }
    system.ghost_states(n_q,
                        values_of(phi),
                        thermo_m,
                        p_m.data(),
                        rho_g.data(),
                        velocities.data(),
                        p_g.data(),
                        values_p.data());
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::local_apply_face(
    const MatrixFreeType &,
    VectorType       &dst,
    const VectorType &src,
    const CellRange  &face_range) const
  {
    FaceEvaluation phi_m(matrix_free, true);
    FaceEvaluation phi_p(matrix_free, false);
    for (unsigned int face = face_range.first; face < face_range.second; ++face)
      {
        phi_m.reinit(face);
        phi_p.reinit(face);
        phi_m.gather_evaluate(src, dealii::EvaluationFlags::values);
        phi_p.gather_evaluate(src, dealii::EvaluationFlags::values);
        interior_face_fluxes(phi_m,
                             phi_p,
                             [&](const unsigned int q,
                                 const StateTensor &f_m,
                                 const StateTensor &f_p) {
                               phi_m.submit_value(-f_m, q);
                               phi_p.submit_value(f_p, q);
                             });
        phi_m.integrate_scatter(dealii::EvaluationFlags::values, dst);
        phi_p.integrate_scatter(dealii::EvaluationFlags::values, dst);
      }
  }



  template <int dim, int k, typename System>
  typename DGOperator<dim, k, System>::StateTensor
  DGOperator<dim, k, System>::boundary_state(
    const BoundaryType                    type,
    const dealii::types::boundary_id      id,
    const StateTensor                    &w_m,
    const dealii::Tensor<1, dim, Number> &normal,
    const dealii::Point<dim, Number>     &point) const
  {
    StateTensor w_p = w_m;
    if (type == BoundaryType::reflective_wall)
      {
        // Mirror state: same density and energy, normal momentum reversed.
        Number m_n = Number();
        for (unsigned int d = 0; d < dim; ++d)
          m_n += w_m[1 + d] * normal[d];
        for (unsigned int d = 0; d < dim; ++d)
          w_p[1 + d] -= Number(2.) * m_n * normal[d];
        if constexpr (System::has_strength)
          system.reflect_history(w_p, normal);
      }
    else if (type == BoundaryType::inflow)
      {
        const dealii::Function<dim> &function =
          *settings.boundaries.inflow_states.at(id);
        for (unsigned int v = 0; v < Number::size(); ++v)
          {
            dealii::Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = point[d][v];
            function.vector_value(x, boundary_value);
            for (unsigned int c = 0; c < n_components; ++c)
              w_p[c][v] = boundary_value[c];
          }
      }
    return w_p;
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::local_apply_boundary_face(
    const MatrixFreeType &,
    VectorType       &dst,
    const VectorType &src,
    const CellRange  &face_range) const
  {
    FaceEvaluation phi(matrix_free, true);
    for (unsigned int face = face_range.first; face < face_range.second; ++face)
      {
        phi.reinit(face);
        phi.gather_evaluate(src, dealii::EvaluationFlags::values);
        boundary_face_fluxes(
          phi,
          matrix_free.get_boundary_id(face),
          far_field_of_face[face - matrix_free.n_inner_face_batches()],
          matrix_free.n_active_entries_per_face_batch(face),
          [&](const unsigned int q, const StateTensor &f, const StateTensor &) {
            phi.submit_value(-f, q);
          });
        phi.integrate_scatter(dealii::EvaluationFlags::values, dst);
      }
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::local_apply_inverse_mass(
    const MatrixFreeType &,
    VectorType       &dst,
    const VectorType &src,
    const CellRange  &cell_range) const
  {
    MassEvaluation phi(matrix_free, 0, 1);
    dealii::MatrixFreeOperators::
      CellwiseInverseMassMatrix<dim, k, n_components, double, Number>
        inverse(phi);
    for (unsigned int cell = cell_range.first; cell < cell_range.second; ++cell)
      {
        phi.reinit(cell);
        phi.read_dof_values(src);
        apply_inverse_mass(phi, inverse, phi.begin_dof_values());
        phi.set_dof_values(dst);
      }
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::project(const dealii::Function<dim> &function,
                                      VectorType                  &dst) const
  {
    MassEvaluation phi(matrix_free, 0, 1);
    dealii::MatrixFreeOperators::
      CellwiseInverseMassMatrix<dim, k, n_components, double, Number>
                           inverse(phi);
    dealii::Vector<double> value(n_components);
    for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
      {
        phi.reinit(cell);
        for (unsigned int q = 0; q < phi.n_q_points; ++q)
          {
            const auto  point = phi.quadrature_point(q);
            StateTensor w;
            for (unsigned int v = 0; v < Number::size(); ++v)
              {
                dealii::Point<dim> x;
                for (unsigned int d = 0; d < dim; ++d)
                  x[d] = point[d][v];
                function.vector_value(x, value);
                for (unsigned int c = 0; c < n_components; ++c)
                  w[c][v] = value[c];
              }
            phi.submit_dof_value(w, q);
          }
        inverse.transform_from_q_points_to_basis(n_components,
                                                 phi.begin_dof_values(),
                                                 phi.begin_dof_values());
        phi.set_dof_values(dst);
      }
  }



  template <int dim, int k, typename System>
  double
  DGOperator<dim, k, System>::compute_time_step(
    const VectorType         &solution,
    const double              courant,
    AdmissibilityReport<dim> &report) const
  {
    using Points               = PositivityPoints<dim, k>;
    constexpr unsigned int n_p = Points::n_points;
    CellEvaluation         phi(matrix_free);
    double                 max_rate = 0.;
    report                          = AdmissibilityReport<dim>();
    // The point with the largest rate: (cell batch, lane, point), its c and
    // |u|.
    std::array<unsigned int, 3> fastest{{0, 0, 0}};
    double                      fastest_c[2] = {0., 0.};
    for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
      {
        phi.reinit(cell);
        phi.read_dof_values(solution);
        positivity_points.evaluate(n_components,
                                   phi.begin_dof_values(),
                                   point_values.data());
        // Velocity, then the closure for all points of the batch.
        const Number *values = point_values.data();
        const auto    state  = [values](const unsigned int q) {
          StateTensor w;
          for (unsigned int c = 0; c < n_components; ++c)
            w[c] = values[c * n_p + q];
          return w;
        };
        for (unsigned int q = 0; q < n_p; ++q)
          point_u[q] = physics::velocity<dim>(state(q));
        system.closure(n_p,
                       state,
                       point_thermo,
                       point_p.data(),
                       point_c.data());
        system.raise_to_wave_speed_bound(n_p,
                                         point_thermo,
                                         point_p.data(),
                                         point_c.data());
        system.admissible_points(n_p,
                                 state,
                                 point_thermo,
                                 point_admissible.data());

        // Inverse Jacobian of the (affine) cell; the rate per direction d is
        // |(J^{-1} u)_d| + c |row_d(J^{-1})|.
        phi.evaluate(dealii::EvaluationFlags::nothing);
        const auto inv_j = phi.inverse_jacobian(0);
        Number     row_norm[dim];
        for (unsigned int d = 0; d < dim; ++d)
          {
            row_norm[d] = Number();
            for (unsigned int j = 0; j < dim; ++j)
              row_norm[d] += inv_j[d][j] * inv_j[d][j];
            row_norm[d] = std::sqrt(row_norm[d]);
          }

        const unsigned int n_lanes =
          matrix_free.n_active_entries_per_cell_batch(cell);
        for (unsigned int q = 0; q < n_p; ++q)
          {
            Number rate = Number();
            for (unsigned int d = 0; d < dim; ++d)
              {
                Number u_ref = Number();
                for (unsigned int j = 0; j < dim; ++j)
                  u_ref += inv_j[d][j] * point_u[q][j];
                rate += std::abs(u_ref) + point_c[q] * row_norm[d];
              }
            for (unsigned int v = 0; v < n_lanes; ++v)
              {
                if (rate[v] > max_rate)
                  {
                    fastest      = {cell, v, q};
                    fastest_c[0] = point_c[q][v];
                    fastest_c[1] = point_u[q].norm()[v];
                  }
                max_rate = std::max(max_rate, rate[v]);
                const bool good =
                  point_admissible[q][v] == 1. && std::isfinite(rate[v]);
                if (!good && report.admissible)
                  {
                    const double density = point_thermo.rho[q][v];
                    const double energy  = point_thermo.e[q][v];
                    double       w[n_components];
                    for (unsigned int c = 0; c < n_components; ++c)
                      w[c] = values[c * n_p + q][v];
                    report.state.assign(w, w + n_components);
                    report.admissible      = false;
                    report.position        = point_location(cell, v, q);
                    report.density         = density;
                    report.internal_energy = energy;
                  }
              }
          }
      }
    // The global maximum and the rank that has it, which tells the others
    // where it is.
    const MPI_Comm comm = matrix_free.get_dof_handler().get_communicator();
    struct
    {
      double rate;
      int    rank;
    } local{max_rate,
            static_cast<int>(dealii::Utilities::MPI::this_mpi_process(comm))},
      global{0., 0};
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm);
    max_rate              = global.rate;
    double where[dim + 2] = {};
    if (local.rank == global.rank && matrix_free.n_cell_batches() > 0)
      {
        const dealii::Point<dim> x =
          point_location(fastest[0], fastest[1], fastest[2]);
        for (unsigned int d = 0; d < dim; ++d)
          where[d] = x[d];
        where[dim]     = fastest_c[0];
        where[dim + 1] = fastest_c[1];
      }
    MPI_Bcast(where, dim + 2, MPI_DOUBLE, global.rank, comm);
    for (unsigned int d = 0; d < dim; ++d)
      report.fastest_position[d] = where[d];
    report.fastest_sound_speed = where[dim];
    report.fastest_flow_speed  = where[dim + 1];
    // The stability limit C/(2k+1) and, with the positivity limiter, the
    // condition of Zhang & Shu (2010) on the smallest Gauss-Lobatto
    // weight (PositivityPoints).
    double factor = courant / (2. * fe_degree + 1.);
    if (settings.limiter.positivity)
      factor = std::min(factor, Points::smallest_lobatto_weight);
    const double dt = factor / max_rate;
    return std::isfinite(dt) ? dt : 0.;
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::relax(VectorType &solution) const
  {
    if constexpr (System::has_relaxation)
      {
        // At the k + 1 Gauss points, where the basis change is exact both
        // ways: values, the system's pointwise update, back to the basis.
        MassEvaluation phi(matrix_free, 0, 1);
        dealii::MatrixFreeOperators::
          CellwiseInverseMassMatrix<dim, k, n_components, double, Number>
            inverse(phi);
        for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
          {
            phi.reinit(cell);
            phi.read_dof_values(solution);
            phi.evaluate(dealii::EvaluationFlags::values);
            const unsigned int n_q = phi.n_q_points;
            for (unsigned int q = 0; q < n_q; ++q)
              values_m[q] = phi.get_value(q);
            // Lanes without a cell repeat the first one: no garbage in the
            // iterations.
            const unsigned int n_lanes =
              matrix_free.n_active_entries_per_cell_batch(cell);
            for (unsigned int q = 0; q < n_q; ++q)
              for (unsigned int c = 0; c < n_components; ++c)
                for (unsigned int v = n_lanes; v < Number::size(); ++v)
                  values_m[q][c][v] = values_m[q][c][0];
            Number energy_before = Number();
            for (unsigned int q = 0; q < n_q; ++q)
              energy_before +=
                values_m[q][State::energy] * phi.JxW(q) * body_weight(phi, q);
            system.relax(n_q, values_m.data());
            Number energy_after = Number();
            for (unsigned int q = 0; q < n_q; ++q)
              {
                energy_after +=
                  values_m[q][State::energy] * phi.JxW(q) * body_weight(phi, q);
                phi.submit_dof_value(values_m[q], q);
              }
            for (unsigned int v = 0; v < n_lanes; ++v)
              removed_energy += energy_before[v] - energy_after[v];
            inverse.transform_from_q_points_to_basis(n_components,
                                                     phi.begin_dof_values(),
                                                     phi.begin_dof_values());
            phi.set_dof_values(solution);
          }
      }
    else
      (void)solution;
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::weight_boundary_fluxes(const double weight) const
  {
    // r-z: the fluxes per radian, times 2 pi for the body.
    const double w = axisymmetric ? 2. * dealii::numbers::PI * weight : weight;
    for (unsigned int c = 0; c < rate_boundary_flux.size(); ++c)
      step_boundary_flux[c] += w * rate_boundary_flux[c];
  }



  template <int dim, int k, typename System>
  std::vector<double>
  DGOperator<dim, k, System>::take_boundary_fluxes() const
  {
    std::vector<double> total(step_boundary_flux.size());
    dealii::Utilities::MPI::sum(
      dealii::ArrayView<const double>(step_boundary_flux),
      matrix_free.get_dof_handler().get_communicator(),
      dealii::ArrayView<double>(total));
    std::fill(step_boundary_flux.begin(), step_boundary_flux.end(), 0.);
    return total;
  }



  template <int dim, int k, typename System>
  double
  DGOperator<dim, k, System>::take_removed_energy() const
  {
    // Only a system with a relaxation removes energy: no reduction per
    // stage for the others.
    if constexpr (!System::has_relaxation)
      return 0.;
    const double total = dealii::Utilities::MPI::sum(
      removed_energy,
      matrix_free.get_dof_handler().get_communicator());
    removed_energy = 0.;
    return total;
  }



  template <int dim, int k, typename System>
  dealii::Point<dim>
  DGOperator<dim, k, System>::point_location(const unsigned int cell,
                                             const unsigned int lane,
                                             const unsigned int point) const
  {
    // The unit-cell coordinates of the point, then the cell's mapping.
    using Points = PositivityPoints<dim, k>;
    const dealii::FE_DGQ<1>        fe(k);
    const dealii::QGauss<1>        gauss(Points::n_gauss_1d);
    const dealii::QGaussLobatto<1> lobatto(Points::n_lobatto_1d);
    std::array<const dealii::Quadrature<1> *, dim> rule;
    dealii::Quadrature<1> nodes(fe.get_unit_support_points());
    unsigned int          index = point;
    if (index < Points::n_nodes)
      rule.fill(&nodes);
    else if ((index -= Points::n_nodes) < Points::n_gauss)
      rule.fill(&gauss);
    else
      {
        index -= Points::n_gauss;
        rule.fill(&gauss);
        rule[index / Points::n_mixed] = &lobatto;
        index %= Points::n_mixed;
      }
    dealii::Point<dim> unit;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const unsigned int n = rule[d]->size();
        unit[d]              = rule[d]->point(index % n)[0];
        index /= n;
      }
    const auto cell_iterator = matrix_free.get_cell_iterator(cell, lane);
    return matrix_free.get_mapping_info()
      .mapping_collection->
      operator[](0)
      .transform_unit_to_real_cell(cell_iterator, unit);
  }



  template <int dim, int k, typename System>
  SolutionIntegrals<dim>
  DGOperator<dim, k, System>::compute_integrals(
    const VectorType &solution) const
  {
    CellEvaluation phi(matrix_free);
    double         sums[n_components] = {};
    // Kinetic and stored elastic energy, then per material its compacted
    // and damaged volume.
    constexpr unsigned int n_damage = []() {
      if constexpr (System::has_strength)
        return 2u * System::n_materials;
      else
        return 0u;
    }();
    double energies[2 + n_damage] = {};
    double min_rho                = std::numeric_limits<double>::max(),
           max_rho                = -std::numeric_limits<double>::max(),
           min_p                  = std::numeric_limits<double>::max(),
           max_p                  = -std::numeric_limits<double>::max();
    for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
      {
        phi.reinit(cell);
        phi.gather_evaluate(solution, dealii::EvaluationFlags::values);
        const unsigned int n_q = phi.n_q_points;
        for (unsigned int q = 0; q < n_q; ++q)
          values_m[q] = phi.get_value(q);
        system.closure(n_q, values_of(phi), thermo_m, p_m.data(), c_m.data());
        const unsigned int n_lanes =
          matrix_free.n_active_entries_per_cell_batch(cell);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const Number jxw     = phi.JxW(q) * body_weight(phi, q);
            Number       kinetic = Number(), stored = Number();
            for (unsigned int d = 0; d < dim; ++d)
              kinetic += values_m[q][State::first_momentum + d] *
                         values_m[q][State::first_momentum + d];
            kinetic = Number(0.5) * kinetic / values_m[q][State::density];
            std::array<Number, n_damage> damage{};
            if constexpr (System::has_strength)
              {
                stored = system.stored_energy(values_m[q]);
                system.damage_fractions(values_m[q], damage.data());
              }
            for (unsigned int v = 0; v < n_lanes; ++v)
              {
                energies[0] += kinetic[v] * jxw[v];
                energies[1] += stored[v] * jxw[v];
                for (unsigned int i = 0; i < n_damage; ++i)
                  energies[2 + i] += damage[i][v] * jxw[v];
                for (unsigned int c = 0; c < n_components; ++c)
                  sums[c] += values_m[q][c][v] * jxw[v];
                min_rho = std::min(min_rho, values_m[q][0][v]);
                max_rho = std::max(max_rho, values_m[q][0][v]);
                min_p   = std::min(min_p, p_m[q][v]);
                max_p   = std::max(max_p, p_m[q][v]);
              }
          }
      }
    const MPI_Comm comm = matrix_free.get_dof_handler().get_communicator();
    dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums,
                                                                n_components),
                                comm,
                                dealii::ArrayView<double>(sums, n_components));
    dealii::Utilities::MPI::sum(
      dealii::ArrayView<const double>(energies, 2 + n_damage),
      comm,
      dealii::ArrayView<double>(energies, 2 + n_damage));
    SolutionIntegrals<dim> result;
    result.kinetic_energy = energies[0];
    result.stored_energy  = energies[1];
    if constexpr (System::has_strength)
      {
        result.compacted_volume.assign(energies + 2,
                                       energies + 2 + System::n_materials);
        result.damaged_volume.assign(energies + 2 + System::n_materials,
                                     energies + 2 + n_damage);
      }
    result.mass = sums[State::density];
    for (unsigned int d = 0; d < dim; ++d)
      result.momentum[d] = sums[State::first_momentum + d];
    result.energy = sums[State::energy];
    result.component_integrals.assign(sums, sums + n_components);
    result.min_density  = dealii::Utilities::MPI::min(min_rho, comm);
    result.max_density  = dealii::Utilities::MPI::max(max_rho, comm);
    result.min_pressure = dealii::Utilities::MPI::min(min_p, comm);
    result.max_pressure = dealii::Utilities::MPI::max(max_p, comm);
    return result;
  }


  template <int dim, int k>
  std::unique_ptr<DGOperatorBase<dim>>
  make_dg_operator(const OperatorSettings<dim> &settings)
  {
    return std::make_unique<DGOperator<dim, k>>(settings,
                                                physics::EulerSystem<dim>(
                                                  settings.eos));
  }


  template <int dim, int k, int n_materials>
  std::unique_ptr<DGOperatorBase<dim>>
  make_multimaterial_operator(const OperatorSettings<dim> &settings)
  {
    return std::make_unique<
      DGOperator<dim, k, physics::MultiMaterialSystem<dim, n_materials>>>(
      settings,
      physics::MultiMaterialSystem<dim, n_materials>(settings.materials));
  }


  template <int dim, int k, int n_materials>
  std::unique_ptr<DGOperatorBase<dim>>
  make_solid_operator(const OperatorSettings<dim> &settings)
  {
    using System = physics::MultiMaterialSystem<dim, n_materials, true>;
    return std::make_unique<DGOperator<dim, k, System>>(settings,
                                                        System(
                                                          settings.materials));
  }
} // namespace regolith::dg
