// Checkpoint and restart of the DE assembly (DemPart, see dem_part.h).
#include <spall/base/exceptions.h>
#include <spall/dem/dem_part.h>
#include <spall/io/archive.h>

namespace spall::dem
{
  // A restart takes up the distribution of the run as it was: the scene restores the
  // partition of the host mesh, and the DEs come back to the ranks that held them with
  // the same positions at the last rebuild, so that the run migrates and rebuilds at
  // the very steps the uninterrupted one does and every sum over a rank adds the same
  // terms.
  template <typename Self, typename Archive>
  void
  DemPart::transfer_state (Self &self, Archive &archive)
  {
    archive.field (self.positions_at_build);
    for (auto &motion : self.imposed)
      {
        archive.field (motion.free_velocity);
        time::ReactionRecord::transfer (motion.reaction, archive);
      }
    for (auto &load : self.point_loads)
      time::LoadWork::transfer (load.work, archive);
    if (self.gravity)
      time::LoadWork::transfer (self.gravity->work, archive);
    archive.field (self.kinetic_translational).field (self.kinetic_rotational).field (self.force_time);
    archive.field (self.damped);
    archive.field (self.built_reach).field (self.redistributions).field (self.migrations).field (self.skin_rebuilds);
    self.particle_frames.transfer (archive);
    self.link_frames.transfer (archive);
  }

  void
  DemPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("dem");
    out.put (static_cast<std::uint64_t> (n_global));
    std::vector<ParticleStore::Record> owned (particles.n_owned);
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      owned[i] = particles.record (i);
    out.put (owned);
    cohesive.save (out);
    out.put (static_cast<std::uint8_t> (contacts ? 1 : 0));
    if (contacts)
      contacts->save (out);
    for (const RigidWall &wall : walls)
      wall.save (out);
    transfer_state (*this, out);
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
    transfer_state (*this, in);
    particle_frames.rewrite (output_directory);
    link_frames.rewrite (output_directory);
    const std::vector<Vec3> build_positions = positions_at_build;
    rebuild_local_lists (built_reach, contact_states, skin);
    positions_at_build = build_positions;
  }
} // namespace spall::dem
