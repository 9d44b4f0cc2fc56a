#pragma once

#include <spall/base/time_function.h>
#include <spall/base/vec3.h>
#include <spall/time/imposed_reaction.h>
#include <spall/time/load_work.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bars
{
  /**
   * Subsection `Bars/Imposed velocity [N]`: the nodes in a region move at V f(t) (V = 0
   * holds them), with their rotations free or held. Their reaction, what the support
   * must push, is recorded, and its work.
   */
  struct BarImposedVelocity
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region;
    base::Vec3 velocity;
    base::TimeFunction function;
    bool hold_rotations = false;
    std::vector<std::uint32_t> nodes;
    /** The sum of the reactions at this rank's nodes and its work (the part keeps each node's last one). */
    time::ReactionRecord reaction;
  };

  /**
   * Subsection `Bars/Point load [N]`: a total force F g(t) and moment C g(t), shared
   * equally by the nodes in a region (a load at a node when the region holds one).
   */
  struct BarPointLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region;
    base::Vec3 force, moment;
    base::TimeFunction function;
    std::vector<std::uint32_t> nodes;
    /** Its work at this rank's nodes. */
    time::LoadWork work;
  };

  /**
   * Subsection `Bars/Probe [N]`: one history column at the node (displacement, rotation)
   * or the element (axial force, axial strain: a strain gauge) nearest to a point.
   */
  struct BarProbe
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &default_name);

    enum class Quantity : std::uint8_t
    {
      displacement,
      rotation,
      axial_force,
      axial_strain
    };
    bool at_node () const { return quantity == Quantity::displacement || quantity == Quantity::rotation; }

    std::string name;
    base::Vec3 point;
    Quantity quantity = Quantity::displacement;
    unsigned int component = 0;
    /** The node or element it reads. */
    std::uint32_t index = 0;
  };
} // namespace spall::bars
