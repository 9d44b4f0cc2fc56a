// The uniform-strain patch test of the FE solid's operator ([fem]): on randomly
// distorted hexahedra, a displacement linear in x gives a constant strain, whose
// stress is in equilibrium: K u vanishes at every interior node to round-off, for
// FE_Q(1) and FE_Q(2), matrix-free, assembled and by shared cell matrices. On a box
// of equal cells the cell matrices are one, and give the assembled K u.
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <spall/fem/elasticity_operator.h>
#include <spall/fem/shared_cell_matrices.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace spall::fem;

  /** u = E x, a uniform strain with all six components. */
  class AffineField : public dealii::Function<3>
  {
  public:
    AffineField () : dealii::Function<3> (3) {}
    double
    value (const dealii::Point<3> &p, const unsigned int c) const override
    {
      const double strain[3][3] = {{1e-3, 2e-4, -3e-4}, {2e-4, -5e-4, 1e-4}, {-3e-4, 1e-4, 7e-4}};
      return strain[c][0] * p[0] + strain[c][1] * p[1] + strain[c][2] * p[2];
    }
  };

  void
  check_patch (const unsigned int degree, const ElasticityOperator::Kind kind)
  {
    dealii::parallel::distributed::Triangulation<3> tria (MPI_COMM_WORLD);
    dealii::GridGenerator::subdivided_hyper_cube (tria, 3, 0., 1.);
    dealii::GridTools::distort_random (0.25, tria, true, 7); // boundary kept: a box still
    const dealii::FESystem<3> fe (dealii::FE_Q<3> (degree), 3);
    dealii::DoFHandler<3> dofs (tria);
    dofs.distribute_dofs (fe);
    spall::base::ElasticMaterial material;
    ElasticityOperator k;
    k.reinit (dofs, degree, material, kind);
    Vector u, f;
    k.initialize_vector (u);
    k.initialize_vector (f);
    dealii::VectorTools::interpolate (dofs, AffineField (), u);
    k.vmult (f, u);
    const dealii::IndexSet boundary = dealii::DoFTools::extract_boundary_dofs (dofs);
    double interior = 0., largest = 0.;
    for (const auto dof : dofs.locally_owned_dofs ())
      {
        largest = std::max (largest, std::abs (f[dof]));
        if (!boundary.is_element (dof))
          interior = std::max (interior, std::abs (f[dof]));
      }
    std::cout << "FE_Q(" << degree
              << (kind == ElasticityOperator::Kind::assembled       ? "), assembled"
                  : kind == ElasticityOperator::Kind::cell_matrices ? "), cell matrices"
                                                                    : "), matrix-free")
              << ": largest interior force " << interior << " N, largest boundary force "
              << largest << " N\n";
    EXPECT_GT (largest, 1e3);
    EXPECT_LT (interior, 1e-12 * largest);
  }

  TEST (FemPatch, UniformStrainOnDistortedHexahedra)
  {
    for (const unsigned int degree : {1u, 2u})
      for (const auto kind : {ElasticityOperator::Kind::matrix_free, ElasticityOperator::Kind::assembled,
                              ElasticityOperator::Kind::cell_matrices})
        check_patch (degree, kind);
  }

  TEST (FemCellMatrices, OneShapeOnABoxAndTheAssembledProduct)
  {
    dealii::parallel::distributed::Triangulation<3> tria (MPI_COMM_WORLD);
    dealii::GridGenerator::subdivided_hyper_rectangle (tria, {5, 3, 2}, dealii::Point<3> (0., 0., 0.),
                                                       dealii::Point<3> (1., 0.4, 0.3));
    const dealii::FESystem<3> fe (dealii::FE_Q<3> (1), 3);
    dealii::DoFHandler<3> dofs (tria);
    dofs.distribute_dofs (fe);
    const spall::base::ElasticMaterial material;
    ElasticityOperator assembled, shared;
    assembled.reinit (dofs, 1, material, ElasticityOperator::Kind::assembled);
    shared.reinit (dofs, 1, material, ElasticityOperator::Kind::automatic);
    EXPECT_EQ (shared.kind (), ElasticityOperator::Kind::cell_matrices);
    Vector x, y_assembled, y_shared;
    for (Vector *v : {&x, &y_assembled, &y_shared})
      assembled.initialize_vector (*v);
    SharedCellMatrices matrices;
    matrices.find_shapes (dofs);
    matrices.compute_matrices (fe, 1, material);
    for (unsigned int i = 0; i < x.locally_owned_size (); ++i)
      x.local_element (i) = std::sin (0.37 * (x.get_partitioner ()->local_to_global (i) + 1));
    assembled.vmult (y_assembled, x);
    shared.vmult (y_shared, x);
    const double scale = y_assembled.linfty_norm ();
    y_shared -= y_assembled;
    std::cout << "cell matrices: " << matrices.n_shapes () << " shape(s) for " << matrices.n_cells ()
              << " cells; |K x - assembled K x| = " << y_shared.linfty_norm () / scale << " of |K x|\n";
    EXPECT_EQ (matrices.n_shapes (), 1u);
    EXPECT_EQ (matrices.n_cells (), 30u);
    EXPECT_LT (y_shared.linfty_norm (), 1e-14 * scale);
  }
} // namespace
