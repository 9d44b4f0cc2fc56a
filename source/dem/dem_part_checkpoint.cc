// Checkpoint and restart of the DE assembly, and the watchdog's view of its speeds
// (DemPart, see dem_part.h).
#include <spall/base/exceptions.h>
#include <spall/dem/dem_part.h>
#include <spall/mesh/host_mesh.h>
#include <spall/io/archive.h>
#include <spall/parallel/reductions.h>

#include <cmath>

namespace spall::dem
{
  time::FastestPoint
  DemPart::fastest_point () const
  {
    time::FastestPoint fastest;
    std::size_t at = particles.n_owned;
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        const double energy = 0.5 * particles.mass[i] * norm_square (particles.velocity[i]);
        if (energy > fastest.kinetic_energy || !std::isfinite (energy))
          {
            fastest.kinetic_energy = energy;
            at = i;
            if (!std::isfinite (energy))
              break;
          }
      }
    if (at < particles.n_owned)
      {
        fastest.speed = norm (particles.velocity[at]);
        fastest.position = particles.position[at];
        fastest.kind = time::FastestPoint::Kind::de;
        fastest.id = particles.global_id[at];
      }
    return fastest;
  }

  // A restart takes up the distribution of the run as it was: the same DEs on each rank,
  // the same partition of the host mesh and the same positions at the last rebuild, so
  // that it migrates, rebuilds and repartitions at the very steps the uninterrupted run
  // does and every sum over a rank adds the same terms.
  void
  DemPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("dem");
    out.put (static_cast<std::uint64_t> (n_global));
    std::vector<ParticleStore::Record> owned (particles.n_owned);
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      owned[i] = particles.record (i);
    out.put (owned);
    out.put (positions_at_build);
    host->save_partition (out);
    cohesive.save (out);
    out.put (static_cast<std::uint8_t> (contacts ? 1 : 0));
    if (contacts)
      contacts->save (out);
    for (const RigidWall &wall : walls)
      wall.save (out);
    for (const ImposedMotion &motion : imposed)
      {
        out.put (motion.free_velocity);
        out.put (motion.total_reaction);
        out.put (motion.work);
      }
    for (const PointLoad &load : point_loads)
      {
        out.put (load.previous_per_de);
        out.put (load.work);
      }
    out.put (gravity ? gravity->work : 0.);
    for (const double value : {kinetic_translational, kinetic_rotational, force_time, load_after_repartition, built_reach})
      out.put (value);
    for (const std::size_t count : {redistributions, repartitions, migrations, skin_rebuilds})
      out.put (static_cast<std::uint64_t> (count));
    io::save_pvd (out, particles_pvd);
    io::save_pvd (out, links_pvd);
  }

  void
  DemPart::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("dem");
    std::uint64_t n_saved = 0;
    in.get (n_saved);
    base::check_input (n_saved == n_global, "checkpoint file '" + in.source () + "' holds " + std::to_string (n_saved) +
                                              " DEs, the scene " + std::to_string (n_global) +
                                              ": it was written for another packing");
    std::vector<ParticleStore::Record> owned;
    in.get (owned);
    particles.assign_owned (std::move (owned));
    std::vector<Vec3> build_positions;
    in.get (build_positions);
    // Written from the partition of the host mesh, so read before the FE part is built
    // on it: a scene with an FE solid never repartitions (freeze_partition).
    host->load_partition (in, !partition_frozen);
    cohesive.load (in);
    std::uint8_t with_contacts = 0;
    in.get (with_contacts);
    base::check_input ((with_contacts != 0) == (contacts != nullptr),
                       "checkpoint file '" + in.source () + "' does not match the scene: 'DEM/Contacts' differs");
    std::vector<ContactLinks::State> contact_states;
    if (contacts)
      contact_states = contacts->load (in);
    for (RigidWall &wall : walls)
      wall.load (in);
    for (ImposedMotion &motion : imposed)
      {
        in.get (motion.free_velocity);
        in.get (motion.total_reaction);
        in.get (motion.work);
      }
    for (PointLoad &load : point_loads)
      {
        in.get (load.previous_per_de);
        in.get (load.work);
      }
    double gravity_work = 0.;
    in.get (gravity_work);
    if (gravity)
      gravity->work = gravity_work;
    for (double *value : {&kinetic_translational, &kinetic_rotational, &force_time, &load_after_repartition, &built_reach})
      in.get (*value);
    for (std::size_t *count : {&redistributions, &repartitions, &migrations, &skin_rebuilds})
      {
        std::uint64_t c = 0;
        in.get (c);
        *count = static_cast<std::size_t> (c);
      }
    io::load_pvd (in, particles_pvd, output_directory);
    io::load_pvd (in, links_pvd, output_directory);
    rebuild_local_lists (built_reach, contact_states, skin);
    positions_at_build = std::move (build_positions);
  }
} // namespace spall::dem
