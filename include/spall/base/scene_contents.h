#pragma once

#include <set>
#include <string>
#include <vector>

namespace spall::base
{
  /**
   * Which subsections a scene file mentions, as paths "DEM/Packing". The scene builds
   * a part or effect only if its subsection is there ("model only what the scene
   * requires"), and repeatable subsections ("Imposed velocity", "Imposed velocity 2",
   * ...) are declared for the instances the file has.
   */
  class SceneContents
  {
  public:
    SceneContents () = default;
    /** Scans the text of a .prm file for its subsection structure. */
    static SceneContents scan (const std::string &prm_text);

    bool has (const std::string &path) const { return paths.count (path) > 0; }

    /**
     * The instances of a repeatable subsection under @p parent ("" for top level): the
     * names equal to @p prefix or to "prefix N" (N a positive integer), in file order.
     */
    std::vector<std::string> instances (const std::string &parent, const std::string &prefix) const;

  private:
    std::set<std::string> paths;
    std::vector<std::string> ordered;
  };
} // namespace spall::base
