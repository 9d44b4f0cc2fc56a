#include <deal.II/base/quadrature_lib.h>

#include <spall/rigid/body_shape.h>
#include <spall/rigid/triangle_surface.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::rigid
{
  BodyShape
  BodyShape::sphere (const double radius)
  {
    BodyShape s;
    s.shape_kind = Kind::sphere;
    s.radius = radius;
    return s;
  }

  BodyShape
  BodyShape::box (const Vec3 &half_size)
  {
    BodyShape s;
    s.shape_kind = Kind::box;
    s.half_size = half_size;
    return s;
  }

  BodyShape
  BodyShape::cylinder (const double radius, const double length, const Nose nose, const double ogive_calibres)
  {
    BodyShape s;
    s.shape_kind = Kind::cylinder;
    s.radius = radius;
    s.length = length;
    s.nose = nose;
    s.ogive_calibres = ogive_calibres;
    return s;
  }

  BodyShape
  BodyShape::mesh (std::shared_ptr<const TriangleSurface> surface, const std::string &file)
  {
    BodyShape s;
    s.shape_kind = Kind::mesh;
    s.mesh_surface = std::move (surface);
    s.mesh_file = file;
    return s;
  }

  bars::Mat3
  BodyShape::frame_axes () const
  {
    return shape_kind == Kind::mesh ? mesh_surface->axes () : bars::Mat3{};
  }

  double
  BodyShape::nose_length () const
  {
    switch (nose)
      {
        case Nose::flat:
          return 0.;
        case Nose::hemispherical:
          return radius;
        case Nose::ogive:
          {
            const double rho = 2. * ogive_calibres * radius;
            return std::sqrt (rho * rho - (rho - radius) * (rho - radius));
          }
      }
    return 0.;
  }

  BodyShape::Arc
  BodyShape::nose_arc () const
  {
    // A point of the arc at angle t: (z0 + rho sin t, r0 + rho cos t), from t = 0 where
    // it meets the side (r = R) to `end`, the tip on the axis.
    const double start = length - nose_length ();
    if (nose == Nose::hemispherical)
      return {start, 0., radius, start};
    const double rho = 2. * ogive_calibres * radius;
    return {start, radius - rho, rho, start};
  }

  namespace
  {
    /** The nearest point of a profile piece to a point of the (z, r) plane, and the piece's outward normal there. */
    struct ProfilePoint
    {
      double z = 0., r = 0., normal_z = 0., normal_r = 0.;
      double distance_to (const double pz, const double pr) const { return std::hypot (pz - z, pr - r); }
    };

    ProfilePoint
    nearest_on_segment (const double pz, const double pr, const double az, const double ar, const double bz,
                        const double br, const double normal_z, const double normal_r)
    {
      const double dz = bz - az, dr = br - ar, length_sq = dz * dz + dr * dr;
      const double s = length_sq > 0. ? std::clamp (((pz - az) * dz + (pr - ar) * dr) / length_sq, 0., 1.) : 0.;
      return {az + s * dz, ar + s * dr, normal_z, normal_r};
    }

    double
    arc_end_angle (const double r0, const double radius)
    {
      return std::acos (std::clamp (-r0 / radius, -1., 1.));
    }
  } // namespace

  dem::SurfacePoint
  BodyShape::locate_in_cylinder (const Vec3 &q) const
  {
    const double z = q.z, r = std::hypot (q.x, q.y);
    const Vec3 radial = r > 0. ? Vec3{q.x / r, q.y / r, 0.} : Vec3{1., 0., 0.};
    const double side_end = length - nose_length ();
    ProfilePoint nearest = nearest_on_segment (z, r, 0., 0., 0., radius, -1., 0.);
    auto keep = [&] (const ProfilePoint &p) {
      if (p.distance_to (z, r) < nearest.distance_to (z, r))
        nearest = p;
    };
    keep (nearest_on_segment (z, r, 0., radius, side_end, radius, 0., 1.));
    bool inside = z >= 0. && z <= side_end && r <= radius;
    if (nose == Nose::flat)
      keep (nearest_on_segment (z, r, length, radius, length, 0., 1., 0.));
    else
      {
        const Arc arc = nose_arc ();
        const double dz = z - arc.z0, dr = r - arc.r0, from_centre = std::hypot (dz, dr);
        inside = inside || (z > side_end && z <= length && from_centre <= arc.radius);
        const double angle = std::atan2 (dz, dr), end = arc_end_angle (arc.r0, arc.radius);
        auto arc_point = [&] (const double t) {
          return ProfilePoint{arc.z0 + arc.radius * std::sin (t), arc.r0 + arc.radius * std::cos (t), std::sin (t),
                              std::cos (t)};
        };
        if (angle >= 0. && angle <= end)
          keep (arc_point (angle));
        else
          {
            keep (arc_point (0.));
            keep (arc_point (end));
          }
      }
    const double distance = nearest.distance_to (z, r);
    double nz = nearest.normal_z, nr = nearest.normal_r;
    if (!inside && distance > 0.)
      {
        // Outside, the direction from the nearest point is the normal, corners included.
        nz = (z - nearest.z) / distance;
        nr = (r - nearest.r) / distance;
      }
    return {inside ? -distance : distance, nz * Vec3{0., 0., 1.} + nr * radial};
  }

  dem::SurfacePoint
  BodyShape::locate (const Vec3 &x) const
  {
    const Vec3 q = x + origin;
    if (shape_kind == Kind::cylinder)
      return locate_in_cylinder (q);
    if (shape_kind == Kind::mesh)
      return mesh_surface->locate (q);
    dem::WallShape wall;
    wall.kind = shape_kind == Kind::sphere ? dem::WallShape::Kind::sphere : dem::WallShape::Kind::box;
    wall.radius = radius;
    wall.half_size = half_size;
    return wall.locate (q, Vec3{});
  }

  MassProperties
  BodyShape::unit_density_properties () const
  {
    MassProperties p;
    if (shape_kind == Kind::mesh)
      {
        // Already in its principal frame, the centroid at the origin.
        p.volume = mesh_surface->volume ();
        p.principal_moments = mesh_surface->principal_moments ();
      }
    else if (shape_kind == Kind::sphere)
      {
        p.volume = 4. / 3. * M_PI * radius * radius * radius;
        p.principal_moments = 0.4 * p.volume * radius * radius * Vec3{1., 1., 1.};
      }
    else if (shape_kind == Kind::box)
      {
        const Vec3 &h = half_size;
        p.volume = 8. * h.x * h.y * h.z;
        p.principal_moments = (p.volume / 3.) * Vec3{h.y * h.y + h.z * h.z, h.x * h.x + h.z * h.z, h.x * h.x + h.y * h.y};
      }
    else
      {
        // Discs of radius r at z: dV = pi r^2 dz, about the axis pi r^4 / 2 dz, about a
        // transverse axis through the tail pi r^4 / 4 dz + z^2 dV.
        const double side_end = length - nose_length (), R2 = radius * radius;
        double volume = M_PI * R2 * side_end, first_moment = 0.5 * volume * side_end;
        double axial = 0.5 * volume * R2, transverse = volume * (0.25 * R2 + side_end * side_end / 3.);
        if (nose != Nose::flat)
          {
            const Arc arc = nose_arc ();
            const double end = arc_end_angle (arc.r0, arc.radius);
            const dealii::QGauss<1> gauss (24);
            for (unsigned int k = 0; k < gauss.size (); ++k)
              {
                const double t = end * gauss.point (k)[0], w = end * gauss.weight (k);
                const double z = arc.z0 + arc.radius * std::sin (t), r = arc.r0 + arc.radius * std::cos (t);
                const double dz = w * arc.radius * std::cos (t), disc = M_PI * r * r * dz;
                volume += disc;
                first_moment += disc * z;
                axial += 0.5 * disc * r * r;
                transverse += disc * (0.25 * r * r + z * z);
              }
          }
        p.volume = volume;
        p.centroid = {0., 0., first_moment / volume};
        const double about_centre = transverse - volume * p.centroid.z * p.centroid.z;
        p.principal_moments = {about_centre, about_centre, axial};
      }
    p.centroid = p.centroid - origin;
    return p;
  }

  void
  BodyShape::centre_on_mass ()
  {
    origin = origin + unit_density_properties ().centroid;
  }

  double
  BodyShape::bounding_radius () const
  {
    if (shape_kind == Kind::sphere)
      return radius;
    if (shape_kind == Kind::box)
      return norm (half_size);
    if (shape_kind == Kind::mesh)
      return mesh_surface->bounding_radius () + norm (origin);
    // The profile's corners and its arc, sampled (a bound for the contact search: the
    // margin covers the chords).
    const double c = origin.z, side_end = length - nose_length ();
    double largest = std::max ({std::hypot (c, radius), std::hypot (side_end - c, radius), std::abs (length - c)});
    if (nose != Nose::flat)
      {
        const Arc arc = nose_arc ();
        const double end = arc_end_angle (arc.r0, arc.radius);
        for (unsigned int k = 0; k <= 64; ++k)
          {
            const double t = end * k / 64.;
            largest = std::max (largest, std::hypot (arc.z0 + arc.radius * std::sin (t) - c,
                                                     arc.r0 + arc.radius * std::cos (t)));
          }
      }
    return largest * (1. + 1e-3);
  }

  Vec3
  BodyShape::nose_tip () const
  {
    if (shape_kind == Kind::mesh)
      {
        // The corner farthest along +z: where a pad on a mesh body bears.
        double top = 0.;
        for (const Vec3 &c : mesh_surface->corners ())
          top = std::max (top, c.z);
        return Vec3{0., 0., top} - origin;
      }
    return (shape_kind == Kind::cylinder ? Vec3{0., 0., length} : Vec3{}) - origin;
  }

  namespace
  {
    /**
     * The surface of revolution of the profile @p profile ((z, r) pairs from the axis
     * back to the axis) about z, in @p n segments: a ring of corners per profile point
     * off the axis, one corner per point on it.
     */
    void
    revolve (const std::vector<std::pair<double, double>> &profile, const unsigned int n, const Vec3 &origin,
             std::vector<Vec3> &corners, std::vector<std::array<std::uint32_t, 3>> &triangles)
    {
      std::vector<std::uint32_t> first;
      for (const auto &[z, r] : profile)
        {
          first.push_back (static_cast<std::uint32_t> (corners.size ()));
          const unsigned int ring = r > 0. ? n : 1;
          for (unsigned int k = 0; k < ring; ++k)
            corners.push_back (Vec3{r * std::cos (2. * M_PI * k / n), r * std::sin (2. * M_PI * k / n), z} - origin);
        }
      for (std::size_t p = 0; p + 1 < profile.size (); ++p)
        {
          const bool a_axis = !(profile[p].second > 0.), b_axis = !(profile[p + 1].second > 0.);
          for (unsigned int k = 0; k < n; ++k)
            {
              const std::uint32_t k1 = (k + 1) % n;
              const std::uint32_t a0 = first[p] + (a_axis ? 0 : k), a1 = first[p] + (a_axis ? 0 : k1);
              const std::uint32_t b0 = first[p + 1] + (b_axis ? 0 : k), b1 = first[p + 1] + (b_axis ? 0 : k1);
              if (!a_axis)
                triangles.push_back ({a0, a1, b0});
              if (!b_axis)
                triangles.push_back ({a1, b1, b0});
            }
        }
    }
  } // namespace

  void
  BodyShape::surface (std::vector<Vec3> &corners, std::vector<std::array<std::uint32_t, 3>> &triangles) const
  {
    corners.clear ();
    triangles.clear ();
    std::vector<std::pair<double, double>> profile;
    if (shape_kind == Kind::mesh)
      {
        for (const Vec3 &c : mesh_surface->corners ())
          corners.push_back (c - origin);
        triangles = mesh_surface->triangles ();
        return;
      }
    if (shape_kind == Kind::box)
      {
        for (unsigned int c = 0; c < 8; ++c)
          corners.push_back (Vec3{c & 1 ? half_size.x : -half_size.x, c & 2 ? half_size.y : -half_size.y,
                                  c & 4 ? half_size.z : -half_size.z} -
                             origin);
        // Two triangles per face, the faces by their corners' bits.
        const std::array<std::array<std::uint32_t, 4>, 6> faces{
          {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
        for (const auto &f : faces)
          {
            triangles.push_back ({f[0], f[1], f[2]});
            triangles.push_back ({f[0], f[2], f[3]});
          }
        return;
      }
    if (shape_kind == Kind::sphere)
      for (unsigned int k = 0; k <= 12; ++k)
        profile.emplace_back (-radius * std::cos (M_PI * k / 12.), radius * std::sin (M_PI * k / 12.));
    else
      {
        const double side_end = length - nose_length ();
        profile = {{0., 0.}, {0., radius}, {side_end, radius}};
        if (nose == Nose::flat)
          profile.emplace_back (length, 0.);
        else
          {
            const Arc arc = nose_arc ();
            const double end = arc_end_angle (arc.r0, arc.radius);
            for (unsigned int k = 1; k <= 8; ++k)
              profile.emplace_back (arc.z0 + arc.radius * std::sin (end * k / 8.),
                                    k == 8 ? 0. : arc.r0 + arc.radius * std::cos (end * k / 8.));
          }
      }
    revolve (profile, 24, origin, corners, triangles);
  }

  std::string
  BodyShape::describe () const
  {
    std::ostringstream out;
    if (shape_kind == Kind::sphere)
      out << "sphere of radius " << radius << " m";
    else if (shape_kind == Kind::box)
      out << "box of sides " << 2. * half_size.x << " x " << 2. * half_size.y << " x " << 2. * half_size.z << " m";
    else if (shape_kind == Kind::mesh)
      out << "surface mesh of " << mesh_surface->triangles ().size () << " triangles ('" << mesh_file << "', "
          << mesh_surface->volume () << " m^3)";
    else
      {
        static const char *noses[] = {"a flat", "a hemispherical", "an ogive"};
        out << "cylinder of radius " << radius << " m, length " << length << " m, " << noses[static_cast<int> (nose)]
            << " nose";
        if (nose == Nose::ogive)
          out << " (CRH " << ogive_calibres << ")";
      }
    return out.str ();
  }
} // namespace spall::rigid
