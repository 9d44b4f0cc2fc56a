#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace spall::mesh
{
  double
  capped_signed_distance (const double radial, const double axial)
  {
    // Distance to the intersection of two slabs {radial <= 0} and {axial <= 0}.
    if (radial > 0. && axial > 0.)
      return std::sqrt (radial * radial + axial * axial);
    return std::max (radial, axial);
  }

  double
  box_signed_distance (const base::Vec3 &x, const base::Vec3 &lower, const base::Vec3 &upper)
  {
    double outside = 0., inside = -std::numeric_limits<double>::infinity ();
    for (unsigned int d = 0; d < 3; ++d)
      {
        const double q = std::max (lower[d] - x[d], x[d] - upper[d]);
        outside += q > 0. ? q * q : 0.;
        inside = std::max (inside, q);
      }
    return outside > 0. ? std::sqrt (outside) : inside;
  }

  std::string
  Region::syntax ()
  {
    return "'all', 'box X0 Y0 Z0 X1 Y1 Z1', 'sphere X Y Z R', 'cylinder X0 Y0 Z0 X1 Y1 Z1 R' "
           "or 'material ID' (lengths in m), each optionally followed by 'minus REGION'";
  }

  Region
  Region::parse (const std::string &spec, const std::string &where, const HostMesh &host)
  {
    const std::string separator = " minus ";
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t at; (at = spec.find (separator, from)) != std::string::npos; from = at + separator.size ())
      parts.push_back (spec.substr (from, at - from));
    parts.push_back (spec.substr (from));
    Region r = parse_one (parts[0], where, host);
    for (std::size_t k = 1; k < parts.size (); ++k)
      r.holes.push_back (parse_one (parts[k], where, host));
    r.text = spec;
    return r;
  }

  Region
  Region::parse_one (const std::string &spec, const std::string &where, const HostMesh &host)
  {
    std::istringstream in (spec);
    std::string word;
    in >> word;
    std::vector<double> numbers;
    std::string token;
    while (in >> token)
      {
        double value = 0.;
        base::check_input (base::read_number (token, value), where + ": '" + token + "' in region '" + spec +
                                                    "' is not a number. Expected " + syntax ());
        numbers.push_back (value);
      }
    Region r;
    r.text = spec;
    r.mesh = &host;
    auto expect = [&] (std::size_t n) {
      base::check_input (numbers.size () == n, where + ": region '" + spec + "' needs " +
                                                 std::to_string (n) + " numbers after '" +
                                                 word + "'. Expected " + syntax ());
    };
    if (word == "all")
      expect (0);
    else if (word == "box")
      {
        expect (6);
        r.kind = Kind::box;
        r.a = {numbers[0], numbers[1], numbers[2]};
        r.b = {numbers[3], numbers[4], numbers[5]};
        for (unsigned int d = 0; d < 3; ++d)
          base::check_input (r.b[d] >= r.a[d], where + ": box region '" + spec +
                                                 "': the second corner must not be below the first");
      }
    else if (word == "sphere")
      {
        expect (4);
        r.kind = Kind::sphere;
        r.a = {numbers[0], numbers[1], numbers[2]};
        r.radius = numbers[3];
      }
    else if (word == "cylinder")
      {
        expect (7);
        r.kind = Kind::cylinder;
        r.a = {numbers[0], numbers[1], numbers[2]};
        r.b = {numbers[3], numbers[4], numbers[5]};
        r.radius = numbers[6];
        base::check_input (base::norm (r.b - r.a) > 0., where + ": cylinder region '" + spec +
                                                          "' has a zero-length axis");
      }
    else if (word == "material")
      {
        expect (1);
        r.kind = Kind::material;
        r.material = static_cast<int> (numbers[0]);
      }
    else
      throw base::InputError (where + ": unknown region '" + spec + "'. Expected " + syntax ());
    return r;
  }

  bool
  Region::contains (const base::Vec3 &x) const
  {
    for (const Region &hole : holes)
      if (hole.contains (x))
        return false;
    switch (kind)
      {
        case Kind::all:
          return true;
        case Kind::box:
          for (unsigned int d = 0; d < 3; ++d)
            if (x[d] < a[d] || x[d] > b[d])
              return false;
          return true;
        case Kind::sphere:
          return base::norm_square (x - a) <= radius * radius;
        case Kind::cylinder:
          {
            const base::Vec3 axis = b - a;
            const double t = base::dot (x - a, axis) / base::norm_square (axis);
            if (t < 0. || t > 1.)
              return false;
            return base::norm_square (x - a - t * axis) <= radius * radius;
          }
        case Kind::material:
          return mesh->material_id_at (x) == material;
      }
    return false;
  }

  bool
  Region::bounded () const
  {
    return kind == Kind::box || kind == Kind::sphere || kind == Kind::cylinder;
  }

  void
  Region::clip_box (base::Vec3 &lower, base::Vec3 &upper) const
  {
    base::Vec3 lo = lower, hi = upper;
    if (kind == Kind::box)
      lo = a, hi = b;
    else if (kind == Kind::sphere)
      lo = a - base::Vec3{radius, radius, radius}, hi = a + base::Vec3{radius, radius, radius};
    else if (kind == Kind::cylinder)
      for (unsigned int d = 0; d < 3; ++d)
        {
          lo[d] = std::min (a[d], b[d]) - radius;
          hi[d] = std::max (a[d], b[d]) + radius;
        }
    for (unsigned int d = 0; d < 3; ++d)
      {
        lower[d] = std::max (lower[d], lo[d]);
        upper[d] = std::min (upper[d], hi[d]);
      }
  }

  double
  Region::signed_distance (const base::Vec3 &x) const
  {
    double d = shape_signed_distance (x);
    for (const Region &hole : holes)
      d = std::max (d, -hole.shape_signed_distance (x));
    return d;
  }

  double
  Region::signed_distance_within (const base::Vec3 &x, const base::Vec3 &lower, const base::Vec3 &upper,
                                  const double tolerance, const std::string &where) const
  {
    if (!holes.empty () || kind == Kind::all || kind == Kind::material)
      throw base::InputError (where + ": the region '" + text + "' has no closed-form surface to lay a band along; "
                              "use a box, a sphere or a cylinder (without 'minus')");
    const double far = 1e30;
    auto on_or_beyond = [&] (const base::Vec3 &p) {
      for (unsigned int d = 0; d < 3; ++d)
        if (p[d] <= lower[d] + tolerance || p[d] >= upper[d] - tolerance)
          return true;
      return false;
    };
    switch (kind)
      {
        case Kind::box:
          {
            base::Vec3 low = a, high = b;
            for (unsigned int d = 0; d < 3; ++d)
              {
                low[d] = a[d] <= lower[d] + tolerance ? -far : a[d];
                high[d] = b[d] >= upper[d] - tolerance ? far : b[d];
              }
            return box_signed_distance (x, low, high);
          }
        case Kind::cylinder:
          {
            // A cap whose centre lies on or beyond the mesh's box is no surface.
            const double length = base::norm (b - a);
            const base::Vec3 axis = (1. / length) * (b - a);
            const double along = base::dot (x - a, axis), across = base::norm (x - a - along * axis);
            const double below_a = on_or_beyond (a) ? -far : -along, beyond_b = on_or_beyond (b) ? -far : along - length;
            return capped_signed_distance (across - radius, std::max (below_a, beyond_b));
          }
        default:
          return shape_signed_distance (x);
      }
  }

  double
  Region::shape_signed_distance (const base::Vec3 &x) const
  {
    switch (kind)
      {
        case Kind::all:
          return -std::numeric_limits<double>::infinity ();
        case Kind::box:
          return box_signed_distance (x, a, b);
        case Kind::sphere:
          return base::norm (x - a) - radius;
        case Kind::cylinder:
          {
            const base::Vec3 axis = b - a;
            const double length = base::norm (axis);
            const double along = base::dot (x - a, axis) / length;
            const double across = base::norm (x - a - (along / length) * axis);
            return capped_signed_distance (across - radius, std::abs (along - 0.5 * length) - 0.5 * length);
          }
        case Kind::material:
          break;
      }
    throw base::InputError ("region '" + text + "': a dense packing needs regions with a known "
                            "surface (box, sphere, cylinder, minus); 'material' has none");
  }
} // namespace spall::mesh
