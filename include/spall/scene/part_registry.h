#pragma once

#include <spall/time/interaction.h>
#include <spall/time/part.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace spall::scene
{
  /**
   * The parts and interactions of a scene, in the order of the wiring table, and how an
   * interaction or a test finds them: by name ("dem", "bars"), by kind (a view such as
   * time::PointPart, or a concrete type), or both.
   */
  class PartRegistry
  {
  public:
    void add (std::unique_ptr<time::Part> part) { all_parts.push_back (std::move (part)); }
    void add (std::unique_ptr<time::Interaction> interaction) { all_interactions.push_back (std::move (interaction)); }

    const std::vector<std::unique_ptr<time::Part>> &parts () const { return all_parts; }
    const std::vector<std::unique_ptr<time::Interaction>> &interactions () const { return all_interactions; }
    std::vector<std::unique_ptr<time::Part>> &parts () { return all_parts; }
    std::vector<std::unique_ptr<time::Interaction>> &interactions () { return all_interactions; }

    /** The part named @p name, as a @p Kind; null if there is none or it is of another kind. */
    template <typename Kind>
    Kind *
    find (const std::string &name) const
    {
      for (const auto &part : all_parts)
        if (part->name () == name)
          return dynamic_cast<Kind *> (part.get ());
      return nullptr;
    }

    /** The one part (or interaction) of type @p T; throws std::logic_error if there is none. */
    template <typename T>
    T &
    find_one () const
    {
      if constexpr (std::is_base_of_v<time::Part, T>)
        {
          for (const auto &part : all_parts)
            if (auto *found = dynamic_cast<T *> (part.get ()))
              return *found;
        }
      else
        {
          for (const auto &interaction : all_interactions)
            if (auto *found = dynamic_cast<T *> (interaction.get ()))
              return *found;
        }
      throw std::logic_error ("the scene has no part or interaction of the type asked for");
    }

  private:
    std::vector<std::unique_ptr<time::Part>> all_parts;
    std::vector<std::unique_ptr<time::Interaction>> all_interactions;
  };
} // namespace spall::scene
