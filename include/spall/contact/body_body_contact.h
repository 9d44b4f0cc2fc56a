#pragma once

#include <spall/base/vec3.h>
#include <spall/contact/contact_accounts.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/dem/frictional_contact.h>
#include <spall/time/interaction.h>

#include <array>
#include <string>
#include <vector>

namespace spall::rigid
{
  class RigidBodies;
}

namespace spall::contact
{
  using base::Vec3;

  /**
   * The contacts between two rigid bodies (`Contact` subsections that name two `Rigid
   * body` subsections), one of them a sphere: Hertz's law between the sphere (radius
   * R_1) and the other's exact surface (rigid::BodyShape), F = 4/3 E* sqrt(R* δ) δ along
   * the other's normal, δ the sphere's overlap with it, R* = R_1 R_2 / (R_1 + R_2) for two
   * spheres and R_1 otherwise (the other's curvature left out), 1/E* = (1 − ν_1²)/E_1 +
   * (1 − ν_2²)/E_2 from the bodies' `Young's modulus` and `Poisson's ratio`; Coulomb
   * friction μ on the slip at the contact point with Mindlin's tangential stiffness ratio
   * 2 (1 − ν)/(2 − ν) (ν the mean). The elastic energy is Hertz's 2/5 F δ.
   *
   * Critical step: 2 / ω with ω² = k (Σ 1/m + r²/J_min) over the free bodies, k = 2 E*
   * sqrt(R* δ_ref) the Hertz stiffness at δ_ref = 0.2 R* (steel spheres at 250 m/s reach
   * 0.2 R, 10 m/s 0.015 R: the step varies as δ^(-1/4)), r the sphere's radius or the
   * other's bounding radius; the history's penetration shows the overlap reached.
   * Every rank computes the contacts (every rank holds every body), rank 0 alone puts
   * the forces into the bodies' exact sums and books the energies.
   */
  class BodyBodyContact : public time::Interaction
  {
  public:
    /** @p bodies_of_pair: the two bodies of each pair by index, the sphere first. */
    BodyBodyContact (const std::vector<ContactSettings> &pairs,
                     const std::vector<std::array<std::size_t, 2>> &bodies_of_pair, rigid::RigidBodies &bodies);

    std::string name () const override { return "contact"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** The overlap, over R*, at which the critical step takes the Hertz stiffness. */
    static constexpr double reference_overlap = 0.2;

  private:
    struct Pair
    {
      std::string name;
      /** The sphere, the other. */
      std::size_t sphere = 0, other = 0;
      double effective_modulus = 0., effective_radius = 0.;
      dem::FrictionalContactLaw friction;
      /** The friction force at the last step (0 without contact). */
      Vec3 shear;
      ContactAccounts accounts;
    };
    void add_pair_forces (Pair &pair, const time::StepTime &step);

    rigid::RigidBodies &bodies;
    std::vector<Pair> pairs;
    bool root = false;
  };
} // namespace spall::contact
