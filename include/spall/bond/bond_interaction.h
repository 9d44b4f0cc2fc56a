#pragma once

#include <spall/bond/bond_geometry.h>
#include <spall/bond/bond_laws.h>
#include <spall/bond/bond_settings.h>
#include <spall/io/frame_series.h>
#include <spall/time/interaction.h>
#include <spall/time/point_part.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace spall::bars
{
  class BarPart;
}

namespace spall::bond
{
  /**
   * One steel–concrete bond link (MODEL §4): a DE and the bar element it projected on at
   * t = 0, its anchor and its two springs. Plain data, so that it can be sent between
   * ranks as bytes.
   */
  struct BondLink
  {
    std::uint64_t de_id = 0;
    /** The element of the anchor P_S, and the one the normal spring acts on now. */
    std::uint32_t element = 0, normal_element = 0;
    /**
     * d and D at creation (the anchor's s0, D0), h0, the DE's radius and S_int: pi R^2,
     * or its share of the bar's surface (`Bond surface`).
     */
    double s0 = 0., d0 = 0., h0 = 0., radius = 0., surface = 0.;
    double k_n = 0., k_s = 0.;
    /** Viscous damping coefficients 2 xi sqrt(k m) of the two springs. */
    double c_n = 0., c_s = 0.;
    /**
     * The damping forces of the last step and the rates of h and of the slip they acted
     * on: their work is closed one step later, with the mean of the rates before and
     * after the velocity update, as the ledger counts the kinetic energy.
     */
    double damping_n = 0., damping_s = 0., rate_n = 0., rate_s = 0.;
    NormalBondState normal;
    TangentialBondState tangential;
    /** The DE projects beyond the neighbours of its element: the link is gone. */
    bool detached = false;
  };

  /**
   * The bond between the DEM assembly and the bar network (subsection `Bond`). At t = 0
   * a DE is bonded to the element of each bar it projects on when its centre lies within
   * D_int = lambda_a R_a of the axis (thesis eq. 3.11). Each step the tangential spring
   * acts on its element through its anchor (s = s0 D / D0), the normal spring on the
   * element C projects on now: its element or a neighbour; beyond them the link
   * detaches (§3.4.3). The forces go to the DE and to the bar nodes only, balanced in
   * force and moment (bond_forces).
   *
   * It reads and moves the DEs and the bar nodes through their point views: any part
   * of points with radii (the DEs, time::PointPart) against the bar network's elements.
   * Under MPI a link lives on the rank owning its DE, which advances it; when the DEs
   * are redistributed (their layout() changes) the links of the DEs that left go to
   * their new owners, states and all. Each rank tells the bar network which nodes its
   * links read (BarPart::read_nodes), so that they are current here, and its forces at
   * them reach their owners as exact sums.
   */
  class BondInteraction : public time::Interaction
  {
  public:
    BondInteraction (const BondSettings &settings, time::PointPart &des, bars::BarPart &bars,
                     const std::string &scene_file);

    std::string name () const override { return "bond"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override { return link_time_step; }
    void prepare (const time::StepTime &step) override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    void add_scaled_stiffness (time::PowerIterate &iterate) const override;

    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** The links of this rank's DEs. */
    const std::vector<BondLink> &bond_links () const { return links; }
    /** tau_1 / u_1 of the bond-slip curve: K_S per unit of interaction surface [Pa/m]. */
    double tangential_slope () const { return tangential_law.curve ().elastic_slope (); }
    /** The creation distance factor lambda_a of each bar kind's links, as used. */
    double creation_factor_used () const { return lambda_used; }
    /** Sum of pi R^2 of the bonded DEs over the bar surface they cover (bar_surface.h), before any sharing. */
    double sampled_surface_ratio () const { return surface_ratio; }

  private:
    /** The links of this rank's DEs at t = 0, sorted by DE and element. */
    void create_links (const BondSettings &settings);
    /** Measures the bonded surface against the bar's and, for `Bond surface = bar surface`, scales it to it. */
    void share_bar_surface (bool apply);
    /** The local index of each DE this rank owns, by global id. */
    std::unordered_map<std::uint64_t, std::uint32_t> owned_des () const;
    /** The local index of each link's DE, and the bar nodes the links read. Collective. */
    void index_owned_des ();
    /** Sends the links whose DEs left this rank to their new owners (after a redistribution). Collective. */
    void follow_des ();
    /** The element among @p link's element and its neighbours that the DE projects on now, or not_here. */
    std::uint32_t normal_element_of (const BondLink &link, const base::Vec3 &c) const;
    void compute_time_step ();
    /** The rates of h and of the slip of @p link for C moving at @p v_c (exact for a turning element). */
    std::pair<double, double> rates (const BondLink &link, const base::Vec3 &v_c, const BondKinematics &anchor,
                                     const BondKinematics &foot, double s) const;
    /** Closes the work of a link that detaches at slip @p u_s with C at @p c. */
    void let_go (BondLink &link, double u_s, const base::Vec3 &c);
    /** The links of this rank's DEs as lines from the DE to its anchor, for the output. */
    io::PointsAndLines link_grid ();

    static constexpr std::uint32_t not_here = 0xFFFFFFFFu;

    time::PointPart &des;
    bars::BarPart &bars;
    NormalBondLaw normal_law;
    TangentialBondLaw tangential_law;
    /** The links of this rank's DEs, sorted by DE and element. */
    std::vector<BondLink> links;
    std::vector<std::uint32_t> local_de;
    /** The links of every rank, counted once at set-up. */
    std::size_t n_links = 0;
    /** The DEs' layout() the indices were made for. */
    std::size_t indexed_layout = 0;
    double lambda_used = 0., link_time_step = 0., surface_ratio = 0.;
    bool surface_shared = false, write_links = true;
    /** Energy taken by the damping of this rank's links since t = 0. */
    double damped = 0.;
    io::FrameSeries frames{"bond"};
  };
} // namespace spall::bond
