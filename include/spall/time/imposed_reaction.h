#pragma once

#include <spall/base/vec3.h>

#include <string>
#include <vector>

namespace spall::time
{
  /**
   * What an imposed motion must add to the computed force @p force of a degree of
   * freedom of mass @p mass (a point's Vec3, or a scalar dof) so that its velocity goes
   * from @p before to the imposed @p after over the step @p dt: m (after − before)/dt − f.
   * At t = 0 (@p dt = 0) it is −f: the support holds the state it starts from.
   */
  template <typename Value>
  Value
  imposed_reaction (const double mass, const Value &before, const Value &after, const Value &force, const double dt)
  {
    return dt > 0. ? (mass / dt) * (after - before) - force : -1. * force;
  }

  /**
   * The reaction of one imposed motion (a support, an imposed velocity, a platen): its
   * sum over this rank's degrees of freedom at the last step, and its work since t = 0
   * by the trapezoidal rule ½ (R^n + R^{n+1})·(x^{n+1} − x^n) = ½ dt (R^n + R^{n+1})·v^{n+1/2},
   * as the energy ledger counts every load. The part feeds it each degree of freedom's
   * reaction with the one of the step before, which it keeps (by dof, or with the point
   * when points migrate). Its history columns are "NAME reaction x|y|z", summed over
   * the ranks.
   */
  class ReactionRecord
  {
  public:
    explicit ReactionRecord (std::string name = "") : name (std::move (name)) {}

    /** Starts the sums of a step. */
    void
    start ()
    {
      reaction = base::Vec3{};
      power = 0.;
    }
    /** A point's reaction @p now; @p last (the step before's) becomes it; @p v: the velocity over the step. */
    void
    add (const base::Vec3 &now, base::Vec3 &last, const base::Vec3 &v)
    {
      power += base::dot (now + last, v);
      last = now;
      reaction += now;
    }
    /** The same for one component @p c of a point (an FE dof). */
    void
    add (const unsigned int c, const double now, double &last, const double v)
    {
      power += (now + last) * v;
      last = now;
      reaction[c] += now;
    }
    /** A reaction moment (a held rotation): its work only. */
    void
    add_moment (const base::Vec3 &now, base::Vec3 &last, const base::Vec3 &angular_velocity)
    {
      power += base::dot (now + last, angular_velocity);
      last = now;
    }
    /** The same for one rotational component of a point (a shell node's held rotation): its work only. */
    void
    add_moment (const double now, double &last, const double angular_velocity)
    {
      power += (now + last) * angular_velocity;
      last = now;
    }
    /** Ends the step: adds its work over @p dt (0 at t = 0). */
    void finish (const double dt) { work += 0.5 * dt * power; }

    const std::string &label () const { return name; }
    /** This rank's sum of the reactions at the last step. */
    const base::Vec3 &total () const { return reaction; }
    /** This rank's work since t = 0 (the ledger sums the ranks). */
    double work_done () const { return work; }

    /**
     * Checkpoint fields: @p archive is an io::ArchiveWriter (with a const @p record) or
     * an io::ArchiveReader, so that one list saves and loads them.
     */
    template <typename Record, typename Archive>
    static void
    transfer (Record &record, Archive &archive)
    {
      archive.field (record.reaction).field (record.power).field (record.work);
    }

  private:
    std::string name;
    base::Vec3 reaction;
    double power = 0., work = 0.;
  };

  /** The three history columns of the reaction of @p name: "NAME reaction x", y, z. */
  inline std::vector<std::string>
  reaction_columns (const std::string &name)
  {
    return {name + " reaction x", name + " reaction y", name + " reaction z"};
  }
} // namespace spall::time
