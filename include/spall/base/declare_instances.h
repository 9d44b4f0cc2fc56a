#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/scene_contents.h>

#include <string>

namespace spall::base
{
  /**
   * Repeatable subsections (`Probe`, `Probe 2`, ...): declaring the instances a scene has,
   * and reading each.
   *
   * Declares, in the current subsection of @p prm, the instances of a repeatable
   * subsection (`PREFIX`, `PREFIX 2`, ...) that the scene has under @p parent, each with
   * Item::declare_parameters. With none in the scene, one is declared anyway, so that
   * `spall info --parameters` documents it.
   */
  template <typename Item>
  void
  declare_instances (dealii::ParameterHandler &prm, const SceneContents &contents, const std::string &parent,
                     const std::string &prefix)
  {
    auto names = contents.instances (parent, prefix);
    if (names.empty ())
      names.push_back (prefix);
    for (const auto &name : names)
      {
        prm.enter_subsection (name);
        Item::declare_parameters (prm);
        prm.leave_subsection ();
      }
  }

  /**
   * Calls @p read (name, where) inside each instance of a repeatable subsection that the
   * scene has under @p parent, in file order, with @p prm entered into it (its current
   * subsection must be @p parent); @p where names the instance for messages:
   * "FILE, subsection 'DEM/Probe 2'".
   */
  template <typename Read>
  void
  for_each_instance (dealii::ParameterHandler &prm, const SceneContents &contents, const std::string &parent,
                     const std::string &prefix, const std::string &scene_file, Read &&read)
  {
    for (const auto &name : contents.instances (parent, prefix))
      {
        prm.enter_subsection (name);
        read (name, scene_file + ", subsection '" + (parent.empty () ? name : parent + "/" + name) + "'");
        prm.leave_subsection ();
      }
  }
} // namespace spall::base
