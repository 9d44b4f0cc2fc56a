#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/scene_contents.h>
#include <spall/contact/contact_accounts.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/surface_contact.h>
#include <spall/time/interaction.h>
#include <spall/time/point_part.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::rigid
{
  class RigidBodies;
}

namespace spall::contact
{
  /** What a `Contact` subsection says: the two parts that touch, and the law between them. */
  struct ContactSettings
  {
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    /** Reads every `Contact` subsection of the scene, in file order. */
    static std::vector<ContactSettings> parse_all (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                                   const std::string &scene_file);

    /** Its subsection ("Contact 2") and where it is, for messages. */
    std::string name, where;
    /** The subsections of the two parts, as written: "DEM", "Rigid body 2". */
    std::string first, second;
    double friction_coefficient = 0.45;
    double stiffness_factor = 1.;
  };

  /**
   * The contacts of the DEs with rigid bodies (one per `Contact` subsection that names
   * `DEM` and a `Rigid body`): the law of a DE on a wall (dem::surface_contact_force),
   * the normal spring k δ with k the stiffness of a link of the DE to its mirror image
   * (MicroMacro with D0 = R: the body does not deform) times `Stiffness factor`, and
   * Coulomb friction of coefficient μ with K_S = r k, the friction forces kept per DE.
   * The body's surface moves with it: the DE's contact point slides against the body's
   * point v + ω × (c − x_G) there. Each force on a DE goes, reversed, to the body at the
   * contact point, in the body view's exact sums: action equals reaction, and the
   * body's total is the same for any number of ranks (rigid::RigidBodies).
   *
   * Critical step: 2 / ω with ω² = max(1, 3.5 r) k (1/m + 1/M) over the free DEs, as a
   * wall's with the body's mass M added (the normal spring between the two masses, the
   * shear spring at arm R on the DE). Energies: the springs' elastic energy and the
   * friction work (ledger: friction); the work between the two parts is internal.
   * Search: the DEs within the body's bounding sphere, every step (the cost is one
   * distance per DE and body: a Verlet list is [perf]'s).
   */
  class DeRigidContact : public time::Interaction
  {
  public:
    /** @p pairs name the DEs and a body each (the scene checked them), in @p bodies by index. */
    DeRigidContact (const std::vector<ContactSettings> &pairs, const std::vector<std::size_t> &body_of_pair,
                    time::PointPart &des, const dem::MicroMacro &law, rigid::RigidBodies &bodies);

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

  private:
    struct Pair
    {
      std::string name;
      std::size_t body = 0;
      dem::FrictionalContactLaw friction;
      double stiffness_factor = 1.;
      dem::SurfaceContactMemory memory;
      ContactAccounts accounts;
    };
    double stiffness (const Pair &pair, double radius) const
    {
      return pair.stiffness_factor * law.normal_stiffness (radius, radius, radius);
    }
    void add_pair_forces (Pair &pair, const time::StepTime &step);

    time::PointPart &des;
    dem::MicroMacro law;
    rigid::RigidBodies &bodies;
    std::vector<Pair> pairs;
    std::size_t seen_layout = 0;
  };
} // namespace spall::contact
