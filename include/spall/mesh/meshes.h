#pragma once

#include <deal.II/distributed/tria.h>

#include <spall/mesh/host_mesh.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace spall::mesh
{
  /**
   * The meshes of a scene, which the scene owns and its parts live on: the host mesh
   * (subsection `Mesh`), the volume on which the DEs, the FE solid and the overlap band
   * are laid out and whose partition among the ranks is the scene's (LoadBalancer), and
   * named surface meshes, parallel::distributed::Triangulation<2,3>, for the shells of
   * [shell]: each shell part makes its cells in the one it asks for by name.
   */
  class Meshes
  {
  public:
    using Surface = dealii::parallel::distributed::Triangulation<2, 3>;

    Meshes () : host_mesh (std::make_unique<HostMesh> ()) {}

    HostMesh &host () { return *host_mesh; }
    const HostMesh &host () const { return *host_mesh; }

    /** The surface mesh named @p name, made empty (on every rank) at its first call. Collective then. */
    Surface &surface (const std::string &name);
    bool has_surface (const std::string &name) const { return surfaces.count (name) > 0; }
    std::vector<std::string> surface_names () const;

  private:
    std::unique_ptr<HostMesh> host_mesh;
    std::map<std::string, std::unique_ptr<Surface>> surfaces;
  };
} // namespace spall::mesh
