#pragma once

#include <spall/base/memory_account.h>
#include <spall/base/vec3.h>

#include <cstdint>
#include <vector>

namespace spall::dem
{
  using base::Vec3;

  /**
   * The discrete elements of one assembly, structure of arrays: one array per field so
   * that each kernel streams only what it reads. Owned DEs come first, ghosts (copies of
   * DEs owned by another rank, filled by the MPI layer) after them. Each DE carries a
   * global id that is independent of the number of ranks.
   *
   * Fixed or velocity-driven DEs have inv_mass = inv_inertia = 0 in the integrator's
   * sense: their motion is imposed (see `motion_group`), which also makes the per-link
   * critical step treat them as infinitely heavy.
   */
  struct ParticleStore
  {
    // Every per-DE array is listed in record(), append(), for_each_array() and account_memory().
    std::vector<std::uint64_t> global_id;
    std::vector<double> radius;
    std::vector<double> mass, inertia;
    /** 1/mass and 1/inertia for free DEs, 0 for DEs whose motion is imposed. */
    std::vector<double> inv_mass, inv_inertia;
    std::vector<Vec3> position, initial_position;
    /** Velocities live at half steps: v^{n-1/2} before the update, v^{n+1/2} after. */
    std::vector<Vec3> velocity, angular_velocity;
    std::vector<Vec3> force, moment;
    /** -1 for a free DE, else the index of the imposed-motion group that drives it. */
    std::vector<int> motion_group;
    /** Links at t = 0 and currently intact, for the damage ratio. */
    std::vector<std::uint32_t> n_initial_links, n_intact_links;
    /**
     * Reaction force and moment of the last step on a DE whose motion is imposed (zero
     * for free DEs); kept per DE because the work of a reaction is integrated over two
     * steps and the DE may change rank in between.
     */
    std::vector<Vec3> reaction, reaction_moment;
    /**
     * The host-mesh cell that holds an owned DE's centre, as the cell's
     * active_cell_index on this rank (-1 for a ghost or a DE outside the mesh); set by
     * the part after each redistribution, not sent with a migrating DE.
     */
    std::vector<std::int32_t> host_cell;

    std::size_t n_owned = 0;

    std::size_t size () const { return radius.size (); }
    std::size_t n_ghosts () const { return size () - n_owned; }
    /** Adds the bytes of every per-DE array, as "DEs/<array>". */
    void account_memory (base::MemoryAccount &account) const;
    /** Frees what the arrays hold beyond their DEs (a packing adds DEs one by one). */
    void release_spare_capacity ();

    /** Appends an owned DE at rest; mass and inertia are set by set_material(). */
    void add (std::uint64_t id, const Vec3 &x, double r);

    /** Everything a DE carries when it moves to another rank (forces excepted). */
    struct Record
    {
      std::uint64_t global_id;
      double radius, mass, inertia, inv_mass, inv_inertia;
      Vec3 position, initial_position, velocity, angular_velocity, reaction, reaction_moment;
      int motion_group;
      std::uint32_t n_initial_links, n_intact_links;
    };
    Record record (std::size_t i) const;
    /** Appends @p r after the current DEs (call drop_ghosts() first for an owned one). */
    void append (const Record &r);
    /** Removes the ghosts, keeping the owned DEs. */
    void drop_ghosts ();
    /** Replaces all DEs by the owned @p records, sorted by global id. */
    void assign_owned (std::vector<Record> records);

    /**
     * Masses with the compactness correction of MODEL §2: M = 4 rho pi R^3 / (3 c),
     * J = 2/5 M R^2 (c = 1: no correction).
     */
    void set_material (double density, double compactness);

    /** Positions of the owned DEs. */
    std::vector<Vec3> owned_positions () const
    {
      return {position.begin (), position.begin () + static_cast<long> (n_owned)};
    }

    /** Mean radius of the owned DEs. */
    double mean_radius () const;
    double max_radius () const;

  private:
    void resize_all (std::size_t n);
    /** Calls @p visit on every per-DE array. */
    template <typename Visit>
    void for_each_array (Visit &&visit);
  };
} // namespace spall::dem
