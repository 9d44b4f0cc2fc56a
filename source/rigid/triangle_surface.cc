#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/rigid/triangle_surface.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <utility>

namespace spall::rigid
{
  namespace
  {
    /** The feature of a triangle a nearest point lies on. */
    enum class Feature
    {
      face,
      corner,
      edge
    };

    struct NearestPoint
    {
      Vec3 point;
      Feature feature = Feature::face;
      /** The corner, or the edge's first corner (edge k runs from corner k to k + 1). */
      unsigned int index = 0;
    };

    /** The point of triangle (a, b, c) nearest to @p p, by its Voronoi regions (Ericson, §5.1.5). */
    NearestPoint
    nearest_on_triangle (const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c)
    {
      const Vec3 ab = b - a, ac = c - a, ap = p - a;
      const double d1 = dot (ab, ap), d2 = dot (ac, ap);
      if (d1 <= 0. && d2 <= 0.)
        return {a, Feature::corner, 0};
      const Vec3 bp = p - b;
      const double d3 = dot (ab, bp), d4 = dot (ac, bp);
      if (d3 >= 0. && d4 <= d3)
        return {b, Feature::corner, 1};
      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0. && d1 >= 0. && d3 <= 0.)
        return {a + (d1 / (d1 - d3)) * ab, Feature::edge, 0};
      const Vec3 cp = p - c;
      const double d5 = dot (ab, cp), d6 = dot (ac, cp);
      if (d6 >= 0. && d5 <= d6)
        return {c, Feature::corner, 2};
      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0. && d2 >= 0. && d6 <= 0.)
        return {a + (d2 / (d2 - d6)) * ac, Feature::edge, 2};
      const double va = d3 * d6 - d5 * d4;
      if (va <= 0. && d4 - d3 >= 0. && d5 - d6 >= 0.)
        return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), Feature::edge, 1};
      const double denominator = 1. / (va + vb + vc);
      return {a + (vb * denominator) * ab + (vc * denominator) * ac, Feature::face, 0};
    }

    /** The eigenvalues of the symmetric @p m in increasing order and their eigenvectors (columns, right-handed), by Jacobi rotations. */
    std::pair<bars::Mat3, Vec3>
    symmetric_eigen (bars::Mat3 m)
    {
      bars::Mat3 v;
      for (unsigned int sweep = 0; sweep < 50; ++sweep)
        {
          const double off = m (0, 1) * m (0, 1) + m (0, 2) * m (0, 2) + m (1, 2) * m (1, 2);
          const double scale = m (0, 0) * m (0, 0) + m (1, 1) * m (1, 1) + m (2, 2) * m (2, 2);
          if (off <= 1e-32 * scale)
            break;
          for (unsigned int p = 0; p < 2; ++p)
            for (unsigned int q = p + 1; q < 3; ++q)
              {
                if (m (p, q) == 0.)
                  continue;
                const double theta = 0.5 * std::atan2 (2. * m (p, q), m (q, q) - m (p, p));
                const double c = std::cos (theta), s = std::sin (theta);
                bars::Mat3 r; // the rotation in the (p, q) plane
                r (p, p) = c;
                r (q, q) = c;
                r (p, q) = s;
                r (q, p) = -s;
                m = bars::transpose_times (r, m) * r;
                v = v * r;
              }
        }
      // In increasing order, right-handed.
      std::array<unsigned int, 3> order{{0, 1, 2}};
      std::sort (order.begin (), order.end (), [&m] (const unsigned int i, const unsigned int j) { return m (i, i) < m (j, j); });
      const bars::Mat3 sorted = bars::Mat3::from_columns (v.column (order[0]), v.column (order[1]), v.column (order[2]));
      v = sorted;
      if (dot (cross (v.column (0), v.column (1)), v.column (2)) < 0.)
        for (unsigned int i = 0; i < 3; ++i)
          v (i, 2) = -v (i, 2);
      return {v, Vec3{m (order[0], order[0]), m (order[1], order[1]), m (order[2], order[2])}};
    }

    std::string
    at (const Vec3 &x)
    {
      return "(" + base::to_string (x) + ")";
    }
  } // namespace

  TriangleSurface::TriangleSurface (std::vector<Vec3> corners, std::vector<std::array<std::uint32_t, 3>> triangles,
                                    const std::string &where)
    : points (std::move (corners)), faces (std::move (triangles))
  {
    base::check_input (faces.size () >= 4, where + ": a closed surface needs 4 triangles or more (got " +
                                             std::to_string (faces.size ()) + ")");
    for (const auto &f : faces)
      base::check_input (norm (cross (points[f[1]] - points[f[0]], points[f[2]] - points[f[0]])) > 0.,
                         where + ": the triangle of corners " + at (points[f[0]]) + ", " + at (points[f[1]]) + ", " +
                           at (points[f[2]]) + " has no area");
    check_closed (where);
    double signed_volume = 0.;
    for (const auto &f : faces)
      signed_volume += dot (points[f[0]], cross (points[f[1]], points[f[2]])) / 6.;
    base::check_input (std::abs (signed_volume) > 0., where + ": the surface encloses no volume");
    if (signed_volume < 0.) // the file's triangles face inwards
      for (auto &f : faces)
        std::swap (f[1], f[2]);
    move_to_principal_frame ();
    find_pseudonormals ();
  }

  void
  TriangleSurface::check_closed (const std::string &where) const
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, unsigned int> runs;
    for (const auto &f : faces)
      for (unsigned int k = 0; k < 3; ++k)
        ++runs[{f[k], f[(k + 1) % 3]}];
    for (const auto &[edge, count] : runs)
      {
        const std::string between = "the edge from " + at (points[edge.first]) + " to " + at (points[edge.second]);
        base::check_input (count == 1, where + ": the triangles are not oriented alike: two of them run " + between +
                                         " the same way (export the surface with consistent normals)");
        base::check_input (runs.count ({edge.second, edge.first}) == 1,
                           where + ": the surface is not closed: " + between +
                             " belongs to one triangle only (a rigid body needs a closed surface)");
      }
  }

  void
  TriangleSurface::move_to_principal_frame ()
  {
    // Signed tetrahedra from the origin: ∫ x x^T dV = V/20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c.
    double volume = 0.;
    Vec3 first;
    bars::Mat3 second;
    second.a.fill (0.);
    for (const auto &f : faces)
      {
        const Vec3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]], s = a + b + c;
        const double v = dot (a, cross (b, c)) / 6.;
        volume += v;
        first += (v / 4.) * s;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            second (i, j) += v / 20. * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j]);
      }
    enclosed = volume;
    centre = (1. / volume) * first;
    bars::Mat3 inertia;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        second (i, j) -= volume * centre[i] * centre[j];
    const double trace = second (0, 0) + second (1, 1) + second (2, 2);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        inertia (i, j) = (i == j ? trace : 0.) - second (i, j);
    const auto [axes, values] = symmetric_eigen (inertia);
    principal_axes = axes;
    moments = values;
    reach = 0.;
    for (Vec3 &p : points)
      {
        p = bars::transpose_times (principal_axes, p - centre);
        reach = std::max (reach, norm (p));
      }
  }

  void
  TriangleSurface::find_pseudonormals ()
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> edge_sum;
    corner_normal.assign (points.size (), Vec3{});
    for (const auto &f : faces)
      {
        const Vec3 n = cross (points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
        const Vec3 unit = (1. / norm (n)) * n;
        face_normal.push_back (unit);
        for (unsigned int k = 0; k < 3; ++k)
          {
            const std::uint32_t i = f[k], j = f[(k + 1) % 3], l = f[(k + 2) % 3];
            edge_sum[{std::min (i, j), std::max (i, j)}] += unit;
            const Vec3 u = points[j] - points[i], w = points[l] - points[i];
            corner_normal[i] += std::acos (std::clamp (dot (u, w) / (norm (u) * norm (w)), -1., 1.)) * unit;
          }
        Vec3 middle = (1. / 3.) * (points[f[0]] + points[f[1]] + points[f[2]]);
        sphere_centre.push_back (middle);
        sphere_radius.push_back (std::max ({norm (points[f[0]] - middle), norm (points[f[1]] - middle),
                                            norm (points[f[2]] - middle)}));
      }
    for (const auto &f : faces)
      {
        std::array<Vec3, 3> e;
        for (unsigned int k = 0; k < 3; ++k)
          e[k] = edge_sum[{std::min (f[k], f[(k + 1) % 3]), std::max (f[k], f[(k + 1) % 3])}];
        edge_normal.push_back (e);
      }
  }

  dem::SurfacePoint
  TriangleSurface::locate (const Vec3 &x) const
  {
    double best = std::numeric_limits<double>::max ();
    Vec3 nearest, pseudonormal;
    for (std::size_t t = 0; t < faces.size (); ++t)
      {
        const double to_sphere = norm (x - sphere_centre[t]) - sphere_radius[t];
        if (to_sphere > 0. && to_sphere * to_sphere > best)
          continue;
        const auto &f = faces[t];
        const NearestPoint p = nearest_on_triangle (x, points[f[0]], points[f[1]], points[f[2]]);
        const double d2 = norm_square (x - p.point);
        if (d2 >= best)
          continue;
        best = d2;
        nearest = p.point;
        pseudonormal = p.feature == Feature::face     ? face_normal[t]
                       : p.feature == Feature::corner ? corner_normal[f[p.index]]
                                                      : edge_normal[t][p.index];
      }
    const Vec3 r = x - nearest;
    const double d = std::sqrt (best), sign = dot (r, pseudonormal) >= 0. ? 1. : -1.;
    if (d > 1e-12 * reach)
      return {sign * d, (sign / d) * r};
    return {sign * d, (1. / norm (pseudonormal)) * pseudonormal};
  }

  namespace
  {
    /** The nodes a gmsh element of type @p type has (0: a type spall does not know). */
    unsigned int
    gmsh_nodes (const int type)
    {
      switch (type)
        {
          case 15: return 1; // point
          case 1: return 2;  // line
          case 2: return 3;  // triangle
          case 3: return 4;  // quadrilateral
          case 4: return 4;  // tetrahedron
          case 5: return 8;  // hexahedron
          case 6: return 6;  // prism
          case 7: return 5;  // pyramid
          case 8: return 3;  // second-order line
          case 9: return 6;  // second-order triangle
          default: return 0;
        }
    }

    /** Reads the gmsh file's node and element sections into @p corners and @p triangles. */
    class GmshReader
    {
    public:
      GmshReader (std::istream &in, const double scale, const std::string &where)
        : in (in), scale (scale), where (where)
      {
      }

      void
      read (std::vector<Vec3> &corners, std::vector<std::array<std::uint32_t, 3>> &triangles)
      {
        std::string token;
        double version = 0.;
        while (in >> token)
          if (token == "$MeshFormat")
            {
              int binary = 0, size = 0;
              in >> version >> binary >> size;
              base::check_input (in && binary == 0, where + ": a binary gmsh file; write it in ASCII "
                                                            "(gmsh -save_all -format msh2 or msh4 ASCII)");
              base::check_input (version >= 2. && version < 5., where + ": gmsh format " +
                                                                  std::to_string (version) + "; spall reads 2.2 and 4.1");
            }
          else if (token == "$Nodes")
            version < 4. ? read_nodes_2 (corners) : read_nodes_4 (corners);
          else if (token == "$Elements")
            version < 4. ? read_elements_2 (triangles) : read_elements_4 (triangles);
        base::check_input (!triangles.empty (), where + ": the file holds no triangle or quadrilateral");
      }

    private:
      void
      add_node (const long tag, std::vector<Vec3> &corners)
      {
        Vec3 x;
        in >> x.x >> x.y >> x.z;
        base::check_input (static_cast<bool> (in), where + ": cannot read the coordinates of node " + std::to_string (tag));
        index[tag] = static_cast<std::uint32_t> (corners.size ());
        corners.push_back (scale * x);
      }
      void
      read_nodes_2 (std::vector<Vec3> &corners)
      {
        long n = 0, tag = 0;
        in >> n;
        for (long k = 0; k < n && in >> tag; ++k)
          add_node (tag, corners);
      }
      void
      read_nodes_4 (std::vector<Vec3> &corners)
      {
        long blocks = 0, n = 0, low = 0, high = 0;
        in >> blocks >> n >> low >> high;
        for (long b = 0; b < blocks; ++b)
          {
            int dim = 0, entity = 0, parametric = 0;
            long count = 0;
            in >> dim >> entity >> parametric >> count;
            std::vector<long> tags (static_cast<std::size_t> (count));
            for (long &t : tags)
              in >> t;
            for (const long t : tags)
              {
                add_node (t, corners);
                for (int p = 0; parametric && p < dim; ++p)
                  {
                    double u;
                    in >> u;
                  }
              }
          }
      }
      void
      add_element (const int type, std::vector<std::array<std::uint32_t, 3>> &triangles)
      {
        const unsigned int n = gmsh_nodes (type);
        base::check_input (n > 0, where + ": gmsh element type " + std::to_string (type) +
                                    " is not one spall reads (triangles, quadrilaterals, and points, lines and "
                                    "volumes, which it skips)");
        std::array<std::uint32_t, 4> node{};
        for (unsigned int k = 0; k < n; ++k)
          {
            long tag = 0;
            in >> tag;
            if (k < 4 && (type == 2 || type == 3))
              {
                const auto found = index.find (tag);
                base::check_input (found != index.end (), where + ": an element names node " + std::to_string (tag) +
                                                            ", which the file does not define");
                node[k] = found->second;
              }
          }
        if (type == 2 || type == 3)
          triangles.push_back ({node[0], node[1], node[2]});
        if (type == 3)
          triangles.push_back ({node[0], node[2], node[3]});
      }
      void
      read_elements_2 (std::vector<std::array<std::uint32_t, 3>> &triangles)
      {
        long n = 0;
        in >> n;
        for (long k = 0; k < n; ++k)
          {
            long tag = 0;
            int type = 0, n_tags = 0;
            in >> tag >> type >> n_tags;
            for (int t = 0; t < n_tags; ++t)
              in >> tag;
            add_element (type, triangles);
          }
      }
      void
      read_elements_4 (std::vector<std::array<std::uint32_t, 3>> &triangles)
      {
        long blocks = 0, n = 0, low = 0, high = 0;
        in >> blocks >> n >> low >> high;
        for (long b = 0; b < blocks; ++b)
          {
            int dim = 0, entity = 0, type = 0;
            long count = 0;
            in >> dim >> entity >> type >> count;
            for (long k = 0; k < count; ++k)
              {
                long tag = 0;
                in >> tag;
                add_element (type, triangles);
              }
          }
      }

      std::istream &in;
      double scale;
      std::string where;
      std::map<long, std::uint32_t> index;
    };
  } // namespace

  void
  read_gmsh_surface (const std::string &file, const double scale, const std::string &where, std::vector<Vec3> &corners,
                     std::vector<std::array<std::uint32_t, 3>> &triangles)
  {
    std::ifstream in (file);
    base::check_input (static_cast<bool> (in), where + ": cannot open the mesh file '" + file + "'");
    GmshReader (in, scale, where + ", mesh file '" + file + "'").read (corners, triangles);
  }
} // namespace spall::rigid
