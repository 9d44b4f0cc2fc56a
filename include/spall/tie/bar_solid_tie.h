#pragma once

#include <deal.II/base/types.h>

#include <spall/base/scene_contents.h>
#include <spall/base/vec3.h>
#include <spall/time/part.h>

#include <cstdint>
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

namespace spall::bars
{
  class BarPart;
}

namespace spall::fem
{
  class SolidPart;
}

namespace spall::tie
{
  /**
   * Subsections `Tie [N]`: bar nodes welded to the FE solid (an end plate, an anchor
   * block). A tied node is a point of the solid: its velocity is the solid's
   * interpolated at it, v(p) = sum_k N_k(p) v_k, and with `Rotations = tied` its angular
   * velocity is the solid's local rotation, w(p) = ½ curl v = ½ sum_k grad N_k × v_k. The
   * forces on the node (its elements', the bond's) go to the solid by the transposed
   * map, f_k = N_k F + ½ (M × grad N_k) (the same virtual power, so the tie does no
   * work), and its mass joins the solid's lumped mass, N_k m at each node of its cell.
   * A node on a face, an edge or a vertex takes the mean over the cells around it.
   * The constraint is exact: no penalty stiffness, nothing added to the critical step
   * (the node gains mass). A tied rotation drops the node's small rotational inertia.
   *
   * Under MPI every rank holds the whole bar network and its share of the solid: each
   * rank passes the forces to the dofs it owns, and sums its dofs' share of each tied
   * node's velocity; one reduction per step carries the forces, one the velocities.
   */
  class BarSolidTie : public time::Interaction
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    /** Reads every `Tie` subsection of the scene and locates its nodes in the solid. Collective. */
    BarSolidTie (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
                 fem::SolidPart &solid, bars::BarPart &bars, const std::string &scene_file);

    std::string name () const override { return "tie"; }
    double critical_time_step () const override { return 1e300; }
    void add_forces (double time, double dt_increment) override;
    void constrain_velocities () override;
    void add_energies (time::EnergyLedger &) const override {}
    void add_summary (io::JsonObject &summary) const override;
    void describe (std::ostream &out) const override;
    void save_state (io::ArchiveWriter &) const override {}
    void load_state (io::ArchiveReader &) override {}

    std::size_t n_tied_nodes () const { return nodes.size (); }
    /** The total force the bars put on the solid at the last step (every rank). */
    const base::Vec3 &force_on_solid () const { return total_force; }

  private:
    /** One shape function of a tied node's cell at the node, for a dof this rank owns. */
    struct Weight
    {
      std::uint32_t tied_index;
      unsigned int component;
      dealii::types::global_dof_index dof;
      double value;
      base::Vec3 gradient;
    };
    /**
     * Finds the cell of the solid that holds @p x, keeps its shape functions at @p x for
     * this rank's dofs and hands them their share of @p node_mass. Collective.
     */
    void locate (const base::Vec3 &x, double node_mass, std::uint32_t tied_index, const std::string &where);

    fem::SolidPart &solid;
    bars::BarPart &bars;
    std::vector<std::uint32_t> nodes;
    std::vector<std::uint8_t> rotations;
    std::vector<Weight> weights;
    std::size_t n_ties = 0;
    /** Six numbers per tied node: force and moment, then velocity and angular velocity (reused). */
    std::vector<double> buffer;
    base::Vec3 total_force;
  };
} // namespace spall::tie
