#pragma once

#include <spall/mesh/host_mesh.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/output_settings.h>
#include <spall/scene/scene_file.h>
#include <spall/time/explicit_integrator.h>
#include <spall/time/part.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace spall::scene
{
  /**
   * A scene built from its .prm file: the host mesh, the parts and interactions the
   * file asks for (and no others), the integrator and the outputs (VTU frames,
   * history.csv, summary.json).
   */
  class Scene
  {
  public:
    /** Declares every subsection; repeatable ones for the instances in @p contents. */
    static void declare_parameters (dealii::ParameterHandler &prm,
                                    const base::SceneContents &contents);

    /**
     * Parses @p file and builds the scene. @p output_directory overrides the one of the
     * file when not empty. Nothing is written until run().
     */
    Scene (const SceneFile &file, const std::string &output_directory, std::ostream &log);
    ~Scene ();

    /** Runs to the end time and writes summary.json; throws base::UnstableRun. */
    void run ();

    const time::ExplicitIntegrator &integrator () const { return *stepper; }
    const std::vector<std::unique_ptr<time::Part>> &parts () const { return all_parts; }
    const std::string &output_directory () const { return settings.directory; }
    double wall_time () const { return wall_seconds; }

  private:
    void write_summary (const std::string &status, const std::string &message) const;
    /** Prints what the run will write and the memory it holds (OutputEstimate). Collective. */
    void report_output_estimate ();

    std::string scene_file;
    OutputSettings settings;
    time::IntegratorSettings simulation;
    std::unique_ptr<mesh::HostMesh> host;
    std::vector<std::unique_ptr<time::Part>> all_parts;
    std::vector<std::unique_ptr<time::Interaction>> all_interactions;
    std::unique_ptr<time::ExplicitIntegrator> stepper;
    std::vector<std::unique_ptr<time::StepObserver>> observers;
    std::ostream &log;
    bool is_root;
    double wall_seconds = 0.;
    OutputEstimate estimate;
  };
} // namespace spall::scene
