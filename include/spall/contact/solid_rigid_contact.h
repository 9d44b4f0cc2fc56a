#pragma once

#include <spall/base/vec3.h>
#include <spall/contact/contact_accounts.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/dem/frictional_contact.h>
#include <spall/time/interaction.h>

#include <array>
#include <string>
#include <vector>

namespace spall::fem
{
  class SolidPart;
}

namespace spall::rigid
{
  class RigidBodies;
}

namespace spall::contact
{
  /**
   * The contacts of the FE solid's nodes with rigid bodies (`Contact` subsections that
   * name `Solid` and a `Rigid body`): node to surface, the body's surface being exact
   * (rigid::BodyShape). A node at x = X + u inside the body by δ is pushed out along the
   * surface normal by k δ, with Coulomb friction μ on the slip of the node against the
   * body's surface point (dem::surface_contact_force, K_S = k); the force goes, reversed,
   * to the body at the surface point, in exact sums (action equals reaction).
   *
   * The stiffness is bounded by the stable step, not by the materials (SHELLS.md B3,
   * LS-DYNA's soft constraint): k = κ m ω_e² with m the node's lumped mass, ω_e = 2 /
   * dt_e the solid's largest element frequency and κ = 0.2 × `Stiffness factor`, so
   * that a node in contact vibrates at most at sqrt(1 + κ (1 + m/M)) ω_e; that bounds the
   * contact's critical step, dt_e / sqrt(1 + κ (1 + m_max/M)), which the run's time step
   * line shows. Every owned node is checked against the body's bounding sphere each
   * step; the friction forces are kept per node and follow a repartition by the nodes'
   * reference positions.
   */
  class SolidRigidContact : public time::Interaction
  {
  public:
    SolidRigidContact (const std::vector<ContactSettings> &pairs, const std::vector<std::size_t> &body_of_pair,
                       fem::SolidPart &solid, rigid::RigidBodies &bodies);

    std::string name () const override { return "contact"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    void prepare (const time::StepTime &step) override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** κ at `Stiffness factor` = 1: the contact at a fifth of the stiffest element's spring. */
    static constexpr double reference_share = 0.2;

  private:
    /** An owned node: its reference position and its three dofs (local indices). */
    struct Node
    {
      base::Vec3 position;
      std::array<unsigned int, 3> dofs;
    };
    struct Pair
    {
      std::string name;
      std::size_t body = 0;
      dem::FrictionalContactLaw friction;
      /** κ. */
      double stiffness_factor = reference_share;
      /** The friction force at each node (by index in `nodes`), 0 where there is no contact. */
      std::vector<base::Vec3> shear;
      ContactAccounts accounts;
    };
    /** The owned nodes, and each pair's friction forces carried over by position. Collective. */
    void index_nodes ();
    void add_pair_forces (Pair &pair, const time::StepTime &step);

    fem::SolidPart &solid;
    rigid::RigidBodies &bodies;
    std::vector<Pair> pairs;
    std::vector<Node> nodes;
    /** ω_e² of the solid. */
    double omega_squared = 0.;
    std::size_t seen_layout = 0;
  };
} // namespace spall::contact
