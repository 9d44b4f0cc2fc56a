#include <spall/parallel/reductions.h>

#include <mpi.h>

#include <cstdint>

namespace spall::parallel
{
  namespace
  {
    template <typename T>
    T
    reduce (T local, MPI_Datatype type, MPI_Op op)
    {
      T global = local;
      MPI_Allreduce (&local, &global, 1, type, op, MPI_COMM_WORLD);
      return global;
    }
  } // namespace

  double
  sum (const double local)
  {
    return reduce (local, MPI_DOUBLE, MPI_SUM);
  }

  base::Vec3
  sum (const base::Vec3 &local)
  {
    std::vector<double> v = {local.x, local.y, local.z};
    sum_in_place (v);
    return {v[0], v[1], v[2]};
  }

  void
  sum_in_place (std::vector<double> &values)
  {
    MPI_Allreduce (MPI_IN_PLACE, values.data (), static_cast<int> (values.size ()), MPI_DOUBLE,
                   MPI_SUM, MPI_COMM_WORLD);
  }

  std::size_t
  sum (const std::size_t local)
  {
    return static_cast<std::size_t> (
      reduce (static_cast<std::uint64_t> (local), MPI_UINT64_T, MPI_SUM));
  }

  double
  min (const double local)
  {
    return reduce (local, MPI_DOUBLE, MPI_MIN);
  }

  double
  max (const double local)
  {
    return reduce (local, MPI_DOUBLE, MPI_MAX);
  }

  std::size_t
  max (const std::size_t local)
  {
    return static_cast<std::size_t> (
      reduce (static_cast<std::uint64_t> (local), MPI_UINT64_T, MPI_MAX));
  }

  bool
  all (const bool local)
  {
    return reduce (local ? 1 : 0, MPI_INT, MPI_MIN) == 1;
  }
} // namespace spall::parallel
