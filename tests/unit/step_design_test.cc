// The house the parts live in ([design]): the wiring table is in build order and says
// what each row needs; a tie's force and velocity maps are transposes of each other
// (so that it does no work); a reaction's work is the trapezoidal rule; the scene's
// surface meshes are kept by name.
#include <deal.II/grid/grid_generator.h>

#include <spall/mesh/meshes.h>
#include <spall/scene/wiring_table.h>
#include <spall/time/field_part.h>
#include <spall/time/imposed_reaction.h>

#include <gtest/gtest.h>

#include <random>
#include <algorithm>
#include <stdexcept>

namespace
{
  using spall::base::Vec3;

  TEST (WiringTable, PartsComeFirstAndEveryRowNeedsOnlyRowsAboveIt)
  {
    const auto &table = spall::scene::wiring_table ();
    EXPECT_NO_THROW (spall::scene::check_wiring_table (table));
    std::vector<std::string> order;
    for (const auto &row : table)
      order.push_back (row.subsection);
    EXPECT_EQ (order, (std::vector<std::string>{"DEM", "Solid", "Bars", "Rigid body", "Shell", "Coupling", "Bond", "Tie",
                                                 "Contact", "Riera load", "Pad"}));

    // A row that needs a part below it, or a part after an interaction, is refused.
    auto row = [&table] (const std::string &subsection) {
      return *std::find_if (table.begin (), table.end (),
                            [&subsection] (const auto &r) { return r.subsection == subsection; });
    };
    std::vector<spall::scene::WiringRow> swapped = {row ("Coupling"), row ("DEM"), row ("Bars")};
    EXPECT_THROW (spall::scene::check_wiring_table (swapped), std::logic_error);
    std::vector<spall::scene::WiringRow> late_part = {row ("DEM"), row ("Bars"), row ("Coupling"), row ("Solid")};
    EXPECT_THROW (spall::scene::check_wiring_table (late_part), std::logic_error);
  }

  TEST (PointShapes, ForcesAtAPointAreTheTransposeOfTheFieldThere)
  {
    // Random shape functions of 8 dofs at 3 points: the power of the nodal forces on
    // any dof velocities equals the power of the point forces and moments on the
    // interpolated velocities and rotations, F.v(p) + M.w(p).
    std::mt19937 random (3);
    std::uniform_real_distribution<double> unit (-1., 1.);
    std::vector<spall::time::PointShape> shapes;
    for (std::uint32_t p = 0; p < 3; ++p)
      for (std::uint32_t dof = 0; dof < 8; ++dof)
        shapes.push_back ({p, dof, dof % 3, unit (random), {unit (random), unit (random), unit (random)}, {}});
    std::vector<double> v (8);
    for (double &value : v)
      value = unit (random);
    std::vector<spall::base::ExactVec3> exact_at (3), exact_curl (3);
    spall::time::add_interpolated (shapes, v.data (), exact_at, &exact_curl);
    std::vector<Vec3> at (3), half_curl (3), force (3), moment (3);
    for (unsigned int p = 0; p < 3; ++p)
      {
        at[p] = exact_at[p].value ();
        half_curl[p] = exact_curl[p].value ();
      }
    for (unsigned int p = 0; p < 3; ++p)
      {
        force[p] = {unit (random), unit (random), unit (random)};
        moment[p] = {unit (random), unit (random), unit (random)};
      }
    double nodal_power = 0., point_power = 0.;
    for (const auto &s : shapes)
      nodal_power += spall::time::distributed_force (s, force[s.point], &moment[s.point]) * v[s.dof];
    for (unsigned int p = 0; p < 3; ++p)
      point_power += dot (force[p], at[p]) + dot (moment[p], half_curl[p]);
    EXPECT_NEAR (nodal_power, point_power, 1e-13 * std::abs (point_power));
  }

  TEST (ReactionRecord, WorkIsTheTrapezoidalRuleOfTheReactions)
  {
    // A support pushing R_n = n N on a point moving at 2 m/s for 3 steps of 0.5 s:
    // work = sum ½ (R_{n-1} + R_n) 2 * 0.5 = ½ (0 + 1) + ½ (1 + 2) + ½ (2 + 3) = 4.5 J.
    spall::time::ReactionRecord record ("support");
    Vec3 last;
    for (int n = 1; n <= 3; ++n)
      {
        record.start ();
        record.add (Vec3{double (n), 0., 0.}, last, Vec3{2., 0., 0.});
        record.finish (0.5);
      }
    EXPECT_DOUBLE_EQ (record.work_done (), 4.5);
    EXPECT_DOUBLE_EQ (record.total ().x, 3.);
    EXPECT_DOUBLE_EQ (last.x, 3.);
    // What a support adds to f = 1 N on 2 kg going from 1 to 3 m/s in 0.5 s: m dv/dt - f.
    EXPECT_DOUBLE_EQ (spall::time::imposed_reaction (2., 1., 3., 1., 0.5), 7.);
    EXPECT_DOUBLE_EQ (spall::time::imposed_reaction (2., 1., 3., 1., 0.), -1.);
    EXPECT_EQ (spall::time::reaction_columns ("support")[2], "support reaction z");
  }

  TEST (Meshes, SurfaceMeshesAreKeptByName)
  {
    spall::mesh::Meshes meshes;
    EXPECT_FALSE (meshes.has_surface ("slab"));
    auto &slab = meshes.surface ("slab");
    dealii::GridGenerator::hyper_rectangle (slab, dealii::Point<2> (0., 0.), dealii::Point<2> (6., 6.5));
    slab.refine_global (2);
    auto &tube = meshes.surface ("tube");
    EXPECT_NE (&slab, &tube);
    EXPECT_EQ (&meshes.surface ("slab"), &slab);
    EXPECT_EQ (meshes.surface ("slab").n_global_active_cells (), 16u);
    EXPECT_EQ (meshes.surface_names (), (std::vector<std::string>{"slab", "tube"}));
  }
} // namespace
