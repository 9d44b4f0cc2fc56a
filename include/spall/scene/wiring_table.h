#pragma once

#include <spall/base/elastic_material.h>
#include <spall/base/scene_contents.h>
#include <spall/scene/part_registry.h>
#include <spall/scene/problem_size.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
  class Meshes;
}

namespace spall::scene
{
  /**
   * What a part or an interaction is built from: the parsed scene file, the scene's
   * meshes (the host mesh, and the surface meshes a shell makes in), its concrete and
   * the parts built before it (an interaction finds its parts there).
   */
  struct SceneBuild
  {
    dealii::ParameterHandler &prm;
    const base::SceneContents &contents;
    const std::string &scene_file;
    mesh::Meshes &meshes;
    mesh::HostMesh &host;
    const base::ElasticMaterial &concrete;
    const ProblemSizeLimit &size_limit;
    PartRegistry &registry;
  };

  /**
   * One row of the wiring table: a top-level subsection of a scene file and the part or
   * interaction it makes ("model only what the scene requires": nothing is built for a
   * subsection the file does not have).
   */
  struct WiringRow
  {
    /** The subsection that makes it; a repeatable one ("Tie", "Tie 2", ...) makes one for all its instances. */
    std::string subsection;
    bool repeatable = false;
    /** The subsections whose parts it needs: rows above it. */
    std::vector<std::string> requires;
    /** What it does with them, for the message when one is missing: "ties the DEs to the bars". */
    std::string purpose;
    /** Interactions whose forces and constraints must come before its own: rows above it. */
    std::vector<std::string> after;
    /** Declares its parameters (its subsection, with the instances the scene has). */
    std::function<void (dealii::ParameterHandler &, const base::SceneContents &)> declare;
    /** Builds it: a part, or an interaction (one of the two). */
    std::function<std::unique_ptr<time::Part> (SceneBuild &)> make_part;
    std::function<std::unique_ptr<time::Interaction> (SceneBuild &)> make_interaction;
  };

  /**
   * Every part and interaction spall has, in the order the scene builds them and calls
   * them in each phase of the step: the parts, then the interactions, whose order is that
   * of their forces and constraints (a new one is its own files plus a row here).
   */
  const std::vector<WiringRow> &wiring_table ();

  /** Whether the scene has the row's subsection. */
  bool scene_has (const WiringRow &row, const base::SceneContents &contents);

  /**
   * Throws std::logic_error unless every row's `requires` and `after` name rows above it,
   * and parts come before interactions: the table's order is the build order.
   */
  void check_wiring_table (const std::vector<WiringRow> &table);
} // namespace spall::scene
