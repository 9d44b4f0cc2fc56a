#pragma once

#include <spall/base/time_function.h>
#include <spall/base/vec3.h>
#include <spall/time/imposed_reaction.h>
#include <spall/time/load_work.h>

#include <array>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::fem
{
  /** The six degrees of freedom of a shell node: x, y, z, rx, ry, rz (velocities, then angular velocities). */
  using ShellComponents = std::array<bool, 6>;

  /**
   * A list of shell components as a scene writes it ("x, y, z, rx, ry, rz", "z, rx",
   * "none"); anything else is refused naming @p where and what is allowed.
   */
  ShellComponents parse_shell_components (const std::string &text, const std::string &where);

  /** The owned dofs (local indices) of one of a shell's loads or supports, and their components 0–5. */
  struct ShellDofs
  {
    std::vector<unsigned int> local, component;
  };

  /**
   * Subsection `Shell/Imposed velocity [N]`: the nodes of a region move at V f(t) and
   * turn at W f(t), for the listed components (all six: clamped when V = W = 0; "x, y,
   * z": pinned). The reaction forces and their work are recorded (the moments' work too).
   */
  struct ShellImposedVelocity
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
    double value (const unsigned int component, const double time) const
    {
      return function.value (time) * (component < 3 ? velocity[component] : angular_velocity[component - 3]);
    }

    std::string name, region, where;
    base::Vec3 velocity, angular_velocity;
    base::TimeFunction function;
    ShellComponents components{{true, true, true, true, true, true}};
    ShellDofs dofs;
    time::ReactionRecord reaction;
  };

  /**
   * Subsection `Shell/Point load [N]`: a total force F g(t) and moment M g(t) shared
   * equally by the nodes of a region (a point when it holds one node); trapezoidal work.
   */
  struct ShellPointLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region, where;
    base::Vec3 force, moment;
    base::TimeFunction function;
    ShellDofs dofs;
    /** Nodes of the region per component, over the ranks. */
    std::array<double, 6> count{};
    time::LoadWork work;
  };

  /**
   * Subsection `Shell/Surface load [N]`: a traction T g(t) [Pa] of fixed direction and
   * a pressure p g(t) along the current normal (positive pushes against it: onto the
   * side the normal leaves), on the cells whose centre lies in a region, a quarter of
   * each cell's force on each of its nodes.
   */
  struct ShellSurfaceLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region, where;
    base::Vec3 traction;
    double pressure = 0.;
    base::TimeFunction function;
    /** The shell's cells it loads (indices into its cells in global order, owned and ghost). */
    std::vector<unsigned int> cells;
    time::LoadWork work;
  };

  /**
   * Subsection `Shell/Probe [N]`: one history column, the mean displacement or velocity
   * of the nodes in a region, along x, y, z, or about them (rx, ry, rz: the angular
   * velocity, or its time integral, the rotation while it is small).
   */
  struct ShellProbe
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &default_name, const std::string &where);

    std::string name, region, where;
    bool of_velocity = false;
    unsigned int component = 0;
    ShellDofs dofs;
  };
} // namespace spall::fem
