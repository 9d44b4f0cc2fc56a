#pragma once

#include <spall/base/scene_contents.h>
#include <spall/base/vec3.h>
#include <spall/time/field_part.h>
#include <spall/time/interaction.h>
#include <spall/time/point_part.h>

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

namespace spall::tie
{
  /**
   * Subsections `Tie [N]`: bar nodes welded to the FE solid (an end plate, an anchor
   * block). A tied node is a point of the solid: its velocity is the solid's
   * interpolated at it, v(p) = sum_k N_k(p) v_k, and with `Rotations = tied` its angular
   * velocity is the solid's local rotation, w(p) = ½ curl v = ½ sum_k grad N_k × v_k. The
   * forces on the node (its elements', its loads', the bond's) go to the solid by the
   * transposed map, f_k = N_k F + ½ (M × grad N_k) (the same virtual power, so the tie
   * does no work), and its mass joins the solid's lumped mass, N_k m at each node of its
   * cell. A node on a face, an edge or a vertex takes the mean over the cells around it.
   * The constraint is exact: no penalty stiffness, nothing added to the critical step
   * (the node gains mass). A tied rotation drops the node's small rotational inertia.
   *
   * It works on the views only: the points of any part (the bar network's nodes,
   * time::PointPart, with whole arrays on every rank) and the dofs and located shape functions
   * of any FE part (time::FieldPart). In the step it carries the nodes' total forces
   * (carry_forces, once every part's are complete) into the solid's force, so that the
   * solid moves and its imposed dofs react as if the nodes were its own, and sets the
   * nodes' velocities from the solid's once its own are final (constrain_velocities).
   * Under MPI the owners of the tied nodes hand their forces to every rank (a gather of
   * the tied nodes only), each rank passes them to the dofs it owns and sums its dofs'
   * share of each node's velocity, exactly (base::ExactSum): one reduction per step over
   * the tied nodes, and the same velocities for any number of ranks. When the solid is repartitioned
   * (its layout() changes) the nodes are located anew.
   */
  class BarSolidTie : public time::Interaction
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    /** Reads every `Tie` subsection of the scene and locates its nodes in the solid. Collective. */
    BarSolidTie (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
                 time::FieldPart &solid, time::PointPart &nodes, const std::string &scene_file);

    std::string name () const override { return "tie"; }
    void describe (std::ostream &out) const override;
    void prepare (const time::StepTime &step) override;
    void carry_forces (const time::StepTime &step) override;
    void constrain_velocities (const time::StepTime &step) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;

    std::size_t n_tied_nodes () const { return tied.size (); }
    /** The total force the nodes put on the solid at the last step (every rank). */
    const base::Vec3 &force_on_solid () const { return total_force; }

  private:
    /** The tied nodes' shape functions in the solid, and their masses added to it. Collective. */
    void locate ();
    /** Each tied node's force and moment, from its owner. Collective. */
    void gather_node_forces ();

    time::FieldPart &solid;
    time::PointPart &nodes;
    /** The tied points (indices in the view), whether their rotation is tied, where each was asked for. */
    std::vector<std::uint32_t> tied;
    std::vector<std::uint8_t> rotations;
    std::vector<std::string> asked_in;
    std::vector<time::PointShape> shapes;
    /** The solid's layout() the shapes were located for. */
    std::size_t located_layout = 0;
    std::size_t n_ties = 0;
    /**
     * This rank's share of each tied node's velocity and of its spin, exact sums; then
     * both, velocities first, summed over the ranks in one reduction (reused).
     */
    std::vector<base::ExactVec3> velocity, spin, motion;
    /** A tied node's force and moment (its index in `tied`), as its owner has them. */
    struct TiedForce
    {
      std::uint32_t tied = 0;
      base::Vec3 force, moment;
    };
    std::vector<TiedForce> node_force;
    base::Vec3 total_force;
  };
} // namespace spall::tie
