#include <spall/mesh/meshes.h>

namespace spall::mesh
{
  Meshes::Surface &
  Meshes::surface (const std::string &name)
  {
    auto &mesh = surfaces[name];
    if (!mesh)
      mesh = std::make_unique<Surface> (MPI_COMM_WORLD);
    return *mesh;
  }

  std::vector<std::string>
  Meshes::surface_names () const
  {
    std::vector<std::string> names;
    for (const auto &[name, mesh] : surfaces)
      names.push_back (name);
    return names;
  }
} // namespace spall::mesh
