#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>

#include <spall/base/scene_contents.h>
#include <spall/fem/solid_loads.h>
#include <spall/fem/elastic_material.h>
#include <spall/fem/elasticity_operator.h>
#include <spall/fem/solid_probe.h>
#include <spall/time/part.h>

#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::io
{
  class PvdRecord;
}

namespace spall::fem
{
  /**
   * The finite-element solid (subsection `Solid`, MODEL §5): small-strain isotropic
   * linear elasticity on the host mesh with vector FE_Q(1) or FE_Q(2), lumped mass
   * (Gauss-Lobatto quadrature on the element nodes, so the mass matrix is diagonal),
   * internal forces by the matrix-free ElasticityOperator, distributed vectors. Its
   * critical step is the smallest over the elements of 2 / omega_e, omega_e the largest
   * frequency of the element with its lumped mass: an upper bound of the assembly's
   * (Irons' theorem), which the integrator's power iteration can check. Loads: imposed
   * velocities, point and surface loads on node and face regions; optional Rayleigh
   * damping.
   *
   * It covers every cell of the host mesh; sharing the mesh with the DEM zone comes
   * with the DEM–FE coupling.
   */
  class SolidPart : public time::Part
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    SolidPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
               const std::string &scene_file);
    ~SolidPart () override;

    std::string name () const override { return "solid"; }
    double critical_time_step () const override { return element_time_step; }
    void predict_positions (double dt) override;
    void zero_forces () override;
    void add_internal_forces (double time, double dt_increment) override;
    void add_external_forces (double time, double dt_work) override;
    void update_velocities (double time_mid, double dt) override;
    void start_half_step (double dt) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    std::size_t n_dofs () const override;
    void apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;
    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void describe (std::ostream &out) const override;
    double link_updates_per_step () const override { return static_cast<double> (dof_handler.n_dofs ()); }

    time::FastestPoint fastest_point () const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    const dealii::DoFHandler<3> &dofs () const { return dof_handler; }
    const Vector &displacement () const { return u; }
    const Vector &velocity () const { return v; }
    const ElasticityOperator &stiffness () const { return elasticity; }
    const dealii::FESystem<3> &finite_element () const { return *fe; }

    /**
     * A tie's share of another part's mass and forces, at a dof this rank owns: @p m
     * joins the lumped mass (set-up), @p f the force (between the interactions' forces
     * and the velocity update, so that reactions of imposed dofs include it).
     */
    void add_tied_mass (dealii::types::global_dof_index dof, double m);
    void add_tied_force (dealii::types::global_dof_index dof, double f) { force[dof] += f; }

  private:
    /** Reads the imposed velocities, point and surface loads and probes under `Solid`. */
    void read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                const std::string &scene_file);
    void compute_lumped_mass ();
    void set_initial_velocity (const base::Vec3 &velocity);
    /** The nodal forces of @p load at g = 1, on this rank's faces. */
    void integrate_surface_load (SolidSurfaceLoad &load, const std::string &where) const;
    double compute_element_time_step () const;
    /** Velocity of dof @p k of imposed group @p g at @p time. */
    double imposed_velocity (std::size_t g, std::size_t k, double time) const;

    const mesh::HostMesh *host;
    ElasticMaterial material;
    unsigned int degree = 1;
    std::unique_ptr<dealii::FESystem<3>> fe;
    dealii::DoFHandler<3> dof_handler;
    ElasticityOperator elasticity;
    /** Displacement (with ghosts), half-step velocity, force, lumped mass and its inverse (0 where imposed). */
    Vector u, v, force, internal, mass, inverse_mass;
    std::vector<SolidImposedVelocity> imposed;
    std::vector<SolidPointLoad> point_loads;
    std::vector<SolidSurfaceLoad> surface_loads;
    std::vector<SolidProbe> probes;
    /** Rayleigh damping C = alpha M + beta K, its force (allocated only when on) and the energy it took (this rank). */
    double rayleigh_alpha = 0., rayleigh_beta = 0., damped = 0.;
    Vector damping_force;
    double element_time_step = 0., kinetic = 0.;
    std::unique_ptr<io::PvdRecord> pvd;
  };
} // namespace spall::fem
