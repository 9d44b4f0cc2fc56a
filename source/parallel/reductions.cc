#include <spall/parallel/reductions.h>

#include <mpi.h>

#include <cmath>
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
    sum_in_place (values.data (), values.size ());
  }

  void
  sum_in_place (double *values, const std::size_t n)
  {
    MPI_Allreduce (MPI_IN_PLACE, values, static_cast<int> (n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }

  void
  max_in_place (std::vector<double> &values)
  {
    MPI_Allreduce (MPI_IN_PLACE, values.data (), static_cast<int> (values.size ()), MPI_DOUBLE, MPI_MAX,
                   MPI_COMM_WORLD);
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

  unsigned int
  rank_of_max (const double local)
  {
    struct
    {
      double value;
      int rank;
    } mine{std::isnan (local) ? HUGE_VAL : local, 0}, best{0., 0};
    MPI_Comm_rank (MPI_COMM_WORLD, &mine.rank);
    MPI_Allreduce (&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, MPI_COMM_WORLD);
    return static_cast<unsigned int> (best.rank);
  }

  void
  broadcast_bytes (void *data, const std::size_t n, const unsigned int root)
  {
    MPI_Bcast (data, static_cast<int> (n), MPI_BYTE, static_cast<int> (root), MPI_COMM_WORLD);
  }
} // namespace spall::parallel
