#include <deal.II/base/parameter_handler.h>

#include <spall/base/parameters.h>
#include <spall/scene/output_settings.h>

namespace spall::scene
{
  void
  OutputSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Output");
    base::declare_string (prm, "Directory", "",
                          "Output directory (relative to the working directory); empty: "
                          "output/<scene name>. `spall run --output DIR` overrides it.");
    base::declare_double (prm, "Frame interval", 0., 0., 1e3, "s",
                          "Simulated time between two VTU frames; 0 writes the first and "
                          "the last step only.");
    base::declare_double (prm, "History interval", 0., 0., 1e3, "s",
                          "Simulated time between two lines of history.csv; 0 writes every "
                          "step.");
    base::declare_bool (prm, "Report", false,
                        "At the end of a completed run, draw it as `spall report DIR` does (PNG plots and "
                        "report.html in the output directory).");
    prm.leave_subsection ();
  }

  void
  OutputSettings::parse_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Output");
    directory = prm.get ("Directory");
    frame_interval = prm.get_double ("Frame interval");
    history_interval = prm.get_double ("History interval");
    report = prm.get_bool ("Report");
    prm.leave_subsection ();
  }
} // namespace spall::scene
