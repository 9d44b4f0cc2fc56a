#include <deal.II/base/parameter_handler.h>

#include <spall/dem/zone_packing.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>
#include <spall/scene/pack_command.h>
#include <spall/scene/scene.h>

#include <chrono>

namespace spall::scene
{
  dem::ZonePacking
  pack_scene (const SceneFile &file, const std::string &output, std::ostream &log)
  {
    dealii::ParameterHandler prm;
    Scene::declare_parameters (prm, file.contents ());
    file.parse_into (prm);
    mesh::HostMesh host;
    host.parse_parameters (prm, file.path ());
    const auto start = std::chrono::steady_clock::now ();
    prm.enter_subsection ("DEM");
    const dem::ZonePacking packing = dem::pack_zone (prm, host, file.path ());
    prm.leave_subsection ();
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    if (parallel::this_rank () != 0)
      return packing;
    dem::write_packing_file (output, packing);
    io::JsonObject report;
    report.set ("scene", file.path ());
    report.set ("packing file", output);
    report.set ("wall time", seconds);
    report.set ("DEs per second", static_cast<double> (packing.spheres.size ()) / seconds);
    if (packing.report)
      packing.report->add_to (report);
    else
      report.set ("DEs", static_cast<double> (packing.spheres.size ()));
    io::write_file_atomically (output + ".json", report.to_string () + "\n");
    log << "packed " << packing.spheres.size () << " DEs in " << seconds << " s ("
        << packing.spheres.size () / seconds << " DEs per second) -> " << output << "\n";
    if (packing.report)
      log << packing.report->text () << "\n";
    return packing;
  }
} // namespace spall::scene
