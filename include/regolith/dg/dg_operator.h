// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <regolith/base/number_types.h>
#include <regolith/dg/boundary_descriptor.h>
#include <regolith/dg/limiter_settings.h>
#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/multimaterial_layout.h>
#include <regolith/physics/numerical_flux.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace regolith::dg
{
  using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

  /// Integrals and extrema of the solution, reduced over all ranks.
  template <int dim>
  struct SolutionIntegrals
  {
    double                mass = 0.;
    std::array<double, 3> momentum{{0., 0., 0.}};
    double                energy      = 0.;
    double                min_density = 0., max_density = 0.;
    double                min_pressure = 0., max_pressure = 0.;
    /// The energy balance: energy = kinetic + internal + stored elastic
    /// (the last 0 without strength; internal = energy - the other two).
    double kinetic_energy = 0., stored_energy = 0.;
    /// The integral of every solution component (multi-material: partial
    /// densities give each material's mass, volume fractions its volume).
    std::vector<double> component_integrals;
    /// With strength, per material: its volume compacted by more than 0.01
    /// in porosity (phi0 - phi > 0.01) and damaged (breakage B > 0.1).
    std::vector<double> compacted_volume, damaged_volume;
  };

  /// First inadmissible quadrature-point state found, if any.
  template <int dim>
  struct AdmissibilityReport
  {
    bool               admissible = true;
    dealii::Point<dim> position;
    double             density = 0., internal_energy = 0.;
    /// All components of the state there.
    std::vector<double> state;
    /// The point that set the time step (all ranks): where, and its sound
    /// speed (as raised for the step) and flow speed.
    dealii::Point<dim> fastest_position;
    double             fastest_sound_speed = 0., fastest_flow_speed = 0.;
  };

  /// What the operator needs beyond the mesh: EOS, flux, boundaries.
  template <int dim>
  struct OperatorSettings
  {
    /// The material of the single-material (Euler) system.
    std::shared_ptr<const eos::EquationOfState> eos;
    /// If not empty: the multi-material system of these materials
    /// (physics::MultiMaterialSystem) instead of the Euler system.
    physics::MaterialList   materials;
    physics::NumericalFlux  flux = physics::NumericalFlux::hllc;
    BoundaryDescriptor<dim> boundaries;
    LimiterSettings         limiter;
    /// Use cell-centric stages (apply_cell_centric_stage()) where the mesh
    /// allows them: 2D and 3D meshes without hanging faces.
    bool cell_centric_stages = false;
    /// 2D r-z (Geometry/Coordinate system = axisymmetric): x is the radius
    /// r; the equations are multiplied by r, the hoop terms added, and
    /// integrals (statistics, boundary fluxes) are over the body of
    /// revolution (2 pi r).
    bool axisymmetric = false;
  };


  /**
   * The semi-discrete DG operator of the Euler equations,
   * \f$ \frac{d w_h}{dt} = M^{-1} R(t, w_h) \f$, on FE_DGQ(k) with
   * MatrixFree, seen by the time integrator and the driver through this
   * degree-independent interface. Each degree is its own instantiation of
   * DGOperator (dg_operator.templates.h); create_dg_operator() picks it.
   */
  template <int dim>
  class DGOperatorBase
  {
  public:
    using MatrixFreeType = dealii::MatrixFree<dim, double, VectorizedNumber>;

    virtual ~DGOperatorBase() = default;

    /// Sets up MatrixFree on a DG DoFHandler (dim + 2 components).
    virtual void
    reinit(const dealii::Mapping<dim>    &mapping,
           const dealii::DoFHandler<dim> &dof_handler) = 0;

    virtual void
    initialize_vector(VectorType &vector) const = 0;

    /// Components of the solution: dim + 2 for one material, more for a
    /// system that carries quantities with the material.
    virtual unsigned int
    n_solution_components() const = 0;

    /// Names of the solution components (for output and checkpoints).
    virtual std::vector<std::string>
    component_names() const = 0;

    /// dst = M^{-1} R(time, src).
    virtual void
    apply(double time, const VectorType &src, VectorType &dst) const = 0;

    /**
     * One stage of a two-register low-storage Runge–Kutta scheme
     * (Kennedy et al. 2000) with k = M^{-1} R(time, input):
     * solution += b_dt k and, if @p update_next, next = solution + a_dt k
     * (solution before its update). The inverse mass matrix and both vector
     * updates run in one pass over the cells, each batch of DoFs while it
     * is in cache. @p rate is work space (holds R). @p input may be the
     * same vector as @p next or @p solution: it is only read before they
     * are written.
     */
    virtual void
    apply_low_storage_stage(double            time,
                            double            a_dt,
                            double            b_dt,
                            bool              update_next,
                            const VectorType &input,
                            VectorType       &rate,
                            VectorType       &solution,
                            VectorType       &next) const = 0;

    /**
     * True if apply_cell_centric_stage() may be called: requested in the
     * settings and the mesh of the last reinit() has no hanging faces.
     */
    virtual bool
    has_cell_centric_stages() const = 0;

    /**
     * The same low-storage stage as apply_low_storage_stage(), but in one
     * loop over the cells: each cell computes its own face integrals (each
     * interior face twice, once from each side), applies the inverse mass
     * matrix and updates its DoFs, so the rate vector and the extra passes
     * over memory disappear (Kronbichler & Kormann 2019, "element-centric
     * loops"; deal.II step-76). Because neighbours read @p input while the
     * cell writes, @p input must not be @p next or @p solution. In the
     * first stage the stage's initial solution w is taken from @p input
     * (the content of @p solution is overwritten); later stages update
     * @p solution in place. With @p last_stage, @p next is not written.
     */
    virtual void
    apply_cell_centric_stage(double            time,
                             double            a_dt,
                             double            b_dt,
                             bool              first_stage,
                             bool              last_stage,
                             const VectorType &input,
                             VectorType       &next,
                             VectorType       &solution) const = 0;

    /// L2 projection of a conserved-state function onto the DG space.
    virtual void
    project(const dealii::Function<dim> &conserved_state,
            VectorType                  &dst) const = 0;

    /**
     * Largest stable step for the given Courant number,
     * \f$\Delta t = C / ((2k+1) \max_q \sum_d (|u_d| + c)/h_d)\f$
     * (the per-direction rate is measured with the inverse Jacobian), and a
     * check of every quadrature-point state.
     */
    virtual double
    compute_time_step(const VectorType         &solution,
                      double                    courant,
                      AdmissibilityReport<dim> &report) const = 0;

    virtual SolutionIntegrals<dim>
    compute_integrals(const VectorType &solution) const = 0;

    /**
     * Shock-capturing blend and positivity limiter (LimiterSettings), in
     * place; each cell's mean is unchanged. Does nothing if both are off.
     */
    virtual void
    limit(VectorType &solution) const = 0;

    /**
     * The system's pointwise irreversible update (multi-material: pressure
     * relaxation, doc/multimaterial.md) at the k + 1 Gauss points of every
     * cell, projected back exactly; nothing for the Euler system. Called
     * before limit() after every stage.
     */
    virtual void
    relax(VectorType &solution) const = 0;

    /// Blending factor alpha per active cell from the last limit().
    virtual const dealii::Vector<float> &
    blending_factors() const = 0;

    /// Cell means whose trace materials limit() repaired since the last
    /// call (summed over the ranks), then reset to zero; 0 for systems
    /// without traces.
    virtual unsigned long
    take_repaired_means() const = 0;

    /// Total energy (J, per metre in 2D) that relax() removed since the
    /// last call (energy ceilings of the multi-material system, summed over
    /// the ranks), then reset to zero.
    virtual double
    take_removed_energy() const = 0;

    /**
     * Adds @p weight times the boundary integral of the numerical flux out
     * of the domain, per component, of the last rate evaluation (apply(),
     * apply_low_storage_stage(), apply_cell_centric_stage()) to this
     * step's total. The time integrator calls it with each stage's share
     * of the step (b_i dt), so that the total is exactly what the step
     * moved through the boundary: cell means change only through faces.
     */
    virtual void
    weight_boundary_fluxes(double weight) const = 0;

    /// The weighted boundary fluxes since the last call, summed over the
    /// ranks; then reset to zero. First one per solution component over the
    /// whole boundary, then the same per boundary id of boundary_ids(), where
    /// an outflow (far-field) boundary's momentum flux is taken less the far
    /// field's pressure force, so that it is the impulse the disturbance
    /// carried out (the whole boundary's far-field forces cancel, there they
    /// do not).
    virtual std::vector<double>
    take_boundary_fluxes() const = 0;

    /// The boundary ids of the mesh, in the order of take_boundary_fluxes().
    virtual const std::vector<dealii::types::boundary_id> &
    boundary_ids() const = 0;

    virtual const MatrixFreeType &
    get_matrix_free() const = 0;

    virtual unsigned int
    degree() const = 0;
  };


  /// Builds the operator of one compiled degree (dg_operator_<dim>d_p<k>.cc).
  template <int dim, int degree>
  std::unique_ptr<DGOperatorBase<dim>>
  make_dg_operator(const OperatorSettings<dim> &settings);

  /// Builds the multi-material operator of one compiled dimension, degree
  /// and number of materials (multimaterial_operator_<dim>d_p<k>_m<n>.cc).
  template <int dim, int degree, int n_materials>
  std::unique_ptr<DGOperatorBase<dim>>
  make_multimaterial_operator(const OperatorSettings<dim> &settings);

  /// The same for the multi-material system with strength (solids), for
  /// the combinations of CMakeLists.txt's REGOLITH_SOLID_SYSTEMS
  /// (solid_operator_<dim>d_p<k>_m<n>.cc).
  template <int dim, int degree, int n_materials>
  std::unique_ptr<DGOperatorBase<dim>>
  make_solid_operator(const OperatorSettings<dim> &settings);

  /// Builds the operator of a degree chosen at run time,
  /// 0..REGOLITH_MAX_DEGREE, for the system the settings name: Euler or,
  /// with settings.materials, the multi-material system (degrees
  /// 1..REGOLITH_MAX_MULTIMATERIAL_DEGREE, 1D and 2D).
  template <int dim>
  std::unique_ptr<DGOperatorBase<dim>>
  create_dg_operator(unsigned int                 degree,
                     const OperatorSettings<dim> &settings);
} // namespace regolith::dg
