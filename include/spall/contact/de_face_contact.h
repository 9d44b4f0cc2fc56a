#pragma once

#include <spall/contact/contact_accounts.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/contact/contact_surface.h>
#include <spall/dem/frictional_contact.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/surface_contact.h>
#include <spall/time/interaction.h>
#include <spall/time/point_part.h>

#include <memory>
#include <string>
#include <vector>

namespace spall::contact
{
  /**
   * The contact of the DEs with an FE part's faces (a `Contact` subsection that names
   * `DEM` and `Solid` or `Shell`): a DE of centre y and radius R within R of a facet
   * (ContactSurface; find_touches for the rules: a solid's faces have one side, a
   * shell's cells two at half the thickness) is pressed by the law of a DE on a wall
   * (dem::surface_contact_force): k δ with δ the overlap and k the stiffness of a link
   * of the DE to its mirror image × `Stiffness factor`, Coulomb friction μ on the slip
   * of the DE's contact point against the face's velocity there, K_S = r k. The
   * reaction −F goes to the facet's nodes by the face's shape functions at the nearest
   * point x (N_k F: their sum is F, their moment x × F, so momentum and angular momentum
   * pass exactly; on a shell the friction's moment about the mid-surface is left out,
   * ShellSurface). Each contact keeps its friction force in its slot (the deepest
   * first), so that a DE sliding across facets keeps its friction.
   *
   * Critical step: 2 / ω with Gershgorin's bounds, scaled by the masses: on a DE's side
   * ω² = k (max(1, 3.5 r) / m + 1 / sqrt(m M_min)), M_min the lightest node of the
   * surface; on a node's ω_e² + k_max n (A_k / M_k + A_k / sqrt(M_k m_min)), ω_e = 2 /
   * dt_e the part's, A_k = ∫ N_k dA the area the node answers for and n = 1 / (2 √3
   * R_min²) the DEs of the densest layer on it (twice that on a shell: a layer on each
   * side): a coarse facet under many DEs is the stiffer side. Energies: the springs'
   * elastic energy and the friction work; the work between the two parts is internal.
   * Under MPI each rank receives the facets within the box of its DEs (every step:
   * [perf] keeps a list) and sends their nodes' reactions to their owners in exact
   * sums: the same result for any number of ranks.
   */
  class DeFaceContact : public time::Interaction
  {
  public:
    DeFaceContact (const ContactSettings &pair, time::PointPart &des, const dem::MicroMacro &law,
                   std::unique_ptr<ContactSurface> surface);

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

    /** How many facets a DE keeps friction forces for at once. */
    static constexpr unsigned int slots = 4;

  private:
    double stiffness (const double radius) const
    {
      return stiffness_factor * law.normal_stiffness (radius, radius, radius);
    }
    void refresh_layouts ();
    /** The critical step with the part's element step @p dt_e. */
    double step_at (double dt_e) const;

    std::string pair_name, part_name;
    time::PointPart &des;
    dem::MicroMacro law;
    std::unique_ptr<ContactSurface> surface;
    dem::FrictionalContactLaw friction;
    double stiffness_factor = 1.;
    dem::SurfaceContactMemory memory{slots};
    ContactAccounts accounts;
    std::size_t seen_des = 0, seen_part = 0;
    /** k of the largest DE, the lightest DE's mass, 1 / (2 √3 R_min²): for critical_time_step. */
    double stiffest = 0., lightest_de = 0., des_per_area = 0.;
  };
} // namespace spall::contact
