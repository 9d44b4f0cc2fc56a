#pragma once

#include <spall/base/elastic_material.h>
#include <spall/coupling/band_system.h>
#include <spall/coupling/band_weights.h>
#include <spall/coupling/coupling_settings.h>
#include <spall/io/frame_series.h>
#include <spall/time/field_part.h>
#include <spall/time/interaction.h>

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace spall::dem
{
  class DemPart;
}

namespace spall::fem
{
  class SolidPart;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::coupling
{
  /**
   * The overlapping DEM–FE coupling (subsection `Coupling`, COUPLING.md; the bridging-
   * domain / Arlequin family): the DEM zone and the FE solid share the band, their
   * energies weighted by w_D and w_F = 1 − w_D (BandWeights), and each DE whose centre
   * lies in the band has its translation tied to the FE field there,
   * v_k = Σ_J N_J(ξ_k) V_J, with ξ_k its place in its host cell at t = 0.
   *
   * At set-up it weights both parts (DemPart and SolidPart::weight_for_coupling) and
   * builds the band's condensed system (BandSystem). In each step, once both parts have
   * their trial velocities and their own constraints, it gathers the band's trial
   * velocities on every rank, solves the system there and sets the band nodes' and DEs'
   * velocities; the energy its forces take (none for the exact solve, constraint_work)
   * is the coupling's dissipation in the ledger. DE spins stay free. It counts the
   * band's broken links, warns and stops at the thresholds of COUPLING §4.
   */
  class DemFeCoupling : public time::Interaction
  {
  public:
    DemFeCoupling (const CouplingSettings &settings, dem::DemPart &dem, fem::SolidPart &solid,
                   const mesh::Region &zone, const mesh::HostMesh &host, const base::ElasticMaterial &concrete,
                   const base::ElasticMaterial &solid_material, const std::string &scene_file);

    std::string name () const override { return "coupling"; }
    void describe (std::ostream &out) const override;
    void prepare (const time::StepTime &step) override;
    void constrain_velocities (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    /** The band's constraint in the power iteration: the step's projection, on M^{1/2} v. */
    void project_scaled (time::PowerIterate &iterate) override;

    /** The band (coupling_*.pvtu): its DEs and nodes with their weights, s and the constraint's forces. */
    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    const BandWeights &weights () const { return band; }
    const BandSystem &system () const { return condensed; }
    /** This rank's share of the energy the constraint took since t = 0. */
    double dissipated () const { return dissipation; }
    /** The fraction of the band's links broken at the last step. */
    double broken_fraction () const { return broken_share; }
    /** Whether the breakage warning was given, and when. */
    bool warned () const { return warning_time >= 0.; }

  private:
    /** The band DEs, gathered on every rank in the order of their ids; returns their masses. Collective. */
    std::vector<double> gather_band_des (const std::string &where);
    /** The band's nodes and shapes from the solid, and the system of the DEs of masses @p de_masses. Collective. */
    void build_band_system (std::vector<double> de_masses, const std::string &where);
    /** Refuses a band narrower than its FE cells; warns of fewer than two across it, of cells above 2 DE diameters (@p radius). */
    void check_band_cells (double radius);
    /** Which band nodes' dofs this rank owns, from the solid's shapes at the band DEs. */
    void index_owned_nodes (const std::vector<time::PointShape> &shapes);
    /**
     * The band nodes' masses as the step will use them, read once, at the first
     * constraint (once every interaction has prepared the step) or power iteration: a
     * tie, made after the coupling, adds its bar nodes' masses to the solid's, and adds
     * them anew in its prepare() when a restart repartitions the solid. Collective.
     */
    void take_final_node_masses ();
    /** Which band DEs and band links this rank owns, after the DEs' layout changed. */
    void index_owned_des ();
    /**
     * Gathers into now.de_trial and now.node_trial the band's values of every rank,
     * @p de_value (owned DE, component) and @p node_value (owned dof), and sums
     * @p extra over the ranks (returned). Collective.
     */
    template <typename DeValue, typename NodeValue>
    double gather_band (const DeValue &de_value, const NodeValue &node_value, double extra);
    /** The band's trial velocities (into now) and its broken links, from every rank. Collective. */
    double gather_trial_state ();
    /**
     * The band's constrained velocities (now.node_velocity, now.de_velocity) from its
     * trial ones; returns the CG iterations. With @p warm_start the conjugate gradients
     * (Band solver = cg) start from the last step's correction, and keep this one.
     */
    unsigned int project_band (bool warm_start);
    void check_breakage (double n_broken, double time);
    /** This rank's share of the energy the step's constraint took (the work of its forces, negated). */
    double constraint_work (const time::StepTime &step);

    CouplingSettings settings;
    dem::DemPart &dem;
    fem::SolidPart &solid;
    BandWeights band;
    BandSystem condensed;
    std::string where;
    std::vector<std::string> warnings;
    /** Band DEs: ids and positions at t = 0, in id order; the index of each id. */
    std::vector<std::uint64_t> band_ids;
    std::vector<base::Vec3> band_positions;
    std::unordered_map<std::uint64_t, std::uint32_t> band_index;
    /** Band nodes: reference positions; components with an imposed velocity. */
    std::vector<base::Vec3> node_positions;
    std::vector<std::uint8_t> fixed;
    /** This rank's share: (band DE, local DE), (band node, local dof of each component), band links. */
    std::vector<std::pair<std::uint32_t, std::uint32_t>> owned_des;
    std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> owned_nodes;
    std::vector<std::uint32_t> owned_band_links;
    std::size_t dem_layout = 0, solid_layout = 0;
    bool node_masses_final = false;
    double n_band_links = 0.;
    /** The largest edge of the band DEs' host cells. */
    double band_cell_size = 0.;
    // What the run has done: dissipation (this rank's), solver work and breakage (the same on every rank).
    double dissipation = 0., broken_share = 0., warning_time = -1.;
    double iterations_total = 0., solves = 0., iterations_max = 0., last_iterations = 0.;
    double seconds = 0.;
    /** The constraint's forces at the last step, for the trapezoidal work (the same on every rank). */
    std::vector<base::Vec3> last_de_reaction, last_node_reaction;
    /** The band nodes' last correction V − V*, the next solve's start (the same on every rank). */
    std::vector<base::Vec3> last_correction;
    /**
     * One step's band state, kept so that the step allocates nothing: the gathered
     * buffer, the trial and constrained velocities of the band DEs and nodes, the
     * constraint's forces.
     */
    struct StepState
    {
      std::vector<double> gathered;
      std::vector<base::Vec3> de_trial, node_trial, de_velocity, node_velocity, de_reaction, node_reaction;
    } now;
    io::FrameSeries frames{"coupling"};
  };
} // namespace spall::coupling
