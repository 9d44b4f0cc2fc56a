#pragma once

#include <spall/base/elastic_material.h>
#include <spall/mesh/meshes.h>
#include <spall/scene/checkpoint.h>
#include <spall/scene/load_balancer.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/output_observers.h>
#include <spall/scene/output_settings.h>
#include <spall/scene/part_registry.h>
#include <spall/scene/problem_size.h>
#include <spall/scene/rank_figures.h>
#include <spall/scene/scene_file.h>
#include <spall/time/explicit_integrator.h>
#include <spall/time/part.h>

#include <chrono>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace spall::scene
{
  /** What a command changes in a scene without editing its file. */
  struct SceneOverrides
  {
    std::optional<double> end_time;
    /** c_stab, accepted above 1 (stability studies). */
    std::optional<double> time_step_factor;
    bool estimate_eigenfrequency = false;
    /** False: no checkpoint but on a signal (trial runs of a study). */
    bool periodic_checkpoints = true;
  };

  /**
   * A scene built from its .prm file: the host mesh and its partition, the concrete,
   * the parts and interactions the file asks for (and no others, as the wiring table
   * says), the integrator and the outputs (VTU frames, history.csv, summary.json).
   */
  class Scene
  {
  public:
    /** Declares every subsection; repeatable ones for the instances in @p contents. */
    static void declare_parameters (dealii::ParameterHandler &prm,
                                    const base::SceneContents &contents);

    /**
     * Parses @p file and builds the scene. @p output_directory overrides the one of the
     * file when not empty, @p overrides some of its entries. Nothing is written until run().
     */
    Scene (const SceneFile &file, const std::string &output_directory, std::ostream &log,
           const SceneOverrides &overrides = {});
    ~Scene ();

    enum class Outcome
    {
      completed,
      /** Stopped by a signal after writing a checkpoint. */
      interrupted
    };
    /**
     * Runs to the end time, writing checkpoints as the scene asks, and writes
     * summary.json; resumes from the checkpoint folder @p restart_from if not empty
     * (find_checkpoint). Throws base::UnstableRun after writing the state it stopped at.
     */
    Outcome run (const std::string &restart_from = "");
    /**
     * What `spall check` prints: the parts and interactions as a run describes them, the
     * time step from their critical steps (no power iteration), the step count, the
     * memory after set-up and the wall time the loop would take. Collective.
     */
    void describe_plan ();

    const time::ExplicitIntegrator &integrator () const { return *stepper; }
    const std::vector<std::unique_ptr<time::Part>> &parts () const { return registry.parts (); }
    const std::vector<std::unique_ptr<time::Interaction>> &interactions () const { return registry.interactions (); }
    /** The one part or interaction of type @p T (for tests); throws std::logic_error if there is none. */
    template <typename T>
    const T &
    find_part () const
    {
      return registry.find_one<T> ();
    }
    /** The same, to set a part's state before the run (a test's initial mode shape). */
    template <typename T>
    T &
    find_part ()
    {
      return registry.find_one<T> ();
    }
    const std::string &output_directory () const { return settings.directory; }
    double wall_time () const { return wall_seconds; }

  private:
    /** The parts and interactions of the wiring table that the file has, with the partition between them. */
    void build_parts (dealii::ParameterHandler &prm, const SceneFile &file, const ProblemSizeLimit &size_limit);
    void write_summary (const std::string &status, const std::string &message);
    /** Writes the checkpoint folder @p name of the output directory. Collective. */
    void write_checkpoint_folder (const std::string &name);
    /** Reads the state of every part, the integrator and the outputs from @p checkpoint. Collective. */
    void resume_from (const std::string &checkpoint);
    /**
     * After the watchdog stopped the run: the state it reached, as one more frame and
     * as the checkpoint folder checkpoint_unstable, for inspection. Returns what was
     * written, for the message. Collective.
     */
    std::string write_unstable_state ();
    double elapsed_wall_seconds () const;
    /** Prints what the run will write and the memory it holds (OutputEstimate). Collective. */
    void report_output_estimate ();
    /**
     * Warns, before the loop, of a run of more than a million steps (a time step factor
     * far below what the scene needs), with the wall time it would take. Collective.
     */
    void report_run_length ();
    /** The loop's wall time for @p steps at the throughput measured on one core, shared perfectly. Collective. */
    double estimated_wall_seconds (double steps) const;

    std::string scene_file;
    OutputSettings settings;
    time::IntegratorSettings simulation;
    mesh::Meshes meshes;
    base::ElasticMaterial concrete;
    PartRegistry registry;
    std::unique_ptr<LoadBalancer> balancer;
    std::unique_ptr<time::ExplicitIntegrator> stepper;
    std::string scene_text;
    /** The --set settings it was built with (in scene_text too). */
    std::vector<std::string> scene_settings;
    CheckpointSettings checkpoint_settings;
    std::unique_ptr<HistoryObserver> history;
    std::unique_ptr<FrameObserver> frames;
    std::unique_ptr<CheckpointControl> checkpoints;
    std::ostream &log;
    bool is_root;
    /** Wall time of this process's run, and of the runs before a restart. */
    double wall_seconds = 0., earlier_wall_seconds = 0.;
    std::chrono::steady_clock::time_point started;
    /** When the scene began to be built: the set-up time of RankFigures counts from here. */
    std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now ();
    RankFigures rank_figures;
    /** The step a restart resumed at (0: none). */
    unsigned long restart_step = 0;
    OutputEstimate estimate;
  };
} // namespace spall::scene
