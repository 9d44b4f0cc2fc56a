#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>
#include <spall/dem/surface_contact.h>
#include <spall/time/energy_ledger.h>
#include <spall/time/point_part.h>

#include <algorithm>
#include <string>
#include <vector>

namespace spall::io
{
  class JsonObject;
}

namespace spall::contact
{
  /**
   * What one `Contact` pair does in a step, whatever touches what (DEs or FE nodes a
   * rigid body, DEs the solid's faces): the reaction it puts on the body (in the view's exact sums, at the
   * contact point: action equals reaction), its history figures and energies, summed
   * over the ranks where they are reported.
   */
  struct ContactAccounts
  {
    /** This rank's force on the body at the last step. */
    base::ExactVec3 force;
    double elastic = 0., largest_overlap = 0., active = 0.;
    /** This rank's friction work since t = 0. */
    double friction_work = 0.;

    void
    start_step ()
    {
      force.clear ();
      elastic = largest_overlap = active = 0.;
    }
    /**
     * Books contact @p c of overlap @p overlap on body @p b of @p bodies: its reverse
     * at @p arm from the body's centre goes to the body's shared force and moment.
     */
    void
    record (const dem::SurfaceContactForce &c, const double overlap, const time::PointView &bodies,
            const std::size_t b, const base::Vec3 &arm)
    {
      const base::Vec3 reaction = -1. * c.force;
      bodies.shared_force[b].add (reaction);
      bodies.shared_moment[b].add (cross (arm, reaction));
      book (c, overlap);
    }
    /** Books contact @p c of overlap @p overlap, whose reaction the caller puts on the other part. */
    void
    book (const dem::SurfaceContactForce &c, const double overlap)
    {
      force.add (-1. * c.force);
      elastic += c.elastic;
      friction_work += c.friction_work;
      largest_overlap = std::max (largest_overlap, overlap);
      active += 1.;
    }
    void
    add_energies (time::EnergyLedger &ledger) const
    {
      ledger.elastic += elastic;
      ledger.dissipate (time::Dissipation::friction, friction_work);
    }

    /** "NAME force x|y|z", "NAME penetration", "NAME contacts". */
    static void add_columns (const std::string &name, std::vector<std::string> &names);
    /** Their values, over the ranks. Collective. */
    void add_values (std::vector<double> &values) const;
    /** The pair's summary figures (friction work, contacts at the end) into @p o. Collective. */
    void add_summary (io::JsonObject &o) const;

    /** Checkpoint fields, one list for io::ArchiveWriter (const @p self) and io::ArchiveReader. */
    template <typename Self, typename Archive>
    static void
    transfer (Self &self, Archive &archive)
    {
      archive.field (self.force).field (self.elastic).field (self.largest_overlap).field (self.active);
      archive.field (self.friction_work);
    }
  };

  /** The ledger's share of each of @p pairs (records with `name` and `accounts`). */
  template <typename Pairs>
  void
  add_pair_energies (const Pairs &pairs, time::EnergyLedger &ledger)
  {
    for (const auto &pair : pairs)
      pair.accounts.add_energies (ledger);
  }

  /** The history columns of each of @p pairs. */
  template <typename Pairs>
  std::vector<std::string>
  pair_columns (const Pairs &pairs)
  {
    std::vector<std::string> names;
    for (const auto &pair : pairs)
      ContactAccounts::add_columns (pair.name, names);
    return names;
  }

  /** Their values, over the ranks. Collective. */
  template <typename Pairs>
  void
  add_pair_values (const Pairs &pairs, std::vector<double> &values)
  {
    for (const auto &pair : pairs)
      pair.accounts.add_values (values);
  }
} // namespace spall::contact
