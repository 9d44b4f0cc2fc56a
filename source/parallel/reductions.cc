#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/parallel/traffic.h>

#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace spall::parallel
{
  namespace
  {
    template <typename T>
    T
    reduce (T local, MPI_Datatype type, MPI_Op op)
    {
      T global = local;
      count_collective (sizeof (T));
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
    count_collective (n * sizeof (double));
    MPI_Allreduce (MPI_IN_PLACE, values, static_cast<int> (n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }

  namespace
  {
    /** MPI's sum of ExactSum records: integer adds, associative and commutative. */
    void
    add_exact_sums (void *in, void *inout, int *length, MPI_Datatype *)
    {
      // MPI's buffers need not be aligned for 128-bit integers: copy each record.
      const auto *a = static_cast<const char *> (in);
      auto *b = static_cast<char *> (inout);
      for (int k = 0; k < *length; ++k)
        {
          base::ExactSum x, y;
          std::memcpy (&x, a + k * sizeof (base::ExactSum), sizeof x);
          std::memcpy (&y, b + k * sizeof (base::ExactSum), sizeof y);
          y += x;
          std::memcpy (b + k * sizeof (base::ExactSum), &y, sizeof y);
        }
    }

    void
    sum_exact_in_place (base::ExactSum *values, const std::size_t n)
    {
      static MPI_Datatype record = [] {
        MPI_Datatype type;
        MPI_Type_contiguous (sizeof (base::ExactSum), MPI_BYTE, &type);
        MPI_Type_commit (&type);
        return type;
      }();
      static MPI_Op add = [] {
        MPI_Op op;
        MPI_Op_create (add_exact_sums, 1, &op);
        return op;
      }();
      count_collective (n * sizeof (base::ExactSum));
      MPI_Allreduce (MPI_IN_PLACE, values, static_cast<int> (n), record, add, MPI_COMM_WORLD);
    }
  } // namespace

  void
  sum_in_place (std::vector<base::ExactSum> &values)
  {
    sum_exact_in_place (values.data (), values.size ());
  }

  void
  sum_in_place (std::vector<base::ExactVec3> &values)
  {
    static_assert (sizeof (base::ExactVec3) == 3 * sizeof (base::ExactSum));
    sum_exact_in_place (reinterpret_cast<base::ExactSum *> (values.data ()), 3 * values.size ());
  }

  void
  max_in_place (std::vector<double> &values)
  {
    count_collective (values.size () * sizeof (double));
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
    count_collective (sizeof (mine));
    MPI_Allreduce (&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, MPI_COMM_WORLD);
    return static_cast<unsigned int> (best.rank);
  }

  void
  broadcast_bytes (void *data, const std::size_t n, const unsigned int root)
  {
    count_collective (this_rank () == root ? n : 0);
    MPI_Bcast (data, static_cast<int> (n), MPI_BYTE, static_cast<int> (root), MPI_COMM_WORLD);
  }
} // namespace spall::parallel
