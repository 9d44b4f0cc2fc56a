#pragma once

#include <spall/base/time_function.h>
#include <spall/dem/frictional_contact.h>
#include <spall/dem/micro_macro.h>
#include <spall/io/archive.h>
#include <spall/dem/particle_store.h>
#include <spall/dem/surface_contact.h>
#include <spall/dem/wall_shape.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::dem
{
  /**
   * Subsection `Wall` (repeatable: `Wall 2`, ...): a rigid plane, box, cylinder or sphere
   * (WallShape) with imposed motion, a platen, a support or an impactor, in frictional
   * contact with the DEs on its side. A DE of radius R whose centre is at distance
   * d < R from the surface is
   * pushed back with F_N = K_w (R - d), K_w the link stiffness of the micro-macro
   * relations with D0 = R (the DE's half of a link to its mirror image: the wall does
   * not deform) times the wall's `Stiffness factor`; the shear force is incremental with K_S = r K_w and capped by
   * F_N tan(phi) (radial return, the slip work dissipated), and is lost when the
   * contact opens.
   *
   * The wall translates with velocity V f(t), its reference point at p0 + V ∫ f, or
   * follows a displacement history p0 + D f(t). Its force on the
   * DEs, summed over the ranks, is a history column; its work on them, the elastic
   * energy of its contacts and the friction work enter the energy ledger. The work of
   * the normal springs is integrated exactly over each step (the overlap is linear in
   * time within a step), also across the closing and opening of a contact; the
   * tangential part by the trapezoid rule. The shear states of the contacts are kept
   * by DE global id, and follow the DEs to their ranks (redistribute()).
   */
  class RigidWall
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where, const MicroMacro &law);

    /** Adds the wall's forces on the owned DEs at @p time; see CohesiveLinks::add_forces for @p dt. */
    void add_forces (ParticleStore &particles, double time, double dt);

    /** The owned DEs whose centre lies past the surface at t = 0 (on the wall's back side, or inside it). */
    std::size_t count_behind (const ParticleStore &particles) const;
    /** 2 sqrt(m / K_w) of the most critical owned DE, were it in contact. */
    double critical_time_step (const ParticleStore &particles) const;
    double elastic_energy () const { return elastic; }
    double dissipated_energy () const { return friction_work; }
    double work () const { return work_done; }
    /** This rank's share of the force of the wall on the DEs. */
    const Vec3 &force () const { return total_force; }
    /** Displacement since t = 0 along the normal of a plane, along V (or D) for a box or a cylinder. */
    double normal_displacement (double time) const;

    /** Checkpoint: the contacts of the owned DEs and the energy accounts of this rank. */
    void save (io::ArchiveWriter &out) const;
    void load (io::ArchiveReader &in);
    /** After DEs have changed rank: each rank keeps the contact states of its DEs. Collective. */
    void redistribute (const ParticleStore &particles);

    std::string name;

  private:
    double stiffness (double radius) const { return stiffness_factor * law.normal_stiffness (radius, radius, radius); }
    Vec3
    point_at (const double time) const
    {
      return point + (by_displacement ? function.value (time) : function.integral (time)) * motion;
    }

    WallShape shape;
    /** V [m/s], or D [m] when the wall follows a displacement history. */
    Vec3 point, motion;
    bool by_displacement = false;
    base::TimeFunction function;
    MicroMacro law;
    FrictionalContactLaw friction;
    double stiffness_factor = 1.;
    SurfaceContactMemory memory;
    Vec3 total_force;
    double elastic = 0., friction_work = 0., work_done = 0.;
  };
} // namespace spall::dem
