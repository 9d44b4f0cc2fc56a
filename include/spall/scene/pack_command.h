#pragma once

#include <spall/dem/zone_packing.h>
#include <spall/scene/scene_file.h>

#include <ostream>
#include <string>

namespace spall::scene
{
  /**
   * `spall pack SCENE.prm --output FILE`: fills the scene's DEM zone as its subsection
   * `DEM/Packing` says, writes the packing file FILE (read back by `Type = file`) and
   * the report FILE.json, prints the report with the packing rate, and returns the
   * packing (on every rank; files are written by rank 0).
   */
  dem::ZonePacking pack_scene (const SceneFile &file, const std::string &output, std::ostream &log);
} // namespace spall::scene
