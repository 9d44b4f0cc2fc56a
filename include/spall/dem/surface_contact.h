#pragma once

#include <spall/base/vec3.h>
#include <spall/dem/frictional_contact.h>
#include <spall/io/archive.h>
#include <spall/parallel/exchange.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace spall::dem
{
  using base::Vec3;

  /** The force of a rigid surface on a DE pressed into it, and what it stores and dissipates. */
  struct SurfaceContactForce
  {
    /** The force on the DE: k δ along the normal plus the friction force. */
    Vec3 force;
    /** The friction force alone, carried to the next step. */
    Vec3 shear;
    double friction_work = 0., elastic = 0.;
  };

  /**
   * The contact of a DE with a rigid surface, a wall's (RigidWall) or a rigid body's
   * (contact::DeRigidContact): the normal spring k δ of the overlap δ > 0 along the
   * surface's @p normal (towards the DE), and Coulomb friction by @p friction on the
   * tangential part of @p relative_velocity (the DE's contact point's velocity less the
   * surface's there) over @p dt, from the last step's friction force @p shear_before
   * carried into the tangent plane. With @p dt = 0 (the forces at t = 0) the friction
   * force is the one carried, unchanged.
   */
  inline SurfaceContactForce
  surface_contact_force (const FrictionalContactLaw &friction, const Vec3 &normal, const double overlap,
                         const double k, const Vec3 &shear_before, const Vec3 &relative_velocity, const double dt)
  {
    SurfaceContactForce c;
    const double f_n = k * overlap;
    c.shear = shear_before;
    if (dt != 0.)
      {
        const Vec3 carried = shear_before - dot (shear_before, normal) * normal;
        c.friction_work = friction.update_shear (c.shear, carried,
                                                 relative_velocity - dot (relative_velocity, normal) * normal, dt, k, f_n);
      }
    c.force = f_n * normal + c.shear;
    const double k_s = friction.stiffness_ratio * k;
    c.elastic = 0.5 * f_n * f_n / k + (k_s > 0. ? 0.5 * norm_square (c.shear) / k_s : 0.);
    return c;
  }

  /**
   * The friction forces of the DEs touching one surface, kept by DE global id from one
   * step to the next: a contact that is not made again in a step is forgotten (it
   * opened). Each rank keeps those of its DEs, and hands them on when DEs change ranks.
   */
  class SurfaceContactMemory
  {
  public:
    /**
     * With @p slots > 1, a DE may keep that many contacts with the surface (a DE in a
     * corner of faces): contact s of DE i is kept under id i slots + s.
     */
    explicit SurfaceContactMemory (const std::uint64_t slots = 1) : slots (slots) {}

    /** The friction force of DE @p id at the last step (0 for a new contact). */
    Vec3
    shear_of (const std::uint64_t id) const
    {
      const auto found = std::lower_bound (contacts.begin (), contacts.end (), id,
                                           [] (const Contact &c, const std::uint64_t i) { return c.id < i; });
      return found != contacts.end () && found->id == id ? found->shear : Vec3{};
    }
    /** Records the contact of DE @p id made in this step. */
    void keep (const std::uint64_t id, const Vec3 &shear) { next_contacts.push_back ({id, shear}); }
    /** Ends the step: the contacts kept become the last step's. */
    void
    finish_step ()
    {
      std::sort (next_contacts.begin (), next_contacts.end (),
                 [] (const Contact &a, const Contact &b) { return a.id < b.id; });
      contacts.swap (next_contacts);
      next_contacts.clear ();
    }
    std::size_t size () const { return contacts.size (); }

    /** After DEs have changed rank: keeps those of the @p n_owned DEs with ids @p ids (the DEs' ids, not the slots'). Collective. */
    void
    redistribute (const std::uint64_t *ids, const std::size_t n_owned)
    {
      const std::vector<Contact> all = parallel::all_gather (contacts);
      std::vector<std::uint64_t> owned (ids, ids + n_owned);
      std::sort (owned.begin (), owned.end ());
      contacts.clear ();
      for (const Contact &c : all)
        if (std::binary_search (owned.begin (), owned.end (), c.id / slots))
          contacts.push_back (c);
      std::sort (contacts.begin (), contacts.end (), [] (const Contact &a, const Contact &b) { return a.id < b.id; });
    }

    void save (io::ArchiveWriter &out) const { out.put (contacts); }
    void load (io::ArchiveReader &in) { in.get (contacts); }

  private:
    struct Contact
    {
      std::uint64_t id;
      Vec3 shear;
    };
    std::uint64_t slots = 1;
    /** The contacts of the last step sorted by id, and those being made (reused memory). */
    std::vector<Contact> contacts, next_contacts;
  };
} // namespace spall::dem
