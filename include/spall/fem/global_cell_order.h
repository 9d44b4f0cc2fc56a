#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <vector>

namespace spall::fem
{
  /**
   * Sums over cells that come out the same for any partition ([mpi]). A rank that adds
   * the terms of its locally owned cells and then sums the ranks' shares (compress)
   * groups the terms of a dof by rank, and the grouping changes with the number of
   * ranks: the result changes in its last bits. Here each rank adds, for the dofs it
   * owns, the terms of every cell around them, its own and its ghost cells, in an
   * order of the cells that is the same on every rank (coarse cell, then the path of
   * children): each owned dof gets the
   * same terms in the same order, and no sum over ranks is needed. The ghost cells'
   * terms are computed twice (on their owner too), a layer of cells per rank.
   */

  /** The locally owned and ghost cells of @p dofs, in the one order every rank takes (volumes and shells). */
  template <int dim, int spacedim>
  std::vector<typename dealii::DoFHandler<dim, spacedim>::active_cell_iterator>
  cells_in_global_order (const dealii::DoFHandler<dim, spacedim> &dofs);

  /** A vector over the owned dofs and every dof of the ghost cells (locally relevant). */
  template <int dim, int spacedim>
  void initialize_relevant_vector (const dealii::DoFHandler<dim, spacedim> &dofs,
                                   dealii::LinearAlgebra::distributed::Vector<double> &v);

  /**
   * Copies the owned entries of @p sums (a vector of initialize_relevant_vector) into
   * @p target (any layout of the same owned dofs), and clears @p target's ghosts.
   */
  void copy_owned (const dealii::LinearAlgebra::distributed::Vector<double> &sums,
                   dealii::LinearAlgebra::distributed::Vector<double> &target);
} // namespace spall::fem
