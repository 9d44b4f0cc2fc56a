#pragma once

#include <spall/base/vec3.h>

#include <string>

namespace spall::mesh
{
  class HostMesh;

  /**
   * A named part of space that selects DE groups, loads and the DEM zone. Written in
   * scene files as one of
   *   all
   *   box X0 Y0 Z0 X1 Y1 Z1                 (corners, m)
   *   sphere X Y Z R
   *   cylinder X0 Y0 Z0 X1 Y1 Z1 R          (axis end points and radius)
   *   material ID                           (cells of the host mesh with that id)
   */
  class Region
  {
  public:
    /** Parses @p spec; throws base::InputError naming @p where on bad input. */
    static Region parse (const std::string &spec, const std::string &where,
                         const HostMesh &mesh);
    static std::string syntax ();

    bool contains (const base::Vec3 &x) const;
    const std::string &description () const { return text; }

  private:
    enum class Kind
    {
      all,
      box,
      sphere,
      cylinder,
      material
    };
    Kind kind = Kind::all;
    base::Vec3 a, b;
    double radius = 0.;
    int material = 0;
    const HostMesh *mesh = nullptr;
    std::string text;
  };
} // namespace spall::mesh
