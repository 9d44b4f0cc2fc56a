#pragma once

#include <deal.II/distributed/tria.h>

#include <spall/base/vec3.h>
#include <spall/io/archive.h>

#include <array>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::io
{
  class JsonObject;
}

namespace spall::mesh
{
  /**
   * The host mesh of a scene (DESIGN.md): a p4est-distributed hexahedral mesh covering
   * the concrete. Generated (box, cylinder) or read from a gmsh .msh file. It gives the
   * geometry to fill with DEs, the material ids that regions select, and the partition
   * of the DEs among ranks.
   */
  class HostMesh
  {
  public:
    enum class Shape
    {
      box,
      cylinder,
      gmsh
    };

    HostMesh ();

    static void declare_parameters (dealii::ParameterHandler &prm);
    /**
     * Reads subsection `Mesh` and builds the triangulation; refuses, before building it,
     * a mesh of more than @p max_cells cells.
     */
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &scene_file, double max_cells = 1e300);

    /** Builds a box [lower, upper] with @p subdivisions cells per direction. */
    void create_box (const base::Vec3 &lower, const base::Vec3 &upper,
                     const unsigned int subdivisions[3]);
    /** Builds a cylinder of @p radius and @p length along axis @p axis (0, 1, 2). */
    void create_cylinder (const base::Vec3 &centre, unsigned int axis, double radius,
                          double length, unsigned int refinements);
    /** Reads a gmsh .msh file (hexahedra); physical tags become material ids. */
    void read_gmsh (const std::string &filename, unsigned int refinements);

    /** True if @p x lies in the meshed domain. */
    bool contains (const base::Vec3 &x) const;
    /** Material id of the cell containing @p x, or -1 if outside. */
    int material_id_at (const base::Vec3 &x) const;
    /** True if the sphere (centre, radius) lies inside (exact for box and cylinder). */
    bool contains_sphere (const base::Vec3 &centre, double radius) const;
    /**
     * Signed distance to the mesh's surface, negative inside; box and cylinder only
     * (throws base::InputError for a gmsh mesh).
     */
    double signed_distance (const base::Vec3 &x) const;

    /**
     * The rank owning the active cell that contains each point (p4est's search of the
     * partition, the same answer on every rank, not collective), or `outside` for a
     * point outside the coarse mesh's trilinear cells.
     */
    std::vector<unsigned int> owner_ranks (const std::vector<base::Vec3> &points) const;
    static constexpr unsigned int outside = static_cast<unsigned int> (-1);

    /**
     * The locally owned active cell that holds each point, as its active_cell_index
     * (the smallest CellId where a point lies on a face, an edge or a vertex of several),
     * or -1 where none of this rank's cells holds it. Local.
     */
    std::vector<int> owned_cells_of (const std::vector<base::Vec3> &points) const;

    /**
     * Repartitions the cells among the ranks so that each gets the same total weight,
     * @p weight given per active cell (this rank's owned cells are read), and records
     * the weights for the checkpoint. The parts move their data themselves
     * (scene::LoadBalancer). Collective.
     */
    void repartition (const std::vector<unsigned int> &weight);

    /** Checkpoint: the weights of this rank's cells at the last repartition. */
    void save_partition (io::ArchiveWriter &out) const;
    /**
     * Reads what save_partition() wrote on every rank: the weights per active cell that
     * restore, by repartition(), the partition of the run that wrote them (a weighted
     * partition depends only on the cells' weights); empty if that run never
     * repartitioned. Collective.
     */
    std::vector<unsigned int> read_partition (io::ArchiveReader &in) const;

    /**
     * Subsection `mesh` of summary.json: the shape, its bounding box and, for a cylinder,
     * its radius, length and axis, so that scripts read the specimen's geometry from the
     * run (a Brazilian disc's D and L).
     */
    void add_summary (io::JsonObject &summary) const;

    base::Vec3 lower_corner () const { return lower; }
    base::Vec3 upper_corner () const { return upper; }
    Shape shape () const { return kind; }

    const dealii::parallel::distributed::Triangulation<3> &triangulation () const
    {
      return tria;
    }

  private:
    void finish_creation ();
    /** Throws base::InputError if @p coarse_cells refined @p refinements times exceed the limit. */
    void check_cell_count (double coarse_cells, unsigned int refinements, const std::string &where) const;

    double max_cells = 1e300;

    /** A cell (CellId in binary) and its weight at the last repartition. */
    struct CellWeight
    {
      std::array<unsigned int, 4> cell;
      unsigned int weight;
    };
    std::vector<CellWeight> partition_weights;

    dealii::parallel::distributed::Triangulation<3> tria;
    Shape kind = Shape::box;
    base::Vec3 lower, upper;
    base::Vec3 cylinder_centre;
    unsigned int cylinder_axis = 0;
    double cylinder_radius = 0., cylinder_length = 0.;
  };
} // namespace spall::mesh
