#pragma once

#include <spall/contact/contact_accounts.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/contact/shell_surface.h>
#include <spall/dem/frictional_contact.h>
#include <spall/dem/surface_contact.h>
#include <spall/time/interaction.h>

#include <cstdint>
#include <string>
#include <vector>

namespace spall::fem
{
  class ShellPart;
}

namespace spall::contact
{
  /**
   * The shell against itself (a `Contact` subsection whose `Parts` are `Shell, Shell`):
   * the folds of a crushed tube lie on each other instead of passing through. Node to
   * facet, both sides: each owned node, a sphere of half its thickness h_n, touches the
   * facets (two-sided mid-surfaces at half their thickness h_f) by the rules of
   * find_touches, the overlap h_n + h_f − |d|, except the facets that hold a node of
   * the node's own cells (its neighbourhood, two cells each way: there the shell's own
   * curvature, not a fold, brings cells within a thickness). Each node is pushed by
   * k δ along the normal, with Coulomb friction μ (K_S = k, the slip against the
   * facet's mid-surface velocity), and the facet's nodes take the reaction by their
   * shape functions in exact sums (ContactSurface): action equals reaction, and the
   * result does not depend on the ranks.
   *
   * The stiffness is bounded by the stable step (SHELLS.md B3; LS-DYNA's soft
   * constraint, whose default is about κ = 0.03): k = κ m_min ω_e², m_min the shell's
   * lightest nodal mass, ω_e = 2 / dt_e its largest element frequency, κ = 0.025 ×
   * `Stiffness factor`. Gershgorin's bound on a node that touches (2κ ω_e²) and is
   * touched by a layer of nodes on each side of its facets (6κ ω_e²; the masses' ratios
   * to m_min only lower it) gives the critical step dt_e / sqrt(1 + 8κ): dt_e / 1.095.
   * Energies: the springs' elastic energy and the friction work. The search: every
   * facet within the box of the rank's nodes, in a bucket grid, every step ([perf]
   * keeps lists). The shell is never repartitioned: its nodes are indexed once.
   */
  class ShellSelfContact : public time::Interaction
  {
  public:
    ShellSelfContact (const ContactSettings &pair, fem::ShellPart &shell);

    std::string name () const override { return "contact"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    double current_critical_time_step () const override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** κ at `Stiffness factor` = 1. */
    static constexpr double reference_share = 0.025;
    /** How many facets a node keeps friction forces for at once. */
    static constexpr unsigned int slots = 4;

  private:
    /**
     * An owned node; its mesh vertex (a key that does not depend on the partition: the
     * shell's mesh is not refined) and its neighbourhood: the first dofs (as facets name
     * nodes) of its cells' nodes, sorted.
     */
    struct Node
    {
      ContactNode node;
      std::uint64_t vertex = 0;
      std::vector<std::uint64_t> ring;
    };
    void index_nodes ();
    /** ω² / ω_e² of a node that touches and is touched, at most (Gershgorin). */
    double step_bound () const;
    /** Whether @p facet holds a node of @p node's cells. */
    static bool is_neighbour (const Node &node, const Facet &facet);

    std::string pair_name;
    fem::ShellPart &shell;
    ShellSurface surface;
    std::vector<Node> nodes;
    dem::FrictionalContactLaw friction;
    /** κ, ω_e², the lightest node's mass and the largest half thickness of a node. */
    double stiffness_factor = reference_share, omega_squared = 0., lightest = 0., thickest = 0.;
    dem::SurfaceContactMemory memory{slots};
    ContactAccounts accounts;
  };
} // namespace spall::contact
