#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/problem_size.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::scene
{
  void
  ProblemSizeLimit::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Simulation");
    base::declare_double (prm, "Memory limit", 0., 0., 1e15, "bytes",
                          "Refuse a scene whose host mesh or packing would need more memory "
                          "than this (estimated before they are built); 0: 80 % of this "
                          "machine's memory.");
    prm.leave_subsection ();
  }

  void
  ProblemSizeLimit::parse_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Simulation");
    bytes = prm.get_double ("Memory limit");
    prm.leave_subsection ();
    if (bytes == 0.)
      bytes = 0.8 * static_cast<double> (sysconf (_SC_PHYS_PAGES)) * static_cast<double> (sysconf (_SC_PAGESIZE));
  }

  void
  check_packing_size (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh, const ProblemSizeLimit &limit,
                      const std::string &scene_file)
  {
    prm.enter_subsection ("DEM");
    const std::string where = scene_file + ", subsection 'DEM'";
    const mesh::Region zone = mesh::Region::parse (prm.get ("Zone"), where + ", entry 'Zone'", mesh);
    prm.enter_subsection ("Packing");
    const std::string type = prm.get ("Type");
    const double radius = prm.get_double ("Radius");
    // A random loose packing stops at its `Maximum number of DEs`.
    const double most = type == "random loose" ? prm.get_double ("Maximum number of DEs") : 1e300;
    prm.leave_subsection ();
    prm.leave_subsection ();
    if (type == "file")
      return; // its size is that of the file
    base::Vec3 lower = mesh.lower_corner (), upper = mesh.upper_corner ();
    zone.clip_box (lower, upper);
    const base::Vec3 size = upper - lower;
    const double volume = std::max (size.x, 0.) * std::max (size.y, 0.) * std::max (size.z, 0.);
    const double n_des = std::min (most, 0.64 * volume / (4. / 3. * M_PI * radius * radius * radius));
    if (n_des <= limit.max_des ())
      return;
    std::ostringstream m;
    m << scene_file << ", subsection 'DEM/Packing', entry 'Radius': DEs of mean radius " << radius << " m in the zone '"
      << zone.description () << "' (" << volume << " m^3) make about " << n_des << " DEs, about "
      << byte_text (n_des * ProblemSizeLimit::bytes_per_de) << ", more than the memory limit of "
      << byte_text (limit.bytes) << " ('Memory limit' in subsection 'Simulation') allows (" << limit.max_des ()
      << " DEs). Is the radius in metres?";
    throw base::InputError (m.str ());
  }
} // namespace spall::scene
