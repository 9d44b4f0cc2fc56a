#pragma once

#include <spall/scene/scene_file.h>

#include <ostream>
#include <string>

namespace spall::scene
{
  /**
   * `spall pack SCENE.prm --output FILE`: fills the scene's DEM zone as its subsection
   * `DEM/Packing` says, writes the packing file FILE (read back by `Type = file`) and
   * the report FILE.json, and prints the report with the packing rate.
   */
  void pack_scene (const SceneFile &file, const std::string &output, std::ostream &log);
} // namespace spall::scene
