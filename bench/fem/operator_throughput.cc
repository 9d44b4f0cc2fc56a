// DOF-updates per core-second of the FE solid's stiffness action ([fem]): small-strain
// elasticity y = K x on a block of vector FE_Q(degree) cells, matrix-free, an
// assembled Trilinos sparse matrix and shared cell matrices: the three kinds of
// spall::fem::ElasticityOperator, in one run on the same mesh and vectors.
//
// usage: fem_operator_bench [CELLS_PER_SIDE [DEGREE [REPEATS]]]   (default 68 1 20: 1.0 M dofs)
// Under mpirun each rank takes its share; the figure is per core.
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>

#include <spall/fem/elasticity_operator.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since (const Clock::time_point start)
  {
    return std::chrono::duration<double> (Clock::now () - start).count ();
  }

  struct Timing
  {
    double setup, per_product;
  };

  /** Sets up @p op as @p kind and times y = K x, @p repeats times after a warm-up. */
  Timing
  time_operator (spall::fem::ElasticityOperator &op, const dealii::DoFHandler<3> &dofs, const unsigned int degree,
                 const spall::fem::ElasticityOperator::Kind kind, spall::fem::Vector &y, const unsigned int repeats)
  {
    auto start = Clock::now ();
    op.reinit (dofs, degree, spall::base::ElasticMaterial (), kind);
    Timing timing{seconds_since (start), 0.};
    spall::fem::Vector x;
    op.initialize_vector (x);
    op.initialize_vector (y);
    for (unsigned int i = 0; i < x.locally_owned_size (); ++i)
      x.local_element (i) = 1e-6 * ((i * 7919) % 1000);
    op.vmult (y, x);
    start = Clock::now ();
    for (unsigned int r = 0; r < repeats; ++r)
      op.vmult (y, x);
    timing.per_product = seconds_since (start) / repeats;
    return timing;
  }
} // namespace

int
main (int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  const unsigned int cells = argc > 1 ? std::stoi (argv[1]) : 68, degree = argc > 2 ? std::stoi (argv[2]) : 1,
                     repeats = argc > 3 ? std::stoi (argv[3]) : 20;
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes (MPI_COMM_WORLD);
  const bool root = dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0;

  dealii::parallel::distributed::Triangulation<3> tria (MPI_COMM_WORLD);
  dealii::GridGenerator::subdivided_hyper_cube (tria, cells, 0., 1.);
  const dealii::FESystem<3> fe (dealii::FE_Q<3> (degree), 3);
  dealii::DoFHandler<3> dofs (tria);
  dofs.distribute_dofs (fe);
  using Kind = spall::fem::ElasticityOperator::Kind;
  const std::pair<Kind, const char *> kinds[] = {
    {Kind::matrix_free, "matrix-free"}, {Kind::assembled, "assembled"}, {Kind::cell_matrices, "cell matrices"}};
  spall::fem::Vector reference;
  double reference_time = 0.;
  for (const auto &[kind, label] : kinds)
    {
      spall::fem::ElasticityOperator op;
      spall::fem::Vector y;
      const Timing timing = time_operator (op, dofs, degree, kind, y, repeats);
      double difference = 0.;
      if (reference.size () == 0)
        {
          reference = y;
          reference_time = timing.per_product;
        }
      else
        {
          y -= reference;
          difference = y.linfty_norm () / reference.linfty_norm ();
        }
      if (root)
        std::cout << "FE_Q(" << degree << ") elasticity, " << tria.n_global_active_cells () << " cells, "
                  << dofs.n_dofs () << " dofs, " << n_ranks << " rank(s), " << label << ": setup " << timing.setup
                  << " s, " << timing.per_product * 1e3 << " ms per K x, "
                  << static_cast<double> (dofs.n_dofs ()) / (timing.per_product * n_ranks)
                  << " dof-updates per core-second, " << reference_time / timing.per_product
                  << " times matrix-free's speed; max |K x - matrix-free K x| " << difference << " relative\n";
    }
}
