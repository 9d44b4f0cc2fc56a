#include <deal.II/dofs/dof_tools.h>

#include <spall/fem/global_cell_order.h>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace spall::fem
{
  template <int dim, int spacedim>
  std::vector<typename dealii::DoFHandler<dim, spacedim>::active_cell_iterator>
  cells_in_global_order (const dealii::DoFHandler<dim, spacedim> &dofs)
  {
    using Iterator = typename dealii::DoFHandler<dim, spacedim>::active_cell_iterator;
    std::vector<Iterator> cells;
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned () || cell->is_ghost ())
        cells.push_back (cell);
    // By coarse cell index, then down the tree: the order the cells of a coarse mesh are
    // numbered in, and the dofs with them (p4est's tree order, CellId's, would jump
    // about the dofs of a subdivided box and slow K x by a third).
    auto key = [] (const Iterator &cell) {
      dealii::TriaIterator<dealii::CellAccessor<dim, spacedim>> coarse = cell;
      while (coarse->level () > 0)
        coarse = coarse->parent ();
      const auto path = cell->id ().get_child_indices ();
      return std::make_pair (coarse->index (), std::vector<std::uint8_t> (path.begin (), path.end ()));
    };
    std::vector<std::pair<decltype (key (cells[0])), std::size_t>> keyed;
    for (std::size_t c = 0; c < cells.size (); ++c)
      keyed.emplace_back (key (cells[c]), c);
    std::sort (keyed.begin (), keyed.end ());
    std::vector<Iterator> ordered;
    for (const auto &entry : keyed)
      ordered.push_back (cells[entry.second]);
    return ordered;
  }

  template <int dim, int spacedim>
  void
  initialize_relevant_vector (const dealii::DoFHandler<dim, spacedim> &dofs,
                              dealii::LinearAlgebra::distributed::Vector<double> &v)
  {
    v.reinit (dofs.locally_owned_dofs (), dealii::DoFTools::extract_locally_relevant_dofs (dofs),
              dofs.get_communicator ());
  }

  template std::vector<dealii::DoFHandler<3>::active_cell_iterator> cells_in_global_order (const dealii::DoFHandler<3> &);
  template std::vector<dealii::DoFHandler<2, 3>::active_cell_iterator>
  cells_in_global_order (const dealii::DoFHandler<2, 3> &);
  template void initialize_relevant_vector (const dealii::DoFHandler<3> &, dealii::LinearAlgebra::distributed::Vector<double> &);
  template void initialize_relevant_vector (const dealii::DoFHandler<2, 3> &,
                                            dealii::LinearAlgebra::distributed::Vector<double> &);

  void
  copy_owned (const dealii::LinearAlgebra::distributed::Vector<double> &sums,
              dealii::LinearAlgebra::distributed::Vector<double> &target)
  {
    // The owned dofs come first, in the same order, in every layout of one DoFHandler.
    Assert (sums.locally_owned_size () == target.locally_owned_size (), dealii::ExcInternalError ());
    std::copy (sums.begin (), sums.begin () + sums.locally_owned_size (), target.begin ());
    target.zero_out_ghost_values ();
  }
} // namespace spall::fem
