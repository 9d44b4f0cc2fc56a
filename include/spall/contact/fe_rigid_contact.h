#pragma once

#include <spall/base/vec3.h>
#include <spall/contact/contact_accounts.h>
#include <spall/contact/contact_surface.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/dem/frictional_contact.h>
#include <spall/time/interaction.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace spall::rigid
{
  class RigidBodies;
}

namespace spall::contact
{
  /**
   * The contacts of an FE part's nodes with rigid bodies (`Contact` subsections that
   * name `Solid` or `Shell` and a `Rigid body`): node to surface, the body's surface
   * being exact (rigid::BodyShape). A node at x = X + u closer to the body's surface
   * than half its thickness h (0 on a solid, ContactNode) by δ, that is inside the body
   * by δ − h, is pushed out along the surface normal by k δ, with Coulomb friction μ on the slip of the node against the
   * body's surface point (dem::surface_contact_force, K_S = k); the force goes, reversed,
   * to the body at the surface point, in exact sums (action equals reaction).
   *
   * The stiffness is bounded by the stable step, not by the materials (SHELLS.md B3,
   * LS-DYNA's soft constraint): k = κ m ω_e² with m the node's lumped mass, ω_e = 2 /
   * dt_e the solid's largest element frequency and κ = 0.2 × `Stiffness factor`, so
   * that a node in contact vibrates at most at sqrt(1 + κ (1 + m/M)) ω_e; that bounds the
   * contact's critical step, dt_e / sqrt(1 + κ (1 + m_max/M)), which the run's time step
   * line shows. Every owned node is checked against the body's bounding sphere each
   * step (grown by h); the friction forces are kept per node and follow a repartition by the nodes'
   * reference positions.
   */
  class FeRigidContact : public time::Interaction
  {
  public:
    FeRigidContact (const std::vector<ContactSettings> &pairs, const std::vector<std::size_t> &body_of_pair,
                    std::unique_ptr<ContactSurface> surface, rigid::RigidBodies &bodies);

    std::string name () const override { return "contact"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    double current_critical_time_step () const override;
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
    /** The critical step with the part's element frequency ω² = @p omega_now_squared (the springs' k stay). */
    double step_at (double omega_now_squared) const;
    void add_pair_forces (Pair &pair, const time::StepTime &step);

    std::unique_ptr<ContactSurface> surface;
    /** "Solid" or "Shell". */
    std::string part_name;
    rigid::RigidBodies &bodies;
    std::vector<Pair> pairs;
    std::vector<ContactNode> nodes;
    /** ω_e² of the part. */
    double omega_squared = 0.;
    std::size_t seen_layout = 0;
  };
} // namespace spall::contact
